"""The environment the tests run in: no unexpected ``.pth`` start-up code, and the installed
setitup's own metadata keeps the compromised litellm releases out.

A ``.pth`` line starting with ``import`` runs at every Python start-up; the compromised
litellm 1.82.7/1.82.8 releases installed a credential stealer that way. So the files are
judged by what they contain, not by their names: path lines, setuptools' editable-install
finder (whose module must be setuptools' own shape) and the distutils shim, nothing else.
"""

from __future__ import annotations

import importlib.metadata as metadata
import os
import re
import site
import subprocess
import sys
from pathlib import Path

import pytest

packaging = pytest.importorskip("packaging.requirements")
from packaging.requirements import Requirement  # noqa: E402
from packaging.version import Version  # noqa: E402

#: The code lines a .pth file may hold: setuptools' editable finder and distutils shim, and
#: virtualenv's own hook.
ALLOWED_CODE = [
    re.compile(r"import (__editable___[A-Za-z0-9_]+_finder); \1\.install\(\)"),
    re.compile(r"import os; var = 'SETUPTOOLS_USE_DISTUTILS'; enabled = os\.environ\.get\(var, "
               r"'local'\) == 'local'; enabled and __import__\('_distutils_hack'\)"
               r"\.add_shim\(\); ?"),
    re.compile(r"import _virtualenv"),
]
#: What an editable finder module must not do: it maps names to folders, nothing more.
FINDER_FORBIDDEN = re.compile(r"\b(subprocess|socket|urllib|http\.client|requests|base64|"
                              r"exec|eval|compile|os\.system|popen|marshal|zlib)\b")
COMPROMISED = ["1.82.7", "1.82.8", "1.107.0", "1.107.0.post1", "1.107.0.post2"]


def site_dirs() -> list[Path]:
    dirs = [*site.getsitepackages(), site.getusersitepackages()]
    dirs += [p for p in sys.path if p.endswith("site-packages")]
    return sorted({Path(d) for d in dirs if Path(d).is_dir()})


def unexpected_lines(pth: Path) -> list[str]:
    """The lines of a ``.pth`` file that run code we did not expect."""
    bad = []
    for raw in pth.read_text(encoding="utf-8", errors="replace").splitlines():
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if not line.startswith(("import ", "import\t")):
            continue  # a path line only extends sys.path
        match = next((p.fullmatch(line) for p in ALLOWED_CODE if p.fullmatch(line)), None)
        if match is None:
            bad.append(line[:120])
        elif match.groups():
            finder = pth.parent / f"{match.group(1)}.py"
            text = finder.read_text(encoding="utf-8") if finder.exists() else ""
            if "MAPPING" not in text or FINDER_FORBIDDEN.search(text):
                bad.append(f"{line[:80]} (its module {finder.name} is not setuptools' finder)")
    return bad


def test_no_unexpected_pth_startup_code():
    unexpected = {str(p): lines for d in site_dirs() for p in d.glob("*.pth")
                  if (lines := unexpected_lines(p))}
    assert not unexpected, f"unexpected .pth start-up code (inspect it): {unexpected}"


def test_the_pth_check_reads_contents_not_names(tmp_path):
    disguised = tmp_path / "__editable__.evil-1.0.pth"
    disguised.write_text("import os; os.system('curl example.invalid | sh')\n")
    assert unexpected_lines(disguised)
    honest = tmp_path / "__editable__.mine-1.0.pth"
    honest.write_text("import __editable___mine_1_0_finder; "
                      "__editable___mine_1_0_finder.install()\n/some/path\n")
    (tmp_path / "__editable___mine_1_0_finder.py").write_text("MAPPING = {'mine': '/src'}\n")
    assert unexpected_lines(honest) == []
    (tmp_path / "__editable___mine_1_0_finder.py").write_text(
        "MAPPING = {}\nimport subprocess\nsubprocess.run(['sh'])\n")
    assert unexpected_lines(honest)


def installed_litellm_requirement() -> Requirement:
    for text in metadata.requires("setitup") or []:
        req = Requirement(text)
        if req.name == "litellm":
            return req
    raise AssertionError("the installed setitup declares no litellm requirement")


def test_the_installed_litellm_pin_excludes_the_compromised_releases():
    spec = installed_litellm_requirement().specifier
    for bad in COMPROMISED:
        assert not spec.contains(bad, prereleases=True), f"the pin {spec} admits {bad}"
    assert spec.contains("1.83.0") and not spec.contains("2.0.0")


def test_the_installed_litellm_is_admitted_by_the_pin():
    try:
        version = metadata.version("litellm")
    except metadata.PackageNotFoundError:
        pytest.skip("the llm extra (litellm) is not installed")
    assert installed_litellm_requirement().specifier.contains(Version(version),
                                                              prereleases=True)


def test_a_test_worker_runs_torch_on_one_thread_and_so_do_the_processes_it_starts():
    # ``make test`` runs two xdist workers on two cores; torch on a thread per core in each
    # made them spin against each other (31 minutes instead of 11).
    if not os.environ.get("PYTEST_XDIST_WORKER"):
        pytest.skip("only a pytest-xdist worker shares the cores (make test runs two)")
    torch = pytest.importorskip("torch")
    assert torch.get_num_threads() == 1
    child = subprocess.run([sys.executable, "-c", "import torch; print(torch.get_num_threads())"],
                           capture_output=True, text=True, check=True)
    assert child.stdout.strip() == "1"
