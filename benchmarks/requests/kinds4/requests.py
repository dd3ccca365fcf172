"""kinds4: 32 one-wish requests, four for each of eight kinds of language.

Written by an outside helper session kept away from the planner: the author
read no planner code, task-family plugins, rule programs, tests or CLI, nor
the defaults, kinds, kinds2, heldout2 or heldout3 request sets or their
checks; only kinds3 (as the model of this set's structure), the shared
runner, the shared family defaults, defaults/check.py (for its layout class)
and the paper.  Nobody who builds the planner's handling of these kinds of
language has seen these sentences.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE wish that differs from
where the family's default layout puts things.  Each family gets one request
of each kind (ids by kind, in the order dining, study, coffee, dressing):

    1  W1-W4    a superlative of place among everything on the table ("the
                furthest back of anything", "nothing further left than",
                "the rightmost thing", "closer to the front edge than
                anything else")
    2  W5-W8    a quantifier over a group ("every piece of cutlery", "both
                screens", "all of the magazines", "all my skincare")
    3  W9-W12   two things directly across / in line / one behind the other
                ("directly across the table from one another", "straight
                behind", "one behind the other", "directly in front of")
    4  W13-W16  piles and stacks of flat things ("stack the two plates",
                "stack the keyboard on top of the closed laptop", "two
                little piles", "on top of the jewellery box")
    5  W17-W20  an order along an axis, listed or by size ("from left to
                right ... then ... then", "in order of size, smallest on the
                left", "going left to right: remote, vase, keys", "tiniest
                at the front, biggest at the back")
    6  W21-W24  "instead of" / "rather than" replacing the family's usual
                arrangement with another one
    7  W25-W28  a negated edge or region said as its own clause ("away from
                the front edge", "mustn't go by the right-hand edge",
                "nowhere near an edge", "not in a corner")
    8  W29-W32  between two named objects ("in between the knife and the
                spoon", "in the space between", "in the gap between",
                "between the jewellery box and the palette")

    R           [(id, family, instruction, objects), ...]
    KINDS       {id: kind number 1-8}
    KIND_NAMES  {kind number: short name}
    TIES        {id: (tie kind, "the default it fights")}
    WARN_ABOUT  {id: (words a warning about this wish would quote, ...)}
    FAMILIES    {family: short description of its defaults}
    TIE_KINDS   {tie kind: short description}

The geometric meaning of every wish is written, and checked, in checks.py.
"""
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (runner.py, family_defaults.py): the one
    beside this folder (benchmarks/requests/ once kinds4 sits there), else the
    project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds4: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: E402,F401

KIND_NAMES = {
    1: "a superlative of place among everything on the table (furthest back "
       "of anything, nothing further left than X)",
    2: "a quantifier over a group (every piece of cutlery, both screens, all "
       "of the magazines)",
    3: "two things directly across / in line / one behind the other",
    4: "piles and stacks of flat things (stack the plates, two piles)",
    5: "an order along an axis, listed or by size (left to right: A, B, C; "
       "in order of size)",
    6: "instead of / rather than replacing the usual arrangement",
    7: "a negated edge or region as its own clause (away from the front "
       "edge, not in a corner)",
    8: "between two named objects (in the gap between X and Y)",
}

R = [
    # ------------------------------------- 1: superlative among everything
    ("W1", "dining",
     "Table for one, please. I'd like the glass to be the furthest back of "
     "anything on the table, well out of the way of my elbows.",
     DINING_ONE),
    ("W2", "study",
     "I'm left-handed: nothing on the desk should sit further left than the "
     "mug.",
     STUDY),
    ("W3", "coffee",
     "tidy the coffee table and make the remote the rightmost thing on it, "
     "my armchair is at that end",
     COFFEE),
    ("W4", "dressing",
     "I grab the small perfume on my way out of the door, so could it be "
     "closer to the front edge than anything else on the dressing table?",
     DRESSING),
    # ------------------------------------------ 2: a quantifier over a group
    ("W5", "dining",
     "Setting for one. I'm left-handed, so every piece of cutlery goes to "
     "the left of the plate.",
     DINING_ONE),
    ("W6", "study",
     "Both screens over on the left-hand side of the desk, please - I need "
     "the right half clear for drawing.",
     STUDY),
    ("W7", "coffee",
     "Could you tidy up with all of the magazines at the front of the "
     "table? I can't reach the back from the settee.",
     COFFEE),
    ("W8", "dressing",
     "I'd like all my skincare on the right of the mirror; I do my face "
     "standing on that side.",
     DRESSING),
    # ----------------------------- 3: directly across / in line / one behind
    ("W9", "dining",
     "Dinner for two. Could our glasses be directly across the table from "
     "one another? We like to clink.",
     DINING_TWO),
    ("W10", "study",
     "Mug straight behind the mouse, lined up with it, so I only ever reach "
     "forward for my tea.",
     STUDY),
    ("W11", "coffee",
     "Tidy up, and stand the two candles one behind the other, in a "
     "straight line going back from where I sit.",
     COFFEE),
    ("W12", "dressing",
     "The jewellery box directly in front of the mirror, please, so I can "
     "see my earrings as I put them in.",
     DRESSING),
    # --------------------------------------------------- 4: piles and stacks
    ("W13", "dining",
     "Dinner for two, but stack the two plates on top of each other for "
     "now - I'll dish up from the pan and pass one across.",
     DINING_TWO),
    ("W14", "study",
     "I'm writing by hand today, so stack the keyboard on top of the closed "
     "laptop to free up some room.",
     STUDY),
    ("W15", "coffee",
     "Could you make two little piles of the magazines, two apiece? One "
     "lot is mine and the other is my husband's.",
     COFFEE),
    ("W16", "dressing",
     "Pop the palette on top of the jewellery box, would you? I want the "
     "front clear.",
     DRESSING),
    # ---------------------------------------- 5: an order, listed or by size
    ("W17", "dining",
     "Just me tonight. From left to right I'd like the glass, then the "
     "spoon, then the knife.",
     DINING_ONE),
    ("W18", "study",
     "Could you put the mouse, the mug and the laptop in order of size, "
     "smallest on the left?",
     STUDY),
    ("W19", "coffee",
     "tidy up - going left to right: remote, vase, keys",
     COFFEE),
    ("W20", "dressing",
     "Could the three perfumes stand in a queue going away from me - "
     "tiniest at the front, biggest at the back?",
     DRESSING),
    # ------------------------------------------- 6: instead of / rather than
    ("W21", "dining",
     "Table for one. Rather than the glass out at the end of the row on the "
     "right, I'd like it just behind the plate.",
     DINING_ONE),
    ("W22", "study",
     "Instead of the lamp back by the monitor, put it next to the mug.",
     STUDY),
    ("W23", "coffee",
     "Instead of one big pile, could the magazines be laid out side by side "
     "in a row? I like to see all the covers.",
     COFFEE),
    ("W24", "dressing",
     "Rather than having the lipstick and the makeup brush off to the right "
     "of the palette, lay them both just in front of it, please.",
     DRESSING),
    # ------------------------------------- 7: a negated edge or region
    ("W25", "dining",
     "Table for one. Keep the glass away from the front edge, please; the "
     "toddler grabs at everything along there.",
     DINING_ONE),
    ("W26", "study",
     "The mug mustn't go by the right-hand edge any more. The cat walks "
     "along there.",
     STUDY),
    ("W27", "coffee",
     "Tidy the coffee table. The magazines keep sliding off, so nowhere "
     "near an edge with them, please.",
     COFFEE),
    ("W28", "dressing",
     "Jewellery box: not in a corner, please. The lid catches on the wall "
     "when it's tucked in there.",
     DRESSING),
    # --------------------------------------- 8: between two named objects
    ("W29", "dining",
     "One place setting, with the glass in between the knife and the spoon, "
     "please.",
     DINING_ONE),
    ("W30", "study",
     "Stand the lamp in the space between the laptop and the mug.",
     STUDY),
    ("W31", "coffee",
     "Tidy up and leave the remote in the gap between the tray and the "
     "vase. Cheers.",
     COFFEE),
    ("W32", "dressing",
     "Would you pop the lipstick between the jewellery box and the palette, "
     "please?",
     DRESSING),
]

KINDS = {f"W{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "W1": ("row", "the glass ends the knife-spoon-glass row at my front "
                  "edge; the napkin and the knife reach further back"),
    "W2": ("edge", "the mug sits at the right edge; the monitor and the "
                   "keyboard reach furthest left"),
    "W3": ("on_top", "the remote lies on the tray at the front middle; a "
                     "candle stands further right"),
    "W4": ("row", "the small perfume starts the perfume row at the back, "
                  "right of the mirror"),
    "W5": ("beside", "the knife and the spoon lie right of the plate"),
    "W6": ("aligned", "the monitor and the laptop are on the centre column"),
    "W7": ("edge", "the magazines are stacked at the back left"),
    "W8": ("row", "the skincare stands in a row left of the mirror"),
    "W9": ("aligned", "each glass stands on its diner's right, so the "
                      "mirrored settings put the glasses diagonally apart"),
    "W10": ("beside", "the mouse is right of the keyboard at the front, the "
                      "mug further right at the edge"),
    "W11": ("row", "candle, vase, candle in a row across the middle"),
    "W12": ("edge", "the jewellery box is in the front left corner"),
    "W13": ("aligned", "the two plates face each other across the table"),
    "W14": ("aligned", "laptop in the middle and keyboard at the front, one "
                       "in front of the other on the centre column"),
    "W15": ("on_top", "all four magazines in one stack"),
    "W16": ("central", "the palette lies at the front middle"),
    "W17": ("row", "knife, spoon, glass in a row right of the plate"),
    "W18": ("edge", "the mouse and the mug at the right, the laptop in the "
                    "middle"),
    "W19": ("on_top", "the keys lie left of the remote on the tray, the "
                      "vase between them in x"),
    "W20": ("row", "the perfumes are sorted small to large left to right, "
                   "side by side in the back row"),
    "W21": ("row", "the glass ends the knife-spoon-glass row right of the "
                   "plate"),
    "W22": ("edge", "the lamp stands at the back right, in front of the "
                    "monitor"),
    "W23": ("on_top", "the magazines are in one stack"),
    "W24": ("beside", "the lipstick and the brush lie right of the palette"),
    "W25": ("edge", "the glass stands at the diner's front edge"),
    "W26": ("edge", "the mug sits at the right edge"),
    "W27": ("edge", "the magazines are stacked at the back left, by the back "
                    "edge"),
    "W28": ("edge", "the jewellery box is in the front left corner"),
    "W29": ("row", "knife, spoon, glass in a row, the glass at the end"),
    "W30": ("edge", "the lamp stands at the back right, in front of the "
                    "monitor"),
    "W31": ("on_top", "the remote lies on the tray"),
    "W32": ("beside", "the lipstick lies right of the palette"),
}

WARN_ABOUT = {
    "W1": ("glass to be the furthest back",),
    "W2": ("further left than the mug",),
    "W3": ("remote the rightmost thing",),
    "W4": ("closer to the front edge than anything else",),
    "W5": ("every piece of cutlery goes to the left of the plate",),
    "W6": ("both screens over on the left-hand side",),
    "W7": ("all of the magazines at the front",),
    "W8": ("all my skincare on the right of the mirror",),
    "W9": ("glasses be directly across the table from one another",),
    "W10": ("mug straight behind the mouse",),
    "W11": ("candles one behind the other",),
    "W12": ("jewellery box directly in front of the mirror",),
    "W13": ("stack the two plates",),
    "W14": ("stack the keyboard on top of the closed laptop",),
    "W15": ("two little piles of the magazines",),
    "W16": ("palette on top of the jewellery box",),
    "W17": ("glass, then the spoon, then the knife",),
    "W18": ("mouse, the mug and the laptop in order of size",),
    "W19": ("left to right: remote, vase, keys",),
    "W20": ("perfumes stand in a queue going away from me",),
    "W21": ("rather than the glass out at the end of the row",
            "just behind the plate"),
    "W22": ("instead of the lamp back by the monitor", "next to the mug"),
    "W23": ("magazines be laid out side by side in a row",),
    "W24": ("lipstick and the makeup brush off to the right of the palette",
            "both just in front of it"),
    "W25": ("glass away from the front edge",),
    "W26": ("mug mustn't go by the right-hand edge",),
    "W27": ("nowhere near an edge",),
    "W28": ("not in a corner",),
    "W29": ("glass in between the knife and the spoon",),
    "W30": ("lamp in the space between the laptop and the mug",),
    "W31": ("remote in the gap between the tray and the vase",),
    "W32": ("lipstick between the jewellery box and the palette",),
}
