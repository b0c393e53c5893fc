"""Performance figures of the map and grounding (a section of ``clue bench perf``).

Synthetic inputs keep the figures about the map alone: ray-cast RGB-D frames and
instance masks of a furnished box room, encoded by the simulated encoder and fused
(the encoder is also timed on its own, and so is the CLIP encoder on a tiny random
model: the cost of its resize, normalisation and upsampling around the network), and
synthetic maps of 10^5 / 10^6 voxels for
the query. Times are medians over repeats
after a warm-up.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap
from clue.mapping.query import QueryConfig, cluster_voxels, relevant_voxels
from clue.mapping.voxel_map import VoxelMap
from clue.planning.tour import brute_force_tour, plan_tour
from clue.types import Frame, Intrinsics

DIM = 384
_ROOM = (0.0, 0.0, 8.0, 6.0, 2.6)  # xmin, ymin, xmax, ymax, height
_BOXES = np.array([[1.0, 1.0, 0.0, 1.8, 1.6, 0.9], [5.0, 0.5, 0.0, 6.5, 1.2, 0.75],
                   [3.5, 4.0, 0.0, 4.1, 4.6, 1.1], [6.8, 4.2, 0.0, 7.6, 5.6, 1.8]])


def _median_ms(fn: Callable[[], object], repeats: int) -> float:
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def _camera(x: float, y: float, yaw: float, z: float = 1.0) -> NDArray[np.float64]:
    c, s = np.cos(yaw), np.sin(yaw)
    t = np.eye(4)
    t[:3, :3] = [[s, 0, c], [-c, 0, s], [0, -1, 0]]  # optical x right, y down, z forward
    t[:3, 3] = [x, y, z]
    return t


def room_frame(cam_to_world: NDArray[np.float64], width: int = 320,
               height: int = 240) -> Frame:
    """Ray-cast depth and instance ids (0 floor/ceiling, 1 wall, 2+ boxes) of the room."""
    k = Intrinsics.from_fov(width, height, 90.0)
    vs, us = np.mgrid[0:height, 0:width]
    d_cam = np.stack([(us - k.cx) / k.fx, (vs - k.cy) / k.fy, np.ones((height, width))], -1)
    d = d_cam.reshape(-1, 3) @ cam_to_world[:3, :3].T
    o = cam_to_world[:3, 3]
    x0, y0, x1, y1, zh = _ROOM
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        # Leaving the room: the nearest positive exit over the three slabs.
        lo, hi = (np.array([x0, y0, 0.0]) - o) * inv, (np.array([x1, y1, zh]) - o) * inv
        t_room = np.maximum(lo, hi).min(axis=1)
        floor_or_ceiling = np.argmin(np.maximum(lo, hi), axis=1) == 2
        t_best = t_room
        inst = np.where(floor_or_ceiling, 0, 1)
        for i, b in enumerate(_BOXES):  # four boxes: entering each box (slab method)
            blo, bhi = (b[:3] - o) * inv, (b[3:] - o) * inv
            t_in = np.minimum(blo, bhi).max(axis=1)
            t_out = np.maximum(blo, bhi).min(axis=1)
            hit = (t_in <= t_out) & (t_in > 0) & (t_in < t_best)
            t_best = np.where(hit, t_in, t_best)
            inst = np.where(hit, 2 + i, inst)
    depth = t_best.reshape(height, width).astype(np.float32)  # z-depth: d_cam z = 1
    return Frame(rgb=np.zeros((height, width, 3), np.uint8), depth=depth, intrinsics=k,
                 cam_to_world=cam_to_world, instance=inst.reshape(height, width).astype(np.int32))


class _Appearances:
    """Appearance texts for the room's instance ids (floor, wall, four boxes)."""

    @property
    def instance_appearance(self) -> list[str]:
        return ["grey concrete floor", "white painted wall", "wooden table",
                "blue plastic barrel", "red metal toolbox", "tall metal shelving unit"]


def _synthetic_map(n: int, rng: np.random.Generator) -> VoxelMap:
    """``n`` voxels with random float16 features, drawn from a bank of random vectors
    (drawing 384 million normals would take longer than everything measured)."""
    side = int(np.ceil(n ** (1 / 3)))
    idx = np.arange(n)
    coords = np.stack([idx % side, (idx // side) % side, idx // (side * side)], 1)
    bank = rng.standard_normal((4096, DIM), dtype=np.float32).astype(np.float16)
    feats = bank[rng.integers(0, len(bank), n)]
    return VoxelMap.from_arrays(DIM, 0.1, coords, feats, np.ones(n, np.float32))


def _synthetic_compressed(n: int, rng: np.random.Generator, k: int = 32) -> VoxelMap:
    """``n`` voxels as a compressed map read from a file holds them (codes of segments
    of :data:`~clue.mapping.codec.SEGMENT` voxels, random codebooks, 4 probes): the query
    kernel's cost does not depend on what the codes say."""
    from clue.mapping.codec import SEGMENT
    from clue.mapping.voxel_map import pack_keys

    side = int(np.ceil(n ** (1 / 3)))
    idx = np.arange(n)
    coords = np.stack([idx % side, (idx // side) % side, idx // (side * side)], 1)
    keys = np.sort(pack_keys(coords))
    n_seg = -(-n // SEGMENT)
    bases = np.linalg.qr(rng.standard_normal((DIM, k)))[0].T.astype(np.float16)
    arrays: dict[str, NDArray[Any]] = {
              "keys": keys, "codes": rng.integers(-127, 128, (n, k), dtype=np.int8),
              "segments": (idx // SEGMENT).astype(np.uint16),
              "hits": np.ones(n, np.float32), "inv_norm": np.ones(n, np.float32),
              "probe_cosines": rng.uniform(-0.5, 0.5, (4, n)).astype(np.float16),
              "probes": rng.standard_normal((4, DIM)).astype(np.float32),
              "codec_means": rng.standard_normal((n_seg, DIM)).astype(np.float32) * 0.05,
              "codec_bases": np.repeat(bases[None], n_seg, axis=0),
              "codec_scales": np.full((n_seg, k), 0.01, np.float32)}
    return VoxelMap.from_compressed(DIM, 0.1, arrays)


def _fusion_fps(frames: list[Frame], repeats: int) -> float:
    """Frames per second through encoder and fusion (``LanguageMap.add_frame``), into a
    map that keeps its products with the background concepts, as a map does once it
    has been queried."""
    rates = []
    for _ in range(repeats):
        lmap = LanguageMap(SimEncoder(_Appearances()))
        lmap.voxels.set_probes(lmap.encoder.encode_text(list(lmap.query_config().background)))
        lmap.add_frame(frames[0])  # warm-up
        t0 = time.perf_counter()
        for f in frames:
            lmap.add_frame(f)
        rates.append(len(frames) / (time.perf_counter() - t0))
    return float(np.median(rates))


def encoder_perf(repeats: int = 10) -> dict[str, float | bool]:
    """The transformers CLIP encoder on one 320 x 240 frame, with a tiny random model
    written to a temporary folder (no weights are shipped or downloaded): the figure is
    the encoder's own overhead; a real ViT-B adds its forward pass."""
    import tempfile

    from clue.mapping.encoders.hf_clip import HFClipEncoder, tiny_clip

    frame = room_frame(_camera(4.0, 3.0, 0.0))
    frame.rgb[:] = np.random.default_rng(0).integers(0, 256, frame.rgb.shape, np.uint8)
    with tempfile.TemporaryDirectory(prefix="clue-tiny-clip-") as tmp:
        enc = HFClipEncoder(tiny_clip(tmp))
        ms = _median_ms(lambda: enc.encode_frame(frame), repeats)
    return {"clip_encoder_ms_320x240": round(ms, 1)}


def map_perf(repeats: int = 5) -> dict[str, float | bool]:
    rng = np.random.default_rng(0)
    out: dict[str, float | bool] = {}

    # Fusion: a walk around the room, looking around, with the default (pixel-aligned)
    # simulated encoder; the encoder is also timed on its own.
    angles = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    frames = [room_frame(_camera(4.0 + 1.5 * np.cos(a), 3.0 + 1.2 * np.sin(a), 3 * a))
              for a in angles]
    out["fusion_fps_320x240"] = round(_fusion_fps(frames, repeats), 1)
    enc = SimEncoder(_Appearances())
    out["sim_encoder_ms"] = round(_median_ms(lambda: enc.encode_frame(frames[0]), 20), 2)
    out["sim_encoder_rows"] = round(float(np.mean([len(enc.encode_frame(f).table)
                                                   for f in frames])), 1)

    # Query: similarity to concept + 4 backgrounds, softmax, threshold. The map keeps
    # its products with the backgrounds, as a LanguageMap does from its first query.
    text = rng.standard_normal((5, DIM)).astype(np.float32)
    cfg = QueryConfig()
    for n, key in ((100_000, "query_ms_100k"), (1_000_000, "query_ms_1m")):
        vmap = _synthetic_map(n, rng)
        vmap.set_probes(text[1:])

        def run(v: VoxelMap = vmap) -> object:
            return relevant_voxels(v, text, cfg)

        out[key] = round(_median_ms(run, repeats), 1)
        if n == 1_000_000:
            out["bytes_per_voxel"] = round(vmap.nbytes / len(vmap), 1)
        del vmap
    # The same query on a compressed map of 10^6 voxels, its background concepts among
    # the probes it keeps (as LanguageMap.compress sets them).
    cmap = _synthetic_compressed(1_000_000, rng)
    ctext = np.vstack([text[:1], cmap.probes])

    def query_codes(v: VoxelMap = cmap) -> object:
        return relevant_voxels(v, ctext, cfg)

    out["query_ms_1m_compressed"] = round(_median_ms(query_codes, repeats), 1)
    out["bytes_per_voxel_compressed"] = round(cmap.nbytes / len(cmap), 1)
    del cmap

    # DBSCAN on a typical retained set: 8 objects of ~200 voxels plus 200 stray voxels.
    centres = rng.uniform(0, 10, (8, 3)) * [1, 1, 0.1]
    pts = np.vstack([c + rng.normal(0, 0.15, (200, 3)) for c in centres]
                    + [rng.uniform(0, 10, (200, 3)) * [1, 1, 0.2]])
    pts = (np.floor(pts / 0.1) + 0.5) * 0.1  # on the voxel lattice
    kappa = rng.uniform(0.5, 1.0, len(pts))
    rows = np.arange(len(pts))
    out["dbscan_ms"] = round(_median_ms(
        lambda: cluster_voxels(pts, kappa, rows, cfg.eps, cfg.min_samples), repeats), 2)

    # Tour: 10 candidates; exactness against brute force on 200 instances of 2-9.
    start, ten = rng.uniform(0, 20, 2), rng.uniform(0, 20, (10, 2))
    out["tsp_ms_10"] = round(_median_ms(lambda: plan_tour(start, ten), 20), 2)
    optimal = True
    for _ in range(200):
        n = int(rng.integers(2, 10))
        s, p = rng.uniform(0, 20, 2), rng.uniform(0, 20, (n, 2))
        optimal &= abs(plan_tour(s, p).length - brute_force_tour(s, p).length) < 1e-9
    out["tsp_optimal"] = bool(optimal)
    return out
