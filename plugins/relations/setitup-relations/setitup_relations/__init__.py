"""The built-in relation library of setitup: the paper's 24 spatial relations.

Registered through the ``setitup.relations`` entry point exactly as a third-party plugin would
be. Importing this module is cheap (numpy only); trained denoisers load on first use.
"""

from __future__ import annotations

from setitup import hookimpl

from . import binary, ternary, unary, variable

SETITUP_PLUGIN_API = 1


def library() -> list:
    """The 24 relations, in the paper's order: unary, binary, ternary, variable arity."""
    return [*unary.relations(), *binary.relations(), *ternary.relations(), *variable.relations()]


@hookimpl
def register_relations(register) -> None:
    for relation in library():
        register(relation)
