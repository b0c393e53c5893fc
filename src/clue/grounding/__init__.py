"""Hypothesis grounding (§4.3) and its ``ToObservation``.

- :mod:`~clue.grounding.candidates`: a concept in, candidate objects (each one real thing,
  with its extent and a focus point on it), viewpoints that work (reachable, with a clear
  line of sight) and a suggested visiting order out.
- :mod:`~clue.episode.state`: those results, and what inspections report, turned into
  observation-graph updates: one node per object, never a twin, names that stay stable.
"""

from clue.grounding.candidates import (
    Candidate,
    GroundingConfig,
    GroundingResult,
    ViewpointPlanner,
    ground,
    plan_viewpoints,
)

__all__ = ["Candidate", "GroundingConfig", "GroundingResult", "ViewpointPlanner", "ground",
           "plan_viewpoints"]
