"""Build an LLM or VLM backend from one short string, as typed on the command line.

Spec syntax (the same for LLMs and VLMs where it applies):

==============================  ======================================================
``openai:MODEL``                OpenAI's API (key in ``$OPENAI_API_KEY``), e.g.
                                ``openai:gpt-5.1``
``openai:MODEL@URL``            MODEL on any OpenAI-compatible server, e.g.
                                ``openai:llama3.2:3b@http://localhost:11434/v1``
``URL#MODEL``                   the same, URL first, e.g.
                                ``http://localhost:8000/v1#qwen2.5-7b`` (vLLM)
``URL``                         the one model the server serves (asked on first use),
                                e.g. ``http://localhost:8080/v1`` (llama.cpp)
``scripted:PATH``               LLM only: replay replies from a .jsonl or YAML file
``manual``                      LLM only: type each reply at the terminal
``sim``                         VLM only: the simulated VLM (needs the ground truth)
``record:SPEC:FILE``            SPEC, every call kept in FILE (``.jsonl``), e.g.
                                ``record:openai:gpt-5.1:run.jsonl``; FILE is what
                                follows the *last* colon, so SPEC may hold colons
                                (``record:http://localhost:8000/v1#qwen:run.jsonl``)
                                and FILE may not
``replay:FILE``                 replay a recording offline, warning where the run
                                diverges; ``replay:strict:FILE`` stops there instead
==============================  ======================================================

A URL without a path gets ``/v1`` appended. ``rule`` (the offline policy) is a policy,
not an LLM, and is chosen before any LLM is built.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from clue.llm.base import LLM, SpecError
from clue.redact import register_url_secrets

if TYPE_CHECKING:
    from clue.vlm.base import VLM
    from clue.world.truth import GroundTruth

LLM_FORMS = ("openai:MODEL", "openai:MODEL@URL", "URL#MODEL", "URL", "scripted:PATH", "manual",
             "record:SPEC:FILE", "replay:FILE")
VLM_FORMS = ("sim", "openai:MODEL", "openai:MODEL@URL", "URL#MODEL", "URL", "record:SPEC:FILE",
             "replay:FILE")

_URL = re.compile(r"^https?://[^/\s#]+[^\s#]*$")
_AT_URL = re.compile(r"^(?P<model>[^@\s]+)@(?P<url>https?://\S+)$")


@dataclass(frozen=True)
class Endpoint:
    """Where an OpenAI-compatible model lives; ``base_url=None`` is OpenAI itself."""

    model: str | None
    base_url: str | None


def parse_endpoint(spec: str, kind: str = "LLM",
                   forms: tuple[str, ...] = LLM_FORMS) -> Endpoint | None:
    """The endpoint an ``openai:`` or URL spec names; None for any other spec. A URL's
    password is registered as a secret (:mod:`clue.redact`) before anything can echo it."""
    spec = spec.strip()
    if "://" in spec:
        register_url_secrets(spec)
    if spec.startswith("openai:"):
        rest = spec.removeprefix("openai:")
        if (m := _AT_URL.match(rest)) is not None:
            if not _host(m["url"]):
                raise SpecError(spec, kind, forms, f"{m['url']!r} names no host")
            return Endpoint(m["model"], m["url"])
        if not rest or "@" in rest or any(c.isspace() for c in rest):
            raise SpecError(spec, kind, forms, "expected a model name after 'openai:'")
        return Endpoint(rest, None)
    if spec.startswith(("http://", "https://")):
        url, _, model = spec.partition("#")
        if not _URL.match(url) or not _host(url):
            raise SpecError(spec, kind, forms, f"{url!r} is not a URL")
        if "#" in spec and not model.strip():
            raise SpecError(spec, kind, forms, "expected a model name after '#'")
        return Endpoint(model.strip() or None, url)
    return None


def _host(url: str) -> str | None:
    from urllib.parse import urlsplit

    try:
        return urlsplit(url).hostname
    except ValueError:  # a bracketed host that is no IPv6 address, a bad port
        return None


def make_llm(spec: str, **options: Any) -> LLM:
    """An LLM from a spec (see the module docstring).

    ``options`` go to :class:`~clue.llm.openai_compat.OpenAICompatLLM` (temperature,
    reasoning_effort, api_key_env, timeout_s, max_tries, ...); the offline backends
    have no such settings and ignore them.
    """
    spec = spec.strip()
    if spec.startswith("replay:"):
        from clue.llm.record import ReplayLLM, split_replay

        return ReplayLLM(*split_replay(spec, "LLM", LLM_FORMS))
    if spec.startswith("record:"):
        from clue.llm.record import RecordingLLM, split_record

        inner, file = split_record(spec, "LLM", LLM_FORMS)
        # The recorded backend first: a bad SPEC fails before the file is checked.
        return RecordingLLM(make_llm(inner, **options), file, inner)
    if spec == "manual":
        from clue.llm.manual import ManualLLM

        return ManualLLM()
    if spec.startswith("scripted:"):
        path = spec.removeprefix("scripted:").strip()
        if not path:
            raise SpecError(spec, "LLM", LLM_FORMS, "expected a file path after 'scripted:'")
        from clue.llm.scripted import ScriptedLLM

        return ScriptedLLM(path)
    if spec == "rule":
        raise SpecError(spec, "LLM", LLM_FORMS,
                        "'rule' is the offline rule-based policy, not an LLM backend")
    endpoint = parse_endpoint(spec, "LLM", LLM_FORMS)
    if endpoint is None:
        raise SpecError(spec, "LLM", LLM_FORMS)
    from clue.llm.openai_compat import OpenAICompatLLM

    return OpenAICompatLLM(endpoint.model, endpoint.base_url, **options)


def vlm_is_sim(spec: str) -> bool:
    """Whether ``spec`` runs the simulated VLM (alone or recorded), which takes no
    server-client options."""
    spec = spec.strip()
    if spec.startswith("record:"):
        from clue.llm.record import split_record

        spec = split_record(spec, "VLM", VLM_FORMS)[0]
    return spec == "sim"


def make_vlm(spec: str, truth: GroundTruth | None = None, **options: Any) -> VLM:
    """A VLM from a spec; ``sim`` needs the simulator's ``truth``.

    ``options`` go to the backend's constructor (``SimVLM`` or ``OpenAICompatVLM``).
    """
    spec = spec.strip()
    if spec.startswith("replay:"):  # needs neither the truth nor the options
        from clue.llm.record import split_replay
        from clue.vlm.record import ReplayVLM

        return ReplayVLM(*split_replay(spec, "VLM", VLM_FORMS))
    if spec.startswith("record:"):
        from clue.llm.record import split_record
        from clue.vlm.record import RecordingVLM

        inner, file = split_record(spec, "VLM", VLM_FORMS)
        return RecordingVLM(make_vlm(inner, truth, **options), file, inner)
    if spec == "sim":
        if truth is None:
            raise SpecError(spec, "VLM", VLM_FORMS,
                            "the simulated VLM answers from the simulator's ground truth, "
                            "so it runs only in simulation")
        from clue.vlm.sim import SimVLM

        return SimVLM(truth, **options)
    endpoint = parse_endpoint(spec, "VLM", VLM_FORMS)
    if endpoint is None:
        raise SpecError(spec, "VLM", VLM_FORMS)
    from clue.vlm.openai_compat import OpenAICompatVLM

    return OpenAICompatVLM(endpoint.model, endpoint.base_url, **options)
