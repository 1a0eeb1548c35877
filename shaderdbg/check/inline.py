"""Paper steps a student computes inside an expression: the sub-expressions named by hand, and where they rank.

A step without a variable of its own is looked for among the sub-expressions a trace records
(``instrument.expressions``); ``--map STEP=LINE:EXPR`` names one, by its line and its text.

    expression_at(load("inline.frag"), "11:max(dot(N, L), 0.0)", "n_dot_l").span   # (start, end)
"""

from __future__ import annotations

import dataclasses
import re

from ..errors import UsageError
from ..instrument.expressions import Expression, subexpressions
from ..pipeline.shader import Shader

#: ``--map STEP=LINE:EXPR``
EXPRESSION = re.compile(r"^\s*(\d+)\s*:(.+)$")


def shown(student: Shader, e: Expression) -> str:
    """An expression's text as the student wrote it (a legacy shader's names, not the translation's)."""
    return student.legacy.shown(e.text) if student.legacy is not None else e.text


def expression_at(student: Shader, given: str, paper: str) -> Expression:
    """``--map STEP=LINE:EXPR``: the sub-expression of the student's line LINE written EXPR (spaces aside).

    Raises:
        UsageError: no such sub-expression there (the line's are listed).
    """
    line, text = EXPRESSION.match(given).groups()
    found = [e for e in subexpressions(student.info, None) if e.line == int(line)]
    squeeze = "".join(text.split())
    for e in found:
        if "".join(shown(student, e).split()) == squeeze:
            return dataclasses.replace(e, text=shown(student, e))
    lines = student.source.count("\n") + 1
    if not 1 <= int(line) <= lines:
        raise UsageError(f"--map {paper}={given}: {student.name} has lines 1 to {lines}, not {line}.")
    there = "; ".join(shown(student, e) for e in found) or "none"
    raise UsageError(f"--map {paper}={given}: line {line} of {student.name} has no sub-expression "
                     f"'{text.strip()}' (its sub-expressions: {there}).")


def tier(name: str, inside: set[str]) -> int:
    """How late a candidate is tried: a variable, a value by where it is (``result@16``, ``lambert()#2``,
    ``lambert:l#1``), a sub-expression, a vec4's rgb."""
    if name in inside:
        return 2
    return 3 if name.endswith(".rgb") else 1 if QUALIFIED.search(name) else 0


#: what marks a value named by where it is, not by a variable
QUALIFIED = re.compile(r"[@#:]|\(\)")


def expressions_of(trace) -> set[str]:
    """The sub-expressions a trace records, by text."""
    return {s.name for s in trace.plan.sites if s.kind == "expression"}
