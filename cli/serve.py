"""``setitup serve`` (the warm HTTP service and its viewer) and ``setitup view`` (a saved
layout in that viewer)."""

from __future__ import annotations

from pathlib import Path

import typer

from setitup.errors import InvalidInputError

from .common import (
    API_BASE_OPTION,
    LLM_OPTION,
    MAX_COST_OPTION,
    console,
    errors_as_messages,
    fail,
    llm_settings,
)


def _needs_serve_extra():
    try:
        import fastapi  # noqa: F401
        import uvicorn
    except ImportError:
        fail("setitup serve needs FastAPI and uvicorn: pip install 'setitup[serve]'")
    return uvicorn


def _token(token_file: Path | None) -> str | None:
    if token_file is None:
        return None
    try:
        token = token_file.read_text(encoding="utf-8").strip()
    except OSError as exc:
        raise InvalidInputError(f"--token-file {token_file}: {exc.strerror}") from None
    if len(token) < 16 or any(c.isspace() for c in token):
        raise InvalidInputError(f"--token-file {token_file}: the token must be one word of "
                                "16 or more characters")
    return token


def _run(config) -> None:
    """Serve ``config`` until Ctrl-C or SIGTERM (in-flight requests get ``grace`` seconds)."""
    uvicorn = _needs_serve_extra()
    from setitup.serve.app import create_app

    app = create_app(config)
    server = uvicorn.Server(uvicorn.Config(app, host=config.host, port=config.port,
                                           log_level="warning", access_log=False,
                                           timeout_graceful_shutdown=int(config.grace)))
    server.run()


@errors_as_messages
def serve(
    host: str = typer.Option("127.0.0.1", "--host", help="address to bind; anything but "
                             "loopback needs --token-file"),
    port: int = typer.Option(8765, "--port", min=0, max=65535),
    workers: int = typer.Option(1, "--workers", min=1, max=64, help="grounding worker "
                                "processes (each loads the weights once)"),
    threads: int = typer.Option(1, "--threads", min=1, help="torch threads per worker "
                                "(1: about as fast as 2 for one request, and what makes "
                                "requests drawn together bit for bit as alone)"),
    queue: int = typer.Option(8, "--queue", min=0, help="requests that may wait beyond "
                              "those running; one more is answered 429 with Retry-After"),
    together: int = typer.Option(2, "--together", min=1, max=16, help="arrange requests "
                                 "alike but for their seed that a worker may draw at once "
                                 "under load (each answer as it is alone; 1: never)"),
    token_file: Path | None = typer.Option(None, "--token-file", help="file holding the "
                                           "bearer token every API request must carry"),
    max_objects: int = typer.Option(64, "--max-objects", min=1),
    max_time: float = typer.Option(60.0, "--max-time", min=0.1, help="seconds of grounding "
                                   "a request may take (its time budget is capped here)"),
    overrun: float = typer.Option(120.0, "--overrun", min=0.1, help="seconds a request "
                                  "may run past its time budget before its worker counts "
                                  "as hung: the request is answered 504 and the worker "
                                  "replaced"),
    grace: float = typer.Option(30.0, "--grace", min=0.0, help="seconds in-flight requests "
                                "get to finish at shutdown"),
    cors: list[str] = typer.Option([], "--cors-origin", help="allow browser calls from "
                                   "this origin (repeatable; none by default)"),
    meshes: Path | None = typer.Option(None, "--meshes", help="folder requests may name mesh "
                                       "files in (name:FILE, a scene object's mesh), relative "
                                       "to it; without it a request naming a mesh is refused"),
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    max_cost: float | None = MAX_COST_OPTION,
) -> None:
    """Serve the API (POST /arrange, /plan, /check; GET /families, /relations, /planners,
    /health, /layouts/ID/topdown.png) and the layout viewer at /; OpenAPI at /docs."""
    from setitup.serve.app import LOOPBACK, ServeConfig

    token = _token(token_file)
    if meshes is not None and not meshes.is_dir():
        raise InvalidInputError(f"--meshes {meshes}: no such folder")
    if host not in LOOPBACK and token is None:
        fail(f"--host {host} serves beyond this machine: give --token-file with a bearer "
             "token (or bind 127.0.0.1)")
    settings = llm_settings(api_base, llm_option, max_cost)
    config = ServeConfig(host=host, port=port, workers=workers, queue=queue, together=together,
                         threads=threads,
                         token=token, cors=list(cors), max_objects=max_objects,
                         max_time=max_time, overrun=overrun, grace=grace,
                         llm=settings.model_dump(mode="json"),
                         meshes=None if meshes is None else meshes.resolve())
    shown = f"[{host}]" if ":" in host else host
    console.print(f"setitup serving on http://{shown}:{port} ({workers} worker(s) of "
                  f"{config.threads} thread(s), queue {queue}); the viewer is at /, the API "
                  f"at /docs" + ("; every API request needs the bearer token" if token else ""),
                  highlight=False)
    _run(config)


@errors_as_messages
def view(
    layout_file: Path = typer.Argument(..., help="a layout.json that setitup arrange wrote"),
    port: int | None = typer.Option(None, "--port", help="default: a free port"),
    browser: bool = typer.Option(True, "--browser/--no-browser", help="open it in the "
                                 "default browser (else only print its address)"),
) -> None:
    """Open a saved layout in the viewer (a loopback server until Ctrl-C): its relations,
    move and pin objects, arrange again."""
    import json
    import threading
    import webbrowser

    from setitup.io import load_layout
    from setitup.serve import free_port
    from setitup.serve.app import ServeConfig

    load_layout(layout_file)  # a clear error now, not in the page
    document = json.loads(layout_file.read_text(encoding="utf-8"))
    port = port or free_port()
    config = ServeConfig(port=port, preload={"saved": document})
    url = f"http://127.0.0.1:{port}/?layout=saved"
    typer.echo(url)
    if browser:
        threading.Timer(1.0, webbrowser.open, (url,)).start()
    _run(config)
