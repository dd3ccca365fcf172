"""``setitup plan``: the ground relations a planner proposes for an instruction and objects."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console

from setitup import api

from .common import (
    API_BASE_OPTION,
    JSON_OPTION,
    LLM_OPTION,
    MAX_COST_OPTION,
    MODEL_OPTION,
    NO_CACHE_OPTION,
    PLANNER_HELP,
    RELATION_OPTION,
    REQUEST_OPTION,
    STRICT_OPTION,
    clean,
    console,
    emit_json,
    errors_as_messages,
    fail,
    llm_settings,
    print_warnings,
    read_request_option,
    request_sources,
    understood,
    warn_plugin_errors,
)


@errors_as_messages
def plan(
    family: str = typer.Option(..., "--family", "-f", help="task family or alias, e.g. dining"),
    instruction: str | None = typer.Option(None, "--instruction", "-i",
                                           help="what the user asked (or give --request)"),
    objects: list[str] = typer.Option(..., "--objects", "-o", help="object names from the "
                                      "family catalog (fork_1, plate_2), name:LxD or "
                                      "name:FILE (a mesh file, docs/meshes.md) for others; "
                                      "comma-separated or repeated"),
    planner: str = typer.Option("offline", "--planner", "-p", help=PLANNER_HELP),
    model: str | None = MODEL_OPTION,
    no_cache: bool = NO_CACHE_OPTION,
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    max_cost: float | None = MAX_COST_OPTION,
    request_file: Path | None = REQUEST_OPTION,
    relation: list[str] = RELATION_OPTION,
    strict: bool = STRICT_OPTION,
    json_out: bool = JSON_OPTION,
) -> None:
    """Propose the relations a layout must satisfy (no poses yet); --json also shows what a
    rule planner understood, and an LLM planner's template, rounds and unresolved problems.

    Exit codes: 0 a plan; 1 an LLM planner left problems unresolved; 2 bad input or an
    unusable model; 3 with --strict, the planner warned about something it did not use.
    """
    warn_plugin_errors()
    settings = llm_settings(api_base, llm_option, max_cost)
    request = read_request_option(request_file, relation)
    if instruction is None and request is None and not relation:
        fail("give --instruction, or a --request file with what is asked")
    with console.status("planning", spinner="dots") as status:
        result = api.plan(family, instruction, objects, planner, model=model,
                          cache=not no_cache, progress=lambda m: status.update(m),
                          llm=settings, request=request, relations=relation)
    if json_out:
        emit_json(result.model_dump(exclude={"scene"}))
        if strict and result.warnings:
            raise typer.Exit(3)
        return
    out = Console(highlight=False)
    out.print(f"[bold]{result.family}[/] planner '{result.planner}': "
              f"{len(result.relations)} relations")
    line = understood(result.understanding)
    if line:
        out.print(f"  {clean(line)}")
    line = request_sources(result.request.model_dump() if result.request else None)
    if line:
        out.print(f"  {clean(line)}")
    for note in result.notes:
        out.print(f"  [dim]{clean(note)}[/]")
    for g in result.relations:
        out.print(f"  {clean(str(g))}")
    if result.poses is not None:
        for name, pose in result.poses.items():
            out.print(f"  {name:<20} x={pose.x:6.3f} y={pose.y:6.3f} theta={pose.theta:6.3f}")
    if result.fallback:
        out.print(f"placed by commonsense fallback: {', '.join(result.fallback)}")
    for r in result.rounds:
        label = "proposal" if r.index == 0 else f"reflection {r.index}"
        out.print(f"{label}: {len(r.relations)} relations, {len(r.problems)} problems")
        for p in r.problems:
            out.print(f"  [yellow]{p.kind}[/]: {clean(p.message)}")
    if result.usage is not None:
        u = result.usage
        out.print(f"LLM {clean(u.model or '?')}: {u.calls} calls ({u.cached_calls} cached, "
                  f"${u.cached_cost_usd:.4f} when made), {u.input_tokens} input + "
                  f"{u.output_tokens} output tokens, ${u.cost_usd:.4f}")
    print_warnings(result.warnings)
    if result.unresolved:
        console.print(f"[bold yellow]unresolved:[/] {len(result.unresolved)} problem(s) left "
                      "after self-reflection: " + clean("; ".join(
                          p.message for p in result.unresolved)), highlight=False)
        raise typer.Exit(1)
    if strict and result.warnings:
        raise typer.Exit(3)
