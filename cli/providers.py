"""``setitup providers list``."""

from __future__ import annotations

import typer

from setitup import api

from .common import JSON_OPTION, emit_json, errors_as_messages, print_list, warn_plugin_errors

app = typer.Typer(help="LLM providers the planner can use.", no_args_is_help=True)


@app.command("list")
@errors_as_messages
def list_providers(json_out: bool = JSON_OPTION) -> None:
    """Every registered LLM provider."""
    warn_plugin_errors()
    reg = api.registry()
    rows = []
    for name, provider in reg.providers.items():
        owner = reg.owner("LLM provider", name)
        rows.append({"name": name, "description": provider.description,
                     "offline": provider.offline,
                     "distribution": owner.distribution if owner else None})
    if json_out:
        emit_json(rows)
        return
    print_list(f"{len(rows)} LLM providers", ["name", "offline", "description", "plugin"],
               [[r["name"], "yes" if r["offline"] else "no", r["description"],
                 r["distribution"] or "?"] for r in rows])
