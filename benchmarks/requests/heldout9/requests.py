"""heldout9: a ninth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: ED dining, ES study, EC coffee, ET dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: ED1-ED4 one diner's
objects, ED5-ED8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("ED1", "dining",
     "i drink loads of water w my tablets at dinner. glass shud be the first thing to the "
     "right of my plate, knife n spoon can go further out past it",
     DINING_ONE),
    ("ED2", "dining",
     "Would you mind laying the napkin flat along the edge of the table, just in front of "
     "my plate, rather than off to one side? I like to draw it straight onto my lap as I "
     "sit down.",
     DINING_ONE),
    ("ED3", "dining",
     "The chair in front of the middle of the table has a wobbly leg, so I always sit in "
     "the one to its left. Could you move my whole place setting over, about 25 "
     "centimeters left of center, so it's in front of me?",
     DINING_ONE),
    ("ED4", "dining",
     "We are eating outside on the verandah and the breeze keeps moving the cutlery. "
     "Kindly keep the knife and spoon also on the napkin along with the fork, all three "
     "together on the napkin.",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("ED5", "dining",
     "Having the brother-in-law round and we're doing it proper posh tonight - one of us "
     "at each end of the table, facing each other down the length of it. Reckon you can "
     "set that up?",
     DINING_TWO),
    ("ED6", "dining",
     "In my family the napkin is never under the fork. Please put each napkin at the left, "
     "outside of the fork, and the fork lie on the table between napkin and plate.",
     DINING_TWO),
    ("ED7", "dining",
     "We're having pie afterwards, so if it isn't too much bother, could each spoon lie "
     "crosswise just past the top of its own plate, the way restaurants set the dessert "
     "spoon?",
     DINING_TWO),
    ("ED8", "dining",
     "we share 1 water jug n it only fits at one end. put both glasses at the same end of "
     "the table, either end, but each still by its own plate pls",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("ES1", "study",
     "Got one of those huge mouse mats that hangs off the right of the desk. Nothing "
     "should be further out to the right than the mouse, yeah? Shift whatever's in the "
     "way.",
     STUDY),
    ("ES2", "study",
     "The charger cable of my laptop is very short and the socket is on the left wall. "
     "Please put the laptop so it touches the left edge of the desk.",
     STUDY),
    ("ES3", "study",
     "When I'm editing I need the bottom left of the monitor, that's where the timeline "
     "lives, and the laptop lid hides it. Could the laptop budge right so none of it is "
     "left of the monitor's middle? Keep it in front of the monitor though.",
     STUDY),
    ("ES4", "study",
     "I retouch photos late at night and only want light where my hand is. Please set the "
     "lamp right behind the mouse, close enough that it lights up my mouse hand.",
     STUDY),
    ("ES5", "study",
     "left hand for drinkin, right hand for the mouse. mug on the left of the keyboard pls, "
     "right up next to it",
     STUDY),
    ("ES6", "study",
     "The mouse mat is on the far right, so kindly place the mug in the gap between the "
     "keyboard and the mouse, on the same line as them. That way my tea is in reach of "
     "either hand.",
     STUDY),
    ("ES7", "study",
     "I've clamped a monitor arm to the right-hand end of the desk, so the screen has to "
     "go over there now, its right end flush with the edge. Still at the back, obviously.",
     STUDY),
    ("ES8", "study",
     "My laptop runs really hot and the vents are on the sides and the back. Would it be "
     "possible to leave about 5 inches of open desk all the way around it, with nothing "
     "any closer than that?",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("EC1", "coffee",
     "We're swapping magazines at book club tonight and I want every cover on show. Can you "
     "lay the magazines out two by two in a square instead of a stack, none of them "
     "covering another?",
     COFFEE),
    ("EC2", "coffee",
     "me n the missus both read on the couch. take 2 of the mags off the pile and put one "
     "each side of the tray, the other 2 can stay stacked",
     COFFEE),
    ("EC3", "coffee",
     "Our toddler's just started pulling himself up on the coffee table. Could the keys and "
     "the remote both go up in the back right corner, well away from his side?",
     COFFEE),
    ("EC4", "coffee",
     "Keys and remote both stay on the tray, but please not so close together: keys at one "
     "end of the tray, remote at the other end. When I pick the remote, the keys come also "
     "with it.",
     COFFEE),
    ("EC5", "coffee",
     "The candles set off our smoke alarm when they're bunched up like that. Spread them "
     "out so they're at least three feet apart, with the vase still somewhere in between "
     "them.",
     COFFEE),
    ("EC6", "coffee",
     "I sit at the left end of the sofa and I'd love to be able to smell the lilies. Could "
     "the vase come down to the front, right beside the tray on its left?",
     COFFEE),
    ("EC7", "coffee",
     "My father's armchair is at the right-hand end of the coffee table. Please put the "
     "tray at that end, touching the right edge, about halfway between front and back, so "
     "he can reach his chai.",
     COFFEE),
    ("EC8", "coffee",
     "i read w my tea. tray straight in front of the magazine pile, close up to it, not "
     "out in the middle",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("ET1", "dressing",
     "The small perfume is my day perfume and I use it just after the serum. Please put the "
     "small perfume on the left side of the mirror, and the medium and large ones you can "
     "leave on the right side.",
     DRESSING),
    ("ET2", "dressing",
     "I give my hair a quick brush straight after a spray of perfume, so can the hairbrush "
     "live right in front of the perfume bottles, just below them? Ta.",
     DRESSING),
    ("ET3", "dressing",
     "im a leftie, want the watch on the LEFT of the jewelry box not the right. right next "
     "to it",
     DRESSING),
    ("ET4", "dressing",
     "I dry my hair standing at the mirror, so I'd be grateful if the space between me and "
     "the mirror could be kept empty - nothing at all on the table straight in front of "
     "it.",
     DRESSING),
    ("ET5", "dressing",
     "My jewelry box has a flat lid that's just the right height. Could the palette sit "
     "up on top of the box while I do my makeup?",
     DRESSING),
    ("ET6", "dressing",
     "I am holding the brush in my left hand only, so kindly keep the makeup brush on the "
     "left side of the palette, close to it. Lipstick may remain on the right side of it.",
     DRESSING),
    ("ET7", "dressing",
     "The arm of my chair keeps knocking the jewellery box where it sits at the front "
     "corner. Could it slide back along the left edge to about halfway, still right "
     "against that edge?",
     DRESSING),
    ("ET8", "dressing",
     "hair dryer lives on the left end now. shift all 3 skincare bottles across so theyre "
     "on the mirror's right pls",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "ED1": ("row", "knife, spoon, glass in that order going out from the plate: the glass outermost"),
    "ED2": ("beside", "napkin (under the fork) on the table left of the plate"),
    "ED3": ("central", "plate on the centre column at the diner's edge"),
    "ED4": ("row", "knife and spoon in the knife-spoon-glass row right of the plate, only the fork on the napkin"),
    "ED5": ("edge", "each plate at its diner's long edge, the two facing across the depth"),
    "ED6": ("on_top", "each fork on its napkin"),
    "ED7": ("row", "each spoon upright in its diner's knife-spoon-glass row"),
    "ED8": ("aligned", "the settings mirrored: the two glasses at opposite ends"),
    "ES1": ("edge", "mug at the right edge, further right than the mouse"),
    "ES2": ("central", "laptop in the middle, on the centre column"),
    "ES3": ("aligned", "laptop centred in front of the monitor, on one column"),
    "ES4": ("beside", "lamp back right, just in front of the monitor"),
    "ES5": ("edge", "mug at the right edge"),
    "ES6": ("beside", "mouse right next to the keyboard, the mug beyond it"),
    "ES7": ("central", "monitor at the back middle"),
    "ES8": ("aligned", "laptop packed on the column between the keyboard and the monitor, the lamp almost touching it"),
    "EC1": ("on_top", "magazines in one stack"),
    "EC2": ("on_top", "all four magazines in one stack"),
    "EC3": ("on_top", "keys and remote on the tray"),
    "EC4": ("beside", "keys just left of the remote on the tray"),
    "EC5": ("row", "candle-vase-candle in a tight row across the centre"),
    "EC6": ("central", "vase in the centre of the table"),
    "EC7": ("edge", "tray at the front edge"),
    "EC8": ("central", "tray at the front middle, on the centre column"),
    "ET1": ("row", "perfumes sorted small to large right of the mirror"),
    "ET2": ("edge", "hairbrush at the front right"),
    "ET3": ("beside", "watch beside the jewellery box on its right"),
    "ET4": ("central", "palette front middle with the lipstick and brush, straight in front of the mirror"),
    "ET5": ("aligned", "palette front middle, under the mirror"),
    "ET6": ("beside", "makeup brush right of the palette"),
    "ET7": ("edge", "jewellery box in the front left corner"),
    "ET8": ("row", "skincare in a row left of the mirror"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "ED1": ("glass", "first thing to the right of my plate", "further out past it"),
    "ED2": ("napkin", "along the edge of the table", "in front of my plate"),
    "ED3": ("whole place setting", "25 centimeters", "left of center"),
    "ED4": ("knife and spoon", "on the napkin", "all three together"),
    "ED5": ("each end of the table", "down the length"),
    "ED6": ("napkin", "outside of the fork", "never under the fork"),
    "ED7": ("spoon", "crosswise", "top of its own plate"),
    "ED8": ("both glasses", "same end", "by its own plate"),
    "ES1": ("mouse", "further out to the right"),
    "ES2": ("laptop", "left edge of the desk", "touches"),
    "ES3": ("laptop", "monitor's middle", "in front of the monitor"),
    "ES4": ("lamp", "right behind the mouse"),
    "ES5": ("mug", "left of the keyboard", "next to it"),
    "ES6": ("mug", "between the keyboard and the mouse", "same line"),
    "ES7": ("monitor arm", "screen", "flush with the edge", "right-hand end"),
    "ES8": ("laptop", "5 inches", "all the way around"),
    "EC1": ("magazines", "two by two", "in a square", "covering another"),
    "EC2": ("mags", "each side of the tray", "stay stacked"),
    "EC3": ("keys and the remote", "back right corner"),
    "EC4": ("keys", "remote", "one end of the tray", "the other end", "not so close"),
    "EC5": ("candles", "three feet apart", "vase still somewhere in between"),
    "EC6": ("vase", "beside the tray on its left"),
    "EC7": ("tray", "touching the right edge", "halfway between front and back"),
    "EC8": ("tray", "in front of the magazine pile", "close up to it"),
    "ET1": ("small perfume", "left side of the mirror", "medium and large"),
    "ET2": ("hairbrush", "in front of the perfume bottles", "just below them"),
    "ET3": ("watch", "left of the jewelry box", "right next to it"),
    "ET4": ("between me and the mirror", "kept empty", "straight in front of it"),
    "ET5": ("palette", "on top of the box"),
    "ET6": ("makeup brush", "left side of the palette", "lipstick"),
    "ET7": ("jewellery box", "left edge", "halfway"),
    "ET8": ("skincare bottles", "mirror's right"),
}
