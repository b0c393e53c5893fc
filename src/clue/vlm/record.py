"""``--vlm record:SPEC:FILE`` and ``--vlm replay:FILE``: the VLM side of
:mod:`clue.llm.record` (same file format, same spec syntax).

A call is recorded as a fingerprint of the request, not the request: the question, the
marker and a SHA-256 of the image (an image per call would make a recording megabytes),
with the structured :class:`~clue.vlm.base.Inspection` that came back, usage included.
Replay returns the recorded inspection, so a shared real-model run replays with no VLM
and no network. A differing image hash is reported like any divergence; renders of one
scene can differ by a few pixel values across GPUs and drivers, so on another machine
the first warning may be the image's while the actions still agree.
"""

from __future__ import annotations

import hashlib
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from clue.llm.base import LLMError
from clue.llm.record import Recording, Replay, usage_of
from clue.types import Frame
from clue.vlm.base import VLM, Inspection, SeenObject


def fingerprint(frame: Frame, marker: tuple[float, float] | None,
                question: str) -> dict[str, Any]:
    """What identifies a VLM request: question, marker and the image's hash and shape."""
    rgb = np.ascontiguousarray(frame.rgb)
    return {"question": question,
            "marker": None if marker is None else [float(marker[0]), float(marker[1])],
            "image_sha256": hashlib.sha256(rgb.tobytes()).hexdigest(),
            "image_shape": list(rgb.shape)}


def describe_vlm(recorded: dict[str, Any], live: dict[str, Any]) -> str:
    """Which fields of two fingerprints differ."""
    parts = []
    for key in ("question", "marker", "image_shape", "image_sha256"):
        if recorded.get(key) != live[key]:
            if key == "image_sha256":
                parts.append("the image differs (another view, or another renderer)")
            else:
                parts.append(f"{key} {live[key]!r}, recorded {recorded.get(key)!r}")
    return "; ".join(parts) or "the request differs"


def _seen(data: Any) -> SeenObject:
    seen = SeenObject(**data)
    if not (isinstance(seen.name, str) and isinstance(seen.u, int | float)
            and isinstance(seen.v, int | float)):
        raise TypeError(f"seen object {str(data)[:100]} has a field of the wrong type")
    return seen


def _rebuild_inspection(data: Any) -> Inspection:
    if data["marker_on"] not in ("object", "wall", "floor", "nothing", "unknown"):
        raise ValueError(f"marker_on {data['marker_on']!r}")
    if not (isinstance(data["answer"], str) and isinstance(data["text"], str)
            and isinstance(data["others"], list)):
        raise TypeError("'answer' and 'text' must be strings, 'others' a list")
    target = None if data["target"] is None else _seen(data["target"])
    # recordings older than a field replay without it
    return Inspection(data["marker_on"], target, data["answer"],
                      [_seen(o) for o in data["others"]], data["text"],
                      usage_of(data["usage"]),
                      on_target=[_seen(o) for o in data.get("on_target", [])],
                      room=str(data.get("room", "")),
                      far=[_seen(o) for o in data.get("far", [])])


class RecordingVLM:
    """Passes every inspection to ``inner`` and records its fingerprint and reply."""

    def __init__(self, inner: VLM, path: Path, spec: str) -> None:
        self.inner = inner
        self.name = inner.name
        self.recording = Recording(path, "vlm", spec, inner.name)

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        request = fingerprint(frame, marker, question)
        try:
            reply = self.inner.inspect(frame, marker, question)
        except LLMError as e:  # recorded too: a replay ends the same way
            self.recording.write(None, request, None, str(e))
            raise
        self.name = self.recording.backend = self.inner.name
        self.recording.write(None, request, asdict(reply))
        return reply


class ReplayVLM:
    """Answers inspections from a recording, offline."""

    def __init__(self, path: Path, strict: bool = False) -> None:
        self.replay = Replay(path, "vlm", strict, _rebuild_inspection)
        self.name = f"replay of {self.replay.spec}"

    @property
    def divergence(self) -> str | None:
        return self.replay.divergence

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        reply: Inspection = self.replay.next(fingerprint(frame, marker, question), None,
                                             describe_vlm)
        return reply

