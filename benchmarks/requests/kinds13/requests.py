"""kinds13: 32 one-wish requests (M1-M32) on each family's default objects, in
eight kinds of language (KINDS, in id order kind after kind, four a kind, one
per family in each kind), written by an outside helper kept away from the
planner.  Each wish moves an object away from where the family's recorded
default layout puts it (TIES: the default tie it fights); the words ->
geometry definitions are checks.py's docstring.

R: (id, family, instruction, objects); KINDS: id -> kind (1-8); KIND_NAMES;
TIES: id -> (tie kind, what the default does); WARN_ABOUT: id -> the words a
warning about the check would quote (lower case, verbatim in the text);
TURNED: objects a request turns off the square (none: the kind-7 turns are
quarter turns, still square); FAMILIES, TIE_KINDS as the shared
family_defaults.py.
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
    raise ImportError("kinds13: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DRESSING,  # noqa: E402
                             FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "a region of the table kept empty (a third of the table, a strip "
       "along an edge, a window in the middle, a corner patch of a stated "
       "size): no footprint enters it",
    2: "pushed into a corner or against an edge so that the object touches "
       "the edge(s), with any position along the edge said",
    3: "two objects' edges or ends made level / even / flush / lined up, "
       "with any other part said (side by side, one in front of the other)",
    4: "a thing taken off (or kept off) a holder and put next to / behind "
       "another object",
    5: "the side, half or order of things on a holder (the right-hand half "
       "of the plate, the front half of the pile, one behind the other on "
       "the lid)",
    6: "something longer than its holder laid on it (at least half of it "
       "over the holder), with anything said to stay",
    7: "an orientation: lying crosswise, running left to right, longer "
       "front-to-back, with the place said",
    8: "snug against / touching another object, or a stated gap between "
       "two objects, with the side said",
}

R = [
    # 1: a region of the table kept empty
    ("M1", "dining",
     "The extension leaf at the right-hand end of our dining table has gone "
     "a bit wobbly, and it takes up about the last third of the table. Could "
     "you leave that right-hand third completely bare, please? Nothing "
     "standing on it at all.", DINING_ONE),
    ("M2", "study",
     "blind comes down onto the back of my desk evry evening and knocks "
     "stuff over. keep a strip about 20cm deep along the back edge clear "
     "pls, nothing on it at all", STUDY),
    ("M3", "coffee",
     "Our coffee table has a round glass window in the middle, about 30 cm "
     "across, and my grandfather's old coins are on display underneath it. "
     "Could you possibly make sure nothing sits over that window, so people "
     "can actually see the coins?", COFFEE),
    ("M4", "dressing",
     "When my hair straightener is hot I rest it in the front right corner "
     "of the table. Kindly leave a patch of about 30 cm by 30 cm in "
     "that corner empty, nothing should be kept there.", DRESSING),
    # 2: pushed against an edge / into a corner, touching
    ("M5", "dining",
     "Got a crook back at the moment and leaning over the table kills me. "
     "Can you bring my plate forward till its rim's touching the front "
     "edge? Still straight in front of my chair though.", DINING_ONE),
    ("M6", "study",
     "The socket for the lamp is behind the desk, at the right corner in "
     "the back, and the cable of it is short. Please put the lamp into the "
     "back right corner, touching both edges there.", STUDY),
    ("M7", "coffee",
     "my armchair's on the right of the coffee table now. slide the tray "
     "over so it's hard against the right-hand edge, roughly halfway back",
     COFFEE),
    ("M8", "dressing",
     "My three-year-old has discovered my earrings. Could the jewellery box "
     "go right into the back left corner, tight against both the back and "
     "the left edge, where she can't reach it?", DRESSING),
    # 3: edges or ends made level / flush
    ("M9", "dining",
     "Tiny thing, but it bugs me that the glass sits closer to me than the "
     "plate does. Could you nudge it back so its far side is level with the "
     "far edge of the plate? Keep it on the right of the plate, though.",
     DINING_ONE),
    ("M10", "study",
     "want the mug down by the mouse, just to its right, w the front edges "
     "of the two lined up. easier to grab without looking up from the "
     "screen", STUDY),
    ("M11", "coffee",
     "Could the tray slide to the left until its left end is flush with the "
     "left side of the magazine pile, so the tray sits straight in front of "
     "the pile? From the doorway it looks tidier as one block.", COFFEE),
    ("M12", "dressing",
     "The makeup brush pokes out past the palette towards me and I keep "
     "catching it with my sleeve. Can you slide it back so its near end is "
     "even with the front edge of the palette? Leave it on the palette's "
     "right like now.", DRESSING),
    # 4: off a holder, next to / behind another object
    ("M13", "dining",
     "I eat with the fork in my right hand only. So please take it off the "
     "napkin and keep it right next to the knife, on the right-hand side of "
     "the plate.", DINING_ONE),
    ("M14", "study",
     "pls dont ever park my mug on the laptop, nearly had a tea disaster "
     "last week. just put it on the desk right behind the laptop, between "
     "it and the monitor", STUDY),
    ("M15", "coffee",
     "This week's TV guide is one of the magazines in that pile. Could you "
     "take it off the pile and put it just to the right of the tray, by "
     "itself? The rest can stay in a pile.", COFFEE),
    ("M16", "dressing",
     "My watch strap has scratched the lacquer on the jewellery box, so the "
     "watch is not to sit on the box any more. Please put it just behind "
     "the palette instead.", DRESSING),
    # 5: side / half / order on a holder
    ("M17", "dining",
     "Just toast and butter for me this morning. Would you put the knife on "
     "the plate itself, on the right-hand half of it, so I can butter right "
     "there?", DINING_ONE),
    ("M18", "study",
     "My old laptop stays shut now and it makes a decent mouse pad. Can the "
     "mouse go on top of it, on the right-hand half?", STUDY),
    ("M19", "coffee",
     "the tray is only for drinks from now on. remote goes on top of the "
     "magazine pile instead, on the front half of the pile nearest me",
     COFFEE),
    ("M20", "dressing",
     "My jewellery box has a flat glass lid and I'd love to use it as a "
     "perfume tray. Could the small and the medium perfume stand on it, "
     "with the medium one behind the small one so both labels show?",
     DRESSING),
    # 6: longer than its holder, laid on it
    ("M21", "dining",
     "Dad likes it done the old-fashioned way, with the napkin folded and "
     "laid across his plate until everyone sits down. Could you set it like "
     "that?", DINING_ONE),
    ("M22", "study",
     "I keep the laptop closed and use it as a riser, it puts the keys at a "
     "nicer height for my wrists. Please sit the keyboard on top of the "
     "laptop.", STUDY),
    ("M23", "coffee",
     "I'm halfway through the magazine on the top of the pile. Could it lie "
     "on the tray so it's handy, with the rest of the pile left where it "
     "is?", COFFEE),
    ("M24", "dressing",
     "lay the make up brush on the palette pls, always end up hunting for "
     "it otherwise", DRESSING),
    # 7: an orientation, with a place
    ("M25", "dining",
     "For pudding, the spoon should lie crosswise just past the far edge of "
     "my plate, the way my nan always laid it.", DINING_ONE),
    ("M26", "study",
     "The lamp's arm sticks out towards me and I keep bumping my head on "
     "it. Could you turn it so it runs left to right instead, along the "
     "front of the monitor?", STUDY),
    ("M27", "coffee",
     "telly's on the right hand wall so have the remote lying crosswise on "
     "the tray, pointing across at it. still on the tray obvs", COFFEE),
    ("M28", "dressing",
     "Would you mind swinging the palette round so it's longer front-to-back "
     "than side to side? The shades go light to dark and I like the light "
     "end nearest me. Keep it in front of the mirror.", DRESSING),
    # 8: snug against another object, or a stated gap
    ("M29", "dining",
     "Between my dinner plate and the napkin the small plate for bread I "
     "put, so please leave a gap of about 20 cm between the plate and the "
     "napkin, napkin still on left side.", DINING_ONE),
    ("M30", "study",
     "Reckon the mug could get tucked right up against the front of the "
     "monitor, touching it? My elbow keeps clipping it where it is now.",
     STUDY),
    ("M31", "coffee",
     "In the dark I keep picking up the keys when I'm after the remote. "
     "Could you leave about 10 cm between the remote and the keys, both "
     "still on the tray, keys on the left?", COFFEE),
    ("M32", "dressing",
     "Moisturiser is the first thing I reach for every morning. Please put "
     "it snug against the left end of the mirror, touching it, and shuffle "
     "the other bottles along.", DRESSING),
]

KINDS = {f"M{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "M1": ("row", "the glass ends the knife-spoon-glass row right of the "
                  "plate, inside the right-hand third (x 2.06..2.24)"),
    "M2": ("edge", "the monitor at the back middle, its back side at y "
                   "1.97, 0.03 from the back edge"),
    "M3": ("central", "the vase in the centre between the candles, over "
                      "the table's middle"),
    "M4": ("edge", "the hairbrush at the front right, x 2.64..2.84, y "
                   "0.08..0.68"),
    "M5": ("edge", "the plate at the diner's edge but set in from it, its "
                   "front side at y 0.18"),
    "M6": ("beside", "the lamp back right just in front of the monitor, "
                     "0.94 from the right edge and 0.45 from the back"),
    "M7": ("edge", "the tray at the front edge in the middle, 1.04 from "
                   "the right edge"),
    "M8": ("edge", "the jewellery box at the front left corner, 1.01 from "
                   "the back edge"),
    "M9": ("row", "the glass ends the row right of the plate, at the front: "
                  "its back side at y 0.35, the plate's at 0.54"),
    "M10": ("edge", "the mug at the right edge halfway back, its front side "
                    "at y 0.63, the mouse's at 0.20"),
    "M11": ("central", "the tray at the front middle, its left end at x "
                       "1.06, the magazines' left sides at 0.38"),
    "M12": ("row", "the makeup brush in the lipstick-brush row right of the "
                   "palette, its near end at y 0.16, the palette's front "
                   "at 0.35"),
    "M13": ("on_top", "the fork on the napkin left of the plate, 0.56 from "
                      "the knife"),
    "M14": ("edge", "the mug at the right edge halfway back, in front of "
                    "the laptop's back edge and right of its x-span"),
    "M15": ("on_top", "the magazines all stacked in one pile at the back "
                      "left"),
    "M16": ("beside", "the watch beside the jewellery box at the front "
                      "left, far from the palette"),
    "M17": ("row", "the knife in the row right of the plate, on the table"),
    "M18": ("beside", "the mouse on the table right of the keyboard"),
    "M19": ("on_top", "the remote on the tray at the front middle"),
    "M20": ("row", "the perfumes sorted small to large in a row right of "
                   "the mirror"),
    "M21": ("beside", "the napkin (the fork on it) on the table left of the "
                      "plate"),
    "M22": ("aligned", "the keyboard at the front middle, in front of the "
                       "laptop on the centre column"),
    "M23": ("on_top", "the magazines all stacked at the back left, none on "
                      "the tray"),
    "M24": ("beside", "the makeup brush on the table right of the palette "
                      "and the lipstick"),
    "M25": ("row", "the spoon upright in the row right of the plate"),
    "M26": ("aligned", "the lamp square to the desk, its long side running "
                       "front to back (0.2 wide, 0.3 deep)"),
    "M27": ("aligned", "the remote square to the tray, pointing at the "
                       "diner (0.15 wide, 0.24 deep)"),
    "M28": ("central", "the palette at the front middle under the mirror, "
                       "wider than deep (0.4 x 0.25)"),
    "M29": ("beside", "the napkin right beside the plate on its left, 0.08 "
                      "from it"),
    "M30": ("edge", "the mug at the right edge halfway back, 0.78 from the "
                    "monitor"),
    "M31": ("beside", "the keys just left of the remote on the tray, 0.03 "
                      "from it"),
    "M32": ("row", "the moisturiser starts the skincare row at the back "
                   "left, the cleanser and serum between it and the "
                   "mirror"),
}

WARN_ABOUT = {
    "M1": ("right-hand third", "completely bare"),
    "M2": ("strip", "20cm", "back edge clear"),
    "M3": ("round glass window", "30 cm across", "nothing sits over that "
                                                 "window"),
    "M4": ("front right corner", "30 cm by 30 cm", "empty"),
    "M5": ("plate", "touching the front edge", "straight in front of my "
                                               "chair"),
    "M6": ("lamp", "back right corner", "touching both edges"),
    "M7": ("tray", "hard against the right-hand edge", "halfway back"),
    "M8": ("jewellery box", "back left corner", "against both the back and "
                                                "the left edge"),
    "M9": ("glass", "level with the far edge of the plate", "right of the "
                                                            "plate"),
    "M10": ("mug", "front edges", "lined up", "just to its right"),
    "M11": ("tray", "left end is flush", "in front of the pile"),
    "M12": ("makeup brush", "even with the front edge of the palette",
            "palette's right"),
    "M13": ("fork", "off the napkin", "next to the knife", "right-hand side "
                                                           "of the plate"),
    "M14": ("mug", "on the laptop", "right behind the laptop", "between it "
                                                               "and the "
                                                               "monitor"),
    "M15": ("magazines", "off the pile", "right of the tray", "stay in a "
                                                              "pile"),
    "M16": ("watch", "not to sit on the box", "just behind the palette"),
    "M17": ("knife", "on the plate itself", "right-hand half"),
    "M18": ("mouse", "on top of it", "right-hand half"),
    "M19": ("remote", "on top of the magazine pile", "front half"),
    "M20": ("small and the medium perfume", "stand on it", "medium one "
                                                           "behind the "
                                                           "small one"),
    "M21": ("napkin", "laid across his plate"),
    "M22": ("keyboard", "on top of the laptop"),
    "M23": ("magazine", "lie on the tray", "rest of the pile left where it "
                                           "is"),
    "M24": ("make up brush", "on the palette"),
    "M25": ("spoon", "crosswise", "past the far edge of my plate"),
    "M26": ("lamp", "left to right", "along the front of the monitor"),
    "M27": ("remote", "crosswise", "on the tray"),
    "M28": ("palette", "longer front-to-back", "in front of the mirror"),
    "M29": ("gap", "20 cm", "napkin still on left side"),
    "M30": ("mug", "right up against the front of the monitor", "touching "
                                                                "it"),
    "M31": ("10 cm", "keys", "remote", "still on the tray", "keys on the "
                                                            "left"),
    "M32": ("moisturiser", "snug against the left end of the mirror"),
}

# Objects a request turns off the square (none: the kind-7 wishes ask for
# quarter turns, which stay square).
TURNED = {}
