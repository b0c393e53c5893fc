"""A top-down picture of an episode: what the robot mapped, where it went, which
candidates it found, inspected and ruled out, and what it answered."""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from clue.episode.recorder import EpisodeResult
from clue.outputs import save_figure
from clue.planning.grid import Grid2D
from clue.redact import shown
from clue.world.plot import draw_plan
from clue.world.scene import Scene


def _short(text: str, n: int = 110) -> str:
    """Model text for the title: cut, secrets scrubbed, control characters visible (the
    layout draws it before the figure is saved)."""
    text = shown(text)
    return text if len(text) <= n else text[: n - 1] + "…"


def save_episode_plot(res: EpisodeResult, scene: Scene | None, grid: Grid2D, outcome: str,
                      out: Path) -> None:
    """The picture of ``res`` in ``scene`` over the robot's own map ``grid``; ``outcome``
    is the grade in words ("success", "failure (...)", "not graded"). Without a scene (a
    real robot) the picture spans the map and what the robot did."""
    if scene is not None:
        x0, y0, x1, y1 = scene.bounds
    else:
        gh, gw = grid.shape
        xs = [grid.origin[0], grid.origin[0] + gw * grid.resolution,
              *(p[0] for p in res.trajectory)]
        ys = [grid.origin[1], grid.origin[1] + gh * grid.resolution,
              *(p[1] for p in res.trajectory)]
        x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
        if x1 - x0 < 1.0 or y1 - y0 < 1.0:
            x0, x1, y0, y1 = x0 - 1.0, x1 + 1.0, y0 - 1.0, y1 + 1.0
    w = 10.0
    fig, ax = plt.subplots(figsize=(w, max(4.5, w * (y1 - y0) / (x1 - x0) + 1.2)), dpi=130)
    # The robot's own occupancy map: unknown, free, occupied.
    cmap = ListedColormap(["#b9b9b9", "#f4f4f0", "#3a3a3a"])
    h, wd = grid.shape
    if h and wd:  # an episode that ended before its first frame mapped nothing
        ax.imshow(grid.data + 1, cmap=cmap, vmin=0, vmax=2, origin="lower",
                  interpolation="nearest",
                  extent=(grid.origin[0], grid.origin[0] + wd * grid.resolution,
                          grid.origin[1], grid.origin[1] + h * grid.resolution), zorder=0)
    if scene is not None:  # the simulator's plan, faint, for reference only (never seen)
        draw_plan(ax, scene, labels=False, alpha=0.25)
    if res.trajectory:
        t = np.asarray(res.trajectory)
        ax.plot(t[:, 0], t[:, 1], "-", color="crimson", lw=1.5, zorder=8, label="trajectory")
        ax.plot(t[0, 0], t[0, 1], "o", color="crimson", ms=6, zorder=9)
    ruled = {m.group(0) for e in res.final_hypothesis.get("hypothesized", {}).get("ruled_out", [])
             for m in [re.match(r"[A-Za-z][A-Za-z0-9_]*", e)] if m}
    answered = set(res.answer_nodes)
    inspected = set(res.inspected)
    for n in res.final_graph.get("nodes", []):
        x, y = n["coordinates"]
        name = n["name"]
        if n["type"] == "region":
            if name.startswith("near_"):
                ax.plot(x, y, ".", color="teal", ms=4, zorder=9)
            continue
        if name in answered:
            style: dict[str, object] = {"marker": "*", "color": "limegreen", "ms": 18, "mec": "k"}
        elif name in ruled:
            style = {"marker": "X", "color": "dimgray", "ms": 9, "mec": "k"}
        elif name in inspected:
            style = {"marker": "o", "color": "royalblue", "ms": 9, "mec": "k"}
        else:
            style = {"marker": "o", "color": "orange", "ms": 8, "mec": "k"}
        ax.plot(x, y, ls="none", zorder=10, **style)  # type: ignore[arg-type]
        ax.text(x + 0.15, y + 0.15, name, fontsize=6, zorder=11,
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "alpha": 0.7, "lw": 0})
    handles = [
        plt.Line2D([], [], color="crimson", lw=1.5, label="trajectory"),
        plt.Line2D([], [], ls="none", marker="o", color="orange", mec="k", label="candidate"),
        plt.Line2D([], [], ls="none", marker="o", color="royalblue", mec="k", label="inspected"),
        plt.Line2D([], [], ls="none", marker="X", color="dimgray", mec="k", label="ruled out"),
        plt.Line2D([], [], ls="none", marker="*", color="limegreen", mec="k", ms=12,
                   label="answer"),
        plt.Line2D([], [], ls="none", marker=".", color="teal", label="viewpoint"),
    ]
    ax.legend(handles=handles, loc="upper right", fontsize=7, framealpha=0.85)
    title = (f"{_short(res.task, 300)}  |  policy: {_short(res.policy)}  |  {outcome}  |  "
             f"{res.actions} actions, "
             f"{res.time_s:.0f} s  |  answer: {_short(res.answer_text) or '(none)'}")
    ax.set_title("\n".join(textwrap.wrap(title, 120)), fontsize=8)
    ax.set_xlim(x0 - 0.5, x1 + 0.5)
    ax.set_ylim(y0 - 0.5, y1 + 0.5)
    ax.set_aspect("equal")
    fig.text(0.01, 0.005, "background: the robot's occupancy map (dark = occupied, light = free, "
             "grey = unknown)" + ("; faint outlines: simulator ground truth, for reference "
                                  "only" if scene is not None else ""),
             fontsize=6, color="dimgray")
    fig.tight_layout()
    save_figure(fig, out)
