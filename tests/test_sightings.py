"""What lies beyond the depth camera's range: the VLM's looks into the distance after a
look all round, the sightings they leave, a drive towards one, and what the policy is
shown of them."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np

from clue.episode import Episode, EpisodeConfig
from clue.episode.events import MapGrew
from clue.episode.executor import _reaches_far
from clue.llm.base import Usage
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap
from clue.policy.actions import Goto, Query
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import NodeView, Observation
from clue.robot.sim import SimRobot
from clue.types import Pose2D
from clue.vlm.base import Inspection, SeenObject
from clue.vlm.openai_compat import OpenAICompatVLM
from clue.vlm.record import _rebuild_inspection
from clue.vlm.sim import SimVLM
from clue.world.scene import load_scene
from clue.world.sim import SimWorld
from llm_server import FakeChatServer

DATA = Path(__file__).parent / "data"
SILO = (60.0, 10.0)  # the field's silo: 58 m from the start, beyond the 20 m depth range


class _Idle:
    name = "idle"

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        return PolicyStep(hypothesis=hypothesis, action=Query(name="query", concept="x"),
                          usage=Usage(), calls=0, prompt=[], reply="", notes=[])


def _episode(scene: str) -> tuple[Episode, SimWorld]:
    world = SimWorld(load_scene(DATA / scene))
    ep = Episode("find the silo", SimRobot(world), LanguageMap(SimEncoder(world.truth)),
                 _Idle(), SimVLM(world.truth),  # type: ignore[arg-type]
                 EpisodeConfig(look_around_first=False))
    return ep, world


def _look_round(ep: Episode) -> None:
    ex = ep.executor
    out = ex.act(ep.robot.look_around)
    ex.look_far(out.frames)
    ex.update_robot()


def _sightings(ep: Episode) -> list[str]:
    return [n.name for n in ep.state.graph.regions() if n.role == "sighting"]


def test_the_sim_vlm_says_what_it_makes_out_beyond_the_depth_range() -> None:
    world = SimWorld(load_scene(DATA / "field.yaml"))
    vlm = SimVLM(world.truth)
    frame = world.render(Pose2D(2.0, 10.0, 0.0))
    seen = vlm.inspect(frame, None, "What can be seen in the distance?")
    far = {s.name: s for s in seen.far}
    # the silo and the yard's ground, too far for the depth camera; not the bench beside
    assert set(far) == {"silo", "farm yard"}
    assert far["silo"].distance_m == 60.0  # 58 m, said as a person would
    assert not far["silo"].legible and far["silo"].text == ""
    assert "In the distance: silo (grey steel grain silo)" in seen.text
    assert seen.target is not None and seen.target.name == "bench"
    # a marked look is about the marked thing only
    marked = vlm.inspect(frame, (seen.target.u, seen.target.v), "What is this?")
    assert marked.far == []


def test_a_far_look_leaves_one_sighting_per_thing_where_its_bearing_and_distance_put_it(
        ) -> None:
    ep, _ = _episode("field.yaml")
    _look_round(ep)
    calls = ep.executor.rec.result.vlm_calls
    assert 1 <= calls <= 4  # the views all round that reach beyond the depth range
    silo = [n for n in ep.state.graph.regions() if n.label == "silo"]
    assert len(silo) == 1 and silo[0].role == "sighting"
    assert math.dist(silo[0].xy, SILO) < 3.0
    assert silo[0].description == "grey steel grain silo"
    before = sorted(_sightings(ep))
    _look_round(ep)  # seen again from the same spot: the same sightings, none added
    assert sorted(_sightings(ep)) == before


def test_indoors_no_look_into_the_distance_is_asked() -> None:
    ep, _ = _episode("tiny.yaml")
    out = ep.executor.act(ep.robot.look_around)
    assert not any(_reaches_far(f) for f in out.frames)
    ep.executor.look_far(out.frames)
    assert ep.executor.rec.result.vlm_calls == 0 and _sightings(ep) == []


def test_a_goto_to_a_sighting_drives_towards_it_in_one_action_and_stops_short() -> None:
    ep, _ = _episode("field.yaml")
    _look_round(ep)
    ex = ep.executor
    silo = next(n.name for n in ep.state.graph.regions() if n.label == "silo")
    a = Goto(name="goto", region=silo)
    assert ex.check(a) is None  # beyond the map: not rejected as outside it
    out = ex.execute(a)
    assert out.ok, out.summary
    x = float(ex.robot_xy()[0])
    assert 40.0 < x < SILO[0] - 2.0  # most of the way, short of the silo itself
    assert f"drove towards {silo} (silo)" in out.summary
    assert silo not in ep.state.graph  # reached: the map describes it from now on


def test_a_sighting_goes_once_the_map_reaches_it() -> None:
    ep, _ = _episode("field.yaml")
    _look_round(ep)
    yard = next(n.name for n in ep.state.graph.regions() if n.label == "farm yard")
    xy = np.asarray(ep.state.graph[yard].xy)
    ex = ep.executor
    ex.act(lambda: ep.robot.goto(xy - np.array([6.0, 0.0])))  # not via the sighting
    ex.update_robot()
    ep.state.apply(MapGrew(ex._here()))
    assert yard not in ep.state.graph


def _far(name: str, xy: tuple[float, float], label: str, note: str) -> NodeView:
    return NodeView(name=name, kind="region", role="sighting", xy=xy, status="open",
                    label=label, note=note, bearing="east")


def test_the_observation_lists_all_that_was_seen_in_the_distance_by_direction() -> None:
    obs = Observation(step=1, budget=20, robot_xy=(0.0, 0.0), nodes=(
        _far("sighting_1", (120.0, 0.0), "silo", "grey steel grain silo"),
        _far("sighting_2", (43.0, 0.0), "farm yard", "concrete yard"),
        replace(_far("sighting_3", (0.0, 150.0), "river", "dark river water"),
                bearing="north", status="unreachable")))
    text = obs.render()
    head = text.index("## Seen in the distance")
    assert head > text.index("## Regions")
    lines = text[head:].splitlines()
    assert lines[1] == ("- east: sighting_2 farm yard (concrete yard) 45 m; "
                        "sighting_1 silo (grey steel grain silo) 120 m")
    assert lines[2] == "- north: sighting_3 river (dark river water) 150 m, UNREACHABLE"
    assert "sighting_1" not in text[text.index("## Regions"):head]


def test_a_recorded_inspection_replays_what_was_far_on_it_and_the_room() -> None:
    far = SeenObject("silo", "grey steel grain silo", 159.0, 110.0, legible=False,
                     distance_m=60.0)
    keys = SeenObject("keys", "a set of keys", 10.0, 10.0)
    reply = Inspection("nothing", None, "", [], "text", Usage(), on_target=[keys],
                       room="the yard", far=[far])
    back = _rebuild_inspection(json.loads(json.dumps(asdict(reply))))
    assert back.far == [far] and back.on_target == [keys] and back.room == "the yard"


def test_a_real_vlm_s_far_things_are_kept_with_their_distance_only() -> None:
    world = SimWorld(load_scene(DATA / "field.yaml"))
    frame = world.render(Pose2D(2.0, 10.0, 0.0))
    reply = {"marker_on": "nothing", "answer": "A field.",
             "far": [{"name": "silo", "description": "a steel silo", "u": 159, "v": 110,
                      "distance_m": 55},
                     {"name": "hill", "description": "a hill", "u": 10, "v": 100}]}
    with FakeChatServer([json.dumps(reply)]) as server:
        seen = OpenAICompatVLM("m", server.url).inspect(frame, None, "What is far off?")
        prompt = server.requests[0]["messages"][-1]["content"][0]["text"]
    assert [(s.name, s.distance_m) for s in seen.far] == [("silo", 55.0)]
    assert "in the distance" in prompt and '"far"' in prompt
