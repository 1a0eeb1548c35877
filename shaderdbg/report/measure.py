"""The bench and the stability runs for people: rich tables in the terminal."""

from __future__ import annotations

from rich import box
from rich.console import Console
from rich.table import Table
from rich.text import Text

from .files import format_number

_VERDICT_STYLE = {"exact": "green", "within promise": "cyan", "flagged": "yellow", "as fp16": "magenta",
                  "SILENT": "bold red"}
#: these tables are wide; where the output is not a terminal (a pipe, a file) they get this width
PIPE_WIDTH = 160


def print_wide(console: Console, table: Table) -> None:
    """Print a wide table: at the terminal's width, or at least PIPE_WIDTH into a pipe or a file."""
    if console.is_terminal:
        console.print(table)
        return
    width = console.width
    console.width = max(width, PIPE_WIDTH)
    try:
        console.print(table)
    finally:
        console.width = width


def print_bench(console: Console, summary: list[dict]) -> None:
    """Encoding × size: warm time (compile out, compile in), errors, flags, Pareto front."""
    cache = summary[0].get("mesa_disk_cache") if summary else None
    note = {"off": "; compile in with Mesa's disk cache off",
            "on": "; compile in with Mesa's disk cache ON (mostly cache hits)"}.get(cache, "")
    table = Table(box=box.SIMPLE_HEAD, title=f"time per inspection against error (over the bench's variables{note})",
                  title_justify="left")
    for col in ("encoding", "size", "warm ms", "compile-in ms", "max abs", "mean abs", "max ULP", "mean ULP",
                "flagged", "Pareto"):
        table.add_column(col, justify="left" if col in ("encoding", "size", "Pareto") else "right")
    for s in sorted(summary, key=lambda s: (s["width"] * s["height"], s["warm_ms"])):
        front = "ULP+abs" if s["pareto"] and s["pareto_abs"] else "ULP" if s["pareto"] else \
            "abs" if s["pareto_abs"] else ""
        table.add_row(s["encoding"], f"{s['width']}x{s['height']}", f"{s['warm_ms']:.3f}", f"{s['compile_ms']:.2f}",
                      f"{s['max_abs']:.3g}", f"{s['mean_abs']:.3g}", f"{s['max_ulp']:.3g}", f"{s['mean_ulp']:.3g}",
                      str(s["flagged"]), Text(front, style="bold" if front else ""))
    print_wide(console, table)


def print_matrix(console: Console, results) -> None:
    """Regimes down, encodings across: what came back, and the verdict or flag."""
    encodings = list(dict.fromkeys(r.encoding for r in results))
    regimes = list(dict.fromkeys(r.regime for r in results))
    cell = {(r.regime, r.encoding): r for r in results}
    table = Table(box=box.SIMPLE_HEAD, title="value regimes through each encoding (what came back; verdict)",
                  title_justify="left")
    table.add_column("regime")
    for e in encodings:
        table.add_column(e)
    for regime in regimes:
        row = [regime]
        for e in encodings:
            r = cell[(regime, e)]
            verdict = ", ".join(r.flags) if r.flags else r.verdict
            row.append(Text(f"{format_number(float(r.got))}  {verdict}", style=_VERDICT_STYLE[r.verdict]))
        table.add_row(*row)
    print_wide(console, table)


def print_scenes(console: Console, results) -> None:
    """Each Blinn-Phong hazard scene: per variable the GPU's value and the paper's, and what fired."""
    table = Table(box=box.SIMPLE_HEAD, title="blinn_phong scenes that break its maths (GPU against paper)",
                  title_justify="left")
    for col in ("scene", "variable", "pixel", "GPU", "paper", "within bound", "hazards fired"):
        table.add_column(col)
    for res in results:
        fired = "; ".join(f"line {h['line']} {h['call']}: {h['kind']} ({h['count']} px)" for h in res.hazards)
        for i, v in enumerate(res.values):
            table.add_row(res.scene.name if i == 0 else "", v["variable"], f"{v['pixel'][0]},{v['pixel'][1]}",
                          _vector(v["gpu"]), _vector(v["paper"]),
                          Text("yes" if v["within"] else "no", style="green" if v["within"] else "bold red"),
                          Text(fired or "none", style="yellow" if fired else "dim") if i == 0 else "")
        table.add_section()
    print_wide(console, table)


def _vector(items: list) -> str:
    shown = [f"{float(x):.6g}" for x in items]
    return shown[0] if len(shown) == 1 else "(" + ", ".join(shown) + ")"
