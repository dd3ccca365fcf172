"""kinds6: 32 one-wish requests, four for each of eight kinds of language: degree
words that sharpen a place, where people sit along the table, a pronoun whose
antecedent is in an earlier sentence, a collective or compound name for a group,
a group kept to one side of an object (either side allowed), beyond an object's
edge, a clear gap with a size, and an order by distance or by size.  One request
of each kind per family.

Written by an outside helper session kept away from the planner, BEFORE the
mechanisms that will read these kinds of language were built: the author read
no planner code, task-family plugins, rule programs, tests, command line code
or docs, nor any request set under benchmarks/requests/ except kinds5 (the
model for this folder's structure); only kinds5, the shared runner, the shared
family defaults, defaults/check.py (the layout class) and the paper.  It did
not run setitup or git.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE plain wish that differs
from the family's default layout.  Ids by kind, each kind once over the
families in the order dining, study, coffee, dressing:

    1  U1-U4    degree words that sharpen a place ("way over on the left",
                "right at the front edge", "well back", "much closer to me");
                the place AND its degree are checked
    2  U5-U8    where people sit along the table ("sit side by side along my
                edge of the table", "sat at the right-hand end of the desk",
                "sit at the left end of the sofa", "she sits at the left end");
                the plates / the sitter's things are checked where the seats
                put them
    3  U9-U12   a pronoun or short reference whose antecedent is in an earlier
                sentence ("There's a dessert spoon ... Could you lay that above
                the plate?", "The lamp is ... Stand it to the left of ...");
                the wish is checked on the antecedent
    4  U13-U16  a collective or compound name ("all the cutlery", "both
                screens", "the magazine stack", "my skincare bits"); the whole
                group is checked
    5  U17-U20  a group kept to one side of an object, either side allowed
                ("all on one side of the plate - either side's fine"); passes
                when all are on the same side, whichever
    6  U21-U24  beyond an object's edge, sideways or in depth ("beyond the far
                edge of the plate", "out past the right-hand end of the
                monitor"); the whole footprint must be past that edge
    7  U25-U28  a clear gap with a size ("at least a hand's width", "at least
                as deep as the keyboard itself", "at least 20 cm", "a couple
                inches"); the footprint gap is checked against the size
    8  U29-U32  an order by distance or by size ("spoon closest, then fork,
                knife on the outside", "ordered by size from the mirror
                outwards"); every step of the order is checked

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
    beside this folder (benchmarks/requests/ once kinds6 sits there), else the
    project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds6: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: E402,F401

KIND_NAMES = {
    1: "degree words that sharpen a place (way over on the left, right at the "
       "front edge, well back, much closer to me)",
    2: "where people sit along the table (side by side along my edge, sat at "
       "the right-hand end, she sits at the left end)",
    3: "a pronoun or short reference whose antecedent is in an earlier "
       "sentence (There's a dessert spoon ... lay that above the plate)",
    4: "a collective or compound name for a group (all the cutlery, both "
       "screens, the magazine stack, my skincare bits)",
    5: "a group kept to one side of an object, either side allowed (all on "
       "one side of the plate - either side's fine)",
    6: "beyond an object's edge, sideways or in depth (beyond the far edge of "
       "the plate, out past the right-hand end of the monitor)",
    7: "a clear gap with a size (at least a hand's width, at least as deep as "
       "the keyboard, at least 20 cm, a couple inches)",
    8: "an order by distance or by size (spoon closest, then fork, knife on "
       "the outside; ordered by size from the mirror outwards)",
}

R = [
    # ------------------------------------------ 1: degree words on a place
    ("U1", "dining",
     "Just me tonight. Could the glass go way over on the left, pretty much "
     "at the end of the table?",
     DINING_ONE),
    ("U2", "study",
     "mug right at the front edge of the desk pls, where i can grab it "
     "without looking",
     STUDY),
    ("U3", "coffee",
     "Would you mind putting the vase well back on the coffee table? It "
     "rather blocks the telly where it is.",
     COFFEE),
    ("U4", "dressing",
     "Could the large perfume be much closer to me? It's the one I wear "
     "every day.",
     DRESSING),
    # -------------------------------------- 2: where people sit along it
    ("U5", "dining",
     "Dinner for two - we'd like to sit side by side along my edge of the "
     "table rather than facing each other across it.",
     DINING_TWO),
    ("U6", "study",
     "I'll be sat at the right-hand end of the desk today, so the keyboard "
     "and mouse want to be down that end, in front of me.",
     STUDY),
    ("U7", "coffee",
     "I always sit at the left end of the sofa - could the keys and the "
     "remote be in front of me there?",
     COFFEE),
    ("U8", "dressing",
     "The hairbrush is my daughter's, and she sits at the left end of the "
     "dressing table, so put it in front of where she sits.",
     DRESSING),
    # ------------------------- 3: a reference back to an earlier sentence
    ("U9", "dining",
     "Only me eating. There's a dessert spoon in with the cutlery. Could "
     "you lay that above the plate?",
     DINING_ONE),
    ("U10", "study",
     "The lamp is an old anglepoise with a heavy base. Stand it to the left "
     "of the monitor, please.",
     STUDY),
    ("U11", "coffee",
     "The tray's new and I'm quite proud of it! Could it go at the left end "
     "of the table?",
     COFFEE),
    ("U12", "dressing",
     "I use the moisturiser every single morning. Can you put it next to "
     "the palette?",
     DRESSING),
    # --------------------------------- 4: a collective or compound name
    ("U13", "dining",
     "Table for one, please, and put all the cutlery to the right of the "
     "plate.",
     DINING_ONE),
    ("U14", "study",
     "can both screens go on the left half of the desk? the window glare "
     "hits the right side in the afternoon",
     STUDY),
    ("U15", "coffee",
     "Tidy up, and pop the magazine stack in the front right-hand corner, "
     "cheers.",
     COFFEE),
    ("U16", "dressing",
     "Could all my skincare bits move over to the right of the mirror, "
     "please?",
     DRESSING),
    # ---------------------------- 5: all on one side, either side allowed
    ("U17", "dining",
     "Setting for one, please. I'd like the knife, fork and spoon all on "
     "one side of the plate - either side's fine.",
     DINING_ONE),
    ("U18", "study",
     "Put the lamp and the mug on the same side of the laptop; I don't mind "
     "which side.",
     STUDY),
    ("U19", "coffee",
     "could both candles go on the same side of the vase? either side, not "
     "fussy",
     COFFEE),
    ("U20", "dressing",
     "Keep the three perfumes and the moisturiser, cleanser and serum all "
     "on one side of the mirror - honestly don't mind which.",
     DRESSING),
    # ------------------------------------ 6: beyond an object's edge
    ("U21", "dining",
     "Lunch for one. Could the glass stand back beyond the far edge of the "
     "plate? I keep catching it with my sleeve.",
     DINING_ONE),
    ("U22", "study",
     "Move the lamp out past the right-hand end of the monitor so it stops "
     "glaring on the screen.",
     STUDY),
    ("U23", "coffee",
     "remote futher left than the left end of the tray pls, i always loose "
     "it on there",
     COFFEE),
    ("U24", "dressing",
     "Lipstick out in front of the palette, please - properly clear of its "
     "front edge, not level with it.",
     DRESSING),
    # ---------------------------------------- 7: a gap with a size
    ("U25", "dining",
     "Just for me. Please leave at least a hand's width between the fork "
     "and the plate.",
     DINING_ONE),
    ("U26", "study",
     "Leave room between the keyboard and the laptop - at least as deep as "
     "the keyboard itself - so I can write notes in there.",
     STUDY),
    ("U27", "coffee",
     "Please keep both candles at least 20 cm from the vase. The flowers in "
     "it are dried and I'm paranoid about fire.",
     COFFEE),
    ("U28", "dressing",
     "Can you leave a couple inches between each of the perfumes? They're "
     "glass and they clink together.",
     DRESSING),
    # ------------------------------- 8: an order by distance or by size
    ("U29", "dining",
     "dinner for one. cutlery in order going out from the plate: spoon "
     "closest, then fork, knife on the outside",
     DINING_ONE),
    ("U30", "study",
     "Mug closest to me, then the mouse, and the lamp can be the furthest "
     "away - that's roughly how often I reach for them.",
     STUDY),
    ("U31", "coffee",
     "Could you order the tray, vase and candles by size going away from "
     "me: candles nearest, then the vase, and the big tray furthest back?",
     COFFEE),
    ("U32", "dressing",
     "I'd like the perfumes ordered by size from the mirror outwards, "
     "largest first and smallest at the far end.",
     DRESSING),
]

KINDS = {f"U{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "U1": ("row", "the glass ends the knife-spoon-glass row right of the "
                  "plate"),
    "U2": ("edge", "the mug sits at the right edge, mid-depth"),
    "U3": ("central", "the vase is at the table's centre, between the "
                      "candles"),
    "U4": ("row", "the large perfume ends the sorted perfume row right of "
                  "the mirror, at the back"),
    "U5": ("aligned", "the second diner sits across at the back, the plates "
                      "facing each other on the centre column"),
    "U6": ("central", "the keyboard is at the front middle, on the centre "
                      "column"),
    "U7": ("on_top", "the keys and the remote lie on the tray at the front "
                     "middle"),
    "U8": ("edge", "the hairbrush is at the front right"),
    "U9": ("row", "the spoon is in the knife-spoon-glass row right of the "
                  "plate"),
    "U10": ("edge", "the lamp stands at the back right, in front of the "
                    "monitor's right half"),
    "U11": ("edge", "the tray sits at the front edge, in the middle"),
    "U12": ("row", "the moisturiser starts the skincare row at the back "
                   "left"),
    "U13": ("on_top", "the fork lies on the napkin, left of the plate"),
    "U14": ("aligned", "monitor and laptop on one centre column"),
    "U15": ("edge", "the magazines are stacked at the back left"),
    "U16": ("row", "the skincare stands in a row left of the mirror"),
    "U17": ("beside", "the fork is left of the plate, the knife and spoon "
                      "right of it"),
    "U18": ("edge", "the mug sits at the right edge, the lamp at the back "
                    "right in front of the monitor"),
    "U19": ("row", "candle, vase, candle in a row across the middle"),
    "U20": ("row", "the skincare row left of the mirror, the perfumes "
                   "sorted right of it"),
    "U21": ("row", "the glass stands at the front, ending the row right of "
                   "the plate"),
    "U22": ("edge", "the lamp stands at the back right, within the "
                    "monitor's width"),
    "U23": ("on_top", "the remote lies on the tray"),
    "U24": ("beside", "the lipstick lies right of the palette, level with "
                      "it"),
    "U25": ("beside", "the fork lies on the napkin close left of the "
                      "plate"),
    "U26": ("aligned", "keyboard and laptop on one column, almost "
                       "touching"),
    "U27": ("row", "the candles flank the vase closely in a row"),
    "U28": ("row", "the perfumes stand sorted in a tight row"),
    "U29": ("beside", "the fork is left of the plate, knife then spoon "
                      "right of it"),
    "U30": ("edge", "the mug sits at the right edge, further than the "
                    "mouse by the keyboard"),
    "U31": ("edge", "the tray sits at the front edge, the vase and candles "
                    "behind it"),
    "U32": ("row", "the perfumes stand sorted small to large going out "
                   "from the mirror"),
}

WARN_ABOUT = {
    "U1": ("way over on the left",),
    "U2": ("right at the front edge",),
    "U3": ("well back",),
    "U4": ("much closer to me",),
    "U5": ("side by side", "along my edge of the table"),
    "U6": ("right-hand end of the desk", "down that end"),
    "U7": ("left end of the sofa", "in front of me there"),
    "U8": ("left end of the dressing table", "in front of where she sits"),
    "U9": ("above the plate",),
    "U10": ("left of the monitor",),
    "U11": ("left end of the table",),
    "U12": ("next to the palette",),
    "U13": ("cutlery",),
    "U14": ("both screens", "left half"),
    "U15": ("magazine stack", "front right-hand corner"),
    "U16": ("skincare",),
    "U17": ("one side of the plate",),
    "U18": ("same side of the laptop",),
    "U19": ("same side of the vase",),
    "U20": ("one side of the mirror",),
    "U21": ("beyond the far edge",),
    "U22": ("past the right-hand end",),
    "U23": ("left end of the tray",),
    "U24": ("in front of the palette", "clear of its front edge"),
    "U25": ("hand's width",),
    "U26": ("as deep as the keyboard",),
    "U27": ("20 cm",),
    "U28": ("couple inches",),
    "U29": ("spoon closest", "in order going out from the plate"),
    "U30": ("closest to me", "furthest away"),
    "U31": ("by size", "furthest back"),
    "U32": ("ordered by size",),
}
