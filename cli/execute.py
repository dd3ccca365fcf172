"""``setitup execute`` and ``setitup scramble``: from a layout to a (simulated) robot."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.console import Console
from rich.markup import escape

from setitup.robot import SCALE

from .common import JSON_OPTION, console, emit_json, errors_as_messages

SCALE_OPTION = typer.Option(SCALE, "--scale", min=0.01, help=f"metres per table unit ({SCALE}: "
                            "the paper's laptop is 33 cm wide)")


@errors_as_messages
def scramble(
    layout: Path = typer.Option(..., "--layout", help="layout.json (from setitup arrange)"),
    seed: int = typer.Option(0, help="seed of the scramble"),
    out: Path = typer.Option(Path("current.json"), "--out", help="where to write the scene"),
    scale: float = SCALE_OPTION,
) -> None:
    """Write a cluttered, collision-free start state of the layout's objects (every object
    within the simulated robot's reach)."""
    import json

    from setitup.io import load_layout, write_text_atomic
    from setitup.robot.scramble import scramble as run
    from setitup.robot.sim import reach_for

    scene, _ = load_layout(layout)
    current = run(scene, seed, reachable=reach_for(scene, scale))
    doc = {"table": current.table.model_dump(),
           "objects": [o.model_dump(exclude_none=True) for o in current.objects]}
    write_text_atomic(out, json.dumps(doc, indent=2) + "\n")
    console.print(f"wrote {out}: {len(current.objects)} objects scrambled (seed {seed})")


@errors_as_messages
def execute(
    layout: Path = typer.Option(..., "--layout", help="layout.json: the target poses"),
    current: Path = typer.Option(..., "--from", help="scene JSON with the present poses (a "
                                 "perception system's output, or setitup scramble's)"),
    out: Path | None = typer.Option(None, "--out", help="folder for execution.json, frames/ "
                                    "and episode.gif (default: ./setitup-exec/<timestamp>)"),
    gui: bool = typer.Option(False, "--gui", help="show the PyBullet window (needs a display)"),
    no_frames: bool = typer.Option(False, "--no-frames", help="no pictures of the episode"),
    seed: int = typer.Option(0, help="seed of buffer-spot sampling"),
    scale: float = SCALE_OPTION,
    json_out: bool = JSON_OPTION,
) -> None:
    """Order the moves from the present poses to the layout (buffer moves where the
    dependencies form cycles) and carry them out with a simulated Franka Panda.

    Exit codes: 0 every object reached its target (2 cm, 10 degrees) and nothing tipped; 1 the
    episode ran but some move failed; 2 bad input or no possible order.
    """
    from datetime import datetime

    from setitup.io import load_layout, load_scene
    from setitup.robot.execute import execute as run

    target, relations = load_layout(layout)
    scene = load_scene(current)
    folder = out or Path("setitup-exec") / datetime.now().strftime("%Y%m%d-%H%M%S")
    with console.status("planning the moves and simulating the robot"):
        report = run(target, scene, relations, out=folder, seed=seed, scale=scale, gui=gui,
                     frames=not no_frames)
    show(report, folder, json_out)
    if not report.success:
        raise typer.Exit(1)


def show(report, folder: Path | None, json_out: bool) -> None:
    if json_out:
        emit_json(report.model_dump(mode="json"))
        return
    out = Console(highlight=False)
    out.print(f"[bold]move plan[/] ({len(report.plan.moves)} moves, {report.plan.buffer_moves} "
              f"buffer; dependency-graph cycles {report.plan.cycles}, fewest buffer moves "
              f"needed {report.plan.min_buffer_moves}; scale {report.scale_m_per_unit} m per "
              "table unit)")
    for line, m in zip(report.plan.lines(), report.moves, strict=True):
        status = "[green]ok[/]" if m.success else "[red]FAILED[/]"
        extra = f" disturbed {', '.join(m.disturbed)}" if m.disturbed else ""
        note = f" ({m.note})" if m.note else ""
        out.print(f"{escape(line)}  {status} {100 * m.position_error_m:.1f} cm "
                  f"{m.angle_error_deg:.1f} deg, {m.grasp}{escape(extra + note)}")
    out.print(escape(report.summary()))
    if folder is not None:
        out.print(f"wrote {folder / 'execution.json'}"
                  + (f", {folder / report.animation}" if report.animation else ""))
