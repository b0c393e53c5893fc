"""The offline rule-based policy: a deterministic stand-in for the LLM.

It exists so that the demo, CI and the benchmark run with no API key, and it is a lower
bound on what an LLM policy should do. It sees exactly what an LLM would see, the task
text and the rendered observation text, and nothing from the simulator: it parses the
observation graph out of the text, ranks a general vocabulary of object nouns that ships
with the project (``clue/data/nouns.txt``) against the task with the sentence model, and
follows CLUE's loop: query, broaden when empty, visit candidates in tour order, inspect,
rule out, remove occluders, grasp or place when the task asks, answer.

Its output is labelled: every hypothesis goal starts with ``[offline rule policy]``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources

import numpy as np

from clue.llm.base import Message, Usage
from clue.policy.actions import Action, Answer, Goto, Grasp, Inspect, Place, Query
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Confirmed, Hypothesis, Hypothesized

LABEL = "[offline rule policy]"

_STOP = frozenset("""a an the to of for in on at by with from into onto and or but is are be it its
this that these those my me i we you your our some something anything thing one please need
want find locate bring fetch get grab give hand take carry move put place show tell where which
what who whose can could would should will may might ideally also just there here them they
their him her his she he any all each every go look see identify determine report whether if
then so very really use used using make sure up out down over under near next beside behind
front around somewhere outside inside""".split())  # noqa: SIM905
_FETCH = re.compile(r"\b(bring|fetch|get|grab|hand|give|pick up|retrieve)\b", re.I)
_PLACE = re.compile(r"\b(put|place|move|set|leave|drop)\b(.+?)\b(on|onto|in|into|next to|beside|"
                    r"near|under|by)\b(.+)$", re.I)
_FUNCTIONAL = re.compile(r"\b(something|anything|an object|a thing|some way)\b", re.I)
_COVERED = re.compile(r"\b(draped over|covers|covering|hidden under|hides|underneath)\b", re.I)
_QUOTED = re.compile(r'"([^"]*)"')
_MATCH = 0.45  # cosine between the task's qualifier and what the VLM read: a match
_WEAK = 0.2  # below this a candidate is not worth answering with
_CLOSE = 1.8  # metres: near enough to inspect or grasp without driving first


@lru_cache(maxsize=1)
def _lexicon() -> dict[str, str]:
    """noun -> dictionary-style gloss (what it is and what it is for)."""
    text = (resources.files("clue") / "data" / "nouns.txt").read_text(encoding="utf-8")
    out: dict[str, str] = {}
    for line in text.splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        noun, _, gloss = line.partition(":")
        out[noun.strip()] = f"{noun.strip()}: {gloss.strip()}" if gloss else noun.strip()
    return out


def vocabulary() -> tuple[str, ...]:
    return tuple(_lexicon())


def _embed(texts: list[str]) -> np.ndarray:
    from clue.mapping.encoders.sim import embed_sentences

    e = np.asarray(embed_sentences(texts), dtype=np.float32)
    return e / np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-8)


def similarity(a: str, b: str) -> float:
    ea, eb = _embed([a, b])
    return float(ea @ eb)


def _singular(word: str) -> str:
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith("es") and word[:-2] in vocabulary():
        return word[:-2]
    if word.endswith("s") and word[:-1] in vocabulary():
        return word[:-1]
    return word


@dataclass
class TaskReading:
    """What the rule policy takes the task to ask for."""

    primary: list[str]  # map queries for what the task names (or implies), specific first
    secondary: list[str]  # related kinds, for when the primary ones find nothing
    qualifier: str  # what distinguishes the target among its kind ("" if nothing)
    proper_nouns: list[str]  # brand-like words: an exact hit settles it
    fetch: bool
    place_target: list[str]  # concepts for where to put the object, if asked
    functional: bool
    occluders: list[str] = field(default_factory=list)  # covers worth lifting first
    keywords: str = ""  # the task's own qualifier: all of it read on a candidate settles it
    avoid: str = ""  # what the target is not (from instructions): "tap water"


def read_task(task: str) -> TaskReading:
    """Concepts, qualifier and intent from the task text alone."""
    vocab = vocabulary()
    text = task.strip()
    lower = text.lower()
    place_m = _PLACE.search(text)
    place_target: list[str] = []
    main = text
    if place_m:
        main = text[: place_m.start(3)]
        place_target = _nouns_in(place_m.group(4).lower(), vocab) or [place_m.group(4).strip(" .")]
    functional = bool(_FUNCTIONAL.search(main))
    direct = _nouns_in(main.lower(), vocab)
    words = re.findall(r"[A-Za-z][A-Za-z'-]*", main)
    proper = [w for i, w in enumerate(words) if w[0].isupper() and i > 0
              and w.lower() not in _STOP and w.lower() not in vocab]
    qual_words = [w for w in re.findall(r"[a-z][a-z'-]*", main.lower())
                  if w not in _STOP and w not in vocab and _singular(w) not in vocab]
    qualifier = " ".join(qual_words)
    primary: list[str] = []
    named = {w for n in direct for w in n.split()}
    others = [v for v in vocab if not named & set(v.split())]
    if functional or not direct:
        # "something to carry my robot": the nouns named are the payload, not the answer;
        # rank what each noun is *for* (its gloss) against the need.
        ranked = _rank_glosses(_purpose(main) if functional else main, others)
        primary, secondary = ranked[:2], ranked[2:4]
        if functional:
            qualifier = main
    else:
        # The map knows categories, not brands or owners: query the noun itself.
        primary = list(direct)
        # related kinds for when the named one finds nothing ("bag" -> "backpack")
        secondary = _rank_glosses(main, others)[:2]
    primary = list(dict.fromkeys(primary))
    secondary = [c for c in dict.fromkeys(secondary) if c not in primary]
    return TaskReading(primary, secondary, qualifier, proper, bool(_FETCH.search(lower)),
                       place_target, functional)


_QUERY_STEP = re.compile(r'query[^"]*"([^"]+)"', re.I)
_MOVE_STEP = re.compile(r"\b(grasp|lift|remove)\b.*\b(place|put|set)\b", re.I)
_NEGATIVE = re.compile(r"\brule (it|them) out\b|\bnot\b", re.I)
_EVIDENCE = re.compile(r"\b(reads?|says?|label|logo|sticker|printed|lettering|confirm|has|is a)\b",
                       re.I)


def read_instructions(reading: TaskReading, steps: list[str]) -> TaskReading:
    """The Oracle's reading: the task's, sharpened by step-by-step instructions: the
    concepts they say to query, the covers they say to lift, and what the target's
    evidence says (and what a ruled-out candidate's says)."""
    vocab = vocabulary()
    queries = [m.group(1).strip().lower() for st in steps for m in _QUERY_STEP.finditer(st)]
    named = set(queries + reading.primary)
    # the first thing a "grasp ... and place it" step names is what to move
    occluders = [next(iter(nouns)) for st in steps if _MOVE_STEP.search(st)
                 for nouns in [[n for n in _nouns_in(st.lower(), vocab) if n not in named]]
                 if nouns]
    positive = [st for st in steps if _EVIDENCE.search(st) and not _NEGATIVE.search(st)
                and not _QUERY_STEP.search(st)]
    negative = [st for st in steps if _NEGATIVE.search(st)]
    primary = list(dict.fromkeys(queries + reading.primary))
    qualifier = " ".join([reading.qualifier, *positive]).strip()
    return TaskReading(primary=primary,
                       secondary=[c for c in reading.secondary if c not in primary],
                       qualifier=qualifier, proper_nouns=reading.proper_nouns,
                       fetch=reading.fetch, place_target=reading.place_target,
                       functional=reading.functional, occluders=list(dict.fromkeys(occluders)),
                       keywords=reading.qualifier, avoid=" ".join(negative))


def _nouns_in(text: str, vocab: tuple[str, ...]) -> list[str]:
    found: list[tuple[int, str]] = []
    for v in sorted(vocab, key=len, reverse=True):
        for m in re.finditer(rf"\b{re.escape(v)}(e?s)?\b", text):
            if not any(m.start() < e and s < m.end() for s, e, _ in
                       [(p, p + len(n), n) for p, n in found]):
                found.append((m.start(), v))
    return [n for _, n in sorted(found)]


def _use(gloss: str) -> str:
    """The 'used to ...' part of a gloss (its function), else the whole gloss."""
    body = gloss.split(":", 1)[-1]
    return body.split("used to", 1)[1] if "used to" in body else body


def _rank_glosses(query: str, nouns: list[str]) -> list[str]:
    """Nouns ordered by how well what they are, and what they are used for, match
    ``query`` (the mean of both similarities: either alone is noisy with a small model)."""
    if not nouns:
        return []
    lex = _lexicon()
    e = _embed([query, *(lex[n] for n in nouns), *(_use(lex[n]) for n in nouns)])
    k = len(nouns)
    scores = (e[1:1 + k] @ e[0] + e[1 + k:] @ e[0]) / 2
    return [nouns[i] for i in np.argsort(-scores)]


_PURPOSE = re.compile(r"\b(?:something|anything|an object|a thing|some way)\b\s*(?:that|which|"
                      r"i can use|we can use)?\s*(?:to|for|that)?\s*([^.;!?]*)", re.I)


def _purpose(text: str) -> str:
    """'I need something to carry my robot outside.' -> 'used to carry my robot
    outside. I need something ...' (the purpose first, then its context)."""
    m = _PURPOSE.search(text)
    clause = m.group(1).strip() if m and m.group(1).strip() else text
    # The rest of the task says what "them"/"it" is: "move them with" -> heavy boxes.
    return f"used to {clause}. {text}"


# ---------------------------------------------------------------- observation parsing


def _word_hits(qualifier: str, text: str) -> float:
    """Share of the qualifier's words found in ``text`` (matching on a 5-letter stem, so
    "hazardous" finds "hazard", "content" finds "CONTENTS")."""
    words = [w for w in re.findall(r"[a-z0-9]+", qualifier.lower()) if w not in _STOP]
    if not words:
        return 0.0
    have = {w[:5] for w in re.findall(r"[a-z0-9]+", text.lower())}
    return sum(w[:5] in have for w in words) / len(words)


def focus_text(result: str) -> str:
    """The quoted VLM reply about the inspected object itself: the quoted text up to
    any "Also visible" list of other things in view (a heuristic, like all of this
    policy; an LLM reads the whole reply)."""
    quoted = " ".join(_QUOTED.findall(result)) or result
    return re.split(r"\balso visible\b", quoted, maxsplit=1, flags=re.I)[0]


_NODE = re.compile(r"^  ([A-Za-z][A-Za-z0-9_]*) \[(-?[\d.]+), (-?[\d.]+)\](?: — (.*))?$")
_ROBOT = re.compile(r"^robot: at \[(-?[\d.]+), (-?[\d.]+)\], (?:in region (\S+)|not at a region "
                    r"node), (?:holding (\S+)|hands empty)")


@dataclass
class SeenNode:
    name: str
    kind: str
    xy: tuple[float, float]
    description: str


@dataclass
class SeenState:
    """The observation graph as parsed back from the observation text."""

    nodes: dict[str, SeenNode] = field(default_factory=dict)
    edges: list[tuple[str, str]] = field(default_factory=list)
    robot_xy: tuple[float, float] = (0.0, 0.0)
    region: str | None = None
    holding: str | None = None
    step: int = 1
    budget: int = 1
    last_action: str = ""
    result: str = ""
    rejected: bool = False
    tour: list[str] = field(default_factory=list)

    def neighbours(self, name: str) -> list[str]:
        return [b if a == name else a for a, b in self.edges if name in (a, b)]


def parse_observation(text: str) -> SeenState:
    st = SeenState()
    section = ""
    kind = ""
    for line in text.splitlines():
        if line.startswith("## "):
            section = line[3:].split(" (")[0]
            m = re.match(r"## Step (\d+) of (\d+)", line)
            if m:
                st.step, st.budget = int(m.group(1)), int(m.group(2))
            continue
        if section == "Observation graph":
            m = _ROBOT.match(line)
            if m:
                st.robot_xy = (float(m.group(1)), float(m.group(2)))
                st.region, st.holding = m.group(3), m.group(4)
            elif line in ("objects:", "regions:"):
                kind = line[:-2].rstrip("s") if line == "objects:" else "region"
                kind = "object" if line == "objects:" else "region"
            elif line.startswith("edges:"):
                body = line[len("edges:"):].strip()
                if body != "none":
                    for e in body.split(", "):
                        a, _, b = e.partition("–")
                        st.edges.append((a.strip(), b.strip()))
            else:
                nm = _NODE.match(line)
                if nm and kind:
                    st.nodes[nm.group(1)] = SeenNode(nm.group(1), kind,
                                                     (float(nm.group(2)), float(nm.group(3))),
                                                     nm.group(4) or "")
        elif section == "Metadata":
            if line.startswith("last action: "):
                st.last_action = line[len("last action: "):]
            elif line.startswith("result: "):
                st.result = line[len("result: "):]
            elif line.startswith("REJECTED: "):
                st.result, st.rejected = line[len("REJECTED: "):], True
            elif line.startswith("tour hint: "):
                st.tour = [t.strip() for t in line[len("tour hint: "):].split(" (")[0].split("->")]
    return st


# ---------------------------------------------------------------- the policy


@dataclass
class _Cand:
    name: str
    concept: str
    inspected: bool = False
    score: float = -1.0
    reply: str = ""
    hits: float = 0.0  # share of the qualifier's words read on it
    occluder_checked: bool = False
    ruled_out: str = ""


class RulePolicy:
    """Implements :class:`clue.policy.base.Policy` without an LLM."""

    name = "rule"

    def __init__(self, occluder_concepts: tuple[str, ...] = ("tarp", "cover", "sheet"),
                 explore_rounds: int = 4) -> None:
        self.occluder_concepts = occluder_concepts
        self.explore_rounds = explore_rounds
        self.instructions: list[str] | None = None
        self.reset("")

    def reset(self, task: str) -> None:
        self.reading: TaskReading | None = None
        self.cands: dict[str, _Cand] = {}
        self.queried: list[str] = []
        self.requery: list[str] = []  # concepts to ask the map again (it has grown)
        self.visited_frontiers: set[str] = set()
        self.explored = 0
        self.chosen: str | None = None
        self.occluder: str | None = None  # an occluder to lift, then put aside
        self.delivered = False
        self.grasp_failed: set[str] = set()
        self.tour: list[str] = []  # the latest query's suggested order (shown only once)
        self.looked_again = False
        self.reading_task = task

    # -------------------------------------------------------------- helpers

    def _near(self, st: SeenState, obj: str) -> str | None:
        regs = [n for n in st.neighbours(obj) if st.nodes.get(n, None) is not None
                and st.nodes[n].kind == "region"]
        return regs[0] if regs else None

    def _go_or(self, st: SeenState, obj: str, action: Action) -> Action:
        """``action`` if the robot is close enough to ``obj`` for it, else a drive to
        the region linked to ``obj``. Close enough: at that region, or near enough to
        read labels (inspect) or to step in and grab (grasp)."""
        near = self._near(st, obj)
        rx, ry = st.robot_xy
        there = near is not None and np.hypot(st.nodes[near].xy[0] - rx,
                                              st.nodes[near].xy[1] - ry) < 0.3
        ox, oy = st.nodes[obj].xy
        close = np.hypot(ox - rx, oy - ry) <= _CLOSE
        if near is not None and st.region != near and not there and not close:
            return Goto(name="goto", region=near)
        return action

    def _score(self, quoted: str) -> tuple[float, float, bool]:
        """(similarity to the qualifier, share of its words read, settled by a name)."""
        assert self.reading is not None
        r = self.reading
        exact = any(p.lower() in quoted.lower() for p in r.proper_nouns)
        if not r.qualifier:
            return (1.0 if quoted else 0.0), 1.0, True
        score = similarity(r.qualifier, quoted)
        if r.avoid and similarity(r.avoid, quoted) > score:
            return score - 1.0, 0.0, False  # reads like what the instructions rule out
        return score, _word_hits(r.keywords or r.qualifier, quoted), exact

    def _question(self) -> str:
        assert self.reading is not None
        return (f"What is this, and what do its labels, markings or text say? The task is: "
                f"{self.reading_task.strip()}")

    def _hypothesis(self, note: str) -> Hypothesis:
        assert self.reading is not None
        ruled = [f"{c.name}: {c.ruled_out}" for c in self.cands.values() if c.ruled_out]
        open_c = [c.name for c in self.cands.values() if not c.inspected]
        conf = [self.chosen] if self.chosen else []
        return Hypothesis(
            goal=f"{LABEL} find {' / '.join(self.reading.primary[:2]) or 'the target'}"
                 + (f" matching '{self.reading.qualifier}'" if self.reading.qualifier
                    and not self.reading.functional else "")
                 + (" and bring it" if self.reading.fetch else ""),
            confirmed=Confirmed(objects=conf, regions=[]),
            hypothesized=Hypothesized(entities=open_c + self.requery, ruled_out=ruled),
            uncertainties=[note],
        )

    def _step(self, action: Action, note: str) -> PolicyStep:
        return PolicyStep(hypothesis=self._hypothesis(note), action=action, usage=Usage(),
                          calls=0, prompt=[Message("user", "(offline rule policy: no prompt)")],
                          reply="", notes=[note])

    def _answer(self, st: SeenState, name: str | None, why: str) -> PolicyStep:
        if name is None:
            return self._step(Answer(name="answer", text=f"I could not find it: {why}",
                                     objects=[]), why)
        c = self.cands.get(name)
        seen = f"; it reads: {c.reply[:160]}" if c is not None and c.reply else ""
        text = f"{name}: {why}{seen}"
        return self._step(Answer(name="answer", text=text, objects=[name]), why)

    # -------------------------------------------------------------- main loop

    def step(self, observation: str, hypothesis: Hypothesis, task: str) -> PolicyStep:
        if self.reading is None:
            self.reading_task = task
            self.reading = read_task(task)
            if self.instructions:
                self.reading = read_instructions(self.reading, self.instructions)
        r = self.reading
        st = parse_observation(observation)
        self._absorb(st)
        done = self._manipulate(st)
        if done is not None:
            return done
        last_call = self._running_out(st)
        if last_call is not None:
            return last_call
        # Uncovering: an inspected candidate the VLM says covers something.
        if self.occluder is not None and self.occluder in st.nodes and st.holding is None:
            act = self._go_or(st, self.occluder, Grasp(name="grasp", object=self.occluder))
            return self._step(act, f"lift {self.occluder} to see what is underneath")
        # Visit the open candidates in tour order: go near, inspect.
        cand = self._next_candidate(st)
        if cand is not None:
            act = self._go_or(st, cand.name, Inspect(name="inspect", object=cand.name,
                                                     question=self._question()))
            return self._step(act, f"is {cand.name} the one?")
        # The map has grown where it matters: ask it again before going on (after what is open).
        if self.requery:
            again = self.requery.pop(0)
            return self._step(Query(name="query", concept=again), f"look again for {again}")
        c = self._next_concept(r.primary)
        if c is not None:
            return self._step(Query(name="query", concept=c), f"where could a {c} be?")
        best = self._best()
        if best is not None and r.functional and best.score >= _WEAK:
            self.chosen = best.name  # the best of the inferred kind for the purpose
            return self.step(observation, hypothesis, task)
        if self.cands and not self.looked_again:
            # Inspecting brought the robot close: the map has sharper views now, and
            # things merged or missed at a distance may stand out. Ask once more.
            self.looked_again = True
            self.requery = [c for c in r.primary if c in self.queried]
            if self.requery:
                again = self.requery.pop(0)
                return self._step(Query(name="query", concept=again), f"look again for {again}")
        # Nothing of that kind mapped yet: see more of the place first.
        if not self.cands and self.explored < self.explore_rounds:
            explore = self._explore(st)
            if explore is not None:
                return explore
        # Candidates of the named kind exist but none matched: one may be hidden under
        # something, which is likelier than it being of another kind.
        pools = [list(dict.fromkeys(r.occluders + list(self.occluder_concepts))), r.secondary]
        if not self.cands or r.functional:
            pools.reverse()
        for pool in pools:
            c = self._next_concept(pool)
            if c is not None:
                why = (f"maybe a {c} will do" if c in r.secondary
                       else "the target may be hidden; look for covers")
                return self._step(Query(name="query", concept=c), why)
        if self.explored < self.explore_rounds:
            explore = self._explore(st)
            if explore is not None:
                return explore
        if best is not None and best.score >= _WEAK:
            self.chosen = best.name
            return self.step(observation, hypothesis, task)
        return self._answer(st, None, "no candidate matched the task")

    def _running_out(self, st: SeenState) -> PolicyStep | None:
        """With the budget nearly spent, commit to the best verified candidate rather
        than end unanswered (fetching it first when the task asks and there is time)."""
        assert self.reading is not None
        left = st.budget - st.step + 1  # this action included
        best = self._best()
        if best is None or best.score < _WEAK or left > 2:
            return None
        if left == 2 and (self.reading.fetch or self.reading.place_target) \
                and st.holding is None and best.name not in self.grasp_failed:
            self.chosen = best.name
            return self._step(Grasp(name="grasp", object=best.name),
                              f"few actions left: take the best candidate, {best.name}")
        if left == 1:
            return self._answer(st, best.name, "few actions left: the best candidate so far")
        return None

    def _manipulate(self, st: SeenState) -> PolicyStep | None:
        """Steps that follow from what the robot holds or has chosen."""
        assert self.reading is not None
        r = self.reading
        # Clearing an occlusion: holding the occluder -> put it down out of the way.
        if st.holding is not None and self.occluder == st.holding:
            spot = self._drop_spot(st)
            if spot is not None:
                return self._step(Place(name="place", object=st.holding, target=spot),
                                  f"put {st.holding} aside to uncover what it hides")
        # Delivering: holding the chosen object.
        if st.holding is not None and st.holding == self.chosen:
            if r.place_target and not self.delivered:
                tgt = self._target_node(st)
                if tgt is None:
                    pc = self._next_concept(r.place_target)
                    if pc:
                        return self._step(Query(name="query", concept=pc),
                                          f"where to put {st.holding}")
                    return self._answer(st, self.chosen, "holding it; found no place to put it")
                near = self._near(st, tgt)
                if near is not None and st.region != near:
                    return self._step(Goto(name="goto", region=near), f"carry it to {tgt}")
                self.delivered = True
                return self._step(Place(name="place", object=st.holding, target=tgt),
                                  f"put it on {tgt}")
            return self._answer(st, self.chosen, "found it and I am holding it")
        if self.delivered and self.chosen:
            return self._answer(st, self.chosen, "delivered")
        # A chosen target: fetch it if asked, else answer.
        if self.chosen is not None:
            if (r.fetch or r.place_target) and self.chosen not in self.grasp_failed:
                act = self._go_or(st, self.chosen, Grasp(name="grasp", object=self.chosen))
                return self._step(act, f"{self.chosen} matches; pick it up")
            return self._answer(st, self.chosen, "it matches the task")
        return None

    def _explore(self, st: SeenState) -> PolicyStep | None:
        frontier = self._frontier(st)
        if frontier is None:
            return None
        self.explored += 1
        self.visited_frontiers.add(frontier)
        self._requery()
        return self._step(Goto(name="goto", region=frontier), "explore to see more")

    def _requery(self) -> None:
        """The map has grown (explored, an occluder lifted): ask it again."""
        assert self.reading is not None
        r = self.reading
        pools = r.primary + r.secondary + r.occluders + list(self.occluder_concepts)
        self.requery = [c for c in dict.fromkeys(pools) if c in self.queried]

    # -------------------------------------------------------------- bookkeeping

    def _absorb(self, st: SeenState) -> None:
        """Update candidates from the parsed observation and the last result."""
        last = st.last_action
        if st.tour:
            self.tour = st.tour
        concept = last[len("query("):].strip('")') if last.startswith("query(") else ""
        for n in st.nodes.values():
            if n.kind == "object" and n.name not in self.cands and "candidate" in n.description:
                self.cands[n.name] = _Cand(n.name, concept)
        for name in list(self.cands):
            if name not in st.nodes:
                del self.cands[name]
        if last.startswith("inspect(") and not st.rejected:
            name = last[len("inspect("):].split(",")[0].strip()
            c = self.cands.get(name) or self.cands.setdefault(name, _Cand(name, concept))
            c.inspected = True
            c.reply = focus_text(st.result)
            if _COVERED.search(c.reply) and not c.occluder_checked:
                c.occluder_checked = True
                self.occluder = name
                c.ruled_out = "it covers something; lift it"
                return
            score, hits, exact = self._score(c.reply)
            c.score, c.hits = score, hits
            functional = self.reading is not None and self.reading.functional
            if exact or (not functional and hits >= 1.0):
                self.chosen = name  # everything the task asks for was read on it
            elif not functional and hits == 0.0:
                c.ruled_out = f"does not match (score {score:.2f})"
        if last.startswith("goto(near_") and (st.rejected or "failed" in st.result):
            # cannot get to it: drop the candidate rather than try again
            target = last[len("goto(near_"):].rstrip(")")
            if target in self.cands:
                self.cands[target].inspected = True
                self.cands[target].ruled_out = "could not reach it"
        if last.startswith("grasp(") and not st.rejected:
            name = last[len("grasp("):].rstrip(")").strip()
            if "succeeded" not in st.result:
                self.grasp_failed.add(name)
                if self.occluder == name:
                    self.occluder = None
        placed = last.startswith("place(") and not st.rejected and "succeeded" in st.result
        if placed and self.occluder is not None:
            self.occluder = None
            self._requery()  # what the occluder hid is in the map now

    def _next_candidate(self, st: SeenState) -> _Cand | None:
        open_c = []
        done = [c for c in self.cands.values() if c.inspected and c.name in st.nodes]
        for c in self.cands.values():
            if c.inspected or c.name not in st.nodes:
                continue
            x, y = st.nodes[c.name].xy
            twin = next((d for d in done if np.hypot(st.nodes[d.name].xy[0] - x,
                                                     st.nodes[d.name].xy[1] - y) < 0.3), None)
            if twin is not None:  # the same thing, found again by another query
                c.inspected, c.reply, c.score, c.hits = True, twin.reply, twin.score, twin.hits
                c.ruled_out = twin.ruled_out and f"same as {twin.name}"
                continue
            open_c.append(c)
        if not open_c:
            return None
        order = {n: i for i, n in enumerate(self.tour)}
        return min(open_c, key=lambda c: (order.get(c.name, len(order)),
                                          np.hypot(st.nodes[c.name].xy[0] - st.robot_xy[0],
                                                   st.nodes[c.name].xy[1] - st.robot_xy[1])))

    def _next_concept(self, pool: list[str]) -> str | None:
        for c in pool:
            if c not in self.queried:
                self.queried.append(c)
                return c
        return None

    def _best(self) -> _Cand | None:
        scored = [c for c in self.cands.values() if c.inspected and c.score >= 0
                  and c.name not in self.grasp_failed]
        return max(scored, key=lambda c: (c.hits, c.score)) if scored else None

    def _drop_spot(self, st: SeenState) -> str | None:
        spots = [n for n in st.nodes.values() if n.kind == "region" and "put" in n.description
                 and "down" in n.description]
        if not spots:
            return None
        return min(spots, key=lambda n: np.hypot(n.xy[0] - st.robot_xy[0],
                                                 n.xy[1] - st.robot_xy[1])).name

    def _target_node(self, st: SeenState) -> str | None:
        assert self.reading is not None
        objs = [n for n in st.nodes.values() if n.kind == "object" and n.name != self.chosen
                and n.name not in self.cands]
        if not objs or not self.reading.place_target:
            return None
        want = self.reading.place_target[0]
        scored = [(similarity(want, n.name.rsplit("_", 1)[0].replace("_", " ")), n.name)
                  for n in objs]
        s, name = max(scored)
        return name if s > 0.5 else None

    def _frontier(self, st: SeenState) -> str | None:
        fr = [n for n in st.nodes.values() if n.kind == "region" and "frontier" in n.description
              and n.name not in self.visited_frontiers]
        if not fr:
            return None
        def boundary(n: SeenNode) -> float:
            m = re.search(r"\(([0-9.]+) m of boundary\)", n.description)
            return float(m.group(1)) if m else 0.0

        return max(fr, key=boundary).name  # the most unexplored space beyond
