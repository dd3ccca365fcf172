"""``setitup planners list``."""

from __future__ import annotations

import typer

from setitup import api

from .common import JSON_OPTION, emit_json, errors_as_messages, print_list, warn_plugin_errors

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
    print_list(f"{len(rows)} planners",
               ["name", "needs --model", "output", "description", "plugin"],
               [[r["name"], "yes" if r["needs_model"] else "no",
                 "poses" if r["places_objects"] else "relations", r["description"],
                 r["distribution"] or "?"] for r in rows])
