"""The Ray engine of ``clue bench tasks --engine ray``: one Ray task per episode, on a
local Ray or on a cluster (``--address auto|ray://HOST:PORT``).

Each episode is one Ray task asking for ``bench.cpus_per_episode`` CPUs. It runs
:func:`~clue.bench.harness.run_one`, as the pool does, in a staging folder on its worker,
and returns its row with its files (the log, its pictures, its recordings and its
report, about 0.3 MB), which the driver writes into the output folder before the row
enters the store: the nodes need no shared disk, and a killed driver leaves no episode
half written in the output folder. The recordings a replayed episode reads travel the
other way. Ray keeps its worker processes, so what one loads for its first episode (the
sentence model, the lexicon, compiled kernels) serves every episode it runs after, as
in the pool. A task whose worker (or node) dies is run again once by Ray
(``max_retries=1``); dying twice, it is a failed row and the sweep goes on. Episodes are
handed out as slots free up (the cluster's CPUs over each one's request, or
``max_in_flight``), so the running ones are those handed out and the driver never holds
a queue of thousands of tasks. Ray is imported only when this engine is chosen (the
optional ``ray`` extra).
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import shutil
import socket
import tempfile
import time
from collections.abc import Generator, Iterator, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clue.bench.harness import Event, Finished, Runner, Started, failed_record, job_log, run_one
from clue.bench.paths import PathsConfig, Trial, TrialRunner, run_trial
from clue.bench.sweep import Job, SweepError

if TYPE_CHECKING:
    from clue.bench.records import EpisodeRecord
    from clue.config import ClueConfig
    from clue.llm.base import LLM

INPUTS = "inputs"  # in a staging folder: the recordings a replayed episode reads
WAIT_S = 5.0  # a wait this long recounts the slots (an autoscaling cluster grows)
CONNECT_S = 5.0  # to reach a cluster's address at all
# Passed on to the workers of a cluster (a local Ray's inherit the driver's).
WORKER_ENV = ("MUJOCO_GL", "HF_HUB_OFFLINE")
_DIED = ("WorkerCrashedError", "NodeDiedError", "ObjectLostError", "OwnerDiedError",
         "LocalRayletDiedError", "OutOfMemoryError")


def stage_episode(job: Job, config: ClueConfig, runner: Runner,
                  inputs: dict[str, bytes]) -> tuple[EpisodeRecord, str | None,
                                                     dict[str, bytes]]:
    """The body of a Ray task: one episode in a staging folder; its row (its log path
    relative to the folder) and traceback, and its files by relative path."""
    stage = Path(tempfile.mkdtemp(prefix="clue-episode-"))
    try:
        replay = []
        for part, data in inputs.items():
            path = stage / INPUTS / f"{part}.jsonl"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
            replay.append((part, path))
        job = replace(job, replay=tuple(replay))
        rec, tb = run_one(job, config, stage, runner)
        files = {p.relative_to(stage).as_posix(): p.read_bytes()
                 for p in sorted(stage.rglob("*"))
                 if p.is_file() and p.relative_to(stage).parts[0] != INPUTS}
        return replace(rec, log=Path(rec.log).relative_to(stage).as_posix()), tb, files
    finally:
        shutil.rmtree(stage, ignore_errors=True)


class RayEngine:
    """Episodes as Ray tasks. ``address`` None starts a local Ray of ``num_cpus`` (the
    machine's when None) for this run; a Ray already started in this process is used as
    it is (and left running)."""

    name = "ray"

    def __init__(self, address: str | None = None, num_cpus: int | None = None,
                 cpus_per_episode: float = 1.0, max_in_flight: int | None = None) -> None:
        self.address = address
        self.num_cpus = num_cpus
        self.cpus = cpus_per_episode
        self.max_in_flight = max_in_flight
        self.started_here = False  # this engine started the Ray it runs on, and stops it

    def check(self, runner: Runner) -> None:
        """Ray is there and started (or joined), before the output folder is touched."""
        self.require()
        self.started_here = self._start()

    @staticmethod
    def require() -> None:
        """Ray is an optional extra: a clear error where it is not installed."""
        try:
            import ray  # noqa: F401
        except ImportError:
            raise SweepError("--engine ray needs Ray: pip install -e '.[ray]'") from None

    def _start(self) -> bool:
        """Join or start Ray; whether this call started it (and so shuts it down)."""
        import ray

        if ray.is_initialized():
            return False
        kwargs: dict[str, Any] = {"logging_level": logging.WARNING, "log_to_driver": True}
        if self.address not in (None, "auto"):
            self._answers(self.address)
        if self.address is None:  # "local": a Ray of its own, whatever else runs here
            kwargs.update(address="local", num_cpus=self.num_cpus, include_dashboard=False)
        else:
            env = {k: os.environ[k] for k in WORKER_ENV if k in os.environ}
            kwargs.update(address=self.address, runtime_env={"env_vars": env})
        try:
            ray.init(**kwargs)
        except (ConnectionError, RuntimeError, ValueError) as e:
            where = f"--address {self.address}" if self.address else "a local Ray"
            hint = ("; is the address right, does this machine run the cluster's Ray, and "
                    "is RAY_AUTH_MODE the cluster's (token for one started with token "
                    "authentication)?" if self.address else "")
            raise SweepError(f"{where}: Ray did not start ({' '.join(str(e).split())})"
                             f"{hint}") from None
        return True

    @staticmethod
    def _answers(address: str) -> None:
        """Something listens at ``address``: Ray itself retries a dead address for
        minutes before it gives up."""
        host, _, port = address.removeprefix("ray://").rpartition(":")
        try:
            socket.create_connection((host, int(port)), timeout=CONNECT_S).close()
        except OSError as e:
            raise SweepError(f"--address {address}: nothing answers at {host}:{port} "
                             f"({e.strerror or e}); is the cluster up?") from None

    def slots(self) -> int:
        """How many episodes may run at once now."""
        import ray

        if self.max_in_flight is not None:
            return max(1, self.max_in_flight)
        return max(1, int(ray.cluster_resources().get("CPU", 0.0) // self.cpus))

    def run(self, jobs: Sequence[Job], config: ClueConfig, out_dir: Path,
            runner: Runner) -> Generator[Event, None, None]:
        import ray

        if not ray.is_initialized():  # run without check(): start it now
            self.started_here = self._start()
        task = ray.remote(stage_episode).options(num_cpus=self.cpus, max_retries=1,
                                                 retry_exceptions=False)
        config_ref = ray.put(config)
        queue = list(reversed(jobs))
        in_flight: dict[Any, tuple[Job, float]] = {}
        try:
            while queue or in_flight:
                slots = self.slots()
                while queue and len(in_flight) < slots:
                    job = queue.pop()
                    inputs = {part: path.read_bytes() for part, path in job.replay}
                    ref = task.remote(job, config_ref, runner, inputs)
                    in_flight[ref] = (job, time.perf_counter())
                    yield Started(job)
                ready, _ = ray.wait(list(in_flight), num_returns=1, timeout=WAIT_S)
                for ref in ready:
                    job, t0 = in_flight.pop(ref)
                    yield Finished(job, *self._collect(ref, job, t0, out_dir))
        finally:
            for ref in in_flight:
                with contextlib.suppress(Exception):  # already done, or Ray is gone
                    ray.cancel(ref, force=True)
            if self.started_here:
                ray.shutdown()
                self.started_here = False

    @staticmethod
    def _collect(ref: Any, job: Job, t0: float, out_dir: Path
                 ) -> tuple[EpisodeRecord, str | None]:
        """The row of a finished task, its files written into ``out_dir`` first."""
        import ray

        try:
            rec, tb, files = ray.get(ref)
        except ray.exceptions.RayError as e:
            name = type(e).__name__
            first = next((ln for ln in str(e).splitlines() if ln.strip()), "")
            why = (f"{name}: the Ray worker running this episode died, twice ({first})"
                   if any(n in name for n in _DIED) else f"{name}: {first}")
            return (failed_record(job, why, time.perf_counter() - t0, job_log(out_dir, job)),
                    f"{why}\n{e}\n")
        # Reports last: a report no older than its log is one its episode wrote.
        for rel in sorted(files, key=lambda r: r.startswith("reports/")):
            path = out_dir / rel
            if ".." in Path(rel).parts:
                continue
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(files[rel])
        return replace(rec, log=str(out_dir / rec.log)), tb


# --------------------------------------------------------------------------- bench paths

_WORKER_LLMS: dict[str, LLM] = {}  # per worker process: each LLM built once


def paths_trials(config: ClueConfig, paths: PathsConfig,
                 which: Sequence[tuple[int, int]]) -> list[Trial]:
    """The body of a Ray task of ``clue bench paths``: trials with the LLM of
    ``config`` (none for ``rule``), built on the worker's first task and kept."""
    from clue.config.build import client_options, make_llm

    llm = None
    if config.llm.spec != "rule":
        key = json.dumps([config.llm.spec, client_options(config, "llm")], sort_keys=True)
        if key not in _WORKER_LLMS:
            _WORKER_LLMS[key] = make_llm(config)
        llm = _WORKER_LLMS[key]
    return [run_trial(paths, n, k, llm) for n, k in which]


def ray_trials(engine: RayEngine, config: ClueConfig) -> TrialRunner:
    """The trials of ``clue bench paths`` as Ray tasks: one per trial with an LLM (each
    makes its calls), one per size without (a trial is milliseconds)."""
    def run(paths: PathsConfig, todo: Sequence[tuple[int, int]]) -> Iterator[Trial]:
        import ray

        from clue.llm.base import LLMError

        if config.llm.spec != "rule":
            batches = [[t] for t in todo]
        else:
            batches = [[t for t in todo if t[0] == n] for n in dict.fromkeys(n for n, _ in todo)]
        started_here = engine._start()
        task = ray.remote(paths_trials).options(num_cpus=engine.cpus, max_retries=1)
        config_ref = ray.put(config)
        refs = [task.remote(config_ref, paths, b) for b in batches]
        try:
            while refs:
                ready, refs = ray.wait(refs, num_returns=1)
                try:
                    yield from ray.get(ready[0])
                except ray.exceptions.RayTaskError as e:
                    if isinstance(e.cause, LLMError):  # a backend fault ends the run, as here
                        raise LLMError(str(e.cause)) from None
                    raise
        finally:
            for ref in refs:
                with contextlib.suppress(Exception):
                    ray.cancel(ref, force=True)
            if started_here:
                ray.shutdown()

    return run
