"""The server's worker pool: warm processes behind a bounded queue, replaced when they die.

Requests wait in at most ``queue`` places behind the ``workers`` that run; one more is refused
(``QueueFull``, HTTP 429) with a ``Retry-After`` from the pace of recent tasks, so a burst
cannot pile up unbounded work. Each worker is a process of its own (a one-process
``setitup.executors.ProcessPool``), loaded and warmed once.

A task goes to a worker only when one is free, so requests wait here, where those of one
``key`` (arrange requests that differ only in their seed, say) are handed to a worker
together, up to ``together`` at a time: one task for several answers, each what it would be
alone. Under load that is more answers a second (two default dining requests drawn together
take about 0.8x the time of two after another). A lone such request that finds another
worker busy waits ``window`` seconds at most, from when a worker is free for it, for a
companion (a client that was just answered usually asks again within milliseconds, while the
pool hands the freed worker the next request at once); with every worker idle it starts at
once.

A worker that dies (killed, crashed, out of memory, ``os._exit``) is replaced by a fresh one,
warmed before it takes work. Why one process per worker: a standard process pool is broken
for good once any of its processes dies, and every later request failed with it. The task
the dead worker ran fails with ``WorkerLost`` (the server answers 503 with ``Retry-After``;
it is not retried, since the request may be what killed it); requests still waiting are not
lost, they go to the next free worker. A task whose every request has given up waiting
(its timeout: the server's ``--max-time`` plus ``--overrun``) counts as hung: its worker is
killed and replaced the same way. ``ready`` holds while at least one warm worker lives.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import os
import signal
import threading
import time
from collections import deque
from collections.abc import Callable
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any

from setitup.executors import ProcessPool
from setitup.serve import work

#: Seconds between checks for workers that died while idle, and the longest wait before
#: warming another replacement after one failed to warm.
MONITOR_INTERVAL, MAX_BACKOFF = 0.5, 30.0


class QueueFull(Exception):
    """Every worker is busy and the queue is full; ``retry_after`` seconds is a fair wait."""

    def __init__(self, retry_after: int):
        super().__init__(f"the server is busy (queue full); retry in {retry_after} s")
        self.retry_after = retry_after


class WorkerLost(Exception):
    """The worker running this request died or was stopped for hanging; another one takes
    its place, so the request may be sent again after ``retry_after`` seconds."""

    def __init__(self, reason: str, retry_after: int):
        super().__init__(f"the worker running this request {reason}; it is being replaced, "
                         f"retry in {retry_after} s")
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
    worker: _Worker | None = None  # while it runs


@dataclass(eq=False)
class _Worker:
    """One worker process: ``warming`` until it has loaded its weights, then ``idle`` or
    ``busy`` (running ``jobs``), ``gone`` once it died or was stopped."""

    executor: ProcessPool
    state: str = "warming"
    jobs: list[_Job] = field(default_factory=list)
    pid: int | None = None
    warm: dict[str, Any] | None = None

    def alive(self) -> bool:
        return any(p.is_alive() for p in self.executor.processes())


class WorkerPool:
    """``workers`` processes of ``threads`` torch threads each, and ``queue`` waiting places;
    up to ``together`` waiting jobs of one key handed to a worker as one task."""

    def __init__(self, workers: int, threads: int, queue: int, together: int = 2,
                 window: float = 0.03,
                 warm: Callable[[], dict[str, Any]] = work.warm) -> None:
        """``warm``: what a new worker runs before it takes work (a module-level function
        returning at least its ``pid`` and the ``seconds`` it took)."""
        self.workers, self.threads, self.queue = workers, threads, queue
        self._warm = warm
        self.together, self.window = max(1, together), window
        self._lock = threading.Lock()  # _admitted, _closed and the list of workers
        self._admitted = 0
        self._recent: deque[float] = deque(maxlen=20)  # seconds of the last tasks
        self._workers: list[_Worker] = []
        # Touched on the event loop's thread only:
        self._waiting: deque[_Job] = deque()
        self._timer: asyncio.TimerHandle | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._backoff = 1.0
        self._closed = False
        self.tasks = 0  # tasks started, and the jobs they carried: what /health reports
        self.jobs = 0
        self.restarts = 0  # workers replaced after they died or hung
        self.lost = 0  # tasks that failed because their worker died or hung
        self.warmed_once = False
        self.warmed: list[dict[str, Any]] = []
        self.warm_error: str | None = None

    # -- starting and replacing workers ----------------------------------------------------

    def warm(self) -> None:
        """Start every worker and warm it (blocking; run in a thread). ``ready`` after."""
        try:
            started = [self._spawn() for _ in range(self.workers)]
            for worker, future in started:
                worker.warm = future.result()
                worker.pid, worker.state = worker.warm["pid"], "idle"
            self.warmed = [w.warm for w, _ in started]
            self.warmed_once = True
        except Exception as exc:  # the health endpoint reports it; requests then fail
            self.warm_error = f"{type(exc).__name__}: {exc}"

    def _spawn(self) -> tuple[_Worker, Any]:
        """A new worker process, warming: it and the future of its ``work.warm``."""
        executor = ProcessPool(1, self.threads)
        worker = _Worker(executor)
        with self._lock:
            if self._closed:
                executor.terminate(grace=0)
                raise RuntimeError("the pool is closed")
            self._workers.append(worker)
        return worker, executor.submit(self._warm)

    def _replace(self, worker: _Worker) -> None:
        """On the loop: ``worker`` is gone (its process killed if still alive); a new one
        warms in its place and takes work once warm."""
        if worker.state == "gone":
            return
        worker.state, worker.jobs = "gone", []
        with self._lock:
            if worker in self._workers:
                self._workers.remove(worker)
        threading.Thread(target=worker.executor.terminate, kwargs={"grace": 0},
                         name="setitup-reap", daemon=True).start()
        self._start_replacement()

    def _start_replacement(self) -> None:
        try:
            new, future = self._spawn()
        except RuntimeError:  # closed meanwhile
            return
        loop = self._loop
        assert loop is not None
        future.add_done_callback(
            lambda f: loop.call_soon_threadsafe(self._replacement_warmed, new, f))

    def _replacement_warmed(self, worker: _Worker, future) -> None:
        if worker.state == "gone":
            return
        try:
            worker.warm = future.result()
        except BaseException as exc:  # it died while warming, or warming failed: again later
            self.warm_error = f"a replacement worker failed to warm: {type(exc).__name__}"
            worker.state = "gone"
            with self._lock:
                if worker in self._workers:
                    self._workers.remove(worker)
            threading.Thread(target=worker.executor.terminate, kwargs={"grace": 0},
                             daemon=True).start()
            assert self._loop is not None
            self._loop.call_later(self._backoff, self._start_replacement)
            self._backoff = min(MAX_BACKOFF, self._backoff * 2)
            return
        worker.pid, worker.state = worker.warm["pid"], "idle"
        self.restarts += 1
        self._backoff = 1.0
        self._dispatch()

    def check(self) -> None:
        """On the loop: replace idle or warm-looking workers whose process has died (a busy
        one's task fails first, and ``_finished`` replaces it)."""
        if self._loop is None:
            self._loop = asyncio.get_running_loop()
        for worker in list(self._workers):
            if worker.state == "idle" and not worker.alive():
                self._replace(worker)

    async def monitor(self) -> None:
        """Check the workers every ``MONITOR_INTERVAL`` seconds until the pool closes (the
        server runs this as a task): a worker that dies idle is replaced before a request
        finds it gone."""
        while not self._closed:
            if self.warmed_once:
                self.check()
            await asyncio.sleep(MONITOR_INTERVAL)

    # -- what /health reports ---------------------------------------------------------------

    @property
    def ready(self) -> bool:
        """Every worker warmed once (the start), and at least one warm worker lives."""
        return self.warmed_once and bool(self.live())

    @property
    def accepting(self) -> bool:
        """Requests are taken (and wait while every worker is being replaced): the workers
        warmed once and the pool is open."""
        return self.warmed_once and not self._closed

    def live(self) -> list[_Worker]:
        return [w for w in list(self._workers) if w.state in ("idle", "busy") and w.alive()]

    @property
    def busy(self) -> int:
        return self._admitted

    def pids(self) -> list[int]:
        """The live warm workers' pids."""
        return sorted(w.pid for w in self.live() if w.pid is not None)

    def warming(self) -> int:
        return sum(w.state == "warming" for w in list(self._workers))

    def _retry_after(self) -> int:
        pace = sum(self._recent) / len(self._recent) if self._recent else 2.0
        return max(1, math.ceil(pace * (self._admitted - self.workers + 1) / self.workers))

    def _warm_seconds(self) -> int:
        """About how long a replacement takes to warm: the slowest warm seen."""
        seen = [w.warm["seconds"] for w in list(self._workers) if w.warm]
        return max(1, math.ceil(max(seen, default=5.0)))

    # -- running requests -------------------------------------------------------------------

    async def run(self, fn: Callable[..., dict[str, Any]], *args: Any,
                  timeout: float | None = None) -> dict[str, Any]:
        """``fn(*args)`` in a worker; ``QueueFull`` when there is no place, ``TimeoutError``
        past ``timeout`` seconds (a waiting task is then dropped, a running one's worker
        killed and replaced), ``WorkerLost`` when its worker died under it."""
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
            self._abandon(job)
            with self._lock:
                self._admitted -= 1
                self._recent.append(time.perf_counter() - job.arrived)

    def _abandon(self, job: _Job) -> None:
        """A job's caller stopped waiting (its timeout): where every job of the task its
        worker runs is abandoned, the worker is hung or wasting itself, and is replaced."""
        worker = job.worker
        if worker is None or worker.state != "busy" or not job.future.cancelled():
            return
        if all(j.future.done() for j in worker.jobs):
            self.lost += 1
            self._kill(worker)
            self._replace(worker)

    @staticmethod
    def _kill(worker: _Worker) -> None:
        for p in worker.executor.processes():
            if p.pid is not None:
                with contextlib.suppress(ProcessLookupError):
                    os.kill(p.pid, signal.SIGKILL)

    def _idle(self) -> list[_Worker]:
        return [w for w in self._workers if w.state == "idle"]

    def _dispatch(self) -> None:
        """Hand waiting jobs to idle workers, oldest first, each with up to ``together``-1
        waiting jobs of its key (fewer when several workers are idle, so all get work)."""
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None
        while self._waiting and self._idle() and not self._closed:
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
                running = any(w.state == "busy" for w in self._workers)
                if not mates and running and wait > 0:
                    loop = asyncio.get_running_loop()
                    self._timer = loop.call_later(wait, self._dispatch)
                    return
                free = len(self._idle())
                jobs += mates[:min(self.together, math.ceil((len(mates) + 1) / free)) - 1]
            for j in jobs:
                self._waiting.remove(j)
            self._start(self._idle()[0], jobs)

    def _start(self, worker: _Worker, jobs: list[_Job]) -> None:
        head = jobs[0]
        args = ([j.item for j in jobs], *head.args) if head.listed else head.args
        try:
            future = worker.executor.submit(head.fn, *args)
        except (BrokenProcessPool, RuntimeError):  # it died idle: the jobs wait for another
            self._waiting.extendleft(reversed(jobs))
            self._replace(worker)
            return
        worker.state, worker.jobs = "busy", jobs
        for j in jobs:
            j.worker = worker
        self.tasks, self.jobs = self.tasks + 1, self.jobs + len(jobs)
        loop = asyncio.get_running_loop()
        future.add_done_callback(
            lambda f: loop.call_soon_threadsafe(self._finished, worker, jobs, f))

    def _finished(self, worker: _Worker, jobs: list[_Job], future) -> None:
        for j in jobs:
            j.worker = None
        if worker.state == "gone":  # killed as hung: its jobs were answered already
            outcomes = [(j.future.set_exception, WorkerLost("was stopped", 1)) for j in jobs]
        else:
            try:
                result = future.result()
                answers = list(result) if jobs[0].listed else [result]
                outcomes = [(j.future.set_result, a) for j, a in zip(jobs, answers, strict=True)]
                worker.state, worker.jobs = "idle", []
            except BrokenProcessPool:  # the worker died under its task
                self.lost += 1
                live = [w for w in self.live() if w is not worker]
                lost = WorkerLost("died", 1 if live else self._warm_seconds())
                outcomes = [(j.future.set_exception, lost) for j in jobs]
                self._replace(worker)
            except BaseException as exc:  # the task raised (a bug): the worker lives on
                outcomes = [(j.future.set_exception, exc) for j in jobs]
                worker.state, worker.jobs = "idle", []
        for (settle, value), job in zip(outcomes, jobs, strict=True):
            if not job.future.done():  # not timed out meanwhile
                settle(value)
        self._dispatch()

    # -- stopping ---------------------------------------------------------------------------

    def close(self, grace: float) -> None:
        """Let running tasks finish for up to ``grace`` seconds, then stop every worker
        (those warming too; none is started after)."""
        deadline = time.monotonic() + grace
        while self._admitted and time.monotonic() < deadline:
            time.sleep(0.05)
        with self._lock:
            self._closed = True
            workers, self._workers = list(self._workers), []
        for worker in workers:
            worker.executor.terminate()
        if self._loop is not None:  # requests still waiting are cancelled, not left hanging
            with contextlib.suppress(RuntimeError):  # the loop has closed: nothing waits
                self._loop.call_soon_threadsafe(self._drop_waiting)

    def _drop_waiting(self) -> None:
        while self._waiting:
            self._waiting.popleft().future.cancel()
