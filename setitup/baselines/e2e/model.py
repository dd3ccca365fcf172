"""The trained end-to-end baseline: its weights (safetensors + metadata, never pickle), drawing
poses, and ``arrange`` producing an ``Arrangement`` like the relation-based pipeline's.

Weights are looked up like the relations' (``$SETITUP_WEIGHTS_DIR``, the user data directory,
then the ``weights/`` folder shipped in this package) and checked against the code and the
encoder before use.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, Field, ValidationError

from setitup.baselines.e2e.data import object_name
from setitup.baselines.e2e.network import E2EConfig
from setitup.baselines.text import SentenceEncoder, default_encoder
from setitup.diffusion import weights as weight_files
from setitup.errors import InvalidInputError
from setitup.models import Scene

NAME = "e2e_diffusion"
FORMAT = "setitup-e2e-diffusion/1"
PLANNER = "e2e-diffusion"
SHIPPED = Path(__file__).resolve().parent / "weights"
TRAIN_COMMAND = "setitup train --e2e"
#: The families whose 15 training examples the shipped weights learned from (the paper's).
TRAINING_FAMILIES = ("study_desk", "coffee_table", "dining_table")


class E2EMetadata(BaseModel):
    format: str = FORMAT
    architecture: E2EConfig
    encoder: str
    schedule: dict[str, Any]
    sampling: dict[str, float] = Field(default_factory=dict)
    training: dict[str, Any] = Field(default_factory=dict)
    metrics: dict[str, Any] = Field(default_factory=dict)
    sha256: str = ""
    setitup_version: str = ""


#: How the baseline samples: the relation denoisers' single-network settings (50 levels,
#: temperature 0.5, the last 20% noiseless), so the comparison is of models, not samplers.
SAMPLING = {"levels": 50, "temperature": 0.5, "quiet": 0.2}


def save(directory: Path, model, metadata: E2EMetadata) -> Path:
    return weight_files.write(directory, NAME, model, metadata, FORMAT)


def load(encoder: SentenceEncoder, directory: Path | None = None):
    """The shipped (or retrained) network and its metadata; ``WeightsError`` says what to run."""
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    from setitup.baselines.e2e.network import LanguageConditionedDenoiser

    dirs = [directory] if directory else weight_files.search_path(SHIPPED, "setitup")
    found = next((d for d in dirs if (d / f"{NAME}.safetensors").exists()), None)
    hint = f"train it with `{TRAIN_COMMAND}`"
    if found is None:
        raise weight_files.WeightsError(
            f"no trained end-to-end baseline (searched {', '.join(map(str, dirs))}); {hint}")
    path, meta_path = found / f"{NAME}.safetensors", found / f"{NAME}.json"
    try:
        meta = E2EMetadata.model_validate_json(meta_path.read_text())
    except (OSError, ValidationError) as exc:
        raise weight_files.WeightsError(f"metadata {meta_path} is missing or invalid "
                                        f"({type(exc).__name__}); {hint}") from None
    problems = []
    if meta.format != FORMAT:
        problems.append(f"format {meta.format!r} is not {FORMAT!r}")
    if meta.encoder != encoder.name:
        problems.append(f"trained on embeddings of {meta.encoder!r}, not {encoder.name!r}")
    if meta.sha256 and weight_files.digest(path) != meta.sha256:
        problems.append("the weights file does not match its recorded SHA-256 (corrupted?)")
    if problems:
        raise weight_files.WeightsError(f"weights {path} rejected: {'; '.join(problems)}; "
                                        f"{hint}")
    try:
        model = LanguageConditionedDenoiser(meta.architecture)
        model.load_state_dict(load_file(str(path)), strict=True)
    except (SafetensorError, RuntimeError, OSError) as exc:
        raise weight_files.WeightsError(f"weights {path} do not load: "
                                        f"{str(exc).splitlines()[0][:200]}; {hint}") from None
    model.eval()
    return model, meta


def sample_poses(model, sizes: np.ndarray, names: list[str], text: str,
                 encoder: SentenceEncoder, table, seed: int = 0, samples: int = 1,
                 levels: int = 50, temperature: float = 0.5, quiet: float = 0.2,
                 schedule_steps: int = 1500) -> np.ndarray:
    """``(samples, N, 3)`` poses for objects of ``sizes (N, 2)`` called ``names``."""
    import torch

    from setitup.diffusion.encoding import decode_poses, encode_sizes
    from setitup.diffusion.sampling import reverse_process
    from setitup.diffusion.schedule import Schedule

    n = len(sizes)
    if n > model.config.objects:
        raise InvalidInputError(f"the end-to-end baseline takes at most {model.config.objects} "
                                f"objects; this scene has {n}")
    shapes = encode_sizes(sizes, table.length, table.depth)[None].expand(samples, -1, -1)
    name_emb = torch.as_tensor(encoder.encode(names))[None].expand(samples, -1, -1)
    text_emb = torch.as_tensor(encoder.encode([text])).expand(samples, -1)
    mask = torch.ones(samples, n, dtype=torch.bool)
    schedule = Schedule.cosine(schedule_steps).respaced(levels)
    gen = torch.Generator().manual_seed(seed)
    feats = reverse_process(lambda x, t: model(x, shapes, name_emb, text_emb, t, mask),
                            schedule, (samples, n, 4), gen, temperature, quiet)
    return decode_poses(feats, table.length, table.depth)


_loaded: dict[str, Any] = {}


def plan(family, instruction: str, scene: Scene, seed: int = 0,
         encoder: SentenceEncoder | None = None):
    """The baseline as a planner: a ``Plan`` whose poses come straight from the network (it
    proposes no relations, so grounding is skipped)."""
    from setitup.models import Plan, Pose

    encoder = encoder or default_encoder()
    t0 = time.perf_counter()
    if encoder.name not in _loaded:
        _loaded[encoder.name] = load(encoder)
    model, meta = _loaded[encoder.name]
    encoder.encode([instruction])  # loads the encoder on first use; counted as loading
    load_seconds = time.perf_counter() - t0
    t1 = time.perf_counter()
    sampling = {**SAMPLING, **meta.sampling}
    poses = sample_poses(model, np.array([o.size for o in scene.objects]),
                         [object_name(o.name) for o in scene.objects], instruction,
                         encoder, scene.table, seed, 1, int(sampling["levels"]),
                         sampling["temperature"], sampling["quiet"],
                         int(meta.schedule.get("steps", 1500)))[0]
    return Plan(family=family.name, planner=PLANNER, instruction=instruction, scene=scene,
                relations=[],
                poses={o.name: Pose(x=float(p[0]), y=float(p[1]), theta=float(p[2]))
                       for o, p in zip(scene.objects, poses, strict=True)},
                notes=["end-to-end diffusion baseline: poses straight from the instruction "
                       "and object shapes, no relations",
                       f"loading {load_seconds:.2f}s, sampling "
                       f"{time.perf_counter() - t1:.2f}s"])
