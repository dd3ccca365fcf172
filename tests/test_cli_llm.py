"""The LLM-planner commands: planners list, plan/arrange/eval with --planner/--model, induce,
logs. Models are ``script:`` files (hand-written, see tests/planning/scripts/README.md)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from setitup_cli.app import app

pytestmark = pytest.mark.integration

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


MOCK = json.dumps([["near_front_edge", "serving_plate_1"], ["left_of", "fork_1", "serving_plate_1"],
                   ["right_of", "knife_1", "serving_plate_1"], ["right_of", "glass_1", "knife_1"]])
MOCKED = ["-m", "gpt-4o-mini", "--llm-option", "mock_response=" + json.dumps(MOCK)]


@pytest.fixture
def fake_key(monkeypatch):
    pytest.importorskip("litellm")
    monkeypatch.setenv("OPENAI_API_KEY", "sk-fake-for-tests-000000")


def _one_line_error(result, code: int = 2) -> str:
    assert result.exit_code == code, (result.exit_code, result.stderr)
    assert "Traceback" not in result.stdout + result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:"), result.stderr
    return lines[0]


def test_max_cost_stops_before_a_call_that_could_pass_it(fake_key):
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", *MOCKED, "--max-cost", "0.000001"])
    line = _one_line_error(result)
    assert "--max-cost $1e-06 would be passed by the next call" in line
    assert json.loads(runner.invoke(app, ["logs", "list", "--json"]).stdout) == []


def test_an_unusable_cache_location_is_exit_2_with_one_line(fake_key, tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("SETITUP_CACHE_DIR", str(blocker / "cache"))
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", *MOCKED])
    assert "cannot be used" in _one_line_error(result)


def test_a_locked_log_is_exit_2_with_one_line(fake_key, monkeypatch):
    import sqlite3

    from setitup.llm import store as stores

    runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                        "-p", "setitup", *MOCKED])
    monkeypatch.setattr(stores, "BUSY_TIMEOUT", 0.05)
    holder = sqlite3.connect(stores.Store().log_path, isolation_level=None)
    holder.execute("BEGIN EXCLUSIVE")
    try:
        result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for two", "-o", OBJ,
                                     "-p", "setitup", *MOCKED])
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    assert "database is locked" in _one_line_error(result)


def test_a_corrupt_template_metadata_file_is_exit_2_with_one_line(fake_key):
    from setitup.planning.induction import templates_dir

    args = ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ, "-p", "setitup", *MOCKED]
    assert runner.invoke(app, args).exit_code == 0
    (meta,) = templates_dir().glob("*/*.json")
    meta.write_text("{\"family\": ")
    assert "metadata cannot be read" in _one_line_error(runner.invoke(app, args))


def test_a_non_finite_pose_is_exit_2_with_one_line(tmp_path):
    poses = ('{"serving_plate_1": [1e999, 0.35, 0], "fork_1": [1.1, 0.3, 0], '
             '"knife_1": [1.9, 0.3, 0], "glass_1": [2.2, 0.4, 0]}')
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps(["summary", poses, poses]))
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "direct-llm", "-m", f"script:{answers}"])
    assert "no pose for serving_plate_1" in _one_line_error(result)


def test_terminal_escapes_in_a_models_answer_never_reach_the_terminal(tmp_path):
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps(["# template \x1b[2J", "\x1b[2J\x1b]0;owned\x07 no list"] * 3))
    result = runner.invoke(app, ["plan", "-f", "dining", "-i", "table for one", "-o", OBJ,
                                 "-p", "setitup", "-m", f"script:{answers}"])
    assert result.exit_code == 1 and "holds no relation list" in result.stdout
    rows = json.loads(runner.invoke(app, ["logs", "list", "--json"]).stdout)
    shown = runner.invoke(app, ["logs", "show", str(rows[0]["id"])])
    for text in (result.stdout, result.stderr, shown.stdout):
        assert "\x1b" not in text and "\x07" not in text


def test_eval_with_two_workers_induces_each_template_once(fake_key, tmp_path):
    result = runner.invoke(app, ["eval", "-f", "study", "--case", "1", "--case", "2",
                                 "--case", "3", "--seeds", "1", "-p", "setitup", *MOCKED,
                                 "--candidates", "2", "--workers", "2",
                                 "--out", str(tmp_path)])
    assert result.exit_code == 0, result.stderr
    from setitup.llm.store import Store

    inductions = Store().logs(100, purpose="induction")
    assert len(inductions) == 1 and inductions[0]["cached"] == 0
    assert len((tmp_path / "runs.csv").read_text().splitlines()) == 4


def test_max_cost_stops_a_batch_and_a_rerun_goes_on(fake_key, tmp_path):
    lines = [{"id": f"r{i}", "family": "dining", "instruction": "table for one",
              "objects": OBJ.split(","), "planner": "setitup", "model": "gpt-4o-mini"}
             for i in range(3)]
    requests = tmp_path / "requests.jsonl"
    requests.write_text("\n".join(json.dumps(line) for line in lines) + "\n")
    args = ["batch", str(requests), "--out", str(tmp_path / "out"), "--no-render",
            "--llm-option", "mock_response=" + json.dumps(MOCK)]
    result = runner.invoke(app, [*args, "--max-cost", "0.000001"])
    assert result.exit_code == 2 and "Traceback" not in result.stderr
    assert result.stderr.strip().splitlines()[-1].startswith("error: the batch stopped: "
                                                             "--max-cost $1e-06 would be")
    records = (tmp_path / "out" / "results.jsonl").read_text().splitlines()
    assert len(records) == 1 and json.loads(records[0])["stopped"] == "max-cost"
    again = runner.invoke(app, [*args, "--json"])
    assert again.exit_code == 0, again.stderr
    assert json.loads(again.stdout)["counts"] == {"ok": 3}


def test_max_cost_stops_an_evaluation_with_one_line(fake_key, tmp_path):
    result = runner.invoke(app, ["eval", "-f", "study", "--case", "1", "--seeds", "1",
                                 "-p", "setitup", *MOCKED, "--candidates", "2",
                                 "--max-cost", "0.000001", "--out", str(tmp_path)])
    assert "--max-cost $1e-06 would be passed" in _one_line_error(result)


def test_eval_with_a_scripted_model_induces_each_family_once_for_the_command(tmp_path):
    """A script's answers are not cached, so each request used to induce the rule template
    again; the command's session (``llm.session``) induces it once and runs the script on:
    the template, then one binding per run."""
    from setitup.llm.store import Store

    template, binding = json.loads((SCRIPTS / "study_case2.json").read_text())
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps([template, binding, binding, binding]))
    result = runner.invoke(app, ["eval", "-f", "study", "--case", "2", "--seeds", "3",
                                 "-p", "setitup", "-m", f"script:{answers}",
                                 "--candidates", "2", "--out", str(tmp_path / "out")])
    assert result.exit_code == 0, result.stderr
    logged = [row for row in Store().logs(100) if "answers.json" in row["model"]]
    assert [row["purpose"] for row in logged].count("induction") == 1
    assert [row["purpose"] for row in logged].count("binding") == 3
    rows = (tmp_path / "out" / "runs.csv").read_text().splitlines()
    assert len(rows) == 4
    assert all(int(r["input_tokens"]) > 0 for r in csv.DictReader(rows))  # estimated


def test_the_logged_prompts_carry_one_output_contract_and_no_other_familys_notes(tmp_path):
    """What a model was actually sent, read back from ``setitup logs``: the study desk's
    binding prompt names no diner and asks for one output format only."""
    template, binding = json.loads((SCRIPTS / "study_case2.json").read_text())
    answers = tmp_path / "answers.json"  # enough for every self-reflection round
    answers.write_text(json.dumps([template, *[binding] * 4]))
    result = runner.invoke(app, ["plan", "-f", "study", "-i", "I am left-handed",
                                 "-o", "laptop,mouse,mug,lamp", "-p", "setitup",
                                 "-m", f"script:{answers}", "--json"])
    assert result.exit_code in (0, 1), result.stderr
    listed = json.loads(runner.invoke(app, ["logs", "list", "--json", "-n", "5"]).stdout)
    binding = next(r for r in listed if r["purpose"] == "binding")
    shown = runner.invoke(app, ["logs", "show", str(binding["id"]), "--json"])
    sent = json.loads(shown.stdout)
    messages = json.loads(sent["messages"])
    text = "\n".join(m["content"] for m in messages)
    assert "diner" not in text.lower() and "back-edge" not in text
    last = messages[-1]["content"]
    assert last.count("End your answer with the final list") == 1
    assert sent.get("schema") is None  # a script follows no schema: the text format alone
