"""The method registry, what ``run_method`` passes on, and one episode per method end
to end, offline, on the tiny occlusion task."""

from __future__ import annotations

import sys
import types
from pathlib import Path
from typing import Any

import pytest

from clue.app.methods import RUNNERS, run_method
from clue.bench.methods import METHOD_NAMES, METHODS
from clue.bench.tasks import load_task
from clue.config import ClueConfig, from_dict
from clue.episode.log import read_log

TASK = Path(__file__).parent / "data" / "tiny_task.yaml"


@pytest.mark.parametrize("method", METHOD_NAMES)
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


def test_the_registry_is_the_one_list_of_methods() -> None:
    from clue.app import bench_cmd
    from clue.bench import tables

    assert METHOD_NAMES == tuple(RUNNERS) == ("clue", "oracle", "nlmaps", "daaam")
    for m in METHODS:
        assert m.description and "\n" not in m.description
        assert tables.display_name(m.name) == m.display
    assert tables.display_name("some_new_method") == "some_new_method"
    import inspect

    default = inspect.signature(bench_cmd.tasks_cmd).parameters["methods"].default
    assert default == ",".join(METHOD_NAMES)


class _Recorder:
    """Stands in for an episode runner: remembers what it was called with."""

    def __init__(self) -> None:
        self.calls: list[dict[str, Any]] = []

    def __call__(self, *args: Any, **kwargs: Any) -> str:
        self.calls.append(kwargs)
        return "ran"


@pytest.mark.parametrize("method", ["clue", "oracle", "nlmaps"])
def test_the_config_reaches_the_episode(method: str, monkeypatch: pytest.MonkeyPatch) -> None:
    # Stand-ins for the runner module and NLMaps' policy: this checks only what
    # run_method passes on, not the episode itself (the end-to-end test does that).
    episode = _Recorder()
    run = types.ModuleType("clue.app.run")
    run.run_episode = episode  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "clue.app.run", run)
    monkeypatch.setattr("clue.config.build.make_policy",
                        lambda *a, **k: types.SimpleNamespace(name="p"))
    nlmaps = types.ModuleType("clue.baselines.nlmaps")
    nlmaps.NLMapsPolicy = lambda llm: types.SimpleNamespace(name="nlmaps")  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "clue.baselines.nlmaps", nlmaps)
    task = load_task(TASK)
    log = Path("x.jsonl")
    config = from_dict({"episode": {"budget": 3}, "seed": 2})
    assert run_method(method, task, config=config, log_path=log) == "ran"
    (kw,) = episode.calls
    assert kw["config"] is config and kw["task"] is task and kw["log_path"] == log
    run_method(method, task)
    assert kw["config"].vlm.spec == "sim"
    assert episode.calls[1]["config"] == ClueConfig()  # the defaults: budget 20, seed 0


def test_seed_reaches_daaam(monkeypatch: pytest.MonkeyPatch) -> None:
    survey = _Recorder()
    monkeypatch.setattr("clue.app.methods.daaam_episode", survey)
    run_method("daaam", load_task(TASK), config=ClueConfig(seed=4))
    assert survey.calls[0]["config"].seed == 4 and survey.calls[0]["llm"] is None


@pytest.mark.slow
def test_a_short_budget_ends_the_episode(tmp_path: Path) -> None:
    config = from_dict({"episode": {"budget": 2}, "seed": 1})
    run = run_method("clue", load_task(TASK), config=config, log_path=tmp_path / "e.jsonl")
    assert run.result.actions <= 2
    assert run.result.answered or run.result.end_reason != "answered"


def test_unknown_method_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="unknown method 'clu'"):
        run_method("clu", load_task(TASK))


def test_nlmaps_plan_comes_from_one_llm_call() -> None:
    from clue.baselines.nlmaps import NLMapsPolicy
    from clue.llm.scripted import ScriptedLLM

    llm = ScriptedLLM(['{"concept": "barrel", "fetch": false}'])
    policy = NLMapsPolicy(llm)
    from clue.app.run import run_episode

    task = load_task(TASK)
    out = run_episode(task.instruction, task.env, policy=policy, task=task)
    assert out.result.llm_calls == 1 and len(llm.calls) == 1
    assert out.result.steps[0].action == 'query("barrel")'
