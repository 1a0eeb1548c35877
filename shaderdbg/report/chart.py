"""The bench as a chart: time per inspection against error, log scales, Pareto fronts marked (matplotlib, Agg)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import UsageError

MARKERS = ("o", "s", "^", "D", "P", "X", "v")
#: where an error of exactly 0 is drawn on a log axis, as a fraction of the smallest nonzero one
ZERO_AT = 0.03
#: exact encodings are spread around that line by this factor apiece, so that they do not hide each other
ZERO_SPREAD = 1.5


def _cache_note(summary: list[dict]) -> str:
    """Which compile the compile-in times are: Mesa's disk cache off (a compile) or on (mostly hits)."""
    cache = summary[0].get("mesa_disk_cache") if summary else None
    return {"off": ", Mesa disk cache off", "on": ", Mesa disk cache ON: hits"}.get(cache, "")


def write_chart(summary: list[dict], path: str | Path, title: str = "") -> Path:
    """Two panels, time per inspection (warm) against max error in ULP and absolute.

    One marker per encoding (colour) and size (shape); a line from each marker runs to the
    time with the compile in. Exact encodings (error 0) sit in a band around a dashed "exact"
    line below the smallest error, one row per encoding. Encodings on their size's Pareto
    front are ringed and joined.

    Args:
        summary: from ``bench.summary``.
        path: the PNG to write (marked "Software: shaderdbg").
        title: the figure's title.

    Returns:
        The path written.

    Raises:
        UsageError: matplotlib is not installed.
    """
    try:
        from matplotlib.figure import Figure  # only where a person reads the output or an image is asked for
        from matplotlib.lines import Line2D
        from matplotlib.ticker import FixedLocator, NullLocator
    except ImportError:
        raise UsageError("the chart needs matplotlib: pip install 'shaderdbg[chart]' "
                         "(or pass --no-chart).") from None
    encodings = list(dict.fromkeys(s["encoding"] for s in summary))
    sizes = sorted({(s["width"], s["height"]) for s in summary}, key=lambda wh: wh[0] * wh[1])
    colours = {e: f"C{i}" for i, e in enumerate(encodings)}
    markers = {sz: MARKERS[i % len(MARKERS)] for i, sz in enumerate(sizes)}
    fig = Figure(figsize=(13, 5.8), dpi=100, layout="constrained")
    panels = [("max_ulp", "pareto", "max error, float32 ULP against the exact bits"),
              ("max_abs", "pareto_abs", "max absolute error against the exact bits")]
    for i, (key, front, label) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1)
        nonzero = [s[key] for s in summary if s[key] > 0]
        zero = min(nonzero) * ZERO_AT if nonzero else 1.0
        exact = [e for e in encodings if all(s[key] == 0 for s in summary if s["encoding"] == e)]
        row = {e: zero * ZERO_SPREAD ** (j - (len(exact) - 1) / 2) for j, e in enumerate(exact)}
        y = {id(s): s[key] if s[key] > 0 else row.get(s["encoding"], zero) for s in summary}
        for s in summary:
            c, m = colours[s["encoding"]], markers[(s["width"], s["height"])]
            ax.plot([s["warm_ms"], s["compile_ms"]], [y[id(s)]] * 2, color=c, lw=1, alpha=0.45)
            ax.plot([s["compile_ms"]], [y[id(s)]], marker="|", color=c, ms=9, alpha=0.6)
            ax.scatter([s["warm_ms"]], [y[id(s)]], color=c, marker=m, s=46, zorder=3)
            if s[front]:
                ax.scatter([s["warm_ms"]], [y[id(s)]], facecolors="none", edgecolors="black", s=170,
                           linewidths=1.2, zorder=4)
        for sz in sizes:
            on = sorted((s["warm_ms"], y[id(s)]) for s in summary if s[front] and (s["width"], s["height"]) == sz)
            if len(on) > 1:
                ax.plot(*zip(*on), color="black", lw=0.8, ls=":", zorder=2)
        band = (zero / ZERO_SPREAD ** (len(exact) / 2 + 1), zero * ZERO_SPREAD ** (len(exact) / 2 + 1))
        ax.axhspan(*band, color="0.93", zorder=0)
        ax.axhline(zero, color="grey", ls="--", lw=0.8)
        ax.text(0.01, band[1], "exact (error 0)", transform=ax.get_yaxis_transform(), va="bottom",
                fontsize=8, color="dimgrey")
        ax.set_xscale("log")
        ax.set_yscale("log")
        if nonzero:   # decades from the smallest real error up: no tick may label the exact band
            low, high = np.floor(np.log10(min(nonzero))), np.ceil(np.log10(max(nonzero)))
            ax.yaxis.set_major_locator(FixedLocator(10.0 ** np.arange(low, high + 1)))
            ax.yaxis.set_minor_locator(NullLocator())
        ax.set_xlabel("time per inspection, ms (marker: warm, compile out; line end: compile in"
                      f"{_cache_note(summary)})")
        ax.set_ylim(bottom=band[0])
        ax.set_ylabel(label)
        ax.grid(True, which="major", alpha=0.3)
    handles = [Line2D([], [], color=colours[e], marker="o", ls="", label=e) for e in encodings]
    handles += [Line2D([], [], color="dimgrey", marker=markers[sz], ls="", label=f"{sz[0]}×{sz[1]}")
                for sz in sizes]
    handles += [Line2D([], [], marker="o", ls=":", color="black", mfc="none", ms=11,
                       label="Pareto front (per size)"),
                Line2D([], [], color="dimgrey", marker="|", lw=1, label="compile in" + _cache_note(summary))]
    fig.legend(handles=handles, loc="outside right center", fontsize=9, frameon=False)
    if title:
        fig.suptitle(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png", metadata={"Software": "shaderdbg"})
    return path
