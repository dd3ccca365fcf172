"""PlanBuilder: what rule planners use to collect relations."""

from setitup.planning.builder import PlanBuilder

WIDTHS = {"tray": 0.6, "moisturiser": 0.25, "serum": 0.12, "glasses": 0.36, "keys": 0.21,
          "remote": 0.15}


def relations(plan: PlanBuilder) -> set[str]:
    return {str(g) for g in plan.relations}


def test_two_things_that_fit_stand_in_a_row_on_the_tray():
    plan = PlanBuilder("dressing_table", "")
    plan.row_on(["moisturiser", "serum"], "tray", WIDTHS)
    assert relations(plan) == {
        "on_top_of(moisturiser, tray)", "on_top_of(serum, tray)",
        "left_of(moisturiser, serum)", "horizontally_aligned(moisturiser, serum)"}


def test_things_too_wide_for_one_row_are_only_on_the_tray():
    plan = PlanBuilder("coffee_table", "")
    plan.row_on(["glasses", "keys", "remote"], "tray", WIDTHS)  # 0.72 + gaps > 0.6
    assert relations(plan) == {"on_top_of(glasses, tray)", "on_top_of(keys, tray)",
                               "on_top_of(remote, tray)"}


def test_a_centred_row_has_its_ends_mirrored_about_the_tray():
    plan = PlanBuilder("dressing_table", "")
    plan.row_on(["moisturiser", "serum"], "tray", WIDTHS, centred=True)
    assert relations(plan) == {
        "on_top_of(moisturiser, tray)", "on_top_of(serum, tray)",
        "left_of(moisturiser, serum)", "horizontally_aligned(moisturiser, serum)",
        "vertical_line_symmetry(tray, moisturiser, serum)"}
