"""The layout document's model: built in one place, its JSON Schema published, and a
document that contradicts itself refused."""

from __future__ import annotations

import json

import pytest
from pydantic import ValidationError
from typer.testing import CliRunner

from setitup.document import LayoutDocument
from setitup_cli.app import app

DOC = {
    "format": "setitup-layout/1", "family": "dining_table", "instruction": "dinner for one",
    "table": {"length": 3.0, "depth": 2.0},
    "objects": [{"name": "plate", "size": [0.3, 0.3], "pose": [1.5, 0.3, 0.0]},
                {"name": "fork", "size": [0.05, 0.2], "pose": [1.2, 0.3, 0.0]}],
    "relations": [["left_of", "fork", "plate"]],
    "report": {"status": "ok", "satisfied": 1, "total": 1, "failed": [], "collisions": [],
               "off_table": [], "planner": "offline", "seed": 0, "candidates": 16,
               "relations": [{"relation": ["left_of", "fork", "plate"], "holds": True,
                              "violation": 0.0, "margin": 0.05}]},
}


def test_a_consistent_document_validates_and_round_trips():
    doc = LayoutDocument.model_validate(DOC)
    assert doc.report.relations[0].relation.objects == ["fork", "plate"]
    again = LayoutDocument.model_validate(doc.model_dump())
    assert again == doc


@pytest.mark.parametrize(("change", "message"), [
    ({"collisions": [{"objects": ["plate", "fork"], "depth": 0.01}]}, "status 'ok' but"),
    ({"satisfied": 0}, "satisfied 0 but 1"),
    ({"failed": [["left_of", "fork", "plate"]]}, "failed is not"),
])
def test_a_document_that_contradicts_itself_is_refused(change, message):
    bad = json.loads(json.dumps(DOC))
    bad["report"] |= change
    with pytest.raises(ValidationError, match=message):
        LayoutDocument.model_validate(bad)


def test_an_arrangements_document_is_its_model_dumped(registry):
    import setitup

    a = setitup.arrange(family="dining", instruction="dinner for one", candidates=2,
                        objects=["serving_plate_1", "fork_1"], registry=registry)
    assert LayoutDocument.model_validate(a.document()).model_dump() == a.document()


def test_schema_layout_prints_the_json_schema_and_an_unknown_name_is_one_line():
    runner = CliRunner()
    ok = runner.invoke(app, ["schema", "layout"])
    schema = json.loads(ok.stdout)
    assert ok.exit_code == 0 and schema["title"] == "LayoutDocument"
    assert schema["properties"]["format"]["const"] == "setitup-layout/1"
    bad = runner.invoke(app, ["schema", "nope"])
    assert bad.exit_code == 2 and "choose from request, layout" in bad.output


def test_docs_layout_format_names_every_field_of_the_document():
    """docs/layout-format.md is checked against the model: every field of the document, its
    objects and its report appears there, so a field added to the model is documented."""
    from pathlib import Path

    from setitup.document import DocumentObject, LayoutReportDocument

    text = (Path(__file__).resolve().parents[1] / "docs" / "layout-format.md").read_text()
    missing = [f"{model.__name__}.{name}"
               for model in (LayoutDocument, DocumentObject, LayoutReportDocument)
               for name in model.model_fields if f'"{name}"' not in text
               and f"`{name}`" not in text]
    assert missing == []
