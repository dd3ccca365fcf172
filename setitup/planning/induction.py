"""Program induction: the family's rule template, written once per family + model + relation
library and kept as a readable, editable text file.

The file lives in ``<data dir>/templates/<family>/<key>.txt`` with a ``<key>.json`` beside it
(family, model, when, the inputs' hash). ``key`` hashes the induction prompt (relation library,
sketch and examples) and the model id, so a new relation plugin or a different model induces a
new template, while a person's edits to the text file are used as they are until they delete
it or run ``setitup induce --force``. Models whose answers are not cacheable (the ``script``
provider replays its answers in order) induce a new template on every run.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from pathlib import Path

from pydantic import BaseModel

from setitup.llm.client import LLMClient
from setitup.llm.store import canonical
from setitup.paths import data_dir
from setitup.planning import prompts


class Template(BaseModel):
    family: str
    model: str
    key: str
    created: float
    path: str
    text: str = ""


def templates_dir() -> Path:
    return data_dir() / "templates"


def template_key(family, catalog, model_id: str) -> str:
    payload = {"family": family.name, "model": model_id,
               "messages": prompts.induction_messages(family, catalog)}
    return hashlib.sha256(canonical(payload).encode()).hexdigest()[:16]


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def induce(family, catalog, client: LLMClient, force: bool = False) -> Template:
    """The stored template for these inputs, or a new one from the model."""
    key = template_key(family, catalog, client.model.id)
    folder = templates_dir() / family.name
    text_path, meta_path = folder / f"{key}.txt", folder / f"{key}.json"
    # A script replays every answer in order, the template first, so it always induces anew.
    reuse = not force and client.model.cacheable
    if reuse and text_path.exists() and meta_path.exists():
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
        return Template(**{**meta, "path": str(text_path),
                           "text": text_path.read_text(encoding="utf-8")})
    answer = client.chat(prompts.induction_messages(family, catalog), purpose="induction")
    meta = {"family": family.name, "model": client.model.id, "key": key,
            "created": time.time()}
    _write(text_path, answer.text)  # the template first: a crash leaves no metadata
    _write(meta_path, json.dumps(meta, indent=2) + "\n")
    return Template(**meta, path=str(text_path), text=answer.text)


def list_templates() -> list[Template]:
    out = []
    root = templates_dir()
    for meta_path in sorted(root.glob("*/*.json")) if root.exists() else []:
        text_path = meta_path.with_suffix(".txt")
        if not text_path.exists():
            continue
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            out.append(Template(**meta, path=str(text_path)))
        except (ValueError, TypeError):
            continue
    return out
