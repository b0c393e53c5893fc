"""``clue bench grounding``: do candidates stand for objects the robot can act on?

Per scene: the standard look-around and survey route (:func:`clue.mapping.survey.survey`)
builds a map, then every object category of the scene is queried from where the survey
ended, and the candidates are scored against the simulator's truth (a benchmark, like
the grader, may read it):

* ``recall``: objects with a candidate whose focus lies within ``match_radius`` (0.5 m)
  of their footprint, over every object of every category (small ones included);
  ``recall_visible`` leaves out objects something covers (no camera sees a barrel under
  a tarp); ``recall_near`` is over objects the camera saw from at most ``near_m`` (2.5 m);
  ``recall_small`` over objects under 0.3 m;
* ``purity``: candidates whose focus lies on exactly one object, of the queried kind:
  its category, or a compound with that head (a "filing cabinet" or an "armchair" for
  "cabinet" or "chair", as whoever asked would count it); ``purity_exact`` counts only
  the category itself;
* ``twins``: candidates per object found (1.0: no object got two nodes);
* ``viewpoint_ok``: offered viewpoints that the robot can really reach (A* on the true
  grid) and from which the camera, turned and tilted to the focus, really sees the
  candidate's object at the focus pixel; ``viewpoint_missing`` candidates got none;
* ``focus_ok``: inspections from those viewpoints whose marked object (the simulated
  VLM's reply) is the candidate's object.

``missed_near_by_look`` tells the two kinds of near miss apart: each object missed by
its category is queried again by its own appearance text ("grey metal post with a small
screen" for a "pay station"); those found so are in the map, and only their category
word does not match how they look (the simulated encoder embeds appearance).

``unrecognisable`` (simulated encoder only) names the objects whose category no map
can find them by: even their exact appearance feature, with no noise, no blur and no
neighbour mixed in, scores at most lambda for it against the background concepts (the
confidence it would get is given). ``recall_near_recognisable`` is ``recall_near`` over
the others: what the map and grounding lose, apart from what the scene's description
of an object's look leaves out.

``recall_near_after_look`` is ``recall_near`` once every candidate with a good viewpoint
has been inspected, as a robot does: an object also counts as found when the simulated
VLM, looking at a candidate of its category, reports an object of that category beside
it whose image point back-projects (through the frame's depth, as the robot's graph
does) to within ``match_radius`` of it. Two identical boxes stacked are one candidate;
the look at it names the other one.

``--env FILE`` runs any scene file, so the figures can be taken on scenes nobody tuned to.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np
import shapely

from clue import lexicon
from clue.bench.scene_check import unrecognisable
from clue.config import ClueConfig
from clue.config.build import make_map
from clue.grounding import Candidate, GroundingConfig, ground
from clue.mapping.language_map import LanguageMap
from clue.mapping.survey import survey
from clue.planning.astar import plan_path
from clue.robot.sim import SimRobot
from clue.types import ROBOT_RADIUS, Frame, Outcome, Pose2D
from clue.vlm.marker import aim, back_project, marker_radius
from clue.vlm.sim import SimVLM
from clue.world.scene import Scene, resolve_scene
from clue.world.sim import SimWorld, height_gap

SMALL_M = 0.3  # objects whose largest extent is below this are "small"


@dataclass
class _Seen:
    """How close the camera came to each object during the survey."""

    nearest: dict[str, float]

    @classmethod
    def empty(cls) -> _Seen:
        return cls({})

    def add(self, frame: Frame, names: list[str], n_objects: int, min_px: int = 12) -> None:
        assert frame.instance is not None
        inst = frame.instance.ravel()
        depth = frame.depth.ravel()
        sel = (inst >= 2) & (inst < 2 + n_objects) & (depth > 0)
        if not sel.any():
            return
        ids, counts = np.unique(inst[sel], return_counts=True)
        for iid, n in zip(ids.tolist(), counts.tolist(), strict=True):
            if n < min_px:
                continue
            d = float(np.median(depth[sel][inst[sel] == iid]))
            name = names[iid]
            self.nearest[name] = min(self.nearest.get(name, math.inf), d)


class _Recorder:
    """A robot wrapper that lets every captured frame through ``_Seen``."""

    def __init__(self, robot: SimRobot, seen: _Seen, names: list[str], n: int) -> None:
        self.robot, self.seen, self.names, self.n = robot, seen, names, n

    def _watch(self, out: Outcome) -> Outcome:
        for f in out.frames:
            self.seen.add(f, self.names, self.n)
        return out

    def look_around(self) -> Outcome:
        return self._watch(self.robot.look_around())

    def goto(self, xy: np.ndarray, face: np.ndarray | None = None) -> Outcome:
        return self._watch(self.robot.goto(xy, face=face))

    def pose(self) -> Pose2D:
        return self.robot.pose()

    def __getattr__(self, name: str) -> Any:
        return getattr(self.robot, name)


def _object_boxes(world: SimWorld, scene: Scene) -> dict[str, tuple[shapely.Geometry, float,
                                                                    float]]:
    return {o.name: world.box(o.name) for o in scene.objects}


def _meant(xyz: tuple[float, float, float] | np.ndarray, members: list[str],
           boxes: dict[str, tuple[shapely.Geometry, float, float]], match_radius: float
           ) -> str | None:
    """The object of ``members`` a point stands for: one whose footprint lies within
    ``match_radius`` of it, the nearest in 3D (of two boxes stacked, the one at its
    height), or None."""
    pt = shapely.Point(float(xyz[0]), float(xyz[1]))
    near = []
    for m in members:
        fp, z0, z1 = boxes[m]
        d = fp.distance(pt)
        if d <= match_radius:
            near.append((math.hypot(d, height_gap(float(xyz[2]), z0, z1)), m))
    return min(near)[1] if near else None


def _on_objects(xyz: tuple[float, float, float], boxes: dict[str, tuple[shapely.Geometry,
                                                                         float, float]],
                margin: float = 0.1) -> list[str]:
    """Objects whose (slightly grown) 3D box contains a point, smallest footprint first."""
    pt = shapely.Point(xyz[0], xyz[1])
    hits = [(fp.area, name) for name, (fp, z0, z1) in boxes.items()
            if z0 - margin <= xyz[2] <= z1 + margin and fp.distance(pt) <= margin]
    return [n for _, n in sorted(hits)]


def evaluate_grounding(env: str, *, config: ClueConfig | None = None,
                       match_radius: float = 0.5, near_m: float = 2.5,
                       spacing: float | None = None,
                       prebuilt: tuple[LanguageMap, dict[str, float], tuple[float, float]]
                       | None = None) -> dict[str, Any]:
    """Survey ``env`` (a built-in name or a scene file) into the map of ``config`` (its
    map, encoder and seed), query every category with its grounding settings, score.
    ``prebuilt`` (map, nearest camera distance per object, robot position) skips the
    survey, for tuning on a saved map."""
    config = config or ClueConfig()
    scene = resolve_scene(env)
    t0 = time.perf_counter()
    with SimWorld(scene) as world:
        robot = SimRobot(world)
        if prebuilt is None:
            seen = _Seen.empty()
            lmap = make_map(world, config)
            stats = survey(_Recorder(robot, seen, world.truth.instance_names,
                                     world.truth.n_objects), lmap, world.occupancy(), spacing)
            nearest, start, frames = seen.nearest, robot.pose().xy, stats.frames
        else:
            lmap, nearest, xy = prebuilt
            start, frames = np.asarray(xy, np.float64), lmap.frames
        build_s = time.perf_counter() - t0
        out = _score(world, lmap, nearest, start, config.grounding, match_radius, near_m)
    out.update({"frames": frames, "voxels": len(lmap.voxels), "build_s": round(build_s, 1)})
    return out


def _score(world: SimWorld, lmap: LanguageMap, nearest: dict[str, float],
           start: np.ndarray, cfg: GroundingConfig, match_radius: float,
           near_m: float) -> dict[str, Any]:
    scene = world.scene
    boxes = _object_boxes(world, scene)
    cats = {o.name: o.category for o in scene.objects}
    looks = {o.name: o.appearance for o in scene.objects}
    covered = {o.name for o in scene.objects if world.truth.covered_by(o.name) is not None}
    small = {o.name for o in scene.objects if _largest_extent(world, o.name) < SMALL_M}
    true_grid = world.occupancy()
    blocked = true_grid.inflated(ROBOT_RADIUS)
    vlm = SimVLM(world.truth)
    found: set[str] = set()
    looked: set[str] = set()  # found by a look at a candidate of their category
    per_object: Counter[str] = Counter()
    n_cand = n_pure = n_exact = n_vp = n_vp_ok = n_vp_missing = n_focus = n_focus_ok = 0
    confusions: Counter[str] = Counter()
    bad_views: list[str] = []
    points: list[dict[str, Any]] = []  # every candidate's focus, for the index's figure
    t1 = time.perf_counter()
    for category in sorted(set(cats.values())):
        res = ground(lmap, category, start, cfg)
        members = [n for n, c in cats.items() if c == category]
        for cand in res.candidates:
            n_cand += 1
            on = _on_objects(cand.focus_xyz, boxes)
            # A focus on a tarp lies inside the barrel's box too: the object of the
            # queried kind, if the focus is on one, is the one it means.
            on = sorted(on, key=lambda o: (cats[o] != category, not _kind_of(cats[o], category)))
            exact = bool(on) and cats[on[0]] == category
            pure = bool(on) and _kind_of(cats[on[0]], category)
            n_exact += exact
            points.append({"xy": [round(cand.focus_xy[0], 2), round(cand.focus_xy[1], 2)],
                           "category": category, "pure": pure})
            if pure:
                n_pure += 1
            else:
                confusions[f"{category}->{cats[on[0]] if on else 'nothing'}"] += 1
            obj = _meant(cand.focus_xyz, members, boxes, match_radius)
            if obj is not None:
                found.add(obj)
                per_object[obj] += 1
            # What the camera must see at the focus: the object it lies on (for a
            # confusion, any of them: a "coat rack" focus on a tarp means the tarp), or
            # the one of the queried kind it is counted as finding (a focus on the desk
            # a hand's breadth from the scale on it: the view shows the scale)
            targets = [*on, *([obj] if obj is not None and obj not in on else [])]
            target = targets[0] if targets else None
            if cand.viewpoint_xy is None or cand.approach:  # only a place to go and look from
                n_vp_missing += 1
                continue
            n_vp += 1
            ok_vp, marked, beside = _check_view(world, cand, targets, true_grid, blocked, start,
                                                vlm)
            for xyz in (b for name, b in beside if name == category.strip().lower()):
                other = _meant(xyz, members, boxes, match_radius)
                if other is not None:
                    looked.add(other)
            n_vp_ok += ok_vp
            if not ok_vp:
                bad_views.append(f"{category}:{target}")
            if target is not None and ok_vp:
                n_focus += 1
                n_focus_ok += marked
    query_s = time.perf_counter() - t1
    objects = list(cats)
    visible = [o for o in objects if o not in covered]
    near_objs = [o for o in objects if nearest.get(o, math.inf) <= near_m]
    small_objs = [o for o in objects if o in small]
    beyond = _unrecognisable(lmap, scene, cfg)
    recognisable = [o for o in near_objs if o not in (beyond or {})]
    return {
        "scene": scene.name, "objects": len(objects), "categories": len(set(cats.values())),
        "query_s": round(query_s, 1),
        "recall": _ratio(sum(o in found for o in objects), len(objects)),
        "recall_visible": _ratio(sum(o in found for o in visible), len(visible)),
        "recall_near": _ratio(sum(o in found for o in near_objs), len(near_objs)),
        "recall_near_recognisable": None if beyond is None else _ratio(
            sum(o in found for o in recognisable), len(recognisable)),
        "recall_near_after_look": _ratio(sum(o in found or o in looked for o in near_objs),
                                         len(near_objs)),
        "recall_small": _ratio(sum(o in found for o in small_objs), len(small_objs)),
        "purity": _ratio(n_pure, n_cand),
        "purity_exact": _ratio(n_exact, n_cand),
        "twins": round(sum(per_object.values()) / len(per_object), 3) if per_object else None,
        "viewpoint_ok": _ratio(n_vp_ok, n_vp),
        "viewpoint_missing": n_vp_missing,
        "focus_ok": _ratio(n_focus_ok, n_focus),
        "candidates": n_cand,
        "missed": sorted(o for o in visible if o not in found),
        "missed_near": sorted(o for o in near_objs if o not in found),
        "missed_near_by_look": [o for o in sorted(near_objs) if o not in found
                                and _found_by(lmap, looks[o], boxes[o][0], start, cfg,
                                              match_radius)],
        "unrecognisable": beyond,
        "bad_views": bad_views[:10],
        "twin_objects": {o: n for o, n in per_object.items() if n > 1},
        "confusions": dict(confusions.most_common(8)),
        "candidate_points": points,
    }


def _unrecognisable(lmap: LanguageMap, scene: Scene, cfg: GroundingConfig
                    ) -> dict[str, float] | None:
    """:func:`clue.bench.scene_check.unrecognisable` with this map's query settings; None for
    another encoder than the simulated one, whose features are not text."""
    if lmap.encoder.name != "sim":
        return None
    return unrecognisable(scene, cfg.min_confidence, cfg.query_for(lmap))


def _found_by(lmap: LanguageMap, concept: str, footprint: shapely.Geometry,
              start: np.ndarray, cfg: GroundingConfig, match_radius: float) -> bool:
    """Whether a query for ``concept`` gives a candidate within ``match_radius`` of
    ``footprint``."""
    res = ground(lmap, concept, start, cfg)
    return any(footprint.distance(shapely.Point(c.focus_xy)) <= match_radius
               for c in res.candidates)


def _check_view(world: SimWorld, cand: Candidate, targets: list[str], grid: Any,
                blocked: np.ndarray, start: np.ndarray, vlm: SimVLM
                ) -> tuple[bool, bool, list[tuple[str, np.ndarray]]]:
    """(viewpoint reachable and one of the targets visible at the focus pixel, the
    simulated VLM's marked object is that target, the other objects it reports in view:
    (its name, the map point its image point back-projects to)), checked on the
    simulator's truth."""
    assert cand.viewpoint_xy is not None
    vp = np.asarray(cand.viewpoint_xy, np.float64)
    if plan_path(grid, blocked, start, vp) is None:
        return False, False, []
    f = np.asarray(cand.focus_xyz, np.float64)
    yaw = math.atan2(f[1] - vp[1], f[0] - vp[0])
    cam_h = world.camera_config.mount_height
    pitch = max(0.0, math.atan2(cam_h - f[2], max(float(np.linalg.norm(f[:2] - vp)), 1e-3)))
    frame = world.render(Pose2D(float(vp[0]), float(vp[1]), yaw), pitch=min(pitch, 0.87))
    uv = aim(frame, f)
    if uv is None or not targets or frame.instance is None:
        return False, False, []
    u, v = round(uv[0]), round(uv[1])
    k = marker_radius(*frame.instance.shape)  # what the drawn marker ring encircles
    win = frame.instance[max(v - k, 0):v + k + 1, max(u - k, 0):u + k + 1]
    names = world.truth.instance_names
    visible = [names[i] for i in np.unique(win) if 0 <= i < len(names) and names[i] in targets]
    if not visible:
        return False, False, []
    reply = vlm.inspect(frame, uv, "What is the marked object?")
    marked = reply.target is not None and reply.marker_on == "object" and \
        any(_same(world, reply.target.name, t) for t in visible)
    beside = [(o.name.strip().lower(), xyz) for o in reply.others
              if (xyz := back_project(frame, o.u, o.v)) is not None]
    return True, marked, beside


def _kind_of(category: str, queried: str) -> bool:
    """Whether an object of ``category`` is one of the ``queried`` kind: the same, or a
    compound whose head it is ("filing cabinet" and "bedside cabinet" are cabinets, an
    "armchair" is a chair), as a person asking for that kind would count it."""
    c, q = category.strip().lower(), queried.strip().lower()
    if c == q or c.endswith(" " + q):
        return True
    head = c.rsplit(" ", 1)[-1]
    return head != q and head.endswith(q) and lexicon.index_of(head[: -len(q)]) is not None


def _same(world: SimWorld, vlm_name: str, target: str) -> bool:
    """The simulated VLM names the marked object by its category."""
    return vlm_name.strip().lower() == world.truth.object(target).category.strip().lower()


def _largest_extent(world: SimWorld, name: str) -> float:
    o = world.scene.by_name[name]
    x0, y0, x1, y1 = world.footprint(name).bounds
    return max(x1 - x0, y1 - y0, o.height)


def _ratio(a: int, b: int) -> float | None:
    return round(a / b, 3) if b else None
