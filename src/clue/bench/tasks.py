"""Benchmark tasks: the typed task file, loading, and grading against ground truth.

A task is one YAML file (the fifteen of the paper ship in ``clue/bench/tasks/``): an
instruction, its type (the paper's three columns), the environment, a success
condition that the grader checks against the simulator's ground truth, and the
step-by-step instructions that the Oracle baseline is given. ``docs/scenes.md``
describes the format. Anything wrong with a file is one :class:`TaskError` naming the
file, the field and what is wrong, like :class:`~clue.world.scene.SceneError`.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator
from shapely import Polygon, union_all

from clue.world.scene import (
    SHAPE_TAGS,
    RobotStart,
    Scene,
    SceneError,
    explain_validation,
    parse_scene,
    part_footprints,
    read_yaml_file,
    resolve_scene,
)
from clue.world.truth import GroundTruth

if TYPE_CHECKING:
    from clue.episode.recorder import EpisodeResult
    from clue.planning.grid import Grid2D

TaskType = Literal["disambiguation", "functional", "occlusion"]
TASK_TYPES: tuple[TaskType, ...] = ("disambiguation", "functional", "occlusion")

REFERENT_RADIUS = 1.0  # metres: how far an answered node may be from the object it means


class TaskError(ValueError):
    """A task file that cannot be used, with the file, the field and the reason."""

    def __init__(self, source: str, field: str, message: str) -> None:
        self.source, self.field, self.message = source, field, message
        where = f"{source}: {field}: " if field else f"{source}: "
        super().__init__(where + message)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class AnswerSuccess(_Strict):
    """The answer must point at one of ``objects`` and at nothing else."""

    kind: Literal["answer"]
    objects: list[str] = Field(min_length=1)


class HeldSuccess(_Strict):
    """At the end the robot holds one of ``objects``, or has put it down at the person
    (within ``radius`` m of where the robot started, where the person waits), and has
    answered: "bring me X" is done either way."""

    kind: Literal["held"]
    objects: list[str] = Field(min_length=1)
    radius: float = Field(default=1.0, gt=0)


class PlacedSuccess(_Strict):
    """At the end one of ``objects`` rests within ``radius`` m of ``near`` (and the
    robot has answered)."""

    kind: Literal["placed"]
    objects: list[str] = Field(min_length=1)
    near: str
    radius: float = Field(default=1.0, gt=0)


Success = Annotated[AnswerSuccess | HeldSuccess | PlacedSuccess, Field(discriminator="kind")]
_SUCCESS_KINDS = ("answer", "held", "placed")


class Task(_Strict):
    """One benchmark task, as written in its YAML file."""

    id: str = Field(pattern=r"^[a-z][a-z0-9_]*$", max_length=80)
    instruction: str = Field(min_length=1, max_length=2000)
    type: TaskType
    env: str = Field(min_length=1)  # built-in scene name or scene file path
    robot_start: RobotStart | None = None  # overrides the scene's start
    success: Success
    oracle_steps: list[Annotated[str, Field(min_length=1)]] = Field(min_length=1)
    notes: str = ""

    @field_validator("instruction")
    @classmethod
    def _not_blank(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("the instruction is blank")
        return v

    def scene(self) -> Scene:
        """The task's environment with its robot start applied."""
        return _task_scene(self.env, self.robot_start)


@lru_cache(maxsize=32)
def _task_scene(env: str, start: RobotStart | None) -> Scene:
    # Scenes are immutable, so tasks that share an environment share one parse.
    scene = resolve_scene(env)
    if start is None:
        return scene
    data = scene.model_dump(by_alias=True)
    data["robot_start"] = start.model_dump()
    return parse_scene(data, f"{env} (with the task's robot_start)")


# --------------------------------------------------------------------------- loading


def _suggest(name: str, options: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(options), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def _check_against_scene(task: Task, source: str) -> None:
    try:
        scene = task.scene()
    except SceneError as e:
        start_bad = task.robot_start is not None and e.field == "robot_start"
        field = "robot_start" if start_bad else "env"
        raise TaskError(source, field, str(e)) from None
    names = scene.by_name
    s = task.success
    for i, name in enumerate(s.objects):
        if name not in names:
            raise TaskError(source, f"success.objects[{i}]",
                            f"no object {name!r} in scene {scene.name!r}{_suggest(name, names)}")
        if s.kind in ("held", "placed") and not names[name].graspable:
            raise TaskError(source, f"success.objects[{i}]",
                            f"{name!r} is not graspable, so the robot can never "
                            f"{'hold' if s.kind == 'held' else 'place'} it")
    if isinstance(s, PlacedSuccess) and s.near not in names:
        raise TaskError(source, "success.near",
                        f"no object {s.near!r} in scene {scene.name!r}{_suggest(s.near, names)}")


def parse_task(data: object, source: str = "<task>", base_dir: Path | None = None) -> Task:
    """Validate already-parsed YAML data into a :class:`Task` and check it against its
    scene. A relative scene path in ``env`` is taken relative to ``base_dir``."""
    if not isinstance(data, dict):
        raise TaskError(source, "", "a task file must be a mapping at the top level")
    try:
        task = Task.model_validate(data)
    except ValidationError as e:
        raise TaskError(source, *explain_validation(e, _SUCCESS_KINDS + SHAPE_TAGS)) from None
    env = Path(task.env)
    if base_dir is not None and env.suffix in (".yaml", ".yml") and not env.is_absolute():
        task = task.model_copy(update={"env": str(base_dir / env)})
    _check_against_scene(task, source)
    return task


def load_task(path: str | Path) -> Task:
    """Load a task from a YAML file, raising :class:`TaskError` for anything wrong."""
    path = Path(path)
    return parse_task(read_yaml_file(path, TaskError), str(path), base_dir=path.parent)


@lru_cache(maxsize=1)
def _builtin() -> tuple[Task, ...]:
    folder = resources.files("clue.bench") / "tasks"
    tasks: list[Task] = []
    seen: dict[str, str] = {}
    for ref in sorted(folder.iterdir(), key=lambda r: r.name):
        if not ref.name.endswith(".yaml"):
            continue
        with resources.as_file(ref) as f:
            task = load_task(f)
        if task.id in seen:
            raise TaskError(ref.name, "id", f"duplicate task id {task.id!r} (also {seen[task.id]})")
        seen[task.id] = ref.name
        tasks.append(task)
    return tuple(tasks)


def builtin_tasks() -> list[Task]:
    """The fifteen benchmark tasks of the paper, in file-name order."""
    return list(_builtin())


def load_tasks(ids_or_paths: Iterable[str]) -> list[Task]:
    """Tasks by built-in id, by file path, or ``all`` for every built-in task."""
    by_id = {t.id: t for t in _builtin()}
    out: list[Task] = []
    for item in ids_or_paths:
        p = Path(item)
        if item == "all":
            out.extend(by_id.values())
        elif p.suffix in (".yaml", ".yml") or p.exists():
            out.append(load_task(p))
        elif item in by_id:
            out.append(by_id[item])
        else:
            raise TaskError(item, "", "no built-in task with that id and no such file"
                            f"{_suggest(item, by_id)} (have: {', '.join(by_id)})")
    return out


# --------------------------------------------------------------------------- grading


@dataclass(frozen=True)
class Grade:
    """Whether an episode succeeded, why, and what each answered node referred to."""

    success: bool
    reason: str
    resolved: list[str | None]


@dataclass
class EpisodeRun:
    """An episode's result with what is needed to grade and draw it."""

    result: EpisodeResult
    grade: Grade | None
    scene: Scene | None  # None: a real robot's episode (no simulated scene)
    grid: Grid2D  # the robot's own occupancy map at the end
    log_path: Path | None

    @property
    def outcome(self) -> str:
        """The grade in words, as the picture's title says it."""
        if self.grade is None:
            return "not graded"
        return "success" if self.grade.success else f"failure ({self.grade.reason})"


def resolve_referent(truth: GroundTruth, point: Sequence[float]) -> str | None:
    """The object an answered node's coordinates (x, y[, z]) refer to.

    An object that is still covered at the end is not what the robot could have
    pointed at: the node refers to its cover. So guessing which tarp hides the
    hazardous barrel, without lifting it, does not count as locating the barrel.
    """
    z = float(point[2]) if len(point) > 2 else None
    name = truth.object_near(np.asarray(point[:2], dtype=np.float64), radius=REFERENT_RADIUS,
                             z=z)
    if name is None:
        return None
    cover = truth.state(name).covered_by
    return cover if cover is not None else name


def _footprint_distance(truth: GroundTruth, a: str, b: str) -> float:
    def fp(name: str) -> Polygon:
        st = truth.state(name)
        parts = part_footprints(truth.object(name), float(st.position[0]),
                                float(st.position[1]), math.degrees(st.yaw))
        return union_all([p for p, _, _ in parts])

    return float(fp(a).distance(fp(b)))


def _moved(truth: GroundTruth, name: str) -> bool:
    """Whether an object is away from where the scene put it (the robot moved it)."""
    o = truth.object(name)
    pos = truth.state(name).position
    return bool(np.hypot(pos[0] - o.pose.x, pos[1] - o.pose.y) > 0.05)


def _handed_over(truth: GroundTruth, names: Sequence[str], person_xy: Sequence[float],
                 radius: float) -> list[tuple[str, float]]:
    """Those of ``names`` the robot moved and put down within ``radius`` of the person,
    each with its distance."""
    out = []
    for name in names:
        st = truth.state(name)
        d = float(np.hypot(st.position[0] - person_xy[0], st.position[1] - person_xy[1]))
        if not st.held and d <= radius and _moved(truth, name):
            out.append((name, d))
    return out


def _one_of(names: Sequence[str]) -> str:
    return names[0] if len(names) == 1 else "one of " + ", ".join(names)


def grade(task: Task, truth: GroundTruth, answered: bool,
          referents: Sequence[Sequence[float]],
          person_xy: tuple[float, float] | None = None,
          held: Sequence[bool] = (), regions: Sequence[bool] = ()) -> Grade:
    """Check an episode's end state against the task's success condition.

    ``referents`` are the map-frame x, y (and, where known, z) of the graph nodes the
    answer names; ``held`` says which of them the robot holds (its status): such a node
    refers to what is in the robot's hand, not to the spot it was picked from. An
    ``answer`` task succeeds iff at least one referent is no region and every such one
    resolves to a listed object; ``held`` and ``placed`` tasks look at the world (the
    answer must still have been given, but where its nodes point does not matter: a
    carried object has left the spot its node marks). ``person_xy`` is where the person
    waits (the robot's start): a ``held`` task also succeeds when the object was put
    down there. ``regions`` says which referents are region nodes (a place, a door, a
    viewpoint): they say where the object is, not what it is, so they refer to no
    object (the answer action asks for "the place meant" beside the object found).
    """
    in_hand = truth.held_object()
    region = [i < len(regions) and regions[i] for i in range(len(referents))]
    resolved = [None if region[i]
                else in_hand if in_hand is not None and i < len(held) and held[i]
                else resolve_referent(truth, p) for i, p in enumerate(referents)]
    s = task.success
    if not answered:
        return Grade(False, "the episode ended without an answer", resolved)
    if isinstance(s, AnswerSuccess):
        things = [(p, name) for p, name, r in zip(referents, resolved, region, strict=True)
                  if not r]
        if not things:
            what = "only regions" if referents else "no graph node"
            return Grade(False, f"the answer names {what}, so it refers to no object",
                         resolved)
        for (x, y, *_), name in things:
            if name is None:
                return Grade(False, f"the answer names a node at ({x:.2f}, {y:.2f}), which is "
                             f"not within {REFERENT_RADIUS:g} m of any object", resolved)
            if name not in s.objects:
                return Grade(False, f"the answer refers to {name}, not to {_one_of(s.objects)}",
                             resolved)
        named = ", ".join(n for n in dict.fromkeys(resolved) if n is not None)
        return Grade(True, f"the answer refers to {named}", resolved)
    if isinstance(s, HeldSuccess):
        if in_hand in s.objects:
            return Grade(True, f"the robot holds {in_hand}", resolved)
        if person_xy is not None and (done := _handed_over(truth, s.objects, person_xy,
                                                           s.radius)):
            name, d = done[0]
            return Grade(True, f"{name} was handed over: it rests {d:.2f} m from the person",
                         resolved)
        what = "nothing" if in_hand is None else in_hand
        given = ""
        if person_xy is not None:  # what it did hand over, if anything: the wrong thing
            near = [n for n, _ in _handed_over(truth, truth.instance_names[2:2 + truth.n_objects],
                                               person_xy, s.radius)]
            given = f" and handed over {', '.join(near)}" if near else ""
        return Grade(False, f"the robot holds {what}{given}, not {_one_of(s.objects)}", resolved)
    # placed
    best: tuple[float, str] | None = None
    for name in s.objects:
        if truth.state(name).held:
            continue
        d = _footprint_distance(truth, name, s.near)
        if best is None or d < best[0]:
            best = (d, name)
    if best is None:
        return Grade(False, f"{_one_of(s.objects)} is still held, not placed", resolved)
    d, name = best
    if d <= s.radius:
        return Grade(True, f"{name} rests {d:.2f} m from {s.near}", resolved)
    return Grade(False, f"{name} is {d:.2f} m from {s.near}, more than {s.radius:g} m", resolved)
