"""The server through faults: ``python -m benchmarks.serve_faults [--requests 200]
[--clients 4] [--kill-every 50] [--workers 2]``.

A real ``setitup serve`` on a free loopback port answers the default dining request (seeds
0..N-1) from ``--clients`` concurrent clients, each on its own keep-alive connection, while
every ``--kill-every`` answers one of its live workers (from ``/health``) is killed with
SIGKILL, as the OOM killer would. Bounded: N requests, then the server is stopped.

Counted: answers 200; 503s that say their worker died (at most one task per kill, and a task
carries up to ``--together`` requests); everything else is *lost* (another status, a
transport error, no answer): the goal is 0. Also the latency p50/p95 of the 200s, the
restarts ``/health`` counts at the end, and whether the server left any process behind.
"""

from __future__ import annotations

import argparse
import os
import signal
import statistics
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from benchmarks import commit
from benchmarks.serve import BODY, Server, _quantile


def _descendants(pid: int) -> list[int]:
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if fields[0] != "Z":
                parents[int(entry.name)] = int(fields[1])
    found, frontier = [], [pid]
    while frontier:
        parent = frontier.pop()
        kids = [c for c, p in parents.items() if p == parent]
        found += kids
        frontier += kids
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=200)
    parser.add_argument("--clients", type=int, default=4)
    parser.add_argument("--kill-every", type=int, default=50)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    print(f"commit {commit()}; {args.requests} default dining requests from {args.clients} "
          f"clients on {args.workers} workers, a worker killed every {args.kill_every} answers")
    with tempfile.TemporaryDirectory() as tmp:
        server = Server(args.workers, Path(tmp))
        lock = threading.Lock()
        answered, kills, outcomes = [0], [], []
        local = threading.local()

        def one(seed: int) -> None:
            client = getattr(local, "client", None)
            if client is None:
                client = local.client = httpx.Client(timeout=300)
            started = time.perf_counter()
            try:
                resp = client.post(server.url + "/arrange", json=BODY | {"seed": seed})
                kind = ("ok" if resp.status_code == 200 else
                        "worker lost" if resp.status_code == 503
                        and "worker" in resp.json().get("error", "") else
                        f"lost: HTTP {resp.status_code}")
            except (httpx.TransportError, ValueError) as exc:
                kind = f"lost: {type(exc).__name__}"
            seconds = time.perf_counter() - started
            with lock:
                outcomes.append((kind, seconds))
                answered[0] += 1
                due = answered[0] % args.kill_every == 0 and answered[0] < args.requests
            if due:
                pids = httpx.get(server.url + "/health", timeout=10).json()["pids"]
                if pids:
                    os.kill(pids[seed % len(pids)], signal.SIGKILL)
                    kills.append(pids[seed % len(pids)])

        below = _descendants(server.proc.pid)
        started = time.perf_counter()
        with ThreadPoolExecutor(args.clients) as ex:
            list(ex.map(one, range(args.requests)))
        wall = time.perf_counter() - started
        health = httpx.get(server.url + "/health", timeout=10).json()
        below += _descendants(server.proc.pid)
        server.close()
    time.sleep(2)
    left = [p for p in set(below) if Path(f"/proc/{p}").exists()
            and (Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z")]
    ok = [s for k, s in outcomes if k == "ok"]
    lost_worker = sum(k == "worker lost" for k, _ in outcomes)
    lost = [k for k, _ in outcomes if k.startswith("lost")]
    print(f"answers: {len(ok)} ok, {lost_worker} worker lost (kills: {len(kills)}), "
          f"{len(lost)} lost {sorted(set(lost))}")
    print(f"latency of the 200s: p50 {statistics.median(ok):.2f} s, p95 "
          f"{_quantile(ok, 0.95):.2f} s; wall {wall:.1f} s")
    print(f"/health at the end: ready {health['ready']}, live {health['live']}, restarts "
          f"{health['restarts']}, lost tasks {health['lost']}")
    print(f"processes left behind after shutdown: {len(left)}")


if __name__ == "__main__":
    main()
