"""Record a real-model run and replay it offline: ``record:SPEC:FILE``, ``replay:FILE``.

``record:SPEC:FILE`` wraps any other spec (``record:openai:gpt-5.1:run.jsonl``,
``record:http://localhost:8000/v1#qwen:run.jsonl``). SPEC may hold colons, so FILE is
what follows the *last* colon: it must end in ``.jsonl`` and cannot itself hold a colon.
The file is JSON lines: a ``recording`` header (the scrubbed spec, the backend's name,
the clue version, the time), then one ``call`` per request, written, flushed and fsynced
as the call completes, so a crash keeps every completed call. A call holds the request
and the reply with its usage, or the error the backend raised. Every string is scrubbed
of secrets (:mod:`clue.redact`), and a URL's ``user:password@`` and query are cut from
the recorded spec. A recording is never overwritten.

``replay:FILE`` answers the i-th call with the i-th recorded reply and its recorded
usage (so token and latency figures match), with no model and no network. Each request
is compared with the recorded one; at the first difference a warning says where the run
diverges (call number, episode step, a short diff) and the replay goes on;
``replay:strict:FILE`` stops there with an error instead. A run that asks for more
calls than were recorded gets an :class:`~clue.llm.base.LLMError`, which the episode
loop records as a failed step like any backend failure.

This module holds the file format and the LLM side; :mod:`clue.vlm.record` the VLM side.
"""

from __future__ import annotations

import difflib
import json
import logging
import os
import re
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit, urlunsplit

from clue.llm.base import LLM, LLMError, Message, Reply, Usage, read_text
from clue.redact import REDACTED, scrub, scrub_text, shown

log = logging.getLogger(__name__)

RECORD = "record:"
REPLAY = "replay:"
STRICT = "strict:"
FORMAT = 1  # of the recording file; bumped when a reader of old files would misread
_URLS = re.compile(r"https?://[^\s#]+")
# The observation's heading (clue.policy.observation): the step a prompt was made for.
_STEP = re.compile(r"^## Step (\d+) of \d+", re.MULTILINE)
DIFF_LINES = 12  # of a divergence warning's diff
DIFF_LINE_CHARS = 200


def is_recorded(spec: str) -> bool:
    """Whether ``spec`` records or replays (one file per episode)."""
    return spec.strip().startswith((RECORD, REPLAY))


def split_record(spec: str, kind: str, forms: tuple[str, ...]) -> tuple[str, Path]:
    """``record:SPEC:FILE`` -> (SPEC, FILE); FILE is what follows the last colon."""
    from clue.llm.base import SpecError

    rest = spec.strip().removeprefix(RECORD)
    inner, colon, file = rest.rpartition(":")
    inner, file = inner.strip(), file.strip()
    if not colon or not inner:
        raise SpecError(spec, kind, forms, "expected record:SPEC:FILE, e.g. "
                        "record:openai:gpt-5.1:run.jsonl (FILE after the last colon)")
    if not file.endswith(".jsonl"):
        raise SpecError(spec, kind, forms, f"the recording {file!r} (what follows the last "
                        "colon) must be a .jsonl file, and its name cannot hold a colon")
    if is_recorded(inner):
        raise SpecError(spec, kind, forms, "a recording cannot record or replay another")
    return inner, Path(file)


def split_replay(spec: str, kind: str, forms: tuple[str, ...]) -> tuple[Path, bool]:
    """``replay:FILE`` or ``replay:strict:FILE`` -> (FILE, strict)."""
    from clue.llm.base import SpecError

    rest = spec.strip().removeprefix(REPLAY).strip()
    strict = rest.startswith(STRICT)
    rest = rest.removeprefix(STRICT).strip()
    if not rest:
        raise SpecError(spec, kind, forms, "expected a recording after 'replay:'")
    return Path(rest), strict


def scrub_spec(spec: str) -> str:
    """``spec`` with secrets, any URL's ``user:password@`` and its whole query redacted
    (a recording is shared: even a harmless-looking query stays out)."""
    def cut_query(m: re.Match[str]) -> str:
        parts = urlsplit(m[0])
        return urlunsplit((parts.scheme, parts.netloc, parts.path,
                           REDACTED if parts.query else "", parts.fragment))

    return scrub_text(_URLS.sub(cut_query, spec))


def _plain(value: Any) -> Any:
    """JSON for numpy scalars (pixel coordinates); anything else is a bug."""
    if hasattr(value, "item"):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not JSON serialisable")


def as_json(value: Any) -> Any:
    """``value`` as it reads back from the file (tuples as lists, numpy as Python, secrets
    scrubbed), so that a live request and a recorded one compare equal when they are."""
    return json.loads(json.dumps(scrub(value), default=_plain))


class Recording:
    """The recording file being written: the header with the first call, then one line per
    call. The file is made on the first call, so a run that fails before any (a bad
    ``--vlm``, say) leaves no file that would block its rerun."""

    def __init__(self, path: Path, kind: str, spec: str, backend: str) -> None:
        from clue.outputs import check_output_file

        self.option = f"--{kind} record:"
        check_output_file(path, self.option, {".jsonl"})
        if path.exists():
            raise self._exists(path)
        self.path = path
        self.kind = kind
        self.spec = scrub_spec(spec)
        self.backend = backend
        self.calls = 0

    def _exists(self, path: Path) -> Exception:
        from clue.outputs import OutputPathError

        return OutputPathError(self.option, path, "exists; a recording is never overwritten "
                               "(remove it or name another file)")

    def start(self) -> None:
        """Make the file with its header: on the first call, or (a benchmark episode that
        made none) so that every recorded episode has its recording, of no calls."""
        from clue import __version__

        header = {"type": "recording", "format": FORMAT, "kind": self.kind, "spec": self.spec,
                  "backend": scrub_spec(self.backend), "clue_version": __version__,
                  "time": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
        try:
            with self.path.open("x", encoding="utf-8") as f:
                self._put(f, header)
        except OSError as e:  # made meanwhile, or the folder went away: a backend failure
            why = "exists" if isinstance(e, FileExistsError) else e.strerror
            raise LLMError(f"cannot start the recording {self.path} ({why})") from None

    def write(self, step: int | None, request: dict[str, Any], reply: dict[str, Any] | None,
              error: str | None = None) -> None:
        """One completed call: its reply, or the error the backend raised."""
        if self.calls == 0:
            self.start()
        self.calls += 1
        record: dict[str, Any] = {"type": "call", "n": self.calls, "step": step,
                                  "request": request}
        if error is None:
            record["reply"] = reply
        else:
            record["error"] = error
        # Opened per call: a recording has no close, and a crash between calls loses none.
        with self.path.open("a", encoding="utf-8") as f:
            self._put(f, record)

    @staticmethod
    def _put(f: Any, record: dict[str, Any]) -> None:
        f.write(json.dumps(scrub(record), default=_plain, ensure_ascii=False) + "\n")
        f.flush()
        os.fsync(f.fileno())


@dataclass(frozen=True)
class Call:
    """One recorded call: the request as recorded, and the reply (or the error)."""

    n: int
    step: int | None
    request: dict[str, Any]
    reply: Any  # the backend's reply, rebuilt; None when the call failed
    error: str | None


def load_recording(path: Path, kind: str, rebuild: Callable[[Any], Any]
                   ) -> tuple[dict[str, Any], list[Call]]:
    """The header and calls of a recording; ``rebuild`` makes a reply from its JSON and
    raises ``TypeError``/``KeyError``/``ValueError`` on a misshapen one."""
    text = read_text(path, "recording", "not a recording")
    lines = text.splitlines()
    records: list[dict[str, Any]] = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            if n == len(lines) and records:  # cut while written: the calls before it stand
                log.warning("%s:%d: the last line is cut (the recording run crashed while "
                            "writing it?); it is ignored", path, n)
                break
            raise LLMError(f"{path}:{n}: not a JSON line; not a recording") from None
        if not isinstance(rec, dict):
            raise LLMError(f"{path}:{n}: not a JSON object; not a recording")
        records.append({**rec, "_line": n})
    if not records or records[0].get("type") != "recording":
        raise LLMError(f"{path}: not a recording (no 'recording' header on its first line); "
                       f"make one with --{kind} record:SPEC:FILE")
    header = records[0]
    if header.get("kind") != kind:
        other = header.get("kind")
        if other not in ("llm", "vlm"):
            raise LLMError(f"{path}: the header's 'kind' is {other!r}, not 'llm' or 'vlm'")
        raise LLMError(f"{path} is a recording of an {str(other).upper()}, not of a "
                       f"{kind.upper()}; replay it with --{other} replay:{path}")
    if header.get("format") != FORMAT:
        raise LLMError(f"{path}: recording format {header.get('format')!r}; this clue reads "
                       f"format {FORMAT}")
    calls: list[Call] = []
    for rec in records[1:]:
        where = f"{path}:{rec['_line']}"
        if rec.get("type") != "call" or rec.get("n") != len(calls) + 1:
            raise LLMError(f"{where}: expected call {len(calls) + 1} of the recording")
        step, request, error = rec.get("step"), rec.get("request"), rec.get("error")
        if not isinstance(request, dict) or not (step is None or isinstance(step, int)):
            raise LLMError(f"{where}: a call needs a 'request' object and an integer 'step'")
        if error is not None:
            if not isinstance(error, str):
                raise LLMError(f"{where}: 'error' must be a string")
            calls.append(Call(len(calls) + 1, step, request, None, error))
            continue
        try:
            reply = rebuild(rec["reply"])
        except (TypeError, KeyError, ValueError, AttributeError) as e:
            raise LLMError(f"{where}: the recorded reply is misshapen ({type(e).__name__}: "
                           f"{str(e)[:200]})") from None
        calls.append(Call(len(calls) + 1, step, request, reply, None))
    return header, calls


def short_diff(recorded: str, live: str) -> str:
    """The changed lines of two texts, as a bounded unified diff."""
    lines = [ln[:DIFF_LINE_CHARS] for ln in difflib.unified_diff(
        recorded.splitlines(), live.splitlines(), "recorded", "this run", n=0, lineterm="")]
    more = len(lines) - DIFF_LINES
    return "\n".join(lines[:DIFF_LINES] + ([f"... ({more} more diff lines)"] if more > 0 else []))


class Replay:
    """The i-th call gets the i-th recorded reply; the first request unlike the recorded
    one is reported (or, strict, raised). Shared by the LLM and the VLM replays."""

    def __init__(self, path: Path, kind: str, strict: bool, rebuild: Callable[[Any], Any]
                 ) -> None:
        self.path = path
        self.kind = kind
        self.strict = strict
        self.header, self.recorded = load_recording(path, kind, rebuild)
        # A recording is untrusted text: what it says is shown, its control characters
        # visible, and cut.
        self.spec = shown(str(self.header.get("spec", "?")))[:300]
        self.calls = 0
        self.divergence: str | None = None  # the first difference, once there is one
        log.warning("replaying %s: %d %s call(s) recorded from %s (clue %s, %s)%s", path,
                    len(self.recorded), kind.upper(), self.spec,
                    shown(str(self.header.get("clue_version", "?")))[:40],
                    shown(str(self.header.get("time", "?")))[:40],
                    "; strict: a differing request stops it" if strict else "")

    def next(self, request: dict[str, Any], step: int | None,
             describe: Callable[[dict[str, Any], dict[str, Any]], str]) -> Any:
        """The reply to the next call; ``describe(recorded, live)`` says how two differing
        requests differ."""
        n = self.calls + 1
        if n > len(self.recorded):
            raise LLMError(f"replay of {self.path} ran out: call {n} asked for a reply, but "
                           f"the recording holds only {len(self.recorded)} "
                           f"{self.kind.upper()} call(s)")
        self.calls = n
        call = self.recorded[n - 1]
        live = as_json(request)
        if self.divergence is None and live != call.request:
            at = step if step is not None else call.step
            self.divergence = (f"replay of {self.path} diverges at {self.kind.upper()} call "
                               f"{n}" + (f" (episode step {at})" if at is not None else "")
                               + f": {shown(describe(call.request, live), keep=chr(10))}")
            if self.strict:
                raise LLMError(f"{self.divergence}\n(strict replay stops at the first "
                               "difference)")
            log.warning("%s\n(the replay goes on with the recorded replies)", self.divergence)
        if call.error is not None:
            raise LLMError(call.error)
        return call.reply


# ---------------------------------------------------------------------------------- LLM


def step_of(messages: list[dict[str, Any]]) -> int | None:
    """The episode step a policy prompt was made for, from its observation heading."""
    for m in messages:
        content = m.get("content")
        if isinstance(content, str) and (found := _STEP.search(content)) is not None:
            return int(found[1])
    return None


def _request(messages: list[Message], schema: dict[str, Any] | None) -> dict[str, Any]:
    return {"messages": [{"role": m.role, "content": m.content} for m in messages],
            "schema": schema}


def describe_llm(recorded: dict[str, Any], live: dict[str, Any]) -> str:
    """Which message differs first, with a diff of its text."""
    old, new = recorded.get("messages") or [], live["messages"]
    if not isinstance(old, list):  # a hand-edited recording: say so, do not fail on it
        return f"the recorded request's messages are {type(old).__name__}, not a list"
    for i, (a, b) in enumerate(zip(old, new, strict=False), 1):
        if a != b:
            if not isinstance(a, dict) or a.get("role") != b["role"]:
                role = a.get("role") if isinstance(a, dict) else a
                return f"message {i} is {b['role']!r}, recorded {role!r}"
            return (f"message {i} ({b['role']}) differs:\n"
                    f"{short_diff(str(a.get('content')), b['content'])}")
    if len(old) != len(new):
        return f"{len(new)} messages, recorded {len(old)}"
    return "the reply schema differs"


def usage_of(data: Any) -> Usage:
    """A recorded usage, its fields checked (the token tables add them up)."""
    usage = Usage(**data)
    if not (isinstance(usage.prompt_tokens, int) and isinstance(usage.completion_tokens, int)
            and isinstance(usage.latency_s, int | float)
            and isinstance(usage.estimated, bool)):
        raise TypeError(f"usage {data!r} has a field of the wrong type")
    return usage


def _rebuild_reply(data: Any) -> Reply:
    text = data["text"]
    if not isinstance(text, str):
        raise TypeError("'text' is not a string")
    return Reply(text, usage_of(data["usage"]))


class RecordingLLM:
    """Passes every call to ``inner`` and records the request and reply in a file."""

    def __init__(self, inner: LLM, path: Path, spec: str) -> None:
        self.inner = inner
        self.name = inner.name
        self.recording = Recording(path, "llm", spec, inner.name)

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply:
        request = _request(messages, schema)
        step = step_of(request["messages"])
        try:
            reply = self.inner.complete(messages, schema)
        except LLMError as e:  # recorded too: a replay ends the same way
            self._named()
            self.recording.write(step, request, None, str(e))
            raise
        self._named()
        self.recording.write(step, request, {"text": reply.text, "usage": asdict(reply.usage)})
        return reply

    def _named(self) -> None:
        # A URL-only spec learns its model from the server on first use.
        self.name = self.recording.backend = self.inner.name


class ReplayLLM:
    """Answers from a recording, offline (see the module docstring)."""

    def __init__(self, path: Path, strict: bool = False) -> None:
        self.replay = Replay(path, "llm", strict, _rebuild_reply)
        self.name = f"replay of {self.replay.spec}"

    @property
    def divergence(self) -> str | None:
        return self.replay.divergence

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply:
        request = _request(messages, schema)
        reply: Reply = self.replay.next(request, step_of(request["messages"]), describe_llm)
        # A copy: the caller adds usages up and must not change the recorded one.
        return Reply(reply.text, Usage(**asdict(reply.usage)))

