import pytest

from setitup.planning.instruction import count_people, left_handed_count, side_by_side


@pytest.mark.parametrize("text, n", [
    ("Could you please arrange a dining table for two people?", 2),
    ("Set the table for 4", 4),
    ("We have three guests coming for dinner", 3),
    ("A dinner table for six, please", 6),
    ("dinner for 5 adults", 5),
    ("Me and my partner are having dinner", 2),
    ("Please prepare a table for one, set up for dining on ramen.", 1),
    ("a romantic dinner for a couple", 2),
    ("a parent and a child", 2),
    ("Lay the table", None),
])
def test_count_people_reads_digits_and_number_words(text, n):
    assert count_people(text) == n


@pytest.mark.parametrize("text, n", [
    ("Dinner for two, one of us is left-handed", 1),
    ("I'm left handed", 1),
    ("my friend is a lefty", 1),
    ("both of us are left-handed", 99),
    ("two of us are left-handed", 2),
    ("dinner for two", 0),
])
def test_left_handed_count(text, n):
    assert left_handed_count(text) == n


@pytest.mark.parametrize("text, expected", [
    ("We would like to sit side by side", True),
    ("we'll sit next to each other", True),
    ("seat us on the same side", True),
    ("dinner for two facing each other", False),
])
def test_side_by_side(text, expected):
    assert side_by_side(text) is expected
