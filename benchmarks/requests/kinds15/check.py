"""kinds15: 32 one-wish requests (P1-P32) in eight kinds of place language
(a place given as a fraction of the table's length or depth; one of a group
at each of several places, or a group split; a group kept close; swaps and
mirrors relative to where things are now; a gap between named sides of two
things with a measure, kept lined up; staggered / offset by a stated
distance; everyday and casual verbs of placing with a plain place; a clear
zone or a measured offset from an end or edge), spread over the four
families, written by a helper kept from the planner (requests.py; the
words -> geometry definitions are checks.py's docstring; selftest.py checks
every check fails the family's default and passes a layout that meets the
wish). Run like kinds14:

usage: python3 benchmarks/requests/kinds15/check.py [--setitup PATH] [--out DIR] [--only P1,P9]
                                                    [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as
defaults: every theta within 2 degrees of a multiple of 90), except the objects
the request itself turns off the square (requests.TURNED: none here; no
request asks for an angle). Summary lines per family, per kind and per tie
kind. The shared helpers (runner.py, family_defaults.py, defaults/check.py)
are taken from the folder beside this one, else from $SETITUP_REQUESTS, else
from /work/main/benchmarks/requests."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def _shared_dir():
    for d in (os.path.join(HERE, ".."), os.environ.get("SETITUP_REQUESTS", ""),
              "/work/main/benchmarks/requests"):
        if d and all(os.path.exists(os.path.join(d, f))
                     for f in ("runner.py", "family_defaults.py",
                               os.path.join("defaults", "check.py"))):
            return os.path.abspath(d)
    sys.exit("kinds15: no runner.py / family_defaults.py / defaults/check.py "
             "beside this folder, in $SETITUP_REQUESTS, nor in "
             "/work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402

SET = runner.KindsSet("kinds15", HERE, SHARED)
CHECKS, faults, DEFAULTS_L = SET.CHECKS, SET.faults, SET.DEFAULTS_L

if __name__ == "__main__":
    SET.main()
