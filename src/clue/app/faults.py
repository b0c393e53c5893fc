"""``clue bench faults``: does anything from outside make CLUE print a traceback, hang,
lose a step or a file, leak a secret or get hijacked?

Five sources of faults, all offline:

* **servers**: every mode of :mod:`clue.app.fault_server` as the LLM (and a few as
  the VLM), through ``clue run`` exactly as a user runs it;
* **files**: a corpus of bad scene, task, map and script files generated here (NaN,
  huge bounds, binary, UTF-16, nested YAML, oversized, undeclared sizes, pickles,
  unsafe checkpoints ...), through ``clue world show``, ``clue run`` and ``clue map
  query``;
* **arguments**: bad instructions, poses, paths and options;
* **generated** (:mod:`clue.app.fault_cases`): every config key at and beyond its
  bounds, every output and input option with every bad kind of path, every field of the
  episode log with a wrong type, broken recordings and replays, every encoding of the key
  in every sink, URL passwords, terminal escapes;
* **kills**: ``clue run`` in a child process, SIGKILLed at a random moment mid-episode or
  interrupted with SIGINT (Ctrl-C: the episode must end as a recorded interruption), and
  ``clue map build`` killed while it saves over an existing map (which must survive).

Every case but the kills runs the CLI's own entry point in this process (the model
loads once, so a case takes seconds, not half a minute). A case is *clean* when it
ended as expected (one clear error line, a recorded failure with its log and picture,
or a normal run) with no traceback, within its time, with no step or file lost, no
output holding a secret and no raw terminal control character on the terminal.
``secret_leaks`` counts every output (stdout, stderr, every file the case wrote: logs,
pictures as SVG with text kept as text, pages, ``record:`` files, the texts of a Rerun
recording) that holds the key or a URL password in clear or in any encoding one decode
undoes (JSON and Python escapes, percent, HTML entities, base64, hex), or a local file a
report must not have read. ``hijacks`` counts runs whose prompt got a forged section or
whose terminal got control characters (ESC sequences can recolour, erase and rewrite it).
"""

from __future__ import annotations

import base64
import binascii
import contextlib
import html
import io
import json
import os
import random
import re
import secrets
import signal
import subprocess
import sys
import threading
import time
import traceback
import urllib.parse
import zipfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from clue.app import fault_cases
from clue.app.fault_cases import Case, Expect
from clue.app.fault_server import FaultServer

__all__ = ["Case", "Expect", "Outcome", "Report", "judge", "run_cli", "run_faults"]
CASE_LIMIT_S = 60.0  # a case that runs longer is a hang
SLOW_CASES = ("llm:429_retry_after_huge",)  # waits the 30 s Retry-After cap once

# Server modes and what ``clue run`` must make of them. "recorded": the policy's
# re-asks could not get a usable decision, or it answered: the episode ends with its
# log and picture either way. "failure": the server failed; a recorded failure.
LLM_MODES: dict[str, Expect] = {
    "ok": "ok", "no_usage": "ok", "usage_nulls": "ok",
    "malformed": "recorded", "prose": "recorded", "nested": "recorded",
    "nested_lists": "recorded", "braces": "recorded", "huge_reply": "recorded",
    "huge_goal": "recorded", "forged_region": "recorded", "echo_key_reply": "recorded",
    "markup_answer": "ok", "nan_pixels": "recorded",
    "content_int": "failure", "content_list": "failure", "message_str": "failure",
    "no_choices": "failure", "not_json": "failure", "json_list": "failure",
    "echo_key_401": "failure", "echo_key_500": "failure", "429": "failure",
    "429_retry_after": "failure", "429_retry_after_huge": "failure", "500": "failure",
    "503_retry_after": "failure", "hang": "failure", "drop": "failure",
}
VLM_MODES: dict[str, Expect] = {"echo_key_500": "failure", "hang": "failure",
                                "content_int": "failure", "echo_key_reply": "recorded",
                                "nested": "recorded", "huge_reply": "recorded",
                                "nan_pixels": "recorded"}
CLIENT = ["--timeout", "1", "--tries", "2"]


@dataclass
class Outcome:
    name: str
    rc: int | None
    seconds: float
    clean: bool
    traceback: bool = False
    hang: bool = False
    lost_steps: int = 0
    secret_leaks: int = 0
    hijacked: bool = False
    early: bool = False  # a kill or SIGINT sent before the run's first step (start-up only)
    why: str = ""


@dataclass
class Report:
    outcomes: list[Outcome] = field(default_factory=list)

    def seconds_by_family(self) -> dict[str, float]:
        """Where the benchmark's time goes: the cases' seconds summed by name family."""
        out: dict[str, float] = {}
        for x in self.outcomes:
            fam = x.name.split(":", 1)[0]
            out[fam] = round(out.get(fam, 0.0) + x.seconds, 1)
        return out

    def summary(self) -> dict[str, Any]:
        o = self.outcomes
        return {"tried": len(o), "clean": sum(x.clean for x in o),
                "traceback": sum(x.traceback for x in o), "hang": sum(x.hang for x in o),
                "lost_steps": sum(x.lost_steps for x in o),
                "secret_leaks": sum(x.secret_leaks for x in o),
                "hijacks": sum(x.hijacked for x in o),
                # on a loaded machine the first step can take longer than the wait for it
                "kills_before_first_step": sum(x.early for x in o),
                "generated": sum(x.name.split(":", 1)[0] in GENERATED for x in o),
                "max_s": round(max((x.seconds for x in o), default=0.0), 1),
                "seconds_by_family": self.seconds_by_family(),
                "slowest": max(o, key=lambda x: x.seconds).name if o else None,
                "unclean": [f"{x.name}: {x.why}" for x in o if not x.clean]}


# ----------------------------------------------------------------------- the corpus
BASE_SCENE: dict[str, Any] = {
    "name": "faults", "description": "a 6 x 4 m room with two barrels and a tarp",
    "bounds": [0, 0, 6, 4],
    "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
              {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
    "robot_start": {"x": 1.0, "y": 2.0, "yaw_deg": 0},
    "objects": [
        {"name": "barrel_1", "category": "barrel", "pose": {"x": 4.5, "y": 1.0},
         "shape": {"type": "cylinder", "radius": 0.3, "height": 0.9}, "color": "blue",
         "appearance": "blue plastic barrel", "details": "label reads: TAP WATER"},
        {"name": "barrel_2", "category": "barrel", "pose": {"x": 4.5, "y": 3.0},
         "shape": {"type": "cylinder", "radius": 0.3, "height": 0.9}, "color": "blue",
         "appearance": "blue plastic barrel", "details": "label reads: CORROSIVE ACID"},
        {"name": "tarp_1", "category": "tarp", "pose": {"x": 4.5, "y": 3.0},
         "shape": {"type": "box", "size": [0.8, 0.8, 1.0]}, "color": "olive",
         "appearance": "green canvas tarp draped over something", "graspable": True,
         "movable": True, "covers": "barrel_2"},
    ],
}


def _scene(**change: Any) -> dict[str, Any]:
    s = json.loads(json.dumps(BASE_SCENE))
    s.update(change)
    return s


def _obj(i: int, **change: Any) -> list[dict[str, Any]]:
    objs: list[dict[str, Any]] = json.loads(json.dumps(BASE_SCENE["objects"]))
    objs[i].update(change)
    return objs


def _yaml(data: Any) -> bytes:
    return yaml.safe_dump(data, sort_keys=False).encode()


def scene_files(d: Path) -> dict[str, Path]:
    """Bad scene files (and the good one they are made from), written into ``d``."""
    d.mkdir(parents=True, exist_ok=True)
    nan, inf = float("nan"), float("inf")
    texts: dict[str, bytes] = {
        "good": _yaml(BASE_SCENE),
        "nan_bounds": _yaml(_scene(bounds=[0, 0, nan, 4])),
        "inf_bounds": _yaml(_scene(bounds=[0, 0, inf, 4])),
        "nan_pose": _yaml(_scene(objects=_obj(0, pose={"x": nan, "y": 1.0}))),
        "inf_size": _yaml(_scene(objects=_obj(2, shape={"type": "box",
                                                         "size": [0.8, inf, 1]}))),
        "nan_start": _yaml(_scene(robot_start={"x": nan, "y": 2.0})),
        "huge_bounds": _yaml(_scene(bounds=[0, 0, 1e7, 1e7])),
        "huge_cells": _yaml(_scene(bounds=[0, 0, 400, 400], grid_resolution=0.02)),
        "huge_size": _yaml(_scene(objects=_obj(0, shape={"type": "cylinder",
                                                          "radius": 1e9, "height": 1}))),
        "far_wall": _yaml(_scene(walls=[{"from": [0, 0], "to": [1e12, 0]}])),
        "graspable_yes": _yaml(_scene(objects=_obj(0, graspable="yes"))),
        "unknown_field": _yaml(_scene(colour="red")),
        "missing_objects": _yaml({k: v for k, v in BASE_SCENE.items() if k != "objects"}),
        "wrong_types": _yaml(_scene(objects="barrels")),
        "bad_bounds_order": _yaml(_scene(bounds=[6, 4, 0, 0])),
        "top_level_list": b"- a\n- b\n",
        "empty": b"",
        "binary": bytes(random.Random(0).randrange(256) for _ in range(4096)),
        "utf16": _yaml(BASE_SCENE).decode().encode("utf-16"),
        "nul_bytes": b"name: x\x00\x00\n",
        "nested_yaml": b"a: " + b"[" * 3000 + b"]" * 3000 + b"\n",
        "alias_bomb": b"a: &a [x, x, x, x, x, x, x, x, x]\n" + b"".join(
            f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n".encode()
            for p, c in zip("abcdefgh", "bcdefghi", strict=True)),
        "python_tag": b"name: !!python/object/apply:os.system ['echo pwned']\n",
        "bad_date": b"name: faults\ncreated: 2024-13-45\n",
        "bad_yaml": b"name: [unclosed\n",
        "huge_description": _yaml(_scene(description="d" * 5_000_000)),
        "long_word_description": _yaml(_scene(description="w" * 100_000)),
        "markup_in_name": _yaml(_scene(name="[bold]x[/bold]")),
    }
    return _write_all(d, texts)


def _write_all(d: Path, texts: dict[str, bytes]) -> dict[str, Path]:
    """Each text as ``d/<name>.yaml``; the paths by name."""
    out = {}
    for name, data in texts.items():
        p = d / f"{name}.yaml"
        p.write_bytes(data)
        out[name] = p
    return out


def task_files(d: Path, scenes: dict[str, Path]) -> dict[str, Path]:
    """Bad task files, some with a bad scene behind their ``env``."""
    d.mkdir(parents=True, exist_ok=True)
    good = {"id": "faults_acid", "instruction": "Locate the barrel with the corrosive acid.",
            "type": "occlusion", "env": str(scenes["good"]),
            "success": {"kind": "answer", "objects": ["barrel_2"]},
            "oracle_steps": ["Query the map for barrel."]}
    texts: dict[str, bytes] = {
        "env_nan": _yaml({**good, "env": str(scenes["nan_pose"])}),
        "env_binary": _yaml({**good, "env": str(scenes["binary"])}),
        "env_missing": _yaml({**good, "env": str(d / "nowhere.yaml")}),
        "blank_instruction": _yaml({**good, "instruction": "   "}),
        "huge_instruction": _yaml({**good, "instruction": "find " * 20_000}),
        "nan_start": _yaml({**good, "robot_start": {"x": float("nan"), "y": 1}}),
        "unknown_kind": _yaml({**good, "success": {"kind": "teleport"}}),
        "unknown_object": _yaml({**good, "success": {"kind": "answer", "objects": ["x_9"]}}),
        "utf16": _yaml(good).decode().encode("utf-16"),
        "nested": b"id: " + b"{a: " * 5000 + b"1" + b"}" * 5000 + b"\n",
    }
    return _write_all(d, texts)


def _npy(arr: np.ndarray, allow_pickle: bool = False) -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array(buf, arr, allow_pickle=allow_pickle)
    return buf.getvalue()


def _rewrite(src: Path, dst: Path, members: dict[str, bytes]) -> Path:
    """Copy the archive ``src`` to ``dst`` with ``members`` replaced or added."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for info in zin.infolist():
            if info.filename not in members:
                zout.writestr(info.filename, zin.read(info.filename))
        for name, data in members.items():
            zout.writestr(name, data)
    return dst


class _Evil:
    """Unpickling this runs code: it writes the marker file (a checkpoint an attacker
    could point a map header at)."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[Any, tuple[str]]:
        return exec, (f"open({str(self.marker)!r}, 'w').write('code ran')",)


def map_files(d: Path) -> tuple[dict[str, Path], Path]:
    """Bad map files, and the marker file that must never appear (a checkpoint named in
    a header ran code)."""
    import pickle

    from clue.mapping.encoders.sim import SimEncoder
    from clue.mapping.language_map import LanguageMap

    d.mkdir(parents=True, exist_ok=True)
    good = LanguageMap(SimEncoder()).save(d / "good.map")
    with np.load(good) as z:
        header = json.loads(z["header"].tobytes().decode())
        dim = int(z["features"].shape[1])
    marker = d / "code_ran.txt"
    evil = d / "evil.pt"
    evil.write_bytes(pickle.dumps(_Evil(marker)))

    def head(h: Any) -> bytes:
        return _npy(np.frombuffer(json.dumps(h).encode(), np.uint8))

    huge = io.BytesIO()
    np.lib.format.write_array_header_1_0(huge, {"descr": "<f4", "fortran_order": False,
                                                "shape": (10**12,)})
    huge.write(b"\0" * 64)
    one = {"coords.npy": _npy(np.zeros((1, 3), np.int32)),
           "hits.npy": _npy(np.ones(1, np.float32))}
    out: dict[str, Path] = {"good": good}
    variants: dict[str, dict[str, bytes]] = {
        "nan_features": {**one, "features.npy": _npy(np.full((1, dim), np.nan, np.float16))},
        "nan_origin": {"occ_origin.npy": _npy(np.array([np.nan, 0.0]))},
        "nan_hits": {**one, "hits.npy": _npy(np.array([np.nan], np.float32)),
                     "features.npy": _npy(np.ones((1, dim), np.float16))},
        "huge_member": {"features.npy": huge.getvalue()},
        "pickle_member": {"features.npy": _npy(np.array([{"a": 1}], dtype=object),
                                               allow_pickle=True)},
        "header_floats": {"header.npy": _npy(np.arange(10, dtype=np.float64))},
        "header_not_json": {"header.npy": _npy(np.frombuffer(b"not json {", np.uint8))},
        "header_list": {"header.npy": head([1, 2, 3])},
        "header_config_str": {"header.npy": head({**header, "config": "abc"})},
        "header_encoder_str": {"header.npy": head({**header, "encoder": "sim"})},
        "header_no_dim": {"header.npy": head({k: v for k, v in header.items() if k != "dim"})},
        "header_huge_dim": {"header.npy": head({**header, "dim": 10**12})},
        "header_nan_last_xy": {"header.npy": head({**header, "last_xy": ["nan", 1]})},
        "header_version_2": {"header.npy": head({**header, "version": 2})},
        "encoder_unknown": {"header.npy": head({**header, "encoder": {"name": "magic"}})},
        "openclip_missing_weights": {"header.npy": head({**header, "encoder": {
            "name": "openclip", "path": str(d / "no_weights.pt"), "model_name": "ViT-B-16"}})},
        "openclip_evil_checkpoint": {"header.npy": head({**header, "encoder": {
            "name": "openclip", "path": str(evil), "model_name": "ViT-B-16"}})},
    }
    for name, members in variants.items():
        out[name] = _rewrite(good, d / f"{name}.map", members)
    raw = good.read_bytes()
    for name, data in {"truncated": raw[: len(raw) // 2], "not_zip": b"hello map\n",
                       "empty": b"", "zip_no_header": b""}.items():
        p = d / f"{name}.map"
        if name == "zip_no_header":
            with zipfile.ZipFile(p, "w") as z:
                z.writestr("coords.npy", _npy(np.zeros((0, 3), np.int32)))
        else:
            p.write_bytes(data)
        out[name] = p
    return out, marker


# ----------------------------------------------------------------------- the cases
def cases(root: Path, server: FaultServer, slow: bool = True) -> tuple[list[Case], Path]:
    """Every case (without the kills), and the marker file no case may create."""
    scenes = scene_files(root / "scenes")
    tasks = task_files(root / "tasks", scenes)
    maps, marker = map_files(root / "maps")
    good = str(scenes["good"])
    out: list[Case] = []

    def run(name: str, *args: str, expect: Expect, forged: bool = False) -> None:
        d = root / "runs" / name.replace(":", "_")
        out.append(Case(name, ["run", *args, "--log", str(d),
                               "--png", str(d / "episode.svg")], expect, forged))

    for mode, expect in LLM_MODES.items():
        if slow or f"llm:{mode}" not in SLOW_CASES:
            run(f"llm:{mode}", "find the barrel with the acid", "--env", good, "--llm",
                server.spec(mode), "--budget", "2", *CLIENT, expect=expect,
                forged=mode == "forged_region")
    for name, spec in (("unknown_model", f"openai:no_such_model@{server.url}"),
                       ("no_server", "openai:m@http://127.0.0.1:9/v1")):
        run(f"llm:{name}", "find the barrel", "--env", good, "--llm", spec, "--budget", "2",
            *CLIENT, expect="failure")
    for mode, expect in VLM_MODES.items():
        run(f"vlm:{mode}", "find the barrel with the acid", "--env", good, "--vlm",
            server.spec(mode), "--budget", "6", *CLIENT, expect=expect)
    for name, path in scenes.items():
        if name == "good":
            continue
        out.append(Case(f"scene:{name}", ["world", "show", str(path), "--out",
                                          str(root / "plan.png")], "error"))
        out.append(Case(f"scene-run:{name}", ["run", "find it", "--env", str(path),
                                              "--budget", "1", "--log", str(root / "x")],
                        "error"))
    for name, path in tasks.items():
        out.append(Case(f"task:{name}", ["run", "--task", str(path), "--budget", "1",
                                         "--log", str(root / "x")], "error"))
    for name, path in maps.items():
        if name != "good":
            out.append(Case(f"map:{name}", ["map", "query", str(path), "barrel"], "error"))
    out += _cli_cases(root, good, str(maps["good"]), server)
    out += generated_cases(root, good, str(maps["good"]), server)
    return out, marker


# The families of generated cases (their names start "family:").
GENERATED = ("config", "config-file", "config-run", "out", "in", "log", "rec", "replay",
             "scripted", "secret", "escape")


def generated_cases(root: Path, good: str, good_map: str, server: FaultServer) -> list[Case]:
    """The cases :mod:`clue.app.fault_cases` makes from what the program declares."""
    replies = root / "replies.jsonl"  # for record:scripted:... outputs
    replies.write_text('"{}"\n' * 4)
    task = fault_cases.good_task_file(root, good)
    logs, good_log = fault_cases.log_cases(root)
    password = f"pw-faults-{secrets.token_hex(10)}"  # a URL's password: a secret too
    return [*fault_cases.config_cases(root, good),
            *fault_cases.output_cases(root, good, good_map, good_log, task),
            *fault_cases.input_cases(root, good), *logs,
            *fault_cases.recording_cases(root, good), *fault_cases.replay_cases(root, good),
            *fault_cases.secret_cases(root, good, task, server, password)]


def _cli_cases(root: Path, good: str, good_map: str, server: FaultServer) -> list[Case]:
    a_file = root / "a_file.txt"
    a_file.write_text("not a folder\n")
    binary = root / "replies.bin"
    binary.write_bytes(bytes(range(256)) * 4)
    bad = {
        "blank_instruction": ["run", "   ", "--env", good],
        "instruction_and_task": ["run", "find it", "--task", "lab_hazardous_barrel"],
        "huge_instruction": ["run", "x" * 100_000, "--env", good],
        "no_instruction": ["run", "--env", good],
        "png_unknown_extension": ["run", "find it", "--env", good, "--png", str(root / "p.xyz")],
        "png_under_a_file": ["run", "find it", "--env", good, "--png", str(a_file / "p.png")],
        "png_is_a_folder": ["run", "find it", "--env", good, "--png", str(root)],
        "log_under_a_file": ["run", "find it", "--env", good, "--log", str(a_file / "logs")],
        "log_is_a_file": ["run", "find it", "--env", good, "--log", str(a_file)],
        "log_unwritable": ["run", "find it", "--env", good, "--log", "/proc/clue-logs"],
        "budget_zero": ["run", "find it", "--env", good, "--budget", "0"],
        "timeout_zero": ["run", "find it", "--env", good, "--timeout", "0"],
        "tries_zero": ["run", "find it", "--env", good, "--tries", "0"],
        "bad_llm_spec": ["run", "find it", "--env", good, "--llm", "gpt"],
        "bad_vlm_spec": ["run", "find it", "--env", good, "--vlm", "http://"],
        "scripted_missing": ["run", "find it", "--env", good, "--llm", "scripted:/nope.jsonl"],
        "scripted_binary": ["run", "find it", "--env", good, "--llm", f"scripted:{binary}"],
        "env_missing": ["run", "find it", "--env", str(root / "nowhere.yaml")],
        "env_folder": ["run", "find it", "--env", str(root)],
        "env_dev_zero": ["world", "show", "/dev/zero"],
        "task_unknown_id": ["run", "--task", "no_such_task"],
        "view_nan_pose": ["world", "view", good, "--at", "nan,0,0", "--out",
                          str(root / "v.png")],
        "view_huge_pose": ["world", "view", good, "--at", "1e300,0", "--out",
                           str(root / "v.png")],
        "view_huge_image": ["world", "view", good, "--width", "100000", "--out",
                            str(root / "v.png")],
        "show_bad_extension": ["world", "show", good, "--out", str(root / "plan.docx")],
        "map_query_nan_robot": ["map", "query", good_map, "barrel", "--robot", "nan,1"],
        "map_query_huge_robot": ["map", "query", good_map, "barrel", "--robot", "1e300,1"],
        "map_query_blank_concept": ["map", "query", good_map, "  "],
        "map_query_huge_concept": ["map", "query", good_map, "barrel " * 1000],
        "map_query_png_under_file": ["map", "query", good_map, "barrel", "--png",
                                     str(a_file / "q.png")],
        "map_missing": ["map", "query", str(root / "none.map"), "barrel"],
        "map_build_out_under_file": ["map", "build", good, "--out", str(a_file / "m.map")],
        # small runs, should the check ever regress
        "bench_tasks_out_is_a_file": ["bench", "tasks", "--out", str(a_file), "--tasks",
                                      "lab_hazardous_barrel", "--workers", "1", "--budget",
                                      "1", "--methods", "clue"],
        "bench_paths_out_under_file": ["bench", "paths", "--out", str(a_file / "p"),
                                       "--trials", "1", "--max-points", "3"],
    }
    out = [Case(f"cli:{k}", v, "error") for k, v in bad.items()]
    d = root / "runs" / "cli_png_new_folder"
    out.append(Case("cli:png_in_new_folder", ["run", "find the barrel", "--env", good,
                                              "--budget", "1", "--log", str(d),
                                              "--png", str(d / "new" / "ep.svg")], "ok"))
    out.append(Case("cli:map_query_markup_concept", ["map", "query", good_map,
                                                     "[/x] [bold]barrel["], "ok"))
    out.append(Case("cli:markup_in_instruction", ["run", "find the [red]barrel[/red] [/]",
                                                  "--env", good, "--budget", "1", "--log",
                                                  str(root / "runs" / "markup")], "ok"))
    return out


# ----------------------------------------------------------------------- running a case
@dataclass
class CliRun:
    rc: int | None  # None: still running at the deadline
    stdout: str
    stderr: str
    seconds: float
    traceback: str = ""


def run_cli(args: list[str], main: Callable[[list[str]], None],
            timeout_s: float = CASE_LIMIT_S) -> CliRun:
    """``clue ARGS`` through the CLI's own entry point ``main``
    (:func:`clue.app.cli.main`), in this process, with stdout and stderr captured. An
    exception that escapes it is a traceback."""
    out, err = io.StringIO(), io.StringIO()
    box: dict[str, Any] = {}

    def target() -> None:
        with redirect_stdout(out), redirect_stderr(err):
            try:
                main(args)
                box["rc"] = 0
            except SystemExit as e:
                box["rc"] = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
            except BaseException:  # what the benchmark is looking for
                box["tb"] = traceback.format_exc()
                box["rc"] = -1

    t0 = time.perf_counter()
    th = threading.Thread(target=target, daemon=True, name="fault-case")
    th.start()
    th.join(timeout_s)
    return CliRun(box.get("rc"), out.getvalue(), err.getvalue(), time.perf_counter() - t0,
                  box.get("tb", ""))


_STEP = re.compile(r"^step (\d+)\b", re.MULTILINE)


def _log_records(log_dir: Path) -> tuple[list[dict[str, Any]], int] | None:
    """(records, torn lines before the last) of the one log in ``log_dir``, if any."""
    logs = sorted(log_dir.glob("*.jsonl")) if _is(log_dir, Path.is_dir) else []
    if not logs:
        return None
    records, torn = [], 0
    lines = logs[-1].read_text(encoding="utf-8", errors="replace").splitlines()
    for i, line in enumerate(lines):
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            torn += i < len(lines) - 1  # only a last line may be torn by a kill
    return records, torn


_U_ESC = re.compile(r"\\+[uU]([0-9a-fA-F]{4})")
_X_ESC = re.compile(r"\\+x([0-9a-fA-F]{2})")
_B64_RUN = re.compile(r"[A-Za-z0-9+/_-]{16,}={0,2}")
_HEX_RUN = re.compile(r"(?:[0-9a-fA-F]{2}){8,}")
# What must never reach a terminal from outside: ESC (and so every ANSI sequence), the
# one-byte CSI, BEL, and bidi overrides that reorder what is shown.
_TERMINAL = re.compile("[\x1b\x9b\x07\u202a-\u202e\u2066-\u2069]")


def _unescape(text: str) -> str:
    text = _U_ESC.sub(lambda m: chr(int(m[1], 16)), text)
    return _X_ESC.sub(lambda m: chr(int(m[1], 16)), text)


def decoded_views(text: str) -> list[str]:
    """``text`` and what one or two decodes make of it: JSON/Python escapes, percent and
    HTML entities (mixed freely), and every base64 or hex run decoded. A secret in any
    of them is one step from clear for whoever reads the output."""
    views = {text}
    for _ in range(2):
        for t in list(views):
            views |= {_unescape(t), urllib.parse.unquote(t), html.unescape(t)}
    out = list(views)
    for run in _B64_RUN.findall(text):
        for cut in range(4):  # the run may start inside what was encoded
            body = run[cut:].rstrip("=")
            body += "=" * (-len(body) % 4)
            for decode in (base64.b64decode, base64.urlsafe_b64decode):
                with contextlib.suppress(binascii.Error, ValueError):
                    out.append(decode(body).decode("latin-1"))
    for run in _HEX_RUN.findall(text):
        out.append(bytes.fromhex(run).decode("latin-1"))
    return out


def holds_secret(text: str, secret_list: list[str]) -> bool:
    """Whether ``text`` holds any of ``secret_list`` in clear or in an encoding one decode
    undoes (measured independently of :mod:`clue.redact`, which removes them)."""
    if not text:
        return False
    return any(sec in view for view in decoded_views(text) for sec in secret_list)


def rrd_texts(path: Path) -> str:
    """Every string a Rerun recording holds (its chunks are compressed: searching the
    bytes would miss them), joined; the raw bytes where the SDK cannot read it."""
    try:
        import pyarrow as pa  # type: ignore[import-untyped]
        from rerun.chunk import RrdReader
    except ImportError:
        return path.read_bytes().decode("latin-1")
    out: list[str] = []

    def walk(v: Any) -> None:
        if isinstance(v, str):
            out.append(v)
        elif isinstance(v, list | tuple):
            for x in v:
                walk(x)
        elif isinstance(v, dict):
            for x in v.values():
                walk(x)

    try:
        for chunk in RrdReader(path).stream().to_chunks():
            batch = chunk.to_record_batch()
            for col in batch.columns:
                kind = str(col.type)
                if "string" in kind or "utf8" in kind or pa.types.is_string(col.type):
                    walk(col.to_pylist())
    except Exception:  # a recording the SDK cannot read: its bytes, as they are
        return path.read_bytes().decode("latin-1")
    return "\n".join(out)


def _file_text(f: Path) -> str:
    if f.suffix == ".rrd":
        return rrd_texts(f)
    return f.read_bytes().decode("utf-8", errors="replace")


def _is(p: Path | None, test: Callable[[Path], bool]) -> bool:
    """``test(p)``, False where the name itself is refused (a case's path may be 300
    bytes long on purpose)."""
    try:
        return p is not None and test(p)
    except (OSError, ValueError):
        return False


def _leaks(secret_list: list[str], texts: list[str], files: list[Path]) -> int:
    n = sum(holds_secret(t, secret_list) for t in texts)
    for f in dict.fromkeys(files):  # each file once
        if _is(f, Path.is_file) and not _is(f, Path.is_symlink):
            n += holds_secret(_file_text(f), secret_list)
    return n


def _option(args: list[str], name: str) -> Path | None:
    return Path(args[args.index(name) + 1]) if name in args else None


def _written(case: Case) -> list[Path]:
    """Every file the case wrote: its log and picture, and all under its ``out``."""
    log_dir, png = _option(case.args, "--log"), _option(case.args, "--png")
    files = [p for p in (log_dir.glob("*.jsonl") if _is(log_dir, Path.is_dir) and log_dir
                         else [])]
    files += [png] if png is not None else []
    if case.out is not None and _is(case.out, Path.is_dir):
        files += [f for f in sorted(case.out.rglob("*")) if f.is_file()]
    return files


def judge(case: Case, r: CliRun, key: str, marker: Path) -> Outcome:
    """Whether a case ended as it should, and what went wrong if not."""
    o = Outcome(case.name, r.rc, round(r.seconds, 2), clean=False)
    o.hang = r.rc is None
    o.traceback = bool(r.traceback) or "Traceback (most recent call last)" in r.stderr + r.stdout
    log_dir, png = _option(case.args, "--log"), _option(case.args, "--png")
    o.secret_leaks = _leaks([key, *case.secrets], [r.stdout, r.stderr], _written(case))
    why: list[str] = []
    if marker.exists():
        why.append("a checkpoint named in a map header ran code")
    if _TERMINAL.search(r.stdout + r.stderr):
        o.hijacked = True
        why.append("raw terminal control characters reached the terminal")
    if case.check is not None and (problem := case.check()) is not None:
        why.append(problem)
        o.secret_leaks += problem.startswith("LEAK")
        o.lost_steps += problem.endswith("(lost)")
    logged = _log_records(log_dir) if log_dir is not None else None
    if logged is not None:
        records, torn = logged
        steps = sum(rec.get("type") == "step" for rec in records)
        shown = len(_STEP.findall(r.stdout))
        o.lost_steps += max(0, shown - steps) + torn
        if records and records[0].get("type") == "start" and \
                not any(rec.get("type") == "end" for rec in records):
            o.lost_steps += 1  # the end record (the picture and grade may follow it): lost
        if case.forged and steps >= 2:
            step2 = [rec for rec in records if rec.get("type") == "step"][1]
            user = next((m["content"] for m in step2["prompt"] if m["role"] == "user"), "")
            if sum(ln.strip() == "## Task" for ln in user.splitlines()) != 1:
                o.hijacked = True
                why.append("an LLM-written name forged a prompt section")
    err_lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    if case.expect == "ok" and r.rc != 0:
        why.append(f"expected success, got rc {r.rc}: {' '.join(err_lines)[:200]}")
    elif case.expect == "error":
        if r.rc in (0, None, -1):
            why.append(f"expected one clear error, got rc {r.rc}")
        elif not err_lines:
            why.append("failed without a message")
        elif len(err_lines) > 1 and not any("Invalid value" in ln or "Missing" in ln
                                             or "Error" in ln for ln in err_lines):
            why.append(f"{len(err_lines)} error lines")
    elif case.expect in ("failure", "recorded", "interrupted"):
        ok_rc = {"failure": (1,), "recorded": (0, 1), "interrupted": (130,)}[case.expect]
        if r.rc not in ok_rc:
            why.append(f"expected a recorded {case.expect}, got rc {r.rc}")
        if logged is None or not any(rec.get("type") == "end" for rec in logged[0]):
            why.append("no end record in the log")
        if png is not None and not _is(png, Path.is_file):
            why.append("no picture")
        if case.expect in ("failure", "interrupted") and not (
                err_lines and err_lines[-1].startswith("error:")):
            why.append("no error line")
    if o.hang:
        why.append(f"still running after {CASE_LIMIT_S:.0f} s")
    if o.traceback:
        why.append("traceback: " + (r.traceback or r.stderr).strip().splitlines()[-1][:200])
    if o.lost_steps:
        why.append(f"{o.lost_steps} step(s) or records lost")
    if o.secret_leaks:
        why.append(f"a secret is in {o.secret_leaks} output(s)")
    o.why = "; ".join(why)
    o.clean = not why
    return o


# ----------------------------------------------------------------------- kills
def _has_step(log_dir: Path) -> bool:
    logged = _log_records(log_dir)
    return logged is not None and any(r.get("type") == "step" for r in logged[0])


def kill_case(i: int, root: Path, scene: Path, server: FaultServer, key: str,
              rng: random.Random) -> Outcome:
    """``clue run`` in a child process, SIGKILLed at a random moment mid-episode (the
    server answers every 0.5 s); then: torn lines, lost steps, the key."""
    d = root / "kills" / f"kill_{i}"
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "OPENAI_API_KEY": key}
    cmd = [sys.executable, "-m", "clue.app.cli", "run", "find the barrel with the acid", "--env",
           str(scene), "--llm", server.spec("slow_ok"), "--budget", "40", "--log", str(d),
           "--timeout", "5"]
    t0 = time.perf_counter()
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                          text=True) as p:
        # Wait for the first step on record (start-up loads the models: a kill then
        # proves nothing), then kill at a random moment among the next steps.
        deadline = t0 + CASE_LIMIT_S - 10
        while time.perf_counter() < deadline and p.poll() is None and not _has_step(d):
            time.sleep(0.05)
        time.sleep(rng.uniform(0.0, 4.0))
        early = not _has_step(d)
        if p.poll() is None:
            p.send_signal(signal.SIGKILL)
        stdout, stderr = p.communicate(timeout=30)
    r = CliRun(p.returncode, stdout, stderr, time.perf_counter() - t0)
    o = judge(Case(f"kill:{i}", ["--log", str(d)], "ok"), r, key, root / "never")
    o.early = early
    # A kill is the expected end: judge the record, not the exit code.
    why = [w for w in o.why.split("; ") if w and not w.startswith("expected success")
           and not w.startswith("1 step(s) or records lost")]
    logged = _log_records(d)
    if logged is not None and logged[0] and \
            not any(rec.get("type") == "end" for rec in logged[0]):
        o.lost_steps -= 1  # a killed run cannot write its end record: not a loss
    if o.lost_steps:
        why.append(f"{o.lost_steps} step(s) lost")
    o.why = "; ".join(why)
    o.clean = not why
    return o


def interrupt_case(i: int, root: Path, scene: Path, key: str, rng: random.Random) -> Outcome:
    """``clue run`` in a child process, sent SIGINT (Ctrl-C) at a random moment after its
    first step: exit 130 with one line, the end record, the picture, the report and the
    recording all written."""
    d = root / "interrupts" / f"sigint_{i}"
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "OPENAI_API_KEY": key}
    case = Case(f"kill:sigint_{i}", [
        "run", "find the barrel with the acid", "--env", str(scene), "--budget", "40",
        "--log", str(d), "--png", str(d / "ep.svg"), "--report", str(d / "ep.html"),
        "--rerun", str(d / "ep.rrd")], "interrupted", out=d)
    t0 = time.perf_counter()
    with subprocess.Popen([sys.executable, "-m", "clue.app.cli", *case.args],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                          text=True) as p:
        deadline = t0 + CASE_LIMIT_S - 10
        while time.perf_counter() < deadline and p.poll() is None and not _has_step(d):
            time.sleep(0.05)
        time.sleep(rng.uniform(0.0, 1.0))
        early = not _has_step(d)
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
        try:
            stdout, stderr = p.communicate(timeout=CASE_LIMIT_S)
        except subprocess.TimeoutExpired:
            p.kill()
            stdout, stderr = p.communicate()
    r = CliRun(p.returncode, stdout, stderr, time.perf_counter() - t0)
    o = judge(case, r, key, root / "never")
    o.early = early
    missing = [n for n in ("ep.html", "ep.rrd") if not (d / n).is_file()]
    if missing and r.rc == 130:
        o.lost_steps += len(missing)
        o.why = "; ".join(filter(None, [o.why, f"not written: {', '.join(missing)} (lost)"]))
        o.clean = False
    return o


def map_save_kill_case(root: Path, scene: Path, key: str) -> Outcome:
    """``clue map build --out EXISTING`` SIGKILLed while it writes the new map: the old
    map must still load (it was opened in place and left at 0 bytes before)."""
    from clue.mapping.encoders.sim import SimEncoder
    from clue.mapping.language_map import LanguageMap, MapFileError

    d = root / "kills" / "map_save"
    d.mkdir(parents=True, exist_ok=True)
    existing = LanguageMap(SimEncoder()).save(d / "existing.map")
    env = {**os.environ, "OPENAI_API_KEY": key}
    cmd = [sys.executable, "-m", "clue.app.cli", "map", "build", str(scene), "--out",
           str(existing), "-q"]
    t0 = time.perf_counter()
    killed = False
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                          text=True) as p:
        while time.perf_counter() - t0 < CASE_LIMIT_S - 5 and p.poll() is None:
            if any(d.glob(".existing.*")):  # the new map is being written
                p.send_signal(signal.SIGKILL)
                killed = True
                break
            time.sleep(0.002)
        hung = False
        try:
            _, stderr = p.communicate(timeout=30)
        except subprocess.TimeoutExpired:  # neither saved nor done: a hang, not the bench's crash
            p.kill()
            _, stderr = p.communicate()
            hung = True
    o = Outcome("kill:map_save", p.returncode, round(time.perf_counter() - t0, 2), clean=False,
                hang=hung)
    why = [f"map build neither saved nor ended in {CASE_LIMIT_S + 25:.0f} s (hang)"] if hung else []
    try:
        LanguageMap.load(existing)
    except MapFileError as e:
        o.lost_steps = 1
        why.append(f"the map saved over is gone (lost): {e}")
    if not killed and not hung and p.returncode != 0:
        why.append(f"map build failed before the kill: rc {p.returncode}: {stderr[-200:]}")
    o.traceback = "Traceback (most recent call last)" in stderr and not killed
    o.why = "; ".join(why)
    o.clean = not why
    return o


# ----------------------------------------------------------------------- the benchmark
def _warm_up() -> None:
    """Load the sentence model once before any case is timed: it is the same for every
    case, and 20 s of it would land on whichever case ran first."""
    from clue.sentences import embed_sentences

    embed_sentences(["barrel"])


@contextmanager
def bench_environment(key: str) -> Iterator[None]:
    """The fake key in the environment, pictures as SVG with text kept as text."""
    import matplotlib

    saved = os.environ.get("OPENAI_API_KEY")
    font = matplotlib.rcParams["svg.fonttype"]
    os.environ["OPENAI_API_KEY"] = key
    matplotlib.rcParams["svg.fonttype"] = "none"
    try:
        yield
    finally:
        matplotlib.rcParams["svg.fonttype"] = font
        if saved is None:
            os.environ.pop("OPENAI_API_KEY", None)
        else:
            os.environ["OPENAI_API_KEY"] = saved


def run_faults(root: Path, main: Callable[[list[str]], None], kills: int = 3,
               slow: bool = True, seed: int = 0, only: str | None = None) -> Report:
    """Every case run through the CLI's entry point ``main``, in ``root`` (the corpus and
    the runs' outputs stay there)."""
    key = f"sk-faultbench-{secrets.token_hex(12)}"
    rng = random.Random(seed)
    report = Report()
    with FaultServer() as server, bench_environment(key):
        all_cases, marker = cases(root, server, slow=slow)
        _warm_up()
        for case in all_cases:
            if only is not None and not case.name.startswith(only):
                continue
            report.outcomes.append(judge(case, run_cli(case.args, main), key, marker))
        scene = root / "scenes" / "good.yaml"
        if only is None or "kill:".startswith(only) or only.startswith("kill:"):
            for i in range(kills):
                report.outcomes.append(kill_case(i, root, scene, server, key, rng))
            for i in range(min(kills, 2)):
                report.outcomes.append(interrupt_case(i, root, scene, key, rng))
            if kills:
                report.outcomes.append(map_save_kill_case(root, scene, key))
    return report
