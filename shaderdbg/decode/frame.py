"""Framebuffer bytes to numbers: encodings, GLSL types and per-pixel states."""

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
        flags: (H, W, C) ``encodings.Flag`` codes: how each component broke the encoding's
            promise, 0 where it held.
    """

    values: np.ndarray
    bits: np.ndarray
    states: np.ndarray
    hits: np.ndarray
    captured: np.ndarray
    gtype: GlslType | None
    flags: np.ndarray | None = None


def decode_frame(meta: np.ndarray, raw: np.ndarray | None, enc: "Encoding",
                 gtype: GlslType | None, rendered: np.ndarray | None = None,
                 flag_raw: np.ndarray | None = None) -> Frame:
    """Turn the meta target and the value targets into a Frame.

    Args:
        meta: (H, W, 4) uint32: state, type code, hits, and in the last channel bit 0
            "captured", bit 1 "some component is flagged".
        raw: (H, W, 4·T) value texels, or None when nothing was captured.
        enc: the encoding the value targets were written with.
        gtype: the captured type (from the meta target's type codes, or the declared type).
        rendered: (H, W) bool mask of the pixels that were drawn; None means all.
        flag_raw: (H, W, 4) uint16 texels of the flags target (4 bits per component), or
            None when no pixel is flagged.

    Returns:
        The Frame; components of pixels without a value are NaN (floats) or 0.
    """
    h, w = meta.shape[:2]
    states = meta[..., 0].astype(np.uint8)
    captured = (meta[..., 3] & CAPTURED_BIT) != 0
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
    flags = np.zeros(values.shape, np.uint8)
    if flag_raw is not None:
        flags = np.where(captured[..., None], enc.flags(unpack_flags(flag_raw, gtype.components), values),
                         np.uint8(0))
    if gtype.kind == "float" and not captured.all():
        values = np.where(captured[..., None], values, np.float32(np.nan))
    return Frame(values, bits, states, hits, captured, gtype, flags)


#: bits of the meta target's last channel
CAPTURED_BIT, FLAGGED_BIT = 1, 2


def unpack_flags(flag_raw: np.ndarray, components: int) -> np.ndarray:
    """(H, W, 4) uint16 flags texels -> (H, W, components) codes: 4 bits each, component 4i+j
    in channel i at bits 4j..4j+3 (as ``glsl/flags.glsl`` packs them)."""
    texels = flag_raw.astype(np.uint32)
    codes = np.stack([(texels[..., i // 4] >> (4 * (i % 4))) & 0xF for i in range(components)], axis=-1)
    return codes.reshape(flag_raw.shape[:-1] + (components,)).astype(np.uint8)


# the encodings live in their own module; imported here last, as they build on the types above
from .encodings import ENCODINGS, Encoding, encoding  # noqa: E402
