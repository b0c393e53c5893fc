"""A VLM behind any OpenAI-compatible server (OpenAI, vLLM, Ollama, llama.cpp).

The frame's RGB goes out as a PNG data URL in the user message, beside the question.
Keys, retries, fallbacks and usage are the LLM client's: this class only builds the
message (see :mod:`clue.llm.openai_compat`).
"""

from __future__ import annotations

import base64
import io
from typing import Any

import numpy as np

from clue.llm.base import Reply
from clue.llm.openai_compat import OpenAICompatLLM
from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame

DEFAULT_SYSTEM = (
    "You are the camera of a mobile robot. Answer the question about the image briefly "
    "and factually. Describe only what is visible; say so when something cannot be "
    "seen or read. Quote any text you can read verbatim, in double quotes.")


def png_data_url(rgb: np.ndarray) -> str:
    """An ``(H, W, 3)`` uint8 image as a ``data:image/png;base64,...`` URL."""
    from PIL import Image  # a matplotlib dependency; loaded only when a real VLM is used

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8)).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


class OpenAICompatVLM:
    """Ask an OpenAI-compatible vision model about a captured frame.

    ``detail`` ("low", "high", "auto") is OpenAI's image-detail hint, sent only when
    set; ``system=None`` sends no system message. Other keywords go to
    :class:`~clue.llm.openai_compat.OpenAICompatLLM` (key variable, retries, timeouts).
    """

    def __init__(self, model: str | None, base_url: str | None = None, *,
                 detail: str | None = None, system: str | None = DEFAULT_SYSTEM,
                 **client_options: Any) -> None:
        self.chat = OpenAICompatLLM(model, base_url, **client_options)
        self.detail = detail
        self.system = system
        self.name = self.chat.name

    def ask(self, frame: Frame, question: str) -> Reply:
        image: dict[str, Any] = {"url": png_data_url(frame.rgb)}
        if self.detail is not None:
            image["detail"] = self.detail
        messages: list[dict[str, Any]] = []
        if self.system is not None:
            messages.append({"role": "system", "content": self.system})
        messages.append({"role": "user", "content": [
            {"type": "text", "text": question},
            {"type": "image_url", "image_url": image},
        ]})
        reply = self.chat.send(messages, None, lambda: self._estimate(question))
        self.name = self.chat.name  # the model may be learnt from the server on first use
        return reply

    def _estimate(self, question: str) -> int:
        system = count_tokens(self.system) if self.system else 0
        return system + count_tokens(question) + IMAGE_TOKENS_ESTIMATE
