"""Scene files: malformed ones fail with the file and the field named; the three
built-in environments load and carry what the benchmark's tasks need."""

from __future__ import annotations

import copy
import re
from collections import defaultdict
from pathlib import Path
from typing import Any

import pytest
import yaml

from clue.world.scene import (
    SceneError,
    builtin_scene_names,
    load_scene,
    read_yaml,
    resolve_scene,
)

TINY = Path(__file__).parent / "data" / "tiny.yaml"


def tiny_data() -> dict[str, Any]:
    data = read_yaml(TINY.read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    return data


def obj(data: dict[str, Any], name: str) -> dict[str, Any]:
    return next(o for o in data["objects"] if o["name"] == name)


def write(tmp_path: Path, data: object, name: str = "bad.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def expect_error(path: Path, field: str, message: str) -> SceneError:
    with pytest.raises(SceneError) as info:
        load_scene(path)
    err = info.value
    assert err.source == str(path)
    assert err.field == field
    assert re.search(message, err.message), err.message
    assert str(path) in str(err) and field in str(err)
    return err


def test_tiny_scene_loads() -> None:
    scene = load_scene(TINY)
    assert scene.by_name["mug_1"].on == "table_1"  # YAML 1.2: the key `on` is not True
    assert scene.by_name["tarp_1"].covers == "barrel_2"


def test_bad_yaml(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("name: x\nobjects: [\n  {name: a\n", encoding="utf-8")
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert info.value.source == str(path)
    assert info.value.field.startswith("line ")
    assert "not valid YAML" in info.value.message


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="no such scene or task file"):
        load_scene(tmp_path / "nope.yaml")


def test_unknown_field(tmp_path: Path) -> None:
    data = tiny_data()
    data["objects"][0]["colour"] = "red"
    expect_error(write(tmp_path, data), "objects[0].colour", "Extra inputs")


def test_wrong_type(tmp_path: Path) -> None:
    data = tiny_data()
    data["objects"][0]["shape"]["radius"] = "big"
    expect_error(write(tmp_path, data), "objects[0].shape.radius", "number")


def test_bad_colour(tmp_path: Path) -> None:
    data = tiny_data()
    data["objects"][1]["color"] = "blurple"
    expect_error(write(tmp_path, data), "objects[1].color", "unknown colour 'blurple'")


def test_any_css_colour_name_is_a_colour(tmp_path: Path) -> None:
    data = tiny_data()
    data["objects"][1]["color"] = "WhiteSmoke"
    data["objects"][0]["color"] = "ivory"
    scene = load_scene(write(tmp_path, data))
    assert scene.objects[1].color == pytest.approx((245 / 255, 245 / 255, 245 / 255))


def test_every_problem_of_a_file_is_named_in_its_error(tmp_path: Path) -> None:
    """A user fixing a file learns all its mistakes from one run, not one per run."""
    data = tiny_data()
    for o, c in zip(data["objects"][:3], ("blurple", "reddish", "greenish"), strict=True):
        o["color"] = c
    with pytest.raises(SceneError) as e:
        load_scene(write(tmp_path, data))
    msg = str(e.value)
    assert "objects[0].color" in msg and "2 more problems" in msg, msg
    assert "objects[1].color" in msg and "objects[2].color" in msg and "greenish" in msg, msg


def test_object_intersecting_a_wall(tmp_path: Path) -> None:
    data = tiny_data()
    obj(data, "barrel_1")["pose"] = {"x": 5.65, "y": 1.0}
    expect_error(write(tmp_path, data), "objects[0].pose", r"'barrel_1' intersects walls\[1\]")


def test_two_objects_intersecting(tmp_path: Path) -> None:
    data = tiny_data()
    obj(data, "barrel_1")["pose"] = {"x": 4.5, "y": 1.4}
    data["objects"].append({**copy.deepcopy(obj(data, "barrel_1")), "name": "barrel_9",
                            "pose": {"x": 4.6, "y": 1.8}})
    expect_error(write(tmp_path, data), "objects[0].pose", "'barrel_1' intersects 'barrel_9'")


def test_covers_names_no_object(tmp_path: Path) -> None:
    data = tiny_data()
    obj(data, "tarp_1")["covers"] = "barrel_7"
    expect_error(write(tmp_path, data), "objects[2].covers", "no object has that name")


def test_on_a_non_supporting_object(tmp_path: Path) -> None:
    data = tiny_data()
    mug = obj(data, "mug_1")
    mug["on"], mug["pose"] = "barrel_1", {"x": 4.5, "y": 1.0}
    expect_error(write(tmp_path, data), "objects[4].on", "does not have supports: true")


def test_robot_start_inside_an_obstacle(tmp_path: Path) -> None:
    data = tiny_data()
    data["robot_start"] = {"x": 4.5, "y": 1.0}
    expect_error(write(tmp_path, data), "robot_start", "inside 'barrel_1'")


def test_duplicate_names(tmp_path: Path) -> None:
    data = tiny_data()
    obj(data, "mug_1")["name"] = "barrel_1"
    expect_error(write(tmp_path, data), "objects[4].name", "duplicate object name 'barrel_1'")


def test_unknown_builtin_name() -> None:
    with pytest.raises(SceneError, match="no built-in environment"):
        resolve_scene("moon_base")


# --------------------------------------------------------------------------- built-ins

EXPECTED = {"lab": (25, 100.0), "office": (30, 250.0), "outdoor": (30, 1000.0)}


def test_the_three_environments_exist() -> None:
    assert set(EXPECTED) <= set(builtin_scene_names())


@pytest.mark.parametrize("env", sorted(EXPECTED))
def test_builtin_scene_size(env: str) -> None:
    scene = resolve_scene(env)
    min_objects, area = EXPECTED[env]
    assert len(scene.objects) >= min_objects
    assert scene.area_m2 == pytest.approx(area, rel=0.15)
    assert scene.outdoor == (env == "outdoor")


@pytest.mark.parametrize("env", sorted(EXPECTED))
def test_builtin_scene_has_lookalikes_and_occluders(env: str) -> None:
    """What disambiguation and occlusion tasks need: objects of one category that only
    their details tell apart, and at least one occluder over another object."""
    scene = resolve_scene(env)
    by_cat: dict[str, list[tuple[str, str]]] = defaultdict(list)
    for o in scene.objects:
        by_cat[o.category].append((o.appearance, o.details))
    lookalikes = [c for c, items in by_cat.items()
                  if any(a1 == a2 and d1 != d2
                         for i, (a1, d1) in enumerate(items) for a2, d2 in items[i + 1:])]
    assert lookalikes, f"{env}: no two objects share a category and differ only in details"
    occluders = [o for o in scene.objects if o.covers]
    assert occluders
    for o in occluders:
        assert o.graspable and o.movable, f"{o.name} must be liftable to resolve the occlusion"


@pytest.mark.parametrize("env", sorted(EXPECTED))
def test_builtin_scene_conventions(env: str) -> None:
    """Names are snake_case with a number; appearance is camera-level: no label text
    (beyond the object's own kind) or brand from the details leaks into it, since the
    map must not be able to read labels."""
    scene = resolve_scene(env)
    brands = {"jansport", "north face", "samsonite", "adidas", "patagonia"}
    for o in scene.objects:
        assert re.fullmatch(r"[a-z][a-z0-9_]*_\d+", o.name), o.name
        label_words = {w.lower() for w in re.findall(r"\b[A-Z]{3,}\b", o.details)}
        label_words -= set(o.category.split())
        appearance_words = set(re.findall(r"[a-z0-9]+", o.appearance.lower()))
        assert not label_words & appearance_words, (o.name, label_words & appearance_words)
        assert not any(b in o.appearance.lower() for b in brands), o.name
        if o.graspable:
            assert o.height < 1.0 or o.covers, f"{o.name} is too big to grasp"
