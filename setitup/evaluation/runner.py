"""``evaluate``: every dev case of each family, for each planner and seed, and its reports
(a Markdown table laid out like the paper's, a CSV of every run, a gallery per family)."""

from __future__ import annotations

import csv
import io
import statistics
import time
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass
from pathlib import Path

from setitup.evaluation import metrics, plots
from setitup.io import write_bytes_atomic
from setitup.llm.redact import redact


def _families() -> dict:
    from setitup.registry import get_registry

    return get_registry().families


def family_order(runs: Iterable[Run]) -> list[str]:
    """The runs' families as the families ask to be shown (``display_order``, then name)."""
    known = _families()
    return sorted({r.family for r in runs},
                  key=lambda f: (getattr(known.get(f), "display_order", 1000), f))


def _short(family: str) -> str:
    fam = _families().get(family)
    return (fam.short_name if fam is not None else "") or family


@dataclass
class Run:
    planner: str
    family: str
    case: int
    seed: int
    objects: int
    relations: int
    feasibility: float
    functionality: float
    relation_satisfaction: float | None  # None: the method proposes no relations
    seconds: float
    split: str = ""  # the case's instruction: "seen" or "novel"
    model: str = ""  # the language model of an LLM planner
    llm_calls: int = 0
    llm_cached_calls: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cost_usd: float = 0.0
    error: str = ""  # the planner failed (an unusable answer): the run scores 0


def evaluate(families: Iterable, planners: Iterable[str] = ("offline",), seeds: int = 5,
             cases: Iterable[int] | None = None, candidates: int = 16, registry=None,
             progress: Callable[[str], None] | None = None, keep: dict | None = None,
             model: str | None = None, cache: bool = True, workers: int = 1,
             ray: bool = False, address: str | None = None, time_budget: float | None = None,
             device: str = "cpu", llm=None) -> list[Run]:
    """Arrange every dev case; ``keep`` (if given) collects the seed-0 layouts for galleries.

    ``model`` is used by the planners that need a language model; with the cache on, a rerun
    asks the model nothing and reproduces the same plans. A planner error that is the model's
    fault (an answer with no usable plan) is recorded as a run scoring 0, not raised; an
    unusable model (no key, unreachable) stops the evaluation. ``workers`` > 1 or ``ray`` runs
    the (planner, family, case, seed) runs on ``setitup.executors``; the runs come back in the
    same order either way. ``llm`` (``LLMSettings``) goes to every run; its ``run`` names
    the one ledger entry every worker's calls count against, so ``--max-cost`` is shared.
    """
    from setitup.registry import get_registry

    reg = registry or get_registry()
    wanted = set(cases) if cases is not None else None
    tasks = [(planner, fam.name, case.index, seed, candidates, model, cache,
              keep is not None and seed == 0, time_budget, device, llm)
             for planner in planners for fam in families for case in fam.dev_cases()
             if wanted is None or case.index in wanted for seed in range(seeds)]
    if workers == 1 and not ray:
        from setitup.llm.session import command_session

        results = []
        with command_session():  # one rule template per family and model for the command
            for task in tasks:
                if progress:
                    progress(f"{task[0]} {task[1]} case {task[2]} seed {task[3]}")
                results.append(evaluate_run(*task, registry=reg))
    else:
        from setitup.executors import running

        order = {task[:4]: i for i, task in enumerate(tasks)}
        results = [None] * len(tasks)
        with running(workers, ray, address) as runner:
            for done, result in enumerate(runner.map(evaluate_run, tasks), 1):
                run = result[0]
                results[order[(run.planner, run.family, run.case, run.seed)]] = result
                if progress:
                    progress(f"{done}/{len(tasks)} runs ({runner.name}, {runner.workers} "
                             "workers)")
    for task, (_, kept) in zip(tasks, results, strict=True):
        if keep is not None and kept is not None:
            keep[(task[0], task[1], task[2])] = kept
    return [run for run, _ in results]


def evaluate_run(planner: str, family: str, case_index: int, seed: int, candidates: int,
                 model: str | None, cache: bool, keep: bool, time_budget: float | None = None,
                 device: str = "cpu", llm=None, registry=None):
    """One evaluation run: ``(Run, (arrangement, case) or None)``. Module level, so worker
    processes can run it."""
    from setitup.arrangement import arrange
    from setitup.errors import InvalidInputError
    from setitup.registry import get_registry

    reg = registry or get_registry()
    fam = reg.family(family)
    case = next(c for c in fam.dev_cases() if c.index == case_index)
    objects = case.scene.model_copy(update={"objects": [
        o.model_copy(update={"pose": None}) for o in case.scene.objects]})
    split = case.split.label if case.split else ""
    t0 = time.perf_counter()
    uses_model = reg.planner(planner).needs_model
    try:
        a = arrange(fam.name, case.instruction, scene=objects, planner=planner, seed=seed,
                    candidates=candidates, registry=reg, model=model if uses_model else None,
                    cache=cache, time_budget=time_budget, device=device, llm=llm)
    except InvalidInputError as exc:
        if not uses_model:
            raise
        return Run(planner, fam.name, case.index, seed, len(objects.objects), 0, 0.0, 0.0, None,
                   time.perf_counter() - t0, split, redact(model or ""),
                   error=redact(str(exc))), None
    seconds = time.perf_counter() - t0
    usage = a.plan.usage
    scene, rels, library = a.scene, a.relations, reg.relations
    # A method without relations (the end-to-end baseline) gets the overlaps the authors'
    # layout intends (plates on chargers) excepted instead.
    exempt = rels or metrics.intended_overlaps(case.scene, library)
    run = Run(planner, fam.name, case.index, seed, len(scene.objects), len(rels),
              metrics.feasibility(scene, exempt, library),
              metrics.functionality(fam, scene, case.parameters),
              metrics.relation_satisfaction(scene, rels, library) if rels else None,
              seconds, split, a.plan.model or "",
              usage.calls if usage else 0, usage.cached_calls if usage else 0,
              usage.input_tokens if usage else 0, usage.output_tokens if usage else 0,
              usage.cost_usd if usage else 0.0)
    return run, ((a, case) if keep else None)


def _cell(values: list[float | None]) -> str:
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    mean = 100 * statistics.fmean(values)
    std = 100 * statistics.pstdev(values) if len(values) > 1 else 0.0
    return f"{mean:.1f} ± {std:.1f}"


def table(runs: list[Run]) -> str:
    """Markdown: our planners' rows (mean ± std over cases and seeds) beside the numbers the
    families say were published for them (``TaskFamily.published``)."""
    fams = family_order(runs)
    head = ["Model"] + [f"Feasibility {_short(f)}" for f in fams] + [
        f"Functionality {_short(f)}" for f in fams] + [
        f"Relations {_short(f)}" for f in fams] + ["s/scene"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for planner in dict.fromkeys(r.planner for r in runs):
        mine = [r for r in runs if r.planner == planner]
        cells = [_label(planner)]
        for metric in ("feasibility", "functionality", "relation_satisfaction"):
            cells += [_cell([getattr(r, metric) for r in mine if r.family == f]) for f in fams]
        cells.append(f"{statistics.fmean(r.seconds for r in mine):.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    known = _families()
    published = {f: known[f].published() if f in known else {} for f in fams}
    for method in dict.fromkeys(m for f in fams for m in published[f]):
        cells = [f"{method} (published)"]
        for metric in ("feasibility", "functionality"):
            cells += [_published(published[f].get(method), metric) for f in fams]
        cells += ["-"] * len(fams) + ["-"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _published(numbers: dict | None, metric: str) -> str:
    if not numbers or metric not in numbers:
        return "-"
    mean, std = numbers[metric]
    return f"{mean} ± {std}"


def _label(planner: str) -> str:
    from setitup.registry import get_registry

    method = get_registry().planners.get(planner)
    if method is None or method.label is None:
        return f"setitup, {planner} planner (measured)"
    return method.label


def usage_table(runs: list[Run]) -> str:
    """Markdown: what each LLM planner's runs cost (calls, cache hits, tokens, dollars)."""
    head = ["Model", "LLM", "runs", "failed runs", "calls", "cached calls", "input tokens",
            "output tokens", "cost (USD)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for planner in dict.fromkeys(r.planner for r in runs if r.llm_calls or r.error):
        mine = [r for r in runs if r.planner == planner]
        lines.append("| " + " | ".join([
            _label(planner), ", ".join(sorted({r.model for r in mine if r.model})) or "-",
            str(len(mine)), str(sum(bool(r.error) for r in mine)),
            str(sum(r.llm_calls for r in mine)), str(sum(r.llm_cached_calls for r in mine)),
            str(sum(r.input_tokens for r in mine)), str(sum(r.output_tokens for r in mine)),
            f"{sum(r.cost_usd for r in mine):.4f}"]) + " |")
    return "\n".join(lines) + "\n" if len(lines) > 2 else ""


def generalisation_table(runs: list[Run]) -> str:
    """Markdown: functionality and feasibility on seen vs novel instructions, per family."""
    fams = family_order(runs)
    head = ["Model", "Family", "Functionality seen", "Functionality novel", "Feasibility seen",
            "Feasibility novel", "Cases seen / novel"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for planner in dict.fromkeys(r.planner for r in runs):
        for fam in fams:
            mine = [r for r in runs if r.planner == planner and r.family == fam]
            by = {lab: [r for r in mine if r.split == lab] for lab in ("seen", "novel")}
            cells = [_label(planner), fam]
            for metric in ("functionality", "feasibility"):
                cells += [_cell([getattr(r, metric) for r in by[lab]])
                          for lab in ("seen", "novel")]
            cells.append(" / ".join(str(len({r.case for r in by[lab]}))
                                    for lab in ("seen", "novel")))
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_reports(runs: list[Run], kept: dict, out: Path) -> dict[str, Path]:
    """``results.md``, ``runs.csv``, ``gallery_<family>.png`` (ours beside the authors') and,
    where matplotlib is installed (the ``plot`` extra), ``scalability.png``."""
    out.mkdir(parents=True, exist_ok=True)
    files: dict[str, bytes] = {"results.md": (
        "# setitup evaluation on the dev sets (paper test cases 1-5)\n\n" + table(runs)
        + "\n## Generalisation: seen vs novel instructions\n\n" + generalisation_table(runs)
        + (f"\n## Language-model usage\n\n{usage}" if (usage := usage_table(runs)) else "")
        ).encode()}
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(asdict(runs[0]).keys()) if runs else ["planner"])
    writer.writeheader()
    for r in runs:
        writer.writerow(asdict(r))
    files["runs.csv"] = buf.getvalue().encode()
    for fam in dict.fromkeys(k[1] for k in kept):
        files[f"gallery_{fam}.png"] = plots.gallery([v for k, v in kept.items() if k[1] == fam])
    if runs and plots.matplotlib_available():
        known = _families()
        shown = {f: (_short(f), getattr(known.get(f), "colour", "#444444"))
                 for f in family_order(runs)}
        files["scalability.png"] = plots.scalability_plot(runs, shown)
    written = {}
    for name, data in files.items():
        write_bytes_atomic(out / name, data)
        written[name] = out / name
    return written
