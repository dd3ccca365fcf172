"""Build docs/cli.md, the CLI reference, from the live Typer app's ``--help``.

``python scripts/cli_reference.py`` writes docs/cli.md; ``python scripts/cli_reference.py
--check`` writes nothing and exits 1 with a one-line message when docs/cli.md differs from
what it would write (tests/test_cli_reference.py runs the same comparison).

Every command and sub-command is invoked with ``--help`` through ``typer.testing.CliRunner``,
as ``setitup ...``, at a fixed width of 100 columns with colour and terminal detection off, so
the page is the same on every machine: no paths, no timestamps, no ANSI codes. Sections follow
the order ``setitup --help`` lists the commands in; hidden commands are left out.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import typer
import typer.rich_utils
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "cli.md"
PROG = "setitup"
WIDTH = 100
#: The environment every ``--help`` runs in: a fixed width, no colour, no terminal.
ENV = {"COLUMNS": str(WIDTH), "LINES": "50", "NO_COLOR": "1", "TERM": "dumb",
       "FORCE_COLOR": None, "PY_COLORS": None, "GITHUB_ACTIONS": None,
       "TERMINAL_WIDTH": None}

HEADER = f"""# Command-line reference

Generated from the `--help` of every command by `python scripts/cli_reference.py` (at
{WIDTH} columns); do not edit by hand. `python scripts/cli_reference.py --check` and
`tests/test_cli_reference.py` fail when this page and the CLI disagree.
"""


@contextmanager
def _plain_rich() -> Iterator[None]:
    """Typer reads its Rich settings from the environment once, at import: pin them here."""
    names = ("FORCE_TERMINAL", "COLOR_SYSTEM", "MAX_WIDTH")
    saved = {name: getattr(typer.rich_utils, name) for name in names}
    typer.rich_utils.FORCE_TERMINAL = False
    typer.rich_utils.COLOR_SYSTEM = None
    typer.rich_utils.MAX_WIDTH = WIDTH
    try:
        yield
    finally:
        for name, value in saved.items():
            setattr(typer.rich_utils, name, value)


def command_paths(app: typer.Typer) -> list[tuple[str, ...]]:
    """Every visible command path, the root ``()`` first, in the order ``--help`` lists them."""
    root = typer.main.get_command(app)
    paths: list[tuple[str, ...]] = []

    def walk(command: typer.core.TyperCommand | typer.core.TyperGroup,
             path: tuple[str, ...]) -> None:
        paths.append(path)
        if isinstance(command, typer.core.TyperGroup):
            ctx = typer.Context(command, info_name=PROG)
            for name in command.list_commands(ctx):
                sub = command.get_command(ctx, name)
                if sub is not None and not sub.hidden:
                    walk(sub, (*path, name))

    walk(root, ())
    return paths


def help_text(app: typer.Typer, path: tuple[str, ...]) -> str:
    """``setitup PATH --help`` as plain text, trailing spaces removed."""
    with _plain_rich():
        result = CliRunner().invoke(app, [*path, "--help"], env=ENV, prog_name=PROG,
                                    color=False, catch_exceptions=False)
    if result.exit_code != 0:
        raise RuntimeError(f"`{PROG} {' '.join(path)} --help` exited {result.exit_code}:\n"
                           f"{result.output}")
    lines = [line.rstrip() for line in result.output.splitlines()]
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines)


def render(app: typer.Typer | None = None) -> str:
    """The whole of docs/cli.md for ``app`` (the installed ``setitup`` app by default)."""
    if app is None:
        from setitup_cli.app import app
    paths = command_paths(app)
    parts = [HEADER, "## Contents\n"]
    for path in paths:
        name = " ".join((PROG, *path))
        depth = "  " * max(len(path) - 1, 0)
        parts.append(f"{depth}- [`{name}`](#{_anchor(name)})")
    parts.append("")
    for path in paths:
        name = " ".join((PROG, *path))
        parts.append(f"## `{name}`\n\n```text\n{help_text(app, path)}\n```\n")
    return "\n".join(parts)


def _anchor(title: str) -> str:
    """GitHub's anchor for a heading ``## `TITLE` ``: lower case, spaces to hyphens."""
    return "".join(c if c.isalnum() or c in "-_" else "-" if c == " " else ""
                   for c in title.lower())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="exit 1 if docs/cli.md differs from what would be written")
    args = parser.parse_args(argv)
    text = render()
    shown = OUT.relative_to(ROOT) if OUT.is_relative_to(ROOT) else OUT
    if args.check:
        current = OUT.read_text(encoding="utf-8") if OUT.exists() else None
        if current != text:
            print(f"{shown} differs from the CLI's --help: run `python scripts/cli_reference.py`",
                  file=sys.stderr)
            return 1
        return 0
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {shown}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
