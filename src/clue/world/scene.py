"""Scene files: the typed schema, loading, and the checks that reject impossible scenes.

A scene is one YAML file: a floor plan (walls, named areas, bounds), objects and a
robot start. See ``docs/scenes.md`` for the format with an example. Everything that
can be wrong with a file is reported as one :class:`SceneError` naming the file, the
field and what is wrong.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, StrictBool, ValidationError, field_validator
from shapely import Point, Polygon, box
from shapely.affinity import rotate, translate

from clue.files import InputFileError, load_yaml
from clue.files import read_yaml as read_yaml_path
from clue.types import ROBOT_RADIUS

NAMED_COLORS: dict[str, tuple[float, float, float]] = {
    "black": (0.08, 0.08, 0.08), "white": (0.95, 0.95, 0.95), "grey": (0.55, 0.55, 0.55),
    "gray": (0.55, 0.55, 0.55), "darkgrey": (0.3, 0.3, 0.3), "lightgrey": (0.78, 0.78, 0.78),
    "red": (0.8, 0.12, 0.1), "darkred": (0.5, 0.05, 0.05), "orange": (0.95, 0.5, 0.1),
    "yellow": (0.95, 0.85, 0.15), "green": (0.2, 0.6, 0.2), "darkgreen": (0.1, 0.35, 0.12),
    "blue": (0.15, 0.3, 0.8), "navy": (0.08, 0.12, 0.4), "lightblue": (0.55, 0.75, 0.95),
    "purple": (0.5, 0.2, 0.6), "pink": (0.95, 0.6, 0.7), "brown": (0.45, 0.28, 0.12),
    "tan": (0.8, 0.68, 0.5), "beige": (0.9, 0.85, 0.7), "silver": (0.75, 0.76, 0.78),
    "teal": (0.1, 0.55, 0.55), "olive": (0.45, 0.45, 0.15),
}


class SceneError(ValueError):
    """A scene file that cannot be used, with the file, the field and the reason."""

    def __init__(self, source: str, field: str, message: str) -> None:
        self.source, self.field, self.message = source, field, message
        where = f"{source}: {field}: " if field else f"{source}: "
        super().__init__(where + message)


Color = tuple[float, float, float]


# What a scene may ask for. Far above any real scene, and low enough that a bad one
# fails here with one line instead of in the world grid with a MemoryError.
MAX_SIDE_M = 500.0  # of the bounds
MAX_CELLS = 4_000_000  # of the occupancy grid (bounds / grid_resolution, squared)
MAX_SIZE_M = 100.0  # of any part or wall
MAX_ITEMS = 2000  # objects, walls, areas, parts
MAX_TEXT = 2000  # characters of any description, appearance or detail
MAX_FILE_BYTES = 2_000_000  # of a scene or task file (the built-in ones are ~10 KB)


class _Strict(BaseModel):
    # NaN and inf are refused: they pass comparisons silently and break geometry later.
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


def _parse_color(value: object) -> Color:
    if isinstance(value, str):
        v = value.strip().lower()
        if v.startswith("#") and len(v) == 7:
            try:
                return (int(v[1:3], 16) / 255, int(v[3:5], 16) / 255, int(v[5:7], 16) / 255)
            except ValueError:
                pass
        if v in NAMED_COLORS:
            return NAMED_COLORS[v]
        from matplotlib.colors import CSS4_COLORS, to_rgb  # any CSS name: "whitesmoke"

        if v.replace(" ", "") in CSS4_COLORS:
            r, g, b = to_rgb(CSS4_COLORS[v.replace(" ", "")])
            return (float(r), float(g), float(b))
        raise ValueError(f"unknown colour {value!r}: use a CSS colour name ('blue', 'darkgrey', "
                         "'whitesmoke'), '#rrggbb' or [r, g, b] in 0..1")
    if isinstance(value, list | tuple) and len(value) == 3:
        rgb = tuple(float(c) for c in value)
        if all(0.0 <= c <= 1.0 for c in rgb):
            return (rgb[0], rgb[1], rgb[2])
    raise ValueError("colour must be a name, '#rrggbb' or [r, g, b] with components in 0..1")


class Box(_Strict):
    """An axis-aligned box in the object's frame; ``size`` is full extents [x, y, z]."""

    type: Literal["box"] = "box"
    size: tuple[float, float, float]
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)  # of the base centre, object frame
    color: Color | None = None

    @field_validator("size")
    @classmethod
    def _positive(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        if min(v) <= 0:
            raise ValueError("all sizes must be > 0")
        if max(v) > MAX_SIZE_M:
            raise ValueError(f"sizes must be at most {MAX_SIZE_M:g} m")
        return v

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color | None:
        return None if v is None else _parse_color(v)

    @property
    def height(self) -> float:
        return self.size[2]

    def footprint(self) -> Polygon:
        sx, sy, _ = self.size
        return box(self.offset[0] - sx / 2, self.offset[1] - sy / 2,
                   self.offset[0] + sx / 2, self.offset[1] + sy / 2)


class Cylinder(_Strict):
    """An upright cylinder in the object's frame."""

    type: Literal["cylinder"] = "cylinder"
    radius: float = Field(gt=0, le=MAX_SIZE_M)
    height: float = Field(gt=0, le=MAX_SIZE_M)
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    color: Color | None = None

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color | None:
        return None if v is None else _parse_color(v)

    def footprint(self) -> Polygon:
        ang = np.linspace(0, 2 * np.pi, 24, endpoint=False)
        return Polygon(np.c_[self.offset[0] + self.radius * np.cos(ang),
                             self.offset[1] + self.radius * np.sin(ang)])


Primitive = Annotated[Box | Cylinder, Field(discriminator="type")]


class Composite(_Strict):
    """Several primitives rigidly joined (a cart: deck, handle, wheels)."""

    type: Literal["composite"] = "composite"
    parts: list[Primitive] = Field(min_length=1, max_length=MAX_ITEMS)


Shape = Annotated[Box | Cylinder | Composite, Field(discriminator="type")]


class Pose(_Strict):
    x: float
    y: float
    z: float | None = None  # base height; default: the floor, or the top of ``on``
    yaw_deg: float = 0.0


class SceneObject(_Strict):
    """One object. ``appearance`` is what a camera-level encoder picks up; ``details``
    only a close, unoccluded look reveals."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    category: str = Field(min_length=1, max_length=200)
    shape: Shape
    pose: Pose
    color: Color = NAMED_COLORS["grey"]
    appearance: str = Field(min_length=1, max_length=MAX_TEXT)
    details: str = Field(default="", max_length=MAX_TEXT)
    # Strict: YAML 1.2 reads `yes` as a string, and "yes" must not pass as true.
    graspable: StrictBool = False
    movable: StrictBool = False
    supports: StrictBool = False
    covers: str | None = None
    on: str | None = None

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color:
        return _parse_color(v)

    def parts(self) -> list[Box | Cylinder]:
        return list(self.shape.parts) if isinstance(self.shape, Composite) else [self.shape]

    @property
    def height(self) -> float:
        return max(p.offset[2] + p.height for p in self.parts())


class Wall(_Strict):
    """A straight wall segment (also used for building façades outdoors)."""

    start: tuple[float, float] = Field(alias="from")
    end: tuple[float, float] = Field(alias="to")
    thickness: float = Field(default=0.15, gt=0, le=MAX_SIZE_M)
    height: float = Field(default=2.6, gt=0, le=MAX_SIZE_M)
    color: Color | None = None

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color | None:
        return None if v is None else _parse_color(v)

    def footprint(self) -> Polygon:
        (x0, y0), (x1, y1) = self.start, self.end
        length = math.hypot(x1 - x0, y1 - y0)
        if length == 0:
            raise ValueError("wall has zero length")
        rect = box(-self.thickness / 2, -self.thickness / 2,
                   length + self.thickness / 2, self.thickness / 2)
        rect = rotate(rect, math.atan2(y1 - y0, x1 - x0), origin=(0, 0), use_radians=True)
        return translate(rect, x0, y0)


class Area(_Strict):
    """A named part of the plan (a room, the parking lot), drawn on the floor."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    rect: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
    appearance: str | None = None  # what the floor looks like there, e.g. "asphalt"
    color: Color | None = None

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color | None:
        return None if v is None else _parse_color(v)

    @field_validator("rect")
    @classmethod
    def _ordered(cls, v: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        if v[2] <= v[0] or v[3] <= v[1]:
            raise ValueError("rect must be [xmin, ymin, xmax, ymax] with xmax > xmin, ymax > ymin")
        return v


class Surfaces(_Strict):
    """Appearance of what is not an object (read by the simulated encoder)."""

    floor: str = "floor"
    wall: str = "wall"
    floor_color: Color = NAMED_COLORS["lightgrey"]
    wall_color: Color = NAMED_COLORS["white"]

    @field_validator("floor_color", "wall_color", mode="before")
    @classmethod
    def _color(cls, v: object) -> Color:
        return _parse_color(v)


class RobotStart(_Strict):
    x: float
    y: float
    yaw_deg: float = 0.0


class Scene(_Strict):
    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$", max_length=80)
    description: str = Field(default="", max_length=MAX_TEXT)
    outdoor: StrictBool = False
    bounds: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax of the navigable world
    grid_resolution: float = Field(default=0.1, gt=0.01, le=1.0)
    surfaces: Surfaces = Surfaces()
    walls: list[Wall] = Field(default=[], max_length=MAX_ITEMS)
    areas: list[Area] = Field(default=[], max_length=MAX_ITEMS)
    objects: list[SceneObject] = Field(min_length=1, max_length=MAX_ITEMS)
    robot_start: RobotStart

    @cached_property
    def by_name(self) -> dict[str, SceneObject]:
        return {o.name: o for o in self.objects}

    @property
    def area_m2(self) -> float:
        x0, y0, x1, y1 = self.bounds
        return (x1 - x0) * (y1 - y0)

    def categories(self) -> list[str]:
        return sorted({o.category for o in self.objects})


# --------------------------------------------------------------------------- geometry


def object_base_z(scene: Scene, obj: SceneObject) -> float:
    """Height of an object's base: explicit, on top of what it sits on, or the floor."""
    if obj.pose.z is not None:
        return obj.pose.z
    if obj.on is not None:
        sup = scene.by_name[obj.on]
        return object_base_z(scene, sup) + sup.height
    return 0.0


def part_footprints(obj: SceneObject, x: float | None = None, y: float | None = None,
                    yaw_deg: float | None = None) -> Iterator[tuple[Polygon, float, float]]:
    """World footprints of an object's parts with their z-range relative to the base."""
    x = obj.pose.x if x is None else x
    y = obj.pose.y if y is None else y
    yaw = obj.pose.yaw_deg if yaw_deg is None else yaw_deg
    for p in obj.parts():
        fp = translate(rotate(p.footprint(), yaw, origin=(0, 0)), x, y)
        yield fp, p.offset[2], p.offset[2] + p.height


def object_footprint(obj: SceneObject) -> Polygon:
    from shapely import union_all

    return union_all([fp for fp, _, _ in part_footprints(obj)])


# --------------------------------------------------------------------------- loading

_TOL = 1e-3  # metres of overlap tolerated (touching is fine)


def _check(scene: Scene, source: str) -> None:
    """Everything the schema cannot say, first problem first: names, relations, sizes,
    walls, objects against the bounds, walls and each other, the robot's start."""
    _check_names(scene, source)
    _check_relations(scene, source)
    world = _check_bounds(scene, source)
    wall_fps = _check_walls(scene, source, world)
    solids = _check_objects(scene, source, world, wall_fps)
    _check_overlaps(scene, source, solids)
    _check_start(scene, source, world, wall_fps, solids)


# (object index, footprint, z from, z to) of every part of every object
_Solid = tuple[int, Polygon, float, float]


def _check_names(scene: Scene, source: str) -> None:
    names: dict[str, int] = {}
    for i, o in enumerate(scene.objects):
        if o.name in names:
            raise SceneError(source, f"objects[{i}].name",
                             f"duplicate object name {o.name!r} (also objects[{names[o.name]}])")
        names[o.name] = i
    area_names = [a.name for a in scene.areas]
    for i, a in enumerate(scene.areas):
        if area_names.count(a.name) > 1:
            raise SceneError(source, f"areas[{i}].name", f"duplicate area name {a.name!r}")


def _check_relations(scene: Scene, source: str) -> None:
    """``covers`` and ``on`` name other objects, ``on`` one that supports things, and
    ``on`` chains end."""
    names = {o.name for o in scene.objects}
    for i, o in enumerate(scene.objects):
        for rel in ("covers", "on"):
            target = getattr(o, rel)
            if target is None:
                continue
            if target not in names:
                raise SceneError(source, f"objects[{i}].{rel}",
                                 f"{o.name!r} {rel} {target!r}, but no object has that name")
            if target == o.name:
                raise SceneError(source, f"objects[{i}].{rel}",
                                 f"{o.name!r} cannot be {rel} itself")
        if o.on is not None and not scene.by_name[o.on].supports:
            raise SceneError(source, f"objects[{i}].on",
                             f"{o.name!r} is on {o.on!r}, which does not have supports: true")
    for i, o in enumerate(scene.objects):
        seen, cur = {o.name}, o
        while cur.on is not None:
            cur = scene.by_name[cur.on]
            if cur.name in seen:
                raise SceneError(source, f"objects[{i}].on",
                                 f"cycle of 'on' relations through {cur.name!r}")
            seen.add(cur.name)


def _check_bounds(scene: Scene, source: str) -> Polygon:
    """The bounds as a polygon, once they and the grid they make are of a sane size."""
    x0, y0, x1, y1 = scene.bounds
    if x1 <= x0 or y1 <= y0:
        raise SceneError(source, "bounds", "must be [xmin, ymin, xmax, ymax] with max > min")
    if max(x1 - x0, y1 - y0) > MAX_SIDE_M or max(map(abs, scene.bounds)) > 10 * MAX_SIDE_M:
        raise SceneError(source, "bounds", f"{list(scene.bounds)} is too large: at most "
                         f"{MAX_SIDE_M:g} m a side, within {10 * MAX_SIDE_M:g} m of the origin")
    cells = ((x1 - x0) / scene.grid_resolution) * ((y1 - y0) / scene.grid_resolution)
    if cells > MAX_CELLS:
        raise SceneError(source, "grid_resolution", f"{scene.grid_resolution:g} m gives "
                         f"{cells:.3g} grid cells over the bounds; at most {MAX_CELLS:.3g}: "
                         "use a coarser resolution")
    return box(x0, y0, x1, y1)


def _check_walls(scene: Scene, source: str, world: Polygon) -> list[Polygon]:
    """Each wall's footprint, inside the bounds (walls may stand on their edge)."""
    near_world = world.buffer(1.0)
    wall_fps = []
    for i, w in enumerate(scene.walls):
        try:
            fp = w.footprint()
        except ValueError as e:
            raise SceneError(source, f"walls[{i}]", str(e)) from None
        if not near_world.contains(fp):
            raise SceneError(source, f"walls[{i}]", "lies (partly) outside the scene bounds "
                             f"{list(scene.bounds)}")
        wall_fps.append(fp)
    return wall_fps


def _check_objects(scene: Scene, source: str, world: Polygon,
                   wall_fps: list[Polygon]) -> list[_Solid]:
    """Every part of every object inside the bounds and clear of walls below their top;
    the parts' footprints with absolute z ranges."""
    solids: list[_Solid] = []
    for i, o in enumerate(scene.objects):
        base = object_base_z(scene, o)
        for fp, z0, z1 in part_footprints(o):
            if not world.buffer(_TOL).contains(fp):
                raise SceneError(source, f"objects[{i}].pose",
                                 f"{o.name!r} lies (partly) outside the scene bounds "
                                 f"{list(scene.bounds)}")
            for j, wfp in enumerate(wall_fps):
                if fp.intersection(wfp).area > _TOL**2 * 100 and base + z0 < scene.walls[j].height:
                    raise SceneError(source, f"objects[{i}].pose",
                                     f"{o.name!r} intersects walls[{j}]")
            solids.append((i, fp, base + z0, base + z1))
    return solids


def _check_overlaps(scene: Scene, source: str, solids: list[_Solid]) -> None:
    """No two objects overlap, unless one covers or stands on the other."""
    def related(a: SceneObject, b: SceneObject) -> bool:
        # An occluder encloses what it covers; a stack touches what it stands on.
        return a.covers == b.name or b.covers == a.name or a.on == b.name or b.on == a.name

    for ai in range(len(solids)):
        i, fpa, za0, za1 = solids[ai]
        for bi in range(ai + 1, len(solids)):
            j, fpb, zb0, zb1 = solids[bi]
            if i == j or related(scene.objects[i], scene.objects[j]):
                continue
            if min(za1, zb1) - max(za0, zb0) <= _TOL:
                continue
            if fpa.intersection(fpb).area > _TOL * 10:
                oa, ob = scene.objects[i], scene.objects[j]
                raise SceneError(source, f"objects[{i}].pose",
                                 f"{oa.name!r} intersects {ob.name!r} (objects[{j}])")


def _check_start(scene: Scene, source: str, world: Polygon, wall_fps: list[Polygon],
                 solids: list[_Solid]) -> None:
    """The robot starts inside the bounds, clear of walls and of anything lower than it."""
    start = scene.robot_start
    robot = Point(start.x, start.y).buffer(ROBOT_RADIUS)
    if not world.contains(robot):
        raise SceneError(source, "robot_start", "the robot start is outside the scene bounds")
    for j, wfp in enumerate(wall_fps):
        if robot.intersects(wfp):
            raise SceneError(source, "robot_start", f"the robot start is inside walls[{j}]")
    for i, fp, z0, _ in solids:
        if z0 < ROBOT_HEIGHT and robot.intersects(fp):
            raise SceneError(source, "robot_start",
                             f"the robot start is inside {scene.objects[i].name!r}")


ROBOT_HEIGHT = 1.0


SHAPE_TAGS = ("box", "cylinder", "composite")
MAX_LISTED = 5  # further validation problems named in one error, after the first


def explain_validation(e: ValidationError, tags: tuple[str, ...] = SHAPE_TAGS
                       ) -> tuple[str, str]:
    """(field path, message) of a pydantic error, for one-line file errors: the first
    problem, a count of the rest, and no discriminator ``tags`` in the path (they say
    nothing useful)."""
    errors = e.errors()

    def where(err: Any) -> str:
        path = ""
        for part in err["loc"]:
            if isinstance(part, int):
                path += f"[{part}]"
            elif part not in tags:
                path += ("." if path else "") + str(part)
        return path

    # The others too, so that one run shows everything to fix: a few in full, a count.
    rest = [f"{where(x)}: {x['msg']}" for x in errors[1:MAX_LISTED + 1]]
    more = ""
    if rest:
        left = len(errors) - 1 - len(rest)
        more = (f" (and {len(errors) - 1} more problems: " + "; ".join(rest)
                + (f"; {left} more" if left else "") + ")")
    return where(errors[0]), errors[0]["msg"] + more


def parse_scene(data: object, source: str = "<scene>") -> Scene:
    """Validate already-parsed YAML data into a :class:`Scene`."""
    if not isinstance(data, dict):
        raise SceneError(source, "", "a scene file must be a mapping at the top level")
    try:
        scene = Scene.model_validate(data)
    except ValidationError as e:
        raise SceneError(source, *explain_validation(e)) from None
    _check(scene, source)
    return scene


def read_yaml(text: str) -> object:
    """Parse YAML with 1.2 booleans, bounded (shared by scene and task files)."""
    return load_yaml(text)


def read_yaml_file(path: Path, error: Callable[[str, str, str], Exception],
                   max_bytes: int = MAX_FILE_BYTES) -> object:
    """A YAML file's data, through the one bounded reader (:mod:`clue.files`); an
    unreadable, oversized, special, binary or non-UTF-8 file or bad YAML raises
    ``error(file, where, what)`` (SceneError, TaskError: the same one-line message
    either way)."""
    try:
        return read_yaml_path(path, max_bytes, "scene or task file")
    except InputFileError as e:
        raise error(e.path, e.where, e.why) from None


def load_scene(path: str | Path) -> Scene:
    """Load a scene from a YAML file, raising :class:`SceneError` for anything wrong."""
    path = Path(path)
    return parse_scene(read_yaml_file(path, SceneError), str(path))


def builtin_scene_names() -> list[str]:
    files = resources.files("clue.world") / "scenes"
    return sorted(p.name.removesuffix(".yaml") for p in files.iterdir() if p.name.endswith(".yaml"))


def resolve_scene(name_or_path: str) -> Scene:
    """A built-in environment by name (``lab``) or a scene file by path."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return load_scene(p)
    names = builtin_scene_names()
    if name_or_path not in names:
        raise SceneError(name_or_path, "", "no built-in environment of that name (have: "
                         f"{', '.join(names)}) and no such file")
    ref = resources.files("clue.world") / "scenes" / f"{name_or_path}.yaml"
    with resources.as_file(ref) as f:
        return load_scene(f)
