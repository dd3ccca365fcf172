"""Trained denoiser weights: safetensors plus a JSON metadata file, never pickle.

Search order for ``<relation>.safetensors`` / ``<relation>.json``:
1. ``$SETITUP_WEIGHTS_DIR`` (if set),
2. the user data directory (``platformdirs.user_data_dir("setitup")/weights``), where
   ``setitup train`` writes when the owning package is not writable,
3. the ``weights/`` folder inside the package of the plugin that owns the relation.
Loading checks the metadata against the relation and the code (format, relation name, arity,
architecture) and the file's SHA-256, and rebuilds the network strictly from the metadata.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field, ValidationError

from setitup.diffusion.networks import Denoiser, DenoiserConfig
from setitup.errors import SetItUpError

FORMAT = "setitup-denoiser/1"


class WeightsError(SetItUpError):
    """Missing, corrupted or mismatched weights; the message says how to (re)train."""


class WeightsMetadata(BaseModel):
    format: str = FORMAT
    relation: str
    arity: dict[str, int | None]
    architecture: DenoiserConfig
    schedule: dict[str, Any]
    training: dict[str, Any] = Field(default_factory=dict)
    metrics: dict[str, float] = Field(default_factory=dict)
    sha256: str = ""
    setitup_version: str = ""


def train_command(relation: str) -> str:
    return f"setitup train --relation {relation}"


def user_weights_dir() -> Path:
    import platformdirs

    return Path(platformdirs.user_data_dir("setitup")) / "weights"


def search_path(package_dir: Path | None) -> list[Path]:
    dirs = []
    if os.environ.get("SETITUP_WEIGHTS_DIR"):
        dirs.append(Path(os.environ["SETITUP_WEIGHTS_DIR"]))
    dirs.append(user_weights_dir())
    if package_dir is not None:
        dirs.append(package_dir)
    return dirs


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write(directory: Path, name: str, module, metadata: BaseModel, tag: str) -> Path:
    """Write ``<name>.safetensors`` and ``<name>.json`` atomically (temp + rename), the
    metadata with the weights file's SHA-256 filled in. ``tag`` goes in the safetensors header.
    """
    from safetensors.torch import save_file

    directory.mkdir(parents=True, exist_ok=True)
    tensors = {k: v.detach().contiguous() for k, v in module.state_dict().items()}
    tmp_weights = directory / f".{name}.safetensors.tmp"
    tmp_meta = directory / f".{name}.json.tmp"
    try:
        # One header key: safetensors stores header metadata in a hash map, so with several keys
        # their order (and the file's SHA-256) would change from run to run.
        save_file(tensors, str(tmp_weights), metadata={"setitup": tag})
        metadata = metadata.model_copy(update={"sha256": digest(tmp_weights)})
        tmp_meta.write_text(metadata.model_dump_json(indent=2))
        os.replace(tmp_weights, directory / f"{name}.safetensors")
        os.replace(tmp_meta, directory / f"{name}.json")
    finally:
        tmp_weights.unlink(missing_ok=True)
        tmp_meta.unlink(missing_ok=True)
    return directory / f"{name}.safetensors"


def save(directory: Path, model: Denoiser, metadata: WeightsMetadata) -> Path:
    """Write a relation's ``<relation>.safetensors`` and ``<relation>.json``."""
    return write(directory, metadata.relation, model, metadata,
                 f"{FORMAT} {metadata.relation}")


def find(relation: str, package_dir: Path | None) -> Path | None:
    for directory in search_path(package_dir):
        if (directory / f"{relation}.safetensors").exists():
            return directory
    return None


def load(relation: str, arity: dict[str, int | None], package_dir: Path | None,
         schedule_steps: int | None = None) -> tuple[Denoiser, WeightsMetadata]:
    """Load and verify a relation's denoiser; raise ``WeightsError`` saying what to run."""
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    directory = find(relation, package_dir)
    hint = f"train it with `{train_command(relation)}`"
    if directory is None:
        searched = ", ".join(str(d) for d in search_path(package_dir))
        raise WeightsError(f"no trained denoiser for relation {relation!r} (searched {searched});"
                           f" {hint}")
    weights, meta_path = directory / f"{relation}.safetensors", directory / f"{relation}.json"
    try:
        metadata = WeightsMetadata.model_validate_json(meta_path.read_text())
    except (OSError, ValidationError) as exc:
        raise WeightsError(f"metadata {meta_path} for relation {relation!r} is missing or "
                           f"invalid ({type(exc).__name__}); {hint}") from None
    problems = []
    if metadata.format != FORMAT:
        problems.append(f"format {metadata.format!r} is not {FORMAT!r}")
    if metadata.relation != relation:
        problems.append(f"it is for relation {metadata.relation!r}")
    if metadata.arity != arity:
        problems.append(f"arity {metadata.arity} does not match the relation's {arity}")
    if schedule_steps is not None and metadata.schedule.get("steps") != schedule_steps:
        problems.append(f"schedule steps {metadata.schedule.get('steps')} != {schedule_steps}")
    if metadata.sha256 and digest(weights) != metadata.sha256:
        problems.append("the weights file does not match its recorded SHA-256 (corrupted?)")
    if problems:
        raise WeightsError(f"weights {weights} rejected: {'; '.join(problems)}; {hint}")
    try:
        tensors = load_file(str(weights))
        model = Denoiser(metadata.architecture)
        model.load_state_dict(tensors, strict=True)
    except (SafetensorError, RuntimeError, OSError) as exc:
        first = str(exc).splitlines()[0][:200]
        raise WeightsError(f"weights {weights} for relation {relation!r} do not load: {first}; "
                           f"{hint}") from None
    model.eval()
    return model, metadata
