"""The LLM seam: chat messages in, text and usage out.

Backends live beside this file: ``openai_compat`` (any OpenAI-compatible server:
OpenAI, vLLM, Ollama, llama.cpp), ``scripted`` (replays recorded replies, for tests),
``manual`` (a person types the reply) and ``record`` (keeps a run's calls in a file, or
replays them offline).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, Protocol


@dataclass(frozen=True)
class Message:
    role: Literal["system", "user", "assistant"]
    content: str


@dataclass
class Usage:
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_s: float = 0.0
    estimated: bool = False  # True when counted locally rather than reported by an API

    @property
    def total_tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def __add__(self, other: Usage) -> Usage:
        return Usage(self.prompt_tokens + other.prompt_tokens,
                     self.completion_tokens + other.completion_tokens,
                     self.latency_s + other.latency_s,
                     self.estimated or other.estimated)


@dataclass
class Reply:
    text: str
    usage: Usage = field(default_factory=Usage)


class LLMError(RuntimeError):
    """A backend failure that retrying did not fix (auth, missing key, server down).

    The message is scrubbed of secrets when the error is made: servers echo request
    headers in their error bodies, and this message is printed and logged."""

    def __init__(self, message: str) -> None:
        from clue.redact import scrub_text

        super().__init__(scrub_text(message))


class LLM(Protocol):
    """A chat model. ``schema`` is a JSON schema the reply must follow; backends that
    support structured output pass it on, the others ignore it (callers validate)."""

    name: str

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply: ...


MAX_FILE_BYTES = 256_000_000  # of a scripted-reply file or a recording


def read_text(path: Path, what: str, not_text: str, max_bytes: int = MAX_FILE_BYTES) -> str:
    """A UTF-8 file an LLM backend reads (scripted replies, a recording), through the one
    bounded reader (:mod:`clue.files`: a regular file, at most ``max_bytes``), or an
    :class:`LLMError` that names it and why; for bytes that are not UTF-8, ``not_text``
    follows."""
    from clue.files import InputFileError
    from clue.files import read_text as read_bounded

    try:
        return read_bounded(path, max_bytes, what, hint=not_text)
    except InputFileError as e:
        raise LLMError(str(e)) from None


class SpecError(ValueError):
    """A backend spec that names no backend; the message lists the valid forms."""

    def __init__(self, spec: str, kind: str, forms: tuple[str, ...], why: str = "") -> None:
        why = f" ({why})" if why else ""
        super().__init__(f"bad {kind} spec {spec!r}{why}; use one of: {', '.join(forms)}")
