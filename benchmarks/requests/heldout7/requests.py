"""heldout7: a seventh held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: BD dining, BS study, BC coffee, BT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: BD1-BD4 one diner's
objects, BD5-BD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("BD1", "dining",
     "I always start with soup, so could the spoon be closer to the plate than the knife "
     "is? Both can stay on my right, just swap them round.",
     DINING_ONE),
    ("BD2", "dining",
     "toddler on my lap tonite n she grabs evrything. glass has to be at least half a "
     "metre in from my edge, she's got long arms lol",
     DINING_ONE),
    ("BD3", "dining",
     "The glass is sweating and leaving white rings on our wooden table. Please use the "
     "napkin as a coaster and keep my glass standing on it only.",
     DINING_ONE),
    ("BD4", "dining",
     "Would you mind setting my place on the far side of the table tonight? I'd like to "
     "sit facing the kitchen door so I can keep an eye on the oven.",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("BD5", "dining",
     "Me and the missus want to watch the sunset out the window, so sit us side by side "
     "along my side of the table, both facing the same way, not across from each other.",
     DINING_TWO),
    ("BD6", "dining",
     "My friend who comes tonight is left-handed. For her place please change the fork "
     "and the knife, so the fork is at her right hand and the knife at her left. My place "
     "you can leave normal.",
     DINING_TWO),
    ("BD7", "dining",
     "We share one water pitcher between us, so put our two glasses directly across the "
     "table from each other - the pitcher can go in between.",
     DINING_TWO),
    ("BD8", "dining",
     "im dishing up from the pot at my end. stack both plates in front of me, ill pass "
     "hers over once its full",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("BS1", "study",
     "I'm short-sighted and the monitor's miles away at the back. Pull the screen forward "
     "so it's no more than a foot and a half from the front of the desk - the laptop can "
     "go wherever it fits.",
     STUDY),
    ("BS2", "study",
     "If it isn't too much trouble, could the lamp stand directly behind the laptop, "
     "centred on it? From there it lights the laptop keys evenly without any glare on "
     "the screen.",
     STUDY),
    ("BS3", "study",
     "Reckon you could shove the laptop right back till it's touching the monitor? I need "
     "a decent clear patch between it and the keyboard for me notepad.",
     STUDY),
    ("BS4", "study",
     "gaming setup, my mouse hand keeps bumping the keyboard. move the keyboard about 4 "
     "inches left of the screens centre so the mouse gets more room",
     STUDY),
    ("BS5", "study",
     "I watch the lesson video on laptop and type notes on keyboard at same time. Please "
     "bring the laptop to the front, next to the keyboard on its left side, so both are "
     "in one line before me.",
     STUDY),
    ("BS6", "study",
     "I've knocked my tea over twice this week reaching for it in the dark. Can the mug "
     "live right beside the lamp, so it's always sitting in the light?",
     STUDY),
    ("BS7", "study",
     "Right-hand end of the desk, please: mouse, then mug, then lamp, one behind the "
     "other in a straight line going back from the front edge.",
     STUDY),
    ("BS8", "study",
     "I sweep the mouse about a lot when I'm editing photos and my elbow keeps catching "
     "the mug. Could the mug be put at least 30 centimetres clear of the mouse?",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("BC1", "coffee",
     "Everyone who visits ends up digging through the magazines. Could you fan them out a "
     "little, still as one heap, but shifted so a strip of each cover shows?",
     COFFEE),
    ("BC2", "coffee",
     "Move the candles down to the tray, mate: one on its left, one on its right, no more "
     "than a hand's width from it. The vase can stay put in the middle on its own.",
     COFFEE),
    ("BC3", "coffee",
     "Our cat keeps batting at the flowers. Could the vase go on the tray? The tray has a "
     "raised lip, so when she tips it over the water doesn't go everywhere.",
     COFFEE),
    ("BC4", "coffee",
     "magazines r too far away at the back, i cant reach em from the sofa. keep the pile "
     "within 2 feet of me plz",
     COFFEE),
    ("BC5", "coffee",
     "Put the TV remote on top of the magazine pile, na. Every evening I pick up one "
     "magazine and the remote together, so that is the right place for it.",
     COFFEE),
    ("BC6", "coffee",
     "The kids keep clipping the tray with their knees as they charge past. Could it be "
     "pushed further onto the table - a good 15 cm in from the front edge, at least?",
     COFFEE),
    ("BC7", "coffee",
     "I am left handed, so the remote I want on the left side of the keys. Both of them "
     "still on the tray, please.",
     COFFEE),
    ("BC8", "coffee",
     "Honestly that stack of magazines looks a mess. Can you stand the vase right in "
     "front of the pile so the flowers hide it from the sofa?",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("BT1", "dressing",
     "The big perfume is the one I reach for every single morning. Could the perfumes go "
     "the other way round - biggest right beside the mirror, then the medium, with the "
     "little one furthest out?",
     DRESSING),
    ("BT2", "dressing",
     "My routine is skincare first, then make-up, so I'd love the palette moved over to "
     "sit just in front of the moisturiser, cleanser and serum rather than in the middle.",
     DRESSING),
    ("BT3", "dressing",
     "watch goes on last, after i brush my hair. pls put it within 2 fingers of the "
     "hairbrush",
     DRESSING),
    ("BT4", "dressing",
     "Being right-handed, I'd rather the jewellery box sat on the palette's right, right "
     "alongside it - move the lipstick and brush wherever suits.",
     DRESSING),
    ("BT5", "dressing",
     "I take my earrings off and wash my face straight after, so could the cleanser sit "
     "right next to the jewellery box instead of at the back?",
     DRESSING),
    ("BT6", "dressing",
     "Got a ring light clamped to the right of the mirror now, so the perfumes need to "
     "scoot down the far right end - all three within a foot of that edge, legend.",
     DRESSING),
    ("BT7", "dressing",
     "I have a bad back and cannot lean forward easy. The moisturiser, cleanser and serum "
     "I need close to me, maximum 25 centimetre from the front edge of the table.",
     DRESSING),
    ("BT8", "dressing",
     "the hairbrush sticks out toward the mirror and i keep catching the handle with my "
     "sleeve. turn it so it lies along the front edge instead",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "BD1": ("row", "knife next to the plate, then spoon, then glass in the row right of it"),
    "BD2": ("edge", "glass at the front edge, about 8 cm in"),
    "BD3": ("on_top", "fork on the napkin left of the plate, glass on the bare table"),
    "BD4": ("edge", "the one setting at the front (speaker's) edge"),
    "BD5": ("aligned", "the two settings facing each other across the table, mirrored"),
    "BD6": ("beside", "each diner's fork on their left and knife on their right"),
    "BD7": ("row", "each glass at the outer end of its diner's row, so the two sit at opposite ends"),
    "BD8": ("aligned", "one plate at each diner's edge, facing each other"),
    "BS1": ("edge", "monitor at the back edge"),
    "BS2": ("beside", "lamp back right just in front of the monitor's right half"),
    "BS3": ("central", "laptop in the middle, halfway between keyboard and monitor"),
    "BS4": ("aligned", "keyboard straight in front of the monitor on one column"),
    "BS5": ("aligned", "laptop in front of the monitor on the centre column, behind the keyboard"),
    "BS6": ("edge", "mug at the right edge, well away from the lamp"),
    "BS7": ("beside", "lamp back right in front of the monitor, mouse beside the keyboard"),
    "BS8": ("edge", "mug at the right edge, only about 12 cm from the mouse"),
    "BC1": ("on_top", "magazines squared up in one stack"),
    "BC2": ("row", "candles either side of the vase in a row in the centre"),
    "BC3": ("central", "vase in the centre"),
    "BC4": ("edge", "magazines stacked at the back left"),
    "BC5": ("on_top", "remote on the tray"),
    "BC6": ("edge", "tray at the front edge"),
    "BC7": ("beside", "keys left of the remote on the tray"),
    "BC8": ("central", "vase in the centre, the magazines alone at the back left"),
    "BT1": ("row", "perfumes sorted small to large going away from the mirror"),
    "BT2": ("central", "palette at the front middle, under the mirror"),
    "BT3": ("beside", "watch beside the jewellery box at the front left"),
    "BT4": ("beside", "lipstick and brush right of the palette, jewellery box at the front left"),
    "BT5": ("row", "cleanser in the skincare row at the back left"),
    "BT6": ("row", "perfumes in a row right against the mirror's right end"),
    "BT7": ("row", "skincare in a row along the back left"),
    "BT8": ("aligned", "hairbrush at the front right lying front to back"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "BD1": ("spoon", "closer to the plate than the knife", "swap them round"),
    "BD2": ("glass", "half a metre", "from my edge"),
    "BD3": ("napkin", "coaster", "glass standing on it"),
    "BD4": ("my place", "far side", "facing the kitchen"),
    "BD5": ("side by side", "my side of the table", "across from each other"),
    "BD6": ("left-handed", "her place", "fork and the knife", "her right hand", "her left"),
    "BD7": ("two glasses", "directly across", "pitcher"),
    "BD8": ("stack", "both plates", "in front of me"),
    "BS1": ("monitor", "screen forward", "foot and a half", "front of the desk"),
    "BS2": ("lamp", "directly behind the laptop", "centred on it"),
    "BS3": ("laptop", "right back", "touching the monitor", "clear patch"),
    "BS4": ("keyboard", "4 inches", "left of the screens centre", "mouse"),
    "BS5": ("laptop", "to the front", "next to the keyboard", "left side", "one line"),
    "BS6": ("mug", "beside the lamp", "in the light"),
    "BS7": ("mouse, then mug, then lamp", "right-hand end", "straight line",
            "one behind the other"),
    "BS8": ("mug", "30 centimetres", "clear of the mouse"),
    "BC1": ("magazines", "fan them out", "one heap", "each cover"),
    "BC2": ("candles", "one on its left", "hand's width", "vase can stay put"),
    "BC3": ("vase", "on the tray"),
    "BC4": ("magazines", "2 feet", "too far", "the pile"),
    "BC5": ("remote", "on top of the magazine pile"),
    "BC6": ("tray", "15 cm", "front edge", "further onto the table"),
    "BC7": ("remote", "left side of the keys", "on the tray"),
    "BC8": ("vase", "in front of the pile", "hide"),
    "BT1": ("perfumes", "other way round", "biggest right beside the mirror",
            "little one furthest out"),
    "BT2": ("palette", "in front of the moisturiser, cleanser and serum",
            "rather than in the middle"),
    "BT3": ("watch", "2 fingers", "hairbrush"),
    "BT4": ("jewellery box", "palette's right", "alongside"),
    "BT5": ("cleanser", "next to the jewellery box"),
    "BT6": ("perfumes", "within a foot", "far right end"),
    "BT7": ("moisturiser, cleanser and serum", "25 centimetre", "front edge"),
    "BT8": ("hairbrush", "turn it", "along the front edge"),
}
