"""The episode's record: one :class:`StepRecord` per action, the running totals of
:class:`EpisodeResult`, and the crash-safe JSONL log they are written to.

Every runner (CLUE's loop, the DAAAM-style baseline) records through
:class:`StepRecorder`, so the log, the live trace and the benchmark's columns mean the
same thing whichever method produced them. It is also where a live viewer, an
:class:`EpisodeView`, hears of frames, groundings and inspections (a backend such as
:class:`clue.viz.rerun_view.RerunEpisodeView`, loaded only when chosen through
:func:`clue.viz.viewer.rerun_episode_view`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from clue.episode.log import EpisodeLog
from clue.llm.base import Usage
from clue.types import Frame, Outcome

if TYPE_CHECKING:
    from clue.episode.state import EpisodeState
    from clue.grounding import GroundingResult
    from clue.vlm.base import Inspection


class EpisodeView(Protocol):
    """A live view of one episode. ``start`` comes first, ``close`` last; in between the
    frames, groundings and inspections of a step come before that step's ``step``."""

    def start(self, task: str, state: EpisodeState) -> None:
        """The episode begins; ``state`` holds the map and graph that later calls show."""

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


@dataclass
class StepRecord:
    step: int
    observation: str
    action: str
    rejected: bool
    result: str
    hypothesis: dict[str, Any]
    prompt: list[dict[str, str]]
    reply: str
    notes: list[str]
    llm_calls: int
    llm_usage: dict[str, Any]
    vlm_usage: dict[str, Any] | None
    behaviour_s: float
    robot_xy: tuple[float, float]
    wall_s: float
    # An inspect step's question, the VLM's reply, the marker and the camera image
    # (a file name beside the log, when there is a log): what the report shows.
    inspection: dict[str, Any] | None = None


@dataclass
class EpisodeResult:
    task: str
    policy: str
    answered: bool = False
    answer_text: str = ""
    answer_nodes: list[str] = field(default_factory=list)
    # x, y[, z] of each answered node (z: where the robot looked at it), whether the
    # robot held it when it answered, and whether it is a region (a place, a door, a
    # viewpoint: where, not what)
    answer_points: list[tuple[float, ...]] = field(default_factory=list)
    answer_held: list[bool] = field(default_factory=list)
    answer_regions: list[bool] = field(default_factory=list)
    actions: int = 0
    behaviour_time_s: float = 0.0
    model_time_s: float = 0.0
    wall_time_s: float = 0.0
    llm_calls: int = 0
    llm_tokens: int = 0
    llm_prompt_tokens: int = 0
    llm_completion_tokens: int = 0
    llm_tokens_estimated: bool = False
    vlm_calls: int = 0
    vlm_tokens: int = 0
    vlm_prompt_tokens: int = 0
    vlm_completion_tokens: int = 0
    vlm_tokens_estimated: bool = False
    error: str | None = None
    end_reason: str = ""
    trajectory: list[tuple[float, float]] = field(default_factory=list)
    inspected: list[str] = field(default_factory=list)
    final_hypothesis: dict[str, Any] = field(default_factory=dict)
    final_graph: dict[str, Any] = field(default_factory=dict)
    steps: list[StepRecord] = field(default_factory=list)

    @property
    def time_s(self) -> float:
        """The paper's "Time": behaviours plus waiting for models."""
        return self.behaviour_time_s + self.model_time_s

    def summary(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("steps")
        d["time_s"] = self.time_s
        return d


class EpisodeInterrupted(KeyboardInterrupt):
    """Ctrl-C ended an episode, whose end record is written: ``result`` is what it got
    to; ``run`` is set by the runner once it has added the picture and grade (a
    KeyboardInterrupt still, so whatever runs episodes stops as asked)."""

    def __init__(self, result: EpisodeResult) -> None:
        super().__init__("interrupted")
        self.result = result
        self.run: Any = None


class StepRecorder:
    """Counts what an episode spends and writes each step as it completes."""

    def __init__(self, result: EpisodeResult, log: EpisodeLog | None = None,
                 on_step: Callable[[StepRecord], None] | None = None,
                 view: EpisodeView | None = None) -> None:
        self.result = result
        self.log = log
        self.on_step = on_step
        self.view = view
        self._inspection: dict[str, Any] | None = None  # of the step in progress

    def start(self, **fields: Any) -> None:
        if self.log:
            self.log.write({"type": "start", "task": self.result.task,
                            "policy": self.result.policy, **self.log.setup, **fields})

    def llm(self, usage: Usage, calls: int) -> None:
        r = self.result
        r.llm_calls += calls
        r.llm_tokens += usage.total_tokens
        r.llm_prompt_tokens += usage.prompt_tokens
        r.llm_completion_tokens += usage.completion_tokens
        r.llm_tokens_estimated |= usage.estimated and calls > 0
        r.model_time_s += usage.latency_s

    def vlm(self, usage: Usage) -> None:
        r = self.result
        r.vlm_calls += 1
        r.vlm_tokens += usage.total_tokens
        r.vlm_prompt_tokens += usage.prompt_tokens
        r.vlm_completion_tokens += usage.completion_tokens
        r.vlm_tokens_estimated |= usage.estimated
        r.model_time_s += usage.latency_s

    def behaviour(self, out: Outcome) -> list[Frame]:
        """Time and trajectory from a behaviour's outcome; returns its frames."""
        self.result.behaviour_time_s += out.duration_s
        for f in out.frames:
            xy = (round(float(f.cam_to_world[0, 3]), 2), round(float(f.cam_to_world[1, 3]), 2))
            if not self.result.trajectory or self.result.trajectory[-1] != xy:
                self.result.trajectory.append(xy)
        if self.view is not None and out.frames:
            self.view.frames(out.frames)
        return out.frames

    def grounding(self, result: GroundingResult) -> None:
        if self.view is not None:
            self.view.grounding(result)

    def inspection(self, frame: Frame, marker: tuple[float, float] | None, question: str,
                   reply: Inspection) -> None:
        """What the VLM was shown and said, for the step in progress: the image, with
        its marker drawn as the VLM saw it, goes beside the log."""
        from clue.vlm.marker import draw_marker

        info: dict[str, Any] = {"question": question, "reply": reply.text,
                                "marker": list(marker) if marker is not None else None,
                                "marker_on": reply.marker_on}
        if self.log is not None:
            rgb = draw_marker(frame.rgb, marker) if marker is not None else frame.rgb
            info["image"] = self.log.save_image(
                f"step{len(self.result.steps) + 1:02d}_inspect.png", rgb)
        self._inspection = info
        if self.view is not None:
            self.view.inspection(frame, marker, question, reply)

    def step(self, rec: StepRecord) -> None:
        if self._inspection is not None and rec.inspection is None:
            rec.inspection, self._inspection = self._inspection, None
        self.result.steps.append(rec)
        if self.log:
            self.log.write({"type": "step", **asdict(rec)})
        if self.view is not None:
            self.view.step(rec)
        if self.on_step:
            self.on_step(rec)

    def end(self) -> None:
        if self.log:
            self.log.write({"type": "end", **self.result.summary()})
