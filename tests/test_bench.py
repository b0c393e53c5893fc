"""The benchmark harness and the tables: exact numbers on hand-made rows, Wilson
intervals, seeds and budgets reaching the episodes, failures recorded without stopping
the run, the files written, and one real episode end to end."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
from typer.testing import CliRunner, Result

from clue.app import bench_cmd
from clue.bench.harness import run_benchmark
from clue.bench.records import BenchResults, EpisodeRecord
from clue.bench.tables import (
    ESTIMATE_NOTE,
    NONE_MARK,
    TABLE1_COLUMNS,
    aggregate,
    markdown_table,
    table2_aggregate,
    table_cells,
    wilson_interval,
)
from clue.bench.tasks import Grade, Task, load_tasks
from clue.config import BenchConfig, ClueConfig, from_dict

if TYPE_CHECKING:
    # Not imported at run time: they pull in torch, and spawned workers import this
    # module to unpickle the fake runner.
    from clue.app.run import EpisodeRun


def rec(method: str, task_id: str, type_: str, success: bool, *, env: str = "lab",
        actions: int | None = 4, time_s: float | None = 10.0, llm_calls: int | None = 2,
        llm_tokens: int | None = 1000, vlm_calls: int | None = 1, vlm_tokens: int | None = 500,
        llm_est: bool = False, vlm_est: bool = False, error: str | None = None,
        seed: int = 0) -> EpisodeRecord:
    # Prompt tokens are 3/4 of each total, completions the rest.
    return EpisodeRecord(
        method=method, task_id=task_id, seed=seed, type=type_, env=env, success=success,
        reason="ok" if success else "wrong object", answered=success, end_reason="answered",
        actions=actions, time_s=time_s, llm_calls=llm_calls, llm_tokens=llm_tokens,
        llm_tokens_estimated=llm_est, vlm_calls=vlm_calls, vlm_tokens=vlm_tokens,
        vlm_tokens_estimated=vlm_est, error=error, wall_s=1.0, log="x.jsonl",
        llm_prompt_tokens=None if llm_tokens is None else llm_tokens * 3 // 4,
        llm_completion_tokens=None if llm_tokens is None else llm_tokens // 4,
        vlm_prompt_tokens=None if vlm_tokens is None else vlm_tokens * 3 // 4,
        vlm_completion_tokens=None if vlm_tokens is None else vlm_tokens // 4)


def sample_rows() -> list[EpisodeRecord]:
    return [
        rec("clue", "a", "disambiguation", True, actions=2, llm_tokens=1000),
        rec("clue", "b", "disambiguation", False, actions=4, llm_tokens=2000),
        rec("clue", "c", "functional", True, actions=6, llm_tokens=3000, env="office"),
        # raised before measuring anything: a failure, but not a zero in the means
        rec("oracle", "a", "disambiguation", False, actions=None, time_s=None,
            llm_calls=None, llm_tokens=None, vlm_calls=None, vlm_tokens=None,
            error="RuntimeError: boom"),
        rec("oracle", "d", "occlusion", True, actions=3, llm_est=True),
    ]


# --------------------------------------------------------------------------- tables


def test_aggregate_numbers_are_exact() -> None:
    agg = aggregate(sample_rows(), ["clue", "oracle"])
    c = agg["clue"]
    assert c["success"] == {"dis": 0.5, "func": 1.0, "occl": None, "all": pytest.approx(2 / 3)}
    assert c["actions"]["mean"] == pytest.approx(4.0)
    assert c["actions"]["std"] == pytest.approx(math.sqrt(8 / 3))  # population std
    assert c["llm_tokens_k"] == {"mean": pytest.approx(2.0), "std": pytest.approx(math.sqrt(2 / 3))}
    assert c["llm_prompt_tokens_k"]["mean"] == pytest.approx(1.5)
    assert c["llm_completion_tokens_k"]["mean"] == pytest.approx(0.5)
    assert c["vlm_prompt_tokens_k"]["mean"] == pytest.approx(0.375)
    assert c["episodes"] == 3 and c["seeds"] == 1 and c["tokens_estimated"] is False
    assert c["success_n"] == {"dis": [1, 2], "func": [1, 1], "occl": [0, 0], "all": [2, 3]}
    assert c["success_ci95"]["occl"] is None
    assert c["success_ci95"]["all"] == pytest.approx(list(wilson_interval(2, 3)))
    assert c["success_ci95"]["func"] == pytest.approx([0.2065493, 1.0])
    o = agg["oracle"]
    assert o["success"] == {"dis": 0.0, "func": None, "occl": 1.0, "all": 0.5}
    assert o["actions"] == {"mean": 3.0, "std": 0.0}  # the crashed episode is left out
    assert o["episodes"] == 2 and o["tokens_estimated"] is True


def test_json_shape() -> None:
    agg = aggregate(sample_rows(), ["clue", "oracle", "nlmaps"])
    assert list(agg) == ["clue", "oracle", "nlmaps"]
    metrics = ("actions", "time_s", "llm_calls", "llm_tokens_k", "llm_prompt_tokens_k",
               "llm_completion_tokens_k", "vlm_calls", "vlm_tokens_k", "vlm_prompt_tokens_k",
               "vlm_completion_tokens_k")
    for entry in agg.values():
        assert set(entry) == {"success", "success_ci95", "success_n", *metrics, "episodes",
                              "seeds", "tokens_estimated"}
        assert set(entry["success"]) == set(entry["success_ci95"]) == \
            set(entry["success_n"]) == {"dis", "func", "occl", "all"}
        for key in metrics:
            assert set(entry[key]) == {"mean", "std"}
    assert agg["nlmaps"]["episodes"] == 0  # asked for but never ran: all null
    assert agg["nlmaps"]["success"]["all"] is None
    assert agg["nlmaps"]["success_ci95"]["all"] is None
    assert agg["nlmaps"]["success_n"]["all"] == [0, 0]
    assert agg["nlmaps"]["actions"] == {"mean": None, "std": None}
    json.dumps(agg, allow_nan=False)


def test_table1_cells_and_markdown() -> None:
    rows = sample_rows()
    agg = aggregate(rows, ["clue", "oracle"])
    clue, oracle = table_cells(agg, TABLE1_COLUMNS, rows)
    assert clue == ["CLUE", "50.0% [9–91]", "100.0% [21–100]", NONE_MARK, "66.7% [21–94]",
                    "4.0 ± 1.6", "10.0 ± 0.0", "2.0 ± 0.0", "2.0 ± 0.8", "1.5 / 0.5",
                    "1.0 ± 0.0", "0.5 ± 0.0", "0.4 / 0.1"]
    assert oracle[0] == "Oracle"
    assert oracle[1:5] == ["0.0% [0–79]", NONE_MARK, "100.0% [21–100]", "50.0% [9–91]"]
    # only the LLM's counts were estimated: its total and its split get the mark
    assert oracle[8:10] == ["1.0 ± 0.0†", "0.8 / 0.2†"] and oracle[11:] == ["0.5 ± 0.0",
                                                                           "0.4 / 0.1"]
    md = markdown_table(agg, TABLE1_COLUMNS, "caption", rows)
    lines = md.splitlines()
    assert lines[0] == ("| Method | Success Dis. | Success Func. | Success Occl. | "
                        "Success All | Actions | Time (s) | LLM Calls | LLM Tok. (k) | "
                        "LLM Prompt / Compl. (k) | VLM Calls | VLM Tok. (k) | "
                        "VLM Prompt / Compl. (k) |")
    assert lines[2] == "| " + " | ".join(clue) + " |"
    assert ESTIMATE_NOTE in md and "o200k_base" in md
    no_est = aggregate(rows[:3], ["clue"])
    assert ESTIMATE_NOTE not in markdown_table(no_est, TABLE1_COLUMNS, "c", rows[:3])


def test_table2_is_clue_and_daaam_on_lab_tasks() -> None:
    rows = [*sample_rows(), rec("daaam", "a", "disambiguation", True, llm_calls=5),
            rec("daaam", "c", "functional", True, env="office")]
    agg = table2_aggregate(rows, ["clue", "oracle", "daaam"])
    assert list(agg) == ["clue", "daaam"]
    assert agg["clue"]["episodes"] == 2 and agg["clue"]["success"]["func"] is None
    assert agg["daaam"]["episodes"] == 1 and agg["daaam"]["llm_calls"]["mean"] == 5.0


def test_wilson_interval_known_values() -> None:
    # Reference values of the Wilson score interval at z = 1.96 (e.g. R's
    # binom::binom.confint(method = "wilson")).
    assert wilson_interval(0, 10) == (0.0, pytest.approx(0.27753, abs=1e-5))
    assert wilson_interval(5, 10) == pytest.approx((0.23659, 0.76341), abs=1e-5)
    assert wilson_interval(10, 10) == (pytest.approx(0.72247, abs=1e-5), 1.0)
    assert wilson_interval(3, 20) == pytest.approx((0.05237, 0.36042), abs=1e-5)
    assert wilson_interval(1, 1) == (pytest.approx(0.20655, abs=1e-5), 1.0)
    lo, hi = wilson_interval(7, 9)  # the point estimate lies inside, pulled toward 1/2
    assert lo < 7 / 9 < hi and (lo + hi) / 2 < 7 / 9
    with pytest.raises(ValueError):
        wilson_interval(0, 0)
    with pytest.raises(ValueError):
        wilson_interval(4, 3)


@pytest.mark.parametrize("width", [80, 200])
def test_a_narrow_terminal_gets_the_main_columns_uncut(tmp_path: Path, width: int) -> None:
    """At 80 columns the tables keep the success and action columns whole (no "0.…")
    and say where the rest are; a wide terminal shows them all."""
    import io

    from rich.console import Console

    from clue.bench.tables import print_tables

    res = BenchResults(episodes=sample_rows(), methods=["clue", "oracle"],
                       task_ids=["a", "b", "c", "d"], llm="rule", vlm="sim", workers=1,
                       wall_s=1.0, out_dir=tmp_path, meta={"budget": 7, "seeds": 1})
    buf = io.StringIO()
    print_tables(res, Console(file=buf, width=width, color_system=None))
    text = " ".join(buf.getvalue().split())  # the caption wraps at the width
    assert "…" not in text and "Actions" in text
    assert ("Time" in text) == (width == 200)
    assert ("more columns in the files" in text) == (width == 80)


def test_table_csv_has_intervals_and_token_split(tmp_path: Path) -> None:
    from clue.bench.tables import write_outputs

    rows = [replace(r, budget=7) for r in sample_rows()]  # the captions say the rows' N
    res = BenchResults(episodes=rows, methods=["clue", "oracle"], task_ids=["a", "b", "c", "d"],
                       llm="rule", vlm="sim", workers=1, wall_s=1.0, out_dir=tmp_path,
                       meta={"budget": 7, "seeds": 1})
    write_outputs(res, tmp_path)
    with (tmp_path / "table1.csv").open() as f:
        t1 = list(csv.DictReader(f))
    assert {"seeds", "success_all", "success_all_ci95_lo", "success_all_ci95_hi",
            "llm_tokens_k_mean", "llm_prompt_tokens_k_mean", "llm_completion_tokens_k_mean",
            "vlm_prompt_tokens_k_std", "vlm_completion_tokens_k_mean"} <= set(t1[0])
    assert float(t1[0]["success_all_ci95_lo"]) == pytest.approx(wilson_interval(2, 3)[0])
    assert t1[0]["success_occl_ci95_lo"] == ""  # no occlusion episodes: empty, not 0
    assert float(t1[0]["llm_prompt_tokens_k_mean"]) == pytest.approx(1.5)
    with (tmp_path / "table2.csv").open() as f:
        assert "llm_completion_tokens_k_mean" in next(csv.DictReader(f))
    with (tmp_path / "episodes.csv").open() as f:
        ep = next(csv.DictReader(f))
    assert ep["seed"] == "0" and ep["llm_prompt_tokens"] == "750"
    md = (tmp_path / "table1.md").read_text()
    assert "Prompt / Compl." in md and "Wilson" in md and "budget N = 7" in md
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["aggregate"]["clue"]["success_ci95"]["dis"] == pytest.approx(
        list(wilson_interval(1, 2)))


# --------------------------------------------------------------------------- harness


@dataclass
class FakeResult:
    """The part of :class:`clue.episode.EpisodeResult` that the harness reads."""

    answered: bool
    end_reason: str
    actions: int = 3
    time_s: float = 12.5
    llm_calls: int = 3
    llm_tokens: int = 2400
    llm_tokens_estimated: bool = True
    vlm_calls: int = 1
    vlm_tokens: int = 300
    vlm_tokens_estimated: bool = False
    error: str | None = None
    llm_prompt_tokens: int = 2000
    llm_completion_tokens: int = 400
    vlm_prompt_tokens: int = 250
    vlm_completion_tokens: int = 50


@dataclass
class FakeRun:
    result: FakeResult
    grade: Grade | None


def _fake_run(success: bool, *, answered: bool = True,
              end_reason: str = "answered") -> EpisodeRun:
    reason = "the answer refers to it" if success else "the episode ended without an answer"
    return FakeRun(FakeResult(answered, end_reason), Grade(success, reason, []))  # type: ignore[return-value]


def _start_line(budget: int, seed: int) -> str:
    return json.dumps({"type": "start", "budget": budget, "seed": seed}) + "\n"


def fake_runner(method: str, task: Task, *, config: ClueConfig,
                log_path: Path | None) -> EpisodeRun:
    """Top level, so spawned workers can unpickle it. Raises on one pair; runs out of
    budget on another. Its log says which budget and seed reached it."""
    if log_path is not None:
        log_path.write_text(_start_line(config.episode.budget, config.seed), encoding="utf-8")
    if (method, task.type) == ("oracle", "occlusion"):
        raise RuntimeError(f"simulated crash on {task.id}")
    if method == "nlmaps":
        return _fake_run(False, answered=False, end_reason="budget exhausted")
    return _fake_run(True)


def shim_runner(method: str, task: Task, *, config: ClueConfig,
                log_path: Path | None) -> EpisodeRun:
    """CLUE's own episode for every method."""
    from clue.app.run import run_episode

    return run_episode(task.instruction, task.env, config=config, task=task,
                       log_path=log_path)


TASK_IDS = ["lab_jansport_bag", "lab_field_cart", "lab_hazardous_barrel", "office_dana_mug"]


def _check_run(res: BenchResults, out: Path) -> None:
    assert len(res.episodes) == 12
    assert [(r.method, r.task_id) for r in res.episodes] == \
        [(m, t) for m in ("clue", "oracle", "nlmaps") for t in TASK_IDS]
    crashed = [r for r in res.episodes if r.error]
    assert [(r.method, r.task_id) for r in crashed] == [("oracle", "lab_hazardous_barrel")]
    c = crashed[0]
    assert not c.success and c.actions is None and c.end_reason == "error"
    assert c.error == "RuntimeError: simulated crash on lab_hazardous_barrel"
    assert "Traceback" in (out / "errors.log").read_text() and "fake_runner" in \
        (out / "errors.log").read_text()
    budget = [r for r in res.episodes if r.method == "nlmaps"]
    assert all(not r.success and r.end_reason == "budget exhausted" for r in budget)
    assert all(r.reason == "the episode ended without an answer" for r in budget)
    for r in res.episodes:
        assert r.seed == 0 and r.budget == 20  # the defaults: one seed, the paper's N
        assert Path(r.log) == out / "logs" / r.method / f"{r.task_id}.jsonl"
        assert Path(r.log).read_text() == _start_line(20, 0)
    agg = aggregate(res.episodes, res.methods)
    assert agg["clue"]["success"] == {"dis": 1.0, "func": 1.0, "occl": 1.0, "all": 1.0}
    assert agg["oracle"]["success"]["occl"] == 0.0 and agg["oracle"]["episodes"] == 4
    assert agg["oracle"]["actions"] == {"mean": 3.0, "std": 0.0}
    assert agg["clue"]["time_s"]["mean"] == pytest.approx(12.5)
    assert agg["clue"]["llm_tokens_k"]["mean"] == pytest.approx(2.4)
    assert agg["clue"]["llm_prompt_tokens_k"]["mean"] == pytest.approx(2.0)
    assert agg["clue"]["vlm_completion_tokens_k"]["mean"] == pytest.approx(0.05)
    assert agg["oracle"]["llm_prompt_tokens_k"]["mean"] == pytest.approx(2.0)  # crash left out
    assert agg["clue"]["success_ci95"]["all"] == pytest.approx(list(wilson_interval(4, 4)))
    assert agg["clue"]["tokens_estimated"] is True
    with (out / "episodes.csv").open() as f:
        ep = list(csv.DictReader(f))
    assert len(ep) == 12 and ep[0]["method"] == "clue" and ep[0]["success"] == "True"
    assert {"task_id", "type", "env", "reason", "llm_tokens_estimated", "wall_s"} <= set(ep[0])
    with (out / "table1.csv").open() as f:
        t1 = list(csv.DictReader(f))
    assert [r["method"] for r in t1] == ["clue", "oracle", "nlmaps"]
    assert float(t1[1]["success_occl"]) == 0.0 and t1[0]["actions_mean"] == "3.0"
    with (out / "table2.csv").open() as f:
        assert [r["method"] for r in csv.DictReader(f)] == ["clue"]
    doc = json.loads((out / "results.json").read_text())
    assert doc["aggregate"] == json.loads(json.dumps(agg))
    assert len(doc["episodes"]) == 12 and doc["table2"]["clue"]["episodes"] == 3
    assert "†" in (out / "table1.md").read_text()
    assert len((out / "episodes.jsonl").read_text().splitlines()) == 12


def test_failures_are_recorded_and_the_run_goes_on(tmp_path: Path) -> None:
    tasks = load_tasks(TASK_IDS)
    res = run_benchmark(["clue", "oracle", "nlmaps"], tasks, workers=1, out_dir=tmp_path,
                        runner=fake_runner, progress=False)
    _check_run(res, tmp_path)


def test_worker_pool_records_failures_too(tmp_path: Path) -> None:
    tasks = load_tasks(TASK_IDS)
    res = run_benchmark(["clue", "oracle", "nlmaps"], tasks, workers=2, out_dir=tmp_path,
                        runner=fake_runner, progress=False)
    _check_run(res, tmp_path)


def dying_runner(method: str, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun:
    """Kills its worker process (as a segfault in native code would) on one task."""
    if task.id == "lab_field_cart":
        import os
        import time

        time.sleep(0.5)  # let the other episode finish first
        os._exit(1)
    return fake_runner(method, task, config=config, log_path=log_path)


def test_a_dead_worker_is_a_failed_episode(tmp_path: Path) -> None:
    tasks = load_tasks(["office_dana_mug", "lab_field_cart"])
    res = run_benchmark(["clue"], tasks, workers=2, out_dir=tmp_path, runner=dying_runner,
                        progress=False)
    assert [r.task_id for r in res.episodes] == ["office_dana_mug", "lab_field_cart"]
    dead = res.episodes[1]
    assert not dead.success and dead.error is not None and "BrokenProcessPool" in dead.error
    assert "BrokenProcessPool" in (tmp_path / "errors.log").read_text()


def test_rerun_replaces_old_logs(tmp_path: Path) -> None:
    tasks = load_tasks(["office_dana_mug"])
    for _ in range(2):
        run_benchmark(["clue"], tasks, workers=1, out_dir=tmp_path, runner=fake_runner,
                      progress=False)
    log = tmp_path / "logs" / "clue" / "office_dana_mug.jsonl"
    assert log.read_text() == _start_line(20, 0)


@pytest.mark.parametrize("workers", [1, 2])
def test_seeds_give_k_rows_per_pair_with_their_own_logs(tmp_path: Path, workers: int) -> None:
    tasks = load_tasks(["office_dana_mug", "lab_field_cart"])
    res = run_benchmark(["clue", "nlmaps"], tasks, workers=workers, out_dir=tmp_path,
                        runner=fake_runner, progress=False,
                        config=from_dict({"episode": {"budget": 7}, "bench": {"seeds": 3}}))
    keys = [(r.method, r.task_id, r.seed) for r in res.episodes]
    assert keys == [(m, t.id, k) for m in ("clue", "nlmaps") for t in tasks for k in range(3)]
    logs = [Path(r.log) for r in res.episodes]
    assert len(set(logs)) == 12
    assert logs[:3] == [tmp_path / "logs" / "clue" / name for name in
                        ("office_dana_mug.jsonl", "office_dana_mug-s1.jsonl",
                         "office_dana_mug-s2.jsonl")]
    for r in res.episodes:  # each episode got its own seed and the budget asked for
        assert Path(r.log).read_text() == _start_line(7, r.seed) and r.budget == 7
    agg = aggregate(res.episodes, res.methods)
    assert agg["clue"]["episodes"] == 6 and agg["clue"]["seeds"] == 3
    assert agg["clue"]["success_n"]["all"] == [6, 6]
    assert agg["nlmaps"]["success_ci95"]["all"] == pytest.approx(list(wilson_interval(0, 6)))
    assert len((tmp_path / "episodes.jsonl").read_text().splitlines()) == 12
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["meta"]["budget"] == 7 and doc["meta"]["seeds"] == 3
    assert doc["meta"]["config"]["episode"]["budget"] == 7  # the whole config, for the record
    assert "(3 seeds per task)" in (tmp_path / "table1.md").read_text()


def test_budget_and_seeds_must_be_positive(tmp_path: Path) -> None:
    tasks = load_tasks(["office_dana_mug"])
    with pytest.raises(ValueError, match="at least 1"):
        run_benchmark(["clue"], tasks, out_dir=tmp_path, runner=fake_runner, progress=False,
                      config=ClueConfig(bench=BenchConfig(seeds=0)))


# --------------------------------------------------------------------------- starts


def test_jittered_start_is_standable_and_deterministic() -> None:
    from clue.world.scene import ROBOT_RADIUS
    from clue.world.sim import SimWorld
    from clue.world.starts import (
        MAX_SHIFT_M,
        MAX_TURN_DEG,
        episode_start,
        scene_start,
        standable,
    )

    task = load_tasks(["office_dana_mug"])[0]
    with SimWorld(task.scene()) as world:
        base = scene_start(world.scene)
        assert episode_start(world, 0) == base  # seed 0: the task's own start
        grid = world.occupancy()
        blocked = grid.inflated(ROBOT_RADIUS)
        poses = [episode_start(world, k) for k in range(1, 9)]
        assert poses == [episode_start(world, k) for k in range(1, 9)]  # same seed, same pose
        assert len({(p.x, p.y, p.yaw) for p in poses}) == len(poses)  # seeds differ
        for p in poses:
            assert standable(grid, blocked, (p.x, p.y))
            assert math.dist((p.x, p.y), (base.x, base.y)) <= MAX_SHIFT_M + 1e-9
            turn = math.atan2(math.sin(p.yaw - base.yaw), math.cos(p.yaw - base.yaw))
            assert abs(math.degrees(turn)) <= MAX_TURN_DEG + 1e-9
        assert any(math.dist((p.x, p.y), (base.x, base.y)) > 0.05 for p in poses)


def test_jitter_falls_back_to_the_start_where_nothing_is_standable() -> None:
    import numpy as np

    from clue.planning.grid import OCCUPIED, Grid2D
    from clue.world.starts import jittered_start, scene_start

    scene = load_tasks(["office_dana_mug"])[0].scene()
    base = scene_start(scene)
    walled = Grid2D(np.full((100, 100), OCCUPIED, dtype=np.int8), (base.x - 5, base.y - 5), 0.1)
    assert jittered_start(scene, walled, 3) == base


# --------------------------------------------------------------------------- command


def _cli(args: list[str]) -> Result:
    import typer

    app = typer.Typer()
    app.command()(bench_cmd.tasks_cmd)
    app.command("other")(lambda: None)  # two commands, so Typer keeps the sub-command name
    return CliRunner().invoke(app, ["tasks-cmd", *args])


def test_command_rejects_unknown_names(tmp_path: Path) -> None:
    r = _cli(["--methods", "clue,nlmap", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "unknown method 'nlmap'" in r.output
    r = _cli(["--tasks", "lab_jansport_bagg", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "lab_jansport_bag" in r.output
    assert "did you mean" in r.output


def test_command_json_prints_only_the_aggregate(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("clue.app.methods.run_method", fake_runner)
    r = _cli(["--methods", "clue,nlmaps", "--tasks", "lab_field_cart,office_dana_mug",
              "--workers", "1", "--out", str(tmp_path), "--json"])
    assert r.exit_code == 0, r.output
    agg = json.loads(r.stdout)
    assert list(agg) == ["clue", "nlmaps"]
    assert agg["clue"]["success"] == {"dis": 1.0, "func": 1.0, "occl": None, "all": 1.0}
    assert agg["nlmaps"]["success"]["all"] == 0.0
    assert (tmp_path / "table1.md").exists() and (tmp_path / "results.json").exists()


def test_command_sets_budget_and_seeds(tmp_path: Path,
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("clue.app.methods.run_method", fake_runner)
    r = _cli(["--methods", "clue", "--tasks", "lab_field_cart", "--workers", "1",
              "--budget", "5", "--seeds", "2", "--out", str(tmp_path), "--json"])
    assert r.exit_code == 0, r.output
    agg = json.loads(r.stdout)
    assert agg["clue"]["episodes"] == 2 and agg["clue"]["seeds"] == 2
    assert agg["clue"]["success_ci95"]["all"] == pytest.approx(list(wilson_interval(2, 2)))
    for seed, name in ((0, "lab_field_cart.jsonl"), (1, "lab_field_cart-s1.jsonl")):
        assert (tmp_path / "logs" / "clue" / name).read_text() == _start_line(5, seed)
    r = _cli(["--tasks", "lab_field_cart", "--budget", "0", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "--budget" in r.output


def test_command_defaults_are_the_papers() -> None:
    import inspect

    # The options default to "not given": the paper's N = 20 and one seed are the
    # config's defaults, which a file or --set may change.
    params = inspect.signature(bench_cmd.tasks_cmd).parameters
    assert params["budget"].default is None and params["seeds"].default is None
    assert ClueConfig().episode.budget == 20 and ClueConfig().bench.seeds == 1


def test_command_prints_tables(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("clue.app.methods.run_method", fake_runner)
    r = _cli(["--methods", "clue,daaam", "--tasks", "lab_field_cart", "--workers", "1",
              "--out", str(tmp_path)])
    assert r.exit_code == 0, r.output
    out = r.stdout
    assert "Table 1" in out and "Table 2" in out and "DAAAM" in out and "o200k_base" in out


# --------------------------------------------------------------------------- end to end


@pytest.mark.slow
def test_real_episode_end_to_end(tmp_path: Path) -> None:
    """The real episode runner, rule policy, simulated VLM, one built-in task."""
    tasks = load_tasks(["office_dana_mug"])
    res = run_benchmark(["clue"], tasks, workers=1, out_dir=tmp_path, runner=shim_runner,
                        progress=False)
    (r,) = res.episodes
    assert r.error is None, r.error
    assert r.actions is not None and r.actions >= 1 and r.reason
    assert r.time_s is not None and r.time_s > 0
    log = [json.loads(line) for line in Path(r.log).read_text().splitlines()]
    assert log[0]["type"] == "start" and log[-1]["type"] == "grade"
    assert log[-1]["success"] == r.success
    assert (tmp_path / "table1.md").read_text().count("| CLUE |") == 1
