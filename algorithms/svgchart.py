"""Tiny inline-SVG line charts for the HTML reports (no matplotlib needed).

:func:`line_chart` draws several series over a shared numeric x axis; x tick labels
may be given as text (dates).  Values that are not finite are left out (gaps).
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from typing import List, Optional, Sequence

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
           "#7f7f7f", "#bcbd22")


@dataclass
class Series:
    label: str
    x: Sequence[float]
    y: Sequence[float]
    color: str = ""
    dashed: bool = False


def _nice_ticks(lo: float, hi: float, n: int = 5) -> List[float]:
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return []
    if hi <= lo:
        hi = lo + 1.0
    raw = (hi - lo) / max(n, 1)
    mag = 10 ** math.floor(math.log10(raw))
    step = min((m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw), default=mag * 10)
    start = math.floor(lo / step) * step
    ticks = []
    v = start
    while v <= hi + 1e-9 * step and len(ticks) < 50:
        if v >= lo - 1e-9 * step:
            ticks.append(round(v, 10))
        v += step
    return ticks


def _fmt(v: float) -> str:
    return f"{v:.4g}"


def line_chart(series: Sequence[Series], title: str = "", x_label: str = "", y_label: str = "",
               width: int = 640, height: int = 300, invert_y: bool = False,
               x_tick_labels: Optional[Sequence[tuple]] = None, marker_x: Optional[float] = None,
               marker_label: str = "") -> str:
    """An ``<svg>`` element with one polyline per series and a legend.

    ``invert_y`` puts larger values lower (depth below ground).  ``x_tick_labels`` is a
    list of (x, text); default numeric ticks.  ``marker_x`` draws a vertical line.
    """
    esc = html.escape
    left, right, top, bottom = 64, 16, 28 if title else 12, 44
    legend_h = 16 * ((len(series) + 2) // 3)
    h_total = height + legend_h
    pw, ph = width - left - right, height - top - bottom
    xs = [float(v) for s in series for v in s.x if math.isfinite(float(v))]
    ys = [float(v) for s in series for v in s.y if math.isfinite(float(v))]
    if not xs or not ys:
        return f"<svg xmlns='http://www.w3.org/2000/svg' width='{width}' height='40'><text x='8' y='24'>" \
               f"{esc(title)}: no finite values</text></svg>"
    x0, x1 = min(xs), max(xs)
    if x1 == x0:
        x0, x1 = x0 - 1, x1 + 1
    y0, y1 = min(ys + [0.0]) if not invert_y else 0.0, max(ys)
    y0 = min(y0, min(ys))
    if y1 == y0:
        y1 = y0 + (abs(y0) or 1.0)
    pad = 0.05 * (y1 - y0)
    y1 += pad
    if y0 != 0:
        y0 -= pad

    def px(x):
        return left + (float(x) - x0) / (x1 - x0) * pw

    def py(y):
        f = (float(y) - y0) / (y1 - y0)
        return top + (f if invert_y else 1 - f) * ph

    out = [f"<svg xmlns='http://www.w3.org/2000/svg' width='{width}' height='{h_total}' "
           f"font-family='sans-serif' font-size='11'>",
           f"<rect x='{left}' y='{top}' width='{pw}' height='{ph}' fill='#fafafa' stroke='#999'/>"]
    if title:
        out.append(f"<text x='{width / 2:.0f}' y='16' text-anchor='middle' font-weight='bold'>{esc(title)}</text>")
    for t in _nice_ticks(y0, y1):
        y = py(t)
        out.append(f"<line x1='{left}' x2='{left + pw}' y1='{y:.1f}' y2='{y:.1f}' stroke='#ddd'/>")
        out.append(f"<text x='{left - 4}' y='{y + 4:.1f}' text-anchor='end'>{_fmt(t)}</text>")
    ticks = x_tick_labels if x_tick_labels is not None else [(t, _fmt(t)) for t in _nice_ticks(x0, x1, 6)]
    for t, text in ticks:
        x = px(t)
        if left - 1 <= x <= left + pw + 1:
            out.append(f"<line x1='{x:.1f}' x2='{x:.1f}' y1='{top + ph}' y2='{top + ph + 4}' stroke='#666'/>")
            out.append(f"<text x='{x:.1f}' y='{top + ph + 16}' text-anchor='middle'>{esc(str(text))}</text>")
    if x_label:
        out.append(f"<text x='{left + pw / 2:.0f}' y='{top + ph + 34}' text-anchor='middle'>{esc(x_label)}</text>")
    if y_label:
        out.append(f"<text transform='translate(14,{top + ph / 2:.0f}) rotate(-90)' text-anchor='middle'>"
                   f"{esc(y_label)}</text>")
    if marker_x is not None and x0 <= marker_x <= x1:
        x = px(marker_x)
        out.append(f"<line x1='{x:.1f}' x2='{x:.1f}' y1='{top}' y2='{top + ph}' stroke='#000' "
                   f"stroke-dasharray='2,3'/>")
        if marker_label:
            out.append(f"<text x='{x + 3:.1f}' y='{top + 12}'>{esc(marker_label)}</text>")
    for i, s in enumerate(series):
        color = s.color or PALETTE[i % len(PALETTE)]
        dash = " stroke-dasharray='6,3'" if s.dashed else ""
        seg: List[str] = []
        segments = []
        for x, y in zip(s.x, s.y):
            if math.isfinite(float(x)) and math.isfinite(float(y)):
                seg.append(f"{px(x):.1f},{py(y):.1f}")
            elif seg:
                segments.append(seg)
                seg = []
        if seg:
            segments.append(seg)
        for pts in segments:
            if len(pts) == 1:
                cx, cy = pts[0].split(",")
                out.append(f"<circle cx='{cx}' cy='{cy}' r='2.5' fill='{color}'/>")
            else:
                out.append(f"<polyline fill='none' stroke='{color}' stroke-width='1.8'{dash} "
                           f"points='{' '.join(pts)}'/>")
        lx = 8 + (i % 3) * (width // 3)
        ly = height + 12 + 16 * (i // 3)
        out.append(f"<line x1='{lx}' x2='{lx + 22}' y1='{ly - 4}' y2='{ly - 4}' stroke='{color}' "
                   f"stroke-width='2'{dash}/>")
        out.append(f"<text x='{lx + 26}' y='{ly}'>{esc(s.label)}</text>")
    out.append("</svg>")
    return "".join(out)
