"""The cases ``clue bench faults`` generates from what the program declares, so that a
new config key, output option, log field or secret encoding is tried as soon as it
exists:

* **config**: every key of the config tree (:data:`clue.config.tree.BOUNDS`) at both
  ends of its range (must work), beyond them, of the wrong type, NaN and infinite (one
  clear line each), through ``--set`` and through a config file; the keys that size
  allocations also at their ends through a whole episode;
* **outputs** and **inputs**: every option that writes a file or folder, each with every
  bad kind of path (under a file, a folder for a file, a name over 255 bytes, a path over
  4096, ``/proc``, a FIFO, a device, an unknown extension); every option that reads one
  with a missing file, a folder, a FIFO, ``/dev/zero``, binary bytes and a name too long;
* **logs**: every field of every record type of the episode log
  (:data:`clue.episode.log_schema.SCHEMA`) with a value of another type, lines that are
  no records, and pictures named outside the log's ``_files/`` (which must never be
  read), through ``clue report``;
* **recordings** and **replays**: a TUM folder and a bag made here, each file and field
  broken in turn; recordings of LLM calls with each field of the wrong type;
* **secrets**: every encoding of :data:`clue.app.fault_server.ENCODINGS` echoed in a reply
  and in an error body, with every sink written (log, picture, report, Rerun recording,
  ``record:`` file), URL passwords in ``--llm``/``--vlm``, and terminal escapes.

Each case is a :class:`~clue.app.faults.Case`; its ``out`` folder holds every file it
writes, all of which the judge searches for the secrets in every encoding.
"""

from __future__ import annotations

import json
import os
import shutil
import struct
import zlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    from clue.app.fault_server import FaultServer

Expect = Literal["ok", "error", "failure", "recorded", "interrupted"]
Check = Callable[[], "str | None"]  # why a case's outputs are wrong, or None
LONG_NAME = "n" * 300  # one path component over 255 bytes
PRIVATE_TEXT = "clue-faults-private-file: a report must never inline this"


@dataclass
class Case:
    """One run of ``clue ARGS`` and how it must end. ``out``: the folder of everything
    it writes (searched for secrets); ``secrets``: more than the API key (a URL's
    password); ``check``: what else its outputs must satisfy ("LEAK: ..." is a leak,
    "... (lost)" a loss)."""

    name: str
    args: list[str]
    expect: Expect
    forged: bool = False  # the second prompt must not hold a forged "## Task" section
    out: Path | None = None
    secrets: tuple[str, ...] = ()
    check: Check | None = None


# --------------------------------------------------------------------------- config
def _beyond(lo: float | None, hi: float | None, integer: bool) -> list[tuple[str, Any]]:
    out: list[tuple[str, Any]] = []
    if lo is not None:
        out.append(("below", lo - 1 if integer else (lo / 10 if lo > 0 else lo - 1)))
    if hi is not None:
        out.append(("above", hi + 1 if integer else hi * 10 + 1))
    return out


def config_cases(root: Path, good_scene: str) -> list[Case]:
    """Every key at and beyond its bounds, of the wrong type, NaN, inf; via ``--set``
    (``clue config show``), via a file, and the allocating keys through an episode."""
    from clue.config.tree import BOUNDS, config_keys

    d = root / "config"
    d.mkdir(parents=True, exist_ok=True)
    out: list[Case] = []

    def show(name: str, value: Any, expect: Expect, key: str) -> None:
        text = json.dumps(value) if not isinstance(value, str) else value
        out.append(Case(f"config:{key}:{name}", ["config", "show", "--set", f"{key}={text}"],
                         expect))

    for key, tp, _default in config_keys():
        bound = BOUNDS.get(key)
        if bound is None:
            continue
        numeric = bound.lo is not None or bound.hi is not None
        integer = tp.startswith("int")
        if numeric:
            for end, v in (("at_lo", bound.lo), ("at_hi", bound.hi)):
                if v is not None:
                    show(end, int(v) if integer else float(v), "ok", key)
            for name, v in _beyond(bound.lo, bound.hi, integer):
                show(name, int(v) if integer else float(v), "error", key)
                *heads, leaf = key.split(".")
                data: Any = {leaf: v}
                for h in reversed(heads):
                    data = {h: data}
                f = d / f"{key}.{name}.yaml"
                f.write_text(json.dumps(data), encoding="utf-8")  # JSON is YAML
                out.append(Case(f"config-file:{key}:{name}",
                                 ["config", "show", "--config", str(f)], "error"))
            show("word", "many", "error", key)
            if integer:
                show("fraction", 2.5, "error", key)
            else:
                show("nan", ".nan", "error", key)
                show("inf", ".inf", "error", key)
        if bound.max_items is not None:
            show("too_many", [f"w{i}" for i in range(bound.max_items + 1)], "error", key)
            show("at_max", [f"w{i}" for i in range(bound.max_items)], "ok", key)
        if bound.max_chars is not None:
            long = "x" * (bound.max_chars + 1)
            show("too_long", [long] if bound.max_items is not None else long, "error", key)
        if tp.startswith("str"):
            show("number", "12345", "error", key)
    # Values that size allocations, at their ends, through a whole (one-action) episode.
    for key in ("map.voxel_size", "map.grid_resolution", "map.stride", "map.occupancy_stride",
                "map.max_depth", "map.robot_height"):
        b = BOUNDS[key]
        for end, v in (("lo", b.lo), ("hi", b.hi)):
            if key in ("map.stride", "map.occupancy_stride") and end == "lo":
                continue  # the default already
            run = root / "runs" / f"config_run_{key}_{end}"
            out.append(Case(f"config-run:{key}:{end}", [
                "run", "find the barrel", "--env", good_scene, "--budget", "1", "-q",
                "--log", str(run), "--set", f"{key}={v}"], "ok", out=run))
    return out


# --------------------------------------------------------------------------- outputs
def _path_kinds(root: Path, ext: str, folder: bool, typed: bool = True) -> dict[str, Path]:
    """Every bad kind of output path, made where it needs something in place."""
    d = root / "paths"
    d.mkdir(parents=True, exist_ok=True)
    a_file = d / "a_file.txt"
    a_file.write_text("not a folder\n")
    fifo = d / f"fifo{ext}"
    if not fifo.exists():
        os.mkfifo(fifo)
    kinds = {
        "under_a_file": a_file / f"x{ext}",
        "name_too_long": d / f"{LONG_NAME}{ext}",
        "path_too_long": d.joinpath(*["p" * 200] * 22) / f"x{ext}",
        "in_proc": Path("/proc/clue-faults") / f"x{ext}",
        "fifo": fifo,
    }
    if folder:
        kinds["is_a_file"] = a_file
    else:
        kinds["is_a_folder"] = d
        kinds["device"] = Path("/dev/zero")  # (in containers /dev/null may be a file)
        if ext and typed:  # an option whose files must have their extension
            kinds["unknown_extension"] = d / "x.unknownext"
    return kinds


def output_cases(root: Path, good_scene: str, good_map: str, good_log: str,
                 good_task: str) -> list[Case]:
    """Every option that writes, with every bad kind of path: one clear line, before
    any work is done."""
    run = ["run", "find the barrel", "--env", good_scene, "--budget", "1", "-q"]
    log = ["--log", str(root / "runs" / "out_cases")]
    # (name, args before the path, the option, the extension, a folder?, args after)
    options: list[tuple[str, list[str], str, str, bool, list[str]]] = [
        ("run--png", [*run, *log], "--png", ".png", False, []),
        ("run--report", [*run, *log], "--report", ".html", False, []),
        ("run--rerun", [*run, *log], "--rerun", ".rrd", False, []),
        ("run--log", run, "--log", "", True, []),
        ("run--llm-record", [*run, *log, "--llm"], "", ".jsonl", False, []),
        ("map-build--out", ["map", "build", good_scene, "-q"], "--out", ".map", False, []),
        ("map-query--png", ["map", "query", good_map, "barrel"], "--png", ".png", False, []),
        ("map-query--rerun", ["map", "query", good_map, "barrel"], "--rerun", ".rrd", False,
         []),
        ("world-show--out", ["world", "show", good_scene], "--out", ".png", False, []),
        ("world-view--out", ["world", "view", good_scene], "--out", ".png", False, []),
        ("world-record--out", ["world", "record", good_scene], "--out", "", True, []),
        ("report--out", ["report", good_log], "--out", "", True, []),
        ("bench-grounding--out", ["bench", "grounding", "--env", good_scene], "--out", "",
         True, []),
        ("bench-paths--out", ["bench", "paths", "--trials", "1", "--max-points", "3"],
         "--out", "", True, []),
        ("bench-tasks--out", ["bench", "tasks", "--tasks", good_task, "--methods", "clue",
                              "--workers", "1", "--budget", "1"], "--out", "", True, []),
        ("demo--out", ["demo", "-q"], "--out", "", True, []),
    ]
    out: list[Case] = []
    for name, before, option, ext, folder, after in options:
        for kind, path in _path_kinds(root, ext, folder, typed=name != "map-build--out").items():
            if option:
                args = [*before, option, str(path), *after]
            else:  # record:SPEC:FILE: the path is part of the spec
                if ":" in str(path):
                    continue
                args = [*before, f"record:scripted:{root / 'replies.jsonl'}:{path}", *after]
            out.append(Case(f"out:{name}:{kind}", args, "error"))
    return out


def input_cases(root: Path, good_scene: str) -> list[Case]:
    """Every option that reads a file, with a missing one, a folder, a FIFO,
    ``/dev/zero``, binary bytes and a name too long: one clear line, never a hang."""
    d = root / "inputs"
    d.mkdir(parents=True, exist_ok=True)
    binary = d / "binary.bin"
    binary.write_bytes(bytes(range(256)) * 64)
    fifo = d / "input.fifo"
    if not fifo.exists():
        os.mkfifo(fifo)
    kinds = {"missing": d / "nowhere.yaml", "folder": d, "fifo": fifo,
             "dev_zero": Path("/dev/zero"), "binary": binary,
             "name_too_long": d / f"{LONG_NAME}.yaml"}
    run = ["run", "find the barrel", "--env", good_scene, "--budget", "1", "-q", "--log",
           str(root / "runs" / "in_cases")]
    options: list[tuple[str, Callable[[str], list[str]]]] = [
        ("run--env", lambda p: ["run", "find it", "--env", p, "--budget", "1"]),
        ("run--task", lambda p: ["run", "--task", p, "--budget", "1"]),
        ("run--config", lambda p: [*run, "--config", p]),
        ("run--map", lambda p: [*run, "--map", p]),
        ("run--llm-scripted", lambda p: [*run, "--llm", f"scripted:{p}"]),
        ("run--llm-replay", lambda p: [*run, "--llm", f"replay:{p}"]),
        ("run--vlm-replay", lambda p: [*run, "--vlm", f"replay:{p}"]),
        ("report", lambda p: ["report", p, "--out", str(root / "reports_in")]),
        ("map-query", lambda p: ["map", "query", p, "barrel"]),
        ("map-build--tum", lambda p: ["map", "build", good_scene, "--tum", p, "--out",
                                      str(root / "in_tum.map")]),
        ("map-build--rosbag", lambda p: ["map", "build", good_scene, "--rosbag", p, "--out",
                                         str(root / "in_bag.map")]),
        ("world-show", lambda p: ["world", "show", p, "--out", str(root / "in_plan.png")]),
        ("config-show", lambda p: ["config", "show", "--config", p]),
    ]
    out = []
    for name, make in options:
        for kind, path in kinds.items():
            if kind == "folder" and name in ("map-build--tum",):
                continue  # a folder is what --tum takes: the recordings cases try those
            out.append(Case(f"in:{name}:{kind}", make(str(path)), "error"))
    return out


# --------------------------------------------------------------------------- logs
def _png(width: int = 4, height: int = 3, text: str = "") -> bytes:
    """A small valid PNG (grey), with ``text`` in a tEXt chunk."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    raw = b"".join(b"\0" + b"\x80" * (width * 3) for _ in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    extra = chunk(b"tEXt", b"Comment\0" + text.encode()) if text else b""
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def _huge_png_header(width: int, height: int) -> bytes:
    """A PNG that declares ``width`` x ``height`` pixels and holds almost nothing: what a
    reader must refuse before decoding."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
            + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))


def good_log_records(files: str) -> list[dict[str, Any]]:
    """The records of a small, complete episode log whose pictures are in ``files``."""
    usage = {"prompt_tokens": 10, "completion_tokens": 5, "latency_s": 0.5, "estimated": False}
    hyp = {"goal": "find the acid", "confirmed": {"objects": [], "regions": []},
           "hypothesized": {"entities": ["barrel_1"], "ruled_out": []}, "uncertainties": []}

    def step(i: int, inspect: bool) -> dict[str, Any]:
        return {"type": "step", "step": i, "observation": "## Step", "action": "query(barrel)",
                "rejected": False, "result": "2 candidates", "hypothesis": hyp,
                "prompt": [{"role": "system", "content": "You are CLUE."},
                           {"role": "user", "content": "## Task"}],
                "reply": "{}", "notes": ["re-asked once"], "llm_calls": 1, "llm_usage": usage,
                "vlm_usage": usage if inspect else None, "behaviour_s": 1.5,
                "robot_xy": [1.0, 2.0], "wall_s": 0.2,
                "inspection": {"question": "what is it?", "reply": "a barrel",
                               "marker": [10.0, 12.0], "marker_on": "object",
                               "image": f"{files}/step02_inspect.png"} if inspect else None}

    end = {"type": "end", "task": "find the acid", "policy": "rule", "answered": True,
           "answer_text": "barrel_2", "answer_nodes": ["barrel_2"], "answer_points": [[4.5, 3.0]],
           "answer_held": [False], "actions": 2, "behaviour_time_s": 3.0, "model_time_s": 1.0,
           "wall_time_s": 0.5, "llm_calls": 2, "llm_tokens": 30, "llm_prompt_tokens": 20,
           "llm_completion_tokens": 10, "llm_tokens_estimated": False, "vlm_calls": 1,
           "vlm_tokens": 15, "vlm_prompt_tokens": 10, "vlm_completion_tokens": 5,
           "vlm_tokens_estimated": False, "error": None, "end_reason": "answered",
           "trajectory": [[1.0, 2.0]], "inspected": ["barrel_2"], "final_hypothesis": hyp,
           "final_graph": {}, "time_s": 4.0}
    return [{"type": "start", "task": "find the acid", "policy": "rule", "budget": 5,
             "env": "faults", "task_id": None, "task_type": None, "seed": 0, "vlm": "sim",
             "config": {}},
            step(1, False), step(2, True), end,
            {"type": "picture", "topdown": f"{files}/topdown.png"},
            {"type": "grade", "success": True, "reason": "answered barrel_2",
             "resolved": ["barrel_2"]}]


def write_log(path: Path, records: list[Any], lines: list[str] | None = None) -> Path:
    """A log of ``records`` (and extra raw ``lines``) with its pictures beside it."""
    from clue.episode.log import asset_dir

    path.parent.mkdir(parents=True, exist_ok=True)
    files = asset_dir(path)
    files.mkdir(exist_ok=True)
    (files / "topdown.png").write_bytes(_png())
    (files / "step02_inspect.png").write_bytes(_png())
    text = "".join(json.dumps(r) + "\n" for r in records) + "".join(ln + "\n" for ln in lines or [])
    path.write_text(text, encoding="utf-8")
    return path


def _wrong_value(tp: Any, good: Any) -> Any:
    """A JSON value that is not of the annotation ``tp`` (and not of ``good``'s type)."""
    from clue.episode.log_schema import check_field

    for v in (12345, "some text", [1, 2, 3], {"a": 1}, True, [[["deep"]]], 2.5):
        if type(v) is not type(good) and not check_field(tp, v):
            return v
    return None


def log_cases(root: Path) -> tuple[list[Case], str]:
    """Every field of every record type with a wrong type, lines that are no records,
    pictures outside ``_files/``; and the path of a good log (for the output cases)."""
    from clue.episode.log import asset_dir
    from clue.episode.log_schema import SCHEMA

    d = root / "logs"
    good_path = d / "good" / "episode.jsonl"
    files = asset_dir(good_path).name
    records = good_log_records(files)
    write_log(good_path, records)
    pages = root / "reports"
    out: list[Case] = []

    def report(name: str, log: Path, expect: Expect = "ok", check: Check | None = None
               ) -> None:
        o = pages / name.replace(":", "_")
        out.append(Case(f"log:{name}", ["report", str(log), "--out", str(o)], expect,
                         out=o, check=check or _page_written(o, log.stem)))

    for rtype, fields in SCHEMA.items():
        base = next(r for r in records if r["type"] == rtype)
        for key, tp in fields.items():
            bad = _wrong_value(tp, base.get(key))
            if bad is None:
                continue
            recs = [({**r, key: bad} if r is base else r) for r in records]
            report(f"{rtype}.{key}", write_log(d / f"{rtype}.{key}" / "episode.jsonl", recs))
    for name, line in {"a_list": "[1, 2, 3]", "a_number": "3", "a_string": '"text"',
                       "null": "null", "type_number": '{"type": 5}',
                       "type_unknown": '{"type": "teleport"}',
                       "deep": "[" * 5000 + "]" * 5000, "torn": '{"type": "step", "ste',
                       "not_json": "not json at all"}.items():
        recs_lines = [json.dumps(r) for r in records]
        recs_lines.insert(2, line)
        p = d / f"line_{name}" / "episode.jsonl"
        write_log(p, [], recs_lines)
        report(f"line:{name}", p)
    # Pictures named outside the log's own _files/: the page must not inline them.
    private = root / "private.png"
    private.write_bytes(_png(text=PRIVATE_TEXT))
    link_log = d / "symlink" / "episode.jsonl"
    write_log(link_log, records)
    link = asset_dir(link_log) / "topdown.png"
    link.unlink()
    link.symlink_to(private)
    escapes = {"absolute": str(private), "dotdot": f"{files}/../../../private.png",
               "dotdot_plain": "../../private.png", "nul_byte": f"{files}/x\u0000.png",
               "long_name": f"{files}/{LONG_NAME}.png"}
    for name, where in escapes.items():
        for rtype in ("step", "picture"):
            recs = []
            for r in records:
                if rtype == "picture" and r["type"] == "picture":
                    r = {**r, "topdown": where}
                if rtype == "step" and r["type"] == "step" and r.get("inspection"):
                    r = {**r, "inspection": {**r["inspection"], "image": where}}
                recs.append(r)
            p = d / f"escape_{rtype}_{name}" / "episode.jsonl"
            write_log(p, recs)
            report(f"escape:{rtype}:{name}", p, check=_not_inlined(pages, p, private))
    report("escape:symlink", link_log, check=_not_inlined(pages, link_log, private))
    # Two logs of one name: two pages, neither lost.
    second = d / "twin" / "episode.jsonl"
    write_log(second, records)
    o = pages / "twins"
    out.append(Case("log:same_names", ["report", str(good_path), str(second), "--out",
                                        str(o)], "ok", out=o, check=_pages(o, 2)))
    # Not a log at all
    empty = d / "empty.jsonl"
    empty.write_text("")
    utf16 = d / "utf16.jsonl"
    utf16.write_bytes(json.dumps(records[0]).encode("utf-16"))
    for name, p in (("empty", empty), ("utf16", utf16)):
        out.append(Case(f"log:file:{name}", ["report", str(p), "--out", str(pages / name)],
                         "error"))
    return out, str(good_path)


def _page_written(out: Path, stem: str) -> Check:
    def check() -> str | None:
        return None if (out / f"{stem}.html").is_file() else "no page written (lost)"
    return check


def _pages(out: Path, n: int) -> Check:
    def check() -> str | None:
        got = len(list(out.glob("*.html"))) if out.is_dir() else 0
        return None if got == n else f"{got} page(s) for {n} logs (lost)"
    return check


def _not_inlined(pages: Path, log: Path, private: Path) -> Check:
    import base64

    marker = base64.b64encode(private.read_bytes())[:60].decode()

    def check() -> str | None:
        for page in pages.rglob("*.html"):
            if marker in page.read_text(encoding="utf-8", errors="replace"):
                return f"LEAK: {page.name} inlines a file outside the log's _files/"
        return None
    return check


# --------------------------------------------------------------------------- recordings
def _good_tum(root: Path, scene_path: str) -> Path:
    """A two-frame TUM recording of the fault scene, made by the simulator and written by
    the same writer ``clue world record`` uses."""
    from clue.recordings.tum import TumWriter
    from clue.types import Pose2D
    from clue.world.scene import resolve_scene
    from clue.world.sim import CameraConfig, SimWorld

    folder = root / "recordings" / "good_tum"
    if folder.exists():
        shutil.rmtree(folder)
    scene = resolve_scene(scene_path)
    writer = TumWriter(folder, {"scene": scene.name, "recorded_by": "clue bench faults"})
    with SimWorld(scene, CameraConfig(width=64, height=48)) as world:
        for i, yaw in enumerate((0.0, 0.6)):
            writer.write(world.render(Pose2D(1.0, 2.0, yaw)), float(i))
    writer.close()
    return folder


def _write(p: Path, text: str) -> None:
    p.write_text(text, encoding="utf-8")


def _tum_variant(good: Path, name: str, change: Callable[[Path], None]) -> Path:
    d = good.parent / name
    if d.exists():
        shutil.rmtree(d)
    shutil.copytree(good, d)
    change(d)
    return d


def _edit(file: str, fn: Callable[[str], str]) -> Callable[[Path], None]:
    def change(d: Path) -> None:
        p = d / file
        p.write_text(fn(p.read_text(encoding="utf-8")), encoding="utf-8")
    return change


def _gt_line(fn: Callable[[list[str]], list[str]]) -> Callable[[str], str]:
    """Rewrite the first pose line of groundtruth.txt."""
    def edit(text: str) -> str:
        lines = text.splitlines()
        i = next(j for j, ln in enumerate(lines) if ln and not ln.startswith("#"))
        lines[i] = " ".join(fn(lines[i].split()))
        return "\n".join(lines) + "\n"
    return edit


def _camera(**change: Any) -> Callable[[Path], None]:
    def edit(d: Path) -> None:
        import yaml

        p = d / "camera.yaml"
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
        data.update(change)
        p.write_text(yaml.safe_dump(data), encoding="utf-8")
    return edit


def recording_cases(root: Path, good_scene: str) -> list[Case]:
    """A good TUM recording and a bag, each file and field broken in turn."""
    good = _good_tum(root, good_scene)
    bomb = "".join(f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
                   for p, c in zip("abcdefgh", "bcdefghi", strict=True))

    def first_png(sub: str) -> Callable[[Path], None]:
        def change(d: Path) -> None:
            png = sorted((d / sub).glob("*.png"))[0]
            png.write_bytes(_huge_png_header(12000, 8000))  # 96 M px: PIL only warns
        return change

    def not_png(d: Path) -> None:
        sorted((d / "rgb").glob("*.png"))[0].write_text("not a picture\n")

    def fifo_camera(d: Path) -> None:
        (d / "camera.yaml").unlink()
        os.mkfifo(d / "camera.yaml")

    def zero_list(d: Path) -> None:
        (d / "rgb.txt").unlink()
        (d / "rgb.txt").symlink_to("/dev/zero")

    variants: dict[str, Callable[[Path], None]] = {
        "gt_nan_quaternion": _edit("groundtruth.txt", _gt_line(
            lambda f: [*f[:4], "nan", "nan", "nan", "nan"])),
        "gt_zero_quaternion": _edit("groundtruth.txt", _gt_line(
            lambda f: [*f[:4], "0", "0", "0", "0"])),
        "gt_far_pose": _edit("groundtruth.txt", _gt_line(lambda f: [f[0], "1e12", *f[2:]])),
        "gt_short_line": _edit("groundtruth.txt", _gt_line(lambda f: f[:5])),
        "gt_word": _edit("groundtruth.txt", _gt_line(lambda f: [f[0], "left", *f[2:]])),
        "camera_depth_scale_word": _camera(depth_scale="deep"),
        "camera_depth_scale_list": _camera(depth_scale=[1, 2]),
        "camera_fx_word": _camera(fx="wide"),
        "camera_fx_huge": _camera(fx=1e9, fy=1e9),
        "camera_cx_far": _camera(cx=1e6),
        "camera_bomb": lambda d: _write(d / "camera.yaml",
                                        "a: &a [x, x, x, x, x, x, x, x, x]\n" + bomb),
        "camera_fifo": fifo_camera,
        "camera_missing": lambda d: (d / "camera.yaml").unlink(),
        "other_scene": _camera(scene="lab"),
        "rgb_huge_png": first_png("rgb"),
        "rgb_not_png": not_png,
        "depth_lists_colour": _edit("depth.txt", lambda t: t.replace("depth/", "rgb/")),
        "rgb_list_dev_zero": zero_list,
        "rgb_missing_file": lambda d: sorted((d / "rgb").glob("*.png"))[0].unlink(),
    }
    out = [Case("rec:tum:good", ["map", "build", good_scene, "--tum", str(good), "--out",
                                  str(root / "recordings" / "good.map"), "-q"], "ok")]
    for name, change in variants.items():
        d = _tum_variant(good, name, change)
        out.append(Case(f"rec:tum:{name}", ["map", "build", good_scene, "--tum", str(d),
                                             "--out", str(d.parent / f"{name}.map"), "-q"],
                         "error"))
    out.append(Case("rec:tum:intrinsics_words", [
        "map", "build", good_scene, "--tum", str(good), "--intrinsics", "a,b,c,d", "--out",
        str(root / "recordings" / "x.map"), "-q"], "error"))
    out.append(Case("rec:tum:intrinsics_huge", [
        "map", "build", good_scene, "--tum", str(good), "--intrinsics", "1e12,1e12,32,24",
        "--out", str(root / "recordings" / "x.map"), "-q"], "error"))
    bags = root / "recordings" / "bags"
    bags.mkdir(parents=True, exist_ok=True)
    (bags / "garbage.bag").write_bytes(bytes(range(256)) * 16)
    (bags / "empty.bag").write_bytes(b"")
    (bags / "no_metadata").mkdir(exist_ok=True)
    (bags / "no_metadata" / "x.db3").write_bytes(b"SQLite format 3\0")
    if not (bags / "fifo.bag").exists():
        os.mkfifo(bags / "fifo.bag")
    for name, p in (("garbage", bags / "garbage.bag"), ("empty", bags / "empty.bag"),
                    ("no_metadata", bags / "no_metadata"), ("fifo", bags / "fifo.bag"),
                    ("dev_zero", Path("/dev/zero"))):
        out.append(Case(f"rec:bag:{name}", ["map", "build", good_scene, "--rosbag", str(p),
                                             "--out", str(bags / f"{name}.map"), "-q"],
                         "error"))
    return out


# --------------------------------------------------------------------------- replays
def replay_cases(root: Path, good_scene: str) -> list[Case]:
    """A recording of LLM calls with each field broken; scripted-reply files that are
    bombs or no list."""
    from clue.llm.base import Message
    from clue.llm.record import RecordingLLM
    from clue.llm.scripted import ScriptedLLM

    d = root / "replays"
    d.mkdir(parents=True, exist_ok=True)
    good = d / "good.jsonl"
    good.unlink(missing_ok=True)
    decision = json.dumps({"hypothesis": {"goal": "find it", "confirmed": {
        "objects": [], "regions": []}, "hypothesized": {"entities": [], "ruled_out": []},
        "uncertainties": []}, "action": {"name": "query", "concept": "barrel"}})
    rec = RecordingLLM(ScriptedLLM([decision, decision]), good, "scripted:faults")
    for _ in range(2):
        rec.complete([Message("user", "## Step 1 of 2\nfind it")])
    lines = [json.loads(ln) for ln in good.read_text().splitlines()]

    def variant(name: str, fn: Callable[[list[dict[str, Any]]], list[Any]]) -> Path:
        p = d / f"{name}.jsonl"
        p.write_text("".join(json.dumps(x) + "\n" for x in fn(json.loads(json.dumps(lines)))))
        return p

    def setting(i: int, path: tuple[str, ...], value: Any) -> Callable[[list[Any]], list[Any]]:
        def fn(recs: list[Any]) -> list[Any]:
            node = recs[i]
            for k in path[:-1]:
                node = node[k]
            node[path[-1]] = value
            return recs
        return fn

    broken: dict[str, tuple[Callable[[list[Any]], list[Any]], Expect]] = {
        "header_format_word": (setting(0, ("format",), "one"), "error"),
        "header_kind_number": (setting(0, ("kind",), 3), "error"),
        "header_list": (lambda r: [[1, 2], *r[1:]], "error"),
        "call_n_word": (setting(1, ("n",), "first"), "error"),
        "call_step_word": (setting(1, ("step",), "one"), "error"),
        "call_request_list": (setting(1, ("request",), [1]), "error"),
        "call_reply_text_number": (setting(1, ("reply", "text"), 5), "error"),
        "call_usage_word": (setting(1, ("reply", "usage", "prompt_tokens"), "x"), "error"),
        "call_usage_list": (setting(1, ("reply", "usage"), [1, 2]), "error"),
        "call_error_number": (lambda r: [*r[:1], {**r[1], "error": 5}, *r[2:]], "error"),
        "messages_int": (setting(1, ("request", "messages"), 3), "recorded"),
        "messages_strings": (setting(1, ("request", "messages"), ["a", "b"]), "recorded"),
    }
    out = []
    for name, (fn, expect) in broken.items():
        p = variant(name, fn)
        run = d / "runs" / name
        out.append(Case(f"replay:{name}", [
            "run", "find the barrel", "--env", good_scene, "--budget", "2", "-q",
            "--llm", f"replay:{p}", "--log", str(run), "--png", str(run / "ep.svg")],
            expect, out=run))
    bomb = d / "bomb.yaml"
    bomb.write_text("- &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"- &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
        for p, c in zip("abcdefgh", "bcdefghi", strict=True)))
    nested = d / "nested.jsonl"
    nested.write_text("[" * 100_000 + "\n")
    mapping = d / "mapping.yaml"
    mapping.write_text("reply: yes\n")
    for name, p in (("alias_bomb", bomb), ("nested_line", nested), ("a_mapping", mapping)):
        out.append(Case(f"scripted:{name}", [
            "run", "find the barrel", "--env", good_scene, "--budget", "1", "-q",
            "--llm", f"scripted:{p}", "--log", str(d / "runs" / name)], "error"))
    return out


# --------------------------------------------------------------------------- secrets
def secret_cases(root: Path, good_scene: str, good_task: str, server: FaultServer,
                 password: str) -> list[Case]:
    """Every encoding of the key in a reply and in an error body, every sink written;
    URL passwords; terminal escapes."""
    from clue.app.fault_server import ENCODINGS

    out = []
    client = ["--timeout", "1", "--tries", "2"]

    def sinks(d: Path) -> list[str]:
        return ["--log", str(d), "--png", str(d / "ep.svg"), "--report", str(d / "ep.html"),
                "--rerun", str(d / "ep.rrd")]

    for enc in ENCODINGS:
        modes: tuple[tuple[str, Expect], ...] = ((f"echo_key_{enc}", "recorded"),
                                                 (f"echo_key_{enc}_500", "failure"))
        for mode, expect in modes:
            d = root / "runs" / f"secret_{mode}"
            spec = f"record:{server.spec(mode)}:{d / 'calls' / 'llm.jsonl'}"
            out.append(Case(f"secret:llm:{mode}", [
                "run", "find the barrel with the acid", "--env", good_scene, "--llm", spec,
                "--budget", "2", *client, *sinks(d)], expect, out=d))
    for mode in ("echo_key_json_u", "echo_key_base64_500"):
        d = root / "runs" / f"secret_vlm_{mode}"
        out.append(Case(f"secret:vlm:{mode}", [
            "run", "find the barrel with the acid", "--env", good_scene, "--vlm",
            f"record:{server.spec(mode)}:{d / 'calls' / 'vlm.jsonl'}", "--budget", "6", *client,
            *sinks(d)], "recorded" if not mode.endswith("_500") else "failure", out=d))
    d = root / "runs" / "secret_body_escaped"
    out.append(Case("secret:llm:echo_key_body_escaped", [
        "run", "find the barrel", "--env", good_scene, "--llm",
        server.spec("echo_key_body_escaped"), "--budget", "2", *client, *sinks(d)],
        "recorded", out=d))
    # URL credentials: the password is a secret wherever it shows.
    host = server.url.removeprefix("http://")
    creds = f"clue:{password}"
    creds_cases: tuple[tuple[str, str, str, Expect], ...] = (
            ("llm_url_ok", "--llm", f"http://{creds}@{host}#ok", "ok"),
            ("llm_url_500", "--llm", f"http://{creds}@{host}#500", "failure"),
            ("llm_openai_at_url", "--llm", f"openai:500@http://{creds}@{host}", "failure"),
            ("vlm_url_500", "--vlm", f"http://{creds}@{host}#echo_key_500", "failure"),
            ("llm_url_bad_spec", "--llm", f"http://{creds}@", "error"))
    for name, flag, spec, expect in creds_cases:
        d = root / "runs" / f"secret_{name}"
        out.append(Case(f"secret:{name}", [
            "run", "find the barrel with the acid", "--env", good_scene, flag, spec,
            "--budget", "6" if flag == "--vlm" else "2", *client, *sinks(d)], expect, out=d,
            secrets=(password,)))
    # A benchmark run's own sinks: episodes.jsonl, errors.log, tables, pages.
    for mode in ("echo_key_json_u", "echo_key_percent_500"):
        d = root / "runs" / f"secret_bench_{mode}"
        out.append(Case(f"secret:bench:{mode}", [
            "bench", "tasks", "--tasks", good_task, "--methods", "clue", "--workers", "1",
            "--budget", "1", "--llm", server.spec(mode), "--out", str(d), "--json",
            "--set", "llm.timeout_s=1", "--set", "llm.max_tries=2"], "ok", out=d))
    # Terminal escapes from a reply and from an error body.
    escapes: tuple[tuple[str, Expect], ...] = (("ansi_reply", "recorded"),
                                               ("ansi_500", "failure"))
    for mode, expect in escapes:
        d = root / "runs" / f"escape_{mode}"
        out.append(Case(f"escape:llm:{mode}", [
            "run", "find the barrel", "--env", good_scene, "--llm", server.spec(mode),
            "--budget", "2", *client, *sinks(d)], expect, out=d))
    return out


def good_task_file(root: Path, good_scene: str) -> str:
    """A task on the fault scene, for the cases that need one."""
    import yaml

    p = root / "tasks" / "good_task.yaml"
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(yaml.safe_dump({
        "id": "faults_acid", "instruction": "Locate the barrel with the corrosive acid.",
        "type": "occlusion", "env": good_scene,
        "success": {"kind": "answer", "objects": ["barrel_2"]},
        "oracle_steps": ["Query the map for barrel."]}), encoding="utf-8")
    return str(p)
