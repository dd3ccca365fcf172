"""setitup's logging: every module logs to ``logging.getLogger(__name__)``, under the
``setitup`` logger. Nothing is configured by the library: Python then shows warnings and
errors on stderr (a joint draw that failed, a bug answered 500 in a server's worker) and
hides the rest, unless the caller's own logging configuration says otherwise or the CLI is
run with ``-v`` (info) or ``-vv`` (debug). Why a library logger and not prints: a robot stack
or a notebook chooses where messages go; the CLI prints its own report.
"""

from __future__ import annotations

import logging

ROOT = "setitup"


_SHOWN: list[logging.Handler] = []


def show(verbosity: int) -> None:
    """Print setitup's log on stderr: 1 info, 2 or more debug (``setitup -v``/``-vv``).
    Called again, it replaces its handler (one process may run several commands: tests)."""
    logger = logging.getLogger(ROOT)
    while _SHOWN:
        logger.removeHandler(_SHOWN.pop())
    handler = logging.StreamHandler()
    handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
    logger.addHandler(handler)
    _SHOWN.append(handler)
    logger.setLevel(logging.DEBUG if verbosity >= 2 else logging.INFO)
