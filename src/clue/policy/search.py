"""Where to go next: which candidate to look at, and which frontier to explore.

Both read only the observation a policy is given: the tour hint, the robot's distances,
and what each frontier's "that way" names.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from clue.planning.tour import plan_tour
from clue.policy.observation import NodeView, Observation, TourLeg
from clue.policy.task_reading import similarity

BEYOND_FLOOR = 0.45  # frontier choice: what lies beyond counts from this similarity on
DIST_SCALE = 40.0  # frontier choice: every 40 m of driving costs 1.0 of similarity
AHEAD = 0.3  # frontier choice: the frontier furthest the way the instructions point
SPREAD = 0.3  # metres: frontiers closer together than this along a heading are level


def next_candidate(obs: Observation, nodes: Iterable[NodeView],
                   tour: Sequence[TourLeg] = ()) -> NodeView | None:
    """Which of ``nodes`` to visit next: the earliest in the tour (a leg names the
    object it is the viewpoint of, or the object itself), ties by straight-line distance
    from the robot; with no tour, the nearest; when only some are on the tour (the
    candidates of another query), the first of a shortest tour over all of them from
    the robot. The path experiment measures this."""
    rank: dict[str, int] = {}
    for i, leg in enumerate(tour):
        rank.setdefault(leg.object or leg.node, i)
    pool = list(nodes)
    if not pool:
        return None
    if rank and not all(n.name in rank for n in pool) and len(pool) > 1:
        # Candidates of several queries, the tour only some: one tour over all of them
        # from here, so the robot does not cross the place and back between two tours.
        order = plan_tour(obs.robot_xy, [n.xy for n in pool]).order
        return pool[order[0]]
    return min(pool, key=lambda n: (rank.get(n.name, len(rank)), obs.distance(n)))


def choose_frontier(obs: Observation, pool: Sequence[NodeView], want: Sequence[str],
                    covers: Sequence[str], heading: tuple[float, float] | None) -> NodeView:
    """The frontier of ``pool`` whose far side looks most like what is wanted (or like a
    covering the target may be under), against how far it is; ``heading`` (a unit x, y)
    is the way the instructions point."""
    # The way the instructions point (north, the west end): how far along it each
    # frontier lies, 0 for the hindmost to 1 for the foremost, outweighs 12 m of
    # driving, so the robot heads where it was sent rather than to the room next door.
    ahead: dict[str, float] = {}
    if heading is not None and len(pool) > 1:
        hx, hy = heading
        along = {f.name: f.xy[0] * hx + f.xy[1] * hy for f in pool}
        lo, hi = min(along.values()), max(along.values())
        if hi - lo > SPREAD:
            ahead = {k: (v - lo) / (hi - lo) for k, v in along.items()}

    def toward(f: NodeView) -> tuple[str, ...]:
        # What is seen that way, and in the place the frontier opens from (a frontier at
        # the edge of the yard the tractors stand in leads on to more of the yard).
        home = obs.node(f.place) if f.place and f.place != obs.robot_place else None
        return f.beyond + (home.beyond if home is not None else ())

    def value(f: NodeView) -> float:
        words = toward(f)
        sim = max((similarity(b, c) for b in words for c in want), default=0.0)
        hid = max((similarity(b, c) for b in words for c in covers), default=0.0)
        # Unrelated words score 0.2-0.35 against anything ("chair" and "bin" against
        # "hand truck"): below the floor a "that way" word is noise, and choosing by
        # it would send the robot across the map past the room next door. Coverings
        # that way may hide the target: worth half as much as the target itself.
        gain = max(0.0, sim - BEYOND_FLOOR, 0.5 * (hid - BEYOND_FLOOR))
        room = math.log1p(f.unexplored_m or 0.0) / 20  # a tie-breaker, not the rule
        return gain - obs.distance(f) / DIST_SCALE + room + AHEAD * ahead.get(f.name, 0.0)

    return max(pool, key=value)
