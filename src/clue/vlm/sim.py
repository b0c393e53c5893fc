"""The simulated VLM: describes what is really in a rendered frame, nothing more.

No VLM ships its weights in a package reachable here, so inspection in simulation is
answered from the simulator's instance mask, depth and ground truth, with the limits
of a real camera:

* It looks at the object nearest the image centre (the robot faces what it
  inspects); among objects near the centre, one the question names wins, as a real
  VLM attends to what it is asked about. Other clearly visible objects get a brief
  mention: appearance, side, distance.
* The focus object's ``details`` (labels, printed text) are quoted verbatim only when
  it is within ``detail_range`` (median depth of its pixels), uncovered, and enough of
  it is in view. Otherwise the answer says why nothing can be read, in the same words
  whether or not the object has details, so that the answer never leaks whether there
  is anything to read.
* An occluder still covering something says so, with the outline's shape and size
  ("covers a cylindrical shape about 0.9 m tall"), never what is underneath.
* It cannot reason: the question only steers its attention, and the answer is a
  description. Each question and answer is kept in ``history``.

Usage is an estimate (``estimated=True``): the question's tokens plus
``image_tokens`` (85, OpenAI's price of a low-detail image) in, the answer's tokens out.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from clue.llm.base import Reply, Usage
from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame
from clue.world.scene import Box, Cylinder, SceneObject
from clue.world.truth import FLOOR_ID, WALL_ID, GroundTruth

_STOP = {"the", "and", "any", "what", "does", "there", "this", "that", "with", "for", "are",
         "you", "can", "see", "its", "has", "have", "which", "how", "from", "into", "about"}


@dataclass(frozen=True)
class _Seen:
    """One object instance in the frame."""

    name: str
    pixels: int
    u: float  # centroid column
    v: float  # centroid row
    depth: float  # median depth of its pixels, metres


class SimVLM:
    """Answers inspection questions from what the rendered frame really shows.

    ``min_fraction`` of the image is the least an object must cover to count as in
    view (at least 12 pixels), ``clear_fraction`` to be mentioned beside the focus;
    ``min_visible`` is the share of the focus object's expected silhouette that must be
    in view for its details to be legible.
    """

    name = "sim"

    def __init__(self, truth: GroundTruth, detail_range: float = 2.5, *,
                 min_fraction: float = 0.0005, clear_fraction: float = 0.005,
                 min_visible: float = 0.3, max_others: int = 4,
                 image_tokens: int = IMAGE_TOKENS_ESTIMATE) -> None:
        self.truth = truth
        self.detail_range = detail_range
        self.min_fraction = min_fraction
        self.clear_fraction = clear_fraction
        self.min_visible = min_visible
        self.max_others = max_others
        self.image_tokens = image_tokens
        self.history: list[tuple[str, str]] = []

    def ask(self, frame: Frame, question: str) -> Reply:
        answer = self.describe(frame, question)
        self.history.append((question, answer))
        usage = Usage(count_tokens(question) + self.image_tokens, count_tokens(answer),
                      0.0, estimated=True)
        return Reply(answer, usage)

    # ------------------------------------------------------------------ description

    def describe(self, frame: Frame, question: str = "") -> str:
        """The answer text for ``frame``; ``question`` only picks the focus."""
        if frame.instance is None:
            raise ValueError("the simulated VLM needs a simulator frame with an instance mask")
        inst, depth = frame.instance, frame.depth
        h, w = inst.shape
        min_px = max(12, round(self.min_fraction * h * w))
        seen = self._objects_in_view(inst, depth, min_px)
        if not seen:
            surfaces = [self.truth.instance_appearance[i] for i in (FLOOR_ID, WALL_ID)
                        if int(np.count_nonzero(inst == i)) >= min_px]
            if surfaces:
                return f"No objects are in view, only {' and '.join(surfaces)}."
            return "Nothing is in view."
        focus = self._focus(seen, w, h, question)
        obj = self.truth.object(focus.name)
        parts = [f"{_where(focus.u, w, capital=True)} is {_a(obj.appearance)}, "
                 f"about {focus.depth:.1f} m away."]
        parts += self._about_focus(focus, obj, frame, seen)
        clear = max(min_px, round(self.clear_fraction * h * w))
        others = sorted((s for s in seen if s is not focus and s.pixels >= clear),
                        key=lambda s: -s.pixels)[: self.max_others]
        if others:
            items = [f"{_a(self.truth.object(s.name).appearance)} {_where(s.u, w)} "
                     f"(about {s.depth:.1f} m away)" for s in others]
            parts.append("Also visible: " + _join(items) + ".")
        return " ".join(parts)

    def _objects_in_view(self, inst: np.ndarray, depth: np.ndarray, min_px: int) -> list[_Seen]:
        names = self.truth.instance_names
        objects = (inst >= 2) & (inst < 2 + self.truth.n_objects)  # not floor, walls, areas
        ids, counts = np.unique(inst[objects], return_counts=True)
        out = []
        for iid, n in zip(ids.tolist(), counts.tolist(), strict=True):
            if n < min_px or iid >= len(names):
                continue
            vs, us = np.nonzero(inst == iid)
            d = depth[vs, us]
            d = d[d > 0]
            if d.size == 0:
                continue
            out.append(_Seen(names[iid], n, float(us.mean()), float(vs.mean()),
                             float(np.median(d))))
        return out

    def _focus(self, seen: list[_Seen], w: int, h: int, question: str) -> _Seen:
        def off_centre(s: _Seen) -> float:
            # The robot yaws to face a target but does not tilt: weigh rows less.
            return math.hypot((s.u - (w - 1) / 2) / w, 0.5 * (s.v - (h - 1) / 2) / h)

        words = {t for t in re.findall(r"[a-z]+", question.lower()) if len(t) > 2} - _STOP
        words |= {t[:-1] for t in words if t.endswith("s")}  # "barrels" names a barrel

        def named(s: _Seen) -> int:
            obj = self.truth.object(s.name)
            own = re.findall(r"[a-z]+", f"{obj.category} {obj.appearance}".lower())
            return len(words & set(own))

        # What the camera is pointed at wins; the question only breaks near-ties (two
        # things about equally central), never pulls the focus to the side.
        best = min(off_centre(s) for s in seen)
        close = [s for s in seen if off_centre(s) <= best + 0.04]
        return min(close, key=lambda s: (-named(s), off_centre(s)))

    def _about_focus(self, focus: _Seen, obj: SceneObject, frame: Frame,
                     seen: list[_Seen]) -> list[str]:
        out = []
        if obj.covers is not None and self.truth.state(obj.covers).covered_by == obj.name:
            hidden = self.truth.object(obj.covers)
            shape, tall, across = _outline(hidden)
            out.append(f"It covers {_a(shape)} shape about {tall:.1f} m tall and "
                       f"{across:.1f} m across; what that is cannot be seen.")
        cover = self.truth.state(obj.name).covered_by
        if cover is not None:
            visible = any(s.name == cover for s in seen)
            what = _a(self.truth.object(cover).category) if visible else "something"
            out.append(f"It is partly covered by {what}, so no markings or labels can be read.")
        elif focus.depth > self._readable_within(obj):
            out.append("It is too far away to make out any markings, labels or fine details.")
        elif self._visible_share(focus, obj, frame) < self.min_visible:
            out.append("Only part of it is in view, so no markings or labels can be made out.")
        elif obj.details.strip():
            out.append(quote_details(obj.details))
        else:
            out.append("No markings, labels or other fine details are visible on it.")
        return out

    def _readable_within(self, obj: SceneObject) -> float:
        """``detail_range`` for things up to a metre across; big things carry big
        lettering (a van's side), readable proportionally further, up to 2.5x."""
        _, _, across = _outline(obj)
        return self.detail_range * min(max(across, 1.0), 2.5)

    def _visible_share(self, focus: _Seen, obj: SceneObject, frame: Frame) -> float:
        """Pixels seen over the pixels its silhouette would cover at this distance."""
        state = self.truth.state(obj.name)
        cam = frame.cam_to_world[:3, 3]
        view = math.atan2(state.position[1] - cam[1], state.position[0] - cam[0])
        rel = state.yaw - view
        k = frame.intrinsics
        area = 0.0
        for p in obj.parts():
            if isinstance(p, Cylinder):
                width = 2 * p.radius
            else:
                width = p.size[0] * abs(math.sin(rel)) + p.size[1] * abs(math.cos(rel))
            area += width * p.height
        expected = k.fx * k.fy * area / max(focus.depth, 1e-3) ** 2
        return min(1.0, focus.pixels / expected) if expected > 0 else 1.0


# ------------------------------------------------------------------ wording


def quote_details(details: str) -> str:
    """Details as a sentence with the text itself in quotes, verbatim.

    ``label reads: CONTENTS: TAP WATER`` becomes ``The label reads: "CONTENTS: TAP WATER".``
    """
    d = details.strip()
    head, sep, body = d.partition(":")
    head, body = head.strip(), body.strip()
    if sep and body and '"' not in d and 0 < len(head.split()) <= 4:
        if re.search(r"\b(reads|says|shows)$", head) and not re.match(r"(?i)(a|an|the)\b", head):
            head = "the " + head
        return f'{head[0].upper()}{head[1:]}: "{body}".'
    if '"' in d:
        return f"Up close: {d.rstrip('.')}."
    return f'Up close it shows: "{d}".'


def _outline(obj: SceneObject) -> tuple[str, float, float]:
    """What a drape over ``obj`` shows: shape word, height and width in metres."""
    parts = obj.parts()

    def volume(p: Box | Cylinder) -> float:
        if isinstance(p, Box):
            return p.size[0] * p.size[1] * p.height
        return math.pi * p.radius**2 * p.height

    main = max(parts, key=volume)
    shape = "cylindrical" if isinstance(main, Cylinder) else "box-shaped"
    xs, ys = [], []
    for p in parts:
        hx, hy = (p.radius, p.radius) if isinstance(p, Cylinder) else (p.size[0] / 2, p.size[1] / 2)
        xs += [p.offset[0] - hx, p.offset[0] + hx]
        ys += [p.offset[1] - hy, p.offset[1] + hy]
    return shape, obj.height, max(max(xs) - min(xs), max(ys) - min(ys))


def _where(u: float, w: int, capital: bool = False) -> str:
    x = u / max(w - 1, 1)
    text = ("on the left" if x < 1 / 3 else "on the right" if x > 2 / 3
            else "in the centre of the view")
    return text[0].upper() + text[1:] if capital else text


def _a(phrase: str) -> str:
    if re.match(r"(?i)(a|an|the|some)\s", phrase):
        return phrase
    return ("an " if phrase[:1].lower() in "aeiou" else "a ") + phrase


def _join(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]
