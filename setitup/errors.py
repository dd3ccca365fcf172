"""Errors the framework raises on purpose.

Every error a user can cause derives from ``SetItUpError`` so the CLI can print it as one line
(no traceback) and exit non-zero, while real bugs still surface with a traceback.
"""

from __future__ import annotations


class SetItUpError(Exception):
    """An error caused by input, configuration or a plugin, not by a bug in setitup."""


class UnknownNameError(SetItUpError, KeyError):
    """A relation, family or provider name that no loaded plugin registers."""

    def __init__(self, kind: str, name: str, known: list[str]):
        self.kind, self.name, self.known = kind, name, known
        listing = ", ".join(known) if known else "none are loaded"
        plural = kind[:-1] + "ies" if kind.endswith("y") else kind + "s"
        super().__init__(f"unknown {kind} {name!r}; known {plural}: {listing}")

    def __str__(self) -> str:  # KeyError would otherwise quote the message
        return self.args[0]


class PluginError(SetItUpError):
    """A plugin failed to load or register (raised only in strict mode or on name clashes)."""


class DuplicateNameError(PluginError):
    """Two plugins registered the same name for the same extension point."""


class InvalidInputError(SetItUpError):
    """A user file or LLM answer that does not validate; the message names the bad part."""
