"""The robot seam: what CLUE asks of any robot, simulated or real.

Every behaviour returns an :class:`~clue.types.Outcome` (success, distance, duration,
why it failed, frames captured on the way) instead of raising for ordinary failures,
so the policy can read the failure as an observation and replan; a robot that cannot be
driven at all raises :class:`RobotError`. Backends: the simulated robot
(:mod:`clue.robot.sim`) and a ROS robot over rosbridge (:mod:`clue.robot.rosbridge`);
another robot adapter (e.g. Spot with its own SDK) implements the same methods.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from clue.types import Frame, Outcome, Pose2D


class Robot(Protocol):
    def pose(self) -> Pose2D:
        """Current pose from odometry (assumed reliable, as in the paper)."""
        ...

    def capture(self) -> Frame:
        """One RGB-D frame from the current pose."""
        ...

    def look_around(self) -> Outcome:
        """Turn in place through 360°, capturing frames."""
        ...

    def goto(self, xy: NDArray[np.float64], face: NDArray[np.float64] | None = None) -> Outcome:
        """Drive to ``xy`` (capturing frames on the way); end facing ``face`` if given."""
        ...

    def face(self, xy: NDArray[np.float64]) -> Outcome:
        """Turn in place towards (x, y); given (x, y, z), also look down at it."""
        ...

    def grasp(self, target: NDArray[np.float64]) -> Outcome:
        """Pick up the object at a map-frame point (x, y[, z])."""
        ...

    def place(self, target: NDArray[np.float64]) -> Outcome:
        """Put the held object down at a map-frame point (x, y)."""
        ...

    def holding(self) -> bool:
        """Whether the hand holds something."""
        ...


@runtime_checkable
class StreamsFrames(Protocol):
    """A robot whose frames arrive while a behaviour runs (a real robot's camera during
    a drive): set ``frame_sink`` and each frame is handed to it, in order, as soon as it
    is whole, on the thread that waits for the behaviour, so the map grows while the
    robot moves instead of after. The outcome still lists every frame, and its
    ``streamed`` says how many of them, from the first, the sink was given."""

    frame_sink: Callable[[Frame], object] | None


class RobotError(RuntimeError):
    """The robot cannot be driven at all: no connection, a sensor that has gone silent,
    a goal that could not be stopped. Unlike an ordinary failure (an :class:`Outcome`
    with ``success=False``, which the policy reads and replans from), this ends the
    episode as a recorded failure; the message names what failed and what to check."""
