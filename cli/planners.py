"""``setitup planners list``."""

from __future__ import annotations

import typer
from rich.table import Table

from cli.common import JSON_OPTION, console, emit_json, errors_as_messages, warn_plugin_errors
from setitup import api

app = typer.Typer(help="Planners: from a request to relations (or poses).",
                  no_args_is_help=True)


@app.command("list")
@errors_as_messages
def list_planners(json_out: bool = JSON_OPTION) -> None:
    """Every registered planner."""
    warn_plugin_errors()
    rows = api.planner_catalog()
    if json_out:
        emit_json(rows)
        return
    table = Table(title=f"{len(rows)} planners")
    for col in ("name", "needs --model", "output", "description", "plugin"):
        table.add_column(col)
    for r in rows:
        table.add_row(r["name"], "yes" if r["needs_model"] else "no",
                      "poses" if r["places_objects"] else "relations", r["description"],
                      r["distribution"] or "?")
    console.print(table)
