"""The server's worker pool: requests of one key that wait together go to a worker as one
task; real spawned worker processes, the functions below run in them."""

from __future__ import annotations

import asyncio
import os
import signal
import time

import pytest

from setitup.serve.pool import WorkerLost, WorkerPool
from tests.serve.conftest import alive

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def _warm() -> dict:
    """A worker's warm-up here: nothing to load (the server's loads every denoiser)."""
    return {"pid": os.getpid(), "seconds": 0.0}


def _pool(workers: int = 1, **kwargs) -> WorkerPool:
    """A warm pool of ``workers`` real spawned processes."""
    pool = WorkerPool(workers=workers, threads=1, queue=8, warm=_warm, **kwargs)
    pool.warm()
    assert pool.ready, pool.warm_error
    return pool


def _hold(seconds: float) -> dict:
    time.sleep(seconds)
    return {"held": seconds}


def _answer_each(items: list[str]) -> list[dict]:
    """What a together task answers: one answer per item, saying who came with it."""
    return [{"item": item, "with": list(items), "pid": os.getpid()} for item in items]


async def _settle(delay: float = 0.2) -> None:
    await asyncio.sleep(delay)  # the submitted jobs are waiting in the pool by then


def test_waiting_requests_of_one_key_go_to_a_worker_together_up_to_the_limit():
    async def scenario(pool: WorkerPool):
        hold = asyncio.ensure_future(pool.run(_hold, 1.5))
        await _settle()
        jobs = [asyncio.ensure_future(pool.run_together(_answer_each, item, key=key))
                for item, key in [("a1", "a"), ("b1", "b"), ("a2", "a"), ("a3", "a")]]
        await _settle()
        assert pool.busy == 5 and pool.tasks == 1  # all four wait behind the held worker
        return await hold, await asyncio.gather(*jobs)

    pool = _pool(together=2)
    try:
        held, answers = asyncio.run(scenario(pool))
    finally:
        pool.close(0)
    assert held == {"held": 1.5}
    assert {a["item"]: a["with"] for a in answers} == {
        "a1": ["a1", "a2"], "a2": ["a1", "a2"], "b1": ["b1"], "a3": ["a3"]}
    assert (pool.tasks, pool.jobs) == (4, 5)


def test_a_lone_request_waits_a_moment_for_a_companion_only_while_a_worker_is_busy():
    async def scenario(pool: WorkerPool):
        alone = await pool.run_together(_answer_each, "first", key="a")  # both idle: at once
        hold = asyncio.ensure_future(pool.run(_hold, 2.0))
        await _settle()
        one = asyncio.ensure_future(pool.run_together(_answer_each, "one", key="a"))
        await _settle(0.3)  # within the window: the free worker waits for a companion
        two = asyncio.ensure_future(pool.run_together(_answer_each, "two", key="a"))
        return alone, await one, await two, await hold

    pool = _pool(2, together=2, window=1.0)
    try:
        alone, one, two, _ = asyncio.run(scenario(pool))
    finally:
        pool.close(0)
    assert alone["with"] == ["first"]
    assert one["with"] == two["with"] == ["one", "two"]


def test_a_request_that_times_out_while_waiting_never_runs():
    async def scenario(pool: WorkerPool):
        hold = asyncio.ensure_future(pool.run(_hold, 1.5))
        await _settle()
        with pytest.raises(TimeoutError):
            await pool.run_together(_answer_each, "late", key="a", timeout=0.2)
        after = await pool.run_together(_answer_each, "next", key="a")
        await hold
        return after

    pool = _pool(together=2)
    try:
        after = asyncio.run(scenario(pool))
    finally:
        pool.close(0)
    assert after["with"] == ["next"] and (pool.tasks, pool.jobs) == (2, 2)
    assert pool.busy == 0


def test_closing_stops_the_workers_and_cancels_the_requests_still_waiting():
    async def scenario(pool: WorkerPool):
        held = asyncio.ensure_future(pool.run(_hold, 30.0))
        await _settle(0.5)
        waiting = asyncio.ensure_future(pool.run_together(_answer_each, "w", key="a"))
        await _settle()
        workers = pool.pids()
        await asyncio.to_thread(pool.close, 0)
        _, pending = await asyncio.wait([held, waiting], timeout=20)
        return workers, waiting, pending

    pool = _pool()
    workers, waiting, pending = asyncio.run(scenario(pool))
    assert not pending and waiting.cancelled()
    assert workers and alive(workers) == []


# -- faults: a worker killed, exiting, hanging; the pool replaces it ---------------------

def _exit_now(code: int) -> dict:
    os._exit(code)


def _pid() -> dict:
    return {"pid": os.getpid()}


async def _until(predicate, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, "the pool did not heal in time"
        await asyncio.sleep(0.1)


def _healed(pool: WorkerPool, gone: int):
    return lambda: gone not in pool.pids() and len(pool.pids()) == pool.workers


async def _next_answer(pool: WorkerPool, n: int = 5) -> list[dict]:
    """``n`` requests one after another, each answered within seconds."""
    return [await pool.run(_pid, timeout=30.0) for _ in range(n)]


def _with_pool(scenario, workers: int = 1, **kwargs):
    pool = _pool(workers, **kwargs)

    async def main():
        monitor = asyncio.create_task(pool.monitor())
        try:
            return await scenario(pool)
        finally:
            monitor.cancel()

    try:
        return pool, asyncio.run(main())
    finally:
        pids = pool.pids()
        pool.close(0)
        assert alive(pids) == []


def test_a_worker_killed_while_idle_is_replaced_and_the_next_requests_succeed():
    async def scenario(pool: WorkerPool):
        first = await pool.run(_pid)
        os.kill(first["pid"], signal.SIGKILL)
        await _until(lambda: first["pid"] not in pool.pids())  # never reported as live
        await _until(_healed(pool, first["pid"]))
        return first, await _next_answer(pool)

    pool, (first, after) = _with_pool(scenario)
    assert len({a["pid"] for a in after}) == 1 and first["pid"] != after[0]["pid"]
    assert pool.restarts == 1 and pool.lost == 0


def test_a_worker_killed_while_busy_fails_only_its_task_and_the_queue_is_kept():
    async def scenario(pool: WorkerPool):
        busy = asyncio.ensure_future(pool.run(_hold, 30.0))
        waiting = asyncio.ensure_future(pool.run(_pid, timeout=60.0))  # one worker: it waits
        await _settle(1.0)
        victim = pool.pids()[0]
        os.kill(victim, signal.SIGKILL)
        with pytest.raises(WorkerLost) as lost:
            await busy
        started = time.monotonic()
        answer = await waiting  # run by the replacement, not lost
        return victim, lost.value, answer, time.monotonic() - started, await _next_answer(pool)

    pool, (victim, lost, answer, waited, after) = _with_pool(scenario)
    assert lost.retry_after >= 1 and "died" in str(lost)
    assert answer["pid"] != victim and waited < 30
    assert all(a["pid"] == answer["pid"] for a in after)
    assert pool.restarts == 1 and pool.lost == 1


def test_a_worker_that_exits_is_replaced_and_the_other_keeps_answering():
    async def scenario(pool: WorkerPool):
        with pytest.raises(WorkerLost):
            await pool.run(_exit_now, 3)
        after = await _next_answer(pool)  # the survivor answers while the other warms
        await _until(lambda: len(pool.pids()) == 2)
        return after

    pool, after = _with_pool(scenario, workers=2)
    assert len(after) == 5 and pool.restarts == 1 and pool.lost == 1


def test_a_hung_worker_is_killed_when_its_request_times_out_and_replaced():
    async def scenario(pool: WorkerPool):
        victim = pool.pids()[0]
        with pytest.raises(TimeoutError):
            await pool.run(_hold, 60.0, timeout=1.0)
        assert alive([victim], settle=10.0) == []
        await _until(_healed(pool, victim))
        return victim, await _next_answer(pool)

    pool, (victim, after) = _with_pool(scenario)
    assert victim not in {a["pid"] for a in after} and pool.restarts == 1
