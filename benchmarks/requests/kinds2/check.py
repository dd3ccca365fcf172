"""kinds2: 28 one-wish requests, four for each of seven kinds of language (stacking said from
below, swaps, superlatives of nearness, relative ends, contrast, moving verbs with adverbs,
typos), one of each kind per family, written by a helper kept from the planner after the
planner's mechanisms for these kinds were built (requests.py; the words -> geometry
definitions are checks.py's docstring; selftest.py checks every check fails the family's
default and passes a layout that meets the wish). Run like the heldout set:

usage: python3 benchmarks/requests/kinds2/check.py [--setitup PATH] [--out DIR] [--only K1,K9]
                                                   [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as defaults)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds2_requests", "requests.py")
CHECKS = _load("kinds2_checks", "checks.py").CHECKS
_defaults = _load("defaults_check", os.path.join("..", "defaults", "check.py"))


def main():
    # the ids (K1..K28) carry no family prefix: group by the record's family field
    groups = ([(k, _req.FAMILIES[k].split(" (")[0],
                lambda r, k=k: r["family"] == k) for k in _req.FAMILIES]
              + [(f"kind {k}", _req.KIND_NAMES[k], lambda r, k=k: r["kind"] == k)
                 for k in _req.KIND_NAMES]
              + [(f"tie {k}", _req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                 for k in _req.TIE_KINDS])
    runner.main("kinds2", _req.R, CHECKS, _req.WARN_ABOUT, groups, layout=_defaults.L,
                faults=_defaults.faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "kind": _req.KINDS[rid],
                                             "tie": _req.TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
