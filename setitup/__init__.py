"""setitup: functional object arrangement from under-specified requests (SetItUp, RSS 2024).

The package root stays light: importing ``setitup`` loads neither torch nor any plugin.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from setitup.hookspecs import PLUGIN_API, hookimpl

try:
    __version__ = version("setitup")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"



def arrange(*args, **kwargs):
    """``setitup.arrange(family=..., instruction=..., objects=[...])``: see
    ``setitup.arrangement.arrange``. Imported on first call to keep ``import setitup`` light."""
    from setitup.arrangement import arrange as run

    return run(*args, **kwargs)


__all__ = ["PLUGIN_API", "__version__", "arrange", "hookimpl"]
