"""Benchmark tasks: the fifteen built-ins load with the paper's split and name real
objects; malformed task files fail with file and field; the grader decides success
from ground truth (a small fake stands in for the simulator here)."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import shapely
import yaml
from numpy.typing import NDArray

from clue.bench.tasks import (
    Task,
    TaskError,
    builtin_tasks,
    grade,
    load_task,
    load_tasks,
    parse_task,
)
from clue.world.scene import Scene, SceneObject, load_scene, object_base_z, part_footprints
from clue.world.truth import ObjectState

TINY = Path(__file__).parent / "data" / "tiny.yaml"


# --------------------------------------------------------------------------- fake truth


@dataclass
class FakeTruth:
    """Just enough ground truth to grade: object poses that tests move, a held object,
    and the resolution rule of the real simulator (nearest footprint, smallest wins)."""

    scene: Scene
    pos: dict[str, NDArray[np.float64]] = field(default_factory=dict)
    held: str | None = None

    def __post_init__(self) -> None:
        for o in self.scene.objects:
            self.pos.setdefault(o.name, np.array([o.pose.x, o.pose.y,
                                                  object_base_z(self.scene, o)]))

    @property
    def instance_names(self) -> list[str]:
        return ["floor", "wall", *(o.name for o in self.scene.objects)]

    @property
    def instance_appearance(self) -> list[str]:
        return ["floor", "wall", *(o.appearance for o in self.scene.objects)]

    @property
    def n_objects(self) -> int:
        return len(self.scene.objects)

    def object(self, name: str) -> SceneObject:
        return self.scene.by_name[name]

    def _footprint(self, name: str) -> shapely.Polygon:
        o, p = self.object(name), self.pos[name]
        return shapely.union_all([fp for fp, _, _ in part_footprints(
            o, float(p[0]), float(p[1]), o.pose.yaw_deg)])

    def covered_by(self, name: str) -> str | None:
        for o in self.scene.objects:
            if (o.covers == name and self.held != o.name
                    and np.linalg.norm(self.pos[o.name][:2] - self.pos[name][:2]) < 0.25):
                return o.name
        return None

    def state(self, name: str) -> ObjectState:
        return ObjectState(name=name, category=self.object(name).category,
                           position=self.pos[name],
                           yaw=float(np.deg2rad(self.object(name).pose.yaw_deg)),
                           held=self.held == name, covered_by=self.covered_by(name))

    def held_object(self) -> str | None:
        return self.held

    def object_near(self, xy: NDArray[np.float64], radius: float = 1.0,
                    z: float | None = None) -> str | None:
        # z is not needed: nothing in the tiny scene stands above something else
        pt = shapely.Point(float(xy[0]), float(xy[1]))
        fps = {o.name: self._footprint(o.name) for o in self.scene.objects}
        hits = [(pt.distance(fp), fp.area, n) for n, fp in fps.items()
                if pt.distance(fp) <= radius]
        if not hits:
            return None
        dmin = min(h[0] for h in hits)
        return min((h for h in hits if h[0] <= dmin + 0.05), key=lambda h: h[1])[2]

    # test helpers
    def move(self, name: str, x: float, y: float) -> None:
        self.pos[name] = np.array([x, y, 0.0])

    def xy(self, name: str) -> tuple[float, float]:
        return float(self.pos[name][0]), float(self.pos[name][1])


def tiny_task(success: dict[str, Any], **extra: Any) -> Task:
    data = {"id": "tiny_task", "instruction": "Find the acid.", "type": "occlusion",
            "env": str(TINY), "success": success, "oracle_steps": ["query 'barrel'"], **extra}
    return parse_task(data, "tiny_task.yaml")


@pytest.fixture
def truth() -> FakeTruth:
    return FakeTruth(load_scene(TINY))


# --------------------------------------------------------------------------- built-ins


def test_fifteen_tasks_with_the_papers_split() -> None:
    tasks = builtin_tasks()
    assert len(tasks) == 15
    assert len({t.id for t in tasks}) == 15
    assert Counter(t.env for t in tasks) == {"lab": 9, "office": 3, "outdoor": 3}
    assert Counter(t.type for t in tasks) == {
        "disambiguation": 6, "functional": 6, "occlusion": 3}


def test_task_files_are_named_by_id() -> None:
    folder = resources.files("clue.bench") / "tasks"
    stems = sorted(p.name.removesuffix(".yaml") for p in folder.iterdir()
                   if p.name.endswith(".yaml"))
    assert stems == sorted(t.id for t in builtin_tasks())


def test_every_task_names_objects_of_its_scene() -> None:
    for t in builtin_tasks():
        scene = t.scene()
        names = set(scene.by_name)
        assert set(t.success.objects) <= names, t.id
        if t.success.kind == "placed":
            assert t.success.near in names
        if t.success.kind in ("held", "placed"):
            assert all(scene.by_name[n].graspable for n in t.success.objects)
        assert t.oracle_steps and t.instruction


def test_occlusion_targets_start_covered() -> None:
    """An occlusion task's target sits under an occluder the robot can lift."""
    for t in builtin_tasks():
        if t.type != "occlusion":
            continue
        scene = t.scene()
        covers = {o.covers for o in scene.objects if o.covers}
        assert set(t.success.objects) & covers, t.id


def test_papers_examples_are_there() -> None:
    by_instruction = {t.instruction: t for t in builtin_tasks()}
    barrel = by_instruction["Locate the barrel with the hazardous content."]
    assert barrel.type == "occlusion" and barrel.env == "lab"
    jansport = by_instruction["Bring me the Jansport bag."]
    assert jansport.success.kind == "held"
    robot = by_instruction["I need something to carry my robot outside."]
    scene = robot.scene()
    assert {scene.by_name[n].category for n in robot.success.objects} == {"cart"}


def test_load_tasks_by_id_path_and_all(tmp_path: Path) -> None:
    t = builtin_tasks()[0]
    assert load_tasks([t.id]) == [t]
    assert len(load_tasks(["all"])) == 15
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(t.model_dump(exclude_none=True)), encoding="utf-8")
    assert load_tasks([str(path)])[0].id == t.id
    with pytest.raises(TaskError, match="no built-in task with that id"):
        load_tasks(["lab_hazardous_barel"])


def test_robot_start_override_applies() -> None:
    (t,) = load_tasks(["office_move_boxes"])
    assert t.robot_start is not None
    assert (t.scene().robot_start.x, t.scene().robot_start.y) == (t.robot_start.x,
                                                                  t.robot_start.y)


# --------------------------------------------------------------------------- malformed


def good_task() -> dict[str, Any]:
    return {"id": "mine", "instruction": "Find the acid.", "type": "occlusion",
            "env": "tiny.yaml", "success": {"kind": "answer", "objects": ["barrel_2"]},
            "oracle_steps": ["query the map for 'barrel'"]}


def write_task(tmp_path: Path, data: object) -> Path:
    (tmp_path / "tiny.yaml").write_text(TINY.read_text(encoding="utf-8"), encoding="utf-8")
    path = tmp_path / "task.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def expect_task_error(path: Path, field: str, message: str) -> None:
    with pytest.raises(TaskError) as info:
        load_task(path)
    err = info.value
    assert (err.source, err.field) == (str(path), field), str(err)
    assert message in err.message, err.message
    assert str(path) in str(err)


def test_a_good_task_file_loads_with_a_relative_scene(tmp_path: Path) -> None:
    t = load_task(write_task(tmp_path, good_task()))
    assert t.scene().name == "tiny"


def test_task_bad_yaml(tmp_path: Path) -> None:
    path = tmp_path / "task.yaml"
    path.write_text("id: x\nsuccess: {kind: answer\n", encoding="utf-8")
    with pytest.raises(TaskError) as info:
        load_task(path)
    assert info.value.field.startswith("line ") and "not valid YAML" in info.value.message


@pytest.mark.parametrize(("change", "field", "message"), [
    ({"difficulty": "hard"}, "difficulty", "Extra inputs"),
    ({"type": "navigation"}, "type", "'disambiguation', 'functional' or 'occlusion'"),
    ({"success": {"kind": "seen", "objects": ["barrel_2"]}}, "success", "does not match"),
    ({"success": {"kind": "answer", "objects": []}}, "success.objects", "at least 1"),
    ({"success": {"kind": "placed", "objects": ["mug_1"], "near": "table_1", "radius": -1}},
     "success.radius", "greater than 0"),
    ({"oracle_steps": []}, "oracle_steps", "at least 1"),
    ({"id": "Bad Id"}, "id", "pattern"),
])
def test_task_schema_errors(tmp_path: Path, change: dict[str, Any], field: str,
                            message: str) -> None:
    expect_task_error(write_task(tmp_path, {**good_task(), **change}), field, message)


@pytest.mark.parametrize(("change", "field", "message"), [
    ({"success": {"kind": "answer", "objects": ["barrel_2", "barel_1"]}},
     "success.objects[1]", "no object 'barel_1' in scene 'tiny' (did you mean barrel_1"),
    ({"success": {"kind": "placed", "objects": ["mug_1"], "near": "tabel_1"}},
     "success.near", "no object 'tabel_1'"),
    ({"success": {"kind": "held", "objects": ["barrel_1"]}},
     "success.objects[0]", "not graspable"),
    ({"env": "moon_base"}, "env", "no built-in environment"),
    ({"robot_start": {"x": 4.5, "y": 1.0}}, "robot_start", "inside 'barrel_1'"),
])
def test_task_scene_errors(tmp_path: Path, change: dict[str, Any], field: str,
                           message: str) -> None:
    expect_task_error(write_task(tmp_path, {**good_task(), **change}), field, message)


# --------------------------------------------------------------------------- grading


def test_grade_right_object_after_lifting_the_tarp(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    truth.move("tarp_1", 3.0, 3.0)
    g = grade(task, truth, answered=True, referents=[(4.45, 3.1)])
    assert g.success, g.reason
    assert g.resolved == ["barrel_2"]


def test_grade_wrong_object(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    g = grade(task, truth, answered=True, referents=[truth.xy("barrel_1")])
    assert not g.success and "barrel_1" in g.reason
    assert g.resolved == ["barrel_1"]


def test_grade_all_referents_must_be_right(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    truth.move("tarp_1", 3.0, 3.0)
    g = grade(task, truth, answered=True,
              referents=[truth.xy("barrel_2"), truth.xy("barrel_1")])
    assert not g.success and g.resolved == ["barrel_2", "barrel_1"]


def test_grade_a_still_covered_object_means_its_cover(truth: FakeTruth) -> None:
    """Guessing which tarp hides the target without lifting it does not count."""
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    g = grade(task, truth, answered=True, referents=[truth.xy("barrel_2")])
    assert not g.success and g.resolved == ["tarp_1"]


def test_grade_answer_without_a_node(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    g = grade(task, truth, answered=True, referents=[])
    assert not g.success and "names no graph node" in g.reason


def test_grade_node_far_from_everything(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_1"]})
    g = grade(task, truth, answered=True, referents=[(1.0, 2.5)])
    assert not g.success and g.resolved == [None] and "not within" in g.reason


def test_grade_a_place_named_beside_the_object_refers_to_no_object(truth: FakeTruth) -> None:
    """The answer action asks for "the place meant" beside the object found: a region
    node whose centre lies by another object (a place's centre by a table) says where,
    not what, and does not make a right answer wrong; regions alone name no object."""
    task = tiny_task({"kind": "answer", "objects": ["barrel_2"]})
    truth.move("tarp_1", 3.0, 3.0)
    both = [truth.xy("barrel_2"), truth.xy("barrel_1")]  # the object, then a place by barrel_1
    g = grade(task, truth, answered=True, referents=both, regions=[False, True])
    assert g.success, g.reason
    assert g.resolved == ["barrel_2", None]
    assert not grade(task, truth, answered=True, referents=both).success  # as objects
    g = grade(task, truth, answered=True, referents=[truth.xy("barrel_2")], regions=[True])
    assert not g.success and "names only regions" in g.reason


def test_grade_no_answer(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "answer", "objects": ["barrel_1"]})
    g = grade(task, truth, answered=False, referents=[truth.xy("barrel_1")])
    assert not g.success and "without an answer" in g.reason


def test_grade_held(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "held", "objects": ["mug_1"]})
    assert not grade(task, truth, answered=True, referents=[]).success
    truth.held = "tarp_1"
    g = grade(task, truth, answered=True, referents=[])
    assert not g.success and "holds tarp_1" in g.reason
    truth.held = "mug_1"
    assert grade(task, truth, answered=True, referents=[truth.xy("table_1")]).success
    assert not grade(task, truth, answered=False, referents=[]).success


def test_grade_an_answer_naming_what_the_robot_holds(truth: FakeTruth) -> None:
    """A node the robot holds refers to what is in its hand, not to the spot where it
    picked the thing up (where something else may stand now)."""
    task = tiny_task({"kind": "answer", "objects": ["mug_1"]})
    truth.held = "mug_1"
    picked_at = truth.xy("barrel_1")  # its node's old coordinates, by something else
    g = grade(task, truth, answered=True, referents=[picked_at], held=[True])
    assert g.success and g.resolved == ["mug_1"], g.reason
    assert not grade(task, truth, answered=True, referents=[picked_at], held=[False]).success
    truth.held = None  # put down again: the node's coordinates decide
    assert not grade(task, truth, answered=True, referents=[picked_at], held=[True]).success


def test_a_delivery_to_the_person_is_graded_a_success(truth: FakeTruth) -> None:
    """"Bring me X": holding X at the end, or having put it down at the person (who waits
    where the robot started), both count; an X left where it was does not."""
    task = tiny_task({"kind": "held", "objects": ["mug_1"]})
    person = (1.0, 2.0)
    assert not grade(task, truth, True, [], person_xy=person).success  # still on the table
    truth.move("mug_1", 1.6, 2.3)  # put down 0.67 m from the person
    g = grade(task, truth, True, [], person_xy=person)
    assert g.success and "handed over" in g.reason
    assert not grade(task, truth, True, [], person_xy=(4.0, 3.5)).success  # not by them
    assert not grade(task, truth, False, [], person_xy=person).success  # no answer
    # The wrong thing handed over: the reason says what the person got.
    wrong = tiny_task({"kind": "held", "objects": ["tarp_1"]})
    g = grade(wrong, truth, True, [], person_xy=person)
    assert not g.success and "holds nothing and handed over mug_1" in g.reason, g.reason


def test_grade_placed(truth: FakeTruth) -> None:
    task = tiny_task({"kind": "placed", "objects": ["mug_1"], "near": "barrel_1",
                      "radius": 0.5})
    g = grade(task, truth, answered=True, referents=[])
    assert not g.success and "more than 0.5 m" in g.reason  # still on the table
    truth.held = "mug_1"
    g = grade(task, truth, answered=True, referents=[])
    assert not g.success and "still held" in g.reason
    truth.held = None
    truth.move("mug_1", 4.5, 1.6)  # 0.25 m from the barrel's side
    g = grade(task, truth, answered=True, referents=[])
    assert g.success, g.reason


def test_grade_a_builtin_task_in_its_own_scene() -> None:
    """The paper's barrel task: the bin and the water barrel are wrong answers; the acid
    barrel counts once its tarp is off."""
    (task,) = load_tasks(["lab_hazardous_barrel"])
    truth = FakeTruth(task.scene())
    for wrong in ("bin_1", "barrel_1"):
        assert not grade(task, truth, True, [truth.xy(wrong)]).success
    assert not grade(task, truth, True, [truth.xy("barrel_3")]).success  # still covered
    truth.held = "tarp_2"
    g = grade(task, truth, True, [truth.xy("barrel_3")])
    assert g.success and g.resolved == ["barrel_3"]
