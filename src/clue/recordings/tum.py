"""TUM RGB-D folders: ``rgb.txt``, ``depth.txt``, ``groundtruth.txt`` and the PNGs
they list (Sturm et al., IROS 2012, https://cvg.cit.tum.de/data/datasets/rgbd-dataset).

Lists hold ``timestamp filename`` lines (``#`` starts a comment); ``groundtruth.txt``
holds ``timestamp tx ty tz qx qy qz qw`` lines. Colour is 8-bit RGB PNG, depth a 16-bit
PNG of ``depth_scale`` (5000) steps per metre, 0 = no return. Streams are associated as
the TUM tools do: each colour image with the depth image and the pose nearest in time,
within ``max_dt`` seconds.

TUM folders do not carry intrinsics: they come from ``--intrinsics fx,fy,cx,cy`` or a
``camera.yaml`` (``fx``, ``fy``, ``cx``, ``cy``; optional ``depth_scale``) in the folder,
which ``clue world record`` writes. A recording of a simulated survey also has
``instance.txt`` listing 16-bit instance PNGs (instance id + 1; 0 = nothing) for the
simulated encoder.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.files import InputFileError, check_regular, read_text, read_yaml
from clue.recordings import DEFAULT_MAX_DT, RecordingError
from clue.recordings.common import ReadStats, intrinsics_from, parse_intrinsics
from clue.ros.tf import PoseTrack, pose_matrix, pose_parts
from clue.types import Frame, Intrinsics

DEPTH_SCALE = 5000.0  # TUM: 16-bit depth PNG values per metre
CAMERA_FILE = "camera.yaml"
MAX_LIST_BYTES = 200_000_000  # of rgb.txt & co (a million frames is ~60 MB)
MAX_CAMERA_BYTES = 100_000  # of camera.yaml: a handful of numbers
MAX_FRAME_PIXELS = 50_000_000  # of one image (an 8K camera has 33 M)


def encode_depth(depth: NDArray[np.float32], scale: float = DEPTH_SCALE
                 ) -> tuple[NDArray[np.uint16], int]:
    """Metres to TUM's 16-bit steps; returns the image and how many returns were too
    far for 16 bits (written as 0, no return)."""
    steps = np.rint(depth.astype(np.float64) * scale)
    far = steps > np.iinfo(np.uint16).max
    steps[far | ~np.isfinite(steps)] = 0
    return steps.astype(np.uint16), int(far.sum())


def decode_depth(png: NDArray[Any], scale: float = DEPTH_SCALE) -> NDArray[np.float32]:
    """TUM's 16-bit steps to metres (float32), as the reader sees them."""
    return png.astype(np.float32) / np.float32(scale)


# --------------------------------------------------------------------------- reading


@dataclass(frozen=True)
class _Entry:
    stamp: float
    value: str
    line: int


def _read_list(path: Path, fields: int, may_be_empty: bool = False
               ) -> list[tuple[float, list[str], int]]:
    """Non-comment lines of a TUM list: (timestamp, the other fields, line number)."""
    if not path.exists():
        raise RecordingError(f"{path}: no such file (a TUM folder has rgb.txt, depth.txt "
                             "and groundtruth.txt)")
    try:
        text = read_text(path, MAX_LIST_BYTES, "TUM list")
    except InputFileError as e:
        raise RecordingError(str(e)) from None
    out = []
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        want = "timestamp filename" if fields == 2 else "timestamp tx ty tz qx qy qz qw"
        if len(parts) != fields:
            raise RecordingError(f"{path} line {n}: expected '{want}', got {raw.strip()!r}")
        try:
            stamp = float(parts[0])
            if fields > 2:
                [float(v) for v in parts[1:]]
        except ValueError:
            raise RecordingError(f"{path} line {n}: expected '{want}' (numbers), got "
                                 f"{raw.strip()!r}") from None
        if not math.isfinite(stamp):
            raise RecordingError(f"{path} line {n}: timestamp {parts[0]!r} is not finite")
        out.append((stamp, parts[1:], n))
    if not out and not may_be_empty:
        raise RecordingError(f"{path}: no entries")
    return out


def _nearest(stamps: NDArray[np.float64], t: float) -> int:
    i = int(np.searchsorted(stamps, t))
    cands = [j for j in (i - 1, i) if 0 <= j < len(stamps)]
    return min(cands, key=lambda j: abs(stamps[j] - t))


class TumRecording:
    """A TUM RGB-D folder, checked on opening; :meth:`frames` reads its images."""

    def __init__(self, folder: Path, intrinsics: str | None = None,
                 max_dt: float = DEFAULT_MAX_DT) -> None:
        self.folder = folder = Path(folder)
        if not folder.is_dir():
            raise RecordingError(f"{folder}: no such folder (--tum takes a TUM RGB-D folder)")
        self.max_dt = max_dt
        self.stats = ReadStats()
        self._rgb = [_Entry(t, v[0], n) for t, v, n in _read_list(folder / "rgb.txt", 2)]
        depth = [_Entry(t, v[0], n) for t, v, n in _read_list(folder / "depth.txt", 2)]
        self._depth = sorted(depth, key=lambda e: e.stamp)
        self._depth_t = np.array([e.stamp for e in self._depth])
        inst_path = folder / "instance.txt"
        inst = [_Entry(t, v[0], n) for t, v, n in _read_list(inst_path, 2, True)] \
            if inst_path.is_file() else []
        self._inst = sorted(inst, key=lambda e: e.stamp)
        self._inst_t = np.array([e.stamp for e in self._inst])
        self.poses = PoseTrack()
        gt = folder / "groundtruth.txt"
        for t, v, n in _read_list(gt, 8):
            vals = [float(x) for x in v]
            try:
                self.poses.add(t, pose_matrix(vals[:3], vals[3:]))
            except ValueError as e:
                raise RecordingError(f"{gt} line {n}: {e}") from None
        self._camera = self._camera_file()
        self._intrinsics_text = intrinsics
        if intrinsics is not None:  # a typo fails now, not after the first image is read
            parse_intrinsics(intrinsics, 0, 0, "--intrinsics")
        scale = self._camera.get("depth_scale", DEPTH_SCALE)
        self.depth_scale = float(scale) if isinstance(scale, int | float) and not \
            isinstance(scale, bool) else math.nan
        if not (math.isfinite(self.depth_scale) and self.depth_scale > 0):
            raise RecordingError(f"{folder / CAMERA_FILE}: depth_scale must be a positive "
                                 f"number, got {self._camera.get('depth_scale')!r}")
        if intrinsics is None and not all(k in self._camera for k in ("fx", "fy", "cx", "cy")):
            raise RecordingError(
                f"{folder}: a TUM folder does not record the camera's intrinsics; pass "
                f"--intrinsics fx,fy,cx,cy (pixels; e.g. 525,525,319.5,239.5 for the TUM "
                f"sequences' default) or put {CAMERA_FILE} with fx, fy, cx, cy in the folder")

    @property
    def scene(self) -> str | None:
        """The simulated scene the recording names (``clue world record`` writes it)."""
        name = self._camera.get("scene")
        return name if isinstance(name, str) else None

    def _camera_file(self) -> dict[str, Any]:
        for name in (CAMERA_FILE, "camera.json"):  # JSON is YAML too
            path = self.folder / name
            if path.exists():
                try:
                    data = read_yaml(path, MAX_CAMERA_BYTES, "camera file")
                except InputFileError as e:
                    raise RecordingError(str(e)) from None
                if not isinstance(data, dict):
                    raise RecordingError(f"{path}: expected a mapping with fx, fy, cx, cy")
                return data
        return {}

    def describe(self) -> str:
        return f"TUM folder {self.folder}"

    def _intrinsics(self, width: int, height: int) -> Intrinsics:
        if self._intrinsics_text is not None:
            return parse_intrinsics(self._intrinsics_text, width, height, "--intrinsics")
        where = str(self.folder / CAMERA_FILE)
        try:
            vals = [float(self._camera[k]) for k in ("fx", "fy", "cx", "cy")]
        except (TypeError, ValueError, OverflowError):
            raise RecordingError(f"{where}: fx, fy, cx, cy must be numbers") from None
        return intrinsics_from(vals, width, height, where)

    def _image(self, entry: _Entry, listed_in: str) -> NDArray[Any]:
        from PIL import Image, UnidentifiedImageError

        path = self.folder / entry.value
        try:
            if path.exists():  # a FIFO or a device would block or never end
                check_regular(path, "image")
            with warnings.catch_warnings():
                # PIL warns of a "decompression bomb" past 89 M px; the cap below says it
                warnings.simplefilter("ignore", Image.DecompressionBombWarning)
                img = Image.open(path)
            with img:
                if img.width * img.height > MAX_FRAME_PIXELS:  # before decoding it
                    raise RecordingError(f"{path} (listed in {self.folder / listed_in} line "
                                         f"{entry.line}): {img.width}x{img.height} px; a "
                                         f"frame is at most {MAX_FRAME_PIXELS / 1e6:g} M px")
                img.load()
                if listed_in == "rgb.txt":
                    return np.asarray(img.convert("RGB"))
                if img.mode not in ("I;16", "I;16B", "I", "I;16L"):
                    raise RecordingError(f"{path} (listed in {self.folder / listed_in} line "
                                         f"{entry.line}): a {img.mode} image, not a 16-bit "
                                         "single-channel PNG")
                return np.asarray(img).astype(np.int64)
        except RecordingError:
            raise
        except InputFileError as e:
            raise RecordingError(f"{e} (listed in {self.folder / listed_in} line "
                                 f"{entry.line})") from None
        except (FileNotFoundError, IsADirectoryError):
            raise RecordingError(f"{path} (listed in {self.folder / listed_in} line "
                                 f"{entry.line}): no such file") from None
        except (OSError, UnidentifiedImageError, ValueError, Image.DecompressionBombError) as e:
            raise RecordingError(f"{path} (listed in {self.folder / listed_in} line "
                                 f"{entry.line}): not a readable image "
                                 f"({' '.join(str(e).split())[:200]})") from None

    def frames(self) -> Iterator[Frame]:
        """Frames in ``rgb.txt`` order; colour images without a depth image or a pose
        within ``max_dt`` are skipped and counted in :attr:`stats`."""
        k: Intrinsics | None = None
        for e in self._rgb:
            self.stats.images += 1
            j = _nearest(self._depth_t, e.stamp)
            if abs(self._depth_t[j] - e.stamp) > self.max_dt:
                self.stats.no_depth += 1
                continue
            pose = self.poses.at(e.stamp, self.max_dt, interpolate=False)
            if pose is None:
                self.stats.no_pose += 1
                self.stats.nearest_pose_gap.append(self.poses.nearest_gap(e.stamp))
                continue
            rgb = self._image(e, "rgb.txt")
            d_entry = self._depth[j]
            steps = self._image(d_entry, "depth.txt")
            if steps.shape != rgb.shape[:2]:
                raise RecordingError(
                    f"{self.folder / d_entry.value} (depth.txt line {d_entry.line}) is "
                    f"{steps.shape[1]}x{steps.shape[0]} px, its colour image "
                    f"{self.folder / e.value} {rgb.shape[1]}x{rgb.shape[0]}: depth must be "
                    "registered to the colour camera, at its size")
            if k is None:
                k = self._intrinsics(rgb.shape[1], rgb.shape[0])
            elif (k.width, k.height) != (rgb.shape[1], rgb.shape[0]):
                raise RecordingError(f"{self.folder / e.value} (rgb.txt line {e.line}) is "
                                     f"{rgb.shape[1]}x{rgb.shape[0]} px, the first colour "
                                     f"image {k.width}x{k.height}")
            instance = None
            if self._inst:
                i = _nearest(self._inst_t, e.stamp)
                if abs(self._inst_t[i] - e.stamp) <= self.max_dt:
                    ids = self._image(self._inst[i], "instance.txt")
                    if ids.shape == rgb.shape[:2]:
                        instance = (ids - 1).astype(np.int32)
            self.stats.frames += 1
            yield Frame(rgb=rgb, depth=decode_depth(steps, self.depth_scale), intrinsics=k,
                        cam_to_world=pose, timestamp=e.stamp, instance=instance)


# --------------------------------------------------------------------------- writing


class TumWriter:
    """Writes frames as a TUM RGB-D folder (plus ``camera.yaml`` and, for frames that
    carry one, the instance mask)."""

    def __init__(self, folder: Path, meta: dict[str, Any] | None = None) -> None:
        self.folder = Path(folder)
        for sub in ("rgb", "depth"):
            (self.folder / sub).mkdir(parents=True, exist_ok=True)
        self._lists = {name: (self.folder / f"{name}.txt").open("w", encoding="utf-8")
                       for name in ("rgb", "depth", "groundtruth")}
        head = self._head = "# written by clue world record\n"
        self._lists["rgb"].write(head + "# timestamp filename\n")
        self._lists["depth"].write(head + f"# timestamp filename (16-bit, {DEPTH_SCALE:g} "
                                          "per metre)\n")
        self._lists["groundtruth"].write(head + "# timestamp tx ty tz qx qy qz qw "
                                                "(colour camera's optical frame in the map)\n")
        self._meta = dict(meta or {})
        self._k: Intrinsics | None = None
        self.frames = 0
        self.too_far = 0  # depth returns beyond 16 bits (13.1 m), written as 0

    def write(self, frame: Frame, stamp: float) -> None:
        from PIL import Image

        name = f"{stamp:.6f}.png"
        Image.fromarray(frame.rgb).save(self.folder / "rgb" / name)
        steps, far = encode_depth(frame.depth)
        self.too_far += far
        Image.fromarray(steps).save(self.folder / "depth" / name)
        t, q = pose_parts(frame.cam_to_world)
        ts = f"{stamp:.6f}"
        self._lists["rgb"].write(f"{ts} rgb/{name}\n")
        self._lists["depth"].write(f"{ts} depth/{name}\n")
        # repr: every digit, so the pose reads back as written
        self._lists["groundtruth"].write(" ".join([ts, *(repr(v) for v in [*t, *q])]) + "\n")
        if frame.instance is not None:
            if "instance" not in self._lists:  # only recordings of the simulator have them
                (self.folder / "instance").mkdir(exist_ok=True)
                fh = self._lists["instance"] = (self.folder / "instance.txt").open(
                    "w", encoding="utf-8")
                fh.write(self._head + "# timestamp filename (16-bit, instance id + 1)\n")
            ids = (frame.instance.astype(np.int64) + 1).astype(np.uint16)
            Image.fromarray(ids).save(self.folder / "instance" / name)
            self._lists["instance"].write(f"{ts} instance/{name}\n")
        self._k = frame.intrinsics
        self.frames += 1

    def close(self) -> None:
        import yaml

        for fh in self._lists.values():
            fh.close()
        if self._k is not None:
            k = self._k
            cam = {"fx": float(k.fx), "fy": float(k.fy), "cx": float(k.cx), "cy": float(k.cy),
                   "width": int(k.width), "height": int(k.height), "depth_scale": DEPTH_SCALE,
                   **self._meta}
            (self.folder / CAMERA_FILE).write_text(yaml.safe_dump(cam, sort_keys=False),
                                                   encoding="utf-8")
