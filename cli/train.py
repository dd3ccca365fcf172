"""``setitup train``: train relation denoisers on their synthetic generators, on the CPU."""

from __future__ import annotations

import os
import time
from pathlib import Path

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

from cli.common import console, errors_as_messages, fail
from setitup import api


def _target_dir(relation, out: Path | None) -> Path:
    if out is not None:
        return out
    shipped = relation.weights_dir()
    if shipped is not None and os.access(shipped.parent, os.W_OK):
        return shipped
    from setitup.diffusion.weights import user_weights_dir

    return user_weights_dir()


@errors_as_messages
def train(
    relation: list[str] = typer.Option([], "--relation", "-r", help="relation to train "
                                                                     "(repeatable)"),
    all_relations: bool = typer.Option(False, "--all", help="train every registered relation"),
    samples: int = typer.Option(20000, help="synthetic examples drawn from the generator"),
    steps: int | None = typer.Option(None, help="optimiser steps (default: 3500 for MLP "
                                                "denoisers, 1500 for transformers)"),
    seed: int = typer.Option(0, help="seed for data, initialisation and batches"),
    out: Path | None = typer.Option(None, help="weights folder (default: the owning plugin's "
                                               "weights/, else the user data dir)"),
) -> None:
    """Train denoisers and write safetensors + metadata where loading finds them."""
    import torch

    from setitup.diffusion import weights
    from setitup.diffusion.train import TrainSettings
    from setitup.diffusion.train import train as run

    torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    reg = api.registry()
    names = list(reg.relations) if all_relations else relation
    if not names:
        fail("name relations with --relation NAME or use --all")
    chosen = [reg.relation(n) for n in names]
    settings = TrainSettings(samples=samples, steps=steps, seed=seed)
    columns = (TextColumn("{task.description}"), BarColumn(), TextColumn("{task.fields[rate]}"),
               TextColumn("loss {task.fields[loss]}"), TimeRemainingColumn())
    started = time.perf_counter()
    with Progress(*columns, console=console) as bar:
        for rel in chosen:
            task = bar.add_task(rel.name, total=steps or 1, loss="-", rate="")
            state = {"t0": None}

            def report(step, total, loss, task=task, state=state):
                state["t0"] = state["t0"] or time.perf_counter()
                elapsed = max(time.perf_counter() - state["t0"], 1e-6)
                bar.update(task, completed=step, total=total, loss=f"{loss:.4f}",
                           rate=f"{step / elapsed:.0f} steps/s")

            model, meta = run(rel, settings, report)
            target = _target_dir(rel, out)
            weights.save(target, model, meta)
            console.print(f"{rel.name}: loss {meta.metrics['final_loss']:.4f}, single-relation "
                          f"success {meta.metrics['success_rate']:.1%}, "
                          f"{meta.training['wall_seconds']} s -> {target}")
    console.print(f"trained {len(chosen)} relation(s) in {time.perf_counter() - started:.0f} s")
