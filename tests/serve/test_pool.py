"""The server's worker pool: requests of one key that wait together go to a worker as one
task; real spawned worker processes, the functions below run in them."""

from __future__ import annotations

import asyncio
import os
import time

import pytest

from setitup.serve.pool import WorkerPool
from tests.serve.conftest import alive

pytestmark = [pytest.mark.integration, pytest.mark.slow]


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

    pool = WorkerPool(workers=1, threads=1, queue=8, together=2)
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

    pool = WorkerPool(workers=2, threads=1, queue=8, together=2, window=1.0)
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

    pool = WorkerPool(workers=1, threads=1, queue=8, together=2)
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

    pool = WorkerPool(workers=1, threads=1, queue=8)
    workers, waiting, pending = asyncio.run(scenario(pool))
    assert not pending and waiting.cancelled()
    assert workers and alive(workers) == []
