"""kinds11: 32 one-wish requests (K1-K32) on each family's default objects, in
eight kinds of language (KINDS, in id order kind after kind, four a kind, one
per family in each kind), written by an outside helper kept away from the
planner.  Each wish moves an object away from where the family's recorded
default layout puts it (TIES: the default tie it fights); the words ->
geometry definitions are checks.py's docstring.

R: (id, family, instruction, objects); KINDS: id -> kind (1-8); KIND_NAMES;
TIES: id -> (tie kind, what the default does); WARN_ABOUT: id -> the words a
warning about the check would quote (lower case, verbatim in the text);
TURNED: objects a request turns off the square (none: no request asks for a
turn); FAMILIES, TIE_KINDS as the shared family_defaults.py.
"""
import os
import sys


def _shared_dir():
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds11: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DINING_TWO, DRESSING,  # noqa: E402
                             FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "dropped articles and non-native grammar in the place phrase (in "
       "middle, on other side of plate, at front of table)",
    2: "level with / at the same level as / in line with / their middles "
       "level: the same distance from the front edge",
    3: "an intensifier before a place (straight in front of, bang in the "
       "centre, smack in the middle, right back against)",
    4: "the left / right (hand) side of an object off the centre line: "
       "beside that object, not the table's half",
    5: "adjacency (snug against, hard up against, butted up to, cosied up "
       "next to), with a side where one is named",
    6: "a locative there / over there / that spot pointing back to a place "
       "said earlier in the request",
    7: "a keep-out area with a size (a strip along an edge, a band down the "
       "middle, a corner) left empty",
    8: "a group picked up by a group word (stack, line, row, combo) and then "
       "it / the whole thing with a new place",
}

R = [
    # 1: dropped articles, non-native grammar in the place phrase
    ("K1", "dining",
     "In my country napkin is going on other side of plate, at right hand. "
     "Please make it so.", DINING_ONE),
    ("K2", "study",
     "pls move monitr to right end of desk, window glare on it all "
     "afternoon", STUDY),
    ("K3", "coffee",
     "Kindly keep the vase in front left corner of table only; my nephew "
     "runs his toy cars through the middle.", COFFEE),
    ("K4", "dressing",
     "Cleanser I am using first every morning, so I want it at front of "
     "table, not at back with other bottles.", DRESSING),
    # 2: level with / same level / in line with / middles level
    ("K5", "dining",
     "We're sharing one bottle of red tonight. Could you put our two glasses "
     "level with each other, the same distance from my edge of the table? "
     "Makes pouring so much easier.", DINING_TWO),
    ("K6", "study",
     "I'm rather particular about tidiness. Could the lamp, the mug and the "
     "mouse be arranged so their middles are level? It would look far "
     "neater.", STUDY),
    ("K7", "coffee",
     "Can you set the remote at the same level as the vase instead of on "
     "the tray? I keep fumbling around the keys for it.", COFFEE),
    ("K8", "dressing",
     "Reckon the moisturiser could sit in line with the palette, same "
     "distance back from the front edge? Saves me reaching over everything "
     "at the back, mate.", DRESSING),
    # 3: an intensifier before a place
    ("K9", "dining",
     "Put the serving plate bang in the centre of the table, please, so "
     "everyone can help themselves when the others turn up.", DINING_ONE),
    ("K10", "study",
     "laptop straight in front of me. i hardly touch the keyboard these "
     "days", STUDY),
    ("K11", "coffee",
     "Shove the tray right back against the far edge, would you? We need "
     "room at the front to put our feet up.", COFFEE),
    ("K12", "dressing",
     "If it's no bother, I'd love the jewellery box smack in the middle of "
     "the dressing table. It's the prettiest thing I own.", DRESSING),
    # 4: the left / right (hand) side of an object
    ("K13", "study",
     "Please put the mouse on the left-hand side of the mug. Every time I am "
     "reaching for the mouse my wrist is knocking the mug.", STUDY),
    ("K14", "coffee",
     "Could the vase go on the right-hand side of the magazines? Sat in the "
     "middle like that it hides half the telly.", COFFEE),
    ("K15", "dressing",
     "watch on the left hand side of the hairbrush, so i grab both on my way "
     "out", DRESSING),
    ("K16", "dining",
     "Would it be okay to move the spoon to the right side of the glass? "
     "Squeezed between the knife and the glass, it's awkward to pick up.",
     DINING_ONE),
    # 5: adjacency
    ("K17", "study",
     "Honestly my tea goes cold before I find it. Have the mug snug against "
     "the laptop, on the laptop's right, so it's in reach while I type.",
     STUDY),
    ("K18", "coffee",
     "keys hard up against the left of the tray, not on the tray, they keep "
     "scratching it", COFFEE),
    ("K19", "dressing",
     "Hairbrush is too far from me at the end. Put it butted up to the "
     "palette, at the palette's left.", DRESSING),
    ("K20", "dining",
     "Could my glass be cosied up next to the plate? Out at the end of the "
     "row it feels miles away.", DINING_ONE),
    # 6: there / over there / that spot, pointing back
    ("K21", "study",
     "My bookshelf stands just off the back left corner of the desk and I "
     "can never read the spines in the evening. Could the lamp go there?",
     STUDY),
    ("K22", "coffee",
     "There's an empty spot just in front of where the magazines are "
     "stacked. Both candles can go in that spot, please.", COFFEE),
    ("K23", "dressing",
     "Daylight comes through a window by the table's right end, so I'd like "
     "the palette over there to see the colours properly.", DRESSING),
    ("K24", "dining",
     "The water jug always sits at the table's left end, so put the knife... "
     "no, sorry, the glass. Put the glass there.", DINING_ONE),
    # 7: keep-out areas with a size
    ("K25", "dining",
     "The front edge of the table has just been revarnished and it's still "
     "tacky. Please leave a strip about 15 cm deep along the front with "
     "nothing in it.", DINING_ONE),
    ("K26", "study",
     "theres a crack in the front right corner of the desk, roughly a foot "
     "square. leave it clear, dont want stuff rocking on it", STUDY),
    ("K27", "coffee",
     "We play cards on the coffee table on Fridays. Please keep a band about "
     "40 cm wide running front to back down the middle, and keep everything "
     "off it.", COFFEE),
    ("K28", "dressing",
     "The afternoon sun hits the left end of my table and spoils the creams. "
     "Keep the moisturiser, cleanser and serum out of a strip about 30 cm "
     "wide along the left edge. The other things can stay.", DRESSING),
    # 8: a group word, then it / the whole thing with a new place
    ("K29", "coffee",
     "That magazine stack hogs the back left. Shift the whole thing over to "
     "the table's right end.", COFFEE),
    ("K30", "dressing",
     "The perfume line beside the mirror is a faff to reach. Could you bring "
     "it forward to the front of the table?", DRESSING),
    ("K31", "study",
     "Take the keyboard and mouse combo and slide the whole thing over to "
     "the desk's left end. I'm setting up a drawing tablet on the right.", STUDY),
    ("K32", "dining",
     "im a leftie. that knife and spoon row on the right of my plate, can u "
     "move it over to the left side of the plate", DINING_ONE),
]

KINDS = {f"K{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "K1": ("beside", "the napkin (the fork on it) on the diner's left of the "
                     "plate, x 1.14"),
    "K2": ("central", "the monitor at the back middle, on the centre column, "
                      "x 1.50"),
    "K3": ("central", "the vase in the centre of the table, between the "
                      "candles, (1.53, 1.03)"),
    "K4": ("row", "the cleanser in the skincare row at the back left, y "
                  "1.25"),
    "K5": ("aligned", "the two settings mirrored across the table, the "
                      "glasses at their diners' edges, y 0.25 and 1.77"),
    "K6": ("beside", "the mouse right of the keyboard at the front (y 0.30), "
                     "the mug at the right edge (0.75), the lamp back right "
                     "by the monitor (1.40)"),
    "K7": ("on_top", "the remote on the tray beside the keys, y 0.30; the "
                     "vase at y 1.03"),
    "K8": ("row", "the moisturiser starts the skincare row at the back left, "
                  "y 1.29; the palette at y 0.47"),
    "K9": ("edge", "the plate at the diner's front edge on the centre "
                   "column, y 0.36"),
    "K10": ("aligned", "the laptop in the middle between the monitor and the "
                       "keyboard on one column, the keyboard in front, laptop "
                       "y 0.91"),
    "K11": ("edge", "the tray at the front edge, middle, its back edge at y "
                    "0.61"),
    "K12": ("edge", "the jewellery box in the front left corner with the "
                    "watch beside it, (0.42, 0.32)"),
    "K13": ("beside", "the mouse right of the keyboard at the front, well in "
                      "front of the mug (y 0.30 against 0.75)"),
    "K14": ("central", "the vase in the centre of the table, far right of "
                       "and in front of the magazines"),
    "K15": ("beside", "the watch right of the jewellery box at the front "
                      "left, far from the hairbrush"),
    "K16": ("row", "the spoon between the knife and the glass in the row "
                   "right of the plate, left of the glass"),
    "K17": ("edge", "the mug at the right edge, 0.59 clear of the laptop"),
    "K18": ("on_top", "the keys on the tray beside the remote"),
    "K19": ("edge", "the hairbrush at the front right, 1.03 clear of the "
                    "palette"),
    "K20": ("row", "the glass ends the knife-spoon-glass row, 0.40 clear of "
                   "the plate"),
    "K21": ("beside", "the lamp at the back right, just in front of the "
                      "monitor, (1.96, 1.40)"),
    "K22": ("row", "the candles in the middle row either side of the vase"),
    "K23": ("aligned", "the palette front middle under the mirror, x 1.41"),
    "K24": ("row", "the glass ends the row right of the plate, x 2.15"),
    "K25": ("edge", "the setting at the diner's front edge: every footprint "
                    "starts within 0.25 of it (glass 0.17)"),
    "K26": ("beside", "the mouse right of the keyboard at the front right, "
                      "its footprint 0.11 into the corner square"),
    "K27": ("central", "the tray, the vase and both candles across the "
                       "middle of the table"),
    "K28": ("row", "the skincare row at the back left, the moisturiser 0.23 "
                   "from the left edge"),
    "K29": ("edge", "the four magazines stacked at the back left, x 0.65"),
    "K30": ("row", "the perfumes sorted small to large in a row right of the "
                   "mirror at the back, y 1.29"),
    "K31": ("central", "the keyboard at the front middle with the mouse "
                       "right of it, their box centred at x 1.64"),
    "K32": ("row", "the knife and the spoon in the row right of the plate"),
}

WARN_ABOUT = {
    "K1": ("napkin", "other side of plate"),
    "K2": ("monitr", "right end of desk"),
    "K3": ("vase", "front left corner"),
    "K4": ("cleanser", "at front of table"),
    "K5": ("glasses", "level with each other"),
    "K6": ("lamp", "mug", "mouse", "middles are level"),
    "K7": ("remote", "same level as the vase"),
    "K8": ("moisturiser", "in line with the palette"),
    "K9": ("serving plate", "centre of the table"),
    "K10": ("laptop", "in front of me"),
    "K11": ("tray", "far edge"),
    "K12": ("jewellery box", "middle"),
    "K13": ("mouse", "left-hand side of the mug"),
    "K14": ("vase", "right-hand side of the magazines"),
    "K15": ("watch", "left hand side of the hairbrush"),
    "K16": ("spoon", "right side of the glass"),
    "K17": ("mug", "snug against the laptop"),
    "K18": ("keys", "hard up against the left of the tray"),
    "K19": ("hairbrush", "butted up to the palette"),
    "K20": ("glass", "cosied up next to the plate"),
    "K21": ("lamp", "there", "back left corner"),
    "K22": ("candles", "that spot", "magazines are stacked"),
    "K23": ("palette", "over there", "right end"),
    "K24": ("glass", "there", "left end"),
    "K25": ("15 cm", "strip", "nothing in it"),
    "K26": ("front right corner", "a foot square", "leave it clear"),
    "K27": ("40 cm", "band", "keep everything off it"),
    "K28": ("moisturiser", "cleanser", "serum", "30 cm", "left edge"),
    "K29": ("magazine stack", "whole thing", "right end"),
    "K30": ("perfume line", "bring it forward", "front"),
    "K31": ("keyboard and mouse combo", "whole thing", "left end"),
    "K32": ("knife and spoon row", "left side of the plate"),
}

# Objects a request turns off the square (none: no request asks for a turn).
TURNED = {}
