"""A ROS robot driven over rosbridge: :class:`clue.robot.base.Robot` on ``roslibpy`` and
the rosbridge v2 protocol that ``rosbridge_server`` speaks in ROS 1 and ROS 2, so the
CLUE side needs no ROS install (the ``ros`` extra).

What it reads and sends (every name is a key of :class:`RosRobotConfig`, ``robot.*`` in
the config tree):

* Frames: a colour topic (``sensor_msgs/Image``; a name ending in ``/compressed`` is a
  ``CompressedImage``), a depth topic registered to it (``16UC1`` mm or ``32FC1`` m; a
  name ending in ``/compressedDepth`` is the compressed kind) and its ``CameraInfo``.
  Each colour image takes the depth image stamped nearest to it (within ``max_dt``) and
  the camera's pose from ``/tf`` (+ ``/tf_static``) at its stamp, ``fixed_frame`` ->
  the images' optical frame, interpolated as tf2 does (:mod:`clue.ros.tf`).
* The pose: ``fixed_frame`` -> ``base_frame`` at the latest time ``/tf`` has reached.
* ``goto``: a Nav2 ``NavigateToPose`` goal, with feedback (the poses it reports give
  the distance travelled), a timeout (``goal_timeout_s``) after which the goal is
  cancelled, and its result. The goal's heading is the one towards ``face`` when given;
  otherwise the heading of the last leg of the path Nav2's planner gives
  (``ComputePathToPose``, ``plan_action``), so that the robot ends facing the way it
  drove, as the simulated robot does. ``face`` is a ``NavigateToPose`` goal at the
  robot's own position (Nav2 turns in place) whose orientation also carries the pitch
  at which to look at the point (Nav2 ignores a goal's pitch; a served simulator
  tilts its camera); ``look_around`` a Nav2 ``Spin`` of a full turn.
* ``grasp``/``place``: an action or a service (by the type's name: ``.../action/...``
  or ``.../srv/...``) whose goal or request is ``target`` (``geometry_msgs/PointStamped``
  in ``fixed_frame``) and whose result or response holds ``success``, ``message``,
  ``distance_m`` and ``duration_s``; or, with ``operator``, a person at the terminal
  who does it and says whether it worked.
* Time: ``/clock`` where the robot publishes one (simulated time), else the wall clock.

Ordinary failures (a goal rejected, aborted or timed out and cancelled) are
:class:`~clue.types.Outcome` failures the policy reads; a robot that cannot be driven
(no connection, the connection lost, ``/tf`` or the camera silent, a goal that does
not stop when cancelled) raises :class:`~clue.robot.base.RobotError`. Nothing here
waits without a deadline.

The simulator's instance masks are read only when ``with_instances`` is asked for: a
served simulator publishes them (``instance_topic``) for the simulated encoder and VLM;
a real robot has none and needs a real encoder and VLM instead.
"""

from __future__ import annotations

import collections
import contextlib
import itertools
import logging
import math
import socket
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any
from urllib.parse import urlparse

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

from clue.robot.base import RobotError
from clue.ros import RosDataError
from clue.ros.images import depth_m, pixels, rgb
from clue.ros.msgs import (
    CAMERA_INFO,
    CLOCK,
    COMPRESSED_IMAGE,
    COMPUTE_PATH,
    IMAGE,
    NAVIGATE,
    SPIN,
    TF,
    intrinsics_of,
    matrix_of_pose,
    seconds,
    stamp_of,
    transforms_of,
)
from clue.ros.tf import Mat, TfTree, yaw_of
from clue.types import Frame, Intrinsics, Outcome, Pose2D

KINDS = ("sim", "rosbridge")
_MAX_PENDING = 64  # colour images waiting for their depth image, mask or pose
FULL_TURN = 2 * math.pi


@dataclass(frozen=True)
class RosRobotConfig:
    """Which robot an episode drives (``kind``: ``sim``, the simulator in this process,
    or ``rosbridge`` at ``url``) and, for rosbridge, the names and limits it uses."""

    kind: str = "sim"
    url: str | None = None  # rosbridge://HOST:PORT (ws:// and wss:// too)
    color_topic: str = "/camera/color/image_raw"
    depth_topic: str = "/camera/aligned_depth_to_color/image_raw"
    info_topic: str = "/camera/color/camera_info"
    instance_topic: str = "/clue/instance"  # a served simulator's, for simulated sensors
    fixed_frame: str = "map"
    base_frame: str = "base_link"
    camera_frame: str | None = None  # None: the colour images' header.frame_id
    navigate_action: str = "/navigate_to_pose"
    plan_action: str = "/compute_path_to_pose"  # "": head along the straight line
    spin_action: str = "/spin"
    grasp: str = "/clue/grasp"
    grasp_type: str = "clue_msgs/action/Grasp"
    place: str = "/clue/place"
    place_type: str = "clue_msgs/action/Place"
    operator: bool = False  # a person at the terminal grasps and places
    throttle_ms: int = 0  # rosbridge throttle_rate of the image topics (0: every image)
    max_dt: float = 0.02  # s: colour to depth, and /tf beyond its last sample
    connect_timeout_s: float = 10.0
    topic_timeout_s: float = 5.0  # for /tf, camera frames and service replies
    goal_timeout_s: float = 300.0  # for one navigation, spin, grasp or place
    cancel_timeout_s: float = 10.0

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"kind {self.kind!r}: one of {', '.join(KINDS)}")
        if self.kind == "rosbridge":
            if self.url is None:
                raise ValueError("url: a rosbridge robot needs its url, rosbridge://HOST:PORT")
            parse_url(self.url)
        # the timeouts, throttle_ms and max_dt are bounded where every key is
        # (clue.config.tree.BOUNDS), once
        for name in ("grasp_type", "place_type"):
            if _kind_of(getattr(self, name)) is None:
                raise ValueError(f"{name} {getattr(self, name)!r}: an action type "
                                 "(pkg/action/Name) or a service type (pkg/srv/Name)")


def parse_url(url: str) -> tuple[str, int, bool]:
    """``rosbridge://HOST:PORT``, ``ws://HOST:PORT`` or ``wss://HOST:PORT`` (default
    port 9090): host, port and whether the connection is secure."""
    u = urlparse(url)
    if u.scheme not in ("rosbridge", "ws", "wss") or not u.hostname:
        raise ValueError(f"url {url!r}: expected rosbridge://HOST:PORT (or ws://, wss://)")
    try:
        port = u.port or 9090
    except ValueError:
        raise ValueError(f"url {url!r}: the port is not a number from 1 to 65535") from None
    return u.hostname, port, u.scheme == "wss"


def _kind_of(type_name: str) -> str | None:
    parts = type_name.split("/")
    if len(parts) == 3 and parts[1] in ("action", "srv") and all(parts):
        return parts[1]
    return None


def _image_type(topic: str, compressed_suffix: str) -> str:
    """The image_transport convention: ``.../compressed`` (``.../compressedDepth``)
    topics carry ``CompressedImage``, the others raw ``Image``."""
    return COMPRESSED_IMAGE if topic.rstrip("/").endswith(compressed_suffix) else IMAGE


def look_quaternion(yaw: float, pitch: float = 0.0) -> dict[str, float]:
    """The orientation heading ``yaw`` and tilted ``pitch`` down (about the body's y)."""
    if pitch == 0.0:
        return {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)}
    x, y, z, w = Rotation.from_euler("ZY", [yaw, pitch]).as_quat()
    return {"x": float(x), "y": float(y), "z": float(z), "w": float(w)}


def _quiet_client_logs() -> None:
    """roslibpy and Twisted log through the standard logging module; without a handler
    their warnings reach stderr with tracebacks. CLUE reports what goes wrong itself."""
    for name in ("roslibpy", "twisted", "autobahn", "txaio"):
        lg = logging.getLogger(name)
        if not any(isinstance(h, logging.NullHandler) for h in lg.handlers):
            lg.addHandler(logging.NullHandler())
    with contextlib.suppress(ImportError):  # Twisted's own observer prints errors to stderr
        from twisted.python import log

        log.defaultObserver.stop()


def _tune_transport(ros: Any) -> None:
    """Read a frame's megabyte of JSON in a few large reads rather than sixteen 64 KB
    ones, and skip the WebSocket layer's UTF-8 check of it (the JSON decoder that reads
    it next checks the same): together they cut the client's work per camera frame by
    more than half. Only for roslibpy's Twisted transport; others are left as they are."""
    factory = getattr(ros, "factory", None)
    if factory is None or not hasattr(factory, "setProtocolOptions"):
        return
    factory.setProtocolOptions(utf8validateIncoming=False)

    def tune(proto: Any) -> Any:  # a connection made before the option was set, too
        proto.utf8validateIncoming = False
        transport = getattr(proto, "transport", None)
        if transport is not None and hasattr(transport, "bufferSize"):
            transport.bufferSize = 1 << 20
        return proto

    factory.on_ready(tune)


@dataclass
class _Pending:
    stamp: float
    rgb: NDArray[np.uint8]


@dataclass
class _GoalEnd:
    """How a goal ended: ``status`` (action_msgs/GoalStatus), the result's values (a
    dict) or the reason it was never run (a string), and whether it timed out."""

    status: int
    values: Any
    accepted: bool
    timed_out: bool = False


@dataclass
class _Behaviour:
    """What a behaviour heard while it ran: frames, feedback poses, the start."""

    frames: list[Frame]
    path: list[tuple[float, float]]
    start_pose: Pose2D
    start_time: float
    streamed: int = 0  # frames handed to the frame sink so far


class RosbridgeRobot:
    """Implements :class:`clue.robot.base.Robot` over rosbridge. :meth:`connect` before
    use (or use as a context manager); :meth:`close` at the end.

    ``operator`` asks a person to do a grasp or place (``robot.operator``): it is given
    the request in words and returns whether it worked and what happened.
    ``with_instances`` also reads a served simulator's instance masks into
    ``Frame.instance`` (for the simulated encoder and VLM only)."""

    def __init__(self, config: RosRobotConfig, *, with_instances: bool = False,
                 operator: Callable[[str], tuple[bool, str]] | None = None) -> None:
        if config.kind != "rosbridge" or config.url is None:
            raise ValueError("a RosbridgeRobot needs robot.kind rosbridge and its url")
        self.config = config
        self.host, self.port, self.secure = parse_url(config.url)
        self.url = config.url
        self.with_instances = with_instances
        self.operator = operator
        self._ros: Any = None
        self._cv = threading.Condition()
        self._tf = TfTree()
        self._info: Intrinsics | None = None
        self._camera_frame = config.camera_frame
        self._colors: list[_Pending] = []
        self._depths: collections.deque[tuple[float, NDArray[np.float32]]] = \
            collections.deque(maxlen=64)
        self._instances: collections.deque[tuple[float, NDArray[np.int32]]] = \
            collections.deque(maxlen=64)
        self._latest: Frame | None = None
        self._collecting: list[Frame] | None = None
        self._running: _Behaviour | None = None  # the behaviour that collects frames
        # StreamsFrames: whoever runs a behaviour may take its frames as they come
        self.frame_sink: Callable[[Frame], object] | None = None
        self._feedback: list[tuple[float, float]] | None = None
        self._clock: float | None = None
        self._heard: collections.Counter[str] = collections.Counter()
        self.dropped: collections.Counter[str] = collections.Counter()
        self._lost: str | None = None
        self._holding = False
        self._clients: dict[str, Any] = {}
        self._topics: list[Any] = []
        self._errors: list[str] = []  # message errors heard in callbacks, for diagnostics

    # ------------------------------------------------------------------ connection
    def __enter__(self) -> RosbridgeRobot:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def connect(self) -> None:
        """Connect, subscribe, and wait for the first pose on ``/tf``: a
        :class:`RobotError` saying what is missing unless all of it comes in time."""
        c = self.config
        try:
            socket.create_connection((self.host, self.port), timeout=c.connect_timeout_s).close()
        except OSError as e:
            why = "connection refused" if isinstance(e, ConnectionRefusedError) else \
                " ".join(str(e).split()) or type(e).__name__
            raise RobotError(f"cannot connect to rosbridge at {self.url}: {why} (is "
                             "rosbridge_server running there? ros2 launch rosbridge_server "
                             "rosbridge_websocket_launch.xml)") from None
        try:
            import roslibpy
        except ImportError:
            raise RobotError("driving a robot over rosbridge needs roslibpy: pip install "
                             "'clue[ros]'") from None
        _quiet_client_logs()
        self._ros = ros = roslibpy.Ros(self.host, self.port, is_secure=self.secure)
        _tune_transport(ros)
        try:
            ros.run(timeout=c.connect_timeout_s)
        except Exception:  # roslibpy's RosTimeoutError, or its transport failing to start
            self._stop_trying()
            raise RobotError(f"cannot connect to rosbridge at {self.url}: the WebSocket "
                             f"handshake did not complete within {c.connect_timeout_s:g} s"
                             ) from None
        ros.on("close", self._on_close)
        subs: list[tuple[str, str, Callable[[Any], None], int]] = [
            ("/tf", TF, lambda m: self._on_tf(m, False), 0),
            ("/tf_static", TF, lambda m: self._on_tf(m, True), 0),
            ("/clock", CLOCK, self._on_clock, 0),
            (c.info_topic, CAMERA_INFO, self._on_info, 0),
            (c.color_topic, _image_type(c.color_topic, "/compressed"), self._on_color,
             c.throttle_ms),
            (c.depth_topic, _image_type(c.depth_topic, "/compressedDepth"), self._on_depth,
             c.throttle_ms)]
        if self.with_instances:
            subs.append((c.instance_topic, IMAGE, self._on_instance, c.throttle_ms))
        for name, msgtype, cb, throttle in subs:
            topic = roslibpy.Topic(ros, name, msgtype, throttle_rate=throttle,
                                   reconnect_on_close=False)
            topic.subscribe(self._guard(name, cb))
            self._topics.append(topic)
        deadline = time.monotonic() + c.topic_timeout_s
        with self._cv:
            while self._base() is None:
                self._check_lost()
                left = deadline - time.monotonic()
                if left <= 0:
                    raise RobotError(self._no_pose_message())
                self._cv.wait(min(left, 0.1))

    def _no_pose_message(self) -> str:
        c = self.config
        have = sorted(self._tf.frames())
        if not self._heard["/tf"] and not self._heard["/tf_static"]:
            what = "nothing arrived on /tf or /tf_static"
        else:
            what = f"/tf has the frames {', '.join(have) or 'none'}"
        return (f"no pose from {self.url}: no transform {c.fixed_frame} -> {c.base_frame} "
                f"within {c.topic_timeout_s:g} s ({what}; is localisation running? set "
                "robot.fixed_frame and robot.base_frame)")

    def close(self) -> None:
        if self._ros is None:
            return
        ros, self._ros = self._ros, None
        self._topics = []  # closing the connection ends its subscriptions
        with contextlib.suppress(Exception):  # closing a connection that already broke
            if ros.is_connected:
                ros.close(timeout=2)
        self._stop_trying(ros)

    def _stop_trying(self, ros: Any = None) -> None:
        """No reconnecting in the background: the episode ends when the link does."""
        ros = ros or self._ros
        factory = getattr(ros, "factory", None)
        if factory is not None and hasattr(factory, "stopTrying"):
            try:
                from twisted.internet import reactor

                reactor.callFromThread(factory.stopTrying)
            except Exception:  # another transport: it does not reconnect on its own
                pass

    def _on_close(self, *_: Any) -> None:
        with self._cv:
            if self._ros is not None and self._lost is None:
                self._lost = f"lost the connection to rosbridge at {self.url}"
            self._cv.notify_all()
        self._stop_trying()

    def _check_lost(self) -> None:
        if self._lost is not None:
            raise RobotError(self._lost)
        if self._ros is None:
            raise RobotError("the robot is not connected (RosbridgeRobot.connect)")

    def _guard(self, topic: str, cb: Callable[[Any], None]) -> Callable[[Any], None]:
        """A callback that counts what arrives and keeps what does not decode."""
        def run(msg: Any) -> None:
            with self._cv:
                self._heard[topic] += 1
            try:
                cb(msg)
            except (RosDataError, ValueError, KeyError, TypeError) as e:
                with self._cv:
                    self.dropped["undecodable"] += 1
                    if len(self._errors) < 20:
                        self._errors.append(f"{topic}: {e}")
        return run

    # ------------------------------------------------------------------ callbacks
    def _on_tf(self, msg: Any, static: bool) -> None:
        trs = transforms_of(msg)
        with self._cv:
            for parent, child, stamp, m in trs:
                self._tf.add(parent, child, stamp, m, static=static)
            self._advance(final=False)
            self._cv.notify_all()

    def _on_clock(self, msg: Any) -> None:
        t = seconds(msg["clock"])
        with self._cv:
            self._clock = t

    def _on_info(self, msg: Any) -> None:
        k = intrinsics_of(msg, self.config.info_topic)
        with self._cv:
            self._info = k
            self._advance(final=False)

    def _on_color(self, msg: Any) -> None:
        img = rgb(msg, self.config.color_topic)
        stamp = stamp_of(msg)
        frame_id = str(msg.get("header", {}).get("frame_id", "")).lstrip("/")
        with self._cv:
            if self._camera_frame is None and frame_id:
                self._camera_frame = frame_id
            self._colors.append(_Pending(stamp, img))
            if len(self._colors) > _MAX_PENDING:  # a depth topic that fell silent: no hoard
                self._colors.pop(0)
                self.dropped["no depth image"] += 1
            self._advance(final=False)
            self._cv.notify_all()

    def _on_depth(self, msg: Any) -> None:
        d = depth_m(msg, self.config.depth_topic)
        stamp = stamp_of(msg)
        with self._cv:
            self._depths.append((stamp, d))
            self._advance(final=False)
            self._cv.notify_all()

    def _on_instance(self, msg: Any) -> None:
        ids = pixels(msg, self.config.instance_topic)
        stamp = stamp_of(msg)
        with self._cv:
            self._instances.append((stamp, np.subtract(ids, 1, dtype=np.int32)))  # 0: none
            self._advance(final=False)
            self._cv.notify_all()

    # ------------------------------------------------------------------ frames
    def _pick(self, pool: collections.deque[tuple[float, Any]], t: float, final: bool
              ) -> tuple[bool, Any]:
        """The image of ``pool`` for a colour image stamped ``t``: (decided, image or
        None). Exact stamps match at once; otherwise the nearest within ``max_dt`` once
        the stream has passed ``t`` (or at the end of a behaviour, ``final``)."""
        for s, v in pool:
            if s == t:
                return True, v
        passed = any(s > t for s, _ in pool)
        if not passed and not final:
            return False, None
        near = [(abs(s - t), i) for i, (s, _) in enumerate(pool)
                if abs(s - t) <= self.config.max_dt]
        return True, (pool[min(near)[1]][1] if near else None)

    def _advance(self, final: bool) -> None:
        """Turn the colour images whose parts have all arrived into frames (called with
        the lock held, whenever something arrives, and at a behaviour's end)."""
        if not self._colors:
            return
        keep: list[_Pending] = []
        for p in self._colors:
            done, depth = self._pick(self._depths, p.stamp, final)
            inst = None
            if done and self.with_instances:
                done, inst = self._pick(self._instances, p.stamp, final)
            camera = self._camera_frame
            posed = camera is not None and self._tf.connected(self.config.fixed_frame, camera) \
                and self._tf.covers(self.config.fixed_frame, camera, p.stamp)
            if not done or self._info is None or not (posed or final):
                if final:
                    self.dropped["no camera info" if self._info is None else "incomplete"] += 1
                else:
                    keep.append(p)
                continue
            if depth is None or (self.with_instances and inst is None):
                self.dropped["no depth image" if depth is None else "no instance mask"] += 1
                continue
            pose = None
            if camera is not None and self._tf.connected(self.config.fixed_frame, camera):
                pose = self._tf.lookup(self.config.fixed_frame, camera, p.stamp,
                                       self.config.max_dt)
            if pose is None:
                self.dropped["no pose"] += 1
                continue
            k = self._info
            if p.rgb.shape[:2] != (k.height, k.width) or depth.shape != (k.height, k.width):
                self.dropped["size"] += 1
                if len(self._errors) < 20:
                    self._errors.append(
                        f"{self.config.color_topic} {p.rgb.shape[1]}x{p.rgb.shape[0]} px, "
                        f"{self.config.depth_topic} {depth.shape[1]}x{depth.shape[0]} px, "
                        f"{self.config.info_topic} {k.width}x{k.height}: depth must be "
                        "registered to colour")
                continue
            frame = Frame(rgb=p.rgb, depth=depth, intrinsics=k, cam_to_world=pose,
                          timestamp=p.stamp,
                          instance=inst if inst is not None and inst.shape == depth.shape
                          else None)
            self._latest = frame
            if self._collecting is not None:
                self._collecting.append(frame)
        self._colors = keep
        if self._colors:
            oldest = min(p.stamp for p in self._colors)
            self._tf.prune(oldest - 1.0)
        elif (last := self._latest) is not None:
            self._tf.prune(last.timestamp - 10.0)

    def _base(self) -> tuple[Mat, float] | None:
        """``fixed_T_base`` at the latest time /tf has reached, with that time."""
        c = self.config
        if not self._tf.connected(c.fixed_frame, c.base_frame):
            return None
        t = self._tf.latest_time(c.fixed_frame, c.base_frame)
        if t is None:
            return None
        if math.isinf(t):
            t = 0.0
        m = self._tf.lookup(c.fixed_frame, c.base_frame, t, c.max_dt)
        return None if m is None else (m, t)

    def pose(self) -> Pose2D:
        """The pose at the latest time /tf has reached (after a lost connection, the last
        one heard: an episode's record still says where the robot was)."""
        with self._cv:
            got = self._base()
        if got is None:
            with self._cv:
                self._check_lost()
            raise RobotError(self._no_pose_message())
        m, _ = got
        return Pose2D(float(m[0, 3]), float(m[1, 3]), yaw_of(m))

    def capture(self) -> Frame:
        """The newest frame, waiting up to ``topic_timeout_s`` for one."""
        deadline = time.monotonic() + self.config.topic_timeout_s
        with self._cv:
            while self._latest is None:
                self._check_lost()
                left = deadline - time.monotonic()
                if left <= 0:
                    self._advance(final=True)
                    if self._latest is not None:
                        break
                    raise RobotError(self._silent("no frame"))
                self._cv.wait(min(left, 0.1))
            return self._latest

    def _silent(self, what: str) -> str:
        c = self.config
        topics = [c.color_topic, c.depth_topic, c.info_topic]
        if self.with_instances:
            topics.append(c.instance_topic)
        silent = [t for t in topics if not self._heard[t]]
        if silent:
            why = f"nothing arrived on {', '.join(silent)}"
        elif self.dropped:
            why = "images arrived but made no frame: " + ", ".join(
                f"{n} {k}" for k, n in self.dropped.most_common())
            if self._errors:
                why += f" ({self._errors[-1]})"
        else:
            why = "no image arrived while it ran"
        return (f"{what} from the camera within {c.topic_timeout_s:g} s: {why} (check "
                "robot.color_topic, robot.depth_topic, robot.info_topic and /tf to the "
                "images' frame)")

    def holding(self) -> bool:
        return self._holding

    # ------------------------------------------------------------------ behaviours
    def _now(self) -> float:
        """Simulated time from /clock when the robot publishes it, else wall time."""
        return self._clock if self._clock is not None else time.monotonic()

    def _begin(self) -> _Behaviour:
        with self._cv:
            self._check_lost()
            self._advance(final=True)  # what is left of before belongs to before
            b = _Behaviour([], [], self.pose(), self._now())
            self._collecting = b.frames
            self._running = b
            self._feedback = b.path
        return b

    def _end(self, b: _Behaviour, want_frames: bool, what: str) -> tuple[float, float]:
        """Stop collecting; the distance along the reported poses and the time taken.
        A behaviour that should have seen something and saw nothing is a silent camera."""
        deadline = time.monotonic() + self.config.topic_timeout_s
        with self._cv:
            while want_frames and not b.frames and self._lost is None:
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                self._cv.wait(min(left, 0.1))
            self._advance(final=True)
            self._collecting = None
            self._running = None
            self._feedback = None
            self._check_lost()
            if want_frames and not b.frames:
                raise RobotError(self._silent(f"{what}: no frame"))
            end = self._base()
        pts = [b.start_pose.xy, *(np.asarray(p) for p in b.path)]
        if end is not None:
            pts.append(end[0][:2, 3])
        dist = float(sum(np.linalg.norm(q - p) for p, q in itertools.pairwise(pts)))
        return dist, max(0.0, self._now() - b.start_time)

    def _heard_pose(self, values: Any) -> None:
        """Feedback that reports where the robot is (Nav2's ``current_pose``). roslibpy
        hands it as a ``Feedback``, a mapping that is no ``dict``."""
        pose = values.get("current_pose") if isinstance(values, Mapping) else None
        if not isinstance(pose, Mapping) or "pose" not in pose:
            return
        try:
            m = matrix_of_pose(pose["pose"])
        except RosDataError:
            return
        with self._cv:
            if self._feedback is not None:
                self._feedback.append((float(m[0, 3]), float(m[1, 3])))

    def _client(self, name: str, type_name: str) -> Any:
        import roslibpy

        key = f"{name} {type_name}"
        if key not in self._clients:
            kind = _kind_of(type_name)
            self._clients[key] = roslibpy.ActionClient(self._ros, name, type_name) \
                if kind == "action" else roslibpy.Service(self._ros, name, type_name)
        return self._clients[key]

    def _wait(self, event: threading.Event, timeout: float) -> bool:
        """Wait for ``event`` at most ``timeout`` s, handing the running behaviour's
        frames to the frame sink meanwhile; a lost connection raises."""
        deadline = time.monotonic() + timeout
        while True:
            self._hand_over()
            if event.is_set():
                return True
            with self._cv:
                self._check_lost()
                left = deadline - time.monotonic()
                if left <= 0:
                    return event.is_set()
                b = self._running
                fresh = b is not None and self.frame_sink is not None \
                    and len(b.frames) > b.streamed
                if not fresh and not event.is_set():
                    self._cv.wait(min(0.1, left))  # a frame, a result or a loss notifies

    def _hand_over(self) -> None:
        """The running behaviour's frames the sink has not had, in order (outside the
        lock: fusing one takes milliseconds, while the next is being decoded)."""
        sink, b = self.frame_sink, self._running
        if sink is None or b is None:
            return
        while True:
            with self._cv:
                if b.streamed >= len(b.frames):
                    return
                f = b.frames[b.streamed]
            sink(f)
            b.streamed += 1

    def _goal(self, name: str, type_name: str, goal: dict[str, Any], what: str) -> _GoalEnd:
        """Send an action goal and wait for its result; past ``goal_timeout_s`` it is
        cancelled (and a goal that does not stop then is a RobotError)."""
        import roslibpy

        done = threading.Event()
        box: dict[str, Any] = {}

        def resultback(r: Any) -> None:
            box["result"] = r
            done.set()
            with self._cv:
                self._cv.notify_all()

        def errback(e: Any) -> None:
            box["error"] = e
            done.set()
            with self._cv:
                self._cv.notify_all()

        client = self._client(name, type_name)
        gid = client.send_goal(roslibpy.Goal(goal), resultback, self._heard_pose, errback)
        timed_out = False
        if not self._wait(done, self.config.goal_timeout_s):
            timed_out = True
            client.cancel_goal(gid)
            if not self._wait(done, self.config.cancel_timeout_s):
                raise RobotError(
                    f"{what} on {name} did not end within {self.config.goal_timeout_s:g} s "
                    f"and did not stop within {self.config.cancel_timeout_s:g} s of being "
                    "cancelled: the robot may still be moving")
        if "error" in box:
            e = box["error"]
            values = e.get("values") if isinstance(e, dict) else e
            status = e.get("status") if isinstance(e, dict) else 0
            return _GoalEnd(_status(status), values, False, timed_out)
        r = box["result"]
        return _GoalEnd(_status(r.get("status")), r.get("values", {}), True, timed_out)

    def _failure(self, end: _GoalEnd, name: str, what: str) -> str:
        """Why a goal did not succeed, in words."""
        if end.timed_out:
            return (f"{what} timed out after {self.config.goal_timeout_s:g} s; the goal was "
                    "cancelled")
        if not end.accepted:
            text = str(end.values)
            if "rejected" in text.lower():
                return f"the server of {name} rejected the goal"
            if "no action server" in text.lower():
                return f"no action server {name} (is it running? robot.* names it)"
            return f"{name} did not run the goal: {text[:200]}"
        if end.status == 5:
            return f"{what} was cancelled"
        values = end.values if isinstance(end.values, dict) else {}
        msg = str(values.get("error_msg") or "").strip()
        if msg:
            return msg
        code = values.get("error_code")
        return _NAV2_ERRORS.get(code, f"{what} failed ({name}: status {end.status}"
                                      + (f", error code {code}" if code else "") + ")")

    def _nav_goal(self, x: float, y: float, orientation: dict[str, float]) -> dict[str, Any]:
        return {"pose": {"header": {"stamp": {"sec": 0, "nanosec": 0},
                                    "frame_id": self.config.fixed_frame},
                         "pose": {"position": {"x": float(x), "y": float(y), "z": 0.0},
                                  "orientation": orientation}},
                "behavior_tree": ""}

    def _heading(self, start: Pose2D, goal: NDArray[np.float64]) -> tuple[float | None, str]:
        """The heading at the end of the drive to ``goal``: along the last leg of the
        planner's path (None and why when it finds none)."""
        c = self.config
        if not c.plan_action:
            d = goal - start.xy
            return (math.atan2(d[1], d[0]) if float(np.linalg.norm(d)) > 1e-6
                    else start.yaw), ""
        end = self._goal(c.plan_action, COMPUTE_PATH, {
            "goal": self._nav_goal(goal[0], goal[1], look_quaternion(start.yaw))["pose"],
            "start": self._nav_goal(start.x, start.y, look_quaternion(start.yaw))["pose"],
            "planner_id": "", "use_start": False}, "planning")
        if end.status != 4 or not end.accepted:
            return None, self._failure(end, c.plan_action, "planning")
        try:
            pts = [matrix_of_pose(p["pose"])[:2, 3] for p in end.values["path"]["poses"]]
        except (KeyError, TypeError, RosDataError):
            return None, f"{c.plan_action} gave no path"
        for a, b in zip(pts[-2::-1], pts[::-1], strict=False):  # the last leg of length
            d = b - a
            if float(np.linalg.norm(d)) >= 1e-6:
                return math.atan2(d[1], d[0]), ""
        return start.yaw, ""

    def goto(self, xy: NDArray[np.float64], face: NDArray[np.float64] | None = None) -> Outcome:
        goal = np.asarray(xy, dtype=np.float64)[:2]
        name = f"goto({goal[0]:.2f}, {goal[1]:.2f})"
        c = self.config
        b = self._begin()
        yaw: float | None = None
        why = ""
        if face is not None and float(np.linalg.norm(np.asarray(face)[:2] - goal)) > 1e-3:
            f = np.asarray(face, dtype=np.float64)
            yaw = math.atan2(f[1] - goal[1], f[0] - goal[0])
        else:
            yaw, why = self._heading(b.start_pose, goal)
        if yaw is None:
            self._end(b, False, name)
            return Outcome(name, False, reason=why)
        end = self._goal(c.navigate_action, NAVIGATE,
                         self._nav_goal(goal[0], goal[1], look_quaternion(yaw)), "navigation")
        ok = end.accepted and end.status == 4
        dist, took = self._end(b, ok, name)
        if not ok:
            return Outcome(name, False, reason=self._failure(end, c.navigate_action,
                                                              "navigation"),
                           distance_m=dist, duration_s=took, frames=b.frames, streamed=b.streamed)
        return Outcome(name, True, distance_m=dist, duration_s=took,
                       frames=b.frames, streamed=b.streamed)

    def face(self, xy: NDArray[np.float64]) -> Outcome:
        """Turn in place towards (x, y); towards (x, y, z), also tilt to look at it."""
        c = self.config
        b = self._begin()
        p = b.start_pose
        dx, dy = float(xy[0]) - p.x, float(xy[1]) - p.y
        pitch = 0.0
        if len(xy) > 2:
            cam = self._camera_height()
            pitch = max(math.atan2(cam - float(xy[2]), max(math.hypot(dx, dy), 1e-3)), 0.0)
        end = self._goal(c.navigate_action, NAVIGATE,
                         self._nav_goal(p.x, p.y, look_quaternion(math.atan2(dy, dx), pitch)),
                         "turning")
        ok = end.accepted and end.status == 4
        _, took = self._end(b, ok, "face")
        if not ok:
            return Outcome("face", False, reason=self._failure(end, c.navigate_action,
                                                                "turning"),
                           duration_s=took, frames=b.frames, streamed=b.streamed)
        return Outcome("face", True, duration_s=took, frames=b.frames, streamed=b.streamed)

    def _camera_height(self) -> float:
        with self._cv:
            if self._latest is not None:
                return float(self._latest.cam_to_world[2, 3])
            camera = self._camera_frame
            if camera is not None and self._tf.connected(self.config.fixed_frame, camera):
                t = self._tf.latest_time(self.config.fixed_frame, camera)
                if t is not None:
                    m = self._tf.lookup(self.config.fixed_frame, camera,
                                        0.0 if math.isinf(t) else t, self.config.max_dt)
                    if m is not None:
                        return float(m[2, 3])
        return 1.0  # not seen yet: a camera about a metre up, as on most mobile robots

    def look_around(self) -> Outcome:
        c = self.config
        b = self._begin()
        # Humble's Spin goal has these two fields (later ones add a collision flag, which
        # rosbridge would refuse on Humble: left to its default)
        end = self._goal(c.spin_action, SPIN, {
            "target_yaw": FULL_TURN,
            "time_allowance": {"sec": int(c.goal_timeout_s), "nanosec": 0}}, "the look-around")
        ok = end.accepted and end.status == 4
        _, took = self._end(b, ok, "look_around")
        if not ok:
            return Outcome("look_around", False,
                           reason=self._failure(end, c.spin_action, "the look-around"),
                           duration_s=took, frames=b.frames, streamed=b.streamed)
        return Outcome("look_around", True, distance_m=0.0, duration_s=took,
                       frames=b.frames, streamed=b.streamed)

    # ------------------------------------------------------------------ manipulation
    def _point(self, t: NDArray[np.float64]) -> dict[str, Any]:
        z = float(t[2]) if len(t) > 2 else 0.0
        return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": self.config.fixed_frame},
                "point": {"x": float(t[0]), "y": float(t[1]), "z": z}}

    def _manipulate(self, verb: str, name: str, type_name: str, t: NDArray[np.float64],
                    label: str) -> Outcome:
        b = self._begin()
        if self.config.operator:
            return self._by_operator(verb, t, label, b)
        if _kind_of(type_name) == "srv":
            import roslibpy

            try:
                values = self._client(name, type_name).call(
                    roslibpy.ServiceRequest({"target": self._point(t)}),
                    timeout=self.config.goal_timeout_s)
                ok, res = True, dict(values)
            except Exception as e:  # roslibpy raises its own on failure and on timeout
                ok, res = False, {"message": " ".join(str(e).split())[:200] or type(e).__name__}
            dist, took = self._end(b, False, label)
            if not ok:
                return Outcome(label, False, reason=f"{name}: {res['message']}",
                               distance_m=dist, duration_s=took,
                               frames=b.frames, streamed=b.streamed)
        else:
            end = self._goal(name, type_name, {"target": self._point(t)}, verb)
            dist, took = self._end(b, False, label)
            if not end.accepted or end.status != 4 or not isinstance(end.values, dict):
                return Outcome(label, False, reason=self._failure(end, name, verb),
                               distance_m=dist, duration_s=took,
                               frames=b.frames, streamed=b.streamed)
            res = end.values
        success = bool(res.get("success", False))
        said = [v for v in (res.get("distance_m"), res.get("duration_s"))
                if isinstance(v, int | float) and math.isfinite(v) and v >= 0]
        if len(said) == 2:
            dist, took = float(said[0]), float(said[1])  # what the server says it cost
        return Outcome(label, success, reason=str(res.get("message", "")), distance_m=dist,
                       duration_s=took, frames=b.frames, streamed=b.streamed)

    def _by_operator(self, verb: str, t: NDArray[np.float64], label: str,
                     b: _Behaviour) -> Outcome:
        where = ", ".join(f"{v:.2f}" for v in t[:3])
        thing = "the object at" if verb == "grasp" else "what the robot holds down at"
        ask = (f"please {verb} {thing} ({where}) in the {self.config.fixed_frame} frame "
               f"for the robot")
        if self.operator is None:
            self._end(b, False, label)
            return Outcome(label, False, reason="robot.operator is set but no one can be "
                                                "asked (no terminal)")
        ok, said = self.operator(ask)
        dist, took = self._end(b, False, label)
        return Outcome(label, ok, reason=said or ("done by the operator" if ok else
                                                  "the operator could not do it"),
                       distance_m=dist, duration_s=took, frames=b.frames, streamed=b.streamed)

    def grasp(self, target: NDArray[np.float64]) -> Outcome:
        t = np.asarray(target, dtype=np.float64)
        out = self._manipulate("grasp", self.config.grasp, self.config.grasp_type, t,
                               f"grasp({t[0]:.2f}, {t[1]:.2f})")
        if out.success:
            self._holding = True
        return out

    def place(self, target: NDArray[np.float64]) -> Outcome:
        t = np.asarray(target, dtype=np.float64)
        out = self._manipulate("place", self.config.place, self.config.place_type, t,
                               f"place({t[0]:.2f}, {t[1]:.2f})")
        if out.success:
            self._holding = False
        return out

    # ------------------------------------------------------------------ services
    def call(self, name: str, type_name: str, args: dict[str, Any]) -> dict[str, Any]:
        """Call a service on the robot's side; a failure or no reply within
        ``topic_timeout_s`` is a RobotError naming it."""
        import roslibpy

        with self._cv:
            self._check_lost()
        try:
            values = self._client(name, type_name).call(roslibpy.ServiceRequest(args),
                                                        timeout=self.config.topic_timeout_s)
        except Exception as e:  # roslibpy's ServiceException or RosTimeoutError
            with self._cv:
                self._check_lost()
            text = " ".join(str(e).split())[:300] or \
                f"no reply within {self.config.topic_timeout_s:g} s"
            raise RobotError(f"{name} on {self.url}: {text}") from None
        return dict(values)


def _status(value: Any) -> int:
    """A GoalStatus as an int (roslibpy gives its enum)."""
    v = getattr(value, "value", value)
    return int(v) if isinstance(v, int | float) else 0


# Nav2's error codes (nav2_msgs ComputePathToPose / NavigateToPose results), in words.
_NAV2_ERRORS: dict[Any, str] = {
    203: "the robot is outside the navigation map", 204: "the goal is outside the map",
    205: "the robot stands where the planner sees an obstacle",
    206: "the goal is inside an obstacle", 207: "planning timed out",
    208: "no path to the goal (unreachable)", 9002: "navigation timed out",
}
