"""The simulated world: rendering geometry, instance ids, navigation, manipulation."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from clue.robot.sim import SimRobot
from clue.types import Pose2D
from clue.world.scene import load_scene
from clue.world.sim import SimWorld

TINY = Path(__file__).parent / "data" / "tiny.yaml"


@pytest.fixture()
def world() -> SimWorld:
    w = SimWorld(load_scene(TINY))
    yield w
    w.close()


def test_depth_is_metric_against_known_wall(world: SimWorld) -> None:
    # Facing +x from x=1: the east wall's inner face is at x = 6 - 0.075.
    f = world.render(Pose2D(1.0, 2.0, 0.0))
    h, w = f.depth.shape
    assert f.depth[h // 2, w // 2] == pytest.approx(4.925, abs=0.01)
    # Depth is z-depth: the same wall 20 px off-centre is at the same depth.
    assert f.depth[h // 2 - 20, w // 2] == pytest.approx(4.925, abs=0.01)
    # Back-projection puts the centre pixel on the wall plane, 1 m up.
    pts, idx = f.points_world()
    centre = np.nonzero(idx == (h // 2) * w + w // 2)[0][0]
    assert pts[centre] == pytest.approx([5.925, 2.0, 1.0], abs=0.02)


def test_floor_depth_matches_camera_height(world: SimWorld) -> None:
    f = world.render(Pose2D(1.0, 2.0, 0.0))
    k = f.intrinsics
    v = f.depth.shape[0] - 5
    # A floor pixel at row v is seen at z-depth h * fy / (v - cy) for a level camera.
    expected = 1.0 * k.fy / (v - k.cy)
    assert f.depth[v, k.width // 2] == pytest.approx(expected, rel=0.02)


def test_instance_ids_map_back_to_object_names(world: SimWorld) -> None:
    names = world.truth.instance_names
    # Look straight at barrel_1 at (4.5, 1.0) from 2.5 m.
    f = world.render(Pose2D(2.0, 1.0, 0.0))
    assert f.instance is not None
    centre = int(f.instance[f.depth.shape[0] // 2 + 30, f.depth.shape[1] // 2])
    assert names[centre] == "barrel_1"
    assert world.truth.instance_appearance[centre] == "blue plastic barrel"
    assert names[int(f.instance[-1, 0])] == "floor"
    visible = {names[i] for i in np.unique(f.instance) if i >= 0}
    assert "barrel_2" not in visible  # hidden under the tarp


def test_goto_reaches_goal_and_captures_frames(world: SimWorld) -> None:
    robot = SimRobot(world)
    out = robot.goto(np.array([3.0, 3.3]), face=np.array([4.5, 3.0]))
    assert out.success, out.reason
    assert robot.pose().xy == pytest.approx([3.0, 3.3])
    assert out.distance_m >= math.dist((1.0, 2.0), (3.0, 3.3)) - 1e-6
    assert out.duration_s >= out.distance_m / robot.config.speed
    # a frame every ~0.5 m plus turns plus the final one
    assert len(out.frames) >= int(out.distance_m / 0.5)


def test_goto_failures_say_why(world: SimWorld) -> None:
    robot = SimRobot(world)
    inside = robot.goto(np.array([4.5, 1.0]))
    assert not inside.success and "obstacle" in inside.reason
    outside = robot.goto(np.array([9.0, 1.0]))
    assert not outside.success and "outside" in outside.reason
    assert robot.pose().xy == pytest.approx([1.0, 2.0])  # did not move


def test_goto_unreachable_goal(tmp_path: Path) -> None:
    # A closed inner room: its inside is free but cannot be reached from the start.
    text = TINY.read_text().replace(
        "areas:",
        "  - {from: [3.2, 1.6], to: [3.2, 3.8]}\n  - {from: [3.2, 3.8], to: [5.9, 3.8]}\n"
        "  - {from: [5.9, 3.8], to: [5.9, 1.6]}\n  - {from: [5.9, 1.6], to: [3.2, 1.6]}\nareas:")
    p = tmp_path / "closed.yaml"
    p.write_text(text)
    with SimWorld(load_scene(p)) as w:
        out = SimRobot(w).goto(np.array([3.7, 2.2]))
    assert not out.success and "unreachable" in out.reason


def test_grasp_failure_modes(world: SimWorld) -> None:
    robot = SimRobot(world)
    far = robot.grasp(np.array([2.5, 0.6]))  # the mug, 2 m away
    assert not far.success and "reach" in far.reason
    assert robot.goto(np.array([3.8, 1.0])).success
    fixed = robot.grasp(np.array([4.5, 1.0]))  # barrel_1 is not graspable
    assert not fixed.success and "cannot be grasped" in fixed.reason
    nothing = robot.grasp(np.array([3.8, 2.0]))
    assert not nothing.success and "nothing" in nothing.reason
    assert not robot.place(np.array([3.0, 2.0])).success  # holding nothing


def test_grasp_covered_object_fails_until_cover_lifted(world: SimWorld) -> None:
    robot = SimRobot(world)
    assert robot.goto(np.array([3.6, 3.0]), face=np.array([4.5, 3.0])).success
    assert world.truth.covered_by("barrel_2") == "tarp_1"
    # The gripper closing at the barrel's location gets the tarp on top of it.
    out = robot.grasp(np.array([4.5, 3.0]))
    assert out.success and world.truth.held_object() == "tarp_1"
    assert world.truth.covered_by("barrel_2") is None
    again = robot.grasp(np.array([4.5, 3.0]))
    assert not again.success and "already holding" in again.reason


def test_lifting_occluder_reveals_what_it_covers(world: SimWorld) -> None:
    robot = SimRobot(world)
    names = world.truth.instance_names
    assert robot.goto(np.array([3.2, 3.0]), face=np.array([4.5, 3.0])).success
    before = {names[i] for i in np.unique(robot.capture().instance) if i >= 0}
    assert "tarp_1" in before and "barrel_2" not in before
    assert robot.grasp(np.array([4.5, 3.0])).success
    after = {names[i] for i in np.unique(robot.capture().instance) if i >= 0}
    assert "barrel_2" in after and "tarp_1" not in after  # carried out of view
    # put it down beside the robot; it stays there and the barrel stays uncovered
    placed = robot.place(np.array([3.2, 2.0]))
    assert placed.success, placed.reason
    assert world.object_position("tarp_1")[:2] == pytest.approx([3.2, 2.0])
    assert world.truth.covered_by("barrel_2") is None


def test_held_object_moves_with_robot(world: SimWorld) -> None:
    robot = SimRobot(world)
    assert robot.goto(np.array([2.5, 1.45]), face=np.array([2.5, 0.6])).success
    assert robot.grasp(np.array([2.5, 0.6])).success  # the mug on the table
    assert robot.goto(np.array([1.0, 3.0])).success
    assert np.linalg.norm(world.object_position("mug_1")[:2] - robot.pose().xy) < 1.0
    # place it on the table: it stands on the table top
    assert robot.goto(np.array([2.2, 1.5]), face=np.array([2.2, 0.6])).success
    out = robot.place(np.array([2.2, 0.6]))
    assert out.success, out.reason
    assert world.object_position("mug_1")[2] == pytest.approx(0.75)
    assert world.truth.object_near(np.array([2.2, 0.6])) == "mug_1"


def test_object_near_prefers_the_specific_referent(world: SimWorld) -> None:
    assert world.truth.object_near(np.array([4.5, 3.0])) == "barrel_2"  # not the tarp
    assert world.truth.object_near(np.array([4.5, 1.6])) == "barrel_1"
    assert world.truth.object_near(np.array([1.0, 2.0]), radius=0.5) is None


def test_look_around_covers_360_degrees(world: SimWorld) -> None:
    robot = SimRobot(world)
    out = robot.look_around()
    yaws = []
    for f in out.frames:
        fwd = f.cam_to_world[:3, 2]
        yaws.append(math.atan2(fwd[1], fwd[0]))
    gaps = np.diff(np.sort(np.mod(yaws, 2 * math.pi)))
    assert len(out.frames) == 12 and gaps.max() < math.radians(45)
    assert robot.pose().yaw == pytest.approx(0.0, abs=1e-6)


def test_where_a_lifted_cover_lay_the_uncovered_object_is_meant(world: SimWorld) -> None:
    """A node made where a tarp lay (after it was lifted) refers to the barrel that was
    under it, not to the tarp, now elsewhere, whose old footprint holds the point."""
    robot = SimRobot(world)
    assert robot.goto(np.array([3.2, 3.0]), face=np.array([4.5, 3.0])).success
    assert robot.grasp(np.array([4.5, 3.0])).success
    assert robot.place(np.array([3.2, 2.0])).success
    x0 = world.footprint("barrel_2").bounds[0]
    edge = np.array([x0 - 0.1, 3.0])  # just off the barrel, inside where the tarp lay
    assert world.truth.object_near(edge) == "barrel_2"


SHELF_AND_PENS = """
  - name: shelf_1
    category: shelving unit
    shape:
      type: composite
      parts:
        - {type: box, size: [0.8, 0.4, 0.03], offset: [0, 0, 0.1]}
        - {type: box, size: [0.8, 0.4, 0.03], offset: [0, 0, 0.9]}
    pose: {x: 1.5, y: 3.6}
    color: grey
    appearance: grey steel shelving unit
    supports: true
  - name: jar_1
    category: jar
    shape: {type: cylinder, radius: 0.06, height: 0.15}
    pose: {x: 1.5, y: 3.6, z: 0.13}
    on: shelf_1
    color: white
    appearance: white plastic jar
    graspable: true
    movable: true
  - name: bottle_1
    category: bottle
    shape: {type: cylinder, radius: 0.04, height: 0.2}
    pose: {x: 1.5, y: 3.6, z: 0.93}
    on: shelf_1
    color: brown
    appearance: brown glass bottle
    graspable: true
    movable: true
  - &pen
    name: pen_1
    category: pen
    shape: {type: box, size: [0.14, 0.02, 0.02]}
    pose: {x: 2.3, y: 0.6}
    on: table_1
    color: black
    appearance: black marker pen
    graspable: true
    movable: true
  - {<<: *pen, name: pen_2, pose: {x: 2.3, y: 0.7}}
"""


@pytest.fixture()
def shelf_world(tmp_path: Path) -> SimWorld:
    p = tmp_path / "shelf.yaml"
    p.write_text(TINY.read_text() + SHELF_AND_PENS)
    w = SimWorld(load_scene(p))
    yield w
    w.close()


def test_grasp_takes_the_thing_at_the_aimed_height(shelf_world: SimWorld) -> None:
    robot = SimRobot(shelf_world)
    assert robot.goto(np.array([1.5, 2.6])).success
    # The jar on the bottom shelf, not the bottle on the shelf right above it.
    out = robot.grasp(np.array([1.5, 3.6, 0.2]))
    assert out.success and shelf_world.truth.held_object() == "jar_1", out.reason


def test_a_pen_lying_beside_another_does_not_rest_on_it(shelf_world: SimWorld) -> None:
    robot = SimRobot(shelf_world)
    assert robot.goto(np.array([2.3, 1.5])).success
    out = robot.grasp(np.array([2.3, 0.7, 0.75]))
    assert out.success and shelf_world.truth.held_object() == "pen_2", out.reason


def test_what_rests_on_an_object_overlaps_it_from_above(shelf_world: SimWorld) -> None:
    robot = SimRobot(shelf_world)
    assert set(robot._resting_on("table_1")) == {"mug_1", "pen_1", "pen_2"}
    assert robot._resting_on("shelf_1") == ["bottle_1"]  # the jar is inside, on its board
    assert robot._resting_on("pen_1") == []


def test_a_referent_resolves_at_its_height(shelf_world: SimWorld) -> None:
    truth = shelf_world.truth
    assert truth.object_near(np.array([1.5, 3.6]), z=0.2) == "jar_1"
    assert truth.object_near(np.array([1.5, 3.6]), z=1.0) == "bottle_1"
    # without a height, the smallest footprint as before
    assert truth.object_near(np.array([1.5, 3.6])) == "bottle_1"


def test_a_world_dropped_unclosed_leaves_another_world_s_camera_working() -> None:
    """Freed by the garbage collector, a camera's GL objects once went in whichever
    context was current: another world's framebuffer with them, whose pictures then
    stopped changing."""
    import gc

    scene = load_scene(TINY)
    dropped = SimWorld(scene)
    dropped.render(Pose2D(1.0, 2.0, 0.0))
    kept = SimWorld(scene)
    east = kept.render(Pose2D(1.0, 2.0, 0.0)).rgb
    del dropped
    gc.collect()
    west = kept.render(Pose2D(1.0, 2.0, math.pi)).rgb
    fresh = SimWorld(scene)
    assert not np.array_equal(west, east)
    assert np.array_equal(west, fresh.render(Pose2D(1.0, 2.0, math.pi)).rgb)
    kept.close()
    fresh.close()


def test_a_camera_dropped_away_from_its_context_s_thread_neither_raises_nor_frees() -> None:
    """A camera whose context is current on another thread (a served simulator renders on
    its own) cannot be freed from this one: its destructor once raised EGL_BAD_ACCESS."""
    import gc
    import sys
    import threading

    world = SimWorld(load_scene(TINY))
    t = threading.Thread(target=world.render, args=(Pose2D(1.0, 2.0, 0.0),))
    t.start()
    t.join()
    seen: list[object] = []
    old = sys.unraisablehook
    sys.unraisablehook = seen.append
    try:
        del world
        gc.collect()
    finally:
        sys.unraisablehook = old
    assert seen == []
