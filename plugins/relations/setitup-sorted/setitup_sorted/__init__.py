"""The sorted and sorted_descending relations: a setitup plugin (made with `setitup add-relation`).

Registering must stay cheap: this module imports numpy and ``setitup.plugin`` only; the trained
denoiser (torch) loads from ``weights/`` the first time the sampler needs it.
"""

from __future__ import annotations

from setitup.plugin import hookimpl

from .relation import Sorted

#: The setitup plugin API this package targets (an int, or an inclusive (lowest, highest) pair).
SETITUP_PLUGIN_API = 1


@hookimpl
def register_relations(register) -> None:
    register(Sorted())
    register(Sorted(descending=True))
