"""``setitup serve`` over real HTTP: a real uvicorn on a loopback port, real worker processes."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from tests.serve.conftest import CLI, alive, free_port, running

pytestmark = [pytest.mark.integration, pytest.mark.slow]

DINING = ["serving_plate_1", "fork_1", "knife_1", "glass_1"]


def test_health_is_503_until_the_workers_are_warm_then_ready(tmp_path):
    with running(tmp_path, "--workers", "1", ready=False) as server:
        seen = server.wait_ready()
    assert seen[0]["status"] == 503 and seen[0]["ready"] is False
    assert seen[-1]["status"] == 200 and seen[-1]["ready"] is True
    assert len(seen[-1]["pids"]) == 1 and seen[-1]["warm"][0]["pid"] == seen[-1]["pids"][0]


def test_arrange_returns_the_layout_document_and_keeps_it_for_renders(server):
    with server.client() as http:
        resp = http.post("/arrange", json={"family": "dining", "instruction": "dinner for one",
                                           "objects": DINING, "seed": 3})
        assert resp.status_code == 200, resp.text
        doc = resp.json()
        assert doc["format"] == "setitup-layout/1" and doc["family"] == "dining_table"
        assert sorted(o["name"] for o in doc["objects"]) == sorted(DINING)
        assert all(len(o["pose"]) == 3 for o in doc["objects"])
        assert doc["report"]["status"] in ("ok", "best-effort") and doc["relations"]
        kept = http.get(doc["links"]["self"]).json()
        assert kept["objects"] == doc["objects"]
        png = http.get(doc["links"]["topdown"])
        assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"
        again = http.post("/arrange", json={"family": "dining", "instruction": "dinner for one",
                                            "objects": DINING, "seed": 3}).json()
    assert [o["pose"] for o in again["objects"]] == [o["pose"] for o in doc["objects"]]


def test_arrange_keeps_a_fixed_object_exactly_and_regrounds_the_rest(server):
    pose = [1.234567, 0.4321, 0.25]
    with server.client() as http:
        doc = http.post("/arrange", json={"family": "dining", "instruction": "dinner for one",
                                          "objects": DINING,
                                          "fixed": {"glass_1": pose}}).json()
    glass = next(o for o in doc["objects"] if o["name"] == "glass_1")
    assert glass["pose"] == pose and glass["fixed"] is True


def test_plan_and_check_answer_like_the_cli(server):
    with server.client() as http:
        plan = http.post("/plan", json={"family": "dining", "instruction": "dinner for one",
                                        "objects": DINING})
        assert plan.status_code == 200, plan.text
        relations = plan.json()["relations"]
        assert ["left_of", "fork_1", "serving_plate_1"] in relations
        doc = http.post("/arrange", json={"family": "dining", "instruction": "dinner for one",
                                          "objects": DINING}).json()
        checked = http.post("/check", json={"table": doc["table"], "objects": doc["objects"],
                                            "relations": relations})
        assert checked.status_code == 200, checked.text
        body = checked.json()
        assert body["holds"], "a laid-out table has relations that hold"
        assert body["report"]["total"] == len(relations)
        # Move the fork to the plate's right: the checker must see left_of fail.
        objects = [dict(o) for o in doc["objects"]]
        plate = next(o for o in objects if o["name"] == "serving_plate_1")
        fork = next(o for o in objects if o["name"] == "fork_1")
        fork["pose"] = [plate["pose"][0] + 0.4, plate["pose"][1], 0.0]
        moved = http.post("/check", json={"table": doc["table"], "objects": objects,
                                          "relations": relations}).json()
    left = next(r for r in moved["report"]["relations"]
                if r["relation"] == ["left_of", "fork_1", "serving_plate_1"])
    assert left["holds"] is False and left["violation"] > 0


def test_a_structured_request_arranges_over_http_as_the_python_api_does(server):
    """The three-people request of tests/test_cli_request.py: the same plan, request and
    wishes over HTTP as through ``setitup.arrange`` (the poses may differ in the last bits:
    the server's workers run one torch thread), every part met."""
    import setitup
    from tests.test_cli_request import OBJECTS, THREE

    objects = OBJECTS.split(",")
    with server.client() as http:
        resp = http.post("/arrange", json={"family": "dining", "objects": objects,
                                           "request": THREE})
        plan = http.post("/plan", json={"family": "dining", "objects": objects,
                                        "request": THREE})
    assert resp.status_code == 200 and plan.status_code == 200, resp.text + plan.text
    doc, api = resp.json(), setitup.arrange(family="dining", objects=objects,
                                            request=THREE).document()
    assert doc["report"]["status"] == "ok" == api["report"]["status"]
    assert doc["relations"] == api["relations"] == plan.json()["relations"]
    assert doc["request"] == api["request"] == plan.json()["request"]
    assert [(w["text"], w["held"]) for w in doc["report"]["wishes"]] == [
        (w["text"], True) for w in api["report"]["wishes"]]


def test_listings_mirror_the_registry(server, registry):
    with server.client() as http:
        families = http.get("/families").json()
        relations = http.get("/relations").json()
        planners = http.get("/planners").json()
        dining = http.get("/families/dining").json()
        missing = http.get("/families/nope")
    with server.client() as http:
        openapi = http.get("/openapi.json").json()
    assert {"/arrange", "/plan", "/check", "/health"} <= set(openapi["paths"])
    assert {f["name"] for f in families} == set(registry.families)
    assert {r["name"] for r in relations} == set(registry.relations)
    assert {p["name"] for p in planners} == set(registry.planners)
    assert dining["default_request"]["objects"]
    assert missing.status_code == 422 and "unknown task family 'nope'" in missing.json()["error"]


def test_requests_that_wait_together_are_drawn_together_and_answered_as_alone(server):
    """Two requests alike but for the seed, waiting behind a long one, go to the worker as
    one task (the health counters say so) and get exactly the answers they get alone."""
    body = {"family": "dining", "instruction": "dinner for one", "objects": DINING}
    with server.client() as http:
        alone = {seed: http.post("/arrange", json=body | {"seed": seed}).json()
                 for seed in (1, 2)}
        # A request naming a model is never drawn with others (the offline planner
        # ignores the model, so its answer is seed 1's).
        named = http.post("/arrange", json=body | {"seed": 1, "model": "any/model"})
        assert named.status_code == 200, named.text
        assert named.json()["objects"] == alone[1]["objects"]
        before = http.get("/health").json()
    with ThreadPoolExecutor(3) as ex:
        long = ex.submit(httpx.post, server.url + "/arrange", timeout=300,
                         json={"family": "dining", "candidates": 48})
        deadline = time.monotonic() + 60
        while httpx.get(server.url + "/health").json()["busy"] == 0:
            assert time.monotonic() < deadline, "the long request never started"
            time.sleep(0.02)
        waiting = {seed: ex.submit(httpx.post, server.url + "/arrange", timeout=300,
                                   json=body | {"seed": seed}) for seed in (1, 2)}
        answers = {seed: f.result().json() for seed, f in waiting.items()}
        assert long.result().status_code == 200
    after = httpx.get(server.url + "/health").json()
    assert (after["tasks"] - before["tasks"], after["jobs"] - before["jobs"]) == (2, 3)
    for seed in (1, 2):
        assert [o["pose"] for o in answers[seed]["objects"]] == \
            [o["pose"] for o in alone[seed]["objects"]]
        assert answers[seed]["relations"] == alone[seed]["relations"]


@pytest.mark.parametrize(("body", "message"), [
    ({"family": "dining", "candidates": 0}, "request: candidates: Input should be greater"),
    ({"family": "nope", "instruction": "x", "objects": ["a"]}, "unknown task family 'nope'"),
    ({"family": "dining", "colour": "red"}, "request: colour: Extra inputs are not permitted"),
    ({"family": "dining", "instruction": "dinner", "objects": ["fork_1"],
      "fixed": {"fork_1": [1.0, "x"]}}, "request: fixed"),
    ({"family": "dining", "instruction": "dinner", "objects": ["fork_1"],
      "fixed": {"spoon_9": [1.0, 1.0]}}, "fixed object 'spoon_9' is not among the objects"),
    ({"family": "dining", "objects": ["fork_1", "knife_1"],
      "relations": ["left_of(fork_1, spoon_9)"]}, "no object 'spoon_9' in the scene"),
    ({"family": "dining", "objects": ["fork_1", "knife_1"],
      "relations": ["leftof(fork_1, knife_1)"]}, "no relation 'leftof'"),
    ({"family": "dining", "objects": ["fork_1", "knife_1"], "request": {
        "wishes": [{"kind": "hover", "objects": ["fork_1"]}]}}, "no wish kind 'hover'"),
    ({"family": "dining", "objects": ["fork_1", "knife_1"], "request": {
        "people": [{"name": "a"}], "wishes": [{"kind": "reach", "objects": ["fork_1"],
                                                "people": ["b"]}]}},
     "request: wishes[0].people[0]: no person 'b'"),
])
def test_bad_input_is_422_with_the_one_line_message(server, body, message):
    with server.client() as http:
        resp = http.post("/arrange", json=body)
    assert resp.status_code == 422
    error = resp.json()
    assert error["status"] == 422 and message in error["error"], error
    assert "\n" not in error["error"]


def test_size_and_count_limits_answer_before_any_work(server):
    with server.client() as http:
        big = http.post("/arrange", content=b"{" + b" " * 1_100_000 + b"}",
                        headers={"Content-Type": "application/json"})
        many = http.post("/arrange", json={"family": "dining", "instruction": "a party",
                                           "objects": [f"fork_{i}" for i in range(1, 80)]})
    assert big.status_code == 413 and "over the limit" in big.json()["error"]
    assert many.status_code == 422 and "at most 64" in many.json()["error"]


def test_a_full_queue_answers_429_with_retry_after(tmp_path):
    slow = {"family": "dining", "candidates": 64}
    with running(tmp_path, "--workers", "1", "--queue", "0") as server:
        def post(_):
            return httpx.post(server.url + "/arrange", json=slow, timeout=300.0)

        with ThreadPoolExecutor(3) as ex:
            answers = list(ex.map(post, range(3)))
    codes = sorted(r.status_code for r in answers)
    assert codes.count(200) >= 1 and 429 in codes, codes
    refused = next(r for r in answers if r.status_code == 429)
    assert int(refused.headers["Retry-After"]) >= 1
    assert "queue full" in refused.json()["error"]


def test_off_loopback_needs_a_token_and_checks_it(tmp_path):
    refused = subprocess.run([sys.executable, "-c", CLI, "serve", "--host", "0.0.0.0"],
                             capture_output=True, text=True, timeout=120)
    assert refused.returncode == 2 and "--token-file" in refused.stderr
    token = tmp_path / "token"
    token.write_text("s3cret-token-of-some-length\n")
    with running(tmp_path, "--host", "0.0.0.0", "--token-file", str(token)) as server:
        url = server.url
        anonymous = httpx.get(url + "/families")
        wrong = httpx.get(url + "/families", headers={"Authorization": "Bearer nope"})
        right = httpx.get(url + "/families",
                          headers={"Authorization": "Bearer s3cret-token-of-some-length"})
        page = httpx.get(url + "/")
    assert anonymous.status_code == 401 and wrong.status_code == 401
    assert right.status_code == 200 and page.status_code == 200
    assert "bearer token" in server.log.read_text()


def test_shutdown_with_a_request_in_flight_leaves_no_process(tmp_path):
    with running(tmp_path, "--workers", "2", "--grace", "2") as server:
        below = server.descendants()
        workers = httpx.get(server.url + "/health").json()["pids"]
        assert set(workers) <= set(below) and len(workers) == 2
        answer: dict = {}

        def post():
            try:
                answer["resp"] = httpx.post(server.url + "/arrange",
                                            json={"family": "dining", "candidates": 64},
                                            timeout=120.0)
            except httpx.TransportError as exc:
                answer["error"] = exc

        thread = threading.Thread(target=post)
        thread.start()
        deadline = time.monotonic() + 30
        while httpx.get(server.url + "/health").json()["busy"] == 0:
            assert time.monotonic() < deadline
            time.sleep(0.05)
        started = time.monotonic()
        code = server.stop()
        stopped_in = time.monotonic() - started
        thread.join(60)
    # uvicorn exits by the signal it caught once it has shut down (so -SIGTERM, or 0).
    assert code in (0, -signal.SIGTERM), server.log.read_text()
    assert stopped_in < 30
    assert alive(below) == [], f"left behind: {alive(below)}"


def test_a_bounded_load_loses_nothing_and_every_answer_is_valid(tmp_path):
    bodies = [{"family": fam, "seed": seed, "candidates": 4}
              for fam in ("dining", "desk", "coffee") for seed in range(4)]
    with running(tmp_path, "--workers", "2", "--queue", "16") as server:
        below = server.descendants()
        with ThreadPoolExecutor(4) as ex:
            answers = list(ex.map(lambda b: httpx.post(server.url + "/arrange", json=b,
                                                       timeout=300.0), bodies))
        health = httpx.get(server.url + "/health").json()
    assert [r.status_code for r in answers] == [200] * len(bodies)
    docs = [r.json() for r in answers]
    assert len({d["id"] for d in docs}) == len(bodies)
    for body, doc in zip(bodies, docs, strict=True):
        assert doc["format"] == "setitup-layout/1" and doc["report"]["seed"] == body["seed"]
        assert all(len(o["pose"]) == 3 for o in doc["objects"])
    assert health["busy"] == 0
    assert alive(below) == []


def test_view_serves_a_saved_layout_and_refuses_a_broken_one(tmp_path, server):
    with server.client() as http:
        doc = http.post("/arrange", json={"family": "dining", "instruction": "dinner for one",
                                          "objects": DINING}).json()
    saved = tmp_path / "layout.json"
    saved.write_text(json.dumps({k: v for k, v in doc.items() if k not in ("id", "links")}))
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-c", CLI, "view", str(saved), "--no-browser",
                             "--port", str(port)], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        assert proc.stdout.readline().strip() == f"http://127.0.0.1:{port}/?layout=saved"
        deadline = time.monotonic() + 120
        while True:
            try:
                shown = httpx.get(f"http://127.0.0.1:{port}/layouts/saved")
                break
            except httpx.TransportError:
                assert time.monotonic() < deadline
                time.sleep(0.2)
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(60)
    assert shown.json()["objects"] == doc["objects"]
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps({"objects": [{"name": "fork_1", "size": [0.1, 0.1]}]}))
    refused = subprocess.run([sys.executable, "-c", CLI, "view", str(broken), "--no-browser"],
                             capture_output=True, text=True, timeout=120)
    assert refused.returncode == 2 and "needs a pose for every object" in refused.stderr
