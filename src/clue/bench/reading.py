"""``clue bench reading``: does the offline task reader propose the kinds a person would?

For each instruction of a word list (``clue/data/reading_words.yaml`` by default, written
for this measurement from everyday knowledge, not from the benchmark's scenes or tasks),
the reader's ranked kinds (what the rule policy queries, in order) are compared with the
kinds a person would accept. The figure is the share of instructions whose first three
kinds hold an accepted one, by type of instruction and by split (``dev``: looked at while
the reader was changed; ``held_out``: only its figure was).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from clue import lexicon
from clue.policy.task_reading import read_task

TOP = 3  # kinds looked at: the first queries the policy would ask
TYPES = ("named", "functional", "place")
SPLITS = ("dev", "held_out")


@dataclass(frozen=True)
class Entry:
    instruction: str
    accept: tuple[str, ...]
    type: str
    split: str


class WordListError(ValueError):
    """A word list that cannot be read, with the file and the entry named."""


def load_word_list(path: Path | None = None) -> list[Entry]:
    """The entries of ``path`` (default: the shipped list), checked field by field."""
    where = str(path) if path else "clue/data/reading_words.yaml"
    try:
        text = (path.read_text(encoding="utf-8") if path else
                (resources.files("clue") / "data" / "reading_words.yaml").read_text("utf-8"))
        data = yaml.safe_load(text)
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise WordListError(f"{where}: cannot read the word list ({e})") from None
    rows = data.get("entries") if isinstance(data, dict) else None
    if not isinstance(rows, list) or not rows:
        raise WordListError(f"{where}: expected a mapping with a non-empty list 'entries'")
    out: list[Entry] = []
    for i, row in enumerate(rows):
        if not isinstance(row, dict):
            raise WordListError(f"{where}: entries[{i}] is not a mapping")
        ins, acc = row.get("instruction"), row.get("accept")
        typ, split = row.get("type", "named"), row.get("split", "dev")
        if not isinstance(ins, str) or not ins.strip():
            raise WordListError(f"{where}: entries[{i}].instruction must be a non-empty string")
        if not isinstance(acc, list) or not acc or not all(isinstance(a, str) for a in acc):
            raise WordListError(f"{where}: entries[{i}].accept must be a non-empty list of "
                                "strings")
        if typ not in TYPES:
            raise WordListError(f"{where}: entries[{i}].type must be one of {', '.join(TYPES)}")
        if split not in SPLITS:
            raise WordListError(f"{where}: entries[{i}].split must be one of "
                                f"{', '.join(SPLITS)}")
        out.append(Entry(ins.strip(), tuple(a.strip().lower() for a in acc), typ, split))
    return out


def accepted(kind: str, accept: tuple[str, ...]) -> bool:
    """Whether a proposed ``kind`` is one of ``accept``: the same words (singular), a
    compound ending in one ("garden spade" for "spade"), or a WordNet kind of one
    ("stepladder" is a ladder)."""
    k = " ".join(lexicon.singular(w) for w in kind.lower().split())
    for a in accept:
        a1 = " ".join(lexicon.singular(w) for w in a.split())
        if k == a1 or k.endswith(" " + a1) or k.replace(" ", "") == a1.replace(" ", ""):
            return True
        key = a1.replace(" ", "_")
        if lexicon.is_a(k, *(f"{key}.n.{n:02d}" for n in (1, 2, 3))):
            return True
    return False


def evaluate_reading(entries: list[Entry], top: int = TOP) -> dict[str, Any]:
    """The share of ``entries`` whose first ``top`` kinds hold an accepted one, overall, by
    type and by split, and each entry's kinds."""
    rows = []
    for e in entries:
        r = read_task(e.instruction)
        kinds = list(dict.fromkeys(r.primary + r.secondary))[:top]
        rows.append({"instruction": e.instruction, "type": e.type, "split": e.split,
                     "kinds": kinds, "hit": any(accepted(k, e.accept) for k in kinds)})

    def share(sel: list[dict[str, Any]]) -> float | None:
        return round(sum(r["hit"] for r in sel) / len(sel), 3) if sel else None

    return {"top": top, "n": len(rows), f"top{top}": share(rows),
            "by_type": {t: share([r for r in rows if r["type"] == t]) for t in TYPES},
            "by_split": {s: share([r for r in rows if r["split"] == s]) for s in SPLITS},
            "entries": rows}
