"""The VLM seam: a captured frame, a marked point and a question in, a structured
inspection out.

The caller marks the point it wants looked at (set-of-mark style, see
:mod:`clue.vlm.marker`); the reply says what the marker is on, describes the marked
object (what it is, what it reads, what covers it), answers the question where the view
allows, and lists the other objects in view with a pixel on each, so that the caller can
back-project them through the depth image. Real backends send only the marked
``frame.rgb``; the simulated VLM also reads the simulator's instance mask.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np

from clue.llm.base import Usage
from clue.types import Frame

MarkerOn = Literal["object", "wall", "floor", "nothing", "unknown"]


@dataclass(frozen=True)
class SeenObject:
    name: str            # short category noun phrase, e.g. "toolbox", "fire extinguisher"
    description: str     # what it looks like, one short sentence
    u: float             # image column of a point ON the object (pixels of the sent image)
    v: float             # image row of that point
    text: str = ""       # text read on it, verbatim ("" if none or unreadable)
    covered_by: str = ""  # what covers it, if something does ("a green tarp")
    covers: str = ""     # if draped over something: the outline ("a cylindrical shape ...")
    legible: bool = True  # False when too far / covered / partly in view to read details
    why_illegible: str = ""
    # Sizes as data beside the words: how wide the thing is (None: not judged, e.g. only
    # part of it in view) and, for a cover, how wide the outline it is draped over is.
    across_m: float | None = None
    covers_across_m: float | None = None
    # How far it is, judged from the image, for a thing beyond the depth camera's range
    # (no depth to back-project it through): the caller can only take its bearing.
    distance_m: float | None = None


@dataclass(frozen=True)
class Inspection:
    marker_on: MarkerOn
    target: SeenObject | None   # the marked object (None unless marker_on == "object")
    answer: str                 # the answer to the question where the view allows one
    others: list[SeenObject]    # other objects in view, each with its image position
    text: str                   # the whole reply as plain text (logs, fallbacks)
    usage: Usage = field(default_factory=Usage)
    # things on or in the marked object it made out, with no pixel of their own (keys
    # on a car's seat); their u, v are the marked object's
    on_target: list[SeenObject] = field(default_factory=list)
    # what kind of place the view shows, in a few words ("a seminar room"), if it can tell
    room: str = ""
    # things made out in the distance, beyond the depth camera's range (a silo across the
    # fields), each with its estimated ``distance_m``: where to head for, not map points
    far: list[SeenObject] = field(default_factory=list)


class VLM(Protocol):
    name: str

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        """Look at ``frame`` with ``marker`` (u, v pixel) drawn on it, or with no
        marker (the object nearest the image centre is the target)."""
        ...


# ------------------------------------------------------------------ plain-text rendering


def where_words(u: float, width: int) -> str:
    """Left / centre / right of the view, from an image column."""
    x = u / max(width - 1, 1)
    return ("on the left" if x < 1 / 3 else "on the right" if x > 2 / 3
            else "in the centre of the view")


def depth_at(frame: Frame, u: float, v: float) -> float:
    """Depth (m) at pixel (u, v), or the nearest valid return within 2 px; 0 if none."""
    h, w = frame.depth.shape
    c, r = min(max(round(u), 0), w - 1), min(max(round(v), 0), h - 1)
    d = float(frame.depth[r, c])
    if d > 0:
        return d
    win = frame.depth[max(r - 2, 0): r + 3, max(c - 2, 0): c + 3]
    ok = win[win > 0]
    return float(np.median(ok)) if ok.size else 0.0


def pixel_bearing(frame: Frame, u: float, v: float) -> tuple[float, float]:
    """The map-frame horizontal unit direction (x, y) of the ray through pixel (u, v):
    which way a thing seen there lies, with no depth needed."""
    k = frame.intrinsics
    ray = frame.cam_to_world[:3, :3] @ np.array([(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0])
    n = float(np.hypot(ray[0], ray[1]))
    if n < 1e-9:  # straight up or down: no bearing; the camera's own heading instead
        ray = frame.cam_to_world[:3, 2]
        n = max(float(np.hypot(ray[0], ray[1])), 1e-9)
    return float(ray[0]) / n, float(ray[1]) / n


def object_line(frame: Frame, o: SeenObject) -> str:
    """One object as a clause: name, look, where, distance, what it reads or why not."""
    d = o.distance_m if o.distance_m is not None else depth_at(frame, o.u, o.v)
    parts = [f"{o.name} ({o.description.rstrip('.')}) {where_words(o.u, frame.depth.shape[1])}"
             + (f", about {d:.1f} m away" if 0 < d < 20 else f", about {d:.0f} m away"
                if d else "")]
    if o.covers:
        parts.append(f"draped over {o.covers}")
    if o.covered_by:
        parts.append(f"partly covered by {o.covered_by}")
    if o.text:
        parts.append(f'reads "{o.text}"')
    elif not o.legible and o.why_illegible:
        parts.append(f"details not readable ({o.why_illegible})")
    return ", ".join(parts)


_ON_WORDS = {"wall": "the wall", "floor": "the floor", "nothing": "nothing visible",
             "unknown": "something the VLM did not say"}


def render_text(frame: Frame, marker_on: MarkerOn, target: SeenObject | None, answer: str,
                others: list[SeenObject], far: list[SeenObject] | None = None) -> str:
    """The whole reply as plain text: marked object, answer, the others with positions,
    what is made out in the distance."""
    if target is not None:
        lines = [f"Marked object: {object_line(frame, target)}."]
    else:
        lines = [f"Marked: {_ON_WORDS.get(marker_on, marker_on)}, not an object."]
    if answer:
        lines.append(f"Answer: {answer}")
    if others:
        lines.append("Also in view: " + "; ".join(object_line(frame, o) for o in others) + ".")
    if far:
        lines.append("In the distance: " + "; ".join(object_line(frame, o) for o in far) + ".")
    return "\n".join(lines)
