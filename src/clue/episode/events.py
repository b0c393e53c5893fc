"""What happened, as typed events: the executor's reports to the episode's state.

The executor runs behaviours on the robot and grounds queries in the map; each thing it
learns is one of these events, and :meth:`clue.episode.state.EpisodeState.apply` turns it
into graph facts. The executor never writes the graph itself, so the graph has one
writer, and every change to it has a named cause.
"""

from __future__ import annotations

from dataclasses import dataclass

from clue.grounding import GroundingResult
from clue.policy.observation import SeenView
from clue.types import Frame
from clue.vlm.base import Inspection

XY = tuple[float, float]


@dataclass(frozen=True)
class PersonWaits:
    """The person who gave the task waits here (the robot's start)."""

    xy: XY


@dataclass(frozen=True)
class RobotAt:
    """Where the robot stands now; ``arrived_at`` the region it just drove to (if it
    arrived), ``holds`` whether its hand is full."""

    xy: XY
    holds: bool
    arrived_at: str | None = None


@dataclass(frozen=True)
class Found:
    """A concept grounded in the map (``step``'s query, or the runner asking it again:
    ``asked_again``, whose weak matches are left out and whose finds extend the tour
    hint rather than replace it)."""

    result: GroundingResult
    step: int
    asked_again: bool = False


@dataclass(frozen=True)
class Inspected:
    """The VLM's reply on ``obj``, seen in ``frame`` with the marker at pixel ``marker``;
    ``in_sight``: the robot looked from the object's own viewpoint (one with a clear line
    of sight), so a marker that met no object says the object is not there."""

    obj: str
    frame: Frame
    reply: Inspection
    step: int
    marker: tuple[float, float] | None = None
    in_sight: bool = True


@dataclass(frozen=True)
class LookedAt:
    """The VLM's description of the view towards region ``region`` (a frontier, a door,
    a place): what it reports becomes object nodes, as in any look."""

    region: str
    frame: Frame
    reply: Inspection
    step: int


@dataclass(frozen=True)
class SawFar:
    """What the VLM made out in the distance in ``frame`` (``reply.far``, beyond the depth
    camera's range): each thing a sighting to head for, placed by its bearing in the image
    and the distance the VLM estimated."""

    frame: Frame
    reply: Inspection
    step: int


@dataclass(frozen=True)
class Uncovered:
    """The robot lifted ``cover`` and looked where it lay (``spot``, x y z): ``reply`` is
    the VLM's on that spot, or None when no look could be made."""

    cover: str
    spot: tuple[float, float, float]
    across_m: float | None  # how wide the outline under the cover was
    outline: str  # the VLM's words for that outline, when it saw the cover
    frame: Frame | None
    reply: Inspection | None
    step: int
    robot_xy: XY


@dataclass(frozen=True)
class MapGrew:
    """The map has seen more from ``robot_xy``: the frontiers and/or the viewpoints of
    objects that have none yet are planned again."""

    robot_xy: XY
    frontiers: bool = True
    viewpoints: bool = True


@dataclass(frozen=True)
class DriveFailed:
    """A goto to ``region`` failed for ``reason``, the robot now at ``robot_xy``."""

    region: str
    reason: str
    robot_xy: XY


@dataclass(frozen=True)
class LookedAround:
    """The robot drove to ``region`` (a frontier, or a place: to see what lies there)
    and looked all around there."""

    region: str


@dataclass(frozen=True)
class Held:
    """``obj`` is in the hand, picked up where it lay (``at``); ``seen_from`` is where the
    robot stood before it stepped in to grasp, ``robot_xy`` where it stands now."""

    obj: str
    step: int
    at: XY
    seen_from: XY
    robot_xy: XY


@dataclass(frozen=True)
class GraspFailed:
    obj: str
    reason: str


@dataclass(frozen=True)
class Placed:
    """``obj`` is down at ``spot``, put at or beside node ``target``."""

    obj: str
    target: str
    spot: XY
    step: int
    robot_xy: XY


@dataclass(frozen=True)
class PlaceFailed:
    """Putting the held object down at ``target`` failed."""

    target: str
    robot_xy: XY


@dataclass(frozen=True)
class DropSpotWanted:
    """The robot holds something: offer a free spot within reach, away from ``avoid``."""

    robot_xy: XY
    avoid: XY


@dataclass(frozen=True)
class RuledOut:
    """The policy's hypothesis: its ``ruled_out`` entries ("barrel_1: tap water")."""

    entries: tuple[str, ...]


Event = (PersonWaits | RobotAt | Found | Inspected | LookedAt | SawFar | MapGrew | DriveFailed
         | LookedAround | Held | Uncovered | GraspFailed | Placed | PlaceFailed
         | DropSpotWanted | RuledOut)


@dataclass(frozen=True)
class Applied:
    """What an event made of the graph, for the executor's outcome: the object nodes a
    grounding found (``nodes``, ``weak``), the objects an inspection reported (``seen``),
    what a lift uncovered (``uncovered``), and what was done in words (``said``)."""

    nodes: tuple[str, ...] = ()
    weak: tuple[str, ...] = ()
    seen: tuple[SeenView, ...] = ()
    uncovered: str | None = None
    said: str = ""
    # Held: where what the cover hid lay (x y z), its outline's width and the VLM's words
    # for it, for the look the runner takes there
    spot: tuple[float, float, float] | None = None
    across_m: float | None = None
    outline: str = ""
