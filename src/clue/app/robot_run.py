"""One episode on a robot over rosbridge (``clue run --robot rosbridge://HOST:PORT``): a
ROS robot, or the simulator served by ``clue sim serve``, driven through the same
:class:`~clue.episode.Episode` as the in-process simulator.

What reads the simulator's ground truth stays on the simulator's side of the line:

* With the simulated encoder or VLM (the defaults), the robot must be a served
  simulator: its instance masks (``robot.instance_topic``) go into ``Frame.instance``
  for them, the appearance texts come from the client's copy of the scene (``--env`` or
  the task's), and the simulated VLM sees the world's state as ``/clue/sim/state``
  reports it just before each inspection.
* A task's grade needs the world's end state: ``/clue/sim/state`` again, read by the
  grader only. ``/clue/sim/reset`` starts the served world over, the robot at the start
  of the config's seed (and the task's start pose).
* A real robot runs with a real encoder (``--clip DIR``) and VLM (``--vlm SPEC``) and an
  instruction (no ``--task``: nothing can grade it); none of the above is asked of it.

Every failure of the robot is a recorded one: the log gets its ``start`` record, the
steps so far and the ``end`` record, with the error in the result.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from clue.app.run import prior_language_map, setup_fields, write_picture
from clue.bench.tasks import EpisodeRun, Grade, Task, grade
from clue.config import ClueConfig
from clue.config.build import make_map, make_policy, make_robot, make_vlm
from clue.config.specs import vlm_is_sim
from clue.episode import Episode, EpisodeResult, StepRecord, StepRecorder
from clue.episode.log import EpisodeLog
from clue.mapping.language_map import LanguageMap
from clue.policy.base import Policy
from clue.robot.base import RobotError
from clue.robot.served import SimServices
from clue.types import Frame
from clue.vlm.base import VLM, Inspection
from clue.world.scene import Scene

if TYPE_CHECKING:
    from clue.episode.recorder import EpisodeView
    from clue.world.truth import GroundTruth


class ServedSimVLM:
    """A simulated VLM on a served simulator: it sees the world's state as the server
    has it when it looks (``/clue/sim/state``), as the in-process one sees its world."""

    def __init__(self, inner: VLM, services: SimServices) -> None:
        self.inner, self.services = inner, services
        self.name = inner.name

    def inspect(self, frame: Frame, marker: tuple[float, float] | None,
                question: str) -> Inspection:
        self.services.refresh()
        return self.inner.inspect(frame, marker, question)


@dataclass(frozen=True)
class RobotNeeds:
    """What a run asks of the robot's side beyond a ROS robot's topics and actions."""

    instances: bool  # the simulated encoder or VLM reads the instance masks
    services: bool  # the simulator-only services (simulated sensors, or a grade)


def robot_needs(config: ClueConfig, task: Task | None) -> RobotNeeds:
    sim = config.encoder.name == "sim" or vlm_is_sim(config.vlm.spec)
    return RobotNeeds(instances=sim, services=sim or task is not None)


def robot_episode(instruction: str, scene: Scene | None, *, config: ClueConfig,
                  policy: Policy | None = None, task: Task | None = None,
                  log_path: Path | None = None,
                  on_step: Callable[[StepRecord], None] | None = None,
                  view: EpisodeView | None = None, prior_map: Path | None = None,
                  operator: Callable[[str], tuple[bool, str]] | None = None) -> EpisodeRun:
    """Run ``instruction`` on the robot at ``config.robot.url``; grade it when ``task``
    gives a success condition. ``scene`` is the served simulator's scene (needed by
    the simulated encoder and VLM, and to grade); None for a real robot. The robot's
    failures end the episode as recorded failures (``end_reason`` "robot error")."""
    needs = robot_needs(config, task)
    if needs.services and scene is None:
        raise RobotError("the simulated encoder and VLM, and grading a task, run only on "
                         "the served simulator and need its scene (--env ENV or --task); "
                         "on a real robot use a real encoder and VLM (--clip DIR --vlm SPEC)")
    policy = policy or make_policy(config)
    robot = make_robot(config, with_instances=needs.instances, operator=operator)
    services = SimServices(robot, scene) if needs.services and scene is not None else None
    fields = setup_fields(scene, task, config) | {"robot": config.robot.url}
    if prior_map is not None:
        fields["prior_map"] = str(prior_map)
    log = EpisodeLog(log_path, fields) if log_path is not None else None
    truth = services.truth if services is not None else None
    lmap = _map(config, scene, truth, None, prior_map)
    result = EpisodeResult(task=instruction, policy=policy.name)
    try:
        try:
            robot.connect()
            if services is not None:
                start = services.reset(config.seed, task.robot_start if task else None)
                lmap = _map(config, scene, services.truth, start.max_depth, prior_map)
                person = start.pose
            else:
                person = robot.pose()
        except RobotError as e:
            rec = StepRecorder(result, log)
            rec.start(budget=config.episode.budget)
            result.error, result.end_reason = f"robot failed: {e}", "robot error"
            rec.end()
            return _finish(result, None, scene, lmap, log, log_path)
        vlm = make_vlm(config, services.truth if services is not None else None)
        if services is not None and vlm_is_sim(config.vlm.spec):
            vlm = ServedSimVLM(vlm, services)
        episode = Episode(instruction, robot, lmap, policy, vlm, config.episode, log=log,
                          on_step=on_step, grounding=config.grounding, view=view)
        try:
            result = episode.run()
        except RobotError as e:  # outside a step (the first look-around): still recorded
            result = episode.result
            result.error, result.end_reason = f"robot failed: {e}", "robot error"
            episode.recorder.end()
        g = None
        if task is not None and services is not None:
            try:
                services.refresh()
                g = grade(task, services.truth, result.answered, result.answer_points,
                          person_xy=(person.x, person.y), held=result.answer_held,
                          regions=result.answer_regions)
            except RobotError as e:
                if result.error is None:
                    result.error, result.end_reason = f"robot failed: {e}", "robot error"
        return _finish(result, g, scene, lmap, log, log_path)
    finally:
        robot.close()
        if log is not None:
            log.close()
        if view is not None:
            view.close()


def _map(config: ClueConfig, scene: Scene | None, truth: GroundTruth | None,
         max_depth: float | None, prior_map: Path | None) -> LanguageMap:
    """The episode's map: empty, or ``prior_map`` read with the episode's encoder."""
    if prior_map is not None:
        return prior_language_map(prior_map, truth, config)
    return make_map(None, config, truth=truth, max_depth=max_depth,
                    grid_resolution=scene.grid_resolution if scene is not None else None)


def _finish(result: EpisodeResult, g: Grade | None, scene: Scene | None, lmap: LanguageMap,
            log: EpisodeLog | None, log_path: Path | None) -> EpisodeRun:
    run = EpisodeRun(result=result, grade=g, scene=scene, grid=lmap.grid(), log_path=log_path)
    if log is not None:
        write_picture(run, log)
        if g is not None:  # the grade stays the log's last line
            log.write({"type": "grade", "success": g.success, "reason": g.reason,
                       "resolved": g.resolved})
    return run
