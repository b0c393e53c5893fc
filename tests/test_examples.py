"""The example scenes and tasks in examples/ (users' own scenes, outside the built-in
set) load and validate, and every task's answer names an object of its scene."""

from __future__ import annotations

from pathlib import Path

import pytest

from clue.bench.tasks import load_task
from clue.world.scene import resolve_scene

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


SCENES = ("garage", "home", "clinic", "restaurant", "school", "greenhouse", "hotel", "shop",
          "firestation", "campus", "fernholm", "vetclinic", "theatre", "bikecoop")


@pytest.mark.parametrize("name", SCENES)
def test_the_example_scenes_validate(name: str) -> None:
    scene = resolve_scene(str(EXAMPLES / f"{name}.yaml"))
    assert scene.name == name and len(scene.objects) >= 20


@pytest.mark.parametrize("path", sorted(p for s in SCENES for p in EXAMPLES.glob(f"{s}_*.yaml")),
                         ids=lambda p: p.stem)
def test_each_example_task_loads_against_its_scene(path: Path) -> None:
    task = load_task(path)
    scene = path.stem.split("_")[0]
    names = {o.name for o in resolve_scene(str(EXAMPLES / f"{scene}.yaml")).objects}
    assert task.env.endswith(f"{scene}.yaml") and set(task.success.objects) <= names
