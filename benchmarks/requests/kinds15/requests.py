"""kinds15: 32 one-wish requests (P1-P32) on each family's default objects, in
eight kinds of place language (KINDS, in id order kind after kind, four a
kind, one per family in each kind), written by an outside helper kept away
from the planner.  Each wish moves an object away from where the family's
recorded default layout puts it (TIES: the default tie it fights); the words
-> geometry definitions are checks.py's docstring.

R: (id, family, instruction, objects); KINDS: id -> kind (1-8); KIND_NAMES;
TIES: id -> (tie kind, what the default does); WARN_ABOUT: id -> the words a
warning about the check would quote (lower case, verbatim in the text);
TURNED: objects a request turns off the square (none: no request asks for an
angle); FAMILIES, TIE_KINDS as the shared family_defaults.py.
Dining uses the one-diner objects (DINING_ONE) but in kind 6, whose wish (one
diner's plate staggered against the other's) needs a second diner
(DINING_TWO).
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
    raise ImportError("kinds15: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DINING_TWO,  # noqa: E402
                             DRESSING, FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "a place given as a fraction of the table's length or depth (a third "
       "/ a quarter / two-thirds of the way along from a named end, a "
       "quarter in from each end, centred on one half, halfway back)",
    2: "one of a group at each of several places, or a group split (one in "
       "each corner, one at each end, a pile split into piles side by "
       "side, spread out so none is on another)",
    3: "a group kept close: each within a stated distance of one thing, "
       "huddled each touching the others, or two no more than a distance "
       "apart while each stays by its own other thing",
    4: "swaps and mirrors relative to where things are now (two swap "
       "places, a setting laid as the mirror image of the usual, a thing "
       "moved to where another is now, two groups swap sides)",
    5: "a gap between named sides of two things (back of one and front of "
       "the other, left side of one and right side of the other) with a "
       "measure, the thing kept lined up",
    6: "staggered / offset: one thing a stated distance further back, "
       "forward or left than another, no absolute place said",
    7: "everyday and casual verbs of placing (pop, gotta be, park, belongs "
       "over, sit by) with a plain place (in front of a thing, against an "
       "edge, a corner, next to a thing)",
    8: "a clear zone or a measured offset from an end or edge (nothing "
       "within a distance of an edge or end, things each a small distance "
       "in from my edge, a thing about in the middle of an edge against "
       "it)",
}

R = [
    # 1: a fraction of the table's length or depth
    ("P1", "dining",
     "The telly's on the right-hand wall and I'd like to watch the match "
     "while I eat. Could my plate sit two-thirds along from the left-hand "
     "end, rather than slap in the middle?", DINING_ONE),
    ("P2", "study",
     "want the desk to look balanced on camera. lamp a quarter in from "
     "the left end, mug a quarter in frm the right end", STUDY),
    ("P3", "coffee",
     "My nephew's Lego has taken over the left half of the coffee table, "
     "mate. Any chance the vase could be centred on the right half "
     "instead, smack in the middle of that half?", COFFEE),
    ("P4", "dressing",
     "My watch is solar charging type and the sun comes in on one strip "
     "only. Kindly keep it one quarter along the length counting from the "
     "left end, and halfway back from the front.", DRESSING),
    # 2: one at each of several places / a group split
    ("P5", "dining",
     "I'm photographing the place setting from straight above for our "
     "cafe's new menu. Could you spread everything out flat, with nothing "
     "sitting on top of anything else?", DINING_ONE),
    ("P6", "study",
     "I film tutorials at this desk and want the middle of the shot clear. "
     "Would you mind tucking the lamp and the mug away, one in each back "
     "corner?", STUDY),
    ("P7", "coffee",
     "The magazines pile is too high, it falls down always. Make from it "
     "two piles of two, standing side by side.", COFFEE),
    ("P8", "dressing",
     "My husband and I share this dresser. The large perfume is his and "
     "the small one is mine, so we'd like one at each end, well apart.",
     DRESSING),
    # 3: a group kept close
    ("P9", "dining",
     "Dad's reach has been poor since his stroke. Can every piece of his "
     "setting be within 4 inches of the plate's rim, nothing further out "
     "than that?", DINING_ONE),
    ("P10", "study",
     "desk is shared w/ my bro n i only get a tiny patch of it. huddle my "
     "mouse mug n lamp together, every one touching both the others", STUDY),
    ("P11", "coffee",
     "I'd love to light both candles with a single match, so keep them no "
     "more than 10 cm apart, though each of them should still be right "
     "beside the vase.", COFFEE),
    ("P12", "dressing",
     "Light is best near the mirror only, I read the tiny labels there. "
     "Please keep moisturiser, cleanser and serum, all three, within 15 cm "
     "of the mirror.", DRESSING),
    # 4: swaps and mirrors relative to where things are now
    ("P13", "dining",
     "My nephew is a leftie. Could his place be laid out as the mirror image "
     "of how we normally do it, napkin and fork on the right, then knife, spoon and "
     "glass going out to the left in that order?", DINING_ONE),
    ("P14", "study",
     "glare on my screen is killing me. swap the lamp n the mug, lamp "
     "where the mug is now and mug where the lamp is", STUDY),
    ("P15", "coffee",
     "We put our feet up on the front of the coffee table and the tray "
     "keeps getting kicked. Shift the tray to where the vase is sitting "
     "now; the vase can go wherever suits.", COFFEE),
    ("P16", "dressing",
     "Afternoon sun comes through the window on the right and I've read "
     "it spoils perfume. Would it be possible for the perfumes and the "
     "skincare to swap sides of the mirror?", DRESSING),
    # 5: a gap between named sides, with a measure, kept lined up
    ("P17", "dining",
     "I keep catching the glass with my sleeve when it's off to the side. "
     "Could it stand behind my plate instead, about 5 cm between the back "
     "of the plate and the front of the glass, lined up with the plate's "
     "middle?", DINING_ONE),
    ("P18", "study",
     "I am left hand user. Mouse to left of keyboard please, 3 cm gap "
     "between right side of mouse and left side of keyboard, and same "
     "level as keyboard.", STUDY),
    ("P19", "coffee",
     "There's a water ring on the wood just behind the tray that I'd like "
     "hidden. Can the vase go snug behind the tray, a finger's width "
     "between the tray's back edge and the front of the vase, lined up "
     "with the tray's middle?", COFFEE),
    ("P20", "dressing",
     "lipstick over on the palette's left w/ an inch between the "
     "lipstick's right side n the palette's left side. keep it level with "
     "the palette", DRESSING),
    # 6: staggered / offset
    ("P21", "dining",
     "My partner and I keep bumping knees under this table. Could her "
     "plate be set about 20 cm further to my left than mine, so we're "
     "staggered rather than dead opposite?", DINING_TWO),
    ("P22", "study",
     "I've got a gel wrist rest in front of my mouse, so the mouse "
     "needs to be about 15cm further back than the keyboard.", STUDY),
    ("P23", "coffee",
     "Might the left-hand candle stand roughly 10 cm closer to me than the "
     "right-hand one? Staggered looks less stiff in photos, I find.",
     COFFEE),
    ("P24", "dressing",
     "I always do the brush first, lipstick after. Please put the makeup "
     "brush about 5 cm more to the left than the lipstick.", DRESSING),
    # 7: casual verbs of placing with a plain place
    ("P25", "dining",
     "pop my glass in front of my plate, between me and the plate. got my "
     "tablet propped up on the right for the cricket", DINING_ONE),
    ("P26", "study",
     "Mouse has gotta be right up against the right edge, the cable's too "
     "short to reach the tower under there otherwise.", STUDY),
    ("P27", "coffee",
     "wanna park the remote in the back right corner, where the puppy "
     "can't chew it lol", COFFEE),
    ("P28", "dressing",
     "This lipstick is really a tinted balm, so it belongs over with my "
     "skincare. Let it sit by the serum, right next to it.", DRESSING),
    # 8: a clear zone or a measured offset from an end or edge
    ("P29", "dining",
     "My mother-in-law is very proper about these things. The knife, fork "
     "and spoon should each have their bottom end an inch in from the "
     "edge nearest me, as in the etiquette books.", DINING_ONE),
    ("P30", "study",
     "A printer shelf sticks out over the left end of my desk. Nothing at "
     "all within 45 cm of that end, please, or I keep banging things into "
     "it.", STUDY),
    ("P31", "coffee",
     "Our Labrador's tail sweeps right along the front of the coffee "
     "table. Keep a 20 cm strip along the front edge totally clear, "
     "nothing at all in it.", COFFEE),
    ("P32", "dressing",
     "The socket for my straightener is set into the right-hand end of "
     "the dressing table. Could the hairbrush go against that end, "
     "about in the middle of it?", DRESSING),
]

KINDS = {f"P{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "P1": ("central", "the plate on the centre column, x 1.48 (two-thirds "
                      "along is x 2.0)"),
    "P2": ("edge", "the mug at the right edge (x 2.73), the lamp back right "
                   "in front of the monitor (x 1.96)"),
    "P3": ("central", "the vase in the centre between the candles, x 1.53 "
                      "(the right half's centre is x 2.25)"),
    "P4": ("beside", "the watch beside the jewellery box at the front, y "
                     "0.23 (halfway back is y 0.75)"),
    "P5": ("on_top", "the fork lying on the napkin left of the plate"),
    "P6": ("beside", "the lamp back right just in front of the monitor, the "
                     "mug at the right edge halfway back"),
    "P7": ("on_top", "the four magazines in one stack at the back left"),
    "P8": ("row", "the perfumes sorted small to large right of the mirror, "
                  "none at an end"),
    "P9": ("row", "the knife-spoon-glass row right of the plate, the glass "
                  "0.40 from the plate's rim"),
    "P10": ("edge", "the mug at the right edge, the mouse right of the "
                    "keyboard, the lamp at the back: 0.25 to 0.9 apart"),
    "P11": ("row", "the candle-vase-candle row, the candles 0.42 apart"),
    "P12": ("row", "the skincare row left of the mirror, the moisturiser "
                   "0.48 from it"),
    "P13": ("beside", "fork on the napkin left of the plate, knife, spoon, "
                      "glass in a row right of it"),
    "P14": ("beside", "the lamp just in front of the monitor, the mug at "
                      "the right edge"),
    "P15": ("edge", "the tray at the front edge, 0.72 in front of the "
                    "vase's spot"),
    "P16": ("row", "skincare in a row left of the mirror, perfumes right "
                   "of it"),
    "P17": ("row", "the glass ends the row right of the plate, at the "
                   "front"),
    "P18": ("beside", "the mouse right of the keyboard"),
    "P19": ("central", "the vase in the centre, 0.27 behind the tray"),
    "P20": ("row", "the lipstick in the palette-lipstick-brush row, right "
                   "of the palette"),
    "P21": ("aligned", "the two plates facing each other on the centre "
                       "column, 0.01 apart in x"),
    "P22": ("beside", "the mouse right of the keyboard, level with it"),
    "P23": ("row", "the candle-vase-candle row level across the centre"),
    "P24": ("row", "the palette-lipstick-brush row, the brush right of the "
                   "lipstick"),
    "P25": ("row", "the glass at the end of the row right of the plate"),
    "P26": ("beside", "the mouse right of the keyboard, 0.50 from the right "
                      "edge"),
    "P27": ("on_top", "the remote on the tray at the front middle"),
    "P28": ("row", "the lipstick in the palette row at the front middle"),
    "P29": ("row", "the cutlery beside the plate, its ends 0.21 to 0.23 "
                   "from the front edge"),
    "P30": ("central", "the monitor and keyboard on the centre column, "
                       "0.75 from the left end"),
    "P31": ("edge", "the tray at the front edge, 0.01 from it"),
    "P32": ("edge", "the hairbrush at the front right, 0.17 from the right "
                    "edge, y 0.38"),
}

WARN_ABOUT = {
    "P1": ("plate", "two-thirds along", "left-hand end"),
    "P2": ("lamp", "mug", "a quarter in from the left end",
           "a quarter in frm the right end"),
    "P3": ("vase", "centred on the right half", "middle of that half"),
    "P4": ("watch", "one quarter along", "halfway back"),
    "P5": ("spread everything out", "nothing sitting on top"),
    "P6": ("lamp", "mug", "one in each back corner"),
    "P7": ("magazines", "two piles of two", "side by side"),
    "P8": ("large perfume", "small one", "one at each end"),
    "P9": ("within 4 inches", "plate's rim"),
    "P10": ("mouse", "mug", "lamp", "huddle", "touching both the others"),
    "P11": ("candles", "no more than 10 cm apart", "beside the vase"),
    "P12": ("moisturiser", "cleanser", "serum", "within 15 cm", "mirror"),
    "P13": ("mirror image", "napkin and fork on the right",
            "out to the left in that order"),
    "P14": ("swap", "lamp", "mug"),
    "P15": ("tray", "where the vase is sitting now"),
    "P16": ("perfumes", "skincare", "swap sides"),
    "P17": ("glass", "5 cm between the back of the plate", "lined up"),
    "P18": ("mouse", "3 cm gap", "same level"),
    "P19": ("vase", "finger's width", "lined up"),
    "P20": ("lipstick", "an inch", "level with the palette"),
    "P21": ("her plate", "20 cm further to my left"),
    "P22": ("mouse", "15cm further back"),
    "P23": ("left-hand candle", "10 cm closer to me"),
    "P24": ("makeup brush", "5 cm more to the left"),
    "P25": ("glass", "in front of my plate"),
    "P26": ("mouse", "right edge"),
    "P27": ("remote", "back right corner"),
    "P28": ("lipstick", "next to it", "serum"),
    "P29": ("knife, fork and spoon", "an inch in from the edge nearest me"),
    "P30": ("nothing at all within 45 cm", "left end"),
    "P31": ("20 cm", "front edge", "nothing at all"),
    "P32": ("hairbrush", "against that end", "about in the middle"),
}

# Objects a request turns off the square (none).
TURNED = {}
