"""``clue world check``: a valid scene's objects the robot cannot find, tell apart or reach."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from clue.app.cli import app
from clue.bench.scene_check import Finding, check_scene
from clue.world.scene import parse_scene, read_yaml

DATA = Path(__file__).parent / "data"
BASE: Any = read_yaml((DATA / "tiny.yaml").read_text())


def _scene(edit: Any = None) -> Any:
    data = copy.deepcopy(BASE)
    if edit is not None:
        edit(data)
    return parse_scene(data, "test.yaml")


def _kinds(found: list[Finding], kind: str) -> list[tuple[str, ...]]:
    return [f.objects for f in found if f.kind == kind]


def _obj(data: Any, name: str) -> Any:
    return next(o for o in data["objects"] if o["name"] == name)


def test_the_tiny_room_has_no_warnings() -> None:
    found = check_scene(_scene())
    assert [f for f in found if f.level == "warning"] == []
    # The two barrels stand 2 m apart: the map keeps them apart.
    assert _kinds(found, "one-in-the-map") == []


def test_a_category_its_look_does_not_carry_is_a_warning() -> None:
    def rename(d: Any) -> None:
        _obj(d, "table_1")["category"] = "tax return"

    found = check_scene(_scene(rename))
    bad = [f for f in found if f.kind == "unrecognisable"]
    assert [f.objects for f in bad] == [("table_1",)]
    assert bad[0].level == "warning" and "'tax return'" in bad[0].message


def test_a_thin_thing_lying_on_a_table_is_flat() -> None:
    def add(d: Any) -> None:
        d["objects"].append({"name": "notepad_1", "category": "notepad", "on": "table_1",
                             "shape": {"type": "box", "size": [0.2, 0.15, 0.02]},
                             "pose": {"x": 2.5, "y": 0.6}, "appearance": "white paper notepad"})

    found = check_scene(_scene(add))
    assert _kinds(found, "flat") == [("notepad_1",)]
    msg = next(f.message for f in found if f.kind == "flat")
    assert "2 cm thin" in msg and "weak match" in msg and "never sees" not in msg
    assert next(f.level for f in found if f.kind == "flat") == "note"


def test_two_alike_objects_a_hand_apart_are_one_in_the_map() -> None:
    def move(d: Any) -> None:  # barrel_1 (r 0.3) next to barrel_2, 5 cm between them
        _obj(d, "tarp_1")["pose"] = {"x": 1.5, "y": 3.4}
        _obj(d, "barrel_1")["pose"] = {"x": 4.5 - 0.65, "y": 3.0}
        _obj(d, "tarp_1").pop("covers")

    found = check_scene(_scene(move))
    assert _kinds(found, "one-in-the-map") == [("barrel_1", "barrel_2")]
    assert "a gap of 0.05 m" in next(f.message for f in found if f.kind == "one-in-the-map")


def test_an_object_in_a_sealed_room_is_unreachable() -> None:
    def seal(d: Any) -> None:  # a second room east of the first, with no door
        d["bounds"] = [0, 0, 12, 4]
        d["walls"] += [{"from": [6, 0], "to": [12, 0]}, {"from": [12, 0], "to": [12, 4]},
                       {"from": [12, 4], "to": [6, 4]}]
        _obj(d, "barrel_1")["pose"] = {"x": 10.5, "y": 2.0}

    found = check_scene(_scene(seal))
    assert _kinds(found, "unreachable") == [("barrel_1",)]


def test_a_mug_in_the_middle_of_a_wide_table_is_out_of_reach() -> None:
    """What the check says, the simulated arm does: the grasp fails."""
    import numpy as np

    from clue.robot.sim import SimRobot
    from clue.world.sim import SimWorld

    def widen(d: Any) -> None:
        t = _obj(d, "table_1")
        t["shape"]["parts"][0]["size"] = [2.6, 2.0, 0.05]
        t["pose"] = {"x": 2.5, "y": 2.0}
        _obj(d, "mug_1")["pose"] = {"x": 2.5, "y": 2.0}
        d["robot_start"] = {"x": 0.6, "y": 0.5, "yaw_deg": 0}

    scene = _scene(widen)
    found = check_scene(scene)
    assert _kinds(found, "out-of-reach") == [("mug_1",)]
    with SimWorld(scene) as world:
        out = SimRobot(world).grasp(np.asarray(world.object_position("mug_1")))
    assert not out.success and "reach" in out.reason, out.reason
    # On the tiny room's own table the same mug is within reach.
    assert _kinds(check_scene(_scene()), "out-of-reach") == []


@pytest.mark.parametrize("strict, code", [(False, 0), (True, 1)])
def test_the_command_prints_the_findings_and_strict_fails_on_a_warning(
        tmp_path: Path, strict: bool, code: int) -> None:
    text = (DATA / "tiny.yaml").read_text().replace("category: table\n",
                                                    "category: tax return\n")
    path = tmp_path / "renamed.yaml"
    path.write_text(text)
    args = ["world", "check", str(path), *(["--strict"] if strict else [])]
    res = CliRunner().invoke(app, args, env={"COLUMNS": "120"})
    assert res.exit_code == code, res.output
    assert "unrecognisable" in res.output and "table_1" in res.output
    assert "1 warnings" in res.output


@pytest.mark.parametrize("env", ["lab", "office", "outdoor"])
def test_every_object_of_the_built_in_scenes_is_reachable(env: str) -> None:
    """A scene edit that walls something in, or puts a graspable thing out of the
    arm's reach from everywhere, fails here rather than in a benchmark run."""
    from clue.world.scene import resolve_scene

    found = check_scene(resolve_scene(env))
    assert [f for f in found if f.kind in ("unreachable", "out-of-reach")] == []
