import json

import pytest
from typer.testing import CliRunner

from setitup_cli.app import app

runner = CliRunner()


def test_version():
    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0 and result.stdout.startswith("setitup ")


def test_plugins_json_lists_the_builtin_distributions():
    result = runner.invoke(app, ["plugins", "--json"])
    assert result.exit_code == 0
    records = json.loads(result.stdout)["plugins"]
    dists = {r["distribution"] for r in records}
    assert {"setitup-relations", "setitup-families", "setitup-providers"} <= dists
    assert all(r["error"] is None for r in records)


def test_bad_command_exits_non_zero():
    assert runner.invoke(app, ["no-such-command"]).exit_code != 0
    assert runner.invoke(app, ["relations", "show", "no_such_relation"]).exit_code == 2


def test_unknown_relation_is_a_one_line_error():
    result = runner.invoke(app, ["relations", "show", "leftof"])
    assert result.exit_code == 2
    assert "unknown relation 'leftof'" in result.stderr
    assert "Traceback" not in result.stderr


def test_relations_list_json_has_every_registered_relation_with_arity_and_description(
        registry):
    result = runner.invoke(app, ["relations", "list", "--json"])
    rows = json.loads(result.stdout)
    assert [r["name"] for r in rows] == list(registry.relations)
    assert all(r["description"] and r["arity"]["min"] >= 1 for r in rows)


@pytest.mark.parametrize(("command", "name"), [
    (["relations", "list"], "sorted"), (["families", "list"], "dining_table"),
    (["planners", "list"], "direct-llm"), (["providers", "list"], "litellm")])
def test_listings_are_data_on_stdout_one_line_per_row(command, name, monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")
    result = runner.invoke(app, command)
    assert result.exit_code == 0
    lines = [line for line in result.stdout.splitlines() if line.split()[:1] == [name]]
    assert len(lines) == 1 and len(lines[0]) <= 80
    assert name not in result.stderr
    as_json = json.loads(runner.invoke(app, [*command, "--json"]).stdout)
    assert name in {r["name"] for r in as_json}


def test_relations_show_prints_rule_and_thresholds():
    result = runner.invoke(app, ["relations", "show", "left_of"])
    assert result.exit_code == 0
    assert "CLOSE_GAP = 0.2" in result.stdout and "Y_OVERLAP" in result.stdout


def test_relations_check_on_a_scene_file(tmp_path):
    scene = {"table": {"length": 3.0, "depth": 2.0}, "objects": [
        {"name": "fork_1", "category": "fork", "size": [0.09, 0.44], "pose": [1.185, 0.32, 0.0],
         "extra": "ignored"},
        {"name": "plate_1", "size": [0.36, 0.36], "pose": [1.5, 0.32, 0.0]}]}
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene))
    result = runner.invoke(app, ["relations", "check", str(path), "--json"])
    assert result.exit_code == 0, result.stderr
    active = json.loads(result.stdout)
    assert ["left_of", "fork_1", "plate_1"] in active
    assert ["right_of", "plate_1", "fork_1"] in active


def test_relations_check_names_the_bad_part_of_a_file(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"objects": [{"name": "a", "size": [0.1, -1], "pose": [1, 1]}]}))
    result = runner.invoke(app, ["relations", "check", str(path)])
    assert result.exit_code == 2
    assert "objects[0].size[1]" in result.stderr
    path.write_text("{not json")
    result = runner.invoke(app, ["relations", "check", str(path)])
    assert result.exit_code == 2 and "not valid JSON" in result.stderr


def test_relation_from_a_test_plugin_is_listed_next_to_the_builtins(make_plugin):
    from tests.test_registry import relation_plugin

    make_plugin("setitup-far", relation_plugin(), {"setitup.relations": {"far": "setitup_far"}})
    result = runner.invoke(app, ["relations", "list", "--json"])
    rows = {r["name"]: r for r in json.loads(result.stdout)}
    assert rows["far_apart"]["distribution"] == "setitup-far"
    assert "left_of" in rows


def test_broken_plugin_does_not_break_the_tool(make_plugin, registry):
    make_plugin("setitup-broken", "raise RuntimeError('boom')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    result = runner.invoke(app, ["relations", "list", "--json"])
    names = [r["name"] for r in json.loads(result.stdout)]
    assert result.exit_code == 0 and names == list(registry.relations)  # every other loads
    assert "setitup-broken" in result.stderr


def test_plugins_prints_its_table_on_stdout_and_exits_1_when_a_plugin_failed(make_plugin):
    ok = runner.invoke(app, ["plugins"])
    assert ok.exit_code == 0 and "setitup-relations" in ok.stdout
    make_plugin("setitup-broken", "raise RuntimeError('boom')\n",
                {"setitup.relations": {"broken": "setitup_broken"}})
    from setitup.registry import reset_registry

    reset_registry()  # the first command loaded (and cached) the plugins without it
    result = runner.invoke(app, ["plugins"])
    assert result.exit_code == 1
    assert "setitup-broken" in result.stdout and "boom" in result.stdout
    assert "1 plugin(s) failed" in result.stderr


def test_relations_show_reports_where_the_weights_are_and_how_well_they_trained():
    result = runner.invoke(app, ["relations", "show", "sorted", "--json"])
    weights = json.loads(result.stdout)["weights"]
    assert weights["trained"] and weights["directory"].endswith("setitup_sorted/weights")
    assert 0 <= weights["success_rate"] <= 1 and weights["trained_at"]
    assert json.loads(result.stdout)["distribution"] == "setitup-sorted"


def test_relations_show_says_how_to_train_an_untrained_relation(make_plugin):
    from tests.test_registry import relation_plugin

    make_plugin("setitup-far", relation_plugin(), {"setitup.relations": {"far": "setitup_far"}})
    result = runner.invoke(app, ["relations", "show", "far_apart"])
    assert result.exit_code == 0
    text = " ".join(result.stdout.split())
    assert "not trained" in text and "setitup train --relation far_apart" in text


def test_families_and_providers_lists():
    fams = json.loads(runner.invoke(app, ["families", "list", "--json"]).stdout)
    assert {f["name"] for f in fams} == {"study_desk", "coffee_table", "dining_table",
                                         "dressing_table"}
    shown = runner.invoke(app, ["families", "show", "dining", "--json"])
    assert json.loads(shown.stdout)["name"] == "dining_table"
    result = runner.invoke(app, ["providers", "list", "--json"])
    assert result.exit_code == 0 and isinstance(json.loads(result.stdout), list)


def test_committed_relation_docs_match_the_registry():
    from pathlib import Path

    from setitup import api

    committed = Path(__file__).resolve().parents[1] / "docs" / "relations.md"
    assert committed.read_text() == api.relation_docs(), (
        "docs/relations.md is stale: run `setitup relations docs --out docs/relations.md`")


@pytest.mark.slow
def test_train_writes_weights_that_load(tmp_path, monkeypatch):
    from setitup.diffusion import weights

    monkeypatch.setenv("SETITUP_WEIGHTS_DIR", str(tmp_path))
    out = tmp_path / "setitup-relations"
    result = runner.invoke(app, ["train", "--relation", "front_half", "--samples", "300",
                                 "--steps", "20", "--out", str(out)])
    assert result.exit_code == 0, result.stderr
    assert (out / "front_half.safetensors").exists()
    _, meta = weights.load("front_half", {"min": 1, "max": 1}, None,
                           distribution="setitup-relations")
    assert meta.distribution == "setitup-relations" and meta.training["trained_at"]
    assert meta.training["steps"] == 20 and meta.training["seed"] == 0
    assert runner.invoke(app, ["train"]).exit_code == 2


def test_plan_prints_ground_relations_as_json():
    result = runner.invoke(app, ["plan", "--family", "dining", "--instruction",
                                 "dinner for two, side by side", "--objects",
                                 "serving_plate_1,fork_1,serving_plate_2,fork_2", "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["planner"] == "offline" and data["family"] == "dining_table"
    assert ["left_of", "fork_1", "serving_plate_1"] in data["relations"]
    assert ["left_half", "serving_plate_1"] in data["relations"]


def test_plan_with_an_unknown_object_says_how_to_give_its_size():
    result = runner.invoke(app, ["plan", "-f", "coffee", "-i", "tidy up", "-o", "samovar"])
    assert result.exit_code == 2
    assert "samovar:LENGTHxDEPTH" in result.stderr and "Traceback" not in result.stderr


def test_families_show_json_has_sketch_catalog_and_example_relations():
    result = runner.invoke(app, ["families", "show", "study", "--json"])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["sketch"].startswith("def study_desk_layout")
    assert any(e["category"] == "monitor" and e["role"] == "output_device"
               for e in data["catalog"])
    assert len(data["examples"]) == 5 and len(data["dev_cases"]) == 5
    assert ["near_back_edge", "monitor"] in data["examples"][1]["relations"]


def test_families_show_prints_the_sketch_for_humans():
    result = runner.invoke(app, ["families", "show", "dining"])
    assert result.exit_code == 0
    assert "infer_the_number_of_diners" in result.stdout
    assert "example 4" in result.stdout
