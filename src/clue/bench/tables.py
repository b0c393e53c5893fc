"""Tables 1 and 2 of the paper from per-episode rows, as Markdown, CSV, JSON and rich.

Table 1 (§5.3): rows are methods; success by task type as percentages, then actions,
time, LLM calls/tokens and VLM calls/tokens as mean ± std over the method's episodes.
Table 2 (§5.4): CLUE against DAAAM on the lab tasks only, success by type and model use.

Conventions, so that numbers can be compared with the paper's:

- success counts every episode, crashed ones as failures; a task type with no
  episodes is ``null`` in JSON and "–" in the tables (not 0%);
- the other metrics average the episodes that measured them: one that raised before
  finishing has no action count and is left out of those means, not counted as zero;
- std is the population standard deviation (ddof=0), so one episode gives ± 0.0;
- tokens are in thousands; a method whose counts come from the local o200k_base
  tokenizer rather than an API's usage report is flagged, and the tables say so.
"""

from __future__ import annotations

import csv
import json
import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table

    from clue.bench.harness import BenchResults, EpisodeRecord

# The JSON keys of the success columns and the task types they count.
SUCCESS_KEYS: dict[str, str] = {"dis": "disambiguation", "func": "functional",
                                "occl": "occlusion"}
# JSON key -> (record field, divisor): what the mean ± std columns average.
METRICS: dict[str, tuple[str, float]] = {
    "actions": ("actions", 1.0),
    "time_s": ("time_s", 1.0),
    "llm_calls": ("llm_calls", 1.0),
    "llm_tokens_k": ("llm_tokens", 1000.0),
    "vlm_calls": ("vlm_calls", 1.0),
    "vlm_tokens_k": ("vlm_tokens", 1000.0),
}
HEADERS: dict[str, str] = {
    "dis": "Dis.", "func": "Func.", "occl": "Occl.", "all": "All",
    "actions": "Actions", "time_s": "Time (s)", "llm_calls": "LLM Calls",
    "llm_tokens_k": "LLM Tok. (k)", "vlm_calls": "VLM Calls", "vlm_tokens_k": "VLM Tok. (k)",
}
TABLE1_COLUMNS: tuple[str, ...] = ("dis", "func", "occl", "all", "actions", "time_s",
                                   "llm_calls", "llm_tokens_k", "vlm_calls", "vlm_tokens_k")
TABLE2_COLUMNS: tuple[str, ...] = ("dis", "func", "occl", "llm_calls", "llm_tokens_k",
                                   "vlm_calls", "vlm_tokens_k")
TABLE2_METHODS: tuple[str, ...] = ("clue", "daaam")
LAB_ENV = "lab"  # Table 2 uses the tasks of this environment only, as in the paper
DISPLAY: dict[str, str] = {"clue": "CLUE", "oracle": "Oracle", "nlmaps": "NLMaps",
                           "daaam": "DAAAM"}
NONE_MARK = "–"
EST_MARK = "†"
ESTIMATE_NOTE = (f"{EST_MARK} Token counts are estimates: counted locally with the "
                 "o200k_base tokenizer, not reported by an API.")
TYPES_NOTE = ("Success by task type: object disambiguation (Dis.), functional inference "
              "(Func.), occlusion reasoning (Occl.); other columns are mean ± std (population) "
              "over each method's episodes.")


def display_name(method: str) -> str:
    return DISPLAY.get(method, method)


# --------------------------------------------------------------------------- numbers


def _mean_std(values: Sequence[float]) -> dict[str, float | None]:
    if not values:
        return {"mean": None, "std": None}
    m = math.fsum(values) / len(values)
    var = math.fsum((v - m) ** 2 for v in values) / len(values)
    return {"mean": m, "std": math.sqrt(var)}


def _rate(rows: Sequence[EpisodeRecord]) -> float | None:
    return sum(r.success for r in rows) / len(rows) if rows else None


def _method_order(rows: Iterable[EpisodeRecord], methods: Sequence[str]) -> list[str]:
    order = list(dict.fromkeys(methods))
    order += [m for m in dict.fromkeys(r.method for r in rows) if m not in order]
    return order


def aggregate(rows: Sequence[EpisodeRecord], methods: Sequence[str]) -> dict[str, Any]:
    """``{method: {"success": {...}, "actions": {"mean", "std"}, ..., "episodes",
    "tokens_estimated"}}``: the Table 1 numbers (and, given lab rows, Table 2's)."""
    out: dict[str, Any] = {}
    for method in _method_order(rows, methods):
        mine = [r for r in rows if r.method == method]
        success: dict[str, float | None] = {
            key: _rate([r for r in mine if r.type == t]) for key, t in SUCCESS_KEYS.items()}
        success["all"] = _rate(mine)
        entry: dict[str, Any] = {"success": success}
        for key, (attr, div) in METRICS.items():
            vals = [float(v) / div for r in mine if (v := getattr(r, attr)) is not None]
            entry[key] = _mean_std(vals)
        entry["episodes"] = len(mine)
        entry["tokens_estimated"] = any(r.llm_tokens_estimated or r.vlm_tokens_estimated
                                        for r in mine)
        out[method] = entry
    return out


def lab_rows(rows: Sequence[EpisodeRecord]) -> list[EpisodeRecord]:
    return [r for r in rows if r.env == LAB_ENV]


def table2_aggregate(rows: Sequence[EpisodeRecord], methods: Sequence[str]) -> dict[str, Any]:
    """Table 2: the CLUE and DAAAM rows of :func:`aggregate` over the lab tasks."""
    ran = [m for m in TABLE2_METHODS if m in methods or any(r.method == m for r in rows)]
    lab = [r for r in lab_rows(rows) if r.method in ran]
    return aggregate(lab, ran)


def _estimated(rows: Sequence[EpisodeRecord], method: str) -> tuple[bool, bool]:
    mine = [r for r in rows if r.method == method]
    return (any(r.llm_tokens_estimated for r in mine),
            any(r.vlm_tokens_estimated for r in mine))


# --------------------------------------------------------------------------- cells


def fmt_pct(x: float | None) -> str:
    return NONE_MARK if x is None else f"{100.0 * x:.1f}%"


def fmt_mean_std(ms: dict[str, float | None]) -> str:
    m, s = ms["mean"], ms["std"]
    if m is None or s is None:
        return NONE_MARK
    return f"{m:.1f} ± {s:.1f}"


def table_cells(agg: dict[str, Any], columns: Sequence[str],
                rows: Sequence[EpisodeRecord] = ()) -> list[list[str]]:
    """One list of cell strings per method: its name, then ``columns``. Token cells
    get the estimate mark when ``rows`` show that the method's counts were estimated."""
    out: list[list[str]] = []
    for method, entry in agg.items():
        llm_est, vlm_est = _estimated(rows, method)
        cells = [display_name(method)]
        for col in columns:
            if col in entry["success"]:
                cells.append(fmt_pct(entry["success"][col]))
                continue
            cell = fmt_mean_std(entry[col])
            if (col == "llm_tokens_k" and llm_est) or (col == "vlm_tokens_k" and vlm_est):
                cell += EST_MARK
            cells.append(cell)
        out.append(cells)
    return out


def _header(col: str) -> str:
    return f"Success {HEADERS[col]}" if col in SUCCESS_KEYS or col == "all" else HEADERS[col]


def _any_estimated(agg: dict[str, Any]) -> bool:
    return any(e["tokens_estimated"] for e in agg.values())


def markdown_table(agg: dict[str, Any], columns: Sequence[str], caption: str,
                   rows: Sequence[EpisodeRecord] = ()) -> str:
    """A GitHub Markdown table with its caption and, if needed, the estimate footnote."""
    heads = ["Method", *(_header(c) for c in columns)]
    lines = ["| " + " | ".join(heads) + " |",
             "|:--|" + "|".join("--:" for _ in columns) + "|"]
    lines += ["| " + " | ".join(cells) + " |" for cells in table_cells(agg, columns, rows)]
    if not agg:
        lines.append("| (no episodes) |" + "|".join(" " for _ in columns) + "|")
    lines += ["", caption]
    if _any_estimated(agg):
        lines += ["", ESTIMATE_NOTE]
    return "\n".join(lines) + "\n"


def _episode_counts(agg: dict[str, Any]) -> str:
    counts = {e["episodes"] for e in agg.values()}
    return str(counts.pop()) if len(counts) == 1 else "varying numbers of"


def table1_caption(agg: dict[str, Any], llm: str = "", vlm: str = "") -> str:
    backend = f" LLM: `{llm}`, VLM: `{vlm}`." if llm or vlm else ""
    return (f"**Table 1.** Baseline comparison over {_episode_counts(agg)} episodes per "
            f"method. {TYPES_NOTE}{backend}")


def table2_caption(agg: dict[str, Any], llm: str = "", vlm: str = "") -> str:
    backend = f" LLM: `{llm}`, VLM: `{vlm}`." if llm or vlm else ""
    return (f"**Table 2.** Map retrieval: CLUE and DAAAM on the {LAB_ENV} tasks only "
            f"({_episode_counts(agg)} episodes per method). {TYPES_NOTE}{backend}")


# --------------------------------------------------------------------------- files


def _csv_value(v: Any) -> Any:
    return "" if v is None else v


def aggregate_csv_rows(agg: dict[str, Any], columns: Sequence[str]) -> list[dict[str, Any]]:
    """Machine-readable table rows: plain numbers (fractions, k tokens), no formatting."""
    out = []
    for method, e in agg.items():
        row: dict[str, Any] = {"method": method, "episodes": e["episodes"]}
        for col in columns:
            if col in e["success"]:
                row[f"success_{col}"] = e["success"][col]
            else:
                row[f"{col}_mean"] = e[col]["mean"]
                row[f"{col}_std"] = e[col]["std"]
        row["tokens_estimated"] = e["tokens_estimated"]
        out.append(row)
    return out


def _write_csv(path: Path, rows: list[dict[str, Any]], fields: Sequence[str]) -> None:
    with path.open("w", encoding="utf-8", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(fields))
        w.writeheader()
        for r in rows:
            w.writerow({k: _csv_value(r.get(k)) for k in fields})


def _agg_fields(columns: Sequence[str]) -> list[str]:
    fields = ["method", "episodes"]
    for col in columns:
        if col in SUCCESS_KEYS or col == "all":
            fields.append(f"success_{col}")
        else:
            fields += [f"{col}_mean", f"{col}_std"]
    return [*fields, "tokens_estimated"]


def write_outputs(results: BenchResults, out_dir: Path) -> dict[str, Path]:
    """``table1.md``, ``table2.md``, ``episodes.csv``, ``table1.csv``, ``table2.csv`` and
    ``results.json`` in ``out_dir``; returns what was written, by name."""
    from clue.bench.harness import EpisodeRecord

    out_dir.mkdir(parents=True, exist_ok=True)
    rows = results.episodes
    agg1 = aggregate(rows, results.methods)
    agg2 = table2_aggregate(rows, results.methods)
    paths = {name: out_dir / name for name in
             ("table1.md", "table2.md", "episodes.csv", "table1.csv", "table2.csv",
              "results.json")}
    paths["table1.md"].write_text(markdown_table(
        agg1, TABLE1_COLUMNS, table1_caption(agg1, results.llm, results.vlm), rows),
        encoding="utf-8")
    paths["table2.md"].write_text(markdown_table(
        agg2, TABLE2_COLUMNS, table2_caption(agg2, results.llm, results.vlm), rows),
        encoding="utf-8")
    ep_fields = list(EpisodeRecord.__dataclass_fields__)
    _write_csv(paths["episodes.csv"], [asdict(r) for r in rows], ep_fields)
    _write_csv(paths["table1.csv"], aggregate_csv_rows(agg1, TABLE1_COLUMNS),
               _agg_fields(TABLE1_COLUMNS))
    _write_csv(paths["table2.csv"], aggregate_csv_rows(agg2, TABLE2_COLUMNS),
               _agg_fields(TABLE2_COLUMNS))
    doc = {
        "meta": {"methods": results.methods, "tasks": results.task_ids, "llm": results.llm,
                 "vlm": results.vlm, "workers": results.workers,
                 "wall_s": results.wall_s, "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                 **results.meta},
        "episodes": [asdict(r) for r in rows],
        "aggregate": agg1,
        "table2": agg2,
    }
    paths["results.json"].write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    return paths


# --------------------------------------------------------------------------- terminal


def rich_table(agg: dict[str, Any], columns: Sequence[str], title: str, caption: str,
               rows: Sequence[EpisodeRecord] = ()) -> Table:
    from rich.table import Table

    t = Table(title=title, caption=caption, caption_justify="left")
    t.add_column("Method", style="bold")
    for col in columns:
        head = f"Success\n{HEADERS[col]}" if col in SUCCESS_KEYS or col == "all" \
            else HEADERS[col].replace(" (", "\n(")
        t.add_column(head, justify="right")
    for cells in table_cells(agg, columns, rows):
        t.add_row(*cells)
    return t


def print_tables(results: BenchResults, console: Console) -> None:
    """Both tables for the terminal, with the footnote when tokens are estimates."""
    rows = results.episodes
    agg1 = aggregate(rows, results.methods)
    agg2 = table2_aggregate(rows, results.methods)
    for agg, cols, title in ((agg1, TABLE1_COLUMNS, "Table 1: baseline comparison"),
                             (agg2, TABLE2_COLUMNS, f"Table 2: map retrieval ({LAB_ENV} tasks)")):
        if not agg:
            console.print(f"[dim]{title}: no episodes of "
                          f"{' or '.join(map(display_name, TABLE2_METHODS))}[/]")
            continue
        note = f"{_episode_counts(agg)} episodes per method; mean ± std"
        if _any_estimated(agg):
            note += "\n" + ESTIMATE_NOTE
        console.print(rich_table(agg, cols, title, note, rows))
