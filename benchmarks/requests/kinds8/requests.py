"""kinds8: 32 one-wish requests, four for each of eight kinds of language: someone
other than the speaker sits at an end or a side (their things in front of them), a
margin kept in from every edge, an orientation (a long side's direction, or a turn by
an amount), a group spread one to a corner or one to an end, a clear area of a size
(or free space all round a thing), things picked out by their size among their kind,
things kept within a distance of each other (or almost touching), and one thing put
at a place with another put relative to it.  One request of each kind per family.

Written by an outside helper session kept away from the planner: the author read no
planner code, task-family plugins, rule programs, tests, command line code or docs,
nor any request set under benchmarks/requests/ except kinds6 (the model for this
folder's structure); only kinds6, the shared runner, the shared family defaults,
defaults/check.py (the layout class and faults) and the paper.  It did not run
setitup or git.

Each request uses the family's default objects (dining: the one-diner DINING_ONE or,
where two people sit, the two-diner DINING_TWO) and states ONE plain wish that differs
from the family's default layout.  Ids by kind, each kind once over the families in
the order dining, study, coffee, dressing:

    1  J1-J4    someone else sits at an end or a side, and their things go in
                front of where they sit ("he always takes the head of the table
                at the left-hand end", "my son's gonna sit at the right hand
                end", "Nan always sits in the armchair at the left end", "my
                sister will be sitting at the right side end")
    2  J5-J8    a margin in from every edge, with a reason ("at least 15 cm in
                from every edge", "4 inches or more from evry edge", "a good
                half a foot in from all four sides", "one hand's width away
                from each edge")
    3  J9-J12   an orientation ("sideways so it runs left to right", "about 20
                degrees counterclockwise", "long side going front to back", "a
                quarter turn")
    4  J13-J16  a group spread one to an end or one to a corner ("one at each
                end", "one end ... the other", "a magazine in each corner",
                "every bottle its own corner")
    5  J17-J20  a clear area of a size, or free space all round a thing ("a
                clear square about a foot and a half each way in the middle",
                "40 cm by 30 cm just in front of me", "a patch at least 60 by
                60 cm", "3 fingers of space all round")
    6  J21-J24  things picked out by size among their kind ("whichever piece of
                cutlery is shortest", "the smaller of the two screens", "the
                smaller ones", "the most small bottle from my skincare")
    7  J25-J28  within a distance of each other, or almost touching ("no more
                than two inches", "right up against ..., almost touching", "no
                more than a hand apart", "not more than 3 inches gap")
    8  J29-J32  one thing at a place and another relative to it ("at the left
                end ..., with the glass just behind it", "in the back left
                corner n the mug rite in front of it", "with the vase stood on
                it", "just to the right of it")

    R           [(id, family, instruction, objects), ...]
    KINDS       {id: kind number 1-8}
    KIND_NAMES  {kind number: short name}
    TIES        {id: (tie kind, "the default it fights")}
    WARN_ABOUT  {id: (words a warning about this wish would quote, ...)}
    TURNED      {id: (objects the wish turns off the square, so not "askew")}
    FAMILIES    {family: short description of its defaults}
    TIE_KINDS   {tie kind: short description}

The geometric meaning of every wish is written, and checked, in checks.py.
"""
import os
import sys


def _shared_dir():
    """The folder of the shared helpers (runner.py, family_defaults.py): the one
    beside this folder (benchmarks/requests/ once kinds8 sits there), else
    $SETITUP_REQUESTS, else the project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds8: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: E402,F401

KIND_NAMES = {
    1: "someone other than the speaker sits at an end or a side, their things "
       "in front of where they sit (takes the head of the table at the "
       "left-hand end, Nan sits in the armchair at the left end)",
    2: "a margin in from every edge, with a reason (at least 15 cm in from "
       "every edge, a good half a foot in from all four sides)",
    3: "an orientation: a long side's direction or a turn by an amount "
       "(sideways so it runs left to right, about 20 degrees "
       "counterclockwise, a quarter turn)",
    4: "a group spread one to an end or one to a corner (one at each end, a "
       "magazine in each corner, every bottle its own corner)",
    5: "a clear area of a stated size, or free space all round a thing (a "
       "clear square about a foot and a half each way, 3 fingers of space "
       "all round)",
    6: "things picked out by their size among their kind (whichever piece "
       "of cutlery is shortest, the smaller of the two screens)",
    7: "things within a stated distance of each other, or almost touching "
       "(no more than two inches from the plate, no more than a hand apart)",
    8: "one thing put at a place and another put relative to it (at the left "
       "end, with the glass just behind it; the vase stood on it)",
}

R = [
    # ------------------- 1: someone else sits at an end or a side
    ("J1", "dining",
     "My father-in-law is coming for tea, and he always takes the head of "
     "the table at the left-hand end. Could his place be laid in front of "
     "him there?",
     DINING_TWO),
    ("J2", "study",
     "my son's gonna sit at the right hand end of the desk doing homework "
     "on the laptop so can the laptop go in front of him",
     STUDY),
    ("J3", "coffee",
     "Nan always sits in the armchair at the left end of the coffee table, "
     "and she's the one who drives the telly - pop the remote in front of "
     "her, ta.",
     COFFEE),
    ("J4", "dressing",
     "My sister will be sitting at the right side end of the dressing table "
     "only, so kindly keep her jewellery box and watch in front of her.",
     DRESSING),
    # ------------------------------ 2: a margin in from every edge
    ("J5", "dining",
     "Just me for supper. Our cat leaps onto the table and bats things off "
     "the edge, so could the glass be kept at least 15 cm in from every "
     "edge?",
     DINING_ONE),
    ("J6", "study",
     "mug needs to be 4 inches or more from evry edge of the desk, i keep "
     "elbowing it off lol",
     STUDY),
    ("J7", "coffee",
     "Would it be possible to keep the tray a good half a foot in from all "
     "four sides of the table? The toddler's cruising round it and grabs "
     "anything near the edge.",
     COFFEE),
    ("J8", "dressing",
     "The mirror is wobbling on its stand, so please keep it one hand's "
     "width away from each edge of the table, all around, so it cannot "
     "fall down.",
     DRESSING),
    # ------------------------------------------- 3: an orientation
    ("J9", "dining",
     "table for 1 pls. can u lay the knife sideways so it runs left to "
     "right, parallel w the edge? pointing at me is weird",
     DINING_ONE),
    ("J10", "study",
     "Could you rotate the keyboard about 20 degrees counterclockwise? My "
     "wrists are a lot happier when it's angled like that.",
     STUDY),
    ("J11", "coffee",
     "reckon the tray would fit better running lengthways out from the "
     "couch, long side going front to back. can you swing it round?",
     COFFEE),
    ("J12", "dressing",
     "Could the hairbrush be given a quarter turn? The way it lies now the "
     "handle sticks out towards me and I keep catching my sleeve on it.",
     DRESSING),
    # --------------------- 4: one to an end, one to a corner
    ("J13", "dining",
     "Dinner for two, but we like a bit of elbow room - could the plates go "
     "one at each end of the table?",
     DINING_TWO),
    ("J14", "study",
     "lamp at one end of the desk and the mug at the other pls, dont mind "
     "which way round",
     STUDY),
    ("J15", "coffee",
     "When the gang's round everyone wants something to flick through, so "
     "could you put a magazine in each corner of the table?",
     COFFEE),
    ("J16", "dressing",
     "Please to put the three perfume bottles in different corners of the "
     "dressing table, every bottle its own corner, so the smells are not "
     "mixing together.",
     DRESSING),
    # -------------------- 5: a clear area, or space all round a thing
    ("J17", "dining",
     "It's the two of us and I'm bringing the roasting dish straight to the "
     "table, so please leave a clear square about a foot and a half each "
     "way in the middle of the table.",
     DINING_TWO),
    ("J18", "study",
     "Kindly keep one empty space of around 40 cm by 30 cm just in front of "
     "me for writing in my notebook.",
     STUDY),
    ("J19", "coffee",
     "We're starting a jigsaw tonight, so could you clear a patch at least "
     "60 by 60 cm somewhere on the coffee table? Anywhere's fine.",
     COFFEE),
    ("J20", "dressing",
     "give the palette 3 fingers of space all round, nothing closer, powder "
     "goes everywhere otherwise",
     DRESSING),
    # ---------------------------- 6: picked out by size among their kind
    ("J21", "dining",
     "Just me tonight. Could whichever piece of cutlery is shortest go "
     "above the plate? That's how my nan always laid it.",
     DINING_ONE),
    ("J22", "study",
     "the smaller of the two screens should go on the left half of the desk",
     STUDY),
    ("J23", "coffee",
     "The middle's looking a bit crowded. Out of the vase and the two "
     "candles, can the smaller ones go down the left end?",
     COFFEE),
    ("J24", "dressing",
     "The most small bottle from my skincare, please bring it to the front "
     "of the table, near to me.",
     DRESSING),
    # ------------------ 7: within a distance, or almost touching
    ("J25", "dining",
     "Setting for one. I'd like the glass no more than two inches from the "
     "plate - I'm always reaching too far for it.",
     DINING_ONE),
    ("J26", "study",
     "Could the mug sit right up against the laptop, almost touching? Saves "
     "me stretching across.",
     STUDY),
    ("J27", "coffee",
     "can the two candles sit together, no more than a hand apart? looks a "
     "bit daggy having them split either side of the vase",
     COFFEE),
    ("J28", "dressing",
     "Both the brushes I am wanting together, not more than 3 inches gap "
     "between them.",
     DRESSING),
    # --------------- 8: one thing at a place, another relative to it
    ("J29", "dining",
     "Could my plate go down at the left end of the table, with the glass "
     "just behind it, please?",
     DINING_ONE),
    ("J30", "study",
     "lamp in the back left corner n the mug rite in front of it thx",
     STUDY),
    ("J31", "coffee",
     "Could the tray live in the back left-hand corner, with the vase stood "
     "on it? Frees up the middle for board games.",
     COFFEE),
    ("J32", "dressing",
     "Put the palette in the front left corner and the lipstick just to the "
     "right of it, please.",
     DRESSING),
]

KINDS = {f"J{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "J1": ("aligned", "the second diner sits across at the back, the plates "
                      "facing each other on the centre column"),
    "J2": ("central", "the laptop is in the middle, on the centre column"),
    "J3": ("on_top", "the remote lies on the tray at the front middle"),
    "J4": ("edge", "the jewellery box sits at the front left, the watch "
                   "beside it"),
    "J5": ("row", "the glass ends the knife-spoon-glass row, about 8 cm from "
                  "the front edge"),
    "J6": ("edge", "the mug sits at the right edge"),
    "J7": ("edge", "the tray sits at the front edge, in the middle"),
    "J8": ("edge", "the mirror stands at the back edge, in the middle"),
    "J9": ("row", "the knife lies in the row right of the plate, pointing "
                  "away from the diner"),
    "J10": ("aligned", "the keyboard lies square on the centre column"),
    "J11": ("edge", "the tray lies along the front edge, long side left to "
                    "right"),
    "J12": ("edge", "the hairbrush lies at the front right, front to back"),
    "J13": ("aligned", "the plates face each other on the centre column"),
    "J14": ("edge", "the lamp stands at the back right and the mug at the "
                    "right edge: both on the right"),
    "J15": ("on_top", "the magazines are stacked at the back left"),
    "J16": ("row", "the perfumes stand sorted in a row right of the mirror"),
    "J17": ("aligned", "the two settings face each other across the middle, "
                       "about 35 cm apart"),
    "J18": ("central", "the keyboard lies at the front middle, the laptop "
                       "behind it"),
    "J19": ("row", "candle, vase, candle in a row across the middle, the "
                   "tray at the front"),
    "J20": ("beside", "the lipstick and the brush lie right beside the "
                      "palette"),
    "J21": ("row", "the spoon is in the knife-spoon-glass row right of the "
                   "plate"),
    "J22": ("aligned", "the laptop is on the centre column in front of the "
                       "monitor"),
    "J23": ("row", "the candles flank the vase in a row across the middle"),
    "J24": ("row", "the serum ends the skincare row at the back left"),
    "J25": ("row", "the glass ends the row right of the plate, about 19 cm "
                   "from it"),
    "J26": ("edge", "the mug sits at the right edge, away from the laptop"),
    "J27": ("row", "the candles stand either side of the vase"),
    "J28": ("beside", "the makeup brush lies beside the palette, the "
                      "hairbrush at the front right"),
    "J29": ("central", "the plate is on the centre column, the glass at the "
                       "front right of the row"),
    "J30": ("edge", "the lamp stands at the back right, the mug at the "
                    "right edge"),
    "J31": ("edge", "the tray sits at the front edge, the vase in the "
                    "centre, the magazines in the back left corner"),
    "J32": ("aligned", "the palette sits at the front middle under the "
                       "mirror, the jewellery box in the front left corner"),
}

WARN_ABOUT = {
    "J1": ("head of the table", "left-hand end", "in front of him"),
    "J2": ("right hand end", "in front of him"),
    "J3": ("left end of the coffee table", "in front of her"),
    "J4": ("right side end", "in front of her"),
    "J5": ("15 cm", "every edge"),
    "J6": ("4 inches", "evry edge"),
    "J7": ("half a foot", "all four sides"),
    "J8": ("hand's width", "each edge"),
    "J9": ("sideways", "left to right"),
    "J10": ("20 degrees", "counterclockwise"),
    "J11": ("long side", "front to back"),
    "J12": ("quarter turn",),
    "J13": ("one at each end",),
    "J14": ("one end of the desk", "at the other"),
    "J15": ("each corner",),
    "J16": ("different corners", "its own corner"),
    "J17": ("foot and a half", "in the middle"),
    "J18": ("40 cm by 30 cm", "in front of me"),
    "J19": ("60 by 60 cm",),
    "J20": ("3 fingers", "space all round"),
    "J21": ("shortest", "above the plate"),
    "J22": ("smaller of the two screens", "left half"),
    "J23": ("smaller ones", "left end"),
    "J24": ("most small", "near to me"),
    "J25": ("two inches",),
    "J26": ("almost touching", "right up against"),
    "J27": ("a hand apart",),
    "J28": ("3 inches",),
    "J29": ("left end of the table", "just behind it"),
    "J30": ("back left corner", "rite in front of it"),
    "J31": ("back left-hand corner", "vase stood on it"),
    "J32": ("front left corner", "just to the right of it"),
}

# Objects a wish turns off the square on purpose: check.py does not count them
# as askew for that request (every other object still must be square).
TURNED = {
    "J10": ("keyboard",),
}
