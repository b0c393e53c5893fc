"""The map's compiled kernels against the numpy / torch / scipy passes they replace."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy import sparse

from clue.mapping.kernels import (
    block_dots,
    fuse_rows,
    half_dots,
    mark_ray_cells,
    side_means,
    vec_dots,
)


@pytest.mark.parametrize(("n", "k"), [(1, 4), (2, 4), (7, 4), (1001, 4), (33, 8)])
def test_half_dots_equal_float32_products(n: int, k: int) -> None:
    rng = np.random.default_rng(n)
    f = rng.standard_normal((n, 48)).astype(np.float16)
    q = rng.standard_normal((k, 48)).astype(np.float32)
    out = np.full((k, n + 3), -7.0, np.float32)
    half_dots(f, q, out, 0, n)
    ref = q.astype(np.float64) @ f.astype(np.float64).T
    assert np.abs(out[:, :n] - ref).max() < 1e-5 * np.abs(ref).max()
    assert (out[:, n:] == -7.0).all()  # nothing written past the voxels asked for
    if n > 2:  # a slab in the middle lands at column 0
        part = np.zeros((k, n), np.float32)
        half_dots(f, q, part, 1, n - 1)
        assert np.allclose(part[:, : n - 2], out[:, 1 : n - 1], rtol=1e-6, atol=1e-6)


def test_half_dots_convert_every_half_exactly() -> None:
    # Subnormal halves (the smallest is 2^-24), zeros of both signs, the largest finite.
    vals = np.array([2.0**-24, -(2.0**-24), 3 * 2.0**-20, 6.1e-5, 0.0, -0.0, 65504.0, -1.5],
                    np.float16)
    f = np.diag(vals).astype(np.float16)  # voxel i holds vals[i] in column i
    q = np.ones((4, len(vals)), np.float32)
    out = np.zeros((4, len(vals)), np.float32)
    half_dots(f, q, out, 0, len(vals))
    assert np.array_equal(out[0], vals.astype(np.float32))


def test_half_dots_reject_bad_shapes() -> None:
    f = np.zeros((4, 8), np.float16)
    with pytest.raises(ValueError):
        half_dots(f, np.zeros((3, 8), np.float32), np.zeros((3, 4), np.float32), 0, 4)
    with pytest.raises(ValueError):
        half_dots(f, np.zeros((4, 8), np.float32), np.zeros((4, 2), np.float32), 0, 4)


@pytest.mark.parametrize("n", [1, 2, 37, 1001])
def test_vec_dots_equal_float32_products(n: int) -> None:
    rng = np.random.default_rng(n)
    f = rng.standard_normal((n, 48)).astype(np.float16)
    q = rng.standard_normal(48).astype(np.float32)
    out = np.full(n + 2, -7.0, np.float32)
    vec_dots(f, q, out, 0, n)
    ref = f.astype(np.float64) @ q.astype(np.float64)
    assert np.abs(out[:n] - ref).max() < 1e-5 * np.abs(ref).max()
    assert (out[n:] == -7.0).all()
    if n > 2:  # a slab in the middle lands at 0
        part = np.zeros(n, np.float32)
        vec_dots(f, q, part, 1, n - 1)
        assert np.allclose(part[: n - 2], out[1 : n - 1], rtol=1e-6, atol=1e-6)
    with pytest.raises(ValueError):
        vec_dots(f, np.zeros(47, np.float32), out, 0, n)


def test_block_dots_are_products_summed_alike_in_any_block() -> None:
    rng = np.random.default_rng(5)
    x = rng.standard_normal((300, 40)).astype(np.float32)
    p = np.zeros((8, 40), np.float32)
    p[:5] = rng.standard_normal((5, 40))
    whole = np.empty((8, 300), np.float32)
    block_dots(x, p, whole)
    assert np.abs(whole - p @ x.T).max() < 1e-4
    assert (whole[5:] == 0).all()  # zero rows pad
    # A row's products do not depend on which rows share its block.
    part = np.empty((8, 3), np.float32)
    block_dots(np.ascontiguousarray(x[[299, 7, 150]]), p, part)
    assert np.array_equal(part, whole[:, [299, 7, 150]])
    with pytest.raises(ValueError):
        block_dots(x, p[:5], whole)


def test_fuse_rows_is_bit_identical_to_scipy_and_torch() -> None:
    rng = np.random.default_rng(3)
    n_vox, d, n_feat, m = 300, 40, 25, 120
    feats = (rng.standard_normal((n_vox, d)) * 0.3).astype(np.float16)
    rows = np.sort(rng.choice(n_vox, m, replace=False)).astype(np.intp)
    old_w = rng.integers(0, 40, m).astype(np.float32)
    nnz = rng.integers(1, 5, m)
    indptr = np.r_[0, np.cumsum(nnz)].astype(np.intp)
    cols = np.concatenate([np.sort(rng.choice(n_feat, c, replace=False)) for c in nnz])
    counts = rng.integers(1, 30, indptr[-1]).astype(np.float32)
    table = rng.standard_normal((n_feat, d)).astype(np.float32)
    new_w = old_w + np.add.reduceat(counts, indptr[:-1])
    # The passes fuse_rows replaces: scipy's sparse sum, torch's running mean.
    sums = torch.from_numpy(np.asarray(
        sparse.csr_matrix((counts, cols, indptr), shape=(m, n_feat)) @ table))
    mean = torch.from_numpy(feats[rows]).float()
    mean.mul_(torch.from_numpy(old_w)[:, None]).add_(sums).div_(torch.from_numpy(new_w)[:, None])
    ref = mean.half().numpy()

    got = feats.copy()
    buf = np.empty((50, d), np.float32)
    for a in range(0, m, 50):
        b = min(a + 50, m)
        fuse_rows(got, rows, old_w, new_w, indptr, cols.astype(np.intp), counts, table, buf, a, b)
        assert np.array_equal(buf[: b - a], ref[a:b].astype(np.float32))
    assert np.array_equal(got[rows].view(np.uint16), ref.view(np.uint16))
    untouched = np.setdiff1d(np.arange(n_vox), rows)
    assert np.array_equal(got[untouched].view(np.uint16), feats[untouched].view(np.uint16))
    with pytest.raises(IndexError):
        fuse_rows(got, rows + n_vox, old_w, new_w, indptr, cols.astype(np.intp), counts, table,
                  buf, 0, 10)


def test_mark_ray_cells_matches_the_samples() -> None:
    rng = np.random.default_rng(4)
    cam = np.array([2.0, 2.5, 1.0])
    delta = rng.uniform(-1.8, 1.8, (60, 3))
    n = rng.integers(0, 30, 60).astype(np.intp)
    t_end = rng.uniform(0, 1, 60)
    origin, res, shape = np.array([-0.3, 0.2]), 0.1, (60, 55)
    free = np.zeros(shape[0] * shape[1], bool)
    mark_ray_cells(free, cam, delta, n, t_end, 0.4, origin, res, shape)
    # The samples as numpy would make them.
    ray = np.repeat(np.arange(60), n)
    k = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    t = (k / np.repeat(np.maximum(n, 1), n)) * np.repeat(t_end, n)
    z = cam[2] + t * delta[ray, 2]

    def cells(sel: np.ndarray) -> np.ndarray:
        """The flat cell index of each selected sample."""
        xy = cam[None, :2] + t[sel, None] * delta[ray[sel], :2]
        ix = ((xy[:, 0] - origin[0]) * (1 / res)).astype(np.intp)
        iy = ((xy[:, 1] - origin[1]) * (1 / res)).astype(np.intp)
        return iy * shape[1] + ix

    ref = np.zeros_like(free)
    ref[cells(z <= 0.4)] = True
    assert ref.any() and np.array_equal(free, ref)
    # With slices (from z_max up, or from lower, overlapping the free band: a low sample
    # marks both), each sample marks its cell in its own slice.
    size = shape[0] * shape[1]
    for base in (0.4, 0.1):
        free2, high = np.zeros_like(free), np.zeros(3 * size, bool)
        mark_ray_cells(free2, cam, delta, n, t_end, 0.4, origin, res, shape, slices=high,
                       slice_h=0.2, slice_base=base)
        sl = np.floor((z - base) / 0.2).astype(np.intp)
        up = (z > base) & (sl < 3)
        ref_high = np.zeros_like(high)
        ref_high[sl[up] * size + cells(up)] = True
        assert np.array_equal(free2, ref) and ref_high.any() and np.array_equal(high, ref_high)
    with pytest.raises(IndexError):
        mark_ray_cells(free, cam, delta * 100, n + 1, np.ones(60), 100.0, origin, res, shape)


@pytest.mark.parametrize("stride", [1, 3])
def test_pixel_voxels_are_the_floored_points_of_points_world(stride: int) -> None:
    """The voxel of each kept pixel is floor(point / voxel) of ``Frame.points_world``,
    bit for bit; pixels without a return, beyond range or without a feature are left out."""
    from clue.mapping.kernels import local_keys, pixel_voxels
    from clue.types import Frame, Intrinsics

    rng = np.random.default_rng(stride)
    h, w = 37, 53
    depth = rng.uniform(0.2, 12.0, (h, w)).astype(np.float32)
    depth[rng.random((h, w)) < 0.1] = 0.0
    depth[0, 0], depth[1, 1] = np.nan, np.inf
    index = rng.integers(-1, 9, (h, w)).astype(np.int32)
    ang = 0.7
    pose = np.eye(4)
    pose[:3, :3] = [[np.cos(ang), 0, np.sin(ang)], [np.sin(ang), 0, -np.cos(ang)], [0, 1, 0]]
    pose[:3, 3] = [-3.3, 2.1, 1.0]  # negative coordinates: floor, not truncation
    k = Intrinsics(fx=30.5, fy=29.5, cx=26.2, cy=18.7, width=w, height=h)
    frame = Frame(rgb=np.zeros((h, w, 3), np.uint8), depth=depth, intrinsics=k,
                  cam_to_world=pose)
    ijk, rows = pixel_voxels(depth, index, stride, (k.fx, k.fy, k.cx, k.cy), pose, 0.1, 10.0)

    with np.errstate(invalid="ignore"):
        pts, pix = frame.points_world(stride)
        keep = (depth.ravel()[pix] <= 10.0) & (index.ravel()[pix] >= 0)
    want = np.floor(np.ascontiguousarray(pts[keep].T) / np.float32(0.1)).astype(np.int64)
    assert np.array_equal(ijk, want)
    assert np.array_equal(rows, index.ravel()[pix[keep]])
    assert (want < 0).any() and len(rows) < depth[::stride, ::stride].size

    lo, ext = ijk.min(axis=1), ijk.max(axis=1) - ijk.min(axis=1) + 1
    rel = ijk - lo[:, None]
    flat = ((rel[0] * ext[1] + rel[1]) * ext[2] + rel[2]) * 9 + rows
    assert np.array_equal(local_keys(ijk, rows, lo, ext, 9, np.int64), flat)
    assert np.array_equal(local_keys(ijk, rows, lo, ext, 9, np.int32), flat.astype(np.int32))


def test_side_means_are_numpys_masked_means_bit_for_bit() -> None:
    """A 2-means step's two means, one pass and no copies: the very float32 values of
    ``f[~side].mean(axis=0)`` and ``f[side].mean(axis=0)`` (the split's decisions
    compare them with thresholds)."""
    rng = np.random.default_rng(3)
    for _ in range(60):
        n, d = int(rng.integers(2, 3000)), int(rng.choice([3, 384, 512]))
        f = rng.standard_normal((n, d)).astype(np.float32)
        f /= np.linalg.norm(f, axis=1, keepdims=True)
        side = rng.random(n) < rng.uniform(0.05, 0.95)
        side[:2] = [False, True]
        a, b = side_means(f, side)
        assert a.dtype == b.dtype == np.float32
        assert np.array_equal(a, f[~side].mean(axis=0))
        assert np.array_equal(b, f[side].mean(axis=0))
    with pytest.raises(ValueError):
        side_means(np.zeros((3, 4), np.float32), np.zeros(2, bool))
