"""The benchmark harness and the tables: exact numbers on hand-made rows, failures
recorded without stopping the run, the files written, and one real episode end to end."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import pytest
from typer.testing import CliRunner, Result

from clue.bench import harness
from clue.bench.harness import BenchResults, EpisodeRecord, run_benchmark
from clue.bench.tables import (
    ESTIMATE_NOTE,
    NONE_MARK,
    TABLE1_COLUMNS,
    aggregate,
    markdown_table,
    table2_aggregate,
    table_cells,
)
from clue.bench.tasks import Grade, Task, load_tasks

if TYPE_CHECKING:
    # Not imported at run time: they pull in torch, and spawned workers import this
    # module to unpickle the fake runner.
    from clue.run import EpisodeRun


def rec(method: str, task_id: str, type_: str, success: bool, *, env: str = "lab",
        actions: int | None = 4, time_s: float | None = 10.0, llm_calls: int | None = 2,
        llm_tokens: int | None = 1000, vlm_calls: int | None = 1, vlm_tokens: int | None = 500,
        llm_est: bool = False, vlm_est: bool = False, error: str | None = None) -> EpisodeRecord:
    return EpisodeRecord(
        method=method, task_id=task_id, type=type_, env=env, success=success,
        reason="ok" if success else "wrong object", answered=success, end_reason="answered",
        actions=actions, time_s=time_s, llm_calls=llm_calls, llm_tokens=llm_tokens,
        llm_tokens_estimated=llm_est, vlm_calls=vlm_calls, vlm_tokens=vlm_tokens,
        vlm_tokens_estimated=vlm_est, error=error, wall_s=1.0, log="x.jsonl")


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
    assert c["episodes"] == 3 and c["tokens_estimated"] is False
    o = agg["oracle"]
    assert o["success"] == {"dis": 0.0, "func": None, "occl": 1.0, "all": 0.5}
    assert o["actions"] == {"mean": 3.0, "std": 0.0}  # the crashed episode is left out
    assert o["episodes"] == 2 and o["tokens_estimated"] is True


def test_json_shape() -> None:
    agg = aggregate(sample_rows(), ["clue", "oracle", "nlmaps"])
    assert list(agg) == ["clue", "oracle", "nlmaps"]
    for entry in agg.values():
        assert set(entry) == {"success", "actions", "time_s", "llm_calls", "llm_tokens_k",
                              "vlm_calls", "vlm_tokens_k", "episodes", "tokens_estimated"}
        assert set(entry["success"]) == {"dis", "func", "occl", "all"}
        for key in ("actions", "time_s", "llm_calls", "llm_tokens_k", "vlm_calls",
                    "vlm_tokens_k"):
            assert set(entry[key]) == {"mean", "std"}
    assert agg["nlmaps"]["episodes"] == 0  # asked for but never ran: all null
    assert agg["nlmaps"]["success"]["all"] is None
    assert agg["nlmaps"]["actions"] == {"mean": None, "std": None}
    json.dumps(agg, allow_nan=False)


def test_table1_cells_and_markdown() -> None:
    rows = sample_rows()
    agg = aggregate(rows, ["clue", "oracle"])
    clue, oracle = table_cells(agg, TABLE1_COLUMNS, rows)
    assert clue == ["CLUE", "50.0%", "100.0%", NONE_MARK, "66.7%", "4.0 ± 1.6", "10.0 ± 0.0",
                    "2.0 ± 0.0", "2.0 ± 0.8", "1.0 ± 0.0", "0.5 ± 0.0"]
    assert oracle[0] == "Oracle" and oracle[1:5] == ["0.0%", NONE_MARK, "100.0%", "50.0%"]
    assert oracle[8] == "1.0 ± 0.0†" and oracle[10] == "0.5 ± 0.0"  # only LLM was estimated
    md = markdown_table(agg, TABLE1_COLUMNS, "caption", rows)
    lines = md.splitlines()
    assert lines[0].startswith("| Method | Success Dis. | Success Func. | Success Occl. | "
                               "Success All | Actions | Time (s) | LLM Calls | LLM Tok. (k)")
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


@dataclass
class FakeRun:
    result: FakeResult
    grade: Grade | None


def _fake_run(success: bool, *, answered: bool = True,
              end_reason: str = "answered") -> EpisodeRun:
    reason = "the answer refers to it" if success else "the episode ended without an answer"
    return FakeRun(FakeResult(answered, end_reason), Grade(success, reason, []))  # type: ignore[return-value]


def fake_runner(method: str, task: Task, *, llm: str, vlm: str,
                log_path: Path | None) -> EpisodeRun:
    """Top level, so spawned workers can unpickle it. Raises on one pair; runs out of
    budget on another."""
    if log_path is not None:
        log_path.write_text('{"type": "start"}\n', encoding="utf-8")
    if (method, task.type) == ("oracle", "occlusion"):
        raise RuntimeError(f"simulated crash on {task.id}")
    if method == "nlmaps":
        return _fake_run(False, answered=False, end_reason="budget exhausted")
    return _fake_run(True)


def shim_runner(method: str, task: Task, *, llm: str, vlm: str,
                log_path: Path | None) -> EpisodeRun:
    """Stand-in for ``clue.baselines.run_method`` until the baselines exist: CLUE's own
    episode for every method."""
    from clue.run import run_episode

    return run_episode(task.instruction, task.env, task=task, llm=llm, vlm=vlm,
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
        assert Path(r.log) == out / "logs" / r.method / f"{r.task_id}.jsonl"
        assert Path(r.log).read_text() == '{"type": "start"}\n'
    agg = res.aggregate()
    assert agg["clue"]["success"] == {"dis": 1.0, "func": 1.0, "occl": 1.0, "all": 1.0}
    assert agg["oracle"]["success"]["occl"] == 0.0 and agg["oracle"]["episodes"] == 4
    assert agg["oracle"]["actions"] == {"mean": 3.0, "std": 0.0}
    assert agg["clue"]["time_s"]["mean"] == pytest.approx(12.5)
    assert agg["clue"]["llm_tokens_k"]["mean"] == pytest.approx(2.4)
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


def dying_runner(method: str, task: Task, *, llm: str, vlm: str,
                 log_path: Path | None) -> EpisodeRun:
    """Kills its worker process (as a segfault in native code would) on one task."""
    if task.id == "lab_field_cart":
        import os
        import time

        time.sleep(0.5)  # let the other episode finish first
        os._exit(1)
    return fake_runner(method, task, llm=llm, vlm=vlm, log_path=log_path)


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
    assert log.read_text() == '{"type": "start"}\n'


# --------------------------------------------------------------------------- command


def _cli(args: list[str]) -> Result:
    import typer

    app = typer.Typer()
    app.command()(harness.tasks_cmd)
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
    monkeypatch.setattr(harness, "_default_runner", fake_runner)
    r = _cli(["--methods", "clue,nlmaps", "--tasks", "lab_field_cart,office_dana_mug",
              "--workers", "1", "--out", str(tmp_path), "--json"])
    assert r.exit_code == 0, r.output
    agg = json.loads(r.stdout)
    assert list(agg) == ["clue", "nlmaps"]
    assert agg["clue"]["success"] == {"dis": 1.0, "func": 1.0, "occl": None, "all": 1.0}
    assert agg["nlmaps"]["success"]["all"] == 0.0
    assert (tmp_path / "table1.md").exists() and (tmp_path / "results.json").exists()


def test_command_prints_tables(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(harness, "_default_runner", fake_runner)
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
