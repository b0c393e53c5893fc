"""The simulator served over rosbridge (``clue sim serve --rosbridge PORT ENV``), and the
client side of its simulator-only services.

:class:`SimServer` runs a :class:`~clue.robot.sim.SimRobot` in a
:class:`~clue.world.sim.SimWorld` behind a :class:`~clue.ros.bridge.BridgeServer` and
offers what a ROS 2 robot with Nav2 offers, under the names of
:class:`~clue.robot.rosbridge.RosRobotConfig`:

* the camera: colour (``rgb8``), depth registered to it (``32FC1``) and ``CameraInfo``,
  one message each per frame the simulated robot takes (a camera triggered by its
  behaviours, not a stream); ``/tf`` (``odom -> base_link`` and ``base_link ->`` the
  camera's optical frame, which tilts when the robot looks down) stamped with each
  frame, ``/tf_static`` (``map -> odom``), and ``/clock`` (simulated time; every
  published stamp is unique, a nanosecond apart where two frames share an instant);
* Nav2's ``NavigateToPose`` (drive there and end at the goal's heading; a goal at the
  robot's own position turns it in place, the camera tilting to the goal's pitch),
  ``ComputePathToPose`` (the simulated robot's own planner) and ``Spin`` (a full
  turn is the simulated robot's look-around: a frame every 30 degrees); feedback
  carries each pose the robot passes;
* grasp and place actions (``clue_msgs/action/Grasp``, ``.../Place``: goal ``target``,
  a ``geometry_msgs/PointStamped``; result ``success``, ``message``, ``distance_m``,
  ``duration_s``), which are the simulated robot's grasp and place.

Simulator-only, with nothing like them on a real robot: ``/clue/instance`` (the
rendered instance ids + 1, 0 = nothing; ``mono8`` while they fit in a byte, else
``mono16``), which only the simulated encoder and VLM read, and two services:
``/clue/sim/reset`` (the scene's initial state, the robot at the start of a seed, the
task's start pose) and ``/clue/sim/state`` (where every object is and what the robot
holds), which only the simulated VLM and the grader read, through :class:`SimServices`.
Everything touching the world runs on the bridge's one worker thread (which owns the
renderer's GL context).
"""

from __future__ import annotations

import hashlib
import json
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.robot.base import RobotError
from clue.robot.rosbridge import RosbridgeRobot, RosRobotConfig
from clue.robot.sim import SimRobot
from clue.ros.bridge import (
    STATUS_ABORTED,
    STATUS_SUCCEEDED,
    ActionGoal,
    BridgeServer,
    ServiceFailed,
)
from clue.ros.msgs import (
    CAMERA_INFO,
    CLOCK,
    COMPUTE_PATH,
    IMAGE,
    NAVIGATE,
    SPIN,
    TF,
    camera_info_msg,
    header,
    image_json,
    matrix_of_pose,
    ns_of,
    pose_stamped,
    time_msg,
    transform_msg,
)
from clue.ros.tf import invert, planar_pose, yaw_of
from clue.types import Frame, Outcome, Pose2D
from clue.world.scene import RobotStart, Scene, parse_scene
from clue.world.sim import SimWorld, WorldState
from clue.world.starts import episode_start

RESET_SERVICE, RESET_TYPE = "/clue/sim/reset", "clue_msgs/srv/SimReset"
STATE_SERVICE, STATE_TYPE = "/clue/sim/state", "clue_msgs/srv/SimState"
ODOM_FRAME = "odom"
# nav2_msgs error codes the served planner and navigator report
_PLAN_CODES = {"the goal is outside the map": 204, "the goal is inside an obstacle": 206,
               "the goal is too close to an obstacle for the robot to stand there": 206,
               "no path to the goal (unreachable)": 208}


def scene_fingerprint(scene: Scene) -> str:
    """What identifies a scene for a served run: everything but the robot's start."""
    data = scene.model_dump(mode="json", by_alias=True)
    data.pop("robot_start", None)
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:16]


def scene_with_start(scene: Scene, start: RobotStart | None) -> Scene:
    if start is None:
        return scene
    data = scene.model_dump(by_alias=True)
    data["robot_start"] = start.model_dump()
    return parse_scene(data, f"{scene.name} (with the requested robot_start)")


class SimServer:
    """The simulated robot of ``scene`` behind rosbridge at ``ws://host:port`` (port 0:
    any free one; :meth:`start` returns it). ``seed`` places the robot as an episode
    of that seed starts; ``/clue/sim/reset`` starts over (a client's episode does)."""

    def __init__(self, scene: Scene, *, seed: int = 0, host: str = "127.0.0.1",
                 port: int = 9090, names: RosRobotConfig | None = None) -> None:
        self.scene = scene
        self.names = n = names or RosRobotConfig()
        self.camera_frame = n.camera_frame or "camera_color_optical_frame"
        self.bridge = b = BridgeServer(host, port)
        self.world: SimWorld | None = None
        self.robot: SimRobot | None = None
        # ROS time: simulated time since the last reset, after the time before it (a
        # reset never turns the clock back: /tf kept from before stays older than after)
        self._offset_ns = 0
        self._last_ns = -1
        self._ready = threading.Event()
        self._failed: str | None = None
        for topic, msgtype, latch in ((n.color_topic, IMAGE, False), (n.depth_topic, IMAGE, False),
                                      (n.info_topic, CAMERA_INFO, True),
                                      (n.instance_topic, IMAGE, False), ("/tf", TF, True),
                                      ("/tf_static", TF, True), ("/clock", CLOCK, True)):
            b.advertise(topic, msgtype, latch)
        b.action(n.navigate_action, NAVIGATE, self._navigate)
        b.action(n.plan_action or "/compute_path_to_pose", COMPUTE_PATH, self._plan)
        b.action(n.spin_action, SPIN, self._spin)
        for verb, name, type_name in (("grasp", n.grasp, n.grasp_type),
                                      ("place", n.place, n.place_type)):
            if type_name.split("/")[1:2] == ["srv"]:  # served as a service: no feedback
                b.service(name, type_name, self._manipulation_service(verb, name))
            else:
                b.action(name, type_name, self._manipulation_action(verb))
        b.service(RESET_SERVICE, RESET_TYPE, self._reset)
        b.service(STATE_SERVICE, STATE_TYPE, self._state)
        self._seed = seed

    @property
    def port(self) -> int:
        return self.bridge.port

    def start(self) -> int:
        """Build the world (on the worker thread) and serve; returns the port."""
        port = self.bridge.start()

        def first() -> None:
            try:
                self._reset({"seed": self._seed})
            except Exception as e:  # reported to whoever started the server
                self._failed = f"{type(e).__name__}: {e}"
            self._ready.set()

        self.bridge.run_job(first)
        self._ready.wait(120)
        if self._failed is not None:
            self.stop()
            raise RuntimeError(f"the served simulator did not start: {self._failed}")
        return port

    def stop(self) -> None:
        def close() -> None:  # on the worker: its thread holds the renderer's GL context
            if self.world is not None:
                self.world.close()
                self.world = None

        self.bridge.run_job(close)
        self.bridge.stop()

    # ------------------------------------------------------------------ time and frames
    def _stamp(self, clock: float) -> int:
        """A stamp of its own for each publication: the simulated time in ns, one ns
        after the last one where they would coincide (tf2 keeps only the first of two
        transforms with one stamp)."""
        self._last_ns = max(self._offset_ns + ns_of(clock), self._last_ns + 1)
        return self._last_ns

    def _clock(self, clock: float) -> None:
        self.bridge.publish("/clock", {"clock": time_msg(self._offset_ns + ns_of(clock))})

    def _tf(self, ns: int, base: NDArray[np.float64], camera: NDArray[np.float64]) -> None:
        self.bridge.publish("/tf", {"transforms": [
            transform_msg(ODOM_FRAME, self.names.base_frame, ns, base),
            transform_msg(self.names.base_frame, self.camera_frame, ns,
                          invert(base) @ camera)]})

    def _publish(self, f: Frame, p: Pose2D) -> None:
        """A frame the simulated robot took at pose ``p``: the time, the camera's pose,
        then its images (a frame's pose is on /tf before its images arrive)."""
        n = self.names
        base = planar_pose(p.x, p.y, p.yaw)
        ns = self._stamp(f.timestamp)
        self._clock(f.timestamp)
        self._tf(ns, base, f.cam_to_world)
        self.bridge.publish(n.info_topic, camera_info_msg(f.intrinsics, ns, self.camera_frame))
        self.bridge.publish(n.color_topic, image_json(f.rgb, "rgb8", ns, self.camera_frame))
        self.bridge.publish(n.depth_topic, image_json(np.asarray(f.depth, np.float32), "32FC1",
                                                      ns, self.camera_frame))
        if f.instance is not None:
            # id + 1, 0 = nothing; in a byte per pixel while the scene's ids fit in one
            small = self.world is not None and len(self.world.truth.instance_names) < 255
            ids = (f.instance + 1).astype(np.uint8 if small else np.uint16)
            self.bridge.publish(n.instance_topic, image_json(
                ids, "mono8" if small else "mono16", ns, self.camera_frame))

    def _rest(self) -> None:
        """The robot's pose now, the camera level: the last word of every behaviour."""
        assert self.robot is not None and self.world is not None
        p = self.robot.pose()
        level = self.world.camera_pose(p)
        self._clock(self.robot.clock)
        self._tf(self._stamp(self.robot.clock), planar_pose(p.x, p.y, p.yaw), level)

    def _run(self, goal: ActionGoal, behaviour: Callable[[SimRobot], Outcome],
             feedback: Callable[[Pose2D, float], dict[str, Any]], stream: bool = True
             ) -> Outcome:
        """Run a behaviour with feedback for each pose it passes, then publish the final
        pose. Its frames go out as they are rendered (``stream``: the client decodes one
        while the next renders; every frame a navigation or spin renders is one of its
        outcome's), or once it is over, those its outcome reports (a failed grasp does
        not report what it saw while stepping in)."""
        robot = self._robot()
        assert self.world is not None
        t0 = robot.clock
        # Each frame's base pose: the pose it is rendered from (a deferred frame's, kept).
        poses: dict[int, Pose2D] = {}

        def moved(p: Pose2D) -> None:
            goal.feedback(feedback(p, robot.clock - t0))

        def rendered(f: Frame) -> None:
            if stream:
                self._publish(f, robot.pose())
            else:
                poses[id(f)] = robot.pose()

        robot.moved, self.world.rendered = moved, rendered
        try:
            out = behaviour(robot)
        finally:
            robot.moved, self.world.rendered = None, None
        if not stream:
            for f in out.frames:
                self._publish(f, poses[id(f)])
        self._rest()
        return out

    def _robot(self) -> SimRobot:
        if self.robot is None:
            raise ServiceFailed("the simulator is not running")
        return self.robot

    def _pose_fb(self, p: Pose2D, elapsed: float) -> dict[str, Any]:
        """``NavigateToPose`` feedback: where the robot is."""
        return {"current_pose": pose_stamped(planar_pose(p.x, p.y, p.yaw),
                                             self._offset_ns + ns_of(self._robot().clock),
                                             self.names.fixed_frame),
                "navigation_time": time_msg(ns_of(elapsed)),
                "estimated_time_remaining": time_msg(0), "number_of_recoveries": 0,
                "distance_remaining": 0.0}

    # ------------------------------------------------------------------ actions
    def _goal_pose(self, goal: ActionGoal, key: str) -> NDArray[np.float64]:
        pose = goal.args.get(key)
        if not isinstance(pose, dict) or "pose" not in pose:
            raise ValueError(f"the goal has no {key} (a geometry_msgs/PoseStamped)")
        frame = str(pose.get("header", {}).get("frame_id", "")).lstrip("/")
        if frame not in ("", self.names.fixed_frame):
            raise ValueError(f"the goal is in frame {frame!r}; the served simulator "
                             f"navigates in {self.names.fixed_frame!r}")
        return matrix_of_pose(pose["pose"])

    def _navigate(self, goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        try:
            m = self._goal_pose(goal, "pose")
        except ValueError as e:
            return STATUS_ABORTED, {"error_code": 9000, "error_msg": str(e)}
        x, y, yaw = float(m[0, 3]), float(m[1, 3]), yaw_of(m)
        pitch = math.asin(max(-1.0, min(1.0, -float(m[2, 0]))))
        robot = self._robot()
        here = robot.pose()
        ahead = np.array([x + math.cos(yaw), y + math.sin(yaw)])
        if x == here.x and y == here.y:  # at its own position: turn in place and look
            h = self.world.camera_config.mount_height if self.world else 1.0
            look = np.array([*ahead, h - math.tan(pitch)])
            out = self._run(goal, lambda r: r.face(look), self._pose_fb)
        else:
            out = self._run(goal, lambda r: r.goto(np.array([x, y]), face=ahead), self._pose_fb)
        if out.success:
            return STATUS_SUCCEEDED, {"error_code": 0, "error_msg": ""}
        return STATUS_ABORTED, {"error_code": _PLAN_CODES.get(out.reason, 9000),
                                "error_msg": out.reason}

    def _plan(self, goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        try:
            m = self._goal_pose(goal, "goal")
        except ValueError as e:
            return STATUS_ABORTED, {"path": {"header": header(0, ""), "poses": []},
                                    "planning_time": time_msg(0), "error_code": 200,
                                    "error_msg": str(e)}
        path, why = self._robot().plan(np.array([m[0, 3], m[1, 3]]))
        ns = self._offset_ns + ns_of(self._robot().clock)
        frame = self.names.fixed_frame
        if path is None:
            return STATUS_ABORTED, {"path": {"header": header(ns, frame), "poses": []},
                                    "planning_time": time_msg(0),
                                    "error_code": _PLAN_CODES.get(why, 200), "error_msg": why}
        poses = []
        for i, p in enumerate(path):
            a, b = (path[i - 1], p) if i == len(path) - 1 and i > 0 else \
                (p, path[min(i + 1, len(path) - 1)])
            d = b - a
            poses.append(pose_stamped(planar_pose(float(p[0]), float(p[1]),
                                                  math.atan2(d[1], d[0])), ns, frame))
        return STATUS_SUCCEEDED, {"path": {"header": header(ns, frame), "poses": poses},
                                  "planning_time": time_msg(0), "error_code": 0,
                                  "error_msg": ""}

    def _spin(self, goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        target = float(goal.args.get("target_yaw", 0.0))
        robot = self._robot()
        t0 = robot.clock
        turned = {"rad": 0.0}
        last = {"yaw": robot.pose().yaw}

        def fb(p: Pose2D, _: float) -> dict[str, Any]:
            turned["rad"] += abs((p.yaw - last["yaw"] + math.pi) % (2 * math.pi) - math.pi)
            last["yaw"] = p.yaw
            return {"angular_distance_traveled": turned["rad"]}

        if abs(target) >= 2 * math.pi - 1e-3:  # a full turn: the look-around
            self._run(goal, lambda r: r.look_around(), fb)
        else:
            here = robot.pose()
            yaw = here.yaw + target
            ahead = np.array([here.x + math.cos(yaw), here.y + math.sin(yaw)])
            self._run(goal, lambda r: r.face(ahead), fb)
        return STATUS_SUCCEEDED, {"total_elapsed_time": time_msg(ns_of(robot.clock - t0)),
                                  "error_code": 0, "error_msg": ""}

    def _manipulation_action(self, verb: str
                             ) -> Callable[[ActionGoal], tuple[int, dict[str, Any]]]:
        return lambda goal: self._manipulate(goal, verb)

    def _manipulation_service(self, verb: str, name: str
                              ) -> Callable[[dict[str, Any]], dict[str, Any]]:
        def call(args: dict[str, Any]) -> dict[str, Any]:
            return self._manipulate(ActionGoal("", name, args, lambda _: None), verb)[1]
        return call

    def _manipulate(self, goal: ActionGoal, verb: str) -> tuple[int, dict[str, Any]]:
        t: Any = goal.args.get("target")
        try:
            pt = t["point"]
            target = np.array([float(pt["x"]), float(pt["y"]), float(pt["z"])])
        except (KeyError, TypeError, ValueError):
            return STATUS_ABORTED, {"success": False, "distance_m": 0.0, "duration_s": 0.0,
                                    "message": f"the {verb} goal has no target "
                                               "(a geometry_msgs/PointStamped)"}
        if verb == "grasp":
            out = self._run(goal, lambda r: r.grasp(target), self._pose_fb, stream=False)
        else:
            out = self._run(goal, lambda r: r.place(target[:2]), self._pose_fb, stream=False)
        return STATUS_SUCCEEDED, {"success": out.success, "message": out.reason,
                                  "distance_m": out.distance_m, "duration_s": out.duration_s}

    # ------------------------------------------------------------------ services
    def _reset(self, args: dict[str, Any]) -> dict[str, Any]:
        try:
            seed = int(args.get("seed", 0))
            start = args.get("start")
            start = RobotStart(**start) if start else None
        except (TypeError, ValueError) as e:
            raise ServiceFailed(f"reset: seed (int) and start ({{x, y, yaw_deg}}): {e}"
                                ) from None
        if seed < 0:
            raise ServiceFailed("reset: the seed must be >= 0")
        want = args.get("fingerprint")
        have = scene_fingerprint(self.scene)
        if want and want != have:
            raise ServiceFailed(f"this server simulates scene {self.scene.name!r} "
                                f"(fingerprint {have}), not the client's (fingerprint "
                                f"{want}): serve the client's scene file")
        scene = scene_with_start(self.scene, start)
        self._offset_ns = self._last_ns + 1
        if self.world is not None:
            self.world.close()
        self.world = world = SimWorld(scene)
        pose = episode_start(world, seed)
        self.robot = SimRobot(world, start=pose)
        self.bridge.publish("/tf_static", {"transforms": [
            transform_msg(self.names.fixed_frame, ODOM_FRAME, 0, np.eye(4))]})
        self._rest()
        assert world.camera_config.max_depth is not None
        return {"scene": self.scene.name, "fingerprint": have,
                "start": {"x": pose.x, "y": pose.y, "yaw": pose.yaw},
                "max_depth": world.camera_config.max_depth}

    def _state(self, args: dict[str, Any]) -> dict[str, Any]:
        if self.world is None or self.robot is None:
            raise ServiceFailed("the simulator is not running")
        return {**self.world.to_json(), "clock": self.robot.clock}


# --------------------------------------------------------------------------- client side


@dataclass(frozen=True)
class ServedStart:
    """What a reset says: the robot's start pose and the camera's range."""

    pose: Pose2D
    max_depth: float


class SimServices:
    """The client side of a served simulator's simulator-only services: a mirror of the
    world's state (:attr:`state`, its :attr:`truth`) for the simulated VLM and the
    grader, refreshed from ``/clue/sim/state``. ``scene`` is the client's own copy of
    the scene (the appearance texts the simulated encoder reads); the server checks it
    is the one it simulates."""

    def __init__(self, robot: RosbridgeRobot, scene: Scene) -> None:
        self.robot = robot
        self.scene = scene
        self.state = WorldState(scene)

    @property
    def truth(self) -> Any:
        return self.state.truth

    def reset(self, seed: int, start: RobotStart | None = None) -> ServedStart:
        """Start an episode: the world as the scene has it, the robot at the start of
        ``seed`` (``start``: the task's start pose instead of the scene's)."""
        args: dict[str, Any] = {"seed": seed, "fingerprint": scene_fingerprint(self.scene)}
        if start is not None:
            args["start"] = start.model_dump()
        try:
            got = self.robot.call(RESET_SERVICE, RESET_TYPE, args)
        except RobotError as e:
            raise RobotError(f"{e} (the simulated encoder and VLM and the grader need the "
                             "served simulator's services: clue sim serve --rosbridge PORT "
                             "ENV; a real robot needs a real encoder and VLM, --clip DIR "
                             "--vlm SPEC, and is not graded)") from None
        self.state = WorldState(scene_with_start(self.scene, start))
        self.refresh()
        try:
            s = got["start"]
            pose = Pose2D(float(s["x"]), float(s["y"]), float(s["yaw"]))
            return ServedStart(pose, float(got["max_depth"]))
        except (KeyError, TypeError, ValueError):
            raise RobotError(f"{RESET_SERVICE}: a reply without the start pose and camera "
                             f"range: {str(got)[:200]}") from None

    def refresh(self) -> None:
        """The world's state now, from the server."""
        got = self.robot.call(STATE_SERVICE, STATE_TYPE, {})
        try:
            self.state.apply(got)
        except ValueError as e:
            raise RobotError(f"{STATE_SERVICE}: {e}") from None
