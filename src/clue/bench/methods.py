"""The methods the benchmark compares, in the order of the paper's tables: CLUE, the
Oracle and the two baselines. This is the one list of them: the ``--methods`` option,
the harness and the tables take names, order and descriptions from it; what runs one
episode of each in simulation is :data:`clue.app.methods.RUNNERS`, keyed by the same
names."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Method:
    name: str  # as given to ``--methods`` and used in logs and JSON
    display: str  # as printed in the tables
    description: str  # one line, for help texts and reports


METHODS: tuple[Method, ...] = (
    Method("clue", "CLUE",
           "the closed loop: query, inspect, manipulate and replan until it answers"),
    Method("oracle", "Oracle",
           "CLUE's loop given the task's step-by-step instructions (an upper bound)"),
    Method("nlmaps", "NLMaps",
           "the same map and actions, open loop: one plan trusting the map's top hit"),
    Method("daaam", "DAAAM",
           "map then query: a task-agnostic captioned survey, then one retrieval"),
)
METHOD_NAMES: tuple[str, ...] = tuple(m.name for m in METHODS)


def display_name(method: str) -> str:
    """The name the paper prints, else ``method`` itself."""
    return next((m.display for m in METHODS if m.name == method), method)
