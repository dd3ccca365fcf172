"""The request model and the reading, both ways (``planning.asked``): a reading written down
as a request plans the same relations given back alone; a given request's facts stand in
for what was read."""

from __future__ import annotations

import json

import pytest

from setitup import api
from setitup.calls import combine
from setitup.planning import plan as run_plan
from setitup.request import Request

SETTING = ["serving_plate_1", "serving_plate_2", "serving_plate_3", "fork_1", "fork_2",
           "fork_3", "knife_1", "knife_2", "knife_3", "glass_1", "glass_2", "glass_3",
           "medium_plate_1", "seasoning_1"]
#: Requests of every kind the request model carries: counts, names and hands (per
#: activity too), seating, placements, corners and ends, unwanted objects, an occasion.
OWN = [
    ("dining", "Dinner for three, Sam is left-handed; the salt at the right end.", SETTING),
    ("dining", "Lunch for me and my two kids, we sit side by side, no glasses.", SETTING),
    ("dining", "chinese dinner for two facing each other, the shared plate in the middle",
     ["rice_bowl_1", "rice_bowl_2", "chopsticks_1", "chopsticks_2", "medium_plate_1"]),
    ("study", "I write with my left hand but use the mouse with my right; lamp in the back "
     "left corner, mug next to the laptop.", None),
    ("coffee", "Movie night for two, snacks within reach, remote on the tray.", None),
    ("dressing", "I'm a leftie; perfumes together on the right.", None),
]


def _objects(registry, family: str, objects: list[str] | None) -> list[str]:
    return objects if objects is not None else registry.family(family).default_request()[1]


def _round_trip(registry, family: str, text: str, objects: list[str]):
    fam = registry.family(family)
    scene = api.family_objects(family, objects, registry)
    read = run_plan(fam, text, scene, "offline", registry)
    saved = Request.model_validate(json.loads(read.request.model_dump_json()))
    again = run_plan(fam, "", scene, "offline", registry, request=combine(saved))
    return read, again


@pytest.mark.parametrize("family, text, objects", [
    pytest.param(*case, marks=() if i in (0, 3) else pytest.mark.slow)
    for i, case in enumerate(OWN)])
def test_a_reading_written_as_a_request_and_given_back_alone_plans_the_same(
        registry, family, text, objects):
    read, again = _round_trip(registry, family, text, _objects(registry, family, objects))
    assert sorted(map(str, again.relations)) == sorted(map(str, read.relations))
    # given back, everyone's hand is a given fact, and checked as one
    assert [(w.kind, w.objects) for w in again.wishes if w.kind not in ("seat", "handedness")
            ] == [(w.kind, w.objects) for w in read.wishes if w.kind != "handedness"]
    assert [p.model_copy(update={"source": None}) for p in again.request.people or []] == [
        p.model_copy(update={"source": None}) for p in read.request.people or []]
    assert {p.source for p in again.request.people or []} <= {"request"}


def test_the_reading_names_people_and_gives_each_their_seat_and_hand(registry):
    read, _ = _round_trip(registry, *OWN[0])
    people = read.request.people
    assert [(p.name, p.handedness, p.seat) for p in people] == [
        ("guest 1", "right", "front"), ("guest 2", "right", "front"), ("Sam", "left", "back")]
    assert [(w.kind, w.objects, w.parameters.get("side")) for w in read.request.wishes] == [
        ("end", ["seasoning_1"], "right")]


def test_a_one_user_familys_hand_per_activity_is_the_users(registry):
    read, again = _round_trip(registry, *OWN[3][:2], _objects(registry, "study", None))
    for plan in (read, again):
        (user,) = plan.request.people
        assert user.speaker and user.hands == {"write": "left", "mouse": "right"}


def test_given_people_stand_for_the_count_and_hands_read_and_sit_where_given(registry):
    fam = registry.family("dining")
    scene = api.family_objects("dining", SETTING, registry)
    given = combine({"people": [{"name": "me", "speaker": True},
                                {"name": "Sam", "handedness": "left", "seat": "right"},
                                {"name": "Ana", "beside": "me"}]})
    plan = run_plan(fam, "dinner for two", scene, "offline", registry, request=given)
    seats = {s["label"]: s["edge"] for s in plan.understanding["seats"]}
    assert seats == {"you": "front", "Sam": "right", "Ana": "front"}
    checked = {w.text: w.kind for w in plan.wishes}
    assert checked["Sam at the right"] == "seat" and checked["Ana beside me"] == "seat_beside"
    assert "Sam: left-handed (eat)" in checked


def test_a_given_wish_replaces_the_prose_wish_on_the_same_object(registry):
    fam = registry.family("dining")
    scene = api.family_objects("dining", SETTING, registry)
    given = combine({"wishes": [{"kind": "end", "objects": ["seasoning_1"],
                                 "parameters": {"side": "left"}}]})
    plan = run_plan(fam, "dinner for three, the salt in the middle", scene, "offline",
                    registry, request=given)
    assert [(w.kind, w.source) for w in plan.request.wishes] == [("end", "request")]
    assert "near_left_edge(seasoning_1)" in map(str, plan.relations)
    assert "centered_table(seasoning_1)" not in map(str, plan.relations)
    assert any("replaces 'salt in the middle'" in n for n in plan.notes)
    clauses = {c["text"]: c["status"] for c in plan.understanding["clauses"]}
    assert clauses["the salt in the middle"] == "understood"  # read, then overridden


def test_an_explicit_relation_is_planned_checked_and_wins_over_a_default(registry):
    fam = registry.family("dining")
    scene = api.family_objects("dining", SETTING, registry)
    given = combine(None, ["away_from(seasoning_1, glass_1, 0.6)", "left_of(glass_2, "
                           "serving_plate_2)"])
    plan = run_plan(fam, "dinner for three", scene, "offline", registry, request=given)
    rels = list(map(str, plan.relations))
    assert "away_from(seasoning_1, glass_1)" in rels and "left_of(glass_2, serving_plate_2)" \
        in rels
    assert "away_from(seasoning_1, glass_1)" in map(str, plan.explicit)
    (measured,) = [w for w in plan.wishes if w.kind == "relation" and "value" in w.detail]
    assert measured.detail["at_least"] == pytest.approx(0.6 / 0.32, abs=1e-3)
    # the family's own place for glass_2 (right of the dish) gave way to the user's
    assert "right_of(glass_2, serving_plate_2)" not in rels


def test_a_planner_that_reads_prose_only_refuses_people_but_takes_relations(registry):
    from setitup.errors import InvalidInputError

    fam = registry.family("dining")
    scene = api.family_objects("dining", SETTING, registry)
    with pytest.raises(InvalidInputError, match="reads prose only: say the request's people"):
        run_plan(fam, "dinner", scene, "llm-diffusion", registry, model="script:none.json",
                 request=combine({"people": [{"name": "a"}]}))


def test_every_development_request_round_trips(registry):
    from benchmarks import devsets

    cases = devsets.requests()
    if not cases:
        pytest.skip("no development sets beside the checkout")
    bad = []
    for rid, family, text, objects in cases:
        try:
            read, again = _round_trip(registry, family, text, objects)
        except Exception as exc:  # an object list the family cannot make: not ours to test
            if "a size is LENGTHxDEPTH" in str(exc):
                continue
            raise
        if sorted(map(str, again.relations)) != sorted(map(str, read.relations)):
            bad.append(rid)
    assert bad == []


test_every_development_request_round_trips = pytest.mark.slow(
    test_every_development_request_round_trips)
