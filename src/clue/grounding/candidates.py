"""Hypothesis grounding (§4.3): a concept in, candidate objects, viewpoints and a
suggested visiting order out.

The result is plain records, what the policy turns into observation-graph updates:
each :class:`Candidate` becomes an ``object`` node, its viewpoint a ``region`` node
joined to it by an edge, and the tour is metadata (a hint: it ignores preconditions
such as lifting an occluder).
"""

from __future__ import annotations

import re
import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from clue.mapping.language_map import LanguageMap
from clue.mapping.query import Cluster, QueryConfig, QueryResult
from clue.planning.grid import FREE, Grid2D
from clue.planning.tour import plan_tour


@dataclass(frozen=True)
class GroundingConfig:
    """``min_confidence`` is the paper's lambda (on a cluster's mean confidence);
    ``view_distance`` how far from a small candidate the robot should stand to inspect
    it (bigger objects get up to ``max_view_distance``, so they fit in view, but no
    further than a label is read from: planned 2.7-3.7 m off, a shelf's, a cabinet's and
    a life jacket's labels came back "too far away", each look wasted);
    ``clearance`` is kept between a standing robot and anything occupied or unseen on
    top of its radius, as the map's grid is an estimate of the real one.
    ``max_weak`` clusters below lambda, or more than ``relative_margin`` below the
    query's most confident cluster, are reported as weak matches (at least
    ``weak_min`` confident); ``camera_height`` and ``max_pitch_deg`` say from where and
    how steeply down the camera can look, for the line-of-sight test of a viewpoint."""

    #: None: the map's own (its encoder's temperature and background concepts).
    query: QueryConfig | None = None
    min_confidence: float = 0.75
    view_distance: float = 1.2
    max_view_distance: float = 2.4
    clearance: float = 0.1
    max_weak: int = 3
    weak_min: float = 0.6
    camera_height: float = 1.0
    max_pitch_deg: float = 45.0
    max_up_deg: float = 28.0  # the camera cannot tilt up: keep a high target inside its view
    block_hits: float = 3.0  # a voxel seen by fewer pixels does not block a line of sight
    # Near the target, a voxel whose feature is this alike to the candidate's is part of
    # it and does not block the view of it.
    alike_cosine: float = 0.8
    # A cluster this much less confident than the query's best one is a look-alike
    # (office chairs for "desk" at 0.76 beside desks at 0.92), listed as weak, not as a
    # candidate to drive to; None: lambda alone decides.
    relative_margin: float | None = 0.12

    def query_for(self, lmap: LanguageMap) -> QueryConfig:
        """The query config to use on ``lmap``: this one's if set, else the map's."""
        return self.query if self.query is not None else lmap.query_config()


APPROACH = "approach point:"  # how a viewpoint's reason starts when it is only the nearest place


class Viewpoint(NamedTuple):
    """Where to stand to look at something: ``xy`` (None: nowhere known yet, ``why`` says
    why); ``approach`` when it is only the nearest reachable place, not one known to see
    it (``why`` then says so, in words that start with APPROACH)."""

    xy: tuple[float, float] | None
    why: str = ""
    approach: bool = False


@dataclass(frozen=True)
class Candidate:
    """One candidate object: an ``object`` node, and its viewpoint a ``region`` node."""

    id: int  # 1-based, in order of confidence (weak matches continue the numbering)
    name: str  # e.g. "barrel_2" (the concept's words joined by "_", then the id)
    centroid_xyz: tuple[float, float, float]
    size: int  # voxels
    confidence: float  # mean kappa of its voxels
    viewpoint_xy: tuple[float, float] | None  # None: no usable standing point found
    focus_xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)  # on the object, to look at
    extent: tuple[float, float, float] = (0.0, 0.0, 0.0)  # w x d x h, metres
    base_z: float = 0.0  # height of its lowest voxel above the floor
    weak: bool = False  # below lambda or far below the best: a policy may choose to check it
    rows: NDArray[np.intp] = field(default_factory=lambda: np.zeros(0, np.intp), repr=False,
                                   compare=False)
    viewpoint_why: str = ""  # why there is no viewpoint, or why it is only an approach point
    approach: bool = False  # the viewpoint is only the nearest reachable place, not yet
    # one that sees it

    @property
    def viewpoint_name(self) -> str:
        return f"near_{self.name}"

    @property
    def focus_xy(self) -> tuple[float, float]:
        return (self.focus_xyz[0], self.focus_xyz[1])


@dataclass(frozen=True)
class GroundingResult:
    concept: str
    candidates: list[Candidate]
    tour_order: list[int]  # candidate ids, shortest open tour from the robot
    tour_length: float  # metres, Euclidean, via the viewpoints
    broadened_hint: str | None  # set when nothing passed lambda: what to try next
    robot_xy: tuple[float, float]
    below_threshold: int = 0  # clusters found but under lambda
    weak: list[Candidate] = field(default_factory=list)  # the best few under lambda
    query: QueryResult | None = field(default=None, repr=False, compare=False)  # for plots



def ground(lmap: LanguageMap, concept: str, robot_xy: ArrayLike,
           config: GroundingConfig | None = None,
           avoid: Sequence[tuple[float, float]] = (),
           moved: ArrayLike = ()) -> GroundingResult:
    """Query ``concept``, keep clusters above lambda and within ``relative_margin`` of
    the best one (and the best few of the rest as weak matches), place a viewpoint for
    each and order the candidates into the shortest tour from ``robot_xy``. ``avoid``
    are standing points known not to work (a goto there failed); no viewpoint is placed
    within half a metre of one. ``moved`` are voxel rows of objects the robot has since
    taken away: they block no view."""
    config = config or GroundingConfig()
    robot = np.asarray(robot_xy, np.float64).ravel()[:2]
    result = lmap.query(concept, config.query_for(lmap))
    kept = [c for c in result.clusters if c.confidence > config.min_confidence]
    below = [c for c in result.clusters
             if config.weak_min <= c.confidence <= config.min_confidence]
    if kept and config.relative_margin is not None:
        floor = max(c.confidence for c in kept) - config.relative_margin
        below = [c for c in kept if c.confidence < floor] + below
        kept = [c for c in kept if c.confidence >= floor]
    below = sorted(below, key=lambda c: -c.confidence * np.log1p(c.weight))[: config.max_weak]
    slug = re.sub(r"[^a-z0-9]+", "_", concept.lower()).strip("_") or "candidate"
    planner = ViewpointPlanner(lmap, robot, config, avoid, moved)
    candidates: list[Candidate] = []
    for i, c in enumerate([*kept, *below]):
        vp = planner.plan(c.focus, c.extent, c.rows)
        candidates.append(Candidate(
            id=i + 1, name=f"{slug}_{i + 1}", centroid_xyz=c.centroid, size=c.size,
            confidence=c.confidence, viewpoint_xy=vp.xy, focus_xyz=c.focus, extent=c.extent,
            base_z=c.base_z, weak=i >= len(kept), rows=c.rows, viewpoint_why=vp.why,
            approach=vp.approach))
    strong = [c for c in candidates if not c.weak]
    stops = np.array([c.viewpoint_xy if c.viewpoint_xy is not None else c.focus_xy
                      for c in strong]).reshape(-1, 2)
    tour = plan_tour(robot, stops)
    hint = None if strong else _broadening_hint(concept, result.clusters, config)
    return GroundingResult(concept=concept, candidates=strong,
                           tour_order=[strong[i].id for i in tour.order],
                           tour_length=tour.length, broadened_hint=hint,
                           robot_xy=(float(robot[0]), float(robot[1])),
                           below_threshold=sum(c.confidence <= config.min_confidence
                                               for c in result.clusters),
                           weak=[c for c in candidates if c.weak], query=result)


class ViewpointPlanner:
    """Where to stand to look at a point, on the robot's own map.

    A viewpoint must be (1) a cell where the robot can stand: known free space clear of
    anything occupied or unseen by its radius plus a clearance; (2) reachable: in the
    connected clear space the robot is in (a path may cross unseen space, as navigation
    stacks plan optimistically); (3) in view: the straight line from the camera there to
    the point crosses no voxel of the map except the object's own (walls, shelves and
    other objects block it), and the camera can tilt down far enough to see it. Among
    such cells it prefers the target viewing distance and the side facing the robot,
    as the paper places viewpoints on the robot-target line.
    """

    def __init__(self, lmap: LanguageMap, robot_xy: NDArray[np.float64],
                 config: GroundingConfig, avoid: Sequence[tuple[float, float]] = (),
                 moved: ArrayLike = ()) -> None:
        self.lmap, self.robot, self.config = lmap, robot_xy, config
        # voxels of what the robot took away (a lifted blanket): the map still holds
        # them where it lay, but they hide nothing now
        self.moved = np.asarray(moved, np.intp).ravel()
        self.avoid = np.asarray(list(avoid), np.float64).reshape(-1, 2)
        space = _standing_space(lmap, config.clearance)
        self.grid = space.grid
        comp = _component_at(space.grid, space.labels, robot_xy)
        self.xy = space.cells_of(comp)

    def plan(self, focus: tuple[float, float, float], extent: tuple[float, float, float],
             own_rows: NDArray[np.intp], within: float | None = None) -> Viewpoint:
        """The best viewpoint for a point on an object, or None and why not. ``within``
        (metres) caps its distance: details were unreadable from further away."""
        cfg = self.config
        if len(self.xy) == 0:
            return Viewpoint(None, "the robot's map has no free space it can reach and stand in")
        f = np.asarray(focus, np.float64)
        half = 0.5 * max(extent[0], extent[1])
        ideal = float(np.clip(cfg.view_distance + half, cfg.view_distance,
                              cfg.max_view_distance))
        if within is not None:
            ideal = min(ideal, within)
        drop = max(cfg.camera_height - f[2], 0.0)
        rise = max(f[2] - cfg.camera_height, 0.0)
        near = max(0.45 + half * 0.5, drop / np.tan(np.deg2rad(cfg.max_pitch_deg)),
                   rise / np.tan(np.deg2rad(cfg.max_up_deg)))
        # Only the band of rows (cells are in row order) that can be close enough: a
        # field's grid holds a million standing cells.
        reach = cfg.max_view_distance + 0.5
        band = np.searchsorted(self.xy[:, 1], [f[1] - reach - 1e-6, f[1] + reach + 1e-6])
        cells = self.xy[band[0]:band[1]]
        d = np.linalg.norm(cells - f[:2], axis=1)
        # Not much further than the ideal distance: details (labels) are legible only
        # from close by, and a far viewpoint wastes the inspection.
        sel = (d >= near) & (d <= min(max(ideal, near) + 0.7, reach))
        if within is not None:
            sel &= d <= within
            if not sel.any():
                return Viewpoint(None, f"no free standing point within {within:.1f} m of it is "
                                       "known")
        if len(self.avoid):
            far = np.min(np.linalg.norm(cells[:, None, :] - self.avoid[None], axis=2), axis=1)
            sel &= far > 0.5
        if not sel.any():
            return self._approach(f, "no free standing point within viewing distance is "
                                     "known yet")
        xy, d = cells[sel], d[sel]
        to_robot = self.robot - f[:2]
        nr = np.linalg.norm(to_robot)
        facing = ((xy - f[:2]) @ (to_robot / nr)) / np.maximum(d, 1e-9) if nr > 1e-6 \
            else np.ones(len(xy))
        score = np.abs(d - max(ideal, near)) + 0.5 * ideal * (1.0 - facing) / 2.0
        order = np.argsort(score, kind="stable")
        own_mean = self._unit_mean(own_rows)
        for start in range(0, len(order), 64):
            batch = order[start:start + 64]
            clear = self.clear_lines(xy[batch], f, half, own_rows, own_mean)
            if clear.any():
                best = xy[batch[int(np.argmax(clear))]]
                return Viewpoint((float(best[0]), float(best[1])))
        return self._approach(f, "every known standing point within viewing distance has "
                                 "its view blocked")

    def _approach(self, f: NDArray[np.float64], why: str) -> Viewpoint:
        """No viewpoint yet: the reachable standing point nearest the object, to go and
        see more from (the reason says it is only that, starting with APPROACH)."""
        d = np.linalg.norm(self.xy - f[:2], axis=1)
        i = int(np.argmin(d))
        xy = (float(self.xy[i][0]), float(self.xy[i][1]))
        then = ("the robot stands there now and sees no better place: inspect from here, or "
                "look at it from another side" if float(np.linalg.norm(self.xy[i] - self.robot))
                <= 0.5 else "a viewpoint is planned once the robot sees more from there")
        return Viewpoint(xy, f"{APPROACH} {d[i]:.1f} m from it, the nearest place the robot can "
                             f"reach ({why}); {then}", approach=True)

    def _unit_mean(self, rows: NDArray[np.intp]) -> NDArray[np.float32] | None:
        """The unit mean feature of an object's voxels (None for none)."""
        if len(rows) == 0:
            return None
        mean = self.lmap.voxels.mean_feature(rows)  # a compressed map: without decoding
        return mean / max(float(np.linalg.norm(mean)), 1e-9)

    def clear_lines(self, stands: NDArray[np.float64], target: NDArray[np.float64],
                    half: float, own_rows: NDArray[np.intp],
                    own_mean: NDArray[np.float32] | None) -> NDArray[np.bool_]:
        """For each standing point, whether the camera there sees ``target`` past every
        voxel of the map. The object's own voxels do not block. Nor, within its radius
        of the target, do voxels that look like it (its parts that the query did not
        retain) or that lie below it (what it stands on); something else above it does
        (a jacket hung over a chair's back hides the seat from behind). ``own_mean`` is
        the unit mean feature of ``own_rows`` (:meth:`_unit_mean`)."""
        vmap = self.lmap.voxels
        cam = np.c_[stands, np.full(len(stands), self.config.camera_height)]
        vec = target[None, :] - cam
        length = np.linalg.norm(vec, axis=1)
        step = vmap.voxel_size / 2
        n = int(np.ceil(length.max() / step)) + 1
        t = np.arange(n) * step  # metres along each ray
        margin_from = np.maximum(length - max(half, 0.25), 0.0)
        keep_to = np.maximum(length - vmap.voxel_size, 0.0)  # short of the target's voxel
        pts = cam[:, None, :] + (t[None, :, None] / np.maximum(length, 1e-9)[:, None, None]) \
            * vec[:, None, :]
        valid = (t[None, :] >= 0.3) & (t[None, :] <= keep_to[:, None])
        in_margin = (t[None, :] > margin_from[:, None])[valid]
        ijk = np.floor(pts[valid] / vmap.voxel_size).astype(np.int64)
        rows = vmap.rows_of(ijk) if len(ijk) else np.zeros(0, np.intp)
        hit = rows >= 0
        if hit.any():
            r = rows[hit]
            strong = vmap.hits[r] >= self.config.block_hits
            own = np.isin(r, own_rows)
            # Within the object's radius of the target: what lies at or below the
            # target's voxel is what it stands on (the table under a pair of scissors,
            # whose top a ray grazing down to them crosses); above it, what looks like
            # the object is a part of it. Anything else there covers it.
            near = in_margin[hit]
            hit_ijk = ijk[hit]
            below = hit_ijk[:, 2] <= int(np.floor(target[2] / vmap.voxel_size))
            # ...a surface it stands on has nothing right above it where the ray crosses
            # it; a wall or a cabinet's side does (a ray level with a shelf's board meets
            # the wall behind the shelf in the same layer of voxels)
            if (near & below).any():
                cand = np.flatnonzero(near & below)
                up = np.stack([vmap.rows_of(hit_ijk[cand] + [0, 0, k]) for k in (1, 2)])
                wall = ((up >= 0) & ~np.isin(up, own_rows)
                        & (vmap.hits[np.maximum(up, 0)] >= self.config.block_hits)).any(axis=0)
                below[cand[wall]] = False
            exempt = own | (near & below) | np.isin(r, self.moved)
            above = near & ~below
            if above.any() and own_mean is not None:
                ra = r[above]
                cos = (vmap.features[ra].astype(np.float32) @ own_mean) * vmap.inv_norm[ra]
                exempt[above] |= cos >= self.config.alike_cosine
            hit[np.flatnonzero(hit)] = strong & ~exempt
        blocked = np.zeros(valid.shape, bool)
        blocked[valid] = hit
        return np.asarray(~blocked.any(axis=1), dtype=bool)


@dataclass
class _StandingSpace:
    """Where the map's robot can stand, derived from one version of its grid: the
    connected components of the space it can pass through, and the standing cells
    (clear by its radius and a clearance, known free) of each, as (x, y) centres in
    row order."""

    grid: Grid2D
    labels: NDArray[np.int32]
    standable: NDArray[np.bool_]
    _cells: dict[int, NDArray[np.float64]] = field(default_factory=dict)

    @classmethod
    def of(cls, grid: Grid2D, radius: float, clearance: float) -> _StandingSpace:
        """Passing needs a way clear of obstacles by ``radius`` (it may cross unknown
        space, as a navigation stack plans optimistically); standing, known free space
        with no occupied or unknown cell within ``radius + clearance``."""
        from scipy.ndimage import label

        passable = ~grid.inflated(radius, unknown_blocks=False)
        labels, _ = label(passable, structure=np.ones((3, 3), bool))
        stand = ~grid.inflated(radius + clearance, unknown_blocks=True)
        return cls(grid, labels, stand & (grid.data == FREE))

    def cells_of(self, comp: int) -> NDArray[np.float64]:
        if comp not in self._cells:
            g = self.grid
            cells = np.argwhere(self.standable & (self.labels == comp)) if comp \
                else np.zeros((0, 2), np.intp)
            self._cells[comp] = np.c_[g.origin[0] + (cells[:, 1] + 0.5) * g.resolution,
                                      g.origin[1] + (cells[:, 0] + 0.5) * g.resolution]
        return self._cells[comp]


# A map's standing space, kept while its occupancy grid's version and the clearance stay
# what they were: on a field's grid of millions of cells the two dilations and the
# labelling take tenths of a second, and every grounding and every viewpoint needs them.
_SPACES: weakref.WeakKeyDictionary[LanguageMap, tuple[tuple[int, float, float],
                                                       _StandingSpace]] = \
    weakref.WeakKeyDictionary()


def _standing_space(lmap: LanguageMap, clearance: float) -> _StandingSpace:
    radius = lmap.config.robot_radius  # the map's robot: what it plans free space for
    key = (lmap.occupancy.version, radius, clearance)
    kept = _SPACES.get(lmap)
    if kept is not None and kept[0] == key:
        return kept[1]
    space = _StandingSpace.of(lmap.grid(), radius, clearance)
    _SPACES[lmap] = (key, space)
    return space


def plan_viewpoints(grid: Grid2D, robot_xy: NDArray[np.float64], targets_xy: NDArray[np.float64],
                    distance: float, robot_radius: float, clearance: float = 0.1
                    ) -> list[tuple[float, float] | None]:
    """For each target, the point ``distance`` from it on the line towards the robot,
    snapped to the nearest cell where the robot can stand and that it can reach.

    Standing needs known free space: no occupied or unknown cell within
    ``robot_radius + clearance``. Reaching only needs a path clear of obstacles by
    ``robot_radius``; it may cross unknown space, as a navigation stack plans
    optimistically. None where no such cell exists.
    """
    targets = np.asarray(targets_xy, np.float64).reshape(-1, 2)
    if len(targets) == 0:
        return []
    from scipy.spatial import cKDTree

    space = _StandingSpace.of(grid, robot_radius, clearance)
    xy = space.cells_of(_component_at(grid, space.labels, robot_xy))
    if len(xy) == 0:
        return [None] * len(targets)
    away = robot_xy[None, :] - targets
    norm = np.linalg.norm(away, axis=1, keepdims=True)
    direction = np.where(norm > 1e-6, away / np.maximum(norm, 1e-12), np.array([[1.0, 0.0]]))
    ideal = targets + distance * direction
    _, best = cKDTree(xy).query(ideal)
    return [(float(xy[b, 0]), float(xy[b, 1])) for b in np.atleast_1d(best)]


def _component_at(grid: Grid2D, labels: NDArray[np.int32], xy: NDArray[np.float64],
                  search: float = 1.0) -> int:
    """Label of the clear component the robot is in (or nearest to, within ``search``
    metres: inflation can swallow the cell of a robot standing close to a wall)."""
    iy, ix = grid.to_cell(xy)
    if grid.inside((iy, ix)) and labels[iy, ix] > 0:
        return int(labels[iy, ix])
    r = int(np.ceil(search / grid.resolution))
    y0, x0 = max(iy - r, 0), max(ix - r, 0)
    win = labels[y0:iy + r + 1, x0:ix + r + 1]
    if win.size == 0 or not (win > 0).any():
        return 0
    ys, xs = np.nonzero(win > 0)
    k = int(np.argmin((ys + y0 - iy) ** 2 + (xs + x0 - ix) ** 2))
    return int(win[ys[k], xs[k]])


def _broadening_hint(concept: str, clusters: list[Cluster], config: GroundingConfig) -> str:
    best = max((c.confidence for c in clusters), default=None)
    found = (f"the best cluster had confidence {best:.2f} <= lambda {config.min_confidence:.2f}"
             if best is not None else "no voxel passed the relevancy threshold")
    words = concept.split()
    if len(words) > 1:
        return (f"no candidates for {concept!r} ({found}); the map's features are coarse, "
                f"so try a broader concept such as {words[-1]!r}")
    return (f"no candidates for {concept!r} ({found}); try a broader or related concept "
            "(its category), or explore unseen areas first")
