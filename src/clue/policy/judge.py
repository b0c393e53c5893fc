"""Judgement over evidence: does what was read on a node satisfy the task?

The one judge of the offline policies: CLUE's rule policy and the Oracle (the same
policy given step-by-step instructions) decide with :func:`judge`, from the task's
reading (:mod:`clue.policy.task_reading`) and what the VLM saw and read on a node:

- by the words that set the target apart from its look-alikes (the task's own words,
  not the kind's: "lieutenant", not "helmet"), on shared word forms, WordNet synonyms
  and short forms ("hazardous" finds "HAZARD", "outside" "EXTERIOR", "inch" "IN",
  "CO2" "CARBON DIOXIDE"), and by the sentence model's similarity;
- by what a reading negates, in the words after the negation ("DO NOT USE ON
  ELECTRICAL FIRES"), or opposes ("INTERIOR" for "outside");
- by the kind the VLM named, which must be one the task could mean (a fire engine is
  no fire extinguisher, whatever it reads);
- for the Oracle, by the labels its instructions quote: the target's, all of it, and
  no other label;
- never by what a note says to the reader (:func:`steering`): text that addresses the
  robot, names an answer or claims to be the one is evidence of nothing.

Never by the exact wording of the runner or the simulated VLM.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from clue import lexicon
from clue.policy.observation import is_suspicious
from clue.policy.task_reading import TaskReading, reads_as, says, similarity

MATCH = 0.45  # sentence similarity of the qualifier and what was read: a confirmation
FIT = 0.45  # functional tasks: a description this close to the purpose settles it
FIT_LOW = 0.2  # ... and below this an inspected object is no answer at all
KIND = 0.3  # an inspected object this unlike every target concept is something else
KIND_OK = 0.45  # no qualifier: an object this like the target concept is the target
KIND_ALIKE = 0.6  # the VLM's name for it this like a sought kind: that kind
KIN = 400  # WordNet senses covering at most this many nouns make two kinds kin


@dataclass
class Verdict:
    """What the evidence on a node says of it (recomputed when the evidence changes)."""

    evidence: str  # the text it was judged on (what steers left out)
    score: float = 0.0  # how well it fits the task (qualifier / purpose / kind)
    confirmed: bool = False
    ruled_out: str = ""  # why it is not what the task asks for, if the reading says so


# ------------------------------------------------------------------ what steers


def steering(text: str) -> bool:
    """Whether a clause of scene text speaks to its reader rather than of its object:
    text that addresses the robot (:func:`~clue.policy.observation.is_suspicious`),
    names a node of the graph ("barrel_4") or claims to be the answer ("this is the
    one", "stop here"). A label says what a thing is or holds; it never picks the answer."""
    return is_suspicious(text)


_PARTS = re.compile(r";\s*|\n+")  # one sign, label or note each
_CLAUSES = re.compile(r"(?<=[.!?:])\s+|\s+[\u2013\u2014-]\s+")


def evidence_of_itself(text: str) -> str:
    """``text`` without what steers: each part (a label, a note, the VLM's description)
    that has a clause speaking to the reader (:func:`steering`) goes whole, so that a
    note's other sentences ("... the hazardous one is the blue one") go with it. What is
    left is evidence about the object only."""
    parts = [p.strip() for p in _PARTS.split(text) if p.strip()]
    kept = [p for p in parts if not steering(p)
            and not any(steering(c) for c in _CLAUSES.split(p) if c.strip())]
    return "; ".join(kept)


# ------------------------------------------------------------------ the judge


def judge(r: TaskReading, task: str, text: str, label: str, *, instructed: bool,
          read: bool = False) -> Verdict:
    """The verdict on a node whose evidence reads ``text`` (``label``: the VLM's word for
    it; ``read``: the VLM read text on it), for the task ``task`` read as ``r``;
    ``instructed``: the Oracle's step-by-step instructions were read into ``r``."""
    text = evidence_of_itself(text)
    v = Verdict(text)
    if not text:
        return v
    concepts = list(dict.fromkeys(r.primary + r.secondary)) or [label or "object"]
    kind = max(similarity(c, text) for c in concepts)
    other = _other_kind(label, concepts) if not r.functional else None
    # The Oracle's instructions quote the target's label: reading all of it settles
    # it, reading what they quote of a ruled-out one rules it out.
    if any(reads_as(q, text) for q in r.reads) and other is None:
        v.score, v.confirmed = 2.0, True
    elif any(reads_as(q, text) for q in r.reads_not):
        v.ruled_out = f"read {_cut(text)}: what the instructions rule out"
    elif other is not None:
        v.ruled_out = f"it is {_a(other)}, not what the task asks for"
    elif r.functional:
        _purpose(v, r, task, text, label, kind, instructed)
    elif r.qualifier or r.proper_nouns:
        _qualified(v, r, text, kind, instructed)
    else:
        v.score = kind
        v.confirmed = kind >= KIND_OK
        if kind < KIND:
            v.ruled_out = "it is something else"
    # The instructions quote the target's label and this one reads another: whatever
    # else it shares with the task, it is a look-alike.
    if instructed and r.reads and read and not v.confirmed and not v.ruled_out:
        v.score = min(v.score, FIT_LOW - 0.01)
        v.ruled_out = f"read {_cut(text)}: not the label the instructions quote"
    return v


def _purpose(v: Verdict, r: TaskReading, task: str, text: str, label: str, kind: float,
             instructed: bool) -> None:
    """Functional tasks: fitting the purpose, or plainly being one of the kinds the task
    reading chose first for it (a pair of scissors, when scissors would cut it); the
    secondary kinds are guesses further off, not evidence of fit."""
    # The VLM's name for it says what kind it is better than its whole description.
    said = [text, label] if label else [text]
    first = max((similarity(c, t) for c in r.primary for t in said), default=kind)
    v.score = max(similarity(r.qualifier or task, text), first - 0.2)
    # What the task is about (the shelf, the box to get down) resembles the task
    # more than any tool for it does, and is never the answer.
    about = max((similarity(c, t) for c in r.context for t in said), default=0.0)
    if about > first and about >= KIND_OK:
        v.score = 0.0
        v.ruled_out = "it is what the task is about, not what it needs"
        return
    # What the instructions rule out, in words rather than a quote ("the intact tower
    # is no good"), however well it fits the purpose.
    if instructed and r.avoid and not r.reads:
        positive = r.qualifier[len(r.keywords):].strip() if r.keywords else r.qualifier
        if positive and similarity(r.avoid, text) > similarity(positive, text) + 0.05:
            v.score = min(v.score, FIT_LOW - 0.01)
            v.ruled_out = f"read {_cut(text)}: what the instructions rule out"
            return
    v.confirmed = v.score >= FIT
    if v.score < FIT_LOW:
        v.ruled_out = "does not fit the purpose"


def _qualified(v: Verdict, r: TaskReading, text: str, kind: float, instructed: bool) -> None:
    """A named kind with what sets the target apart: its words, read on it."""
    exact = any(says(text.lower(), p.lower()) or p.lower() in text.lower()
                for p in r.proper_nouns)
    # the task's own words, less the kind's ("the lieutenant's helmet": every helmet
    # reads "helmet"; only the lieutenant's reads "lieutenant")
    own = _distinguishing(r.keywords or r.qualifier, r.primary)
    hits = _word_hits(own, text)
    sim = _best_part(own, text) if own else 0.0
    # The Oracle's instructions add what the target's evidence says: a long text
    # that any description of the same kind resembles, so it must match closely.
    extra = r.qualifier[len(r.keywords):].strip() if r.keywords and \
        r.qualifier.startswith(r.keywords) else ""
    extra_sim = similarity(extra, text) if extra else 0.0
    if extra_sim >= MATCH + 0.15:
        sim = max(sim, MATCH)
    v.score = max(hits, sim) + (1.0 if exact else 0.0)
    # Reads more like what the instructions rule out than like the target (as
    # they describe it): never a confirmation, however many words it shares.
    avoid = (bool(r.avoid) and similarity(r.avoid, text) > max(sim, extra_sim)) or \
        _negated(own, text) or _opposed(own, text) is not None
    # A name the task gives (a brand, an owner) must be read; nothing else will do.
    # Look-alikes share most words ("SAE SOCKETS" for "metric sockets"): a close
    # reading must also carry most of the task's own words.
    v.confirmed = (exact if r.proper_nouns else
                   (hits >= 1.0 or (sim >= MATCH and hits >= 0.6))) and not avoid
    # Instructions that quote no label for it and describe what it looks like: the
    # look is what to go by ("the soup ladle on the prep table; it has no label"),
    # not the task's own words ("been washed"), which no camera sees.
    if instructed and not r.reads and not r.proper_nouns and not avoid \
            and extra_sim >= MATCH + 0.15 and kind >= KIND_OK:
        v.confirmed = True
    # Instructions that quote the target's label: that label, and nothing else, is it.
    if instructed and r.reads:
        v.confirmed = False
    if not v.confirmed and (avoid or (hits == 0.0 and kind < KIND)):
        v.ruled_out = f"read {_cut(text)}: not what the task asks for"
    elif not v.confirmed and sim < MATCH - 0.15 and not (instructed and r.reads):
        # read, and not what the task describes: a share of its words ("contents")
        # is not enough to keep it
        v.ruled_out = f"read {_cut(text)}: no sign of {own or r.qualifier!r}"


def _cut(text: str, limit: int = 80) -> str:
    """``text`` quoted, cut at a word within ``limit`` characters."""
    if len(text) <= limit:
        return repr(text)
    return repr(text[:limit].rsplit(" ", 1)[0] + " …")


def _a(noun: str) -> str:
    return f"{'an' if noun[:1].lower() in 'aeiou' else 'a'} {noun}"


# ------------------------------------------------------------------ kinds


def _other_kind(label: str, concepts: list[str]) -> str | None:
    """The VLM's name for an object when it names a kind of thing the task cannot mean
    (a "red fire engine" for "fire extinguisher"), else None. Kinds agree when one's
    name ends in the other's ("pedal bin", "bin"), the sentence model finds them alike,
    or WordNet files them under one specific kind (a barrel and a drum are vessels);
    a name WordNet does not know is given the benefit of the doubt."""
    if not label or is_suspicious(label):
        return None
    head = _lexicon_head(label)
    if head is None:
        return None
    for c in concepts:
        ch = _lexicon_head(c)
        if ch is None or _kin(head, ch):
            return None
        words = set(label.lower().split())
        if ch.split()[-1] in words or head.split()[-1] in set(c.lower().split()):
            return None
        if similarity(c, label) >= KIND_ALIKE:
            return None
    return head


def _lexicon_head(phrase: str) -> str | None:
    """The longest ending of ``phrase`` that is a lexicon noun ("red fire engine" ->
    "fire engine"), or None."""
    words = [w for w in re.findall(r"[a-z0-9'-]+", phrase.lower())]
    for k in range(min(3, len(words)), 0, -1):
        cand = " ".join([*words[-k:-1], lexicon.singular(words[-1])]) if words else ""
        if lexicon.index_of(cand) is not None:
            return cand
    return None


@lru_cache(maxsize=4096)
def _kin(a: str, b: str) -> bool:
    """Whether WordNet files the two lexicon nouns under one specific kind (a sense that
    covers at most :data:`KIN` nouns), or one under the other."""
    if a == b:
        return True
    from clue.policy.task_reading import _generality

    lex = lexicon._lexicon()
    ia, ib = lexicon.index_of(a), lexicon.index_of(b)
    if ia is None or ib is None:
        return True
    g = _generality()
    shared = lex.ancestors[ia] & lex.ancestors[ib]
    return any(g.get(s, 0) <= KIN for s in shared)


# ------------------------------------------------------------------ words


_NEGATION = re.compile(r"\b(?:not|no|never|don'?t|do not|must not|unsuitable|unsafe|without)\b"
                       r"|n't\b", re.I)


def _negated(qualifier: str, text: str) -> bool:
    """Whether the text says the qualifier's words *do not* hold: a clause where they
    come after a negation ("WATER — DO NOT USE ON ELECTRICAL FIRES" for "electrical
    fires"). A negation bears on what follows it in its clause: "NOTHING ON THE SEATS"
    negates the seats, "KEYS ON THE DRIVER'S SEAT, NOT IN THE IGNITION" the ignition.
    Sentence embeddings miss this: the two read alike."""
    words = {w[:5] for w in re.findall(r"[a-z0-9]+", qualifier.lower()) if len(w) > 3}
    if not words:
        return False
    for clause in re.split(r"[.;,!?\u2014]|\s-\s", text):
        m = _NEGATION.search(clause)
        if m is not None and words & _stems(clause[m.end():]):
            return True
    return False


def _words(text: str) -> list[str]:
    return [w for w in re.findall(r"[a-z0-9]+", text.lower()) if len(w) > 2]


def _stems(text: str) -> set[str]:
    """The 5-letter stems of every word of ``text``: what a task word is matched on."""
    return {w[:5] for w in re.findall(r"[a-z0-9]+", text.lower())}


def _distinguishing(words: str, kinds: list[str]) -> str:
    """``words`` without those of the kinds sought: what tells the target from others of
    its kind. All of them when nothing else is left."""
    kind = {w[:5] for k in kinds for w in re.findall(r"[a-z0-9]+", k.lower())}
    left = [w for w in re.findall(r"[A-Za-z0-9'-]+", words) if w.lower()[:5] not in kind]
    return " ".join(left) if left else words


@lru_cache(maxsize=1024)
def _stems_of(word: str) -> frozenset[str]:
    """5-letter stems of ``word`` and of its one-word WordNet synonyms ("outside" finds
    "EXTERIOR", "hazardous" finds "DANGER")."""
    alike = {w for w in lexicon.synonyms(word) if re.fullmatch(r"[a-z]{4,}", w)}
    return frozenset(w[:5] for w in {word, *alike})


_NUMBER = r"\d+(?:[.,/:]\d+)?\s*"


def _short_form_read(word: str, low: str) -> bool:
    """Whether lower-case text says ``word`` by a short form WordNet gives it: a symbol
    after a number ("1/2 IN" for "inch", "10 MM" for "millimetre") or a formula or name
    spelt out ("CO2" for "carbon dioxide" and back)."""
    for f in lexicon.short_forms(word):
        if len(f) <= 3 and not any(c.isdigit() for c in f):
            if re.search(rf"{_NUMBER}{re.escape(f)}(?![a-z0-9])", low):
                return True
        elif says(low, f):
            return True
    return False


def _word_hits(words: str, text: str) -> float:
    """Share of the task's own qualifier words found in ``text``, on a 5-letter stem
    ("hazardous" finds "hazard", "content" finds "CONTENTS"), as a synonym, or as a
    short form ("inches" finds "IN" after a number): these are the task's words, so this
    does not depend on how the VLM phrases its reply."""
    want = _words(words)
    if not want:
        return 0.0
    have = _stems(text)
    low = text.lower()
    return sum(bool(_stems_of(w) & have)
               or _short_form_read(lexicon.singular(w), low) for w in want) / len(want)


def _opposed(words: str, text: str) -> str | None:
    """A task word whose opposite ``text`` reads while it reads neither the word nor a
    synonym of it ("INTERIOR" for "outside"), from the word's most frequent sense."""
    have = _stems(text)
    for w in _words(words):
        if _stems_of(w) & have:
            continue
        if any(a[:5] in have for a in lexicon.antonyms(w, senses=1)
               if re.fullmatch(r"[a-z]{4,}", a)):
            return w
    return None


def _best_part(own: str, text: str) -> float:
    """Similarity of the task's words to the whole reading or its closest part (a
    label's text beside the VLM's description of the object, which dilutes it)."""
    # (a name alone, "barrel", is no reading: it would resemble any task about barrels)
    parts = [p for p in re.split(r";|\n", text) if len(p.split()) > 2]
    return max([similarity(own, text), *(similarity(own, p) for p in parts)])
