"""One configuration tree, :class:`ClueConfig`, for everything a command builds.

Its sections are the components' own config dataclasses (:class:`MapConfig`,
:class:`GroundingConfig`, :class:`EpisodeConfig`) and small ones for what had none
(the LLM, the VLM, the encoder, the benchmark). A config comes from defaults, then a
YAML file (``--config FILE``), then the command's own options, then ``--set key=value``
overrides, in that order; the functions of :mod:`clue.config.build` build the parts from it. The
effective config is written into each episode log's ``start`` record and each map file's
header, so a result always says what produced it.

Loading never raises anything but :class:`ConfigError`, whose message names the file and
line, or the key and the type it expects; a misspelt key names the nearest real one.
The structure (sections, unknown keys) is walked here; each value is type-checked by
pydantic in strict mode against the field's annotation (``1`` is no ``bool``, ``"3"`` no
``int``), so a file cannot smuggle a string into a number.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, is_dataclass, replace
from pathlib import Path
from typing import Any, TypeVar

from clue.episode.executor import EpisodeConfig
from clue.grounding.candidates import GroundingConfig
from clue.mapping.language_map import MapConfig

MAX_CONFIG_BYTES = 1_000_000  # a config is a page of settings, never a data file


class ConfigError(ValueError):
    """A config file, key or value that cannot be used; the message says which and why."""


@dataclass(frozen=True)
class LLMConfig:
    """The policy: ``rule`` (offline) or an LLM spec of :func:`clue.config.specs.make_llm`;
    the server-client options apply to LLM servers only."""

    spec: str = "rule"
    timeout_s: float = 120.0  # to wait for one server reply
    max_tries: int = 4  # per call: timeouts, 429 and 5xx are retried
    temperature: float | None = None  # None: the server's default
    tour_hint: bool = True  # False: the "CLUE w/o hint" ablation (no tour in the prompt)


@dataclass(frozen=True)
class VLMConfig:
    """``sim`` (the simulated VLM) or a VLM spec; the client options as for the LLM."""

    spec: str = "sim"
    timeout_s: float = 120.0
    max_tries: int = 4


@dataclass(frozen=True)
class EncoderConfig:
    """The map's image-text encoder: ``sim`` (simulated, offline) or a backend of
    :data:`clue.mapping.encoders.BACKENDS` with its weights in the local folder ``path``."""

    name: str = "sim"
    path: str | None = None


@dataclass(frozen=True)
class BenchConfig:
    """How ``clue bench tasks`` repeats and spreads its episodes."""

    seeds: int = 1  # episodes per (method, task): seed 0 as written, then jittered
    workers: int | None = None  # worker processes; None: min(4, CPUs)


@dataclass(frozen=True)
class ClueConfig:
    """Everything a command builds from. ``seed`` > 0 reseeds the simulated encoder's
    noise and jitters an episode's start pose (``clue bench tasks`` sets it per episode)."""

    seed: int = 0
    map: MapConfig = field(default_factory=MapConfig)
    grounding: GroundingConfig = field(default_factory=GroundingConfig)
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    llm: LLMConfig = field(default_factory=LLMConfig)
    vlm: VLMConfig = field(default_factory=VLMConfig)
    encoder: EncoderConfig = field(default_factory=EncoderConfig)
    bench: BenchConfig = field(default_factory=BenchConfig)


# --------------------------------------------------------------------------- structure

D = TypeVar("D")


def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _dataclass_of(tp: Any) -> tuple[type | None, bool]:
    """The dataclass a field holds (or None) and whether None is allowed too."""
    if is_dataclass(tp) and isinstance(tp, type):
        return tp, False
    if isinstance(tp, types.UnionType) or typing.get_origin(tp) is typing.Union:
        args = typing.get_args(tp)
        classes = [a for a in args if is_dataclass(a) and isinstance(a, type)]
        if len(classes) == 1 and type(None) in args and len(args) == 2:
            return classes[0], True
    return None, False


def _type_name(tp: Any) -> str:
    if isinstance(tp, type) and not typing.get_args(tp):
        return tp.__name__
    return str(tp).replace("typing.", "").replace("NoneType", "None")


def config_keys() -> list[tuple[str, str, Any]]:
    """Every settable key, dotted, with its type and default, in the tree's order."""
    out: list[tuple[str, str, Any]] = []

    def walk(cls: type, prefix: str, defaults: Any) -> None:
        hints = _hints(cls)
        for f in fields(cls):
            key = f"{prefix}{f.name}"
            sub, _ = _dataclass_of(hints[f.name])
            value = getattr(defaults, f.name)
            if sub is not None:
                if value is None:  # e.g. grounding.query: None means "the map's own"
                    out.append((key, f"{sub.__name__} | None", None))
                walk(sub, key + ".", value if value is not None else sub())
            else:
                out.append((key, _type_name(hints[f.name]), value))

    walk(ClueConfig, "", ClueConfig())
    return out


def _unknown(key: str) -> ConfigError:
    known = [k for k, _, _ in config_keys()]
    sections = sorted({k.rsplit(".", 1)[0] for k in known if "." in k})
    near = difflib.get_close_matches(key, known + sections, n=1, cutoff=0.6)
    hint = f"; did you mean {near[0]!r}?" if near else " (see 'clue config keys')"
    return ConfigError(f"unknown key {key!r}{hint}")


def _leaf(key: str, tp: Any, value: Any) -> Any:
    """``value`` checked against the annotation ``tp`` (pydantic, strict)."""
    import pydantic

    if isinstance(value, list):  # YAML has no tuples; the dataclasses use them
        value = tuple(value)
    if isinstance(value, str) and _number_text(value) and _accepts(tp, float):
        value = float(value)  # YAML 1.1 reads "5e-2" as a string; a float field wants it
    try:
        checked = pydantic.TypeAdapter(tp).validate_python(value, strict=True)
    except pydantic.ValidationError:
        raise ConfigError(f"{key}: expected {_type_name(tp)}, got {value!r}") from None
    except (TypeError, pydantic.PydanticSchemaGenerationError):  # pragma: no cover
        raise ConfigError(f"{key}: cannot check values of type {_type_name(tp)}") from None
    if isinstance(checked, float) and not math.isfinite(checked):
        raise ConfigError(f"{key}: expected a finite number, got {value!r}")
    return checked


def _number_text(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _accepts(tp: Any, simple: type) -> bool:
    return tp is simple or simple in typing.get_args(tp)


def _merge(obj: D, data: Mapping[str, Any], prefix: str) -> D:
    """``obj`` (a dataclass instance) with the values of ``data`` (nested mappings)."""
    cls = type(obj)
    hints = _hints(cls)
    names = {f.name for f in fields(obj)}  # type: ignore[arg-type]
    changes: dict[str, Any] = {}
    for name, value in data.items():
        key = f"{prefix}{name}"
        if not isinstance(name, str) or name not in names:
            raise _unknown(key)
        sub, optional = _dataclass_of(hints[name])
        if sub is None:
            changes[name] = _leaf(key, hints[name], value)
        elif value is None and optional:
            changes[name] = None
        elif isinstance(value, Mapping):
            current = getattr(obj, name)
            changes[name] = _merge(current if current is not None else sub(), value, key + ".")
        else:
            raise ConfigError(f"{key}: expected a mapping of {sub.__name__} settings "
                              f"(e.g. {key}.{fields(sub)[0].name}: ...), got {value!r}")
    try:
        return replace(obj, **changes)  # type: ignore[type-var]
    except (ValueError, TypeError) as e:  # a section's own checks (__post_init__)
        raise ConfigError(f"{prefix.rstrip('.') or 'config'}: {e}") from None


# --------------------------------------------------------------------------- values


def _check(cfg: ClueConfig) -> ClueConfig:
    """Ranges the types cannot say; a bad value here would fail deep inside a run."""
    for f in fields(cfg.map):
        v = getattr(cfg.map, f.name)
        if f.name == "compress_after":  # 0: compress from the first frame
            if v is not None and (type(v) is not int or v < 0):
                raise ConfigError(f"map.compress_after: expected a number of voxels >= 0 "
                                  f"or null, got {v!r}")
        elif v is not None and v <= 0:
            raise ConfigError(f"map.{f.name}: expected a positive number, got {v!r}")
    positive = {"episode.budget": cfg.episode.budget, "llm.timeout_s": cfg.llm.timeout_s,
                "llm.max_tries": cfg.llm.max_tries, "vlm.timeout_s": cfg.vlm.timeout_s,
                "vlm.max_tries": cfg.vlm.max_tries, "bench.seeds": cfg.bench.seeds}
    if cfg.bench.workers is not None:
        positive["bench.workers"] = cfg.bench.workers
    for key, v in positive.items():
        if v <= 0:
            raise ConfigError(f"{key}: expected a positive number, got {v!r}")
    if cfg.seed < 0:
        raise ConfigError(f"seed: expected a number >= 0, got {cfg.seed!r}")
    from clue.mapping.encoders import BACKENDS

    if cfg.encoder.name not in BACKENDS:
        raise ConfigError(f"encoder.name: {cfg.encoder.name!r} is no encoder (have: "
                          f"{', '.join(BACKENDS)})")
    if cfg.encoder.name != "sim" and cfg.encoder.path is None:
        raise ConfigError(f"encoder.path: the {cfg.encoder.name!r} encoder needs the local "
                          "folder of its weights")
    return cfg


def from_dict(data: Mapping[str, Any], base: ClueConfig | None = None) -> ClueConfig:
    """``base`` (default: the defaults) with the nested values of ``data``."""
    return _check(_merge(base or ClueConfig(), data, ""))


def to_dict(cfg: ClueConfig) -> dict[str, Any]:
    """Plain JSON/YAML values (tuples become lists), for logs, headers and files."""
    def plain(v: Any) -> Any:
        if isinstance(v, tuple | list):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        return v

    return typing.cast(dict[str, Any], plain(dataclasses.asdict(cfg)))


def to_yaml(cfg: ClueConfig) -> str:
    import yaml

    return str(yaml.safe_dump(to_dict(cfg), sort_keys=False, default_flow_style=False))


def read_file(path: Path) -> dict[str, Any]:
    """A YAML config file's mapping (empty file: no settings)."""
    import yaml

    if not path.is_file():
        raise ConfigError(f"{path}: no such config file")
    if path.stat().st_size > MAX_CONFIG_BYTES:
        raise ConfigError(f"{path}: {path.stat().st_size} bytes; a config file is at most "
                          f"{MAX_CONFIG_BYTES}")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file (UTF-8)") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f":{mark.line + 1}" if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e)
        raise ConfigError(f"{path}{where}: malformed YAML ({' '.join(str(problem).split())})"
                          ) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of sections (map:, episode:, ...), "
                          f"got {type(data).__name__}")
    return data


def parse_set(item: str) -> tuple[str, Any]:
    """``key=value`` of ``--set``: the value read as a YAML scalar (``3``, ``0.05``,
    ``true``, ``null``, ``openai:gpt-5.1``; a flow list ``[a, b]`` for list fields)."""
    import yaml

    key, eq, text = item.partition("=")
    key = key.strip()
    if not eq or not key:
        raise ConfigError(f"--set {item!r}: expected KEY=VALUE, e.g. episode.budget=15")
    try:
        value = yaml.safe_load(text) if text.strip() else None
    except yaml.YAMLError:
        raise ConfigError(f"--set {key}: {text!r} is not a YAML value") from None
    if isinstance(value, dict):
        raise ConfigError(f"--set {key}: give one value per key, not a mapping")
    return key, value


def with_values(cfg: ClueConfig, values: Mapping[str, Any]) -> ClueConfig:
    """``cfg`` with dotted keys set (a command's options, ``--set``), each checked."""
    known = {k for k, _, _ in config_keys()}
    known |= {k.rsplit(".", 1)[0] for k in known if "." in k}  # sections: map=..., too
    tree: dict[str, Any] = {}
    for key, value in values.items():
        if key not in known:  # the whole dotted key, for the nearest-key hint
            raise _unknown(key)
        *heads, leaf = key.split(".")
        node = tree
        for h in heads:
            if not isinstance(node.get(h), dict):  # a later key within a section wins
                node[h] = {}
            node = node[h]
        node[leaf] = value
    # all at once: encoder.name=clip is only valid together with its encoder.path
    return from_dict(tree, cfg)


def load_config(path: Path | None = None, sets: Iterable[str] = (),
                options: Mapping[str, Any] | None = None) -> ClueConfig:
    """The effective config of a command: defaults, the file, the command's options
    (those given: None values are skipped), then the ``--set`` items."""
    cfg = ClueConfig()
    if path is not None:
        data = read_file(path)
        try:
            cfg = from_dict(data)
        except ConfigError as e:
            raise ConfigError(f"{path}: {e}") from None
    given = {k: v for k, v in (options or {}).items() if v is not None}
    cfg = with_values(cfg, given)
    return with_values(cfg, dict(parse_set(s) for s in sets))
