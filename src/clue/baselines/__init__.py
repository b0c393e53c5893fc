"""CLUE and the paper's baselines, each runnable offline or with any LLM/VLM backend.

:data:`REGISTRY` is the one list of methods: the benchmark harness, its ``--methods``
option and the tables take their names and order from it. Each entry says in one line
what the method is and holds the function that runs one episode of it.

``llm="rule"`` runs each method offline (the rule-based policy, rule-based planning or
retrieval); any other spec goes to :func:`clue.llm.factory.make_llm`.

This module imports nothing heavy at load time (no torch, no MuJoCo), so the harness
and the command line can read the registry cheaply; the runners import on call.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from clue.bench.tasks import Task

if TYPE_CHECKING:
    from clue.config import ClueConfig
    from clue.llm.base import LLM
    from clue.run import EpisodeRun

DEFAULT_BUDGET = 20  # the paper's action budget N (EpisodeConfig's default)


class MethodRunner(Protocol):
    """Runs one graded episode of a method on a task, built from ``config`` (its
    ``llm``, ``vlm``, ``episode.budget``, ``seed``, map and grounding settings)."""

    def __call__(self, task: Task, *, config: ClueConfig,
                 log_path: Path | None) -> EpisodeRun: ...


@dataclass(frozen=True)
class Method:
    name: str  # as given to ``--methods`` and used in logs and JSON
    display: str  # as printed in the tables
    description: str  # one line, for help texts and reports
    run: MethodRunner


def _run_clue(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.run import run_episode

    return run_episode(task.instruction, task.env, config=config, task=task,
                       log_path=log_path)


def _run_oracle(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.factory import make_policy
    from clue.run import run_episode

    policy = make_policy(config, instructions=list(task.oracle_steps))
    policy.name = f"oracle:{policy.name}"
    return run_episode(task.instruction, task.env, config=config, policy=policy, task=task,
                       log_path=log_path)


def _run_nlmaps(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    from clue.baselines.nlmaps import NLMapsPolicy
    from clue.run import run_episode

    policy = NLMapsPolicy(_llm(config))
    return run_episode(task.instruction, task.env, config=config, policy=policy, task=task,
                       log_path=log_path)


def _run_daaam(task: Task, *, config: ClueConfig, log_path: Path | None) -> EpisodeRun:
    # DAAAM's survey has its own fixed length and one retrieval; the action budget
    # does not apply (the paper runs it the same way).
    from clue.baselines.daaam import run_daaam

    return run_daaam(task, llm=_llm(config), config=config, log_path=log_path)


REGISTRY: dict[str, Method] = {m.name: m for m in (
    Method("clue", "CLUE",
           "the closed loop: query, inspect, manipulate and replan until it answers",
           _run_clue),
    Method("oracle", "Oracle",
           "CLUE's loop given the task's step-by-step instructions (an upper bound)",
           _run_oracle),
    Method("nlmaps", "NLMaps",
           "the same map and actions, open loop: one plan trusting the map's top hit",
           _run_nlmaps),
    Method("daaam", "DAAAM",
           "map then query: a task-agnostic captioned survey, then one retrieval",
           _run_daaam),
)}
METHODS: tuple[str, ...] = tuple(REGISTRY)  # in the order of the paper's tables


def run_method(method: str, task: Task, *, config: ClueConfig | None = None,
               log_path: Path | None = None) -> EpisodeRun:
    """One graded episode of ``method`` on ``task``, built from ``config`` (default: the
    defaults). Its ``seed`` 0 is the task as written; k > 0 reseeds the simulated
    encoder and jitters the start pose."""
    entry = REGISTRY.get(method)
    if entry is None:
        raise ValueError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    from clue.config import ClueConfig

    return entry.run(task, config=config or ClueConfig(), log_path=log_path)


def _llm(config: ClueConfig) -> LLM | None:
    """The LLM of a method that also runs without one (``llm.spec`` ``rule``)."""
    if config.llm.spec == "rule":
        return None
    from clue.factory import make_llm

    return make_llm(config)
