"""Where a pair computes its lighting: per vertex and interpolated (Gouraud), or per fragment (Phong shading).

A student's pair may compute the right model at the wrong rate. The paper of a pair is worked
again at the other rate, from the same inputs:

- per vertex: the fragment paper worked at the vertices (its varyings the vertex paper's values
  there, its uniforms as held), each step interpolated across the triangles as the paper's
  rasterizer does (``raster.Raster.interpolate``) — what a Gouraud pair computes;
- per fragment: the vertex paper worked at every pixel from the attributes interpolated there,
  its outputs fed to the fragment paper — what a Phong-shading pair computes.

A student's fragment variable that agrees with a step at the other rate (loosely, in every probe
scene) and not at the paper's own is the diagnosis.
"""

from __future__ import annotations

import numpy as np

from ..compare import paper as papers
from ..compare.paper.pair import PairPaper
from ..compare.paper.registry import Inputs, Step, Steps
from ..errors import UsageError
from .correspond import candidates
from .diagnose import Diagnosis, _Sample


def _steps(inputs: Inputs, work) -> Steps:
    s = Steps(inputs)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        work(s)
    return s


def _held(arrays: dict, n: int) -> dict:
    """Per-pixel uniforms (held: the same at every pixel) as (1, n, C) per-vertex arrays."""
    out = {}
    for path, a in arrays.items():
        a = a if a.ndim == 3 else a[..., None]
        out[path] = np.broadcast_to(a[0, 0], (1, n, a.shape[-1]))
    return out


def per_vertex(paper: PairPaper, worked: Steps) -> dict[str, Step]:
    """The fragment paper worked at the vertices and interpolated: step -> its per-pixel Step."""
    vs, raster, fin = worked.vertex, worked.raster, worked.inputs
    n = vs.inputs.size[0]
    received = {name: vs.runs(name)[-1].value for name, _ in paper.modes}
    at = _steps(Inputs(_held(fin.arrays, n), fin.textures, (n, 1), received), paper.work)
    return {name: Step(name, raster.interpolate(runs[-1].value, "smooth"), frozenset(), worked.runs(name)[-1].reached)
            for name, runs in at.steps.items() if name in worked.steps}


def per_fragment(paper: PairPaper, worked: Steps) -> dict[str, Step]:
    """The vertex paper worked at every pixel from interpolated attributes, then the fragment paper."""
    vs, raster, fin = worked.vertex, worked.raster, worked.inputs
    w, h = fin.size
    attributes = {name: raster.interpolate(vs.inputs[name], "smooth") for name, a in vs.inputs.arrays.items()
                  if a.shape[1] > 1 and not np.all(a == a[:, :1])}
    held = {k: np.broadcast_to(a[0, 0], (h, w, a.shape[-1])) for k, a in vs.inputs.arrays.items()
            if k not in attributes}
    at = Steps(Inputs(held, {}, (w, h), attributes))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        paper.vertex(at)
    received = {name: at.runs(name)[-1].value for name, _ in paper.modes}
    fs = _steps(Inputs(fin.arrays, fin.textures, fin.size, {**fin.approx, **received}), paper.work)
    return {name: Step(name, runs[-1].value, frozenset(), worked.runs(name)[-1].reached)
            for name, runs in fs.steps.items() if name in worked.steps}


class _Worked:
    """Steps at the other rate, as a worked paper is read (``runs``)."""

    def __init__(self, steps: dict[str, Step]):
        self.steps = steps

    def runs(self, name: str) -> list[Step]:
        return [self.steps[name]] if name in self.steps else []


RATES = {
    "per_vertex": (per_vertex, "the lighting is computed per vertex and interpolated: `{name}` agrees with the "
                               "paper's `{step}` worked at the vertices and interpolated between them, not with "
                               "the paper's, worked at every fragment"),
    "per_fragment": (per_fragment, "the lighting is computed per fragment: `{name}` agrees with the paper's `{step}` "
                                   "worked at every pixel from the interpolated attributes, not with the paper's, "
                                   "worked at the vertices and interpolated"),
}


def shading_rate(check, corr) -> Diagnosis | None:
    """A pair's fragment variable that follows the paper at the other rate (per vertex or per fragment)."""
    paper = papers.paper_of(corr.against)
    if not isinstance(paper, PairPaper) or not corr.traces or not corr.worked or \
            any(mode != "smooth" for _, mode in paper.modes):     # flat: one vertex's value, no rate to tell
        return None
    frames = corr.frames
    lines = candidates(next(iter(corr.traces.values())))
    order = [m for m in reversed(corr.steps) if m.stage == "fragment"]     # the output first
    for kind, (rate, text) in RATES.items():
        try:
            other = {probe: _Worked(rate(paper, worked)) for probe, worked in corr.worked.items()}
        except (KeyError, ValueError, UsageError):      # a paper this rate cannot be worked at
            continue
        for m in order:
            for name in ([m.student] if m.student in lines else []) + [n for n in lines if n != m.student]:
                s = _Sample(frames, name, m.paper, other, lambda steps, p=m.paper: (steps.runs(p) or [None])[-1])
                if not s or not s.close(s.a):
                    continue
                mine = _Sample(frames, name, m.paper, corr.worked)
                if mine and mine.close(mine.a):
                    continue
                return Diagnosis(m.paper, name, lines[name], kind,
                                 text.format(name=name, step=m.paper, against=corr.against))
    return None
