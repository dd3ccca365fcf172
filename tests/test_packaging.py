"""What ``pip install`` puts on a user's machine: setitup's packages and the command-line app
under a name of ours, ``setitup_cli``, never a top-level ``cli`` another project could own."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> zipfile.ZipFile:
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                    "--no-build-isolation", "-w", str(out), str(ROOT)],
                   check=True, capture_output=True, timeout=300)
    (path,) = out.glob("setitup-*.whl")
    return zipfile.ZipFile(path)


def test_the_wheel_has_no_top_level_cli_package(wheel):
    tops = {name.split("/")[0] for name in wheel.namelist()}
    assert "cli" not in tops
    assert "setitup_cli/app.py" in wheel.namelist()
    entry = next(n for n in wheel.namelist() if n.endswith("entry_points.txt"))
    assert "setitup = setitup_cli.app:main" in wheel.read(entry).decode()


def test_every_package_of_setitup_is_in_the_wheel(wheel):
    names = set(wheel.namelist())
    for init in (ROOT / "setitup").rglob("__init__.py"):
        if "__pycache__" in init.parts:
            continue
        assert str(init.relative_to(ROOT)) in names, f"{init.parent} is not packaged"
    for module in (ROOT / "cli").glob("*.py"):
        assert f"setitup_cli/{module.name}" in names
