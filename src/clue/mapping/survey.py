"""A fixed survey route for building a map of a whole scene (``clue map build`` and
the map-quality benchmark): a lattice of waypoints over the free space, visited in the
shortest order, looking around at each.

The route is derived from any free grid (the simulator's true one, for a repeatable
benchmark), never hand-placed per scene.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.ndimage import label
from scipy.spatial import cKDTree

from clue.planning.grid import FREE, Grid2D
from clue.planning.tour import plan_tour
from clue.robot.base import Robot
from clue.types import ROBOT_RADIUS, Outcome


class OutcomeSink(Protocol):
    """Where a survey's frames go: a :class:`~clue.mapping.language_map.LanguageMap`
    fuses them; ``clue world record`` writes them to a recording."""

    def add_outcome(self, outcome: Outcome) -> int: ...


@dataclass(frozen=True)
class SurveyStats:
    waypoints: int
    reached: int
    frames: int
    distance_m: float


def reachable_cells(grid: Grid2D, start_xy: ArrayLike, robot_radius: float = ROBOT_RADIUS
                    ) -> NDArray[np.float64]:
    """Centres ``(k, 2)`` of the free cells a robot of ``robot_radius`` can stand on and
    reach from ``start_xy`` (none when it cannot stand there)."""
    clear = ~grid.inflated(robot_radius) & (grid.data == FREE)
    labels, _ = label(clear, structure=np.ones((3, 3), bool))
    sy, sx = grid.to_cell(np.asarray(start_xy, np.float64)[:2])
    if not grid.inside((sy, sx)) or labels[sy, sx] == 0:
        return np.zeros((0, 2))
    cells = np.argwhere(labels == labels[sy, sx])
    return np.c_[grid.origin[0] + (cells[:, 1] + 0.5) * grid.resolution,
                 grid.origin[1] + (cells[:, 0] + 0.5) * grid.resolution]


def survey_waypoints(grid: Grid2D, start_xy: ArrayLike, spacing: float | None = None,
                     robot_radius: float = ROBOT_RADIUS) -> NDArray[np.float64]:
    """Lattice points ``spacing`` apart, each snapped to the nearest cell the robot
    can stand on and reach from ``start_xy``; near-duplicates dropped; returned in
    shortest-tour order from the start, ``(k, 2)``. The default spacing gives about
    a dozen waypoints (at least 3 m apart) whatever the size of the scene."""
    start = np.asarray(start_xy, np.float64)[:2]
    xy = reachable_cells(grid, start, robot_radius)
    if len(xy) == 0:
        return np.zeros((0, 2))
    if spacing is None:
        spacing = max(3.0, float(np.sqrt(len(xy) * grid.resolution**2 / 12)))
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    gx = np.arange(lo[0] + spacing / 2, hi[0] + 1e-9, spacing)
    gy = np.arange(lo[1] + spacing / 2, hi[1] + 1e-9, spacing)
    lattice = np.stack(np.meshgrid(gx, gy), axis=-1).reshape(-1, 2)
    dist, near = cKDTree(xy).query(lattice)
    # Keep lattice points with free space within half a spacing (not deep in walls).
    snapped = xy[near[dist <= spacing / 2]]
    keep: list[NDArray[np.float64]] = []
    for p in snapped:  # a few dozen points at most
        if all(np.linalg.norm(p - q) >= spacing / 2 for q in keep):
            keep.append(p)
    if not keep:
        return np.zeros((0, 2))
    pts = np.array(keep)
    return pts[plan_tour(start, pts).order]


def survey(robot: Robot, lmap: OutcomeSink, grid: Grid2D,
           spacing: float | None = None,
           on_outcome: Callable[[Outcome, int, int], None] | None = None) -> SurveyStats:
    """Look around, then visit every waypoint and look around there, fusing all frames
    (those captured on the way too). ``on_outcome(outcome, waypoint, waypoints)`` hears
    of each behaviour once its frames are fused (a progress bar, a recording)."""
    wps = survey_waypoints(grid, robot.pose().xy, spacing)

    def run(out: Outcome, i: int) -> int:
        n = lmap.add_outcome(out)
        if on_outcome is not None:
            on_outcome(out, i, len(wps))
        return n

    frames = run(robot.look_around(), 0)
    reached, dist = 0, 0.0
    for i, wp in enumerate(wps, 1):
        out = robot.goto(wp)
        frames += run(out, i)
        if out.success:
            reached += 1
            dist += out.distance_m
            frames += run(robot.look_around(), i)
    return SurveyStats(len(wps), reached, frames, dist)
