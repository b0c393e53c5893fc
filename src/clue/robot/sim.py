"""A kinematic simulated robot: A* navigation, frames along the way, and manipulation
that can fail the way real manipulation does (out of reach, occluded, not graspable)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely import Point
from shapely.affinity import translate

from clue.planning.astar import path_length, plan_path
from clue.planning.grid import OCCUPIED
from clue.types import ROBOT_RADIUS, Frame, Outcome, Pose2D
from clue.world.sim import AT_HEIGHT, SimWorld, height_gap


@dataclass(frozen=True)
class RobotConfig:
    radius: float = ROBOT_RADIUS
    speed: float = 1.0  # m/s walking speed
    turn_rate: float = math.radians(60)  # rad/s
    frame_every_m: float = 0.5
    frame_every_rad: float = math.radians(15)
    look_around_step_rad: float = math.radians(30)
    max_pitch: float = math.radians(50)  # how far the camera can look down
    arm_reach: float = 1.1  # from the robot centre to the nearest point of the object
    approach_max: float = 2.0  # a grasp steps in by itself when the object is this close
    grasp_s: float = 10.0
    place_s: float = 8.0


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class SimRobot:
    """Implements :class:`clue.robot.base.Robot` in a :class:`SimWorld`."""

    def __init__(self, world: SimWorld, config: RobotConfig | None = None,
                 start: Pose2D | None = None) -> None:
        self.world = world
        self.config = config or RobotConfig()
        s = world.scene.robot_start
        self._pose = start or Pose2D(s.x, s.y, math.radians(s.yaw_deg))
        self.clock = 0.0  # simulated seconds since the episode began
        self._blocked_cache: tuple[int, NDArray[np.bool_]] | None = None
        # Told of every pose the robot passes through (the served simulator's feedback).
        self.moved: Callable[[Pose2D], None] | None = None

    # ------------------------------------------------------------------ sensing

    def pose(self) -> Pose2D:
        return self._pose

    def capture(self) -> Frame:
        return self.world.render(self._pose, timestamp=self.clock)

    def holding(self) -> bool:
        return self.world.held is not None

    def _blocked(self) -> NDArray[np.bool_]:
        grid = self.world.occupancy()
        if self._blocked_cache is None or self._blocked_cache[0] != id(grid):
            self._blocked_cache = (id(grid), grid.inflated(self.config.radius))
        return self._blocked_cache[1]

    def _set_pose(self, pose: Pose2D) -> None:
        self._pose = pose
        self._carry()
        if self.moved is not None:
            self.moved(pose)

    def _carry(self) -> None:
        """A held object rides behind the camera, out of its field of view."""
        if self.world.held is None:
            return
        name = self.world.held
        o = self.world.scene.by_name[name]
        back = 0.25 + math.hypot(*shapely.bounds(shapely.union_all(
            [p.footprint() for p in o.parts()]))[2:4])
        p = self._pose
        pos = np.array([p.x - back * math.cos(p.yaw), p.y - back * math.sin(p.yaw), 0.4])
        self.world.move_object(name, pos, p.yaw)

    def _turn_to(self, yaw: float, frames: list[Frame]) -> float:
        """Turn in place, capturing a frame every ``frame_every_rad``; returns seconds."""
        delta = _wrap(yaw - self._pose.yaw)
        steps = int(abs(delta) // self.config.frame_every_rad)
        for _ in range(steps):
            a = self._pose.yaw + math.copysign(self.config.frame_every_rad, delta)
            self._set_pose(Pose2D(self._pose.x, self._pose.y, a))
            self.clock += self.config.frame_every_rad / self.config.turn_rate
            frames.append(self.capture())
        rest = _wrap(yaw - self._pose.yaw)
        self._set_pose(Pose2D(self._pose.x, self._pose.y, yaw))
        self.clock += abs(rest) / self.config.turn_rate
        return abs(delta) / self.config.turn_rate

    # ------------------------------------------------------------------ behaviours

    def look_around(self) -> Outcome:
        frames = [self.capture()]
        t0 = self.clock
        step = self.config.look_around_step_rad
        for _ in range(round(2 * math.pi / step) - 1):
            self._set_pose(Pose2D(self._pose.x, self._pose.y, _wrap(self._pose.yaw + step)))
            self.clock += step / self.config.turn_rate
            frames.append(self.capture())
        self.clock += step / self.config.turn_rate
        self._set_pose(Pose2D(self._pose.x, self._pose.y, _wrap(self._pose.yaw + step)))
        return Outcome("look_around", True, distance_m=0.0, duration_s=self.clock - t0,
                       frames=frames)

    def face(self, xy: NDArray[np.float64]) -> Outcome:
        """Turn towards a point; given (x, y, z), also tilt the camera down to it (the
        last frame is taken looking at it, as for an inspection)."""
        frames: list[Frame] = []
        t0 = self.clock
        dx, dy = float(xy[0]) - self._pose.x, float(xy[1]) - self._pose.y
        self._turn_to(math.atan2(dy, dx), frames)
        pitch = 0.0
        if len(xy) > 2:
            drop = self.world.camera_config.mount_height - float(xy[2])
            pitch = min(max(math.atan2(drop, max(math.hypot(dx, dy), 1e-3)), 0.0),
                        self.config.max_pitch)
        frames.append(self.world.render(self._pose, timestamp=self.clock, pitch=pitch))
        return Outcome("face", True, duration_s=self.clock - t0, frames=frames)

    def plan(self, xy: NDArray[np.float64]) -> tuple[list[NDArray[np.float64]] | None, str]:
        """The path :meth:`goto` would drive to ``xy`` (start and goal included), or None
        and why there is none."""
        goal = np.asarray(xy, dtype=np.float64)[:2]
        grid = self.world.occupancy()
        blocked = self._blocked()
        if not grid.inside(grid.to_cell(goal)):
            return None, "the goal is outside the map"
        if grid.value_at(goal) == OCCUPIED:
            return None, "the goal is inside an obstacle"
        if blocked[grid.to_cell(goal)]:
            return None, "the goal is too close to an obstacle for the robot to stand there"
        path = plan_path(grid, blocked, self._pose.xy, goal)
        if path is None:
            return None, "no path to the goal (unreachable)"
        return path, ""

    def goto(self, xy: NDArray[np.float64], face: NDArray[np.float64] | None = None) -> Outcome:
        goal = np.asarray(xy, dtype=np.float64)[:2]
        name = f"goto({goal[0]:.2f}, {goal[1]:.2f})"
        path, why = self.plan(goal)
        if path is None:
            return Outcome(name, False, reason=why)
        frames: list[Frame] = []
        t0 = self.clock
        since_frame = 0.0
        for a, b in itertools.pairwise(path):
            seg = b - a
            length = float(np.linalg.norm(seg))
            if length < 1e-6:
                continue
            self._turn_to(math.atan2(seg[1], seg[0]), frames)
            done = 0.0
            while done < length:
                step = min(self.config.frame_every_m - since_frame, length - done)
                done += step
                since_frame += step
                p = a + seg * (done / length)
                self._set_pose(Pose2D(float(p[0]), float(p[1]), self._pose.yaw))
                self.clock += step / self.config.speed
                if since_frame >= self.config.frame_every_m - 1e-9:
                    frames.append(self.capture())
                    since_frame = 0.0
        if face is not None:
            f = np.asarray(face, dtype=np.float64)
            if np.linalg.norm(f[:2] - self._pose.xy) > 1e-3:
                self._turn_to(math.atan2(f[1] - self._pose.y, f[0] - self._pose.x), frames)
        frames.append(self.capture())
        return Outcome(name, True, distance_m=path_length(path), duration_s=self.clock - t0,
                       frames=frames)

    def _grasp_target(self, point: NDArray[np.float64]) -> str | None:
        """What a gripper closing at ``point`` (x, y[, z]) would get: something it can
        lift, at the point's height when it has one (the jar on the bottom shelf, not
        the bottle above it), the outermost first (a tarp before the barrel under it, a
        mug before its table), then the nearest (of two pens side by side)."""
        pt = Point(float(point[0]), float(point[1]))
        z = float(point[2]) if len(point) > 2 else None
        cands = []
        for o in self.world.scene.objects:
            if o.name == self.world.held:
                continue
            d = pt.distance(self.world.footprint(o.name))
            # the hand closes within a small radius; it finds something it can lift
            # a little further than something it cannot
            if d <= (0.45 if o.graspable else 0.3):
                base = float(self.world.object_position(o.name)[2])
                top = base + o.height
                off = 0.0 if z is None else height_gap(z, base, top)
                # a hand closing there takes what it can lift, the outermost first
                cands.append((not o.graspable, d > 0.05, off > AT_HEIGHT, -top, d, o.name))
        return min(cands)[-1] if cands else None

    def _resting_on(self, name: str) -> list[str]:
        """Objects that rest on top of ``name``: their footprint overlaps its own and they
        start where its top is (not a pen lying beside it at the same height, nor a
        bottle on the shelf board above a jar)."""
        fp = self.world.footprint(name)
        top = float(self.world.object_position(name)[2]) + self.world.scene.by_name[name].height
        tol = min(0.02, 0.5 * self.world.scene.by_name[name].height)
        return [x.name for x in self.world.scene.objects
                if x.name not in (name, self.world.held)
                and top - tol <= float(self.world.object_position(x.name)[2]) <= top + 0.05
                and self.world.footprint(x.name).intersection(fp).area > 1e-4]

    def grasp(self, target: NDArray[np.float64]) -> Outcome:
        t = np.asarray(target, dtype=np.float64)
        name = f"grasp({t[0]:.2f}, {t[1]:.2f})"
        if self.world.held is not None:
            return Outcome(name, False, reason="already holding something; place it first")
        obj = self._grasp_target(t)
        if obj is None:
            return Outcome(name, False, reason="there is nothing to grasp at that location")
        o = self.world.scene.by_name[obj]
        fp = self.world.footprint(obj)
        dist = Point(*self._pose.xy).distance(fp)
        t0 = self.clock
        frames: list[Frame] = []
        travelled = 0.0
        if dist > self.config.arm_reach:
            # Like Spot's grasp behaviour, step in when the object is just out of reach.
            approach = self._approach(fp) if dist <= self.config.approach_max else None
            if approach is None:
                return Outcome(name, False,
                               reason=f"the object is out of reach ({dist:.1f} m away, "
                                      f"reach is {self.config.arm_reach:.1f} m); go closer first")
            out = self.goto(approach, face=np.asarray(fp.centroid.coords[0]))
            frames += out.frames
            travelled = out.distance_m
            if not out.success:
                return Outcome(name, False, reason=f"could not step in to reach it: {out.reason}",
                               distance_m=travelled, duration_s=self.clock - t0, frames=frames)
        if not o.graspable:
            return Outcome(name, False, reason="the object there cannot be grasped "
                                               "(too large or fixed)")
        cover = self.world.truth.covered_by(obj)
        if cover is not None:
            return Outcome(name, False, reason="the object is covered by something; "
                                               "remove what covers it first")
        on_top = self._resting_on(obj)
        if on_top:
            return Outcome(name, False, reason="something rests on top of the object")
        self.world.held = obj
        self.world.occupancy()  # rebuilt without the held object
        self._carry()
        self.clock += self.config.grasp_s
        return Outcome(name, True, distance_m=travelled, duration_s=self.clock - t0,
                       reason="holding the object now", frames=[*frames, self.capture()])

    def _approach(self, footprint: shapely.Geometry) -> NDArray[np.float64] | None:
        """The nearest reachable standing point within arm's reach of a footprint."""
        grid = self.world.occupancy()
        blocked = self._blocked()
        c = np.asarray(footprint.centroid.coords[0])
        r = self.config.arm_reach - 0.1
        best: tuple[float, NDArray[np.float64]] | None = None
        for ang in np.linspace(0, 2 * np.pi, 24, endpoint=False):
            for extra in np.arange(0.0, 1.0, grid.resolution):
                q = c + (extra + 0.3) * np.array([np.cos(ang), np.sin(ang)])
                cell = grid.to_cell(q)
                if not grid.inside(cell) or blocked[cell]:
                    continue
                if Point(*q).distance(footprint) > r:
                    break
                d = float(np.linalg.norm(q - self._pose.xy))
                if best is None or d < best[0]:
                    best = (d, q)
                break
        return None if best is None else best[1]

    def place(self, target: NDArray[np.float64]) -> Outcome:
        t = np.asarray(target, dtype=np.float64)
        name = f"place({t[0]:.2f}, {t[1]:.2f})"
        held = self.world.held
        if held is None:
            return Outcome(name, False, reason="not holding anything")
        dist = float(np.linalg.norm(t[:2] - self._pose.xy))
        if dist > self.config.arm_reach + 0.6:
            return Outcome(name, False, reason=f"the spot is out of reach ({dist:.1f} m away); "
                                               "go closer first")
        o = self.world.scene.by_name[held]
        local = shapely.union_all([p.footprint() for p in o.parts()])
        yaw = self._pose.yaw
        fp = translate(shapely.affinity.rotate(local, yaw, origin=(0, 0), use_radians=True),
                       float(t[0]), float(t[1]))
        robot = Point(*self._pose.xy).buffer(self.config.radius)
        if fp.intersects(robot):
            return Outcome(name, False, reason="the spot is where the robot stands")
        x0, y0, x1, y1 = self.world.scene.bounds
        if not shapely.box(x0, y0, x1, y1).contains(fp):
            return Outcome(name, False, reason="the spot is outside the map")
        if any(fp.intersects(w.footprint()) for w in self.world.scene.walls):
            return Outcome(name, False, reason="the spot is blocked by a wall")
        # Standing on a supporting surface, or on the floor; anything else is in the way.
        base = 0.0
        for x in self.world.scene.objects:
            if x.name == held:
                continue
            xfp = self.world.footprint(x.name)
            if not fp.intersects(xfp):
                continue
            if x.supports and xfp.contains(fp.centroid):
                base = max(base, self.world.object_position(x.name)[2] + x.height)
            else:
                return Outcome(name, False, reason="the spot is occupied by another object")
        t0 = self.clock
        self.world.held = None
        self.world.move_object(held, np.array([t[0], t[1], base]), yaw)
        self.clock += self.config.place_s
        return Outcome(name, True, duration_s=self.clock - t0, frames=[self.capture()])
