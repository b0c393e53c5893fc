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
    from clue.llm.base import LLM
    from clue.run import EpisodeRun

DEFAULT_BUDGET = 20  # the paper's action budget N


class MethodRunner(Protocol):
    """Runs one graded episode of a method on a task."""

    def __call__(self, task: Task, *, llm: str, vlm: str, log_path: Path | None,
                 budget: int, seed: int) -> EpisodeRun: ...


@dataclass(frozen=True)
class Method:
    name: str  # as given to ``--methods`` and used in logs and JSON
    display: str  # as printed in the tables
    description: str  # one line, for help texts and reports
    run: MethodRunner


def _run_clue(task: Task, *, llm: str, vlm: str, log_path: Path | None, budget: int,
              seed: int) -> EpisodeRun:
    from clue.run import make_policy, run_episode

    return run_episode(task.instruction, task.env, policy=make_policy(llm), vlm=vlm,
                       budget=budget, task=task, log_path=log_path, seed=seed)


def _run_oracle(task: Task, *, llm: str, vlm: str, log_path: Path | None, budget: int,
                seed: int) -> EpisodeRun:
    from clue.run import make_policy, run_episode

    policy = make_policy(llm, instructions=list(task.oracle_steps))
    policy.name = f"oracle:{policy.name}"
    return run_episode(task.instruction, task.env, policy=policy, vlm=vlm, budget=budget,
                       task=task, log_path=log_path, seed=seed)


def _run_nlmaps(task: Task, *, llm: str, vlm: str, log_path: Path | None, budget: int,
                seed: int) -> EpisodeRun:
    from clue.baselines.nlmaps import NLMapsPolicy
    from clue.run import run_episode

    policy = NLMapsPolicy(None if llm == "rule" else _llm(llm))
    return run_episode(task.instruction, task.env, policy=policy, vlm=vlm, budget=budget,
                       task=task, log_path=log_path, seed=seed)


def _run_daaam(task: Task, *, llm: str, vlm: str, log_path: Path | None, budget: int,
               seed: int) -> EpisodeRun:
    # DAAAM's survey has its own fixed length and one retrieval; the action budget
    # does not apply (the paper runs it the same way).
    from clue.baselines.daaam import run_daaam

    return run_daaam(task, llm=None if llm == "rule" else _llm(llm), vlm=vlm,
                     log_path=log_path, seed=seed)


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


def run_method(method: str, task: Task, *, llm: str = "rule", vlm: str = "sim",
               log_path: Path | None = None, budget: int = DEFAULT_BUDGET,
               seed: int = 0) -> EpisodeRun:
    """One graded episode of ``method`` on ``task``. ``seed`` 0 is the task as written;
    k > 0 reseeds the simulated encoder and jitters the start pose."""
    entry = REGISTRY.get(method)
    if entry is None:
        raise ValueError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    return entry.run(task, llm=llm, vlm=vlm, log_path=log_path, budget=budget, seed=seed)


def _llm(spec: str) -> LLM:
    from clue.llm.factory import make_llm

    return make_llm(spec)
