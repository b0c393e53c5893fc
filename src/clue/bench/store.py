"""The results store of ``clue bench tasks``: one line per finished episode, written as it
ends, so that a killed sweep keeps everything it finished.

``episodes.jsonl`` in the output folder holds one :class:`EpisodeRecord` per line. The
harness appends a line, flushes and fsyncs it as each episode ends, after the episode's
log, recordings and report are complete: a line in the store is an episode whose files
are whole. A line cut by a kill is dropped when the store is opened again (that episode
runs again). A row is keyed by (method, task, seed, budget, LLM, VLM, config hash):
``--resume`` runs only the keys the store lacks, and a run with another config (another
hash) never reuses a row. ``configs.json`` beside it keeps the config behind each hash,
so that a note can say what changed. Tables and pages are rebuilt from the store.

The axes of a sweep besides method, task and seed are a row's :class:`Setting` (its
models, budget and config): a store may hold several (a model sweep, a resumed run with
another budget, a merge), and each gets its own tables.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clue.bench.records import EpisodeRecord

if TYPE_CHECKING:
    from clue.config import ClueConfig

STORE_FILE = "episodes.jsonl"
CONFIGS_FILE = "configs.json"
LEGACY_RESULTS = "results.json"  # a store written before rows held their setting
HASH_CHARS = 12
# What a row's key holds apart (seed, budget, the two specs), and what does not change an
# episode (how the benchmark spreads its episodes): left out of the config hash.
_NOT_HASHED: tuple[tuple[str, ...], ...] = (("seed",), ("llm", "spec"), ("vlm", "spec"),
                                            ("episode", "budget"), ("bench",))
_SLUG = re.compile(r"[^A-Za-z0-9._-]+")
SLUG_CHARS = 40

Key = tuple[str, str, int, int, str, str, str]


class StoreError(ValueError):
    """A results store that cannot be read; the message names the file and line."""


@dataclass(frozen=True)
class Setting:
    """What a row was run with besides method, task and seed."""

    llm: str
    vlm: str
    budget: int
    config_hash: str

    def tag(self) -> str:
        """A file-name tag unique to this setting: the model, readable, then a hash of
        all four fields (budget and config are told apart by the hash only)."""
        model = _slug(self.llm) + ("" if self.vlm == "sim" else "+" + _slug(self.vlm))
        digest = hashlib.sha256(json.dumps([self.llm, self.vlm, self.budget,
                                            self.config_hash]).encode()).hexdigest()[:6]
        return f"{model}-{digest}"


def _slug(text: str) -> str:
    text = re.sub(r"^[a-z]+://", "", text)
    return _SLUG.sub("-", text).strip("-")[:SLUG_CHARS] or "model"


def setting_of(rec: EpisodeRecord) -> Setting:
    return Setting(rec.llm, rec.vlm, rec.budget, rec.config_hash)


def key_of(rec: EpisodeRecord) -> Key:
    return (rec.method, rec.task_id, rec.seed, rec.budget, rec.llm, rec.vlm, rec.config_hash)


def settings_in(rows: Iterable[EpisodeRecord]) -> list[Setting]:
    """The settings of ``rows``, in the order they first appear."""
    return list(dict.fromkeys(setting_of(r) for r in rows))


def setting_labels(settings: Sequence[Setting]) -> list[str]:
    """Short names of ``settings`` that tell them apart: the fields that differ among
    them (all but the config hash when there is one setting)."""
    if not settings:
        return []
    one = len(settings) == 1
    vary = {f.name: one or len({getattr(s, f.name) for s in settings}) > 1
            for f in fields(Setting)}
    vary["config_hash"] = not one and vary["config_hash"]
    if not any(vary.values()):
        vary["llm"] = True
    out = []
    for s in settings:
        parts = []
        if vary["llm"]:
            parts.append(f"LLM {s.llm}")
        if vary["vlm"]:
            parts.append(f"VLM {s.vlm}")
        if vary["budget"]:
            parts.append(f"N={s.budget}")
        if vary["config_hash"]:
            parts.append(f"config {s.config_hash[:6] or '?'}")
        out.append(" · ".join(parts))
    return out


# --------------------------------------------------------------------------- the config


def hashed_config(config: ClueConfig | Mapping[str, Any]) -> dict[str, Any]:
    """The part of a config that a row's config hash covers: everything but what the
    key holds apart and the ``bench`` section."""
    from clue.config import to_dict

    data = json.loads(json.dumps(config if isinstance(config, Mapping) else to_dict(config)))
    for path in _NOT_HASHED:
        node = data
        for part in path[:-1]:
            node = node.get(part, {}) if isinstance(node, dict) else {}
        if isinstance(node, dict):
            node.pop(path[-1], None)
    return data


def config_hash(config: ClueConfig | Mapping[str, Any]) -> str:
    """A short hash of :func:`hashed_config` (canonical JSON)."""
    text = json.dumps(hashed_config(config), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:HASH_CHARS]


def config_changes(old: Mapping[str, Any], new: Mapping[str, Any], limit: int = 4) -> str:
    """``"map.voxel_size 0.1 -> 0.05, ..."``: where two hashed configs differ."""
    def leaves(d: Any, prefix: str = "") -> dict[str, Any]:
        if not isinstance(d, Mapping):
            return {prefix.rstrip("."): d}
        out: dict[str, Any] = {}
        for k, v in d.items():
            out.update(leaves(v, f"{prefix}{k}."))
        return out

    a, b = leaves(old), leaves(new)
    diffs = [f"{k} {a.get(k, '(none)')!r} -> {b.get(k, '(none)')!r}"
             for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
    more = f", and {len(diffs) - limit} more" if len(diffs) > limit else ""
    return ", ".join(diffs[:limit]) + more


# --------------------------------------------------------------------------- reading


_FIELDS = {f.name for f in fields(EpisodeRecord)}


def _row(data: Any, where: str) -> EpisodeRecord:
    if not isinstance(data, dict):
        raise StoreError(f"{where}: not a JSON object; not an episode row")
    try:
        # Keys a later clue added are dropped, so an older clue still reads its rows.
        return EpisodeRecord(**{k: v for k, v in data.items() if k in _FIELDS})
    except TypeError as e:
        raise StoreError(f"{where}: not an episode row ({e})") from None


def _legacy_setting(folder: Path) -> dict[str, Any]:
    """For rows written before they held their setting: the LLM, VLM and config hash of
    the run, from its ``results.json`` (empty when there is none)."""
    try:
        meta = json.loads((folder / LEGACY_RESULTS).read_text(encoding="utf-8"))["meta"]
        out: dict[str, Any] = {"llm": str(meta["llm"]), "vlm": str(meta["vlm"])}
        if isinstance(meta.get("config"), dict):
            out["config_hash"] = config_hash(meta["config"])
        return out
    except (OSError, ValueError, KeyError, TypeError):
        return {}


def read_rows(path: Path) -> tuple[list[EpisodeRecord], int]:
    """The rows of the store ``path`` and the byte length of its whole lines: a last
    line cut by a kill (no newline, or not JSON) is not a row."""
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise StoreError(f"cannot read the results store {path} ({e.strerror})") from None
    rows: list[EpisodeRecord] = []
    legacy: dict[str, Any] | None = None
    good = 0
    lines = raw.split(b"\n")
    for n, line in enumerate(lines, 1):
        last = n == len(lines)
        if not line.strip():
            if not last:
                good += len(line) + 1
            continue
        where = f"{path}:{n}"
        try:
            data = json.loads(line.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            if last or (n == len(lines) - 1 and not lines[-1]):
                break  # cut while written: the episode runs again
            raise StoreError(f"{where}: not a JSON line; not a results store") from None
        if last:
            break  # whole JSON, but with no newline its write may not have ended
        if isinstance(data, dict) and "config_hash" not in data:
            if legacy is None:
                legacy = _legacy_setting(path.parent)
            data = {**legacy, **data}
        rows.append(_row(data, where))
        good += len(line) + 1
    return rows, good


def read_store(folder: Path) -> list[EpisodeRecord]:
    """The rows of the results store in ``folder``."""
    path = folder / STORE_FILE
    if not path.is_file():
        raise StoreError(f"{folder}: no results store ({STORE_FILE}); is it the --out folder "
                         "of `clue bench tasks`?")
    return read_rows(path)[0]


def read_configs(folder: Path) -> dict[str, dict[str, Any]]:
    """The hashed configs of ``folder``'s rows, by hash (empty when none were kept)."""
    path = folder / CONFIGS_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        legacy = _legacy_config(folder)
        return legacy
    except (OSError, ValueError) as e:
        raise StoreError(f"{path}: cannot be read as JSON ({e})") from None
    if not isinstance(data, dict):
        raise StoreError(f"{path}: expected an object of configs by hash")
    return data


def _legacy_config(folder: Path) -> dict[str, dict[str, Any]]:
    try:
        meta = json.loads((folder / LEGACY_RESULTS).read_text(encoding="utf-8"))["meta"]
        return {config_hash(meta["config"]): hashed_config(meta["config"])}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return {}


def log_in(folder: Path, rec: EpisodeRecord) -> Path:
    """Where ``rec``'s log lies under ``folder``: the same ``logs/<method>/<file>``, also
    when the folder was moved or copied since it was written."""
    return folder.joinpath(*Path(rec.log).parts[-3:])


def recording_path(log: Path, part: str) -> Path:
    """The recording of an episode's ``part`` (``llm`` or ``vlm``): beside its log."""
    return log.with_name(f"{log.stem}.{part}.jsonl")


# --------------------------------------------------------------------------- writing


def _fsync(f: Any) -> None:
    f.flush()
    os.fsync(f.fileno())


class Store:
    """The store of one output folder: its rows, and :meth:`append` for each episode
    that ends. ``resume``: keep the rows there (dropping a cut last line); otherwise
    start empty."""

    def __init__(self, folder: Path, *, resume: bool = False) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        self.folder = folder
        self.path = folder / STORE_FILE
        self.configs_path = folder / CONFIGS_FILE
        self.rows: list[EpisodeRecord] = []
        self.configs: dict[str, dict[str, Any]] = {}
        self.dropped = 0  # bytes of a cut last line, taken off on opening
        if resume and self.path.exists():
            self.rows, good = read_rows(self.path)
            self.configs = read_configs(folder)
            size = self.path.stat().st_size
            if good < size:
                self.dropped = size - good
                with self.path.open("r+b") as f:
                    f.truncate(good)
                    _fsync(f)
        else:
            with self.path.open("w", encoding="utf-8") as f:
                _fsync(f)
            self.configs_path.unlink(missing_ok=True)

    def append(self, rec: EpisodeRecord) -> None:
        """One finished episode, durably: the line is on disk when this returns."""
        with self.path.open("a", encoding="utf-8") as f:
            f.write(json.dumps(_plain(rec)) + "\n")
            _fsync(f)
        self.rows.append(rec)

    def add_config(self, digest: str, hashed: dict[str, Any]) -> None:
        """Keep the config behind ``digest`` (written whole, then moved into place)."""
        if self.configs.get(digest) == hashed:
            return
        self.configs[digest] = hashed
        tmp = self.configs_path.with_suffix(".json.tmp")
        with tmp.open("w", encoding="utf-8") as f:
            f.write(json.dumps(self.configs, indent=1) + "\n")
            _fsync(f)
        os.replace(tmp, self.configs_path)


def _plain(rec: EpisodeRecord) -> dict[str, Any]:
    from dataclasses import asdict

    return asdict(rec)


def order_rows(rows: Iterable[EpisodeRecord], settings: Sequence[Setting] = (),
               methods: Sequence[str] = (), task_ids: Sequence[str] = ()
               ) -> list[EpisodeRecord]:
    """Rows in the tables' order: by setting, method, task (each in the order given, then
    as they first appear), then seed."""
    rows = list(rows)
    s_order = list(dict.fromkeys([*settings, *(setting_of(r) for r in rows)]))
    m_order = list(dict.fromkeys([*methods, *(r.method for r in rows)]))
    t_order = list(dict.fromkeys([*task_ids, *(r.task_id for r in rows)]))
    s_i = {s: i for i, s in enumerate(s_order)}
    m_i = {m: i for i, m in enumerate(m_order)}
    t_i = {t: i for i, t in enumerate(t_order)}
    return sorted(rows, key=lambda r: (s_i[setting_of(r)], m_i[r.method], t_i[r.task_id],
                                       r.seed))
