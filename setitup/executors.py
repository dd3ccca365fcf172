"""Where many independent tasks run: this process, a local process pool, or Ray.

``setitup batch``, ``setitup eval --workers`` and ``setitup train --all --workers`` hand their
tasks (a module-level function and argument tuples) to one of these and take the results as
they finish. Workers run with one torch thread: N workers on N cores do not fight, and a task's
floating-point result does not depend on which executor ran it. Ray is imported only when asked
for (the ``[ray]`` extra).
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from setitup.errors import InvalidInputError

_WORKER_READY = {"done": False}


def prepare_worker(threads: int = 1) -> None:
    """Once per process: one torch thread (N workers must not fight over N cores, and one
    thread everywhere keeps layouts identical across executors), the plugins loaded.
    ``threads``: a server's workers may take a share of the cores each instead (latency over
    executor-independent floats)."""
    if _WORKER_READY["done"]:
        return
    import torch

    torch.set_num_threads(max(1, threads))
    from setitup.llm import session
    from setitup.registry import get_registry

    get_registry()
    session.begin()  # the worker's requests share its models and rule templates
    _WORKER_READY["done"] = True


class InProcess:
    """Runs tasks one after another in this process."""

    name = "in-process"

    def __init__(self) -> None:
        self.workers = 1

    def map(self, fn: Callable[..., Any], tasks: list[tuple]) -> Iterator[Any]:
        import torch

        from setitup.llm.session import command_session

        saved = torch.get_num_threads()
        torch.set_num_threads(1)  # as the workers do, so results match theirs
        try:
            with command_session():  # the command's requests share models and templates
                for args in tasks:
                    yield fn(*args)
        finally:
            torch.set_num_threads(saved)

    def close(self) -> None:
        pass

    def terminate(self) -> None:
        pass


class ProcessPool:
    """Spawned worker processes (a fresh interpreter each: no torch state inherited through
    fork); results come back as they finish."""

    name = "process-pool"

    def __init__(self, workers: int, threads: int = 1) -> None:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        self.workers = workers
        self._pool = ProcessPoolExecutor(max_workers=workers, initializer=prepare_worker,
                                         initargs=(threads,),
                                         mp_context=multiprocessing.get_context("spawn"))

    def submit(self, fn: Callable[..., Any], *args: Any):
        """One task; its ``concurrent.futures.Future`` (``setitup serve`` awaits these)."""
        return self._pool.submit(fn, *args)

    def processes(self) -> list:
        """The live worker processes (``multiprocessing.Process``), for a caller that must
        see them gone. The standard pool keeps them in a private mapping until Python 3.14's
        ``terminate_workers``; read it here, in one place."""
        return [p for p in dict(getattr(self._pool, "_processes", None) or {}).values()
                if p is not None]

    def terminate(self, grace: float = 5.0) -> None:
        """Stop now: queued tasks cancelled, workers still running a task asked to stop
        (SIGTERM) and killed after ``grace`` seconds (0: killed at once, as a hung or
        stopped process must be)."""
        procs = self.processes()
        self._pool.shutdown(wait=False, cancel_futures=True)
        for p in procs:
            if p.is_alive():
                p.terminate() if grace > 0 else p.kill()
        for p in procs:
            p.join(grace)
            if p.is_alive():
                p.kill()
                p.join(5)

    def map(self, fn: Callable[..., Any], tasks: list[tuple]) -> Iterator[Any]:
        from concurrent.futures import as_completed

        futures = [self._pool.submit(fn, *args) for args in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
        finally:
            for future in futures:
                future.cancel()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class Ray:
    """Ray tasks of one CPU each, on a cluster this starts (``address`` None) or joins."""

    name = "ray"

    def __init__(self, address: str | None = None, workers: int | None = None) -> None:
        try:
            import ray
        except ImportError:
            raise InvalidInputError("--ray needs Ray: pip install 'setitup[ray]'") from None
        self._ray = ray
        self._started = not ray.is_initialized()
        if self._started:
            kwargs: dict[str, Any] = {"address": address} if address else {}
            if not address and workers:
                kwargs["num_cpus"] = workers
            ray.init(**kwargs, include_dashboard=False, log_to_driver=False,
                     configure_logging=False)
        self.workers = int(ray.cluster_resources().get("CPU", 1))
        self._remote = None

    def map(self, fn: Callable[..., Any], tasks: list[tuple]) -> Iterator[Any]:
        ray = self._ray
        if self._remote is None:
            self._remote = ray.remote(num_cpus=1)(_prepared_call)
        pending = [self._remote.remote(fn, *args) for args in tasks]
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                yield ray.get(done[0])
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)

    def close(self) -> None:
        if self._started:
            self._ray.shutdown()

    def terminate(self) -> None:
        """Stop now: a cluster this started goes down with its workers; one joined is left
        running (its pending tasks were cancelled when ``map`` was left)."""
        self.close()


def _prepared_call(fn: Callable[..., Any], *args: Any) -> Any:
    """``fn(*args)`` after ``prepare_worker`` (Ray has no pool initializer)."""
    prepare_worker()
    return fn(*args)


def executor(workers: int = 1, ray: bool = False, address: str | None = None):
    """``InProcess`` for one worker, ``ProcessPool`` for several, ``Ray`` when asked for."""
    if ray:
        return Ray(address, workers if workers > 1 else None)
    if workers < 1:
        raise InvalidInputError(f"--workers {workers}: give 1 or more")
    return InProcess() if workers == 1 else ProcessPool(workers)


@contextmanager
def running(workers: int = 1, ray: bool = False, address: str | None = None):
    """An ``executor`` for the length of a ``with`` block: closed (running tasks finished)
    when the block ends, stopped at once (queued tasks cancelled, workers killed) when it
    ends by an exception. Inside the block SIGTERM raises ``SystemExit`` (exit status 143)
    in the main thread: Python's default SIGTERM ends the process without unwinding, and
    spawned pool workers then kept computing for minutes with no parent."""
    runner = executor(workers, ray, address)
    handles = threading.current_thread() is threading.main_thread()  # else it cannot
    if handles:
        previous = signal.signal(signal.SIGTERM, _exit_on_signal)
    try:
        yield runner
    except BaseException:
        runner.terminate()
        raise
    else:
        runner.close()
    finally:
        if handles:
            signal.signal(signal.SIGTERM, signal.SIG_DFL if previous is None else previous)


def _exit_on_signal(signum, frame) -> None:
    raise SystemExit(128 + signum)
