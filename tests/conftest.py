from __future__ import annotations

import importlib
import json
import os
import sys
import textwrap
from pathlib import Path

import pytest

# Under ``pytest -n 2`` (``make test``) two workers share the machine's cores: each runs torch
# on one thread, and so do the processes its tests start, because two torch processes with a
# thread per core each spin against each other (the suite ran 31 minutes that way, 17 alone).
if os.environ.get("PYTEST_XDIST_WORKER"):
    for _var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(_var, "1")

from setitup.registry import load_registry, reset_registry

# litellm fetches its model cost map over the network when imported without this; the
# provider sets it before its own import, but ``importorskip("litellm")`` imports it first.
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")

SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session", autouse=True)
def every_layout_json_matches_the_published_schema(tmp_path_factory):
    """After the session: every ``layout.json`` a test wrote under this session's temporary
    folder (arrange, batch, eval, serve, view: through the CLI, the API and subprocesses)
    validates against ``setitup schema layout`` (the JSON Schema) and the model it is
    published from. Files that do not claim the format (a test's deliberately broken one)
    are not ours to check."""
    yield
    import jsonschema

    from setitup.document import LAYOUT_FORMAT, LayoutDocument
    from setitup_cli.schema import schema_of

    validator = jsonschema.Draft202012Validator(schema_of("layout"))
    bad = []
    for path in tmp_path_factory.getbasetemp().rglob("layout.json"):
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if not isinstance(data, dict) or data.get("format") != LAYOUT_FORMAT:
            continue
        errors = [e.message for e in validator.iter_errors(data)][:1]
        try:
            LayoutDocument.model_validate(data)
        except ValueError as exc:
            errors.append(str(exc).splitlines()[0])
        if errors:
            bad.append(f"{path}: {errors[0]}")
    assert bad == [], bad


@pytest.fixture
def one_thread():
    """One torch thread for a test: drawing requests together is promised bit for bit as
    alone with one thread (every setitup worker's setting), and a plain ``pytest`` run, not
    under xdist, would use one per core."""
    import torch

    saved = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(saved)


@pytest.fixture(scope="session")
def registry():
    """The registry of the installed plugins, loaded strictly: a broken built-in fails tests."""
    return load_registry(strict=True)


@pytest.fixture(scope="session")
def relations(registry):
    return registry.relations


@pytest.fixture(scope="session")
def shared_data():
    if not SHARED_DATA.exists():
        pytest.skip(f"reference data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def train_layouts():
    path = SHARED_DATA / "paper_layouts_train.json"
    if not path.exists():
        pytest.skip(f"reference data not found at {path}")
    return json.loads(path.read_text())


@pytest.fixture(autouse=True)
def _private_user_dirs(tmp_path_factory, monkeypatch):
    """Every test gets its own LLM cache, exchange log and template store: nothing a test
    writes reaches the user's folders, and no test sees another's cached answers."""
    root = tmp_path_factory.mktemp("user")
    monkeypatch.setenv("SETITUP_CACHE_DIR", str(root / "cache"))
    monkeypatch.setenv("SETITUP_DATA_DIR", str(root / "data"))


@pytest.fixture(autouse=True)
def _fresh_default_registry(monkeypatch):
    monkeypatch.delenv("SETITUP_LOAD_PLUGINS", raising=False)
    monkeypatch.delenv("SETITUP_STRICT_PLUGINS", raising=False)
    reset_registry()
    yield
    reset_registry()


@pytest.fixture
def make_plugin(tmp_path, monkeypatch):
    """Install a throwaway plugin distribution: a module plus a real ``.dist-info`` with entry
    points, on ``sys.path``, found by ``importlib.metadata`` like any installed package."""
    created: list[str] = []

    def make(dist: str, source: str, entry_points: dict[str, dict[str, str]],
             module: str | None = None) -> str:
        module = module or dist.replace("-", "_")
        root = tmp_path / dist
        root.mkdir()
        (root / f"{module}.py").write_text(textwrap.dedent(source))
        info = root / f"{module}-1.0.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: 1.0\n")
        lines = []
        for group, eps in entry_points.items():
            lines.append(f"[{group}]")
            lines.extend(f"{name} = {value}" for name, value in eps.items())
        (info / "entry_points.txt").write_text("\n".join(lines) + "\n")
        monkeypatch.syspath_prepend(str(root))
        importlib.invalidate_caches()
        created.append(module)
        return module

    yield make
    for module in created:
        sys.modules.pop(module, None)
