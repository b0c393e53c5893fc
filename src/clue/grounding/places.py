"""Places: the robot's map cut into rooms, corridors and open areas, with doors between.

The segmentation is the distance-transform watershed of room segmentation (Bormann et
al., "Room segmentation: survey, implementation, and analysis", ICRA 2016), on what the
robot's own map shows:

1. *Structure*: cells holding voxels higher than ``tall_m`` (walls, façades, tall
   shelving): furniture below it does not cut a room in two, a wall does.
2. *Space*: every cell the map has seen that is not structure (free floor and low
   furniture alike).
3. The distance of each space cell to the nearest structure or unseen cell; the *cores*
   are where that distance exceeds ``door_m`` (a door's half width): doors and narrow
   passages are below it, so each room keeps a core of its own.
4. A watershed of the space from the cores (scikit-image), uphill in the distance map:
   every space cell joins the core it drains to, and two places meet at the narrowest
   cross-section between them, a door.
5. Open ground (outdoors, a hall) is one region of space; it is cut where what the floor
   looks like changes (the map's own features of the floor voxels: asphalt, grass, a
   gravel track), and what is still larger than ``max_m2`` into tiles fixed in the map
   frame (``tile_m`` a side), so that they stay put as the map grows. The floor's looks
   are found by hierarchical region merging on the floor's coarse cells (on their
   region adjacency graph, most alike pair first, each region compared by its mean:
   centroid linkage): cells that look the same start as one region, and two
   neighbouring regions merge while their mean looks stay alike. Linking single cells
   (connected components of alike neighbours) leaks from one floor into the next through
   the cells on their border, whose voxels mix both; a region's mean does not. Pieces of
   one look a few metres apart (a track seen in stretches) are one place.

Places smaller than ``min_m2`` are parts of their largest neighbour. Between two places
a door is where their boundary is narrowest (at most ``max_door_m`` wide); places that
touch over a wider boundary are neighbours without a door ("open to").

Everything here reads the robot's map only (its occupancy grid and voxels); nothing
knows the scene's areas, which ``clue bench places`` compares the places with.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from clue.mapping.language_map import LanguageMap
from clue.planning.grid import FREE, OCCUPIED, UNKNOWN, Grid2D, small_holes
from clue.types import ROBOT_RADIUS

PLACE_REACH = 0.6  # m: a point on structure or furniture takes the nearest place this near


@dataclass(frozen=True)
class PlaceConfig:
    tall_m: float = 1.7  # voxels above this are structure (walls, façades)
    door_m: float = 0.75  # free space narrower than twice this is a door or a passage
    min_core_m2: float = 0.3  # a room's core must be at least this big
    min_m2: float = 3.0  # smaller places are parts of their largest neighbour
    max_door_m: float = 2.2  # a boundary at least this wide everywhere is open, no door
    floor_alike: float = 0.85  # floors whose mean features are less alike than this differ
    floor_same: float = 0.97  # neighbouring floor cells this alike start as one region
    floor_cell_m: float = 1.0  # the floor's look is compared in cells of this size
    floor_gap_m: float = 3.0  # pieces of one look at most this far apart are one place
    split_m2: float = 50.0  # regions larger than this are cut where the floor's look changes
    # Open ground larger than this (a hectare: a field, a car park of 300 cars) is cut
    # into tiles of ``tile_m`` a side, fixed in the map frame; a field of one crop is
    # one place up to that size, as a person would name it.
    max_m2: float = 10000.0
    tile_m: float = 100.0
    hole_m2: float = 2.5  # unseen pockets smaller than this inside seen space are space
    # A thing seen on unseen ground this near open ground's seen floor lies in it (far
    # off, the rays reach the things standing on a field before any of its floor).
    beyond_m: float = 8.0


@dataclass
class Place:
    """One place: its cells (in ``PlaceMap.labels``), size and where it is."""

    id: int  # its label in PlaceMap.labels (1-based)
    cells: int
    area_m2: float
    center: tuple[float, float]  # a point inside it (its most interior cell)
    bbox: tuple[float, float, float, float]  # x0, y0, x1, y1
    floor: NDArray[np.float32] | None = field(default=None, repr=False)  # unit mean floor feature
    open_ground: bool = False  # cut from open ground by its floor or a tile


@dataclass(frozen=True)
class Door:
    """Where two places meet: ``xy`` the middle of their narrowest passage, ``width_m``
    its width; ``door`` False when they are open to each other over a wide boundary."""

    a: int
    b: int
    xy: tuple[float, float]
    width_m: float
    door: bool = True


@dataclass
class PlaceMap:
    labels: NDArray[np.int32]  # per grid cell, 0: no place (structure, unseen)
    grid: Grid2D
    places: dict[int, Place]
    doors: list[Door]
    beyond_m: float = 0.0  # how far past open ground's seen floor a point still lies in it

    def place_at(self, xy: tuple[float, float] | NDArray[np.floating],
                 reach: float = PLACE_REACH) -> int:
        """The place at a map point (0: none); a point on structure or furniture takes
        the nearest place within ``reach`` metres; a point on unseen ground (a thing
        seen across a field whose floor the rays never reached) the nearest open
        ground within ``beyond_m``: outdoors no wall parts the ground between."""
        cy, cx = self.grid.to_cell((float(xy[0]), float(xy[1])))
        h, w = self.labels.shape
        inside = 0 <= cy < h and 0 <= cx < w
        if inside and self.labels[cy, cx]:
            return int(self.labels[cy, cx])
        got = self._nearest(cy, cx, reach)
        if got or not inside or self.beyond_m <= reach \
                or self.grid.data[cy, cx] != UNKNOWN:
            return got
        got = self._nearest(cy, cx, self.beyond_m)
        return got if got and self.places[got].open_ground else 0

    def _nearest(self, cy: int, cx: int, reach: float) -> int:
        """The place of the nearest placed cell within ``reach`` metres of a cell."""
        h, w = self.labels.shape
        r = int(np.ceil(reach / self.grid.resolution))
        y0, y1, x0, x1 = max(cy - r, 0), min(cy + r + 1, h), max(cx - r, 0), min(cx + r + 1, w)
        if y0 >= y1 or x0 >= x1:
            return 0
        win = self.labels[y0:y1, x0:x1]
        ys, xs = np.nonzero(win)
        if len(ys) == 0:
            return 0
        d = (ys + y0 - cy) ** 2 + (xs + x0 - cx) ** 2
        i = int(np.argmin(d))
        return int(win[ys[i], xs[i]]) if d[i] <= r * r else 0


def segment_places(lmap: LanguageMap, config: PlaceConfig | None = None) -> PlaceMap:
    """The places of ``lmap`` as it stands (see the module's docstring)."""
    from scipy import ndimage
    from skimage.segmentation import watershed

    cfg = config or PlaceConfig()
    grid = lmap.grid()
    res = grid.resolution
    tall = _tall_cells(lmap, grid, cfg.tall_m)
    unknown = grid.data == UNKNOWN
    # unseen pockets inside what was seen (round the robot's feet, behind a table) are
    # part of the place around them
    space = (~unknown | small_holes(unknown, res, cfg.hole_m2)) & ~tall
    dist = ndimage.distance_transform_edt(space) * res
    cores, n = ndimage.label(dist > cfg.door_m, structure=np.ones((3, 3), bool))
    if n:
        sizes = ndimage.sum_labels(np.ones_like(cores), cores, index=np.arange(1, n + 1))
        small = np.flatnonzero(sizes * res * res < cfg.min_core_m2) + 1
        cores[np.isin(cores, small)] = 0
    labels = watershed(-dist, markers=cores, mask=space).astype(np.int32)
    rooms = int(labels.max())
    floor = _floor_voxels(lmap, grid)
    labels = _split_open_ground(floor, grid, labels, cfg)
    opened = labels > rooms  # cut from open ground (the split numbers its parts after)
    labels = _merge_small(labels, res, cfg.min_m2)
    labels = _relabel(labels)
    places = _describe(labels, grid, dist)
    if len(places):
        on = labels > 0
        share = np.bincount(labels[on], weights=opened[on], minlength=len(places) + 1)
        cells = np.bincount(labels[on], minlength=len(places) + 1)
        for pid, p in places.items():
            p.open_ground = bool(share[pid] * 2 > cells[pid])
    floors = _floor_features(floor, grid, labels)
    for pid, f in floors.items():
        places[pid].floor = f
    doors = _doors(labels, grid, dist, cfg)
    return PlaceMap(labels, grid, places, doors, beyond_m=cfg.beyond_m)


# ---------------------------------------------------------------------- the steps


def _tall_cells(lmap: LanguageMap, grid: Grid2D, tall_m: float) -> NDArray[np.bool_]:
    """Grid cells holding voxels above ``tall_m``: structure."""
    vm = lmap.voxels
    tall = np.zeros(grid.shape, bool)
    if len(vm) == 0:
        return tall
    c = vm.centers()
    sel = c[:, 2] > tall_m
    cells = grid.to_cells(c[sel, :2].astype(np.float64))
    ok = (cells[:, 0] >= 0) & (cells[:, 0] < grid.shape[0]) & (cells[:, 1] >= 0) \
        & (cells[:, 1] < grid.shape[1])
    tall[cells[ok, 0], cells[ok, 1]] = True
    return tall


def _floor_voxels(lmap: LanguageMap, grid: Grid2D
                  ) -> tuple[NDArray[np.int64], NDArray[np.float32]] | None:
    """The map's floor voxels (below its floor band's top): their grid cells (row,
    column, as the grid rounds them; not clipped to it) and unit features, decoded once
    for the floor's looks and the places' floors (None: an empty map)."""
    vm = lmap.voxels
    if len(vm) == 0:
        return None
    c = vm.centers()
    low = np.flatnonzero(c[:, 2] < lmap.config.floor_max)
    cells = grid.to_cells(c[low, :2].astype(np.float64))
    return cells, vm.features[low].astype(np.float32) * vm.inv_norm[low][:, None]


def _floor_grid(floor: tuple[NDArray[np.int64], NDArray[np.float32]] | None, grid: Grid2D,
                cell_m: float) -> tuple[NDArray[np.float32], NDArray[np.bool_], int]:
    """The unit mean feature of the floor voxels (:func:`_floor_voxels`) in each
    ``cell_m`` cell (coarse cells of the grid, ``k`` grid cells a side):
    ``(features (H, W, d), seen (H, W), k)``."""
    k = max(1, round(cell_m / grid.resolution))
    h, w = -(-grid.shape[0] // k), -(-grid.shape[1] // k)
    if floor is None:
        return np.zeros((h, w, 1), np.float32), np.zeros((h, w), bool), k
    cells, f = floor
    cells = cells // k
    ok = (cells[:, 0] >= 0) & (cells[:, 0] < h) & (cells[:, 1] >= 0) & (cells[:, 1] < w)
    flat = cells[ok, 0] * w + cells[ok, 1]
    # summed in float32 in the voxels' order, as numpy's add.at did (which took 9 s on
    # the field's two million floor voxels)
    sums = sum_by(flat, f[ok], h * w, np.float32)
    norm = np.linalg.norm(sums, axis=1)
    seen = norm > 0
    sums[seen] /= norm[seen][:, None]
    return sums.reshape(h, w, f.shape[1]), seen.reshape(h, w), k


def _split_open_ground(floor: tuple[NDArray[np.int64], NDArray[np.float32]] | None,
                       grid: Grid2D, labels: NDArray[np.int32], cfg: PlaceConfig
                       ) -> NDArray[np.int32]:
    """Regions larger than ``split_m2`` cut where the floor's look (of the floor voxels
    ``floor``, :func:`_floor_voxels`) changes, then into fixed tiles where larger than
    ``max_m2``."""
    from scipy import ndimage

    res = grid.resolution
    big = [int(r) for r in np.unique(labels) if r and
           (labels == r).sum() * res * res > cfg.split_m2]
    if not big:
        return labels
    feats, seen, k = _floor_grid(floor, grid, cfg.floor_cell_m)
    out = labels.copy()
    nxt = int(labels.max()) + 1
    grow = max(1, round(0.5 * cfg.floor_gap_m / res))  # grid cells each piece reaches out
    h, w = labels.shape
    for r in big:
        mask = labels == r
        # coarse cells of this region, and which neighbours look alike
        coarse = np.zeros(seen.shape, bool)
        ys, xs = np.nonzero(mask)
        coarse[ys // k, xs // k] = True
        coarse &= seen
        kinds = _alike_regions(feats, coarse, cfg.floor_alike, cfg.floor_same,
                               max(1, round(cfg.floor_gap_m / cfg.floor_cell_m)))
        for kind, box in enumerate(ndimage.find_objects(kinds), start=1):
            if box is None:
                continue
            # the kind's window on the grid, with room for its pieces to reach out
            y0, x0 = max(box[0].start * k - grow, 0), max(box[1].start * k - grow, 0)
            y1, x1 = min(box[0].stop * k + grow, h), min(box[1].stop * k + grow, w)
            cy0, cx0 = y0 // k, x0 // k
            coarse_kind = kinds[cy0:-(-y1 // k), cx0:-(-x1 // k)] == kind
            fine = np.repeat(np.repeat(coarse_kind, k, axis=0), k, axis=1)
            oy, ox = y0 - cy0 * k, x0 - cx0 * k
            cells = mask[y0:y1, x0:x1] & fine[oy:oy + y1 - y0, ox:ox + x1 - x0]
            # pieces of this look with less than floor_gap_m between them are one
            near = ndimage.binary_dilation(cells, iterations=grow)
            sub, _ = ndimage.label(near, structure=np.ones((3, 3), bool))
            sub[~cells] = 0
            for j, piece in enumerate(ndimage.find_objects(sub), start=1):
                if piece is None:
                    continue
                py, px = np.nonzero(sub[piece] == j)
                py, px = py + piece[0].start + y0, px + piece[1].start + x0
                for ty, tx in _tiles(py, px, grid, cfg):
                    out[ty, tx] = nxt
                    nxt += 1
        # cells of the region with no floor seen in their coarse cell (under and round
        # what stands on it, far ground the rays reached but no floor voxel did): the
        # nearest piece's, as they are the same space
        rest = mask & (out == r)
        if rest.any():
            box = (slice(int(ys.min()), int(ys.max()) + 1), slice(int(xs.min()), int(xs.max()) + 1))
            win, left = out[box], rest[box]
            placed = mask[box] & ~left
            if placed.any():
                _, (iy, ix) = ndimage.distance_transform_edt(~placed, return_indices=True)
                win[left] = win[iy[left], ix[left]]
            else:
                win[left] = 0
    return out


def _alike_regions(feats: NDArray[np.float32], mask: NDArray[np.bool_], alike: float,
                   same: float, reach: int = 1) -> NDArray[np.int32]:
    """The ``mask`` cells (unit features ``feats``) in regions of one look, labelled 1..n
    (0 elsewhere): 4-neighbours at least ``same`` alike start as one region; then,
    most alike first, two regions whose unit mean features are at least ``alike`` alike
    merge, their mean the mean of all their cells (centroid linkage). Regions are
    neighbours when two of their cells are within ``reach`` cells along a row or column:
    what lies between them was not seen."""
    import heapq

    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    h, w = mask.shape
    out = np.zeros((h, w), np.int32)
    ys, xs = np.nonzero(mask)
    n = len(ys)
    if n == 0:
        return out
    idx = np.full((h, w), -1, np.int64)
    idx[ys, xs] = np.arange(n)
    pairs_a, pairs_b, seeds = [], [], []
    for d in range(1, reach + 1):
        for dy, dx in ((0, d), (d, 0)):
            both = mask[: h - dy, : w - dx] & mask[dy:, dx:]
            ay, ax = np.nonzero(both)
            pairs_a.append(idx[ay, ax])
            pairs_b.append(idx[ay + dy, ax + dx])
            seeds.append(np.einsum("ij,ij->i", feats[ay, ax], feats[ay + dy, ax + dx]) >= same
                         if d == 1 else np.zeros(len(ay), bool))
    ea, eb, seed = np.concatenate(pairs_a), np.concatenate(pairs_b), np.concatenate(seeds)
    graph = coo_matrix((np.ones(int(seed.sum())), (ea[seed], eb[seed])), shape=(n, n))
    _, comp = connected_components(graph, directed=False)
    r = int(comp.max()) + 1
    sums = sum_by(comp, feats[ys, xs], r)
    unit = sums / np.maximum(np.linalg.norm(sums, axis=1, keepdims=True), 1e-12)
    ca, cb = comp[ea], comp[eb]
    cross = ca != cb
    edges = np.unique(np.sort(np.c_[ca[cross], cb[cross]], axis=1), axis=0)
    nbrs: list[set[int]] = [set() for _ in range(r)]
    for a, b in edges.tolist():
        nbrs[a].add(b)
        nbrs[b].add(a)
    sims = np.einsum("ij,ij->i", unit[edges[:, 0]], unit[edges[:, 1]]) if len(edges) else []
    # (-similarity, a, b, a's version, b's version): an entry is stale once either merged
    heap = [(-float(s), int(a), int(b), 0, 0) for s, (a, b) in zip(sims, edges, strict=True)
            if s >= alike]
    heapq.heapify(heap)
    version = np.zeros(r, np.int64)
    parent = np.arange(r)
    while heap:
        _, a, b, va, vb = heapq.heappop(heap)
        if parent[a] != a or parent[b] != b or version[a] != va or version[b] != vb:
            continue
        parent[b] = a
        sums[a] += sums[b]
        unit[a] = sums[a] / max(float(np.linalg.norm(sums[a])), 1e-12)
        version[a] += 1
        for c in nbrs[b]:
            nbrs[c].discard(b)
            if c != a:
                nbrs[c].add(a)
                nbrs[a].add(c)
        nbrs[a].discard(a)
        nbrs[a].discard(b)
        nbrs[b] = set()
        near = np.fromiter(nbrs[a], np.int64, len(nbrs[a]))
        if len(near):
            for c, s in zip(near.tolist(), (unit[near] @ unit[a]).tolist(), strict=True):
                if s >= alike:
                    heapq.heappush(heap, (-s, a, c, int(version[a]), int(version[c])))
    root = parent.copy()
    while True:  # each region's final owner (merges point to their survivor)
        nxt = parent[root]
        if np.array_equal(nxt, root):
            break
        root = nxt
    _, lab = np.unique(root[comp], return_inverse=True)
    out[ys, xs] = lab.astype(np.int32) + 1
    return _absorb_seams(out, feats)


def sum_by(group: NDArray[np.integer], rows: NDArray[np.floating], n: int,
            dtype: type[np.floating] = np.float64) -> NDArray[np.floating]:
    """``(n, d)``: the sum of the ``rows`` of each group, in ``dtype``, each group's
    rows added in their order (one sparse product; numpy's ``add.at`` takes seconds over
    a field's cells)."""
    from scipy import sparse

    member = sparse.csr_matrix((np.ones(len(group), dtype), (group, np.arange(len(group)))),
                               shape=(n, len(group)))
    return np.asarray(member @ rows.astype(dtype, copy=False))


def _absorb_seams(labels: NDArray[np.int32], feats: NDArray[np.float32]) -> NDArray[np.int32]:
    """Regions with no interior cell (every cell has a 4-neighbour outside it) joined to
    their most alike neighbouring region that has one: where two floors meet, the cells
    on the line hold voxels of both and look like neither, a seam a cell or two wide,
    not a floor of its own."""
    from scipy import ndimage

    n = int(labels.max())
    if n < 2:
        return labels
    inner = labels > 0
    for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
        shifted = np.roll(labels, (dy, dx), axis=(0, 1))
        inner &= shifted == labels
    inner[[0, -1], :] = False
    inner[:, [0, -1]] = False
    has_inner = np.zeros(n + 1, bool)
    has_inner[np.unique(labels[inner])] = True
    seams = [r for r in range(1, n + 1) if not has_inner[r]]
    if not seams:
        return labels
    flat = labels.ravel()
    on = np.flatnonzero(flat)
    means = sum_by(flat[on], feats.reshape(-1, feats.shape[-1])[on], n + 1)
    means /= np.maximum(np.linalg.norm(means, axis=1, keepdims=True), 1e-12)
    out = labels.copy()
    for r in seams:
        m = labels == r
        ring = ndimage.binary_dilation(m) & ~m
        nb = np.unique(labels[ring])
        nb = nb[(nb > 0) & has_inner[nb]]
        if len(nb):
            out[m] = nb[int(np.argmax(means[nb] @ means[r]))]
    return out


def _tiles(ys: NDArray[np.intp], xs: NDArray[np.intp], grid: Grid2D, cfg: PlaceConfig
           ) -> list[tuple[NDArray[np.intp], NDArray[np.intp]]]:
    """A part's cells (rows ``ys``, columns ``xs``) as they are, or, larger than
    ``max_m2``, cut along a lattice of ``tile_m`` fixed in the map frame."""
    res = grid.resolution
    if len(ys) * res * res <= cfg.max_m2:
        return [(ys, xs)]
    tx = np.floor((grid.origin[0] + (xs + 0.5) * res) / cfg.tile_m).astype(np.int64)
    ty = np.floor((grid.origin[1] + (ys + 0.5) * res) / cfg.tile_m).astype(np.int64)
    _, tile = np.unique(tx * 100003 + ty, return_inverse=True)
    return [(ys[tile == t], xs[tile == t]) for t in range(int(tile.max()) + 1)]


def _merge_small(labels: NDArray[np.int32], res: float, min_m2: float) -> NDArray[np.int32]:
    """Places under ``min_m2`` (and space left with no place) join the neighbour they
    share the longest boundary with; space with no neighbouring place stays none."""
    from scipy import ndimage

    out = labels.copy()
    space = out > 0
    for _ in range(4):  # a few passes: a small place may border only other small ones
        ids, counts = np.unique(out[out > 0], return_counts=True)
        small = ids[counts * res * res < min_m2]
        if len(small) == 0:
            break
        changed = False
        for s in small:
            m = out == s
            ring = ndimage.binary_dilation(m, structure=np.ones((3, 3), bool)) & ~m
            nb = out[ring]
            nb = nb[(nb > 0) & (nb != s)]
            if len(nb) == 0:
                continue
            vals, cnt = np.unique(nb, return_counts=True)
            out[m] = vals[int(np.argmax(cnt))]
            changed = True
        if not changed:
            break
    del space
    # what is still small borders no place: a speck of floor seen far off, past the
    # unknown, is no place of its own (it joins one once the map between is seen)
    ids, counts = np.unique(out[out > 0], return_counts=True)
    out[np.isin(out, ids[counts * res * res < min_m2])] = 0
    return out


def _relabel(labels: NDArray[np.int32]) -> NDArray[np.int32]:
    ids = np.unique(labels[labels > 0])
    lut = np.zeros(int(labels.max()) + 1 if labels.size else 1, np.int32)
    lut[ids] = np.arange(1, len(ids) + 1)
    return lut[labels]


def _describe(labels: NDArray[np.int32], grid: Grid2D, dist: NDArray[np.float64]
              ) -> dict[int, Place]:
    """Each place's size, box and centre: its most interior cell where the robot can
    stand (known free floor, clear of anything occupied by its radius and a margin), so
    that a drive to the place ends there and not on a table or a trailer's bed, which
    are space of the place too (low things do not cut a room); its most interior cell
    where it has no such cell."""
    from scipy import ndimage

    res = grid.resolution
    out: dict[int, Place] = {}
    n = int(labels.max()) if labels.size else 0
    if n == 0:
        return out
    clear = ndimage.distance_transform_edt(grid.data != OCCUPIED) * res
    stand = (grid.data == FREE) & (clear > ROBOT_RADIUS + 0.1)
    objs = ndimage.find_objects(labels)
    for pid in range(1, n + 1):
        sl = objs[pid - 1]
        if sl is None:
            continue
        m = labels[sl] == pid
        cells = int(m.sum())
        ok = m & stand[sl]
        d = np.where(ok if ok.any() else m, dist[sl], -1.0)
        iy, ix = np.unravel_index(int(np.argmax(d)), d.shape)
        cx, cy = grid.to_xy((iy + sl[0].start, ix + sl[1].start))
        x0 = grid.origin[0] + sl[1].start * res
        y0 = grid.origin[1] + sl[0].start * res
        out[pid] = Place(pid, cells, round(cells * res * res, 1), (float(cx), float(cy)),
                         (float(x0), float(y0), float(x0 + m.shape[1] * res),
                          float(y0 + m.shape[0] * res)))
    return out


def _floor_features(floor: tuple[NDArray[np.int64], NDArray[np.float32]] | None,
                    grid: Grid2D, labels: NDArray[np.int32]
                    ) -> dict[int, NDArray[np.float32]]:
    """Each place's unit mean floor feature (what its floor looks like to the map), from
    the floor voxels ``floor`` (:func:`_floor_voxels`)."""
    out: dict[int, NDArray[np.float32]] = {}
    if floor is None:
        return out
    cells, f = floor
    ok = (cells[:, 0] >= 0) & (cells[:, 0] < grid.shape[0]) & (cells[:, 1] >= 0) \
        & (cells[:, 1] < grid.shape[1])
    lab = labels[cells[ok, 0], cells[ok, 1]]
    f = f[ok]
    for pid in np.unique(lab[lab > 0]):
        s = f[lab == pid].sum(axis=0)
        nrm = float(np.linalg.norm(s))
        if nrm > 0:
            out[int(pid)] = (s / nrm).astype(np.float32)
    return out


def _doors(labels: NDArray[np.int32], grid: Grid2D, dist: NDArray[np.float64],
           cfg: PlaceConfig) -> list[Door]:
    """Where each pair of neighbouring places meets: the boundary cell with the most
    room around it (the middle of the narrowest cross-section the watershed cut)."""
    h, w = labels.shape
    if labels.size == 0:
        return []  # nothing mapped yet
    keys: list[NDArray[np.int64]] = []
    vals: list[NDArray[np.float64]] = []
    where: list[NDArray[np.intp]] = []
    for dy, dx in ((0, 1), (1, 0)):
        here = labels[: h - dy, : w - dx]
        there = labels[dy:, dx:]
        ys, xs = np.nonzero((here > 0) & (there > 0) & (here != there))
        lo = np.minimum(here[ys, xs], there[ys, xs]).astype(np.int64)
        hi = np.maximum(here[ys, xs], there[ys, xs]).astype(np.int64)
        keys.append(lo * (int(labels.max()) + 1) + hi)
        vals.append(dist[ys, xs])
        where.append(ys * w + xs)
    key = np.concatenate(keys)
    if len(key) == 0:
        return []
    val, flat = np.concatenate(vals), np.concatenate(where)
    n = int(labels.max()) + 1
    doors = []
    for k in np.unique(key):
        sel = key == k
        i = int(np.argmax(val[sel]))
        iy, ix = divmod(int(flat[sel][i]), w)
        xy = grid.to_xy((iy, ix))
        room = float(val[sel][i])
        # the passage's width: twice the room around its middle, at most its length
        width = min(2.0 * room, int(sel.sum()) * grid.resolution)
        doors.append(Door(int(k // n), int(k % n), (float(xy[0]), float(xy[1])),
                          round(width, 1), door=bool(2.0 * room < cfg.max_door_m)))
    return doors


__all__ = ["PLACE_REACH", "Door", "Place", "PlaceConfig", "PlaceMap", "segment_places", "sum_by"]
