"""The baseline's training set, as in the paper: synthetic single-relation scenes, each with a
text description of its relation as the language, plus the families' training examples with
their instructions.

Synthetic objects are anonymous, so they are named ``object 1`` ... and the description says
which is which ("left of (object 1, object 2): Object 1 is immediately to the left ...").
Texts and names are kept as vocabularies; the encoder embeds each distinct string once.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import torch

from setitup.diffusion.encoding import encode_poses, encode_sizes
from setitup.models import Scene, Table
from setitup.relation import Relation

_ARGUMENT = {"obj": "Obj_A", "obj_a": "Obj_A", "obj_b": "Obj_B", "axis_obj": "Axis_obj"}


def object_name(name: str) -> str:
    """What the name encoder reads for an object: its name in words (``dinner plate 2``).

    The name, not the category: two forks with one embedding would be two identical tokens,
    and the network would put them on the same spot."""
    return name.replace("_", " ").strip()


def describe(relation: Relation, count: int) -> str:
    """The language of a synthetic scene of ``relation`` over objects 1..``count``."""
    info = relation.info
    labels = [f"object {i + 1}" for i in range(count)]
    text = info.description
    if info.arity.is_fixed:
        for arg, label in zip(info.argument_names, labels, strict=False):
            token = _ARGUMENT.get(arg.lower(), arg)
            text = re.sub(rf"\b{re.escape(token)}\b", label.capitalize(), text)
        args = ", ".join(labels)
    else:
        args = f"{labels[0]} to {labels[-1]}"
    return f"{info.name.replace('_', ' ')} ({args}): {text}"


@dataclass
class E2EData:
    """Padded tensors of every training scene and the vocabularies they index."""

    poses: torch.Tensor  # (N, K, 4) encoded
    shapes: torch.Tensor  # (N, K, 2) encoded
    names: torch.Tensor  # (N, K) long, into ``name_vocab``
    texts: torch.Tensor  # (N,) long, into ``text_vocab``
    mask: torch.Tensor  # (N, K) bool
    scene_level: torch.Tensor  # (N,) bool: a family's training example, not synthetic
    name_vocab: list[str]
    text_vocab: list[str]

    def __len__(self) -> int:
        return len(self.texts)


class _Builder:
    def __init__(self, max_objects: int):
        self.k = max_objects
        self.rows: list[tuple[np.ndarray, np.ndarray, list[str], str, bool, Table]] = []

    def add(self, sizes, poses, names, text, scene_level, table):
        if len(names) > self.k:
            raise ValueError(f"a training scene has {len(names)} objects; the end-to-end "
                             f"model takes at most {self.k}")
        self.rows.append((np.asarray(sizes), np.asarray(poses), list(names), text,
                          scene_level, table))

    def build(self) -> E2EData:
        name_vocab = sorted({n for r in self.rows for n in r[2]})
        text_vocab = sorted({r[3] for r in self.rows})
        name_id = {n: i for i, n in enumerate(name_vocab)}
        text_id = {t: i for i, t in enumerate(text_vocab)}
        n, k = len(self.rows), self.k
        poses, shapes = torch.zeros(n, k, 4), torch.zeros(n, k, 2)
        names, mask = torch.zeros(n, k, dtype=torch.long), torch.zeros(n, k, dtype=torch.bool)
        for i, (sz, ps, nm, _, _, table) in enumerate(self.rows):
            m = len(nm)
            poses[i, :m] = encode_poses(ps, table.length, table.depth)
            shapes[i, :m] = encode_sizes(sz, table.length, table.depth)
            names[i, :m] = torch.tensor([name_id[x] for x in nm])
            mask[i, :m] = True
        texts = torch.tensor([text_id[r[3]] for r in self.rows], dtype=torch.long)
        level = torch.tensor([r[4] for r in self.rows], dtype=torch.bool)
        return E2EData(poses, shapes, names, texts, mask, level, name_vocab, text_vocab)


def training_data(relations: Iterable[Relation], examples: Iterable[tuple[str, Scene]],
                  per_relation: int, seed: int, max_objects: int = 16,
                  table: Table | None = None) -> E2EData:
    """``per_relation`` synthetic scenes of every relation (objects capped at ``max_objects``)
    and every ``(instruction, posed scene)`` example."""
    table = table or Table()
    builder = _Builder(max_objects)
    for offset, relation in enumerate(relations):
        batch = relation.generate(per_relation, seed=seed + 7919 * offset, table=table)
        for sizes, poses, mask in zip(batch.sizes, batch.poses, batch.mask, strict=True):
            m = int(mask.sum())
            if m > max_objects:
                continue
            names = [f"object {i + 1}" for i in range(m)]
            builder.add(sizes[:m], poses[:m], names, describe(relation, m), False, table)
    for instruction, scene in examples:
        builder.add([o.size for o in scene.objects], scene.poses(),
                    [object_name(o.name) for o in scene.objects], instruction, True,
                    scene.table)
    return builder.build()
