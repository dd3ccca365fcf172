"""heldout5: a fifth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: ZD dining, ZS study, ZC coffee, ZT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: ZD1-ZD4 one diner's
objects, ZD5-ZD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("ZD1", "dining",
     "Could the glass go where it would in a proper restaurant, just above the tip of "
     "the knife? At the moment it's sort of wandering off down by the edge.",
     DINING_ONE),
    ("ZD2", "dining",
     "give me a bit more elbow room round the plate pls, like a hand's width between "
     "the plate and the cutlery on both sides",
     DINING_ONE),
    ("ZD3", "dining",
     "since i hurt my wrist i hold the soup spoon in my left hand, so can the spoon go "
     "over on the left beside the fork, not out on the rigth with the knife",
     DINING_ONE),
    ("ZD4", "dining",
     "Napkin folded on the plate, please, the way they do it at weddings. The fork can "
     "just lie on the table on its own.",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("ZD5", "dining",
     "It's just me and my dad tonight and his hearing isn't what it was, so we'd like "
     "to sit round the corner from each other: me on the long side as usual, him at the "
     "right-hand end of the table.",
     DINING_TWO),
    ("ZD6", "dining",
     "we're a couple, not a board meeting lol. can u bring our plates in closer across "
     "the table? 30cm between them max",
     DINING_TWO),
    ("ZD7", "dining",
     "My nephew's four and he's sitting across from me. Would you mind putting both "
     "glasses on my half of the table? He knocks over anything he can reach.",
     DINING_TWO),
    ("ZD8", "dining",
     "Could you shift both place settings over to the right-hand half? The left half "
     "has to stay completely empty for the birthday cake and the presents.",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("ZS1", "study",
     "I keep elbowing my tea over. Can the mug live in the gap between the laptop and "
     "the monitor instead of out on the right?",
     STUDY),
    ("ZS2", "study",
     "I've got one of those gel wrist rests, about 15 cm deep, so the keyboard and the "
     "mouse both need to sit back from the front edge by at least that much.",
     STUDY),
    ("ZS3", "study",
     "could the lamp go behind the monitor, right up against the back of it? I use it "
     "as a bias light so my eyes don't get tired in the dark",
     STUDY),
    ("ZS4", "study",
     "i do CAD all day, the mouse matters way more than the keys. put the mouse right "
     "in front of me in the middle and slide the keyboard off to the left of it",
     STUDY),
    ("ZS5", "study",
     "Please keep the right-hand third of the desk completely empty - that's where my "
     "drawing tablet goes. Everything else can squeeze over.",
     STUDY),
    ("ZS6", "study",
     "Reckon the mug'd be better just behind the mouse, mate - then I can grab it "
     "without lifting me arm off the desk.",
     STUDY),
    ("ZS7", "study",
     "My cat patrols the edges of my desk and swipes whatever's there. Please keep the "
     "mug at least 8 inches in from every edge.",
     STUDY),
    ("ZS8", "study",
     "Today I am not using the keyboard so much. Please put the laptop more near to "
     "me, in front of the keyboard, and the keyboard can stay behind it.",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("ZC1", "coffee",
     "Can you split the magazines into two piles, two I've read and two I haven't, and "
     "keep the piles apart so they don't get mixed up?",
     COFFEE),
    ("ZC2", "coffee",
     "honestly the candle-vase-candle thing looks like a hotel lobby. pair the candles "
     "up right beside each other, both on the same side of the vase",
     COFFEE),
    ("ZC3", "coffee",
     "Would you turn the tray round so it runs front to back, with its long side "
     "pointing away from me? It fits better between the sofa and the chair like that.",
     COFFEE),
    ("ZC4", "coffee",
     "One candle in each of the back corners, please, left and right, so the light's "
     "spread across the room.",
     COFFEE),
    ("ZC5", "coffee",
     "the remote should be the closest thing to me out of everything, im always "
     "stretching for it",
     COFFEE),
    ("ZC6", "coffee",
     "The vase is much taller than the candles, so I'd like both candles standing in "
     "front of it, like a little display, rather than off to its sides.",
     COFFEE),
    ("ZC7", "coffee",
     "We've got a jigsaw on the go. Clear a patch in the middle of the table, about "
     "40 cm square, with nothing at all in it.",
     COFFEE),
    ("ZC8", "coffee",
     "chuck the keys in the front right corner, off the tray - that's the end near the "
     "door so I can grab em on the way out",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("ZT1", "dressing",
     "Could you line up the skincare in the order I actually use it, left to right: "
     "cleanser first, then the serum, then the moisturiser?",
     DRESSING),
    ("ZT2", "dressing",
     "lay the makeup brush sideways in front of the palette, running along the edge of "
     "the table rather than pointing at the mirror",
     DRESSING),
    ("ZT3", "dressing",
     "Would it be possible to move the jewellery box over next to the hairbrush? I "
     "always finish getting ready on that side.",
     DRESSING),
    ("ZT4", "dressing",
     "pop the lipstick on top of the palette, it rolls off otherwise",
     DRESSING),
    ("ZT5", "dressing",
     "When I spray the perfumes the mirror goes all misty. Please keep every perfume "
     "bottle a good hand's width away from the mirror.",
     DRESSING),
    ("ZT6", "dressing",
     "the big perfume hides the labels on the little ones. can it go at the back, "
     "behind the small one and the medium one?",
     DRESSING),
    ("ZT7", "dressing",
     "Please, the watch I want near to the lipstick, because I take both together when "
     "I go out in the morning.",
     DRESSING),
    ("ZT8", "dressing",
     "I'm a lefty and I put moisturiser on every time I sit down - could it go right "
     "next to the palette, on its left-hand side?",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "ZD1": ("row", "glass at the outer end of the knife-spoon-glass row, near the front edge"),
    "ZD2": ("beside", "napkin, fork and knife laid close against the plate's sides"),
    "ZD3": ("row", "spoon in the knife-spoon-glass row right of the plate"),
    "ZD4": ("on_top", "fork on the napkin left of the plate"),
    "ZD5": ("aligned", "the second diner across at the back, facing the first"),
    "ZD6": ("edge", "each plate at its own diner's edge"),
    "ZD7": ("beside", "each glass with its own setting, the second at the back"),
    "ZD8": ("central", "both settings on the centre column"),
    "ZS1": ("edge", "mug at the right edge"),
    "ZS2": ("edge", "keyboard and mouse at the front edge"),
    "ZS3": ("beside", "lamp back right just in front of the monitor"),
    "ZS4": ("central", "keyboard at the front middle, mouse right of it"),
    "ZS5": ("central", "monitor and keyboard across the middle, mouse and mug to the right"),
    "ZS6": ("edge", "mug at the right edge, apart from the mouse"),
    "ZS7": ("edge", "mug at the right edge"),
    "ZS8": ("aligned", "keyboard in front of the laptop on one column"),
    "ZC1": ("on_top", "magazines in one stack"),
    "ZC2": ("row", "candles either side of the vase in a row"),
    "ZC3": ("edge", "tray lying lengthwise along the front edge"),
    "ZC4": ("row", "candles either side of the vase in the centre"),
    "ZC5": ("on_top", "keys and remote on the tray, the keys nearer the front"),
    "ZC6": ("row", "candles either side of the vase in a row"),
    "ZC7": ("central", "vase and candles in the centre"),
    "ZC8": ("on_top", "keys on the tray"),
    "ZT1": ("row", "skincare row moisturiser, cleanser, serum from the left"),
    "ZT2": ("beside", "brush right of the palette, lying front to back"),
    "ZT3": ("edge", "jewellery box front left"),
    "ZT4": ("beside", "lipstick right of the palette"),
    "ZT5": ("row", "perfumes in a row right against the mirror"),
    "ZT6": ("row", "perfumes in one line sorted small to large"),
    "ZT7": ("beside", "watch beside the jewellery box at the front left"),
    "ZT8": ("row", "moisturiser at the outer end of the skincare row, back left"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "ZD1": ("glass", "above the tip", "knife"),
    "ZD2": ("hand's width", "elbow room", "both sides"),
    "ZD3": ("spoon", "on the left", "beside the fork"),
    "ZD4": ("napkin", "on the plate", "fork"),
    "ZD5": ("round the corner", "long side", "right-hand end"),
    "ZD6": ("closer", "30cm", "plates"),
    "ZD7": ("both glasses", "my half"),
    "ZD8": ("right-hand half", "left half", "empty"),
    "ZS1": ("mug", "between the laptop and the monitor"),
    "ZS2": ("wrist rest", "15 cm", "front edge"),
    "ZS3": ("lamp", "behind the monitor", "right up against"),
    "ZS4": ("mouse", "in front of me", "left of it", "keyboard"),
    "ZS5": ("right-hand third", "empty", "squeeze"),
    "ZS6": ("mug", "behind the mouse"),
    "ZS7": ("mug", "8 inches", "every edge"),
    "ZS8": ("laptop", "more near", "in front of the keyboard"),
    "ZC1": ("magazines", "two piles", "apart"),
    "ZC2": ("candles", "beside each other", "same side"),
    "ZC3": ("tray", "front to back", "long side"),
    "ZC4": ("candle", "back corners"),
    "ZC5": ("remote", "closest thing"),
    "ZC6": ("candles", "in front of it"),
    "ZC7": ("jigsaw", "middle", "40 cm", "nothing at all"),
    "ZC8": ("keys", "front right corner", "off the tray"),
    "ZT1": ("skincare", "order", "cleanser first", "left to right"),
    "ZT2": ("makeup brush", "sideways", "in front of the palette"),
    "ZT3": ("jewellery box", "next to the hairbrush"),
    "ZT4": ("lipstick", "on top of the palette"),
    "ZT5": ("perfume", "hand's width", "away from the mirror"),
    "ZT6": ("big perfume", "at the back", "behind the small one"),
    "ZT7": ("watch", "near to the lipstick"),
    "ZT8": ("moisturiser", "next to the palette", "left-hand side"),
}
