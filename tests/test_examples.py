"""The example scene and tasks in examples/ (a user's own scene, outside the built-in
set) load and validate, and every task's answer names an object of its scene."""

from __future__ import annotations

from pathlib import Path

import pytest

from clue.bench.tasks import load_task
from clue.world.scene import resolve_scene

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_the_example_scene_validates() -> None:
    scene = resolve_scene(str(EXAMPLES / "garage.yaml"))
    assert scene.name == "garage" and len(scene.objects) >= 20


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("garage_*.yaml")), ids=lambda p: p.stem)
def test_each_example_task_loads_against_its_scene(path: Path) -> None:
    task = load_task(path)
    names = {o.name for o in resolve_scene(str(EXAMPLES / "garage.yaml")).objects}
    assert task.env.endswith("garage.yaml") and set(task.success.objects) <= names
