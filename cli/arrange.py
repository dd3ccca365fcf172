"""``setitup arrange``: the main job, from an instruction and objects to a layout and renders."""

from __future__ import annotations

import time
from datetime import datetime
from pathlib import Path

import typer
from rich.console import Console

from setitup.document import LayoutDocument, LayoutReportDocument
from setitup.errors import InvalidInputError

from .common import (
    API_BASE_OPTION,
    DEVICE_OPTION,
    JSON_OPTION,
    LLM_OPTION,
    MAX_COST_OPTION,
    MODEL_OPTION,
    NO_CACHE_OPTION,
    PLANNER_HELP,
    RELATION_OPTION,
    REQUEST_OPTION,
    STRICT_OPTION,
    TIME_BUDGET_OPTION,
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
)
from .execute import show


def _fixed(values: list[str]) -> dict[str, list[float] | None]:
    out: dict[str, list[float] | None] = {}
    for v in values:
        name, sep, pose = v.partition("=")
        name = name.strip()
        if not sep:
            out[name] = None  # keep the pose the scene file gives
            continue
        try:
            nums = [float(p) for p in pose.split(",")]
        except ValueError:
            nums = []
        if len(nums) not in (2, 3):
            raise InvalidInputError(f"--fixed {v!r}: write NAME=x,y[,theta] (table frame)")
        out[name] = nums if len(nums) == 3 else [*nums, 0.0]
    return out


@errors_as_messages
def arrange(
    family: str = typer.Option(..., "--family", "-f", help="task family or alias, e.g. dining"),
    instruction: str | None = typer.Option(None, "--instruction", "-i",
                                           help="what the user asked (default: the family's "
                                                "shipped example request)"),
    objects: list[str] = typer.Option([], "--objects", "-o",
                                      help="catalog names (fork_1), name:LxD, or name:FILE for "
                                           "a mesh (.obj .stl .ply .glb .gltf; FILE@0.001 for a "
                                           "mesh in mm, FILE@y to stand it on its y axis; "
                                           "docs/meshes.md), comma-separated or repeated"),
    scene_file: Path | None = typer.Option(None, "--scene", help="scene JSON (table, objects "
                                           "with sizes or \"mesh\": FILE, optional current "
                                           "poses)"),
    fixed: list[str] = typer.Option([], "--fixed", help="NAME=x,y,theta: keep this object "
                                    "exactly here (repeatable); NAME alone keeps its --scene pose"),
    planner: str = typer.Option("offline", "--planner", "-p", help=PLANNER_HELP),
    model: str | None = MODEL_OPTION,
    no_cache: bool = NO_CACHE_OPTION,
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    max_cost: float | None = MAX_COST_OPTION,
    seed: int = typer.Option(0, help="seed of the sampler"),
    candidates: int = typer.Option(16, min=1, max=256, help="layouts sampled, best kept"),
    time_budget: float | None = TIME_BUDGET_OPTION,
    first_share: float | None = typer.Option(
        None, "--first-share", min=0.01, max=1.0, help="draw a first batch of this share of "
        "the candidates, a full one only where it has no clean candidate (faster, a little "
        "less tidy)"),
    device: str = DEVICE_OPTION,
    out: Path | None = typer.Option(None, "--out", help="output folder (default "
                                    "./setitup-out/<timestamp>)"),
    no_render: bool = typer.Option(False, "--no-render", help="write layout.json only"),
    current_file: Path | None = typer.Option(None, "--from", help="scene JSON with the objects' "
                                             "present poses: the objects to arrange (unless "
                                             "--objects or --scene) and, with --execute, where "
                                             "the robot finds them"),
    execute: bool = typer.Option(False, "--execute", help="then carry the layout out with the "
                                 "simulated Panda (from --from, else from a scramble of the "
                                 "layout with --seed); writes execution.json and frames"),
    request_file: Path | None = REQUEST_OPTION,
    relation: list[str] = RELATION_OPTION,
    strict: bool = STRICT_OPTION,
    export_format: str | None = typer.Option(
        None, "--export", help="then export the layout into OUT/export/ as urdf, mjcf, glb "
        "or usd (setitup export; mjcf and usd need: pip install 'setitup\\[sim]')"),
    json_out: bool = JSON_OPTION,
) -> None:
    """Arrange the objects for the instruction; write layout.json, topdown.png and render.png.

    Exit codes: 0 the request was met; 1 best effort (some relations unmet or objects
    colliding, the best layout was written); 2 bad input or an unusable model; 3 with
    --strict, the planner warned about something it did not use.
    """
    t_start = time.perf_counter()
    from setitup.arrangement import arrange_call
    from setitup.calls import ArrangeCall
    from setitup.registry import get_registry

    t_import = time.perf_counter()
    if export_format is not None:
        from setitup.export import check_format

        export_format = check_format(export_format.lower())  # before the work, not after
    reg = get_registry()
    t_plugins = time.perf_counter()
    for record in reg.errors:
        console.print(f"[yellow]warning:[/] plugin {clean(record.distribution)} not loaded: "
                      f"{clean(str(record.error))}", highlight=False)
    settings = llm_settings(api_base, llm_option, max_cost)
    request = read_request_option(request_file, relation)
    scene, present = _scenes(instruction, objects, scene_file, current_file,
                             asked=request is not None or bool(relation))
    call = ArrangeCall.of(family=family, instruction=instruction, objects=objects or None,
                          scene=scene, fixed=_fixed(fixed) or None, planner=planner, seed=seed,
                          candidates=candidates, model=model, cache=not no_cache,
                          time_budget=time_budget, device=device, first_share=first_share,
                          request=request, relations=relation)
    with console.status("arranging", spinner="dots") as status:
        result = arrange_call(call, reg, progress=lambda m: status.update(m), llm=settings)
        result.timings["import"] = t_import - t_start
        result.timings["plugins"] = t_plugins - t_import
        folder = out or Path("setitup-out") / datetime.now().strftime("%Y%m%d-%H%M%S")
        written = result.save(folder, renders=not no_render,
                              progress=lambda m: status.update(m), started=t_start)
    doc = result.document()
    typed = LayoutDocument.model_validate(doc)
    if export_format is not None:
        from .export import export_layout

        written["export"] = export_layout(folder / "layout.json", export_format,
                                          folder / "export")
    executed = _execute(result, present, folder, seed) if execute else None
    if json_out:
        if executed is not None:
            doc["execution"] = executed.model_dump(mode="json")
        emit_json(doc)
    else:
        _summary(typed, written)
        if executed is not None:
            show(executed, folder, json_out=False)
    _warn(typed.report)
    raise typer.Exit(_exit_code(typed, result.ok, folder, strict, executed))


def _scenes(instruction, objects, scene_file: Path | None, current_file: Path | None,
            asked: bool = False):
    """The scene to arrange (``--scene``, or the objects of ``--from`` without their poses)
    and the present poses (``--from``), checked against the other options."""
    from setitup.io import load_scene

    scene = load_scene(scene_file) if scene_file else None
    present = load_scene(current_file) if current_file else None
    if scene is not None and objects:
        fail("give either --objects or --scene, not both")
    if present is not None and scene is None and not objects:
        if instruction is None and not asked:
            fail("an instruction is needed with --from (e.g. -i 'dinner for two')")
        objs = [o.model_copy(update={"pose": None}) for o in present.objects]
        scene = present.model_copy(update={"objects": objs})
    if instruction is None and not asked and (objects or scene is not None):
        fail("an instruction is needed with --objects or --scene (e.g. -i 'dinner for two', "
             "or --request FILE)")
    return scene, present


def _warn(report: LayoutReportDocument) -> None:
    """On stderr: what the planner did not use, what was relaxed or cut, what it left."""
    print_warnings(report.warnings)
    for d in report.relaxed:
        rel = d.relation
        console.print(f"[yellow]relaxed:[/] {clean(str(rel))} ({d.level}): {clean(d.why)}",
                      highlight=False)
    for note in report.stopped_early:
        console.print(f"[yellow]time budget:[/] {clean(note)}; the best layout so far was kept",
                      highlight=False)
    if report.unresolved:
        console.print("[bold yellow]warning:[/] the planner left "
                      + clean("; ".join(p.message for p in report.unresolved)),
                      highlight=False)


def _exit_code(doc: LayoutDocument, ok: bool, folder: Path, strict: bool, executed) -> int:
    """0 met, 1 best effort (said on stderr) or a failed execution, 3 a warning under
    ``--strict``."""
    report = doc.report
    if not ok:
        missed = [w for w in report.wishes if not w.held]
        if missed:
            console.print("[bold yellow]best effort:[/] " + clean("; ".join(
                f"your wish {w.text!r} is not held ({w.measure})" for w in missed)),
                highlight=False)
        if report.failed or report.collisions or report.off_table or not missed:
            failed = "; ".join(str(r) for r in report.failed)
            coll = "; ".join(" & ".join(c.objects) for c in report.collisions)
            off = ", ".join(report.off_table)
            console.print(f"[bold yellow]best effort:[/] not every relation could be met "
                          f"(failed: {clean(failed) or '-'}; collisions: {clean(coll) or '-'}"
                          f"; off the table: {clean(off) or '-'})", highlight=False)
        console.print(f"the best layout found was written to {folder}", highlight=False)
        return 1
    if strict and report.warnings:
        return 3
    if executed is not None and not executed.success:
        console.print("[bold yellow]execution:[/] " + clean(executed.summary()), highlight=False)
        return 1
    return 0


def _execute(result, present, folder: Path, seed: int):
    """Carry the arrangement out with the simulated robot (its ``ExecutionReport``)."""
    from setitup.robot import SCALE
    from setitup.robot.execute import execute as run
    from setitup.robot.scramble import scramble
    from setitup.robot.sim import reach_for

    layout = result.scene
    if present is None:
        present = scramble(layout, seed, reachable=reach_for(layout, SCALE))
        console.print(f"executing from a scramble of the layout (seed {seed}); give --from for "
                      "the real present poses", highlight=False)
    with console.status("planning the moves and simulating the robot"):
        return run(layout, present, result.relations, out=folder, seed=seed)


def _summary(doc: LayoutDocument, written: dict) -> None:
    out = Console(highlight=False)
    rep = doc.report
    out.print(f"[bold]{doc.family}[/]: {clean(doc.instruction or '')}")
    for line in (understood(rep.understanding), request_sources(
            doc.request.model_dump() if doc.request else None)):
        if line:
            out.print(f"  {clean(line)}")
    for note in rep.planner_notes:
        out.print(f"  [dim]{clean(note)}[/]")
    if rep.usage:
        u = rep.usage
        out.print(f"LLM {clean(str(u.model))}: {u.calls} calls ({u.cached_calls} "
                  f"cached, ${u.cached_cost_usd:.4f} when made), "
                  f"{u.input_tokens} + {u.output_tokens} tokens, "
                  f"${u.cost_usd:.4f}; {rep.reflection_rounds} self-reflection rounds")
    out.print(f"{len(doc.objects)} objects, {rep.total} relations from the "
              f"{rep.planner} planner: {rep.satisfied}/{rep.total} hold, "
              f"{len(rep.collisions)} collisions, {len(rep.off_table)} off the table")
    for r in rep.relations:
        mark = "[green]ok[/]" if r.holds else f"[red]fails ({r.violation:.3f})[/]"
        out.print(f"  {mark} {r.relation}")
    if rep.wishes:
        out.print(f"{sum(w.held for w in rep.wishes)}/{len(rep.wishes)} wishes held "
                  "(each checked on the layout by its own meaning):")
    for w in rep.wishes:
        mark = "[green]held[/]" if w.held else "[red]not held[/]"
        out.print(f"  {mark} {clean(w.text)!r} ({w.kind}): {clean(w.measure)}")
    for o in doc.objects:
        x, y, t = o.pose
        out.print(f"  {o.name:<20} x={x:6.3f} y={y:6.3f} theta={t:6.3f}"
                  + ("  (fixed)" if o.fixed else ""))
    parts = ", ".join(f"{k} {v:.2f}s" for k, v in rep.timings.items())
    out.print(f"time: {parts}")
    out.print("wrote " + ", ".join(str(p) for p in written.values()))
