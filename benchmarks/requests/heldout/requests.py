"""Held-out "wish against the family's default" requests.

Written by an outside helper session, kept away from the planner: the author
did not read the planner's code (setitup/planning/, the families' planner.py
or rule programs) nor the existing defaults request set (its requests.py and
check.py), and wrote this set before any planner change made for it.  The
author only looked at what a user can see: ``setitup families show FAMILY``
and the default layout of ``setitup arrange --family FAMILY`` for dining,
study, coffee and dressing.

Each request uses the family's default objects (dining: a one-diner or a
two-diner subset of the default names) and states exactly ONE plain wish that
moves an object away from where the family's defaults put it, or ties it to
another object.  The voices vary on purpose (terse, chatty, polite, with a
reason, British and American words, a typo or two).

    R           [(id, family, instruction, objects), ...]
    TIES        {id: (tie kind, "the default it fights")}
    WARN_ABOUT  {id: (words a warning about this wish would quote, ...)}
    FAMILIES    {family: short description of its defaults}
    TIE_KINDS   {tie kind: short description}

The geometric meaning of every wish is written, and checked, in checks.py.
"""

# Default objects, exactly as the families' default layouts name them.
from family_defaults import (  # noqa: E402,F401
    COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS)



R = [
    # ---------------------------------------------------------------- dining
    ("HD1", "dining",
     "Just setting a place for myself tonight. Please don't put the fork on "
     "the napkin, I want it lying on the bare table.",
     DINING_ONE),
    ("HD2", "dining",
     "Table for two please. I'd like my napkin under my knife rather than "
     "under the fork.",
     DINING_TWO),
    ("HD3", "dining",
     "set for one, glass on the left of the plate pls, I always knock it "
     "over with my right elbow",
     DINING_ONE),
    ("HD4", "dining",
     "Could you lay a place for one, and swap the knife and spoon round so "
     "the spoon sits closest to the plate?",
     DINING_ONE),
    ("HD5", "dining",
     "Dinner for one. I'll be sitting at the front edge but right down at "
     "the left end, not in the middle, so put my place there.",
     DINING_ONE),
    ("HD6", "dining",
     "Setting for me and a friend, but we don't want to sit directly "
     "opposite each other: put my friend's place on the far side, down at "
     "the end to my right.",
     DINING_TWO),
    ("HD7", "dining",
     "My guest sits across from me and she's left-handed, so please put her "
     "knife on her left.",
     DINING_TWO),
    ("HD8", "dining",
     "Dinner for two. Could my water glass stand just behind my plate, on "
     "the far side of it from me?",
     DINING_TWO),
    # ----------------------------------------------------------------- study
    ("HS1", "study",
     "I'm a lefty. Mouse goes on the left of the keyboard.",
     STUDY),
    ("HS2", "study",
     "Could you set up my desk with the laptop pushed over to the left end? "
     "It's only a second screen, the monitor is the main one.",
     STUDY),
    ("HS3", "study",
     "desk setup please, lamp in the back left corner",
     STUDY),
    ("HS4", "study",
     "Hi! Could you set up my desk? One thing: I'd love the mug to sit right "
     "next to the lamp, so I don't catch it with my elbow.",
     STUDY),
    ("HS5", "study",
     "Please put the monitor and the laptop side by side, with the monitor "
     "to the right of the laptop, rather than one behind the other.",
     STUDY),
    ("HS6", "study",
     "Would you mind sliding the keyboard over to the right-hand side of the "
     "desk? Thanks.",
     STUDY),
    ("HS7", "study",
     "Set up my study desk. Please put the lamp to the left of the monitor, "
     "the light from the right glares on the screen.",
     STUDY),
    ("HS8", "study",
     "Put my coffee mug at the opposite end of the desk from the mouse, I "
     "keep nocking it over.",
     STUDY),
    # ---------------------------------------------------------------- coffee
    ("HC1", "coffee",
     "Tidy the coffee table, but take the remote off the tray and leave it "
     "next to the tray instead.",
     COFFEE),
    ("HC2", "coffee",
     "Please tidy up the coffee table. Don't stack the magazines - lay them "
     "out side by side so I can see the covers.",
     COFFEE),
    ("HC3", "coffee",
     "Can you tidy the coffee tabel and put the vase down at the right end, "
     "not in the middle?",
     COFFEE),
    ("HC4", "coffee",
     "Tidy up please, and put both candles to the left of the vase.",
     COFFEE),
    ("HC5", "coffee",
     "Could you tidy the coffee table? I'd like the tray at the back, by the "
     "far edge, rather than at the front.",
     COFFEE),
    ("HC6", "coffee",
     "tidy the coffee table, tray in the front left corner plz",
     COFFEE),
    ("HC7", "coffee",
     "Tidy the table for me. On the tray, I'd like the keys to the right of "
     "the remote.",
     COFFEE),
    ("HC8", "coffee",
     "Could you tidy up the coffee table and keep the magazines at the front "
     "on my right, so I can grab one from the couch?",
     COFFEE),
    # -------------------------------------------------------------- dressing
    ("HT1", "dressing",
     "Set up my dressing table; the light is best on the left, so put the "
     "mirror at the left end.",
     DRESSING),
    ("HT2", "dressing",
     "Line my perfumes up from largest to smallest, left to right, please.",
     DRESSING),
    ("HT3", "dressing",
     "Could you arrange my vanity? I'd like the jewelry box in the back "
     "right corner.",
     DRESSING),
    ("HT4", "dressing",
     "Sort out my dressing table, and rest my watch on top of the jewellery "
     "box.",
     DRESSING),
    ("HT5", "dressing",
     "set up the dressing table with the hairbrush right next to the mirror",
     DRESSING),
    ("HT6", "dressing",
     "Please tidy my dressing table. I put moisturizer on last, after my "
     "make-up, so keep it next to the palette.",
     DRESSING),
    ("HT7", "dressing",
     "I'm right-handed and do my make-up on that side, so I'd like the "
     "palette on the right side of the table.",
     DRESSING),
    ("HT8", "dressing",
     "Arrange my dressing table, but put the lipstick in front of the "
     "palette, closer to me.",
     DRESSING),
]

TIES = {
    "HD1": ("on_top", "the fork lies on the napkin"),
    "HD2": ("on_top", "the napkin is under the fork, left of the plate"),
    "HD3": ("beside", "the glass stands right of the plate, past the spoon"),
    "HD4": ("row", "knife next to the plate, then spoon, then glass, in a row"),
    "HD5": ("central", "a lone diner's plate sits on the centre column"),
    "HD6": ("aligned", "the two plates face each other on one column, "
                       "mirror-symmetric"),
    "HD7": ("beside", "each diner's knife is on that diner's right (table "
                      "left for the diner at the back)"),
    "HD8": ("edge", "the glass stands at the diner's front edge, right of "
                    "the spoon"),
    "HS1": ("beside", "the mouse is right of the keyboard"),
    "HS2": ("central", "the laptop is on the centre column, in the middle"),
    "HS3": ("edge", "the lamp stands at the back right"),
    "HS4": ("edge", "the mug sits at the right edge, mid-depth"),
    "HS5": ("aligned", "monitor, laptop and keyboard on one column, monitor "
                       "behind the laptop"),
    "HS6": ("central", "the keyboard is on the centre column"),
    "HS7": ("beside", "the lamp is in the right half, right of the "
                      "monitor's middle"),
    "HS8": ("edge", "the mug sits at the right edge, the same end as the "
                    "mouse"),
    "HC1": ("on_top", "the remote lies on the tray"),
    "HC2": ("on_top", "the magazines are stacked on each other"),
    "HC3": ("central", "the vase is at the table's centre"),
    "HC4": ("row", "candle, vase, candle in a row, a candle either side"),
    "HC5": ("edge", "the tray is at the front edge"),
    "HC6": ("central", "the tray is on the centre column at the front"),
    "HC7": ("beside", "the keys are left of the remote on the tray"),
    "HC8": ("edge", "the magazines sit at the back left"),
    "HT1": ("central", "the mirror is on the centreline at the back"),
    "HT2": ("row", "the perfumes are sorted small to large, left to right"),
    "HT3": ("edge", "the jewellery box is at the front left"),
    "HT4": ("beside", "the watch lies beside (right of) the jewellery box"),
    "HT5": ("edge", "the hairbrush is at the front right corner"),
    "HT6": ("row", "the moisturiser heads the skincare row left of the "
                   "mirror"),
    "HT7": ("aligned", "the palette is on the column under the mirror"),
    "HT8": ("beside", "the lipstick lies right of the palette"),
}

WARN_ABOUT = {
    "HD1": ("don't put the fork on the napkin",),
    "HD2": ("napkin under my knife",),
    "HD3": ("glass on the left of the plate",),
    "HD4": ("swap the knife and spoon", "spoon sits closest to the plate"),
    "HD5": ("left end", "not in the middle"),
    "HD6": ("directly opposite", "the end to my right"),
    "HD7": ("left-handed", "her knife on her left"),
    "HD8": ("behind my plate",),
    "HS1": ("lefty", "left of the keyboard"),
    "HS2": ("laptop pushed over to the left end",),
    "HS3": ("lamp in the back left corner",),
    "HS4": ("next to the lamp",),
    "HS5": ("side by side", "monitor to the right of the laptop"),
    "HS6": ("keyboard over to the right-hand side",),
    "HS7": ("lamp to the left of the monitor",),
    "HS8": ("opposite end of the desk from the mouse",),
    "HC1": ("remote off the tray", "next to the tray"),
    "HC2": ("don't stack the magazines", "side by side"),
    "HC3": ("vase down at the right end", "not in the middle"),
    "HC4": ("both candles to the left of the vase",),
    "HC5": ("tray at the back", "far edge"),
    "HC6": ("tray in the front left corner",),
    "HC7": ("keys to the right of the remote",),
    "HC8": ("magazines at the front on my right",),
    "HT1": ("mirror at the left end",),
    "HT2": ("largest to smallest",),
    "HT3": ("jewelry box in the back right corner",),
    "HT4": ("watch on top of the jewellery box",),
    "HT5": ("hairbrush right next to the mirror",),
    "HT6": ("moisturizer", "next to the palette"),
    "HT7": ("palette on the right side",),
    "HT8": ("lipstick in front of the palette", "closer to me"),
}
