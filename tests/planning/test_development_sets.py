"""Over the development request sets (``../shared/requests``, present beside the checkout
in development and CI): no clause whose reading dropped words is marked understood."""

from __future__ import annotations

import re

import pytest

from benchmarks import devsets
from setitup import api
from setitup.vocabulary import core

REQUESTS = devsets.requests()


@pytest.mark.slow
@pytest.mark.skipif(len(REQUESTS) < 100, reason="the shared development sets are not beside "
                    "the checkout")
def test_every_clause_with_content_words_left_over_is_partly_understood_and_warned():
    fillers = core().fillers
    seen = {"understood": 0, "partly understood": 0}
    for rid, family, text, objects in REQUESTS:
        try:
            plan = api.plan(family, text, objects)
        except Exception:  # an object list the family rejects is the checker's business
            continue
        for clause in plan.understanding["clauses"]:
            status, unused = clause["status"], clause["unused"]
            seen[status] = seen.get(status, 0) + 1
            if status == "understood":
                assert unused == [], (rid, clause)
            elif status == "partly understood":
                assert unused, (rid, clause)
                quoted = [w for w in plan.warnings if clause["text"] in w]
                assert all(any(repr(u) in w for w in quoted) for u in unused), \
                    (rid, clause, plan.warnings)
            elif status == "not understood":
                assert any(clause["text"] in w for w in plan.warnings), (rid, clause)
            for run in unused:  # what is quoted holds a word no filler list knows
                assert set(re.findall(r"[a-z0-9][a-z0-9'\-]*", run)) - fillers, (rid, run)
    assert seen["understood"] and seen["partly understood"]
