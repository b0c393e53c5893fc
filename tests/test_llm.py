"""LLM backends: the OpenAI-compatible client through the real SDK and a loopback
server, the scripted and manual backends, token counting and the spec factory."""

from __future__ import annotations

import io
import json
import logging
import socket
from pathlib import Path

import pytest
from rich.console import Console

from clue.config.specs import Endpoint, make_llm, make_vlm, parse_endpoint
from clue.llm.base import LLMError, Message, SpecError
from clue.llm.manual import ManualLLM
from clue.llm.openai_compat import OPENAI_URL, OpenAICompatLLM
from clue.llm.scripted import ScriptedLLM
from clue.llm.tokens import count_messages, count_tokens
from llm_server import FakeChatServer

PROMPT = [Message("system", "You are a robot policy."), Message("user", "Where is the barrel?")]
SCHEMA = {"title": "Decision", "type": "object",
          "properties": {"action": {"type": "string"}}, "required": ["action"]}


@pytest.fixture(autouse=True)
def _no_real_key(monkeypatch: pytest.MonkeyPatch) -> None:
    """No test may pick up a developer's real key (and send it to the fake server)."""
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)


def client(server: FakeChatServer, **kw: object) -> OpenAICompatLLM:
    opts: dict[str, object] = {"backoff_s": 0.001, "timeout_s": 5.0}
    opts.update(kw)
    return OpenAICompatLLM("test-model", server.url, **opts)  # type: ignore[arg-type]


# ------------------------------------------------------------------ openai-compatible client


def test_reply_and_usage_come_from_the_server(llm_server: FakeChatServer) -> None:
    llm_server.add("It is by the wall.")
    reply = client(llm_server, temperature=0.2).complete(PROMPT)
    assert reply.text == "It is by the wall."
    sent = llm_server.responses[0]["usage"]
    assert (reply.usage.prompt_tokens, reply.usage.completion_tokens) == (
        sent["prompt_tokens"], sent["completion_tokens"])
    assert not reply.usage.estimated
    assert reply.usage.latency_s > 0


def test_request_carries_model_messages_temperature_and_schema(llm_server: FakeChatServer) -> None:
    llm_server.add('{"action": "answer"}')
    client(llm_server, temperature=0.2, reasoning_effort="low").complete(PROMPT, schema=SCHEMA)
    body = llm_server.requests[0]
    assert body["model"] == "test-model"
    assert body["temperature"] == 0.2
    assert body["reasoning_effort"] == "low"
    assert body["messages"] == [{"role": m.role, "content": m.content} for m in PROMPT]
    assert body["response_format"] == {"type": "json_schema", "json_schema": {
        "name": "Decision", "schema": SCHEMA, "strict": False}}
    # a local server gets a dummy key when none is set
    assert llm_server.headers[0]["authorization"] == "Bearer not-needed"


def test_unset_options_are_not_sent(llm_server: FakeChatServer) -> None:
    llm_server.add("ok")
    client(llm_server).complete(PROMPT)
    body = llm_server.requests[0]
    assert "temperature" not in body
    assert "reasoning_effort" not in body
    assert "response_format" not in body


def test_429_is_retried_then_succeeds(llm_server: FakeChatServer,
                                      caplog: pytest.LogCaptureFixture) -> None:
    llm_server.fail_next(429, message="Rate limit reached")
    llm_server.add("after the wait")
    with caplog.at_level(logging.WARNING, logger="clue.llm.openai_compat"):
        reply = client(llm_server).complete(PROMPT)
    assert reply.text == "after the wait"
    assert len(llm_server.requests) == 2
    assert "HTTP 429" in caplog.text and "try 1/4" in caplog.text


def test_500_is_retried(llm_server: FakeChatServer) -> None:
    llm_server.fail_next(500, times=2)
    llm_server.add("finally")
    assert client(llm_server).complete(PROMPT).text == "finally"
    assert len(llm_server.requests) == 3


def test_retries_are_bounded(llm_server: FakeChatServer) -> None:
    llm_server.fail_next(503, times=10, message="overloaded")
    with pytest.raises(LLMError, match=r"failed after 3 tries \(HTTP 503: overloaded\)"):
        client(llm_server, max_tries=3).complete(PROMPT)
    assert len(llm_server.requests) == 3


def test_a_timeout_is_retried(llm_server: FakeChatServer) -> None:
    llm_server.fail_next(200, stall_s=1.0)  # answers only after the client gave up
    llm_server.add("in time")
    assert client(llm_server, timeout_s=0.3).complete(PROMPT).text == "in time"


def test_a_dead_server_is_named(caplog: pytest.LogCaptureFixture) -> None:
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    llm = OpenAICompatLLM("m", f"http://127.0.0.1:{port}/v1", backoff_s=0.001, max_tries=2)
    with pytest.raises(LLMError, match=r"after 2 tries.*is the server at http://127.0.0.1:\d+/v1"):
        llm.complete(PROMPT)


def test_client_errors_are_not_retried(llm_server: FakeChatServer) -> None:
    llm_server.fail_next(401, message="Incorrect API key provided")
    with pytest.raises(LLMError, match=r"HTTP 401: Incorrect API key.*\$OPENAI_API_KEY"):
        client(llm_server).complete(PROMPT)
    assert len(llm_server.requests) == 1


def test_rejected_json_schema_falls_back_to_json_object_and_is_remembered(
        llm_server: FakeChatServer) -> None:
    llm_server.reject_formats = {"json_schema"}
    llm_server.add('{"action": "a"}', '{"action": "b"}')
    llm = client(llm_server)
    assert llm.complete(PROMPT, schema=SCHEMA).text == '{"action": "a"}'
    assert llm.complete(PROMPT, schema=SCHEMA).text == '{"action": "b"}'
    kinds = [r.get("response_format", {}).get("type") for r in llm_server.requests]
    assert kinds == ["json_schema", "json_object", "json_object"]


def test_rejected_json_object_falls_back_to_no_format(llm_server: FakeChatServer) -> None:
    llm_server.reject_formats = {"json_schema", "json_object"}
    llm_server.add('{"action": "a"}')
    assert client(llm_server).complete(PROMPT, schema=SCHEMA).text == '{"action": "a"}'
    assert "response_format" not in llm_server.requests[-1]
    assert len(llm_server.requests) == 3


def test_unsupported_temperature_is_dropped(llm_server: FakeChatServer) -> None:
    llm_server.fail_next(400, message="Unsupported value: 'temperature' does not support 0.2 "
                                      "with this model. Only the default (1) value is supported.")
    llm_server.add("ok", "ok again")
    llm = client(llm_server, temperature=0.2)
    llm.complete(PROMPT)
    llm.complete(PROMPT)
    assert [("temperature" in r) for r in llm_server.requests] == [True, False, False]


def test_missing_usage_is_counted_locally() -> None:
    with FakeChatServer(["four words of reply"], usage=False) as server:
        reply = client(server).complete(PROMPT)
    assert reply.usage.estimated
    assert reply.usage.prompt_tokens == count_messages(PROMPT)
    assert reply.usage.completion_tokens == count_tokens("four words of reply")


def test_inline_reasoning_is_stripped(llm_server: FakeChatServer) -> None:
    llm_server.add('<think>\nthe user wants JSON\n</think>\n{"action": "x"}')
    assert client(llm_server).complete(PROMPT).text == '{"action": "x"}'


def test_the_model_is_asked_of_the_server_when_not_named(llm_server: FakeChatServer) -> None:
    llm_server.add("hi")
    llm = OpenAICompatLLM(None, llm_server.url, backoff_s=0.001)
    llm.complete(PROMPT)
    assert llm_server.requests[0]["model"] == "test-model"
    assert llm.name == f"openai:test-model@{llm_server.url}"
    llm_server.models = ["a", "b"]
    with pytest.raises(LLMError, match=r"serves 2 models \(a, b\).*#MODEL"):
        OpenAICompatLLM(None, llm_server.url).complete(PROMPT)


def test_missing_openai_key_names_the_variable(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(LLMError, match=r"set the environment variable OPENAI_API_KEY"):
        OpenAICompatLLM("gpt-5.1")
    monkeypatch.delenv("MY_OPENAI_KEY", raising=False)
    with pytest.raises(LLMError, match=r"MY_OPENAI_KEY"):
        OpenAICompatLLM("gpt-5.1", api_key_env="MY_OPENAI_KEY")


def test_the_key_comes_from_the_named_variable(llm_server: FakeChatServer,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("CLUE_TEST_KEY", "sk-test")
    llm_server.add("ok")
    client(llm_server, api_key_env="CLUE_TEST_KEY").complete(PROMPT)
    assert llm_server.headers[0]["authorization"] == "Bearer sk-test"


# ------------------------------------------------------------------ scripted


def test_scripted_replays_in_order_and_counts_tokens() -> None:
    llm = ScriptedLLM(["first", {"action": "answer"}])
    a = llm.complete(PROMPT)
    b = llm.complete(PROMPT, schema=SCHEMA)
    assert (a.text, json.loads(b.text)) == ("first", {"action": "answer"})
    assert a.usage.estimated
    assert a.usage.prompt_tokens == count_messages(PROMPT)
    assert a.usage.completion_tokens == count_tokens("first")
    assert llm.calls == [PROMPT, PROMPT]
    with pytest.raises(LLMError, match=r"ran out of replies: call 3 .* has only 2"):
        llm.complete(PROMPT)


def test_scripted_reads_jsonl_and_yaml(tmp_path: Path) -> None:
    jsonl = tmp_path / "replies.jsonl"
    jsonl.write_text('"plain text"\n\n{"action": "goto"}\n')
    assert ScriptedLLM(jsonl).replies == ["plain text", '{"action": "goto"}']
    yml = tmp_path / "replies.yaml"
    yml.write_text("- plain text\n- {action: goto}\n")
    assert ScriptedLLM(yml).replies == ["plain text", '{"action": "goto"}']


def test_scripted_bad_files_say_what_is_wrong(tmp_path: Path) -> None:
    bad = tmp_path / "bad.jsonl"
    bad.write_text('"ok"\nnot json\n')
    with pytest.raises(LLMError, match=r"bad.jsonl:2: not a JSON value"):
        ScriptedLLM(bad)
    mapping = tmp_path / "map.yaml"
    mapping.write_text("a: 1\n")
    with pytest.raises(LLMError, match="must be a YAML list"):
        ScriptedLLM(mapping)
    with pytest.raises(LLMError, match="no such scripted-reply file"):
        ScriptedLLM(tmp_path / "missing.yaml")


# ------------------------------------------------------------------ manual


def test_manual_shows_the_prompt_and_reads_until_a_dot() -> None:
    out = io.StringIO()
    llm = ManualLLM(io.StringIO('{"action":\n "goto"}\n.\nnot read\n'),
                    Console(file=out, width=100, color_system=None))
    reply = llm.complete([Message("user", "graph: add_node([barrel_1])")], schema=SCHEMA)
    assert reply.text == '{"action":\n "goto"}'
    assert reply.usage.estimated and reply.usage.completion_tokens == count_tokens(reply.text)
    shown = out.getvalue()
    assert "add_node([barrel_1])" in shown  # brackets survive: printed as text, not markup
    assert '"required"' in shown  # the schema is shown


def test_manual_end_of_input() -> None:
    quiet = Console(file=io.StringIO())
    assert ManualLLM(io.StringIO("last words"), quiet).complete(PROMPT).text == "last words"
    with pytest.raises(LLMError, match="input ended"):
        ManualLLM(io.StringIO(""), quiet).complete(PROMPT)


# ------------------------------------------------------------------ tokens


def test_token_counts() -> None:
    assert count_tokens("") == 0
    assert count_tokens("hello world") == 2
    assert count_tokens("<|endoftext|>") > 1  # a marker in the text is just text
    # 3 priming + per message 3 + role + content
    assert count_messages([Message("user", "hello world")]) == 3 + 3 + 1 + 2


# ------------------------------------------------------------------ factory


@pytest.mark.parametrize(("spec", "model", "url"), [
    ("openai:gpt-5.1", "gpt-5.1", None),
    ("openai:llama3.2:3b@http://localhost:11434/v1", "llama3.2:3b", "http://localhost:11434/v1"),
    ("http://localhost:8000/v1#qwen2.5-7b", "qwen2.5-7b", "http://localhost:8000/v1"),
    ("http://localhost:8080/v1", None, "http://localhost:8080/v1"),
])
def test_parse_endpoint(spec: str, model: str | None, url: str | None) -> None:
    assert parse_endpoint(spec) == Endpoint(model, url)
    assert parse_endpoint("manual") is None


def test_make_llm_builds_each_backend(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    llm = make_llm("openai:gpt-5.1", reasoning_effort="low")
    assert isinstance(llm, OpenAICompatLLM)
    assert (llm.model, llm.base_url, llm.name) == ("gpt-5.1", OPENAI_URL, "openai:gpt-5.1")
    local = make_llm("http://localhost:8000#qwen")
    assert isinstance(local, OpenAICompatLLM) and local.base_url == "http://localhost:8000/v1"
    script = tmp_path / "r.yaml"
    script.write_text("- hi\n")
    assert isinstance(make_llm(f"scripted:{script}"), ScriptedLLM)
    assert isinstance(make_llm("manual"), ManualLLM)


def test_make_llm_without_key_fails_clearly() -> None:
    with pytest.raises(LLMError, match="OPENAI_API_KEY"):
        make_llm("openai:gpt-5.1")


@pytest.mark.parametrize(("spec", "why"), [
    ("", "use one of"), ("gpt-4o", "use one of"), ("openai:", "model name after 'openai:'"),
    ("openai:gpt@localhost", "model name"), ("http://", "not a URL"),
    ("http://localhost:8000/v1#", "model name after '#'"), ("scripted:", "file path"),
    ("rule", "rule-based policy"),
])
def test_bad_llm_specs_say_what_is_valid(spec: str, why: str) -> None:
    with pytest.raises(SpecError, match=why) as err:
        make_llm(spec)
    assert "openai:MODEL@URL" in str(err.value)


def test_make_vlm_specs() -> None:
    with pytest.raises(SpecError, match="only in simulation"):
        make_vlm("sim")
    with pytest.raises(SpecError, match="sim, openai:MODEL"):
        make_vlm("manual")
    from clue.vlm.openai_compat import OpenAICompatVLM

    vlm = make_vlm("http://localhost:8000/v1#llava", detail="low")
    assert isinstance(vlm, OpenAICompatVLM) and vlm.name == "openai:llava@http://localhost:8000/v1"


def test_max_tokens_uses_the_name_each_server_knows(llm_server: FakeChatServer,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    llm_server.add("ok")
    client(llm_server, max_tokens=50).complete(PROMPT)
    assert llm_server.requests[0]["max_tokens"] == 50
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    assert OpenAICompatLLM("gpt-5.1", max_tokens=50)._params == {"max_completion_tokens": 50}


def test_a_server_that_is_not_openai_shaped_is_reported(llm_server: FakeChatServer) -> None:
    llm_server.responder = None
    llm_server.models = []
    with pytest.raises(LLMError, match=r"serves 0 models \(none\)"):
        OpenAICompatLLM(None, llm_server.url).complete(PROMPT)
    with pytest.raises(LLMError, match=r"HTTP 404.*check the model name"):
        OpenAICompatLLM("m", llm_server.url.removesuffix("/v1") + "/api/v9").complete(PROMPT)
