"""The line of a guard's slip: a step computed under an ``if`` that lets it through where the paper's guard does not.

A step that is the paper's as if its guard always held ("a guard left out") was not left unguarded by a copy
that computes it inside an ``if`` testing one of its own values (``if (NdotL >= 0.0) { … }``, ``if (rv > 0.0)``):
the guard is there, and it is wrong — it tests the wrong value, or the wrong way. The mistake's line is the
guard's, not the line of the statement it guards, which computes what it should wherever it runs.

    guard_of(shader, 34)     # (33, "if (NdotL >= 0.0)"), or None: no if around line 34 tests a value of the copy
"""

from __future__ import annotations

import re

from ..pipeline.shader import Shader
from .steps import stage_shader


def at_guard(check, stages) -> None:
    """Where a check's first failure is a guard left out (``Diagnosis.kind`` "guard_left_out") at a statement
    under a guard of the copy's (``guard_of``), move the failure and its diagnosis to the guard's line.

    Args:
        check: the copy's ``ShaderCheck``, diagnosed.
        stages: the copy's stages (``Stages``).
    """
    d, first = check.diagnosis, check.first_failure
    if d is None or d.kind != "guard_left_out" or first is None or (first.variable, first.line) != (d.step, d.line):
        return
    found = guard_of(stage_shader(stages, first.stage), first.line)
    if found is not None:
        first.line = d.line = found[0]
        d.text = (d.text.rsplit(": a guard left out", 1)[0] + f": its guard, `{found[1]}` (line {found[0]}), lets it "
                  f"through where the paper's does not")


def guard_of(sh: Shader, line: int | None) -> tuple[int, str] | None:
    """The innermost ``if`` whose body holds the statement on `line` and whose condition reads a variable the
    shader computes (a local or a parameter, not only uniforms and constants).

    Args:
        sh: the copy (the stage that holds the statement).
        line: the statement's line.

    Returns:
        (the if's line, its text up to the condition's closing parenthesis), or None.
    """
    if line is None:
        return None
    info = sh.info
    inner = info.statements_on(line)
    if not inner:
        return None
    here = inner[-1]
    data = info.source.encode()
    around = [s for s in info.statements if s.type == "if_statement" and s.start < here.start and here.end <= s.end]
    for s in sorted(around, key=lambda s: -s.start):
        condition = _condition(data[s.start:s.end].decode(errors="replace"))
        if condition is None:
            continue
        computed = {v.name for v in info.variables if v.storage in ("local", "param")}
        if computed & set(re.findall(r"(?<![\w.])([A-Za-z_]\w*)", condition)):
            return s.line, f"if ({condition})"
    return None


def _condition(text: str) -> str | None:
    """The condition of the ``if`` statement `text`: what its first parentheses hold."""
    start = text.find("(")
    depth = 0
    for k in range(start, len(text)) if start >= 0 else ():
        depth += {"(": 1, ")": -1}.get(text[k], 0)
        if depth == 0:
            return " ".join(text[start + 1:k].split())
    return None
