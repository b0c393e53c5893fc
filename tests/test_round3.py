"""Reliability and security round 3 (issue 31): secrets in every encoding, logs as
untrusted input, control characters, writes that cannot destroy, Ctrl-C, bounded
config and files, recordings that do not fit, generated fault cases. Each test failed
on the code before the issue's fix it names."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np
import pytest

from clue.app.cli import main
from clue.app.fault_cases import PRIVATE_TEXT, good_log_records, write_log
from clue.app.fault_server import ENCODINGS
from clue.app.faults import bench_environment, holds_secret, judge, rrd_texts, run_cli
from clue.redact import REDACTED, escape_controls, register_url_secrets, scrub_text
from conftest import fault_case_names, fault_corpus

KEY = "sk-round3-0123456789abcdefABCDEF"
DATA = Path(__file__).parent / "data"


@pytest.fixture
def key(monkeypatch: pytest.MonkeyPatch) -> str:
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    return KEY


# ------------------------------------------------------------------ 1: secrets by meaning
@pytest.mark.parametrize("enc", list(ENCODINGS))
def test_the_key_in_any_encoding_is_scrubbed(key: str, enc: str) -> None:
    text = f"upstream said: {ENCODINGS[enc](key)} (and more)"
    assert holds_secret(text, [key])  # the bench's decoder finds it before scrubbing...
    assert not holds_secret(scrub_text(text), [key])  # ...and not after


def test_a_json_escaped_key_is_scrubbed_in_the_log_and_the_rerun_recording(
        key: str, tmp_path: Path) -> None:
    from clue.episode.log import EpisodeLog
    from clue.episode.recorder import StepRecord
    from clue.viz.rerun_view import RerunEpisodeView

    escaped = "\\u0073\\u006b" + key[2:]
    log = EpisodeLog(tmp_path / "ep.jsonl")
    log.write({"type": "step", "reply": json.dumps({"goal": escaped})})
    log.close()
    assert not holds_secret((tmp_path / "ep.jsonl").read_text(), [key])
    view = RerunEpisodeView(tmp_path / "ep.rrd")
    view.step(StepRecord(step=1, observation="", action="answer", rejected=False,
                         result=f"said {escaped}", hypothesis={"goal": f"key {key}"},
                         prompt=[], reply="", notes=[], llm_calls=1, llm_usage={},
                         vlm_usage=None, behaviour_s=0.0, robot_xy=(0.0, 0.0), wall_s=0.0))
    view.close()
    texts = rrd_texts(tmp_path / "ep.rrd")
    assert "said" in texts and REDACTED in texts and not holds_secret(texts, [key])


def test_url_passwords_are_cut_wherever_urls_show() -> None:
    password = "hunter2-round3-pw"
    url = f"http://bob:{password}@llm.example:8000/v1#qwen"
    assert scrub_text(f"llm.spec: {url}") == "llm.spec: http://[REDACTED]@llm.example:8000/v1#qwen"
    assert scrub_text("https://h/v1?api_key=abc123&x=1") == "https://h/v1?api_key=[REDACTED]&x=1"
    register_url_secrets(url)  # the password alone, and the Basic-auth header's form
    assert password not in scrub_text(f"401 for user bob, password {password}")
    import base64

    basic = base64.b64encode(f"bob:{password}".encode()).decode()
    assert basic not in scrub_text(f"Authorization: Basic {basic}")


# ------------------------------------------------------------------ 2: logs are untrusted
def test_report_reads_a_hand_edited_log_and_inlines_no_outside_file(tmp_path: Path) -> None:
    from clue.viz.report import EpisodeLogData, render_report

    private = tmp_path / "private.png"
    from clue.app.fault_cases import _png

    private.write_bytes(_png(text=PRIVATE_TEXT))
    recs = good_log_records("episode_files")
    recs[1] = {**recs[1], "llm_usage": [1, 2], "hypothesis": "a string", "notes": 7,
               "inspection": {"image": str(private)}}
    recs[2] = {**recs[2], "inspection": {**recs[2]["inspection"],
                                         "image": "episode_files/../../private.png"}}
    recs[3] = {**recs[3], "llm_tokens": None, "answer_nodes": "barrel_2"}
    recs[4] = {"type": "picture", "topdown": str(private)}
    log = write_log(tmp_path / "logs" / "episode.jsonl", recs, ["[1, 2, 3]", "3"])
    data = EpisodeLogData.read(log)
    page = render_report(data)
    import base64

    assert base64.b64encode(private.read_bytes()).decode() not in page  # the whole file
    assert "outside episode_files/, so not read" in page
    assert any("step.llm_usage is a list, not UsageRecord" in p for p in data.problems)
    assert any("a list, not a record" in p for p in data.problems)
    assert "Left out of this page" in page


# ------------------------------------------------------------------ 3: controls as text
def test_terminal_escapes_from_outside_are_shown_not_obeyed(tmp_path: Path) -> None:
    from clue.app.cli import _shown
    from clue.viz.html import esc

    evil = "done \x1b[2J\x1b]0;title\x07 \u202eevil\x9b1m"
    for shown in (_shown(evil), esc(evil), escape_controls(evil)):
        assert not any(c in shown for c in "\x1b\x07\u202e\x9b"), repr(shown)
    assert "\\x1b[2J" in _shown(evil)
    decision = {"hypothesis": {"goal": f"g {evil}", "confirmed": {"objects": [], "regions": []},
                               "hypothesized": {"entities": [], "ruled_out": []},
                               "uncertainties": []},
                "action": {"name": "answer", "text": evil, "objects": []}}
    script = tmp_path / "replies.jsonl"
    script.write_text(json.dumps(decision) + "\n")
    r = run_cli(["run", "find it", "--env", str(DATA / "tiny.yaml"), "--budget", "1",
                 "--llm", f"scripted:{script}", "--log", str(tmp_path / "runs"),
                 "--png", str(tmp_path / "ep.png")], main, timeout_s=600)
    assert r.rc == 0, r.stderr
    assert not any(c in r.stdout + r.stderr for c in "\x1b\x07\u202e\x9b")


# ------------------------------------------------------------------ 5: writes cannot destroy
def test_a_save_that_dies_midway_leaves_the_old_map(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    from clue.mapping.encoders.sim import SimEncoder
    from clue.mapping.language_map import LanguageMap

    path = LanguageMap(SimEncoder()).save(tmp_path / "lab.map")
    before = path.read_bytes()

    def dies(fh: object, **arrays: object) -> None:
        fh.write(b"PK\x03\x04 half a map")  # type: ignore[attr-defined]
        raise KeyboardInterrupt  # Ctrl-C (or a kill) while the new map is written

    monkeypatch.setattr(np, "savez", dies)
    with pytest.raises(KeyboardInterrupt):
        LanguageMap(SimEncoder()).save(path)
    assert path.read_bytes() == before and LanguageMap.load(path) is not None
    assert [p.name for p in tmp_path.iterdir()] == ["lab.map"]  # no temporary left


def test_outputs_are_checked_for_names_and_special_files(tmp_path: Path) -> None:
    from clue.outputs import OutputPathError, check_output_dir, check_output_file

    fifo = tmp_path / "out.html"
    os.mkfifo(fifo)
    with pytest.raises(OutputPathError, match="is a FIFO"):
        check_output_file(fifo, "--report")
    with pytest.raises(OutputPathError, match="at most 255"):
        check_output_file(tmp_path / ("n" * 300 + ".png"), "--png")
    with pytest.raises(OutputPathError, match="is a character device"):
        check_output_file(Path("/dev/zero"), "--out")
    with pytest.raises(OutputPathError, match="at most 4096"):
        check_output_dir(tmp_path.joinpath(*["d" * 200] * 25), "--log")


def test_two_logs_of_one_name_get_two_pages(tmp_path: Path) -> None:
    logs = [write_log(tmp_path / d / "episode.jsonl", good_log_records("episode_files"))
            for d in ("a", "b")]
    r = run_cli(["report", *map(str, logs), "--out", str(tmp_path / "pages")], main)
    assert r.rc == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "pages").iterdir()) == [
        "episode-2.html", "episode.html"]


# ------------------------------------------------------------------ 6: Ctrl-C
def test_ctrl_c_ends_the_episode_as_a_recorded_interruption(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from clue.episode.log import read_log
    from clue.llm.scripted import ScriptedLLM

    query = {"hypothesis": {"goal": "g", "confirmed": {"objects": [], "regions": []},
                            "hypothesized": {"entities": [], "ruled_out": []},
                            "uncertainties": []},
             "action": {"name": "query", "concept": "barrel"}}
    script = tmp_path / "replies.jsonl"
    script.write_text((json.dumps(query) + "\n") * 5)
    real = ScriptedLLM.complete

    def interrupted(self: ScriptedLLM, messages: list, schema: dict | None = None) -> object:
        if len(self.calls) == 2:
            raise KeyboardInterrupt  # what SIGINT raises in the main thread
        return real(self, messages, schema)

    monkeypatch.setattr(ScriptedLLM, "complete", interrupted)
    d = tmp_path / "runs"
    r = run_cli(["run", "find the barrel", "--env", str(DATA / "tiny.yaml"), "--budget", "5",
                 "--llm", f"scripted:{script}", "--log", str(d), "--png", str(d / "ep.png"),
                 "--report", str(d / "ep.html")], main, timeout_s=600)
    assert r.rc == 130, r.stderr + r.traceback
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: interrupted (Ctrl-C) after 2")
    types = [rec["type"] for rec in read_log(next(d.glob("*.jsonl")))]
    assert types == ["start", "step", "step", "end", "picture"]
    assert (d / "ep.png").is_file() and (d / "ep.html").is_file()


# ------------------------------------------------------------------ 7: bounds, readers
def _bomb(prefix: str = "") -> str:
    return f"{prefix}a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"{prefix}{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
        for p, c in zip("abcdefgh", "bcdefghi", strict=True))


def test_alias_bombs_fifos_and_devices_are_refused_at_once(tmp_path: Path) -> None:
    from clue.config import ConfigError, load_config

    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(_bomb())
    fifo = tmp_path / "config.yaml"
    os.mkfifo(fifo)
    t0 = time.perf_counter()
    for path, why in ((bomb, "alias bomb"), (fifo, "is a FIFO"),
                      (Path("/dev/zero"), "is a character device"),
                      (tmp_path / ("n" * 300), "at most 255")):
        with pytest.raises(ConfigError, match=why):
            load_config(path)
    with pytest.raises(ConfigError, match="alias bomb"):
        load_config(None, ["episode.budget=[" + _bomb().replace("\n", ", ") + "]"])
    assert time.perf_counter() - t0 < 5  # hung for minutes before


def test_a_grid_that_would_not_fit_is_refused_before_it_is_allocated() -> None:
    from clue.config import ConfigError, load_config
    from clue.config.build import make_map
    from clue.mapping.occupancy import GridTooLarge, OccupancyMap
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    grid = OccupancyMap(resolution=0.02)
    with pytest.raises(GridTooLarge, match=r"raise map\.grid_resolution"):
        grid._ensure(np.array([[0.0, 0.0], [5e4, 3.0]]), margin=1.0)
    assert grid.free_votes.size == 0  # nothing allocated
    scene = load_scene(DATA / "tiny.yaml").model_copy(update={"bounds": (0.0, 0.0, 400.0,
                                                                         400.0),
                                                              "grid_resolution": 1.0})
    with SimWorld(scene) as world, pytest.raises(ConfigError, match="would take"):
        make_map(world, load_config(None, ["map.grid_resolution=0.02"]))


# ------------------------------------------------------------------ 8: recordings that do not fit
def test_a_recording_of_another_scene_or_implausible_poses_says_so(tmp_path: Path) -> None:
    from clue.app.fault_cases import _camera, _edit, _good_tum, _gt_line, _tum_variant

    good = _good_tum(tmp_path, str(DATA / "tiny.yaml"))
    other = _tum_variant(good, "other", _camera(scene="lab"))
    far = _tum_variant(good, "far", _edit("groundtruth.txt", _gt_line(
        lambda f: [f[0], "1e12", *f[2:]])))
    out = str(tmp_path / "m.map")
    for folder, why in ((other, "is a recording of the scene 'lab', not of 'tiny'"),
                        (far, "implausible pose: translation")):
        r = run_cli(["map", "build", str(DATA / "tiny.yaml"), "--tum", str(folder), "--out",
                     out, "-q"], main, timeout_s=600)
        assert r.rc == 2 and why in r.stderr, r.stderr
    r = run_cli(["map", "build", str(DATA / "tiny.yaml"), "--tum", str(good), "--intrinsics",
                 "1e12,1e12,32,24", "--out", out, "-q"], main, timeout_s=600)
    assert r.rc == 2 and "implausible focal lengths" in r.stderr
    r = run_cli(["map", "build", str(DATA / "tiny.yaml"), "--tum", str(good), "--out", out,
                 "-q"], main, timeout_s=600)
    assert r.rc == 0, r.stderr


# ------------------------------------------------------------------ 9: generated cases
@pytest.fixture(scope="module")
def corpus() -> tuple[list, Path]:
    return fault_corpus()  # built once per session (conftest)


def test_the_fault_benchmark_generates_cases_from_what_is_declared(corpus: tuple) -> None:
    from clue.config.tree import BOUNDS
    from clue.episode.log_schema import SCHEMA

    names = {c.name for c in corpus[0]}
    assert len(names) == len(corpus[0]) >= 400
    for key, b in BOUNDS.items():
        if b.lo is not None:
            assert {f"config:{key}:at_lo", f"config:{key}:below"} <= names
    for rtype, fields in SCHEMA.items():
        assert sum(n.startswith(f"log:{rtype}.") for n in names) >= len(fields) - 2
    for enc in ENCODINGS:
        assert {f"secret:llm:echo_key_{enc}", f"secret:llm:echo_key_{enc}_500"} <= names


# The cheap generated families, every case of them (the rest run in bench faults and
# below, marked slow).
FAST = ("config:", "config-file:", "log:", "in:", "out:run--")


def _case_names(prefixes: tuple[str, ...]) -> list[str]:
    return fault_case_names(prefixes)


def _run(corpus: tuple, name: str) -> None:
    case = next(c for c in corpus[0] if c.name == name)
    with bench_environment(KEY):
        o = judge(case, run_cli(case.args, main), KEY, corpus[1])
    assert o.clean, o.why


@pytest.mark.parametrize("name", _case_names(FAST))
def test_generated_fast_cases(corpus: tuple, name: str) -> None:
    _run(corpus, name)


# Episodes: a sample of each family (bench faults runs all of them).
RUNS = ("secret:llm:echo_key_json_u", "secret:llm:echo_key_base64_500", "secret:llm_url_500",
        "escape:llm:ansi_reply", "config-run:map.grid_resolution:lo")


@pytest.mark.slow
@pytest.mark.parametrize("name", [*_case_names(("rec:", "replay:", "scripted:")), *RUNS])
def test_generated_run_cases(corpus: tuple, name: str) -> None:
    _run(corpus, name)


def test_the_leak_detector_decodes_what_it_reads() -> None:
    assert not holds_secret(f"x {REDACTED} y", [KEY])
    assert holds_secret(json.dumps({"k": KEY}), [KEY])
    assert holds_secret(json.dumps(json.dumps("\\u0073" + KEY[1:])), [KEY])  # twice escaped
