"""The 2D traversability grid the robot builds from its own depth rays.

Per frame, every sampled ray votes. The cell of an endpoint between ``floor_max`` and
``robot_height`` gets an obstacle vote in its slice of height (one cell high); every
cell a ray crosses gets a free vote in the slice it crosses it in. Across frames a cell
is occupied while, in some slice, its obstacle votes are at least ``occupied_ratio`` of
that slice's free votes, so an object that moves away is cleared after a few looks by
the rays that now pass where it was, and only by those: the floor seen under a bench
says nothing about the bench top at 0.8 m over it, and the rays beneath a 4 m bench,
however many, do not make it a place to stand. An obstacle vote beats a free vote of
its slice within a frame.

A cell is free (rather than unknown) where a ray crossed it within ``free_band`` of
the floor, or ended on the floor in it, and nothing holds it. A ray higher up says
nothing about the column below it: one passing over a bin to the wall behind must not
clear the bin's far side, or a viewpoint could be planned behind it. The robot's own
footprint is free wherever a frame was taken: it stood there, although its camera never
sees the floor beneath it. Anything no higher than ``floor_max`` is floor: 0.1 m by
default hides a drip stand's 6 cm base or a pallet truck's forks, which 0.05 shows.

A pixel with no depth return whose ray points at the floor within range votes that the
cell where it would have met the floor has *no floor*: the edge of the drivable world (a
drop, the end of the ground), which no drive there would make known. Such a cell, with no
other vote, is :meth:`void`: looked at, and nothing there to stand on.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from clue.planning.grid import FREE, OCCUPIED, UNKNOWN, Grid2D
from clue.types import ROBOT_RADIUS, Frame

MAX_GRID_BYTES = 2_000_000_000  # of the vote arrays; a grid this big has a wrong resolution
# or a wrong pose behind it (a 100 x 100 m floor at 0.1 m takes 40 MB)


class GridTooLarge(ValueError):
    """The grid would outgrow :data:`MAX_GRID_BYTES`; the message says by how much and
    which setting to change."""


def slices_for(resolution: float, robot_height: float, floor_max: float) -> int:
    """Height slices of one cell high between the floor and the robot's height."""
    return max(int(np.ceil((robot_height - floor_max) / resolution - 1e-9)), 1)


def grid_bytes(width_m: float, depth_m: float, resolution: float, robot_height: float,
               floor_max: float) -> int:
    """The bytes of the vote arrays of a grid covering ``width_m`` x ``depth_m``: two
    per slice and two for the whole column, float32 each."""
    cells = math.ceil(width_m / resolution) * math.ceil(depth_m / resolution)
    return cells * 4 * (2 * slices_for(resolution, robot_height, floor_max) + 2)


class OccupancyMap:
    """Vote counts over a grid that grows to cover whatever the rays reach, up to
    :data:`MAX_GRID_BYTES`."""

    def __init__(self, resolution: float = 0.1, floor_max: float = 0.1,
                 robot_height: float = 1.2, robot_radius: float = ROBOT_RADIUS, stride: int = 4,
                 max_depth: float = 10.0, occupied_ratio: float = 0.5,
                 free_band: float = 0.3) -> None:
        if resolution <= 0 or stride < 1 or robot_height <= floor_max:
            raise ValueError("need resolution > 0, stride >= 1 and robot_height > floor_max")
        self.resolution, self.floor_max, self.robot_height = resolution, floor_max, robot_height
        self.robot_radius, self.stride, self.max_depth = robot_radius, stride, max_depth
        self.occupied_ratio = occupied_ratio
        self.free_band = free_band
        self.origin = np.zeros(2)  # lower-left corner of cell (0, 0)
        self.free_votes = np.zeros((0, 0), np.float32)
        self.occ_votes = np.zeros((0, 0), np.float32)
        # Per slice of height from ``floor_max`` up: rays that crossed a cell there, and
        # obstacles there (slices, rows, columns). ``occ_votes`` (any obstacle in the
        # column) is still kept and saved: a map saved before the slices has only it.
        self.slice_h = resolution
        self.n_slices = slices_for(resolution, robot_height, floor_max)
        # A map saved before the slices: its obstacles (``occ_votes``) are weighed
        # against the free band's rays, as they were then.
        self.legacy_low = False
        self.slice_free_votes: NDArray[np.float32] = np.zeros((self.n_slices, 0, 0), np.float32)
        self.slice_occ_votes: NDArray[np.float32] = np.zeros((self.n_slices, 0, 0), np.float32)
        self.void_votes = np.zeros((0, 0), np.float32)  # no floor where rays expected it
        # Counts every change of the votes: what is derived from the grid (it, and the
        # standing space grounding plans viewpoints in) is computed once per version, as
        # a field's grid of millions of cells costs tenths of a second to derive.
        self.version = 0
        self._grid: tuple[int, Grid2D] | None = None

    # ------------------------------------------------------------------ fusion
    def integrate(self, frame: Frame) -> None:
        """Vote with the rays of every ``stride``-th pixel of one frame."""
        p32, pix = frame.points_world(self.stride)
        cam = frame.cam_to_world[:3, 3].astype(np.float64)
        pts = p32[frame.depth.ravel()[pix] <= self.max_depth].astype(np.float64)
        z = pts[:, 2]
        floor = z <= self.floor_max
        obstacle = ~floor & (z < self.robot_height)
        void_xy = self._void_points(frame, cam)
        self._ensure(np.vstack([pts[:, :2], cam[None, :2], void_xy]),
                     margin=self.robot_radius + 1.0)

        shape = self.free_votes.shape
        size = shape[0] * shape[1]
        free = np.zeros(size, bool)
        occ = np.zeros_like(free)
        slice_free = np.zeros(self.n_slices * size, bool)
        slice_occ = np.zeros_like(slice_free)
        self._mark_ray_free(free, slice_free, cam, pts, obstacle)
        free[self._flat(np.vstack([pts[floor, :2], self._footprint(cam[:2])]))] = True
        void = np.zeros_like(free)
        void[self._flat(void_xy)] = True
        occ[self._flat(pts[obstacle, :2])] = True
        s = np.minimum(((z[obstacle] - self.floor_max) / self.slice_h).astype(np.intp),
                       self.n_slices - 1)
        slice_occ[s * size + self._flat(pts[obstacle, :2])] = True
        # An obstacle seen in this frame outweighs rays grazing its cell: any obstacle in
        # the column the free band's rays, one in its own slice the rays there.
        free &= ~occ
        slice_free &= ~slice_occ
        self.free_votes += free.reshape(shape)
        self.occ_votes += occ.reshape(shape)
        self.slice_free_votes += slice_free.reshape(self.n_slices, *shape)
        self.slice_occ_votes += slice_occ.reshape(self.n_slices, *shape)
        self.void_votes += void.reshape(shape)
        self.version += 1

    def _void_points(self, frame: Frame, cam: NDArray[np.float64]) -> NDArray[np.float64]:
        """Where the rays of every ``stride``-th pixel with no return would have met the
        floor plane, within range: floor that is missing, ``(n, 2)``."""
        s = self.stride
        sub = frame.depth[::s, ::s]
        vs, us = np.nonzero(sub <= 0)
        if len(vs) == 0:
            return np.zeros((0, 2))
        k = frame.intrinsics
        ray = np.stack([(us * s - k.cx) / k.fx, (vs * s - k.cy) / k.fy, np.ones(len(us))], axis=1)
        d = ray @ frame.cam_to_world[:3, :3].T  # world direction per unit of z-depth
        down = d[:, 2] < -1e-6
        t = np.where(down, -cam[2] / np.where(down, d[:, 2], -1.0), np.inf)
        hit = down & (t <= self.max_depth) & (t > 0)
        out: NDArray[np.float64] = cam[None, :2] + t[hit, None] * d[hit, :2]
        return out

    def _has_slices(self) -> bool:
        """Whether the votes per slice of height are kept (a map saved before them: no)."""
        return not self.legacy_low and self.slice_free_votes.shape[1:] == self.free_votes.shape

    def seen_clear_above(self, height: float) -> NDArray[np.bool_]:
        """Cells a ray crossed free at ``height`` or above (up to the robot's height), on
        the grid of :meth:`grid`: the floor seen under a truck's body or a bench is no
        room to stand in, the air seen over it is. A map saved before the slices: every
        cell seen free."""
        if not self._has_slices():
            return self.free_votes > 0
        lo = min(max(int((height - self.floor_max) / self.slice_h), 0), self.n_slices - 1)
        return np.asarray((self.slice_free_votes[lo:] > 0).any(axis=0), bool)

    def seen_clear_between(self, xy: NDArray[np.floating], z0: float, z1: float
                           ) -> NDArray[np.bool_]:
        """For each point ``(n, 2)``, whether the map cannot say that the space there
        between heights ``z0`` and ``z1`` was hidden: a ray crossed its cell free in a
        slice of that band more often than anything was seen there, or the band lies
        above the slices (up to the robot's height: above it nothing was recorded), or
        the point lies outside the grid. A map saved before the slices: cells seen free
        at all, or outside."""
        pts = np.asarray(xy, np.float64).reshape(-1, 2)
        ix = np.floor((pts[:, 0] - self.origin[0]) / self.resolution).astype(np.intp)
        iy = np.floor((pts[:, 1] - self.origin[1]) / self.resolution).astype(np.intp)
        h, w = self.free_votes.shape
        inside = (ix >= 0) & (iy >= 0) & (ix < w) & (iy < h)
        out = np.ones(len(pts), bool)
        lo = int(np.floor((z0 - self.floor_max) / self.slice_h))
        if not inside.any() or lo >= self.n_slices:
            return out
        iy, ix = iy[inside], ix[inside]
        if not self._has_slices():
            out[inside] = self.free_votes[iy, ix] > 0
            return out
        lo = max(lo, 0)
        hi = min(max(int(np.floor((z1 - self.floor_max) / self.slice_h)), lo), self.n_slices - 1)
        free = self.slice_free_votes[lo:hi + 1, iy, ix]
        occ = self.slice_occ_votes[lo:hi + 1, iy, ix]
        out[inside] = ((free > 0) & (occ < self.occupied_ratio * free)).any(axis=0)
        return out

    def void(self) -> NDArray[np.bool_]:
        """Cells the camera looked at and found no floor in (and nothing else), on the
        grid of :meth:`grid`."""
        return (self.void_votes > 0) & (self.free_votes == 0) & (self.occ_votes == 0)

    def _mark_ray_free(self, free: NDArray[np.bool_], slices: NDArray[np.bool_],
                       cam: NDArray[np.float64], pts: NDArray[np.float64],
                       obstacle: NDArray[np.bool_]) -> None:
        """Mark in ``free`` (the flat grid) the cells of samples along every ray, at
        0.7-cell spacing, below robot height and short of an obstacle's own cell, that
        lie in the free band; in ``slices`` all of them, each in its slice of height."""
        from clue.mapping.kernels import mark_ray_cells  # numba: loaded when first used

        delta = pts - cam
        length = np.hypot(delta[:, 0], delta[:, 1])
        step = self.resolution * 0.7  # dense enough that a ray skips no cell it crosses
        # Rays to points above the robot count only while they are below robot height.
        t_end = np.ones(len(pts))
        up = delta[:, 2] > 1e-9
        cross = (self.robot_height - cam[2]) / np.where(up, delta[:, 2], 1.0)
        t_end = np.where(up, np.clip(cross, 0.0, 1.0), t_end)
        # Stop a cell short of an obstacle so its own cell is not voted free.
        t_end = np.where(obstacle, np.maximum(t_end - self.resolution / np.maximum(length, 1e-9),
                                              0.0), t_end)
        n = np.ceil(length * t_end / step).astype(np.intp)
        # Only where the ray runs close to the floor does it show the whole column free.
        # The samples are many (~40 per ray): marked where they are made, not gathered.
        mark_ray_cells(free, cam, delta, n, t_end, self.floor_max + self.free_band,
                       self.origin, self.resolution, self.free_votes.shape, slices=slices,
                       slice_h=self.slice_h, slice_base=self.floor_max)

    def _footprint(self, xy: NDArray[np.float64]) -> NDArray[np.float64]:
        r = self.robot_radius
        g = np.arange(-r, r + 1e-9, self.resolution / 2)
        gx, gy = np.meshgrid(g, g)
        disc = (gx**2 + gy**2) <= r**2
        return np.c_[gx[disc], gy[disc]] + xy

    # ------------------------------------------------------------------ storage
    def _flat(self, xy: NDArray[np.float64]) -> NDArray[np.intp]:
        inv = 1.0 / self.resolution
        ix = ((xy[:, 0] - self.origin[0]) * inv).astype(np.intp)  # >= 0: the grid covers xy
        iy = ((xy[:, 1] - self.origin[1]) * inv).astype(np.intp)
        return iy * self.free_votes.shape[1] + ix

    def _ensure(self, xy: NDArray[np.float64], margin: float) -> None:
        """Grow the grid (in whole cells, keeping the origin aligned) to cover ``xy``."""
        res = self.resolution
        lo = np.floor((xy.min(axis=0) - margin) / res) * res
        hi = np.ceil((xy.max(axis=0) + margin) / res) * res
        ny, nx = self.free_votes.shape
        if ny and nx:
            cur_lo, cur_hi = self.origin, self.origin + np.array([nx, ny]) * res
            if np.all(lo >= cur_lo - 1e-9) and np.all(hi <= cur_hi + 1e-9):
                return
            lo, hi = np.minimum(lo, cur_lo), np.maximum(hi, cur_hi)
        size = np.round((hi - lo) / res).astype(int)
        need = grid_bytes(size[0] * res, size[1] * res, res, self.robot_height, self.floor_max)
        if need > MAX_GRID_BYTES:  # before allocating, not as a MemoryError after
            far = xy[np.argmax(np.abs(xy).max(axis=1))]
            raise GridTooLarge(
                f"the occupancy grid would grow to {size[0]} x {size[1]} cells x "
                f"{self.n_slices} height slices ({need / 1e9:.3g} GB, at most "
                f"{MAX_GRID_BYTES / 1e9:g} GB) to reach ({far[0]:.4g}, {far[1]:.4g}) m: "
                f"raise map.grid_resolution (now {res:g} m), or check the camera poses")
        shift = np.round((self.origin - lo) / res).astype(int) if ny and nx else np.zeros(2, int)
        for name in ("free_votes", "occ_votes", "slice_free_votes", "slice_occ_votes",
                     "void_votes"):
            old = getattr(self, name)
            new = np.zeros((*old.shape[:-2], size[1], size[0]), np.float32)
            new[..., shift[1]:shift[1] + ny, shift[0]:shift[0] + nx] = old
            setattr(self, name, new)
        self.origin = lo
        self.version += 1

    def grid(self) -> Grid2D:
        """The current estimate as a :class:`Grid2D` (FREE / OCCUPIED / UNKNOWN), the
        caller's own copy (derived once per :attr:`version`)."""
        if self._grid is None or self._grid[0] != self.version:
            self._grid = (self.version, self._derive_grid())
        g = self._grid[1]
        return Grid2D(data=g.data.copy(), origin=g.origin, resolution=g.resolution)

    def _derive_grid(self) -> Grid2D:
        data = np.full(self.free_votes.shape, UNKNOWN, np.int8)
        data[self.free_votes > 0] = FREE
        occ = ((self.slice_occ_votes > 0)
               & (self.slice_occ_votes >= self.occupied_ratio * self.slice_free_votes)).any(axis=0)
        if self.legacy_low:
            occ |= (self.occ_votes > 0) & (self.occ_votes >= self.occupied_ratio
                                           * self.free_votes)
        data[occ] = OCCUPIED
        return Grid2D(data=data, origin=(float(self.origin[0]), float(self.origin[1])),
                      resolution=self.resolution)

    def arrays(self) -> dict[str, NDArray[np.generic]]:
        return {"occ_origin": self.origin.copy(), "occ_free": self.free_votes,
                "occ_occupied": self.occ_votes, "occ_free_slices": self.slice_free_votes,
                "occ_occupied_slices": self.slice_occ_votes, "occ_void": self.void_votes}

    def load_arrays(self, origin: NDArray[np.floating], free: NDArray[np.floating],
                    occupied: NDArray[np.floating], free_slices: NDArray[np.floating] | None = None,
                    occupied_slices: NDArray[np.floating] | None = None,
                    void: NDArray[np.floating] | None = None) -> None:
        """Restore :meth:`arrays` (validated: a file may be corrupt). Without the slices'
        votes (a map saved before they were kept) they hold none, and the old rule on
        ``occupied`` decides."""
        none = np.zeros((self.n_slices, *free.shape), np.float32)
        self.legacy_low = free_slices is None or occupied_slices is None
        if free_slices is None or occupied_slices is None:
            free_slices, occupied_slices = none, none
        if origin.shape != (2,) or free.ndim != 2 or free.shape != occupied.shape or not (
                free_slices.shape == occupied_slices.shape == none.shape):
            raise ValueError(f"inconsistent occupancy arrays: origin {origin.shape}, "
                             f"free {free.shape}, occupied {occupied.shape}, slices "
                             f"{free_slices.shape} and {occupied_slices.shape}")
        self.origin = origin.astype(np.float64)
        self.free_votes = free.astype(np.float32)
        self.occ_votes = occupied.astype(np.float32)
        self.slice_free_votes = free_slices.astype(np.float32)
        self.slice_occ_votes = occupied_slices.astype(np.float32)
        # a map saved before the votes for missing floor holds none
        self.void_votes = (void.astype(np.float32) if void is not None and void.shape == free.shape
                           else np.zeros(free.shape, np.float32))
        self.version += 1
