"""``clue bench perf``: performance figures of the simulator (and, when present, the map).

Each function returns flat ``{key: number}``; the command merges them into one JSON
object. Figures are medians over repeats after a warm-up, on whatever machine runs it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
from scipy import ndimage

from clue.planning.astar import astar
from clue.types import ROBOT_RADIUS, Pose2D
from clue.world.scene import resolve_scene
from clue.world.sim import CameraConfig, SimWorld


def _render_fps(env: str, width: int, height: int, frames: int = 200) -> float:
    scene = resolve_scene(env)
    with SimWorld(scene, CameraConfig(width=width, height=height)) as world:
        s = scene.robot_start
        poses = [Pose2D(s.x, s.y, k * math.tau / 12) for k in range(12)]
        for p in poses:  # warm-up: context creation, first uploads
            world.render(p)
        t0 = time.perf_counter()
        for i in range(frames):
            world.render(poses[i % len(poses)])
        return frames / (time.perf_counter() - t0)


def cross_map_cells(blocked: np.ndarray) -> tuple[tuple[int, int], tuple[int, int]]:
    """Two far-apart cells of the largest free component (opposite corners of it)."""
    lab, n = ndimage.label(~blocked)
    if n == 0:
        raise ValueError("the grid has no free cell")
    sizes = ndimage.sum(np.ones_like(lab), lab, index=np.arange(1, n + 1))
    ys, xs = np.nonzero(lab == int(np.argmax(sizes)) + 1)
    a, b = int(np.argmin(xs + ys)), int(np.argmax(xs + ys))
    return (int(ys[a]), int(xs[a])), (int(ys[b]), int(xs[b]))


def world_perf(repeats: int = 5) -> dict[str, float | bool]:
    out: dict[str, float | bool] = {
        "render_fps_320x240": round(_render_fps("lab", 320, 240), 1),
        "render_fps_640x480": round(_render_fps("lab", 640, 480, frames=100), 1),
    }
    world = SimWorld(resolve_scene("outdoor"))
    blocked = world.occupancy().inflated(ROBOT_RADIUS)
    start, goal = cross_map_cells(blocked)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        path = astar(blocked, start, goal)
        times.append(time.perf_counter() - t0)
        if path is None:
            raise RuntimeError("no cross-map path on the outdoor grid")
    out["astar_ms_outdoor"] = round(1000 * float(np.median(times)), 2)
    out["astar_cells_outdoor"] = int(blocked.size)
    return out


def perf_sections() -> list[Callable[[], dict[str, float | bool]]]:
    """The perf sections available in this install, in output order."""
    from clue.bench.perf_map import encoder_perf, map_perf

    return [world_perf, map_perf, encoder_perf]
