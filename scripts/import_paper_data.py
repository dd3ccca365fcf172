"""Regenerate the families' ``examples.json`` and ``dev.json`` from ``../shared/data``.

    python scripts/import_paper_data.py

The layouts are the SetItUp authors' own (see ``../shared/data/README.md``). The dev cases'
``parameters`` (seats, handedness, activity) are annotations of the paper's instructions,
written here by hand; the functionality rules read them. Each case's ``split`` labels its
instruction "seen" (it asks for the same arrangement as a training instruction, possibly reworded)
or "novel" (a new activity, new people or roles, or a combination no single example shows), as
the paper's generalisation study does; the paper's own labels are in an appendix this copy
lacks. Objects the paper's object list omits (``extra_objects_in_code``) are left out, as the
paper's lists define the tasks.
"""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
FAMILIES = ROOT / "plugins" / "task_families" / "setitup-families" / "setitup_families"

FRONT, BACK = "front", "back"


def seat(edge: str, offset: float) -> dict:
    return {"edge": edge, "offset": offset}


def diner(handedness: str = "right", role: str = "adult") -> dict:
    return {"handedness": handedness, "role": role}


FACING = [seat(FRONT, 1.5), seat(BACK, 1.5)]
SAME_SIDE = [seat(FRONT, 0.75), seat(FRONT, 2.25)]

DEV_PARAMETERS = {
    "dining_table": {
        1: {"style": "western", "seats": FACING, "diners": [diner(), diner()]},
        2: {"style": "chinese", "seats": FACING, "diners": [diner(), diner()]},
        3: {"style": "western", "seats": SAME_SIDE, "diners": [diner(), diner()]},
        4: {"style": "ramen", "seats": [seat(FRONT, 1.5)], "diners": [diner()]},
        5: {"style": "western", "seats": SAME_SIDE,
            "diners": [diner(), diner(role="child")]},
    },
    "study_desk": {
        1: {"handedness": "right", "seat": seat(FRONT, 1.5), "activity": "laptop"},
        2: {"handedness": "right", "seat": seat(FRONT, 1.5), "activity": "computer"},
        3: {"handedness": "right", "seat": seat(FRONT, 1.5), "activity": "laptop"},
        4: {"handedness": "right", "seat": seat(FRONT, 1.5), "activity": "notepad"},
        5: {"handedness": "right", "seat": seat(FRONT, 1.5), "activity": "notepad"},
    },
    "coffee_table": {
        1: {"activity": "tidy", "participants": 1, "seats": [seat(FRONT, 1.5)],
            "handedness": "right"},
        2: {"activity": "tidy", "participants": 1, "seats": [seat(FRONT, 1.5)],
            "handedness": "right"},
        3: {"activity": "party", "participants": 4,
            "seats": [seat(FRONT, 1.5), seat(BACK, 1.5), seat("left", 1.0),
                      seat("right", 1.0)], "handedness": "right"},
        4: {"activity": "game", "participants": 2, "seats": SAME_SIDE, "handedness": "right"},
        5: {"activity": "work", "participants": 1, "seats": [seat(FRONT, 1.5)],
            "handedness": "right"},
    },
}


def split(label: str, similar_to: int | None, why: str) -> dict:
    return {"label": label, "similar_to": similar_to, "why": why}


SPLITS = {
    "study_desk": {
        1: split("seen", 1, "the same instruction as training example 1"),
        2: split("novel", None, "a desktop computer; no example mentions one"),
        3: split("seen", 2, "example 2's laptop with an external monitor, plus example 3's "
                            "external keyboard"),
        4: split("seen", 5, "example 5 (work on my notepad), reworded"),
        5: split("novel", 4, "two notepads at once with books: example 4's 'two at the same "
                             "time' for another device, with example 1's books"),
    },
    "coffee_table": {
        1: split("seen", 1, "the same instruction as training example 1"),
        2: split("seen", 5, "the same instruction as training example 5"),
        3: split("seen", 2, "example 2's party with snacks to share, adding drinks"),
        4: split("novel", 3, "a game of Chinese chess; example 3 is tea and cake for two"),
        5: split("novel", 4, "working on a notepad; example 4 makes space to read a magazine"),
    },
    "dining_table": {
        1: split("seen", 1, "the same instruction as training example 1"),
        2: split("seen", 2, "the same instruction as training example 2"),
        3: split("seen", 3, "the same instruction as training example 3"),
        4: split("novel", 4, "ramen for one diner; example 4 is ramen for two with a "
                             "left-handed diner"),
        5: split("novel", 3, "a parent and a child on one side; example 3 has two adults "
                             "side by side"),
    },
}


def objects(example: dict) -> list[dict]:
    return [{"name": o["name"], "size": o["size"], "pose": o["pose"]} for o in example["objects"]]


def main() -> None:
    train = json.loads((SHARED / "paper_layouts_train.json").read_text())
    dev = json.loads((SHARED / "paper_layouts_dev_test.json").read_text())
    for family, params in DEV_PARAMETERS.items():
        out = FAMILIES / family
        examples = [{"index": ex["index"], "instruction": ex["instruction"],
                     "source": ex.get("source"), "objects": objects(ex)}
                    for ex in train["families"][family]["examples"]]
        cases = [{"index": ex["index"], "instruction": ex["instruction"],
                  "source": ex.get("source"), "parameters": params[ex["index"]],
                  "split": SPLITS[family][ex["index"]], "objects": objects(ex)}
                 for ex in dev["families"][family]["examples"]]
        note = "The SetItUp authors' hand-placed layouts; regenerate with " \
               "scripts/import_paper_data.py."
        (out / "examples.json").write_text(json.dumps({"note": note, "examples": examples},
                                                      indent=1) + "\n")
        (out / "dev.json").write_text(json.dumps({"note": note, "cases": cases}, indent=1)
                                      + "\n")
        print(f"{family}: {len(examples)} examples, {len(cases)} dev cases -> {out}")


if __name__ == "__main__":
    main()
