"""kinds10: 28 one-wish requests (J1-J28) in seven kinds of place language (a
bound on a distance said with a modal or passive verb and unusual edge
wording; two things distributed round a third; a pronoun for the previous
sentence's subject; a side of another object with "its"; a group picked back
up by "both of them" and the like; centred on / with another object, on a
side of it; the speaker's own place moved), spread over the four families,
written by a helper kept from the planner (requests.py; the words -> geometry
definitions are checks.py's docstring; selftest.py checks every check fails
the family's default and passes a layout that meets the wish). Run like
kinds9:

usage: python3 benchmarks/requests/kinds10/check.py [--setitup PATH] [--out DIR] [--only J1,J9]
                                                    [--rejudge] [--seeds N]
PASS only when the run exited 0, the wish holds, and nothing is askew (as
defaults: every theta within 2 degrees of a multiple of 90), except the objects
the request itself turns off the square (requests.TURNED: none here, the one
turn asked for, J12's, is a quarter turn). The shared helpers (runner.py,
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
    sys.exit("kinds10: no runner.py / family_defaults.py / defaults/check.py "
             "beside this folder, in $SETITUP_REQUESTS, nor in "
             "/work/main/benchmarks/requests")


SHARED = _shared_dir()
sys.dont_write_bytecode = True  # leave the shared folder as it is
sys.path.insert(0, SHARED)
import runner  # noqa: E402


def _load(name, filename):
    return runner.load(HERE, name, filename)


_req = _load("kinds10_requests", "requests.py")
_checks = _load("kinds10_checks", "checks.py").CHECKS
_defaults = _load("defaults_check", os.path.join(SHARED, "defaults", "check.py"))
DEFAULTS_L = _defaults.L


def _tagged(rid, fn):
    """fn, marking the layout it judges with the request's id: the runner calls
    faults(rc, s) after the check on the same layout, and faults lets the
    objects that request turns be off the square."""
    def wrapped(s):
        s.rid = rid
        return fn(s)
    wrapped.__name__ = getattr(fn, "__name__", rid)
    return wrapped


CHECKS = {rid: (what, _tagged(rid, fn)) for rid, (what, fn) in _checks.items()}


def faults(rc, s):
    """What fails a case besides the wish: a non-zero exit; objects askew (theta
    more than 2 degrees off a multiple of 90) but those the request turns."""
    why = []
    if rc != 0:
        why.append(f"exit {rc}")
    turned = _req.TURNED.get(getattr(s, "rid", None), ())
    sk = {n: v for n, v in s.askew().items() if n not in turned}
    if sk:
        why.append("askew: " + ", ".join(f"{n} {v:.1f} deg off"
                                         for n, v in sorted(sk.items())))
    return why


def main():
    # the ids (J1..J28) carry no family prefix: group by the record's family field
    groups = ([(k, _req.FAMILIES[k].split(" (")[0],
                lambda r, k=k: r["family"] == k) for k in _req.FAMILIES]
              + [(f"kind {k}", _req.KIND_NAMES[k], lambda r, k=k: r["kind"] == k)
                 for k in _req.KIND_NAMES]
              + [(f"tie {k}", _req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                 for k in _req.TIE_KINDS])
    runner.main("kinds10", _req.R, CHECKS, _req.WARN_ABOUT, groups, layout=DEFAULTS_L,
                faults=faults, seeds=True,
                head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                             "kind": _req.KINDS[rid],
                                             "tie": _req.TIES[rid][0]},
                no_layout="no layout (exit {rc}): ")


if __name__ == "__main__":
    main()
