"""The executor: the paper's grounding check and the behaviours of §4.4.

``check`` rejects what cannot be grounded (names not in the graph, wrong node types, a
region the robot's own map shows no way to, an object beyond arm's reach, placing what is
not held); ``execute`` runs one behaviour on the robot, reports what happened to the
episode's state as typed events (:mod:`clue.episode.events`, applied by
:meth:`~clue.episode.state.EpisodeState.apply`: the executor only reads the graph), and
says what came of it as a typed :class:`~clue.policy.observation.ActionOutcome`.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from clue import lexicon
from clue.episode.events import (
    DriveFailed,
    DropSpotWanted,
    Found,
    GraspFailed,
    Held,
    Inspected,
    LookedAround,
    LookedAt,
    MapGrew,
    Placed,
    PlaceFailed,
    RobotAt,
    SawFar,
    Uncovered,
)
from clue.episode.recorder import StepRecorder
from clue.episode.state import EpisodeState
from clue.grounding import GroundingConfig, GroundingResult, ground
from clue.grounding.frontiers import compass
from clue.llm.base import Usage
from clue.mapping.language_map import LanguageMap
from clue.planning.astar import astar
from clue.planning.grid import FREE, OCCUPIED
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
from clue.policy.observation import RECHECK, ActionOutcome, SeenView, quote
from clue.robot.base import Robot, StreamsFrames
from clue.types import Frame, Outcome
from clue.vlm.base import VLM, Inspection
from clue.vlm.marker import aim


@dataclass(frozen=True)
class EpisodeConfig:
    budget: int = 20  # N: actions, rejected ones included
    inspect_s: float = 3.0  # simulated seconds to point the camera and ask the VLM
    grasp_range: float = 2.4  # robot to object node beyond which a grasp is rejected
    place_range: float = 2.0  # robot to target node beyond which a place is rejected
    max_frontiers: int = 4
    min_frontier_cells: int = 10  # a metre of boundary: smaller gaps are corners, not ways on
    look_around_first: bool = True  # Alg. 1 starts from an empty map; look before acting
    # VLM looks into the distance after each look all round, spread round (0: none): what
    # lies beyond the depth camera's range becomes sightings to head for
    far_looks: int = 4


# What the runner asks the VLM on arriving at a place no look has named.
PLACE_QUESTION = "What kind of place is this, and what is in it?"
# ... and after a look all round, of views that reach beyond the depth camera's range.
FAR_QUESTION = "What can be seen in the distance, farther than the depth camera reaches?"
# A view is asked about the distance when this share of the band just under its horizon
# (within HORIZON_BAND radians: the ground there lies beyond the depth camera's range
# outdoors) has no depth return; the sky above has none anywhere, indoors too.
FAR_SHARE = 0.1
HORIZON_BAND = 0.1
# How far short of a sighting's judged spot a drive towards it aims, in turn (metres),
# then which shares of the way (a river or a field of crops met at a slant is long
# across the line of sight).
TOWARDS_SHORT_M = (4.0, 10.0, 16.0, 24.0)
TOWARDS_SHARE = (0.8, 0.6, 0.4)


class Executor:
    """Checks and runs actions for one episode."""

    def __init__(self, robot: Robot, lmap: LanguageMap, vlm: VLM, state: EpisodeState,
                 recorder: StepRecorder, config: EpisodeConfig,
                 grounding: GroundingConfig | None = None) -> None:
        self.robot, self.lmap, self.vlm = robot, lmap, vlm
        self.state, self.rec, self.config = state, recorder, config
        self.graph = state.graph  # read only: the state applies every change
        self.grounding = grounding or state.config
        self.step = 0
        self.vlm_usage: Usage | None = None
        # Queries that found nothing since the camera last captured a frame: another
        # word cannot find what the map has not seen, and the LLM should hear so.
        self._empty: tuple[int, list[str]] = (-1, [])
        self._rechecked_empty: list[str] = []  # what the last re-ask found nothing for
        # The latest queries, asked again once the camera has seen more (after a goto,
        # grasp or place) when they found nothing, or only what was ruled out since: a
        # policy then need not spend an action on a re-query after each frontier.
        self._watch: list[str] = []
        self.asked: list[str] = []  # every concept the policy queried, in order, once
        self._told_dropped: set[str] = set()  # queries named once as no longer re-asked

    # ------------------------------------------------------------------ helpers

    def act(self, behaviour: Callable[[], Outcome]) -> Outcome:
        """Run a robot behaviour and take in its outcome (:meth:`absorb`). A robot that
        streams its frames (:class:`~clue.robot.base.StreamsFrames`) hands each to the
        map while it moves: the same frames fused in the same order, sooner."""
        robot = self.robot
        streams = robot if isinstance(robot, StreamsFrames) else None
        if streams is not None:
            streams.frame_sink = self.lmap.add_frame
        try:
            out = behaviour()
        finally:
            if streams is not None:
                streams.frame_sink = None
        self.absorb(out)
        return out

    def absorb(self, out: Outcome) -> None:
        """Time, trajectory and map growth from a behaviour's outcome (the frames the
        robot streamed are in the map already)."""
        for i, f in enumerate(self.rec.behaviour(out)):
            if i >= out.streamed:
                self.lmap.add_frame(f)

    def robot_xy(self) -> NDArray[np.float64]:
        return self.robot.pose().xy

    def _here(self) -> tuple[float, float]:
        p = self.robot.pose()
        return (p.x, p.y)

    def update_robot(self, arrived_at: str | None = None) -> None:
        """Tell the state where the robot is (and the region it just drove to)."""
        self.state.apply(RobotAt(self._here(), self.robot.holding(), arrived_at))

    def _xy(self, name: str) -> NDArray[np.float64]:
        return np.array(self.graph[name].xy, dtype=np.float64)

    def _focus(self, name: str) -> NDArray[np.float64]:
        n = self.graph[name]
        if n.focus is not None:
            return np.array(n.focus, dtype=np.float64)
        return np.array([n.xy[0], n.xy[1], 0.5])

    # ------------------------------------------------------------------ checks

    def check(self, a: Action) -> str | None:
        """Why ``a`` cannot be grounded now, as the sentence the policy will read."""
        graph_problem = validate_against_graph(a, self.graph)
        if graph_problem is not None:
            return graph_problem
        if isinstance(a, Goto) and self.graph[a.region].role == "sighting":
            return None  # beyond the map: only the drive towards it can tell
        if isinstance(a, Goto):
            why = self._reachable(self._xy(a.region))
            return f"{a} was rejected: region {a.region} is not reachable: {why}" if why else None
        if isinstance(a, Grasp):
            if self.robot.holding():
                return f"{a} was rejected: the robot is already holding something; place it first"
            if self.graph[a.object].status == "held":
                return f"{a} was rejected: the robot already holds {a.object}"
            return self._too_far(a, a.object, self.config.grasp_range, ", beyond arm's reach",
                                 "go closer first")
        if isinstance(a, Place):
            if not self.robot.holding() or self.graph.robot.holding != a.object:
                held = self.graph.robot.holding
                what = f"it holds {held}" if held else "its hands are empty"
                return f"{a} was rejected: the robot is not holding {a.object} ({what})"
            # next to a thing is beside its edge: from its viewpoint a big one's middle
            # may lie further off than the reach
            return self._too_far(a, a.target, self.config.place_range + self._half(a.target),
                                 "", "go next to it first")
        if isinstance(a, Inspect) and self.graph[a.object].status == "held":
            return f"{a} was rejected: {a.object} is in the robot's hand, behind the camera"
        return None

    def _half(self, name: str) -> float:
        """Half the larger side of an object node's footprint (0 for a region, or an
        object of unknown size)."""
        n = self.graph[name]
        return 0.5 * max(n.extent[:2]) if n.kind == "object" and n.extent else 0.0

    def _too_far(self, a: Action, node: str, limit: float, what: str, fix: str) -> str | None:
        """The rejection for acting on ``node`` from further than ``limit``, pointing to
        its viewpoint when it has one."""
        d = float(np.linalg.norm(self._xy(node) - self.robot_xy()))
        if d <= limit:
            return None
        vp = self.state.viewpoint_of(node)
        tip = f"; go to {vp} first" if vp else f"; {fix}"
        return f"{a} was rejected: {node} is {d:.1f} m away{what}{tip}"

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
        start = grid.to_cell(self.robot_xy())
        if not grid.inside(start):
            return None
        blocked[start] = False
        blocked[cell] = False
        if astar(blocked, start, cell) is None:
            return "the map shows no path to it"
        return None

    # ------------------------------------------------------------------ behaviours

    def execute(self, a: Action) -> ActionOutcome:
        self.vlm_usage = None
        if isinstance(a, Query):
            return self._query(a)
        if isinstance(a, Goto):
            return self._goto(a)
        if isinstance(a, Inspect):
            return self._inspect(a)
        if isinstance(a, Grasp):
            return self._grasp(a)
        if isinstance(a, Place):
            return self._place(a)
        assert isinstance(a, Answer)
        r = self.rec.result
        r.answer_text = a.text
        r.answer_nodes = list(a.objects)
        nodes = [self.graph[n] for n in a.objects]
        r.answer_points = [n.point for n in nodes]
        r.answer_held = [n.status == "held" for n in nodes]
        r.answer_regions = [n.kind == "region" for n in nodes]
        return ActionOutcome(a, True, summary=f"answered {quote(a.text, 300)}")

    def _query(self, a: Query) -> ActionOutcome:
        g = self._ground(a.concept)
        got = self.state.apply(Found(g, self.step))
        strong, weak = list(got.nodes), list(got.weak)
        self.rec.grounding(g)
        # what was already ruled out is said once, not offered again as a candidate
        done = [n for n in (*strong, *weak) if self.state.is_out(n)]
        strong = [n for n in strong if n not in done]
        weak = [n for n in weak if n not in done]
        c = quote(a.concept, 80)
        self._watch = [*(w for w in self._watch if w != a.concept), a.concept][-2 * RECHECK:]
        if a.concept not in self.asked:
            self.asked.append(a.concept)
        again = f" ({', '.join(done)} again, already ruled out)" if done else ""
        if strong:
            summary = f"query({c}) found {len(strong)} candidate(s) in the map{again}"
        elif weak:
            summary = (f"query({c}) found no {'new ' if done else ''}confident candidate{again}; "
                       "the best matches below the threshold are listed as weak")
        elif done:
            summary = (f"query({c}) found only what was already ruled out: "
                       f"{', '.join(done)}; explore a frontier, or query another concept")
        else:
            top = max(g.query.clusters, key=lambda cl: cl.confidence, default=None) \
                if g.query is not None else None
            best = top.confidence if top is not None else None
            seen = (f"its best match had confidence {best:.2f}, too low to list, "
                    f"{self._whereabouts(top.centroid)}" if top is not None
                    else "nothing in the map resembles it")
            frames, before = self._empty
            before = before if frames == self.lmap.frames else []
            after_drive = bool(self._rechecked_empty) and \
                before[: len(self._rechecked_empty)] == self._rechecked_empty
            self._empty = (self.lmap.frames, [*before, c])
            if before:
                tried = ", ".join(f"query({b})" for b in before[-3:])
                # After a drive the runner's own re-asks are the ones with this view: say
                # so, or "since query(...)" reads as if the drive had not counted.
                when = " (the runner asked again after the last drive)" \
                    if after_drive else ""
                summary = (f"query({c}) found nothing either ({seen}); the camera has seen "
                           f"nothing new since {tried} found nothing new{when}, and the map "
                           "matches any words to what it has seen: explore a frontier (the "
                           "runner asks this query again there)")
            elif best is None:
                # Not one voxel like it: most likely the camera has not seen it yet, and
                # another word asked now would cost an action for the same nothing.
                summary = (f"query({c}) found nothing in what the robot has mapped so far "
                           f"({seen}): the camera has probably not seen it yet, so explore "
                           "a frontier first (the runner asks this query again there); a "
                           "broader word (its category) helps once the map has seen more")
            else:
                summary = (f"query({c}) found nothing in what the robot has mapped so far "
                           f"({seen}); try a broader or related concept, or explore a "
                           "frontier (the runner asks this query again there)")
        return ActionOutcome(a, bool(strong or weak), summary=summary,
                             found=tuple(strong), weak=tuple(weak))

    def _whereabouts(self, xyz: tuple[float, float, float]) -> str:
        """Where a map point lies from the robot, in words ("34 m north-east of the
        robot, in place_4"): a faint match far off still says which way to look."""
        here = self.robot_xy()
        dx, dy = xyz[0] - float(here[0]), xyz[1] - float(here[1])
        place = self.state.place_of((xyz[0], xyz[1]))
        d = math.hypot(dx, dy)
        where = f"{d:.0f} m {compass(dx, dy)} of the robot" if d >= 1.0 else "by the robot"
        return where + (f", in {place}" if place else "")

    def _ground(self, concept: str) -> GroundingResult:
        """Ground ``concept`` from where the robot stands, keeping off the spots where a
        goto failed and seeing past what the robot has taken away."""
        return ground(self.lmap, concept, self.robot_xy(), self.grounding,
                      avoid=self.state.failed_spots, moved=self.state.moved_rows())

    def _recheck(self, frames_before: int
                 ) -> tuple[tuple[tuple[str, tuple[str, ...]], ...], tuple[str, ...]]:
        """The episode's first query and the latest ``RECHECK`` (of the last twice as
        many) that found nothing or only what has since been ruled out, asked again if the
        camera has captured frames since ``frames_before`` (a query whose find is still to
        be checked, or was taken, has done its work): (concept, new candidates) each,
        newest first.
        What they find becomes object nodes as an explicit query's would; weak matches
        do not (a policy asks for those itself when nothing better is left). Older
        queries that would qualify are not asked; the second item names each once, so
        that the policy knows to ask it itself ("secateurs" pushed out by three others)."""
        if self.lmap.frames == frames_before:
            return (), ()
        lam = self.grounding.min_confidence  # a find: a node above lambda for the concept
        out: list[tuple[str, tuple[str, ...]]] = []
        left: list[str] = []
        newest = list(reversed(self._watch))
        # The episode's first query is most often the task's own thing ("life jacket"),
        # pushed out by the broader words tried after it: it is asked again always.
        first = self.asked[0] if self.asked else None
        for concept in [*newest, *(c for c in reversed(self.asked) if c not in newest)]:
            if any(not self.state.is_out(n.name) for n in self.graph.objects()
                   if n.concepts.get(concept, 0.0) > lam or _names(n.label, concept)
                   or any(e.source == "vlm" and e.read_text and _names(e.scene_text, concept)
                          for e in n.evidence)):
                continue  # a node answers it: its name, or the text read on it, says so
            latest = sum(c != first for c, _ in out)
            if concept != first and (latest == RECHECK or concept not in newest):
                # one that would qualify, beyond the latest few: the policy hears so once
                if concept not in self._told_dropped:
                    left.append(concept)
                continue
            g = self._ground(concept)
            found: tuple[str, ...] = ()
            if g.candidates:
                # the tour hint goes on over the policy's own query's candidates too
                found = self.state.apply(Found(g, self.step, asked_again=True)).nodes
                self.rec.grounding(g)
            out.append((concept, found))
        empty = [quote(c, 80) for c, found in reversed(out) if not found]
        if empty:
            # asked with this view already: an explicit repeat hears that nothing is new
            self._empty = (self.lmap.frames, empty)
        self._rechecked_empty = empty
        self._told_dropped.update(left)
        return tuple(out), tuple(reversed(left))

    def _goto(self, a: Goto) -> ActionOutcome:
        node = self.graph[a.region]
        obj = self.state.object_of(a.region)
        face = self._focus(obj) if obj is not None and node.role == "viewpoint" else None
        frames = self.lmap.frames
        words = self.state.place_words_now()
        far = node.role == "sighting"
        out = self._towards(np.asarray(node.xy, np.float64)) if far else \
            self.act(lambda: self.robot.goto(self._xy(a.region), face=face))
        if not out.success and node.role == "place":
            # its centre may hold what the map has not seen yet (a bench, a bale): another
            # spot well inside the place does as well
            for goal in self._place_goals(a.region):
                out = self.act(functools.partial(self.robot.goto, goal))
                if out.success:
                    break
        self.update_robot(arrived_at=a.region if out.success and not far else None)
        summary = out.summary()
        if not out.success:
            what = self.state.apply(DriveFailed(a.region, out.reason, self._here())).said
            self.state.apply(MapGrew(self._here(), viewpoints=False))
            again, dropped = self._recheck(frames)
            return ActionOutcome(a, False, summary=f"{summary}; {what}",
                                 target=a.region, rechecked=again, not_rechecked=dropped)
        answer = ""
        seen: tuple[SeenView, ...] = ()
        if node.role in ("frontier", "place", "sighting"):
            # A frontier is there to see what lies beyond, a place to see what is in it
            # (a drive shows only what lay ahead): look all the way round.
            looked = self.act(self.robot.look_around)
            self.look_far(looked.frames)
            if far:
                left = float(np.linalg.norm(np.asarray(node.xy) - self.robot_xy()))
                summary += (f"; drove towards {a.region} ({node.label}), stopping {left:.0f} m "
                            "short of where it was judged to be; looked around there")
            else:
                summary += f"; looked around at the {node.role}"
            self.state.apply(LookedAround(a.region))
            if node.role == "place" and not self.graph[a.region].label:
                # A place no look has named yet: the VLM says what kind it is (one call,
                # taken by the runner with the drive, as a grasp's look under a cover).
                answer, seen = self._name_place(a.region)
                summary += "; the VLM described the view there (no marker)"
        self.state.apply(MapGrew(self._here()))
        here = self._here()
        if self.robot.holding() and not any(
                math.dist(self.graph[d].xy, here) < 2.0 for d in self.state.drop_spots
                if d in self.graph):
            # carried somewhere new: a spot to put it down here, not only where it was taken
            self.state.apply(DropSpotWanted(here, here))
        again, dropped = self._recheck(frames)
        return ActionOutcome(a, True, summary=summary, target=a.region, answer=answer,
                             seen=seen, rechecked=again, not_rechecked=dropped,
                             new_words=self.state.new_place_words(words, here))

    def _ask_vlm(self, frame: Frame, marker: tuple[float, float] | None, question: str
                 ) -> Inspection:
        """One VLM call on ``frame``, recorded (usage, the inspection's picture) and its
        usage kept for the step."""
        reply = self.vlm.inspect(frame, marker, question)
        self.rec.vlm(reply.usage)
        self.rec.inspection(frame, marker, question, reply)
        self.vlm_usage = reply.usage
        return reply

    def _most_open_way(self, reach: float = 12.0) -> NDArray[np.float64]:
        """A point ``reach`` m off in the one of 12 headings along which the map shows the
        longest run of free floor from the robot."""
        grid = self.lmap.grid()
        here = self.robot_xy()
        best, run = 0.0, -1.0
        steps = np.arange(1, int(reach / grid.resolution) + 1) * grid.resolution
        h, w = grid.data.shape
        for ang in np.linspace(0, 2 * np.pi, 12, endpoint=False):
            pts = here + steps[:, None] * np.array([np.cos(ang), np.sin(ang)])
            ij = grid.to_cells(pts)
            ok = (ij[:, 0] >= 0) & (ij[:, 0] < h) & (ij[:, 1] >= 0) & (ij[:, 1] < w)
            free = np.zeros(len(pts), bool)
            free[ok] = grid.data[ij[ok, 0], ij[ok, 1]] == FREE
            n = int(np.argmin(free)) if not free.all() else len(free)
            if n > run:
                best, run = float(ang), float(n)
        return here + reach * np.array([math.cos(best), math.sin(best)])

    def look_far(self, frames: list[Frame]) -> None:
        """After a look all round: the VLM says what it makes out far off, in up to
        ``far_looks`` of its views, spread round, that reach beyond the depth camera's
        range (indoors, where everything is in range, it is seldom asked)."""
        n = self.config.far_looks
        if n <= 0:
            return
        apart = 0.9 * 2 * math.pi / n
        chosen: list[tuple[float, Frame]] = []
        for f in frames:
            if not _reaches_far(f):
                continue
            fwd = f.cam_to_world[:3, 2]
            yaw = math.atan2(float(fwd[1]), float(fwd[0]))
            if all(abs(math.remainder(yaw - y, 2 * math.pi)) >= apart for y, _ in chosen):
                chosen.append((yaw, f))
            if len(chosen) == n:
                break
        for _, f in chosen:
            reply = self._ask_vlm(f, None, FAR_QUESTION)
            self.state.apply(SawFar(f, reply, self.step))

    def _place_goals(self, place: str, n: int = 3, apart: float = 1.5
                     ) -> list[NDArray[np.float64]]:
        """Up to ``n`` other spots to drive to in ``place``: its cells the robot could
        stand on by its own map, the most interior first, ``apart`` metres from the
        centre and from each other."""
        pm = self.state.place_map
        pid = next((k for k, v in self.state.place_names.items() if v == place), 0)
        if pm is None or not pid:
            return []
        grid = pm.grid
        free = (pm.labels == pid) & ~grid.inflated(self.lmap.config.robot_radius,
                                                   unknown_blocks=True)
        if not free.any():
            return []
        depth = ndimage.distance_transform_edt(free)
        cells = np.argwhere(free)
        order = np.argsort(-depth[free], kind="stable")
        got: list[NDArray[np.float64]] = [np.asarray(self.graph[place].xy, np.float64)]
        for k in order:
            q = grid.to_xy((int(cells[k, 0]), int(cells[k, 1])))
            if all(float(np.linalg.norm(q - g)) >= apart for g in got):
                got.append(q)
                if len(got) > n:
                    break
        return got[1:]

    def _towards(self, xy: NDArray[np.float64]) -> Outcome:
        """Drive towards a thing seen far off, stopping short of it (it may be a building,
        a hedge or a pond, and its distance is a guess): the nearest of a few goals short
        of it that the robot can reach."""
        here = self.robot_xy()
        d = float(np.linalg.norm(xy - here))
        way = (xy - here) / max(d, 1e-9)
        out: Outcome | None = None
        tried: list[float] = []
        for reach in [d - short for short in TOWARDS_SHORT_M] + [d * k for k in TOWARDS_SHARE]:
            reach = max(reach, 1.0)
            if any(abs(reach - t) < 2.0 for t in tried):
                continue
            tried.append(reach)
            goal: NDArray[np.float64] = here + way * reach
            out = self.act(functools.partial(self.robot.goto, goal))
            if out.success:
                break
        assert out is not None
        return out

    def _name_place(self, place: str) -> tuple[str, tuple[SeenView, ...]]:
        """Have the VLM describe the view where the robot stands in ``place``: what kind
        of place it takes it for names the place, what it reports becomes nodes. The
        robot faces the way the place is most open first: the way it came in often
        shows only the wall beside the door."""
        out = self.act(lambda: self.robot.face(self._most_open_way()))
        frame = out.frames[-1] if out.frames else self.robot.capture()
        reply = self._ask_vlm(frame, None, PLACE_QUESTION)
        seen = self.state.apply(LookedAt(place, frame, reply, self.step)).seen
        return reply.answer, tuple(seen)

    def _inspect(self, a: Inspect) -> ActionOutcome:
        if self.graph[a.object].kind == "region":
            return self._look_that_way(a)
        focus = self._focus(a.object)
        out = self.act(lambda: self.robot.face(focus))
        self.rec.result.behaviour_time_s += self.config.inspect_s
        frame = out.frames[-1] if out.frames else self.robot.capture()
        marker = aim(frame, focus)
        reply = self._ask_vlm(frame, marker, a.question)
        r = self.rec.result
        if a.object not in r.inspected:
            r.inspected.append(a.object)
        self.update_robot()
        in_sight = self._in_sight(a.object)
        seen = self.state.apply(Inspected(a.object, frame, reply, self.step, marker,
                                          in_sight)).seen
        self.state.apply(MapGrew(self._here(), frontiers=False))
        summary = ("marked point in view" if marker is not None
                   else "the marked point is out of the camera's view; the VLM looked at the "
                        "centre of the image")
        target = reply.target
        # apply_inspection always leaves a line of evidence: what this look saw
        last = self.graph[a.object].evidence[-1]
        answer = reply.answer if _new_text(reply.answer, last.scene_text) else ""
        if target is not None and reply.marker_on == "object":
            summary += (f"; new evidence on {a.object}" if last.scene_text else
                        f"; {a.object} reads as before (nothing new)")
            concepts = list(self.graph[a.object].concepts)
            said = f"{target.name} {target.description}"  # "tomato plant: ... in a black pot"
            if concepts and not any(_mentions(said, c) for c in concepts) \
                    and not self._in_sight(a.object):
                # From another spot the marker may land on what stands in front of it.
                summary += (f"; the robot looked from elsewhere than {a.object}'s viewpoint, "
                            f"and the VLM says no {' or '.join(concepts[:2])}: what the "
                            f"marker landed on may stand in front of or behind {a.object}")
        elif reply.marker_on != "object" and marker is not None and not in_sight:
            # A wall hit from a place chosen only to get nearer says nothing of the object.
            summary += (f"; the robot did not look from a viewpoint with a clear line of sight "
                        f"to {a.object} (an approach point or elsewhere), so something may "
                        f"stand between: this does not show {a.object} is a false match, "
                        f"which is still to be looked at")
        return ActionOutcome(a, True, summary=summary, target=a.object,
                             marker_on=reply.marker_on, answer=answer, seen=tuple(seen))

    def _look_that_way(self, a: Inspect) -> ActionOutcome:
        """Inspect a frontier, a door or a place: turn towards it and have the VLM describe
        the view (no marker); what it reports becomes object nodes."""
        node = self.graph[a.object]
        x, y = self.state.frontier_middles.get(a.object, node.xy)
        out = self.act(lambda: self.robot.face(np.array([x, y])))
        self.rec.result.behaviour_time_s += self.config.inspect_s
        frame = out.frames[-1] if out.frames else self.robot.capture()
        reply = self._ask_vlm(frame, None, a.question)
        self.update_robot()
        seen = self.state.apply(LookedAt(a.object, frame, reply, self.step)).seen
        self.state.apply(MapGrew(self._here(), frontiers=False))
        return ActionOutcome(a, True, summary=f"looked towards {a.object}; the VLM described "
                             "the view (no marker)", target=a.object, answer=reply.answer,
                             seen=tuple(seen))

    def _in_sight(self, obj: str) -> bool:
        """Whether the robot stands at ``obj``'s viewpoint, one planned with a clear line
        of sight (not an approach point)."""
        vp = self.state.sight_viewpoint(obj)
        return vp is not None and self.graph.robot.region == vp

    def _grasp(self, a: Grasp) -> ActionOutcome:
        uncovered: str | None = None
        seen: tuple[SeenView, ...] = ()
        xy = self._xy(a.object)
        focus = self._focus(a.object)
        frames = self.lmap.frames
        out = self.act(lambda: self.robot.grasp(np.array([focus[0], focus[1], focus[2]])))
        if out.success:
            here = self._here()
            seen_from = self.rec.result.trajectory[-2] if len(self.rec.result.trajectory) > 1 \
                else here
            at = (float(xy[0]), float(xy[1]))
            held = self.state.apply(Held(a.object, self.step, at, seen_from, here))
            if held.spot is not None:
                uncovered, seen = self._look_under(a.object, held.spot, held.across_m,
                                                   held.outline)
            self.state.apply(DropSpotWanted(self._here(), at))
        else:
            self.state.apply(GraspFailed(a.object, out.reason))
        self.update_robot()
        summary = out.summary()
        if out.success and uncovered is not None:
            summary += (f"; what it covered is uncovered now: {uncovered} (the robot looked "
                        "where it lay: see its evidence)")
        again, dropped = self._recheck(frames)
        return ActionOutcome(a, out.success, summary=summary, target=a.object,
                             found=(uncovered,) if uncovered else (), seen=seen,
                             rechecked=again, not_rechecked=dropped)

    def _look_under(self, cover: str, spot: tuple[float, float, float], across: float | None,
                    outline: str) -> tuple[str, tuple[SeenView, ...]]:
        """The cover is up: look where it lay, so that what it hid is named by what it is
        (one VLM call, taken by the runner with the grasp)."""
        focus = np.asarray(spot, np.float64)
        out = self.act(lambda: self.robot.face(focus))
        self.rec.result.behaviour_time_s += self.config.inspect_s
        frame = out.frames[-1] if out.frames else self.robot.capture()
        marker = aim(frame, focus)
        question = f"What lies where {cover} was, now that it is lifted?"
        reply = self._ask_vlm(frame, marker, question) if marker is not None else None
        got = self.state.apply(Uncovered(cover, spot, across, outline, frame, reply, self.step,
                                         self._here()))
        assert got.uncovered is not None
        return got.uncovered, got.seen

    def _place(self, a: Place) -> ActionOutcome:
        spot = self._place_spot(a.target)
        if spot is None:
            return ActionOutcome(a, False, target=a.target,
                                 summary=f"place failed: the map shows no free spot within "
                                         f"reach next to {a.target}")
        frames = self.lmap.frames
        out = self.act(lambda: self.robot.place(spot))
        if out.success:
            self.state.apply(Placed(a.object, a.target, (float(spot[0]), float(spot[1])),
                                    self.step, self._here()))
        else:
            self.state.apply(PlaceFailed(a.target, self._here()))
        self.update_robot()
        again, dropped = self._recheck(frames)
        return ActionOutcome(a, out.success, summary=out.summary(),
                             target=a.target, rechecked=again, not_rechecked=dropped)

    # ------------------------------------------------------------------ free space

    def _place_spot(self, target: str) -> NDArray[np.float64] | None:
        """Where to put the held object for ``place(_, target)``: a drop spot or a region
        the robot is not standing on is used as it is; next to an object, or at a region
        the robot stands on (the person), the nearest free cell within reach beside it."""
        node = self.graph[target]
        robot = self.robot_xy()
        xy = np.asarray(node.xy, np.float64)
        # What is put down must clear the robot: a tarp two metres long set down 0.7 m
        # off would lie where the robot stands.
        held = self.graph.get(self.graph.robot.holding or "")
        # its half diagonal: however it turns with the robot, no corner reaches it
        held_half = 0.5 * math.hypot(*held.extent[:2]) if held is not None and held.extent \
            else 0.0
        clear = self.lmap.config.robot_radius + held_half + 0.1
        near, far = max(0.65, clear), max(1.5, clear + 0.25)
        if node.kind == "region" and float(np.linalg.norm(xy - robot)) > max(0.6, clear):
            return xy
        grid = self.lmap.grid()
        # ... and fit where it is put: wall and things clear of its corners too
        blocked = grid.inflated(max(0.3, held_half), unknown_blocks=True)
        half = self._half(target)
        best: tuple[float, NDArray[np.float64]] | None = None
        for r in (half + 0.45, half + 0.65, half + 0.85, half + 1.1, half + 1.4):
            for ang in np.linspace(0, 2 * np.pi, 24, endpoint=False):
                q = xy + r * np.array([np.cos(ang), np.sin(ang)])
                c = grid.to_cell(q)
                if not grid.inside(c) or blocked[c] or grid.data[c] != FREE:
                    continue
                d = float(np.linalg.norm(q - robot))
                if d < near or d > far:
                    continue
                if best is None or d < best[0]:
                    best = (d, q)
            if best is not None:
                break
        return None if best is None else best[1]


def _reaches_far(frame: Frame) -> bool:
    """Whether ``frame`` shows ground or things beyond the depth camera's range: enough of
    the rows just under the horizon have no depth return (indoors, walls and floor there
    are in range)."""
    h = frame.depth.shape[0]
    k = frame.intrinsics
    rows = np.arange(h, dtype=np.float64)
    rays = frame.cam_to_world[:3, :3] @ np.stack(
        [np.zeros(h), (rows - k.cy) / k.fy, np.ones(h)])
    down = rays[2] / np.linalg.norm(rays, axis=0)  # sine of each row's ray below level
    band = (down < 0) & (down >= -HORIZON_BAND)
    return bool(band.any()) and float(np.mean(frame.depth[band] <= 0)) >= FAR_SHARE


def _names(label: str, concept: str) -> bool:
    """Whether the VLM's word for a node (or text it read on it) names the queried
    concept ("remote control" for "remote control", "TV remote" for "remote", "label
    reads: SAFFRON THREADS" for "saffron"): a find of it, as a map match is."""
    words = set(re.findall(r"[a-z0-9]+", label.lower()))
    return bool(label) and set(re.findall(r"[a-z0-9]+", concept.lower())) <= words


def _mentions(text: str, concept: str) -> bool:
    """Whether ``text`` (what the VLM said the marked thing is) mentions the concept: a
    word of it of three letters or more ("fridge" of "mini fridge" in "a small black
    minibar fridge", "box" in "a cardboard moving box"), so a reply about the thing is
    never said to name none of it."""
    words = set(re.findall(r"[a-z0-9]+", text.lower()))
    heads = [w for w in re.findall(r"[a-z0-9]+", concept.lower())
             if len(w) >= 3 and w not in _FUNCTION_WORDS]
    if any(w in words or any(lexicon.same_root(w, x) for x in words) for w in heads):
        return True  # "shelving" for "shelf" too
    # one named as the kind the other is ("a turnout coat" for "jacket", a jacket being
    # a coat; "a carton" for "box")
    return any(lexicon.genus(h) in words for h in heads) or any(
        lexicon.genus(w) in heads for w in words if len(w) >= 3)


_FUNCTION_WORDS = frozenset({"the", "and", "for", "with", "its", "off", "one", "two"})


def _new_text(answer: str, evidence: str) -> bool:
    """Whether the VLM's answer says more than the evidence already recorded (so each
    reply is shown once)."""
    a = " ".join(answer.lower().split())
    return bool(a) and a not in " ".join(evidence.lower().split())
