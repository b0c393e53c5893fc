"""The ``index.html`` of each benchmark: the tables and figures of a run on one page.

- ``clue bench tasks``: Tables 1 and 2, success by task type per method, actions and
  tokens per method, and one row per episode linking to its report (written beside it
  into ``reports/<method>/``);
- ``clue bench paths``: the path-length figure and its table;
- ``clue bench grounding``: the table and, per environment, where the candidates fell.

Pages are self-contained (:mod:`clue.viz.html`): figures are inline SVG or PNG.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clue.bench.store import setting_of
from clue.outputs import write_text_atomic
from clue.viz.html import bar_chart, esc, img_figure, page, table

if TYPE_CHECKING:
    from clue.bench.records import BenchResults, EpisodeRecord
    from clue.bench.store import Setting


def _cell(v: float | None, fmt: str = "{:.1f}") -> str:
    return "–" if v is None else fmt.format(v)


def report_path(out_dir: Path, method: str, log: Path) -> Path:
    """Where the report of an episode's log goes: ``reports/<method>/<log stem>.html``."""
    return out_dir / "reports" / method / f"{log.stem}.html"


def write_episode_report(log: Path, out_dir: Path, method: str) -> Path | None:
    """The report of one episode, written as it ends; None when its log holds no
    record (the episode raised before its first)."""
    from clue.viz.report import write_report

    if not log.is_file():
        return None
    try:
        return write_report(log, report_path(out_dir, method, log))
    except ValueError:  # an empty log
        return None


def episode_reports(rows: Sequence[EpisodeRecord], out_dir: Path) -> dict[int, str]:
    """The report page of every row whose log can be read, by row index: the link
    (relative to ``out_dir``) that the index uses. A report written when its episode
    ended (newer than its log) is kept; others are made."""
    links: dict[int, str] = {}
    for i, r in enumerate(rows):
        log = Path(r.log)
        page_path = report_path(out_dir, r.method, log)
        if not log.is_file():
            continue
        fresh = page_path.is_file() and page_path.stat().st_mtime >= log.stat().st_mtime
        if fresh or write_episode_report(log, out_dir, r.method) is not None:
            links[i] = page_path.relative_to(out_dir).as_posix()
    return links


def tasks_index(results: BenchResults, out_dir: Path) -> Path:
    """``index.html`` of ``clue bench tasks`` (and the episode reports it links to);
    with several settings (models, budgets, configs), success side by side, then each
    setting's tables."""
    from clue.bench.methods import display_name
    from clue.bench.tables import (
        ESTIMATE_NOTE,
        SUCCESS_KEYS,
        TABLE1_COLUMNS,
        TABLE2_COLUMNS,
        _any_estimated,
        _header,
        aggregate,
        groups,
        side_by_side_caption,
        side_by_side_cells,
        table1_caption,
        table2_aggregate,
        table2_caption,
        table_cells,
    )

    rows = results.episodes
    grouped: list[tuple[Setting | None, str, list[EpisodeRecord]]] = [
        *groups(rows)] or [(None, "", [])]
    several = len(grouped) > 1
    budget = results.meta.get("budget")
    links = episode_reports(rows, out_dir)
    body = [f"<h1>CLUE benchmark: {len(rows)} episodes</h1>",
            f'<p class="sub">LLM <b>{esc(results.llm)}</b> · VLM <b>{esc(results.vlm)}</b> · '
            f"budget <b>{esc(budget)}</b> · {results.workers} workers · wall "
            f"{results.wall_s:.0f} s · {time.strftime('%Y-%m-%d %H:%M')}"
            + (" · <span class=\"bad\">interrupted</span>" if results.meta.get("interrupted")
               else "") + "</p>"]
    labels = [label for _, label, _ in grouped]
    if several:
        aggs = [aggregate(mine, results.methods) for _, _, mine in grouped]
        body.append("<h2>Success by setting</h2>")
        body.append(table(["Method", *labels], side_by_side_cells(aggs)))
        body.append(f'<p class="sub">{esc(side_by_side_caption("Table 1", labels))}'
                    .replace("**", "") + "</p>")
        methods = list(dict.fromkeys(m for agg in aggs for m in agg))
        body.append(bar_chart("success over all task types (%)",
                              [display_name(m) for m in methods],
                              {label: [None if m not in agg or (v := agg[m]["success"]["all"])
                                       is None else 100.0 * v for m in methods]
                               for label, agg in zip(labels, aggs, strict=True)},
                              unit="%", max_value=100.0))
    for setting, label, mine in grouped:
        llm = results.llm if setting is None else setting.llm
        vlm = results.vlm if setting is None else setting.vlm
        n = budget if setting is None else setting.budget
        agg1 = aggregate(mine, results.methods)
        agg2 = table2_aggregate(mine, results.methods)
        suffix = f" — {label}" if several else ""
        for title, agg, cols, caption in (
                ("Table 1: baseline comparison", agg1, TABLE1_COLUMNS,
                 table1_caption(agg1, llm, vlm, n)),
                ("Table 2: map retrieval (lab tasks)", agg2, TABLE2_COLUMNS,
                 table2_caption(agg2, llm, vlm, n))):
            body.append(f"<h2>{esc(title + suffix)}</h2>")
            if not any(e["episodes"] for e in agg.values()):
                body.append('<p class="sub">no episodes of these methods (on these tasks)</p>')
                continue
            body.append(table(["Method", *(_header(c) for c in cols)],
                              table_cells(agg, cols, mine)))
            body.append(f'<p class="sub">{esc(caption.replace("**", ""))}</p>')
            if _any_estimated(agg):
                body.append(f'<p class="sub">{esc(ESTIMATE_NOTE)}</p>')
        if several:
            continue
        methods = list(agg1)
        names = [display_name(m) for m in methods]
        keys = [*SUCCESS_KEYS, "all"]
        success = {display_name(m): [None if (v := agg1[m]["success"][k]) is None
                                     else 100.0 * v for k in keys] for m in methods}
        body.append("<h2>Figures</h2><div class=\"cols\"><div>")
        body.append(bar_chart("success by task type (%)",
                              [_header(k).removeprefix("Success ") for k in keys],
                              success, unit="%", max_value=100.0))
        body.append("</div><div>")
        body.append(bar_chart("actions per episode (mean)", names,
                              {"actions": [agg1[m]["actions"]["mean"] for m in methods]}))
        body.append(bar_chart("tokens per episode (mean, thousands)", names,
                              {"LLM": [agg1[m]["llm_tokens_k"]["mean"] for m in methods],
                               "VLM": [agg1[m]["vlm_tokens_k"]["mean"] for m in methods]},
                              unit="k"))
        body.append("</div></div>")
    body.append(f"<h2>Episodes ({len(rows)})</h2>")
    label_of = {s: label for s, label, _ in grouped if s is not None}
    ep_rows = []
    for i, r in enumerate(rows):
        mark = '<span class="ok">✓</span>' if r.success else '<span class="bad">✗</span>'
        link = f'<a href="{esc(links[i])}">report</a>' if i in links else "–"
        tokens = None if r.llm_tokens is None or r.vlm_tokens is None \
            else float(r.llm_tokens + r.vlm_tokens)
        cells = [esc(display_name(r.method)), esc(r.task_id), str(r.seed), esc(r.type),
                 esc(r.env), mark, esc(r.reason), _cell(r.actions, "{:.0f}"),
                 _cell(tokens, "{:.0f}"), _cell(r.time_s), link]
        if several:
            cells.insert(0, esc(label_of.get(setting_of(r), "")))
        ep_rows.append(cells)
    head = ["Method", "Task", "Seed", "Type", "Env", "OK", "Why", "Actions", "Tokens",
            "Time (s)", "Report"]
    body.append(table(["Setting", *head] if several else head, ep_rows,
                      numeric_from=8 if several else 7, raw=True))
    path = out_dir / "index.html"
    write_text_atomic(path, page("CLUE benchmark", "".join(body)))
    return path


def paths_index(result: dict[str, Any], out_dir: Path) -> Path:
    """``index.html`` of ``clue bench paths``: the figure, then ratio per method and size."""
    from clue.bench.paths import plot_paths

    cfg = result["config"]
    sizes = cfg["sizes"]
    rows = []
    for m in cfg["methods"]:
        cells = [result[m][str(n)] for n in sizes]
        rows.append([m, *("–" if c["mean"] is None else f"{c['mean']:.3f} ± {c['std']:.2f}"
                          for c in cells),
                     str(sum(c["invalid"] for c in cells))])
    body = ["<h1>CLUE benchmark: path length vs. the optimal tour</h1>",
            f'<p class="sub">{cfg["trials"]} trials per size · seed {cfg["seed"]} · LLM '
            f'<b>{esc(cfg.get("llm") or "none (offline methods only)")}</b> · '
            f'{cfg.get("wall_s", 0):.1f} s</p>',
            img_figure(plot_paths(result), "distance ratio to TSP against waypoints"),
            "<h2>Distance ratio to TSP (mean ± std)</h2>",
            table(["method", *(f"{n} pts" for n in sizes), "invalid"], rows)]
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "index.html"
    write_text_atomic(path, page("CLUE paths benchmark", "".join(body)))
    return path


GROUNDING_KEYS = ("recall", "recall_visible", "recall_near", "recall_near_recognisable",
                  "recall_near_after_look", "recall_small", "purity", "twins", "viewpoint_ok",
                  "focus_ok", "candidates")


def grounding_figure(env: str, r: dict[str, Any]) -> Any:
    """The scene's plan with every candidate's focus: on an object of the queried kind
    (pure) or not, and the objects no candidate found, named."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from clue.world.plot import draw_plan
    from clue.world.scene import resolve_scene

    scene = resolve_scene(env)
    x0, y0, x1, y1 = scene.bounds
    fig, ax = plt.subplots(figsize=(6.4, max(3.5, 6.4 * (y1 - y0) / (x1 - x0))), dpi=100)
    draw_plan(ax, scene, labels=False, alpha=0.6)
    pts = r.get("candidate_points", [])
    for pure, colour, label in ((True, "#228833", "candidate on its kind"),
                                (False, "#ee6677", "candidate elsewhere")):
        xy = [p["xy"] for p in pts if p["pure"] == pure]
        if xy:
            ax.scatter([p[0] for p in xy], [p[1] for p in xy], s=22, c=colour, ec="k", lw=0.4,
                       zorder=10, label=label)
    for name in r.get("missed", []):
        o = scene.by_name.get(name)
        if o is not None:
            ax.scatter([o.pose.x], [o.pose.y], s=90, facecolors="none", ec="#aa3377", lw=1.4,
                       zorder=11)
            ax.text(o.pose.x + 0.15, o.pose.y + 0.15, name, fontsize=6, color="#aa3377",
                    zorder=12)
    ax.scatter([], [], s=90, facecolors="none", ec="#aa3377", label="missed object")
    ax.set_xlim(x0 - 0.5, x1 + 0.5)
    ax.set_ylim(y0 - 0.5, y1 + 0.5)
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="upper right", framealpha=0.85)
    ax.set_title(f"{r.get('scene', env)}: recall {r.get('recall')}, purity {r.get('purity')}",
                 fontsize=9)
    fig.tight_layout()
    return fig


def grounding_index(results: dict[str, dict[str, Any]], envs: dict[str, str],
                    out_dir: Path) -> Path:
    """``index.html`` of ``clue bench grounding``; ``envs`` maps each result's scene name
    to the environment argument it was run with (a name or a scene file)."""
    # A figure per row, a scene per column: a dozen figures stay readable side by side.
    rows = [[esc(k), *("–" if r.get(k) is None else esc(r[k]) for r in results.values())]
            for k in GROUNDING_KEYS]
    missed = "".join(f"<li><b>{esc(name)}</b>: "
                     f"{esc(', '.join(map(str, r.get('missed', []))) or 'none')}</li>"
                     for name, r in results.items())
    body = ["<h1>CLUE benchmark: grounding</h1>",
            '<p class="sub">Do candidates stand for objects the robot can act on? Goals: '
            "recall ≥ 0.9, recall_near ≥ 0.95, purity ≥ 0.8, twins ≤ 1.1, viewpoint_ok = 1, "
            "focus_ok ≥ 0.95.</p>",
            table(["figure", *results], rows, raw=True),
            f"<p>Objects no candidate found:</p><ul>{missed}</ul>",
            "<h2>Per environment</h2><div class=\"cols\">"]
    for name, r in results.items():
        body.append("<div>" + img_figure(grounding_figure(envs.get(name, name), r),
                                         f"candidates in {name}") + "</div>")
    body.append("</div>")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "index.html"
    write_text_atomic(path, page("CLUE grounding benchmark", "".join(body)))
    return path
