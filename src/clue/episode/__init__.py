"""Running one episode (Algorithm 1): the loop, its executor and its recorder.

- :mod:`~clue.episode.loop`: :class:`Episode`, the closed loop.
- :mod:`~clue.episode.executor`: the grounding check and the behaviours.
- :mod:`~clue.episode.recorder`: step records, totals and the crash-safe log.
"""

from clue.episode.executor import EpisodeConfig, Executor
from clue.episode.loop import Episode
from clue.episode.recorder import EpisodeResult, StepRecord, StepRecorder

__all__ = ["Episode", "EpisodeConfig", "EpisodeResult", "Executor", "StepRecord",
           "StepRecorder"]
