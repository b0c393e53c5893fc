"""One episode per method end to end, offline, on the tiny occlusion task."""

from __future__ import annotations

from pathlib import Path

import pytest

from clue.baselines import METHODS, run_method
from clue.baselines.nlmaps import NLMapsPolicy
from clue.bench.tasks import load_task
from clue.episode_log import read_log

TASK = Path(__file__).parent / "data" / "tiny_task.yaml"


@pytest.mark.parametrize("method", METHODS)
def test_method_runs_end_to_end(method: str, tmp_path: Path) -> None:
    task = load_task(TASK)
    run = run_method(method, task, log_path=tmp_path / f"{method}.jsonl")
    r = run.result
    assert run.grade is not None, "every benchmark episode is graded"
    assert r.answered and r.end_reason == "answered"
    assert r.actions >= 1 and r.time_s > 0
    log = read_log(tmp_path / f"{method}.jsonl")
    assert log[-1]["type"] == "grade" and log[-1]["success"] == run.grade.success
    if method in ("clue", "oracle"):
        # closed loop: it lifts the tarp and reads the acid label
        assert run.grade.success, run.grade.reason
        assert any(s.action.startswith("place(") for s in r.steps)
    if method == "nlmaps":
        # open loop: one query, no replanning, never moves the tarp
        assert sum(s.action.startswith("query(") for s in r.steps) == 1
        assert not any(s.action.startswith(("grasp(", "place(")) for s in r.steps)
        assert not run.grade.success  # the map's top "barrel" is the tap-water one
    if method == "daaam":
        # map then retrieve: captions from a survey, no manipulation, no close look
        assert r.vlm_calls >= 3 and not any("grasp" in s.action for s in r.steps)
        assert not run.grade.success  # the acid barrel stays under its tarp


def test_unknown_method_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="unknown method 'clu'"):
        run_method("clu", load_task(TASK))


def test_nlmaps_plan_comes_from_one_llm_call() -> None:
    from clue.llm.scripted import ScriptedLLM

    llm = ScriptedLLM(['{"concept": "barrel", "fetch": false}'])
    policy = NLMapsPolicy(llm)
    from clue.run import run_episode

    task = load_task(TASK)
    out = run_episode(task.instruction, task.env, policy=policy, task=task)
    assert out.result.llm_calls == 1 and len(llm.calls) == 1
    assert out.result.steps[0].action == 'query("barrel")'
