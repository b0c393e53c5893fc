"""The language-embedded map and grounding: fusion on known geometry, the §4.3 query
against hand-computed numbers, clustering, viewpoint snapping, files, and the whole
pipeline on the tiny simulated scene."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from clue.grounding import GroundingConfig, ground, plan_viewpoints
from clue.mapping.encoders import encoder_from_spec, make_encoder
from clue.mapping.encoders.base import FeatureImage
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap, MapFileError
from clue.mapping.occupancy import OccupancyMap
from clue.mapping.query import QueryConfig, confidence, query_map, similarities
from clue.mapping.voxel_map import VoxelMap
from clue.planning.grid import FREE, OCCUPIED, UNKNOWN, Grid2D
from clue.sentences import embed_sentences
from clue.types import Frame, Intrinsics, Pose2D

TINY = Path(__file__).parent / "data" / "tiny.yaml"
K = Intrinsics.from_fov(64, 48, 90.0)  # fx = fy = 32, 8 x 6 patches of 8 px


def _spread(feats: np.ndarray, frame: Frame) -> FeatureImage:
    """A patch grid spread over the frame's pixels (a ViT encoder's output)."""
    h, w = frame.depth.shape
    return FeatureImage.from_grid(feats, h, w)


def _looking_east(x: float = 0.0, y: float = 0.0, z: float = 1.0) -> np.ndarray:
    """Camera-to-world for a level camera facing +x (optical x right = world -y)."""
    t = np.eye(4)
    t[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    t[:3, 3] = [x, y, z]
    return t


def _wall_frame(depth: float = 2.05, y: float = 0.0) -> Frame:
    return Frame(rgb=np.zeros((K.height, K.width, 3), np.uint8),
                 depth=np.full((K.height, K.width), depth, np.float32), intrinsics=K,
                 cam_to_world=_looking_east(y=y))


def _room_frame(wall_x: float = 3.0) -> Frame:
    """Floor (z = 0) and a wall at x = ``wall_x``, ray-cast from (0, 0, 1) facing +x."""
    v = np.arange(K.height, dtype=np.float64)[:, None] * np.ones((1, K.width))
    down = (v - K.cy) / K.fy  # world -z per metre of depth
    t_floor = np.where(down > 0, 1.0 / np.maximum(down, 1e-9), np.inf)
    depth = np.minimum(t_floor, wall_x).astype(np.float32)
    return Frame(rgb=np.zeros((K.height, K.width, 3), np.uint8), depth=depth, intrinsics=K,
                 cam_to_world=_looking_east())


def _unit(i: int, d: int) -> np.ndarray:
    e = np.zeros(d, np.float32)
    e[i] = 1.0
    return e


@pytest.fixture(scope="session")
def sentences() -> None:
    """Load the sentence model once for the session (~5 s)."""
    embed_sentences(["warm-up"])


# --------------------------------------------------------------------------- fusion


def test_flat_wall_fuses_into_one_voxel_layer_with_patch_features() -> None:
    d = 8
    feats = np.zeros((6, 8, d), np.float32)
    feats[:, :4] = _unit(0, d)  # left half of the image ...
    feats[:, 4:] = _unit(1, d)  # ... right half
    m = VoxelMap(d, voxel_size=0.1)
    # The image's centre column falls in the middle of the voxel column 0 < y < 0.1.
    wall = _wall_frame(2.05, y=0.05)
    stats = m.integrate(wall, _spread(feats, wall))
    assert stats.points == K.width * K.height and float(m.hits.sum()) == K.width * K.height
    # x = 2.05 everywhere: one layer of voxels at index 20 (2.0..2.1 m).
    assert set(m.coords[:, 0].tolist()) == {20}
    # Extent: +-2.05 m across (hfov 90°), z = 1 +- 2.05 * 24/32.
    c = m.centers()
    assert c[:, 1].min() > -2.15 and c[:, 1].max() < 2.25
    assert c[:, 2].min() > 1 - 1.6 and c[:, 2].max() < 1 + 1.6
    # Image left is world +y: those voxels carry the left patches' feature, exactly.
    f = m.features.astype(np.float32)
    left, right = c[:, 1] > 0.1, c[:, 1] < 0.0
    assert np.allclose(f[left], _unit(0, d)) and np.allclose(f[right], _unit(1, d))
    # Voxels straddling the centre column mix both, weighted by their pixels.
    mid = ~left & ~right
    assert mid.sum() == len(set(m.coords[mid, 2].tolist()))  # one per voxel row
    assert np.allclose(f[mid].sum(axis=1), 1.0, atol=1e-3)
    assert (f[mid, 0] > 0.2).all() and (f[mid, 1] > 0.2).all()


def test_running_mean_is_weighted_by_hits_and_stride_subsamples() -> None:
    d = 4
    a = _spread(np.broadcast_to(_unit(0, d), (6, 8, d)).copy(), _wall_frame())
    b = _spread(np.broadcast_to(_unit(1, d), (6, 8, d)).copy(), _wall_frame())
    m = VoxelMap(d)
    m.integrate(_wall_frame(), a)
    hits = m.hits.copy()
    m.integrate(_wall_frame(), b)  # same pixels again: equal weights
    assert np.allclose(m.hits, 2 * hits)
    assert np.allclose(m.features.astype(np.float32), [0.5, 0.5, 0, 0], atol=1e-3)
    m.integrate(_wall_frame(), b)
    m.integrate(_wall_frame(), b)  # now 1 part a, 3 parts b
    assert np.allclose(m.features.astype(np.float32), [0.25, 0.75, 0, 0], atol=1e-3)
    # A partial view updates only the voxels it sees.
    part = _wall_frame()
    part.depth[:, K.width // 2:] = 0
    before = m.features.copy()
    m.integrate(part, a)
    changed = np.any(m.features != before, axis=1)
    assert changed.any() and not changed.all()
    assert (m.centers()[changed, 1] > -0.15).all()  # only the left (world +y) side
    s = VoxelMap(d, stride=2)
    assert s.integrate(_wall_frame(), a).points == (K.width // 2) * (K.height // 2)
    assert 4 * len(s) >= len(m) * 0.9  # still covers the wall  (fewer pixels per voxel)


def test_vectorised_fusion_matches_a_per_pixel_reference() -> None:
    """Random depths, a feature grid that does not divide the image, two frames from
    different poses: every voxel equals the plain per-pixel mean."""
    rng = np.random.default_rng(5)
    k = Intrinsics.from_fov(16, 12, 90.0)
    d, vs = 6, 0.25
    m = VoxelMap(d, voxel_size=vs)
    ref: dict[tuple[int, int, int], list[np.ndarray]] = {}
    for pose in (_looking_east(), _looking_east(0.3, -0.2, 1.1)):
        depth = rng.uniform(0.5, 3.0, (12, 16)).astype(np.float32)
        depth[rng.random((12, 16)) < 0.2] = 0  # holes: no return
        f = Frame(rgb=np.zeros((12, 16, 3), np.uint8), depth=depth, intrinsics=k,
                  cam_to_world=pose)
        feats = rng.standard_normal((3, 5, d)).astype(np.float32)
        m.integrate(f, FeatureImage.from_grid(feats, 12, 16))
        pts, pix = f.points_world()
        for p, i in zip(pts, pix, strict=True):  # the reference: one pixel at a time
            v, u = divmod(int(i), 16)
            key = tuple(int(c) for c in np.floor(p / np.float32(vs)))
            ref.setdefault(key, []).append(feats[v * 3 // 12, u * 5 // 16])
    assert len(m) == len(ref)
    rows = m.rows_of(np.array(list(ref), np.int64))
    assert (rows >= 0).all()
    for row, vals in zip(rows, ref.values(), strict=True):
        assert m.hits[row] == len(vals)
        assert np.allclose(m.features[row].astype(np.float32), np.mean(vals, axis=0), atol=2e-3)


def test_fusion_rejects_wrong_feature_shape_and_far_depth() -> None:
    m = VoxelMap(8, max_depth=1.0)
    with pytest.raises(ValueError, match="8-d"):
        m.integrate(_wall_frame(), _spread(np.zeros((6, 8, 4), np.float32), _wall_frame()))
    with pytest.raises(ValueError, match="feature image"):
        m.integrate(_wall_frame(), FeatureImage.from_grid(np.zeros((6, 8, 8), np.float32), 8, 8))
    with pytest.raises(TypeError, match="FeatureImage"):
        m.integrate(_wall_frame(), np.zeros((6, 8, 8), np.float32))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="out of range"):
        FeatureImage(np.zeros((2, 8), np.float32), np.full((4, 4), 2, np.int32))
    far = _wall_frame(2.05)
    assert m.integrate(far, _spread(np.zeros((6, 8, 8), np.float32), far)).points == 0


# --------------------------------------------------------------------------- occupancy


def test_occupancy_from_depth_rays() -> None:
    occ = OccupancyMap(resolution=0.1, stride=1)
    occ.integrate(_room_frame(wall_x=3.0))
    g = occ.grid()
    assert g.value_at((3.05, 0.0)) == OCCUPIED  # the wall's face
    assert g.value_at((3.05, 1.0)) == OCCUPIED
    assert g.value_at((2.0, 0.0)) == FREE  # floor seen in front of it
    assert g.value_at((2.9, 0.5)) == FREE  # rays to the wall cross this cell
    assert g.value_at((4.0, 0.0)) == UNKNOWN  # behind the wall
    assert g.value_at((0.0, 0.0)) == FREE  # the robot stands there (never seen)
    assert g.value_at((-2.0, 0.0)) == UNKNOWN  # behind the camera
    # Points on the wall above robot height are no obstacle on their own: a wall only
    # 1.5 m from a camera at 1 m fills the view above 1.2 m too, and its cell is
    # still occupied, with free floor before it.
    near = OccupancyMap(resolution=0.1, stride=1)
    near.integrate(_room_frame(wall_x=1.5))
    assert near.grid().value_at((1.55, 0.0)) == OCCUPIED


def test_the_floor_seen_under_a_long_bench_does_not_make_it_a_place_to_stand() -> None:
    """A 4 m bench, its top at 0.75-0.8 m on thin legs: the camera sees the floor under
    it from every side, far more rays than hit the top's edge. Those rays run under the
    top, so they say nothing about it: the cells under the top stay occupied (the robot
    cannot drive under it), and the floor around it is free."""
    from clue.world.scene import parse_scene, read_yaml
    from clue.world.sim import SimWorld

    data = read_yaml(TINY.read_text(encoding="utf-8"))
    legs = [{"type": "box", "size": [0.05, 0.05, 0.75], "offset": [x, y, 0]}
            for x in (-1.95, 0.0, 1.95) for y in (-0.55, 0.55)]
    data.update(bounds=[0, 0, 8, 6], walls=[{"from": a, "to": b} for a, b in (
        ([0, 0], [8, 0]), ([8, 0], [8, 6]), ([8, 6], [0, 6]), ([0, 6], [0, 0]))],
        areas=[{"name": "room", "rect": [0, 0, 8, 6]}],
        robot_start={"x": 1.0, "y": 1.0, "yaw_deg": 0})
    data["objects"] = [{"name": "bench_1", "category": "bench", "pose": {"x": 4.0, "y": 3.0},
                        "shape": {"type": "composite", "parts": [
                            {"type": "box", "size": [4.0, 1.2, 0.05],
                             "offset": [0, 0, 0.75]}, *legs]},
                        "appearance": "aluminium bench", "supports": True}]
    occ = OccupancyMap(resolution=0.1, stride=2)
    with SimWorld(parse_scene(data)) as world:
        for x, y in ((1.0, 1.0), (4.0, 1.0), (7.0, 1.0), (7.0, 5.0), (4.0, 5.0), (1.0, 5.0),
                     (1.0, 3.0), (7.0, 3.0)):
            yaw = math.atan2(3.0 - y, 4.0 - x)
            for d in (-0.5, 0.0, 0.5):
                occ.integrate(world.render(Pose2D(x, y, yaw + d)))
    g = occ.grid()
    under = [(x, y) for x in np.arange(2.25, 5.8, 0.1) for y in np.arange(2.55, 3.5, 0.1)]
    blocked = np.mean([g.value_at(p) == OCCUPIED for p in under])
    assert blocked > 0.9, blocked
    around = [(x, 1.6) for x in np.arange(2.0, 6.0, 0.2)] + [(x, 4.4) for x in
                                                             np.arange(2.0, 6.0, 0.2)]
    assert all(g.value_at(p) == FREE for p in around)
    # A drip stand's 6 cm wheeled base: floor to a map that takes anything under 0.1 m
    # for floor, an obstacle to one told the floor ends at 5 cm, however many rays pass
    # over it (they cross its cells higher up, in other slices).
    data["objects"] = [{"name": "stand_1", "category": "iv stand",
                        "pose": {"x": 4.0, "y": 3.0},
                        "shape": {"type": "cylinder", "radius": 0.3, "height": 0.06},
                        "appearance": "wheeled base of a drip stand"}]
    seen = {}
    for floor_max in (0.1, 0.05):
        low = OccupancyMap(resolution=0.1, stride=2, floor_max=floor_max)
        with SimWorld(parse_scene(data)) as world:
            for x, y in ((1.5, 1.5), (6.5, 1.5), (6.5, 4.5), (1.5, 4.5), (4.0, 1.2)):
                low.integrate(world.render(Pose2D(x, y, math.atan2(3.0 - y, 4.0 - x))))
        cells = [(x, y) for x in np.arange(3.85, 4.2, 0.1) for y in np.arange(2.85, 3.2, 0.1)]
        seen[floor_max] = float(np.mean([low.grid().value_at(p) == OCCUPIED for p in cells]))
    assert seen[0.1] < 0.2 and seen[0.05] > 0.8, seen


# --------------------------------------------------------------------------- query


def test_softmax_against_background_matches_hand_computation() -> None:
    d = 4
    feats = np.array([[1, 0, 0, 0], [0.6, 0.8, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2]], np.float16)
    m = VoxelMap.from_arrays(d, 0.1, np.array([[0, 0, 0], [5, 0, 0], [10, 0, 0], [15, 0, 0]]),
                             feats, np.ones(4, np.float32))
    text = np.stack([_unit(0, d), _unit(1, d), _unit(2, d)])  # concept, 2 backgrounds
    s = similarities(m.features, m.inv_norm, text)
    assert s[:, 0] == pytest.approx([1, 0, 0], abs=1e-3)
    assert s[:, 1] == pytest.approx([0.6, 0.8, 0], abs=1e-3)
    assert s[:, 3] == pytest.approx([0, 0, 0], abs=1e-3)  # norm 2 does not matter
    t = 0.1

    def kappa(sc: float, *sb: float) -> float:
        return math.exp(sc / t) / (math.exp(sc / t) + sum(math.exp(b / t) for b in sb))

    expected = [kappa(1, 0, 0), kappa(0.6, 0.8, 0), kappa(0, 0, 1), kappa(0, 0, 0)]
    got = confidence(m.features, m.inv_norm, text, t)
    assert got == pytest.approx(expected, rel=2e-2)
    assert expected[0] > 0.99 and expected[3] == pytest.approx(1 / 3)
    # Threshold: only voxel 0 passes 0.5; with a lower temperature voxel 1 loses more.
    r = query_map(m, "c", text, QueryConfig(temperature=t, threshold=0.5, min_samples=1))
    assert r.retained.tolist() == [0]
    assert r.confidence == pytest.approx(got)
    assert confidence(m.features, m.inv_norm, text, 0.01)[1] < got[1]
    with pytest.raises(ValueError):
        confidence(m.features, m.inv_norm, text, 0.0)
    # Against float64 on random features: half precision costs < 1e-3 in kappa.
    rng = np.random.default_rng(0)
    big = VoxelMap.from_arrays(d * 96, 0.1, np.c_[np.arange(500), np.zeros((500, 2), int)],
                               rng.standard_normal((500, d * 96)).astype(np.float16),
                               np.ones(500, np.float32))
    txt = rng.standard_normal((5, d * 96))
    f64 = big.features.astype(np.float64)
    cos = (f64 / np.linalg.norm(f64, axis=1, keepdims=True)) @ (
        txt / np.linalg.norm(txt, axis=1, keepdims=True)).T
    ref = 1 / (1 + np.exp((cos[:, 1:] - cos[:, :1]) / t).sum(axis=1))
    assert np.abs(confidence(big.features, big.inv_norm, txt, t) - ref).max() < 1e-3


def test_background_products_kept_by_the_map_give_the_same_confidence() -> None:
    # A map that keeps its voxels' products with the background concepts (as a
    # LanguageMap does from its first query) scores like one that computes them all.
    rng = np.random.default_rng(4)
    m = VoxelMap(384)
    room = _room_frame()
    m.integrate(room, _spread(rng.standard_normal((6, 8, 384)).astype(np.float32), room))
    text = rng.standard_normal((5, 384)).astype(np.float32)
    cfg = QueryConfig(threshold=0.0)
    slow = query_map(m, "c", text, cfg).confidence
    m.set_probes(text[1:] * 3.0)  # any length: probes are directions
    assert m.probe_columns(text[1:]).tolist() == [0, 1, 2, 3]
    assert m.probe_columns(text[[3, 1]]).tolist() == [2, 0]  # "floor" left out of its own
    assert m.probe_columns(text[:2]) is None  # the concept is not a probe
    fast = query_map(m, "c", text, cfg).confidence
    assert np.abs(fast - slow).max() < 1e-5 and not np.array_equal(fast, np.ones_like(fast))
    assert np.abs(query_map(m, "c", text[[0, 2]], cfg).confidence
                  - confidence(m.features, m.inv_norm, text[[0, 2]], cfg.temperature)
                  ).max() < 1e-5
    # Fusion keeps the products current (new voxels and updated ones), exactly as
    # computing them afresh does, so a map loaded later scores like this one.
    wall = _wall_frame()
    m.integrate(wall, _spread(rng.standard_normal((6, 8, 384)).astype(np.float32), wall))
    m.integrate(room, _spread(rng.standard_normal((6, 8, 384)).astype(np.float32), room))
    kept = m.probe_dots.copy()
    m.set_probes(text[1:] * 3.0)
    assert kept.shape == (4, len(m)) and np.array_equal(kept, m.probe_dots)
    assert np.abs(query_map(m, "c", text, cfg).confidence
                  - confidence(m.features, m.inv_norm, text, cfg.temperature)).max() < 1e-5


def test_a_language_map_keeps_its_background_products_from_its_first_query() -> None:
    m = _small_map()
    assert len(m.voxels.probes) == 0
    first = m.query("barrel", QueryConfig(threshold=0.0)).confidence
    bg = m.encoder.encode_text(list(m.query_config().background))
    assert m.voxels.probe_columns(bg) is not None
    probes = m.voxels.probes
    text = m.encoder.encode_text(["barrel", *m.query_config().background])
    assert np.abs(first - confidence(m.voxels.features, m.voxels.inv_norm, text,
                                     m.query_config().temperature)).max() < 1e-5
    m.query("floor")  # its backgrounds are a subset of the probes: kept as they are
    assert m.voxels.probes is probes


def test_background_excludes_the_concept_itself() -> None:
    cfg = QueryConfig()
    assert cfg.backgrounds_for("Floor") == ["object", "ground", "wall"]
    assert cfg.backgrounds_for("barrel") == list(cfg.background)


def test_dbscan_clusters_with_centroid_size_and_mean_confidence() -> None:
    d = 4
    blob = np.stack(np.meshgrid(range(3), range(3), range(3)), -1).reshape(-1, 3)
    at = np.array
    coords = np.vstack([blob + at([10, 10, 0]), blob + at([40, 10, 0]),  # two 27-voxel objects
                        [[70, 70, 0], [75, 70, 0]],  # isolated relevant voxels: noise
                        blob + at([10, 40, 0])])  # an irrelevant object
    feats = np.zeros((len(coords), d), np.float16)
    feats[:56, 0] = 1
    feats[56:, 1] = 1
    # Every voxel well seen (50 pixels): an isolated one still weighs less than an object.
    m = VoxelMap.from_arrays(d, 0.1, coords, feats, np.full(len(coords), 50, np.float32))
    text = np.stack([_unit(0, d), _unit(1, d)])
    r = query_map(m, "c", text, QueryConfig(threshold=0.5, eps=0.15))
    assert len(r.retained) == 56
    assert len(r.clusters) == 2
    cents = sorted(c.centroid for c in r.clusters)
    assert cents[0] == pytest.approx((1.15, 1.15, 0.15), abs=1e-6)
    assert cents[1] == pytest.approx((4.15, 1.15, 0.15), abs=1e-6)
    k = 1 / (1 + math.exp(-1 / 0.1))
    for c in r.clusters:
        assert c.size == 27 and len(c.rows) == 27
        assert c.confidence == pytest.approx(k, rel=1e-3)
    assert query_map(m, "c", text, QueryConfig(threshold=0.99999)).clusters == []


# --------------------------------------------------------------------------- viewpoints


def _grid(n: int = 60) -> Grid2D:
    return Grid2D(np.full((n, n), FREE, np.int8), (0.0, 0.0), 0.1)


def _clear_of_obstacles(g: Grid2D, xy: tuple[float, float], radius: float) -> bool:
    occ = np.argwhere(g.data != FREE)
    centres = np.c_[(occ[:, 1] + 0.5) * g.resolution, (occ[:, 0] + 0.5) * g.resolution]
    return bool(np.min(np.linalg.norm(centres - np.array(xy), axis=1)) >= radius - 1e-9)


def test_viewpoint_on_the_line_to_the_robot_at_the_viewing_distance() -> None:
    g = _grid()
    g.data[25:35, 25:35] = OCCUPIED  # an object around (3, 3)
    (vp,) = plan_viewpoints(g, np.array([0.5, 3.0]), np.array([[3.0, 3.0]]), 1.2, 0.35)
    assert vp is not None
    assert vp[0] == pytest.approx(1.8, abs=0.1) and vp[1] == pytest.approx(3.0, abs=0.1)


def test_viewpoint_never_in_obstacles_unknown_space_or_unreachable_pockets() -> None:
    g = _grid()
    g.data[25:35, 25:35] = OCCUPIED
    g.data[:, 45:] = UNKNOWN  # x >= 4.5 unseen
    # A walled pocket with free space inside, near the targets, that the robot
    # cannot reach.
    g.data[2:22, 30] = g.data[2:22, 44] = OCCUPIED
    g.data[2, 30:45] = g.data[21, 30:45] = OCCUPIED
    robot = np.array([0.5, 5.5])
    targets = np.array([[3.0, 3.0],  # inside the obstacle
                        [5.5, 3.0],  # in unknown space, ideal viewpoint too
                        [3.7, 1.2]])  # inside the pocket
    vps = plan_viewpoints(g, robot, targets, 0.3, 0.35, clearance=0.1)
    for vp in vps:
        assert vp is not None
        assert g.value_at(vp) == FREE
        assert _clear_of_obstacles(g, vp, 0.45)
        assert vp[0] <= 4.5 - 0.45  # a robot standing there overlaps no unknown cell
        assert not (3.0 <= vp[0] <= 4.5 and 0.2 <= vp[1] <= 2.2)  # not in the pocket
    boxed = _grid()
    boxed.data[:, 30] = OCCUPIED  # the robot's side has no free cell... beyond a wall
    boxed.data[:, :30] = UNKNOWN
    assert plan_viewpoints(boxed, np.array([1.0, 3.0]), np.array([[4.5, 3.0]]), 1.0,
                           0.35) == [None]


# --------------------------------------------------------------------------- encoders


class _Appearance:
    def __init__(self, texts: list[str]) -> None:
        self.instance_appearance = texts


def _instance_frame(inst: np.ndarray) -> Frame:
    h, w = inst.shape
    return Frame(rgb=np.zeros((h, w, 3), np.uint8), depth=np.ones((h, w), np.float32),
                 intrinsics=Intrinsics.from_fov(w, h, 90), cam_to_world=np.eye(4),
                 instance=inst.astype(np.int32))


def _cos(f: np.ndarray, e: np.ndarray) -> np.ndarray:
    return np.asarray((f @ e) / (np.linalg.norm(f, axis=-1) * np.linalg.norm(e)))


_TEXTS = ["grey floor", "white wall", "blue plastic barrel"]


def test_sim_encoder_pools_appearance_embeddings_to_patches(sentences: None) -> None:
    enc = SimEncoder(_Appearance(_TEXTS), patch=8, noise=0.0)
    inst = np.full((16, 24), 0, np.int32)  # floor ...
    inst[:, :12] = 2  # ... barrel on the left 12 columns: patch column 1 is half-half
    f = _instance_frame(inst)
    fi = enc.encode_frame(f)
    feats = fi.dense()
    barrel, floor = enc.encode_text(["blue plastic barrel", "grey floor"])
    assert fi.table.shape == (6, 384) and feats.shape == (16, 24, 384)
    assert np.allclose(feats[:, :8], barrel, atol=1e-6)
    assert np.allclose(feats[:, 8:16], (barrel + floor) / 2, atol=1e-6)
    assert np.allclose(feats[:, 16:], floor, atol=1e-6)
    noisy = SimEncoder(_Appearance(_TEXTS), noise=0.5).encode_frame(f).dense()
    cos = _cos(noisy[0, 0], barrel)
    assert 0.75 < cos < 0.99  # noisy, still recognisable
    # "bag" is near "backpack" in this space, "Jansport" is not: the paper's coarseness.
    bag, backpack, jansport = enc.encode_text(["bag", "black backpack", "Jansport"])
    assert bag @ backpack > 0.5 > jansport @ backpack
    with pytest.raises(RuntimeError, match="ground truth"):
        SimEncoder().encode_frame(f)


def test_sim_encoder_is_pixel_aligned_so_a_small_object_keeps_its_feature(
        sentences: None) -> None:
    """A 5 x 6 px barrel on the floor: its central pixels are the barrel's own feature
    by default; 8 px patches pool it into the floor."""
    barrel = embed_sentences(["blue plastic barrel"])[0]
    inst = np.zeros((48, 64), np.int32)
    inst[20:26, 30:35] = 2
    f = _instance_frame(inst)
    sharp = SimEncoder(_Appearance(_TEXTS), noise=0.0).encode_frame(f).dense()
    centre = sharp[22:24, 31:34]
    assert (_cos(centre, barrel) > 0.9).all()
    assert np.allclose(sharp[23, 32], barrel, atol=1e-6)  # its very centre is pure
    pooled = SimEncoder(_Appearance(_TEXTS), patch=8, noise=0.0).encode_frame(f).dense()
    assert (_cos(pooled[22:24, 31:34], barrel) < 0.9).all()
    # With the default noise the centre still points at the barrel rather than the floor.
    floor = embed_sentences(["grey floor"])[0]
    noisy = SimEncoder(_Appearance(_TEXTS)).encode_frame(f).dense()[23, 32]
    assert _cos(noisy, barrel) > 0.75 > _cos(noisy, floor)


def test_sim_encoder_keeps_a_mug_seen_from_2_5_m(sentences: None) -> None:
    """The rendered mug of the tiny scene, 2.5 m from the 320 x 240, 90 deg camera
    (about 6 px wide): pixels of it carry the mug's own feature."""
    from clue.types import Pose2D
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(TINY)) as world:
        frame = world.render(Pose2D(2.5, 3.1, -math.pi / 2))  # mug_1 at (2.5, 0.6)
        mug_id = world.truth.instance_names.index("mug_1")
        mug = embed_sentences([world.truth.instance_appearance[mug_id]])[0]
        sharp = SimEncoder(world.truth, noise=0.0).encode_frame(frame).dense()
        pooled = SimEncoder(world.truth, patch=8, noise=0.0).encode_frame(frame).dense()
    assert frame.instance is not None
    on_mug = frame.instance == mug_id
    assert 10 < on_mug.sum() < 100  # a few pixels
    assert (_cos(sharp[on_mug], mug) > 0.9).sum() >= 4
    assert (_cos(pooled[on_mug], mug) > 0.9).sum() == 0


def test_sim_encoder_boundaries_are_soft_for_a_few_pixels(sentences: None) -> None:
    barrel, floor = embed_sentences(["blue plastic barrel", "grey floor"])
    inst = np.zeros((20, 20), np.int32)
    inst[:, 10:] = 2  # floor | barrel, boundary between columns 9 and 10
    f = _instance_frame(inst)
    for softness in (1, 2):
        feats = SimEncoder(_Appearance(_TEXTS), noise=0.0, softness=softness).encode_frame(f)
        dense = feats.dense()
        for u, own, other in ((9, floor, barrel), (10, barrel, floor)):
            # A boundary pixel mixes the two embeddings, its own the more.
            px = dense[5, u]
            c = np.linalg.lstsq(np.stack([own, other], 1), px, rcond=None)[0]
            assert np.allclose(c[0] * own + c[1] * other, px, atol=1e-5)
            assert 0.5 <= c[0] < 1.0 and c[0] + c[1] == pytest.approx(1.0, abs=1e-5)
        # 3+ px from any boundary: pure.
        assert np.allclose(dense[:, :7], floor, atol=1e-6)
        assert np.allclose(dense[:, 13:], barrel, atol=1e-6)
        assert len(feats.table) <= 2 + 2 * 2 * softness  # few distinct features
    hard = SimEncoder(_Appearance(_TEXTS), noise=0.0, softness=0).encode_frame(f).dense()
    assert np.allclose(hard[:, 9], floor) and np.allclose(hard[:, 10], barrel)
    # No instance (-1, e.g. sky) is no feature at all; next to it a pixel is only scaled.
    inst[:, :5] = -1
    none = SimEncoder(_Appearance(_TEXTS), noise=0.0).encode_frame(_instance_frame(inst))
    assert (none.index[:, :5] == -1).all() and (none.index[:, 5:] >= 0).all()
    assert _cos(none.dense()[0, 5], floor) == pytest.approx(1.0, abs=1e-5)


def test_sim_encoder_noise_is_seeded_and_spatially_correlated(sentences: None) -> None:
    inst = np.zeros((32, 48), np.int32)
    inst[:, 24:] = 2
    frames = [_instance_frame(inst), _instance_frame(inst)]

    def run(seed: int) -> list[np.ndarray]:
        enc = SimEncoder(_Appearance(_TEXTS), seed=seed, noise_tile=8)
        return [enc.encode_frame(f).dense() for f in frames]

    a, a2, b = run(0), run(0), run(1)
    assert all(np.array_equal(x, y) for x, y in zip(a, a2, strict=True))  # reproducible
    assert not np.allclose(a[0], b[0])  # another seed, other noise
    assert not np.allclose(a[0], a[1])  # and new noise every frame
    clean = SimEncoder(_Appearance(_TEXTS), noise=0.0).encode_frame(frames[0]).dense()
    noise = a[0] - clean
    assert np.linalg.norm(noise[4, 4]) == pytest.approx(0.5, rel=0.3)
    assert np.allclose(noise[0:8, 0:8], noise[0, 0])  # one vector per tile ...
    assert not np.allclose(noise[0, 0], noise[0, 8])  # ... and another in the next
    assert not np.allclose(noise[0, 24], noise[0, 16])  # per instance too
    spec = SimEncoder(_Appearance(_TEXTS), seed=3, softness=2).spec()
    assert spec["name"] == "sim" and spec["seed"] == 3 and spec["softness"] == 2
    assert encoder_from_spec(spec).spec() == spec


def test_from_grid_spreads_patches_like_the_patch_fusion() -> None:
    """A (gh, gw) grid over pixels: pixel (v, u) gets patch (v*gh//h, u*gw//w), and
    fusing it gives the same voxels as fusing that dense image row by row."""
    rng = np.random.default_rng(2)
    grid = rng.standard_normal((5, 7, 6)).astype(np.float32)
    fi = FeatureImage.from_grid(grid, 12, 16)
    vs, us = np.mgrid[0:12, 0:16]
    assert np.array_equal(fi.dense(), grid[vs * 5 // 12, us * 7 // 16])
    # The same features as one table row per pixel: identical voxels.
    k = Intrinsics.from_fov(16, 12, 90.0)
    f = Frame(rgb=np.zeros((12, 16, 3), np.uint8),
              depth=rng.uniform(0.5, 3.0, (12, 16)).astype(np.float32), intrinsics=k,
              cam_to_world=_looking_east())
    per_pixel = FeatureImage(fi.dense().reshape(-1, 6), np.arange(12 * 16).reshape(12, 16)
                             .astype(np.int32))
    a, b = VoxelMap(6, voxel_size=0.2), VoxelMap(6, voxel_size=0.2)
    a.integrate(f, fi)
    b.integrate(f, per_pixel)
    assert np.array_equal(a.coords, b.coords) and np.array_equal(a.hits, b.hits)
    assert np.allclose(a.features.astype(np.float32), b.features.astype(np.float32), atol=2e-3)
    # Pixels without a feature are not fused.
    holes = FeatureImage(fi.table, np.where(vs < 6, fi.index, -1).astype(np.int32))
    c = VoxelMap(6, voxel_size=0.2)
    assert c.integrate(f, holes).points == 6 * 16


def test_encoder_registry() -> None:
    assert isinstance(make_encoder("sim"), SimEncoder)
    assert isinstance(encoder_from_spec({"name": "sim"}), SimEncoder)
    with pytest.raises(ValueError, match="unknown encoder"):
        make_encoder("nope")


def test_openclip_backend_loads_a_local_tiny_model(tmp_path: Path) -> None:
    open_clip = pytest.importorskip("open_clip")
    import torch
    from safetensors.torch import save_file

    cfg = {"embed_dim": 32,
           "vision_cfg": {"image_size": 64, "layers": 1, "width": 32, "head_width": 16,
                          "patch_size": 16},
           "text_cfg": {"context_length": 16, "vocab_size": 49408, "width": 32, "heads": 2,
                        "layers": 1}}
    torch.manual_seed(0)
    model = open_clip.CLIP(**cfg).eval()
    save_file(model.state_dict(), str(tmp_path / "open_clip_model.safetensors"))
    (tmp_path / "open_clip_config.json").write_text(json.dumps({"model_cfg": cfg}))
    enc = make_encoder("openclip", path=tmp_path)
    assert enc.dim == 32
    text = enc.encode_text(["a barrel", "floor"])
    tok = open_clip.get_tokenizer(f"local-dir:{tmp_path}")
    with torch.no_grad():
        ref = model.encode_text(tok(["a barrel", "floor"])).numpy()
    assert np.allclose(text, ref, atol=1e-5)  # the weights on disk were loaded
    frame = _wall_frame()
    frame.rgb[:] = np.random.default_rng(0).integers(0, 255, frame.rgb.shape, dtype=np.uint8)
    grid = enc.encode_frame(frame)
    assert grid.table.shape == (16, 32) and grid.shape == (K.height, K.width)
    m = LanguageMap(enc)
    m.add_frame(frame)
    assert len(m.voxels) > 0
    with pytest.raises(FileNotFoundError, match="never downloads"):
        make_encoder("openclip", path=tmp_path / "missing")


# --------------------------------------------------------------------------- files


def _small_map() -> LanguageMap:
    m = LanguageMap(SimEncoder())
    rng = np.random.default_rng(0)
    room = _room_frame()
    m.fuse(room, _spread(rng.standard_normal((6, 8, 384)).astype(np.float32), room))
    return m


def test_save_load_round_trip(tmp_path: Path) -> None:
    m = _small_map()
    path = m.save(tmp_path / "lab.map")
    assert path.name == "lab.map" and path.is_file()  # no ".npz" appended
    back = LanguageMap.load(path)
    assert isinstance(back.encoder, SimEncoder) and back.config == m.config
    assert np.array_equal(back.voxels.coords, m.voxels.coords)
    assert np.array_equal(back.voxels.features, m.voxels.features)
    assert np.array_equal(back.voxels.hits, m.voxels.hits)
    assert np.array_equal(back.grid().data, m.grid().data)
    assert back.grid().origin == m.grid().origin and back.last_xy == m.last_xy
    assert np.array_equal(back.occupancy.slice_occ_votes, m.occupancy.slice_occ_votes)
    # A map saved before the slices above the free band were kept still loads.
    with np.load(path) as z:
        older = {k: z[k] for k in z.files if not k.endswith("_slices")}
    np.savez(tmp_path / "older.npz", **older)  # type: ignore[arg-type]
    assert LanguageMap.load(tmp_path / "older.npz").grid().shape == m.grid().shape
    # The hash was rebuilt: lookups and queries agree.
    some = m.voxels.coords[::7].astype(np.int64)
    assert np.array_equal(m.voxels.coords[back.voxels.rows_of(some)], some)
    text = np.random.default_rng(1).standard_normal((5, 384)).astype(np.float32)
    cfg = QueryConfig(threshold=0.0)
    assert np.array_equal(query_map(m.voxels, "c", text, cfg).confidence,
                          query_map(back.voxels, "c", text, cfg).confidence)
    # Loading and fusing more keeps working.
    back.fuse(_wall_frame(), _spread(np.ones((6, 8, 384), np.float32), _wall_frame()))
    assert len(back.voxels) > len(m.voxels)


def test_corrupt_or_foreign_files_give_a_clear_error(tmp_path: Path) -> None:
    good = _small_map().save(tmp_path / "good.map")
    junk = tmp_path / "junk.map"
    junk.write_bytes(b"definitely not a map" * 10)
    with pytest.raises(MapFileError, match="not a CLUE map file"):
        LanguageMap.load(junk)
    cut = tmp_path / "cut.map"
    cut.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(MapFileError, match=r"cut\.map"):
        LanguageMap.load(cut)
    foreign = tmp_path / "foreign.npz"
    with foreign.open("wb") as fh:
        np.savez(fh, weights=np.zeros(3))
    with pytest.raises(MapFileError, match="no header"):
        LanguageMap.load(foreign)
    with pytest.raises(MapFileError, match="no such map file"):
        LanguageMap.load(tmp_path / "missing.map")

    def rewrite(name: str, header_patch: dict[str, object] | None = None,
                drop: str | None = None, **arrays: np.ndarray) -> Path:
        with np.load(good) as z:
            data = {k: z[k] for k in z.files}
        header = json.loads(data["header"].tobytes())
        header.update(header_patch or {})
        data["header"] = np.frombuffer(json.dumps(header).encode(), np.uint8)
        data.update(arrays)
        if drop:
            del data[drop]
        out = tmp_path / name
        with out.open("wb") as fh:
            np.savez(fh, **data)
        return out

    with pytest.raises(MapFileError, match="version 99"):
        LanguageMap.load(rewrite("v99.map", {"version": 99}))
    with pytest.raises(MapFileError, match="format"):
        LanguageMap.load(rewrite("other.map", {"format": "something-else"}))
    with pytest.raises(MapFileError, match="corrupt"):
        LanguageMap.load(rewrite("shape.map", features=np.zeros((3, 384), np.float16)))
    with pytest.raises(MapFileError, match="corrupt"):
        LanguageMap.load(rewrite("nohits.map", drop="hits"))
    # the query settings a map records: a zero or NaN temperature would divide by zero
    for i, bad in enumerate([{"temperature": 0.0, "background": ["wall"]},
                             {"temperature": float("nan"), "background": ["wall"]},
                             {"temperature": 0.1, "background": "wall"},
                             {"temperature": 0.1, "background": ["x" * 1000]}]):
        with pytest.raises(MapFileError, match=r"corrupt.*(temperature|background)"):
            LanguageMap.load(rewrite(f"query{i}.map", {"query": bad}))


# --------------------------------------------------------------------------- pipeline


def test_grounding_on_the_tiny_scene(sentences: None) -> None:
    """Look around once in the tiny room: the visible barrel is a candidate, the one
    under the tarp is not (the tarp is), viewpoints are free and reachable, and an
    over-specific query comes back empty with a hint to broaden it."""
    from clue.robot.sim import SimRobot
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(TINY)) as world:
        robot = SimRobot(world)
        lmap = LanguageMap(SimEncoder(world.truth))
        assert lmap.add_outcome(robot.look_around()) == 12
        true_grid = world.occupancy()
        here = robot.pose().xy
        barrels = ground(lmap, "barrel", here)
        tarps = ground(lmap, "tarp", here)
        vague = ground(lmap, "dented blue barrel full of lemonade", here,
                       GroundingConfig(min_confidence=0.99))
    assert barrels.candidates, barrels.broadened_hint
    best = barrels.candidates[0]
    assert np.hypot(best.centroid_xyz[0] - 4.5, best.centroid_xyz[1] - 1.0) < 0.6  # barrel_1
    assert all(np.hypot(c.centroid_xyz[0] - 4.5, c.centroid_xyz[1] - 3.0) > 0.6
               for c in barrels.candidates)  # barrel_2 is hidden under the tarp
    assert any(np.hypot(c.centroid_xyz[0] - 4.5, c.centroid_xyz[1] - 3.0) < 0.6
               for c in tarps.candidates)
    grid = lmap.grid()
    for r in (barrels, tarps):
        assert sorted(r.tour_order) == [c.id for c in r.candidates]
        for c in r.candidates:
            assert c.viewpoint_xy is not None
            assert grid.value_at(c.viewpoint_xy) == FREE
            assert true_grid.value_at(c.viewpoint_xy) == FREE
            dist = np.hypot(c.viewpoint_xy[0] - c.centroid_xyz[0],
                            c.viewpoint_xy[1] - c.centroid_xyz[1])
            assert 0.6 < dist < 2.0
    assert best.name == "barrel_1" and best.viewpoint_name == "near_barrel_1"
    assert vague.candidates == [] and vague.tour_order == []
    assert vague.broadened_hint is not None and "'lemonade'" in vague.broadened_hint


def test_columns_in_common_are_numpys_intersection() -> None:
    from clue.mapping.query import _common

    rng = np.random.default_rng(0)
    for _ in range(500):
        a, b = (np.unique(rng.integers(0, 50, rng.integers(0, 30))) for _ in range(2))
        assert np.array_equal(_common(a, b), np.intersect1d(a, b, assume_unique=True))


def test_the_grid_and_the_standing_space_are_derived_once_per_change_of_the_map() -> None:
    """A field's grid of millions of cells is derived once per change of the votes (and
    grounding's standing space with it), each caller getting its own copy; the next
    frame makes both anew."""
    from clue.grounding.candidates import _standing_space
    from clue.robot.sim import SimRobot
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(TINY)) as world:
        robot = SimRobot(world)
        lmap = LanguageMap(SimEncoder(world.truth))
        lmap.add_outcome(robot.look_around())
        first = lmap.grid()
        first.data[:] = OCCUPIED  # the caller's copy: the map's grid is not touched
        again = lmap.grid()
        assert np.array_equal(again.data, lmap.occupancy._derive_grid().data)
        assert (again.data == FREE).any()
        space = _standing_space(lmap, 0.1)
        assert _standing_space(lmap, 0.1) is space and _standing_space(lmap, 0.2) is not space
        lmap.add_frame(robot.capture())
        grown = lmap.grid()
        assert np.array_equal(grown.data, lmap.occupancy._derive_grid().data)
        fresh = _standing_space(lmap, 0.1)
        assert fresh is not space and np.array_equal(fresh.grid.data, grown.data)


def test_grounding_on_an_empty_map_says_what_to_try(sentences: None) -> None:
    r = ground(LanguageMap(SimEncoder()), "red backpack", (0.0, 0.0))
    assert r.candidates == [] and r.tour_order == [] and r.tour_length == 0.0
    assert r.broadened_hint is not None and "'backpack'" in r.broadened_hint


def test_map_and_grounding_never_import_the_ground_truth() -> None:
    code = ("import sys, clue.grounding, clue.mapping.language_map, clue.mapping.survey, "
            "clue.viz.map_plot, clue.mapping.encoders.sim, clue.planning.tour; "
            "print('clue.world.truth' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


def test_map_quality_on_the_tiny_scene(sentences: None) -> None:
    """The benchmark's survey finds the visible barrel, the table and the tarp; the
    barrel under the tarp counts against recall but not against recall_visible."""
    from clue.bench.map_quality import evaluate_map

    r = evaluate_map(str(TINY))
    assert r["frames"] > 12 and r["waypoints"] >= 1
    cats = r["categories"]
    assert set(cats) == {"barrel", "mug", "table", "tarp"}
    assert cats["barrel"]["objects"] == 2 and cats["barrel"]["recall_visible"] == 1.0
    assert cats["barrel"]["recall"] == 0.5
    assert cats["table"]["true_positives"] >= 1 and cats["tarp"]["true_positives"] >= 1
    assert r["precision"] is not None and r["precision"] >= 0.5
    assert "container" in r["broader"]


def test_a_huge_faint_plane_is_summarised_and_the_objects_on_it_clustered_exactly(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Above ``coarse_above`` retained voxels the big plains are split and summarised on
    coarse cells: the confident objects standing on a 300,000-voxel faint plane come out
    as the exact clustering finds them, the plane as one weak cluster, and no feature
    split ever sees the plane's voxels one by one."""
    import clue.mapping.query as q

    rng = np.random.default_rng(0)
    d = 8
    gx, gy = np.meshgrid(np.arange(600), np.arange(500), indexing="ij")
    plane = np.stack([gx.ravel(), gy.ravel(), np.zeros(gx.size, int)], 1)
    box = np.stack(np.meshgrid(range(4), range(4), range(1, 5), indexing="ij"), -1).reshape(-1, 3)
    objects = [box + np.array([x, y, 0]) for x, y in ((100, 100), (300, 240), (520, 40))]
    ijk = np.vstack([plane, *objects])
    n_obj = len(ijk) - len(plane)
    feats = np.zeros((len(ijk), d), np.float32)
    feats[: len(plane), 0] = 1.0
    feats[len(plane):, 1] = 1.0
    feats += 0.05 * rng.standard_normal(feats.shape).astype(np.float32)
    kappa = np.r_[0.6 + 0.05 * rng.random(len(plane)), 0.9 + 0.05 * rng.random(n_obj)]
    pts = ((ijk + 0.5) * 0.1).astype(np.float32).astype(np.float64)
    hits = np.full(len(ijk), 40.0)

    seen: list[int] = []
    split = q._split_by_features

    def spy(idx: np.ndarray, *args: object, **kw: object) -> list[np.ndarray]:
        seen.append(len(idx))
        return split(idx, *args, **kw)  # type: ignore[arg-type]

    def run(coarse_above: int | None) -> list[q.Cluster]:
        return q.cluster_voxels(pts, kappa, np.arange(len(ijk)), 0.18, 3, hits=hits,
                                features=feats, sparse_eps=0.25, coarse_above=coarse_above)

    exact = run(None)
    monkeypatch.setattr(q, "_split_by_features", spy)
    approx = run(200_000)
    assert 0 < max(seen) < 50_000  # the plane never went through a voxel-wise split

    def confident(cs: list[q.Cluster]) -> list[tuple[int, tuple[float, float, float]]]:
        return sorted((c.size, c.centroid) for c in cs if c.confidence > 0.75)

    assert len(confident(exact)) == 3
    assert [s for s, _ in confident(approx)] == [s for s, _ in confident(exact)]
    for (_, a), (_, b) in zip(confident(approx), confident(exact), strict=True):
        assert a == pytest.approx(b, abs=1e-6)
    weak = [c for c in approx if c.confidence <= 0.75]
    assert len(weak) == 1 and weak[0].size >= 0.99 * len(plane)
    assert weak[0].confidence == pytest.approx(0.625, abs=0.01)
