"""A paper's named steps in the order a checked copy assigns them: each step's variable, how often it runs
per fragment (or vertex), its stage, and the line of the copy that computes it."""

from __future__ import annotations

import functools

from .. import resources
from ..compare import paper as papers
from ..pipeline.shader import Shader, load
from ..scene.spec import resolve
from .targets import Stages, bundled_stages, paper_inputs, probe_scenes
from .verdicts import NamedStep

__all__ = ["named_steps", "bundled_with_papers", "line_of", "stage_shader"]


def line_of(sh: Shader, variable: str) -> int | None:
    """The line of a variable's last assignment in `sh` (its declaration if it has none)."""
    found = [v for v in sh.info.named(variable) if v.storage in ("local", "out")]
    if not found:
        return None
    var = next((v for v in found if v.function == "main"), found[0])
    lines = [s.line for s in var.assignments if s.kind != "entry"]
    return max(lines) if lines else var.line


def stage_shader(stages: Stages, stage: str) -> Shader:
    """The checked source of a stage ("vertex" or "fragment")."""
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
        sh = stage_shader(stages, stage)
        order = list(steps)
        names = sorted(order, key=lambda n: (line_of(sh, n) or 10 ** 9, order.index(n)))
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


def helper_at(sh: Shader, line: int | None) -> str | None:
    """The function other than main whose body holds `line` of `sh` (a step whose value a helper writes)."""
    if line is None:
        return None
    data = sh.info.source.encode()
    for f in sh.info.functions:
        last = data[:f.body[1]].count(b"\n") + 1
        if f.name != "main" and f.line <= line <= last:
            return f.name
    return None
