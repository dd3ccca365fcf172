"""``setitup plugins``: every plugin distribution, what it registers, and load errors.

The table goes to stdout (it is the command's output); the exit status is 1 when a plugin
failed to load, so a plugin author's CI can run ``setitup plugins`` as a check.
"""

from __future__ import annotations

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from setitup import api

from .common import JSON_OPTION, console, emit_json, errors_as_messages


@errors_as_messages
def plugins(json_out: bool = JSON_OPTION) -> None:
    """List installed plugins: distribution, version, entry point, registrations, errors.
    Exits 1 when a plugin failed to load."""
    registry = api.registry()
    records = [p.as_dict() for p in registry.plugins]
    if json_out:
        emit_json({"plugins": records, "warnings": list(registry.warnings)})
    else:
        table = Table(title="setitup plugins")
        for col in ("distribution", "version", "group", "entry point", "registers", "status"):
            table.add_column(col)
        for r in records:
            if r["error"] is not None:
                status = f"[red]failed: {escape(r['error'])}[/]"
            elif r["warnings"]:
                status = "[yellow]" + escape("; ".join(r["warnings"])) + "[/]"
            else:
                status = "[green]ok[/]"
            shown = r["registered"][:3]
            more = len(r["registered"]) - len(shown)
            names = ", ".join(shown) + (f" (+{more} more)" if more else "") if shown else "-"
            table.add_row(r["distribution"], r["version"], r["group"], r["entry_point"],
                          names, status)
        out = Console(soft_wrap=False)
        if not out.is_terminal:  # piped: wide enough that names are not cut
            out = Console(soft_wrap=False, width=200)
        out.print(table)
        for warning in registry.warnings:
            console.print(f"[yellow]warning:[/] {escape(warning)}", highlight=False)
    failed = [r for r in records if r["error"] is not None]
    if failed:
        console.print(f"[red]{len(failed)} plugin(s) failed to load[/]")
        raise typer.Exit(1)
