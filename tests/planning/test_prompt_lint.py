"""A lint of the LLM planners' prompts, for every family: one output contract per call (a
schema described field by field, or a text format, never both), notes that belong to one
family only in that family's prompts, one statement of the frame, and example relation lists
a model can learn from (a stack as its chain, no contradictory pair, every relation in the
library)."""

from __future__ import annotations

import re

import pytest

from setitup.models import PlanProblem
from setitup.planning import prompts

FAMILIES = ["dining_table", "study_desk", "coffee_table", "dressing_table"]
#: Words of the dining table that must not reach another family's prompts.
DINING_WORDS = r"\b(?:diners?|dining|knife|knives|cutlery|back-edge diner)\b"
TEXT_FORMAT = ("End your answer with the final list", "following this format")
PROBLEM = [PlanProblem(kind="unknown_relation", message="left_off is not a relation")]


_BUILT: dict = {}


def _prompts(registry, name: str, structured: bool) -> dict[str, str]:
    """Each call's prompt for family ``name`` (built once per module: the examples'
    relations are extracted for the induction prompt)."""
    if (name, structured) not in _BUILT:
        _BUILT[name, structured] = _build(registry, name, structured)
    return _BUILT[name, structured]


def _build(registry, name: str, structured: bool) -> dict[str, str]:
    family = registry.family(name)
    lib = registry.relations
    case = family.dev_cases()[0]
    return {
        "induction": prompts.induction_messages(family, lib)[0]["content"],
        "binding": prompts.binding_prompt(family, lib, case.instruction, case.scene,
                                          structured=structured),
        "reflection": prompts.reflection_prompt(PROBLEM, 1, 3, structured=structured),
        "llm-diffusion": prompts.llm_diffusion_prompt(family, lib, case.instruction,
                                                      case.scene, structured=structured),
    }


@pytest.mark.parametrize("name", FAMILIES)
def test_no_family_is_told_anothers_notes(registry, name):
    for structured in (True, False):
        for purpose, text in _prompts(registry, name, structured).items():
            if name != "dining_table":
                found = re.findall(DINING_WORDS, text, flags=re.I)
                assert not found, f"{name} {purpose} prompt names {sorted(set(found))}"
    dining = _prompts(registry, "dining_table", False)["binding"]
    assert "back edge" in dining  # the dining table's own note reaches its own prompt


@pytest.mark.parametrize("name", FAMILIES)
def test_each_call_has_one_output_contract(registry, name):
    fields = list(prompts.RELATIONS_SCHEMA["properties"])
    for purpose in ("binding", "reflection", "llm-diffusion"):
        structured = _prompts(registry, name, True)[purpose]
        assert not any(t in structured for t in TEXT_FORMAT), purpose
        assert all(f"`{f}`" in structured for f in fields), purpose
        text = _prompts(registry, name, False)[purpose]
        assert TEXT_FORMAT[0] in text and not any(f"`{f}`" in text for f in fields), purpose


@pytest.mark.parametrize("name", FAMILIES)
def test_the_frame_is_stated_once_the_way_the_examples_use_it(registry, name):
    family = registry.family(name)
    induction = prompts.induction_messages(family, registry.relations)[0]["content"]
    assert induction.count(prompts.FRAME) == 1
    assert not re.search(r"perspective of a diner seated facing the front edge", induction)


@pytest.mark.parametrize("name", FAMILIES)
def test_the_example_relations_are_clean_and_in_the_library(registry, name):
    family = registry.family(name)
    for example in family.examples():
        rels = prompts.example_relations(example, registry.relations)
        assert {g.relation for g in rels} <= set(registry.relations)
        on = {tuple(g.objects) for g in rels if g.relation == "on_top_of"}
        assert not any((b, a) in on for a, b in on), "a pair on top of each other"
        assert not any((a, c) in on for a, b in on for b2, c in on if b == b2), \
            "a stack listed beyond its chain"
        rows = {}
        for g in rels:
            if g.relation in ("sorted", "sorted_descending"):
                rows.setdefault(frozenset(g.objects), set()).add(g.relation)
        assert all(len(kinds) == 1 for kinds in rows.values()), "sorted both ways"


def test_a_stack_of_alike_objects_is_shown_as_its_chain(registry):
    family = registry.family("coffee_table")
    rels = prompts.example_relations(family.examples()[2], registry.relations)
    stack = sorted(str(g) for g in rels if g.relation == "on_top_of"
                   and g.objects[0].startswith("magazine"))
    assert stack == ["on_top_of(magazine_2, magazine_1)", "on_top_of(magazine_3, magazine_2)",
                     "on_top_of(magazine_4, magazine_3)"]


def test_the_library_text_says_each_relations_own_arity(registry):
    text = prompts.relation_library(registry.relations)
    line = next(x for x in text.split("\n\n") if x.startswith("- aligned_in_horizontal_line"))
    assert "3 to 32 objects" in line
    assert "Variable (N)" not in text


def test_each_relation_line_carries_the_rule_its_checker_applies(registry):
    text = prompts.relation_library(registry.relations)
    for name, relation in registry.relations.items():
        line = next(x for x in text.split("\n\n") if x.startswith(f"- {name}("))
        assert relation.info.rule in line


@pytest.mark.parametrize("name", FAMILIES)
def test_the_sketch_a_model_is_shown_is_valid_python(registry, name):
    import ast

    ast.parse(registry.family(name).sketch())


def test_the_induction_prompt_is_the_same_under_any_hash_seed():
    """The template's key hashes the prompt: a prompt built by walking a set would induce a
    new template in every process (and failed this lint on another machine)."""
    import subprocess
    import sys

    code = ("from setitup import api; from setitup.planning import prompts; r = api.registry(); "
            "import hashlib; print(hashlib.sha256(prompts.induction_messages(r.family('coffee'), "
            "r.relations)[0]['content'].encode()).hexdigest())")
    keys = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={**__import__("os").environ, "PYTHONHASHSEED": seed},
                           check=True).stdout for seed in ("1", "2")}
    assert len(keys) == 1
