"""`shaderdbg check`: every named step of a shader beside its paper, over probe scenes, with verdicts.

A bundled shader ``NAME`` has a default scene (``NAME.toml``) and probe scenes
(``NAME.probes.toml``: each a table that replaces some of the default scene's
entries — grazing light, light behind the surface, a spot's edge…). For every
named step of the paper, in the order of the checked source, the step is
captured on the GPU in every probe scene (once per run for a step in a loop)
and judged against the paper's value and budget (``compare.judge``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from . import paper as papers
from . import render, resources
from .compare import Verdict, judge
from .errors import BadValue, NotCapturable, NotInScope, UnknownVariable, UsageError
from .scene import SceneSpec, parse_size, resolve
from .session import Inspector, Shader, load

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

_PROBE_KEYS = {"note", "size", "set", "vary", "vary_y", "textures"}

#: progress callback: (done, total, what is being checked)
Progress = Callable[[int, int, str], None]


@dataclass
class ProbeScene:
    """One scene a shader is checked in: the default scene with some entries replaced."""

    name: str
    note: str
    spec: SceneSpec


def probe_scenes(name: str) -> list[ProbeScene]:
    """The default scene and the probe scenes of a bundled shader (``NAME.probes.toml``).

    A top-level ``size`` in the probes file sets the size of every probe (the default
    scene's too) unless a probe gives its own.

    Args:
        name: a bundled shader's name.

    Returns:
        The scenes, the default one first ("default"), then the file's in its order.

    Raises:
        BadValue: a malformed probes file.
    """
    base = load(name).default_scene
    origin = f"{name}.probes.toml"
    text = resources.bundled_text(origin) or ""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise BadValue(f"{origin}: not valid TOML: {e}") from None
    size = parse_size(data.pop("size")) if "size" in data else base.size
    scenes = [ProbeScene("default", f"{name}.toml", dataclasses.replace(base, size=size))]
    folder = resources.bundled_folder()
    for probe, table in data.items():
        if not isinstance(table, dict) or set(table) - _PROBE_KEYS:
            raise BadValue(f"{origin}: [{probe}] must be a table of {', '.join(sorted(_PROBE_KEYS))}.")
        textures = {k: str(folder / v) for k, v in table.get("textures", {}).items()}
        spec = SceneSpec(dict(table.get("set", {})), dict(table.get("vary", {})),
                         dict(table.get("vary_y", {})), textures,
                         parse_size(table["size"]) if "size" in table else size)
        scenes.append(ProbeScene(probe, table.get("note", ""), spec.merged_over(base)))
    return scenes


@dataclass
class ProbeResult:
    """One step in one probe scene (at one run of a loop)."""

    probe: str
    hit: int | None
    verdict: Verdict


@dataclass
class StepCheck:
    """One named step checked over every probe scene.

    Attributes:
        variable: the GLSL name.
        line: the line of its last assignment in the checked source (None: not there).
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
        shader: what was checked (a bundled name or a path).
        against: whose paper.
        probes: the probe scenes, by name, with their notes.
        steps: every named step, in the checked source's order.
        renderer: the GL renderer.
    """

    shader: str
    against: str
    probes: list[ProbeScene]
    steps: list[StepCheck]
    renderer: str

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
    """Measure link, first-draw compile, draw and readback by wrapping the renderer's calls."""
    if timings is None:
        yield
        return
    r = inspector.renderer
    program, draw, read = r.program, r.draw, render.Renderer.read
    fresh: set[int] = set()       # programs just linked, not drawn yet

    def timed_program(*a, **kw):
        t, before = time.perf_counter(), r.compiles
        try:
            prog = program(*a, **kw)
        finally:
            timings.link += time.perf_counter() - t
        if r.compiles != before:
            fresh.add(id(prog))
            timings.programs += 1
        return prog

    def timed_draw(prog, *a, **kw):
        t = time.perf_counter()
        draw(prog, *a, **kw)
        r.ctx.finish()            # charge the rasterizing to the draw, not the readback
        spent = time.perf_counter() - t
        if id(prog) in fresh:
            fresh.discard(id(prog))
            timings.jit += spent
        else:
            timings.draw += spent

    def timed_read(*a, **kw):
        t = time.perf_counter()
        try:
            return read(*a, **kw)
        finally:
            timings.readback += time.perf_counter() - t
    r.program, r.draw = timed_program, timed_draw
    render.Renderer.read = staticmethod(timed_read)
    try:
        yield
    finally:
        del r.program, r.draw
        render.Renderer.read = staticmethod(read)


class Checker:
    """Checks shaders against bundled shaders' papers on one Inspector.

    Args:
        inspector: where to render (default: a new one).
        progress: called as (done, total, what) while checking.
        timings: filled in when given.
        fail_fast: stop checking a shader at its first step that diverges.
    """

    def __init__(self, inspector: Inspector | None = None, progress: Progress | None = None,
                 timings: Timings | None = None, fail_fast: bool = False):
        self.inspector = inspector or Inspector()
        self.progress = progress
        self.timings = timings
        self.fail_fast = fail_fast
        self._done = self._total = 0
        self._renderer = ""

    def run(self, targets: list[tuple[str, str | None]]) -> list[ShaderCheck]:
        """Check each (shader, against) pair; `against` None checks a bundled shader against its own paper.

        Raises:
            UsageError: a shader without a paper, a path without `against`.
            CompileError: a checked shader that does not compile (at the user's line).
        """
        t0 = time.perf_counter()
        plans = [self._plan(source, against) for source, against in targets]
        self._done, self._total = 0, sum(p[-1] for p in plans)
        with _timed(self.inspector, self.timings):
            out = [self._check(*plan[:-1]) for plan in plans]
        if self.timings is not None:
            self.timings.total += time.perf_counter() - t0
        return out

    def _plan(self, source: str, against: str | None):
        name = paper_name(source, against)
        paper = papers.paper_of(name)
        sh = load(source)
        probes = probe_scenes(name)
        runs = dict(named_steps(name, sh))
        return sh, name, paper, probes, list(runs), runs, sum(runs.values()) * len(probes)

    def _tick(self, what: str, n: int = 1) -> None:
        self._done += n
        if self.progress is not None:
            self.progress(self._done, self._total, what)

    def _check(self, sh: Shader, name: str, paper, probes, names, runs) -> ShaderCheck:
        results = {n: StepCheck(n, _line_of(sh, n), runs=runs[n]) for n in names}
        evaluated: dict[str, papers.Steps] = {}     # the paper, once per probe scene
        self._renderer, stopped = "", False
        for n in names:
            if stopped:
                self._tick(f"{sh.name}: stopped at the first failure", runs[n] * len(probes))
                del results[n]
                continue
            self._check_step(sh, name, paper, probes, evaluated, results[n])
            stopped = self.fail_fast and not results[n].passed
        return ShaderCheck(sh.name, name, probes, list(results.values()), self._renderer)

    def _check_step(self, sh: Shader, name: str, paper, probes, evaluated, step: StepCheck) -> None:
        """One step in every probe scene, once per run; a step that cannot be captured gets a problem."""
        for probe in probes:
            for k in range(step.runs):
                hit = k + 1 if step.runs > 1 else None
                self._tick(f"{sh.name}: {step.variable} ({probe.name})")
                if step.problem:
                    continue
                spec = probe.spec
                try:
                    insp = self.inspector.inspect(sh, step.variable, hit=hit, set=spec.set, vary=spec.vary,
                                                  vary_y=spec.vary_y, textures=spec.textures, size=spec.size)
                except (UnknownVariable, NotInScope, NotCapturable) as e:
                    step.problem = f"cannot be captured in {sh.name}: {e.message}"
                    continue
                self._renderer = insp.renderer
                if probe.name not in evaluated:
                    t = time.perf_counter()
                    evaluated[probe.name] = paper.evaluate(papers.Inputs.of_inspection(insp))
                    if self.timings is not None:
                        self.timings.paper += time.perf_counter() - t
                want = evaluated[probe.name].runs(step.variable)
                if len(want) != step.runs:
                    raise UsageError(f"the paper of {name} runs `{step.variable}` {len(want)} times in probe "
                                     f"'{probe.name}', {step.runs} in its default scene.")
                step.type = insp.gtype.name if insp.gtype else step.type
                step.ops = tuple(sorted(want[k].ops))
                verdict = judge(insp.values, insp.frame.captured, want[k].value, want[k].reached)
                step.results.append(ProbeResult(probe.name, hit, verdict))
                if self.timings is not None:
                    self.timings.inspections += 1
        if step.line is None and step.problem is None:
            step.problem = f"not assigned in {sh.name}"


def paper_name(source: str, against: str | None) -> str:
    """Whose paper a check of `source` uses: `against`, or the bundled shader `source` itself.

    Raises:
        UsageError: a file without `against`, or a name without a paper.
    """
    if against is None and Path(source).is_file():
        raise UsageError(f"'{source}' is not a bundled shader; check an edited copy with "
                         f"--against NAME (the bundled shader whose paper it should match).")
    name = against or source
    papers.paper_of(name)
    return name


def named_steps(name: str, shader: Shader | str | None = None) -> list[tuple[str, int]]:
    """A bundled shader's paper steps in `shader`'s source order (default: its own), with their runs.

    Worked out on the default scene without GL (the paper needs only the inputs).

    Returns:
        [(variable, runs per fragment)]; a step that `shader` lacks comes last.
    """
    sh = load(shader or name)
    first = papers.paper_of(name).evaluate(papers.Inputs.of_scene(resolve(sh.info, load(name).default_scene)))
    order = list(first.steps)
    names = sorted(order, key=lambda n: (_line_of(sh, n) or 10 ** 9, order.index(n)))
    return [(n, len(first.steps[n])) for n in names]


def bundled_with_papers() -> list[str]:
    """The bundled shaders that have a paper, by name."""
    return sorted(n for n in resources.bundled_shaders() if n in papers.PAPERS)
