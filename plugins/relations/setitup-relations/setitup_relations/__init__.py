"""The built-in relation library of setitup: the paper's 24 spatial relations and 9 for what
people ask that the paper's cannot say (``asked``: between, away from, not on, in front of,
behind, areas kept clear, the centrelines).

Registered through the ``setitup.relations`` entry point exactly as a third-party plugin would
be. Importing this module is cheap (numpy only); trained denoisers load on first use.
"""

from __future__ import annotations

from setitup.plugin import hookimpl

from . import asked, binary, ternary, unary, variable

SETITUP_PLUGIN_API = 1


def library() -> list:
    """The 24 paper relations, in the paper's order (unary, binary, ternary, variable arity),
    then the 9 asked-for ones."""
    relations = [*unary.relations(), *binary.relations(), *ternary.relations(),
                 *variable.relations(), *asked.relations()]
    for relation in relations:
        # These violations are sums of ``relu`` hinges over pose quantities, so each can be
        # tightened: grounding aims inside it and reports its margin. The grid's is not (it
        # clusters rows and columns per scene), so it is judged at its thresholds only.
        relation.margins = relation.name != "regular_grid"
    return relations


@hookimpl
def register_relations(register) -> None:
    for relation in library():
        register(relation)
