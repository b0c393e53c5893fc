"""``clue bench places``: do the robot's places stand for the scene's rooms and areas, and
can it drive to every frontier it is shown?

Per scene: the standard look-around and survey route (:func:`clue.mapping.survey.survey`)
builds the map. After the first look-around and after each survey stop, the episode's own
state plans places and frontiers (:class:`clue.episode.state.EpisodeState`, as an episode
does after each drive) and renders the observation a policy would get. The figures,
against the simulator's truth (a benchmark, like the grader, may read it):

* ``area_recall``: the scene's areas (``areas:`` of the scene file; where they nest, a
  point lies in the smallest) that the survey saw
  (a quarter of their floor at least; ``areas_unseen`` counts the rest), ≥ 70 % of whose
  seen cells lie in one place (one place may cover several: a lobby open to its
  corridor);
* ``place_purity``: over all placed cells, the share that lie in the area most of their
  place lies in (1.0: no place spans two areas);
* ``object_place_ok``: the scene's objects (not covered, in some area) whose place, the
  one a node at their position and of their size is shown in, is the place that covers
  most of their area;
* ``frontier_reachable``: frontier goals, over every planning, that the robot's own
  planner reaches on the true grid (A*, the robot's radius) from where it stood;
* ``frontier_span_max_m``: the longest stretch of boundary one frontier stands for;
* ``frontiers_hidden``: frontier nodes, over every rendered observation, that the text
  does not name (0: none dropped without a word).

``--env FILE`` runs any scene file with areas.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.config import ClueConfig
from clue.config.build import make_map
from clue.episode.events import MapGrew
from clue.episode.state import EpisodeState
from clue.mapping.survey import survey
from clue.planning.astar import astar
from clue.robot.sim import SimRobot
from clue.types import ROBOT_RADIUS, Outcome
from clue.world.scene import Scene, resolve_scene
from clue.world.sim import SimWorld

MIN_SEEN = 0.25  # an area the survey saw less of than this share is not scored
RECALL_COVER = 0.7  # an area is recalled when one place holds this share of its seen cells


def evaluate_places(env: str, *, config: ClueConfig | None = None,
                    spacing: float | None = None) -> dict[str, Any]:
    """Survey ``env`` with the places and frontiers of an episode's state; score them."""
    config = config or ClueConfig()
    scene = resolve_scene(env)
    if not scene.areas:
        raise ValueError(f"scene {scene.name!r} has no areas to compare places with")
    t0 = time.perf_counter()
    with SimWorld(scene) as world:
        robot = SimRobot(world)
        lmap = make_map(world, config)
        state = EpisodeState(lmap, config.grounding,
                             min_frontier_cells=config.episode.min_frontier_cells)
        true_blocked = world.occupancy().inflated(ROBOT_RADIUS)
        grid = world.occupancy()
        front = _Tally()

        def plan(out: Outcome, i: int, n: int) -> None:
            if out.action != "look_around":
                return
            p = robot.pose()
            state.apply(MapGrew((p.x, p.y)))
            obs = state.observation(1, 20, p.xy, None)
            text = obs.render()
            front.plans += 1
            start = grid.to_cell(p.xy)
            for f in obs.with_role("frontier"):
                front.goals += 1
                front.hidden += f.name not in text
                path = astar(true_blocked, start, grid.to_cell(f.xy)) \
                    if not true_blocked[start] else None
                if path is not None:
                    front.reachable += 1
                elif len(front.unreachable) < 20:
                    front.unreachable.append([round(f.xy[0], 2), round(f.xy[1], 2)])
            front.span_max = max([front.span_max, *(state.frontier_spans.get(f, 0.0)
                                                    for f in state.frontiers)])

        stats = survey(robot, lmap, grid, spacing, on_outcome=plan)
        out, majority = _score_places(scene, state)
        out.update(_score_objects(scene, world, state, majority))
    goals = front.goals
    out.update({
        "scene": scene.name, "frames": stats.frames, "plans": front.plans,
        "frontier_goals": goals,
        "frontier_reachable": round(front.reachable / goals, 3) if goals else None,
        "frontier_unreachable": front.unreachable,
        "frontier_span_max_m": round(front.span_max, 1),
        "frontiers_hidden": front.hidden,
        "build_s": round(time.perf_counter() - t0, 1),
    })
    return out


@dataclass
class _Tally:
    """The frontiers of every planning during a survey."""

    goals: int = 0
    reachable: int = 0
    hidden: int = 0
    plans: int = 0
    span_max: float = 0.0
    unreachable: list[list[float]] = field(default_factory=list)


def _area_of(scene: Scene, xy: NDArray[np.float64]) -> NDArray[np.int64]:
    """For map points ``(n, 2)``, the index of the scene area holding each (-1: none);
    where areas nest (a shed in a yard), the smallest that holds it."""
    out = np.full(len(xy), -1, np.int64)
    sizes = [(a.rect[2] - a.rect[0]) * (a.rect[3] - a.rect[1]) for a in scene.areas]
    for k in sorted(range(len(scene.areas)), key=lambda k: (sizes[k], k)):
        x0, y0, x1, y1 = scene.areas[k].rect
        inside = (xy[:, 0] >= x0) & (xy[:, 0] < x1) & (xy[:, 1] >= y0) & (xy[:, 1] < y1)
        out[inside & (out < 0)] = k
    return out


def _score_places(scene: Scene, state: EpisodeState) -> tuple[dict[str, Any], dict[int, str]]:
    """The place figures, and for each seen area the place node covering most of it."""
    pm = state.place_map
    if pm is None or not pm.places:
        return ({"places": 0, "area_recall": 0.0, "place_purity": None,
                 "areas": len(scene.areas), "areas_unseen": len(scene.areas)}, {})
    g = pm.grid
    ys, xs = np.nonzero(pm.labels)
    xy = np.c_[g.origin[0] + (xs + 0.5) * g.resolution, g.origin[1] + (ys + 0.5) * g.resolution]
    lab = pm.labels[ys, xs]
    area = _area_of(scene, xy)
    res2 = g.resolution ** 2
    recalled, seen_areas, majority = 0, 0, {}
    missed = []
    for k, a in enumerate(scene.areas):
        x0, y0, x1, y1 = a.rect
        sel = area == k
        if sel.sum() * res2 < MIN_SEEN * (x1 - x0) * (y1 - y0):
            continue
        seen_areas += 1
        ids, counts = np.unique(lab[sel], return_counts=True)
        best = int(np.argmax(counts))
        majority[k] = int(ids[best])
        if counts[best] >= RECALL_COVER * sel.sum():
            recalled += 1
        else:
            missed.append(a.name)
    # purity: each place's cells in its own majority area
    pure = 0
    for pid in np.unique(lab):
        a = area[lab == pid]
        a = a[a >= 0]
        if len(a):
            pure += int(np.bincount(a).max())
    placed = int((area >= 0).sum())
    names = {k: state.place_names.get(v, "") for k, v in majority.items()}
    return ({"places": len(pm.places), "areas": len(scene.areas),
             "areas_unseen": len(scene.areas) - seen_areas,
             "area_recall": round(recalled / seen_areas, 3) if seen_areas else None,
             "areas_missed": missed,
             "place_purity": round(pure / placed, 3) if placed else None,
             "doors": sum(d.door for d in pm.doors)}, names)


def _score_objects(scene: Scene, world: SimWorld, state: EpisodeState,
                   majority: dict[int, str]) -> dict[str, Any]:
    ok, n = 0, 0
    wrong: list[str] = []
    for o in scene.objects:
        if world.truth.covered_by(o.name) is not None:
            continue
        xy = np.asarray(world.truth.state(o.name).position[:2], np.float64)
        k = int(_area_of(scene, xy[None])[0])
        if k < 0 or k not in majority:
            continue
        n += 1
        # the place its node is shown in: a node's extent is its outline in the map,
        # here the object's own
        got = state.place_of((float(xy[0]), float(xy[1])), _plan_size(world, o.name))
        if got and got == majority[k]:
            ok += 1
        elif len(wrong) < 20:
            wrong.append(o.name)
    return {"objects_scored": n, "object_place_ok": round(ok / n, 3) if n else None,
            "object_place_wrong": wrong}


def _plan_size(world: SimWorld, name: str) -> float:
    """The larger side of an object's footprint (all its parts), in metres."""
    x0, y0, x1, y1 = world.footprint(name).bounds
    return float(max(x1 - x0, y1 - y0))
