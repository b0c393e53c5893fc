"""The user's cache folder: what takes long to compute and is the same every run (text
embeddings of a fixed vocabulary), kept between runs. Losing it costs only time."""

from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path

import numpy as np
from numpy.typing import NDArray


def cache_dir() -> Path:
    """``$CLUE_CACHE_DIR``, else ``$XDG_CACHE_HOME/clue``, else ``~/.cache/clue``."""
    base = os.environ.get("CLUE_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "clue")
    return Path(base)


def write_atomic(path: Path, data: bytes) -> None:
    """Write a cache file atomically (episodes run in parallel processes)."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only home: everything still works, only slower next time


def load_array(path: Path, shape: tuple[int, ...]) -> NDArray[np.float32] | None:
    """A cached array of ``shape``, or None when absent, unreadable or of another shape."""
    if not path.exists():
        return None
    try:
        a = np.load(path, allow_pickle=False)
    except (OSError, ValueError):
        return None
    return a.astype(np.float32) if a.shape == shape else None


def save_array(path: Path, a: NDArray[np.floating]) -> None:
    """Cache ``a`` as float16 (embeddings rank the same; half the disk)."""
    buf = io.BytesIO()
    np.save(buf, np.asarray(a, np.float16), allow_pickle=False)
    write_atomic(path, buf.getvalue())
