"""The simulated encoder: a stand-in for RayFronts/RADSeg features in simulation.

Each pixel gets the sentence embedding of the *appearance* text of the instance under
it, pixel-aligned like RADSeg's segmentation-grade features: a pixel within
``softness`` px of an instance boundary mixes its own instance with the neighbouring
one (by their shares of a small window), and noise is spatially correlated (one
vector per tile of ``noise_tile`` px and instance, redrawn every frame). The map thus
has the real encoder's properties: soft boundaries, false positives among similar
things ("backpack" vs "bag": they are close in the sentence space, nothing here
sharpens or blurs that), and no fine detail (labels and brand names are not in the
appearance at all). ``patch=p`` instead pools to ``p x p`` patches, like a plain ViT,
which blurs anything under ~p px into its background.

It is a simulated *sensor*: it reads ``frame.instance`` and the ground truth's
appearance texts, which nothing on the robot side may do.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import Encoder, FeatureImage, FrameMismatch
from clue.sentences import DIM, embed_sentences
from clue.types import Frame

_BANK = 8192  # pre-drawn noise vectors


class Appearances(Protocol):
    """The one part of :class:`clue.world.truth.GroundTruth` this sensor reads."""

    @property
    def instance_appearance(self) -> list[str]: ...


class SimEncoder(Encoder):
    """Appearance-text features per pixel (or per ``patch`` px patch) plus noise.

    ``noise`` is the expected norm of the noise added to a (unit-scale) feature;
    ``softness`` the radius in px of the window whose instance shares mix a boundary
    pixel, quantised to ``levels`` weights so that a frame has few distinct features;
    ``seed`` draws the noise (a different seed, different noise; the same seed, the
    same features for the same frames). Without ``truth`` it still encodes text,
    which is all a saved map needs to be queried.
    """

    name = "sim"
    dim = DIM

    def __init__(self, truth: Appearances | None = None, patch: int = 1, noise: float = 0.5,
                 seed: int = 0, softness: int = 1, noise_tile: int = 16, levels: int = 4) -> None:
        if patch < 1 or noise_tile < 1 or levels < 1:
            raise ValueError("patch, noise_tile and levels must be >= 1")
        if softness < 0 or noise < 0:
            raise ValueError("softness and noise must be >= 0")
        self.truth = truth
        self.patch, self.noise, self.seed = int(patch), float(noise), int(seed)
        self.softness, self.noise_tile, self.levels = int(softness), int(noise_tile), int(levels)
        bank_seq, frame_seq = np.random.SeedSequence(self.seed).spawn(2)
        self._bank_seq = bank_seq
        self._rng = np.random.default_rng(frame_seq)  # per-frame draws
        self._bank: NDArray[np.float32] | None = None
        self._scratch = np.empty((0, DIM), np.float32)

    def encode_text(self, texts: Sequence[str]) -> NDArray[np.float32]:
        return embed_sentences(list(texts))

    def encode_frame(self, frame: Frame) -> FeatureImage:
        if self.truth is None:
            raise RuntimeError("SimEncoder needs the simulator's ground truth to encode frames; "
                               "construct it as SimEncoder(world.truth)")
        if frame.instance is None:
            raise FrameMismatch("SimEncoder needs frames with instance masks (from the "
                                "simulator)")
        emb = self.encode_text(self.truth.instance_appearance)
        emb = np.vstack([np.zeros((1, DIM), np.float32), emb])  # row 0: no instance
        ids = frame.instance.astype(np.int32) + 1
        if ids.size and (ids.min() < 0 or ids.max() >= len(emb)):
            raise FrameMismatch("frame.instance holds ids the ground truth does not know")
        if self.patch > 1:
            return self._pooled(ids, emb)
        return self._pixel_aligned(ids, emb)

    # ------------------------------------------------------------------ variants
    def _pixel_aligned(self, ids: NDArray[np.int32], emb: NDArray[np.float32]) -> FeatureImage:
        """One table row per (own instance, neighbour, weight level, noise tile) that
        occurs in the frame; every pixel indexes its row."""
        h, w = ids.shape
        n, n_lev = len(emb), self.levels
        a = ids.ravel().astype(np.int64)
        b = a.copy()
        lev = np.full(a.shape, n_lev - 1, np.int64)  # level index: weight (lev+1)/levels
        r = self.softness
        if r > 0:
            size = 2 * r + 1
            pad = np.pad(ids, r, mode="edge")  # outside the image: more of the same
            hi, lo = _window_max_min(pad, r)
            ev, eu = np.nonzero(hi != lo)  # within r px of a boundary
            if len(ev):
                own = ids[ev, eu]
                other = np.where(hi[ev, eu] != own, hi[ev, eu], lo[ev, eu])
                same = np.zeros(len(ev), np.int32)
                for dy in range(size):
                    for dx in range(size):
                        same += pad[ev + dy, eu + dx] == own
                # Own weight quantised to levels; at least one level, so a sliver
                # thinner than the window still carries some of its own feature.
                e_lev = np.clip(np.rint(same * (n_lev / size**2)).astype(np.int64), 1, n_lev) - 1
                flat = ev * w + eu
                mixed = e_lev < n_lev - 1
                b[flat[mixed]] = other[mixed]
                lev[flat] = e_lev
        t = self.noise_tile
        if self.noise > 0:
            gw = -(-w // t)
            n_tiles = -(-h // t) * gw
            tile = ((np.arange(h) // t)[:, None] * gw + (np.arange(w) // t)[None, :]).ravel()
        else:  # no noise: the tile does not change the feature, so it is no part of the id
            n_tiles, tile = 1, np.zeros(a.shape, np.int64)
        key = ((a * n + b) * n_lev + lev) * n_tiles + tile
        key[a == 0] = -1  # no instance under the pixel (sky): no feature
        uniq, index = _unique_runs(key)
        index = index.reshape(h, w)
        if len(uniq) and uniq[0] == -1:
            uniq, index = uniq[1:], index - 1
        tile_u = uniq % n_tiles
        rest = uniq // n_tiles
        wgt = ((rest % n_lev + 1) / n_lev).astype(np.float32)
        rest //= n_lev
        a_u, b_u = rest // n, rest % n
        salt = int(self._rng.integers(0, 1 << 62)) if self.noise > 0 else 0

        def noisy(inst: NDArray[np.int64], tiles: NDArray[np.int64]) -> NDArray[np.float32]:
            """Each instance's feature in each tile: its embedding plus the tile's noise."""
            f = emb[inst]
            if self.noise > 0:
                # Gathered into a kept buffer: a fresh one per frame costs page faults.
                if len(self._scratch) < len(inst):
                    self._scratch = np.empty((len(inst), DIM), np.float32)
                buf = self._scratch[: len(inst)]
                np.take(self._noise_bank(), _bank_rows(salt, tiles, inst), axis=0, out=buf)
                f += buf
            return f

        table = noisy(a_u, tile_u)
        mixed = np.flatnonzero(wgt < 1)  # the few boundary rows
        if len(mixed):
            wm = wgt[mixed, None]
            table[mixed] = wm * table[mixed] + (1 - wm) * noisy(b_u[mixed], tile_u[mixed])
        return FeatureImage(table, index)

    def _pooled(self, ids: NDArray[np.int32], emb: NDArray[np.float32]) -> FeatureImage:
        """The mean appearance over ``patch x patch`` pixel patches, noise per patch."""
        h, w = ids.shape
        p, n = self.patch, len(emb)
        gh, gw = -(-h // p), -(-w // p)
        rows = (np.arange(h) // p)[:, None] * gw + (np.arange(w) // p)[None, :]
        counts = np.bincount((rows * n + ids).ravel(), minlength=gh * gw * n)
        hist = counts.reshape(gh * gw, n).astype(np.float32)
        hist /= np.maximum(hist.sum(axis=1, keepdims=True), 1.0)  # mean over the patch
        table = hist @ emb
        if self.noise > 0:
            table += self._noise_bank()[self._rng.integers(0, _BANK, len(table))]
        return FeatureImage(table, rows.astype(np.int32))

    def _noise_bank(self) -> NDArray[np.float32]:
        """Noise vectors drawn once and sampled per feature: drawing 384 normals for
        every feature of every frame would cost more than the rest of the encoder."""
        if self._bank is None:
            scale = np.float32(self.noise / np.sqrt(DIM))
            rng = np.random.default_rng(self._bank_seq)
            bank = rng.standard_normal((_BANK + 1, DIM), dtype=np.float32) * scale
            bank[_BANK] = 0  # the empty instance (sky) carries no noise either
            self._bank = bank
        return self._bank

    def spec(self) -> dict[str, Any]:
        # ``name`` rebuilds the text side (all a query needs); the rest records how
        # the map's features were made.
        return {"name": self.name, "patch": self.patch, "noise": self.noise, "seed": self.seed,
                "softness": self.softness, "noise_tile": self.noise_tile, "levels": self.levels}


def _bank_rows(salt: int, tile: NDArray[np.int64], inst: NDArray[np.int64]) -> NDArray[np.int64]:
    """A pseudo-random bank row per (frame salt, tile, instance): the same pair gets
    the same noise within a frame (pure and boundary rows agree), a new one next frame."""
    with np.errstate(over="ignore"):
        x = (tile.astype(np.uint64) * np.uint64(0x9E3779B97F4A7C15)
             ^ inst.astype(np.uint64) * np.uint64(0xC2B2AE3D27D4EB4F)) + np.uint64(salt)
        x ^= x >> np.uint64(31)
        x *= np.uint64(0xBF58476D1CE4E5B9)
        x ^= x >> np.uint64(29)
    rows = (x % np.uint64(_BANK)).astype(np.int64)
    rows[inst == 0] = _BANK  # the bank's zero row
    return rows


def _window_max_min(pad: NDArray[np.int32], r: int
                    ) -> tuple[NDArray[np.int32], NDArray[np.int32]]:
    """Max and min over the (2r+1)^2 window of each pixel of an image padded by ``r``
    on each side: ``ndimage.maximum_filter``/``minimum_filter`` of the unpadded image
    in mode "nearest", but as maxima of shifted slices, one axis after the other, which
    for so small a window is several times faster."""
    h, w = pad.shape[0] - 2 * r, pad.shape[1] - 2 * r
    out = []
    for op in (np.maximum, np.minimum):
        cols = pad[:, : w].copy()
        for k in range(1, 2 * r + 1):
            op(cols, pad[:, k:k + w], out=cols)
        img = cols[: h].copy()
        for k in range(1, 2 * r + 1):
            op(img, cols[k:k + h], out=img)
        out.append(img)
    return out[0], out[1]


def _unique_runs(key: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int32]]:
    """``np.unique(key, return_inverse=True)`` for raster-ordered keys, which come in
    runs (an instance spans many pixels of a row within one tile): sorting one key per
    run instead of one per pixel makes it several times faster."""
    if len(key) == 0:
        return key, np.zeros(0, np.int32)
    change = np.empty(len(key), bool)
    change[0] = True
    np.not_equal(key[1:], key[:-1], out=change[1:])
    starts = np.flatnonzero(change)
    uniq, run_inv = np.unique(key[starts], return_inverse=True)
    lengths = np.diff(np.append(starts, len(key)))
    return uniq, np.repeat(run_inv.astype(np.int32), lengths)
