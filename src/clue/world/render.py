"""MuJoCo model building and offscreen RGB-D + instance rendering of a scene.

The model is built procedurally with ``MjSpec``: a floor, floor areas, wall boxes and
one mocap body per object, so that moving an object (lifting a tarp, carrying a bag) is
a position change with no recompile. Rendering uses the low-level ``mjr_*`` API so that
one pass yields RGB and depth together and a second pass the segmentation: that is what
makes ~150+ frames/s possible on a software EGL renderer.
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # must be set before mujoco is imported

import mujoco
import numpy as np
from numpy.typing import NDArray

from clue.types import Intrinsics
from clue.world.scene import Scene, object_base_z
from clue.world.truth import FLOOR_ID, WALL_ID

_R = mujoco.mjtRndFlag


def _quat_from_mat(mat: NDArray[np.float64]) -> NDArray[np.float64]:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(mat, dtype=np.float64).ravel())
    return q


def yaw_quat(yaw: float) -> NDArray[np.float64]:
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


def _area_heights(scene: Scene) -> list[float]:
    """The height of each floor area's box: one of four layers, so that touching areas
    do not fight over a pixel, and an area that overlaps earlier ones above all of them
    (a shed listed after the yard it stands in is drawn over it)."""
    r = np.asarray([a.rect for a in scene.areas], np.float64).reshape(-1, 4)
    # which pairs overlap, all at once: a scene may hold 2,000 areas
    lo, hi = r[:, :2], r[:, 2:]
    overlap = np.asarray((np.minimum(hi[:, None], hi[None]) > np.maximum(lo[:, None], lo[None]))
                         .all(axis=2), bool)
    out = 0.0005 + 0.0005 * (np.arange(len(r)) % 4)
    for k in range(len(r)):
        under = out[:k][overlap[k, :k]]
        if len(under):
            out[k] = max(out[k], float(under.max()) + 0.0005)
    return [float(z) for z in out]


class SceneModel:
    """The compiled MuJoCo model of a scene plus the geom → instance-id table.

    Instance ids: 0 floor, 1 wall, 2 + i for scene object i, then 2 + n + k for area k.
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        spec = mujoco.MjSpec()
        spec.visual.quality.offsamples = 0  # no MSAA: software GL is 10x faster without
        # Coarse tessellation: software rasterising is vertex-bound here, and a barrel
        # needs no more than 16 sides nor a box face more than one quad.
        spec.visual.quality.numslices = 16
        spec.visual.quality.numstacks = 2
        spec.visual.quality.numquads = 1
        spec.visual.global_.offwidth = 1280
        spec.visual.global_.offheight = 960
        spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
        spec.visual.headlight.diffuse = [0.45, 0.45, 0.45]
        spec.visual.headlight.specular = [0.0, 0.0, 0.0]
        x0, y0, x1, y1 = scene.bounds
        extent = float(max(x1 - x0, y1 - y0))
        spec.stat.extent = extent
        spec.visual.map.znear = 0.02 / extent  # 2 cm near plane (relative to extent)
        spec.visual.map.zfar = 4.0
        wb = spec.worldbody
        self.n_objects = len(scene.objects)
        geom_inst: list[int] = []

        def add(body: mujoco.MjsBody, inst: int, **kw: object) -> None:
            body.add_geom(**kw)
            geom_inst.append(inst)

        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        fc = scene.surfaces.floor_color
        # The floor ends at the scene's bounds: beyond them there is nothing to drive on,
        # so the camera must not see free floor there (no depth return instead).
        add(wb, FLOOR_ID, type=mujoco.mjtGeom.mjGEOM_BOX, pos=[cx, cy, -0.05],
            size=[(x1 - x0) / 2, (y1 - y0) / 2, 0.05], rgba=[*fc, 1.0])
        for k, (a, z) in enumerate(zip(scene.areas, _area_heights(scene), strict=True)):
            if a.color is None:
                continue
            ax0, ay0, ax1, ay1 = a.rect
            add(wb, 2 + self.n_objects + k, type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=[(ax0 + ax1) / 2, (ay0 + ay1) / 2, z],
                size=[(ax1 - ax0) / 2, (ay1 - ay0) / 2, 0.0005], rgba=[*a.color, 1.0])
        wc = scene.surfaces.wall_color
        for w in scene.walls:
            (wx0, wy0), (wx1, wy1) = w.start, w.end
            length = float(np.hypot(wx1 - wx0, wy1 - wy0))
            yaw = float(np.arctan2(wy1 - wy0, wx1 - wx0))
            add(wb, WALL_ID, type=mujoco.mjtGeom.mjGEOM_BOX,
                pos=[(wx0 + wx1) / 2, (wy0 + wy1) / 2, w.height / 2],
                quat=yaw_quat(yaw).tolist(),
                size=[length / 2 + w.thickness / 2, w.thickness / 2, w.height / 2],
                rgba=[*(w.color or wc), 1.0])

        self.object_body: list[str] = []
        for i, o in enumerate(scene.objects):
            base = object_base_z(scene, o)
            body = wb.add_body(name=f"obj:{o.name}", mocap=True,
                               pos=[o.pose.x, o.pose.y, base],
                               quat=yaw_quat(np.deg2rad(o.pose.yaw_deg)).tolist())
            self.object_body.append(body.name)
            for p in o.parts():
                rgba = [*(p.color or o.color), 1.0]
                ox, oy, oz = p.offset
                if p.type == "box":
                    sx, sy, sz = p.size
                    add(body, 2 + i, type=mujoco.mjtGeom.mjGEOM_BOX, pos=[ox, oy, oz + sz / 2],
                        size=[sx / 2, sy / 2, sz / 2], rgba=rgba)
                else:
                    add(body, 2 + i, type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                        pos=[ox, oy, oz + p.height / 2], size=[p.radius, p.height / 2, 0],
                        rgba=rgba)
        cam_body = wb.add_body(name="camera", mocap=True, pos=[0, 0, 1])
        cam_body.add_camera(name="rgbd", fovy=60.0)
        # Two soft overhead lights, no shadows (shadows cost 10x in software GL).
        for lx, ly in ((x0 + (x1 - x0) * 0.3, cy), (x0 + (x1 - x0) * 0.7, cy)):
            wb.add_light(pos=[lx, ly, 12.0], dir=[0, 0, -1], castshadow=False,
                         diffuse=[0.35, 0.35, 0.35], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.geom_instance = np.asarray(geom_inst, dtype=np.int32)
        assert len(self.geom_instance) == self.model.ngeom
        self.mocap_of = {o.name: int(self.model.body(f"obj:{o.name}").mocapid[0])
                         for o in scene.objects}
        self.camera_mocap = int(self.model.body("camera").mocapid[0])
        mujoco.mj_kinematics(self.model, self.data)

    def set_object_pose(self, name: str, xyz: NDArray[np.float64], yaw: float) -> None:
        mid = self.mocap_of[name]
        self.data.mocap_pos[mid] = xyz
        self.data.mocap_quat[mid] = yaw_quat(yaw)
        mujoco.mj_kinematics(self.model, self.data)


def _camera_axes(yaw: float, pitch: float
                 ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Right, up and forward of a camera looking along ``yaw``, tilted down by ``pitch``."""
    fwd = np.array([np.cos(yaw) * np.cos(pitch), np.sin(yaw) * np.cos(pitch), -np.sin(pitch)])
    right = np.array([np.sin(yaw), -np.cos(yaw), 0.0])
    return right, np.cross(right, fwd), fwd


def optical_pose(position: NDArray[np.float64], yaw: float, pitch: float = 0.0
                 ) -> NDArray[np.float64]:
    """``cam_to_world`` (OpenCV optical frame) of a camera at ``position`` looking along
    ``yaw``, tilted down by ``pitch``: what :meth:`Camera.place` sets."""
    right, up, fwd = _camera_axes(yaw, pitch)
    m = np.eye(4)
    m[:3, :3] = np.stack([right, -up, fwd], axis=1)
    m[:3, 3] = position
    return m


# GL contexts and their objects a destructor could not free in their own context.
_UNFREED: list[object] = []


class Camera:
    """An offscreen RGB-D + instance camera over a :class:`SceneModel`.

    Owns a GL context; call :meth:`close` (or use as a context manager) to free it.
    """

    def __init__(self, sm: SceneModel, width: int = 320, height: int = 240,
                 hfov_deg: float = 90.0, max_depth: float = 10.0) -> None:
        if width > 1280 or height > 960:
            raise ValueError("resolution above 1280x960 is not supported")
        self.sm = sm
        self.intrinsics = Intrinsics.from_fov(width, height, hfov_deg)
        self.max_depth = max_depth
        m = sm.model
        m.cam_fovy[0] = self.intrinsics.vfov_deg
        self._ctx = mujoco.GLContext(1280, 960)
        self._ctx.make_current()
        self._con = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        self._scn = mujoco.MjvScene(m, maxgeom=max(1000, 2 * m.ngeom))
        for f in (_R.mjRND_SHADOW, _R.mjRND_SKYBOX, _R.mjRND_REFLECTION, _R.mjRND_HAZE,
                  _R.mjRND_FOG):
            self._scn.flags[f] = 0
        self._opt = mujoco.MjvOption()
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._cam.fixedcamid = 0
        self._pert = mujoco.MjvPerturb()
        self._vp = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.zeros((height, width, 3), np.uint8)
        self._zbuf = np.zeros((height, width), np.float32)
        self._seg = np.zeros((height, width, 3), np.uint8)
        ext = m.stat.extent
        self._near = float(m.vis.map.znear * ext)
        self._far = float(m.vis.map.zfar * ext)
        self._closed = False
        self._table_key: tuple[int, int, int] | None = None
        self._table = np.full(1, -1, dtype=np.int32)
        self.sky_color = np.array([200, 215, 235] if sm.scene.outdoor else [60, 60, 66], np.uint8)

    def place(self, position: NDArray[np.float64], yaw: float, pitch: float = 0.0) -> None:
        """Put the camera at ``position`` looking along ``yaw`` (tilted down by ``pitch``)."""
        right, up, fwd = _camera_axes(yaw, pitch)
        # MuJoCo cameras look along their -z with +y up.
        rot = np.stack([right, up, -fwd], axis=1)
        d = self.sm.data
        d.mocap_pos[self.sm.camera_mocap] = position
        d.mocap_quat[self.sm.camera_mocap] = _quat_from_mat(rot)
        mujoco.mj_kinematics(self.sm.model, d)
        mujoco.mj_camlight(self.sm.model, d)
        self.cam_to_world = optical_pose(position, yaw, pitch)

    def render(self) -> tuple[NDArray[np.uint8], NDArray[np.float32], NDArray[np.int32]]:
        """RGB (H,W,3) uint8, metric z-depth (H,W) float32 (0 = no return beyond
        ``max_depth``), instance ids (H,W) int32 (-1 = none)."""
        if self._closed:
            raise RuntimeError("camera is closed")
        self._ctx.make_current()
        m, d, scn = self.sm.model, self.sm.data, self._scn
        mujoco.mjv_updateScene(m, d, self._opt, self._pert, self._cam,
                               mujoco.mjtCatBit.mjCAT_ALL, scn)
        scn.flags[_R.mjRND_SEGMENT] = 0
        scn.flags[_R.mjRND_IDCOLOR] = 0
        mujoco.mjr_render(self._vp, scn, self._con)
        mujoco.mjr_readPixels(self._rgb, self._zbuf, self._vp, self._con)
        scn.flags[_R.mjRND_SEGMENT] = 1
        scn.flags[_R.mjRND_IDCOLOR] = 1
        mujoco.mjr_render(self._vp, scn, self._con)
        mujoco.mjr_readPixels(self._seg, None, self._vp, self._con)
        # OpenGL rows are bottom-up.
        rgb = np.flipud(self._rgb).copy()
        z = np.flipud(self._zbuf)
        near, far = self._near, self._far
        depth = (near / (1.0 - z * (1.0 - near / far))).astype(np.float32)
        depth[(depth > self.max_depth) | (z >= 1.0)] = 0.0
        seg = np.flipud(self._seg).astype(np.int32)
        segid = seg[..., 0] + (seg[..., 1] << 8) + (seg[..., 2] << 16)  # scene geom index + 1
        n = scn.ngeom
        table = self._instance_table()
        inst = table[np.clip(segid, 0, n)]
        inst[segid > n] = -1
        rgb[inst < 0] = self.sky_color  # background where nothing was hit (no skybox drawn)
        return rgb, depth, inst

    def _instance_table(self) -> NDArray[np.int32]:
        """Scene-geom index + 1 -> instance id. mjv_updateScene emits the model's geoms
        in a fixed order, so the table is rebuilt only when that layout changes."""
        scn = self._scn
        n = scn.ngeom
        key = (n, scn.geoms[0].objid if n else -1, scn.geoms[n - 1].objid if n else -1)
        if self._table_key != key:
            table = np.full(n + 1, -1, dtype=np.int32)
            for gi in range(n):
                g = scn.geoms[gi]
                if g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                    table[gi + 1] = self.sm.geom_instance[g.objid]
            self._table, self._table_key = table, key
        return self._table

    def close(self) -> None:
        if not self._closed:
            self._ctx.make_current()
            self._con.free()
            self._ctx.free()
            self._closed = True

    def __del__(self) -> None:
        # A camera dropped unclosed must free its GL objects in its own context: left to
        # the MjrContext's own destructor they are freed in whichever context is current,
        # another camera's, whose framebuffer goes with them (its pictures then stop
        # changing).
        if getattr(self, "_closed", True):
            return
        try:
            self.close()
        except Exception:  # a destructor must not raise
            # Its context is current on another thread (a served simulator's): freeing from
            # here cannot work, and in this thread's context would take another camera's
            # buffers. Kept alive instead, as the process's small leak.
            self._closed = True
            _UNFREED.append((self._con, self._ctx))

    def __enter__(self) -> Camera:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
