"""The paper's prompts (appendix "Prompts for SetItUp" and "Baselines"), built from the
registry and the family's package files.

The relation library in the task prompt is generated from the loaded relation plugins, so a
plugin relation appears in it automatically. Training examples are translated into the
relations that hold in them (``extract.active_relations``), filtered to what the prompt needs
(``prompt_relations``). Where the paper's text names the dining table in a prompt shared by all
families, the family's own name is used.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from itertools import pairwise

import numpy as np

from setitup.extract import active_relations
from setitup.models import Example, GroundRelation, Scene
from setitup.relation import Relation

_ARITY_WORD = {1: "Unary", 2: "Binary", 3: "Ternary"}


def family_label(family) -> str:
    return family.name.replace("_", " ")


def relation_line(rel: Relation) -> str:
    info = rel.info
    if info.arity.is_fixed:
        args = info.argument_names or [f"Obj_{c}" for c in "ABC"[:info.arity.min]]
        kind = _ARITY_WORD.get(info.arity.min, f"{info.arity.min}-ary")
    else:
        args = ["Obj_1", "...", "Obj_N"]
        kind = (f"Variable: {info.arity.min} to {info.arity.max} objects" if info.arity.max
                else f"Variable: {info.arity.min} or more objects")
    line = f"- {info.name}({', '.join(args)}): {kind}. {info.description}"
    if info.rule:  # what the checker checks, so the text cannot disagree with it
        line += f" Rule: {info.rule}"
    return line  # a relation's measured value (``parameter``) is a caller's, not a model's


def relation_library(library: dict[str, Relation]) -> str:
    return "\n\n".join(relation_line(r) for r in library.values())


#: The one statement of the frame every relation is in, as the examples use it.
FRAME = ("Every relation is stated in the table's own frame, as the examples are: seen from "
         "the front edge (y = 0) looking toward the back edge, so left_of means toward the "
         "left end (smaller x), in_front_of means nearer the front edge, and near_left_edge "
         "is the edge at x = 0, whichever side a person sits at.")


def task_prompt(family, library: dict[str, Relation]) -> str:
    label = family_label(family)
    return (
        "I would like to create an arrangement of objects that is both orderly (physically "
        "feasible and visually appealing) and functional (meets the user's intended purpose as "
        "per instruction), referred to as FORM, based on an under-specified user instruction. "
        "I need assistance in developing a Python rule template for generating these "
        f"functional object arrangements for {label} using only the abstract object "
        "relationships.\n\n"
        "We provide the following library of abstract relationships:\n\n"
        f"{relation_library(library)}\n\n"
        f"{FRAME}\n\n"
        f"The functional object arrangement for a {label} should be grounded strictly using "
        "these abstract object relationships.\n\n"
        f"Your task is to create a rule template for FORM (Functional Object Arrangement) "
        f"applicable to {label} in Python syntax. This template will summarize and abstract the "
        "common rules and patterns necessary for FORM generation. You will be provided with "
        f"{len(family.examples())} examples of functional arrangements for {label} alongside a "
        "sketch of a human-designed program. Please ensure you receive all examples and the "
        "program sketch before you start crafting the rule template.")


# -- examples ---------------------------------------------------------------------------------

_LINES = {"horizontally_aligned": "aligned_in_horizontal_line",
          "vertically_aligned": "aligned_in_vertical_line"}
_HALF_OF_EDGE = {"front_half": "near_front_edge", "back_half": "near_back_edge",
                 "left_half": "near_left_edge", "right_half": "near_right_edge"}


def prompt_relations(scene: Scene, relations: list[GroundRelation]) -> list[GroundRelation]:
    """The relations of an example worth showing a model: without pairwise alignments that a
    line of the same orientation already states, halves implied by the same side's edge, and,
    of the line symmetries of one mirrored pair, only the one about the nearest axis object
    (a symmetric pair is symmetric about every object on its axis)."""
    have = {(g.relation, tuple(g.objects)) for g in relations}
    lines: dict[str, list[set[str]]] = {}
    for g in relations:
        if g.relation in _LINES.values():
            lines.setdefault(g.relation, []).append(set(g.objects))
    poses = {o.name: np.array(o.pose.as_tuple()[:2]) for o in scene.objects if o.pose}
    best_axis: dict[tuple, tuple[float, str]] = {}
    for g in relations:
        if g.relation.endswith("_line_symmetry") and len(g.objects) == 3:
            axis, a, b = g.objects
            if axis in poses and a in poses and b in poses:
                d = float(np.linalg.norm(poses[axis] - (poses[a] + poses[b]) / 2))
                key = (g.relation, frozenset((a, b)))
                if key not in best_axis or d < best_axis[key][0]:
                    best_axis[key] = (d, axis)
    out = []
    for g in relations:
        line = _LINES.get(g.relation)
        if line and any(set(g.objects) <= s for s in lines.get(line, [])):
            continue
        edge = _HALF_OF_EDGE.get(g.relation)
        if edge and (edge, tuple(g.objects)) in have:
            continue
        if g.relation.endswith("_line_symmetry") and len(g.objects) == 3:
            key = (g.relation, frozenset(g.objects[1:]))
            if key in best_axis and best_axis[key][1] != g.objects[0]:
                continue
        out.append(g)
    return out


#: Relations the detector leaves out (most hold by accident in any layout) that say something
#: where they hold in an example: shown to the model with the rest.
PROMPT_ALSO = ("in_front_of", "behind", "on_vertical_centreline")


def example_relations(example: Example, library: dict[str, Relation]) -> list[GroundRelation]:
    """The relations that hold in a training example, cleaned for a model to learn from:
    each stack as its chain, no row sorted both ways, ``behind`` left out where its
    converse ``in_front_of`` is listed."""
    found = active_relations(example.scene, library.values(), also=PROMPT_ALSO)
    return _one_way_rows(_stack_chains(prompt_relations(example.scene, found)))


def _stack_chains(relations: list[GroundRelation]) -> list[GroundRelation]:
    """``on_top_of`` as each stack's chain: objects stacked on one another both ways (a pile
    of alike magazines) become one pile in name order, the first at the bottom, and what
    stood on any of them stands on its top; a relation a longer chain implies (A on C beside
    A on B on C) is left out. Deterministic: sets are walked in sorted order."""
    from setitup.planning.instruction import natural_key

    on = sorted({(g.objects[0], g.objects[1]) for g in relations if g.relation == "on_top_of"})
    pile_of: dict[str, int] = {}
    piles: list[set[str]] = []
    for a, b in on:  # the mutual pairs, joined into piles
        if (b, a) not in set(on):
            continue
        ids = sorted({pile_of[x] for x in (a, b) if x in pile_of})
        if not ids:
            piles.append({a, b})
            pile_of[a] = pile_of[b] = len(piles) - 1
            continue
        keep = ids[0]
        for other in ids[1:]:
            piles[keep] |= piles[other]
            piles[other] = set()
        piles[keep] |= {a, b}
        for x in piles[keep]:
            pile_of[x] = keep
    edges: set[tuple[str, str]] = set()
    for a, b in on:
        if a in pile_of and b in pile_of and pile_of[a] == pile_of[b]:
            continue  # within a pile: its chain says it
        if b in pile_of and a not in pile_of:  # on the pile: on its top
            b = max(piles[pile_of[b]], key=natural_key)
        edges.add((a, b))
    for pile in piles:
        order = sorted(pile, key=natural_key)
        edges |= {(upper, lower) for lower, upper in pairwise(order)}

    def reaches(a: str, c: str, skip: tuple[str, str]) -> bool:
        seen, todo = set(), [a]
        while todo:
            x = todo.pop()
            for e in edges:
                if e[0] == x and e != skip and e[1] not in seen:
                    if e[1] == c:
                        return True
                    seen.add(e[1])
                    todo.append(e[1])
        return False

    kept = sorted((e for e in edges if not reaches(e[0], e[1], e)),
                  key=lambda e: (natural_key(e[1]), natural_key(e[0])))
    return [g for g in relations if g.relation != "on_top_of"] + [
        GroundRelation(relation="on_top_of", objects=[a, b]) for a, b in kept]


def _one_way_rows(relations: list[GroundRelation]) -> list[GroundRelation]:
    """A row said to be sorted both ways (alike sizes) is said neither way."""
    ways: dict[frozenset, set[str]] = {}
    for g in relations:
        if g.relation in ("sorted", "sorted_descending"):
            ways.setdefault(frozenset(g.objects), set()).add(g.relation)
    both = {k for k, v in ways.items() if len(v) == 2}
    ahead = {tuple(g.objects) for g in relations if g.relation == "in_front_of"}
    return [g for g in relations if not (g.relation in ("sorted", "sorted_descending")
                                         and frozenset(g.objects) in both)
            and not (g.relation == "behind" and tuple(g.objects[::-1]) in ahead)]


def _relations_json(relations: Iterable[GroundRelation]) -> str:
    return "[" + ",\n ".join(json.dumps(g.model_dump()) for g in relations) + "]"


def examples_prompt(family, library: dict[str, Relation], with_shapes: bool = False) -> str:
    label = family_label(family)
    examples = family.examples()
    parts = [f"I will provide {len(examples)} examples of an organized {label} sequentially. "
             "Please wait to receive all examples and the program sketch before creating the "
             "rule template."]
    for i, ex in enumerate(examples, 1):
        block = [f"Example {i}:", "", f"- User instruction: {ex.instruction}", "",
                 f"- Object list: {json.dumps(ex.scene.names)}", ""]
        if with_shapes:
            block += ["- Object shapes (l, w) and poses [x, y, theta]:"]
            block += [f"    {o.name}: ({o.size[0]:.2f}, {o.size[1]:.2f}) at "
                      f"[{o.pose.x:.2f}, {o.pose.y:.2f}, {o.pose.theta:.2f}]"
                      for o in ex.scene.objects if o.pose]
            block.append("")
        block += ["- Active Relationships: (Identified using abstract rule classifiers)",
                  _relations_json(example_relations(ex, library)), "", "----"]
        parts.append("\n".join(block))
    parts.append("Ensure you have all examples and the program sketch before beginning the "
                 "template creation.")
    return "\n\n".join(parts)


def sketch_prompt(family) -> str:
    return (f"Here is the program sketch for organizing the {family_label(family)} layout.\n\n"
            f"```python\n{family.sketch().rstrip()}\n```\n\n"
            f"The generated rule template for {family_label(family)} should be based on the "
            "program sketch above. It must 1) include detailed documentation for each function, "
            "outlining its input, output, intended purpose, and examples, and 2) use the "
            "abstract relationships to partially instantiate the functions by identifying "
            "common arrangement patterns from the provided examples.")


def induction_messages(family, library: dict[str, Relation]) -> list[dict[str, str]]:
    """Program induction: task prompt, examples, sketch -> the family's rule template."""
    content = "\n\n".join([task_prompt(family, library), examples_prompt(family, library),
                           sketch_prompt(family)])
    return [{"role": "user", "content": content}]


# -- binding, chain of thought and self-reflection --------------------------------------------

def answer_format(structured: bool, reflecting: bool = False) -> str:
    """The one output contract of a relation-list call: the JSON schema's fields, each said
    for what it holds, where the schema is sent (``structured``); otherwise a text format
    ending with the list. Never both, so a model has nothing to guess."""
    if structured:
        first = ("the arrangement the instruction asks for, described again" if reflecting
                 else "step 1: the arrangement described in natural language")
        return (
            "Answer with one JSON object with exactly these fields: "
            f"`intended_arrangement` ({first}); `relations` (the complete list of relations, "
            "each a list of the relation name and its objects, e.g. "
            "[\"near_front_edge\", \"serving_plate_1\"]); `arrangement_from_relations` (what "
            "those relations describe, in natural language); `coherent` (true when the two "
            "descriptions agree). Use the object names exactly as given in the object list.")
    return (
        "Write your reasoning first, then end your answer with the final list of all proposed "
        "relations, in this format:\n"
        "   [[\"near_front_edge\", \"serving_plate_1\"],\n"
        "   [\"near_back_edge\", \"serving_plate_2\"],\n"
        "   ...]\n"
        "Use the object names exactly as given in the object list. End your answer with the "
        "final list.")


#: What to do with an object nobody needs (a sixth place set for five diners).
LEFTOVER = ("Every object gets a place, including one nobody needs (a spare setting, an "
            "extra cup): put it near an edge, out of the way, on its own and not stacked on "
            "something it does not belong on.")


def family_notes(family) -> str:
    """What the family's plugin tells a model about its own relations (the dining table's
    diners at the back edge), as a paragraph of the prompt; empty when it ships none."""
    notes = family.prompt_notes().strip()
    return f"{notes}\n\n" if notes else ""


def objects_text(scene: Scene, fixed: Iterable[str] = ()) -> str:
    fixed = set(fixed)
    text = json.dumps(scene.names)
    pinned = [o for o in scene.objects if o.name in fixed and o.pose is not None]
    if pinned:
        text += "\nThese objects stay where they are (do not move them): " + ", ".join(
            f"{o.name} at [{o.pose.x:.2f}, {o.pose.y:.2f}]" for o in pinned)
    return text


def binding_prompt(family, library: dict[str, Relation], instruction: str, scene: Scene,
                   fixed: Iterable[str] = (), structured: bool = False) -> str:
    label = family_label(family)
    n = len(library)
    return (
        "Great work! For the next step, utilize the rule template to produce a "
        f"{label} setup with a given group of objects. Follow these steps for your output:\n\n"
        f"1. Utilizing the generated program as a guide, devise a natural language description "
        f"for a {label} arrangement.\n"
        "2. Fully instantiate the rule template based on the given instruction and the object "
        f"list, grounding the FORM arrangement using the {n} defined abstract relationships.\n"
        "3. Given the proposed relation set, create a natural language-based description of the "
        "arrangement.\n"
        "4. Verify coherence between the descriptions in steps 1 and 3. If inconsistency found, "
        "repeat step 1-4.\n\n"
        f"{family_notes(family)}"
        "During step 2, the relations should be sequenced as follows:\n\n"
        "2.1. Begin by listing all objects.\n\n"
        "2.2. For each listed object:\n"
        "   2.2.1. Determine its position about the table.\n"
        "   2.2.2. Ascertain its relation to other objects.\n"
        f"   {LEFTOVER}\n\n"
        "Here is the new user instruction and the object list:\n"
        f"User instruction: {instruction}\n"
        f"Object list: {objects_text(scene, fixed)}\n\n"
        f"Your task is to arrange these objects using the {n} types of abstract relationships "
        "to create a FORM (Functional Object Arrangement). " + answer_format(structured))


def reflection_prompt(problems, round_index: int, rounds: int, structured: bool = False
                      ) -> str:
    listed = "\n".join(f"- [{p.kind}] {p.message}" for p in problems)
    how = ("" if structured else "Describe again, in a sentence or two, the arrangement the "
           "instruction asks for, and compare it with what your relations describe. ")
    return (
        f"Self-reflection {round_index} of {rounds}: a checker found these problems with the "
        f"relation list you proposed:\n{listed}\n\n"
        f"{how}Fix the inconsistencies and gaps: "
        "use only relations from the library with the right number of objects, only objects "
        f"from the object list, give every object a place ({LEFTOVER}), and drop or change "
        "relations that cannot hold together. Give "
        "the complete corrected list (not only the changes). "
        + answer_format(structured, reflecting=True))


#: The JSON schema of a relation-list answer, for models with structured output. The free-text
#: fields carry the paper's chain of thought (steps 1, 3 and 4).
RELATIONS_SCHEMA = {
    "type": "object",
    "properties": {
        "intended_arrangement": {"type": "string"},
        "relations": {"type": "array",
                      "items": {"type": "array", "items": {"type": "string"}, "minItems": 2}},
        "arrangement_from_relations": {"type": "string"},
        "coherent": {"type": "boolean"},
    },
    "required": ["intended_arrangement", "relations", "arrangement_from_relations", "coherent"],
    "additionalProperties": False,
}


# -- the LLM-Diffusion ablation ----------------------------------------------------------------

def summary_messages(family, library: dict[str, Relation], with_shapes: bool = False
                     ) -> list[dict[str, str]]:
    """Task prompt and examples, no sketch: summarise the common patterns in words (the
    ablation's and the Direct-LLM baseline's few-shot step)."""
    label = family_label(family)
    content = "\n\n".join([
        task_prompt(family, library).split("\n\nYour task is to create a rule template")[0],
        examples_prompt(family, library, with_shapes=with_shapes),
        f"Summarize the common arrangement rules and patterns of these {label} examples in a "
        "natural language summary."])
    return [{"role": "user", "content": content}]


def llm_diffusion_prompt(family, library: dict[str, Relation], instruction: str, scene: Scene,
                         fixed: Iterable[str] = (), structured: bool = False) -> str:
    n = len(library)
    return (
        f"Next, we use the common patterns summarized for {family_label(family)} to propose the "
        "active object relationships for a new user instruction and object list.\n\n"
        f"{family_notes(family)}"
        "Here is the new user instruction and the object list:\n"
        f"User instruction: {instruction}\n"
        f"Object list: {objects_text(scene, fixed)}\n\n"
        f"Your task is to arrange these objects using the {n} types of abstract relationships "
        "to create a FORM (Functional Object Arrangement). " + answer_format(structured))


# -- the Direct-LLM baseline -------------------------------------------------------------------

def table_description(scene: Scene) -> str:
    length, depth = scene.table.length, scene.table.depth
    return (
        f"Description of the table: The table presents a rectangular shape with dimensions "
        f"measuring {length:g} units in length and {depth:g} units in width. The coordinate "
        "system is centered at the front-left corner of the table, with the origin (0, 0) "
        "located at the front-left corner of the tabletop. Consequently, the position of any "
        f"object specified by the coordinates (x, y, theta) must fall within the range: "
        f"0 < x < {length:g} along the length, 0 < y < {depth:g} along the width, and theta "
        "in radian.")


def direct_prompt(scene: Scene, instruction: str, fixed: Iterable[str] = (),
                  structured: bool = False) -> str:
    shapes = "\n".join(f"  {o.name}: ({o.size[0]:.2f}, {o.size[1]:.2f})" for o in scene.objects)
    return (
        f"Task Description: {table_description(scene)} Your task is to propose an functional "
        "object arrangement according to the user's instruction.\n\n"
        f"We have the following list of objects: {', '.join(scene.names)}.\n"
        f"The objects have the following shapes in (l, w):\n{shapes}\n"
        + (f"{objects_text(scene, fixed).split(chr(10), 1)[1]}\n" if set(fixed) else "")
        + f"\nUser Instruction: {instruction}\n" + (
            "Answer with one JSON object with exactly these fields: `relations` (the tidy "
            "object relationships that should be present, each a list of the relation name "
            "and its objects) and `poses` (every object's name mapped to [x, y, theta])."
            if structured else
            "To propose the tidy arrangements, strictly follow the following structure:\n"
            "  - Object relationships that should be present: [List the tidy object "
            "relationships here]\n"
            "  - The centroids and rotation of each object in a Python dictionary:\n"
            "    object_name_1: [x_1, y_1, theta_1]\n"
            "    object_name_2: [x_2, y_2, theta_2]"))


POSES_SCHEMA = {
    "type": "object",
    "properties": {
        "relations": {"type": "array",
                      "items": {"type": "array", "items": {"type": "string"}, "minItems": 2}},
        "poses": {"type": "object", "additionalProperties": {
            "type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 3}},
    },
    "required": ["relations", "poses"],
}
