"""kinds5: 32 one-wish requests, eight for each of four kinds of language that
wrap a plain wish in words that ask for nothing more, or that sharpen or
contrast it: a reason or consequence clause after the wish, a purpose phrase
after the place, a relation sharpened by a comparative, and a positive place
with a contrastive negation.  Two requests of each kind per family.

Written by an outside helper session kept away from the planner: the author
read no planner code, task-family plugins, rule programs, tests or command
line code, nor any request set's requests.py or checks.py except kinds3's
(the model for this folder's structure); only kinds3, the shared runner, the
shared family defaults, defaults/check.py (the layout class) and the paper.
It did not run setitup or git.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE plain wish that differs
from the family's default layout.  Ids by kind, each kind twice over the
families in the order dining, study, coffee, dressing:

    1  V1-V8    a plain wish, then a reason or consequence clause that itself
                asks for nothing ("... otherwise I knock it flying every time
                I reach for the knife", "or else the cat has it over", "or
                we'll be reaching round each other's plates"); only the plain
                wish is checked
    2  V9-V16   a place, then a purpose phrase that asks for nothing more
                ("facing the window", "as a bookend for the perfumes", "within
                easy reach for my morning coffee", "to throw a warm glow on
                the wall"); only the place is checked
    3  V17-V24  a relation plus a comparative that sharpens it ("behind the
                plate, further from me than the glass", "to the left of the
                laptop, and a bit further back than it", "by the vase, nearer
                to me than the vase is"); both parts are checked
    4  V25-V32  a positive place with a contrastive negation on the same pair
                or the same thing ("on the plate, not beside it", "on the
                left of the mirror rather than the right", "on the tray rather
                than behind it"); the positive place holds and the contrasted
                place does not

    R           [(id, family, instruction, objects), ...]
    KINDS       {id: kind number 1-4}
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
    beside this folder (benchmarks/requests/ once kinds5 sits there), else the
    project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds5: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: E402,F401

KIND_NAMES = {
    1: "a plain wish then a reason / consequence clause that asks for "
       "nothing (otherwise ..., or else ..., or I'll ...)",
    2: "a place then a purpose phrase that asks for nothing more (facing the "
       "window, as a bookend, within easy reach for ...)",
    3: "a relation plus a comparative that sharpens it (behind X, further "
       "from me than Y; by X, nearer to me than X)",
    4: "a positive place with a contrastive negation (on X, not beside it; on "
       "the left rather than the right)",
}

R = [
    # ------------------------------- 1: wish + reason / consequence clause
    ("V1", "dining",
     "Table for one, with the glass on the left of the plate, please - "
     "otherwise I knock it flying every time I reach for the knife.",
     DINING_ONE),
    ("V2", "study",
     "Stand the lamp to the right of the monitor; otherwise it hides the "
     "bottom of the screen.",
     STUDY),
    ("V3", "coffee",
     "Could you tidy the coffee table and stand the vase at the right-hand "
     "end? Or the cat has it over when she jumps up.",
     COFFEE),
    ("V4", "dressing",
     "Pop my watch next to the mirror, would you? Otherwise I walk out of "
     "the door without it on my wrist.",
     DRESSING),
    ("V5", "dining",
     "Dinner for two - put both glasses in the middle of the table, or we'll "
     "be reaching round each other's plates all evening for the wine.",
     DINING_TWO),
    ("V6", "study",
     "laptop on the left side of the desk please, or else its fan blows hot "
     "air over my mouse hand",
     STUDY),
    ("V7", "coffee",
     "keys at the left end of the coffee table, or I'm rummaging under the "
     "remote for them on my way out",
     COFFEE),
    ("V8", "dressing",
     "Put the hairbrush at the left end of the dressing table, please; I "
     "keep knocking the perfumes over when I reach for it otherwise.",
     DRESSING),
    # ------------------------------------ 2: place + purpose phrase
    ("V9", "dining",
     "Just me tonight. Lay the napkin to the right of the plate, handy for "
     "wiping my fingers.",
     DINING_ONE),
    ("V10", "study",
     "Could you put the monitor at the left end of the desk, facing the "
     "window?",
     STUDY),
    ("V11", "coffee",
     "Tidy the coffee table, with both candles at the back to throw a warm "
     "glow on the wall.",
     COFFEE),
    ("V12", "dressing",
     "Could the serum sit at the front of the table, as a reminder to "
     "actually use it?",
     DRESSING),
    ("V13", "dining",
     "Table for two, please, and set my glass behind my plate, out of the "
     "way of my elbow.",
     DINING_TWO),
    ("V14", "study",
     "Mug at the front of the desk, please, within easy reach for my morning "
     "coffee.",
     STUDY),
    ("V15", "coffee",
     "Tidy up and keep the magazines at the front, where I can grab one from "
     "the settee.",
     COFFEE),
    ("V16", "dressing",
     "I'd like the jewellery box at the right end, as a bookend for the "
     "perfumes.",
     DRESSING),
    # ------------------------------ 3: relation + sharpening comparative
    ("V17", "dining",
     "Table for one: the spoon behind the plate, further from me than the "
     "glass.",
     DINING_ONE),
    ("V18", "study",
     "Lamp to the left of the laptop, and a bit further back than it, "
     "please.",
     STUDY),
    ("V19", "coffee",
     "Tidy the coffee table and leave the remote by the vase, nearer to me "
     "than the vase is.",
     COFFEE),
    ("V20", "dressing",
     "Could the cleanser go to the right of the mirror, even further out "
     "than the perfumes?",
     DRESSING),
    ("V21", "dining",
     "Dinner for two, with my knife on the left of my plate, further out "
     "than my fork.",
     DINING_TWO),
    ("V22", "study",
     "Mug behind the laptop, please, but nearer to me than the lamp.",
     STUDY),
    ("V23", "coffee",
     "Would you tidy up with the tray behind the vase, sitting further back "
     "than the magazines? Thanks ever so.",
     COFFEE),
    ("V24", "dressing",
     "Makeup brush to the left of the palette, and nearer the front edge "
     "than the palette is.",
     DRESSING),
    # ------------------------------- 4: positive place + contrastive negation
    ("V25", "dining",
     "Table for one - napkin on the plate, not beside it.",
     DINING_ONE),
    ("V26", "study",
     "I'd like the mouse behind the keyboard rather than beside it, if you "
     "don't mind.",
     STUDY),
    ("V27", "coffee",
     "Tidy up, and sit the vase on the tray rather than behind it.",
     COFFEE),
    ("V28", "dressing",
     "Could the perfumes live on the left of the mirror rather than the "
     "right?",
     DRESSING),
    ("V29", "dining",
     "Dinner for two. My fork goes to the right of my plate, not the left.",
     DINING_TWO),
    ("V30", "study",
     "Stick the mug on the laptop's left, not its right.",
     STUDY),
    ("V31", "coffee",
     "Tidy the coffee table and stack the magazines on the right-hand side "
     "rather than the left, cheers.",
     COFFEE),
    ("V32", "dressing",
     "Please put my watch on top of the jewellery box, not beside it.",
     DRESSING),
]

KINDS = {f"V{i}": (i - 1) // 8 + 1 for i in range(1, 33)}

TIES = {
    "V1": ("row", "the glass ends the knife-spoon-glass row right of the "
                  "plate"),
    "V2": ("edge", "the lamp stands at the back right, in front of the "
                   "monitor's right half"),
    "V3": ("central", "the vase is at the table's centre, between the "
                      "candles"),
    "V4": ("beside", "the watch lies beside (right of) the jewellery box at "
                     "the front left"),
    "V5": ("row", "each glass ends its diner's knife-spoon-glass row, at "
                  "that diner's edge"),
    "V6": ("central", "the laptop is on the centre column, in the middle"),
    "V7": ("on_top", "the keys lie on the tray, left of the remote"),
    "V8": ("edge", "the hairbrush is at the front right corner"),
    "V9": ("beside", "the napkin lies left of the plate, under the fork"),
    "V10": ("aligned", "monitor, laptop and keyboard on one centre column"),
    "V11": ("row", "candle, vase, candle in a row across the middle"),
    "V12": ("row", "the serum ends the skincare row left of the mirror, at "
                   "the back"),
    "V13": ("row", "my glass stands at my front edge, ending the row right "
                   "of my plate"),
    "V14": ("edge", "the mug sits at the right edge, mid-depth"),
    "V15": ("edge", "the magazines are stacked at the back left"),
    "V16": ("edge", "the jewellery box sits at the front left corner"),
    "V17": ("row", "the spoon is in the knife-spoon-glass row right of the "
                   "plate"),
    "V18": ("edge", "the lamp stands at the back right, in front of the "
                    "monitor"),
    "V19": ("on_top", "the remote lies on the tray at the front"),
    "V20": ("row", "the cleanser is in the skincare row left of the mirror"),
    "V21": ("beside", "my knife lies right of my plate"),
    "V22": ("edge", "the mug sits at the right edge, right of the laptop"),
    "V23": ("edge", "the tray sits at the front edge, in front of the vase"),
    "V24": ("beside", "the makeup brush lies right of the palette, with the "
                      "lipstick"),
    "V25": ("beside", "the napkin lies left of the plate, under the fork"),
    "V26": ("beside", "the mouse is right of the keyboard"),
    "V27": ("central", "the vase stands at the table's centre, behind the "
                       "tray"),
    "V28": ("row", "the perfumes stand sorted small to large right of the "
                   "mirror"),
    "V29": ("on_top", "my fork lies on my napkin, left of my plate"),
    "V30": ("edge", "the mug sits at the right edge, right of the laptop"),
    "V31": ("edge", "the magazines are stacked at the back left"),
    "V32": ("beside", "the watch lies beside the jewellery box, off it"),
}

WARN_ABOUT = {
    "V1": ("glass on the left of the plate",),
    "V2": ("lamp to the right of the monitor",),
    "V3": ("vase at the right-hand end",),
    "V4": ("watch next to the mirror",),
    "V5": ("both glasses in the middle of the table",),
    "V6": ("laptop on the left side",),
    "V7": ("keys at the left end",),
    "V8": ("hairbrush at the left end",),
    "V9": ("napkin to the right of the plate",),
    "V10": ("monitor at the left end",),
    "V11": ("both candles at the back",),
    "V12": ("serum sit at the front",),
    "V13": ("glass behind my plate",),
    "V14": ("mug at the front",),
    "V15": ("magazines at the front",),
    "V16": ("jewellery box at the right end",),
    "V17": ("spoon behind the plate", "further from me than the glass"),
    "V18": ("lamp to the left of the laptop", "further back than it"),
    "V19": ("remote by the vase", "nearer to me than the vase"),
    "V20": ("cleanser go to the right of the mirror",
            "further out than the perfumes"),
    "V21": ("knife on the left of my plate", "further out than my fork"),
    "V22": ("mug behind the laptop", "nearer to me than the lamp"),
    "V23": ("tray behind the vase", "further back than the magazines"),
    "V24": ("makeup brush to the left of the palette",
            "nearer the front edge than the palette"),
    "V25": ("napkin on the plate",),
    "V26": ("mouse behind the keyboard",),
    "V27": ("vase on the tray",),
    "V28": ("perfumes live on the left of the mirror",),
    "V29": ("fork goes to the right of my plate",),
    "V30": ("mug on the laptop's left",),
    "V31": ("magazines on the right-hand side",),
    "V32": ("watch on top of the jewellery box",),
}
