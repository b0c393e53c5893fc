"""The policy seam: π(o_{i-1}, h_{i-1}, ℓ) → (h_i, a_i) of Algorithm 1.

CLUE's LLM policy, the baselines and the offline rule-based policy all implement
``Policy``. A policy sees only the task, the typed :class:`~clue.policy.observation.Observation`
(whose ``render()`` is exactly what an LLM is sent) and the previous hypothesis; it never
touches the graph, the map or the simulator, so any policy can be swapped for any other.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from clue.llm.base import Message, Usage
from clue.policy.actions import Action
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import Observation


@dataclass
class PolicyStep:
    """One decision and what it cost, for the runner's trace and the benchmark's
    LLM-call and token columns."""

    hypothesis: Hypothesis
    action: Action
    usage: Usage = field(default_factory=Usage)
    calls: int = 0  # LLM calls made for this decision, re-asks included
    prompt: list[Message] = field(default_factory=list)  # what was sent last
    reply: str = ""  # the raw text of the last reply
    notes: list[str] = field(default_factory=list)  # e.g. "re-asked: <validation error>"


class PolicyError(RuntimeError):
    """A policy could not produce a valid decision (e.g. the LLM's replies stayed
    invalid after every re-ask).

    Carries what the attempt cost so that the runner can record it as a failed step
    (the tokens were spent) and end the episode as a failure, rather than act on a
    made-up fallback action.
    """

    def __init__(self, message: str, *, usage: Usage | None = None, calls: int = 0,
                 prompt: list[Message] | None = None, reply: str = "",
                 notes: list[str] | None = None) -> None:
        super().__init__(message)
        self.usage = usage if usage is not None else Usage()
        self.calls = calls
        self.prompt = prompt if prompt is not None else []
        self.reply = reply
        self.notes = notes if notes is not None else []


class Policy(Protocol):
    name: str

    def reset(self, task: str) -> None:
        """Start a new episode for ``task``."""
        ...

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        """Choose the next hypothesis and action from the typed observation (an LLM
        policy sends ``observation.render()``). Raises ``PolicyError`` when no valid
        decision could be made."""
        ...
