"""``setitup batch``: many arrange requests at once, resumable, on local processes or Ray.

A batch is a JSON-lines file, one arrange request per line (the fields of ``setitup.arrange``).
Each finished request's folder ``OUT/<id>/`` (``layout.json``, renders) is written under a
temporary name and renamed into place, and its record is appended to ``OUT/results.jsonl`` the
moment it arrives; ``OUT/summary.csv`` is rewritten from those records. A rerun reads
``results.jsonl`` and skips every request that finished (``ok`` or ``best-effort``), so a
crash or Ctrl-C loses only the requests in flight. Bad lines and failing requests are recorded
with their error and the batch goes on.

The executors (``setitup.executors``) run the same ``run_request`` function: in this process
(``--workers 1``), in a pool of spawned processes (``--workers N``: each sets
``torch.set_num_threads(1)`` and loads torch, the plugins and the weights once), or on Ray
(``--ray``, the optional ``[ray]`` extra, imported only when asked for). Every executor runs
requests with one torch thread, so a request's layout is the same whichever runs it.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import os
import resource
import shutil
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import Field, ValidationError

from setitup.arrangement import arrange_call
from setitup.calls import ArrangeCall
from setitup.errors import InvalidInputError, SetItUpError
from setitup.executors import running
from setitup.io import describe_validation_error, write_text_atomic
from setitup.llm.client import LLMBudgetError
from setitup.llm.redact import redact
from setitup.llm.settings import LLMSettings

log = logging.getLogger(__name__)

ID_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$"
RESULTS, SUMMARY = "results.jsonl", "summary.csv"
DONE = ("ok", "best-effort")
SUMMARY_FIELDS = ("id", "line", "status", "family", "planner", "seed", "objects", "satisfied",
                  "total", "relation_satisfaction", "collisions", "off_table", "seconds",
                  "plan_seconds", "ground_seconds", "worker", "max_rss_mb", "error")


class BatchRequest(ArrangeCall):
    """One line of a batch file: an arrange request and the name of its result folder."""

    id: str | None = Field(default=None, pattern=ID_PATTERN,
                           description="folder name of the result (default: the line number)")


@dataclass
class Line:
    """A batch line as read: its id, the request, or why it is unusable."""

    number: int
    id: str
    request: BatchRequest | None
    error: str | None = None


def read_requests(path: Path) -> list[Line]:
    """Every line of a batch file, numbered from 1; blank lines and ``#`` comments skipped."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise InvalidInputError(f"cannot read batch file {path}: {exc.strerror}") from None
    lines: list[Line] = []
    seen: set[str] = set()
    for number, raw in enumerate(text.splitlines(), 1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        try:
            data = json.loads(raw)
            if not isinstance(data, dict):
                raise ValueError("a request is a JSON object")
            request = BatchRequest.model_validate(data)
        except (ValueError, ValidationError) as exc:
            why = (describe_validation_error(exc, f"line {number}").replace("\n", "; ")
                   if isinstance(exc, ValidationError) else f"line {number}: {exc}")
            lines.append(Line(number, f"line-{number}", None, redact(why)))
            continue
        rid = request.id or f"line-{number}"
        if rid in seen:
            lines.append(Line(number, f"line-{number}", None,
                              f"line {number}: id {rid!r} is used by an earlier line"))
            continue
        seen.add(rid)
        lines.append(Line(number, rid, request))
    return lines


# -- running one request (in whichever process) ---------------------------------------------

def run_request(line_number: int, rid: str, data: dict[str, Any], out: str,
                render: bool, llm: LLMSettings | None = None) -> dict[str, Any]:
    """Arrange one request and write ``out/<rid>/``; never raises for the request's own
    errors (they become a ``failed`` record, its error redacted)."""
    started = time.perf_counter()
    record: dict[str, Any] = {"id": rid, "line": line_number, "family": data.get("family"),
                              "planner": data.get("planner", "offline"),
                              "seed": data.get("seed", 0), "worker": os.getpid()}
    target = Path(out) / rid
    staging = Path(out) / f".{rid}.{os.getpid()}.partial"
    try:
        result = arrange_call(BatchRequest.model_validate(data), llm=llm)
        shutil.rmtree(staging, ignore_errors=True)
        result.save(staging, renders=render, started=started)
        if target.exists():
            shutil.rmtree(target)
        os.replace(staging, target)
        report = result.report
        record |= {"status": "ok" if result.ok else "best-effort",
                   "objects": len(result.scene.objects), "satisfied": report.satisfied,
                   "total": len(report.relations),
                   "relation_satisfaction": (round(report.satisfied / len(report.relations), 4)
                                             if report.relations else None),
                   "collisions": len(report.collisions), "off_table": len(report.off_table),
                   "plan_seconds": round(result.timings.get("plan", 0.0), 3),
                   "ground_seconds": round(result.timings.get("ground", 0.0), 3),
                   "poses": {n: [round(v, 6) for v in p] for n, p in result.poses.items()},
                   "error": ""}
    except (SetItUpError, ValidationError) as exc:
        record |= {"status": "failed", "error": redact(str(exc).splitlines()[0])[:500]}
        if isinstance(exc, LLMBudgetError):
            record["stopped"] = "max-cost"  # the batch stops: every later call would too
    except Exception as exc:  # a plugin's bug: recorded, the batch goes on
        log.debug("a batch request failed with a bug", exc_info=True)
        record |= {"status": "failed", "error": redact(f"{type(exc).__name__}: {exc}")[:500]}
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    record["seconds"] = round(time.perf_counter() - started, 3)
    record["max_rss_mb"] = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    return record


# -- the batch ----------------------------------------------------------------------------------

def finished_records(out: Path) -> dict[str, dict[str, Any]]:
    """The latest record of each request in ``out/results.jsonl`` (a torn last line from a
    crash is ignored)."""
    records: dict[str, dict[str, Any]] = {}
    path = out / RESULTS
    if not path.exists():
        return records
    for raw in path.read_text(encoding="utf-8").splitlines():
        try:
            record = json.loads(raw)
        except ValueError:
            continue
        if isinstance(record, dict) and "id" in record:
            records[record["id"]] = record
    return records


def _append(out: Path, record: dict[str, Any]) -> None:
    with open(out / RESULTS, "a", encoding="utf-8") as fh:
        fh.write(json.dumps(record) + "\n")
        fh.flush()
        os.fsync(fh.fileno())


def write_summary(out: Path, records: Iterable[dict[str, Any]]) -> Path:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=SUMMARY_FIELDS, extrasaction="ignore")
    writer.writeheader()
    for record in sorted(records, key=lambda r: (r.get("line", 0), r["id"])):
        writer.writerow({k: record.get(k, "") for k in SUMMARY_FIELDS})
    write_text_atomic(out / SUMMARY, buffer.getvalue())
    return out / SUMMARY


@dataclass
class BatchResult:
    records: dict[str, dict[str, Any]]
    ran: int
    skipped: int
    seconds: float
    executor: str
    workers: int
    stopped: str | None = None  # why the batch stopped before its end (--max-cost)

    @property
    def counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for record in self.records.values():
            out[record["status"]] = out.get(record["status"], 0) + 1
        return out


def run_batch(path: Path, out: Path, workers: int = 1, ray: bool = False,
              address: str | None = None, render: bool = True,
              progress: Callable[[dict[str, Any], int, int], None] | None = None,
              llm: LLMSettings | None = None) -> BatchResult:
    """Run every request of ``path`` not already finished in ``out``; see the module doc.
    ``llm`` goes to every request: one ``--max-cost`` ledger entry for the whole batch."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    lines = read_requests(path)
    done = {rid for rid, r in finished_records(out).items() if r.get("status") in DONE}
    todo = [ln for ln in lines if ln.id not in done]
    started = time.perf_counter()
    total, count = len(todo), 0
    for ln in [ln for ln in todo if ln.request is None]:
        record = {"id": ln.id, "line": ln.number, "status": "failed", "error": ln.error}
        _append(out, record)
        count += 1
        if progress:
            progress(record, count, total)
    tasks = [(ln.number, ln.id, ln.request.model_dump(mode="json", exclude_none=True),
              str(out), render, llm) for ln in todo if ln.request is not None]
    ran_on, ran_workers, stopped = "none", 0, None
    try:
        if tasks:
            with running(workers, ray, address) as runner:
                ran_on, ran_workers = runner.name, runner.workers
                for record in runner.map(run_request, tasks):
                    _append(out, record)
                    count += 1
                    if progress:
                        progress(record, count, total)
                    if record.get("stopped"):
                        stopped = record["error"]  # the rest is cancelled; a rerun resumes
                        break
    finally:
        records = finished_records(out)
        write_summary(out, records.values())
    return BatchResult(records, count, len(lines) - len(todo), time.perf_counter() - started,
                       ran_on, ran_workers, stopped)
