"""The §5.4 path experiment: offline methods, LLM orders over the loopback server, and
the command's JSON and PNG."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from clue.app.bench_cmd import paths_cmd
from clue.bench.paths import (
    LLM_METHODS,
    OFFLINE_METHODS,
    Instance,
    LLMTally,
    PathsConfig,
    ask_order,
    clue_messages,
    instance_rng,
    nearest_neighbour_order,
    observation,
    observation_text,
    offline_orders,
    parse_order,
    path_llm_messages,
    rule_policy_order,
    run_paths,
    sample_instance,
)
from clue.llm.openai_compat import OpenAICompatLLM
from clue.planning.tour import plan_tour, tour_length
from llm_server import FakeChatServer

_NAME = re.compile(r"\b(barrel_\d+) \[")


@pytest.fixture(autouse=True)
def _no_real_key(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)


def instances(sizes: range = range(2, 9), trials: int = 6) -> list[Instance]:
    return [sample_instance(n, instance_rng(3, n, t)) for n in sizes for t in range(trials)]


def listed(body: dict[str, Any]) -> list[str]:
    """The waypoint names in the first user message, in the order listed."""
    first = next(m["content"] for m in body["messages"] if m["role"] == "user")
    return list(dict.fromkeys(_NAME.findall(first)))


def is_path_llm(body: dict[str, Any]) -> bool:
    return str(body["messages"][0]["content"]).startswith("You plan routes")


def llm(server: FakeChatServer) -> OpenAICompatLLM:
    return OpenAICompatLLM("test-model", server.url, backoff_s=0.001, timeout_s=5.0)


# ------------------------------------------------------------------ instances and offline
def test_instances_are_distinct_grid_points_and_reproducible() -> None:
    for inst in instances():
        xy = np.vstack([inst.start[None], inst.points])
        assert np.all((xy >= 0) & (xy <= 9)) and np.all(xy == np.round(xy))
        assert len({tuple(p) for p in xy}) == len(xy)
    a, b = sample_instance(5, instance_rng(1, 5, 2)), sample_instance(5, instance_rng(1, 5, 2))
    assert np.array_equal(a.points, b.points) and np.array_equal(a.start, b.start)


def test_tsp_ratio_is_exactly_one() -> None:
    result = run_paths(PathsConfig(trials=4, max_points=7))
    for cell in result["tsp"].values():
        assert cell == {"mean": 1.0, "std": 0.0, "n": 4, "invalid": 0}


def test_nearest_neighbour_is_never_better_and_sometimes_worse() -> None:
    ratios = []
    for inst in instances():
        best = plan_tour(inst.start, inst.points).length
        ratios.append(tour_length(inst.start, inst.points, nearest_neighbour_order(inst)) / best)
    assert min(ratios) >= 1 - 1e-12
    assert max(ratios) > 1.01


def test_as_listed_is_the_given_order() -> None:
    cfg = PathsConfig(trials=3, min_points=4, max_points=4, seed=5)
    want = []
    for t in range(3):
        rng = instance_rng(5, 4, t)
        inst = sample_instance(4, rng)
        assert offline_orders(inst, rng)["as_listed"] == [0, 1, 2, 3]
        want.append(tour_length(inst.start, inst.points, [0, 1, 2, 3])
                    / plan_tour(inst.start, inst.points).length)
    assert run_paths(cfg)["as_listed"]["4"]["mean"] == pytest.approx(float(np.mean(want)))


def test_rule_policy_follows_the_hint_and_falls_back_to_nearest() -> None:
    for inst in instances():
        assert rule_policy_order(inst, hint=True) == plan_tour(inst.start, inst.points).order
        assert rule_policy_order(inst, hint=False) == nearest_neighbour_order(inst)
    result = run_paths(PathsConfig(trials=3, max_points=6))
    assert all(c["mean"] == 1.0 for c in result["rule_policy_order"].values())
    assert result["rule_policy_no_hint"] == result["nearest_neighbour"]


def test_observation_carries_the_hint_only_when_asked() -> None:
    inst = instances()[10]
    tsp = plan_tour(inst.start, inst.points).order
    obs = observation(inst)
    assert [leg.object for leg in obs.tour] == [inst.names[i] for i in tsp]
    assert [leg.node for leg in obs.tour] == [f"near_{inst.names[i]}" for i in tsp]
    first = float(np.hypot(*(inst.points[tsp[0]] - inst.start)))
    assert obs.tour[0].leg_m == pytest.approx(first, abs=0.01)  # per leg, not the whole tour
    assert {n.name for n in obs.with_role("candidate")} == set(inst.names)
    assert all(obs.node(f"near_{n}") is not None for n in inst.names)
    assert observation(inst, hint=False).tour == ()
    text = observation_text(inst)
    hint_line = next(line for line in text.splitlines() if line.startswith("tour hint"))
    assert " -> ".join(f"near_{inst.names[i]} (" for i in tsp[:1]) in hint_line
    assert [hint_line.index(f"near_{inst.names[i]} (") for i in tsp] == sorted(
        hint_line.index(f"near_{inst.names[i]} (") for i in tsp)
    assert "tour hint" not in observation_text(inst, hint=False)
    # visited legs drop out of the tour; their candidates are inspected
    later = observation(inst, inst.points[tsp[0]], [tsp[0]])
    assert [leg.object for leg in later.tour] == [inst.names[i] for i in tsp[1:]]
    node = later.node(inst.names[tsp[0]])
    assert node is not None and node.status == "inspected"
    with_hint, without = clue_messages(inst, hint=True), clue_messages(inst, hint=False)
    assert "tour hint" in with_hint[0].content and "tour hint" not in without[0].content
    assert "tour hint" in with_hint[1].content and "tour hint" not in without[1].content
    assert '{"order": [...]}' in without[1].content
    assert '{"hypothesis": {...}, "action": {...}}.' not in without[1].content


# ------------------------------------------------------------------ parsing LLM orders
def test_parse_order_is_lenient_about_wrapping_and_strict_about_the_permutation() -> None:
    names = ["barrel_1", "barrel_2", "barrel_3"]
    text = '<think>hmm</think>Sure:\n```json\n{"order": ["near_barrel_2", "barrel_3", ' \
           '"barrel_1"]}\n```'
    assert parse_order(text, names) == [1, 2, 0]
    assert parse_order('{"order": ["start", "barrel_1", "barrel_2", "barrel_3"]}', names) \
        == [0, 1, 2]
    with pytest.raises(ValueError, match="missing names"):
        parse_order('{"order": ["barrel_1", "barrel_2"]}', names)
    with pytest.raises(ValueError, match="repeated names"):
        parse_order('{"order": ["barrel_1", "barrel_1", "barrel_2", "barrel_3"]}', names)
    with pytest.raises(ValueError, match="unknown names"):
        parse_order('{"order": ["barrel_1", "barrel_2", "barrel_9"]}', names)
    with pytest.raises(ValueError, match='needs "order"'):
        parse_order('{"action": {"name": "goto"}}', names)
    with pytest.raises(ValueError):
        parse_order("no json here", names)


# ------------------------------------------------------------------ LLM over loopback
def test_llm_methods_with_valid_orders(llm_server: FakeChatServer) -> None:
    llm_server.responder = lambda body: json.dumps({"order": listed(body)})
    result = run_paths(PathsConfig(trials=2, min_points=2, max_points=4), llm(llm_server))
    assert result["config"]["methods"] == list(OFFLINE_METHODS + LLM_METHODS)
    for m in LLM_METHODS:  # the server answers with the listed order
        assert result[m] == result["as_listed"]
        assert result["llm_usage"][m]["calls"] == 6 and result["llm_usage"][m]["invalid"] == 0
        assert result["llm_usage"][m]["total_tokens"] > 0
    assert len(llm_server.requests) == 18
    # the schema goes out, and the CLUE prompts keep CLUE's system prompt
    fmt = llm_server.requests[0]["response_format"]
    assert fmt["json_schema"]["schema"]["properties"]["order"]["items"]["enum"] == \
        ["barrel_1", "barrel_2"]
    systems = [r["messages"][0]["content"] for r in llm_server.requests[:3]]
    assert systems[0].startswith("You plan routes")
    assert "# Hypothesis state" in systems[1] and "tour hint" in systems[1]
    assert "# Hypothesis state" in systems[2] and "tour hint" not in systems[2]


def test_invalid_reply_is_reasked_once_then_used(llm_server: FakeChatServer) -> None:
    def respond(body: dict[str, Any]) -> str:
        if len(body["messages"]) == 2:  # the first ask: leave one waypoint out
            return json.dumps({"order": listed(body)[:-1]})
        return json.dumps({"order": listed(body)[::-1]})

    llm_server.responder = respond
    inst = instances(range(4, 5), 1)[0]
    tally = LLMTally()
    assert ask_order(llm(llm_server), path_llm_messages(inst), inst.names, tally) == [3, 2, 1, 0]
    assert (tally.calls, tally.reasks, tally.invalid) == (2, 1, 0)
    reask = llm_server.requests[1]["messages"]
    assert [m["role"] for m in reask] == ["system", "user", "assistant", "user"]
    assert "missing names ['barrel_4']" in reask[-1]["content"]


def test_invalid_twice_is_recorded_invalid_and_left_out(llm_server: FakeChatServer) -> None:
    def respond(body: dict[str, Any]) -> str:
        if is_path_llm(body):
            return "I would go to the closest one first."
        return json.dumps({"order": listed(body)})

    llm_server.responder = respond
    result = run_paths(PathsConfig(trials=3, min_points=3, max_points=3), llm(llm_server))
    assert result["path_llm"]["3"] == {"mean": None, "std": None, "n": 0, "invalid": 3}
    assert result["llm_usage"]["path_llm"] | {"calls": 6, "reasks": 3, "invalid": 3} == \
        result["llm_usage"]["path_llm"]
    assert result["clue_hint"]["3"]["n"] == 3 and result["clue_hint"]["3"]["invalid"] == 0


# ------------------------------------------------------------------ the command
def _app() -> typer.Typer:
    app = typer.Typer()
    app.command()(paths_cmd)
    return app


def test_command_writes_json_and_png(tmp_path: Path) -> None:
    res = CliRunner().invoke(_app(), ["--trials", "2", "--max-points", "5", "--out",
                                      str(tmp_path), "--json"])
    assert res.exit_code == 0, res.output
    printed = json.loads(res.stdout)
    saved = json.loads((tmp_path / "paths.json").read_text())
    assert printed["tsp"] == saved["tsp"] and set(saved["tsp"]) == {"2", "3", "4", "5"}
    assert saved["config"]["trials"] == 2 and saved["config"]["llm"] is None
    png = (tmp_path / "paths.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000


def test_command_table_and_llm(tmp_path: Path, llm_server: FakeChatServer) -> None:
    llm_server.responder = lambda body: json.dumps({"order": listed(body)})
    res = CliRunner().invoke(_app(), ["--trials", "1", "--max-points", "3", "--llm",
                                      f"{llm_server.url}#test-model"])
    assert res.exit_code == 0, res.output
    assert "clue_no_hint" in res.stdout and "LLM" in res.stdout and "6 calls" in res.stdout
    # "rule" is llm.spec's default, as for every command: the offline methods only
    offline = CliRunner().invoke(_app(), ["--trials", "1", "--max-points", "3", "--llm", "rule"])
    assert offline.exit_code == 0 and "offline methods only" in offline.stdout, offline.output
    bad = CliRunner().invoke(_app(), ["--llm", "nonsense"])
    assert bad.exit_code != 0
