"""The offline rule-based policy: a deterministic stand-in for the LLM.

It exists so that the demo, CI and the benchmark run with no API key, and it is a lower
bound on what an LLM policy should do. It sees what an LLM sees: the task text and the
typed :class:`~clue.policy.observation.Observation` whose ``render()`` an LLM is sent
(a test checks that every field it reads is in that text). By concern:

- reading: :mod:`clue.policy.task_reading` (the sentence model against a lexicon of
  nouns) turns the task, and the Oracle's instructions, into what to look for;
- judging: :mod:`clue.policy.judge` decides whether what was read on a node satisfies
  the task, on typed fields and the task's own words, never on the exact wording of the
  runner or the simulated VLM;
- searching: :mod:`clue.policy.search` picks the next candidate and the frontier;
- acting: the rules here, and the little the policy remembers between steps.

``step`` tries an ordered list of small rules; the first that returns an action wins.
The rules follow CLUE's loop: query, inspect candidates in tour order, rule out, lift
what covers something, use weak and seen objects, look under occluders, explore towards
frontiers whose far side resembles the task, grasp or place when the task asks, answer.
Scene text flagged as suspicious (or that reads like an instruction to the robot) is
never evidence.

Its output is labelled: every hypothesis goal starts with ``[offline rule policy]``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

from clue.llm.base import Message, Usage
from clue.policy.actions import Action, Answer, Goto, Grasp, Inspect, Place, Query
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Confirmed, Hypothesis, Hypothesized
from clue.policy.judge import FIT_LOW, Verdict, evidence_of_itself, judge
from clue.policy.observation import (
    ActionOutcome,
    NodeView,
    Observation,
    TourLeg,
    is_suspicious,
    stem,
)
from clue.policy.search import choose_frontier, next_candidate
from clue.policy.task_reading import (
    TaskReading,
    cover_word,
    read_instructions,
    read_task,
    similarity,
)

__all__ = ["LABEL", "RulePolicy"]

LABEL = "[offline rule policy]"

# Functional tasks: with a plausible fit (between judge.FIT_LOW and judge.FIT) in hand, this
# many more frontiers before settling on it.
_HEDGE = 1
_SEEN_FIT = 0.5  # an object the VLM named this like the target concept is worth a look
_PLACE_FIT = 0.5  # a node this like the place the task names is that place
_CLOSE = 1.8  # metres: near enough to inspect or grasp without driving first
_AT = 0.3  # metres: at a region
_UNDER = 1.0  # metres: objects this close to a lifted occluder were under it
_VISITED = 2.0  # metres: a frontier this near one driven to is that one again
_LANDMARK_VISITS = 2  # drives to what the instructions send the robot to, at most
_KEEP_SEARCHING = 2  # actions kept for taking and answering when searching on
_ANSWER_READ = 160  # characters of what was read, in the answer
_OUT_OF_USE = ("ruled_out", "unreachable")
_GONE = ("held", "placed")

Rule = Callable[[Observation], "tuple[Action, str] | None"]


def _a(noun: str) -> str:
    return f"{'an' if noun[:1].lower() in 'aeiou' else 'a'} {noun}"


class _Actions:
    """A set of actions, compared by value (an action is a pydantic model, and an
    ``answer``'s list of nodes keeps it from hashing)."""

    def __init__(self) -> None:
        self._items: list[Action] = []

    def __contains__(self, action: object) -> bool:
        return action in self._items

    def add(self, action: Action | None) -> None:
        if action is not None and action not in self._items:
            self._items.append(action)

    def discard(self, action: Action | None) -> None:
        if action in self._items:
            self._items.remove(action)


class RulePolicy:
    """Implements :class:`clue.policy.base.Policy` without an LLM."""

    name = "rule"

    def __init__(self, explore_rounds: int = 5, occluder_queries: int = 3,
                 instructions: list[str] | None = None, covers_after: int = 2) -> None:
        self.explore_rounds = explore_rounds
        self.covers_after = covers_after  # fruitless rounds before covers in view are asked
        self.occluder_queries = occluder_queries  # covers worth a query, likeliest first
        self.instructions = instructions  # the Oracle's step-by-step instructions
        self.reset("")

    def reset(self, task: str) -> None:
        self.task = task
        self.reading: TaskReading | None = None
        self.queried: list[str] = []  # every concept asked so far (empty queries leave no trace)
        self.requery: list[str] = []  # concepts to ask again: the map has grown
        self.verdicts: dict[str, Verdict] = {}
        self.ruled: dict[str, str] = {}  # name -> reason, carried into the hypothesis
        self.chosen: str | None = None
        # where frontiers driven to were: frontier names are renumbered as the map grows
        self.visited: list[tuple[float, float]] = []
        self.explored = 0
        self.hedged_from: int | None = None  # explorations when a plausible fit was found
        self.lifting: str | None = None  # an occluder being lifted
        self.lifted: set[str] = set()  # occluders lifted (or that would not come up)
        self.reinspect: set[str] = set()  # inspected before what covered them was lifted
        self.closer: set[str] = set()  # inspected once with details unreadable
        self.seen_covers: list[str] = []  # kinds of covering seen so far, in order
        self.map_covers: list[str] = []  # likely coverings the map shows beyond frontiers
        self.failed = _Actions()  # actions that failed or were rejected: not repeated
        self.retried = _Actions()  # drives tried again after their goal was moved
        self.from_aside = _Actions()  # grasps / places tried from close by, off the viewpoint
        self.aside_failed = _Actions()  # ... that failed there: from the viewpoint next
        self.tour: tuple[TourLeg, ...] = ()
        self.landmark_visits: set[str] = set()  # landmark nodes driven to
        self.asked_again: set[str] = set()  # asked again when all else was done
        self.explored_at_requery = 0
        self.turn = 0  # drives that asked an earlier kind again
        self.note = ""

    # ------------------------------------------------------------------ the loop
    @property
    def rules(self) -> list[Rule]:
        """The rules in the order they are tried."""
        # The last call first: with one action left, answering beats any other step.
        return [self._last_call, self._put_aside, self._deliver, self._take_chosen,
                self._lift, self._inspect_open, self._requery, self._query_primary,
                self._query_named_cover, self._inspect_weak, self._query_covers_in_view,
                self._query_landmark, self._explore, self._settle,
                self._query_occluders, self._query_secondary, self._keep_searching,
                self._give_up]

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        obs = observation
        if self.reading is None:
            self.task = task
            self.reading = read_task(task)
            if self.instructions:
                self.reading = read_instructions(self.reading, self.instructions)
        self._learn(obs)
        for rule in self.rules:
            out = rule(obs)
            if out is not None and out[0] not in self.failed:
                action, why = out
                break
        else:
            action, why = self._answer(obs, None, "nothing left to try")
        if isinstance(action, Query):
            self.queried.append(action.concept)
        self.note = why
        return PolicyStep(hypothesis=self._hypothesis(obs), action=action, usage=Usage(),
                          calls=0, prompt=[Message("user", "(offline rule policy: no prompt)")],
                          reply="", notes=[why])

    # ------------------------------------------------------------------ bookkeeping
    def _learn(self, obs: Observation) -> None:
        """Update the little the policy keeps from what the observation shows."""
        last = obs.last
        if obs.tour:
            self.tour = obs.tour
        if last is not None and (last.rejected or (not last.ok and last.kind != "query")) \
                and not self._moved_on(obs, last):
            # not a query that found nothing: once the map has grown it may find something
            if last.action in self.from_aside:
                # tried from where the robot stood, not from the viewpoint: try it there
                self.from_aside.discard(last.action)
                self.aside_failed.add(last.action)
            else:
                self.failed.add(last.action)
                if last.kind == "grasp" and last.target == self.lifting:
                    self.lifted.add(last.target)  # it will not come up: leave it
            if last.kind == "grasp" and last.target == self.lifting:
                self.lifting = None
        if (last is not None and last.ok and last.kind == "place" and self.lifting is not None
                and obs.holding is None):  # the outcome's target may be the place, not it
            self._uncovered(obs, self.lifting)
        if last is not None and last.kind == "inspect" and last.ok:
            self.reinspect.discard(last.target)
        if last is not None and last.rechecked:
            # the runner asked these again with the new view: no action spent on them
            asked = {c for c, _ in last.rechecked}
            kept = [c for c in self.requery if c not in asked]
            if self.requery and not kept and last.kind == "goto":
                # the runner asked that one already: the next kind it did not ask
                kept = self._next_again(asked)
            self.requery = kept
        elif last is not None and last.kind == "goto" and not last.ok:
            self.requery = []  # the drive failed where it stood: the map has seen nothing new
        # coverings the map shows beyond a frontier: the map's guesses, so only those the
        # task's reading already counts as likely covers (asked after those seen as objects)
        assert self.reading is not None
        for f in obs.regions():
            for b in f.beyond if f.role == "frontier" else ():
                if b in self.reading.occluders and b not in self.map_covers:
                    self.map_covers.append(b)
        # kinds of covering seen as objects (named by the VLM or found by a query): kept,
        # as the node may drop out of view by the time it matters
        for n in obs.objects():
            if n.label and n.status not in _GONE + _OUT_OF_USE \
                    and not is_suspicious(n.label) and (w := cover_word(n.label)) \
                    and w not in self.seen_covers:
                self.seen_covers.append(w)
        for n in obs.objects():
            if n.status in _OUT_OF_USE:
                self.ruled.setdefault(n.name, n.reason or n.status.replace("_", " "))
            elif n.status == "inspected":
                self._judge(obs, n)
            elif n.role == "seen" and any(e.source == "vlm" and e.scene_text
                                          for e in n.shown_evidence):
                # Read in passing, beside the marked object ("also in view: a poster
                # that reads ..."): what was read can confirm it, as an inspection's
                # would. Seen from aside it is never ruled out on that alone.
                was = self.ruled.get(n.name)
                self._judge(obs, n)
                if was is None:
                    self.ruled.pop(n.name, None)

    def _moved_on(self, obs: Observation, last: ActionOutcome) -> bool:
        """A failed drive whose goal the runner moved to the next best spot (a viewpoint
        too close to an obstacle): the same action now goes somewhere new; once."""
        if last.kind != "goto" or last.rejected or last.action in self.retried:
            return False
        r = obs.node(last.target)
        if r is None or r.role != "viewpoint" or r.status == "unreachable":
            return False
        self.retried.add(last.action)
        return True

    def _uncovered(self, obs: Observation, occluder: str) -> None:
        """The occluder is down: what stood under it is worth another look."""
        self.lifted.add(occluder)
        self.lifting = None
        was = obs.node(occluder)
        # The runner names what the lift uncovered; only when it did not, ask the map again.
        uncovered = [n for n in obs.objects() if n.uncovered_by == occluder]
        self.requery = [] if uncovered else self._asked_again()
        self.reinspect.update(n.name for n in uncovered)
        for n in obs.objects():
            near = was is not None and math.hypot(n.xy[0] - was.xy[0],
                                                  n.xy[1] - was.xy[1]) <= _UNDER
            if n.name != occluder and (near or n.covered_by) and n.name not in self.ruled:
                self.reinspect.add(n.name)

    def _asked_again(self) -> list[str]:
        """What to ask the map again once it has grown: the task's own concepts asked
        so far (not every cover and related kind: each query costs an action)."""
        assert self.reading is not None
        return [c for c in self.reading.primary[:1] if c in self.queried]

    def _next_again(self, skip: set[str]) -> list[str]:
        """After a drive, one kind asked before it, in turn: the runner asks the map again
        only with the latest few queries, so a purpose's earlier kinds ("charger", asked
        before the lot was seen) would never be asked where they can be found."""
        assert self.reading is not None
        r = self.reading
        pool = [c for c in dict.fromkeys(r.primary + r.secondary if r.functional
                                         and not self.instructions else r.primary[:1])
                if c in self.queried and c not in skip]
        if not pool:
            return []
        self.turn += 1
        return [pool[(self.turn - 1) % len(pool)]]

    def _evidence(self, obs: Observation, n: NodeView) -> str:
        """What the VLM saw and read on ``n``, each part of it (a label, a note) that
        speaks to the reader left out (:func:`~clue.policy.judge.evidence_of_itself`):
        flagged or not, a note is evidence of nothing, the label beside it still is."""
        parts = [e.scene_text for e in n.shown_evidence if e.source == "vlm" and e.scene_text]
        last = obs.last
        if (last is not None and last.kind == "inspect" and last.target == n.name
                and last.answer):
            parts.append(last.answer)
        if n.label:
            parts.insert(0, n.label)
        return " ".join(dict.fromkeys(t for p in parts if (t := evidence_of_itself(p))))

    def _judge(self, obs: Observation, n: NodeView) -> None:
        """Confirm, rule out or keep ``n`` on what was read on it."""
        assert self.reading is not None
        r = self.reading
        text = self._evidence(obs, n)
        old = self.verdicts.get(n.name)
        if old is not None and old.evidence == text:
            return
        v = Verdict(text)
        self.verdicts[n.name] = v
        if n.name in self.ruled or n.name in self.lifted:
            return
        if n.covers:
            return  # an occluder: lift it, it is not the answer itself
        latest = next((e for e in reversed(n.shown_evidence) if e.source == "vlm"), None)
        if latest is not None and latest.unreadable:
            # seen but its details not read (too far, cut off): look once more, from the
            # closer viewpoint the runner sets; never judged on what could not be read
            if n.name not in self.closer:
                self.closer.add(n.name)
                self.reinspect.add(n.name)
            return
        last = obs.last
        if (last is not None and last.kind == "inspect" and last.target == n.name
                and last.marker_on and last.marker_on not in ("object", "unknown")):
            self.ruled[n.name] = f"the inspection saw the {last.marker_on}, not an object"
            return
        if not text:
            return  # nothing read (too far, covered): neither confirmed nor ruled out
        if self._only_occluder(n):
            self.ruled[n.name] = "covers nothing"
            return
        label = n.label if evidence_of_itself(n.label) else ""
        v = self.verdicts[n.name] = judge(
            r, self.task, text, label, instructed=bool(self.instructions),
            read=any(e.read_text for e in n.shown_evidence))
        if v.ruled_out:
            self.ruled[n.name] = v.ruled_out
        if v.confirmed and self.chosen is None:
            self.chosen = n.name

    def _only_occluder(self, n: NodeView) -> bool:
        """A candidate only occluder queries found (it was looked for as a cover)."""
        assert self.reading is not None
        # A kind the task looks for is never only a cover ("bin" for where waste goes).
        occ = set(self.reading.occluders) - set(self.reading.primary)
        return bool(n.concepts) and all(c in occ for c, _ in n.concepts)

    def _usable(self, obs: Observation, n: NodeView) -> bool:
        """Not ruled out, reachable, not a lifted occluder, and its evidence not only
        suspicious text."""
        if n.name in self.ruled or n.status in _OUT_OF_USE or n.name in self.lifted:
            return False
        vp = self._viewpoint(obs, n)
        return vp is None or vp.status != "unreachable"

    def _viewpoint(self, obs: Observation, n: NodeView) -> NodeView | None:
        for link in n.links:
            r = obs.node(link)
            if r is not None and r.kind == "region":
                return r
        return None

    @staticmethod
    def _at(obs: Observation, region: NodeView | None) -> bool:
        """Whether the robot stands at ``region`` (a viewpoint, say)."""
        return region is not None and (obs.robot_region == region.name
                                       or obs.distance(region) <= _AT)

    def _go_or(self, obs: Observation, n: NodeView, action: Action) -> Action | None:
        """``action`` if the robot is at ``n``'s viewpoint or close to ``n``, else a drive
        to that viewpoint (None if there is none and the robot is far)."""
        vp = self._viewpoint(obs, n)
        if self._at(obs, vp):
            self.from_aside.discard(action)
            return action
        # Taking or putting down needs no line of sight, only reach: from close by the
        # behaviour steps up to it itself (a drive first would be an action spent).
        # Once that failed, the viewpoint is the way.
        if isinstance(action, Grasp | Place) and obs.distance(n) <= _CLOSE \
                and action not in self.aside_failed:
            self.from_aside.add(action)
            return action
        if obs.distance(n) <= _CLOSE and (vp is None or Goto(region=vp.name) in self.failed):
            return action
        if vp is None or vp.status == "unreachable":
            return None
        return Goto(name="goto", region=vp.name)

    def _fits_target(self, n: NodeView) -> bool:
        """A VLM-seen object whose name is like what the task looks for."""
        assert self.reading is not None
        if not n.label or is_suspicious(n.label):
            return False
        return any(similarity(c, n.label) >= _SEEN_FIT for c in self.reading.primary)

    def _best(self, obs: Observation) -> NodeView | None:
        """The best judged object that may be answered (never a ruled-out one)."""
        ok = [n for n in obs.objects() if n.name in self.verdicts and self._usable(obs, n)
              and not n.covers and self.verdicts[n.name].evidence]
        if not ok:
            return None
        return max(ok, key=lambda n: self.verdicts[n.name].score)

    def _question(self) -> str:
        return ("What is this, and what do its labels, markings or text say? The task is: "
                f"{self.task.strip()}")

    def _answer(self, obs: Observation, name: str | None, why: str) -> tuple[Action, str]:
        """The answer as a person reads it: what was found, why, and what it reads."""
        if name is None:
            return Answer(name="answer", text=f"I could not find it: {why}.", objects=[]), why
        node = obs.node(name)
        label = evidence_of_itself(node.label) if node is not None else ""
        what = f"{name}, {_a(label)}" if label and label != stem(name) else name
        read = self._reading(node) if node is not None else ""
        said = f" What I read on it: \u201c{read}\u201d." if read else ""
        return Answer(name="answer", text=f"{what}: {why}.{said}", objects=[name]), why

    @staticmethod
    def _reading(n: NodeView, limit: int = _ANSWER_READ) -> str:
        """The latest text the VLM read on ``n`` (what steers left out), cut at a word."""
        read = next((t for e in reversed(n.shown_evidence) if e.source == "vlm"
                     and e.read_text and (t := evidence_of_itself(e.scene_text))), "")
        if len(read) <= limit:
            return read
        return read[:limit].rsplit(" ", 1)[0].rstrip(" ,;:") + " \u2026"

    def _query_next(self, pool: Iterable[str], why: str) -> tuple[Action, str] | None:
        for c in pool:
            if c not in self.queried:
                return Query(name="query", concept=c), why.format(c=c)
        return None

    @property
    def _nothing_to_lift(self) -> bool:
        """Step-by-step instructions that never say to lift anything: the target is in
        plain view, and a cover is not worth an action."""
        assert self.reading is not None
        return bool(self.instructions) and not self.reading.lift_named

    @property
    def _wants_object(self) -> bool:
        assert self.reading is not None
        return self.reading.fetch or bool(self.reading.place_target)

    # ------------------------------------------------------------------ the rules
    def _put_aside(self, obs: Observation) -> tuple[Action, str] | None:
        """Holding an occluder: put it down at a drop spot, out of the way."""
        held = obs.holding
        if held is None or held == self.chosen:
            return None
        self.lifting = held
        spots = [s for s in obs.with_role("drop_spot") if s.status not in _OUT_OF_USE]
        if not spots:
            spots = [s for s in obs.with_role("person", "place") if s.status not in _OUT_OF_USE]
        if not spots:
            return None
        spot = min(spots, key=lambda s: obs.distance(s))
        place = Place(name="place", object=held, target=spot.name)
        if place in self.failed and obs.robot_region != spot.name:
            return Goto(name="goto", region=spot.name), f"go to {spot.name} to put {held} down"
        return place, f"put {held} aside to uncover what it hides"

    def _deliver(self, obs: Observation) -> tuple[Action, str] | None:
        """Holding the target: carry it where the task says, or answer holding it."""
        assert self.reading is not None
        chosen = self.chosen
        if chosen is None or obs.holding != chosen:
            return None
        if not self.reading.place_target:
            return self._answer(obs, chosen, "found it and I am holding it")
        target = self._place_node(obs)
        if target is None:
            q = self._query_next(self.reading.place_target, "where to put it: look for {c}")
            return q or self._answer(obs, chosen, "holding it; found no place to put it")
        place = Place(name="place", object=chosen, target=target.name)
        if place in self.failed:
            return self._answer(obs, chosen, f"holding it; could not put it at {target.name}")
        go = self._go_or(obs, target, place)
        if go is None or (isinstance(go, Goto) and go in self.failed):
            go = place  # no way closer: try from here
        return go, f"carry {chosen} to {target.name}"

    def _place_node(self, obs: Observation) -> NodeView | None:
        assert self.reading is not None
        want = self.reading.place_target[0]
        pool = [n for n in obs.nodes if n.name != self.chosen and n.role not in
                ("viewpoint", "frontier", "drop_spot") and n.name not in self.ruled
                and n.status != "unreachable"]
        scored = [(similarity(want, n.label or stem(n.name)),
                   n) for n in pool]
        good = [(s, n) for s, n in scored if s >= _PLACE_FIT]
        return max(good, key=lambda t: t[0])[1] if good else None

    def _take_chosen(self, obs: Observation) -> tuple[Action, str] | None:
        """The target is confirmed: fetch it if the task asks, else answer."""
        if self.chosen is None:  # another confirmed one, once the first was ruled out
            self.chosen = next((n.name for n in obs.objects() if n.name in self.verdicts
                                and self.verdicts[n.name].confirmed and self._usable(obs, n)),
                               None)
        chosen = self.chosen
        node = obs.node(chosen) if chosen else None
        if chosen is None or node is None:
            return None
        if node.status == "placed" or not self._wants_object:
            return self._answer(obs, chosen, "it matches the task")
        grasp = Grasp(name="grasp", object=chosen)
        act = self._go_or(obs, node, grasp)
        if grasp in self.failed or act is None or act in self.failed:
            # The task needs it in hand: what cannot be picked up (or reached) cannot do
            # what it asks. Look on for another.
            self.ruled[chosen] = ("it could not be picked up" if grasp in self.failed
                                  else "I could not get to it") + ", and the task needs it"
            self.chosen = None
            return None
        return act, f"{chosen} matches; pick it up"

    def _last_call(self, obs: Observation) -> tuple[Action, str] | None:
        """Few actions left: take and answer the best verified candidate rather than
        run out (never a ruled-out one)."""
        best = self._best(obs)
        left = obs.actions_left
        # What a lifted cover hid, not yet looked at, is a better guess than anything
        # seen but not confirmed: the cover was lifted because the target may be under it.
        if left <= 1 and not self._wants_object and (
                best is None or not self.verdicts[best.name].confirmed):
            hidden = [n for n in obs.objects() if n.uncovered_by
                      and n.name in self.reinspect and self._usable(obs, n)]
            if hidden:
                return self._answer(obs, hidden[-1].name,
                                    "few actions left: what the lifted cover hid")
        if left <= 1 and (best is None or self.verdicts[best.name].score < FIT_LOW):
            return self._answer(obs, None, "no action left and nothing verified")
        if best is None or self.verdicts[best.name].score < FIT_LOW or left > 2:
            return None
        if left == 2 and self._wants_object and obs.holding is None:
            grasp = Grasp(name="grasp", object=best.name)
            if self._go_or(obs, best, grasp) is grasp:
                self.chosen = best.name
                return grasp, f"few actions left: take the best candidate, {best.name}"
            return None
        if left <= 1:
            return self._answer(obs, best.name, "few actions left: the best candidate so far")
        return None

    def _lift(self, obs: Observation) -> tuple[Action, str] | None:
        """Something inspected covers something: lift it (go, grasp; ``_put_aside``
        places it)."""
        assert self.reading is not None
        if obs.holding is not None or self._nothing_to_lift:
            return None
        if any(n.name in self.reinspect and self._usable(obs, n) and n.status not in _GONE
               for n in obs.objects()):
            return None  # what the last lift uncovered first: it may be the one
        if self.reading.functional and self._more_in_plain_view(obs):
            return None  # a purpose is served by what is in view first: covers come last
        pool = [n for n in obs.objects() if n.covers and n.name not in self.lifted
                and n.status not in _OUT_OF_USE + _GONE
                and (n.status == "inspected" or n.role == "seen")]
        n = next_candidate(obs, pool)
        if n is None:
            return None
        grasp = Grasp(name="grasp", object=n.name)
        act = self._go_or(obs, n, grasp)
        if act is None or act in self.failed:
            self.lifted.add(n.name)  # no way to it: leave it
            return None
        if act is grasp:
            self.lifting = n.name
        return act, f"{n.name} covers something ({n.covers}): lift it"

    def _more_in_plain_view(self, obs: Observation) -> bool:
        """A fit for the purpose in hand, a candidate not yet looked at, or a frontier
        still to explore."""
        best = self._best(obs)
        if best is not None and self.verdicts[best.name].score >= FIT_LOW:
            return True
        if any(n.status == "unverified" and n.role == "candidate" and self._usable(obs, n)
               for n in obs.objects()):
            return True
        return self.explored < self.explore_rounds and bool(self._frontiers_left(obs))

    def _visit(self, obs: Observation, pool: list[NodeView], why: str
               ) -> tuple[Action, str] | None:
        while pool:
            # standing at a node's viewpoint already: look at it before driving on
            here = [n for n in pool if self._at(obs, self._viewpoint(obs, n))]
            n = here[0] if here else next_candidate(obs, pool, self.tour)
            assert n is not None
            act = self._go_or(obs, n, Inspect(name="inspect", object=n.name,
                                              question=self._question()))
            if act is not None and act not in self.failed:
                return act, why.format(n=n.name)
            self.ruled.setdefault(n.name, "could not get to it")
            pool.remove(n)
        return None

    def _inspect_open(self, obs: Observation) -> tuple[Action, str] | None:
        """Candidates not yet inspected, objects the VLM saw that look like the target,
        and objects that were under a lifted occluder: in tour order."""
        pool = [n for n in obs.objects() if self._usable(obs, n) and n.status not in _GONE
                and not self._landmark_only(n)
                and (n.name in self.reinspect
                     or (n.status == "unverified"
                         and (n.role == "candidate"
                              or (n.role == "seen" and self._fits_target(n)))))]
        return self._visit(obs, pool, "is {n} the one?")

    def _requery(self, obs: Observation) -> tuple[Action, str] | None:
        """The map has grown (explored, an occluder lifted): ask it again."""
        if self.requery:
            c = self.requery.pop(0)
            return Query(name="query", concept=c), f"look again for {c}"
        return None

    def _query_primary(self, obs: Observation) -> tuple[Action, str] | None:
        assert self.reading is not None
        r = self.reading
        # A purpose can be served by any of the kinds the reading ranked, and a query
        # costs one action where a frontier costs two: ask each once before driving off.
        # (Step-by-step instructions name what to query: those alone, then explore.)
        pool = r.primary + r.secondary if r.functional and not self.instructions else r.primary
        return self._query_next(pool, "where could a {c} be?")

    def _query_named_cover(self, obs: Observation) -> tuple[Action, str] | None:
        """Step-by-step instructions that say what to lift: look for it next."""
        assert self.reading is not None
        if not self.reading.lift_named:
            return None
        return self._query_next(self.reading.occluders, "the instructions say to lift a {c}")

    def _settle(self, obs: Observation) -> tuple[Action, str] | None:
        """Functional tasks: with every candidate checked and nothing left to explore,
        the best fit for the purpose is the answer."""
        assert self.reading is not None
        best = self._best(obs)
        if not self.reading.functional or best is None:
            return None
        if self.verdicts[best.name].score < FIT_LOW:
            return None
        self.chosen = best.name
        return self._take_chosen(obs)

    def _inspect_weak(self, obs: Observation) -> tuple[Action, str] | None:
        """No candidate left: check the map's near misses."""
        pool = [n for n in obs.with_role("weak_candidate") if n.status == "unverified"
                and self._usable(obs, n) and not self._landmark_only(n)]
        return self._visit(obs, pool, "a weak match: is {n} the one?")

    def _query_occluders(self, obs: Observation) -> tuple[Action, str] | None:
        """Nothing matched: the target may be hidden under something."""
        assert self.reading is not None
        if self.reading.functional or self._nothing_to_lift:
            return None
        if not self.verdicts and self.explored < self.explore_rounds and any(
                not self._was_visited(f) for f in obs.with_role("frontier")):
            return None  # nothing of the kind seen yet: more of the place first, not covers
        # coverings the robot has seen first: the target is likelier under a crate seen
        # on the lawn than under a canvas nobody saw
        pool = list(dict.fromkeys([*self._covers_in_view(),
                                   *self.reading.occluders[: self.occluder_queries]]))
        return self._query_next(pool, "the target may be hidden: look for a {c} over it")

    def _query_covers_in_view(self, obs: Observation) -> tuple[Action, str] | None:
        """A few rounds of exploring found nothing of the kind, while coverings are in
        view (the VLM named one, or the map shows one that way): the target may be
        under one of those, and asking costs one action where the remaining frontiers
        cost two each. Coverings nobody saw wait until the place is explored."""
        assert self.reading is not None
        if self.reading.functional or self.verdicts or self.explored < self.covers_after \
                or self._nothing_to_lift:
            return None
        return self._query_next(self._covers_in_view(),
                                "nothing found yet, and a {c} is in view: the target may "
                                "be under it")

    def _landmark_only(self, n: NodeView) -> bool:
        """A node only landmark queries found: a place to go to, not a candidate."""
        assert self.reading is not None
        marks = set(self.reading.landmarks)
        return bool(marks) and bool(n.concepts) and all(c in marks for c, _ in n.concepts)

    def _query_landmark(self, obs: Observation) -> tuple[Action, str] | None:
        """Two rounds of exploring found no target: look for what the instructions send
        the robot to (a shelf the jars stand on), and drive to it once (at most twice in
        all); from there the runner asks the map for the target again. (After one round
        the map has seen too little: "the teacher's desk" finds the pupils' desks.)"""
        assert self.reading is not None
        if self.explored < 2:
            return None
        q = self._query_next(self.reading.landmarks, "the instructions send me to a {c}")
        if q is not None or len(self.landmark_visits) >= _LANDMARK_VISITS:
            return q
        pool = [n for n in obs.objects() if self._landmark_only(n) and self._usable(obs, n)
                and n.name not in self.landmark_visits]
        while pool:
            n = next_candidate(obs, pool, self.tour)
            assert n is not None
            pool.remove(n)
            self.landmark_visits.add(n.name)
            vp = self._viewpoint(obs, n)
            if vp is not None and vp.status != "unreachable" and not self._at(obs, vp) \
                    and Goto(region=vp.name) not in self.failed:
                return Goto(name="goto", region=vp.name), f"go to {n.name}, where it should be"
        return None

    def _query_secondary(self, obs: Observation) -> tuple[Action, str] | None:
        assert self.reading is not None
        return self._query_next(self.reading.secondary, "maybe a {c} will do")

    def _explore(self, obs: Observation, beyond_rounds: bool = False
                 ) -> tuple[Action, str] | None:
        """See more of the place: the frontier whose far side looks most like the task,
        against how far it is. Visited frontiers are not revisited. ``beyond_rounds``:
        past :attr:`explore_rounds` (every other rule has had its turn)."""
        assert self.reading is not None
        if self.explored >= self.explore_rounds and not beyond_rounds:
            return None
        if self.reading.functional:
            # A purpose with a plausible fit in hand (the VLM saw scissors, for "something
            # to cut with"): one more look round for a better one, not five, then settle.
            best = self._best(obs)
            if best is not None and self.verdicts[best.name].score >= FIT_LOW:
                if self.hedged_from is None:
                    self.hedged_from = self.explored
                if self.explored - self.hedged_from >= _HEDGE:
                    return None
        want = list(dict.fromkeys(self.reading.primary + self.reading.secondary
                                  + self.reading.place_target))
        pool = [f for f in self._frontiers_left(obs) if f.name != obs.robot_region]
        if not pool:
            return None

        covers = [] if self.reading.functional else self.reading.occluders[:self.occluder_queries]
        f = choose_frontier(obs, pool, want, covers, self.reading.heading)
        self.visited.append(f.xy)
        self.explored += 1
        self.requery = self._next_again(set())
        that_way = f" (that way: {', '.join(f.beyond[:3])})" if f.beyond else ""
        return Goto(name="goto", region=f.name), f"explore towards {f.name}{that_way}"

    def _frontiers_left(self, obs: Observation) -> list[NodeView]:
        """Frontiers neither driven to nor found unreachable."""
        return [f for f in obs.with_role("frontier") if not self._was_visited(f)
                and f.status not in ("visited", "unreachable")]

    def _covers_in_view(self) -> list[str]:
        """Kinds of covering seen as objects, then those the map shows beyond frontiers."""
        return list(dict.fromkeys([*self.seen_covers, *self.map_covers]))

    def _was_visited(self, f: NodeView) -> bool:
        return any(math.dist(f.xy, xy) < _VISITED for xy in self.visited)

    def _keep_searching(self, obs: Observation) -> tuple[Action, str] | None:
        """Every rule has had its turn and actions are left: see more of the place
        (each drive asks the map the latest queries again, and what it shows is
        inspected) rather than answer with actions unused; then ask the task's own
        kinds again, which the runner no longer does once newer queries pushed them out."""
        if obs.actions_left <= _KEEP_SEARCHING:
            return None
        out = self._explore(obs, beyond_rounds=True)
        if out is not None:
            return out
        assert self.reading is not None
        again = [c for c in self.reading.primary if c in self.queried
                 and c not in self.asked_again]
        if again and self.explored > self.explored_at_requery:
            self.asked_again.add(again[0])
            self.explored_at_requery = self.explored
            return Query(name="query", concept=again[0]), f"look again for {again[0]}"
        # ...then the next kinds the task reading ranked: another word may name it
        return self._query_next(self.reading.further, "maybe a {c} will do")

    def _give_up(self, obs: Observation) -> tuple[Action, str] | None:
        best = self._best(obs)
        if best is not None and self.verdicts[best.name].score >= FIT_LOW:
            return self._answer(obs, best.name, "the best candidate found")
        return self._answer(obs, None, "no candidate matched the task")

    # ------------------------------------------------------------------ hypothesis
    def _hypothesis(self, obs: Observation) -> Hypothesis:
        assert self.reading is not None
        r = self.reading
        goal = (f"{LABEL} find {' / '.join(r.primary[:2]) or 'the target'}"
                + (f" matching '{r.qualifier}'" if r.qualifier and not r.functional else "")
                + (f" and put it at {r.place_target[0]}" if r.place_target
                   else " and bring it" if r.fetch else ""))
        open_nodes = [n.name for n in obs.objects() if n.status == "unverified"
                      and n.name not in self.ruled and n.role in ("candidate", "weak_candidate")]
        return Hypothesis(
            goal=goal,
            confirmed=Confirmed(objects=[self.chosen] if self.chosen else [], regions=[]),
            hypothesized=Hypothesized(entities=open_nodes + self.requery,
                                      ruled_out=[f"{k}: {v}" for k, v in self.ruled.items()]),
            uncertainties=[self.note] if self.note else [],
        )
