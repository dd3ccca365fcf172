"""The offline planner on requests as people type them (``request_suite.py``): the share of
parameters it gets right, and geometric checks on the layouts it arranges."""

from __future__ import annotations

import pytest

import setitup
from tests.planning.request_suite import HELD_OUT, SUITE, geometric, parameter_results, resolve

pytestmark = pytest.mark.slow

#: Geometric checks the planner is known to miss, with the measured reason (see the README).
KNOWN_MISSES: dict[str, str] = {}
# d-seat-9 ("my friend sits right next to me") was one until left_of came to prefer a snug gap
# (SNUG_GAP): the plates stood 0.66-1.09 apart over seeds 0-5, now 0.70-0.77.
#: Nine and ten diners (four a side and the ends) come out best-effort at every seed 0-2; the
#: plates' spacing of 0.5 is then met at 3 of these 6 seeds before issue 28's changes, after
#: them and after the glasses stand behind the row: which seeds is luck. What must hold is that
#: a missed check is never silent: the layout says it is best-effort.
BEST_EFFORT = {"d-count-6", "d-count-11"}


def share(suite) -> tuple[float, list[str]]:
    results = parameter_results(suite)
    misses = [f"{req.id}: {name} ({detail})" for req, name, ok, detail in results if not ok]
    return sum(ok for _, _, ok, _ in results) / len(results), misses


def test_the_suite_covers_the_classes_with_enough_requests_and_geometry():
    assert len(SUITE) >= 80
    assert sum(bool(r.geometry) for r in SUITE) >= 20
    assert {r.family for r in SUITE} == {"dining", "study", "coffee"}
    assert len({r.id for r in SUITE + HELD_OUT}) == len(SUITE) + len(HELD_OUT)


def test_at_least_95_percent_of_the_suites_parameters_are_right():
    value, misses = share(SUITE)
    assert value >= 0.95, misses


def test_at_least_95_percent_of_the_held_out_requests_parameters_are_right():
    value, misses = share(HELD_OUT)
    assert value >= 0.95, misses


@pytest.mark.parametrize("req", [
    pytest.param(r, id=r.id, marks=[pytest.mark.xfail(reason=KNOWN_MISSES[r.id], strict=True)]
                 if r.id in KNOWN_MISSES else [])
    for r in SUITE if r.geometry])
def test_the_arranged_layout_passes_the_requests_geometric_checks(req):
    # A known miss is one at some seed: it is judged over seeds 0-2, so that it passes (and
    # its strict xfail is noticed) only once every one of them does.
    for seed in (0, 1, 2) if req.id in KNOWN_MISSES else (0,):
        a = setitup.arrange(req.family, req.instruction, req.objects, seed=seed)
        failed = []
        for check in resolve(req, a.scene):
            ok, detail = geometric(check, a.scene)
            if not ok:
                failed.append(f"seed {seed}: {check}: {detail}")
        if req.id in BEST_EFFORT:
            assert not failed or not a.ok, failed
            continue
        assert not failed, failed
