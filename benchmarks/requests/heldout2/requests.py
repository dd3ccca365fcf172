"""Second held-out set of "wish against the family's default" requests.

Written by an outside helper session kept away from the planner: the author
did not read the planner's code (setitup/), the task-family plugins or rule
programs (plugins/task_families/), the defaults or kinds request sets, the
tests, nor the shared request helpers, did not run setitup at all, and wrote
this set before any planner change made for it.  The author read only the
earlier held-out set (benchmarks/requests/heldout/: its format, its default
objects and the default poses in its selftest.py) and the shared runner
(benchmarks/requests/runner.py), and wrote NEW wishes and sentences: none of
the earlier set's wishes is asked again.

Each request uses the family's default objects (dining: a one-diner or a
two-diner subset of the default names) and states exactly ONE plain wish that
moves an object away from where the family's defaults put it, or ties it to
another object.  Voices vary on purpose: terse commands, polite requests with
a reason, wishes put as what to avoid, relative to a person or to another
object, corners and ends, superlatives, two-part places, a typo or two.

    R           [(id, family, instruction, objects), ...]
    TIES        {id: (tie kind, "the default it fights")}
    WARN_ABOUT  {id: (words a warning about this wish would quote, ...)}
                (lower case, verbatim from the instruction)
    FAMILIES    {family: short description of its defaults}
    TIE_KINDS   {tie kind: short description}

The geometric meaning of every wish is written, and checked, in checks.py.
"""

# Default objects, exactly as the families' default layouts name them.
from family_defaults import (  # noqa: E402,F401
    COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS)



R = [
    # ---------------------------------------------------------------- dining
    ("GD1", "dining",
     "Place for one. Lay the spoon across the top of the plate, dessert "
     "style, instead of next to the knife.",
     DINING_ONE),
    ("GD2", "dining",
     "We're a couple and we like to sit next to each other, not across the "
     "table from each other, so please lay both places along my side.",
     DINING_TWO),
    ("GD3", "dining",
     "Two places please. My friend likes her napkin folded on her plate.",
     DINING_TWO),
    ("GD4", "dining",
     "Dinner for one, but I'm siting on the far side tonight, facing the "
     "window, so set my place at the back edge of the table.",
     DINING_ONE),
    ("GD5", "dining",
     "Table for two - could both our glasses stand together in the middle "
     "of the table, between the plates? We'll share the bottle.",
     DINING_TWO),
    ("GD6", "dining",
     "Set one place. I've only got the use of my right hand at the moment, "
     "so the fork needs to go on the right of the plate too.",
     DINING_ONE),
    ("GD7", "dining",
     "Two of us tonight. My friend is taking the head of the table, the "
     "left-hand short end, so put her place there.",
     DINING_TWO),
    ("GD8", "dining",
     "one setting, and stand the glass above the fork, top left of the "
     "plate - I'm left handed",
     DINING_ONE),
    # ----------------------------------------------------------------- study
    ("GS1", "study",
     "Laptop at the front, on the right.",
     STUDY),
    ("GS2", "study",
     "I don't want the lamp standing in front of the monitor, it throws a "
     "shadow across the screen.",
     STUDY),
    ("GS3", "study",
     "Would you push the monitor into the back left corner? The window is "
     "on the right and the sun glares on the screen in the afternoon.",
     STUDY),
    ("GS4", "study",
     "I mostly work on the laptop these days, so please put the mouse just "
     "to the right of the laptop instead of down by the keyboard.",
     STUDY),
    ("GS5", "study",
     "I do nearly all my typing on the laptop, so I'd like it to be the "
     "closest thing to me on the desk.",
     STUDY),
    ("GS6", "study",
     "put the mug just behind the mouse, so its right there when I reach "
     "forward",
     STUDY),
    ("GS7", "study",
     "Could the lamp go by my right hand, near the front? I like to switch "
     "it off without getting up.",
     STUDY),
    ("GS8", "study",
     "My eyes aren't what they were. Could you bring the monitor forward, "
     "off the back edge, to about the middle of the desk?",
     STUDY),
    # ---------------------------------------------------------------- coffee
    ("GC1", "coffee",
     "Tidy up, and drop my keys on top of the magazine pile, that's where I "
     "always look for them.",
     COFFEE),
    ("GC2", "coffee",
     "Could you tidy the coffee table and stand one of the candles on the "
     "tray? I think it looks nicer there.",
     COFFEE),
    ("GC3", "coffee",
     "Tidy the table, but don't leave the tray right at the edge, the dog "
     "keeps knocking it off.",
     COFFEE),
    ("GC4", "coffee",
     "Please tidy the coffee table and leave the remote at the front, on "
     "the left - that's where my husband sits.",
     COFFEE),
    ("GC5", "coffee",
     "Tidy up please. Could the vase go in front of the magazines? It hides "
     "the pile a bit.",
     COFFEE),
    ("GC6", "coffee",
     "tidy the coffee table with the candles either side of the tray, like "
     "bookends",
     COFFEE),
    ("GC7", "coffee",
     "I'm forever losing the remote. When you tidy, make it the closest "
     "thing to me on the table.",
     COFFEE),
    ("GC8", "coffee",
     "tidy up and put the magazenes right next to the tray so I dont have "
     "to lean over",
     COFFEE),
    # -------------------------------------------------------------- dressing
    ("GT1", "dressing",
     "Could my perfumes go on the left of the mirror instead? The right "
     "side gets the afternoon sun and it spoils them.",
     DRESSING),
    ("GT2", "dressing",
     "Tuck the hairbrush away in the back left corner, I hardly use it.",
     DRESSING),
    ("GT3", "dressing",
     "I don't want the jewelery box at the front of the table, my cat keeps "
     "pawing it open.",
     DRESSING),
    ("GT4", "dressing",
     "My routine goes cleanser, serum, then moisturiser, so please put the "
     "serum between the cleanser and the moisturiser.",
     DRESSING),
    ("GT5", "dressing",
     "Set up my dressing table. I do up my watch with my right hand, so "
     "leave the watch on my right.",
     DRESSING),
    ("GT6", "dressing",
     "Lay the make-up brush on the left of the palette, please.",
     DRESSING),
    ("GT7", "dressing",
     "My eyesight is poor, so I want the mirror to be the closest thing to "
     "me on the table.",
     DRESSING),
    ("GT8", "dressing",
     "The basin's on my right, so keep the cleanser at the front, on the "
     "right.",
     DRESSING),
]

TIES = {
    "GD1": ("row", "knife, spoon, glass in a row right of the plate"),
    "GD2": ("aligned", "the two plates face each other on one column, one "
                       "diner at each long edge"),
    "GD3": ("on_top", "the napkin lies under the fork, beside the plate, "
                      "not on it"),
    "GD4": ("edge", "a lone diner's setting is at the front edge"),
    "GD5": ("edge", "each glass stands at its diner's edge, right of the "
                    "spoon"),
    "GD6": ("beside", "the fork lies left of the plate (on the napkin)"),
    "GD7": ("aligned", "the second diner sits across at the back, mirrored "
                       "on the same column"),
    "GD8": ("beside", "the glass stands right of the plate, past the spoon"),
    "GS1": ("central", "the laptop is on the centre column, in the middle "
                       "depth"),
    "GS2": ("beside", "the lamp stands just in front of the monitor's right "
                      "half"),
    "GS3": ("central", "the monitor is at the back middle, on the centre "
                       "column"),
    "GS4": ("beside", "the mouse is right of the keyboard, at the front"),
    "GS5": ("aligned", "keyboard in front, laptop behind it, monitor at the "
                       "back, on one column"),
    "GS6": ("edge", "the mug sits at the right edge, mid-depth, right of "
                    "the mouse's column"),
    "GS7": ("edge", "the lamp stands at the back right"),
    "GS8": ("edge", "the monitor stands at the back edge"),
    "GC1": ("on_top", "the keys lie on the tray"),
    "GC2": ("row", "candle, vase, candle in a row in the middle"),
    "GC3": ("edge", "the tray sits right at the front edge"),
    "GC4": ("on_top", "the remote lies on the tray, front middle"),
    "GC5": ("central", "the vase is at the table's centre"),
    "GC6": ("row", "the candles flank the vase, not the tray"),
    "GC7": ("beside", "the keys are left of the remote on the tray, nearer "
                      "the front edge than the remote"),
    "GC8": ("edge", "the magazines sit at the back left"),
    "GT1": ("beside", "the perfumes stand right of the mirror"),
    "GT2": ("edge", "the hairbrush is at the front right"),
    "GT3": ("edge", "the jewellery box is at the front left"),
    "GT4": ("row", "the skincare row goes moisturiser, cleanser, serum "
                   "from the left"),
    "GT5": ("beside", "the watch lies beside the jewellery box, on the left "
                      "side"),
    "GT6": ("beside", "the make-up brush lies right of the palette"),
    "GT7": ("edge", "the mirror stands at the back edge"),
    "GT8": ("row", "the cleanser is in the skincare row at the back left"),
}

WARN_ABOUT = {
    "GD1": ("spoon across the top of the plate", "dessert style"),
    "GD2": ("next to each other", "not across the table",
            "both places along my side"),
    "GD3": ("napkin folded on her plate",),
    "GD4": ("far side", "back edge"),
    "GD5": ("glasses stand together in the middle", "between the plates"),
    "GD6": ("fork needs to go on the right of the plate",),
    "GD7": ("head of the table", "left-hand short end"),
    "GD8": ("glass above the fork", "top left of the plate"),
    "GS1": ("laptop at the front, on the right",),
    "GS2": ("lamp standing in front of the monitor",),
    "GS3": ("monitor into the back left corner",),
    "GS4": ("mouse just to the right of the laptop",),
    "GS5": ("closest thing to me",),
    "GS6": ("mug just behind the mouse",),
    "GS7": ("lamp go by my right hand", "near the front"),
    "GS8": ("monitor forward", "middle of the desk"),
    "GC1": ("keys on top of the magazine pile",),
    "GC2": ("candles on the tray",),
    "GC3": ("tray right at the edge",),
    "GC4": ("remote at the front, on the left",),
    "GC5": ("vase go in front of the magazines",),
    "GC6": ("candles either side of the tray",),
    "GC7": ("closest thing to me",),
    "GC8": ("magazenes right next to the tray",),
    "GT1": ("perfumes go on the left of the mirror",),
    "GT2": ("hairbrush away in the back left corner",),
    "GT3": ("jewelery box at the front",),
    "GT4": ("serum between the cleanser and the moisturiser",),
    "GT5": ("watch on my right",),
    "GT6": ("make-up brush on the left of the palette",),
    "GT7": ("mirror to be the closest thing to me",),
    "GT8": ("cleanser at the front, on the right",),
}
