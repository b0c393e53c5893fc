"""Secrets never leave the process: one scrubber for every exit.

API keys reach the program through environment variables and can come back from
anywhere a server's words go: an error body that echoes the ``Authorization`` header, a
reply that repeats it, a retry warning. So the values are scrubbed where text leaves:
the JSONL log, error lines, warnings, the live trace, pictures, reports, Rerun
recordings and record/replay files. The CLI also wraps ``sys.stdout`` and ``sys.stderr``
in :class:`ScrubbingStream`, so text that no caller thought to scrub is caught too.

Scrubbing goes by meaning, not by bytes: a secret is found in clear, with any of its
characters written as a JSON or Python escape (``\\u0073k-…``, ``\\x73``), percent- or
HTML-encoded (``%73``, ``&#115;``), and whole in base64 or hex, because one decode by
whoever reads the output would turn each of those back into the key. A URL's
``user:password@`` and the values of secret-looking query parameters (``?api_key=…``)
are cut wherever a URL is shown.

The secrets are the values of secret-looking environment variables (``*API_KEY``,
``*_TOKEN``, ``*_SECRET``, ``*PASSWORD``) plus any value a client registers with
:func:`register_secret` (the key it actually sends, whatever variable it came from; the
password of a URL it was given).

Text from outside (a model's reply, a recorded error) also reaches terminals and pages:
:func:`escape_controls` writes its control characters as visible escapes, so an ESC
sequence in a reply cannot recolour, erase or rewrite the user's terminal.
"""

from __future__ import annotations

import base64
import functools
import os
import re
import threading
import unicodedata
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

REDACTED = "[REDACTED]"
MIN_LENGTH = 8  # shorter values would redact ordinary words ("test", "1234")
MIN_WHOLE = 16  # secrets this long are also looked for whole in base64 and hex (shorter
# ones would match by chance inside the base64 of an inlined picture)
_SECRET_VAR = re.compile(r"(API_KEY|_TOKEN|_SECRET|PASSWORD)$", re.IGNORECASE)
_registered: set[str] = set()
_lock = threading.Lock()
# A URL's user:password@ (or token@), and secret-looking query parameters.
_URL_USERINFO = re.compile(r"(?i)\b([a-z][a-z0-9+.\-]*://)[^\s/?#@\[\]]+@")
_URL_QUERY_SECRET = re.compile(
    r"(?i)([?&](?:api[_-]?key|key|token|access[_-]?token|auth|secret|password|passwd|pwd|"
    r"sig|signature)=)[^&#\s]+")
_ENCODED = ("\\", "%", "&#")  # a text without these holds no escaped character


def register_secret(value: str) -> None:
    """Scrub ``value`` from every output from now on (a key read from any variable)."""
    value = value.strip()
    if len(value) >= MIN_LENGTH:
        with _lock:
            _registered.add(value)


def register_url_secrets(url: str) -> None:
    """Register the password (and the ``user:password`` pair, and its HTTP Basic form)
    of every URL in ``url``: they are secrets wherever they show up, URL or not."""
    for m in re.finditer(r"(?i)[a-z][a-z0-9+.\-]*://([^\s/?#@\[\]]+)@", url):
        info = m[1]
        user, colon, password = info.partition(":")
        for v in (password if colon else user, info,
                  base64.b64encode(info.encode()).decode()):
            register_secret(v)


def secret_values() -> list[str]:
    """Every value to scrub, longest first (so that a key containing another one is
    replaced whole)."""
    env = {v for k, v in os.environ.items() if _SECRET_VAR.search(k) and len(v) >= MIN_LENGTH}
    with _lock:
        values = env | _registered
    return sorted(values, key=len, reverse=True)


def _char_pattern(c: str) -> str:
    """Every way one character is written in the encodings a reader decodes."""
    o = ord(c)
    forms = [re.escape(c)]
    if o < 0x10000:
        forms.append(rf"\\+u{o:04x}")
    forms.append(rf"\\+U{o:08x}")
    if o < 0x100:
        forms += [rf"\\+x{o:02x}", rf"%{o:02x}"]
    forms += [rf"&#0*{o};?", rf"&#x0*{o:x};?"]
    return "(?:" + "|".join(forms) + ")"


@functools.lru_cache(maxsize=64)
def _encoded_pattern(secret: str) -> re.Pattern[str]:
    """The secret with each character in any of its encoded forms (mixed freely)."""
    return re.compile("".join(_char_pattern(c) for c in secret), re.IGNORECASE)


@functools.lru_cache(maxsize=64)
def _whole_forms(secret: str) -> tuple[str, ...]:
    """Substrings that the base64 (standard and URL-safe) or hex of any text holding
    ``secret`` contains, whatever comes before or after it."""
    if len(secret) < MIN_WHOLE:
        return ()
    raw = secret.encode()
    out = {raw.hex(), raw.hex().upper()}
    for shift in range(3):  # the secret's first byte at each offset of a 3-byte group
        enc = base64.b64encode(b"\0" * shift + raw).decode()
        # drop the group holding the padding bytes, and the last, which depends on
        # what follows the secret
        start = 4 if shift else 0
        end = len(enc) - (0 if (shift + len(raw)) % 3 == 0 else 4)
        core = enc[start:end]
        if len(core) >= 12:
            out |= {core, core.replace("+", "-").replace("/", "_")}
    return tuple(sorted(out, key=len, reverse=True))


def scrub_urls(text: str) -> str:
    """``text`` with every URL's ``user:password@`` and secret query values redacted."""
    if "://" in text:
        text = _URL_USERINFO.sub(lambda m: f"{m[1]}{REDACTED}@", text)
    if "=" in text:
        text = _URL_QUERY_SECRET.sub(lambda m: f"{m[1]}{REDACTED}", text)
    return text


def scrub_text(text: str, secrets: list[str] | None = None) -> str:
    """``text`` with every secret, in clear or in any encoding, replaced by
    ``[REDACTED]``, and URLs without their credentials."""
    text = scrub_urls(text)
    encoded = any(e in text for e in _ENCODED)
    for s in secret_values() if secrets is None else secrets:
        if s in text:
            text = text.replace(s, REDACTED)
        if encoded:
            text = _encoded_pattern(s).sub(REDACTED, text)
        for form in _whole_forms(s):
            if form in text:
                text = text.replace(form, REDACTED)
    return text


_VISIBLE_CONTROLS = {"\t": "\\t", "\n": "\\n", "\r": "\\r"}


def _is_control(c: str) -> bool:
    # Cc: C0/C1 controls and DEL (ESC among them); Cf bidi overrides and isolates, which
    # reorder what a terminal or page shows; U+2028/9 break lines where none was meant.
    cat = unicodedata.category(c)
    return cat == "Cc" or (cat == "Cf" and unicodedata.bidirectional(c) in (
        "LRE", "RLE", "LRO", "RLO", "PDF", "LRI", "RLI", "FSI", "PDI")) or cat in ("Zl", "Zp")


def _visible(c: str) -> str:
    if c in _VISIBLE_CONTROLS:
        return _VISIBLE_CONTROLS[c]
    o = ord(c)
    return f"\\x{o:02x}" if o < 0x100 else f"\\u{o:04x}"


_CONTROL_RE = re.compile("[\x00-\x1f\x7f-\x9f\u061c\u200e\u200f\u2028\u2029"
                         "\u202a-\u202e\u2066-\u2069]")


def escape_controls(text: str, keep: str = "") -> str:
    """``text`` with control characters (ESC, the rest of C0 and C1, DEL, bidi
    overrides, line separators) written as visible escapes (``\\x1b``); those in
    ``keep`` (e.g. ``"\\n\\t"`` for a multi-line block) stay."""
    if not _CONTROL_RE.search(text):
        return text
    return _CONTROL_RE.sub(lambda m: m[0] if m[0] in keep or not _is_control(m[0])
                           else _visible(m[0]), text)


def shown(text: str, keep: str = "") -> str:
    """Text from outside as it may be shown: secrets scrubbed, controls escaped."""
    return escape_controls(scrub_text(text), keep)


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
    is saved, and make its control characters visible (a model's answer is in the title;
    an ESC there would be drawn as a missing glyph and echoed raw in the font warning)."""
    from matplotlib.text import Text

    secrets = secret_values()
    for t in fig.findobj(Text):
        text = t.get_text()
        clean = escape_controls(scrub_text(text, secrets), keep="\n")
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
