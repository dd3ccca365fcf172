"""kinds10: 28 one-wish requests (J1-J28) on each family's default objects, in
seven kinds of language (KINDS, in id order kind after kind, four a kind),
written by an outside helper kept away from the planner.  Each wish moves an
object away from where the family's recorded default layout puts it (TIES: the
default tie it fights); the words -> geometry definitions are checks.py's
docstring.

R: (id, family, instruction, objects); KINDS: id -> kind (1-7); KIND_NAMES;
TIES: id -> (tie kind, what the default does); WARN_ABOUT: id -> the words a
warning about the check would quote (lower case, verbatim in the text);
TURNED: objects a request turns off the square (none: the one turn asked for
is a quarter turn); FAMILIES, TIE_KINDS as the shared family_defaults.py.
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
    raise ImportError("kinds10: no runner.py / family_defaults.py beside this "
                      "folder, in $SETITUP_REQUESTS, nor in "
                      "/work/main/benchmarks/requests")


sys.dont_write_bytecode = True  # leave the shared folder as it is
if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

from family_defaults import (COFFEE, DINING_ONE, DINING_TWO, DRESSING,  # noqa: E402
                             FAMILIES, STUDY, TIE_KINDS)

KIND_NAMES = {
    1: "a bound on a distance from an edge or another object, said with a "
       "modal or passive verb and unusual edge wording",
    2: "two things distributed round a third (one on each side, one in front "
       "and one behind)",
    3: "a pronoun whose antecedent is the previous sentence's subject, not "
       "the nearest noun",
    4: "a side of another object: next to / beside X on its left (right) "
       "side, at X's left-hand side",
    5: "a group picked by both of them / the pair of them / the two of them / "
       "all three, with a place",
    6: "centred on / centred with / lined up with the middle of X, with a "
       "side of X",
    7: "the speaker's own place moved (dining and study)",
}

R = [
    # 1: a bound on a distance, modal or passive, unusual edge wording
    ("J1", "dining",
     "The glass must stand 30 cm or more in from my edge; my elbow keeps "
     "catching it whenever I cut my food.", DINING_ONE),
    ("J2", "study",
     "Would you mind if the mug was kept no more than 4 inches back from the "
     "desk's front? I'd rather not stretch out for my coffee every few "
     "minutes.", STUDY),
    ("J3", "coffee",
     "Could the vase be put at least a foot clear of both candles? Last "
     "weekend the dried flowers very nearly caught.", COFFEE),
    ("J4", "dressing",
     "The right side edge of my dressing table is near the window, light is "
     "best there. The serum should be kept within two hand widths of that "
     "edge only.", DRESSING),
    # 2: two things distributed round a third
    ("J5", "coffee",
     "candles one either side of the tray pls, not stuck back there w the "
     "vase", COFFEE),
    ("J6", "study",
     "The laptop is what I actually work on these days. Can the mouse and the "
     "mug flank it, one to the left and one to the right? Saves me reaching "
     "across.",
     STUDY),
    ("J7", "dining",
     "Reckon the spoon and the glass could sit one each side of my plate? "
     "Everything's crammed down the right and it's doing my head in.",
     DINING_ONE),
    ("J8", "dressing",
     "The lipstick and the makeup brush I am wanting one in front of the "
     "palette and one behind it, because in a row they are falling over "
     "always.", DRESSING),
    # 3: a pronoun whose antecedent is the previous sentence's subject
    ("J9", "dressing",
     "The watch goes on last, once the perfume is done. Could you put it "
     "within a hand's width of the hairbrush so I spot it on my way out?",
     DRESSING),
    ("J10", "study",
     "lamp glares right onto the monitor screen. move it to the left end of "
     "the desk", STUDY),
    ("J11", "coffee",
     "The remote keeps getting buried under the keys on the tray. Just leave "
     "it at the right end of the table instead.", COFFEE),
    ("J12", "dining",
     "The knife is pointing straight at the glass, which looks odd. Would you "
     "turn it so it lies crossways, parallel with my edge of the table?",
     DINING_ONE),
    # 4: a side of another object, "its" = that object
    ("J13", "study",
     "Please could the mug go next to the laptop, on its left side? My right "
     "hand is on the mouse all day long.", STUDY),
    ("J14", "coffee",
     "Kindly place the vase beside the tray on its left side, from the sofa "
     "the flowers are hiding the television.", COFFEE),
    ("J15", "dressing",
     "watch next to the jewelery box on its left side thx", DRESSING),
    ("J16", "dining",
     "I'm a leftie, so I'd like the glass at the plate's left-hand side, "
     "if that's not too much trouble.", DINING_ONE),
    # 5: a group picked by both / the pair / the two / all three
    ("J17", "coffee",
     "Those candles are lovely but the cat is forever sniffing round them. "
     "Both of them in the back right corner, please.", COFFEE),
    ("J18", "dressing",
     "The serum, the cleanser and the moisturiser are what I reach for first "
     "thing. All three at the front, please, not tucked away by the mirror.",
     DRESSING),
    ("J19", "study",
     "Mouse and mug, since my right wrist is broken I must use left hand for "
     "some weeks. The pair of them put on the left side of desk please.",
     STUDY),
    ("J20", "dining",
     "The glasses keep getting knocked when we pass dishes across. Could you "
     "stick the two of them in the middle, between our plates?", DINING_TWO),
    # 6: centred on / with / lined up with the middle of X, with a side
    ("J21", "study",
     "mug straight behind the mouse, centred on it. easier to find without "
     "looking", STUDY),
    ("J22", "coffee",
     "Would it be possible to have the vase in front of the magazine pile, "
     "centred with it? It looks a bit lost where it is now.", COFFEE),
    ("J23", "dressing",
     "The big perfume bottle should sit just behind the hairbrush, lined up "
     "with the middle of it, as that's where my hand goes for it.", DRESSING),
    ("J24", "dining",
     "Set the glass behind the knife, centred on the knife, the way my gran "
     "always laid it.", DINING_ONE),
    # 7: the speaker's own place moved
    ("J25", "dining",
     "I'd like to look out at the garden while I eat tonight, so do my place "
     "over on the opposite side of the table, across from where it usually "
     "goes.", DINING_ONE),
    ("J26", "dining",
     "I'll sit at the left end tonight so I can watch the oven. Put "
     "my things down there, my guest stays where she is.", DINING_TWO),
    ("J27", "study",
     "Today I will be sitting at the right end of the desk, near to the plug "
     "point. Kindly shift my place to there.", STUDY),
    ("J28", "study",
     "gonna work from the back side of the desk today, facing the door. set "
     "my spot up over there", STUDY),
]

KINDS = {f"J{i}": (i - 1) // 4 + 1 for i in range(1, 29)}

TIES = {
    "J1": ("row", "the glass ends the knife-spoon-glass row at the diner's "
                  "edge, y 0.26"),
    "J2": ("edge", "the mug at the right edge, level with the laptop, y 0.75"),
    "J3": ("row", "the vase between the two candles in one row, gaps 0.05 "
                  "and 0.08"),
    "J4": ("row", "the serum ends the skincare row left of the mirror, x "
                  "0.83"),
    "J5": ("row", "the candles in a row with the vase, behind the tray"),
    "J6": ("beside", "the mouse right of the keyboard, in front of the "
                     "laptop; the mug at the right edge"),
    "J7": ("row", "the spoon and the glass both in the row right of the "
                  "plate"),
    "J8": ("beside", "the lipstick and the brush side by side right of the "
                     "palette"),
    "J9": ("beside", "the watch beside the jewellery box at the front left"),
    "J10": ("beside", "the lamp back right, just in front of the monitor"),
    "J11": ("on_top", "the remote on the tray beside the keys"),
    "J12": ("row", "the knife lies front to back in the row right of the "
                   "plate"),
    "J13": ("edge", "the mug at the right edge"),
    "J14": ("central", "the vase in the centre of the table, behind the tray"),
    "J15": ("beside", "the watch right of the jewellery box"),
    "J16": ("row", "the glass at the right end of the row right of the "
                   "plate"),
    "J17": ("row", "the candles in the middle row, either side of the vase"),
    "J18": ("row", "the skincare in a row at the back, left of the mirror"),
    "J19": ("beside", "the mouse right of the keyboard, the mug at the right "
                      "edge"),
    "J20": ("row", "each glass at the end of its diner's row, at the table's "
                   "front and back edges"),
    "J21": ("edge", "the mug at the right edge, 0.30 right of the mouse"),
    "J22": ("central", "the vase in the centre of the table, far right of "
                       "the magazine pile"),
    "J23": ("row", "the large perfume ends the sorted perfume row right of "
                   "the mirror"),
    "J24": ("row", "the glass right of the spoon, in front of the knife's "
                   "back end"),
    "J25": ("edge", "the one setting at the front edge, plate on the centre "
                    "column"),
    "J26": ("central", "both plates on the centre column, settings across "
                       "from each other"),
    "J27": ("central", "the keyboard at the front middle, on the centre "
                       "column"),
    "J28": ("aligned", "monitor, laptop and keyboard on one column with the "
                       "keyboard at the front"),
}

WARN_ABOUT = {
    "J1": ("glass", "30 cm", "my edge"),
    "J2": ("mug", "4 inches", "desk's front"),
    "J3": ("vase", "a foot", "candles"),
    "J4": ("serum", "two hand widths", "that edge"),
    "J5": ("candles", "either side", "tray"),
    "J6": ("mouse", "mug", "one to the left", "laptop"),
    "J7": ("spoon", "glass", "one each side", "plate"),
    "J8": ("lipstick", "makeup brush", "one in front", "behind it", "palette"),
    "J9": ("watch", "it", "hand's width", "hairbrush"),
    "J10": ("lamp", "it", "left end"),
    "J11": ("remote", "it", "right end", "tray"),
    "J12": ("knife", "turn it", "crossways", "parallel"),
    "J13": ("mug", "laptop", "left side"),
    "J14": ("vase", "tray", "left side"),
    "J15": ("watch", "jewelery box", "left side"),
    "J16": ("glass", "plate's left-hand side", "left-hand"),
    "J17": ("candles", "both of them", "back right corner"),
    "J18": ("serum", "cleanser", "moisturiser", "all three", "front"),
    "J19": ("mouse", "mug", "pair of them", "left side"),
    "J20": ("glasses", "two of them", "middle"),
    "J21": ("mug", "mouse", "behind", "centred"),
    "J22": ("vase", "magazine pile", "in front", "centred"),
    "J23": ("perfume", "hairbrush", "behind", "lined up"),
    "J24": ("glass", "knife", "behind", "centred"),
    "J25": ("my place", "opposite side"),
    "J26": ("left end", "my things"),
    "J27": ("right end", "my place"),
    "J28": ("back side", "my spot"),
}

# Objects a request turns off the square (none: J12's turn is a quarter turn).
TURNED = {}
