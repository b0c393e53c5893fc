"""What the map shows that way: the few object words a frontier's neighbourhood matches.

A frontier node says what lies towards it ("that way: desk, office chair") so that a
policy can choose which way to explore by the task. The words are the most common
man-made things of the general lexicon, matched against half-metre cells of the voxels
near the frontier and beyond it (as seen from the robot), each word counting only where
the map's own confidence (kappa, :func:`clue.mapping.query.confidence`) says a query for
it would report it.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from clue.grounding.candidates import GroundingConfig
from clue.mapping.language_map import LanguageMap
from clue.mapping.query import confidence


def words_beyond(lmap: LanguageMap, config: GroundingConfig, robot_xy: NDArray[np.float64],
                 xy: NDArray[np.float64]) -> tuple[str, ...]:
    """The most confident concepts of a general vocabulary among the voxels near the
    frontier at ``xy`` and beyond it (as seen from ``robot_xy``), e.g. ("desk",
    "office chair"): at most four, each matched in two cells at least."""
    vm = lmap.voxels
    if len(vm) == 0:
        return ()
    c = vm.centers()[:, :2].astype(np.float64)
    away = xy - robot_xy
    n = float(np.linalg.norm(away))
    rel = c - xy
    near = np.linalg.norm(rel, axis=1) < 4.0
    if n > 1e-6:
        near &= (rel @ (away / n)) > -1.0
    rows = np.flatnonzero(near & (vm.centers()[:, 2] > 0.15))
    if len(rows) < 5:
        return ()
    if len(rows) > 4000:
        rows = rows[np.linspace(0, len(rows) - 1, 4000).astype(int)]
    # Mean features per half-metre cell: a few hundred vectors, not thousands.
    cell = np.floor(vm.centers(rows)[:, :2] / 0.5).astype(np.int64)
    _, inv = np.unique(cell, axis=0, return_inverse=True)
    inv = inv.ravel()
    f = vm.features[rows].astype(np.float32) * vm.inv_norm[rows][:, None]
    from scipy import sparse

    member = sparse.csr_matrix((np.ones(len(inv), np.float32), (inv, np.arange(len(inv)))),
                               shape=(int(inv.max()) + 1, len(inv)))
    sums = np.asarray(member @ f)  # one sparse product instead of a slow np.add.at
    means = sums / np.maximum(np.linalg.norm(sums, axis=1, keepdims=True), 1e-6)
    qcfg = config.query_for(lmap)
    words, emb = _vocabulary_embeddings(lmap, qcfg.background)
    nw = len(words)
    best = np.argmax(means @ emb[:nw].T, axis=1)
    # The query's own confidence of each cell's best word against the background
    # concepts: a cell of bare floor or wall names no object.
    kappa = np.zeros(len(means), np.float32)
    feats = means.astype(np.float16)
    inv_norm = (1.0 / np.maximum(np.linalg.norm(feats.astype(np.float32), axis=1), 1e-6)
                ).astype(np.float32)
    for w in np.unique(best):
        sel = best == w
        kappa[sel] = confidence(feats[sel], inv_norm[sel], np.vstack([emb[w], emb[nw:]]),
                                qcfg.temperature)
    # As sure as a query would have to be to report it, and seen in two places at
    # least, so that "that way: desk" means a query for "desk" can find one.
    counts: dict[str, int] = {}
    for b in best[kappa > config.min_confidence]:
        counts[words[b]] = counts.get(words[b], 0) + 1
    counts = {w: c for w, c in counts.items() if c >= 2}
    return tuple(w for w, _ in sorted(counts.items(), key=lambda t: -t[1])[:4])


@lru_cache(maxsize=1)
def _vocab_words(n: int = 1500) -> tuple[str, ...]:
    """The ``n`` most common man-made things of the general lexicon: enough to say what
    lies that way ("desk", "chair", "car"), few enough to embed in seconds."""
    from clue import lexicon

    made = [w for w in lexicon.nouns() if lexicon.kind(w) == "artifact"]
    return tuple(sorted(made, key=lambda w: -lexicon.count(w))[:n])


_EMB: dict[str, tuple[tuple[str, ...], NDArray[np.float32]]] = {}


def _vocabulary_embeddings(lmap: LanguageMap, background: tuple[str, ...]
                           ) -> tuple[tuple[str, ...], NDArray[np.float32]]:
    """The general vocabulary (then the background concepts) embedded by the map's
    encoder, once per encoder, background and process."""
    key = repr((lmap.encoder.spec(), background))
    if key not in _EMB:
        words = _vocab_words()
        e = np.asarray(lmap.encoder.encode_text([*words, *background]), np.float32)
        e /= np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-6)
        _EMB[key] = (words, e)
    return _EMB[key]
