"""``setitup families list | show NAME``."""

from __future__ import annotations

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from setitup import api

from .common import JSON_OPTION, emit_json, errors_as_messages, print_list, warn_plugin_errors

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
    print_list(f"{len(rows)} task families",
               ["name", "aliases", "table", "description", "plugin"],
               [[r["name"], ", ".join(r["aliases"]),
                 f"{r['table']['length']} x {r['table']['depth']}", r["description"],
                 r["distribution"] or "?"] for r in rows])


@app.command("show")
@errors_as_messages
def show(name: str = typer.Argument(..., help="family name or alias, e.g. dining"),
         json_out: bool = JSON_OPTION,
         relations: bool = typer.Option(True, help="list each training example's relations")
         ) -> None:
    """A family's sketch, table, object catalog and training examples with their relations."""
    data = api.family_summary(name)
    if json_out:
        emit_json(data)
        return
    out = Console(highlight=False)
    out.print(f"[bold]{data['name']}[/] (aliases: {', '.join(data['aliases']) or '-'}; "
              f"plugin {data['distribution']})")
    out.print(data["description"])
    out.print(f"table: {data['table']['length']} x {data['table']['depth']}\n")
    out.rule("program sketch")
    out.print(escape(data["sketch"]))
    cat = Table(title=f"catalog: {len(data['catalog'])} categories")
    for col in ("category", "size", "height", "render", "role", "aliases"):
        cat.add_column(col)
    for e in data["catalog"]:
        cat.add_row(e["category"], f"{e['size'][0]} x {e['size'][1]}", str(e["height"]),
                    e["render"], e["role"], ", ".join(e["aliases"]))
    out.print(cat)
    out.rule("training examples")
    for ex in data["examples"]:
        out.print(f"[bold]example {ex['index']}[/]: {escape(ex['instruction'])}")
        out.print(f"  objects: {', '.join(ex['objects'])}")
        if relations:
            out.print(f"  {len(ex['relations'])} active relations: " + "; ".join(
                f"{r[0]}({', '.join(r[1:])})" for r in ex["relations"]))
    out.rule("dev test cases")
    for c in data["dev_cases"]:
        out.print(f"[bold]case {c['index']}[/]: {escape(c['instruction'])}")
