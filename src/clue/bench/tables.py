"""Tables 1 and 2 of the paper from per-episode rows, as Markdown, CSV, JSON and rich.

Table 1 (§5.3): rows are methods; success by task type as percentages with a 95 %
Wilson score interval, then actions, time, LLM calls/tokens and VLM calls/tokens as
mean ± std over the method's episodes (every seed of every task). Tokens are given as
the total and split into prompt / completion. Table 2 (§5.4): CLUE against DAAAM on the
lab tasks only, success by type and model use.

Conventions, so that numbers can be compared with the paper's:

- success counts every episode, crashed ones as failures; a task type with no
  episodes is ``null`` in JSON and "–" in the tables (not 0%). Its interval is the
  Wilson score interval (z = 1.96), which stays inside [0, 1] and is not degenerate at
  0/n or n/n, unlike the normal approximation; episodes of one task under different
  seeds are not independent trials, so read it as a lower bound on the uncertainty;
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

from clue.bench.methods import display_name
from clue.bench.store import Setting, setting_labels, setting_of, settings_in

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table

    from clue.bench.records import BenchResults, EpisodeRecord

# The JSON keys of the success columns and the task types they count.
SUCCESS_KEYS: dict[str, str] = {"dis": "disambiguation", "func": "functional",
                                "occl": "occlusion"}
# JSON key -> (record field, divisor): what the mean ± std columns average.
METRICS: dict[str, tuple[str, float]] = {
    "actions": ("actions", 1.0),
    "time_s": ("time_s", 1.0),
    "llm_calls": ("llm_calls", 1.0),
    "llm_tokens_k": ("llm_tokens", 1000.0),
    "llm_prompt_tokens_k": ("llm_prompt_tokens", 1000.0),
    "llm_completion_tokens_k": ("llm_completion_tokens", 1000.0),
    "vlm_calls": ("vlm_calls", 1.0),
    "vlm_tokens_k": ("vlm_tokens", 1000.0),
    "vlm_prompt_tokens_k": ("vlm_prompt_tokens", 1000.0),
    "vlm_completion_tokens_k": ("vlm_completion_tokens", 1000.0),
}
# Table columns that show two metrics' means as "prompt / completion".
SPLIT_COLUMNS: dict[str, tuple[str, str]] = {
    "llm_split_k": ("llm_prompt_tokens_k", "llm_completion_tokens_k"),
    "vlm_split_k": ("vlm_prompt_tokens_k", "vlm_completion_tokens_k"),
}
HEADERS: dict[str, str] = {
    "dis": "Dis.", "func": "Func.", "occl": "Occl.", "all": "All",
    "actions": "Actions", "time_s": "Time (s)", "llm_calls": "LLM Calls",
    "llm_tokens_k": "LLM Tok. (k)", "llm_split_k": "LLM Prompt / Compl. (k)",
    "vlm_calls": "VLM Calls", "vlm_tokens_k": "VLM Tok. (k)",
    "vlm_split_k": "VLM Prompt / Compl. (k)",
}
TABLE1_COLUMNS: tuple[str, ...] = ("dis", "func", "occl", "all", "actions", "time_s",
                                   "llm_calls", "llm_tokens_k", "llm_split_k", "vlm_calls",
                                   "vlm_tokens_k", "vlm_split_k")
TABLE2_COLUMNS: tuple[str, ...] = ("dis", "func", "occl", "llm_calls", "llm_tokens_k",
                                   "llm_split_k", "vlm_calls", "vlm_tokens_k", "vlm_split_k")
LLM_TOKEN_COLUMNS = ("llm_tokens_k", "llm_split_k")  # what the estimate mark applies to
VLM_TOKEN_COLUMNS = ("vlm_tokens_k", "vlm_split_k")
Z95 = 1.959963984540054  # the normal quantile of 0.975
TABLE2_METHODS: tuple[str, ...] = ("clue", "daaam")
NARROW = 150  # terminal columns under which the tables show only NARROW_COLUMNS
NARROW_COLUMNS = ("dis", "func", "occl", "all", "actions", "llm_tokens_k", "vlm_calls")
LAB_ENV = "lab"  # Table 2 uses the tasks of this environment only, as in the paper
NONE_MARK = "–"
EST_MARK = "†"
ESTIMATE_NOTE = (f"{EST_MARK} Token counts are estimates: counted locally with the "
                 "o200k_base tokenizer, not reported by an API.")
TYPES_NOTE = ("Success by task type: object disambiguation (Dis.), functional inference "
              "(Func.), occlusion reasoning (Occl.), with the 95 % Wilson score interval in "
              "brackets; other columns are mean ± std (population) over each method's "
              "episodes; Prompt / Compl. splits the mean tokens into those sent and those "
              "generated.")


# --------------------------------------------------------------------------- numbers


def _mean_std(values: Sequence[float]) -> dict[str, float | None]:
    if not values:
        return {"mean": None, "std": None}
    m = math.fsum(values) / len(values)
    var = math.fsum((v - m) ** 2 for v in values) / len(values)
    return {"mean": m, "std": math.sqrt(var)}


def wilson_interval(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion ``successes / n``."""
    if n <= 0:
        raise ValueError("the Wilson interval needs at least one trial")
    if not 0 <= successes <= n:
        raise ValueError(f"successes must lie in [0, {n}], got {successes}")
    p, z2 = successes / n, z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / denom
    # Exact at the ends: 0/n has lower bound 0 and n/n upper bound 1 (no rounding fuzz).
    lo = 0.0 if successes == 0 else max(0.0, centre - half)
    hi = 1.0 if successes == n else min(1.0, centre + half)
    return lo, hi


def _rate(rows: Sequence[EpisodeRecord]) -> float | None:
    return sum(r.success for r in rows) / len(rows) if rows else None


def _ci(rows: Sequence[EpisodeRecord]) -> list[float] | None:
    return list(wilson_interval(sum(r.success for r in rows), len(rows))) if rows else None


def _method_order(rows: Iterable[EpisodeRecord], methods: Sequence[str]) -> list[str]:
    order = list(dict.fromkeys(methods))
    order += [m for m in dict.fromkeys(r.method for r in rows) if m not in order]
    return order


def aggregate(rows: Sequence[EpisodeRecord], methods: Sequence[str]) -> dict[str, Any]:
    """``{method: {"success": {...}, "success_ci95": {...}, "success_n": {...},
    "actions": {"mean", "std"}, ..., "episodes", "seeds", "tokens_estimated"}}``: the
    Table 1 numbers (and, given lab rows, Table 2's). ``success_ci95`` maps the keys of
    ``success`` to ``[lo, hi]`` (or null), ``success_n`` to ``[successes, episodes]``."""
    out: dict[str, Any] = {}
    for method in _method_order(rows, methods):
        mine = [r for r in rows if r.method == method]
        groups = {key: [r for r in mine if r.type == t] for key, t in SUCCESS_KEYS.items()}
        groups["all"] = mine
        entry: dict[str, Any] = {
            "success": {k: _rate(g) for k, g in groups.items()},
            "success_ci95": {k: _ci(g) for k, g in groups.items()},
            "success_n": {k: [sum(r.success for r in g), len(g)] for k, g in groups.items()},
        }
        for key, (attr, div) in METRICS.items():
            vals = [float(v) / div for r in mine if (v := getattr(r, attr)) is not None]
            entry[key] = _mean_std(vals)
        entry["episodes"] = len(mine)
        entry["seeds"] = len({r.seed for r in mine})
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


def groups(rows: Sequence[EpisodeRecord]) -> list[tuple[Setting, str, list[EpisodeRecord]]]:
    """The rows of each setting (models, budget, config) with its label, in the order
    the settings first appear: each gets its own tables."""
    settings = settings_in(rows)
    return [(s, label, [r for r in rows if setting_of(r) == s])
            for s, label in zip(settings, setting_labels(settings), strict=True)]


def _estimated(rows: Sequence[EpisodeRecord], method: str) -> tuple[bool, bool]:
    mine = [r for r in rows if r.method == method]
    return (any(r.llm_tokens_estimated for r in mine),
            any(r.vlm_tokens_estimated for r in mine))


# --------------------------------------------------------------------------- cells


def fmt_pct(x: float | None) -> str:
    return NONE_MARK if x is None else f"{100.0 * x:.1f}%"


def fmt_pct_ci(x: float | None, ci: Sequence[float] | None) -> str:
    """``"66.7% [21–94]"``: the rate and its interval in whole percent."""
    if x is None or ci is None:
        return NONE_MARK
    return f"{fmt_pct(x)} [{100.0 * ci[0]:.0f}–{100.0 * ci[1]:.0f}]"


def fmt_mean_std(ms: dict[str, float | None]) -> str:
    m, s = ms["mean"], ms["std"]
    if m is None or s is None:
        return NONE_MARK
    return f"{m:.1f} ± {s:.1f}"


def fmt_split(prompt: dict[str, float | None], completion: dict[str, float | None]) -> str:
    """``"4.9 / 0.8"``: mean prompt and completion tokens (k)."""
    p, c = prompt["mean"], completion["mean"]
    if p is None or c is None:
        return NONE_MARK
    return f"{p:.1f} / {c:.1f}"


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
                cells.append(fmt_pct_ci(entry["success"][col],
                                        entry.get("success_ci95", {}).get(col)))
                continue
            if col in SPLIT_COLUMNS:
                p, c = SPLIT_COLUMNS[col]
                cell = fmt_split(entry[p], entry[c])
            else:
                cell = fmt_mean_std(entry[col])
            if cell != NONE_MARK and ((col in LLM_TOKEN_COLUMNS and llm_est)
                                      or (col in VLM_TOKEN_COLUMNS and vlm_est)):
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
    seeds = {e.get("seeds", 1) for e in agg.values()}
    n = str(counts.pop()) if len(counts) == 1 else "varying numbers of"
    if len(seeds) == 1 and (k := seeds.pop()) > 1:
        n += f" ({k} seeds per task)"
    return n


def _run_note(llm: str, vlm: str, budget: int | None) -> str:
    parts = []
    if budget is not None:
        parts.append(f"Action budget N = {budget}.")
    if llm or vlm:
        parts.append(f"LLM: `{llm}`, VLM: `{vlm}`.")
    return "".join(f" {p}" for p in parts)


def table1_caption(agg: dict[str, Any], llm: str = "", vlm: str = "",
                   budget: int | None = None) -> str:
    return (f"**Table 1.** Baseline comparison over {_episode_counts(agg)} episodes per "
            f"method. {TYPES_NOTE}{_run_note(llm, vlm, budget)}")


def table2_caption(agg: dict[str, Any], llm: str = "", vlm: str = "",
                   budget: int | None = None) -> str:
    return (f"**Table 2.** Map retrieval: CLUE and DAAAM on the {LAB_ENV} tasks only "
            f"({_episode_counts(agg)} episodes per method). {TYPES_NOTE}"
            f"{_run_note(llm, vlm, budget)}")


SIDE_COLUMN = "all"  # the figure the side-by-side tables compare


def side_by_side_cells(aggs: Sequence[dict[str, Any]]) -> list[list[str]]:
    """One row per method: its name, then its success over all types in each of
    ``aggs`` (one aggregate per setting), "–" where a setting did not run it."""
    methods = list(dict.fromkeys(m for agg in aggs for m in agg))
    out = []
    for m in methods:
        cells = [display_name(m)]
        for agg in aggs:
            e = agg.get(m)
            cells.append(NONE_MARK if e is None else fmt_pct_ci(
                e["success"][SIDE_COLUMN], e["success_ci95"][SIDE_COLUMN]))
        out.append(cells)
    return out


def side_by_side_caption(table: str, labels: Sequence[str]) -> str:
    return (f"**{table} by setting.** Success over all task types, with the 95 % Wilson "
            f"score interval in brackets, per method (rows) and setting (columns: "
            f"{'; '.join(labels)}); each setting's own table follows.")


def side_by_side_markdown(aggs: Sequence[dict[str, Any]], labels: Sequence[str],
                          caption: str) -> str:
    lines = ["| Method | " + " | ".join(labels) + " |",
             "|:--|" + "|".join("--:" for _ in labels) + "|"]
    lines += ["| " + " | ".join(c) + " |" for c in side_by_side_cells(aggs)]
    return "\n".join([*lines, "", caption]) + "\n"


# --------------------------------------------------------------------------- files

SETTING_FIELDS = ("llm", "vlm", "budget", "config_hash")  # leading the table CSVs


def _csv_value(v: Any) -> Any:
    return "" if v is None else v


def aggregate_csv_rows(agg: dict[str, Any], columns: Sequence[str]) -> list[dict[str, Any]]:
    """Machine-readable table rows: plain numbers (fractions, k tokens), no formatting."""
    out = []
    for method, e in agg.items():
        row: dict[str, Any] = {"method": method, "episodes": e["episodes"],
                               "seeds": e.get("seeds", 1)}
        for col in columns:
            if col in e["success"]:
                row[f"success_{col}"] = e["success"][col]
                ci = e.get("success_ci95", {}).get(col)
                row[f"success_{col}_ci95_lo"] = None if ci is None else ci[0]
                row[f"success_{col}_ci95_hi"] = None if ci is None else ci[1]
            else:
                for key in _metric_keys(col):
                    row[f"{key}_mean"] = e[key]["mean"]
                    row[f"{key}_std"] = e[key]["std"]
        row["tokens_estimated"] = e["tokens_estimated"]
        out.append(row)
    return out


def _write_csv(path: Path, rows: list[dict[str, Any]], fields: Sequence[str]) -> None:
    with path.open("w", encoding="utf-8", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(fields))
        w.writeheader()
        for r in rows:
            w.writerow({k: _csv_value(r.get(k)) for k in fields})


def _metric_keys(col: str) -> tuple[str, ...]:
    """The :data:`METRICS` keys behind a table column."""
    return SPLIT_COLUMNS.get(col, (col,))


def _agg_fields(columns: Sequence[str]) -> list[str]:
    fields = ["method", "episodes", "seeds"]
    for col in columns:
        if col in SUCCESS_KEYS or col == "all":
            fields += [f"success_{col}", f"success_{col}_ci95_lo", f"success_{col}_ci95_hi"]
        else:
            for key in _metric_keys(col):
                fields += [f"{key}_mean", f"{key}_std"]
    return [*fields, "tokens_estimated"]


def write_outputs(results: BenchResults, out_dir: Path) -> dict[str, Path]:
    """``table1.md``, ``table2.md``, ``episodes.csv``, ``table1.csv``, ``table2.csv`` and
    ``results.json`` in ``out_dir`` (the page beside them is
    :func:`clue.bench.pages.tasks_index`); returns what was written, by name. With
    several settings (models, budgets, configs) each gets its tables, after one that
    sets them side by side; the table CSVs have a row per setting and method."""
    from clue.bench.records import EpisodeRecord

    out_dir.mkdir(parents=True, exist_ok=True)
    rows = results.episodes
    paths = {name: out_dir / name for name in
             ("table1.md", "table2.md", "episodes.csv", "table1.csv", "table2.csv",
              "results.json")}
    grouped = groups(rows)
    several = len(grouped) > 1
    md1: list[str] = []
    md2: list[str] = []
    csv1: list[dict[str, Any]] = []
    csv2: list[dict[str, Any]] = []
    doc_groups: list[dict[str, Any]] = []
    aggs1: list[dict[str, Any]] = []
    aggs2: list[dict[str, Any]] = []
    fallback: list[tuple[Setting | None, str, list[EpisodeRecord]]] = [(None, "", [])]
    for setting, label, mine in [*grouped] or fallback:
        agg1 = aggregate(mine, results.methods)
        agg2 = table2_aggregate(mine, results.methods)
        aggs1.append(agg1)
        aggs2.append(agg2)
        llm = results.llm if setting is None else setting.llm
        vlm = results.vlm if setting is None else setting.vlm
        budget = results.meta.get("budget") if setting is None else setting.budget
        head = f"### {label}\n\n" if several else ""
        md1.append(head + markdown_table(agg1, TABLE1_COLUMNS,
                                         table1_caption(agg1, llm, vlm, budget), mine))
        md2.append(head + markdown_table(agg2, TABLE2_COLUMNS,
                                         table2_caption(agg2, llm, vlm, budget), mine))
        fields = dict(zip(SETTING_FIELDS, (llm, vlm, budget,
                                           "" if setting is None else setting.config_hash),
                          strict=True))
        csv1 += [{**fields, **r} for r in aggregate_csv_rows(agg1, TABLE1_COLUMNS)]
        csv2 += [{**fields, **r} for r in aggregate_csv_rows(agg2, TABLE2_COLUMNS)]
        doc_groups.append({**fields, "label": label, "episodes": len(mine),
                           "aggregate": agg1, "table2": agg2})
    if several:
        labels = [label for _, label, _ in grouped]
        md1.insert(0, side_by_side_markdown(aggs1, labels,
                                            side_by_side_caption("Table 1", labels)))
        md2.insert(0, side_by_side_markdown(aggs2, labels,
                                            side_by_side_caption("Table 2", labels)))
    paths["table1.md"].write_text("\n".join(md1), encoding="utf-8")
    paths["table2.md"].write_text("\n".join(md2), encoding="utf-8")
    ep_fields = list(EpisodeRecord.__dataclass_fields__)
    _write_csv(paths["episodes.csv"], [asdict(r) for r in rows], ep_fields)
    _write_csv(paths["table1.csv"], csv1, [*SETTING_FIELDS, *_agg_fields(TABLE1_COLUMNS)])
    _write_csv(paths["table2.csv"], csv2, [*SETTING_FIELDS, *_agg_fields(TABLE2_COLUMNS)])
    doc: dict[str, Any] = {
        "meta": {"methods": results.methods, "tasks": results.task_ids, "llm": results.llm,
                 "vlm": results.vlm, "workers": results.workers,
                 "wall_s": results.wall_s, "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                 **results.meta},
        "episodes": [asdict(r) for r in rows],
    }
    if not several:  # one setting: its tables are the run's
        doc["aggregate"], doc["table2"] = aggs1[0], aggs2[0]
    doc["groups"] = doc_groups
    paths["results.json"].write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    return paths


def json_summary(results: BenchResults) -> dict[str, Any]:
    """What ``clue bench tasks --json`` prints: the aggregate of the one setting, or
    ``{"groups": [...]}`` with each setting's (its fields, label and aggregate)."""
    grouped = groups(results.episodes)
    if len(grouped) <= 1:
        return aggregate(results.episodes, results.methods)
    return {"groups": [{"llm": s.llm, "vlm": s.vlm, "budget": s.budget,
                        "config_hash": s.config_hash, "label": label,
                        "aggregate": aggregate(mine, results.methods)}
                       for s, label, mine in grouped]}


# --------------------------------------------------------------------------- terminal


def rich_table(agg: dict[str, Any], columns: Sequence[str], title: str, caption: str,
               rows: Sequence[EpisodeRecord] = ()) -> Table:
    from rich.table import Table

    t = Table(title=title, caption=caption, caption_justify="left")
    t.add_column("Method", style="bold", no_wrap=True)
    for col in columns:
        head = f"Success\n{HEADERS[col]}" if col in SUCCESS_KEYS or col == "all" \
            else HEADERS[col].replace(" (", "\n(")
        # Too narrow a terminal folds a figure onto two lines, never cuts it to "0.…".
        t.add_column(head, justify="right", overflow="fold")
    for cells in table_cells(agg, columns, rows):
        t.add_row(*cells)
    return t


def print_tables(results: BenchResults, console: Console) -> None:
    """Both tables for the terminal (per setting when there are several), with the
    footnote when tokens are estimates."""
    grouped: list[tuple[Setting | None, str, list[EpisodeRecord]]] = [
        *groups(results.episodes)] or [(None, "", [])]
    several = len(grouped) > 1
    if several:
        from rich.table import Table

        labels = [label for _, label, _ in grouped]
        side = Table(title="Table 1 by setting: success over all task types",
                     caption="95 % Wilson interval in brackets; each setting's tables follow",
                     caption_justify="left")
        side.add_column("Method", style="bold", no_wrap=True)
        for label in labels:
            side.add_column(label, justify="right", overflow="fold")
        for cells in side_by_side_cells([aggregate(mine, results.methods)
                                         for _, _, mine in grouped]):
            side.add_row(*cells)
        console.print(side)
    for _, label, rows in grouped:
        suffix = f" — {label}" if several else ""
        agg1 = aggregate(rows, results.methods)
        agg2 = table2_aggregate(rows, results.methods)
        for agg, cols, title in ((agg1, TABLE1_COLUMNS, "Table 1: baseline comparison"),
                                 (agg2, TABLE2_COLUMNS,
                                  f"Table 2: map retrieval ({LAB_ENV} tasks)")):
            title += suffix
            if not agg:
                console.print(f"[dim]{title}: no episodes of "
                              f"{' or '.join(map(display_name, TABLE2_METHODS))}[/]")
                continue
            note = (f"{_episode_counts(agg)} episodes per method; success with its 95 % "
                    "Wilson interval in brackets; mean ± std; prompt / completion tokens "
                    "as means")
            if console.width < NARROW:
                # A terminal too narrow for every column gets the ones a reader looks for
                # first; the files (Markdown, CSV, JSON) always hold them all.
                cols = tuple(c for c in cols if c in NARROW_COLUMNS)
                note += f"; more columns in the files, or at {NARROW}+ columns"
            if _any_estimated(agg):
                note += "\n" + ESTIMATE_NOTE
            console.print(rich_table(agg, cols, title, note, rows))
