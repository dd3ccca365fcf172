"""Meaning by example, measured: ``python -m benchmarks.meanings [--requests ../shared/requests]``.

Plans every request of the development sets (``../shared/requests``: the foreign set,
``set2``, ``set3``; and ``benchmarks/requests/kinds``) with meaning by example switched off,
collects the clauses no rule reads, and reads them by example
(``setitup.planning.meanings``) at several thresholds. Each reading is judged against the
team's labels (``benchmarks/meanings_labels.json``): right (the label's meaning), wrong
(another meaning, or any meaning where the label says none), left unread. Prints the table
and the chosen threshold's line; the mechanism is kept only where it reads more right than
wrong there.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from benchmarks import commit, devsets
from setitup import api
from setitup.planning import meanings

HERE = Path(__file__).resolve().parent
THRESHOLDS = (0.60, 0.65, 0.70, 0.72, 0.74, 0.78, 0.82, 0.90)


def unread(requests) -> list[tuple[str, str]]:
    """(request id, clause) of every clause no rule reads, meaning by example off."""
    saved, meanings.THRESHOLD = meanings.THRESHOLD, 2.0
    try:
        out = []
        for rid, family, text, objects in requests:
            try:
                plan = api.plan(family, text, objects)
            except Exception:
                continue
            out += [(rid, c["text"]) for c in plan.understanding["clauses"]
                    if c["status"] == "not understood" and not c["readings"]]
        return out
    finally:
        meanings.THRESHOLD = saved


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--requests", default="../shared/requests")
    args = ap.parse_args(argv)
    labels = json.loads((HERE / "meanings_labels.json").read_text())["labels"]
    clauses = unread(devsets.requests(devsets.set_paths(Path(args.requests))))
    examples = meanings.core_meanings()
    print(f"commit {commit()}; {len(examples)} examples; {len(clauses)} clauses no rule "
          f"reads; chosen threshold {meanings.THRESHOLD}")
    best = {c: r for r in meanings.read([c for _r, c in clauses], examples, threshold=-1.0)
            for c in [r.clause]}
    print("\n  similarity  clause -> closest example => meaning  [label]")
    for rid, clause in sorted(clauses, key=lambda rc: -best[rc[1]].similarity):
        r = best[clause]
        label = labels.get(clause, "unlabelled")
        print(f"  {r.similarity:.2f}  {rid}: {clause!r} -> {r.like!r} => {r.means!r}  "
              f"[{label!r}]")
    print("\nthreshold  taken  right  wrong  unlabelled")
    for threshold in sorted({*THRESHOLDS, meanings.THRESHOLD}):
        taken = [best[c] for _r, c in clauses if best[c].similarity >= threshold]
        right = sum(labels.get(r.clause, "?") == r.means for r in taken)
        unlabelled = sum(r.clause not in labels for r in taken)
        mark = "  <- chosen" if threshold == meanings.THRESHOLD else ""
        print(f"  {threshold:.2f}     {len(taken):3d}    {right:3d}    "
              f"{len(taken) - right - unlabelled:3d}    {unlabelled:3d}{mark}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
