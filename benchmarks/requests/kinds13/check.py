"""kinds13: 32 one-wish requests (M1-M32) in eight kinds of place language
(a region of the table kept empty; pushed against an edge or into a corner,
touching; two objects' edges or ends made level / flush; a thing off a holder
and put next to / behind another; the side, half or order of things on a
holder; something longer than its holder laid on it; an orientation with a
place; snug against another object or a stated gap), spread over the four
families, written by a helper kept from the planner (requests.py; the words
-> geometry definitions are checks.py's docstring; selftest.py checks every
check fails the family's default and passes a layout that meets the wish).
Run like kinds12:

usage: python3 benchmarks/requests/kinds13/check.py [--setitup PATH] [--out DIR] [--only M1,M9]
                                                    [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as
defaults: every theta within 2 degrees of a multiple of 90), except the objects
the request itself turns off the square (requests.TURNED: none here; the
kind-7 wishes ask for quarter turns, which stay square). Summary lines per
family, per kind and per tie kind. The shared helpers (runner.py,
family_defaults.py, defaults/check.py) are taken from the folder beside this
one, else from $SETITUP_REQUESTS, else from /work/main/benchmarks/requests."""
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
    sys.exit("kinds13: no runner.py / family_defaults.py / defaults/check.py "
             "beside this folder, in $SETITUP_REQUESTS, nor in "
             "/work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402

SET = runner.KindsSet("kinds13", HERE, SHARED)
CHECKS, faults, DEFAULTS_L = SET.CHECKS, SET.faults, SET.DEFAULTS_L

if __name__ == "__main__":
    SET.main()
