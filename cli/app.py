"""The ``setitup`` console script."""

from __future__ import annotations

import typer

from . import families, logs, planners, providers, relations
from .arrange import arrange
from .batch import batch
from .common import DEBUG
from .evaluate import evaluate
from .execute import execute, scramble
from .export import export_command
from .induce import induce
from .plan import plan
from .plugins import plugins
from .scaffold import add_family, add_relation
from .schema import schema
from .serve import serve, view
from .train import train

app = typer.Typer(
    name="setitup",
    help="Arrange objects on a table from an under-specified request (SetItUp).",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)


def _version(value: bool) -> None:
    if value:
        from setitup import __version__

        typer.echo(f"setitup {__version__}")
        raise typer.Exit()


@app.callback()
def root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                 help="Print the version and exit."),
    debug: bool = typer.Option(False, "--debug", help="Show tracebacks for errors."),
    verbose: int = typer.Option(0, "--verbose", "-v", count=True,
                                help="Show setitup's log on stderr (-v: info, -vv: debug)."),
) -> None:
    DEBUG["on"] = debug
    if verbose:
        from setitup.log import show

        show(verbose)


app.command("plugins")(plugins)
app.command("train")(train)
app.command("plan")(plan)
app.command("arrange")(arrange)
app.command("batch")(batch)
app.command("execute")(execute)
app.command("scramble")(scramble)
app.command("export")(export_command)
app.command("eval")(evaluate)
app.command("induce")(induce)
app.command("add-relation")(add_relation)
app.command("add-family")(add_family)
app.command("serve")(serve)
app.command("view")(view)
app.command("schema")(schema)
app.add_typer(relations.app, name="relations")
app.add_typer(families.app, name="families")
app.add_typer(providers.app, name="providers")
app.add_typer(planners.app, name="planners")
app.add_typer(logs.app, name="logs")


def main() -> None:
    app()
