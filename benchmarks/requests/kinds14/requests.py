"""kinds14: 32 one-wish requests (N1-N32) on each family's default objects, in
eight kinds of language (KINDS, in id order kind after kind, four a kind, one
per family in each kind), written by an outside helper kept away from the
planner.  Each wish moves an object away from where the family's recorded
default layout puts it (TIES: the default tie it fights); the words ->
geometry definitions are checks.py's docstring.

R: (id, family, instruction, objects); KINDS: id -> kind (1-8); KIND_NAMES;
TIES: id -> (tie kind, what the default does); WARN_ABOUT: id -> the words a
warning about the check would quote (lower case, verbatim in the text);
TURNED: objects a request turns off the square (none: the one turn a
hand-made layout makes is a quarter turn, still square, and no request asks
for an angle); FAMILIES, TIE_KINDS as the shared family_defaults.py.
Dining uses the one-diner objects (DINING_ONE) but in kinds 5 and 8, whose
wishes need a second diner (DINING_TWO).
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
    raise ImportError("kinds14: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DINING_TWO,  # noqa: E402
                             DRESSING, FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "pushed to an edge so that it touches it, the edge named by whose "
       "seat it is or with a pronoun or a typo, with any other part said",
    2: "kept wholly on one side of the table's middle line / in one half "
       "(none of it past the middle)",
    3: "a minimum clearance from a point or a person's seat (the centre, "
       "a corner, where I sit)",
    4: "a margin from every edge of the table, for every item or for named "
       "items",
    5: "halfway / centred between two other objects, with equal gaps",
    6: "a pile split or topped, a stack moved whole, or things set on a "
       "holder (the rest still piled)",
    7: "taken off (or kept off) a holder and put at an end, an edge, a "
       "corner or a named place",
    8: "several objects' fronts put on a table edge, level with each "
       "other, or a group shifted by a stated distance while the rest stays",
}

R = [
    # 1: pushed to an edge, touching it (whose edge / pronoun / typo)
    ("N1", "dining",
     "Grandad's hands are shaky these days, so his glass wants to be as "
     "near him as it can get. Could you slide it forward until it meets his "
     "edge of the table? It should stay on his plate's right, mind.",
     DINING_ONE),
    ("N2", "study",
     "pull teh mug down towards me till its touching my side's edge of the "
     "desk. keep it at the right end tho", STUDY),
    ("N3", "coffee",
     "The couch is shoved right up against the far side of the coffee table "
     "now. Push the vase back to that edge so it's touching it, reckon the "
     "dog won't get at it there. Keep it in the middle left to right.",
     COFFEE),
    ("N4", "dressing",
     "My sister does her hair standing at the left-hand end of the dressing "
     "table. Kindly shift the hairbrush to her end, it should be touching "
     "the edge on her side.", DRESSING),
    # 2: wholly on one side of the middle line
    ("N5", "dining",
     "We've put the extra leaf in and the join runs front to back through "
     "the centre, right under my plate, and it isn't quite flat. "
     "Could my plate sit entirely to the left of that join, with none of it "
     "crossing over?", DINING_ONE),
    ("N6", "study",
     "My roommate sets her sewing machine on this desk's right half most "
     "evenings. Would you place the laptop so no part of it is over "
     "the middle line, all of it on the left?", STUDY),
    ("N7", "coffee",
     "Vase please slide to left, so that whole of it is standing on left "
     "side of centre line. The right half I am using for my jigsaw.",
     COFFEE),
    ("N8", "dressing",
     "Bit of a fussy ask, sorry: the cat naps on the front part of the dresser "
     "and bats things off. Would it be possible to keep the jewellery box "
     "completely in the back half, none of it forward of halfway?",
     DRESSING),
    # 3: a minimum clearance from a point or a seat
    ("N9", "dining",
     "I always catch my glass with an elbow when I'm cutting meat. Stand it "
     "a good 40 centimetres clear of where I sit, please.", DINING_ONE),
    ("N10", "study",
     "lamp gets really hot n i lean over the middle of the desk all day. "
     "keep it 35cm or more from the centre of the desk", STUDY),
    ("N11", "coffee",
     "Candles make me nervous with my kid crawling around by my chair. "
     "Could both of them stay two feet or more from where I'm sitting?",
     COFFEE),
    ("N12", "dressing",
     "There's a radiator just behind the back right corner of my dressing "
     "table and the warmth spoils perfume. Please keep all three perfume "
     "bottles at least 30 cm from that corner.", DRESSING),
    # 4: a margin from every edge
    ("N13", "dining",
     "Our toddler grabs anything near the rim of the table. Could every "
     "single thing be set at least 6 inches in from all four edges?",
     DINING_ONE),
    ("N14", "study",
     "Mouse and mug both are falling down from the desk whenever my elbow "
     "hits them. Please keep these two minimum 15 cm away from all the "
     "edges of the desk.", STUDY),
    ("N15", "coffee",
     "cat walks round the rim of the coffee table n swipes stuff off. "
     "everything a hand's width in from every edge pls", COFFEE),
    ("N16", "dressing",
     "The wardrobe door bangs into the dressing table and the perfumes "
     "wobble off. If you could, keep the three perfumes at least 4 inches "
     "back from each edge of the table?", DRESSING),
    # 5: halfway / centred between two others
    ("N17", "dining",
     "There's only the one water glass between the two of us tonight, "
     "mine, so we'll share it. Could it stand halfway between my plate and "
     "hers, with the same gap to each plate?", DINING_TWO),
    ("N18", "study",
     "The laptop is crammed up against the keyboard. Could it sit in the "
     "middle of the space separating keyboard and monitor, with the same "
     "room in front of it as behind it?", STUDY),
    ("N19", "coffee",
     "The vase I want exactly half way from the tray to the magazines "
     "pile, same distance to both of them.", COFFEE),
    ("N20", "dressing",
     "Pop the watch dead centre between the jewellery box and the palette, "
     "yeah? Equal space either side of it.", DRESSING),
    # 6: a pile split / topped / moved whole, things on a holder
    ("N21", "dining",
     "I'm a lefty, fork goes in my right hand, so could the "
     "napkin go over on the right, past the glass, with the fork still "
     "lying on it? Move the two of them together.", DINING_ONE),
    ("N22", "study",
     "laptop's shut for good now, I use the big screen. treat it as a "
     "shelf and stand the lamp and the mug both up on it", STUDY),
    ("N23", "coffee",
     "Half the magazines onto the tray, please, so guests can flick "
     "through them. The rest stays stacked in its corner, same spot as "
     "now.", COFFEE),
    ("N24", "dressing",
     "The jewellery box has a nice flat lid. I'd like the watch and the "
     "lipstick both resting on top of it, not piled on each other.",
     DRESSING),
    # 7: off (or kept off) a holder, at an end / edge / corner / named place
    ("N25", "dining",
     "I'll be folding the napkin into a fan later, so the fork mustn't be "
     "left on it. Rest the fork on the plate instead, would you?",
     DINING_ONE),
    ("N26", "study",
     "lefty here. mouse shouldnt sit on anything, not the laptop, not the "
     "keyboard. put it at the far left end of the desk up against the edge",
     STUDY),
    ("N27", "coffee",
     "Keys off the tray, please, the tray's just for drinks now. Chuck them "
     "in the front left corner of the table where I'll spot them on my way "
     "out.", COFFEE),
    ("N28", "dressing",
     "Lipstick should not be kept on top of anything. Put it alone at the "
     "right-hand end, touching the edge, around midway from front to back.",
     DRESSING),
    # 8: fronts on an edge, level / a group shifted while the rest stays
    ("N29", "dining",
     "My sister's place stays exactly as it is, but my whole setting needs "
     "to scoot about a foot to the left, the table leg is right where my "
     "knees go.", DINING_TWO),
    ("N30", "study",
     "Could keyboard and mouse come forward so that their "
     "front edges sit right on the front edge of the desk, level with one "
     "another?", STUDY),
    ("N31", "coffee",
     "Shift the vase plus both candles back by about 20 cm, the three of "
     "them together, and leave everything else exactly where it is.", COFFEE),
    ("N32", "dressing",
     "Palette, lipstick and makeup brush: their front ends all on the "
     "front edge of table please, in one even line.", DRESSING),
]

KINDS = {f"N{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "N1": ("row", "the glass ends the knife-spoon-glass row right of the "
                  "plate, its front side at y 0.17 from the diner's edge"),
    "N2": ("edge", "the mug at the right edge halfway back, its front side "
                   "at y 0.63"),
    "N3": ("central", "the vase in the centre between the candles, its back "
                      "side 0.82 from the far edge"),
    "N4": ("edge", "the hairbrush at the front right, 2.64 from the left "
                   "edge"),
    "N5": ("central", "the plate on the centre column, x 1.30..1.66, 0.16 "
                      "over the middle line"),
    "N6": ("central", "the laptop in the middle, x 0.99..2.01, across the "
                      "middle line"),
    "N7": ("central", "the vase in the centre between the candles, x "
                      "1.38..1.68, 0.18 over the middle line"),
    "N8": ("edge", "the jewellery box at the front left corner, y "
                   "0.14..0.49, all of it in the front half"),
    "N9": ("row", "the glass at the diner's edge ending the row right of "
                  "the plate, 0.59 from the seat"),
    "N10": ("beside", "the lamp back right just in front of the monitor, "
                      "0.44 from the desk's centre"),
    "N11": ("row", "the candles in the candle-vase-candle row in the "
                   "centre, 0.96 and 1.00 from the seat"),
    "N12": ("row", "the perfumes sorted small to large right of the "
                   "mirror, the large one 0.49 from the back right corner"),
    "N13": ("edge", "the setting at the diner's edge: the glass 0.17 and "
                    "the plate 0.18 from the front edge"),
    "N14": ("edge", "the mug at the right edge (0.15 from it), the mouse "
                    "at the front (0.20 from it)"),
    "N15": ("edge", "the tray at the front edge (0.01 from it), the "
                    "magazines 0.13 from the back edge"),
    "N16": ("row", "the perfumes in a row along the back, 0.10 to 0.13 "
                   "from the back edge"),
    "N17": ("beside", "the glass right of the plate at the front, not "
                      "between the two plates"),
    "N18": ("aligned", "the laptop on the centre column 0.04 behind the "
                       "keyboard and 0.37 in front of the monitor"),
    "N19": ("central", "the vase in the centre, 0.27 from the tray and "
                       "0.46 from the magazines"),
    "N20": ("beside", "the watch beside the jewellery box, 0.08 from it "
                      "and 0.31 from the palette"),
    "N21": ("beside", "the napkin (the fork on it) left of the plate"),
    "N22": ("beside", "the lamp just in front of the monitor and the mug "
                      "at the right edge, both on the desk"),
    "N23": ("on_top", "the magazines all stacked at the back left, none on "
                      "the tray"),
    "N24": ("beside", "the watch beside the jewellery box and the lipstick "
                      "beside the palette, both on the table"),
    "N25": ("on_top", "the fork on the napkin left of the plate"),
    "N26": ("beside", "the mouse right of the keyboard at the front right"),
    "N27": ("on_top", "the keys on the tray at the front middle"),
    "N28": ("row", "the lipstick in the palette-lipstick-brush row at the "
                   "front middle"),
    "N29": ("aligned", "the two settings facing each other on the centre "
                       "column"),
    "N30": ("central", "the keyboard at the front middle set in 0.16 from "
                       "the front edge, the mouse 0.20 from it"),
    "N31": ("row", "the candle-vase-candle row in the centre of the table"),
    "N32": ("aligned", "the palette under the mirror 0.35 from the front "
                       "edge, the lipstick and brush beside it"),
}

WARN_ABOUT = {
    "N1": ("glass", "meets his edge", "plate's right"),
    "N2": ("mug", "touching my side's edge", "right end"),
    "N3": ("vase", "touching it", "middle left to right"),
    "N4": ("hairbrush", "her end", "touching the edge"),
    "N5": ("plate", "entirely to the left of that join", "none of it"),
    "N6": ("laptop", "no part of it is over the middle line", "on the left"),
    "N7": ("vase", "whole of it", "left side of centre line"),
    "N8": ("jewellery box", "completely in the back half", "halfway"),
    "N9": ("glass", "40 centimetres", "where i sit"),
    "N10": ("lamp", "35cm", "centre of the desk"),
    "N11": ("candles", "two feet", "where i'm sitting"),
    "N12": ("perfume", "30 cm", "corner"),
    "N13": ("6 inches", "all four edges"),
    "N14": ("mouse", "mug", "15 cm", "all the edges"),
    "N15": ("hand's width", "every edge"),
    "N16": ("perfumes", "4 inches", "each edge"),
    "N17": ("glass", "halfway between my plate and hers", "same gap"),
    "N18": ("laptop", "middle of the space", "same room"),
    "N19": ("vase", "half way", "same distance"),
    "N20": ("watch", "dead centre", "equal space"),
    "N21": ("napkin", "fork", "past the glass", "still lying on it"),
    "N22": ("lamp", "mug", "up on it"),
    "N23": ("magazines", "tray", "stays stacked"),
    "N24": ("watch", "lipstick", "on top of it", "not piled"),
    "N25": ("fork", "napkin", "on the plate"),
    "N26": ("mouse", "shouldnt sit on anything", "far left end",
            "against the edge"),
    "N27": ("keys", "off the tray", "front left corner"),
    "N28": ("lipstick", "right-hand end", "touching the edge", "midway"),
    "N29": ("my whole setting", "a foot to the left", "stays exactly"),
    "N30": ("keyboard", "mouse", "front edge", "level"),
    "N31": ("vase", "candles", "20 cm", "everything else"),
    "N32": ("palette", "lipstick", "makeup brush", "front edge",
            "even line"),
}

# Objects a request turns off the square (none).
TURNED = {}
