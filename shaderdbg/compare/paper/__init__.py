"""The paper: numpy references for every named step of every bundled shader, looked up by shader and variable.

    from shaderdbg.paper import Inputs, reference
    ref = reference("blinn_phong", "n_dot_l")     # ref.ops: the operations of its line
    ref(Inputs.of_inspection(insp))              # the expected (H, W, C) float32 array
    ref.approx(Inputs.of_inspection(insp))       # an Approx: value, err (the budget), mag, ops

Families: ``lighting``, ``texture``, ``bump`` (fragment shaders); ``shading`` and
``bump_vertex`` (pairs with a vertex stage, ``pair``, interpolated by ``raster``);
``tangent`` and ``normalmap`` (the lab's tangent-space and normal-map arithmetic).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ...errors import UsageError
from ..approx import Approx
from . import bump, bump_vertex, lighting, shading, texture  # noqa: F401  (each registers its papers)
from .registry import EITHER, PAPERS, RAN, SKIPPED, Inputs, Paper, Step, Steps


def paper_of(shader: str) -> Paper:
    """The paper of a bundled shader.

    Raises:
        UsageError: no bundled shader of that name has a paper.
    """
    if shader not in PAPERS:
        from ...errors import close_matches
        near = close_matches(shader, list(PAPERS))
        hint = f" Did you mean {', '.join(near)}?" if near else ""
        raise UsageError(f"no paper for '{shader}' (papers: {', '.join(sorted(PAPERS))}).{hint}")
    return PAPERS[shader]


def evaluate(shader: str, inputs: Inputs) -> Steps:
    """Every named step of a bundled shader on paper, for these inputs."""
    return paper_of(shader).evaluate(inputs)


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
    from ...check.targets import bundled_pair, paper_inputs, probe_scenes
    from ...pipeline.shader import load
    from ...scene.spec import resolve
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


__all__ = ["PAPERS", "Paper", "Inputs", "Step", "Steps", "RAN", "SKIPPED", "EITHER", "Reference", "paper_of",
           "evaluate", "reference", "references"]
