"""Meaning by example, where the rules run out: a clause no rule reads is compared with
labelled example clauses, and the closest one's meaning is taken above a threshold.

The examples are data (``setitup/data/meanings.json``; a family adds its own in its
``vocabulary.json`` under ``meanings``): each is a clause as people say it and what it
means, as a short phrase the rules read ("I can't reach very far" -> "keep everything
within reach"), or "" for a clause that asks for nothing (a reason, an aside: "I'm still
using it"). The comparison is the cosine of the packaged sentence encoder's embeddings
(``baselines.text``, the ``e2e`` extra). The encoder loads only when a clause needs it; a
clause below ``THRESHOLD`` stays *not understood*, and without the encoder nothing is read
by example. ``benchmarks/meanings.py`` measures how many otherwise unread clauses of the
development sets it reads right and wrong at the chosen threshold.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from functools import cache
from importlib import resources

from pydantic import BaseModel, ConfigDict, TypeAdapter

from setitup.vocabulary import Vocabulary

log = logging.getLogger(__name__)

#: The cosine similarity at or above which a clause takes an example's meaning.
THRESHOLD = 0.74


class Meaning(BaseModel):
    """A labelled example clause: what people say, and what it means to the rules."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    text: str
    means: str


@dataclass(frozen=True)
class ReadByExample:
    clause: str
    means: str
    like: str
    similarity: float


@cache
def core_meanings() -> tuple[Meaning, ...]:
    text = resources.files("setitup").joinpath("data", "meanings.json").read_text(
        encoding="utf-8")
    return tuple(TypeAdapter(list[Meaning]).validate_python(json.loads(text)))


def meanings_of(vocabulary: Vocabulary | None) -> tuple[Meaning, ...]:
    """The core examples and a family's."""
    extra = tuple(Meaning.model_validate(m) for m in (vocabulary.meanings if vocabulary
                                                       else []))
    return core_meanings() + extra


def read(clauses: list[str], examples: tuple[Meaning, ...], threshold: float | None = None,
         encoder=None) -> list[ReadByExample]:
    """Each clause whose closest example is at least ``threshold`` (``THRESHOLD``) alike,
    with its meaning; none when the encoder is not installed."""
    threshold = THRESHOLD if threshold is None else threshold
    if not clauses or not examples:
        return []
    if encoder is None:
        from setitup.baselines.text import EncoderUnavailable, default_encoder

        try:
            encoder = default_encoder()
            vectors = encoder.encode([m.text for m in examples] + list(clauses))
        except EncoderUnavailable as exc:
            log.debug("no meaning by example: %s", exc)
            return []
    else:
        vectors = encoder.encode([m.text for m in examples] + list(clauses))
    known, asked = vectors[:len(examples)], vectors[len(examples):]
    out = []
    for clause, row in zip(clauses, asked @ known.T, strict=True):
        best = int(row.argmax())
        if float(row[best]) >= threshold:
            out.append(ReadByExample(clause, examples[best].means, examples[best].text,
                                     round(float(row[best]), 3)))
    return out
