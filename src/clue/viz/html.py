"""The pieces every CLUE page is made of: a self-contained page shell (inline CSS, no
external assets, so a page opens from disk or a mail attachment), images as data URIs,
and grouped bar charts drawn as inline SVG (no plotting library, no JavaScript)."""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from clue.redact import escape_controls

PALETTE = ("#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee", "#aa3377", "#bbbbbb")

CSS = """
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;margin:0;color:#1d1d1f;
 background:#f6f6f4}
main{max-width:1180px;margin:0 auto;padding:18px 24px 60px}
h1{font-size:22px;margin:6px 0 4px}h2{font-size:17px;margin:26px 0 8px;
 border-bottom:1px solid #ddd;padding-bottom:3px}
.sub{color:#666;margin:0 0 12px}
.card{background:#fff;border:1px solid #e2e2e2;border-radius:6px;padding:10px 14px;margin:8px 0}
.ok{color:#17803d;font-weight:600}.bad{color:#b42318;font-weight:600}
.pill{display:inline-block;border-radius:10px;padding:0 8px;font-size:12px;
 background:#eee;margin-right:4px}
.pill.ok{background:#dcfce7}.pill.bad{background:#fee2e2}
table{border-collapse:collapse;background:#fff;margin:6px 0}
th,td{border:1px solid #e2e2e2;padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f0f0ee;font-weight:600}td.num{text-align:right;
 font-variant-numeric:tabular-nums}
img{max-width:100%;border:1px solid #ddd;border-radius:4px;background:#fff}
pre{white-space:pre-wrap;word-break:break-word;background:#fafafa;border:1px solid #eee;
 padding:8px;margin:4px 0;font-size:12px;max-height:420px;overflow:auto}
details{margin:4px 0}summary{cursor:pointer;color:#345}
.step{display:grid;grid-template-columns:54px 1fr;gap:10px;background:#fff;
 border:1px solid #e2e2e2;border-radius:6px;padding:8px 12px;margin:8px 0}
.step .n{font-size:20px;font-weight:700;color:#888}
.step.rejected{border-left:4px solid #b42318}.step.inspect{border-left:4px solid #4477aa}
.action{font-family:ui-monospace,Menlo,monospace;font-weight:600}
.add{color:#17803d}.del{color:#b42318;text-decoration:line-through}
.hyp{font-size:13px;color:#333}.hyp b{color:#555;font-weight:600}
.cols{display:flex;flex-wrap:wrap;gap:16px}.cols>div{flex:1 1 340px}
.chart text{font:11px system-ui,sans-serif;fill:#333}
"""


def esc(text: object) -> str:
    """Text for a page: HTML escaped, control characters visible (``\\x1b``)."""
    return html.escape(escape_controls(str(text), keep="\n\t"), quote=True)


def page(title: str, body: str) -> str:
    """A whole HTML document: ``body`` inside the shared shell."""
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f'<meta name="viewport" content="width=device-width,initial-scale=1">'
            f"<title>{esc(title)}</title><style>{CSS}</style></head>"
            f"<body><main>{body}</main></body></html>\n")


def data_uri(png: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


MAX_IMAGE_BYTES = 50_000_000  # of one inlined picture (an episode's are ~100 KB)
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def img_file(path: Path, alt: str, width: int | None = None) -> str:
    """An ``<img>`` with the PNG at ``path`` inlined (a regular file, bounded in size,
    PNG by its first bytes), or a note saying why not."""
    from clue.files import InputFileError, read_bytes

    try:
        png = read_bytes(path, MAX_IMAGE_BYTES, "picture")
    except InputFileError as e:
        return f'<p class="sub">({esc(alt)}: {esc(path.name)}: {esc(e.why)})</p>'
    if not png.startswith(PNG_MAGIC):
        return f'<p class="sub">({esc(alt)}: {esc(path.name)} is not a PNG)</p>'
    w = f' width="{width}"' if width else ""
    return f'<img src="{data_uri(png)}" alt="{esc(alt)}"{w}>'


def img_figure(fig: Any, alt: str, dpi: int = 110) -> str:
    """A matplotlib figure as an inlined PNG (the figure is closed)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return f'<img src="{data_uri(buf.getvalue())}" alt="{esc(alt)}">'


def table(head: Sequence[str] | None, rows: Sequence[Sequence[str]], numeric_from: int = 1,
          raw: bool = False) -> str:
    """A table (``head`` None: no header row); cells from column ``numeric_from`` on are
    right-aligned. ``raw`` cells are HTML already (links), else they are escaped."""
    out = ["<table>"]
    if head is not None:
        out += ["<tr>", *(f"<th>{esc(h)}</th>" for h in head), "</tr>"]
    for r in rows:
        out.append("<tr>")
        for i, c in enumerate(r):
            cls = ' class="num"' if i >= numeric_from else ""
            out.append(f"<td{cls}>{c if raw else esc(c)}</td>")
        out.append("</tr>")
    out.append("</table>")
    return "".join(out)


def bar_chart(title: str, categories: Sequence[str], series: Mapping[str, Sequence[float | None]],
              unit: str = "", max_value: float | None = None, width: int = 560,
              height: int = 220) -> str:
    """Grouped bars as inline SVG: one group per category, one bar per series (a
    missing value draws no bar, so "not measured" does not read as zero)."""
    names = list(series)
    vals = [v for s in series.values() for v in s if v is not None]
    top = max_value if max_value is not None else max([*vals, 0.0]) or 1.0
    left, right, top_pad, bottom = 46, 10, 24, 44
    pw, ph = width - left - right, height - top_pad - bottom
    n_cat = max(1, len(categories))
    group = pw / n_cat
    bar = group * 0.8 / max(1, len(names))
    parts = [f'<svg class="chart" xmlns="http://www.w3.org/2000/svg" width="{width}" '
             f'height="{height + 18 * ((len(names) + 3) // 4)}" role="img" '
             f'aria-label="{esc(title)}"><text x="{left}" y="14" font-weight="600">'
             f"{esc(title)}</text>"]
    for k in range(5):  # gridlines and their values
        y = top_pad + ph * (1 - k / 4)
        parts.append(f'<line x1="{left}" x2="{left + pw}" y1="{y:.1f}" y2="{y:.1f}" '
                     f'stroke="#e5e5e5"/><text x="{left - 4}" y="{y + 4:.1f}" '
                     f'text-anchor="end">{_tick(top * k / 4)}{esc(unit)}</text>')
    for i, cat in enumerate(categories):
        x0 = left + i * group + group * 0.1
        for j, name in enumerate(names):
            v = series[name][i]
            if v is None:
                continue
            h = max(ph * min(v, top) / top, 1.5)  # a measured zero shows as a line
            x = x0 + j * bar
            parts.append(f'<rect x="{x:.1f}" y="{top_pad + ph - h:.1f}" width="{bar * 0.92:.1f}" '
                         f'height="{h:.1f}" fill="{PALETTE[j % len(PALETTE)]}">'
                         f"<title>{esc(name)}, {esc(cat)}: {_tick(v)}{esc(unit)}</title></rect>")
        parts.append(f'<text x="{left + i * group + group / 2:.1f}" y="{top_pad + ph + 15}" '
                     f'text-anchor="middle">{esc(cat)}</text>')
    for j, name in enumerate(names):  # the legend, four to a row
        lx, ly = left + (j % 4) * (pw / 4), height - 8 + 18 * (j // 4)
        parts.append(f'<rect x="{lx:.1f}" y="{ly - 10}" width="10" height="10" '
                     f'fill="{PALETTE[j % len(PALETTE)]}"/><text x="{lx + 14:.1f}" y="{ly}">'
                     f"{esc(name)}</text>")
    parts.append("</svg>")
    return "".join(parts)


def _tick(v: float) -> str:
    return f"{v:.0f}" if abs(v) >= 10 or float(v).is_integer() else f"{v:.1f}"
