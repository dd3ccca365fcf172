"""heldout2: a second set of 32 wish-against-default requests (8 a family) written by an
outside helper kept from the planner, before any planner change made for it (requests.py;
the words -> geometry definitions are checks.py's docstring; selftest.py checks every check
fails the family's default and passes a layout that meets the wish). Run like heldout:

usage: python3 benchmarks/requests/heldout2/check.py [--setitup PATH] [--out DIR] [--only GD1,GS2]
                                                     [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as defaults)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("heldout2_requests", "requests.py")
CHECKS = _load("heldout2_checks", "checks.py").CHECKS
_defaults = _load("defaults_check", os.path.join("..", "defaults", "check.py"))


def main():
    groups = ([(k, _req.FAMILIES[k].split(" (")[0],
                lambda r, k=k: r["family"] == k) for k in _req.FAMILIES]
              + [(f"tie {k}", _req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                 for k in _req.TIE_KINDS])
    runner.main("heldout2", _req.R, CHECKS, _req.WARN_ABOUT, groups, layout=_defaults.L,
                faults=_defaults.faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "tie": _req.TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
