"""``setitup providers list``."""

from __future__ import annotations

import typer
from rich.table import Table

from cli.common import JSON_OPTION, console, emit_json, errors_as_messages, warn_plugin_errors
from setitup import api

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
    table = Table(title=f"{len(rows)} LLM providers")
    for col in ("name", "offline", "description", "plugin"):
        table.add_column(col)
    for r in rows:
        table.add_row(r["name"], "yes" if r["offline"] else "no", r["description"],
                      r["distribution"] or "?")
    console.print(table)
