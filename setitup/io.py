"""Reading user files: JSON layout documents validated into models, with errors that name the
bad part (file, field path, value) instead of a traceback."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from setitup.errors import InvalidInputError
from setitup.models import Scene

M = TypeVar("M", bound=BaseModel)


def describe_validation_error(error: ValidationError, source: str = "input") -> str:
    """One readable line per problem: ``source: objects[2].size[0]: ... (got -1)``."""
    return describe_errors(error.errors(), source)


def describe_errors(errors: list[dict[str, Any]], source: str = "input") -> str:
    """``describe_validation_error`` of pydantic's error dicts (a server's request errors)."""
    lines = []
    for item in errors:
        path = ""
        for part in item["loc"]:
            path += f"[{part}]" if isinstance(part, int) else (f".{part}" if path else str(part))
        value = item.get("input")
        shown = json.dumps(value, default=str) if not isinstance(value, dict) else "{...}"
        if len(shown) > 60:
            shown = shown[:57] + "..."
        where = f"{path}: " if path else ""
        message = item["msg"].removeprefix("Value error, ")
        lines.append(f"{source}: {where}{message} (got {shown})")
    return "\n".join(lines)


def validate(model: type[M], data: Any, source: str = "input") -> M:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InvalidInputError(describe_validation_error(exc, source)) from None


def read_text(path: Path) -> str:
    """A user's file as UTF-8 text; one that cannot be read is one line naming it."""
    try:
        return path.read_text(encoding="utf-8")
    except OSError as exc:
        raise InvalidInputError(f"cannot read {path}: {exc.strerror or exc}") from None


def read_json(path: str | Path) -> Any:
    path = Path(path)
    text = read_text(path)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InvalidInputError(
            f"{path}: not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}"
        ) from None
    except RecursionError:
        raise InvalidInputError(f"{path}: JSON nested too deeply to be a scene") from None


def load_request(path: str | Path):
    """A request model (``setitup.request.Request``) from a JSON or YAML file (read as data,
    never run); a file holding ``setitup plan --json``'s output or a layout document gives
    its ``request``."""
    import yaml

    from setitup.request import Request

    path = Path(path)
    text = read_text(path)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        if path.suffix.lower() not in (".yaml", ".yml") and text.lstrip()[:1] in "{[":
            raise InvalidInputError(f"{path}: not valid JSON: {exc.msg} at line {exc.lineno} "
                                    f"column {exc.colno}") from None
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as err:
            mark = getattr(err, "problem_mark", None)
            where = f" at line {mark.line + 1} column {mark.column + 1}" if mark else ""
            raise InvalidInputError(f"{path}: neither JSON nor YAML{where}") from None
    if isinstance(data, dict) and isinstance(data.get("request"), dict) and "family" in data:
        data = data["request"]  # the output of plan --json, or a layout document
    if not isinstance(data, dict):
        raise InvalidInputError(f"{path}: a request is an object with people, wishes, ...; "
                                f"got {type(data).__name__}")
    return validate(Request, data, f"{path}")


def load_scene(path: str | Path) -> Scene:
    """A layout document (``{"table": ..., "objects": [...]}``) from a JSON file; an object
    given by ``"mesh": FILE`` gets its size from the mesh, the file resolved against the scene
    file's folder (``setitup.meshes.scene_data``)."""
    from setitup.meshes import scene_data

    data = read_json(path)
    if not isinstance(data, dict):
        raise InvalidInputError(f"{path}: a scene is a JSON object with 'objects', got "
                                f"{type(data).__name__}")
    data = scene_data(data, Path(path).resolve().parent, str(path))
    return validate(Scene, data, str(path))


def load_layout(path: str | Path):
    """A layout document's posed scene and its ground relations (``relations``, may be
    absent): what ``setitup arrange`` writes as ``layout.json``."""
    from setitup.models import GroundRelation

    scene = load_scene(path)
    if not scene.is_posed:
        missing = [o.name for o in scene.objects if o.pose is None]
        raise InvalidInputError(f"{path}: a layout needs a pose for every object; missing: "
                                f"{', '.join(missing)}")
    raw = read_json(path).get("relations") or []
    if not isinstance(raw, list):
        raise InvalidInputError(f"{path}: relations: a list of ground relations, got "
                                f"{type(raw).__name__}")
    relations = [validate(GroundRelation, r, f"{path}: relations[{i}]")
                 for i, r in enumerate(raw)]
    return scene, relations


def write_bytes_atomic(path: str | Path, data: bytes) -> None:
    """The one atomic writer: a temporary file of a unique name beside ``path``, then a rename,
    so an error never leaves a half-written file and two writers never share a temporary."""
    import os
    import tempfile

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text_atomic(path: str | Path, text: str) -> None:
    """``write_bytes_atomic`` for UTF-8 text."""
    write_bytes_atomic(path, text.encode("utf-8"))
