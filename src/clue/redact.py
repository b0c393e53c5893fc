"""Secrets never leave the process: one scrubber for every exit.

API keys reach the program through environment variables and can come back from
anywhere a server's words go: an error body that echoes the ``Authorization`` header, a
reply that repeats it, a retry warning. So the values are scrubbed where text leaves:
the JSONL log, error lines, warnings, the live trace, pictures and reports. The CLI
also wraps ``sys.stdout`` and ``sys.stderr`` in :class:`ScrubbingStream`, so text that
no caller thought to scrub is caught too.

The secrets are the values of secret-looking environment variables (``*API_KEY``,
``*_TOKEN``, ``*_SECRET``, ``*PASSWORD``) plus any value a client registers with
:func:`register_secret` (the key it actually sends, whatever variable it came from).
"""

from __future__ import annotations

import os
import re
import threading
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

REDACTED = "[REDACTED]"
MIN_LENGTH = 8  # shorter values would redact ordinary words ("test", "1234")
_SECRET_VAR = re.compile(r"(API_KEY|_TOKEN|_SECRET|PASSWORD)$", re.IGNORECASE)
_registered: set[str] = set()
_lock = threading.Lock()


def register_secret(value: str) -> None:
    """Scrub ``value`` from every output from now on (a key read from any variable)."""
    value = value.strip()
    if len(value) >= MIN_LENGTH:
        with _lock:
            _registered.add(value)


def secret_values() -> list[str]:
    """Every value to scrub, longest first (so that a key containing another one is
    replaced whole)."""
    env = {v for k, v in os.environ.items() if _SECRET_VAR.search(k) and len(v) >= MIN_LENGTH}
    with _lock:
        values = env | _registered
    return sorted(values, key=len, reverse=True)


def scrub_text(text: str, secrets: list[str] | None = None) -> str:
    """``text`` with every secret replaced by ``[REDACTED]``."""
    for s in secret_values() if secrets is None else secrets:
        if s in text:
            text = text.replace(s, REDACTED)
    return text


def scrub(value: Any, secrets: list[str] | None = None) -> Any:
    """``value`` with every secret string replaced by ``[REDACTED]`` (recursively
    through dicts, lists and tuples; dict keys too)."""
    secrets = secret_values() if secrets is None else secrets
    if isinstance(value, str):
        return scrub_text(value, secrets)
    if isinstance(value, dict):
        return {scrub(k, secrets): scrub(v, secrets) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [scrub(v, secrets) for v in value]
    return value


def scrub_figure(fig: Figure) -> None:
    """Scrub every text of a matplotlib figure (titles, labels, annotations) before it
    is saved."""
    from matplotlib.text import Text

    secrets = secret_values()
    if not secrets:
        return
    for t in fig.findobj(Text):
        text = t.get_text()
        clean = scrub_text(text, secrets)
        if clean != text:
            t.set_text(clean)


class ScrubbingStream:
    """A text stream that scrubs secrets from what is written to it, then passes it on.

    Everything else (``isatty``, ``encoding``, ``fileno``...) is the wrapped stream's,
    so rich and logging treat it as the terminal it wraps.
    """

    def __init__(self, stream: IO[str]) -> None:
        self._stream = stream

    def write(self, text: str) -> int:
        self._stream.write(scrub_text(text))
        return len(text)

    def writelines(self, lines: Any) -> None:
        for line in lines:
            self.write(line)

    def flush(self) -> None:
        self._stream.flush()

    @property
    def wrapped(self) -> IO[str]:
        return self._stream

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)
