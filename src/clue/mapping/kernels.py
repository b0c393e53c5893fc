"""Compiled kernels of the map: its query and its running mean, over float16 features.

The query reads every voxel's float16 feature once per query (:func:`half_dots`, or
:func:`vec_dots` when the map keeps each voxel's products with the background
concepts, :func:`block_dots`, and only the concept's is left to compute). Converting them to
float32 first (what torch and numpy offer) writes and re-reads a float32 copy, which
costs as much as the matmul itself; torch's float16 matmul is slower still on CPUs
without native half arithmetic. This kernel converts in registers (``fpext`` from half,
one ``vcvtph2ps`` per 8 values with F16C, exact for every half including subnormals)
straight into the multiply-adds, so the map is streamed from memory once and nothing is
written back but the dot products.

Fusion updates a few thousand voxels per frame. Summing their pixels' features,
updating the running mean and rounding it back to float16 took eight array passes in
torch and scipy; :func:`fuse_rows` does it in one pass per voxel, with the same float32
operations in the same order (no fast-math: the stored features are bit for bit those
of the passes it replaces). Before that, each pixel's voxel: :func:`pixel_voxels`
back-projects and floors in one pass (``Frame.points_world``'s arithmetic, bit for bit)
without materialising points or pixel indices, a fifth of a frame's fusion time in
numpy. The occupancy grid's free-space votes walk every ray in
samples; :func:`mark_ray_cells` marks the cells of those samples without materialising
them (the same float64 arithmetic as the numpy it replaces, sample by sample).

Compiled by numba on first use; ``cache=True`` keeps the machine code beside this file
(or in numba's per-user cache when the install is read-only), so later processes load
it instead of compiling.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic
from numpy.typing import NDArray

ROWS = 4  # rows of q taken together (4 rows x 2 voxels: 8 sums, 16 vector accumulators)

# Reassociation lets LLVM vectorise the sums (lanes add up in another order: float32
# rounding differs, nothing else); no nnan/ninf assumptions, so nan and inf propagate.
_FAST = {"reassoc", "contract", "nsz"}


def _half_to_float_typing(typingctx: Any, bits: Any) -> Any:
    """The float16 whose bit pattern is ``bits`` (uint16), as float32 (exact)."""
    sig = types.float32(types.uint16)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        return builder.fpext(builder.bitcast(args[0], ir.HalfType()), ir.FloatType())

    return sig, codegen


_half_to_float: Any = intrinsic(_half_to_float_typing)  # Any: mypy cannot type the intrinsic


def _float_to_half_typing(typingctx: Any, x: Any) -> Any:
    """The bit pattern (uint16) of float32 ``x`` rounded to float16 (to nearest even)."""
    sig = types.uint16(types.float32)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        return builder.bitcast(builder.fptrunc(args[0], ir.HalfType()), ir.IntType(16))

    return sig, codegen


_float_to_half: Any = intrinsic(_float_to_half_typing)  # Any: mypy cannot type the intrinsic


def _prefetch_typing(typingctx: Any, arr: Any, index: Any) -> Any:
    """Ask for the cache line of flat element ``index`` of C-contiguous ``arr`` (a hint:
    never faults, so it may point past the end)."""
    sig = types.void(arr, index)

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        data = context.make_array(signature.args[0])(context, builder, args[0]).data
        ptr = builder.bitcast(builder.gep(data, [args[1]]), ir.IntType(8).as_pointer())
        i32 = ir.IntType(32)
        fnty = ir.FunctionType(ir.VoidType(), [ptr.type, i32, i32, i32])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.prefetch.p0i8")
        # read, keep in all cache levels, data cache
        builder.call(fn, [ptr, ir.Constant(i32, 0), ir.Constant(i32, 3), ir.Constant(i32, 1)])
        return context.get_dummy_value()

    return sig, codegen


_prefetch: Any = intrinsic(_prefetch_typing)  # Any: mypy cannot type the intrinsic


@njit(nogil=True, fastmath=_FAST, cache=True)
def _pair_dots(f: Any, a: int, b: int, q: Any, g: int, out: Any, oa: int, ob: int) -> None:
    """Rows ``g..g+3`` of ``q`` dotted with voxels ``a`` and ``b``, into ``out`` columns
    ``oa`` and ``ob``. Two voxels at once: each q value loaded serves two products (four
    voxels at once measured slower: more registers, no fewer conversions)."""
    s0 = s1 = s2 = s3 = t0 = t1 = t2 = t3 = np.float32(0.0)
    for c in range(f.shape[1]):
        x = _half_to_float(f[a, c])
        y = _half_to_float(f[b, c])
        q0, q1, q2, q3 = q[g, c], q[g + 1, c], q[g + 2, c], q[g + 3, c]
        s0 += x * q0
        s1 += x * q1
        s2 += x * q2
        s3 += x * q3
        t0 += y * q0
        t1 += y * q1
        t2 += y * q2
        t3 += y * q3
    # Written second first: an odd last voxel paired with itself gets its own sums.
    out[g, ob], out[g + 1, ob], out[g + 2, ob], out[g + 3, ob] = t0, t1, t2, t3
    out[g, oa], out[g + 1, oa], out[g + 2, oa], out[g + 3, oa] = s0, s1, s2, s3


_AHEAD = 16  # voxels: the features are requested this far ahead of the multiply-adds


@njit(nogil=True, fastmath=_FAST, cache=True)
def _half_dots(f: Any, q: Any, out: Any, lo: int, hi: int) -> None:
    d = f.shape[1]
    for j in range(lo, hi, 2):
        # The hardware prefetcher alone leaves the loop waiting on memory part of the
        # time: the two voxels _AHEAD on are asked for now (one hint per 64-byte line).
        for off in range(0, 2 * d, 32):
            _prefetch(f, (j + _AHEAD) * d + off)
        k = min(j + 1, hi - 1)  # an odd last voxel is paired with itself
        for g in range(0, q.shape[0], ROWS):
            _pair_dots(f, j, k, q, g, out, j - lo, k - lo)


def half_dots(features: NDArray[np.float16], q: NDArray[np.float32], out: NDArray[np.float32],
              lo: int, hi: int) -> None:
    """``out[:, :hi - lo] = q @ features[lo:hi].T`` in float32, without the GIL.

    ``features`` must be C-contiguous ``(n, d)`` float16; ``q`` C-contiguous ``(k, d)``
    float32 with ``k`` a multiple of :data:`ROWS` (pad with zero rows); ``out`` at
    least ``(k, hi - lo)``.
    """
    if q.shape[0] % ROWS or q.shape[1] != features.shape[1] or out.shape[0] < q.shape[0]:
        raise ValueError("q must have a multiple of 4 rows of the features' width")
    if not 0 <= lo <= hi <= len(features) or out.shape[1] < hi - lo:
        raise ValueError("voxels lo..hi must lie in the map and fit in out")
    if lo < hi:
        _half_dots(features.view(np.uint16), q, out, lo, hi)


@njit(nogil=True, fastmath=_FAST, cache=True)
def _vec_dots(f: Any, q: Any, out: Any, lo: int, hi: int) -> None:
    d = f.shape[1]
    for j in range(lo, hi):
        for off in range(0, d, 32):  # one hint per 64-byte line of the voxel _AHEAD on
            _prefetch(f, (j + _AHEAD) * d + off)
        s = np.float32(0.0)
        for c in range(d):
            s += _half_to_float(f[j, c]) * q[c]
        out[j - lo] = s


def vec_dots(features: NDArray[np.float16], q: NDArray[np.float32], out: NDArray[np.float32],
             lo: int, hi: int) -> None:
    """``out[:hi - lo] = features[lo:hi] @ q`` in float32 for one vector ``q`` (d,),
    without the GIL: :func:`half_dots` for a single row, which streams the features with
    one multiply-add per value (the query when the map keeps its products with the
    background concepts, :meth:`~clue.mapping.voxel_map.VoxelMap.set_probes`)."""
    if q.shape != (features.shape[1],) or not 0 <= lo <= hi <= len(features) \
            or out.shape[0] < hi - lo:
        raise ValueError("q must be (d,), voxels lo..hi lie in the map and fit in out")
    if lo < hi:
        _vec_dots(features.view(np.uint16), q, out, lo, hi)


@njit(nogil=True, fastmath=_FAST, cache=True)
def _block_dots(x: Any, p: Any, out: Any) -> None:
    for u in range(x.shape[0]):
        for g in range(0, p.shape[0], ROWS):  # four probes per pass over the row
            s0 = s1 = s2 = s3 = np.float32(0.0)
            for c in range(x.shape[1]):
                v = x[u, c]
                s0 += v * p[g, c]
                s1 += v * p[g + 1, c]
                s2 += v * p[g + 2, c]
                s3 += v * p[g + 3, c]
            out[g, u], out[g + 1, u], out[g + 2, u], out[g + 3, u] = s0, s1, s2, s3


def block_dots(rows: NDArray[np.float32], probes: NDArray[np.float32],
               out: NDArray[np.float32]) -> None:
    """``out[:, :m] = probes @ rows.T`` for a block of ``m`` float32 feature rows.

    Each product is summed in one fixed order whatever the other rows are, so the
    products a map keeps up to date frame by frame, block by block, equal those it
    computes for all its voxels at once (a loaded map). ``probes`` (k, d) must have a
    multiple of 4 rows (pad with zero rows); ``out`` at least (k, m).
    """
    if probes.shape[0] % ROWS or probes.shape[1] != rows.shape[1] \
            or out.shape[0] < probes.shape[0] or out.shape[1] < rows.shape[0]:
        raise ValueError("probes must be a multiple of 4 rows as wide as rows, out (k, m)")
    if len(rows) and len(probes):
        _block_dots(rows, probes, out)


@njit(nogil=True, cache=True)
def _fuse_rows(f: Any, rows: Any, old_w: Any, new_w: Any, indptr: Any, cols: Any,
               counts: Any, table: Any, out: Any, a: int, b: int) -> None:
    for u in range(a, b):
        r, o, n, acc = rows[u], old_w[u], new_w[u], out[u - a]
        acc[:] = 0.0
        for k in range(indptr[u], indptr[u + 1]):  # the pixel sum, as scipy's csr @ dense
            w, t = counts[k], cols[k]
            for c in range(acc.shape[0]):
                acc[c] += w * table[t, c]
        for c in range(acc.shape[0]):
            m = _half_to_float(f[r, c]) * o  # mul, add, div: each rounded, as in torch
            m = m + acc[c]
            h = _float_to_half(m / n)
            f[r, c] = h
            acc[c] = _half_to_float(h)


def fuse_rows(features: NDArray[np.float16], rows: NDArray[np.intp], old_w: NDArray[np.float32],
              new_w: NDArray[np.float32], indptr: NDArray[np.intp], cols: NDArray[np.intp],
              counts: NDArray[np.float32], table: NDArray[np.float32], out: NDArray[np.float32],
              a: int, b: int) -> None:
    """Running mean of voxels ``a..b-1`` of a frame, in place in ``features``.

    Voxel ``u`` lives in row ``rows[u]``; its pixels are the CSR entries
    ``indptr[u]..indptr[u+1]``: ``counts`` pixels with feature ``table[cols]``. Its
    feature becomes ``(feature * old_w[u] + pixel sum) / new_w[u]`` rounded to float16,
    and ``out[u - a]`` receives that float16 value as float32 (for its norm).
    """
    d = features.shape[1]
    if table.shape[1] != d or out.shape[1] != d or out.shape[0] < b - a:
        raise ValueError("features, table and out must be as wide, out b - a rows deep")
    if not 0 <= a <= b <= len(rows) or len(indptr) <= b:
        raise ValueError("voxels a..b must lie in rows and indptr")
    if b == a:
        return
    # The kernel does not check its indices (numba does not by default): check them here.
    r, k = rows[a:b], cols[indptr[a]:indptr[b]]
    if (r.min() < 0 or r.max() >= len(features)
            or (len(k) and (k.min() < 0 or k.max() >= len(table)))):
        raise IndexError("a row or feature index lies outside features or table")
    _fuse_rows(features.view(np.uint16), rows, old_w, new_w, indptr, cols, counts, table, out,
               a, b)


@njit(nogil=True, cache=True)
def _mark_ray_cells(free: Any, slices: Any, n_slices: int, slice_h: float, base: float,
                    cam: Any, delta: Any, n: Any, t_end: Any, z_max: float, origin: Any,
                    inv: float, nx: int, ny: int) -> None:
    size = nx * ny
    for i in range(len(n)):
        steps = max(n[i], 1)
        for k in range(n[i]):
            t = (k / steps) * t_end[i]
            z = cam[2] + t * delta[i, 2]
            low = z <= z_max
            s = int((z - base) / slice_h) if z > base else n_slices
            if low or s < n_slices:
                ix = int((cam[0] + t * delta[i, 0] - origin[0]) * inv)
                iy = int((cam[1] + t * delta[i, 1] - origin[1]) * inv)
                if not (0 <= ix < nx and 0 <= iy < ny):
                    raise IndexError("a ray sample lies outside the grid")
                if low:
                    free[iy * nx + ix] = True
                if s < n_slices:
                    slices[s * size + iy * nx + ix] = True


def mark_ray_cells(free: NDArray[np.bool_], cam: NDArray[np.float64],
                   delta: NDArray[np.float64], n: NDArray[np.intp], t_end: NDArray[np.float64],
                   z_max: float, origin: NDArray[np.float64], resolution: float,
                   shape: tuple[int, int], slices: NDArray[np.bool_] | None = None,
                   slice_h: float = 0.1, slice_base: float = 0.0) -> None:
    """Mark in ``free`` (a flat ``shape`` grid of cells ``resolution`` wide from
    ``origin``) the cell of each of ray ``i``'s samples ``cam + t * delta[i]``,
    ``t = k / n[i] * t_end[i]`` for ``k < n[i]``, that lie at most ``z_max`` high. With
    ``slices`` (``K`` such grids, flat, one after the other), each sample above
    ``slice_base`` also marks its cell in slice ``(z - slice_base) // slice_h`` of it, if
    there is one."""
    size = shape[0] * shape[1]
    if free.shape != (size,) or delta.shape != (len(n), 3) or len(t_end) != len(n) or (
            slices is not None and (slices.ndim != 1 or len(slices) % size)):
        raise ValueError("free must be the flat grid, slices K of them, delta (n, 3), "
                         "t_end (n,)")
    _mark_ray_cells(free, np.zeros(0, bool) if slices is None else slices,
                    0 if slices is None else len(slices) // size, float(slice_h),
                    float(slice_base),
                    np.asarray(cam, np.float64), np.ascontiguousarray(delta, np.float64),
                    np.asarray(n, np.intp), np.asarray(t_end, np.float64), float(z_max),
                    np.asarray(origin, np.float64), 1.0 / resolution, shape[1], shape[0])


@njit(nogil=True, cache=True)
def _pixel_voxels(depth: Any, index: Any, stride: int, cols: Any, rows_y: Any, rot: Any,
                  trans: Any, voxel: Any, max_depth: float, ijk: Any, rows: Any) -> int:
    h, w = depth.shape
    r00, r01, r02 = rot[0, 0], rot[0, 1], rot[0, 2]
    r10, r11, r12 = rot[1, 0], rot[1, 1], rot[1, 2]
    r20, r21, r22 = rot[2, 0], rot[2, 1], rot[2, 2]
    t0, t1, t2 = trans[0], trans[1], trans[2]
    n = 0
    for v in range(0, h, stride):
        fy = rows_y[v]
        for u in range(0, w, stride):
            d = depth[v, u]
            if not (d > 0 and d <= max_depth):  # no return (0, nan) or beyond range
                continue
            r = index[v, u]
            if r < 0:  # no feature there (sky)
                continue
            x = cols[u] * d
            y = fy * d
            # Per axis: the float64 sum rounded to float32, then a float32 division.
            q0 = np.float32(r00 * x + r01 * y + r02 * d + t0) / voxel
            q1 = np.float32(r10 * x + r11 * y + r12 * d + t1) / voxel
            q2 = np.float32(r20 * x + r21 * y + r22 * d + t2) / voxel
            i0, i1, i2 = np.int64(q0), np.int64(q1), np.int64(q2)  # truncated; floor below
            ijk[0, n] = i0 - 1 if q0 < i0 else i0
            ijk[1, n] = i1 - 1 if q1 < i1 else i1
            ijk[2, n] = i2 - 1 if q2 < i2 else i2
            rows[n] = r
            n += 1
    return n


@njit(nogil=True, cache=True)
def _local_keys(ijk: Any, rows: Any, lo0: int, lo1: int, lo2: int, e1: int, e2: int,
                n_feat: int, out: Any) -> None:
    for k in range(len(rows)):
        local = ((ijk[0, k] - lo0) * e1 + (ijk[1, k] - lo1)) * e2 + (ijk[2, k] - lo2)
        out[k] = local * n_feat + rows[k]


def pixel_voxels(depth: NDArray[np.float32], index: NDArray[np.integer], stride: int,
                 intrinsics: tuple[float, float, float, float], cam_to_world: NDArray[np.floating],
                 voxel_size: float, max_depth: float
                 ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The voxel of every ``stride``-th pixel with a depth return within ``max_depth``
    and a feature row (``index >= 0``): ``(3, n)`` voxel indices and the ``n`` rows.

    The same arithmetic as :meth:`clue.types.Frame.points_world` followed by the voxel
    map's flooring (float64 back-projection rounded to float32, then a float32 division
    by the voxel size), in one pass that materialises neither the points nor the pixel
    indices of the pixels it drops."""
    if depth.shape != index.shape or depth.ndim != 2:
        raise ValueError(f"depth {depth.shape} and index {index.shape} must be one (h, w)")
    if stride < 1:
        raise ValueError("stride must be >= 1")
    fx, fy, cx, cy = (float(v) for v in intrinsics)
    h, w = depth.shape
    cap = len(range(0, h, stride)) * len(range(0, w, stride))
    ijk = np.empty((3, cap), np.int64)
    rows = np.empty(cap, np.int64)
    m = np.asarray(cam_to_world, np.float64)
    # (u - cx) / fx per column and (v - cy) / fy per row: the values points_world
    # computes per pixel, computed once.
    cols = (np.arange(w) - cx) / fx
    rows_y = (np.arange(h) - cy) / fy
    n = _pixel_voxels(np.ascontiguousarray(depth, np.float32), np.ascontiguousarray(index),
                      int(stride), cols, rows_y, np.ascontiguousarray(m[:3, :3]),
                      np.ascontiguousarray(m[:3, 3]), np.float32(voxel_size), float(max_depth),
                      ijk, rows)
    return ijk[:, :n], rows[:n]


def local_keys(ijk: NDArray[np.int64], rows: NDArray[np.int64], lo: NDArray[np.int64],
               ext: NDArray[np.int64], n_feat: int, dtype: type[np.int32] | type[np.int64]
               ) -> NDArray[np.integer]:
    """``(local voxel index) * n_feat + row`` per pixel, the voxel index relative to the
    box from ``lo`` of extent ``ext`` that holds ``ijk`` (x slowest, z fastest), as
    ``dtype`` (int32 when the caller knows that ``ext.prod() * n_feat`` fits)."""
    out = np.empty(len(rows), dtype)
    if len(rows):
        _local_keys(ijk, rows, int(lo[0]), int(lo[1]), int(lo[2]), int(ext[1]), int(ext[2]),
                    int(n_feat), out)
    return out


@njit(nogil=True, fastmath=_FAST, cache=True)
def _segment_cosines(codes: Any, seg: Any, slot: Any, feats: Any, inv: Any, alpha: Any,
                     w: Any, qhot: Any, out: Any, lo: int, hi: int) -> None:
    k = codes.shape[1]
    nq, d = qhot.shape
    hot = len(slot) > 0
    for j in range(lo, hi):
        s = slot[j] if hot else -1
        if inv[j] == 0.0:  # a zero feature: every cosine is 0, as in the exact map
            for i in range(nq):
                out[i, j - lo] = 0.0
        elif s >= 0:  # still exact (in view while the map is being built)
            for i in range(nq):
                e = np.float32(0.0)
                for c in range(d):
                    e += _half_to_float(feats[s, c]) * qhot[i, c]
                out[i, j - lo] = e * inv[j]
        else:  # q . û = alpha + w . c: the code stands for a unit feature
            g = seg[j]
            for i in range(nq):
                a = alpha[g, i]
                for t in range(k):
                    a += w[g, i, t] * np.float32(codes[j, t])
                out[i, j - lo] = a


def segment_cosines(codes: NDArray[np.int8], seg: NDArray[np.uint16], slot: NDArray[np.int32],
                    feats: NDArray[np.float16], inv: NDArray[np.float32],
                    tables: tuple[NDArray[np.float32], ...], qhot: NDArray[np.float32],
                    out: NDArray[np.float32], lo: int, hi: int) -> None:
    """``out[:, :hi - lo]`` = the cosines of voxels ``lo..hi-1`` of a compressed map
    with the unit query rows ``qhot`` (K, d), without the GIL.

    A voxel with ``slot[j] >= 0`` is exact: its float16 feature is ``feats[slot[j]]``,
    scaled by ``inv[j]``; the others are ``codes`` of segment ``seg[j]``, scored through
    ``tables`` = ``(alpha, w)``, :meth:`SegmentCodes.tables` of ``qhot`` (``slot`` empty:
    every voxel is a code). A code's cosine is ``q . û`` as it is: the feature it codes
    was a unit vector, and dividing by ``|û|`` (< 1 by what the code leaves out)
    raised every cosine of a voxel by the same factor, the concept's and not the
    background concepts' (those the map keeps exact), so look-alikes rose into the
    candidates (the fire station's extinguishers for "fire hose")."""
    alpha, w = tables
    n, k = codes.shape
    nq, d = qhot.shape
    ns = len(alpha)
    if alpha.shape != (ns, nq) or w.shape != (ns, nq, k) \
            or len(seg) < n or (len(slot) and len(slot) < n) \
            or len(inv) < n or (len(feats) and feats.shape[1] != d) or nq < 1 \
            or out.shape[0] < nq:
        raise ValueError("codes, segments, slots, tables and query rows do not fit")
    if not 0 <= lo <= hi <= n or out.shape[1] < hi - lo:
        raise ValueError("voxels lo..hi must lie in the map and fit in out")
    if lo < hi:
        if len(slot):
            cold = slot[lo:hi] < 0
            if int(slot[lo:hi].max()) >= len(feats):
                raise IndexError("a slot lies outside the exact features")
            if cold.any() and int(seg[lo:hi][cold].max()) >= ns:
                raise IndexError("a segment id lies outside the codebooks")
        elif int(seg[lo:hi].max()) >= ns:
            raise IndexError("a segment id lies outside the codebooks")
        _segment_cosines(codes, seg, slot, feats.view(np.uint16), inv, alpha, w, qhot, out, lo,
                         hi)


@njit(nogil=True, cache=True)
def _match(keys: Any, delta: int, out: Any) -> None:
    """``out[i]`` = the index of ``keys[i] + delta`` in sorted ``keys``, or -1: one sweep,
    as the shifted keys are sorted too."""
    n = len(keys)
    j = 0
    for i in range(n):
        want = keys[i] + delta
        while j < n and keys[j] < want:
            j += 1
        if j == n:
            out[i:] = -1
            return
        out[i] = j if keys[j] == want else -1


@njit(cache=True)
def _find_root(parent: Any, i: int) -> int:
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(nogil=True, cache=True)
def _lattice_totals(keys: Any, order: Any, deltas: Any, weight: Any) -> Any:
    """Each point's weight plus its neighbours' (in the sorted keys' order), summed in
    the order of ``deltas``."""
    n = len(keys)
    nb = np.empty(n, np.int64)
    total = weight[order].astype(np.float64)
    for d in deltas:
        if d == 0:
            continue
        _match(keys, d, nb)
        for i in range(n):
            if nb[i] >= 0:
                total[i] += weight[order[nb[i]]]
    return total


@njit(nogil=True, cache=True)
def _lattice_labels(keys: Any, order: Any, deltas: Any, core: Any, use_core: bool,
                    out: Any) -> None:
    """DBSCAN with the given ``core`` points (``use_core``; in the sorted keys' order),
    or connected components, on lattice points."""
    n = len(keys)
    nb = np.empty(n, np.int64)
    parent = np.arange(n)
    for d in deltas:
        if d <= 0:  # each pair once (the offsets come in +- pairs)
            continue
        _match(keys, d, nb)
        for i in range(n):
            j = nb[i]
            if j >= 0 and core[i] and core[j]:
                a, b = _find_root(parent, i), _find_root(parent, j)
                if a != b:
                    parent[max(a, b)] = min(a, b)
    # Clusters numbered by their first point in the caller's order (as sklearn and
    # scipy number them), each point of a cluster labelled with it.
    first = np.full(n, n, np.int64)
    for i in range(n):
        if core[i]:
            r = _find_root(parent, i)
            first[r] = min(first[r], order[i])
    roots = np.flatnonzero(first < n)
    rank = np.argsort(first[roots])
    label_of = np.full(n, -1, np.int64)
    for k in range(len(rank)):
        label_of[roots[rank[k]]] = k
    lab = np.full(n, -1, np.int64)
    for i in range(n):
        if core[i]:
            lab[i] = label_of[_find_root(parent, i)]
    if use_core:  # a border point joins the first-numbered cluster among its core neighbours
        border = np.full(n, -1, np.int64)
        for d in deltas:
            if d == 0:
                continue
            _match(keys, d, nb)
            for i in range(n):
                j = nb[i]
                if j >= 0 and not core[i] and core[j] and (border[i] < 0 or lab[j] < border[i]):
                    border[i] = lab[j]
        for i in range(n):
            if not core[i]:
                lab[i] = border[i]
    for i in range(n):
        out[order[i]] = lab[i]


@njit(nogil=True, cache=True)
def _owner_pairs(keys: Any, order: Any, deltas: Any, owner: Any, least: int) -> Any:
    """The pairs (a, b), a < b, of owners whose voxels are neighbours, b >= ``least``,
    packed as a * (owners + 1) + b; ``owner`` in the caller's order (-1: none)."""
    n = len(keys)
    nb = np.empty(n, np.int64)
    span = np.int64(owner.max() + 1)
    found = set()
    found.add(np.int64(-1))  # typed as int64; taken out below
    for d in deltas:
        if d <= 0:  # each pair once (the offsets come in +- pairs)
            continue
        _match(keys, d, nb)
        for i in range(n):
            j = nb[i]
            if j < 0:
                continue
            a, b = owner[order[i]], owner[order[j]]
            if a < 0 or b < 0 or a == b:
                continue
            lo, hi = min(a, b), max(a, b)
            if hi >= least:
                found.add(np.int64(lo) * span + hi)
    found.discard(np.int64(-1))
    out = np.empty(len(found), np.int64)
    for k, v in enumerate(found):
        out[k] = v
    return out


def _sorted_keys(keys: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int64]] | None:
    """The order that sorts ``keys`` and the sorted keys; None where two are equal."""
    order = np.argsort(keys, kind="stable")
    sk = np.ascontiguousarray(keys[order])
    if len(sk) > 1 and bool(np.any(sk[1:] == sk[:-1])):
        return None
    return order.astype(np.int64), sk


def lattice_weights(keys: NDArray[np.int64], deltas: NDArray[np.int64],
                    weight: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """Each voxel's weight plus those of its neighbours at the key offsets ``deltas``
    (the neighbour weight DBSCAN compares with its ``min_samples``), in the order of
    ``keys``; None where two points are one voxel. Summed in the order of ``deltas``:
    a sum that lands within rounding of the threshold may differ from sklearn's in its
    last bit (:func:`lattice_labels`)."""
    n = len(keys)
    if n == 0:
        return np.zeros(0, np.float64)
    sorted_ = _sorted_keys(keys)
    if sorted_ is None:
        return None
    order, sk = sorted_
    total = _lattice_totals(sk, order, np.asarray(deltas, np.int64),
                            np.ascontiguousarray(weight, np.float64))
    out = np.empty(n, np.float64)
    out[order] = total
    return out


def lattice_owner_pairs(keys: NDArray[np.int64], deltas: NDArray[np.int64],
                        owner: NDArray[np.intp], least: int = 0) -> NDArray[np.intp] | None:
    """Which owners touch: the pairs ``(a, b)``, ``a < b``, ``b >= least``, sorted, of
    owners (``owner[i]`` of voxel ``i``; -1: none) with voxels at one of the key offsets
    ``deltas`` from each other; one sweep of the sorted keys per offset, so a lawn's
    million voxels need no tree. None where two points are one voxel."""
    sorted_ = _sorted_keys(keys)
    if sorted_ is None:
        return None
    if len(keys) == 0 or int(np.max(owner)) < 0:
        return np.zeros((0, 2), np.intp)
    order, sk = sorted_
    packed = np.sort(_owner_pairs(sk, order, np.asarray(deltas, np.int64),
                                  np.ascontiguousarray(owner, np.int64), int(least)))
    span = int(np.max(owner)) + 1
    return np.stack([packed // span, packed % span], axis=1).astype(np.intp)


def lattice_labels(keys: NDArray[np.int64], deltas: NDArray[np.int64],
                   weight: NDArray[np.float64] | None, min_weight: float, strict: bool = True,
                   core: NDArray[np.bool_] | None = None) -> NDArray[np.intp] | None:
    """Cluster labels of voxels with packed keys ``keys``
    (:func:`~clue.mapping.voxel_map.pack_keys`), whose neighbours are the voxels at the
    key offsets ``deltas`` (0 included, in +- pairs): with ``weight``, DBSCAN's (core:
    the weights of itself and its neighbours reach ``min_weight``; noise -1); with
    ``core`` (in the order of ``keys``), DBSCAN's with those core points; else
    connected components. Numbered as sklearn's DBSCAN and scipy's
    ``connected_components`` number them: by each cluster's first point.

    None where two points are one voxel, or (``strict``, with ``weight``) where a
    neighbour weight lies within rounding of ``min_weight``: sklearn sums a
    neighbourhood in its tree's order, so the last bit of such a sum, and whether it
    reaches ``min_weight``, depends on that order (not ``strict``: this sum decides;
    a caller that knows sklearn's sums passes ``core``)."""
    n = len(keys)
    out = np.full(n, -1, np.intp)
    if n == 0:
        return out
    sorted_ = _sorted_keys(keys)
    if sorted_ is None:
        return None
    order, sk = sorted_
    dl = np.asarray(deltas, np.int64)
    use_core = weight is not None or core is not None
    if core is not None:
        mask = np.ascontiguousarray(np.asarray(core, np.bool_)[order])
    elif weight is not None:
        total = _lattice_totals(sk, order, dl, np.ascontiguousarray(weight, np.float64))
        if strict and bool(np.any(np.abs(total - min_weight)
                                  <= 1e-9 * max(1.0, float(min_weight)))):
            return None
        mask = total >= min_weight
    else:
        mask = np.ones(n, np.bool_)
    _lattice_labels(sk, order, dl, mask, use_core, out)
    return out


@njit(nogil=True, cache=True)
def _side_sums(f: Any, side: Any, out: Any) -> None:
    """``out[0]``, ``out[1]``: the sums of the rows of ``f`` off and on ``side``, each
    row added in turn (as numpy sums a column), started from the first row."""
    n, d = f.shape
    seen = np.zeros(2, np.bool_)
    for i in range(n):
        k = 1 if side[i] else 0
        if seen[k]:
            for x in range(d):
                out[k, x] += f[i, x]
        else:
            for x in range(d):
                out[k, x] = f[i, x]
            seen[k] = True


def side_means(f: NDArray[np.float32], side: NDArray[np.bool_]
               ) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """``f[~side].mean(axis=0), f[side].mean(axis=0)``, bit for bit, in one pass and
    without copying the rows (a 2-means step on a lawn's 16,384 sampled features copied
    25 MB of fresh memory for each of its ten steps)."""
    f = np.ascontiguousarray(f, np.float32)
    side = np.ascontiguousarray(side, np.bool_)
    if f.ndim != 2 or len(side) != len(f):
        raise ValueError("one side flag per row")
    out = np.zeros((2, f.shape[1]), np.float32)
    _side_sums(f, side, out)
    on = int(side.sum())
    # numpy's mean: the float32 sum divided by the count (an intp), rounded to float32
    return (np.true_divide(out[0], np.intp(len(f) - on), out=out[0], casting="unsafe"),
            np.true_divide(out[1], np.intp(on), out=out[1], casting="unsafe"))


@njit(nogil=True, fastmath=_FAST, cache=True)
def _segment_decode(codes: Any, seg: Any, means: Any, bases: Any, scales: Any,
                    out: Any) -> None:
    k = codes.shape[1]
    d = means.shape[1]
    for j in range(codes.shape[0]):
        g = seg[j]
        for x in range(d):
            out[j, x] = means[g, x]
        for t in range(k):
            c = np.float32(codes[j, t]) * scales[g, t]
            if c != 0.0:
                for x in range(d):
                    out[j, x] += c * _half_to_float(bases[g, t, x])


def segment_decode(codes: NDArray[np.int8], seg: NDArray[np.integer],
                   means: NDArray[np.float32], bases: NDArray[np.float16],
                   scales: NDArray[np.float32]) -> NDArray[np.float32]:
    """``means[seg] + (codes * scales[seg]) @ bases[seg]`` row by row, ``(n, d)``: the
    features a compressed map's codes stand for, without gathering a basis per row."""
    n, k = codes.shape
    if len(seg) != n or bases.shape[1:] != (k, means.shape[1]) or scales.shape[1] != k \
            or len(bases) != len(means) or len(scales) != len(means):
        raise ValueError("codes, segments and codebooks do not fit")
    if n and (int(seg.min()) < 0 or int(seg.max()) >= len(means)):
        raise IndexError("a segment id lies outside the codebooks")
    out = np.empty((n, means.shape[1]), np.float32)
    if n:
        _segment_decode(np.ascontiguousarray(codes), np.ascontiguousarray(seg),
                        np.ascontiguousarray(means), np.ascontiguousarray(bases).view(np.uint16),
                        np.ascontiguousarray(scales), out)
    return out
