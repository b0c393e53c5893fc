"""The encoder seam: text and camera frames into one embedding space.

A map is only as good as the features fused into it; everything downstream (query,
grounding) needs just these two calls, so a new backend (RADSeg, SigLIP, ...) is one
class beside this file plus one line in :data:`clue.mapping.encoders.BACKENDS`.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.types import Frame

#: What a query weighs a concept against unless told otherwise (§4.3's background set).
DEFAULT_BACKGROUND: tuple[str, ...] = ("object", "ground", "wall", "floor")


class FrameMismatch(ValueError):
    """A frame this encoder cannot encode (the simulated encoder: no instance masks, or
    ids its scene does not know); fusing a recording says why in its own words."""


@dataclass(frozen=True)
class QuerySettings:
    """The query parameters that belong to an embedding space rather than to a query:
    ``temperature`` divides cosine similarities before the softmax against the
    ``background`` concepts. Sentence embeddings spread over cosines of ~0.1-0.9 and
    need ~0.1; a CLIP's image-text cosines sit within a few hundredths of each other
    (it was trained with a logit scale of ~100), so it needs ~0.01."""

    temperature: float = 0.1
    background: tuple[str, ...] = DEFAULT_BACKGROUND

    def to_json(self) -> dict[str, Any]:
        return {"temperature": self.temperature, "background": list(self.background)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> QuerySettings:
        """Settings a map file recorded; a file may be corrupt or hostile, so a
        temperature that would divide by zero or overflow, or a background list no
        encoder writes, is a ``ValueError``."""
        t = float(data["temperature"])
        if not (math.isfinite(t) and 1e-4 <= t <= 10.0):
            raise ValueError(f"query temperature {t!r} is not in [0.0001, 10]")
        bg = data["background"]
        if not isinstance(bg, list) or not 0 < len(bg) <= 64 or \
                not all(isinstance(b, str) and 0 < len(b) <= 200 for b in bg):
            raise ValueError("query background must be 1-64 texts of at most 200 characters")
        return cls(t, tuple(bg))


@dataclass(frozen=True)
class FeatureImage:
    """Dense features of one frame: pixel (v, u) carries ``table[index[v, u]]``;
    index -1 = no feature.

    An index into a small table, not an ``(H, W, dim)`` array: a frame holds few
    distinct features (a ViT's patches, or a segmentation-grade encoder's regions), and
    fusion then sums each voxel's pixels per distinct feature with one sparse matmul
    instead of moving ``H * W * dim`` floats.
    """

    table: NDArray[np.float32]  # (k, dim)
    index: NDArray[np.int32]  # (H, W), same size as the frame

    def __post_init__(self) -> None:
        if self.table.ndim != 2 or self.index.ndim != 2:
            raise ValueError(f"a FeatureImage needs a (k, dim) table and an (H, W) index, "
                             f"got {self.table.shape} and {self.index.shape}")
        if self.index.size and (int(self.index.min()) < -1
                                or int(self.index.max()) >= len(self.table)):
            raise ValueError(f"feature index out of range for a table of {len(self.table)} rows")

    @property
    def dim(self) -> int:
        return int(self.table.shape[1])

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)`` of the frame."""
        return int(self.index.shape[0]), int(self.index.shape[1])

    @classmethod
    def from_grid(cls, grid: NDArray[np.floating], height: int, width: int) -> FeatureImage:
        """A ``(gh, gw, dim)`` patch grid spread over the pixels each patch covers
        (ViT encoders); the grid need not divide the image."""
        if grid.ndim != 3:
            raise ValueError(f"a patch grid is (gh, gw, dim), got {grid.shape}")
        gh, gw, dim = grid.shape
        rows = (np.arange(height) * gh // height)[:, None] * gw \
            + (np.arange(width) * gw // width)[None, :]
        table = np.ascontiguousarray(grid.reshape(gh * gw, dim), dtype=np.float32)
        return cls(table, rows.astype(np.int32))

    def dense(self) -> NDArray[np.float32]:
        """``(H, W, dim)`` features, zero where there is none (tests, small frames)."""
        out = np.zeros((*self.index.shape, self.dim), np.float32)
        ok = self.index >= 0
        out[ok] = self.table[self.index[ok]]
        return out


class Encoder(ABC):
    """Maps text to ``(n, dim)`` and a frame to dense per-pixel features."""

    #: Registry name, stored in map files so that a saved map is queried with the
    #: encoder that built it.
    name: str = ""
    dim: int = 0
    #: Frames :meth:`encode_frames` encodes at once (a map fuses a behaviour's frames in
    #: batches of this many); 1 for encoders that gain nothing from batching.
    batch: int = 1

    @abstractmethod
    def encode_text(self, texts: Sequence[str]) -> NDArray[np.float32]:
        """Embeddings of ``texts``, shape ``(len(texts), dim)``."""

    @abstractmethod
    def encode_frame(self, frame: Frame) -> FeatureImage:
        """Dense features of one frame, one per pixel (ViT backends: each patch's
        feature over the pixels it covers, :meth:`FeatureImage.from_grid`)."""

    def encode_frames(self, frames: Sequence[Frame]) -> list[FeatureImage]:
        """Dense features of several frames (a backend may run them as one batch)."""
        return [self.encode_frame(f) for f in frames]

    def query_defaults(self) -> QuerySettings:
        """Temperature and background concepts for querying this encoder's features
        when the caller gives no explicit query config (a map file records them)."""
        return QuerySettings()

    def spec(self) -> dict[str, Any]:
        """Constructor arguments that rebuild a text-capable encoder from a map file
        (JSON-serialisable; ``name`` selects the backend)."""
        return {"name": self.name}
