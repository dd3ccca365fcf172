"""heldout13: a thirteenth set of 32 wish-against-default requests (8 a family) written by an
outside helper kept from the planner, before any planner change made for it (requests.py;
the words -> geometry definitions are checks.py's docstring; selftest.py checks every check
fails the family's default and passes a layout that meets the wish). Run like heldout:

usage: python3 benchmarks/requests/heldout13/check.py [--setitup PATH] [--out DIR] [--only HD1,HS2]
                                                      [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as defaults).

The shared runner, ../family_defaults.py and ../defaults/check.py (for its layout class and
faults) are found beside this folder when it sits in benchmarks/requests/; from a copy
elsewhere, in $SETITUP_REQUESTS or /work/main/benchmarks/requests."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def requests_dir():
    """The folder holding runner.py, family_defaults.py and defaults/check.py."""
    for d in (os.path.join(HERE, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f)) for f in
                     ("runner.py", "family_defaults.py",
                      os.path.join("defaults", "check.py"))):
            return os.path.abspath(d)
    sys.exit("cannot find benchmarks/requests (runner.py, family_defaults.py, "
             "defaults/check.py); set SETITUP_REQUESTS")


REQ = requests_dir()
sys.path.insert(0, REQ)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("heldout13_requests", "requests.py")
CHECKS = _load("heldout13_checks", "checks.py").CHECKS
_defaults = runner.load(os.path.join(REQ, "defaults"), "defaults_check", "check.py")


def main():
    groups = ([(k, _req.FAMILIES[k].split(" (")[0],
                lambda r, k=k: r["family"] == k) for k in _req.FAMILIES]
              + [(f"tie {k}", _req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                 for k in _req.TIE_KINDS])
    runner.main("heldout13", _req.R, CHECKS, _req.WARN_ABOUT, groups, layout=_defaults.L,
                faults=_defaults.faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "tie": _req.TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
