"""What a server's worker does before its first request (``setitup.serve.work.warm``)."""

from __future__ import annotations

import contextlib

import pytest

from setitup import api
from setitup.diffusion import stacked
from setitup.errors import SetItUpError
from setitup.registry import get_registry
from setitup.serve import work

pytestmark = pytest.mark.slow


def test_warming_plans_every_family_and_prepares_every_denoiser(monkeypatch):
    """A worker warmed on one family used to pay for another family's planner patterns and
    denoiser weights on that family's first request: warming now covers them all."""
    planned: list[str] = []
    real_plan = api.plan

    def plan(family, *args, **kwargs):
        planned.append(family)
        return real_plan(family, *args, **kwargs)

    monkeypatch.setattr(api, "plan", plan)
    stacked._FOLDED.clear()
    info = work.warm()
    assert info["seconds"] > 0
    registry = get_registry()  # the worker's own
    with_defaults = [f.name for f in registry.families.values() if _has_default(f)]
    # the first family (in display order) is arranged, which plans it; the rest are planned
    assert len(planned) == len(with_defaults) - 1 and set(planned) < set(with_defaults)
    models = []
    for relation in registry.relations.values():
        with contextlib.suppress(SetItUpError):  # a relation without weights
            models.append(relation.denoiser())
    mlps = [m for m in models if m.config.kind == "mlp"]
    assert mlps and all(m in stacked._FOLDED for m in mlps)


def _has_default(family) -> bool:
    try:
        family.default_request()
    except NotImplementedError:
        return False
    return True
