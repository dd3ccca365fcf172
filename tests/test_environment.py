"""The environment the tests run in holds no unexpected ``.pth`` start-up file.

A ``.pth`` line starting with ``import`` runs at every Python start-up; the compromised
litellm 1.82.7/1.82.8 releases installed a credential stealer that way. The only ones
expected are setuptools' distutils shim and editable-install finders.
"""

from __future__ import annotations

import re
import site
import sys
from pathlib import Path

EXPECTED = re.compile(r"^(distutils-precedence|__editable__\..+|_virtualenv|easy-install|"
                      r".+-nspkg)\.pth$")


def site_dirs() -> list[Path]:
    dirs = [*site.getsitepackages(), site.getusersitepackages()]
    dirs += [p for p in sys.path if p.endswith("site-packages")]
    return sorted({Path(d) for d in dirs if Path(d).is_dir()})


def test_no_unexpected_pth_startup_files():
    unexpected = [str(p) for d in site_dirs() for p in d.glob("*.pth")
                  if not EXPECTED.match(p.name)]
    assert not unexpected, f"unexpected .pth start-up files (inspect them): {unexpected}"


def test_the_litellm_pin_excludes_the_compromised_releases():
    text = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    pin = re.search(r'"litellm([^"]*)"', text).group(1)
    assert ">=1.83.0" in pin and "<2" in pin and "!=1.107.0" in pin
