"""The request reader's pieces on the phrases the first rule planners were written for (the
request suite in ``request_suite.py`` covers the rest)."""

import pytest

from setitup.planning.understanding import (
    count_people,
    negated_spans,
    normalise,
    read_handedness,
    read_seating,
)


@pytest.mark.parametrize("text, n", [
    ("Could you please arrange a dining table for two people?", 2),
    ("Set the table for 4", 4),
    ("We have three guests coming for dinner", 3),
    ("A dinner table for six, please", 6),
    ("dinner for 5 adults", 5),
    ("Me and my partner are having dinner", 2),
    ("Please prepare a table for one, set up for dining on ramen.", 1),
    ("a romantic dinner for a couple", 2),
    ("a table for a parent and a child", 2),
    ("Lay the table", None),
])
def test_count_people_reads_digits_and_number_words(text, n):
    assert count_people(normalise(text)).total == n


@pytest.mark.parametrize("text, speaker, others, count, everyone", [
    ("Dinner for two, one of us is left-handed", None, 0, 1, False),
    ("I'm left handed", True, 0, None, False),
    ("my friend is a lefty", None, 1, None, False),
    ("both of us are left-handed", None, 0, None, True),
    ("two of us are left-handed", None, 0, 2, False),
    ("dinner for two", None, 0, None, False),
])
def test_who_is_left_handed(text, speaker, others, count, everyone):
    t = normalise(text)
    h = read_handedness(t, negated_spans(t))
    assert (h.speaker, h.others, h.count, h.all) == (speaker, others, count, everyone)


@pytest.mark.parametrize("text, expected", [
    ("We would like to sit side by side", "side_by_side"),
    ("we'll sit next to each other", "side_by_side"),
    ("seat us on the same side", "side_by_side"),
    ("dinner for two facing each other", "across"),
])
def test_seating(text, expected):
    assert read_seating(normalise(text))[0] == expected


def test_a_contraction_typed_without_its_apostrophe_is_read_and_were_stays_a_word():
    assert normalise("theyre here and youre left handed, dont ask").split() == [
        "they're", "here", "and", "you're", "left-handed,", "don't", "ask"]
    assert " they were " in normalise("my eyes aren't what they were")
