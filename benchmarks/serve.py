"""The warm service against the CLI: ``python -m benchmarks.serve [--requests N] [--out F]``.

A real ``setitup serve`` on a free loopback port is called in a bounded loop with the default
dining request (``{"family": "dining"}``: plan + ground + the layout document, no render),
seeds 0..N-1, by 1 and by 4 concurrent clients, with ``--workers 1`` and ``--workers 2``:
end-to-end latency p50/p95 as the client sees it, and throughput. Each client keeps one
connection, as a robot stack's or notebook's client does (``httpx.post`` builds a client, SSL
context included, for every call: 39 ms of CPU a request on the server's own two cores).
The same requests then go through the CLI (``setitup arrange --family dining --no-render
--seed S``), one process each, on the same machine in the same run, interleaved with a
server's requests so that drift of a shared machine falls on both sides alike.

Then, like for like, 4 clients on 2 workers against a server that draws requests waiting
together as one task (the default) and one that never does
(``--together 1``), rounds alternating (``--together-rounds``).

``--baseline DIR`` (a checkout, e.g. ``git worktree add /tmp/base <rev>``) adds the like-for-
like figure: a server of that tree and one of this tree (``--workers 1`` each, its own
``setitup`` first on ``PYTHONPATH``, this environment's packages and plugins) answer the same
seeds in turn, one request at a time, so the machine's drift falls on both.
"""

from __future__ import annotations

import argparse
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from benchmarks import commit
from setitup.serve import free_port
from setitup.serve.app import ServeConfig

CLI = "from setitup_cli.app import main; main()"
BODY = {"family": "dining"}


def _quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


class Server:
    def __init__(self, workers: int, tmp: Path, tree: Path | None = None,
                 options: tuple[str, ...] = ()):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self._clients = threading.local()
        self._opened: list[httpx.Client] = []
        env = dict(os.environ, SETITUP_CACHE_DIR=str(tmp / f"cache-{self.port}"))
        if tree is not None:
            # The tree's own CLI too (installed, ``setitup_cli`` is this checkout's ``cli/``,
            # whose options the tree's ``setitup`` may not know).
            link = tmp / f"cli-{self.port}" / "setitup_cli"
            link.parent.mkdir()
            link.symlink_to(tree.resolve() / "cli")
            # And the tree's own plugins: the installed entry points name their modules,
            # which the tree's plugin folders provide first (its core may predate this one's).
            plugins = sorted(str(p) for p in tree.resolve().glob("plugins/*/*")
                             if (p / "pyproject.toml").is_file())
            env["PYTHONPATH"] = os.pathsep.join([str(link.parent), str(tree), *plugins,
                                                 env.get("PYTHONPATH", "")])
        self.proc = subprocess.Popen([sys.executable, "-c", CLI, "serve", "--port",
                                      str(self.port), "--workers", str(workers), "--queue",
                                      "64", *options], env=env, cwd=tree, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 180
        while time.monotonic() < deadline:
            try:
                if httpx.get(self.url + "/health", timeout=5).status_code == 200:
                    return
            except httpx.TransportError:
                pass
            time.sleep(0.2)
        raise SystemExit("the server did not become ready")

    def arrange(self, seed: int) -> float:
        client = getattr(self._clients, "client", None)
        if client is None:  # one keep-alive connection per client thread
            client = self._clients.client = httpx.Client(timeout=300)
            self._opened.append(client)
        started = time.perf_counter()
        resp = client.post(self.url + "/arrange", json=BODY | {"seed": seed})
        resp.raise_for_status()
        return time.perf_counter() - started

    def close(self) -> None:
        for client in self._opened:
            client.close()
        self.proc.send_signal(signal.SIGTERM)
        self.proc.wait(60)


def _cli(seed: int, out: Path) -> float:
    started = time.perf_counter()
    subprocess.run([sys.executable, "-c", CLI, "arrange", "--family", "dining", "--no-render",
                    "--seed", str(seed), "--out", str(out / f"cli-{seed}")], check=False,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def versus(baseline: Path, requests: int, tmp: Path) -> list[str]:
    """p50/p95 of a baseline tree's server and this tree's, answering the same seeds in turn."""
    servers = {"baseline": Server(1, tmp, baseline.resolve()), "this": Server(1, tmp)}
    times: dict[str, list[float]] = {k: [] for k in servers}
    try:
        for server in servers.values():
            server.arrange(10_000)
        for seed in range(requests):
            for name, server in servers.items():
                times[name].append(server.arrange(seed))
    finally:
        for server in servers.values():
            server.close()
    rev = subprocess.run(["git", "-C", str(baseline), "rev-parse", "--short", "HEAD"],
                         capture_output=True, text=True).stdout.strip() or "?"
    b, t = (statistics.median(times[k]) for k in ("baseline", "this"))
    return [f"like for like, --workers 1, 1 client, the trees in turn: baseline {baseline} at "
            f"{rev} p50 {b:.2f} s (p95 {_quantile(times['baseline'], 0.95):.2f} s); this tree "
            f"p50 {t:.2f} s (p95 {_quantile(times['this'], 0.95):.2f} s); ratio {t / b:.2f}x"]


def _round(server: Server, clients: int, requests: int) -> tuple[list[float], float]:
    """Latencies of ``requests`` seeds over ``clients`` concurrent clients, and the wall time."""
    started = time.perf_counter()
    with ThreadPoolExecutor(clients) as ex:
        times = list(ex.map(server.arrange, range(requests)))
    return times, time.perf_counter() - started


def together_versus_alone(requests: int, rounds: int, tmp: Path) -> list[str]:
    """4 clients on 2 workers, a server that draws waiting requests together (the default)
    against one that never does (``--together 1``), rounds alternating."""
    default = f"--together {ServeConfig.together} (the default)"
    servers = {"--together 1": Server(2, tmp, options=("--together", "1")),
               default: Server(2, tmp)}
    times: dict[str, list[float]] = {k: [] for k in servers}
    walls: dict[str, float] = dict.fromkeys(servers, 0.0)
    try:
        for server in servers.values():
            server.arrange(10_000)
        for _ in range(rounds):
            for name, server in servers.items():
                t, wall = _round(server, 4, requests)
                times[name] += t
                walls[name] += wall
    finally:
        for server in servers.values():
            server.close()
    return [f"--workers 2, 4 clients, {name} ({rounds} rounds of {requests}, alternating): "
            f"p50 {statistics.median(t):.2f} s, p95 {_quantile(t, 0.95):.2f} s, throughput "
            f"{len(t) / walls[name]:.2f} req/s" for name, t in times.items()]


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--requests", type=int, default=12, help="requests per round")
    ap.add_argument("--cli-runs", type=int, default=4)
    ap.add_argument("--out", type=Path, default=None, help="also write the report here")
    ap.add_argument("--together-rounds", type=int, default=2,
                    help="rounds of the --together 1 / 2 comparison (0: skip it)")
    ap.add_argument("--baseline", type=Path, default=None,
                    help="a checkout to compare with, like for like (see above)")
    args = ap.parse_args(argv)
    lines = [f"# benchmarks.serve at {commit()} ({os.cpu_count()} cores); request "
             f"{BODY} seeds 0..{args.requests - 1}, end to end over loopback HTTP, one "
             "connection per client"]
    cli_times: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp_path = Path(tmp)
        for workers in (1, 2):
            server = Server(workers, tmp_path)
            try:
                server.arrange(10_000)  # one request before timing, as any client's first
                for clients in (1, 4):
                    times, wall = _round(server, clients, args.requests)
                    lines.append(f"serve --workers {workers}, {clients} client(s): p50 "
                                 f"{statistics.median(times):.2f} s, p95 "
                                 f"{_quantile(times, 0.95):.2f} s, throughput "
                                 f"{args.requests / wall:.2f} req/s ({args.requests} requests "
                                 f"in {wall:.1f} s)")
                    print(lines[-1], flush=True)
                    # The CLI interleaved with the server rounds (same machine, same moment).
                    for _ in range(max(1, args.cli_runs // 4)):
                        cli_times.append(_cli(len(cli_times), tmp_path))
            finally:
                server.close()
    lines.append(f"CLI setitup arrange --family dining --no-render (a process each): median "
                 f"{statistics.median(cli_times):.2f} s over {len(cli_times)} runs "
                 f"(min {min(cli_times):.2f}, max {max(cli_times):.2f})")
    print(lines[-1])
    if args.together_rounds > 0:
        with tempfile.TemporaryDirectory() as tmp:
            lines += together_versus_alone(args.requests, args.together_rounds, Path(tmp))
        print("\n".join(lines[-2:]))
    if args.baseline is not None:
        with tempfile.TemporaryDirectory() as tmp:
            lines += versus(args.baseline, args.requests, Path(tmp))
        print(lines[-1])
    if args.out:
        args.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
