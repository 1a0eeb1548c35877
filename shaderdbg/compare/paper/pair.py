"""Papers of shaders with a vertex stage: the vertex stage per vertex, the rasterizer's interpolation, the fragment stage per pixel.

    @pair("gouraud", fragment=passed_colour, modes={"v_color": "smooth"})
    def gouraud(v: Steps) -> Approx:      # v: the vertex stage's inputs, one "pixel" per vertex
        ...                               # v("v_color", …) names each step, as a fragment paper does
        return clip_position              # gl_Position, for the rasterizer

The vertex paper works on arrays of shape (1, N, C) (the N vertices as one row); its
outputs are interpolated on paper (``raster.Raster``) into the fragment paper's inputs,
which arrive with their budgets, so a fragment paper written for held inputs (``bump_map``)
serves unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ...errors import UsageError
from ..approx import Approx
from .raster import Raster
from .registry import PAPERS, Given, Inputs, Paper, StageInputs, Steps


@dataclass(frozen=True)
class PairPaper(Paper):
    """A paper with a vertex stage: `vertex` works the vertex steps and returns gl_Position;
    `work` is the fragment paper, fed the vertex outputs named in `modes` as interpolated."""

    vertex: Callable[[Steps], Approx] | None = None
    modes: tuple[tuple[str, str], ...] = ()

    def evaluate(self, inputs, given: Given | None = None) -> Steps:
        """The fragment steps (per pixel), with the vertex steps (per vertex) as ``.vertex``.

        With `given` (``Steps``), each stage hands on its values; the fragment stage receives the vertex
        outputs handed on, interpolated.

        Raises:
            UsageError: inputs without a vertex stage.
        """
        if not isinstance(inputs, StageInputs):
            raise UsageError(f"the paper of {self.shader} has a vertex stage: work it from an inspection "
                             f"on its mesh (the default scene names it).")
        vs = Steps(inputs.vertex, given, "vertex")
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            clip = self.vertex(vs)
        if inputs.fragment is None:
            out = Steps(Inputs({}, {}, (0, 0)))
            out.vertex = vs
            return out
        raster = Raster(clip, inputs.indices, inputs.fragment.size)
        received = {name: raster.interpolate(vs.handed[name][-1], mode) for name, mode in self.modes}
        fin = inputs.fragment
        fs = Steps(Inputs(fin.arrays, fin.textures, fin.size, {**fin.approx, **received}), given)
        fs.reached = raster.reached.copy()
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            self.work(fs)
        fs.vertex, fs.raster = vs, raster
        return fs


def pair(shader: str, fragment: Callable[[Steps], None], modes: dict[str, str]):
    """Register the decorated vertex paper, with `fragment`'s, as the paper of the pair `shader`.

    Args:
        shader: the bundled pair's name.
        fragment: the fragment stage's paper function (one written for held inputs serves).
        modes: each fragment input -> "smooth", "noperspective" or "flat", as the pair declares it.
    """
    def register(fn):
        summary = (fn.__doc__ or shader).strip().splitlines()[0]
        PAPERS[shader] = PairPaper(shader, fragment, fn.__module__.rsplit(".", 1)[-1], summary, fn,
                                   tuple(modes.items()))
        return fn
    return register
