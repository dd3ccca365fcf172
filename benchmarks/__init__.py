"""Benchmark commands: they print their figures; tests never time anything."""

from __future__ import annotations

import subprocess


def commit() -> str:
    """The short commit a benchmark's figures belong to (printed with them)."""
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
