"""The VLM seam: a captured frame and a question in, text and usage out.

Real backends send ``frame.rgb``; the simulated VLM also reads the simulator's instance
mask to answer only from what is really visible in that frame.
"""

from __future__ import annotations

from typing import Protocol

from clue.llm.base import Reply
from clue.types import Frame


class VLM(Protocol):
    name: str

    def ask(self, frame: Frame, question: str) -> Reply: ...
