"""What a sweep runs: its models (``--llm A,B``, ``--vlm``), how each keeps its calls
(record, replay), and the episodes it plans, one :class:`Job` each.

In a benchmark an LLM or VLM spec is one of a comma-separated list, and two spec forms
change meaning, since a benchmark keeps one recording per episode, not one file:

- ``record:SPEC`` runs SPEC and keeps each episode's calls beside its log
  (``logs/<method>/<task>.llm.jsonl``, ``.vlm.jsonl``); SPEC is everything after
  ``record:``, colons included;
- ``replay:DIR`` (``replay:strict:DIR``) answers each episode from the recording of the
  same episode in DIR, the output folder of a recorded sweep, offline. Its rows carry
  the recorded model's name, so a replayed sweep gives the recorded tables. With
  ``--llm replay:DIR`` every LLM recorded in DIR is replayed.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from clue.bench.store import (
    Setting,
    config_changes,
    key_of,
    log_in,
    read_configs,
    read_store,
    recording_path,
)
from clue.episode.executor import EpisodeConfig
from clue.llm.base import SpecError

if TYPE_CHECKING:
    from clue.bench.records import EpisodeRecord
    from clue.bench.tasks import Task


class SweepError(ValueError):
    """A sweep that cannot run as asked (a recording to replay is missing, an engine
    cannot start); the message says what and why, before any episode runs."""

RUN, RECORD, REPLAY = "run", "record", "replay"
PARTS = ("llm", "vlm")
BENCH_FORMS = {
    "llm": ("rule", "openai:MODEL", "openai:MODEL@URL", "URL#MODEL", "URL", "scripted:PATH",
            "record:SPEC", "replay:DIR"),
    "vlm": ("sim", "openai:MODEL", "openai:MODEL@URL", "URL#MODEL", "URL", "record:SPEC",
            "replay:DIR"),
}


@dataclass(frozen=True)
class Part:
    """The LLM or the VLM of a model: what runs, how its calls are kept, and the name
    its rows carry (the spec, record:/replay: taken off and secrets scrubbed)."""

    label: str
    spec: str = ""  # what runs (run, record); empty for a replay
    mode: str = RUN
    source: Path | None = None  # replay: the recorded sweep's folder
    strict: bool = False

    def __post_init__(self) -> None:
        if not self.spec and self.mode != REPLAY:
            object.__setattr__(self, "spec", self.label)


@dataclass(frozen=True)
class Model:
    """One model of a sweep: its LLM and its VLM."""

    llm: Part = field(default_factory=lambda: Part("rule"))
    vlm: Part = field(default_factory=lambda: Part("sim"))

    def part(self, name: str) -> Part:
        return self.llm if name == "llm" else self.vlm


@dataclass(frozen=True)
class Job:
    """One episode to run: a method on a task with a seed, a model and a budget.
    ``tag`` names its files apart from other settings' (empty: the plain names);
    ``replay`` maps a replayed part to the recording it answers from."""

    method: str
    task: Task
    seed: int
    model: Model = field(default_factory=Model)
    budget: int = EpisodeConfig.budget
    config_hash: str = ""
    tag: str = ""
    replay: tuple[tuple[str, Path], ...] = ()

    @property
    def setting(self) -> Setting:
        return Setting(self.model.llm.label, self.model.vlm.label, self.budget,
                       self.config_hash)

    @property
    def key(self) -> tuple[str, str, int, int, str, str, str]:
        s = self.setting
        return (self.method, self.task.id, self.seed, s.budget, s.llm, s.vlm, s.config_hash)


# --------------------------------------------------------------------------- specs


def _is_spec(text: str, part: str) -> bool:
    """Whether ``text`` is a whole spec of ``part`` by its form (nothing is built)."""
    from clue.config.specs import parse_endpoint

    text = text.strip()
    if part == "llm" and (text == "manual" or (text.startswith("scripted:")
                                               and text.removeprefix("scripted:").strip())):
        return True
    if part == "vlm" and text == "sim":
        return True
    try:
        return parse_endpoint(text, part.upper()) is not None
    except SpecError:
        return False


def _recorded_labels(folder: Path, part: str) -> list[str]:
    rows = read_store(folder)
    return list(dict.fromkeys(getattr(r, part) for r in rows
                              if recording_path(log_in(folder, r), part).is_file()))


def parse_parts(text: str, part: str) -> list[Part]:
    """The comma-separated specs of ``--llm`` or ``--vlm`` in a benchmark; a
    ``replay:DIR`` stands for every model of that part recorded in DIR."""
    from clue.llm.record import is_recorded, scrub_spec

    kind, forms = part.upper(), BENCH_FORMS[part]
    items = [s.strip() for s in text.split(",") if s.strip()]
    if not items:
        raise SpecError(text, kind, forms, "give at least one spec")
    out: list[Part] = []
    for item in items:
        if item.startswith("record:"):
            inner = item.removeprefix("record:").strip()
            head, colon, tail = inner.rpartition(":")
            if colon and tail.strip().endswith(".jsonl") and _is_spec(head, part):
                raise SpecError(item, kind, forms, "a benchmark keeps one recording per "
                                "episode, beside its log: give record:SPEC, without :FILE")
            if not inner or is_recorded(inner):
                raise SpecError(item, kind, forms, "expected record:SPEC with SPEC a spec "
                                "that neither records nor replays")
            out.append(Part(scrub_spec(inner), inner, RECORD))
        elif item.startswith("replay:"):
            rest = item.removeprefix("replay:").strip()
            strict = rest.startswith("strict:")
            folder = Path(rest.removeprefix("strict:").strip())
            if not folder.is_dir():
                why = ("replays one episode; a benchmark replays the output folder of a "
                       "recorded sweep: replay:DIR" if folder.suffix == ".jsonl" else
                       "is not a folder; a benchmark replays the output folder of a "
                       "recorded sweep: replay:DIR")
                raise SpecError(item, kind, forms, f"{folder} {why}")
            labels = _recorded_labels(folder, part)
            if not labels:
                raise SpecError(item, kind, forms, f"{folder} holds no {kind} recordings "
                                f"(record a sweep with --{part} record:SPEC)")
            out += [Part(label, "", REPLAY, folder, strict) for label in labels]
        else:
            out.append(Part(scrub_spec(item), item))
    return list(dict.fromkeys(out))


def models_of(llm: str, vlm: str) -> list[Model]:
    """The models of the ``llm`` and ``vlm`` spec lists (:func:`combine`)."""
    return combine(parse_parts(llm, "llm"), parse_parts(vlm, "vlm"))


def combine(llms: Sequence[Part], vlms: Sequence[Part]) -> list[Model]:
    """Every LLM with every VLM; where both replay one folder, the pairs it recorded."""
    sources = {p.source for p in (*llms, *vlms)}
    if len(sources) == 1 and None not in sources:
        (folder,) = sources
        assert folder is not None
        pairs = {(r.llm, r.vlm) for r in read_store(folder)}
        models = [Model(a, b) for a, b in itertools.product(llms, vlms)
                  if (a.label, b.label) in pairs]
        return models or [Model(a, b) for a, b in itertools.product(llms, vlms)]
    return [Model(a, b) for a, b in itertools.product(llms, vlms)]


# --------------------------------------------------------------------------- jobs


def plan(methods: Sequence[str], tasks: Sequence[Task], seeds: int, models: Sequence[Model],
         budget: int, config_hash: str, tagged: bool) -> list[Job]:
    """Every episode of the sweep, model by model, then method, task and seed; with
    ``tagged`` each file name carries its setting (more than one in the folder)."""
    jobs = []
    for model in models:
        for m in methods:
            for t in tasks:
                for k in range(seeds):
                    job = Job(m, t, k, model, budget, config_hash)
                    jobs.append(job if not tagged else
                                Job(m, t, k, model, budget, config_hash, job.setting.tag()))
    return jobs


def with_replays(jobs: Sequence[Job], hashed: dict[str, object]) -> list[Job]:
    """``jobs`` with the recording each replayed part answers from: the same episode
    (method, task, seed, budget, models, config) in the recorded folder. A missing one
    is a :class:`SweepError` saying which, and why, before anything runs."""
    indexes: dict[Path, dict[tuple[str, str, int, int, str, str, str], EpisodeRecord]] = {}
    out: list[Job] = []
    missing: list[str] = []
    for job in jobs:
        replay: list[tuple[str, Path]] = []
        for name in PARTS:
            part = job.model.part(name)
            if part.mode != REPLAY:
                continue
            assert part.source is not None
            if part.source not in indexes:
                indexes[part.source] = {key_of(r): r for r in read_store(part.source)}
            rows = indexes[part.source]
            row = rows.get(job.key)
            if row is None:
                missing.append(_why_missing(job, part.source, rows, hashed))
                continue
            file = recording_path(log_in(part.source, row), name)
            if not file.is_file():
                missing.append(f"{part.source}: the {name.upper()} recording {file} of "
                               f"{job.method} on {job.task.id} seed {job.seed} is missing")
                continue
            replay.append((name, file.resolve()))
        out.append(Job(job.method, job.task, job.seed, job.model, job.budget,
                       job.config_hash, job.tag, tuple(replay)))
    if missing:
        more = f" (and {len(missing) - 1} more episodes)" if len(missing) > 1 else ""
        raise SweepError(f"cannot replay: {missing[0]}{more}")
    return out


def _why_missing(job: Job, folder: Path, rows: dict[tuple[str, str, int, int, str, str, str],
                                                     EpisodeRecord],
                 hashed: dict[str, object]) -> str:
    what = (f"{job.method} on {job.task.id} seed {job.seed} (budget {job.budget}, LLM "
            f"{job.model.llm.label}, VLM {job.model.vlm.label})")
    near = [r for k, r in rows.items() if k[:6] == job.key[:6]]
    if near:
        old = read_configs(folder).get(near[0].config_hash)
        change = config_changes(old, hashed) if old is not None else "its config is not kept"
        return (f"{folder} recorded {what} with another config ({change}); replay it with "
                "the config it was recorded with")
    return f"{folder} holds no recording of {what}"
