"""The benchmark harness: every (method, task) pair, K seeds each, per model, into tables.

Seed 0 runs the task as written; seed k > 0 reseeds the simulated encoder's noise and
jitters the start pose a little (:mod:`clue.world.starts`), so repeated episodes of a
task are samples, not replays. Rows and logs are keyed by (method, task, seed) and the
episode's setting (models, budget, config; :mod:`clue.bench.store`).

An engine runs the episodes: in this process (``workers=1``), in a pool of worker
processes (:class:`PoolEngine`), or as Ray tasks on a cluster
(:class:`clue.bench.ray_engine.RayEngine`). The pool uses the ``spawn`` context because
MuJoCo's EGL contexts do not survive a fork: every worker imports clue afresh, once, and
keeps what it loads (the sentence model, the lexicon, compiled kernels) for all the
episodes it runs. A failed episode (an exception in the runner, a dead worker) becomes a
failed row with its reason, and the run goes on: one bad task must not throw away hours
of LLM calls. Each finished episode is appended to the results store as it ends, so a
killed run keeps what it measured and ``resume`` runs only the rest.
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import threading
import time
import traceback
from collections import deque
from collections.abc import Generator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from clue.bench.records import BenchResults, EpisodeRecord
from clue.bench.store import (
    STORE_FILE,
    Setting,
    Store,
    config_changes,
    config_hash,
    hashed_config,
    key_of,
    order_rows,
    read_configs,
    read_rows,
    recording_path,
    setting_of,
    settings_in,
)
from clue.bench.sweep import (
    PARTS,
    RECORD,
    REPLAY,
    Job,
    Model,
    SweepError,
    models_of,
    plan,
    with_replays,
)
from clue.bench.tasks import Task
from clue.redact import scrub_text

if TYPE_CHECKING:
    from rich.console import Console

    from clue.bench.tasks import EpisodeRun
    from clue.config import ClueConfig

__all__ = ["Engine", "Finished", "Job", "PoolEngine", "Runner", "SerialEngine", "Started",
           "log_path_for", "run_benchmark", "run_one"]

MAX_POOL_ATTEMPTS = 2  # a pair whose worker died this many times is recorded as failed
PARENT_POLL_S = 0.5  # how often a pool worker checks that its driver still lives


class Runner(Protocol):
    """What runs one episode: :func:`clue.app.methods.run_method` or a test double.
    ``config`` is the run's, with the episode's ``seed``, budget and specs."""

    def __call__(self, method: str, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun: ...


def log_path_for(out_dir: Path, method: str, task_id: str, seed: int = 0,
                 tag: str = "") -> Path:
    """``logs/<method>/<task>.jsonl`` for seed 0, ``<task>-s<k>.jsonl`` for seed k;
    ``<task>@<tag>.jsonl`` when the folder holds several settings."""
    stem = task_id if seed == 0 else f"{task_id}-s{seed}"
    if tag:
        stem += f"@{tag}"
    return out_dir / "logs" / method / f"{stem}.jsonl"


def job_log(out_dir: Path, job: Job) -> Path:
    return log_path_for(out_dir, job.method, job.task.id, job.seed, job.tag)


# --------------------------------------------------------------------------- one episode


def _record_from_run(job: Job, run: EpisodeRun, wall_s: float, log: Path) -> EpisodeRecord:
    r, g = run.result, run.grade
    if g is not None:
        success, reason = g.success, g.reason
    else:
        success, reason = False, "not graded (the runner returned no grade)"
    if r.error and not success:
        reason = f"{reason} ({r.error})"
    task, s = job.task, job.setting
    return EpisodeRecord(
        method=job.method, task_id=task.id, seed=job.seed, type=task.type, env=task.env,
        success=success, reason=reason, answered=r.answered, end_reason=r.end_reason,
        actions=r.actions, time_s=r.time_s, llm_calls=r.llm_calls, llm_tokens=r.llm_tokens,
        llm_tokens_estimated=r.llm_tokens_estimated, vlm_calls=r.vlm_calls,
        vlm_tokens=r.vlm_tokens, vlm_tokens_estimated=r.vlm_tokens_estimated,
        error=r.error, wall_s=wall_s, log=str(log), budget=s.budget,
        llm_prompt_tokens=getattr(r, "llm_prompt_tokens", None),
        llm_completion_tokens=getattr(r, "llm_completion_tokens", None),
        vlm_prompt_tokens=getattr(r, "vlm_prompt_tokens", None),
        vlm_completion_tokens=getattr(r, "vlm_completion_tokens", None),
        llm=s.llm, vlm=s.vlm, config_hash=s.config_hash)


def failed_record(job: Job, error: str, wall_s: float, log: Path) -> EpisodeRecord:
    """The row of an episode that produced no result (it raised, its worker died)."""
    task, s = job.task, job.setting
    return EpisodeRecord(
        method=job.method, task_id=task.id, seed=job.seed, type=task.type, env=task.env,
        success=False, reason=f"error: {error}", answered=False, end_reason="error",
        actions=None, time_s=None, llm_calls=None, llm_tokens=None,
        llm_tokens_estimated=False, vlm_calls=None, vlm_tokens=None,
        vlm_tokens_estimated=False, error=error, wall_s=wall_s, log=str(log),
        budget=s.budget, llm=s.llm, vlm=s.vlm, config_hash=s.config_hash)


def episode_config(config: ClueConfig, job: Job, log: Path) -> ClueConfig:
    """``config`` for one episode: its seed and budget, and the specs its model runs
    with, a recorded part writing beside ``log`` and a replayed one reading its
    recording."""
    replays = dict(job.replay)
    specs: dict[str, str] = {}
    for name in PARTS:
        part = job.model.part(name)
        if part.mode == RECORD:
            specs[name] = f"record:{part.spec}:{recording_path(log, name)}"
        elif part.mode == REPLAY:
            specs[name] = f"replay:{'strict:' if part.strict else ''}{replays[name]}"
        else:
            specs[name] = part.spec
    return replace(config, seed=job.seed, episode=replace(config.episode, budget=job.budget),
                   llm=replace(config.llm, spec=specs["llm"]),
                   vlm=replace(config.vlm, spec=specs["vlm"]))


def run_one(job: Job, config: ClueConfig, out_dir: Path, runner: Runner
            ) -> tuple[EpisodeRecord, str | None]:
    """One episode with its files under ``out_dir``, never raising: its row and, if it
    raised, the formatted traceback. Its log, recordings and report are complete when
    this returns.

    Top-level (picklable) so that worker processes can call it; only the small row
    travels back, not the world or the map.
    """
    from clue.bench.pages import write_episode_report
    from clue.llm.record import Recording

    log = job_log(out_dir, job)
    log.parent.mkdir(parents=True, exist_ok=True)
    log.unlink(missing_ok=True)  # episode logs append; a rerun must not mix two episodes
    recorded = [name for name in PARTS if job.model.part(name).mode == RECORD]
    for name in recorded:  # recordings are never overwritten, so a rerun clears its own
        recording_path(log, name).unlink(missing_ok=True)
    t0 = time.perf_counter()
    tb = None
    try:
        run = runner(job.method, job.task, config=episode_config(config, job, log),
                     log_path=log)
        rec = _record_from_run(job, run, time.perf_counter() - t0, log)
    except Exception as e:
        msg = f"{type(e).__name__}: {e}".strip()
        rec, tb = failed_record(job, msg, time.perf_counter() - t0, log), \
            traceback.format_exc()
    for name in recorded:
        path = recording_path(log, name)
        if not path.exists():  # no call made: a recording of none, for its replay
            part = job.model.part(name)
            Recording(path, name, part.spec, part.label).start()
    write_episode_report(log, out_dir, job.method)
    return rec, tb


class _Sink:
    """Where finished episodes go: the results store, its rows by key, ``errors.log``."""

    def __init__(self, out_dir: Path, resume: bool = False) -> None:
        self.store = Store(out_dir, resume=resume)
        self.rows: dict[tuple[str, str, int, int, str, str, str], EpisodeRecord] = {
            key_of(r): r for r in self.store.rows}
        self.errors = out_dir / "errors.log"
        if not resume or not self.errors.exists():
            self.errors.write_text("", encoding="utf-8")

    def add(self, rec: EpisodeRecord, tb: str | None) -> None:
        # The free-text fields carry servers' words (error bodies echo keys): scrubbed
        # here, every table and file built from the rows is clean.
        rec = replace(rec, reason=scrub_text(rec.reason),
                      error=None if rec.error is None else scrub_text(rec.error))
        tb = None if tb is None else scrub_text(tb)
        self.store.append(rec)
        self.rows[key_of(rec)] = rec
        if tb is not None:
            with self.errors.open("a", encoding="utf-8") as f:
                f.write(f"=== {rec.method} / {rec.task_id} / seed {rec.seed}: "
                        f"{rec.error}\n{tb}\n")


# --------------------------------------------------------------------------- engines


@dataclass(frozen=True)
class Started:
    """An episode was handed to a worker."""

    job: Job


@dataclass(frozen=True)
class Finished:
    """An episode ended (or failed): its row, and the traceback if it raised."""

    job: Job
    record: EpisodeRecord
    traceback: str | None


Event = Started | Finished


class Engine(Protocol):
    """Runs a sweep's episodes and reports each as it starts and ends. ``check`` runs
    before anything is written, ``run`` yields the events as they happen."""

    name: str

    def check(self, runner: Runner) -> None: ...

    def run(self, jobs: Sequence[Job], config: ClueConfig, out_dir: Path,
            runner: Runner) -> Generator[Event, None, None]: ...


class SerialEngine:
    """One episode after another, in this process."""

    name = "serial"

    def check(self, runner: Runner) -> None:
        pass

    def run(self, jobs: Sequence[Job], config: ClueConfig, out_dir: Path,
            runner: Runner) -> Generator[Event, None, None]:
        for job in jobs:
            yield Started(job)
            rec, tb = run_one(job, config, out_dir, runner)
            yield Finished(job, rec, tb)


def exit_with_parent(parent: int) -> None:
    """Pool initializer: a worker whose driver died (killed, say) exits at once, rather
    than finish its episode into files that a resumed run is writing afresh."""
    def watch() -> None:
        while True:
            time.sleep(PARENT_POLL_S)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="clue-parent-watch", daemon=True).start()


class PoolEngine:
    """A pool of ``workers`` spawned processes on this machine. Episodes are handed out
    one per free worker, so the running ones are exactly those handed out. When a
    worker dies (a segfault in native code) the pool breaks: its unfinished episodes
    run again, each alone, and one whose worker dies :data:`MAX_POOL_ATTEMPTS` times is
    a failed row."""

    name = "pool"

    def __init__(self, workers: int) -> None:
        self.workers = max(1, workers)

    def check(self, runner: Runner) -> None:
        try:
            pickle.dumps(runner)
        except (pickle.PicklingError, AttributeError, TypeError) as e:
            raise ValueError(f"runner {runner!r} cannot reach worker processes ({e}); "
                             "pass a module-level function or use workers=1") from None

    def run(self, jobs: Sequence[Job], config: ClueConfig, out_dir: Path,
            runner: Runner) -> Generator[Event, None, None]:
        ctx = multiprocessing.get_context("spawn")
        attempts = {j.key: 0 for j in jobs}
        fresh = deque(jobs)
        # Episodes of a pool that broke: the one whose worker died and those beside it.
        # Each runs again alone, in a pool of one, so only the one that kills its worker
        # dies twice.
        again: deque[Job] = deque()
        while fresh or again:
            queue, width = (again, 1) if again else (fresh, self.workers)
            broken: list[Job] = []
            started = time.perf_counter()
            pool = ProcessPoolExecutor(max_workers=min(width, len(queue)),
                                       mp_context=ctx, initializer=exit_with_parent,
                                       initargs=(os.getpid(),))
            in_flight: dict[Future[tuple[EpisodeRecord, str | None]], Job] = {}
            try:
                while queue or in_flight:
                    while queue and not broken and len(in_flight) < width:
                        job = queue.popleft()
                        try:
                            in_flight[pool.submit(run_one, job, config, out_dir, runner)] = job
                        except BrokenProcessPool:
                            queue.appendleft(job)
                            break
                        yield Started(job)
                    if not in_flight:
                        break
                    done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                    for fut in done:
                        job = in_flight.pop(fut)
                        try:
                            rec, tb = fut.result()
                        except BrokenProcessPool:
                            broken.append(job)
                            continue
                        except Exception as e:  # e.g. a runner that cannot be pickled
                            rec = failed_record(job, f"{type(e).__name__}: {e}", 0.0,
                                                job_log(out_dir, job))
                            tb = "".join(traceback.format_exception(e))
                        yield Finished(job, rec, tb)
            except BaseException:
                # Ctrl-C or the caller gave up: do not wait for queued episodes.
                pool.shutdown(wait=False, cancel_futures=True)
                raise
            pool.shutdown(wait=True)
            for job in broken:
                attempts[job.key] += 1
                if attempts[job.key] < MAX_POOL_ATTEMPTS:
                    again.append(job)
                    continue
                msg = ("BrokenProcessPool: the worker process running this episode died, "
                       "twice (the second time running it alone)")
                rec = failed_record(job, msg, time.perf_counter() - started,
                                    job_log(out_dir, job))
                yield Finished(job, rec, msg + "\n")


# --------------------------------------------------------------------------- the sweep


def run_benchmark(methods: Sequence[str], tasks: Sequence[Task], *, runner: Runner,
                  config: ClueConfig | None = None, workers: int = 1,
                  out_dir: Path = Path("bench_out"),
                  progress: bool = True, console: Console | None = None,
                  models: Sequence[Model] | None = None, engine: Engine | None = None,
                  resume: bool = False) -> BenchResults:
    """Run every (method, task) pair with seeds 0..``bench.seeds``-1 of ``config``
    (default: the defaults; its ``llm``, ``vlm``, ``episode.budget``, map and grounding
    reach every episode) for each of ``models`` (default: those ``llm.spec`` and
    ``vlm.spec`` list, comma-separated) through ``runner``
    (:func:`clue.app.methods.run_method`, or a test double; a top-level function for
    worker processes), on ``engine`` (default: a pool of ``workers`` processes, or this
    process for one), and write logs, the store, tables, CSV, JSON and pages to
    ``out_dir``. ``resume``: keep the store in ``out_dir`` and run only the episodes it
    lacks; the tables are those of every row in the store."""
    from clue.bench.pages import tasks_index
    from clue.bench.tables import write_outputs
    from clue.config import ClueConfig, to_dict

    config = config or ClueConfig()
    budget, seeds = config.episode.budget, config.bench.seeds
    if budget < 1 or seeds < 1:
        raise ValueError(f"budget and seeds must be at least 1 (got {budget}, {seeds})")
    out_dir = Path(out_dir)
    methods = list(methods)
    models = list(models) if models is not None else models_of(config.llm.spec,
                                                               config.vlm.spec)
    digest, hashed = config_hash(config), hashed_config(config)
    # Everything that can refuse the run comes before the store is opened (a fresh
    # store empties the folder's).
    store_path = out_dir / STORE_FILE
    prior = read_rows(store_path)[0] if resume and store_path.exists() else []
    planned = [Setting(m.llm.label, m.vlm.label, budget, digest) for m in models]
    tagged = len(set(settings_in(prior)) | set(planned)) > 1
    jobs = plan(methods, tasks, seeds, models, budget, digest, tagged)
    stored = {key_of(r) for r in prior}
    # The recordings replayed episodes answer from (only those that will run need one).
    replayed = iter(with_replays([j for j in jobs if j.key not in stored], hashed))
    jobs = [j if j.key in stored else next(replayed) for j in jobs]
    if any(j.model.part(p).mode == RECORD and ":" in str(job_log(out_dir, j))
           for j in jobs for p in PARTS):
        raise SweepError(f"{out_dir}: a recording's path cannot hold ':' (record:SPEC:FILE "
                         "reads FILE after the last colon); choose an --out without one")
    if engine is None:  # one episode to run needs no worker processes
        pool = workers > 1 and sum(j.key not in stored for j in jobs) > 1
        engine = PoolEngine(workers) if pool else SerialEngine()
    engine.check(runner)
    con = console
    if progress and prior:
        if con is None:
            from rich.console import Console

            con = Console(stderr=True)
        _note_prior(prior, planned, read_configs(out_dir), hashed, out_dir, con)
    sink = _Sink(out_dir, resume=resume)
    sink.store.add_config(digest, hashed)
    todo = [j for j in jobs if j.key not in sink.rows]
    t0 = time.perf_counter()

    def collect(interrupted: bool) -> BenchResults:
        rows = order_rows(sink.rows.values(), planned, methods, [t.id for t in tasks])
        settings = settings_in(rows) or planned
        all_methods = list(dict.fromkeys([*methods, *(r.method for r in rows)]))
        task_ids = list(dict.fromkeys([*(t.id for t in tasks), *(r.task_id for r in rows)]))
        results = BenchResults(
            episodes=rows, methods=all_methods, task_ids=task_ids,
            llm=", ".join(dict.fromkeys(s.llm for s in settings)),
            vlm=", ".join(dict.fromkeys(s.vlm for s in settings)),
            workers=max(1, workers), wall_s=time.perf_counter() - t0, out_dir=out_dir,
            meta={"interrupted": interrupted, "planned": len(jobs),
                  "resumed": len(jobs) - len(todo), "engine": engine.name,
                  "budget": budget, "seeds": seeds, "config_hash": digest,
                  "config": to_dict(config)})
        write_outputs(results, out_dir)
        tasks_index(results, out_dir)  # and the episode reports it links
        return results

    stream = engine.run(todo, config, out_dir, runner)
    board = _Board(jobs, todo, con or console) if progress and len(todo) > 1 else None
    try:
        if board is not None:
            with board:
                for event in stream:
                    if isinstance(event, Finished):
                        sink.add(event.record, event.traceback)
                    board.update(event)
        else:
            for event in stream:
                if isinstance(event, Finished):
                    sink.add(event.record, event.traceback)
    except KeyboardInterrupt:
        stream.close()  # the engine stops its workers
        collect(interrupted=True)  # the tables of what finished, then stop as asked
        raise
    finally:
        stream.close()
    return collect(interrupted=False)


def _note_prior(prior: Sequence[EpisodeRecord], planned: Sequence[Setting],
                configs: dict[str, dict[str, object]], hashed: dict[str, object],
                out_dir: Path, console: Console) -> None:
    """Say, before a resumed run, what the store holds that it will not reuse."""
    others: dict[str, int] = {}
    for r in prior:
        if setting_of(r) not in planned and r.config_hash != planned[0].config_hash:
            others[r.config_hash] = others.get(r.config_hash, 0) + 1
    for digest, n in others.items():
        old = configs.get(digest)
        change = config_changes(old, hashed) if old is not None else "config not kept"
        console.print(f"[yellow]note:[/] {out_dir} holds {n} episodes of another config "
                      f"({change}); they stay in the store and its tables, and are not "
                      "reused", highlight=False)


class _Board:
    """Progress over the whole sweep on stderr: per method, episodes done of planned,
    running, failed (raised or lost their worker) and solved."""

    def __init__(self, jobs: Sequence[Job], todo: Sequence[Job],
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
        self.bar = Progress(TextColumn("[bold]{task.description:<8}"), BarColumn(),
                            MofNCompleteColumn(), TextColumn("{task.fields[state]}"),
                            TimeElapsedColumn(), TimeRemainingColumn(),
                            console=console or Console(stderr=True), transient=False)
        left = {j.key for j in todo}
        methods = list(dict.fromkeys(j.method for j in jobs))
        self.running: dict[str, set[tuple[str, str, int, int, str, str, str]]] = {
            m: set() for m in [*methods, "all"]}
        self.failed = dict.fromkeys(self.running, 0)
        self.solved = dict.fromkeys(self.running, 0)
        self.stored = {m: sum(j.key not in left for j in jobs if m in ("all", j.method))
                       for m in self.running}
        self.last = ""
        self.ids = {m: self.bar.add_task(m, total=sum(m in ("all", j.method) for j in jobs),
                                         completed=self.stored[m], state=self._state(m))
                    for m in self.running}

    def _state(self, method: str) -> str:
        state = (f"{len(self.running[method])} running · {self.failed[method]} failed · "
                 f"{self.solved[method]} solved")
        if self.stored[method]:
            state += f" · {self.stored[method]} were in the store"
        return state + (f"   {self.last}" if method == "all" and self.last else "")

    def update(self, event: Event) -> None:
        job = event.job
        for m in (job.method, "all"):
            if isinstance(event, Started):
                self.running[m].add(job.key)
            else:
                self.running[m].discard(job.key)
                rec = event.record
                self.failed[m] += rec.end_reason == "error"
                self.solved[m] += rec.success
        if isinstance(event, Finished):
            rec = event.record
            mark = "[green]✓[/]" if rec.success else ("[red]error[/]" if rec.error
                                                         else "[yellow]✗[/]")
            seed = f"#{rec.seed}" if rec.seed else ""
            self.last = f"{rec.method}/{rec.task_id}{seed} {mark}"
        for m in (job.method, "all"):
            self.bar.update(self.ids[m], advance=int(isinstance(event, Finished)),
                            state=self._state(m))

    def __enter__(self) -> _Board:
        self.bar.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        self.bar.__exit__(None, None, None)
