"""Top-down picture of a grounding: what the map knows (grid), how relevant each place
is to the concept, the clusters, candidates, viewpoints and the suggested tour."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from clue.grounding import GroundingResult
from clue.mapping.language_map import LanguageMap
from clue.outputs import save_figure
from clue.planning.grid import FREE, OCCUPIED


def save_grounding_png(lmap: LanguageMap, result: GroundingResult, path: str | Path) -> Path:
    """Grid in grey (free light, occupied dark, unknown white), voxel relevancy as a
    heat map (the most relevant voxel of each column on top), clusters outlined,
    candidates numbered, viewpoints joined to them, and the tour from the robot."""
    path = Path(path)
    grid = lmap.grid()
    fig, ax = plt.subplots(figsize=(8, 8), dpi=110)
    img = np.full(grid.shape, 1.0)
    img[grid.data == FREE] = 0.85
    img[grid.data == OCCUPIED] = 0.25
    h, w = grid.shape
    x0, y0, r = grid.origin[0], grid.origin[1], grid.resolution
    ax.imshow(img, cmap="gray", vmin=0, vmax=1, origin="lower",
              extent=(x0, x0 + w * r, y0, y0 + h * r), zorder=0)
    if result.query is not None and len(lmap.voxels):
        # Relevancy per grid column: the most confident voxel above each cell.
        kappa = result.query.confidence
        cells = grid.to_cells(lmap.voxels.centers()[:, :2].astype(np.float64))
        ok = (cells[:, 0] >= 0) & (cells[:, 0] < h) & (cells[:, 1] >= 0) & (cells[:, 1] < w)
        top = np.zeros(h * w)
        np.maximum.at(top, cells[ok, 0] * w + cells[ok, 1], kappa[ok])
        heat = np.ma.masked_less(top.reshape(h, w), 0.15)  # leave the clearly irrelevant out
        im = ax.imshow(heat, cmap="inferno_r", vmin=0, vmax=1, origin="lower", alpha=0.85,
                       extent=(x0, x0 + w * r, y0, y0 + h * r), zorder=1)
        fig.colorbar(im, ax=ax, fraction=0.04, label=f"confidence for {result.concept!r}")
        for c in result.query.clusters:
            pts = lmap.voxels.centers(c.rows)[:, :2]
            ax.scatter(pts[:, 0], pts[:, 1], s=3, color="deepskyblue", lw=0, zorder=2)
    rx, ry = result.robot_xy
    ax.plot(rx, ry, marker="o", ms=9, color="limegreen", mec="black", zorder=5)
    by_id = {c.id: c for c in result.candidates}
    for cand in [*result.candidates, *result.weak]:
        # The focus point (on the object), its extent as a box, the viewpoint joined to it.
        cx, cy, _ = cand.focus_xyz
        colour = "grey" if cand.weak else "red"
        ax.plot(cx, cy, marker="X", ms=9, color=colour, mec="black", zorder=4)
        ew, ed, _ = cand.extent
        ccx, ccy, _ = cand.centroid_xyz
        ax.add_patch(plt.Rectangle((ccx - ew / 2, ccy - ed / 2), ew, ed, fill=False, lw=0.8,
                                   ec=colour, zorder=3))
        tag = f"{cand.id}: {cand.confidence:.2f}" + (" weak" if cand.weak else "")
        ax.annotate(tag, (cx, cy), xytext=(4, 4), textcoords="offset points", fontsize=7,
                    color="dimgrey" if cand.weak else "darkred", zorder=6)
        if cand.viewpoint_xy is not None:
            vx, vy = cand.viewpoint_xy
            ax.plot([cx, vx], [cy, vy], color=colour, lw=0.8, ls=":", zorder=3)
            ax.plot(vx, vy, marker="s", ms=6, color="gold", mec="black", zorder=4)
    stops = [(rx, ry)] + [by_id[i].viewpoint_xy or by_id[i].focus_xy
                          for i in result.tour_order]
    if len(stops) > 1:
        sx, sy = zip(*stops, strict=True)
        ax.plot(sx, sy, color="limegreen", lw=1.5, zorder=3,
                label=f"tour {result.tour_length:.1f} m")
        ax.legend(loc="upper right", fontsize=7)
    n = len(result.candidates)
    weak = f", {len(result.weak)} weak" if result.weak else ""
    ax.set_title(f"{result.concept!r}: {n} candidate{'s' * (n != 1)}{weak}")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    return save_figure(fig, path)
