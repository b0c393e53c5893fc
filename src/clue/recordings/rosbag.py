"""ROS 1 (``.bag``) and ROS 2 (a folder with ``metadata.yaml``) bags, read and written
with ``rosbags`` (pure Python, no ROS install; the ``recordings`` extra).

Reading takes a colour topic (``sensor_msgs/Image``, or ``CompressedImage``: JPEG/PNG),
a depth topic registered to it (``16UC1`` millimetres or ``32FC1`` metres, at the colour
image's size; or ``compressedDepth`` PNG), a ``sensor_msgs/CameraInfo`` topic for the
intrinsics (the images are taken as rectified) and the camera's poses from either

* ``/tf`` and ``/tf_static``: the chain from ``fixed_frame`` to the camera's optical
  frame (``camera_frame``, default the colour images' ``header.frame_id``), each link
  looked up at the image's stamp as tf2 does (:mod:`clue.ros.tf`: interpolated between
  the samples around it, however far apart; the nearest sample within ``max_dt`` only
  before the first or after the last); or
* an odometry topic (``nav_msgs/Odometry``): the pose of its ``child_frame_id`` in its
  ``header.frame_id`` (the map frame then), looked up alike, times the child ->
  camera transform from ``/tf``/``/tf_static`` (none needed when the child frame is
  the camera's optical frame).

Images are matched by header stamp: each colour image takes the depth image nearest in
time within ``max_dt``; frames without a depth image or a pose are skipped and counted
(:class:`~clue.recordings.common.ReadStats` says how many and why). A bag written by
``clue world record`` also carries the simulator's instance masks (``/clue/instance``,
``mono16``, id + 1) for the simulated encoder.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.files import file_kind
from clue.recordings import DEFAULT_MAX_DT, RecordingError
from clue.recordings.common import ReadStats, intrinsics_from
from clue.ros import RosDataError
from clue.ros.images import compressed_depth_png, compressed_png, depth_m, pixels, rgb
from clue.ros.tf import Mat, PoseTrack, TfTree, invert, pose_matrix, pose_parts
from clue.types import Frame, Intrinsics

COLOR_TOPIC = "/camera/color/image_raw"
DEPTH_TOPICS = ("/camera/aligned_depth_to_color/image_raw", "/camera/depth/image_raw")
INFO_TOPIC = "/camera/color/camera_info"
COMPRESSED_COLOR_TOPIC = COLOR_TOPIC + "/compressed"
COMPRESSED_DEPTH_TOPIC = DEPTH_TOPICS[1] + "/compressedDepth"
INSTANCE_TOPIC = "/clue/instance"
ODOM_TOPIC = "/odom"
FIXED_FRAME = "map"
BASE_FRAME = "base_link"
CAMERA_FRAME = "camera_color_optical_frame"

_IMAGE = "sensor_msgs/msg/Image"
_COMPRESSED = "sensor_msgs/msg/CompressedImage"
_IMAGES = (_IMAGE, _COMPRESSED)
_INFO = "sensor_msgs/msg/CameraInfo"
_TF = "tf2_msgs/msg/TFMessage"
_ODOM = "nav_msgs/msg/Odometry"


def _rosbags() -> Any:
    try:
        import rosbags.highlevel
    except ImportError:
        raise RecordingError("reading or writing bags needs the 'rosbags' package: pip install "
                             "'clue[recordings]'") from None
    return rosbags


def _stamp(header: Any) -> float:
    return float(header.stamp.sec) + 1e-9 * float(header.stamp.nanosec)


def _field(msg: Any, name: str) -> Any:
    """ROS 2 spells CameraInfo's matrices k, d; ROS 1 K, D."""
    return getattr(msg, name, None) if hasattr(msg, name) else getattr(msg, name.upper())


def _transform(tr: Any) -> Mat:
    t, q = tr.translation, tr.rotation
    return pose_matrix([t.x, t.y, t.z], [q.x, q.y, q.z, q.w])


def _checked(topic: str, make: Callable[..., Mat], *args: Any) -> Mat:
    """A pose made of a message, or a RecordingError naming the topic (a zero or NaN
    quaternion, a translation 10^12 m away)."""
    try:
        return make(*args)
    except ValueError as e:
        raise RecordingError(f"{topic}: {e}") from None


class BagRecording:
    """A ROS 1 or ROS 2 bag, checked on opening (topics, types, intrinsics, poses);
    :meth:`frames` reads its images."""

    def __init__(self, path: Path, color_topic: str = COLOR_TOPIC,
                 depth_topic: str | None = None, info_topic: str = INFO_TOPIC,
                 fixed_frame: str = FIXED_FRAME, camera_frame: str | None = None,
                 odom_topic: str | None = None, instance_topic: str = INSTANCE_TOPIC,
                 max_dt: float = DEFAULT_MAX_DT) -> None:
        rb = _rosbags()
        from rosbags.typesys import Stores, get_typestore

        self.path = path = Path(path)
        if not path.exists():
            raise RecordingError(f"{path}: no such bag (a ROS 1 .bag file or a ROS 2 bag "
                                 "folder with metadata.yaml)")
        # A FIFO or a device (/dev/zero) would be read for ever.
        kind = file_kind(path.stat().st_mode)
        if kind not in ("a file", "a folder"):
            raise RecordingError(f"{path}: is {kind}, not a bag (a ROS 1 .bag file or a ROS "
                                 "2 bag folder)")
        if kind == "a folder" and not (path / "metadata.yaml").is_file():
            raise RecordingError(f"{path}: a folder without metadata.yaml, so no ROS 2 bag "
                                 "(ros2 bag reindex rebuilds it from the .db3/.mcap files)")
        self.max_dt = max_dt
        self.stats = ReadStats()
        self.notes: list[str] = []
        try:
            # Used for ROS 2 bags that carry no message definitions (ROS 1 bags always do).
            self._reader = rb.highlevel.AnyReader(
                [path], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
            self._reader.open()
        except Exception as e:  # rosbags raises its own and OS/format errors alike
            raise RecordingError(f"{path}: cannot open the bag ({type(e).__name__}: "
                                 f"{' '.join(str(e).split())[:300]})") from None
        self.topics = {c.topic: c.msgtype for c in self._reader.connections}
        self.color_topic = self._topic(color_topic, _IMAGES, "--color-topic")
        if depth_topic is None:
            found = [t for t in DEPTH_TOPICS if t in self.topics]
            if not found:
                raise RecordingError(f"{path}: no depth topic (tried {', '.join(DEPTH_TOPICS)}; "
                                     f"pass --depth-topic); the bag has: {self._listing()}")
            depth_topic = found[0]
        self.depth_topic = self._topic(depth_topic, _IMAGES, "--depth-topic")
        self.info_topic = self._topic(info_topic, _INFO, "--info-topic")
        self.instance_topic = instance_topic if self.topics.get(instance_topic) == _IMAGE \
            else None
        self.odom_topic = None if odom_topic is None else self._topic(odom_topic, _ODOM,
                                                                      "--odom")
        self.fixed_frame = fixed_frame.lstrip("/")
        try:
            self._scan(camera_frame)
        except RosDataError as e:  # a tf tree with a loop or two parents, a missing frame
            raise RecordingError(f"{self.path}: {e}") from None

    # ------------------------------------------------------------------ opening
    def describe(self) -> str:
        return f"bag {self.path}"

    def _listing(self) -> str:
        return ", ".join(f"{t} ({m})" for t, m in sorted(self.topics.items())) or "no topics"

    def _topic(self, topic: str, msgtype: str | tuple[str, ...], option: str) -> str:
        if topic not in self.topics:
            raise RecordingError(f"{self.path}: no topic {topic!r} ({option}); the bag has: "
                                 f"{self._listing()}")
        types = (msgtype,) if isinstance(msgtype, str) else msgtype
        if self.topics[topic] not in types:
            raise RecordingError(f"{self.path}: topic {topic!r} ({option}) holds "
                                 f"{self.topics[topic]}, not {' or '.join(types)}")
        return topic

    def _messages(self, topics: list[str]) -> Iterator[tuple[str, Any]]:
        conns = [c for c in self._reader.connections if c.topic in topics]
        try:
            for conn, _, raw in self._reader.messages(connections=conns):
                yield conn.topic, self._reader.deserialize(raw, conn.msgtype)
        except RecordingError:
            raise
        except RosDataError as e:  # an image that does not decode, a tf tree that is wrong
            raise RecordingError(f"{self.path}: {e}") from None
        except Exception as e:  # a truncated or corrupt bag, a message that does not decode
            raise RecordingError(f"{self.path}: cannot read its messages ({type(e).__name__}: "
                                 f"{' '.join(str(e).split())[:300]})") from None

    def _scan(self, camera_frame: str | None) -> None:
        """First pass: transforms, odometry, intrinsics and every image's stamp."""
        self.tf = TfTree()
        self.odom = PoseTrack()
        self.odom_frames: tuple[str, str] | None = None
        stamps: dict[str, list[float]] = {self.color_topic: [], self.depth_topic: []}
        if self.instance_topic:
            stamps[self.instance_topic] = []
        tf_topics = [t for t in ("/tf", "/tf_static") if self.topics.get(t) == _TF]
        info: Any = None
        frame_id = ""
        wanted = [*stamps, self.info_topic, *tf_topics,
                  *([self.odom_topic] if self.odom_topic else [])]
        for topic, msg in self._messages(wanted):
            if topic in stamps:
                stamps[topic].append(_stamp(msg.header))
                if topic == self.color_topic and not frame_id:
                    frame_id = str(msg.header.frame_id).lstrip("/")
            elif topic == self.info_topic:
                info = info or msg
            elif topic in tf_topics:
                for tr in msg.transforms:
                    self.tf.add(tr.header.frame_id, tr.child_frame_id, _stamp(tr.header),
                                _checked(topic, _transform, tr.transform),
                                static=topic == "/tf_static")
            else:
                p = msg.pose.pose
                self.odom.add(_stamp(msg.header), _checked(topic, pose_matrix,
                    [p.position.x, p.position.y, p.position.z],
                    [p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w]))
                self.odom_frames = (str(msg.header.frame_id).lstrip("/"),
                                    str(msg.child_frame_id).lstrip("/"))
        self._stamps = {t: np.asarray(s) for t, s in stamps.items()}
        if not len(self._stamps[self.color_topic]):
            raise RecordingError(f"{self.path}: topic {self.color_topic!r} has no messages")
        if not len(self._stamps[self.depth_topic]):
            raise RecordingError(f"{self.path}: topic {self.depth_topic!r} has no messages")
        if info is None:
            raise RecordingError(f"{self.path}: topic {self.info_topic!r} has no messages")
        self.intrinsics = self._intrinsics(info)
        self.camera_frame = (camera_frame or frame_id).lstrip("/")
        if not self.camera_frame:
            raise RecordingError(f"{self.path}: the images on {self.color_topic!r} name no "
                                 "header.frame_id; pass --camera-frame (the optical frame)")
        if self.odom_topic is not None:
            if self.odom_frames is None:
                raise RecordingError(f"{self.path}: topic {self.odom_topic!r} has no messages")
            child = self.odom_frames[1]
            if child != self.camera_frame:
                self.tf.check_connected(child, self.camera_frame)
        else:
            if not tf_topics:
                raise RecordingError(f"{self.path}: no /tf or /tf_static topic for the camera "
                                     f"poses (pass --odom TOPIC for an odometry topic); the "
                                     f"bag has: {self._listing()}")
            self.tf.check_connected(self.fixed_frame, self.camera_frame)

    def _intrinsics(self, info: Any) -> Intrinsics:
        k = np.asarray(_field(info, "k"), np.float64).ravel()
        where = f"{self.path}: {self.info_topic}"
        if len(k) != 9:
            raise RecordingError(f"{where}: K has {len(k)} values, not 9")
        d = np.asarray(_field(info, "d"), np.float64).ravel()
        if d.size and np.abs(d).max() > 1e-9:
            self.notes.append(f"{self.info_topic} has distortion coefficients; the images are "
                              "used as they are (take the rectified topic, image_rect)")
        return intrinsics_from([k[0], k[4], k[2], k[5]], int(info.width), int(info.height),
                               where)

    # ------------------------------------------------------------------ frames
    def _pose(self, t: float) -> Mat | None:
        if self.odom_topic is None:
            return self.tf.lookup(self.fixed_frame, self.camera_frame, t, self.max_dt)
        base = self.odom.at(t, self.max_dt)
        assert self.odom_frames is not None
        child = self.odom_frames[1]
        if base is None:
            return None
        if child == self.camera_frame:
            return base
        ext = self.tf.lookup(child, self.camera_frame, t, self.max_dt)
        return None if ext is None else base @ ext

    def _gap(self, t: float) -> float:
        if self.odom_topic is None:
            return self.tf.gap(self.fixed_frame, self.camera_frame, t)
        return self.odom.nearest_gap(t)

    @staticmethod
    def _match(src: NDArray[np.float64], dst: NDArray[np.float64], max_dt: float
               ) -> NDArray[np.intp]:
        """For each ``src`` stamp the index of the nearest ``dst`` stamp, -1 if farther
        than ``max_dt``."""
        if not len(dst):
            return np.full(len(src), -1, np.intp)
        order = np.argsort(dst, kind="stable")
        s = dst[order]
        i = np.clip(np.searchsorted(s, src), 1, max(len(s) - 1, 1))
        lo = np.clip(i - 1, 0, len(s) - 1)
        hi = np.clip(i, 0, len(s) - 1)
        pick = np.where(np.abs(s[lo] - src) <= np.abs(s[hi] - src), lo, hi)
        out = order[pick]
        out[np.abs(dst[out] - src) > max_dt] = -1
        return out

    def frames(self) -> Iterator[Frame]:
        """Second pass: frames in the order their last part arrives (colour order for
        a bag with one stamp per frame); skipped frames are counted in :attr:`stats`."""
        try:
            yield from self._frames()
        except RosDataError as e:  # an image that does not decode
            raise RecordingError(f"{self.path}: {e}") from None

    def _frames(self) -> Iterator[Frame]:
        color_t = self._stamps[self.color_topic]
        depth_of = self._match(color_t, self._stamps[self.depth_topic], self.max_dt)
        inst_of = (self._match(color_t, self._stamps[self.instance_topic], self.max_dt)
                   if self.instance_topic else np.full(len(color_t), -1))
        poses: dict[int, Mat] = {}
        for i, t in enumerate(color_t):
            self.stats.images += 1
            if depth_of[i] < 0:
                self.stats.no_depth += 1
                continue
            pose = self._pose(float(t))
            if pose is None:
                self.stats.no_pose += 1
                self.stats.nearest_pose_gap.append(self._gap(float(t)))
                continue
            poses[i] = pose
        need: dict[str, dict[int, list[int]]] = {self.depth_topic: {}}
        for i in poses:
            need[self.depth_topic].setdefault(int(depth_of[i]), []).append(i)
        if self.instance_topic:
            need[self.instance_topic] = {}
            for i in poses:
                if inst_of[i] >= 0:
                    need[self.instance_topic].setdefault(int(inst_of[i]), []).append(i)
        parts: dict[int, dict[str, Any]] = {i: {} for i in poses}
        count = dict.fromkeys(need, 0) | {self.color_topic: 0}
        k = self.intrinsics
        for topic, msg in self._messages([self.color_topic, *need]):
            n = count[topic]
            count[topic] += 1
            users = [n] if topic == self.color_topic and n in parts else \
                need.get(topic, {}).get(n, [])
            if not users:
                continue
            if topic == self.color_topic:
                img: Any = rgb(msg, topic)
                if img.shape[:2] != (k.height, k.width):
                    raise RecordingError(f"{self.path}: {topic} images are {img.shape[1]}x"
                                         f"{img.shape[0]} px, {self.info_topic} says "
                                         f"{k.width}x{k.height}")
            elif topic == self.depth_topic:
                img = depth_m(msg, topic)
                if img.shape != (k.height, k.width):
                    raise RecordingError(
                        f"{self.path}: {topic} images are {img.shape[1]}x{img.shape[0]} px, "
                        f"the colour images ({self.color_topic}) {k.width}x{k.height}: depth "
                        "must be registered to the colour camera (an aligned_depth topic)")
            else:
                img = pixels(msg, topic)
            for i in users:
                parts[i][topic] = img
                got = parts[i]
                if self.color_topic in got and self.depth_topic in got and (
                        inst_of[i] < 0 or self.instance_topic in got):
                    inst = got.get(self.instance_topic) if self.instance_topic else None
                    self.stats.frames += 1
                    yield Frame(rgb=got[self.color_topic], depth=got[self.depth_topic],
                                intrinsics=k, cam_to_world=poses[i], timestamp=float(color_t[i]),
                                instance=None if inst is None or inst.shape != (k.height, k.width)
                                else inst.astype(np.int32) - 1)
                    del parts[i]

    def close(self) -> None:
        self._reader.close()


# --------------------------------------------------------------------------- writing


class BagWriter:
    """Writes frames as a ROS 1 or ROS 2 bag: colour (rgb8), depth (32FC1, metres,
    exact), camera info, instance masks (when the frames carry them), ``/tf``
    (``map -> base_link -> camera_color_optical_frame``) and ``/odom`` (``base_link``
    in ``map``). The base is the camera's ground point facing its heading, so the
    camera's mount (height, tilt) is the ``base_link -> camera`` transform.
    ``compressed`` writes the images as image_transport's ``compressed`` (PNG colour)
    and ``compressedDepth`` (quantised inverse depth) topics instead."""

    def __init__(self, path: Path, ros: int, compressed: bool = False) -> None:
        rb = _rosbags()
        from rosbags.typesys import Stores, get_types_from_msg, get_typestore

        self.ros = ros
        self.compressed = compressed
        if ros == 1:
            self.ts = get_typestore(Stores.ROS1_NOETIC)
            # rosbags' Noetic store lacks tf2_msgs; its definition is one line.
            self.ts.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms",
                                                _TF))
            self._w: Any = rb.rosbag1.Writer(path)
        else:
            self.ts = get_typestore(Stores.ROS2_HUMBLE)
            self._w = rb.rosbag2.Writer(path, version=9)
        self._w.open()
        images = ((COMPRESSED_COLOR_TOPIC, _COMPRESSED), (COMPRESSED_DEPTH_TOPIC, _COMPRESSED)) \
            if compressed else ((COLOR_TOPIC, _IMAGE), (DEPTH_TOPICS[1], _IMAGE))
        self._conns = {topic: self._w.add_connection(topic, msgtype, typestore=self.ts)
                       for topic, msgtype in (*images, (INFO_TOPIC, _INFO),
                                              (INSTANCE_TOPIC, _IMAGE), ("/tf", _TF),
                                              (ODOM_TOPIC, _ODOM))}
        self.frames = 0

    def _t(self, name: str) -> Any:
        return self.ts.types[name]

    def _header(self, stamp: float, frame_id: str) -> Any:
        ns = round(stamp * 1e9)
        time = self._t("builtin_interfaces/msg/Time")(sec=ns // 10**9, nanosec=ns % 10**9)
        extra = {"seq": self.frames} if self.ros == 1 else {}
        return self._t("std_msgs/msg/Header")(stamp=time, frame_id=frame_id, **extra)

    def _image(self, stamp: float, arr: NDArray[Any], enc: str) -> Any:
        h, w = arr.shape[:2]
        data = np.ascontiguousarray(arr).view(np.uint8).ravel()
        return self._t(_IMAGE)(header=self._header(stamp, CAMERA_FRAME), height=h, width=w,
                               encoding=enc, is_bigendian=0, step=len(data) // h, data=data)

    def _tf(self, stamp: float, parent: str, child: str, m: Mat) -> Any:
        (x, y, z), (qx, qy, qz, qw) = pose_parts(m)
        tr = self._t("geometry_msgs/msg/Transform")(
            translation=self._t("geometry_msgs/msg/Vector3")(x=x, y=y, z=z),
            rotation=self._t("geometry_msgs/msg/Quaternion")(x=qx, y=qy, z=qz, w=qw))
        return self._t("geometry_msgs/msg/TransformStamped")(
            header=self._header(stamp, parent), child_frame_id=child, transform=tr)

    def _odom(self, stamp: float, m: Mat) -> Any:
        (x, y, z), (qx, qy, qz, qw) = pose_parts(m)
        pose = self._t("geometry_msgs/msg/Pose")(
            position=self._t("geometry_msgs/msg/Point")(x=x, y=y, z=z),
            orientation=self._t("geometry_msgs/msg/Quaternion")(x=qx, y=qy, z=qz, w=qw))
        zero = self._t("geometry_msgs/msg/Vector3")(x=0.0, y=0.0, z=0.0)
        twist = self._t("geometry_msgs/msg/Twist")(linear=zero, angular=zero)
        cov = np.zeros(36, np.float64)
        return self._t(_ODOM)(
            header=self._header(stamp, FIXED_FRAME), child_frame_id=BASE_FRAME,
            pose=self._t("geometry_msgs/msg/PoseWithCovariance")(pose=pose, covariance=cov),
            twist=self._t("geometry_msgs/msg/TwistWithCovariance")(twist=twist, covariance=cov))

    def _info(self, stamp: float, k: Intrinsics) -> Any:
        kk = np.array([k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1], np.float64)
        p = np.array([k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0], np.float64)
        roi = self._t("sensor_msgs/msg/RegionOfInterest")(x_offset=0, y_offset=0, height=0,
                                                          width=0, do_rectify=False)
        mats = {"d": np.zeros(5), "k": kk, "r": np.eye(3).ravel(), "p": p}
        if self.ros == 1:
            mats = {n.upper(): v for n, v in mats.items()}
        return self._t(_INFO)(header=self._header(stamp, CAMERA_FRAME), height=k.height,
                              width=k.width, distortion_model="plumb_bob", binning_x=0,
                              binning_y=0, roi=roi, **mats)

    def _put(self, topic: str, stamp: float, msg: Any) -> None:
        conn = self._conns[topic]
        data = (self.ts.serialize_ros1(msg, conn.msgtype) if self.ros == 1
                else self.ts.serialize_cdr(msg, conn.msgtype))
        self._w.write(conn, round(stamp * 1e9), data)

    def _compressed(self, stamp: float, fmt: str, data: bytes) -> Any:
        return self._t(_COMPRESSED)(header=self._header(stamp, CAMERA_FRAME), format=fmt,
                                    data=np.frombuffer(data, np.uint8))

    def write_transform(self, stamp: float, parent: str, child: str, m: Mat) -> None:
        """One ``/tf`` message of one transform (``parent_T_child``) at ``stamp`` s."""
        self._put("/tf", stamp, self._t(_TF)(transforms=[self._tf(stamp, parent, child, m)]))

    def write(self, frame: Frame, stamp: float, with_pose: bool = True) -> None:
        """One frame at ``stamp`` s; ``with_pose=False`` leaves out its /tf and /odom
        messages (a frame the pose source missed, as on a real robot)."""
        cam = frame.cam_to_world
        fwd = cam[:3, 2]
        yaw = float(np.arctan2(fwd[1], fwd[0]))
        base = np.eye(4)
        c, s = np.cos(yaw), np.sin(yaw)
        base[:3, :3] = [[c, -s, 0], [s, c, 0], [0, 0, 1]]
        base[:2, 3] = cam[:2, 3]
        if with_pose:
            self._put("/tf", stamp, self._t(_TF)(transforms=[
                self._tf(stamp, FIXED_FRAME, BASE_FRAME, base),
                self._tf(stamp, BASE_FRAME, CAMERA_FRAME, invert(base) @ cam)]))
            self._put(ODOM_TOPIC, stamp, self._odom(stamp, base))
        self._put(INFO_TOPIC, stamp, self._info(stamp, frame.intrinsics))
        if self.compressed:  # as image_transport's compressed and compressedDepth write them
            self._put(COMPRESSED_COLOR_TOPIC, stamp, self._compressed(
                stamp, "rgb8; png compressed rgb8", compressed_png(frame.rgb)))
            self._put(COMPRESSED_DEPTH_TOPIC, stamp, self._compressed(
                stamp, "32FC1; compressedDepth png", compressed_depth_png(frame.depth)))
        else:
            self._put(COLOR_TOPIC, stamp, self._image(stamp, frame.rgb, "rgb8"))
            self._put(DEPTH_TOPICS[1], stamp,
                      self._image(stamp, frame.depth.astype(np.float32), "32FC1"))
        if frame.instance is not None:
            ids = (frame.instance.astype(np.int64) + 1).astype(np.uint16)
            self._put(INSTANCE_TOPIC, stamp, self._image(stamp, ids, "mono16"))
        self.frames += 1

    def close(self) -> None:
        self._w.close()
