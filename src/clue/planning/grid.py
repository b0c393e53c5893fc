"""A 2D grid over the map frame: the one occupancy type used by the simulator (true
grid) and by the map (grid estimated from depth rays)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FREE, OCCUPIED, UNKNOWN = 0, 1, -1


@dataclass
class Grid2D:
    """Cells ``data[iy, ix]`` of ``resolution`` metres; cell (0, 0) has its lower-left
    corner at ``origin``. Values: FREE (0), OCCUPIED (1), UNKNOWN (-1)."""

    data: NDArray[np.int8]
    origin: tuple[float, float]
    resolution: float

    @property
    def shape(self) -> tuple[int, int]:
        return (int(self.data.shape[0]), int(self.data.shape[1]))

    def to_cell(self, xy: NDArray[np.float64] | tuple[float, float]) -> tuple[int, int]:
        """(iy, ix) of the cell containing a point (may be outside the grid)."""
        x, y = float(xy[0]), float(xy[1])
        return (int(np.floor((y - self.origin[1]) / self.resolution)),
                int(np.floor((x - self.origin[0]) / self.resolution)))

    def to_cells(self, xy: NDArray[np.float64]) -> NDArray[np.intp]:
        """(n, 2) array of (iy, ix) for (n, 2) points."""
        ij = np.floor((xy[:, ::-1] - np.array(self.origin[::-1])) / self.resolution)
        return ij.astype(np.intp)

    def to_xy(self, cell: tuple[int, int]) -> NDArray[np.float64]:
        """Centre of a cell."""
        iy, ix = cell
        return np.array([self.origin[0] + (ix + 0.5) * self.resolution,
                         self.origin[1] + (iy + 0.5) * self.resolution])

    def inside(self, cell: tuple[int, int]) -> bool:
        return 0 <= cell[0] < self.data.shape[0] and 0 <= cell[1] < self.data.shape[1]

    def value_at(self, xy: NDArray[np.float64] | tuple[float, float]) -> int:
        c = self.to_cell(xy)
        return int(self.data[c]) if self.inside(c) else UNKNOWN

    def inflated(self, radius: float, unknown_blocks: bool = True) -> NDArray[np.bool_]:
        """Boolean 'blocked' mask: occupied (and optionally unknown) cells grown by a disc
        of ``radius`` metres, the configuration space of a round robot."""
        from scipy.ndimage import binary_dilation

        blocked = self.data == OCCUPIED
        if unknown_blocks:
            blocked = blocked | (self.data == UNKNOWN)
        r = int(np.ceil(radius / self.resolution))
        if r <= 0:
            return blocked
        yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
        disc = (xx**2 + yy**2) <= (radius / self.resolution) ** 2
        out: NDArray[np.bool_] = binary_dilation(blocked, structure=disc)
        return out


def small_holes(mask: NDArray[np.bool_], resolution: float, max_m2: float) -> NDArray[np.bool_]:
    """The parts of ``mask`` (unseen cells, say) that are enclosed (touch no edge of the
    grid) and smaller than ``max_m2``: the unseen floor round the robot's feet, the
    shadow behind a table."""
    from scipy import ndimage

    labels, n = ndimage.label(mask, structure=np.ones((3, 3), bool))
    if n == 0:
        return np.zeros_like(mask)
    sizes = np.bincount(labels.ravel(), minlength=n + 1) * resolution * resolution
    edge = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    hole = sizes < max_m2
    hole[0] = False
    hole[edge] = False
    out: NDArray[np.bool_] = hole[labels]
    return out
