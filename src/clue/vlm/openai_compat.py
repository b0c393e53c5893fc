"""A VLM behind any OpenAI-compatible server (OpenAI, vLLM, Ollama, llama.cpp).

The frame's RGB, with the set-of-mark marker drawn on it, goes out as a PNG data URL
beside the question and a JSON schema of the :class:`~clue.vlm.base.Inspection` shape
(the client's structured-output path; servers without it get the schema in the prompt
all the same). The reply is validated with pydantic; one that does not parse is asked
again once, with the error, and after that the raw text becomes an inspection with
``marker_on="unknown"`` rather than an exception: a confused VLM costs a step, not the
episode. Keys, retries, format fallbacks and usage are the LLM client's (see
:mod:`clue.llm.openai_compat`).
"""

from __future__ import annotations

import base64
import io
import re
from functools import partial
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)

from clue.llm.base import Usage
from clue.llm.openai_compat import OpenAICompatLLM
from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame
from clue.vlm.base import Inspection, SeenObject, render_text
from clue.vlm.marker import draw_marker

MAX_CHARS = 500  # per string field: a rambling model cannot flood the policy's prompt
MAX_OTHERS = 8

DEFAULT_SYSTEM = (
    "You are the camera of a mobile robot. You look at one image and report, as JSON, "
    "what is really visible in it. A red ring with a white outline and a small crosshair "
    "may mark one point: report what is under that point. Describe only what is visible; "
    "say so when something cannot be seen or read. Quote any text you can read verbatim. "
    "Never guess what is hidden under a cover: describe the cover and the outline.")


def _clip(limit: int) -> BeforeValidator:
    def clip(x: object) -> object:
        if isinstance(x, str):
            return x[:limit]
        return "" if x is None else x

    return BeforeValidator(clip)


Text = Annotated[str, _clip(MAX_CHARS), Field(max_length=MAX_CHARS)]


class _Object(BaseModel):
    # NaN/Infinity parse as JSON here; a NaN pixel would crash the depth lookup.
    model_config = ConfigDict(extra="ignore", title="SeenObject", allow_inf_nan=False)

    name: Annotated[str, _clip(80), Field(min_length=1, max_length=80,
                                          description="short category noun, e.g. 'toolbox'")]
    description: Annotated[Text, Field(description="what it looks like, one short sentence")]
    u: Annotated[float, Field(description="image column (pixels from the left) of a point "
                                          "that lies on the object")]
    v: Annotated[float, Field(description="image row (pixels from the top) of that point")]
    text: Annotated[Text, Field(description="text read on it, verbatim; '' if none or "
                                            "unreadable")] = ""
    covered_by: Annotated[Text, Field(description="what covers it, if anything")] = ""
    covers: Annotated[Text, Field(description="if it is draped over something: that "
                                              "outline's shape and size, not a guess "
                                              "of what it is")] = ""
    legible: Annotated[bool, Field(description="false if it is too far, covered or too "
                                               "little in view to read details")] = True
    why_illegible: Text = ""
    across_m: Annotated[float | None, Field(ge=0, le=1000, description=(
        "about how wide it is, in metres; null if too little of it is in view to judge"))] = None
    covers_across_m: Annotated[float | None, Field(ge=0, le=1000, description=(
        "if it is draped over something: about how wide that outline is, in metres"))] = None
    distance_m: Annotated[float | None, Field(ge=0, le=100000, description=(
        "for a thing in the distance: about how far it is, in metres"))] = None


def _first(limit: int) -> BeforeValidator:
    return BeforeValidator(lambda x: x[:limit] if isinstance(x, list) else x)


class _Reply(BaseModel):
    model_config = ConfigDict(extra="ignore", title="Inspection")

    marker_on: Annotated[Literal["object", "wall", "floor", "nothing", "unknown"], Field(
        description="what the marker is on ('object' when no marker and an object is "
                    "in the centre)")]
    target: Annotated[_Object | None, Field(
        description="the marked object; null unless marker_on is 'object'")] = None
    answer: Annotated[Text, Field(description="the answer to the question where the view "
                                              "allows one, else why not")]
    others: Annotated[list[_Object], _first(MAX_OTHERS), Field(
        max_length=MAX_OTHERS, description="other objects clearly in view")] = []
    far: Annotated[list[_Object], _first(MAX_OTHERS), Field(
        max_length=MAX_OTHERS, description="things made out in the distance (farther "
                                           "than about 15 m), each with distance_m")] = []

    @model_validator(mode="after")
    def _consistent(self) -> _Reply:
        if self.marker_on == "object" and self.target is None:
            raise ValueError("marker_on is 'object' but target is null")
        if self.marker_on != "object" and self.target is not None:
            # Something near the marker but not under it: keep it, as another object.
            self.others = [self.target, *self.others][:MAX_OTHERS]
            self.target = None
        return self


SCHEMA: dict[str, Any] = _Reply.model_json_schema()
# The shape in the prompt too, compactly: not every server enforces the schema.
_OBJECT_SHAPE = ('{"name": "<category>", "description": "<one sentence>", "u": <column>, '
                 '"v": <row>, "text": "<text read, verbatim, or empty>", "covered_by": "", '
                 '"covers": "", "legible": true, "why_illegible": "", "across_m": <metres> '
                 'or null, "covers_across_m": <metres> or null}')
SHAPE = ('{"marker_on": "object" | "wall" | "floor" | "nothing" | "unknown", '
         f'"target": {_OBJECT_SHAPE} or null, "answer": "<answer>", '
         '"others": [<objects shaped like target>], '
         '"far": [<objects shaped like target, with "distance_m": <metres>>]}')


def png_data_url(rgb: np.ndarray) -> str:
    """An ``(H, W, 3)`` uint8 image as a ``data:image/png;base64,...`` URL."""
    from PIL import Image  # a matplotlib dependency; loaded only when a real VLM is used

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8)).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def inspection_prompt(question: str, marker: tuple[float, float] | None,
                      width: int, height: int) -> str:
    """The user text sent beside the image."""
    size = (f"The image is {width} x {height} pixels; u is the column (0 at the left, "
            f"{width - 1} at the right), v the row (0 at the top, {height - 1} at the bottom).")
    if marker is not None:
        mark = (f"A red ring marks the point (u, v) = ({marker[0]:.0f}, {marker[1]:.0f}). "
                "Say whether it lies on an object, a wall, the floor or nothing, and describe "
                "the object it lies on (if any) as the target.")
    else:
        mark = ("There is no marker: the target is the object nearest the centre of the "
                "image. Also list, as far, what you can make out in the distance (farther "
                "than about 15 m: buildings, vehicles, trees, water, fields, tracks), each "
                "with a pixel on it and about how far it is.")
    return (f"{size} {mark} List the other objects clearly in view (at most {MAX_OTHERS}), "
            "each with a pixel (u, v) that lies on it. Strings at most "
            f"{MAX_CHARS} characters. Reply with one JSON object shaped like this and "
            f"nothing else:\n{SHAPE}\n\nQuestion: {question}")


class OpenAICompatVLM:
    """Ask an OpenAI-compatible vision model about a marked point in a frame.

    ``detail`` ("low", "high", "auto") is OpenAI's image-detail hint, sent only when
    set; ``system=None`` sends no system message. Other keywords go to
    :class:`~clue.llm.openai_compat.OpenAICompatLLM` (key variable, retries, timeouts).
    """

    def __init__(self, model: str | None, base_url: str | None = None, *,
                 detail: str | None = None, system: str | None = DEFAULT_SYSTEM,
                 **client_options: Any) -> None:
        self.chat = OpenAICompatLLM(model, base_url, **client_options)
        self.detail = detail
        self.system = system
        self.name = self.chat.name

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        rgb = draw_marker(frame.rgb, marker) if marker is not None else frame.rgb
        h, w = rgb.shape[:2]
        prompt = inspection_prompt(question, marker, w, h)
        image: dict[str, Any] = {"url": png_data_url(rgb)}
        if self.detail is not None:
            image["detail"] = self.detail
        messages: list[dict[str, Any]] = []
        if self.system is not None:
            messages.append({"role": "system", "content": self.system})
        messages.append({"role": "user", "content": [
            {"type": "text", "text": prompt},
            {"type": "image_url", "image_url": image},
        ]})
        usage = Usage()
        raw = ""
        for attempt in range(2):
            reply = self.chat.send(messages, SCHEMA, partial(self._estimate, messages))
            self.name = self.chat.name  # the model may be learnt from the server on first use
            usage = usage + reply.usage
            raw = reply.text
            try:
                parsed = _Reply.model_validate_json(_json_part(raw))
            except ValidationError as e:
                if attempt == 0:
                    messages = [*messages, {"role": "assistant", "content": raw},
                                {"role": "user", "content": _reask(e)}]
                continue
            return self._inspection(frame, parsed, w, h, usage)
        raw = raw.strip()[: 4 * MAX_CHARS]
        return Inspection("unknown", None, raw, [], raw, usage)

    def _inspection(self, frame: Frame, r: _Reply, w: int, h: int, usage: Usage) -> Inspection:
        def seen(o: _Object) -> SeenObject:
            # Pixels off the image are clamped onto it: the model meant something in view.
            return SeenObject(o.name, o.description, min(max(o.u, 0.0), w - 1.0),
                              min(max(o.v, 0.0), h - 1.0), o.text, o.covered_by, o.covers,
                              o.legible, o.why_illegible, o.across_m, o.covers_across_m,
                              o.distance_m)

        target = seen(r.target) if r.target is not None else None
        others = [seen(o) for o in r.others]
        # a far thing without a distance cannot be placed even roughly: left out
        far = [seen(o) for o in r.far if o.distance_m]
        text = render_text(frame, r.marker_on, target, r.answer, others, far)
        return Inspection(r.marker_on, target, r.answer, others, text, usage, far=far)

    def _estimate(self, messages: list[dict[str, Any]]) -> int:
        total = IMAGE_TOKENS_ESTIMATE
        for m in messages:
            content = m["content"]
            if isinstance(content, str):
                total += count_tokens(content)
            else:
                total += sum(count_tokens(p.get("text", "")) for p in content)
        return total


def _json_part(text: str) -> str:
    """The JSON object in a reply that may wrap it in a code fence or prose."""
    fenced = re.search(r"```(?:json)?\s*(\{.*\})\s*```", text, re.DOTALL)
    if fenced:
        return fenced.group(1)
    a, b = text.find("{"), text.rfind("}")
    return text[a: b + 1] if 0 <= a < b else text


def _reask(e: ValidationError) -> str:
    problems = "; ".join(f"{'.'.join(str(p) for p in err['loc']) or 'reply'}: {err['msg']}"
                         for err in e.errors()[:5])
    return (f"That reply did not follow the schema ({problems[:MAX_CHARS]}). Reply again "
            "with only the JSON object.")
