"""``setitup eval``: the dev sets, the paper's metrics, a table beside the paper's numbers."""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

import typer
from rich.console import Console

from setitup import api

from .batch import RAY_OPTION, WORKERS_OPTION, ray_address
from .common import (
    API_BASE_OPTION,
    DEVICE_OPTION,
    LLM_OPTION,
    MAX_COST_OPTION,
    MODEL_OPTION,
    NO_CACHE_OPTION,
    TIME_BUDGET_OPTION,
    clean,
    console,
    errors_as_messages,
    llm_settings,
)


@errors_as_messages
def evaluate(
    family: str = typer.Option("all", "--family", "-f", help="all, or a family / alias"),
    planner: list[str] = typer.Option(["offline"], "--planner", "-p",
                                      help="planner(s) to evaluate (repeatable)"),
    model: str | None = MODEL_OPTION,
    no_cache: bool = NO_CACHE_OPTION,
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    max_cost: float | None = MAX_COST_OPTION,
    seeds: int = typer.Option(5, min=1, help="seeds per case"),
    case: list[int] = typer.Option([], "--case", help="only these dev case numbers"),
    candidates: int = typer.Option(16, min=1, help="layouts sampled per scene"),
    out: Path | None = typer.Option(None, "--out", help="report folder (default "
                                    "./setitup-eval/<timestamp>)"),
    workers: int = WORKERS_OPTION,
    ray: str | None = RAY_OPTION,
    time_budget: float | None = TIME_BUDGET_OPTION,
    device: str = DEVICE_OPTION,
) -> None:
    """Arrange every dev case; write results.md, runs.csv and a gallery per family."""
    from setitup.diffusion.devices import resolve

    resolve(device)  # a device this machine lacks fails here, before any run
    from setitup.evaluation.runner import evaluate as run
    from setitup.evaluation.runner import table, usage_table, write_reports

    settings = llm_settings(api_base, llm_option, max_cost)
    reg = api.registry()
    fams = list(reg.families.values()) if family == "all" else [reg.family(family)]
    kept: dict = {}
    with console.status("evaluating") as status:
        use_ray, address = ray_address(ray)
        runs = run(fams, planner, seeds, case or None, candidates, reg,
                   progress=lambda m: status.update(m), keep=kept, model=model,
                   cache=not no_cache, workers=workers, ray=use_ray, address=address,
                   time_budget=time_budget, device=device, llm=settings)
        folder = out or Path("setitup-eval") / datetime.now().strftime("%Y%m%d-%H%M%S")
        status.update("writing the report and galleries")
        written = write_reports(runs, kept, folder)
    Console(highlight=False).print(clean(table(runs)))
    usage = usage_table(runs)
    if usage:
        Console(highlight=False).print(clean(usage))
    console.print("wrote " + clean(", ".join(str(p) for p in written.values())))
