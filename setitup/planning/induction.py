"""Program induction: the family's rule template, written once per family + model + relation
library and kept as a readable, editable text file.

The file lives in ``<data dir>/templates/<family>/<key>.txt`` with a ``<key>.json`` beside it
(family, model, when, the inputs' hash). ``key`` hashes the induction prompt (relation library,
sketch and examples) and the model id, so a new relation plugin or a different model induces a
new template, while a person's edits to the text file are used as they are until they delete
it or run ``setitup induce --force``. Models whose answers are not cacheable (the ``script``
provider replays its answers in order) induce a new template on every run, and so does
``--no-cache``, but once per command: ``eval``, ``batch`` and ``serve`` keep what they induced
for the requests that follow (``llm.session``).

Several workers (``eval --workers N``) that need the same template induce it once: the first
takes a lock on the key, the others wait for it and read what it wrote. Both files are written
atomically under unique temporary names, the template first, so a crash leaves no metadata
pointing at nothing. A template whose answer was cut off at its token cap is used for the
plan at hand and not stored.
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from pydantic import BaseModel, ValidationError

from setitup.errors import InvalidInputError
from setitup.io import write_text_atomic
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


def template_key(family, library, model_id: str) -> str:
    payload = {"family": family.name, "model": model_id,
               "messages": prompts.induction_messages(family, library)}
    return hashlib.sha256(canonical(payload).encode()).hexdigest()[:16]


@contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive lock on ``path`` between processes (none where ``fcntl`` is missing)."""
    try:
        import fcntl
    except ImportError:  # Windows: concurrent workers may induce twice, harmlessly
        yield
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+b") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _stored(text_path: Path, meta_path: Path) -> Template | None:
    if not (text_path.exists() and meta_path.exists()):
        return None
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
        return Template(**{**meta, "path": str(text_path),
                           "text": text_path.read_text(encoding="utf-8")})
    except (OSError, ValueError, TypeError, ValidationError):
        raise InvalidInputError(
            f"{meta_path}: the rule template's metadata cannot be read; delete it (the "
            f"template {text_path.name} is kept) or run `setitup induce --force`") from None


def induce(family, library, client: LLMClient, force: bool = False) -> Template:
    """The stored template for these inputs, or a new one from the model; in a command's
    session (``llm.session``) the one it already induced, whatever the cache says."""
    from setitup.llm.session import current

    key = template_key(family, library, client.model.id)
    session = current()
    if session is not None and key in session.templates:
        return session.templates[key]
    template = _induce(family, library, client, force, key)
    if session is not None:
        session.templates[key] = template
    return template


def _induce(family, library, client: LLMClient, force: bool, key: str) -> Template:
    folder = templates_dir() / family.name
    text_path, meta_path = folder / f"{key}.txt", folder / f"{key}.json"
    # A script replays every answer in order, the template first, so it always induces anew;
    # --no-cache asks the model again.
    reuse = not force and client.cache
    if reuse and (stored := _stored(text_path, meta_path)) is not None:
        return stored
    with _locked(folder / f".{key}.lock"):
        if reuse and (stored := _stored(text_path, meta_path)) is not None:
            return stored  # another worker induced it while this one waited
        answer = client.chat(prompts.induction_messages(family, library), purpose="induction")
        meta = {"family": family.name, "model": client.model.id, "key": key,
                "created": time.time()}
        if answer.truncated:
            return Template(**meta, path="(not stored: the answer was cut off at its token "
                            "cap)", text=answer.text)
        write_text_atomic(text_path, answer.text)  # the template first: no stray metadata
        write_text_atomic(meta_path, json.dumps(meta, indent=2) + "\n")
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
