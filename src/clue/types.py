"""Plain data that crosses module seams: camera frames, poses, behaviour outcomes.

Conventions used everywhere in CLUE:

* The map frame is right-handed, z up, metres. Yaw is measured in radians from +x
  towards +y.
* Camera frames use the OpenCV optical convention (x right, y down, z forward), and
  ``Frame.cam_to_world`` maps optical-frame points to the map frame.
* Depth is metric distance along the optical axis (z-depth); 0 marks "no return".
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

# The robot is planned as a disc of this radius, in metres, wherever its size matters (the
# map's free space, viewpoints, the simulator's robot, scene checks): Spot's body is about
# 1.1 x 0.5 m. The map's own setting (``map.robot_radius``) starts from it.
ROBOT_RADIUS = 0.35


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of a camera."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    @staticmethod
    def from_fov(width: int, height: int, hfov_deg: float) -> Intrinsics:
        """Square pixels with the given horizontal field of view."""
        fx = (width / 2.0) / np.tan(np.deg2rad(hfov_deg) / 2.0)
        return Intrinsics(fx=fx, fy=fx, cx=(width - 1) / 2.0, cy=(height - 1) / 2.0,
                          width=width, height=height)

    @property
    def vfov_deg(self) -> float:
        return float(np.rad2deg(2.0 * np.arctan((self.height / 2.0) / self.fy)))


@dataclass(frozen=True)
class Pose2D:
    """Planar robot pose in the map frame."""

    x: float
    y: float
    yaw: float = 0.0

    @property
    def xy(self) -> NDArray[np.float64]:
        return np.array([self.x, self.y], dtype=np.float64)

    def __str__(self) -> str:
        return f"({self.x:.2f}, {self.y:.2f}, {np.rad2deg(self.yaw):.0f}°)"


@dataclass
class Frame:
    """One RGB-D capture.

    ``instance`` is filled only by the simulator: per-pixel instance ids that the
    simulator's own sensors (the simulated encoder and VLM) may read. Nothing on the
    robot side (map, policy) may use it.
    """

    rgb: NDArray[np.uint8]  # (H, W, 3)
    depth: NDArray[np.float32]  # (H, W) metres, 0 = no return
    intrinsics: Intrinsics
    cam_to_world: NDArray[np.float64]  # (4, 4)
    timestamp: float = 0.0
    instance: NDArray[np.int32] | None = None  # (H, W), -1 = nothing

    def points_world(self, stride: int = 1) -> tuple[NDArray[np.float32], NDArray[np.intp]]:
        """Back-project valid depth pixels to map-frame points.

        Returns the (n, 3) points and the flat pixel indices they came from, so that
        per-pixel data (features, instance ids) can be gathered alongside.
        """
        w = self.depth.shape[1]
        sub = self.depth[::stride, ::stride]
        ok = sub > 0
        vs, us = np.nonzero(ok)  # row-major, as the pixels are numbered
        vs, us, d = vs * stride, us * stride, sub[ok]
        k = self.intrinsics
        x = (us - k.cx) / k.fx * d
        y = (vs - k.cy) / k.fy * d
        # The rotation as three scaled sums per axis, not a (n, 3) @ (3, 3) matmul:
        # BLAS takes ~3x as long on so thin a product (and wakes its threads for it).
        rot = self.cam_to_world[:3, :3].astype(np.float64)
        trans = self.cam_to_world[:3, 3].astype(np.float64)
        pts = np.empty((len(d), 3), np.float32)
        for i in range(3):
            pts[:, i] = rot[i, 0] * x + rot[i, 1] * y + rot[i, 2] * d + trans[i]
        return pts, (vs * w + us).astype(np.intp)


@dataclass
class Outcome:
    """What a robot behaviour did. Ordinary failures are reported here, not raised."""

    action: str
    success: bool
    reason: str = ""
    distance_m: float = 0.0
    duration_s: float = 0.0
    frames: list[Frame] = field(default_factory=list)
    # How many of ``frames``, from the first, the robot already handed to its frame sink
    # while the behaviour ran (:class:`clue.robot.base.StreamsFrames`): fused then, not
    # again.
    streamed: int = 0

    def summary(self) -> str:
        status = "succeeded" if self.success else f"failed: {self.reason}"
        parts = [f"{self.action} {status}"]
        if self.distance_m:
            parts.append(f"travelled {self.distance_m:.1f} m")
        if self.duration_s:
            parts.append(f"took {self.duration_s:.1f} s")
        if self.success and self.reason:
            parts.append(self.reason)
        return "; ".join(parts)
