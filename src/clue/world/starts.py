"""Start poses of benchmark episodes: the task's own start, or a small jitter of it.

Repeated episodes of one task (``clue bench tasks --seeds K``) should not replay the
same trajectory frame for frame, so seed k > 0 moves the start a little. The jitter
reads the simulator's true occupancy grid: it is the benchmark setting up the episode
(like placing the robot), not something the robot perceives.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from clue.planning.grid import FREE, Grid2D
from clue.types import ROBOT_RADIUS, Pose2D
from clue.world.scene import Scene

if TYPE_CHECKING:
    from clue.world.sim import SimWorld

MAX_SHIFT_M = 0.3
MAX_TURN_DEG = 20.0
DRAWS = 8  # jitters tried before falling back to the task's own start
_STREAM = 0xC1E5  # keeps this generator apart from other users of the same seed


def scene_start(scene: Scene) -> Pose2D:
    """The start the scene (or task) gives, unperturbed."""
    s = scene.robot_start
    return Pose2D(s.x, s.y, math.radians(s.yaw_deg))


def standable(grid: Grid2D, blocked: NDArray[np.bool_], xy: tuple[float, float]) -> bool:
    """A free cell of ``grid`` outside ``blocked`` (the grid inflated by the robot)."""
    cell = grid.to_cell(xy)
    return grid.inside(cell) and int(grid.data[cell]) == FREE and not bool(blocked[cell])


def jittered_start(scene: Scene, occupancy: Grid2D, seed: int,
                   robot_radius: float = ROBOT_RADIUS, max_shift: float = MAX_SHIFT_M,
                   max_turn_deg: float = MAX_TURN_DEG) -> Pose2D:
    """The scene's start for ``seed`` 0; for ``seed`` k > 0 a deterministic jitter of it
    (up to ``max_shift`` metres, ``max_turn_deg`` degrees), kept only where the robot
    can stand and reach it in a straight line. After :data:`DRAWS` rejected draws the
    unperturbed start."""
    base = scene_start(scene)
    if seed == 0:
        return base
    blocked = occupancy.inflated(robot_radius)
    rng = np.random.default_rng([_STREAM, seed])
    for _ in range(DRAWS):
        r = max_shift * math.sqrt(float(rng.uniform()))  # uniform over the disc
        a = float(rng.uniform(-math.pi, math.pi))
        turn = math.radians(float(rng.uniform(-max_turn_deg, max_turn_deg)))
        x, y = base.x + r * math.cos(a), base.y + r * math.sin(a)
        # The straight segment must be clear too: a jitter never lands behind a thin
        # obstacle, in a pocket the original start does not connect to.
        steps = max(2, math.ceil(r / (occupancy.resolution / 2)) + 1)
        path = [(base.x + (x - base.x) * t, base.y + (y - base.y) * t)
                for t in np.linspace(0.0, 1.0, steps)[1:]]
        if all(standable(occupancy, blocked, p) for p in path):
            yaw = math.atan2(math.sin(base.yaw + turn), math.cos(base.yaw + turn))
            return Pose2D(x, y, yaw)
    return base


def episode_start(world: SimWorld, seed: int) -> Pose2D:
    """:func:`jittered_start` in a simulated world, for the simulated robot's radius."""
    return jittered_start(world.scene, world.occupancy(), seed)
