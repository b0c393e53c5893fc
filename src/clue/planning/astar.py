"""A* on a 2D blocked/free grid (8-connected, no corner cutting) and path shortcutting.

Used by the simulated robot on the true grid and by grounding on the map's estimated
grid. Flat indices and precomputed neighbour offsets keep the inner loop short.
"""

from __future__ import annotations

import heapq
import itertools
import math

import numpy as np
from numpy.typing import NDArray

from clue.planning.grid import Grid2D

_SQ2 = math.sqrt(2.0)


def astar(blocked: NDArray[np.bool_], start: tuple[int, int],
          goal: tuple[int, int]) -> list[tuple[int, int]] | None:
    """Shortest 8-connected cell path from ``start`` to ``goal`` (both (iy, ix)), or None.

    Diagonal moves are allowed only when both adjacent orthogonal cells are free, so a
    path never squeezes between two blocked corners.
    """
    h, w = blocked.shape
    if not (0 <= start[0] < h and 0 <= start[1] < w and 0 <= goal[0] < h and 0 <= goal[1] < w):
        return None
    if blocked[start] or blocked[goal]:
        return None
    # Pad by one blocked cell so neighbours never leave the array.
    pad = np.ones((h + 2, w + 2), dtype=bool)
    pad[1:-1, 1:-1] = blocked
    W = w + 2
    flat = pad.ravel().tolist()
    s = (start[0] + 1) * W + start[1] + 1
    g = (goal[0] + 1) * W + goal[1] + 1
    gy, gx = divmod(g, W)
    orth = ((1, 1.0), (-1, 1.0), (W, 1.0), (-W, 1.0))
    diag = ((W + 1, W, 1), (W - 1, W, -1), (-W + 1, -W, 1), (-W - 1, -W, -1))
    best = {s: 0.0}
    parent = {s: -1}
    openq: list[tuple[float, float, int]] = [(0.0, 0.0, s)]
    closed = set()
    while openq:
        _, gc, cur = heapq.heappop(openq)
        if cur == g:
            break
        if cur in closed:
            continue
        closed.add(cur)
        moves = [(cur + d, c) for d, c in orth if not flat[cur + d]]
        moves += [(cur + d, _SQ2) for d, a, b in diag
                  if not flat[cur + d] and not flat[cur + a] and not flat[cur + b]]
        for nxt, cost in moves:
            ng = gc + cost
            if ng < best.get(nxt, math.inf):
                best[nxt] = ng
                parent[nxt] = cur
                ny, nx = divmod(nxt, W)
                dy, dx = abs(ny - gy), abs(nx - gx)
                hcost = (dx + dy) + (_SQ2 - 2.0) * min(dx, dy)  # octile distance
                heapq.heappush(openq, (ng + hcost, ng, nxt))
    if g not in parent:
        return None
    path = []
    cur = g
    while cur != -1:
        y, x = divmod(cur, W)
        path.append((y - 1, x - 1))
        cur = parent[cur]
    return path[::-1]


def line_free(blocked: NDArray[np.bool_], a: tuple[int, int], b: tuple[int, int]) -> bool:
    """True when the straight segment between two cell centres crosses no blocked cell."""
    n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) * 2 + 1
    ys = np.rint(np.linspace(a[0], b[0], n)).astype(np.intp)
    xs = np.rint(np.linspace(a[1], b[1], n)).astype(np.intp)
    return not bool(blocked[ys, xs].any())


def shortcut(blocked: NDArray[np.bool_], cells: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Greedy line-of-sight shortcutting: keep a waypoint only where the line breaks."""
    if len(cells) <= 2:
        return list(cells)
    out = [cells[0]]
    i = 0
    while i < len(cells) - 1:
        j = len(cells) - 1
        while j > i + 1 and not line_free(blocked, cells[i], cells[j]):
            j -= 1
        out.append(cells[j])
        i = j
    return out


def plan_path(grid: Grid2D, blocked: NDArray[np.bool_], start_xy: NDArray[np.float64],
              goal_xy: NDArray[np.float64]) -> list[NDArray[np.float64]] | None:
    """Metric waypoints from start to goal (start and goal points included), or None."""
    cells = astar(blocked, grid.to_cell(start_xy), grid.to_cell(goal_xy))
    if cells is None:
        return None
    pts = [grid.to_xy(c) for c in shortcut(blocked, cells)]
    pts[0] = np.asarray(start_xy, dtype=np.float64)
    pts[-1] = np.asarray(goal_xy, dtype=np.float64)
    return pts


def path_length(points: list[NDArray[np.float64]]) -> float:
    return float(sum(np.linalg.norm(b - a) for a, b in itertools.pairwise(points)))
