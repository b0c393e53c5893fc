"""Sweeps: the results store written as episodes end, resume after a kill, merges, model
sweeps recorded and replayed per episode, and the Ray engine against the pool."""

from __future__ import annotations

import csv
import json
import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest
from typer.testing import CliRunner, Result

from clue.bench.harness import run_benchmark
from clue.bench.records import BenchResults
from clue.bench.store import (
    STORE_FILE,
    Store,
    StoreError,
    config_hash,
    key_of,
    read_store,
)
from clue.bench.sweep import Model, Part
from clue.bench.tasks import Task, load_tasks
from clue.config import ClueConfig, from_dict
from llm_server import FakeChatServer
from test_bench import TASK_IDS, _fake_run

if TYPE_CHECKING:
    from clue.app.run import EpisodeRun

TESTS = Path(__file__).parent
TINY = TESTS / "data" / "tiny_task.yaml"
TABLES = ("table1.md", "table2.md", "table1.csv", "table2.csv")
# What an episode's row says happened (not where or how fast it ran).
OUTCOME = ("success", "reason", "answered", "end_reason", "actions", "time_s", "llm_calls",
           "llm_tokens", "llm_prompt_tokens", "llm_completion_tokens", "vlm_calls",
           "vlm_tokens", "vlm_prompt_tokens", "vlm_completion_tokens", "budget", "llm", "vlm",
           "config_hash")


def pid_runner(method: str, task: Task, *, config: ClueConfig,
               log_path: Path | None) -> EpisodeRun:
    """A fake episode of a fifth of a second whose log says which process ran it (top
    level: worker processes import it). Fails on the nlmaps episodes."""
    time.sleep(0.2)
    if log_path is not None:
        log_path.write_text(json.dumps({"type": "start", "pid": os.getpid(),
                                        "seed": config.seed}) + "\n", encoding="utf-8")
    return _fake_run(method != "nlmaps")


def dying_runner(method: str, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun:
    """Kills its worker process on one task, every time (as a segfault would)."""
    if task.id == "lab_field_cart":
        os._exit(1)
    return pid_runner(method, task, config=config, log_path=log_path)


def _outcomes(rows: list[Any]) -> dict[tuple[Any, ...], tuple[Any, ...]]:
    return {key_of(r): tuple(getattr(r, f) for f in OUTCOME) for r in rows}


def _same_tables(a: Path, b: Path) -> None:
    for name in TABLES:
        assert (a / name).read_text() == (b / name).read_text(), name


def _steps(log: Path) -> list[tuple[Any, ...]]:
    return [(r.get("observation"), r.get("action"), r.get("result"))
            for r in map(json.loads, log.read_text().splitlines()) if r["type"] == "step"]


# --------------------------------------------------------------------------- the store


def test_the_config_hash_covers_what_changes_an_episode() -> None:
    base = config_hash(ClueConfig())
    # what the key holds apart, and how the episodes are spread, leave it alone
    assert config_hash(from_dict({"seed": 3, "episode": {"budget": 7},
                                  "llm": {"spec": "openai:x"}, "vlm": {"spec": "openai:y"},
                                  "bench": {"workers": 3, "seeds": 5, "engine": "ray"}})) == base
    assert config_hash(from_dict({"map": {"voxel_size": 0.05}})) != base
    assert config_hash(from_dict({"llm": {"temperature": 0.5}})) != base


def test_a_cut_last_line_is_dropped_and_a_bad_middle_line_is_an_error(tmp_path: Path) -> None:
    rows = run_benchmark(["clue", "nlmaps"], load_tasks(TASK_IDS[:2]), runner=pid_runner,
                         out_dir=tmp_path, progress=False).episodes
    path = tmp_path / STORE_FILE
    whole = path.read_bytes()
    path.write_bytes(whole + whole.splitlines(keepends=True)[0][:40])  # a kill mid-write
    assert read_store(tmp_path) == rows
    store = Store(tmp_path, resume=True)
    assert store.rows == rows and store.dropped == 40 and path.read_bytes() == whole
    lines = whole.splitlines(keepends=True)
    path.write_bytes(lines[0] + b"{not json\n" + lines[1])
    with pytest.raises(StoreError, match=re.escape(f"{path}:2: not a JSON line")):
        read_store(tmp_path)


def test_rows_of_an_older_store_get_their_setting_from_its_results(tmp_path: Path) -> None:
    tasks = load_tasks(TASK_IDS[:2])
    run_benchmark(["clue"], tasks, runner=pid_runner, out_dir=tmp_path, progress=False)
    path = tmp_path / STORE_FILE
    old = [{k: v for k, v in json.loads(line).items()
            if k not in ("llm", "vlm", "config_hash")} for line in path.read_text().splitlines()]
    path.write_text("".join(json.dumps(r) + "\n" for r in old))
    (tmp_path / "configs.json").unlink()
    assert {r.config_hash for r in read_store(tmp_path)} == {config_hash(ClueConfig())}
    res = run_benchmark(["clue"], tasks, runner=pid_runner, out_dir=tmp_path, progress=False,
                        resume=True)
    assert res.meta["resumed"] == 2 and len(res.episodes) == 2  # reused, not run again


# --------------------------------------------------------------------------- kill, resume


DRIVER = """
import sys
sys.path.insert(0, {tests!r})
from pathlib import Path
from clue.bench.harness import run_benchmark
from clue.bench.tasks import load_tasks
from clue.config import from_dict
from test_sweep import pid_runner
run_benchmark(["clue", "oracle", "nlmaps"], load_tasks({tasks!r}), runner=pid_runner,
              workers=2, out_dir=Path({out!r}), progress=False,
              config=from_dict({{"bench": {{"seeds": 2}}}}))
"""


def _alive(pid: int) -> bool:
    """Running (a zombie no one has reaped yet is not)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (FileNotFoundError, ProcessLookupError):
        return False


def test_a_killed_sweep_resumes_with_every_episode_once(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    tasks = load_tasks(TASK_IDS)
    config = from_dict({"bench": {"seeds": 2}})
    killed, whole = tmp_path / "killed", tmp_path / "whole"
    code = DRIVER.format(tests=str(TESTS), tasks=TASK_IDS, out=str(killed))
    driver = subprocess.Popen([sys.executable, "-c", code], env={**os.environ},
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    store = killed / STORE_FILE
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and driver.poll() is None:
        if store.is_file() and len(store.read_bytes().splitlines()) >= 6:
            break
        time.sleep(0.05)
    assert driver.poll() is None, driver.stderr.read().decode() if driver.stderr else ""
    driver.send_signal(signal.SIGKILL)  # midway: 24 episodes planned
    driver.wait()
    before = read_store(killed)
    assert 6 <= len(before) < 24
    assert not (killed / "results.json").exists()  # no tables: it never got that far
    logs = {key_of(r): Path(r.log).read_text() for r in before}
    # The pool's workers follow their driver instead of finishing into the folder.
    pids = {json.loads(p.read_text().splitlines()[0])["pid"]
            for p in (killed / "logs").rglob("*.jsonl") if p.read_text()}
    deadline = time.monotonic() + 10
    while any(_alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(p) for p in pids)

    monkeypatch.setattr("clue.app.methods.run_method", pid_runner)
    r = _cli(["tasks-cmd", "--methods", "clue,oracle,nlmaps", "--tasks", ",".join(TASK_IDS),
              "--seeds", "2", "--workers", "2", "--resume", str(killed)])
    assert r.exit_code == 0, r.output
    assert f"{len(before)} episodes were in the store already" in _said(r.stdout)
    lines = (killed / STORE_FILE).read_text().splitlines()
    res = read_store(killed)
    keys = [key_of(r) for r in res]
    assert len(lines) == 24 and len(set(keys)) == 24  # every episode exactly once
    for r in before:  # what the store held was not run again
        assert Path(r.log).read_text() == logs[key_of(r)]
    full = run_benchmark(["clue", "oracle", "nlmaps"], tasks, runner=pid_runner, workers=2,
                         out_dir=whole, progress=False, config=config)
    _same_tables(killed, whole)
    assert _outcomes(res) == _outcomes(full.episodes)
    done = json.loads((killed / "results.json").read_text())["episodes"]
    assert [(r["method"], r["task_id"], r["seed"]) for r in done] == \
        [(r.method, r.task_id, r.seed) for r in full.episodes]


def _said(text: str) -> str:
    """Output with its line wrapping and error box taken off."""
    return " ".join(text.replace("│", " ").split())


def _cli(args: list[str]) -> Result:
    import typer

    from clue.app import bench_cmd

    app = typer.Typer()
    app.command()(bench_cmd.tasks_cmd)
    app.command()(bench_cmd.merge_cmd)
    return CliRunner().invoke(app, args)


def test_the_command_resumes_only_what_is_missing(tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("clue.app.methods.run_method", pid_runner)
    out = tmp_path / "sweep"
    r = _cli(["tasks-cmd", "--methods", "clue", "--tasks", ",".join(TASK_IDS[:2]),
              "--workers", "1", "--out", str(out)])
    assert r.exit_code == 0, r.output
    r = _cli(["tasks-cmd", "--methods", "clue", "--tasks", ",".join(TASK_IDS[:3]),
              "--workers", "1", "--resume", str(out)])
    assert r.exit_code == 0, r.output
    assert "2 episodes were in the store already" in _said(r.stdout)
    assert len(read_store(out)) == 3
    # another budget is another setting: nothing reused, both kept, each its tables
    r = _cli(["tasks-cmd", "--methods", "clue", "--tasks", TASK_IDS[0], "--budget", "5",
              "--workers", "1", "--resume", str(out), "--json"])
    assert r.exit_code == 0, r.output
    groups = json.loads(r.stdout)["groups"]
    assert [(g["budget"], g["aggregate"]["clue"]["episodes"]) for g in groups] == \
        [(5, 1), (20, 3)]
    assert "Table 1 by setting" in (out / "table1.md").read_text()
    assert len({Path(r.log) for r in read_store(out)}) == 4  # no log overwrote another
    r = _cli(["tasks-cmd", "--resume", str(out), "--out", str(tmp_path / "else")])
    assert r.exit_code == 2 and "--resume" in _said(r.output)
    r = _cli(["tasks-cmd", "--resume", str(tmp_path / "nothing")])
    assert r.exit_code == 2 and "holds no results store" in _said(r.output)
    r = _cli(["tasks-cmd", "--address", "auto", "--out", str(out)])
    assert r.exit_code == 2 and "--engine ray" in _said(r.output)


def test_progress_counts_each_method_over_the_whole_sweep(tmp_path: Path) -> None:
    import io

    from rich.console import Console

    tasks = load_tasks(TASK_IDS)
    run_benchmark(["clue"], tasks[:1], runner=pid_runner, out_dir=tmp_path, progress=False)
    con = Console(file=io.StringIO(), width=160, force_terminal=False)
    run_benchmark(["clue", "nlmaps"], tasks, runner=dying_runner, workers=2, out_dir=tmp_path,
                  console=con, resume=True)
    lines = {ln.split()[0]: " ".join(ln.split()) for ln in con.file.getvalue().splitlines()
             if ln.split() and ln.split()[0] in ("clue", "nlmaps", "all")}
    # lab_field_cart kills its worker twice per method: failed (and no episode beside it,
    # each run again alone); nlmaps never solves
    assert "4/4 0 running · 1 failed · 2 solved · 1 were in the store" in lines["clue"]
    assert "4/4 0 running · 1 failed · 0 solved" in lines["nlmaps"]
    assert "8/8 0 running · 2 failed · 2 solved · 1 were in the store" in lines["all"]


# --------------------------------------------------------------------------- merge


def test_merge_gives_the_tables_of_the_union(tmp_path: Path) -> None:
    tasks = load_tasks(TASK_IDS)
    a, b, whole, merged = (tmp_path / n for n in ("a", "b", "whole", "merged"))
    kw: dict[str, Any] = {"runner": pid_runner, "progress": False}
    run_benchmark(["clue", "nlmaps"], tasks[:3], out_dir=a, **kw)
    run_benchmark(["clue", "nlmaps"], tasks[2:], out_dir=b, **kw)  # task 3 in both
    full = run_benchmark(["clue", "nlmaps"], tasks, out_dir=whole, **kw)
    r = _cli(["merge-cmd", str(a), str(b), "--out", str(merged)])
    assert r.exit_code == 0, r.output
    assert "2 found twice, kept once" in _said(r.stdout)
    _same_tables(merged, whole)
    rows = read_store(merged)
    assert _outcomes(rows) == _outcomes(full.episodes)
    for row in rows:  # the merged folder stands alone: its logs and reports are its own
        assert Path(row.log).is_file() and Path(row.log).is_relative_to(merged)
    assert (merged / "index.html").read_text().count('href="reports/') == 8
    # Stores of two budgets, run apart, share file names: the later ones are renamed.
    c = tmp_path / "c"
    run_benchmark(["clue"], tasks[:1], out_dir=c, config=from_dict({"episode": {"budget": 5}}),
                  **kw)
    r = _cli(["merge-cmd", str(a), str(c), "--out", str(tmp_path / "two")])
    assert r.exit_code == 0, r.output
    two = read_store(tmp_path / "two")
    assert len(two) == 7 and len({row.log for row in two}) == 7
    assert "N=5" in (tmp_path / "two" / "table1.md").read_text()
    r = _cli(["merge-cmd", str(a), "--out", str(a)])
    assert r.exit_code == 2 and "one of the folders merged" in _said(r.output)


# --------------------------------------------------------------------------- model sweeps


def test_the_setting_tags_file_names_when_a_folder_holds_several(tmp_path: Path) -> None:
    models = [Model(Part("openai:model-a")), Model(Part("http://h:1/v1#b"))]
    res = run_benchmark(["clue"], load_tasks(TASK_IDS[:2]), runner=pid_runner,
                        out_dir=tmp_path, progress=False, models=models)
    logs = [Path(r.log).name for r in res.episodes]
    assert len(set(logs)) == 4 and logs[0].startswith("lab_jansport_bag@openai-model-a-")
    assert logs[2].startswith("lab_jansport_bag@h-1-v1-b-")
    doc = json.loads((tmp_path / "results.json").read_text())
    assert [g["llm"] for g in doc["groups"]] == ["openai:model-a", "http://h:1/v1#b"]
    assert "aggregate" not in doc  # no table of two models' episodes pooled
    with (tmp_path / "table1.csv").open() as f:
        assert [(r["llm"], r["method"]) for r in csv.DictReader(f)] == \
            [("openai:model-a", "clue"), ("http://h:1/v1#b", "clue")]


def _script(body: dict[str, Any]) -> str:
    """Two fake models: model-a queries, goes, inspects and answers; model-b queries
    something else and answers at once."""
    from clue.policy.hypothesis import Hypothesis

    found = re.search(r"## Step (\d+) of", body["messages"][-1]["content"])
    assert found is not None
    step = int(found[1])
    if body["model"] == "model-a":
        acts = [{"name": "query", "concept": "barrel"},
                {"name": "goto", "region": "near_barrel_1"},
                {"name": "inspect", "object": "barrel_1", "question": "what does it say?"},
                {"name": "answer", "text": "this one", "objects": ["barrel_1"]}]
    else:
        acts = [{"name": "query", "concept": "tarp"},
                {"name": "answer", "text": "none", "objects": []}]
    return json.dumps({"hypothesis": Hypothesis.empty().model_dump(),
                       "action": acts[min(step, len(acts)) - 1]})


@pytest.fixture
def two_models() -> Iterator[FakeChatServer]:
    with FakeChatServer(models=("model-a", "model-b"), responder=_script) as server:
        yield server


@pytest.mark.slow
def test_a_replayed_model_sweep_gives_the_recorded_tables_offline(
        tmp_path: Path, two_models: FakeChatServer, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    rec, rep = tmp_path / "recorded", tmp_path / "replayed"
    specs = ",".join(f"record:{two_models.url}#{m}" for m in ("model-a", "model-b"))
    common = ["tasks-cmd", "--methods", "clue", "--tasks", str(TINY), "--workers", "1",
              "--budget", "6"]
    r = _cli([*common, "--llm", specs, "--vlm", "record:sim", "--out", str(rec)])
    assert r.exit_code == 0, r.output
    rows = read_store(rec)
    assert [r.llm for r in rows] == [f"{two_models.url}#model-a", f"{two_models.url}#model-b"]
    assert [r.llm_calls for r in rows] == [4, 2] and rows[0].vlm_calls == 1
    for row in rows:  # one recording of each part per episode, beside its log
        for part in ("llm", "vlm"):
            assert Path(row.log).with_name(f"{Path(row.log).stem}.{part}.jsonl").is_file()
    assert "Table 1 by setting" in (rec / "table1.md").read_text()
    asked = len(two_models.requests)
    two_models.stop()  # offline from here

    r = _cli([*common, "--llm", f"replay:{rec}", "--vlm", f"replay:{rec}", "--out", str(rep)])
    assert r.exit_code == 0, r.output
    assert len(two_models.requests) == asked
    _same_tables(rec, rep)
    assert _outcomes(read_store(rep)) == _outcomes(rows)
    for a, b in zip(rows, read_store(rep), strict=True):
        assert _steps(Path(a.log)) == _steps(Path(b.log))
    # a replay needs the same episode recorded
    r = _cli([*common[:4], "lab_field_cart", *common[5:], "--llm", f"replay:{rec}",
              "--out", str(tmp_path / "x")])
    assert r.exit_code == 2 and "holds no recording of clue on lab_field_cart" in _said(r.output)


def test_bench_record_and_replay_forms_are_checked(tmp_path: Path) -> None:
    r = _cli(["tasks-cmd", "--llm", "record:openai:gpt-5.1:run.jsonl", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "without :FILE" in _said(r.output)
    (tmp_path / "one.jsonl").write_text("")
    r = _cli(["tasks-cmd", "--llm", f"replay:{tmp_path / 'one.jsonl'}", "--out",
              str(tmp_path)])
    assert r.exit_code == 2 and "replay:DIR" in _said(r.output)
    r = _cli(["tasks-cmd", "--vlm", f"replay:{tmp_path}", "--out", str(tmp_path / "o")])
    assert r.exit_code == 2 and "no results store" in _said(r.output)


def test_a_cluster_that_does_not_answer_is_one_line_and_touches_nothing(
        tmp_path: Path) -> None:
    pytest.importorskip("ray")
    run_benchmark(["clue"], load_tasks(TASK_IDS[:1]), runner=pid_runner, out_dir=tmp_path,
                  progress=False)
    before = (tmp_path / STORE_FILE).read_bytes()
    r = _cli(["tasks-cmd", "--engine", "ray", "--address", "127.0.0.1:1", "--tasks",
              TASK_IDS[0], "--out", str(tmp_path)])
    assert r.exit_code == 2 and "nothing answers at 127.0.0.1:1" in _said(r.output)
    assert (tmp_path / STORE_FILE).read_bytes() == before


# --------------------------------------------------------------------------- Ray


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    """One local Ray of 2 CPUs for this module's tests (it takes ~5 s to start); its
    workers import this module's runners."""
    ray = pytest.importorskip("ray")
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(TESTS), old) if p)
    try:
        ray.init(address="local", num_cpus=2, include_dashboard=False,
                 logging_level="warning")
        yield
    finally:
        ray.shutdown()
        if old is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = old


@pytest.mark.slow
@pytest.mark.timeout(900)  # four workers' first episodes: 1-3.5 min here, by the load
def test_ray_and_the_pool_give_the_same_episodes_and_tables(tmp_path: Path,
                                                           local_ray: None) -> None:
    """Real episodes on the tiny task, two methods, two seeds: four worker processes
    each way."""
    from clue.app.methods import run_method
    from clue.bench.ray_engine import RayEngine

    tasks = load_tasks([TINY])
    config = from_dict({"bench": {"seeds": 2}})
    kw: dict[str, Any] = {"runner": run_method, "config": config, "progress": False}
    pool = run_benchmark(["clue", "nlmaps"], tasks, workers=2, out_dir=tmp_path / "pool", **kw)
    ray = run_benchmark(["clue", "nlmaps"], tasks, workers=2, out_dir=tmp_path / "ray",
                        engine=RayEngine(num_cpus=2), **kw)
    assert ray.meta["engine"] == "ray" and pool.meta["engine"] == "pool"
    assert all(r.error is None for r in pool.episodes)
    assert _outcomes(ray.episodes) == _outcomes(pool.episodes)
    assert [key_of(r) for r in ray.episodes] == [key_of(r) for r in pool.episodes]
    _same_tables(tmp_path / "pool", tmp_path / "ray")
    for a, b in zip(pool.episodes, ray.episodes, strict=True):
        assert Path(b.log).is_relative_to(tmp_path / "ray")  # its files came back
        assert _steps(Path(a.log)) == _steps(Path(b.log))
        assert sorted(p.name for p in Path(b.log).with_name(f"{Path(b.log).stem}_files")
                      .iterdir()) == sorted(p.name for p in Path(a.log).with_name(
                          f"{Path(a.log).stem}_files").iterdir())
    assert (tmp_path / "ray" / "reports" / "clue" / "tiny_acid_barrel-s1.html").is_file()


def test_a_ray_worker_that_dies_is_retried_once_then_a_failed_row(tmp_path: Path,
                                                                 local_ray: None) -> None:
    from clue.bench.ray_engine import RayEngine

    res = run_benchmark(["clue"], load_tasks(["office_dana_mug", "lab_field_cart"]),
                        runner=dying_runner, out_dir=tmp_path, progress=False,
                        engine=RayEngine())
    ok, dead = res.episodes
    assert ok.success and ok.error is None
    assert not dead.success and dead.error is not None and "died, twice" in dead.error
    assert "died, twice" in (tmp_path / "errors.log").read_text()
    assert len(read_store(tmp_path)) == 2


def test_bench_paths_on_ray_gives_the_figures_of_a_run_here(llm_server: FakeChatServer,
                                                            local_ray: None,
                                                            monkeypatch: pytest.MonkeyPatch
                                                            ) -> None:
    """The trials as Ray tasks, each worker building its LLM client once and calling
    the loopback server: the same ratios, calls and tokens as in this process."""
    from clue.bench.paths import PathsConfig, run_paths
    from clue.bench.ray_engine import RayEngine, ray_trials
    from clue.config.build import make_llm
    from test_paths import listed

    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    llm_server.responder = lambda body: json.dumps({"order": listed(body)[::-1]})
    cfg = from_dict({"llm": {"spec": f"{llm_server.url}#test-model"}})
    paths = PathsConfig(trials=3, min_points=2, max_points=5)
    here = run_paths(paths, make_llm(cfg))
    there = run_paths(paths, make_llm(cfg), trials=ray_trials(RayEngine(), cfg))
    assert len(llm_server.requests) == 2 * 3 * 4 * 3  # both runs: 3 methods, 12 trials
    for result in (here, there):
        result["config"].pop("wall_s")
        for usage in result["llm_usage"].values():
            usage.pop("latency_s")
    assert there == here


def test_results_keep_the_old_fields(tmp_path: Path) -> None:
    """A single-setting run writes what it wrote before, plus the setting's fields."""
    res: BenchResults = run_benchmark(["clue"], load_tasks(TASK_IDS[:1]), runner=pid_runner,
                                      out_dir=tmp_path, progress=False)
    doc = json.loads((tmp_path / "results.json").read_text())
    assert set(doc) == {"meta", "episodes", "aggregate", "table2", "groups"}
    assert doc["episodes"][0]["config_hash"] == config_hash(ClueConfig())
    assert replace(res.episodes[0], log="x") == replace(read_store(tmp_path)[0], log="x")
