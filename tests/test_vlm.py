"""VLM backends: the simulated VLM on hand-built frames of the tiny scene, and the
OpenAI-compatible VLM through the loopback server."""

from __future__ import annotations

import base64
import io
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from clue.llm.tokens import IMAGE_TOKENS_ESTIMATE, count_tokens
from clue.types import Frame, Intrinsics
from clue.vlm.openai_compat import OpenAICompatVLM
from clue.vlm.sim import SimVLM, quote_details
from clue.world.scene import Cylinder, Scene, SceneObject, load_scene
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
        return ObjectState(name, o.category, np.array([o.pose.x, o.pose.y, 0.0]),
                           np.deg2rad(o.pose.yaw_deg), False, self.covered_by.get(name))

    def held_object(self) -> str | None:
        return None

    def object_near(self, xy: np.ndarray, radius: float = 1.0) -> str | None:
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


# ------------------------------------------------------------------ the simulated VLM


def test_close_uncovered_object_shows_its_details_verbatim(truth: FakeTruth) -> None:
    frame = View(truth, (3.3, 1.0)).background().paint("barrel_1", 1.2).frame()
    answer = SimVLM(truth).ask(frame, "What does the label say?").text
    assert "blue plastic barrel" in answer and "about 1.2 m away" in answer
    assert 'The label reads: "CONTENTS: TAP WATER".' in answer
    assert "CORROSIVE" not in answer  # the other barrel is not in view


def test_far_object_gives_no_details(truth: FakeTruth) -> None:
    frame = View(truth, (1.0, 1.0)).background().paint("barrel_1", 3.2).frame()
    answer = SimVLM(truth, detail_range=2.5).ask(frame, "What does the label say?").text
    assert "blue plastic barrel" in answer
    assert "too far away to make out any markings" in answer
    assert "TAP WATER" not in answer


def test_far_answer_does_not_leak_whether_details_exist(truth: FakeTruth) -> None:
    labelled = View(truth).background().paint("barrel_1", 3.2).frame()
    plain = View(truth).background().paint("table_1", 3.2).frame()
    vlm = SimVLM(truth)
    tail = "It is too far away to make out any markings, labels or fine details."
    assert vlm.describe(labelled).endswith(tail) and vlm.describe(plain).endswith(tail)


def test_occluder_describes_the_outline_not_what_is_under_it(truth: FakeTruth) -> None:
    frame = View(truth, (3.4, 3.0)).background().paint("tarp_1", 1.1).frame()
    answer = SimVLM(truth).ask(frame, "Is there a barrel under the tarp?").text
    assert "green canvas tarp" in answer
    assert "covers a cylindrical shape about 0.9 m tall and 0.6 m across" in answer
    assert "CORROSIVE" not in answer and "blue" not in answer


def test_uncovered_object_is_readable_once_the_occluder_is_gone(truth: FakeTruth) -> None:
    truth.covered_by.pop("barrel_2")  # the tarp was lifted away
    frame = View(truth, (3.3, 3.0)).background().paint("barrel_2", 1.2).frame()
    assert '"DANGER: CORROSIVE ACID"' in SimVLM(truth).ask(frame, "Read the label").text


def test_a_covered_object_seen_in_part_is_not_readable(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("barrel_2", 1.2).frame()  # still under the tarp
    answer = SimVLM(truth).describe(frame)
    assert "partly covered" in answer and "CORROSIVE" not in answer


def test_object_mostly_out_of_frame_is_not_readable(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("barrel_1", 1.2, u_frac=1.08).frame()
    answer = SimVLM(truth).describe(frame)
    assert "Only part of it is in view" in answer and "TAP WATER" not in answer


def test_close_object_without_details_says_so(truth: FakeTruth) -> None:
    frame = View(truth).background().paint("table_1", 1.5).frame()
    assert "No markings, labels or other fine details" in SimVLM(truth).describe(frame)


def test_focus_is_the_central_object_others_are_mentioned_briefly(truth: FakeTruth) -> None:
    frame = (View(truth).background().paint("table_1", 2.0, u_frac=0.15)
             .paint("mug_1", 1.0, u_frac=0.85).paint("barrel_1", 1.2).frame())
    answer = SimVLM(truth).describe(frame)
    assert answer.startswith("In the centre of the view is a blue plastic barrel")
    assert "TAP WATER" in answer
    assert "Also visible:" in answer and "a wooden table on the left (about 2.0 m away)" in answer
    assert "WORLD'S BEST" not in answer  # only the focus object's details


def test_the_question_steers_attention_among_central_objects(truth: FakeTruth) -> None:
    frame = (View(truth).background().paint("barrel_1", 2.0, u_frac=0.62)
             .paint("table_1", 1.5, u_frac=0.5).frame())
    vlm = SimVLM(truth)
    assert "a wooden table," in vlm.describe(frame, "What is this?")
    assert "blue plastic barrel, about 2.0" in vlm.describe(frame, "Is the barrel labelled?")


def test_nothing_in_view(truth: FakeTruth) -> None:
    vlm = SimVLM(truth)
    walls = View(truth).background().frame()
    assert vlm.describe(walls) == ("No objects are in view, only grey concrete floor and "
                                   "white painted wall.")
    assert vlm.describe(View(truth).frame()) == "Nothing is in view."
    speck = View(truth).background()
    speck.instance[10:12, 10:12] = 2  # 4 pixels of a barrel: below the threshold
    assert vlm.describe(speck.frame()).startswith("No objects are in view")


def test_usage_is_an_estimate_and_questions_are_kept(truth: FakeTruth) -> None:
    vlm = SimVLM(truth)
    frame = View(truth).background().paint("barrel_1", 1.2).frame()
    question = "What is written on it?"
    reply = vlm.ask(frame, question)
    assert reply.usage.estimated
    assert reply.usage.prompt_tokens == count_tokens(question) + IMAGE_TOKENS_ESTIMATE
    assert reply.usage.completion_tokens == count_tokens(reply.text)
    assert vlm.history == [(question, reply.text)]


def test_frames_without_instance_mask_are_refused(truth: FakeTruth) -> None:
    frame = View(truth).frame()
    frame.instance = None
    with pytest.raises(ValueError, match="instance mask"):
        SimVLM(truth).describe(frame)


def test_quote_details() -> None:
    assert quote_details("label reads: CONTENTS: TAP WATER") == \
        'The label reads: "CONTENTS: TAP WATER".'
    assert quote_details("printed text: WORLD'S BEST ROBOTICIST") == \
        "Printed text: \"WORLD'S BEST ROBOTICIST\"."
    assert quote_details('a sign says "KEEP OUT"') == 'Up close: a sign says "KEEP OUT".'
    assert quote_details("scratched paint") == 'Up close it shows: "scratched paint".'


# ------------------------------------------------------------------ the OpenAI-compatible VLM


def test_openai_vlm_sends_the_frame_as_png_and_shares_retries(llm_server: FakeChatServer,
                                                              truth: FakeTruth) -> None:
    llm_server.fail_next(429)
    llm_server.add("A blue barrel.")
    frame = View(truth).background().paint("barrel_1", 1.2).frame()
    frame.rgb[:, :, 0] = 200
    vlm = OpenAICompatVLM("vision-model", llm_server.url, detail="low", backoff_s=0.001)
    reply = vlm.ask(frame, "What is this?")
    assert reply.text == "A blue barrel." and not reply.usage.estimated
    assert len(llm_server.requests) == 2  # the 429 was retried by the shared machinery
    body = llm_server.requests[-1]
    assert body["model"] == "vision-model"
    user = body["messages"][-1]
    assert user["content"][0] == {"type": "text", "text": "What is this?"}
    image = user["content"][1]["image_url"]
    assert image["detail"] == "low"
    prefix = "data:image/png;base64,"
    assert image["url"].startswith(prefix)
    png = Image.open(io.BytesIO(base64.b64decode(image["url"][len(prefix):])))
    assert png.size == (W, H) and np.array_equal(np.asarray(png), frame.rgb)


def test_openai_vlm_estimates_usage_without_server_usage(truth: FakeTruth) -> None:
    with FakeChatServer(["A barrel."], usage=False) as server:
        vlm = OpenAICompatVLM("m", server.url, system=None)
        reply = vlm.ask(View(truth).frame(), "What is this?")
    assert reply.usage.estimated
    assert reply.usage.prompt_tokens == count_tokens("What is this?") + IMAGE_TOKENS_ESTIMATE
    assert [m["role"] for m in server.requests[0]["messages"]] == ["user"]
