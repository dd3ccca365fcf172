"""The response cache and the exchange log, in SQLite.

The cache key is ours: SHA-256 over canonical JSON (sorted keys, no whitespace) of the model
id, the messages, the parameters and the schema. litellm's own cache keys depend on argument
order and have had copy bugs, and a reproducible rerun of ``setitup eval`` depends on the key.
The log records every exchange, cached or not, like ``llm logs``; parameters that look like
secrets are dropped and the values of secret-looking environment variables are masked, so no
API key is ever written.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sqlite3
import time
from pathlib import Path
from typing import Any

from setitup.paths import cache_dir, data_dir

_SECRET_NAME = re.compile(r"(key|token|secret|password|authorization|credential)", re.I)


def canonical(data: Any) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False,
                      default=str)


def cache_key(model: str, messages: list[dict[str, str]], params: dict[str, Any],
              schema: dict[str, Any] | None) -> str:
    payload = {"model": model, "messages": messages, "params": public_params(params),
               "schema": schema}
    return hashlib.sha256(canonical(payload).encode()).hexdigest()


def public_params(params: dict[str, Any]) -> dict[str, Any]:
    """Parameters without anything that looks like a credential."""
    return {k: v for k, v in params.items() if not _SECRET_NAME.search(k)}


def mask_secrets(text: str) -> str:
    """``text`` with the values of secret-looking environment variables replaced."""
    for name, value in os.environ.items():
        if len(value) >= 8 and _SECRET_NAME.search(name) and value in text:
            text = text.replace(value, f"<{name}>")
    return text


class Store:
    """One SQLite file per role: ``cache_path`` for answers, ``log_path`` for exchanges."""

    def __init__(self, cache_path: Path | None = None, log_path: Path | None = None):
        self.cache_path = cache_path or cache_dir() / "llm-cache.sqlite3"
        self.log_path = log_path or data_dir() / "llm-logs.sqlite3"

    @staticmethod
    def _connect(path: Path, schema: str) -> sqlite3.Connection:
        path.parent.mkdir(parents=True, exist_ok=True)
        db = sqlite3.connect(path, timeout=30)
        db.execute(schema)
        return db

    def _cache(self) -> sqlite3.Connection:
        return self._connect(self.cache_path, "CREATE TABLE IF NOT EXISTS responses (key TEXT "
                             "PRIMARY KEY, model TEXT, response TEXT, created REAL)")

    def _log(self) -> sqlite3.Connection:
        return self._connect(self.log_path, "CREATE TABLE IF NOT EXISTS exchanges (id INTEGER "
                             "PRIMARY KEY AUTOINCREMENT, created REAL, model TEXT, purpose TEXT, "
                             "key TEXT, messages TEXT, params TEXT, schema TEXT, response TEXT, "
                             "error TEXT, cached INTEGER, seconds REAL, input_tokens INTEGER, "
                             "output_tokens INTEGER, cost_usd REAL)")

    def get(self, key: str) -> dict[str, Any] | None:
        with self._cache() as db:
            row = db.execute("SELECT response FROM responses WHERE key = ?", (key,)).fetchone()
        return json.loads(row[0]) if row else None

    def put(self, key: str, model: str, response: dict[str, Any]) -> None:
        with self._cache() as db:
            db.execute("INSERT OR REPLACE INTO responses VALUES (?, ?, ?, ?)",
                       (key, model, canonical(response), time.time()))

    def log(self, *, model: str, purpose: str, key: str, messages: list[dict[str, str]],
            params: dict[str, Any], schema: dict[str, Any] | None, response: str | None,
            error: str | None, cached: bool, seconds: float, input_tokens: int = 0,
            output_tokens: int = 0, cost_usd: float = 0.0) -> int:
        row = (time.time(), model, purpose, key, mask_secrets(canonical(messages)),
               mask_secrets(canonical(public_params(params))),
               canonical(schema) if schema else None,
               mask_secrets(response) if response is not None else None,
               mask_secrets(error) if error else None, int(cached), seconds, input_tokens,
               output_tokens, cost_usd)
        with self._log() as db:
            cur = db.execute("INSERT INTO exchanges (created, model, purpose, key, messages, "
                             "params, schema, response, error, cached, seconds, input_tokens, "
                             "output_tokens, cost_usd) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                             "?, ?, ?)", row)
            return int(cur.lastrowid or 0)

    def logs(self, limit: int = 20, model: str | None = None) -> list[dict[str, Any]]:
        """The newest exchanges first."""
        if not self.log_path.exists():
            return []
        query = "SELECT * FROM exchanges"
        args: tuple = ()
        if model:
            query, args = query + " WHERE model = ?", (model,)
        query += " ORDER BY id DESC LIMIT ?"
        with self._log() as db:
            db.row_factory = sqlite3.Row
            return [dict(r) for r in db.execute(query, (*args, limit)).fetchall()]

    def log_entry(self, entry_id: int) -> dict[str, Any] | None:
        if not self.log_path.exists():
            return None
        with self._log() as db:
            db.row_factory = sqlite3.Row
            row = db.execute("SELECT * FROM exchanges WHERE id = ?", (entry_id,)).fetchone()
        return dict(row) if row else None
