"""Traces for people and programs: a pixel's steps as a table or JSON, and the source with each line's values."""

from __future__ import annotations

from rich import box
from rich.console import Console
from rich.table import Table
from rich.text import Text

from ..pipeline.trace import Step, Trace
from .data import format_value, value_json
from .hints import trace_hint

_KIND_STYLE = {"branch": "cyan", "call": "magenta", "return": "magenta", "discard": "yellow", "input": "dim"}


def select(steps: list[Step], only: str | None = None, first: int | None = None,
           last: int | None = None) -> list[Step]:
    """The steps of one variable (``only``), or between two lines (``first`` .. ``last``, inclusive); never
    those inside a GLSL 1.x translation's own helpers (``texture2D``'s, on the user's line that calls it)."""
    return [s for s in steps if not _translation_helper(s) and (only is None or only in (s.name, s.site.key))
            and (first is None or s.line >= first) and (last is None or s.line <= last)]


def _translation_helper(step: Step) -> bool:
    return (step.site.function or "").startswith("sdbg_")


def produced(step: Step) -> str:
    """What a step did, in a line: ``n_dot_l = 0.7071068``, ``if → true``, ``discard``, ``return 0.5``."""
    value = format_value(step.value, step.gtype) if step.gtype is not None else None
    name = step.site.key             # ``x@6`` where a block's x shadows another
    kind = step.kind
    if kind in ("assign", "input"):
        return f"{name} = {value}"
    if kind == "branch":
        if step.gtype is not None and step.gtype.kind == "bool":
            return f"{name} → {value}"
        return f"{name} ({value})"          # a switch's selector
    if kind == "call":
        return f"call {name}()"
    if kind == "return":
        return f"return {value}" if value is not None else "return"
    if kind == "statement":
        return name or "ran"           # break, continue; a void call: ran
    return kind


def trace_json(trace: Trace, x: int, y: int, steps: list[Step] | None = None) -> dict:
    """{"pixel", "shader", "mechanism", "capacity_words", "discarded", "overflow", "steps": [...]}.

    Each step: step, line, function, iteration, kind, variable, type, text, hit, value, bits
    (value and bits as ``inspect --json`` gives them; null for a call or a bare return).
    """
    steps = trace.steps(x, y) if steps is None else steps
    where = {"vertex": x} if trace.shader_stage == "vertex" else {"pixel": [x, y]}
    return {**where, "stage": trace.shader_stage, "shader": trace.shader, "mechanism": trace.mechanism,
            "renderer": trace.renderer, "capacity_words": trace.capacity, "discarded": trace.discarded(x, y),
            "overflow": trace.overflow(x, y), "steps": [step_json(s) for s in steps],
            "hints": [h.to_json() for h in [trace_hint(trace, x, y)] if h is not None]}


def step_json(s: Step) -> dict:
    return {"step": s.index, "line": s.line, "function": s.site.function, "iteration": s.iteration,
            "kind": s.kind, "variable": s.site.key if s.kind in ("assign", "input") else None,
            "construct": s.name if s.kind == "branch" else None,
            "type": s.gtype.name if s.gtype else None, "text": s.site.text, "hit": s.hit,
            **value_json(s.value, s.bits)}


def print_trace(console: Console, trace: Trace, x: int, y: int, steps: list[Step] | None = None) -> None:
    """The steps of one pixel, in order: step, line, function, loop iteration, statement, what it produced."""
    steps = trace.steps(x, y) if steps is None else steps
    console.print(Text.assemble(("trace", "bold"), f" of {trace.shader} at {_at(trace, x, y)}: "
                                f"{len(trace.steps(x, y))} steps", style=""))
    table = Table(box=box.SIMPLE_HEAD)
    for col, justify in (("step", "right"), ("line", "right"), ("function", "left"), ("iter", "right"),
                         ("statement", "left"), ("produced", "left")):
        table.add_column(col, justify=justify, overflow="fold")
    for s in steps:
        table.add_row(str(s.index), str(s.line), s.site.function or "(entry)",
                      str(s.iteration) if s.iteration else "", Text(s.site.text, style="dim"),
                      Text(produced(s), style=_KIND_STYLE.get(s.kind, "")))
    console.print(table)
    _footer(console, trace, x, y)


def print_source(console: Console, trace: Trace, x: int, y: int, steps: list[Step] | None = None) -> None:
    """The shader's source with what each line produced at the pixel beside it (a loop line lists
    its iterations), like an editor's inlay hints."""
    steps = trace.steps(x, y) if steps is None else steps
    by_line: dict[int, list[Step]] = {}
    for s in steps:
        by_line.setdefault(s.line, []).append(s)
    lines = trace.source.splitlines()
    width = max((len(t) for t in lines), default=0)
    console.print(Text.assemble(("trace", "bold"), f" of {trace.shader} at {_at(trace, x, y)}"))
    for number, text in enumerate(lines, 1):
        hints = "; ".join(produced(s) for s in by_line.get(number, []))
        row = Text(f"{number:4d}  ", style="dim")
        row.append(text.ljust(width))
        if hints:
            row.append("   // " + hints, style="cyan")
        console.print(row, soft_wrap=True)
    _footer(console, trace, x, y)


def _at(trace: Trace, x: int, y: int) -> str:
    return f"vertex {x}" if trace.shader_stage == "vertex" else f"pixel ({x}, {y})"


def _footer(console: Console, trace: Trace, x: int, y: int) -> None:
    each = "vertex" if trace.shader_stage == "vertex" else "pixel"
    notes = [f"log: {trace.mechanism}, {trace.capacity} words per {each}"]
    if trace.discarded(x, y):
        notes.append("the fragment was discarded: nothing after the discard ran")
    if not trace.steps(x, y) and trace.shader_stage == "fragment":
        notes.append("no fragment ran here (on a mesh: none of its triangles covers this pixel)")
    lost = trace.overflow(x, y)
    if lost:
        notes.append(f"overflow: {lost} later records did not fit (raise --capacity)")
    console.print(Text("; ".join(notes), style="yellow" if lost else "dim"))
    hint = trace_hint(trace, x, y)
    if hint is not None:
        console.print(Text(hint.text(), style="yellow"))
