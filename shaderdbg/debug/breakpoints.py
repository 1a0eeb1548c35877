"""Line breakpoints (condition, hit condition, log message) placed on a session's run, and what the
exception breakpoints and the stops' descriptions read in a step."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadValue
from ..pipeline.trace import Step
from . import condition as expr
from .values import as_recorded, leaf, recorded, segments

#: the exception breakpoints: filter id -> what a person reads
EXCEPTIONS = {"nan": "NaN or Inf produced", "discard": "discard"}
_IDENTIFIER = re.compile(r"[A-Za-z_]\w*")
_HIT = re.compile(r"^\s*(==|>=|<=|>|<|%)?\s*(\d+)\s*$")


@dataclass
class Breakpoint:
    """A line breakpoint, as a person sets it, and what the session found for it.

    Attributes:
        line: the line asked for.
        condition: stop only where this GLSL-like expression over the step's values holds.
        hit_condition: stop only on these hits (``3``: the third; ``>= 3``, ``% 2``…), counted over the
            hits whose condition held, from the start of the run.
        log_message: do not stop; say this (``{expr}`` replaced by its value) each time it is passed.
        id: its number in this session; verified: whether a statement of the run stands on its line;
        placed: the line it stops on (the first line at or after `line` that records a step);
        message: why it is unverified, or never stops at this pixel.
        hits: the steps (0-based) it stops at (a log point: says its message at).
        said: a log point's message at each of its hits.
    """

    line: int
    condition: str | None = None
    hit_condition: str | None = None
    log_message: str | None = None
    id: int = 0
    verified: bool = False
    placed: int | None = None
    message: str = ""
    hits: list[int] = field(default_factory=list)
    said: dict[int, str] = field(default_factory=dict, repr=False)


def place(bp: Breakpoint, session) -> None:
    """Find where `bp` stops in the session's run: its line (the first at or after the one asked for that
    records a step), its hits (visits of that line where the condition holds, filtered by the hit
    condition), or why it never stops (``bp.message``)."""
    lines = sorted({s.line for s in session.trace.plan.sites if s.kind != "loop"})
    placed = next((n for n in lines if n >= bp.line), None)
    bp.hits, bp.said, bp.message = [], {}, ""
    if placed is None:
        bp.verified, bp.placed = False, None
        bp.message = f"no statement at or after line {bp.line} records a step."
        return
    bp.verified, bp.placed = True, placed
    try:
        test = expr.parse(bp.condition) if bp.condition else None
        if bp.log_message:
            for part in placeholders(bp.log_message):
                expr.parse(part)
        wanted = hit_test(bp.hit_condition)
    except BadValue as e:
        bp.verified, bp.message = False, e.message
        return
    visits = [i for i, s in enumerate(session.steps) if s.line == placed and session.stack_of.visit_end(i)]
    if not visits:
        bp.message = f"line {placed} does not run at this {session.what}."
        return
    held, unresolved, errors, said_at = [], set(), [], {}
    for i, names in session.scopes(visits) if test is not None or bp.log_message else ((i, {}) for i in visits):
        if bp.log_message:
            said_at[i] = placeholders(bp.log_message, lambda e: _said(e, names))
        if test is None:
            held.append(i)
            continue
        try:
            if expr.truth(expr.evaluate(test, names), bp.condition):
                held.append(i)
        except expr.Unresolved as e:
            unresolved.add(str(e))
        except BadValue as e:
            errors.append(e.message)
    bp.hits = [i for n, i in enumerate(held, 1) if wanted(n)]
    bp.said = {i: said_at[i] for i in bp.hits if i in said_at}
    if not bp.hits:
        bp.message = (errors[0] if errors else
                      f"'{', '.join(sorted(unresolved))}' has no value at line {placed}." if unresolved and not held
                      else f"the condition never holds at line {placed} in this run." if not held
                      else f"the hit condition '{bp.hit_condition}' matches none of its {len(held)} hits.")


def _said(text: str, names: dict) -> str:
    """An expression's value in a log message (``<x: no value>`` where it has none there)."""
    try:
        rec = as_recorded(expr.evaluate(expr.parse(text), names))
        return leaf("", text, rec).text if rec else "{…}"
    except (expr.Unresolved, BadValue):
        return f"<{text}: no value>"


def hit_test(text: str | None):
    """A hit condition as a test of the hit's number: ``3`` (the third), ``>= 3``, ``% 2`` (every second)."""
    if not text or not text.strip():
        return lambda n: True
    m = _HIT.match(text)
    if not m:
        raise BadValue(f"cannot read the hit condition '{text}' (write 3, >= 3, > 2, < 5, == 4 or % 2).")
    op, k = m.group(1) or "==", int(m.group(2))
    if op == "%" and k == 0:
        raise BadValue("a hit condition '% 0' divides by zero.")
    return {"==": lambda n: n == k, ">=": lambda n: n >= k, "<=": lambda n: n <= k, ">": lambda n: n > k,
            "<": lambda n: n < k, "%": lambda n: n % k == 0}[op]


def placeholders(message: str, fill=None):
    """A log message's ``{expr}`` parts (fill None), or the message with each replaced by ``fill(expr)``."""
    parts = re.findall(r"\{([^{}]+)\}", message)
    if fill is None:
        return parts
    return re.sub(r"\{([^{}]+)\}", lambda m: fill(m.group(1)), message)


def made_here(session, s: Step) -> bool:
    """Whether a step's NaN or Inf was made there, not carried in: no value its statement reads held one
    already (for a parameter: what the call reads; for a call's result: the helper's return).

    Args:
        session: the ``Session`` whose run `s` is a step of.
    """
    i = s.index - 1
    if i == 0:
        return True
    stack = session.stack_of
    before = session.steps[i - 1]
    if before.kind == "return" and non_finite(before) and stack.top(i - 1) != stack.top(i):
        return False
    frames = stack.frames(i)
    text, act = s.site.text, frames[0].activation
    if s.kind == "assign" and act.entry and s.line == session.steps[act.entry].line and len(frames) > 1:
        lines = session.trace.source.splitlines()             # a parameter: what the call passes
        text, act = (lines[frames[1].line - 1] if frames[1].line <= len(lines) else ""), frames[1].activation
    read = set(_IDENTIFIER.findall(text))
    name = re.escape(s.name or "")
    if s.kind == "assign" and not re.search(rf"\b{name}\s*([-+*/]=|\+\+|--)|(\+\+|--)\s*{name}\b", text):
        read.discard(segments(s.name)[0])        # a plain assignment does not read its target
    values = {**session.fixed, **session.values_at(act, i - 1)}
    return not any(segments(path)[0] in read and not np.all(np.isfinite(rec.value))
                   for path, rec in values.items() if rec.gtype.kind == "float")


def non_finite(s: Step) -> bool:
    return s.gtype is not None and s.gtype.kind == "float" and s.value is not None and \
        not bool(np.all(np.isfinite(s.value)))


def said(s: Step) -> str:
    rec = recorded(s.gtype, s.value)
    what = s.name if s.kind in ("assign", "input", "expression") else s.kind
    return f"{what} = {leaf('', '', rec).text}" if rec else str(what)
