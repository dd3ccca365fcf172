"""``setitup plugins``: every plugin distribution, what it registers, and load errors."""

from __future__ import annotations

from rich.table import Table

from cli.common import JSON_OPTION, console, emit_json, errors_as_messages
from setitup import api


@errors_as_messages
def plugins(json_out: bool = JSON_OPTION) -> None:
    """List installed plugins: distribution, version, entry point, registrations, errors."""
    records = [p.as_dict() for p in api.registry().plugins]
    if json_out:
        emit_json(records)
        return
    table = Table(title="setitup plugins")
    for col in ("distribution", "version", "group", "entry point", "registers", "status"):
        table.add_column(col)
    for r in records:
        status = "[green]ok[/]" if r["error"] is None else f"[red]{r['error']}[/]"
        shown = r["registered"][:3]
        more = len(r["registered"]) - len(shown)
        names = ", ".join(shown) + (f" (+{more} more)" if more else "") if shown else "-"
        table.add_row(r["distribution"], r["version"], r["group"], r["entry_point"],
                      names, status)
    console.print(table)
