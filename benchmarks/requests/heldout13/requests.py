"""heldout13: a thirteenth held-out set of 32 requests, each ONE plain wish against the
family's default layout (8 a family: HD dining, HS study, HC coffee, HT dressing), on each
family's default objects exactly as ../family_defaults.py names them (dining: HD1-HD4 one
diner's objects, HD5-HD8 two diners'). Written by an outside helper session kept away from
the planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -----------------------------------------------
    ("HD1", "dining",
     "In my country chopsticks are laid across, in front of the dish. So the knife also "
     "please lay across before my plate, between me and the plate, not standing on "
     "its right side.",
     DINING_ONE),
    ("HD2", "dining",
     "When I reach out, my hand goes in an arc, going further away from me as it goes "
     "right. So kindly arrange knife, spoon and glass like steps out on the plate's "
     "right-hand side: the spoon placed 5 cm behind the level of the knife, and the glass another 5 "
     "cm behind the spoon.",
     DINING_ONE),
    ("HD3", "dining",
     "arm in a sling this wk n i cant stretch past my knife. glass needs to be no further "
     "from me than the knife is pls",
     DINING_ONE),
    ("HD4", "dining",
     "The baby's finally asleep next door and every time I pick up my knife it clatters "
     "against the spoon. Could the spoon lie at least a phone's length from the knife, say "
     "15 cm? Keep it on my right-hand side of the plate, mind.",
     DINING_ONE),
    # --- dining: two diners ----------------------------------------------
    ("HD5", "dining",
     "My dad's got Parkinson's and his hand shakes when he reaches out to the side, so his "
     "drink ends up everywhere. Would you put his glass straight in front of his plate, "
     "between him and it, on his side of the table? I'm sat on the near side.",
     DINING_TWO),
    ("HD6", "dining",
     "Tonight I am having a sizzler, it comes on a hot iron plate and the butter is "
     "spitting everywhere. My glass should be kept minimum 30 cm away from my plate, on my "
     "side only. For my friend, no change please.",
     DINING_TWO),
    ("HD7", "dining",
     "We're eating at the drop-leaf table tonight and the two flaps at the ends are kind of "
     "wobbly. Can you keep both place settings on the solid middle part, so nothing's "
     "closer than 45 cm to either end?",
     DINING_TWO),
    ("HD8", "dining",
     "My mate's coming for tea and she's too shy to ever ask for a top-up, so I want to "
     "keep her glass full without getting up. Can her glass sit no more than 2 feet from "
     "me, but still by her own plate?",
     DINING_TWO),
    # --- study -----------------------------------------------------------
    ("HS1", "study",
     "My doctor's put me on light therapy for the winter blues, and the instructions say "
     "the lamp should be off to one side at about 45 degrees, not straight ahead. Could the "
     "lamp go roughly 45 degrees to my right?",
     STUDY),
    ("HS2", "study",
     "Me right elbow sits on the armrest and my forearm just swings round from there like a "
     "windscreen wiper. Can the mouse and the mug be the same distance from me, so both end "
     "up under my hand?",
     STUDY),
    ("HS3", "study",
     "summer nites the moths go nuts round my lamp n keep droppin in my tea. lamp n mug at "
     "least 40cm apart plz",
     STUDY),
    ("HS4", "study",
     "My optician tells me the screen ought to be about an arm's length from my eyes, "
     "roughly 65 cm, and at the moment it's well beyond that. Would you mind bringing the "
     "monitor forward to about that distance from me? The laptop can shuffle wherever it "
     "needs to.",
     STUDY),
    ("HS5", "study",
     "On the left half of my monitor always the video plays that I am subtitling, and I "
     "am typing on the laptop. So the laptop please put under the right half of the "
     "monitor, in front of it, centred on that half.",
     STUDY),
    ("HS6", "study",
     "When I'm gaming I grab my drink without taking my eyes off the screen, and I've sent "
     "the keyboard flying reaching over it. Could you set the mug so nothing at all is in "
     "the way of a straight reach from my chair to it?",
     STUDY),
    ("HS7", "study",
     "My keyboard has black keys and no backlight, and I am a two-finger typist, always I "
     "look down at the keys. Kindly keep the lamp just behind the keyboard at its right "
     "end, so light falls on the keys.",
     STUDY),
    ("HS8", "study",
     "Physio reckons the RSI in my wrist comes from reaching way out to the right for the "
     "mouse. She wants it only 10 to 20 cm right of my middle, still down the front. "
     "Keyboard can slide left to make room.",
     STUDY),
    # --- coffee ----------------------------------------------------------
    ("HC1", "coffee",
     "Our tray has a little dish moulded into its back left corner that's made for keys. "
     "Could the keys go in that corner of the tray, snug against its back and left sides? "
     "The remote stays on the tray.",
     COFFEE),
    ("HC2", "coffee",
     "The vase is heavy glass with a rough base and it's scratching the varnish. Could one "
     "of the magazines go underneath it as padding, please, with the other three left in "
     "their pile?",
     COFFEE),
    ("HC3", "coffee",
     "That candle, vase, candle line across the middle looks so stiff. My sister does "
     "interiors and says run it on a slant instead: left candle nearer the front, right "
     "candle further back, vase still in the middle of the line.",
     COFFEE),
    ("HC4", "coffee",
     "My wife's recliner is pulled up to the coffee table's front left corner, and the "
     "roses in the vase are for her. Any chance the vase could go into that corner, so "
     "they're right beside her?",
     COFFEE),
    ("HC5", "coffee",
     "got a 50cm table runner w weighted ends n a candle holds down each end. so candles "
     "50cm apart centre to centre, vase in the middle of the runner, all in a line left to "
     "right",
     COFFEE),
    ("HC6", "coffee",
     "There is a white water stain on the wood, about 20 cm to the left of where the vase "
     "is standing now. Please move the vase onto the stain to hide it; the left candle may "
     "shift out of the way.",
     COFFEE),
    ("HC7", "coffee",
     "I collect vintage magazines and like them on display. Could you lay the four flat in "
     "an L round the back left corner, a couple along the back edge and a couple down the "
     "left end, without any overlapping?",
     COFFEE),
    ("HC8", "coffee",
     "Hubby's got the armchair down the right end and I'm on the sofa in the middle. Take the "
     "remote off the tray and put it halfway between his chair and me, so neither of us "
     "has to lean over.",
     COFFEE),
    # --- dressing --------------------------------------------------------
    ("HT1", "dressing",
     "My sister and I share this dressing table: she uses the left of the mirror and I use "
     "the right. We've agreed it's only fair to have the same number of things on each "
     "side of the mirror, so please balance the numbers.",
     DRESSING),
    ("HT2", "dressing",
     "my teenager keeps nicking my perfume lol. hide all 3 bottles behind the mirror where "
     "she wont spot them, shift the mirror forward if u need",
     DRESSING),
    ("HT3", "dressing",
     "I'm listing a few bottles on Marketplace and want one photo of all six: the "
     "moisturizer, the cleanser, the serum and the three perfumes in a single row along the "
     "back, biggest at the left end down to the smallest at the right.",
     DRESSING),
    ("HT4", "dressing",
     "The glass top over the left half of my dressing table has cracked. So the heavy "
     "mirror I want centred on the right half, where the glass is still good; the perfumes "
     "can go where is space.",
     DRESSING),
    ("HT5", "dressing",
     "My dressing table has three drawers across the front, evenly spaced, and I like each "
     "thing to sit above the drawer it lives in. Could the jewellery box go over the left "
     "drawer, the palette over the middle one and the hairbrush over the right one?",
     DRESSING),
    ("HT6", "dressing",
     "The front left corner of my table has a rough chipped edge which is snagging the "
     "velvet of my jewellery box. Kindly keep the box at least 20 cm from the left end and "
     "also 20 cm from the front edge.",
     DRESSING),
    ("HT7", "dressing",
     "the moisturiser is actually my hand cream, i rub it in right before my watch goes on. "
     "so put it right beside the watch pls",
     DRESSING),
    ("HT8", "dressing",
     "There's a little mother-of-pearl circle inlaid right in the middle of my vanity top, "
     "and that's always been where my watch lives. Could you put the watch on that spot, "
     "the exact center of the table?",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "HD1": ("beside", "knife standing upright right of the plate"),
    "HD2": ("row", "knife, spoon and glass in a row right of the plate, the spoon and the "
                   "glass no further back than the knife (the glass nearer the edge)"),
    "HD3": ("row", "glass at the outer end of the knife-spoon-glass row, further from the "
                   "seat than the knife"),
    "HD4": ("row", "spoon packed beside the knife in the row, some 3 cm apart"),
    "HD5": ("row", "the guest's glass at the outer end of her row, beside her plate"),
    "HD6": ("beside", "my glass just beyond the spoon, some 19 cm from my plate's rim"),
    "HD7": ("row", "both rows stretching out towards the ends, each glass some 16 cm from "
                   "its end"),
    "HD8": ("edge", "the guest's glass at her far edge of the table, out of the speaker's "
                    "reach"),
    "HS1": ("aligned", "lamp at the back just off the monitor-laptop-keyboard column, "
                       "about 18 degrees off straight ahead"),
    "HS2": ("edge", "mug at the right edge, halfway back, much further from the seat than "
                    "the mouse"),
    "HS3": ("beside", "lamp at the back right and the mug at the right edge, some 31 cm "
                      "apart"),
    "HS4": ("edge", "monitor pushed to the back edge, some 83 cm from the seat"),
    "HS5": ("central", "laptop in the middle, on the centre column in front of the "
                       "monitor's middle"),
    "HS6": ("edge", "mug at the right edge, behind the keyboard's right end as seen from "
                    "the seat"),
    "HS7": ("beside", "lamp back right, just in front of the monitor, far behind the "
                      "keyboard"),
    "HS8": ("beside", "mouse right of the keyboard, beyond its right end"),
    "HC1": ("beside", "keys left of the remote near the middle of the tray"),
    "HC2": ("on_top", "magazines in one stack at the back left"),
    "HC3": ("row", "candle-vase-candle row straight across the middle"),
    "HC4": ("central", "vase in the centre of the table"),
    "HC5": ("row", "candle-vase-candle row bunched at the centre, the candles some 31 cm "
                   "apart"),
    "HC6": ("central", "vase in the centre, between the candles"),
    "HC7": ("on_top", "magazines in one stack at the back left"),
    "HC8": ("on_top", "remote on the tray at the front middle"),
    "HT1": ("edge", "jewellery box front left with the watch beside it, so five things "
                    "left of the mirror and four right of it"),
    "HT2": ("row", "perfumes sorted small to large in a row right of the mirror"),
    "HT3": ("row", "skincare row left of the mirror and perfumes sorted right of it, two "
                   "separate rows"),
    "HT4": ("central", "mirror at the back middle"),
    "HT5": ("edge", "hairbrush at the front right, near the right end"),
    "HT6": ("edge", "jewellery box in the front left corner"),
    "HT7": ("row", "moisturiser at the outer end of the skincare row at the back left"),
    "HT8": ("beside", "watch beside the jewellery box at the front left"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "HD1": ("knife", "lay across", "before my plate", "between me and the plate"),
    "HD2": ("like steps", "5 cm behind", "knife, spoon and glass", "right-hand"),
    "HD3": ("glass", "no further from me than the knife"),
    "HD4": ("spoon", "a phone's length", "15 cm", "right-hand side"),
    "HD5": ("his glass", "straight in front of his plate", "between him and it"),
    "HD6": ("my glass", "minimum 30 cm", "away from my plate", "no change"),
    "HD7": ("both place settings", "solid middle part", "45 cm", "either end"),
    "HD8": ("her glass", "2 feet from me", "by her own plate"),
    "HS1": ("lamp", "45 degrees", "to my right"),
    "HS2": ("mouse and the mug", "same distance from me", "under my hand"),
    "HS3": ("lamp n mug", "40cm apart"),
    "HS4": ("monitor", "arm's length", "65 cm", "that distance from me"),
    "HS5": ("laptop", "right half of the monitor", "centred on that half"),
    "HS6": ("mug", "nothing at all is in the way", "straight reach"),
    "HS7": ("lamp", "just behind the keyboard", "right end"),
    "HS8": ("mouse", "10 to 20 cm", "right of my middle", "down the front"),
    "HC1": ("keys", "back left corner", "that corner of the tray", "remote stays on the tray"),
    "HC2": ("vase", "one of the magazines", "underneath it", "other three left in their pile"),
    "HC3": ("on a slant", "left candle nearer the front", "right candle further back",
            "vase still in the middle"),
    "HC4": ("vase", "front left corner", "into that corner"),
    "HC5": ("candles 50cm apart", "centre to centre", "vase in the middle", "in a line"),
    "HC6": ("vase", "20 cm to the left", "onto the stain"),
    "HC7": ("magazines", "in an l", "back left corner", "without any overlapping"),
    "HC8": ("remote", "off the tray", "halfway between his chair and me"),
    "HT1": ("same number of things", "each side of the mirror", "balance the numbers"),
    "HT2": ("all 3 bottles", "behind the mirror"),
    "HT3": ("all six", "single row along the back", "biggest at the left",
            "smallest at the right"),
    "HT4": ("mirror", "centred on the right half"),
    "HT5": ("jewellery box", "palette", "hairbrush", "left drawer", "middle one", "right one"),
    "HT6": ("box", "20 cm from the left end", "20 cm from the front edge"),
    "HT7": ("moisturiser", "right beside the watch"),
    "HT8": ("watch", "that spot", "exact center of the table"),
}
