"""The ``setitup`` command line: typer commands over ``setitup.api``, one module per group."""
