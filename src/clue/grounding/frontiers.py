"""Frontier goals a policy can choose between: where known free space meets the unseen,
cut into pieces of bounded length, each with a place to drive to that sees it.

A frontier cell is free and touches an unknown cell that is not :meth:`void` (the camera
looked there and found no floor: the edge of the drivable world is no way on). The
cells form connected boundaries; one longer than ``spacing_m`` is cut into pieces of
about that length (k-means over its cells, seeded by farthest points, so a 2 km edge of
what has been seen outdoors becomes many goals round the robot, not one). Each piece
gets a *goal*: a cell the robot can stand on (clear of obstacles and unseen cells by its
radius and a clearance), reach (in its connected free space; the way may cross unseen
space, as navigation plans), near the piece, with a clear line of sight to the piece's
middle, and where it can be had, :data:`_ROOM_M` more room than that from anything the
map shows. A piece with no such cell is no goal.

Nothing here decides what to show: :class:`clue.episode.state.EpisodeState` keeps the
pieces as frontier nodes and the observation lists them all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from clue.mapping.language_map import LanguageMap
from clue.planning.astar import line_free
from clue.planning.grid import FREE, OCCUPIED, UNKNOWN, Grid2D, small_holes

COMPASS = ("east", "north-east", "north", "north-west", "west", "south-west", "south",
           "south-east")


def compass(dx: float, dy: float) -> str:
    """The compass word of a direction (x east, y north), one of eight."""
    a = math.degrees(math.atan2(dy, dx)) % 360.0
    return COMPASS[int(((a + 22.5) % 360.0) // 45.0)]


@dataclass(frozen=True)
class FrontierPiece:
    """One piece of boundary between the seen and the unseen, and where to see it from."""

    goal: tuple[float, float]  # where to drive: standable, reachable, sees the piece
    middle: tuple[float, float]  # the piece's own middle, on the boundary
    edge: tuple[float, float]  # the standable cell nearest it that sees it: which way on
    length_m: float  # of boundary
    span_m: float  # the largest distance between two of its cells


_BODY_M = 0.9  # m: a goal's cell must have been seen clear at this height or above
# m of room beyond the clearance that a goal keeps from what the map shows, where a cell
# with it sees the piece: the map's outline of a thing is often one face of it (the near
# edge of a table top seen from across the room, a corner of a vehicle), and a goal at
# the bare clearance from that face stands inside the rest of it
_ROOM_M = 0.4


def frontier_pieces(lmap: LanguageMap, robot_xy: NDArray[np.float64], radius: float,
                    clearance: float = 0.1, spacing_m: float | None = None,
                    min_cells: int = 10, reach_m: float = 2.5, hole_m2: float = 2.5,
                    apart_m: float = 1.0, void_m: float = 3.0) -> list[FrontierPiece]:
    """The frontier pieces of ``lmap`` as seen from ``robot_xy``, longest first.
    ``spacing_m`` (default: a third of the camera's range, 3 m at least) bounds a
    piece's length; boundaries of fewer than ``min_cells`` cells are corners, no way on;
    a goal lies within ``reach_m`` of its piece's middle. Unseen pockets enclosed by seen
    cells and smaller than ``hole_m2`` (the floor round the robot's feet, the shadow
    behind a table) lead nowhere; of pieces whose goals are closer than ``apart_m`` the
    longest stands for all."""
    from scipy import ndimage

    grid = lmap.grid()
    res = grid.resolution
    depth = lmap.config.max_depth or 10.0
    spacing = spacing_m if spacing_m is not None else max(3.0, depth / 3.0)
    data = grid.data
    unknown = data == UNKNOWN
    void = lmap.occupancy.void()
    if void.shape == unknown.shape and void.any():
        # the rays sample the missing floor sparsely: what lies within a few metres
        # of where they found none is the same edge (the samples of one row of pixels lie a
        # few metres apart at the far end of the range)
        unknown &= ~ndimage.binary_dilation(void, structure=_disc(int(np.ceil(void_m / res))))
    # Far from the camera its rays sample the floor a few cells apart: the seen floor
    # ends in a comb of free cells. Closed (gaps of a few cells filled), it ends in one
    # edge, which is the way on.
    free = _closed(data == FREE, 2) & (data != OCCUPIED)
    unknown &= ~free
    # ... and the unseen pockets inside it (round the robot's feet, behind a table) are
    # floor the camera did not look down at, no way on
    holes = small_holes(unknown, res, hole_m2)
    unknown &= ~holes
    free |= holes & (data != OCCUPIED)
    ring = ndimage.binary_dilation(unknown, structure=np.ones((3, 3), bool))
    cells = free & ring
    labels, n = ndimage.label(cells, structure=np.ones((3, 3), bool))
    if n == 0:
        return []
    # where to stand is judged on the closed floor too: the comb's gaps and the pockets are
    # floor unsampled
    closed = Grid2D(np.where(free, FREE, data).astype(np.int8), grid.origin, res)
    stand = _standable(closed, robot_xy, radius, clearance)
    # nor beside anything the voxels show at the robot's height (the top of a cart whose
    # open frame let the floor be seen under it)
    things = _things(lmap, grid)
    if things.any():
        stand &= ~ndimage.binary_dilation(things, structure=_disc(
            int(np.ceil((radius + clearance) / res))))
    # ... and only where the camera saw the air clear at the body's height: the floor
    # seen under a truck or a bench is no place to stand
    clear = lmap.occupancy.seen_clear_above(_BODY_M)
    if clear.shape == stand.shape:
        stand &= clear
    if not stand.any():
        return []
    sy, sx = np.nonzero(stand)
    stand_xy = np.c_[grid.origin[0] + (sx + 0.5) * res, grid.origin[1] + (sy + 0.5) * res]
    from scipy.spatial import cKDTree

    tree = cKDTree(stand_xy)
    # each standable cell's room from what the map shows, as far as it matters (a tree of
    # the shown cells: the field's grid is millions of cells, its goals a few hundred)
    sight = data == OCCUPIED
    oy, ox = np.nonzero(things | sight)
    shown = cKDTree(np.c_[grid.origin[0] + (ox + 0.5) * res,
                          grid.origin[1] + (oy + 0.5) * res]) if len(oy) else None
    room = _Room(shown, radius + clearance + _ROOM_M)
    out: list[FrontierPiece] = []
    for k in range(1, n + 1):
        ys, xs = np.nonzero(labels == k)
        if len(ys) < min_cells:
            continue
        pts = np.c_[grid.origin[0] + (xs + 0.5) * res, grid.origin[1] + (ys + 0.5) * res]
        for piece in _cut(pts, spacing, res):
            length = len(piece) * res
            if length < 1.0:
                continue  # a metre of boundary at least: less is a corner
            mid = piece[int(np.argmin(np.linalg.norm(piece - piece.mean(axis=0), axis=1)))]
            found = _goals(grid, tree, stand_xy, room, sight, mid, reach_m)
            if found is None:
                continue
            goal, near = found
            span = float(np.linalg.norm(piece.max(axis=0) - piece.min(axis=0)))
            out.append(FrontierPiece((float(goal[0]), float(goal[1])),
                                     (float(mid[0]), float(mid[1])),
                                     (float(near[0]), float(near[1])), round(length, 1),
                                     round(span, 1)))
    out.sort(key=lambda p: -p.length_m)
    # pieces are told apart by their edge, not their goal: the cells with room lie back
    # from the boundary, where the goals of a doorway and of the wall beside it can meet,
    # and the doorway's piece would be lost
    kept: list[FrontierPiece] = []
    for p in out:
        if all(math.dist(p.edge, q.edge) >= apart_m for q in kept):
            kept.append(p)
    return kept


def _things(lmap: LanguageMap, grid: Grid2D) -> NDArray[np.bool_]:
    """Cells holding voxels between the floor and the robot's height."""
    vm = lmap.voxels
    out = np.zeros(grid.shape, bool)
    if len(vm) == 0:
        return out
    c = vm.centers()
    cfg = lmap.config
    sel = (c[:, 2] > cfg.floor_max + cfg.voxel_size) & (c[:, 2] < cfg.robot_height)
    ij = grid.to_cells(c[sel, :2].astype(np.float64))
    ok = (ij[:, 0] >= 0) & (ij[:, 0] < grid.shape[0]) & (ij[:, 1] >= 0) & (ij[:, 1] < grid.shape[1])
    out[ij[ok, 0], ij[ok, 1]] = True
    return out


def _closed(mask: NDArray[np.bool_], r: int) -> NDArray[np.bool_]:
    """``mask`` with gaps up to about ``2 r`` cells filled (a morphological closing by a
    disc), padded so that the grid's edge loses nothing."""
    from scipy import ndimage

    pad = np.pad(mask, r + 1)
    out: NDArray[np.bool_] = ndimage.binary_closing(pad, structure=_disc(r))[
        r + 1:-(r + 1), r + 1:-(r + 1)]
    return out


def _disc(r: int) -> NDArray[np.bool_]:
    yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
    out: NDArray[np.bool_] = (xx**2 + yy**2) <= r * r
    return out


def _standable(grid: Grid2D, robot_xy: NDArray[np.float64], radius: float,
               clearance: float) -> NDArray[np.bool_]:
    """Cells the robot can stand on and reach from where it is: free, clear of anything
    occupied or unseen by ``radius + clearance``, in the connected seen free space (clear
    of obstacles and unseen cells by ``radius``) the robot is in: a way through the unseen
    may be closed by what is there."""
    from scipy.ndimage import label

    passable = ~grid.inflated(radius, unknown_blocks=True)
    labels, _ = label(passable, structure=np.ones((3, 3), bool))
    cy, cx = grid.to_cell(robot_xy)
    comp = 0
    if grid.inside((cy, cx)):
        comp = int(labels[cy, cx])
        if comp == 0:  # standing on a cell the grid holds blocked: the nearest passable
            ys, xs = np.nonzero(labels)
            if len(ys):
                i = int(np.argmin((ys - cy) ** 2 + (xs - cx) ** 2))
                comp = int(labels[ys[i], xs[i]])
    reach = labels == comp if comp else np.zeros(grid.shape, bool)
    out: NDArray[np.bool_] = ~grid.inflated(radius + clearance, unknown_blocks=True) \
        & (grid.data == FREE) & reach
    return out


def _cut(pts: NDArray[np.float64], spacing: float, res: float) -> list[NDArray[np.float64]]:
    """A boundary's cell centres in pieces no longer than about ``spacing``: k-means with
    k from the boundary's length (its cells, a curve round the robot is much longer than
    its extent), seeded by farthest-point sampling (deterministic)."""
    from scipy.cluster.vq import vq

    span = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    length = max(span, len(pts) * res)
    if length <= spacing:
        return [pts]
    k = min(int(np.ceil(length / spacing)), len(pts))
    seeds = [int(np.argmin(pts[:, 0] + pts[:, 1]))]
    d = np.linalg.norm(pts - pts[seeds[0]], axis=1)
    for _ in range(1, k):
        seeds.append(int(np.argmax(d)))
        d = np.minimum(d, np.linalg.norm(pts - pts[seeds[-1]], axis=1))
    centres = pts[seeds]
    assign = np.zeros(len(pts), np.intp)
    for _ in range(10):
        assign, _dist = vq(pts, centres)
        sums = np.zeros((k, 2))
        np.add.at(sums, assign, pts)
        counts = np.bincount(assign, minlength=k)
        new = np.where(counts[:, None] > 0, sums / np.maximum(counts, 1)[:, None], centres)
        if np.allclose(new, centres):
            break
        centres = new
    return [pts[assign == j] for j in range(k) if (assign == j).any()]


@dataclass(frozen=True)
class _Room:
    """Which cells keep ``need`` metres from everything the map shows (a tree of the
    shown cells; None: nothing shown)."""

    shown: object
    need: float

    def of(self, xy: NDArray[np.float64]) -> NDArray[np.bool_]:
        if self.shown is None:
            return np.ones(len(xy), bool)
        d = self.shown.query(xy, distance_upper_bound=self.need)[0]  # type: ignore[attr-defined]
        return np.asarray(d >= self.need, bool)


def _goals(grid: Grid2D, tree: object, stand_xy: NDArray[np.float64], room: _Room,
           sight: NDArray[np.bool_], mid: NDArray[np.float64], reach_m: float
           ) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
    """Of the standable cells within ``reach_m`` of the piece's middle with a clear line
    of sight to it: the nearest with room where one has it (else the nearest), and the
    nearest; None where none sees it."""
    idx = tree.query_ball_point(mid, reach_m)  # type: ignore[attr-defined]
    if not idx:
        return None
    idx = np.asarray(idx)
    order = idx[np.argsort(np.linalg.norm(stand_xy[idx] - mid, axis=1), kind="stable")]
    target = grid.to_cell(mid)

    def first(cells: NDArray[np.intp]) -> NDArray[np.float64] | None:
        for i in cells[:64]:
            if line_free(sight, grid.to_cell(stand_xy[i]), target):
                return stand_xy[i]
        return None

    near = first(order)
    if near is None:
        return None
    goal = first(order[room.of(stand_xy[order])])
    return (near if goal is None else goal), near


__all__ = ["COMPASS", "FrontierPiece", "compass", "frontier_pieces"]
