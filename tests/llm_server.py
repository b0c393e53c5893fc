"""A real OpenAI-compatible HTTP server on 127.0.0.1, for tests.

It lets tests run the real ``openai`` SDK and the real HTTP path of
:class:`clue.llm.openai_compat.OpenAICompatLLM` with no network: scripted replies
(strings, or functions of the request body), OpenAI-style ``usage``, injected
failures (a 429 once, a 500, a stall past the client's timeout), rejection of
``response_format`` types, and a record of every request body it received.

Use it through the ``llm_server`` fixture (``tests/conftest.py``) or directly::

    with FakeChatServer(["first reply", lambda body: "second"]) as server:
        llm = OpenAICompatLLM("test-model", server.url)
        ...
        assert server.requests[0]["model"] == "test-model"
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler
from typing import Any

from clue.app.fault_server import LoopbackServer

Responder = Callable[[dict[str, Any]], str]


@dataclass
class Failure:
    """One injected failure: HTTP ``status`` with an OpenAI-style error body, or a stall."""

    status: int = 500
    message: str = "injected failure"
    stall_s: float = 0.0  # sleep this long first (past the client's timeout: a timeout)
    headers: dict[str, str] = field(default_factory=dict)


class FakeChatServer(LoopbackServer):
    """``/v1/chat/completions`` and ``/v1/models`` with scripted behaviour.

    * ``replies``: consumed in order; each is a string or ``f(request_body) -> str``.
      ``responder`` (if set) answers once the list is used up, for open-ended episodes.
      With neither left the server answers 400 "no scripted reply left".
    * ``usage``: when true, each reply carries ``usage`` with word counts (prompt: words
      of all message texts; completion: words of the reply); when false, no ``usage``.
    * ``reject_formats``: ``response_format`` types answered with a 400 naming them.
    * ``fail_next(...)``: the next request(s) fail before any reply is used.
    * ``requests``: every JSON body received on chat completions, in order;
      ``responses``: every body sent back.
    """

    thread_name = "fake-chat-server"
    poll_s = 0.02

    def __init__(self, replies: Iterable[str | Responder] = (), *, usage: bool = True,
                 models: Iterable[str] = ("test-model",),
                 responder: Responder | None = None) -> None:
        self.replies: list[str | Responder] = list(replies)
        self.responder = responder
        self.usage = usage
        self.models = list(models)
        self.reject_formats: set[str] = set()
        self.failures: list[Failure] = []
        self.requests: list[dict[str, Any]] = []
        self.responses: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []  # request headers, names lower-case
        self._lock = threading.Lock()
        super().__init__(_handler(self))

    # ------------------------------------------------------------------ control

    def add(self, *replies: str | Responder) -> None:
        with self._lock:
            self.replies.extend(replies)

    def fail_next(self, status: int = 500, times: int = 1, message: str = "injected failure",
                  stall_s: float = 0.0, headers: dict[str, str] | None = None) -> None:
        with self._lock:
            self.failures.extend(Failure(status, message, stall_s, dict(headers or {}))
                                 for _ in range(times))

    # ------------------------------------------------------------------ behaviour

    def _chat(self, body: dict[str, Any], headers: dict[str, str]) -> tuple[int, dict[str, Any],
                                                                          dict[str, str], float]:
        """(status, response body, extra headers, stall seconds) for one request."""
        with self._lock:
            self.requests.append(body)
            self.headers.append(headers)
            if self.failures:
                f = self.failures.pop(0)
                return f.status, _error(f.message, "server_error"), f.headers, f.stall_s
            fmt = (body.get("response_format") or {}).get("type")
            if fmt in self.reject_formats:
                return 400, _error(f"response_format type {fmt!r} is not supported by this "
                                   "server", "invalid_request_error", "response_format"), {}, 0.0
            if self.replies:
                reply = self.replies.pop(0)
            elif self.responder is not None:
                reply = self.responder
            else:
                return 400, _error("fake server has no scripted reply left",
                                   "invalid_request_error"), {}, 0.0
        text = reply(body) if callable(reply) else reply
        out: dict[str, Any] = {
            "id": f"chatcmpl-{len(self.requests)}", "object": "chat.completion",
            "created": int(time.time()), "model": body.get("model", ""),
            "choices": [{"index": 0, "finish_reason": "stop",
                         "message": {"role": "assistant", "content": text}}],
        }
        if self.usage:
            prompt = sum(len(_text_of(m.get("content")).split()) for m in body.get("messages", []))
            completion = len(text.split())
            out["usage"] = {"prompt_tokens": prompt, "completion_tokens": completion,
                            "total_tokens": prompt + completion}
        with self._lock:
            self.responses.append(out)
        return 200, out, {}, 0.0


def _text_of(content: object) -> str:
    if isinstance(content, str):
        return content
    if isinstance(content, list):  # multimodal parts: count only the text
        return " ".join(str(p.get("text", "")) for p in content if isinstance(p, dict))
    return ""


def _error(message: str, kind: str, param: str | None = None) -> dict[str, Any]:
    return {"error": {"message": message, "type": kind, "param": param, "code": None}}


def _handler(server: FakeChatServer) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"  # keep-alive, as the SDK's HTTP client expects

        def log_message(self, format: str, *args: Any) -> None:  # quiet test output
            pass

        def _send(self, status: int, body: dict[str, Any],
                  headers: dict[str, str] | None = None) -> None:
            data = json.dumps(body).encode()
            try:
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                for k, v in (headers or {}).items():
                    self.send_header(k, v)
                self.end_headers()
                self.wfile.write(data)
            except (BrokenPipeError, ConnectionResetError):  # the client gave up (timeout)
                pass

        def do_GET(self) -> None:
            if self.path.rstrip("/") == "/v1/models":
                self._send(200, {"object": "list", "data": [
                    {"id": m, "object": "model", "created": 0, "owned_by": "test"}
                    for m in server.models]})
            else:
                self._send(404, _error(f"no route {self.path}", "not_found"))

        def do_POST(self) -> None:
            length = int(self.headers.get("Content-Length", 0))
            raw = self.rfile.read(length)
            if self.path.rstrip("/") != "/v1/chat/completions":
                self._send(404, _error(f"no route {self.path}", "not_found"))
                return
            try:
                body = json.loads(raw)
            except json.JSONDecodeError:
                self._send(400, _error("body is not JSON", "invalid_request_error"))
                return
            status, out, headers, stall = server._chat(
                body, {k.lower(): v for k, v in self.headers.items()})
            if stall:
                time.sleep(stall)
            self._send(status, out, headers)

    return Handler
