"""Robot execution: ``python -m benchmarks.robot [--seeds 5] [--first-seed 0] [--out DIR]``.

Each registered family's default layout (``setitup arrange --family F``, seed 0) is scrambled
with seeds FIRST..FIRST+N-1 (``setitup scramble``) and carried out by the simulated Panda,
headless. Per episode: moves, buffer moves (``buf``: the plan's and any made to clear the
arm's way) against the dependency graph's cycles and the fewest buffer moves any order needs,
moves that succeeded, the worst final position and angle error over all objects, objects
tipped, objects disturbed by another's move, later moves made first because the next one's arm
path was blocked (``reord``), moves carried along the rail (``slide``), and wall seconds. The
goal (issue 16): every object within 2 cm and 10 degrees, nothing knocked over, no more buffer
moves than the cycles need, under 60 s wall per episode.

No episode ends the run: a start state that cannot be drawn (a table too full for that
scramble seed) is drawn again with seed + 1000 k, k = 1..3 (noted under the table), else the
episode is skipped with its reason; an episode that raises is a row of its own. The table and
the summary always print.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from benchmarks import commit


def main() -> None:
    import torch

    from setitup.arrangement import arrange
    from setitup.registry import get_registry
    from setitup.robot import SCALE
    from setitup.robot.execute import execute
    from setitup.robot.ordering import OrderingError
    from setitup.robot.sim import reach_for

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--first-seed", type=int, default=0,
                        help="scramble seeds FIRST..FIRST+SEEDS-1 (5: the ones not debugged on)")
    parser.add_argument("--families", default="", help="comma-separated (default: all)")
    parser.add_argument("--out", type=Path, default=None, help="keep each episode's frames")
    args = parser.parse_args()
    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    reg = get_registry()
    names = [f for f in args.families.split(",") if f] or sorted(reg.families)
    print(f"commit {commit()}; scale {SCALE} m per table unit; tolerance 2 cm, 10 deg")
    print(f"{'family':<16}{'seed':>5}{'moves':>6}{'buf':>5}{'cyc':>5}{'min':>5}{'ok':>7}"
          f"{'max cm':>8}{'max deg':>8}{'tipped':>7}{'disturb':>8}{'reord':>6}{'slide':>6}"
          f"{'wall s':>8}  result")
    totals = {"episodes": 0, "success": 0, "over_buffers": 0, "slow": 0}
    totals["skipped"] = totals["errors"] = 0
    notes: list[str] = []
    for name in names:
        layout = arrange(name, seed=0)
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            present, drawn = _start_state(layout.scene, seed, reach_for(layout.scene, SCALE))
            if present is None:
                totals["skipped"] += 1
                print(f"{name:<16}{seed:>5}  skipped: {drawn}", flush=True)
                continue
            if drawn != seed:
                notes.append(f"{name} seed {seed}: its scramble could not be drawn; "
                             f"scramble seed {drawn} used instead")
            out = args.out / f"{name}-{seed}" if args.out else None
            t0 = time.perf_counter()
            try:
                rep = execute(layout.scene, present, layout.relations, out=out, seed=seed,
                              frames=out is not None, registry=reg)
            except OrderingError as exc:
                totals["episodes"] += 1
                print(f"{name:<16}{seed:>5}  no order: {exc}", flush=True)
                continue
            except Exception as exc:  # one episode's failure is a row, not the end of the run
                totals["episodes"] += 1
                totals["errors"] += 1
                print(f"{name:<16}{seed:>5}  error: {type(exc).__name__}: {exc}", flush=True)
                continue
            wall = time.perf_counter() - t0
            ok = sum(m.success for m in rep.moves)
            worst = max(f.position_error_m for f in rep.final) * 100
            worst_a = max(f.angle_error_deg for f in rep.final)
            tipped = sum(f.tipped for f in rep.final)
            disturbed = sum(len(m.disturbed) for m in rep.moves)
            minimum = rep.plan.min_buffer_moves
            slides = sum("carried along the rail" in m.note for m in rep.moves)
            totals["episodes"] += 1
            totals["success"] += rep.success
            buffers = rep.plan.buffer_moves + rep.extra_buffer_moves
            totals["over_buffers"] += minimum is not None and buffers > minimum
            totals["slow"] += wall > 60
            print(f"{name:<16}{seed:>5}{len(rep.moves):>6}{buffers:>5}"
                  f"{rep.plan.cycles:>5}{minimum if minimum is not None else '?':>5}"
                  f"{ok:>4}/{len(rep.moves):<2}{worst:>8.2f}{worst_a:>8.1f}{tipped:>7}"
                  f"{disturbed:>8}{rep.reorders:>6}{slides:>6}{wall:>8.1f}  "
                  f"{'success' if rep.success else 'FAILED'}",
                  flush=True)
    for note in notes:
        print(f"note: {note}")
    print(f"\n{totals['success']}/{totals['episodes']} episodes succeeded; "
          f"{totals['over_buffers']} used more buffer moves than needed; "
          f"{totals['slow']} took over 60 s; {totals['errors']} raised; "
          f"{totals['skipped']} skipped (no start state could be drawn)")


#: Other scramble seeds tried for an episode whose own start state cannot be drawn: seed +
#: 1000 k, so they never collide with another episode's own seed.
REDRAWS = 3


def _start_state(scene, seed: int, reachable):
    """The episode's scrambled start: ``(scene, the scramble seed used)``, another seed where
    its own cannot be drawn (a table too full for that draw), or ``(None, why)`` after
    ``REDRAWS`` more tries."""
    from setitup.errors import SetItUpError
    from setitup.robot.scramble import scramble

    why = ""
    for k in range(REDRAWS + 1):
        drawn = seed + 1000 * k
        try:
            return scramble(scene, drawn, reachable=reachable), drawn
        except SetItUpError as exc:
            why = str(exc)
    return None, f"{why} (scramble seeds {seed} and {REDRAWS} more)"


if __name__ == "__main__":
    main()
