"""Encodings: how a captured value leaves the shader, how it is read back, and what each promises."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, replace

import numpy as np

from .. import resources
from ..errors import BadValue
from ..types import KIND_DTYPES, GlslType


class Flag(enum.IntEnum):
    """How one component broke its encoding's promise (the codes of ``glsl/flags.glsl``)."""

    NONE = 0
    CLAMPED_LOW = 1     #: below the range: came back as its low end
    CLAMPED_HIGH = 2    #: above the range: came back as its high end
    SATURATED = 3       #: beyond ±65504 (half): came back as ±65504 or ±Inf
    NAN_LOST = 4        #: a NaN the target could not hold
    INF_LOST = 5        #: an infinity the target could not hold
    FLUSHED = 6         #: a nonzero value that came back 0
    ROUNDED = 7         #: an integer a float target cannot hold exactly (no encoding flags it now)

    @property
    def label(self) -> str:
        return self.name.lower().replace("_", "-")


# Codes 8-10 are questions, not verdicts: the shader knows the value is at risk but
# not what the target will do with it, so the decode looks at what came back.
CHECK_ZERO, CHECK_INF, CHECK_NAN = 8, 9, 10
FLAG_BITS = 4                 # bits per component in the flags target (RGBA16UI: 16 components)


@dataclass(frozen=True)
class Encoding:
    """How a captured value leaves the shader and comes back as numbers.

    One object owns both halves: the GLSL that writes the value (``glsl``, resources
    in ``shaderdbg/glsl``, joined in order) and the numpy that reads it back
    (``decode``), plus what it promises: ``exact``, or a ``step`` over a ``range``.

    Attributes:
        name: as ``--encoding`` takes it.
        glsl: resource names of the GLSL half.
        texture_dtype: moderngl dtype of the value targets ("f4", "u4", "f2", "f1").
        exact: every value of the type comes back as it was.
        promise: the promise in words.
        flagged: the shader writes the flags side channel (target 5) and the decode marks
            every component where the promise broke.
        per_texel: components carried by one texel of a value target.
        range: (low, high) of the values promised; None: every value of the type.
        step_abs: the largest absolute error within the promise (None: exact).
        step_rel: the largest relative error within the promise (None: not relative).
        split_integers: an int or uint component travels as two floats, its high and low
            16 bits (float32: exact over the whole range).
    """

    name: str
    glsl: tuple[str, ...]
    texture_dtype: str
    exact: bool
    promise: str
    flagged: bool = False
    per_texel: int = 4
    range: tuple[float, float] | None = None
    step_abs: float | None = None
    step_rel: float | None = None
    plain: str = ""
    split_integers: bool = False

    def sentence(self) -> str:
        """The promise in one plain sentence, for a person reading a report."""
        lo, hi = self.range or (0.0, 1.0)
        return self.plain.format(lo=f"{lo:g}", hi=f"{hi:g}")

    def source(self) -> str:
        """The GLSL half: this encoding's resources, joined."""
        return "\n".join(resources.glsl(name) for name in self.glsl)

    def texels(self, gtype: GlslType) -> int:
        """How many value texels a value of `gtype` takes (one value target each, 4 per draw)."""
        floats = gtype.components * (2 if self._splits(gtype) else 1)
        return -(-floats // self.per_texel)

    def _splits(self, gtype: GlslType) -> bool:
        return self.split_integers and gtype.kind in ("int", "uint")

    def uniforms(self) -> dict:
        """The GL uniforms the encoding's GLSL reads (name -> value)."""
        return {}

    def decode(self, raw: np.ndarray, gtype: GlslType) -> tuple[np.ndarray, np.ndarray]:
        """Raw target texels to (values, bit patterns).

        Args:
            raw: (H, W, 4·T) texels of the T value targets read, in this encoding's dtype.
            gtype: the captured type.

        Returns:
            values (H, W, C) in the kind's numpy dtype, and their 32-bit patterns (H, W, C) uint32.
        """
        if self._splits(gtype):
            halves = raw[..., : 2 * gtype.components].astype(np.float64).reshape(raw.shape[:-1] + (gtype.components, 2))
            bits = (halves[..., 0].astype(np.uint32) << np.uint32(16)) | halves[..., 1].astype(np.uint32)
            return _from_bits(bits, gtype)
        return _from_floats(raw[..., : gtype.components].astype(np.float32, copy=False), gtype)

    def flags(self, codes: np.ndarray, values: np.ndarray) -> np.ndarray:
        """The shader's flag codes resolved against what came back.

        Args:
            codes: (H, W, C) codes from the flags target (0, a Flag, or a CHECK_* question).
            values: (H, W, C) decoded values.

        Returns:
            (H, W, C) uint8 Flag codes, 0 where the promise held.
        """
        out = np.where(codes < CHECK_ZERO, codes, 0).astype(np.uint8)
        with np.errstate(invalid="ignore"):
            floats = values.astype(np.float64)
            out[(codes == CHECK_ZERO) & (floats == 0)] = Flag.FLUSHED
            out[(codes == CHECK_INF) & ~np.isinf(floats)] = Flag.INF_LOST
            out[(codes == CHECK_NAN) & ~np.isnan(floats)] = Flag.NAN_LOST
        return out

    def holds(self, expected: np.ndarray, got: np.ndarray) -> np.ndarray:
        """Whether each float came back as the promise says (flags aside).

        Args:
            expected: the true float32 values.
            got: what this encoding returned.

        Returns:
            bool array: exact encodings: the same value (float32: any NaN for a NaN);
            others: inside the range and within the step, or the same non-finite value.
        """
        e, g = np.asarray(expected, np.float32), np.asarray(got, np.float32)
        nan = np.isnan(e) & np.isnan(g)
        if self.exact:
            return (e.view(np.uint32) == g.view(np.uint32)) | nan
        e64, g64 = e.astype(np.float64), g.astype(np.float64)
        with np.errstate(invalid="ignore"):
            same = nan | (e64 == g64)
            lo, hi = self.range
            inside = np.isfinite(e64) & (e64 >= lo) & (e64 <= hi)
            return same | (inside & (np.abs(g64 - e64) <= self._tolerance(e64)))

    def _tolerance(self, e: np.ndarray) -> np.ndarray:
        # half: one step below the value's own (the target may round toward zero)
        return np.maximum(self.step_rel * np.abs(e), self.step_abs)

    def describe(self) -> str:
        """Step and range in words, for the report: ``step 0.00392 (1/255 of the range), range [0, 1]``."""
        if self.exact:
            step = "exact"
        elif self.step_rel is not None:
            step = f"step {self.step_rel:.3g} relative ({self.step_abs:.3g} absolute near 0)"
        else:
            step = f"step {self.step_abs:.3g} (1/255 of the range)"
        if self.range is None:
            return f"{step}, range: every value of the type"
        lo, hi = self.range
        return f"{step}, range [{lo:g}, {hi:g}]"

    def promise_json(self) -> dict:
        """``exact``, ``step`` ({absolute, relative} or None) and ``range`` ([lo, hi] or None)."""
        step = None if self.exact else {"absolute": self.step_abs, "relative": self.step_rel}
        return {"exact": self.exact, "step": step, "range": list(self.range) if self.range else None}


@dataclass(frozen=True)
class BitsEncoding(Encoding):
    """Raw 32-bit patterns: written as uints, read back as they are."""

    def decode(self, raw, gtype):
        return _from_bits(raw[..., : gtype.components].astype(np.uint32, copy=False), gtype)

    def holds(self, expected, got):
        return np.asarray(expected, np.float32).view(np.uint32) == np.asarray(got, np.float32).view(np.uint32)


@dataclass(frozen=True)
class PackedEncoding(Encoding):
    """A component's 32 bits in the four bytes (R = lowest) of one RGBA8 texel."""

    def decode(self, raw, gtype):
        c = gtype.components
        texels = raw[..., : 4 * c].astype(np.uint32).reshape(raw.shape[:-1] + (c, 4))
        bits = texels[..., 0] | texels[..., 1] << 8 | texels[..., 2] << 16 | texels[..., 3] << 24
        return _from_bits(bits, gtype)

    holds = BitsEncoding.holds

    def uniforms(self) -> dict:
        return {"_sdbg_group": 0}


@dataclass(frozen=True)
class UnormEncoding(Encoding):
    """The lab's colour: values in ``range`` mapped onto the 0..255 of an 8-bit UNORM target."""

    def decode(self, raw, gtype):
        lo, hi = self.range
        # each of the 256 levels worked out once in float64, then looked up
        levels = (lo + (hi - lo) * np.arange(256, dtype=np.float64) / 255.0).astype(np.float32)
        return _from_floats(levels[raw[..., : gtype.components]], gtype)

    def uniforms(self) -> dict:
        return {"_sdbg_range": self.range}

    def _tolerance(self, e: np.ndarray) -> np.ndarray:
        # half a step, and the float32 rounding of mapping and unmapping
        lo, hi = self.range
        return self.step_abs / 2 + 4 * np.finfo(np.float32).eps * max(abs(lo), abs(hi))

    def with_range(self, lo: float, hi: float) -> "UnormEncoding":
        """This encoding mapping [lo, hi] onto 0..255.

        Raises:
            BadValue: lo ≥ hi, or either end (or their distance) not a finite float32.
        """
        with np.errstate(over="ignore"):
            span = np.float32(hi) - np.float32(lo) if math.isfinite(lo) and math.isfinite(hi) else np.inf
            finite = np.isfinite(span) and np.isfinite(np.float32(lo))
        if not (lo < hi) or not finite:
            raise BadValue(f"bad --range {lo:g}:{hi:g}: need LO < HI, both finite float32 values.")
        return replace(self, range=(float(lo), float(hi)), step_abs=float(hi - lo) / 255.0)


def _from_bits(bits: np.ndarray, gtype: GlslType) -> tuple[np.ndarray, np.ndarray]:
    if gtype.kind == "bool":
        return bits != 0, bits
    return bits.view(KIND_DTYPES[gtype.kind]), bits


def _from_floats(floats: np.ndarray, gtype: GlslType) -> tuple[np.ndarray, np.ndarray]:
    """Floats read back; integers and bools were converted to float in the shader."""
    if gtype.kind == "float":
        return floats, floats.view(np.uint32)
    with np.errstate(invalid="ignore"):      # an integer beyond the kind's range is flagged rounded
        nearest = np.rint(floats)
        if gtype.kind == "bool":
            values = nearest != 0
            return values, values.astype(np.uint32)
        values = nearest.astype(KIND_DTYPES[gtype.kind])
    return values, values.view(np.uint32)


ENCODINGS: dict[str, Encoding] = {
    "float32": Encoding(
        "float32", ("flags", "float_targets", "encode_float32"), "f4", exact=True, flagged=True,
        split_integers=True,
        promise="the float32 value: ±0, ±Inf and NaN kept (NaN payloads not promised); ints and uints "
                "exact over their whole range; a subnormal the target flushes is flagged",
        plain="The values are exact: each is the float32 the shader computed (anything it could not "
              "bring back whole is flagged)."),
    "bits": BitsEncoding(
        "bits", ("encode_bits",), "u4", exact=True,
        promise="bit-exact: raw IEEE patterns, NaN payloads and -0.0 kept",
        plain="The values are bit-exact: each one's 32 bits as the shader held them."),
    "half": Encoding(
        "half", ("flags", "float_targets", "encode_half"), "f2", exact=False, flagged=True,
        range=(-65504.0, 65504.0), step_rel=2.0 ** -10, step_abs=2.0 ** -24,
        promise="RGBA16F: off by less than one half-precision step (2^-10 relative; 2^-24 absolute "
                "below 2^-14); -0, ±Inf and NaN kept (not its payload); beyond ±65504 flagged "
                "saturated, a nonzero value that comes back 0 flagged flushed",
        plain="The values went through 16-bit floats: each is off by less than 1 part in 1024 "
              "(anything beyond ±65504, or lost to 0, is flagged)."),
    "rgba8": UnormEncoding(
        "rgba8", ("flags", "float_targets", "encode_rgba8"), "f1", exact=False, flagged=True,
        range=(0.0, 1.0), step_abs=1.0 / 255.0,
        promise="the lab's 8-bit colour: LO..HI (--range, default 0:1) onto 0..255, off by at most "
                "half a step; outside the range flagged clamped-low/clamped-high, NaN and ±Inf "
                "flagged nan-lost/inf-lost",
        plain="The values went through the lab's 8-bit colour: {lo} to {hi} in 255 steps, each off by at "
              "most half a step (anything outside {lo} to {hi} is flagged)."),
    "rgba8-packed": PackedEncoding(
        "rgba8-packed", ("encode_rgba8_packed",), "f1", exact=True, per_texel=1,
        promise="bit-exact through 8-bit RGBA targets only (no float attachments): each component's "
                "32 bits in the 4 bytes of one texel; 4 components per draw, so a matrix takes "
                "ceil(C/4) draws",
        plain="The values are bit-exact, packed four bytes to a component into 8-bit colour."),
}


def encoding(name: str, range: tuple[float, float] | None = None) -> Encoding:
    """The encoding called `name`, with `range` mapped onto 0..255 for ``rgba8``.

    Raises:
        BadValue: no such encoding, a range for an encoding without one, or a bad range.
    """
    try:
        enc = ENCODINGS[name]
    except KeyError:
        raise BadValue(f"unknown encoding '{name}' (known: {', '.join(ENCODINGS)}).") from None
    if range is None:
        return enc
    if not isinstance(enc, UnormEncoding):
        raise BadValue(f"--range applies to --encoding rgba8 only (not {name}).")
    return enc.with_range(*range)


def parse_range(text: str) -> tuple[float, float]:
    """'LO:HI' -> (LO, HI).

    Raises:
        BadValue: not two numbers separated by ':'.
    """
    lo, sep, hi = str(text).partition(":")
    try:
        if not sep:
            raise ValueError
        return float(lo), float(hi)
    except ValueError:
        raise BadValue(f"bad --range '{text}': expected LO:HI, e.g. --range -1:1.") from None
