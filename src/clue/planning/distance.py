"""Path distances on a grid: how far each cell is from a start by the shortest drive.

A distance field is one Dijkstra pass over the free cells (8-connected, no corner
cutting, as :func:`clue.planning.astar.astar` plans), in metres, ``inf`` where no path
leads: the observation's "12.3 m away" and every choice made by distance use it, so a
room behind a wall is as far as the way round. Compiled by numba (it is imported only
when a field is first made), with ``cache=True`` as the map's kernels.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from clue.planning.grid import Grid2D


def distance_field(blocked: NDArray[np.bool_], start: tuple[int, int], resolution: float,
                   max_m: float = np.inf) -> NDArray[np.float32]:
    """Metres from cell ``start`` (iy, ix) to every cell over unblocked cells (``inf``
    where unreachable, or farther than ``max_m``); ``start`` itself counts as free."""
    h, w = blocked.shape
    out = np.full((h, w), np.inf, np.float32)
    if not (0 <= start[0] < h and 0 <= start[1] < w):
        return out
    from clue.planning.kernels import dijkstra

    dijkstra(np.ascontiguousarray(blocked), start[0], start[1], float(resolution),
             float(max_m), out)
    return out


def field_from(grid: Grid2D, blocked: NDArray[np.bool_], xy: tuple[float, float],
               max_m: float = np.inf) -> NDArray[np.float32]:
    """:func:`distance_field` from the cell holding the map-frame point ``xy``."""
    return distance_field(blocked, grid.to_cell(xy), grid.resolution, max_m)


def distance_at(field: NDArray[np.float32], grid: Grid2D, xy: tuple[float, float],
                reach: float = 0.0) -> float:
    """The field's value at ``xy``, or, where that cell is out of reach (an object's own
    cell is blocked), the least value within ``reach`` metres of it plus that gap."""
    cy, cx = grid.to_cell(xy)
    h, w = field.shape
    if 0 <= cy < h and 0 <= cx < w and np.isfinite(field[cy, cx]):
        return float(field[cy, cx])
    r = int(np.ceil(reach / grid.resolution))
    if r <= 0:
        return float("inf")
    y0, y1, x0, x1 = max(cy - r, 0), min(cy + r + 1, h), max(cx - r, 0), min(cx + r + 1, w)
    if y0 >= y1 or x0 >= x1:
        return float("inf")
    win = field[y0:y1, x0:x1]
    yy, xx = np.mgrid[y0:y1, x0:x1]
    gap = np.hypot(yy - cy, xx - cx) * grid.resolution
    total = np.where(gap <= reach, win + gap, np.inf)
    return float(total.min())
