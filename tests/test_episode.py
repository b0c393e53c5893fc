"""The closed loop (Alg. 1) end to end: runner, rule policy, LLM policy over a real HTTP
server, budget, grounding checks, crash-safe logs, and the ground-truth firewall."""

from __future__ import annotations

import ast
import json
import math
from pathlib import Path

import numpy as np
import pytest

from clue.app.run import run_episode
from clue.bench.tasks import Task, load_task
from clue.episode import Episode, EpisodeConfig
from clue.episode.events import DropSpotWanted, PlaceFailed, RuledOut
from clue.episode.log import read_log
from clue.graph import Evidence, Reason
from clue.llm.base import Message, Usage
from clue.llm.openai_compat import OpenAICompatLLM
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap
from clue.policy.actions import Answer, Goto, Grasp, Place, Query
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.llm_policy import LLMPolicy
from clue.policy.observation import Observation
from clue.policy.rule import RulePolicy
from clue.robot.sim import SimRobot
from clue.vlm.sim import SimVLM
from clue.world.scene import load_scene
from clue.world.sim import SimWorld

DATA = Path(__file__).parent / "data"
SRC = Path(__file__).parent.parent / "src" / "clue"


@pytest.fixture(scope="module")
def tiny_task() -> Task:
    return load_task(DATA / "tiny_task.yaml")


def test_rule_policy_solves_the_occlusion_task_offline(tiny_task, tmp_path: Path) -> None:
    run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task,
                      log_path=tmp_path / "ep.jsonl")
    r = run.result
    assert run.grade is not None and run.grade.success, (run.grade, r.answer_text)
    actions = [s.action for s in r.steps]
    # It had to lift the tarp and put it down before it could read the acid label.
    assert any(a.startswith("grasp(") for a in actions)
    assert any(a.startswith("place(") for a in actions)
    assert r.answered and r.actions <= 20 and r.vlm_calls >= 2
    assert r.llm_calls == 0 and r.llm_tokens == 0  # offline: no model
    assert r.final_hypothesis["goal"].startswith("[offline rule policy]")
    log = read_log(tmp_path / "ep.jsonl")
    assert log[0]["type"] == "start"
    assert sum(e["type"] == "step" for e in log) == r.actions
    assert log[-1]["type"] == "grade" and log[-1]["success"]


class _RuleBrain:
    """Plays the LLM behind the fake server: decides with the rule policy from the
    observation the request was rendered from (its text is in the request), and answers
    in the LLM policy's JSON format."""

    def __init__(self) -> None:
        self.policy = RulePolicy()
        self.obs: Observation | None = None

    def __call__(self, body: dict) -> str:
        user = body["messages"][-1]["content"]
        task = user.split("## Task\n", 1)[1].split("\n", 1)[0]
        assert self.obs is not None and self.obs.render() in user
        step = self.policy.step(self.obs, Hypothesis.empty(), task)
        return json.dumps({"hypothesis": step.hypothesis.model_dump(),
                           "action": step.action.model_dump()})


class _Observed(LLMPolicy):
    """The LLM policy, handing each observation to the brain behind the server too."""

    def __init__(self, llm: OpenAICompatLLM, brain: _RuleBrain) -> None:
        super().__init__(llm)
        self.brain = brain

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        self.brain.obs = observation
        return super().step(observation, hypothesis, task)


def test_episode_through_openai_client_on_loopback(llm_server, tiny_task,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    llm_server.fail_next(status=429, times=1, message="rate limited")
    llm_server.add("Sure! I would start by querying the map.",  # not JSON: re-asked
                   json.dumps({"hypothesis": Hypothesis.empty().model_dump(),
                               "action": {"name": "goto", "region": "near_nowhere"}}))
    brain = _RuleBrain()
    llm_server.responder = brain
    llm = OpenAICompatLLM("test-model", llm_server.url, backoff_s=0.001)
    run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task,
                      policy=_Observed(llm, brain))
    r = run.result
    assert run.grade is not None and run.grade.success, (run.grade, r.answer_text)
    first = r.steps[0]
    assert any("re-ask" in n for n in first.notes), first.notes  # malformed reply re-asked
    assert first.rejected and "near_nowhere" in first.result  # unknown node rejected
    assert not r.steps[1].rejected  # ... and recovered from
    # the 429 was retried, not fatal: one more request than answers, one call per answer
    assert len(llm_server.requests) == len(llm_server.responses) + 1
    assert r.llm_calls == len(llm_server.responses)
    # every call went through the real SDK with structured output and reported usage
    assert llm_server.requests[0]["response_format"]["type"] == "json_schema"
    assert r.llm_tokens > 0 and not r.llm_tokens_estimated


class _Querier:
    name = "querier"

    def reset(self, task: str) -> None:
        pass

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        return PolicyStep(hypothesis=hypothesis, action=Query(name="query", concept="unicorn"),
                          usage=Usage(prompt_tokens=10, completion_tokens=2), calls=1,
                          prompt=[Message("user", observation.render())], reply="{}",
                          notes=[])


def _episode(policy: object, **cfg: object) -> tuple[Episode, SimWorld]:
    world = SimWorld(load_scene(DATA / "tiny.yaml"))
    ep = Episode("find a unicorn", SimRobot(world), LanguageMap(SimEncoder(world.truth)),
                 policy, SimVLM(world.truth), EpisodeConfig(**cfg))  # type: ignore[arg-type]
    return ep, world


def test_budget_exhaustion_ends_the_episode_unanswered() -> None:
    ep, world = _episode(_Querier(), budget=4)
    with world:
        r = ep.run()
    assert r.actions == 4 and not r.answered and r.end_reason == "budget exhausted"
    assert r.llm_calls == 4 and r.llm_tokens == 48
    assert "found nothing" in r.steps[-1].result
    # Nothing in the map like it: the camera has not seen it, so exploring comes first;
    # asked again with nothing new seen, the query says so instead of "try another word".
    assert "probably not seen it yet, so explore a frontier first" in r.steps[0].result
    assert "the camera has seen nothing new since" in r.steps[1].result, r.steps[1].result
    assert "try a broader" not in r.steps[-1].result


def test_a_query_pushed_out_of_the_re_asked_few_is_named_once() -> None:
    """Five queries that found nothing: after a drive the runner asks the latest three
    again and the episode's first (most often the task's own thing, pushed out by the
    broader words tried after it), and says once that the second is no longer asked, so
    that a policy knows to ask it itself."""
    ep, world = _episode(_Querier(), look_around_first=False)
    with world:
        ex, g = ep.executor, ep.state.graph
        g.add_region("start", (1.0, 2.0))
        g.add_region("spot", (2.6, 2.0))
        g.add_region("back", (1.2, 2.0))
        g.set_robot((1.0, 2.0), "start")
        for concept in ("unicorn", "dragon", "griffin", "phoenix", "sphinx"):
            assert not ex.execute(Query(name="query", concept=concept)).ok
        out = ex.execute(Goto(name="goto", region="spot"))
        assert [c for c, _ in out.rechecked] == ["sphinx", "phoenix", "griffin", "unicorn"]
        assert out.not_rechecked == ("dragon",)
        assert ('no longer asked again (only the first and the latest queries are): '
                'query("dragon")') in out.render()
        again = ex.execute(Goto(name="goto", region="back"))
        assert again.ok and again.not_rechecked == ()


def test_queries_are_asked_again_when_the_camera_has_seen_more() -> None:
    """A query that found nothing is asked again by the runner after a drive that let
    the camera see more; one whose find is still unchecked is not."""
    ep, world = _episode(_Querier(), look_around_first=False)
    with world:
        ex, g = ep.executor, ep.state.graph
        g.add_region("start", (1.0, 2.0))
        g.add_region("spot", (2.6, 2.0))
        g.set_robot((1.0, 2.0), "start")
        for concept in ("barrel", "unicorn"):  # the map is empty: nothing yet
            out = ex.execute(Query(name="query", concept=concept))
            assert not out.ok and not out.found
        out = ex.execute(Goto(name="goto", region="spot"))
        assert out.ok
        again = dict(out.rechecked)
        assert set(again) == {"barrel", "unicorn"}, out.rechecked
        assert again["unicorn"] == ()
        barrels = again["barrel"]
        assert barrels and all(g[n].role == "candidate" for n in barrels)
        text = out.render()
        assert "asked the map again with the new view" in text
        assert 'query("unicorn") -> nothing new' in text and barrels[0] in text
        # an explicit repeat hears that the runner asked it with this very view
        repeat = ex.execute(Query(name="query", concept="unicorn"))
        assert "the camera has seen nothing new since" in repeat.summary, repeat.summary
        assert "(the runner asked again after the last drive)" in repeat.summary
        # the barrels are still to be checked: only the query that found nothing is re-asked
        g.add_region("back", (1.2, 2.0))
        out = ex.execute(Goto(name="goto", region="back"))
        assert out.ok and [c for c, _ in out.rechecked] == ["unicorn"], out.rechecked
        # a node another query found, matching "unicorn" only faintly, is no find of it
        g.set(barrels[0], concepts={**g[barrels[0]].concepts, "unicorn": 0.61})
        out = ex.execute(Goto(name="goto", region="spot"))
        assert [c for c, _ in out.rechecked] == ["unicorn"], out.rechecked
        # queries whose finds are still open take no place among the three asked again
        for concept in ("table", "barrel", "tarp"):
            ex.execute(Query(name="query", concept=concept))
        out = ex.execute(Goto(name="goto", region="spot"))
        assert [c for c, _ in out.rechecked] == ["unicorn"], out.rechecked
        # once the policy has ruled them all out, "barrel" is asked again too
        ep.state.apply(RuledOut(tuple(f"{n}: not it" for n in barrels)))
        out = ex.execute(Goto(name="goto", region="spot"))
        assert [c for c, _ in out.rechecked] == ["barrel", "unicorn"], out.rechecked
        assert not set(dict(out.rechecked)["barrel"]) & set(barrels)  # ruled out: not offered
        # an object the VLM named "unicorn" in passing is a find of it too: not asked again
        g.add_object("seen_1", (3.0, 3.0))
        g.set("seen_1", role="seen", status="unverified", label="white unicorn")
        out = ex.execute(Goto(name="goto", region="spot"))
        assert "unicorn" not in dict(out.rechecked), out.rechecked
        # ... and so is one whose label the VLM read says it ("SAFFRON THREADS")
        ex.execute(Query(name="query", concept="saffron"))
        out = ex.execute(Goto(name="goto", region="back"))
        assert "saffron" in dict(out.rechecked), out.rechecked
        g.add_object("jar_9", (3.5, 3.5))
        g.set("jar_9", role="seen", status="unverified", label="glass spice jar")
        g.add_evidence("jar_9", Evidence(4, "vlm", "seen by the VLM beside the inspected "
                                         "object:", "glass spice jar; up close: label "
                                         "reads: SAFFRON THREADS", read_text=True))
        out = ex.execute(Goto(name="goto", region="spot"))
        assert "saffron" not in dict(out.rechecked), out.rechecked


def test_a_wall_hit_from_an_approach_point_does_not_call_the_candidate_false() -> None:
    """Marker on the wall: from the candidate's own viewpoint that makes it a false
    match; from an approach point (a place only to get nearer) the reply says something
    may stand between, so the policy does not drop it for that."""
    from clue.grounding.candidates import APPROACH
    from clue.policy.actions import Inspect

    ep, world = _episode(_Querier(), look_around_first=False)
    with world:
        g, ex = ep.state.graph, ep.executor
        for name, reason in (("seen_vp", Reason("clear line of sight to the focus")),
                             ("approach_vp", Reason(f"{APPROACH} the nearest reachable place",
                                                    "approach"))):
            obj = f"thing_{name}"
            g.add_object(obj, (5.9, 2.0))
            g.set(obj, role="candidate", status="unverified", focus=(5.95, 2.0, 1.5))
            g.add_region(name, (3.0, 2.0))
            g.set(name, role="viewpoint", status="open", reason=reason)
            g.add_edge(obj, name)
            assert ex.execute(Goto(name="goto", region=name)).ok
            # the drive may replan the viewpoint: as planned, it is what the test says
            g.set(name, reason=reason)
            out = ex.execute(Inspect(name="inspect", object=obj, question="What is this?"))
            assert out.marker_on == "wall", out.summary
            blocked = "this does not show" in out.summary
            assert blocked == (name == "approach_vp"), out.summary
            # from an approach point the look is inconclusive: the object stays to look at
            assert (g[obj].status == "unverified") == (name == "approach_vp"), g[obj]


def test_an_inspection_from_elsewhere_that_names_another_kind_says_so() -> None:
    """Looked at from another object's viewpoint, the marker may land on what stands in
    front: when the VLM then names none of the node's map concepts, the reply says the
    look came from elsewhere; from the node's own viewpoint it does not."""
    from clue.policy.actions import Inspect

    ep, world = _episode(_Querier(), look_around_first=False)
    with world:
        g, ex = ep.state.graph, ep.executor
        g.add_object("jar_1", (4.5, 1.0))  # where barrel_1 stands
        g.set("jar_1", role="candidate", status="unverified", focus=(4.3, 1.0, 0.5),
              concepts={"jar": 0.8})
        g.add_region("near_jar_1", (3.4, 2.0))
        g.set("near_jar_1", role="viewpoint", status="open",
              reason=Reason("clear line of sight to the focus"))
        g.add_edge("jar_1", "near_jar_1")
        g.add_region("elsewhere", (3.4, 2.3))
        g.set("elsewhere", role="viewpoint", status="open")
        notes = {}
        for spot in ("near_jar_1", "elsewhere"):
            assert ex.execute(Goto(name="goto", region=spot)).ok
            out = ex.execute(Inspect(name="inspect", object="jar_1", question="What is it?"))
            assert out.marker_on == "object", out.summary
            notes[spot] = "looked from elsewhere" in out.summary
        assert notes == {"near_jar_1": False, "elsewhere": True}, notes


def test_grounding_check_rejects_infeasible_actions() -> None:
    ep, world = _episode(_Querier())
    with world:
        ep.lmap.add_outcome(ep.robot.look_around())
        g = ep.state.graph
        g.add_region("start", (1.0, 2.0))
        g.add_region("in_barrel", (4.5, 1.0))  # inside barrel_1, which the map has seen
        g.add_object("far_thing", (5.6, 3.6))
        g.add_object("table_thing", (2.5, 0.6))
        g.set_robot((1.0, 2.0), "start")
        check = ep.executor.check
        goto = check(Goto(name="goto", region="in_barrel"))
        assert goto is not None and "not reachable" in goto
        assert check(Goto(name="goto", region="start")) is None
        grasp = check(Grasp(name="grasp", object="far_thing"))
        assert grasp is not None and "beyond arm's reach" in grasp
        place = check(Place(name="place", object="table_thing", target="start"))
        assert place is not None and "not holding" in place
        unknown = check(Goto(name="goto", region="nowhere"))
        assert unknown is not None and "no region node named 'nowhere'" in unknown


def test_answer_without_nodes_is_accepted_and_graded_as_failure(tiny_task) -> None:
    class Giver(_Querier):
        def step(self, observation: Observation, hypothesis: Hypothesis,
                 task: str) -> PolicyStep:
            s = super().step(observation, hypothesis, task)
            s.action = Answer(name="answer", text="I could not find it", objects=[])
            return s

    run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task, policy=Giver())
    assert run.result.answered and run.result.actions == 1
    assert run.grade is not None and not run.grade.success


def test_an_answer_records_which_of_its_nodes_are_regions(tiny_task) -> None:
    """A region in an answer (here the person's) is where, not what: the grader is told."""
    class Pointer(_Querier):
        def step(self, observation: Observation, hypothesis: Hypothesis,
                 task: str) -> PolicyStep:
            s = super().step(observation, hypothesis, task)
            s.action = Answer(name="answer", text="it is by the person", objects=["person"])
            return s

    run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task, policy=Pointer())
    assert run.result.answer_nodes == ["person"] and run.result.answer_regions == [True]
    assert run.grade is not None and not run.grade.success
    assert "names only regions" in run.grade.reason


def test_log_survives_a_crash_and_holds_no_secrets(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    secret = "sk-test-0123456789abcdef"
    monkeypatch.setenv("OPENAI_API_KEY", secret)

    class Crasher(_Querier):
        n = 0

        def step(self, observation: Observation, hypothesis: Hypothesis,
                 task: str) -> PolicyStep:
            self.n += 1
            if self.n == 3:
                raise RuntimeError("power cut")
            s = super().step(observation, hypothesis, task)
            s.prompt = [Message("user", f"key is {secret}")]
            return s

    from clue.episode.log import EpisodeLog

    ep, world = _episode(Crasher())
    ep.recorder.log = EpisodeLog(tmp_path / "crash.jsonl")
    with world, pytest.raises(RuntimeError, match="power cut"):
        ep.run()
    text = (tmp_path / "crash.jsonl").read_text()
    records = read_log(tmp_path / "crash.jsonl")
    assert [r["type"] for r in records] == ["start", "step", "step"]
    assert secret not in text and "[REDACTED]" in text


def test_rule_policy_starts_by_querying_the_category() -> None:
    obs = Observation(step=1, budget=20)
    step = RulePolicy().step(obs, Hypothesis.empty(), "bring me the Jansport bag")
    assert step.action == Query(name="query", concept="bag")  # the map knows categories


# Modules on the robot side of the firewall: they get frames and text, never the truth.
_ROBOT_SIDE = ["graph.py", "grounding", "episode", "lexicon.py", "sentences.py", "policy",
               "mapping/language_map.py", "mapping/voxel_map.py", "mapping/occupancy.py",
               "mapping/query.py", "mapping/frontiers.py", "planning", "llm/base.py",
               "llm/openai_compat.py", "llm/scripted.py", "llm/manual.py", "llm/tokens.py",
               "llm/record.py", "vlm/record.py", "robot/base.py", "baselines/nlmaps.py",
               "recordings/tum.py", "recordings/rosbag.py", "recordings/common.py", "ros",
               "robot/rosbridge.py"]
_TRUTH = ("clue.world.sim", "clue.world.truth", "clue.world.scene", "clue.bench.tasks",
          "clue.robot.sim", "clue.app.run")


@pytest.mark.parametrize("part", _ROBOT_SIDE)
def test_robot_side_never_imports_ground_truth(part: str) -> None:
    files = [SRC / part] if part.endswith(".py") else sorted((SRC / part).rglob("*.py"))
    assert files
    for f in files:
        for node in ast.walk(ast.parse(f.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for n in names:
                assert not n.startswith(_TRUTH), f"{f.relative_to(SRC)} imports {n}"


def test_sim_robot_steps_in_to_grasp() -> None:
    with SimWorld(load_scene(DATA / "tiny.yaml")) as world:
        robot = SimRobot(world)
        assert robot.goto(np.array([2.6, 3.0])).success
        out = robot.grasp(np.array([4.5, 3.0]))  # the tarp, 1.5 m from its edge: step in
        assert out.success and out.distance_m > 0
        assert world.truth.held_object() == "tarp_1"
        assert math.dist(robot.pose().xy, (4.5, 3.0)) < 1.6


def test_a_drop_spot_where_a_place_failed_is_not_offered_again() -> None:
    """Every free point round the robot lies on a spot it looks from but the one where
    the place failed, which so scores best: the next spot offered is another, not that
    one under a new name (eleven failed places in a row, each at the same point)."""
    ep, world = _episode(_Querier())
    with world:
        ep.lmap.add_outcome(ep.robot.look_around())
        p = ep.executor.robot_xy()
        here = (float(p[0]), float(p[1]))
        ep.state.apply(DropSpotWanted(here, (here[0] + 1.0, here[1])))
        spot = ep.state.drop_spots[-1]
        s = np.asarray(ep.state.graph[spot].xy)
        k = 0
        for r in (0.8, 1.0, 1.2, 1.4):
            for ang in np.linspace(0, 2 * np.pi, 16, endpoint=False):
                q = p + r * np.array([np.cos(ang), np.sin(ang)])
                d = float(np.linalg.norm(q - s))
                if d < 1e-6:
                    continue
                v = q if d >= 0.9 else q + 0.8 * (q - s) / d  # on q's view, not on s's
                k += 1
                ep.state.graph.add_region(f"near_x_{k}", (float(v[0]), float(v[1])))
                ep.state.graph.set(f"near_x_{k}", role="viewpoint", status="open")
        ep.state.apply(PlaceFailed(spot, here))
        again = np.asarray(ep.state.graph[ep.state.drop_spots[-1]].xy)
        assert float(np.linalg.norm(again - s)) >= 0.4, (again, s)


def test_a_drop_spot_keeps_off_the_spots_the_robot_looks_from() -> None:
    """The free point farthest from a lifted cover is right behind the robot, where it
    stands to look at what the cover hid: a cover put down there blocks that view."""
    ep, world = _episode(_Querier())
    with world:
        ep.lmap.add_outcome(ep.robot.look_around())
        cover_xy = ep.executor.robot_xy() + np.array([1.0, 0.0])
        here = tuple(ep.executor.robot_xy())
        ep.state.apply(DropSpotWanted(here, tuple(cover_xy)))
        first = ep.state.drop_spots[0]
        spot = np.asarray(ep.state.graph[first].xy)
        ep.state.graph.remove_node(first)  # as if the robot had used it
        ep.state.drop_spots.clear()
        ep.state.graph.add_region("near_uncovered_1", (float(spot[0]), float(spot[1])))
        ep.state.graph.set("near_uncovered_1", role="viewpoint", status="open")
        ep.state.apply(DropSpotWanted(here, tuple(cover_xy)))
        again = np.asarray(ep.state.graph[ep.state.drop_spots[0]].xy)
        assert float(np.linalg.norm(again - spot)) >= 0.9


def _holding(ep: Episode, name: str, at: tuple[float, float], stand: tuple[float, float],
             focus_z: float, extent: tuple[float, float, float]) -> None:
    """The robot, having looked round, stands at ``stand`` and grasps the map candidate
    ``name`` at ``at`` (a node of the given size)."""
    ex, g = ep.executor, ep.state.graph
    ep.lmap.add_outcome(ep.robot.look_around())
    assert ep.robot.goto(np.array(stand)).success
    ex.update_robot()
    g.add_object(name, at)
    g.set(name, role="candidate", status="unverified", focus=(*at, focus_z), extent=extent)
    assert ex.execute(Grasp(name="grasp", object=name)).ok


def test_a_big_held_thing_is_put_down_clear_of_the_robot() -> None:
    """Set down 0.7 m off, a tarp 0.8 m across lay where the robot stood ("the spot is
    where the robot stands", four places in a row by one player): the spot chosen
    beside the robot leaves room for what it holds."""
    ep, world = _episode(_Querier())
    with world:
        ex, g = ep.executor, ep.state.graph
        _holding(ep, "tarp_1", (4.5, 3.0), (2.6, 3.0), 0.9, (0.8, 0.8, 1.0))
        here = ex.robot_xy()
        g.add_region("here", (float(here[0]), float(here[1])))
        spot = ex._place_spot("here")
        assert spot is not None
        assert float(np.linalg.norm(spot - here)) >= 0.35 + 0.4 * math.sqrt(2) + 0.1 - 1e-6
        out = ex.execute(Place(name="place", object="tarp_1", target="here"))
        assert out.ok, out.summary


def test_placing_next_to_a_big_thing_counts_from_its_edge() -> None:
    """From a big thing's viewpoint its middle may lie past the reach: "canvas_1 is 2.0 m
    away; go to near_canvas_1 first" was said to a robot standing at near_canvas_1."""
    ep, world = _episode(_Querier())
    with world:
        ex, g = ep.executor, ep.state.graph
        _holding(ep, "mug_1", (2.5, 0.6), (2.5, 1.5), 0.8, (0.1, 0.1, 0.1))
        x, y = (float(v) for v in ex.robot_xy())
        for name, side, ok in (("big", 1.6, True), ("small", 0.2, False)):
            g.add_object(name, (x + 2.4, y))
            g.set(name, role="candidate", status="unverified", extent=(side, side, 0.5))
            why = ex.check(Place(name="place", object="mug_1", target=name))
            assert (why is None) == ok, why


def test_a_drive_with_something_in_hand_offers_a_drop_spot_where_it_ends() -> None:
    """The only drop spot offered lay 8 m back where the tarp was lifted: after a drive
    with something in hand there is one within reach of where the robot now stands."""
    ep, world = _episode(_Querier())
    with world:
        ex, g = ep.executor, ep.state.graph
        _holding(ep, "mug_1", (2.5, 0.6), (2.5, 1.5), 0.8, (0.1, 0.1, 0.1))
        g.add_region("far_end", (5.0, 2.0))
        g.set("far_end", role="viewpoint", status="open")
        assert ex.execute(Goto(name="goto", region="far_end")).ok
        here = ex._here()
        assert any(math.dist(g[d].xy, here) < 2.0 for d in ep.state.drop_spots)
