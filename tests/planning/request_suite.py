"""Requests as people type them, with what each must yield: the offline planner's test suite.

Written before the parser was changed (issue 13), across the three families and the classes of
what people say: who is left-handed (the speaker, someone else, counts, denials), how many people
of which kind, where they sit, negations, explicit placements, objects the catalog lacks and
per-person items. Each request lists the parameters it must yield and, for some, geometric
checks on the arranged layout.

The scoring reads only what the planner exposes to any user: the family's case parameters
(``family.parameters``, the same the evaluation scores a case with), the plan's relations and
the plan's reported understanding. The geometric checks measure the layout directly (box
coordinates and the relation library's classifiers), independent of the planner's code.
``python -m benchmarks.understanding`` prints the share of parameters right.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


def western(n: int, start: int = 1, items=("serving_plate", "napkin", "fork", "knife", "spoon",
                                            "glass")) -> list[str]:
    return [f"{c}_{i}" for i in range(start, start + n) for c in items]


def basic(n: int) -> list[str]:
    return western(n, items=("serving_plate", "fork", "knife", "glass"))


def baby(n: int) -> list[str]:
    return [f"{c}_{i}" for i in range(1, n + 1)
            for c in ("baby_plate", "baby_spoon", "baby_cup")]


@dataclass
class Request:
    id: str
    family: str
    instruction: str
    objects: list[str]
    expect: dict[str, Any]
    geometry: list[tuple] = field(default_factory=list)


R = Request
SUITE: list[Request] = [
    # -- dining: who is left-handed ------------------------------------------------------------
    R("d-hand-1", "dining", "Dinner for two, I eat with my left hand.", western(2),
      {"people": 2, "left": 1, "left_who": "speaker"},
      # corrected after the first run: a left-handed diner's fork is on the right of the plate
      [("x_less", "serving_plate_1", "fork_1", True)]),
    R("d-hand-2", "dining", "Southpaw here - set dinner for me and my wife.", western(2),
      {"people": 2, "left": 1, "left_who": "speaker"}),
    R("d-hand-3", "dining", "Being left-handed, I'd like a proper dinner setting. Table for two.",
      western(2), {"people": 2, "left": 1, "left_who": "speaker"}),
    R("d-hand-4", "dining", "Dinner for two; my partner is left-handed.", western(2),
      {"people": 2, "left": 1, "left_who": "other"}),
    R("d-hand-5", "dining", "Table for three, the kid uses his left hand.",
      basic(2) + baby(1), {"people": 3, "children": 1, "left": 1, "left_who": "child"}),
    R("d-hand-6", "dining", "Nobody here is left-handed, dinner for two.", western(2),
      {"people": 2, "left": 0}),
    R("d-hand-7", "dining", "I'm not a lefty, but my husband is. Dinner for two.", western(2),
      {"people": 2, "left": 1, "left_who": "other"}),
    R("d-hand-8", "dining", "Two of us are left-handed; dinner for four.", western(4),
      {"people": 4, "left": 2}),
    R("d-hand-9", "dining", "Dinner for two, we're both lefties.", western(2),
      {"people": 2, "left": 2, "left_who": "all"}),
    R("d-hand-10", "dining", "Lunch for three, everyone is right-handed.", western(3),
      {"people": 3, "left": 0}),
    R("d-hand-11", "dining", "Dinner for me and my girlfriend. She's left-handed, I'm not.",
      western(2), {"people": 2, "left": 1, "left_who": "other"}),
    R("d-hand-12", "dining", "I'm a leftie, setting dinner just for myself.", western(1),
      {"people": 1, "left": 1, "left_who": "speaker"},
      [("x_less", "serving_plate_1", "fork_1", True)]),
    # -- dining: how many, of which kind ------------------------------------------------------
    R("d-count-1", "dining", "Dinner for 3 adults and 2 kids.", basic(3) + baby(2),
      {"people": 5, "children": 2}),
    R("d-count-2", "dining", "Me and my four colleagues are having lunch here.", basic(5),
      {"people": 5, "children": 0}),
    R("d-count-3", "dining", "A family of five is coming for dinner.", basic(5),
      {"people": 5}),
    R("d-count-4", "dining", "Set the table for a couple with their baby.", basic(2) + baby(1),
      {"people": 3, "children": 1}),
    R("d-count-5", "dining", "Dinner for eight, please.", basic(8), {"people": 8}),
    R("d-count-6", "dining", "We are ten for dinner tonight.", basic(10), {"people": 10},
      [("all_apart", "serving_plate", 0.5)]),
    R("d-count-7", "dining", "Christmas dinner for seven adults.", basic(7),
      {"people": 7, "children": 0}),
    R("d-count-8", "dining", "Set the table, please.", basic(3), {"people": 3}),
    R("d-count-9", "dining", "Dinner for two adults and three children.", basic(2) + baby(3),
      {"people": 5, "children": 3}),
    R("d-count-10", "dining", "Lunch for my parents, my sister and me.", basic(4),
      {"people": 4}),
    R("d-count-11", "dining", "Breakfast for nine people.", basic(9), {"people": 9},
      [("all_apart", "serving_plate", 0.5)]),
    R("d-count-12", "dining", "Dinner for my two kids and me.", basic(1) + baby(2),
      {"people": 3, "children": 2}),
    # -- dining: where people sit --------------------------------------------------------------
    R("d-seat-1", "dining", "Dinner for two, sitting across from each other.", western(2),
      {"people": 2, "seating": "across"},
      [("apart_y", "serving_plate_1", "serving_plate_2", 1.0)]),
    R("d-seat-2", "dining", "Dinner for two, we want to sit side by side.", western(2),
      {"people": 2, "seating": "side_by_side"},
      [("same_y", "serving_plate_1", "serving_plate_2", 0.3)]),
    R("d-seat-3", "dining", "Just the two of us, seated next to each other.", western(2),
      {"people": 2, "seating": "side_by_side"}),
    R("d-seat-4", "dining", "Dinner for two: my wife sits to my right.", western(2),
      {"people": 2, "seating": "side_by_side"},
      [("x_less", "serving_plate_1", "serving_plate_2", True)]),
    R("d-seat-5", "dining", "Table for two, she'll sit to my left.", western(2),
      {"people": 2, "seating": "side_by_side"},
      [("x_less", "serving_plate_2", "serving_plate_1", True)]),
    R("d-seat-6", "dining", "Dinner for two, one at each end of the table.", western(2),
      {"people": 2, "seating": "ends"},
      [("apart_x", "serving_plate_1", "serving_plate_2", 1.5)]),
    R("d-seat-7", "dining", "Dinner for four; two of us on each side of the table.", western(4),
      {"people": 4, "seating": "across"}),
    R("d-seat-8", "dining", "Dinner for two, facing each other.", western(2),
      {"people": 2, "seating": "across"},
      [("apart_y", "serving_plate_1", "serving_plate_2", 1.0)]),
    R("d-seat-9", "dining", "Dinner for three; my friend sits right next to me.", basic(3),
      {"people": 3},
      [("near", "serving_plate_1", "serving_plate_2", 1.0)]),
    # -- dining: negation -----------------------------------------------------------------------
    R("d-neg-1", "dining", "No Chinese food tonight, just a normal dinner for two.", western(2),
      {"people": 2, "style": "western"}),
    R("d-neg-2", "dining", "Dinner for two without spoons.", western(2),
      {"people": 2, "unwanted": ["spoon_1", "spoon_2"]},
      [("far", "spoon_1", "serving_plate_1", 0.7), ("far", "spoon_2", "serving_plate_1", 0.7)]),
    R("d-neg-3", "dining", "We don't need the glasses, dinner for two.", western(2),
      {"people": 2, "unwanted": ["glass_1", "glass_2"]}),
    R("d-neg-4", "dining", "Dinner for one, no napkin.", western(1),
      {"people": 1, "unwanted": ["napkin_1"]}),
    R("d-neg-5", "dining", "Not ramen, a regular dinner for one.",
      ["serving_plate_1", "fork_1", "knife_1"], {"people": 1, "style": "western"}),
    R("d-neg-6", "dining", "Dinner for two, but no one is left-handed and we don't want "
      "chopsticks.", western(2), {"people": 2, "left": 0, "style": "western"}),
    # -- dining: explicit placements -------------------------------------------------------------
    R("d-put-1", "dining", "Dinner for two; put the seasoning in the middle of the table.",
      [*basic(2), "seasoning_1"], {"people": 2, "placements": [["centered_table", "seasoning_1"]]},
      [("central", "seasoning_1", 0.2)]),
    R("d-put-2", "dining", "Dinner for one; put the glass left of the plate.", basic(1),
      {"people": 1, "placements": [["left_of", "glass_1", "serving_plate_1"]]},
      [("x_less", "glass_1", "serving_plate_1", True)]),
    R("d-put-3", "dining", "Dinner for one, place the spoon on the napkin.", western(1),
      {"people": 1, "placements": [["on_top_of", "spoon_1", "napkin_1"]]},
      [("on", "spoon_1", "napkin_1")]),
    R("d-put-4", "dining", "Dinner for two, and keep the salt out of the way.",
      [*basic(2), "salt"], {"people": 2},
      [("far", "salt", "serving_plate_1", 0.8), ("far", "salt", "serving_plate_2", 0.8)]),
    R("d-put-5", "dining", "Dinner for one, with the glass in the corner.", basic(1),
      {"people": 1}, [("corner", "glass_1")]),
    R("d-put-6", "dining", "Dinner for one; keep the seasoning within reach.",
      [*basic(1), "seasoning_1"], {"people": 1}, [("reach", "seasoning_1", 0.8)]),
    R("d-put-7", "dining", "Dinner for two, stack the shared plates.",
      [*basic(2), "medium_plate_1", "medium_plate_2", "medium_plate_3"], {"people": 2},
      [("stacked", ["medium_plate_1", "medium_plate_2", "medium_plate_3"])]),
    R("d-put-8", "dining", "Dinner for one, put the knife right of the glass.", basic(1),
      {"people": 1, "placements": [["right_of", "knife_1", "glass_1"]]},
      [("x_less", "glass_1", "knife_1", True)]),
    # -- dining: objects the catalog lacks, per-person items ------------------------------------
    R("d-new-1", "dining", "Dinner for two with a butter dish and a water jug.",
      [*basic(2), "butter_dish:0.3x0.2", "water_jug:0.2x0.2"], {"people": 2},
      [("central_y", "butter_dish", 0.5), ("central_y", "water_jug", 0.5)]),
    R("d-new-2", "dining", "Dinner for two with a salad bowl to share.",
      [*basic(2), "salad_bowl:0.4x0.4"], {"people": 2}, [("central_y", "salad_bowl", 0.5)]),
    R("d-own-1", "dining", "Dinner for three.", [*basic(3), "serving_plate_4"], {"people": 3},
      [("all_apart", "serving_plate", 0.3)]),
    R("d-own-2", "dining", "Dinner for two.", basic(2), {"people": 2},
      [("nearer", "glass_1", "serving_plate_1", "serving_plate_2"),
       ("nearer", "glass_2", "serving_plate_2", "serving_plate_1")]),
    # -- study desk ---------------------------------------------------------------------------
    R("s-1", "study", "Set up my desk for laptop work, I'm a lefty.",
      ["laptop", "mouse", "mug", "lamp"], {"left": 1, "activity": "laptop"},
      [("x_less", "mouse", "laptop", True)]),
    R("s-2", "study", "I write with my left hand; desk for homework please.",
      ["paper", "pen", "book_1", "book_2", "lamp"], {"left": 1, "activity": "notepad"},
      [("x_less", "pen", "paper", True)]),
    R("s-3", "study", "Desk for working on my computer, nobody here is left-handed.",
      ["monitor", "keyboard", "mouse", "mug"], {"left": 0, "activity": "computer"}),
    R("s-4", "study", "Being left-handed, I need a desk for computer work.",
      ["monitor", "keyboard", "mouse"], {"left": 1, "activity": "computer"},
      [("x_less", "mouse", "keyboard", True)]),
    R("s-5", "study", "Study desk for reading, no laptop today.",
      ["laptop", "book_1", "book_2", "lamp", "mug"],
      {"left": 0, "activity": "reading", "unwanted": ["laptop"]}),
    R("s-6", "study", "I don't need the lamp; set up my desk for writing.",
      ["paper", "pen", "lamp", "mug"], {"activity": "notepad", "unwanted": ["lamp"]}),
    R("s-7", "study", "Desk for laptop work; put the mug on the left of the laptop.",
      ["laptop", "mug", "mouse"], {"activity": "laptop",
                                   "placements": [["left_of", "mug", "laptop"]]},
      [("x_less", "mug", "laptop", True)]),
    R("s-8", "study", "Put the lamp in the corner, I'm working on my laptop.",
      ["laptop", "lamp", "mug"], {"activity": "laptop"}, [("corner", "lamp")]),
    R("s-9", "study", "Desk for computer work with my glasses within reach.",
      ["monitor", "keyboard", "mouse", "glasses"], {"activity": "computer"},
      [("reach", "glasses", 0.8)]),
    R("s-10", "study", "Laptop work; keep the toy out of the way.",
      ["laptop", "mouse", "toy"], {"activity": "laptop"}, [("far", "toy", "laptop", 0.8)]),
    R("s-11", "study", "I'm studying; stack the books.", ["book_1", "book_2", "book_3", "lamp",
                                                         "paper"],
      {"activity": "notepad"}, [("stacked", ["book_1", "book_2", "book_3"])]),
    R("s-12", "study", "Desk for my laptop with a pencil case and a headphone stand.",
      ["laptop", "mouse", "pencil_case:0.2x0.08", "headphone_stand:0.15x0.15"],
      {"activity": "laptop", "roles": {"pencil_case": "pen"}}),
    R("s-13", "study", "Desk for writing, my dominant hand is the left one.",
      ["paper", "pen", "mug"], {"left": 1, "activity": "notepad"}),
    R("s-14", "study", "I'm right-handed, I'll be working on the monitor.",
      ["monitor", "keyboard", "mouse", "lamp"], {"left": 0, "activity": "computer"}),
    R("s-15", "study", "A desk for reading, with the lamp behind the book.",
      ["book_1", "lamp", "mug"], {"activity": "reading"},
      [("y_less", "book_1", "lamp")]),
    R("s-16", "study", "Computer work; put the mug next to the keyboard.",
      ["monitor", "keyboard", "mouse", "mug"], {"activity": "computer"},
      [("near", "mug", "keyboard", 1.1)]),
    R("s-17", "study", "Laptop work, put the notepad in front of the laptop.",
      ["laptop", "paper", "pen"], {"activity": "laptop"}, [("y_less", "paper", "laptop")]),
    R("s-18", "study", "Desk for homework without books.",
      ["paper", "pen", "book_1", "book_2"], {"activity": "notepad",
                                             "unwanted": ["book_1", "book_2"]}),
    R("s-19", "study", "Lefty here, writing in my notebook.", ["paper", "pen", "mug"],
      {"left": 1, "activity": "notepad"}),
    R("s-20", "study", "Desk for my laptop, I am not left-handed.", ["laptop", "mouse", "mug"],
      {"left": 0, "activity": "laptop"}, [("x_less", "laptop", "mouse", True)]),
    # -- coffee table ---------------------------------------------------------------------------
    R("c-1", "coffee", "Tidy the coffee table.",
      ["vase", "candle_1", "candle_2", "tray", "keys", "remote_controller"],
      {"activity": "tidy"}, [("on", "keys", "tray")]),
    R("c-2", "coffee", "Coffee for three of us.",
      ["coffee_pot", "coffee_cup_1", "coffee_cup_2", "coffee_cup_3"],
      {"activity": "drinks", "people": 3}),
    R("c-3", "coffee", "Tea for me and my two sisters.",
      ["tea_pot", "tea_cup_1", "tea_cup_2", "tea_cup_3"], {"activity": "drinks", "people": 3}),
    R("c-4", "coffee", "No party tonight, just tidy up.",
      ["snack_bowl", "vase", "tray", "keys"], {"activity": "tidy"}),
    R("c-5", "coffee", "Set up a game of chess for two players, I'm left-handed.",
      ["board_game", "coffee_cup_1", "coffee_cup_2"],
      {"activity": "game", "people": 2, "left": 1}),
    R("c-6", "coffee", "Working on my laptop on the coffee table, lefty here.",
      ["laptop", "coffee_cup_1", "vase"], {"activity": "work", "left": 1},
      [("x_less", "coffee_cup_1", "laptop", True)]),
    R("c-7", "coffee", "I want to read a magazine, no coffee needed.",
      ["book_1", "book_2", "coffee_cup_1", "vase"],
      {"activity": "read", "unwanted": ["coffee_cup_1"]}),
    R("c-8", "coffee", "Party for six friends.",
      ["snack_bowl_1", "snack_bowl_2", "beverage_1", "beverage_2", "vase"],
      {"activity": "party", "people": 6}),
    R("c-9", "coffee", "Put the keys on the tray, then tidy up.",
      ["tray", "keys", "remote_controller", "vase"],
      {"activity": "tidy", "placements": [["on_top_of", "keys", "tray"]]},
      [("on", "keys", "tray")]),
    R("c-10", "coffee", "Tidy up and put the remote next to the vase.",
      ["vase", "remote_controller", "tray"], {"activity": "tidy"},
      [("near", "remote_controller", "vase", 0.6)]),
    R("c-11", "coffee", "Tidy the table and put the plant in the middle.",
      ["plant", "candle_1", "candle_2", "tray", "keys"],
      {"activity": "tidy", "placements": [["centered_table", "plant"]]},
      [("central", "plant", 0.2)]),
    R("c-12", "coffee", "Stack the magazines, please.", ["book_1", "book_2", "book_3", "vase"],
      {"activity": "tidy"}, [("stacked", ["book_1", "book_2", "book_3"])]),
    R("c-13", "coffee", "Coffee for two with a fruit basket to share.",
      ["coffee_pot", "coffee_cup_1", "coffee_cup_2", "fruit_basket:0.4x0.3"],
      {"activity": "drinks", "people": 2}, [("central_y", "fruit_basket", 0.6)]),
    R("c-14", "coffee", "Tea for a couple; put the teapot in the middle.",
      ["tea_pot", "tea_cup_1", "tea_cup_2"],
      {"activity": "drinks", "people": 2, "placements": [["centered_table", "tea_pot"]]},
      [("central", "tea_pot", 0.2)]),
    R("c-15", "coffee", "Movie night snacks for me and three friends.",
      ["snack_bowl_1", "beverage_1", "beverage_2", "remote_controller"],
      {"activity": "party", "people": 4}),
    R("c-16", "coffee", "I'll work on my tablet; keep the candles out of the way.",
      ["ipad", "candle_1", "candle_2", "coffee_cup_1"], {"activity": "work"},
      [("far", "candle_1", "ipad", 0.6), ("far", "candle_2", "ipad", 0.6)]),
    R("c-17", "coffee", "We don't want to play games today, just have tea for two.",
      ["board_game", "tea_pot", "tea_cup_1", "tea_cup_2"],
      {"activity": "drinks", "people": 2, "unwanted": ["board_game"]}),
    R("c-18", "coffee", "Nobody is left-handed; coffee for four.",
      ["coffee_pot", "coffee_cup_1", "coffee_cup_2", "coffee_cup_3", "coffee_cup_4"],
      {"activity": "drinks", "people": 4, "left": 0}),
    R("c-19", "coffee", "Tidy up and put the ashtray in the corner.",
      ["ashtray", "vase", "tray"], {"activity": "tidy"}, [("corner", "ashtray")]),
    R("c-20", "coffee", "Leave my glasses within reach while I read.",
      ["book_1", "glasses", "vase"], {"activity": "read"}, [("reach", "glasses", 0.8)]),
    R("c-21", "coffee", "Being left-handed, I'd like coffee and cake for one.",
      ["coffee_cup_1", "small_plate_1", "vase"],
      {"activity": "drinks", "people": 1, "left": 1},
      [("x_less", "coffee_cup_1", "small_plate_1", True)]),
    R("c-22", "coffee", "A quiet evening reading, without the remote.",
      ["book_1", "remote_controller", "vase", "tray"],
      {"activity": "read", "unwanted": ["remote_controller"]}),
]


def seasoned(n: int) -> list[str]:
    return [*basic(n), "seasoning_1"]


#: Written for issue 28, in the styles the first suite lacked: voice transcripts without
#: punctuation, typos, very short commands, run-on sentences, several wishes in one, regional
#: words, indirect wishes, handedness by contrast and per activity, wishes relative to
#: people, lists of objects, rows ordered by size, the whole table. Part of ``SUITE``.
NEW_STYLES: list[Request] = [
    # -- voice transcripts, no punctuation -----------------------------------------------------
    R("n-voice-1", "dining", "uh so its dinner for four tonight and my brother is a lefty",
      basic(4), {"people": 4, "left": 1, "left_who": "other"}),
    R("n-voice-2", "dining", "set the table for two people we want to sit next to each other",
      western(2), {"people": 2, "seating": "side_by_side"}),
    R("n-voice-3", "dining", "dinner for three no napkins please", western(3),
      {"people": 3, "unwanted": ["napkin_1", "napkin_2", "napkin_3"]}),
    R("n-voice-4", "dining", "table for one im left handed", western(1),
      {"people": 1, "left": 1, "left_who": "speaker"},
      [("x_less", "serving_plate_1", "fork_1", True)]),
    R("n-voice-5", "study", "um im left handed and i use the mouse a lot so yeah laptop work",
      ["laptop", "mouse", "mug"], {"left": 1, "activity": "laptop"},
      [("x_less", "mouse", "laptop", True)]),
    R("n-voice-6", "dining", "ok so its me my wife and our two kids tonight",
      basic(2) + baby(2), {"people": 4, "children": 2}),
    R("n-voice-7", "coffee", "can you put the remote next to the plant thanks",
      ["remote_controller", "plant", "vase", "tray"],
      {"placements": [["horizontally_aligned", "remote_controller", "plant"]]},
      [("near", "remote_controller", "plant", 0.6)]),
    R("n-voice-8", "dining", "set the table for 2 put the salt in the middle",
      seasoned(2), {"people": 2, "placements": [["centered_table", "seasoning_1"]]},
      [("central", "seasoning_1", 0.3)]),
    # -- typos -----------------------------------------------------------------------------------
    R("n-typo-1", "dining", "diner for 2, my wife is lefthanded", western(2),
      {"people": 2, "left": 1, "left_who": "other"}),
    R("n-typo-2", "dining", "dinnr for 3 ppl", basic(3), {"people": 3}),
    R("n-typo-3", "study", "set up my dsk for writting, im a lefty", ["paper", "pen", "mug"],
      {"left": 1, "activity": "notepad"}),
    R("n-typo-4", "coffee", "put teh keys on teh tray", ["tray", "keys", "vase"],
      {"placements": [["on_top_of", "keys", "tray"]]}, [("on", "keys", "tray")]),
    R("n-typo-5", "study", "homwork desk, no lamp", ["paper", "pen", "lamp", "mug"],
      {"activity": "notepad", "unwanted": ["lamp"]}),
    # -- very short commands --------------------------------------------------------------------
    R("n-short-1", "dining", "Dinner, 6.", basic(6), {"people": 6}),
    R("n-short-2", "dining", "2 ppl, side by side", western(2),
      {"people": 2, "seating": "side_by_side"}),
    R("n-short-3", "dining", "Lefty. Dinner for 1.", western(1),
      {"people": 1, "left": 1, "left_who": "speaker"}),
    R("n-short-4", "coffee", "movie night", ["snack_bowl", "beverage_1", "beverage_2", "vase"],
      {"activity": "party"}),
    R("n-short-5", "study", "reading. no laptop.", ["book_1", "laptop", "lamp"],
      {"activity": "reading", "unwanted": ["laptop"]}),
    R("n-short-6", "dining", "brunch 4 adults 1 baby", basic(4) + baby(1),
      {"people": 5, "children": 1}),
    R("n-short-7", "coffee", "keys on tray", ["tray", "keys", "vase"],
      {"placements": [["on_top_of", "keys", "tray"]]}, [("on", "keys", "tray")]),
    # -- run-on sentences, several wishes in one ------------------------------------------------
    R("n-run-1", "dining", "Dinner for four and my husband and I sit on the same side and the "
      "kids sit across from us and nobody is left handed", basic(2) + baby(2),
      {"people": 4, "children": 2, "left": 0}),
    R("n-run-2", "coffee", "so my friends are coming over for a games night and we need the "
      "board in the middle and the snacks next to it",
      ["board_game", "snack_bowl", "beverage_1", "candle_1"],
      {"activity": "game", "placements": [["centered_table", "board_game"]]},
      [("central", "board_game", 0.3)]),
    R("n-multi-1", "study", "Laptop in the middle, mouse on the right of it, lamp in the back "
      "left corner and my mug on the left.", ["laptop", "mouse", "lamp", "mug"],
      {"placements": [["centered_table", "laptop"], ["right_of", "mouse", "laptop"]]},
      [("x_less", "laptop", "mouse", True), ("corner", "lamp"), ("x_less", "mug", "laptop",
                                                                  True)]),
    R("n-multi-2", "dining", "Dinner for two, put the salt in the middle, and keep the glasses "
      "on the right.", seasoned(2), {"people": 2,
                                      "placements": [["centered_table", "seasoning_1"]]},
      [("central", "seasoning_1", 0.3)]),
    R("n-multi-3", "coffee", "Tidy up: keys on the tray, plant in the middle, candles on the "
      "left.", ["tray", "keys", "plant", "candle_1", "candle_2"],
      {"activity": "tidy", "placements": [["on_top_of", "keys", "tray"],
                                          ["centered_table", "plant"]]},
      [("on", "keys", "tray"), ("central", "plant", 0.3)]),
    # -- regional words ---------------------------------------------------------------------------
    R("n-region-1", "dining", "Supper for me and my mum, I'm a leftie.", western(2),
      {"people": 2, "left": 1, "left_who": "speaker"}),
    R("n-region-2", "dining", "Set the table for tea for the four of us.", basic(4),
      {"people": 4}),
    R("n-region-3", "dining", "Set up dinner for me and my buddy, he's a southpaw.",
      western(2), {"people": 2, "left": 1, "left_who": "other"}),
    R("n-region-4", "coffee", "Could you pop the telly remote on the tray, cheers.",
      ["tray", "remote_controller", "vase"],
      {"placements": [["on_top_of", "remote_controller", "tray"]]},
      [("on", "remote_controller", "tray")]),
    R("n-region-5", "dining", "Tea for me and the missus, we sit across from each other.",
      western(2), {"people": 2, "seating": "across"}),
    # -- handedness by contrast and per activity -------------------------------------------------
    R("n-hand-1", "dining", "My husband is left-handed, unlike me.", western(2),
      {"people": 2, "left": 1, "left_who": "other"}),
    R("n-hand-2", "dining", "Unlike my wife, I'm left-handed. Dinner for two.", western(2),
      {"people": 2, "left": 1, "left_who": "speaker"}),
    R("n-hand-3", "dining", "Dinner for two: I'm right-handed but my partner isn't.",
      western(2), {"people": 2, "left": 1, "left_who": "other"}),
    R("n-hand-4", "dining", "I write with my left hand but eat with my right; dinner for one.",
      western(1), {"people": 1, "left": 0},
      [("x_less", "fork_1", "serving_plate_1", True)]),
    R("n-hand-5", "study", "I eat with my right hand but write with my left; desk for writing.",
      ["paper", "pen", "mug"], {"left": 1, "activity": "notepad"},
      [("x_less", "pen", "paper", True)]),
    R("n-hand-6", "study", "I write with my right hand but use the mouse with my left; "
      "computer work.", ["monitor", "keyboard", "mouse", "mug"],
      {"left": 1, "activity": "computer"}, [("x_less", "mouse", "keyboard", True)]),
    R("n-hand-7", "coffee", "Coffee for me, I'm ambidextrous.", ["coffee_cup_1", "vase"],
      {"left": 0, "people": 1}),
    # -- placements relative to people --------------------------------------------------------
    R("n-person-1", "dining", "Dinner for two; the salt goes between our plates.", seasoned(2),
      {"people": 2, "placements": [["between", "seasoning_1", "serving_plate_1",
                                    "serving_plate_2"]]}),
    R("n-person-2", "dining", "Dinner for two facing each other, put the sauce between us.",
      seasoned(2), {"people": 2, "seating": "across",
                    "placements": [["between", "seasoning_1", "serving_plate_1",
                                    "serving_plate_2"]]},
      [("central_y", "seasoning_1", 0.45)]),
    R("n-person-3", "dining", "Dinner for three, keep the pepper away from the kid.",
      basic(2) + baby(1) + ["seasoning_1"],
      {"people": 3, "children": 1, "placements": [["away_from", "seasoning_1",
                                                   "baby_plate_1"]]},
      [("far", "seasoning_1", "baby_plate_1", 0.55)]),
    R("n-person-4", "coffee", "Put the snacks right in front of me.",
      ["snack_bowl", "vase", "candle_1"], {}, [("reach", "snack_bowl", 0.5)]),
    R("n-person-5", "dining", "Dinner for two; my wife sits to my right and the salt goes next "
      "to her.", seasoned(2), {"people": 2, "seating": "side_by_side"},
      [("nearer", "seasoning_1", "serving_plate_2", "serving_plate_1")]),
    R("n-person-6", "coffee", "Coffee for two on the sofa, put the cake between us.",
      ["coffee_cup_1", "coffee_cup_2", "cake_plate_1"], {"people": 2},
      [("between_x", "cake_plate_1", "coffee_cup_1", "coffee_cup_2")]),
    # -- lists of objects --------------------------------------------------------------------------
    R("n-list-1", "coffee", "Put the keys, the remote and my glasses on the tray.",
      ["tray", "keys", "remote_controller", "glasses", "vase"],
      {"placements": [["on_top_of", "keys", "tray"], ["on_top_of", "remote_controller", "tray"],
                      ["on_top_of", "glasses", "tray"]]},
      [("on", "keys", "tray"), ("on", "remote_controller", "tray")]),
    R("n-list-2", "coffee", "Phone and keys go on the tray please.",
      ["tray", "keys", "phone:0.08x0.16", "vase"],
      {"placements": [["on_top_of", "keys", "tray"], ["on_top_of", "phone", "tray"]]},
      [("on", "keys", "tray"), ("on", "phone", "tray")]),
    # -- rows ordered by size, both directions ---------------------------------------------------
    R("n-sort-1", "coffee", "Line the candles up from biggest to smallest.",
      ["candle_1:0.2x0.2", "candle_2:0.12x0.12", "candle_3:0.16x0.16", "vase"],
      {"placements": [["sorted_descending", "candle_1", "candle_3", "candle_2"]]},
      [("sorted_x", ["candle_1", "candle_3", "candle_2"])]),
    R("n-sort-2", "study", "Arrange the books by size, smallest first.",
      ["book_1:0.12x0.4", "book_2:0.2x0.4", "book_3:0.16x0.4", "lamp"],
      {"placements": [["sorted", "book_1", "book_3", "book_2"]]},
      [("sorted_x", ["book_1", "book_3", "book_2"])]),
    R("n-sort-3", "coffee", "candles in order of size please, largest on the left",
      ["candle_1:0.12x0.12", "candle_2:0.2x0.2", "candle_3:0.16x0.16", "tray"],
      {"placements": [["sorted_descending", "candle_2", "candle_3", "candle_1"]]},
      [("sorted_x", ["candle_2", "candle_3", "candle_1"])]),
    # -- regions, ends, corners, the centreline -------------------------------------------------
    R("n-region-6", "coffee", "Put the plant at one end and the vase at the other.",
      ["plant", "vase", "tray"], {}, [("end", "plant"), ("end", "vase"),
                                      ("apart_x", "plant", "vase", 1.5)]),
    R("n-region-7", "study", "Lamp in the back left corner please, laptop work.",
      ["laptop", "lamp", "mug"], {"activity": "laptop"}, [("corner", "lamp")]),
    R("n-region-8", "dining", "Dinner for one; keep the glass on the centre line of the table.",
      basic(1), {"people": 1, "placements": [["on_vertical_centreline", "glass_1"]]},
      [("centre_x", "glass_1", 0.15)]),
    # -- the whole table ---------------------------------------------------------------------------
    R("n-whole-1", "coffee", "Tidy up, but keep the middle of the table clear.",
      ["tray", "vase", "candle_1", "candle_2"], {"activity": "tidy"},
      [("clear_centre", ["tray", "vase", "candle_1", "candle_2"])]),
    R("n-whole-2", "coffee", "Keep everything away from the edges, my toddler grabs things.",
      ["tray", "vase", "candle_1"], {},
      [("clear_edges", ["tray", "vase", "candle_1"])]),
    # -- negated placements: where something does not go --------------------------------------
    R("n-neg-1", "coffee", "Don't put the remote on the tray.",
      ["tray", "remote_controller", "keys"],
      {"unwanted": [], "placements": [["not_on_top_of", "remote_controller", "tray"]]},
      [("not_on", "remote_controller", "tray")]),
    R("n-neg-2", "coffee", "Get the keys off the tray.", ["tray", "keys", "vase"],
      {"unwanted": [], "placements": [["not_on_top_of", "keys", "tray"]]},
      [("not_on", "keys", "tray")]),
    R("n-neg-3", "dining", "Dinner for one, but don't put the fork on the napkin.", western(1),
      {"people": 1, "unwanted": [], "placements": [["not_on_top_of", "fork_1", "napkin_1"]]},
      [("not_on", "fork_1", "napkin_1")]),
    R("n-neg-4", "study", "Laptop work; keep the mug away from the laptop, I spill things.",
      ["laptop", "mouse", "mug"], {"activity": "laptop",
                                   "placements": [["away_from", "mug", "laptop"]]},
      [("far", "mug", "laptop", 0.55)]),
    R("n-neg-5", "dining", "Dinner for two, no spoons but put the glasses on the right.",
      western(2), {"people": 2, "unwanted": ["spoon_1", "spoon_2"]}),
    R("n-neg-6", "coffee", "Not the candles, just the vase in the middle.",
      ["vase", "candle_1", "candle_2", "tray"],
      {"unwanted": ["candle_1", "candle_2"], "placements": [["centered_table", "vase"]]},
      [("central", "vase", 0.3)]),
    # -- together and apart -----------------------------------------------------------------------
    R("n-group-1", "coffee", "Keep the candles together.", ["candle_1", "candle_2", "vase",
                                                             "tray"], {},
      [("near", "candle_1", "candle_2", 0.5)]),
    R("n-group-2", "coffee", "Spread the candles out.", ["candle_1", "candle_2", "vase"], {},
      [("far", "candle_1", "candle_2", 0.55)]),
    # -- indirect wishes -------------------------------------------------------------------------
    R("n-indirect-1", "dining", "Lunch for me and my son, I need to help him eat.",
      basic(1) + baby(1), {"people": 2, "children": 1, "seating": "side_by_side"}),
    R("n-indirect-2", "dining", "My husband will be feeding our baby, dinner for the three of "
      "us.", basic(2) + baby(1), {"people": 3, "children": 1}),
    R("n-indirect-3", "study", "Desk for reading and keep my glasses handy.",
      ["book_1", "glasses", "lamp", "mug"], {"activity": "reading"},
      [("reach", "glasses", 0.5)]),
    R("n-indirect-4", "dining", "A romantic dinner for a couple.", western(2), {"people": 2}),
    R("n-indirect-5", "dining", "Set the table for me and my three little ones.",
      basic(1) + baby(3), {"people": 4, "children": 3}),
]
SUITE += NEW_STYLES

# -- scoring ------------------------------------------------------------------------------------

def observed(family, plan, params: dict) -> dict[str, Any]:
    """What the planner exposes, in the suite's terms."""
    out: dict[str, Any] = {}
    under = getattr(plan, "understanding", None) or {}
    if "diners" in params:  # dining
        diners = params["diners"]
        out["people"] = len(diners)
        out["children"] = sum(d["role"] == "child" for d in diners)
        lefties = [i for i, d in enumerate(diners) if d["handedness"] == "left"]
        out["left"] = len(lefties)
        speaker = under.get("speaker_index", 0)
        out["left_who"] = _who(lefties, diners, speaker)
        edges = [s["edge"] for s in params["seats"]]
        if any(e in ("left", "right") for e in edges):
            out["seating"] = "ends"
        elif len(set(edges)) == 1 and len(edges) > 1:
            out["seating"] = "side_by_side"
        elif len(edges) > 1:
            out["seating"] = "across"
        out["style"] = params.get("style")
    else:
        out["left"] = 1 if params.get("handedness") == "left" else 0
        out["activity"] = params.get("activity")
        if "participants" in params:
            out["people"] = params["participants"]
    out["unwanted"] = sorted(under.get("unwanted", []))
    out["relations"] = {str(g) for g in plan.relations}
    out["roles"] = dict(under.get("roles", {}))
    return out


def _who(lefties: list[int], diners: list[dict], speaker: int) -> str | None:
    if not lefties:
        return None
    if len(lefties) == len(diners) and len(diners) > 1:
        return "all"
    if any(diners[i]["role"] == "child" for i in lefties):
        return "child"
    return "speaker" if speaker in lefties else "other"


def score(req: Request, got: dict[str, Any]) -> list[tuple[str, bool, str]]:
    """``(parameter, right, detail)`` for each expected parameter."""
    out = []
    for key, want in req.expect.items():
        if key == "placements":
            for rel in want:
                text = f"{rel[0]}({', '.join(rel[1:])})"
                out.append((f"placement {text}", text in got["relations"], ""))
        elif key == "unwanted":
            out.append((key, got["unwanted"] == sorted(want), f"got {got['unwanted']}"))
        elif key == "roles":
            for name, role in want.items():
                out.append((f"role of {name}", got["roles"].get(name) == role,
                            f"got {got['roles'].get(name)}"))
        else:
            out.append((key, got.get(key) == want, f"got {got.get(key)!r}, want {want!r}"))
    return out


def parameter_results(suite: list[Request]) -> list[tuple[Request, str, bool, str]]:
    """``(request, parameter, right, detail)`` for every expected parameter of ``suite``."""
    from setitup import api

    reg = api.registry()
    out = []
    for req in suite:
        fam = reg.family(req.family)
        scene = api.family_objects(req.family, req.objects)
        plan = api.plan(req.family, req.instruction, scene)
        got = observed(fam, plan, fam.parameters(req.instruction, scene))
        out += [(req, name, ok, detail) for name, ok, detail in score(req, got)]
    return out


# -- geometry -----------------------------------------------------------------------------------

def _box(scene, name):
    from setitup import geometry

    o = scene.objects[scene.index()[name]]
    return geometry.extents(np.array(o.size), np.array(o.pose.as_tuple())), o


def _xy(scene, name) -> np.ndarray:
    o = scene.objects[scene.index()[name]]
    return np.array(o.pose.as_tuple()[:2])


def _named(scene, prefix: str) -> list[str]:
    return [n for n in scene.names if n == prefix or n.startswith(prefix + "_")]


def geometric(check: tuple, scene) -> tuple[bool, str]:
    """One geometric check on a posed scene (the paper's frame, x right, y away)."""
    kind, *args = check
    t = scene.table
    if kind == "x_less":  # a left of b, seen from the front (camera frame)
        a, b, _ = args
        d = _xy(scene, b)[0] - _xy(scene, a)[0]
        return d > 0, f"{b}.x - {a}.x = {d:.2f}"
    if kind == "y_less":
        a, b = args
        d = _xy(scene, b)[1] - _xy(scene, a)[1]
        return d > 0, f"{b}.y - {a}.y = {d:.2f}"
    if kind in ("apart_x", "apart_y", "same_y"):
        a, b, limit = args
        axis = 0 if kind == "apart_x" else 1
        d = abs(_xy(scene, a)[axis] - _xy(scene, b)[axis])
        ok = d <= limit if kind == "same_y" else d >= limit
        return ok, f"|d| = {d:.2f} vs {limit}"
    if kind in ("near", "far"):
        a, b, limit = args
        d = float(np.linalg.norm(_xy(scene, a) - _xy(scene, b)))
        return (d <= limit) if kind == "near" else (d >= limit), f"distance {d:.2f} vs {limit}"
    if kind == "nearer":
        a, b, c = args
        db, dc = (float(np.linalg.norm(_xy(scene, a) - _xy(scene, x))) for x in (b, c))
        return db < dc, f"to {b} {db:.2f}, to {c} {dc:.2f}"
    if kind == "central":
        a, tol = args
        d = float(np.linalg.norm(_xy(scene, a) - np.array(t.center)))
        return d <= tol, f"{d:.2f} from the centre"
    if kind == "central_y":
        a, tol = args
        d = abs(_xy(scene, a)[1] - t.depth / 2)
        return d <= tol, f"{d:.2f} from the middle row"
    if kind == "corner":
        (a,) = args
        ext, _ = _box(scene, a)
        gx = min(ext[0], t.length - ext[2])
        gy = min(ext[1], t.depth - ext[3])
        return gx <= 0.25 and gy <= 0.25, f"edge gaps {gx:.2f}, {gy:.2f}"
    if kind == "reach":  # from the user at the front edge's middle
        a, limit = args
        ext, _ = _box(scene, a)
        p = np.array([t.length / 2, 0.0])
        d = float(np.linalg.norm(np.clip(p, ext[:2], ext[2:]) - p))
        return d <= limit, f"reach {d:.2f}"
    if kind == "on":
        a, b = args
        ea, _ = _box(scene, a)
        eb, _ = _box(scene, b)
        tol = 0.02
        inside = (ea[0] >= eb[0] - tol and ea[1] >= eb[1] - tol and ea[2] <= eb[2] + tol
                  and ea[3] <= eb[3] + tol)
        return bool(inside), f"{a} {np.round(ea, 2)} in {b} {np.round(eb, 2)}"
    if kind == "stacked":
        (names,) = args
        boxes = [_box(scene, n)[0] for n in names]
        ok = all(min(a[2], b[2]) - max(a[0], b[0]) > 0 and min(a[3], b[3]) - max(a[1], b[1]) > 0
                 for i, a in enumerate(boxes) for b in boxes[i + 1:])
        return ok, "all overlap" if ok else "not one stack"
    if kind == "all_apart":
        prefix, limit = args
        names = _named(scene, prefix)
        worst = min(float(np.linalg.norm(_xy(scene, a) - _xy(scene, b)))
                    for i, a in enumerate(names) for b in names[i + 1:])
        return worst >= limit, f"closest pair {worst:.2f}"
    if kind == "between_x":  # a's centre between b's and c's along the table
        a, b, c = (_xy(scene, n)[0] for n in args)
        return min(b, c) < a < max(b, c), f"x {a:.2f} vs {b:.2f}, {c:.2f}"
    if kind == "sorted_x":  # left to right in this order
        (names,) = args
        xs = [float(_xy(scene, n)[0]) for n in names]
        return xs == sorted(xs), f"x {np.round(xs, 2)}"
    if kind == "centre_x":
        a, tol = args
        d = abs(_xy(scene, a)[0] - t.length / 2)
        return d <= tol, f"{d:.2f} off the centreline"
    if kind in ("clear_centre", "clear_edges"):
        (names,) = args
        bad = []
        for n in names:
            ext, _ = _box(scene, n)
            if kind == "clear_centre":
                inside = (ext[2] > t.length / 3 and ext[0] < 2 * t.length / 3
                          and ext[3] > t.depth / 3 and ext[1] < 2 * t.depth / 3)
            else:
                inside = min(ext[0], ext[1], t.length - ext[2], t.depth - ext[3]) < 0.1
            if inside:
                bad.append(n)
        return not bad, f"in the region: {bad}"
    if kind == "not_on":
        ok, detail = geometric(("on", *tuple(args)), scene)
        return not ok, detail
    if kind == "end":  # at one of the short ends
        (a,) = args
        ext, _ = _box(scene, a)
        gap = min(ext[0], t.length - ext[2])
        return gap <= 0.3, f"end gap {gap:.2f}"
    raise ValueError(f"unknown geometric check {kind!r}")


def resolve(req: Request, scene) -> list[tuple]:
    """Checks with object specs (``name:LxD``) turned into names."""
    out = []
    for check in req.geometry:
        out.append(tuple(a.split(":")[0] if isinstance(a, str) else a for a in check))
    return out


#: Written after the parser changes, as a check on generalisation: run once and reported as
#: it came out (``python -m benchmarks.understanding --held-out``); not used to tune rules.
HELD_OUT: list[Request] = [
    R("h-1", "dining", "My husband and I are having dinner; he eats left-handed.", western(2),
      {"people": 2, "left": 1, "left_who": "other"}),
    R("h-2", "dining", "Set places for four grown-ups and one toddler.", basic(4) + baby(1),
      {"people": 5, "children": 1}),
    R("h-3", "dining", "Dinner for my mom, my dad, my brother and me.", basic(4),
      {"people": 4}),
    R("h-4", "dining", "Just me tonight, and I'm a southpaw.", western(1),
      {"people": 1, "left": 1, "left_who": "speaker"}),
    R("h-5", "dining", "Dinner for six; none of us is left-handed.", basic(6),
      {"people": 6, "left": 0}),
    R("h-6", "dining", "A table for two where we face each other, and no glasses please.",
      western(2), {"people": 2, "seating": "across", "unwanted": ["glass_1", "glass_2"]}),
    R("h-7", "dining", "Chinese dinner for three friends.",
      [f"{c}_{i}" for i in (1, 2, 3) for c in ("small_plate", "rice_bowl", "chopsticks")],
      {"people": 3, "style": "chinese"}),
    R("h-8", "dining", "Ramen for me and my sister, side by side.",
      [f"{c}_{i}" for i in (1, 2) for c in ("ramen_bowl", "chopsticks", "spoon")],
      {"people": 2, "style": "ramen", "seating": "side_by_side"}),
    R("h-9", "dining", "Dinner for two; put the knife on the left of the plate for me.",
      ["serving_plate_1", "fork_1", "knife_1", "serving_plate_2", "fork_2", "knife_2"],
      {"people": 2, "placements": [["left_of", "knife_1", "serving_plate_1"]]}),
    R("h-10", "dining", "Lunch for five kids.", baby(5), {"people": 5, "children": 5}),
    R("h-11", "dining", "We're a party of eight for dinner.", basic(8), {"people": 8}),
    R("h-12", "dining", "Dinner for two, I don't want a napkin.", western(2),
      {"people": 2, "unwanted": ["napkin_1", "napkin_2"]}),
    R("h-13", "study", "Set up my desk; I'm going to write an essay by hand, and I'm left-handed.",
      ["paper", "pen", "lamp", "mug"], {"left": 1, "activity": "notepad"}),
    R("h-14", "study", "I'll be coding on my laptop all day.", ["laptop", "mouse", "mug"],
      {"left": 0, "activity": "laptop"}),
    R("h-15", "study", "Desk for reading my books, put the lamp on the left.",
      ["book_1", "book_2", "lamp", "mug"], {"activity": "reading"}),
    R("h-16", "study", "Computer work without the mug.", ["monitor", "keyboard", "mouse", "mug"],
      {"activity": "computer", "unwanted": ["mug"]}),
    R("h-17", "study", "My left hand is my writing hand; notepad work today.",
      ["paper", "pen", "book_1"], {"left": 1, "activity": "notepad"}),
    R("h-18", "study", "Put the glasses next to the laptop; I'm working.",
      ["laptop", "glasses", "mouse"], {"activity": "laptop"}),
    R("h-19", "coffee", "Clean up the coffee table, it's a mess.",
      ["tray", "keys", "remote_controller", "vase", "candle_1"], {"activity": "tidy"}),
    R("h-20", "coffee", "Tea time for four ladies.",
      ["tea_pot", "tea_cup_1", "tea_cup_2", "tea_cup_3", "tea_cup_4"],
      {"activity": "drinks", "people": 4}),
    R("h-21", "coffee", "A board game night with my three friends.",
      ["board_game", "snack_bowl", "beverage_1", "beverage_2"],
      {"activity": "game", "people": 4}),
    R("h-22", "coffee", "Coffee for just me, I'm left-handed.", ["coffee_cup_1", "vase"],
      {"activity": "drinks", "people": 1, "left": 1}),
    R("h-23", "coffee", "I'm going to do some work on the laptop; no candles on the table.",
      ["laptop", "candle_1", "candle_2", "vase"],
      {"activity": "work", "unwanted": ["candle_1", "candle_2"]}),
    R("h-24", "coffee", "Put the remote on the tray and stack the books.",
      ["tray", "remote_controller", "book_1", "book_2"],
      {"activity": "tidy", "placements": [["on_top_of", "remote_controller", "tray"],
                                          ["on_top_of", "book_2", "book_1"]]}),
    R("h-25", "coffee", "Reading time; keep the snacks out of my way.",
      ["book_1", "snack_bowl", "vase"], {"activity": "read"}),
]
