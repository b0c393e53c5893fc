"""The benchmark harness: every (method, task) pair, K seeds each, into one table.

Seed 0 runs the task as written; seed k > 0 reseeds the simulated encoder's noise and
jitters the start pose a little (:mod:`clue.bench.starts`), so repeated episodes of a
task are samples, not replays. Rows and logs are keyed by (method, task, seed).

Episodes run in worker processes when ``workers > 1``. The pool uses the ``spawn``
context because MuJoCo's EGL contexts do not survive a fork: every worker imports clue
afresh and builds its own world per episode. A failed episode (an exception in the
runner, a dead worker) becomes a failed row with its reason, and the run goes on: one
bad task must not throw away hours of LLM calls. Rows are appended to
``episodes.jsonl`` as they finish, so even a killed run leaves what it measured.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import pickle
import time
import traceback
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Protocol

import typer

from clue.baselines import DEFAULT_BUDGET, METHODS, REGISTRY
from clue.bench.tasks import Task, TaskError, builtin_tasks, load_tasks
from clue.config_cli import ConfigFile, SetItems, resolve
from clue.redact import scrub_text

if TYPE_CHECKING:
    from rich.console import Console

    from clue.config import ClueConfig
    from clue.run import EpisodeRun

# The registry in :mod:`clue.baselines` is the one list of methods (and their order).
DEFAULT_METHODS: tuple[str, ...] = METHODS
MAX_POOL_ATTEMPTS = 2  # a pair whose worker died this many times is recorded as failed


class Runner(Protocol):
    """What runs one episode: :func:`clue.baselines.run_method` or a test double.
    ``config`` is the run's, with the episode's ``seed``."""

    def __call__(self, method: str, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun: ...


def _default_runner(method: str, task: Task, *, config: ClueConfig,
                    log_path: Path | None) -> EpisodeRun:
    from clue.baselines import run_method

    return run_method(method, task, config=config, log_path=log_path)


def known_methods() -> tuple[str, ...]:
    """The registry's method names, in table order."""
    return METHODS


@dataclass
class EpisodeRecord:
    """One row of ``episodes.csv``: what one method did on one task."""

    method: str
    task_id: str
    seed: int  # 0: the task as written; k > 0: reseeded encoder, jittered start
    type: str
    env: str
    success: bool
    reason: str  # the grader's reason, or why the episode failed without a grade
    answered: bool
    end_reason: str
    actions: int | None  # None: the episode raised, so nothing was measured
    time_s: float | None
    llm_calls: int | None
    llm_tokens: int | None
    llm_tokens_estimated: bool
    vlm_calls: int | None
    vlm_tokens: int | None
    vlm_tokens_estimated: bool
    error: str | None
    wall_s: float
    log: str
    budget: int = DEFAULT_BUDGET
    # The totals split into what was sent and what came back (None: not measured).
    llm_prompt_tokens: int | None = None
    llm_completion_tokens: int | None = None
    vlm_prompt_tokens: int | None = None
    vlm_completion_tokens: int | None = None


@dataclass
class BenchResults:
    """All rows of a run, with what produced them."""

    episodes: list[EpisodeRecord]
    methods: list[str]
    task_ids: list[str]
    llm: str
    vlm: str
    workers: int
    wall_s: float
    out_dir: Path
    meta: dict[str, Any] = field(default_factory=dict)

    def aggregate(self) -> dict[str, Any]:
        """The Table 1 aggregate (the object ``--json`` prints)."""
        from clue.bench.tables import aggregate

        return aggregate(self.episodes, self.methods)


def log_path_for(out_dir: Path, method: str, task_id: str, seed: int = 0) -> Path:
    """``logs/<method>/<task>.jsonl`` for seed 0, ``<task>-s<k>.jsonl`` for seed k."""
    stem = task_id if seed == 0 else f"{task_id}-s{seed}"
    return out_dir / "logs" / method / f"{stem}.jsonl"


@dataclass(frozen=True)
class Job:
    """One episode to run: a method on a task with a seed."""

    method: str
    task: Task
    seed: int

    @property
    def key(self) -> tuple[str, str, int]:
        return (self.method, self.task.id, self.seed)


def _record_from_run(job: Job, run: EpisodeRun, wall_s: float, log: Path,
                     budget: int) -> EpisodeRecord:
    r, g = run.result, run.grade
    if g is not None:
        success, reason = g.success, g.reason
    else:
        success, reason = False, "not graded (the runner returned no grade)"
    if r.error and not success:
        reason = f"{reason} ({r.error})"
    task = job.task
    return EpisodeRecord(
        method=job.method, task_id=task.id, seed=job.seed, type=task.type, env=task.env,
        success=success, reason=reason, answered=r.answered, end_reason=r.end_reason,
        actions=r.actions, time_s=r.time_s, llm_calls=r.llm_calls, llm_tokens=r.llm_tokens,
        llm_tokens_estimated=r.llm_tokens_estimated, vlm_calls=r.vlm_calls,
        vlm_tokens=r.vlm_tokens, vlm_tokens_estimated=r.vlm_tokens_estimated,
        error=r.error, wall_s=wall_s, log=str(log), budget=budget,
        llm_prompt_tokens=getattr(r, "llm_prompt_tokens", None),
        llm_completion_tokens=getattr(r, "llm_completion_tokens", None),
        vlm_prompt_tokens=getattr(r, "vlm_prompt_tokens", None),
        vlm_completion_tokens=getattr(r, "vlm_completion_tokens", None))


def _failed_record(job: Job, error: str, wall_s: float, log: Path,
                   budget: int) -> EpisodeRecord:
    task = job.task
    return EpisodeRecord(
        method=job.method, task_id=task.id, seed=job.seed, type=task.type, env=task.env,
        success=False, reason=f"error: {error}", answered=False, end_reason="error",
        actions=None, time_s=None, llm_calls=None, llm_tokens=None,
        llm_tokens_estimated=False, vlm_calls=None, vlm_tokens=None,
        vlm_tokens_estimated=False, error=error, wall_s=wall_s, log=str(log), budget=budget)


def run_one(job: Job, config: ClueConfig, out_dir: Path, runner: Runner | None = None
            ) -> tuple[EpisodeRecord, str | None]:
    """One episode of ``config`` with the job's seed, never raising: its row and, if it
    raised, the formatted traceback.

    Top-level (picklable) so the spawn pool can call it; only the small row travels
    back, not the world or the map.
    """
    log = log_path_for(out_dir, job.method, job.task.id, job.seed)
    log.parent.mkdir(parents=True, exist_ok=True)
    log.unlink(missing_ok=True)  # episode logs append; a rerun must not mix two episodes
    budget = config.episode.budget
    t0 = time.perf_counter()
    try:
        run = (runner or _default_runner)(job.method, job.task,
                                          config=replace(config, seed=job.seed), log_path=log)
    except Exception as e:
        msg = f"{type(e).__name__}: {e}".strip()
        return _failed_record(job, msg, time.perf_counter() - t0, log, budget), \
            traceback.format_exc()
    return _record_from_run(job, run, time.perf_counter() - t0, log, budget), None


class _Sink:
    """Where finished episodes go: the row list, ``episodes.jsonl``, ``errors.log``."""

    def __init__(self, out_dir: Path) -> None:
        out_dir.mkdir(parents=True, exist_ok=True)
        self.rows: dict[tuple[str, str, int], EpisodeRecord] = {}
        self.jsonl = out_dir / "episodes.jsonl"
        self.errors = out_dir / "errors.log"
        self.jsonl.write_text("", encoding="utf-8")
        self.errors.write_text("", encoding="utf-8")

    def add(self, rec: EpisodeRecord, tb: str | None) -> None:
        # The free-text fields carry servers' words (error bodies echo keys): scrubbed
        # here, every table and file built from the rows is clean.
        rec = replace(rec, reason=scrub_text(rec.reason),
                      error=None if rec.error is None else scrub_text(rec.error))
        tb = None if tb is None else scrub_text(tb)
        self.rows[(rec.method, rec.task_id, rec.seed)] = rec
        with self.jsonl.open("a", encoding="utf-8") as f:
            f.write(json.dumps(asdict(rec)) + "\n")
        if tb is not None:
            with self.errors.open("a", encoding="utf-8") as f:
                f.write(f"=== {rec.method} / {rec.task_id} / seed {rec.seed}: "
                        f"{rec.error}\n{tb}\n")


def _jobs(methods: Sequence[str], tasks: Sequence[Task], seeds: int) -> list[Job]:
    return [Job(m, t, k) for m in methods for t in tasks for k in range(seeds)]


def _run_serial(jobs: list[Job], config: ClueConfig, out_dir: Path, runner: Runner | None,
                sink: _Sink) -> Iterator[EpisodeRecord]:
    for job in jobs:
        rec, tb = run_one(job, config, out_dir, runner)
        sink.add(rec, tb)
        yield rec


def _run_pool(jobs: list[Job], config: ClueConfig, out_dir: Path, runner: Runner | None,
              workers: int, sink: _Sink) -> Iterator[EpisodeRecord]:
    """Run in a spawn pool; when a worker dies (a segfault in native code), start a
    new pool for what was unfinished, giving up on a job after MAX_POOL_ATTEMPTS."""
    ctx = multiprocessing.get_context("spawn")
    budget = config.episode.budget
    attempts = {j.key: 0 for j in jobs}
    todo = list(jobs)
    while todo:
        broken: list[Job] = []
        started = time.perf_counter()
        pool = ProcessPoolExecutor(max_workers=min(workers, len(todo)), mp_context=ctx)
        try:
            futures: dict[Future[tuple[EpisodeRecord, str | None]], Job] = {
                pool.submit(run_one, j, config, out_dir, runner): j for j in todo}
            pending = set(futures)
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    job = futures[fut]
                    try:
                        rec, tb = fut.result()
                    except BrokenProcessPool:
                        broken.append(job)
                        continue
                    except Exception as e:  # e.g. a runner that cannot be pickled
                        msg = f"{type(e).__name__}: {e}"
                        rec = _failed_record(job, msg, 0.0, log_path_for(
                            out_dir, job.method, job.task.id, job.seed), budget)
                        tb = "".join(traceback.format_exception(e))
                    sink.add(rec, tb)
                    yield rec
        except BaseException:
            # Ctrl-C or the caller gave up: do not wait for queued episodes.
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True)
        todo = []
        for job in broken:
            attempts[job.key] += 1
            if attempts[job.key] < MAX_POOL_ATTEMPTS:
                todo.append(job)
            else:
                msg = ("BrokenProcessPool: the worker process running this episode (or one "
                       "beside it) died, twice")
                rec = _failed_record(job, msg, time.perf_counter() - started, log_path_for(
                    out_dir, job.method, job.task.id, job.seed), budget)
                sink.add(rec, msg + "\n")
                yield rec


def run_benchmark(methods: Sequence[str], tasks: Sequence[Task], *,
                  config: ClueConfig | None = None, workers: int = 1,
                  out_dir: Path = Path("bench_out"), runner: Runner | None = None,
                  progress: bool = True, console: Console | None = None) -> BenchResults:
    """Run every (method, task) pair with seeds 0..``bench.seeds``-1 of ``config``
    (default: the defaults; its ``llm``, ``vlm``, ``episode.budget``, map and grounding
    reach every episode) and write logs, tables, CSV and JSON to ``out_dir``. ``runner``
    replaces :func:`clue.baselines.run_method` (it must be a top-level function when
    ``workers > 1``, to reach the spawned workers)."""
    from clue.bench.tables import write_outputs
    from clue.config import ClueConfig, to_dict

    config = config or ClueConfig()
    budget, seeds = config.episode.budget, config.bench.seeds
    llm, vlm = config.llm.spec, config.vlm.spec
    if budget < 1 or seeds < 1:
        raise ValueError(f"budget and seeds must be at least 1 (got {budget}, {seeds})")
    out_dir = Path(out_dir)
    methods = list(methods)
    jobs = _jobs(methods, tasks, seeds)
    pool = workers > 1 and len(jobs) > 1
    if pool and runner is not None:
        try:
            pickle.dumps(runner)
        except (pickle.PicklingError, AttributeError, TypeError) as e:
            raise ValueError(f"runner {runner!r} cannot reach worker processes ({e}); "
                             "pass a module-level function or use workers=1") from None
    sink = _Sink(out_dir)
    t0 = time.perf_counter()
    if pool:
        stream = _run_pool(jobs, config, out_dir, runner, workers, sink)
    else:
        stream = _run_serial(jobs, config, out_dir, runner, sink)

    def collect(interrupted: bool) -> BenchResults:
        order = {j.key: i for i, j in enumerate(jobs)}
        rows = sorted(sink.rows.values(),
                      key=lambda r: order[(r.method, r.task_id, r.seed)])
        results = BenchResults(episodes=rows, methods=methods, task_ids=[t.id for t in tasks],
                               llm=llm, vlm=vlm, workers=max(1, workers),
                               wall_s=time.perf_counter() - t0, out_dir=out_dir,
                               meta={"interrupted": interrupted, "planned": len(jobs),
                                     "budget": budget, "seeds": seeds,
                                     "config": to_dict(config)})
        write_outputs(results, out_dir)
        return results

    try:
        if progress and len(jobs) > 1:
            _consume_with_progress(stream, len(jobs), console)
        else:
            for _ in stream:
                pass
    except KeyboardInterrupt:
        collect(interrupted=True)  # the tables of what finished, then stop as asked
        raise
    return collect(interrupted=False)


def _consume_with_progress(stream: Iterator[EpisodeRecord], total: int,
                           console: Console | None) -> None:
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    # stderr: stdout stays clean for whatever the caller prints afterwards.
    con = console or Console(stderr=True)
    failed = 0
    with Progress(TextColumn("[bold]episodes"), BarColumn(), MofNCompleteColumn(),
                  TextColumn("{task.fields[last]}"), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=con, transient=False) as bar:
        job = bar.add_task("episodes", total=total, last="")
        for rec in stream:
            failed += not rec.success
            mark = "[green]✓[/]" if rec.success else ("[red]error[/]" if rec.error
                                                         else "[yellow]✗[/]")
            seed = f"#{rec.seed}" if rec.seed else ""
            bar.update(job, advance=1,
                       last=f"{rec.method}/{rec.task_id}{seed} {mark}  ({failed} failed)")


# --------------------------------------------------------------------------- command


def _parse_methods(text: str) -> list[str]:
    known = known_methods()
    names = [m.strip().lower() for m in text.split(",") if m.strip()]
    if not names:
        raise typer.BadParameter("give at least one method", param_hint="--methods")
    for m in names:
        if m not in known:
            raise typer.BadParameter(f"unknown method {m!r} (have: {', '.join(known)})",
                                     param_hint="--methods")
    return list(dict.fromkeys(names))


def _one_file_per_episode(spec: str, option: str) -> None:
    """A recording holds one episode's calls in order; a benchmark runs many, in parallel
    workers, so recording or replaying one is refused rather than interleaved."""
    from clue.llm.record import is_recorded

    if is_recorded(spec):
        raise typer.BadParameter(
            "record:/replay: keep one episode per file and a benchmark runs many; record "
            "the episodes one by one with `clue run --task ID " + option + " record:SPEC:FILE`",
            param_hint=option)


def _parse_tasks(text: str | None) -> list[Task]:
    if text is None:
        return builtin_tasks()
    items = [s.strip() for s in text.split(",") if s.strip()]
    if not items:
        raise typer.BadParameter("give at least one task id or file", param_hint="--tasks")
    try:
        tasks = load_tasks(items)
    except TaskError as e:
        raise typer.BadParameter(str(e), param_hint="--tasks") from None
    seen: set[str] = set()
    unique = []
    for t in tasks:
        if t.id not in seen:  # logs and table rows are keyed by (method, task id, seed)
            seen.add(t.id)
            unique.append(t)
    return unique


def default_workers() -> int:
    return max(1, min(4, os.cpu_count() or 1))


def _methods_help() -> str:
    return "comma-separated methods to run: " + "; ".join(
        f"{m.name}: {m.description}" for m in REGISTRY.values())


def tasks_cmd(
    methods: Annotated[str, typer.Option(help=_methods_help())] = ",".join(DEFAULT_METHODS),
    llm: Annotated[str | None, typer.Option(
        help="rule (offline) or an LLM spec, as for `clue run` but not record:/replay: "
             "(config llm.spec; default rule)")] = None,
    vlm: Annotated[str | None, typer.Option(
        help="sim | openai:MODEL | URL#MODEL, not record:/replay: (config vlm.spec; "
             "default sim)")] = None,
    tasks: Annotated[str | None, typer.Option(
        help="comma-separated task ids or task files (default: all built-in)")] = None,
    workers: Annotated[int | None, typer.Option(
        min=1, help="worker processes (config bench.workers; default: min(4, CPUs))")] = None,
    out: Annotated[Path, typer.Option(help="directory for logs, tables, CSV and JSON")] =
        Path("bench_out"),
    budget: Annotated[int | None, typer.Option(
        min=1, help=f"action budget N per episode (config episode.budget; default "
                    f"{DEFAULT_BUDGET})")] = None,
    seeds: Annotated[int | None, typer.Option(
        min=1, help="episodes per (method, task): seed 0 is the task as written, later "
                    "seeds reseed the encoder noise and jitter the start pose (config "
                    "bench.seeds; default 1)")] = None,
    as_json: Annotated[bool, typer.Option(
        "--json", help="print only the aggregate JSON object")] = False,
    config: ConfigFile = None,
    sets: SetItems = None,
) -> None:
    """Tables 1 and 2 of the paper: every method on every task, SEEDS episodes each."""
    from rich.console import Console

    from clue.bench.tables import print_tables
    from clue.outputs import check_output_dir

    cfg = resolve(config, sets, {"llm.spec": llm, "vlm.spec": vlm, "bench.workers": workers,
                                 "episode.budget": budget, "bench.seeds": seeds})
    method_list = _parse_methods(methods)
    task_list = _parse_tasks(tasks)
    # On the effective specs: a record/replay spec may come from --config or --set too.
    _one_file_per_episode(cfg.llm.spec, "--llm")
    _one_file_per_episode(cfg.vlm.spec, "--vlm")
    check_output_dir(out, "--out")  # before hours of episodes, not after
    n_workers = cfg.bench.workers or default_workers()
    n_seeds = cfg.bench.seeds
    err = Console(stderr=True)
    if not as_json:
        err.print(f"[bold]{len(method_list)} methods × {len(task_list)} tasks × {n_seeds} "
                  f"seeds[/] = {len(method_list) * len(task_list) * n_seeds} episodes, "
                  f"budget {cfg.episode.budget}, {n_workers} workers, llm={cfg.llm.spec}, "
                  f"vlm={cfg.vlm.spec} -> {out}", highlight=False)
    results = run_benchmark(method_list, task_list, config=cfg, workers=n_workers,
                            out_dir=out, progress=not as_json, console=err)
    if as_json:
        print(json.dumps(results.aggregate(), indent=2))
        return
    console = Console()
    print_tables(results, console)
    raised = sum(r.end_reason == "error" for r in results.episodes)
    console.print(f"wall time {results.wall_s:.1f} s; tables, CSV and JSON in [bold]{out}[/]"
                  + (f"; [red]{raised} episodes raised[/] (tracebacks in "
                     f"{out / 'errors.log'})" if raised else ""), highlight=False)
