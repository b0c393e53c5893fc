"""Map query as in the paper's §4.3: cosine similarity, softmax against background
concepts, threshold, DBSCAN.

The confidence pass is the hot loop of grounding (every voxel, every query), so it
reads the float16 features once through torch's half-precision matmul, scaled by the
map's cached inverse norms, instead of converting the map to float32.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from numpy.typing import NDArray

from clue.mapping.voxel_map import VoxelMap

DEFAULT_BACKGROUND: tuple[str, ...] = ("object", "ground", "wall", "floor")
_CHUNK = 1 << 20  # voxels per matmul; bounds the temporaries on large maps


@dataclass(frozen=True)
class QueryConfig:
    """Parameters of one query.

    ``temperature`` divides cosine similarities before the softmax: sentence
    embeddings need ~0.1, CLIP-style models ~0.01 (their 100x logit scale).
    ``threshold`` is the confidence a voxel needs to be retained; ``eps`` (metres)
    and ``min_samples`` are DBSCAN's.
    """

    background: tuple[str, ...] = DEFAULT_BACKGROUND
    temperature: float = 0.1
    threshold: float = 0.5
    eps: float = 0.35  # 3.5 voxels: bridges the holes noise leaves in one object
    min_samples: int = 4

    def backgrounds_for(self, concept: str) -> list[str]:
        """Background concepts minus the concept itself (querying "floor" against
        "floor" could never exceed 0.5)."""
        c = concept.strip().lower()
        return [b for b in self.background if b.strip().lower() != c]


@dataclass(frozen=True)
class Cluster:
    """A DBSCAN cluster of retained voxels: the paper's (x_m, y_m, n_m, kappa_m)."""

    centroid: tuple[float, float, float]
    size: int  # voxels
    confidence: float  # mean kappa over its voxels
    rows: NDArray[np.intp]  # the voxels' rows in the map


@dataclass(frozen=True)
class QueryResult:
    concept: str
    confidence: NDArray[np.float32]  # (n,) kappa of every voxel
    retained: NDArray[np.intp]  # rows with kappa > threshold
    clusters: list[Cluster]  # most confident first


def _unit_rows(text: NDArray[np.floating]) -> NDArray[np.float32]:
    q = np.atleast_2d(np.asarray(text, np.float32))
    return q / np.maximum(np.linalg.norm(q, axis=1, keepdims=True), 1e-12)


def similarities(features: NDArray[np.float16], inv_norm: NDArray[np.float32],
                 text: NDArray[np.floating]) -> NDArray[np.float32]:
    """Cosine similarity of every voxel to every text embedding, ``(k, n)``."""
    qt = torch.from_numpy(_unit_rows(text).astype(np.float16))
    f = torch.from_numpy(np.ascontiguousarray(features))
    out = torch.empty((len(qt), len(features)), dtype=torch.float32)
    with torch.inference_mode():
        for i in range(0, len(features), _CHUNK):
            out[:, i:i + _CHUNK] = qt @ f[i:i + _CHUNK].T
        out *= torch.from_numpy(np.ascontiguousarray(inv_norm, np.float32))
    return out.numpy()


def confidence(features: NDArray[np.float16], inv_norm: NDArray[np.float32],
               text: NDArray[np.floating], temperature: float) -> NDArray[np.float32]:
    """kappa_j = e^(s_j/T) / (e^(s_j/T) + sum_b e^(s_bj/T)) for every voxel j, where
    s is the cosine similarity to ``text[0]`` (the concept) and s_b to ``text[1:]``
    (the background concepts).

    Computed as 1 / (1 + sum_b e^((s_b - s)/T)): one half-precision matmul with the
    differences of the unit text vectors gives every s_b - s directly (the map is read
    once, and e^x cannot overflow into nan: a huge x gives kappa = 0, as it should).
    """
    if temperature <= 0:
        raise ValueError("temperature must be > 0")
    q = _unit_rows(text)
    n = len(features)
    if len(q) < 2:
        return np.ones(n, np.float32)  # nothing to compete with
    diff = torch.from_numpy((q[1:] - q[:1]).astype(np.float16))  # (B, d)
    f = torch.from_numpy(np.ascontiguousarray(features))
    scale = torch.from_numpy(np.ascontiguousarray(inv_norm, np.float32)) / temperature
    out = torch.empty(n, dtype=torch.float32)
    with torch.inference_mode():
        for i in range(0, n, _CHUNK):
            z = (diff @ f[i:i + _CHUNK].T).to(torch.float32)
            z.mul_(scale[i:i + _CHUNK]).exp_()
            out[i:i + _CHUNK] = z.sum(dim=0).add_(1.0).reciprocal_()
    return out.numpy()


def cluster_voxels(points: NDArray[np.floating], kappa: NDArray[np.floating],
                   rows: NDArray[np.intp], eps: float, min_samples: int) -> list[Cluster]:
    """DBSCAN over retained voxel centres; noise points form no cluster."""
    if len(points) == 0:
        return []
    from sklearn.cluster import DBSCAN

    labels = DBSCAN(eps=eps, min_samples=min_samples).fit_predict(points)
    ok = labels >= 0
    if not ok.any():
        return []
    lab, pts, kap, rws = labels[ok], np.asarray(points, np.float64)[ok], kappa[ok], rows[ok]
    m = int(lab.max()) + 1
    size = np.bincount(lab, minlength=m)
    # Confidence-weighted centroid: voxels where a patch bled onto the wall or floor
    # behind an object are retained with lower confidence, and pull the centre less.
    w = np.square(np.asarray(kap, np.float64))
    wsum = np.bincount(lab, weights=w, minlength=m)
    sums = np.stack([np.bincount(lab, weights=w * pts[:, i], minlength=m) for i in range(3)], 1)
    cen = sums / wsum[:, None]
    conf = np.bincount(lab, weights=kap, minlength=m) / size
    order = np.argsort(-conf, kind="stable")
    members = np.argsort(lab, kind="stable")
    starts = np.concatenate([[0], np.cumsum(size)])
    return [Cluster(centroid=(float(cen[c, 0]), float(cen[c, 1]), float(cen[c, 2])),
                    size=int(size[c]), confidence=float(conf[c]),
                    rows=rws[members[starts[c]:starts[c + 1]]])
            for c in order]


def relevant_voxels(vmap: VoxelMap, text: NDArray[np.floating], config: QueryConfig
                    ) -> tuple[NDArray[np.float32], NDArray[np.intp]]:
    """Confidence of every voxel and the rows above the threshold (the query minus
    clustering)."""
    kappa = confidence(vmap.features, vmap.inv_norm, text, config.temperature)
    return kappa, np.flatnonzero(kappa > config.threshold)


def query_map(vmap: VoxelMap, concept: str, text: NDArray[np.floating],
              config: QueryConfig) -> QueryResult:
    """The whole §4.3 query: ``text`` holds the embeddings of
    :func:`query_texts` (the concept first, then its background concepts)."""
    kappa, retained = relevant_voxels(vmap, text, config)
    clusters = cluster_voxels(vmap.centers(retained), kappa[retained], retained, config.eps,
                              config.min_samples)
    return QueryResult(concept=concept, confidence=kappa, retained=retained, clusters=clusters)


def query_texts(concept: str, config: QueryConfig) -> list[str]:
    """The strings a query embeds: the concept first, then its background concepts."""
    return [concept, *config.backgrounds_for(concept)]
