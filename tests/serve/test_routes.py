"""The server's routes over a fake pool, in process (FastAPI's ``TestClient``): what each
route sends the pool, what it answers, and the layout store. Real worker processes and a real
uvicorn are the slow tier's (test_server.py, test_faults.py)."""

from __future__ import annotations

import threading

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient

from setitup.serve import work
from setitup.serve.app import ServeConfig, create_app
from setitup.serve.pool import QueueFull
from setitup.serve.store import LayoutStore

DOCUMENT = {"format": "setitup-layout/1", "objects": [], "report": {"status": "ok"}}


class FakePool:
    """What ``Service`` needs of a ``WorkerPool``; records each call, answers from
    ``answers`` (a function's name -> answer or exception), else runs it in process."""

    def __init__(self, ready: bool = True, **answers):
        self.calls: list[tuple] = []
        self.answers = answers
        self.accepting = self.warmed_once = self.ready = ready
        self.restarts = self.lost = self.tasks = self.jobs = self.busy = self.checked = 0
        self.warmed, self.warm_error = [], None

    def check(self) -> None:
        self.checked += 1

    def pids(self) -> list[int]:
        return [101, 102] if self.ready else []

    def warming(self) -> int:
        return 0 if self.ready else 2

    async def run(self, fn, *args, timeout=None):
        self.calls.append((fn.__name__, args, timeout, None))
        return self._answer(fn, args)

    async def run_together(self, fn, item, *args, key, timeout=None):
        self.calls.append((fn.__name__, (item, *args), timeout, key))
        return self._answer(fn, ([item], *args))

    def _answer(self, fn, args):
        answer = self.answers.get(fn.__name__)
        if isinstance(answer, BaseException):
            raise answer
        return answer if answer is not None else fn(*args)


def client(pool: FakePool, **config) -> TestClient:
    app = create_app(ServeConfig(**config), pool=pool)
    app.state.service.load(warm_workers=False)  # the plugins, as the lifespan would
    return TestClient(app, raise_server_exceptions=False)


def test_health_reports_the_pool_checked_at_the_call():
    up, down = FakePool(), FakePool(ready=False)
    ok = client(up, workers=2).get("/health")
    dead = client(down, workers=2).get("/health")
    assert ok.status_code == 200 and ok.json()["pids"] == [101, 102] and up.checked == 1
    assert ok.json()["live"] == 2 and ok.json()["restarts"] == 0
    assert dead.status_code == 503 and dead.json() | {"ready": False} == dead.json()


def test_arrange_sends_the_task_with_its_time_and_keeps_the_layout():
    pool = FakePool(arrange_together_task={"document": DOCUMENT})
    http = client(pool, max_time=10.0, overrun=5.0)
    resp = http.post("/arrange", json={"family": "dining", "time_budget": 3.0})
    assert resp.status_code == 200
    body = resp.json()
    ((name, args, timeout, key),) = pool.calls
    assert name == "arrange_together_task" and timeout == 3.0 + 5.0
    assert key is not None and args[0]["family"] == "dining" and args[2] == 3.0
    assert http.get(f"/layouts/{body['id']}").json() == body
    assert body["links"]["topdown"] == f"/layouts/{body['id']}/topdown.png"


def test_a_request_naming_a_model_is_never_drawn_together_and_budgets_are_capped():
    pool = FakePool(arrange_together_task={"document": DOCUMENT})
    client(pool, max_time=10.0).post("/arrange", json={"family": "dining", "model": "m",
                                                       "time_budget": 99.0})
    ((_, args, _, key),) = pool.calls
    assert key is None and args[2] == 10.0


def test_limits_answer_before_the_pool_is_asked():
    pool = FakePool()
    http = client(pool, max_objects=2)
    many = http.post("/arrange", json={"family": "dining", "objects": ["a", "b", "c"]})
    assert many.status_code == 422 and "at most 2" in many.json()["error"]
    assert pool.calls == []


@pytest.mark.parametrize(("raised", "status", "header"), [
    (QueueFull(3), 429, "3"), (TimeoutError(), 504, None)])
def test_the_pools_refusals_are_their_http_problems(raised, status, header):
    resp = client(FakePool(check_task=raised)).post("/check", json={"objects": []})
    assert resp.status_code == status and resp.json()["status"] == status
    assert resp.headers.get("Retry-After") == header


def test_a_tasks_own_error_is_its_status_and_line():
    failed = FakePool(plan_task={"error": "unknown family 'x'", "status": 422})
    resp = client(failed).post("/plan", json={"family": "x", "instruction": "y"})
    assert resp.status_code == 422 and resp.json() == {"error": "unknown family 'x'",
                                                        "status": 422}


def test_a_render_is_made_once_in_a_worker_then_served_from_the_store():
    pool = FakePool(arrange_together_task={"document": DOCUMENT},
                    render_task={"png": b"\x89PNG-fake"})
    http = client(pool)
    layout_id = http.post("/arrange", json={"family": "dining"}).json()["id"]
    first = http.get(f"/layouts/{layout_id}/topdown.png")
    second = http.get(f"/layouts/{layout_id}/topdown.png")
    assert first.content == second.content == b"\x89PNG-fake"
    assert [c[0] for c in pool.calls] == ["arrange_together_task", "render_task"]
    missing = http.get("/layouts/nope")
    assert missing.status_code == 404 and missing.json()["status"] == 404


def test_families_are_summarised_once(monkeypatch):
    import setitup.api

    seen = []
    real = setitup.api.family_summary
    monkeypatch.setattr(setitup.api, "family_summary",
                        lambda name, reg: seen.append(name) or real(name, reg))
    http = client(FakePool())
    first, second = http.get("/families").json(), http.get("/families").json()
    assert first == second and "dining_table" in {f["name"] for f in first}
    assert len(seen) == len(first)  # the second call computed nothing


def test_the_store_drops_the_oldest_layout_with_its_renders():
    store = LayoutStore(2)
    a = store.add({"n": 1})
    store.keep_render(a, "topdown", b"png")
    b, c = store.add({"n": 2}), store.add({"n": 3})
    assert store.get(a) is None and store.render(a, "topdown") is None
    assert store.get(b) == {"n": 2} and store.get(c) == {"n": 3} and len(store) == 2
    store.keep_render(a, "topdown", b"late")  # its layout is gone: not kept
    assert store.render(a, "topdown") is None


def test_the_store_is_safe_while_one_thread_adds_and_others_read():
    store, errors, ids = LayoutStore(8), [], []
    stop = threading.Event()

    def read():
        while not stop.is_set():
            for layout_id in list(ids[-16:]):
                try:
                    found = store.get(layout_id)
                    assert found is None or found["id"] == layout_id
                except Exception as exc:  # any error fails the test
                    errors.append(exc)

    readers = [threading.Thread(target=read) for _ in range(3)]
    for t in readers:
        t.start()
    for i in range(3000):
        layout_id = store.add({"id": None, "i": i})
        store.get(layout_id)["id"] = layout_id
        ids.append(layout_id)
    stop.set()
    for t in readers:
        t.join(10)
    assert errors == [] and len(store) == 8


def test_the_fake_pool_is_shaped_like_the_real_one():
    """The fake stands for ``WorkerPool``: every attribute the service reads exists there."""
    from setitup.serve.pool import WorkerPool

    real = WorkerPool(1, 1, 0)
    for name in ("run", "run_together", "accepting", "ready", "check", "pids", "warming",
                 "restarts", "lost", "tasks", "jobs", "busy", "warmed", "warm_error",
                 "warmed_once", "warm", "monitor", "close"):
        assert hasattr(real, name), name
    assert work.arrange_together_task.__name__ == "arrange_together_task"
