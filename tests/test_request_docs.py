"""docs/request.md against the request model: its examples arrange with every part met, it
names every field and wish kind, and its examples satisfy ``setitup schema request``."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from setitup.request import WISH_KINDS, ExplicitRelation, Person, Request, Wish
from setitup_cli.app import app

PAGE = Path(__file__).resolve().parents[1] / "docs" / "request.md"
runner = CliRunner()

#: ``<!-- instruction: ... -->`` (optional), ``<!-- example: FAMILY OBJECTS -->``, then a
#: fenced json or yaml block.
EXAMPLE = re.compile(
    r"^(?:<!-- *instruction: *(?P<instruction>[^\n]*?) *-->\n)?"
    r"<!-- *example: *(?P<family>\S+) +(?P<objects>\S+) *-->\n"
    r"```(?P<lang>json|yaml)\n(?P<body>.*?)\n```", re.S | re.M)


@dataclass
class Example:
    family: str
    objects: str
    instruction: str | None
    lang: str
    body: str

    @property
    def data(self) -> dict:
        return json.loads(self.body) if self.lang == "json" else yaml.safe_load(self.body)


def examples() -> list[Example]:
    text = PAGE.read_text(encoding="utf-8")
    found = [Example(m["family"], m["objects"], m["instruction"], m["lang"], m["body"])
             for m in EXAMPLE.finditer(text)]
    markers = re.findall(r"^<!-- *example:", text, re.M)
    assert len(found) == len(markers), "an example marker not followed by its block"
    return found


def test_the_page_has_exactly_three_examples():
    assert len(examples()) == 3


@pytest.mark.slow
def test_every_example_on_the_request_page_arranges_with_every_part_met(tmp_path):
    found = examples()
    assert len(found) == 3
    for i, ex in enumerate(found):
        path = tmp_path / f"request_{i}.{ex.lang}"
        path.write_text(ex.body, encoding="utf-8")
        args = ["arrange", "--family", ex.family, "--objects", ex.objects, "--request",
                str(path), "--out", str(tmp_path / f"out_{i}"), "--no-render", "--json"]
        if ex.instruction:
            args += ["--instruction", ex.instruction]
        result = runner.invoke(app, args)
        assert result.exit_code == 0, (ex.family, result.stderr)
        doc = json.loads(result.stdout)
        report = doc["report"]
        assert report["status"] == "ok", (ex.family, report["failed"], report["collisions"])
        assert report["wishes"] and all(w["held"] for w in report["wishes"]), report["wishes"]
        asked, got = ex.data, doc["request"]
        assert len(got["people"] or []) == len(asked.get("people") or []), got["people"]
        for person in asked.get("people") or []:
            assert any(p["name"] == person["name"] and p["source"] == "request"
                       for p in got["people"]), (person, got["people"])
        given = [w for w in got["wishes"] if w["source"] == "request"]
        assert [(w["kind"], w["objects"], w["targets"], w["parameters"]) for w in given] == [
            (w["kind"], w["objects"], w.get("targets", []), w.get("parameters", {}))
            for w in asked.get("wishes", [])]
        wanted = [str(ExplicitRelation.model_validate(r)) for r in asked.get("relations", [])]
        assert [str(ExplicitRelation.model_validate(r)) for r in got["relations"]
                if r["source"] == "request"] == wanted
        if ex.instruction:  # a merge: the prose keeps the wishes on objects not re-placed
            placed = {o for w in asked.get("wishes", []) for o in w["objects"]}
            prose = [w for w in got["wishes"] if w["source"] == "prose"]
            assert prose and not any(set(w["objects"]) & placed for w in prose)


def test_the_request_page_names_every_field_and_wish_kind():
    text = PAGE.read_text(encoding="utf-8")
    names = {*Request.model_fields, *Person.model_fields, *Wish.model_fields,
             *ExplicitRelation.model_fields, *WISH_KINDS}
    missing = sorted(n for n in names if f"`{n}`" not in text)
    assert not missing, f"docs/request.md does not name {missing}"


def test_the_wish_kind_table_agrees_with_wish_kinds():
    rows = {}
    for line in PAGE.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0].strip("`") in WISH_KINDS:
            rows[cells[0].strip("`")] = cells
    assert list(rows) == list(WISH_KINDS)
    for name, (_, _, targets, parameters) in rows.items():
        spec = WISH_KINDS[name]
        assert targets.startswith(str(spec.targets)), (name, targets)
        assert ("people" in targets) == spec.people, (name, targets)
        for p in spec.parameters:
            assert f"`{p}`" in parameters, (name, p)


def _schema() -> dict:
    result = runner.invoke(app, ["schema", "request"])
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)


def test_the_schema_command_prints_a_valid_json_schema_the_examples_satisfy():
    jsonschema = pytest.importorskip("jsonschema")
    schema = _schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    assert set(schema["$defs"]["Wish"]["properties"]["kind"]["x-kinds"]) == set(WISH_KINDS)
    for ex in examples():
        errors = [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(ex.data)]
        assert not errors, (ex.family, errors)
        Request.model_validate(ex.data)


def test_the_schema_takes_the_short_forms_of_a_relation():
    jsonschema = pytest.importorskip("jsonschema")
    request = {"relations": ["away_from(seasoning_1, glass_1, 0.6)",
                             ["left_of", "fork_1", "serving_plate_1"]]}
    Request.model_validate(request)
    jsonschema.Draft202012Validator(_schema()).validate(request)
