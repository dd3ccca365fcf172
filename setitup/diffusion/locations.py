"""Where a relation's weights are: per owning distribution, overrides before the package's own
(the search order is in ``setitup.diffusion.weights``). No torch here, so listing commands can
say whether a relation is trained without loading a network."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any


def user_weights_dir(distribution: str | None = None) -> Path:
    from setitup.paths import data_dir

    root = data_dir() / "weights"
    return root / distribution if distribution else root


def search_path(package_dir: Path | None, distribution: str | None = None) -> list[Path]:
    dirs = []
    if distribution:
        if os.environ.get("SETITUP_WEIGHTS_DIR"):
            dirs.append(Path(os.environ["SETITUP_WEIGHTS_DIR"]) / distribution)
        dirs.append(user_weights_dir(distribution))
    if package_dir is not None:
        dirs.append(package_dir)
    return dirs


def find(relation: str, package_dir: Path | None, distribution: str | None = None
         ) -> Path | None:
    for directory in search_path(package_dir, distribution):
        if (directory / f"{relation}.safetensors").exists():
            return directory
    return None




def describe(relation: str, package_dir: Path | None, distribution: str | None = None
             ) -> dict[str, Any]:
    """What ``relations show`` reports of a relation's weights: where they load from, when
    and how they were trained, and the single-relation success measured after training."""
    directory = find(relation, package_dir, distribution)
    searched = [str(d) for d in search_path(package_dir, distribution)]
    if directory is None:
        return {"trained": False, "searched": searched}
    out: dict[str, Any] = {"trained": True, "directory": str(directory), "searched": searched}
    try:
        meta = json.loads((directory / f"{relation}.json").read_text())
    except (OSError, ValueError) as exc:
        return {**out, "problem": f"metadata unreadable ({type(exc).__name__})"}
    training = meta.get("training") or {}
    metrics = meta.get("metrics") or {}
    return {**out, "architecture": (meta.get("architecture") or {}).get("kind"),
            "trained_at": training.get("trained_at"), "samples": training.get("samples"),
            "steps": training.get("steps"), "seed": training.get("seed"),
            "object_counts": training.get("object_counts"),
            "wall_seconds": training.get("wall_seconds"),
            "success_rate": metrics.get("success_rate"),
            "final_loss": metrics.get("final_loss"),
            "distribution": meta.get("distribution") or None}
