"""One bounded reader for every file that comes from outside.

Scene, task, config and scripted-reply files, recordings, replays and episode logs are
all read here, so each gets the same checks before a byte is parsed: the path is a
regular file (a FIFO would block the read for ever, ``/dev/zero`` would never end, a
folder is no file), its name fits the filesystem, and at most a cap of bytes is read.
YAML is parsed with YAML 1.2 booleans (``on:`` stays a key) and with a bound on the
size of the document once its aliases are expanded: 423 bytes of nested aliases
expand to a billion nodes, which nothing downstream could even print.

Every failure is one :class:`InputFileError` whose message names the file, where in
it, and why; callers with their own error type (``SceneError``, ``LLMError``...) turn
its parts into theirs.
"""

from __future__ import annotations

import errno
import os
import re
import stat
from pathlib import Path
from typing import Any

import yaml

MAX_NAME_BYTES = 255  # of one path component (ext4, xfs, btrfs, tmpfs, NTFS)
MAX_PATH_BYTES = 4096  # of a whole path (Linux PATH_MAX)
MAX_YAML_NODES = 1_000_000  # of a YAML document with its aliases expanded
MAX_YAML_DEPTH = 200  # nesting of YAML sequences and mappings


class InputFileError(ValueError):
    """A file that cannot be read as what it should be: ``path``, ``where`` in it (a
    line, or empty) and ``why``."""

    def __init__(self, path: str | Path, why: str, where: str = "") -> None:
        self.path, self.where, self.why = str(path), where, why
        super().__init__(f"{path}{f' {where}' if where else ''}: {why}")


def check_name(path: str | Path) -> str | None:
    """Why the name ``path`` cannot exist on this system (a component over 255 bytes,
    the whole over 4096), or None."""
    raw = os.fsencode(str(path))
    if len(raw) > MAX_PATH_BYTES:
        return f"the path is {len(raw)} bytes long; at most {MAX_PATH_BYTES}"
    longest = max(raw.split(b"/"), key=len)
    if len(longest) > MAX_NAME_BYTES:
        return (f"a name in the path is {len(longest)} bytes long; a file or folder name "
                f"is at most {MAX_NAME_BYTES}")
    return None


def file_kind(mode: int) -> str:
    """What a ``stat`` mode is, in words (for "... is a FIFO, not a file")."""
    for test, name in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket"), (stat.S_ISREG, "a file")):
        if test(mode):
            return name
    return "not a regular file"


def check_regular(path: str | Path, what: str = "file") -> os.stat_result:
    """The ``stat`` of ``path``, which must name an existing regular file."""
    if (bad := check_name(path)) is not None:
        raise InputFileError(path, bad)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise InputFileError(path, f"no such {what}") from None
    except OSError as e:
        raise InputFileError(path, f"cannot read the {what} ({_why(e)})") from None
    if not stat.S_ISREG(st.st_mode):
        raise InputFileError(path, f"is {file_kind(st.st_mode)}, not a regular {what}")
    return st


def read_bytes(path: str | Path, max_bytes: int, what: str = "file") -> bytes:
    """The bytes of the regular file ``path``, at most ``max_bytes`` of them (a larger
    file is refused, with both sizes)."""
    check_regular(path, what)
    try:
        # O_NONBLOCK: should the path have become a FIFO since the check, open returns
        # at once instead of waiting for a writer; fstat then refuses it.
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as e:
        raise InputFileError(path, f"cannot read the {what} ({_why(e)})") from None
    with os.fdopen(fd, "rb") as fh:
        mode = os.fstat(fh.fileno()).st_mode
        if not stat.S_ISREG(mode):
            raise InputFileError(path, f"is {file_kind(mode)}, not a regular {what}")
        try:
            data = fh.read(max_bytes + 1)
        except OSError as e:
            raise InputFileError(path, f"cannot read the {what} ({_why(e)})") from None
    if len(data) > max_bytes:
        size = os.path.getsize(path)
        raise InputFileError(path, f"{_mb(size)}; a {what} is at most {_mb(max_bytes)}")
    return data


def read_text(path: str | Path, max_bytes: int, what: str = "file",
              hint: str = "save it as UTF-8") -> str:
    """:func:`read_bytes` decoded as UTF-8 text (no NUL bytes)."""
    data = read_bytes(path, max_bytes, what)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputFileError(path, f"not UTF-8 text (byte {e.start}: binary, or another "
                             f"encoding such as UTF-16); {hint}") from None
    if "\x00" in text:
        raise InputFileError(path, "not a text file (it contains NUL bytes)")
    return text


# --------------------------------------------------------------------------- YAML


class _Loader(yaml.SafeLoader):
    """Safe YAML with YAML 1.2 booleans (only true/false: 1.1 reads the key ``on:`` as
    True) and a bound on the document's expanded size and depth."""

    def compose_document(self) -> Any:
        node = super().compose_document()
        _bounded(node)
        return node


_Loader.yaml_implicit_resolvers = {
    k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:bool"]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))


class YamlTooLarge(yaml.YAMLError):
    """A document whose aliases expand it past :data:`MAX_YAML_NODES` (or that refers
    to itself), or that nests deeper than :data:`MAX_YAML_DEPTH`."""


def _bounded(root: yaml.Node | None) -> None:
    """Count the nodes ``root`` stands for with every alias expanded (each distinct node
    once, memoised: linear in the document), refusing a cycle or too many."""
    sizes: dict[int, int] = {}
    busy: set[int] = set()

    def size(node: yaml.Node, depth: int) -> int:
        key = id(node)
        if key in sizes:
            return sizes[key]
        if depth > MAX_YAML_DEPTH:
            raise YamlTooLarge(f"nested deeper than {MAX_YAML_DEPTH} levels")
        if key in busy:
            raise YamlTooLarge("an alias refers to a node that holds it (a recursive "
                               "document)")
        busy.add(key)
        n = 1
        if isinstance(node, yaml.SequenceNode):
            n += sum(size(c, depth + 1) for c in node.value)
        elif isinstance(node, yaml.MappingNode):
            n += sum(size(k, depth + 1) + size(v, depth + 1) for k, v in node.value)
        busy.discard(key)
        if n > MAX_YAML_NODES:
            raise YamlTooLarge(f"its aliases expand it to over {MAX_YAML_NODES} values "
                               "(an alias bomb?)")
        sizes[key] = n
        return n

    if root is not None:
        size(root, 0)


def load_yaml(text: str, source: str | Path = "<text>") -> Any:
    """Parse YAML text (bounded, YAML 1.2 booleans); errors name ``source`` and the
    line."""
    try:
        return yaml.load(text, Loader=_Loader)
    except YamlTooLarge as e:
        raise InputFileError(source, f"not usable YAML ({e})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else ""
        problem = " ".join(str(getattr(e, "problem", None) or e).split())[:200]
        raise InputFileError(source, f"not valid YAML ({problem})", where) from None
    except RecursionError:
        raise InputFileError(source, "not usable YAML (nested too deeply)") from None
    except (ValueError, OverflowError, TypeError) as e:  # e.g. a date like 2024-13-45
        raise InputFileError(source, f"not usable YAML ({type(e).__name__}: "
                             f"{' '.join(str(e).split())[:200]})") from None


def read_yaml(path: str | Path, max_bytes: int, what: str = "file") -> Any:
    """A YAML file's data, read through :func:`read_text` and :func:`load_yaml`."""
    return load_yaml(read_text(path, max_bytes, what), path)


def _mb(n: int) -> str:
    return f"{n / 1e6:.3g} MB" if n >= 100_000 else f"{n} bytes"


def _why(e: OSError) -> str:
    if e.errno == errno.ENAMETOOLONG:
        return "the name is too long"
    return e.strerror or type(e).__name__
