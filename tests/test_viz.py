"""Seeing an episode as a user would: the HTML report and the benchmark index opened in
headless Chromium (not blank, no console errors), made from the JSONL log alone; the
Rerun recording of a short episode read back with the Rerun SDK (entities, steps)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from browser import blank_reason, chromium, render
from clue.app.run import EpisodeRun, run_episode
from clue.bench.harness import run_benchmark
from clue.bench.pages import grounding_index, paths_index
from clue.bench.paths import PathsConfig, run_paths
from clue.bench.tasks import Task, load_task
from clue.episode.log import read_log
from clue.viz.report import EpisodeLogData, render_report, write_report

DATA = Path(__file__).parent / "data"
# Skipped without chromium, except where CLUE_REQUIRE_BROWSER is set (CI): there they fail.
needs_chromium = pytest.mark.skipif(
    chromium() is None and not os.environ.get("CLUE_REQUIRE_BROWSER"),
    reason="chromium is not installed (make test installs it: apt-get install -y chromium)")


def _has_rerun() -> bool:
    try:
        import rerun  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.fixture(scope="module")
def episode(tmp_path_factory: pytest.TempPathFactory) -> tuple[EpisodeRun, Path, Path | None]:
    """One real offline episode of the tiny occlusion task (it inspects, grasps the tarp,
    places it, inspects again, answers), with its log and, where rerun-sdk is installed,
    its recording."""
    task: Task = load_task(DATA / "tiny_task.yaml")
    out = tmp_path_factory.mktemp("episode")
    rrd = out / "episode.rrd" if _has_rerun() else None
    view = None
    if rrd is not None:
        from clue.viz.viewer import rerun_episode_view

        view = rerun_episode_view(rrd)
    run = run_episode(task.instruction, task.env, task=task, log_path=out / "ep.jsonl",
                      view=view)
    assert run.grade is not None and run.grade.success
    return run, out / "ep.jsonl", rrd


def _inspects(run: EpisodeRun) -> list[int]:
    """Steps with a VLM look: each inspect, and a grasp that lifted a cover (the robot
    looks where it lay, so that what it hid is named by what it is)."""
    return [s.step for s in run.result.steps if s.action.startswith("inspect(")
            or (s.action.startswith("grasp(") and "uncovered now" in s.result)]


@pytest.mark.slow
def test_log_carries_what_the_report_needs(episode) -> None:
    run, log, _ = episode
    records = read_log(log)
    start = records[0]
    assert start["type"] == "start" and start["env"] == "tiny" and start["budget"] == 20
    assert start["task_id"] == "tiny_acid_barrel" and start["task_type"] == "occlusion"
    assert [r["type"] for r in records[-3:]] == ["end", "picture", "grade"]
    pictures = [r for r in records if r["type"] == "picture"]
    assert len(pictures) == 1 and (log.parent / pictures[0]["topdown"]).is_file()
    steps = [r for r in records if r["type"] == "step"]
    inspected = [s for s in steps if s["inspection"]]
    assert [s["step"] for s in inspected] == _inspects(run) and len(inspected) >= 2
    for s in inspected:
        info = s["inspection"]
        asked = s["action"] if s["action"].startswith("inspect(") else \
            "What lies where tarp_1 was, now that it is lifted?"  # the look under a cover
        assert info["question"] in asked and info["reply"]
        img = np.asarray(Image.open(log.parent / info["image"]).convert("RGB"))
        assert img.shape == (240, 320, 3)
        if info["marker"] is not None:  # the marker the VLM saw is drawn: its red ring
            u, v = (round(c) for c in info["marker"])
            patch = img[max(v - 12, 0):v + 13, max(u - 12, 0):u + 13].astype(int)
            red = (patch[..., 0] > 180) & (patch[..., 1] < 80) & (patch[..., 2] < 80)
            assert red.sum() >= 10
    assert all(s["inspection"] is None for s in steps if s not in inspected)


@pytest.mark.slow
def test_report_is_made_from_the_log_alone_and_is_self_contained(episode, tmp_path) -> None:
    run, log, _ = episode
    # Moved elsewhere with the pictures beside it: the report needs nothing else.
    moved = tmp_path / "elsewhere" / "ep.jsonl"
    moved.parent.mkdir()
    shutil.copyfile(log, moved)
    shutil.copytree(log.parent / "ep_files", moved.parent / "ep_files")
    html = render_report(moved)
    assert "Locate the barrel with the corrosive acid." in html
    assert "success" in html and "the answer refers to barrel_2" in html
    # every inspection's camera image and the top-down picture, inlined
    assert html.count('src="data:image/png;base64,') == len(_inspects(run)) + 1
    assert not re.search(r'(src|href)="(?!data:|#)', html), "a reference to another file"
    assert "<link" not in html and "@import" not in html
    for s in run.result.steps:
        assert f'id="step-{s.step}"' in html
    # the hypothesis diff: what was ruled out appears as added at some step
    assert '<span class="add">+' in html
    assert html.count("<details>") >= len(run.result.steps)  # folded observations


@pytest.mark.slow
@needs_chromium
def test_episode_report_in_chromium(episode, tmp_path) -> None:
    _, log, _ = episode
    page = write_report(log, tmp_path / "report.html")
    shot = render(page, tmp_path / "report.png", height=2400)
    assert shot.console == []
    assert blank_reason(shot.screenshot) is None


@needs_chromium
def test_the_chromium_check_sees_console_errors_and_blank_pages(tmp_path) -> None:
    """The two checks above can fail: a script error is seen, an empty page is blank."""
    bad = tmp_path / "bad.html"
    bad.write_text("<html><body><p>x</p><script>notDefined();</script></body></html>")
    shot = render(bad, tmp_path / "bad.png", width=400, height=300)
    assert any("notDefined" in m for m in shot.console)
    assert blank_reason(shot.screenshot) is not None


@pytest.mark.slow
@needs_chromium
def test_benchmark_index_in_chromium(episode, tmp_path) -> None:
    run, log, _ = episode

    def replay(method: str, task: Task, *, config: object,
               log_path: Path | None) -> EpisodeRun:
        """The recorded episode again, its log and pictures copied to where asked."""
        assert log_path is not None
        shutil.copyfile(log, log_path)
        shutil.copytree(log.parent / "ep_files", log_path.with_name(f"{log_path.stem}_files"),
                        dirs_exist_ok=True)
        return run

    task = load_task(DATA / "tiny_task.yaml")
    res = run_benchmark(["clue", "nlmaps"], [task], out_dir=tmp_path / "bench", runner=replay,
                        progress=False)
    index = tmp_path / "bench" / "index.html"
    html = index.read_text()
    assert "Table 1: baseline comparison" in html and "Table 2" in html
    assert html.count("<svg") == 3  # success by type, actions, tokens
    links = re.findall(r'href="([^"]+)"', html)
    assert links == ["reports/clue/tiny_acid_barrel.html", "reports/nlmaps/tiny_acid_barrel.html"]
    for link in links:
        assert "corrosive acid" in (index.parent / link).read_text()
    assert len(res.episodes) == 2
    shot = render(index, tmp_path / "index.png")
    assert shot.console == []
    assert blank_reason(shot.screenshot) is None


@needs_chromium
def test_paths_and_grounding_indexes_in_chromium(tmp_path) -> None:
    result = run_paths(PathsConfig(trials=2, min_points=2, max_points=4))
    page = paths_index(result, tmp_path / "paths")
    html = page.read_text()
    assert html.count('src="data:image/png;base64,') == 1
    for m in result["config"]["methods"]:
        assert f"<td>{m}</td>" in html
    shot = render(page, tmp_path / "paths.png", height=1000)
    assert shot.console == [] and blank_reason(shot.screenshot) is None
    # a hand-made grounding result on the tiny scene: the figure marks what was missed
    r = {"scene": "tiny", "recall": 0.8, "purity": 0.9, "missed": ["mug_1"],
         "candidate_points": [{"xy": [1.0, 1.0], "category": "barrel", "pure": True},
                              {"xy": [4.0, 2.0], "category": "mug", "pure": False}]}
    page = grounding_index({"tiny": r}, {"tiny": str(DATA / "tiny.yaml")}, tmp_path / "g")
    html = page.read_text()
    assert html.count('src="data:image/png;base64,') == 1 and "mug_1" in html
    shot = render(page, tmp_path / "grounding.png", height=900)
    assert shot.console == [] and blank_reason(shot.screenshot) is None


def test_report_of_a_log_cut_short_says_so(tmp_path) -> None:
    log = tmp_path / "cut.jsonl"
    step = {"type": "step", "step": 1, "observation": "o", "action": 'query("mug")',
            "rejected": False, "result": "found 1", "hypothesis": {},
            "prompt": [{"role": "system", "content": "You are <CLUE>."},
                       {"role": "user", "content": "## Task\nfind the mug"}],
            "reply": '{"action": "query(mug)"}', "notes": [], "llm_calls": 1,
            "llm_usage": {"prompt_tokens": 120, "completion_tokens": 30, "latency_s": 1.5},
            "vlm_usage": None, "behaviour_s": 0.0, "robot_xy": [0, 0], "wall_s": 0.1}
    log.write_text(json.dumps({"type": "start", "task": "find the mug", "policy": "rule"})
                   + "\n" + json.dumps(step) + "\n" + '{"type": "st')  # torn last line
    html = render_report(log)
    assert "incomplete" in html and "1 steps were recorded" in html and "query(&quot;mug" in html
    # the LLM call, folded: its prompt (escaped) and reply, and what it cost
    assert "<summary>LLM prompt (2 messages)</summary>" in html
    assert "You are &lt;CLUE&gt;." in html and "{&quot;action&quot;: &quot;query(mug)" in html
    assert "LLM 1 call(s), 150 tok" in html and "model 1.5 s" in html
    assert EpisodeLogData.read(log).end is None
    (tmp_path / "empty.jsonl").write_text("")
    with pytest.raises(ValueError, match="not an episode log"):
        render_report(tmp_path / "empty.jsonl")


@pytest.mark.slow
def test_report_command(episode, tmp_path) -> None:
    from clue.app.cli import app

    _, log, _ = episode
    res = CliRunner().invoke(app, ["report", str(log), "--out", str(tmp_path / "pages")])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "pages" / "ep.html").is_file()
    res = CliRunner().invoke(app, ["report", str(tmp_path / "nope.jsonl")])
    flat = " ".join(res.output.replace("│", " ").split())  # the error panel wraps lines
    assert res.exit_code == 2 and "no such episode log" in flat


# --------------------------------------------------------------------------- rerun


@pytest.mark.slow
def test_rerun_recording_reads_back_with_every_entity_and_step(episode) -> None:
    rr = pytest.importorskip("rerun")
    run, _, rrd = episode
    assert rrd is not None and rrd.is_file()
    steps: dict[str, set[int]] = {}
    for chunk in rr.chunk.RrdReader(rrd).stream():
        if "step" in chunk.timeline_names:
            values = chunk.to_record_batch().column("step").to_pylist()
            steps.setdefault(chunk.entity_path.lstrip("/"), set()).update(values)
    n = len(run.result.steps)
    per_step = ["text/action", "text/hypothesis", "world/map/voxels", "world/map/occupancy",
                "occupancy", "world/robot/path", "world/robot/position",
                "world/graph/candidates", "world/graph/weak", "world/graph/viewpoints",
                "world/graph/frontiers", "world/graph/objects", "world/graph/tour"]
    for entity in per_step:
        assert steps.get(entity) == set(range(1, n + 1)), entity
    # camera frames: the look-around before step 1 is step 0; the answer moves nothing
    for entity in ("world/camera", "world/camera/rgb", "world/camera/depth",
                   "world/camera/instance"):
        assert 0 in steps[entity] and steps[entity] <= set(range(0, n + 1)), entity
    assert steps["inspection/image"] == set(_inspects(run)) == steps["text/vlm_reply"]


def test_rerun_loads_only_when_asked(monkeypatch, tmp_path) -> None:
    """Nothing imports rerun until a recording is asked for; without the package the
    request is one clear error naming the extra to install."""
    code = ("import sys, clue.app.cli, clue.app.run, clue.episode, clue.viz.report; "
            "assert 'rerun' not in sys.modules, 'rerun imported'")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
    from clue.viz.viewer import ViewerError, rerun_episode_view

    monkeypatch.delitem(sys.modules, "clue.viz.rerun_view", raising=False)
    monkeypatch.setitem(sys.modules, "rerun", None)  # as if not installed
    with pytest.raises(ViewerError, match=r"pip install 'clue\[rerun\]'"):
        rerun_episode_view(tmp_path / "x.rrd")


def test_spawning_a_viewer_without_a_display_is_a_clear_error(monkeypatch) -> None:
    pytest.importorskip("rerun")
    from clue.viz.rerun_view import RerunRecording
    from clue.viz.viewer import ViewerError

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if not sys.platform.startswith("linux"):
        pytest.skip("the display check is for Linux")
    with pytest.raises(ViewerError, match="needs a display"):
        RerunRecording("episode", None, spawn=True)


@pytest.mark.slow
def test_quiet_turns_the_live_trace_off(episode, monkeypatch, tmp_path) -> None:
    import clue.app.run
    from clue.app.cli import app

    run, _, _ = episode

    def replay(*args: object, on_step=None, **kw: object) -> EpisodeRun:
        for s in run.result.steps:
            if on_step is not None:
                on_step(s)
        return run

    monkeypatch.setattr(clue.app.run, "run_episode", replay)
    args = ["run", "find the acid", "--log", str(tmp_path)]
    loud = CliRunner().invoke(app, args)
    quiet = CliRunner().invoke(app, [*args, "--quiet"])
    assert loud.exit_code == quiet.exit_code == 0, loud.output + quiet.output
    assert "step 1" in loud.output and "step 1" not in quiet.output
    assert "actions" in quiet.output  # the summary is still printed


@pytest.mark.slow
def test_query_recording_has_candidates_viewpoints_tour_and_relevancy(tmp_path) -> None:
    """What ``clue map query --rerun`` writes, on a map of one look around the tiny room."""
    rr = pytest.importorskip("rerun")
    from clue.config import ClueConfig
    from clue.config.build import make_map
    from clue.grounding import ground
    from clue.robot.sim import SimRobot
    from clue.viz.rerun_view import RerunRecording
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(DATA / "tiny.yaml")) as world:
        robot = SimRobot(world)
        lmap = make_map(world, ClueConfig())
        lmap.add_outcome(robot.look_around())
        g = ground(lmap, "barrel", robot.pose().xy)
    assert g.candidates and g.query is not None
    rec = RerunRecording("query", tmp_path / "q.rrd")
    rec.log_map(lmap, g.query.confidence)
    rec.log_grounding(g)
    rec.close()
    got: dict[str, dict[str, list]] = {}
    for chunk in rr.chunk.RrdReader(tmp_path / "q.rrd").stream():
        batch = chunk.to_record_batch()
        got[chunk.entity_path.lstrip("/")] = {n.split(":")[-1]: batch.column(n)[0].as_py()
                                              for n in batch.schema.names if ":" in n}
    labels = got["world/graph/candidates"]["labels"]
    assert labels == [f"{c.name} {c.confidence:.2f}" for c in g.candidates]
    n_vp = sum(c.viewpoint_xy is not None for c in [*g.candidates, *g.weak])
    assert len(got["world/graph/viewpoints"]["positions"]) == n_vp
    assert len(got["world/graph/tour"]["strips"][0]) == len(g.tour_order) + 1  # from the robot
    colors = np.array(got["world/map/voxels"]["colors"], np.uint32)
    assert len(colors) == len(lmap.voxels) and len(np.unique(colors)) > 10  # a colour ramp
    # the candidates' voxels are the most relevant: brighter (viridis yellow) than the rest
    best = g.candidates[0].rows
    green = (colors >> 16) & 255
    assert green[best].mean() > green.mean() + 40
