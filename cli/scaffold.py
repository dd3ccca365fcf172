"""``setitup add-relation`` and ``add-family``: start a plugin distribution."""

from __future__ import annotations

from pathlib import Path

import typer

from setitup import scaffold

from .common import console, errors_as_messages


def _report(made: scaffold.Scaffold, train_hint: str) -> None:
    console.print(f"wrote {made.distribution} in {made.directory}:")
    for file in made.files:
        typer.echo(f"  {file}")
    console.print("next: cd into it, `pip install -e . --no-deps --no-build-isolation`, "
                  f"`SETITUP_STRICT_PLUGINS=1 setitup plugins`, {train_hint}`pytest tests` "
                  "(README.md has the steps)")


@errors_as_messages
def add_relation(
    name: str = typer.Argument(..., help="relation name, e.g. in_front_of"),
    arity: str = typer.Option(..., "--arity", help="1, 2, 3 or variable"),
    directory: Path | None = typer.Option(None, "--dir", help="folder to create (default: "
                                          "./setitup-NAME)"),
    force: bool = typer.Option(False, "--force", help="replace a non-empty folder"),
) -> None:
    """Scaffold a relation plugin: pyproject with the entry point and weights as package
    data, a working example rule and generator, an empty weights/, contract tests, README."""
    made = scaffold.add_relation(name, arity, directory, force)
    _report(made, f"`setitup train --relation {name}`, ")


@errors_as_messages
def add_family(
    name: str = typer.Argument(..., help="family name, e.g. dressing_table"),
    directory: Path | None = typer.Option(None, "--dir", help="folder to create (default: "
                                          "./setitup-SHORT)"),
    force: bool = typer.Option(False, "--force", help="replace a non-empty folder"),
) -> None:
    """Scaffold a task-family plugin: sketch, catalog, examples, dev cases, default request,
    functionality rules and offline planner (the paper's four steps are in its README)."""
    made = scaffold.add_family(name, directory, force)
    _report(made, "")
