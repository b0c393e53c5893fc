"""What the map shows somewhere, in words: towards a frontier ("that way: desk, office
chair"), or in a place ("holds: shelf, barrel; ground: gravel").

The words are the most common things of the general lexicon, matched against half-metre
cells of the voxels there (things above the floor, man-made or not; the ground's kinds,
such as a track, grass or water, at floor level), each word counting only where the map's own
confidence (kappa, :func:`clue.mapping.query.confidence`) says a query for it would
report it, and in two cells at least.
"""

from __future__ import annotations

import hashlib
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from clue.cache import cache_dir, load_array, save_array
from clue.grounding.candidates import GroundingConfig
from clue.grounding.places import sum_by
from clue.mapping.language_map import LanguageMap
from clue.mapping.query import confidence

GROUND_Z = 0.15  # voxels below this are the ground's; above, things on it


def words_beyond(lmap: LanguageMap, config: GroundingConfig, robot_xy: NDArray[np.float64],
                 xy: NDArray[np.float64]) -> tuple[str, ...]:
    """The most confident concepts near the frontier at ``xy`` and beyond it (as seen
    from ``robot_xy``), e.g. ("desk", "office chair", "gravel track"): at most four, things
    first, then the ground's kinds."""
    vm = lmap.voxels
    if len(vm) == 0:
        return ()
    c = vm.centers()
    away = xy - robot_xy
    n = float(np.linalg.norm(away))
    rel = c[:, :2].astype(np.float64) - xy
    near = np.linalg.norm(rel, axis=1) < 4.0
    if n > 1e-6:
        near &= (rel @ (away / n)) > -1.0
    things = words_of(lmap, config, np.flatnonzero(near & (c[:, 2] > GROUND_Z)), "things")
    ground = words_of(lmap, config, np.flatnonzero(near & (c[:, 2] <= GROUND_Z)), "ground")
    return (*things, *(g for g in ground if g not in things))[:4]


def words_of(lmap: LanguageMap, config: GroundingConfig, rows: NDArray[np.intp],
             vocabulary: str = "things", top: int = 4) -> tuple[str, ...]:
    """The ``top`` words of ``vocabulary`` ("things": what stands on the ground;
    "ground": what the ground is) that the voxels ``rows`` show most, by the number of
    half-metre cells a query for the word would report."""
    vm = lmap.voxels
    if len(rows) < 5:
        return ()
    if len(rows) > 4000:
        rows = rows[np.linspace(0, len(rows) - 1, 4000).astype(int)]
    # Mean features per half-metre cell: a few hundred vectors, not thousands.
    cell = np.floor(vm.centers(rows)[:, :2] / 0.5).astype(np.int64)
    _, inv = np.unique(cell, axis=0, return_inverse=True)
    inv = inv.ravel()
    f = vm.features[rows].astype(np.float32) * vm.inv_norm[rows][:, None]
    sums = sum_by(inv, f, int(inv.max()) + 1, np.float32)
    means = sums / np.maximum(np.linalg.norm(sums, axis=1, keepdims=True), 1e-6)
    qcfg = config.query_for(lmap)
    words, emb = _vocabulary_embeddings(lmap, qcfg.background, vocabulary)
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
    return tuple(w for w, _ in sorted(counts.items(), key=lambda t: -t[1])[:top])


@lru_cache(maxsize=2)
def _vocab_words(vocabulary: str) -> tuple[str, ...]:
    """The most common words of the general lexicon of one kind: 300 of what the ground
    may be (substances, landforms and waters, plants: gravel, a track, grass), or for
    what stands above it 1500 man-made things (enough to say what lies that way, few
    enough to embed in seconds) and those 300: a pond's water, a tree or a river bank
    stands above the floor too, and with man-made words only it is named by the nearest
    of those ("watercolor", "aquarium")."""
    from clue import lexicon

    def common(kinds: tuple[str, ...], n: int) -> list[str]:
        made = [w for w in lexicon.nouns() if lexicon.kind(w) in kinds]
        return sorted(made, key=lambda w: -lexicon.count(w))[:n]

    ground = common(("substance", "object", "plant"), 300)
    if vocabulary == "things":
        return tuple(dict.fromkeys([*common(("artifact",), 1500), *ground]))
    return tuple(ground)


_EMB: dict[str, tuple[tuple[str, ...], NDArray[np.float32]]] = {}


def _vocabulary_embeddings(lmap: LanguageMap, background: tuple[str, ...], vocabulary: str
                           ) -> tuple[tuple[str, ...], NDArray[np.float32]]:
    """A vocabulary (then the background concepts) embedded by the map's encoder, once
    per encoder, background, vocabulary and process."""
    key = repr((lmap.encoder.spec(), background, vocabulary))
    if key not in _EMB:
        words = _vocab_words(vocabulary)
        texts = [*words, *background]
        # Some two thousand words: half a minute with the sentence model on two cores,
        # so kept in the user's cache, keyed by the encoder and the very words.
        digest = hashlib.sha1("\n".join([key, *texts]).encode()).hexdigest()[:12]
        path = cache_dir() / f"beyond-{digest}.npy"
        e = load_array(path, (len(texts), lmap.encoder.dim))
        if e is None:
            # rounded as the cache keeps it, so a first run and the next agree exactly
            e = np.asarray(lmap.encoder.encode_text(texts), np.float16).astype(np.float32)
            save_array(path, e)
        e /= np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-6)
        _EMB[key] = (words, e)
    return _EMB[key]
