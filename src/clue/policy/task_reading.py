"""How the offline rule policy reads a task: what to query, what distinguishes the target,
what may hide it, and whether to fetch or place it.

It works on the general WordNet lexicon of :mod:`clue.lexicon` (thousands of everyday
nouns with glosses) and the sentence model, never on any scene's or task's names:

- the nouns the task names, found as noun phrases ("the Jansport bag", "fire
  extinguishers", "a damaged communications tower"), compounds first, plurals singular;
  words in verb position ("Can I *cross* the bridge?") and function words are not nouns;
- the qualifier (the other content words) and brand-like proper nouns;
- for functional tasks ("something to ...", "a place to ...", "somewhere I can ...", "what
  could I use to ..."), the lexicon nouns whose gloss (what a thing is and what it is for)
  best fits the purpose, within the kind of thing asked for (a place, a tool, a container);
- the kinds of covering worth lifting when the target may be hidden, ranked for the task.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from clue import lexicon

# Function words: never a concept. Modal and auxiliary verbs, question words, pronouns,
# determiners, prepositions, conjunctions, politeness, and the verbs of asking itself.
_STOP = frozenset("""a an the this that these those my me mine i we us you your yours our ours
he him his she her hers it its they them their theirs myself yourself itself one ones some any
all each every both either neither no not nor and or but so if then than as of for in on at by
with without from into onto off over under near next beside behind between among around
through about above below up down out to too also just only very really quite please kindly
can could would should will shall may might must do does did done doing is are was were be been
being am has have had having get gets got let lets what which who whom whose where when why
how whether there here need needs needed want wants wanted like would-be ideally maybe perhaps
find locate bring fetch grab give hand take show tell look see go come check identify
determine report help know think make sure use used using
something anything nothing everything someone anyone thing things stuff object objects item
items somewhere anywhere place spot way""".split())  # noqa: SIM905
# After these a word is a verb ("I cross", "to cut", "can stay"), not a noun.
_VERB_BEFORE = frozenset("""i we you they he she to can could would should will shall may might
must please let lets don't doesn't didn't cannot""".split())  # noqa: SIM905
_FETCH = re.compile(r"\b(bring|fetch|get|grab|hand|give|pick up|retrieve)\b", re.I)
# The last place phrase wins: "put a fire extinguisher that is safe to use on electrical
# fires next to the bench" puts it next to the bench, not on the fires.
_PLACE = re.compile(r"\b(put|place|move|set|leave|drop)\b(.+)\b(on top of|on|onto|in|into|"
                    r"inside|next to|beside|near|under|by)\b(.+)$", re.I)
_INDEF = r"(?:a|an|some|any|something|anything|somewhere)"
# "something to ...", "a place to stay", "somewhere I can ...", "what could I use to ..."
_FUNCTIONAL = re.compile(
    r"\b(?:something|anything|an object|a thing|an item|some way|somewhere|anywhere"
    r"|(?:a|some|any) (?:place|spot)|what (?:could|can|should|do|would) (?:i|we) use"
    r"|(?:which|what) (?:thing|object|one)|where (?:can|could|should|do|might) (?:i|we))\b",
    re.I)
_PLACE_WORDS = re.compile(r"\b(somewhere|anywhere|place|spot|where)\b", re.I)
_PURPOSE = re.compile(
    r"\b(?:to|for|that|which|so)\b\s+(?:i|we|you)?\s*(?:can|could|will|would|might)?\s*"
    r"([^.;!?]+)|\b(?:i|we|you)\s+(?:can|could|might|would)\s+([^.;!?]+)", re.I)
# Asking where one can do something, or what to use, is a purpose by itself.
_ASKS = re.compile(r"where|what", re.I)
# The verbs whose object is the thing to find ("find the valve", "bring me Alex's laptop").
_TARGET_VERB = re.compile(r"\b(?:find|locate|bring|fetch|get|grab|show|look for|where is|"
                          r"where are)\b(?:\s+me\b)?", re.I)
# A pronoun right after a verb refers back ("find it", "grasp it and place it").
_PRONOUN = re.compile(r"\s*(it|them|that|this|one)\b", re.I)
_QUOTED = re.compile(r'"([^"]*)"')
# Kinds of thing a "place" is, in WordNet's terms (structures, rooms, areas, shelters,
# natural places): a place to sleep is a tent or a hut, not a flashlight.
_PLACE_KINDS = ("structure.n.01", "area.n.05", "facility.n.01", "shelter.n.01",
                "room.n.01", "geological_formation.n.01", "body_of_water.n.01", "land.n.04",
                "building.n.01", "housing.n.01", "vehicle.n.01", "furniture.n.01")
# What "something" usually is: a device, tool, container, conveyance, equipment...
_THING_KINDS = ("instrumentality.n.03", "implement.n.01", "covering.n.02", "material.n.01")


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
    # functional tasks: the things the task is about, not what it needs ("the tall
    # shelf", "the storage box" when a ladder would get the box down)
    context: list[str] = field(default_factory=list)
    lift_named: bool = False  # the instructions name what to lift (the occluders)
    # The instructions' own words for what the target's label reads ("SIZE M (MEDIUM)"),
    # and for what the ruled-out ones' read: each entry the words one step quotes.
    reads: list[list[str]] = field(default_factory=list)
    reads_not: list[list[str]] = field(default_factory=list)
    # Which way the instructions send the robot (unit x east, y north), if they say.
    heading: tuple[float, float] | None = None
    # What they send it to besides the target ("go to the grey steel shelving unit"):
    # things a map finds from afar, near which a small target comes into view.
    landmarks: list[str] = field(default_factory=list)


def vocabulary() -> tuple[str, ...]:
    return lexicon.nouns()


def _embed(texts: list[str]) -> NDArray[np.float32]:
    from clue.sentences import embed_sentences

    e = np.asarray(embed_sentences(texts), dtype=np.float32)
    return e / np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-8)


def similarity(a: str, b: str) -> float:
    ea, eb = _embed([a, b])
    return float(ea @ eb)


# ------------------------------------------------------------------ noun phrases


@dataclass(frozen=True)
class _Phrase:
    words: list[str]  # the content words of one noun phrase, lower case, as written
    head: str  # the lexicon noun it ends in (singular), or its last word
    concept: str  # what to query: a compound ("picnic table") or the head itself
    modifiers: list[str]  # words before the head that are not part of the concept


def _tokens(text: str) -> list[tuple[str, int]]:
    return [(m.group(0), m.start()) for m in re.finditer(r"[A-Za-z0-9][A-Za-z0-9'-]*", text)]


def _bare(word: str) -> str:
    w = word.lower()
    return w[:-2] if w.endswith("'s") else w


def _phrases(text: str) -> tuple[list[_Phrase], list[str]]:
    """The noun phrases of ``text`` and its proper nouns. A phrase is a run of content
    words (not function words, not in verb position) ending in a noun."""
    phrases, proper, _ = _parse(text)
    return phrases, proper


def _parse(text: str) -> tuple[list[_Phrase], list[str], set[str]]:
    """:func:`_phrases`, and the words read as verbs ("put", "cross", "charge")."""
    toks = _tokens(text)
    runs: list[list[str]] = [[]]
    proper: list[str] = []
    verbs: set[str] = set()
    for i, (tok, pos) in enumerate(toks):
        low = _bare(tok)
        prev = toks[i - 1][0].lower() if i else ""
        gap = text[toks[i - 1][1] + len(toks[i - 1][0]): pos] if i else ""
        breaks = bool(re.search(r"[,.;:!?()\"]", gap))
        if breaks:
            runs.append([])
        is_verb = (prev in _VERB_BEFORE and not breaks and "v" in lexicon.lemma_kinds(low)
                   ) or (i == 0 and "v" in lexicon.lemma_kinds(low)) or _finite_verb(
                       low, prev, bool(runs[-1]))
        if is_verb and low not in _STOP:
            verbs.add(low)
        if low in _STOP or is_verb or low.isdigit():
            runs.append([])
            continue
        capital = tok[0].isupper() and (i > 0 or not lexicon.lemma_kinds(low))
        if capital and lexicon.index_of(lexicon.singular(low)) is None and not (
                i == 0 and lexicon.lemma_kinds(low)):
            proper.append(tok[:-2] if tok.lower().endswith("'s") else tok)
            if tok.lower().endswith("'s"):  # "Alex's laptop": the owner, then the thing
                runs.append([])
                continue
        runs[-1].append(low)
        if tok.lower().endswith("'s"):
            runs.append([])
    out: list[_Phrase] = []
    for run in runs:
        out.extend(_split_run(run))
    return out, list(dict.fromkeys(proper)), verbs


def _finite_verb(word: str, prev: str, after_noun: bool) -> bool:
    """"the mug that *says*", "the extinguishers *work*", "the box *labelled*": a verb
    form right after a noun phrase or a relative pronoun, not part of the phrase."""
    if lexicon.index_of(word) is not None and not word.endswith(("ed", "ing")):
        return False
    base = [word[:-1], word[:-2]] if word.endswith("s") else []
    if word.endswith("ed"):
        base += [word[:-2], word[:-1], word[:-3]]
    if word.endswith("ing"):
        base += [word[:-3], word[:-3] + "e"]
    verb = any("v" in lexicon.lemma_kinds(b) for b in base if b)
    if prev in ("that", "which", "who", "it"):
        return verb
    # "-s" forms stay nouns ("metric tools", "compost bins"): only participles break
    return after_noun and verb and word.endswith("ed") and lexicon.index_of(word) is None


def _split_run(run: list[str]) -> list[_Phrase]:
    """Lexicon nouns in a run of content words, longest match first ("fire extinguisher",
    not "fire" and "extinguisher"); the words before a noun modify it."""
    out: list[_Phrase] = []
    i, start = 0, 0
    while i < len(run):
        match = None
        for n in (3, 2, 1):
            if i + n > len(run):
                continue
            words = run[i: i + n]
            cand = " ".join([*words[:-1], lexicon.singular(words[-1])])
            if lexicon.index_of(cand) is not None or (
                    n == 1 and "n" in lexicon.lemma_kinds(cand)
                    and i + 1 == len(run)):  # a noun WordNet knows, ending the phrase
                match = (n, cand)
                break
        if match is None:
            i += 1
            continue
        n, noun = match
        # another noun follows ("compost bin", "zip tie"): this one is a modifier
        nxt = run[i + n: i + n + 1]
        plural = run[i + n - 1] != noun.split()[-1]
        # ...unless this one is plural and the next ends in -s: "extinguishers works"
        if nxt and "n" in lexicon.lemma_kinds(lexicon.singular(nxt[0])) and not (
                plural and nxt[0].endswith("s") and not nxt[0].endswith("ss")):
            i += n
            continue
        mods = run[start:i]
        # noun modifiers right before the head make a compound ("communications tower")
        k = len(mods)
        while k > 0 and "n" in lexicon.lemma_kinds(lexicon.singular(mods[k - 1])) and \
                "a" not in lexicon.lemma_kinds(mods[k - 1]):
            k -= 1
        compound = " ".join([*mods[k:], noun])
        out.append(_Phrase(words=run[start: i + n], head=noun, concept=compound,
                           modifiers=mods[:k]))
        i += n
        start = i
    return out


# -------------------------------------------------------------------- ranking


@lru_cache(maxsize=1)
def _generality() -> dict[str, int]:
    """How many lexicon nouns each WordNet sense covers (to tell "tower" from "artifact")."""
    counts: dict[str, int] = {}
    for anc in lexicon._lexicon().ancestors:
        for a in anc:
            counts[a] = counts.get(a, 0) + 1
    return counts


def _specific_ancestors(noun: str, limit: int = 150) -> set[str]:
    i = lexicon.index_of(noun)
    if i is None:
        return set()
    g = _generality()
    return {a for a in lexicon._lexicon().ancestors[i] if g.get(a, 0) <= limit}


def _broad(noun: str, limit: int = 25) -> bool:
    """A class rather than a thing ("covering", "baggage", "edge tool"): its own WordNet
    sense is an ancestor of many lexicon nouns. Not something to look for on a map."""
    g = _generality()
    key = noun.replace(" ", "_")
    return any(g.get(f"{key}.n.{k:02d}", 0) > limit for k in (1, 2, 3))


_COMMON = 2000.0  # a BNC count at which a word is as everyday as any (cup, box, bench)
_RARE = 40.0  # below this a word is seldom what anyone calls a thing ("hogshead", "tarp")


@lru_cache(maxsize=1)
def _prior() -> NDArray[np.float32]:
    """Everyday-ness of each noun in [-1, 1]: log BNC count of the word as a thing, up to
    1 at :data:`_COMMON`, and below 0 for rare words, which are seldom what a scene's
    objects are called and cost the robot a query each. Compounds ("hand truck") are
    rare as bigrams however common the thing, so they get the benefit of the doubt."""
    lex = lexicon._lexicon()
    c = lex.counts.astype(np.float64)
    compound = np.array([" " in n for n in lex.nouns])
    c = np.where(compound, np.maximum(c, _RARE), c)
    p = np.log1p(c) / np.log1p(_COMMON)
    rare = np.log1p(c) / np.log1p(_RARE) - 1.0  # -1 at a count of 0, 0 at _RARE
    return np.clip(np.where(c < _RARE, rare, np.minimum(p, 1.0)), -1.0, 1.0).astype(np.float32)


@lru_cache(maxsize=1)
def _cover_prior() -> NDArray[np.float32]:
    """:func:`_prior` for how often each word names a covering."""
    c = lexicon._lexicon().cover_counts.astype(np.float64)
    p = np.log1p(c) / np.log1p(_COMMON)
    rare = np.log1p(c) / np.log1p(_RARE) - 1.0
    return np.clip(np.where(c < _RARE, rare, np.minimum(p, 1.0)), -1.0, 1.0).astype(np.float32)


def _rank(queries: list[str], weights: list[float], exclude: set[str],
          kinds: tuple[str, ...] = (), like: set[str] | None = None,
          pool: tuple[str, ...] | None = None, k: int = 8, prior: float = 0.1,
          priors: NDArray[np.float32] | None = None) -> list[str]:
    """Lexicon nouns ordered by how well their gloss fits the queries (weighted cosine),
    with a bonus for the kinds of thing asked for and for nouns sharing a specific
    WordNet ancestor with ``like``, and one for everyday words (a penalty for rare ones)."""
    nouns = lexicon.nouns()
    emb = lexicon.embeddings()
    q = _embed(queries)
    w = np.asarray(weights, np.float32) / float(sum(weights))
    fit = (emb @ q.T) @ w
    base = fit + prior * (_prior() if priors is None else priors)
    anc = lexicon._lexicon().ancestors
    allowed = np.ones(len(nouns), bool)
    if pool is not None:
        allowed[:] = False
        for n in pool:
            i = lexicon.index_of(n)
            if i is not None:
                allowed[i] = True
    kind_set, like_set = set(kinds), like or set()
    order = np.argsort(-base)
    # re-score only the best few hundred: the bonuses are set lookups per noun
    top = [int(i) for i in order[:800] if allowed[i]]
    bonus = {i: (0.08 if kind_set and anc[i] & kind_set else 0.0)
             + (0.08 if like_set and anc[i] & like_set else 0.0) for i in top}
    ranked = (nouns[i] for i in sorted(top, key=lambda i: -(base[i] + bonus[i])))
    return _first(ranked, k, lambda n: n in exclude or bool(set(n.split()) & exclude))


def _first(ranked: Iterable[str], k: int, skip: Callable[[str], bool],
           seen: set[str] | None = None) -> list[str]:
    """The first ``k`` nouns of ``ranked`` that are not skipped, not broad classes, and
    whose gloss was not given yet (synonyms such as "cover", "concealment" once)."""
    seen = set() if seen is None else seen
    out: list[str] = []
    for n in ranked:
        if skip(n) or _broad(n) or lexicon.gloss(n) in seen:
            continue
        seen.add(lexicon.gloss(n))
        out.append(n)
        if len(out) >= k:
            break
    return out


def _related(head: str, text: str, exclude: set[str], k: int = 3) -> list[str]:
    """Everyday kinds of thing close to ``head`` (for a barrel: tank, drum, bucket): nouns
    under one of its specific WordNet ancestors, ranked by how alike their glosses are
    (what they are, not whether they mention a barrel, as "shook" does), how well they
    fit the task, and how common the word is. Kinds of the head itself ("beer barrel")
    add nothing to a query for the head."""
    i = lexicon.index_of(head)
    if i is None:
        return _rank([head, text], [0.6, 0.4], exclude=exclude, k=k, prior=0.25)
    like = _specific_ancestors(head, limit=400)
    nouns = lexicon.nouns()
    anc = lexicon._lexicon().ancestors
    emb = lexicon.embeddings()
    pool = np.array([j for j in range(len(nouns)) if j != i and anc[j] & like], np.int64)
    if not len(pool):
        return []
    score = (0.6 * (emb[pool] @ emb[i]) + 0.4 * (emb[pool] @ _embed([text])[0])
             + 0.25 * _prior()[pool])
    prior = _prior()
    common = {nouns[int(j)] for j in pool if prior[j] >= 0}
    ranked = (nouns[int(pool[j])] for j in np.argsort(-score))
    return _first(ranked, k, lambda n: n in exclude or n.endswith(" " + head)
                  or n not in common, seen={lexicon.gloss(head)})


def _purpose(text: str, trigger: re.Match[str]) -> str:
    """The purpose clause after the functional phrase: "a place to stay the night" ->
    "stay the night"; "something I can cut a zip tie with" -> "cut a zip tie with"."""
    rest = text[trigger.end():]
    m = _PURPOSE.search(rest)
    clause = (m.group(1) or m.group(2)) if m else rest
    clause = re.sub(r"^\s*(?:i|we|you)\s+(?:can|could|might|would)\s+", "", clause.strip(),
                    flags=re.I)
    return clause.strip(" ?.!") or text


# ------------------------------------------------------------------ the reading


# "somewhere on this floor", "in this building": where the robot already is, said to
# place the task, not to tell the target from others of its kind (a notice about the
# training does not read "floor"). "by the compost heap" does tell it apart, and stays.
_DEICTIC = re.compile(
    r"\bsomewhere(?:\s+(?:on|in|at|around|inside|within|near)\s+(?:this|the|our)\s+[a-z]+)?"
    r"|\b(?:on|in|at|around|inside|within)\s+this\s+[a-z]+", re.I)


def read_task(task: str) -> TaskReading:
    """Concepts, qualifier and intent from the task text alone."""
    text = task.strip()
    place_m = _PLACE.search(text)
    place_target: list[str] = []
    main = text
    if place_m:
        main = text[: place_m.start(3)]
        where, _ = _phrases(place_m.group(4))
        place_target = list(dict.fromkeys(
            c for p in where for c in (p.concept, p.head))) or [place_m.group(4).strip(" .")]
    phrases, proper, verbs = _parse(main)
    quoted = [q for q in _QUOTED.findall(main) if q.strip()]
    proper = list(dict.fromkeys([*proper, *quoted]))
    named = {w for p in phrases for w in (*p.concept.split(), *p.words)}
    trigger = _FUNCTIONAL.search(main)
    if trigger is not None and not _ASKS.match(trigger.group(0)) and not re.match(
            r"(?:\s+[a-z]+){0,2}?\s*(?:(?:to|for|that|which|so|where)\b"
            r"|(?:i|we|you)\s+(?:can|could|might|would)\b)",
            main[trigger.end():], re.I):
        trigger = None  # "a notice somewhere on this floor": where a thing is, no purpose
    # "a tool to cut", "a container for water": an indefinite kind followed by a purpose
    kind_m = None if trigger else re.search(
        rf"\b{_INDEF}\s+(?:[a-z]+\s+)?([a-z]+)\s+(?:to|for|that|which|i can|we can)\b",
        main, re.I)
    # ...a kind, not a thing: "a fire extinguisher that is safe to use" names its target
    if kind_m and lexicon.index_of(lexicon.singular(kind_m.group(1).lower())) is not None \
            and _broad(lexicon.singular(kind_m.group(1).lower())):
        trigger = kind_m
    elif kind_m:
        kind_m = None
    functional = trigger is not None
    # the qualifier is what the target is like, not what to do with it ("put", "cross")
    content = [w for w in (_bare(t) for t, _ in _tokens(_DEICTIC.sub(" ", main)))
               if w not in _STOP and w not in verbs]
    occ = _occluders(text)
    context: list[str] = []
    if functional:
        assert trigger is not None
        purpose = _purpose(main, trigger)
        place = bool(_PLACE_WORDS.search(trigger.group(0)))
        kinds: tuple[str, ...] = _PLACE_KINDS if place else _THING_KINDS
        if trigger.group(0).lower().startswith("where"):  # where one can charge a car: a
            kinds = _PLACE_KINDS + _THING_KINDS  # place, or the thing that does it
        like: set[str] = set()
        if kind_m:  # the kind named: its own, specific senses
            kind_noun = lexicon.singular(kind_m.group(1).lower())
            like = _specific_ancestors(kind_noun, limit=2000) - _specific_ancestors(
                lexicon.genus(kind_noun) or "", limit=2000)
            kinds = ()
        lead = ("a place where you can" if place else "something used to")
        # the verb alone says most about what the thing is for ("cut" -> cutting tools);
        # with its object the gloss match drifts to the object ("zip tie" -> knots)
        verb = " ".join(re.findall(r"[A-Za-z'-]+", purpose)[:1])
        queries = [f"{lead} {verb}", f"{lead} {purpose}", text]
        ranked = _rank(queries, [0.45, 0.35, 0.2], exclude=named, kinds=kinds, like=like, k=6)
        primary, secondary = ranked[:3], ranked[3:6]
        qualifier = main
        context = list(dict.fromkeys(c for p in phrases for c in (p.concept, p.head)
                                     if lexicon.index_of(p.head) is not None))
    elif phrases:
        # The thing named is the first noun phrase; later ones qualify it ("the toolbox
        # with metric tools", "the mop by the compost heap"). The map knows categories:
        # query the compound, then its head.
        # "The sprinklers will not stop. Find the shut-off valve.": what the task says to
        # find or bring is the target, wherever it stands ("find it" refers back).
        ask = _TARGET_VERB.search(main)
        rest = main[ask.end():].lower() if ask and not _PRONOUN.match(main[ask.end():]) else ""
        after = [p for p in phrases if rest and all(
            re.search(rf"\b{re.escape(w[:5])}", rest) for w in p.words)]
        target = after[0] if after else phrases[0]
        primary = list(dict.fromkeys([target.concept, target.head]))
        named = {*target.concept.split(), *target.words}
        # what sets it apart is said from the ask on: the sentence before it ("the lawn
        # sprinklers will not stop") is why, not what the target is like
        if after:
            tail = {_bare(t) for t, _ in _tokens(rest)}
            content = [w for w in content if w in tail]
        qual_words = [w for w in content if w not in named or w in target.modifiers]
        qualifier = " ".join(dict.fromkeys(qual_words))
        secondary = _related(target.head, text, exclude=set(primary), k=3)
    else:
        # no noun at all ("Where can I charge my car?" has one; "Is it safe?" none)
        ranked = _rank([text], [1.0], exclude=set(), k=4)
        primary, secondary = ranked[:2], ranked[2:4]
        qualifier = " ".join(content)
    primary = list(dict.fromkeys(primary))
    secondary = [c for c in dict.fromkeys(secondary) if c not in primary]
    return TaskReading(primary=primary, secondary=secondary, qualifier=qualifier,
                       proper_nouns=proper, fetch=bool(_FETCH.search(text)),
                       place_target=place_target, functional=functional,
                       occluders=occ, context=context, heading=task_heading(text))


# What covers a hidden object, by kind: something draped, a cover or lid, an upturned
# container. The best of each kind in turn, so that the first few queries differ in kind.
_COVER_KINDS = ("a large sheet of canvas, plastic or cloth thrown over an object to cover it",
                "a removable cover or lid over something",
                "an empty box, crate or bucket turned upside down over an object")
# Coverings that are worn, walked on or built in: seldom lying over a thing to be found.
_FIXED_COVERINGS = ("clothing.n.01", "floor_cover.n.01", "protective_covering.n.01",
                    "building_material.n.01", "structure.n.01")


@lru_cache(maxsize=1)
def _cover_pool() -> NDArray[np.int64]:
    def loose(n: str) -> bool:
        # judged by what the word's first sense is a kind of: a "lid" is a top (though a
        # lid is also a hat), a "shawl" a cloak
        g = lexicon.genus(n)
        return not (lexicon.is_a(n, *_FIXED_COVERINGS) and (
            not g or lexicon.index_of(g) is None or lexicon.is_a(g, *_FIXED_COVERINGS)))

    return np.array([lexicon.index_of(n) for n in lexicon.occluders() if loose(n)
                     and not _broad(n)], np.int64)


@lru_cache(maxsize=1)
def _cover_set() -> frozenset[int]:
    return frozenset(_cover_pool().tolist())


@lru_cache(maxsize=4096)
def cover_word(text: str) -> str | None:
    """The kind of loose covering ``text`` names ("green canvas tarp" -> "tarp",
    "upside-down crate" -> "crate"), or None if it names something else. Cached: the
    rule policy asks it of every object's label at every step."""
    pool = _cover_set()
    for p in reversed(_phrases(text)[0]):
        i = lexicon.index_of(p.head)
        if i is not None and i in pool:
            return p.head
    return None


def _occluders(task: str, k: int = 8) -> list[str]:
    """Kinds of covering worth lifting when the target may be hidden, the likeliest first:
    everyday coverings (canvas, covers, cloth, lids, boxes), a little towards the task."""
    pool = _cover_pool()
    nouns = lexicon.nouns()
    q = _embed([*_COVER_KINDS, task])
    fit = lexicon.embeddings()[pool] @ q.T
    # how common a kind of covering is weighs heavily: a rare one ("covert", "veiling")
    # is seldom what lies over the target
    prior = 0.2 * _cover_prior()[pool]
    queues = [list(np.argsort(-(0.85 * fit[:, j] + 0.15 * fit[:, -1] + prior)))
              for j in range(len(_COVER_KINDS))]
    out: list[str] = []
    genera: set[str] = set()  # one of each kind: not "cloak" and "shawl" both
    while len(out) < k and any(queues):
        for queue in queues:
            while queue:
                n = nouns[int(pool[queue.pop(0)])]
                if n not in out and lexicon.genus(n) not in genera:
                    genera.add(lexicon.genus(n))
                    out.append(n)
                    break
    return out[:k]


_QUERY_STEP = re.compile(r'query[^"]*"([^"]+)"', re.I)
_MOVE_STEP = re.compile(r"\b(grasp|lift|remove)\b.*\b(place|put|set)\b", re.I)
_NEGATIVE = re.compile(r"\brule (it|them) out\b|\bnot\b", re.I)
# A clause about what the target is not: the look-alikes ("the others are ..."), a thing
# to rule out, a thing no good for the purpose.
_NOT_IT = re.compile(r"\b(others?|rule (it|them) out|not|no good|never|wrong)\b", re.I)
_CLAUSE = re.compile(r";|(?<=[a-z)])\.\s")
_IS_IT = re.compile(r"\b(is|as) the one\b|\bthe right one\b|\bthat is it\b", re.I)
# "A red hand truck stands in ...", "Two grey posts with small screens stand at ...",
# "There is a white van in ...": a step that says what the thing looks like where it is.
# What it looks like is what a map of appearance matches, where a category ("charging
# station") may match nothing.
_COUNT = r"(?:an?|the|both|all|two|three|four|five|several|some)\s+"
# Words that stand for the things rather than say what they look like ("two lie side by
# side", "the others sit behind").
_NOT_A_LOOK = frozenset("""a an the both all two three four five six several some one ones
each it they them these those this that other others another rest""".split())  # noqa: SIM905
_DESCRIBED = (
    re.compile(rf"(?:^|[.;]\s+)(?:{_COUNT})?([a-z][a-z -]{{2,60}}?)\s+"
               r"(?:stands?|lies?|sits?|hangs?)\b", re.I),
    re.compile(rf"\bthere (?:is|are)\s+(?:{_COUNT})?([a-z][a-z -]{{2,60}}?)\s+"
               r"(?:in|on|at|along|near|by)\b", re.I),
)
_EVIDENCE = re.compile(r"\b(reads?|says?|label|logo|sticker|printed|print|prints|lettering|"
                       r"written|shows?|tag|word|words|marked|engraved|confirm|has|is a)\b",
                       re.I)
# What a step quotes of a label: a run of capitals ("CLINICAL WASTE — INFECTIOUS", "SIZE M
# (MEDIUM)", "LISBOA") or a quoted phrase. A lone capital ("A red box", "I") is no quote.
_CAPS = re.compile(r"\b[A-Z0-9][A-Z0-9'&%./-]*[A-Z0-9%]\b|\b[A-Z0-9]\b")
_QUOTE = re.compile(r"['\u2018\u201c\"]([^'\u2019\u201d\"]{2,80})['\u2019\u201d\"]")


def quoted_reading(step: str) -> list[str]:
    """The words ``step`` quotes from a label, lower case: its runs of capitals (a lone
    capital letter only beside a capital word, as in "SIZE M") and quoted phrases."""
    words: list[str] = []
    for m in _QUOTE.finditer(step):
        words += re.findall(r"[a-z0-9%]+", m.group(1).lower())
    toks = list(_CAPS.finditer(step))
    for i, m in enumerate(toks):
        t = m.group(0)
        if len(t) == 1 and not any(
                len(o.group(0)) > 1 and (o.start() - m.end() if o.start() > m.start()
                                         else m.start() - o.end()) <= 3
                for o in toks[max(0, i - 1):i + 2] if o is not m):
            continue  # "A red box", "I": a capital at a sentence's start, not a label
        words += re.findall(r"[a-z0-9%]+", t.lower())
    return list(dict.fromkeys(words))


# An order to go somewhere: the verb opens the step or a clause ("If nothing is found,
# drive ...", "... and stand in front of"); "White mugs stand on the desk" is no order.
_GO = re.compile(r"(?:^|[;,.]\s*|\b(?:then|and)\s+)(go|drive|head|walk|travel|stand|move)\b",
                 re.I)
# "north", "north-west", "south east", "western": one point or two, one match each.
_COMPASS = re.compile(r"\b(?:(north|south)(?:[- ]?(east|west))?|(east|west))(?:ern)?\b", re.I)
_UNIT = {"north": (0.0, 1.0), "south": (0.0, -1.0), "east": (1.0, 0.0), "west": (-1.0, 0.0)}


def heading(steps: list[str]) -> tuple[float, float] | None:
    """Which way the first step that sends the robot somewhere (and rules nothing out)
    points it by compass, if it does (the map frame: x east, y north), from its first
    clause, earlier words weighing more: "the room north of the corridor at its west
    end" is north first, then west."""
    for st in steps:
        if not _GO.search(st) or _NEGATIVE.search(st):
            continue
        clause = _CLAUSE.split(st)[0]
        v = np.zeros(2)
        weight = 1.0
        for m in _COMPASS.finditer(clause):
            parts = [p.lower() for p in m.groups() if p]
            for part in parts:
                v += weight * np.asarray(_UNIT[part]) / len(parts) ** 0.5
            weight /= 2
        norm = float(np.linalg.norm(v))
        # Only the first such step: later ones lead on from there (to where to put it).
        return (float(v[0] / norm), float(v[1] / norm)) if norm > 1e-9 else None
    return None


def task_heading(text: str) -> tuple[float, float] | None:
    """Which way the task itself points by compass ("the shed at the north end", "out
    west"), none where a clause with it is negated or the compass words cancel out."""
    v = np.zeros(2)
    for clause in _CLAUSE.split(text):
        if _NEGATIVE.search(clause):
            continue
        for m in _COMPASS.finditer(clause):
            parts = [p.lower() for p in m.groups() if p]
            for part in parts:
                v += np.asarray(_UNIT[part]) / len(parts) ** 0.5
    norm = float(np.linalg.norm(v))
    return (float(v[0] / norm), float(v[1] / norm)) if norm > 1e-9 else None


def reads_as(quoted: list[str], text: str) -> bool:
    """Whether ``text`` carries every word of a step's ``quoted`` reading, each as a
    whole word: "size m medium" in "... SIZE M (MEDIUM) ..." but not in "SIZE S"."""
    have = set(re.findall(r"[a-z0-9%]+", text.lower()))
    return bool(quoted) and all(w in have for w in quoted)


def _nouns_in(text: str) -> list[str]:
    phrases, _ = _phrases(text)
    return [p.head for p in phrases if lexicon.index_of(p.head) is not None]


def _without_count(words: list[str]) -> list[str]:
    """``words`` from the first that says what the things are ("two grey posts" ->
    "grey posts"; "two" alone -> nothing)."""
    i = 0
    while i < len(words) and words[i] in _NOT_A_LOOK:
        i += 1
    return words[i:]


def _described(steps: list[str]) -> list[str]:
    """The phrases of ``steps`` that say what a thing looks like where it stands:
    "Two grey posts with small screens stand at ..." gives "grey posts with small
    screens"; a phrase of more than six words is a clause, not a look."""
    out = []
    for st in steps:
        for m in (m for rx in _DESCRIBED for m in rx.finditer(st)):
            words = _without_count(m.group(1).lower().split())  # "two stand side by side"
            if 0 < len(words) <= 6:
                out.append(" ".join(words))
    return out


def _moved(step: str, named: set[str]) -> str | None:
    """What a "grasp X and place it ..." step says to move: the first noun after the verb
    ("grasp the cloth"), or, for "grasp it", the first noun the step names before it."""
    m = _MOVE_STEP.search(step)
    if m is None:
        return None
    after = step[m.end(1):]
    if not _PRONOUN.match(after) and (nouns := _nouns_in(after)):
        return nouns[0]  # what the verb names, even a concept also queried (a crate)
    return next((n for n in _nouns_in(step) if n not in named), None)


def _destination(step: str, target: set[str]) -> list[str]:
    """Where a step says to put the target: "Place the ladle on the dish rack and answer"
    gives ["dish rack", "rack"]. Nothing for a cover put aside ("grasp the sheet and
    place it on the floor"): what a grasp-and-place step moves is not the target, and
    the floor is where anything goes."""
    m = _PLACE.search(step)
    if m is None:
        return []
    if _MOVE_STEP.search(step) and (moved := _moved(step, set())) is not None \
            and moved not in target:
        return []
    where = re.split(r"\band\b|[;,.]", m.group(4), maxsplit=1)[0]
    phrases, _ = _phrases(where)
    heads = [p for p in phrases if p.head not in target]
    if not heads or heads[0].head in ("floor", "ground"):
        return []
    return list(dict.fromkeys((heads[0].concept, heads[0].head)))


_GO_TO = re.compile(r"\bgo (?:over |back )?to\b(.+)", re.I)
# Parts of a floor plan, not things a map of objects finds.
_SPATIAL = frozenset("""room corridor hallway hall area corner end side wall floor ground
kitchen bay yard lot entrance door doorway way middle centre center half part front back
person start north south east west""".split())  # noqa: SIM905


def _landmarks(steps: list[str], skip: set[str]) -> list[str]:
    """What "go to the X" steps send the robot to, leaving out what ``skip`` names (the
    target, its covers, where it goes) and parts of the floor plan ("the supply room")."""
    skip = {lexicon.singular(w) for w in skip}
    out: list[str] = []
    for st in steps:
        for m in _GO_TO.finditer(st):
            # the words up to the first that says where it is: "the grey steel shelving
            # unit against the south wall" gives "grey steel shelving unit"
            words = re.split(r"[;,.()]|\b(?:and|then|on|in|at|against|by|near|nearer|nearest|"
                             r"closer|beside|next|under|with|of|north|south|east|west|to|"
                             r"from|where|which|that|there|here|along|across|behind|beyond|"
                             r"past|around|outside|inside|into|onto|over|up|down|just|right|"
                             r"\w{3,}ed)\b",
                             m.group(1).lower(), maxsplit=1)[0].split()
            words = _without_count(words)
            head = lexicon.singular(words[-1]) if words else ""
            if 0 < len(words) <= 5 and head not in _SPATIAL and head not in skip:
                out.append(" ".join(words))
    return list(dict.fromkeys(out))


def read_instructions(reading: TaskReading, steps: list[str]) -> TaskReading:
    """The Oracle's reading: the task's, sharpened by step-by-step instructions: the
    concepts they say to query, the covers they say to lift, and what the target's
    evidence says (and what a ruled-out candidate's says)."""
    queries = [m.group(1).strip().lower() for st in steps for m in _QUERY_STEP.finditer(st)]
    named = set(queries + reading.primary)
    occluders = [n for st in steps if (n := _moved(st, named))]
    # A cover the steps describe ("a crumpled white bath towel lies on it") is asked for
    # by that look first: the bare noun finds every folded towel in the linen room too.
    described = _described(steps)
    occluders = [c for o in occluders for c in (*(d for d in described
                                                  if d != o and d.split()[-1] == o), o)]
    positive = [st for st in steps if _EVIDENCE.search(st) and not _NEGATIVE.search(st)
                and not _QUERY_STEP.search(st)]
    negative = [st for st in steps if _NEGATIVE.search(st)]
    # Per clause: "... reads SIZE M (MEDIUM) is the one; the others are SIZE S and SIZE L"
    # quotes the target in its first clause and the look-alikes in its second.
    # A clause of a step that rules something out is about that thing, unless it says
    # the target is the one ("... BED 1, so it is in use; rule it out").
    # What a label reads ("NOT FOR INJECTION") is not the step's own negation.
    def own(text: str) -> str:
        return _CAPS.sub(" ", _QUOTE.sub(" ", text))

    clauses = [(c, bool(_NOT_IT.search(own(c))) or (bool(_NEGATIVE.search(own(st)))
                                                   and not _IS_IT.search(c)))
               for st in steps if not _QUERY_STEP.search(st) for c in _CLAUSE.split(st)]
    reads = [q for c, no in clauses if _EVIDENCE.search(c) and not no
             and (q := quoted_reading(c))]
    reads_not = [q for c, no in clauses if _EVIDENCE.search(c) and no
                 and (q := quoted_reading(c))]
    # Where the instructions say to put the target, unless the task says so itself.
    target = {w for c in reading.primary for w in c.split()}
    place_target = reading.place_target or next(
        (d for st in steps if (d := _destination(st, target))), [])
    # The concepts the instructions say to query are the target (not where it goes); the
    # task's own reading only backs them up (queried after exploring, like any
    # secondary concept).
    primary = [q for q in dict.fromkeys(queries) if q not in place_target] or reading.primary
    # What a step says the thing looks like comes first: an appearance is what a map
    # matches best. Not what a step says to move aside: that is a cover, not the target.
    # Only the first look: later steps describe parts seen up close ("a cable hangs
    # from it"), which is evidence to read, not a thing to query.
    looks = [d for d in described[:1]
             if not any(o in d or d in o for o in occluders) and d not in primary]
    primary = list(dict.fromkeys(looks + primary))
    qualifier = " ".join([reading.qualifier, *positive]).strip()
    return TaskReading(primary=primary,
                       secondary=[c for c in dict.fromkeys(reading.primary + reading.secondary)
                                  if c not in primary],
                       qualifier=qualifier, proper_nouns=reading.proper_nouns,
                       fetch=reading.fetch, place_target=place_target,
                       functional=reading.functional,
                       occluders=list(dict.fromkeys(occluders)) or reading.occluders,
                       keywords=reading.qualifier, avoid=" ".join(negative),
                       context=[c for c in reading.context if c not in primary],
                       lift_named=bool(occluders), reads=reads, reads_not=reads_not,
                       heading=heading(steps) or reading.heading,
                       landmarks=_landmarks(steps, {w for c in (*primary, *occluders,
                                                                *place_target, *target)
                                                    for w in c.split()}))
