"""Shared fixtures."""

from __future__ import annotations

from collections.abc import Iterator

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
