"""Objects a family's catalog lacks (a butter dish, a water jug, a pencil case): the nearest
catalog entry gives them a role, so the rule program places them like their kind.

By name first: a word of the object's name that is a category or an alias (``pencil_case`` ->
``pen`` through the alias ``pencil``; the last word, the head noun, counts most). Where no word
matches, by sentence-embedding similarity with the packaged MiniLM encoder when the ``e2e``
extra is installed (the name against each entry's category, aliases and description); without
it, the object keeps the role ``other`` and the family's fallback rule places it (reported).
"Shared"/"to share" next to an object's name in the request makes it shared where the family
has a shared role.
"""

from __future__ import annotations

import re

from setitup.family import Catalog, CatalogEntry
from setitup.models import Scene

#: Cosine similarity below which the encoder's nearest entry is not trusted.
MIN_SIMILARITY = 0.35


def _words(name: str) -> list[str]:
    from setitup.planning.understanding import _singular

    return [_singular(w) for w in re.split(r"[_\s\-]+", re.sub(r"_\d+$", "", name.lower()))
            if w and not w.isdigit()]


def _by_name(name: str, catalog: Catalog) -> CatalogEntry | None:
    words = _words(name)
    if not words:
        return None
    vocab: dict[str, CatalogEntry] = {}
    for e in catalog.entries:
        for term in (e.category, *e.aliases):
            parts = term.split("_")
            vocab.setdefault(term.replace("_", " "), e)
            vocab.setdefault(parts[-1], e)
    for w in reversed(words):  # the head noun first
        if w in vocab:
            return vocab[w]
    return None


def _by_embedding(name: str, catalog: Catalog) -> tuple[CatalogEntry | None, float]:
    try:
        from setitup.baselines.text import default_encoder

        encoder = default_encoder()
        texts = [" ".join(_words(name))]
        entries = list(catalog.entries)
        texts += [f"{e.category.replace('_', ' ')} "
                  f"{' '.join(a.replace('_', ' ') for a in e.aliases)} {e.description}"
                  for e in entries]
        vecs = encoder.encode(texts)
    except Exception:  # the extra is not installed, or the encoder does not load
        return None, 0.0
    sims = vecs[1:] @ vecs[0]
    best = int(sims.argmax())
    return entries[best], float(sims[best])


def resolve_unknown(scene: Scene, catalog: Catalog, instruction: str = ""
                    ) -> tuple[Catalog, dict[str, str], list[str]]:
    """A catalog extended with an entry for each scene object it lacks, the role given to
    each, and what was done (for the plan's warnings)."""
    extra, roles, said = [], {}, []
    text = instruction.lower()
    shared_role = next((e.role for e in catalog.entries if e.role.startswith("shared")), None)
    for obj in scene.objects:
        if catalog.find(obj.name) is not None or catalog.find(obj.category) is not None:
            continue
        entry, how = _by_name(obj.name, catalog), "its name"
        if entry is None:
            entry, sim = _by_embedding(obj.name, catalog)
            how = f"name similarity {sim:.2f} (MiniLM)"
            if entry is not None and sim < MIN_SIMILARITY:
                entry = None
        spoken = " ".join(_words(obj.name))
        to_share = shared_role and re.search(
            re.escape(spoken) + r"s?\b[^.;,]{0,20}\b(?:to share|shared|for (?:everyone|all|"
            r"the table))|\bshared\s+" + re.escape(spoken), text)
        if to_share:
            base = next(e for e in catalog.entries if e.role == shared_role)
            entry, how = base, "'to share' in the request"
        if entry is None:
            said.append(f"{obj.name}: no catalog entry resembles it; placed by the family's "
                        "fallback rule")
            continue
        roles[obj.name] = entry.role
        said.append(f"{obj.name} is not in the catalog: placed as {entry.role} like "
                    f"{entry.category} (by {how})")
        extra.append(entry.model_copy(update={"category": obj.category, "aliases": [],
                                              "size": obj.size}))
    if not extra:
        return catalog, roles, said
    return Catalog(entries=[*catalog.entries, *extra]), roles, said
