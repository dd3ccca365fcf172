"""``setitup induce``: the family's rule template for a model (the paper's program induction),
stored as an editable text file; ``--list`` shows the stored ones."""

from __future__ import annotations

from datetime import datetime

import typer
from rich.console import Console

from setitup import api

from .common import (
    API_BASE_OPTION,
    JSON_OPTION,
    LLM_OPTION,
    MODEL_OPTION,
    NO_CACHE_OPTION,
    clean,
    emit_json,
    errors_as_messages,
    fail,
    llm_settings,
)


@errors_as_messages
def induce(
    family: str | None = typer.Option(None, "--family", "-f", help="task family or alias"),
    model: str | None = MODEL_OPTION,
    force: bool = typer.Option(False, "--force", help="induce again, replacing the stored "
                               "template (and any edits to it)"),
    list_: bool = typer.Option(False, "--list", help="list the stored templates"),
    no_cache: bool = NO_CACHE_OPTION,
    api_base: str | None = API_BASE_OPTION,
    llm_option: list[str] = LLM_OPTION,
    json_out: bool = JSON_OPTION,
) -> None:
    """Induce the rule template of a family with a language model (or show the stored one)."""
    from setitup.planning.induction import list_templates

    out = Console(highlight=False)
    if list_:
        rows = [t.model_dump(exclude={"text"}) for t in list_templates()]
        if json_out:
            emit_json(rows)
            return
        for t in rows:
            when = datetime.fromtimestamp(t["created"]).strftime("%Y-%m-%d %H:%M")
            out.print(f"{t['family']:<14} {clean(t['model']):<40} {when}  {t['path']}")
        if not rows:
            out.print("no stored rule templates (make one with setitup induce --family F "
                      "--model M)")
        return
    if not family or not model:
        fail("give --family and --model (or --list)")
    template = api.induce(family, model, force=force, cache=not no_cache,
                          llm=llm_settings(api_base, llm_option, None))
    if json_out:
        emit_json(template.model_dump())
        return
    out.print(clean(template.text))
    out.print(f"[dim]stored in {clean(template.path)} (edit it to change what the setitup "
              "planner uses)[/]")
