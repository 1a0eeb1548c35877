"""One named step of a bundled shader's paper, by (shader, variable): its operations, its runs, its expected array.

    from shaderdbg.check.references import reference
    ref = reference("blinn_phong", "n_dot_l")     # ref.ops: the operations of its line
    ref(Inputs.of_inspection(insp))              # the expected (H, W, C) float32 array
    ref.approx(Inputs.of_inspection(insp))       # an Approx: value, err (the budget), mag, ops
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..compare.approx import Approx
from ..compare.paper import PAPERS, Inputs, evaluate, paper_of
from ..errors import UsageError
from ..pipeline.shader import load
from ..scene.spec import resolve
from .targets import bundled_pair, paper_inputs, probe_scenes


@dataclass(frozen=True)
class Reference:
    """One named step of a bundled shader on paper: (shader, variable) → the expected array.

    Attributes:
        shader, variable: which step.
        ops: the operations its line applies (the budget adds theirs to its operands').
        runs: how many times it runs per fragment (more than 1 in a loop).
        stage: "fragment", or "vertex" for a pair's vertex step (its array is per vertex).
    """

    shader: str
    variable: str
    ops: tuple[str, ...]
    runs: int
    stage: str = "fragment"

    def approx(self, inputs, hit: int | None = None) -> Approx:
        """The paper value and its budget for these inputs, at run `hit` (default: the last)."""
        runs = evaluate(self.shader, inputs).of_stage(self.stage).runs(self.variable)
        return runs[(hit or len(runs)) - 1].value

    def __call__(self, inputs, hit: int | None = None) -> np.ndarray:
        """The expected array, the paper's float64 value rounded to float32: (H, W, C) per pixel, (N, C) per vertex."""
        value = self.approx(inputs, hit)
        if self.stage == "vertex":
            return value.expected(value.value.shape)[0]
        w, h = getattr(inputs, "fragment", inputs).size
        return value.expected((h, w, value.components))


@functools.cache
def references() -> dict[tuple[str, str, str], Reference]:
    """Every (shader, variable, stage) of the bundled shaders' papers, with the operations each uses.

    Worked out once, without GL, on each shader's default scene.
    """
    out = {}
    for name in sorted(PAPERS):
        if bundled_pair(name):
            steps = evaluate(name, paper_inputs(name, probe_scenes(name)[0]))
        else:
            sh = load(name)
            steps = evaluate(name, Inputs.of_scene(resolve(sh.info, sh.default_scene)))
        for stage in ("vertex", "fragment") if steps.vertex is not None else ("fragment",):
            for variable, runs in steps.of_stage(stage).steps.items():
                out[(name, variable, stage)] = Reference(name, variable, tuple(sorted(runs[-1].ops)), len(runs),
                                                         stage)
    return out


def reference(shader: str, variable: str, stage: str | None = None) -> Reference:
    """The paper of one named step.

    Args:
        shader, variable: which step.
        stage: "vertex" or "fragment", where a pair's stages both name `variable`.

    Raises:
        UsageError: no such shader or step, or a name both stages have without `stage`.
    """
    paper_of(shader)
    found = [r for (s, v, st), r in references().items() if s == shader and v == variable
             and stage in (None, st)]
    if not found:
        steps = [v for s, v, _ in references() if s == shader]
        raise UsageError(f"`{variable}` is not a named step of {shader}'s paper (steps: {', '.join(steps)}).")
    if len(found) > 1:
        raise UsageError(f"`{variable}` is a step of both stages of {shader}: give stage='vertex' or 'fragment'.")
    return found[0]
