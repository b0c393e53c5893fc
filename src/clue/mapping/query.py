"""Map query as in the paper's §4.3: cosine similarity, softmax against background
concepts, threshold, DBSCAN.

The similarity pass is the hot loop of grounding (every voxel, every query), so it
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
_CHUNK = 1 << 18  # voxels per matmul; bounds the temporaries on large maps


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
    eps: float = 0.25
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


def similarities(features: NDArray[np.float16], inv_norm: NDArray[np.float32],
                 text: NDArray[np.floating]) -> NDArray[np.float32]:
    """Cosine similarity of every voxel to every text embedding, ``(k, n)``."""
    q = np.asarray(text, np.float32)
    q = q / np.maximum(np.linalg.norm(q, axis=1, keepdims=True), 1e-12)
    qt = torch.from_numpy(q.astype(np.float16))
    f = torch.from_numpy(np.ascontiguousarray(features))
    n = len(features)
    out = torch.empty((len(q), n), dtype=torch.float32)
    with torch.inference_mode():
        for i in range(0, n, _CHUNK):
            out[:, i:i + _CHUNK] = qt @ f[i:i + _CHUNK].T
        out *= torch.from_numpy(np.ascontiguousarray(inv_norm, np.float32))
    return out.numpy()


def confidence(sims: NDArray[np.float32], temperature: float) -> NDArray[np.float32]:
    """kappa_j = e^(s_j/T) / (e^(s_j/T) + sum_b e^(s_bj/T)); row 0 is the concept,
    the other rows the background concepts."""
    if temperature <= 0:
        raise ValueError("temperature must be > 0")
    s = torch.from_numpy(sims)
    with torch.inference_mode():
        # Written as 1 / (1 + sum_b e^((s_b - s)/T)): no overflow for small T.
        z = ((s[1:] - s[:1]) / temperature).clamp_(max=80.0).exp_().sum(dim=0)
        kappa = (1.0 / (1.0 + z)).to(torch.float32)
    return kappa.numpy()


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
    sums = np.stack([np.bincount(lab, weights=pts[:, i], minlength=m) for i in range(3)], 1)
    cen = sums / size[:, None]
    conf = np.bincount(lab, weights=kap, minlength=m) / size
    order = np.argsort(-conf, kind="stable")
    members = np.argsort(lab, kind="stable")
    starts = np.concatenate([[0], np.cumsum(size)])
    return [Cluster(centroid=(float(cen[c, 0]), float(cen[c, 1]), float(cen[c, 2])),
                    size=int(size[c]), confidence=float(conf[c]),
                    rows=rws[members[starts[c]:starts[c + 1]]])
            for c in order]


def query_map(vmap: VoxelMap, concept: str, text: NDArray[np.floating],
              config: QueryConfig) -> QueryResult:
    """The whole §4.3 query: ``text`` holds the embeddings of
    :func:`query_texts` (the concept first, then its background concepts)."""
    kappa = confidence(similarities(vmap.features, vmap.inv_norm, text), config.temperature)
    retained = np.flatnonzero(kappa > config.threshold)
    clusters = cluster_voxels(vmap.centers(retained), kappa[retained], retained, config.eps,
                              config.min_samples)
    return QueryResult(concept=concept, confidence=kappa, retained=retained, clusters=clusters)


def query_texts(concept: str, config: QueryConfig) -> list[str]:
    """The strings a query embeds: the concept first, then its background concepts."""
    return [concept, *config.backgrounds_for(concept)]
