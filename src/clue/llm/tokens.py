"""Token counts for text that a backend did not count for us.

Offline backends (scripted, manual, the simulated VLM) and servers that return no
``usage`` still report tokens, so runs stay comparable. ``o200k_base`` is the
vocabulary of OpenAI's current models; ``bpe-openai`` ships it inside its wheel, so
counting works with no network.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable
from functools import lru_cache
from typing import Any

from clue.llm.base import Message

ENCODING = "o200k_base"
# OpenAI's chat format wraps each message in a few marker tokens and primes the reply
# with a few more (the counting recipe in OpenAI's cookbook).
TOKENS_PER_MESSAGE = 3
TOKENS_REPLY_PRIMING = 3
# What one image costs when nobody counted it: OpenAI's price of a low-detail image.
# Only an estimate: high detail and local VLMs (tiles, patches) cost more.
IMAGE_TOKENS_ESTIMATE = 85


@lru_cache(maxsize=1)
def _encoding() -> Any:
    # Imported here: it loads vocabularies (~1 s), so only when something is counted;
    # its resource loading uses a deprecated importlib API.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        import bpe_openai

        enc = bpe_openai.get_encoding(ENCODING)
        enc.encode_ordinary("warm up")  # the vocabulary loads lazily, on first use
    return enc


@lru_cache(maxsize=4096)  # the system prompt is counted again on every call
def count_tokens(text: str) -> int:
    """Number of ``o200k_base`` tokens in ``text`` (special-token markers count as text)."""
    if not text:
        return 0
    return len(_encoding().encode_ordinary(text))


def count_messages(messages: Iterable[Message]) -> int:
    """Prompt tokens of a chat request, including the per-message overhead."""
    total = TOKENS_REPLY_PRIMING
    for m in messages:
        total += TOKENS_PER_MESSAGE + count_tokens(m.role) + count_tokens(m.content)
    return total
