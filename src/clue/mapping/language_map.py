"""The robot's perceptual memory: encoder + voxel map + occupancy grid, in one file.

Everything that grounding needs from what the robot has seen lives here: the fused
features (to query) and the traversability grid (to place viewpoints). Saved maps are
one ``.npz`` archive whose JSON header names the format, its version, the encoder
that built it and that encoder's query settings, so a map is always queried in the
space it was built in, with the temperature that space needs.

A field-scale map (``map.compress_after`` voxels or more) is compressed as it is built
(:mod:`clue.mapping.codec`: the codebook is trained on the map's own features when it
reaches that size) and saved as version 2: its voxels' codes in key order, which
:meth:`LanguageMap.load` memory-maps rather than reads, so loading reads the header, the
grid and what it validates, and a query pages in the codes. Version 1 files (exact
maps, and every map saved before compression) load as they always did.
"""

from __future__ import annotations

import json
import math
import struct
import zipfile
from collections.abc import Iterable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from clue import __version__
from clue.files import InputFileError, check_regular
from clue.mapping.codec import CodecError, SegmentCodes
from clue.mapping.encoders import Encoder, encoder_from_spec
from clue.mapping.encoders.base import FeatureImage, QuerySettings
from clue.mapping.occupancy import OccupancyMap
from clue.mapping.query import QueryConfig, QueryResult, query_map, query_texts
from clue.mapping.voxel_map import FusionStats, VoxelMap
from clue.outputs import atomic_path
from clue.planning.grid import Grid2D
from clue.types import ROBOT_RADIUS, Frame, Outcome

FORMAT = "clue-map"
VERSION = 1  # exact maps
COMPRESSED_VERSION = 2  # compressed maps (codes in key order, memory-mapped on load)
MAX_MEMBER_BYTES = 8_000_000_000  # of one array in a map file (a big real map is ~1 GB)
DEFAULT_MAX_DEPTH = 10.0  # m: an indoor RGB-D camera's range
DEFAULT_GRID_RESOLUTION = 0.1  # m per occupancy cell
_ARRAYS = ("coords", "features", "hits", "occ_origin", "occ_free", "occ_occupied")
# absent in maps saved before they were kept
_OPTIONAL = ("occ_free_slices", "occ_occupied_slices", "occ_void")
_COMPRESSED = ("keys", "codes", "segments", "hits", "inv_norm", "probe_cosines", "probes",
               "codec_means", "codec_bases", "codec_scales", "occ_origin", "occ_free",
               "occ_occupied")
_MAPPED = {"keys", "codes", "segments", "hits", "inv_norm", "probe_cosines"}  # per voxel
# A voxel stays exact until the camera is this much farther from it than its range (a
# robot turning back within a few metres does not decode what it just encoded), checked
# every few frames (each check measures every exact voxel's distance).
FREEZE_MARGIN = 2.0  # m
FREEZE_EVERY = 8  # frames


class MapFileError(ValueError):
    """A map file that cannot be read: missing, corrupt, foreign or of another version."""


class MapEncoderError(MapFileError):
    """A map built with another kind of encoder than the one it is to be read with."""


@dataclass(frozen=True)
class MapConfig:
    """How frames are fused. ``stride`` subsamples pixels for the voxel map,
    ``occupancy_stride`` for the (costlier per ray) occupancy rays. ``max_depth`` and
    ``grid_resolution`` None: the camera's range and the scene's grid resolution where
    the builder knows them (:func:`clue.config.build.make_map`), else 10 m and 0.1 m."""

    voxel_size: float = 0.1
    stride: int = 1
    max_depth: float | None = None
    grid_resolution: float | None = None
    occupancy_stride: int = 4
    floor_max: float = 0.1
    robot_height: float = 1.2
    robot_radius: float = ROBOT_RADIUS
    # Field-scale maps: once the map holds this many voxels, voxels out of the camera's
    # range are kept as ``code_bytes`` int8 coefficients of their segment's local PCA
    # (clue.mapping.codec). None: an exact map.
    compress_after: int | None = None
    code_bytes: int = 32

    def resolved(self, max_depth: float = DEFAULT_MAX_DEPTH,
                 grid_resolution: float = DEFAULT_GRID_RESOLUTION) -> MapConfig:
        """This config with its unset fields (None) given these values."""
        return replace(self, max_depth=self.max_depth if self.max_depth is not None
                       else max_depth, grid_resolution=self.grid_resolution
                       if self.grid_resolution is not None else grid_resolution)


class LanguageMap:
    """A language-embedded voxel map with its traversability grid."""

    def __init__(self, encoder: Encoder, config: MapConfig | None = None) -> None:
        self.encoder = encoder
        self.config = config = (config or MapConfig()).resolved()
        assert config.max_depth is not None and config.grid_resolution is not None
        self.voxels = VoxelMap(encoder.dim, config.voxel_size, config.stride, config.max_depth)
        self.occupancy = OccupancyMap(config.grid_resolution, config.floor_max,
                                      config.robot_height, config.robot_radius,
                                      config.occupancy_stride, config.max_depth)
        # The whole configuration the map was built from (a ClueConfig as plain values),
        # kept in the file's header; None for maps built without one and older files.
        self.settings: dict[str, Any] | None = None
        self.frames = 0
        self.last_xy: tuple[float, float] | None = None  # camera position of the last frame
        # Kept apart from the encoder: a loaded map keeps the settings it was saved with
        # even when queried through an encoder built otherwise.
        self.query_settings: QuerySettings = encoder.query_defaults()

    def add_frame(self, frame: Frame) -> FusionStats:
        """Encode one frame and fuse it into the voxels and the grid."""
        return self.fuse(frame, self.encoder.encode_frame(frame))

    def fuse(self, frame: Frame, feats: FeatureImage) -> FusionStats:
        """Fuse a frame whose features are already computed."""
        stats = self.voxels.integrate(frame, feats)
        self.occupancy.integrate(frame)
        self.frames += 1
        self.last_xy = (float(frame.cam_to_world[0, 3]), float(frame.cam_to_world[1, 3]))
        vm = self.voxels
        after = self.config.compress_after
        if vm.codec is None and after is not None and len(vm) >= after:
            self.compress()
        if vm.codec is not None and self.frames % FREEZE_EVERY == 0:
            assert self.config.max_depth is not None
            vm.freeze_beyond(frame.cam_to_world[:3, 3], self.config.max_depth + FREEZE_MARGIN)
        return stats

    def compress(self) -> None:
        """Compress from now on (the background concepts' cosines are kept exact):
        voxels leave the exact pool as the camera leaves them behind, a segment at a
        time, and a saved map holds codes only."""
        vm = self.voxels
        if vm.codec is not None:
            return
        background = self.encoder.encode_text(list(self.query_settings.background))
        if vm.probe_columns(background) is None or len(vm.probes) != len(background):
            vm.set_probes(background)
        vm.start_compression(SegmentCodes(vm.dim, self.config.code_bytes))

    def add_frames(self, frames: Iterable[Frame]) -> int:
        """Encode and fuse frames in order, ``encoder.batch`` at a time."""
        n = 0
        chunk: list[Frame] = []
        size = max(1, int(self.encoder.batch))
        for f in [*frames, None]:
            if f is not None:
                chunk.append(f)
            if chunk and (f is None or len(chunk) == size):
                feats = [self.encoder.encode_frame(chunk[0])] if size == 1 else \
                    self.encoder.encode_frames(chunk)
                for frame, feat in zip(chunk, feats, strict=True):
                    self.fuse(frame, feat)
                n += len(chunk)
                chunk = []
        return n

    def add_outcome(self, outcome: Outcome) -> int:
        """Fuse the frames a behaviour captured (the map grows online)."""
        return self.add_frames(outcome.frames)

    def grid(self) -> Grid2D:
        return self.occupancy.grid()

    def query_config(self) -> QueryConfig:
        """The query config for callers that bring none: the encoder's temperature and
        background concepts (as recorded in the map file, for a loaded map)."""
        return QueryConfig.for_encoder(self.query_settings)

    def query(self, concept: str, config: QueryConfig | None = None) -> QueryResult:
        config = config or self.query_config()
        text = self.encoder.encode_text(query_texts(concept, config))
        if len(text) > 1 and self.voxels.codec is None \
                and self.voxels.probe_columns(text[1:]) is None:
            # The map keeps every voxel's products with the background concepts from
            # now on (fusion updates them), so each later query computes one product per
            # voxel, not one per concept; once per map and background set.
            self.voxels.set_probes(self.encoder.encode_text(list(config.background)))
        return query_map(self.voxels, concept, text, config, self.occupancy.seen_clear_between)

    # ------------------------------------------------------------------ files
    def save(self, path: str | Path) -> Path:
        """Write the map to ``path`` (exactly that name; no suffix is added)."""
        path = Path(path)
        compressed = self.voxels.codec is not None
        header = {"format": FORMAT, "version": COMPRESSED_VERSION if compressed else VERSION,
                  "clue": __version__,
                  "dim": self.encoder.dim, "encoder": self.encoder.spec(),
                  "query": self.query_settings.to_json(),
                  "config": asdict(self.config), "frames": self.frames, "last_xy": self.last_xy}
        if self.settings is not None:
            header["settings"] = self.settings
        arrays: dict[str, Any] = {"header": np.frombuffer(json.dumps(header).encode(), np.uint8)}
        arrays.update(self.voxels.arrays())
        arrays.update(self.occupancy.arrays())
        with atomic_path(path) as tmp:  # a kill keeps the old map
            if not compressed:
                with tmp.open("wb") as fh:
                    np.savez(fh, **arrays)
                return path
            # The voxels' arrays stored as they are (memory-mapped on load), the rest
            # deflated: the occupancy votes are mostly zeros, tens of MB for a field.
            with zipfile.ZipFile(tmp, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
                for name, arr in arrays.items():
                    how = zipfile.ZIP_STORED if name in _MAPPED else zipfile.ZIP_DEFLATED
                    info = zipfile.ZipInfo(name + ".npy", date_time=(1980, 1, 1, 0, 0, 0))
                    info.compress_type = how
                    with zf.open(info, "w", force_zip64=True) as fh:
                        np.lib.format.write_array(fh, np.asanyarray(arr), allow_pickle=False)
        return path

    @classmethod
    def load(cls, path: str | Path, encoder: Encoder | None = None,
             runtime: dict[str, Any] | None = None) -> LanguageMap:
        """Read a map. Without ``encoder`` the one named in the file is rebuilt (text
        side only for the simulated encoder, which is all a query needs), a model-backed
        one (its spec has a weights ``path``) with ``runtime`` replacing what its spec
        says of where it runs (``device``, ``dtype``, ``batch``; ``path`` where the
        weights are on this machine); an ``encoder`` given must be of the kind named in
        the file."""
        path = Path(path)
        try:  # a regular file with a name that fits: a FIFO would block np.load
            check_regular(path, "map file")
        except InputFileError as e:
            raise MapFileError(str(e)) from None
        with path.open("rb") as fh:
            if fh.read(4) != b"PK\x03\x04":  # every .npz is a zip archive
                raise MapFileError(f"{path}: not a CLUE map file (not an .npz archive)")
        try:
            _check_members(path)
            data = _read_members(path)
        except MapFileError:
            raise
        except (OSError, ValueError, EOFError, zipfile.BadZipFile, MemoryError) as e:
            raise MapFileError(f"{path}: not a CLUE map file (corrupt or truncated archive: "
                               f"{type(e).__name__}: {' '.join(str(e).split())[:200]})") from None
        if "header" not in data:
            raise MapFileError(f"{path}: not a CLUE map file (no header)")
        if data["header"].dtype != np.uint8 or data["header"].ndim != 1:
            raise MapFileError(f"{path}: not a CLUE map file (header is {data['header'].dtype} "
                               f"{data['header'].shape}, not bytes)")
        try:
            header = json.loads(data["header"].tobytes().decode())
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            raise MapFileError(f"{path}: not a CLUE map file (header is not JSON)") from None
        if not isinstance(header, dict) or header.get("format") != FORMAT:
            raise MapFileError(f"{path}: not a CLUE map file (format is "
                               f"{header.get('format') if isinstance(header, dict) else '?'!r})")
        version = header.get("version")
        if version not in (VERSION, COMPRESSED_VERSION):
            raise MapFileError(f"{path}: map format version {version!r}; this CLUE "
                               f"({__version__}) reads versions {VERSION} and "
                               f"{COMPRESSED_VERSION}: rebuild the map")
        compressed = version == COMPRESSED_VERSION
        for name in (*(_COMPRESSED if compressed else _ARRAYS), *_OPTIONAL):
            arr = data.get(name)
            if arr is None and name in _OPTIONAL:
                continue
            if arr is None:
                raise MapFileError(f"{path}: corrupt CLUE map file (no {name!r} array)")
            if arr.dtype.kind not in "iuf" or (arr.dtype.kind == "f" and arr.size
                                               and not np.isfinite(arr).all()):
                raise MapFileError(f"{path}: corrupt CLUE map file ({name!r} holds "
                                   f"{arr.dtype} values or NaN/inf, not finite numbers)")
        try:
            if not isinstance(header.get("config"), dict) or not isinstance(
                    header.get("encoder"), dict):
                raise MapFileError(f"{path}: corrupt CLUE map file (header 'config' and "
                                   "'encoder' must be objects)")
            config = MapConfig(**header["config"])
            _check_config(config)
            dim = int(header["dim"])
            if not 0 < dim <= 65536:
                raise MapFileError(f"{path}: corrupt CLUE map file (feature dim {dim})")
            if encoder is None:
                spec = header["encoder"]
                if runtime and "path" in spec:
                    spec = {**spec, **runtime}
                encoder = _encoder(path, spec)
            elif header["encoder"].get("name") != encoder.name:
                raise MapEncoderError(f"{path}: the map was built with the "
                                   f"{str(header['encoder'].get('name'))[:40]!r} encoder, not "
                                   f"{encoder.name!r} (a map is read in the feature space it "
                                   "was built in)")
            if encoder.dim != dim:
                raise MapFileError(f"{path}: map has {dim}-d features, encoder "
                                   f"{encoder.name!r} gives {encoder.dim}-d")
            m = cls(encoder, config)
            if compressed:
                m.voxels = VoxelMap.from_compressed(dim, config.voxel_size, data,
                                                    stride=config.stride,
                                                    max_depth=m.voxels.max_depth)
            else:
                m.voxels = VoxelMap.from_arrays(dim, config.voxel_size, data["coords"],
                                                data["features"], data["hits"],
                                                stride=config.stride,
                                                max_depth=m.voxels.max_depth)
            m.occupancy.load_arrays(data["occ_origin"], data["occ_free"], data["occ_occupied"],
                                    data.get("occ_free_slices"),
                                    data.get("occ_occupied_slices"), data.get("occ_void"))
            if "query" in header:  # maps saved before it was recorded: the encoder's
                m.query_settings = QuerySettings.from_json(header["query"])
            settings = header.get("settings")  # absent in maps saved before it was kept
            if settings is not None and not isinstance(settings, dict):
                raise MapFileError(f"{path}: corrupt CLUE map file (header 'settings' must "
                                   "be an object)")
            m.settings = settings
            m.frames = int(header.get("frames", 0))
            last = header.get("last_xy")
            m.last_xy = None if last is None else (float(last[0]), float(last[1]))
            if m.last_xy is not None and not all(math.isfinite(v) for v in m.last_xy):
                raise ValueError("last_xy is not finite")
        except MapFileError:
            raise
        except (KeyError, TypeError, ValueError, AttributeError, IndexError, OverflowError,
                MemoryError, CodecError) as e:
            raise MapFileError(f"{path}: corrupt CLUE map file ({type(e).__name__}: "
                               f"{' '.join(str(e).split())[:200]})") from None
        return m


def _read_members(path: Path) -> dict[str, np.ndarray]:
    """Every array of the archive: those of :data:`_MAPPED` memory-mapped (copy on
    write, so fusing into a loaded map never writes to its file) where they are stored
    uncompressed, as ``np.savez`` stores them; the others read."""
    out: dict[str, np.ndarray] = {}
    with zipfile.ZipFile(path) as zf, path.open("rb") as raw:
        for info in zf.infolist():
            if not info.filename.endswith(".npy"):
                continue
            name = info.filename[:-4]
            if name in _MAPPED and info.compress_type == zipfile.ZIP_STORED:
                raw.seek(info.header_offset)
                local = raw.read(30)
                if len(local) < 30 or local[:4] != b"PK\x03\x04":
                    raise ValueError(f"member {name!r} has no local header")
                n_name, n_extra = struct.unpack("<HH", local[26:30])
                raw.seek(info.header_offset + 30 + n_name + n_extra)
                version = np.lib.format.read_magic(raw)
                shape, fortran, dtype = (np.lib.format.read_array_header_1_0(raw)
                                         if version == (1, 0)
                                         else np.lib.format.read_array_header_2_0(raw))
                if dtype.hasobject:
                    raise ValueError(f"member {name!r} holds Python objects")
                if math.prod(shape) == 0:
                    out[name] = np.zeros(shape, dtype)
                else:
                    out[name] = np.memmap(path, dtype, "c", raw.tell(), shape,
                                          "F" if fortran else "C")
            else:
                with zf.open(info) as fh:
                    out[name] = np.lib.format.read_array(fh, allow_pickle=False)
    return out


def _check_members(path: Path) -> None:
    """Refuse members whose header declares more data than the archive holds (a
    10¹²-element array would be a MemoryError in ``np.load``), before reading any."""
    with zipfile.ZipFile(path) as zf:
        for info in zf.infolist():
            if not info.filename.endswith(".npy"):
                continue
            with zf.open(info) as fh:
                version = np.lib.format.read_magic(fh)
                if version == (1, 0):
                    shape, _, dtype = np.lib.format.read_array_header_1_0(fh)
                else:
                    shape, _, dtype = np.lib.format.read_array_header_2_0(fh)
            n = math.prod(shape) * dtype.itemsize
            if n > info.file_size or n > MAX_MEMBER_BYTES:
                raise MapFileError(f"{path}: corrupt CLUE map file (member {info.filename!r} "
                                   f"declares {n:.3g} bytes; the archive holds "
                                   f"{info.file_size:.3g})")


def _check_config(config: MapConfig) -> None:
    for k, v in asdict(config).items():
        if k == "compress_after" and (v is None or (type(v) is int and v >= 0)):
            continue
        if not isinstance(v, int | float) or isinstance(v, bool) or not math.isfinite(v) \
                or v <= 0:
            raise ValueError(f"config {k} is {v!r}, not a positive number")


def _encoder(path: Path, spec: dict[str, Any]) -> Encoder:
    """The encoder a map's header names, or a MapFileError saying why it cannot be built
    (unknown, its optional package missing, its weights missing or unsafe)."""
    try:
        return encoder_from_spec(spec)
    except (ImportError, OSError, ValueError, TypeError) as e:
        raise MapFileError(f"{path}: cannot rebuild the map's encoder "
                           f"{str(spec.get('name', '?'))[:40]!r}: "
                           f"{' '.join(str(e).split())[:300]}") from None
