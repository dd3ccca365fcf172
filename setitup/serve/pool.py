"""The server's worker pool: warm processes behind a bounded queue.

Requests wait in at most ``queue`` places behind the ``workers`` that run; one more is refused
(``QueueFull``, HTTP 429) with a ``Retry-After`` from the pace of recent tasks, so a burst
cannot pile up unbounded work. Workers are the batch executors' spawned processes
(``setitup.executors.ProcessPool``), each loaded and warmed once at start.

A task goes to a worker only when one is free, so requests wait here, where those of one
``key`` (arrange requests that differ only in their seed, say) are handed to a worker
together, up to ``together`` at a time: one task for several answers, each what it would be
alone. Under load that is more answers a second (two default dining requests drawn together
take about 0.65x the time of two after another). A lone such request that finds another
worker busy waits ``window`` seconds at most, from when a worker is free for it, for a
companion (a client that was just answered usually asks again within milliseconds, while the
pool hands the freed worker the next request at once); with every worker idle it starts at
once.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from setitup.executors import ProcessPool
from setitup.serve import work


class QueueFull(Exception):
    """Every worker is busy and the queue is full; ``retry_after`` seconds is a fair wait."""

    def __init__(self, retry_after: int):
        super().__init__(f"the server is busy (queue full); retry in {retry_after} s")
        self.retry_after = retry_after


@dataclass(eq=False)
class _Job:
    """One request waiting or running: ``fn(*args)``, or where ``listed``
    ``fn([item, ...], *args)`` for the items of the jobs of its ``key`` handed over together
    (None: alone)."""

    fn: Callable[..., Any]
    args: tuple
    future: asyncio.Future
    listed: bool = False
    key: str | None = None
    item: Any = None
    arrived: float = field(default_factory=time.perf_counter)
    startable: float | None = None  # when a worker was first free for it


class WorkerPool:
    """``workers`` processes of ``threads`` torch threads each, and ``queue`` waiting places;
    up to ``together`` waiting jobs of one key handed to a worker as one task."""

    def __init__(self, workers: int, threads: int, queue: int, together: int = 2,
                 window: float = 0.03) -> None:
        self.workers, self.threads, self.queue = workers, threads, queue
        self.together, self.window = max(1, together), window
        self._pool = ProcessPool(workers, threads)
        self._lock = threading.Lock()
        self._admitted = 0
        self._recent: deque[float] = deque(maxlen=20)  # seconds of the last tasks
        # Touched on the event loop's thread only:
        self._waiting: deque[_Job] = deque()
        self._running = 0  # tasks handed to workers and not finished
        self._timer: asyncio.TimerHandle | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._closed = False
        self.tasks = 0  # tasks started, and the jobs they carried: what /health reports
        self.jobs = 0
        self.ready = False
        self.warmed: list[dict[str, Any]] = []
        self.warm_error: str | None = None

    def warm(self) -> None:
        """Start every worker and warm it (blocking; run in a thread). ``ready`` after."""
        try:
            futures = [self._pool.submit(work.warm) for _ in range(self.workers)]
            self.warmed = [f.result() for f in futures]
            self.ready = True
        except Exception as exc:  # the health endpoint reports it; requests then fail
            self.warm_error = f"{type(exc).__name__}: {exc}"

    @property
    def busy(self) -> int:
        return self._admitted

    def pids(self) -> list[int]:
        return sorted(p.pid for p in self._pool.processes() if p.pid is not None)

    def _retry_after(self) -> int:
        pace = sum(self._recent) / len(self._recent) if self._recent else 2.0
        return max(1, math.ceil(pace * (self._admitted - self.workers + 1) / self.workers))

    async def run(self, fn: Callable[..., dict[str, Any]], *args: Any,
                  timeout: float | None = None) -> dict[str, Any]:
        """``fn(*args)`` in a worker; ``QueueFull`` when there is no place, ``TimeoutError``
        past ``timeout`` seconds (a waiting task is then dropped, a running one discarded)."""
        return await self._submit(_Job(fn, args, asyncio.get_running_loop().create_future()),
                                  timeout)

    async def run_together(self, fn: Callable[..., list[dict[str, Any]]], item: Any,
                           *args: Any, key: str | None,
                           timeout: float | None = None) -> dict[str, Any]:
        """The answer for ``item`` of ``fn([item, ...], *args)``, which may carry other
        waiting items of the same ``key`` (None: alone) and answers each, in order."""
        future = asyncio.get_running_loop().create_future()
        return await self._submit(_Job(fn, args, future, True, key, item), timeout)

    async def _submit(self, job: _Job, timeout: float | None) -> dict[str, Any]:
        with self._lock:
            if self._admitted >= self.workers + self.queue:
                raise QueueFull(self._retry_after())
            self._admitted += 1
        self._loop = asyncio.get_running_loop()
        self._waiting.append(job)
        self._dispatch()
        try:
            return await asyncio.wait_for(job.future, timeout)  # cancels it on timeout
        finally:
            if job in self._waiting:
                self._waiting.remove(job)
            with self._lock:
                self._admitted -= 1
                self._recent.append(time.perf_counter() - job.arrived)

    def _dispatch(self) -> None:
        """Hand waiting jobs to free workers, oldest first, each with up to ``together``-1
        waiting jobs of its key (fewer when several workers are free, so all get work)."""
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
        while self._waiting and self._running < self.workers and not self._closed:
            head = self._waiting[0]
            if head.future.done():  # timed out while waiting
                self._waiting.popleft()
                continue
            jobs = [head]
            if head.listed and head.key is not None and self.together > 1:
                mates = [j for j in self._waiting
                         if j is not head and j.key == head.key and not j.future.done()]
                now = time.perf_counter()
                head.startable = head.startable or now
                wait = head.startable + self.window - now
                if not mates and self._running > 0 and wait > 0:
                    loop = asyncio.get_running_loop()
                    self._timer = loop.call_later(wait, self._dispatch)
                    return
                free = self.workers - self._running
                jobs += mates[:min(self.together, math.ceil((len(mates) + 1) / free)) - 1]
            for j in jobs:
                self._waiting.remove(j)
            self._start(jobs)

    def _start(self, jobs: list[_Job]) -> None:
        head = jobs[0]
        args = ([j.item for j in jobs], *head.args) if head.listed else head.args
        try:
            future = self._pool.submit(head.fn, *args)
        except Exception as exc:  # a broken pool (a worker died): these jobs fail with it
            for job in jobs:
                if not job.future.done():
                    job.future.set_exception(exc)
            return
        self._running += 1
        self.tasks, self.jobs = self.tasks + 1, self.jobs + len(jobs)
        loop = asyncio.get_running_loop()
        future.add_done_callback(
            lambda f: loop.call_soon_threadsafe(self._finished, jobs, f))

    def _finished(self, jobs: list[_Job], future) -> None:
        self._running -= 1
        try:
            result = future.result()
            answers = list(result) if jobs[0].listed else [result]
            outcomes = [(j.future.set_result, a) for j, a in zip(jobs, answers, strict=True)]
        except BaseException as exc:  # a dead worker: every job of the task fails with it
            outcomes = [(j.future.set_exception, exc) for j in jobs]
        for (settle, value), job in zip(outcomes, jobs, strict=True):
            if not job.future.done():  # not timed out meanwhile
                settle(value)
        self._dispatch()

    def close(self, grace: float) -> None:
        """Let running tasks finish for up to ``grace`` seconds, then stop every worker."""
        deadline = time.monotonic() + grace
        while self._admitted and time.monotonic() < deadline:
            time.sleep(0.05)
        self._closed = True
        self._pool.terminate()
        if self._loop is not None:  # requests still waiting are cancelled, not left hanging
            with contextlib.suppress(RuntimeError):  # the loop has closed: nothing waits
                self._loop.call_soon_threadsafe(self._drop_waiting)

    def _drop_waiting(self) -> None:
        while self._waiting:
            self._waiting.popleft().future.cancel()
