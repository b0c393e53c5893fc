"""Recorded RGB-D: TUM RGB-D folders and ROS 1 / ROS 2 bags, read into CLUE frames and
written from a simulated survey (``clue world record``).

Camera conventions. A :class:`~clue.types.Frame`'s ``cam_to_world`` maps points of the
OpenCV optical frame (x right, y down, z forward) to the map frame (right-handed, z up,
metres). Both recorded formats use that same optical convention for the camera, so no
axis change is made:

* ROS (REP 103): an image's ``header.frame_id`` is the camera's *optical* frame
  (``*_optical_frame``: z forward, x right, y down). ``/tf`` transforms (and
  ``nav_msgs/Odometry`` poses) map child-frame points to the parent frame, so the chain
  fixed frame -> ... -> optical frame composed is ``cam_to_world``. Pass the optical
  frame, not a body frame such as ``camera_link`` (x forward, z up), as
  ``--camera-frame``.
* TUM RGB-D: ``groundtruth.txt`` gives ``timestamp tx ty tz qx qy qz qw``, the pose of
  the colour camera's optical centre in the world frame (Hamilton quaternion, scalar
  last): that pose is ``cam_to_world``.

The world (fixed) frame of a recording becomes CLUE's map frame, so it must be z up with
the floor at z = 0 (as ``map`` and ``odom`` frames of ground robots are); the occupancy
grid reads the floor and obstacles from heights.

Depth is metric z-depth, 0 = no return: TUM stores 16-bit PNGs at 5000 per metre (0.2 mm
steps, at most 13.1 m); ROS depth images are ``16UC1`` in millimetres or ``32FC1`` in
metres (REP 118).

Nothing here reads the simulator's ground truth. A recording of a simulated survey may
carry the simulator's instance masks (an extra 16-bit image per frame): they are sensor
output of the simulated camera, read back into ``Frame.instance`` for the simulated
encoder only, exactly as the live simulator hands them over.
"""

from __future__ import annotations


class RecordingError(ValueError):
    """A recording that cannot be read: names the file (and line) or topic and why."""


DEFAULT_MAX_DT = 0.02  # s: the TUM tools' default for associating streams


__all__ = ["DEFAULT_MAX_DT", "RecordingError"]
