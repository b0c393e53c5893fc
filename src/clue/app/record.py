"""``clue world record``: the survey that ``clue map build ENV`` runs, written to a
recording (a TUM RGB-D folder, a ROS 1 or a ROS 2 bag) instead of fused into a map,
so that maps from recordings can be built, compared and tested against a real file.

Every frame is written with its colour, depth, intrinsics, camera pose and stamp (the
simulated clock, in seconds from the start); frames the robot captured at the same
instant (the end of a move and the start of the look-around that follows) are spaced
1 ms apart, so each has a stamp of its own. The simulator's instance masks go along
(an extra 16-bit image per frame) for the simulated encoder, which reads them as it
does live.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Protocol

from clue.outputs import atomic_path
from clue.types import Frame, Outcome

Format = Literal["tum", "rosbag1", "rosbag2"]
FORMATS: tuple[Format, ...] = ("tum", "rosbag1", "rosbag2")
MIN_STEP_S = 1e-3


class RecordError(ValueError):
    """An output that cannot be recorded to (names the path and why)."""


def pick_format(out: Path, fmt: str | None) -> Format:
    """``--format`` when given; else ``.bag`` means a ROS 1 bag and anything else a TUM
    folder (a ROS 2 bag is a folder too: ask for it with ``--format rosbag2``)."""
    if fmt is not None:
        if fmt not in FORMATS:
            raise RecordError(f"--format {fmt!r}: one of {', '.join(FORMATS)}")
        return fmt
    return "rosbag1" if out.suffix.lower() == ".bag" else "tum"


class _Writer(Protocol):
    frames: int

    def write(self, frame: Frame, stamp: float) -> None: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class RecordStats:
    format: Format
    frames: int
    waypoints: int
    reached: int
    duration_s: float
    too_far: int  # depth returns beyond the format's range, written as none


def _check_out(out: Path, fmt: Format) -> None:
    if fmt == "rosbag1":
        if out.exists():
            raise RecordError(f"--out {out}: exists; a bag is written to a new file")
        if out.suffix.lower() != ".bag":
            raise RecordError(f"--out {out}: a ROS 1 bag's name ends in .bag")
    elif out.exists() and (not out.is_dir() or any(out.iterdir())):
        what = "a TUM folder" if fmt == "tum" else "a ROS 2 bag (a folder)"
        raise RecordError(f"--out {out}: exists and is not an empty folder; {what} is "
                          "written to a new folder")
    if fmt == "rosbag2" and out.is_dir():
        out.rmdir()  # the rosbag2 writer makes the folder itself and refuses one that exists
    for up in out.parents:
        if up.exists():
            if not up.is_dir():
                raise RecordError(f"--out {out}: {up} is a file, not a folder")
            break
    out.parent.mkdir(parents=True, exist_ok=True)


class _Sink:
    """Takes the survey's outcomes as a map would, and writes their frames."""

    def __init__(self, writer: _Writer) -> None:
        self.writer = writer
        self.last = -float("inf")

    def add_outcome(self, outcome: Outcome) -> int:
        for f in outcome.frames:
            self.last = max(f.timestamp, self.last + MIN_STEP_S)
            self.writer.write(f, self.last)
        return len(outcome.frames)


def record_survey(env: str, out: Path, fmt: Format, spacing: float | None = None,
                  on_outcome: Callable[[Outcome, int, int], None] | None = None
                  ) -> RecordStats:
    """Run ``clue map build``'s survey in ``env`` and write every frame to ``out``."""
    from clue.mapping.survey import survey
    from clue.robot.sim import SimRobot
    from clue.world.scene import resolve_scene
    from clue.world.sim import SimWorld

    scene = resolve_scene(env)
    _check_out(out, fmt)
    writer: _Writer
    # Written under a temporary name and renamed when whole: a kill or Ctrl-C mid-survey
    # leaves no half recording under the name asked for.
    with atomic_path(out) as tmp:
        if fmt == "tum":
            from clue.recordings.tum import TumWriter

            writer = TumWriter(tmp, {"scene": scene.name, "recorded_by": "clue world record"})
        else:
            from clue.recordings.rosbag import BagWriter

            writer = BagWriter(tmp, 1 if fmt == "rosbag1" else 2)
        sink = _Sink(writer)
        try:
            with SimWorld(scene) as world:
                robot = SimRobot(world)
                stats = survey(robot, sink, world.occupancy(), spacing=spacing,
                               on_outcome=on_outcome)
        finally:
            writer.close()
    return RecordStats(fmt, writer.frames, stats.waypoints, stats.reached,
                       max(sink.last, 0.0), getattr(writer, "too_far", 0))
