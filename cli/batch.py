"""``setitup batch``: many arrange requests from a JSON-lines file, resumable."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from setitup import batch as batches

from .common import (
    API_BASE_OPTION,
    JSON_OPTION,
    LLM_OPTION,
    MAX_COST_OPTION,
    clean,
    console,
    emit_json,
    errors_as_messages,
    fail,
    llm_settings,
    warn_plugin_errors,
)

WORKERS_OPTION = typer.Option(1, "--workers", "-w", help="local worker processes (1: run "
                              "in this process)")
RAY_OPTION = typer.Option(None, "--ray", help="run on Ray (the [ray] extra): 'local' starts a "
                          "local cluster, anything else is an address as ray.init takes it "
                          "('auto', 'ray://host:10001')")


def ray_address(value: str | None) -> tuple[bool, str | None]:
    if value is None:
        return False, None
    return True, None if value in ("", "local") else value


@errors_as_messages
def batch(
    requests: Path = typer.Argument(..., help="JSON lines: one arrange request per line "
                                    "(id, family, instruction, objects or scene, fixed, planner, "
                                    "model, api_base, seed, candidates, request, relations)"),
    out: Path = typer.Option(..., "--out", "-o", help="results folder (rerun to resume)"),
    workers: int = WORKERS_OPTION,
    ray: str | None = RAY_OPTION,
    no_render: bool = typer.Option(False, "--no-render", help="write layout.json only"),
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    max_cost: float | None = MAX_COST_OPTION,
    json_out: bool = JSON_OPTION,
) -> None:
    """Arrange every request of a batch file into OUT/<id>/, collecting OUT/results.jsonl and
    OUT/summary.csv; finished requests are skipped on a rerun. Exits 1 when a request failed,
    2 when --max-cost stopped the batch (a rerun goes on from there)."""
    warn_plugin_errors()
    settings = llm_settings(api_base, llm_option, max_cost)
    use_ray, address = ray_address(ray)
    columns = (TextColumn("batch"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TextColumn("{task.fields[last]}"))
    with Progress(*columns, console=console, transient=json_out) as bar:
        task = bar.add_task("batch", total=None, last="")

        def report(record, count, total):
            bar.update(task, completed=count, total=total,
                       last=f"{record['id']}: {record['status']}")

        result = batches.run_batch(requests, out, workers=workers, ray=use_ray,
                                   address=address, render=not no_render, progress=report,
                                   llm=settings)
    counts = result.counts
    if json_out:
        emit_json({"out": str(out), "ran": result.ran, "skipped": result.skipped,
                   "seconds": round(result.seconds, 2), "executor": result.executor,
                   "workers": result.workers, "counts": counts, "stopped": result.stopped})
    else:
        typer.echo(f"{result.ran} run, {result.skipped} already done, in "
                   f"{result.seconds:.1f} s ({result.executor}, {result.workers} worker(s)): "
                   + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())))
        typer.echo(f"results: {out / batches.RESULTS}, {out / batches.SUMMARY}")
    failed = [r for r in result.records.values() if r["status"] == "failed"]
    for record in failed[:5]:
        console.print(f"[red]failed[/] {clean(record['id'])}: {clean(record.get('error'))}",
                      highlight=False)
    if result.stopped:
        fail(f"the batch stopped: {result.stopped}")
    if failed:
        raise typer.Exit(1)
