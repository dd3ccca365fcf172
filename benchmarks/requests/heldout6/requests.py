"""heldout6: a sixth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: AD dining, AS study, AC coffee, AT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: AD1-AD4 one diner's
objects, AD5-AD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("AD1", "dining",
     "I broke my left wrist skiing and it's in a cast for six weeks. Can the fork go on "
     "the right of the plate as well, with the knife, so both are on my good side?",
     DINING_ONE),
    ("AD2", "dining",
     "glass is way too far from my plate, keep it within a palm's width of the plate thx",
     DINING_ONE),
    ("AD3", "dining",
     "Kindly shift my full place setting to the right-hand end only. The left side of "
     "the table is having my office papers today.",
     DINING_ONE),
    ("AD4", "dining",
     "I'm eight months pregnant and the bump keeps nudging my plate! Could the plate sit "
     "further in, at least 20 cm back from the edge of the table?",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("AD5", "dining",
     "We've both got the flu this week so no cosy dinner - can you spread our places out "
     "so there's at least a metre between the two plates? Cheers.",
     DINING_TWO),
    ("AD6", "dining",
     "Don't bother putting a napkin out at each place. Just stack both of them in one "
     "pile at the left end of the table and we'll grab them.",
     DINING_TWO),
    ("AD7", "dining",
     "We've pulled the extension leaf out and there's a ridge where it joins, running "
     "front to back right down the middle of the table. Please keep everything off that "
     "join - glasses wobble on it.",
     DINING_TWO),
    ("AD8", "dining",
     "its family style at ours, ppl grab their own. so all the knives forks n spoons go "
     "in the centre of the table plz, not at the places",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("AS1", "study",
     "I run the laptop as a second screen now, so I'd like it sitting beside the monitor "
     "on the monitor's left, same distance back, like a dual-monitor setup.",
     STUDY),
    ("AS2", "study",
     "Last year I poured a whole latte into my old MacBook. Never again! Please make sure "
     "the mug ends up at least 40 cm away from the laptop.",
     STUDY),
    ("AS3", "study",
     "Would you be so kind as to keep the front half of the desk free for my notebook? "
     "Apart from the keyboard and mouse, everything else should go back past the middle.",
     STUDY),
    ("AS4", "study",
     "not using the laptop this week, just shove it shut into the back right corner "
     "outta the way",
     STUDY),
    ("AS5", "study",
     "The lamp's practically touching the monitor and that old bulb gets properly hot. "
     "Could you give it a hand or so of clear space from the screen?",
     STUDY),
    ("AS6", "study",
     "The mouse is too close at the keyboard, my hand hits always the arrow keys. Please "
     "keep the mouse on the right side but with minimum 10 cm space between them.",
     STUDY),
    ("AS7", "study",
     "I'm a bit fussy about symmetry. Can the lamp stand on one side of the monitor and "
     "the mug on the other, so the back of the desk looks balanced?",
     STUDY),
    ("AS8", "study",
     "the lamp switch is on the base and i cant reach it from my chair. bring the lamp "
     "in so its within about 50cm of me yeah?",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("AC1", "coffee",
     "Would it be a terrible bother to move the magazine pile down to the tray's left, "
     "alongside it? I read with my cuppa on the tray and the magazine right there.",
     COFFEE),
    ("AC2", "coffee",
     "remote keeps gettin buried on the tray under the keys n stuff. leave it lying on "
     "the table just off the right end of the tray insted",
     COFFEE),
    ("AC3", "coffee",
     "The candles drip wax all over the wood and it's murder to get off. Stand both of "
     "them on the tray, please - the keys and remote can budge up.",
     COFFEE),
    ("AC4", "coffee",
     "The flower vase is blocking the TV when we are sitting on the sofa. Please put it "
     "at one end of the table, any end is fine for us.",
     COFFEE),
    ("AC5", "coffee",
     "We're having folks over for game night and everybody needs to reach the tray, so "
     "put the tray smack in the center of the table.",
     COFFEE),
    ("AC6", "coffee",
     "turn the magazine pile round sideways so the spines face me, then i can read the "
     "titles without picking em up",
     COFFEE),
    ("AC7", "coffee",
     "There are dried flowers in the vase at the moment and I get nervous with naked "
     "flames that close. Could each candle be kept a good foot away from the vase?",
     COFFEE),
    ("AC8", "coffee",
     "The two candles and the vase make a row straight across my view of the television. "
     "Please turn that row so it runs from the front of the table to the back, each one "
     "behind the one before.",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("AT1", "dressing",
     "After I put on my watch I always spray the small perfume on the same wrist, so I "
     "want that the small perfume stands directly beside the watch.",
     DRESSING),
    ("AT2", "dressing",
     "lipstick just behind the palette, keep knocking it over when i reach for the "
     "brush. ta",
     DRESSING),
    ("AT3", "dressing",
     "All my brushes belong together. Could the makeup brush sit nearer to the hairbrush "
     "than to anything else on the table?",
     DRESSING),
    ("AT4", "dressing",
     "I'm chronically late in the mornings. If my watch sat right next to the mirror, "
     "I'd actually see the time while I'm doing my face.",
     DRESSING),
    ("AT5", "dressing",
     "The perfume bottles are standing too tight together, when I lift one the other "
     "ones also fall. Please do keep at least two fingers of space between each of the "
     "bottles.",
     DRESSING),
    ("AT6", "dressing",
     "The back of my dressing table gets the afternoon sun and it's no good for my "
     "skincare. Can the moisturiser, cleanser and serum go down the left-hand edge "
     "instead, front to back in a line?",
     DRESSING),
    ("AT7", "dressing",
     "My mirror tilts, and when I angle it back the top bangs into the wall. Can you "
     "bring it forward so there's about 4 inches between the mirror and the back edge?",
     DRESSING),
    ("AT8", "dressing",
     "that big perfume's too pretty to hide at the end of the row. stick it out in "
     "the middle where the light hits it, would ya",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "AD1": ("beside", "fork on the napkin left of the plate"),
    "AD2": ("row", "glass at the outer end of the knife-spoon-glass row, well away from the plate"),
    "AD3": ("central", "the setting on the centre column"),
    "AD4": ("edge", "plate at the diner's edge"),
    "AD5": ("aligned", "the two plates facing each other straight across the middle"),
    "AD6": ("on_top", "each fork on its own napkin at its own place"),
    "AD7": ("central", "both settings on the centre column"),
    "AD8": ("beside", "each diner's cutlery either side of their plate"),
    "AS1": ("aligned", "laptop in front of the monitor on one column"),
    "AS2": ("edge", "mug at the right edge, only about 27 cm from the laptop"),
    "AS3": ("central", "laptop in the middle, mug at the right edge halfway back"),
    "AS4": ("central", "laptop in the middle"),
    "AS5": ("beside", "lamp back right just in front of the monitor"),
    "AS6": ("beside", "mouse just right of the keyboard"),
    "AS7": ("beside", "lamp just in front of the monitor's right half, mug at the right edge"),
    "AS8": ("beside", "lamp back right just in front of the monitor, out of reach"),
    "AC1": ("edge", "magazines stacked at the back left"),
    "AC2": ("on_top", "remote on the tray"),
    "AC3": ("row", "candles either side of the vase in the centre"),
    "AC4": ("central", "vase in the centre"),
    "AC5": ("edge", "tray at the front edge"),
    "AC6": ("aligned", "magazines squared up in one stack, long side front to back"),
    "AC7": ("row", "candles close either side of the vase"),
    "AC8": ("row", "candle-vase-candle in a row across the table"),
    "AT1": ("row", "small perfume at the inner end of the perfume row by the mirror"),
    "AT2": ("beside", "lipstick right of the palette"),
    "AT3": ("beside", "makeup brush right of the palette, beside the lipstick"),
    "AT4": ("beside", "watch beside the jewellery box at the front left"),
    "AT5": ("row", "perfumes in a tight row sorted small to large"),
    "AT6": ("row", "skincare in a row along the back left of the mirror"),
    "AT7": ("edge", "mirror at the back edge"),
    "AT8": ("row", "large perfume at the outer end of the sorted perfume row"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "AD1": ("fork", "right of the plate", "with the knife"),
    "AD2": ("glass", "palm's width", "too far"),
    "AD3": ("place setting", "right-hand end", "left side"),
    "AD4": ("plate", "further in", "20 cm", "edge of the table"),
    "AD5": ("a metre", "two plates", "spread"),
    "AD6": ("napkin", "one pile", "left end"),
    "AD7": ("ridge", "join", "down the middle"),
    "AD8": ("knives forks n spoons", "centre of the table", "not at the places"),
    "AS1": ("laptop", "second screen", "beside the monitor", "monitor's left"),
    "AS2": ("mug", "40 cm", "away from the laptop"),
    "AS3": ("front half", "free", "back past the middle", "everything else"),
    "AS4": ("laptop", "back right corner"),
    "AS5": ("lamp", "hand or so", "clear space", "touching the monitor"),
    "AS6": ("mouse", "10 cm", "space between", "too close"),
    "AS7": ("lamp", "mug", "one side of the monitor", "symmetry"),
    "AS8": ("lamp", "50cm", "of me"),
    "AC1": ("magazine pile", "tray's left", "alongside"),
    "AC2": ("remote", "off the right end", "tray"),
    "AC3": ("candles", "on the tray", "both of them"),
    "AC4": ("vase", "one end", "blocking the tv"),
    "AC5": ("tray", "smack in the center", "reach the tray"),
    "AC6": ("magazine", "sideways", "spines face me"),
    "AC7": ("candle", "a good foot", "away from the vase"),
    "AC8": ("candles and the vase", "front of the table to the back", "row"),
    "AT1": ("small perfume", "beside the watch"),
    "AT2": ("lipstick", "behind the palette"),
    "AT3": ("makeup brush", "nearer to the hairbrush", "anything else"),
    "AT4": ("watch", "next to the mirror"),
    "AT5": ("perfume bottles", "two fingers", "too tight", "between each"),
    "AT6": ("moisturiser, cleanser and serum", "left-hand edge", "front to back", "skincare"),
    "AT7": ("mirror", "4 inches", "back edge", "forward"),
    "AT8": ("big perfume", "in the middle", "end of the row"),
}
