"""Which viewer backend to load: a backend imports its viewer library only when chosen,
and a missing one is a :class:`ViewerError` that says what to install."""

from __future__ import annotations

from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from clue.episode.recorder import EpisodeView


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
