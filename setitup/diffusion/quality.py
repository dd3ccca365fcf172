"""How good a freshly trained denoiser is, and why it may not be: what ``setitup train`` says.

A plugin author cannot tell a weak denoiser from a wrong rule by the loss alone. Training
therefore measures four things and turns them into warnings that name the likely cause:

- the generator's shares: of its proposals, how many were on the table without collisions, and
  of those how many the relation's own rule accepted (``GenerationStats``; the training data
  keeps only accepted ones, so a low share means slow generation and a proposal that disagrees
  with the rule);
- single-relation success of the denoiser alone (samples the classifier accepts);
- the same samples after grounding's refinement (a short descent on the relation's violation
  and the physical penalties): a denoiser that is poor alone but fine refined is a weak prior
  that grounding still rescues; both low points at the rule or the generator;
- whether the run was short: the loss still falling at the end, or fewer steps than the
  architecture's default.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from setitup.relation import GenerationStats, Relation, RelationBatch

#: Single-relation success (denoiser alone) below this draws a warning.
WEAK_SUCCESS = 0.9
#: A generator whose feasible proposals the rule accepts less often than this is suspect.
LOW_RULE_SHARE = 0.5
#: A generator whose proposals are feasible (on the table, not colliding) less often than this
#: is wasteful enough to mention.
LOW_FEASIBLE_SHARE = 0.25
#: Loss still falling: the last tenth's mean below the previous tenth's by more than this share.
STILL_FALLING = 0.03
#: Samples refined for the refined success (each is its own little scene).
REFINED_SAMPLES = 64


@dataclass
class Quality:
    success: float
    refined_success: float | None
    generation: GenerationStats | None
    loss_drop: float  # relative fall of the loss over the last tenth of the steps
    warnings: list[str] = field(default_factory=list)

    def metrics(self) -> dict[str, float]:
        out = {"success_rate": self.success, "loss_drop_last_tenth": self.loss_drop}
        if self.refined_success is not None:
            out["refined_success_rate"] = self.refined_success
        if self.generation is not None:
            out["generator_feasible_share"] = self.generation.feasible_share
            out["generator_rule_share"] = self.generation.rule_share
        return out


def loss_drop(losses: list[float]) -> float:
    """Relative fall of the mean loss from the second-last tenth of training to the last."""
    tenth = len(losses) // 10
    if tenth < 5:
        return 0.0
    before, last = np.mean(losses[-2 * tenth:-tenth]), np.mean(losses[-tenth:])
    return float((before - last) / before) if before > 0 else 0.0


def refined_success(relation: Relation, batch: RelationBatch, poses: np.ndarray,
                    limit: int = REFINED_SAMPLES, iterations: int = 60) -> float:
    """Share of the first ``limit`` denoiser samples ``poses (B, K, 3)`` of ``batch``'s shapes
    that hold after grounding's refinement of that one relation (each sample its own scene)."""
    from setitup.grounding.graph import compile_graph
    from setitup.grounding.refine import RefineSettings, refine
    from setitup.models import GroundRelation, Scene

    settings = RefineSettings(iterations=iterations, square_iterations=0)
    held = 0
    count = min(limit, len(batch))
    for i in range(count):
        real = np.flatnonzero(batch.mask[i])
        names = [f"o{j}" for j in range(len(real))]
        scene = Scene.model_validate({
            "table": batch.table.model_dump(),
            "objects": [{"name": n, "size": [float(v) for v in batch.sizes[i, j]]}
                        for n, j in zip(names, real, strict=True)]})
        ground = [GroundRelation(relation=relation.name, objects=names)]
        graph = compile_graph(scene, ground, {relation.name: relation})
        start = np.where(np.isfinite(poses[i, real]), poses[i, real], 0.0)[None]
        best, _ = refine(graph, start, settings)
        held += bool(relation.classify(batch.sizes[i:i + 1, real], best,
                                       batch.table)[0])
    return held / count if count else 0.0


def warnings(q: Quality, relation: str, steps: int, default_steps: int) -> list[str]:
    """What an author should look at, most likely cause first. ``default_steps``: the
    architecture's default (the cosine learning rate flattens the loss at the end of any run,
    so a short run is also told by its length, not only by a falling loss)."""
    out = []
    g = q.generation
    if g is not None and g.feasible and g.rule_share < LOW_RULE_SHARE:
        out.append(f"{relation}: the rule accepted only {g.rule_share:.0%} of the generator's "
                   "feasible proposals: the rule and the generator disagree (training kept "
                   "the accepted ones; propose closer to the rule, or check the rule)")
    if g is not None and g.proposed and g.feasible_share < LOW_FEASIBLE_SHARE:
        out.append(f"{relation}: only {g.feasible_share:.0%} of the generator's proposals "
                   "were on the table without collisions: the proposal places objects off "
                   "the table or on each other")
    if q.success >= WEAK_SUCCESS:
        return out
    weak = (f"{relation}: single-relation success {q.success:.1%} is below "
            f"{WEAK_SUCCESS:.0%}")
    if q.loss_drop > STILL_FALLING or steps < default_steps:
        why = (f"the loss was still falling ({q.loss_drop:.0%} over the last tenth)"
               if q.loss_drop > STILL_FALLING else
               f"{steps} steps, fewer than the architecture's default {default_steps}")
        out.append(f"{weak}; {why}: too few steps, try --steps "
                   f"{max(2 * steps, default_steps)}")
    elif q.refined_success is not None and q.refined_success >= WEAK_SUCCESS:
        out.append(f"{weak}, {q.refined_success:.0%} after refinement: the denoiser is a weak "
                   "prior that grounding's refinement rescues; the relation may fit the "
                   "architecture poorly (a thin or hollow set of poses)")
    else:
        out.append(f"{weak}, and refinement does not rescue it "
                   f"({(q.refined_success or 0):.0%}): check that the rule can be met on "
                   "the table with the generator's object sizes, and that the rule and the "
                   "generator describe the same relation")
    return out


def summary(relation: str, metrics: dict[str, float], seconds: float) -> str:
    """One line of what training measured, as ``setitup train`` prints it."""
    parts = [f"loss {metrics.get('final_loss', float('nan')):.4f}",
             f"single-relation success {metrics.get('success_rate', 0.0):.1%}"]
    if "refined_success_rate" in metrics:
        parts.append(f"{metrics['refined_success_rate']:.0%} after refinement")
    if "generator_rule_share" in metrics:
        parts.append(f"generator: {metrics['generator_feasible_share']:.0%} of proposals "
                     f"feasible, {metrics['generator_rule_share']:.0%} of those met the rule")
    return f"{relation}: {', '.join(parts)}, {seconds} s"
