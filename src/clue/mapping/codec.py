"""Short codes for voxel features: a local PCA per *segment* of voxels, int8 coefficients.

Voxels are compressed in segments of :data:`SEGMENT` (those the camera left behind
together, in the order they were first seen, so a segment covers a few objects and their
surroundings). Each segment gets its own mean ``mu`` and ``k`` principal directions ``V``
(float16, ``(k, d)``), and each of its voxels' unit features ``u`` becomes ``k`` signed
bytes: ``c = round(V (u - mu) / s)``, ``s`` the per-direction step that spans the
segment's largest coefficient in 127 steps. The decoded feature is ``mu + V^T (c * s)``.

The directions are those of the voxels' scatter plus, weighted as much, the scatter of
:data:`SAMPLE` of them picked farthest-point first (:func:`_farthest`): a sample
balanced over the segment's distinct features rather than over its voxels. Floor and
walls are most of a segment's voxels, so the leading directions of the plain scatter
left out what a small object adds: the campus's mug, 7 voxels of 8192, scored 0.45
for "mug" from its codes where its feature scores 0.64, and was lost; with the sample
it scores 0.61. Over the campus map's segments the worst voxel's decoded feature keeps a
cosine of 0.88 with its feature, not 0.61, and the mean is unchanged (0.985; int8
rounding is a tenth of what the directions leave out).

Why this and not product quantisation: the map's features are mixtures of a few objects'
features, so they lie near a low-dimensional subspace *locally*, while over a whole field
they span hundreds of directions. On the lab map a per-segment PCA with 32 int8
coefficients gave every ``clue bench grounding`` figure of the exact map, where 32-byte
PQ codes (faiss, trained on the whole map) lost 6 points of recall, a single PCA of the
whole map 10 (it needs 48 directions) and PQ's codebook is slow to train and to encode
with (k-means per sub-space); see the README's figures.

A query never decodes: for a unit query ``q`` each segment gives ``alpha = q . mu`` and
``w = s * (V q)``, so a voxel's cosine is ``q . û = alpha + c . w`` (``k`` multiply-adds
a voxel; :func:`clue.mapping.kernels.segment_cosines`). It is not divided by ``|û|``:
the coded feature was a unit vector, and what the code leaves out is as likely to add to
a concept's cosine as to take from it, while the division raised every cosine of the
voxel (by 0.006 on average where one could win) against background concepts scored
exactly. ``|û|² = |mu|² + 2 c . (s * V mu) + |c * s|²`` (:meth:`SegmentCodes.norm_terms`;
the rows of ``V`` are orthonormal up to float16 rounding) gives a decoded feature's
direction where a mean feature is wanted.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

T = TypeVar("T", bound=np.generic)

SEGMENT = 8192  # voxels a segment: its codebook costs ~3 bytes a voxel (k = 32, d = 384)


# Voxels a segment's farthest-point sample takes: a few per distinct feature of a
# segment's objects and their boundaries (512, weighted three times, did no better on
# the campus and the fire station).
SAMPLE = 256
_PROJECT = 64  # dimensions the sample's distances are measured in (a fixed random projection)


class CodecError(ValueError):
    """Codes that cannot be made or read (a bad size, inconsistent codebooks)."""


@dataclass
class SegmentCodes:
    """The codebooks of a map's segments: ``means`` (S, d) float32, ``bases``
    (S, k, d) float16 with orthonormal rows, ``scales`` (S, k) float32. Grows by
    :meth:`add` (capacity doubles, so adding S segments copies O(S) of them)."""

    dim: int
    k: int
    _means: NDArray[np.float32] = field(init=False, repr=False)
    _bases: NDArray[np.float16] = field(init=False, repr=False)
    _scales: NDArray[np.float32] = field(init=False, repr=False)
    _count: int = field(init=False, default=0)
    _terms: tuple[NDArray[np.float32], ...] | None = field(init=False, default=None,
                                                          repr=False)

    def __post_init__(self) -> None:
        if not 0 < self.k <= self.dim:
            raise CodecError(f"map.code_bytes {self.k} must lie in 1..{self.dim} (the "
                             "feature dimension)")
        self._means = np.zeros((0, self.dim), np.float32)
        self._bases = np.zeros((0, self.k, self.dim), np.float16)
        self._scales = np.zeros((0, self.k), np.float32)

    @property
    def count(self) -> int:
        return self._count

    @property
    def means(self) -> NDArray[np.float32]:
        return self._means[: self._count]

    @property
    def bases(self) -> NDArray[np.float16]:
        return self._bases[: self._count]

    @property
    def scales(self) -> NDArray[np.float32]:
        return self._scales[: self._count]

    @property
    def nbytes(self) -> int:
        return self.means.nbytes + self.bases.nbytes + self.scales.nbytes

    def add(self, units: NDArray[np.floating]) -> tuple[int, NDArray[np.int8]]:
        """A new segment for unit features ``units`` (n, d): its id and their codes."""
        x = np.asarray(units, np.float32)
        if x.ndim != 2 or x.shape[1] != self.dim or len(x) == 0:
            raise CodecError(f"a segment needs (n, {self.dim}) features, got {x.shape}")
        from scipy.linalg import eigh
        from threadpoolctl import threadpool_limits

        mu = x.mean(axis=0)
        centred = x - mu
        k = min(self.k, len(x) - 1)  # fewer voxels than k: zero rows
        top = np.zeros((0, self.dim))
        # The leading eigenvectors of the (d, d) scatter of every voxel (a tenth of an
        # SVD; a scatter of a sample of half the rows lost the garage's tape measure),
        # plus that of a farthest-point sample, each scaled to a mean over its rows: the
        # sample spans the rare features (see the module's docstring).
        # One BLAS thread: these are small, and a second thread spinning at every
        # barrier costs tens of times the work when the other core is busy.
        with threadpool_limits(1):
            if k > 0:
                scatter = (centred.T @ centred).astype(np.float64) / len(x)
                if len(x) > SAMPLE:
                    rare = centred[_farthest(x, SAMPLE)]
                    scatter += (rare.T @ rare).astype(np.float64) / SAMPLE
                _, vec = eigh(scatter, subset_by_index=[self.dim - k, self.dim - 1])
                top = vec[:, ::-1].T
        basis = np.zeros((self.k, self.dim), np.float16)
        basis[: len(top)] = top
        coef = centred @ basis.astype(np.float32).T  # with the stored (rounded) basis
        scale = np.abs(coef).max(axis=0) / 127.0
        scale = np.where(scale > 0, scale, 1.0).astype(np.float32)
        codes = np.clip(np.rint(coef / scale), -127, 127).astype(np.int8)
        sid = self._count
        if sid == len(self._means):
            cap = max(16, 2 * sid)
            self._means = _grown(self._means, cap)
            self._bases = _grown(self._bases, cap)
            self._scales = _grown(self._scales, cap)
        self._means[sid], self._bases[sid], self._scales[sid] = mu, basis, scale
        self._count += 1
        self._terms = None
        return sid, codes

    def decode(self, seg: NDArray[np.integer], codes: NDArray[np.int8]) -> NDArray[np.float32]:
        """The features (n, d) that segment ids ``seg`` and ``codes`` (n, k) stand for."""
        from clue.mapping.kernels import segment_decode

        return segment_decode(codes, np.asarray(seg, np.intp), self.means, self.bases,
                              self.scales)

    def mean_decoded(self, seg: NDArray[np.integer], codes: NDArray[np.int8],
                     weight: NDArray[np.floating]) -> NDArray[np.float32]:
        """``sum_i weight[i] * decode(seg[i], codes[i])`` (d,), summed per segment over
        the codes (``k`` values a voxel) instead of over decoded features."""
        seg = np.asarray(seg, np.intp)
        if len(seg) == 0:
            return np.zeros(self.dim, np.float32)
        order = np.argsort(seg, kind="stable")
        ss = seg[order]
        cuts = np.flatnonzero(np.r_[True, ss[1:] != ss[:-1]])
        w = np.asarray(weight, np.float64)[order]
        a = np.add.reduceat(w, cuts)  # per segment: sum of weights, weighted codes
        b = np.add.reduceat(codes[order].astype(np.float64) * w[:, None], cuts, axis=0)
        g = ss[cuts]
        out = a @ self._means[g] + np.einsum("sk,skd->d", b * self._scales[g],
                                             self._bases[g].astype(np.float32))
        return out.astype(np.float32)

    def tables(self, q: NDArray[np.floating]) -> tuple[NDArray[np.float32],
                                                        NDArray[np.float32]]:
        """For unit query rows ``q`` (K, d): ``alpha`` (S, K) = ``q . mu`` and ``w``
        (S, K, k) = ``s * (V q)``, so a code ``c`` of segment ``g`` scores
        ``alpha[g] + w[g] @ c``."""
        qq = np.atleast_2d(np.asarray(q, np.float32))
        alpha = np.ascontiguousarray(self.means @ qq.T, np.float32)
        w = np.empty((self._count, len(qq), self.k), np.float32)
        for a in range(0, self._count, 64):  # float16 bases converted 64 segments at a time
            b = min(a + 64, self._count)
            w[a:b] = np.einsum("skd,qd->sqk", self._bases[a:b].astype(np.float32), qq)
        w *= self.scales[:, None, :]
        return alpha, w

    def norm_terms(self) -> tuple[NDArray[np.float32], ...]:
        """``(|mu|², 2 s * (V mu), s²)`` per segment: ``|û|² = mu2 + beta . c + s2 . c²``
        (kept until the codebooks change)."""
        if self._terms is None or len(self._terms[0]) != self._count:
            mu2 = np.square(self.means).sum(axis=1).astype(np.float32)
            beta = np.empty((self._count, self.k), np.float32)
            for a in range(0, self._count, 64):
                b = min(a + 64, self._count)
                beta[a:b] = np.einsum("skd,sd->sk", self._bases[a:b].astype(np.float32),
                                      self._means[a:b])
            self._terms = (mu2, np.ascontiguousarray(2 * self.scales * beta, np.float32),
                           np.ascontiguousarray(np.square(self.scales), np.float32))
        return self._terms

    def keep(self, used: NDArray[np.bool_]) -> NDArray[np.intp]:
        """Drop the segments not ``used``; the new id of each old one (-1: dropped)."""
        new = np.full(self._count, -1, np.intp)
        kept = np.flatnonzero(used[: self._count])
        new[kept] = np.arange(len(kept))
        self._means, self._bases = self._means[kept], self._bases[kept]
        self._scales, self._count = self._scales[kept], len(kept)
        self._terms = None
        return new

    @classmethod
    def from_arrays(cls, means: NDArray[np.floating], bases: NDArray[np.floating],
                    scales: NDArray[np.floating]) -> SegmentCodes:
        """Codebooks as a file holds them (validated)."""
        if means.ndim != 2 or bases.ndim != 3 or scales.ndim != 2 \
                or bases.shape[0] != len(means) or scales.shape[0] != len(means) \
                or bases.shape[2] != means.shape[1] or scales.shape[1] != bases.shape[1]:
            raise CodecError(f"codebook shapes do not fit: means {means.shape}, bases "
                             f"{bases.shape}, scales {scales.shape}")
        if not (np.isfinite(means).all() and np.isfinite(bases).all()
                and np.isfinite(scales).all()) or (scales.size and scales.min() <= 0):
            raise CodecError("codebooks hold NaN/inf or non-positive steps")
        out = cls(int(means.shape[1]), int(bases.shape[1]))
        out._means = np.ascontiguousarray(means, np.float32)
        out._bases = np.ascontiguousarray(bases, np.float16)
        out._scales = np.ascontiguousarray(scales, np.float32)
        out._count = len(means)
        return out


def _farthest(x: NDArray[np.float32], m: int) -> NDArray[np.intp]:
    """``m`` of the rows of ``x`` (n > m), each the farthest from those picked before it,
    the first the farthest from the origin; distances in a fixed random projection to
    :data:`_PROJECT` dimensions (they keep their order where it matters, between
    features far apart, at a sixth of the work of 384 dimensions)."""
    p = x @ _projection(x.shape[1])
    sq = np.einsum("ij,ij->i", p, p)
    picked = np.empty(m, np.intp)
    picked[0] = int(np.argmax(sq))
    dist = sq + sq[picked[0]] - 2 * (p @ p[picked[0]])
    for i in range(1, m):
        picked[i] = j = int(np.argmax(dist))
        np.minimum(dist, sq + sq[j] - 2 * (p @ p[j]), out=dist)
    return picked


_PROJECTIONS: dict[int, NDArray[np.float32]] = {}


def _projection(d: int) -> NDArray[np.float32]:
    """The fixed (seeded) projection of ``d``-d features for :func:`_farthest`: the same
    features always get the same sample, so a map is coded the same in every run."""
    if d not in _PROJECTIONS:
        rng = np.random.default_rng(0)
        _PROJECTIONS[d] = (rng.standard_normal((d, _PROJECT))
                           / np.sqrt(_PROJECT)).astype(np.float32)
    return _PROJECTIONS[d]


def _grown(a: NDArray[T], cap: int) -> NDArray[T]:
    out = np.zeros((cap, *a.shape[1:]), a.dtype)
    out[: len(a)] = a
    return out
