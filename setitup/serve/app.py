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
import logging
import threading
from contextlib import asynccontextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError

from setitup.errors import SetItUpError
from setitup.serve import work
from setitup.serve.problems import HTTPProblem, problem
from setitup.serve.routes import CheckRequest, PlanCall, api_router, viewer_router
from setitup.serve.service import Service

__all__ = ["CheckRequest", "HTTPProblem", "PlanCall", "ServeConfig", "create_app"]

log = logging.getLogger(__name__)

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
    # The folder requests may name mesh files in (relative to it; ``serve.meshfolder``);
    # None: a request naming a mesh is refused.
    meshes: Path | None = None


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
                resp = problem(401, "a bearer token is required (Authorization: Bearer ...)",
                                {"WWW-Authenticate": "Bearer"})
                return await resp(scope, receive, send)
        limit = self.config.max_body
        declared = headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            return await problem(413, f"request body of {declared} bytes is over the "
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


def create_app(config: ServeConfig, pool: Any = None) -> FastAPI:
    """The FastAPI application of ``config``. Its pool (a ``WorkerPool`` unless ``pool`` is
    given: a test's fake) warms and is monitored for the app's lifespan."""
    svc = Service.create(config, pool)
    app = FastAPI(title="setitup", lifespan=_lifespan(svc),
                  description="Functional object arrangement: plan, ground and check tabletop "
                              "layouts (the layout document is docs/layout-format.md).")
    app.state.service, app.state.pool, app.state.config = svc, svc.pool, config
    _install_error_handlers(app)
    app.include_router(api_router)
    app.include_router(viewer_router)
    if config.cors:
        from fastapi.middleware.cors import CORSMiddleware

        app.add_middleware(CORSMiddleware, allow_origins=config.cors,
                           allow_methods=["GET", "POST"],
                           allow_headers=["Authorization", "Content-Type"])
    app.add_middleware(Guard, config=config)
    return app


def _lifespan(svc: Service):
    """Load the plugins and warm the workers in a thread (``/health`` answers meanwhile),
    watch the workers, and stop them at shutdown."""

    @asynccontextmanager
    async def lifespan(_app: FastAPI):
        threading.Thread(target=svc.load, name="setitup-warm", daemon=True).start()
        monitor = asyncio.create_task(svc.pool.monitor())
        try:
            yield
        finally:
            await asyncio.to_thread(svc.pool.close, svc.config.grace)
            monitor.cancel()

    return lifespan


def _install_error_handlers(app: FastAPI) -> None:
    """Every error is the JSON format: ours, validation's, a plugin's, and a bug's."""

    @app.exception_handler(HTTPProblem)
    async def _http_problem(_request: Request, exc: HTTPProblem):
        return problem(exc.status, exc.message, exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _invalid(_request: Request, exc: RequestValidationError):
        from setitup.io import describe_errors

        errors = [e | {"loc": tuple(p for p in e.get("loc", ()) if p != "body")}
                  for e in exc.errors()]
        text = describe_errors(errors, "request")
        return problem(422, text.splitlines()[0] if text else "request: invalid")

    @app.exception_handler(SetItUpError)
    async def _setitup_error(_request: Request, exc: SetItUpError):
        failed = work.failure(exc)
        return problem(failed["status"], failed["error"])

    @app.exception_handler(Exception)
    async def _unexpected(_request: Request, exc: Exception):
        """A bug: still the JSON error format; the traceback goes to the server's log."""
        log.error("unexpected error answering a request", exc_info=exc)
        return problem(500, f"internal error: {type(exc).__name__}: {exc}".splitlines()[0])
