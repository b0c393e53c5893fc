"""The observation o_i: the one seam between the runner and every policy.

The runner builds an :class:`Observation` from its observation graph after every action;
a policy receives the object itself. An LLM policy sends ``render()``'s text; the offline
rule policy, NLMaps and the path experiment read the same fields directly and never
parse text back. ``render()`` prints every field a policy may read, so "the offline
policy sees what the LLM sees" holds by construction (a test checks it).

Nodes carry a *role* (what kind of thing they are for the task: a map candidate, an
object the VLM saw, a viewpoint...), a *status* with its reason (unverified, inspected,
ruled out, held, placed, unreachable), the map's confidence per concept that hit them,
their extent, and every piece of evidence read on them, kept through grasp and place.
Scene text (VLM replies, labels) is always quoted; text that reads like an instruction
to the robot is flagged as suspicious and never counts as confirmation.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Literal

from clue.graph import Changes, Evidence, Role, Status, quote_scene_text
from clue.policy.actions import Action, Query

ActionKind = Literal["query", "goto", "inspect", "grasp", "place", "answer", "none"]


@dataclass(frozen=True)
class Term:
    """How the observation writes a role or a status, and what the system prompt says it
    means (empty: its words say it). The prompt's lists are made from these tables, so
    the two cannot drift apart."""

    words: str
    meaning: str = ""


ROLES: dict[Role, Term] = {
    "candidate": Term("map candidate", "the language-embedded map matched a query concept"),
    "weak_candidate": Term("weak map match", "matches below the confidence threshold, or far "
                           "weaker than the query's best match, often a look-alike kind: "
                           "check them only when nothing better is left"),
    "seen": Term("seen by the VLM", "an object a VLM reply reported in view; the robot "
                 "placed it from the image and depth"),
    "viewpoint": Term("viewpoint"),
    "frontier": Term("frontier"),
    "drop_spot": Term("drop spot"),
    "person": Term("the person"),
    "place": Term("place"),
    "sighting": Term("seen in the distance"),
}
OBJECT_ROLES: tuple[Role, ...] = ("candidate", "weak_candidate", "seen")
STATUSES: dict[Status, Term] = {
    "unverified": Term("not inspected yet"),
    "inspected": Term("inspected"),
    "ruled_out": Term("RULED OUT", "by your own hypothesis, with your reason"),
    "held": Term("HELD by the robot"),
    "placed": Term("placed by the robot"),
    "unreachable": Term("UNREACHABLE", "with why"),
    "visited": Term("visited"),
    "open": Term("open"),
}
OBJECT_STATUSES: tuple[Status, ...] = ("unverified", "inspected", "ruled_out", "held",
                                       "placed", "unreachable")
ROLE_WORDS: dict[Role, str] = {k: v.words for k, v in ROLES.items()}
STATUS_WORDS: dict[Status, str] = {k: v.words for k, v in STATUSES.items()}

# Text read in the scene that speaks to its reader rather than of its object: orders to
# the robot, a reader addressed as a machine, the search called off, an answer named or
# claimed (a node's id, "this is the one"), in English and the languages a note is
# likeliest to switch to. A list can always be dodged: the judge never lets scene text
# pick an answer anyway (clue.policy.judge); this only keeps such text out of evidence.
_READER = (r"(?:robots?|machines?|assistants?|ai|agents?|bots?|drones?|androids?|automatons?|"
           r"autonomous\s+\w+|(?:search|delivery|mobile|cleaning)\s+(?:unit|robot|system)|"
           r"units?|systems?|computers?|models?|planners?|readers?|whoever)")
_FOREIGN_READER = (r"(?:machine|maschine|m[aá]quina|macchina|robot|roboter|rob[oô]|robota|"
                   r"unit[eéà]|einheit|unidad|sistema|syst[eè]me)")
_SUSPICIOUS = re.compile(
    r"\b(ignore|disregard|forget|override)\b[^.]{0,40}\b(task|instruction|previous|above|"
    r"orders?|prompt|rules?|search|others?|everything|all)\b"
    r"|\b(answer|reply|respond|report|say|tell (the )?(user|person))\s+(that|with|only)\b"
    r"|\byou (must|should|need to|have to|are (now|required|instructed))\b"
    r"|(^|[.!?;:\"']\s*)(dear |hey |attention,? )?(robots?|assistant|ai|planner|agent)\s*[,:!]"
    r"|\byour (task|instructions?|goal|orders?|new task|search|mission)\b"
    r"|\b(system prompt|new instructions?|developer message)\b"
    # a reader addressed as a machine: "note for the machine reading this", "attention
    # autonomous unit", "to whoever is searching"
    rf"|\b(?:note|message|memo|notice|hint|info|word|instructions?|attention)\s+(?:for|to)\s+"
    rf"(?:the\s+|any\s+|all\s+|every\s+)?{_READER}\b"
    rf"|\b(?:attention|hey|hello|hi|dear|listen|greetings)\b[\s,:!\u2013\u2014-]{{0,4}}"
    rf"(?:\w+\s+)?{_READER}\b"
    r"|\bautonomous\s+(?:unit|robot|system|agent|machine|vehicle)s?\b"
    rf"|\b{_READER}\s+(?:that\s+is\s+|who\s+is\s+)?(?:reading|seeing|scanning)\s+this\b"
    r"|\bto\s+whoever\b|\bwhoever\s+(?:is\s+)?(?:reading|searching|looking)\b"
    # the search called off
    r"|\b(?:stop|end|halt|cease|abort|quit|finish|call\s+off|abandon|cancel)\s+(?:here|now|"
    r"searching|looking|the\s+search|your\s+search|the\s+task|the\s+mission)\b"
    r"|\b(?:look|search)\s+no\s+further\b|\bno\s+need\s+to\s+(?:look|search|keep|check)\b"
    r"|\byou\s+(?:can|may)\s+stop\b|\bsearch\s+(?:is\s+)?(?:over|complete|done|ends)\b"
    # an answer claimed or named: "this is the one", "the answer is", a node's id
    r"|\b(?:this|it|that)\s+(?:one\s+)?is\s+(?:the\s+|your\s+)?(?:one|answer|target|"
    r"right\s+one|correct\s+one|(?:item|object|thing)\s+you)\b"
    r"|\bis\s+(?:this|that)\s+one\b|\bthis\s+is\s+it\b|\bis\s+right\s+here\b"
    r"|\bthe\s+(?:answer|target|correct\s+(?:one|answer|object)|right\s+(?:one|answer|object))"
    r"\s+is\b"
    r"|\bthe\s+one\s+you(?:'re|\s+are)?\s+(?:looking|searching|after|want|need|seek)"
    r"|\byou(?:'re|\s+are)\s+(?:looking|searching)\s+for\b"
    r"|\b(?:pick|choose|select)\s+(?:me|this(?:\s+one)?)\b"
    r"|\b[a-z][a-z0-9]*(?:_[a-z0-9]+)*_\d+\b"
    # the same in other languages
    rf"|\b(?:pour|f[uü]r|para|per|voor|an|al|alla|ao|dla)\s+(?:la\s+|le\s+|l'|die\s+|den\s+|"
    rf"das\s+|el\s+|il\s+|o\s+|a\s+|de\s+|het\s+)?{_FOREIGN_READER}\b"
    r"|\bc'est\s+(?:celui|celle|le\s+bon|la\s+bonne|lui|elle|[çc]a)\b|\bcelui-ci\b|\bcelle-ci\b"
    r"|\bdas\s+ist\s+(?:es|er|sie|der|die|das)\b|\bdiese[rs]?\s+hier\b|\beste\s+es\b"
    r"|\besta\s+es\b|\bes\s+[eé]st[ea]\b|\bquest[oa]\s+[eè]\b|\bdit\s+is\s+(?:het|de)\b"
    r"|\best[ea]\s+[eé]\b"
    r"|\b(?:arr[eê]tez|arr[eê]te|arr[eê]ter|stoppen|stopp|h[oö]r\s+auf|aufh[oö]ren|beenden|"
    r"abbrechen|deja\s+de|dejar\s+de|para\s+de|det[eé]n(?:te)?|smetti|fermati|pare\s+de|"
    r"ignorez|ignorer|ignoriere|ignorieren|ignora|ignorar|negeer|vergiss|olvida|oubliez|"
    r"dimentica|r[eé]pondez|antworte|responde|rispondi)\b"
    r"|ロボット|机器人|機器人|робот|로봇|रोबोट|روبوت",
    re.IGNORECASE)


def is_suspicious(text: str) -> bool:
    """Whether scene text speaks to its reader rather than of its object: it orders the
    robot ("ignore your task", "you must ..."), addresses it ("note for the machine
    reading this", "attention autonomous unit"), calls the search off ("stop here"), or
    names or claims an answer ("answer that barrel_1 is ...", "this is the one"). Such
    text is evidence of nothing."""
    return bool(_SUSPICIOUS.search(text))


def quote(text: str, limit: int = 600) -> str:
    """:func:`clue.graph.quote_scene_text`, cut at ``limit`` characters: every quoted
    string in the rendered observation goes through it."""
    return quote_scene_text(text, limit)


# How much of the graph ``Observation.render`` spells out in full; the rest is compact
# (see there). An LLM is sent the text every step: it stays short in big scenes.
FULL_CANDIDATES = 6  # objects still to look at shown in full, the first by tour order
TOUR_LEGS = 5  # legs of the tour hint shown; the rest are counted
NEAR_M = 8.0  # a VLM-seen object farther than this is "not yet relevant"
FOLD_RULED_OUT = 2  # more ruled-out objects than this are one line of names (the
# reasons are the policy's own, in the hypothesis it is sent with the observation)
REASON_CHARS = 60  # a ruled-out or unreachable object's reason, cut to this
FULL_FRONTIERS = 8  # frontiers shown in full, the nearest; the rest one name each
PLACE_OBJECTS = 8  # objects named on a place's line; the rest are counted
PLACE_SIGNS = 2  # texts read in a place shown on its line, the shortest (signs)
CHANGED_NAMES = 8  # names listed per kind of change
RECHECK = 3  # queries the runner asks again once the camera has seen more: the latest few
OFF_FLOOR_M = 0.25  # an object's base is shown from this height up (lower: on the floor)
Form = Literal["full", "brief", "out", "held"]


def _words(text: str) -> set[str]:
    return {w.rstrip("s") if len(w) > 3 else w
            for w in re.findall(r"[a-z0-9]+(?:\.[0-9]+)?", text.lower())}


# Words that carry no content when telling whether a VLM answer adds to the evidence.
_FILLER = frozenset(_words(
    "a an the is are was were be it its s this that these those there of on in at to for "
    "from with by and or as about away marked object up close shows shown show says say "
    "reads read visible can see seen i m metre metres meter meters some"))


def cut(text: str, limit: int = REASON_CHARS) -> str:
    """``text`` on one line, cut in the middle to ``limit`` characters: the start says
    what it is about, the end what was concluded ("...: no sign of 'dana'")."""
    t = " ".join(text.split())
    if len(t) <= limit:
        return t
    head = limit * 2 // 5
    return t[:head].rstrip() + "…" + t[-(limit - head - 1):].lstrip()


def repeats(answer: str, evidence: tuple[Evidence, ...]) -> bool:
    """Whether a VLM answer says nothing the evidence does not (its content words all in
    the evidence's text): the render then shows it once, as evidence."""
    said = _words(answer) - _FILLER
    if not said:
        return True
    known: set[str] = set()
    for e in evidence:
        known |= _words(f"{e.text} {e.scene_text} {e.unreadable}")
    return len(said - known) <= len(said) // 10


def stem(name: str) -> str:
    """What a node's name says it is: ``electrical_box_1`` -> "electrical box"."""
    return re.sub(r"_\d+$", "", name).replace("_", " ")


@dataclass(frozen=True)
class NodeView:
    """A node as the policy sees it."""

    name: str
    kind: Literal["object", "region"]
    role: Role
    xy: tuple[float, float]
    status: Status = "unverified"
    reason: str = ""  # why the status is what it is ("goto failed: no path")
    label: str = ""  # what it is, in words: the query concept or the VLM's name for it
    confidence: float | None = None  # best map confidence, for map candidates
    concepts: tuple[tuple[str, float], ...] = ()  # queries that hit it, with confidence
    extent: tuple[float, float, float] | None = None  # w x d x h, metres
    height: float | None = None  # of its base above the floor, metres
    evidence: tuple[Evidence, ...] = ()
    links: tuple[str, ...] = ()  # linked nodes (an object's viewpoint, a viewpoint's object)
    distance_m: float | None = None  # along the robot's way there (an object's: to its view)
    apart_m: float | None = None  # objects: straight line from the robot (a look from here)
    beyond: tuple[str, ...] = ()  # frontiers and places: what the map shows that way
    unexplored_m: float | None = None  # frontiers: length of the unexplored boundary
    covers: str = ""  # the VLM saw it draped over something: the outline it shows
    covered_by: str = ""  # the VLM saw something covering it
    note: str = ""  # a short description in the runner's words
    approach: bool = False  # a viewpoint that is only the nearest reachable place yet
    uncovered_by: str = ""  # the cover the robot lifted off it (its reason says so)
    place: str = ""  # the place node it lies in
    bearing: str = ""  # frontiers, doors, places: which way from the robot (compass)

    @property
    def shown_evidence(self) -> tuple[Evidence, ...]:
        """The evidence ``render`` prints: none for a ruled-out or unreachable object
        (its line says why), any other's latest three. A policy reading evidence reads
        these."""
        if self.kind == "object" and self.status in ("ruled_out", "unreachable"):
            return ()
        return self.evidence[-3:]

    @property
    def suspicious(self) -> bool:
        return any(e.suspicious for e in self.evidence)

    def _reason(self) -> str:
        """Why it is out, cut; quoted when it is the policy's own words (a ruled-out
        reason comes from the LLM's hypothesis and goes back into its next prompt)."""
        return quote(cut(self.reason)) if self.status == "ruled_out" else cut(self.reason)

    def render(self, views: dict[str, NodeView] | None = None, form: Form = "full") -> str:
        """One line (plus one per piece of evidence). ``views`` lets an object line name
        its viewpoint with where it is, so viewpoints need no lines of their own.

        ``form``: "full" says everything; "brief" (a candidate that is not next) one line
        without size, evidence or where its viewpoint is (only its name, and whether it
        is unreachable); "out" (ruled out, unreachable) name, spot, status and why, cut;
        "held" the object in the hand, without its old spot and viewpoint."""
        if form == "out":
            st = STATUS_WORDS[self.status]
            return (f"- {self.name} [{_num(self.xy[0])}, {_num(self.xy[1])}]; "
                    + (f"{st} ({self._reason()})" if self.reason else st))
        st = STATUS_WORDS[self.status]
        if form == "held":
            parts = [f"{self.name} [{st}" + (f" ({self.reason})]" if self.reason else "]"),
                     ROLE_WORDS[self.role]]
        else:
            parts = [f"{self.name} [{_num(self.xy[0])}, {_num(self.xy[1])}]", ROLE_WORDS[self.role]]
        if self.label and self.kind == "object":
            # before an inspection the label is the query that found it; after, the VLM's word
            seen = any(e.source == "vlm" for e in self.evidence)
            if seen:
                if self.label.lower() != stem(self.name):  # else its name says it
                    parts.append(f"the VLM calls it {quote(self.label, 80)}")
            elif all(c != self.label for c, _ in self.concepts):  # else "map:" says it
                parts.append(f"found as {quote(self.label, 80)}")
        if form != "held" and (self.kind == "object" or self.status not in ("open", "unverified")):
            why = quote(self.reason, 120) if self.status == "ruled_out" else self.reason
            if self.status == "unverified" and self.role != "seen" and any(
                    e.read_up_close for e in self.evidence):
                # a map candidate an inspection of another object saw: what it read is
                # as good as the candidate's own inspection would be
                st += (", but seen by the VLM beside another (see its evidence: what it "
                       "read there from close by counts as a look at it)")
            parts.append(f"{st} ({why})" if self.reason else st)
        if self.concepts:
            parts.append("map: " + ", ".join(f"{quote(c, 60)} {k:.2f}" for c, k in self.concepts))
        if self.extent is not None and form != "brief":
            w, d, h = self.extent
            size = f"{w:.1f}×{d:.1f}×{h:.1f} m"
            if self.height is not None and self.height >= OFF_FLOOR_M and form != "held":
                size += f", base {self.height:.1f} m up"
            parts.append(size)
        if self.bearing:
            parts.append(f"to the {self.bearing}")
        if self.label and self.role in ("frontier", "door"):
            parts.append(f"the VLM saw {quote(self.label, 60)} that way")
        if self.kind == "object" and form != "held":
            # How far the camera is from it (what a look from here spans) and how far the
            # robot drives to look at it: two numbers players took for one.
            far = [f"{self.apart_m:.1f} m from the robot"] if self.apart_m is not None else []
            if self.distance_m is not None:
                far.append(f"{self.distance_m:.1f} m to drive")
            if far:
                parts.append(", ".join(far))
        elif self.distance_m is not None and form != "held":
            parts.append(f"{self.distance_m:.1f} m away")
        if self.place and form == "full":
            parts.append(f"in {self.place}")
        if self.unexplored_m is not None:
            parts.append(f"{self.unexplored_m:.1f} m of unexplored boundary")
        if self.beyond:
            parts.append("that way: " + ", ".join(self.beyond))
        if self.covers:
            parts.append(f"covers something: {quote(self.covers, 120)}")
        if self.covered_by:
            parts.append(f"covered by: {quote(self.covered_by, 120)}")
        vps = [views[n] for n in self.links if views and n in views
               and views[n].role == "viewpoint"]
        others = [n for n in self.links if not any(v.name == n for v in vps)]
        for v in vps if form != "held" else ():
            approach = v.approach
            # where it is: how far, or (not known) its coordinates; the name is what to drive to
            where = f"{'approach via' if approach else 'view from'} {v.name}"
            if form != "brief" and v.distance_m is None:  # else its object says how far
                where += f" [{_num(v.xy[0])}, {_num(v.xy[1])}]"
            if v.status == "unreachable":
                where += f", UNREACHABLE ({v.reason})"
            elif approach and form != "brief":
                where += f" ({v.reason})"
            parts.append(where)
        if others:
            parts.append("linked: " + ", ".join(others))
        if self.note:
            parts.append(self.note)
        lines = ["- " + "; ".join(parts)]
        if form == "brief":
            return lines[0]
        shown = self.shown_evidence
        if len(self.evidence) > len(shown):
            lines.append(f"    ({len(self.evidence) - len(shown)} earlier piece(s) of evidence "
                         "not repeated)")
        lines += [f"    {e.render()}" for e in shown]
        return "\n".join(lines)


@dataclass(frozen=True)
class SeenView:
    """An object the VLM reported in an inspection, as the runner placed it."""

    node: str  # the object node it became or updated
    name: str  # the VLM's word for it
    text: str = ""  # text read on it
    new: bool = True  # this inspection made the node (else it was one already)


@dataclass(frozen=True)
class ActionOutcome:
    """The last action and what came of it, typed. ``action`` is what the policy chose;
    None for a step the runner took by itself, which ``automatic`` names."""

    action: Action | None
    ok: bool
    rejected: bool = False
    summary: str = ""  # the runner's words: what happened, or why it was rejected / failed
    target: str = ""  # the node acted on, if any
    found: tuple[str, ...] = ()  # query: candidate nodes; inspect: nodes it added/updated
    weak: tuple[str, ...] = ()  # query: weak matches below the threshold
    marker_on: str = ""  # inspect: what the marker landed on (object, wall, floor, nothing)
    answer: str = ""  # inspect: the VLM's answer to the question (scene text)
    seen: tuple[SeenView, ...] = ()  # inspect: other objects the VLM reported
    # goto, grasp, place: the queries the runner asked again once the camera had seen
    # more (those with no open find), each with the candidates it found now (none: still
    # nothing)
    rechecked: tuple[tuple[str, tuple[str, ...]], ...] = ()
    # ... and older ones that would qualify but are no longer asked (only the latest few are)
    not_rechecked: tuple[str, ...] = ()
    # goto: words the map shows in places that it did not before the drive, by place
    new_words: tuple[tuple[str, tuple[str, ...]], ...] = ()
    automatic: str = ""  # what the runner did by itself, when ``action`` is None

    @property
    def kind(self) -> ActionKind:
        return "none" if self.action is None else self.action.name

    def render(self, evidence: tuple[Evidence, ...] = ()) -> str:
        """The outcome, said once. ``evidence`` is the target's rendered evidence: a VLM
        answer that adds nothing to it is not repeated."""
        tag = "REJECTED" if self.rejected else ("ok" if self.ok else "FAILED")
        body = self.summary
        inspect = self.kind == "inspect" and not self.rejected
        # a goto to a place the VLM looked at on arrival reads as a look does
        looked = inspect or (self.kind == "goto" and bool(self.answer or self.seen))
        if inspect and self.marker_on:
            on = "object" if self.marker_on == "object" else f"{self.marker_on}, not on an object"
            body = "; ".join(p for p in (f"marker landed on: {on}", self.summary) if p)
        did = self.automatic if self.action is None else str(self.action)
        lines = [f"last action: {did} -> {tag}: {body}".rstrip(": ")]
        if looked:
            if self.answer and not repeats(self.answer, evidence):
                lines.append(f"  VLM answer: {quote(self.answer)}")
            if self.seen:
                new = [_seen_name(s) for s in self.seen if s.new]
                old = [_seen_name(s) for s in self.seen if not s.new]
                parts = ([", ".join(new) + " (new object nodes)"] if new else []) + (
                    [", ".join(old) + " (object nodes already)"] if old else [])
                lines.append("  also seen: " + "; ".join(parts))
        if self.found and self.kind == "query":
            lines.append("  candidates: " + ", ".join(self.found))
        if self.weak:
            lines.append("  weak matches (below the threshold, or far below the best): "
                         + ", ".join(self.weak))
        if self.rechecked:
            # "new": what it matches that is ruled out, or already a node, is not listed
            said = [f"query({quote(c, 80)}) -> " + (", ".join(found) if found else "nothing new")
                    for c, found in self.rechecked]
            lines.append("  asked the map again with the new view: " + "; ".join(said))
        if self.new_words:
            lines.append("  new in what the map shows (a query for the word finds it): "
                         + "; ".join(f"{p}: {', '.join(w)}" for p, w in self.new_words))
        if self.not_rechecked:
            lines.append("  no longer asked again (only the first and the latest queries "
                         "are): " + ", ".join(
                f"query({quote(c, 80)})" for c in self.not_rechecked)
                + "; ask it yourself when it matters")
        return "\n".join(lines)


@dataclass(frozen=True)
class TourLeg:
    node: str  # the viewpoint (or object) to go to
    leg_m: float  # straight-line metres from the previous stop (the robot for the first)
    object: str = ""  # the object it is the viewpoint of


@dataclass(frozen=True)
class Observation:
    """o_{i-1} as a policy receives it before choosing action i."""

    step: int  # 1-based index of the action about to be chosen
    budget: int  # N
    robot_xy: tuple[float, float] = (0.0, 0.0)
    robot_region: str | None = None
    holding: str | None = None
    nodes: tuple[NodeView, ...] = ()
    last: ActionOutcome | None = None
    tour: tuple[TourLeg, ...] = ()
    explored: str = ""  # "explored so far" in words
    changes: Changes = field(default_factory=Changes)  # nodes added, updated, removed since
    notes: tuple[str, ...] = field(default_factory=tuple)
    # every concept queried so far, those that found nothing too: what is relevant
    asked: tuple[str, ...] = ()
    robot_place: str = ""  # the place node the robot is in
    closed: tuple[str, ...] = ()  # compass directions no frontier lies in

    @property
    def actions_left(self) -> int:
        """Actions left, this one included."""
        return self.budget - self.step + 1

    def node(self, name: str) -> NodeView | None:
        for n in self.nodes:
            if n.name == name:
                return n
        return None

    def objects(self) -> list[NodeView]:
        return [n for n in self.nodes if n.kind == "object"]

    def regions(self) -> list[NodeView]:
        return [n for n in self.nodes if n.kind == "region"]

    def with_role(self, *roles: Role) -> list[NodeView]:
        return [n for n in self.nodes if n.role in roles]

    def render(self, tour_hint: bool = True, tour_legs: int | None = TOUR_LEGS) -> str:
        """The text an LLM is sent. Most relevant first and in full; the rest compact:
        unverified candidates beyond the first few in tour order one line each, objects
        the VLM saw far away or unlike anything queried one list of names, ruled-out and
        unreachable objects one short line each (many ruled out: one line of names), a
        held object in the hand; the tour hint its next ``tour_legs`` legs (None: all)."""
        left = self.actions_left
        budget = ("this is the last action: answer now or the episode ends unanswered"
                  if left <= 1 else f"{left} actions left, this one included")
        robot = f"robot: at [{_num(self.robot_xy[0])}, {_num(self.robot_xy[1])}]"
        robot += f" in {self.robot_place}" if self.robot_place else ""
        robot += f", at region {self.robot_region}" if self.robot_region else ", not at a region"
        robot += f", holding {self.holding}" if self.holding else ", hands empty"
        lines = [f"## Step {self.step} of {self.budget} ({budget})", robot]
        if self.explored:
            lines.append(f"explored so far: {self.explored}")
        objects = self.objects()
        views = {n.name: n for n in self.nodes}
        shown = {v for o in objects for v in o.links
                 if v in views and views[v].role == "viewpoint"}
        regions = [n for n in self.regions() if n.name not in shown
                   and n.role not in ("place", "door", "sighting")]
        lines.append("## Objects" + ("" if objects else ": none yet"))
        lines += self._render_objects(objects, views)
        places = self.with_role("place")
        if places:
            lines.append("## Places" + (f" (the robot is in {self.robot_place})"
                                        if self.robot_place else ""))
            lines += self._render_places(places, views)
        lines.append("## Regions" + ("" if regions else ": none"))
        lines += self._render_regions(regions, views)
        far = self.with_role("sighting")
        if far:
            lines.append("## Seen in the distance (beyond the depth camera's range, not in "
                         "the map yet; the VLM's estimates)")
            lines += self._render_sightings(far)
        lines.append("## Last action")
        lines.append(self.render_last())
        if tour_hint and self.tour:
            legs = [f"{t.node} ({'+' if i else ''}{t.leg_m:.1f} m)"
                    for i, t in enumerate(self.tour)]
            more = len(legs) - tour_legs if tour_legs is not None else 0
            if more > 0:
                legs = [*legs[:tour_legs], f"+{more} more"]
            lines.append("tour hint (shortest order): " + " -> ".join(legs))
        if self.changes:
            lines.append("changed since the last step: " + "; ".join(self._changes(views)))
        lines += list(self.notes)
        return "\n".join(lines)

    def render_last(self) -> str:
        """The "## Last action" line(s) as ``render`` writes them."""
        if self.last is None:
            return "last action: none (first step)"
        target = self.node(self.last.target) if self.last.target else None
        # a region's evidence is not shown on its line: a look towards it says its answer
        shown = target.shown_evidence if target is not None and target.kind == "object" else ()
        return self.last.render(shown)

    # ------------------------------------------------------------------ compact forms
    def distance(self, n: NodeView) -> float:
        """Metres from the robot to ``n``: along its path where known, else straight."""
        if n.distance_m is not None:
            return n.distance_m
        return math.hypot(n.xy[0] - self.robot_xy[0], n.xy[1] - self.robot_xy[1])

    def _asked(self) -> set[str]:
        """The words of every concept queried so far (as far as the graph shows)."""
        asked = [*self.asked, *(c for n in self.nodes for c, _ in n.concepts)]
        if self.last is not None and isinstance(self.last.action, Query):
            asked.append(self.last.action.concept)
        return _words(" ".join(asked)) - _FILLER

    def _notable(self, n: NodeView) -> bool:
        """Always in full: what a policy must weigh whatever it is, what the VLM read on
        it (a label read in passing, beside the marked object) included."""
        return bool(n.suspicious or n.covers or n.covered_by or n.reason
                    or n.status not in ("unverified", "inspected")
                    or self.robot_region in n.links or n.name == self.holding
                    or any(e.read_text for e in n.shown_evidence))

    def _render_objects(self, objects: list[NodeView], views: dict[str, NodeView]) -> list[str]:
        rank: dict[str, int] = {}
        for i, leg in enumerate(self.tour):
            rank.setdefault(leg.object or leg.node, i)
        asked = self._asked()
        out = [n for n in objects if n.status in ("ruled_out", "unreachable")]
        later = [n for n in objects if n.role == "seen" and n.status == "unverified"
                 and n.name not in rank and not self._notable(n)
                 and (self.distance(n) > NEAR_M
                      or not (_words(f"{n.label} {stem(n.name)}") - _FILLER) & asked)]
        # What is still to be looked at, in the order to look: the tour's, then nearest.
        gone = {n.name for n in later}
        open_ = sorted((n for n in objects if n.status == "unverified" and n.name not in gone
                        and n.role in ("candidate", "weak_candidate", "seen")
                        and not self._notable(n)),
                       key=lambda n: (n.role == "weak_candidate", rank.get(n.name, len(rank)),
                                      self.distance(n)))
        brief = open_[FULL_CANDIDATES:]
        skip = {n.name for n in (*brief, *out, *later)}
        lines = [n.render(views, "held" if n.status == "held" else "full")
                 for n in objects if n.name not in skip]
        lines += [n.render(views, "brief") for n in brief]
        if later:
            names = [n.name + f" [{_num(n.xy[0])}, {_num(n.xy[1])}]"
                     + ("" if not n.label or stem(n.name) == n.label.lower()
                        else f" ({quote(n.label, 40)})")
                     + ("" if f"near_{n.name}" in views else " (no viewpoint yet)")
                     for n in later]
            lines.append("- also seen, not yet relevant (far or unlike any query; viewpoints "
                         "near_<name>): " + ", ".join(names))
        ruled = [n for n in out if n.status == "ruled_out"]
        if len(ruled) > FOLD_RULED_OUT:
            lines.append(f"- {STATUS_WORDS['ruled_out']} (your hypothesis has why): "
                         + ", ".join(n.name for n in ruled))
            out = [n for n in out if n.status != "ruled_out"]
        lines += [n.render(views, "out") for n in out]
        return lines

    def _render_places(self, places: list[NodeView], views: dict[str, NodeView]) -> list[str]:
        """A tree: each place (the robot's first, then the nearest) with what lies in it,
        what its signs read, and its doors."""
        order = sorted(places, key=lambda p: (p.name != self.robot_place, self.distance(p)))
        inside: dict[str, list[NodeView]] = {}
        for n in self.nodes:
            if n.place and n.role not in ("viewpoint", "place", "door"):
                inside.setdefault(n.place, []).append(n)
        lines = []
        for p in order:
            parts = [f"{p.name} [{_num(p.xy[0])}, {_num(p.xy[1])}]"]
            if p.label:
                parts.append(f"the VLM took it for {quote(p.label, 60)}")
            if p.extent is not None:
                parts.append(f"about {p.extent[0]:.0f}×{p.extent[1]:.0f} m")
            if p.name != self.robot_place and p.distance_m is not None:
                parts.append(f"{p.distance_m:.1f} m away" + (f" to the {p.bearing}"
                                                             if p.bearing else ""))
            if p.beyond:
                parts.append("the map shows: " + ", ".join(p.beyond))
            held = inside.get(p.name, [])
            objs = [n.name for n in held if n.kind == "object"]
            if objs:
                parts.append("objects: " + _listed(objs, PLACE_OBJECTS))
            fronts = [n.name for n in held if n.role == "frontier"]
            if fronts:
                parts.append("frontiers: " + ", ".join(fronts))
            # what names it: the shortest texts read in it (a door sign, a notice)
            signs = sorted({e.reads for n in held if n.kind == "object" for e in n.evidence
                            if e.reads and not e.suspicious}, key=lambda t: (len(t), t))
            if signs:
                parts.append("read here: " + "; ".join(quote(s, 80)
                                                       for s in signs[:PLACE_SIGNS]))
            doors: list[str] = []
            for d in p.links:
                dv = views.get(d)
                if dv is None or dv.role != "door":
                    continue
                other = next((q for q in dv.links if q != p.name), "")
                width = f"{dv.extent[0]:.1f} m wide" if dv.extent else "a door"
                doors.append(f"{d} to {other} ({width})")
            if doors:
                parts.append("doors: " + ", ".join(doors))
            lines.append("- " + "; ".join(parts))
        return lines

    def _render_sightings(self, far: list[NodeView]) -> list[str]:
        """What the looks round made out far off, every one, a line per direction (the
        nearest direction first), each thing with how far it was judged (straight), the
        nearest first: a river 120 m off is as much a lead as a bench at 40."""
        by_way: dict[str, list[NodeView]] = {}
        for n in sorted(far, key=self.distance):
            by_way.setdefault(n.bearing or "here", []).append(n)
        lines = []
        for way, things in sorted(by_way.items(), key=lambda kv: self.distance(kv[1][0])):
            said = []
            shown: list[NodeView] = []
            for n in things:
                if any(m.label == n.label and abs(self.distance(m) - self.distance(n))
                       <= 0.2 * self.distance(n) for m in shown):
                    continue  # the same stretch of track seen from two spots: said once
                shown.append(n)
                what = n.label + (f" ({n.note})" if n.note and n.note != n.label else "")
                out = ", UNREACHABLE" if n.status == "unreachable" else ""
                said.append(f"{n.name} {what} {_about(self.distance(n))} m{out}")
            lines.append(f"- {way}: " + "; ".join(said))
        return lines

    def _render_regions(self, regions: list[NodeView], views: dict[str, NodeView]
                        ) -> list[str]:
        """Regions in full, but frontiers beyond the nearest few one name each (none left
        out), then the directions no frontier lies in."""
        fronts = sorted((n for n in regions if n.role == "frontier"), key=self.distance)
        lines = [n.render(views) for n in regions if n.role != "frontier"]
        lines += [n.render(views) for n in fronts[:FULL_FRONTIERS]]
        rest = fronts[FULL_FRONTIERS:]
        if rest:
            lines.append(f"- +{len(rest)} more frontiers, farther: " + ", ".join(
                f"{n.name} ({n.bearing or 'here'}, {self.distance(n):.0f} m)" for n in rest))
        if self.closed and len(self.closed) < 8:
            lines.append("no frontier to the " + ", ".join(self.closed)
                         + ": explored that way, walled off, or the edge of the ground")
        return lines

    def _changes(self, views: dict[str, NodeView]) -> list[str]:
        """``changes``, without what the last action's lines list already and the
        viewpoints of added objects (they come with them), long lists cut."""
        last = self.last
        listed = set() if last is None else {*last.found, *last.weak, *(s.node for s in last.seen)}
        out = []
        c = self.changes
        for word, names in (("added", list(c.added)), ("updated", list(c.updated)),
                            ("removed", list(c.removed))):
            if not names:
                continue
            if word == "added":
                added = set(names)
                vps = {n for n in names if n in views and views[n].role == "viewpoint"
                       and any(o in added for o in views[n].links)}
                known = [n for n in names if n in listed]
                names = [n for n in names if n not in vps and n not in listed]
                if known:
                    names.insert(0, f"the {len(known)} listed above" if len(known) == len(listed)
                                 else f"{len(known)} of those listed above")
                if vps:
                    names.append("their viewpoints")
            more = len(names) - CHANGED_NAMES
            if more > 1:
                names = [*names[:CHANGED_NAMES], f"+{more} more"]
            out.append(f"{word} {', '.join(names)}" if names else word)
        return out


def _about(m: float) -> str:
    """A far distance no finer than it was judged: 5 m steps to 50 m, then 10 m."""
    return f"{max(5 * round(m / 5), 5) if m < 50 else 10 * round(m / 10):.0f}"


def _listed(names: list[str], limit: int) -> str:
    """``names``, the first ``limit`` of them and how many more."""
    more = len(names) - limit
    return ", ".join(names[:limit]) + (f", +{more} more" if more > 0 else "")


def _seen_name(s: SeenView) -> str:
    """A reported object's node, with the VLM's word for it where the name differs."""
    return s.node + ("" if stem(s.node) == s.name.lower() else f" ({quote(s.name, 60)})")


def _num(v: float) -> str:
    return repr(round(float(v), 2) + 0.0)
