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
``int``), so a file cannot smuggle a string into a number, and then checked against its
bounds, :data:`BOUNDS`: every key's range is declared once, there, so a value far out of
it (a 0.0001 m grid, a million retries, a 10^300 s timeout) is one error line naming the
key and its range, never an 18 GB allocation or a run that cannot end. Files are read
through the one bounded reader (:mod:`clue.files`: size cap, YAML alias bound).
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import re
import reprlib
import types
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, is_dataclass, replace
from pathlib import Path
from typing import Any, TypeVar

from clue.episode.executor import EpisodeConfig
from clue.grounding.candidates import GroundingConfig
from clue.mapping.language_map import MapConfig
from clue.robot.rosbridge import RosRobotConfig

MAX_CONFIG_BYTES = 1_000_000  # a config is a page of settings, never a data file
ENGINES = ("pool", "ray")  # what runs a benchmark's episodes (bench.engine)
# A Ray cluster to join: the running one (auto), a Ray Client server, or a head's GCS.
_ADDRESS = re.compile(r"^(auto|(ray://)?[A-Za-z0-9._-]+:\d{1,5})$")
MAX_SET_CHARS = 10_000  # of one --set item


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
    :data:`clue.mapping.encoders.BACKENDS` with its weights in the local folder ``path``
    (a relative one is taken from the folder the command runs in). For those: where and
    how the model runs (``device``: cpu, cuda, cuda:1...; ``dtype``: float32, float16,
    bfloat16), ``batch`` frames per forward pass (map builds), and ``cell``, the px of one
    feature of the clip encoder's upsampled grid (1: per pixel)."""

    name: str = "sim"
    path: str | None = None
    device: str = "cpu"
    dtype: str = "float32"
    batch: int = 1
    cell: int = 1


@dataclass(frozen=True)
class BenchConfig:
    """How ``clue bench tasks`` repeats and spreads its episodes."""

    seeds: int = 1  # episodes per (method, task): seed 0 as written, then jittered
    workers: int | None = None  # worker processes; None: min(4, CPUs)
    engine: str = "pool"  # pool: worker processes on this machine; ray: Ray tasks
    address: str | None = None  # ray: auto | ray://HOST:PORT | HOST:PORT; None: a local one
    cpus_per_episode: float = 1.0  # ray: the CPUs each episode's task asks for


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
    robot: RosRobotConfig = field(default_factory=RosRobotConfig)


@dataclass(frozen=True)
class Bound:
    """The values a key may take: numbers from ``lo`` to ``hi`` (inclusive; None: no
    limit that side), in ``unit``; strings (and each item of a list) at most
    ``max_chars`` long, lists at most ``max_items`` long."""

    lo: float | None = None
    hi: float | None = None
    unit: str = ""
    max_chars: int | None = None
    max_items: int | None = None

    def describe(self) -> str:
        parts = []
        if self.lo is not None or self.hi is not None:
            lo = "-inf" if self.lo is None else _num(self.lo)
            hi = "inf" if self.hi is None else _num(self.hi)
            parts.append(f"{lo} to {hi}{f' {self.unit}' if self.unit else ''}")
        if self.max_items is not None:
            parts.append(f"at most {self.max_items} items")
        if self.max_chars is not None:
            parts.append(f"at most {self.max_chars} characters"
                         + (" each" if self.max_items is not None else ""))
        return ", ".join(parts)


def _num(v: float) -> str:
    return str(int(v)) if float(v).is_integer() and abs(v) < 1e12 else f"{v:g}"


def _b(lo: float | None, hi: float | None, unit: str = "") -> Bound:
    return Bound(lo, hi, unit)


_FRACTION = _b(0.0, 1.0)
_COSINE = _b(-1.0, 1.0)
_SPEC = Bound(max_chars=2000)
_NAME = Bound(max_chars=300)  # a ROS topic, frame, action or type name

#: Every key's bounds, declared once: what ``_check`` enforces, ``clue config keys``
#: lists and ``clue bench faults`` probes (at and beyond each end). A key with no entry
#: here is refused by the test suite, so a new key cannot go unbounded. The ranges are
#: what the pipeline can run with on a laptop, not what is sensible for a task.
BOUNDS: dict[str, Bound] = {
    "seed": _b(0, 2**31 - 1),
    "map.voxel_size": _b(0.02, 2.0, "m"),
    "map.stride": _b(1, 64, "px"),
    "map.max_depth": _b(0.1, 100.0, "m"),
    "map.grid_resolution": _b(0.02, 2.0, "m"),
    "map.occupancy_stride": _b(1, 64, "px"),
    "map.floor_max": _b(0.01, 1.0, "m"),
    "map.robot_height": _b(0.2, 5.0, "m"),  # above floor_max (its default 0.1)
    "map.robot_radius": _b(0.05, 2.0, "m"),
    "map.code_bytes": _b(1, 1024, "bytes"),
    "grounding.query.background": Bound(max_chars=200, max_items=32),
    "grounding.query.temperature": _b(0.001, 10.0),
    "grounding.query.threshold": _FRACTION,
    "grounding.query.eps": _b(0.01, 5.0, "m"),
    "grounding.query.min_samples": _b(1, 100_000),
    "grounding.query.hits_full": _b(1.0, 1e6, "px"),
    "grounding.query.split_cosine": _COSINE,
    "grounding.query.min_part": _b(1, 100_000, "voxels"),
    "grounding.query.stack_gap": _b(0.0, 10.0, "m"),
    "grounding.query.sparse_eps": _b(0.01, 5.0, "m"),
    "grounding.query.coarse_above": _b(1, 10**10, "voxels"),
    "grounding.query.hidden_gap": _b(0.0, 20.0, "m"),
    "grounding.min_confidence": _FRACTION,
    "grounding.view_distance": _b(0.1, 20.0, "m"),
    "grounding.max_view_distance": _b(0.1, 50.0, "m"),
    "grounding.clearance": _b(0.0, 2.0, "m"),
    "grounding.max_weak": _b(0, 100),
    "grounding.weak_min": _FRACTION,
    "grounding.camera_height": _b(0.1, 5.0, "m"),
    "grounding.max_pitch_deg": _b(0.0, 90.0, "deg"),
    "grounding.max_up_deg": _b(0.0, 90.0, "deg"),
    "grounding.block_hits": _b(0.0, 1e6, "px"),
    "grounding.alike_cosine": _COSINE,
    "grounding.relative_margin": _FRACTION,
    "episode.budget": _b(1, 1000, "actions"),
    "episode.inspect_s": _b(0.0, 3600.0, "s"),
    "episode.grasp_range": _b(0.0, 100.0, "m"),
    "episode.place_range": _b(0.0, 100.0, "m"),
    "episode.max_frontiers": _b(0, 100),
    "episode.min_frontier_cells": _b(1, 1_000_000, "cells"),
    "episode.far_looks": _b(0, 36, "looks"),
    "llm.spec": _SPEC,
    "llm.timeout_s": _b(0.1, 3600.0, "s"),
    "llm.max_tries": _b(1, 20),
    "llm.temperature": _b(0.0, 2.0),
    "vlm.spec": _SPEC,
    "vlm.timeout_s": _b(0.1, 3600.0, "s"),
    "vlm.max_tries": _b(1, 20),
    "encoder.name": Bound(max_chars=100),
    "encoder.path": Bound(max_chars=4096),
    "encoder.device": Bound(max_chars=100),
    "encoder.dtype": Bound(max_chars=20),
    "encoder.batch": _b(1, 1024, "frames"),
    "encoder.cell": _b(1, 64, "px"),
    "map.compress_after": _b(0, 10**10, "voxels"),
    "bench.seeds": _b(1, 1000),
    "bench.workers": _b(1, 256),
    "bench.engine": Bound(max_chars=20),
    "bench.address": Bound(max_chars=300),
    "bench.cpus_per_episode": _b(0.01, 256.0, "CPUs"),
    "robot.kind": Bound(max_chars=20),
    "robot.url": Bound(max_chars=300),
    **{f"robot.{k}": _NAME for k in (
        "color_topic", "depth_topic", "info_topic", "instance_topic", "fixed_frame",
        "base_frame", "camera_frame", "navigate_action", "plan_action", "spin_action",
        "grasp", "grasp_type", "place", "place_type")},
    "robot.throttle_ms": _b(0, 60_000, "ms"),
    "robot.max_dt": _b(0.0001, 10.0, "s"),
    "robot.connect_timeout_s": _b(0.1, 3600.0, "s"),
    "robot.topic_timeout_s": _b(0.1, 3600.0, "s"),
    "robot.goal_timeout_s": _b(0.1, 86_400.0, "s"),
    "robot.cancel_timeout_s": _b(0.1, 3600.0, "s"),
}
#: Keys whose values are no quantity (flags; sections that may be null).
UNBOUNDED = ("episode.look_around_first", "llm.tour_hint", "grounding.query",
             "robot.operator")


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
    near = difflib.get_close_matches(key[:100], known + sections, n=1, cutoff=0.6)
    hint = f"; did you mean {near[0]!r}?" if near else " (see 'clue config keys')"
    return ConfigError(f"unknown key {_short(key)}{hint}")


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
        raise ConfigError(f"{key}: expected {_type_name(tp)}, got {_short(value)}") from None
    except (TypeError, pydantic.PydanticSchemaGenerationError):  # pragma: no cover
        raise ConfigError(f"{key}: cannot check values of type {_type_name(tp)}") from None
    if isinstance(checked, float) and not math.isfinite(checked):
        raise ConfigError(f"{key}: expected a finite number, got {value!r}")
    return checked


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxstring, _REPR.maxother = 3, 80, 80
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 8


def _short(value: Any) -> str:
    """``repr(value)``, cut: a value in an error line is a hint, not a dump."""
    return _REPR.repr(value)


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
        key = f"{prefix}{name if isinstance(name, str) else _short(name)}"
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
                              f"(e.g. {key}.{fields(sub)[0].name}: ...), got {_short(value)}")
    try:
        return replace(obj, **changes)  # type: ignore[type-var]
    except (ValueError, TypeError) as e:  # a section's own checks (__post_init__)
        raise ConfigError(f"{prefix.rstrip('.') or 'config'}: {e}") from None


# --------------------------------------------------------------------------- values


def check_bound(key: str, value: Any) -> None:
    """``value`` of ``key`` within :data:`BOUNDS`, or a :class:`ConfigError` naming the
    key, its range and the value."""
    bound = BOUNDS.get(key)
    if bound is None or value is None:
        return
    bad = False
    if isinstance(value, int | float) and not isinstance(value, bool):
        bad = (bound.lo is not None and value < bound.lo) or (
            bound.hi is not None and value > bound.hi)
    elif isinstance(value, str):
        bad = bound.max_chars is not None and len(value) > bound.max_chars
    elif isinstance(value, tuple | list):
        bad = (bound.max_items is not None and len(value) > bound.max_items) or (
            bound.max_chars is not None and any(len(str(v)) > bound.max_chars for v in value))
    if bad:
        raise ConfigError(f"{key}: expected {bound.describe()}, got {_short(value)}")


def _leaves(cfg: Any, prefix: str = "") -> Iterable[tuple[str, Any]]:
    for f in fields(cfg):
        v = getattr(cfg, f.name)
        if is_dataclass(v):
            yield from _leaves(v, f"{prefix}{f.name}.")
        else:
            yield f"{prefix}{f.name}", v


def _check(cfg: ClueConfig) -> ClueConfig:
    """Ranges the types cannot say (:data:`BOUNDS`, and how keys go together); a bad
    value here would fail deep inside a run, or take all memory or time."""
    for key, value in _leaves(cfg):
        check_bound(key, value)
    v = cfg.map.compress_after  # 0: compress from the first frame
    if v is not None and (type(v) is not int or v < 0):
        raise ConfigError(f"map.compress_after: expected a number of voxels >= 0 or null, "
                          f"got {v!r}")
    if cfg.map.robot_height <= cfg.map.floor_max:
        raise ConfigError(f"map.robot_height ({cfg.map.robot_height:g} m) must be above "
                          f"map.floor_max ({cfg.map.floor_max:g} m)")
    if cfg.bench.cpus_per_episode <= 0:
        raise ConfigError(f"bench.cpus_per_episode: expected a positive number, got "
                          f"{cfg.bench.cpus_per_episode!r}")
    if cfg.bench.engine not in ENGINES:
        raise ConfigError(f"bench.engine: {cfg.bench.engine!r} is no engine (have: "
                          f"{', '.join(ENGINES)})")
    address = cfg.bench.address
    if address is not None and not _ADDRESS.match(address):
        raise ConfigError(f"bench.address: {address!r} is not auto, ray://HOST:PORT or "
                          "HOST:PORT")
    from clue.mapping.encoders import BACKENDS

    if cfg.encoder.name not in BACKENDS:
        raise ConfigError(f"encoder.name: {cfg.encoder.name!r} is no encoder (have: "
                          f"{', '.join(BACKENDS)})")
    if cfg.encoder.name != "sim" and cfg.encoder.path is None:
        raise ConfigError(f"encoder.path: the {cfg.encoder.name!r} encoder needs the local "
                          "folder of its weights")
    from clue.mapping.encoders.hf_clip import DTYPES

    if cfg.encoder.dtype not in DTYPES:
        raise ConfigError(f"encoder.dtype: {cfg.encoder.dtype!r} is none of {', '.join(DTYPES)}")
    for key in ("batch", "cell"):
        if getattr(cfg.encoder, key) < 1:
            raise ConfigError(f"encoder.{key}: expected a number >= 1, got "
                              f"{getattr(cfg.encoder, key)!r}")
    if not cfg.encoder.device.strip():
        raise ConfigError("encoder.device: expected a torch device (cpu, cuda, cuda:1, mps)")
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
    from clue.files import InputFileError, read_yaml

    try:
        data = read_yaml(path, MAX_CONFIG_BYTES, "config file")
    except InputFileError as e:
        raise ConfigError(str(e)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of sections (map:, episode:, ...), "
                          f"got {type(data).__name__}")
    return data


def parse_set(item: str) -> tuple[str, Any]:
    """``key=value`` of ``--set``: the value read as a YAML scalar (``3``, ``0.05``,
    ``true``, ``null``, ``openai:gpt-5.1``; a flow list ``[a, b]`` for list fields)."""
    from clue.files import InputFileError, load_yaml

    key, eq, text = item.partition("=")
    key = key.strip()
    if not eq or not key:
        raise ConfigError(f"--set {_short(item)}: expected KEY=VALUE, e.g. episode.budget=15")
    if len(item) > MAX_SET_CHARS:
        raise ConfigError(f"--set {_short(key)}: {len(item)} characters; at most "
                          f"{MAX_SET_CHARS}")
    try:
        value = load_yaml(text, "--set") if text.strip() else None
    except InputFileError as e:
        raise ConfigError(f"--set {key}: {_short(text)} is {e.why}") from None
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
