"""The LLM-planner commands: planners list, plan/arrange/eval with --planner/--model, induce,
logs. Models are ``script:`` files (hand-written, see tests/planning/scripts/README.md)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from cli.app import app

runner = CliRunner()
SCRIPTS = Path(__file__).parent / "planning" / "scripts"
OBJ = "serving_plate_1,fork_1,knife_1,glass_1"


def script(name: str) -> str:
    return f"script:{SCRIPTS / name}"


def test_planners_list_names_every_built_in_planner():
    result = runner.invoke(app, ["planners", "list", "--json"])
    assert result.exit_code == 0
    rows = {r["name"]: r for r in json.loads(result.stdout)}
    assert {"offline", "setitup", "llm-diffusion", "direct-llm", "e2e-diffusion"} <= set(rows)
    assert rows["setitup"]["needs_model"] and not rows["offline"]["needs_model"]


def test_plan_json_shows_the_template_each_rounds_problems_and_the_relations():
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "--planner", "setitup", "--model", script("wrong_arity.json"),
                                 "--json"])
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert "stand-in for an induced rule template" in doc["template"]
    assert [len(r["problems"]) for r in doc["rounds"]] == [1, 0]
    assert doc["rounds"][0]["problems"][0]["kind"] == "wrong_arity"
    assert ["left_of", "fork_1", "serving_plate_1"] in doc["relations"]
    assert doc["unresolved"] == [] and doc["usage"]["calls"] == 3


def test_plan_exits_1_and_says_what_stayed_unresolved():
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", "-m", script("never_repairs.json")])
    assert result.exit_code == 1
    assert "unresolved:" in result.stderr and "near_back_edge(serving_plate_1)" in result.stderr


def test_a_missing_api_key_is_a_one_line_error_with_exit_2(monkeypatch):
    pytest.importorskip("litellm")
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", "-m", "gpt-4o-mini"])
    assert result.exit_code == 2
    assert "OPENAI_API_KEY" in result.stderr and "Traceback" not in result.stderr


def test_an_llm_planner_without_a_model_is_bad_input():
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup"])
    assert result.exit_code == 2 and "give --model" in result.stderr


def test_arrange_with_the_setitup_planner_writes_a_layout_with_rounds_and_usage(tmp_path):
    result = runner.invoke(app, ["arrange", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", "-m", script("missing_object.json"),
                                 "--out", str(tmp_path), "--no-render", "--json"])
    assert result.exit_code == 0, result.stderr
    doc = json.loads((tmp_path / "layout.json").read_text())
    assert doc["report"]["status"] == "ok" and doc["report"]["reflection_rounds"] == 1
    assert doc["report"]["model"].startswith("script:missing_object.json#")


def test_arrange_with_direct_llm_keeps_the_models_poses(tmp_path):
    result = runner.invoke(app, ["arrange", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "direct-llm", "-m", script("direct_llm.json"),
                                 "--out", str(tmp_path), "--no-render", "--json"])
    assert result.exit_code in (0, 1), result.stderr
    doc = json.loads(result.stdout)
    poses = {o["name"]: o["pose"] for o in doc["objects"]}
    assert poses["glass_1"] == [2.2, 0.4, 0.0] and doc["relations"] == []


def test_logs_list_and_show_the_exchanges():
    runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                        "-p", "setitup", "-m", script("valid.json")])
    rows = json.loads(runner.invoke(app, ["logs", "list", "--json"]).stdout)
    assert [r["purpose"] for r in rows] == ["binding", "induction"]
    shown = runner.invoke(app, ["logs", "show", str(rows[0]["id"])])
    assert shown.exit_code == 0 and "User instruction: table for one" in shown.stdout
    assert runner.invoke(app, ["logs", "show", "999"]).exit_code == 2


def test_induce_stores_a_template_and_lists_it():
    result = runner.invoke(app, ["induce", "-f", "dining", "-m", script("valid.json"), "--json"])
    assert result.exit_code == 0, result.stderr
    made = json.loads(result.stdout)
    assert Path(made["path"]).read_text().startswith("def dining_table_layout")
    listed = json.loads(runner.invoke(app, ["induce", "--list", "--json"]).stdout)
    assert [t["key"] for t in listed] == [made["key"]]


def test_eval_with_an_llm_planner_reports_its_usage(tmp_path):
    result = runner.invoke(app, ["eval", "-f", "study", "--case", "2", "--seeds", "1",
                                 "-p", "offline", "-p", "setitup",
                                 "-m", script("study_case2.json"), "--candidates", "4",
                                 "--out", str(tmp_path)])
    assert result.exit_code == 0, result.stderr
    report = (tmp_path / "results.md").read_text()
    assert "setitup, setitup planner (measured)" in report
    assert "## Language-model usage" in report
    rows = (tmp_path / "runs.csv").read_text().splitlines()
    assert len(rows) == 3 and "script:study_case2.json" in rows[2]
