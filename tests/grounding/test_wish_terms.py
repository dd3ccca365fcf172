"""A wish's refinement term is 0 where the wish's own predicate holds, and refinement on it
brings a layout to the wish: the term and the check say one thing."""

from __future__ import annotations

import numpy as np
import pytest

from setitup import api
from setitup.grounding.graph import compile_graph
from setitup.grounding.refine import RefineSettings, refine
from setitup.grounding.wish_terms import AIM, NearerTerm, terms_of
from setitup.models import Pose
from setitup.registry import get_registry
from setitup.wishes import PersonPlace, WishPredicate, check_wishes

FRONT = PersonPlace(label="you", point=(1.5, 0.0), forward=(0.0, 1.0))
LEFT_END = PersonPlace(label="guest", point=(0.0, 1.0), forward=(1.0, 0.0))


def posed(base, poses: np.ndarray):
    return base.model_copy(update={"objects": [
        o.model_copy(update={"pose": Pose.model_validate(list(p))})
        for o, p in zip(base.objects, poses, strict=True)]})


def energy(terms, scene, poses: np.ndarray) -> float:
    sizes = scene.sizes()
    return float(sum(t.violation(poses[None], sizes, scene.table)[0] for t in terms))


WISHES = [
    WishPredicate(text="the monitor in the back left corner", kind="corner",
                  objects=["monitor"], frame=FRONT, detail={"fb": "back", "lr": "left"}),
    WishPredicate(text="the lamp in the front right corner", kind="corner", objects=["lamp"],
                  frame=LEFT_END, detail={"fb": "front", "lr": "right"}),
    WishPredicate(text="the mug on the far right", kind="half", objects=["mug"], frame=FRONT,
                  detail={"half": "right", "far": "far"}),
    WishPredicate(text="the lamp in the back third", kind="fraction", objects=["lamp"],
                  frame=FRONT, detail={"fside": "back", "part": "third"}),
    WishPredicate(text="the mug at the left end", kind="end", objects=["mug"], frame=FRONT,
                  detail={"side": "left"}),
    WishPredicate(text="the mug away from the edges", kind="clear_edges", objects=["mug"]),
    WishPredicate(text="the mug at the front edge", kind="edge", objects=["mug"],
                  detail={"table_edge": "front"}),
    WishPredicate(text="the mug next to the lamp", kind="next", objects=["mug"],
                  targets=["lamp"]),
    WishPredicate(text="the mug away from the lamp", kind="away", objects=["mug"],
                  targets=["lamp"]),
    WishPredicate(text="the mug the closest thing to me", kind="nearest", objects=["mug"],
                  frame=FRONT),
    WishPredicate(text="the mug the one nearest the lamp", kind="nearest", objects=["mug"],
                  targets=["lamp"]),
    WishPredicate(text="bring the mug closer to me", kind="shift", objects=["mug"],
                  frame=FRONT, detail={"dir": "closer", "from": {"mug": [2.5, 1.5]}}),
    WishPredicate(text="push the lamp back a bit", kind="shift", objects=["lamp"],
                  frame=LEFT_END, detail={"dir": "away", "from": {"lamp": [1.5, 1.0]}}),
    WishPredicate(text="the mug and the lamp level with each other", kind="row",
                  objects=["mug", "lamp"], frame=FRONT, detail={"lvl": "level with"}),
    WishPredicate(text="the mug snug against the lamp", kind="next", objects=["mug"],
                  targets=["lamp"], detail={"snug": "yes"}),
    WishPredicate(text="the mug about halfway between front and back", kind="midway",
                  objects=["mug"], frame=FRONT, detail={"axis": "depth"}),
    WishPredicate(text="the mug about 25 cm left of centre", kind="offset", objects=["mug"],
                  frame=FRONT, detail={"about": 0.78, "side": "left"}),
    WishPredicate(text="the mug 5 inches right of the lamp's centre", kind="offset",
                  objects=["mug"], targets=["lamp"], frame=FRONT,
                  detail={"about": 0.4, "side": "right"}),
    WishPredicate(text="no part of the mug left of the lamp's middle", kind="offset",
                  objects=["mug"], targets=["lamp"], frame=FRONT,
                  detail={"at_least": 0.12, "side": "right"}),
    WishPredicate(text="nothing straight in front of the monitor", kind="front",
                  objects=["mug"], targets=["monitor"], frame=FRONT, negated=True),
    WishPredicate(text="the mug's front edge even with the lamp's", kind="even",
                  objects=["mug"], targets=["lamp"], frame=FRONT, detail={"side": "front"}),
    WishPredicate(text="the mug's right side level with the lamp's", kind="even",
                  objects=["mug"], targets=["lamp"], frame=LEFT_END, detail={"side": "right"}),
    WishPredicate(text="none of the monitor past the middle", kind="half", objects=["monitor"],
                  frame=FRONT, detail={"half": "left", "wholly": "yes"}),
    WishPredicate(text="the mug a foot or more clear of the very centre", kind="distance",
                  objects=["mug"], detail={"at_least": 0.6, "point": "centre"}),
    WishPredicate(text="the mug exactly halfway between the lamp and the monitor",
                  kind="between", objects=["mug"], targets=["lamp", "monitor"],
                  detail={"halfway": "yes"}),
    WishPredicate(text="the mug stays where it is", kind="stay", objects=["mug"],
                  detail={"from": {"mug": [1.5, 1.0]}}),
    WishPredicate(text="slide the mug about 30 cm to the right", kind="shift", objects=["mug"],
                  frame=FRONT, detail={"dir": "right", "about": 0.6,
                                       "from": {"mug": [1.0, 1.0]}}),
]


@pytest.mark.parametrize("wish", WISHES, ids=lambda w: w.text)
def test_a_wish_terms_energy_is_zero_only_where_its_predicate_holds(wish):
    base = api.family_objects("study", ["monitor", "lamp", "mug", "mouse"])
    terms = terms_of([wish], base)
    assert terms, wish.kind
    rng = np.random.default_rng(0)
    t = base.table
    agree = zero = 0
    for _ in range(400):
        poses = np.stack([rng.uniform(0.2, t.length - 0.2, 4), rng.uniform(0.2, t.depth - 0.2, 4),
                          np.zeros(4)], -1)
        e = energy(terms, base, poses)
        (result,) = check_wishes([wish], posed(base, poses))
        if e == 0.0:
            zero += 1
            assert result.held, (wish.text, poses.round(3).tolist(), result.measure)
        agree += (e == 0.0) == result.held
    assert zero > 0  # the term can be met at all
    # held by the predicate and not by the term only within the term's AIM of the threshold
    assert agree >= 0.9 * 400


def test_refinement_on_a_nearer_term_makes_the_object_the_nearest_to_the_speaker():
    lib = get_registry().relations
    base = api.family_objects("study", ["mug", "lamp", "mouse"])
    start = np.array([[1.5, 1.6, 0.0], [1.4, 0.3, 0.0], [1.8, 0.4, 0.0]])
    scene = posed(base, start)
    wish = WishPredicate(text="the mug closest to me", kind="nearest", objects=["mug"],
                         frame=FRONT)
    (before,) = check_wishes([wish], scene)
    assert not before.held
    terms = terms_of([wish], base)
    assert isinstance(terms[0], NearerTerm)
    graph = compile_graph(scene, [], lib)
    after, _ = refine(graph, start[None], RefineSettings(iterations=120, wishes=terms))
    (result,) = check_wishes([wish], posed(base, after[0]))
    assert result.held, result.measure


def test_a_corner_for_a_thing_too_big_for_the_outer_quarter_aims_within_near_of_the_edges():
    base = api.family_objects("study", ["monitor"])
    wish = WISHES[0]
    (term_lr, term_fb) = terms_of([wish], base)
    half_width = base.objects[0].size[0] / 2
    # the centre cannot reach a quarter of the length from the left edge without overhanging
    assert half_width + AIM > base.table.length / 4
    assert term_lr.least < base.table.length / 2 - half_width + AIM
    pushed = np.array([[half_width + 0.05, base.table.depth - 0.25, 0.0]])
    assert energy((term_lr, term_fb), base, pushed) == 0.0
    (result,) = check_wishes([wish], posed(base, pushed))
    assert result.held, result.measure


def test_a_negated_wish_or_one_of_objects_not_in_the_scene_gives_no_term():
    base = api.family_objects("study", ["mug", "lamp"])
    negated = WISHES[7].model_copy(update={"negated": True})
    missing = WISHES[0]  # the monitor is not in this scene
    assert terms_of([negated, missing], base) == ()


def test_a_turn_term_pulls_a_thing_lying_a_quarter_turn_off_and_is_zero_at_the_angle():
    from setitup.grounding.wish_terms import TurnTerm, energy_grad

    scene = api.registry().family("dressing").objects(["hairbrush"])
    term = TurnTerm(0, float(np.pi / 2))
    sizes, table = scene.sizes(), scene.table
    square = np.array([[[1.0, 0.5, 0.0]]])  # laid square, a quarter turn from the angle asked
    _e, grad = energy_grad((term,), square, sizes, table, 1.0, 1e-3)
    assert abs(grad[0, 0, 2]) > 0.1  # pulled, not stuck where |sin| is flat
    for angle in (np.pi / 2, -np.pi / 2, 3 * np.pi / 2):
        at = np.array([[[1.0, 0.5, angle]]])
        assert term.violation(at, sizes, table)[0] == pytest.approx(0.0, abs=1e-9)
    between = np.linspace(-3, 3, 61)[:, None, None] * np.array([0, 0, 1.0])
    assert (term.violation(between, sizes, table) >= -1e-12).all()


def test_flush_in_a_corner_or_at_an_edge_is_held_and_met_only_right_against_it():
    base = api.family_objects("study", ["monitor", "lamp", "mug", "mouse"])
    mug = base.objects[2].size
    corner = WishPredicate(text="the mug fully into the front left corner", kind="corner",
                           objects=["mug"], frame=FRONT,
                           detail={"fb": "front", "lr": "left", "flush": "yes"})
    edge = WishPredicate(text="the mug right back to the far edge", kind="edge",
                         objects=["mug"], frame=FRONT,
                         detail={"table_edge": "back", "flush": "yes"})
    far = np.array([[2.5, 1.5, 0.0], [2.0, 0.6, 0.0], [0.0, 0.0, 0.0], [2.6, 0.4, 0.0]])
    snug = far.copy()
    snug[2] = [mug[0] / 2 + 0.01, mug[1] / 2 + 0.01, 0.0]  # 1 cm in from both edges
    loose = far.copy()
    loose[2] = [mug[0] / 2 + 0.1, mug[1] / 2 + 0.1, 0.0]  # in the corner, not against it
    for wish, at, off in ((corner, snug, loose),):
        terms = terms_of([wish], base)
        assert energy(terms, base, at) == 0.0 and check_wishes([wish], posed(base, at))[0].held
        assert energy(terms, base, off) > 0.0
        assert not check_wishes([wish], posed(base, off))[0].held
        plain = wish.model_copy(update={"detail": {k: v for k, v in wish.detail.items()
                                                   if k != "flush"}})
        assert check_wishes([plain], posed(base, off))[0].held
    back = far.copy()
    back[2] = [1.0, base.table.depth - mug[1] / 2 - 0.01, 0.0]
    near = far.copy()
    near[2] = [1.0, base.table.depth - mug[1] / 2 - 0.1, 0.0]
    terms = terms_of([edge], base)
    assert energy(terms, base, back) == 0.0 and check_wishes([edge], posed(base, back))[0].held
    assert energy(terms, base, near) > 0.0 and not check_wishes([edge], posed(base, near))[0].held


def test_a_thing_at_one_end_of_a_tray_is_held_and_met_only_by_that_end():
    base = api.family_objects("coffee", ["tray", "keys", "remote_controller"])
    left = WishPredicate(text="the keys at one end of the tray", kind="end_of",
                         objects=["keys"], targets=["tray"], frame=FRONT,
                         detail={"side": "left"})
    terms = terms_of([left], base)
    tray = base.objects[0].size
    keys = base.objects[1].size
    at_end = np.array([[1.5, 0.5, 0.0], [1.5 - tray[0] / 2 + keys[0] / 2 + 0.02, 0.5, 0.0],
                       [2.5, 1.5, 0.0]])
    middle = at_end.copy()
    middle[1, 0] = 1.5
    other_end = at_end.copy()
    other_end[1, 0] = 1.5 + tray[0] / 2 - keys[0] / 2 - 0.02
    for poses, expected in ((at_end, True), (middle, False), (other_end, False)):
        (result,) = check_wishes([left], posed(base, poses))
        assert result.held is expected, result.measure
        assert (energy(terms, base, poses) == 0.0) is expected


def test_a_side_said_snug_pulls_the_gap_shut_and_is_judged_by_it():
    base = api.family_objects("study", ["lamp", "mug"])
    wish = WishPredicate(text="the mug snug against the front of the lamp", kind="front",
                         objects=["mug"], targets=["lamp"], frame=FRONT, detail={"snug": "yes"})
    terms = terms_of([wish], base)
    assert terms
    lamp_depth = float(base.objects[0].size[1])
    mug_depth = float(base.objects[1].size[1])
    touching = np.array([[1.5, 1.0, 0.0], [1.5, 1.0 - (lamp_depth + mug_depth) / 2 - 0.02, 0.0]])
    apart = touching.copy()
    apart[1, 1] -= 0.4
    assert energy(terms, base, touching) == 0.0 and energy(terms, base, apart) > 0.0
    assert check_wishes([wish], posed(base, touching))[0].held
    assert not check_wishes([wish], posed(base, apart))[0].held  # in front, but not snug


def test_an_end_of_a_holder_said_as_its_near_part_is_along_the_depth():
    from setitup.grounding.wish_terms import EndOfTerm

    base = api.family_objects("coffee", ["tray", "keys"])
    wish = WishPredicate(text="the keys on the near part of the tray", kind="end_of",
                         objects=["keys"], targets=["tray"], frame=FRONT,
                         detail={"side": "near"})
    (term,) = terms_of([wish], base)
    assert isinstance(term, EndOfTerm) and (term.axis, term.sign) == (1, -1)
    tray = base.objects[0].size
    near = np.array([[1.5, 1.0, 0.0], [1.5, 1.0 - tray[1] / 2 + 0.1, 0.0]])
    far = np.array([[1.5, 1.0, 0.0], [1.5, 1.0 + tray[1] / 2 - 0.1, 0.0]])
    assert check_wishes([wish], posed(base, near))[0].held
    assert not check_wishes([wish], posed(base, far))[0].held
    assert energy((term,), base, near) == 0.0 < energy((term,), base, far)
