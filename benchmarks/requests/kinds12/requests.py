"""kinds12: 32 one-wish requests (L1-L32) on each family's default objects, in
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
    raise ImportError("kinds12: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DRESSING,  # noqa: E402
                             FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "touching / against / flush with a table edge, said as a state or a "
       "result clause (so that it touches, its side flush with, right "
       "against), not as a move target",
    2: "a position along an edge or between two edges as a fraction (a "
       "third of the way, a quarter of the way back, halfway, three "
       "quarters along)",
    3: "an offset distance from the table's centre or an object's centre "
       "(cm, inches, a hand's width), in a stated direction",
    4: "an extreme over every other object (nothing further right / "
       "forward / left / back than X)",
    5: "a space next to an object kept clear (in front of, behind, to the "
       "left of it), not a table region",
    6: "a permissive or stay clause (can stay, may remain) for a second "
       "object that keeps its default side while the first moves",
    7: "several objects on one holder (side by side on it, one at each end "
       "of it, all three on it)",
    8: "a minimum distance (at least N apart, N of bare table all round, no "
       "closer than a hand's width), every pair named",
}

R = [
    # 1: touching / against / flush with an edge, as a state or result
    ("L1", "dining",
     "My husband tops up the water from the sideboard on the right, so "
     "could you shift my glass across so that it touches the right-hand "
     "edge of the table? Saves him leaning over my food.", DINING_ONE),
    ("L2", "study",
     "lamp keeps glaring in my eyes where it is. pls shove it over to the "
     "rite, with its right side flush with the desk's edge", STUDY),
    ("L3", "coffee",
     "The dog's tail keeps knocking the magazines as he trots past. Would "
     "you mind sliding the pile along so it sits right against the table's "
     "left edge, tucked in by the wall?", COFFEE),
    ("L4", "dressing",
     "I am doing my makeup sitting on a low stool, so kindly bring the "
     "palette towards me, such that its front side is touching the front "
     "edge of the table.", DRESSING),
    # 2: a fraction along an edge / between two edges
    ("L5", "dining",
     "I've got a bread board and the butter dish to fit in front of me "
     "tonight. Could the plate go further in, roughly a third of the way "
     "from my edge to the far edge, but still lined up with my chair?",
     DINING_ONE),
    ("L6", "study",
     "There's a cork coaster glued down against the left edge of the desk, "
     "about a quarter of the way back from the front. Reckon the mug could "
     "live on it, hard against that edge? Cheers mate.", STUDY),
    ("L7", "coffee",
     "The standard lamp stands just past the far side of the table, over "
     "towards the right, and the flowers look lovely in its light. Could the "
     "vase sit at the back edge, about a third of the way along from the "
     "right end?", COFFEE),
    ("L8", "dressing",
     "moisturiser to the front edge pls, about 3 quarters of the way along "
     "from the left. its the last thing i put on b4 i head out", DRESSING),
    # 3: an offset from a centre
    ("L9", "dining",
     "My little guy sits on my right and swipes at anything in reach. Put "
     "my glass straight behind the plate instead, about 30 cm back from "
     "the middle of my plate.", DINING_ONE),
    ("L10", "study",
     "I'm right-handed and the lamp throws the shadow of my hand across "
     "whatever I'm writing. Please could it sit about 35 cm to the left of "
     "the middle of the desk, still at the back?", STUDY),
    ("L11", "coffee",
     "i sit on the left side of the couch. remote a hands width left of "
     "the middle of the tray, keep it on the tray tho", COFFEE),
    ("L12", "dressing",
     "There's a little magnifying mirror stuck on the left part of my big "
     "mirror and that's where I do my lips. Would you mind putting the "
     "lipstick roughly 8 inches left of the big mirror's middle?", DRESSING),
    # 4: an extreme over every other object
    ("L13", "dining",
     "We're starting with soup tonight, so the spoon belongs on the very "
     "outside. Nothing on the table should sit further right than the "
     "spoon, please.", DINING_ONE),
    ("L14", "study",
     "My shoulder is bad and I cannot stretch forward. Please make the mug "
     "the thing nearest to the front edge, nothing further forward than it.",
     STUDY),
    ("L15", "coffee",
     "We come in through the door on the left and I always grab the keys on "
     "my way out. Could they be the furthest-left thing on the table, with "
     "nothing further left than them?", COFFEE),
    ("L16", "dressing",
     "I only wear the watch at weekends, so do tuck it away at the back. "
     "Nothing on the table should be further back than the watch.",
     DRESSING),
    # 5: a space next to an object kept clear
    ("L17", "dining",
     "Our toddler's high chair goes on my left tonight and she grabs at "
     "everything, so please keep the table to the left of my plate "
     "completely clear, right out to the end.", DINING_ONE),
    ("L18", "study",
     "I sketch under the lamp, so I'd like the desk in front of the lamp "
     "kept empty all the way down to my edge, with nothing at all in that "
     "stretch.", STUDY),
    ("L19", "coffee",
     "every nite i slide the tray back to eat off it in front of the tv, so "
     "keep the table behind the tray empty pls", COFFEE),
    ("L20", "dressing",
     "When I am doing eyeliner I rest my left arm on the table beside the "
     "palette, so please keep the space to the left of the palette free of "
     "things, all the way to the edge.", DRESSING),
    # 6: a permissive / stay clause for a second object
    ("L21", "dining",
     "I broke my right wrist, so for now I cut with my left hand. Move the "
     "knife to the left of my plate please; the spoon can stay where it is, "
     "on the right.", DINING_ONE),
    ("L22", "study",
     "Been training myself to use the mouse left-handed. Put it on the "
     "keyboard's left, would you? The mug can stay over on the right-hand "
     "side, that's fine.", STUDY),
    ("L23", "coffee",
     "The pollen off the lilies keeps dusting the tray. Could the vase go "
     "down to the right-hand end? The candles can stay put, one either side "
     "of the middle.", COFFEE),
    ("L24", "dressing",
     "The hair dryer's hook is on the wall at the left end now, so could "
     "the hairbrush go on the left of the jewellery box? The watch may "
     "remain on the box's right, no need to move it.", DRESSING),
    # 7: several objects on one holder
    ("L25", "dining",
     "In our home we keep the fork and spoon on the plate itself, side by "
     "side, fork on the left and spoon on the right. Kindly arrange like "
     "that only.", DINING_ONE),
    ("L26", "study",
     "The laptop stays shut all week because I only use the big screen, so "
     "its lid is spare space. Could the lamp stand on one end of the laptop "
     "and my mug on the other end?", STUDY),
    ("L27", "coffee",
     "Can you put the vase and both candles on the tray? When the food "
     "comes out I want to lift the whole lot off in one go.", COFFEE),
    ("L28", "dressing",
     "Top of the jewellery box is flat. Watch and lipstick I want both "
     "sitting on it, next to each other, so they are not rolling about on "
     "the table.", DRESSING),
    # 8: a minimum distance
    ("L29", "dining",
     "Last week I sent my wine glass flying with my elbow. Please leave at "
     "least 15 cm of bare table all round the glass, nothing nearer than "
     "that.", DINING_ONE),
    ("L30", "study",
     "after the coffee incident of 2023 the mug stays at least a foot from "
     "the keyboard and a foot from the mouse. both of them pls", STUDY),
    ("L31", "coffee",
     "The heat off the candles wilts the tulips. Is there any chance you "
     "could keep the vase at least 20 cm away from each candle?", COFFEE),
    ("L32", "dressing",
     "When I open the palette the powder flies everywhere. Please keep it "
     "no closer than a hand's width to the lipstick or the makeup brush.",
     DRESSING),
]

KINDS = {f"L{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "L1": ("row", "the glass ends the knife-spoon-glass row right of the "
                  "plate, its right side at x 2.24, 0.76 from the right "
                  "edge"),
    "L2": ("beside", "the lamp at the back right just in front of the "
                     "monitor, its right side at x 2.06, 0.94 from the "
                     "right edge"),
    "L3": ("on_top", "the magazines stacked at the back left, their left "
                     "sides at x 0.38"),
    "L4": ("central", "the palette at the front middle under the mirror, "
                      "its front side at y 0.35"),
    "L5": ("edge", "the plate at the diner's front edge, y 0.36 (a sixth of "
                   "the depth), on the centre column"),
    "L6": ("edge", "the mug at the right edge, x 2.73, y 0.75"),
    "L7": ("central", "the vase in the centre between the candles, (1.53, "
                      "1.03), 0.82 short of the back edge"),
    "L8": ("row", "the moisturiser starts the skincare row at the back "
                  "left, (0.36, 1.29)"),
    "L9": ("row", "the glass ends the row right of the plate, 0.67 right "
                  "of its middle and in front of it"),
    "L10": ("beside", "the lamp back right, 0.46 right of the desk's "
                      "middle"),
    "L11": ("beside", "the remote right of the keys on the tray, 0.12 "
                      "right of the tray's middle"),
    "L12": ("beside", "the lipstick right of the palette, 0.19 right of "
                      "the mirror's middle"),
    "L13": ("row", "the knife, spoon, glass row: the glass outermost, the "
                   "spoon 0.26 short of its right side"),
    "L14": ("edge", "the mug at the right edge, y 0.75; the keyboard and "
                    "the mouse nearer the front edge"),
    "L15": ("on_top", "the keys on the tray at the front middle, x from "
                      "1.31; the magazines further left (x from 0.38)"),
    "L16": ("beside", "the watch beside the jewellery box at the front "
                      "left, y 0.23; the mirror and bottles at the back"),
    "L17": ("beside", "the napkin (the fork on it) on the diner's left of "
                      "the plate, in the stretch left of it"),
    "L18": ("aligned", "the lamp just in front of the monitor on the right, "
                       "the laptop and keyboard on the column in front of "
                       "it"),
    "L19": ("row", "the candle-vase-candle row across the middle, just "
                   "behind the tray"),
    "L20": ("edge", "the jewellery box at the front left corner, in the "
                    "stretch left of the palette"),
    "L21": ("row", "the knife in the row right of the plate with the spoon "
                   "and the glass"),
    "L22": ("beside", "the mouse right of the keyboard"),
    "L23": ("row", "the vase in the middle of the candle-vase-candle row, "
                   "x 1.53"),
    "L24": ("edge", "the hairbrush at the front right, x 2.74, far from the "
                    "jewellery box"),
    "L25": ("on_top", "the fork on the napkin left of the plate, the spoon "
                      "in the row right of it, neither on the plate"),
    "L26": ("beside", "the lamp back right by the monitor and the mug at "
                      "the right edge, neither on the laptop"),
    "L27": ("row", "the vase and the candles in a row in the middle, off "
                   "the tray"),
    "L28": ("beside", "the watch beside the jewellery box, the lipstick by "
                      "the palette, neither on the box"),
    "L29": ("row", "the glass 0.08 from the spoon at the end of the row"),
    "L30": ("edge", "the mug at the right edge, 0.25 from the mouse and "
                    "0.35 from the keyboard"),
    "L31": ("row", "the vase between the candles in the middle row, 0.05 "
                   "and 0.08 from them"),
    "L32": ("beside", "the lipstick and the brush right next to the "
                      "palette, 0.02 and 0.11 from it"),
}

WARN_ABOUT = {
    "L1": ("glass", "touches the right-hand edge"),
    "L2": ("lamp", "right side flush"),
    "L3": ("magazines", "pile", "left edge"),
    "L4": ("palette", "touching the front edge"),
    "L5": ("plate", "a third of the way", "lined up with my chair"),
    "L6": ("mug", "left edge", "a quarter of the way back"),
    "L7": ("vase", "back edge", "a third of the way along from the right"),
    "L8": ("moisturiser", "front edge", "3 quarters of the way"),
    "L9": ("glass", "30 cm", "straight behind the plate"),
    "L10": ("lamp", "35 cm", "left of the middle of the desk"),
    "L11": ("remote", "hands width", "on the tray"),
    "L12": ("lipstick", "8 inches", "mirror's middle"),
    "L13": ("spoon", "further right than the spoon"),
    "L14": ("mug", "nearest to the front edge", "further forward"),
    "L15": ("keys", "furthest-left", "further left"),
    "L16": ("watch", "further back than the watch"),
    "L17": ("left of my plate", "completely clear"),
    "L18": ("lamp", "in front of the lamp", "kept empty"),
    "L19": ("behind the tray", "empty"),
    "L20": ("left of the palette", "free of things"),
    "L21": ("knife", "left of my plate", "spoon can stay"),
    "L22": ("mouse", "keyboard's left", "mug can stay"),
    "L23": ("vase", "right-hand end", "candles can stay"),
    "L24": ("hairbrush", "left of the jewellery box", "watch may remain"),
    "L25": ("fork and spoon", "on the plate", "side by side"),
    "L26": ("lamp", "mug", "one end of the laptop", "on the other end"),
    "L27": ("vase", "both candles", "on the tray"),
    "L28": ("watch", "lipstick", "on it", "next to each other"),
    "L29": ("glass", "15 cm", "all round"),
    "L30": ("mug", "a foot", "keyboard", "mouse"),
    "L31": ("vase", "20 cm", "each candle"),
    "L32": ("palette", "a hand's width", "lipstick", "makeup brush"),
}

# Objects a request turns off the square (none: no request asks for a turn).
TURNED = {}
