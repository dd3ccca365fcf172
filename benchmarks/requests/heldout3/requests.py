"""Held-out "wish against the family's default" requests, third set.

Written by an outside helper session kept away from the planner: the author
did not read the planner's code (setitup/), the task-family plugins or their
rule programs, the tests, nor the request sets defaults/, kinds/, kinds2/ or
heldout2's requests and checks, did not run setitup, and wrote this set
before any planner change made for it.  The author read only the earlier
held-out set (../heldout/, for its format, default objects and default
poses), heldout2's README, selftest and check.py, the shared runner and
../family_defaults.py, and asks none of the earlier sets' wishes again.

Each request uses the family's default objects (dining: a one-diner or a
two-diner subset of the default names) and states exactly ONE plain wish that
moves an object away from where the family's defaults put it, or ties it to
another object.  The voices vary on purpose (terse, chatty, polite with a
reason, what to avoid, relative to a person or to another object, corners,
ends, edges, superlatives, two-part places, orderings, a left-handed person,
a typo or two).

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
    ("XD1", "dining",
     "Table for one, please. The soup spoon should be the outermost thing "
     "on the right, further out than the glass.",
     DINING_ONE),
    ("XD2", "dining",
     "I've got my right arm in a sling for a few weeks, so could you put "
     "everything for my place on the left of the plate? Nothing on the "
     "right, please.",
     DINING_ONE),
    ("XD3", "dining",
     "Dinner for two tonight, but the right-hand end of the table is covered "
     "in my jigsaw, so could you set both places down at the left end? Still "
     "accross from each other is fine.",
     DINING_TWO),
    ("XD4", "dining",
     "Me and my partner always share food, so push our two plates together "
     "in the middle of the table, right next to each other!",
     DINING_TWO),
    ("XD5", "dining",
     "Just me tonight. Could the glass go directly to the right of my plate, "
     "in between the plate and the knife? I keep reaching over the cutlery "
     "otherwise.",
     DINING_ONE),
    ("XD6", "dining",
     "So we can clink without stretching, please put our two glasses "
     "directly across the table from each other.",
     DINING_TWO),
    ("XD7", "dining",
     "Since my stroke I can't reach very far. Please make the glass the "
     "nearest thing to me, even nearer than the plate.",
     DINING_ONE),
    ("XD8", "dining",
     "set for one. napkin out on the far right pls, beyond the glass",
     DINING_ONE),
    # ----------------------------------------------------------------- study
    ("XS1", "study",
     "I'm left handed, so could the mug live in the front left corner of the "
     "desk? That's where my hand goes for it.",
     STUDY),
    ("XS2", "study",
     "Slide the laptop back until it's right up against the monitor, please. "
     "I need the space in front of it for my notebook.",
     STUDY),
    ("XS3", "study",
     "Could the lamp go right beside the keyboard, on its left? I'm "
     "right-handed and jot notes there, so I want the light coming from the "
     "left.",
     STUDY),
    ("XS4", "study",
     "My cat sleeps on the right-hand end of the desk, so keep that end "
     "completely clear. Nothing there at all.",
     STUDY),
    ("XS5", "study",
     "I'd like the lamp behind the monitor, shining on the wall as a "
     "backlight, not in front of it.",
     STUDY),
    ("XS6", "study",
     "Please put my mug beside the monitor, just off its right end, well "
     "away from the keyboard.",
     STUDY),
    ("XS7", "study",
     "push the laptop into the back left corner, its only for music",
     STUDY),
    ("XS8", "study",
     "Could you stand the lamp in between the laptop and my mug, so one "
     "light does for both?",
     STUDY),
    # ---------------------------------------------------------------- coffee
    ("XC1", "coffee",
     "Tidy the coffee table. Instead of one on each side of the vase, I'd "
     "like both candles in front of it, with the vase behind them.",
     COFFEE),
    ("XC2", "coffee",
     "We've got a toddler now. Could you tidy up and keep both candles at "
     "the back of the table, well out of her reach?",
     COFFEE),
    ("XC3", "coffee",
     "tidy the coffee table, tray smack in the middle of it, not at the "
     "front edge",
     COFFEE),
    ("XC4", "coffee",
     "When you tidy up, could the pile of magazines go behind the vase, in "
     "the middle at the back? Stuck in the corner they just get forgotten.",
     COFFEE),
    ("XC5", "coffee",
     "Tidy up please, but don't put my keys on the tray. Leave them in the "
     "front right corner, nearest the door.",
     COFFEE),
    ("XC6", "coffee",
     "Tidy the coffee table, and put the magazines right next to the tray so "
     "I can grab one when I grab the remote.",
     COFFEE),
    ("XC7", "coffee",
     "Tidy up, and on the tray put the keys in front of the remote, closer "
     "to the edge, not beside it.",
     COFFEE),
    ("XC8", "coffee",
     "Could you tidy the coffee table and split the magazines into two piles "
     "of two? One tall stack keeps sliding over.",
     COFFEE),
    # -------------------------------------------------------------- dressing
    ("XT1", "dressing",
     "Please arrange my skincare in the order I use it, left to right: "
     "cleanser first, then serum, then moisturiser.",
     DRESSING),
    ("XT2", "dressing",
     "I keep my jewelry box right next to the mirror so I can see the "
     "earrings as I put them in. Could you set it up like that?",
     DRESSING),
    ("XT3", "dressing",
     "Can you swap the places of the hairbrush and the jewellery box? I'm "
     "forever reaching across for my rings.",
     DRESSING),
    ("XT4", "dressing",
     "I allways forget my watch. Make it the closest thing to me on the "
     "table so I see it first.",
     DRESSING),
    ("XT5", "dressing",
     "Line the perfumes up from front to back, smallest at the front nearest "
     "me and the biggest at the back.",
     DRESSING),
    ("XT6", "dressing",
     "keep my brushes together - the make-up brush should lie right by the "
     "hairbrush",
     DRESSING),
    ("XT7", "dressing",
     "Could the palette sit in front of my skincare bottles instead of under "
     "the mirror? That's the spot where I do my face.",
     DRESSING),
    ("XT8", "dressing",
     "I'm right-handed and use the moisturiser all day, so put it on the "
     "right of the mirror, please.",
     DRESSING),
]

TIES = {
    "XD1": ("row", "knife, spoon, glass in a row right of the plate, the "
                   "glass outermost"),
    "XD2": ("beside", "the knife, spoon and glass stand right of the plate"),
    "XD3": ("central", "the two plates sit on the centre column, facing "
                       "each other"),
    "XD4": ("edge", "each plate sits at its own diner's edge of the table"),
    "XD5": ("row", "knife next to the plate, then spoon, then glass"),
    "XD6": ("aligned", "the far setting mirrors the near one, so the two "
                       "glasses stand at opposite ends of the column"),
    "XD7": ("edge", "the glass stands at the diner's front edge, out past "
                    "the spoon"),
    "XD8": ("on_top", "the napkin lies under the fork, left of the plate"),
    "XS1": ("edge", "the mug sits at the right edge, mid-depth"),
    "XS2": ("central", "the laptop sits in the middle of the desk, "
                       "mid-depth, clear of the monitor"),
    "XS3": ("edge", "the lamp stands at the back right, just in front of "
                    "the monitor"),
    "XS4": ("edge", "the mug sits at the right edge and the mouse out at "
                    "the right, the keyboard and monitor spanning the middle"),
    "XS5": ("beside", "the lamp stands in front of the monitor"),
    "XS6": ("edge", "the mug sits at the right edge, mid-depth, near the "
                    "front"),
    "XS7": ("central", "the laptop sits on the centre column, in the middle"),
    "XS8": ("edge", "the lamp stands at the back right, just in front of "
                    "the monitor"),
    "XC1": ("row", "candle, vase, candle in a row, a candle either side"),
    "XC2": ("central", "the candles flank the vase at the centre of the "
                       "table"),
    "XC3": ("edge", "the tray sits at the front edge"),
    "XC4": ("edge", "the magazines sit stacked at the back left"),
    "XC5": ("on_top", "the keys lie on the tray, left of the remote"),
    "XC6": ("edge", "the magazines sit at the back left, away from the tray"),
    "XC7": ("beside", "the keys lie left of the remote on the tray"),
    "XC8": ("on_top", "the magazines are stacked in one pile"),
    "XT1": ("row", "the skincare stands in a row left of the mirror: "
                   "moisturiser, cleanser, serum"),
    "XT2": ("edge", "the jewellery box sits at the front left"),
    "XT3": ("edge", "the jewellery box is at the front left, the hairbrush "
                    "at the front right"),
    "XT4": ("beside", "the watch lies right of the jewellery box, at the "
                      "front left"),
    "XT5": ("row", "the perfumes stand in a left-to-right row, small to "
                   "large, right of the mirror"),
    "XT6": ("beside", "the make-up brush lies right of the palette, by the "
                      "lipstick"),
    "XT7": ("aligned", "the palette sits on the column under the mirror"),
    "XT8": ("row", "the moisturiser stands at the left end of the skincare "
                   "row, left of the mirror"),
}

# Lower case: the runner matches these against lower-cased warnings.
WARN_ABOUT = {
    "XD1": ("outermost thing on the right", "further out than the glass"),
    "XD2": ("on the left of the plate", "nothing on the right"),
    "XD3": ("both places down at the left end",),
    "XD4": ("push our two plates together", "right next to each other"),
    "XD5": ("in between the plate and the knife",),
    "XD6": ("glasses directly across the table from each other",),
    "XD7": ("glass the nearest thing to me", "nearer than the plate"),
    "XD8": ("napkin out on the far right", "beyond the glass"),
    "XS1": ("front left corner",),
    "XS2": ("right up against the monitor",),
    "XS3": ("lamp go right beside the keyboard", "on its left"),
    "XS4": ("right-hand end of the desk", "keep that end completely clear"),
    "XS5": ("lamp behind the monitor",),
    "XS6": ("mug beside the monitor", "off its right end"),
    "XS7": ("laptop into the back left corner",),
    "XS8": ("lamp in between the laptop and my mug",),
    "XC1": ("both candles in front of it", "vase behind them"),
    "XC2": ("candles at the back of the table",),
    "XC3": ("tray smack in the middle", "not at the front edge"),
    "XC4": ("magazines go behind the vase", "in the middle at the back"),
    "XC5": ("don't put my keys on the tray", "front right corner"),
    "XC6": ("magazines right next to the tray",),
    "XC7": ("keys in front of the remote",),
    "XC8": ("two piles of two",),
    "XT1": ("cleanser first", "then serum", "then moisturiser"),
    "XT2": ("jewelry box right next to the mirror",),
    "XT3": ("swap the places of the hairbrush and the jewellery box",),
    "XT4": ("closest thing to me",),
    "XT5": ("from front to back", "smallest at the front"),
    "XT6": ("make-up brush", "right by the hairbrush"),
    "XT7": ("palette sit in front of my skincare bottles",
            "instead of under the mirror"),
    "XT8": ("on the right of the mirror",),
}
