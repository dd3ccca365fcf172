"""heldout11: an eleventh held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: GD dining, GS study, GC coffee, GT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: GD1-GD4 one diner's
objects, GD5-GD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -----------------------------------------------
    ("GD1", "dining",
     "I am having a working dinner tonight and my laptop will be kept open on my left "
     "side. So kindly keep nothing at all to the left of my plate. The napkin and fork "
     "also can go on the right side.",
     DINING_ONE),
    ("GD2", "dining",
     "sittin on a low stool tonite n the table's high for me. pull my plate right down to "
     "the edge so its touching it, cant reach otherwise",
     DINING_ONE),
    ("GD3", "dining",
     "I'm taking photos of the table for my food blog and the setting looks lopsided: the "
     "glass sticks out much further on the right than anything does on the left. Could you "
     "even it up, so the things on either side of the plate reach out the same distance "
     "from it?",
     DINING_ONE),
    ("GD4", "dining",
     "Ribs tonight, so I'll be wiping my fingers every two seconds, and I'm a righty. "
     "Chuck the napkin out past the glass on the right, mate, just beyond it. The fork can "
     "sit on the table by itself on the left.",
     DINING_ONE),
    # --- dining: two diners ----------------------------------------------
    ("GD5", "dining",
     "My aunty has frozen shoulder on right side, she can lift only with left hand. Her "
     "glass please keep on her left side, close to her plate. My glass no change.",
     DINING_TWO),
    ("GD6", "dining",
     "We're doing fondue tonight, so the pot and its little burner sit on the table's "
     "center point. Would you mind keeping everything else a foot or more clear of that "
     "very center, so nobody's reaching across the flame?",
     DINING_TWO),
    ("GD7", "dining",
     "My mother-in-law is joining me and she's in a wheelchair; the armrests stop her "
     "getting in close. Could her plate be brought right up to her edge of the table, "
     "touching it, so she isn't stretching?",
     DINING_TWO),
    ("GD8", "dining",
     "theres a table leg right where my knees go, middle of my side. slide my whole "
     "setting about 30cm to the right pls, hers stays where it is",
     DINING_TWO),
    # --- study -----------------------------------------------------------
    ("GS1", "study",
     "I'm right-handed and take a lot of notes by hand, so when the light comes from the "
     "right my hand throws a shadow over the page. Could the lamp stand just to the left "
     "of the keyboard, right beside its left end?",
     STUDY),
    ("GS2", "study",
     "The heater's under the right end of my desk and my iced coffee goes lukewarm in "
     "about ten minutes flat. Can the mug live on the other side, right next to the laptop "
     "on its left, about level with it?",
     STUDY),
    ("GS3", "study",
     "for video calls i put my phone on a little tripod between the keyboard and the "
     "monitor, dead ahead of me. need a strip ~20cm wide straight up the middle from "
     "keyboard to monitor with nothing in it. laptop can go either side",
     STUDY),
    ("GS4", "study",
     "My desk has a raised wooden border all around, about 5 cm, and things standing on it "
     "are tilting. Please keep every item minimum 10 cm inside from all the edges of the "
     "desk.",
     STUDY),
    ("GS5", "study",
     "mouse battery died, using the trackpad til the new one comes. stick the mouse up in "
     "the back left corner where it wont get knocked",
     STUDY),
    ("GS6", "study",
     "This week I'm cutting out fabric on the desk for a sewing project, and the keyboard "
     "is just in the way. Would you mind laying it lengthwise along the desk's left edge, "
     "its long side running from front to back, out of my way?",
     STUDY),
    ("GS7", "study",
     "The morning sun through the window on my right makes the screen unreadable. Could "
     "the monitor shift left until none of it is past the middle of the desk?",
     STUDY),
    ("GS8", "study",
     "When I type, the keyboard bumps the laptop and the screen wobbles like crazy. Could "
     "you set the laptop exactly halfway between the keyboard and the monitor, with the "
     "same gap in front of it as behind it?",
     STUDY),
    # --- coffee ----------------------------------------------------------
    ("GC1", "coffee",
     "the ceiling fan keeps flipping the magazine pages n the top one slid off twice. put "
     "my keys on top of the pile as a paperweight, ta",
     COFFEE),
    ("GC2", "coffee",
     "Last week my hair nearly caught one of the candles when I leaned in for my tea. From "
     "now on I'd like both candles at least 70 cm from where I sit, please. Further back "
     "or off towards the ends, whatever works.",
     COFFEE),
    ("GC3", "coffee",
     "These are sunflowers, they need the light from the window, which is on the right "
     "side of the table. Kindly put the vase at the right end of the table, right against "
     "that edge, near the window.",
     COFFEE),
    ("GC4", "coffee",
     "This table is in the waiting area of my salon, with chairs all the way round it. "
     "Could the magazines sit out in the table's middle, still in one stack, so everyone "
     "can reach them?",
     COFFEE),
    ("GC5", "coffee",
     "Our TV hangs on the right wall, not in front of the sofa. So the remote should lie "
     "across the tray, pointing to the right side, not pointing forward. Keep it on the "
     "tray.",
     COFFEE),
    ("GC6", "coffee",
     "eating dinner off the coffee table tonight in front of the game. need a spot at the "
     "front edge straight ahead of where im sitting, about 16 inches wide n a foot deep, "
     "totally empty for my plate",
     COFFEE),
    ("GC7", "coffee",
     "I've finished two of the magazines and I'm passing them on to my neighbour tomorrow. "
     "Could you lay those two on the tray so I don't forget them, and keep the other two "
     "stacked up in their corner?",
     COFFEE),
    ("GC8", "coffee",
     "I sit on the chaise part of our L-shaped sofa, which is at the right end of the "
     "coffee table. Could the remote come off the tray and go right at that end, up "
     "against the edge where I can grab it?",
     COFFEE),
    # --- dressing --------------------------------------------------------
    ("GT1", "dressing",
     "The bedroom door swings open against the right end of my dressing table and keeps "
     "knocking the perfume bottles. Could all three be kept 40 cm or more from that end?",
     DRESSING),
    ("GT2", "dressing",
     "A makeup artist is coming Saturday for my sister's wedding and she works standing on "
     "my right. Can the palette, the lipstick and the makeup brush all go over at the "
     "right end so they're in her reach?",
     DRESSING),
    ("GT3", "dressing",
     "My mirror has a wide flat glass base that wipes clean, and the little perfume bottle "
     "leaks a bit round the cap, so I'd love it standing up on the mirror's base instead "
     "of in the line with the other two.",
     DRESSING),
    ("GT4", "dressing",
     "Wardrobe with my jewellery drawer is on right side of my room, and I do my hair by "
     "the window on left side. So please exchange the jewellery box and the hairbrush: box "
     "in the front right corner, hairbrush in the front left corner.",
     DRESSING),
    ("GT5", "dressing",
     "i mix a drop of serum into my foundation every morning so it has to sit right up "
     "beside the palette. any side is fine",
     DRESSING),
    ("GT6", "dressing",
     "Loose powder off the makeup brush keeps getting into the lipstick cap, gross. Keep "
     "the brush at least 8 inches away from the lipstick, would ya?",
     DRESSING),
    ("GT7", "dressing",
     "The cleanser pump drips and the other bottles get sticky because they are standing "
     "against it. Kindly keep at least 10 cm gap between each of the three skincare "
     "bottles.",
     DRESSING),
    ("GT8", "dressing",
     "I used to do shop window displays and straight lines matter to me. The jewellery "
     "box, the palette and the hairbrush should all sit with their fronts right on the "
     "table's front edge, level with each other.",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "GD1": ("beside", "napkin and fork laid on the table left of the plate"),
    "GD2": ("edge", "plate at the diner's edge but set some 8 cm in from it"),
    "GD3": ("aligned", "the setting lopsided about the plate: the row right of it reaches "
                       "nearly twice as far as the napkin left of it"),
    "GD4": ("on_top", "fork on the napkin left of the plate"),
    "GD5": ("beside", "the guest's glass at the outer end of her row, on her right"),
    "GD6": ("central", "both settings on the centre column, reaching in towards the middle"),
    "GD7": ("edge", "the guest's plate at her edge but set some 6 cm in from it"),
    "GD8": ("aligned", "the two plates facing each other straight across the table"),
    "GS1": ("beside", "lamp back right, just in front of the monitor"),
    "GS2": ("edge", "mug at the right edge, halfway back"),
    "GS3": ("central", "laptop in the middle, on the column between keyboard and monitor"),
    "GS4": ("edge", "monitor against the back edge, mug near the right edge, keyboard near "
                    "the front edge"),
    "GS5": ("beside", "mouse just right of the keyboard at the front"),
    "GS6": ("central", "keyboard across the front middle"),
    "GS7": ("central", "monitor at the back middle, across the desk's centre line"),
    "GS8": ("aligned", "laptop packed tight against the keyboard on the column, far from the "
                       "monitor"),
    "GC1": ("on_top", "keys on the tray"),
    "GC2": ("row", "candle-vase-candle row across the centre, within reach of the front"),
    "GC3": ("row", "vase in the middle of the candle-vase-candle row at the centre"),
    "GC4": ("edge", "magazines stacked at the back left"),
    "GC5": ("aligned", "remote lying square on the tray, its long side front to back"),
    "GC6": ("central", "tray at the front middle, on the centre column"),
    "GC7": ("on_top", "all four magazines in one stack off the tray"),
    "GC8": ("on_top", "remote on the tray at the front middle"),
    "GT1": ("row", "perfumes sorted small to large right of the mirror, the large one "
                   "reaching towards the right end"),
    "GT2": ("central", "palette front middle with the lipstick and brush beside it"),
    "GT3": ("row", "perfumes in a sorted line right of the mirror"),
    "GT4": ("edge", "jewellery box front left, hairbrush front right"),
    "GT5": ("beside", "serum in the skincare row at the back left, far from the palette"),
    "GT6": ("beside", "lipstick and brush side by side right of the palette"),
    "GT7": ("row", "skincare in a tight row left of the mirror"),
    "GT8": ("aligned", "palette set back under the mirror, out of line with the box and "
                       "hairbrush at the front"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "GD1": ("nothing at all", "left of my plate", "napkin and fork"),
    "GD2": ("plate", "to the edge", "touching"),
    "GD3": ("lopsided", "same distance", "either side of the plate"),
    "GD4": ("napkin", "past the glass", "fork"),
    "GD5": ("her glass", "her left side", "my glass"),
    "GD6": ("a foot", "very center", "everything else"),
    "GD7": ("her plate", "her edge of the table", "touching"),
    "GD8": ("whole setting", "30cm to the right", "hers stays"),
    "GS1": ("lamp", "left of the keyboard", "left end"),
    "GS2": ("mug", "next to the laptop", "level with it"),
    "GS3": ("strip", "~20cm wide", "nothing in it", "laptop"),
    "GS4": ("10 cm", "every item", "all the edges"),
    "GS5": ("mouse", "back left corner"),
    "GS6": ("keyboard", "lengthwise", "left edge", "front to back"),
    "GS7": ("monitor", "past the middle", "shift left"),
    "GS8": ("laptop", "halfway between", "same gap"),
    "GC1": ("keys", "on top of the pile", "paperweight"),
    "GC2": ("candles", "70 cm", "where i sit"),
    "GC3": ("vase", "right end", "against that edge"),
    "GC4": ("magazines", "table's middle", "one stack"),
    "GC5": ("remote", "across the tray", "pointing to the right"),
    "GC6": ("spot", "straight ahead", "16 inches", "a foot deep", "totally empty"),
    "GC7": ("those two", "on the tray", "other two", "their corner"),
    "GC8": ("remote", "off the tray", "right end", "against the edge"),
    "GT1": ("perfume", "40 cm or more", "that end"),
    "GT2": ("palette", "lipstick", "makeup brush", "right end"),
    "GT3": ("little perfume", "mirror's base"),
    "GT4": ("jewellery box", "hairbrush", "front right corner", "front left corner"),
    "GT5": ("serum", "beside the palette"),
    "GT6": ("brush", "8 inches", "lipstick"),
    "GT7": ("10 cm", "skincare", "between each"),
    "GT8": ("jewellery box", "fronts", "front edge", "level"),
}
