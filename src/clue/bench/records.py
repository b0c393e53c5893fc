"""The benchmark's records: one row per episode, and a run's rows with what produced them.
The harness writes them (into the results store, :mod:`clue.bench.store`), the tables and
pages read them."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from clue.episode.executor import EpisodeConfig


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
    budget: int = EpisodeConfig.budget
    # The totals split into what was sent and what came back (None: not measured).
    llm_prompt_tokens: int | None = None
    llm_completion_tokens: int | None = None
    vlm_prompt_tokens: int | None = None
    vlm_completion_tokens: int | None = None
    # What ran it besides the method, task, seed and budget: the LLM and VLM (the specs
    # as given, record:/replay: taken off: a replayed row is the recorded model's) and
    # the hash of the rest of the config (:func:`clue.bench.store.config_hash`). With
    # them a row is one key of the results store.
    llm: str = "rule"
    vlm: str = "sim"
    config_hash: str = ""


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
