"""PlanBuilder: what rule planners use to collect relations."""

from setitup.planning.builder import PlanBuilder

SIZES = {"tray": (0.6, 0.4), "moisturiser": (0.25, 0.1), "serum": (0.12, 0.1),
         "glasses": (0.36, 0.14), "keys": (0.21, 0.14), "remote": (0.15, 0.24),
         "big_tray": (0.9, 0.6), "shallow_tray": (0.9, 0.3)}


def relations(plan: PlanBuilder) -> set[str]:
    return {str(g) for g in plan.relations}


def test_two_things_that_fit_stand_in_a_row_on_the_tray():
    plan = PlanBuilder("dressing_table", "")
    plan.row_on(["moisturiser", "serum"], "tray", SIZES)
    assert relations(plan) == {
        "on_top_of(moisturiser, tray)", "on_top_of(serum, tray)",
        "left_of(moisturiser, serum)", "horizontally_aligned(moisturiser, serum)"}


def test_things_too_wide_for_one_row_put_the_widest_in_a_second_row():
    plan = PlanBuilder("coffee_table", "")
    rows = plan.row_on(["glasses", "keys", "remote"], "big_tray", SIZES, centred=True)
    assert rows == [["keys", "remote"], ["glasses"]]  # 0.72 + 4 gaps > 0.9
    assert relations(plan) == {
        "on_top_of(glasses, big_tray)", "on_top_of(keys, big_tray)",
        "on_top_of(remote, big_tray)", "left_of(keys, remote)",
        "horizontally_aligned(keys, remote)", "vertical_line_symmetry(big_tray, keys, remote)",
        "vertically_aligned(glasses, big_tray)"}


def test_things_too_big_for_two_rows_are_only_on_the_tray():
    for tray in ("tray", "shallow_tray"):  # too narrow for keys and remote; too shallow
        plan = PlanBuilder("coffee_table", "")
        assert plan.row_on(["glasses", "keys", "remote"], tray, SIZES) == []
        assert relations(plan) == {f"on_top_of({o}, {tray})"
                                   for o in ("glasses", "keys", "remote")}


def test_a_centred_row_has_its_ends_mirrored_about_the_tray():
    plan = PlanBuilder("dressing_table", "")
    plan.row_on(["moisturiser", "serum"], "tray", SIZES, centred=True)
    assert relations(plan) == {
        "on_top_of(moisturiser, tray)", "on_top_of(serum, tray)",
        "left_of(moisturiser, serum)", "horizontally_aligned(moisturiser, serum)",
        "vertical_line_symmetry(tray, moisturiser, serum)"}
