"""Hypothesis grounding (§4.3): a concept in, candidate objects, viewpoints and a
suggested visiting order out.

The result is plain records, what the policy turns into observation-graph updates:
each :class:`Candidate` becomes an ``object`` node, its viewpoint a ``region`` node
joined to it by an edge, and the tour is metadata (a hint: it ignores preconditions
such as lifting an occluder).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from clue.mapping.language_map import LanguageMap
from clue.mapping.query import Cluster, QueryConfig, QueryResult
from clue.planning.grid import FREE, Grid2D
from clue.planning.tour import plan_tour


@dataclass(frozen=True)
class GroundingConfig:
    """``min_confidence`` is the paper's lambda (on a cluster's mean confidence);
    ``view_distance`` how far from a candidate the robot should stand to inspect it;
    ``clearance`` is kept between a standing robot and anything occupied or unseen on
    top of its radius, as the map's grid is an estimate of the real one."""

    query: QueryConfig = field(default_factory=QueryConfig)
    min_confidence: float = 0.7
    view_distance: float = 1.2
    robot_radius: float = 0.35
    clearance: float = 0.1


@dataclass(frozen=True)
class Candidate:
    """One candidate entity: an ``object`` node, and its viewpoint a ``region`` node."""

    id: int  # 1-based, in order of confidence
    name: str  # e.g. "barrel_2" (the concept's words joined by "_", then the id)
    centroid_xyz: tuple[float, float, float]
    size: int  # voxels
    confidence: float  # mean kappa of its voxels
    viewpoint_xy: tuple[float, float] | None  # None: no reachable free cell found

    @property
    def viewpoint_name(self) -> str:
        return f"near_{self.name}"


@dataclass(frozen=True)
class GroundingResult:
    concept: str
    candidates: list[Candidate]
    tour_order: list[int]  # candidate ids, shortest open tour from the robot
    tour_length: float  # metres, Euclidean, via the viewpoints
    broadened_hint: str | None  # set when nothing passed lambda: what to try next
    robot_xy: tuple[float, float]
    below_threshold: int = 0  # clusters found but under lambda
    query: QueryResult | None = field(default=None, repr=False, compare=False)  # for plots

    def edges(self) -> list[tuple[str, str]]:
        """(object node, region node) pairs: each candidate with its viewpoint."""
        return [(c.name, c.viewpoint_name) for c in self.candidates if c.viewpoint_xy is not None]


def ground(lmap: LanguageMap, concept: str, robot_xy: ArrayLike,
           config: GroundingConfig | None = None) -> GroundingResult:
    """Query ``concept``, keep clusters above lambda, place a viewpoint for each and
    order them into the shortest tour from ``robot_xy``."""
    config = config or GroundingConfig()
    robot = np.asarray(robot_xy, np.float64).ravel()[:2]
    result = lmap.query(concept, config.query)
    kept = [c for c in result.clusters if c.confidence > config.min_confidence]
    views = plan_viewpoints(lmap.grid(), robot, np.array([c.centroid[:2] for c in kept]),
                            config.view_distance, config.robot_radius, config.clearance)
    slug = re.sub(r"[^a-z0-9]+", "_", concept.lower()).strip("_") or "candidate"
    candidates = [Candidate(id=i + 1, name=f"{slug}_{i + 1}", centroid_xyz=c.centroid,
                            size=c.size, confidence=c.confidence, viewpoint_xy=v)
                  for i, (c, v) in enumerate(zip(kept, views, strict=True))]
    stops = np.array([c.viewpoint_xy if c.viewpoint_xy is not None else c.centroid_xyz[:2]
                      for c in candidates]).reshape(-1, 2)
    tour = plan_tour(robot, stops)
    hint = None if candidates else _broadening_hint(concept, result.clusters, config)
    return GroundingResult(concept=concept, candidates=candidates,
                           tour_order=[candidates[i].id for i in tour.order],
                           tour_length=tour.length, broadened_hint=hint,
                           robot_xy=(float(robot[0]), float(robot[1])),
                           below_threshold=len(result.clusters) - len(kept), query=result)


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
    from scipy.ndimage import label
    from scipy.spatial import cKDTree

    passable = ~grid.inflated(robot_radius, unknown_blocks=False)
    labels, _ = label(passable, structure=np.ones((3, 3), bool))
    comp = _component_at(grid, labels, robot_xy)
    if comp == 0:
        return [None] * len(targets)
    stand = ~grid.inflated(robot_radius + clearance, unknown_blocks=True)
    cells = np.argwhere(stand & (labels == comp) & (grid.data == FREE))
    if len(cells) == 0:
        return [None] * len(targets)
    xy = np.c_[grid.origin[0] + (cells[:, 1] + 0.5) * grid.resolution,
               grid.origin[1] + (cells[:, 0] + 0.5) * grid.resolution]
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
