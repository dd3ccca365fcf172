"""kinds3: 32 one-wish requests, four for each of eight kinds of language.

Written by an outside helper session kept away from the planner: the author
read no planner code, task-family plugins, rule programs or tests, nor the
defaults, kinds or heldout2 request sets; only the kinds2 and heldout sets
(for their format, default objects and default layouts), the shared runner,
the shared family defaults and the paper.  It was written BEFORE the
planner's mechanisms for these kinds of language were built, so it measures
them from outside: nobody who builds them has seen these sentences.

Each request uses the family's default objects (dining: the one-diner or the
two-diner subset of the default names) and states ONE plain wish that differs
from the family's default layout.  Each family gets one request of each kind
(ids by kind, in the order dining, study, coffee, dressing):

    1  Q1-Q4    above / below / at the top of / at the bottom of, as a table
                is seen from above (above = beyond, farther from the person;
                below = nearer the person), never "stacked on"
    2  Q5-Q8    a manner word between the thing and its place ("rolled up
                beside", "folded shut and tucked away at", "standing neatly
                in a line along", "laid flat behind")
    3  Q9-Q12   a negated place relative to another object, with a reason
                ("I don't want the X to the left of Y", "please don't put X
                behind Y", "I'd rather not have X next to Y")
    4  Q13-Q16  a region of the table said with near / towards / over at /
                up towards / down near plus a side ("near the right-hand
                end", "up towards the back")
    5  Q17-Q20  movement relative to where the thing is now or to the person
                ("push back a bit", "bring closer to me", "nudge in toward the
                middle", "pull forward a bit")
    6  Q21-Q24  one thing on each side of another ("either side of", "on each
                side of", "on one side of ... on the other")
    7  Q25-Q28  typos that change a letter, in object names and place words
                ("knite", "lefy", "keyboarf", "magazimes", "rigjt", "nezt")
    8  Q29-Q32  a clause-final adverb of contrast or time after a clear wish
                ("this time", "for once", "instead", "though")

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
    beside this folder (benchmarks/requests/ once kinds3 sits there), else the
    project's benchmarks/requests."""
    here = os.path.dirname(os.path.abspath(__file__))
    for d in (os.path.join(here, ".."), "/work/main/benchmarks/requests"):
        if all(os.path.exists(os.path.join(d, f))
               for f in ("runner.py", "family_defaults.py")):
            return os.path.abspath(d)
    raise ImportError("kinds3: no runner.py / family_defaults.py beside this "
                      "folder nor in /work/main/benchmarks/requests")


if _shared_dir() not in sys.path:
    sys.path.insert(0, _shared_dir())

# Default objects, exactly as the families' default layouts name them.
from family_defaults import (  # noqa: E402,F401
    COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS)


KIND_NAMES = {
    1: "above / below / at the top of / at the bottom of, as seen from above "
       "(not stacked)",
    2: "a manner word between the thing and its place (rolled up, folded "
       "shut, laid flat)",
    3: "a negated place relative to another object (I don't want X behind Y)",
    4: "a region said with near / towards / over at / up at plus a side",
    5: "movement from where the thing is now or towards the person (push "
       "back, bring closer)",
    6: "one thing on each side of another (either side of, on each side of)",
    7: "typos that change a letter, in object names and place words",
    8: "a clause-final adverb of contrast or time (this time, for once, "
       "instead, though)",
}

R = [
    # ----------------------------------- 1: above / below, seen from above
    ("Q1", "dining",
     "Just me tonight. Lay the spoon above the plate, dessert-style, the way "
     "my gran always did.",
     DINING_ONE),
    ("Q2", "study",
     "I do my sketching on paper down by my hands, so could the lamp go at "
     "the bottom of the desk?",
     STUDY),
    ("Q3", "coffee",
     "tidy the coffee table, remote above the tray - just past it, not on it",
     COFFEE),
    ("Q4", "dressing",
     "Could you set out my dressing table with my watch just below the "
     "palette? It goes on last, on my way out of the door.",
     DRESSING),
    # ------------------------------------------------------- 2: manner words
    ("Q5", "dining",
     "A place for one, please, and leave the napkin rolled up beside the "
     "glass - I'll shake it out myself.",
     DINING_ONE),
    ("Q6", "study",
     "laptop folded shut and tucked away at the left end of the desk, I'm "
     "only on the big screen today",
     STUDY),
    ("Q7", "coffee",
     "Would you tidy the coffee table with the two candles standing neatly "
     "in a line along the back edge? They look lovely against the wall.",
     COFFEE),
    ("Q8", "dressing",
     "Set up the dressing table with the hairbrush laid flat behind the "
     "jewellery box, please; it keeps getting knocked off the front.",
     DRESSING),
    # ---------------------------------------------------- 3: negated places
    ("Q9", "dining",
     "Table for one. I don't want the fork to the left of the plate - that "
     "side of me is against the wall and there's no elbow room.",
     DINING_ONE),
    ("Q10", "study",
     "Please don't put the lamp behind the laptop, it shines straight in my "
     "eyes over the top of the screen.",
     STUDY),
    ("Q11", "coffee",
     "Tidy up please, but I don't want the tray in front of the vase. It "
     "hides the flowers when I'm on the sofa.",
     COFFEE),
    ("Q12", "dressing",
     "I'd rather not have the watch next to the jewellery box - the buckle "
     "scratches the lacquer. Could you set up my dressing table with that "
     "in mind?",
     DRESSING),
    # -------------------------------------------- 4: regions said with near
    ("Q13", "dining",
     "Dinner for one, and lay my place near the right-hand end of the table; "
     "the left end is under the draughty window.",
     DINING_ONE),
    ("Q14", "study",
     "Put the monitor over at the right end of the desk, please. The window "
     "is on the left and the glare is awful.",
     STUDY),
    ("Q15", "coffee",
     "can the vase live up towards the back of the table? my feet go on the "
     "front bit",
     COFFEE),
    ("Q16", "dressing",
     "I spray perfume last thing before I leave, so I'd like all three "
     "perfumes down near the front, please.",
     DRESSING),
    # ------------------------------------------------- 5: movement from here
    ("Q17", "dining",
     "Dinner for two. Push my glass back a bit, would you? I keep catching "
     "it with my sleeve.",
     DINING_TWO),
    ("Q18", "study",
     "Can you bring the mug closer to me? I'm stretching right across the "
     "desk for it.",
     STUDY),
    ("Q19", "coffee",
     "Tidy up, and nudge the magazines in toward the middle a bit - that "
     "corner's a long reach from the settee.",
     COFFEE),
    ("Q20", "dressing",
     "Pull the mirror forward a bit for me, I'm rather short-sighted.",
     DRESSING),
    # ------------------------------------------------ 6: one on each side
    ("Q21", "dining",
     "Setting for one, with the spoon and the glass either side of the "
     "plate, please.",
     DINING_ONE),
    ("Q22", "study",
     "Stand the lamp and the mug on either side of the monitor, like a pair "
     "of bookends.",
     STUDY),
    ("Q23", "coffee",
     "Tidy the coffee table and put a candle on each side of the tray, so it "
     "looks framed.",
     COFFEE),
    ("Q24", "dressing",
     "Could the lipstick go on one side of the palette and the makeup brush "
     "on the other? They're always bunched up together.",
     DRESSING),
    # ------------------------------------------------- 7: letter-change typos
    ("Q25", "dining",
     "Table for one please, with the knite on the lefy of the plate.",
     DINING_ONE),
    ("Q26", "study",
     "I'm left handed, so mouse on the lwft of the keyboarf please.",
     STUDY),
    ("Q27", "coffee",
     "Could you tidy the coffee table and keep the magazimes to the rigjt of "
     "the vase?",
     COFFEE),
    ("Q28", "dressing",
     "Set up my dressing table and put the cleamser nezt to the palette; I "
     "take my make-up off there at night.",
     DRESSING),
    # ---------------------------------- 8: clause-final contrast / time words
    ("Q29", "dining",
     "Dinner for two - my glass on the left of my plate this time.",
     DINING_TWO),
    ("Q30", "study",
     "Set the desk up as usual, but with the mug on the left-hand side for "
     "once.",
     STUDY),
    ("Q31", "coffee",
     "Tidy the coffee table, and leave the keys next to the vase instead.",
     COFFEE),
    ("Q32", "dressing",
     "Dressing table as normal, lipstick to the left of the palette though. "
     "Cheers.",
     DRESSING),
]

KINDS = {f"Q{i}": (i - 1) // 4 + 1 for i in range(1, 33)}

TIES = {
    "Q1": ("row", "the spoon is in the knife-spoon-glass row right of the "
                  "plate"),
    "Q2": ("edge", "the lamp stands at the back right, in front of the "
                   "monitor"),
    "Q3": ("on_top", "the remote lies on the tray"),
    "Q4": ("beside", "the watch lies beside (right of) the jewellery box at "
                     "the front left"),
    "Q5": ("on_top", "the napkin lies under the fork, left of the plate"),
    "Q6": ("central", "the laptop is on the centre column, in the middle"),
    "Q7": ("row", "candle, vase, candle in a row across the middle"),
    "Q8": ("edge", "the hairbrush is at the front right corner"),
    "Q9": ("beside", "the fork (on the napkin) lies left of the plate"),
    "Q10": ("edge", "the lamp stands at the back right, behind the laptop's "
                    "right half"),
    "Q11": ("central", "the tray is on the centre column at the front, "
                       "straight in front of the vase"),
    "Q12": ("beside", "the watch lies beside the jewellery box at the front "
                      "left"),
    "Q13": ("central", "a lone diner's plate sits on the centre column"),
    "Q14": ("aligned", "monitor, laptop and keyboard on one centre column"),
    "Q15": ("central", "the vase is at the table's centre, between the "
                       "candles"),
    "Q16": ("row", "the perfumes stand sorted small to large right of the "
                   "mirror, at the back"),
    "Q17": ("edge", "my glass stands at my front edge, right of the spoon"),
    "Q18": ("edge", "the mug sits at the right edge, mid-depth"),
    "Q19": ("edge", "the magazines are stacked at the back left"),
    "Q20": ("edge", "the mirror stands at the back edge"),
    "Q21": ("row", "the spoon and the glass are both in the row right of the "
                   "plate"),
    "Q22": ("edge", "the lamp stands in front of the monitor's right half, "
                    "the mug at the right edge"),
    "Q23": ("row", "the candles flank the vase in the middle row"),
    "Q24": ("beside", "the lipstick and the brush lie together right of the "
                      "palette"),
    "Q25": ("beside", "the knife lies right of the plate"),
    "Q26": ("beside", "the mouse is right of the keyboard"),
    "Q27": ("edge", "the magazines are stacked at the back left, left of the "
                    "vase"),
    "Q28": ("row", "the cleanser is in the skincare row left of the mirror"),
    "Q29": ("row", "my glass ends the knife-spoon-glass row right of my "
                   "plate"),
    "Q30": ("edge", "the mug sits at the right edge"),
    "Q31": ("on_top", "the keys lie on the tray"),
    "Q32": ("beside", "the lipstick lies right of the palette"),
}

WARN_ABOUT = {
    "Q1": ("spoon above the plate",),
    "Q2": ("lamp go at the bottom of the desk",),
    "Q3": ("remote above the tray",),
    "Q4": ("watch just below the palette",),
    "Q5": ("napkin rolled up beside the glass",),
    "Q6": ("laptop folded shut and tucked away at the left end",),
    "Q7": ("candles standing neatly in a line along the back edge",),
    "Q8": ("hairbrush laid flat behind the jewellery box",),
    "Q9": ("don't want the fork to the left of the plate",),
    "Q10": ("don't put the lamp behind the laptop",),
    "Q11": ("don't want the tray in front of the vase",),
    "Q12": ("rather not have the watch next to the jewellery box",),
    "Q13": ("near the right-hand end",),
    "Q14": ("monitor over at the right end",),
    "Q15": ("vase live up towards the back",),
    "Q16": ("perfumes down near the front",),
    "Q17": ("push my glass back a bit",),
    "Q18": ("bring the mug closer to me",),
    "Q19": ("nudge the magazines in toward the middle",),
    "Q20": ("pull the mirror forward a bit",),
    "Q21": ("spoon and the glass either side of the plate",),
    "Q22": ("lamp and the mug on either side of the monitor",),
    "Q23": ("candle on each side of the tray",),
    "Q24": ("lipstick go on one side of the palette",
            "makeup brush on the other"),
    "Q25": ("knite on the lefy of the plate",),
    "Q26": ("mouse on the lwft of the keyboarf",),
    "Q27": ("magazimes to the rigjt of the vase",),
    "Q28": ("cleamser nezt to the palette",),
    "Q29": ("my glass on the left of my plate",),
    "Q30": ("mug on the left-hand side",),
    "Q31": ("keys next to the vase",),
    "Q32": ("lipstick to the left of the palette",),
}
