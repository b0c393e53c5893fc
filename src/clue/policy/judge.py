"""Judgement over evidence: does what was read on a node satisfy the task?

The offline policies (CLUE's rule policy and the Oracle, which is the same policy given
step-by-step instructions) decide with :func:`judge`, from the task's reading
(:mod:`clue.policy.task_reading`) and the text the VLM read on a node, by the task's own
words (on 5-letter stems and WordNet synonyms, so that "hazardous" finds "HAZARD" and
"outside" finds "EXTERIOR"), by the sentence model's similarity, and by what a reading
negates or opposes ("DO NOT USE ON ELECTRICAL FIRES", "INTERIOR"): never by the exact
wording of the runner or the simulated VLM.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from clue import lexicon
from clue.policy.task_reading import TaskReading, reads_as, similarity

MATCH = 0.45  # sentence similarity of the qualifier and what was read: a confirmation
FIT = 0.45  # functional tasks: a description this close to the purpose settles it
FIT_LOW = 0.2  # ... and below this an inspected object is no answer at all
KIND = 0.3  # an inspected object this unlike every target concept is something else
KIND_OK = 0.45  # no qualifier: an object this like the target concept is the target


@dataclass
class Verdict:
    """What the evidence on a node says of it (recomputed when the evidence changes)."""

    evidence: str  # the non-suspicious text it was judged on
    score: float = 0.0  # how well it fits the task (qualifier / purpose / kind)
    confirmed: bool = False
    ruled_out: str = ""  # why it is not what the task asks for, if the reading says so


def judge(r: TaskReading, task: str, text: str, label: str, *, instructed: bool) -> Verdict:
    """The verdict on a node whose evidence reads ``text`` (``label``: the VLM's word for
    it), for the task ``task`` read as ``r``; ``instructed``: the Oracle's step-by-step
    instructions were read into ``r``."""
    v = Verdict(text)
    concepts = list(dict.fromkeys(r.primary + r.secondary)) or [label or "object"]
    kind = max(similarity(c, text) for c in concepts)
    # The Oracle's instructions quote the target's label: reading all of it settles
    # it, reading what they quote of a ruled-out one rules it out.
    if any(reads_as(q, text) for q in r.reads):
        v.score, v.confirmed = 2.0, True
    elif any(reads_as(q, text) for q in r.reads_not):
        v.ruled_out = f"read {text[:80]!r}: what the instructions rule out"
    elif r.functional:
        # Fitting the purpose, or plainly being one of the kinds the task reading chose
        # first for that purpose (a pair of scissors, when scissors would cut it); the
        # secondary kinds are guesses further off, not evidence of fit.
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
        else:
            v.confirmed = v.score >= FIT
            if v.score < FIT_LOW:
                v.ruled_out = "does not fit the purpose"
    elif r.qualifier or r.proper_nouns:
        exact = any(p.lower() in text.lower() for p in r.proper_nouns)
        own = r.keywords or r.qualifier  # the task's own words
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
        if not v.confirmed and (avoid or (hits == 0.0 and kind < KIND)):
            v.ruled_out = f"read {text[:80]!r}: not what the task asks for"
        elif not v.confirmed and sim < MATCH - 0.15:
            # read, and not what the task describes: a share of its words ("contents")
            # is not enough to keep it
            v.ruled_out = f"read {text[:80]!r}: no sign of {r.qualifier!r}"
    else:
        v.score = kind
        v.confirmed = kind >= KIND_OK
        if kind < KIND:
            v.ruled_out = "it is something else"
    return v


_NEGATION = re.compile(r"\b(not|no|never|don't|do not|must not|unsuitable|unsafe)\b", re.I)


def _negated(qualifier: str, text: str) -> bool:
    """Whether the text says the qualifier's words *do not* hold: a clause that has them
    and a negation ("WATER — DO NOT USE ON ELECTRICAL FIRES" for "electrical fires").
    Sentence embeddings miss this: the two read alike."""
    words = {w[:5] for w in re.findall(r"[a-z0-9]+", qualifier.lower()) if len(w) > 3}
    if not words:
        return False
    for clause in re.split(r"[.;!?\u2014]|\s-\s", text):
        if words & _stems(clause) and _NEGATION.search(clause):
            return True
    return False


def _words(text: str) -> list[str]:
    return [w for w in re.findall(r"[a-z0-9]+", text.lower()) if len(w) > 2]


def _stems(text: str) -> set[str]:
    """The 5-letter stems of every word of ``text``: what a task word is matched on."""
    return {w[:5] for w in re.findall(r"[a-z0-9]+", text.lower())}


@lru_cache(maxsize=1024)
def _stems_of(word: str) -> frozenset[str]:
    """5-letter stems of ``word`` and of its one-word WordNet synonyms ("outside" finds
    "EXTERIOR", "hazardous" finds "DANGER")."""
    alike = {w for w in lexicon.synonyms(word) if re.fullmatch(r"[a-z]{4,}", w)}
    return frozenset(w[:5] for w in {word, *alike})


def _word_hits(words: str, text: str) -> float:
    """Share of the task's own qualifier words found in ``text``, on a 5-letter stem
    ("hazardous" finds "hazard", "content" finds "CONTENTS") or as a synonym: these are
    the task's words, so this does not depend on how the VLM phrases its reply."""
    want = _words(words)
    if not want:
        return 0.0
    have = _stems(text)
    return sum(bool(_stems_of(w) & have) for w in want) / len(want)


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
    parts = [p for p in re.split(r";|\n", text) if len(p.strip()) > 3]
    return max([similarity(own, text), *(similarity(own, p) for p in parts)])
