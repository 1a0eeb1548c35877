"""The capturable GLSL types and the per-pixel states every stage speaks of."""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np


class State(enum.IntEnum):
    """What happened to a probe at one pixel."""

    OK = 0            #: the probe ran and its value was captured
    DISCARDED = 1     #: the fragment was discarded; the value is the last one captured before
    UNREACHED = 2     #: the probe never ran at this pixel (branch not taken, code after discard)
    NOT_RENDERED = 3  #: the pixel was outside the region that was drawn (only some pixels asked for)

    @property
    def label(self) -> str:
        return self.name.lower().replace("_", " ")


@dataclass(frozen=True)
class GlslType:
    """A capturable GLSL type: how many components, of which kind, in what shape."""

    name: str
    kind: str                 # "float", "int", "uint" or "bool"
    columns: int              # 1 for scalars and vectors
    rows: int                 # vector size; a matrix's column height

    @property
    def components(self) -> int:
        return self.columns * self.rows

    @property
    def code(self) -> int:
        """The type code the capture GLSL records for this type."""
        return GLSL_TYPES.index(self) + 1

    @property
    def is_matrix(self) -> bool:
        return self.columns > 1

    def component_names(self) -> list[str]:
        if self.is_matrix:
            return [f"[{c}][{r}]" for c in range(self.columns) for r in range(self.rows)]
        return ["x", "y", "z", "w"][: self.rows] if self.rows > 1 else [""]


def _build_types() -> tuple[GlslType, ...]:
    types = []
    for kind, prefix in (("float", ""), ("int", "i"), ("uint", "u"), ("bool", "b")):
        types.append(GlslType(kind, kind, 1, 1))
        types.extend(GlslType(f"{prefix}vec{n}", kind, 1, n) for n in (2, 3, 4))
    for cols in (2, 3, 4):
        for rows in (2, 3, 4):
            name = f"mat{cols}" if cols == rows else f"mat{cols}x{rows}"
            types.append(GlslType(name, "float", cols, rows))
    return tuple(types)


#: every capturable type, in type-code order (code = index + 1); capture.glsl follows it
GLSL_TYPES = _build_types()
TYPES_BY_NAME = {t.name: t for t in GLSL_TYPES} | {
    f"mat{n}x{n}": t for n in (2, 3, 4) for t in GLSL_TYPES if t.name == f"mat{n}"}


def glsl_type(name: str) -> GlslType | None:
    """The capturable type called `name` (``mat3x3`` is ``mat3``), or None."""
    return TYPES_BY_NAME.get(name)


def type_by_code(code: int) -> GlslType | None:
    return GLSL_TYPES[code - 1] if 1 <= code <= len(GLSL_TYPES) else None


#: numpy dtypes of a value of each kind
KIND_DTYPES = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}
