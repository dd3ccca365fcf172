"""setitup logs to ``logging``; ``setitup -v`` shows it on stderr, and a bug no longer hides
behind a broad catch."""

from __future__ import annotations

import logging
import subprocess
import sys

import pytest

CLI = "from setitup_cli.app import main; main()"


def _arrange(tmp_path, *flags: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", CLI, *flags, "arrange", "--family", "dining",
                           "-i", "dinner for one", "-o", "serving_plate_1,fork_1",
                           "--candidates", "2", "--no-render", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, timeout=300)


@pytest.mark.slow
def test_verbose_shows_the_log_and_quiet_does_not(tmp_path):
    loud, quiet = _arrange(tmp_path, "-v"), _arrange(tmp_path)
    assert loud.returncode == quiet.returncode == 0, loud.stderr
    assert "INFO setitup.arrangement: planning with the offline planner" in loud.stderr
    assert "INFO setitup" not in quiet.stderr


def test_a_failed_joint_draw_is_logged_not_swallowed(monkeypatch, caplog):
    import setitup.grounding.pipeline as pipeline
    from setitup.arrangement import arrange_together

    def broken(*_args, **_kwargs):
        raise RuntimeError("a bug in the joint draw")

    monkeypatch.setattr(pipeline, "first_batches", broken)
    small = {"family": "dining", "instruction": "dinner for one", "candidates": 2,
             "objects": ["serving_plate_1", "fork_1"]}
    with caplog.at_level(logging.WARNING, logger="setitup"):
        answers = arrange_together([small | {"seed": 1}, small | {"seed": 2}])
    assert all(a.layout is not None for a in answers)  # each grounded alone
    (record,) = [r for r in caplog.records if "together failed" in r.getMessage()]
    assert record.exc_info and "a bug in the joint draw" in str(record.exc_info[1])


def test_a_bug_in_a_servers_task_is_logged_with_its_traceback(caplog):
    from setitup.serve import work

    with caplog.at_level(logging.ERROR, logger="setitup"):
        answer = work.failure(ZeroDivisionError("division by zero"))
    assert answer["status"] == 500
    assert any(r.exc_info for r in caplog.records)
