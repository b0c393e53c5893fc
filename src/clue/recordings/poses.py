"""Poses over time: quaternion <-> matrix, a timed track with tolerance look-up, and
the ``/tf`` tree (transforms chained from a fixed frame to the camera's)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from clue.recordings import RecordingError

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


def pose_parts(m: Mat) -> tuple[list[float], list[float]]:
    """Translation and unit quaternion (x, y, z, w) of a rigid transform."""
    q = Rotation.from_matrix(m[:3, :3]).as_quat()
    return [float(v) for v in m[:3, 3]], [float(v) for v in q]


def invert(m: Mat) -> Mat:
    out = np.eye(4)
    out[:3, :3] = m[:3, :3].T
    out[:3, 3] = -m[:3, :3].T @ m[:3, 3]
    return out


def _blend(a: Mat, b: Mat, alpha: float) -> Mat:
    """Linear in translation, slerp in rotation (what tf2 does between two samples)."""
    ra, rb = Rotation.from_matrix(a[:3, :3]), Rotation.from_matrix(b[:3, :3])
    out = np.eye(4)
    out[:3, :3] = (ra * Rotation.from_rotvec(alpha * (ra.inv() * rb).as_rotvec())).as_matrix()
    out[:3, 3] = (1 - alpha) * a[:3, 3] + alpha * b[:3, 3]
    return out


class PoseTrack:
    """Timed poses of one transform (static: one pose valid at every time)."""

    def __init__(self, static: bool = False) -> None:
        self.static = static
        self._stamps: list[float] = []
        self._mats: list[Mat] = []
        self._sorted: tuple[NDArray[np.float64], list[Mat]] | None = None

    def add(self, stamp: float, m: Mat) -> None:
        self._stamps.append(float(stamp))
        self._mats.append(m)
        self._sorted = None

    def __len__(self) -> int:
        return len(self._stamps)

    def _arrays(self) -> tuple[NDArray[np.float64], list[Mat]]:
        if self._sorted is None:
            order = np.argsort(np.asarray(self._stamps), kind="stable")
            self._sorted = (np.asarray(self._stamps)[order], [self._mats[i] for i in order])
        return self._sorted

    def at(self, t: float, max_dt: float, interpolate: bool = True) -> Mat | None:
        """The pose at ``t``: a sample stamped ``t`` as it is; else, with
        ``interpolate``, blended between the samples either side, or the nearest
        sample (TUM's association). None when the nearest sample is more than
        ``max_dt`` away (a static transform is valid at any time)."""
        if not self._stamps:
            return None
        if self.static:
            return self._mats[-1]
        stamps, mats = self._arrays()
        i = int(np.searchsorted(stamps, t))
        before = i - 1 if i > 0 else None
        after = i if i < len(stamps) else None
        if after is not None and stamps[after] == t:
            return mats[after]
        near = min((j for j in (before, after) if j is not None),
                   key=lambda j: abs(stamps[j] - t))
        if abs(stamps[near] - t) > max_dt:
            return None
        if not interpolate or before is None or after is None:
            return mats[near]
        alpha = (t - stamps[before]) / (stamps[after] - stamps[before])
        return _blend(mats[before], mats[after], float(alpha))

    def nearest_gap(self, t: float) -> float:
        """Seconds from ``t`` to the nearest sample (inf without samples)."""
        if self.static and self._stamps:
            return 0.0
        if not self._stamps:
            return float("inf")
        stamps, _ = self._arrays()
        return float(np.min(np.abs(stamps - t)))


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
            raise RecordingError(f"/tf: frame {child!r} has two parents, {known!r} and "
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
                raise RecordingError(f"/tf: the frames {sorted(seen)} form a loop")
            chain.append(nxt)
            seen.add(nxt)
        return chain

    def check_connected(self, fixed: str, target: str) -> None:
        """A RecordingError saying what is missing unless a chain joins the frames."""
        known = self.frames()
        for name, what in ((fixed, "fixed"), (target, "camera")):
            if name not in known:
                raise RecordingError(
                    f"/tf has no frame {name!r} (the {what} frame); it has: "
                    f"{', '.join(sorted(known)) or 'no transforms at all'}")
        if not set(self._up(fixed)) & set(self._up(target)):
            raise RecordingError(f"/tf: no chain of transforms joins {fixed!r} and {target!r}")

    def lookup(self, fixed: str, target: str, t: float, max_dt: float) -> Mat | None:
        """``fixed_T_target`` at ``t`` (each link interpolated), or None when a link
        has no sample within ``max_dt`` of ``t``."""
        up_t, up_f = self._up(target), self._up(fixed)
        common = next(f for f in up_t if f in set(up_f))

        def to_common(chain: list[str]) -> Mat | None:
            m = np.eye(4)
            for child in chain[: chain.index(common)]:
                link = self.tracks[child].at(t, max_dt)
                if link is None:
                    return None
                m = link @ m
            return m

        a, b = to_common(up_t), to_common(up_f)
        if a is None or b is None:
            return None
        return invert(b) @ a

    def gap(self, fixed: str, target: str, t: float) -> float:
        """The largest of the links' nearest-sample gaps at ``t`` (for error messages)."""
        up_t, up_f = self._up(target), self._up(fixed)
        common = next(f for f in up_t if f in set(up_f))
        links = up_t[: up_t.index(common)] + up_f[: up_f.index(common)]
        return max((self.tracks[c].nearest_gap(t) for c in links), default=0.0)
