"""``setitup serve``: the HTTP service (``app``), its warm workers (``pool``, ``work``) and the
viewer page (``viewer/``). FastAPI and uvicorn come with the ``serve`` extra."""

from __future__ import annotations

import socket


def free_port() -> int:
    """A loopback port free now (``setitup view``, the tests and the benchmark start on one)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]
