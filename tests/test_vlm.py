"""VLM inspection: marker projection and drawing, the simulated VLM on hand-built frames
of the tiny scene and on rendered frames, and the OpenAI-compatible VLM through the
loopback server."""

from __future__ import annotations

import base64
import io
import json
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame, Intrinsics, Pose2D
from clue.vlm.base import SeenObject
from clue.vlm.marker import aim, draw_marker, marker_radius, project
from clue.vlm.openai_compat import OpenAICompatVLM, inspection_prompt
from clue.vlm.sim import SimVLM, quote_details
from clue.world.scene import Cylinder, Scene, SceneObject, load_scene, parse_scene
from clue.world.sim import SimWorld
from clue.world.truth import ObjectState
from llm_server import FakeChatServer

W, H = 160, 120
K = Intrinsics.from_fov(W, H, 90.0)
CAM_Z = 1.0  # camera height, looking along +x (optical z), level


class FakeTruth:
    """Ground truth of ``tests/data/tiny.yaml`` with settable cover states."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.covered_by = {o.covers: o.name for o in scene.objects if o.covers}

    @property
    def instance_names(self) -> list[str]:
        return ["floor", "wall", *(o.name for o in self.scene.objects)]

    @property
    def instance_appearance(self) -> list[str]:
        s = self.scene.surfaces
        return [s.floor, s.wall, *(o.appearance for o in self.scene.objects)]

    @property
    def n_objects(self) -> int:
        return len(self.scene.objects)

    def object(self, name: str) -> SceneObject:
        return self.scene.by_name[name]

    def state(self, name: str) -> ObjectState:
        o = self.scene.by_name[name]
        z = self.scene.by_name[o.on].height if o.on else (o.pose.z or 0.0)  # on its support
        return ObjectState(name, o.category, np.array([o.pose.x, o.pose.y, z]),
                           np.deg2rad(o.pose.yaw_deg), False, self.covered_by.get(name))

    def held_object(self) -> str | None:
        return None

    def object_near(self, xy: np.ndarray, radius: float = 1.0,
                    z: float | None = None) -> str | None:
        return None


@pytest.fixture
def truth() -> FakeTruth:
    return FakeTruth(load_scene(Path(__file__).parent / "data" / "tiny.yaml"))


class View:
    """A frame painted by hand: wall above the horizon, floor below, then objects as
    their projected rectangles (paint far to near)."""

    def __init__(self, truth: FakeTruth, cam_xy: tuple[float, float] = (0.0, 0.0)) -> None:
        self.truth = truth
        self.instance = np.full((H, W), -1, np.int32)
        self.depth = np.zeros((H, W), np.float32)
        self.cam_xy = cam_xy

    def background(self) -> View:
        self.instance[: H // 2], self.depth[: H // 2] = 1, 5.0
        self.instance[H // 2 :], self.depth[H // 2 :] = 0, 3.0
        return self

    def paint(self, name: str, depth: float, u_frac: float = 0.5) -> View:
        """The object's silhouette with its centre at ``u_frac`` of the image width."""
        obj = self.truth.object(name)
        iid = self.truth.instance_names.index(name)
        p = obj.parts()[0]
        width = 2 * p.radius if isinstance(p, Cylinder) else p.size[1]
        half = K.fx * width / 2 / depth
        u0, u1 = u_frac * W - half, u_frac * W + half
        v0, v1 = K.cy + K.fy * (CAM_Z - obj.height) / depth, K.cy + K.fy * CAM_Z / depth
        us = slice(max(0, round(u0)), max(0, min(W, round(u1))))
        vs = slice(max(0, round(v0)), max(0, min(H, round(v1))))
        self.instance[vs, us] = iid
        self.depth[vs, us] = depth
        return self

    def frame(self) -> Frame:
        pose = np.eye(4)
        pose[:3, :3] = [[0, 0, 1], [-1, 0, 0], [0, -1, 0]]  # optical z -> +x, x -> -y
        pose[:3, 3] = [*self.cam_xy, CAM_Z]
        rgb = np.zeros((H, W, 3), np.uint8)
        return Frame(rgb, self.depth, K, pose, instance=self.instance)


# ------------------------------------------------------------------ markers


def test_project_puts_a_known_point_on_the_expected_pixel(truth: FakeTruth) -> None:
    frame = View(truth).frame()  # camera at (0, 0, 1) looking along +x
    assert project(frame, (3.0, 0.0, 1.0)) == pytest.approx((K.cx, K.cy))
    # 2 m ahead, 1 m to the right (-y), 0.5 m below the camera.
    u, v = project(frame, np.array([2.0, -1.0, 0.5])) or (0.0, 0.0)
    assert (u, v) == pytest.approx((K.cx + K.fx * 0.5, K.cy + K.fy * 0.25))
    assert project(frame, (-1.0, 0.0, 1.0)) is None  # behind the camera
    assert project(frame, (0.0, 0.0, 1.0)) is None  # at the camera
    assert project(frame, (1.0, 5.0, 1.0)) is None  # in front, but far outside the image


def test_project_inverts_back_projection(rendered: SimWorld) -> None:
    frame = rendered.render(Pose2D(1.0, 3.0, 0.3), pitch=0.2)
    pts, idx = frame.points_world()
    for i in np.linspace(0, len(idx) - 1, 25).astype(int):
        v, u = divmod(int(idx[i]), frame.intrinsics.width)
        assert project(frame, pts[i]) == pytest.approx((u, v), abs=0.05)


def test_draw_marker_rings_the_point_and_leaves_it_visible() -> None:
    rgb = np.full((240, 320, 3), 60, np.uint8)
    out = draw_marker(rgb, (100.0, 80.0))
    assert np.all(rgb == 60)  # the input is untouched
    r = marker_radius(240, 320)
    assert tuple(out[80, 100 + r]) == (230, 20, 20)  # the red ring
    assert tuple(out[80, 100 + r + 2]) == (255, 255, 255)  # its white outline
    assert tuple(out[80 - 3, 100]) == (230, 20, 20)  # a crosshair arm
    assert tuple(out[80, 100]) == (60, 60, 60)  # the marked pixel keeps its colour
    assert np.all(out[:, 130:] == 60) and np.all(out[100:] == 60)  # nothing far off
    corner = draw_marker(rgb, (0.0, 239.0), label="A")  # clipped at the border
    assert corner.shape == rgb.shape and np.any(corner != 60)


# ------------------------------------------------------------------ the simulated VLM


def test_close_uncovered_object_shows_its_details_verbatim(truth: FakeTruth) -> None:
    frame = View(truth, (3.3, 1.0)).background().paint("barrel_1", 1.2).frame()
    seen = SimVLM(truth).inspect(frame, None, "What does the label say?")
    assert seen.marker_on == "object" and seen.target is not None
    assert seen.target.name == "barrel" and seen.target.description == "blue plastic barrel"
    assert seen.target.text == "label reads: CONTENTS: TAP WATER" and seen.target.legible
    assert "blue plastic barrel" in seen.answer and "about 1.2 m away" in seen.answer
    assert 'The label reads: "CONTENTS: TAP WATER".' in seen.answer
    assert "CONTENTS: TAP WATER" in seen.text
    assert "CORROSIVE" not in seen.text  # the other barrel is not in view
    # in full view: how big it is and what it stands on, as one would say it
    assert "It is about 0.9 m tall and 0.6 m across, standing on the floor." in seen.answer


def test_the_size_and_support_of_the_marked_object_are_said_when_judgeable(
        truth: FakeTruth) -> None:
    mug = SimVLM(truth).inspect(View(truth, (0.5, 0.6)).background().paint("mug_1", 2.0)
                                .frame(), None, "What is it?").answer
    assert "It is about 10 cm tall and 10 cm across, on a wooden table." in mug, mug
    # covered: only the cover's outline is known, so no size of its own
    tarp = SimVLM(truth).inspect(View(truth, (3.4, 3.0)).background().paint("tarp_1", 1.1)
                                 .frame(), None, "").answer
    assert "covers a cylindrical shape" in tarp and "standing on the floor" in tarp
    truth.covered_by["barrel_1"] = "tarp_1"
    hidden = SimVLM(truth).inspect(View(truth, (3.3, 1.0)).background().paint("barrel_1", 1.2)
                                   .frame(), None, "").answer
    assert "tall and" not in hidden, hidden


def test_far_object_gives_no_details(truth: FakeTruth) -> None:
    frame = View(truth, (1.0, 1.0)).background().paint("barrel_1", 3.2).frame()
    seen = SimVLM(truth, detail_range=2.5).inspect(frame, None, "What does the label say?")
    assert "blue plastic barrel" in seen.answer
    assert "too far away to make out any markings" in seen.answer
    assert seen.target is not None and not seen.target.legible and seen.target.text == ""
    assert "TAP WATER" not in seen.text


def test_far_answer_does_not_leak_whether_details_exist(truth: FakeTruth) -> None:
    labelled = View(truth).background().paint("barrel_1", 3.2).frame()
    plain = View(truth).background().paint("table_1", 3.2).frame()
    vlm = SimVLM(truth)
    tail = "It is too far away to make out any markings, labels or fine details."
    a, b = vlm.inspect(labelled, None, ""), vlm.inspect(plain, None, "")
    assert a.answer.endswith(tail) and b.answer.endswith(tail)
    assert a.target is not None and b.target is not None
    assert (a.target.legible, a.target.why_illegible) == (b.target.legible, b.target.why_illegible)


def test_occluder_describes_the_outline_not_what_is_under_it(truth: FakeTruth) -> None:
    frame = View(truth, (3.4, 3.0)).background().paint("tarp_1", 1.1).frame()
    seen = SimVLM(truth).inspect(frame, None, "Is there a barrel under the tarp?")
    assert "green canvas tarp" in seen.answer
    assert "covers a cylindrical shape about 0.9 m tall and 0.6 m across" in seen.answer
    assert seen.target is not None
    assert seen.target.covers == "a cylindrical shape about 0.9 m tall and 0.6 m across"
    assert "CORROSIVE" not in seen.text and "blue" not in seen.text


def test_uncovered_object_is_readable_once_the_occluder_is_gone(truth: FakeTruth) -> None:
    truth.covered_by.pop("barrel_2")  # the tarp was lifted away
    frame = View(truth, (3.3, 3.0)).background().paint("barrel_2", 1.2).frame()
    assert '"DANGER: CORROSIVE ACID"' in SimVLM(truth).inspect(frame, None, "Read it").answer


def test_a_covered_object_seen_in_part_is_not_readable(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("barrel_2", 1.2).frame()  # still under the tarp
    seen = SimVLM(truth).inspect(frame, None, "")
    assert "partly covered by something" in seen.answer and "CORROSIVE" not in seen.text
    assert seen.target is not None and seen.target.covered_by == "something"
    assert not seen.target.legible


def test_object_mostly_out_of_frame_is_not_readable(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("barrel_1", 1.2, u_frac=1.08).frame()
    seen = SimVLM(truth).inspect(frame, None, "")
    assert "Only part of it is in view" in seen.answer and "TAP WATER" not in seen.text


def test_close_object_without_details_says_so(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("table_1", 1.5).frame()
    seen = SimVLM(truth).inspect(frame, None, "")
    assert "No markings, labels or other fine details" in seen.answer
    assert seen.target is not None and seen.target.legible and seen.target.text == ""


def test_focus_is_the_central_object_others_are_listed(truth: FakeTruth) -> None:
    frame = (View(truth).background().paint("table_1", 2.0, u_frac=0.15)
             .paint("tarp_1", 1.5, u_frac=0.85).paint("barrel_1", 1.2).frame())
    seen = SimVLM(truth).inspect(frame, None, "")
    assert seen.answer.startswith("In the centre of the view is a blue plastic barrel")
    assert "TAP WATER" in seen.answer
    assert "tarp" not in seen.answer  # the answer is about the target alone
    assert [o.name for o in seen.others] == ["tarp", "table"]  # largest first
    tarp = seen.others[0]
    assert tarp.covers == "a cylindrical shape about 0.9 m tall and 0.6 m across"
    assert "table (wooden table) on the left, about 2.0 m away" in seen.text
    assert "CORROSIVE" not in seen.text


def test_the_question_steers_attention_among_central_objects(truth: FakeTruth) -> None:
    frame = (View(truth).background().paint("barrel_1", 2.0, u_frac=0.62)
             .paint("table_1", 1.5, u_frac=0.5).frame())
    vlm = SimVLM(truth)
    assert "a wooden table," in vlm.inspect(frame, None, "What is this?").answer
    assert "blue plastic barrel, about 2.0" in vlm.inspect(frame, None,
                                                           "Is the barrel labelled?").answer


def test_the_marker_picks_the_object_not_the_centre(truth: FakeTruth) -> None:
    frame = (View(truth).background().paint("table_1", 2.0, u_frac=0.2)
             .paint("barrel_1", 1.2, u_frac=0.6).frame())
    vlm = SimVLM(truth)
    on_table = vlm.inspect(frame, (0.2 * W, K.cy + 0.5 * K.fy / 2.0), "What is this?")
    assert on_table.target is not None and on_table.target.name == "table"
    assert on_table.answer.startswith("The marked object is a wooden table")
    assert [o.name for o in on_table.others] == ["barrel"]
    # A marker 2 px off the barrel's left edge still marks the barrel.
    iid = truth.instance_names.index("barrel_1")
    cols = np.nonzero((frame.instance == iid).any(axis=0))[0]
    edge = vlm.inspect(frame, (float(cols[0]) - 2, K.cy + 10), "")
    assert edge.target is not None and edge.target.name == "barrel"
    assert frame.instance[round(edge.target.v), round(edge.target.u)] == iid


def test_a_marker_on_pixels_beyond_depth_range_marks_no_object(truth: FakeTruth) -> None:
    """A few pixels of a far barrel seen through a gap, with no depth return: the marker
    on them is on nothing the VLM can place, said plainly, never "on the object, not on
    an object"."""
    view = View(truth).background().paint("table_1", 2.0, u_frac=0.2)
    view.instance[118:120, 158:160] = truth.instance_names.index("barrel_1")
    view.depth[118:120, 158:160] = 0.0
    reply = SimVLM(truth).inspect(view.frame(), (158.5, 118.5), "What is this?")
    assert reply.marker_on != "object" and reply.target is None
    assert "not on an object" in reply.answer and "on the object" not in reply.answer
    assert "object, not an object" not in reply.text


def test_nothing_in_view(truth: FakeTruth) -> None:
    vlm = SimVLM(truth)
    walls = vlm.inspect(View(truth).background().frame(), None, "")
    assert walls.answer == ("No objects are in view, only grey concrete floor and "
                            "white painted wall.")
    assert walls.marker_on == "nothing" and walls.target is None and walls.others == []
    assert vlm.inspect(View(truth).frame(), None, "").answer == "Nothing is in view."
    speck = View(truth).background()
    speck.instance[10:12, 10:12] = 2  # 4 pixels of a barrel: below the threshold
    assert vlm.inspect(speck.frame(), None, "").answer.startswith("No objects are in view")


def test_usage_is_an_estimate_and_questions_are_kept(truth: FakeTruth) -> None:
    vlm = SimVLM(truth)
    frame = View(truth).background().paint("barrel_1", 1.2).frame()
    question = "What is written on it?"
    seen = vlm.inspect(frame, (W / 2, H / 2 + 10), question)
    assert seen.usage.estimated
    assert seen.usage.prompt_tokens == count_tokens(question) + IMAGE_TOKENS_ESTIMATE
    assert seen.usage.completion_tokens == count_tokens(seen.text)
    assert vlm.history == [(question, seen.text)]


def test_frames_without_instance_mask_are_refused(truth: FakeTruth) -> None:
    frame = View(truth).frame()
    frame.instance = None
    with pytest.raises(ValueError, match="instance mask"):
        SimVLM(truth).inspect(frame, None, "")


def test_quote_details() -> None:
    assert quote_details("label reads: CONTENTS: TAP WATER") == \
        'The label reads: "CONTENTS: TAP WATER".'
    assert quote_details("printed text: WORLD'S BEST ROBOTICIST") == \
        "Printed text: \"WORLD'S BEST ROBOTICIST\"."
    assert quote_details('a sign says "KEEP OUT"') == 'Up close: a sign says "KEEP OUT".'
    assert quote_details("scratched paint") == 'Up close it shows: "scratched paint".'


# ------------------------------------------------------------------ the simulated VLM, rendered

ROOM: dict[str, Any] = {
    "name": "markers",
    "bounds": [0, 0, 8, 6],
    "surfaces": {"floor": "grey concrete floor", "wall": "white painted wall"},
    "walls": [{"from": [0, 0], "to": [8, 0]}, {"from": [8, 0], "to": [8, 6]},
              {"from": [8, 6], "to": [0, 6]}, {"from": [0, 6], "to": [0, 0]}],
    "robot_start": {"x": 1.0, "y": 3.0},
    "objects": [
        {"name": "crate_1", "category": "crate", "shape": {"type": "box", "size": [0.4, 0.4, 0.5]},
         "pose": {"x": 3.0, "y": 3.35}, "color": "tan", "appearance": "wooden crate",
         "details": "stencil reads: FRAGILE"},
        {"name": "bin_1", "category": "bin", "shape": {"type": "cylinder", "radius": 0.2,
                                                       "height": 0.5},
         "pose": {"x": 3.0, "y": 2.65}, "color": "green", "appearance": "green plastic bin"},
        # A table: its pixel centroid falls between the legs, under the top.
        {"name": "table_1", "category": "table", "shape": {"type": "composite", "parts": [
            {"type": "box", "size": [0.6, 1.2, 0.05], "offset": [0, 0, 0.7]},
            {"type": "box", "size": [0.05, 0.05, 0.7], "offset": [-0.27, -0.57, 0]},
            {"type": "box", "size": [0.05, 0.05, 0.7], "offset": [0.27, -0.57, 0]},
            {"type": "box", "size": [0.05, 0.05, 0.7], "offset": [-0.27, 0.57, 0]},
            {"type": "box", "size": [0.05, 0.05, 0.7], "offset": [0.27, 0.57, 0]}]},
         "pose": {"x": 4.2, "y": 4.6}, "color": "brown", "appearance": "wooden table"},
        # Far too long to fit in the frame from close by.
        {"name": "shelf_1", "category": "shelving unit",
         "shape": {"type": "box", "size": [6.0, 0.5, 2.0]}, "pose": {"x": 4.0, "y": 0.5},
         "color": "silver", "appearance": "tall metal shelving unit",
         "details": "sign reads: AISLE 7"},
    ],
}


@pytest.fixture(scope="module")
def rendered() -> Iterator[SimWorld]:
    with SimWorld(parse_scene(ROOM)) as world:
        yield world


def test_a_marker_on_each_of_two_side_by_side_objects_names_that_object(
        rendered: SimWorld) -> None:
    frame = rendered.render(Pose2D(1.0, 3.0, 0.0))
    vlm = SimVLM(rendered.truth)
    for name, category in (("crate_1", "crate"), ("bin_1", "bin")):
        pos = rendered.object_position(name)
        uv = project(frame, (pos[0], pos[1], pos[2] + 0.3))
        assert uv is not None
        seen = vlm.inspect(frame, uv, "What is this?")
        assert seen.marker_on == "object" and seen.target is not None
        assert seen.target.name == category, seen.text
        assert category not in [o.name for o in seen.others]
    crate = vlm.inspect(frame, project(frame, (3.0, 3.35, 0.3)), "")
    assert crate.target is not None and crate.target.text == "stencil reads: FRAGILE"
    assert "bin" in [o.name for o in crate.others]


def test_a_marker_on_the_wall_or_floor_says_so(rendered: SimWorld) -> None:
    frame = rendered.render(Pose2D(1.0, 3.0, 0.0))
    vlm = SimVLM(rendered.truth)
    wall = vlm.inspect(frame, project(frame, (7.9, 3.0, 1.6)), "What is this?")
    assert wall.marker_on == "wall" and wall.target is None
    assert wall.answer.startswith("The marker is on the wall, not on an object.")
    floor = vlm.inspect(frame, project(frame, (2.5, 3.0, 0.0)), "What is this?")
    assert floor.marker_on == "floor" and floor.target is None
    assert floor.answer.startswith("The marker is on the floor, not on an object.")
    assert "The nearest object to it is" in floor.answer
    assert "Marked: the floor, not an object." in floor.text


def test_others_carry_pixels_that_lie_on_their_objects(rendered: SimWorld) -> None:
    frame = rendered.render(Pose2D(1.0, 3.0, 0.25))
    assert frame.instance is not None
    truth = rendered.truth
    seen = SimVLM(truth, max_others=8).inspect(frame, project(frame, (2.5, 3.0, 0.0)), "")
    assert {"crate", "bin", "table"} <= {o.name for o in seen.others}
    for o in seen.others:
        iid = int(frame.instance[round(o.v), round(o.u)])
        assert truth.object(truth.instance_names[iid]).category == o.name


def test_details_of_a_big_object_read_where_it_is_close(rendered: SimWorld) -> None:
    vlm = SimVLM(rendered.truth)
    frame = rendered.render(Pose2D(4.0, 1.8, -math.pi / 2))  # 1 m from the shelf's face
    share = np.count_nonzero(frame.instance == rendered.truth.instance_names.index("shelf_1"))
    assert share / frame.instance.size > 0.3  # the shelf fills the view, yet its silhouette
    seen = vlm.inspect(frame, (159.5, 140.0), "What does the sign say?")  # does not fit
    assert seen.target is not None and seen.target.name == "shelving unit"
    assert seen.target.legible and seen.target.text == "sign reads: AISLE 7"
    assert '"AISLE 7"' in seen.answer and "Only part" not in seen.answer


# ------------------------------------------------------------------ the OpenAI-compatible VLM

GOOD = {
    "marker_on": "object",
    "target": {"name": "barrel", "description": "a blue plastic barrel", "u": 80, "v": 70,
               "text": "CONTENTS: TAP WATER"},
    "answer": "It holds tap water.",
    "others": [{"name": "table", "description": "a wooden table", "u": 20, "v": 90,
                "legible": False, "why_illegible": "too far away"}],
}


def _image(body: dict[str, Any]) -> np.ndarray:
    url = body["messages"][-1]["content"][1]["image_url"]["url"]
    prefix = "data:image/png;base64,"
    assert url.startswith(prefix)
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(url[len(prefix):]))))


def test_openai_vlm_sends_the_marked_image_and_a_schema(llm_server: FakeChatServer,
                                                        truth: FakeTruth) -> None:
    llm_server.fail_next(429)
    llm_server.add(json.dumps(GOOD))
    frame = View(truth).background().paint("barrel_1", 1.2).frame()
    frame.rgb[:, :, 0] = 200
    vlm = OpenAICompatVLM("vision-model", llm_server.url, detail="low", backoff_s=0.001)
    seen = vlm.inspect(frame, (80.0, 70.0), "What is in the barrel?")
    assert len(llm_server.requests) == 2  # the 429 was retried by the shared machinery
    body = llm_server.requests[-1]
    assert body["model"] == "vision-model"
    assert body["response_format"]["type"] == "json_schema"
    schema = body["response_format"]["json_schema"]["schema"]
    assert {"marker_on", "target", "answer", "others"} <= set(schema["properties"])
    prompt = body["messages"][-1]["content"][0]["text"]
    assert f"{W} x {H} pixels" in prompt and "(80, 70)" in prompt
    assert prompt.endswith("Question: What is in the barrel?")
    assert body["messages"][-1]["content"][1]["image_url"]["detail"] == "low"
    png = _image(body)
    assert png.shape == frame.rgb.shape
    assert tuple(png[70, 80 + marker_radius(H, W)]) == (230, 20, 20)  # the marker is drawn
    assert np.array_equal(png[:, :50], frame.rgb[:, :50])  # and nothing else changed
    assert seen.marker_on == "object" and not seen.usage.estimated
    assert seen.target == SeenObject("barrel", "a blue plastic barrel", 80.0, 70.0,
                                     text="CONTENTS: TAP WATER")
    assert seen.answer == "It holds tap water."
    assert seen.others[0].name == "table" and not seen.others[0].legible
    assert 'reads "CONTENTS: TAP WATER"' in seen.text and "table (a wooden table)" in seen.text


def test_openai_vlm_reasks_a_reply_that_does_not_parse(llm_server: FakeChatServer,
                                                       truth: FakeTruth) -> None:
    bad = {**GOOD, "target": None}  # "object" but no target: inconsistent
    llm_server.add(json.dumps(bad), "```json\n" + json.dumps(GOOD) + "\n```")
    vlm = OpenAICompatVLM("m", llm_server.url)
    seen = vlm.inspect(View(truth).background().frame(), (80.0, 70.0), "What is this?")
    assert seen.target is not None and seen.target.name == "barrel"
    assert len(llm_server.requests) == 2
    again = llm_server.requests[1]["messages"]
    assert again[-2] == {"role": "assistant", "content": json.dumps(bad)}
    assert "did not follow the schema" in again[-1]["content"]
    assert "target is null" in again[-1]["content"]
    assert seen.usage.prompt_tokens == sum(r["usage"]["prompt_tokens"]
                                           for r in llm_server.responses)


def test_openai_vlm_falls_back_to_the_raw_text(llm_server: FakeChatServer,
                                               truth: FakeTruth) -> None:
    llm_server.add("I see a barrel.", "Still a barrel, honestly.")
    vlm = OpenAICompatVLM("m", llm_server.url)
    seen = vlm.inspect(View(truth).background().frame(), (80.0, 70.0), "What is this?")
    assert len(llm_server.requests) == 2
    assert seen.marker_on == "unknown" and seen.target is None and seen.others == []
    assert seen.answer == seen.text == "Still a barrel, honestly."


def test_openai_vlm_clips_long_fields_and_pixels(llm_server: FakeChatServer,
                                                 truth: FakeTruth) -> None:
    many = [{"name": "box", "description": "x" * 2000, "u": 500, "v": -3}] * 20
    llm_server.add(json.dumps({"marker_on": "floor", "answer": "y" * 2000, "others": many}))
    seen = OpenAICompatVLM("m", llm_server.url).inspect(View(truth).frame(), (1.0, 1.0), "?")
    assert seen.marker_on == "floor" and len(seen.answer) == 500
    assert len(seen.others) == 8 and len(seen.others[0].description) == 500
    assert (seen.others[0].u, seen.others[0].v) == (W - 1, 0.0)


def test_openai_vlm_without_marker_sends_the_frame_and_estimates_usage(
        truth: FakeTruth) -> None:
    frame = View(truth).frame()
    frame.rgb[10:20, 10:20] = 99
    with FakeChatServer([json.dumps({"marker_on": "nothing", "answer": "Dark."})],
                        usage=False) as server:
        vlm = OpenAICompatVLM("m", server.url, system=None)
        seen = vlm.inspect(frame, None, "What is this?")
    body = server.requests[0]
    assert np.array_equal(_image(body), frame.rgb)
    assert seen.usage.estimated and seen.answer == "Dark."
    prompt = inspection_prompt("What is this?", None, W, H)
    assert seen.usage.prompt_tokens == count_tokens(prompt) + IMAGE_TOKENS_ESTIMATE
    assert [m["role"] for m in body["messages"]] == ["user"]


SOFA: dict[str, Any] = {
    "name": "sofa",
    "bounds": [0, 0, 6, 4],
    "surfaces": {"floor": "grey concrete floor", "wall": "white painted wall"},
    "walls": [{"from": [0, 0], "to": [6, 0]}, {"from": [6, 0], "to": [6, 4]},
              {"from": [6, 4], "to": [0, 4]}, {"from": [0, 4], "to": [0, 0]}],
    "robot_start": {"x": 1.0, "y": 2.0},
    "objects": [
        {"name": "sofa_1", "category": "sofa", "shape": {"type": "box", "size": [0.9, 2.0, 0.45]},
         "pose": {"x": 3.2, "y": 2.0}, "color": "darkgrey", "appearance": "grey fabric sofa",
         "supports": True},
        {"name": "remote_1", "category": "remote control",
         "shape": {"type": "box", "size": [0.05, 0.18, 0.02]}, "pose": {"x": 3.0, "y": 2.0},
         "on": "sofa_1", "color": "black", "appearance": "black remote control"},
    ],
}


@pytest.fixture(scope="module")
def sofa() -> Iterator[SimWorld]:
    with SimWorld(parse_scene(SOFA)) as world:
        yield world


def _instance_at(frame: Frame, uv: tuple[float, float] | None, world: SimWorld) -> str:
    assert uv is not None and frame.instance is not None
    return world.truth.instance_names[int(frame.instance[round(uv[1]), round(uv[0])])]


def test_aim_moves_a_marker_a_few_centimetres_off_a_small_thing_onto_it(sofa: SimWorld) -> None:
    """A map point 4 cm above a remote lying on a sofa projects onto the sofa behind it;
    aimed through the depth image, the marker lands on the remote. A point on a surface
    keeps its own pixel."""
    frame = sofa.render(Pose2D(1.4, 2.0, 0.0), pitch=0.35)
    above = (3.0, 2.0, 0.51)
    assert _instance_at(frame, project(frame, above), sofa) == "sofa_1"
    assert _instance_at(frame, aim(frame, above), sofa) == "remote_1"
    on_sofa = (3.4, 2.6, 0.45)
    assert aim(frame, on_sofa) == project(frame, on_sofa)
    assert aim(frame, (3.0, 2.0, 3.5)) == project(frame, (3.0, 2.0, 3.5))  # nothing near it


def test_a_small_thing_the_question_names_is_reported_beside_the_marked_one(
        sofa: SimWorld) -> None:
    """The remote is too small to be listed among the things in view, until the question
    asks about remotes: then the VLM mentions it, with a pixel on it."""
    frame = sofa.render(Pose2D(1.4, 2.0, 0.0), pitch=0.35)  # 70 px of remote: seen, small
    vlm = SimVLM(sofa.truth)
    marker = project(frame, (3.4, 2.6, 0.45))
    plain = vlm.inspect(frame, marker, "What is this?")
    assert plain.target is not None and plain.target.name == "sofa"
    assert "remote control" not in [o.name for o in plain.others]
    asked = vlm.inspect(frame, marker, "Where did the remote go?")
    remote = next(o for o in asked.others if o.name == "remote control")
    assert _instance_at(frame, (remote.u, remote.v), sofa) == "remote_1"


def test_what_a_lifted_cover_hid_is_the_small_thing_reported_at_its_spot(sofa: SimWorld) -> None:
    """The node of what a blanket hid sits where the blanket's voxels were, 9 cm off the
    remote; the marker catches the sofa. The cover's outline said something small lay
    there, and the VLM reports a remote at that spot: the node is the remote, and the
    sofa is seen beside it. Something big under the cover keeps the marked reading."""
    from clue.episode.events import Inspected
    from clue.episode.state import EpisodeState
    from clue.graph import Evidence, Reason
    from clue.mapping.encoders.sim import SimEncoder
    from clue.mapping.language_map import LanguageMap

    lifted = Reason("uncovered when blanket_1 was lifted", "uncovered", "blanket_1")

    frame = sofa.render(Pose2D(1.4, 2.0, 0.0), pitch=0.35)
    vlm = SimVLM(sofa.truth)
    for outline, across, becomes in (
            ("a box shape about 2 cm tall and 18 cm across", 0.18, "remote control"),
            ("a box shape about 0.9 m tall and 2.0 m across", 2.0, "sofa")):
        b = EpisodeState(LanguageMap(SimEncoder(sofa.truth)))
        graph = b.graph
        graph.add_object("uncovered_1", (3.09, 2.02))
        graph.set("uncovered_1", role="seen", status="unverified", label="what blanket_1 covered",
                  focus=(3.09, 2.02, 0.5), reason=lifted, under_across_m=across)
        graph.add_evidence("uncovered_1", Evidence(2, "robot", "was under blanket_1",
                                                   scene_text=outline))
        marker = project(frame, (3.09, 2.3, 0.45))  # on the seat, beside the remote
        reply = vlm.inspect(frame, marker, "What was under the blanket? Where is the remote?")
        assert reply.target is not None and reply.target.name == "sofa"
        seen = b.apply(Inspected("uncovered_1", frame, reply, 3)).seen
        assert graph["uncovered_1"].label == becomes
        if becomes == "remote control":
            assert [s.name for s in seen] == ["sofa"]
            x, y = graph["uncovered_1"].xy  # moved onto the remote, where the VLM saw it
            assert math.hypot(x - 3.0, y - 2.0) < 0.06, (x, y)
            assert "where it lay, beside the marked sofa" in graph["uncovered_1"].evidence[-1].text
    # A marker on the remote itself: the VLM says the marked thing is small, so it is what
    # the blanket hid, however near the sofa's pixel lies to the spot.
    b = EpisodeState(LanguageMap(SimEncoder(sofa.truth)))
    graph = b.graph
    graph.add_object("uncovered_1", (3.0, 2.0))
    graph.set("uncovered_1", role="seen", status="unverified", label="what blanket_1 covered",
              focus=(3.0, 2.0, 0.5), reason=lifted, under_across_m=0.18)
    graph.add_evidence("uncovered_1", Evidence(
        2, "robot", "was under blanket_1",
        scene_text="a box shape about 2 cm tall and 18 cm across"))
    on_it = vlm.inspect(frame, project(frame, (3.0, 2.0, 0.46)), "Where is the remote?")
    assert on_it.target is not None and on_it.target.name == "remote control", on_it.text
    b.apply(Inspected("uncovered_1", frame, on_it, 3))
    assert graph["uncovered_1"].label == "remote control"
