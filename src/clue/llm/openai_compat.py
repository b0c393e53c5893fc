"""Any OpenAI-compatible chat server: OpenAI itself, vLLM, Ollama, a llama.cpp server.

One client covers them all because they differ only in a few places, each handled
here rather than by the caller:

* **API key**: read from an environment variable (``OPENAI_API_KEY`` unless told
  otherwise). api.openai.com needs one, so a missing key fails at construction with a
  message naming the variable; local servers do not, so they get a dummy key.
* **Structured output**: a JSON schema goes out as ``response_format`` of type
  ``json_schema``. A server that rejects it gets ``json_object`` next and then nothing;
  the step down is logged once and remembered for later calls. Callers validate replies
  either way.
* **Optional parameters**: ``temperature`` and ``reasoning_effort`` are sent only when
  set, and dropped (once, logged) if the server says it does not support them, e.g.
  reasoning models that accept only the default temperature.
* **Retries**: the SDK's own retries are off so that every retry is logged and
  testable: 429, 408/409, 5xx, timeouts and connection errors are retried with
  exponential backoff, a bounded number of times.
  A ``Retry-After`` longer than ``max_backoff_s`` is cut to it, and the warning says so.
* **Usage**: token counts from the reply's ``usage``; servers that send none (or nulls)
  are counted locally (``estimated=True``). Latency is the wall time of the whole call,
  retries included, because that is what the robot waits.
* **Shape**: the SDK does not validate replies, so a server that sends ``content`` as a
  number or ``message`` as a string would surface as a ``TypeError`` deep in the
  caller; the reply's shape is checked here and a wrong one is an ``LLMError``.
* **Secrets**: the key is registered with :mod:`clue.redact`, and reply text and error
  bodies are scrubbed of it before anything else sees them (servers echo headers).
"""

from __future__ import annotations

import logging
import math
import os
import re
import time
from collections.abc import Callable
from functools import partial
from typing import Any, TypeVar, cast
from urllib.parse import urlsplit

import openai
from openai.types.chat import ChatCompletion

from clue.llm.base import LLMError, Message, Reply, Usage
from clue.llm.tokens import count_messages, count_tokens
from clue.redact import register_secret, scrub_text, shown

log = logging.getLogger(__name__)

OPENAI_URL = "https://api.openai.com/v1"
DEFAULT_KEY_ENV = "OPENAI_API_KEY"
DUMMY_KEY = "not-needed"  # local servers ignore the key, but the SDK wants one

_RETRY_STATUS = {408, 409, 429}  # plus every 5xx
_FORMATS: tuple[str | None, ...] = ("json_schema", "json_object", None)
_FORMAT_WORDS = ("response_format", "json_schema", "json_object")
_THINK = re.compile(r"^\s*<think>.*?</think>\s*", re.DOTALL)

T = TypeVar("T")


def is_openai_url(base_url: str) -> bool:
    """Whether ``base_url`` is OpenAI's own API (which needs a real key)."""
    return (urlsplit(base_url).hostname or "").lower() == "api.openai.com"


def normalize_base_url(base_url: str) -> str:
    """Add the ``/v1`` that users often leave off (``http://localhost:8000``)."""
    url = base_url.rstrip("/")
    if urlsplit(url).path in ("", "/"):
        url += "/v1"
    return url


class OpenAICompatLLM:
    """Chat completions from an OpenAI-compatible server.

    ``name`` is the backend spec that rebuilds it (``openai:MODEL@URL``).
    ``model=None`` asks the server which model it serves (``/v1/models``) on the first
    call; that suits llama.cpp and single-model vLLM servers.
    """

    def __init__(
        self,
        model: str | None,
        base_url: str | None = None,
        *,
        api_key_env: str = DEFAULT_KEY_ENV,
        temperature: float | None = None,
        reasoning_effort: str | None = None,
        max_tokens: int | None = None,
        timeout_s: float = 120.0,
        max_tries: int = 4,
        backoff_s: float = 1.0,
        max_backoff_s: float = 30.0,
    ) -> None:
        if max_tries < 1:
            raise ValueError("max_tries must be at least 1")
        self.base_url = normalize_base_url(base_url or OPENAI_URL)
        self.model = model
        self.api_key_env = api_key_env
        key = os.environ.get(api_key_env, "").strip()
        if not key:
            if is_openai_url(self.base_url):
                raise LLMError(
                    f"no API key for {self.base_url}: set the environment variable "
                    f"{api_key_env} (e.g. `export {api_key_env}=sk-...`), or use a local "
                    "OpenAI-compatible server, or the offline rule-based policy")
            key = DUMMY_KEY
        else:
            register_secret(key)
        self.max_tries = max_tries
        self.backoff_s = backoff_s
        self.max_backoff_s = max_backoff_s
        # Optional request parameters: sent only when set, dropped if the server refuses.
        self._params: dict[str, Any] = {}
        if temperature is not None:
            self._params["temperature"] = temperature
        if reasoning_effort is not None:
            self._params["reasoning_effort"] = reasoning_effort
        if max_tokens is not None:  # OpenAI's reasoning models refuse the older name
            limit = "max_completion_tokens" if is_openai_url(self.base_url) else "max_tokens"
            self._params[limit] = max_tokens
        self._format = 0  # index into _FORMATS; only ever moves down the list
        self._client = openai.OpenAI(base_url=self.base_url, api_key=key,
                                     timeout=timeout_s, max_retries=0)
        self.name = self._spec()

    # ------------------------------------------------------------------ the LLM seam

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply:
        """One chat completion; see the module docstring for what happens on failure."""
        wire = [{"role": m.role, "content": m.content} for m in messages]
        return self.send(wire, schema, lambda: count_messages(messages))

    # ------------------------------------------------------------------ shared with the VLM

    def send(self, messages: list[dict[str, Any]], schema: dict[str, Any] | None,
             estimate_prompt_tokens: Callable[[], int]) -> Reply:
        """Send already-built wire messages (the VLM's carry images).

        ``estimate_prompt_tokens`` is called only when the server reports no usage.
        """
        start = time.perf_counter()
        model = self._resolve_model()
        while True:
            kwargs: dict[str, Any] = {"model": model, "messages": messages, **self._params}
            fmt = _FORMATS[self._format] if schema is not None else None
            if schema is not None and fmt is not None:
                kwargs["response_format"] = _response_format(fmt, schema)
            try:
                resp = self._retrying(partial(self._create, kwargs), "chat completion")
                break
            except openai.APIStatusError as e:
                if fmt is not None and _mentions(e, *_FORMAT_WORDS):
                    self._format += 1
                    log.warning("%s rejected response_format %r (%s); using %s from now on",
                                self.name, fmt, _error_text(e),
                                _FORMATS[self._format] or "no response_format")
                    continue
                dropped = next((p for p in self._params if _mentions(e, p)), None)
                if dropped is not None and e.status_code in (400, 422):
                    del self._params[dropped]
                    log.warning("%s does not support %s (%s); no longer sending it",
                                self.name, dropped, _error_text(e))
                    continue
                raise self._error(e) from e
            except openai.OpenAIError as e:  # e.g. a reply that is not OpenAI-shaped
                raise LLMError(f"{self.name}: {e}") from e
        latency = time.perf_counter() - start
        text = scrub_text(self._reply_text(resp))
        text = _THINK.sub("", text)  # reasoning models served locally inline their thoughts
        counts = _usage_counts(getattr(resp, "usage", None))
        if counts is not None:
            usage = Usage(counts[0], counts[1], latency)
        else:
            usage = Usage(estimate_prompt_tokens(), count_tokens(text), latency, estimated=True)
        return Reply(text, usage)

    def _reply_text(self, resp: object) -> str:
        """The text of the first choice, or an ``LLMError`` saying what is misshapen."""
        def bad(what: str) -> LLMError:
            return LLMError(f"{self.name} did not answer like an OpenAI-compatible server "
                            f"({what}; check the base URL {self.base_url}, usually ending "
                            "in /v1)")

        if not isinstance(resp, ChatCompletion):
            raise bad(f"the reply is {type(resp).__name__}, not a chat completion")
        choices = _field(resp, "choices")
        if not isinstance(choices, list) or not choices:
            raise bad("no choices")
        msg = _field(choices[0], "message")
        if msg is None or isinstance(msg, str | int | float | list):
            raise bad(f"choices[0].message is {type(msg).__name__}, not an object")
        content = _field(msg, "content")
        if content is None:
            refusal = _field(msg, "refusal")
            return refusal if isinstance(refusal, str) else ""
        if isinstance(content, str):
            return content
        if isinstance(content, list) and all(
                isinstance(p, dict) and isinstance(p.get("text"), str) for p in content):
            return "".join(p["text"] for p in content)  # content parts, as some servers send
        raise bad(f"choices[0].message.content is {type(content).__name__}, not text")

    # ------------------------------------------------------------------ internals

    def _spec(self) -> str:
        """The backend spec that names this client (see :mod:`clue.config.specs`)."""
        if self.model is None:
            return self.base_url
        if self.base_url == OPENAI_URL:
            return f"openai:{self.model}"
        return f"openai:{self.model}@{self.base_url}"

    def _create(self, kwargs: dict[str, Any]) -> ChatCompletion:
        return cast(ChatCompletion, self._client.chat.completions.create(**kwargs))

    def _resolve_model(self) -> str:
        if self.model is not None:
            return self.model
        try:
            page = self._retrying(lambda: self._client.models.list(), "model list")
            ids = [m.id for m in page.data]
        except openai.OpenAIError as e:
            raise LLMError(f"{self.base_url}: cannot list the served models ({e}); name the "
                           f"model with {self.base_url}#MODEL") from e
        if len(ids) != 1:
            served = ", ".join(ids) if ids else "none"
            raise LLMError(f"{self.base_url} serves {len(ids)} models ({served}); name one "
                           f"with {self.base_url}#MODEL")
        self.model = ids[0]
        self.name = self._spec()
        log.info("%s serves model %s", self.base_url, self.model)
        return self.model

    def _retrying(self, call: Callable[[], T], what: str) -> T:
        """``call()``, retried on transient failures; other API errors pass through."""
        for attempt in range(1, self.max_tries + 1):
            try:
                return call()
            except openai.APIStatusError as e:
                if e.status_code not in _RETRY_STATUS and e.status_code < 500:
                    raise
                if _mentions(e, *_FORMAT_WORDS):
                    raise  # a server that 500s on a format: retrying will not help
                reason = f"HTTP {e.status_code}: {_error_text(e)}"
                retry_after = _retry_after(e)
            except openai.APIConnectionError as e:  # includes timeouts
                reason = "timed out" if isinstance(e, openai.APITimeoutError) else f"{e}"
                retry_after = None
            if attempt == self.max_tries:
                raise LLMError(f"{self.name}: {what} failed after {attempt} tries "
                               f"({reason}){self._hint(reason)}")
            delay = min(self.backoff_s * 2 ** (attempt - 1), self.max_backoff_s)
            capped = ""
            if retry_after is not None:
                if retry_after > self.max_backoff_s:
                    capped = (f" (the server asked for Retry-After {retry_after:g} s; "
                              f"waiting at most {self.max_backoff_s:g} s)")
                delay = max(delay, min(retry_after, self.max_backoff_s))
            log.warning("%s: %s failed (%s), try %d/%d; retrying in %.2f s%s",
                        self.name, what, reason, attempt, self.max_tries, delay, capped)
            time.sleep(delay)
        raise AssertionError("unreachable")

    def _hint(self, reason: str) -> str:
        if "timed out" in reason or "HTTP" in reason:
            return ""
        return f"; is the server at {self.base_url} running?"

    def _error(self, e: openai.APIStatusError) -> LLMError:
        text = f"{self.name}: HTTP {e.status_code}: {_error_text(e)}"
        if e.status_code == 401:
            text += f" (check the API key in ${self.api_key_env})"
        elif e.status_code == 404:
            text += (f" (check the model name {self.model!r} and that the base URL "
                     f"{self.base_url} ends in the server's API root, usually /v1)")
        return LLMError(text)


def _response_format(fmt: str, schema: dict[str, Any]) -> dict[str, Any]:
    if fmt == "json_object":
        return {"type": "json_object"}
    name = re.sub(r"[^A-Za-z0-9_-]", "_", str(schema.get("title", "reply")))[:64] or "reply"
    return {"type": "json_schema", "json_schema": {"name": name, "schema": schema, "strict": False}}


ERROR_CHARS = 300  # of a server's error text in a message: enough to say what is wrong


def _error_text(e: openai.APIStatusError) -> str:
    """The server's own words, scrubbed (bodies echo headers), control characters made
    visible (they are printed) and cut."""
    body = e.body
    text = e.message
    if isinstance(body, dict):
        err = body.get("error", body)
        if isinstance(err, dict) and err.get("message"):
            text = str(err["message"])
        elif isinstance(err, str):
            text = err
    text = " ".join(shown(text).split())
    return text if len(text) <= ERROR_CHARS else text[: ERROR_CHARS - 1] + "…"


def _field(obj: object, name: str) -> Any:
    """``obj.name`` or ``obj[name]``: the SDK leaves parts it could not type as dicts."""
    if isinstance(obj, dict):
        return obj.get(name)
    return getattr(obj, name, None)


def _usage_counts(usage: object) -> tuple[int, int] | None:
    """(prompt, completion) tokens if the server reported both as counts, else None."""
    if usage is None:
        return None
    counts = (_field(usage, "prompt_tokens"), _field(usage, "completion_tokens"))
    if all(isinstance(c, int) and not isinstance(c, bool) and c >= 0 for c in counts):
        return counts[0], counts[1]
    return None


def _mentions(e: openai.APIStatusError, *words: str) -> bool:
    body = e.body if isinstance(e.body, dict) else {}
    err = body.get("error", body)
    param = err.get("param") if isinstance(err, dict) else None
    text = f"{e.message} {body} {param}".lower()
    return any(w in text for w in words)


def _retry_after(e: openai.APIStatusError) -> float | None:
    value = e.response.headers.get("retry-after")
    try:
        seconds = float(value) if value is not None else None
    except ValueError:  # an HTTP date: rare, and the backoff covers it
        return None
    return seconds if seconds is not None and math.isfinite(seconds) and seconds >= 0 else None
