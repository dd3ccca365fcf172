"""Every development request read from its prose, its reading written as a request model
(``plan.request``), given back alone (no prose): does it plan the same relations?

    python -m benchmarks.request_round_trip

Prints one line per request whose relations differ and the count that plan the same; the
output with its commit is kept in docs/results/request.txt.
"""

from __future__ import annotations

import json
import subprocess
import time

from benchmarks import devsets
from setitup import api
from setitup.calls import combine
from setitup.planning import plan as run_plan
from setitup.request import Request


def main() -> None:
    reg = api.registry()
    same = differ = skipped = 0
    started = time.perf_counter()
    for rid, family, text, objects in devsets.requests():
        fam = reg.family(family)
        try:
            scene = api.family_objects(family, objects, reg)
        except Exception as exc:
            print(f"{rid}: skipped ({exc})")
            skipped += 1
            continue
        read = run_plan(fam, text, scene, "offline", reg)
        saved = Request.model_validate(json.loads(read.request.model_dump_json()))
        again = run_plan(fam, "", scene, "offline", reg, request=combine(saved))
        if sorted(map(str, again.relations)) == sorted(map(str, read.relations)):
            same += 1
        else:
            differ += 1
            print(f"{rid}: differs: {text[:70]}")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    print(f"{same}/{same + differ} development requests plan the same relations from their "
          f"request model alone ({skipped} skipped; {time.perf_counter() - started:.0f} s; "
          f"commit {commit})")


if __name__ == "__main__":
    main()
