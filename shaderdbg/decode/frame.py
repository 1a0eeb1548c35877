"""Framebuffer bytes to numbers: the meta and value targets decoded into a Frame of values, states and hits."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
from ..types import KIND_DTYPES, GlslType, State
from .encodings import Encoding  # noqa: E402
