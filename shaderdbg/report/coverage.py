"""Coverage and condition maps for people and programs: tables, JSON, PNG maps with a legend."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from rich import box
from rich.console import Console
from rich.table import Table
from rich.text import Text

from ..pipeline.coverage import Coverage
from ..types import State
from .files import save_png


def coverage_json(cov: Coverage) -> dict:
    """{"shader", "size", "mechanism", "overflow", "lines": [{"line", "text", "pixels", "runs"}],
    "branches": [{"line", "construct", "true_pixels", "false_pixels", "true", "false"}],
    "loops": [{"line", "construct", "min", "max", "mean"}], "cost": {"min", "max", "mean"}}."""
    return {"shader": cov.shader, "size": list(cov.size), "mechanism": cov.mechanism, "overflow": cov.overflow,
            "lines": [{"line": c.line, "text": c.text, "pixels": c.pixels, "runs": c.runs} for c in cov.lines],
            "branches": [{"line": b.line, "construct": b.construct, "true_pixels": b.true_pixels,
                          "false_pixels": b.false_pixels, "true": b.true, "false": b.false} for b in cov.branches],
            "loops": [{"line": lp.line, "construct": lp.construct, **lp.stats} for lp in cov.loops],
            "cost": {"min": int(cov.cost.min()), "max": int(cov.cost.max()), "mean": float(cov.cost.mean())}}


def print_coverage(console: Console, cov: Coverage) -> None:
    """Per line: pixels that ran it and runs; per branch the sides taken; per loop its trip counts."""
    total = cov.size[0] * cov.size[1]
    console.print(Text.assemble(("coverage", "bold"), f" of {cov.shader}, {cov.size[0]}x{cov.size[1]} "
                                f"({total} pixels)"))
    lines = Table(box=box.SIMPLE_HEAD)
    for col, justify in (("line", "right"), ("source", "left"), ("pixels", "right"), ("runs", "right")):
        lines.add_column(col, justify=justify, overflow="fold")
    for c in cov.lines:
        lines.add_row(str(c.line), Text(c.text, style="dim"), f"{c.pixels}/{total}", str(c.runs),
                      style="" if c.pixels else "red")
    console.print(lines)
    if cov.branches:
        table = Table(box=box.SIMPLE_HEAD, title="branches: pixels that took each side")
        for col in ("line", "construct", "true (pixels)", "false (pixels)"):
            table.add_column(col, justify="right" if col != "construct" else "left")
        for b in cov.branches:
            table.add_row(str(b.line), b.construct, f"{b.true} ({b.true_pixels})", f"{b.false} ({b.false_pixels})")
        console.print(table)
    if cov.loops:
        table = Table(box=box.SIMPLE_HEAD, title="loops: iterations per pixel")
        for col in ("line", "construct", "min", "max", "mean"):
            table.add_column(col, justify="right" if col != "construct" else "left")
        for lp in cov.loops:
            st = lp.stats
            table.add_row(str(lp.line), lp.construct, str(st["min"]), str(st["max"]), f"{st['mean']:.2f}")
        console.print(table)
    cost = cov.cost
    notes = [f"steps per pixel: min {int(cost.min())}, max {int(cost.max())}, mean {float(cost.mean()):.1f}",
             f"log: {cov.mechanism}"]
    if cov.overflow:
        notes.append(f"{cov.overflow} pixels overflowed their log: their counts are a floor")
    console.print(Text("; ".join(notes), style="yellow" if cov.overflow else "dim"))


def write_count_map(counts: np.ndarray, path: str | Path, title: str, label: str) -> Path:
    """A per-pixel count (steps executed, runs of a line) as a PNG heatmap with its colour bar."""
    from .heatmap import heatmap  # Pillow only where an image is asked for
    values = counts.astype(np.float32)[..., None]
    states = np.full(counts.shape, State.OK, np.uint8)
    return save_png(heatmap(values, states, title=title, component_names=[label]), path)


def where_json(expression: str, line: int | None, insp) -> dict:
    """{"expression", "line", "shader", "size", "true", "false", "unreached", "discarded", "pixels": [[x, y]…]}."""
    held, ran = _where_masks(insp)
    ys, xs = np.nonzero(held)
    return {"expression": expression, "line": line, "shader": insp.shader, "size": list(insp.size),
            "true": int(held.sum()), "false": int((ran & ~held).sum()),
            "unreached": int((insp.states == State.UNREACHED).sum()),
            "discarded": int((insp.states == State.DISCARDED).sum()),
            "pixels": [[int(x), int(y)] for x, y in zip(xs, ys)]}


def print_where(console: Console, expression: str, line: int | None, insp, shown: int = 8) -> None:
    held, ran = _where_masks(insp)
    ys, xs = np.nonzero(held)
    where = f"after line {line}" if line else "on entry to main"
    console.print(Text.assemble((expression, "bold"), f" holds at {int(held.sum())} of {held.size} pixels "
                                f"{where} in {insp.shader} (false at {int((ran & ~held).sum())}; "
                                f"not reached at {int((~ran).sum())})"))
    if len(xs):
        first = ", ".join(f"({int(x)}, {int(y)})" for x, y in list(zip(xs, ys))[:shown])
        console.print(Text(f"pixels: {first}{', …' if len(xs) > shown else ''}", style="dim"))


#: a condition's two categories: yes/no data, no colour scale
HOLDS = {0.0: ("does not hold", (60, 60, 110)), 1.0: ("holds", (250, 200, 40))}


def write_where_map(insp, path: str | Path, expression: str) -> Path:
    """Where the condition held and where it did not, in two colours with a legend; unreached and
    discarded pixels marked as in the heatmaps."""
    from .axes import axis_labels
    from .heatmap import heatmap  # Pillow only where an image is asked for
    values = np.where(insp.frame.captured, insp.values[..., 0].astype(np.float64), np.nan)[..., None]
    return save_png(heatmap(values, insp.states, title=f"where {expression}", component_names=["condition"],
                            categories=HOLDS, axes=axis_labels(insp)), path)


def _where_masks(insp) -> tuple[np.ndarray, np.ndarray]:
    ran = insp.frame.captured
    return ran & (insp.values[..., 0] != 0), ran
