"""The paper's prompts are built from the registry and the family's files."""

from __future__ import annotations

import re

from setitup import api
from setitup.planning import prompts
from setitup.registry import load_registry
from tests.test_registry import relation_plugin


def listed(text: str) -> list[str]:
    return re.findall(r"^- ([a-z_]+)\(", text, flags=re.M)


def test_the_prompts_relation_list_is_the_registrys(registry):
    fam = registry.family("dining")
    text = prompts.induction_messages(fam, registry.relations)[0]["content"]
    assert listed(text) == list(registry.relations)
    assert "- left_of(" in text and "Binary." in text


def test_the_prompt_offers_the_asked_relations_and_both_sort_orders(registry):
    text = prompts.task_prompt(registry.family("dining"), registry.relations)
    for name in ("between", "away_from", "not_on_top_of", "clear_of_edges", "clear_of_centre",
                 "on_vertical_centreline", "sorted", "sorted_descending"):
        assert name in listed(text), name
    assert re.search(r"^- sorted_descending\(.*largest first", text, flags=re.M)


def test_a_plugin_relation_appears_in_the_prompt(make_plugin):
    make_plugin("setitup-far", relation_plugin("far_apart"),
                {"setitup.relations": {"far": "setitup_far"}})
    reg = load_registry()
    text = prompts.task_prompt(reg.family("dining"), reg.relations)
    assert "- far_apart(Obj_A, Obj_B): Binary. far apart" in text
    names = listed(text)
    assert "far_apart" in names and names.index("far_apart") >= 24  # after the built-ins


def test_examples_carry_their_active_relations_filtered_and_the_sketch(registry):
    fam = registry.family("dining")
    text = prompts.induction_messages(fam, registry.relations)[0]["content"]
    assert text.count("- User instruction:") == len(fam.examples())
    assert "def dining_table_layout" in text
    ex = fam.examples()[0]
    from setitup.extract import active_relations

    every = active_relations(ex.scene, registry.relations.values(), also=prompts.PROMPT_ALSO)
    kept = prompts.example_relations(ex, registry.relations)
    assert 0 < len(kept) < len(every)
    assert {str(g) for g in kept} <= {str(g) for g in every}


def test_the_binding_prompt_holds_the_instruction_the_objects_and_the_format(registry):
    scene = api.family_objects("dining", ["serving_plate_1", "fork_1"])
    text = prompts.binding_prompt(registry.family("dining"), registry.relations,
                                  "dinner for one, please", scene)
    assert "User instruction: dinner for one, please" in text
    assert '["serving_plate_1", "fork_1"]' in text
    assert f"using the {len(registry.relations)} defined abstract relationships" in text
