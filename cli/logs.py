"""``setitup logs list|show``: every language-model exchange the planners made (keys are never
logged)."""

from __future__ import annotations

import json
from datetime import datetime

import typer
from rich.console import Console

from .common import JSON_OPTION, clean, emit_json, errors_as_messages, fail

app = typer.Typer(help="Logged language-model exchanges.", no_args_is_help=True)


@app.command("list")
@errors_as_messages
def list_logs(
    limit: int = typer.Option(20, "--limit", "-n", min=1, help="newest N exchanges"),
    model: str | None = typer.Option(None, "--model", "-m", help="only this model id"),
    json_out: bool = JSON_OPTION,
) -> None:
    """The newest exchanges: id, time, model, purpose, cached, tokens, cost."""
    from setitup.llm.store import Store

    rows = Store().logs(limit, model)
    if json_out:
        emit_json(rows)
        return
    out = Console(highlight=False)
    for r in rows:
        when = datetime.fromtimestamp(r["created"]).strftime("%Y-%m-%d %H:%M:%S")
        status = "error" if r["error"] else ("cached" if r["cached"] else "asked")
        out.print(f"{r['id']:>5} {when} {clean(r['model']):<36} {clean(r['purpose'] or ''):<14}"
                  f" {status:<6} {r['input_tokens']}+{r['output_tokens']} tok "
                  f"${r['cost_usd'] or 0:.4f}")
    if not rows:
        out.print("no logged exchanges")


@app.command("show")
@errors_as_messages
def show_log(entry: int = typer.Argument(..., help="exchange id from `setitup logs list`"),
             json_out: bool = JSON_OPTION) -> None:
    """One exchange in full: the messages sent and the answer (or the error)."""
    from setitup.llm.store import Store

    row = Store().log_entry(entry)
    if row is None:
        fail(f"no logged exchange {entry}")
    if json_out:
        emit_json(row)
        return
    out = Console(highlight=False)
    out.print(f"[bold]#{row['id']}[/] {clean(row['model'])} ({clean(row['purpose'] or '')}), "
              f"{'cached' if row['cached'] else 'asked'}, {row['seconds']:.2f}s")
    for m in json.loads(row["messages"]):
        out.print(f"\n[bold]{m['role']}:[/]\n{clean(m['content'])}")
    if row["error"]:
        out.print(f"\n[bold red]error:[/] {clean(row['error'])}")
    else:
        out.print(f"\n[bold]answer:[/]\n{clean(row['response'] or '')}")
