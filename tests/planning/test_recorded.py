"""The ``setitup`` planner replayed on answers a real model gave: an assistant model answered
the planner's own prompts, from the prompt alone, through the ``relay`` provider on the
development requests (``benchmarks/llm_loop.py --record``). Each request's answers (its
family's rule template, the binding, any self-reflection) replay as a script, and parsing,
binding and reflection must give what they gave when recorded: a change to the parser, the
checker or the prompts' contract that reads a real answer differently fails here."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from setitup import api

FIXTURE = Path(__file__).parent / "scripts" / "recorded" / "dev_answers.json"
DATA = json.loads(FIXTURE.read_text())
TEMPLATES, RECORDED = DATA["templates"], DATA["requests"]


def test_the_recording_covers_every_family_the_sets_ask_for():
    assert set(TEMPLATES) == {"dining_table", "study_desk", "coffee_table", "dressing_table"}
    assert {r["family"] for r in RECORDED} == set(TEMPLATES)
    assert len(RECORDED) >= 60 and all(r["answers"] for r in RECORDED)


#: Every eighth request replays in the fast tier (a few seconds); the rest with the full suite.
CASES = [pytest.param(r, id=r["instruction"][:40], marks=() if i % 8 == 0 else pytest.mark.slow)
         for i, r in enumerate(RECORDED)]


@pytest.mark.parametrize("item", CASES)
def test_real_answers_replay_to_the_plan_they_gave(item, tmp_path):
    script = tmp_path / "answers.json"
    script.write_text(json.dumps([TEMPLATES[item["family"]], *item["answers"]]))
    if "error" in item:
        with pytest.raises(Exception, match=r"ran out of answers|no usable"):
            api.plan(item["family"], item["instruction"], item["objects"], "setitup",
                     model=f"script:{script}", options={"ground_check": False})
        return
    plan = api.plan(item["family"], item["instruction"], item["objects"], "setitup",
                    model=f"script:{script}", options={"ground_check": False})
    assert sorted(map(str, plan.relations)) == item["relations"]
    assert len(plan.rounds) == item["rounds"]
    assert [p.kind for p in plan.unresolved] == item["unresolved"]
