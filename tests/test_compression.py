"""Compressed (field-scale) maps: the segment codec, freezing and thawing voxels, the
version 2 file (memory-mapped), old maps, and grounding on a compressed map against the
exact one; the lattice DBSCAN that clustering a million voxels needs, against sklearn's."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from clue.grounding import ground
from clue.mapping.codec import SEGMENT, CodecError, SegmentCodes
from clue.mapping.encoders.base import FeatureImage
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap, MapConfig, MapFileError
from clue.mapping.query import (
    QueryConfig,
    _components,
    _dbscan,
    _Lattice,
    query_map,
)
from clue.mapping.voxel_map import VoxelMap, pack_keys
from clue.types import Frame, Intrinsics

TINY = Path(__file__).parent / "data" / "tiny.yaml"
K = Intrinsics.from_fov(64, 48, 90.0)


def _low_rank(n: int, d: int = 384, rank: int = 6, seed: int = 0, noise: float = 0.002
              ) -> np.ndarray:
    """Unit features that mix a few directions, as a few objects' features do."""
    rng = np.random.default_rng(seed)
    basis = rng.standard_normal((rank, d))
    x = rng.dirichlet(np.ones(rank) * 0.3, n) @ basis + noise * rng.standard_normal((n, d))
    return (x / np.linalg.norm(x, axis=1, keepdims=True)).astype(np.float32)


def test_segment_codes_decode_and_score_without_decoding() -> None:
    x = _low_rank(3000)
    codec = SegmentCodes(384, 32)
    sid, codes = codec.add(x)
    assert sid == 0 and codes.shape == (3000, 32) and codes.dtype == np.int8
    back = codec.decode(np.zeros(3000, np.intp), codes)
    assert float(np.mean(np.sum(back * x, axis=1) / np.linalg.norm(back, axis=1))) > 0.995
    # The tables give q . û and |û|² without decoding.
    q = _low_rank(3, seed=1)
    alpha, w = codec.tables(q)
    mu2, beta, s2 = codec.norm_terms()
    c = codes.astype(np.float32)
    dots = alpha[0] + c @ w[0].T
    norm2 = mu2[0] + c @ beta[0] + np.square(c) @ s2[0]
    assert np.allclose(dots, back @ q.T, atol=1e-3)
    assert np.allclose(norm2, np.square(np.linalg.norm(back, axis=1)), atol=2e-3)
    assert codec.add(x[:5])[0] == 1  # fewer voxels than directions: still a segment
    with pytest.raises(CodecError, match="code_bytes"):
        SegmentCodes(384, 0)


def test_a_codes_cosine_is_not_raised_by_what_the_code_leaves_out() -> None:
    """A code of a unit feature scores ``q . û``: divided by ``|û|`` (< 1 when the code
    leaves part of the feature out) every cosine of the voxel rose, a look-alike's for
    the concept with them, against background concepts scored exactly."""
    from clue.mapping.kernels import segment_cosines

    x = _low_rank(500, rank=8)
    codec = SegmentCodes(384, 2)  # two directions for eight: much is left out
    _, codes = codec.add(x)
    back = codec.decode(np.zeros(len(x), np.intp), codes)
    norm = np.linalg.norm(back, axis=1)
    assert np.median(norm) < 0.9
    q = x[:3]
    out = np.empty((3, len(x)), np.float32)
    segment_cosines(codes, np.zeros(len(x), np.uint16), np.zeros(0, np.int32),
                    np.zeros((0, 384), np.float16), np.ones(len(x), np.float32),
                    codec.tables(q), q, out, 0, len(x))
    assert np.allclose(out, q @ back.T, atol=1e-4)
    # Nearer the exact cosines on average than the raised ones were.
    exact = q @ x.T
    assert np.abs(out - exact).mean() < np.abs(out / norm - exact).mean()


def _rare_segment(rng: np.random.Generator, d: int = 384) -> tuple[np.ndarray, np.ndarray]:
    """A segment's unit features as a map's are: most voxels of a few big surfaces
    (floor, walls, furniture: 12 looks), each voxel with the noise of the patch of
    voxels it lies in (noise is correlated over an image tile, so 100 patches of ~80
    voxels share theirs), and a small object of 4 voxels whose look is its own; which
    rows are the small object's."""
    n = SEGMENT
    looks = rng.standard_normal((12, d)) / np.sqrt(d)
    patches = 0.3 * rng.standard_normal((100, d)) / np.sqrt(d)
    x = looks[rng.integers(0, len(looks), n)] + patches[rng.integers(0, len(patches), n)]
    x += 0.02 * rng.standard_normal((n, d)) / np.sqrt(d)
    rare = np.arange(4)
    x[rare] = rng.standard_normal(d) / np.sqrt(d) + 0.02 * rng.standard_normal(
        (len(rare), d)) / np.sqrt(d)
    return (x / np.linalg.norm(x, axis=1, keepdims=True)).astype(np.float32), rare


def test_a_small_objects_feature_is_spanned_by_its_segments_directions() -> None:
    """Floor and walls are most of a segment's voxels: the leading directions of their
    scatter alone leave a small object's look out (its cosine from the code is lost);
    those that also span a farthest-point sample of the segment keep it."""
    from scipy.linalg import eigh

    x, rare = _rare_segment(np.random.default_rng(3))
    codec = SegmentCodes(384, 32)
    _, codes = codec.add(x)
    back = codec.decode(np.zeros(len(x), np.intp), codes)
    kept = np.sum(back * x, axis=1)  # q . û for q the voxel's own unit feature
    assert kept[rare].min() > 0.9
    assert kept.mean() > 0.9  # the big surfaces' codes lose nothing for it
    # The directions of the plain scatter (the codec before) lose it.
    c = x - x.mean(axis=0)
    _, vec = eigh((c.T @ c).astype(np.float64), subset_by_index=[384 - 32, 383])
    plain = x.mean(axis=0) + (c[rare] @ vec) @ vec.T
    assert np.sum(plain * x[rare], axis=1).max() < 0.5


def _wall(x: float, y: float = 0.0) -> Frame:
    """A camera at (x, y, 1) facing +x at a wall 2.05 m ahead."""
    t = np.eye(4)
    t[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]
    t[:3, 3] = [x, y, 1.0]
    return Frame(rgb=np.zeros((K.height, K.width, 3), np.uint8),
                 depth=np.full((K.height, K.width), 2.05, np.float32), intrinsics=K,
                 cam_to_world=t)


def _features(frame: Frame, seed: int) -> FeatureImage:
    rng = np.random.default_rng(seed)
    grid = _low_rank(48, seed=seed).reshape(6, 8, 384) + 1e-3 * rng.standard_normal((6, 8, 384))
    return FeatureImage.from_grid(grid.astype(np.float32), K.height, K.width)


def _frozen(m: VoxelMap) -> None:
    """Compress a small map at once (every voxel a code)."""
    m.set_probes(_low_rank(4, seed=9))
    m.start_compression(SegmentCodes(m.dim, 32))
    m.freeze_all()


def test_frozen_voxels_score_like_exact_ones_and_thaw_when_seen_again() -> None:
    exact = VoxelMap(384, 0.1)
    for i in range(4):
        exact.integrate(_wall(0.3 * i), _features(_wall(0.3 * i), i))
    m = VoxelMap(384, 0.1)
    for i in range(4):
        m.integrate(_wall(0.3 * i), _features(_wall(0.3 * i), i))
    exact.set_probes(_low_rank(4, seed=9))
    _frozen(m)
    assert m.exact_voxels == 0 and m.codec is not None and m.codec.count >= 1
    text = np.vstack([_low_rank(1, seed=5), exact.probes])
    cfg = QueryConfig(threshold=0.0)
    ke = query_map(exact, "c", text, cfg).confidence
    kc = query_map(m, "c", text, cfg).confidence
    assert np.abs(ke - kc).max() < 0.02
    # A background that is not a probe is scored through the codes.
    other = np.vstack([text[:1], _low_rank(2, seed=11)])
    assert np.abs(query_map(exact, "c", other, cfg).confidence
                  - query_map(m, "c", other, cfg).confidence).max() < 0.02
    rows = np.arange(0, len(m), 3)
    assert np.allclose(m.mean_feature(rows), m.feature_rows(rows).mean(axis=0), atol=1e-5)
    # A code's cosine is q . û, the decoded unit feature not renormalised.
    assert m.codec is not None
    decoded = m.codec.decode(m._seg[rows], m._codes[rows])
    assert np.allclose(m.cosines(rows, text[:1])[0],
                       decoded @ text[0] / np.linalg.norm(text[0]), atol=1e-4)
    # Seen again: decoded into the exact pool, the running mean goes on.
    frame = _wall(0.0)
    exact.integrate(frame, _features(frame, 7))
    m.integrate(frame, _features(frame, 7))
    assert 0 < m.exact_voxels <= len(m)
    assert np.abs(m.feature_rows(np.arange(len(m))) - exact.feature_rows(np.arange(len(m)))
                  ).max() < 0.05
    assert np.abs(query_map(exact, "c", text, cfg).confidence
                  - query_map(m, "c", text, cfg).confidence).max() < 0.02
    with pytest.raises(TypeError, match="keeps the probes"):
        m.set_probes(_low_rank(2, seed=3))


def test_voxels_freeze_a_segment_at_a_time_once_out_of_range() -> None:
    m = VoxelMap(384, 0.1)
    m.set_probes(_low_rank(4, seed=9))
    m.start_compression(SegmentCodes(384, 32))
    rng = np.random.default_rng(0)
    for i in range(12):  # walls along y, 5 m apart: 3072 voxels each
        frame = replace(_wall(0.0, 5.0 * i), rgb=np.zeros((K.height, K.width, 3), np.uint8))
        m.integrate(frame, FeatureImage.from_grid(
            rng.standard_normal((6, 8, 384)).astype(np.float32), K.height, K.width))
    assert m.exact_voxels == len(m)
    n = m.freeze_beyond(np.array([0.0, 55.0, 1.0]), 12.0)  # all but the last few walls
    assert n and n % SEGMENT == 0 and m.exact_voxels == len(m) - n
    assert m.freeze_beyond(np.array([0.0, 55.0, 1.0]), 12.0) == 0  # the rest: under one


def _tiny_map(compress_after: int | None) -> tuple[LanguageMap, tuple[float, float]]:
    from clue.robot.sim import SimRobot
    from clue.world.scene import load_scene
    from clue.world.sim import SimWorld

    with SimWorld(load_scene(TINY)) as world:
        robot = SimRobot(world)
        lmap = LanguageMap(SimEncoder(world.truth), MapConfig(compress_after=compress_after))
        lmap.add_outcome(robot.look_around())
        xy = robot.pose().xy
    return lmap, (float(xy[0]), float(xy[1]))


@pytest.mark.slow
def test_a_compressed_map_round_trips_and_grounds_like_the_exact_one(tmp_path: Path) -> None:
    exact, xy = _tiny_map(None)
    comp, _ = _tiny_map(0)
    assert comp.voxels.codec is not None and exact.voxels.codec is None
    path = comp.save(tmp_path / "c.map")
    back = LanguageMap.load(path)
    assert back.voxels.codec is not None and back.voxels.exact_voxels == 0
    assert isinstance(back.voxels.code_view().codes, np.memmap)  # not read whole
    assert back.voxels.nbytes / len(back.voxels) <= 64
    assert path.stat().st_size < exact.save(tmp_path / "e.map").stat().st_size / 4
    # Every voxel, its hits and its index come back (in key order).
    ka = pack_keys(comp.voxels.coords.astype(np.int64))
    kb = pack_keys(back.voxels.coords.astype(np.int64))  # its coordinates, from its keys
    assert np.array_equal(np.sort(ka), kb)
    order = np.argsort(ka)
    assert np.array_equal(comp.voxels.hits[order], back.voxels.hits)
    assert np.array_equal(back.voxels.rows_of(comp.voxels.coords[order]), np.arange(len(kb)))
    assert json.loads(np.load(path)["header"].tobytes())["version"] == 2
    for concept in ("barrel", "tarp", "box"):
        a, b = ground(exact, concept, xy), ground(back, concept, xy)
        assert [c.name for c in a.candidates] == [c.name for c in b.candidates], concept
        for ca, cb in zip(a.candidates, b.candidates, strict=True):
            assert np.linalg.norm(np.subtract(ca.focus_xyz, cb.focus_xyz)) < 0.25
            assert abs(ca.confidence - cb.confidence) < 0.03 and ca.viewpoint_xy is not None
    # Loaded, it fuses on: new voxels are indexed after the ones read.
    back.fuse(_wall(0.0), _features(_wall(0.0), 1))
    assert len(back.voxels) > len(kb) and back.voxels.exact_voxels > 0
    assert np.array_equal(back.voxels.rows_of(comp.voxels.coords[order][:50]), np.arange(50))


def test_a_map_saved_before_compression_existed_still_loads(tmp_path: Path) -> None:
    """A version 1 file as the code before compression wrote it (its config without
    the compression fields) loads exact, with every voxel."""
    m = LanguageMap(SimEncoder())
    m.fuse(_wall(0.0), _features(_wall(0.0), 0))
    config = {k: v for k, v in vars(m.config).items()
              if k not in ("compress_after", "code_bytes")}
    header = {"format": "clue-map", "version": 1, "clue": "0.1.0", "dim": 384,
              "encoder": m.encoder.spec(), "query": m.query_settings.to_json(),
              "config": config, "frames": 1, "last_xy": [0.0, 0.0]}
    old = tmp_path / "old.map"
    with old.open("wb") as fh:
        np.savez(fh, header=np.frombuffer(json.dumps(header).encode(), np.uint8),
                 coords=m.voxels.coords, features=m.voxels.features, hits=m.voxels.hits,
                 **m.occupancy.arrays())
    back = LanguageMap.load(old)
    assert back.voxels.codec is None and back.config.compress_after is None
    assert np.array_equal(back.voxels.features, m.voxels.features)
    assert np.array_equal(back.voxels.coords, m.voxels.coords)


def test_corrupt_compressed_files_give_a_clear_error(tmp_path: Path) -> None:
    m = LanguageMap(SimEncoder())
    for i in range(3):
        m.fuse(_wall(0.3 * i), _features(_wall(0.3 * i), i))
    m.voxels.set_probes(_low_rank(4, seed=9))
    m.voxels.start_compression(SegmentCodes(384, 32))
    good = m.save(tmp_path / "good.map")
    with np.load(good) as z:
        data = {k: z[k] for k in z.files}

    def rewrite(name: str, **arrays: np.ndarray) -> Path:
        out = tmp_path / name
        with out.open("wb") as fh:
            np.savez(fh, **{**data, **arrays})
        return out

    assert LanguageMap.load(good).voxels.codec is not None
    n = len(data["keys"])
    for name, bad in [("unsorted", {"keys": data["keys"][::-1].copy()}),
                      ("segment", {"segments": np.full(n, 7, np.uint16)}),
                      ("codes", {"codes": data["codes"][:, :5].copy()}),
                      ("nan", {"codec_means": data["codec_means"] * np.nan}),
                      ("hits", {"hits": np.zeros(n, np.float32)})]:
        with pytest.raises(MapFileError, match=rf"{name}\.map: corrupt"):
            LanguageMap.load(rewrite(f"{name}.map", **bad))


def test_lattice_dbscan_and_components_equal_sklearn_and_scipy() -> None:
    from sklearn.cluster import DBSCAN

    rng = np.random.default_rng(0)
    for trial in range(60):
        side = int(rng.integers(3, 12))
        ijk = np.unique(rng.integers(0, side, (int(rng.integers(2, 300)), 3)), axis=0)
        rng.shuffle(ijk)
        pts = ((ijk.astype(np.float32) + 0.5) * np.float32(0.1)).astype(np.float64) + 40.0
        w = 2 * np.clip(rng.integers(1, 60, len(pts)) / 30.0, 0.05, 1.0)
        eps = (0.18, 0.15, 0.25, 0.11)[trial % 4]
        lattice = _Lattice.of(pts, eps, 0.1)
        assert lattice is not None
        assert np.array_equal(_dbscan(pts, w, eps, 3, lattice),
                              DBSCAN(eps=eps, min_samples=3).fit_predict(pts, sample_weight=w))
        assert np.array_equal(_components(pts, eps, lattice), _components(pts, eps, None))
    # Not a lattice (or eps on a lattice distance): the tree search decides.
    assert _Lattice.of(np.array([[0.05, 0.05, 0.05], [0.17, 0.05, 0.05]]), 0.18, 0.1) is None
    assert _Lattice.of(np.array([[0.05, 0.05, 0.05]]), 0.2, 0.1) is None


def test_lattice_dbscan_decides_ties_as_sklearn_without_its_dbscan(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Neighbour weights that sum to min_samples within rounding (tenths and thirds of a
    voxel's weight) are cores exactly where sklearn's sums say, and sklearn's DBSCAN
    itself is never run: only its neighbour search, for the tied voxels."""
    from sklearn.cluster import DBSCAN

    from clue.mapping.kernels import lattice_labels

    rng = np.random.default_rng(1)
    expected = []
    for _ in range(40):
        side = int(rng.integers(3, 9))
        ijk = np.unique(rng.integers(0, side, (int(rng.integers(5, 400)), 3)), axis=0)
        rng.shuffle(ijk)
        pts = ((ijk.astype(np.float32) + 0.5) * np.float32(0.1)).astype(np.float64) + 40.0
        w = 2 * np.clip(rng.choice([1.5, 3.0, 4.5, 6.0, 9.0, 10.0, 21.0], len(pts)) / 30.0,
                        0.05, 1.0)
        expected.append((pts, w, DBSCAN(eps=0.18, min_samples=3).fit_predict(
            pts, sample_weight=w)))
    ties = 0
    monkeypatch.setattr(DBSCAN, "fit_predict", lambda *a, **k: pytest.fail("sklearn ran"))
    for pts, w, want in expected:
        lattice = _Lattice.of(pts, 0.18, 0.1)
        assert lattice is not None
        ties += lattice_labels(lattice.keys, lattice.deltas, w, 3.0) is None
        assert np.array_equal(_dbscan(pts, w, 0.18, 3, lattice), want)
    assert ties >= 5  # the tie case was met, not only clear sums


def test_lattice_owner_pairs_are_the_groups_a_tree_search_finds_touching() -> None:
    """Which groups of voxels come within eps of each other, by one sweep of the
    lattice's keys per offset, is what a tree search over each pair's centres finds."""
    from scipy.spatial import cKDTree

    from clue.mapping.kernels import lattice_owner_pairs

    rng = np.random.default_rng(2)
    sizes = []
    for trial in range(40):
        ijk = np.unique(rng.integers(0, 12, (int(rng.integers(4, 500)), 3)), axis=0)
        rng.shuffle(ijk)
        pts = ((ijk.astype(np.float32) + 0.5) * np.float32(0.1)).astype(np.float64) + 40.0
        eps = (0.25, 0.18, 0.11)[trial % 3]
        lattice = _Lattice.of(pts, eps, 0.1)
        assert lattice is not None
        # owners in slabs along x (gaps of 0 to 2 voxels touch or not), some voxels none
        owner = np.minimum(ijk[:, 0] // int(rng.integers(1, 4)), 6).astype(np.intp)
        owner[rng.random(len(pts)) < 0.2] = -1
        least = int(rng.integers(0, 3))
        want = {(a, b) for a in range(7) for b in range(max(a + 1, least), 7)
                if (owner == a).any() and (owner == b).any()
                and cKDTree(pts[owner == a]).count_neighbors(cKDTree(pts[owner == b]), eps) > 0}
        got = lattice_owner_pairs(lattice.keys, lattice.deltas, owner, least)
        assert got is not None
        assert {(int(a), int(b)) for a, b in got} == want
        sizes.append(len(want))
    assert min(sizes) < max(sizes)  # touching and apart both met
    assert lattice_owner_pairs(np.zeros(2, np.int64), np.zeros(1, np.int64),
                               np.zeros(2, np.intp)) is None  # two points, one voxel


@pytest.mark.slow
@pytest.mark.timeout(900)
def test_bench_scale_prints_a_compressed_maps_figures() -> None:
    """The compressed kind end to end (the exact kind runs the same phases on an exact
    map); each phase in a child process of its own."""
    from typer.testing import CliRunner

    from clue.app.cli import app

    out = CliRunner().invoke(app, ["bench", "scale", "--env", str(TINY), "--kind",
                                   "compressed", "--json"])
    assert out.exit_code == 0, out.output
    result = json.loads(out.stdout)
    assert set(result) == {"env", "compressed"}
    r = result["compressed"]
    assert {"voxels", "bytes_per_voxel", "file_mb", "build_s", "build_peak_gb", "load_s",
            "load_peak_gb", "ground_ms_median", "ground_ms_max"} <= set(r)
    assert r["build_peak_gb"] > 0 and r["load_peak_gb"] > 0 and r["voxels"] > 1000
    assert r["bytes_per_voxel"] <= 64 and r["grounding"]["recall"] is not None


def test_bench_scale_refuses_bad_arguments() -> None:
    from typer.testing import CliRunner

    from clue.app.cli import app

    bad = CliRunner().invoke(app, ["bench", "scale", "--env", "nowhere.yaml"])
    assert bad.exit_code != 0 and "nowhere.yaml" in bad.output
    bad = CliRunner().invoke(app, ["bench", "scale", "--kind", "lossy"])
    assert bad.exit_code != 0 and "lossy" in bad.output


def test_bench_perf_times_the_query_on_a_compressed_map() -> None:
    from clue.bench.perf_map import _synthetic_compressed
    from clue.mapping.query import relevant_voxels

    rng = np.random.default_rng(0)
    cmap = _synthetic_compressed(20_000, rng)
    assert cmap.codec is not None and cmap.nbytes / len(cmap) < 64
    text = np.vstack([rng.standard_normal((1, 384)), cmap.probes]).astype(np.float32)
    cfg = QueryConfig()
    kappa, retained = relevant_voxels(cmap, text, cfg)
    assert kappa.shape == (20_000,) and np.all((kappa > 0) & (kappa < 1))
    assert np.array_equal(retained, np.flatnonzero(kappa > cfg.threshold))
