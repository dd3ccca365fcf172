"""What the offline planner understands, and what it does with it."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

import setitup
from setitup import api
from setitup.planning.instruction import normalise
from setitup.planning.relax import relax_failed, resolve_contradictions
from setitup.planning.understanding import negated_spans, understand
from setitup_cli.app import app
from tests.planning.request_suite import basic, western

runner = CliRunner()


def relations(plan) -> set[str]:
    return {str(g) for g in plan.relations}


def test_a_negated_word_triggers_no_style():
    assert api.plan("dining", "No Chinese food tonight, dinner for two",
                    western(2)).understanding["topics"] == ["western"]
    assert api.plan("dining", "Chinese food tonight, dinner for two",
                    western(2)).understanding["topics"] == ["chinese"]


def test_negation_ends_at_the_clause():
    t = normalise("We don't need the glasses, dinner for two")
    (a, b), = negated_spans(t)
    assert "glasses" in t[a:b] and "dinner" not in t[a:b]


def test_unwanted_objects_are_moved_out_of_the_way_and_reported():
    plan = api.plan("dining", "Dinner for two without spoons", western(2))
    assert plan.understanding["unwanted"] == ["spoon_1", "spoon_2"]
    about = [g for g in plan.relations if "spoon_1" in g.objects]
    assert {g.relation for g in about} <= {"near_right_edge", "near_left_edge",
                                           "near_back_edge", "central_row", "right_half"}
    assert about, "an unwanted object is still placed, out of the way"


def test_an_explicit_placement_overrides_the_default_it_contradicts():
    default = relations(api.plan("dining", "Dinner for one", basic(1)))
    assert "right_of(glass_1, knife_1)" in default
    asked = api.plan("dining", "Dinner for one; put the glass left of the plate", basic(1))
    got = relations(asked)
    assert "left_of(glass_1, serving_plate_1)" in got
    assert not any(r.startswith(("right_of(glass_1", "horizontally_aligned(glass_1"))
                   for r in got)
    assert [str(g) for g in asked.explicit] == ["left_of(glass_1, serving_plate_1)"]


def test_a_surplus_plate_is_shared_not_stacked_on_a_diners_plate():
    plan = api.plan("dining", "Dinner for three", [*basic(3), "serving_plate_4"])
    assert not any(g.relation == "on_top_of" and g.objects[0].startswith("serving_plate")
                   for g in plan.relations)
    assert "central_row(serving_plate_4)" in relations(plan)


def test_the_left_handed_partner_gets_the_mirrored_setting_not_the_speaker():
    plan = api.plan("dining", "Dinner for two; my partner is left-handed", basic(2))
    got = relations(plan)
    assert "left_of(fork_1, serving_plate_1)" in got  # the speaker, front, right-handed
    # The partner faces the camera from the back edge: a right-handed diner's knife would lie
    # on the camera's left; this left-handed one's lies on the camera's right.
    assert "right_of(knife_2, serving_plate_2)" in got
    plain = relations(api.plan("dining", "Dinner for two", basic(2)))
    assert "left_of(knife_2, serving_plate_2)" in plain


def test_an_object_the_catalog_lacks_gets_the_nearest_role_by_name():
    plan = api.plan("dining", "Dinner for two with a water jug", [*basic(2), "water_jug:0.2x0.2"])
    assert plan.understanding["roles"] == {"water_jug": "shared_dish"}
    assert "central_row(water_jug)" in relations(plan)


def test_what_was_not_used_is_a_warning_and_strict_exits_3(tmp_path):
    args = ["plan", "-f", "dining", "-i", "Dinner for one, hang the lamp over the table",
            "-o", ",".join(basic(1))]
    loose = runner.invoke(app, args)
    assert loose.exit_code == 0 and "did not understand" in loose.stderr
    strict = runner.invoke(app, [*args, "--strict"])
    assert strict.exit_code == 3


@pytest.mark.integration
def test_layout_json_records_the_understanding_and_warnings(tmp_path):
    result = runner.invoke(app, ["arrange", "-f", "dining", "-i",
                                 "Dinner for one, I'm a leftie; put the seasoning in the middle",
                                 "-o", ",".join([*basic(1), "seasoning_1"]), "--no-render",
                                 "--out", str(tmp_path)])
    assert result.exit_code == 0, result.stderr
    report = json.loads((tmp_path / "layout.json").read_text())["report"]
    assert report["understanding"]["persons"][0]["handedness"] == "left"
    assert report["understanding"]["placements"][0]["relations"] == [
        ["centered_table", "seasoning_1"]]
    assert report["warnings"] == []


def test_duplicate_object_names_and_deep_json_are_bad_input(tmp_path):
    dup = runner.invoke(app, ["arrange", "-f", "dining", "-i", "dinner", "-o",
                              "fork_1,fork_1", "--no-render", "--out", str(tmp_path)])
    assert dup.exit_code == 2 and "listed twice" in dup.stderr
    deep = tmp_path / "deep.json"
    deep.write_text('{"objects": ' + "[" * 50000 + "]" * 50000 + "}")
    bad = runner.invoke(app, ["arrange", "-f", "dining", "-i", "dinner", "--scene", str(deep),
                              "--no-render", "--out", str(tmp_path)])
    assert bad.exit_code == 2 and "nested too deeply" in bad.stderr
    assert "Traceback" not in bad.stderr


def test_contradictions_drop_the_lower_priority_relation(relations):
    from setitup.models import GroundRelation

    scene = api.family_objects("dining", basic(1))
    rels = [GroundRelation.model_validate(r) for r in (
        ["near_front_edge", "glass_1"], ["near_back_edge", "glass_1"],
        ["horizontally_aligned", "glass_1", "knife_1"], ["near_front_edge", "knife_1"])]
    kept, dropped = resolve_contradictions(rels, scene, relations, explicit=[rels[1]])
    assert "near_back_edge(glass_1)" in {str(g) for g in kept}
    assert {tuple(d["relation"]) for d in dropped} & {("near_front_edge", "glass_1"),
                                                       ("horizontally_aligned", "glass_1",
                                                        "knife_1")}


def test_relaxation_gives_up_alignments_first_and_never_functional_relations(relations):
    from setitup.models import GroundRelation

    g = [GroundRelation.model_validate(r) for r in (
        ["horizontally_aligned", "fork_1", "serving_plate_1"],
        ["left_of", "fork_1", "serving_plate_1"], ["central_column", "fork_1"])]
    kept, dropped = relax_failed(g, failed=g, colliding=set(), library=relations)
    assert [d["relation"][0] for d in dropped] == ["horizontally_aligned"]
    kept, dropped = relax_failed(g, failed=[g[1]], colliding=set(), library=relations)
    assert dropped == [] and kept == g


@pytest.mark.integration
def test_arrange_relaxes_what_a_fixed_object_makes_impossible_and_reports_it():
    a = setitup.arrange("dining", "Dinner for one", basic(1),
                        fixed={"glass_1": (2.8, 1.8, 0.0)})
    levels = {d["level"] for d in a.plan.relaxed}
    assert levels and levels <= {"aesthetic", "region"}
    doc = a.document()
    assert doc["report"]["relaxed"] == a.plan.relaxed


def test_understand_reads_mixed_counts():
    scene = api.family_objects("dining", basic(5))
    u = understand("Dinner for 3 adults and 2 kids", scene)
    assert u.people_said == 5 and u._count.children == 2


@pytest.mark.integration
def test_the_families_own_requests_raise_no_warnings(registry):
    """A warning says the planner did not use something; the paper's own requests it reads
    in full, so none may warn (a false warning would fail --strict)."""
    noisy = []
    for name in ("study", "coffee", "dining"):
        fam = registry.family(name)
        items = [(e.instruction, e.scene) for e in fam.examples()]
        items += [(c.instruction, c.scene) for c in fam.dev_cases()]
        for instruction, scene in items:
            plan = api.plan(name, instruction, scene)
            noisy += [f"{instruction}: {w}" for w in plan.warnings]
    assert not noisy


def test_a_side_of_the_table_is_a_placement():
    plan = api.plan("study", "Desk for reading, put the lamp on the left.", ["book_1", "lamp"])
    assert [str(g) for g in plan.explicit] == ["left_half(lamp)"]


def test_a_plugin_relation_gives_way_by_the_kind_it_declares(relations):
    """The relaxation reads a relation's declared kind, not a list of built-in names: a
    third party's aesthetic relation gives way before a built-in region relation."""
    from setitup.models import GroundRelation

    class Tidy:  # a stand-in for a plugin's relation type: only its metadata is read
        info = relations["horizontally_aligned"].info.model_copy(
            update={"name": "lined_up_nicely", "kind": "aesthetic"})

    library = {**relations, "lined_up_nicely": Tidy()}
    g = [GroundRelation.model_validate(r) for r in (
        ["central_column", "fork_1"], ["lined_up_nicely", "fork_1", "knife_1"])]
    _, dropped = relax_failed(g, failed=g, colliding=set(), library=library)
    assert [d["relation"][0] for d in dropped] == ["lined_up_nicely"]
    region = {**library, "lined_up_nicely": type("R", (), {"info": Tidy.info.model_copy(
        update={"kind": "functional"})})()}
    _, dropped = relax_failed(g, failed=g, colliding=set(), library=region)
    assert [d["relation"][0] for d in dropped] == ["central_column"]
