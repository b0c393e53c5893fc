"""The episode's state: the observation graph, its one writer, and the observation.

:class:`EpisodeState` owns the graph (§4.1) and everything the runner remembers beside
it (each object's voxels, where drives failed, which frontiers were visited, what the
policy ruled out). The executor reports what happened as typed events
(:mod:`clue.episode.events`) and :meth:`EpisodeState.apply` turns each into graph facts:
the paper's ``ToObservation``. :meth:`EpisodeState.observation` builds the typed
:class:`~clue.policy.observation.Observation` a policy is given.

One node per object: a map candidate is matched to the node it already has by the voxels
they share (or, for objects the VLM reported, by where they are), so a re-query, or
another concept that hits the same object, updates that node's concepts and never adds a
twin; node names never change. Every object gets a viewpoint region that the robot can
reach and see it from (:class:`~clue.grounding.candidates.ViewpointPlanner`); when a goto
there fails, the next best one replaces it and both nodes say why.

Everything here works from the robot's own map, frames and the VLM's replies; nothing
reads the simulator's truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from clue.episode.events import (
    XY,
    Applied,
    DriveFailed,
    DropSpotWanted,
    Event,
    Found,
    GraspFailed,
    Held,
    Inspected,
    LookedAround,
    LookedAt,
    MapGrew,
    PersonWaits,
    Placed,
    PlaceFailed,
    RobotAt,
    RuledOut,
    SawFar,
    Uncovered,
)
from clue.graph import Changes, Evidence, Graph, Node, Reason, Status
from clue.grounding.beyond import GROUND_Z, words_beyond, words_of
from clue.grounding.candidates import (
    Candidate,
    GroundingConfig,
    GroundingResult,
    Viewpoint,
    ViewpointPlanner,
)
from clue.grounding.frontiers import COMPASS, compass, frontier_pieces
from clue.grounding.places import PLACE_REACH, PlaceConfig, PlaceMap, segment_places
from clue.mapping.language_map import LanguageMap
from clue.planning.distance import distance_at, field_from
from clue.planning.grid import FREE, UNKNOWN
from clue.planning.tour import plan_tour
from clue.policy.observation import (
    ActionOutcome,
    NodeView,
    Observation,
    SeenView,
    TourLeg,
    is_suspicious,
)
from clue.types import Frame
from clue.vlm.base import Inspection, SeenObject, pixel_bearing
from clue.vlm.marker import back_project

PERSON = "person"
AT_REGION = 0.3  # metres: the robot this near a region node stands at it
# A sighting this near (metres; or a share of the distance it was judged from, which is
# as far out as the judgement may be) to a known part of the map is in the map now: the
# map's own nodes and queries describe it from then on.
SIGHTING_MAPPED_M = 2.0
SIGHTING_MAPPED_SHARE = 0.15


@dataclass
class _ObjectMemo:
    """What the runner keeps about an object node beyond the graph: its voxels."""

    rows: NDArray[np.intp] = field(default_factory=lambda: np.zeros(0, np.intp))
    last_query: str = ""
    center: tuple[float, float] | None = None  # middle of its voxels (its focus is on a face)


class EpisodeState:
    """The observation graph and what the runner knows beside it; the graph's only
    writer (:meth:`apply`)."""

    def __init__(self, lmap: LanguageMap, config: GroundingConfig | None = None,
                 *, max_frontiers: int = 4, min_frontier_cells: int = 6) -> None:
        self.graph = Graph()
        self.lmap = lmap
        self.config = config or GroundingConfig()
        self.max_frontiers = max_frontiers
        self.min_frontier_cells = min_frontier_cells
        self.memo: dict[str, _ObjectMemo] = {}
        self.failed_spots: list[XY] = []
        self.visited_spots: list[XY] = []
        self.frontiers: list[str] = []
        self.past_frontiers: dict[str, XY] = {}  # every frontier's last spot
        self.drop_spots: list[str] = []
        self.failed_drops: list[XY] = []  # drop spots a place failed at: not offered again
        self.moved: list[NDArray[np.intp]] = []  # voxel rows of objects the robot took away
        self.ruled_out: dict[str, str] = {}  # from the policy's hypothesis
        self.tour_objects: list[str] = []  # the last query's candidates, for the tour hint
        self.frontier_middles: dict[str, XY] = {}  # where on the boundary each frontier looks
        self.frontier_spans: dict[str, float] = {}  # how long a stretch of boundary it is
        self.place_config = PlaceConfig()
        self.place_map: PlaceMap | None = None
        self.place_names: dict[int, str] = {}  # the current places' labels -> node names
        self.place_anchor: dict[str, XY] = {}  # each place node's first centre
        self.doors: list[str] = []
        self.door_pairs: dict[str, tuple[str, str]] = {}
        self.place_words: dict[str, tuple[int, tuple[str, ...]]] = {}  # cells then, words
        self.arrived_xy: XY = (float("nan"), float("nan"))  # where the robot came to its region
        self.sightings: dict[str, float] = {}  # things seen far off -> from how far, metres

    # ------------------------------------------------------------------ the one writer

    def apply(self, event: Event) -> Applied:
        """Turn what happened into graph facts; returns what it made of the graph."""
        match event:
            case PersonWaits(xy=xy):
                self._person(xy)
            case RobotAt():
                self._robot_at(event.xy, event.arrived_at, event.holds)
            case Found():
                return self._found(event)
            case Inspected():
                return Applied(seen=tuple(self._inspected(event.obj, event.frame, event.reply,
                                                          event.step, event.marker,
                                                          event.in_sight)))
            case LookedAt():
                self._saw_far(event.frame, event.reply, event.step)
                return Applied(seen=tuple(self._looked_at(event)))
            case SawFar(frame=frame, reply=reply, step=step):
                self._saw_far(frame, reply, step)
            case Uncovered():
                return self._uncovered(event)
            case MapGrew(robot_xy=xy):
                self._drop_mapped_sightings()
                if event.frontiers:
                    self._update_places()
                    self._update_frontiers(np.asarray(xy, np.float64))
                if event.viewpoints:
                    self._plan_missing_viewpoints(np.asarray(xy, np.float64))
            case DriveFailed():
                return Applied(said=self._replan_viewpoint(event.region, event.reason,
                                                           np.asarray(event.robot_xy)))
            case LookedAround(region=region) if region in self.sightings:
                # driven to and looked round there: what it was seen as is the map's now
                self.graph.remove_node(region)
                del self.sightings[region]
            case LookedAround(region=region):
                self.visited_spots.append(self.graph[region].xy)
                if self.graph[region].role == "frontier":
                    self.graph.set(region, status="visited", unexplored_m=None, beyond=())
            case Held():
                return self._held(event)
            case GraspFailed(obj=obj, reason=reason):
                self.graph.set(obj, reason=Reason(f"grasp failed: {reason}"))
            case Placed():
                self._placed(event)
            case PlaceFailed(target=target, robot_xy=robot_xy):
                node = self.graph[target]
                if node.role == "drop_spot":
                    # that spot did not work: offer another one, away from it
                    self.graph.remove_node(target)
                    self.drop_spots = [s for s in self.drop_spots if s != target]
                    self.failed_drops.append(node.xy)
                    self._add_drop_spot(np.asarray(robot_xy), np.asarray(node.xy))
            case DropSpotWanted(robot_xy=robot_xy, avoid=avoid):
                self._add_drop_spot(np.asarray(robot_xy), np.asarray(avoid))
            case RuledOut(entries=entries):
                self._ruled_out(entries)
        return Applied()

    # ------------------------------------------------------------------ reads

    def viewpoint_of(self, obj: str) -> str | None:
        for n in self.graph.neighbors(obj):
            if self.graph[n].role == "viewpoint":
                return n
        return None

    def sight_viewpoint(self, obj: str) -> str | None:
        """``obj``'s viewpoint if it was planned with a clear line of sight to it; None
        when it has none or only an approach point (a place to get nearer from)."""
        vp = self.viewpoint_of(obj)
        return None if vp is None or self.graph[vp].reason.kind == "approach" else vp

    def object_of(self, region: str) -> str | None:
        for n in self.graph.neighbors(region):
            if self.graph[n].kind == "object":
                return n
        return None

    def is_out(self, name: str) -> bool:
        """An object node ruled out (by the policy or the runner) or out of reach."""
        return name in self.ruled_out or self.graph[name].status == "unreachable"

    def moved_rows(self) -> NDArray[np.intp]:
        """Voxel rows of every object the robot has picked up, where it stood before."""
        return np.concatenate(self.moved) if self.moved else np.zeros(0, np.intp)

    def _planner(self, robot_xy: NDArray[np.float64], avoid: bool = True) -> ViewpointPlanner:
        """A viewpoint planner on the current map, keeping off the spots where a goto
        failed (``avoid``) and seeing past what the robot has taken away."""
        return ViewpointPlanner(self.lmap, robot_xy, self.config,
                                self.failed_spots if avoid else (), self.moved_rows())

    # ------------------------------------------------------------------ the robot, the person

    def _person(self, xy: XY) -> None:
        self.graph.add_region(PERSON, xy, "the person who gave the task waits here")
        self.graph.set(PERSON, role="person", status="open",
                       reason=Reason("hand things over with place(<object>, person)"))

    def _robot_at(self, xy: XY, arrived_at: str | None, holds: bool) -> None:
        """The robot's graph state: the region it just drove to, else the region node
        it stands on (if any); what it holds while its hand is full."""
        near = [n.name for n in self.graph.regions() if math.dist(n.xy, xy) < AT_REGION
                and (n.role != "place" or n.name == arrived_at)]
        current = self.graph.robot.region
        # standing where it arrived at a region: still there, though the region moved (a
        # viewpoint planned closer)
        stayed = current is not None and current in self.graph and math.dist(
            xy, self.arrived_xy) < 0.05
        region = (arrived_at if arrived_at in near else
                  current if current in near or stayed else near[0] if near else None)
        if region != current or arrived_at is not None:
            self.arrived_xy = xy
        holding = self.graph.robot.holding if holds else None
        self.graph.set_robot(xy, region, holding)

    # ------------------------------------------------------------------ queries

    def _found(self, event: Found) -> Applied:
        """Candidates and weak matches into object nodes (new or matched). The runner's
        own re-asks keep no weak matches, and their new finds go on the tour hint after
        what is already on it."""
        g = event.result
        if not event.asked_again:
            strong, weak = self._apply_grounding(g, event.step)
            return Applied(nodes=tuple(strong), weak=tuple(weak))
        tour = self.tour_objects
        strong, _ = self._apply_grounding(replace(g, weak=[]), event.step)
        found = [n for n in strong if not self.is_out(n)]
        self.tour_objects = list(dict.fromkeys([*tour, *found]))
        return Applied(nodes=tuple(found))

    def _apply_grounding(self, g: GroundingResult, step: int) -> tuple[list[str], list[str]]:
        strong: list[str] = []
        weak: list[str] = []
        taken: set[str] = set()
        for cand in [*g.candidates, *g.weak]:
            if self._left_behind(cand, g.concept):
                continue
            name = self._match(cand, taken)
            if name is None:
                name = self.graph.next_name(g.concept)
                self.graph.add_object(name, cand.focus_xy)
                self.memo[name] = _ObjectMemo()
                self.graph.set(name, role="weak_candidate" if cand.weak else "candidate",
                               status="unverified", label=g.concept)
            taken.add(name)
            node = self.graph[name]
            concepts = dict(node.concepts)
            # Rounded down: a match just under lambda (0.748) never reads as lambda itself
            # (0.75) beside a candidate at 0.752.
            best = max(cand.confidence, concepts.get(g.concept, 0.0))
            concepts[g.concept] = math.floor(best * 100 + 1e-6) / 100
            role = node.role
            if not cand.weak and role in ("weak_candidate", "seen"):
                role = "candidate"
            memo = self.memo.setdefault(name, _ObjectMemo())
            first_voxels = len(memo.rows) == 0
            memo.rows = np.union1d(memo.rows, cand.rows) if len(memo.rows) < 4000 else cand.rows
            memo.last_query = g.concept
            memo.center = (cand.centroid_xyz[0], cand.centroid_xyz[1])
            self.graph.set(name, role=role, concepts=concepts,
                           extent=tuple(round(v, 2) for v in cand.extent),
                           height=round(cand.base_z, 2),
                           focus=tuple(round(v, 2) for v in cand.focus_xyz))
            # The map's focus is where the object is: a node placed from an image point (or
            # where an occluder was) moves there once the map has voxels for it.
            if first_voxels or (node.status in (None, "unverified") and not node.evidence):
                self.graph.update_node(name, xy=cand.focus_xy)
            self._set_viewpoint(name, Viewpoint(cand.viewpoint_xy, cand.viewpoint_why,
                                                cand.approach))
            (weak if cand.weak and role == "weak_candidate" else strong).append(name)
        self.tour_objects = list(dict.fromkeys(strong))
        return strong, weak

    def _left_behind(self, cand: Candidate, concept: str) -> bool:
        """Whether the candidate is mostly the voxels of an object the robot has since
        picked up, found again by a concept that had found it: the map still holds where
        it stood (nothing carves them away), but the object is in the hand or elsewhere
        now. (Another concept there, such as what a lifted cover hid, is kept.)"""
        for node in self.graph.objects():
            memo = self.memo.get(node.name)
            if node.status not in ("held", "placed") or memo is None or not len(memo.rows) \
                    or concept not in dict(node.concepts):
                continue
            if len(cand.rows) and len(np.intersect1d(memo.rows, cand.rows)) >= 0.5 * len(cand.rows):
                return True
        return False

    def _match(self, cand: Candidate, taken: set[str]) -> str | None:
        """The existing object node this candidate is: shared voxels, else a focus
        within a few decimetres (objects the VLM reported have no voxels yet)."""
        best: tuple[float, str] | None = None
        f = np.asarray(cand.focus_xyz)
        for node in self.graph.objects():
            if node.name in taken or node.status in ("held", "placed"):
                continue
            memo = self.memo.get(node.name)
            score = 0.0
            if memo is not None and len(memo.rows) and len(cand.rows):
                shared = len(np.intersect1d(memo.rows, cand.rows, assume_unique=False))
                score = shared / min(len(memo.rows), len(cand.rows))
            if score < 0.2 and node.focus is not None:
                # No voxels in common (a node the VLM reported has none): the same
                # object if its point lies within the candidate's box.
                p = np.asarray(node.focus)
                lo = np.asarray(cand.centroid_xyz) - np.asarray(cand.extent) / 2 - 0.15
                hi = np.asarray(cand.centroid_xyz) + np.asarray(cand.extent) / 2 + 0.15
                d = float(np.linalg.norm(p[:2] - f[:2]))
                inside = bool(np.all(p[:2] >= lo[:2]) and np.all(p[:2] <= hi[:2])
                              and lo[2] - 0.3 <= p[2] <= hi[2] + 0.3)
                if inside or d < 0.3:
                    score = 0.2 + 0.5 / (1.0 + d)
            if score >= 0.2 and (best is None or score > best[0]):
                best = (score, node.name)
        return best[1] if best else None

    # ------------------------------------------------------------------ viewpoints

    def _set_viewpoint(self, obj: str, vp: Viewpoint, replaced: str = "") -> None:
        name = self.viewpoint_of(obj)
        if vp.xy is None:
            self.graph.set(obj, reason=Reason(f"no viewpoint yet: {vp.why}" if vp.why
                                              else "no viewpoint yet", "no_viewpoint"))
            return
        if name is None:
            name = f"near_{obj}"
            if name in self.graph:
                name = self.graph.next_name(name)
            self.graph.add_region(name, vp.xy)
            self.graph.add_edge(obj, name)
        elif math.dist(self.graph[name].xy, vp.xy) > 0.25 or replaced:
            self.graph.update_node(name, xy=vp.xy)
        note = vp.why if vp.approach else "reachable on the map, clear line of sight to it"
        if replaced:
            note = f"replaces a viewpoint that failed ({replaced}); " + note
        self.graph.set(name, role="viewpoint", status="open",
                       reason=Reason(note, "approach" if vp.approach else ""))
        if self.graph[obj].reason.kind == "no_viewpoint":
            self.graph.set(obj, reason=Reason())

    def _plan(self, planner: ViewpointPlanner, n: Node, within: float | None = None,
              unknown_extent: tuple[float, float, float] = (0.3, 0.3, 0.3)) -> Viewpoint:
        """``planner``'s viewpoint for node ``n``: at its focus, with its size (or
        ``unknown_extent``) and its own voxels, which do not block the view of it."""
        return planner.plan(_focus(n), n.extent or unknown_extent,
                            self.memo.get(n.name, _ObjectMemo()).rows, within=within)

    def _replan_viewpoint(self, region: str, why: str, robot_xy: NDArray[np.float64]) -> str:
        """A goto to ``region`` failed: remember the spot, and if it is an object's
        viewpoint, put the next best one in its place. Returns what was done, in words."""
        node = self.graph[region]
        self.failed_spots.append(node.xy)
        obj = self.object_of(region)
        if node.role != "viewpoint" or obj is None:
            self.graph.set(region, status="unreachable", reason=Reason(why))
            return f"{region} is marked unreachable"
        o = self.graph[obj]
        planner = self._planner(robot_xy)
        vp = self._plan(planner, o)
        if vp.xy is None:
            self.graph.set(region, status="unreachable", reason=Reason(why))
            self.graph.set(obj, status="unreachable" if o.status == "unverified" else o.status,
                           reason=Reason(f"its viewpoint failed ({why}) and no other works: "
                                         f"{vp.why}"))
            return f"no other viewpoint of {obj} works ({vp.why}); {obj} is marked unreachable"
        xy = vp.xy
        # the next best spot stands in for the failed one, whatever kind of spot it is
        self._set_viewpoint(obj, Viewpoint(xy), replaced=why)
        self.graph.set(obj, reason=Reason(f"an earlier viewpoint failed ({why}); {region} moved"))
        return f"{region} moved to [{xy[0]:.2f}, {xy[1]:.2f}], the next best viewpoint of {obj}"

    def _plan_missing_viewpoints(self, robot_xy: NDArray[np.float64]) -> None:
        """Viewpoints for objects that have none yet (objects the VLM reported), or only
        an approach point (the map may now show a place that sees them)."""
        todo = [n for n in self.graph.objects() if self.sight_viewpoint(n.name) is None
                and n.status not in ("held", "placed", "unreachable")]
        if not todo:
            return
        planner = self._planner(robot_xy)
        for n in todo:
            # An object the VLM reported has no voxels of its own yet: keep a metre
            # around its point out of the line-of-sight test (it may be large).
            self._set_viewpoint(n.name, self._plan(planner, n, unknown_extent=(1.0, 1.0, 1.0)))

    # ------------------------------------------------------------------ inspections

    def _inspected(self, obj: str, frame: Frame, reply: Inspection, step: int,
                   marker: tuple[float, float] | None = None, in_sight: bool = True
                   ) -> list[SeenView]:
        """What an inspection of ``obj`` showed: evidence on it, and a node for each other
        object the VLM reported (back-projected through the depth image)."""
        node = self.graph[obj]
        cam = frame.cam_to_world[:3, 3]
        focus = node.focus or (node.xy[0], node.xy[1], float(cam[2]))
        dist = float(np.linalg.norm(np.asarray(focus) - cam))  # camera to the marked point
        reply, beside, lay = self._what_lay_there(node, frame, reply)
        cam_d = _camera_distance(frame, marker)
        if cam_d is not None:
            dist = cam_d  # what the camera measured at the marker, not the map's guess
        if lay is not None:  # it lies where the VLM saw it, not at the cover's middle
            self.graph.update_node(obj, xy=(round(float(lay[0]), 2), round(float(lay[1]), 2)))
            self.graph.set(obj, focus=(float(lay[0]), float(lay[1]), float(lay[2])))
        if reply.marker_on == "object" and reply.target is not None:
            t = reply.target
            unread = "" if t.legible or t.text else (t.why_illegible or "not legible")[:120]
            read = _seen_text(replace(t, why_illegible="") if unread else t)
            prior = next((e for e in node.evidence if e.scene_text == read), None)
            if prior is None:
                saw = (f"the VLM saw, where it lay, beside the marked {beside}:" if beside
                       else "the VLM saw the marked object:")
                self.graph.add_evidence(obj, Evidence(
                    step, "vlm", f"inspected from {dist:.1f} m; {saw}",
                    scene_text=read, suspicious=is_suspicious(read), unreadable=unread,
                    read_text=bool(t.text), reads=t.text[:200]))
            else:  # each reading is quoted once; the look that saw it again is a line too
                self.graph.add_evidence(obj, Evidence(
                    step, "vlm", f"inspected from {dist:.1f} m; the VLM saw the marked object "
                                 f"as read at step {prior.step} (the same reading)",
                    unreadable=unread))
            reason = node.reason if node.reason.kind == "no_viewpoint" else Reason()
            if unread:
                reason = Reason(self._closer(obj, frame, dist, unread))
            self.graph.set(obj, status=_keep(node.status, "inspected"), label=t.name[:60],
                           covers=t.covers[:160], covered_by=t.covered_by[:160],
                           covers_across_m=t.covers_across_m, reason=reason)
        else:
            where = reply.marker_on if reply.marker_on != "unknown" else "something unclear"
            self.graph.add_evidence(obj, Evidence(
                step, "vlm", f"inspected from {dist:.1f} m; the marker at its position landed "
                             f"on {where}, not on an object", scene_text=reply.answer[:300],
                suspicious=is_suspicious(reply.answer)))
            if in_sight:
                self.graph.set(obj, status=_keep(node.status, "inspected"),
                               reason=Reason(f"no object at its position ({where})"))
            else:
                # looked at from elsewhere: something may stand between, so the look says
                # nothing of the object, which stays to be looked at
                self.graph.set(obj, reason=Reason(
                    f"an inconclusive look from elsewhere than its viewpoint (the marker "
                    f"landed on {where})"))
        for thing in reply.on_target if reply.marker_on == "object" else ():
            self._on_node(obj, thing, step)
        placed = [(other, xyz) for other in reply.others[:8]
                  if (xyz := back_project(frame, other.u, other.v)) is not None]
        matches = self._match_seen(placed, exclude={obj})
        seen: list[SeenView] = []
        for (other, xyz), match in zip(placed, matches, strict=True):
            name = self._seen_node(other, xyz, step, match)
            seen.append(SeenView(name, other.name[:60], other.text[:200], new=match is None))
        return seen

    def _what_lay_there(self, node: Node, frame: Frame, reply: Inspection
                        ) -> tuple[Inspection, str, NDArray[np.float64] | None]:
        """:meth:`_swap_under` for a node of what a lifted cover hid; the reply as it came
        for any other node."""
        if node.reason.kind != "uncovered":
            return reply, "", None
        spot = node.focus or (node.xy[0], node.xy[1], 0.0)
        return self._swap_under(_Spot(spot, node.under_across_m), frame, reply)

    def _swap_under(self, under: _Spot, frame: Frame, reply: Inspection
                    ) -> tuple[Inspection, str, NDArray[np.float64] | None]:
        """For what a lifted cover hid (its kind unknown, its spot only as exact as the
        cover's voxels): when the cover showed the outline of something small under it
        and the VLM, looking there, reports an object at the spot beside the marked one,
        that one is what lay under the cover (a remote on the sofa the marker caught), and
        the marked one is seen beside it. Returns the reply to apply, the marked object's
        name and where the found one lies, when swapped (else the reply as it came, ""
        and None)."""
        unchanged = reply, "", None
        if reply.target is None:
            return unchanged
        if (small := under.across_m) is None or small >= _SMALL:
            return unchanged
        if (marked := reply.target.across_m) is not None and marked < _SMALL:
            return unchanged  # the VLM says the marked thing is small itself: it is the one
        spot = np.asarray(under.xyz[:2])
        near = [(float(np.linalg.norm(xyz[:2] - spot)), i, xyz)
                for i, o in enumerate(reply.others)
                if (xyz := back_project(frame, o.u, o.v)) is not None]
        if not near or min(t[0] for t in near) > _UNDER_SPOT:
            if reply.on_target:
                # what the VLM made out on the marked thing with no pixel of its own (a
                # memory stick on the table the marker caught) lies where the cover was
                return (replace(reply, target=reply.on_target[0],
                                others=[reply.target, *reply.others],
                                on_target=reply.on_target[1:]), reply.target.name,
                        np.asarray(under.xyz, np.float64))
            return unchanged
        _, best, lay = min(near, key=lambda t: t[0])
        others = [reply.target, *(o for i, o in enumerate(reply.others) if i != best)]
        return (replace(reply, target=reply.others[best], others=others), reply.target.name,
                lay)

    def _looked_at(self, e: LookedAt) -> list[SeenView]:
        """A look towards a region: evidence on it, and every object the VLM reported (the
        one it described first too) as a node, as in any inspection."""
        reply = e.reply
        things = [o for o in [reply.target, *reply.others] if o is not None]
        placed = [(o, xyz) for o in things[:9]
                  if (xyz := back_project(e.frame, o.u, o.v)) is not None]
        matches = self._match_seen(placed, exclude=set())
        seen = []
        for (o, xyz), match in zip(placed, matches, strict=True):
            name = self._seen_node(o, xyz, e.step, match)
            seen.append(SeenView(name, o.name[:60], o.text[:200], new=match is None))
        if reply.room:  # what the VLM took the view for names the region
            self.graph.set(e.region, label=reply.room[:60])
        said = reply.answer or reply.text
        self.graph.add_evidence(e.region, Evidence(
            e.step, "vlm", "looked that way; the VLM described the view:",
            scene_text=said[:400], suspicious=is_suspicious(said)))
        return seen

    def _saw_far(self, frame: Frame, reply: Inspection, step: int) -> None:
        """Each thing the VLM made out in the distance as a sighting node where its bearing
        and estimated distance put it: one per thing, however often it is seen (the same
        kind that near the spot is the same), placed by its nearest sighting (a distance
        judged from nearer is the better one)."""
        cam = frame.cam_to_world[:3, 3]
        for thing in reply.far:
            d = thing.distance_m
            if not d or d <= 0:
                continue
            ux, uy = pixel_bearing(frame, thing.u, thing.v)
            xy = (round(float(cam[0]) + ux * d, 1), round(float(cam[1]) + uy * d, 1))
            if self._near_known(xy, d):
                continue  # the map has it already
            label = " ".join(thing.name.split())[:60]
            # as near as either judgement allows (one from far off may be well out)
            same = [n for n in self.sightings if self.graph[n].label == label
                    and math.dist(self.graph[n].xy, xy)
                    <= max(10.0, 0.3 * max(d, self.sightings[n]))]
            if same:
                name = min(same, key=lambda n: math.dist(self.graph[n].xy, xy))
                if d < self.sightings[name]:
                    self.sightings[name] = d
                    self.graph.update_node(name, xy=xy,
                                           description=thing.description[:120])
                continue
            name = self.graph.next_name("sighting")
            self.graph.add_region(name, xy, description=thing.description[:120])
            self.graph.set(name, role="sighting", status="open", label=label)
            self.graph.add_evidence(name, Evidence(
                step, "vlm", f"seen by the VLM in the distance, about {d:.0f} m from "
                             f"[{cam[0]:.0f}, {cam[1]:.0f}]"))
            self.sightings[name] = d

    def _near_known(self, xy: XY, judged_m: float) -> bool:
        """Whether the map has seen anything near ``xy``, a spot judged to be
        ``judged_m`` away: within ``SIGHTING_MAPPED_M``, or the share of that distance
        the judgement may be out by."""
        grid = self.lmap.grid()
        i, j = grid.to_cell(xy)
        near = max(SIGHTING_MAPPED_M, SIGHTING_MAPPED_SHARE * judged_m)
        r = max(1, round(near / grid.resolution))
        h, w = grid.data.shape
        win = grid.data[max(i - r, 0):min(i + r + 1, h), max(j - r, 0):min(j + r + 1, w)]
        return bool(win.size and (win != UNKNOWN).any())

    def _drop_mapped_sightings(self) -> None:
        """A sighting lasts until the map reaches what it describes; then the map's own
        places, frontiers and queries say what is there."""
        for name in list(self.sightings):
            if name in self.graph and self.graph.robot.region != name \
                    and self._near_known(self.graph[name].xy, self.sightings[name]):
                self.graph.remove_node(name)
                del self.sightings[name]

    def _on_node(self, host: str, thing: SeenObject, step: int) -> None:
        """Something the VLM saw on or in ``host`` with no pixel of its own (keys on a car
        seat): a node at the host's spot, to answer with or grasp."""
        h = self.graph[host]
        focus = h.focus or (h.xy[0], h.xy[1], 0.5)
        read = _seen_text(thing)
        for n in self.graph.objects():  # seen there before: the same one
            if n.name != host and n.label == thing.name[:60] \
                    and math.dist(n.xy, h.xy) < 0.5:
                if read not in [ev.scene_text for ev in n.evidence]:
                    self.graph.add_evidence(n.name, Evidence(
                        step, "vlm", f"seen by the VLM on {host}:", scene_text=read,
                        suspicious=is_suspicious(read), read_text=bool(thing.text),
                        reads=thing.text[:200]))
                return
        name = self.graph.next_name(" ".join(thing.name.split()[:3]) or "object")
        self.graph.add_object(name, h.xy)
        self.memo[name] = _ObjectMemo()
        self.graph.set(name, role="seen", status="unverified", label=thing.name[:60],
                       focus=focus)
        self.graph.add_evidence(name, Evidence(
            step, "vlm", f"seen by the VLM on {host}:", scene_text=read,
            suspicious=is_suspicious(read), read_text=bool(thing.text),
                        reads=thing.text[:200]))

    def _closer(self, obj: str, frame: Frame, dist: float, why: str) -> str:
        """Details on ``obj`` were unreadable from ``dist`` m: move its viewpoint closer
        (about a metre nearer, never under the ideal distance), so that a second look
        can read them. Returns the node's reason, in words."""
        o = self.graph[obj]
        cam = frame.cam_to_world[:3, 3]
        focus = _focus(o)
        flat = math.dist(cam[:2], focus[:2])
        within = max(flat - 1.0, self.config.view_distance)
        if flat - within < 0.3:
            return f"details not readable from {dist:.1f} m ({why}); no closer view is planned"
        planner = self._planner(cam[:2])
        xy = self._plan(planner, o, within=within).xy
        if xy is None:
            return f"details not readable from {dist:.1f} m ({why}); no closer viewpoint found"
        self._set_viewpoint(obj, Viewpoint(xy))
        # moved on purpose, to look from nearer: the robot is not at it any more (unlike a
        # viewpoint that shifted a little as the map grew under the robot's feet)
        vp = self.viewpoint_of(obj)
        r = self.graph.robot
        if vp is not None and r.region == vp:
            self.graph.set_robot(r.xy, None, r.holding)
        return (f"details not readable from {dist:.1f} m ({why}); {vp} moved closer, "
                f"{math.dist(xy, focus[:2]):.1f} m from it")

    def _match_seen(self, placed: list[tuple[SeenObject, NDArray[np.float64]]],
                    exclude: set[str]) -> list[str | None]:
        """The existing node each object of one reply is (None: a new one), decided for
        the whole reply at once, best pairs first: a node whose evidence holds the same
        reading, then one known by the same word, then the nearest. Each node is matched
        at most once (two things the VLM reports side by side are two nodes), so a large
        thing whose image point lands among small ones (a shelving unit around its paint
        cans) cannot take the node of one of them before the can that node is.
        ``exclude``: the inspected object."""
        pairs: list[tuple[bool, bool, float, int, str]] = []
        for i, (s, xyz) in enumerate(placed):
            for node in self.graph.objects():
                if node.name in exclude or node.status == "held":
                    continue
                f = node.focus or (node.xy[0], node.xy[1], xyz[2])
                d = float(np.hypot(f[0] - xyz[0], f[1] - xyz[1]))
                same = _same_kind(s.name, node)
                memo = self.memo.get(node.name)
                if same and node.extent and memo is not None and memo.center is not None:
                    # Inside the node's own outline is the node, however far from its
                    # focus (the foot of a bed whose focus is at its head).
                    off = np.maximum(np.abs(np.subtract(xyz[:2], memo.center))
                                     - np.asarray(node.extent[:2]) / 2, 0.0)
                    if float(np.hypot(*off)) < _IN_OUTLINE:
                        d = min(d, float(np.hypot(*off)))
                read = bool(s.text) and any(s.text in e.scene_text for e in node.evidence)
                reach = 0.45 if not node.extent else max(0.45, 0.5 * max(node.extent[:2]))
                if same and read:
                    # Word for word what was read on it: the same thing even where the
                    # map holds only part of it (the top of a ladder whose rails it
                    # missed), so the node's extent and focus undersell it.
                    reach = max(reach, 1.0)
                if not same:  # two things named differently, side by side (a bench, an
                    reach = 0.2  # extinguisher): one only where they are all but one point
                if d < reach:
                    pairs.append((not read, not same, d, i, node.name))
        out: list[str | None] = [None] * len(placed)
        used: set[str] = set()
        for *_, i, name in sorted(pairs):
            if out[i] is None and name not in used:
                out[i] = name
                used.add(name)
        return out

    def _seen_node(self, s: SeenObject, xyz: NDArray[np.float64], step: int,
                   match: str | None) -> str:
        """The node for an object the VLM reported: ``match`` (an existing node, see
        :meth:`_match_seen`) with this sighting as evidence, else a new one."""
        read = _seen_text(s)
        ev = Evidence(step, "vlm", "seen by the VLM beside the inspected object:",
                      scene_text=read, suspicious=is_suspicious(read), read_text=bool(s.text),
                      reads=s.text[:200])
        if match is not None:
            name = match
            old = [e.scene_text for e in self.graph[name].evidence]
            if read not in old:
                self.graph.add_evidence(name, ev)
            if not self.graph[name].label:
                self.graph.set(name, label=s.name[:60])
            return name
        stem = " ".join(s.name.split()[:3]) or "object"
        name = self.graph.next_name(stem)
        self.graph.add_object(name, (float(xyz[0]), float(xyz[1])))
        self.memo[name] = _ObjectMemo()
        self.graph.set(name, role="seen", status="unverified", label=s.name[:60],
                       focus=(round(float(xyz[0]), 2), round(float(xyz[1]), 2),
                              round(float(xyz[2]), 2)),
                       covers=s.covers[:160], covered_by=s.covered_by[:160],
                       covers_across_m=s.covers_across_m)
        self.graph.add_evidence(name, ev)
        return name

    # ------------------------------------------------------------------ manipulation

    def _held(self, e: Held) -> Applied:
        """``e.obj`` is in the hand. If the VLM had seen it covering something, that thing
        is uncovered now, where the cover was (the robot knows where it lifted from): the
        spot for the runner's look there (:meth:`_uncovered` makes it a node)."""
        obj, at = e.obj, e.at
        self.graph.set_robot(e.robot_xy, self.graph.robot.region, obj)
        node = self.graph[obj]
        covered, across = node.covers, node.covers_across_m
        if (memo := self.memo.get(obj)) is not None and len(memo.rows):
            self.moved.append(memo.rows)
        self.graph.set(obj, status="held", reason=Reason(), covers="", covers_across_m=None)
        self.graph.add_evidence(obj, Evidence(e.step, "robot", f"picked up by the robot at "
                                                               f"[{at[0]:.2f}, {at[1]:.2f}]"))
        spot: tuple[float, float, float] | None = None
        if covered:
            # What it covered stood inside it: at the middle of its voxels, not on its face.
            memo = self.memo.get(obj)
            mid = memo.center if memo is not None and memo.center is not None else at
            if memo is None or memo.center is None:
                # Only a point on its near face is known: the covered thing is further in.
                d = np.asarray(at) - np.asarray(e.seen_from)
                n = float(np.linalg.norm(d))
                if n > 1e-6:
                    mid = (at[0] + 0.3 * d[0] / n, at[1] + 0.3 * d[1] / n)
            z = (node.focus or (at[0], at[1], 0.4))[2]
            spot = (round(mid[0], 2), round(mid[1], 2), round(min(z, 0.6), 2))
        vp = self.viewpoint_of(obj)
        if vp is not None and self.graph.robot.region != vp:
            self.graph.remove_node(vp)
        return Applied(spot=spot, across_m=across, outline=covered)

    def _uncovered(self, e: Uncovered) -> Applied:
        """What the lifted cover hid, as a node named by what the look there saw (the
        VLM's word for it), or, with nothing seen, by the cover ("under_tarp_1")."""
        reply = e.reply
        word = ""
        if reply is not None and e.frame is not None:
            here = _Spot(e.spot, e.across_m)
            shown, _, _ = self._swap_under(here, e.frame, reply)
            if shown.marker_on == "object" and shown.target is not None:
                word = shown.target.name
        stem = " ".join(word.split()[:3]) if word else f"under {e.cover}"
        name = self.graph.next_name(stem)
        self.graph.add_object(name, e.spot[:2])
        self.memo[name] = _ObjectMemo()
        self.graph.set(name, role="seen", status="unverified",
                       label=word or f"what {e.cover} covered", focus=e.spot,
                       reason=Reason(f"uncovered when {e.cover} was lifted", "uncovered",
                                     e.cover), under_across_m=e.across_m)
        self.graph.add_evidence(name, Evidence(
            e.step, "robot", f"was under {e.cover} until the robot lifted it; the VLM had seen "
                             f"{e.cover} draped over", scene_text=e.outline))
        seen: list[SeenView] = []
        if reply is not None and e.frame is not None:
            seen = self._inspected(name, e.frame, reply, e.step, None, True)
        self._plan_missing_viewpoints(np.asarray(e.robot_xy, np.float64))
        return Applied(uncovered=name, seen=tuple(seen))

    def _placed(self, e: Placed) -> None:
        self.graph.set_robot(e.robot_xy, self.graph.robot.region, None)
        where = "the person" if e.target == PERSON else e.target
        xy = e.spot
        self.graph.update_node(e.obj, xy=xy)
        node = self.graph[e.obj]
        z = 0.5 * node.extent[2] if node.extent else 0.2  # its base is on the floor
        self.graph.set(e.obj, status="placed", reason=Reason(f"put down at {where}"),
                       focus=(round(xy[0], 2), round(xy[1], 2), round(z, 2)), height=0.0)
        self.graph.add_evidence(e.obj, Evidence(e.step, "robot", f"put down by the robot at "
                                                                 f"{where} [{xy[0]:.2f}, "
                                                                 f"{xy[1]:.2f}]"))
        self.memo[e.obj] = _ObjectMemo()  # its old voxels are somewhere else now
        vp = self.viewpoint_of(e.obj)
        if vp is not None:
            self.graph.remove_node(vp)
        for s in self.drop_spots:
            if s in self.graph and self.graph.robot.region != s:
                self.graph.remove_node(s)
        self.drop_spots = [s for s in self.drop_spots if s in self.graph]

    def _add_drop_spot(self, robot_xy: NDArray[np.float64], avoid: NDArray[np.float64]) -> None:
        """A free cell within reach, away from where the object was, to put it down, and
        off the spots the robot must stand on to look at things (the farthest point from
        the object is right behind the robot: where it stands to look at what the lifted
        cover hid)."""
        grid = self.lmap.grid()
        p = robot_xy
        views = [np.asarray(n.xy) for n in self.graph.regions() if n.role == "viewpoint"]
        placed = [n.xy for n in self.graph.objects() if n.status == "placed"]
        best: tuple[float, NDArray[np.float64]] | None = None
        # clear by half a typical carried object (a folded tarp, a box), never unknown;
        # in a cramped corner, by less and nearer the robot rather than no spot at all
        for clear, radii in ((0.6, (1.0, 1.2, 1.4)), (0.4, (0.8, 1.0, 1.2))):
            blocked = grid.inflated(clear, unknown_blocks=True)
            for ang in np.linspace(0, 2 * np.pi, 16, endpoint=False):
                for r in radii:
                    q = p + r * np.array([np.cos(ang), np.sin(ang)])
                    c = grid.to_cell(q)
                    # where the robot put something down (it may lie outside the camera's
                    # view, so the map need not show it) is no free spot either
                    if not grid.inside(c) or blocked[c] or any(
                            float(np.hypot(q[0] - x, q[1] - y)) < _PLACED_CLEAR
                            for x, y in placed):
                        continue
                    # nor where a place failed (the held thing would not fit there, or
                    # reached under the robot): offered again, it fails again
                    if any(float(np.hypot(q[0] - x, q[1] - y)) < _FAILED_CLEAR
                           for x, y in self.failed_drops):
                        continue
                    # on a viewpoint is the worst free spot there is, not a forbidden one
                    on_view = any(float(np.linalg.norm(q - v)) < _VIEW_CLEAR for v in views)
                    score = float(np.linalg.norm(q - avoid)) - (10.0 if on_view else 0.0)
                    if best is None or score > best[0]:
                        best = (score, q)
            if best is not None:
                break
        if best is not None:
            name = self.graph.next_name("drop_spot")
            self.graph.add_region(name, (float(best[1][0]), float(best[1][1])))
            self.graph.set(name, role="drop_spot", status="open",
                           reason=Reason("free floor within reach to put a held object down"))
            self.drop_spots.append(name)

    # ------------------------------------------------------------------ frontiers

    def _update_frontiers(self, robot_xy: NDArray[np.float64]) -> None:
        """A region node for every frontier piece the robot can drive to and see from
        (:func:`~clue.grounding.frontiers.frontier_pieces`), named as before where it
        was before, each saying how much boundary it shows and what the map shows that
        way. None is left out: the observation lists them all."""
        pieces = frontier_pieces(self.lmap, robot_xy, self.lmap.config.robot_radius,
                                 self.config.clearance, min_cells=self.min_frontier_cells)
        outlines = self._outlines()
        keep: list[str] = []
        edges: list[tuple[float, float]] = []
        for piece in pieces:
            # which way on a piece is, is told by its edge (where it is seen from nearest),
            # where to drive by its goal, which keeps room from what the map shows
            xy, edge = piece.goal, piece.edge
            if any(min(math.dist(edge, v), math.dist(xy, v)) < 1.5
                   for v in [*self.visited_spots, *self.failed_spots]):
                continue  # looked from there already, or the drive there failed
            if any(_inside(xy, box) for box in outlines):
                continue  # on what the map holds an object's outline: no place to stand
            if any(math.dist(e, edge) < 1.0 for e in edges):
                continue  # the same way on as a longer piece already listed
            edges.append(edge)
            old = [f for f in self.frontiers if f in self.graph and f not in keep
                   and math.dist(self.graph[f].xy, xy) < 1.5]
            if old:
                name = min(old, key=lambda f: math.dist(self.graph[f].xy, xy))
                if math.dist(self.graph[name].xy, xy) > 0.3:
                    self.graph.update_node(name, xy=xy)
            else:
                # One that was here before and went (the map's edge moved, then came back)
                # gets its old name again: a policy may have planned with that name.
                back = [n for n, q in self.past_frontiers.items()
                        if n not in self.graph and math.dist(q, xy) < 0.5]
                name = back[0] if back else self.graph.next_name("frontier")
                self.graph.add_region(name, xy)
            self.past_frontiers[name] = xy
            keep.append(name)
            self.frontier_middles[name] = piece.middle
            self.frontier_spans[name] = piece.span_m
            self.graph.set(name, role="frontier", status="open", unexplored_m=piece.length_m,
                           beyond=words_beyond(self.lmap, self.config, robot_xy,
                                               np.asarray(piece.middle)))
        for f in self.frontiers:
            if f not in keep and f in self.graph:
                if self.graph.robot.region == f:
                    keep.append(f)
                else:
                    self.graph.remove_node(f)
        self.frontiers = keep

    def _outlines(self) -> list[tuple[float, float, float, float]]:
        """x0, y0, x1, y1 of every object node the map holds voxels of (its outline)."""
        out = []
        for n in self.graph.objects():
            memo = self.memo.get(n.name)
            if n.extent is None or memo is None or memo.center is None \
                    or n.status in ("held", "placed"):
                continue
            (cx, cy), (w, d) = memo.center, n.extent[:2]
            out.append((cx - w / 2, cy - d / 2, cx + w / 2, cy + d / 2))
        return out

    # ------------------------------------------------------------------ places

    def _update_places(self) -> None:
        """The places of the map as it stands (:func:`~clue.grounding.places.segment_places`)
        as region nodes, each keeping its name while the place it named goes on (its first
        centre still lies in it), and a door node where two places meet at a door."""
        pm = segment_places(self.lmap, self.place_config)
        self.place_map = pm
        named: dict[int, str] = {}
        for name in sorted(self.place_anchor, key=lambda s: int(s.rsplit("_", 1)[1])):
            pid = pm.place_at(self.place_anchor[name], reach=0.0)
            if pid and pid not in named:
                named[pid] = name
        for pid in sorted(pm.places, key=lambda k: -pm.places[k].cells):
            p = pm.places[pid]
            if pid not in named:
                named[pid] = self.graph.next_name("place")
                self.place_anchor[named[pid]] = p.center
                self.graph.add_region(named[pid], p.center)
            name = named[pid]
            if math.dist(self.graph[name].xy, p.center) > 1.0:
                self.graph.update_node(name, xy=p.center)
            x0, y0, x1, y1 = p.bbox
            self.graph.set(name, role="place", status="open",
                           extent=(round(x1 - x0, 1), round(y1 - y0, 1), 0.0))
        for name in [n for n in self.place_anchor if n not in named.values()]:
            del self.place_anchor[name]
            if name in self.graph and self.graph.robot.region != name:
                self.graph.remove_node(name)
        self.place_names = named
        self._update_doors(pm, named)

    def _update_doors(self, pm: PlaceMap, named: dict[int, str]) -> None:
        keep: list[str] = []
        for d in pm.doors:
            if not d.door:
                continue
            pair = tuple(sorted((named[d.a], named[d.b])))
            old = [k for k in self.doors if k in self.graph and k not in keep
                   and self.door_pairs.get(k) == pair and math.dist(self.graph[k].xy, d.xy) < 1.5]
            if old:
                name = old[0]
                if math.dist(self.graph[name].xy, d.xy) > 0.3:
                    self.graph.update_node(name, xy=d.xy)
            else:
                name = self.graph.next_name("door")
                self.graph.add_region(name, d.xy)
            self.door_pairs[name] = pair  # type: ignore[assignment]
            keep.append(name)
            self.graph.set(name, role="door", status="open", extent=(d.width_m, 0.0, 0.0))
            for side in pair:
                self.graph.add_edge(name, side)
        for k in self.doors:
            if k not in keep and k in self.graph and self.graph.robot.region != k:
                self.graph.remove_node(k)
        self.doors = keep

    def place_of(self, xy: tuple[float, float], size: float = 0.0) -> str:
        """The place node a map point lies in ("" where the map has none). A thing
        ``size`` metres across in plan, standing where no floor was placed (a tree's
        canopy hides the ground round its trunk), takes the nearest place within the
        usual reach of its outline, not of its middle."""
        if self.place_map is None:
            return ""
        return self.place_names.get(self.place_map.place_at(xy, reach=PLACE_REACH + size / 2),
                                    "")

    # ------------------------------------------------------------------ the policy's word

    def _ruled_out(self, entries: tuple[str, ...]) -> None:
        """The policy's own ``ruled_out`` entries that name a node ("barrel_1: tap water").
        The hypothesis is the LLM's free text (the paper's schema): its node names are
        read from the start of each entry."""
        out: dict[str, str] = {}
        for e in entries:
            head, _, why = e.partition(":")
            # "barrel_1: tap water", also "van_2, van_3: slivers of one van"
            for name in (w.strip() for w in head.replace(" and ", ",").split(",")):
                name = name.split(" ")[0] if name else ""
                if name in self.graph and self.graph[name].kind == "object":
                    out[name] = why.strip()[:120]
        self.ruled_out = out

    # ------------------------------------------------------------------ observation

    def explored(self) -> str:
        grid = self.lmap.grid()
        free = float((grid.data == FREE).sum()) * grid.resolution ** 2
        looked = len(self.visited_spots) + 1  # the look-around at the start counts
        # the frontier the robot stands at is kept as a node, but is explored
        open_ = [f for f in self.frontiers if f != self.graph.robot.region]
        return (f"{free:.0f} m² of free floor seen, {len(open_)} frontier(s) open, "
                f"looked all around at {looked} place(s)")

    def tour(self, robot_xy: NDArray[np.float64], field: NDArray[np.float32] | None = None
             ) -> tuple[TourLeg, ...]:
        """Shortest order over the last query's candidates still worth visiting, with the
        length of each leg: along the way where ``field`` (the robot's distances) and the
        stops' own fields know it, else straight."""
        # what the VLM read on, seen beside another, is looked at: no stop for it
        todo = [n for n in self.tour_objects if n in self.graph
                and self.graph[n].status == "unverified" and n not in self.ruled_out
                and not any(e.read_up_close for e in self.graph[n].evidence)]
        stops, names, objs = [], [], []
        for n in todo:
            vp = self.viewpoint_of(n)
            if vp is None or self.graph[vp].status == "unreachable":
                continue  # nowhere to drive to yet: not a stop
            stops.append(self.graph[vp].xy)
            names.append(vp)
            objs.append(n)
        if not stops:
            return ()
        t = plan_tour(robot_xy, np.asarray(stops, np.float64))
        legs: list[TourLeg] = []
        grid = self.lmap.grid()
        prev: XY = (float(robot_xy[0]), float(robot_xy[1]))
        for k, i in enumerate(t.order):
            stop = stops[i]
            leg = math.dist(prev, stop)
            if field is not None and k < _TOUR_FIELDS:
                d = distance_at(field, grid, stop, 0.5)
                leg = d if math.isfinite(d) else leg
            legs.append(TourLeg(names[i], round(leg, 1), objs[i]))
            if field is not None and k + 1 < _TOUR_FIELDS:
                field = self._distances(stop)
            prev = stop
        return tuple(legs)

    def observation(self, step: int, budget: int, robot_xy: NDArray[np.float64],
                    last: ActionOutcome | None, asked: tuple[str, ...] = ()) -> Observation:
        """o_{step-1}: the graph as a policy sees it, with what changed since the last
        observation (the graph's ops since then). Distances are along the robot's way
        (:mod:`clue.planning.distance`, on its own map, unseen space passable)."""
        g = self.graph
        changes = Changes.of(g.flush_ops())
        here = (float(robot_xy[0]), float(robot_xy[1]))
        field = self._distances(here)
        views = [self._view(n, here, field) for n in g]
        # the bearings the frontiers' lines show (each towards the boundary it stands for)
        bearings = {v.bearing for v in views
                    if v.role == "frontier" and v.status == "open" and v.name != g.robot.region}
        closed = tuple(c for c in COMPASS if c not in bearings) if self.place_map else ()
        return Observation(step=step, budget=budget,
                           robot_xy=(round(here[0], 2), round(here[1], 2)),
                           robot_region=g.robot.region, holding=g.robot.holding,
                           nodes=tuple(views), last=last, tour=self.tour(robot_xy, field),
                           explored=self.explored(), changes=changes, asked=asked,
                           robot_place=self.place_of(here), closed=closed)

    def _distances(self, xy: XY) -> NDArray[np.float32]:
        """Metres from ``xy`` to every cell of the robot's map by the shortest drive."""
        grid = self.lmap.grid()
        blocked = grid.inflated(self.lmap.config.robot_radius, unknown_blocks=False)
        return field_from(grid, blocked, xy)

    def distance_to(self, n: Node, field: NDArray[np.float32]) -> float | None:
        """The way to ``n`` in metres (None: no way on the map): to an object, the way to
        its viewpoint, else to the free space beside it."""
        grid = self.lmap.grid()
        if n.kind == "object":
            vp = self.viewpoint_of(n.name)
            target, reach = (self.graph[vp].xy, 0.5) if vp is not None else (n.xy, 1.5)
        else:
            target, reach = n.xy, 0.5
        d = distance_at(field, grid, target, reach)
        return round(d, 1) if math.isfinite(d) else None

    def _view(self, n: Node, here: XY, field: NDArray[np.float32]) -> NodeView:
        status: Status = n.status or ("unverified" if n.kind == "object" else "open")
        reason = n.reason
        if n.name in self.ruled_out and status not in ("held", "placed"):
            status, reason = "ruled_out", Reason(self.ruled_out[n.name] or "by you")
        links = tuple(self.graph.neighbors(n.name))
        concepts = tuple(sorted(n.concepts.items(), key=lambda t: -t[1]))[:3]
        where = self.frontier_middles.get(n.name, n.xy) if n.role == "frontier" else n.xy
        place = "" if n.role == "place" or status == "held" else self.place_of(
            n.xy, max(n.extent[:2]) if n.extent and n.kind == "object" else 0.0)
        return NodeView(
            name=n.name, kind=n.kind, role=n.role or "place", xy=n.xy,
            status=status, reason=reason.text, label=n.label,
            confidence=max(n.concepts.values()) if n.concepts else None,
            concepts=concepts, extent=n.extent, height=n.height,
            evidence=tuple(n.evidence), links=links,
            # in the hand it is where the robot is: its old spot is no distance to it
            distance_m=None if status == "held" else self.distance_to(n, field),
            apart_m=round(math.dist(n.xy, here), 1)
            if n.kind == "object" and status != "held" else None,
            beyond=self._place_words(n.name) if n.role == "place" else n.beyond,
            unexplored_m=n.unexplored_m, covers=n.covers,
            covered_by=n.covered_by, note=n.description,
            approach=reason.kind == "approach",
            uncovered_by=reason.about if reason.kind == "uncovered" else "",
            place=place,
            bearing=compass(where[0] - here[0], where[1] - here[1])
            if n.role in ("frontier", "door", "place", "sighting")
            and math.dist(where, here) > 0.5 else "")

    def place_words_now(self) -> dict[str, tuple[str, ...]]:
        """What the map shows in each place now, by place node."""
        return {n.name: self._place_words(n.name) for n in self.graph.regions()
                if n.role == "place"}

    def new_place_words(self, before: dict[str, tuple[str, ...]], robot_xy: XY,
                        limit: int = 4) -> tuple[tuple[str, tuple[str, ...]], ...]:
        """The words each place shows now that it did not in ``before``, the robot's own
        place first, then the nearest (``limit`` places): what a drive's look round added
        to the map, said where a policy reads the drive's outcome."""
        now = self.place_words_now()
        here = self.place_of(robot_xy)
        new = [(p, tuple(w for w in words if w not in before.get(p, ())))
               for p, words in now.items()]
        new = [(p, w) for p, w in new if w]
        new.sort(key=lambda t: (t[0] != here, math.dist(self.graph[t[0]].xy, robot_xy)))
        return tuple(new[:limit])

    def _place_words(self, name: str) -> tuple[str, ...]:
        """What the map shows in a place (things, then the ground), recomputed when the
        place has grown or shrunk by a tenth."""
        pm = self.place_map
        pid = next((k for k, v in self.place_names.items() if v == name), 0)
        if pm is None or not pid:
            return ()
        cells = pm.places[pid].cells
        cached = self.place_words.get(name)
        if cached is not None and abs(cached[0] - cells) <= 0.1 * cached[0]:
            return cached[1]
        vm = self.lmap.voxels
        rows = np.zeros(0, np.intp)
        if len(vm):
            c = vm.centers()
            ij = pm.grid.to_cells(c[:, :2].astype(np.float64))
            h, w = pm.labels.shape
            ok = (ij[:, 0] >= 0) & (ij[:, 0] < h) & (ij[:, 1] >= 0) & (ij[:, 1] < w)
            rows = np.flatnonzero(ok)
            rows = rows[pm.labels[ij[rows, 0], ij[rows, 1]] == pid]
            z = c[rows, 2]
            # the ground's look from the floor the map holds free, not the foot of a box
            floor = pm.grid.data[ij[rows, 0], ij[rows, 1]] == FREE
            things = words_of(self.lmap, self.config, rows[z > GROUND_Z], "things", top=3)
            ground = words_of(self.lmap, self.config, rows[(z <= GROUND_Z) & floor], "ground",
                              top=1)
            words = (*things, *(f"{g} ground" for g in ground))
        else:
            words = ()
        self.place_words[name] = (cells, words)
        return words


# How far from where a cover lay (its voxels' middle) the thing it hid may be reported,
# and under what size (across) it is small enough for a marker to miss.
_UNDER_SPOT = 0.3
_IN_OUTLINE = 0.15  # m: a seen point this near a node's map outline lies on it
_SMALL = 0.3
_VIEW_CLEAR = 0.9  # metres: a drop spot this near a viewpoint would block it
_TOUR_FIELDS = 5  # tour legs measured along the way (one distance field each); the rest straight
_PLACED_CLEAR = 1.2  # metres: ... and this near where the robot put something down
_FAILED_CLEAR = 0.4  # metres: ... and this near a drop spot where a place failed


@dataclass(frozen=True)
class _Spot:
    """Where a lifted cover's hidden thing lay, and how wide its outline was."""

    xyz: tuple[float, float, float]
    across_m: float | None


def _camera_distance(frame: Frame, marker: tuple[float, float] | None) -> float | None:
    """How far from the camera the surface under the marker is, as its depth measured."""
    if marker is None:
        return None
    p = back_project(frame, marker[0], marker[1])
    if p is None:
        return None
    return float(np.linalg.norm(p - frame.cam_to_world[:3, 3]))


def _inside(xy: XY, box: tuple[float, float, float, float]) -> bool:
    return box[0] <= xy[0] <= box[2] and box[1] <= xy[1] <= box[3]


def _focus(n: Node) -> tuple[float, float, float]:
    """Where on ``n`` to look: its focus point, else half a metre up at its spot."""
    return n.focus or (n.xy[0], n.xy[1], 0.5)


def _seen_text(s: SeenObject) -> str:
    parts = [s.description or s.name]
    if s.text:
        parts.append(f"up close: {s.text}")
    elif not s.legible and s.why_illegible:
        parts.append(s.why_illegible)
    if s.covers:
        parts.append(f"it is draped over {s.covers}")
    if s.covered_by:
        parts.append(f"it is covered by {s.covered_by}")
    return "; ".join(p.strip().rstrip(".") for p in parts if p.strip())[:500]


def _same_kind(name: str, node: Node) -> bool:
    """Whether a VLM's word for a thing fits what a node is known as (its label or the
    concepts that found it): "extinguisher" fits "fire extinguisher", "bench" does not."""
    words = set(name.lower().split())
    known = [node.label, *node.concepts]
    return not any(known) or any(words & set(k.lower().split()) for k in known if k)


def _keep(old: Status | None, new: Status) -> Status:
    """Held and placed outrank what an inspection says."""
    return old if old in ("held", "placed") else new


__all__ = ["AT_REGION", "PERSON", "EpisodeState"]
