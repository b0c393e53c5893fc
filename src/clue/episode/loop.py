"""The closed loop of Algorithm 1: ``h_i, a_i = π(o_{i-1}, h_{i-1}, ℓ)``, then grounding
or execution makes ``o_i``, until ``answer`` or the budget N runs out.

The loop itself is short: build the typed observation, ask the policy, check and run the
action (:class:`~clue.episode.executor.Executor`), record the step
(:class:`~clue.episode.recorder.StepRecorder`). What happens in the world becomes graph
facts in :class:`~clue.episode.state.EpisodeState`, the graph's one writer.

The runner sees the robot only through :class:`clue.robot.base.Robot`, the world only
through frames fused into the :class:`LanguageMap`, and never the simulator's truth:
grading happens outside, on the :class:`EpisodeResult`.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict

from clue.episode.events import MapGrew, PersonWaits, RuledOut
from clue.episode.executor import EpisodeConfig, Executor
from clue.episode.log import EpisodeLog
from clue.episode.recorder import (
    EpisodeInterrupted,
    EpisodeResult,
    EpisodeView,
    StepRecord,
    StepRecorder,
)
from clue.episode.state import EpisodeState
from clue.grounding import GroundingConfig
from clue.llm.base import LLMError, Message, Usage
from clue.mapping.language_map import LanguageMap
from clue.policy.actions import Answer
from clue.policy.base import Policy, PolicyError, PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import ActionOutcome, Observation
from clue.robot.base import Robot, RobotError
from clue.vlm.base import VLM


class Episode:
    """One task, one robot, one policy: run it with :meth:`run`."""

    def __init__(self, task: str, robot: Robot, lmap: LanguageMap, policy: Policy, vlm: VLM,
                 config: EpisodeConfig | None = None, log: EpisodeLog | None = None,
                 on_step: Callable[[StepRecord], None] | None = None,
                 grounding: GroundingConfig | None = None,
                 view: EpisodeView | None = None) -> None:
        self.task = task
        self.robot = robot
        self.lmap = lmap
        self.policy = policy
        self.config = config or EpisodeConfig()
        self.result = EpisodeResult(task=task, policy=policy.name)
        self.view = view
        self.recorder = StepRecorder(self.result, log, on_step, view)
        self.state = EpisodeState(lmap, grounding, max_frontiers=self.config.max_frontiers,
                                  min_frontier_cells=self.config.min_frontier_cells)
        self.executor = Executor(robot, lmap, vlm, self.state, self.recorder, self.config)

    def _observe(self, i: int, last: ActionOutcome | None) -> Observation:
        return self.state.observation(i, self.config.budget, self.robot.pose().xy, last,
                                      asked=tuple(self.executor.asked))

    def run(self) -> EpisodeResult:
        t0 = time.perf_counter()
        try:
            return self._run()
        except KeyboardInterrupt:
            # Ctrl-C ends the episode as a recorded interruption: its end record now (the
            # runner adds the picture), then the interrupt goes on to the caller.
            res = self.result
            res.end_reason, res.error = "interrupted", "interrupted by the user (Ctrl-C)"
            res.final_hypothesis = res.steps[-1].hypothesis if res.steps else {}
            res.final_graph = self.state.graph.to_dict()
            res.wall_time_s = time.perf_counter() - t0
            self.recorder.end()
            raise EpisodeInterrupted(res) from None

    def _run(self) -> EpisodeResult:
        t_wall = time.perf_counter()
        res, ex = self.result, self.executor
        self.policy.reset(self.task)
        self.recorder.start(budget=self.config.budget)
        if self.view is not None:
            self.view.start(self.task, self.state)
        last: ActionOutcome | None = None
        if self.config.look_around_first:
            out = ex.act(self.robot.look_around)
            ex.look_far(out.frames)
            last = ActionOutcome(None, True, summary=out.summary(),
                                 automatic="look_around (automatic, before the first step)")
        p = self.robot.pose()
        self.state.apply(PersonWaits((p.x, p.y)))
        ex.update_robot()
        self.state.apply(MapGrew((p.x, p.y), viewpoints=False))
        hyp = Hypothesis.empty()
        for i in range(1, self.config.budget + 1):
            ex.step = i
            obs = self._observe(i, last)
            t0 = time.perf_counter()
            try:
                step = self.policy.step(obs, hyp, self.task)
            except PolicyError as e:
                self.recorder.llm(e.usage, e.calls)
                res.error = f"policy output invalid after re-asks: {e}"
                res.end_reason = "policy error"
                self._record(i, obs, None, str(e), True, e.usage, e.calls, e.prompt, e.reply,
                             e.notes, 0.0, time.perf_counter() - t0)
                break
            except LLMError as e:
                # A backend fault (timeout, 5xx after retries, a misshapen reply) ends the
                # episode as a recorded failure: the step, the end record, the result
                # table and the picture must all still be written.
                res.error = f"LLM failed: {e}"
                res.end_reason = "llm error"
                self._record(i, obs, None, f"FAILED: {res.error}", True, Usage(), 0, [], "",
                             [], 0.0, time.perf_counter() - t0)
                break
            self.recorder.llm(step.usage, step.calls)
            hyp = step.hypothesis
            self.state.apply(RuledOut(tuple(hyp.hypothesized.ruled_out)))
            res.actions += 1
            clock0 = res.behaviour_time_s
            rejection = ex.check(step.action)
            if rejection is not None:
                last = ActionOutcome(step.action, False, rejected=True, summary=rejection)
                ex.vlm_usage = None
            else:
                try:
                    last = ex.execute(step.action)
                except (LLMError, RobotError) as e:  # the VLM's backend, or a robot that
                    # cannot be driven: recorded like the LLM's
                    vlm = isinstance(e, LLMError)
                    res.error = f"{'VLM' if vlm else 'robot'} failed: {e}"
                    res.end_reason = "vlm error" if vlm else "robot error"
                    last = ActionOutcome(step.action, False, summary=res.error)
                    self._record(i, obs, step, last.render(), False, step.usage, step.calls,
                                 step.prompt, step.reply, step.notes,
                                 res.behaviour_time_s - clock0, time.perf_counter() - t0)
                    break
            self._record(i, obs, step, last.render(), last.rejected, step.usage, step.calls,
                         step.prompt, step.reply, step.notes, res.behaviour_time_s - clock0,
                         time.perf_counter() - t0)
            if isinstance(step.action, Answer) and not last.rejected:
                res.answered = True
                res.end_reason = "answered"
                break
        else:
            res.end_reason = "budget exhausted"
        res.final_hypothesis = hyp.model_dump()
        res.final_graph = self.state.graph.to_dict()
        res.wall_time_s = time.perf_counter() - t_wall
        self.recorder.end()
        return res

    def _record(self, i: int, obs: Observation, step: PolicyStep | None, result: str,
                rejected: bool, usage: Usage, calls: int, prompt: list[Message], reply: str,
                notes: list[str], behaviour_s: float, wall_s: float) -> None:
        p = self.robot.pose()
        vlm = self.executor.vlm_usage
        self.recorder.step(StepRecord(
            step=i, observation=obs.render(), action=str(step.action) if step else "(none)",
            rejected=rejected, result=result,
            hypothesis=step.hypothesis.model_dump() if step else {},
            prompt=[{"role": m.role, "content": m.content} for m in prompt], reply=reply,
            notes=list(notes), llm_calls=calls, llm_usage=asdict(usage),
            vlm_usage=asdict(vlm) if vlm else None, behaviour_s=behaviour_s,
            robot_xy=(round(p.x, 3), round(p.y, 3)), wall_s=wall_s))

