"""``clue report``: one self-contained HTML page per episode, made from its JSONL log.

The page needs nothing but the log and the pictures beside it (see
:mod:`clue.episode.log`): the task and setup, the outcome and the grader's reason, the
metrics, the top-down picture, then a timeline of steps, each with its action, what came
of it, the hypothesis with what changed since the step before, the camera image of every
inspection, the folded prompt and reply of the LLM call, and the tokens and time it used.
A log cut short by a crash still makes a page: what is missing is said so.

A log is untrusted input (:mod:`clue.episode.log_schema`): records and fields that do
not fit the schema are left out and listed on the page, and pictures are inlined only
from the log's own ``<stem>_files/`` folder, so rendering someone else's log never reads
another file of this machine.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from clue.episode.log import asset_dir
from clue.episode.log_schema import read_checked_log
from clue.outputs import write_text_atomic
from clue.viz.html import bar_chart, esc, img_file, page, table

HYPOTHESIS_LISTS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("confirmed objects", ("confirmed", "objects")),
    ("confirmed regions", ("confirmed", "regions")),
    ("suspects", ("hypothesized", "entities")),
    ("ruled out", ("hypothesized", "ruled_out")),
    ("open questions", ("uncertainties",)),
)


@dataclass
class EpisodeLogData:
    """The records of one episode log, by type."""

    path: Path
    start: dict[str, Any] = field(default_factory=dict)  # task, policy, budget, env, seed...
    steps: list[dict[str, Any]] = field(default_factory=list)
    end: dict[str, Any] | None = None
    grade: dict[str, Any] | None = None
    picture: str | None = None
    problems: list[str] = field(default_factory=list)  # what was left out, and why

    @classmethod
    def read(cls, path: str | Path) -> EpisodeLogData:
        checked = read_checked_log(path)
        data = cls(Path(path), problems=checked.problems)
        for r in checked.records:
            kind = r.get("type")
            if kind == "start":
                data.start = r
            elif kind == "step":
                data.steps.append(r)
            elif kind == "end":
                data.end = r
            elif kind == "grade":
                data.grade = r
            elif kind == "picture":
                data.picture = r.get("topdown")
        if not data.start and not data.steps:
            raise ValueError(f"{path}: not an episode log (no start or step records)")
        return data

    def asset(self, name: str) -> Path | str:
        """The picture ``name`` (relative to the log's folder) if it is a file inside
        the log's own ``_files/`` folder, links resolved; else why not."""
        try:
            root = asset_dir(self.path).resolve()
            p = (self.path.parent / name).resolve()
        except (OSError, ValueError, RuntimeError):
            return "not a usable file name"
        if not p.is_relative_to(root):
            return f"outside {root.name}/, so not read"
        return p

    @property
    def task(self) -> str:
        return str(self.start.get("task") or (self.end or {}).get("task") or "?")


def outcome(data: EpisodeLogData) -> tuple[str, str, bool | None]:
    """(headline, why, success): success is None when there is no grade."""
    end = data.end
    if end is None:
        return ("incomplete", "the log ends before the episode did (a crash or a kill); "
                f"{len(data.steps)} steps were recorded", None)
    if data.grade is not None:
        ok = bool(data.grade.get("success"))
        why = str(data.grade.get("reason", ""))
        if end.get("error"):
            why += f" (error: {end['error']})"
        return ("success" if ok else "failure", why, ok)
    return ("not graded", f"free-form task; the episode ended: {end.get('end_reason', '?')}",
            None)


def _tokens(usage: dict[str, Any] | None) -> int:
    if not usage:
        return 0
    return int(usage.get("prompt_tokens", 0)) + int(usage.get("completion_tokens", 0))


def _picture(data: EpisodeLogData, name: str, alt: str, width: int | None = None) -> str:
    where = data.asset(name)
    if isinstance(where, str):
        return f'<p class="sub">({esc(alt)}: {esc(name)} {esc(where)})</p>'
    return img_file(where, alt, width=width)


def _get(h: dict[str, Any], keys: tuple[str, ...]) -> list[str]:
    v: Any = h
    for k in keys:
        v = v.get(k, {}) if isinstance(v, dict) else {}
    return [str(x) for x in v] if isinstance(v, list) else []


def hypothesis_html(h: dict[str, Any], prev: dict[str, Any] | None) -> str:
    """The hypothesis, with what changed since ``prev`` marked: added items green,
    dropped ones struck through in red, a new goal flagged."""
    if not h:
        return '<div class="hyp">(no hypothesis)</div>'
    prev = prev or {}
    goal = str(h.get("goal", ""))
    changed = " <span class=\"add\">(new)</span>" if prev and prev.get("goal") != goal else ""
    lines = [f"<b>goal</b>: {esc(goal) or '?'}{changed}"]
    for label, keys in HYPOTHESIS_LISTS:
        now, before = _get(h, keys), _get(prev, keys) if prev else []
        items = [f'<span class="add">+{esc(x)}</span>' if prev and x not in before else esc(x)
                 for x in now]
        items += [f'<span class="del">{esc(x)}</span>' for x in before if x not in now]
        if items:
            lines.append(f"<b>{label}</b>: {'; '.join(items)}")
    return '<div class="hyp">' + "<br>".join(lines) + "</div>"


def _details(summary: str, text: str) -> str:
    return f"<details><summary>{esc(summary)}</summary><pre>{esc(text)}</pre></details>"


def _prompt_text(prompt: list[dict[str, str]]) -> str:
    return "\n\n".join(f"── {m.get('role', '?')} ──\n{m.get('content', '')}" for m in prompt)


def step_html(data: EpisodeLogData, s: dict[str, Any], prev: dict[str, Any] | None) -> str:
    insp = s.get("inspection") or None
    cls = "step" + (" rejected" if s.get("rejected") else "") + (" inspect" if insp else "")
    llm_t, vlm_t = _tokens(s.get("llm_usage")), _tokens(s.get("vlm_usage"))
    latency = float((s.get("llm_usage") or {}).get("latency_s", 0.0)) + float(
        (s.get("vlm_usage") or {}).get("latency_s", 0.0))
    tag = '<span class="pill bad">rejected</span>' if s.get("rejected") else ""
    cost = (f'<span class="pill">LLM {s.get("llm_calls", 0)} call(s), {llm_t} tok</span>'
            f'<span class="pill">VLM {vlm_t} tok</span>'
            f'<span class="pill">behaviour {float(s.get("behaviour_s", 0)):.1f} s</span>'
            f'<span class="pill">model {latency:.1f} s</span>'
            f'<span class="pill">wall {float(s.get("wall_s", 0)):.2f} s</span>')
    body = [f'<div class="action">{esc(s.get("action", ""))} {tag}</div>',
            f'<div>{esc(s.get("result", ""))}</div>',
            hypothesis_html(s.get("hypothesis") or {}, prev), f"<div>{cost}</div>"]
    if insp:
        img = (_picture(data, insp["image"], f"camera image of step {s.get('step')}",
                        width=400) if insp.get("image") else "")
        where = ("marker at ({:.0f}, {:.0f})".format(*insp["marker"]) if insp.get("marker")
                 else "no marker (the point was out of view)")
        body.append(f'<div class="cols"><div>{img}</div><div><b>asked</b>: '
                    f'{esc(insp.get("question", ""))}<br><b>{esc(where)}; marker on</b>: '
                    f'{esc(insp.get("marker_on", ""))}<pre>{esc(insp.get("reply", ""))}</pre>'
                    "</div></div>")
    for note in s.get("notes") or []:
        body.append(f'<div class="sub">note: {esc(note)}</div>')
    body.append(_details("observation the policy read", str(s.get("observation", ""))))
    prompt = s.get("prompt") or []
    if s.get("llm_calls"):
        body.append(_details(f"LLM prompt ({len(prompt)} messages)", _prompt_text(prompt)))
        body.append(_details("LLM reply", str(s.get("reply", ""))))
    return (f'<div class="{cls}" id="step-{esc(s.get("step"))}"><div class="n">'
            f'{esc(s.get("step"))}</div><div>{"".join(body)}</div></div>')


def metrics_rows(end: dict[str, Any]) -> list[list[str]]:
    est = " (estimated locally)"
    return [
        ["answer", str(end.get("answer_text") or f"(none: {end.get('end_reason', '?')})")],
        ["answer names (graph nodes)", ", ".join(end.get("answer_nodes") or []) or "-"],
        ["actions", f"{end.get('actions', '?')} ({end.get('end_reason', '?')})"],
        ["time", f"{float(end.get('time_s', 0)):.1f} s (behaviours "
                 f"{float(end.get('behaviour_time_s', 0)):.1f} s + models "
                 f"{float(end.get('model_time_s', 0)):.1f} s); wall "
                 f"{float(end.get('wall_time_s', 0)):.1f} s"],
        ["LLM calls / tokens", f"{end.get('llm_calls', 0)} / {end.get('llm_tokens', 0)} "
                               f"(prompt {end.get('llm_prompt_tokens', 0)}, completion "
                               f"{end.get('llm_completion_tokens', 0)})"
                               + (est if end.get("llm_tokens_estimated") else "")],
        ["VLM calls / tokens", f"{end.get('vlm_calls', 0)} / {end.get('vlm_tokens', 0)}"
                               + (est if end.get("vlm_tokens_estimated") else "")],
        ["inspected", ", ".join(end.get("inspected") or []) or "-"],
        *([["error", str(end["error"])]] if end.get("error") else []),
    ]


def render_report(log: str | Path | EpisodeLogData) -> str:
    """The HTML page of the episode logged at ``log`` (a path, or its records read)."""
    data = log if isinstance(log, EpisodeLogData) else EpisodeLogData.read(log)
    head, why, ok = outcome(data)
    cls = "ok" if ok else "bad" if ok is False or head == "incomplete" else ""
    setup = data.start
    bits = [f"policy <b>{esc(data.start.get('policy', '?'))}</b>"]
    for key, label in (("env", "environment"), ("task_id", "task"), ("task_type", "type"),
                       ("seed", "seed"), ("vlm", "VLM")):
        if setup.get(key) is not None:
            bits.append(f"{label} <b>{esc(setup[key])}</b>")
    if data.start.get("budget") is not None:
        bits.append(f"budget <b>{esc(data.start['budget'])}</b>")
    out = [f"<h1>{esc(data.task)}</h1>", f'<p class="sub">{" · ".join(bits)}</p>',
           f'<div class="card"><span class="{cls}">{esc(head)}</span> — {esc(why)}</div>']
    cols = ['<div><h2>Metrics</h2>']
    if data.end is not None:
        cols.append(table(None, metrics_rows(data.end), numeric_from=2))
    else:
        cols.append('<p class="sub">no end record: no totals</p>')
    cols.append(_cost_charts(data.steps))
    cols.append('</div><div><h2>Top-down</h2>')
    cols.append(_picture(data, data.picture, "top-down picture of the episode")
                if data.picture else '<p class="sub">no top-down picture in this log</p>')
    cols.append("</div>")
    out.append('<div class="cols">' + "".join(cols) + "</div>")
    if data.problems:
        out.append(f"<h2>Left out of this page ({len(data.problems)})</h2>"
                   '<div class="card"><p class="sub">records and fields of the log that do '
                   "not fit its schema</p><pre>" + esc("\n".join(data.problems)) + "</pre></div>")
    out.append(f"<h2>Steps ({len(data.steps)})</h2>")
    prev: dict[str, Any] | None = None
    for s in data.steps:
        out.append(step_html(data, s, prev))
        prev = s.get("hypothesis") or prev
    if data.end and data.end.get("final_hypothesis"):
        out.append("<h2>Final hypothesis</h2>" + hypothesis_html(data.end["final_hypothesis"],
                                                                   None))
    out.append(f'<p class="sub">made by <code>clue report</code> from {esc(data.path.name)}</p>')
    return page(f"CLUE episode: {data.task}", "".join(out))


def _cost_charts(steps: list[dict[str, Any]]) -> str:
    if not steps:
        return ""
    cats = [str(s.get("step")) for s in steps]
    tokens = {"LLM tokens": [float(_tokens(s.get("llm_usage"))) for s in steps],
              "VLM tokens": [float(_tokens(s.get("vlm_usage"))) for s in steps]}
    times = {"behaviour (s)": [float(s.get("behaviour_s", 0.0)) for s in steps],
             "model (s)": [float((s.get("llm_usage") or {}).get("latency_s", 0.0))
                           + float((s.get("vlm_usage") or {}).get("latency_s", 0.0))
                           for s in steps]}
    return (bar_chart("tokens per step", cats, tokens, width=540, height=180)
            + bar_chart("time per step (simulated behaviour, model latency)", cats, times,
                        unit="s", width=540, height=180))


def write_report(log_path: str | Path, out: str | Path) -> Path:
    """Write the page of ``log_path`` to the file ``out`` (whole or not at all:
    :func:`clue.outputs.atomic_path`); returns it."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    return write_text_atomic(out, render_report(log_path))
