"""CLUE's policy: one LLM call per iteration returns the new hypothesis and one action.

The reply must be one JSON object ``{"hypothesis": {...}, "action": {...}}``. The JSON
schema of that object goes to the backend (servers with structured output enforce it;
others ignore it), but the reply is always parsed leniently (```json fences, prose or
``<think>`` blocks around the object are tolerated) and validated strictly with
pydantic. An invalid reply is re-asked with the validation error appended, at most
``max_reasks`` times, and each re-ask is noted in ``PolicyStep.notes``.

If the replies are still invalid, ``step`` raises ``PolicyError`` carrying the usage
and call count spent. We raise rather than fall back to a made-up action because any
fallback (say, a no-op ``query``) would be an action the model never chose, would
spend budget invisibly and would blur what the benchmark measures; the runner records
the error as a failed step and ends the episode unanswered. Backend failures
(``LLMError``) propagate unchanged: they are infrastructure faults, not decisions.
"""

from __future__ import annotations

import json
import re
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError

from clue.llm.base import LLM, Message, Usage
from clue.policy.actions import Action
from clue.policy.base import PolicyError, PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import Observation
from clue.policy.prompts import (
    GOAL_CHARS,
    MAX_ENTRIES,
    MAX_FAILED_STARTS,
    MAX_REPLY_CHARS,
    TEXT_CHARS,
    PromptConfig,
    bounds_text,
    reask_message,
    system_prompt,
    user_message,
)


class PolicyOutput(BaseModel):
    """What the LLM returns each iteration: h_i and a_i."""

    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)

    hypothesis: Hypothesis
    action: Action


def output_schema() -> dict[str, Any]:
    """JSON schema of ``PolicyOutput``, shaped for strict structured-output APIs.

    Built from ``PolicyOutput.model_json_schema`` in serialization mode (so that the
    ``name`` tags, which have Python defaults, are required), then: ``oneOf`` becomes
    ``anyOf`` (equivalent here, as the ``name`` constants are disjoint, and the form
    OpenAI's strict mode accepts), and ``discriminator``, ``default`` and ``title`` are
    dropped below the root (not needed to constrain output; some servers reject them).
    """
    schema: dict[str, Any] = _strictify(PolicyOutput.model_json_schema(mode="serialization"))
    schema["title"] = "PolicyOutput"  # the root title names the schema for the API
    return schema


def _strictify(schema: Any) -> Any:
    """Rewrite one schema node; ``properties`` and ``$defs`` map names to schemas, so
    their keys are names, never keywords to drop."""
    if isinstance(schema, list):
        return [_strictify(v) for v in schema]
    if not isinstance(schema, dict):
        return schema
    out: dict[str, Any] = {}
    for key, value in schema.items():
        if key in ("properties", "$defs"):
            out[key] = {name: _strictify(sub) for name, sub in value.items()}
        elif key not in ("discriminator", "default", "title"):
            out["anyOf" if key == "oneOf" else key] = _strictify(value)
    return out


# ----------------------------------------------------------------------- bounds
_LONG_TEXT = frozenset(("goal", "text"))  # the fields allowed GOAL_CHARS


def check_bounds(data: Any, path: str = "") -> list[str]:
    """Problems with ``data`` (a reply's JSON) against the bounds, one line each."""
    problems: list[str] = []
    if isinstance(data, str):
        limit = GOAL_CHARS if path.rsplit(".", 1)[-1] in _LONG_TEXT else TEXT_CHARS
        if len(data) > limit:
            problems.append(f"- {path or 'reply'}: {len(data)} characters; at most {limit}")
    elif isinstance(data, dict):
        for k, v in data.items():
            problems += check_bounds(v, f"{path}.{k}" if path else str(k))
    elif isinstance(data, list):
        if len(data) > MAX_ENTRIES:
            problems.append(f"- {path}: {len(data)} items; at most {MAX_ENTRIES}")
        for i, v in enumerate(data[:MAX_ENTRIES]):
            problems += check_bounds(v, f"{path}[{i}]")
    return problems


class BoundsError(ValueError):
    """A reply that is valid but too long somewhere; the message lists where."""


# ----------------------------------------------------------------------- parsing
_THINK = re.compile(r"<think>.*?</think>", re.DOTALL | re.IGNORECASE)
_KEYS = frozenset(("hypothesis", "action"))


def extract_json(text: str) -> dict[str, Any]:
    """The reply's JSON object, tolerating fences, prose and ``<think>`` blocks.

    Prefers the last top-level object that has both ``hypothesis`` and ``action`` (a
    model that drafts and then corrects itself means the later one); merges a lone
    ``{"hypothesis": ...}`` and ``{"action": ...}``; raises ``ValueError`` otherwise.
    """
    if len(text) > MAX_REPLY_CHARS:
        raise BoundsError(f"- reply: {len(text)} characters; at most {MAX_REPLY_CHARS} (a "
                          "decision is a few hundred)")
    text = _THINK.sub("", text).strip()
    try:
        whole = json.loads(text)
    except (json.JSONDecodeError, RecursionError):
        pass
    else:
        if isinstance(whole, dict):
            return whole
    objects, first_error = _top_level_objects(text)
    full = [o for o in objects if o.keys() >= _KEYS]
    if full:
        return full[-1]
    merged: dict[str, Any] = {}
    for o in objects:
        merged.update({k: v for k, v in o.items() if k in _KEYS and k not in merged})
    if merged.keys() == _KEYS:
        return merged
    if objects:
        return objects[-1]  # let validation say which keys are missing
    if first_error is not None:
        raise ValueError(f"the reply contains no valid JSON object ({first_error}); check "
                         "quotes, commas and braces")
    raise ValueError("the reply contains no JSON object")


def _top_level_objects(text: str) -> tuple[list[dict[str, Any]], str | None]:
    """The JSON objects in ``text``, scanning from each ``{``. Bounded: a failed start
    costs up to the rest of the text, so after ``MAX_FAILED_STARTS`` of them the scan
    stops (80k unmatched braces would otherwise take minutes)."""
    decoder = json.JSONDecoder()
    objects: list[dict[str, Any]] = []
    first_error: str | None = None
    failed = 0
    i = text.find("{")
    while i != -1:
        try:
            value, end = decoder.raw_decode(text, i)
        except (json.JSONDecodeError, RecursionError) as e:
            if first_error is None:
                first_error = (f"{e.msg} at character {e.pos}"
                               if isinstance(e, json.JSONDecodeError) else "nested too deeply")
            failed += 1
            if failed >= MAX_FAILED_STARTS:
                break
            i = text.find("{", i + 1)
            continue
        if isinstance(value, dict):
            objects.append(value)
        i = text.find("{", end)
    return objects, first_error


def parse_output(text: str) -> PolicyOutput:
    """Parse, bound and validate a reply; raises ``ValueError`` (``ValidationError`` and
    ``BoundsError`` are ones)."""
    data = extract_json(text)
    try:
        problems = check_bounds(data)
    except RecursionError:
        raise BoundsError("- reply: nested too deeply") from None
    if problems:
        more = f"\n- … and {len(problems) - 8} more" if len(problems) > 8 else ""
        raise BoundsError("\n".join(problems[:8]) + more + f"\n(limits: {bounds_text()})")
    return PolicyOutput.model_validate(data)


def describe_error(exc: Exception) -> str:
    """A compact, model-readable account of why a reply was invalid."""
    if isinstance(exc, BoundsError):
        return str(exc)
    if not isinstance(exc, ValidationError):
        return f"- {exc}"
    lines = []
    errors = exc.errors(include_url=False)
    for err in errors[:8]:
        loc = ".".join(str(p) for p in err["loc"]) or "reply"
        line = f"- {loc}: {err['msg']}"
        value = err.get("input")
        if err["type"] != "missing" and not isinstance(value, dict):
            shown = json.dumps(value, ensure_ascii=False, default=str)
            line += f" (got {shown[:80] + '…' if len(shown) > 80 else shown})"
        lines.append(line)
    if len(errors) > 8:
        lines.append(f"- … and {len(errors) - 8} more errors")
    return "\n".join(lines)


# ------------------------------------------------------------------------ policy
class LLMPolicy:
    """The CLUE policy over any ``LLM`` backend.

    ``config`` selects the prompt variant (Oracle instructions, no tour hint); it may
    be replaced between episodes, e.g. ``policy.config = PromptConfig(instructions=...)``
    before each Oracle task. The policy keeps no transcript: each step sends the
    system prompt and one compact user message.
    """

    def __init__(self, llm: LLM, *, config: PromptConfig | None = None, max_reasks: int = 2,
                 use_schema: bool = True, name: str = "clue") -> None:
        if max_reasks < 0:
            raise ValueError("max_reasks must be >= 0")
        self.llm = llm
        self.config = config or PromptConfig()
        self.max_reasks = max_reasks
        self.use_schema = use_schema
        self.name = name
        self.task = ""
        self._schema = output_schema()

    def reset(self, task: str) -> None:
        self.task = task

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        text = observation.render(tour_hint=self.config.tour_hint)
        messages = [Message("system", system_prompt(self.config)),
                    Message("user", user_message(task, hypothesis, text, self.config))]
        schema = self._schema if self.use_schema else None
        usage, calls = Usage(), 0
        notes: list[str] = []
        while True:
            reply = self.llm.complete(messages, schema)
            usage, calls = usage + reply.usage, calls + 1
            try:
                out = parse_output(reply.text)
            except ValueError as exc:
                error = describe_error(exc)
                if calls > self.max_reasks:
                    raise PolicyError(
                        f"no valid reply after {calls} LLM call(s); last error:\n{error}",
                        usage=usage, calls=calls, prompt=messages, reply=reply.text,
                        notes=notes) from exc
                notes.append(f"re-asked: {error}")
                messages = [*messages, Message("assistant", reply.text),
                            Message("user", reask_message(error))]
                continue
            return PolicyStep(hypothesis=out.hypothesis, action=out.action, usage=usage,
                              calls=calls, prompt=messages, reply=reply.text, notes=notes)
