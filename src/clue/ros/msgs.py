"""The JSON shapes of the ROS 2 messages CLUE exchanges over rosbridge, built and read.

rosbridge carries a message as JSON: its fields by name, ``uint8[]`` as base64 text,
times as ``{"sec", "nanosec"}`` (ROS 1: ``{"secs", "nsecs"}``, read too). Times here
are integer nanoseconds where they are built, so that a stamp survives the trip exactly.
"""

from __future__ import annotations

import base64
import json
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.ros import RosDataError
from clue.ros.images import field
from clue.ros.tf import Mat, pose_matrix, pose_parts
from clue.types import Intrinsics

Msg = dict[str, Any]

IMAGE = "sensor_msgs/msg/Image"
COMPRESSED_IMAGE = "sensor_msgs/msg/CompressedImage"
CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
TF = "tf2_msgs/msg/TFMessage"
CLOCK = "rosgraph_msgs/msg/Clock"
NAVIGATE = "nav2_msgs/action/NavigateToPose"
COMPUTE_PATH = "nav2_msgs/action/ComputePathToPose"
SPIN = "nav2_msgs/action/Spin"


def ns_of(seconds: float) -> int:
    return round(seconds * 1e9)


def time_msg(ns: int) -> Msg:
    return {"sec": ns // 10**9, "nanosec": ns % 10**9}


def seconds(t: Any) -> float:
    """A ``builtin_interfaces/Time`` or ``Duration`` (ROS 2) or ROS 1 time, in seconds."""
    if not isinstance(t, dict):
        raise RosDataError(f"not a time: {t!r}")
    sec = t.get("sec", t.get("secs"))
    nsec = t.get("nanosec", t.get("nsecs", 0))
    if not isinstance(sec, int | float) or not isinstance(nsec, int | float):
        raise RosDataError(f"not a time: {t!r}")
    return float(sec) + 1e-9 * float(nsec)


def header(ns: int, frame_id: str) -> Msg:
    return {"stamp": time_msg(ns), "frame_id": frame_id}


def stamp_of(msg: Any) -> float:
    return seconds(field(field(msg, "header"), "stamp"))


def image_msg(arr: NDArray[Any], encoding: str, ns: int, frame_id: str) -> Msg:
    """A raw ``sensor_msgs/Image`` (little-endian) of ``arr``."""
    return dict(json.loads(image_json(arr, encoding, ns, frame_id)))


def image_json(arr: NDArray[Any], encoding: str, ns: int, frame_id: str) -> str:
    """:func:`image_msg` as JSON text, written directly: base64 needs no escaping, so the
    encoder need not scan the image's hundreds of kilobytes again (a served camera sends
    a few of these per frame)."""
    h, w = arr.shape[:2]
    data = np.ascontiguousarray(arr).reshape(-1).view(np.uint8)
    head = json.dumps({"header": header(ns, frame_id), "height": h, "width": w,
                       "encoding": encoding, "is_bigendian": 0, "step": data.size // h})
    return f'{head[:-1]}, "data": "{base64.b64encode(data.data).decode("ascii")}"}}'


def camera_info_msg(k: Intrinsics, ns: int, frame_id: str) -> Msg:
    """Rectified pinhole intrinsics (no distortion) as ``sensor_msgs/CameraInfo``."""
    return {"header": header(ns, frame_id), "height": k.height, "width": k.width,
            "distortion_model": "plumb_bob", "d": [0.0] * 5,
            "k": [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
            "r": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            "p": [k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0],
            "binning_x": 0, "binning_y": 0,
            "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0,
                    "do_rectify": False}}


def intrinsics_of(msg: Any, where: str) -> Intrinsics:
    """The pinhole intrinsics of a ``sensor_msgs/CameraInfo`` (ROS 2 ``k``, ROS 1 ``K``)."""
    k = msg.get("k", msg.get("K")) if isinstance(msg, dict) else None
    try:
        kk = [float(v) for v in k] if k is not None else []
        w, h = int(field(msg, "width")), int(field(msg, "height"))
    except (TypeError, ValueError, RosDataError):
        raise RosDataError(f"{where}: not a sensor_msgs/CameraInfo") from None
    if len(kk) != 9 or not all(math.isfinite(v) for v in kk) or kk[0] <= 0 or kk[4] <= 0 \
            or w <= 0 or h <= 0:
        raise RosDataError(f"{where}: camera info with K {kk} for {w}x{h} px: not a camera")
    return Intrinsics(fx=kk[0], fy=kk[4], cx=kk[2], cy=kk[5], width=w, height=h)


def pose_msg(m: Mat) -> Msg:
    """A ``geometry_msgs/Pose`` of a rigid transform."""
    (x, y, z), (qx, qy, qz, qw) = pose_parts(m)
    return {"position": {"x": x, "y": y, "z": z},
            "orientation": {"x": qx, "y": qy, "z": qz, "w": qw}}


def matrix_of_pose(p: Any) -> Mat:
    """A ``geometry_msgs/Pose`` as a rigid transform."""
    try:
        pos, q = p["position"], p["orientation"]
        return pose_matrix([float(pos["x"]), float(pos["y"]), float(pos["z"])],
                           [float(q["x"]), float(q["y"]), float(q["z"]), float(q["w"])])
    except (KeyError, TypeError, ValueError) as e:
        raise RosDataError(f"not a geometry_msgs/Pose: {str(p)[:120]} ({e})") from None


def transform_msg(parent: str, child: str, ns: int, m: Mat) -> Msg:
    """A ``geometry_msgs/TransformStamped``: ``parent_T_child``."""
    (x, y, z), (qx, qy, qz, qw) = pose_parts(m)
    return {"header": header(ns, parent), "child_frame_id": child,
            "transform": {"translation": {"x": x, "y": y, "z": z},
                          "rotation": {"x": qx, "y": qy, "z": qz, "w": qw}}}


def transforms_of(msg: Any) -> list[tuple[str, str, float, Mat]]:
    """The (parent, child, stamp, parent_T_child) of each transform of a TFMessage."""
    out = []
    try:
        for tr in msg["transforms"]:
            t, q = tr["transform"]["translation"], tr["transform"]["rotation"]
            m = pose_matrix([float(t["x"]), float(t["y"]), float(t["z"])],
                            [float(q["x"]), float(q["y"]), float(q["z"]), float(q["w"])])
            out.append((str(tr["header"]["frame_id"]), str(tr["child_frame_id"]),
                        seconds(tr["header"]["stamp"]), m))
    except (KeyError, TypeError, ValueError) as e:
        raise RosDataError(f"/tf: not a tf2_msgs/TFMessage ({type(e).__name__}: {e})") from None
    return out


def pose_stamped(m: Mat, ns: int, frame_id: str) -> Msg:
    return {"header": header(ns, frame_id), "pose": pose_msg(m)}
