"""kinds2: 28 one-wish requests, four for each of seven kinds of language.

Written by an outside helper session kept away from the planner: the author
read no planner code, rule programs or vocabulary, nor the defaults, kinds or
heldout2 request sets; only the earlier heldout set (for its format, its
default objects and its default layouts) and the shared runner.  It was
written after the planner's mechanisms for these kinds of language were
built, as a test of whether those mechanisms generalise to sentences their
builders never saw.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE plain wish that differs
from the family's default layout.  Each family gets one request of each kind:

    1  stacking said from below   ("the napkin beneath the spoon": the spoon
                                   then stands on the napkin)
    2  swapping two things        ("switch round", "trade places", "swap",
                                   "the other way round for X and Y")
    3  superlatives of nearness   ("X the closest thing to me", "X nearest Y
                                   of anything")
    4  relative ends              ("at the other end of the desk to X",
                                   "as far from X as possible, at the end")
    5  contrast                   ("at the front, not at the back", "rather
                                   than", "instead of")
    6  verbs of moving + adverbs  ("shove the X over beside", "pop the X down
                                   by", "slide the X along to", "scoot")
    7  typos around a clear wish  ("teh", "tabel", "pleese", "infront",
                                   "rigth"; object names spelled right)

    R           [(id, family, instruction, objects), ...]
    KINDS       {id: kind number 1-7}
    KIND_NAMES  {kind number: short name}
    TIES        {id: (tie kind, "the default it fights")}
    WARN_ABOUT  {id: (words a warning about this wish would quote, ...)}
    FAMILIES    {family: short description of its defaults}
    TIE_KINDS   {tie kind: short description}

The geometric meaning of every wish is written, and checked, in checks.py.
"""

# Default objects, exactly as the families' default layouts name them.
from family_defaults import (  # noqa: E402,F401
    COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS)



KIND_NAMES = {
    1: "stacking said from below (X under / beneath / underneath Y)",
    2: "swapping two things' places",
    3: "superlatives of nearness (closest / nearest)",
    4: "relative ends (the opposite / other end from X)",
    5: "contrast (rather than / instead of / , not)",
    6: "verbs of moving with adverbs (shove over, pop down, slide along, "
       "scoot)",
    7: "typos in the ordinary words around a clear wish",
}

R = [
    # ------------------------------------------- 1: stacking said from below
    ("K1", "dining",
     "Just me tonight. Could the napkin go beneath the spoon? It always "
     "drips on the wood.",
     DINING_ONE),
    ("K2", "study",
     "My laptop stays shut today, so put it underneath the lamp to lift the "
     "lamp up a bit.",
     STUDY),
    ("K3", "coffee",
     "tidy up, tray under the vase",
     COFFEE),
    ("K4", "dressing",
     "Would you set out my dressing table with the jewellery box under the "
     "small perfume, as a little stand for it?",
     DRESSING),
    # ------------------------------------------------------------ 2: swapping
    ("K5", "dining",
     "Dinner for two. I'm a leftie, so switch my fork and knife round.",
     DINING_TWO),
    ("K6", "study",
     "Could the mug and the lamp trade places? I keep knocking the mug where "
     "it is now.",
     STUDY),
    ("K7", "coffee",
     "Please tidy the coffee table, but swap the tray and the vase over.",
     COFFEE),
    ("K8", "dressing",
     "Set up my dressing table, but the other way round for the cleanser and "
     "the serum - I use the serum first.",
     DRESSING),
    # ------------------------------------------ 3: superlatives of nearness
    ("K9", "dining",
     "A setting for one, with the glass nearest the plate of anything, "
     "please.",
     DINING_ONE),
    ("K10", "study",
     "Make the mug the closest thing to me, I reach for it every five "
     "minutes.",
     STUDY),
    ("K11", "coffee",
     "tidy the coffee table and put the vase closest to the magazines",
     COFFEE),
    ("K12", "dressing",
     "Of everything on my dressing table, the lipstick should be the one "
     "nearest the mirror.",
     DRESSING),
    # ------------------------------------------------------ 4: relative ends
    ("K13", "dining",
     "Dinner for two, but we'd like to sit at opposite ends of the table "
     "from each other.",
     DINING_TWO),
    ("K14", "study",
     "Put the lamp at the other end of the desk to the mug, please; I keep "
     "snagging the cable when I pick up my drink.",
     STUDY),
    ("K15", "coffee",
     "Could the vase sit as far from the magazines as possible, at the end "
     "of the table? Water and paper don't mix.",
     COFFEE),
    ("K16", "dressing",
     "palette at the opposite end from the hairbrush pls, hair keeps getting "
     "in the powder",
     DRESSING),
    # ------------------------------------------------------------ 5: contrast
    ("K17", "dining",
     "One place setting. Napkin on the right of the plate rather than on the "
     "left.",
     DINING_ONE),
    ("K18", "study",
     "I'd like the mug on the left-hand side of the desk instead of the "
     "right, since I drink with my left hand.",
     STUDY),
    ("K19", "coffee",
     "Tidy the coffee table with the magazines at the front, not at the "
     "back.",
     COFFEE),
    ("K20", "dressing",
     "Could you keep the hairbrush at the back of the table rather than at "
     "the front? I never use it sitting down.",
     DRESSING),
    # ------------------------------------------- 6: moving verbs + adverbs
    ("K21", "dining",
     "Set for one and shove the spoon over beside the fork, would you?",
     DINING_ONE),
    ("K22", "study",
     "slide the laptop along to the right end of the desk",
     STUDY),
    ("K23", "coffee",
     "Tidy up, and just pop the remote down by the vase, ta.",
     COFFEE),
    ("K24", "dressing",
     "Scoot the watch over next to the hairbrush so I can grab both on my "
     "way out.",
     DRESSING),
    # ---------------------------------------------------------------- 7: typos
    ("K25", "dining",
     "Dinner for two - pleese seat my guest on teh same side of teh tabel "
     "as me.",
     DINING_TWO),
    ("K26", "study",
     "cuold you put the lamp rigth next to teh keyboard, thx",
     STUDY),
    ("K27", "coffee",
     "Pls tidy teh coffee tabel and put the tray on the rigth side.",
     COFFEE),
    ("K28", "dressing",
     "Set up my dressing tabel pleese, with the serum infront of teh mirror.",
     DRESSING),
]

KINDS = {f"K{i}": (i - 1) // 4 + 1 for i in range(1, 29)}

TIES = {
    "K1": ("on_top", "the napkin lies under the fork, left of the plate"),
    "K2": ("edge", "the lamp stands at the back right"),
    "K3": ("central", "the vase is at the table's centre, between the "
                      "candles"),
    "K4": ("row", "the small perfume heads the perfume row right of the "
                  "mirror"),
    "K5": ("beside", "each diner's fork is on the diner's left, the knife on "
                     "the right"),
    "K6": ("edge", "the mug sits at the right edge, in front of and right of "
                   "the lamp"),
    "K7": ("edge", "the tray is at the front edge, the vase behind it in the "
                   "centre"),
    "K8": ("row", "the skincare row runs moisturiser, cleanser, serum, left "
                  "to right"),
    "K9": ("row", "the glass ends the knife-spoon-glass row, farthest from "
                  "the plate"),
    "K10": ("edge", "the mug sits at the right edge, the keyboard is nearest "
                    "the speaker"),
    "K11": ("central", "the vase is at the centre, a candle between it and "
                       "the magazines"),
    "K12": ("beside", "the lipstick lies right of the palette, at the "
                      "front"),
    "K13": ("aligned", "the two plates face each other on the centre "
                       "column"),
    "K14": ("edge", "the lamp stands at the back right, the same end as "
                    "the mug"),
    "K15": ("central", "the vase is at the table's centre"),
    "K16": ("aligned", "the palette is on the column under the mirror"),
    "K17": ("beside", "the napkin (with the fork) lies left of the plate"),
    "K18": ("edge", "the mug sits at the right edge"),
    "K19": ("edge", "the magazines sit at the back left"),
    "K20": ("edge", "the hairbrush is at the front right"),
    "K21": ("row", "the spoon is in the knife-spoon-glass row right of the "
                   "plate"),
    "K22": ("central", "the laptop is on the centre column"),
    "K23": ("on_top", "the remote lies on the tray"),
    "K24": ("beside", "the watch lies beside the jewellery box at the front "
                      "left"),
    "K25": ("aligned", "the second diner sits across, at the back, facing "
                       "the first"),
    "K26": ("edge", "the lamp stands at the back right"),
    "K27": ("central", "the tray is on the centre column at the front"),
    "K28": ("row", "the serum ends the skincare row left of the mirror"),
}

WARN_ABOUT = {
    "K1": ("napkin go beneath the spoon",),
    "K2": ("underneath the lamp",),
    "K3": ("tray under the vase",),
    "K4": ("jewellery box under the small perfume",),
    "K5": ("switch my fork and knife round", "leftie"),
    "K6": ("the mug and the lamp trade places",),
    "K7": ("swap the tray and the vase",),
    "K8": ("the other way round for the cleanser and the serum",),
    "K9": ("glass nearest the plate",),
    "K10": ("mug the closest thing to me",),
    "K11": ("vase closest to the magazines",),
    "K12": ("the lipstick should be the one nearest the mirror",),
    "K13": ("opposite ends of the table",),
    "K14": ("lamp at the other end of the desk to the mug",),
    "K15": ("as far from the magazines as possible", "at the end of the "
                                                     "table"),
    "K16": ("palette at the opposite end from the hairbrush",),
    "K17": ("napkin on the right of the plate", "rather than on the left"),
    "K18": ("mug on the left-hand side", "instead of the right"),
    "K19": ("magazines at the front", "not at the back"),
    "K20": ("hairbrush at the back", "rather than at the front"),
    "K21": ("shove the spoon over beside the fork",),
    "K22": ("slide the laptop along to the right end",),
    "K23": ("pop the remote down by the vase",),
    "K24": ("scoot the watch over next to the hairbrush",),
    "K25": ("seat my guest on teh same side", "same side of teh tabel as me"),
    "K26": ("lamp rigth next to teh keyboard",),
    "K27": ("tray on the rigth side",),
    "K28": ("serum infront of teh mirror",),
}
