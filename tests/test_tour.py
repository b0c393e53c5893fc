"""The visiting-order solver: exact against brute force, sane beyond the exact limit."""

from __future__ import annotations

import time

import numpy as np
import pytest

from clue.planning.tour import EXACT_LIMIT, brute_force_tour, plan_tour, tour_length


def test_exact_tour_matches_brute_force_on_random_instances() -> None:
    rng = np.random.default_rng(7)
    for _ in range(200):
        n = int(rng.integers(2, 9))  # 2..8 points; 9 is covered in the perf figure
        start, pts = rng.uniform(-10, 10, 2), rng.uniform(-10, 10, (n, 2))
        got, ref = plan_tour(start, pts), brute_force_tour(start, pts)
        assert got.exact
        assert sorted(got.order) == list(range(n))
        assert got.length == pytest.approx(ref.length, abs=1e-9)
        assert got.length == pytest.approx(tour_length(start, pts, got.order))


def test_open_tour_does_not_return_to_the_start() -> None:
    # Points on a line east of the robot: the open tour walks out once (10 m), where a
    # closed tour would also walk back.
    pts = np.array([[10.0, 0.0], [2.0, 0.0], [6.0, 0.0], [4.0, 0.0]])
    t = plan_tour([0.0, 0.0], pts)
    assert t.order == [1, 3, 2, 0]
    assert t.length == pytest.approx(10.0)


def test_degenerate_inputs() -> None:
    assert plan_tour([0, 0], np.zeros((0, 2))).order == []
    one = plan_tour([0, 0], [[3, 4]])
    assert one.order == [0] and one.length == pytest.approx(5.0)
    # Coincident points are fine (zero-length legs).
    t = plan_tour([0, 0], [[1, 1], [1, 1], [2, 2]])
    assert t.length == pytest.approx(2 * np.sqrt(2))


def test_heuristic_beyond_the_exact_limit_is_a_permutation_close_to_optimal() -> None:
    rng = np.random.default_rng(3)
    n = EXACT_LIMIT + 8
    start, pts = rng.uniform(0, 20, 2), rng.uniform(0, 20, (n, 2))
    t = plan_tour(start, pts)
    assert not t.exact
    assert sorted(t.order) == list(range(n))
    # 2-opt only ever shortens the nearest-neighbour route it starts from.
    nn_only = tour_length(start, pts, _nearest_neighbour_order(start, pts))
    assert t.length <= nn_only + 1e-9
    # Against the exact solver on a size both handle: within 20 %.
    sub = pts[:EXACT_LIMIT]
    assert (plan_tour(start, sub, exact_limit=0).length
            <= 1.2 * plan_tour(start, sub).length)


def test_ten_points_solve_fast() -> None:
    rng = np.random.default_rng(0)
    start, pts = rng.uniform(0, 10, 2), rng.uniform(0, 10, (10, 2))
    plan_tour(start, pts)
    t0 = time.perf_counter()
    for _ in range(5):
        plan_tour(start, pts)
    assert (time.perf_counter() - t0) / 5 < 0.1  # ~1 ms here; generous for loaded CI


def _nearest_neighbour_order(start: np.ndarray, pts: np.ndarray) -> list[int]:
    left, cur, order = list(range(len(pts))), start, []
    while left:
        j = min(left, key=lambda i: float(np.linalg.norm(pts[i] - cur)))
        order.append(j)
        left.remove(j)
        cur = pts[j]
    return order
