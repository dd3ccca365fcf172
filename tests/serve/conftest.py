"""A real ``setitup serve`` on a free loopback port, driven over real HTTP (httpx)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from setitup.serve import free_port

httpx = pytest.importorskip("httpx")
pytest.importorskip("fastapi")
pytest.importorskip("uvicorn")

CLI = "from setitup_cli.app import main; main()"


class Server:
    """A started server process: its base URL, its process, its stderr so far."""

    def __init__(self, proc: subprocess.Popen, url: str, log: Path):
        self.proc, self.url, self.log = proc, url, log

    def client(self, **kwargs) -> httpx.Client:
        return httpx.Client(base_url=self.url, timeout=120.0, **kwargs)

    def wait_ready(self, timeout: float = 120.0) -> list[dict]:
        """Poll /health until ready; every answer seen (the first are 503s)."""
        seen, deadline = [], time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise AssertionError(f"server exited {self.proc.returncode}: "
                                     f"{self.log.read_text()}")
            try:
                resp = httpx.get(self.url + "/health", timeout=5.0)
            except httpx.TransportError:
                time.sleep(0.1)
                continue
            seen.append({"status": resp.status_code, **resp.json()})
            if resp.status_code == 200:
                return seen
            time.sleep(0.2)
        raise AssertionError(f"server not ready in {timeout} s: {self.log.read_text()}")

    def descendants(self) -> list[int]:
        """Every live process below the server's (its workers and their helpers)."""
        return descendants(self.proc.pid)

    def stop(self, timeout: float = 60.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        return self.proc.returncode


def _parents() -> dict[int, int]:
    out = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z":  # a zombie has exited; only its exit status is left
            out[int(entry.name)] = int(fields[1])
    return out


def descendants(pid: int) -> list[int]:
    parents = _parents()
    found, frontier = [], [pid]
    while frontier:
        p = frontier.pop()
        kids = [c for c, pp in parents.items() if pp == p]
        found += kids
        frontier += kids
    return sorted(found)


def alive(pids: list[int], settle: float = 5.0) -> list[int]:
    """Those of ``pids`` still running after up to ``settle`` seconds (a helper such as
    multiprocessing's resource tracker exits a moment after the server it served)."""
    deadline = time.monotonic() + settle
    while True:
        live = _parents()
        left = [p for p in pids if p in live]
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.1)


@contextmanager
def running(tmp: Path, *args: str, ready: bool = True) -> Iterator[Server]:
    port = free_port()
    env = dict(os.environ, SETITUP_CACHE_DIR=str(tmp / "cache"),
               SETITUP_DATA_DIR=str(tmp / "data"))
    log = tmp / f"serve-{port}.log"
    with open(log, "w") as fh:
        proc = subprocess.Popen([sys.executable, "-c", CLI, "serve", "--port", str(port),
                                 *args], stdout=fh, stderr=subprocess.STDOUT, env=env)
    server = Server(proc, f"http://127.0.0.1:{port}", log)
    try:
        if ready:
            server.wait_ready()
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def server(tmp_path_factory) -> Iterator[Server]:
    """One warm server (1 worker) for a module's tests."""
    with running(tmp_path_factory.mktemp("serve"), "--workers", "1", "--queue", "4") as s:
        yield s
