"""kinds7: 32 one-wish requests, four for each of eight kinds of language
(another person seated at an end or side, away from every edge, an angle or
orientation, one to each corner or end, the size of a clear area or of room,
things referred to by size, a maximum distance, a place and another thing
relative to it), one of each kind per family, written by a helper kept from the
planner before the mechanisms for these kinds were built (requests.py; the
words -> geometry definitions are checks.py's docstring; selftest.py checks
every check fails the family's default and passes a layout that meets the
wish). Run like kinds6:

usage: python3 benchmarks/requests/kinds7/check.py [--setitup PATH] [--out DIR] [--only K1,K9]
                                                   [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as defaults).
The shared helpers (runner.py, family_defaults.py, defaults/check.py) are taken from the
folder beside this one, else this folder, else $SETITUP_REQUESTS, else
/work/main/benchmarks/requests."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def _shared_dir():
    for d in (os.path.join(HERE, ".."), HERE,
              os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py",
                               os.path.join("defaults", "check.py"))):
            return os.path.abspath(d)
    sys.exit("kinds7: no runner.py / family_defaults.py / defaults/check.py beside "
             "this folder, in $SETITUP_REQUESTS, nor in /work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds7_requests", "requests.py")
CHECKS = _load("kinds7_checks", "checks.py").CHECKS
_defaults = _load("defaults_check", os.path.join(SHARED, "defaults", "check.py"))


def main():
    # the ids (K1..K32) carry no family prefix: group by the record's family field
    groups = ([(k, _req.FAMILIES[k].split(" (")[0],
                lambda r, k=k: r["family"] == k) for k in _req.FAMILIES]
              + [(f"kind {k}", _req.KIND_NAMES[k], lambda r, k=k: r["kind"] == k)
                 for k in _req.KIND_NAMES]
              + [(f"tie {k}", _req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                 for k in _req.TIE_KINDS])
    runner.main("kinds7", _req.R, CHECKS, _req.WARN_ABOUT, groups, layout=_defaults.L,
                faults=_defaults.faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "kind": _req.KINDS[rid],
                                             "tie": _req.TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
