"""A failing step as the paper's operation on the student's operands, one of them changed the ways a slip changes it.

The paper is worked again in every probe scene from the values handed to the steps before (the student's, where
marks are carried forward), with one operand of the step changed: negated (a `-` for a `+`), left out (0: a term;
1: a factor; 1 and 2 alike: read only by a guard's condition), another paper step or input in its place (N·V for
N·L, the diffuse colour in the specular), two of them exchanged, or multiplied by an input (an extra factor). A
student's value that follows one of them, and not the paper's, names the slip and the operand:

    changed_operand("H", "half_vector", corr, sample)
    # ("negated_operand", "`H` is the paper's `half_vector` with `view_dir` (your `V`) negated: a flipped sign …")

Only a fragment shader's paper, and a step that runs once, are worked again; the step's operands are what its
statement in the bundled shader reads (``attribute.operands``).
"""

from __future__ import annotations

import numpy as np

from ..compare import paper as papers
from ..compare.approx import Approx
from .attribute import operands
from .steps import stage_shader
from .targets import bundled_stages


def given_operands(step: str, corr) -> list[str]:
    """The student's names (backticked) for the paper steps that `step` reads and the student computes."""
    first = next(iter(corr.worked.values()))
    names = set(first.steps)
    read = operands(stage_shader(bundled_stages(corr.against), "fragment"), step, names) if first.vertex is None \
        else set()
    shown = []
    for o in first.steps:
        m = corr.step(o)
        if o in read and m is not None and m.student:
            shown.append(f"`{m.student}`")
    return shown


class _Reached(Exception):
    """The reworked paper has computed the step asked for (its value): the steps after it need not be."""

    def __init__(self, value: Approx):
        super().__init__()
        self.value = value


#: the changes tried, in this order (a likelier slip first)
KINDS = ("negated_operand", "left_out", "factor_left_out", "wrong_operand", "exchanged", "extra_factor")


def _filled(v: Approx, c: float) -> Approx:
    return Approx(np.full_like(np.asarray(v.value, np.float64), c), 0.0)


def changed_operand(name: str, step: str, corr, s):
    """(kind, text, None) of the first change of the step's operands whose paper value the student's values (`s`, a
    ``diagnose._Sample`` of `name` beside `step`) follow, else None.

    The paper's operation on the student's operands with one of them changed the ways a slip changes it:
    negated (a flipped sign), left out (0: a term; 1: a factor; 1 or 2 alike: a guard's condition), another step or
    input in its place (a wrong input), two of them exchanged, multiplied by an input (an extra factor). The paper
    is worked again from the values handed to the steps before, up to this step only; a fragment shader's paper, a
    step that runs once."""
    worked = corr.worked
    first = next(iter(worked.values()))
    if first.vertex is not None or type(first.inputs) is not papers.Inputs or len(first.runs(step)) != 1:
        return None
    names = list(first.steps)
    inputs = list(first.inputs.arrays)
    before = names[:names.index(step)]
    read = operands(stage_shader(bundled_stages(corr.against), "fragment"), step, set(names) | set(inputs))
    read = [o for o in before + inputs if o in read]
    width = {o: _operand_value(first, o).components for o in before + inputs}
    paper = papers.paper_of(corr.against)
    rows = {probe: [(i, x, y) for i, (p, x, y) in enumerate(s.where) if p == probe] for probe in worked}
    for kind in KINDS:
        for o in read:
            for other, changes in _changes(kind, o, read, before + inputs, inputs, width):
                if not _follows(paper, worked, rows, step, changes, s):
                    continue
                if kind == "factor_left_out" and _follows(paper, worked, rows, step, {o: lambda _, v: _filled(v, 2.0)},
                                                          s):
                    kind = "guard_left_out"     # 2 for 1 changes nothing: the step reads it only in a condition
                return kind, _changed_text(kind, name, step, o, other, corr), None
    return None


def _changes(kind: str, o: str, read: list[str], pool: list[str], inputs: list[str], width: dict):
    """(the other value named, {operand: change(the probe's steps, its value)}) of one kind of slip in operand `o`."""
    if kind == "negated_operand":
        yield None, {o: lambda steps, v: -v}
    elif kind in ("left_out", "factor_left_out"):
        yield None, {o: lambda steps, v, c=float(kind == "factor_left_out"): _filled(v, c)}
    elif kind == "wrong_operand":
        for r in (r for r in pool if r != o and width[r] == width[o]):
            yield r, {o: lambda steps, v, r=r: _operand_value(steps, r)}
    elif kind == "exchanged":
        for r in read[read.index(o) + 1:]:
            if width[r] == width[o]:
                yield r, {o: lambda steps, v, r=r: _operand_value(steps, r),
                          r: lambda steps, v: _operand_value(steps, o)}
    else:
        for r in (r for r in inputs if r != o and width[r] in (1, width[o])):
            yield r, {o: lambda steps, v, r=r: v * _operand_value(steps, r)}


def _operand_value(steps, o: str) -> Approx:
    """What a step read as `o`: the value handed on for a paper step (the student's, where given), else the input."""
    return steps.handed[o][-1] if o in steps.handed else steps.inputs[o]


def _follows(paper, worked: dict, rows: dict, step: str, changes: dict, s) -> bool:
    """Whether the student's values follow the paper's `step` worked with its operands changed (`changes`) in every
    probe scene, where the change moves the paper's value somewhere and does not leave it 0 everywhere."""
    moved = alive = False
    for probe, steps in worked.items():
        at = rows[probe]
        if not at:
            continue
        inputs = steps.inputs
        held = {o: change(steps, inputs[o]) for o, change in changes.items() if o not in steps.handed}
        if held:
            inputs = papers.Inputs(inputs.arrays, inputs.textures, inputs.size, {**inputs.approx, **held})

        def given(stage, n, run, value, steps=steps):
            if n == step:
                raise _Reached(value)
            theirs = steps.handed[n][run] if n in steps.handed and run < len(steps.handed[n]) else None
            return changes[n](steps, theirs if theirs is not None else value) if n in changes else theirs
        with np.errstate(all="ignore"):
            try:
                paper.evaluate(inputs, given)
                return False
            except _Reached as done:
                i, xs, ys = (np.array(c) for c in zip(*at))
                want = done.value.expected((*inputs.size[::-1], s.p.shape[-1])).astype(np.float64)[ys, xs]
        if not s.close(s.a[i], want):
            return False
        moved = moved or not s.close(want, s.p[i])
        alive = alive or not s.close(want, 0 * want)
    return moved and alive        # a value 0 everywhere follows whatever is multiplied by 0: no explanation


def _changed_text(kind: str, name: str, step: str, o: str, other: str | None, corr) -> str:
    """One sentence of what a changed operand means."""
    def yours(n: str) -> str:
        student = corr.student_of(n)
        return f"`{n}`" + (f" (your `{student}`)" if student and student != n else "")
    head = f"`{name}` is the paper's `{step}` with {yours(o)}"
    without = f"`{name}` is the paper's `{step}` without {yours(o)}"
    return {"negated_operand": f"{head} negated: a flipped sign (a `-` for a `+`, or a subtraction's operands "
                               f"swapped)",
            "left_out": f"{without}, as if it were 0: a term left out",
            "factor_left_out": f"{without}, as if it were 1: a factor left out",
            "guard_left_out": f"`{name}` is the paper's `{step}` as if its condition on {yours(o)} always held: a "
                              f"guard left out (`… > 0.0 ? … : 0.0`)",
            "wrong_operand": f"`{name}` is the paper's `{step}` with {yours(other or '')} in place of {yours(o)}: a "
                             f"wrong input used",
            "exchanged": f"`{name}` is the paper's `{step}` with {yours(o)} and {yours(other or '')} exchanged: two "
                         f"operands swapped",
            "extra_factor": f"{head} multiplied by {yours(other or '')} too: an extra factor"}[kind]
