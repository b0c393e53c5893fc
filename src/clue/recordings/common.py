"""What both readers share: the tally of frames read and skipped, intrinsics options."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from clue.recordings import RecordingError
from clue.types import Intrinsics

MAX_FOCAL_PER_PX = 20.0  # fx / image side: 20 is a 3 degree field of view, 1/20 ~180


@dataclass
class ReadStats:
    """Colour images seen, frames made of them, and why the others were skipped."""

    images: int = 0
    frames: int = 0
    no_depth: int = 0  # no depth image within max_dt of the colour image
    no_pose: int = 0  # no pose within max_dt
    nearest_pose_gap: list[float] = field(default_factory=list)  # of the no_pose frames

    @property
    def skipped(self) -> int:
        return self.no_depth + self.no_pose

    def summary(self, max_dt: float) -> str:
        if not self.skipped:
            return f"{self.frames}/{self.images} frames"
        parts = []
        if self.no_depth:
            parts.append(f"{self.no_depth} without a depth image")
        if self.no_pose:
            parts.append(f"{self.no_pose} without a pose (nearest "
                         f"{min(self.nearest_pose_gap):.3g} s away)")
        return (f"{self.frames}/{self.images} frames; skipped {' and '.join(parts)} "
                f"within {max_dt:g} s")


def parse_intrinsics(text: str, width: int, height: int, where: str) -> Intrinsics:
    """``fx,fy,cx,cy`` in pixels."""
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        raise RecordingError(f"{where}: expected fx,fy,cx,cy (numbers), got {text!r}") from None
    return intrinsics_from(vals, width, height, where)


def intrinsics_from(vals: list[float], width: int, height: int, where: str) -> Intrinsics:
    if len(vals) != 4 or not all(math.isfinite(v) for v in vals):
        raise RecordingError(f"{where}: expected four finite numbers fx, fy, cx, cy, "
                             f"got {vals}")
    fx, fy, cx, cy = vals
    if fx <= 0 or fy <= 0:
        raise RecordingError(f"{where}: focal lengths must be positive, got fx={fx}, fy={fy}")
    side = max(width, height)
    if side > 0:  # known once an image is read (an --intrinsics typo is checked at once)
        if max(fx, fy) > MAX_FOCAL_PER_PX * side or min(fx, fy) < side / MAX_FOCAL_PER_PX:
            raise RecordingError(f"{where}: implausible focal lengths fx={fx:g}, fy={fy:g} px "
                                 f"for {width}x{height} px images (a field of view under 3 "
                                 "degrees or near 180; intrinsics of another camera or "
                                 "resolution?)")
        if not (-width <= cx <= 2 * width and -height <= cy <= 2 * height):
            raise RecordingError(f"{where}: implausible principal point cx={cx:g}, cy={cy:g} "
                                 f"px for {width}x{height} px images (it lies near the "
                                 "image's centre)")
    return Intrinsics(fx=fx, fy=fy, cx=cx, cy=cy, width=width, height=height)
