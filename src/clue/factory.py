"""Build the parts of a run from one :class:`~clue.config.ClueConfig`: the encoder, the
map, the policy and the VLM. Episodes (:func:`clue.run.run_episode`), the baselines,
``clue map build`` and the benchmarks all build through these functions, so a map built
by ``clue map build`` is the map an episode would build with the same config.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from clue.config import ClueConfig, to_dict

if TYPE_CHECKING:
    from clue.llm.base import LLM
    from clue.mapping.encoders.base import Encoder
    from clue.mapping.language_map import LanguageMap
    from clue.policy.base import Policy
    from clue.vlm.base import VLM
    from clue.world.sim import SimWorld
    from clue.world.truth import GroundTruth


def make_encoder(config: ClueConfig, truth: GroundTruth | None = None) -> Encoder:
    """``encoder.name`` with its weights folder ``encoder.path``; the simulated encoder
    reads ``truth`` and draws its noise from ``config.seed``."""
    from clue.mapping.encoders import make_encoder as backend

    enc = config.encoder
    if enc.name == "sim":
        return backend("sim", truth=truth, seed=config.seed)
    return backend(enc.name, path=enc.path)


def make_map(world: SimWorld, config: ClueConfig, encoder: Encoder | None = None
             ) -> LanguageMap:
    """An empty map for a simulated robot: ``map`` settings, with the camera's range and
    the scene's grid resolution where they are unset; ``encoder`` is built from the
    config unless given (a command may load it first, to fail before the survey)."""
    from clue.mapping.language_map import LanguageMap

    assert world.camera_config.max_depth is not None
    lmap = LanguageMap(encoder or make_encoder(config, world.truth),
                       config.map.resolved(max_depth=world.camera_config.max_depth,
                                           grid_resolution=world.scene.grid_resolution))
    lmap.settings = to_dict(config)
    return lmap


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
    from clue.llm.factory import make_llm as backend

    return backend(config.llm.spec, **client_options(config, "llm"))


def make_vlm(config: ClueConfig, truth: GroundTruth | None = None) -> VLM:
    """``vlm.spec``: the simulated VLM answers from ``truth``; a server gets the
    section's client options."""
    from clue.llm.factory import make_vlm as backend

    spec = config.vlm.spec
    if spec.strip() == "sim":
        return backend(spec, truth=truth)
    return backend(spec, truth=truth, **client_options(config, "vlm"))
