"""``setitup serve``: the Python API over HTTP, warm, and the layout viewer at ``/``.

The server process stays light (no torch): it validates requests with the same pydantic
models as the CLI, keeps recent layouts, and hands planning, grounding, checking and rendering
to the warm worker pool (``setitup.serve.pool``). Errors are JSON, ``{"error": "one line",
"status": N}``, with the CLI's exit-code classes as statuses: bad input 422, an unusable model
502, a full queue 429 (with ``Retry-After``), a request past its time 504. A best-effort layout
is a 200 whose ``report.status`` says ``best-effort``.
"""

from __future__ import annotations

import asyncio
import hmac
import json
import threading
import uuid
from collections import OrderedDict
from contextlib import asynccontextmanager
from dataclasses import dataclass, field
from importlib import resources
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, RedirectResponse, Response
from pydantic import BaseModel, ConfigDict, Field

from setitup.errors import SetItUpError
from setitup.models import GroundRelation, Scene
from setitup.requests import ArrangeRequest
from setitup.serve import work
from setitup.serve.pool import QueueFull, WorkerLost, WorkerPool

#: Paths anyone may fetch without the token: the viewer's page and files, the health probe.
PUBLIC_PAGE, PUBLIC_PREFIXES = "/", ("/health", "/viewer/")
LOOPBACK = ("127.0.0.1", "localhost", "::1")


@dataclass
class ServeConfig:
    """How the server runs; ``setitup serve``'s options."""

    host: str = "127.0.0.1"
    port: int = 8765
    workers: int = 1
    threads: int = 1  # torch threads per worker (docs/serve.md: why one)
    queue: int = 8  # requests waiting beyond those running; one more gets 429
    together: int = 2  # arrange requests alike but for the seed a worker may draw at once
    window: float = 0.03  # seconds a lone such request may wait for one (``serve.pool``)
    max_body: int = 1_000_000  # bytes of a request body
    max_objects: int = 64
    max_candidates: int = 64
    max_time: float = 60.0  # seconds of grounding a request may ask for (its time budget)
    # Seconds a request may run past its time budget (planning, an LLM's calls, refinement,
    # the document) before its worker counts as hung and is killed and replaced.
    overrun: float = 120.0
    grace: float = 30.0  # seconds in-flight requests get at shutdown
    token: str | None = None  # bearer token (required off loopback)
    cors: list[str] = field(default_factory=list)
    llm: dict[str, Any] | None = None  # LLMSettings of --api-base/--llm-option/--max-cost
    layouts: int = 256  # recent layouts kept for /layouts/{id}
    preload: dict[str, dict[str, Any]] = field(default_factory=dict)  # id -> layout document


class PlanRequest(BaseModel):
    """``POST /plan``: what ``setitup plan`` takes."""

    model_config = ConfigDict(extra="forbid")

    family: str = Field(max_length=100)
    instruction: str = Field(max_length=4000)
    objects: list[str] | None = Field(default=None, max_length=200)
    scene: Scene | None = None
    planner: str = Field(default="offline", max_length=100)
    model: str | None = Field(default=None, max_length=500)
    api_base: str | None = Field(default=None, max_length=2000)
    seed: int = Field(default=0, ge=0, le=2**31 - 1)


class CheckRequest(BaseModel):
    """``POST /check``: a posed scene or a layout document (``table``, ``objects`` with
    poses), and optionally the ground relations to measure (default: the layout's own)."""

    model_config = ConfigDict(extra="ignore")

    table: dict[str, Any] | None = None
    objects: list[dict[str, Any]] = Field(max_length=200)
    relations: list[GroundRelation] | None = Field(default=None, max_length=2000)


class HTTPProblem(Exception):
    """An error answered as ``{"error": message, "status": status}``."""

    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None):
        super().__init__(message)
        self.status, self.message, self.headers = status, message, headers or {}


def _problem(status: int, message: str, headers: dict[str, str] | None = None) -> JSONResponse:
    from setitup.llm.redact import redact

    return JSONResponse({"error": redact(message), "status": status}, status_code=status,
                        headers=headers)


class Guard:
    """Pure ASGI middleware: the bearer token (compared in constant time) and the body size
    limit, checked before a request reaches FastAPI."""

    def __init__(self, app, config: ServeConfig) -> None:
        self.app, self.config = app, config

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1")
                   for k, v in scope.get("headers", [])}
        path = scope.get("path", "")
        public = (path == PUBLIC_PAGE or path.startswith(PUBLIC_PREFIXES)
                  or scope["method"] == "OPTIONS")
        if self.config.token and not public:
            given = headers.get("authorization", "")
            expected = f"Bearer {self.config.token}"
            if not hmac.compare_digest(given.encode(), expected.encode()):
                resp = _problem(401, "a bearer token is required (Authorization: Bearer ...)",
                                {"WWW-Authenticate": "Bearer"})
                return await resp(scope, receive, send)
        limit = self.config.max_body
        declared = headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            return await _problem(413, f"request body of {declared} bytes is over the "
                                       f"limit of {limit}")(scope, receive, send)
        seen = 0

        async def counted():
            nonlocal seen
            message = await receive()
            seen += len(message.get("body", b""))
            if seen > limit:
                raise HTTPProblem(413, f"request body is over the limit of {limit} bytes")
            return message

        return await self.app(scope, counted, send)


def _check_limits(config: ServeConfig, request: ArrangeRequest | PlanRequest) -> None:
    count = len(request.scene.objects) if request.scene else len(
        [n for item in request.objects or [] for n in item.split(",") if n.strip()])
    if count > config.max_objects:
        raise HTTPProblem(422, f"{count} objects: this server takes at most "
                               f"{config.max_objects} (--max-objects)")
    candidates = getattr(request, "candidates", 1)
    if candidates > config.max_candidates:
        raise HTTPProblem(422, f"candidates: at most {config.max_candidates} here, got "
                               f"{candidates}")


def _answer(result: dict[str, Any]) -> dict[str, Any]:
    if "error" in result:
        raise HTTPProblem(result["status"], result["error"])
    return result


def _together_key(request: ArrangeRequest, budget: float) -> str | None:
    """Requests with one key may be drawn together (``arrangement.arrange_together``, which
    groups by the planned graph itself): the same request but for its seed. A request that
    names a model is not: an LLM's plans need not agree, and its calls would queue."""
    if request.model is not None:
        return None
    return json.dumps([request.model_dump(mode="json", exclude={"seed"}), budget],
                      sort_keys=True)


def create_app(config: ServeConfig) -> FastAPI:
    """The FastAPI application of ``config`` (its pool starts with the app's lifespan)."""
    pool = WorkerPool(config.workers, config.threads, config.queue, config.together,
                      config.window)
    layouts: OrderedDict[str, dict[str, Any]] = OrderedDict(config.preload)
    renders: dict[tuple[str, str], bytes] = {}
    state: dict[str, Any] = {"registry": None}

    def load() -> None:
        from setitup.registry import get_registry

        state["registry"] = get_registry()
        pool.warm()

    @asynccontextmanager
    async def lifespan(_app: FastAPI):
        threading.Thread(target=load, name="setitup-warm", daemon=True).start()
        monitor = asyncio.create_task(pool.monitor())
        try:
            yield
        finally:
            await asyncio.to_thread(pool.close, config.grace)
            monitor.cancel()

    app = FastAPI(title="setitup", lifespan=lifespan,
                  description="Functional object arrangement: plan, ground and check tabletop "
                              "layouts (the layout document is docs/layout-format.md).")
    app.state.pool, app.state.config = pool, config

    def registry():
        if state["registry"] is None:
            raise HTTPProblem(503, "the server is still loading its plugins; see /health",
                              {"Retry-After": "2"})
        return state["registry"]

    def keep(document: dict[str, Any]) -> str:
        layout_id = uuid.uuid4().hex[:12]
        layouts[layout_id] = document
        while len(layouts) > config.layouts:
            old, _ = layouts.popitem(last=False)
            for view in ("topdown", "render"):
                renders.pop((old, view), None)
        return layout_id

    async def run(fn, *args, timeout: float | None = None, listed: bool = False,
                  key: str | None = None) -> dict[str, Any]:
        """``fn(*args)`` in a worker; ``listed``: ``fn([args[0], ...], *args[1:])``, with
        the other waiting requests of ``key`` (None: alone)."""
        if not pool.accepting:
            raise HTTPProblem(503, pool.warm_error or "the workers are still loading their "
                              "weights; see /health", {"Retry-After": "2"})
        try:
            answer = (await pool.run_together(fn, *args, key=key, timeout=timeout) if listed
                      else await pool.run(fn, *args, timeout=timeout))
            return _answer(answer)
        except QueueFull as exc:
            raise HTTPProblem(429, str(exc), {"Retry-After": str(exc.retry_after)}) from None
        except WorkerLost as exc:
            raise HTTPProblem(503, str(exc), {"Retry-After": str(exc.retry_after)}) from None
        except TimeoutError:
            raise HTTPProblem(504, f"the request took longer than {timeout:.0f} s; its "
                                   "worker was stopped") from None

    @app.exception_handler(HTTPProblem)
    async def _http_problem(_request: Request, exc: HTTPProblem):
        return _problem(exc.status, exc.message, exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _invalid(_request: Request, exc: RequestValidationError):
        from setitup.io import describe_errors

        errors = [e | {"loc": tuple(p for p in e.get("loc", ()) if p != "body")}
                  for e in exc.errors()]
        text = describe_errors(errors, "request")
        return _problem(422, text.splitlines()[0] if text else "request: invalid")

    @app.exception_handler(Exception)
    async def _unexpected(_request: Request, exc: Exception):
        """A bug: still the JSON error format (the traceback goes to the server's log)."""
        return _problem(500, f"internal error: {type(exc).__name__}: {exc}".splitlines()[0])

    @app.exception_handler(SetItUpError)
    async def _setitup_error(_request: Request, exc: SetItUpError):
        failed = work.failure(exc)
        return _problem(failed["status"], failed["error"])

    @app.get("/health")
    async def health():
        """Ready (200) while at least one warm worker lives; 503 before the workers have
        loaded their weights, and while every one is dead or being replaced. ``pids`` are
        the live warm workers' (checked now), ``restarts`` the workers replaced."""
        if pool.warmed_once:
            pool.check()
        ready = pool.ready
        body = {"ready": ready, "workers": config.workers, "live": len(pool.pids()),
                "warming": pool.warming(), "restarts": pool.restarts, "lost": pool.lost,
                "threads": config.threads, "together": config.together, "tasks": pool.tasks,
                "jobs": pool.jobs, "queue": config.queue, "busy": pool.busy,
                "pids": pool.pids(), "warm": pool.warmed, "error": pool.warm_error}
        return JSONResponse(body, status_code=200 if ready else 503)

    @app.get("/families")
    def families():
        from setitup.api import family_summary

        reg = registry()
        out = []
        for fam in sorted(reg.families.values(), key=lambda f: (f.display_order, f.name)):
            summary = family_summary(fam.name, reg)
            out.append({k: summary[k] for k in ("name", "aliases", "description",
                                                 "distribution", "table")})
        return out

    @app.get("/families/{name}")
    def family(name: str):
        from setitup.api import family_summary

        reg = registry()
        summary = family_summary(name, reg)
        try:
            instruction, objects = reg.family(name).default_request()
            summary["default_request"] = {"instruction": instruction, "objects": objects}
        except NotImplementedError:
            summary["default_request"] = None
        return summary

    @app.get("/relations")
    def relations():
        from setitup.api import relation_catalog

        return relation_catalog(registry())

    @app.get("/planners")
    def planners():
        from setitup.api import planner_catalog

        return planner_catalog(registry())

    @app.post("/arrange")
    async def arrange(request: ArrangeRequest):
        """Arrange objects for an instruction: the layout document (docs/layout-format.md)
        with ``id`` and ``links`` to its renders."""
        _check_limits(config, request)
        budget = min(request.time_budget or config.max_time, config.max_time)
        result = await run(work.arrange_together_task, request.model_dump(mode="json"),
                           config.llm, budget, timeout=budget + config.overrun,
                           listed=True, key=_together_key(request, budget))
        document = result["document"]
        layout_id = keep(document)
        return {"id": layout_id, "links": _links(layout_id), **document}

    @app.post("/plan")
    async def plan(request: PlanRequest):
        """The ground relations a planner proposes (``setitup plan --json``)."""
        _check_limits(config, request)
        result = await run(work.plan_task, request.model_dump(mode="json"), config.llm,
                           timeout=config.max_time + config.overrun)
        return result["plan"]

    @app.post("/check")
    async def check(request: CheckRequest):
        """The relations that hold in a posed scene, and how the given ones fare."""
        if len(request.objects) > config.max_objects:
            raise HTTPProblem(422, f"{len(request.objects)} objects: this server takes at "
                                   f"most {config.max_objects} (--max-objects)")
        layout = {"objects": request.objects}
        if request.table is not None:
            layout["table"] = request.table
        rels = None if request.relations is None else [g.model_dump()
                                                        for g in request.relations]
        return (await run(work.check_task, layout, rels, timeout=config.overrun))

    @app.get("/layouts/{layout_id}")
    def layout(layout_id: str):
        if layout_id not in layouts:
            raise HTTPProblem(404, f"no layout {layout_id!r} here (the server keeps the last "
                                   f"{config.layouts})")
        return {"id": layout_id, "links": _links(layout_id), **layouts[layout_id]}

    @app.get("/layouts/{layout_id}/{view}.png")
    async def render(layout_id: str, view: str):
        if view not in ("topdown", "render"):
            raise HTTPProblem(404, f"no view {view!r}: topdown or render")
        if layout_id not in layouts:
            raise HTTPProblem(404, f"no layout {layout_id!r} here")
        key = (layout_id, view)
        if key not in renders:
            renders[key] = (await run(work.render_task, layouts[layout_id], view,
                                      timeout=config.overrun))["png"]
        return Response(renders[key], media_type="image/png")

    viewer = resources.files("setitup.serve") / "viewer"

    @app.get("/", include_in_schema=False)
    def index():
        return FileResponse(str(viewer / "index.html"), media_type="text/html")

    @app.get("/viewer/{name}", include_in_schema=False)
    def viewer_file(name: str):
        types = {".js": "text/javascript", ".css": "text/css", ".html": "text/html"}
        suffix = name[name.rfind("."):] if "." in name else ""
        path = viewer / name
        if suffix not in types or "/" in name or not path.is_file():
            raise HTTPProblem(404, f"no viewer file {name!r}")
        return FileResponse(str(path), media_type=types[suffix])

    @app.get("/view/{layout_id}", include_in_schema=False)
    def view(layout_id: str):
        return RedirectResponse(f"/?layout={layout_id}")

    if config.cors:
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(CORSMiddleware, allow_origins=config.cors,
                           allow_methods=["GET", "POST"],
                           allow_headers=["Authorization", "Content-Type"])
    app.add_middleware(Guard, config=config)
    return app


def _links(layout_id: str) -> dict[str, str]:
    return {"self": f"/layouts/{layout_id}", "topdown": f"/layouts/{layout_id}/topdown.png",
            "render": f"/layouts/{layout_id}/render.png", "viewer": f"/?layout={layout_id}"}
