"""kinds7: 32 one-wish requests, four for each of eight kinds of language:
another person seated at an end or side of the table, a thing kept away from
every edge, an angle or orientation, a group spread one to each corner or end,
the size of a clear area or of the room round a thing, things referred to by
their size among others of their kind, a maximum distance between things, and
one thing placed at a place with another placed relative to it.  One request
of each kind per family.

Written by an outside helper session kept away from the planner, BEFORE the
mechanisms that will read these kinds of language were built: the author read
no planner code, task-family plugins, rule programs, tests, command line code
or docs, nor any request set under benchmarks/requests/ except kinds6 (the
model for this folder's structure); only kinds6, the shared runner, the shared
family defaults, defaults/check.py (the layout class and faults) and the
paper.  It did not run setitup or git.  Each request was written before its
check.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE plain wish that differs
from the family's default layout.  Ids by kind, each kind once over the
families in the order dining, study, coffee, dressing:

    1  K1-K4    another person (not the speaker) seated at an end or side
                ("my dad ... always sits at the right-hand end of the table",
                "she is sitting at the left end of it", "sits on the floor on
                the far side", "uses the right end of the dressing table");
                that person's things at that end/side, in front of them
    2  K5-K8    a thing kept away from EVERY edge by a stated margin ("a foot
                in from every edge", "all four edges ... 10 cm in", "15cm
                from every edge", "3 inches from any edge"); its whole
                footprint at least that far from all four edges
    3  K9-K12   an angle or orientation ("lie crossways, parallel to my
                edge", "rotate the laptop by ninety degree", "turn the tray
                lengthways", "turned a quarter turn so it runs left to
                right"); the long axis along the direction said, nothing else
                askew
    4  K13-K16  a group spread one to each corner or end ("one plate at
                either end", "in the two back corners", "one in each
                corner", "at opposite ends"); each member in a different one
    5  K17-K20  the size of a clear area or of the room round a thing
                ("nothing closer than about 10 cm", "at least 50cm across
                and 30cm deep", "a strip along the front edge ... 60 cm long
                and 20 cm deep", "nothing within 5 centimetres of it"); the
                area / ring empty at that size
    6  K21-K24  things referred to by size among their kind ("the two longer
                bits of cutlery", "the wider of the two screens", "the
                smaller of the two things on the tray", "the two smaller
                perfumes"); resolved from the default sizes, the wish checked
                on them
    7  K25-K28  a maximum distance ("no more than a hand's breadth", "5cm
                between them max", "nearly touching, but not quite", "within
                10 cm of each other"); the footprint gap at most that, no
                overlap
    8  K29-K32  one thing at a place and another relative to it ("the plate
                in the middle ... and the glass just behind it", "lamp in
                the back left corner and the mug right in front of it");
                both parts checked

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
    beside this folder (benchmarks/requests/ once kinds7 sits there), else this
    folder, else $SETITUP_REQUESTS, else the project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), here,
              os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds7: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: E402,F401

KIND_NAMES = {
    1: "another person seated at an end or side of the table, their things "
       "in front of them (my dad always sits at the right-hand end)",
    2: "a thing kept away from every edge by a stated margin (a foot in from "
       "every edge, 15cm from every edge)",
    3: "an angle or orientation (lie crossways, rotate by ninety degree, "
       "turn the tray lengthways, a quarter turn)",
    4: "a group spread one to each corner or each end (one plate at either "
       "end, one in each corner)",
    5: "the size of a clear area or of the room round a thing (nothing "
       "closer than about 10 cm, at least 50cm across and 30cm deep)",
    6: "things referred to by their size among their kind (the two longer "
       "bits of cutlery, the wider of the two screens)",
    7: "a maximum distance between things (no more than a hand's breadth, "
       "5cm between them max, nearly touching)",
    8: "one thing at a place and another placed relative to it (the plate in "
       "the middle and the glass just behind it)",
}

R = [
    # ------------------------------ 1: another person seated at an end/side
    ("K1", "dining",
     "Dinner for me and my dad tonight. He always sits at the right-hand "
     "end of the table, so his place wants laying down there, in front of "
     "his chair.",
     DINING_TWO),
    ("K2", "study",
     "My flatmate use the desk in the mornings, she is sitting at the left "
     "end of it. Please put the laptop in front of her there.",
     STUDY),
    ("K3", "coffee",
     "my son sits on the floor on the far side of the coffe table to play "
     "his games, remote goes in front of him pls",
     COFFEE),
    ("K4", "dressing",
     "My husband uses the right end of the dressing table when he gets "
     "ready, and the watch and the jewelry box are his - could you put them "
     "right in front of where he sits?",
     DRESSING),
    # ----------------------------------------- 2: away from every edge
    ("K5", "dining",
     "Setting for one. I'll have the baby on my lap and she grabs at "
     "anything near an edge, so please keep the glass at least a foot in "
     "from every edge of the table.",
     DINING_ONE),
    ("K6", "study",
     "Reckon you could keep the mug well away from all four edges of the "
     "desk? The cat does laps of it. 10 cm in, minimum.",
     STUDY),
    ("K7", "coffee",
     "We've a Labrador whose tail clears anything near the edge of the "
     "coffee table. Could the tray sit at least 15cm from every edge, "
     "please?",
     COFFEE),
    ("K8", "dressing",
     "the hairbrush keeps getting knocked onto the floor. can it go at "
     "least 3 inches from any edge of the table?",
     DRESSING),
    # --------------------------------------------- 3: angle / orientation
    ("K9", "dining",
     "Just one place. Could the knife lie crossways, parallel to my edge of "
     "the table, instead of pointing towards me?",
     DINING_ONE),
    ("K10", "study",
     "Please, can you rotate the laptop by ninety degree? I read long "
     "documents on it like a book, so its long side must go from the front "
     "to the back.",
     STUDY),
    ("K11", "coffee",
     "Turn the tray lengthways, would you, so its long side runs away from "
     "the sofa rather than along it.",
     COFFEE),
    ("K12", "dressing",
     "The hairbrush looks daft poking out towards me. Could it be turned a "
     "quarter turn so it runs left to right?",
     DRESSING),
    # ----------------------------------- 4: one to each corner / each end
    ("K13", "dining",
     "There are two of us, and we'd like to eat facing each other down the "
     "length of the table - one plate at either end, please.",
     DINING_TWO),
    ("K14", "study",
     "lamp and mug in the two back corners of the desk, one each corner - "
     "whichever way round",
     STUDY),
    ("K15", "coffee",
     "Could you spread the magazines out, one in each corner of the coffee "
     "table? I like seeing all four covers.",
     COFFEE),
    ("K16", "dressing",
     "If it's no trouble, the two brushes at opposite ends of the dressing "
     "table - one down each end.",
     DRESSING),
    # ---------------------------- 5: the size of a clear area / of room
    ("K17", "dining",
     "I'm a messy eater and like my plate to have room round it - nothing "
     "closer than about 10 cm on any side, please. Just me tonight.",
     DINING_ONE),
    ("K18", "study",
     "i need an empty bit in the centre of the desk for sketching, at least "
     "50cm across and 30cm deep, nothing in it",
     STUDY),
    ("K19", "coffee",
     "I put my feet up on the front of the coffee table, so could you keep "
     "a strip along the front edge clear - about 60 cm long and 20 cm deep?",
     COFFEE),
    ("K20", "dressing",
     "Please give the palette some breathing room: I would like nothing "
     "within 5 centimetres of it, because I open it wide.",
     DRESSING),
    # ------------------------------- 6: things referred to by their size
    ("K21", "dining",
     "table for 1. the two longer bits of cutlery both on the right of the "
     "plate pls",
     DINING_ONE),
    ("K22", "study",
     "Could the wider of the two screens go over to the right half of the "
     "desk?",
     STUDY),
    ("K23", "coffee",
     "Take whichever's the smaller of the two things on the tray off it and "
     "put it at the right end of the table, ta.",
     COFFEE),
    ("K24", "dressing",
     "Is it possible that the two smaller perfumes go on the left side of "
     "the mirror?",
     DRESSING),
    # -------------------------------------------- 7: a maximum distance
    ("K25", "dining",
     "Dinner for one. Glass no more than a hand's breadth from the plate "
     "please, I don't want to reach for it.",
     DINING_ONE),
    ("K26", "study",
     "put the mug right by the lamp, 5cm between them max, so i can find it "
     "when the lights are off",
     STUDY),
    ("K27", "coffee",
     "Could the two candles be close together - nearly touching, but not "
     "quite?",
     COFFEE),
    ("K28", "dressing",
     "I use the moisturiser and the serum together, so please keep them "
     "within 10 cm of each other.",
     DRESSING),
    # ------------------------ 8: a place, and another thing relative to it
    ("K29", "dining",
     "Could you put the plate in the middle of the table, and the glass "
     "just behind it? It's only me.",
     DINING_ONE),
    ("K30", "study",
     "lamp in the back left corner and the mug right in front of it, thanks",
     STUDY),
    ("K31", "coffee",
     "Vase in the front left corner, please, with both candles to the right "
     "of it.",
     COFFEE),
    ("K32", "dressing",
     "Could the jewellery box live in the back right corner, with the watch "
     "sitting on top of it?",
     DRESSING),
]

KINDS = {f"K{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "K1": ("aligned", "the second diner sits across at the back, the plates "
                      "facing each other on the centre column"),
    "K2": ("central", "the laptop is in the middle of the desk, on the "
                      "centre column"),
    "K3": ("on_top", "the remote lies on the tray at the front middle"),
    "K4": ("edge", "the jewellery box is at the front left with the watch "
                   "beside it"),
    "K5": ("beside", "the glass ends the row right of the plate, near the "
                     "front edge"),
    "K6": ("edge", "the mug sits at the right edge, mid-depth"),
    "K7": ("edge", "the tray sits at the front edge, in the middle"),
    "K8": ("edge", "the hairbrush is at the front right, by the front "
                   "edge"),
    "K9": ("aligned", "the knife lies beside the plate, pointing at the "
                      "diner like the fork and spoon"),
    "K10": ("aligned", "the laptop lies square on the centre column, "
                       "between the monitor and the keyboard"),
    "K11": ("edge", "the tray lies along the front edge"),
    "K12": ("edge", "the hairbrush lies front to back at the front right"),
    "K13": ("aligned", "the plates face each other across the table's "
                       "depth, on the centre column"),
    "K14": ("edge", "the lamp stands back right in front of the monitor, "
                    "the mug at the right edge"),
    "K15": ("on_top", "the magazines are stacked at the back left"),
    "K16": ("row", "the makeup brush lies in the palette-lipstick-brush "
                   "row at the front middle"),
    "K17": ("beside", "the fork on its napkin and the knife lie close "
                      "either side of the plate"),
    "K18": ("central", "the laptop is in the middle of the desk"),
    "K19": ("edge", "the tray sits at the front edge, in the middle"),
    "K20": ("row", "the lipstick lies right by the palette in the "
                   "palette-lipstick-brush row"),
    "K21": ("beside", "the fork lies left of the plate, on the napkin"),
    "K22": ("aligned", "the monitor is at the back middle, on the centre "
                       "column"),
    "K23": ("on_top", "the keys lie on the tray"),
    "K24": ("row", "the perfumes stand sorted right of the mirror"),
    "K25": ("row", "the glass ends the knife-spoon-glass row, well right "
                   "of the plate"),
    "K26": ("edge", "the mug sits at the right edge, away from the lamp"),
    "K27": ("row", "candle, vase, candle in a row across the middle"),
    "K28": ("row", "the cleanser stands between the moisturiser and the "
                   "serum in the skincare row"),
    "K29": ("edge", "the plate sits at the diner's front edge, the glass "
                    "at the front right"),
    "K30": ("edge", "the lamp stands back right in front of the monitor, "
                    "the mug at the right edge"),
    "K31": ("central", "the vase stands in the centre between the candles"),
    "K32": ("edge", "the jewellery box sits at the front left with the "
                    "watch beside it"),
}

WARN_ABOUT = {
    "K1": ("right-hand end", "in front of his chair"),
    "K2": ("left end", "in front of her"),
    "K3": ("far side", "in front of him"),
    "K4": ("right end of the dressing table", "in front of where he sits"),
    "K5": ("a foot in from every edge",),
    "K6": ("all four edges", "10 cm in"),
    "K7": ("15cm from every edge",),
    "K8": ("3 inches from any edge",),
    "K9": ("crossways", "parallel to my edge"),
    "K10": ("ninety degree", "front to the back"),
    "K11": ("lengthways", "runs away from the sofa"),
    "K12": ("quarter turn", "left to right"),
    "K13": ("either end", "down the length"),
    "K14": ("back corners", "one each corner"),
    "K15": ("each corner",),
    "K16": ("opposite ends", "each end"),
    "K17": ("room round it", "10 cm"),
    "K18": ("50cm across", "centre of the desk"),
    "K19": ("60 cm long", "along the front edge"),
    "K20": ("breathing room", "5 centimetres"),
    "K21": ("two longer bits of cutlery",),
    "K22": ("wider of the two screens", "right half"),
    "K23": ("smaller of the two things on the tray", "right end"),
    "K24": ("two smaller perfumes", "left side of the mirror"),
    "K25": ("no more than a hand's breadth",),
    "K26": ("5cm between them max",),
    "K27": ("nearly touching", "close together"),
    "K28": ("within 10 cm of each other",),
    "K29": ("middle of the table", "just behind it"),
    "K30": ("back left corner", "right in front of it"),
    "K31": ("front left corner", "to the right of it"),
    "K32": ("back right corner", "on top of it"),
}
