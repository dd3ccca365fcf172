"""The development request sets, loaded one way for the benchmarks and tests that read them.

Each set is a ``requests.py`` (or ``foreign_requests.py``) with a list ``R`` of ``(id,
family, request, objects, ...)``: the three foreign sets in ``../shared/requests`` and the
team's own ``benchmarks/requests/kinds``. A set whose file is missing (no ``shared/`` beside
the checkout) is left out.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

HERE = Path(__file__).resolve().parent
SHARED = HERE.parent.parent / "shared" / "requests"
KINDS = HERE / "requests" / "kinds" / "requests.py"


def set_paths(shared: Path = SHARED) -> list[Path]:
    return [shared / "foreign_requests.py", shared / "set2" / "requests.py",
            shared / "set3" / "requests.py", KINDS]


def load(path: Path) -> list[tuple[str, str, str, list[str]]]:
    """``(id, family, request, objects)`` of one set's file."""
    spec = importlib.util.spec_from_file_location(f"devset_{path.parent.name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return [(r[0], r[1], r[2], r[3]) for r in module.R]


def requests(paths: list[Path] | None = None) -> list[tuple[str, str, str, list[str]]]:
    """Every request of the sets that are there, its id prefixed by its set's folder."""
    out = []
    for path in paths or set_paths():
        if path.is_file():
            out += [(f"{path.parent.name}/{rid}", family, text, objects)
                    for rid, family, text, objects in load(path)]
    return out
