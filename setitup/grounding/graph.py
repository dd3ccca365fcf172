"""A grounding graph compiled into batched factors: one index table per relation type.

Every stage after planning works on these arrays, so a relation type costs one batched call
(one denoiser forward, one violation evaluation) however many ground relations use it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from setitup.errors import InvalidInputError
from setitup.models import GroundRelation, Scene
from setitup.relation import Relation, runs


@dataclass
class Factor:
    """All ground relations of one relation type: ``index (n, k)`` object indices per instance,
    ``mask (n, k)`` real arguments (variable arity pads with index 0), ``rows`` their positions in
    the graph's relation list."""

    relation: Relation
    index: np.ndarray
    mask: np.ndarray
    rows: list[int]

    @property
    def name(self) -> str:
        return self.relation.name

    def denoiser_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """``(index, mask)`` of the denoiser's evaluations: the ground relations themselves,
        or, for a windowed relation (``Relation.window``), every run of its window."""
        w = self.relation.window
        if not w:
            return self.index, self.mask
        cut = runs(self.index, self.mask, w)
        return cut, np.ones(cut.shape, bool)


@dataclass
class CompiledGraph:
    scene: Scene
    relations: list[GroundRelation]
    factors: list[Factor]
    pairs: np.ndarray  # (P, 2) object pairs that must not overlap
    sizes: np.ndarray  # (N, 2)

    @property
    def num_objects(self) -> int:
        return len(self.sizes)

    def compiled_from(self, scene: Scene, relations: list[GroundRelation]) -> bool:
        """Whether this is the graph of ``scene`` and ``relations`` (by content: a copy of
        a plan with other relations, or an equal scene rebuilt, is told apart correctly)."""
        return ((self.scene is scene or self.scene == scene)
                and self.relations == list(relations))

    def squarable(self, fixed: list[int] | np.ndarray = ()) -> np.ndarray:
        """``(N,)`` objects grounding squares up: all but the fixed ones and those a relation
        that sets orientations itself (``Relation.orients``) names."""
        out = np.ones(self.num_objects, bool)
        out[list(fixed)] = False
        for f in self.factors:
            if f.relation.orients:
                out[f.index[f.mask]] = False
        return out

    def square_angles(self, theta: np.ndarray) -> np.ndarray:
        """The right angle nearest each of ``theta (..., N)``; 0 for round or square
        footprints (sides within 2%), whose quarter turns all look alike."""
        quarter = np.pi / 2
        return np.where(self.round_footprints(), 0.0, np.round(theta / quarter) * quarter)

    def round_footprints(self) -> np.ndarray:
        """``(N,)`` footprints round or square (sides within 2%): every quarter turn alike."""
        w, h = self.sizes[:, 0], self.sizes[:, 1]
        return np.abs(w - h) <= 0.02 * np.maximum(w, h)


def compile_graph(scene: Scene, relations: list[GroundRelation],
                  library: dict[str, Relation]) -> CompiledGraph:
    """Group ``relations`` by type; a relation the library lacks, a wrong number of objects or
    an unknown object raises ``InvalidInputError`` naming the ground relation."""
    index = scene.index()
    grouped: dict[str, list[int]] = {}
    for row, g in enumerate(relations):
        where = f"relations[{row}] {g}"
        if g.relation not in library:
            raise InvalidInputError(f"{where}: unknown relation {g.relation!r}; known "
                                    f"relations: {', '.join(library)}")
        arity = library[g.relation].info.arity
        if not arity.accepts(len(g.objects)):
            count = (str(arity.min) if arity.is_fixed else
                     f"{arity.min} to {arity.max}" if arity.max else f"at least {arity.min}")
            raise InvalidInputError(f"{where}: {g.relation} takes {count} objects, "
                                    f"got {len(g.objects)}")
        if len(set(g.objects)) != len(g.objects):
            raise InvalidInputError(f"{where}: an object appears twice")
        missing = [o for o in g.objects if o not in index]
        if missing:
            raise InvalidInputError(f"{where}: unknown object {missing[0]!r}; scene objects: "
                                    f"{', '.join(scene.names)}")
        grouped.setdefault(g.relation, []).append(row)
    n = len(scene.objects)
    allowed = np.eye(n, dtype=bool)
    below = np.zeros((n, n), dtype=bool)  # below[a, b]: a rests on b
    factors = []
    for name, rows in grouped.items():
        rel = library[name]
        width = max(len(relations[r].objects) for r in rows)
        idx = np.zeros((len(rows), width), dtype=int)
        mask = np.zeros((len(rows), width), dtype=bool)
        for i, r in enumerate(rows):
            objs = [index[o] for o in relations[r].objects]
            idx[i, :len(objs)], mask[i, :len(objs)] = objs, True
            for a, b in rel.overlapping:
                allowed[objs[a], objs[b]] = allowed[objs[b], objs[a]] = True
            if rel.stacks is not None:
                below[objs[rel.stacks[0]], objs[rel.stacks[1]]] = True
        factors.append(Factor(rel, idx, mask, rows))
    # An object may overlap everything under it in its stack (transitive closure).
    for k in range(n):
        below |= below[:, [k]] & below[[k], :]
    allowed |= below | below.T
    ii, jj = np.triu_indices(n, 1)
    keep = ~allowed[ii, jj]
    pairs = np.stack([ii[keep], jj[keep]], -1)
    return CompiledGraph(scene, list(relations), factors, pairs, scene.sizes())
