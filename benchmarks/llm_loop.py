"""The paper's planner with a model in the loop, measured through the development sets' own
checkers: every prompt the ``setitup`` planner sends goes to a folder (the ``relay``
provider), whoever answers it (an assistant model given the prompt alone) writes the answer
beside it, and each set's checker judges the layouts as it judges the offline planner's.

    python -m benchmarks.llm_loop --relay /tmp/relay --streams dining:D01-D08 ...

Each stream is ``NAME:IDS`` (a set's ids, ``A-B`` for a range, or ``+``-joined) and gets the
folder ``RELAY/NAME/q``: one answerer per stream. The folders share the model id ``relay:q``,
so the rule template of a family is induced once for all streams (``--induce FAMILY:NAME``
asks stream NAME's answerer for it first). Prints each request's verdict and, per set, the
share understood; with ``--record FILE`` (alone: from the log of an earlier run) writes every
request of the run (from the LLM log) as a replay fixture: per request, the answers in the
order the planner asked, and what they give replayed (``tests/planning/test_recorded.py``).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SETS = {"foreign": ROOT.parent / "shared" / "requests" / "check.py",
        "set2": ROOT.parent / "shared" / "requests" / "set2" / "check.py",
        "set3": ROOT.parent / "shared" / "requests" / "set3" / "check.py"}
WRAPPER = """#!/bin/sh
exec {setitup} "$@" --planner setitup --model relay:{folder}
"""


def ids(spec: str) -> list[str]:
    out = []
    for part in spec.split("+"):
        m = re.fullmatch(r"([A-Z]+)(\d+)-\1?(\d+)", part)
        if m:
            out += [f"{m.group(1)}{i:0{len(m.group(2))}d}"
                    for i in range(int(m.group(2)), int(m.group(3)) + 1)]
        else:
            out.append(part)
    return out


def run_stream(name: str, set_name: str, only: list[str], relay: Path, setitup: str,
               results: dict) -> None:
    folder = relay / name / "q"
    folder.mkdir(parents=True, exist_ok=True)
    wrapper = relay / name / "setitup"
    wrapper.write_text(WRAPPER.format(setitup=setitup, folder=folder))
    wrapper.chmod(0o755)
    proc = subprocess.run([sys.executable, str(SETS[set_name]), "--setitup", str(wrapper),
                           "--only", ",".join(only)], capture_output=True, text=True)
    results[name] = proc.stdout + proc.stderr


def recorded(model: str = "relay:q") -> list[dict]:
    """Every request the run planned, from the LLM log: its family, instruction, objects and
    the answers in the order the planner asked (the family's rule template first)."""
    from setitup.llm.store import Store

    rows = sorted(Store().logs(100_000, model=model), key=lambda r: r["id"])
    templates: dict[str, str] = {}
    requests: dict[str, dict] = {}
    for row in rows:
        if row["error"] or row["response"] is None:
            continue
        messages = json.loads(row["messages"])
        first = messages[0]["content"]
        family = re.search(r"functional object arrangements for ([\w ]+?) using", first)
        family = family.group(1).replace(" ", "_") if family else "?"
        if row["purpose"] == "induction":
            templates[family] = row["response"]
            continue
        binding = next((m["content"] for m in messages if m["role"] == "user"
                        and "Here is the new user instruction" in m["content"]), "")
        said = re.search(r"User instruction: (.*)\nObject list: (\[.*?\])", binding)
        if not said:
            continue
        instruction, objects = said.group(1), json.loads(said.group(2))
        if row["purpose"] == "binding":
            requests[instruction] = {"family": family, "instruction": instruction,
                                     "objects": objects,
                                     "answers": [templates.get(family, ""), row["response"]]}
        elif instruction in requests:
            requests[instruction]["answers"].append(row["response"])
    return list(requests.values())


def _object_specs() -> dict[str, list[str]]:
    """Each development request's objects as the checkers give them (with the sizes of
    objects a catalog lacks: ``phone:0.08x0.16``), by instruction."""
    from benchmarks import devsets

    out = {}
    for _rid, _family, text, objects in devsets.requests():
        fixed = []
        for o in objects:  # as the foreign checker's fix_names writes 'name:LxD_N'
            m = re.fullmatch(r"(\w+):([\d.]+x[\d.]+)_(\d+)", o)
            fixed.append(f"{m[1]}_{m[3]}:{m[2]}" if m else o)
        out[text] = fixed
    return out


def record(path: Path) -> None:
    """The run's requests as a replay fixture: each family's rule template once, and per
    request its answers after the template, with the relations and rounds they give when
    replayed without the quick grounding (what ``tests/planning/test_recorded.py`` checks)."""
    import tempfile

    from setitup import api

    specs = _object_specs()
    templates, out = {}, []
    for item in recorded():
        item["objects"] = specs.get(item["instruction"], item["objects"])
        template, *answers = item.pop("answers")
        templates.setdefault(item["family"], template)
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as handle:
            json.dump([templates[item["family"]], *answers], handle)
        try:
            plan = api.plan(item["family"], item["instruction"], item["objects"], "setitup",
                            model=f"script:{handle.name}", options={"ground_check": False})
        except Exception as exc:
            item["error"] = str(exc)
        else:
            item.update({"relations": sorted(map(str, plan.relations)),
                         "rounds": len(plan.rounds),
                         "unresolved": [p.kind for p in plan.unresolved]})
        finally:
            Path(handle.name).unlink()
        out.append({**item, "answers": answers})
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"templates": templates, "requests": out}, indent=1) + "\n")
    print(f"recorded {len(out)} requests in {path}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--relay", type=Path, required=True)
    ap.add_argument("--streams", nargs="*", default=[], help="NAME:SET:IDS")
    ap.add_argument("--induce", nargs="*", default=[], help="FAMILY:STREAM")
    ap.add_argument("--setitup", default=str(ROOT / ".venv" / "bin" / "setitup"))
    ap.add_argument("--record", type=Path, help="write the run's answers as a fixture")
    args = ap.parse_args()
    if args.record and not args.streams:
        return record(args.record)
    inductions = []
    for item in args.induce:  # each family's template first, all at once
        family, stream = item.split(":")
        folder = args.relay / stream / "q"
        folder.mkdir(parents=True, exist_ok=True)
        inductions.append(subprocess.Popen([args.setitup, "induce", "-f", family, "-m",
                                            f"relay:{folder}"], env=os.environ))
    if any(p.wait() for p in inductions):
        sys.exit("an induction failed")
    results: dict[str, str] = {}
    threads = []
    for spec in args.streams:
        name, set_name, which = spec.split(":")
        t = threading.Thread(target=run_stream, args=(name, set_name, ids(which), args.relay,
                                                      args.setitup, results))
        t.start()
        threads.append(t)
    for t in threads:
        t.join()
    verdicts = {}
    for name, text in results.items():
        print(f"== {name}\n{text}")
        for m in re.finditer(r"^(\w+)\s+(PASS|FAIL|ERROR)\b", text, re.M):
            verdicts[m.group(1)] = m.group(2)
    passed = sum(v == "PASS" for v in verdicts.values())
    print(json.dumps({"understood": passed, "of": len(verdicts), "verdicts": verdicts}))
    if args.record:
        record(args.record)


if __name__ == "__main__":
    main()
