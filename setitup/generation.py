"""Generator helpers every relation plugin needs: table frames, named box quantities, realistic
object sizes, and the propose-and-reject loop behind ``Relation.generate``.

Public through ``setitup.plugin``. Thresholds are a plugin's own business, but the built-in
relations state theirs for the SetItUp authors' 3 x 2 table; ``Frame`` gives the scale factors
that carry a threshold to another table (x with ``length / 3``, y with ``depth / 2``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from setitup import geometry
from setitup.hinges import tightened
from setitup.models import Arity, RelationInfo, RelationParameter, Table
from setitup.relation import GenerationStats, Relation, RelationBatch

#: The table the SetItUp authors' thresholds are stated for.
REFERENCE_LENGTH, REFERENCE_DEPTH = 3.0, 2.0

#: Largest number of objects a variable-arity generator draws by default (the paper's cap).
MAX_GENERATED_OBJECTS = 16


@dataclass(frozen=True)
class Frame:
    """Table size and threshold scales for one batch."""

    length: float
    depth: float

    @classmethod
    def of(cls, table: Table) -> Frame:
        return cls(table.length, table.depth)

    @property
    def sx(self) -> float:
        return self.length / REFERENCE_LENGTH

    @property
    def sy(self) -> float:
        return self.depth / REFERENCE_DEPTH


def boxes(sizes: np.ndarray, poses: np.ndarray) -> dict[str, np.ndarray]:
    """Named per-object quantities of a ``(B, K, ...)`` batch: extents, centroids, angle."""
    poses = np.asarray(poses, float)
    xmin, ymin, xmax, ymax = geometry.bounds(sizes, poses)
    return {"xmin": xmin, "ymin": ymin, "xmax": xmax, "ymax": ymax,
            "cx": poses[..., 0], "cy": poses[..., 1], "theta": poses[..., 2]}


def scaled_distance(dx: np.ndarray, dy: np.ndarray, frame: Frame) -> np.ndarray:
    """Centroid distance in reference-table units (x and y scaled separately)."""
    return np.hypot(dx / frame.sx, dy / frame.sy)


def angle_gap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(geometry.wrap_angle(a - b))


@cache
def size_catalog() -> dict[str, list[list[float]]]:
    text = resources.files("setitup").joinpath("data/object_sizes.json").read_text()
    return json.loads(text)["sizes"]


def sample_sizes(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    """Realistic household-object sizes, jittered by up to 20% along each side."""
    variants = [tuple(v) for vs in size_catalog().values() for v in vs]
    table = np.array(variants)
    picks = table[rng.integers(0, len(table), size=shape)]
    return picks * rng.uniform(0.8, 1.2, size=(*shape, 2))


def sample_thetas(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    """Mostly axis-aligned (as tidy layouts are), some quarter turns, some arbitrary."""
    u = rng.uniform(size=shape)
    quarter = rng.choice([-np.pi / 2, np.pi / 2], size=shape)
    free = rng.uniform(-np.pi, np.pi, size=shape)
    return np.where(u < 0.8, 0.0, np.where(u < 0.9, quarter, free))


def uniform_between(rng: np.random.Generator, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Uniform draws in ``[low, high]``; NaN where the interval is empty (rejected later)."""
    low, high = np.broadcast_arrays(np.asarray(low, float), np.asarray(high, float))
    out = low + rng.uniform(size=low.shape) * (high - low)
    return np.where(high >= low, out, np.nan)


class GeneratedRelation(Relation):
    """A relation whose examples come from a proposal rule: subclasses give ``info``,
    ``violation`` and ``propose``.

    ``propose`` builds poses that should satisfy the relation; ``generate`` keeps the proposals
    that lie on the table, collide with nothing (``overlapping`` pairs excepted) and satisfy the
    relation's own rule (``classify``). The last filter is why a broad proposal ("both objects
    anywhere") with a rule that keeps some of them is a valid generator: without it the
    denoiser learns the proposal, not the relation (an author's ``far_apart`` drawn uniformly
    trained to 13 % single-relation success). ``RelationBatch.stats`` counts each filter, and
    training reports the shares: a proposal the rule mostly rejects is slow and suspect.
    """

    max_generated_objects: int = MAX_GENERATED_OBJECTS

    #: Examples are kept only where the rule holds with this much to spare (every ``relu``
    #: threshold tightened by it; relations with ``margins`` only). For a broad relation whose
    #: positive set is most of the table ("away from", "not on", "out of the middle") the
    #: denoiser's density leaks a little way into the excluded region; trained on examples a
    #: margin inside, the leak lands in the margin, where the rule still holds.
    generation_margin: float = 0.0

    def propose(
        self, rng: np.random.Generator, sizes: np.ndarray, frame: Frame
    ) -> tuple[np.ndarray, np.ndarray]:
        """Return ``(sizes, poses)`` for ``(m, K, 2)`` drawn sizes; sizes may be adjusted."""
        raise NotImplementedError

    def _counts(self, rng: np.random.Generator, n: int, num_objects: int | None) -> np.ndarray:
        arity: Arity = self.info.arity
        if num_objects is not None:
            if not arity.accepts(num_objects):
                raise ValueError(f"{self.name} takes {arity} objects, not {num_objects}")
            return np.full(n, num_objects)
        if arity.is_fixed:
            return np.full(n, arity.min)
        high = min(self.max_generated_objects, arity.max or self.max_generated_objects)
        return self._draw_counts(rng, n, arity.min, high)

    def _draw_counts(self, rng: np.random.Generator, n: int, low: int, high: int) -> np.ndarray:
        return rng.integers(low, high + 1, size=n)

    def generate(
        self,
        n: int,
        seed: int | np.random.Generator = 0,
        table: Table | None = None,
        num_objects: int | None = None,
    ) -> RelationBatch:
        rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
        table = table or Table()
        counts = self._counts(rng, n, num_objects)
        width = int(counts.max()) if n else self.info.arity.min
        sizes = np.ones((n, width, 2))
        poses = np.zeros((n, width, 3))
        mask = np.zeros((n, width), dtype=bool)
        stats = GenerationStats()
        for k in np.unique(counts):
            rows = np.flatnonzero(counts == k)
            s, p, drawn = self._accepted(rng, len(rows), int(k), table)
            sizes[rows, :k], poses[rows, :k], mask[rows, :k] = s, p, True
            stats = stats.add(drawn)
        return RelationBatch(sizes, poses, mask, table, stats)

    def _accepted(
        self, rng: np.random.Generator, m: int, k: int, table: Table
    ) -> tuple[np.ndarray, np.ndarray, GenerationStats]:
        frame = Frame.of(table)
        got_s, got_p, have = [], [], 0
        proposed = feasible = 0
        allowed = np.zeros((k, k), dtype=bool)
        for a, b in self.overlapping:
            allowed[a, b] = allowed[b, a] = True
        for _ in range(500):
            batch = max(64, 2 * (m - have))
            s, p = self.propose(rng, sample_sizes(rng, (batch, k)), frame)
            ok = np.all(np.isfinite(p), axis=(1, 2)) & np.all(np.isfinite(s), axis=(1, 2))
            p = np.where(np.isfinite(p), p, 0.0)
            ok &= geometry.inside_table(s, p, frame.length, frame.depth).all(1)
            if k > 1:
                hits = geometry.pairwise_overlaps(s, p) & ~allowed
                ok &= ~hits.any(axis=(1, 2))
            proposed, feasible = proposed + len(ok), feasible + int(ok.sum())
            if ok.any():
                rows = np.flatnonzero(ok)
                with tightened(self.generation_margin if self.margins else 0.0):
                    ok[rows] = self.classify(s[rows], p[rows], table)
            got_s.append(s[ok])
            got_p.append(p[ok])
            have += int(ok.sum())
            if have >= m:
                stats = GenerationStats(proposed, feasible, have)
                return np.concatenate(got_s)[:m], np.concatenate(got_p)[:m], stats
        raise RuntimeError(
            f"{self.name}: the generator accepted only {have} of {m} examples with {k} objects "
            f"({feasible} of {proposed} proposals were on the table without collisions, and "
            f"the rule accepted {have} of those)"
        )


def info(
    name: str,
    arity: Arity,
    description: str,
    rule: str,
    thresholds: dict[str, float] | None = None,
    symmetric: bool = False,
    argument_names: list[str] | None = None,
    kind: str = "region",
    selective: bool = False,
    parameter: RelationParameter | None = None,
    contrary: list[str] | None = None,
) -> RelationInfo:
    """A relation type's metadata; ``kind`` (aesthetic, region, functional) and ``selective``
    tell the planners how it gives way and how the plan checker orders its search;
    ``parameter``, the measured value it may take (``away_from(cup, laptop, 0.4)``);
    ``contrary``, the relation types meaning its opposite on the same objects."""
    return RelationInfo(
        name=name,
        arity=arity,
        description=description,
        rule=rule,
        thresholds=thresholds or {},
        symmetric=symmetric,
        argument_names=argument_names or [],
        kind=kind,
        selective=selective,
        parameter=parameter,
        contrary=contrary or [],
    )


def as_batch(sizes: np.ndarray, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    sizes, poses = np.asarray(sizes, float), np.asarray(poses, float)
    if sizes.ndim == 2:
        sizes, poses = sizes[None], poses[None]
    return sizes, poses
