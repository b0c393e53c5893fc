"""``clue world check``: what a robot in this scene will and will not be able to perceive.

The loader (:mod:`clue.world.scene`) rejects files that are wrong. A scene can be valid
and still be one whose objects the robot can never find or reach, and its author finds
out only from a benchmark run. These checks say so up front, object by object:

* ``unrecognisable``: the simulated encoder embeds an object's *appearance*, and a map
  query for its *category* scores that feature at most lambda against the background
  concepts (e.g. a "pay station" that looks like "grey metal post with a small screen").
  No map can find it by its category, only by what it looks like. Deliberate for a
  look-alike; otherwise name in the appearance what a camera would recognise.
* ``barely``: it scores above lambda, but by less than ``margin``: the exact feature
  passes, a pixel mixed with its neighbour or a little noise does not.
* ``look-alike``: a query for another category in the scene finds it too (a "charger"
  query finding the pay station). Often the point of a scene; listed so it is known.
* ``one-in-the-map``: two objects that look alike stand closer than two map voxels (one
  stacked on the other, or side by side with a hand's width between). The map holds one
  blob of voxels there; only a look with the VLM tells them apart.
* ``tiny``: smaller than a map voxel in every direction, so its voxels are shared with
  what it stands on or against.
* ``flat``: a thing a few centimetres thin lying on a surface above the floor (a phone,
  a notepad, a seed packet): its voxels are mostly what it lies on, from the side it is
  a sliver, and on a surface above the camera it is not seen at all.
* ``unreachable``: no place the robot can stand, reachable from its start, lies within
  ``view_m`` of it; ``out-of-reach``: it is graspable, but no such place lies within the
  arm's reach of it.

These read the scene's own texts and geometry (an authoring tool, like the simulator);
nothing on the robot side does.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np
import shapely
from numpy.typing import NDArray

from clue.grounding.candidates import GroundingConfig
from clue.mapping.language_map import MapConfig
from clue.robot.sim import RobotConfig
from clue.types import ROBOT_RADIUS
from clue.world.scene import Scene
from clue.world.sim import SimWorld

if TYPE_CHECKING:
    from clue.mapping.query import QueryConfig

Kind = Literal["unrecognisable", "barely", "look-alike", "one-in-the-map", "tiny", "flat",
               "unreachable", "out-of-reach"]

#: Kinds that make a task on the object fail whatever the policy does.
WARNINGS: frozenset[str] = frozenset({"unrecognisable", "unreachable", "out-of-reach"})


@dataclass(frozen=True)
class Finding:
    kind: Kind
    objects: tuple[str, ...]
    message: str

    @property
    def level(self) -> str:
        return "warning" if self.kind in WARNINGS else "note"


@dataclass(frozen=True)
class CheckConfig:
    """``min_confidence`` is the grounding's lambda, ``margin`` how far above it an
    object's own feature must score not to be ``barely``; ``voxel_size`` the map's;
    ``view_m`` the farthest a robot may stand to see an object, ``arm_reach`` the
    simulated arm's (from the robot centre to the object)."""

    # The defaults are those of the grounding, the map and the simulated robot.
    min_confidence: float = GroundingConfig.min_confidence
    margin: float = 0.05
    voxel_size: float = MapConfig.voxel_size
    alike_cosine: float = 0.95
    view_m: float = GroundingConfig.max_view_distance
    arm_reach: float = RobotConfig.arm_reach
    robot_radius: float = ROBOT_RADIUS
    flat_m: float = 0.03  # at most this thin, on a surface: ``flat``


def category_confidence(scene: Scene, categories: list[str] | None = None,
                        query: QueryConfig | None = None) -> NDArray[np.float64]:
    """``(objects, categories)``: the confidence a map query for each category gives
    each object's exact appearance feature (the simulated encoder's noiseless feature
    of a pixel well inside it), against the simulated encoder's background concepts.
    ``categories`` defaults to the scene's, ``query`` to the encoder's own settings."""
    from clue.mapping.encoders.sim import SimEncoder
    from clue.mapping.query import QueryConfig, confidence, query_texts

    cats = scene.categories() if categories is None else categories
    enc = SimEncoder()
    qc = query or QueryConfig.for_encoder(enc.query_defaults())
    looks = enc.encode_text([o.appearance for o in scene.objects]).astype(np.float16)
    inv = (1.0 / np.linalg.norm(looks.astype(np.float32), axis=1)).astype(np.float32)
    out = np.zeros((len(scene.objects), len(cats)))
    for j, c in enumerate(cats):
        out[:, j] = confidence(looks, inv, enc.encode_text(query_texts(c, qc)), qc.temperature)
    return out


def _own(scene: Scene, cats: list[str], k: NDArray[np.float64]) -> list[float]:
    """Each object's confidence for its own category, from :func:`category_confidence`."""
    col = {c: j for j, c in enumerate(cats)}
    return [float(k[i, col[o.category]]) for i, o in enumerate(scene.objects)]


def unrecognisable(scene: Scene, min_confidence: float, query: QueryConfig | None = None
                   ) -> dict[str, float]:
    """Objects whose own category scores at most ``min_confidence`` on their exact
    appearance feature, with that confidence."""
    cats = scene.categories()
    own = _own(scene, cats, category_confidence(scene, cats, query))
    return {o.name: round(s, 3) for o, s in zip(scene.objects, own, strict=True)
            if s <= min_confidence}


def check_scene(scene: Scene, config: CheckConfig | None = None) -> list[Finding]:
    """Every finding for ``scene``, warnings first, then by kind and object order."""
    cfg = config or CheckConfig()
    out = _recognition(scene, cfg)
    with SimWorld(scene) as world:
        out += _geometry(scene, world, cfg)
        out += _reach(scene, world, cfg)
    order = {k: i for i, k in enumerate(Kind.__args__)}  # type: ignore[attr-defined]
    return sorted(out, key=lambda f: (f.level != "warning", order[f.kind]))


def _recognition(scene: Scene, cfg: CheckConfig) -> list[Finding]:
    cats = scene.categories()
    k = category_confidence(scene, cats)
    lam = cfg.min_confidence
    out: list[Finding] = []
    for o, own in zip(scene.objects, _own(scene, cats, k), strict=True):
        if own <= lam:
            out.append(Finding("unrecognisable", (o.name,),
                               f"'{o.category}' scores its look '{o.appearance}' {own:.2f} "
                               f"<= lambda {lam:.2f}: no query for its category finds it"))
        elif own <= lam + cfg.margin:
            out.append(Finding("barely", (o.name,),
                               f"'{o.category}' scores its look {own:.2f}, just over lambda "
                               f"{lam:.2f}: noise or blur loses it"))
    for j, c in enumerate(cats):
        others = [(o.name, float(k[i, j])) for i, o in enumerate(scene.objects)
                  if o.category != c and k[i, j] > lam]
        if others:
            names = ", ".join(f"{n} ({s:.2f})" for n, s in others[:6])
            more = f" and {len(others) - 6} more" if len(others) > 6 else ""
            out.append(Finding("look-alike", tuple(n for n, _ in others),
                               f"'{c}' also finds {names}{more}"))
    return out


def _geometry(scene: Scene, world: SimWorld, cfg: CheckConfig) -> list[Finding]:
    from clue.sentences import embed_sentences

    objs = scene.objects
    emb = embed_sentences([o.appearance for o in objs])
    boxes = [world.box(o.name) for o in objs]
    cam_h = world.camera_config.mount_height
    covered = {o.covers for o in objs if o.covers}  # found by lifting, not by the map
    out: list[Finding] = []
    for i, o in enumerate(objs):
        fp, z0, z1 = boxes[i]
        x0, y0, x1, y1 = fp.bounds
        if max(x1 - x0, y1 - y0, z1 - z0) < cfg.voxel_size:
            out.append(Finding("tiny", (o.name,),
                               f"smaller than a voxel ({cfg.voxel_size:.2f} m) every way: it "
                               "shares voxels with what is around it"))
        elif z1 - z0 <= cfg.flat_m and z0 > cfg.voxel_size and o.name not in covered:
            above = z0 >= cam_h - 0.05
            out.append(Finding("flat", (o.name,), (
                f"{100 * (z1 - z0):.0f} cm thin, lying {z0:.2f} m up: its voxels are mostly "
                "what it lies on" + (f", and a camera {cam_h:.1f} m up never sees its top"
                                     if above else "")
                + ": the map may list it only as a weak match, or miss it")))
    gap_max = 2 * cfg.voxel_size
    for i in range(len(objs)):
        for j in range(i + 1, len(objs)):
            a, b = objs[i], objs[j]
            if float(emb[i] @ emb[j]) < cfg.alike_cosine or a.name in covered or b.name in covered:
                continue
            (fa, a0, a1), (fb, b0, b1) = boxes[i], boxes[j]
            gap = max(float(fa.distance(fb)), b0 - a1, a0 - b1, 0.0)
            if gap < gap_max:
                how = ("one on the other" if fa.intersects(fb)
                       else f"a gap of {gap:.2f} m between them")
                out.append(Finding("one-in-the-map", (a.name, b.name),
                                   f"alike and {how}: one object in the map (a gap under "
                                   f"{gap_max:.1f} m) until a look tells them apart"))
    return out


def _reach(scene: Scene, world: SimWorld, cfg: CheckConfig) -> list[Finding]:
    """Standing cells reachable from the start, and each object's distance to them."""
    from scipy.spatial import cKDTree

    from clue.mapping.survey import reachable_cells

    grid = world.occupancy()
    xy = reachable_cells(grid, (scene.robot_start.x, scene.robot_start.y), cfg.robot_radius)
    if len(xy) == 0:
        return [Finding("unreachable", tuple(o.name for o in scene.objects),
                        "the robot cannot move from its start: nothing is reachable")]
    tree = cKDTree(xy)
    covered = {o.covers for o in scene.objects if o.covers}
    out: list[Finding] = []
    for o in scene.objects:
        fp = world.footprint(o.name)
        # The nearest reachable cell to the footprint: query from points on its outline.
        ring = np.asarray(shapely.segmentize(fp.exterior if fp.geom_type == "Polygon"
                                             else fp.convex_hull.exterior,
                                             grid.resolution).coords)
        d = float(tree.query(ring)[0].min()) if len(ring) else float("inf")
        inside = shapely.contains_xy(fp, xy[:, 0], xy[:, 1]).any()
        d = 0.0 if inside else d
        if d > cfg.view_m:
            out.append(Finding("unreachable", (o.name,),
                               f"the robot can stand no nearer than {d:.1f} m (over "
                               f"{cfg.view_m:.1f} m): barely seen, never touched"))
        elif o.graspable and o.name not in covered and d > cfg.arm_reach:
            out.append(Finding("out-of-reach", (o.name,),
                               f"graspable, but the robot can stand no nearer than {d:.2f} m "
                               f"to it, beyond the arm's reach of {cfg.arm_reach:.2f} m"))
    return out
