"""``--request FILE`` and ``--relation`` on ``setitup plan`` and ``arrange``: a plan's request
given back plans the same; a structured request arranges with every part met, through the
CLI and the Python API alike; a bad one is one line naming it, exit 2."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from setitup_cli.app import app

runner = CliRunner()
OBJECTS = ("serving_plate_1,serving_plate_2,serving_plate_3,fork_1,fork_2,fork_3,knife_1,"
           "knife_2,knife_3,glass_1,glass_2,glass_3,medium_plate_1,seasoning_1")
#: Three people (one left-handed, named, at a given seat), two placement wishes and one
#: distance relation.
THREE = {"version": 1,
         "people": [{"name": "me", "speaker": True},
                    {"name": "Sam", "handedness": "left", "seat": "back"},
                    {"name": "Ana"}],
         "wishes": [{"kind": "centre", "objects": ["medium_plate_1"]},
                    {"kind": "end", "objects": ["seasoning_1"], "parameters": {"side": "right"}}],
         "relations": ["away_from(seasoning_1, glass_1, 0.6)"]}


def _plan(*args: str):
    result = runner.invoke(app, ["plan", "-f", "dining", "-o", OBJECTS, "--json", *args])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_a_plans_request_saved_and_given_back_without_prose_plans_the_same(tmp_path):
    read = _plan("-i", "Dinner for three; Sam is left-handed. The salt at the right end, "
                 "and the shared plate in the middle please.")
    saved = tmp_path / "request.json"
    saved.write_text(json.dumps(read["request"]))
    again = _plan("--request", str(saved))
    assert sorted(map(str, again["relations"])) == sorted(map(str, read["relations"]))
    whole = tmp_path / "plan.json"  # the whole plan --json output works as well
    whole.write_text(json.dumps(read))
    assert sorted(map(str, _plan("--request", str(whole))["relations"])) == sorted(
        map(str, read["relations"]))


def test_a_yaml_request_beside_prose_overrides_it_and_the_report_says_from_where(tmp_path):
    path = tmp_path / "fix.yaml"
    path.write_text("people:\n  - {name: me, speaker: true, handedness: left}\n"
                    "  - name: Ana\n")
    result = runner.invoke(app, ["plan", "-f", "dining", "-o", OBJECTS, "-i",
                                 "dinner for three, the salt in the middle",
                                 "--request", str(path), "--relation",
                                 "left_of(glass_2, serving_plate_2)"])
    assert result.exit_code == 0, result.output
    assert "request: 2 people from the request; 1 wish from the prose; 1 relation from " \
           "--relation" in " ".join(result.stdout.split())
    plan = _plan("-i", "dinner for three, the salt in the middle", "--request", str(path))
    assert [(p["name"], p["handedness"]) for p in plan["request"]["people"]] == [
        ("me", "left"), ("Ana", "right")]
    assert len(plan["understanding"]["seats"]) == 2


@pytest.mark.parametrize("relation, message", [
    ("leftof(fork_1, knife_1)", "--relation leftof(fork_1, knife_1): no relation 'leftof'"),
    ("left_of(fork_1)", "--relation left_of(fork_1): left_of is binary"),
    ("left_of(fork_1, spoon_9)", "no object 'spoon_9' in the scene"),
    ("left_of(fork_1, knife_1, 0.3)", "left_of takes no value"),
    ("away_from(fork_1, knife_1, 7)", "out of range"),
    ("left_of fork_1", "is not NAME(object, ...[, value])"),
])
def test_a_wrong_relation_option_is_one_line_naming_it_exit_2(relation, message):
    for command in ("plan", "arrange"):
        result = runner.invoke(app, [command, "-f", "dining", "-o", OBJECTS, "-i", "dinner",
                                     "--relation", relation, "--no-render"][
            :None if command == "arrange" else -1])
        assert result.exit_code == 2, result.output
        lines = [x for x in result.stderr.splitlines() if x.strip()]
        assert len(lines) == 1 and message in lines[0] and "Traceback" not in result.output


@pytest.mark.parametrize("body, message", [
    ({"people": [{"name": "me"}], "wishes": [{"kind": "reach", "objects": ["glass_1"],
                                              "people": ["Bob"]}]},
     "wishes[0].people[0]: no person 'Bob'"),
    ({"wishes": [{"kind": "float", "objects": ["glass_1"]}]}, "no wish kind 'float'"),
    ({"wishes": [{"kind": "half", "objects": ["glas_1"], "parameters": {"half": "left"}}]},
     "wishes[0].objects[0]: no object 'glas_1'"),
    ({"wishes": [{"kind": "clock", "objects": ["glass_1"], "targets": ["fork_1"],
                  "parameters": {"hour": 0}}]}, "out of range 1..12"),
    ({"people": [{"name": "me", "hand": "left"}]}, "people[0].hand"),
])
def test_a_bad_request_file_is_one_line_naming_the_field_exit_2(tmp_path, body, message):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(body))
    result = runner.invoke(app, ["plan", "-f", "dining", "-o", OBJECTS, "--request", str(path)])
    assert result.exit_code == 2, result.output
    assert message in result.stderr and "Traceback" not in result.output
    assert len([x for x in result.stderr.splitlines() if x.strip()]) == 1


@pytest.mark.slow
def test_a_structured_request_arranges_with_every_part_met_by_cli_and_api_alike(tmp_path):
    import setitup

    path = tmp_path / "three.json"
    path.write_text(json.dumps(THREE))
    result = runner.invoke(app, ["arrange", "-f", "dining", "-o", OBJECTS, "--request",
                                 str(path), "--out", str(tmp_path / "out"), "--no-render",
                                 "--json"])
    assert result.exit_code == 0, result.output
    cli = json.loads(result.stdout)
    api = setitup.arrange(family="dining", objects=OBJECTS.split(","),
                          request=THREE).document()
    for doc in (cli, api):
        assert doc["report"]["status"] == "ok"
        assert {w["kind"] for w in doc["report"]["wishes"]} >= {"centre", "end", "relation",
                                                               "seat", "handedness"}
        assert all(w["held"] for w in doc["report"]["wishes"])
    assert cli["relations"] == api["relations"] and cli["request"] == api["request"]
    assert [o["pose"] for o in cli["objects"]] == [o["pose"] for o in api["objects"]]


def test_a_request_file_that_is_missing_or_neither_json_nor_yaml_is_one_line(tmp_path):
    missing = runner.invoke(app, ["plan", "-f", "dining", "-o", OBJECTS, "--request",
                                  str(tmp_path / "nope.json")])
    bad = tmp_path / "bad.yaml"
    bad.write_text("people: [unclosed\n")
    broken = runner.invoke(app, ["plan", "-f", "dining", "-o", OBJECTS, "--request", str(bad)])
    for result, message in ((missing, "cannot read"), (broken, "neither JSON nor YAML")):
        assert result.exit_code == 2 and message in result.stderr
        assert len([x for x in result.stderr.splitlines() if x.strip()]) == 1
