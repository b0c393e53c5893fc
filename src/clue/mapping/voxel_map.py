"""The language-embedded voxel map: sparse voxels with fused feature vectors.

Storage is a few dense arrays, not objects per voxel (RayFronts' lesson): integer voxel
coordinates, float16 features, float32 hit counts (the weights of the running mean)
and the features' cached inverse norms, so a query is a single matmul with no
per-voxel normalisation. A sorted array of packed coordinate keys is the hash from
voxel to row. Fusion is vectorised: a frame's features arrive as a small table plus a
per-pixel row index (:class:`~clue.mapping.encoders.base.FeatureImage`); round points to
voxels, one ``unique`` over (voxel, feature row) pairs gives every voxel's (row, pixel
count) list; a compiled pass per voxel sums those rows of the table and updates the
stored mean hit-weighted (:func:`~clue.mapping.kernels.fuse_rows`).

A map can also keep, for a few fixed *probe* vectors (a query's background concepts:
"object", "wall", ...), every voxel's product with each, updated as voxels are fused
(:meth:`VoxelMap.set_probes`). A query then computes one product per voxel instead of
one per concept: the query streams the features from memory, and that is its cost.

A field-scale map is *compressed* (:meth:`VoxelMap.start_compression`): each voxel's
feature becomes ``k`` int8 coefficients of its segment's local PCA
(:mod:`clue.mapping.codec`, ``k`` bytes instead of ``2 * dim``) once it lies out of
the camera's range (:meth:`VoxelMap.freeze_beyond`, a segment's worth at a time); the
voxels in view stay exact in a pool of float16 rows (each row's ``slot`` in it), so
fusion's running means are exact while a voxel can still be seen, and the pool stays
the size of what is in range. A voxel seen again is decoded back into the pool. Its
cosines with the probes are kept as float16 from its exact feature, so only the
concept's cosine is approximate in a query. A compressed map
read from a file keeps its voxels in key order, so their sorted keys are the index and
the coordinates at once (8 bytes a voxel instead of 24); voxels fused after loading are
indexed as a fresh map's are (:meth:`VoxelMap.from_compressed`).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import FeatureImage
from clue.types import Frame

if TYPE_CHECKING:
    from clue.mapping.codec import SegmentCodes

# torch and the compiled kernels (numba) are imported where used: a command that never
# fuses or queries a map (`clue --help`) does not wait seconds to load them.
if TYPE_CHECKING:
    import torch

_BITS = 21  # per axis: +-2^20 voxels (+-104 km at 0.1 m)
_OFFSET = 1 << (_BITS - 1)
_MASK = (1 << _BITS) - 1
_ROWS = 256  # rows per block of the running mean: its float32 temporaries stay in L2


def pack_keys(ijk: NDArray[np.int64]) -> NDArray[np.int64]:
    """One int64 per voxel index triple (the hash key)."""
    u = ijk.astype(np.int64) + _OFFSET
    if u.size and (u.min() < 0 or u.max() > _MASK):
        raise ValueError("voxel index out of the map's range (+-2^20 voxels per axis)")
    return (u[:, 0] << (2 * _BITS)) | (u[:, 1] << _BITS) | u[:, 2]


@dataclass(frozen=True)
class _Pixels:
    """A frame's pixels per touched voxel, in CSR form: voxel ``u`` holds ``counts[k]``
    pixels of feature ``table[cols[k]]`` for ``k`` in ``indptr[u]..indptr[u+1]``."""

    indptr: NDArray[np.intp]
    cols: NDArray[np.intp]
    counts: NDArray[np.float32]
    table: NDArray[np.float32]


@dataclass(frozen=True)
class CodeView:
    """What a query of a compressed map reads (:meth:`VoxelMap.code_view`): per voxel
    its ``codes`` (n, k) and ``segments`` (n,), its ``slots`` in ``exact`` (empty: no
    voxel is exact), ``inv_norm`` and ``probe_cosines`` (k, n)."""

    codec: SegmentCodes
    codes: NDArray[np.int8]
    segments: NDArray[np.uint16]
    slots: NDArray[np.int32]
    exact: NDArray[np.float16]
    inv_norm: NDArray[np.float32]
    probe_cosines: NDArray[np.float16]


@dataclass(frozen=True)
class FusionStats:
    points: int
    voxels_touched: int
    voxels_new: int


class VoxelMap:
    """Sparse voxels of ``voxel_size`` metres with ``dim``-d features.

    ``stride`` subsamples pixels when fusing (every ``stride``-th row and column);
    depths beyond ``max_depth`` are ignored, as real depth is unreliable there.
    """

    def __init__(self, dim: int, voxel_size: float = 0.1, stride: int = 1,
                 max_depth: float = 10.0) -> None:
        if dim < 1 or voxel_size <= 0 or stride < 1 or max_depth <= 0:
            raise ValueError("dim, voxel_size, stride and max_depth must be positive")
        self.dim, self.voxel_size, self.stride, self.max_depth = dim, voxel_size, stride, max_depth
        self._n = 0
        self._coords = np.zeros((0, 3), np.int32)
        self._feats = np.zeros((0, dim), np.float16)
        self._hits = np.zeros(0, np.float32)
        self._inv_norm = np.zeros(0, np.float32)
        self._skeys = np.zeros(0, np.int64)  # sorted packed keys ...
        self._srows = np.zeros(0, np.int32)  # ... and the row each one lives in
        self._probes = np.zeros((0, dim), np.float32)  # unit probe vectors (k, dim) ...
        self._probes_pad = self._probes  # ... padded with zero rows for the kernel
        # ... and each voxel's products, probe-major (k, cap): a query reads each probe's
        # products as one contiguous run.
        self._pdots = np.zeros((0, 0), np.float32)
        # Compressed (codec set): _feats holds the exact voxels' features by slot, each
        # row its slot (-1: the row is a code; None: no row is exact, a loaded map), and
        # the probes' cosines (not products) as float16 by row.
        self.codec: SegmentCodes | None = None
        self._codes = np.zeros((0, 0), np.int8)  # (cap, k) coefficients ...
        self._seg = np.zeros(0, np.uint16)  # ... of each row's segment
        self._slot: NDArray[np.int32] | None = None
        self._slot_row = np.zeros(0, np.int32)  # each slot's row, -1 free
        self._free = np.zeros(0, np.int32)  # free slots (a stack of _nfree)
        self._nfree = 0
        self._pcos = np.zeros((0, 0), np.float16)
        # The first _nb rows of a compressed map read from a file are in key order:
        # _bkeys is their index and their coordinates. _coords, _skeys and _srows hold
        # the rows after them (_coords[row - _nb]); a map built here has _nb = 0.
        self._nb = 0
        self._bkeys = np.zeros(0, np.int64)

    # ------------------------------------------------------------------ views
    def __len__(self) -> int:
        return self._n

    @property
    def coords(self) -> NDArray[np.int32]:
        """(n, 3) integer voxel indices."""
        if self._nb == 0:
            return self._coords[: self._n]
        return np.concatenate([_unpack(self._bkeys), self._coords[: self._n - self._nb]])

    @property
    def features(self) -> NDArray[np.float16] | DecodedFeatures:
        """(n, dim) fused features (weighted running means), float16; a compressed map
        decodes the rows it is indexed with (:class:`DecodedFeatures`)."""
        if self.codec is not None:
            return DecodedFeatures(self)
        return self._feats[: self._n]

    def feature_rows(self, rows: NDArray[np.intp]) -> NDArray[np.float32]:
        """The features of ``rows`` as float32 (decoded where they are codes)."""
        rows = np.asarray(rows, np.intp)
        if self.codec is None:
            return self._feats[rows].astype(np.float32)
        slot = self._slot[rows] if self._slot is not None else None
        hot = None if slot is None else slot >= 0
        if hot is not None and hot.all():
            return self._feats[slot].astype(np.float32)
        cold = rows if hot is None else rows[~hot]
        dec = self.codec.decode(self._seg[cold], self._codes[cold])
        # The code stands for the direction; the norm is the exact one (1 / inv_norm).
        scale = self._inv_norm[cold] * np.linalg.norm(dec, axis=1)
        # In place: a field's feature split reads 16,384 rows at a time, and each copy of
        # them is 25 MB of fresh memory
        np.divide(dec, np.where(scale > 0, scale, np.inf)[:, None], out=dec)
        if slot is None or hot is None or not hot.any():
            return dec
        out = np.empty((len(rows), self.dim), np.float32)
        out[hot] = self._feats[slot[hot]]
        out[~hot] = dec
        return out

    def mean_feature(self, rows: NDArray[np.intp]) -> NDArray[np.float32]:
        """The mean of ``rows``' features (d,), as ``feature_rows(rows).mean(axis=0)``;
        a compressed map sums its codes per segment instead of decoding them."""
        rows = np.asarray(rows, np.intp)
        if self.codec is None or len(rows) == 0:
            return self.feature_rows(rows).mean(axis=0)
        slot = self._slot[rows] if self._slot is not None else np.full(len(rows), -1)
        hot, cold = rows[slot >= 0], rows[slot < 0]
        total = self._feats[slot[slot >= 0]].astype(np.float32).sum(axis=0)
        if len(cold):
            seg, codes = self._seg[cold].astype(np.intp), self._codes[cold]
            mu2, beta, s2 = self.codec.norm_terms()
            c = codes.astype(np.float32)
            dn = np.sqrt(np.maximum(mu2[seg] + np.einsum("nk,nk->n", c, beta[seg])
                                    + np.einsum("nk,nk->n", c * c, s2[seg]), 0.0))
            # A decoded feature is the code's direction at the exact norm 1 / inv_norm.
            scale = dn * self._inv_norm[cold]
            total += self.codec.mean_decoded(seg, codes,
                                             np.where(scale > 0, 1.0 / np.maximum(scale, 1e-30),
                                                      0.0))
        assert len(hot) + len(cold) == len(rows)
        return (total / len(rows)).astype(np.float32)

    def cosines(self, rows: NDArray[np.intp], vectors: NDArray[np.floating]
                ) -> NDArray[np.float32]:
        """(k, len(rows)) cosines of ``rows``' features with each of ``vectors`` (unit
        rows), a block at a time: a compressed map scores its codes through their
        segments' tables, so a million rows are never decoded at once."""
        q = np.atleast_2d(np.asarray(vectors, np.float32))
        q = q / np.maximum(np.linalg.norm(q, axis=1, keepdims=True), 1e-12)
        rows = np.asarray(rows, np.intp)
        out = np.empty((len(q), len(rows)), np.float32)
        if self.codec is None:
            for a in range(0, len(rows), 1 << 15):
                r = rows[a:a + (1 << 15)]
                out[:, a:a + len(r)] = q @ (self._feats[r].astype(np.float32).T
                                            * self._inv_norm[r])
            return out
        from clue.mapping.kernels import segment_cosines

        tables = self.codec.tables(q)
        slot = (self._slot[rows] if self._slot is not None else np.zeros(0, np.int32))
        segment_cosines(np.ascontiguousarray(self._codes[rows]), self._seg[rows], slot,
                        self._feats, self._inv_norm[rows], tables, np.ascontiguousarray(q),
                        out, 0, len(rows))
        return out

    def code_view(self) -> CodeView:
        """A compressed map's arrays, as its query kernel reads them."""
        if self.codec is None:
            raise TypeError("the map is not compressed")
        n = self._n
        return CodeView(self.codec, self._codes[:n], self._seg[:n],
                        self._slot[:n] if self._slot is not None else np.zeros(0, np.int32),
                        self._feats, self._inv_norm[:n], self._pcos[:, :n])

    @property
    def hits(self) -> NDArray[np.float32]:
        """(n,) number of back-projected pixels fused into each voxel."""
        return self._hits[: self._n]

    @property
    def inv_norm(self) -> NDArray[np.float32]:
        """(n,) 1/||feature||, kept current so a query needs no normalisation pass."""
        return self._inv_norm[: self._n]

    @property
    def probes(self) -> NDArray[np.float32]:
        """(k, dim) unit vectors whose products with every feature the map keeps."""
        return self._probes

    @property
    def probe_dots(self) -> NDArray[np.float32]:
        """(k, n) each probe dotted with each voxel's stored feature (not normalised);
        an exact map's (a compressed one keeps :attr:`probe_cosines`)."""
        if self.codec is not None:
            raise TypeError("a compressed map keeps probe cosines, not products")
        return self._pdots[:, : self._n]

    @property
    def probe_cosines(self) -> NDArray[np.float16]:
        """(k, n) a compressed map's cosines of each probe with each voxel's feature."""
        return self._pcos[:, : self._n]

    def set_probes(self, vectors: NDArray[np.floating]) -> None:
        """Keep every voxel's product with each of ``vectors`` (normalised here), from
        now on: computed once for the voxels there are, then kept up to date by fusion."""
        from clue.mapping.kernels import ROWS, block_dots

        p = np.atleast_2d(np.asarray(vectors, np.float32))
        if p.shape[1] != self.dim or not np.isfinite(p).all():
            raise ValueError(f"probes must be finite {self.dim}-d vectors, got {p.shape}")
        if self.codec is not None:
            # Its cosines were taken from exact features, which are gone; other
            # background concepts are scored through the codes (query.pq_confidence).
            raise TypeError("a compressed map keeps the probes it was compressed with")
        self._probes = np.ascontiguousarray(
            p / np.maximum(np.linalg.norm(p, axis=1, keepdims=True), 1e-12))
        self._probes_pad = np.zeros((-(-len(p) // ROWS) * ROWS, self.dim), np.float32)
        self._probes_pad[: len(p)] = self._probes
        self._pdots = np.zeros((len(p), len(self._hits)), np.float32)
        out = np.empty((len(self._probes_pad), _ROWS), np.float32)
        for a, b, block in _float32_blocks(self._feats[: self._n]):  # as fusion does
            block_dots(block, self._probes_pad, out)
            self._pdots[:, a:b] = out[: len(p), : b - a]

    def probe_columns(self, vectors: NDArray[np.floating]) -> NDArray[np.intp] | None:
        """The probe that each of ``vectors`` is (same direction), or None if one of them
        is not a probe."""
        v = np.atleast_2d(np.asarray(vectors, np.float32))
        if len(self._probes) == 0 or v.shape[1] != self.dim:
            return None
        u = v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12)
        cos = u @ self._probes.T
        cols = np.argmax(cos, axis=1)
        if not bool(np.all(cos[np.arange(len(u)), cols] >= 1.0 - 1e-6)):
            return None
        return cols.astype(np.intp)

    def centers(self, rows: NDArray[np.intp] | None = None) -> NDArray[np.float32]:
        """Map-frame centres of all voxels (or of ``rows``)."""
        c = self.coords if rows is None else self._coords_of(np.asarray(rows, np.intp))
        return ((c.astype(np.float32) + 0.5) * np.float32(self.voxel_size)).astype(np.float32)

    def _coords_of(self, rows: NDArray[np.intp]) -> NDArray[np.int32]:
        if self._nb == 0:
            return self._coords[rows]
        out = np.empty((len(rows), 3), np.int32)
        base = rows < self._nb
        out[base] = _unpack(self._bkeys[rows[base]])
        out[~base] = self._coords[rows[~base] - self._nb]
        return out

    @property
    def nbytes(self) -> int:
        """Bytes held for the voxels in use (index included, spare capacity excluded)."""
        n, tail = self._n, self._n - self._nb
        index = (self._coords.itemsize * 3 + self._skeys.itemsize + self._srows.itemsize) * tail
        if self.codec is None:
            per = (self._feats.itemsize * self.dim + self._hits.itemsize
                   + self._inv_norm.itemsize + self._pdots.itemsize * self._pdots.shape[0])
            return per * n + index
        hot = len(self._slot_row) - self._nfree
        per = (self.codec.k + self._seg.itemsize + self._hits.itemsize
               + self._inv_norm.itemsize + self._pcos.itemsize * self._pcos.shape[0]
               + (4 if self._slot is not None else 0))
        return (per * n + index + self._bkeys.itemsize * self._nb + self.codec.nbytes
                + hot * (self._feats.itemsize * self.dim + 4))

    def rows_of(self, ijk: NDArray[np.int64]) -> NDArray[np.intp]:
        """Row of each voxel index triple, -1 where the map has no such voxel."""
        return self._find(pack_keys(np.atleast_2d(ijk)))

    def _find(self, keys: NDArray[np.int64]) -> NDArray[np.intp]:
        out = np.full(len(keys), -1, np.intp)
        rest = np.arange(len(keys))
        if self._nb:
            pos = np.searchsorted(self._bkeys, keys)
            ok = pos < self._nb
            ok[ok] = self._bkeys[pos[ok]] == keys[ok]
            out[ok] = pos[ok]
            rest = np.flatnonzero(~ok)
            keys = keys[rest]
        pos = np.searchsorted(self._skeys, keys)
        ok = pos < self._n - self._nb
        ok[ok] = self._skeys[pos[ok]] == keys[ok]
        out[rest[ok]] = self._srows[pos[ok]]
        return out

    # ------------------------------------------------------------------ fusion
    def integrate(self, frame: Frame, feats: FeatureImage) -> FusionStats:
        """Fuse one frame. Each back-projected pixel carries its feature-table row
        (pixels without one are skipped); each voxel's feature is the hit-weighted mean
        of all its pixels over all frames."""
        from clue.mapping.kernels import local_keys, pixel_voxels

        if not isinstance(feats, FeatureImage):
            raise TypeError("integrate takes a FeatureImage (FeatureImage.from_grid for a "
                            f"patch grid), got {type(feats).__name__}")
        if feats.dim != self.dim:
            raise ValueError(f"features must be {self.dim}-d, got {feats.dim}-d")
        h, w = frame.depth.shape
        if feats.shape != (h, w):
            raise ValueError(f"feature image is {feats.shape}, the frame {(h, w)}")
        k = frame.intrinsics
        # (3, n): per-axis reductions over contiguous rows are ~10x faster than axis 0.
        ijk, row = pixel_voxels(frame.depth, feats.index, self.stride, (k.fx, k.fy, k.cx, k.cy),
                                frame.cam_to_world, self.voxel_size, self.max_depth)
        if len(row) == 0:
            return FusionStats(0, 0, 0)
        n_feat = len(feats.table)
        # Voxel indices relative to this frame's bounding box are small enough to pair
        # with the feature row in one int64, so a single sort yields both the unique
        # voxels and their (voxel, row) pixel counts, already in CSR order.
        lo = ijk.min(axis=1)
        ext = ijk.max(axis=1) - lo + 1
        span = int(ext.prod()) * n_feat
        if span >= 1 << 62:
            raise ValueError("frame spans too many voxels; lower max_depth")
        # A frame's keys nearly always fit int32, which the SIMD sort sorts in half the time.
        key = local_keys(ijk, row, lo, ext, n_feat, np.int32 if span < 1 << 31 else np.int64)
        pair, count = np.unique(key, return_counts=True)
        vox = pair // n_feat
        starts = np.flatnonzero(np.r_[True, vox[1:] != vox[:-1]])
        # Each voxel's pixels in CSR form: (voxel x feature row) pixel counts.
        indptr = np.r_[starts, len(pair)].astype(np.intp)
        cols = (pair - vox * n_feat).astype(np.intp)
        n_hit = np.add.reduceat(count, starts).astype(np.float32)
        uloc = vox[starts]
        yz = ext[1] * ext[2]
        uijk = np.stack([uloc // yz, (uloc % yz) // ext[2], uloc % ext[2]], axis=1) + lo
        ukeys = pack_keys(uijk)  # sorted: the local order is the packed keys' order
        pixels = _Pixels(indptr, cols, count.astype(np.float32),
                         np.ascontiguousarray(feats.table, np.float32))
        return self._accumulate(ukeys, pixels, n_hit)

    def _accumulate(self, ukeys: NDArray[np.int64], pixels: _Pixels,
                    n_hit: NDArray[np.float32]) -> FusionStats:
        """Weighted running mean for known voxels, new rows for unseen ones
        (``ukeys`` sorted and unique, ``pixels`` theirs in the same order)."""
        import torch

        from clue.mapping.kernels import block_dots, fuse_rows

        rows = self._find(ukeys)
        found = rows >= 0
        n_new = int((~found).sum())
        rows[~found] = np.arange(self._n, self._n + n_new)
        self._reserve(self._n + n_new)
        if n_new:
            new_keys = ukeys[~found]
            tail = self._n - self._nb
            pos = np.searchsorted(self._skeys, new_keys)
            self._coords[tail:tail + n_new] = _unpack(new_keys)
            self._skeys = np.insert(self._skeys, pos, new_keys)
            self._srows = np.insert(self._srows, pos, rows[~found].astype(np.int32))
            if self.codec is None:
                self._feats[self._n:self._n + n_new] = 0
            self._hits[self._n:self._n + n_new] = 0  # a zero weight: the mean is the new sum
            self._n += n_new
        # An exact map's features are by row; a compressed map's by slot, and the voxels
        # fused now must be exact (codes decoded, new voxels given a zero slot).
        at = rows if self.codec is None else self._thaw(rows, ~found)
        old_h = self._hits[rows]
        new_h = old_h + n_hit
        # The pixel sums and the running mean in one compiled pass per voxel, a block of
        # rows at a time: the block's new features (as float32) stay in L2 for the norms.
        norm = torch.empty(len(rows), dtype=torch.float32)
        buf = np.empty((min(_ROWS, len(rows)), self.dim), np.float32)
        buf_t = torch.from_numpy(buf)
        # The probes' products with the new features, as set_probes computes them.
        k = len(self._probes)
        pdots = np.empty((len(self._probes_pad), len(rows)), np.float32)
        with torch.inference_mode(), one_torch_thread():
            for a in range(0, len(rows), _ROWS):
                b = min(a + _ROWS, len(rows))
                fuse_rows(self._feats, at, old_h, new_h, pixels.indptr, pixels.cols,
                          pixels.counts, pixels.table, buf, a, b)
                _norm_of(buf_t[: b - a], norm[a:b])
                if k:
                    block_dots(buf[: b - a], self._probes_pad, pdots[:, a:b])
            inv = _inverse(norm)
            self._inv_norm[rows] = inv
        if k and self.codec is None:
            self._pdots[:, rows] = pdots[:k]
        elif k:
            self._pcos[:, rows] = (pdots[:k] * inv).astype(np.float16)
        self._hits[rows] = new_h
        return FusionStats(int(n_hit.sum()), len(ukeys), n_new)

    def _reserve(self, n: int) -> None:
        cap = len(self._hits)
        if n <= cap:
            return
        new_cap = max(n, int(cap * 1.5), 4096)

        def grow(a: NDArray[np.generic], size: int = new_cap, used: int = self._n
                 ) -> NDArray[np.generic]:
            out = np.zeros((size, *a.shape[1:]), a.dtype)
            out[:used] = a[:used]
            return out

        self._coords = grow(self._coords, new_cap - self._nb,  # type: ignore[assignment]
                            self._n - self._nb)
        self._hits = grow(self._hits)  # type: ignore[assignment]
        self._inv_norm = grow(self._inv_norm)  # type: ignore[assignment]
        if self.codec is None:
            self._feats = grow(self._feats)  # type: ignore[assignment]
            pdots = np.zeros((len(self._pdots), new_cap), np.float32)
            pdots[:, : self._n] = self._pdots[:, : self._n]
            self._pdots = pdots
            return
        self._codes = grow(self._codes)  # type: ignore[assignment]
        self._seg = grow(self._seg)  # type: ignore[assignment]
        slot = np.full(new_cap, -1, np.int32)
        if self._slot is not None:
            slot[: self._n] = self._slot[: self._n]
        self._slot = slot
        pcos = np.zeros((len(self._pcos), new_cap), np.float16)
        pcos[:, : self._n] = self._pcos[:, : self._n]
        self._pcos = pcos

    # ------------------------------------------------------------------ compression
    def start_compression(self, codec: SegmentCodes) -> None:
        """From now on, keep voxels that :meth:`freeze_beyond` leaves behind as codes of
        ``codec``; every voxel there is now stays exact until then. The probe products
        become cosines (set the probes first: they are what a query's background
        concepts are scored against exactly)."""
        if self.codec is not None:
            raise ValueError("the map is already compressed")
        if codec.dim != self.dim:
            raise ValueError(f"codec is {codec.dim}-d, the map {self.dim}-d")
        n, cap = self._n, len(self._hits)
        self.codec = codec
        self._codes = np.zeros((cap, codec.k), np.int8)
        self._seg = np.zeros(cap, np.uint16)
        self._slot = np.full(cap, -1, np.int32)
        self._slot[:n] = np.arange(n, dtype=np.int32)
        self._slot_row = np.full(len(self._feats), -1, np.int32)
        self._slot_row[:n] = np.arange(n, dtype=np.int32)
        self._free = np.empty(len(self._feats), np.int32)  # room for every slot
        self._nfree = len(self._feats) - n
        self._free[: self._nfree] = np.arange(len(self._feats) - 1, n - 1, -1)
        self._pcos = np.zeros((len(self._probes), cap), np.float16)
        self._pcos[:, :n] = (self._pdots[:, :n] * self._inv_norm[:n]).astype(np.float16)
        self._pdots = np.zeros((0, 0), np.float32)

    @property
    def exact_voxels(self) -> int:
        """Voxels whose features are exact (all of an uncompressed map's)."""
        if self.codec is None:
            return self._n
        return len(self._slot_row) - self._nfree

    def freeze_beyond(self, xyz: NDArray[np.floating], radius: float) -> int:
        """Turn the exact voxels farther than ``radius`` from ``xyz`` (no camera there
        can see them) into codes, whole segments of them, the first seen first; how
        many. Fewer than a segment wait for more."""
        from clue.mapping.codec import SEGMENT

        if self.codec is None or self.exact_voxels < SEGMENT:
            return 0
        rows = self._exact_rows()
        c = self.centers(rows) - np.asarray(xyz, np.float32)
        far = np.sort(rows[np.einsum("ij,ij->i", c, c) > np.float32(radius) ** 2])
        whole = len(far) // SEGMENT * SEGMENT
        for a in range(0, whole, SEGMENT):
            self._freeze(far[a:a + SEGMENT])
        return whole

    def freeze_all(self) -> None:
        """Every voxel a code, in segments of the rows in order (the last one taking
        what is left)."""
        if self.codec is None or self.exact_voxels == 0:
            return
        for part in _segments(np.sort(self._exact_rows())):
            self._freeze(part)

    def _exact_rows(self) -> NDArray[np.intp]:
        return self._slot_row[self._slot_row >= 0].astype(np.intp)

    def _freeze(self, rows: NDArray[np.intp]) -> None:
        assert self.codec is not None and self._slot is not None
        if self.codec.count > np.iinfo(self._seg.dtype).max:
            # Voxels seen again leave their old segments; drop those no voxel uses.
            cold = self._slot[: self._n] < 0
            used = np.zeros(self.codec.count, bool)
            used[self._seg[: self._n][cold]] = True
            new = self.codec.keep(used)
            self._seg[: self._n][cold] = new[self._seg[: self._n][cold]]
            if self.codec.count > np.iinfo(self._seg.dtype).max:
                raise ValueError("too many segments for one map")
        slots = self._slot[rows].astype(np.intp)
        sid, codes = self.codec.add(self._units(slots, rows))
        self._codes[rows], self._seg[rows] = codes, sid
        self._slot[rows] = -1
        self._slot_row[slots] = -1
        self._free[self._nfree:self._nfree + len(slots)] = slots
        self._nfree += len(slots)

    def _units(self, slots: NDArray[np.intp], rows: NDArray[np.intp]) -> NDArray[np.float32]:
        """The unit features of exact voxels ``rows`` (in ``slots``)."""
        return self._feats[slots].astype(np.float32) * self._inv_norm[rows][:, None]

    def _thaw(self, rows: NDArray[np.intp], new: NDArray[np.bool_]) -> NDArray[np.intp]:
        """The slot of each of ``rows``, decoding those that are codes into free slots
        (``new`` rows start from zero)."""
        if self._slot is None:  # a map read from a file: every row a code until now
            self._slot = np.full(len(self._hits), -1, np.int32)
        slot = self._slot[rows]
        cold = slot < 0
        if cold.any():
            k = int(cold.sum())
            if k > self._nfree:  # grow the pool by half (and at least what is asked)
                old = len(self._feats)
                size = max(old + k, int(old * 1.5), 4096)
                feats = np.zeros((size, self.dim), np.float16)
                feats[:old] = self._feats
                self._feats = feats
                slot_row = np.full(size, -1, np.int32)
                slot_row[:old] = self._slot_row
                self._slot_row = slot_row
                free = np.empty(size, np.int32)
                free[: self._nfree] = self._free[: self._nfree]
                free[self._nfree:self._nfree + size - old] = np.arange(size - 1, old - 1, -1)
                self._free, self._nfree = free, self._nfree + size - old
            got = self._free[self._nfree - k:self._nfree][::-1].copy()
            self._nfree -= k
            cr = rows[cold]
            was = ~new[cold]  # codes to decode (a new voxel has none)
            if was.any():
                self._feats[got[was]] = self.feature_rows(cr[was]).astype(np.float16)
            self._feats[got[~was]] = 0
            self._slot[cr] = got
            self._slot_row[got] = cr
            slot[cold] = got
        return slot.astype(np.intp)

    # ------------------------------------------------------------------ persistence
    def arrays(self) -> dict[str, NDArray[np.generic]]:
        """The map's content (for saving); the index is rebuilt on load. A compressed
        map's: every voxel a code, in key order, with its codebook and probes."""
        if self.codec is None:
            return {"coords": self.coords, "features": self._feats[: self._n],
                    "hits": self.hits}
        import copy

        keys = np.concatenate([self._bkeys, self._skeys])
        rows = np.concatenate([np.arange(self._nb), self._srows]).astype(np.intp)
        order = np.argsort(keys, kind="stable")
        keys, rows = keys[order], rows[order]
        codes, seg = self._codes[rows], self._seg[rows].astype(np.intp)
        codec = copy.deepcopy(self.codec)  # the exact voxels' codes: the map is unchanged
        if self.exact_voxels:
            assert self._slot is not None
            slot = self._slot[rows]
            hot = np.flatnonzero(slot >= 0)
            for part in _segments(hot[np.argsort(rows[hot], kind="stable")]):
                sid, codes[part] = codec.add(self._units(slot[part].astype(np.intp),
                                                         rows[part]))
                seg[part] = sid
        used = np.zeros(codec.count, bool)
        used[seg] = True
        seg = codec.keep(used)[seg]  # segments no voxel uses any more are left out
        return {"keys": keys, "codes": codes, "segments": seg.astype(np.uint16),
                "hits": self._hits[rows], "inv_norm": self._inv_norm[rows],
                "probe_cosines": self._pcos[:, rows], "probes": self._probes,
                "codec_means": codec.means, "codec_bases": codec.bases,
                "codec_scales": codec.scales}

    @classmethod
    def from_arrays(cls, dim: int, voxel_size: float, coords: NDArray[np.integer],
                    features: NDArray[np.floating], hits: NDArray[np.floating],
                    stride: int = 1, max_depth: float = 10.0) -> VoxelMap:
        """Rebuild a map from :meth:`arrays` (validated: a file may be corrupt)."""
        n = len(coords)
        if n and not (np.isfinite(hits).all() and (hits > 0).all()):
            raise ValueError("hit counts must be positive")
        if coords.shape != (n, 3) or features.shape != (n, dim) or hits.shape != (n,):
            raise ValueError(f"inconsistent voxel arrays: coords {coords.shape}, "
                             f"features {features.shape}, hits {hits.shape} for dim {dim}")
        m = cls(dim, voxel_size, stride, max_depth)
        keys = pack_keys(coords.astype(np.int64))
        order = np.argsort(keys, kind="stable")
        if n > 1 and np.any(np.diff(keys[order]) == 0):
            raise ValueError("duplicate voxel coordinates")
        m._reserve(n)
        m._n = n
        m._coords[:n] = coords
        m._feats[:n] = features
        m._hits[:n] = hits
        m._inv_norm[:n] = _inv_norm(m._feats[:n])
        m._skeys = keys[order]
        m._srows = order.astype(np.int32)
        return m

    @classmethod
    def from_compressed(cls, dim: int, voxel_size: float, arrays: dict[str, NDArray[Any]],
                        stride: int = 1, max_depth: float = 10.0) -> VoxelMap:
        """A compressed map from the arrays of its :meth:`arrays` (validated), used as
        they are: memory-mapped arrays stay on disk until a query reads them."""
        from clue.mapping.codec import SegmentCodes

        keys, codes, hits = arrays["keys"], arrays["codes"], arrays["hits"]
        inv, pcos, probes = arrays["inv_norm"], arrays["probe_cosines"], arrays["probes"]
        seg = arrays["segments"]
        n = len(keys)
        codec = SegmentCodes.from_arrays(arrays["codec_means"], arrays["codec_bases"],
                                         arrays["codec_scales"])
        if keys.dtype != np.int64 or codes.dtype != np.int8 or hits.dtype != np.float32 \
                or inv.dtype != np.float32 or pcos.dtype != np.float16 \
                or seg.dtype != np.uint16:
            raise ValueError("compressed voxel arrays of the wrong types")
        if keys.shape != (n,) or codes.shape != (n, codec.k) or hits.shape != (n,) \
                or seg.shape != (n,) \
                or inv.shape != (n,) or probes.ndim != 2 or pcos.shape != (len(probes), n) \
                or codec.dim != dim or probes.shape[1] != dim:
            raise ValueError(f"inconsistent compressed voxel arrays: keys {keys.shape}, "
                             f"codes {codes.shape}, hits {hits.shape}, probe cosines "
                             f"{pcos.shape}, probes {probes.shape} for dim {dim}")
        if n > 1 and not bool(np.all(keys[1:] > keys[:-1])):
            raise ValueError("voxel keys must be sorted and unique")
        if n and (keys[0] < 0 or keys[-1] >= 1 << (3 * _BITS)):
            raise ValueError("voxel keys out of range")
        if n and int(seg.max()) >= codec.count:
            raise ValueError("a voxel's segment is not in the codebooks")
        if n and not (np.isfinite(hits).all() and (hits > 0).all()):
            raise ValueError("hit counts must be positive")
        if not (np.isfinite(inv).all() and np.isfinite(pcos).all()
                and np.isfinite(probes).all()):
            raise ValueError("norms or probe cosines hold NaN/inf")
        from clue.mapping.kernels import ROWS

        m = cls(dim, voxel_size, stride, max_depth)
        m.codec = codec
        m._n = m._nb = n
        m._bkeys, m._codes, m._seg, m._hits = keys, codes, seg, hits
        m._inv_norm, m._pcos = inv, pcos
        m._probes = np.ascontiguousarray(probes, np.float32)
        m._probes_pad = np.zeros((-(-len(probes) // ROWS) * ROWS, dim), np.float32)
        m._probes_pad[: len(probes)] = m._probes
        return m


def _segments(rows: NDArray[np.intp]) -> list[NDArray[np.intp]]:
    """``rows`` in runs of :data:`~clue.mapping.codec.SEGMENT`, the last run taking the
    remainder when it is under half a segment."""
    from clue.mapping.codec import SEGMENT

    cuts = [*range(0, len(rows), SEGMENT), len(rows)]
    if len(cuts) > 2 and cuts[-1] - cuts[-2] < SEGMENT // 2:
        del cuts[-2]
    return [rows[a:b] for a, b in itertools.pairwise(cuts)]


def _unpack(keys: NDArray[np.int64]) -> NDArray[np.int32]:
    ijk = np.stack([(keys >> (2 * _BITS)) & _MASK, (keys >> _BITS) & _MASK, keys & _MASK], axis=1)
    return (ijk - _OFFSET).astype(np.int32)


@contextmanager
def one_torch_thread() -> Iterator[None]:
    """Run small torch ops on one thread (a frame's fusion, a query's blocks): waking
    a second worker for each costs more than it saves, far more when a core is busy."""
    import torch

    n = torch.get_num_threads()
    if n == 1:
        yield
        return
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(n)


def _norm_of(feats32: torch.Tensor, out: torch.Tensor) -> None:
    """Norms of a block of stored features (their float16 values as float32) into
    ``out``. One function for fusion and loading, so a loaded map scores exactly like
    the one saved."""
    import torch

    torch.linalg.vector_norm(feats32, dim=1, out=out)


def _inverse(norm: torch.Tensor) -> NDArray[np.float32]:
    """1/norm; 0 for a zero feature."""
    import torch

    return torch.where(norm > 0, 1.0 / norm.clamp_min(1e-12), torch.zeros_like(norm)).numpy()


def _float32_blocks(feats: NDArray[np.float16]
                    ) -> Iterator[tuple[int, int, NDArray[np.float32]]]:
    """``(a, b, rows a..b-1 as float32)`` over stored features, ``_ROWS`` at a time
    through one reused buffer (bounded temporaries; exact: every float16 is a float32),
    as fusion hands its blocks on. The buffer is overwritten by the next block."""
    import torch

    f = torch.from_numpy(np.ascontiguousarray(feats))
    buf = np.empty((_ROWS, f.shape[1]), np.float32)
    buf_t = torch.from_numpy(buf)
    with torch.inference_mode(), one_torch_thread():
        for a in range(0, len(f), _ROWS):
            b = min(a + _ROWS, len(f))
            buf_t[: b - a].copy_(f[a:b])
            yield a, b, buf[: b - a]


def _inv_norm(feats: NDArray[np.float16]) -> NDArray[np.float32]:
    """1/norm of stored (float16) features, a block at a time."""
    import torch

    norm = torch.empty(len(feats), dtype=torch.float32)
    for a, b, block in _float32_blocks(feats):
        _norm_of(torch.from_numpy(block), norm[a:b])
    return _inverse(norm)


class DecodedFeatures:
    """A compressed map's features, decoded as they are indexed (``features[rows]``):
    what reads an exact map's feature rows reads a compressed map's alike, without the
    whole map ever being decoded."""

    def __init__(self, vmap: VoxelMap) -> None:
        self._vmap = vmap

    def __len__(self) -> int:
        return len(self._vmap)

    @property
    def shape(self) -> tuple[int, int]:
        return (len(self._vmap), self._vmap.dim)

    def __getitem__(self, rows: NDArray[np.integer] | slice) -> NDArray[np.float32]:
        if isinstance(rows, slice):
            idx = np.arange(len(self._vmap))[rows]
        else:
            idx = np.asarray(rows)
            if idx.dtype == bool:
                idx = np.flatnonzero(idx)
            if idx.ndim != 1 or (len(idx) and (idx.min() < -len(self._vmap)
                                               or idx.max() >= len(self._vmap))):
                raise IndexError("rows must be a 1-d array of voxel rows")
            idx = np.where(idx < 0, idx + len(self._vmap), idx)
        return self._vmap.feature_rows(idx.astype(np.intp))
