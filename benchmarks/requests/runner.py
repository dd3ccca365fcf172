"""The runner the request sets under benchmarks/requests share (kinds/check.py, defaults/check.py).

Each set's check.py keeps its own requests (requests.py beside it), its words -> geometry
definitions, its checks and what its summary groups; this module holds what they do alike:

- `Layout`, a layout.json measured (centres, footprints, gaps, the diner's sides, seats);
- `check(checks, rid, what)`, the decorator that registers a check into a set's dict;
- `main(...)`, the command line: runs `setitup arrange ... --json --no-render --out DIR` per
  request (and seed, where the set takes --seeds), keeps each run's stdout/stderr and a
  results.jsonl, `--rejudge`s what is kept, `--only` runs a few, prints one PASS / FAIL /
  FAIL (warned) / ERROR line per case, one line per group and '<name>: P/N understood', and
  exits 1 below the pass threshold.

Imported by path, as the sets import geom from ../shared/requests beside the repo:
`sys.path.insert(0, os.path.join(HERE, ".."))` then `import runner`.
"""
import argparse
import glob
import itertools
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "..", "shared", "requests"))
from geom import area, corners, overlap  # noqa: E402

VERDICTS = ("PASS", "FAIL", "FAIL (warned)", "ERROR")


def _seg_dist(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


class Layout:
    """A layout document measured. Frame: origin at the table's front-left corner, x to the
    right, y away from the viewer; the speaker sits at the middle of the front edge."""

    def __init__(self, doc):
        self.D = doc["table"]["depth"]
        self.W = doc["table"]["length"]
        self.o = {o["name"]: o for o in doc["objects"]}

    def x(self, n):
        return self.o[n]["pose"][0]

    def y(self, n):
        return self.o[n]["pose"][1]

    def d(self, a, b):
        return math.hypot(self.x(a) - self.x(b), self.y(a) - self.y(b))

    def front(self, n):
        return self.y(n) < self.D / 2

    def on(self, a, b):
        return overlap(self.o[a], self.o[b]) >= 0.9 * area(corners(self.o[a]))

    def off(self, a, b):
        return overlap(self.o[a], self.o[b]) <= 0.1 * area(corners(self.o[a]))

    def share(self, a, b):
        return overlap(self.o[a], self.o[b]) / area(corners(self.o[a]))

    def names(self, prefix):
        return sorted(n for n in self.o if n.startswith(prefix))

    def nearest(self, n, cands):
        return min(cands, key=lambda c: self.d(n, c))

    def diner_side(self, item, plate):
        """'left'/'right' of item beside plate, as the diner at plate's edge sees it."""
        dx = self.x(item) - self.x(plate)
        if self.front(plate):
            return "right" if dx > 0 else "left"
        return "left" if dx > 0 else "right"

    def apart(self, names, r=0.3):
        return all(self.d(a, b) >= r for a, b in itertools.combinations(names, 2))

    def central(self, n):
        return (abs(self.x(n) - self.W / 2) <= self.W / 4
                and abs(self.y(n) - self.D / 2) <= self.D / 6)

    def xy(self, *ns):
        return " ".join(f"{n}=({self.x(n):.2f},{self.y(n):.2f})" for n in ns)

    def ext(self, n):
        """(xmin, xmax, ymin, ymax) of n's footprint."""
        c = corners(self.o[n])
        xs, ys = [p[0] for p in c], [p[1] for p in c]
        return min(xs), max(xs), min(ys), max(ys)

    def gap(self, a, b):
        """Shortest distance between the footprints of a and b (0 when they touch or overlap)."""
        if overlap(self.o[a], self.o[b]) > 1e-9:
            return 0.0
        ca, cb = corners(self.o[a]), corners(self.o[b])
        return min(min(_seg_dist(p, q[i - 1], q[i]) for p in P for i in range(len(q)))
                   for P, q in ((ca, cb), (cb, ca)))

    def reach(self, n, seat=None):
        """Distance of n's centre from a seat (default: the speaker's, the front edge's middle)."""
        sx, sy = seat if seat else (self.W / 2, 0.0)
        return math.hypot(self.x(n) - sx, self.y(n) - sy)

    def x_order(self, names):
        return all(self.x(a) < self.x(b) for a, b in itertools.pairwise(names))

    def speaker_plate(self, plates):
        """The plate nearest the speaker's seat."""
        return min(plates, key=self.reach)

    def clock(self, item, plate):
        """Clock position (0-360 degrees, 12 o'clock = 0, 3 o'clock = 90) of item around plate, as
        the diner at plate's edge sees it: 12 o'clock points away from the diner, across the
        table."""
        dx, dy = self.x(item) - self.x(plate), self.y(item) - self.y(plate)
        if not self.front(plate):
            dx, dy = -dx, -dy
        return math.degrees(math.atan2(dx, dy)) % 360


def check(checks, rid, what):
    """Register the decorated function(s) -> (ok, measured) as checks[rid] = (what, function)."""
    def deco(f):
        checks[rid] = (what, f)
        return f
    return deco


# ------------------------------------------------------------------ running
def _norm(w):
    return re.sub(r"\s+", " ", re.sub(r"^\s*warn(ing)?s?\s*:\s*", "", w, flags=re.I)).strip()


def warnings_of(doc, stderr):
    """Warnings the tool gave: report.warnings, plus any warning on stderr not already among them
    (stderr wraps long lines: a 'warning:' line runs on until a blank or a new prefixed line)."""
    w = []
    rep = (doc or {}).get("report") or {}
    for x in rep.get("warnings") or []:
        w.append(_norm(x if isinstance(x, str) else json.dumps(x)))
    chunks, cur = [], None
    for line in stderr.splitlines():
        if re.match(r"^\s*warn(ing)?s?\b", line, re.I):
            cur = [line]
            chunks.append(cur)
        elif (cur is not None and line.strip()
              and not re.match(r"^\s*(\w+:|\[|error|info)", line, re.I)):
            cur.append(line)
        else:
            cur = None
    for c in chunks:
        t = _norm(" ".join(c))
        if t and not any(t == x or t in x or x in t for x in w):
            w.append(t)
    return w


def about_check(w, keys):
    """Is warning w about the part the check judges? Only the user's words it quotes and the object
    it names first ('candle: ...') are matched against the request's WARN_ABOUT words."""
    quoted = re.findall(r"(?:^|\s)'([^']+)'(?=\W|$)", w)
    head = re.match(r"^([\w.-]+):\s", w)
    text = " ".join(quoted + ([head[1]] if head else [])) if (quoted or head) else w
    return any(k in text.lower() for k in keys)


def read_doc(stdout, od):
    if "{" in stdout:
        try:
            return json.loads(stdout[stdout.find("{"):])
        except ValueError:
            pass
    for f in sorted(glob.glob(os.path.join(od, "**", "layout.json"), recursive=True)):
        if os.path.dirname(os.path.relpath(f, od)).startswith("seed"):
            continue  # another seed's output, under seed 0's folder
        with open(f) as fh:
            return json.load(fh)
    return None


def default_setitup():
    for c in ("./.venv/bin/setitup", os.path.join(REPO, ".venv", "bin", "setitup"),
              os.environ.get("SETITUP", ""), shutil.which("setitup") or ""):
        if c and os.access(c, os.X_OK):
            return c
    return "./.venv/bin/setitup"


def group_of(rid):
    """The id's prefix: QT1 -> QT (kinds' kind, defaults' family)."""
    return rid.rstrip("0123456789")


def judge(rc, doc, fn, layout=Layout, faults=None):
    """(verdict, measured): the check fn on the layout; None when there is no layout or the check
    crashed. With faults(rc, s) -> [reason, ...], the verdict is True only when the wish holds and
    there is no fault, and measured starts with what failed ('wish not held', the faults)."""
    if doc is None:
        return None, None
    try:
        s = layout(doc)
        ok, measured = fn(s)
        ok = bool(ok)
    except KeyError as e:  # an object the check needs is not in the layout: the tool lost it
        return False, f"check could not find {e}"
    except Exception:  # a bug in the check itself: say so loudly, never count it as a pass
        traceback.print_exc()
        return None, "CHECK BUG: " + traceback.format_exc().strip().splitlines()[-1]
    if faults is None:
        return ok, measured
    why = ([] if ok else ["wish not held"]) + faults(rc, s)
    return not why, ("; ".join(why) + " | " if why else "") + measured


def _clear(od, keep_seeds):
    """No stale layout.json from an earlier run; keep_seeds keeps the seed<k> folders below."""
    if not keep_seeds:
        shutil.rmtree(od, ignore_errors=True)
        return
    for f in ("layout.json", "stdout.txt", "stderr.txt"):
        if os.path.exists(os.path.join(od, f)):
            os.remove(os.path.join(od, f))
    for d in glob.glob(os.path.join(od, "*")):
        if os.path.isdir(d) and not os.path.basename(d).startswith("seed"):
            shutil.rmtree(d, ignore_errors=True)


def _arrange(cmd):
    """(rc, stdout, stderr, seconds) of one `setitup arrange` run."""
    t = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
        rc, so, se = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, so, se = "timeout", e.stdout or "", e.stderr or ""
        so = so.decode() if isinstance(so, bytes) else so
        se = se.decode() if isinstance(se, bytes) else se
    return rc, so, se, time.time() - t


def _read(od, name):
    with open(os.path.join(od, name)) as fh:
        return fh.read()


def _write(od, name, text):
    with open(os.path.join(od, name), "w") as fh:
        fh.write(text)


def _summary(label, rs, desc):
    c = {t: sum(r["verdict"] == t for r in rs) for t in VERDICTS}
    print(f"{label}: PASS {c['PASS']} / FAIL {c['FAIL']} / FAIL (warned) {c['FAIL (warned)']} / "
          f"ERROR {c['ERROR']}  ({c['PASS']}/{len(rs)})  {desc}")


def _default_head(rid, seed, fam):
    return {"id": rid, "family": fam}


def main(name, requests, checks, warn_about, groups, *, layout=Layout, faults=None, seeds=False,
         head=_default_head, no_layout="no layout: ", threshold=0.8):
    """Run (or --rejudge) a request set and exit with its verdict.

    name: the set's name (the final line '<name>: P/N understood', the tmp folder's prefix);
    requests: R, (id, family, instruction, objects) each; checks: id -> (what, fn(s) -> (ok,
    measured)); warn_about: id -> the words a warning about the check quotes; groups: the summary,
    (label, description, fn(record) -> bool) each, printed when it has records; layout: the class
    the checks measure; faults: judge's; seeds: take --seeds N (each seed one case, seed k > 0
    under DIR/<id>/seed<k>/); head(rid, seed, family): a record's fields before "instruction";
    no_layout: how measured starts without a layout ({rc} the exit code); threshold: the share
    of passes below which the exit code is 1."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--setitup", default=default_setitup())
    ap.add_argument("--out", default=None)
    ap.add_argument("--only", default="")
    ap.add_argument("--rejudge", action="store_true",
                    help="judge the outputs already under --out again, without running setitup")
    if seeds:
        ap.add_argument("--seeds", type=int, default=1,
                        help="run each request at seeds 0..N-1 (each seed is one case)")
    a = ap.parse_args()
    if a.rejudge and not a.out:
        sys.exit("--rejudge needs --out DIR")
    n_seeds = a.seeds if seeds else 1
    if n_seeds < 1:
        sys.exit("--seeds must be at least 1")
    out = a.out or tempfile.mkdtemp(prefix=f"{name}-")
    os.makedirs(out, exist_ok=True)
    only = set(filter(None, a.only.split(",")))
    unknown = only - {r[0] for r in requests}
    if unknown:
        sys.exit(f"unknown ids: {', '.join(sorted(unknown))}")
    missing = {r[0] for r in requests} - set(checks)
    if missing:
        sys.exit(f"requests without a check: {', '.join(sorted(missing))}")
    passed = n = 0
    results = []
    old = {}
    if os.path.exists(os.path.join(out, "results.jsonl")):
        with open(os.path.join(out, "results.jsonl")) as fh:
            old = {(r["id"], r.get("seed", 0)): r for r in map(json.loads, filter(str.strip, fh))}
    for rid, fam, ins, objs in requests:
        if only and rid not in only:
            continue
        what, fn = checks[rid]
        for seed in range(n_seeds):
            od = os.path.join(out, rid) if seed == 0 else os.path.join(out, rid, f"seed{seed}")
            label = rid if n_seeds == 1 else f"{rid}@{seed}"
            cmd = [a.setitup, "arrange", "--family", fam, "-i", ins, "-o", ",".join(objs),
                   "--seed", str(seed), "--json", "--no-render", "--out", od]
            if a.rejudge:
                if not os.path.exists(os.path.join(od, "stdout.txt")):
                    continue
                so, se = _read(od, "stdout.txt"), _read(od, "stderr.txt")
                rec = old.get((rid, seed), {})
                rc, dt = rec.get("rc", "?"), rec.get("seconds", 0.0)
            else:
                _clear(od, keep_seeds=seeds and seed == 0)
                rc, so, se, dt = _arrange(cmd)
                os.makedirs(od, exist_ok=True)
                _write(od, "stdout.txt", so)
                _write(od, "stderr.txt", se)
            try:
                doc = read_doc(so, od)
            except (ValueError, OSError):
                doc = None
            warns = warnings_of(doc, se)
            verdict, measured = judge(rc, doc, fn, layout, faults)
            if doc is None:
                last = (se.strip().splitlines() or ["(no stderr)"])[-1][:160]
                measured = no_layout.format(rc=rc) + last
            n += 1
            passed += verdict is True
            about = [w for w in warns if about_check(w, warn_about.get(rid, ()))]
            tag = ("PASS" if verdict else
                   "ERROR" if verdict is None else "FAIL (warned)" if about else "FAIL")
            status = ((doc or {}).get("report") or {}).get("status")
            print(f"{label} {tag:13s} rc={rc} warnings={'yes' if warns else 'no'}({len(warns)}) "
                  f"status={status} {dt:5.1f}s  [{fam}] {ins[:60]!r}")
            print(f"    check: {what}\n    measured: {measured}")
            for w in warns:
                print(f"    warning{' (about this)' if w in about else ''}: {w[:200]}")
            results.append({**head(rid, seed, fam),
                            "instruction": ins, "verdict": tag, "rc": rc, "status": status,
                            "warnings": warns, "warned_about_check": bool(about), "check": what,
                            "measured": measured, "seconds": round(dt, 1)})
            sys.stdout.flush()
    # a run with --only keeps the others' records
    old.update({(r["id"], r.get("seed", 0)): r for r in results})
    order = [x[0] for x in requests]
    with open(os.path.join(out, "results.jsonl"), "w") as fh:
        for r in sorted(old.values(), key=lambda r: (
                order.index(r["id"]) if r["id"] in checks else 99, r.get("seed", 0))):
            fh.write(json.dumps(r) + "\n")
    print()
    for label, desc, member in groups:
        rs = [r for r in results if member(r)]
        if rs:
            _summary(label, rs, desc)
    print(f"{name}: {passed}/{n} understood ({passed / max(n, 1):.0%})  [outputs in {out}]")
    sys.exit(0 if n and passed / n >= threshold else 1)


def load(here, name, filename):
    """A set's module by path (``filename`` in the folder ``here``): a set's requests.py
    must never meet the PyPI "requests" package."""
    import importlib.util
    import os

    spec = importlib.util.spec_from_file_location(name, os.path.join(here, filename))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod



class KindsSet:
    """A kinds set (kinds8 ...): its requests.py and checks.py in ``here``, the defaults'
    layout class from ``shared``/defaults/check.py. ``CHECKS`` mark the layout they judge
    with the request's id, so ``faults`` lets the objects that request turns be off the
    square (``requests.TURNED``); ``main`` is its command line (PASS only when the run
    exited 0, the wish holds and nothing else is askew; summaries per family, per kind and
    per tie)."""

    def __init__(self, name, here, shared):
        import os

        self.name = name
        self.req = load(here, f"{name}_requests", "requests.py")
        checks = load(here, f"{name}_checks", "checks.py").CHECKS
        self.DEFAULTS_L = load(here, "defaults_check",
                               os.path.join(shared, "defaults", "check.py")).L
        self.CHECKS = {rid: (what, self._tagged(rid, fn)) for rid, (what, fn) in checks.items()}

    @staticmethod
    def _tagged(rid, fn):
        def wrapped(s):
            s.rid = rid
            return fn(s)
        wrapped.__name__ = getattr(fn, "__name__", rid)
        return wrapped

    def faults(self, rc, s):
        """What fails a case besides the wish: a non-zero exit; objects askew (theta more
        than 2 degrees off a multiple of 90) but those the request turns."""
        why = []
        if rc != 0:
            why.append(f"exit {rc}")
        turned = self.req.TURNED.get(getattr(s, "rid", None), ())
        sk = {n: v for n, v in s.askew().items() if n not in turned}
        if sk:
            why.append("askew: " + ", ".join(f"{n} {v:.1f} deg off"
                                             for n, v in sorted(sk.items())))
        return why

    def main(self):
        req = self.req
        # the ids carry no family prefix: group by the record's family field
        groups = ([(k, req.FAMILIES[k].split(" (")[0], lambda r, k=k: r["family"] == k)
                   for k in req.FAMILIES]
                  + [(f"kind {k}", req.KIND_NAMES[k], lambda r, k=k: r["kind"] == k)
                     for k in req.KIND_NAMES]
                  + [(f"tie {k}", req.TIE_KINDS[k], lambda r, k=k: r["tie"] == k)
                     for k in req.TIE_KINDS])
        main(self.name, req.R, self.CHECKS, req.WARN_ABOUT, groups, layout=self.DEFAULTS_L,
             faults=self.faults, seeds=True,
             head=lambda rid, seed, fam: {"id": rid, "seed": seed, "family": fam,
                                          "kind": req.KINDS[rid], "tie": req.TIES[rid][0]},
             no_layout="no layout (exit {rc}): ")
