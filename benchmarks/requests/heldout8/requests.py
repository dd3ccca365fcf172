"""heldout8: an eighth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: CD dining, CS study, CC coffee, CT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: CD1-CD4 one diner's
objects, CD5-CD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("CD1", "dining",
     "I only ever use the spoon for pudding, so would you mind popping it at the very "
     "end of the row, further out than the glass?",
     DINING_ONE),
    ("CD2", "dining",
     "sewing stuff all over the table, ive cleared a gap maybe 40cm wide for dinner. "
     "whole setting has to fit in that, glass n all pls",
     DINING_ONE),
    ("CD3", "dining",
     "Kindly keep the butter knife on top of the plate itself, I am buttering my toast "
     "first thing.",
     DINING_ONE),
    ("CD4", "dining",
     "Bit of a neat freak, sorry! The glass always ends up lower than everything else and "
     "it bugs me. Could every piece sit on one straight line running across, their "
     "middles all level?",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("CD5", "dining",
     "Me and my flatmate eat together but we both read at dinner, so no face-to-face "
     "thanks. Sit us diagonally opposite, one on each long side.",
     DINING_TWO),
    ("CD6", "dining",
     "There's a linen runner about 50 cm wide along the centre of the table, end to end, "
     "with candles on it. Please keep both our settings completely off it.",
     DINING_TWO),
    ("CD7", "dining",
     "Please the glasses, each one put straight above its own plate, on the far side of "
     "it, not at the side. At the side we hit them with the elbows always.",
     DINING_TWO),
    ("CD8", "dining",
     "My niece is only three, so she really shouldn't have a knife anywhere near her. "
     "Could both knives go over by my plate? I'll cut her dinner up for her.",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("CS1", "study",
     "i type on the laptop itself mostly, keyboards just for gaming. mouse goes to the "
     "right of the laptop, next to it pls",
     STUDY),
    ("CS2", "study",
     "My monitor's on a riser with a gap underneath. I'm working off the laptop all week, "
     "so could the keyboard be slid in under the monitor, out of the way?",
     STUDY),
    ("CS3", "study",
     "I talk with my hands on video calls and nearly sent my coffee flying yesterday. "
     "Tuck the mug away in the far right-hand corner at the back, please.",
     STUDY),
    ("CS4", "study",
     "The lamp is standing in front of the screen and its shade is cutting off the bottom "
     "corner of the monitor. Kindly shift it to the right side of the monitor, next to "
     "it, at the same level.",
     STUDY),
    ("CS5", "study",
     "These days the laptop stays shut and just drives the big screen through a dock. "
     "Honestly I'd rather not see it at all - can it live behind the monitor, hidden?",
     STUDY),
    ("CS6", "study",
     "Under left part of my desk is a drawer cabinet, so my chair stays more to right, "
     "maybe 20 cm from the middle. Please move keyboard and mouse there, in front of "
     "where I sit.",
     STUDY),
    ("CS7", "study",
     "Sorry to be a pain, but the lamp's reflecting right in the laptop screen. Could it "
     "be moved at least a foot away from the laptop?",
     STUDY),
    ("CS8", "study",
     "Can ya pop the mug just to the right of the mouse, level with it? Sick of reaching "
     "halfway up the desk for a sip, cheers.",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("CC1", "coffee",
     "Saw this in a decor magazine: a stack of magazines with the flower vase sitting up "
     "on top. Can we do that with ours?",
     COFFEE),
    ("CC2", "coffee",
     "I'll be bringing the teapot and cups through on the tray in a minute, so it needs "
     "to be completely clear. Find the keys and the remote somewhere else to live.",
     COFFEE),
    ("CC3", "coffee",
     "grandkids comin over n they wreck the mags. stack em all on the tray so i can just "
     "lift the lot away",
     COFFEE),
    ("CC4", "coffee",
     "I love the glow coming through the flowers. Could both candles stand just behind "
     "the vase, so the light is from behind it?",
     COFFEE),
    ("CC5", "coffee",
     "The kids fight over who gets the remote, so it lives in no-man's land now: dead in "
     "the middle of the coffee table, not on the tray at my end.",
     COFFEE),
    ("CC6", "coffee",
     "The magazines pile is floating little bit away from the corner. Push it fully into "
     "the back left corner please, touching the both edges.",
     COFFEE),
    ("CC7", "coffee",
     "Shove the vase and both candles right back to the far edge, would ya? Keep 'em in "
     "their line, just push the whole lot back as far as it'll go - the kids do their "
     "drawing in the middle.",
     COFFEE),
    ("CC8", "coffee",
     "I am reading one magazine only these days. Keep that one separate, in front "
     "towards the sofa, and the other three can remain in the pile.",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("CT1", "dressing",
     "Could all three skincare bottles stand in a row right at the foot of the mirror, "
     "in front of it? I do my skincare looking straight into it.",
     DRESSING),
    ("CT2", "dressing",
     "The jewellery box was my nan's and I want it to take pride of place: bang in the "
     "centre, straight in front of the mirror.",
     DRESSING),
    ("CT3", "dressing",
     "makeup brush shud be right by the palette, lipstick can go on the outside of it. "
     "i grab the brush 100 times, lipstick once",
     DRESSING),
    ("CT4", "dressing",
     "I lean my forearms on the front of the table while I do my eyeliner, so please "
     "leave a strip about 20 cm deep along the front with nothing in it.",
     DRESSING),
    ("CT5", "dressing",
     "The only decent daylight falls on the left end of my vanity, so I'd like the "
     "palette over there, snug against the jewellery box on its right-hand side.",
     DRESSING),
    ("CT6", "dressing",
     "For the perfumes I like symmetry: the big bottle in middle, small one on one side "
     "of it and medium on other side, all three close together in a line.",
     DRESSING),
    ("CT7", "dressing",
     "lipstick keeps getting knocked by the brush handle. stick it in front of the "
     "palette, between me and it",
     DRESSING),
    ("CT8", "dressing",
     "The hairbrush I use only at night. Kindly put it away in the far back right "
     "corner.",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "CD1": ("row", "knife, spoon, glass in that order going out from the plate: the glass outermost"),
    "CD2": ("row", "the knife-spoon-glass row spread out right of the plate, the setting about 55 cm across"),
    "CD3": ("beside", "knife on the table right of the plate"),
    "CD4": ("aligned", "glass set lower (nearer the edge) than the rest of the setting"),
    "CD5": ("aligned", "the two plates facing each other straight across the table"),
    "CD6": ("edge", "each setting reaching from its diner's edge well in towards the middle"),
    "CD7": ("row", "each glass at the outer end of its diner's knife-spoon-glass row"),
    "CD8": ("beside", "each diner's knife beside their own plate, the guest's within her reach"),
    "CS1": ("beside", "mouse right of the keyboard at the front"),
    "CS2": ("aligned", "keyboard at the front on the column straight in front of the monitor"),
    "CS3": ("edge", "mug at the right edge, halfway back"),
    "CS4": ("beside", "lamp back right, just in front of the monitor's right half"),
    "CS5": ("aligned", "laptop on the column in front of the monitor"),
    "CS6": ("central", "keyboard at the front middle of the desk"),
    "CS7": ("beside", "lamp just behind the laptop's right half, almost touching it"),
    "CS8": ("edge", "mug at the right edge, behind and beyond the mouse"),
    "CC1": ("central", "vase in the centre, the magazines alone at the back left"),
    "CC2": ("on_top", "keys and remote on the tray"),
    "CC3": ("edge", "magazines stacked at the back left, the tray at the front"),
    "CC4": ("row", "candles either side of the vase in a row across"),
    "CC5": ("on_top", "remote on the tray at the front"),
    "CC6": ("edge", "magazine stack near, but not in, the back left corner"),
    "CC7": ("central", "candle-vase-candle row in the centre of the table"),
    "CC8": ("on_top", "all four magazines in one stack"),
    "CT1": ("row", "skincare in a row left of the mirror, at the back left"),
    "CT2": ("edge", "jewellery box at the front left"),
    "CT3": ("beside", "lipstick next to the palette, the makeup brush outside it"),
    "CT4": ("edge", "jewellery box, watch and hairbrush at the front edge"),
    "CT5": ("aligned", "palette front middle, under the mirror"),
    "CT6": ("row", "perfumes sorted small to large, the large one at the outer end"),
    "CT7": ("beside", "lipstick right of the palette"),
    "CT8": ("edge", "hairbrush at the front right"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "CD1": ("spoon", "very end of the row", "further out than the glass"),
    "CD2": ("40cm wide", "whole setting", "fit in that"),
    "CD3": ("butter knife", "on top of the plate"),
    "CD4": ("one straight line", "middles all level", "glass"),
    "CD5": ("diagonally opposite", "face-to-face", "each long side"),
    "CD6": ("runner", "50 cm", "off it", "along the centre"),
    "CD7": ("glasses", "straight above its own plate", "not at the side"),
    "CD8": ("both knives", "by my plate", "knife anywhere near her"),
    "CS1": ("mouse", "right of the laptop", "next to it"),
    "CS2": ("keyboard", "under the monitor", "slid in"),
    "CS3": ("mug", "far right-hand corner", "at the back"),
    "CS4": ("lamp", "right side of the monitor", "same level"),
    "CS5": ("laptop", "behind the monitor", "hidden"),
    "CS6": ("keyboard and mouse", "20 cm", "where i sit", "more to right"),
    "CS7": ("lamp", "a foot away", "reflecting"),
    "CS8": ("mug", "right of the mouse", "level with it"),
    "CC1": ("vase", "on top", "stack of magazines"),
    "CC2": ("tray", "completely clear", "keys", "remote"),
    "CC3": ("mags", "on the tray", "stack em"),
    "CC4": ("candles", "behind the vase"),
    "CC5": ("remote", "middle of the coffee table", "not on the tray"),
    "CC6": ("magazines", "back left corner", "both edges"),
    "CC7": ("vase and both candles", "far edge", "in their line"),
    "CC8": ("one magazine", "separate", "other three", "in the pile", "in front"),
    "CT1": ("skincare", "foot of the mirror", "in a row", "in front of it"),
    "CT2": ("jewellery box", "straight in front of the mirror", "centre"),
    "CT3": ("brush", "right by the palette", "outside"),
    "CT4": ("20 cm", "strip", "nothing in it", "along the front"),
    "CT5": ("palette", "left end", "jewellery box", "right-hand side"),
    "CT6": ("perfumes", "big bottle in middle", "close together", "in a line"),
    "CT7": ("lipstick", "in front of the palette", "between me and it"),
    "CT8": ("hairbrush", "back right corner"),
}
