"""Assemble and run one episode in simulation: world, robot, map, VLM, method, grading.

This is the one place that wires the parts of a simulated run together; ``clue run``,
``clue demo`` and the benchmark's methods (:mod:`clue.app.methods`) all go through
:func:`simulated_run`: CLUE's loop with :func:`run_episode`, the DAAAM-style baseline
with its own survey. On a real robot the same :class:`~clue.episode.Episode` runs with a
real ``Robot``, encoder and VLM instead.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from clue.bench.tasks import EpisodeRun, Task, grade
from clue.config import ClueConfig, to_dict
from clue.config.build import make_encoder, make_map, make_policy, make_vlm
from clue.episode import Episode, EpisodeResult, StepRecord
from clue.episode.log import EpisodeLog, asset_name
from clue.episode.recorder import EpisodeInterrupted
from clue.mapping.language_map import LanguageMap, MapEncoderError, MapFileError
from clue.policy.base import Policy
from clue.robot.sim import SimRobot
from clue.types import Pose2D
from clue.vlm.base import VLM
from clue.world.scene import Scene, resolve_scene
from clue.world.sim import SimWorld
from clue.world.starts import episode_start

if TYPE_CHECKING:
    from clue.episode.recorder import EpisodeView
    from clue.world.truth import GroundTruth


@dataclass
class Simulation:
    """The parts of one simulated run, built from its config: what a method acts with."""

    scene: Scene
    world: SimWorld
    start: Pose2D  # where the robot begins, and where the person waits
    robot: SimRobot
    lmap: LanguageMap
    vlm: VLM
    log: EpisodeLog | None


@contextmanager
def simulated_run(scene: Scene, task: Task | None, config: ClueConfig,
                  log_path: Path | None, prior_map: Path | None = None
                  ) -> Iterator[Simulation]:
    """The world of ``scene`` with the robot at the start of ``config.seed`` (seed > 0
    jitters it), the map (empty, or ``prior_map``: :func:`prior_language_map`), the VLM
    and the episode's log, whose start record says what the run was built from. The log
    is closed when the block ends, raising or not."""
    with SimWorld(scene) as world:
        start = episode_start(world, config.seed)
        robot = SimRobot(world, start=start)
        lmap = make_map(world, config) if prior_map is None else \
            prior_language_map(prior_map, world.truth, config)
        vlm = make_vlm(config, world.truth)
        fields = setup_fields(scene, task, config)
        if prior_map is not None:
            fields["prior_map"] = str(prior_map)
        log = EpisodeLog(log_path, fields) if log_path is not None else None
        try:
            yield Simulation(scene, world, start, robot, lmap, vlm, log)
        finally:
            if log is not None:
                log.close()


def finish(sim: Simulation, task: Task | None, result: EpisodeResult,
           log_path: Path | None) -> EpisodeRun:
    """Grade ``result`` when ``task`` gives a success condition (the person waits at the
    start) and end the log with the top-down picture and the grade, so that ``clue
    report`` needs nothing else."""
    g = None
    if task is not None:
        g = grade(task, sim.world.truth, result.answered, result.answer_points,
                  person_xy=(sim.start.x, sim.start.y), held=result.answer_held,
                  regions=result.answer_regions)
    run = EpisodeRun(result=result, grade=g, scene=sim.scene, grid=sim.lmap.grid(),
                     log_path=log_path)
    if sim.log is not None:
        write_picture(run, sim.log)
        if g is not None:  # the grade stays the log's last line
            sim.log.write({"type": "grade", "success": g.success, "reason": g.reason,
                           "resolved": g.resolved})
    return run


def prior_language_map(path: Path, truth: GroundTruth | None, config: ClueConfig
                       ) -> LanguageMap:
    """A saved map as an episode's M0 (``clue run --map``), read with the encoder the
    factory builds for the episode's own frames (``encoder.*`` and ``seed`` of
    ``config``): a map is read in the feature space it was built in, so it must have been
    built with that kind of encoder (``clue map build ENV``, also from a recording of ENV,
    for the simulated one). Its fusion settings (voxel size, grid) are the file's: voxels
    already fused cannot be re-fused at another size, so ``map.*`` does not apply."""
    try:
        return LanguageMap.load(path, encoder=make_encoder(config, truth))
    except MapEncoderError as e:
        how = ("a simulated episode needs a map built with the simulated encoder: clue map "
               "build ENV [--tum DIR | --rosbag BAG]" if config.encoder.name == "sim" else
               f"build the map with the {config.encoder.name!r} encoder of this config")
        raise MapEncoderError(f"--map {e}; {how}, or run the episode with the map's "
                              "encoder (--set encoder.name=NAME --set encoder.path=DIR)"
                              ) from None
    except MapFileError as e:
        raise MapFileError(f"--map {e}") from None


def run_episode(instruction: str, env: str | Scene, *, config: ClueConfig | None = None,
                policy: Policy | None = None, task: Task | None = None,
                log_path: Path | None = None,
                on_step: Callable[[StepRecord], None] | None = None,
                view: EpisodeView | None = None,
                prior_map: Path | None = None) -> EpisodeRun:
    """Run ``instruction`` in ``env``; grade it when ``task`` gives a success condition.
    ``config`` says what to build (:mod:`clue.config.build`): its ``seed`` > 0 jitters
    the start pose and reseeds the simulated encoder's noise; ``policy`` replaces the one
    ``llm`` names. ``view`` shows the episode live (it is closed at the end); with
    ``log_path`` the log ends with the top-down picture beside it. ``prior_map`` starts
    the episode from a saved map instead of an empty one (:func:`prior_language_map`);
    its path is in the log's start record. Ctrl-C ends the episode as a recorded
    interruption: :class:`~clue.episode.recorder.EpisodeInterrupted` is raised with the
    run (log, picture and grade written) in its ``run``."""
    config = config or ClueConfig()
    scene = task.scene() if task is not None else (
        env if isinstance(env, Scene) else resolve_scene(env))
    policy = policy or make_policy(config)
    try:
        with simulated_run(scene, task, config, log_path, prior_map) as sim:
            episode = Episode(instruction, sim.robot, sim.lmap, policy, sim.vlm,
                              config.episode, log=sim.log, on_step=on_step,
                              grounding=config.grounding, view=view)
            try:
                result = episode.run()
            except EpisodeInterrupted as stop:  # Ctrl-C: the picture and grade too
                stop.run = finish(sim, task, stop.result, log_path)
                raise
            return finish(sim, task, result, log_path)
    finally:
        if view is not None:
            view.close()


def setup_fields(scene: Scene | None, task: Task | None, config: ClueConfig
                 ) -> dict[str, object]:
    """What the episode was run on, for the log's ``start`` record (the report's header):
    the scene (None: a real robot's surroundings), the task and the whole effective config."""
    return {"env": scene.name if scene is not None else None,
            "task_id": task.id if task else None,
            "task_type": task.type if task else None, "seed": config.seed,
            "vlm": config.vlm.spec, "config": to_dict(config)}


def write_picture(run: EpisodeRun, log: EpisodeLog) -> None:
    """The top-down picture beside the log, named in a ``picture`` record."""
    from clue.viz.episode_plot import save_episode_plot

    log.assets.mkdir(parents=True, exist_ok=True)
    save_episode_plot(run.result, run.scene, run.grid, run.outcome, log.assets / "topdown.png")
    log.write({"type": "picture", "topdown": asset_name(log.path, "topdown.png")})
