"""What the routes share: the configuration, the worker pool, the layout store and the
registry, behind one object that ``create_app`` builds and a test can build with a fake pool.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any

from setitup.models import object_names
from setitup.serve.pool import QueueFull, WorkerLost, WorkerPool
from setitup.serve.problems import HTTPProblem
from setitup.serve.store import LayoutStore

if TYPE_CHECKING:
    from setitup.calls import ArrangeCall
    from setitup.serve.app import ServeConfig


@dataclass
class Service:
    """One server's state. ``pool``: anything with ``WorkerPool``'s ``run``,
    ``run_together``, ``accepting``, ``ready``, ``check``, ``pids`` and counters."""

    config: ServeConfig
    pool: Any
    store: LayoutStore = field(init=False)
    _registry: Any = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.store = LayoutStore(self.config.layouts, self.config.preload)

    @classmethod
    def create(cls, config: ServeConfig, pool: Any = None) -> Service:
        """The service of ``config``, with a real ``WorkerPool`` unless ``pool`` is given."""
        if pool is None:
            pool = WorkerPool(config.workers, config.threads, config.queue, config.together,
                              config.window)
        return cls(config, pool)

    def load(self, warm_workers: bool = True) -> None:
        """Load the plugins and (blocking: run in a thread) warm the workers."""
        from setitup.registry import get_registry

        self._registry = get_registry()
        if warm_workers:
            self.pool.warm()

    def registry(self):
        if self._registry is None:
            raise HTTPProblem(503, "the server is still loading its plugins; see /health",
                              {"Retry-After": "2"})
        return self._registry

    @cached_property
    def families(self) -> list[dict[str, Any]]:
        """``GET /families``, computed once: each family's summary extracts the relations of
        its examples (about 0.2 s), and the registry does not change while serving."""
        from setitup.api import family_summary

        reg = self.registry()
        out = []
        for fam in sorted(reg.families.values(), key=lambda f: (f.display_order, f.name)):
            summary = family_summary(fam.name, reg)
            out.append({k: summary[k] for k in ("name", "aliases", "description",
                                                 "distribution", "table")})
        return out

    async def run(self, fn, *args, timeout: float | None = None, listed: bool = False,
                  key: str | None = None) -> dict[str, Any]:
        """``fn(*args)`` in a worker; ``listed``: ``fn([args[0], ...], *args[1:])``, with
        the other waiting requests of ``key`` (None: alone). The pool's refusals and faults
        become their HTTP problems; a task's own error (``{"error", "status"}``) too."""
        pool = self.pool
        if not pool.accepting:
            raise HTTPProblem(503, pool.warm_error or "the workers are still loading their "
                              "weights; see /health", {"Retry-After": "2"})
        try:
            answer = (await pool.run_together(fn, *args, key=key, timeout=timeout) if listed
                      else await pool.run(fn, *args, timeout=timeout))
        except QueueFull as exc:
            raise HTTPProblem(429, str(exc), {"Retry-After": str(exc.retry_after)}) from None
        except WorkerLost as exc:
            raise HTTPProblem(503, str(exc), {"Retry-After": str(exc.retry_after)}) from None
        except TimeoutError:
            raise HTTPProblem(504, f"the request took longer than {timeout:.0f} s; its "
                                   "worker was stopped") from None
        if "error" in answer:
            raise HTTPProblem(answer["status"], answer["error"])
        return answer

    def health(self) -> tuple[dict[str, Any], int]:
        """``GET /health``'s body and status: the workers checked now."""
        pool, config = self.pool, self.config
        if pool.warmed_once:
            pool.check()
        ready = pool.ready
        pids = pool.pids()
        body = {"ready": ready, "workers": config.workers, "live": len(pids),
                "warming": pool.warming(), "restarts": pool.restarts, "lost": pool.lost,
                "threads": config.threads, "together": config.together, "tasks": pool.tasks,
                "jobs": pool.jobs, "queue": config.queue, "busy": pool.busy, "pids": pids,
                "warm": pool.warmed, "error": pool.warm_error}
        return body, 200 if ready else 503

    def check_limits(self, request) -> None:
        """An arrange or plan request within this server's object and candidate limits."""
        config = self.config
        count = (len(request.scene.objects) if request.scene
                 else len(object_names(request.objects)))
        if count > config.max_objects:
            raise HTTPProblem(422, f"{count} objects: this server takes at most "
                                   f"{config.max_objects} (--max-objects)")
        candidates = getattr(request, "candidates", 1)
        if candidates > config.max_candidates:
            raise HTTPProblem(422, f"candidates: at most {config.max_candidates} here, got "
                                   f"{candidates}")


def together_key(request: ArrangeCall, budget: float) -> str | None:
    """Requests with one key may be drawn together (``arrangement.arrange_together``, which
    groups by the planned graph itself): the same request but for its seed. A request that
    names a model is not: an LLM's plans need not agree, and its calls would queue."""
    if request.model is not None:
        return None
    return json.dumps([request.model_dump(mode="json", exclude={"seed"}), budget],
                      sort_keys=True)
