"""The closed loop of Algorithm 1: ``h_i, a_i = π(o_{i-1}, h_{i-1}, ℓ)``, then grounding
or execution makes ``o_i``, until ``answer`` or the budget N runs out.

The runner owns the observation graph and turns everything that happens into graph ops:
map-query candidates become ``object`` nodes with viewpoint ``region`` nodes, frontiers
of explored space become regions the policy can drive to, VLM replies update
descriptions (quoted, as data). It also does the physical part of the paper's grounding
check (is a region reachable on the map's grid, is an object within reach), on top of
the graph-level check of :func:`clue.policy.actions.validate_against_graph`.

The runner sees the robot only through :class:`clue.robot.base.Robot`, the world only
through frames fused into the :class:`LanguageMap`, and never the simulator's truth:
grading happens outside, on the :class:`EpisodeResult`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.episode_log import EpisodeLog
from clue.graph import Graph, quote_scene_text, slug
from clue.grounding import ground
from clue.llm.base import Usage
from clue.mapping.frontiers import find_frontiers
from clue.mapping.language_map import LanguageMap
from clue.planning.astar import astar
from clue.planning.grid import OCCUPIED
from clue.policy.actions import (
    Action,
    Answer,
    Goto,
    Grasp,
    Inspect,
    Place,
    Query,
    validate_against_graph,
)
from clue.policy.base import Policy, PolicyError, PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.prompts import Observation
from clue.robot.base import Robot
from clue.types import Outcome
from clue.vlm.base import VLM


@dataclass(frozen=True)
class EpisodeConfig:
    budget: int = 20  # N: actions, rejected ones included
    inspect_s: float = 3.0  # simulated seconds to point the camera and ask the VLM
    grasp_range: float = 2.4  # robot to object node beyond which a grasp is rejected
    place_range: float = 2.0  # robot to target node beyond which a place is rejected
    merge_radius: float = 0.6  # a new candidate this close to a node of its concept merges
    max_frontiers: int = 4
    min_frontier_cells: int = 6
    look_around_first: bool = True  # Alg. 1 starts from an empty map; look before acting


@dataclass
class StepRecord:
    step: int
    observation: str
    action: str
    rejected: bool
    result: str
    hypothesis: dict[str, Any]
    prompt: list[dict[str, str]]
    reply: str
    notes: list[str]
    llm_calls: int
    llm_usage: dict[str, Any]
    vlm_usage: dict[str, Any] | None
    behaviour_s: float
    robot_xy: tuple[float, float]
    wall_s: float


@dataclass
class EpisodeResult:
    task: str
    policy: str
    answered: bool = False
    answer_text: str = ""
    answer_nodes: list[str] = field(default_factory=list)
    answer_points: list[tuple[float, float]] = field(default_factory=list)
    actions: int = 0
    behaviour_time_s: float = 0.0
    model_time_s: float = 0.0
    wall_time_s: float = 0.0
    llm_calls: int = 0
    llm_tokens: int = 0
    llm_tokens_estimated: bool = False
    vlm_calls: int = 0
    vlm_tokens: int = 0
    vlm_tokens_estimated: bool = False
    error: str | None = None
    end_reason: str = ""
    trajectory: list[tuple[float, float]] = field(default_factory=list)
    inspected: list[str] = field(default_factory=list)
    final_hypothesis: dict[str, Any] = field(default_factory=dict)
    final_graph: dict[str, Any] = field(default_factory=dict)
    steps: list[StepRecord] = field(default_factory=list)

    @property
    def time_s(self) -> float:
        """The paper's "Time": behaviours plus waiting for models."""
        return self.behaviour_time_s + self.model_time_s

    def summary(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("steps")
        d["time_s"] = self.time_s
        return d


class Episode:
    """One task, one robot, one policy: run it with :meth:`run`."""

    def __init__(self, task: str, robot: Robot, lmap: LanguageMap, policy: Policy, vlm: VLM,
                 config: EpisodeConfig | None = None, log: EpisodeLog | None = None,
                 on_step: Callable[[StepRecord], None] | None = None) -> None:
        self.task = task
        self.robot = robot
        self.lmap = lmap
        self.policy = policy
        self.vlm = vlm
        self.config = config or EpisodeConfig()
        self.log = log
        self.on_step = on_step
        self.graph = Graph()
        self.result = EpisodeResult(task=task, policy=policy.name)
        self._tour: list[str] | None = None
        self._tour_len: float | None = None
        self._concept_of: dict[str, str] = {}  # object node -> concept stem it came from
        self._frontiers: list[str] = []
        self._drop_spots: list[str] = []
        self._inspections: dict[str, str] = {}  # object node -> latest VLM reply
        self._height: dict[str, float] = {}  # object node -> centroid height from the map

    # ------------------------------------------------------------------ run

    def run(self) -> EpisodeResult:
        t_wall = time.perf_counter()
        res = self.result
        self.policy.reset(self.task)
        if self.log:
            self.log.write({"type": "start", "task": self.task, "policy": self.policy.name,
                            "budget": self.config.budget})
        last_action, last_result, rejected = "", "", False
        if self.config.look_around_first:
            out = self.robot.look_around()
            self._absorb(out)
            last_result = f"initial look-around: {out.summary()}"
        p = self.robot.pose()
        self.graph.add_region("start", (p.x, p.y), "where the robot started; free space")
        self._update_robot()
        self._update_frontiers()
        hyp = Hypothesis.empty()
        for i in range(1, self.config.budget + 1):
            obs = Observation(step=i, budget=self.config.budget,
                              graph_state=self.graph.render_state(),
                              ops=self.graph.flush_ops(), last_action=last_action,
                              result=last_result, rejected=rejected,
                              tour_hint=self._tour, tour_length_m=self._tour_len).render()
            self._tour, self._tour_len = None, None
            t0 = time.perf_counter()
            try:
                step = self.policy.step(obs, hyp, self.task)
            except PolicyError as e:
                self._count_llm(e.usage, e.calls)
                res.error = f"policy output invalid after re-asks: {e}"
                res.end_reason = "policy error"
                self._record(i, obs, None, str(e), True, e.usage, e.calls, e.prompt, e.reply,
                             e.notes, None, 0.0, time.perf_counter() - t0)
                break
            self._count_llm(step.usage, step.calls)
            hyp = step.hypothesis
            res.actions += 1
            clock0 = res.behaviour_time_s
            vlm_usage: Usage | None = None
            rejection = validate_against_graph(step.action, self.graph) or \
                self._physical_check(step.action)
            if rejection is not None:
                last_result, rejected = rejection, True
            else:
                rejected = False
                last_result, vlm_usage = self._execute(step.action)
            last_action = str(step.action)
            self._record(i, obs, step, last_result, rejected, step.usage, step.calls,
                         step.prompt, step.reply, step.notes, vlm_usage,
                         res.behaviour_time_s - clock0, time.perf_counter() - t0)
            if isinstance(step.action, Answer) and not rejected:
                res.answered = True
                res.end_reason = "answered"
                break
        else:
            res.end_reason = "budget exhausted"
        res.final_hypothesis = hyp.model_dump()
        res.final_graph = self.graph.to_dict()
        res.wall_time_s = time.perf_counter() - t_wall
        if self.log:
            self.log.write({"type": "end", **res.summary()})
        return res

    # ------------------------------------------------------------------ bookkeeping

    def _count_llm(self, usage: Usage, calls: int) -> None:
        r = self.result
        r.llm_calls += calls
        r.llm_tokens += usage.total_tokens
        r.llm_tokens_estimated |= usage.estimated and calls > 0
        r.model_time_s += usage.latency_s

    def _record(self, i: int, obs: str, step: PolicyStep | None, result: str, rejected: bool,
                usage: Usage, calls: int, prompt: list[Any], reply: str, notes: list[str],
                vlm_usage: Usage | None, behaviour_s: float, wall_s: float) -> None:
        p = self.robot.pose()
        rec = StepRecord(
            step=i, observation=obs, action=str(step.action) if step else "(none)",
            rejected=rejected, result=result,
            hypothesis=step.hypothesis.model_dump() if step else {},
            prompt=[{"role": m.role, "content": m.content} for m in prompt], reply=reply,
            notes=list(notes), llm_calls=calls, llm_usage=asdict(usage),
            vlm_usage=asdict(vlm_usage) if vlm_usage else None, behaviour_s=behaviour_s,
            robot_xy=(round(p.x, 3), round(p.y, 3)), wall_s=wall_s)
        self.result.steps.append(rec)
        if self.log:
            self.log.write({"type": "step", **asdict(rec)})
        if self.on_step:
            self.on_step(rec)

    def _absorb(self, out: Outcome) -> None:
        """Time, trajectory and map growth from a behaviour's outcome."""
        self.result.behaviour_time_s += out.duration_s
        for f in out.frames:
            self.lmap.add_frame(f)
            xy = (round(float(f.cam_to_world[0, 3]), 2), round(float(f.cam_to_world[1, 3]), 2))
            if not self.result.trajectory or self.result.trajectory[-1] != xy:
                self.result.trajectory.append(xy)

    def _update_robot(self, arrived_at: str | None = None) -> None:
        """The robot's graph state: the region it just drove to, else the region node
        it stands on (if any)."""
        p = self.robot.pose()
        near = [n.name for n in self.graph.regions() if math.dist(n.xy, (p.x, p.y)) < 0.3]
        current = self.graph.robot.region
        region = (arrived_at if arrived_at in near else
                  current if current in near else near[0] if near else None)
        holding = self.graph.robot.holding if self.robot.holding() else None
        self.graph.set_robot((p.x, p.y), region, holding)

    # ------------------------------------------------------------------ checks

    def _node_xy(self, name: str) -> NDArray[np.float64]:
        return np.array(self.graph[name].xy, dtype=np.float64)

    def _reachable(self, xy: NDArray[np.float64]) -> str | None:
        """Why the robot could not drive to ``xy`` on its own map, or None. Unknown
        space counts as traversable (the robot may drive into what it has not seen)."""
        grid = self.lmap.grid()
        cell = grid.to_cell(xy)
        if not grid.inside(cell):
            return "it lies outside the mapped area"
        if grid.data[cell] == OCCUPIED:
            return "it lies inside an obstacle on the map"
        blocked = grid.inflated(self.lmap.config.robot_radius * 0.8, unknown_blocks=False)
        start = grid.to_cell(self.robot.pose().xy)
        if not grid.inside(start):
            return None
        blocked[start] = False
        blocked[cell] = False
        if astar(blocked, start, cell) is None:
            return "the map shows no path to it"
        return None

    def _physical_check(self, a: Action) -> str | None:
        robot_xy = self.robot.pose().xy
        if isinstance(a, Goto):
            why = self._reachable(self._node_xy(a.region))
            return f"{a} was rejected: region {a.region} is not reachable: {why}" if why else None
        if isinstance(a, Grasp):
            if self.robot.holding():
                return f"{a} was rejected: the robot is already holding something; place it first"
            d = float(np.linalg.norm(self._node_xy(a.object) - robot_xy))
            if d > self.config.grasp_range:
                near = [n for n in self.graph.neighbors(a.object)
                        if self.graph[n].kind == "region"]
                tip = f"; go to {near[0]} first" if near else "; go closer first"
                return f"{a} was rejected: {a.object} is {d:.1f} m away, beyond arm's reach{tip}"
        if isinstance(a, Place):
            if not self.robot.holding() or self.graph.robot.holding != a.object:
                return f"{a} was rejected: the robot is not holding {a.object}"
            d = float(np.linalg.norm(self._node_xy(a.target) - robot_xy))
            if d > self.config.place_range:
                return f"{a} was rejected: {a.target} is {d:.1f} m away; go next to it first"
        return None

    # ------------------------------------------------------------------ behaviours

    def _execute(self, a: Action) -> tuple[str, Usage | None]:
        if isinstance(a, Query):
            return self._query(a.concept), None
        if isinstance(a, Goto):
            target = self._node_xy(a.region)
            objs = [n for n in self.graph.neighbors(a.region) if self.graph[n].kind == "object"]
            face = self._node_xy(objs[0]) if len(objs) == 1 else None
            out = self.robot.goto(target, face=face)
            self._absorb(out)
            self._update_robot(arrived_at=a.region if out.success else None)
            summary = out.summary()
            if out.success and a.region in self._frontiers:
                # A frontier is there to see what lies beyond: look all the way round.
                look = self.robot.look_around()
                self._absorb(look)
                summary += "; looked around at the frontier"
            if out.success:
                self._update_frontiers()
            return summary, None
        if isinstance(a, Inspect):
            return self._inspect(a)
        if isinstance(a, Grasp):
            return self._grasp(a), None
        if isinstance(a, Place):
            return self._place(a), None
        assert isinstance(a, Answer)
        r = self.result
        r.answer_text = a.text
        r.answer_nodes = list(a.objects)
        r.answer_points = [self.graph[n].xy for n in a.objects]
        return f"answered: {quote_scene_text(a.text)}", None

    def _query(self, concept: str) -> str:
        g = ground(self.lmap, concept, self.robot.pose().xy)
        stem = slug(concept)
        names: list[str] = []
        by_id: dict[int, str] = {}
        for c in g.candidates:  # most confident first, so fragments merge into the best
            xy = (float(c.centroid_xyz[0]), float(c.centroid_xyz[1]))
            desc = (f"candidate for {quote_scene_text(concept)} from the language-embedded map "
                    f"(confidence {c.confidence:.2f}, {c.size} voxels)")
            existing = [n for n in self.graph.objects()
                        if self._concept_of.get(n.name) == stem
                        and math.dist(n.xy, xy) < self.config.merge_radius]
            if existing and existing[0].name in names:
                continue  # a fragment of a candidate this query already gave
            if existing:
                name = existing[0].name
                if name not in self._inspections:
                    self.graph.update_node(name, description=desc)
            else:
                name = self.graph.next_name(stem)
                self.graph.add_object(name, xy, desc)
                self._concept_of[name] = stem
                self._height[name] = float(c.centroid_xyz[2])
            names.append(name)
            by_id[c.id] = name
            near = f"near_{name}"
            if c.viewpoint_xy is not None:
                vp = (float(c.viewpoint_xy[0]), float(c.viewpoint_xy[1]))
                vdesc = f"free space from which {name} can be inspected and reached"
                if near in self.graph:
                    self.graph.update_node(near, xy=vp)
                else:
                    self.graph.add_region(near, vp, vdesc)
                self.graph.add_edge(name, near)
        if not names:
            return (f"query({quote_scene_text(concept)}) found no candidates in what the robot "
                    f"has mapped so far: {g.broadened_hint or 'try a broader concept'}; or "
                    "explore (frontier regions) and query again")
        self._tour = list(dict.fromkeys(by_id[k] for k in g.tour_order if k in by_id))
        self._tour_len = g.tour_length
        return (f"query({quote_scene_text(concept)}) found {len(names)} candidate(s): "
                f"{', '.join(names)}")

    def _inspect(self, a: Inspect) -> tuple[str, Usage]:
        xy = self._node_xy(a.object)
        z = self._height.get(a.object)
        out = self.robot.face(np.array([xy[0], xy[1], z]) if z is not None else xy)
        self._absorb(out)
        self.result.behaviour_time_s += self.config.inspect_s
        frame = out.frames[-1] if out.frames else self.robot.capture()
        reply = self.vlm.ask(frame, a.question)
        r = self.result
        r.vlm_calls += 1
        r.vlm_tokens += reply.usage.total_tokens
        r.vlm_tokens_estimated |= reply.usage.estimated
        r.model_time_s += reply.usage.latency_s
        if a.object not in r.inspected:
            r.inspected.append(a.object)
        self._inspections[a.object] = reply.text
        self._update_robot()
        dist = float(np.linalg.norm(self._node_xy(a.object) - self.robot.pose().xy))
        self.graph.set_scene_text(
            a.object, reply.text,
            context=f"inspected from {dist:.1f} m, asked {quote_scene_text(a.question)}; "
                    "the VLM replied")
        return f"the VLM replied {quote_scene_text(reply.text)}", reply.usage

    def _grasp(self, a: Grasp) -> str:
        xy = self._node_xy(a.object)
        out = self.robot.grasp(xy)
        self._absorb(out)
        if out.success:
            p = self.robot.pose()
            self.graph.set_robot((p.x, p.y), self.graph.robot.region, a.object)
            self.graph.update_node(a.object, description=f"held by the robot (picked up at "
                                   f"[{xy[0]:.2f}, {xy[1]:.2f}])")
            self._add_drop_spot(xy)
        return out.summary()

    def _place(self, a: Place) -> str:
        target = self._node_xy(a.target)
        out = self.robot.place(target)
        self._absorb(out)
        if out.success:
            p = self.robot.pose()
            self.graph.set_robot((p.x, p.y), self.graph.robot.region, None)
            self.graph.update_node(a.object, xy=(float(target[0]), float(target[1])),
                                   description=f"put down at/on {a.target} by the robot")
            for s in self._drop_spots:
                if s in self.graph:
                    self.graph.remove_node(s)
            self._drop_spots = []
        elif a.target in self._drop_spots:
            # that spot did not work: offer another one, away from it
            self.graph.remove_node(a.target)
            self._drop_spots.remove(a.target)
            self._add_drop_spot(target)
        return out.summary()

    # ------------------------------------------------------------------ free space

    def _add_drop_spot(self, avoid: NDArray[np.float64]) -> None:
        """A free cell within reach, away from where the object was, to put it down."""
        grid = self.lmap.grid()
        # clear by half a typical carried object (a folded tarp, a box), never unknown
        blocked = grid.inflated(0.6, unknown_blocks=True)
        p = self.robot.pose().xy
        best: tuple[float, NDArray[np.float64]] | None = None
        for ang in np.linspace(0, 2 * np.pi, 16, endpoint=False):
            for r in (1.0, 1.2, 1.4):
                q = p + r * np.array([np.cos(ang), np.sin(ang)])
                c = grid.to_cell(q)
                if not grid.inside(c) or blocked[c]:
                    continue
                score = float(np.linalg.norm(q - avoid))
                if best is None or score > best[0]:
                    best = (score, q)
        if best is None:
            return
        name = self.graph.next_name("drop_spot")
        self.graph.add_region(name, (float(best[1][0]), float(best[1][1])),
                              "free floor within reach where a held object can be put down")
        self._drop_spots.append(name)

    def _update_frontiers(self) -> None:
        """Region nodes at the largest frontiers (free cells next to unknown ones)."""
        grid = self.lmap.grid()
        found = find_frontiers(grid, self.lmap.config.robot_radius,
                               self.config.min_frontier_cells)
        keep: list[str] = []
        for size, xy in found[: self.config.max_frontiers]:
            old = [f for f in self._frontiers if f in self.graph
                   and math.dist(self.graph[f].xy, xy) < 1.0 and f not in keep]
            desc = (f"frontier: edge of the explored free space, unexplored beyond "
                    f"({size * grid.resolution:.1f} m of boundary)")
            if old:
                self.graph.update_node(old[0], xy=xy, description=desc)
                keep.append(old[0])
            else:
                name = self.graph.next_name("frontier")
                self.graph.add_region(name, xy, desc)
                keep.append(name)
        for f in self._frontiers:
            if f not in keep and f in self.graph and self.graph.robot.region != f:
                self.graph.remove_node(f)
            elif f not in keep and f in self.graph:
                keep.append(f)
        self._frontiers = keep
