"""`setitup arrange` and `setitup.arrange`: documents, renders, fixed objects, errors."""

import io
import json

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

import setitup
from setitup_cli.app import app

pytestmark = pytest.mark.integration

runner = CliRunner()


def run(args):
    return runner.invoke(app, ["arrange", *args])


def assert_picture(path, size):
    img = Image.open(io.BytesIO(path.read_bytes()))
    assert img.size == size
    pixels = np.asarray(img.convert("RGB"), dtype=float)
    assert pixels.std() > 10  # not a blank image


@pytest.mark.parametrize("family", ["study", "coffee", "dining"])
def test_default_scene_gives_a_layout_document_and_two_pictures(tmp_path, family):
    result = run(["--family", family, "--candidates", "4", "--out", str(tmp_path), "--json"])
    assert result.exit_code in (0, 1), result.stderr
    doc = json.loads(result.stdout)
    assert doc["format"] == "setitup-layout/1" and doc["table"] == {"length": 3.0, "depth": 2.0}
    for obj in doc["objects"]:
        assert {"name", "category", "size", "pose"} <= set(obj) and len(obj["pose"]) == 3
    assert doc["relations"] and all(isinstance(r, list) for r in doc["relations"])
    assert {"relations", "collisions", "timings", "planner", "seed"} <= set(doc["report"])
    assert json.loads((tmp_path / "layout.json").read_text()) == doc
    assert_picture(tmp_path / "topdown.png", (900, 620))
    assert_picture(tmp_path / "render.png", (800, 600))


def test_fixed_objects_keep_their_pose_exactly(tmp_path):
    result = run(["-f", "dining", "-i", "dinner for one", "-o",
                  "serving_plate_1,fork_1,knife_1,glass_1", "--fixed", "glass_1=2.5,1.5,0.3",
                  "--candidates", "4", "--no-render", "--out", str(tmp_path), "--json"])
    doc = json.loads(result.stdout)
    glass = next(o for o in doc["objects"] if o["name"] == "glass_1")
    assert glass["pose"] == [2.5, 1.5, 0.3] and glass["fixed"] is True


def test_bad_object_list_exits_non_zero_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    result = run(["-f", "dining", "-i", "dinner for two", "-o", "fork_1,samovar",
                  "--out", str(out)])
    assert result.exit_code == 2
    assert "samovar:LENGTHxDEPTH" in result.stderr
    assert not out.exists()


def test_unknown_family_lists_the_known_ones():
    result = run(["-f", "kitchen", "-i", "x", "-o", "fork_1"])
    assert result.exit_code == 2 and "dining_table" in result.stderr


def test_api_and_cli_give_the_same_layout_for_a_seed(tmp_path):
    args = ["-f", "coffee", "-i", "coffee for two", "-o", "coffee_pot,coffee_cup_1,coffee_cup_2",
            "--seed", "3", "--candidates", "4", "--no-render", "--out", str(tmp_path), "--json"]
    doc = json.loads(run(args).stdout)
    api = setitup.arrange("coffee", "coffee for two",
                          ["coffee_pot", "coffee_cup_1", "coffee_cup_2"], seed=3, candidates=4)
    assert [o["pose"] for o in doc["objects"]] == [list(api.poses[o["name"]])
                                                   for o in doc["objects"]]


def test_arrangement_api_saves_and_renders(tmp_path):
    a = setitup.arrange("study", "work on my computer", ["keyboard", "monitor", "mouse"],
                        candidates=4)
    assert set(a.poses) == {"keyboard", "monitor", "mouse"}
    assert a.relations and a.report.relations
    written = a.save(tmp_path / "x", renders=False)
    assert sorted(p.name for p in written.values()) == ["layout.json"]
    assert a.render_topdown()[:8] == b"\x89PNG\r\n\x1a\n"


def test_unsatisfiable_request_writes_the_best_layout_marked_best_effort(tmp_path):
    # The plate is pinned at the back edge, but the planner wants it near the front edge.
    result = run(["-f", "dining", "-i", "dinner for one", "-o", "serving_plate_1,fork_1",
                  "--fixed", "serving_plate_1=1.5,1.7,0", "--candidates", "4", "--no-render",
                  "--out", str(tmp_path)])
    assert result.exit_code == 1
    assert "best effort" in result.stderr and "near_front_edge(serving_plate_1)" in result.stderr
    doc = json.loads((tmp_path / "layout.json").read_text())
    assert doc["report"]["status"] == "best-effort"
    assert ["near_front_edge", "serving_plate_1"] in doc["report"]["failed"]


def test_arranging_together_answers_every_call_as_it_is_alone(one_thread):
    """Calls that plan one graph share their first batch; each answer must still be the
    call's own (seed for seed, bit for bit), and a bad call fails alone."""
    from setitup.arrangement import arrange, arrange_together
    from setitup.errors import SetItUpError

    small = {"family": "dining", "instruction": "dinner for one", "candidates": 4,
             "objects": ["serving_plate_1", "fork_1", "knife_1", "glass_1"]}
    calls = [small | {"seed": 1}, {"family": "nope"}, small | {"seed": 2},
             small | {"seed": 1, "instruction": "dinner for one, I am left-handed"}]
    answers = arrange_together(calls)
    assert isinstance(answers[1], SetItUpError) and "nope" in str(answers[1])
    for call, answer in zip(calls, answers, strict=True):
        if call["family"] == "nope":
            continue
        alone = arrange(**call)
        assert answer.poses == alone.poses and answer.relations == alone.relations
        assert answer.report == alone.report
    assert answers[0].poses != answers[2].poses


def test_a_first_share_draws_a_smaller_first_batch_from_the_api_and_the_cli(tmp_path):
    """``first_share``, an option added to ``ArrangeCall`` (and a CLI flag), reaches the
    grounding: a first batch of 2 of 8 candidates that has a clean one is the answer, as
    a call of 2 candidates gives it."""
    import json

    from typer.testing import CliRunner

    from setitup.arrangement import arrange_call
    from setitup.calls import ArrangeCall
    from setitup_cli.app import app

    small = {"family": "dining", "instruction": "dinner for one", "candidates": 8,
             "objects": ["serving_plate_1", "fork_1", "knife_1"], "seed": 3}
    quick = arrange_call(ArrangeCall.of(**small, first_share=0.25))
    two = arrange_call(ArrangeCall.of(**(small | {"candidates": 2})))
    eight = arrange_call(ArrangeCall.of(**small))
    assert quick.ok and two.ok and quick.poses == two.poses != eight.poses
    cli = CliRunner().invoke(app, ["arrange", "-f", "dining", "-i", small["instruction"],
                                   "-o", ",".join(small["objects"]), "--candidates", "8",
                                   "--seed", "3", "--first-share", "0.25", "--json",
                                   "--no-render", "--out", str(tmp_path / "o")])
    assert cli.exit_code == 0, cli.output
    doc = json.loads(cli.stdout)
    assert {o["name"]: tuple(o["pose"]) for o in doc["objects"]} == quick.poses


def test_a_wish_the_layout_does_not_hold_makes_it_best_effort_though_its_relations_hold(
        tmp_path):
    # 1.5 m apart does not fit on a 96 cm table: 'away_from' can hold, the wish cannot.
    result = run(["-f", "dining", "-i", "dinner for two, keep our plates a metre and a half "
                  "apart", "-o", "serving_plate_1,fork_1,knife_1,serving_plate_2,fork_2,knife_2",
                  "--candidates", "4", "--no-render", "--out", str(tmp_path)])
    assert result.exit_code == 1, result.output
    assert "your wish" in result.stderr and "is not held" in result.stderr
    doc = json.loads((tmp_path / "layout.json").read_text())
    assert doc["report"]["status"] == "best-effort"
    (distance,) = [w for w in doc["report"]["wishes"] if w["kind"] == "distance"]
    assert distance["held"] is False and "cm" in distance["measure"]


def test_every_wish_a_met_request_asked_is_listed_as_held(tmp_path):
    result = run(["-f", "study", "-i", "lamp in the back left corner, mouse left of the "
                  "keyboard", "-o", "keyboard,mouse,lamp,monitor", "--candidates", "8",
                  "--no-render", "--out", str(tmp_path)])
    doc = json.loads((tmp_path / "layout.json").read_text())
    kinds = {w["kind"]: w["held"] for w in doc["report"]["wishes"]}
    assert set(kinds) == {"corner", "left"}
    assert result.exit_code == (0 if all(kinds.values()) else 1)
    assert "wishes held" in result.stdout


@pytest.mark.parametrize(("family", "text", "kind"), [
    ("coffee", "When you tidy, make the remote the closest thing to me on the table.",
     "nearest"),
    ("study", "Would you push the monitor into the back left corner?", "corner")])
def test_a_wish_no_relation_says_whole_is_met_by_the_layout_itself(family, text, kind):
    # 'the closest thing to me' has no relation; a corner's relations (near two edges) hold
    # a wide monitor short of the corner: the wish's own check judges the candidates and
    # its term pulls refinement, so the layout meets the wish and says so
    from setitup.registry import get_registry

    _, names = get_registry().family(family).default_request()
    a = setitup.arrange(family, text, names, seed=0)
    wishes = [w for w in a.report.wishes if w.kind == kind]
    assert wishes and all(w.held for w in wishes), [w.measure for w in a.report.wishes]
    assert a.ok, a.report.summary()


def test_a_move_is_measured_from_where_the_family_puts_the_thing():
    from setitup.registry import get_registry

    _, names = get_registry().family("study").default_request()
    default = setitup.arrange("study", "set up my desk", names, seed=0)
    moved = setitup.arrange("study", "Can you bring the mug closer to me?", names, seed=0)
    (wish,) = [w for w in moved.plan.wishes if w.kind == "shift"]
    assert set(wish.detail["from"]) == {"mug"}
    assert moved.ok, moved.report.summary()
    seat = np.array([1.5, 0.0])
    before = np.linalg.norm(np.array(default.poses["mug"][:2]) - seat)
    after = np.linalg.norm(np.array(moved.poses["mug"][:2]) - seat)
    assert after < before - 0.1, (before, after)


def test_a_thing_said_to_stay_is_judged_from_where_the_family_puts_it_without_the_wishes():
    from setitup.registry import get_registry

    _, names = get_registry().family("coffee").default_request()
    text = "move the vase over to the right end; the keys stay where they are"
    a = setitup.arrange("coffee", text, names, seed=0)
    (stay,) = [w for w in a.plan.wishes if w.kind == "stay"]
    assert set(stay.detail["from"]) == {"keys"}
    (judged,) = [w for w in a.report.wishes if w.kind == "stay"]
    assert judged.measure and "from where the family puts it" in judged.measure
    # where it stays from is the family's place: the request's own move does not set it
    assert a.ok == all(w.held for w in a.report.wishes)


def test_two_things_swapped_stand_where_the_familys_own_layout_puts_the_other():
    from setitup.registry import get_registry
    from setitup.wishes import INSTEAD

    request, names = get_registry().family("study").default_request()
    usual = setitup.arrange("study", request, names, seed=0)
    at = {o.name: np.array([float(o.pose.x), float(o.pose.y)]) for o in usual.scene.objects}
    a = setitup.arrange("study", "swap the lamp and the mug please", names, seed=0)
    (swap,) = [w for w in a.plan.wishes if w.kind == "swap"]
    # measured from the family's relations alone: the layout the family gives these objects
    for o in ("lamp", "mug"):
        assert np.linalg.norm(np.asarray(swap.detail["from"][o]) - at[o]) < 0.05
    (judged,) = [w for w in a.report.wishes if w.kind == "swap"]
    lamp = next(o for o in a.scene.objects if o.name == "lamp")
    near = np.linalg.norm(np.array([float(lamp.pose.x), float(lamp.pose.y)]) - at["mug"])
    assert a.ok and judged.held and near <= INSTEAD
