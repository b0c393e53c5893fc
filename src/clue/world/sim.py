"""The simulated world: a scene's mutable state, its renderer and its ground truth.

``SimWorld`` owns where every object is now, what the robot holds, and the camera.
Its :class:`SimTruth` is the only door to that state, used by the simulated robot,
the simulated sensors and the benchmark grader.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely import Point, Polygon

from clue.planning.grid import FREE, OCCUPIED, Grid2D
from clue.types import Frame, Pose2D
from clue.world.render import Camera, SceneModel, optical_pose
from clue.world.scene import (
    ROBOT_HEIGHT,
    Scene,
    SceneObject,
    object_base_z,
    part_footprints,
)
from clue.world.truth import ObjectState

# A map point of an object lies on its surface, give or take a voxel or two: a point
# this near an object's height range is at its height.
AT_HEIGHT = 0.15


def height_gap(z: float, base: float, top: float) -> float:
    """How far height ``z`` lies outside ``[base, top]`` (0 within it)."""
    return max(base - z, z - top, 0.0)


@dataclass
class _Placed:
    position: NDArray[np.float64]  # base centre
    yaw: float


@dataclass(frozen=True)
class CameraConfig:
    width: int = 320
    height: int = 240
    hfov_deg: float = 90.0
    mount_height: float = 1.0  # Spot's ZED 2i sits about 1 m above the floor
    max_depth: float | None = None  # None: 10 m indoors, 20 m outdoors (the ZED's range)


class WorldState:
    """Where every object of a scene is now and what the robot holds: the state the
    ground truth answers from. :class:`SimWorld` is one that also renders; a served
    simulator's client keeps one as a mirror of the server's, for its simulated
    sensors and its grader (:meth:`to_json`, :meth:`apply`)."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self._initial: dict[str, _Placed] = {}
        self._now: dict[str, _Placed] = {}
        for o in scene.objects:
            p = _Placed(np.array([o.pose.x, o.pose.y, object_base_z(scene, o)]),
                        float(np.deg2rad(o.pose.yaw_deg)))
            self._initial[o.name] = p
            self._now[o.name] = _Placed(p.position.copy(), p.yaw)
        self.held: str | None = None
        self.truth = SimTruth(self)

    def footprints(self, name: str) -> list[tuple[Polygon, float, float]]:
        """Current world footprints of an object's parts with absolute z ranges."""
        o = self.scene.by_name[name]
        p = self._now[name]
        return [(fp, p.position[2] + z0, p.position[2] + z1)
                for fp, z0, z1 in part_footprints(o, p.position[0], p.position[1],
                                                  float(np.rad2deg(p.yaw)))]

    def footprint(self, name: str) -> Polygon:
        return shapely.union_all([fp for fp, _, _ in self.footprints(name)])

    def box(self, name: str) -> tuple[Polygon, float, float]:
        """An object's footprint now, with the heights of its base and its top."""
        z = float(self._now[name].position[2])
        return self.footprint(name), z, z + self.scene.by_name[name].height

    def move_object(self, name: str, position: NDArray[np.float64], yaw: float) -> None:
        self._now[name] = _Placed(np.asarray(position, dtype=np.float64).copy(), float(yaw))

    def object_position(self, name: str) -> NDArray[np.float64]:
        return self._now[name].position.copy()

    def initial_position(self, name: str) -> NDArray[np.float64]:
        return self._initial[name].position.copy()

    def object_yaw(self, name: str) -> float:
        return self._now[name].yaw

    def to_json(self) -> dict[str, object]:
        """The state as plain values: what is held and each object's base and yaw."""
        return {"held": self.held,
                "objects": [[n, *(float(v) for v in p.position), p.yaw]
                            for n, p in self._now.items()]}

    def apply(self, data: object) -> None:
        """Take the state :meth:`to_json` of a world of the same scene gave; a
        ``ValueError`` says what does not fit."""
        if not isinstance(data, dict) or not isinstance(data.get("objects"), list):
            raise ValueError("a world state is {held, objects: [[name, x, y, z, yaw], ...]}")
        held = data.get("held")
        if held is not None and held not in self._now:
            raise ValueError(f"the state holds {held!r}, which the scene does not have")
        moves = []
        for row in data["objects"]:
            if not (isinstance(row, list) and len(row) == 5 and row[0] in self._now
                    and all(isinstance(v, int | float) for v in row[1:])):
                raise ValueError(f"not an object of the scene with its pose: {str(row)[:80]}")
            moves.append((row[0], np.array(row[1:4], np.float64), float(row[4])))
        self.held = held
        for name, pos, yaw in moves:
            self.move_object(name, pos, yaw)


class SimWorld(WorldState):
    """A scene made live: object poses that change, a held object, a camera."""

    def __init__(self, scene: Scene, camera: CameraConfig | None = None) -> None:
        super().__init__(scene)
        camera = camera or CameraConfig()
        if camera.max_depth is None:
            camera = replace(camera, max_depth=20.0 if scene.outdoor else 10.0)
        self.camera_config = camera
        self._model = SceneModel(scene)
        self._camera: Camera | None = None
        x0, y0, _, _ = scene.bounds
        self._grid_origin = (x0, y0)
        self._static = self._rasterise_static()
        self._grid: Grid2D | None = None
        # Told of every frame rendered, as it is (the served simulator publishes it then).
        self.rendered: Callable[[Frame], None] | None = None

    # ------------------------------------------------------------------ geometry

    def _grid_shape(self) -> tuple[int, int]:
        x0, y0, x1, y1 = self.scene.bounds
        r = self.scene.grid_resolution
        return int(np.ceil((y1 - y0) / r)), int(np.ceil((x1 - x0) / r))

    def _cell_centres(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        h, w = self._grid_shape()
        r = self.scene.grid_resolution
        xs = self._grid_origin[0] + (np.arange(w) + 0.5) * r
        ys = self._grid_origin[1] + (np.arange(h) + 0.5) * r
        gx, gy = np.meshgrid(xs, ys)
        return gx, gy

    def _rasterise(self, polys: list[Polygon]) -> NDArray[np.bool_]:
        gx, gy = self._cell_centres()
        out = np.zeros(gx.shape, dtype=bool)
        r = self.scene.grid_resolution
        for poly in polys:
            # Grow by half a cell so thin parts (table legs, walls) are never missed.
            poly = poly.buffer(r * 0.5)
            bx0, by0, bx1, by1 = poly.bounds
            sel = (gx >= bx0) & (gx <= bx1) & (gy >= by0) & (gy <= by1)
            if sel.any():
                out[sel] |= shapely.contains_xy(poly, gx[sel], gy[sel])
        return out

    def _rasterise_static(self) -> NDArray[np.bool_]:
        return self._rasterise([w.footprint() for w in self.scene.walls])

    def occupancy(self) -> Grid2D:
        """The true occupancy grid: walls and everything (not held) below robot height."""
        if self._grid is None:
            polys = [fp for o in self.scene.objects if o.name != self.held
                     for fp, z0, _ in self.footprints(o.name) if z0 < ROBOT_HEIGHT]
            occ = self._static | self._rasterise(polys)
            data = np.where(occ, OCCUPIED, FREE).astype(np.int8)
            self._grid = Grid2D(data, self._grid_origin, self.scene.grid_resolution)
        return self._grid

    # ------------------------------------------------------------------ state

    def move_object(self, name: str, position: NDArray[np.float64], yaw: float) -> None:
        super().move_object(name, position, yaw)
        self._model.set_object_pose(name, self._now[name].position, yaw)
        self._grid = None

    # ------------------------------------------------------------------ sensing

    def render(self, pose: Pose2D, timestamp: float = 0.0, pitch: float = 0.0) -> Frame:
        """Capture a frame from the robot's camera at ``pose``."""
        if self._camera is None:
            c = self.camera_config
            assert c.max_depth is not None
            self._camera = Camera(self._model, c.width, c.height, c.hfov_deg, c.max_depth)
        cam = self._camera
        cam.place(np.array([pose.x, pose.y, self.camera_config.mount_height]), pose.yaw, pitch)
        rgb, depth, inst = cam.render()
        frame = Frame(rgb=rgb, depth=depth, intrinsics=cam.intrinsics,
                      cam_to_world=cam.cam_to_world.copy(), timestamp=timestamp, instance=inst)
        if self.rendered is not None:
            self.rendered(frame)
        return frame

    def camera_pose(self, pose: Pose2D, pitch: float = 0.0) -> NDArray[np.float64]:
        """``cam_to_world`` of the camera at ``pose`` (what :meth:`render` would see from)."""
        h = self.camera_config.mount_height
        return optical_pose(np.array([pose.x, pose.y, h]), pose.yaw, pitch)

    def close(self) -> None:
        if self._camera is not None:
            self._camera.close()
            self._camera = None

    def __enter__(self) -> SimWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class SimTruth:
    """Ground truth of a :class:`WorldState` (see :class:`clue.world.truth.GroundTruth`)."""

    def __init__(self, world: WorldState) -> None:
        self._w = world
        sc = world.scene
        self._names = ["floor", "wall", *(o.name for o in sc.objects), *(a.name for a in sc.areas)]
        self._appearance = [sc.surfaces.floor, sc.surfaces.wall,
                            *(o.appearance for o in sc.objects),
                            *(a.appearance or sc.surfaces.floor for a in sc.areas)]

    @property
    def instance_names(self) -> list[str]:
        return self._names

    @property
    def instance_appearance(self) -> list[str]:
        return self._appearance

    @property
    def n_objects(self) -> int:
        return len(self._w.scene.objects)

    @property
    def scene(self) -> Scene:
        return self._w.scene

    def object(self, name: str) -> SceneObject:
        return self._w.scene.by_name[name]

    def covered_by(self, name: str) -> str | None:
        """The occluder over ``name`` now: one that covers it, is not held, and still
        sits where it hides it."""
        pos = self._w.object_position(name)
        for o in self._w.scene.objects:
            if (o.covers == name and self._w.held != o.name
                    and np.linalg.norm(self._w.object_position(o.name)[:2] - pos[:2]) < 0.25):
                return o.name
        return None

    def state(self, name: str) -> ObjectState:
        o = self._w.scene.by_name[name]
        return ObjectState(name=name, category=o.category,
                           position=self._w.object_position(name),
                           yaw=self._w.object_yaw(name), held=self._w.held == name,
                           covered_by=self.covered_by(name))

    def held_object(self) -> str | None:
        return self._w.held

    def object_near(self, xy: NDArray[np.float64], radius: float = 1.0,
                    z: float | None = None) -> str | None:
        """The object a map coordinate refers to.

        Distances are to an object's footprint now and where it started (a node made
        before an object was moved still refers to it), except for a cover lifted off
        what it covered: where it lay, the thing uncovered is what is there now. Among
        objects equally close (a point inside a tarp and the barrel under it), one at
        the point's height ``z``, when it has one (a jar on a shelf, not the bottle on
        the shelf above), then the smallest footprint wins: it is the most specific
        referent.
        """
        pt = Point(float(xy[0]), float(xy[1]))
        best: list[tuple[float, float, float, str]] = []
        for o in self._w.scene.objects:
            now = self._w.footprint(o.name)
            d = pt.distance(now)
            zs = [float(self._w.object_position(o.name)[2])]
            init = self._w.initial_position(o.name)
            lifted_cover = o.covers is not None and self.covered_by(o.covers) != o.name
            if not lifted_cover and not np.allclose(init, self._w.object_position(o.name)):
                start_fp = shapely.union_all([fp for fp, _, _ in part_footprints(o)])
                d = min(d, pt.distance(start_fp))
                zs.append(float(init[2]))
            if d <= radius:
                dz = 0.0 if z is None else min(height_gap(z, b, b + o.height) for b in zs)
                best.append((d, dz, now.area, o.name))
        if not best:
            return None
        dmin = min(b[0] for b in best)
        close = [b for b in best if b[0] <= dmin + 0.05]
        return min(close, key=lambda b: (b[1] > AT_HEIGHT, b[2]))[3]
