"""The benchmark harness: every (method, task) pair, K seeds each, into one table.

Seed 0 runs the task as written; seed k > 0 reseeds the simulated encoder's noise and
jitters the start pose a little (:mod:`clue.world.starts`), so repeated episodes of a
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
import pickle
import time
import traceback
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from clue.bench.records import BenchResults, EpisodeRecord
from clue.bench.tasks import Task
from clue.redact import scrub_text

if TYPE_CHECKING:
    from rich.console import Console

    from clue.bench.tasks import EpisodeRun
    from clue.config import ClueConfig

MAX_POOL_ATTEMPTS = 2  # a pair whose worker died this many times is recorded as failed


class Runner(Protocol):
    """What runs one episode: :func:`clue.app.methods.run_method` or a test double.
    ``config`` is the run's, with the episode's ``seed``."""

    def __call__(self, method: str, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun: ...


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


def run_one(job: Job, config: ClueConfig, out_dir: Path, runner: Runner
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
        run = runner(job.method, job.task, config=replace(config, seed=job.seed), log_path=log)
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


def _run_serial(jobs: list[Job], config: ClueConfig, out_dir: Path, runner: Runner,
                sink: _Sink) -> Iterator[EpisodeRecord]:
    for job in jobs:
        rec, tb = run_one(job, config, out_dir, runner)
        sink.add(rec, tb)
        yield rec


def _run_pool(jobs: list[Job], config: ClueConfig, out_dir: Path, runner: Runner,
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


def run_benchmark(methods: Sequence[str], tasks: Sequence[Task], *, runner: Runner,
                  config: ClueConfig | None = None, workers: int = 1,
                  out_dir: Path = Path("bench_out"),
                  progress: bool = True, console: Console | None = None) -> BenchResults:
    """Run every (method, task) pair with seeds 0..``bench.seeds``-1 of ``config``
    (default: the defaults; its ``llm``, ``vlm``, ``episode.budget``, map and grounding
    reach every episode) through ``runner`` (:func:`clue.app.methods.run_method`, or a
    test double; a top-level function when ``workers > 1``, to reach the spawned
    workers), and write logs, tables, CSV and JSON to ``out_dir``."""
    from clue.bench.pages import tasks_index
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
    if pool:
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
        tasks_index(results, out_dir)  # and the episode reports it links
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
