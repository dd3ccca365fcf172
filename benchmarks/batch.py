"""Batch throughput: ``python -m benchmarks.batch [--requests 40] [--render]``.

One batch of default-family requests (each registered family's shipped default request, seeds
0, 1, 2, ... in turn, ``--requests`` in all) run side by side on this machine by each executor:
in-process (``--workers 1``), the process pool (``--workers 2``) and Ray on a local cluster of
2 CPUs (when the ``[ray]`` extra is installed). Prints wall seconds, requests per second, the
speed-up over one worker, the largest worker memory (peak RSS), whether every executor produced
the same poses, and whether any worker process outlived its batch.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import subprocess
import tempfile
import time
from pathlib import Path

from benchmarks import commit
from setitup import batch as batches
from setitup.registry import get_registry


def requests(n: int) -> list[dict]:
    families = sorted(get_registry().families)
    return [{"id": f"r{i:03d}", "family": families[i % len(families)],
             "seed": i // len(families)} for i in range(n)]


def _poses(out: Path) -> dict[str, dict]:
    return {r["id"]: r.get("poses") for r in batches.finished_records(out).values()}


def _children() -> list[str]:
    """Processes still alive below this one (a leaked worker shows here). multiprocessing's
    resource tracker is not a worker: one per parent, started with the first pool, it exits
    with the parent."""
    import os

    out = subprocess.run(["ps", "--ppid", str(os.getpid()), "-o", "pid=,args="],
                         capture_output=True, text=True).stdout.splitlines()
    return [line.strip() for line in out if line.strip() and "resource_tracker" not in line
            and line.split()[1:2] != ["ps"]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=40)
    parser.add_argument("--render", action="store_true", help="also write the renders")
    args = parser.parse_args()
    runs = [("in-process, --workers 1", {"workers": 1}),
            ("process pool, --workers 2", {"workers": 2})]
    try:
        import ray  # noqa: F401

        runs.append(("Ray, local cluster of 2 CPUs", {"workers": 2, "ray": True}))
    except ImportError:
        print("Ray is not installed (pip install 'setitup[ray]'): its row is skipped")
    rows, poses = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "requests.jsonl"
        path.write_text("".join(json.dumps(r) + "\n" for r in requests(args.requests)))
        for label, options in runs:
            out = Path(tmp) / label.split(",")[0].replace(" ", "-")
            t0 = time.perf_counter()
            result = batches.run_batch(path, out, render=args.render, **options)
            wall = time.perf_counter() - t0
            records = list(result.records.values())
            poses[label] = _poses(out)
            rss = max((r.get("max_rss_mb", 0) for r in records), default=0)
            workers = len({r.get("worker") for r in records})
            rows.append((label, wall, result.counts, rss, workers,
                         multiprocessing.active_children(), _children()))
    base = rows[0][1]
    pool = rows[1][1] if len(rows) > 1 else None
    print(f"# Batch of {args.requests} default-family requests (renders "
          f"{'on' if args.render else 'off'}); commit {commit()}")
    print("| executor | wall s | requests/s | speed-up vs 1 worker | vs process pool | "
          "statuses | peak RSS per worker (MB) | worker processes | left running after |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, wall, counts, rss, workers, alive, children in rows:
        print(f"| {label} | {wall:.1f} | {args.requests / wall:.2f} | {base / wall:.2f}x | "
              f"{(pool / wall) if pool else float('nan'):.2f}x | "
              f"{', '.join(f'{n} {k}' for k, n in sorted(counts.items()))} | {rss:.0f} | "
              f"{workers} | {len(alive) + len(children)} |")
    first = next(iter(poses.values()))
    same = {label: p == first for label, p in poses.items()}
    print(f"\nidentical poses across executors: {same}")


if __name__ == "__main__":
    main()
