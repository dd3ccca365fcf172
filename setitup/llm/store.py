"""The response cache, the exchange log and the spending ledger, in SQLite.

The cache key is ours: SHA-256 over canonical JSON (sorted keys, no whitespace) of the model
id, the messages, every parameter and the schema. litellm's own cache keys depend on argument
order and have had copy bugs, and a reproducible rerun of ``setitup eval`` depends on the key.
A credential's value is never in the key (nor anywhere in these files): only that one was
given (``<set>``), so a rotated key still hits the cache. Base URLs the provider reads from the
environment are part of the model's settings and so of the key.

The log records every exchange, cached or not, like ``llm logs``, through ``redact``: no API
key is ever written. The ledger records what each run (a plan, an evaluation, a batch) has
spent, so several worker processes stop at one shared ``--max-cost``.

Every file is opened in WAL mode (readers never block the one writer), each connection is
closed after its transaction, and a SQLite failure (a locked or unwritable file) is a
one-line ``StoreError`` naming the file.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from setitup.errors import SetItUpError
from setitup.llm.redact import MASK, is_credential_name, public_params, redact, redact_data
from setitup.paths import cache_dir, data_dir

#: Seconds a connection waits for another process's write before giving up.
BUSY_TIMEOUT = 30.0


class StoreError(SetItUpError):
    """The cache, log or ledger file cannot be used (locked, unwritable, not SQLite)."""


def canonical(data: Any) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False,
                      default=str)


def key_params(params: dict[str, Any]) -> dict[str, Any]:
    """Every parameter, with a credential's value replaced by the fact that one was given;
    headers keep their names, and their values where they are not credentials."""
    out: dict[str, Any] = {}
    for name, value in params.items():
        if is_credential_name(name):
            out[name] = "<set>" if value else None
        elif name.lower() in ("headers", "extra_headers") and isinstance(value, dict):
            out[name] = {h: "<set>" if is_credential_name(str(h)) else redact_data(v)
                         for h, v in value.items()}
        else:
            out[name] = redact_data(value)
    return out


def cache_key(model: str, messages: list[dict[str, str]], params: dict[str, Any],
              schema: dict[str, Any] | None) -> str:
    payload = {"model": model, "messages": messages, "params": key_params(params),
               "schema": schema}
    return hashlib.sha256(canonical(payload).encode()).hexdigest()


_CACHE_SCHEMA = ("CREATE TABLE IF NOT EXISTS responses (key TEXT PRIMARY KEY, model TEXT, "
                 "response TEXT, created REAL)")
_LOG_SCHEMA = ("CREATE TABLE IF NOT EXISTS exchanges (id INTEGER PRIMARY KEY AUTOINCREMENT, "
               "created REAL, model TEXT, purpose TEXT, key TEXT, messages TEXT, params TEXT, "
               "schema TEXT, response TEXT, error TEXT, cached INTEGER, seconds REAL, "
               "input_tokens INTEGER, output_tokens INTEGER, cost_usd REAL)")
#: Columns added after the first release: a log file made before gets them on open.
_LOG_COLUMNS = {"finish_reason": "TEXT", "cost_when_made": "REAL"}
_LEDGER_SCHEMA = ("CREATE TABLE IF NOT EXISTS ledger (run TEXT PRIMARY KEY, spent REAL, "
                  "reserved REAL, updated REAL)")


class Store:
    """One SQLite file per role: ``cache_path`` for answers, ``log_path`` for exchanges and
    the spending ledger."""

    def __init__(self, cache_path: Path | None = None, log_path: Path | None = None):
        self.cache_path = cache_path or cache_dir() / "llm-cache.sqlite3"
        self.log_path = log_path or data_dir() / "llm-logs.sqlite3"

    @contextmanager
    def _open(self, path: Path, *schemas: str, immediate: bool = False
              ) -> Iterator[sqlite3.Connection]:
        """One transaction on ``path``: committed on success, rolled back on error, and the
        connection closed either way."""
        db = None
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            db = sqlite3.connect(path, timeout=BUSY_TIMEOUT, isolation_level=None)
            db.execute("PRAGMA journal_mode=WAL")
            for schema in schemas:
                db.execute(schema)
            if path == self.log_path:
                self._migrate(db)
            db.execute("BEGIN IMMEDIATE" if immediate else "BEGIN")
            yield db
            db.execute("COMMIT")
        except sqlite3.Error as exc:
            if db is not None and db.in_transaction:
                db.execute("ROLLBACK")
            raise StoreError(f"the LLM store {path} cannot be used: {exc} (another setitup "
                             "may hold it, or it is not writable)") from None
        except OSError as exc:
            raise StoreError(f"the LLM store {path} cannot be used: "
                             f"{exc.strerror or exc}") from None
        finally:
            if db is not None:
                db.close()

    @staticmethod
    def _migrate(db: sqlite3.Connection) -> None:
        have = {row[1] for row in db.execute("PRAGMA table_info(exchanges)")}
        for column, kind in _LOG_COLUMNS.items():
            if column not in have:
                db.execute(f"ALTER TABLE exchanges ADD COLUMN {column} {kind}")

    def _cache(self):
        return self._open(self.cache_path, _CACHE_SCHEMA)

    def _log(self, immediate: bool = False):
        return self._open(self.log_path, _LOG_SCHEMA, _LEDGER_SCHEMA, immediate=immediate)

    # -- cache ----------------------------------------------------------------------------

    def get(self, key: str) -> dict[str, Any] | None:
        with self._cache() as db:
            row = db.execute("SELECT response FROM responses WHERE key = ?", (key,)).fetchone()
        try:
            return json.loads(row[0]) if row else None
        except ValueError:
            return None  # a damaged row is a miss; the next answer replaces it

    def put(self, key: str, model: str, response: dict[str, Any]) -> None:
        with self._cache() as db:
            db.execute("INSERT OR REPLACE INTO responses VALUES (?, ?, ?, ?)",
                       (key, redact(model), canonical(redact_data(response)), time.time()))

    # -- log ------------------------------------------------------------------------------

    def log(self, *, model: str, purpose: str, key: str, messages: list[dict[str, str]],
            params: dict[str, Any], schema: dict[str, Any] | None, response: str | None,
            error: str | None, cached: bool, seconds: float, input_tokens: int = 0,
            output_tokens: int = 0, cost_usd: float = 0.0, finish_reason: str | None = None,
            cost_when_made: float | None = None) -> int:
        row = (time.time(), redact(model), purpose, key, redact(canonical(messages)),
               canonical(public_params(params)), canonical(schema) if schema else None,
               redact(response) if response is not None else None,
               redact(error) if error else None, int(cached), seconds, input_tokens,
               output_tokens, cost_usd, finish_reason, cost_when_made)
        with self._log() as db:
            cur = db.execute("INSERT INTO exchanges (created, model, purpose, key, messages, "
                             "params, schema, response, error, cached, seconds, input_tokens, "
                             "output_tokens, cost_usd, finish_reason, cost_when_made) VALUES "
                             "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", row)
            return int(cur.lastrowid or 0)

    def logs(self, limit: int = 20, model: str | None = None,
             purpose: str | None = None) -> list[dict[str, Any]]:
        """The newest exchanges first."""
        if not self.log_path.exists():
            return []
        query, args = "SELECT * FROM exchanges WHERE 1", ()
        if model:
            query, args = query + " AND model = ?", (*args, model)
        if purpose:
            query, args = query + " AND purpose = ?", (*args, purpose)
        with self._log() as db:
            db.row_factory = sqlite3.Row
            rows = db.execute(query + " ORDER BY id DESC LIMIT ?", (*args, limit)).fetchall()
            return [dict(r) for r in rows]

    def log_entry(self, entry_id: int) -> dict[str, Any] | None:
        if not self.log_path.exists():
            return None
        with self._log() as db:
            db.row_factory = sqlite3.Row
            row = db.execute("SELECT * FROM exchanges WHERE id = ?", (entry_id,)).fetchone()
            return dict(row) if row else None

    # -- ledger ---------------------------------------------------------------------------

    def reserve(self, run: str, estimate: float, limit: float) -> float | None:
        """Set ``estimate`` dollars aside for ``run``'s next call if what the run spent and
        set aside so far plus it stays within ``limit``; returns what is already committed
        when it would not (the call must not be made), else ``None``."""
        with self._log(immediate=True) as db:
            row = db.execute("SELECT spent, reserved FROM ledger WHERE run = ?",
                             (run,)).fetchone()
            spent, reserved = row if row else (0.0, 0.0)
            if spent + reserved + estimate > limit:
                return spent + reserved
            db.execute("INSERT OR REPLACE INTO ledger VALUES (?, ?, ?, ?)",
                       (run, spent, reserved + estimate, time.time()))
        return None

    def settle(self, run: str, estimate: float, cost: float) -> None:
        """Replace a reservation of ``estimate`` by what the call cost."""
        with self._log(immediate=True) as db:
            row = db.execute("SELECT spent, reserved FROM ledger WHERE run = ?",
                             (run,)).fetchone()
            spent, reserved = row if row else (0.0, 0.0)
            db.execute("INSERT OR REPLACE INTO ledger VALUES (?, ?, ?, ?)",
                       (run, spent + cost, max(0.0, reserved - estimate), time.time()))

    def spent(self, run: str) -> float:
        with self._log() as db:
            row = db.execute("SELECT spent FROM ledger WHERE run = ?", (run,)).fetchone()
        return float(row[0]) if row else 0.0


__all__ = ["MASK", "Store", "StoreError", "cache_key", "canonical", "key_params"]
