"""kinds9: 32 one-wish requests (G1-G32) in nine kinds of place language, each
on one family's default objects, each ONE plain wish that differs from where
the family's default layout puts things (``TIES``: the default tie it fights).

R: (id, family, instruction, objects); KINDS: id -> kind (1-9); KIND_NAMES:
kind -> what it is; TIES: id -> (tie kind, what the default does);
WARN_ABOUT: id -> lower-case words quoted verbatim from the instruction, which
a warning about the judged part would quote or name; TURNED: id -> objects the
request may leave off the square (none: every turn asked for is a quarter
turn); FAMILIES, TIE_KINDS: as family_defaults.py.

Written by an outside helper kept away from the planner (see README.md)."""
import os
import sys


def _shared_dir():
    """The folder of the shared helpers: beside this folder, else
    $SETITUP_REQUESTS, else /work/main/benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds9: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DINING_TWO, DRESSING,  # noqa: E402,F401
                             FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "a bound on distance to another object, to the speaker or to an edge, "
       "in a rough or body measure",
    2: "a named group moved to a place: every member ends up there",
    3: "separate things gathered into one pile at a place",
    4: "a possessive side of another object: beside it on that side, level "
       "with it",
    5: "a line run front to back, or along a given edge, in a stated order",
    6: "a keep-out zone: a strip, half or line kept free (of all but some "
       "named things)",
    7: "the wish said as a conditional or hypothetical",
    8: "a thing taken off what it sits on by default and put beside it",
    9: "a pile or a flat thing given a quarter turn / its long side a stated "
       "way",
}

R = [
    # ---------------------------------------------------------------- kind 1
    ("G1", "dining",
     "glass within a palm of my plate pls, sick of reachin over the knife n "
     "spoon for it",
     DINING_ONE),
    ("G2", "study",
     "I keep clipping the keyboard with my hand every time I grab the mouse. "
     "Could the mouse sit at least a hand's width away from the keyboard?",
     STUDY),
    ("G3", "study",
     "Would it be possible to leave about a hand's breadth between the "
     "monitor and the back edge of the desk? The cables need somewhere to "
     "hang.",
     STUDY),
    ("G4", "dressing",
     "Please leave about two finger of space between lipstick and the "
     "palette, they are always touching and powder is going on the lipstick.",
     DRESSING),
    ("G5", "dressing",
     "The little perfume is the one I use every single morning, so I'd love "
     "it no more than a foot from where I sit.",
     DRESSING),
    # ---------------------------------------------------------------- kind 2
    ("G6", "dining",
     "Could my whole place setting go down the left end of the table, "
     "please? The lot. The sun comes in right across the middle at "
     "lunchtime.",
     DINING_ONE),
    ("G7", "dining",
     "we're doing help-yourself tonight so can u put all the cutlery in the "
     "middle of the table, every knife fork and spoon",
     DINING_TWO),
    ("G8", "coffee",
     "Kindly shift the tray along with all the things kept on it to the back "
     "right corner of the coffee table.",
     COFFEE),
    ("G9", "dressing",
     "Reckon you could shove all my skincare down the right end, mate? "
     "Easier to grab on my way out the door.",
     DRESSING),
    # ---------------------------------------------------------------- kind 3
    ("G10", "dining",
     "Nobody's eating for a while yet, so just pile both plates up together "
     "at the left end for now - we'll lay them out later.",
     DINING_TWO),
    ("G11", "coffee",
     "keys n remote in one pile in the front left corner thx",
     COFFEE),
    ("G12", "dressing",
     "Could you pop the palette on top of the jewellery box, so the two make "
     "one stack in the front left corner where the box lives?",
     DRESSING),
    # ---------------------------------------------------------------- kind 4
    ("G13", "study",
     "can the mug go on the lamp's right, same distance back as the lamp?",
     STUDY),
    ("G14", "coffee",
     "Would you mind putting the keys on the magazines' right-hand side, "
     "level with the pile? That's where I look for them.",
     COFFEE),
    ("G15", "dining",
     "I'm a leftie, so could the knife go to the fork's left, right "
     "alongside it?",
     DINING_ONE),
    # ---------------------------------------------------------------- kind 5
    ("G16", "dining",
     "knife spoon n glass one behind the other going away from me, not side "
     "by side. knife closest",
     DINING_ONE),
    ("G17", "study",
     "I'd like the mouse, the mug and the lamp lined up along the right-hand "
     "edge of the desk: mouse nearest me, then the mug, then the lamp.",
     STUDY),
    ("G18", "coffee",
     "The vase and the two candles, could they make a line running from the "
     "front to the back of the table instead of across it? Any order is "
     "fine.",
     COFFEE),
    ("G19", "dressing",
     "I am wanting my three skincare bottles standing in a line from front to "
     "back, each one behind the one before, the serum nearest me, then "
     "cleanser, then moisturiser.",
     DRESSING),
    # ---------------------------------------------------------------- kind 6
    ("G20", "dining",
     "Keep the right half of the table clear please, I'll have my laptop "
     "open there while I eat.",
     DINING_ONE),
    ("G21", "study",
     "nothing on the back half of the desk except the monitor pls, i pin "
     "notes to the wall back there",
     STUDY),
    ("G22", "coffee",
     "Our dog's bed is right by the left end of the coffee table and his "
     "tail sweeps everything off, so could the left third of the table be "
     "kept completely empty?",
     COFFEE),
    ("G23", "dressing",
     "There's a crack running front to back right down the middle of my "
     "dressing table and things wobble on it. Could everything be kept off "
     "that crack?",
     DRESSING),
    # ---------------------------------------------------------------- kind 7
    ("G24", "study",
     "If the laptop sat to the left of the monitor rather than in front of "
     "it, I could look at both screens without bobbing my head up and down.",
     STUDY),
    ("G25", "coffee",
     "It'd be great if both candles were at the back, well out of the way of "
     "the kids' elbows.",
     COFFEE),
    ("G26", "dressing",
     "I wish the watch lived right in front of the mirror, then I'd never "
     "forget to put it on.",
     DRESSING),
    # ---------------------------------------------------------------- kind 8
    ("G27", "dining",
     "take the fork off the napkin n put it just left of the napkin",
     DINING_ONE),
    ("G28", "coffee",
     "Could the keys come off the tray and sit just to the left of it "
     "instead? I keep tipping the tray when I grab them.",
     COFFEE),
    ("G29", "coffee",
     "Please take one magazine off the pile and lay it on the pile's right, "
     "next to it. The other ones stay stacked.",
     COFFEE),
    # ---------------------------------------------------------------- kind 9
    ("G30", "study",
     "Could the laptop be given a quarter turn, so its long side runs front "
     "to back? My flatmate sits on my left and we share it.",
     STUDY),
    ("G31", "coffee",
     "turn the magazine pile a quarter turn so the long side of the mags "
     "goes left to right, keep em in the one pile",
     COFFEE),
    ("G32", "dressing",
     "Can you turn the palette sideways, so its long side goes from front to "
     "back?",
     DRESSING),
]

KINDS = {**{f"G{i}": 1 for i in range(1, 6)},
         **{f"G{i}": 2 for i in range(6, 10)},
         **{f"G{i}": 3 for i in range(10, 13)},
         **{f"G{i}": 4 for i in range(13, 16)},
         **{f"G{i}": 5 for i in range(16, 20)},
         **{f"G{i}": 6 for i in range(20, 24)},
         **{f"G{i}": 7 for i in range(24, 27)},
         **{f"G{i}": 8 for i in range(27, 30)},
         **{f"G{i}": 9 for i in range(30, 33)}}

TIES = {
    "G1": ("row", "the glass at the end of the knife-spoon-glass row, well "
                  "right of the plate"),
    "G2": ("beside", "the mouse just right of the keyboard, a finger or two "
                     "from it"),
    "G3": ("edge", "the monitor pushed against the back edge"),
    "G4": ("beside", "the lipstick right of the palette, all but touching it"),
    "G5": ("row", "the small perfume at the start of the perfume row right of "
                  "the mirror, at the back"),
    "G6": ("central", "the plate on the centre column, the setting round it"),
    "G7": ("beside", "each diner's cutlery beside their plate, at their edge"),
    "G8": ("edge", "the tray at the front edge, keys and remote on it"),
    "G9": ("row", "the skincare in a row left of the mirror"),
    "G10": ("aligned", "the plates facing each other across the table"),
    "G11": ("on_top", "the keys and the remote side by side on the tray"),
    "G12": ("aligned", "the palette at the front middle, under the mirror"),
    "G13": ("edge", "the mug at the right edge, mid-depth"),
    "G14": ("on_top", "the keys on the tray at the front"),
    "G15": ("beside", "the knife right of the plate"),
    "G16": ("row", "knife, spoon, glass in a row left to right"),
    "G17": ("beside", "the mouse right of the keyboard, the lamp just in "
                      "front of the monitor"),
    "G18": ("row", "candle, vase, candle in a row across the middle"),
    "G19": ("row", "the skincare in a row left to right"),
    "G20": ("central", "the plate on the centre column, the knife, spoon and "
                       "glass right of it"),
    "G21": ("aligned", "the laptop in the middle in front of the monitor, the "
                       "lamp back right"),
    "G22": ("edge", "the magazines stacked at the back left"),
    "G23": ("central", "the mirror at the back middle, the palette at the "
                       "front middle"),
    "G24": ("aligned", "the laptop in front of the monitor, on one column"),
    "G25": ("row", "candle, vase, candle in a row across the middle"),
    "G26": ("beside", "the watch beside the jewellery box at the front left"),
    "G27": ("on_top", "the fork on the napkin"),
    "G28": ("on_top", "the keys on the tray"),
    "G29": ("on_top", "the four magazines in one stack"),
    "G30": ("aligned", "the laptop square to the table, long side left to "
                       "right"),
    "G31": ("aligned", "the magazine stack square to the table, long side "
                       "front to back"),
    "G32": ("aligned", "the palette square to the table, long side left to "
                       "right"),
}

WARN_ABOUT = {
    "G1": ("glass", "palm"),
    "G2": ("mouse", "hand's width"),
    "G3": ("monitor", "hand's breadth", "back edge"),
    "G4": ("lipstick", "finger", "space"),
    "G5": ("perfume", "foot"),
    "G6": ("place setting", "left end"),
    "G7": ("cutlery", "middle", "knife", "fork", "spoon"),
    "G8": ("tray", "back right corner"),
    "G9": ("skincare", "right end"),
    "G10": ("plates", "pile", "left end"),
    "G11": ("keys", "remote", "pile", "front left corner"),
    "G12": ("palette", "jewellery box", "stack", "front left corner"),
    "G13": ("mug", "lamp's right"),
    "G14": ("keys", "magazines' right"),
    "G15": ("knife", "fork's left"),
    "G16": ("knife", "spoon", "glass", "one behind the other"),
    "G17": ("mouse", "mug", "lamp", "right-hand edge"),
    "G18": ("vase", "candles", "line", "front to the back"),
    "G19": ("serum", "cleanser", "moisturiser", "front to back"),
    "G20": ("right half", "clear"),
    "G21": ("back half", "except the monitor"),
    "G22": ("left third", "empty"),
    "G23": ("crack",),
    "G24": ("laptop", "left of the monitor"),
    "G25": ("candles", "back"),
    "G26": ("watch", "in front of the mirror"),
    "G27": ("fork", "napkin", "left"),
    "G28": ("keys", "tray", "left"),
    "G29": ("magazine", "pile", "right"),
    "G30": ("laptop", "quarter turn", "front to back"),
    "G31": ("magazine", "quarter turn", "left to right", "pile"),
    "G32": ("palette", "sideways", "front to back"),
}

TURNED = {}  # every turn asked for is a quarter turn: nothing may be askew
