"""No credential leaves the process: plan, arrange --json, batch, eval and logs, with a fake
key in every place one can be given (the environment, ``api_key``, a header, a base URL's user
and token, a base URL in the environment), through the real litellm provider answering with
its own ``mock_response`` (no network). Every byte printed and every file written is searched.
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

if importlib.util.find_spec("litellm") is None:  # not imported here: collection stays fast
    pytest.skip("the llm extra (litellm) is not installed", allow_module_level=True)

import setitup_providers.litellm_provider as lp

from setitup_cli.app import app

pytestmark = pytest.mark.integration

runner = CliRunner()
OBJ = "serving_plate_1,fork_1,knife_1,glass_1"
ANSWER = json.dumps([["near_front_edge", "serving_plate_1"], ["central_column", "serving_plate_1"],
                     ["left_of", "fork_1", "serving_plate_1"], ["near_front_edge", "fork_1"],
                     ["right_of", "knife_1", "serving_plate_1"], ["near_front_edge", "knife_1"],
                     ["right_of", "glass_1", "knife_1"]])
SECRETS = {
    "environment key": "sk-envfake-0123456789abcdefXYZ",
    "api_key option": "optfake-key-5555-abcdef",
    "header": "hdrfake-token-6666-abcdef",
    "base URL password": "urlpwfake-7777",
    "base URL token": "urltokfake-8888",
    "environment base URL password": "envbasepwfake-9999",
}
BASE = (f"https://alice:{SECRETS['base URL password']}@127.0.0.1:9/v1"
        f"?token={SECRETS['base URL token']}")
OPTIONS = ["--llm-option", f"api_key={SECRETS['api_key option']}",
           "--llm-option", "extra_headers=" + json.dumps(
               {"Authorization": f"Bearer {SECRETS['header']}"}),
           "--llm-option", "mock_response=" + json.dumps(ANSWER)]


@pytest.fixture
def places(tmp_path, monkeypatch):
    """Where files may be written: the user dirs (cache, log, templates) and the outputs."""
    monkeypatch.setenv("SETITUP_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setenv("SETITUP_DATA_DIR", str(tmp_path / "data"))
    monkeypatch.setenv("OPENAI_API_KEY", SECRETS["environment key"])
    monkeypatch.setattr(lp, "_sleep", lambda _s: None)
    return tmp_path


def _leaks(text: str) -> list[str]:
    return [place for place, secret in SECRETS.items() if secret in text]


def _files_with_leaks(root: Path) -> dict[str, list[str]]:
    found = {}
    for path in sorted(root.rglob("*")):
        if path.is_file() and (leaks := _leaks(path.read_bytes().decode("utf-8", "replace"))):
            found[str(path.relative_to(root))] = leaks
    return found


def test_no_credential_reaches_any_output_or_file(places, monkeypatch, tmp_path_factory):
    printed: list[str] = []

    def run(*args: str, code: tuple[int, ...] = (0,)):
        result = runner.invoke(app, list(args))
        printed.append(result.stdout + result.stderr)
        assert result.exit_code in code, (args[0], result.exit_code, result.stderr[-600:])
        assert "Traceback" not in result.stdout + result.stderr
        return result

    common = ["-f", "dining", "-i", "table for one", "-o", OBJ, "-p", "setitup",
              "-m", "gpt-4o-mini", "--api-base", BASE, *OPTIONS]
    plan = run("plan", *common, "--json")
    assert json.loads(plan.stdout)["model"] == (
        "litellm:gpt-4o-mini@https://***@127.0.0.1:9/v1?token=***")
    run("arrange", *common, "--json", "--no-render", "--out", str(places / "arranged"),
        code=(0, 1))
    doc = json.loads((places / "arranged" / "layout.json").read_text())
    assert doc["report"]["model"].startswith("litellm:gpt-4o-mini@https://***@")

    batch = tmp_path_factory.mktemp("input") / "requests.jsonl"  # the user's own file
    lines = [{"id": "at-url", "family": "dining", "instruction": "table for one",
              "objects": OBJ.split(","), "planner": "setitup",
              "model": f"openai/gpt-4o-mini@{BASE}"},
             {"id": "bad-model", "family": "dining", "instruction": "table for one",
              "objects": OBJ.split(","), "planner": "setitup",
              "model": f"no-such-provider-model@{BASE}"}]
    batch.write_text("\n".join(json.dumps(line) for line in lines) + "\n")
    run("batch", str(batch), "--out", str(places / "batch"), "--no-render", *OPTIONS,
        code=(1,))
    records = (places / "batch" / "results.jsonl").read_text()
    assert '"status": "failed"' in records and '"status": "ok"' in records

    # the environment's base URL with a password, and an unreachable server's error
    monkeypatch.setenv("OPENAI_API_BASE",
                       f"http://bob:{SECRETS['environment base URL password']}@127.0.0.1:9/v1")
    run("plan", "-f", "dining", "-i", "table for one", "-o", OBJ, "-p", "setitup",
        "-m", "gpt-4o-mini", *OPTIONS)
    failed = run("plan", "-f", "dining", "-i", "table for two", "-o", OBJ, "-p", "setitup",
                 "-m", "gpt-4o-mini", "--api-base", BASE,
                 "--llm-option", f"api_key={SECRETS['api_key option']}", code=(2,))
    assert "cannot reach https://***@127.0.0.1:9/v1?token=***" in failed.stderr

    rows = json.loads(run("logs", "list", "--json", "-n", "100").stdout)
    assert len(rows) >= 6
    for row in rows:
        run("logs", "show", str(row["id"]))
        run("logs", "show", str(row["id"]), "--json")

    for text in printed:
        assert _leaks(text) == [], [line for line in text.splitlines() if _leaks(line)][:3]
    assert len(list(places.rglob("*.sqlite3*"))) >= 2  # the log and the cache were searched
    assert _files_with_leaks(places) == {}
