"""heldout10: a tenth held-out set of 32 requests, each ONE plain wish against the family's
default layout (8 a family: FD dining, FS study, FC coffee, FT dressing), on each family's
default objects exactly as ../family_defaults.py names them (dining: FD1-FD4 one diner's
objects, FD5-FD8 two diners'). Written by an outside helper session kept away from the
planner, before any planner change made for it; see README.md.

R: (id, family, instruction, objects); TIES: id -> (tie kind, the default tie the wish
fights); WARN_ABOUT: id -> the words (lower case, verbatim from the instruction) a warning
about the judged part would quote. The checks (and the words -> geometry definitions) are
in checks.py."""

from family_defaults import COFFEE, DINING_ONE, DINING_TWO, DRESSING, FAMILIES, STUDY, TIE_KINDS  # noqa: F401  (the set's public names)

R = [
    # --- dining: one diner -------------------------------------------------
    ("FD1", "dining",
     "can u leave a gap of like 15cm between the spoon n the glass? the wine bottle goes "
     "in there so i dont have to reach over evrything",
     DINING_ONE),
    ("FD2", "dining",
     "It's just a main course tonight, no soup, so I shan't be needing the spoon. Rather "
     "than have it cluttering my place, could it be laid over on the far side of the "
     "table, well away from me?",
     DINING_ONE),
    ("FD3", "dining",
     "At my home the napkin always lies just above the plate, on the side far from me, not "
     "next to it. Please make it like this, and the fork can stay alone on the table at "
     "the left of plate.",
     DINING_ONE),
    ("FD4", "dining",
     "I waited tables at a hotel for years and I can't unsee it: could you line the knife, "
     "fork and spoon up so their top ends are even with the top of the plate's rim? Right "
     "now they poke out past it.",
     DINING_ONE),
    # --- dining: two diners ------------------------------------------------
    ("FD5", "dining",
     "My cousin eats with her hands only, she will not use the fork. Kindly keep her fork "
     "aside at the left end of the table, not on her napkin. My own fork you can leave as "
     "usual.",
     DINING_TWO),
    ("FD6", "dining",
     "Mate's running late tonight, so just leave her knife, fork and spoon sitting on her "
     "plate for now and she'll sort them out when she rocks up. Mine laid out normal, ta.",
     DINING_TWO),
    ("FD7", "dining",
     "We're doing tapas tonight and we'll both pick from one plate, so could the second "
     "serving plate sit smack in the centre, halfway between the two of us, instead of "
     "over at the far side?",
     DINING_TWO),
    ("FD8", "dining",
     "having coffee after at the sideboard end, thats the right end. both spoons together "
     "over there next to each other pls, near the sugar",
     DINING_TWO),
    # --- study -------------------------------------------------------------
    ("FS1", "study",
     "I've got one of those mug warmer pads stuck down in the front right corner of my "
     "desk. Could the mug go right into that corner, pushed up against both edges, so it "
     "sits on the warmer?",
     STUDY),
    ("FS2", "study",
     "Would it be possible to bring the lamp down level with the laptop, standing just to "
     "its right? I do most of my reading on the laptop and at the moment the lamp's up "
     "behind it, lighting the wrong thing.",
     STUDY),
    ("FS3", "study",
     "cat sleeps on the front left of my desk, she needs a patch about 50cm x 50cm right "
     "in that corner w nothing on it. shuffle stuff over pls",
     STUDY),
    ("FS4", "study",
     "My laptop is the flip kind, I fold it flat like a tablet and read long documents in "
     "portrait. Please turn it so the long side goes from the front to the back of desk.",
     STUDY),
    ("FS5", "study",
     "reckon the keyboard could come right to the front edge of the desk? i rest me "
     "forearms on the chair arms, not the desk, so it's gotta sit right at the lip",
     STUDY),
    ("FS6", "study",
     "There's a cable grommet, a hole about 8 cm across, in the dead centre of the desk, "
     "and I feed my cables up through it. Please don't put anything over the centre of "
     "the desk, so the hole stays open.",
     STUDY),
    ("FS7", "study",
     "My dock cable is short and comes in from the right, so could the laptop slide over "
     "until its right side lines up with the right end of the keyboard? Like, edges flush, "
     "one straight above the other.",
     STUDY),
    ("FS8", "study",
     "Under the right side of my desk the PC tower and dustbin are kept, so my chair sits "
     "roughly one foot left of the middle. Kindly shift the monitor, laptop and keyboard "
     "to the left by that much, keeping them one behind the other.",
     STUDY),
    # --- coffee ------------------------------------------------------------
    ("FC1", "coffee",
     "I'm a bit paranoid about fire because the magazines are all paper. Would you mind "
     "keeping both candles at least 30 cm clear of the magazine pile?",
     COFFEE),
    ("FC2", "coffee",
     "Half those magazines belong to the library and I keep forgetting to take them back. "
     "If my keys sat just this side of the magazine stack, off the tray, I'd spot them "
     "every time I head out. Could you do that?",
     COFFEE),
    ("FC3", "coffee",
     "dog chews anything on the tray lol. hide the remote behind the vase, right up "
     "against it, he cant reach back there",
     COFFEE),
    ("FC4", "coffee",
     "I take the remote many more times than the keys. On the tray please put the remote "
     "in front, near to me, and the keys behind it. Both stay on the tray.",
     COFFEE),
    ("FC5", "coffee",
     "I put me feet up on the right half of the coffee table every arvo, so can you keep "
     "that whole half clear and fit everything onto the left half?",
     COFFEE),
    ("FC6", "coffee",
     "The back left corner is where our cat jumps up, and the magazines keep sliding off "
     "onto the floor. Could you move the pile along the back so it sits right behind the "
     "vase instead, still stacked?",
     COFFEE),
    ("FC7", "coffee",
     "When I bring my tea through, the cup goes on the left-hand part of the tray. So "
     "could both the keys and the remote sit over on the tray's right-hand side, and the "
     "left part stay empty?",
     COFFEE),
    ("FC8", "coffee",
     "Every time I reach for my coffee on the tray, my sleeve catches the flowers and the "
     "vase wobbles. Could the vase sit a good 40 cm away from the tray, please?",
     COFFEE),
    # --- dressing ----------------------------------------------------------
    ("FT1", "dressing",
     "the hairbrush keeps gettin knocked off the front corner. can it go halfway back "
     "along the right hand edge instead, lying flat against that edge",
     DRESSING),
    ("FT2", "dressing",
     "The middle-sized perfume bottle is actually my husband's aftershave, and I'd rather "
     "it wasn't mixed in with mine. Could it go off to the left end of the table, leaving "
     "my small and large ones on the mirror's right?",
     DRESSING),
    ("FT3", "dressing",
     "I always forget my lipstick when I rush out. If it sat on the lid of the jewellery "
     "box, where I grab my earrings from, I'd never leave without it.",
     DRESSING),
    ("FT4", "dressing",
     "I leave my face mask on for exactly fifteen minutes, so I'd like my watch right in "
     "front of me at the middle of the front edge, where I can see it.",
     DRESSING),
    ("FT5", "dressing",
     "The drawer of my jewellery box pulls out from its narrow end. Please turn the box so "
     "that narrow end faces me, keeping it in the front left corner.",
     DRESSING),
    ("FT6", "dressing",
     "that serum bottle is tiny n gets lost behind the others. pop it right in front of "
     "the cleanser, nearer me, so i can actually see it",
     DRESSING),
    ("FT7", "dressing",
     "I do my eyes leaning in close to the mirror, so it would be lovely to have the palette "
     "brought right up to the mirror, snug against its front, rather than way out at the front of the "
     "table.",
     DRESSING),
    ("FT8", "dressing",
     "My watch sits on a little charging stand and the cable comes up just behind the "
     "jewellery box. Could the watch go straight behind the box, close to it?",
     DRESSING),
]

#: The default tie each wish fights (kind from TIE_KINDS, and which tie).
TIES = {
    "FD1": ("row", "knife, spoon, glass packed in a tight row right of the plate"),
    "FD2": ("row", "spoon in the knife-spoon-glass row at the diner's place"),
    "FD3": ("beside", "napkin (under the fork) on the table left of the plate"),
    "FD4": ("aligned", "cutlery laid upright beside the plate, their ends not squared to its rim"),
    "FD5": ("on_top", "each fork on its diner's napkin"),
    "FD6": ("on_top", "the guest's fork on her napkin, knife and spoon in her row"),
    "FD7": ("edge", "each plate at its diner's long edge"),
    "FD8": ("row", "each spoon in its diner's knife-spoon-glass row"),
    "FS1": ("edge", "mug at the right edge, halfway up the desk"),
    "FS2": ("beside", "lamp back right, just in front of the monitor"),
    "FS3": ("central", "keyboard at the front middle, its left end reaching into the front left"),
    "FS4": ("aligned", "laptop square to the monitor and keyboard, long side across"),
    "FS5": ("edge", "keyboard at the front, set a little back from the edge"),
    "FS6": ("central", "laptop in the middle of the desk, over its centre"),
    "FS7": ("aligned", "laptop centred on the monitor-keyboard column"),
    "FS8": ("central", "monitor, laptop and keyboard on the centre column"),
    "FC1": ("row", "candle-vase-candle row next to the magazine pile"),
    "FC2": ("on_top", "keys on the tray"),
    "FC3": ("on_top", "remote on the tray"),
    "FC4": ("beside", "keys just left of the remote on the tray"),
    "FC5": ("central", "tray, vase and candles on the centre of the table"),
    "FC6": ("edge", "magazines stacked in the back left corner"),
    "FC7": ("beside", "keys left of the remote, over the tray's middle"),
    "FC8": ("central", "vase in the centre, just behind the tray"),
    "FT1": ("edge", "hairbrush at the front right"),
    "FT2": ("row", "perfumes sorted small to large right of the mirror"),
    "FT3": ("beside", "lipstick right of the palette"),
    "FT4": ("beside", "watch beside the jewellery box, at the front left"),
    "FT5": ("aligned", "jewellery box squared lengthwise along the front edge"),
    "FT6": ("row", "skincare in a row left of the mirror"),
    "FT7": ("central", "palette at the front middle"),
    "FT8": ("beside", "watch beside the jewellery box on its right"),
}

#: Words a warning about the judged part of the wish would quote (lower case, verbatim).
WARN_ABOUT = {
    "FD1": ("gap", "15cm", "between the spoon n the glass"),
    "FD2": ("spoon", "far side of the table", "away from me"),
    "FD3": ("napkin", "above the plate", "fork"),
    "FD4": ("knife", "top ends", "top of the plate"),
    "FD5": ("her fork", "left end of the table", "not on her napkin"),
    "FD6": ("her knife, fork and spoon", "on her plate"),
    "FD7": ("second serving plate", "smack in the centre", "between the two of us"),
    "FD8": ("both spoons", "right end", "next to each other"),
    "FS1": ("mug", "front right corner", "both edges"),
    "FS2": ("lamp", "level with the laptop", "just to its right"),
    "FS3": ("front left", "50cm x 50cm", "nothing on it"),
    "FS4": ("laptop", "long side", "front to the back"),
    "FS5": ("keyboard", "front edge", "right at the lip"),
    "FS6": ("hole", "dead centre of the desk", "anything over"),
    "FS7": ("laptop", "right side lines up", "right end of the keyboard"),
    "FS8": ("monitor, laptop and keyboard", "one foot left of the middle", "one behind the other"),
    "FC1": ("candles", "30 cm", "magazine pile"),
    "FC2": ("keys", "this side of the magazine stack", "off the tray"),
    "FC3": ("remote", "behind the vase", "right up against it"),
    "FC4": ("remote in front", "keys behind it", "on the tray"),
    "FC5": ("right half", "left half", "whole half clear"),
    "FC6": ("pile", "behind the vase", "still stacked"),
    "FC7": ("keys and the remote", "right-hand side", "left part stay empty"),
    "FC8": ("vase", "40 cm", "away from the tray"),
    "FT1": ("hairbrush", "halfway back", "right hand edge"),
    "FT2": ("middle-sized perfume", "left end", "small and large"),
    "FT3": ("lipstick", "lid of the jewellery box"),
    "FT4": ("watch", "middle of the front edge", "right in front of me"),
    "FT5": ("jewellery box", "narrow end faces me", "front left corner"),
    "FT6": ("serum", "in front of the cleanser"),
    "FT7": ("palette", "up to the mirror", "snug against its front"),
    "FT8": ("watch", "behind the box", "close to it"),
}
