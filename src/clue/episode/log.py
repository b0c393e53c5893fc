"""Crash-safe JSONL episode logs: one line per step, flushed and fsynced as written.

A crash loses at most the step in progress. API keys never reach the file: every
string is scrubbed (:mod:`clue.redact`). A log is created exclusively: a second run
that picks the same name fails at once instead of interleaving its records with the
first one's.

Pictures (the camera image of each inspection, the top-down picture at the end) are PNG
files in a folder beside the log, ``<stem>_files/``, named in the records relative to the
log's folder, so that ``clue report`` can make a page later from the log alone.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, TextIO

from clue.files import read_text
from clue.redact import scrub, secret_values

__all__ = ["EpisodeLog", "read_log", "scrub"]


class EpisodeLog:
    """Append-only JSONL writer on a new file (``FileExistsError`` if ``path`` exists).
    Use as a context manager or call :meth:`close`."""

    def __init__(self, path: str | Path, setup: dict[str, Any] | None = None) -> None:
        self.path = Path(path)
        # What the runner knows of the episode (environment, task id, seed...): the
        # recorder adds it to the log's first record, ``start``.
        self.setup: dict[str, Any] = dict(setup or {})
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._f: TextIO | None = self.path.open("x", encoding="utf-8")

    def write(self, record: dict[str, Any]) -> None:
        if self._f is None:
            raise ValueError("episode log is closed")
        self._f.write(json.dumps(scrub(record, secret_values()), default=_default) + "\n")
        self._f.flush()
        os.fsync(self._f.fileno())

    @property
    def assets(self) -> Path:
        """The folder of this log's pictures (made on the first one)."""
        return asset_dir(self.path)

    def save_image(self, name: str, rgb: Any) -> str:
        """Write an (H, W, 3) uint8 image as ``<stem>_files/<name>``; returns the name that
        records use (relative to the log's folder)."""
        from PIL import Image

        self.assets.mkdir(parents=True, exist_ok=True)
        Image.fromarray(rgb).save(self.assets / name, optimize=True)
        return asset_name(self.path, name)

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


def asset_dir(log_path: str | Path) -> Path:
    p = Path(log_path)
    return p.with_name(f"{p.stem}_files")


def asset_name(log_path: str | Path, name: str) -> str:
    """How a record names picture ``name`` of the log at ``log_path``."""
    return f"{asset_dir(log_path).name}/{name}"


MAX_LOG_BYTES = 256_000_000  # a 1000-step episode with long prompts is ~20 MB


def read_log(path: str | Path) -> list[dict[str, Any]]:
    """All complete records of a log, as written (a torn last line from a crash is
    skipped), through the bounded reader. ``clue report`` reads logs as untrusted input
    instead: :func:`clue.episode.log_schema.read_checked_log`."""
    out = []
    for line in read_text(path, MAX_LOG_BYTES, "episode log").splitlines():
        try:
            rec = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            continue
        if isinstance(rec, dict):
            out.append(rec)
    return out
