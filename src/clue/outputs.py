"""Checks on the files a command will write, made before it does any work.

An episode or a survey can take minutes; finding out at the end that ``--png`` names a
folder that is a file, a read-only filesystem or an extension matplotlib cannot write
would lose that work. So commands check their output paths first, and a bad one is one
:class:`OutputPathError` line naming the option.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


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
    if path.is_dir():
        raise OutputPathError(option, path, "is a folder, not a file")
    _no_file_above(path, option)
    check_output_dir(path.parent, option)
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputPathError(option, path, "the file exists and is not writable")
    return path


def check_image_file(path: Path, option: str) -> Path:
    """:func:`check_output_file` for a picture matplotlib will write."""
    return check_output_file(path, option, image_suffixes())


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
