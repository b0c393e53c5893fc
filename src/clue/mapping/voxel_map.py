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
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import FeatureImage
from clue.types import Frame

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

    # ------------------------------------------------------------------ views
    def __len__(self) -> int:
        return self._n

    @property
    def coords(self) -> NDArray[np.int32]:
        """(n, 3) integer voxel indices."""
        return self._coords[: self._n]

    @property
    def features(self) -> NDArray[np.float16]:
        """(n, dim) fused features (weighted running means), float16."""
        return self._feats[: self._n]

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
        """(k, n) each probe dotted with each voxel's stored feature (not normalised)."""
        return self._pdots[:, : self._n]

    def set_probes(self, vectors: NDArray[np.floating]) -> None:
        """Keep every voxel's product with each of ``vectors`` (normalised here), from
        now on: computed once for the voxels there are, then kept up to date by fusion."""
        from clue.mapping.kernels import ROWS, block_dots

        p = np.atleast_2d(np.asarray(vectors, np.float32))
        if p.shape[1] != self.dim or not np.isfinite(p).all():
            raise ValueError(f"probes must be finite {self.dim}-d vectors, got {p.shape}")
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
        c = self.coords if rows is None else self._coords[rows]
        return ((c.astype(np.float32) + 0.5) * np.float32(self.voxel_size)).astype(np.float32)

    @property
    def nbytes(self) -> int:
        """Bytes held for the voxels in use (index included, spare capacity excluded)."""
        per = (self._coords.itemsize * 3 + self._feats.itemsize * self.dim + self._hits.itemsize
               + self._inv_norm.itemsize + self._skeys.itemsize + self._srows.itemsize
               + self._pdots.itemsize * self._pdots.shape[0])
        return per * self._n

    def rows_of(self, ijk: NDArray[np.int64]) -> NDArray[np.intp]:
        """Row of each voxel index triple, -1 where the map has no such voxel."""
        keys = pack_keys(np.atleast_2d(ijk))
        pos = np.searchsorted(self._skeys, keys)
        ok = pos < self._n
        ok[ok] = self._skeys[pos[ok]] == keys[ok]
        out = np.full(len(keys), -1, np.intp)
        out[ok] = self._srows[pos[ok]]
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

        pos = np.searchsorted(self._skeys, ukeys)
        found = pos < self._n
        found[found] = self._skeys[pos[found]] == ukeys[found]
        rows = np.empty(len(ukeys), np.intp)
        rows[found] = self._srows[pos[found]]
        n_new = int((~found).sum())
        rows[~found] = np.arange(self._n, self._n + n_new)
        self._reserve(self._n + n_new)
        if n_new:
            new_keys = ukeys[~found]
            self._coords[self._n:self._n + n_new] = _unpack(new_keys)
            self._skeys = np.insert(self._skeys, pos[~found], new_keys)
            self._srows = np.insert(self._srows, pos[~found], rows[~found].astype(np.int32))
            self._feats[self._n:self._n + n_new] = 0
            self._hits[self._n:self._n + n_new] = 0  # a zero weight: the mean is the new sum
            self._n += n_new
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
                fuse_rows(self._feats, rows, old_h, new_h, pixels.indptr, pixels.cols,
                          pixels.counts, pixels.table, buf, a, b)
                _norm_of(buf_t[: b - a], norm[a:b])
                if k:
                    block_dots(buf[: b - a], self._probes_pad, pdots[:, a:b])
            self._inv_norm[rows] = _inverse(norm)
        if k:
            self._pdots[:, rows] = pdots[:k]
        self._hits[rows] = new_h
        return FusionStats(int(n_hit.sum()), len(ukeys), n_new)

    def _reserve(self, n: int) -> None:
        cap = len(self._hits)
        if n <= cap:
            return
        new_cap = max(n, int(cap * 1.5), 4096)

        def grow(a: NDArray[np.generic]) -> NDArray[np.generic]:
            out = np.zeros((new_cap, *a.shape[1:]), a.dtype)
            out[: self._n] = a[: self._n]
            return out

        self._coords = grow(self._coords)  # type: ignore[assignment]
        self._feats = grow(self._feats)  # type: ignore[assignment]
        self._hits = grow(self._hits)  # type: ignore[assignment]
        self._inv_norm = grow(self._inv_norm)  # type: ignore[assignment]
        pdots = np.zeros((len(self._pdots), new_cap), np.float32)
        pdots[:, : self._n] = self._pdots[:, : self._n]
        self._pdots = pdots

    # ------------------------------------------------------------------ persistence
    def arrays(self) -> dict[str, NDArray[np.generic]]:
        """The map's content (for saving); the index is rebuilt on load."""
        return {"coords": self.coords, "features": self.features, "hits": self.hits}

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
