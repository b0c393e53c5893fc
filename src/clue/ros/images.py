"""``sensor_msgs/Image`` and ``sensor_msgs/CompressedImage`` into arrays: colour as
(H, W, 3) uint8 RGB, depth as (H, W) float32 metres (0 = no return), instance masks as
their 16-bit ids.

A message is either a deserialised bag message (attributes, ``data`` a byte array) or
a rosbridge JSON message (a dict, ``data`` base64 as rosbridge sends ``uint8[]``): both
are read through the same functions.

Raw encodings: ``rgb8``, ``bgr8``, ``rgba8``, ``bgra8``, ``mono8``, ``8UC3``, ``16UC1``,
``mono16``, ``32FC1`` (REP 118: depth ``16UC1`` in millimetres or ``32FC1`` in metres).
Compressed colour is what ``compressed_image_transport`` writes (JPEG or PNG; the format
string, e.g. ``"bgr8; jpeg compressed bgr8"``, only says what it was made from: the
decoded picture is RGB either way). Compressed depth is ``compressed_depth_image_transport``'s
``compressedDepth`` PNG: a 12-byte header (a format id and two float32 quantisation
parameters) before a 16-bit PNG, which holds ``16UC1`` millimetres as they are and
``32FC1`` metres as quantised inverse depth ``a / (d - b)``; its ``rvl`` codec is not read.
"""

from __future__ import annotations

import binascii
import io
import struct
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.ros import RosDataError

_KINDS = {"rgb8": ("u1", 3), "bgr8": ("u1", 3), "rgba8": ("u1", 4), "bgra8": ("u1", 4),
          "mono8": ("u1", 1), "8UC3": ("u1", 3), "16UC1": ("u2", 1), "mono16": ("u2", 1),
          "32FC1": ("f4", 1)}


def field(msg: Any, name: str) -> Any:
    """A field of a bag message (attribute) or a rosbridge message (key)."""
    if isinstance(msg, dict):
        if name not in msg:
            raise RosDataError(f"the message has no field {name!r} (has: {', '.join(msg)})")
        return msg[name]
    return getattr(msg, name)


def is_compressed(msg: Any) -> bool:
    """A ``sensor_msgs/CompressedImage`` (``format`` and ``data``, no size fields)."""
    return ("format" in msg) if isinstance(msg, dict) else hasattr(msg, "format")


def payload(data: Any) -> NDArray[np.uint8]:
    """The bytes of a ``uint8[]`` field: base64 text (rosbridge), a list of numbers
    (rosbridge accepts those too), bytes or an array (a bag)."""
    if isinstance(data, str):
        try:  # binascii directly: b64decode(validate=True) runs a regex over it first
            return np.frombuffer(binascii.a2b_base64(data), np.uint8)
        except (binascii.Error, ValueError):
            raise RosDataError("image data is neither base64 nor bytes") from None
    if isinstance(data, bytes | bytearray | memoryview):
        return np.frombuffer(data, np.uint8)
    arr = np.asarray(data)
    if arr.dtype != np.uint8:
        arr = arr.astype(np.uint8)
    return arr.ravel()


def pixels(msg: Any, topic: str) -> NDArray[Any]:
    """A raw ``sensor_msgs/Image`` as an (H, W[, C]) array of its own type."""
    enc = str(field(msg, "encoding"))
    if enc not in _KINDS:
        raise RosDataError(f"{topic}: image encoding {enc!r} is not supported (have: "
                           f"{', '.join(_KINDS)})")
    kind, ch = _KINDS[enc]
    dt = np.dtype(kind).newbyteorder(">" if field(msg, "is_bigendian") else "<")
    h, w, step = int(field(msg, "height")), int(field(msg, "width")), int(field(msg, "step"))
    data = payload(field(msg, "data"))
    if h <= 0 or w <= 0 or step < w * ch * dt.itemsize or len(data) < h * step:
        raise RosDataError(f"{topic}: image of {w}x{h} px ({enc}) holds {len(data)} bytes "
                           f"with a row step of {step}: truncated")
    rows = data[: h * step].reshape(h, step)[:, : w * ch * dt.itemsize]
    img = np.ascontiguousarray(rows).view(dt).reshape(h, w, ch)
    img = img.astype(dt.newbyteorder("="), copy=False)  # a copy only to swap bytes
    return img[..., 0] if ch == 1 else img


def _decoded(data: NDArray[np.uint8], topic: str) -> Any:
    from PIL import Image, UnidentifiedImageError

    try:
        img = Image.open(io.BytesIO(data.tobytes()))
        img.load()
    except (UnidentifiedImageError, OSError, ValueError) as e:
        raise RosDataError(f"{topic}: a compressed image that does not decode "
                           f"({type(e).__name__}: {' '.join(str(e).split())[:120]})") from None
    return img


def rgb(msg: Any, topic: str) -> NDArray[np.uint8]:
    """A colour image, raw or compressed, as RGB."""
    if is_compressed(msg):
        img = _decoded(payload(field(msg, "data")), topic)
        return np.ascontiguousarray(np.asarray(img.convert("RGB"), np.uint8))
    img_arr = pixels(msg, topic)
    enc = str(field(msg, "encoding"))
    if img_arr.dtype != np.uint8:
        raise RosDataError(f"{topic}: a colour topic with {enc!r} images")
    if img_arr.ndim == 2:
        return np.repeat(img_arr[..., None], 3, axis=2)
    img_arr = img_arr[..., :3]
    return np.ascontiguousarray(img_arr[..., ::-1] if enc.startswith("bgr") else img_arr)


def depth_m(msg: Any, topic: str) -> NDArray[np.float32]:
    """A depth image, raw or ``compressedDepth``, in metres (0 = no return)."""
    if is_compressed(msg):
        return _compressed_depth(msg, topic)
    img = pixels(msg, topic)
    if img.dtype == np.uint16:
        return img.astype(np.float32) / np.float32(1000.0)  # REP 118: millimetres
    if img.dtype == np.float32 and img.ndim == 2:
        return np.where(np.isfinite(img) & (img > 0), img, np.float32(0))
    raise RosDataError(f"{topic}: depth images must be 16UC1 (mm) or 32FC1 (m), got "
                       f"{field(msg, 'encoding')!r}")


def _compressed_depth(msg: Any, topic: str) -> NDArray[np.float32]:
    fmt = str(field(msg, "format"))
    source = fmt.split(";")[0].strip()
    if "compressedDepth" not in fmt or source not in ("16UC1", "32FC1"):
        raise RosDataError(f"{topic}: compressed depth format {fmt!r}; CLUE reads "
                           "compressedDepth PNG of 16UC1 or 32FC1 depth")
    if "rvl" in fmt:
        raise RosDataError(f"{topic}: compressedDepth with the rvl codec is not read; "
                           "publish it with png (the format parameter of "
                           "compressed_depth_image_transport)")
    data = payload(field(msg, "data"))
    if len(data) < 12:
        raise RosDataError(f"{topic}: compressedDepth data of {len(data)} bytes has no header")
    _, quant_a, quant_b = struct.unpack("<iff", data[:12].tobytes())
    img = np.asarray(_decoded(data[12:], topic))
    if img.dtype != np.uint16 and img.dtype != np.int32:
        raise RosDataError(f"{topic}: compressedDepth PNG is {img.dtype}, not 16-bit")
    raw = img.astype(np.float64)
    if source == "16UC1":
        return (raw / 1000.0).astype(np.float32)
    out = np.zeros(raw.shape, np.float32)
    ok = raw > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        d = quant_a / (raw[ok] - quant_b)
    out[ok] = np.where(np.isfinite(d) & (d > 0), d, 0).astype(np.float32)
    return out


def compressed_png(rgb_img: NDArray[np.uint8]) -> bytes:
    """A PNG of an RGB image: ``CompressedImage`` data of format ``rgb8; png compressed``."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb_img).save(buf, format="PNG")
    return buf.getvalue()


def compressed_depth_png(depth: NDArray[np.float32], quantization: float = 100.0,
                         max_depth: float = 10.0) -> bytes:
    """``32FC1; compressedDepth png`` data of a depth image in metres, as
    ``compressed_depth_image_transport`` writes it with its default parameters
    (``depth_quantization`` 100, ``depth_max`` 10 m: about 2.5 mm steps at 5 m; depth
    beyond ``max_depth`` is written as no return)."""
    from PIL import Image

    quant_a = quantization * (quantization + 1.0)
    quant_b = 1.0 - quant_a / max_depth
    inv = np.zeros(depth.shape, np.uint16)
    ok = (depth > 0) & (depth < max_depth)
    inv[ok] = np.rint(quant_a / depth[ok] + quant_b).astype(np.uint16)
    buf = io.BytesIO()
    Image.fromarray(inv).save(buf, format="PNG")
    return struct.pack("<iff", 0, quant_a, quant_b) + buf.getvalue()
