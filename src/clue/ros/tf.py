"""Poses over time as tf2 keeps them: quaternion <-> matrix, a timed track per transform
and the tree of ``/tf`` and ``/tf_static`` (transforms chained from a fixed frame to a
target frame), for bags read after the fact and for a robot's live ``/tf`` alike.

A look-up at time ``t`` follows tf2: a sample stamped ``t`` is used as it is (of two
samples with one stamp, the first, as tf2 ignores repeated data); between two samples
the transform is interpolated (linear in translation, slerp in rotation) however far
apart they are; before the first or after the last sample tf2 would refuse to
extrapolate, and here the nearest sample is used only when it lies within a
tolerance (``max_dt``). A static transform is valid at every time.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from clue.ros import RosDataError

Mat = NDArray[np.float64]


MAX_POSE_M = 10_000.0  # from the map frame's origin: a site, not a planet (as --at, --robot)


def pose_matrix(t_xyz: Sequence[float], q_xyzw: Sequence[float]) -> Mat:
    """4 x 4 rigid transform from a translation and a Hamilton quaternion (x, y, z, w);
    the quaternion need not be unit (it is normalised), but must not be zero or NaN, and
    the translation must be within :data:`MAX_POSE_M` of the origin."""
    q = np.asarray(q_xyzw, np.float64)
    n = float(np.linalg.norm(q))
    if not np.isfinite(n) or n < 1e-9:
        raise ValueError(f"not a pose: quaternion {list(q_xyzw)} is zero or not finite")
    if not np.isfinite(t_xyz).all():
        raise ValueError(f"not a pose: translation {list(t_xyz)} is not finite")
    if float(np.abs(np.asarray(t_xyz, np.float64)).max()) > MAX_POSE_M:
        raise ValueError(f"implausible pose: translation {[float(v) for v in t_xyz]} m is "
                         f"over {MAX_POSE_M:g} m from the map frame's origin (wrong units, "
                         "or another frame?)")
    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(q / n).as_matrix()
    m[:3, 3] = t_xyz
    return m


def quaternion_of(r: NDArray[np.float64]) -> list[float]:
    """The unit quaternion (x, y, z, w), w >= 0, of a 3 x 3 rotation matrix, by
    Shepperd's method (the largest of the four squared components first, so no
    division is by a small number). Scipy's ``Rotation.from_matrix`` gives the same
    but takes ~100 us for one matrix; a served camera writes several a frame."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = (
        (float(v) for v in row) for row in r[:3, :3])
    tr = r00 + r11 + r22
    if tr >= max(r00, r11, r22):
        s = 2.0 * math.sqrt(max(1.0 + tr, 0.0))
        q = [(r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s, 0.25 * s]
    elif r00 >= r11 and r00 >= r22:
        s = 2.0 * math.sqrt(max(1.0 + r00 - r11 - r22, 0.0))
        q = [0.25 * s, (r01 + r10) / s, (r02 + r20) / s, (r21 - r12) / s]
    elif r11 >= r22:
        s = 2.0 * math.sqrt(max(1.0 + r11 - r00 - r22, 0.0))
        q = [(r01 + r10) / s, 0.25 * s, (r12 + r21) / s, (r02 - r20) / s]
    else:
        s = 2.0 * math.sqrt(max(1.0 + r22 - r00 - r11, 0.0))
        q = [(r02 + r20) / s, (r12 + r21) / s, 0.25 * s, (r10 - r01) / s]
    n = math.sqrt(sum(v * v for v in q))
    sign = -1.0 if q[3] < 0 else 1.0
    return [sign * v / n for v in q]


def pose_parts(m: Mat) -> tuple[list[float], list[float]]:
    """Translation and unit quaternion (x, y, z, w) of a rigid transform."""
    return [float(v) for v in m[:3, 3]], quaternion_of(m)


def planar_pose(x: float, y: float, yaw: float) -> Mat:
    """The transform of a ground robot at (x, y) facing ``yaw`` (about +z)."""
    c, s = math.cos(yaw), math.sin(yaw)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:2, 3] = x, y
    return m


def yaw_of(m: Mat) -> float:
    """The heading of a transform's x axis in its parent's x-y plane."""
    return math.atan2(float(m[1, 0]), float(m[0, 0]))


def invert(m: Mat) -> Mat:
    out = np.eye(4)
    out[:3, :3] = m[:3, :3].T
    out[:3, 3] = -m[:3, :3].T @ m[:3, 3]
    return out


def blend(a: Mat, b: Mat, alpha: float) -> Mat:
    """Linear in translation, slerp in rotation (what tf2 does between two samples)."""
    ra, rb = Rotation.from_matrix(a[:3, :3]), Rotation.from_matrix(b[:3, :3])
    out = np.eye(4)
    out[:3, :3] = (ra * Rotation.from_rotvec(alpha * (ra.inv() * rb).as_rotvec())).as_matrix()
    out[:3, 3] = (1 - alpha) * a[:3, 3] + alpha * b[:3, 3]
    return out


class PoseTrack:
    """Timed poses of one transform (static: one pose valid at every time), kept in
    stamp order as they are added."""

    def __init__(self, static: bool = False) -> None:
        self.static = static
        self._stamps: list[float] = []
        self._mats: list[Mat] = []

    def add(self, stamp: float, m: Mat) -> None:
        # After any samples of the same stamp: the first one stays the one used.
        i = bisect.bisect_right(self._stamps, float(stamp))
        self._stamps.insert(i, float(stamp))
        self._mats.insert(i, m)

    def __len__(self) -> int:
        return len(self._stamps)

    @property
    def last_stamp(self) -> float | None:
        return self._stamps[-1] if self._stamps else None

    def prune(self, before: float) -> None:
        """Forget samples stamped before ``before``, keeping the last one before it (the
        one an interpolation just after ``before`` still needs)."""
        i = bisect.bisect_left(self._stamps, before) - 1
        if i > 0 and not self.static:
            del self._stamps[:i]
            del self._mats[:i]

    def at(self, t: float, max_dt: float, interpolate: bool = True) -> Mat | None:
        """The pose at ``t``: a sample stamped ``t`` as it is; between two samples, with
        ``interpolate``, blended from them; otherwise the nearest sample when it is
        within ``max_dt`` (outside the samples' span, or without ``interpolate``: the
        TUM tools' association), else None."""
        if not self._stamps:
            return None
        if self.static:
            return self._mats[-1]
        stamps, mats = self._stamps, self._mats
        i = bisect.bisect_left(stamps, t)
        if i < len(stamps) and stamps[i] == t:
            return mats[i]
        before = i - 1 if i > 0 else None
        after = i if i < len(stamps) else None
        if interpolate and before is not None and after is not None:
            alpha = (t - stamps[before]) / (stamps[after] - stamps[before])
            return blend(mats[before], mats[after], float(alpha))
        near = min((j for j in (before, after) if j is not None),
                   key=lambda j: abs(stamps[j] - t))
        return mats[near] if abs(stamps[near] - t) <= max_dt else None

    def nearest_gap(self, t: float) -> float:
        """Seconds from ``t`` to the nearest sample (inf without samples)."""
        if self.static and self._stamps:
            return 0.0
        if not self._stamps:
            return float("inf")
        i = bisect.bisect_left(self._stamps, t)
        near = [abs(self._stamps[j] - t) for j in (i - 1, i) if 0 <= j < len(self._stamps)]
        return min(near)


class TfTree:
    """The transforms of ``/tf`` and ``/tf_static``: each child frame has one parent;
    a look-up chains them from a fixed frame to a target frame."""

    def __init__(self) -> None:
        self.parent: dict[str, str] = {}
        self.tracks: dict[str, PoseTrack] = {}  # child frame -> parent_T_child over time

    def add(self, parent: str, child: str, stamp: float, m: Mat, static: bool = False) -> None:
        parent, child = parent.lstrip("/"), child.lstrip("/")  # ROS 1 allowed "/map"
        known = self.parent.get(child)
        if known is not None and known != parent:
            raise RosDataError(f"/tf: frame {child!r} has two parents, {known!r} and "
                               f"{parent!r} (a tf tree gives each frame one parent)")
        self.parent[child] = parent
        track = self.tracks.setdefault(child, PoseTrack(static))
        track.static = track.static or static
        track.add(stamp, m)

    def frames(self) -> set[str]:
        return set(self.parent) | set(self.parent.values())

    def _up(self, frame: str) -> list[str]:
        """``frame`` and its ancestors up to the root."""
        chain, seen = [frame], {frame}
        while chain[-1] in self.parent:
            nxt = self.parent[chain[-1]]
            if nxt in seen:
                raise RosDataError(f"/tf: the frames {sorted(seen)} form a loop")
            chain.append(nxt)
            seen.add(nxt)
        return chain

    def connected(self, fixed: str, target: str) -> bool:
        known = self.frames()
        return fixed in known and target in known and \
            bool(set(self._up(fixed)) & set(self._up(target)))

    def check_connected(self, fixed: str, target: str, what: str = "camera") -> None:
        """A RosDataError saying what is missing unless a chain joins the frames."""
        known = self.frames()
        for name, kind in ((fixed, "fixed"), (target, what)):
            if name not in known:
                raise RosDataError(
                    f"/tf has no frame {name!r} (the {kind} frame); it has: "
                    f"{', '.join(sorted(known)) or 'no transforms at all'}")
        if not set(self._up(fixed)) & set(self._up(target)):
            raise RosDataError(f"/tf: no chain of transforms joins {fixed!r} and {target!r}")

    def _links(self, fixed: str, target: str) -> tuple[list[str], list[str]]:
        """The child frames from ``target`` and from ``fixed`` up to their common
        ancestor: the links a look-up chains."""
        up_t, up_f = self._up(target), self._up(fixed)
        common = next(f for f in up_t if f in set(up_f))
        return up_t[: up_t.index(common)], up_f[: up_f.index(common)]

    def lookup(self, fixed: str, target: str, t: float, max_dt: float) -> Mat | None:
        """``fixed_T_target`` at ``t`` (each link as :meth:`PoseTrack.at` gives it), or
        None when a link has no pose there."""
        from_target, from_fixed = self._links(fixed, target)

        def to_common(chain: list[str]) -> Mat | None:
            m = np.eye(4)
            for child in chain:
                link = self.tracks[child].at(t, max_dt)
                if link is None:
                    return None
                m = link @ m
            return m

        a, b = to_common(from_target), to_common(from_fixed)
        if a is None or b is None:
            return None
        return invert(b) @ a

    def latest_time(self, fixed: str, target: str) -> float | None:
        """The latest time every moving link between the frames has reached (tf2's
        "time 0" look-up); None while one has no sample. Only static links: +inf."""
        from_target, from_fixed = self._links(fixed, target)
        last = [self.tracks[c].last_stamp for c in (*from_target, *from_fixed)
                if not self.tracks[c].static]
        if any(s is None for s in last):
            return None
        return min((s for s in last if s is not None), default=math.inf)

    def covers(self, fixed: str, target: str, t: float) -> bool:
        """Whether every moving link has a sample at or after ``t`` (a look-up at ``t``
        then interpolates instead of extrapolating)."""
        latest = self.latest_time(fixed, target)
        return latest is not None and latest >= t

    def prune(self, before: float) -> None:
        """Forget what no look-up at or after ``before`` needs (a live buffer's cache)."""
        for track in self.tracks.values():
            track.prune(before)

    def gap(self, fixed: str, target: str, t: float) -> float:
        """The largest of the links' nearest-sample gaps at ``t`` (for error messages)."""
        from_target, from_fixed = self._links(fixed, target)
        return max((self.tracks[c].nearest_gap(t) for c in (*from_target, *from_fixed)),
                   default=0.0)
