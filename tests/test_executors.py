"""Executors stop cleanly: a block that fails, or a command killed with SIGTERM, leaves no
worker process computing on with no parent."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from setitup.executors import running

pytestmark = pytest.mark.integration


def _alive(pid: int) -> bool:
    """Running (a zombie waiting to be reaped counts as gone)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state != "Z"


def _wait_gone(pids: list[int], seconds: float = 15.0) -> list[int]:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        left = [p for p in pids if _alive(p)]
        if not left:
            return []
        time.sleep(0.2)
    return [p for p in pids if _alive(p)]


def _pool_workers(pid: int) -> list[int]:
    """The spawned pool workers among ``pid``'s children (not multiprocessing's resource
    tracker)."""
    out = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        for child in (task / "children").read_text().split():
            cmdline = Path(f"/proc/{child}/cmdline").read_bytes().replace(b"\0", b" ")
            if b"spawn_main" in cmdline:
                out.append(int(child))
    return out


def test_a_block_that_fails_stops_its_workers_without_waiting_for_their_tasks():
    started = time.monotonic()
    with pytest.raises(RuntimeError, match="stop"), running(2) as runner:
        for _ in range(2):
            runner.submit(time.sleep, 60)
        workers = [p.pid for p in runner.processes()]
        assert len(workers) == 2
        raise RuntimeError("stop")
    assert _wait_gone(workers) == []
    assert time.monotonic() - started < 45  # the 60 s tasks were not waited for


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
def test_sigterm_to_setitup_train_on_workers_leaves_no_worker_running(tmp_path):
    setitup = Path(sys.executable).parent / "setitup"
    cmd = [str(setitup), "train", "--relation", "front_half", "--relation", "back_half",
           "--samples", "20000", "--steps", "200000", "--out", str(tmp_path / "w"),
           "--workers", "2"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline, workers = time.monotonic() + 60, []
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            workers = _pool_workers(proc.pid)
        assert len(workers) == 2, "the pool's two workers never started"
        time.sleep(2)  # into their tasks (or still loading the plugins: both must stop)
        proc.send_signal(signal.SIGTERM)
        rc = proc.wait(timeout=30)
        left = _wait_gone(workers)
    finally:
        if proc.poll() is None:
            proc.kill()
        for p in workers:
            if _alive(p):
                os.kill(p, signal.SIGKILL)
    assert left == [], f"workers {left} kept running after SIGTERM"
    assert rc == 128 + signal.SIGTERM, proc.stderr.read().decode()
