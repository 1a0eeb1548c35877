"""Framebuffer bytes to numbers: encodings, GLSL types and per-pixel states."""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from .errors import BadValue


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


@dataclass(frozen=True)
class Encoding:
    """How a captured value leaves the shader and comes back as numbers.

    One object owns both halves: the GLSL that writes the value (``glsl``, a
    resource in ``shaderdbg/glsl``) and the numpy that reads it back (``decode``),
    plus what it promises.
    """

    name: str
    glsl: str                 # resource name of the GLSL half
    texture_dtype: str        # moderngl texture dtype of the value targets
    exact: bool
    promise: str

    def decode(self, raw: np.ndarray, gtype: GlslType) -> tuple[np.ndarray, np.ndarray]:
        """Raw target texels to (values, bit patterns).

        Args:
            raw: (H, W, 16) array of the value targets' texels, in this encoding's dtype.
            gtype: the captured type.

        Returns:
            values (H, W, C) in the kind's numpy dtype, and their 32-bit patterns (H, W, C) uint32.
        """
        raw = raw[..., : gtype.components]
        dtype = KIND_DTYPES[gtype.kind]
        if self.texture_dtype == "u4":
            bits = raw.astype(np.uint32)
            if gtype.kind == "bool":
                return bits != 0, bits
            return bits.view(dtype), bits
        # float targets: floats are themselves; integers were converted to float in the shader
        floats = raw.astype(np.float32)
        if gtype.kind == "float":
            return floats, floats.view(np.uint32)
        values = floats != 0 if gtype.kind == "bool" else floats.astype(dtype)
        return values, values.astype(dtype if gtype.kind != "bool" else np.uint32).view(np.uint32)


ENCODINGS = {
    "float32": Encoding("float32", "encode_float32", "f4", exact=True,
                        promise="the float32 value (NaN payloads not promised; a target may flush "
                                "subnormals); integers exact below 2^24"),
    "bits": Encoding("bits", "encode_bits", "u4", exact=True,
                     promise="bit-exact: raw IEEE patterns, NaN payloads and -0.0 kept"),
}


def encoding(name: str) -> Encoding:
    """The encoding called `name`.

    Raises:
        BadValue: no such encoding.
    """
    try:
        return ENCODINGS[name]
    except KeyError:
        raise BadValue(f"unknown encoding '{name}' (known: {', '.join(ENCODINGS)}).") from None


@dataclass
class Frame:
    """A decoded capture.

    Attributes:
        values: (H, W, C) values in GL window order (row 0 is the bottom row).
        bits: (H, W, C) uint32 patterns of the values.
        states: (H, W) State codes.
        hits: (H, W) how many times the probe's site ran at each pixel.
        captured: (H, W) whether a value was captured (also at discarded pixels).
        gtype: the captured type (None when no pixel reached the probe).
    """

    values: np.ndarray
    bits: np.ndarray
    states: np.ndarray
    hits: np.ndarray
    captured: np.ndarray
    gtype: GlslType | None


def decode_frame(meta: np.ndarray, raw: np.ndarray | None, enc: Encoding,
                 gtype: GlslType | None, rendered: np.ndarray | None = None) -> Frame:
    """Turn the meta target and the value targets into a Frame.

    Args:
        meta: (H, W, 4) uint32: state, type code, hits, captured.
        raw: (H, W, 16) value texels, or None when nothing was captured.
        enc: the encoding the value targets were written with.
        gtype: the captured type (from the meta target's type codes, or the declared type).
        rendered: (H, W) bool mask of the pixels that were drawn; None means all.

    Returns:
        The Frame; components of pixels without a value are NaN (floats) or 0.
    """
    h, w = meta.shape[:2]
    states = meta[..., 0].astype(np.uint8)
    captured = meta[..., 3] != 0
    if rendered is not None:
        states = np.where(rendered, states, np.uint8(State.NOT_RENDERED))
        captured &= rendered
    hits = np.where(states == State.NOT_RENDERED, 0, meta[..., 2]).astype(np.uint32)
    if gtype is None:
        empty = np.zeros((h, w, 0), np.float32)
        return Frame(empty, empty.view(np.uint32), states, hits, captured, None)
    if raw is None:
        values = np.zeros((h, w, gtype.components), KIND_DTYPES[gtype.kind])
        bits = np.zeros(values.shape, np.uint32)
    else:
        values, bits = enc.decode(raw, gtype)
    if gtype.kind == "float":
        values = np.where(captured[..., None], values, np.float32(np.nan))
    return Frame(values, bits, states, hits, captured, gtype)
