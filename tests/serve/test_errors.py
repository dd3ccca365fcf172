"""Every error the server can give is the JSON format, the unexpected ones too (fast: no
workers, FastAPI's in-process client)."""

from __future__ import annotations

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient

from setitup.serve.app import ServeConfig, create_app
from setitup.serve.pool import WorkerLost

POSED = {"objects": [{"name": "plate", "size": [0.3, 0.3], "pose": [1.5, 1.0, 0.0]}]}


def _app_whose_pool_raises(exc: BaseException):
    app = create_app(ServeConfig())
    pool = app.state.pool
    pool.warmed_once = True  # as if warm: the route reaches the pool

    async def run(*_args, **_kwargs):
        raise exc

    pool.run = run
    return TestClient(app, raise_server_exceptions=False)


def test_a_bug_in_a_route_is_a_json_500_not_plain_text():
    resp = _app_whose_pool_raises(RuntimeError("boom")).post("/check", json=POSED)
    assert resp.status_code == 500 and resp.headers["content-type"] == "application/json"
    assert resp.json() == {"error": "internal error: RuntimeError: boom", "status": 500}


def test_a_lost_worker_is_a_json_503_with_retry_after():
    resp = _app_whose_pool_raises(WorkerLost("died", 4)).post("/check", json=POSED)
    assert resp.status_code == 503 and resp.headers["Retry-After"] == "4"
    assert resp.json()["status"] == 503 and "died" in resp.json()["error"]
