"""The Relation interface: what a relation plugin implements.

A relation *type* (``left_of``) is a ``Relation`` instance registered by a plugin; a *ground
relation* (``left_of(fork_1, plate_1)``) is a ``models.GroundRelation``. Each type provides
metadata, a batched geometric ``violation`` (>= 0, exactly 0 where the relation holds) from which
the classifier follows, and a synthetic ``generate``-or of positive examples that the diffusion
denoisers are trained on. Registration must stay cheap: heavy modules load on first use.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from setitup.hinges import tightened
from setitup.models import RelationInfo, Table

#: A violation at or below this counts as satisfied: it absorbs floating-point noise only.
SATISFIED_EPS = 1e-9

#: Margins are measured up to this (table units) and to about cap / 2**MARGIN_BISECTIONS.
MARGIN_CAP = 0.2
MARGIN_BISECTIONS = 12


@dataclass
class GenerationStats:
    """What a propose-and-reject generator went through to draw its examples: ``proposed``
    poses, ``feasible`` ones (on the table, nothing colliding) and ``accepted`` ones (feasible
    and satisfying the relation's own rule). Training reports the two shares, so an author
    sees a generator that disagrees with the rule."""

    proposed: int = 0
    feasible: int = 0
    accepted: int = 0

    @property
    def feasible_share(self) -> float:
        return self.feasible / self.proposed if self.proposed else 0.0

    @property
    def rule_share(self) -> float:
        """Of the feasible proposals, the share the classifier accepts."""
        return self.accepted / self.feasible if self.feasible else 0.0

    def add(self, other: GenerationStats) -> GenerationStats:
        return GenerationStats(self.proposed + other.proposed, self.feasible + other.feasible,
                               self.accepted + other.accepted)


@dataclass
class RelationBatch:
    """A batch of scenes for one relation: ``sizes (B, K, 2)``, ``poses (B, K, 3)``.

    ``mask (B, K)`` marks the real objects of variable-arity examples (padding is False); fixed
    arity batches have an all-True mask. The table is shared by the batch.
    """

    sizes: np.ndarray
    poses: np.ndarray
    mask: np.ndarray
    table: Table
    #: How the examples were drawn (``GeneratedRelation``: proposals, feasible, accepted).
    stats: GenerationStats | None = None

    def __len__(self) -> int:
        return len(self.sizes)

    @property
    def counts(self) -> np.ndarray:
        return self.mask.sum(1)


class Relation(ABC):
    """A relation type. Subclasses set ``info`` and implement ``violation`` and ``generate``."""

    info: RelationInfo

    #: Argument index pairs this relation lets overlap (one stacked on or centred over the
    #: other). The sampler's collision factor exempts exactly these pairs of a ground relation.
    overlapping: tuple[tuple[int, int], ...] = ()

    #: ``(upper, lower)`` argument indices when the relation puts one object on another. Stacks
    #: chain: an object may overlap everything below it (a magazine on a magazine on a magazine).
    stacks: tuple[int, int] | None = None

    #: Overrides of the default denoiser architecture for training (``DenoiserConfig`` fields,
    #: e.g. ``{"positional": False}`` for a set-like variable-arity relation).
    architecture: dict | None = None

    #: The relation's training recipe: ``TrainSettings`` fields used where the caller leaves
    #: them unset (None), e.g. ``{"steps": 6000}``.
    training: dict | None = None

    #: True when ``violation`` is a sum of ``setitup.plugin.relu`` hinges, so thresholds can be
    #: tightened (``setitup.generation.tightened``): grounding then aims each layout inside the
    #: relation by ``aim`` and reports its margin. False: judged at its thresholds only.
    margins: bool = False

    #: How far inside its thresholds grounding aims (table units; None: the grounding
    #: default, ``RefineSettings.margin``). A layout at the very edge of a tolerance passes
    #: the check but not a robot's centimetre of error.
    aim: float | None = None

    #: True when the relation sets its objects' orientations itself (a fan, a diagonal):
    #: grounding then leaves them unsquared. Tidy layouts are square otherwise.
    orients: bool = False

    #: False for a relation that holds by accident in most layouts (``away_from``,
    #: ``not_on_top_of``): relation extraction then never reports it, so it does not drown the
    #: informative relations in the examples the planners read. Planners may still ask for it.
    extracted: bool = True

    #: A variable-arity relation whose rule is a chain of conditions on neighbouring arguments
    #: (``sorted``: each next object at least as wide and close) may set ``window = w``: its
    #: denoiser then learns runs of ``w`` consecutive arguments (training cuts every generated
    #: example into its runs), and grounding composes one factor per run of a ground relation,
    #: so one model serves any count. The classifier still judges the whole relation.
    window: int | None = None

    #: The distribution that registered this relation (set by the registry): its weights are
    #: looked up under that name only, so no plugin loads another's.
    distribution: str | None = None

    @property
    def name(self) -> str:
        return self.info.name

    @abstractmethod
    def violation(
        self,
        sizes: np.ndarray,
        poses: np.ndarray,
        table: Table,
        mask: np.ndarray | None = None,
    ) -> np.ndarray:
        """``(B,)`` how far each scene is from satisfying the relation, in table units.

        ``sizes (B, K, 2)`` and ``poses (B, K, 3)`` hold the relation's arguments in order;
        ``mask (B, K)`` marks real objects for variable arity (None: all real).
        """

    def classify(
        self,
        sizes: np.ndarray,
        poses: np.ndarray,
        table: Table,
        mask: np.ndarray | None = None,
    ) -> np.ndarray:
        """``(B,)`` booleans: does the relation hold? Defined by ``violation`` so the two agree."""
        return self.violation(sizes, poses, table, mask) <= SATISFIED_EPS

    @abstractmethod
    def generate(
        self,
        n: int,
        seed: int | np.random.Generator = 0,
        table: Table | None = None,
        num_objects: int | None = None,
    ) -> RelationBatch:
        """Draw ``n`` positive examples: realistic object shapes with poses that satisfy the
        relation, lie on the table and do not collide (except where the relation stacks them).

        Deterministic for an integer seed. For variable arity, object counts vary between
        ``arity.min`` and ``max_generated_objects`` unless ``num_objects`` fixes them.
        """

    def preference(self, sizes: np.ndarray, poses: np.ndarray, table: Table,
                   mask: np.ndarray | None = None) -> np.ndarray | None:
        """``(B,)`` how far each scene is from how people make the relation *inside* its
        tolerance (0: as they do), or None (the default: no preference).

        A relation's thresholds say what still counts; people are tidier than that.
        ``left_of`` accepts a gap up to 0.2, but in the authors' layouts a thing planned
        beside another stands a few centimetres from it. Refinement follows a preference
        with a small weight, below every violation, so it only moves what nothing else
        holds in place."""
        return None

    def margin(self, sizes: np.ndarray, poses: np.ndarray, table: Table,
               mask: np.ndarray | None = None, cap: float = MARGIN_CAP) -> np.ndarray | None:
        """``(B,)`` how far each scene is inside the relation: the largest tightening of every
        threshold it still satisfies (up to ``cap``), or minus its violation where it fails.
        None where the relation cannot be tightened (``margins`` False)."""
        if not self.margins:
            return None
        v = np.asarray(self.violation(sizes, poses, table, mask), float)
        lo, hi = np.zeros(len(v)), np.full(len(v), cap)
        with tightened(hi):
            roomy = np.asarray(self.violation(sizes, poses, table, mask)) <= SATISFIED_EPS
        for _ in range(MARGIN_BISECTIONS):
            mid = 0.5 * (lo + hi)
            with tightened(mid):
                ok = np.asarray(self.violation(sizes, poses, table, mask)) <= SATISFIED_EPS
            lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
        return np.where(v > SATISFIED_EPS, -v, np.where(roomy, cap, lo))

    def candidate_sets(
        self, sizes: np.ndarray, poses: np.ndarray, table: Table
    ) -> list[tuple[int, ...]]:
        """Index sets of one scene (``sizes (N, 2)``, ``poses (N, 3)``) that may satisfy this
        variable-arity relation; relation extraction checks each and keeps the maximal ones.

        The default tries every subset, so scenes above ``EXHAUSTIVE_LIMIT`` objects get none:
        relations override this with a search that follows their geometry.
        """
        n = len(sizes)
        if n > EXHAUSTIVE_LIMIT:
            return []
        return list(_all_subsets(n, self.info.arity.min, self.info.arity.max))

    def weights_dir(self) -> Path | None:
        """Where the owning plugin ships trained weights: ``weights/`` in its top package."""
        package = type(self).__module__.split(".")[0]
        try:
            return Path(str(resources.files(package))) / "weights"
        except (ModuleNotFoundError, TypeError):
            return None

    def weights_location(self) -> Path | None:
        """The folder the denoiser's weights would load from now (None: not trained)."""
        from setitup.diffusion.locations import find

        return find(self.name, self.weights_dir(), self.distribution)

    def weights_status(self) -> dict:
        """Whether the relation is trained, where its weights are, when and how well trained
        (reads the metadata file only; no torch)."""
        from setitup.diffusion.locations import describe

        return describe(self.name, self.weights_dir(), self.distribution)

    def denoiser_arity(self):
        """The arity of the denoiser's arguments: the relation's, or its ``window``'s."""
        from setitup.models import Arity

        return Arity.fixed(self.window) if self.window else self.info.arity

    def denoiser(self):
        """The trained denoiser (torch), loaded and verified on first use."""
        return self._load_denoiser()[0]

    def denoiser_metadata(self):
        """The ``WeightsMetadata`` of the trained denoiser (architecture, schedule, metrics)."""
        return self._load_denoiser()[1]

    def _load_denoiser(self):
        cached = getattr(self, "_denoiser", None)
        if cached is None:
            from setitup.diffusion import weights

            cached = weights.load(self.name, self.denoiser_arity().model_dump(), self.weights_dir(),
                                  distribution=self.distribution)
            self._denoiser = cached
        return cached

    def __repr__(self) -> str:
        return f"<Relation {self.name} ({self.info.arity})>"


def runs(index: np.ndarray, mask: np.ndarray, window: int) -> np.ndarray:
    """``(m, window)`` every run of ``window`` consecutive real arguments of each row of
    ``index (n, k)`` (``mask`` marks the real ones, which come first): what a windowed
    relation's denoiser sees of its ground relations."""
    out = [row[:count][i:i + window] for row, count in zip(index, mask.sum(1), strict=True)
           for i in range(count - window + 1)]
    return np.array(out, dtype=index.dtype).reshape(-1, window)


def _all_subsets(n: int, low: int, high: int | None):
    from itertools import combinations

    top = n if high is None else min(n, high)
    for k in range(top, low - 1, -1):
        yield from combinations(range(n), k)


#: Scenes larger than this get no exhaustive subset search for variable-arity relations that do
#: not provide their own ``candidate_sets``.
EXHAUSTIVE_LIMIT = 12
