"""Assemble and run one episode in simulation: world, robot, map, policy, VLM, grading.

This is the one place that wires the parts together; ``clue run``, ``clue demo`` and
the benchmark all call :func:`run_episode`. On a real robot the same
:class:`~clue.episode.Episode` runs with a real ``Robot``, encoder and VLM instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from clue.bench.starts import episode_start
from clue.bench.tasks import Grade, Task, grade
from clue.config import ClueConfig, to_dict
from clue.episode import Episode, EpisodeResult, StepRecord
from clue.episode_log import EpisodeLog, asset_name
from clue.factory import make_encoder, make_map, make_policy, make_vlm
from clue.mapping.language_map import LanguageMap, MapEncoderError, MapFileError
from clue.planning.grid import Grid2D
from clue.policy.base import Policy
from clue.robot.sim import SimRobot
from clue.world.scene import Scene, resolve_scene
from clue.world.sim import SimWorld

if TYPE_CHECKING:
    from collections.abc import Callable

    from clue.viz.base import EpisodeView


@dataclass
class EpisodeRun:
    """An episode's result with what is needed to grade and draw it."""

    result: EpisodeResult
    grade: Grade | None
    scene: Scene
    grid: Grid2D  # the robot's own occupancy map at the end
    log_path: Path | None


def prior_language_map(path: Path, world: SimWorld, config: ClueConfig) -> LanguageMap:
    """A saved map as an episode's M0 (``clue run --map``), read with the encoder the
    factory builds for the episode's own frames (``encoder.*`` and ``seed`` of
    ``config``): a map is read in the feature space it was built in, so it must have been
    built with that kind of encoder (``clue map build ENV``, also from a recording of ENV,
    for the simulated one). Its fusion settings (voxel size, grid) are the file's: voxels
    already fused cannot be re-fused at another size, so ``map.*`` does not apply."""
    try:
        return LanguageMap.load(path, encoder=make_encoder(config, world.truth))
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
    ``config`` says what to build (:mod:`clue.factory`): its ``seed`` > 0 jitters the
    start pose and reseeds the simulated encoder's noise; ``policy`` replaces the one
    ``llm`` names. ``view`` shows the episode live (it is closed at the end); with
    ``log_path`` the log ends with the top-down picture beside it, so ``clue report``
    needs nothing else. ``prior_map`` starts the episode from a saved map instead of an
    empty one (:func:`prior_language_map`); its path is in the log's start record."""
    config = config or ClueConfig()
    seed = config.seed
    scene = task.scene() if task is not None else (
        env if isinstance(env, Scene) else resolve_scene(env))
    policy = policy or make_policy(config)
    with SimWorld(scene) as world:
        robot_start = episode_start(world, seed)
        robot = SimRobot(world, start=robot_start)
        lmap = make_map(world, config) if prior_map is None else \
            prior_language_map(prior_map, world, config)
        vlm_backend = make_vlm(config, world.truth)
        fields = setup_fields(scene, task, config)
        if prior_map is not None:
            fields["prior_map"] = str(prior_map)
        log = EpisodeLog(log_path, fields) if log_path is not None else None
        try:
            episode = Episode(instruction, robot, lmap, policy, vlm_backend,
                              config.episode, log=log, on_step=on_step,
                              grounding=config.grounding, view=view)
            result = episode.run()
            g = None
            if task is not None:
                start = robot_start.x, robot_start.y  # where the person waits
                g = grade(task, world.truth, result.answered, result.answer_points,
                          person_xy=start, held=result.answer_held)
            run = EpisodeRun(result=result, grade=g, scene=scene, grid=lmap.grid(),
                             log_path=log_path)
            if log is not None:
                write_picture(run, log)
                if g is not None:  # the grade stays the log's last line
                    log.write({"type": "grade", "success": g.success, "reason": g.reason,
                               "resolved": g.resolved})
        finally:
            if log is not None:
                log.close()
            if view is not None:
                view.close()
        return run


def setup_fields(scene: Scene, task: Task | None, config: ClueConfig) -> dict[str, object]:
    """What the episode was run on, for the log's ``start`` record (the report's header):
    the scene, the task and the whole effective config."""
    return {"env": scene.name, "task_id": task.id if task else None,
            "task_type": task.type if task else None, "seed": config.seed,
            "vlm": config.vlm.spec, "config": to_dict(config)}


def write_picture(run: EpisodeRun, log: EpisodeLog) -> None:
    """The top-down picture beside the log, named in a ``picture`` record."""
    from clue.episode_plot import save_episode_plot

    log.assets.mkdir(parents=True, exist_ok=True)
    save_episode_plot(run, log.assets / "topdown.png")
    log.write({"type": "picture", "topdown": asset_name(log.path, "topdown.png")})
