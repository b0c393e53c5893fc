"""Compiled kernels of the planner: a grid Dijkstra (see :mod:`clue.planning.distance`).

numba compiles it on first use and caches the machine code (``cache=True``), as for the
map's kernels; pure Python over a million cells takes seconds, this a few tens of ms.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

_SQ2 = np.sqrt(2.0)


@njit(nogil=True, cache=True)
def dijkstra(blocked: NDArray[np.bool_], sy: int, sx: int, res: float, max_m: float,
             out: NDArray[np.float32]) -> None:  # pragma: no cover - compiled
    """Fill ``out`` (pre-set to inf) with metres from (sy, sx) over unblocked cells,
    8-connected, diagonals only where both orthogonal neighbours are free. A binary
    heap of (distance, flat index), entries left stale rather than decreased."""
    h, w = blocked.shape
    cap = max(1024, (h * w) // 4)  # grown when full: a wave front is far smaller than the grid
    heap_d = np.empty(cap, np.float64)
    heap_i = np.empty(cap, np.int64)
    dist = np.full((h, w), np.inf)  # float64 inside: float32 rounding would fake staleness
    dist[sy, sx] = 0.0
    heap_d[0] = 0.0
    heap_i[0] = sy * w + sx
    size = 1
    dys = (1, -1, 0, 0, 1, 1, -1, -1)
    dxs = (0, 0, 1, -1, 1, -1, 1, -1)
    while size > 0:
        d = heap_d[0]
        idx = heap_i[0]
        # pop: move the last entry to the root and sift it down
        size -= 1
        if size > 0:
            ld, li = heap_d[size], heap_i[size]
            k = 0
            while True:
                c = 2 * k + 1
                if c >= size:
                    break
                if c + 1 < size and heap_d[c + 1] < heap_d[c]:
                    c += 1
                if heap_d[c] >= ld:
                    break
                heap_d[k], heap_i[k] = heap_d[c], heap_i[c]
                k = c
            heap_d[k], heap_i[k] = ld, li
        y, x = idx // w, idx % w
        if d > dist[y, x]:
            continue  # stale
        for m in range(8):
            ny, nx = y + dys[m], x + dxs[m]
            if ny < 0 or ny >= h or nx < 0 or nx >= w or blocked[ny, nx]:
                continue
            if m >= 4 and (blocked[y, nx] or blocked[ny, x]):
                continue  # no corner cutting
            nd = d + (res * _SQ2 if m >= 4 else res)
            if nd > max_m or nd >= dist[ny, nx]:
                continue
            dist[ny, nx] = nd
            if size == cap:
                cap *= 2
                grown_d = np.empty(cap, np.float64)
                grown_i = np.empty(cap, np.int64)
                grown_d[:size] = heap_d[:size]
                grown_i[:size] = heap_i[:size]
                heap_d, heap_i = grown_d, grown_i
            # push and sift up
            k = size
            size += 1
            while k > 0:
                p = (k - 1) // 2
                if heap_d[p] <= nd:
                    break
                heap_d[k], heap_i[k] = heap_d[p], heap_i[p]
                k = p
            heap_d[k], heap_i[k] = nd, ny * w + nx
    for y in range(h):
        for x in range(w):
            out[y, x] = dist[y, x]
