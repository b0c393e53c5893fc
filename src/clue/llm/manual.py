"""A person plays the LLM: the prompt is shown, the reply typed, for debugging prompts.

Reading a prompt the way the model gets it, and answering it by hand, is the quickest
way to find out whether the prompt carries what a policy needs.
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any, TextIO

from rich.console import Console
from rich.panel import Panel
from rich.text import Text

from clue.llm.base import LLMError, Message, Reply, Usage
from clue.llm.tokens import count_messages, count_tokens

END = "."  # a line with only this ends the reply


class ManualLLM:
    """Prompts go to ``console``; replies come from ``stdin``, ending with a ``.`` line.

    Both streams are injectable so that tests can drive it.
    """

    def __init__(self, stdin: TextIO | None = None, console: Console | None = None,
                 name: str = "manual") -> None:
        self.stdin = stdin if stdin is not None else sys.stdin
        self.console = console if console is not None else Console()
        self.name = name

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> Reply:
        for i, m in enumerate(messages):
            # Text, not markup: prompts are full of [brackets] that rich would eat.
            self.console.print(Panel(Text(m.content), title=f"{i + 1}. {m.role}",
                                     title_align="left"))
        if schema is not None:
            self.console.print(Panel(Text(json.dumps(schema, indent=2)),
                                     title="the reply must be JSON following this schema",
                                     title_align="left"))
        self.console.print(f"Type the reply; end it with a line containing only '{END}'.")
        start = time.perf_counter()
        lines: list[str] = []
        while True:
            line = self.stdin.readline()
            if not line:  # end of input
                if not lines:
                    raise LLMError("manual LLM: input ended before a reply was typed")
                break
            line = line.rstrip("\r\n")
            if line == END:
                break
            lines.append(line)
        text = "\n".join(lines)
        usage = Usage(count_messages(messages), count_tokens(text),
                      time.perf_counter() - start, estimated=True)
        return Reply(text, usage)
