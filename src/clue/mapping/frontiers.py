"""Frontiers: where known free space meets unknown space, i.e. where to go to see more."""

from __future__ import annotations

import numpy as np

from clue.planning.grid import FREE, UNKNOWN, Grid2D


def find_frontiers(grid: Grid2D, robot_radius: float,
                   min_cells: int = 6) -> list[tuple[int, tuple[float, float]]]:
    """Frontier clusters as (size in cells, a standable point near their middle),
    largest first. A point is standable when it is clear of obstacles by the robot's
    radius; clusters with no such cell are dropped."""
    from scipy import ndimage  # loaded when first used (`clue --help` need not)

    free = grid.data == FREE
    unknown = grid.data == UNKNOWN
    near_unknown = ndimage.binary_dilation(unknown, structure=np.ones((3, 3), bool))
    blocked = grid.inflated(robot_radius, unknown_blocks=False)
    labels, n = ndimage.label(free & near_unknown, structure=np.ones((3, 3), bool))
    found: list[tuple[int, tuple[float, float]]] = []
    for k in range(1, n + 1):
        ys, xs = np.nonzero(labels == k)
        if len(ys) < min_cells:
            continue
        ok = ~blocked[ys, xs]
        if not ok.any():
            continue
        ys, xs = ys[ok], xs[ok]
        j = int(np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2))
        fx, fy = grid.to_xy((int(ys[j]), int(xs[j])))
        found.append((len(ys), (float(fx), float(fy))))
    found.sort(key=lambda t: -t[0])
    return found
