"""The package's structure holds: nothing parses back the text the runner makes of its own
typed values (graph ops, actions, statuses, reasons), and the typed values stay typed. (The
layer and no-cycle contracts are import-linter's, run by `make test`: pyproject.toml.)"""

from __future__ import annotations

import ast
import dataclasses
import typing
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "clue"
# Fields whose text the runner writes from typed values: reading them back as text would
# make behaviour hang on wording.
TYPED = {"reason", "status", "role", "action", "kind", "summary", "changes", "ops",
         "pending_ops"}
STR_METHODS = {"startswith", "endswith", "partition", "rpartition", "split", "rsplit",
               "find", "rfind", "index", "removeprefix", "removesuffix"}
RE_FUNCS = {"match", "search", "fullmatch", "findall", "finditer", "sub", "split"}


def _typed_field(node: ast.AST) -> str | None:
    """``x.reason`` (and the like): the typed field an expression reads as text."""
    if isinstance(node, ast.Attribute) and node.attr in TYPED:
        return node.attr
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "str" \
            and node.args and isinstance(node.args[0], ast.Attribute) \
            and node.args[0].attr in TYPED:
        return node.args[0].attr
    return None


def _parse_backs(path: Path) -> list[str]:
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if not isinstance(node, ast.Call) or not isinstance(node.func, ast.Attribute):
            continue
        f = node.func
        if f.attr in STR_METHODS and (field := _typed_field(f.value)):
            found.append(f"{path.relative_to(SRC)}:{node.lineno}: .{field}.{f.attr}(...)")
        if isinstance(f.value, ast.Name) and f.value.id == "re" and f.attr in RE_FUNCS:
            for arg in node.args[1:]:
                if field := _typed_field(arg):
                    found.append(f"{path.relative_to(SRC)}:{node.lineno}: re.{f.attr}(..., "
                                 f"{field})")
    return found


def test_no_typed_value_is_parsed_back_from_its_text() -> None:
    found = [hit for p in sorted(SRC.rglob("*.py")) for hit in _parse_backs(p)]
    assert found == []


def test_the_check_catches_a_parse_back(tmp_path: Path) -> None:
    """The check above can fail: the forms it looks for are found."""
    bad = tmp_path / "bad.py"
    bad.write_text("import re\n"
                   "def f(n, last):\n"
                   "    a = n.reason.startswith('uncovered when')\n"
                   "    b = re.match(r'query', last.action)\n"
                   "    c = str(last.action).partition('(')\n")
    global SRC
    saved, SRC = SRC, tmp_path
    try:
        assert len(_parse_backs(bad)) == 3
    finally:
        SRC = saved


@pytest.mark.parametrize(("owner", "field", "kind"), [
    ("clue.policy.observation:ActionOutcome", "action", "Action"),
    ("clue.policy.observation:Observation", "changes", "Changes"),
    ("clue.graph:Node", "reason", "Reason"),
    ("clue.graph:Node", "status", "Status"),
    ("clue.graph:Node", "role", "Role"),
])
def test_typed_values_stay_typed(owner: str, field: str, kind: str) -> None:
    import importlib

    module, cls = owner.split(":")
    t = getattr(importlib.import_module(module), cls)
    (f,) = [f for f in dataclasses.fields(t) if f.name == field]
    assert kind in str(f.type), f"{cls}.{field} is {f.type}"


def test_graph_ops_are_typed_values() -> None:
    from clue.graph import AddNode, Graph, Op

    g = Graph()
    g.add_object("barrel_1", (1.0, 2.0))
    (op,) = g.flush_ops()
    assert isinstance(op, AddNode) and op.name == "barrel_1"
    assert isinstance(op, typing.get_args(Op))
