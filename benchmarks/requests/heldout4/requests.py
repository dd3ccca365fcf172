"""heldout4: a fourth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: YD dining, YS study, YC coffee, YT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: YD1-YD4 one diner's
objects, YD5-YD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("YD1", "dining",
     "im a lefty, can you swap the knife and fork over pls",
     DINING_ONE),
    ("YD2", "dining",
     "Could the spoon go above the plate, the way it's laid for pudding? I'd rather "
     "not have it out on the right with the knife.",
     DINING_ONE),
    ("YD3", "dining",
     "My two-year-old grabs anything within reach of the edge. Please stand the glass "
     "well back, at least halfway across the table, if that's possible.",
     DINING_ONE),
    ("YD4", "dining",
     "We're starting with soup tonight, so I want the spoon nearest the plate and the "
     "knife further out than it.",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("YD5", "dining",
     "The far side of our table is shoved up against the window, so nobody can sit "
     "over there. Please lay both places along the front edge, side by side.",
     DINING_TWO),
    ("YD6", "dining",
     "one place at each end of the table tonight, not across from each other - we're "
     "doing it properly formal",
     DINING_TWO),
    ("YD7", "dining",
     "Don't set us straight opposite each other, we end up kicking each other under "
     "the table. Put the other place on the far side but moved along to the right, so "
     "the two plates don't line up at all.",
     DINING_TWO),
    ("YD8", "dining",
     "We share one bottle between us, so I'd like the two wine glasses standing "
     "together, right next to each other ideally, so whoever pours doesn't have to "
     "reach across.",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("YS1", "study",
     "keep my mug right by the lamp - I game late with the lights off and want to "
     "find it without knocking anything over",
     STUDY),
    ("YS2", "study",
     "The lamp reflects in my screen. Could you move it further right, out past the "
     "right-hand edge of the monitor?",
     STUDY),
    ("YS3", "study",
     "I only use the mouse with the laptop, never with the keyboard, so please put it "
     "just to the right of the laptop.",
     STUDY),
    ("YS4", "study",
     "My eyesight's not great and the monitor is miles away. Bring it forward so it "
     "sits right behind the keyboard; the laptop can go wherever.",
     STUDY),
    ("YS5", "study",
     "The socket's behind the desk and the cables need some slack, so don't shove the "
     "monitor right up against the back edge. Leave a hand's width or so behind it.",
     STUDY),
    ("YS6", "study",
     "shove the keyboard down to the left end, ill mostly be on the laptop's own keys",
     STUDY),
    ("YS7", "study",
     "Since my shoulder op I can't stretch much. Could the mouse, the mug and the lamp "
     "all go together in the front right-hand corner, where I can get at them?",
     STUDY),
    ("YS8", "study",
     "I take notes on paper during lectures, so I need a clear space between the "
     "keyboard and the laptop at least as deep as the keyboard itself.",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("YC1", "coffee",
     "put the remote on top of the magazine pile, thats where i always look for it",
     COFFEE),
    ("YC2", "coffee",
     "I'd love the two candles either side of the tray, one on its left and one on "
     "its right.",
     COFFEE),
    ("YC3", "coffee",
     "Could the vase go on the tray too? Then I can lift everything off in one go when "
     "we want the table for board games.",
     COFFEE),
    ("YC4", "coffee",
     "Move the magazine stack to the front left corner please, it's nearest my "
     "armchair.",
     COFFEE),
    ("YC5", "coffee",
     "Hide the keys behind the vase, I don't want them on show when people come round.",
     COFFEE),
    ("YC6", "coffee",
     "I keep catching the tray with my knees when I sit down on the couch. Pull it back "
     "from the front edge a hand's width or so.",
     COFFEE),
    ("YC7", "coffee",
     "Candles and paper don't mix. Both candles at the opposite end of the table from "
     "the magazines, please.",
     COFFEE),
    ("YC8", "coffee",
     "the vase wants to be right at the back edge, the kids keep knocking it when "
     "they're playing on the rug in front",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("YT1", "dressing",
     "Perfumes the other way round, please: the biggest bottle closest to the mirror "
     "and the smallest one furthest out.",
     DRESSING),
    ("YT2", "dressing",
     "My cat bats the watch onto the floor most mornings. Could it live behind the "
     "jewellery box instead, where she can't get a paw to it?",
     DRESSING),
    ("YT3", "dressing",
     "I can't see a thing without my contacts in, so bring the mirror much closer to "
     "me, right behind the palette.",
     DRESSING),
    ("YT4", "dressing",
     "keep all the bottles on one side of the mirror - skincare in with the perfumes, "
     "not split either side",
     DRESSING),
    ("YT5", "dressing",
     "The hairbrush is an eyesore. Tuck it away in the back right corner, ideally.",
     DRESSING),
    ("YT6", "dressing",
     "serum in front of the mirror pls, its the one i use most",
     DRESSING),
    ("YT7", "dressing",
     "I'd like the jewellery box front and centre, where the light from the window "
     "catches it.",
     DRESSING),
    ("YT8", "dressing",
     "Palette next to the jewellery box please, I do my makeup and choose earrings at "
     "the same time.",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "YD1": ("beside", "knife right of the plate, fork on the napkin left of it"),
    "YD2": ("row", "spoon in the knife-spoon-glass row right of the plate"),
    "YD3": ("row", "glass at the end of the row right of the plate, near the front edge"),
    "YD4": ("row", "knife next to the plate, spoon outside it"),
    "YD5": ("aligned", "the second diner across at the back, facing the first"),
    "YD6": ("central", "both plates on the centre column"),
    "YD7": ("aligned", "the two plates straight opposite each other"),
    "YD8": ("beside", "each glass at the outer end of its own setting"),
    "YS1": ("edge", "mug at the right edge, away from the lamp"),
    "YS2": ("beside", "lamp back right just in front of the monitor"),
    "YS3": ("beside", "mouse right of the keyboard"),
    "YS4": ("aligned", "monitor behind the laptop at the back"),
    "YS5": ("edge", "monitor at the back edge"),
    "YS6": ("central", "keyboard at the front middle"),
    "YS7": ("edge", "mug at the right edge, lamp at the back right"),
    "YS8": ("aligned", "laptop right behind the keyboard on one column"),
    "YC1": ("on_top", "remote on the tray"),
    "YC2": ("row", "candles either side of the vase in a row"),
    "YC3": ("central", "vase in the centre"),
    "YC4": ("edge", "magazines stacked at the back left"),
    "YC5": ("on_top", "keys on the tray"),
    "YC6": ("edge", "tray at the front edge"),
    "YC7": ("row", "candles either side of the vase, near the magazines"),
    "YC8": ("central", "vase in the centre"),
    "YT1": ("row", "perfumes sorted small to large outwards from the mirror"),
    "YT2": ("beside", "watch beside the jewellery box"),
    "YT3": ("aligned", "mirror at the back middle, palette in front under it"),
    "YT4": ("row", "skincare row left of the mirror, perfumes right of it"),
    "YT5": ("edge", "hairbrush at the front right"),
    "YT6": ("row", "serum in the skincare row left of the mirror"),
    "YT7": ("edge", "jewellery box front left"),
    "YT8": ("central", "palette at the front middle"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "YD1": ("swap", "knife and fork", "lefty"),
    "YD2": ("spoon", "above the plate"),
    "YD3": ("glass", "halfway across", "well back"),
    "YD4": ("spoon nearest", "further out"),
    "YD5": ("front edge", "side by side", "both places"),
    "YD6": ("each end", "one place", "not across"),
    "YD7": ("straight opposite", "far side", "to the right", "line up"),
    "YD8": ("wine glasses", "together", "next to each other"),
    "YS1": ("mug", "by the lamp"),
    "YS2": ("lamp", "further right", "right-hand edge"),
    "YS3": ("mouse", "right of the laptop"),
    "YS4": ("monitor", "forward", "behind the keyboard"),
    "YS5": ("monitor", "back edge", "hand's width"),
    "YS6": ("keyboard", "left end"),
    "YS7": ("mouse, the mug and the lamp", "together", "front right-hand corner"),
    "YS8": ("clear space", "as deep as"),
    "YC1": ("remote", "magazine pile", "on top"),
    "YC2": ("candles", "either side of the tray"),
    "YC3": ("vase", "on the tray"),
    "YC4": ("magazine stack", "front left corner"),
    "YC5": ("keys", "behind the vase"),
    "YC6": ("tray", "front edge", "hand's width"),
    "YC7": ("candles", "opposite end", "magazines"),
    "YC8": ("vase", "back edge"),
    "YT1": ("perfumes", "other way round", "biggest bottle", "closest to the mirror"),
    "YT2": ("watch", "behind the jewellery box"),
    "YT3": ("mirror", "closer to me", "behind the palette"),
    "YT4": ("bottles", "one side of the mirror", "skincare"),
    "YT5": ("hairbrush", "back right corner"),
    "YT6": ("serum", "in front of the mirror"),
    "YT7": ("jewellery box", "front and centre"),
    "YT8": ("palette", "next to the jewellery box"),
}
