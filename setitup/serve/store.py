"""The server's recent layouts and their renders: one store, safe across threads.

Why a lock: layouts are added on the event loop (``POST /arrange``) and read by the plain
``def`` routes, which FastAPI runs in a thread pool. A dict checked and then indexed there
could lose the entry in between to an eviction on the loop (a 500).
"""

from __future__ import annotations

import threading
import uuid
from collections import OrderedDict
from typing import Any

#: The renders a layout may have (``GET /layouts/{id}/{view}.png``).
VIEWS = ("topdown", "render")


class LayoutStore:
    """The last ``capacity`` layout documents by id, with their renders once made."""

    def __init__(self, capacity: int, preload: dict[str, dict[str, Any]] | None = None):
        self.capacity = capacity
        self._lock = threading.Lock()
        self._layouts: OrderedDict[str, dict[str, Any]] = OrderedDict(preload or {})
        self._renders: dict[tuple[str, str], bytes] = {}

    def add(self, document: dict[str, Any]) -> str:
        """Keep ``document``; its new id. The oldest layouts (and renders) past the capacity
        are dropped."""
        layout_id = uuid.uuid4().hex[:12]
        with self._lock:
            self._layouts[layout_id] = document
            while len(self._layouts) > self.capacity:
                old, _ = self._layouts.popitem(last=False)
                for view in VIEWS:
                    self._renders.pop((old, view), None)
        return layout_id

    def get(self, layout_id: str) -> dict[str, Any] | None:
        with self._lock:
            return self._layouts.get(layout_id)

    def render(self, layout_id: str, view: str) -> bytes | None:
        with self._lock:
            return self._renders.get((layout_id, view))

    def keep_render(self, layout_id: str, view: str, png: bytes) -> None:
        """Keep a render, unless its layout was dropped meanwhile."""
        with self._lock:
            if layout_id in self._layouts:
                self._renders[(layout_id, view)] = png

    def __len__(self) -> int:
        with self._lock:
            return len(self._layouts)
