"""What every command shares: stderr console, JSON output, and one-line errors."""

from __future__ import annotations

import functools
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import typer
from rich.console import Console
from rich.markup import escape

from setitup.errors import InvalidInputError, SetItUpError
from setitup.llm.redact import printable, redact, redact_data

F = TypeVar("F", bound=Callable[..., Any])

console = Console(stderr=True)
DEBUG = {"on": False}

JSON_OPTION = typer.Option(False, "--json", help="Print one JSON document to stdout.")
DEVICE_OPTION = typer.Option("cpu", "--device", help="where the networks run: cpu, cuda "
                             "(cuda:N) or mps; cpu is the default and always works")
TIME_BUDGET_OPTION = typer.Option(
    None, "--time-budget", min=0.01, help="seconds the grounding may take; when they are spent "
    "the best layout so far is returned and the report says what was cut (default: no limit by "
    "the clock; a request that cannot be fully met gets a bounded amount of extra work)")
PLANNER_HELP = ("planner (`setitup planners list`): offline (the family's rule program, no LLM; "
                "default), setitup (the paper's LLM pipeline), llm-diffusion, direct-llm, "
                "e2e-diffusion")
MODEL_OPTION = typer.Option(None, "--model", "-m", help="language model for LLM planners: a "
                            "litellm model (gpt-4o-mini, ollama_chat/llama3.1, "
                            "openai/NAME@http://host:port/v1) or script:ANSWERS.json")
NO_CACHE_OPTION = typer.Option(False, "--no-cache", help="ask the model again instead of "
                               "answering repeated prompts from the response cache (the rule "
                               "template too)")
API_BASE_OPTION = typer.Option(None, "--api-base", help="the model's server: an "
                               "OpenAI-compatible URL (vLLM, llama.cpp, LM Studio, a proxy)")
LLM_OPTION = typer.Option([], "--llm-option", help="KEY=VALUE sent with every model call, the "
                          "value read as JSON where it parses: temperature=0, max_tokens=2048, "
                          "api_key=..., extra_headers='{\"X-Org\": \"a\"}' (repeatable; "
                          "credentials are never logged or printed)")
MAX_COST_OPTION = typer.Option(None, "--max-cost", min=0.0, help="USD: stop with a clear "
                               "message before a model call that could take this command's "
                               "spending past it (all its workers together)")


def llm_settings(api_base: str | None, options: list[str], max_cost: float | None):
    """The ``LLMSettings`` of ``--api-base``, ``--llm-option`` and ``--max-cost``."""
    from setitup.llm.settings import settings_from_cli

    return settings_from_cli(api_base, options, max_cost)


def clean(text: str) -> str:
    """Text for the terminal: credentials redacted, escapes a model may have written removed,
    rich markup escaped."""
    return escape(printable(redact(str(text))))


def print_list(title: str, columns: list[str], rows: list[list[str]]) -> None:
    """A listing on stdout (data, so ``| grep`` finds it): a header, then one line per row in
    aligned columns, whole, but for a ``description`` column, which goes last and is cut to
    the terminal's width with an ellipsis (``show`` prints it whole)."""
    import shutil

    order = [c for c in columns if c != "description"] + [c for c in columns
                                                          if c == "description"]
    cells = [[str(row[columns.index(c)]) for c in order] for row in rows]
    widths = [max([len(c)] + [len(r[i]) for r in cells]) for i, c in enumerate(order)]
    room = shutil.get_terminal_size((100, 24)).columns
    if order[-1] == "description":
        fixed = sum(widths[:-1]) + 2 * (len(order) - 1)
        widths[-1] = max(12, min(widths[-1], room - fixed))
    typer.echo(f"{title}:")
    for line in [order, *cells]:
        parts = []
        for text, width in zip(line, widths, strict=True):
            text = printable(text)
            parts.append(text if len(text) <= width else text[:width - 1] + "…")
        typer.echo("  ".join(p.ljust(w) for p, w in zip(parts, widths, strict=True)).rstrip())


def emit_json(data: Any) -> None:
    """One JSON document on stdout, every string in it redacted (JSON escapes the rest)."""
    typer.echo(json.dumps(redact_data(json.loads(json.dumps(data, default=str))), indent=2))


def fail(message: str, code: int = 2) -> None:
    console.print(f"[bold red]error:[/] {clean(message)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


def errors_as_messages(func: F) -> F:
    """Turn setitup's own errors into a one-line message and exit code 2 (``--debug``: raise)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except SetItUpError as exc:
            if DEBUG["on"]:
                raise
            fail(str(exc))
        return None

    return wrapper  # type: ignore[return-value]


def warn_plugin_errors() -> None:
    """Tell the user, on stderr, about plugins that failed to load (commands still run)."""
    from setitup.registry import get_registry

    registry = get_registry()
    texts = [f"plugin {r.distribution} ({r.entry_point}) not loaded: {r.error}"
             for r in registry.errors]
    texts += [w for r in registry.plugins if r.ok for w in r.warnings if "is not used" in w]
    texts += registry.warnings
    for text in texts:
        console.print(f"[yellow]warning:[/] {clean(text)}", highlight=False)


STRICT_OPTION = typer.Option(False, "--strict", help="exit 3 when the planner warns (words it "
                             "did not use, objects placed by fallback, counts capped)")


def understood(u: dict | None) -> str:
    """One line of what a rule planner took from the request."""
    if not u:
        return ""
    parts = []
    persons = u.get("persons") or []
    if persons:
        who = [f"{p['name']}{' (child)' if p['kind'] == 'child' else ''}"
               f"{' left-handed' if p['handedness'] == 'left' else ''}" for p in persons]
        parts.append(f"{len(persons)} {'person' if len(persons) == 1 else 'people'}: "
                     + ", ".join(who))
    if u.get("seating"):
        parts.append(f"seating {u['seating']}")
    if u.get("topics"):
        parts.append("; ".join(u["topics"]))
    if u.get("unwanted"):
        parts.append("not wanted: " + ", ".join(u["unwanted"]))
    for p in u.get("placements") or []:
        rels = ", ".join(f"{r[0]}({', '.join(r[1:])})" for r in p["relations"])
        parts.append(f"'{p['text']}' -> {rels or 'nothing'}")
    for name, role in (u.get("roles") or {}).items():
        parts.append(f"{name} as {role}")
    return "understood: " + "; ".join(parts) if parts else ""


def request_sources(request: dict | None) -> str:
    """One line of which parts of the request came from where (the prose, the request
    file, a --relation option), when more than the prose spoke."""
    if not request:
        return ""
    counts: dict[str, list[str]] = {}
    for field in ("people", "wishes", "relations"):
        for item in request.get(field) or []:
            counts.setdefault(item.get("source") or "prose", []).append(field)
    if set(counts) <= {"prose"}:
        return ""
    names = {"prose": "the prose", "request": "the request", "option": "--relation"}
    parts = []
    for source, fields in counts.items():
        one = {"people": "person", "wishes": "wish", "relations": "relation"}
        said = ", ".join(f"{fields.count(f)} {f if fields.count(f) != 1 else one[f]}"
                         for f in dict.fromkeys(fields))
        parts.append(f"{said} from {names.get(source, source)}")
    return "request: " + "; ".join(parts)


def read_request_option(path: Path | None, relations: list[str]):
    """``--request FILE`` (the request model, or None) and ``--relation``, checked: a bad
    one is one line naming it."""
    from setitup.calls import combine
    from setitup.io import load_request

    request = load_request(path) if path is not None else None
    try:
        combine(request, relations)
    except InvalidInputError as exc:
        raise InvalidInputError(str(exc).replace("request: relations", "--relation")) from None
    return request


REQUEST_OPTION = typer.Option(None, "--request", help="what is asked, said exactly: a JSON or "
                              "YAML request model (setitup schema request; the request of "
                              "plan --json). Beside --instruction its facts win; alone it is "
                              "the whole request")
RELATION_OPTION = typer.Option([], "--relation", help="NAME(a, b[, value]): a relation asked "
                               "for by name, validated against the registry and added to the "
                               "plan (repeatable), e.g. 'away_from(cup, laptop, 0.4)'")


def print_warnings(warnings: list[str]) -> None:
    for w in warnings:
        console.print(f"[yellow]warning:[/] {clean(w)}", highlight=False)
