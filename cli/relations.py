"""``setitup relations list | show NAME | check SCENE.json``."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.table import Table

from cli.common import JSON_OPTION, console, emit_json, errors_as_messages, warn_plugin_errors
from setitup import api

app = typer.Typer(help="The relation library: list, explain, and check relations in a layout.",
                  no_args_is_help=True)


@app.command("list")
@errors_as_messages
def list_relations(json_out: bool = JSON_OPTION) -> None:
    """Every registered relation type with its arity and description."""
    warn_plugin_errors()
    catalog = api.relation_catalog()
    if json_out:
        emit_json(catalog)
        return
    table = Table(title=f"{len(catalog)} relations")
    table.add_column("name", style="bold")
    table.add_column("arity")
    table.add_column("description")
    table.add_column("plugin")
    for r in catalog:
        table.add_row(r["name"], r["arity_text"], r["description"], r["distribution"] or "?")
    console.print(table)


@app.command("show")
@errors_as_messages
def show(name: str = typer.Argument(..., help="relation name, e.g. left_of"),
         json_out: bool = JSON_OPTION) -> None:
    """A relation's exact rule, thresholds, arity and description."""
    relation = api.registry().relation(name)
    info = relation.info
    owner = api.registry().owner("relation", name)
    status = relation.weights_status()
    if json_out:
        data = info.model_dump()
        data["distribution"] = owner.distribution if owner else None
        data["weights"] = status
        emit_json(data)
        return
    args = ", ".join(info.argument_names) or "..."
    console.print(f"[bold]{info.name}[/]({args})  — {info.arity}"
                  + (", symmetric" if info.symmetric else ""))
    console.print(f"[dim]from {owner.distribution if owner else '?'}[/]")
    console.print(f"\n[bold]description[/] (LLM prompt): {info.description}")
    console.print(f"\n[bold]rule[/]: {info.rule}")
    if info.thresholds:
        console.print("\n[bold]thresholds[/] (paper's 3x2 table units; x scaled by length/3, "
                      "y by depth/2):")
        for key, value in info.thresholds.items():
            console.print(f"  {key} = {value}")
    console.print(f"\n[bold]weights[/]: {_weights_line(relation.name, status)}")


def _weights_line(name: str, status: dict) -> str:
    if not status["trained"]:
        return (f"not trained (searched {', '.join(status['searched'])}); train with "
                f"`setitup train --relation {name}`")
    if status.get("problem"):
        return f"{status['directory']}: {status['problem']}"
    when = status.get("trained_at") or "date not recorded"
    rate = status.get("success_rate")
    success = f"{rate:.1%}" if isinstance(rate, int | float) else "not measured"
    counts = f", object counts {status['object_counts']}" if status.get("object_counts") else ""
    return (f"{status.get('architecture')} denoiser from {status['directory']}; trained {when} "
            f"on {status.get('samples')} samples{counts}, {status.get('steps')} steps, seed "
            f"{status.get('seed')}; single-relation success {success}")


@app.command("check")
@errors_as_messages
def check(scene: Path = typer.Argument(..., help="layout JSON: {table, objects[name, size, "
                                                   "pose]}"),
          json_out: bool = JSON_OPTION) -> None:
    """Print every relation that holds in a posed scene file."""
    warn_plugin_errors()
    active = api.check_scene(scene)
    if json_out:
        emit_json([g.model_dump() for g in active])
        return
    console.print(f"{len(active)} active relations in {scene}:")
    for g in active:
        typer.echo(str(g))


@app.command("docs")
@errors_as_messages
def docs(out: Path | None = typer.Option(None, "--out", help="write Markdown here (default: "
                                                                  "stdout)")) -> None:
    """The exact rule of every relation, as a Markdown page generated from the registry."""
    text = api.relation_docs()
    if out is None:
        typer.echo(text, nl=False)
    else:
        from setitup.io import write_text_atomic

        write_text_atomic(out, text)
        console.print(f"wrote {out}")
