"""Which paper belongs to which bundled shader, and what a paper is written with: inputs and named steps."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from ...errors import UsageError
from ..approx import Approx, exact
from ..ops import Cond

#: reached codes: the step ran at a pixel, did not (discarded before it), or either
RAN, SKIPPED, EITHER = 1, 0, 2


class Inputs:
    """The scene as a paper sees it: every input and uniform as an exact per-pixel value, and the textures.

    Args:
        arrays: path -> (H, W, C) or (H, W) values (what ``Inspection.input(path)`` gives).
        textures: sampler -> RGBA8 pixels (Ht, Wt, 4), row 0 the texture's bottom.
        size: (W, H).
        approx: path -> an Approx that replaces the exact value: a fragment input the paper
            interpolated from its vertex stage (``pair``).
    """

    def __init__(self, arrays: dict[str, np.ndarray], textures: dict[str, np.ndarray], size: tuple[int, int],
                 approx: dict[str, Approx] | None = None):
        self.arrays, self.textures, self.size = arrays, textures, size
        self.approx = dict(approx or {})     # inputs that arrive with a budget (interpolated on paper)

    @classmethod
    def of_scene(cls, scene, reported: dict | None = None) -> "Inputs":
        """From a resolved scene; `reported` (GL's uniform values) fills uniforms the scene left to the shader."""
        arrays = {}
        for path, b in scene.bindings.items():
            arr = scene.per_pixel(path).astype(np.float64)
            value = (reported or {}).get(path)
            if b.value is None and value is not None:
                arr = np.broadcast_to(np.atleast_1d(np.asarray(value, np.float64)), arr.shape)
            arrays[path] = arr
        return cls(arrays, {name: pixels for name, (_, pixels) in scene.textures.items()}, scene.size)

    @classmethod
    def of_inspection(cls, insp):
        """From an Inspection: the values its scene held or swept, per pixel (``Inspection.input``).

        An inspection with a vertex stage (a fragment one on a mesh, or a VertexInspection)
        gives ``StageInputs``: the vertex stage's inputs per vertex, and the mesh.
        """
        if getattr(insp, "stage", None) is not None:
            return StageInputs.of_inspection(insp)
        return cls.of_scene(insp.scene, insp.uniforms)

    def __getitem__(self, path: str) -> Approx:
        if path in self.approx:
            return self.approx[path]
        if path not in self.arrays:
            raise UsageError(f"the paper needs '{path}', which the shader does not declare as an input "
                             f"or uniform.")
        arr = self.arrays[path]
        return exact(arr if arr.ndim == 3 else arr[..., None])

    def texture(self, name: str) -> np.ndarray:
        """The RGBA8 pixels bound to a sampler."""
        if name not in self.textures:
            raise UsageError(f"the paper needs sampler '{name}', which the shader does not declare.")
        return self.textures[name]


def vertex_inputs(vstage) -> Inputs:
    """A vertex stage's inputs (``pipeline.vertex.VertexStage``) as the paper reads them: (1, N, C) per name.

    Attributes are the mesh's (as GL received them, float32), matrices as set or their
    identity and derived defaults, the other uniforms as held.
    """
    n = vstage.mesh.count
    arrays = {name: a.astype(np.float64).reshape(1, n, -1) for name, a in vstage.mesh.attributes.items()}
    for name, (value, _, _) in vstage.mesh.matrices.items():
        arrays[name] = np.broadcast_to(np.asarray(value, np.float64), (1, n, np.size(value)))
    for path, b in vstage.uniforms.bindings.items():
        if b.value is not None and b.value.ndim == 1:
            arrays[path] = np.broadcast_to(b.value.astype(np.float64), (1, n, b.value.size))
    return Inputs(arrays, {}, (n, 1))


@dataclass
class StageInputs:
    """What a pair's paper is worked from.

    Attributes:
        vertex: the vertex stage's attributes, matrices and uniforms, (1, N, C) each.
        indices: (M, 3) the mesh's triangles, in drawing order.
        fragment: the fragment stage's uniforms and textures per pixel (its inputs come from
            the raster); None for a vertex stage alone.
    """

    vertex: Inputs
    indices: np.ndarray
    fragment: Inputs | None = None

    @classmethod
    def of_inspection(cls, insp) -> "StageInputs":
        """From an inspection with a vertex stage (``Inspection`` on a mesh, or ``VertexInspection``)."""
        fragment = Inputs.of_scene(insp.scene, insp.uniforms) if hasattr(insp, "scene") else None
        return cls(vertex_inputs(insp.stage), insp.stage.mesh.mesh.indices, fragment)


#: a step's value handed on in the student's place: (stage, name, run index from 0, the paper's value) -> the value
#: later steps are worked from, or None to hand on the paper's own (``Steps(given=…)``)
Given = Callable[[str, str, int, Approx], Optional[Approx]]


@dataclass
class Step:
    """One named step's value on paper at one run (a step in a loop has one per run).

    Attributes:
        name: the GLSL variable.
        value: the paper value and its budget.
        ops: the operations this step applies (its own line's, not its operands').
        reached: (H, W) RAN / SKIPPED / EITHER, or None: it ran everywhere.
    """

    name: str
    value: Approx
    ops: frozenset
    reached: np.ndarray | None


class Steps:
    """A shader worked on paper, step by step in source order: ``s("n_dot_l", max_(dot(n, l), 0.0))``.

    Calling it names a step: the value is recorded (with the operations applied since
    the operands were named) and handed back for the next steps. ``discard_if`` stands
    for a ``discard``: later steps do not run where it certainly happened.

    With `given`, what is handed back is what `given` returns for the step (a student's own
    value of it, say) where it returns one: each later step is then the paper's operation on
    those operands, so a step is judged on what came before it in the student's shader.

    Args:
        inputs: the scene.
        given: (stage, name, run, paper value) -> the value handed on instead, or None.
        stage: "fragment", or a pair's "vertex": what `given` is told.
    """

    def __init__(self, inputs: Inputs, given: Given | None = None, stage: str = "fragment"):
        self.inputs = inputs
        self.given, self.stage = given, stage
        self.steps: dict[str, list[Step]] = {}
        self.handed: dict[str, list[Approx]] = {}      # what later steps were worked from, per run
        w, h = inputs.size
        self.reached: np.ndarray | None = None
        self.discarded = np.zeros((h, w), np.int8)
        self.vertex: Steps | None = None       # a pair's vertex steps, per vertex (``pair``)
        self.raster = None                     # and its rasterization on paper

    def of_stage(self, stage: str) -> "Steps":
        """The steps of one stage: "fragment" (these) or "vertex" (a pair's, per vertex).

        Raises:
            UsageError: "vertex" of a paper without a vertex stage.
        """
        if stage != "vertex":
            return self
        if self.vertex is None:
            raise UsageError("this paper has no vertex stage.")
        return self.vertex

    def __getitem__(self, path: str) -> Approx:
        return self.inputs[path]

    def texture(self, name: str) -> np.ndarray:
        return self.inputs.texture(name)

    def __call__(self, name: str, value: Approx) -> Approx:
        reached = None if self.reached is None else self.reached.copy()
        runs = self.steps.setdefault(name, [])
        runs.append(Step(name, value, value.ops, reached))
        handed = value.with_ops(frozenset())
        if self.given is not None:
            theirs = self.given(self.stage, name, len(runs) - 1, handed)
            handed = handed if theirs is None else theirs
        self.handed.setdefault(name, []).append(handed)
        return handed

    def discard_if(self, cond: Cond) -> None:
        """A ``discard`` under `cond`: later steps are SKIPPED where it is certainly true, EITHER where unsure."""
        w, h = self.inputs.size
        reached = np.full((h, w), RAN, np.int8) if self.reached is None else self.reached
        true, either = np.broadcast_to(cond.true, (h, w)), np.broadcast_to(cond.either, (h, w))
        self.discarded = np.where(true, RAN, np.where(either & (self.discarded == 0), EITHER, self.discarded))
        self.reached = np.where(true, SKIPPED, np.where(either & (reached == RAN), EITHER, reached)).astype(np.int8)

    def runs(self, name: str) -> list[Step]:
        """Every run of a step (one, or one per loop iteration)."""
        if name not in self.steps:
            raise UsageError(f"the paper has no step '{name}' (known: {', '.join(self.steps)}).")
        return self.steps[name]


@dataclass(frozen=True)
class Paper:
    """A bundled shader's paper: a function that works every named step of it."""

    shader: str
    work: Callable[[Steps], None]
    family: str
    summary: str

    def evaluate(self, inputs: Inputs, given: Given | None = None) -> Steps:
        """Every named step for these inputs.

        Args:
            inputs: the scene.
            given: hands later steps another value of a step where it returns one (``Steps``): each step is
                then worked from those operands.

        Raises:
            UsageError: inputs from a vertex stage (this paper holds its inputs: no --vert).
        """
        if not isinstance(inputs, Inputs):
            raise UsageError(f"the paper of {self.shader} holds its inputs: it has no vertex stage "
                             f"(inspect without --vert).")
        steps = Steps(inputs, given)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            self.work(steps)
        return steps


PAPERS: dict[str, Paper] = {}


def paper(shader: str):
    """Register the decorated function as the paper of bundled shader `shader`."""
    def register(fn):
        summary = (fn.__doc__ or "").strip().splitlines()[0] if fn.__doc__ else shader
        PAPERS[shader] = Paper(shader, fn, fn.__module__.rsplit(".", 1)[-1], summary)
        return fn
    return register
