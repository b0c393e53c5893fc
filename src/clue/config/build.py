"""Build the parts of a run from one :class:`~clue.config.ClueConfig`: the encoder, the
map, the policy and the VLM. Episodes (:func:`clue.app.run.run_episode`, also from a prior map
with ``clue run --map``), the baselines, ``clue map build`` (survey and recordings) and
the benchmarks all build through these functions, so a map built by ``clue map build`` is
the map an episode would build with the same config. LLM and VLM specs (record/replay
included) are parsed in one place, :mod:`clue.config.specs`; these functions add the
config's client options.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from clue.config.tree import ClueConfig, ConfigError, to_dict

if TYPE_CHECKING:
    from collections.abc import Callable

    from clue.llm.base import LLM
    from clue.mapping.encoders.base import Encoder
    from clue.mapping.language_map import LanguageMap, MapConfig
    from clue.policy.base import Policy
    from clue.robot.rosbridge import RosbridgeRobot
    from clue.vlm.base import VLM
    from clue.world.sim import SimWorld
    from clue.world.truth import GroundTruth


def make_encoder(config: ClueConfig, truth: GroundTruth | None = None) -> Encoder:
    """``encoder.name`` with its weights folder ``encoder.path``; the simulated encoder
    reads ``truth`` and draws its noise from ``config.seed``. A folder or backend that
    cannot be loaded is a :class:`~clue.config.ConfigError`."""
    from clue.mapping.encoders import make_encoder as backend

    enc = config.encoder
    if enc.name == "sim":
        return backend("sim", truth=truth, seed=config.seed)
    try:
        return backend(enc.name, **encoder_options(config))
    except (FileNotFoundError, ImportError, ValueError) as e:
        # A folder that holds no such model, or a backend that is not installed: the
        # config named them, so every command reports it as a config error (one line)
        # rather than a traceback from deep inside an episode or a map build.
        raise ConfigError(f"encoder {enc.name!r} (encoder.path {enc.path}): "
                          f"{' '.join(str(e).split())}") from None


def encoder_options(config: ClueConfig) -> dict[str, Any]:
    """The constructor options ``encoder.*`` gives a real encoder: its weights folder as
    an absolute path (a map file records it, so that the map is queried from anywhere),
    device, dtype and batch, and for ``clip`` the cell size."""
    from pathlib import Path

    enc = config.encoder
    opts: dict[str, Any] = {"device": enc.device, "dtype": enc.dtype, "batch": enc.batch}
    if enc.path is not None:
        opts["path"] = str(Path(enc.path).expanduser().resolve())
    if enc.name == "clip":
        opts["cell"] = enc.cell
    return opts


def encoder_runtime(config: ClueConfig) -> dict[str, Any]:
    """What ``encoder.*`` says of where a saved map's model-backed encoder runs here
    (:meth:`~clue.mapping.language_map.LanguageMap.load`'s ``runtime``): device, dtype,
    batch, and the weights folder when ``encoder.path`` is set (the map was built
    elsewhere, or from another folder)."""
    opts = encoder_options(config)
    if config.encoder.path is None:
        opts.pop("path", None)
    opts.pop("cell", None)  # how the map's features were made, not where it runs
    return opts


def make_map(world: SimWorld | None, config: ClueConfig, encoder: Encoder | None = None,
             *, truth: GroundTruth | None = None, max_depth: float | None = None,
             grid_resolution: float | None = None) -> LanguageMap:
    """An empty map with the ``map`` settings and the whole config in its header.

    For a simulated robot (``world``), unset ``max_depth`` / ``grid_resolution`` are the
    camera's range and the scene's grid resolution, so a recording of a simulated survey
    fused with its ``world`` is the map the survey fuses live. Without a world they are
    ``max_depth`` and ``grid_resolution`` when given (a served simulator's camera and
    scene), else :class:`MapConfig`'s defaults (a real robot or recording), and the
    simulated encoder needs ``truth`` (a served simulator's scene). ``encoder`` is built
    from the config unless given (a command may load it first, to fail before the survey)."""
    from clue.mapping.language_map import LanguageMap

    if world is None:
        if encoder is None and config.encoder.name == "sim" and truth is None:
            # The simulated encoder reads the scene's instance masks and appearances; with
            # no world it could only encode text, and the first frame would fail.
            raise ValueError("the simulated encoder needs the simulated scene it encodes")
        given = {"max_depth": max_depth, "grid_resolution": grid_resolution}
        map_config = config.map.resolved(**{k: v for k, v in given.items() if v is not None})
        encoder = encoder or make_encoder(config, truth)
    else:
        assert world.camera_config.max_depth is not None
        map_config = config.map.resolved(max_depth=world.camera_config.max_depth,
                                         grid_resolution=world.scene.grid_resolution)
        _check_grid_size(world, map_config)
        encoder = encoder or make_encoder(config, world.truth)
    lmap = LanguageMap(encoder, map_config)
    lmap.settings = to_dict(config)
    return lmap


def _check_grid_size(world: SimWorld, map_config: MapConfig) -> None:
    """Refuse, before anything is allocated, a grid over the scene that would not fit
    (:data:`clue.mapping.occupancy.MAX_GRID_BYTES`), naming the keys to change."""
    from clue.mapping.occupancy import MAX_GRID_BYTES, grid_bytes

    x0, y0, x1, y1 = world.scene.bounds
    res = map_config.grid_resolution
    assert res is not None
    margin = 2 * (map_config.robot_radius + 1.0)  # the grid's own margin round the rays
    need = grid_bytes(x1 - x0 + margin, y1 - y0 + margin, res, map_config.robot_height,
                      map_config.floor_max)
    if need > MAX_GRID_BYTES:
        raise ConfigError(f"map.grid_resolution={res:g}: the occupancy grid of "
                          f"{world.scene.name} ({x1 - x0:.0f} x {y1 - y0:.0f} m) would take "
                          f"{need / 1e9:.3g} GB, at most {MAX_GRID_BYTES / 1e9:g} GB: raise "
                          "map.grid_resolution (or lower map.robot_height, fewer height "
                          "slices)")


def client_options(config: ClueConfig, part: str) -> dict[str, Any]:
    """The server-client options of the ``llm`` or ``vlm`` section."""
    section = config.llm if part == "llm" else config.vlm
    opts: dict[str, Any] = {"timeout_s": section.timeout_s, "max_tries": section.max_tries}
    if part == "llm" and config.llm.temperature is not None:
        opts["temperature"] = config.llm.temperature
    return opts


def make_policy(config: ClueConfig, instructions: list[str] | None = None) -> Policy:
    """``llm.spec`` ``rule`` (the offline policy) or an LLM policy on that spec.
    ``instructions`` makes it the Oracle variant; ``llm.tour_hint=False`` the ablation."""
    spec = config.llm.spec
    if spec == "rule":
        from clue.policy.rule import RulePolicy

        rp = RulePolicy()
        rp.instructions = instructions
        return rp
    from clue.policy.llm_policy import LLMPolicy
    from clue.policy.prompts import PromptConfig

    text = "\n".join(f"{i}. {s}" for i, s in enumerate(instructions, 1)) if instructions else None
    return LLMPolicy(make_llm(config),
                     config=PromptConfig(tour_hint=config.llm.tour_hint, instructions=text))


def make_llm(config: ClueConfig) -> LLM:
    """The LLM backend of ``llm.spec`` (not ``rule``, which is a policy) with the
    section's client options (the offline backends ignore them)."""
    from clue.config.specs import make_llm as backend

    return backend(config.llm.spec, **client_options(config, "llm"))


def make_vlm(config: ClueConfig, truth: GroundTruth | None = None) -> VLM:
    """``vlm.spec``: the simulated VLM answers from ``truth``; a server gets the
    section's client options. The spec is parsed by :func:`clue.config.specs.make_vlm`
    (record/replay wrappers included); :func:`~clue.config.specs.vlm_is_sim` says whether
    it is the simulated VLM (``sim``, ``record:sim:FILE``), which takes no client options."""
    from clue.config.specs import make_vlm as backend
    from clue.config.specs import vlm_is_sim

    spec = config.vlm.spec
    if vlm_is_sim(spec):
        return backend(spec, truth=truth)
    return backend(spec, truth=truth, **client_options(config, "vlm"))


def make_robot(config: ClueConfig, *, with_instances: bool = False,
               operator: Callable[[str], tuple[bool, str]] | None = None) -> RosbridgeRobot:
    """The robot ``robot.kind`` names when it is not the in-process simulator (which an
    episode builds with its world): ``rosbridge``, a ROS robot or a served simulator at
    ``robot.url``, not yet connected. ``with_instances`` also reads a served simulator's
    instance masks (for the simulated encoder and VLM); ``operator`` does grasps and
    places when ``robot.operator`` is set."""
    if config.robot.kind != "rosbridge":
        raise ConfigError(f"robot.kind {config.robot.kind!r}: the simulated robot is built "
                          "with its simulated world (clue run without --robot)")
    from clue.robot.rosbridge import RosbridgeRobot

    return RosbridgeRobot(config.robot, with_instances=with_instances, operator=operator)
