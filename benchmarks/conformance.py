"""setitup's relation extraction against the authors' classifier as we read it
(``setitup.evaluation.authors``), on the authors' 30 reference layouts (the three paper
families' 5 training examples and 5 dev cases each).

    python -m benchmarks.conformance [--out docs/results/conformance.txt]

Per relation type: ground relations both find, those only one finds, and for each
disagreement the rule difference that explains it (``authors.explain``); any unexplained one
is listed in full. Lines are judged one way: every line setitup extracts, checked by the
reading. The exit status is 1 when a disagreement is unexplained.
"""

from __future__ import annotations

import argparse
import collections
import subprocess
import sys
from pathlib import Path

from setitup.evaluation import authors
from setitup.extract import active_relations
from setitup.registry import load_registry

PAPER_FAMILIES = ("study_desk", "coffee_table", "dining_table")
LINES = ("aligned_in_horizontal_line", "aligned_in_vertical_line")


def reference_layouts(registry):
    for name in PAPER_FAMILIES:
        fam = registry.families[name]
        for i, ex in enumerate(fam.examples(), 1):
            yield f"{name} train {i}", ex.scene
        for i, case in enumerate(fam.dev_cases(), 1):
            yield f"{name} dev {i}", case.scene


def compare(registry):
    counts: collections.Counter = collections.Counter()
    unexplained, lines = [], collections.Counter()
    catalog = list(registry.relations.values())
    for where, scene in reference_layouts(registry):
        found = active_relations(scene, catalog)
        ours = {authors._key(g.relation, tuple(g.objects)) for g in found
                if g.relation in authors.EXTRACTED}
        theirs = authors.extract(scene)
        for key in ours & theirs:
            counts[key[0], "both", ""] += 1
        for side, keys in (("setitup only", ours - theirs), ("authors only", theirs - ours)):
            for key in sorted(keys):
                why = authors.explain(scene, *key)
                counts[key[0], side, why or "UNEXPLAINED"] += 1
                if why is None:
                    unexplained.append((where, side, key))
        line_found = [g for g in found if g.relation in LINES]
        for g, ok in zip(line_found, authors.judge(scene, line_found), strict=True):
            lines[g.relation, "accepted" if ok else "rejected"] += 1
            if not ok:
                unexplained.append((where, "line rejected by the reading",
                                    (g.relation, tuple(g.objects))))
    return counts, lines, unexplained


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    registry = load_registry()
    counts, lines, unexplained = compare(registry)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    out = [f"# conformance with the authors' classifier (our reading), commit {commit}",
           "# python -m benchmarks.conformance", "",
           f"{'relation':30} {'agree':>6} {'setitup only':>13} {'authors only':>13}  why"]
    for rel in sorted({k[0] for k in counts}):
        both = counts[rel, "both", ""]
        only = {side: sum(v for k, v in counts.items() if k[0] == rel and k[1] == side)
                for side in ("setitup only", "authors only")}
        whys = sorted({k[2] for k in counts if k[0] == rel and k[1] != "both"})
        out.append(f"{rel:30} {both:6d} {only['setitup only']:13d} {only['authors only']:13d}"
                   f"  {'; '.join(whys)}")
    out.append("")
    for (rel, verdict), n in sorted(lines.items()):
        out.append(f"lines setitup extracts, {rel}: {n} {verdict} by the reading")
    out.append("")
    out.append(f"unexplained disagreements: {len(unexplained)}")
    out.extend(f"  {w}: {side}: {k[0]}({', '.join(k[1])})" for w, side, k in unexplained)
    text = "\n".join(out) + "\n"
    sys.stdout.write(text)
    if args.out:
        args.out.write_text(text)
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main())
