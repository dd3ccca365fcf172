"""The dressing_table task family (made with `setitup add-family dressing_table` from the
paper's user-written dressing-table sketch): makeup, skincare, hair products, jewellery,
accessories, perfumes and a mirror, clustered by function, orderly within each cluster.

The data live beside this module; the Python is the case parameters (params.py), the
functionality rules (rules.py) and the offline rule planner (planner.py). The planner sorts
perfumes by size with the ``sorted`` relation of the ``setitup-sorted`` plugin.
"""

from __future__ import annotations

from typing import ClassVar

from setitup.plugin import PackagedFamily, Table, hookimpl

from . import params, planner, rules

#: The setitup plugin API this package targets (an int, or an inclusive (lowest, highest) pair).
SETITUP_PLUGIN_API = 1


class DressingTable(PackagedFamily):
    name = "dressing_table"
    aliases = ("dressing", "vanity")
    description = ("Dressing table: makeup, skincare, hair products, jewellery, accessories and "
                   "perfumes around a mirror, clustered by function and orderly within each "
                   "cluster, for a right- or left-handed user at the front edge.")
    table = Table(length=3.0, depth=1.5)
    data_package = __name__
    display_order = 40
    short_name = "Dressing"
    colour = "#a050b4"
    #: Relations from other plugins the planner uses: {relation: distribution providing it}.
    requires_relations: ClassVar[dict[str, str]] = {"sorted": "setitup-sorted"}

    parameters_model = params.DressingParameters
    infer_parameters = staticmethod(planner.parameters)
    check_rules = staticmethod(rules.functionality)
    rule_program = staticmethod(planner.dressing_table_layout)


@hookimpl
def register_task_families(register) -> None:
    register(DressingTable())
