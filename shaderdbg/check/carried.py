"""Marks carried forward: each paper step worked from the student's own values of the steps before it.

A step whose value is off only because an earlier step is off is right *given its operands*: the
paper's operation applied to the student's own operand values gives the student's value. The paper
is worked once more per probe scene with ``Steps(given=…)`` handing each later step the student's
value of every step the correspondence found a variable for, so a missing normalize costs the
normalize step, not every step after it.

    carried = Carried(corr, paper, inputs)       # inputs: probe name -> what the paper was worked from
    carried.follow()                             # steps no variable agreed with, found by value given operands
    carried.worked["default"].runs("n_dot_l")    # n_dot_l worked from the student's normal and light_dir

A step still without a variable whose reader fails given its operands is given the variable that computes it
(``failing``, then ``check.run``'s attribution) and the steps after it are looked for again; one that stays
without is inside the steps that read it, and a slip there costs them.
"""

from __future__ import annotations

import numpy as np

from ..compare.approx import Approx, _norm, _spacing
from ..errors import ShaderDbgError
from ..pipeline.shader import Shader
from .attribute import operands
from .correspond import Correspondence, Match, _width, agrees, candidates
from .targets import paper_outputs
from .values import agreeing
from .inline import expressions_of, tier
from .live import judged_at
from .names import similarity
from .steps import stage_shader

#: Match.how of a step found by its value given the student's operands
CARRIED = "carried"


class Carried:
    """The paper worked from a student's own operand values, per probe scene.

    Args:
        corr: the correspondence: its step Matches (filled in by ``follow``), traces and paper.
        paper: the paper (``compare.paper.Paper``) the correspondence was worked with.
        inputs: probe name -> the inputs the paper is worked from there (a pair's ``StageInputs``).
    """

    def __init__(self, corr: Correspondence, paper, inputs: dict):
        self.corr, self.paper, self.inputs = corr, paper, inputs
        stages = dict.fromkeys(m.stage for m in corr.steps)
        self.views = {stage: corr.of_stage(stage) for stage in stages}    # each stage's traces, read once
        self.worked: dict = {}

    def work(self) -> None:
        """Work the paper again in every probe scene, each step from the student's values of the steps before it."""
        self.worked = {p: self.paper.evaluate(inputs, self._given(p)) for p, inputs in self.inputs.items()}

    def of_stage(self, stage: str) -> dict:
        """probe name -> that stage's steps worked from the student's operands."""
        return {p: w.of_stage(stage) for p, w in self.worked.items()}

    def _given(self, probe: str):
        students = {(m.stage, m.paper): m.student for m in self.corr.steps if m.student}
        lines = {(m.stage, m.paper): m.line for m in self.corr.steps if m.student}
        runs = {}

        def given(stage: str, name: str, run: int, value: Approx) -> Approx | None:
            student = students.get((stage, name))
            if student is None:
                return None
            if (stage, name) not in runs:
                runs[(stage, name)] = len(self.corr.worked[probe].of_stage(stage).runs(name))
            hit = run + 1 if runs[(stage, name)] > 1 else None
            try:
                values, assigned, gtype = self.views[stage].frames.get(student, probe, hit)
            except (ShaderDbgError, KeyError):
                return None
            if gtype is None or values.shape[-1] != value.components:
                return None
            # where the student's value cannot matter (past an early return, read by nothing), the paper's is handed on
            trace = self.views[stage].traces.get(probe)
            keep = judged_at(trace, student, lines[(stage, name)]) if hit is None else None
            return theirs(value, values, assigned if keep is None else assigned & keep)
        return given

    def follow(self) -> list[Match]:
        """Give each step no variable holds the student's variable whose values agree with the paper's step
        worked from the student's operands (how: "carried"), in the paper's order; a variable another step holds
        is not taken. A variable found agrees with the step within its budget, so the paper is worked again once,
        after the pass, not after each.

        Returns:
            The Matches found.
        """
        self.work()
        found = []
        taken = {m.student for m in self.corr.rows if m.student}
        seen = {}
        outputs = paper_outputs(self.corr.against)
        for m in self.corr.steps:
            view = self.views[m.stage]
            if m.student is not None or not view.traces:
                continue
            if m.stage not in seen:
                trace = next(iter(view.traces.values()))
                lines, inside = candidates(trace), expressions_of(trace)
                widths = {n: _width(view.frames, n, view.worked) for n in lines}
                seen[m.stage] = lines, inside, widths
            lines, inside, widths = seen[m.stage]
            worked = self.of_stage(m.stage)
            width = next(iter(worked.values())).runs(m.paper)[-1].value.components
            order = {n: i for i, n in enumerate(lines)}
            ranked = sorted((n for n in lines if n not in taken and widths[n] == width), key=lambda n: (
                tier(n, inside), 0 if n in inside else -similarity(m.paper, n), order[n]))
            name = agreeing(view.frames, ranked, m.paper, worked, output=m.paper in outputs)
            if name is not None:
                m.student, m.line, m.how, m.score = name, lines[name], CARRIED, similarity(m.paper, name)
                taken.add(name)
                found.append(m)
        if found:
            self.work()
        return found

    def right(self) -> int:
        """How many steps' variables agree with the paper worked from the student's operands (after ``work``)."""
        return sum(agrees(self.views[m.stage].frames, m.student, m.paper, self.of_stage(m.stage))
                   for m in self.corr.steps if m.student is not None and self.views[m.stage].traces)

    def failing(self, own: dict[str, Shader]) -> list[Match]:
        """The steps no variable holds that a step reading them (in the bundled shader `own` of their stage)
        disagrees with, given the student's operands, or that another such failing step reads, or that no step
        reads (the output); in the paper's order. A step read only by steps that are right is inside them.
        """
        bad: set[tuple[str, str]] = set()
        for m in reversed(self.corr.steps):
            if m.student is not None or self.corr.inlined(m.paper, m.stage):
                continue
            view, worked = self.views[m.stage], self.of_stage(m.stage)
            names = [s.paper for s in self.corr.steps if s.stage == m.stage]
            read = readers(own[m.stage], names, m.paper)
            if not read:        # the output: nothing vouches for it
                bad.add((m.paper, m.stage))
            for r in read:
                reader = self.corr.step(r, m.stage)
                if (r, m.stage) in bad or reader.student is not None and not agrees(view.frames, reader.student, r,
                                                                                     worked):
                    bad.add((m.paper, m.stage))
                    break
        return [m for m in self.corr.steps if (m.paper, m.stage) in bad]


def theirs(value: Approx, values: np.ndarray, assigned: np.ndarray) -> Approx:
    """The student's values where they were assigned (the paper's `value` elsewhere), with the paper's budget for
    the step or one ULP of the student's value, whichever is more: a compiler may fuse the step into the next
    (``a*b + c*d`` as one fma), so what the next step reads may differ from the value captured by as much as the
    step's own rounding — of the student's value, which a slip may have made far larger than the paper's."""
    shape = values.shape
    mixed = np.where(assigned[..., None], values.astype(np.float64), np.broadcast_to(value.value, shape))
    err = np.broadcast_to(value.err, shape[:-1])
    own = np.where(assigned & (mixed != 0).any(-1), _norm(_spacing(mixed)), 0.0)    # an exact 0 stays exact
    return Approx(mixed, np.maximum(err, own), np.broadcast_to(value.mag, shape[:-1]))


def readers(own: Shader, steps: list[str], step: str) -> list[str]:
    """The paper steps whose statements in the bundled shader read `step`, in `steps`' order."""
    return [s for s in steps if s != step and step in operands(own, s, {step})]


def causes(own: Shader, steps: list[str], step: str, wrong: set[str]) -> list[str]:
    """The paper steps among `step`'s operands (its statement in the bundled shader) whose values are wrong."""
    return [s for s in steps if s in wrong and s in operands(own, step, set(steps))]


def settle(out, own) -> None:
    """Each step no variable holds (marks carried forward) is inside the steps that read it in the bundled shader:
    they are judged, given its paper value, and a slip there costs them (the line of the slip is theirs). One that
    no step reads fails, and so does one that such a failing step reads (last first: nothing computes them)."""
    failed: set[tuple[str, str]] = set()
    for s in reversed(out.steps):
        if not s.inside:
            continue
        names = [t.variable for t in out.steps if t.stage == s.stage]
        read = readers(stage_shader(own, s.stage), names, s.variable)
        orphan = next((r for r in read if (r, s.stage) in failed), None)
        if not read or orphan:
            failed.add((s.variable, s.stage))
            s.problem = (f"no variable of {out.sources.get(s.stage, 'the shader')} agrees with it, given its "
                         f"operands, and " + (f"`{orphan}`, which reads it, has none either" if orphan else
                                              "none has its name"))


def because(out, own) -> None:
    """Each step right given its operands whose value is not the paper's: the copy's names for the steps among
    its operands whose values are off (else for the first failure: the error came through an expression)."""
    first = out.first_failure
    for s in out.steps:
        s.given = ()
        if not s.passed or s.right or not s.results:
            continue
        names = [t.variable for t in out.steps if t.stage == s.stage]
        wrong = {t.variable for t in out.steps if t.stage == s.stage and (not t.right or (t.inside and t.problem))}
        found = causes(stage_shader(own, s.stage), names, s.variable, wrong)
        shown = {t.variable: t.name for t in out.steps}
        s.given = tuple(shown[v] for v in found) or ((first.name,) if first is not None else ())
