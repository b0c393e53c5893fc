"""Map quality, measured: after a look-around and a fixed survey of a scene, how well
does grounding find each object category, and what does it confuse it with?

For every category in the scene (and a few broader concepts, e.g. "bag" for
backpacks, suitcases and bags), a candidate counts as right when an object of that
category lies within ``match_radius`` of its centroid (distance to the footprint, in
the plane). Precision is over candidates, recall over objects; ``recall_visible``
leaves out objects that something covers (no camera can see a barrel under a tarp).
"""

from __future__ import annotations

import time
from collections import Counter
from typing import Any

import numpy as np
import shapely

from clue.config import ClueConfig
from clue.config.build import make_map
from clue.grounding import ground
from clue.mapping.survey import survey
from clue.robot.sim import SimRobot
from clue.world.scene import resolve_scene
from clue.world.sim import SimWorld

#: Broader concepts and the categories they should find (evaluated where one occurs).
BROADER: dict[str, tuple[str, ...]] = {
    "bag": ("backpack", "bag", "suitcase", "duffel bag"),
    "container": ("barrel", "bin", "box", "crate", "dumpster", "toolbox"),
    "seat": ("chair", "bench", "sofa", "picnic table"),
    "vehicle": ("car", "van", "cart", "trolley", "hand truck"),
}


def evaluate_map(scene_name: str, spacing: float | None = None, match_radius: float = 1.0,
                 config: ClueConfig | None = None) -> dict[str, Any]:
    """Build a map of ``scene_name`` by survey (the map, encoder and seed of ``config``),
    ground every category and broader concept from where the survey ended with its
    grounding settings, and score the candidates. Totals are over the categories;
    ``false_positives_by_category`` reads "queried->found"."""
    config = config or ClueConfig()
    scene = resolve_scene(scene_name)
    t0 = time.perf_counter()
    with SimWorld(scene) as world:
        robot = SimRobot(world)
        lmap = make_map(world, config)
        stats = survey(robot, lmap, world.occupancy(), spacing)
        names = [o.name for o in scene.objects]
        footprints = np.array([world.footprint(n) for n in names], dtype=object)
        covered = np.array([world.truth.state(n).covered_by is not None for n in names])
    build_s = time.perf_counter() - t0
    cats = np.array([o.category for o in scene.objects])
    queries: list[tuple[str, str, tuple[str, ...]]] = [
        ("categories", c, (c,)) for c in scene.categories()]
    queries += [("broader", b, m) for b, m in BROADER.items() if np.isin(m, cats).any()]

    t1 = time.perf_counter()
    per: dict[str, dict[str, dict[str, Any]]] = {"categories": {}, "broader": {}}
    fp_by: Counter[str] = Counter()
    tot = Counter[str]()  # over categories only: broader concepts overlap them
    for kind, concept, members in queries:
        res = ground(lmap, concept, robot.pose().xy, config.grounding)
        target = np.isin(cats, members)
        if res.candidates:
            pts = shapely.points([c.centroid_xyz[:2] for c in res.candidates])
            dist = shapely.distance(pts[:, None], footprints[None, :]).astype(np.float64)
        else:
            dist = np.zeros((0, len(names)))
        near = dist <= match_radius
        right = (near & target[None, :]).any(axis=1)
        found = (near & target[None, :]).any(axis=0)
        confused: Counter[str] = Counter()
        for i in np.flatnonzero(~right):  # one entry per wrong candidate: few
            nearest = int(np.argmin(dist[i]))
            confused[str(cats[nearest]) if near[i, nearest] else "nothing"] += 1
        n_target, n_visible = int(target.sum()), int((target & ~covered).sum())
        per[kind][concept] = {
            "objects": n_target, "candidates": len(res.candidates),
            "true_positives": int(right.sum()),
            "precision": _ratio(int(right.sum()), len(res.candidates)),
            "recall": _ratio(int(found[target].sum()), n_target),
            "recall_visible": _ratio(int(found[target & ~covered].sum()), n_visible),
            "false_positives": dict(confused),
        }
        if kind == "broader":
            continue
        fp_by.update({f"{concept}->{k}": v for k, v in confused.items()})
        tot.update({"candidates": len(res.candidates), "tp": int(right.sum()),
                    "objects": n_target, "found": int(found[target].sum()),
                    "visible": n_visible, "found_visible": int(found[target & ~covered].sum())})
    return {
        "scene": scene.name, "frames": stats.frames, "waypoints": stats.waypoints,
        "survey_m": round(stats.distance_m, 1), "voxels": len(lmap.voxels),
        "build_s": round(build_s, 1), "query_s": round(time.perf_counter() - t1, 2),
        "precision": _ratio(tot["tp"], tot["candidates"]),
        "recall": _ratio(tot["found"], tot["objects"]),
        "recall_visible": _ratio(tot["found_visible"], tot["visible"]),
        "false_positives_by_category": dict(fp_by.most_common()),
        "categories": per["categories"], "broader": per["broader"],
    }


def _ratio(a: int, b: int) -> float | None:
    return round(a / b, 3) if b else None
