"""Replay recorded replies, so tests and demos run the real loop with no model.

A script is a list of replies, in code or in a file: JSONL (one JSON value per line)
or a YAML list. A string is the reply as is; any other value (a mapping, say, one
recorded policy reply) is sent as its JSON text. Tokens are counted locally
(``estimated=True``) so that the metrics of a replayed run are the real counts of the
text that was exchanged.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from clue.files import InputFileError, load_yaml
from clue.llm.base import LLMError, Message, Reply, Usage, read_text
from clue.llm.tokens import count_messages, count_tokens


def _as_text(value: object) -> str:
    return value if isinstance(value, str) else json.dumps(value, ensure_ascii=False)


def load_replies(path: str | Path) -> list[str]:
    """Read a script file; ``.jsonl`` is JSON lines, anything else a YAML list."""
    path = Path(path)
    text = read_text(path, "scripted-reply file", "save it as UTF-8")
    if path.suffix == ".jsonl":
        out = []
        for n, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                out.append(_as_text(json.loads(line)))
            except json.JSONDecodeError as e:
                raise LLMError(f"{path}:{n}: not a JSON value ({e.msg}); each line of a "
                               ".jsonl script is one reply, e.g. a JSON string") from None
            except RecursionError:
                raise LLMError(f"{path}:{n}: nested too deeply") from None
        return out
    try:
        data = load_yaml(text, path)
    except InputFileError as e:
        raise LLMError(str(e)) from None
    if not isinstance(data, list):
        raise LLMError(f"{path}: a scripted-reply file must be a YAML list of replies "
                       "(or use .jsonl, one JSON value per line)")
    return [_as_text(v) for v in data]


class ScriptedLLM:
    """Returns the next scripted reply on each call and records the prompts it got."""

    def __init__(self, replies: Sequence[Any] | str | Path, name: str = "scripted") -> None:
        if isinstance(replies, str | Path):
            self.source = str(replies)
            self.replies = load_replies(replies)
        else:
            self.source = "a list in code"
            self.replies = [_as_text(r) for r in replies]
        self.name = name
        self.calls: list[list[Message]] = []  # the prompt of every call, for tests

    @property
    def remaining(self) -> int:
        return len(self.replies) - len(self.calls)

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply:
        n = len(self.calls)
        if n >= len(self.replies):
            raise LLMError(f"scripted LLM ran out of replies: call {n + 1} asked for one, but "
                           f"the script ({self.source}) has only {len(self.replies)}")
        self.calls.append(list(messages))
        text = self.replies[n]
        return Reply(text, Usage(count_messages(messages), count_tokens(text), 0.0, estimated=True))
