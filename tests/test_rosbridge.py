"""Off the simulator (issue 29): the rosbridge v2 server speaks what the unmodified
roslibpy client sends; a robot over rosbridge drives the served simulator exactly as the
direct one is driven; every failure of the robot (refused connection, silent topic,
rejected goal, timeout, a goal that will not stop, a lost connection) is a recorded
failure with the log's end record, within seconds of it happening (the failing step's
wall time; the first episode of a process also loads the models)."""

from __future__ import annotations

import base64
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from clue.app.cli import app
from clue.episode.log import read_log
from clue.robot.rosbridge import RosbridgeRobot, RosRobotConfig, look_quaternion, parse_url
from clue.ros.bridge import (
    STATUS_CANCELED,
    STATUS_SUCCEEDED,
    ActionGoal,
    BridgeServer,
    GoalRejected,
    ServiceFailed,
)
from clue.ros.tf import TfTree, pose_matrix, pose_parts, quaternion_of

roslibpy = pytest.importorskip("roslibpy")
pytest.importorskip("websockets")

DATA = Path(__file__).parent / "data"
TINY = str(DATA / "tiny.yaml")
TINY_TASK = str(DATA / "tiny_task.yaml")


def _wait(event: threading.Event, what: str, timeout: float = 10.0) -> None:
    assert event.wait(timeout), f"no {what} within {timeout} s"


# --------------------------------------------------------------------------- the protocol


@pytest.fixture
def bridge() -> Iterator[tuple[BridgeServer, Any]]:
    server = BridgeServer(port=0)
    server.advertise("/chatter", "std_msgs/msg/String", latch=True)
    server.advertise("/fast", "std_msgs/msg/String")

    def add(args: dict[str, Any]) -> dict[str, Any]:
        if args.get("a") is None:
            raise ServiceFailed("a is missing")
        return {"sum": args["a"] + args["b"]}

    def count(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        for i in range(int(goal.args["order"])):
            goal.feedback({"partial": i})
        return STATUS_SUCCEEDED, {"done": int(goal.args["order"])}

    def slow(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        goal.cancelled.wait(20)
        return STATUS_CANCELED, {}

    def reject(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        raise GoalRejected

    server.service("/add", "example_interfaces/srv/AddTwoInts", add)
    server.action("/count", "example/action/Count", count)
    server.action("/slow", "example/action/Count", slow)
    server.action("/reject", "example/action/Count", reject)
    port = server.start()
    ros = roslibpy.Ros("127.0.0.1", port)
    ros.run(timeout=10)
    yield server, ros
    ros.close()
    server.stop()


def test_the_bridge_serves_what_roslibpy_sends(bridge: tuple[BridgeServer, Any]) -> None:
    server, ros = bridge
    server.publish("/chatter", {"data": "latched"})
    got: list[str] = []
    two = threading.Event()

    def heard(m: dict[str, Any]) -> None:
        got.append(m["data"])
        if len(got) == 2:
            two.set()

    roslibpy.Topic(ros, "/chatter", "std_msgs/String").subscribe(heard)  # ROS 1 type name
    time.sleep(0.3)
    server.publish("/chatter", {"data": "live"})
    _wait(two, "message")
    assert got == ["latched", "live"]  # a latched topic hands its last message over first
    # throttle_rate: at most one message per 10 s
    fast: list[str] = []
    roslibpy.Topic(ros, "/fast", "std_msgs/msg/String", throttle_rate=10_000).subscribe(
        lambda m: fast.append(m["data"]))
    time.sleep(0.3)
    for i in range(5):
        server.publish("/fast", {"data": str(i)})
    time.sleep(0.5)
    assert fast == ["0"]
    # a client publishes: advertise, then publish
    heard_server = threading.Event()
    server.listen("/from_client", lambda m: heard_server.set() if m["data"] == "hi" else None)
    roslibpy.Topic(ros, "/from_client", "std_msgs/msg/String").publish(
        roslibpy.Message({"data": "hi"}))
    _wait(heard_server, "client message")
    # services: a reply, a failure, an unknown service
    add = roslibpy.Service(ros, "/add", "example_interfaces/srv/AddTwoInts")
    assert add.call(roslibpy.ServiceRequest({"a": 2, "b": 3}), timeout=5)["sum"] == 5
    with pytest.raises(roslibpy.core.ServiceException, match="a is missing"):
        add.call(roslibpy.ServiceRequest({"b": 3}), timeout=5)
    with pytest.raises(roslibpy.core.ServiceException, match="does not exist"):
        roslibpy.Service(ros, "/nope", "x/srv/Y").call(roslibpy.ServiceRequest({}), timeout=5)


def test_the_bridge_runs_ros2_actions_as_roslibpy_speaks_them(
        bridge: tuple[BridgeServer, Any]) -> None:
    _, ros = bridge
    ends: dict[str, Any] = {}
    feedback: list[int] = []
    done = {k: threading.Event() for k in ("count", "slow", "reject", "none")}

    def on(name: str, how: str) -> Any:
        def cb(x: Any) -> None:
            ends[name] = (how, x)
            done[name].set()
        return cb

    count = roslibpy.ActionClient(ros, "/count", "example/action/Count")
    count.send_goal(roslibpy.Goal({"order": 3}), on("count", "result"),
                    lambda f: feedback.append(f["partial"]), on("count", "error"))
    _wait(done["count"], "action result")
    how, res = ends["count"]
    assert how == "result" and res["status"] == roslibpy.GoalStatus.SUCCEEDED
    assert res["values"] == {"done": 3} and feedback == [0, 1, 2]
    slow = roslibpy.ActionClient(ros, "/slow", "example/action/Count")
    gid = slow.send_goal(roslibpy.Goal({"order": 1}), on("slow", "result"), lambda f: None,
                         on("slow", "error"))
    time.sleep(0.3)
    slow.cancel_goal(gid)
    _wait(done["slow"], "result of the cancelled goal")
    assert ends["slow"][1]["status"] == roslibpy.GoalStatus.CANCELED
    for name in ("reject", "none"):
        client = roslibpy.ActionClient(ros, f"/{name}", "example/action/Count")
        client.send_goal(roslibpy.Goal({}), on(name, "result"), lambda f: None,
                         on(name, "error"))
        _wait(done[name], f"{name} answer")
    assert ends["reject"][0] == "error" and "rejected" in ends["reject"][1]["values"]
    assert ends["none"][0] == "error" and "No action server" in ends["none"][1]["values"]


# --------------------------------------------------------------------------- pieces


def test_a_publisher_does_not_wait_for_the_socket_and_order_is_kept(
        bridge: tuple[BridgeServer, Any]) -> None:
    """A frame's messages are queued for the client's own sender: the publisher (the
    worker that renders the next frame) goes on while the socket writes, and what a
    client hears keeps the order it was published in."""
    from clue.ros.bridge import _Client

    release, sent = threading.Event(), []

    class StuckSocket:  # a connection whose writes wait until released
        def send(self, text: str) -> None:
            release.wait(10)
            sent.append(text)

    client = _Client(StuckSocket())
    for i in range(5):
        client.send(str(i))  # returns although no write has finished
    assert sent == []
    release.set()
    deadline = time.monotonic() + 10
    while len(sent) < 5 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert sent == ["0", "1", "2", "3", "4"]
    client.close()
    # through roslibpy: large messages arrive whole and in order
    server, ros = bridge
    got: list[int] = []
    all_in = threading.Event()
    big = "x" * 400_000  # about what a served colour image is as base64 text

    def heard(m: dict[str, Any]) -> None:
        got.append(int(m["data"].split()[0]))
        if len(got) == 40:
            all_in.set()

    roslibpy.Topic(ros, "/fast", "std_msgs/msg/String").subscribe(heard)
    time.sleep(0.3)
    for i in range(40):
        server.publish("/fast", {"data": f"{i} {big}"})
    _wait(all_in, "40 large messages")
    assert got == list(range(40))


def test_quaternions_of_rotations_are_scipys() -> None:
    from scipy.spatial.transform import Rotation

    rots = list(Rotation.random(500, random_state=3).as_matrix())
    # each branch of Shepperd's method, and the half turns where w is 0
    rots += [np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1]),
             Rotation.from_euler("z", 179.9, degrees=True).as_matrix()]
    for r in rots:
        q = np.array(quaternion_of(r))
        want = Rotation.from_matrix(r).as_quat()
        assert min(np.abs(q - want).max(), np.abs(q + want).max()) < 1e-12
        assert q[3] >= 0 and abs(np.linalg.norm(q) - 1) < 1e-12
        m = np.eye(4)
        m[:3, :3] = r
        t, q2 = pose_parts(m)
        assert np.allclose(pose_matrix(t, q2)[:3, :3], r, atol=1e-12)


def test_tf_lookups_interpolate_and_know_how_far_tf_has_reached() -> None:
    tree = TfTree()
    tree.add("map", "odom", 0.0, np.eye(4), static=True)
    for t in (0.0, 1.0):
        tree.add("odom", "base", t, pose_matrix([2 * t, 0, 0], [0, 0, 0, 1]))
    assert tree.latest_time("map", "base") == 1.0
    assert tree.covers("map", "base", 0.5) and not tree.covers("map", "base", 1.5)
    assert np.allclose(tree.lookup("map", "base", 0.25, 0.0)[:3, 3], [0.5, 0, 0])
    tree.add("odom", "base", 2.0, pose_matrix([4, 0, 0], [0, 0, 0, 1]))
    tree.prune(1.5)  # keeps the sample before 1.5 for looking up just after it
    assert np.allclose(tree.lookup("map", "base", 1.5, 0.0)[:3, 3], [3, 0, 0])
    assert tree.lookup("map", "base", 0.5, 0.0) is None


def test_robot_urls_and_settings_are_checked() -> None:
    assert parse_url("rosbridge://robot.local:9091") == ("robot.local", 9091, False)
    assert parse_url("wss://10.0.0.2") == ("10.0.0.2", 9090, True)
    with pytest.raises(ValueError, match="expected rosbridge://HOST:PORT"):
        parse_url("http://robot:9090")
    with pytest.raises(ValueError, match="url: a rosbridge robot needs its url"):
        RosRobotConfig(kind="rosbridge")
    with pytest.raises(ValueError, match="grasp_type"):
        RosRobotConfig(grasp_type="clue_msgs/Grasp")
    q = look_quaternion(0.3, 0.2)  # heading 0.3, looking 0.2 rad down
    m = pose_matrix([0, 0, 0], [q["x"], q["y"], q["z"], q["w"]])
    assert np.isclose(np.arctan2(m[1, 0], m[0, 0]), 0.3)
    assert np.isclose(np.arcsin(-m[2, 0]), 0.2)


# --------------------------------------------------------------------------- served runs


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _run(args: list[str], tmp: Path) -> tuple[int, list[dict[str, Any]], str]:
    """``clue run ARGS --log tmp/logs``: exit code, the log's records, the output."""
    logs = tmp / "logs"
    res = CliRunner().invoke(app, ["run", *args, "--log", str(logs), "--quiet"])
    files = sorted(logs.glob("*.jsonl"))
    return res.exit_code, read_log(files[-1]) if files else [], res.output


def test_a_refused_connection_is_a_recorded_failure(tmp_path: Path) -> None:
    t0 = time.monotonic()
    code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot",
                               f"rosbridge://127.0.0.1:{_free_port()}"], tmp_path)
    assert code == 1, out
    types = [r["type"] for r in records]
    assert types[0] == "start" and "end" in types
    end = next(r for r in records if r["type"] == "end")
    assert end["end_reason"] == "robot error" and "connection refused" in end["error"]
    assert records[0]["robot"].startswith("rosbridge://127.0.0.1:")
    assert time.monotonic() - t0 < 60


@pytest.fixture
def served(request: pytest.FixtureRequest) -> Iterator[str]:
    """A served simulator of the tiny scene, in this process; ``request.param`` may
    replace its navigation with a faulty one."""
    from clue.robot.served import SimServer
    from clue.world.scene import resolve_scene

    server = SimServer(resolve_scene(TINY), port=0)
    fault = getattr(request, "param", None)
    if fault is not None:
        server.bridge.action(server.names.navigate_action, "nav2_msgs/action/NavigateToPose",
                             fault)
    port = server.start()
    yield f"rosbridge://127.0.0.1:{port}"
    server.stop()


def test_a_silent_camera_topic_is_a_recorded_failure(served: str, tmp_path: Path) -> None:
    t0 = time.monotonic()
    code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot", served,
                               "--set", "robot.color_topic=/camera/nothing",
                               "--set", "robot.topic_timeout_s=1"], tmp_path)
    assert code == 1, out
    end = next(r for r in records if r["type"] == "end")
    assert end["end_reason"] == "robot error"
    assert "nothing arrived on /camera/nothing" in end["error"]
    assert time.monotonic() - t0 < 60


def _rejecting(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
    raise GoalRejected


def _hanging(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
    goal.cancelled.wait(30)  # a navigation that only ends when it is cancelled
    return STATUS_CANCELED, {"error_code": 0, "error_msg": ""}


def _deaf(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
    time.sleep(4)  # ignores the cancel
    return STATUS_SUCCEEDED, {"error_code": 0, "error_msg": ""}


def _steps(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    return [r for r in records if r["type"] == "step"]


@pytest.mark.parametrize("served", [_rejecting], indirect=True)
def test_a_rejected_goal_is_a_recorded_step_result(served: str, tmp_path: Path) -> None:
    code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot", served,
                               "--budget", "3"], tmp_path)
    assert code == 0, out  # an ordinary failure: the policy hears of it and goes on
    gotos = [s for s in _steps(records) if s["action"].startswith("goto")]
    assert gotos and all("rejected the goal" in s["result"] for s in gotos)
    assert next(r for r in records if r["type"] == "end")["end_reason"] != "robot error"
    assert max(s["wall_s"] for s in gotos) < 60


@pytest.mark.parametrize("served", [_hanging], indirect=True)
def test_a_goal_that_times_out_is_cancelled_and_recorded(served: str, tmp_path: Path) -> None:
    code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot", served,
                               "--budget", "3", "--set", "robot.goal_timeout_s=1"], tmp_path)
    assert code == 0, out
    gotos = [s for s in _steps(records) if s["action"].startswith("goto")]
    assert gotos and "navigation timed out after 1 s; the goal was cancelled" \
        in gotos[0]["result"]
    assert any(r["type"] == "end" for r in records)
    assert gotos[0]["wall_s"] < 60


@pytest.mark.parametrize("served", [_deaf], indirect=True)
def test_a_goal_that_will_not_stop_ends_the_episode_recorded(served: str,
                                                             tmp_path: Path) -> None:
    code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot", served,
                               "--set", "robot.goal_timeout_s=1",
                               "--set", "robot.cancel_timeout_s=1"], tmp_path)
    assert code == 1, out
    steps = _steps(records)
    assert steps[-1]["action"].startswith("goto") and "may still be moving" \
        in steps[-1]["result"]
    end = next(r for r in records if r["type"] == "end")
    assert end["end_reason"] == "robot error"
    assert steps[-1]["wall_s"] < 60


def test_a_lost_connection_is_a_recorded_failure(tmp_path: Path) -> None:
    from clue.robot.served import SimServer
    from clue.world.scene import resolve_scene

    server = SimServer(resolve_scene(TINY), port=0)

    def vanish(goal: ActionGoal) -> tuple[int, dict[str, Any]]:
        threading.Thread(target=server.bridge.stop, daemon=True).start()
        time.sleep(5)
        return STATUS_SUCCEEDED, {}

    server.bridge.action(server.names.navigate_action, "nav2_msgs/action/NavigateToPose",
                         vanish)
    port = server.start()

    try:
        code, records, out = _run(["find the blue barrel", "--env", TINY, "--robot",
                                   f"rosbridge://127.0.0.1:{port}"], tmp_path)
    finally:
        server.stop()
    assert code == 1, out
    end = next(r for r in records if r["type"] == "end")
    assert end["end_reason"] == "robot error" and "lost the connection" in end["error"]
    assert _steps(records)[-1]["wall_s"] < 60


def test_simulated_sensors_on_a_real_robot_are_refused_clearly(tmp_path: Path) -> None:
    """The simulated encoder and VLM read the simulator's truth: a robot without the
    served simulator's services (any real one) is told what it needs instead."""
    from clue.ros.msgs import transform_msg

    robot = BridgeServer(port=0)  # a robot with a pose and nothing of the simulator
    robot.advertise("/tf", "tf2_msgs/msg/TFMessage", latch=True)
    robot.publish("/tf", {"transforms": [transform_msg("map", "base_link", 0, np.eye(4))]})
    port = robot.start()
    try:
        code, records, out = _run(["find the blue barrel", "--robot",
                                   f"rosbridge://127.0.0.1:{port}"], tmp_path)
    finally:
        robot.stop()
    assert code == 1, out
    end = next(r for r in records if r["type"] == "end")
    assert "/clue/sim/reset" in end["error"] and "--clip DIR --vlm SPEC" in end["error"]


def _clue_run(args: list[str], out: Path) -> subprocess.Popen[str]:
    """``clue run ARGS --log out/logs --quiet`` in a process of its own."""
    return subprocess.Popen([sys.executable, "-m", "clue.app.cli", "run", *args, "--log",
                             str(out / "logs"), "--quiet"], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)


@pytest.mark.slow
@pytest.mark.timeout(900)  # two episodes side by side, each loading its models
def test_a_benchmark_task_served_over_rosbridge_is_the_direct_episode(tmp_path: Path) -> None:
    """The CI test of issue 29: ``clue sim serve --rosbridge`` on a free port, the demo's
    benchmark task (13 actions: queries, frontier and viewpoint drives, inspections, two
    grasps and places) through ``clue run --robot``: the same actions and outcome as the
    direct simulator (here every observation and result too), with the log, the report
    and the recording.

    Each run is a process of its own, as a user runs them: within one process, what ran
    before moves the sentence model's embeddings in their last bits (it embeds what it
    has not seen yet in batches), which can tip an episode either way at a threshold; so
    can the served poses' 1e-16 where a point lies exactly on a voxel face (in
    office_dana_mug a frontier differs after the first look-around, with the same
    actions and grade)."""
    from clue.app.sim_cmd import served_simulator
    from clue.bench.tasks import load_tasks

    task = "lab_hazardous_barrel"
    direct_dir, served_dir = tmp_path / "direct", tmp_path / "served"
    report, rrd = served_dir / "episode.html", served_dir / "episode.rrd"
    with served_simulator(load_tasks([task])[0].env) as url:
        runs = [_clue_run(["--task", task], direct_dir),
                _clue_run(["--task", task, "--robot", url, "--report", str(report),
                           "--rerun", str(rrd)], served_dir)]
        try:
            # A guard against a hang, not a time limit: on a shared 2-core machine under a
            # load of 20-26 the two runs took over 5 minutes (the suite's 300 s is too short).
            deadline = time.monotonic() + 840
            outs = [r.communicate(timeout=max(1.0, deadline - time.monotonic()))[0]
                    for r in runs]
        finally:
            for r in runs:
                if r.poll() is None:
                    r.kill()
                    r.wait()
    assert [r.returncode for r in runs] == [0, 0], outs
    d_records, s_records = (read_log(sorted((d / "logs").glob("*.jsonl"))[-1])
                            for d in (direct_dir, served_dir))
    d_steps, s_steps = _steps(d_records), _steps(s_records)
    assert [s["action"] for s in s_steps] == [d["action"] for d in d_steps]
    assert {"grasp", "place", "inspect"} <= {s["action"].split("(")[0] for s in s_steps}
    grade = [r for r in s_records if r["type"] == "grade"]
    assert grade == [r for r in d_records if r["type"] == "grade"] and grade[0]["success"]
    d_end, s_end = (next(r for r in rs if r["type"] == "end") for rs in (d_records, s_records))
    assert s_end["end_reason"] == d_end["end_reason"] == "answered"
    # What the policy was told is the same too, distances and times included: the served
    # robot's frames are the simulator's, its poses the same to about 1e-16 (they cross
    # /tf as quaternions), its durations the same to the nanosecond of a ROS stamp, and a
    # drive's distance, summed along the poses Nav2's feedback reports, the simulator's
    # path length (it was the straight line while the client dropped roslibpy's
    # feedback, a mapping that is no dict: 3.5 m for 3.7 on a drive with a turn).
    said = [(s["observation"], s["result"]) for s in s_steps]
    assert said == [(d["observation"], d["result"]) for d in d_steps]
    assert s_end["time_s"] == pytest.approx(d_end["time_s"], abs=1e-6)
    assert report.is_file() and "lab_hazardous_barrel" in report.read_text() and \
        rrd.stat().st_size > 10_000
    assert s_records[0]["robot"] == url


def test_a_served_simulator_of_another_scene_is_refused(served: str, tmp_path: Path) -> None:
    code, records, out = _run(["find the blue barrel", "--env", "lab", "--robot", served],
                              tmp_path)
    assert code == 1, out
    end = next(r for r in records if r["type"] == "end")
    assert "this server simulates scene 'tiny'" in end["error"]


def test_a_behaviours_frames_reach_the_sink_while_it_runs(served: str) -> None:
    """StreamsFrames: frames are handed over in order while the robot turns (the map
    grows during a drive); the outcome lists every frame and says how many the sink
    had, and the executor fuses only the rest."""
    from clue.episode.executor import Executor
    from clue.robot.base import StreamsFrames
    from clue.types import Frame

    got: list[tuple[Frame, bool]] = []
    cfg = RosRobotConfig(kind="rosbridge", url=served)
    with RosbridgeRobot(cfg) as robot:
        assert isinstance(robot, StreamsFrames)

        def sink(f: Frame) -> None:
            got.append((f, robot._running is not None))  # during the behaviour

        robot.frame_sink = sink
        out = robot.look_around()
        robot.frame_sink = None
        again = robot.look_around()
    assert out.success and len(out.frames) >= 12 and got and all(during for _, during in got)
    assert out.streamed == len(got)
    assert [id(f) for f, _ in got] == [id(f) for f in out.frames[:len(got)]]
    assert again.streamed == 0  # no sink, nothing handed over

    class Map:  # what the executor fuses
        def __init__(self) -> None:
            self.fused: list[Frame] = []

        def add_frame(self, f: Frame) -> None:
            self.fused.append(f)

    class Rec:
        def behaviour(self, o: Any) -> list[Frame]:
            return list(o.frames)

    from dataclasses import replace

    for streamed in (0, 1, len(out.frames)):
        ex = object.__new__(Executor)  # only what absorb uses
        fused = Map()
        ex.lmap, ex.rec = fused, Rec()  # type: ignore[assignment]
        ex.absorb(replace(out, streamed=streamed))
        assert [id(f) for f in fused.fused] == [id(f) for f in out.frames[streamed:]]


def test_grasps_go_to_an_operator_when_asked(served: str) -> None:
    """``robot.operator``: a person does it and says how it went."""
    asked: list[str] = []

    def person(request: str) -> tuple[bool, str]:
        asked.append(request)
        return len(asked) > 1, "" if len(asked) > 1 else "too heavy for me"

    cfg = RosRobotConfig(kind="rosbridge", url=served, operator=True)
    with RosbridgeRobot(cfg, operator=person) as robot:
        first = robot.grasp(np.array([4.5, 1.0, 0.5]))
        assert not first.success and first.reason == "too heavy for me"
        assert not robot.holding() and "(4.50, 1.00, 0.50) in the map frame" in asked[0]
        assert robot.grasp(np.array([4.5, 1.0, 0.5])).success and robot.holding()


def test_a_grasp_service_is_called_with_the_target(tmp_path: Path) -> None:
    from clue.robot.served import SimServer
    from clue.world.scene import resolve_scene

    server = SimServer(resolve_scene(TINY), port=0)
    heard: list[dict[str, Any]] = []

    def grasp(args: dict[str, Any]) -> dict[str, Any]:
        heard.append(args["target"]["point"])
        return {"success": False, "message": "the gripper is open-loop today",
                "distance_m": 0.0, "duration_s": 2.5}

    server.bridge.service("/arm/grasp", "my_arm/srv/Grasp", grasp)
    port = server.start()
    try:
        cfg = RosRobotConfig(kind="rosbridge", url=f"rosbridge://127.0.0.1:{port}",
                             grasp="/arm/grasp", grasp_type="my_arm/srv/Grasp")
        with RosbridgeRobot(cfg) as robot:
            out = robot.grasp(np.array([1.5, 2.0, 0.3]))
    finally:
        server.stop()
    assert heard == [{"x": 1.5, "y": 2.0, "z": 0.3}]
    assert (out.success, out.reason, out.duration_s) == (False, "the gripper is open-loop "
                                                         "today", 2.5)


def test_compressed_camera_topics_make_frames_on_a_live_robot() -> None:
    from clue.ros.images import compressed_depth_png, compressed_png
    from clue.ros.msgs import camera_info_msg, header, transform_msg
    from clue.types import Intrinsics

    k = Intrinsics.from_fov(64, 48, 90.0)
    cam = np.eye(4)
    cam[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    cam[2, 3] = 1.0
    robot_side = BridgeServer(port=0)
    for topic, t in (("/tf", "tf2_msgs/msg/TFMessage"),
                     ("/cam/info", "sensor_msgs/msg/CameraInfo")):
        robot_side.advertise(topic, t, latch=True)
    robot_side.publish("/tf", {"transforms": [
        transform_msg("map", "base_link", 10**9, np.eye(4)),
        transform_msg("base_link", "cam_optical", 10**9, cam)]})
    robot_side.publish("/cam/info", camera_info_msg(k, 10**9, "cam_optical"))
    port = robot_side.start()
    rgb = np.zeros((48, 64, 3), np.uint8)
    rgb[:, :20] = (250, 10, 10)
    depth = np.full((48, 64), 2.0, np.float32)
    cfg = RosRobotConfig(kind="rosbridge", url=f"rosbridge://127.0.0.1:{port}",
                         color_topic="/cam/image/compressed",
                         depth_topic="/cam/depth/compressedDepth", info_topic="/cam/info")
    try:
        with RosbridgeRobot(cfg) as robot:
            time.sleep(0.3)
            for topic, fmt, data in (
                    ("/cam/image/compressed", "png", compressed_png(rgb)),
                    ("/cam/depth/compressedDepth", "32FC1; compressedDepth png",
                     compressed_depth_png(depth))):
                robot_side.publish(topic, {"header": header(10**9, "cam_optical"),
                                           "format": fmt,
                                           "data": base64.b64encode(data).decode()})
            frame = robot.capture()
    finally:
        robot_side.stop()
    assert (frame.rgb == rgb).all() and np.allclose(frame.depth, 2.0, atol=1e-3)
    assert np.allclose(frame.cam_to_world, cam) and frame.intrinsics == k
