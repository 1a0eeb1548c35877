"""What an inspection gives: the decoded frame with its pixels, inputs and states."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from .. import legacy
from ..instrument import hazards as hazard_map

if TYPE_CHECKING:
    from .. import dialects
    from . import vertex as vertexstage
from ..decode.encodings import Encoding
from ..decode.frame import Frame
from ..errors import UsageError
from ..instrument.plan import CapturePlan
from ..scene.spec import Scene
from ..types import GlslType, State


@dataclass
class PixelValue:
    """One pixel of an inspection."""

    x: int
    y: int
    state: State
    value: np.ndarray | None      # (C,) or None where nothing was captured
    bits: np.ndarray | None
    hits: int
    flags: np.ndarray | None = None   # (C,) encodings.Flag codes, 0 where the promise held


@dataclass
class Inspection:
    """The value of one probe at every pixel of one scene.

    Attributes:
        shader: the shader's name (path or bundled name).
        plan: where it was captured.
        gtype: the type the GL compiler resolved (or the declared one when no pixel reached it).
        frame: values (H, W, C), bits, states, hits — row 0 is GL's bottom row.
        scene: every input and uniform with the value it was held at or swept over.
        uniforms: the value GL reports for each uniform after setting (None: optimised out).
        encoding: how the value left the shader.
        renderer: the GL renderer and version.
        stage: the user's vertex stage (mesh, attributes, matrices), when there is one.
        received: with a vertex stage, each fragment input as interpolated, (H, W, C) per input.
        hazards: with ``hazards=True``, where each hazard site fired.
    """

    #: the values are per pixel (a VertexInspection's are per vertex)
    per_vertex: ClassVar[bool] = False

    shader: str
    plan: CapturePlan
    gtype: GlslType | None
    frame: Frame
    scene: Scene
    uniforms: dict
    encoding: Encoding
    renderer: str
    stage: "vertexstage.VertexStage | None" = None
    received: dict = dataclasses.field(default_factory=dict)
    hazards: "hazard_map.HazardMap | None" = None
    legacy: "legacy.LegacyState | None" = None     # a GLSL 1.x shader: what was translated, its state
    dialect: "dialects.DialectState | None" = None   # a GLSL ES, Shadertoy or Vulkan shader: its translation, values
    precision: dict | None = None     # --precision mediump=fp16: the emulation against full precision

    @property
    def variable(self) -> str:
        return self.legacy.probe if self.legacy else self.plan.probe.expression

    @property
    def values(self) -> np.ndarray:
        return self.frame.values

    @property
    def states(self) -> np.ndarray:
        return self.frame.states

    @property
    def size(self) -> tuple[int, int]:
        return self.scene.size

    def at(self, x: int, y: int) -> PixelValue:
        """The pixel at GL window coordinates (x, y), origin bottom-left."""
        w, h = self.size
        if not (0 <= x < w and 0 <= y < h):
            raise UsageError(f"pixel ({x}, {y}) is outside the {w}x{h} frame.")
        state = State(int(self.frame.states[y, x]))
        has_value = self.gtype is not None and bool(self.frame.captured[y, x])
        return PixelValue(x, y, state, self.frame.values[y, x] if has_value else None,
                          self.frame.bits[y, x] if has_value else None, int(self.frame.hits[y, x]),
                          self.frame.flags[y, x] if has_value and self.frame.flags is not None else None)

    def input(self, path: str) -> np.ndarray:
        """The per-pixel (H, W, C) value an input or uniform was held at or swept over."""
        return self.scene.per_pixel(self.legacy.translation.core_path(path) if self.legacy else path)
