"""CLUE and the paper's baselines, each runnable offline or with any LLM/VLM backend.

:data:`RUNNERS` holds, for each method of :data:`clue.bench.methods.METHODS`, the
function that runs one graded episode of it in simulation; :func:`run_method` is what
the benchmark's harness (:func:`clue.bench.harness.run_benchmark`) is given.

``llm="rule"`` runs each method offline (the rule-based policy, rule-based planning or
retrieval); any other spec goes to :func:`clue.config.specs.make_llm`.

This module imports nothing heavy at load time (no torch, no MuJoCo), so the harness
and the command line can read the registry cheaply; the runners import on call.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from clue.bench.methods import METHOD_NAMES
from clue.bench.tasks import Task

if TYPE_CHECKING:
    from clue.bench.tasks import EpisodeRun
    from clue.config import ClueConfig
    from clue.llm.base import LLM


class MethodRunner(Protocol):
    """Runs one graded episode of a method on a task, built from ``config`` (its
    ``llm``, ``vlm``, ``episode.budget``, ``seed``, map and grounding settings)."""

    def __call__(self, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun: ...


def _run_clue(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.app.run import run_episode

    return run_episode(task.instruction, task.env, config=config, task=task,
                       log_path=log_path)


def _run_oracle(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.app.run import run_episode
    from clue.config.build import make_policy

    policy = make_policy(config, instructions=list(task.oracle_steps))
    policy.name = f"oracle:{policy.name}"
    return run_episode(task.instruction, task.env, config=config, policy=policy, task=task,
                       log_path=log_path)


def _run_nlmaps(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.app.run import run_episode
    from clue.baselines.nlmaps import NLMapsPolicy

    policy = NLMapsPolicy(_llm(config))
    return run_episode(task.instruction, task.env, config=config, policy=policy, task=task,
                       log_path=log_path)


def _run_daaam(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    return daaam_episode(task, config=config, log_path=log_path, llm=_llm(config))


def daaam_episode(task: Task, *, config: ClueConfig, log_path: Path | None, llm: LLM | None,
                  max_moves: int = 12) -> EpisodeRun:
    """One graded DAAAM-style episode: its survey has its own fixed length (``max_moves``
    frontier drives) and one retrieval, by ``llm`` or, None, offline; the action budget
    does not apply (the paper runs it the same way)."""
    from clue.app.run import finish, simulated_run
    from clue.baselines.daaam import SimSegmenter, run_daaam
    from clue.episode import EpisodeResult, StepRecorder

    result = EpisodeResult(task=task.instruction,
                           policy="daaam" if llm is None else f"daaam:{llm.name}")
    with simulated_run(task.scene(), task, config, log_path) as sim:
        run_daaam(task.instruction, sim.robot, sim.lmap, sim.vlm, SimSegmenter(sim.world.truth),
                  llm, result, StepRecorder(result, sim.log), max_moves)
        return finish(sim, task, result, log_path)


RUNNERS: dict[str, MethodRunner] = {"clue": _run_clue, "oracle": _run_oracle,
                                    "nlmaps": _run_nlmaps, "daaam": _run_daaam}


def run_method(method: str, task: Task, *, config: ClueConfig | None = None,
               log_path: Path | None = None) -> EpisodeRun:
    """One graded episode of ``method`` on ``task``, built from ``config`` (default: the
    defaults). Its ``seed`` 0 is the task as written; k > 0 reseeds the simulated
    encoder and jitters the start pose."""
    run = RUNNERS.get(method)
    if run is None:
        raise ValueError(f"unknown method {method!r}; choose from {', '.join(METHOD_NAMES)}")
    from clue.config import ClueConfig

    return run(task, config=config or ClueConfig(), log_path=log_path)


def _llm(config: ClueConfig) -> LLM | None:
    """The LLM of a method that also runs without one (``llm.spec`` ``rule``)."""
    if config.llm.spec == "rule":
        return None
    from clue.config.build import make_llm

    return make_llm(config)
