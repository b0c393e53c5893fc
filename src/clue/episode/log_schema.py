"""What each record of an episode log holds, and reading a log as untrusted input.

A log may come from anyone (``clue report`` renders logs mailed in, hand-edited or cut
by a crash), so every record is checked against this schema before a page is made of
it: a line that is no JSON object, a record of an unknown type or a field of another
type is left out with one line saying which and why, never a traceback, and the rest of
the log still makes its page.

The fields are those the writers write: :class:`~clue.episode.recorder.StepRecord` for
``step`` and :class:`~clue.episode.recorder.EpisodeResult` for ``end`` (taken from
their annotations, so a new field is checked as soon as it is written), with the
nested usage, message and inspection shapes spelt out; ``start``, ``picture`` and
``grade`` are small and listed here. Fields a newer writer adds are kept unchecked.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import typing
from pathlib import Path
from typing import Any

from typing_extensions import TypedDict

from clue.episode.log import MAX_LOG_BYTES
from clue.episode.recorder import EpisodeResult, StepRecord
from clue.files import InputFileError, read_text

MAX_PROBLEMS = 200  # reported one by one; beyond that, a count


class UsageRecord(TypedDict, total=False):
    prompt_tokens: int
    completion_tokens: int
    latency_s: float
    estimated: bool


class MessageRecord(TypedDict, total=False):
    role: str
    content: str


class InspectionRecord(TypedDict, total=False):
    question: str
    reply: str
    marker: tuple[float, float] | None
    marker_on: str
    image: str


# Annotations narrower than the dataclasses' own (whose dict[str, Any] says nothing of
# what a reader relies on).
_NARROWER: dict[str, Any] = {
    "llm_usage": UsageRecord, "vlm_usage": UsageRecord | None,
    "prompt": list[MessageRecord], "inspection": InspectionRecord | None,
}


def _fields_of(cls: type, skip: tuple[str, ...] = ()) -> dict[str, Any]:
    hints = typing.get_type_hints(cls)
    return {f.name: _NARROWER.get(f.name, hints[f.name]) for f in dataclasses.fields(cls)
            if f.name not in skip}


SCHEMA: dict[str, dict[str, Any]] = {
    "start": {"task": str, "policy": str, "budget": int, "env": str, "task_id": str | None,
              "task_type": str | None, "seed": int, "vlm": str,
              "config": dict[str, Any], "prior_map": str},
    "step": _fields_of(StepRecord),
    "end": {**_fields_of(EpisodeResult, skip=("steps",)), "time_s": float},
    "picture": {"topdown": str},
    "grade": {"success": bool, "reason": str, "resolved": list[str | None]},
}


@functools.cache
def _adapter(tp: Any) -> Any:
    import pydantic

    return pydantic.TypeAdapter(tp)


def check_field(tp: Any, value: Any) -> bool:
    """Whether ``value`` (as JSON gave it) is of the annotation ``tp``: strict types (no
    ``"3"`` for an int, no ``1`` for a bool), JSON arrays for tuples, finite numbers."""
    import pydantic

    if not _finite(value):
        return False
    try:
        _adapter(tp).validate_json(json.dumps(value), strict=True)
    except (pydantic.ValidationError, ValueError, TypeError, RecursionError):
        return False
    return True


def _finite(value: Any, depth: int = 0) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if depth > 50:
        return True  # deeper than any field checked: pydantic judges the shape
    if isinstance(value, dict):
        return all(_finite(v, depth + 1) for v in value.values())
    if isinstance(value, list):
        return all(_finite(v, depth + 1) for v in value)
    return True


def _kind(value: Any) -> str:
    if value is None:
        return "null"
    return {dict: "an object", list: "a list", str: "a string", bool: "a boolean",
            int: "an integer", float: "a number"}.get(type(value), type(value).__name__)


def type_name(tp: Any) -> str:
    """An annotation as a reader of the problem line would say it."""
    if isinstance(tp, type) and not typing.get_args(tp):
        return tp.__name__
    text = str(tp).replace("typing.", "").replace("NoneType", "None")
    return text.replace(f"{__name__}.", "")


@dataclasses.dataclass
class CheckedLog:
    """The usable records of a log, in order, and one line per thing left out."""

    path: Path
    records: list[dict[str, Any]]
    problems: list[str]


def check_record(rec: Any, where: str) -> tuple[dict[str, Any] | None, list[str]]:
    """``rec`` with every field of the wrong type left out (None: no usable record),
    and a line per problem."""
    if not isinstance(rec, dict):
        return None, [f"{where}: {_kind(rec)}, not a record (a JSON object); left out"]
    kind = rec.get("type")
    schema = SCHEMA.get(kind) if isinstance(kind, str) else None
    if schema is None:
        return None, [f"{where}: record type {str(kind)[:40]!r} is none of "
                      f"{', '.join(SCHEMA)}; left out"]
    out: dict[str, Any] = {"type": kind}
    problems = []
    for key, value in rec.items():
        if key == "type":
            continue
        tp = schema.get(key) if isinstance(key, str) else None
        if tp is not None and not check_field(tp, value):
            problems.append(f"{where}: {kind}.{key} is {_kind(value)}, not "
                            f"{type_name(tp)}; left out")
            continue
        out[key] = value
    return out, problems


def read_checked_log(path: str | Path) -> CheckedLog:
    """Every record of the log at ``path`` that can be used, checked against
    :data:`SCHEMA`. A torn last line (a crash while it was written) is skipped quietly;
    the file itself goes through the bounded reader (:class:`InputFileError`)."""
    path = Path(path)
    text = read_text(path, MAX_LOG_BYTES, "episode log")
    lines = text.splitlines()
    records: list[dict[str, Any]] = []
    problems: list[str] = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = f"{path.name}:{n}"
        try:
            rec = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            if n < len(lines):  # a last line may be torn by a kill; others are damage
                problems.append(f"{where}: not a JSON line; left out")
            continue
        checked, why = check_record(rec, where)
        problems += why
        if checked is not None:
            records.append(checked)
    if len(problems) > MAX_PROBLEMS:
        problems = [*problems[:MAX_PROBLEMS], f"... and {len(problems) - MAX_PROBLEMS} more"]
    return CheckedLog(path, records, problems)


__all__ = ["SCHEMA", "CheckedLog", "InputFileError", "check_field", "check_record",
           "read_checked_log"]
