"""Set-of-mark markers: where a map point falls in a frame, and the mark drawn there.

The robot inspects a candidate by pointing the camera at its focus point and marking
that point in the image it sends to the VLM, which is then asked about "the marked
object". The mark is a red ring with a white outline (visible on dark and light
surfaces alike) around a small crosshair whose centre is left open, so the pixel it
points at keeps its own colour.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from clue.types import Frame

RED = np.array([230, 20, 20], np.float64)
WHITE = np.array([255, 255, 255], np.float64)


def project(frame: Frame, xyz: NDArray[np.floating] | tuple[float, float, float]
            ) -> tuple[float, float] | None:
    """Pixel (u, v) of a map-frame point, or None when it is behind the camera or falls
    outside the image (OpenCV optical frame: x right, y down, z forward)."""
    p = np.asarray(xyz, np.float64)[:3]
    rot, trans = frame.cam_to_world[:3, :3], frame.cam_to_world[:3, 3]
    x, y, z = rot.T @ (p - trans)
    if z <= 1e-6:
        return None
    k = frame.intrinsics
    u, v = k.fx * x / z + k.cx, k.fy * y / z + k.cy
    # Pixel centres are integers: a point is in the image when it rounds onto a pixel.
    if not (-0.5 <= u < k.width - 0.5 and -0.5 <= v < k.height - 0.5):
        return None
    return float(u), float(v)


def back_project(frame: Frame, u: float, v: float, window: int = 2) -> NDArray[np.float64] | None:
    """The map-frame point under pixel (u, v): the median depth of a small window, so one
    missing or edge pixel does not throw it off; None where there is no depth."""
    h, w = frame.depth.shape
    iu, iv = round(u), round(v)
    if not (0 <= iu < w and 0 <= iv < h):
        return None
    win = frame.depth[max(iv - window, 0):iv + window + 1, max(iu - window, 0):iu + window + 1]
    d = win[win > 0]
    if d.size == 0:
        return None
    z = float(np.median(d))
    k = frame.intrinsics
    cam = np.array([(u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z])
    out: NDArray[np.float64] = frame.cam_to_world[:3, :3] @ cam + frame.cam_to_world[:3, 3]
    return out


def aim(frame: Frame, xyz: NDArray[np.floating] | tuple[float, float, float],
        near: float = 0.05, reach: float = 0.1, max_px: int = 48
        ) -> tuple[float, float] | None:
    """The pixel to mark for a map point: its projection, or, where the surface seen
    there lies more than ``near`` from the point, the pixel whose surface (back-projected
    through the frame's depth) lies nearest it, if within ``reach``.

    A map point is only as exact as a voxel: one a few centimetres above a remote
    lying on a sofa projects onto the sofa behind it, and the VLM, asked about the marked
    object, would describe the sofa. None where :func:`project` gives None."""
    uv = project(frame, xyz)
    if uv is None or frame.depth is None:
        return uv
    p = np.asarray(xyz, np.float64)[:3]
    rot, trans = frame.cam_to_world[:3, :3], frame.cam_to_world[:3, 3]
    k = frame.intrinsics
    depth_of_point = float((rot.T @ (p - trans))[2])
    r = min(max_px, int(np.ceil(k.fx * reach / max(depth_of_point, 1e-3))))
    h, w = frame.depth.shape
    u0, v0 = round(uv[0]), round(uv[1])
    c0, c1, r0, r1 = max(u0 - r, 0), min(u0 + r + 1, w), max(v0 - r, 0), min(v0 + r + 1, h)
    vs, us = np.mgrid[r0:r1, c0:c1]
    z = np.asarray(frame.depth[r0:r1, c0:c1], np.float64)
    ok = np.isfinite(z) & (z > 0)
    if not ok.any():
        return uv
    cam = np.stack([(us - k.cx) / k.fx * z, (vs - k.cy) / k.fy * z, z], axis=-1)
    dist = np.linalg.norm(cam @ rot.T + trans - p, axis=-1)
    dist[~ok] = np.inf
    here = dist[v0 - r0, u0 - c0]
    if here <= near:
        return uv
    best = np.unravel_index(int(np.argmin(dist)), dist.shape)
    if dist[best] > reach or dist[best] >= here:
        return uv
    return float(us[best]), float(vs[best])


def marker_radius(height: int, width: int) -> int:
    """Ring radius in pixels: about 3.5 % of the short side (8 px at 320x240)."""
    return max(5, round(0.035 * min(height, width)))


def draw_marker(rgb: NDArray[np.uint8], uv: tuple[float, float],
                label: str | None = None) -> NDArray[np.uint8]:
    """A copy of ``rgb`` with a set-of-mark marker at ``uv`` (and ``label`` beside it).

    Parts of the marker that fall outside the image are clipped.
    """
    out = np.array(rgb, dtype=np.uint8, copy=True)
    h, w = out.shape[:2]
    # Centred on the pixel the point rounds to: a crisp one-pixel crosshair.
    u, v = float(round(uv[0])), float(round(uv[1]))
    r = marker_radius(h, w)
    pad = r + 3
    c0, c1 = max(int(np.floor(u - pad)), 0), min(int(np.ceil(u + pad)) + 1, w)
    r0, r1 = max(int(np.floor(v - pad)), 0), min(int(np.ceil(v + pad)) + 1, h)
    if c0 < c1 and r0 < r1:
        ys, xs = np.mgrid[r0:r1, c0:c1]
        dx, dy = xs - u, ys - v
        dist = np.hypot(dx, dy)
        arm = max(r - 3, 3)
        ax, ay = np.abs(dx), np.abs(dy)
        # Crosshair arms from 2 px out to ``arm``; the centre stays open.
        cross = ((ax <= 0.5) & (ay >= 2) & (ay <= arm)) | ((ay <= 0.5) & (ax >= 2) & (ax <= arm))
        cross_edge = (((ax <= 1.5) & (ay >= 1) & (ay <= arm + 1))
                      | ((ay <= 1.5) & (ax >= 1) & (ax <= arm + 1)))
        ring = np.abs(dist - r) <= 1.0
        ring_edge = np.abs(dist - r) <= 2.2
        patch = out[r0:r1, c0:c1].astype(np.float64)
        patch[ring_edge | cross_edge] = WHITE
        patch[ring | cross] = RED
        out[r0:r1, c0:c1] = patch.astype(np.uint8)
    if label:
        out = _draw_label(out, label, u + r + 4, v - r - 4)
    return out


def _draw_label(rgb: NDArray[np.uint8], label: str, x: float, y: float) -> NDArray[np.uint8]:
    """``label`` in red on a white box with its top-left near (x, y), kept in the image."""
    from PIL import Image, ImageDraw  # a matplotlib dependency; only needed for labels

    img = Image.fromarray(rgb)
    draw = ImageDraw.Draw(img)
    left, top, right, bottom = draw.textbbox((0, 0), label)
    tw, th = right - left + 4, bottom - top + 4
    h, w = rgb.shape[:2]
    x0 = int(min(max(x, 0), max(w - tw, 0)))
    y0 = int(min(max(y, 0), max(h - th, 0)))
    draw.rectangle((x0, y0, x0 + tw - 1, y0 + th - 1), fill=(255, 255, 255))
    draw.text((x0 + 2 - left, y0 + 2 - top), label, fill=(230, 20, 20))
    return np.asarray(img, dtype=np.uint8).copy()
