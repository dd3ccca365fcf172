"""Objects a family's catalog lacks (a butter dish, a water jug, a pencil case): the nearest
catalog entry gives them a role, so the rule program places them like their kind.

By name first: the name as a category or alias, or as a phrase of an entry's description,
then its head noun the same ways (``water_jug`` -> the shared dish, whose description lists
jugs; ``pencil_case`` -> ``pen``); the catalogs' descriptions say what else each entry
covers. Where no word matches, by sentence-embedding similarity with the packaged MiniLM
encoder when the ``e2e`` extra is installed (the name against each entry's category, aliases
and description); without it, the object keeps the role ``other`` and the family's fallback
rule places it (reported). "Shared"/"to share" next to an object's name in the request makes
it shared where the family has a shared role.
"""

from __future__ import annotations

import logging
import math
import re

from setitup.family import Catalog, CatalogEntry
from setitup.models import Scene

log = logging.getLogger(__name__)

#: Cosine similarity below which the encoder's nearest entry is not trusted.
MIN_SIMILARITY = 0.45
#: A guessed entry whose footprint is this many times larger or smaller is not trusted.
MAX_SIZE_RATIO = 4.0


def _size_ratio(entry: CatalogEntry, size) -> float:
    a, b = entry.size[0] * entry.size[1], size[0] * size[1]
    return max(a, b) / min(a, b)


def _words(name: str) -> list[str]:
    from setitup.planning.understanding import _singular

    return [_singular(w) for w in re.split(r"[_\s\-]+", re.sub(r"_\d+$", "", name.lower()))
            if w and not w.isdigit()]


def _nearest_size(entries: list[CatalogEntry], size) -> CatalogEntry:
    """Of entries a head noun names alike ('bread plate': the serving plate, the side plate,
    the baby plate), the one whose footprint is nearest the object's."""
    if size is None or len(entries) == 1:
        return entries[0]
    area = size[0] * size[1]
    return min(entries, key=lambda e: abs(math.log(e.size[0] * e.size[1] / area)))


def _by_name(name: str, catalog: Catalog, size=None) -> CatalogEntry | None:
    """The entry a name names: the whole name as a category or alias, then as a phrase of an
    entry's description ('salad bowl' in the shared dish's 'salad bowls'), then its head noun
    the same two ways (a category's or alias's last word, then a description's words)."""
    from setitup.planning.understanding import _singular

    words = _words(name)
    if not words:
        return None
    phrase = " ".join(words)
    terms: dict[str, CatalogEntry] = {}
    heads: dict[str, list[CatalogEntry]] = {}
    described: dict[str, CatalogEntry] = {}
    for e in catalog.entries:
        for term in (e.category, *e.aliases):
            terms.setdefault(term.replace("_", " "), e)
            alike = heads.setdefault(term.split("_")[-1], [])
            if e not in alike:
                alike.append(e)
    for e in catalog.entries:
        text = " ".join(_singular(w) for w in re.findall(r"[a-z]+", e.description.lower()))
        if re.search(r"\b" + re.escape(phrase) + r"\b", text):
            described.setdefault(phrase, e)
        for w in set(text.split()):
            described.setdefault(w, e)
    for table, key in ((terms, phrase), (described, phrase)):
        if key in table:
            return table[key]
    for w in reversed(words):  # the head noun first
        if len(w) <= 2:
            continue
        if w in heads:
            return _nearest_size(heads[w], size) if size is not None else (
                terms.get(w) or heads[w][0])
        if w in terms:
            return terms[w]
        if w in described:
            return described[w]
    return None


def _by_embedding(name: str, catalog: Catalog) -> tuple[CatalogEntry | None, float]:
    from setitup.baselines.text import EncoderUnavailable, default_encoder

    try:
        encoder = default_encoder()
        texts = [" ".join(_words(name))]
        entries = list(catalog.entries)
        texts += [f"{e.category.replace('_', ' ')} "
                  f"{' '.join(a.replace('_', ' ') for a in e.aliases)} {e.description}"
                  for e in entries]
        vecs = encoder.encode(texts)
    except EncoderUnavailable as exc:  # the extra is not installed, or its model won't load
        log.debug("unknown object %r matched without the sentence encoder: %s", name, exc)
        return None, 0.0
    sims = vecs[1:] @ vecs[0]
    best = int(sims.argmax())
    return entries[best], float(sims[best])


def resolve_unknown(scene: Scene, catalog: Catalog, instruction: str = ""
                    ) -> tuple[Catalog, dict[str, str], list[str], list[str]]:
    """A catalog extended with an entry for each scene object it lacks, the role given to
    each, what was done by name (notes) and what was guessed or left to the fallback
    (warnings)."""
    extra, roles, said, unsure = [], {}, [], []
    text = instruction.lower()
    shared_role = next((e.role for e in catalog.entries if e.role.startswith("shared")), None)
    for obj in scene.objects:
        if catalog.find(obj.name) is not None or catalog.find(obj.category) is not None:
            continue
        entry, how, guessed = _by_name(obj.name, catalog, obj.size), "its name", False
        if entry is None:
            entry, sim = _by_embedding(obj.name, catalog)
            how, guessed = f"name similarity {sim:.2f} (MiniLM)", True
            if entry is not None and (sim < MIN_SIMILARITY or _size_ratio(entry, obj.size)
                                      > MAX_SIZE_RATIO):
                entry = None  # a soup pot is not a spoon, however alike the words
        spoken = " ".join(_words(obj.name))
        to_share = shared_role and re.search(
            re.escape(spoken) + r"s?\b[^.;,]{0,20}\b(?:to share|shared|for (?:everyone|all|"
            r"the table))|\bshared\s+" + re.escape(spoken), text)
        if to_share:
            base = next(e for e in catalog.entries if e.role == shared_role)
            entry, how, guessed = base, "'to share' in the request", False
        if entry is None:
            unsure.append(f"{obj.name}: no catalog entry resembles it; placed by the family's "
                          "fallback rule")
            continue
        roles[obj.name] = entry.role
        (unsure if guessed else said).append(
            f"{obj.name} is not in the catalog: placed as {entry.role} like {entry.category} "
            f"(by {how})")
        extra.append(entry.model_copy(update={"category": obj.category, "aliases": [],
                                              "size": obj.size}))
    if not extra:
        return catalog, roles, said, unsure
    return Catalog(entries=[*catalog.entries, *extra]), roles, said, unsure
