"""``setitup plan``: the ground relations a planner proposes for an instruction and objects."""

from __future__ import annotations

import typer
from rich.console import Console
from rich.markup import escape

from cli.common import JSON_OPTION, emit_json, errors_as_messages, warn_plugin_errors
from setitup import api


@errors_as_messages
def plan(
    family: str = typer.Option(..., "--family", "-f", help="task family or alias, e.g. dining"),
    instruction: str = typer.Option(..., "--instruction", "-i", help="what the user asked"),
    objects: list[str] = typer.Option(..., "--objects", "-o", help="object names from the "
                                      "family catalog (fork_1, plate_2) or name:LxD for others; "
                                      "comma-separated or repeated"),
    planner: str = typer.Option("offline", help="planner: 'offline' (the family's hand-written "
                                                "rule program, no LLM)"),
    json_out: bool = JSON_OPTION,
) -> None:
    """Propose the relations a layout must satisfy (no poses yet)."""
    warn_plugin_errors()
    result = api.plan(family, instruction, objects, planner)
    if json_out:
        emit_json(result.model_dump())
        return
    out = Console(highlight=False)
    out.print(f"[bold]{result.family}[/] planner '{result.planner}': "
              f"{len(result.relations)} relations")
    for note in result.notes:
        out.print(f"  [dim]{escape(note)}[/]")
    for g in result.relations:
        out.print(f"  {escape(str(g))}")
    if result.fallback:
        out.print(f"placed by commonsense fallback: {', '.join(result.fallback)}")
