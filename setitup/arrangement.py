"""``arrange``: instruction and objects in, a layout a person can look at and a robot can use.

planner (a plugin: the family's rule program, an LLM pipeline, a baseline) -> plan (ground
relations, or poses) -> composed sampler (skipped for planners that place objects themselves)
-> layout, with its report, a JSON document of a stable schema (``LAYOUT_FORMAT``) and two
renders.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from setitup.calls import ArrangeCall
from setitup.document import LayoutDocument
from setitup.errors import InvalidInputError
from setitup.family import TaskFamily
from setitup.io import write_bytes_atomic
from setitup.models import (
    GroundRelation,
    Layout,
    LayoutReport,
    Plan,
    Pose,
    Scene,
    SceneObject,
    object_names,
)

if TYPE_CHECKING:  # the grounding imports torch: loaded only when a request is grounded
    from setitup.grounding.pipeline import Batch, GroundingSettings

log = logging.getLogger(__name__)

#: Groundings after the first for a planner that relaxes (``Planner.relaxes``) when relations
#: stay unmet: each drops the failed relations of the lowest priority level present (or, with
#: nothing to drop, tries the same plan with a new seed, like ``ground``'s own retry).
MAX_RELAX_ROUNDS = 2
#: Rounds while what gave way so far gave way to a wish (``relax.for_a_wish``): what a wish
#: moved may hold others by its old place two steps on (the vase kept in line with the tray
#: the user's magazines pushed aside). A plan of defaults alone that does not hold after
#: ``MAX_RELAX_ROUNDS`` stays best-effort: dropping more of it would call a muddle met.
MAX_RELAX_ROUNDS_FOR_A_WISH = 4

Progress = Callable[[str], None]
PoseLike = Pose | tuple[float, float, float] | list[float]


@dataclass
class Arrangement:
    """The result of ``arrange``: the layout, the plan that produced it, and how long it took."""

    family: str
    instruction: str
    layout: Layout
    plan: Plan
    seed: int
    candidates: int
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def scene(self) -> Scene:
        return self.layout.scene

    @property
    def poses(self) -> dict[str, tuple[float, float, float]]:
        return {o.name: o.pose.as_tuple() for o in self.scene.objects if o.pose is not None}

    @property
    def relations(self) -> list[GroundRelation]:
        return self.layout.relations

    @property
    def report(self) -> LayoutReport:
        return self.layout.report

    @property
    def ok(self) -> bool:
        """Every relation holds, nothing collides, everything is on the table."""
        return self.report.ok

    def document(self) -> dict[str, Any]:
        """The layout document as JSON data (``layout.json``, ``--json``; its model is
        ``layout_document``, docs/layout-format.md). Every text in it is redacted
        (``setitup.llm.redact``): a model's spec or a model's answer quoted in a problem
        never carries a credential into the file."""
        from setitup.llm.redact import redact_data

        return redact_data(self.layout_document().model_dump())

    def layout_document(self) -> LayoutDocument:
        """The layout document, built here and nowhere else (not yet redacted: ``document``
        is what leaves the process)."""
        rep, plan = self.report, self.plan
        fixed = set(self.layout.fixed)
        return LayoutDocument(
            family=self.family, instruction=self.instruction, request=plan.request,
            table=self.scene.table,
            objects=[{"name": o.name, "category": o.category, "size": list(o.size),
                      "height": o.height, "render": o.render, "pose": list(o.pose.as_tuple()),
                      "fixed": o.name in fixed, "mesh": o.mesh} for o in self.scene.objects],
            relations=list(self.relations),
            report={
                "status": "ok" if rep.ok else "best-effort",
                "relations": [{"relation": c.relation, "holds": c.holds,
                               "violation": c.violation, "margin": c.margin,
                               "source": plan.sources.get(str(c.relation), "default"),
                               "rank": plan.ranks.get(str(c.relation), 3)}
                              for c in rep.relations],
                "satisfied": rep.satisfied, "total": len(rep.relations),
                "failed": [c.relation for c in rep.relations if not c.holds],
                "wishes": [w.model_dump() for w in rep.wishes],
                "collisions": [{"objects": list(c.objects), "depth": c.depth}
                               for c in rep.collisions],
                "off_table": rep.off_table, "stopped_early": list(rep.stopped_early),
                "planner": plan.planner, "model": plan.model, "planner_notes": plan.notes,
                "fallback": plan.fallback, "unresolved": plan.unresolved,
                "understanding": plan.understanding, "warnings": list(plan.warnings),
                "explicit": plan.explicit, "relaxed": list(plan.relaxed),
                "reflection_rounds": max(0, len(plan.rounds) - 1), "usage": plan.usage,
                "seed": self.seed, "candidates": self.candidates,
                "timings": {k: round(v, 4) for k, v in self.timings.items()},
            })

    def render_topdown(self, draw_relations: bool = False) -> bytes:
        from setitup.render.topdown import render_topdown

        return render_topdown(self.scene, self.report, draw_relations)

    def render_3d(self) -> bytes:
        from setitup.render.scene3d import render_3d

        return render_3d(self.scene)

    def save(self, directory: str | Path, renders: bool = True,
             progress: Progress | None = None, started: float | None = None
             ) -> dict[str, Path]:
        """Write ``layout.json`` (and ``topdown.png``, ``render.png``) into ``directory``.

        Everything is produced in memory first and each file is written to a temporary name
        and renamed, so an error leaves no half-written file behind. ``started`` (a
        ``time.perf_counter()`` value) records the ``total`` time up to the document.
        """
        import json

        say = progress or (lambda _msg: None)
        files: dict[str, bytes] = {}
        if renders:
            t0 = time.perf_counter()
            say("rendering the top-down view")
            files["topdown.png"] = self.render_topdown()
            t1 = time.perf_counter()
            say("rendering the 3D view (PyBullet TinyRenderer)")
            files["render.png"] = self.render_3d()
            self.timings["render_topdown"] = t1 - t0
            self.timings["render_3d"] = time.perf_counter() - t1
        if started is not None:
            self.timings["total"] = time.perf_counter() - started
        files["layout.json"] = (json.dumps(self.document(), indent=2) + "\n").encode()
        written = {}
        for name, data in files.items():
            write_bytes_atomic(Path(directory) / name, data)
            written[name] = Path(directory) / name
        return written


def _better(a: LayoutReport, b: LayoutReport) -> bool:
    """Is report ``a`` better than ``b``: fewer failed relations, wishes, collisions and
    overhangs?"""
    def bad(r: LayoutReport) -> int:
        return (len(r.relations) - r.satisfied + sum(not w.held for w in r.wishes)
                + len(r.collisions) + len(r.off_table))

    return bad(a) < bad(b)


def _resolve_scene(family: TaskFamily, objects: Iterable[str] | None, scene: Scene | None
                   ) -> Scene:
    if scene is not None:
        cat = family.catalog()
        filled = []
        for o in scene.objects:
            entry = cat.find(o.name) or cat.find(o.category)
            update: dict[str, Any] = {}
            if entry is not None and o.render is None:
                update["render"] = entry.render
            if entry is not None and o.height is None:
                update["height"] = entry.height
            filled.append(o.model_copy(update=update) if update else o)
        return scene.model_copy(update={"objects": filled})
    names = object_names(objects)
    if not names:
        raise InvalidInputError("no objects given (e.g. --objects serving_plate_1,fork_1)")
    return family.objects(names)


def _pin(scene: Scene, fixed: Mapping[str, PoseLike] | Iterable[str] | None
         ) -> tuple[Scene, list[str]]:
    if not fixed:
        return scene, []
    objects: list[SceneObject] = list(scene.objects)
    pinned = dict(fixed.items()) if isinstance(fixed, Mapping) else dict.fromkeys(fixed)
    for i in scene.fixed_indices(pinned, posed=False):
        pose = pinned[objects[i].name]
        if pose is not None:
            pose = pose if isinstance(pose, Pose) else Pose.model_validate(list(pose))
            objects[i] = objects[i].model_copy(update={"pose": pose})
    posed = Scene.model_validate({"table": scene.table.model_dump(),
                                  "objects": [o.model_dump() for o in objects]})
    posed.fixed_indices(pinned)  # each has a pose now: given here, or the scene's own
    return posed, list(pinned)


def arrange(family: str, instruction: str | None = None, objects: Iterable[str] | None = None,
            scene: Scene | None = None, fixed: Mapping[str, PoseLike] | Iterable[str] | None = None,
            planner: str = "offline", seed: int = 0, candidates: int = 16, registry=None,
            progress: Progress | None = None, model: str | None = None,
            cache: bool = True, time_budget: float | None = None,
            device: str = "cpu", llm=None, request=None, relations=()) -> Arrangement:
    """Arrange ``objects`` (catalog names or ``name:LxD``) or ``scene`` for ``instruction``.

    With neither instruction nor objects the family's shipped default request is arranged.
    ``fixed`` maps object names to poses to keep (or names objects of ``scene`` that keep their
    current pose). ``planner`` is a registered planner (``setitup planners list``); LLM planners
    need ``model``. Raises ``SetItUpError`` subclasses for bad input or an unusable model; an
    unsatisfiable request still returns the best layout found, with ``ok`` False and the
    failures in its report. ``time_budget`` caps the grounding's seconds (anytime: the best
    layout so far, with ``report.stopped_early`` saying what was cut); without it the extra
    work for a plan that cannot be met is bounded by its amount (``retry_share``), not by the
    clock, so the seed alone decides the layout.
    ``device`` is where the denoisers run (``cpu``, ``cuda``, ``mps``). ``llm``
    (``setitup.llm.settings.LLMSettings``): an LLM planner's base URL, options and ceilings.
    ``request`` (``setitup.request.Request`` or its JSON) says what is asked exactly, beside
    the instruction (its facts win) or instead of it; ``relations`` ('away_from(cup, laptop,
    0.4)') are relations asked for by name.
    """
    call = ArrangeCall.of(family=family, instruction=instruction, objects=objects, scene=scene,
                          fixed=fixed, planner=planner, seed=seed, candidates=candidates,
                          model=model, cache=cache, time_budget=time_budget, device=device,
                          request=request, relations=list(relations))
    return arrange_call(call, registry=registry, progress=progress, llm=llm)


def arrange_call(call: ArrangeCall, registry=None, progress: Progress | None = None,
                 llm=None) -> Arrangement:
    """``arrange`` of one call's options (``setitup.calls.ArrangeCall``: what the CLI,
    a batch line and ``POST /arrange`` give)."""
    planned = _planned(call, registry, progress, llm)
    return planned if isinstance(planned, Arrangement) else _grounded(planned)


def arrange_together(calls: list[ArrangeCall | dict[str, Any]], registry=None, llm=None
                     ) -> list[Arrangement | Exception]:
    """``arrange_call`` for every call (an ``ArrangeCall``, or ``arrange``'s options as a
    dict), or the exception it raised. Calls whose plans
    ground the same graph with the same settings (the same request at other seeds, say)
    draw their first batch together (``grounding.pipeline.first_batches``): each result is
    bit for bit what ``arrange`` gives alone with one torch thread (what a server's worker
    runs), in less time than one after another. What a
    server under load runs for the requests that wait together."""
    from setitup.grounding.pipeline import first_batches

    planned: list[_Planned | Arrangement | Exception] = []
    for call in calls:
        try:
            call = call if isinstance(call, ArrangeCall) else ArrangeCall.of(**call)
            planned.append(_planned(call, registry, None, llm))
        except Exception as exc:  # the caller answers each call with its own error
            planned.append(exc)
    groups: dict[str, list[int]] = {}
    for i, p in enumerate(planned):
        if isinstance(p, _Planned):
            groups.setdefault(p.together_key(), []).append(i)
    firsts: dict[int, Batch] = {}
    for members in (m for m in groups.values() if len(m) > 1):
        group = [planned[i] for i in members]
        head = group[0]
        try:
            batches = first_batches(head.plan.compiled, [g.settings() for g in group],
                                    head.pinned)
        except Exception:  # whatever it was: each grounds alone, and fails alone if it must
            log.warning("drawing %d requests together failed; each is grounded alone",
                        len(group), exc_info=True)
            continue
        firsts.update(zip(members, batches, strict=True))
    out: list[Arrangement | Exception] = []
    for i, p in enumerate(planned):
        if isinstance(p, _Planned):
            try:
                p = _grounded(p, firsts.get(i))
            except Exception as exc:
                p = exc
        out.append(p)
    return out


#: The options of a call that planning consumes (their outcome is the plan itself), and the
#: seed, which requests drawn together differ in.
PLANNING_INPUTS = {"seed", "instruction", "objects", "scene", "fixed", "planner", "model",
                   "api_base", "cache"}


@dataclass
class _Planned:
    """A request planned and not yet grounded: ``arrange``'s first half."""

    call: ArrangeCall
    family: TaskFamily
    instruction: str
    base: Scene
    pinned: list[str]
    plan: Plan
    registry: Any
    relaxes: bool
    say: Progress
    timings: dict[str, float]

    @property
    def seed(self) -> int:
        return self.call.seed

    @property
    def candidates(self) -> int:
        return self.call.candidates

    def settings(self) -> GroundingSettings:
        """The first grounding's settings (``GroundingSettings``). A planner that relaxes
        spends the second batch on the relaxed plan (or, when nothing may be relaxed, on
        the same plan with a new seed): no more batches than without relaxing."""
        from setitup.grounding import GroundingSettings

        c = self.call
        settings = GroundingSettings.create(seed=c.seed, candidates=c.candidates,
                                            retries=0 if self.relaxes else None,
                                            time_budget=c.time_budget, device=c.device)
        settings.first_share = c.first_share
        return self.with_wishes(settings, self.plan)

    def with_wishes(self, settings: GroundingSettings, plan: Plan) -> GroundingSettings:
        """``settings`` with the plan's wishes as refinement energies (``wish_terms``) and
        as the judge of its candidates (``setitup.wishes.judge``)."""
        from setitup.wishes import judge

        terms = wish_terms(plan.wishes, self.base, plan.relations, self.registry.relations)
        if terms:
            settings.refine = replace(settings.refine, wishes=terms)
            settings.polish = replace(settings.polish, wishes=terms)
        settings.judge = judge(plan.wishes, self.base, self.registry.relations)
        return settings

    def together_key(self) -> str:
        """Equal for requests that ground the same graph with settings alike but the seed:
        the plan's outcome (scene, fixed objects, relations, wishes) and every option of the
        call that is not planning's input, so an option added to ``ArrangeCall`` joins the
        key."""
        grounding = self.call.model_dump(mode="json", exclude=PLANNING_INPUTS)
        return json.dumps([self.family.name, self.base.model_dump(mode="json"), self.pinned,
                           [g.model_dump(mode="json") for g in self.plan.relations],
                           [w.model_dump(mode="json") for w in self.plan.wishes],
                           self.relaxes, grounding], sort_keys=True)


def wish_terms(wishes, scene: Scene, relations: list[GroundRelation], library) -> tuple:
    """The plan's wishes as refinement energies (``grounding.wish_terms``): what a wish
    asks beyond the relations it became. A superlative of nearness leaves out what the
    plan stacks on its target."""
    from setitup.grounding.wish_terms import terms_of

    stacked = {(g.objects[r.stacks[0]], g.objects[r.stacks[1]]) for g in relations
               if (r := library.get(g.relation)) is not None and r.stacks is not None}
    return terms_of(wishes, scene, stacked)


def _planned(call: ArrangeCall, registry=None, progress: Progress | None = None, llm=None
             ) -> _Planned | Arrangement:
    """``arrange`` up to grounding: the planned request, or the arrangement already where
    the planner places the objects itself."""
    from setitup.planning import plan as run_plan
    from setitup.registry import get_registry

    t_load = time.perf_counter()
    from setitup.grounding import report as reports  # torch and the sampler load here
    from setitup.grounding.graph import compile_graph

    timings: dict[str, float] = {"load_sampler": time.perf_counter() - t_load}
    def say(message: str) -> None:  # the caller's progress line, and the log's (-v)
        log.info(message)
        if progress is not None:
            progress(message)

    reg = registry or get_registry()
    fam = reg.family(call.family)
    instruction, objects, scene, planner = call.instruction, call.objects, call.scene, call.planner
    request = call.asked()
    if instruction is None and objects is None and scene is None:
        instruction, objects = fam.default_request()
    if (not instruction or not instruction.strip()) and request is None:
        raise InvalidInputError("an instruction (or a request with what is asked) is needed "
                                "when objects are given (e.g. --instruction 'dinner for two')")
    instruction = instruction or ""
    base, pinned = _pin(_resolve_scene(fam, objects, scene), call.fixed)
    t0 = time.perf_counter()
    say(f"planning with the {planner} planner")
    result = run_plan(fam, instruction, base, planner, reg, model=call.model, cache=call.cache,
                      seed=call.seed, fixed=pinned, progress=say, llm=call.llm_settings(llm),
                      request=request)
    timings["plan"] = time.perf_counter() - t0
    if result.places_directly:
        posed = result.posed_scene()
        graph = compile_graph(posed, [], reg.relations)
        layout = Layout(scene=posed, relations=[], report=reports.report(graph, posed.poses()),
                        fixed=pinned)
        return Arrangement(fam.name, instruction, layout, result, call.seed, 1, timings)
    relaxes = reg.planner(planner).relaxes
    return _Planned(call, fam, instruction, base, pinned, result, reg, relaxes, say, timings)


def _grounded(p: _Planned, first: Batch | None = None) -> Arrangement:
    """``arrange``'s second half: ground the planned request (``first``: its first batch,
    drawn with other requests)."""
    p.say(f"grounding {len(p.plan.relations)} relations over {len(p.base.objects)} objects "
          f"({p.candidates} candidates)")
    layout, result, seconds = _ground_relaxing(p, first)
    timings = p.timings | {"ground": seconds["total"], "ground_sample": seconds["sample"],
                           "ground_refine": seconds["refine"]}
    return Arrangement(p.family.name, p.instruction, layout, result, p.seed, p.candidates,
                       timings)


def _moved_from(plan: Plan, scene: Scene, measured: tuple[str, ...] = ("shift",)) -> Plan:
    """The plan with each move ('push my glass back a bit': a ``shift`` wish) measured from
    where the first grounding put its objects: no relation says the move, so that grounding
    is the family's place for them, and the rounds after it move them from there (its
    judge and term, and what held them there giving way). With ``measured`` ('stay',
    'instead', 'swap'), the wishes of those kinds, from ``scene``: where each of their
    objects and targets stands there."""
    if not any(w.kind in measured and not w.detail.get("from") for w in plan.wishes):
        return plan
    at = {o.name: [float(o.pose.x), float(o.pose.y)] for o in scene.objects
          if o.pose is not None}
    wishes = [w.model_copy(update={"detail": {**w.detail, "from": {
        o: at[o] for o in (*w.objects, *w.targets) if o in at}}}) if w.kind in measured and
        not w.detail.get("from") else w for w in plan.wishes]
    return plan.model_copy(update={"wishes": wishes})


def _taken_away(plan: Plan, family: list[GroundRelation]) -> list[GroundRelation]:
    """The family's relations a measured wish took from its objects (``detail['family']``:
    the lamp's and the mug's, which a swap exchanges), so that grounding the family's
    relations alone puts them where the family would."""
    from setitup.wishes import MEASURED_FROM_THE_FAMILY

    out: list[GroundRelation] = []
    for w in plan.wishes:
        if w.kind not in MEASURED_FROM_THE_FAMILY:
            continue
        for name, *objs in w.detail.get("family", []):
            g = GroundRelation(relation=name, objects=list(objs))
            if g not in family and g not in out:
                out.append(g)
    return out


def _wishes_checked(layout: Layout, wishes, library) -> Layout:
    """``layout`` with each wish checked on it by its own meaning (``report.wishes``): a
    layout whose relations hold and whose wish does not is not met, and is grounded again."""
    if not wishes:
        return layout
    from setitup.wishes import check_wishes

    checked = check_wishes(wishes, layout.scene, library)
    return layout.model_copy(update={"report": layout.report.model_copy(
        update={"wishes": checked})})


#: Footprints nearer than this (table units) touch, for what gives way (``relax_failed``).
TOUCHING = 0.05


def touching(scene: Scene) -> dict[str, set[str]]:
    """The objects each object's footprint touches or overlaps in a posed scene."""
    import numpy as np

    from setitup.geometry import separation

    sizes, poses, names = scene.sizes(), scene.poses(), scene.names
    i, j = np.triu_indices(len(names), 1)
    depth, _axis = separation(sizes[i], poses[i], sizes[j], poses[j])
    out: dict[str, set[str]] = {n: set() for n in names}
    for a, b in zip(i[depth > -TOUCHING], j[depth > -TOUCHING], strict=True):
        out[names[a]].add(names[b])
        out[names[b]].add(names[a])
    return out


def _ground_relaxing(p: _Planned, first: Batch | None = None
                     ) -> tuple[Layout, Plan, dict[str, float]]:
    """Ground the plan; while it is not met and the planner relaxes, drop the failed
    relations of the lowest priority (``planning.relax``) and ground again, within the first
    call's time limits. The layout, the plan as relaxed, and the seconds spent."""
    from setitup.grounding import GroundingSettings, GroundingStep
    from setitup.grounding import ground as run_ground
    from setitup.grounding.pipeline import attempt_seed, batch_fits
    from setitup.planning.relax import for_a_wish, relax_failed
    from setitup.wishes import MEASURED_FROM_THE_FAMILY

    base, plan, pinned, reg, say = p.base, p.plan, p.pinned, p.registry, p.say
    seed, candidates, device = p.seed, p.candidates, p.call.device
    settings = p.settings()
    started = time.perf_counter() if first is None else first.started
    if any(w.kind in MEASURED_FROM_THE_FAMILY for w in plan.wishes):  # 'the rest stays where
        # it is', 'the lamp goes where the mug is now': where the family puts them without
        # the wishes' own relations (which may move them along)
        family = [r for r in plan.relations if r not in plan.explicit]
        family += _taken_away(plan, family)
        alone = run_ground(base, family, reg.relations, pinned, GroundingSettings.create(
            seed=seed, candidates=candidates, retries=0, device=device))
        plan = _moved_from(plan, alone.layout.scene, MEASURED_FROM_THE_FAMILY)
    grounded = run_ground(base, plan.relations, reg.relations, pinned, settings,
                          graph=plan.compiled, step=GroundingStep(first=first))
    plan = _moved_from(plan, grounded.layout.scene)
    grounded.layout = _wishes_checked(grounded.layout, plan.wishes, reg.relations)
    seconds = dict(grounded.seconds)
    batch = grounded.seconds["batch"]
    deadline = settings.later_rounds_deadline(started, batch)
    notes = list(grounded.layout.report.stopped_early)
    for attempt in range(1, MAX_RELAX_ROUNDS_FOR_A_WISH + 1 if p.relaxes else 1):
        report = grounded.layout.report
        if report.ok or (attempt > MAX_RELAX_ROUNDS and not for_a_wish(plan.relaxed)):
            break
        if not batch_fits(candidates, deadline, batch):
            notes.append("relaxed re-grounding not started (time budget)")
            break
        failed = [c.relation for c in report.relations if not c.holds]
        # an object pushed off the table is as stuck as one colliding
        colliding = {o for c in report.collisions for o in c.objects} | set(report.off_table)
        named = [w for w, r in zip(plan.wishes, report.wishes, strict=True) if not r.held]
        unmet = {o for w in named for o in w.objects} | (
            colliding & {o for w in plan.wishes for o in w.objects})
        # what a wish keeps a thing away from may be what holds it too close: the laptop
        # kept central where the mug is asked 40 cm from it
        unmet |= {o for w in named if w.kind in ("distance", "away") for o in w.targets}
        # the objects of the wishes that held: a failed default on them could not hold with
        # a wish ('nothing within 15 cm of the left end', the jewellery box kept at that edge)
        held = {o for w, r in zip(plan.wishes, report.wishes, strict=True) if r.held
                for o in w.objects}
        kept, dropped = relax_failed(plan.relations, failed, colliding, reg.relations,
                                     plan.explicit, areas={o.name: o.size[0] * o.size[1]
                                                           for o in base.objects},
                                     sources=plan.sources,
                                     near=touching(grounded.layout.scene), unmet=unmet,
                                     held=held)
        if dropped:
            say(f"relaxing {len(dropped)} {dropped[0]['level']} relation(s) and grounding "
                "again")
            plan = plan.model_copy(update={"relations": kept,
                                           "relaxed": [*plan.relaxed, *dropped]})
        settings = p.with_wishes(GroundingSettings.create(
            seed=attempt_seed(seed, attempt), candidates=candidates, retries=0,
            device=device), plan)
        again = run_ground(base, plan.relations, reg.relations, pinned, settings,
                           step=GroundingStep(deadline, batch, later=True))
        again.layout = _wishes_checked(again.layout, plan.wishes, reg.relations)
        for key, value in again.seconds.items():
            seconds[key] = seconds.get(key, 0.0) + value
        notes += again.layout.report.stopped_early
        if dropped or _better(again.layout.report, grounded.layout.report):
            grounded = again
    layout = grounded.layout
    if notes != layout.report.stopped_early:
        layout = layout.model_copy(update={
            "report": layout.report.model_copy(update={"stopped_early": notes})})
    return layout, plan, seconds
