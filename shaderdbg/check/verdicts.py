"""What a check found: a step's verdict in each probe scene, each named step over all of them, the
shader's steps in the order it runs them, and where the time went."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ..compare.verdict import Verdict
from .targets import ProbeScene

__all__ = ["NamedStep", "ProbeResult", "StepCheck", "ShaderCheck", "Timings", "Captured"]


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
    verdict: Verdict                                 # the verdict that marks
    samples: list = field(default_factory=list)     # [(x, y, GPU value, paper value)] at the worst pixels
    value: Verdict | None = None    # against the paper's own chain, where `verdict` judged the step given its operands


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
        inside: no variable holds it (marks carried forward): it is judged through the steps that read it.
        given: where it is right given its operands but its value is not the paper's: the copy's names for the
            earlier steps whose values are off ("right, given your `L`").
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
    inside: bool = False
    given: tuple[str, ...] = ()
    within: str | None = None   # the helper its line is in (a value a helper computes), not main

    @property
    def name(self) -> str:
        """The variable captured in the checked shader."""
        return self.student or self.variable

    @property
    def passed(self) -> bool:
        """Right by the marking: given its operands (carried forward), or its value (strict)."""
        return self.problem is None and all(r.verdict.passed for r in self.results)

    @property
    def right(self) -> bool:
        """Its value is the paper's own (whatever the marking)."""
        return self.problem is None and all((r.value or r.verdict).passed for r in self.results)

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
    marking: str = "carried"        # "carried": a copy's steps judged given its own operands; "strict" (``Target``)

    @property
    def passed(self) -> bool:
        return all(s.passed for s in self.steps)

    @property
    def first_failure(self) -> StepCheck | None:
        """The first step in the order the shader runs them that diverges from the paper (marks carried forward:
        the first wrong given its own operands, the mistake's line; a step no variable holds only where no
        variable's step fails)."""
        failing = [s for s in self.steps if not s.passed]
        return next((s for s in failing if not s.inside), failing[0] if failing else None)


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


class Captured(NamedTuple):
    """One step's values in one probe scene, and what the paper's inputs are read from."""

    values: np.ndarray
    captured: np.ndarray
    gtype: object
    renderer: str
    source: object          # an Inspection or a Trace: its scene and uniforms feed the paper
