"""``setitup families list | show NAME``."""

from __future__ import annotations

import typer
from rich.table import Table

from cli.common import JSON_OPTION, console, emit_json, errors_as_messages, warn_plugin_errors
from setitup import api

app = typer.Typer(help="Task families: the kinds of scene setitup knows how to arrange.",
                  no_args_is_help=True)


def _describe(family) -> dict:
    owner = api.registry().owner("task family", family.name)
    return {
        "name": family.name,
        "aliases": list(family.aliases),
        "description": family.description,
        "table": family.table.model_dump(),
        "distribution": owner.distribution if owner else None,
    }


@app.command("list")
@errors_as_messages
def list_families(json_out: bool = JSON_OPTION) -> None:
    """Every registered task family."""
    warn_plugin_errors()
    rows = [_describe(f) for f in api.registry().families.values()]
    if json_out:
        emit_json(rows)
        return
    table = Table(title=f"{len(rows)} task families")
    for col in ("name", "aliases", "table", "description", "plugin"):
        table.add_column(col)
    for r in rows:
        table.add_row(r["name"], ", ".join(r["aliases"]),
                      f"{r['table']['length']} x {r['table']['depth']}", r["description"],
                      r["distribution"] or "?")
    console.print(table)


@app.command("show")
@errors_as_messages
def show(name: str = typer.Argument(..., help="family name or alias, e.g. dining"),
         json_out: bool = JSON_OPTION) -> None:
    """A task family's table and description."""
    data = _describe(api.registry().family(name))
    if json_out:
        emit_json(data)
        return
    console.print(f"[bold]{data['name']}[/] (aliases: {', '.join(data['aliases']) or '-'})")
    console.print(data["description"])
    console.print(f"table: {data['table']['length']} x {data['table']['depth']}")
