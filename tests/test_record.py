"""Record and replay (``record:SPEC:FILE``, ``replay:FILE``): a real loopback-server
episode replays offline to the same actions and grade; a changed prompt is reported where
it diverges; a short recording ends the episode as a recorded LLM failure; spec parsing,
file format, secrets and bad files."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import pytest

from clue.app.run import EpisodeRun, run_episode
from clue.bench.tasks import Task, load_task
from clue.config import ClueConfig, load_config
from clue.config.specs import make_llm, make_vlm, vlm_is_sim
from clue.episode.log import read_log
from clue.llm.base import LLMError, Message, SpecError
from clue.llm.record import RecordingLLM, ReplayLLM, scrub_spec, split_record
from clue.llm.scripted import ScriptedLLM
from clue.outputs import OutputPathError
from clue.policy.base import PolicyStep
from clue.policy.hypothesis import Hypothesis
from clue.policy.observation import Observation
from clue.policy.rule import RulePolicy
from clue.vlm.record import describe_vlm
from llm_server import FakeChatServer

DATA = Path(__file__).parent / "data"
KEY = "sk-test-record-secret-0123456789"


class _Capture(RulePolicy):
    """The rule policy, keeping each decision as the JSON reply an LLM would give."""

    def __init__(self) -> None:
        super().__init__()
        self.replies: list[str] = []

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        s = super().step(observation, hypothesis, task)
        self.replies.append(json.dumps({"hypothesis": s.hypothesis.model_dump(),
                                        "action": s.action.model_dump()}))
        return s


@pytest.fixture(scope="module")
def tiny_task() -> Task:
    return load_task(DATA / "tiny_task.yaml")


@pytest.fixture(scope="module")
def recorded(tiny_task: Task, tmp_path_factory: pytest.TempPathFactory
             ) -> tuple[EpisodeRun, Path, Path, int]:
    """An episode of the LLM policy on the loopback server, recorded (LLM and VLM); the
    server is stopped when the tests use it. Also returns how many requests it served."""
    brain = _Capture()
    run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task, policy=brain)
    out = tmp_path_factory.mktemp("rec")
    llm_file, vlm_file = out / "llm.jsonl", out / "vlm.jsonl"
    with pytest.MonkeyPatch.context() as mp, FakeChatServer(brain.replies) as server:
        mp.setenv("OPENAI_API_KEY", KEY)  # sent as a header: must not reach the file
        run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task,
                          config=_specs(llm=f"record:{server.url}#test-model:{llm_file}",
                                        vlm=f"record:sim:{vlm_file}"))
        served = len(server.responses)
    return run, llm_file, vlm_file, served


def _specs(llm: str | None = None, vlm: str | None = None) -> ClueConfig:
    """The default config with these ``llm.spec`` / ``vlm.spec`` (as --llm / --vlm set)."""
    return load_config(options={"llm.spec": llm, "vlm.spec": vlm})


def _lines(path: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_recorded_loopback_episode_replays_offline(recorded, tiny_task: Task,
                                                    caplog: pytest.LogCaptureFixture) -> None:
    run, llm_file, vlm_file, served = recorded
    r = run.result
    assert run.grade is not None and run.grade.success, (run.grade, r.answer_text)
    assert r.llm_calls == served > 3 and r.vlm_calls >= 2 and not r.llm_tokens_estimated
    header, *calls = _lines(llm_file)
    assert header["type"] == "recording" and header["kind"] == "llm"
    assert header["spec"].endswith("/v1#test-model") and header["clue_version"]
    assert header["backend"] == "openai:test-model@" + header["spec"].split("#")[0]
    assert header["time"][:2] == "20"
    assert [c["n"] for c in calls] == list(range(1, r.llm_calls + 1))
    assert [c["step"] for c in calls] == list(range(1, r.actions + 1))
    assert calls[0]["request"]["messages"][0]["role"] == "system"
    assert calls[0]["request"]["schema"]["type"] == "object"
    assert calls[0]["reply"]["usage"]["prompt_tokens"] > 0
    assert KEY not in llm_file.read_text() and KEY not in vlm_file.read_text()
    vheader, *vcalls = _lines(vlm_file)
    assert vheader["kind"] == "vlm" and vheader["spec"] == "sim" and len(vcalls) == r.vlm_calls
    assert len(vcalls[0]["request"]["image_sha256"]) == 64  # a hash, not the image
    assert vlm_file.stat().st_size < 20_000 * len(vcalls)

    with caplog.at_level(logging.WARNING, logger="clue.llm.record"):
        again = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task,
                            config=_specs(llm=f"replay:{llm_file}",
                                          vlm=f"replay:strict:{vlm_file}"))
    a = again.result
    assert [s.action for s in a.steps] == [s.action for s in r.steps]
    assert [s.result for s in a.steps] == [s.result for s in r.steps]
    assert again.grade == run.grade and a.answer_text == r.answer_text
    assert (a.llm_calls, a.llm_tokens, a.vlm_calls, a.vlm_tokens) == \
        (r.llm_calls, r.llm_tokens, r.vlm_calls, r.vlm_tokens)
    assert not a.llm_tokens_estimated
    assert "diverges" not in caplog.text
    assert f"recorded from {header['spec']}" in caplog.text  # says what was recorded


def test_a_changed_instruction_is_reported_at_call_1(recorded, tiny_task: Task,
                                                      caplog: pytest.LogCaptureFixture) -> None:
    _, llm_file, _, _ = recorded
    changed = tiny_task.instruction.replace("corrosive acid", "strong acid")
    with caplog.at_level(logging.WARNING, logger="clue.llm.record"):
        run = run_episode(changed, tiny_task.env, task=tiny_task,
                          config=_specs(llm=f"replay:{llm_file}"))
    warnings = [r.getMessage() for r in caplog.records if "diverges" in r.getMessage()]
    assert len(warnings) == 1, warnings  # the first difference only
    w = warnings[0]
    assert "diverges at LLM call 1 (episode step 1): message 2 (user) differs" in w
    assert "-Locate the barrel with the corrosive acid." in w
    assert "+Locate the barrel with the strong acid." in w
    assert run.result.end_reason == "answered"  # it went on with the recorded replies

    strict = run_episode(changed, tiny_task.env, task=tiny_task,
                         config=_specs(llm=f"replay:strict:{llm_file}"))
    s = strict.result
    assert s.end_reason == "llm error" and s.actions == 0 and not s.answered
    assert "diverges at LLM call 1" in (s.error or "") and "strict replay" in (s.error or "")


def test_a_short_recording_ends_the_episode_as_a_recorded_llm_failure(
        recorded, tiny_task: Task, tmp_path: Path) -> None:
    _, llm_file, _, _ = recorded
    short = tmp_path / "short.jsonl"
    short.write_text("".join(llm_file.read_text().splitlines(keepends=True)[:3]))  # 2 calls
    run = run_episode(tiny_task.instruction, tiny_task.env, task=tiny_task,
                      config=_specs(llm=f"replay:{short}"), log_path=tmp_path / "ep.jsonl")
    r = run.result
    assert r.end_reason == "llm error" and r.actions == 2 and not r.answered
    assert "ran out: call 3 asked for a reply" in (r.error or "")
    assert "holds only 2 LLM call(s)" in (r.error or "")
    assert r.steps[-1].result.startswith("FAILED: LLM failed:")
    log = read_log(tmp_path / "ep.jsonl")
    assert [e["type"] for e in log][-3:] == ["end", "picture", "grade"]


@pytest.mark.parametrize(("spec", "inner", "file"), [
    ("record:openai:gpt-5.1:run.jsonl", "openai:gpt-5.1", "run.jsonl"),
    ("record:http://localhost:8000/v1#qwen:run.jsonl", "http://localhost:8000/v1#qwen",
     "run.jsonl"),
    ("record:openai:llama3.2:3b@http://localhost:11434/v1:out/r.jsonl",
     "openai:llama3.2:3b@http://localhost:11434/v1", "out/r.jsonl"),
    ("record:http://[::1]:8080/v1#a:b: x.jsonl ", "http://[::1]:8080/v1#a:b", "x.jsonl"),
    ("record:scripted:in.jsonl:out.jsonl", "scripted:in.jsonl", "out.jsonl"),
])
def test_record_spec_takes_the_file_after_the_last_colon(spec: str, inner: str,
                                                         file: str) -> None:
    assert split_record(spec, "LLM", ()) == (inner, Path(file))


@pytest.mark.parametrize(("spec", "why"), [
    ("record:manual", "expected record:SPEC:FILE"),
    ("record:http://localhost:8000", "'8000' (what follows the last colon) must be a .jsonl"),
    ("record::run.jsonl", "expected record:SPEC:FILE"),
    ("record:replay:a.jsonl:b.jsonl", "cannot record or replay another"),
    ("replay:", "expected a recording after 'replay:'"),
    ("record:rule:a.jsonl", "'rule' is the offline rule-based policy"),
])
def test_bad_record_specs_say_why(spec: str, why: str, tmp_path: Path,
                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SpecError, match="bad LLM spec") as e:
        make_llm(spec)
    assert why in str(e.value)
    assert list(tmp_path.iterdir()) == []  # no file left behind


def test_recording_keeps_each_call_and_replays_usage_and_errors(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    scripted = ScriptedLLM(["first", "second"])
    llm = RecordingLLM(scripted, path, "scripted:x")
    msgs = [Message("system", "s"), Message("user", "## Step 4 of 9 (x)\nhello")]
    one = llm.complete(msgs, {"type": "object"})
    assert len(path.read_text().splitlines()) == 2  # written as the call completed
    llm.complete(msgs)
    with pytest.raises(LLMError, match="ran out of replies"):
        llm.complete(msgs)
    header, c1, _, c3 = _lines(path)
    assert header["spec"] == "scripted:x" and header["backend"] == "scripted"
    assert c1["step"] == 4 and c1["request"]["schema"] == {"type": "object"}
    assert c1["reply"] == {"text": "first", "usage": {
        "prompt_tokens": one.usage.prompt_tokens, "completion_tokens": one.usage.completion_tokens,
        "latency_s": 0.0, "estimated": True}}
    assert "ran out of replies" in c3["error"] and "reply" not in c3

    replay = make_llm(f"replay:{path}")
    assert isinstance(replay, ReplayLLM) and replay.name == "replay of scripted:x"
    got = replay.complete(msgs, {"type": "object"})
    assert got.text == "first" and got.usage == one.usage
    got.usage.prompt_tokens += 1000  # the caller's copy: the recording stays as recorded
    assert replay.replay.recorded[0].reply.usage == one.usage
    assert replay.complete(msgs).text == "second"
    with pytest.raises(LLMError, match="ran out of replies"):  # the recorded error, again
        replay.complete(msgs)
    with pytest.raises(LLMError, match="ran out: call 4"):
        replay.complete(msgs)
    assert replay.divergence is None

    with pytest.raises(OutputPathError, match="never overwritten"):
        make_llm(f"record:scripted:{path}:{path}")


def test_no_file_before_the_first_call(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    llm = make_llm(f"record:manual:{path}")
    assert isinstance(llm, RecordingLLM) and not path.exists()


def test_bad_recordings_are_clear_errors(tmp_path: Path) -> None:
    path = tmp_path / "r.jsonl"
    RecordingLLM(ScriptedLLM(["a", "b"]), path, "scripted:x").complete([Message("user", "q")])
    text = path.read_text()
    bad = tmp_path / "bad.jsonl"
    cases = {
        "nope.jsonl": "no such recording",
        "not a recording\n": "not a JSON line",
        '{"type": "call"}\n': "not a recording (no 'recording' header",
        text.replace('"text": "a"', '"text": 3'): "the recorded reply is misshapen",
        text.replace('"prompt_tokens": ', '"prompt_tokens": "x", "p": '):
            "the recorded reply is misshapen",
        text.replace('"n": 1', '"n": 2'): "expected call 1 of the recording",
    }
    for content, why in cases.items():
        target = tmp_path / content if content == "nope.jsonl" else bad
        if content != "nope.jsonl":
            bad.write_text(content)
        with pytest.raises(LLMError) as e:
            make_llm(f"replay:{target}")
        assert why in str(e.value) and str(target) in str(e.value), (content, e.value)
    with pytest.raises(LLMError, match=r"of an LLM, not of a VLM; replay it with --llm replay:"):
        make_vlm(f"replay:{path}")
    # A last line cut by a crash is dropped; the calls before it stand.
    bad.write_text(text + text.splitlines()[1][:20])
    assert make_llm(f"replay:{bad}").complete([Message("user", "q")]).text == "a"


def test_recorded_specs_and_headers_hold_no_secrets(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MY_API_KEY", KEY)
    assert scrub_spec(f"http://bob:{KEY}@host:8000/v1?key=zz#m") == \
        "http://[REDACTED]@host:8000/v1?[REDACTED]#m"
    assert scrub_spec(f"openai:m@http://host/{KEY}/v1") == "openai:m@http://host/[REDACTED]/v1"
    assert scrub_spec("openai:gpt-5.1") == "openai:gpt-5.1"


def test_vlm_specs(tmp_path: Path) -> None:
    assert vlm_is_sim("sim") and vlm_is_sim(f"record:sim:{tmp_path / 'v.jsonl'}")
    assert not vlm_is_sim("replay:v.jsonl") and not vlm_is_sim("http://h/v1#m")
    with pytest.raises(SpecError, match="runs only in simulation"):
        make_vlm(f"record:sim:{tmp_path / 'v.jsonl'}")  # no truth to record from
    assert describe_vlm({"question": "a", "marker": [1.0, 2.0], "image_shape": [2, 2, 3],
                         "image_sha256": "x"},
                        {"question": "b", "marker": [1.0, 2.0], "image_shape": [2, 2, 3],
                         "image_sha256": "y"}) == \
        "question 'b', recorded 'a'; the image differs (another view, or another renderer)"


def test_a_benchmark_refuses_the_one_file_forms(tmp_path: Path) -> None:
    """A benchmark keeps one recording per episode (record:SPEC, replay:DIR; see
    tests/test_sweep.py): the forms naming one file are refused, however given."""
    import typer
    from typer.testing import CliRunner, Result

    from clue.app import bench_cmd

    app = typer.Typer()
    app.command()(bench_cmd.tasks_cmd)
    app.command("other")(lambda: None)

    def said(r: Result) -> str:
        return " ".join(r.output.replace("│", " ").split())

    for option in ("--llm", "--vlm"):
        r = CliRunner().invoke(app, ["tasks-cmd", option, f"replay:{tmp_path / 'x.jsonl'}",
                                     "--out", str(tmp_path)])
        assert r.exit_code == 2 and "a benchmark replays the output folder" in said(r), said(r)
    # the effective spec is checked: one given by --set (or a config file) is refused too
    for key, spec, why in (("llm.spec", "record:openai:gpt-5.1:run.jsonl", "without :FILE"),
                           ("vlm.spec", f"replay:{tmp_path / 'x.jsonl'}", "replay:DIR")):
        r = CliRunner().invoke(app, ["tasks-cmd", "--set", f"{key}={spec}",
                                     "--out", str(tmp_path)])
        assert r.exit_code == 2 and why in said(r), said(r)

