"""The encoder seam: text and camera frames into one embedding space.

A map is only as good as the features fused into it; everything downstream (query,
grounding) needs just these two calls, so a new backend (RADSeg, SigLIP, ...) is one
class beside this file plus one line in :data:`clue.mapping.encoders.BACKENDS`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from clue.types import Frame


class Encoder(ABC):
    """Maps text to ``(n, dim)`` and a frame to dense ``(h', w', dim)`` features.

    ``h' x w'`` is the encoder's own patch grid (a ViT's token grid); the map spreads
    each patch feature over the pixels it covers, so the grid need not divide the image.
    """

    #: Registry name, stored in map files so that a saved map is queried with the
    #: encoder that built it.
    name: str = ""
    dim: int = 0

    @abstractmethod
    def encode_text(self, texts: Sequence[str]) -> NDArray[np.float32]:
        """Embeddings of ``texts``, shape ``(len(texts), dim)``."""

    @abstractmethod
    def encode_frame(self, frame: Frame) -> NDArray[np.float32]:
        """Dense features of one frame, shape ``(h', w', dim)``."""

    def spec(self) -> dict[str, Any]:
        """Constructor arguments that rebuild a text-capable encoder from a map file
        (JSON-serialisable; ``name`` selects the backend)."""
        return {"name": self.name}
