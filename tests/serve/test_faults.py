"""``setitup serve`` through faults: a worker killed idle or busy, or hung; real processes,
real signals, real HTTP. After each, the next requests succeed within seconds, every error is
the JSON format, ``/health`` never counts a dead worker, and shutdown leaves no process."""

from __future__ import annotations

import os
import signal
import threading
import time

import httpx
import pytest

from tests.serve.conftest import alive, running

pytestmark = [pytest.mark.integration, pytest.mark.slow]

SMALL = {"family": "dining", "instruction": "dinner for one",
         "objects": ["serving_plate_1", "fork_1", "knife_1", "glass_1"], "candidates": 4}
SLOW = {"family": "dining", "candidates": 64}


def _health(server) -> dict:
    return httpx.get(server.url + "/health", timeout=10.0).json()


def _next_five(server, within: float = 45.0) -> list[int]:
    """Five requests one after another from the moment of the fault: their statuses, all
    within ``within`` seconds (a bound that only a hung or missing worker misses: 15 s was
    missed by 0.1 s on two cores with three benchmark chains sharing them)."""
    started = time.monotonic()
    codes = [httpx.post(server.url + "/arrange", json=SMALL | {"seed": s},
                        timeout=within).status_code for s in range(5)]
    assert time.monotonic() - started < within
    return codes


def _in_flight(server, body: dict) -> tuple[threading.Thread, dict]:
    """``body`` posted from a thread; returns once a worker is running it."""
    answer: dict = {}

    def post():
        answer["resp"] = httpx.post(server.url + "/arrange", json=body, timeout=120.0)

    thread = threading.Thread(target=post)
    thread.start()
    deadline = time.monotonic() + 30
    while _health(server)["busy"] == 0:
        assert time.monotonic() < deadline
        time.sleep(0.05)
    time.sleep(0.3)  # handed to the worker by now
    return thread, answer


def test_a_worker_killed_while_idle_is_replaced_and_never_reported_ready(tmp_path):
    with running(tmp_path, "--workers", "2") as server:
        below = server.descendants()
        victim, survivor = _health(server)["pids"]
        os.kill(victim, signal.SIGKILL)
        assert alive([victim]) == []  # dead (or a zombie not yet reaped)
        health = _health(server)  # asked at once: the dead worker is not counted
        codes = _next_five(server)
        deadline = time.monotonic() + 60
        while len(_health(server)["pids"]) < 2:
            assert time.monotonic() < deadline, server.log.read_text()
            time.sleep(0.2)
        healed = _health(server)
        everything = below + server.descendants()
    assert victim not in health["pids"] and survivor in health["pids"] and health["ready"]
    assert codes == [200] * 5
    assert healed["restarts"] == 1 and victim not in healed["pids"] and healed["live"] == 2
    assert alive(everything) == [], f"left behind: {alive(everything)}"


def test_a_worker_killed_while_busy_answers_json_503_and_the_next_requests_succeed(tmp_path):
    with running(tmp_path, "--workers", "1") as server:
        below = server.descendants()
        (victim,) = _health(server)["pids"]
        thread, answer = _in_flight(server, SLOW)
        os.kill(victim, signal.SIGKILL)
        thread.join(60)
        during = _health(server)
        codes = _next_five(server)
        after = _health(server)
        everything = below + server.descendants()
    lost = answer["resp"]
    assert lost.status_code == 503 and int(lost.headers["Retry-After"]) >= 1
    assert lost.json()["status"] == 503 and "worker" in lost.json()["error"]
    assert victim not in during["pids"]
    assert codes == [200] * 5
    assert after["ready"] and after["restarts"] == 1 and after["lost"] == 1
    assert victim not in after["pids"] and len(after["pids"]) == 1
    assert alive(everything) == [], f"left behind: {alive(everything)}"


def test_a_hung_worker_is_stopped_at_its_time_and_replaced(tmp_path):
    # The next request waits for the replacement to warm (3.4-5.3 s on a 2-core machine);
    # the overrun leaves it that, so only the hung request times out.
    with running(tmp_path, "--workers", "1", "--max-time", "1", "--overrun", "8") as server:
        below = server.descendants()
        (victim,) = _health(server)["pids"]
        thread, answer = _in_flight(server, SLOW)
        os.kill(victim, signal.SIGSTOP)  # hangs: neither answers nor dies
        thread.join(60)
        codes = _next_five(server, within=30.0)
        after = _health(server)
        everything = below + server.descendants()
    timed_out = answer["resp"]
    assert timed_out.status_code == 504 and timed_out.json()["status"] == 504
    assert codes == [200] * 5
    assert after["restarts"] == 1 and victim not in after["pids"]
    assert alive([victim]) == []
    assert alive(everything) == [], f"left behind: {alive(everything)}"
