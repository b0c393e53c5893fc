"""Shared fixtures."""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from llm_server import FakeChatServer


@pytest.fixture
def llm_server() -> Iterator[FakeChatServer]:
    """A started loopback OpenAI-compatible server (see ``tests/llm_server.py``).

    Script it with ``llm_server.add(...)``, ``llm_server.responder = f`` or
    ``llm_server.fail_next(...)``, and point a client at ``llm_server.url``.
    """
    with FakeChatServer() as server:
        yield server


@functools.cache
def fault_corpus() -> tuple[list[Any], Path]:
    """The fault benchmark's cases (and the marker file none may create), built once per
    session: test modules parametrize over their names at collection and run them
    later, so the corpus and the fault server its cases point at live for the session."""
    from clue.app.fault_server import FaultServer
    from clue.app.faults import cases

    server = FaultServer().start()
    root = Path(tempfile.mkdtemp(prefix="clue-fault-corpus-"))
    atexit.register(shutil.rmtree, root, True)
    atexit.register(server.stop)
    return cases(root, server, slow=True)


def fault_case_names(prefixes: tuple[str, ...], exclude: tuple[str, ...] = ()) -> list[str]:
    return [c.name for c in fault_corpus()[0] if c.name.startswith(prefixes)
            and c.name not in exclude]
