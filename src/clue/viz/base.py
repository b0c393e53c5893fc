"""What an episode shows a live viewer, step by step.

The episode's :class:`~clue.episode.recorder.StepRecorder` calls these as things happen;
a backend (:class:`~clue.viz.rerun_view.RerunEpisodeView`) draws them. Nothing here
imports a viewer library: a backend loads its own only when it is chosen.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from clue.episode.recorder import StepRecord
    from clue.grounding import GroundingResult
    from clue.grounding.to_graph import GraphBuilder
    from clue.types import Frame
    from clue.vlm.base import Inspection


class EpisodeView(Protocol):
    """A live view of one episode. ``start`` comes first, ``close`` last; in between the
    frames, groundings and inspections of a step come before that step's ``step``."""

    def start(self, task: str, builder: GraphBuilder) -> None:
        """The episode begins; ``builder`` holds the map and graph that later calls show."""

    def frames(self, frames: Sequence[Frame]) -> None:
        """Camera frames a behaviour captured (the robot moved, looked, grasped)."""

    def grounding(self, result: GroundingResult) -> None:
        """A query was grounded: relevancy per voxel, candidates, viewpoints, tour."""

    def inspection(self, frame: Frame, marker: tuple[float, float] | None,
                   question: str, reply: Inspection) -> None:
        """The VLM was shown ``frame`` with a marker at ``marker`` and replied."""

    def step(self, record: StepRecord) -> None:
        """Step ``record.step`` is over: show the state it left."""

    def close(self) -> None:
        """The episode ended (or raised): flush and release the viewer."""


class ViewerError(RuntimeError):
    """A viewer was asked for that cannot be used here (its package is not installed)."""


def rerun_backend() -> ModuleType:
    """:mod:`clue.viz.rerun_view`, imported now (it imports ``rerun``), or a
    :class:`ViewerError` saying how to install the optional ``rerun-sdk``."""
    import importlib

    try:
        return importlib.import_module("clue.viz.rerun_view")
    except ImportError as e:
        if (e.name or "").split(".")[0] in ("rerun", "rerun_bindings"):
            raise ViewerError("--rerun needs the optional rerun-sdk: "
                              "pip install 'clue[rerun]'") from None
        raise


def rerun_episode_view(path: Path | None, spawn: bool = False) -> EpisodeView:
    """A Rerun recording of an episode, to ``path`` and/or a spawned viewer."""
    view: EpisodeView = rerun_backend().RerunEpisodeView(path, spawn=spawn)
    return view
