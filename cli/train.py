"""``setitup train``: train relation denoisers on their synthetic generators, on the CPU."""

from __future__ import annotations

import os
import time
from pathlib import Path

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

from setitup import api

from .batch import RAY_OPTION, WORKERS_OPTION, ray_address
from .common import DEVICE_OPTION, console, errors_as_messages, fail


@errors_as_messages
def train(
    relation: list[str] = typer.Option([], "--relation", "-r", help="relation to train "
                                                                     "(repeatable)"),
    all_relations: bool = typer.Option(False, "--all", help="train every registered relation"),
    e2e: bool = typer.Option(False, "--e2e", help="train the end-to-end diffusion baseline "
                                                  "(needs the e2e extra)"),
    samples: int = typer.Option(20000, help="synthetic examples drawn from the generator"),
    steps: int | None = typer.Option(None, help="optimiser steps (default: 7000 for MLP "
                                                "denoisers, 1500 for transformers)"),
    seed: int = typer.Option(0, help="seed for data, initialisation and batches"),
    object_counts: str | None = typer.Option(None, "--object-counts", help="variable-arity "
                                             "relations: train on exactly these object "
                                             "counts, e.g. 3,4,5"),
    out: Path | None = typer.Option(None, help="weights folder (default: the owning plugin's "
                                               "weights/, else the user data dir)"),
    workers: int = WORKERS_OPTION,
    ray: str | None = RAY_OPTION,
    device: str = DEVICE_OPTION,
) -> None:
    """Train denoisers and write safetensors + metadata where loading finds them."""
    import torch

    from setitup.diffusion import weights
    from setitup.diffusion.devices import resolve
    from setitup.diffusion.quality import summary
    from setitup.diffusion.train import TrainSettings
    from setitup.diffusion.train import train as run

    if not os.environ.get("OMP_NUM_THREADS"):  # a caller that set it keeps its own
        torch.set_num_threads(max(1, min(2, os.cpu_count() or 1)))
    resolve(device)  # a device this machine lacks fails here, before any work
    if e2e and device != "cpu":
        fail("the end-to-end baseline trains on the CPU only; leave out --device")
    reg = api.registry()
    names = list(reg.relations) if all_relations else relation
    if not names and not e2e:
        fail("name relations with --relation NAME, or use --all or --e2e")
    chosen = [reg.relation(n) for n in names]
    counts = _counts(object_counts)
    use_ray, address = ray_address(ray)
    if chosen and (workers > 1 or use_ray):
        _train_in_parallel(chosen, samples, steps, seed, counts, out, workers, use_ray,
                           address, device)
        chosen = []
    settings = TrainSettings(samples=samples, steps=steps, seed=seed, object_counts=counts,
                             device=device)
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
            target = api.weights_target(rel, out)
            weights.save(target, model, meta)
            typer.echo(f"{summary(rel.name, meta.metrics, meta.training['wall_seconds'])} "
                       f"-> {target}")
            for line in meta.warnings:
                console.print(f"[yellow]warning:[/yellow] {line}", highlight=False)
    if chosen:
        console.print(f"trained {len(chosen)} relation(s) in "
                      f"{time.perf_counter() - started:.0f} s")
    if e2e:
        _train_e2e(reg, steps, seed, out, columns)


def _train_in_parallel(chosen, samples, steps, seed, counts, out, workers, use_ray,
                       address, device="cpu") -> None:
    from setitup.diffusion.quality import summary
    from setitup.executors import running

    started = time.perf_counter()
    tasks = [(rel.name, samples, steps, seed, counts, str(out) if out else None, device)
             for rel in chosen]
    with running(workers, use_ray, address) as runner:
        console.print(f"training {len(tasks)} relation(s) on {runner.workers} {runner.name} "
                      "worker(s)")
        for done in runner.map(api.train_relation, tasks):
            typer.echo(f"{summary(done['relation'], done['metrics'], done['wall_seconds'])} "
                       f"-> {done['directory']}")
            for line in done["warnings"]:
                console.print(f"[yellow]warning:[/yellow] {line}", highlight=False)
    console.print(f"trained {len(tasks)} relation(s) in {time.perf_counter() - started:.0f} s")


def _counts(raw: str | None) -> tuple[int, ...] | None:
    if not raw:
        return None
    try:
        counts = tuple(int(part) for part in raw.split(",") if part.strip())
    except ValueError:
        fail(f"--object-counts {raw!r}: give whole numbers separated by commas, e.g. 3,4,5")
    if not counts or min(counts) < 1:
        fail(f"--object-counts {raw!r}: give positive whole numbers, e.g. 3,4,5")
    return counts


def _train_e2e(reg, steps: int | None, seed: int, out: Path | None, columns) -> None:
    from setitup.baselines.e2e import model as e2e_model
    from setitup.baselines.e2e.train import E2ETrainSettings, relation_success
    from setitup.baselines.e2e.train import train as run
    from setitup.baselines.text import default_encoder

    encoder = default_encoder()
    encoder.encode(["load the encoder before the clock starts"])
    settings = E2ETrainSettings(seed=seed, **({"steps": steps} if steps else {}))
    # The paper's baseline is trained on its 15 examples, not on a plugin family's.
    examples = [(e.instruction, e.scene) for name in e2e_model.TRAINING_FAMILIES
                for e in reg.family(name).examples()]
    with Progress(*columns, console=console) as bar:
        task = bar.add_task("e2e-diffusion", total=settings.steps, loss="-", rate="")
        t0 = time.perf_counter()

        def report(step, total, loss):
            bar.update(task, completed=step, loss=f"{loss:.4f}",
                       rate=f"{step / max(time.perf_counter() - t0, 1e-6):.0f} steps/s")

        model, record, _, _ = run(reg.relations.values(), examples, encoder, settings, report)
    console.print("measuring single-relation success of the baseline")
    success = relation_success(model, reg.relations.values(), encoder, seed=seed,
                               schedule_steps=settings.schedule_steps)
    meta = e2e_model.E2EMetadata(
        architecture=model.config, encoder=encoder.name,
        schedule={"kind": "cosine", "steps": settings.schedule_steps},
        sampling=e2e_model.SAMPLING, training=record,
        metrics={"final_loss": record["final_loss"],
                 "mean_relation_success": sum(success.values()) / len(success),
                 "relation_success": success})
    shipped = e2e_model.SHIPPED
    target = out or (shipped if os.access(shipped.parent, os.W_OK) else
                     _user_dir())
    e2e_model.save(target, model, meta)
    typer.echo(f"e2e-diffusion: loss {record['final_loss']:.4f}, mean single-relation "
               f"success {meta.metrics['mean_relation_success']:.1%}, "
               f"{record['wall_seconds']} s -> {target}")


def _user_dir() -> Path:
    from setitup.diffusion.weights import user_weights_dir

    return user_weights_dir("setitup")

