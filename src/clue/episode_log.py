"""Crash-safe JSONL episode logs: one line per step, flushed and fsynced as written.

A crash loses at most the step in progress. API keys never reach the file: every
string is scrubbed (:mod:`clue.redact`). A log is created exclusively: a second run
that picks the same name fails at once instead of interleaving its records with the
first one's.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, TextIO

from clue.redact import scrub, secret_values

__all__ = ["EpisodeLog", "read_log", "scrub"]


class EpisodeLog:
    """Append-only JSONL writer on a new file (``FileExistsError`` if ``path`` exists).
    Use as a context manager or call :meth:`close`."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f: TextIO | None = self.path.open("x", encoding="utf-8")

    def write(self, record: dict[str, Any]) -> None:
        if self._f is None:
            raise ValueError("episode log is closed")
        self._f.write(json.dumps(scrub(record, secret_values()), default=_default) + "\n")
        self._f.flush()
        os.fsync(self._f.fileno())

    def close(self) -> None:
        if self._f is not None:
            self._f.close()
            self._f = None

    def __enter__(self) -> EpisodeLog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _default(o: object) -> Any:
    try:
        import numpy as np

        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, np.generic):
            return o.item()
    except ImportError:  # pragma: no cover
        pass
    if hasattr(o, "model_dump"):
        return o.model_dump()
    return str(o)


def read_log(path: str | Path) -> list[dict[str, Any]]:
    """All complete records of a log (a torn last line from a crash is skipped)."""
    out = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return out
