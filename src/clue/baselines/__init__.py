"""CLUE and the paper's baselines, each runnable offline or with any LLM/VLM backend.

- ``clue``: the closed loop (:mod:`clue.episode`) with CLUE's policy.
- ``oracle``: the same policy and action space, given the task's step-by-step
  instructions (an upper bound).
- ``nlmaps``: the same map and action space, open loop, trusting the map's top result
  (:mod:`clue.baselines.nlmaps`).
- ``daaam``: map-then-query with task-agnostic captions, no interaction
  (:mod:`clue.baselines.daaam`).

``llm="rule"`` runs each method offline (the rule-based policy, rule-based planning or
retrieval); any other spec goes to :func:`clue.llm.factory.make_llm`.
"""

from __future__ import annotations

from pathlib import Path

from clue.bench.tasks import Task
from clue.llm.base import LLM
from clue.policy.base import Policy
from clue.run import EpisodeRun, make_policy, run_episode

METHODS: tuple[str, ...] = ("clue", "oracle", "nlmaps", "daaam")


def run_method(method: str, task: Task, *, llm: str = "rule", vlm: str = "sim",
               log_path: Path | None = None, budget: int = 20) -> EpisodeRun:
    """One episode of ``method`` on ``task``, graded."""
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose from {', '.join(METHODS)}")
    if method == "daaam":
        from clue.baselines.daaam import run_daaam

        return run_daaam(task, llm=None if llm == "rule" else _llm(llm), vlm=vlm,
                         log_path=log_path)
    if method == "nlmaps":
        from clue.baselines.nlmaps import NLMapsPolicy

        policy: Policy = NLMapsPolicy(None if llm == "rule" else _llm(llm))
    elif method == "oracle":
        policy = make_policy(llm, instructions=list(task.oracle_steps))
        policy.name = f"oracle:{policy.name}"
    else:
        policy = make_policy(llm)
    return run_episode(task.instruction, task.env, policy=policy, vlm=vlm, budget=budget,
                       task=task, log_path=log_path)


def _llm(spec: str) -> LLM:
    from clue.llm.factory import make_llm

    return make_llm(spec)
