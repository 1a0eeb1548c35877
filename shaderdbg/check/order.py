"""The order a student's steps are checked in: the order the copy runs them, so the first that diverges is first.

A step's variable ranks where its line (the last that assigns it) first runs at the longest run of
the stage's first probe trace: a helper's lines where it is called, not where they are written; a
loop's in its first iteration; a variable copied from a helper (its line the helper's, where the
value is written) where the copy runs; a sub-expression or a helper's value just before its line
first runs. A step no variable holds comes right after the paper's step before it; a pair's vertex
steps come before its fragment steps.
"""

from __future__ import annotations


def run_order(trace) -> dict[tuple[str, int], int]:
    """Each (variable, line) a trace assigns, at the place in the trace's longest run where it first runs."""
    return _first_runs(trace)[0]


def _first_runs(trace) -> tuple[dict[tuple[str, int], int], dict[int, int]]:
    """Where each (variable, line) a trace assigns, and each line (any step: an assignment, a return), first
    runs in the trace's longest run."""
    trace = getattr(trace, "trace", trace)      # a pair's per-vertex view holds its trace
    row = int(trace.log.counts.argmax())
    assigned: dict[tuple[str, int], int] = {}
    lines: dict[int, int] = {}
    for i, step in enumerate(trace.steps(*trace.pixels[row])):
        lines.setdefault(step.line, i)
        if step.kind == "assign" and step.name:
            assigned.setdefault((step.name, step.line), i)
    return assigned, lines


def ranks(corr) -> tuple[dict[tuple[str, str, int], int], dict[tuple[str, int], int]]:
    """(stage, student variable, line) -> where it first runs (``run_order``), and (stage, line) -> where that line
    first runs (any step: an assignment, a return), for each traced stage."""
    out, lines = {}, {}
    for stage, traces in (("fragment", corr.traces), ("vertex", getattr(corr, "vertex_traces", {}))):
        first = next(iter(traces.values()), None)
        if first is not None:
            assigned, first_lines = _first_runs(first)
            out.update({(stage, *k): i for k, i in assigned.items()})
            lines.update({(stage, line): i for line, i in first_lines.items()})
    return out, lines


def student_order(corr):
    """A sort key for a check's steps under a correspondence: its stage, then where the copy runs it, a step
    without a variable right after the paper's before it."""
    place, last = {}, {}
    rank, lines = ranks(corr)
    named = {}
    for (stage, name, _), i in sorted(rank.items(), key=lambda kv: kv[1]):
        named.setdefault((stage, name), i)
    for i, m in enumerate(corr.steps):
        here = None
        if m.line:
            here = rank.get((m.stage, m.student, m.line), named.get((m.stage, m.student)))
            if here is None:
                here = _by_line(lines, m.stage, m.line)
        last[m.stage] = here if here is not None else last.get(m.stage, -1)
        place[(m.paper, m.stage)] = (m.stage != "vertex", last[m.stage], m.line is None, i)
    return lambda s: place.get((s.variable, s.stage), (True, 1 << 30, True, 0))


def _by_line(lines: dict[tuple[str, int], int], stage: str, line: int) -> float:
    """Where a value no assignment of its name records runs (a sub-expression, a helper's value; a line the longest
    run skips): just before the first step on its line, else before the first on a later line, else last."""
    at = lines.get((stage, line))
    if at is None:
        later = [i for (st, ln), i in lines.items() if st == stage and ln > line]
        at = min(later) if later else 1 << 29
    return at - 0.5
