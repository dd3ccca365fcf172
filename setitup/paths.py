"""Where setitup keeps per-user state: the LLM response cache, the exchange log and induced
rule templates. ``$SETITUP_CACHE_DIR`` and ``$SETITUP_DATA_DIR`` override the platform's user
folders (tests point them at temporary directories)."""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir() -> Path:
    raw = os.environ.get("SETITUP_CACHE_DIR")
    if raw:
        return Path(raw)
    import platformdirs

    return Path(platformdirs.user_cache_dir("setitup"))


def data_dir() -> Path:
    raw = os.environ.get("SETITUP_DATA_DIR")
    if raw:
        return Path(raw)
    import platformdirs

    return Path(platformdirs.user_data_dir("setitup"))
