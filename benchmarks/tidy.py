"""Tidiness of arranged layouts, judged independently of the code that made them.

    python -m benchmarks.tidy --generate DIR [--seeds 0-4]   # in the tree under test
    python -m benchmarks.tidy --judge DIR [DIR ...] [--out F]  # with this tree's reading

``--generate`` arranges every registered family's default request and every dev case of the
paper's families, seeds 0-4, and writes each layout (scene, planned relations, report) as
JSON; it uses only ``setitup.arrangement.arrange``, so an older checkout can generate too
(run it there with ``PYTHONPATH`` set to that tree). ``--judge`` reads those files and
measures, with ``setitup.evaluation.authors`` (the authors' rules as we read them, not the
relation plugins): objects not square, planned ``on_top_of`` not wholly contained, planned
relations the authors' rules reject (by type), and the layouts' own ok count and, where the
report has them, the relations' margins.
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from pathlib import Path

PAPER_FAMILIES = ("study_desk", "coffee_table", "dining_table")


def _seeds(text: str) -> list[int]:
    if "-" in text:
        lo, hi = text.split("-")
        return list(range(int(lo), int(hi) + 1))
    return [int(s) for s in text.split(",")]


def generate(out: Path, seeds: list[int]) -> None:
    from setitup.arrangement import arrange
    from setitup.registry import get_registry

    reg = get_registry()
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(name, None) for name in sorted(reg.families)]
    for name in PAPER_FAMILIES:
        jobs += [(name, case) for case in reg.families[name].dev_cases()]
    for name, case in jobs:
        for seed in seeds:
            tag = f"{name}-{'default' if case is None else f'dev{case.index}'}-s{seed}"
            t0 = time.perf_counter()
            if case is None:
                a = arrange(name, seed=seed, registry=reg)
            else:
                objects = case.scene.model_copy(update={"objects": [
                    o.model_copy(update={"pose": None}) for o in case.scene.objects]})
                a = arrange(name, case.instruction, scene=objects, seed=seed, registry=reg)
            doc = {"case": tag, "seconds": time.perf_counter() - t0,
                   "layout": json.loads(a.layout.model_dump_json())}
            (out / f"{tag}.json").write_text(json.dumps(doc))
            print(f"{tag}: ok={a.ok} {time.perf_counter() - t0:.1f}s", flush=True)


def judge(folder: Path) -> tuple[dict, list[str]]:
    from setitup.evaluation import authors
    from setitup.models import GroundRelation, Scene

    c: collections.Counter = collections.Counter()
    rejected: collections.Counter = collections.Counter()
    notes = []
    margins = []
    for path in sorted(folder.glob("*.json")):
        doc = json.loads(path.read_text())
        lay = doc["layout"]
        scene = Scene.model_validate(lay["scene"])
        rels = [GroundRelation.model_validate(g) for g in lay["relations"]]
        report = lay.get("report") or {}
        c["layouts"] += 1
        c["ok"] += all(r["holds"] for r in report.get("relations", [])) and not report.get(
            "collisions") and not report.get("off_table")
        c["objects"] += len(scene.objects)
        off = authors.not_square(scene)
        c["not_square"] += len(off)
        if off:
            notes.append(f"{doc['case']}: not square: {', '.join(off)}")
        verdicts = authors.judge(scene, rels)
        for g, v in zip(rels, verdicts, strict=True):
            if v is None:
                continue
            c["judged"] += 1
            c["accepted"] += bool(v)
            if not v:
                why = authors.explain(scene, g.relation, tuple(g.objects))
                rejected[g.relation, why or "UNEXPLAINED"] += 1
            if g.relation == "on_top_of":
                c["on_top_of"] += 1
                c["on_top_of_contained"] += bool(v)
        for check in report.get("relations", []):
            if check.get("margin") is not None:
                margins.append(check["margin"])
        c["seconds"] += doc["seconds"]
    c["margins"] = len(margins)
    c["margin_nonpositive"] = sum(m <= 0 for m in margins)
    c["margin_min"] = min(margins) if margins else float("nan")
    c["margin_below_001"] = sum(m < 0.01 for m in margins)
    return {"counts": c, "rejected": rejected}, notes


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--generate", type=Path)
    p.add_argument("--judge", type=Path, nargs="+")
    p.add_argument("--seeds", default="0-4")
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    if args.generate:
        generate(args.generate, _seeds(args.seeds))
        return 0
    lines = ["# tidiness, judged by setitup.evaluation.authors (python -m benchmarks.tidy)"]
    for folder in args.judge:
        res, notes = judge(folder)
        c, rej = res["counts"], res["rejected"]
        commit = (folder / "COMMIT").read_text().strip() if (folder / "COMMIT").exists() else "?"
        lines += [
            "", f"## {folder.name} (commit {commit})",
            f"layouts {c['layouts']}, ok by their own report {c['ok']}, "
            f"mean {c['seconds'] / max(c['layouts'], 1):.2f} s per arrange",
            f"objects square: {c['objects'] - c['not_square']}/{c['objects']} "
            f"({100 * (1 - c['not_square'] / max(c['objects'], 1)):.1f}%)",
            f"planned on_top_of wholly contained: {c['on_top_of_contained']}/{c['on_top_of']}",
            f"planned relations the authors' rules accept: {c['accepted']}/{c['judged']} "
            f"({100 * c['accepted'] / max(c['judged'], 1):.1f}%)",
            "rejected, by type and the rule difference that explains it:",
            *[f"  {k[0]} {v}: {k[1]}" for k, v in rej.most_common()],
            (f"relation margins reported: {c['margins']}, not positive: "
             f"{c['margin_nonpositive']}, below 0.01: {c['margin_below_001']}, smallest "
             f"{c['margin_min']:.4f}")
            if c["margins"] else "relation margins: not in the reports",
        ]
        lines += [f"  {n}" for n in notes[:30]]
        if len(notes) > 30:
            lines.append(f"  ... {len(notes) - 30} more")
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if args.out:
        args.out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
