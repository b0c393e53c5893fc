"""Shortest open tour from the robot over a set of points (the grounding's visiting
order, §4.3): a TSP that starts at the robot and need not return.

Exact Held-Karp dynamic programming up to :data:`EXACT_LIMIT` points (vectorised over
all subsets of one size at a time, a few ms at 10 points); nearest neighbour plus
2-opt above that. Distances are Euclidean, as in the paper.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

EXACT_LIMIT = 12


@dataclass(frozen=True)
class Tour:
    order: list[int]  # indices into the points, in visiting order
    length: float  # metres, from the start through every point
    exact: bool  # True when the order is provably shortest


def plan_tour(start: ArrayLike, points: ArrayLike, exact_limit: int = EXACT_LIMIT) -> Tour:
    """Minimum-length visiting order of ``points`` (n, k) from ``start`` (k,)."""
    s = np.asarray(start, np.float64).ravel()
    p = np.asarray(points, np.float64).reshape(-1, len(s))
    n = len(p)
    if n == 0:
        return Tour([], 0.0, True)
    if n == 1:
        return Tour([0], float(np.linalg.norm(p[0] - s)), True)
    if n <= exact_limit:
        order = _held_karp(s, p)
        return Tour(order, tour_length(s, p, order), True)
    order = _two_opt(s, p, _nearest_neighbour(s, p))
    return Tour(order, tour_length(s, p, order), False)


def tour_length(start: NDArray[np.float64], points: NDArray[np.float64],
                order: list[int]) -> float:
    path = np.vstack([start[None], points[order]])
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def brute_force_tour(start: ArrayLike, points: ArrayLike) -> Tour:
    """Every permutation (n <= 9 or so): the reference the solvers are checked against."""
    s = np.asarray(start, np.float64).ravel()
    p = np.asarray(points, np.float64).reshape(-1, len(s))
    n = len(p)
    if n == 0:
        return Tour([], 0.0, True)
    perms = _permutations(n)
    d0 = np.linalg.norm(p - s, axis=1)
    dm = np.linalg.norm(p[:, None] - p[None], axis=2)
    cost = d0[perms[:, 0]] + dm[perms[:, :-1], perms[:, 1:]].sum(axis=1)
    best = int(np.argmin(cost))
    return Tour(perms[best].tolist(), float(cost[best]), True)


@lru_cache(maxsize=12)
def _permutations(n: int) -> NDArray[np.intp]:
    return np.array(list(itertools.permutations(range(n))), np.intp)


def _held_karp(s: NDArray[np.float64], p: NDArray[np.float64]) -> list[int]:
    """dp[mask, j]: shortest path from the start through the set ``mask`` ending at j.
    Subsets are processed by size; each size is one vectorised min over (mask, j, k)."""
    n = len(p)
    d0 = np.linalg.norm(p - s, axis=1)
    dm = np.linalg.norm(p[:, None] - p[None], axis=2)
    full = 1 << n
    dp = np.full((full, n), np.inf)
    parent = np.full((full, n), -1, np.int8)
    bits = 1 << np.arange(n)
    dp[bits, np.arange(n)] = d0
    masks = np.arange(full)
    popcount = np.zeros(full, np.intp)
    for j in range(n):
        popcount += (masks >> j) & 1
    has = ((masks[:, None] >> np.arange(n)) & 1).astype(bool)  # (full, n)
    for size in range(2, n + 1):
        m = masks[popcount == size]
        prev = m[:, None] ^ bits[None, :]  # (m, j): the set before arriving at j
        # cand[m, j, k] = dp[prev, k] + d(k, j), valid where j in m and k in prev
        cand = dp[prev] + dm.T[None, :, :]
        cand = np.where(has[m][:, :, None], cand, np.inf)
        k = np.argmin(cand, axis=2)
        dp[m] = np.take_along_axis(cand, k[:, :, None], axis=2)[:, :, 0]
        parent[m] = k
    end = int(np.argmin(dp[full - 1]))
    order, mask, j = [], full - 1, end
    while j >= 0:
        order.append(j)
        k = int(parent[mask, j])
        mask ^= 1 << j
        j = k if mask else -1
    return order[::-1]


def _nearest_neighbour(s: NDArray[np.float64], p: NDArray[np.float64]) -> list[int]:
    left = np.ones(len(p), bool)
    cur, order = s, []
    for _ in range(len(p)):
        d = np.where(left, np.linalg.norm(p - cur, axis=1), np.inf)
        j = int(np.argmin(d))
        order.append(j)
        left[j] = False
        cur = p[j]
    return order


def _two_opt(s: NDArray[np.float64], p: NDArray[np.float64], order: list[int]) -> list[int]:
    """Reverse the segment that shortens the open path most, until none does."""
    route = np.array(order, np.intp)
    n = len(route)
    pts = np.vstack([s[None], p])  # node 0 is the fixed start, node j + 1 is point j
    dist = np.linalg.norm(pts[:, None] - pts[None], axis=2)
    for _ in range(100 * n):
        nodes = np.concatenate([[0], route + 1])
        d = dist[np.ix_(nodes, nodes)]
        i = np.arange(1, n + 1)[:, None]  # reverse path[i..k], 1 <= i < k <= n
        k = np.arange(1, n + 1)[None, :]
        nxt = np.minimum(k + 1, n)
        after = np.where(k < n, d[k, nxt] - d[i, nxt], 0.0)  # no edge after the end
        gain = d[i - 1, i] - d[i - 1, k] + after
        gain = np.where(k > i, gain, 0.0)
        a, b = np.unravel_index(int(np.argmax(gain)), gain.shape)
        if gain[a, b] <= 1e-12:
            break
        lo, hi = a, b + 1  # path indices a+1..b+1 are route indices a..b
        route[lo:hi] = route[lo:hi][::-1].copy()
    return route.tolist()
