"""The simulated VLM: describes what is really in a rendered frame, nothing more.

No VLM ships its weights in a package reachable here, so inspection in simulation is
answered from the simulator's instance mask, depth and ground truth, with the limits
of a real camera:

* The marked object is the one under the marker: the instance at the marker pixel, or,
  when that pixel is background, the object nearest it within ``marker_radius`` pixels
  (a marker on an object's edge still counts). A marker on the floor, a wall or empty
  space says so plainly and names the nearest object instead. Without a marker the
  target is the object nearest the image centre; among objects about equally central,
  one the question names wins, as a real VLM attends to what it is asked about.
* Details (labels, printed text) are quoted verbatim only when legible: the object is
  within reading range (``detail_range``, further for big lettering on big things) at
  the point looked at, uncovered, and enough of it is in view: a share of its
  silhouette, or, for something too big to fit in the frame (a truck, a shelving unit),
  a good share of the image. Otherwise the reply says why nothing can be read, in the
  same words whether or not the object has details, so it never leaks whether there is
  anything to read.
* An occluder still covering something says so, with the outline's shape and size
  ("covers a cylindrical shape about 0.9 m tall"), never what is underneath.
* The other objects clearly in view are listed, largest first, each with a pixel that
  lies on it (not its centroid, which can fall off a cart or a table); a smaller one
  only when the question names its kind ("where did the remote go?").
* The marked object's size and what it stands on are said when enough of it is in
  view to judge ("about 1.2 m tall and 0.5 m across, standing on the floor").
* It cannot reason: the question only steers its attention, and the answer is a
  description. Each question and reply is kept in ``history``.

Usage is an estimate (``estimated=True``): the question's tokens plus
``image_tokens`` (85, OpenAI's price of a low-detail image) in, the reply's tokens out.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from clue import lexicon
from clue.llm.base import Usage
from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame
from clue.vlm.base import Inspection, MarkerOn, SeenObject, render_text, where_words
from clue.vlm.marker import marker_radius
from clue.world.scene import Box, Cylinder, SceneObject
from clue.world.truth import FLOOR_ID, WALL_ID, GroundTruth

_STOP = {"the", "and", "any", "what", "does", "there", "this", "that", "with", "for", "are",
         "you", "can", "see", "its", "has", "have", "which", "how", "from", "into", "about"}


def _question_words(question: str) -> set[str]:
    """The content words of a question, singular too ("barrels" names a barrel)."""
    words = {t for t in re.findall(r"[a-z]+", question.lower()) if len(t) > 2} - _STOP
    return words | {t[:-1] for t in words if t.endswith("s")}


@dataclass(frozen=True)
class _Seen:
    """One object instance in the frame."""

    name: str
    iid: int
    pixels: int
    u: float  # centroid column
    v: float  # centroid row
    depth: float  # median depth of its pixels, metres
    us: NDArray[np.intp] = field(repr=False, compare=False)  # its pixels
    vs: NDArray[np.intp] = field(repr=False, compare=False)

    def nearest_pixel(self, u: float, v: float) -> tuple[int, int, float]:
        """Its pixel nearest (u, v) and the distance to it."""
        d2 = (self.us - u) ** 2 + (self.vs - v) ** 2
        i = int(np.argmin(d2))
        return int(self.us[i]), int(self.vs[i]), float(math.sqrt(d2[i]))

    @property
    def anchor(self) -> tuple[int, int]:
        """A pixel on the object: the one nearest its pixel centroid."""
        u, v, _ = self.nearest_pixel(self.u, self.v)
        return u, v


def pixel_on(mask: NDArray[np.bool_]) -> tuple[float, float] | None:
    """The pixel (u, v) of ``mask`` nearest the mask's centroid; None if it is empty.

    A point that lies on the thing, unlike the centroid of a non-convex shape."""
    vs, us = np.nonzero(mask)
    if us.size == 0:
        return None
    d2 = (us - us.mean()) ** 2 + (vs - vs.mean()) ** 2
    i = int(np.argmin(d2))
    return float(us[i]), float(vs[i])


class SimVLM:
    """Answers inspection questions from what the rendered frame really shows.

    ``min_fraction`` of the image is the least an object must cover to count as in
    view (at least 12 pixels), ``clear_fraction`` to be listed among the others;
    ``min_visible`` is the share of an object's expected silhouette that must be in
    view for its details to be legible, unless it covers ``big_fraction`` of the image.
    ``marker_radius`` (pixels) is how far off an object a marker may land and still
    mark it: by default the radius of the ring :func:`~clue.vlm.marker.draw_marker` draws.
    """

    name = "sim"

    def __init__(self, truth: GroundTruth, detail_range: float = 2.5, *,
                 min_fraction: float = 0.0005, clear_fraction: float = 0.001,
                 min_visible: float = 0.3, big_fraction: float = 0.08,
                 marker_radius: float | None = None, max_others: int = 6,
                 far_fraction: float = 0.00025, max_far: int = 12,
                 image_tokens: int = IMAGE_TOKENS_ESTIMATE) -> None:
        self.truth = truth
        self.detail_range = detail_range
        self.min_fraction = min_fraction
        self.clear_fraction = clear_fraction
        self.min_visible = min_visible
        self.big_fraction = big_fraction
        self.marker_radius = marker_radius
        self.max_others = max_others
        self.far_fraction = far_fraction
        self.max_far = max_far
        self.image_tokens = image_tokens
        self.history: list[tuple[str, str]] = []

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        if frame.instance is None:
            raise ValueError("the simulated VLM needs a simulator frame with an instance mask")
        inst, depth = frame.instance, frame.depth
        h, w = inst.shape
        min_px = max(12, round(self.min_fraction * h * w))
        every = self._objects_in_view(inst, depth)
        seen = [s for s in every if s.pixels >= min_px]
        marker_on: MarkerOn
        focus: _Seen | None = None
        point: tuple[int, int] | None = None
        if marker is None:
            if seen:
                focus = self._focus(seen, w, h, question)
                point = focus.anchor
            marker_on = "object" if focus is not None else "nothing"
        else:
            # Pixels beyond the depth camera's range (a few of a far object seen through a
            # gap) are no object under the marker: nothing there has a place to describe.
            marker_on, iid, point = self._under_marker(np.where(depth > 0, inst, -1), marker)
            focus = next((s for s in every if s.iid == iid), None)
        clear = max(min_px, round(self.clear_fraction * h * w))
        # Something small the question asks about is reported once it is seen at all:
        # a VLM asked where the remote went mentions the remote on the sofa.
        asked = _question_words(question)
        others = [self._seen_object(s, s.anchor, frame, seen)[0]
                  for s in sorted((s for s in seen if s is not focus and
                                   (s.pixels >= clear or self._asked_about(s, asked))),
                                  key=lambda s: -s.pixels)[: self.max_others]]
        target: SeenObject | None = None
        on_it: list[SeenObject] = []
        if focus is not None and point is not None:
            target, about = self._seen_object(focus, point, frame, seen)
            obj = self.truth.object(focus.name)
            d = _depth_or(depth, point, focus.depth)
            head = ("The marked object is" if marker is not None
                    else f"{_where(focus.u, w, capital=True)} is")
            size, across = self._size(focus, obj, frame, target)
            target = replace(target, across_m=across)
            on_it = self._on_it(obj, target, seen) if target.legible else []
            said = [f"{head} {_a(obj.appearance)}, about {d:.1f} m away.",
                    *([size] if size else []), *about]
            if on_it:
                said.append("On it: " + "; ".join(_a(o.description) for o in on_it) + ".")
            reply = _reply_to(question, obj, target, on_it, others, marked=marker is not None)
            answer = " ".join([*([reply] if reply else []), *said])
        elif marker is None:
            answer = self._nothing_in_view(inst, min_px) if not seen else ""
        else:
            answer = self._off_object(marker_on, marker, seen, depth, w)
        # the ground in range names the place: a yard far off is not where the view is
        room = self._room(np.where(depth > 0, inst, -1), min_px)
        if room and (marker is None or asked & _ROOM_WORDS):
            answer = f"The view shows {room}. " + answer if answer else f"The view shows {room}."
        # Asked about the view as a whole (no marker), it also says what it makes out
        # in the distance, as a person looking round would.
        far = self._far(frame, inst, depth) if marker is None else []
        text = render_text(frame, marker_on, target, answer, others, far)
        self.history.append((question, text))
        usage = Usage(count_tokens(question) + self.image_tokens, count_tokens(text),
                      0.0, estimated=True)
        return Inspection(marker_on, target, answer, others, text, usage,
                          on_target=on_it if target is not None else [], room=room, far=far)

    def _room(self, inst: np.ndarray, min_px: int) -> str:
        """The named part of the plan most of the floor in view belongs to, as a person
        would name the room from what it holds ("the seminar room", "the boat yard")."""
        first = 2 + self.truth.n_objects
        ids = inst[inst >= first]
        if ids.size < min_px:
            return ""
        best = int(np.bincount(ids - first).argmax()) + first
        name = self.truth.instance_names[best].replace("_", " ").strip()
        return f"the {name}" if name else ""

    def _far(self, frame: Frame, inst: np.ndarray, depth: np.ndarray) -> list[SeenObject]:
        """What lies beyond the depth camera's range, big enough in the image to make out
        (``far_fraction`` of it): objects and named stretches of ground with no depth return
        at all (what has some is close enough to be in the map), alike ones said together
        ("apple trees, 5 of them"), the biggest in view first. Too far for any detail to be
        read; the distance is an estimate, no finer than a person's: an object's from where
        it stands, ground's from where the ray through it meets the ground."""
        h, w = inst.shape
        beyond = (depth <= 0) & (inst >= 2)
        if not beyond.any():
            return []
        min_px = max(8, round(self.far_fraction * h * w))
        names, looks = self.truth.instance_names, self.truth.instance_appearance
        near = set(np.unique(inst[(depth > 0) & (inst >= 2)]).tolist())
        ids, counts = np.unique(inst[beyond], return_counts=True)
        cam = frame.cam_to_world[:3, 3]
        groups: dict[tuple[str, str], list[tuple[int, float, float, float]]] = {}
        for iid, n in zip(ids.tolist(), counts.tolist(), strict=True):
            if n < min_px or iid in near or iid >= len(names):
                continue
            spot = pixel_on(beyond & (inst == iid))
            assert spot is not None
            u, v = spot
            if self._is_object(iid):
                obj = self.truth.object(names[iid])
                pos = self.truth.state(obj.name).position
                d = math.hypot(float(pos[0] - cam[0]), float(pos[1] - cam[1]))
                key = (obj.category, obj.appearance)
            else:
                k = frame.intrinsics
                ray = frame.cam_to_world[:3, :3] @ np.array(
                    [(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0])
                if ray[2] >= -1e-6:
                    continue  # at or above the horizon: no ground there to range
                d = float(cam[2] / -ray[2]) * math.hypot(float(ray[0]), float(ray[1]))
                key = (names[iid].replace("_", " ").strip(), looks[iid])
            groups.setdefault(key, []).append((n, d, u, v))
        out = []
        for (name, look), seen in sorted(groups.items(), key=lambda kv: -sum(m[0] for m in
                                                                           kv[1])):
            _, d, u, v = max(seen)
            look = look if len(seen) == 1 else f"{look}, {len(seen)} of them"
            out.append(SeenObject(name, look, u, v, legible=False, distance_m=_far_said(d)))
        return out[: self.max_far]

    # ------------------------------------------------------------------ what is where

    def _objects_in_view(self, inst: np.ndarray, depth: np.ndarray) -> list[_Seen]:
        names = self.truth.instance_names
        objects = (inst >= 2) & (inst < 2 + self.truth.n_objects)  # not floor, walls, areas
        vs_all, us_all = np.nonzero(objects)
        if us_all.size == 0:
            return []
        ids = inst[vs_all, us_all]
        order = np.argsort(ids, kind="stable")
        ids, us_all, vs_all = ids[order], us_all[order], vs_all[order]
        uniq, starts = np.unique(ids, return_index=True)
        ends = [*starts[1:].tolist(), ids.size]
        out = []
        for iid, a, b in zip(uniq.tolist(), starts.tolist(), ends, strict=True):
            if iid >= len(names):
                continue
            us, vs = us_all[a:b], vs_all[a:b]
            d = depth[vs, us]
            d = d[d > 0]
            if d.size == 0:
                continue
            out.append(_Seen(names[iid], iid, b - a, float(us.mean()), float(vs.mean()),
                             float(np.median(d)), us, vs))
        return out

    def _under_marker(self, inst: np.ndarray, marker: tuple[float, float]
                      ) -> tuple[MarkerOn, int, tuple[int, int] | None]:
        """What the marker is on, the object's instance id (-1 if none) and a pixel on it."""
        h, w = inst.shape
        u, v = float(marker[0]), float(marker[1])
        c, r = round(u), round(v)
        if not (0 <= c < w and 0 <= r < h):
            return "nothing", -1, None
        here = int(inst[r, c])
        # What the drawn ring encircles counts as marked (a real VLM sees the ring).
        rad = self.marker_radius if self.marker_radius is not None else marker_radius(h, w)
        k = math.ceil(rad)
        r0, c0 = max(r - k, 0), max(c - k, 0)
        win = inst[r0: r + k + 1, c0: c + k + 1]
        # A small thing lying wholly inside the ring (scissors on a table) is what the ring
        # marks, even when the ring's centre falls on the surface it lies on.
        yy, xx = np.mgrid[r0:r0 + win.shape[0], c0:c0 + win.shape[1]]
        ring = (xx - u) ** 2 + (yy - v) ** 2 <= rad**2
        inside = [int(i) for i in np.unique(win[ring]) if self._is_object(int(i)) and i != here]
        whole = [i for i in inside if (win[ring] == i).sum() >= 0.6 * (inst == i).sum()]
        if whole:
            best = min(whole, key=lambda i: int((inst == i).sum()))
            vs0, us0 = np.nonzero((win == best) & ring)
            j = int(np.argmin((us0 + c0 - u) ** 2 + (vs0 + r0 - v) ** 2))
            return "object", best, (int(us0[j] + c0), int(vs0[j] + r0))
        if self._is_object(here):
            return "object", here, (c, r)
        vs, us = np.nonzero((win >= 2) & (win < 2 + self.truth.n_objects))
        if us.size:
            d2 = (us + c0 - u) ** 2 + (vs + r0 - v) ** 2
            i = int(np.argmin(d2))
            if d2[i] <= rad**2:
                pu, pv = int(us[i] + c0), int(vs[i] + r0)
                return "object", int(inst[pv, pu]), (pu, pv)
        if here == WALL_ID:
            return "wall", -1, None
        if here < 0:
            return "nothing", -1, None
        return "floor", -1, None  # the floor or a floor area (a rug, a lawn)

    def _is_object(self, iid: int) -> bool:
        return 2 <= iid < 2 + self.truth.n_objects

    def _focus(self, seen: list[_Seen], w: int, h: int, question: str) -> _Seen:
        def off_centre(s: _Seen) -> float:
            # The robot yaws to face a target but does not tilt: weigh rows less.
            return math.hypot((s.u - (w - 1) / 2) / w, 0.5 * (s.v - (h - 1) / 2) / h)

        words = _question_words(question)

        def named(s: _Seen) -> int:
            obj = self.truth.object(s.name)
            own = re.findall(r"[a-z]+", f"{obj.category} {obj.appearance}".lower())
            return len(words & set(own))

        # What the camera is pointed at wins; the question only breaks near-ties (two
        # things about equally central), never pulls the focus to the side.
        best = min(off_centre(s) for s in seen)
        close = [s for s in seen if off_centre(s) <= best + 0.04]
        return min(close, key=lambda s: (-named(s), off_centre(s)))

    def _asked_about(self, s: _Seen, words: set[str]) -> bool:
        """Whether the question names the kind of thing ``s`` is (a word of its category)."""
        own = set(re.findall(r"[a-z]+", self.truth.object(s.name).category.lower()))
        return bool(words & (own - _STOP))

    # ------------------------------------------------------------------ wording of a reply

    def _nothing_in_view(self, inst: np.ndarray, min_px: int) -> str:
        surfaces = [self.truth.instance_appearance[i] for i in (FLOOR_ID, WALL_ID)
                    if int(np.count_nonzero(inst == i)) >= min_px]
        if surfaces:
            return f"No objects are in view, only {' and '.join(surfaces)}."
        return "Nothing is in view."

    def _off_object(self, marker_on: MarkerOn, marker: tuple[float, float], seen: list[_Seen],
                    depth: np.ndarray, w: int) -> str:
        """The marker missed every object: say where it is, and what is nearest it."""
        h = depth.shape[0]
        u, v = float(marker[0]), float(marker[1])
        if not (-0.5 <= u < w - 0.5 and -0.5 <= v < h - 0.5):
            head = "The marker is outside the image, not on an object."
        elif marker_on == "nothing":
            head = "The marker is on empty space where nothing can be seen, not on an object."
        else:
            head = f"The marker is on the {marker_on}, not on an object."
        if not seen:
            return head + " No objects are in view."
        near = min(seen, key=lambda s: s.nearest_pixel(u, v)[2])
        pu, pv, _ = near.nearest_pixel(u, v)
        d = _depth_or(depth, (pu, pv), near.depth)
        return (f"{head} The nearest object to it is "
                f"{_a(self.truth.object(near.name).appearance)} {_where(near.u, w)}, "
                f"about {d:.1f} m away.")

    def _seen_object(self, s: _Seen, point: tuple[int, int], frame: Frame,
                     seen: list[_Seen]) -> tuple[SeenObject, list[str]]:
        """``s`` as a reported object at ``point``, and the sentences about it."""
        obj = self.truth.object(s.name)
        out: list[str] = []
        covers = ""
        covers_across: float | None = None
        if obj.covers is not None and self.truth.state(obj.covers).covered_by == obj.name:
            shape, tall, across = _outline(self.truth.object(obj.covers))
            covers = f"{_a(shape)} shape about {_length(tall)} tall and {_length(across)} across"
            covers_across = _as_said(across)
            out.append(f"It covers {covers}; what that is cannot be seen.")
        covered_by = ""
        cover = self.truth.state(obj.name).covered_by
        if cover is not None:
            visible = any(o.name == cover for o in seen)
            covered_by = _a(self.truth.object(cover).category) if visible else "something"
        d = _depth_or(frame.depth, point, s.depth)
        if covered_by:
            why = f"partly covered by {covered_by}"
            out.append(f"It is partly covered by {covered_by}, so no markings or labels "
                       "can be read.")
        elif d > self._readable_within(obj):
            why = "too far away"
            out.append("It is too far away to make out any markings, labels or fine details.")
        elif self._partly_in_view(s, obj, frame):
            why = "only part of it is in view"
            out.append("Only part of it is in view, so no markings or labels can be made out.")
        else:
            why = ""
            out.append(quote_details(obj.details) if obj.details.strip() else
                       "No markings, labels or other fine details are visible on it.")
        text = obj.details.strip() if not why else ""
        seen_obj = SeenObject(name=obj.category, description=obj.appearance,
                              u=float(point[0]), v=float(point[1]), text=text,
                              covered_by=covered_by, covers=covers, legible=not why,
                              why_illegible=why, covers_across_m=covers_across)
        return seen_obj, out

    def _on_it(self, obj: SceneObject, target: SeenObject, seen: list[_Seen]) -> list[SeenObject]:
        """What rests on or in the marked object that the view shows only as part of it
        (too small, or inside it: keys on a car's seat), read from close by: each at the
        marked object's pixel. Nothing under a cover, nothing that is in view itself."""
        names = self.truth.instance_names[2:2 + self.truth.n_objects]
        visible = {s.name for s in seen}
        out = []
        for n in names:
            o = self.truth.object(n)
            st = self.truth.state(n)
            if o.on != obj.name or n in visible or st.held or st.covered_by is not None:
                continue
            out.append(SeenObject(name=o.category, description=o.appearance, u=target.u,
                                  v=target.v, text=o.details.strip()))
        return out

    def _size(self, s: _Seen, obj: SceneObject, frame: Frame, seen: SeenObject
              ) -> tuple[str, float | None]:
        """How big the marked object looks and what it stands on, as a person glancing
        at it would say, when the view shows enough of it to judge: not while it is
        covered (its cover's outline is all there is) or only partly in view. With the
        width, in metres, as the words say it (None: not judged)."""
        if seen.covered_by or self._partly_in_view(s, obj, frame):
            return "", None
        _, tall, across = _outline(obj)
        base = float(self.truth.state(obj.name).position[2])
        if base < 0.05:
            where = "standing on the floor"
        elif obj.on is not None and not self.truth.state(obj.on).held:
            where = f"on {_a(self.truth.object(obj.on).appearance)}"
        else:
            where = f"its base about {_length(base)} above the floor"
        return (f"It is about {_length(tall)} tall and {_length(across)} across, {where}.",
                _as_said(across))

    def _partly_in_view(self, s: _Seen, obj: SceneObject, frame: Frame) -> bool:
        """Too little of its silhouette in view to judge it (details, size), unless it
        is too big to fit the frame and fills a good share of it (a truck, a shelf)."""
        h, w = frame.depth.shape
        return (self._visible_share(s, obj, frame) < self.min_visible
                and s.pixels < self.big_fraction * h * w)

    def _readable_within(self, obj: SceneObject) -> float:
        """``detail_range`` for things up to a metre across; big things carry big
        lettering (a van's side), readable proportionally further, up to 2.5x."""
        _, _, across = _outline(obj)
        return self.detail_range * min(max(across, 1.0), 2.5)

    def _visible_share(self, s: _Seen, obj: SceneObject, frame: Frame) -> float:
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
        expected = k.fx * k.fy * area / max(s.depth, 1e-3) ** 2
        return min(1.0, s.pixels / expected) if expected > 0 else 1.0


def _depth_or(depth: np.ndarray, point: tuple[int, int], default: float) -> float:
    d = float(depth[point[1], point[0]])
    return d if d > 0 else default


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
    shape = "cylindrical" if isinstance(main, Cylinder) else "box"
    xs, ys = [], []
    for p in parts:
        hx, hy = (p.radius, p.radius) if isinstance(p, Cylinder) else (p.size[0] / 2, p.size[1] / 2)
        xs += [p.offset[0] - hx, p.offset[0] + hx]
        ys += [p.offset[1] - hy, p.offset[1] + hy]
    return shape, obj.height, max(max(xs) - min(xs), max(ys) - min(ys))


def _length(m: float) -> str:
    """A length as one would say it: centimetres for small things, else metres."""
    return f"{max(round(m * 100), 1)} cm" if m < 0.3 else f"{m:.1f} m"


def _as_said(m: float) -> float:
    """A length in metres as :func:`_length` says it (a VLM's estimate is no finer)."""
    return max(round(m * 100), 1) / 100 if m < 0.3 else float(f"{m:.1f}")


def _far_said(m: float) -> float:
    """A far distance as a person estimates it: to the nearest 5 m up to 50 m, then the
    nearest 10 m."""
    return float(max(5 * round(m / 5), 5) if m < 50 else 10 * round(m / 10))


def _where(u: float, w: int, capital: bool = False) -> str:
    text = where_words(u, w)
    return text[0].upper() + text[1:] if capital else text


def _a(phrase: str) -> str:
    if re.match(r"(?i)(a|an|the|some)\s", phrase):
        return phrase
    return ("an " if phrase[:1].lower() in "aeiou" else "a ") + phrase


# Words of a question asking where the view is ("what kind of room is this").
_ROOM_WORDS = {"room", "place", "area", "space", "where", "yard", "hall", "building"}
# Words of a question that name no kind of thing to look for ("is it", "what colour").
_NOT_KINDS = _ROOM_WORDS | {
    "what", "which", "where", "there", "this", "that", "does", "have", "any", "thing",
    "object", "kind", "colour", "color", "size", "marked", "here", "view", "see", "seen",
    "look", "looks", "like", "inside", "near", "next", "front", "behind", "under", "top",
    "side", "back"}
_ASKS_TEXT = {"read", "reads", "say", "says", "label", "labels", "written", "text", "sign",
              "sticker", "tag", "print", "printed", "marking", "markings"}


def _is_asked(name: str, asked: set[str]) -> bool:
    """Whether a thing of this name is what the question asks about: a word of its name,
    or a kind its name's head is (a wheelie bin is a container)."""
    words = name.lower().split()
    if asked & (set(words) | {w[:-1] for w in words if w.endswith("s")}):
        return True
    if any(lexicon.same_root(a, w) for a in asked for w in words):
        return True  # a shelving unit is a shelf
    head = lexicon.singular(words[-1]) if words else ""
    return any(lexicon.kind_of(head, lexicon.singular(w)) for w in asked if w != head)


_DETERMINERS = frozenset({"a", "an", "the", "any", "some", "this", "that", "each", "no"})
_PRONOUNS = frozenset({"it", "they", "you", "i", "we", "he", "she", "one"})


def _subject(question: str, asked: set[str]) -> str:
    """The thing a question asks about: the head (last noun) of its first noun phrase
    after a determiner ("does it hold a spade?" asks for a spade, "is a handheld radio
    in the cab?" for a radio), else its first noun not right after a pronoun (after one
    it is a verb: "hold"), else its first noun."""
    words = re.findall(r"[a-z]+", question.lower())

    def noun(w: str) -> bool:
        return w in asked and lexicon.index_of(lexicon.singular(w)) is not None

    for k, w in enumerate(words):
        if w not in _DETERMINERS:
            continue
        phrase = []
        for x in words[k + 1:k + 4]:
            if x not in asked:
                break
            phrase.append(x)
        head = next((x for x in reversed(phrase) if noun(x)), "")
        if head:
            return head
    nouns = [(i, w) for i, w in enumerate(words) if noun(w)]
    return next((w for i, w in nouns if i == 0 or words[i - 1] not in _PRONOUNS),
                nouns[0][1] if nouns else "")


def _reply_to(question: str, obj: SceneObject, target: SeenObject, on_it: list[SeenObject],
              others: list[SeenObject], marked: bool = True) -> str:
    """The reply's first sentence: the question answered from what the view shows. Asked
    about a kind of thing, whether the marked object (``marked``; else the one in the
    middle of a look that way), something on it or something else in view is one, or
    that none in view is (unless a description says one is: a mop in a mop bucket);
    asked only what something reads, that nothing can be read (where nothing can: a
    reading is quoted in the description that follows, once); else nothing (the
    description is all it can say)."""
    words = _question_words(question)
    asked = words - _ASKS_TEXT - _NOT_KINDS
    kinds = [(target.name, "the marked object" if marked else "in the middle of the view"),
             *((o.name, "on it") for o in on_it),
             *((o.name, "in view beside it" if marked else "in view") for o in others)]
    found = [(name, where) for name, where in kinds if _is_asked(name, asked)]
    if found:
        # two bins beside it are "two parts bins", not "a parts bin; a parts bin"
        counts = Counter(found)
        return "As asked: " + "; ".join(
            f"{_a(n)} is {w}" if k == 1
            else f"{lexicon.count_word(k)} {lexicon.plural(n)} are {w}"
            for (n, w), k in list(counts.items())[:3]) + "."
    # The thing asked about: the question's first noun ("is a handheld radio in the
    # cab?" asks for a radio; the cab is where). None in view is said so, not left
    # unsaid: a VLM asked for a radio says it sees none.
    subject = _subject(question, asked)
    described = set(re.findall(r"[a-z]+", " ".join(
        [obj.appearance, *(o.description for o in (target, *on_it, *others))]).lower()))
    if subject and not {subject, lexicon.singular(subject)} & described and not any(
            lexicon.same_root(subject, w) for w in described):
        return f"No {lexicon.singular(subject)} can be seen in this view."
    if words & _ASKS_TEXT:
        if not target.legible:
            return (f"It cannot read anything on it from here "
                    f"({target.why_illegible or 'too little of it is in view'}).")
        if not obj.details.strip():
            return "No text can be read on it."
    return ""
