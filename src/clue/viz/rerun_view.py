"""The Rerun backend: an episode, a map survey or a query as a Rerun recording.

Importing this module imports ``rerun`` (the optional ``rerun-sdk``, ``pip install
'clue[rerun]'``), so it is imported only through :func:`clue.viz.viewer.rerun_backend`,
which says how to install it when it is missing. Everything is on one timeline, ``step``
for an episode (``frame`` for a survey): step 0 is the look-around before the first
action, and what step *i* did is logged at *i*. Entities (map frame, z up, metres):

- ``world/camera`` (pose and pinhole) with ``rgb``, ``depth`` and ``instance`` images: the
  last frame of each behaviour (all of them would make a recording of hundreds of MB);
- ``world/map/voxels``: the voxel map, coloured by the last query's relevancy (grey before
  any query); ``world/map/occupancy``: occupied cells; ``occupancy``: the grid as an image;
- ``world/graph/{candidates,weak,viewpoints,frontiers,objects}``: labelled graph nodes;
  ``world/graph/tour``: the suggested tour; ``world/robot/path``: where the robot went;
- ``inspection/image``: what the VLM was shown, marker drawn; ``text/{action,hypothesis,
  vlm_reply}``: the step as text.
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Sequence
from contextlib import ExitStack
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import rerun as rr
from numpy.typing import NDArray

from clue.outputs import atomic_path
from clue.planning.grid import FREE, OCCUPIED, Grid2D
from clue.redact import shown
from clue.viz.viewer import ViewerError

if TYPE_CHECKING:
    from clue.episode.recorder import StepRecord
    from clue.episode.state import EpisodeState
    from clue.grounding import GroundingResult
    from clue.mapping.language_map import LanguageMap
    from clue.types import Frame
    from clue.vlm.base import Inspection

MAX_POINTS = 300_000  # voxels per logged map; more are subsampled (the viewer stays quick)
ROLES: dict[str, tuple[str, tuple[int, int, int]]] = {  # graph role -> entity, colour
    "candidate": ("candidates", (255, 140, 0)),
    "weak_candidate": ("weak", (250, 210, 90)),
    "viewpoint": ("viewpoints", (0, 150, 150)),
    "frontier": ("frontiers", (170, 60, 200)),
}


def _text(text: str) -> str:
    """Text for the recording: secrets scrubbed in every encoding, control characters
    visible (a ``.rrd`` is shared and opened elsewhere, like a page)."""
    return shown(text, keep="\n\t")


def relevancy_colors(conf: NDArray[np.floating] | None, n: int) -> NDArray[np.uint8]:
    """(n, 3) colours: viridis of each voxel's relevancy; voxels the query did not score
    (added since) and a map never queried are grey."""
    from matplotlib import colormaps

    out = np.full((n, 3), 150, np.uint8)
    if conf is None or n == 0:
        return out
    m = min(n, len(conf))
    c = np.clip(np.asarray(conf[:m], np.float64), 0.0, 1.0)
    out[:m] = (colormaps["viridis"](c)[:, :3] * 255).astype(np.uint8)
    return out


class RerunRecording:
    """One Rerun recording (to a file and/or a spawned viewer) and how CLUE's things are
    logged to it: frames, the map, the occupancy grid, a query's grounding."""

    def __init__(self, name: str, path: Path | None = None, spawn: bool = False) -> None:
        if spawn and sys.platform.startswith("linux") and not (
                os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            # The viewer would fail to open a window, and every log call would wait on it.
            raise ViewerError("--rerun-spawn needs a display (DISPLAY or WAYLAND_DISPLAY is "
                              "not set); record with --rerun FILE.rrd and open it with "
                              "`rerun FILE.rrd` where there is one")
        self.stream = rec = rr.RecordingStream(f"clue_{name}")
        if spawn:
            rr.spawn(connect=False, recording=rec)
        sinks: list[Any] = []
        # Written under a temporary name, renamed on close: a kill mid-run leaves an
        # older recording of that name as it was.
        self._file = ExitStack()
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            sinks.append(rr.FileSink(str(self._file.enter_context(atomic_path(path)))))
        if spawn:
            sinks.append(rr.GrpcSink())
        rec.set_sinks(*sinks)
        rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)

    def set_time(self, timeline: str, sequence: int) -> None:
        self.stream.set_time(timeline, sequence=sequence)

    def log(self, entity: str, what: Any, static: bool = False) -> None:
        self.stream.log(entity, what, static=static)

    def log_frame(self, frame: Frame) -> None:
        """The camera's pose and pinhole, and its RGB, depth and instance images."""
        k, pose = frame.intrinsics, frame.cam_to_world
        self.log("world/camera", rr.Transform3D(translation=pose[:3, 3], mat3x3=pose[:3, :3]))
        self.log("world/camera", rr.Pinhole(
            image_from_camera=np.array([[k.fx, 0, k.cx], [0, k.fy, k.cy], [0, 0, 1]]),
            width=k.width, height=k.height, camera_xyz=rr.ViewCoordinates.RDF,
            image_plane_distance=0.4))
        self.log("world/camera/rgb", rr.Image(frame.rgb).compress(jpeg_quality=85))
        # millimetres in uint16: half the bytes of float32, finer than the map's voxels
        depth_mm = np.clip(frame.depth * 1000.0, 0, 65535).astype(np.uint16)
        self.log("world/camera/depth", rr.DepthImage(depth_mm, meter=1000.0))
        if frame.instance is not None:  # the simulator's ids; -1 (nothing) becomes 0
            ids = np.clip(frame.instance + 1, 0, 65535).astype(np.uint16)
            self.log("world/camera/instance", rr.SegmentationImage(ids))

    def log_map(self, lmap: LanguageMap, relevancy: NDArray[np.floating] | None = None
                ) -> None:
        """The voxel map (coloured by ``relevancy``) and the occupancy grid."""
        pts = lmap.voxels.centers()
        colors = relevancy_colors(relevancy, len(pts))
        if len(pts) > MAX_POINTS:
            keep = np.linspace(0, len(pts) - 1, MAX_POINTS).astype(np.intp)
            pts, colors = pts[keep], colors[keep]
        self.log("world/map/voxels", rr.Points3D(pts, colors=colors,
                                                 radii=lmap.config.voxel_size / 2))
        self.log_grid(lmap.grid())

    def log_grid(self, grid: Grid2D) -> None:
        """Occupied cells in 3D, and the whole grid as a 2D image."""
        ij = np.argwhere(grid.data == OCCUPIED)
        xy = np.c_[grid.origin[0] + (ij[:, 1] + 0.5) * grid.resolution,
                   grid.origin[1] + (ij[:, 0] + 0.5) * grid.resolution]
        self.log("world/map/occupancy", rr.Points3D(
            np.c_[xy, np.full(len(xy), 0.02)], colors=(60, 60, 60), radii=grid.resolution / 2))
        img = np.full((*grid.shape, 3), 185, np.uint8)  # unknown: grey
        img[grid.data == FREE] = (244, 244, 240)
        img[grid.data == OCCUPIED] = (58, 58, 58)
        self.log("occupancy", rr.Image(img[::-1]))  # row 0 is the grid's bottom (y = origin)

    def log_grounding(self, g: GroundingResult) -> None:
        """Candidates, weak matches, their viewpoints and the tour of one query."""
        for entity, cands, color in (("candidates", g.candidates, ROLES["candidate"][1]),
                                     ("weak", g.weak, ROLES["weak_candidate"][1])):
            self.log(f"world/graph/{entity}", rr.Points3D(
                [c.focus_xyz for c in cands] or np.zeros((0, 3)), colors=color, radii=0.12,
                labels=[_text(f"{c.name} {c.confidence:.2f}") for c in cands]))
        vps = [(c.viewpoint_name, c.viewpoint_xy) for c in [*g.candidates, *g.weak]
               if c.viewpoint_xy is not None]
        self.log("world/graph/viewpoints", rr.Points3D(
            [(xy[0], xy[1], 0.1) for _, xy in vps] or np.zeros((0, 3)),
            colors=ROLES["viewpoint"][1], radii=0.1, labels=[_text(n) for n, _ in vps]))
        by_id = {c.id: c for c in g.candidates}
        stops = [by_id[i].viewpoint_xy or by_id[i].focus_xy for i in g.tour_order if i in by_id]
        self.log_tour(g.robot_xy, stops)

    def log_tour(self, start: Sequence[float], stops: Sequence[Sequence[float]]) -> None:
        line = [(start[0], start[1], 0.1), *[(s[0], s[1], 0.1) for s in stops]]
        self.log("world/graph/tour", rr.LineStrips3D([line] if stops else [],
                                                     colors=(230, 50, 50), radii=0.03))

    def close(self) -> None:
        try:
            self.stream.flush(timeout_sec=10.0)
        except RuntimeError as e:  # a viewer closed mid-run: the episode is not lost for it
            print(f"warning: rerun: {shown(str(e))}", file=sys.stderr)
        self.stream.disconnect()
        self._file.close()  # the file is whole: it takes its name


class RerunEpisodeView:
    """:class:`~clue.episode.recorder.EpisodeView` that logs to a Rerun recording."""

    def __init__(self, path: Path | None = None, spawn: bool = False) -> None:
        self.rec = RerunRecording("episode", path, spawn)
        self.state: EpisodeState | None = None
        self.relevancy: NDArray[np.float32] | None = None
        self.path: list[tuple[float, float, float]] = []
        self.rec.set_time("step", 0)

    def start(self, task: str, state: EpisodeState) -> None:
        self.state = state
        self.rec.log("text/task", rr.TextDocument(_text(task)), static=True)

    def frames(self, frames: Sequence[Frame]) -> None:
        for f in frames:
            p = f.cam_to_world[:3, 3]
            self.path.append((float(p[0]), float(p[1]), 0.05))
        self.rec.log_frame(frames[-1])

    def grounding(self, result: GroundingResult) -> None:
        self.relevancy = result.query.confidence if result.query is not None else None

    def inspection(self, frame: Frame, marker: tuple[float, float] | None, question: str,
                   reply: Inspection) -> None:
        from clue.vlm.marker import draw_marker

        rgb = draw_marker(frame.rgb, marker) if marker is not None else frame.rgb
        self.rec.log("inspection/image", rr.Image(rgb).compress(jpeg_quality=90))
        self.rec.log("text/vlm_reply", rr.TextDocument(_text(
            f"Q: {question}\nmarker: {marker} (on {reply.marker_on})\n\n{reply.text}")))

    def step(self, record: StepRecord) -> None:
        rec = self.rec
        rec.set_time("step", record.step)
        head = "REJECTED " if record.rejected else ""
        rec.log("text/action", rr.TextDocument(_text(
            f"{head}{record.action}\n\n{record.result}")))
        # plain text, not markdown: a model's words must not become links or images
        rec.log("text/hypothesis", rr.TextDocument(_text(
            json.dumps(record.hypothesis, indent=2))))
        if self.path:
            rec.log("world/robot/path", rr.LineStrips3D([self.path], colors=(220, 20, 60),
                                                        radii=0.03))
        x, y = record.robot_xy
        rec.log("world/robot/position", rr.Points3D([(x, y, 0.1)], colors=(220, 20, 60),
                                                    radii=0.18, labels=["robot"]))
        if self.state is not None:
            rec.log_map(self.state.lmap, self.relevancy)
            self._graph(np.array([x, y]))
        rec.set_time("step", record.step + 1)  # what comes next is the next step's

    def _graph(self, robot_xy: NDArray[np.float64]) -> None:
        assert self.state is not None
        graph = self.state.graph
        groups: dict[str, tuple[list[tuple[float, float, float]], list[str],
                                tuple[int, int, int]]] = {
            entity: ([], [], color) for entity, color in ROLES.values()}
        groups["objects"] = ([], [], (70, 110, 220))
        for n in graph:
            if n.role == "person":
                continue
            entity = ROLES.get(n.role or "place",
                               ("objects" if n.kind == "object" else "", (0, 0, 0)))[0]
            if not entity:
                continue
            z = n.focus[2] if n.focus is not None else 0.1
            groups[entity][0].append((n.xy[0], n.xy[1], z))
            groups[entity][1].append(_text(f"{n.name} ({n.status})" if n.status else n.name))
        for entity, (pts, labels, color) in groups.items():
            self.rec.log(f"world/graph/{entity}", rr.Points3D(
                pts or np.zeros((0, 3)), labels=labels, colors=color, radii=0.12))
        legs = self.state.tour(robot_xy)
        self.rec.log_tour((float(robot_xy[0]), float(robot_xy[1])),
                          [graph[leg.node].xy for leg in legs if leg.node in graph])

    def close(self) -> None:
        self.rec.close()
