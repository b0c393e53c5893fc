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
round along across past towards toward away upstairs downstairs
can could would should will shall may might must do does did done doing is are was were be been
being am has have had having get gets got let lets what which who whom whose where when why
how whether there here need needs needed want wants wanted like would-be ideally maybe perhaps
find locate bring fetch grab give take show tell look see go come check identify
determine report help know think make sure use used using
something anything nothing everything someone anyone thing things stuff object objects item
items somewhere anywhere place spot way
i've i'd i'll i'm we've we'd we'll we're you've you'd you'll you're they've they'd
they'll they're he'd he'll she'd she'll it'll that'll there'll isn't aren't wasn't weren't
don't doesn't didn't can't cannot couldn't won't wouldn't shouldn't haven't hasn't hadn't
mustn't needn't let's""".split())  # noqa: SIM905
# After these a word is a verb ("I cross", "to cut", "can stay", "I've left"), not a noun.
_VERB_BEFORE = frozenset("""i we you they he she who anyone someone anybody somebody nobody
to can could would should will shall may
might must please let lets don't doesn't didn't cannot can't couldn't won't wouldn't i've i'd
i'll i'm we've we'd we'll we're you've you'd you'll you're they've they'd they'll they're
isn't aren't wasn't weren't haven't hasn't hadn't""".split())  # noqa: SIM905
# Auxiliaries after which a participle ("has been *descaled*", "is *broken*") is a verb form.
_AUX = frozenset("""is are was were be been being has have had am get gets got
""".split())  # noqa: SIM905
# "get" fetches when it says for whom ("get me the ..."): "get the box down" does not
_FETCH = re.compile(r"\b(bring|fetch|get (?:me|us|him|her)|grab|hand (?:me|us|it|them|over)|"
                    r"give|pick up|retrieve)\b", re.I)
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
# What "something" usually is: a device, tool, container, conveyance, equipment, a
# made thing or a material; not a structure one builds or digs (a ditch, a mine shaft).
_THING_KINDS = ("instrumentality.n.03", "implement.n.01", "covering.n.02", "material.n.01",
                "artifact.n.01")
_NOT_THINGS = ("structure.n.01", "area.n.05", "excavation.n.03", "way.n.06",
               "craft.n.02")  # ships and aircraft are boarded, not used at hand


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
    # the next kinds, ranked, for when every other rule is spent and actions are left
    further: list[str] = field(default_factory=list)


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
    owner: bool = False  # a possessive ("the chief's" cake): who it belongs to, not it


def _tokens(text: str) -> list[tuple[str, int]]:
    return [(m.group(0), m.start()) for m in re.finditer(r"[A-Za-z0-9][A-Za-z0-9'’-]*",
                                                          text.replace("’", "'"))]


def _possessive(word: str) -> bool:
    w = word.lower()
    return w.endswith("'s") or (w.endswith("s'") and len(w) > 3)


def _bare(word: str) -> str:
    w = word.lower()
    return w[:-2] if w.endswith("'s") else w[:-1] if w.endswith("s'") else w


def _unknown(word: str) -> bool:
    """A word WordNet does not know at all ("clicker", "jerrycan"): in a noun phrase it is
    most likely a name for the thing, as a person would take it."""
    return word.isalpha() and len(word) > 2 and not lexicon.lemma_kinds(word) \
        and not lexicon.lemma_kinds(lexicon.singular(word)) and lexicon.verb_base(word) is None


def _phrases(text: str) -> tuple[list[_Phrase], list[str]]:
    """The noun phrases of ``text`` and its proper nouns. A phrase is a run of content
    words (not function words, not in verb position) ending in a noun."""
    phrases, proper, _ = _parse(text)
    return phrases, proper


def _can_is_a_noun(toks: list[tuple[str, int]], i: int, after_word: bool) -> bool:
    """"the fuel *can* with the mix", "a watering *can*": "can" right after a noun and not
    before a verb is a container, not the modal ("the robot *can* cross")."""
    if not after_word:
        return False
    nxt = _bare(toks[i + 1][0]) if i + 1 < len(toks) else ""
    return not nxt or nxt in _STOP or "v" not in lexicon.lemma_kinds(nxt)


def _parse(text: str) -> tuple[list[_Phrase], list[str], set[str]]:
    """:func:`_phrases`, and the words read as verbs ("put", "cross", "charge")."""
    toks = _tokens(text)
    text = text.replace("\u2019", "'")
    runs: list[list[str]] = [[]]
    owners: set[int] = set()  # runs that end in a possessive
    proper: list[str] = []
    names: set[str] = set()  # lower-case proper nouns: never the head of a phrase
    verbs: set[str] = set()
    for i, (tok, pos) in enumerate(toks):
        low = _bare(tok)
        prev = toks[i - 1][0].lower() if i else ""
        gap = text[toks[i - 1][1] + len(toks[i - 1][0]): pos] if i else ""
        breaks = bool(re.search(r"[,.;:!?()\"]", gap))
        if breaks:
            runs.append([])
        if low == "can" and _can_is_a_noun(toks, i, bool(runs[-1]) and not breaks):
            runs[-1].append(low)
            continue
        # a participle after an auxiliary ("has been *descaled*") ends the phrase but
        # says what the thing is like: it stays a qualifier
        participle = prev in _AUX and low.endswith(("ed", "en", "ing")) \
            and lexicon.verb_base(low) is not None
        is_verb = (prev in _VERB_BEFORE and not breaks and "v" in lexicon.lemma_kinds(low)
                   ) or (i == 0 and "v" in lexicon.lemma_kinds(low)) or _finite_verb(
                       low, prev, bool(runs[-1])) or (
                       prev in _VERB_BEFORE and not breaks and lexicon.verb_base(low) is not None)
        if is_verb and low not in _STOP:
            verbs.add(low)
        is_verb = is_verb or participle
        if low in _STOP or is_verb or low.isdigit():
            runs.append([])
            continue
        # a capital at a sentence's start says nothing ("Put it on the table"), unless
        # WordNet does not know the word at all
        starts = i == 0 or bool(re.search(r"[.!?]", gap))
        capital = tok[0].isupper() and (not starts or not lexicon.lemma_kinds(low))
        # "Engine 2", "Room 101": a capitalised word before a number is a name
        numbered = capital and i + 1 < len(toks) and toks[i + 1][0].isdigit()
        if capital and (lexicon.index_of(lexicon.singular(low)) is None or numbered) and not (
                i == 0 and lexicon.lemma_kinds(low)):
            proper.append(tok[:-2] if tok.lower().endswith("'s") else tok)
            names.add(low)
            if _possessive(tok) or numbered:  # "Alex's laptop": the owner, then the thing
                runs.append([])
                continue
        runs[-1].append(low)
        if _possessive(tok):
            owners.add(len(runs) - 1)
            runs.append([])
    out: list[_Phrase] = []
    for k, run in enumerate(runs):
        found = _split_run(run, names)
        if found and k in owners:
            found[-1] = _Phrase(found[-1].words, found[-1].head, found[-1].concept,
                                found[-1].modifiers, owner=True)
        out.extend(found)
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


def _split_run(run: list[str], names: Iterable[str] = ()) -> list[_Phrase]:
    """Lexicon nouns in a run of content words, longest match first ("fire extinguisher",
    not "fire" and "extinguisher"); the words before a noun modify it. A word WordNet
    does not know that ends the run is its head ("presentation clicker"); ``names``
    (proper nouns) never are."""
    names = set(names)
    out: list[_Phrase] = []
    i, start = 0, 0
    while i < len(run):
        match = None
        for n in (3, 2, 1):
            if i + n > len(run):
                continue
            words = run[i: i + n]
            cand = " ".join([*words[:-1], lexicon.singular(words[-1])])
            last = i + n == len(run)
            if lexicon.index_of(cand) is not None or (
                    n == 1 and "n" in lexicon.lemma_kinds(cand)
                    and last) or (  # a noun WordNet knows, ending the phrase
                    n == 1 and last and _unknown(cand) and cand not in names):
                match = (n, cand)
                break
        if match is None:
            i += 1
            continue
        n, noun = match
        # another noun follows ("compost bin", "zip tie"): this one is a modifier
        nxt = run[i + n: i + n + 1]
        plural = run[i + n - 1] != noun.split()[-1]
        nxt_noun = bool(nxt) and ("n" in lexicon.lemma_kinds(lexicon.singular(nxt[0])) or (
            i + n + 1 == len(run) and _unknown(nxt[0]) and nxt[0] not in names))
        # ...unless this one is plural and the next ends in -s: "extinguishers works"
        if nxt_noun and not (plural and nxt[0].endswith("s") and not nxt[0].endswith("ss")):
            i += n
            continue
        mods = run[start:i]
        # noun modifiers right before the head make a compound ("communications tower",
        # "sippy cup": a word WordNet does not know is part of the name too)
        k = len(mods)
        while k > 0 and (("n" in lexicon.lemma_kinds(lexicon.singular(mods[k - 1]))
                          and "a" not in lexicon.lemma_kinds(mods[k - 1]))
                         or (_unknown(mods[k - 1]) and mods[k - 1] not in names)):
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
          priors: NDArray[np.float32] | None = None, agents: frozenset[str] = frozenset(),
          terms: frozenset[str] = frozenset(), acts: frozenset[str] = frozenset(),
          kind_bonus: float = 0.08, term_bonus: float = 0.03, by_name: str = "",
          only: set[str] | None = None, distinct: bool = False) -> list[str]:
    """Lexicon nouns ordered by how well their gloss fits the queries (weighted cosine),
    with a bonus for the kinds of thing asked for and for nouns sharing a specific
    WordNet ancestor with ``like``, and one for everyday words (a penalty for rare ones).
    ``agents``: nouns WordNet derives from the purpose's verb ("extinguisher" from
    "extinguish"): such a noun, or one that ends in it or is a kind of it, does what the
    verb says. ``acts``: word stems of the act (the verb, its synonyms, the verbs it is a
    way of); ``terms``: of the purpose's other words; a gloss that says them fits it."""
    nouns = lexicon.nouns()
    emb = lexicon.embeddings()
    q = _embed(queries)
    w = np.asarray(weights, np.float32) / float(sum(weights))
    fit = (emb @ q.T) @ w
    if by_name:
        # what the noun's name alone brings to mind for the purpose ("scissors" for
        # cutting a zip tie), beside what its gloss says it is
        # less what any purpose brings to mind ("stuff", "thing" fit every one)
        e = _embed([by_name, _NO_PURPOSE])
        names = lexicon.name_embeddings()
        fit = fit + _NAME_WEIGHT * (names @ e[0] - names @ e[1])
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
    glosses = lexicon._lexicon().glosses
    agent_senses = {f"{a.replace(' ', '_')}.n.{n:02d}" for a in agents for n in (1, 2, 3)}

    def does_it(i: int) -> float:
        """What the verb derives, by name or by kind ("fire extinguisher"); a gloss that
        says the act ("a device for *extinguishing* small fires") or, a little, the
        purpose's other words ("used to move *heavy* objects")."""
        n = nouns[i]
        named = n in agents or n.split()[-1] in agents or lexicon.genus(n) in agents \
            or bool(anc[i] & agent_senses)
        words = re.findall(r"[a-z]+", glosses[i].lower())
        act = any(w.startswith(t) for t in acts for w in words)
        said = sum(any(w.startswith(t) for w in words) for t in terms - acts)
        return (_AGENT if named else 0.0) + (_ACT if act else 0.0) + min(2, said) * term_bonus

    unkind = set(_NOT_THINGS) if kind_set and not kind_set & set(_PLACE_KINDS) else set()
    bonus = {i: (kind_bonus if kind_set and anc[i] & kind_set and not anc[i] & unkind
                 else 0.0)
             + (0.08 if like_set and anc[i] & like_set else 0.0) + does_it(i) for i in top}
    ranked = (nouns[i] for i in sorted(top, key=lambda i: -(base[i] + bonus[i])))
    # ``exclude``: nouns with any of these words; ``only``: these nouns themselves
    def skip(n: str) -> bool:
        return n in exclude or bool(set(n.split()) & exclude) or n in (only or ())

    if not distinct:
        return _first(ranked, k, skip)
    # kinds that differ, not variants of one ("wire cutter", "pipe cutter", "tile
    # cutter"): one noun per head word, so the next queries try another kind of thing
    heads: set[str] = set()

    def skip_variant(n: str) -> bool:
        if skip(n) or n.split()[-1] in heads:
            return True
        heads.add(n.split()[-1])
        return False

    return _first(ranked, k, skip_variant)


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


_NAME_WEIGHT = 0.5  # functional ranking: a noun's name against the purpose, beside its gloss
_NO_PURPOSE = "something used for it"  # what a name brings to mind for any purpose
_AGENT = 0.08  # functional ranking: a noun the purpose's verb derives ("cutter" of "cut")
_ACT = 0.08  # ... a gloss that says the act ("for extinguishing", "used to cut")
_USED_KIND = 0.15  # ... and one of the kinds of thing that are used (tools, devices...)
# Verbs that only say a purpose follows ("use it to", "need to"), and particles of
# phrasal verbs ("put it out", "sweep up").
_HOLLOW = frozenset("use help need try able want make get".split())  # noqa: SIM905
_PARTICLES = ("out", "up", "off", "down", "in", "away", "over", "back", "on")


@dataclass(frozen=True)
class _Act:
    """The act a purpose asks for: its verb (phrasal: "put out"), the words of the
    WordNet senses that fit the task ("smother"), the nouns those senses derive
    ("extinguisher"), the verb's own forms (never the thing sought: "digs", "slice"),
    and the purpose's word stems."""

    verb: str
    synonyms: tuple[str, ...] = ()
    gloss: str = ""  # what the sense that fits best means ("turn up, loosen, or remove earth")
    agents: frozenset[str] = frozenset()
    forms: set[str] = field(default_factory=set)
    terms: frozenset[str] = frozenset()
    acts: frozenset[str] = frozenset()


def _stems(text: str) -> set[str]:
    """Prefixes a word's forms share: "digging" and "dig" share "dig", "measuring" and
    "measure" "measur"; "conducts" gives "conduct"."""
    out = set()
    for w in re.findall(r"[a-z]+", text.lower()):
        if len(w) < 3:
            continue
        base = lexicon.verb_base(w) or lexicon.singular(w)
        out.add(base[:-1] if base.endswith("e") and len(base) > 4 else base)
    return out


def _purpose_act(purpose: str, text: str, senses: int = 2) -> _Act:
    """What ``purpose`` asks to do: its first verb (not an adverb, not "use to"), with a
    particle when WordNet has the phrasal verb ("put it out" -> "put out"), and what the
    verb's senses nearest to the whole ``text`` say and derive."""
    words = re.findall(r"[A-Za-z'-]+", purpose.lower())
    verb, base, at = "", None, 0
    for j, w in enumerate(words):
        light = w in ("put", "take", "get", "keep", "hold")  # verbs among the stop words
        kinds = lexicon.lemma_kinds(w)
        if (w in _STOP and not light) or ("r" in kinds and "v" not in kinds):
            continue  # "I can", "safely", "also"
        b = lexicon.verb_base(w)
        if b is None:
            break  # the purpose does not start with an act
        if b in _HOLLOW and j + 1 < len(words) and words[j + 1] in ("to", "it", "them"):
            continue  # "use it to join", "need to cut"
        verb, base, at = w, b, j
        break
    if base is None:
        return _Act(verb=" ".join(words[:1]))
    for part in words[at + 1: at + 4]:  # "put it out", "wipe it up", "sweep up"
        if part in _PARTICLES and lexicon.verb_senses(f"{base} {part}", 1):
            base, verb = f"{base} {part}", f"{base} {part}"
            break
    found = lexicon.verb_senses(base)
    terms = frozenset(_stems(" ".join(w for w in words[at + 1:] if w not in _STOP
                                      and w not in _PARTICLES)))
    if not found:
        return _Act(verb=verb, forms={verb, base}, terms=terms)
    # The senses that fit the task: "put out" the fire is smothering it, not annoying
    # someone; WordNet's order (most frequent first) breaks near ties.
    e = _embed([text, *(f"{', '.join(s.lemmas)}: {s.gloss}" for s in found)])
    fit = e[1:] @ e[0] + np.array([0.04 / (k + 1) for k in range(len(found))])
    best = [found[int(k)] for k in np.argsort(-fit)[:senses]]
    syn = [w for s in best for w in s.lemmas if w != base and " " not in w]
    # what does the act, by name: "cutter", "extinguisher", "opener" (not the act itself)
    # a sense that names no doer by itself ("douse", "smother": to put out) takes those of
    # the act it is a way of ("extinguish" -> "extinguisher")
    derived = [n for s in best for n in s.derived]
    derived += [n for s in best if not any(d.endswith(("er", "or")) for d in s.derived)
                for b in s.broader if " " not in b for t in lexicon.verb_senses(b, 2)
                for n in t.derived]
    agents = frozenset(n for n in derived if lexicon.index_of(n) is not None
                       and n.endswith(("er", "or")) and n != base
                       and lexicon.is_a(n, *_THING_KINDS, "device.n.01", "instrumentality.n.03"))
    # the verb's own forms and the nouns of the act itself ("digs", "putter", "slice")
    # are not what does it; "pump" (a device) and "light" (a source of light) are
    head = base.split()[0]
    own = {w for s in lexicon.verb_senses(head) for w in s.derived}
    forms = {verb, base, head, head + "s", head + "es", head + "ing", head + "er", head + "ter",
             *(n for n in own | {n for s in best for n in s.derived}
               if n.startswith(head[:4]) and n not in agents)}
    # ...and any noun that is a form of the verb ("weight", "diggings"), unless the
    # verb derives it as a device ("lighter" of "light", "pump" of "pump")
    keep = {n for n in own | agents if lexicon.index_of(n) is not None and n != head
            and lexicon.is_a(n, "device.n.01")}
    forms |= {stem + suffix for stem in (head, head + head[-1])  # "diggings"
              for suffix in ("s", "es", "ing", "ings", "t", "th", "ment")}
    forms -= keep
    acts = frozenset(_stems(" ".join(w for s in best for w in (*s.lemmas, *s.broader)
                                     if " " not in w)))
    return _Act(verb=verb, synonyms=tuple(dict.fromkeys(syn)), gloss=best[0].gloss,
                agents=agents - {head}, forms=forms, terms=terms, acts=acts)


# A question of where such things are kept, not of where one of them is: "Where are the
# towels likely to be?", "Where would the medicines be kept?", "Where would I find ..."
_KEPT = re.compile(r"^\s*where\b(?!\s+(?:can|could)\s+(?:i|we)\b)(?=.*\b(?:likely|usually|"
                   r"normally|typically|generally|kept|stored|stacked|keep|store|would|might|"
                   r"should)\b)", re.I)
# What things are kept in: containers, furniture, rooms, buildings, shelves, white goods.
_STORE_KINDS = ("container.n.01", "furniture.n.01", "room.n.01", "building.n.01",
                "support.n.10", "white_goods.n.01")
_STORE_ACTS = frozenset({"stor", "keep", "kept", "hold", "hous"})


@lru_cache(maxsize=1)
def _things() -> tuple[str, ...]:
    return lexicon.nouns()


@lru_cache(maxsize=1)
def _rank_pool() -> tuple[str, ...]:
    """The lexicon nouns that are places or things one keeps things in."""
    return tuple(n for n in lexicon.nouns() if lexicon.is_a(n, *_STORE_KINDS))


def _storage(thing: _Phrase, text: str, exclude: set[str]) -> list[str]:
    """Where things like ``thing`` are kept, likeliest first: a place whose gloss says it
    stores things ("a shed for storing tools") and, better, things of its kind."""
    what = thing.concept
    kind = lexicon.genus(thing.head)
    # not the things themselves, nor things of their kind ("reading lamp" for bulbs)
    kin = _specific_ancestors(thing.head, limit=150)
    exclude = exclude | {n for n in _rank_pool() if lexicon.is_a(n, *kin)} if kin else exclude
    return _rank([f"a place where {what} are kept", f"a cupboard, box or room to store {what}",
                  text], [0.45, 0.35, 0.2], exclude=exclude, kinds=_STORE_KINDS, k=6,
                 acts=_STORE_ACTS, terms=frozenset(_stems(f"{what} {thing.head} {kind}")),
                 kind_bonus=0.1, term_bonus=0.06)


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


def _affirmed(text: str) -> list[str]:
    """The words of ``text`` (bare, lower case) but those a negation bears on, up to the
    end of its clause: "the radio isn't in *the charger*" says where it is not, not what
    it is like."""
    out: list[str] = []
    negated = False
    prev_end = 0
    for tok, pos in _tokens(text):
        if re.search(r"[,.;:!?]", text[prev_end:pos]):
            negated = False
        low = tok.lower()
        if low in ("not", "no", "never") or low.endswith("n't"):
            negated = True
        elif not negated:
            out.append(_bare(tok))
        prev_end = pos + len(tok)
    return out


def _target(phrases: list[_Phrase]) -> _Phrase:
    """The phrase that names the thing sought: not an owner ("the chief's" birthday
    cake, "the lieutenant's" helmet), a thing before people (a crew, an officer), the
    first such."""
    things = [p for p in phrases if not p.owner]
    return next((p for p in things if lexicon.index_of(p.head) is not None
                 or not lexicon.names_people(lexicon.singular(p.head))),
                things[0] if things else phrases[0])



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
    kept = bool(_KEPT.search(main)) and trigger is None and bool(phrases)
    functional = trigger is not None or kept
    # the qualifier is what the target is like, not what to do with it ("put", "cross")
    content = [w for w in _affirmed(_DEICTIC.sub(" ", main)) if w not in _STOP and w not in verbs]
    occ = _occluders(text)
    context: list[str] = []
    further: list[str] = []
    if kept:
        # "Where are the spare batteries likely to be?": where such things are kept is
        # what to look for (a drawer, a cupboard), then the things themselves
        thing = _target(phrases)
        primary = _storage(thing, text, exclude=named)[:3]
        secondary = list(dict.fromkeys([thing.concept, thing.head]))
        qualifier = main
    elif functional:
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
        # "safely" says how, not what with: the queries go without adverbs
        purpose = " ".join(w for w in purpose.split() if not (
            "r" in lexicon.lemma_kinds(w.lower().strip(",.")) and w.lower().endswith("ly")))
        # "something to move *them* with": the pronoun stands for what the task named
        # first (the heavy boxes); what they are shapes what moves them
        said = [p for p in phrases if not p.owner and p.head not in _SPATIAL]
        if said:
            purpose = re.sub(r"\b(them|these|those)\b", " ".join(said[0].words), purpose,
                             flags=re.I)
        act = _purpose_act(purpose, text)
        syns = act.synonyms[:2]
        queries = [f"{lead} {act.verb}", f"{lead} {purpose}", text,
                   *([f"{lead} {act.gloss}"] if act.gloss else []),
                   *(f"{lead} {w}" for w in syns)]
        weights = [0.35, 0.3, 0.1, *([0.1] if act.gloss else []),
                   *([0.15 / max(1, len(syns))] * len(syns))]
        # what one uses is a thing made for it: a tool, a device, a container (a ditch
        # is dug, not used to dig); not what the task is about, nor its kin (knots, for
        # a zip tie to cut; crates, for boxes to move)
        # ...what the task is about being made things, not events ("on fire": an extinguisher
        # for a fire is still a "fire extinguisher")
        named = {w for p in phrases for w in (*p.concept.split(), *p.words)
                 if lexicon.index_of(p.head) is None
                 or lexicon.is_a(lexicon.genus(p.head) or p.head, "artifact.n.01")}
        about = {p.head for p in phrases if lexicon.index_of(p.head) is not None}
        kin = {a for h in about for a in _specific_ancestors(h, limit=30)}
        named = named | {n for n in _things() if lexicon.is_a(n, *kin)} if kin else named
        ranked = _rank(queries, weights, exclude=named, kinds=kinds, like=like, only=act.forms,
                       k=12, agents=act.agents, terms=act.terms, acts=act.acts,
                       kind_bonus=0.08 if place else _USED_KIND,
                       by_name=f"{lead} {purpose}", distinct=True)
        primary, secondary, further = ranked[:3], ranked[3:6], ranked[6:]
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
        target = _target(after or phrases)
        primary = list(dict.fromkeys([target.concept, target.head]))
        named = {*target.concept.split(), *target.words}
        # what sets it apart is said from the ask on: the sentence before it ("the lawn
        # sprinklers will not stop") is why, not what the target is like
        if after:
            tail = {_bare(t) for t, _ in _tokens(rest)}
            content = [w for w in content if w in tail]
        qual_words = [w for w in content if w not in named or w in target.modifiers]
        qualifier = " ".join(dict.fromkeys(qual_words))
        # ...and what else the task names is not a kind of it: "the lawn sprinklers will
        # not stop" is why the valve is sought, and a sprinkler is no valve
        others = {w for p in phrases if p is not target for w in (p.concept, p.head)}
        secondary = _related(target.head, text, exclude=set(primary) | others, k=3)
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
                       occluders=occ, context=context, heading=task_heading(text),
                       further=[c for c in further if c not in primary + secondary])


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
# "rule it out", "Rule out the printer whose ...", "... are ruled out", "not", "isn't"
_RULE_OUT = r"\brul(?:e|es|ed|ing)\s+(?:(?:it|them|this|that|these|those|both)\s+)?out\b"
_NEGATIVE = re.compile(rf"{_RULE_OUT}|\bnot\b|n't\b", re.I)
# A clause about what the target is not: the look-alikes ("the others are ..."), a thing
# to rule out, a thing no good for the purpose.
_NOT_IT = re.compile(rf"\b(others?|not|no good|never|wrong)\b|n't\b|{_RULE_OUT}", re.I)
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


def quoted_readings(step: str) -> list[list[str]]:
    """What ``step`` quotes from labels, one entry per quote, lower case: each run of
    capitals ("PRINT COMPLETE and the one that reads PRINTING" quotes two) and each quoted
    phrase; a lone capital letter only beside a capital word, as in "SIZE M"."""
    out: list[list[str]] = []
    for m in _QUOTE.finditer(step):
        if words := re.findall(r"[a-z0-9%]+", m.group(1).lower()):
            out.append(words)
    toks = list(_CAPS.finditer(step))
    run: list[str] = []
    end = -1

    def close() -> None:
        # capitals right before a noun name a kind ("3D printers", "SAE sockets"), they
        # quote no label
        nxt = re.match(r"\s+([a-z]+)", step[end:])
        if run and not (nxt and nxt.group(1) not in _STOP
                        and "n" in lexicon.lemma_kinds(lexicon.singular(nxt.group(1)))):
            out.append(list(run))

    for i, m in enumerate(toks):
        t = m.group(0)
        if len(t) == 1 and not any(
                len(o.group(0)) > 1 and (o.start() - m.end() if o.start() > m.start()
                                         else m.start() - o.end()) <= 3
                for o in toks[max(0, i - 1):i + 2] if o is not m):
            continue  # "A red box", "I": a capital at a sentence's start, not a label
        # capitals joined by spaces, dashes, brackets and signs are one quote; a word in
        # lower case between them ("and the one whose screen reads") ends it
        if run and re.search(r"[a-z]", step[end:m.start()]):
            close()
            run = []
        run += re.findall(r"[a-z0-9%]+", t.lower())
        end = m.end()
    close()
    return out


def quoted_reading(step: str) -> list[str]:
    """Every word ``step`` quotes from a label (:func:`quoted_readings`), in order."""
    return list(dict.fromkeys(w for q in quoted_readings(step) for w in q))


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
        # the clause that sends it and those before it that say where ("A hand truck
        # stands in the room south of the corridor. Go to it."), but none that rules
        # something out ("Go north to the shelves; rule out the blue ones")
        parts = [c for c in _CLAUSE.split(st) if not _NEGATIVE.search(_CAPS.sub(" ", c))]
        go = next((k for k, c in enumerate(parts) if _GO.search(c)), None)
        if go is None:
            continue
        clause = " ".join(parts[:go + 1])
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
    low = text.lower()
    have = set(re.findall(r"[a-z0-9%]+", low))
    return bool(quoted) and all(w in have or any(says(low, f) for f in lexicon.short_forms(w))
                                for w in quoted)


def says(text: str, phrase: str) -> bool:
    """Whether lower-case ``text`` has ``phrase`` as whole words ("carbon dioxide")."""
    return re.search(rf"(?<![a-z0-9]){re.escape(phrase)}(?![a-z0-9])", text) is not None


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
    def own(text: str) -> str:
        return _CAPS.sub(" ", _QUOTE.sub(" ", text))

    positive = [st for st in steps if _EVIDENCE.search(st) and not _NEGATIVE.search(own(st))
                and not _QUERY_STEP.search(st)]
    negative = [st for st in steps if _NEGATIVE.search(own(st))]
    # Per clause: "... reads SIZE M (MEDIUM) is the one; the others are SIZE S and SIZE L"
    # quotes the target in its first clause and the look-alikes in its second.
    # A clause of a step that rules something out is about that thing, unless it says
    # the target is the one ("... BED 1, so it is in use; rule it out").
    # What a label reads ("NOT FOR INJECTION") is not the step's own negation.
    clauses = [(c, bool(_NOT_IT.search(own(c))) or (bool(_NEGATIVE.search(own(st)))
                                                   and not _IS_IT.search(c)))
               for st in steps if not _QUERY_STEP.search(st) for c in _CLAUSE.split(st)]
    reads = [q for c, no in clauses if _EVIDENCE.search(c) and not no
             for q in quoted_readings(c)]
    reads_not = [q for c, no in clauses if _EVIDENCE.search(c) and no
                 for q in quoted_readings(c)]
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
