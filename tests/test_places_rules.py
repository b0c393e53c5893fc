"""The rules of the places issue that a policy meets: looking towards a region, things
read on a marked object becoming nodes, the simulated VLM answering what was asked, a
look's words matched to a query, headings from the task, frontiers chosen by what their
place shows, the frontier list with none left out, and ``clue bench places``."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from typer.testing import CliRunner

from clue.app.cli import app
from clue.episode import Episode, EpisodeConfig
from clue.episode.events import Inspected, MapGrew
from clue.episode.executor import _mentions
from clue.graph import Reason
from clue.llm.base import Usage
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap
from clue.policy.actions import Goto, Inspect, Query
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import NodeView, Observation
from clue.policy.search import choose_frontier
from clue.policy.task_reading import read_instructions, read_task
from clue.robot.sim import SimRobot
from clue.vlm.base import Inspection, SeenObject
from clue.vlm.sim import SimVLM, _reply_to
from clue.world.scene import load_scene
from clue.world.sim import SimWorld

DATA = Path(__file__).parent / "data"


class _Idle:
    name = "idle"

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        return PolicyStep(hypothesis=hypothesis, action=Query(name="query", concept="x"),
                          usage=Usage(), calls=0, prompt=[], reply="", notes=[])


def _episode() -> tuple[Episode, SimWorld]:
    world = SimWorld(load_scene(DATA / "tiny.yaml"))
    ep = Episode("find the acid", SimRobot(world), LanguageMap(SimEncoder(world.truth)),
                 _Idle(), SimVLM(world.truth),  # type: ignore[arg-type]
                 EpisodeConfig(look_around_first=False))
    return ep, world


def _paint_store(tmp_path: Path) -> tuple[Episode, SimWorld]:
    """The tiny scene with its one area a paint store of grey concrete floor (what the
    simulated VLM names a view of it by)."""
    text = (DATA / "tiny.yaml").read_text()
    area = "  - {name: room, rect: [0, 0, 6, 4]}"
    assert area in text
    path = tmp_path / "store.yaml"
    path.write_text(text.replace(area, "  - {name: paint_store, rect: [0, 0, 6, 4], "
                                       "appearance: grey concrete floor, color: silver}"))
    world = SimWorld(load_scene(path))
    ep = Episode("find the acid", SimRobot(world), LanguageMap(SimEncoder(world.truth)),
                 _Idle(), SimVLM(world.truth),  # type: ignore[arg-type]
                 EpisodeConfig(look_around_first=False))
    return ep, world


def _candidate(ep: Episode, obj: str, xy: tuple[float, float], focus_z: float,
               spot: tuple[float, float]) -> None:
    """A map candidate ``obj`` at ``xy`` with a viewpoint at ``spot``, the robot there."""
    g = ep.state.graph
    g.add_region("start", (1.0, 2.0))
    g.set_robot((1.0, 2.0), "start")
    g.add_object(obj, xy)
    g.set(obj, role="candidate", status="unverified", focus=(xy[0], xy[1], focus_z))
    vp = f"near_{obj}"
    g.add_region(vp, spot)
    g.set(vp, role="viewpoint", status="open", reason=Reason("clear line of sight to the focus"))
    g.add_edge(obj, vp)
    assert ep.executor.execute(Goto(name="goto", region=vp)).ok


def test_inspecting_a_region_looks_that_way_and_names_what_is_seen() -> None:
    """``inspect`` of a frontier, door or place turns the robot that way and has the VLM
    describe the view; what it reports becomes object nodes, as in any look."""
    ep, world = _episode()
    with world:
        g, ex = ep.state.graph, ep.executor
        g.add_region("start", (1.0, 2.0))
        g.set_robot((1.0, 2.0), "start")
        g.add_region("far_end", (5.6, 2.0))
        g.set("far_end", role="frontier", status="open")
        assert not g.objects()
        out = ex.execute(Inspect(name="inspect", object="far_end", question="What is there?"))
        assert out.ok and "looked towards far_end" in out.summary, out.summary
        assert out.seen and all(s.new for s in out.seen)
        named = {g[s.node].label for s in out.seen}
        assert named & {"barrel", "tarp"}, named
        assert any("looked that way" in e.text for e in g["far_end"].evidence)


def test_a_thing_read_on_the_marked_object_becomes_a_node() -> None:
    """An object the VLM names on the marked one (keys on a seat) is a node at that
    place, with what was read on it, that can be answered or grasped."""
    ep, world = _episode()
    with world:
        g = ep.state.graph
        _candidate(ep, "table_1", (2.5, 0.6), 0.72, (2.5, 1.9))
        frame = ep.robot.capture()
        keys = SeenObject("keys", "a small bunch of brass keys", 160, 120, text="TAG: SHED")
        table = SeenObject("table", "a wooden table", 160, 120)
        reply = Inspection("object", table, "", [], "a wooden table", on_target=[keys])
        ep.state.apply(Inspected("table_1", frame, reply, 1))
        new = [n for n in g.objects() if n.label == "keys"]
        assert len(new) == 1 and math.dist(new[0].xy, (2.5, 0.6)) < 0.3, new
        assert any("SHED" in e.scene_text for e in new[0].evidence)
        # seen again: the same node, not a second one
        ep.state.apply(Inspected("table_1", frame, reply, 2))
        assert len([n for n in g.objects() if n.label == "keys"]) == 1


def test_the_sim_vlm_answers_the_question_asked() -> None:
    """Asked what a label reads, the reply opens with the reading; asked about a kind
    it cannot see, it says it cannot tell rather than describing something else."""
    ep, world = _episode()
    with world:
        _candidate(ep, "barrel_1", (4.5, 1.0), 0.6, (3.4, 1.6))
        ex = ep.executor
        read = ex.execute(Inspect(name="inspect", object="barrel_1",
                                  question="What does its label read?"))
        assert read.marker_on == "object", read.summary
        # the reading is quoted once, in the description, not twice
        assert read.answer.count("TAP WATER") == 1, read.answer
        kind = ex.execute(Inspect(name="inspect", object="barrel_1",
                                  question="Is a handheld radio standing on it?"))
        assert kind.answer.startswith("No radio can be seen in this view."), kind.answer
        same = ex.execute(Inspect(name="inspect", object="barrel_1",
                                  question="Which barrel is this?"))
        assert same.answer.startswith("As asked: a barrel is the marked object"), same.answer


def test_the_sim_vlm_counts_alike_things_it_was_asked_about() -> None:
    """Two parts bins beside the marked one are "two parts bins", not the same phrase
    twice (an LLM player read "a parts bin is in view beside it; a parts bin is ...")."""
    stand = SeenObject("repair stand", "a steel repair stand", 160, 120)
    bins = [SeenObject("parts bin", "a blue plastic parts bin", 100 + 40 * i, 120)
            for i in range(2)]
    said = _reply_to("Is there a parts bin here?", None, stand, [], bins)  # type: ignore[arg-type]
    assert said == "As asked: two parts bins are in view beside it.", said
    one = _reply_to("Is there a parts bin here?", None, stand, [], bins[:1])  # type: ignore[arg-type]
    assert one == "As asked: a parts bin is in view beside it.", one


def test_the_sim_vlm_answers_a_kind_and_never_denies_what_it_describes() -> None:
    """Asked for a container, a wheelie bin is one; a look that way has no marked object
    and nothing "beside it"; asked for a bucket at a mop standing in a mop bucket, it
    does not say that no bucket can be seen (players read both as contradictions)."""
    bin_ = SeenObject("wheelie bin", "a green wheelie bin", 160, 120)
    table = SeenObject("exam table", "a steel exam table", 100, 120)
    said = _reply_to("Is there a container for salt?", None, bin_, [], [])  # type: ignore[arg-type]
    assert said == "As asked: a wheelie bin is the marked object.", said
    said = _reply_to("Is there an exam table?", None, bin_, [], [table],  # type: ignore[arg-type]
                     marked=False)
    assert said == "As asked: an exam table is in view.", said
    mop = SeenObject("mop", "a string mop in a yellow mop bucket", 160, 120)
    scene_mop = SimpleNamespace(appearance="string mop in a yellow mop bucket", details="")
    assert _reply_to("Is there a bucket here?", scene_mop, mop, [], []) == ""  # type: ignore[arg-type]
    assert _reply_to("Is there a radio here?", scene_mop, mop, [], []) \
        == "No radio can be seen in this view."  # type: ignore[arg-type]


def test_a_look_mentions_a_query_by_any_word_of_three_letters_or_more() -> None:
    assert _mentions("a cardboard moving box", "box")
    assert _mentions("a small black minibar fridge", "mini fridge")
    assert not _mentions("a green canvas tarp", "the box")  # "the" names nothing
    # named as the kind the other is: a jacket is a coat, a carton a box
    assert _mentions("a tan firefighter turnout coat", "jacket")
    assert _mentions("a brown carton", "box")
    assert not _mentions("a tan firefighter turnout coat", "helmet")
    # a word whose f turns to v: a shelving unit is a shelf (a player was told "the VLM
    # says no shelf" of one)
    assert _mentions("a grey steel shelving unit", "shelf")
    assert not _mentions("a spiral sea shell", "shelf")


def test_the_sim_vlm_takes_a_shelving_unit_for_a_shelf() -> None:
    from clue import lexicon

    assert lexicon.same_root("shelf", "shelving") and lexicon.same_root("knives", "knife")
    assert not lexicon.same_root("shelf", "shell")
    unit = SeenObject("shelving unit", "grey steel shelving unit", 10.0, 10.0)
    obj = SimpleNamespace(appearance="grey steel shelving unit", details="")
    said = _reply_to("Is there a shelf with boxes on it?", obj,  # type: ignore[arg-type]
                     unit, [], [])
    assert said.startswith("As asked: a shelving unit is the marked object"), said


def test_the_task_text_gives_a_heading_unless_negated() -> None:
    north = read_task("Bring me the ladder from the shed at the north end of the yard.")
    assert north.heading is not None and np.allclose(north.heading, (0.0, 1.0))
    sw = read_task("Find a bucket somewhere in the south-west corner.")
    assert sw.heading is not None and np.allclose(sw.heading, (-(0.5 ** 0.5),) * 2)
    assert read_task("Find a bucket, not the one in the west shed.").heading is None
    assert read_task("Find a bucket.").heading is None
    # steps without a heading keep the task's; a step's own heading comes first
    assert read_instructions(north, ["Query the map for 'ladder'."]).heading == north.heading
    east = read_instructions(north, ["Head east to the barn."]).heading
    assert east is not None and np.allclose(east, (1.0, 0.0))


def _frontier(name: str, xy: tuple[float, float], place: str, beyond: tuple[str, ...] = ()
              ) -> NodeView:
    return NodeView(name=name, kind="region", role="frontier", xy=xy, status="open",
                    place=place, beyond=beyond, distance_m=10.0)


def test_a_frontier_is_chosen_by_what_its_place_shows() -> None:
    """Two frontiers as far, nothing seen beyond either: the one opening from a place
    whose map shows what is wanted wins; with a heading, the one it points to."""
    yard = NodeView(name="place_2", kind="region", role="place", xy=(0.0, 10.0),
                    status="open", beyond=("tractor", "hay bale"))
    lawn = NodeView(name="place_3", kind="region", role="place", xy=(0.0, -10.0),
                    status="open", beyond=("bench", "flower bed"))
    a = _frontier("frontier_1", (0.0, 12.0), "place_2")
    b = _frontier("frontier_2", (0.0, -12.0), "place_3")
    obs = Observation(step=1, budget=20, nodes=(yard, lawn, a, b), robot_place="place_1")
    assert choose_frontier(obs, [a, b], ["tractor"], [], None).name == "frontier_1"
    assert choose_frontier(obs, [a, b], ["bench"], [], None).name == "frontier_2"
    assert choose_frontier(obs, [a, b], ["kettle"], [], (0.0, -1.0)).name == "frontier_2"


def test_the_observation_lists_every_frontier_and_the_closed_directions() -> None:
    fronts = tuple(_frontier(f"frontier_{i}", (float(i), 1.0), "") for i in range(1, 13))
    fronts = tuple(NodeView(**{**f.__dict__, "distance_m": float(i)})
                   for i, f in enumerate(fronts, 1))
    text = Observation(step=1, budget=20, nodes=fronts, closed=("south", "west")).render()
    assert "+4 more frontiers, farther: frontier_9" in text, text
    assert all(f"frontier_{i}" in text for i in range(1, 13))
    assert "no frontier to the south, west" in text


def test_bench_places_prints_each_scene_s_figures() -> None:
    res = CliRunner().invoke(app, ["bench", "places", "--env", str(DATA / "tiny.yaml"),
                                   "--json"])
    assert res.exit_code == 0, res.output
    figures = json.loads(res.output)["tiny"]
    assert figures["area_recall"] == 1.0 and figures["frontiers_hidden"] == 0
    assert 0.0 <= figures["object_place_ok"] <= 1.0 and figures["places"] >= 1


def test_the_robot_stays_at_the_region_it_drove_to_when_the_region_moves() -> None:
    """A viewpoint replanned a little after the robot arrived: the robot is still at it
    (not at no region, nor at a place whose middle it happens to stand near)."""
    from clue.episode.events import RobotAt

    ep, world = _episode()
    with world:
        g = ep.state.graph
        g.add_region("near_x", (3.0, 2.0))
        g.set("near_x", role="viewpoint", status="open")
        g.add_region("place_9", (3.1, 2.0))
        g.set("place_9", role="place", status="open")
        ep.state.apply(RobotAt((3.0, 2.0), False, arrived_at="near_x"))
        assert g.robot.region == "near_x"
        g.update_node("near_x", xy=(3.6, 2.0))  # replanned while the robot stood there
        ep.state.apply(RobotAt((3.0, 2.0), False))
        assert g.robot.region == "near_x"
        ep.state.apply(RobotAt((1.0, 2.0), False))  # drove off: at no region now
        assert g.robot.region is None


def test_closed_directions_never_contradict_a_frontier_s_bearing() -> None:
    """After the look-around, no direction said to have no frontier is the bearing of a
    frontier in the list."""
    from clue.episode.events import MapGrew

    ep, world = _episode()
    with world:
        ep.executor.absorb(ep.robot.look_around())
        ep.state.apply(MapGrew(ep.executor._here()))
        pose = ep.robot.pose()
        obs = ep.state.observation(1, 20, np.array([pose.x, pose.y]), None)
        bearings = {f.bearing for f in obs.with_role("frontier")}
        assert bearings and not bearings & set(obs.closed), (bearings, obs.closed)


def test_the_tour_skips_a_candidate_whose_text_was_read_beside_another() -> None:
    """The prompt says a reading made beside another counts as a look: the tour hint
    then has no stop for it."""
    from clue.graph import Evidence

    ep, world = _episode()
    with world:
        g, st = ep.state.graph, ep.state
        for obj, xy in (("barrel_1", (4.5, 1.0)), ("barrel_2", (4.5, 3.0))):
            g.add_object(obj, xy)
            g.set(obj, role="candidate", status="unverified")
            g.add_region(f"near_{obj}", (3.4, xy[1]))
            g.set(f"near_{obj}", role="viewpoint", status="open")
            g.add_edge(obj, f"near_{obj}")
        st.tour_objects = ["barrel_1", "barrel_2"]
        assert sorted(leg.object for leg in st.tour(np.array([1.0, 2.0]))) == \
            ["barrel_1", "barrel_2"]
        g.add_evidence("barrel_2", Evidence(3, "vlm", "seen by the VLM beside the inspected "
                                            "object:", scene_text="ACID", read_text=True,
                                            reads="ACID"))
        assert [leg.object for leg in st.tour(np.array([1.0, 2.0]))] == ["barrel_1"]


def test_a_look_towards_a_place_names_it_by_what_the_vlm_took_it_for(tmp_path: Path) -> None:
    """The simulated VLM names the part of the plan the floor in view belongs to; the
    place looked at keeps that name, and its line in the prompt shows it."""
    ep, world = _paint_store(tmp_path)
    with world:
        g = ep.state.graph
        g.add_region("start", (1.0, 2.0))
        g.set_robot((1.0, 2.0), "start")
        g.add_region("place_1", (4.0, 2.0))
        g.set("place_1", role="place", status="open")
        out = ep.executor.execute(Inspect(name="inspect", object="place_1",
                                          question="What kind of room is this?"))
        assert out.answer.startswith("The view shows the paint store."), out.answer
        assert g["place_1"].label == "the paint store"
        obs = ep.state.observation(2, 20, np.array([1.0, 2.0]), out)
        assert 'the VLM took it for "the paint store"' in obs.render()


def test_a_viewpoint_moved_closer_leaves_the_robot_at_no_region() -> None:
    """Details unreadable from afar: the object's viewpoint moves closer, and the robot,
    still where it stood, is no longer at it (so a policy drives there before looking
    again rather than looking again from where it is)."""
    ep, world = _episode()
    with world:
        g = ep.state.graph
        _candidate(ep, "barrel_1", (4.5, 1.0), 0.6, (1.2, 1.0))
        assert g.robot.region == "near_barrel_1"
        before = g["near_barrel_1"].xy
        out = ep.executor.execute(Inspect(name="inspect", object="barrel_1",
                                          question="What does its label say?"))
        assert "moved closer" in g["barrel_1"].reason.text, g["barrel_1"].reason
        assert math.dist(g["near_barrel_1"].xy, before) > 0.5
        assert g.robot.region is None, out.summary


def test_a_drive_to_a_place_looks_all_round_there_as_at_a_frontier(tmp_path: Path) -> None:
    """A place is driven to to see what is in it, and a drive shows only what lay ahead:
    the robot looks all round on arrival (the spot counts as looked around at), as at a
    frontier, and where no look has named the place the VLM says what kind it is (once);
    a drive to another kind of region (a viewpoint) does neither."""
    ep, world = _paint_store(tmp_path)
    with world:
        g, ex = ep.state.graph, ep.executor
        g.add_region("start", (1.0, 2.0))
        g.set_robot((1.0, 2.0), "start")
        g.add_region("room", (3.0, 2.0))
        g.set("room", role="place", status="open")
        g.add_region("spot", (1.5, 2.0))
        g.set("spot", role="viewpoint", status="open")
        looked = len(ep.state.visited_spots)
        frames = ep.lmap.frames
        out = ex.execute(Goto(name="goto", region="spot"))
        assert out.ok and "looked around" not in out.summary
        assert len(ep.state.visited_spots) == looked and ex.rec.result.vlm_calls == 0
        driven = ep.lmap.frames - frames
        frames = ep.lmap.frames
        out = ex.execute(Goto(name="goto", region="room"))
        assert out.ok and "looked around at the place" in out.summary, out.summary
        assert len(ep.state.visited_spots) == looked + 1
        assert ep.lmap.frames - frames >= driven + 8  # the turn all round: a dozen frames
        assert g["room"].status == "open"  # a place is not used up, as a frontier is
        assert "the VLM described the view there" in out.summary
        assert ex.rec.result.vlm_calls == 1
        assert g["room"].label == "the paint store", g["room"].label
        assert "The view shows the paint store" in out.render(), out.render()
        # named once: a second drive there does not ask again
        assert ex.execute(Goto(name="goto", region="spot")).ok
        again = ex.execute(Goto(name="goto", region="room"))
        assert again.ok and "the VLM described" not in again.summary
        assert ex.rec.result.vlm_calls == 1


def test_the_report_names_the_scene_object_each_answered_node_was_taken_for() -> None:
    """The robot's drum_4 may be the scene's drum_3: the result table says so beside the
    node, so that a grade naming drum_3 does not read as a different object."""
    from clue.app.cli import _referents
    from clue.bench.tasks import Grade

    def run(nodes: list[str], resolved: list[str | None], regions: list[bool]) -> object:
        result = SimpleNamespace(answer_nodes=nodes, answer_regions=regions)
        return SimpleNamespace(result=result, grade=Grade(True, "", resolved))

    got = _referents(run(["drum_4", "place_3", "barrel_1", "box_2"],  # type: ignore[arg-type]
                         ["drum_3", None, "barrel_1", None], [False, True, False, False]))
    assert got == ("drum_4 (the scene's drum_3), place_3 (a region: where, not what), "
                   "barrel_1, box_2 (no scene object there)")
    assert _referents(run([], [], [])) == "-"  # type: ignore[arg-type]


def test_a_query_too_faint_to_list_says_where_its_best_match_lies() -> None:
    """Nothing passed: the best match's confidence is given with which way and how far
    it lies (and in which place), so that a faint match far off still says where to go."""
    from clue.grounding import GroundingResult
    from clue.mapping.query import Cluster, QueryResult

    ep, world = _episode()
    with world:
        g, ex = ep.state.graph, ep.executor
        g.add_region("start", (1.0, 2.0))
        g.set_robot((1.0, 2.0), "start")
        x, y = ep.robot.pose().xy
        faint = Cluster(centroid=(x + 21.0, y + 20.0, 0.4), size=12, confidence=0.53,
                        rows=np.zeros(0, np.intp))
        result = GroundingResult(
            concept="life jacket", candidates=[], tour_order=[], tour_length=0.0,
            broadened_hint=None, robot_xy=(x, y),
            query=QueryResult("life jacket", np.zeros(0, np.float32), np.zeros(0, np.intp),
                              [faint]))
        ex._ground = lambda concept: result  # type: ignore[method-assign]
        out = ex.execute(Query(name="query", concept="life jacket"))
        assert not out.ok
        assert "its best match had confidence 0.53, too low to list, 29 m north-east of " \
               "the robot" in out.summary, out.summary


def test_water_standing_above_the_floor_is_named_by_a_natural_word() -> None:
    """What the map shows above the ground may be no made thing: a pond's water, a tree,
    a river bank. Named from man-made words only, a pond came out "watercolor,
    aquarium"; the words of what stands on the ground include the natural ones."""
    from clue.grounding import GroundingConfig
    from clue.grounding.beyond import words_of
    from clue.mapping.voxel_map import VoxelMap

    enc = SimEncoder(None, noise=0.0)
    lmap = LanguageMap(enc)
    f = np.asarray(enc.encode_text(["dark green pond water"]), np.float32)[0]
    ij = np.stack(np.meshgrid(np.arange(40), np.arange(40), indexing="ij"), -1).reshape(-1, 2)
    coords = np.c_[ij, np.full(len(ij), 2)].astype(np.int32)  # 0.2-0.3 m up: on the ground
    lmap.voxels = VoxelMap.from_arrays(enc.dim, 0.1, coords,
                                       np.repeat(f[None], len(coords), 0).astype(np.float16),
                                       np.full(len(coords), 50.0, np.float32))
    words = words_of(lmap, GroundingConfig(), np.arange(len(coords)), "things")
    assert words and set(words) & {"pond", "water", "lake", "pool"}, words


def test_a_drive_says_what_the_map_shows_anew_in_places() -> None:
    """Players missed a place's new words ("drum, canvas") in the places list: a goto's
    outcome names the words the map shows in places that it did not before the drive,
    the robot's place first, and nothing when the drive showed nothing new."""
    ep, world = _episode()
    with world:
        ex, state = ep.executor, ep.state
        ex.act(ep.robot.look_around)
        ex.update_robot()
        state.apply(MapGrew(ex._here()))
        now = state.place_words_now()
        here = state.place_of(ex._here())
        assert here and now[here]
        new = state.new_place_words({}, ex._here())
        assert new[0] == (here, now[here])
        assert state.new_place_words(now, ex._here()) == ()
        g = state.graph
        g.add_region("spot", (1.5, 2.0))
        g.set("spot", role="viewpoint", status="open")
        out = ex.execute(Goto(name="goto", region="spot"))
        assert out.ok and out.new_words == ()  # the room was all seen already
        said = replace(out, new_words=((here, ("barrel", "tarp")),)).render()
        assert f"new in what the map shows (a query for the word finds it): {here}: " \
               "barrel, tarp" in said


def test_a_drive_to_a_place_whose_centre_is_blocked_tries_another_spot_in_it(
        tmp_path: Path) -> None:
    """A place's centre may hold what the map has not seen (two gotos to small rooms
    failed "inside an obstacle" and marked them unreachable): another spot well inside
    the place is driven to instead."""
    ep, world = _paint_store(tmp_path)
    with world:
        ex, state = ep.executor, ep.state
        ex.act(ep.robot.look_around)
        ex.update_robot()
        state.apply(MapGrew(ex._here()))
        place = state.place_of(ex._here())
        assert place
        state.graph.update_node(place, xy=(2.5, 0.6))  # on the table: no standing there
        goals = ex._place_goals(place)
        assert goals and all(math.dist(g, (2.5, 0.6)) >= 1.5 for g in goals)
        out = ex.execute(Goto(name="goto", region=place))
        assert out.ok, out.summary


def test_the_sim_vlm_takes_the_noun_a_question_asks_for_not_a_verb() -> None:
    from clue.vlm.sim import _question_words, _subject

    q = "Does it hold a spade or a shovel?"
    assert _subject(q, _question_words(q)) == "spade"  # not "hold"
    q = "Is there a handheld radio in the cab?"
    assert _subject(q, _question_words(q)) == "radio"
