"""heldout12: a twelfth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: HD dining, HS study, HC coffee, HT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: HD1-HD4 one diner's
objects, HD5-HD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -----------------------------------------------
    ("HD1", "dining",
     "Every time I cut my meat, my elbow clips the glass, because it sits right where my "
     "hand goes. Could it move up to about two o'clock from my plate, picturing the plate "
     "as a clock face, so it's clear of my elbow?",
     DINING_ONE),
    ("HD2", "dining",
     "Since my stroke in the spring my right hand has been weak, and I've learned to eat "
     "with my left. Would you lay my place as the mirror image of the usual one? That is, "
     "knife, spoon and glass on the left of the plate, going outwards in that order, and "
     "the napkin with the fork on it on the right.",
     DINING_ONE),
    ("HD3", "dining",
     "The hanging light over our dining table is not in the centre, it is one third of the "
     "way along from the left end. My eyes are weak in the evening, so please move my "
     "whole setting along till my plate is right under that light, on my side of the "
     "table.",
     DINING_ONE),
    ("HD4", "dining",
     "I'm teaching my son table manners before his first formal dinner, and his etiquette "
     "book says the handle ends of the knife, fork and spoon go one inch from the table's "
     "edge. Can you set my place like that, all three an inch in from my edge?",
     DINING_ONE),
    # --- dining: two diners ----------------------------------------------
    ("HD5", "dining",
     "Gran's over for tea and her eyes are pretty crook these days, she finds her things by "
     "feeling round her plate. Can you keep all her bits snug around it, every one within "
     "10 cm of the plate's rim?",
     DINING_TWO),
    ("HD6", "dining",
     "Our dining room is so narrow that anyone squeezing past brushes the edge of the "
     "table, and tonight we're using Mum's crystal. Would you mind setting both glasses at "
     "least 30 cm in from every edge of the table?",
     DINING_TWO),
    ("HD7", "dining",
     "anniversary dinner n we clink after every toast lol. need our 2 glasses no more than "
     "a ruler's length apart (30cm), each one staying next to its own plate",
     DINING_TWO),
    ("HD8", "dining",
     "On the bench at the far side stand our moving boxes, only the left end of it is free. "
     "So there my friend must sit: her whole setting please move along to the table's left "
     "end, the end on my left hand, while my setting stays in the middle.",
     DINING_TWO),
    # --- study -----------------------------------------------------------
    ("HS1", "study",
     "that desk lamp is rly bright n gives me migranes up close. want it further away from "
     "me than evrything else on the desk",
     STUDY),
    ("HS2", "study",
     "I've started drawing on my laptop in tablet mode, folded flat, and I draw with my "
     "right hand. Could the laptop go in the desk's front right corner, where my hand "
     "naturally lands? The keyboard can scoot over to the left to make room.",
     STUDY),
    ("HS3", "study",
     "I'm doing rather a lot of video interviews at the moment and the desk lamp is my key "
     "light. Would it be possible to put it just below the screen, centred on the monitor, "
     "so my face is lit evenly? The laptop could go off to one side.",
     STUDY),
    ("HS4", "study",
     "I bought a USB mug warmer and the cable is very short, it plugs in the port on the "
     "left side of my monitor. So the mug should sit at the monitor's left end, right next "
     "to it, at the back of the desk.",
     STUDY),
    ("HS5", "study",
     "Need a slot of about 150 mm between the back of the keyboard and the front of the "
     "laptop, phone lies flat there for 2FA codes. Laptop stays straight behind the "
     "keyboard like now.",
     STUDY),
    ("HS6", "study",
     "Just had surgery on me shoulder and I'm not allowed to stretch for six weeks. Can you "
     "get everything except the monitor within 60 cm of where I sit? The monitor can stay "
     "put.",
     STUDY),
    ("HS7", "study",
     "My laptop's staying shut all week since I'm working off the big monitor, and the mouse "
     "keeps skipping on the wood grain. Honestly the smoothest surface around is the laptop "
     "lid, so could the mouse just sit on top of the closed laptop?",
     STUDY),
    ("HS8", "study",
     "Too short is the cable of the lamp, and the only socket is at the right edge of the "
     "desk. Please swap the lamp and the mug: the lamp goes where the mug is now, the mug "
     "goes where the lamp is now.",
     STUDY),
    # --- coffee ----------------------------------------------------------
    ("HC1", "coffee",
     "I'm running a collage afternoon for four kids, one sat at each corner of the coffee "
     "table, and each of them needs a magazine to cut up. Could you put one magazine in "
     "each of the four corners, none of them on top of another?",
     COFFEE),
    ("HC2", "coffee",
     "We're listing the apartment and the photographer wants the candles spread along the "
     "length of the coffee table: one candle a quarter of the way in from each end, the "
     "vase still right in the middle between them, all three in a straight line.",
     COFFEE),
    ("HC3", "coffee",
     "My orchid finally bloomed and I want it front and centre! Please stand the vase "
     "directly in front of the tray, between me and the tray, and move the tray back a bit to make "
     "room. The keys and remote stay on the tray.",
     COFFEE),
    ("HC4", "coffee",
     "mag pile's got too tall n keeps sliding over. make it 2 piles of 2, side by side n "
     "touching, still in the back left",
     COFFEE),
    ("HC5", "coffee",
     "On our sofa I always take the right-hand seat, not the middle one. Kindly put the "
     "tray in front of my seat, centred on the table's right half and still at the "
     "front, with the keys and remote on it as usual.",
     COFFEE),
    ("HC6", "coffee",
     "From my armchair at the end of the table the two candles line up and one hides the "
     "other completely. Could you stagger them, so that one candle stands at least 30 cm "
     "further back than the other?",
     COFFEE),
    ("HC7", "coffee",
     "the tray's black n so are my keys, i never spot em. pop the keys off the tray onto "
     "the table right next to the white vase where theyll stand out",
     COFFEE),
    ("HC8", "coffee",
     "My husband watches TV from the beanbag on the far side of the coffee table, so the "
     "remote should live on his side now: off the tray, right against the back edge, about "
     "in the middle.",
     COFFEE),
    # --- dressing --------------------------------------------------------
    ("HT1", "dressing",
     "There's a radiator directly under my dressing table's left end, and everything over "
     "there gets warm, which isn't ideal for creams. If at all possible, could nothing "
     "at all sit within 15 cm of that left end?",
     DRESSING),
    ("HT2", "dressing",
     "The ensuite door's at the right end of the room and I wash my face at that sink, so "
     "the cleanser's gotta live over at the right end of the table, ready to grab on my way "
     "in.",
     DRESSING),
    ("HT3", "dressing",
     "This serum is not for the face, it is for the hair. Always I use it after the "
     "hairbrush, so please put it directly next to the hairbrush and not any more with the "
     "face bottles.",
     DRESSING),
    ("HT4", "dressing",
     "new palette has a magnetic lid n the makeup brush is meant to rest on top of it. can "
     "the brush lie on the palette pls",
     DRESSING),
    ("HT5", "dressing",
     "Turns out the magnets in my jewelry box lid magnetized my mechanical watch and now it "
     "runs fast. Would you keep the watch a foot or more from the jewelry box from now "
     "on?",
     DRESSING),
    ("HT6", "dressing",
     "I'm rather particular about balance. Could the hairbrush and the jewellery box sit "
     "one on the left and one on the right, each the same distance out from the middle of "
     "the mirror?",
     DRESSING),
    ("HT7", "dressing",
     "I keep my skincare on a little round dish so I can lift the lot out of the way when I "
     "wipe down. That means the moisturiser, cleanser and serum need to huddle together, "
     "each one touching the other two.",
     DRESSING),
    ("HT8", "dressing",
     "I put in my earrings while looking in the mirror, so I want the jewellery box just "
     "beside the mirror on its left side, level with it at the back. The skincare bottles "
     "can shift wherever they fit.",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "HD1": ("row", "glass at the outer end of the knife-spoon-glass row, level with the "
                   "plate's front half (about three o'clock)"),
    "HD2": ("beside", "knife, spoon and glass right of the plate, napkin and fork left of it"),
    "HD3": ("central", "plate on the centre column at the diner's edge"),
    "HD4": ("edge", "setting at the diner's edge, the cutlery's near ends some 10 cm in from it"),
    "HD5": ("row", "the guest's knife-spoon-glass row stretching out along her edge, her glass "
                   "some 18 cm beyond her plate's rim"),
    "HD6": ("edge", "each glass at the outer end of its row, near its diner's edge"),
    "HD7": ("aligned", "the two settings point-symmetric, the glasses at opposite ends, "
                       "over a metre apart"),
    "HD8": ("aligned", "the two plates facing each other straight across the table"),
    "HS1": ("beside", "lamp back right, just in front of the monitor (the monitor further "
                      "from the seat)"),
    "HS2": ("central", "laptop in the middle, on the column between keyboard and monitor"),
    "HS3": ("central", "laptop in the middle of the column in front of the monitor, the lamp "
                       "off to the right"),
    "HS4": ("edge", "mug at the right edge, halfway back"),
    "HS5": ("aligned", "laptop packed tight behind the keyboard on the column"),
    "HS6": ("edge", "mug at the right edge and lamp at the back right, out of the near reach"),
    "HS7": ("beside", "mouse right of the keyboard at the front"),
    "HS8": ("beside", "lamp back right, just in front of the monitor; mug at the right edge"),
    "HC1": ("on_top", "magazines in one stack at the back left"),
    "HC2": ("row", "candle-vase-candle row bunched at the centre"),
    "HC3": ("central", "tray at the front middle, the vase behind it in the centre"),
    "HC4": ("on_top", "all four magazines in one stack"),
    "HC5": ("central", "tray at the front middle, on the centre column"),
    "HC6": ("aligned", "the candles symmetric about the vase, level with each other"),
    "HC7": ("on_top", "keys on the tray"),
    "HC8": ("on_top", "remote on the tray at the front middle"),
    "HT1": ("edge", "jewellery box front left and the moisturiser at the left end"),
    "HT2": ("row", "cleanser in the skincare row at the back left"),
    "HT3": ("row", "serum in the skincare row at the back left, far from the hairbrush"),
    "HT4": ("beside", "makeup brush lying beside the palette, right of the lipstick"),
    "HT5": ("beside", "watch right beside the jewellery box"),
    "HT6": ("aligned", "jewellery box and hairbrush at the two front corners, unequally far "
                       "from the mirror's middle"),
    "HT7": ("row", "skincare in a spaced row left of the mirror"),
    "HT8": ("edge", "jewellery box in the front left corner"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "HD1": ("glass", "two o'clock", "clock face"),
    "HD2": ("mirror image", "knife, spoon and glass", "napkin with the fork", "on the right"),
    "HD3": ("one third of the way", "left end", "whole setting", "my plate"),
    "HD4": ("one inch", "knife, fork and spoon", "an inch in from my edge"),
    "HD5": ("her bits", "within 10 cm", "plate's rim"),
    "HD6": ("both glasses", "30 cm", "every edge"),
    "HD7": ("2 glasses", "ruler's length", "30cm", "its own plate"),
    "HD8": ("her whole setting", "left end", "my setting stays"),
    "HS1": ("lamp", "further away from me", "evrything else"),
    "HS2": ("laptop", "front right corner"),
    "HS3": ("lamp", "centred on the monitor", "just below the screen"),
    "HS4": ("mug", "monitor's left end", "right next to it"),
    "HS5": ("150 mm", "keyboard", "laptop", "straight behind"),
    "HS6": ("everything except the monitor", "60 cm", "where i sit"),
    "HS7": ("mouse", "on top of the closed laptop"),
    "HS8": ("swap the lamp and the mug", "where the mug is now", "where the lamp is now"),
    "HC1": ("one magazine", "each of the four corners", "on top of another"),
    "HC2": ("candles", "a quarter of the way in", "vase", "straight line"),
    "HC3": ("vase", "in front of the tray", "keys and remote stay on the tray"),
    "HC4": ("2 piles of 2", "side by side", "touching", "back left"),
    "HC5": ("tray", "right half", "at the front", "keys and remote on it"),
    "HC6": ("stagger", "candle", "30 cm further back"),
    "HC7": ("keys", "off the tray", "next to the white vase"),
    "HC8": ("remote", "off the tray", "back edge", "in the middle"),
    "HT1": ("nothing at all", "15 cm", "left end"),
    "HT2": ("cleanser", "right end"),
    "HT3": ("serum", "next to the hairbrush", "face bottles"),
    "HT4": ("brush", "on the palette", "on top of it"),
    "HT5": ("watch", "a foot or more", "jewelry box"),
    "HT6": ("jewellery box", "hairbrush", "same distance", "middle of the mirror"),
    "HT7": ("moisturiser, cleanser and serum", "huddle together", "touching the other two"),
    "HT8": ("jewellery box", "beside the mirror", "left side", "level with it"),
}
