"""`shaderdbg check`: every named step of a shader beside its paper, over probe scenes, with verdicts.

For every named step of the paper, in the order of the checked sources (a pair's vertex
stage first, per vertex; then the fragment stage, per pixel), the step is captured on the
GPU in every probe scene (``checkscene``; once per run for a step in a loop) and judged
against the paper's value and budget (``compare.judge``).
"""

from __future__ import annotations

import contextlib
import difflib
import functools
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, NamedTuple

import numpy as np

from .. import render, resources
from ..compare import paper as papers
from ..compare.verdict import Verdict, judge
from ..errors import NotCapturable, NotInScope, UnknownVariable, UsageError
from ..pipeline.inspector import Inspector
from ..pipeline.shader import Shader, load
from ..render import tracing
from ..scene.spec import resolve
from .attribute import attribute
from .correspond import correspond
from .diagnose import diagnose, worst_samples
from .inline import expressions_of
from .interpolation import shading_rate
from .order import student_order
from .pairs import correspond_pair, student_pair
from .targets import ProbeScene, Stages, Target, bundled_stages, paper_inputs, paper_name, probe_scenes, stages_of
from .values import recorded

__all__ = ["Checker", "ShaderCheck", "StepCheck", "ProbeResult", "Timings", "Target", "ProbeScene", "NamedStep",
           "named_steps", "probe_scenes", "paper_name", "bundled_with_papers"]

#: progress callback: (done, total, what is being checked)
Progress = Callable[[int, int, str], None]


class NamedStep(NamedTuple):
    """A paper step: its variable, how often it runs per fragment (or vertex), its stage."""

    variable: str
    runs: int
    stage: str = "fragment"


@dataclass
class ProbeResult:
    """One step in one probe scene (at one run of a loop)."""

    probe: str
    hit: int | None
    verdict: Verdict
    samples: list = field(default_factory=list)     # [(x, y, GPU value, paper value)] at the worst pixels


@dataclass
class StepCheck:
    """One named step checked over every probe scene.

    Attributes:
        variable: the GLSL name.
        line: the line of its last assignment in the checked source of its stage (None: not there).
        type: the type the GL compiler gave it.
        ops: the operations the paper's step applies.
        runs: how many times it runs per fragment (more than 1 in a loop).
        results: per probe scene and run.
        problem: why it could not be checked (missing from the source…), else None.
    """

    variable: str
    line: int | None
    type: str | None = None
    ops: tuple[str, ...] = ()
    runs: int = 1
    results: list[ProbeResult] = field(default_factory=list)
    problem: str | None = None
    stage: str = "fragment"    # "vertex": judged per vertex (a verdict's pixels are (vertex, 0))
    student: str | None = None  # the checked shader's name for it, where that is another (``correspond``)

    @property
    def name(self) -> str:
        """The variable captured in the checked shader."""
        return self.student or self.variable

    @property
    def passed(self) -> bool:
        return self.problem is None and all(r.verdict.passed for r in self.results)

    @property
    def first_failure(self) -> ProbeResult | None:
        return next((r for r in self.results if not r.verdict.passed), None)

    @property
    def worst(self) -> ProbeResult | None:
        """The result that used the most of its budget (a failing one first)."""
        if not self.results:
            return None
        return max(self.results, key=lambda r: (not r.verdict.passed, r.verdict.used))


@dataclass
class ShaderCheck:
    """A shader checked against a bundled shader's paper.

    Attributes:
        shader: what was checked (a bundled name, or the copies' paths).
        against: whose paper.
        probes: the probe scenes, by name, with their notes.
        steps: every named step, in the checked sources' order (a vertex stage's first).
        renderer: the GL renderer.
        sources: stage -> the checked source's name ("fragment", and a pair's "vertex").
    """

    shader: str
    against: str
    probes: list[ProbeScene]
    steps: list[StepCheck]
    renderer: str
    sources: dict = field(default_factory=dict)
    correspondence: object = None   # a copy's names for the paper's (``correspond.Correspondence``)
    diagnosis: object = None        # what the first failure looks like (``diagnose.Diagnosis``)

    @property
    def passed(self) -> bool:
        return all(s.passed for s in self.steps)

    @property
    def first_failure(self) -> StepCheck | None:
        """The first step in source order that diverges from the paper."""
        return next((s for s in self.steps if not s.passed), None)


@dataclass
class Timings:
    """Where a check's time went, in seconds (``--timings``).

    On llvmpipe a program is compiled to machine code at its first draw, so that
    draw counts as compiling (``jit``), not drawing.
    """

    total: float = 0.0
    link: float = 0.0
    jit: float = 0.0
    draw: float = 0.0
    readback: float = 0.0
    paper: float = 0.0
    programs: int = 0
    inspections: int = 0

    @property
    def compile(self) -> float:
        return self.link + self.jit

    @property
    def other(self) -> float:
        """Python's share: parsing, scenes, instrumenting, decoding, verdicts."""
        return max(0.0, self.total - self.compile - self.draw - self.readback - self.paper)


def _line_of(sh: Shader, variable: str) -> int | None:
    """The line of a variable's last assignment in `sh` (its declaration if it has none)."""
    found = [v for v in sh.info.named(variable) if v.storage in ("local", "out")]
    if not found:
        return None
    var = next((v for v in found if v.function == "main"), found[0])
    lines = [s.line for s in var.assignments if s.kind != "entry"]
    return max(lines) if lines else var.line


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
        self._traces, self._corr = {}, None
        if target.shader != name and stages.vertex is None:
            self._correspond(target, stages, name, probes, evaluated)
        elif student_pair(target, stages, self.inspector.renderer):
            self._correspond_pair(target, stages, name, probes, evaluated)
        if self._corr is not None:
            steps = sorted(steps, key=student_order(self._corr))
        results = [_step_check(stages, s, self._corr) for s in steps]
        self._renderer, stopped, kept = "", False, []
        for step in results:
            if stopped:
                self._tick(f"{label}: stopped at the first failure", step.runs * len(probes))
                continue
            self._check_step(stages, name, paper, probes, evaluated, step, label)
            kept.append(step)
            stopped = self.fail_fast and not step.passed
        sources = {"fragment": _shown(stages.fragment)}
        if stages.vertex is not None:
            sources["vertex"] = _shown(stages.vertex)
        out = ShaderCheck(label, name, probes, kept, self._renderer, sources, self._corr)
        if self._corr is not None and not out.passed:
            out.diagnosis = shading_rate(out, self._corr) or diagnose(out, self._corr)
            self._attribute(out, stages, name, paper, probes, evaluated, label)
        if self._corr is not None:
            self._corr.forget()     # checked: a report (or a worker's reply) is light
        self._last = (stages, name, paper, {p.name: p for p in probes}, evaluated)
        return out

    def _attribute(self, out: ShaderCheck, stages: Stages, name: str, paper, probes, evaluated, label: str) -> None:
        """The steps no variable agrees with, given the student's variable that computes them (``attribute``)
        and judged as it, where they stand (a step without a variable was placed after the paper's before it)."""
        own = bundled_stages(name)
        for stage in dict.fromkeys(s.stage for s in out.steps):
            for m in attribute(self._corr, _stage_shader(stages, stage), _stage_shader(own, stage), out.diagnosis,
                               stage):
                step = next((s for s in out.steps if (s.variable, s.stage) == (m.paper, m.stage)), None)
                if step is not None:
                    step.student = None if m.student == step.variable else m.student
                    step.line, step.problem, step.results = m.line, None, []
                    self._check_step(stages, name, paper, probes, evaluated, step, label)

    def beside(self, step: StepCheck, probe: str, hit: int | None = None) -> tuple[Captured, papers.Step]:
        """The last checked shader's values of `step` in probe scene `probe` (run `hit` of a loop) and the
        paper's step there: the arrays its verdict judged (``serve``'s GPU beside the paper)."""
        stages, name, paper, probes, evaluated = self._last
        captured = self._capture(stages, step, probes[probe], hit)
        worked = self._paper(name, paper, probes[probe], stages, captured.source, evaluated)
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
        sh = _stage_shader(stages, step.stage)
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
                    step.problem = _uncaptured(e, step, probe, name, _stage_shader(stages, step.stage))
                    continue
                self._renderer = captured.renderer
                worked = self._paper(name, paper, probe, stages, captured.source, evaluated)
                want = worked.of_stage(step.stage).runs(step.variable)
                if len(want) != step.runs:
                    raise UsageError(f"the paper of {name} runs `{step.variable}` {len(want)} times in probe "
                                     f"'{probe.name}', {step.runs} in its default scene.")
                step.type = captured.gtype.name if captured.gtype else step.type
                if captured.values.shape[-1] != want[k].value.components:
                    step.problem = (f"`{step.name}` is a {step.type}, the paper's `{step.variable}` has "
                                    f"{want[k].value.components} components")
                    continue
                step.ops = tuple(sorted(want[k].ops))
                values = captured.values[None] if step.stage == "vertex" else captured.values
                gpu = captured.captured[None] if step.stage == "vertex" else captured.captured
                verdict = judge(values, gpu, want[k].value, None if step.stage == "vertex" else want[k].reached)
                step.results.append(ProbeResult(probe.name, hit, verdict, worst_samples(values, want[k].value,
                                                                                        verdict)))
        if step.line is None and step.problem is None and self._corr is None:
            step.problem = f"not assigned in {_stage_shader(stages, step.stage).name}"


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


def _step_check(stages: Stages, s: NamedStep, corr) -> StepCheck:
    """A step to check, under the checked shader's name for it (``correspond``: found by value or name)."""
    sh = _stage_shader(stages, s.stage)
    match = corr.step(s.variable, s.stage) if corr is not None else None
    if match is None:
        return StepCheck(s.variable, _line_of(sh, s.variable), runs=s.runs, stage=s.stage)
    if match.student is None:
        if corr.inlined(s.variable, s.stage):    # the output is right: the step is in an expression
            return StepCheck(s.variable, None, runs=s.runs, stage=s.stage)
        return StepCheck(s.variable, None, runs=s.runs, stage=s.stage, student=None,
                         problem=f"no variable of {sh.name} agrees with it, and none has its name")
    return StepCheck(s.variable, match.line, runs=s.runs, stage=s.stage,
                     student=None if match.student == s.variable else match.student)


class Captured(NamedTuple):
    """One step's values in one probe scene, and what the paper's inputs are read from."""

    values: np.ndarray
    captured: np.ndarray
    gtype: object
    renderer: str
    source: object          # an Inspection or a Trace: its scene and uniforms feed the paper


def as_target(t) -> Target:
    """A Target from a Target or a (shader, against) pair."""
    return t if isinstance(t, Target) else Target(*t)


def _shown(sh: Shader) -> str:
    """A checked source as reports name it: a bundled stage by its file name, a copy by its path."""
    if sh.bundled:
        return resources.bundled_shaders().get(sh.name, sh.name)
    folder = resources.bundled_folder()
    return Path(sh.name).name if Path(sh.name).parent == folder else sh.name


def _stage_shader(stages: Stages, stage: str) -> Shader:
    return stages.vertex if stage == "vertex" else stages.fragment


def named_steps(name: str, shader: "Stages | Shader | str | None" = None) -> list[NamedStep]:
    """A bundled shader's paper steps in the checked sources' order (default: its own), with their runs.

    Worked out on the default scene without GL (the paper needs only the inputs). A pair's
    vertex steps come first, in its vertex shader's order, then its fragment steps.

    Args:
        name: the bundled shader whose paper applies.
        shader: the checked stages (``Stages``), a fragment shader (path or loaded), or None: its own.

    Returns:
        [NamedStep(variable, runs, stage)]; within a stage, a step that the source lacks comes last.
    """
    own = bundled_stages(name)
    if isinstance(shader, Stages):
        stages = shader
    else:
        stages = own if shader is None else Stages(load(shader, "fragment"), own.vertex)
    first = _default_paper(name)
    out = []
    for stage in (("vertex", "fragment") if own.vertex is not None else ("fragment",)):
        steps = first.of_stage(stage).steps
        sh = _stage_shader(stages, stage)
        order = list(steps)
        names = sorted(order, key=lambda n: (_line_of(sh, n) or 10 ** 9, order.index(n)))
        out += [NamedStep(n, len(steps[n]), stage) for n in names]
    return out


@functools.cache
def _default_paper(name: str) -> papers.Steps:
    """A bundled shader's paper on its default scene, worked once (without GL)."""
    own = bundled_stages(name)
    if own.vertex is not None:
        return papers.paper_of(name).evaluate(paper_inputs(name, probe_scenes(name)[0]))
    return papers.paper_of(name).evaluate(papers.Inputs.of_scene(resolve(own.fragment.info,
                                                                         own.fragment.default_scene)))


def bundled_with_papers() -> list[str]:
    """The bundled shaders that have a paper, by name."""
    return sorted(n for n in resources.bundled_shaders() if n in papers.PAPERS)
