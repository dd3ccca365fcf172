"""The plan checker every planner shares: is a proposed relation list well formed, complete and
free of contradictions?

It turns raw ``[relation, object, ...]`` lists (an LLM's answer, a rule program's output) into
validated ground relations plus a list of ``PlanProblem``s that a person or a model can act on:

- *well formed*: known relation (with the nearest names offered), right number of objects,
  known objects (an unambiguous category name such as ``plate`` for the only ``plate_1`` is
  resolved), no object twice, no duplicate relation;
- *complete*: every object is placed by some relation;
- *consistent*: a static search for contradictions, using the relations' own classifiers so a
  plugin relation is checked like a built-in one. Each object's unary relations must hold
  together at some on-table pose (a coarse grid of positions and the two square
  orientations); each pair of objects with fixed-arity relations between them must have some
  pair of such poses satisfying all of them without overlapping, unless a relation stacks
  them (``left_of(A, B)`` with ``left_of(B, A)``, an object near two opposite edges,
  ``on_top_of`` onto something smaller, two deep objects aligned at the same edge);
  ``left_of``/``right_of`` and ``on_top_of`` chains must not form a cycle.

The search is sampled, so it can miss a contradiction among three or more objects; the
grounding report catches the rest (the LLM planner sends its unmet relations back).
"""

from __future__ import annotations

import difflib
import functools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import combinations

import numpy as np

from setitup.models import GroundRelation, PlanProblem, Scene
from setitup.relation import SATISFIED_EPS, Relation

#: Candidate poses per object tried by the joint search (random subset of the grid).
PAIR_SAMPLES = 200


@dataclass
class CheckResult:
    relations: list[GroundRelation] = field(default_factory=list)
    problems: list[PlanProblem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems


def _text(items: Sequence[str]) -> str:
    return f"{items[0]}({', '.join(items[1:])})"


def _arity_text(relation: Relation) -> str:
    a = relation.info.arity
    if a.is_fixed:
        return f"{a.min} object" + ("s" if a.min > 1 else "")
    return f"{a.min} to {a.max} objects" if a.max else f"at least {a.min} objects"


def _resolver(scene: Scene):
    names = set(scene.names)
    by_category: dict[str, list[str]] = {}
    for o in scene.objects:
        by_category.setdefault(o.category, []).append(o.name)
    lowered = {n.lower(): n for n in names}

    def resolve(name: str) -> str | None:
        if name in names:
            return name
        if name.lower() in lowered:
            return lowered[name.lower()]
        same = by_category.get(name, [])
        return same[0] if len(same) == 1 else None

    return resolve


def validate_relations(items: Iterable[Sequence[str]], scene: Scene,
                       library: dict[str, Relation]) -> CheckResult:
    """Well-formedness: keep what can be grounded, report the rest."""
    result = CheckResult()
    resolve = _resolver(scene)
    seen: set[tuple] = set()
    for raw in items:
        items_ = [str(v).strip() for v in raw]
        if len(items_) < 2:
            result.problems.append(PlanProblem(
                kind="malformed", message=f"{items_!r} is not [relation, object, ...]"))
            continue
        name, objects = items_[0], items_[1:]
        text = _text(items_)
        if name not in library:
            near = difflib.get_close_matches(name, list(library), n=3, cutoff=0.6)
            hint = f"; did you mean {', '.join(near)}?" if near else ""
            result.problems.append(PlanProblem(
                kind="unknown_relation", relations=[text],
                message=f"{text}: there is no relation {name!r} in the library{hint}"))
            continue
        rel = library[name]
        if not rel.info.arity.accepts(len(objects)):
            result.problems.append(PlanProblem(
                kind="wrong_arity", relations=[text],
                message=f"{text}: {name} takes {_arity_text(rel)}, got {len(objects)}"))
            continue
        resolved = [resolve(o) for o in objects]
        unknown = [o for o, r in zip(objects, resolved, strict=True) if r is None]
        if unknown:
            result.problems.append(PlanProblem(
                kind="unknown_object", relations=[text],
                message=f"{text}: {', '.join(repr(u) for u in unknown)} "
                        f"{'is' if len(unknown) == 1 else 'are'} not in the object list "
                        f"({', '.join(scene.names)})"))
            continue
        if len(set(resolved)) != len(resolved):
            result.problems.append(PlanProblem(
                kind="duplicate_object", relations=[text],
                message=f"{text}: an object appears twice in one relation"))
            continue
        ground = GroundRelation(relation=name, objects=[r for r in resolved if r])
        key = _key(ground, rel)
        if key in seen:
            continue  # a repeated relation is harmless: kept once
        seen.add(key)
        result.relations.append(ground)
    return result


def _key(g: GroundRelation, rel: Relation) -> tuple:
    objs = list(g.objects)
    if rel.info.symmetric and rel.info.arity.is_fixed:
        objs = sorted(objs) if len(objs) == 2 else [objs[0], *sorted(objs[1:])]
    return (g.relation, tuple(objs))


def check_plan(items: Iterable[Sequence[str]], scene: Scene, library: dict[str, Relation],
               require_complete: bool = True, fixed: Iterable[str] = ()) -> CheckResult:
    """Validation, completeness and the static consistency search."""
    result = validate_relations(items, scene, library)
    placed = {o for g in result.relations for o in g.objects} | set(fixed)
    missing = [n for n in scene.names if n not in placed]
    if require_complete and missing:
        result.problems.append(PlanProblem(
            kind="unplaced_object", relations=[], objects=missing,
            message=f"no relation places {', '.join(missing)}: say where "
                    f"{'it goes' if len(missing) == 1 else 'each goes'} (incomplete plan)"))
    result.problems += contradictions(result.relations, scene, library)
    return result


# -- consistency ------------------------------------------------------------------------------

def _grid(scene: Scene, name: str, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """``(M, 2)`` sizes and ``(M, 3)`` on-table poses of one object: a grid of centroids for
    both square orientations."""
    obj = scene.objects[scene.index()[name]]
    length, depth = scene.table.length, scene.table.depth
    poses = []
    for theta, (w, h) in ((0.0, obj.size), (np.pi / 2, obj.size[::-1])):
        if w > length or h > depth:
            continue
        xs = np.linspace(w / 2, length - w / 2, 61)
        ys = np.linspace(h / 2, depth - h / 2, 41)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        poses.append(np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, theta)], -1))
    p = np.concatenate(poses) if poses else np.zeros((0, 3))
    return np.tile(np.array(obj.size, float), (len(p), 1)), p


def _holds(rel: Relation, sizes: np.ndarray, poses: np.ndarray, scene: Scene) -> np.ndarray:
    return rel.violation(sizes, poses, scene.table) <= SATISFIED_EPS


def contradictions(relations: list[GroundRelation], scene: Scene,
                   library: dict[str, Relation]) -> list[PlanProblem]:
    rng = np.random.default_rng(0)
    problems: list[PlanProblem] = []
    problems += _cycles(relations, {"left_of": (0, 1), "right_of": (1, 0)}, "left of")
    problems += _cycles(relations, {"on_top_of": (0, 1)}, "on top of")
    problems += _contraries(relations, library)
    unary: dict[str, list[GroundRelation]] = {}
    pairs: dict[frozenset, list[GroundRelation]] = {}
    for g in relations:
        arity = library[g.relation].info.arity
        if not arity.is_fixed:
            continue
        if arity.min == 1:
            unary.setdefault(g.objects[0], []).append(g)
        elif arity.min == 2:
            pairs.setdefault(frozenset(g.objects), []).append(g)
    feasible: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    bad_objects: set[str] = set()
    for name in scene.names:
        sizes, poses = _grid(scene, name, rng)
        rels = unary.get(name, [])
        ok = np.ones(len(poses), bool)
        for g in rels:
            ok &= _holds(library[g.relation], sizes[:, None], poses[:, None], scene)
        if rels and not ok.any():
            bad_objects.add(name)
            culprit = _minimal_unary(rels, sizes, poses, scene, library)
            problems.append(PlanProblem(
                kind="contradiction", relations=[str(g) for g in culprit],
                message=f"{' and '.join(str(g) for g in culprit)} cannot hold together: no "
                        f"pose of {name} on the table satisfies "
                        f"{'both' if len(culprit) == 2 else 'all of them'}"))
        keep = np.flatnonzero(ok)
        if len(keep) > PAIR_SAMPLES:
            keep = rng.choice(keep, PAIR_SAMPLES, replace=False)
        feasible[name] = (sizes[keep], poses[keep])
    for objs, rels in pairs.items():
        a, b = sorted(objs)
        if a in bad_objects or b in bad_objects:
            continue
        if not _pair_satisfiable(rels, (a, b), feasible, scene, library):
            shown = [str(g) for g in rels] + [str(g) for o in (a, b) for g in unary.get(o, [])]
            if any(set(p.relations) <= set(shown) for p in problems):
                continue  # already reported as a cycle
            problems.append(PlanProblem(
                kind="contradiction", relations=shown,
                message=f"{', '.join(shown)} cannot hold together: no placement of {a} and "
                        f"{b} on the table satisfies all of them"))
    return problems


def _contraries(relations: list[GroundRelation], library: dict[str, Relation]
                ) -> list[PlanProblem]:
    """Relations on the same objects whose types say the opposite of each other
    (``RelationInfo.contrary``): a contradiction in words, found before any geometry."""
    out = []
    for g in relations:
        rel = library.get(g.relation)
        for h in relations:
            if rel is not None and h.relation in rel.info.contrary and h.objects == g.objects:
                out.append(PlanProblem(
                    kind="contradiction", relations=[str(h), str(g)],
                    message=f"{h} and {g} say the opposite of each other"))
    return out


#: Placements of a pair tried before all of them: a consistent pair (nearly every pair of a
#: plan) is shown consistent by the first few thousand, so the full product is built only
#: for a pair that may be contradictory. The answer is the same either way.
FIRST_PLACEMENTS = 2048


@functools.lru_cache(maxsize=8)
def _placement_order(n: int) -> np.ndarray:
    """The order a pair's ``n`` placements are tried in: one fixed shuffle (seed 1) per count,
    drawn once. A plan checks a dozen pairs of 200 x 200 placements, and shuffling them anew
    for each was half of planning's time."""
    order = np.random.default_rng(1).permutation(n)
    order.flags.writeable = False
    return order


def _pair_satisfiable(rels: list[GroundRelation], names: tuple[str, str],
                      feasible: dict[str, tuple[np.ndarray, np.ndarray]], scene: Scene,
                      library: dict[str, Relation]) -> bool:
    """Does some placement of the two objects from their feasible poses satisfy all of
    ``rels`` (without overlapping, unless one of them stacks the pair)?"""
    a, b = names
    (sa, pa), (sb, pb) = feasible[a], feasible[b]
    combos = _placement_order(len(pa) * len(pb))
    pos = {a: 0, b: 1}
    ordered = sorted(rels, key=lambda g: not library[g.relation].info.selective)
    apart = not any(library[g.relation].overlapping for g in rels)
    for chunk in (combos[:FIRST_PLACEMENTS], combos[FIRST_PLACEMENTS:]):
        ia, ib = np.divmod(chunk, len(pb))
        sizes = np.stack([sa[ia], sb[ib]], 1)
        poses = np.stack([pa[ia], pb[ib]], 1)
        if apart:
            keep = _apart(sizes, poses)  # two objects no relation stacks cannot overlap
            sizes, poses = sizes[keep], poses[keep]
        # each relation filters the placements still possible, the most selective first
        for g in ordered:
            if not len(poses):
                break
            order = [pos[o] for o in g.objects]
            keep = _holds(library[g.relation], sizes[:, order], poses[:, order], scene)
            sizes, poses = sizes[keep], poses[keep]
        if len(poses):
            return True
    return False


def _apart(sizes: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """``(B,)`` do the two square-turned boxes of each pair not overlap?"""
    turned = np.abs(np.sin(poses[..., 2])) > 0.5
    ext = np.where(turned[..., None], sizes[..., ::-1], sizes) / 2
    gap = np.abs(poses[:, 0, :2] - poses[:, 1, :2]) - ext[:, 0] - ext[:, 1]
    return (gap > -1e-9).any(-1)


def _minimal_unary(rels, sizes, poses, scene, library) -> list[GroundRelation]:
    holds = [_holds(library[g.relation], sizes[:, None], poses[:, None], scene) for g in rels]
    for i, h in enumerate(holds):
        if not h.any():
            return [rels[i]]
    for i, j in combinations(range(len(rels)), 2):
        if not (holds[i] & holds[j]).any():
            return [rels[i], rels[j]]
    return list(rels)


def _cycles(relations: list[GroundRelation], edges: dict[str, tuple[int, int]], what: str
            ) -> list[PlanProblem]:
    """Cycles in the order ``edges`` defines (``left_of(A, B)``: A before B)."""
    graph: dict[str, list[tuple[str, GroundRelation]]] = {}
    for g in relations:
        if g.relation in edges and len(g.objects) == 2:
            i, j = edges[g.relation]
            graph.setdefault(g.objects[i], []).append((g.objects[j], g))
    problems: list[PlanProblem] = []
    reported: set[frozenset] = set()
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []
    path_edges: list[GroundRelation] = []

    def visit(node: str) -> None:
        state[node] = 1
        path.append(node)
        for nxt, g in graph.get(node, []):
            if state.get(nxt) == 1:
                cycle = [*path_edges[path.index(nxt):], g]
                key = frozenset(str(e) for e in cycle)
                if key not in reported:
                    reported.add(key)
                    problems.append(PlanProblem(
                        kind="contradiction", relations=sorted(key),
                        message=f"{', '.join(sorted(key))} form a cycle: an object cannot be "
                                f"{what} itself"))
            elif state.get(nxt) is None:
                path_edges.append(g)
                visit(nxt)
                path_edges.pop()
        path.pop()
        state[node] = 2

    for node in list(graph):
        if state.get(node) is None:
            visit(node)
    return problems
