"""``clue map build --tum DIR`` / ``--rosbag BAG``: a map from a recording, fused frame
by frame with :meth:`LanguageMap.add_frame`, the code live mapping uses.

The map and its encoder come from the config through :func:`clue.config.build.make_map`, as a
surveyed map's do (``--set map.voxel_size=...`` applies alike). The encoder is the
user's choice: ``--clip DIR`` (``encoder.name``/``encoder.path``) for a real recording,
or the simulated encoder of the scene ENV for a recording of a simulated survey
(``clue world record``), which then needs the instance masks that recording carries.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from clue.recordings import RecordingError
from clue.recordings.common import ReadStats

if TYPE_CHECKING:
    from clue.config import ClueConfig
    from clue.mapping.encoders.base import Encoder
    from clue.mapping.language_map import LanguageMap
    from clue.recordings.rosbag import BagRecording
    from clue.recordings.tum import TumRecording
    from clue.types import Frame
    from clue.viz.rerun_view import RerunRecording


@dataclass(frozen=True)
class BagOptions:
    color_topic: str
    depth_topic: str | None
    info_topic: str
    fixed_frame: str
    camera_frame: str | None
    odom: str | None


def open_recording(tum: Path | None, rosbag: Path | None, max_dt: float,
                   intrinsics: str | None = None, bag: BagOptions | None = None
                   ) -> TumRecording | BagRecording:
    """The recording named by ``--tum`` or ``--rosbag`` (exactly one), checked."""
    if (tum is None) == (rosbag is None):
        raise RecordingError("give one recording: --tum DIR or --rosbag BAG")
    if not (0 < max_dt <= 10):
        raise RecordingError(f"--max-dt {max_dt:g}: seconds, above 0 and at most 10")
    if tum is not None:
        from clue.recordings.tum import TumRecording

        return TumRecording(tum, intrinsics=intrinsics, max_dt=max_dt)
    from clue.recordings.rosbag import COLOR_TOPIC, INFO_TOPIC, BagRecording

    assert rosbag is not None
    if intrinsics is not None:
        raise RecordingError("--intrinsics is for TUM folders; a bag's intrinsics come from "
                             "its camera_info topic (--info-topic)")
    b = bag or BagOptions(COLOR_TOPIC, None, INFO_TOPIC, "map", None, None)
    return BagRecording(rosbag, color_topic=b.color_topic, depth_topic=b.depth_topic,
                        info_topic=b.info_topic, fixed_frame=b.fixed_frame,
                        camera_frame=b.camera_frame, odom_topic=b.odom, max_dt=max_dt)


def fuse_recording(lmap: LanguageMap, rec: TumRecording | BagRecording,
                   on_frame: Callable[[Frame, int], None] | None = None) -> ReadStats:
    """Fuse every frame of ``rec`` into ``lmap``; the reader's tally of used and
    skipped frames. A recording with no usable frame is an error that says why."""
    from clue.mapping.encoders.base import FrameMismatch

    size = max(1, int(lmap.encoder.batch))  # encoder.batch frames per forward pass
    chunk: list[Frame] = []
    done = 0

    def where(frames: list[Frame]) -> str:
        t = frames[0].timestamp
        return f"frame at {t:.3f} s" if len(frames) == 1 else \
            f"the {len(frames)} frames from {t:.3f} s"

    def fuse() -> None:
        nonlocal done
        frame = chunk[0]
        try:
            lmap.add_frames(chunk)
        except FrameMismatch:  # the simulated encoder: what the frame lacks for it
            why = ("carries no instance masks; the simulated encoder needs the ones a "
                   "recording of a simulated survey (clue world record) carries; for "
                   "a real recording pass --clip DIR" if frame.instance is None else
                   "has instance ids the scene does not know: it was recorded in "
                   "another scene than ENV")
            raise RecordingError(f"{rec.describe()}: {where(chunk)} {why}") from None
        except ValueError as e:  # a grid or voxel range the poses would overrun, ...
            raise RecordingError(f"{rec.describe()}: {where(chunk)}: {e}") from None
        for f in chunk:
            done += 1
            if on_frame is not None:
                on_frame(f, done)
        chunk.clear()

    for frame in rec.frames():
        chunk.append(frame)
        if len(chunk) == size:
            fuse()
    if chunk:
        fuse()
    s = rec.stats
    if s.frames == 0:
        raise RecordingError(f"{rec.describe()}: no usable frame ({s.summary(rec.max_dt)}); "
                             "check the pose source (--fixed-frame, --camera-frame, --odom) "
                             "or widen --max-dt")
    if s.skipped > s.images / 2:
        raise RecordingError(f"{rec.describe()}: most frames are unusable "
                             f"({s.summary(rec.max_dt)}); check the pose source "
                             "(--fixed-frame, --camera-frame, --odom), the depth topic, or "
                             "widen --max-dt")
    return s


def map_from_recording(env: str | None, out: Path, rec: TumRecording | BagRecording,
                       config: ClueConfig, encoder: Encoder | None = None,
                       quiet: bool = False, rerun: RerunRecording | None = None) -> str:
    """Build and save the map of ``rec`` (``clue map build``'s recording branch); the
    summary line to print. The map comes from :func:`clue.config.build.make_map` with
    ``config`` (its ``map.*`` settings, and the config in the file's header), as a
    surveyed map does. The encoder is the config's: a real one (``encoder.name``, e.g.
    ``--clip DIR``; ``encoder`` when the caller loaded it already), or the simulated
    encoder of the scene ``env`` (a recording of a simulated survey), whose camera range
    and grid resolution then fill the unset ``map`` settings as they do live."""
    from contextlib import ExitStack

    from rich.console import Console
    from rich.progress import Progress, TextColumn

    from clue.config.build import make_map

    with ExitStack() as stack:
        if config.encoder.name != "sim":
            if env is not None:
                raise RecordingError(f"with the {config.encoder.name!r} encoder (--clip DIR or "
                                     "encoder.name) the model encodes the frames: leave ENV "
                                     "out (it names the simulated scene, for the simulated "
                                     "encoder)")
            lmap = make_map(None, config, encoder)
        elif env is None:
            raise RecordingError("how should the frames be encoded? pass --clip DIR (a CLIP "
                                 "model folder) for a real recording, or ENV (the simulated "
                                 "scene it was recorded in) for the simulated encoder")
        else:
            from clue.world.scene import resolve_scene
            from clue.world.sim import SimWorld

            scene = resolve_scene(env)
            named = getattr(rec, "scene", None)  # what clue world record wrote down
            if named is not None and named != scene.name:
                raise RecordingError(f"{rec.describe()} is a recording of the scene "
                                     f"{named!r}, not of {scene.name!r} (ENV {env}): the "
                                     "simulated encoder would read it against the wrong "
                                     f"objects; pass the scene {named!r} as ENV")
            # a simulated sensor: the encoder reads the scene's truth, as it does live
            world = stack.enter_context(SimWorld(scene))
            lmap = make_map(world, config, encoder)
        bar = stack.enter_context(Progress(TextColumn("[bold]fusing[/] {task.fields[n]} frames"),
                                           console=Console(stderr=True), disable=quiet,
                                           transient=True))
        job = bar.add_task("fuse", total=None, n=0)

        def heard(frame: Frame, n: int) -> None:
            bar.update(job, n=n)
            if rerun is not None:
                rerun.set_time("frame", sequence=n)
                rerun.log_frame(frame)
                if n % 10 == 0:
                    rerun.log_map(lmap)

        stats = fuse_recording(lmap, rec, heard)
    if rerun is not None:
        rerun.log_map(lmap)
        rerun.close()
    lmap.save(out)
    notes = "".join(f"; note: {n}" for n in getattr(rec, "notes", []))
    return (f"{rec.describe()}: {stats.summary(rec.max_dt)} fused, {len(lmap.voxels)} voxels, "
            f"{lmap.encoder.name} encoder, {out.stat().st_size / 1e6:.1f} MB -> {out}{notes}")
