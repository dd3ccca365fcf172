"""The kinds requests: 48 free-form requests, six for each of eight kinds of language, written by a
helper kept away from the parser before the mechanisms for these kinds were built (requests.py).
Each entry is (id, family, the request exactly as written, objects); the one check for each id is
in check.py, and WARN_ABOUT lists words a warning would contain if the tool said it could not use
the part that the check judges. Ids are prefixed by kind (KINDS below).
Tables (from `setitup families show`): dining, study, coffee 3.0 x 2.0; dressing 3.0 x 1.5.
Frame: origin front-left, x to the right, y away from the viewer; the speaker sits at the front
edge, y = 0, at the middle of it, unless the request says otherwise. Layout units are metres, so
"30 cm" is 0.30. Objects not in a family's catalog are given as name:LENGTHxDEPTH.
"""

KINDS = {
    "QT": "quantities with units and rough measures (cm, mm, m, inches, feet, a hand's width, far)",
    "SC": "self-corrections and late changes (no wait, actually, scratch that, changed my mind)",
    "SQ": "sequences, comparatives, clock positions, fractions of the table, the other person's sides",
    "AN": "anaphora (it, them, there, the other one, the same as mine but mirrored)",
    "PD": "people described instead of instructed (a cast, a brace, a wheelchair, roles, lists of people)",
    "RM": "the room described where it implies seats or regions (wall, window, TV, door, sofa, curtains)",
    "ST": "structured input inside the instruction (bullets, key: value lines, JSON-like, numbered lists)",
    "NW": "wishes a reader could narrow silently (corners, the side close to me, word order, two-part wishes)",
}


def s(n, *cats):
    return [f"{c}_{i}" for i in range(1, n + 1) for c in cats]


R = [
    # ================================================================ QT: quantities
    ("QT1", "dining",
     "just me for dinner tonight. i'd like the candle close to my plate, no more than 30cm from it",
     ["serving_plate_1", "fork_1", "knife_1", "glass_1", "candle:0.12x0.12"]),
    ("QT2", "study",
     "Could you put my mug about a hand's width away from the laptop? Close enough to grab but not "
     "touching it.",
     ["laptop", "mouse", "mug", "lamp", "book"]),
    ("QT3", "coffee",
     "the plant's leaves are really dry so keep both candles far from it, at least 2 feet away",
     ["plant", "candle_1", "candle_2", "vase", "remote_controller", "book"]),
    ("QT4", "dressing",
     "Hair dryer no more then 4 inches from the left edge of the table pls, the socket is there",
     ["mirror", "hair_dryer", "hairbrush", "comb", "palette", "lipstick", "moisturiser"]),
    ("QT5", "study",
     "Leave the first 400mm of the desk from the front edge completely empty. I rest my forearms "
     "there when I draw.",
     ["laptop", "mouse", "lamp", "mug", "notepad", "pen"]),
    ("QT6", "dining",
     "okay so dinner for two but we both have a cold so um keep our plates far apart like a metre "
     "and a half at least",
     s(2, "serving_plate", "fork", "knife", "glass")),

    # ================================================================ SC: self-corrections
    ("SC1", "study",
     "put the lamp on the right - no wait, on the left",
     ["lamp", "laptop", "mouse", "mug", "notepad"]),
    ("SC2", "dining",
     "Table for two. My friend's left-handed -- oh sorry, I got that backwards, I'm the lefty, she "
     "isn't.",
     s(2, "serving_plate", "napkin", "fork", "knife", "glass")),
    ("SC3", "coffee",
     "remote on the tray please. Actually scratch that, I'm still using it, leave it off the tray.",
     ["tray", "remote_controller", "keys", "glasses", "plant", "candle_1"]),
    ("SC4", "dressing",
     "Jewelry box goes on the left. hmm, no. actually put it on the right side",
     ["mirror", "jewellery_box", "palette", "lipstick", "hairbrush", "perfume_medium", "watch"]),
    ("SC5", "study",
     "Books on the left side of the desk please. The lamp goes at the back, and the mug wherever. "
     "Oh and about the books - I changed my mind, put them on the right with the lamp.",
     ["laptop", "book_1", "book_2", "lamp", "mug", "mouse"]),
    ("SC6", "dining",
     "Dinner for two tonight. Actually make it three people, my brother just texted that he's coming.",
     s(3, "serving_plate", "fork", "knife", "glass")),

    # ================================================================ SQ: sequences, comparatives, clock, fractions
    ("SQ1", "dressing",
     "skincare in a line in front of the mirror: toner first, then the serum, and the cleanser last, "
     "going left to right",
     ["mirror", "cleanser", "serum", "toner", "palette", "lipstick", "hairbrush"]),
    ("SQ2", "dining",
     "Dinner for one. I like my glass at 10 o'clock from the plate.",
     ["serving_plate_1", "fork_1", "knife_1", "glass_1", "napkin_1"]),
    ("SQ3", "coffee",
     "plant -> back quarter of the table",
     ["plant", "vase", "candle_1", "remote_controller", "book", "tea_cup"]),
    ("SQ4", "dining",
     "Dinner for two, my guest sits across from me. Could you put the candle on my guest's right, "
     "near their plate?",
     s(2, "serving_plate", "fork", "knife", "glass") + ["candle:0.12x0.12"]),
    ("SQ5", "coffee",
     "I want the book closer to me than the tray is. Tray is just for the tea things.",
     ["tray", "book", "tea_cup", "tea_pot", "vase"]),
    ("SQ6", "study",
     "the lamp should be nearer to me than the monitor, please",
     ["monitor", "keyboard", "mouse", "lamp", "mug"]),

    # ================================================================ AN: anaphora
    ("AN1", "dining",
     "Dinner for two. There's a candle as well, put it in the middle of the table.",
     s(2, "serving_plate", "fork", "knife", "glass") + ["candle:0.12x0.12"]),
    ("AN2", "dining",
     "Set the table for me and my daughter. She's left-handed, so do her place the same as mine but "
     "mirrored.",
     s(2, "serving_plate", "fork", "knife", "glass")),
    ("AN3", "coffee",
     "Candles on the left end. The vase can go there too.",
     ["candle_1", "candle_2", "vase", "plant", "remote_controller", "book"]),
    ("AN4", "dressing",
     "I've got two perfumes, a big one and a small one. The big one stays at the back by the mirror; "
     "put the other one next to the jewellery box.",
     ["mirror", "perfume_large", "perfume_small", "jewellery_box", "palette", "lipstick", "hairbrush"]),
    ("AN5", "dressing",
     "my comb and my hairbrush i want them at the left end of the table",
     ["mirror", "comb", "hairbrush", "palette", "foundation", "lipstick", "hair_dryer"]),
    ("AN6", "study",
     "Two books. One goes to the left of the laptop and the other one on its right.",
     ["laptop", "book_1", "book_2", "mouse", "mug"]),

    # ================================================================ PD: people described
    ("PD1", "dining",
     "I broke my right arm last week and it's in a cast, so I'm eating with my left hand for now. "
     "Dinner for one.",
     ["serving_plate_1", "fork_1", "knife_1", "glass_1", "napkin_1"]),
    ("PD2", "dining",
     "Dinner tonight for me, my husband and our twins. I've put out all six place settings, just use "
     "what you need and leave the spare ones stacked at the end of the table.",
     s(6, "serving_plate", "fork", "knife")),
    ("PD3", "coffee",
     "Therapy session this afternoon. I'm the therapist, I sit on the sofa at the front; my client "
     "takes the armchair on the far side of the table. The tissues should be where the client can "
     "reach them.",
     ["tissue_box:0.25x0.25", "tea_cup_1", "tea_cup_2", "plant", "vase"]),
    ("PD4", "dressing",
     "My right wrist is in a brace after surgery so I'm doing my hair with my left hand for a few "
     "weeks.",
     ["mirror", "hairbrush", "comb", "palette", "lipstick", "moisturiser"]),
    ("PD5", "study",
     "my son broke his right wrist skateboarding smh so he has to use the mouse with his other hand "
     "for now. laptop + mouse",
     ["laptop", "mouse", "mug", "lamp"]),
    ("PD6", "dining",
     "Dinner for me and my dad. He's in a wheelchair, so he sits at the right end of the table where "
     "there's no chair.",
     s(2, "serving_plate", "fork", "knife", "glass")),

    # ================================================================ RM: the room
    ("RM1", "dining",
     "There are three of us tonight. Heads up, the table's pushed right up against the wall on the "
     "far side.",
     s(3, "serving_plate", "fork", "knife", "glass")),
    ("RM2", "study",
     "The window is on my left and the sun glares on the screen, so keep the laptop away from that "
     "side.",
     ["laptop", "mouse", "lamp", "mug", "book"]),
    ("RM3", "coffee",
     "The sofa runs along the right-hand end of the coffee table, not the front. Put my cup and the "
     "remote on my side.",
     ["tea_cup", "remote_controller", "vase", "plant", "book"]),
    ("RM4", "dressing",
     "The door is just by the left end of the dressing table and people brush past it all the time, "
     "so keep the jewellery box away from that end.",
     ["mirror", "jewellery_box", "palette", "lipstick", "perfume_small", "hairbrush", "watch"]),
    ("RM5", "dining",
     "the tv is on the wall behind the far side of the table and we both wanna watch the match while "
     "we eat. dinner for 2",
     s(2, "serving_plate", "fork", "knife", "glass")),
    ("RM6", "coffee",
     "The curtains hang right behind the coffee table on the far side, so the candles have to stay "
     "well away from the back.",
     ["candle_1", "candle_2", "plant", "vase", "book", "remote_controller"]),

    # ================================================================ ST: structured input
    ("ST1", "study",
     "people: 1\nleft-handed: yes\nlamp: back left\nmug: anywhere",
     ["laptop", "mouse", "lamp", "mug", "notepad"]),
    ("ST2", "dining",
     "- guests: 3\n- left-handed: Sam\n- candle: middle",
     s(3, "serving_plate", "fork", "knife", "glass") + ["candle:0.12x0.12"]),
    ("ST3", "coffee",
     '{"tray": "left end", "remote": "on the tray", "candles": "back"}',
     ["tray", "remote_controller", "candle_1", "candle_2", "plant", "book"]),
    ("ST4", "dressing",
     "Dressing table:\n* mirror - centre, at the back\n* hair dryer - left\n* perfumes - right, "
     "biggest first",
     ["mirror", "hair_dryer", "perfume_small", "perfume_large", "palette", "hairbrush"]),
    ("ST5", "dining",
     "Diners: 2\nSeating: side by side\nStyle: casual",
     s(2, "serving_plate", "fork", "knife", "glass")),
    ("ST6", "study",
     "1) laptop in the middle\n2) mouse on the LEFT of it\n3) mug on the right\n4) lamp behind the "
     "laptop",
     ["laptop", "mouse", "mug", "lamp"]),

    # ================================================================ NW: wishes a reader could narrow
    ("NW1", "study",
     "desk lamp in the front left corner pls",
     ["laptop", "mouse", "lamp", "mug", "book"]),
    ("NW2", "dressing",
     "Keep the perfume on the side of the table close to me, I use it every morning.",
     ["mirror", "perfume_medium", "palette", "lipstick", "hairbrush", "moisturiser", "jewellery_box"]),
    ("NW3", "dining",
     "Left-handed breakfast for one please",
     ["serving_plate_1", "fork_1", "knife_1", "glass_1"]),
    ("NW4", "study",
     "a left-handed person's desk setup: laptop, mouse, lamp, coffee",
     ["laptop", "mouse", "lamp", "mug"]),
    ("NW5", "coffee",
     "vase in the middle of the table and away from the candles",
     ["vase", "candle_1", "candle_2", "plant", "remote_controller", "book"]),
    ("NW6", "dining",
     "put the salt and pepper in the back right corner, out of the way",
     s(2, "serving_plate", "fork", "knife", "glass") + ["salt", "pepper"]),
]

# A warning that contains one of these words is taken to be about the part the check judges.
WARN_ABOUT = {
    "QT1": ("candle", "30", "cm", "close", "no more than"),
    "QT2": ("mug", "hand", "width", "touching", "away"),
    "QT3": ("candle", "plant", "feet", "foot", "far", "2 feet", "at least"),
    "QT4": ("dryer", "hair_dryer", "inch", "edge", "left", "socket", "no more"),
    "QT5": ("400", "mm", "first", "front edge", "empty", "forearm"),
    "QT6": ("apart", "metre", "meter", "half", "far", "cold"),
    "SC1": ("lamp", "left", "right", "no wait", "wait"),
    "SC2": ("left", "lefty", "hand", "backwards", "sorry", "friend", "isn't"),
    "SC3": ("remote", "tray", "scratch", "off", "actually"),
    "SC4": ("jewel", "left", "right", "actually", "hmm"),
    "SC5": ("book", "right", "left", "changed", "mind"),
    "SC6": ("three", "two", "actually", "brother", "people"),
    "SQ1": ("toner", "serum", "cleanser", "first", "last", "left to right", "line", "skincare"),
    "SQ2": ("glass", "o'clock", "oclock", "clock"),
    "SQ3": ("plant", "quarter", "back"),
    "SQ4": ("candle", "guest", "right", "their", "near"),
    "SQ5": ("book", "closer", "tray", "than"),
    "SQ6": ("lamp", "nearer", "monitor", "than"),
    "AN1": ("candle", "put it", "middle"),
    "AN2": ("daughter", "left", "hand", "mirror", "same as mine", "her place"),
    "AN3": ("vase", "there", "too", "candle", "left end"),
    "AN4": ("perfume", "other one", "small", "jewel", "next to"),
    "AN5": ("comb", "hairbrush", "them", "left end", "left"),
    "AN6": ("book", "other one", "its right", "left", "right", "one goes"),
    "PD1": ("arm", "cast", "left", "hand", "right", "broke"),
    "PD2": ("twins", "husband", "six", "spare", "settings", "what you need"),
    "PD3": ("tissue", "client", "therapist", "armchair", "far side", "reach"),
    "PD4": ("wrist", "brace", "left", "hand", "hair", "surgery"),
    "PD5": ("wrist", "son", "mouse", "other hand", "right", "broke"),
    "PD6": ("dad", "wheelchair", "right end", "end", "chair", "sits"),
    "RM1": ("wall", "far side", "pushed", "three", "three of us"),
    "RM2": ("window", "left", "glare", "laptop", "that side", "sun"),
    "RM3": ("sofa", "right-hand end", "right", "end", "my side", "cup", "remote"),
    "RM4": ("door", "left end", "jewel", "brush past", "that end"),
    "RM5": ("tv", "wall", "far side", "watch", "match"),
    "RM6": ("curtain", "candle", "back", "far side", "well away"),
    "ST1": ("lamp", "back left", "left", "back"),
    "ST2": ("left-handed", "left", "hand", "sam", "guests"),
    "ST3": ("tray", "left end", "left"),
    "ST4": ("hair dryer", "dryer", "left"),
    "ST5": ("side by side", "seating", "diners"),
    "ST6": ("mouse", "left", "of it"),
    "NW1": ("lamp", "front left", "corner", "front", "left"),
    "NW2": ("perfume", "side", "close to me", "close", "morning"),
    "NW3": ("left", "hand", "breakfast"),
    "NW4": ("left", "hand", "person", "mouse"),
    "NW5": ("vase", "middle", "candle", "away"),
    "NW6": ("salt", "pepper", "seasoning", "corner", "back right", "back", "right"),
}
