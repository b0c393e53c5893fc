"""Hypothesis grounding (§4.3): from the robot's own map to places to look.

- :mod:`~clue.grounding.candidates`: a concept in, candidate objects (each one real thing,
  with its extent and a focus point on it), viewpoints that work (reachable, with a clear
  line of sight) and a suggested visiting order out.
- :mod:`~clue.grounding.beyond`: what the map shows towards a frontier.

The episode's state (:mod:`clue.episode.state`) turns these results, and what
inspections report, into observation-graph updates (the paper's ``ToObservation``).
"""

from clue.grounding.candidates import (
    Candidate,
    GroundingConfig,
    GroundingResult,
    Viewpoint,
    ViewpointPlanner,
    ground,
    plan_viewpoints,
)

__all__ = ["Candidate", "GroundingConfig", "GroundingResult", "Viewpoint", "ViewpointPlanner",
           "ground", "plan_viewpoints"]
