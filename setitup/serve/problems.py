"""The server's one error format: ``{"error": "one line", "status": N}`` (docs/serve.md)."""

from __future__ import annotations

from fastapi.responses import JSONResponse


class HTTPProblem(Exception):
    """An error answered as ``{"error": message, "status": status}``."""

    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None):
        super().__init__(message)
        self.status, self.message, self.headers = status, message, headers or {}


def problem(status: int, message: str, headers: dict[str, str] | None = None) -> JSONResponse:
    """The JSON answer of an error, its text redacted (no key or token leaves)."""
    from setitup.llm.redact import redact

    return JSONResponse({"error": redact(message), "status": status}, status_code=status,
                        headers=headers)
