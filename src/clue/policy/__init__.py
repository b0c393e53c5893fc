"""The policy: hypothesis state, actions, prompts and the LLM policy of §4.2–4.4.

``Policy`` (in ``base``) is the seam that CLUE's ``LLMPolicy``, the baselines and the
offline rule-based policy implement.
"""

from clue.policy.actions import (
    Action,
    Answer,
    Goto,
    Grasp,
    Inspect,
    Place,
    Query,
    parse_action,
    validate_against_graph,
)
from clue.policy.base import Policy, PolicyError, PolicyStep
from clue.policy.hypothesis import Confirmed, Hypothesis, Hypothesized
from clue.policy.llm_policy import LLMPolicy, PolicyOutput, output_schema
from clue.policy.observation import Observation
from clue.policy.prompts import PromptConfig, system_prompt, user_message

__all__ = [
    "Action",
    "Answer",
    "Confirmed",
    "Goto",
    "Grasp",
    "Hypothesis",
    "Hypothesized",
    "Inspect",
    "LLMPolicy",
    "Observation",
    "Place",
    "Policy",
    "PolicyError",
    "PolicyOutput",
    "PolicyStep",
    "PromptConfig",
    "Query",
    "output_schema",
    "parse_action",
    "system_prompt",
    "user_message",
    "validate_against_graph",
]
