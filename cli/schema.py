"""``setitup schema NAME``: the JSON Schema of a document setitup reads or writes."""

from __future__ import annotations

import json
from typing import Any

import typer

from .common import errors_as_messages, fail


def schemas() -> dict[str, tuple[str, Any]]:
    """Name -> (what it is, the pydantic model and the schema mode)."""
    from setitup.document import LayoutDocument
    from setitup.models import Scene
    from setitup.request import Request, wish_kinds_schema

    return {
        "request": ("the request model: arrange/plan --request, request on POST /plan and "
                    "/arrange, a plan's request (docs/request.md)",
                    lambda: wish_kinds_schema(Request.model_json_schema())),
        "layout": ("the layout document: layout.json, arrange --json, POST /arrange "
                   "(docs/layout-format.md)", lambda: LayoutDocument.model_json_schema(
                       mode="serialization")),
        "scene": ("a scene file: arrange --scene, the objects of --from",
                  lambda: Scene.model_json_schema()),
    }


def schema_of(name: str) -> dict[str, Any]:
    """The JSON Schema published under ``name`` (``setitup schema NAME``)."""
    known = schemas()
    if name not in known:
        raise KeyError(name)
    schema = known[name][1]()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    return schema


@errors_as_messages
def schema(
    name: str = typer.Argument(..., help="request, layout or scene"),
) -> None:
    """Print the JSON Schema of a document: the request model (request), the layout
    document (layout) or a scene file (scene)."""
    try:
        typer.echo(json.dumps(schema_of(name), indent=2))
    except KeyError:
        fail(f"no schema {name!r}: choose from {', '.join(schemas())}")
