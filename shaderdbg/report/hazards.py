"""The hazard map for people and programs: a rich table, JSON, and a PNG map with one panel per site that fired."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..instrument.hazards import HazardMap, HazardSite
from .axes import axis_labels
from .files import save_png


def site_json(hmap: HazardMap, site: HazardSite) -> dict:
    """One site as JSON: where it is, what it watches, how often and where it fired."""
    entry = {"line": site.line, "column": site.column, "function": site.function, "call": site.call,
             "kind": site.kind, "text": site.text, "count": hmap.count(site), "pixels": hmap.pixels(site)}
    if site.variable is not None:
        entry["variable"] = site.variable
    return entry


def sites_json(hmap: HazardMap) -> list[dict]:
    """Every watched site (fired or not), in source order: ``shaderdbg hazards --json``."""
    return [site_json(hmap, s) for s in _ordered(hmap.sites)]


def _ordered(sites: list[HazardSite]) -> list[HazardSite]:
    return sorted(sites, key=lambda s: (s.line, s.column, s.index))


def print_hazards(console, hmap: HazardMap, limit: int = 3) -> None:
    """The sites that fired, with their first pixels; then how many were watched."""
    # rich only where a person reads the output: --json never loads it
    from rich import box
    from rich.table import Table
    from rich.text import Text
    fired = [s for s in _ordered(hmap.sites) if hmap.count(s)]
    h, w = hmap.states.shape
    console.print(Text(f"hazards: {len(fired)} of {len(hmap.sites)} watched conditions fired, at "
                       f"{int(np.count_nonzero(hmap.any))} of {w * h} pixels", style="bold"))
    if not fired:
        return
    table = Table(box=box.SIMPLE_HEAD)
    for col in ("line", "function", "call", "condition", "pixels", "first at (x,y)"):
        table.add_column(col, justify="right" if col in ("line", "pixels") else "left")
    for s in fired:
        where = hmap.pixels(s)
        shown = " ".join(f"{x},{y}" for x, y in where[:limit]) + (" …" if len(where) > limit else "")
        call = f"{s.variable} = …" if s.variable else s.text
        table.add_row(str(s.line), s.function, call, Text(s.kind, style="bold red"), str(len(where)), shown)
    from .measure import print_wide  # rich, as above
    print_wide(console, table)


#: the hazard map's two categories: yes/no data, no colour scale
FIRED = {0.0: ("did not fire", (60, 60, 110)), 1.0: ("fired", (250, 200, 40))}


def write_map(insp, path: str | Path) -> Path:
    """A PNG: where any hazard fired, then one panel per site that fired, in two colours with a
    legend (fired, did not fire), GL's bottom row at the bottom; discarded pixels chequered as in
    the heatmaps.

    Returns:
        The path written.
    """
    from .heatmap import heatmap  # only where a person reads the output or an image is asked for
    hmap = insp.hazards
    fired = [s for s in _ordered(hmap.sites) if hmap.count(s)]
    panels = [hmap.any] + [hmap.fired[..., s.index] for s in fired]
    names = ["any hazard"] + [f"line {s.line} {s.kind} in {s.variable}" if s.variable else
                              f"line {s.line} {s.call}: {s.kind}" for s in fired]
    values = np.stack(panels, axis=-1).astype(np.float64)
    title = f"hazard map of {insp.shader} ({len(fired)} of {len(hmap.sites)} conditions fired)"
    return save_png(heatmap(values, hmap.states, title=title, component_names=names, categories=FIRED,
                            axes=axis_labels(insp)), path)
