"""Assemble and run one episode in simulation: world, robot, map, policy, VLM, grading.

This is the one place that wires the parts together; ``clue run``, ``clue demo`` and
the benchmark all call :func:`run_episode`. On a real robot the same
:class:`~clue.episode.Episode` runs with a real ``Robot``, encoder and VLM instead.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clue.bench.starts import episode_start
from clue.bench.tasks import Grade, Task, grade
from clue.episode import Episode, EpisodeConfig, EpisodeResult, StepRecord
from clue.episode_log import EpisodeLog, asset_name
from clue.mapping.encoders.sim import SimEncoder
from clue.mapping.language_map import LanguageMap, MapConfig, MapEncoderError, MapFileError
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


def make_policy(llm: str = "rule", instructions: list[str] | None = None,
                tour_hint: bool = True, client: dict[str, Any] | None = None) -> Policy:
    """``rule`` (the offline policy) or any LLM spec of :func:`clue.llm.factory.make_llm`.
    ``instructions`` makes it the Oracle variant; ``tour_hint=False`` the ablation;
    ``client`` are server-client options (``timeout_s``, ``max_tries``)."""
    if llm == "rule":
        from clue.policy.rule import RulePolicy

        rp = RulePolicy()
        rp.instructions = instructions
        return rp
    from clue.llm.factory import make_llm
    from clue.policy.llm_policy import LLMPolicy
    from clue.policy.prompts import PromptConfig

    text = "\n".join(f"{i}. {s}" for i, s in enumerate(instructions, 1)) if instructions else None
    return LLMPolicy(make_llm(llm, **(client or {})),
                     config=PromptConfig(tour_hint=tour_hint, instructions=text))


def sim_language_map(world: SimWorld, seed: int = 0) -> LanguageMap:
    """An empty map for a simulated robot: the simulated encoder, the scene's grid
    resolution and the camera's range."""
    assert world.camera_config.max_depth is not None
    return LanguageMap(SimEncoder(world.truth, seed=seed),
                       MapConfig(grid_resolution=world.scene.grid_resolution,
                                 max_depth=world.camera_config.max_depth))


def prior_language_map(path: Path, world: SimWorld, seed: int = 0) -> LanguageMap:
    """A saved map as an episode's M0 (``clue run --map``): read with the simulated
    encoder that encodes the episode's own frames, so it must have been built with it
    (``clue map build ENV``, also from a recording of ENV); its settings are the file's."""
    try:
        return LanguageMap.load(path, encoder=SimEncoder(world.truth, seed=seed))
    except MapEncoderError as e:
        raise MapEncoderError(f"--map {e}; a simulated episode needs a map built with the "
                              "simulated encoder: clue map build ENV [--tum DIR | --rosbag "
                              "BAG]") from None
    except MapFileError as e:
        raise MapFileError(f"--map {e}") from None


def run_episode(instruction: str, env: str | Scene, *, policy: Policy | None = None,
                llm: str = "rule", vlm: str = "sim", budget: int = 20,
                task: Task | None = None, log_path: Path | None = None,
                on_step: Callable[[StepRecord], None] | None = None,
                seed: int = 0, view: EpisodeView | None = None,
                client: dict[str, Any] | None = None,
                prior_map: Path | None = None) -> EpisodeRun:
    """Run ``instruction`` in ``env``; grade it when ``task`` gives a success condition.
    ``seed`` > 0 jitters the start pose and reseeds the simulated encoder's noise;
    ``client`` goes to the LLM and VLM server clients (``timeout_s``, ``max_tries``).
    ``view`` shows the episode live (it is closed at the end); with ``log_path`` the log
    ends with the top-down picture beside it, so ``clue report`` needs nothing else.
    ``prior_map`` starts the episode from a saved map instead of an empty one."""
    from clue.llm.factory import make_vlm, vlm_is_sim

    scene = task.scene() if task is not None else (
        env if isinstance(env, Scene) else resolve_scene(env))
    policy = policy or make_policy(llm, client=client)
    with SimWorld(scene) as world:
        robot_start = episode_start(world, seed)
        robot = SimRobot(world, start=robot_start)
        lmap = sim_language_map(world, seed=seed) if prior_map is None else \
            prior_language_map(prior_map, world, seed)
        vlm_backend = make_vlm(vlm, truth=world.truth,
                               **((client or {}) if not vlm_is_sim(vlm) else {}))
        fields = setup_fields(scene, task, seed, vlm)
        if prior_map is not None:
            fields["prior_map"] = str(prior_map)
        log = EpisodeLog(log_path, fields) if log_path is not None else None
        try:
            episode = Episode(instruction, robot, lmap, policy, vlm_backend,
                              EpisodeConfig(budget=budget), log=log, on_step=on_step,
                              view=view)
            result = episode.run()
            g = None
            if task is not None:
                start = robot_start.x, robot_start.y  # where the person waits
                g = grade(task, world.truth, result.answered, result.answer_points,
                          person_xy=start)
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


def setup_fields(scene: Scene, task: Task | None, seed: int, vlm: str) -> dict[str, object]:
    """What the episode was run on, for the log's ``start`` record (the report's header)."""
    return {"env": scene.name, "task_id": task.id if task else None,
            "task_type": task.type if task else None, "seed": seed, "vlm": vlm}


def write_picture(run: EpisodeRun, log: EpisodeLog) -> None:
    """The top-down picture beside the log, named in a ``picture`` record."""
    from clue.episode_plot import save_episode_plot

    log.assets.mkdir(parents=True, exist_ok=True)
    save_episode_plot(run, log.assets / "topdown.png")
    log.write({"type": "picture", "topdown": asset_name(log.path, "topdown.png")})
