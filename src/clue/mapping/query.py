"""Map query as in the paper's §4.3: cosine similarity, softmax against background
concepts, threshold, DBSCAN.

The confidence pass is the hot loop of grounding (every voxel, every query), so it
reads the float16 features once, through a compiled kernel that converts them to float32
in registers on their way into the dot products (:mod:`clue.mapping.kernels`; torch's
CPU half-precision matmul is slower than conversion plus matmul, and a float32 copy of
the map costs as much time as the products), scaled by the map's cached inverse norms.
"""

from __future__ import annotations

from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.base import DEFAULT_BACKGROUND, QuerySettings
from clue.mapping.voxel_map import VoxelMap, one_torch_thread, pack_keys

# torch (and numba, through the kernels) are imported where used: a command that never
# queries a map (`clue --help`, `clue config show`) does not wait seconds to load them.
if TYPE_CHECKING:
    import torch
    from threadpoolctl import ThreadpoolController

_SLAB = 1 << 15  # voxels whose products are finished together (a worker's unit of work)
_SPLIT_SAMPLE = 1 << 14  # a feature split looks at this many voxels of a group at most
_EXACT_DBSCAN = 200_000  # points up to which an undecided core is sklearn's decision
# A query retaining more voxels than QueryConfig.coarse_above clusters its big plains (a
# field's lawns) on a lattice of cells this many voxels wide (0.4 m): every neighbour
# within DBSCAN's eps or the sparse eps lies in a voxel's own cell or the next, so each
# object lies within one connected piece of cells.
_COARSE = 4
_COARSE_BIG = 20_000  # voxels of a connected piece of cells that is summarised, not clustered
_COARSE_SAMPLE = 2048  # voxels a coarse feature split decodes
_DESCRIBE_SAMPLE = 1 << 16  # voxels a summary's focus and extent are read from


@dataclass(frozen=True)
class QueryConfig:
    """Parameters of one query.

    ``temperature`` divides cosine similarities before the softmax: sentence
    embeddings need ~0.1, CLIP-style models ~0.01 (their 100x logit scale); callers
    without a config of their own take the map's, :meth:`LanguageMap.query_config`.
    ``threshold`` is the confidence a voxel needs to be retained; ``eps`` (metres)
    and ``min_samples`` are DBSCAN's.
    """

    background: tuple[str, ...] = DEFAULT_BACKGROUND
    temperature: float = 0.1
    threshold: float = 0.5
    # Neighbours within eps are one object: 0.18 m joins voxels touching by a face, an
    # edge or a corner (0.1 m voxels), so a gap of one empty voxel separates two objects.
    eps: float = 0.18
    # Hit-weighted, in half voxels: three halves, e.g. two well-seen voxels, make an object.
    min_samples: int = 3
    hits_full: float = 30.0  # a voxel seen by this many pixels counts fully in min_samples
    split_cosine: float = 0.9  # two parts whose mean features differ more are two objects
    min_part: int = 6  # voxels each part of a feature split must have
    # Parts one above the other with nothing in the map between them, at most this far
    # apart, are one object (a chair's seat over its base: the column was never seen).
    stack_gap: float = 0.45
    # Noise of a surface seen by few pixels a voxel (a river or a fence's rails tens of
    # metres away: sampled with gaps of a voxel, no voxel seen well enough to be a DBSCAN
    # core) is joined across gaps this wide, into one part, and to the clusters it
    # touches that look like it (None: left as noise).
    sparse_eps: float | None = 0.25
    # Alike parts side by side, at most this far apart, with no ray ever seen crossing
    # the space between them at their height, are one object: the sides of a tractor
    # seen from two ways, whose faces between were seen edge-on or never (None: never).
    hidden_gap: float | None = 1.0
    # Above this many retained voxels (a field's lawns for "tractor": a million), the
    # big connected plains are split by features on 0.4 m cells and summarised, each
    # one cluster; only what stands out of them by confidence, and everything small, is
    # clustered voxel by voxel (:func:`_coarse_groups`; None: always voxel by voxel).
    coarse_above: int | None = 200_000

    @classmethod
    def for_encoder(cls, settings: QuerySettings) -> QueryConfig:
        """The defaults with an encoder's temperature and background concepts
        (:meth:`clue.mapping.encoders.base.Encoder.query_defaults`)."""
        return cls(background=settings.background, temperature=settings.temperature)

    def backgrounds_for(self, concept: str) -> list[str]:
        """Background concepts minus the concept itself (querying "floor" against
        "floor" could never exceed 0.5)."""
        c = concept.strip().lower()
        return [b for b in self.background if b.strip().lower() != c]


@dataclass(frozen=True)
class Cluster:
    """One object-sized group of retained voxels: the paper's (x_m, y_m, n_m, kappa_m),
    plus what grounding needs to act on it.

    ``focus`` is a robust centre that lies on one of its confident voxels (so bleeding
    onto a wall or the floor behind the object does not pull it off the object);
    ``extent`` the robust size (x, y, z) in metres; ``base_z``/``top_z`` the height span.
    """

    centroid: tuple[float, float, float]
    size: int  # voxels
    confidence: float  # mean kappa over its voxels
    rows: NDArray[np.intp]  # the voxels' rows in the map
    focus: tuple[float, float, float] = (0.0, 0.0, 0.0)
    extent: tuple[float, float, float] = (0.0, 0.0, 0.0)
    base_z: float = 0.0
    top_z: float = 0.0
    weight: float = 0.0  # hit-weighted evidence (pixels seen, capped per voxel)


@dataclass(frozen=True)
class QueryResult:
    concept: str
    confidence: NDArray[np.float32]  # (n,) kappa of every voxel
    retained: NDArray[np.intp]  # rows with kappa > threshold
    clusters: list[Cluster]  # most confident first


def _unit_rows(text: NDArray[np.floating]) -> NDArray[np.float32]:
    q = np.atleast_2d(np.asarray(text, np.float32))
    return q / np.maximum(np.linalg.norm(q, axis=1, keepdims=True), 1e-12)


def _blockwise(features: NDArray[np.float16], q: NDArray[np.float32],
               finish: Callable[[torch.Tensor, int, int], None]) -> None:
    """Call ``finish(z, i, j)`` on consecutive slabs of voxels ``i..j-1``, where ``z``
    holds the ``(k, j - i)`` float32 dot products of their features with the rows of ``q``.

    The products come from :func:`~clue.mapping.kernels.half_dots`, which converts the
    float16 features in registers (the map is read once, no float32 copy is written).
    The slabs are shared out to as many Python threads as torch would use (the kernel
    releases the GIL), each running ``finish`` on one torch thread: torch's own threads
    meet at a barrier after every op, and over many small ops that costs more than it
    saves, far more when another process holds a core.
    """
    import torch

    from clue.mapping.kernels import ROWS, half_dots  # numba loads on the first query

    f = np.ascontiguousarray(features)
    k, d = q.shape
    # The kernel takes rows four at a time: zero rows pad q, their products are dropped.
    qp = np.zeros((-(-k // ROWS) * ROWS, d), np.float32)
    qp[:k] = q

    def work(part: list[tuple[int, int]]) -> None:
        z = np.empty((len(qp), _SLAB), np.float32)  # stays in L2 for finish
        zt = torch.from_numpy(z)
        with torch.inference_mode():  # thread-local: set in each worker
            for i, j in part:
                half_dots(f, qp, z, i, j)
                finish(zt[:k, : j - i], i, j)

    _over_slabs(len(f), work)


def _over_slabs(n: int, work: Callable[[list[tuple[int, int]]], None]) -> None:
    """Share the slabs of ``n`` voxels out to as many Python threads as torch would use,
    each running ``work`` on its slabs (every ``workers``-th) with torch on one thread."""
    import torch

    slabs = [(i, min(i + _SLAB, n)) for i in range(0, n, _SLAB)]
    workers = min(torch.get_num_threads(), len(slabs))
    with one_torch_thread():
        if workers <= 1:
            work(slabs)
        else:
            with ThreadPoolExecutor(workers) as pool:
                list(pool.map(work, [slabs[w::workers] for w in range(workers)]))


def similarities(features: NDArray[np.float16], inv_norm: NDArray[np.float32],
                 text: NDArray[np.floating]) -> NDArray[np.float32]:
    """Cosine similarity of every voxel to every text embedding, ``(k, n)``."""
    import torch
    q = _unit_rows(text)
    inv = torch.from_numpy(np.ascontiguousarray(inv_norm, np.float32))
    out = torch.empty((len(q), len(features)), dtype=torch.float32)

    def finish(z: torch.Tensor, i: int, j: int) -> None:
        torch.mul(z, inv[i:j], out=out[:, i:j])

    _blockwise(features, q, finish)
    return out.numpy()


def confidence(features: NDArray[np.float16], inv_norm: NDArray[np.float32],
               text: NDArray[np.floating], temperature: float) -> NDArray[np.float32]:
    """kappa_j = e^(s_j/T) / (e^(s_j/T) + sum_b e^(s_bj/T)) for every voxel j, where
    s is the cosine similarity to ``text[0]`` (the concept) and s_b to ``text[1:]``
    (the background concepts).

    Computed as 1 / (1 + sum_b e^((s_b - s)/T)): one matmul with the differences of
    the unit text vectors gives every s_b - s directly (the map is read once, and e^x
    cannot overflow into nan: a huge x gives kappa = 0, as it should).
    """
    import torch
    if temperature <= 0:
        raise ValueError("temperature must be > 0")
    q = _unit_rows(text)
    n = len(features)
    if len(q) < 2:
        return np.ones(n, np.float32)  # nothing to compete with
    scale = torch.from_numpy(np.ascontiguousarray(inv_norm, np.float32)) / temperature
    out = torch.empty(n, dtype=torch.float32)

    def finish(z: torch.Tensor, i: int, j: int) -> None:
        z.mul_(scale[i:j]).exp_()
        torch.sum(z, dim=0, out=out[i:j])
        out[i:j].add_(1.0).reciprocal_()

    _blockwise(features, q[1:] - q[:1], finish)
    return out.numpy()


def _exact_features(vmap: VoxelMap) -> NDArray[np.float16]:
    """An exact map's (n, dim) float16 features, as stored (no copy)."""
    feats = vmap.features
    if not isinstance(feats, np.ndarray):
        raise TypeError("the map is compressed: its query reads codes (code_view)")
    return feats


def probe_confidence(vmap: VoxelMap, text: NDArray[np.floating], cols: NDArray[np.intp],
                     temperature: float) -> NDArray[np.float32]:
    """:func:`confidence` of every voxel of ``vmap`` to ``text[0]`` against the
    backgrounds ``text[1:]``, which are the map's probes ``cols``: their products are
    kept by the map, so one product per voxel is left to compute
    (:func:`~clue.mapping.kernels.vec_dots`, in slabs over threads as in
    :func:`_blockwise`). Equal to :func:`confidence` up to float32 rounding."""
    import torch

    from clue.mapping.kernels import vec_dots  # numba loads on the first query

    if temperature <= 0:
        raise ValueError("temperature must be > 0")
    n = len(vmap)
    if len(cols) == 0:
        return np.ones(n, np.float32)  # nothing to compete with
    f = np.ascontiguousarray(_exact_features(vmap))
    q = np.ascontiguousarray(_unit_rows(text)[0])
    dots = torch.from_numpy(vmap.probe_dots)  # (k, n): one contiguous run per probe
    scale = torch.from_numpy(np.ascontiguousarray(vmap.inv_norm, np.float32)) / temperature
    out = torch.empty(n, dtype=torch.float32)

    def work(part: list[tuple[int, int]]) -> None:
        s = np.empty(_SLAB, np.float32)
        st, z = torch.from_numpy(s), torch.empty(_SLAB, dtype=torch.float32)
        with torch.inference_mode():
            for i, j in part:
                vec_dots(f, q, s, i, j)
                # kappa = 1 / (1 + sum_b e^((s_b - s) / T)), one background at a time
                # over contiguous runs (torch's vectorised exp: a scalar exp per product
                # costs as much as the products).
                acc, zz, sc = out[i:j], z[: j - i], scale[i:j]
                acc.fill_(1.0)
                for b in cols.tolist():
                    torch.sub(dots[b, i:j], st[: j - i], out=zz)
                    acc.add_(zz.mul_(sc).exp_())
                acc.reciprocal_()

    _over_slabs(n, work)
    return out.numpy()


def compressed_confidence(vmap: VoxelMap, text: NDArray[np.floating], temperature: float
                          ) -> NDArray[np.float32]:
    """:func:`confidence` on a compressed map (:attr:`VoxelMap.codec`): the concept's
    cosines from the codes (:func:`~clue.mapping.kernels.segment_cosines`; exact voxels
    from their features), the backgrounds' from the cosines the map keeps with its
    probes (others through the codes too), then the softmax as
    :func:`probe_confidence` takes it, in slabs over threads."""
    import torch

    from clue.mapping.kernels import segment_cosines  # numba loads on the first query

    if temperature <= 0:
        raise ValueError("temperature must be > 0")
    n = len(vmap)
    q = _unit_rows(text)
    if len(q) < 2:
        return np.ones(n, np.float32)  # nothing to compete with
    rest, probes = q[1:], vmap.probes
    cols: list[int] = []
    if len(probes):
        cos = rest @ probes.T
        best = np.argmax(cos, axis=1)
        kept = cos[np.arange(len(rest)), best] >= 1.0 - 1e-6
        cols, rest = best[kept].tolist(), rest[~kept]
    qrows = np.ascontiguousarray(np.vstack([q[:1], rest]), np.float32)
    view = vmap.code_view()
    tables = view.codec.tables(qrows)
    kept_cos = torch.from_numpy(np.asarray(view.probe_cosines))
    out = torch.empty(n, dtype=torch.float32)
    inv_t = 1.0 / temperature

    def work(part: list[tuple[int, int]]) -> None:
        c = np.empty((len(qrows), _SLAB), np.float32)
        ct, z = torch.from_numpy(c), torch.empty(_SLAB, dtype=torch.float32)
        with torch.inference_mode():
            for i, j in part:
                segment_cosines(view.codes, view.segments, view.slots, view.exact,
                                view.inv_norm, tables, qrows, c, i, j)
                # kappa = 1 / (1 + sum_b e^((s_b - s) / T)), a background at a time
                acc, zz, s = out[i:j], z[: j - i], ct[0, : j - i]
                acc.fill_(1.0)
                for b in cols:
                    torch.sub(kept_cos[b, i:j], s, out=zz)
                    acc.add_(zz.mul_(inv_t).exp_())
                for r in range(1, len(qrows)):
                    torch.sub(ct[r, : j - i], s, out=zz)
                    acc.add_(zz.mul_(inv_t).exp_())
                acc.reciprocal_()

    _over_slabs(n, work)
    return out.numpy()


class RowFeatures:
    """The features of some voxels of a map, read (and decoded) only where indexed:
    ``RowFeatures(vmap, rows)[i]`` is ``vmap.feature_rows(rows[i])``, so clustering a
    query's million retained voxels never copies a million feature rows."""

    def __init__(self, vmap: VoxelMap, rows: NDArray[np.intp]) -> None:
        self.vmap, self.rows = vmap, rows

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, idx: NDArray[np.intp]) -> NDArray[np.float32]:
        return self.vmap.feature_rows(self.rows[idx])

    def mean(self, idx: NDArray[np.intp]) -> NDArray[np.float32]:
        """The mean feature of voxels ``idx`` (:meth:`VoxelMap.mean_feature`)."""
        return self.vmap.mean_feature(self.rows[idx])

    def cosines(self, idx: NDArray[np.intp], vectors: NDArray[np.floating]
                ) -> NDArray[np.float32]:
        """(k, len(idx)) cosines with ``vectors`` (:meth:`VoxelMap.cosines`)."""
        return self.vmap.cosines(self.rows[idx], vectors)


def cluster_voxels(points: NDArray[np.floating], kappa: NDArray[np.floating],
                   rows: NDArray[np.intp], eps: float, min_samples: int,
                   hits: NDArray[np.floating] | None = None, hits_full: float = 30.0,
                   features: NDArray[np.floating] | RowFeatures | None = None,
                   split_cosine: float = 0.9, min_part: int = 6,
                   occupied: Callable[[NDArray[np.float64]], NDArray[np.bool_]] | None = None,
                   stack_gap: float = 0.45, voxel_size: float = 0.1,
                   sparse_eps: float | None = None,
                   clear: Callable[[NDArray[np.float64], float, float], NDArray[np.bool_]]
                   | None = None, hidden_gap: float | None = None,
                   coarse_above: int | None = None) -> list[Cluster]:
    """Retained voxels into object-sized clusters, most confident first.

    1. DBSCAN over voxel centres with each voxel weighted by how well it was seen
       (``hits / hits_full``, capped at 1; ``min_samples`` counts half voxels), so a
       small object seen closely is one
       cluster of two or three voxels while a speck seen by a few pixels is noise.
       ``eps`` of one voxel diagonal means any gap splits two objects.
    2. A cluster whose voxels carry clearly different features (a backpack touching a
       duffel bag, both retained for "bag") is split in two by 2-means on the unit
       features, when the two means differ (cosine < ``split_cosine``) and both parts
       are spatially coherent, repeatedly.
    3. With ``sparse_eps``: DBSCAN's noise joined across gaps of that width into parts
       of a thinly seen surface, each joined with the clusters of its kind it touches
       (:func:`_gather_sparse`).
    4. With ``occupied`` (does the map hold a voxel at these points?): parts of one
       kind stacked with empty map between them, or a thin part touching another,
       are joined (:func:`_join_parts`); with ``clear`` (was the space at these points
       seen clear between two heights?) and ``hidden_gap``, so are parts side by side
       with nothing ever seen between them.

    With ``coarse_above`` and more points than that, big plains go through
    :func:`_coarse_groups` instead of steps 1-4 (an approximation).
    """
    if len(points) == 0:
        return []
    # One BLAS thread: the products here are matrix-vector ones over a group's features
    # (a 2-means step), memory-bound, thousands of them; a second BLAS thread meeting
    # the first at every one cost a field's lawn 2 of its 10 s with the other core busy.
    # Each product is one dot per row, so the figures are the same on any thread count.
    with _blas().limit(limits=1, user_api="blas"):
        return _cluster_voxels(np.asarray(points, np.float64), np.asarray(kappa, np.float64),
                               rows, eps, min_samples, hits, hits_full, features, split_cosine,
                               min_part, occupied, stack_gap, voxel_size, sparse_eps, clear,
                               hidden_gap, coarse_above)


@cache
def _blas() -> ThreadpoolController:
    """The BLAS libraries loaded (numpy's among them, by now), found once:
    ``threadpool_limits`` looks them up on every call (milliseconds) and sets OpenMP's
    threads too, which torch's own pool then has to start again."""
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def _cluster_voxels(pts: NDArray[np.float64], kap: NDArray[np.float64],
                    rows: NDArray[np.intp], eps: float, min_samples: int,
                    hits: NDArray[np.floating] | None, hits_full: float,
                    features: NDArray[np.floating] | RowFeatures | None,
                    split_cosine: float, min_part: int,
                    occupied: Callable[[NDArray[np.float64]], NDArray[np.bool_]] | None,
                    stack_gap: float, voxel_size: float, sparse_eps: float | None,
                    clear: Callable[[NDArray[np.float64], float, float], NDArray[np.bool_]]
                    | None, hidden_gap: float | None, coarse_above: int | None = None
                    ) -> list[Cluster]:
    """:func:`cluster_voxels` on float64 points and confidences."""
    w = (np.ones(len(pts)) if hits is None
         else np.clip(np.asarray(hits, np.float64) / hits_full, 0.05, 1.0))

    def exact(idx: NDArray[np.intp] | None) -> list[NDArray[np.intp]]:
        """Steps 1-4 on the points ``idx`` (None: all), as indices into all of them."""
        if idx is None:
            return _exact_groups(pts, kap, w, eps, min_samples, features, split_cosine,
                                 min_part, occupied, stack_gap, voxel_size, sparse_eps, clear,
                                 hidden_gap)
        if len(idx) == 0:
            return []
        sub = _subset_features(features, idx)
        return [idx[g] for g in _exact_groups(pts[idx], kap[idx], w[idx], eps, min_samples,
                                              sub, split_cosine, min_part, occupied,
                                              stack_gap, voxel_size, sparse_eps, clear,
                                              hidden_gap)]

    coarse = coarse_above is not None and len(pts) > coarse_above and features is not None \
        and max(eps, sparse_eps or 0.0) < _COARSE * voxel_size
    if coarse:
        assert features is not None
        fine, summary = _coarse_groups(pts, kap, features, voxel_size, split_cosine,
                                       min_part)
        groups = exact(fine) + summary
    else:
        groups = exact(None)
    groups = _absorb_fragments(groups, pts, kap, voxel_size)
    # A summarised plain's focus and extent are read from a sample of it (its size,
    # confidence, weight and centroid from all of it): quantiles of 300,000 voxels cost
    # more than the rest of its clustering.
    clusters = [_describe(g, pts, kap, w, rows, _DESCRIBE_SAMPLE if coarse else None)
                for g in groups]
    clusters.sort(key=lambda c: -c.confidence)
    return clusters


def _subset_features(features: NDArray[np.floating] | RowFeatures | None,
                     idx: NDArray[np.intp]) -> NDArray[np.floating] | RowFeatures | None:
    """The features of points ``idx`` (a RowFeatures of their rows: nothing decoded)."""
    if features is None:
        return None
    if isinstance(features, RowFeatures):
        return RowFeatures(features.vmap, features.rows[idx])
    return np.asarray(features)[idx]


def _exact_groups(pts: NDArray[np.float64], kap: NDArray[np.float64],
                  w: NDArray[np.float64], eps: float, min_samples: int,
                  features: NDArray[np.floating] | RowFeatures | None,
                  split_cosine: float, min_part: int,
                  occupied: Callable[[NDArray[np.float64]], NDArray[np.bool_]] | None,
                  stack_gap: float, voxel_size: float, sparse_eps: float | None,
                  clear: Callable[[NDArray[np.float64], float, float], NDArray[np.bool_]]
                  | None, hidden_gap: float | None) -> list[NDArray[np.intp]]:
    """Steps 1-4 of :func:`cluster_voxels`: the groups (indices of ``pts``), before
    fragments are absorbed."""
    lattice = _Lattice.of(pts, eps, voxel_size)
    # DBSCAN counts weights against an integer: a fully seen voxel weighs two halves.
    labels = _dbscan(pts, 2 * w, eps, min_samples, lattice)
    groups = _groups(labels)
    if features is not None:
        groups = [part for g in groups
                  for part in _split_by_features(g, pts, features, eps, split_cosine, min_part,
                                                 lattice=lattice)]
    groups = [g for g in groups if len(g)]
    means = None
    if sparse_eps is not None:
        groups, means = _gather_sparse(groups, labels, pts, 2 * w, kap, features, sparse_eps,
                                       min_samples, min_part, split_cosine, voxel_size, lattice)
    if occupied is not None:
        groups = _join_parts(groups, pts, occupied, stack_gap, features, split_cosine, eps,
                             voxel_size, means, clear, hidden_gap)
    return groups


def _coarse_groups(pts: NDArray[np.float64], kap: NDArray[np.float64],
                   features: NDArray[np.floating] | RowFeatures, voxel: float,
                   split_cosine: float, min_part: int, own_margin: float = 0.1
                   ) -> tuple[NDArray[np.intp], list[NDArray[np.intp]]]:
    """The points to cluster voxel by voxel (sorted) and the plains summarised, each one
    group, of a query retaining a million voxels (a field's lawns).

    The points fall into cells of :data:`_COARSE` voxels, and the cells into connected
    pieces (cells touching by a face, an edge or a corner). A piece of at most
    :data:`_COARSE_BIG` voxels is clustered voxel by voxel, as every object is. A
    bigger one is split by features on its cells (:func:`_coarse_split`), as a cluster
    is, into parts: those of object size are clustered voxel by voxel too, the rest
    are plains. (A lawn's 0.4 m cells number a tenth of its voxels, and a split reads
    2,048 of them, so a million voxels are never split one by one.) In each plain,
    the cells more confident than the plain by ``own_margin``, with two rings of cells
    around them, are clustered voxel by voxel too (a
    tractor parked on the lawn): anything less confident than that, lying in the
    plain's box, :func:`_absorb_fragments` would put back into the plain anyway. The
    rest of a plain is one group: the lawn's mottling is never clustered. Cells a split
    leaves between plains as crumbs are dropped, as :func:`_split_by_features` drops
    its crumbs, unless more confident than their piece by ``own_margin``."""
    from clue.mapping.kernels import lattice_labels

    cell, keys = _coarse_cells(pts, voxel)
    nc = len(keys)
    deltas = _cell_deltas()
    lab = lattice_labels(keys, deltas, None, 0.0)
    assert lab is not None  # the cells are distinct
    count = np.bincount(cell, minlength=nc).astype(np.float64)
    ksum = np.bincount(cell, kap, minlength=nc)
    per = np.bincount(lab, count)  # voxels of each piece
    big = per > _COARSE_BIG
    fine = ~big[lab]  # cells clustered voxel by voxel
    if fine.all():
        return np.arange(len(pts)), []
    rep = np.full(nc, len(pts), np.intp)  # each cell's first point, whose feature it shows
    np.minimum.at(rep, cell, np.arange(len(pts)))
    parts = [part for b in np.flatnonzero(big).tolist()
             for part in _coarse_split(np.flatnonzero(lab == b), cell, rep, keys, deltas, count,
                                       features, split_cosine, min_part)]
    # A part of object size (a path between two lawns) is clustered voxel by voxel.
    plains = [part for part in parts if count[part].sum() > _COARSE_BIG]
    for part in parts:
        if count[part].sum() <= _COARSE_BIG:
            fine[part] = True
    plain = np.full(nc, -1, np.intp)
    # the confidence a cell must exceed by own_margin to stand out: its plain's, or its
    # piece's where it lies in none
    ref = (np.bincount(lab, ksum) / np.maximum(per, 1.0))[lab]
    for j, part in enumerate(plains):
        plain[part] = j
        ref[part] = ksum[part].sum() / count[part].sum()
    cmean = ksum / np.maximum(count, 1.0)
    hot = ~fine & (cmean > ref + own_margin)
    # A cell on the edge of a more confident plain that the split gave to its neighbour
    # (a strip between two lawns) joins the plain it is as confident as.
    for _ in range(3):
        hot = _join_neighbour(hot, plain, ref, cmean, keys, deltas, own_margin)
    fine |= _grow(_grow(hot, keys, deltas), keys, deltas)
    kind = np.where(fine, -2, plain)[cell]  # -2: voxel by voxel; -1: a crumb, dropped
    summary = [g for j in range(len(plains)) if len(g := np.flatnonzero(kind == j))]
    return np.flatnonzero(kind == -2), summary


def _coarse_cells(pts: NDArray[np.float64], voxel: float
                  ) -> tuple[NDArray[np.intp], NDArray[np.int64]]:
    """Each point's coarse cell (an index) and the cells' packed keys, ascending.
    Counted on a dense grid of the cells where it is small (a sort of a million keys
    costs a tenth of a second)."""
    ijk = np.floor_divide(np.floor(pts / voxel).astype(np.int64), _COARSE)
    lo = ijk.min(axis=0)
    span = ijk.max(axis=0) - lo + 1
    total = int(np.prod(span))
    if total > 1 << 23:
        keys, inv = np.unique(pack_keys(ijk), return_inverse=True)
        return np.asarray(inv, np.intp).ravel(), keys
    shape = (int(span[0]), int(span[1]), int(span[2]))
    lin = np.ravel_multi_index(tuple((ijk - lo).T), shape)
    occupied = np.bincount(lin, minlength=total) > 0
    ids = np.cumsum(occupied) - 1
    cells = np.flatnonzero(occupied)
    # x-major, as pack_keys packs: the keys come out ascending
    cijk = np.stack(np.unravel_index(cells, shape), axis=1) + lo
    return ids[lin].astype(np.intp), pack_keys(cijk)


@cache
def _cell_deltas() -> NDArray[np.int64]:
    """The packed-key offsets of a cell's 26 neighbours and itself."""
    g = np.arange(-1, 2)
    off = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    return (pack_keys(off) - pack_keys(np.zeros((1, 3), np.int64))).astype(np.int64)


def _grow(mark: NDArray[np.bool_], keys: NDArray[np.int64], deltas: NDArray[np.int64]
          ) -> NDArray[np.bool_]:
    """``mark`` with every neighbour of a marked cell (``keys`` ascending) marked."""
    out = mark.copy()
    at = keys[mark]
    for d in deltas.tolist():
        pos = np.minimum(np.searchsorted(keys, at + d), len(keys) - 1)
        out[pos[keys[pos] == at + d]] = True
    return out


def _join_neighbour(hot: NDArray[np.bool_], plain: NDArray[np.intp], ref: NDArray[np.float64],
                    cmean: NDArray[np.float64], keys: NDArray[np.int64],
                    deltas: NDArray[np.int64], own_margin: float) -> NDArray[np.bool_]:
    """``hot`` less the hot cells that a neighbouring cell's plain is confident enough
    for (within ``own_margin``); those move to that plain (``plain``, ``ref``: each
    cell's plain and its confidence, updated in place)."""
    at = np.flatnonzero(hot)
    if len(at) == 0:
        return hot
    best = np.full(len(at), -np.inf)
    host = np.full(len(at), -1, np.intp)
    for d in deltas.tolist():
        pos = np.minimum(np.searchsorted(keys, keys[at] + d), len(keys) - 1)
        ok = (keys[pos] == keys[at] + d) & (plain[pos] >= 0) & ~hot[pos]
        better = ok & (ref[pos] > best)
        best[better], host[better] = ref[pos[better]], pos[better]
    move = (host >= 0) & (cmean[at] <= best + own_margin)
    plain[at[move]], ref[at[move]] = plain[host[move]], best[move]
    out = hot.copy()
    out[at[move]] = False
    return out


def _coarse_split(cells: NDArray[np.intp], cell: NDArray[np.intp], rep: NDArray[np.intp],
                  keys: NDArray[np.int64], deltas: NDArray[np.int64],
                  count: NDArray[np.float64], features: NDArray[np.floating] | RowFeatures,
                  split_cosine: float, min_part: int, depth: int = 0
                  ) -> list[NDArray[np.intp]]:
    """:func:`_split_by_features` on coarse cells: two kinds found on a sample of the
    cells' voxels, each cell of the kind its first voxel is nearer, each kind's pieces
    of at least ``min_part`` cells (most of its cells) split again, down to pieces of
    object size (``count``: each cell's voxels), which are clustered voxel by voxel."""
    if len(cells) < 2 * min_part or depth >= 3 or count[cells].sum() <= _COARSE_BIG:
        return [cells]
    inside = np.zeros(len(keys), bool)
    inside[cells] = True
    vox = np.flatnonzero(inside[cell])
    sub = vox[np.linspace(0, len(vox) - 1, min(len(vox), _COARSE_SAMPLE)).astype(np.intp)]
    f = np.asarray(features[sub], np.float32)
    kinds = _two_kinds(f / np.maximum(np.linalg.norm(f, axis=1, keepdims=True), 1e-6))
    if kinds is None:
        return [cells]
    ca, cb, _ = kinds
    if float(ca @ cb) / max(float(np.linalg.norm(ca) * np.linalg.norm(cb)), 1e-9) \
            >= split_cosine:
        return [cells]
    side = _nearer(features, rep[cells], cb - ca)
    if min(int(side.sum()), int((~side).sum())) < min_part:
        return [cells]
    from clue.mapping.kernels import lattice_labels

    out: list[NDArray[np.intp]] = []
    for part in (cells[~side], cells[side]):
        lab = lattice_labels(keys[part], deltas, None, 0.0)
        assert lab is not None
        pieces = [p for p in _groups(lab) if len(p) >= min_part]
        if sum(len(p) for p in pieces) < 0.7 * len(part):
            return [cells]
        for p in pieces:
            out += _coarse_split(part[p], cell, rep, keys, deltas, count, features,
                                 split_cosine, min_part, depth + 1)
    return out


def _two_kinds(f: NDArray[np.float32]
               ) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.bool_]] | None:
    """2-means of unit rows ``f`` from their two most different rows (deterministic, no
    random restarts): the two kinds' means and which rows are of the second; None: one
    kind. What :func:`_split_by_features` and :func:`_coarse_split` both split by."""
    from clue.mapping.kernels import side_means

    a = int(np.argmin(f @ f.mean(axis=0)))
    b = int(np.argmin(f @ f[a]))
    ca, cb = f[a].copy(), f[b].copy()
    side = np.zeros(len(f), bool)
    for _ in range(10):
        new = (f @ cb) > (f @ ca)
        if new.sum() in (0, len(f)):
            return None
        ca, cb = side_means(f, new)
        if np.array_equal(new, side):
            break
        side = new
    return ca, cb, side


def _nearer(features: NDArray[np.floating] | RowFeatures, idx: NDArray[np.intp],
            v: NDArray[np.float32]) -> NDArray[np.bool_]:
    """Whether each point ``idx``'s feature points along ``v`` (a positive product)."""
    if isinstance(features, RowFeatures):
        return np.asarray(features.cosines(idx, v)[0] > 0, bool)
    return np.asarray(np.asarray(features[idx], np.float32) @ v > 0, bool)


@dataclass(frozen=True)
class _Lattice:
    """Points that are the centres of distinct voxels: their integer indices and the
    packed-key offsets of the voxels within ``eps`` of one, so neighbourhoods are
    lookups in sorted keys (:func:`~clue.mapping.kernels.lattice_labels`) instead of a
    tree search over millions of points."""

    keys: NDArray[np.int64]  # packed voxel keys (pack_keys)
    deltas: NDArray[np.int64]
    scale: float  # the largest coordinate's magnitude plus a voxel: the rounding's scale
    voxel: float

    @classmethod
    def of(cls, pts: NDArray[np.float64], eps: float, voxel: float) -> _Lattice | None:
        """None unless every point is a voxel centre (once) and no voxel offset lies
        so near ``eps`` that float rounding could put it either side, as a tree search
        over the float centres might."""
        if len(pts) == 0 or voxel <= 0 or not np.isfinite(pts).all():
            return None
        ijk = np.floor(pts / voxel).astype(np.int64)
        scale = float(np.abs(pts).max()) + voxel
        if np.abs(ijk).max() >= (1 << 20) - 4 \
                or np.abs((ijk + 0.5) * voxel - pts).max() > 1e-5 * scale:
            return None
        return cls(pack_keys(ijk), np.zeros(0, np.int64), scale, voxel).within(eps)

    def within(self, eps: float) -> _Lattice | None:
        """The same voxels with their neighbours within ``eps`` (None where a voxel
        offset lies within rounding of ``eps``)."""
        r = int(np.floor(eps / self.voxel)) + 1
        grid = np.arange(-r, r + 1)
        off = np.stack(np.meshgrid(grid, grid, grid, indexing="ij"), -1).reshape(-1, 3)
        dist = np.linalg.norm(off, axis=1) * self.voxel
        # centres are float32: their differences carry that much rounding
        tol = 4 * self.scale * float(np.finfo(np.float32).eps) + 1e-9
        if np.any(np.abs(dist - eps) <= tol):
            return None
        near = off[dist <= eps]
        # A neighbour's packed key is the voxel's plus its offset's (no voxel here comes
        # near the end of a key's field).
        deltas = pack_keys(near) - pack_keys(np.zeros((1, 3), np.int64))
        return _Lattice(self.keys, deltas.astype(np.int64), self.scale, self.voxel)

    def subset(self, idx: NDArray[np.intp]) -> _Lattice:
        return _Lattice(self.keys[idx], self.deltas, self.scale, self.voxel)


def _dbscan(pts: NDArray[np.float64], weight: NDArray[np.float64], eps: float,
            min_samples: int, lattice: _Lattice | None) -> NDArray[np.intp]:
    """sklearn's DBSCAN labels (weighted), computed on the voxel lattice where the
    points are one (the same labels, in the same numbering). Where a voxel's neighbour
    weight sums to ``min_samples`` within rounding, sklearn's order of summing decides
    whether it is a core: up to :data:`_EXACT_DBSCAN` points, sklearn's own sums of
    those few voxels decide (:func:`_sklearn_weights`), and the lattice's own sum beyond
    (sklearn's neighbourhoods of a million points would take seconds)."""
    if lattice is not None:
        from clue.mapping.kernels import lattice_labels, lattice_weights

        total = lattice_weights(lattice.keys, lattice.deltas, weight)
        if total is not None:
            core = total >= min_samples
            tied = np.flatnonzero(np.abs(total - min_samples)
                                  <= 1e-9 * max(1.0, float(min_samples)))
            if len(tied) and len(pts) <= _EXACT_DBSCAN:
                core[tied] = _sklearn_weights(pts, weight, eps, tied) >= min_samples
            labels = lattice_labels(lattice.keys, lattice.deltas, None, 0.0, core=core)
            if labels is not None:
                return labels
    from sklearn.cluster import DBSCAN

    out: NDArray[np.intp] = DBSCAN(eps=eps, min_samples=min_samples).fit_predict(
        pts, sample_weight=weight)
    return out


def _sklearn_weights(pts: NDArray[np.float64], weight: NDArray[np.float64], eps: float,
                     idx: NDArray[np.intp]) -> NDArray[np.float64]:
    """The neighbour weights of points ``idx`` as sklearn's DBSCAN sums them: its
    neighbour search (the same tree over all the points, each point's neighbours in
    the order it returns them) and ``np.sum`` over their weights, bit for bit. For the
    few voxels whose sum ties with ``min_samples`` within rounding; the rest need no
    tree (a fence's 160,000 voxels took sklearn 1.7 s)."""
    from sklearn.cluster import DBSCAN
    from sklearn.neighbors import NearestNeighbors

    d = DBSCAN(eps=eps)  # its defaults: the neighbour search it would build
    nn = NearestNeighbors(radius=d.eps, algorithm=d.algorithm, leaf_size=d.leaf_size,
                          metric=d.metric, metric_params=d.metric_params, p=d.p).fit(pts)
    hoods = nn.radius_neighbors(pts[idx], return_distance=False)
    w = np.asarray(weight, np.float64)
    return np.array([np.sum(w[h]) for h in hoods], np.float64)


def _groups(labels: NDArray[np.intp]) -> list[NDArray[np.intp]]:
    """The indices of each label 0, 1, ... (ascending in each), noise (-1) left out."""
    order = np.argsort(labels, kind="stable")
    sl = labels[order]
    cuts = np.searchsorted(sl, np.arange(int(sl[-1]) + 2)) if len(sl) else np.zeros(1, int)
    return [order[cuts[k]:cuts[k + 1]] for k in range(len(cuts) - 1)]


def _join_parts(groups: list[NDArray[np.intp]], pts: NDArray[np.float64],
                occupied: Callable[[NDArray[np.float64]], NDArray[np.bool_]], max_gap: float,
                features: NDArray[np.floating] | RowFeatures | None, split_cosine: float,
                eps: float, voxel: float = 0.1, means: NDArray[np.float32] | None = None,
                clear: Callable[[NDArray[np.float64], float, float], NDArray[np.bool_]]
                | None = None, hidden_gap: float | None = None) -> list[NDArray[np.intp]]:
    """Join the parts of one object that DBSCAN cut apart (``means``: the groups' mean
    features, where known; else read from ``features``).

    Three cases, all for parts of one kind (mean features as alike as a feature split
    requires to keep them together):

    * **Stacked, nothing between.** Something holds up every object. When one part
      lies right above another and the map holds no voxel at all (of any kind) between
      them where they overlap, what holds the upper one is a part the camera never
      resolved: a chair's thin column between seat and base. Two objects of one kind
      stacked apart have their support between them (a shelf board), so they stay two.
      Parts over one place whose heights overlap are one object too (a chair's base
      reaching up into the layer of its seat): two things cannot fill one space.
    * **A thin part touching.** A part at most two voxels thick (a chair's back, a
      rail, a leg) seen by few pixels has too few neighbours to be a DBSCAN core, so
      it comes off the object it is attached to even where their voxels touch. Broad
      objects that touch (two tarps side by side) are left to DBSCAN and the feature
      split.
    * **Side by side, never seen between** (with ``clear`` and ``hidden_gap``). The
      faces of a vehicle seen from two sides are parts with the body between them,
      where no ray ever passed; two cars a metre apart have the ground between them
      seen, at their height, from somewhere. Parts whose heights overlap, at most
      ``hidden_gap`` apart, are joined when the line between their nearest points
      crosses only space known hidden at the height they share (``clear`` False: the
      wheel's face to the body's side, through the wheel) and one of them is a face
      (thin in plan) or the line between their middles is hidden too; never where
      that height lies above what the map records (two helmets on a high rack).
    """
    if len(groups) < 2:
        return groups

    from scipy.spatial import cKDTree

    @cache
    def cols(i: int) -> NDArray[np.int64]:  # the (x, y) voxel columns, packed and sorted
        c = np.floor(pts[groups[i], :2] / voxel).astype(np.int64)
        return np.unique((c[:, 0] << 32) + (c[:, 1] & 0xFFFFFFFF))

    @cache
    def tree(i: int) -> cKDTree:
        return cKDTree(pts[groups[i]])

    @cache
    def plan_tree(i: int) -> cKDTree:  # in plan (x, y)
        return cKDTree(pts[groups[i], :2])

    lo3 = np.array([pts[g].min(axis=0) for g in groups])
    hi3 = np.array([pts[g].max(axis=0) for g in groups])
    lo, hi = lo3[:, 2].tolist(), hi3[:, 2].tolist()
    span = hi3[:, :2] - lo3[:, :2]
    thin = [float(s.min()) <= voxel * 1.5 for s in span]  # centres: two voxels wide
    unit = None
    if features is not None:
        if means is None:
            means = _mean_features(groups, features)
        unit = means / np.maximum(np.linalg.norm(means, axis=1, keepdims=True), 1e-9)

    mid = [np.median(pts[g, :2], axis=0) for g in groups]
    box = [(lo3[i, :2] - voxel / 2, hi3[i, :2] + voxel / 2) for i in range(len(groups))]

    def inside(i: int, j: int) -> bool:  # i's middle within j's outline
        return bool(np.all(mid[i] >= box[j][0]) and np.all(mid[i] <= box[j][1]))

    def stacked(i: int, j: int) -> bool:  # i starts below j
        gap = lo[j] - hi[i] - voxel  # empty metres between them (< 0: they interleave)
        if lo[i] > lo[j] or gap > max_gap + 1e-6:
            return False
        # Over one place: they share columns, and one's middle lies within the other's
        # outline (a table top over its legs shares only the legs' columns).
        both = _common(cols(i), cols(j))
        if len(both) == 0 or not (inside(i, j) or inside(j, i)):
            return False
        zs = np.arange(hi[i] + voxel, lo[j] - voxel / 2, voxel)  # none if touching
        a, b = both >> 32, (both & 0xFFFFFFFF).astype(np.uint32).astype(np.int32)
        probe = np.stack([np.repeat((a + 0.5) * voxel, len(zs)),
                          np.repeat((b + 0.5) * voxel, len(zs)),
                          np.tile(zs, len(both))], axis=1).astype(np.float64).reshape(-1, 3)
        return len(probe) == 0 or not bool(occupied(probe).any())

    def touching(i: int, j: int) -> bool:
        return (thin[i] or thin[j]) and bool(np.all(lo3[i] - eps - 1e-9 <= hi3[j])) \
            and bool(np.all(lo3[j] - eps - 1e-9 <= hi3[i])) \
            and tree(i).count_neighbors(tree(j), eps) > 0

    def beside(i: int, j: int) -> bool:
        if clear is None or hidden_gap is None:
            return False
        z0, z1 = max(lo[i], lo[j]), min(hi[i], hi[j])
        if z1 < z0 - voxel / 2:  # not at one height
            return False
        gap = np.maximum(np.maximum(lo3[i, :2], lo3[j, :2]) - np.minimum(hi3[i, :2], hi3[j, :2]),
                         0.0)
        if float(np.linalg.norm(gap)) > hidden_gap + voxel:
            return False
        # The line between their nearest points (the wheel's face to the body's side,
        # through the wheel): hidden all along it at the height they share.
        if len(groups[i]) > len(groups[j]):
            i, j = j, i
        a = pts[groups[i], :2]
        a = a[np.linspace(0, len(a) - 1, min(len(a), 4096)).astype(np.intp)]
        d, k = plan_tree(j).query(a, distance_upper_bound=hidden_gap + 1e-9)
        m = int(np.argmin(d))
        if not np.isfinite(d[m]):
            return False

        def hidden(s: NDArray[np.float64], e: NDArray[np.float64]) -> bool:
            n = max(int(np.ceil(float(np.linalg.norm(e - s)) / (voxel / 2))), 1)
            line = s + (np.arange(n + 1) / n)[:, None] * (e - s)
            return not bool(clear(line, z0, max(z1, z0)).any())

        # A face seen alone (one voxel thick in plan) bounds what lies hidden behind it;
        # two bodies each seen whole (two crates a hand apart along a wall, the gap
        # between them in shadow) are two unless their middles, too, see only hidden
        # space between them.
        return hidden(a[m], pts[groups[j][k[m]], :2]) and (
            thin[i] or thin[j] or hidden(mid[i], mid[j]))

    # Only pairs that can be stacked (their columns overlap), touching or beside (their
    # boxes lie within eps, or the hidden gap) and may be alike are tested one by one
    # (with the tests as written, so the pairs are those a test of every pair finds).
    cmin, cmax = np.floor(lo3[:, :2] / voxel), np.floor(hi3[:, :2] / voxel)
    found: list[tuple[int, int]] = []
    reach = eps if clear is None or hidden_gap is None else max(eps, hidden_gap)
    for a in range(0, len(groups), 512):  # (512, g) at a time: bounded memory
        b = min(a + 512, len(groups))
        over = np.all((cmin[a:b, None] <= cmax[None]) & (cmin[None] <= cmax[a:b, None]), axis=2)
        near = np.all((lo3[a:b, None] - reach - 1e-9 <= hi3[None])
                      & (lo3[None] - reach - 1e-9 <= hi3[a:b, None]), axis=2)
        maybe = over | near
        if unit is not None:
            maybe &= (unit[a:b] @ unit.T) >= split_cosine - 1e-4
        maybe[np.arange(b - a), np.arange(a, b)] = False
        found += [(int(i) + a, int(j)) for i, j in zip(*np.nonzero(maybe), strict=True)]
    fi, fj = np.array(found, np.intp).reshape(-1, 2).T
    may = _may_join(fi, fj, lo3, hi3, np.array(thin, bool), voxel, max_gap, eps,
                    None if clear is None else hidden_gap)
    alike = [(i, j) for i, j in zip(fi[may].tolist(), fj[may].tolist(), strict=True)
             if unit is None or float(unit[i] @ unit[j]) >= split_cosine]
    pairs = np.array([(i, j) for i, j in alike if stacked(i, j)
                      or (i < j and (touching(i, j) or beside(i, j)))], np.intp).reshape(-1, 2)
    lab = _label_pairs(pairs, len(groups))
    return [np.concatenate([g for g, k in zip(groups, lab, strict=True) if k == c])
            for c in dict.fromkeys(lab.tolist())]


def _may_join(i: NDArray[np.intp], j: NDArray[np.intp], lo3: NDArray[np.float64],
              hi3: NDArray[np.float64], thin: NDArray[np.bool_], voxel: float, max_gap: float,
              eps: float, hidden_gap: float | None) -> NDArray[np.bool_]:
    """Which pairs ``(i[k], j[k])`` of :func:`_join_parts`'s groups pass the box tests
    that open its ``stacked``, ``touching`` and ``beside`` (the same comparisons, on
    every pair at once, ``beside``'s norm with a hair of slack): only those are tested
    one by one, so a pair that no test can join costs no Python calls."""
    lo, hi = lo3[:, 2], hi3[:, 2]
    stack = (lo[i] <= lo[j]) & (lo[j] - hi[i] - voxel <= max_gap + 1e-6)
    touch = (thin[i] | thin[j]) & np.all(lo3[i] - eps - 1e-9 <= hi3[j], axis=1) \
        & np.all(lo3[j] - eps - 1e-9 <= hi3[i], axis=1)
    side = np.zeros(len(i), bool)
    if hidden_gap is not None:
        z0, z1 = np.maximum(lo[i], lo[j]), np.minimum(hi[i], hi[j])
        gap = np.maximum(np.maximum(lo3[i, :2], lo3[j, :2]) - np.minimum(hi3[i, :2], hi3[j, :2]),
                         0.0)
        # slack: ``beside`` takes the norm of one pair's gap (a dot, maybe fused)
        side = (z1 >= z0 - voxel / 2) \
            & (np.linalg.norm(gap, axis=1) <= hidden_gap + voxel + 1e-9)
    return np.asarray(stack | ((i < j) & (touch | side)), bool)


def _gather_sparse(groups: list[NDArray[np.intp]], labels: NDArray[np.intp],
                   pts: NDArray[np.float64], weight: NDArray[np.float64],
                   kap: NDArray[np.float64],
                   features: NDArray[np.floating] | RowFeatures | None, eps: float,
                   min_samples: int, min_part: int, split_cosine: float, voxel: float,
                   lattice: _Lattice | None = None, own_margin: float = 0.1
                   ) -> tuple[list[NDArray[np.intp]], NDArray[np.float32] | None]:
    """DBSCAN's groups, with its noise gathered into the surfaces it samples, and the
    mean feature of each group (None without ``features``). ``lattice``: the points'
    lattice at DBSCAN's eps, whose keys serve this ``eps`` too.

    A surface far from every viewpoint (a river bank 20 m off, a fence's rails) is hit
    by a pixel or two a voxel, and its voxels, each in one ray's footprint, come with
    gaps of a voxel between rows: none is a DBSCAN core, or a few are, and it falls
    apart into dozens of specks. A gap of an unseen voxel in such a sampling separates
    nothing. So the noise is joined across gaps up to ``eps`` into parts; a part with
    at least ``min_part`` voxels and ``min_samples`` of weight (the weights DBSCAN
    counted) is joined to every group or part within ``eps`` of it whose mean
    feature is as alike as a feature split requires to keep two together, unless that
    one is more confident than the part by ``own_margin``: an alarm clock seen well on
    a nightstand, beside the thinly seen bed its look mixed into, stays the clock.
    A part joined to no group stays noise (a DBSCAN core is the evidence that
    something is there; this only extends what it found). Well-seen objects (DBSCAN's
    groups) are never joined to each other here except through such a part, so two
    crates a gap apart stay two; specks of noise stay noise."""
    noise = np.flatnonzero(labels < 0)
    if len(noise) < min_part:
        return groups, None if features is None else _mean_features(groups, features)
    lattice = lattice.within(eps) if lattice is not None else _Lattice.of(pts, eps, voxel)
    lab = _components(pts[noise], eps, None if lattice is None else lattice.subset(noise))
    # A component of noise can run through things of several kinds (a fence into the
    # hedge beside it): split by features as a cluster is, pieces coherent at ``eps``.
    parts = [q for p in _groups(lab)
             if len(p) >= min_part and float(weight[noise[p]].sum()) >= min_samples
             for q in (_split_by_features(noise[p], pts, features, eps, split_cosine, min_part,
                                          lattice=lattice)
                       if features is not None else [noise[p]])
             if float(weight[q].sum()) >= min_samples]
    if not parts:
        return groups, None if features is None else _mean_features(groups, features)
    from scipy.spatial import cKDTree

    every = groups + parts
    lo = np.array([pts[g].min(axis=0) for g in every])
    hi = np.array([pts[g].max(axis=0) for g in every])
    unit = means = None
    if features is not None:
        means = _mean_features(every, features)
        unit = means / np.maximum(np.linalg.norm(means, axis=1, keepdims=True), 1e-9)
    trees: dict[int, cKDTree] = {}

    def tree(i: int) -> cKDTree:
        if i not in trees:
            trees[i] = cKDTree(pts[every[i]])
        return trees[i]

    # On the lattice, every pair of a part and a group or part whose voxels touch, in one
    # sweep of the keys per offset (what a tree search per pair finds: a lawn's pieces
    # made thousands of pairs, and a tree over one of 200,000 voxels took 0.1 s).
    touching = None if lattice is None else _touching(every, lattice, len(pts), len(groups))

    def touch(i: int, k: int) -> bool:  # some voxel of one within eps of one of the other
        if touching is None:
            return bool(tree(i).count_neighbors(tree(k), eps) > 0)
        return (min(i, k), max(i, k)) in touching

    conf = np.array([float(kap[g].mean()) for g in every])
    pairs: list[tuple[int, int]] = []
    for a in range(len(groups), len(every), 512):  # (512, all) at a time: bounded memory
        b = min(a + 512, len(every))
        near = np.all((lo[a:b, None] - eps - 1e-9 <= hi[None])
                      & (lo[None] - eps - 1e-9 <= hi[a:b, None]), axis=2)
        near &= conf[None] <= conf[a:b, None] + own_margin
        if unit is not None:
            near &= (unit[a:b] @ unit.T) >= split_cosine
        near[np.arange(b - a), np.arange(a, b)] = False
        pairs += [(i + a, int(k)) for i, k in zip(*np.nonzero(near), strict=True)
                  if touch(i + a, int(k))]
    joined = _label_pairs(np.array(pairs, np.intp).reshape(-1, 2), len(every))
    out, out_means = [], []
    for c in dict.fromkeys(joined.tolist()):
        members = np.flatnonzero(joined == c)
        if members[0] >= len(groups):  # noise joined to no group: still noise
            continue
        out.append(np.sort(np.concatenate([every[k] for k in members])) if len(members) > 1
                   else every[members[0]])
        if means is not None:  # the mean of a union: its parts' means, by their sizes
            n = np.array([len(every[k]) for k in members], np.float64)
            out_means.append(means[members[0]] if len(members) == 1 else
                             (n @ means[members].astype(np.float64) / n.sum()).astype(np.float32))
    if means is None:
        return out, None
    return out, np.stack(out_means) if out_means else np.zeros((0, means.shape[1]), np.float32)


def _touching(every: list[NDArray[np.intp]], lattice: _Lattice, n: int, least: int
              ) -> set[tuple[int, int]] | None:
    """The pairs ``(a, b)``, ``a < b``, ``b >= least``, of the disjoint groups ``every``
    (indices into the ``n`` points of ``lattice``) with voxels neighbours on it (None
    where the kernel declines)."""
    from clue.mapping.kernels import lattice_owner_pairs

    owner = np.full(n, -1, np.intp)
    owner[np.concatenate(every)] = np.repeat(np.arange(len(every)), [len(g) for g in every])
    pairs = lattice_owner_pairs(lattice.keys, lattice.deltas, owner, least)
    return None if pairs is None else {(int(a), int(b)) for a, b in pairs.tolist()}


def _mean_features(groups: list[NDArray[np.intp]],
                   features: NDArray[np.floating] | RowFeatures) -> NDArray[np.float32]:
    """The mean feature of each group, ``(len(groups), d)``."""
    if not groups:
        return np.zeros((0, 0), np.float32)
    return np.stack([features.mean(g) if isinstance(features, RowFeatures)
                     else np.asarray(features[g], np.float32).mean(axis=0) for g in groups])


def _common(a: NDArray[np.int64], b: NDArray[np.int64]) -> NDArray[np.int64]:
    """The values in both of two sorted arrays of unique values, sorted: the smaller
    looked up in the larger (``np.intersect1d`` sorts both together on every call, and
    a lawn's columns number hundreds of thousands)."""
    if len(a) > len(b):
        a, b = b, a
    if len(a) == 0:
        return a
    pos = np.minimum(np.searchsorted(b, a), len(b) - 1)
    return a[b[pos] == a]


def _absorb_fragments(groups: list[NDArray[np.intp]], pts: NDArray[np.float64],
                      kap: NDArray[np.float64], voxel: float = 0.1,
                      own_margin: float = 0.1) -> list[NDArray[np.intp]]:
    """A small group lying inside a much larger one's box is a fragment of it (a patch
    of the desk top where a laptop's features mixed in), not an object of its own; so
    is one lying only in the floor's layer of voxels under such a group's footprint
    (the floor around a cabinet's base, where its features mixed with the floor's and a
    feature split cut them off). Such a patch is less like the query than its host; a
    small group more confident than the large one by ``own_margin`` is the queried
    thing lying on a look-alike (a cutting board on a prep table), and stays apart."""
    groups = sorted(groups, key=len, reverse=True)
    mean_k = np.array([float(kap[g].mean()) for g in groups])
    size = np.array([len(g) for g in groups])
    lo = np.array([pts[g].min(axis=0) - 0.05 for g in groups]).reshape(-1, 3)
    hi = np.array([pts[g].max(axis=0) + 0.05 for g in groups]).reshape(-1, 3)
    keep: list[list[NDArray[np.intp]]] = []
    owner: list[int] = []

    for i, g in enumerate(groups):
        c = np.median(pts[g], axis=0)
        floor = bool(pts[g][:, 2].max() < voxel)
        k = np.asarray(owner, np.intp)
        if floor:  # under the host: its footprint (a voxel of slack), down to the floor
            inside = (np.all(c[:2] >= lo[k, :2] - voxel, axis=1)
                      & np.all(c[:2] <= hi[k, :2] + voxel, axis=1) & (lo[k, 2] <= 2.5 * voxel))
        else:
            inside = np.all(c >= lo[k], axis=1) & np.all(c <= hi[k], axis=1)
        fits = np.flatnonzero((len(g) * 3 < size[k]) & inside
                              & (mean_k[i] <= mean_k[k] + own_margin))
        if len(fits) == 0:
            keep.append([g])
            owner.append(i)
        else:
            keep[int(fits[0])].append(g)
    return [np.concatenate(parts) if len(parts) > 1 else parts[0] for parts in keep]


def _split_by_features(idx: NDArray[np.intp], pts: NDArray[np.float64],
                       features: NDArray[np.floating] | RowFeatures, eps: float,
                       split_cosine: float,
                       min_part: int, depth: int = 0, lattice: _Lattice | None = None,
                       unit: NDArray[np.float32] | None = None) -> list[NDArray[np.intp]]:
    """``idx`` as one group, or split where its features fall into two clear kinds.

    A group of more than :data:`_SPLIT_SAMPLE` voxels (a lawn retained for "lawn
    mower") finds its two kinds on that many of them, evenly spread, and sorts the rest
    by which kind's mean they are nearer (:meth:`RowFeatures.cosines`): a million
    feature rows are never read at once. ``unit``: the unit features of ``idx``, where
    known (a part's, from the split it came from: its rows are not decoded again)."""
    if len(idx) < 2 * min_part or depth >= 3:
        return [idx]
    sampled = len(idx) > _SPLIT_SAMPLE and isinstance(features, RowFeatures)
    sub = idx[np.linspace(0, len(idx) - 1, _SPLIT_SAMPLE).astype(np.intp)] if sampled else idx
    if unit is not None and not sampled:
        f = unit  # each row normalised on its own: the same as decoding it again
    else:
        f = np.asarray(features[sub], np.float32)
        f = f / np.maximum(np.linalg.norm(f, axis=1, keepdims=True), 1e-6)
    kinds = _two_kinds(f)
    if kinds is None:
        return [idx]
    ca, cb, side = kinds
    na, nb = np.linalg.norm(ca), np.linalg.norm(cb)
    cos = float(ca @ cb) / max(float(na * nb), 1e-9)
    if sampled:  # nearer to cb's direction than to ca's, for every voxel of the group
        assert isinstance(features, RowFeatures)
        side = features.cosines(idx, cb - ca)[0] > 0
    if min(int(side.sum()), int((~side).sum())) < min_part or cos >= split_cosine:
        return [idx]
    # Each kind must also be made of places of its own (two toolboxes on a workbench),
    # not noise sprinkled through one object: most of its voxels lie in connected
    # pieces of at least ``min_part`` voxels. Crumbs left between the pieces are dropped.
    out: list[NDArray[np.intp]] = []
    for kind in (~side, side):
        part = idx[kind]
        lab = _components(pts[part], eps, None if lattice is None else lattice.subset(part))
        pieces = _groups(lab)
        sizes = np.array([len(p) for p in pieces])
        big = np.flatnonzero(sizes >= min_part)
        if sizes[big].sum() < 0.7 * len(part):
            return [idx]
        known = None if sampled else f[kind]  # f holds every row of idx
        for k in big:
            out += _split_by_features(part[pieces[k]], pts, features, eps, split_cosine,
                                      min_part, depth + 1, lattice,
                                      None if known is None else known[pieces[k]])
    return out


def _components(pts: NDArray[np.float64], eps: float, lattice: _Lattice | None = None
                ) -> NDArray[np.intp]:
    """Connected-component label of each point, neighbours within ``eps``."""
    from scipy.spatial import cKDTree

    if lattice is not None:
        from clue.mapping.kernels import lattice_labels

        labels = lattice_labels(lattice.keys, lattice.deltas, None, 0.0)
        if labels is not None:
            return labels

    return _label_pairs(cKDTree(pts).query_pairs(eps, output_type="ndarray"), len(pts))


def _label_pairs(pairs: NDArray[np.intp], n: int) -> NDArray[np.intp]:
    """Connected-component label of each of ``n`` nodes joined by ``pairs`` (k, 2)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    adj = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, lab = connected_components(adj, directed=False)
    return np.asarray(lab, np.intp)


def _describe(g: NDArray[np.intp], pts: NDArray[np.float64], kap: NDArray[np.float64],
              w: NDArray[np.float64], rows: NDArray[np.intp], sample: int | None = None
              ) -> Cluster:
    """``g`` as a cluster; with ``sample``, a group larger than that has its focus and
    extent read from that many of its voxels, evenly spread."""
    p, k, wt = pts[g], kap[g], w[g]
    # Confidence-weighted centroid: voxels where a patch bled onto the wall or floor
    # behind an object are retained with lower confidence, and pull the centre less.
    cw = np.square(k) * wt
    cen = (p * cw[:, None]).sum(axis=0) / max(cw.sum(), 1e-12)
    size, mean_k, weight = len(g), float(k.mean()), float(wt.sum())
    if sample is not None and len(g) > sample:
        pick = np.linspace(0, len(g) - 1, sample).astype(np.intp)
        p, k, wt, cw = p[pick], k[pick], wt[pick], cw[pick]
    # Focus: among the most confident half, a well-seen voxel near their weighted
    # median, so it sits on the object itself: on a solid part of it, not on a voxel
    # that a thin rail only grazes (a marker there would land on the wall behind).
    conf = k >= np.quantile(k, 0.5)
    cand = p[conf]
    med = np.array([_weighted_median(cand[:, i], cw[conf]) for i in range(3)])
    near = np.linalg.norm(cand - med, axis=1)
    focus = cand[int(np.argmax(wt[conf] * np.square(k[conf]) / (1.0 + near / 0.15)))]
    lo = np.quantile(p, 0.03, axis=0) if len(p) > 10 else p.min(axis=0)
    hi = np.quantile(p, 0.97, axis=0) if len(p) > 10 else p.max(axis=0)
    ext = hi - lo + 0.1  # voxel centres: add one voxel of thickness
    return Cluster(centroid=(float(cen[0]), float(cen[1]), float(cen[2])), size=size,
                   confidence=mean_k, rows=rows[g],
                   focus=(float(focus[0]), float(focus[1]), float(focus[2])),
                   extent=(float(ext[0]), float(ext[1]), float(ext[2])),
                   base_z=float(max(lo[2] - 0.05, 0.0)), top_z=float(hi[2] + 0.05),
                   weight=weight)


def _weighted_median(v: NDArray[np.float64], w: NDArray[np.float64]) -> float:
    order = np.argsort(v)
    cum = np.cumsum(w[order])
    return float(v[order][int(np.searchsorted(cum, cum[-1] / 2))])


def relevant_voxels(vmap: VoxelMap, text: NDArray[np.floating], config: QueryConfig
                    ) -> tuple[NDArray[np.float32], NDArray[np.intp]]:
    """Confidence of every voxel and the rows above the threshold (the query minus
    clustering). When the map keeps its voxels' products with the background concepts
    (``text[1:]`` are among its probes), only the concept's are computed."""
    if vmap.codec is not None:
        kappa = compressed_confidence(vmap, text, config.temperature)
        return kappa, np.flatnonzero(kappa > config.threshold)
    cols = vmap.probe_columns(text[1:]) if len(text) > 1 else None
    if cols is not None:
        kappa = probe_confidence(vmap, text, cols, config.temperature)
    else:
        kappa = confidence(_exact_features(vmap), vmap.inv_norm, text, config.temperature)
    return kappa, np.flatnonzero(kappa > config.threshold)


def query_map(vmap: VoxelMap, concept: str, text: NDArray[np.floating],
              config: QueryConfig,
              clear: Callable[[NDArray[np.float64], float, float], NDArray[np.bool_]]
              | None = None) -> QueryResult:
    """The whole §4.3 query: ``text`` holds the embeddings of
    :func:`query_texts` (the concept first, then its background concepts). ``clear``
    says where the map's rays passed free between two heights
    (:meth:`~clue.mapping.occupancy.OccupancyMap.seen_clear_between`), for joining
    the sides of one thing (:func:`_join_parts`)."""
    kappa, retained = relevant_voxels(vmap, text, config)
    clusters = cluster_voxels(vmap.centers(retained), kappa[retained], retained, config.eps,
                              config.min_samples, hits=vmap.hits[retained],
                              hits_full=config.hits_full, features=RowFeatures(vmap, retained),
                              split_cosine=config.split_cosine, min_part=config.min_part,
                              occupied=lambda p: vmap.rows_of(
                                  np.floor(p / vmap.voxel_size).astype(np.int64)) >= 0,
                              stack_gap=config.stack_gap, voxel_size=vmap.voxel_size,
                              sparse_eps=config.sparse_eps, clear=clear,
                              hidden_gap=config.hidden_gap, coarse_above=config.coarse_above)
    return QueryResult(concept=concept, confidence=kappa, retained=retained, clusters=clusters)


def query_texts(concept: str, config: QueryConfig) -> list[str]:
    """The strings a query embeds: the concept first, then its background concepts."""
    return [concept, *config.backgrounds_for(concept)]
