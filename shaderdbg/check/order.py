"""The order a student's steps are checked in: the order the copy runs them, so the first that diverges is first.

A step's variable ranks where its line (the last that assigns it) first runs at the longest run of
the stage's first probe trace: a helper's lines where it is called, not where they are written; a
loop's in its first iteration; a sub-expression just before its statement's assignment. A step no variable holds comes right after the paper's step before it;
a pair's vertex steps come before its fragment steps.
"""

from __future__ import annotations


def run_order(trace) -> dict[tuple[str, int], int]:
    """Each (variable, line) a trace assigns, in the order it first runs at the trace's longest run."""
    trace = getattr(trace, "trace", trace)      # a pair's per-vertex view holds its trace
    row = int(trace.log.counts.argmax())
    out: dict[tuple[str, int], int] = {}
    for step in trace.steps(*trace.pixels[row]):
        if step.kind == "assign" and step.name:
            out.setdefault((step.name, step.line), len(out))
    return out


def ranks(corr) -> dict[tuple[str, str, int], int]:
    """(stage, student variable, line) -> its rank in the run (``run_order``), for each traced stage."""
    out = {}
    for stage, traces in (("fragment", corr.traces), ("vertex", getattr(corr, "vertex_traces", {}))):
        first = next(iter(traces.values()), None)
        if first is not None:
            out.update({(stage, *k): i for k, i in run_order(first).items()})
    return out


def student_order(corr):
    """A sort key for a check's steps under a correspondence: its stage, then where the copy runs it, a step
    without a variable right after the paper's before it."""
    place, last, rank = {}, {}, ranks(corr)
    lines: dict[str, list[tuple[int, int]]] = {}
    for (stage, _, line), i in sorted(rank.items(), key=lambda kv: kv[1]):
        lines.setdefault(stage, []).append((line, i))
    for i, m in enumerate(corr.steps):
        here = rank.get((m.stage, m.student, m.line), _by_line(lines.get(m.stage, []), m.line)) if m.line else None
        last[m.stage] = here if here is not None else last.get(m.stage, -1)
        place[(m.paper, m.stage)] = (m.stage != "vertex", last[m.stage], m.line is None, i)
    return lambda s: place.get((s.variable, s.stage), (True, 1 << 30, True, 0))


def _by_line(run: list[tuple[int, int]], line: int) -> float:
    """Where a value no assignment records runs (a sub-expression; a line the longest run skips): just before the
    first assignment on its line that runs, else before the first on a later line, else after the run."""
    at = [i for ln, i in run if ln == line] or [i for ln, i in run if ln > line]
    return (at[0] if at else len(run)) - 0.5
