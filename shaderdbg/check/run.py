"""`shaderdbg check`: every named step of a shader beside its paper, over probe scenes, with verdicts.

For every named step of the paper, in the order of the checked sources (a pair's vertex
stage first, per vertex; then the fragment stage, per pixel), the step is captured on the
GPU in every probe scene (``checkscene``; once per run for a step in a loop) and judged
against the paper's value and budget (``compare.judge``). A copy's steps are judged twice (``carried``): against
the paper's own chain ("is the value right?") and as the paper's operation on the copy's own values of the
step's operands ("is the step right, given what came before?"); the marking (``Target.marking``) says which
verdict counts: "carried" (the default) the second, so one slip costs its own step, "strict" the first.
"""

from __future__ import annotations

import contextlib
import copy
import difflib
import re
import time
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np

from .. import render, resources
from ..compare import paper as papers
from ..compare.verdict import judge
from ..errors import NotCapturable, NotInScope, UnknownVariable, UsageError
from ..pipeline.inspector import Inspector
from ..pipeline.shader import Shader
from ..render import tracing
from .attribute import attribute, normalized_in_place, untangle, widen
from .carried import Carried, because, settle
from .correspond import correspond
from .diagnose import diagnose, worst_samples
from .guard import at_guard
from .inline import expressions_of
from .interpolation import shading_rate
from .live import judged_at
from .order import student_order
from .pairs import correspond_pair, student_pair
from .steps import bundled_with_papers, helper_at, line_of, named_steps, stage_shader
from .targets import (ProbeScene, Stages, Target, bundled_stages, paper_inputs, paper_name, paper_outputs,
                      probe_scenes, stages_of)
from .values import VARIABLE, candidates, recorded, sum_start
from .verdicts import Captured, NamedStep, ProbeResult, ShaderCheck, StepCheck, Timings

__all__ = ["Checker", "Target", "ProbeScene", "named_steps", "probe_scenes", "paper_name", "bundled_with_papers"]

#: diagnoses that name no slip of the step itself: its variable is taken after the one that reads its operands
WEAK = ("other_step", "nearest")
#: progress callback: (done, total, what is being checked)
Progress = Callable[[int, int, str], None]


@contextlib.contextmanager
def _timed(inspector: Inspector, timings: Timings | None):
    """Charge the renderer's link, first-draw compile, draw and readback time to `timings`."""
    if timings is None:
        yield
        return
    r = inspector.renderer
    r.clock = clock = render.Clock()
    try:
        yield
    finally:
        r.clock = None
        timings.link += clock.link
        timings.jit += clock.jit
        timings.draw += clock.draw
        timings.readback += clock.readback
        timings.programs += clock.programs


class Checker:
    """Checks shaders against bundled shaders' papers on one Inspector.

    Args:
        inspector: where to render (default: a new one).
        progress: called as (done, total, what) while checking.
        timings: filled in when given.
        fail_fast: stop checking a shader at its first step that diverges.
        precision: "mediump=fp16": every step captured as a 16-bit GPU computes it (see
            ``Inspector.inspect``), so the table says which steps a phone moves off the paper, by how much.
    """

    def __init__(self, inspector: Inspector | None = None, progress: Progress | None = None,
                 timings: Timings | None = None, fail_fast: bool = False, precision: str | None = None):
        self.inspector = inspector or Inspector()
        self.progress = progress
        self.timings = timings
        self.fail_fast = fail_fast
        self.precision = precision
        self._done = self._total = 0
        self._renderer = ""
        self._traces: dict = {}      # the target's whole-frame trace per probe scene
        self._corr = None            # a copy's names for the paper's (``correspond``)
        self._carried = None         # the paper worked from the copy's own operands (``carried``)
        self._last = None            # the last checked shader's stages, paper and probes (``beside``)

    def run(self, targets: list) -> list[ShaderCheck]:
        """Check each target (a ``Target``, or a (shader, against) pair; against None: a bundled
        shader against its own paper).

        Raises:
            UsageError: a shader without a paper, a path without `against`.
            CompileError: a checked shader that does not compile (at the user's line).
        """
        t0 = time.perf_counter()
        plans = [self._plan(as_target(t)) for t in targets]
        self._done, self._total = 0, sum(p[-1] for p in plans)
        with _timed(self.inspector, self.timings):
            out = [self._check(*plan[:-1]) for plan in plans]
        if self.timings is not None:
            self.timings.total += time.perf_counter() - t0
        return out

    def _plan(self, target: Target):
        name = paper_name(target.shader, target.against)
        paper = papers.paper_of(name)
        stages = stages_of(target)
        probes = probe_scenes(name)
        steps = named_steps(name, stages)
        return target, stages, name, paper, probes, steps, sum(s.runs for s in steps) * len(probes)

    def _tick(self, what: str, n: int = 1) -> None:
        self._done += n
        if self.progress is not None:
            self.progress(self._done, self._total, what)

    def _check(self, target: Target, stages: Stages, name: str, paper, probes, steps) -> ShaderCheck:
        label = target.label
        evaluated: dict[str, papers.Steps] = {}     # the paper, once per probe scene
        self._traces, self._corr, self._carried, self._diagnosed = {}, None, None, None
        if target.shader != name and stages.vertex is None:
            self._correspond(target, stages, name, probes, evaluated)
        elif student_pair(target, stages, self.inspector.renderer):
            self._correspond_pair(target, stages, name, probes, evaluated)
        self._renderer = ""
        if self._corr is not None and target.marking == "carried":
            inputs = ({p.name: paper_inputs(name, p) for p in probes} if stages.vertex is not None else
                      {p: w.inputs for p, w in self._corr.worked.items()})
            self._carried = Carried(self._corr, paper, inputs)
            self._carry(stages, name, probes)
        kept = self._check_steps(stages, name, paper, probes, evaluated, steps, label)
        sources = {"fragment": _shown(stages.fragment)}
        if stages.vertex is not None:
            sources["vertex"] = _shown(stages.vertex)
        out = ShaderCheck(label, name, probes, kept, self._renderer, sources, self._corr, marking=target.marking)
        if self._carried is not None:
            own = bundled_stages(name)
            settle(out, own)
            because(out, own)
        if self._corr is not None and not out.passed:
            judged = self._corr if self._carried is None else _given_view(self._corr, self._carried)
            out.diagnosis = shading_rate(out, self._corr) or diagnose(out, judged)
            at_guard(out, stages)
            _sum_started(out, self._corr)
            if self._carried is None:
                self._attribute(out, stages, name, paper, probes, evaluated, label)
        for s in out.steps:
            s.within = helper_at(stage_shader(stages, s.stage), s.line)
        if self._corr is not None:
            self._corr.forget()     # checked: a report (or a worker's reply) is light
        given = None if self._carried is None else self._carried.worked
        self._carried = None
        self._last = (stages, name, paper, {p.name: p for p in probes}, evaluated, given)
        return out

    def _check_steps(self, stages: Stages, name: str, paper, probes, evaluated, steps: list[NamedStep],
                     label: str) -> list[StepCheck]:
        """The steps checked in the order the copy runs them (up to the first failure, with fail_fast)."""
        if self._corr is not None:
            steps = sorted(steps, key=student_order(self._corr))
        results = [_step_check(stages, s, self._corr, self._carried is not None) for s in steps]
        stopped, kept = False, []
        for step in results:
            if stopped:
                self._tick(f"{label}: stopped at the first failure", step.runs * len(probes))
                continue
            self._check_step(stages, name, paper, probes, evaluated, step, label)
            kept.append(step)
            stopped = self.fail_fast and not step.passed
        return kept

    def _carry(self, stages: Stages, name: str, probes) -> None:
        """Marks carried forward, before the check: the steps right given the student's operands found by those
        values; then, the first step no variable holds that a step reading it fails (given the student's operands)
        is given the student's variable that computes it (the diagnosis' variable, else ``attribute``'s: its
        operands, its position), and the steps after it are looked for again, until none is left to give."""
        own = bundled_stages(name)
        shaders = {stage: stage_shader(own, stage) for stage in dict.fromkeys(m.stage for m in self._corr.steps)}
        for _ in range(len(self._corr.steps)):
            self._carried.follow()
            if not self._attribute_first(self._carried.failing(shaders), stages, own, probes):
                break
        for stage, sh in shaders.items():
            untangle(self._corr, stage_shader(stages, stage), sh, stage)
            widen(self._corr, stage_shader(stages, stage), sh, stage)
        self._carried.work()
        for stage in shaders:
            normalized_in_place(self._corr, stage, self._carried.of_stage(stage))

    def _attribute_first(self, failing: list, stages: Stages, own: Stages, probes) -> bool:
        """Give one failing step a variable (``_attribute_one``): of those that can be given one, the one after which
        most steps are right given their operands — a factored sum (``kd * (ambient + n_dot_l * light)``) fails
        given the paper's specular where the student's specular term is wrong; given that term, the sum is right,
        where giving the sum to the diffuse step leaves it wrong. Returns whether one was given."""
        best = None
        for m in failing:
            if not self._attribute_one(m, stages, own, probes):
                continue
            for _ in self._as_read(m):
                self._carried.work()
                right = self._carried.right()
                if best is None or right > best[0]:
                    best = (right, m, m.student, m.line, m.how, m.score)
            m.clear()
        if best is not None:
            m = best[1]
            m.student, m.line, m.how, m.score = best[2:]
        return best is not None

    def _as_read(self, match):
        """The variable given to `match` as it is, then, where the diagnosis found one line's assignment (``d@23``)
        not clamped where the paper clamps and the variable is assigned again later (``if (d > 0.0) d = 0.0;``), as
        the later steps read it: its last assignment, the step's value once the student has clamped it in place,
        and the line of a slip in clamping it. (A sum started at one line and added to later is not finished in
        place: its start may be the slip, a term left out of it.)"""
        yield
        at = VARIABLE.fullmatch(match.student or "")
        if at is None or at.group("line") is None or getattr(self._diagnosed, "kind", None) != "unclamped":
            return
        name = match.student.replace(f"@{at.group('line')}", "")
        line = candidates(next(iter(self._corr.of_stage(match.stage).traces.values()))).get(name)
        if line is not None and line > int(at.group("line")):
            match.student, match.line = name, line
            yield

    def _attribute_one(self, match, stages: Stages, own: Stages, probes) -> bool:
        """Give one step without a variable the student's variable that computes it — the diagnosis' variable where
        it names a slip of this step (a missing normalize, a flipped sign…) at a variable, else the one that reads
        its operands, else the diagnosis' (a sub-expression; another step's value, the nearest), else the one where
        it stands (``attribute``); the other steps stay without. Returns whether it was given one. (A sub-expression
        the diagnosis names, ``dot(n, l)`` "not clamped", may be inside the variable that computes the step
        otherwise, ``abs(dot(n, l))``.)"""
        step = StepCheck(match.paper, None, stage=match.stage)
        diagnosis = self._diagnosed = diagnose(_Failing(step, probes), _given_view(self._corr, self._carried))
        if diagnosis is not None and diagnosis.kind not in WEAK and VARIABLE.fullmatch(diagnosis.student or ""):
            self._attribute_as(match, stages, own, diagnosis)
            if match.student is not None:
                return True
        self._attribute_as(match, stages, own, None)
        if match.how == "operands":
            return True
        match.clear()
        self._attribute_as(match, stages, own, diagnosis)
        return match.student is not None

    def _attribute_as(self, match, stages: Stages, own: Stages, diagnosis) -> None:
        for m in attribute(self._corr, stage_shader(stages, match.stage), stage_shader(own, match.stage),
                           diagnosis, match.stage):
            if m is not match:
                m.clear()

    def _attribute(self, out: ShaderCheck, stages: Stages, name: str, paper, probes, evaluated, label: str) -> None:
        """The steps no variable agrees with, given the student's variable that computes them (``attribute``)
        and judged as it, where they stand (a step without a variable was placed after the paper's before it)."""
        own = bundled_stages(name)
        for stage in dict.fromkeys(s.stage for s in out.steps):
            for m in attribute(self._corr, stage_shader(stages, stage), stage_shader(own, stage), out.diagnosis,
                               stage):
                step = next((s for s in out.steps if (s.variable, s.stage) == (m.paper, m.stage)), None)
                if step is not None:
                    step.student = None if m.student == step.variable else m.student
                    step.line, step.problem, step.results = m.line, None, []
                    self._check_step(stages, name, paper, probes, evaluated, step, label)

    def beside(self, step: StepCheck, probe: str, hit: int | None = None) -> tuple[Captured, papers.Step]:
        """The last checked shader's values of `step` in probe scene `probe` (run `hit` of a loop) and the
        paper's step there: the arrays its verdict judged, worked from the copy's operands where marks were
        carried forward (``serve``'s GPU beside the paper)."""
        stages, name, paper, probes, evaluated, given = self._last
        captured = self._capture(stages, step, probes[probe], hit)
        worked = given[probe] if given is not None else self._paper(name, paper, probes[probe], stages,
                                                                     captured.source, evaluated)
        return captured, worked.of_stage(step.stage).runs(step.variable)[(hit or 1) - 1]

    def _correspond(self, target: Target, stages: Stages, name: str, probes, evaluated) -> None:
        """A copy's names for the paper's inputs and steps (``correspond``), its traces and paper kept."""
        self._corr = correspond(self.inspector, stages.fragment, name, probes, target.map)
        self._traces = {(id(stages.fragment), id(None), p, "fragment"): t for p, t in self._corr.traces.items()}
        evaluated.update(self._corr.worked)

    def _correspond_pair(self, target: Target, stages: Stages, name: str, probes, evaluated) -> None:
        """A student's pair: both stages' names for the paper's (``pairs``), both stages' traces kept."""
        self._corr = correspond_pair(self.inspector, stages, name, probes, target.map)
        for stage, traces in (("fragment", self._corr.traces), ("vertex", self._corr.vertex_traces)):
            for p, t in traces.items():
                self._traces[(id(stages.fragment), id(stages.vertex), p, stage)] = getattr(t, "trace", t)
        evaluated.update(self._corr.worked)

    def _paper(self, name: str, paper, probe: ProbeScene, stages: Stages, insp, evaluated) -> papers.Steps:
        """The paper in a probe scene (worked once per scene): a pair's from its scene, without GL."""
        if probe.name not in evaluated:
            t = time.perf_counter()
            inputs = paper_inputs(name, probe) if stages.vertex is not None else papers.Inputs.of_inspection(insp)
            evaluated[probe.name] = paper.evaluate(inputs)
            if self.timings is not None:
                self.timings.paper += time.perf_counter() - t
        return evaluated[probe.name]

    def _capture(self, stages: Stages, step: StepCheck, probe: ProbeScene, hit: int | None) -> Captured:
        """A step's values in a probe scene, from the probe scene's one trace of its stage: every pixel
        (a pair's on its mesh) or every vertex — one program and one draw for all the stage's steps; with
        ``precision``, an inspection of the step."""
        spec = probe.spec if self._corr is None else self._corr.spec(probe.spec)
        scene = {"set": spec.set, "vary": spec.vary, "vary_y": spec.vary_y, "textures": spec.textures,
                 "size": spec.size}
        geometry = probe.geometry() if self._corr is None else self._corr.geometry(probe)
        staged = {} if stages.vertex is None else {"vert": stages.vertex, "stage": step.stage, **geometry}
        untraced = stages.vertex is not None and not tracing.has_storage(self.inspector.renderer)
        if self.precision is not None or untraced:
            # a vertex stage is traced through storage buffers only (softpipe has none), and a trace has no
            # fp16 emulation: one inspection a step
            insp = self.inspector.inspect(stages.fragment, step.name, hit=hit, precision=self.precision,
                                          **staged, **scene)
            if self.timings is not None:
                self.timings.inspections += 1
            captured = insp.captured if step.stage == "vertex" else insp.frame.captured
            return Captured(insp.values, captured, insp.gtype, insp.renderer, insp)
        key = (id(stages.fragment), id(stages.vertex), probe.name, step.stage)
        if key not in self._traces:
            self._traces[key] = self.inspector.trace(stages.fragment, **scene, **staged)
        trace = self._traces[key]
        sh = stage_shader(stages, step.stage)
        inside = step.name in expressions_of(trace)
        name = re.sub(r"\.(rgb|xyz|st|xy)$|^vec4\((\w+), 1\.0\)$", r"\2", step.name)  # a vec4's rgb, a vec3 point
        name = re.sub(r"\[\d+\]$", "", sh.legacy.core_path(name) if sh.legacy else name)     # gl_TexCoord[0]
        if not inside and not sh.info.named(name) and not recorded(trace, step.name):   # s.n, lambert()#2
            raise UnknownVariable(step.name, [v.name for v in sh.info.variables])
        values, captured, gtype = trace.frame(step.name, hit)
        if self.timings is not None:
            self.timings.inspections += 1
        return Captured(values, captured, gtype, trace.renderer, trace)

    def _check_step(self, stages: Stages, name: str, paper, probes, evaluated, step: StepCheck, label: str) -> None:
        """One step in every probe scene, once per run; a step that cannot be captured gets a problem."""
        if self._corr is not None and step.line is None and step.problem is None:
            self._tick(f"{label}: {step.variable} (in an expression)", step.runs * len(probes))
            return      # a student's step in an expression: its output is judged
        for probe in probes:
            for k in range(step.runs):
                hit = k + 1 if step.runs > 1 else None
                self._tick(f"{label}: {step.variable} ({probe.name})")
                if step.problem:
                    continue
                try:
                    captured = self._capture(stages, step, probe, hit)
                except (UnknownVariable, NotInScope, NotCapturable) as e:
                    step.problem = _uncaptured(e, step, probe, name, stage_shader(stages, step.stage))
                    continue
                self._renderer = captured.renderer
                worked = self._paper(name, paper, probe, stages, captured.source, evaluated)
                want = worked.of_stage(step.stage).runs(step.variable)
                if len(want) != step.runs:
                    raise UsageError(f"the paper of {name} runs `{step.variable}` {len(want)} times in probe "
                                     f"'{probe.name}', {step.runs} in its default scene.")
                step.type = captured.gtype.name if captured.gtype else step.type
                if captured.gtype is None and self._corr is not None:
                    # not computed anywhere in this probe (an early return at every pixel): nothing to judge
                    # here but where the paper says it runs (``_where_judged``)
                    captured = captured._replace(values=np.full(
                        captured.captured.shape + (want[k].value.components,), np.nan, np.float32))
                if captured.values.shape[-1] != want[k].value.components:
                    step.problem = (f"`{step.name}` is a {step.type}, the paper's `{step.variable}` has "
                                    f"{want[k].value.components} components")
                    continue
                step.ops = tuple(sorted(want[k].ops))
                values = captured.values[None] if step.stage == "vertex" else captured.values
                gpu = captured.captured[None] if step.stage == "vertex" else captured.captured
                reached = None if step.stage == "vertex" else self._where_judged(name, step, want[k].reached, gpu,
                                                                                    captured.source)
                verdict = judge(values, gpu, want[k].value, reached)
                if self._carried is None:
                    step.results.append(ProbeResult(probe.name, hit, verdict, worst_samples(values, want[k].value,
                                                                                            verdict)))
                    continue
                theirs = self._carried.worked[probe.name].of_stage(step.stage).runs(step.variable)[k]
                given = judge(values, gpu, theirs.value, reached)
                step.results.append(ProbeResult(probe.name, hit, given, worst_samples(values, theirs.value, given),
                                                verdict))
        if step.line is None and step.problem is None and self._corr is None:
            step.problem = f"not assigned in {stage_shader(stages, step.stage).name}"


    def _where_judged(self, name: str, step: StepCheck, reached: np.ndarray, gpu: np.ndarray,
                      trace=None) -> np.ndarray:
        """Where a step is judged: where the paper runs it; in a copy, only where the copy computed it too
        (a correct copy skips what cannot matter: an early return, a guarded ternary) and where its value can
        matter (``live.judged_at``: not past an early return, and where a later statement reads it). The copy's
        output is judged wherever the paper's runs, so a wrong early return still fails, at the output."""
        if self._corr is None or step.variable in paper_outputs(name):
            return reached
        keep = judged_at(trace, step.name, step.line) if step.runs == 1 else None
        judged = np.where(gpu, 1 if reached is None else reached, 0).astype(np.int8)
        return judged if keep is None else np.where(keep, judged, 2).astype(np.int8)   # 2: not judged


def _uncaptured(e, step: StepCheck, probe: ProbeScene, name: str, sh: Shader) -> str:
    """Why a step could not be captured; a probe scene's input the copy lacks is said to be the probe's
    (no option the user passed names it), a GLSL 1.x copy's close matches by the names --set takes."""
    shown = sh.name
    if isinstance(e, UnknownVariable) and e.name != step.name:
        matches = e.matches if sh.legacy is None else difflib.get_close_matches(
            e.name, sorted(sh.legacy.reads()) + [v.name for v in sh.info.globals if v.name not in sh.legacy.names],
            n=3, cutoff=0.4)
        alike = f" (did you mean {', '.join(matches)}?)" if matches else ""
        return (f"{name}'s probe scene '{probe.name}' gives `{e.name}`, which {shown} does not declare{alike}; "
                f"only a fragment shader, or a pair where GL has storage buffers, is matched by other names")
    return f"cannot be captured in {shown}: {e.message}"


def _step_check(stages: Stages, s: NamedStep, corr, carried: bool = False) -> StepCheck:
    """A step to check, under the checked shader's name for it (``correspond``: found by value or name); with
    marks `carried` forward, one no variable holds is judged through the steps that read it (``carried.settle``)."""
    sh = stage_shader(stages, s.stage)
    match = corr.step(s.variable, s.stage) if corr is not None else None
    if match is None:
        return StepCheck(s.variable, line_of(sh, s.variable), runs=s.runs, stage=s.stage)
    if match.student is None:
        if corr.inlined(s.variable, s.stage):    # the output is right: the step is in an expression
            return StepCheck(s.variable, None, runs=s.runs, stage=s.stage)
        if carried:         # judged by the steps that read it
            return StepCheck(s.variable, None, runs=s.runs, stage=s.stage, inside=True)
        return StepCheck(s.variable, None, runs=s.runs, stage=s.stage, student=None,
                         problem=f"no variable of {sh.name} agrees with it, and none has its name")
    return StepCheck(s.variable, match.line, runs=s.runs, stage=s.stage,
                     student=None if match.student == s.variable else match.student)


class _Failing(NamedTuple):
    """What a diagnosis reads of a check: the step to explain and the probe scenes."""

    first_failure: StepCheck
    probes: list


def _sum_started(out: ShaderCheck, corr) -> None:
    """A term left out of a sum built up over lines (``c = vec3(0.0); c += d; c += s;``) is no line's: the sum
    is one statement written over its lines, so the slip is at the line the sum starts, as a statement split
    over lines is at its first."""
    d, failed = out.diagnosis, out.first_failure
    if d is None or failed is None or d.kind != "left_out" or d.student != failed.name or failed.line is None:
        return
    m = VARIABLE.fullmatch(failed.name)
    trace = next(iter(corr.of_stage(failed.stage).traces.values()), None)
    start = sum_start(trace, m.group(0).split("@")[0], failed.line) if m is not None and trace is not None else None
    if start is not None:
        failed.line = d.line = start


def _given_view(corr, carried: Carried):
    """The correspondence with the paper worked from the student's operands: what a diagnosis sets beside."""
    view = copy.copy(corr)
    view.worked = carried.worked
    return view


def as_target(t) -> Target:
    """A Target from a Target or a (shader, against) pair."""
    return t if isinstance(t, Target) else Target(*t)


def _shown(sh: Shader) -> str:
    """A checked source as reports name it: a bundled stage by its file name, a copy by its path."""
    if sh.bundled:
        return resources.bundled_shaders().get(sh.name, sh.name)
    folder = resources.bundled_folder()
    return Path(sh.name).name if Path(sh.name).parent == folder else sh.name
