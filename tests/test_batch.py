"""``setitup batch``: executors agree, a stopped batch resumes, bad lines do not stop it."""

from __future__ import annotations

import json
import multiprocessing

import pytest
from typer.testing import CliRunner

from setitup import batch as batches
from setitup_cli.app import app

pytestmark = pytest.mark.integration

runner = CliRunner()

REQUESTS = [
    {"id": "dinner", "family": "dining", "objects": ["serving_plate_1", "fork_1", "knife_1"],
     "instruction": "dinner for one", "seed": 0, "candidates": 4},
    {"id": "desk", "family": "study", "objects": ["laptop", "mouse", "mug"],
     "instruction": "I am left-handed", "seed": 1, "candidates": 4},
    {"id": "tea", "family": "coffee", "objects": ["tea_pot", "tea_cup_1", "tea_cup_2"],
     "instruction": "tea for two", "seed": 2, "candidates": 4},
]


def write(path, lines):
    path.write_text("".join((line if isinstance(line, str) else json.dumps(line)) + "\n"
                            for line in lines))
    return path


def poses(out):
    return {rid: json.loads((out / rid / "layout.json").read_text())["objects"]
            for rid in ("dinner", "desk", "tea")}


def records(out):
    return [json.loads(line) for line in (out / batches.RESULTS).read_text().splitlines()]


def test_in_process_and_process_pool_give_identical_layouts(tmp_path):
    path = write(tmp_path / "b.jsonl", REQUESTS)
    one = batches.run_batch(path, tmp_path / "one", workers=1, render=False)
    two = batches.run_batch(path, tmp_path / "two", workers=2, render=False)
    assert one.counts == two.counts == {"ok": 3}
    assert two.executor == "process-pool" and one.executor == "in-process"
    assert poses(tmp_path / "one") == poses(tmp_path / "two")
    assert multiprocessing.active_children() == []  # no worker left behind
    workers = {r["worker"] for r in records(tmp_path / "two")}
    assert all(r["max_rss_mb"] > 0 for r in records(tmp_path / "two")) and workers


def test_ray_on_a_local_cluster_gives_the_same_layouts(tmp_path):
    pytest.importorskip("ray", reason="the [ray] extra is not installed")
    path = write(tmp_path / "b.jsonl", REQUESTS[:2])
    local = batches.run_batch(path, tmp_path / "local", workers=1, render=False)
    on_ray = batches.run_batch(path, tmp_path / "ray", workers=2, ray=True, render=False)
    assert on_ray.executor == "ray" and on_ray.counts == local.counts == {"ok": 2}
    for rid in ("dinner", "desk"):
        assert (json.loads((tmp_path / "ray" / rid / "layout.json").read_text())["objects"]
                == json.loads((tmp_path / "local" / rid / "layout.json").read_text())["objects"])


def test_a_stopped_batch_resumes_without_redoing_finished_requests(tmp_path):
    path = write(tmp_path / "b.jsonl", REQUESTS)
    out = tmp_path / "out"

    def stop_after_first(record, count, total):
        raise KeyboardInterrupt  # Ctrl-C after the first result arrived

    with pytest.raises(KeyboardInterrupt):
        batches.run_batch(path, out, render=False, progress=stop_after_first)
    assert [r["id"] for r in records(out)] == ["dinner"]
    assert (out / "summary.csv").read_text().count("\n") == 2  # header + the finished one
    (out / ".desk.999.partial").mkdir()  # what a killed worker leaves half-written
    again = batches.run_batch(path, out, render=False)
    assert (again.ran, again.skipped) == (2, 1)
    assert [r["id"] for r in records(out)] == ["dinner", "desk", "tea"]  # dinner ran once
    assert (out / "desk" / "layout.json").exists()
    assert batches.run_batch(path, out, render=False).ran == 0


def test_bad_lines_and_failing_requests_are_recorded_and_the_rest_runs(tmp_path):
    path = write(tmp_path / "b.jsonl", [
        REQUESTS[0], "{not json", {"family": "dining", "colour": "red"},
        {"family": "picnic", "objects": ["basket"]}, {"id": "dinner", "family": "dining"},
        "# a comment", "", REQUESTS[2]])
    result = runner.invoke(app, ["batch", str(path), "--out", str(tmp_path / "o"),
                                 "--no-render", "--json"])
    assert result.exit_code == 1  # something failed
    by_id = {r["id"]: r for r in records(tmp_path / "o")}
    assert by_id["dinner"]["status"] == by_id["tea"]["status"] == "ok"
    assert "line 2" in by_id["line-2"]["error"]
    assert "colour" in by_id["line-3"]["error"]
    assert "unknown task family 'picnic'" in by_id["line-4"]["error"]
    assert "used by an earlier line" in by_id["line-5"]["error"]
    assert set(by_id) == {"dinner", "line-2", "line-3", "line-4", "line-5", "tea"}
    summary = (tmp_path / "o" / "summary.csv").read_text().splitlines()
    assert summary[0].startswith("id,line,status") and len(summary) == 7


def test_a_missing_batch_file_is_a_one_line_error(tmp_path):
    result = runner.invoke(app, ["batch", str(tmp_path / "none.jsonl"), "--out",
                                 str(tmp_path / "o")])
    assert result.exit_code == 2 and "cannot read batch file" in result.stderr


def test_eval_on_workers_returns_the_same_runs_in_the_same_order(registry):
    from setitup.evaluation.runner import evaluate

    family = [registry.family("dressing")]
    here = evaluate(family, seeds=2, cases=[1], candidates=4, registry=registry)
    pooled = evaluate(family, seeds=2, cases=[1], candidates=4, registry=registry, workers=2)
    assert [(r.family, r.case, r.seed) for r in pooled] == [(r.family, r.case, r.seed)
                                                            for r in here]
    assert [r.relations for r in pooled] == [r.relations for r in here]
    assert multiprocessing.active_children() == []


def test_train_on_workers_writes_every_relations_weights(tmp_path):
    out = tmp_path / "w"
    result = runner.invoke(app, ["train", "--relation", "front_half", "--relation", "back_half",
                                 "--samples", "300", "--steps", "10", "--out", str(out),
                                 "--workers", "2"])
    assert result.exit_code == 0, result.stderr
    assert {p.name for p in out.glob("*.safetensors")} == {"front_half.safetensors",
                                                           "back_half.safetensors"}
    assert "process-pool" in result.stderr


def test_a_batch_line_may_carry_a_request_and_relations_instead_of_prose(tmp_path):
    line = {"id": "desk", "family": "study", "objects": ["laptop", "mouse", "mug", "lamp"],
            "seed": 0, "candidates": 4,
            "request": {"people": [{"name": "me", "speaker": True, "handedness": "left"}],
                        "wishes": [{"kind": "corner", "objects": ["lamp"],
                                    "parameters": {"fb": "back", "lr": "right"}}]},
            "relations": ["away_from(mug, laptop, 0.3)"]}
    path = write(tmp_path / "b.jsonl", [line, {**line, "id": "bad",
                                               "relations": ["away(mug, laptop)"]}])
    result = batches.run_batch(path, tmp_path / "o", workers=1, render=False)
    by_id = {r["id"]: r for r in records(tmp_path / "o")}
    assert by_id["desk"]["status"] == "ok" and result.counts["ok"] == 1
    doc = json.loads((tmp_path / "o" / "desk" / "layout.json").read_text())
    assert doc["request"]["people"][0]["handedness"] == "left"
    assert {w["kind"] for w in doc["report"]["wishes"]} >= {"corner", "relation", "handedness"}
    assert "no relation 'away'" in by_id["bad"]["error"]
