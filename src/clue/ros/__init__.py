"""ROS conventions without a ROS install: transforms over time (``/tf`` as tf2 keeps
them), image messages (raw and compressed) and the plain JSON shapes of the messages
CLUE exchanges over rosbridge. Used by the recordings readers (bags), the robot over
rosbridge and the served simulator alike, so a bag and a live robot are read the same way.

Nothing here reads the simulator's ground truth.
"""

from __future__ import annotations


class RosDataError(ValueError):
    """A ROS message or transform tree that cannot be used: says which and why."""


__all__ = ["RosDataError"]
