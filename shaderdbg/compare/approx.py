"""A paper value carried with the error GLSL 4.60's precision rules allow: the Approx and its building blocks."""

from __future__ import annotations

import functools

import numpy as np

#: one ULP relative to a float32 value's magnitude (at most): 2^-23
ULP = 2.0 ** -23
#: subnormals may be flushed to zero: any result may be off by this much absolutely
FLUSH = 2.0 ** -126
#: the sub-texel weight precision assumed for linear filtering: Vulkan's minimum (GL sets none)
SUBTEXEL = 2.0 ** -4

#: GLSL 4.60 §4.7.1, single precision, and what the paper adds where the table is silent
SPEC = {
    "+": "correctly rounded (0.5 ULP)",
    "-": "correctly rounded (0.5 ULP)",
    "*": "correctly rounded (0.5 ULP)",
    "/": "2.5 ULP",
    "exp2": "(3 + 2·|x|) ULP",
    "log2": "3 ULP outside [0.5, 2]; absolute 2^-21 inside",
    "inversesqrt": "2 ULP",
    "sqrt": "inherited from 1.0 / inversesqrt(x)",
    "pow": "inherited from exp2(y · log2(x))",
    "length": "inherited from sqrt(dot(x, x))",
    "normalize": "inherited from x · inversesqrt(dot(x, x))",
    "dot": "inherited from its products and sums: n·2^-24·|a|·|b|",
    "cross": "inherited from its products and differences: 4·2^-24·|a|·|b|",
    "matvec": "inherited from one dot product per row: C·2^-24·‖M‖_F·|v|, and v's error through ‖M‖₂",
    "reflect": "inherited from I − 2·dot(N, I)·N",
    "mix": "inherited from x·(1 − a) + y·a",
    "transpose": "exact",
    "max": "exact", "min": "exact", "clamp": "exact", "abs": "exact",
    "floor": "exact", "fract": "exact (x − floor(x))", "compare": "exact",
    "texture": ("not in the table: an RGBA8 texel is c/255 (GL 4.6 §2.3.5.1), allowed 1 ULP; "
                "at a texel centre no filtering error, elsewhere 2^-4 of the texels' range "
                "(sub-texel weights) and 0.5/255 (8-bit filtering)"),
    "flush": "subnormal results may be flushed: 2^-126 absolute",
}


def _norm(v: np.ndarray) -> np.ndarray:
    return np.sqrt(np.sum(v * v, axis=-1))


def _maxabs(v: np.ndarray) -> np.ndarray:
    return np.max(np.abs(v), axis=-1)


def _spacing(v: np.ndarray) -> np.ndarray:
    """One ULP at each component of `v`: the float32 spacing at its magnitude."""
    return np.spacing(np.abs(np.nan_to_num(v)).astype(np.float32)).astype(np.float64)


def _rounding(v: np.ndarray, ulps: float) -> np.ndarray:
    """What rounding the result `v` to float32 within `ulps` ULP (and flushing) can add, as a length."""
    return ulps * _norm(_spacing(v)) + FLUSH * np.sqrt(v.shape[-1])


def _quiet(op):
    """Run an operation with numpy's warnings off: undefined results become an infinite budget."""
    @functools.wraps(op)
    def run(*args, **kw):
        with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
            return op(*args, **kw)
    return run


class Approx:
    """A value on paper: exact `value` (…, C) and a bound `err` (…) on the GPU's distance from it.

    Attributes:
        value: float64 (H, W, C), the exact result for the scene's inputs.
        err: float64 (H, W), a bound on the length of (GPU result − value); inf where the
            spec leaves the result undefined.
        mag: float64 (H, W), the magnitude the error is measured against (the operands'
            magnitudes for sums and dot products; the value's length otherwise).
        ops: the operations applied since the last named step.
    """

    __slots__ = ("value", "err", "mag", "ops")
    __array_ufunc__ = None        # numpy defers to our operators: array * Approx is an Approx

    def __init__(self, value, err=0.0, mag=None, ops: frozenset = frozenset()):
        v = np.asarray(value, dtype=np.float64)
        self.value = v if v.ndim else v.reshape(1)
        e = np.asarray(err, dtype=np.float64)
        self.err = np.where(np.isnan(e), np.inf, e)     # NaN: the spec leaves the value undefined
        self.mag = _norm(self.value) if mag is None else np.asarray(mag, dtype=np.float64)
        self.ops = frozenset(ops)

    @property
    def components(self) -> int:
        return self.value.shape[-1]

    def __repr__(self) -> str:
        return f"Approx({self.value.shape}, max err {float(np.max(self.err)):.3g}, ops {sorted(self.ops)})"

    def expected(self, shape: tuple[int, ...] | None = None) -> np.ndarray:
        """The paper's value rounded to float32 (the end of the paper), broadcast to `shape`."""
        v = self.value.astype(np.float32)
        return np.broadcast_to(v, shape).copy() if shape is not None else v

    def tolerance(self, shape: tuple[int, int] | None = None) -> np.ndarray:
        """The budget against the float32-rounded value: err plus that last rounding, (H, W)."""
        with np.errstate(invalid="ignore"):
            rounded = _norm(self.value - self.value.astype(np.float32).astype(np.float64))
        tol = self.err + np.nan_to_num(rounded, nan=0.0)
        return np.broadcast_to(tol, shape).copy() if shape is not None else tol

    def with_ops(self, ops) -> "Approx":
        return Approx(self.value, self.err, self.mag, ops)

    # -- arithmetic: GLSL's operators ----------------------------------------------------------
    def __add__(self, other):
        return add(self, other)

    def __radd__(self, other):
        return add(other, self)

    def __sub__(self, other):
        return add(self, -lift(other), op="-")

    def __rsub__(self, other):
        return add(other, -self, op="-")

    def __mul__(self, other):
        return mul(self, other)

    def __rmul__(self, other):
        return mul(other, self)

    def __truediv__(self, other):
        return div(self, other)

    def __rtruediv__(self, other):
        return div(other, self)

    def __neg__(self):
        return Approx(-self.value, self.err, self.mag, self.ops)

    def __getattr__(self, name: str) -> "Approx":
        """Swizzles: ``.x``, ``.rgb``, ``.st``, ``.yx`` (the components' errors stay the vector's)."""
        for letters in ("xyzw", "rgba", "stpq"):
            if name and all(c in letters for c in name):
                idx = [letters.index(c) for c in name]
                if max(idx) >= self.components:
                    break
                return Approx(self.value[..., idx], self.err, self.mag, self.ops)
        raise AttributeError(name)


def lift(x) -> Approx:
    """A constant as GLSL holds it: a literal is a float32 value, exact."""
    if isinstance(x, Approx):
        return x
    v = np.asarray(x, dtype=np.float64)
    return Approx(v.astype(np.float32).astype(np.float64), 0.0)


def exact(values: np.ndarray) -> Approx:
    """An input as the scene gives it: float32 values (H, W, C) that reach the shader exactly."""
    v = np.asarray(values, dtype=np.float64)
    return Approx(v, np.zeros(v.shape[:-1]))


def _spread(a: Approx, c: int) -> tuple[np.ndarray, np.ndarray]:
    """(err, mag) of `a` used in a `c`-component result: a scalar repeated c times grows by √c."""
    if a.components == 1 and c > 1:
        return a.err * np.sqrt(c), a.mag * np.sqrt(c)
    return a.err, a.mag


def _ops(*parts, op: str) -> frozenset:
    out = {op}
    for p in parts:
        out |= p.ops
    return frozenset(out)


@_quiet
def add(a, b, op: str = "+") -> Approx:
    """a + b (or a − b, given as a + (−b)), correctly rounded."""
    a, b = lift(a), lift(b)
    v = a.value + b.value
    c = v.shape[-1]
    (ea, ma), (eb, mb) = _spread(a, c), _spread(b, c)
    return Approx(v, ea + eb + _rounding(v, 0.5), ma + mb, _ops(a, b, op=op))


@_quiet
def mul(a, b) -> Approx:
    """a · b (componentwise, or a scalar times a vector), correctly rounded."""
    a, b = lift(a), lift(b)
    v = a.value * b.value
    if a.components == b.components:
        prop = _maxabs(a.value) * b.err + _maxabs(b.value) * a.err
    elif a.components == 1:
        prop = np.abs(a.value[..., 0]) * b.err + _norm(b.value) * a.err
    else:
        prop = _norm(a.value) * b.err + np.abs(b.value[..., 0]) * a.err
    return Approx(v, prop + a.err * b.err + _rounding(v, 0.5), a.mag * b.mag, _ops(a, b, op="*"))


@_quiet
def div(a, b) -> Approx:
    """a / b (b a scalar, or componentwise): 2.5 ULP; undefined (inf) where b may be 0."""
    a, b = lift(a), lift(b)
    with np.errstate(divide="ignore", invalid="ignore"):
        v = a.value / b.value
        bmin = np.min(np.abs(b.value), axis=-1)
        vn = _norm(v) if b.components == 1 else _maxabs(v)
        room = bmin - b.err
        prop = np.where(room > 0, (a.err + vn * b.err) / np.where(room > 0, room, 1.0), np.inf)
        mag = np.maximum(_norm(v), a.mag / np.where(bmin > 0, bmin, np.inf))
    return Approx(v, prop + _rounding(np.nan_to_num(v), 2.5), mag, _ops(a, b, op="/"))
