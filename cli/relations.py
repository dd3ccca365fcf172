"""``setitup relations list | show NAME | check SCENE.json``."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console

from setitup import api

from .common import (
    JSON_OPTION,
    clean,
    console,
    emit_json,
    errors_as_messages,
    print_list,
    warn_plugin_errors,
)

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
    print_list(f"{len(catalog)} relations", ["name", "arity", "description", "plugin"],
               [[r["name"], r["arity_text"], r["description"], r["distribution"] or "?"]
                for r in catalog])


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
    out = Console(highlight=False)
    out.print(f"[bold]{clean(info.name)}[/]({clean(args)})  — {clean(str(info.arity))}"
              + (", symmetric" if info.symmetric else ""))
    out.print(f"[dim]from {clean(owner.distribution if owner else '?')}[/]")
    out.print(f"\n[bold]description[/] (LLM prompt): {clean(info.description)}")
    out.print(f"\n[bold]rule[/]: {clean(info.rule)}")
    if info.thresholds:
        out.print("\n[bold]thresholds[/] (paper's 3x2 table units; x scaled by length/3, "
                  "y by depth/2):")
        for key, value in info.thresholds.items():
            out.print(f"  {clean(key)} = {value}")
    out.print(f"\n[bold]weights[/]: {clean(_weights_line(relation.name, status))}")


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
