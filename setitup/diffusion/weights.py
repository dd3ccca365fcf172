"""Trained denoiser weights: safetensors plus a JSON metadata file, never pickle.

Weights belong to the distribution that registers the relation. Search order for
``<relation>.safetensors`` / ``<relation>.json`` of a relation from distribution ``D``:
1. ``$SETITUP_WEIGHTS_DIR/D/`` (if the variable is set),
2. the user data directory's ``weights/D/`` (``$SETITUP_DATA_DIR`` or platformdirs), where
   ``setitup train`` writes when the owning package is not writable,
3. the ``weights/`` folder inside the package of the plugin that owns the relation.
The override folders are per distribution, so a plugin never loads another's weights for a
relation of the same name. Loading checks the metadata against the relation and the code (format,
relation name, arity, architecture, distribution when recorded) and the file's SHA-256, and
rebuilds the network strictly from the metadata.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field, ValidationError

from setitup.diffusion.locations import find, search_path
from setitup.diffusion.networks import Denoiser, DenoiserConfig
from setitup.errors import SetItUpError
from setitup.io import write_bytes_atomic, write_text_atomic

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
    #: What training found worth a look (``diffusion.quality.warnings``): weak success and
    #: its likely cause, a generator that disagrees with the rule.
    warnings: list[str] = Field(default_factory=list)
    sha256: str = ""
    setitup_version: str = ""
    #: The distribution whose relation these weights are for ("" in files written before 0.2).
    distribution: str = ""


def train_command(relation: str) -> str:
    return f"setitup train --relation {relation}"


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write(directory: Path, name: str, module, metadata: BaseModel, tag: str) -> Path:
    """Write ``<name>.safetensors`` and ``<name>.json`` atomically (temp + rename), the
    metadata with the weights file's SHA-256 filled in. ``tag`` goes in the safetensors header.
    """
    from safetensors.torch import save

    tensors = {k: v.detach().contiguous() for k, v in module.state_dict().items()}
    # One header key: safetensors stores header metadata in a hash map, so with several keys
    # their order (and the file's SHA-256) would change from run to run.
    data = save(tensors, metadata={"setitup": tag})
    metadata = metadata.model_copy(update={"sha256": hashlib.sha256(data).hexdigest()})
    # the weights first, so a crash leaves no metadata describing weights that are not there
    write_bytes_atomic(directory / f"{name}.safetensors", data)
    write_text_atomic(directory / f"{name}.json", metadata.model_dump_json(indent=2))
    return directory / f"{name}.safetensors"


def save(directory: Path, model: Denoiser, metadata: WeightsMetadata) -> Path:
    """Write a relation's ``<relation>.safetensors`` and ``<relation>.json``."""
    return write(directory, metadata.relation, model, metadata,
                 f"{FORMAT} {metadata.relation}")


def load(relation: str, arity: dict[str, int | None], package_dir: Path | None,
         schedule_steps: int | None = None, distribution: str | None = None
         ) -> tuple[Denoiser, WeightsMetadata]:
    """Load and verify a relation's denoiser; raise ``WeightsError`` saying what to run."""
    import torch
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    directory = find(relation, package_dir, distribution)
    hint = f"train it with `{train_command(relation)}`"
    if directory is None:
        searched = ", ".join(str(d) for d in search_path(package_dir, distribution))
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
    if distribution and metadata.distribution and metadata.distribution != distribution:
        problems.append(f"they were trained for distribution {metadata.distribution!r}, the "
                        f"relation comes from {distribution!r}")
    if metadata.arity != arity:
        problems.append(f"arity {metadata.arity} does not match the relation's {arity}")
    if schedule_steps is not None and metadata.schedule.get("steps") != schedule_steps:
        problems.append(f"schedule steps {metadata.schedule.get('steps')} != {schedule_steps}")
    if metadata.sha256 and digest(weights) != metadata.sha256:
        problems.append("the weights file does not match its recorded SHA-256 (corrupted?)")
    if problems:
        raise WeightsError(f"weights {weights} rejected: {'; '.join(problems)}; {hint}")
    try:
        # The file is memory-mapped and its tensors become the parameters as they are
        # (``assign``); the network is built on the meta device, so no random initialisation
        # is computed only to be overwritten.
        tensors = load_file(str(weights))
        with torch.device("meta"):
            model = Denoiser(metadata.architecture)
        model.load_state_dict(tensors, strict=True, assign=True)
    except (SafetensorError, RuntimeError, OSError) as exc:
        first = str(exc).splitlines()[0][:200]
        raise WeightsError(f"weights {weights} for relation {relation!r} do not load: {first}; "
                           f"{hint}") from None
    model.eval()
    return model, metadata
