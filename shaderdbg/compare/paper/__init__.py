"""The paper: numpy references for every named step of every bundled shader, looked up by shader and variable.

    from shaderdbg.compare.paper import Inputs, evaluate
    steps = evaluate("blinn_phong", Inputs.of_inspection(insp))   # every named step, worked on paper
    steps.runs("n_dot_l")[-1].value                                  # an Approx: value, err (the budget), mag, ops

One step by name, with the operations of its line: ``shaderdbg.check.references.reference``.
Each step worked from someone else's operands (a student's own values of the steps before it):
``evaluate(shader, inputs, given=lambda stage, name, run, value: theirs.get(name))``.

Families: ``lighting``, ``texture``, ``bump`` (fragment shaders); ``shading`` and
``bump_vertex`` (pairs with a vertex stage, ``pair``, interpolated by ``raster``);
``tangent`` and ``normalmap`` (the lab's tangent-space and normal-map arithmetic).
"""

from __future__ import annotations

from ...errors import UsageError, close_matches
from . import bump, bump_vertex, lighting, shading, texture  # noqa: F401  (each registers its papers)
from .registry import EITHER, PAPERS, RAN, SKIPPED, Given, Inputs, Paper, Step, Steps


def paper_of(shader: str) -> Paper:
    """The paper of a bundled shader.

    Raises:
        UsageError: no bundled shader of that name has a paper.
    """
    if shader not in PAPERS:
        near = close_matches(shader, list(PAPERS))
        hint = f" Did you mean {', '.join(near)}?" if near else ""
        raise UsageError(f"no paper for '{shader}' (papers: {', '.join(sorted(PAPERS))}).{hint}")
    return PAPERS[shader]


def evaluate(shader: str, inputs: Inputs, given: Given | None = None) -> Steps:
    """Every named step of a bundled shader on paper, for these inputs (each worked from `given`'s values of the
    steps before it where it gives one: ``Steps``)."""
    return paper_of(shader).evaluate(inputs, given)


__all__ = ["PAPERS", "Paper", "Given", "Inputs", "Step", "Steps", "RAN", "SKIPPED", "EITHER", "paper_of", "evaluate"]
