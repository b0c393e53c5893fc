"""Checks on the files a command will write, made before it does any work, and writes
that cannot destroy.

An episode or a survey can take minutes; finding out at the end that ``--png`` names a
folder that is a file, a read-only filesystem, a name too long for the filesystem, a
FIFO or an extension matplotlib cannot write would lose that work. So commands check
their output paths first, and a bad one is one :class:`OutputPathError` line naming the
option.

A file that exists is replaced only once its successor is whole: :func:`atomic_path`
gives a temporary name beside it, and the rename at the end is atomic, so a crash, a
kill or Ctrl-C mid-write leaves the old file (a map, a report, a recording) as it was.
"""

from __future__ import annotations

import os
import secrets
import stat
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clue.files import check_name, file_kind

if TYPE_CHECKING:
    from matplotlib.figure import Figure


class OutputPathError(ValueError):
    """An output path that cannot be written, naming the option and why."""

    def __init__(self, option: str, path: Path, why: str) -> None:
        super().__init__(f"{option} {path}: {why}")


def image_suffixes() -> set[str]:
    """The file extensions matplotlib can write (``.png``, ``.svg``, ``.pdf``, ...)."""
    from matplotlib.figure import Figure

    return {f".{k}" for k in Figure().canvas.get_supported_filetypes()}


def check_output_dir(path: Path, option: str) -> Path:
    """Make the folder ``path`` (and its parents) and check that files can be created
    in it."""
    _check_name(path, option)
    if path.exists() and not path.is_dir():
        raise OutputPathError(option, path, "is a file, not a folder")
    _no_file_above(path, option)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputPathError(option, path, f"cannot create the folder ({_why(e)})") from None
    try:  # a real probe: os.access says yes to root and no to nothing on some mounts
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as e:
        raise OutputPathError(option, path, f"the folder is not writable ({_why(e)})") from None
    return path


def check_output_file(path: Path, option: str, suffixes: set[str] | None = None) -> Path:
    """Check that the file ``path`` can be written: a known extension (when
    ``suffixes`` is given), not a folder, not an existing file one cannot overwrite, in
    a folder that exists (made if missing) and is writable."""
    if suffixes is not None and path.suffix.lower() not in suffixes:
        known = ", ".join(sorted(suffixes))
        raise OutputPathError(option, path, f"unknown extension {path.suffix or '(none)'!r}; "
                              f"use one of {known}")
    _check_name(path, option)
    if path.is_dir():
        raise OutputPathError(option, path, "is a folder, not a file")
    if path.exists() and not stat.S_ISREG(os.stat(path).st_mode):
        # a FIFO would block the write, a device would swallow it or worse
        raise OutputPathError(option, path, f"is {file_kind(os.stat(path).st_mode)}, not "
                              "a file")
    _no_file_above(path, option)
    check_output_dir(path.parent, option)
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputPathError(option, path, "the file exists and is not writable")
    return path


def check_image_file(path: Path, option: str) -> Path:
    """:func:`check_output_file` for a picture matplotlib will write."""
    return check_output_file(path, option, image_suffixes())


def _check_name(path: Path, option: str) -> None:
    if (why := check_name(path)) is not None:
        raise OutputPathError(option, path, why)


def unique_path(path: Path, taken: set[Path]) -> Path:
    """``path``, or ``stem-2.suffix``, ``stem-3.suffix``... : the first not in
    ``taken`` (the outputs of this run so far), which it joins."""
    out, n = path, 1
    while out in taken:
        n += 1
        out = path.with_name(f"{path.stem}-{n}{path.suffix}")
    taken.add(out)
    return out


@contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """A temporary name beside ``path`` (same folder, same suffix, so writers that go by
    the extension still do) to write the file or folder to. When the block ends without
    an error (or Ctrl-C) it is renamed to ``path``, atomically: until then an existing
    ``path`` stays as it was; otherwise it is removed."""
    if path.is_symlink():  # written where the link points, as a plain write would
        path = path.resolve()
    if path.exists() and not (path.is_file() or path.is_dir()):
        # a rename would put a plain file where a device or a FIFO was
        raise OutputPathError("output", path, f"is {file_kind(os.stat(path).st_mode)}, "
                              "not replaced")
    # the stem cut so that the twin of a 255-byte name is a legal name too
    stem = os.fsencode(path.stem)[:180].decode(errors="ignore")
    tmp = path.with_name(f".{stem}.{secrets.token_hex(4)}.tmp{path.suffix[:30]}")
    try:
        yield tmp
        if tmp.is_file():
            with tmp.open("rb+") as fh:  # on disk before the name points at it
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        _remove(tmp)
        raise
    try:  # the rename itself on disk; not every filesystem lets a folder be synced
        fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError:
        pass


def write_text_atomic(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` through :func:`atomic_path`."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path


def save_figure(fig: Figure, path: Path, **savefig: Any) -> Path:
    """Save a matplotlib figure to ``path``: its texts scrubbed of secrets (titles carry
    model text), written through :func:`atomic_path`; the figure is closed."""
    import matplotlib.pyplot as plt

    from clue.redact import scrub_figure

    try:
        scrub_figure(fig)
        with atomic_path(path) as tmp:
            fig.savefig(tmp, **savefig)
    finally:
        plt.close(fig)
    return path


def _remove(p: Path) -> None:
    import shutil

    try:
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink(missing_ok=True)
    except OSError:
        pass


def _no_file_above(path: Path, option: str) -> None:
    """The nearest existing path above ``path`` must be a folder: say which file is in
    the way (mkdir would only say "Not a directory")."""
    for up in path.parents:
        if up.exists():
            if not up.is_dir():
                raise OutputPathError(option, path, f"{up} is a file, not a folder")
            return


def _why(e: OSError) -> str:
    return e.strerror or type(e).__name__
