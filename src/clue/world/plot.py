"""Top-down pictures of a scene (plan view) and of camera frames."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrow, Rectangle
from matplotlib.patches import Polygon as MplPolygon

from clue.outputs import save_figure
from clue.types import Frame
from clue.world.scene import Scene, object_footprint


def draw_plan(ax: Axes, scene: Scene, labels: bool = True, alpha: float = 1.0) -> None:
    """Areas, walls, object footprints (with names) and the robot start on ``ax``."""
    x0, y0, x1, y1 = scene.bounds
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, color=scene.surfaces.floor_color,
                           alpha=0.5 * alpha, zorder=0))
    for a in scene.areas:
        ax0, ay0, ax1, ay1 = a.rect
        ax.add_patch(Rectangle((ax0, ay0), ax1 - ax0, ay1 - ay0,
                               color=a.color or scene.surfaces.floor_color,
                               alpha=0.6 * alpha, zorder=0.5, lw=0))
        ax.text((ax0 + ax1) / 2, ay1 - 0.2, a.name.replace("_", " "), ha="center", va="top",
                fontsize=6, color="dimgray", style="italic", zorder=1)
    for w in scene.walls:
        ax.add_patch(MplPolygon(np.asarray(w.footprint().exterior.coords), closed=True,
                                color="#333333", alpha=alpha, zorder=2))
    fs = 5 if len(scene.objects) > 30 else 6
    for o in scene.objects:
        fp = object_footprint(o)
        geoms = getattr(fp, "geoms", [fp])
        for g in geoms:
            ax.add_patch(MplPolygon(np.asarray(g.exterior.coords), closed=True,
                                    facecolor=o.color, edgecolor="black", lw=0.4,
                                    alpha=(0.45 if o.covers else 0.9) * alpha, zorder=3))
        if labels:
            c = fp.centroid
            ax.text(c.x, c.y, o.name, fontsize=fs, ha="center", va="center", zorder=6,
                    bbox={"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.6, "lw": 0})
    s = scene.robot_start
    yaw = math.radians(s.yaw_deg)
    ax.add_patch(FancyArrow(s.x, s.y, 0.6 * math.cos(yaw), 0.6 * math.sin(yaw), width=0.12,
                            color="crimson", zorder=7))
    ax.text(s.x, s.y - 0.35, "start", color="crimson", fontsize=6, ha="center", va="top",
            zorder=7)
    ax.set_xlim(x0 - 0.5, x1 + 0.5)
    ax.set_ylim(y0 - 0.5, y1 + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def plan_figure(scene: Scene) -> Figure:
    x0, y0, x1, y1 = scene.bounds
    w = 10.0
    h = max(4.0, w * (y1 - y0) / (x1 - x0) + 0.8)
    fig, ax = plt.subplots(figsize=(w, h), dpi=130)
    draw_plan(ax, scene)
    import textwrap

    title = f"{scene.name}: {scene.description or ''} ({scene.area_m2:.0f} m², " \
            f"{len(scene.objects)} objects)"
    ax.set_title("\n".join(textwrap.wrap(title, 140)), fontsize=8)
    fig.tight_layout()
    return fig


def save_plan(scene: Scene, out: Path) -> None:
    save_figure(plan_figure(scene), out)


def save_views(frame: Frame, names: list[str], out: Path, title: str = "") -> None:
    """RGB, depth and instance images side by side, instances labelled by name."""
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.2), dpi=110)
    axs[0].imshow(frame.rgb)
    axs[0].set_title("RGB")
    d = np.where(frame.depth > 0, frame.depth, np.nan)
    im = axs[1].imshow(d, cmap="viridis")
    axs[1].set_title("depth (m)")
    fig.colorbar(im, ax=axs[1], fraction=0.035)
    inst = frame.instance if frame.instance is not None else np.full(frame.depth.shape, -1)
    rng = np.random.default_rng(0)
    palette = rng.uniform(0.15, 1.0, size=(max(len(names), 1) + 1, 3))
    palette[0] = 0.0
    axs[2].imshow(palette[np.clip(inst + 1, 0, len(palette) - 1)])
    axs[2].set_title("instances")
    for iid in np.unique(inst):
        if iid < 2 or iid >= len(names):  # floor, wall and none are not labelled
            continue
        ys, xs = np.nonzero(inst == iid)
        if len(xs) < 30:
            continue
        axs[2].text(float(np.median(xs)), float(np.median(ys)), names[iid], fontsize=6,
                    ha="center", va="center",
                    bbox={"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.7, "lw": 0})
    for a in axs:
        a.set_xticks([])
        a.set_yticks([])
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out)
