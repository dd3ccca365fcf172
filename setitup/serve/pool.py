"""The server's worker pool: warm processes behind a bounded queue.

Requests wait in at most ``queue`` places behind the ``workers`` that run; one more is refused
(``QueueFull``, HTTP 429) with a ``Retry-After`` from the pace of recent tasks, so a burst
cannot pile up unbounded work. Workers are the batch executors' spawned processes
(``setitup.executors.ProcessPool``), each loaded and warmed once at start.
"""

from __future__ import annotations

import asyncio
import math
import threading
import time
from collections import deque
from collections.abc import Callable
from typing import Any

from setitup.executors import ProcessPool
from setitup.serve import work


class QueueFull(Exception):
    """Every worker is busy and the queue is full; ``retry_after`` seconds is a fair wait."""

    def __init__(self, retry_after: int):
        super().__init__(f"the server is busy (queue full); retry in {retry_after} s")
        self.retry_after = retry_after


class WorkerPool:
    """``workers`` processes of ``threads`` torch threads each, and ``queue`` waiting places."""

    def __init__(self, workers: int, threads: int, queue: int) -> None:
        self.workers, self.threads, self.queue = workers, threads, queue
        self._pool = ProcessPool(workers, threads)
        self._lock = threading.Lock()
        self._admitted = 0
        self._recent: deque[float] = deque(maxlen=20)  # seconds of the last tasks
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
        past ``timeout`` seconds (a queued task is then cancelled, a running one discarded)."""
        with self._lock:
            if self._admitted >= self.workers + self.queue:
                raise QueueFull(self._retry_after())
            self._admitted += 1
        started = time.perf_counter()
        future = self._pool.submit(fn, *args)
        try:
            return await asyncio.wait_for(asyncio.wrap_future(future), timeout)
        finally:
            future.cancel()
            with self._lock:
                self._admitted -= 1
                self._recent.append(time.perf_counter() - started)

    def close(self, grace: float) -> None:
        """Let running tasks finish for up to ``grace`` seconds, then stop every worker."""
        deadline = time.monotonic() + grace
        while self._admitted and time.monotonic() < deadline:
            time.sleep(0.05)
        self._pool.terminate()
