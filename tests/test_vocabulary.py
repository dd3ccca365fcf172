"""The readers' words are data: the core list, and what a family's vocabulary adds."""

from __future__ import annotations

from setitup import api
from setitup.planning.understanding import count_people
from setitup.vocabulary import Vocabulary, active, core, using


def test_a_familys_words_are_added_to_the_core_ones_and_none_are_lost():
    extra = Vocabulary(people={"adults": ["crewmates"]}, filler={"ship": ["bridge"]})
    merged = core().merged(extra)
    assert "crewmates" in merged.people["adults"]
    assert set(core().people["adults"]) <= set(merged.people["adults"])
    assert "bridge" in merged.fillers and core().fillers <= merged.fillers


def test_a_word_a_family_adds_is_read_while_its_request_is_read_and_not_after():
    assert count_people(" dinner for 4 crewmates ").adults is None
    with using(Vocabulary(people={"adults": ["crewmates"]})):
        assert count_people(" dinner for 4 crewmates ").adults == 4
    assert count_people(" dinner for 4 crewmates ").adults is None
    assert active() is core()


def test_a_negator_is_never_a_filler_even_inside_a_correction():
    assert "no" in core().corrections[core().corrections.index("no wait")]
    assert "no" not in core().fillers and "not" not in core().fillers


def test_a_packaged_family_ships_its_vocabulary_beside_its_catalog():
    catalog = api.registry().family("dressing").catalog()
    assert catalog.vocabulary is not None
    assert "vanity" in catalog.vocabulary.fillers
    assert "vanity" not in core().fillers  # the family's word, not the core's


def test_a_filler_mistyped_is_still_a_filler_but_no_content_word_is_one():
    from setitup.vocabulary import active

    v = active()
    assert all(v.slip_of_filler(w) for w in ("tabel", "siting", "pleasee"))
    # a letter changed, a short word, or a word of a list that carries meaning: not a slip
    assert not any(v.slip_of_filler(w) for w in ("fork", "spoon", "left", "three", "diner",
                                                  "knife", "lamp"))
