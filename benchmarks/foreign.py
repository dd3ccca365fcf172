"""Requests written by other people, and the silent misses among them:
``python -m benchmarks.foreign [--requests ../shared/requests]``.

Runs a foreign request set (``foreign_requests.py`` with its objective ``check.py`` judge,
as ``../shared/requests`` has it) through ``setitup.arrange`` in-process, seed 0, and prints
per request the judge's verdict, the layout's status and what the plan warned. A *silent
miss* is a request the judge fails that came back ``ok`` with no warning: the thing issue 28
forbids. The judge is the set's own code, read from the folder given; nothing of it is copied
here.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

from setitup.arrangement import arrange


def run(folder: Path, only: set[str]) -> tuple[int, int, int]:
    sys.path.insert(0, str(folder.resolve()))
    requests = importlib.import_module("foreign_requests")
    judge = importlib.import_module("check")
    passed = counted = silent = 0
    for rid, family, instruction, objects in requests.R:
        if only and rid not in only:
            continue
        a = arrange(family, instruction, judge.fix_names(objects), seed=0)
        doc = a.document()
        try:
            verdict = judge.judge(rid, judge.L(doc))
        except (KeyError, ValueError):
            verdict = False
        if verdict is None:
            continue
        counted += 1
        passed += bool(verdict)
        warned = doc["report"]["warnings"]
        quiet = not verdict and a.ok and not warned
        silent += quiet
        tag = "PASS" if verdict else ("FAIL silent" if quiet else "FAIL warned")
        status = doc["report"]["status"]
        print(f"{rid} {tag:<11} {status:<11} {instruction[:60]}")
        for w in warned:
            print(f"      warning: {w}")
    print(f"foreign requests: {passed}/{counted} understood; silent misses: {silent}")
    return passed, counted, silent


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--requests", type=Path, default=Path("../shared/requests"),
                   help="folder with foreign_requests.py and check.py")
    p.add_argument("--only", default="", help="comma-separated request ids")
    args = p.parse_args()
    run(args.requests, set(filter(None, args.only.split(","))))


if __name__ == "__main__":
    main()
