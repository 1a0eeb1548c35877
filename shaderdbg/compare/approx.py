"""The compare stage: paper values carried with the error GLSL 4.60's precision rules allow, and verdicts.

A paper value is an ``Approx``: the exact result (float64, computed from the
scene's exact float32 inputs) and a bound on how far a conforming GPU's float32
result may lie from it. Every operation adds what the GLSL 4.60 "Range and
Precision" table (§4.7.1, ``SPEC``) lets it add and passes its operands'
errors on, so a budget is never a guessed epsilon. Vector errors are bounds on
the length of the error vector: dot, cross and normalize are measured against
their operands' magnitudes, not per component. Where a comparison, ``max`` or
``fract`` could go either way within the budget, the paper keeps both outcomes
(the ball that holds them) rather than guessing one.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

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


@_quiet
def dot(a, b) -> Approx:
    """dot(a, b): its products and sums round; bounded against |a|·|b|, not |result|."""
    a, b = lift(a), lift(b)
    v = np.sum(a.value * b.value, axis=-1, keepdims=True)
    na, nb = _norm(a.value), _norm(b.value)
    n = max(a.components, b.components)
    rounding = n * 2.0 ** -24 * (1 + n * 2.0 ** -24) * (na + a.err) * (nb + b.err) + n * FLUSH
    return Approx(v, na * b.err + nb * a.err + a.err * b.err + rounding, a.mag * b.mag, _ops(a, b, op="dot"))


@_quiet
def cross(a, b) -> Approx:
    """cross(a, b) of vec3s: each component a difference of two rounded products."""
    a, b = lift(a), lift(b)
    v = np.cross(a.value, b.value)
    na, nb = _norm(a.value), _norm(b.value)
    rounding = 4 * 2.0 ** -24 * (na + a.err) * (nb + b.err) + 3 * FLUSH
    return Approx(v, na * b.err + nb * a.err + a.err * b.err + rounding, a.mag * b.mag,
                  _ops(a, b, op="cross"))


@_quiet
def matvec(m, v) -> Approx:
    """M · v: a column-major matrix (…, C·R: C columns of R rows) times a C-vector, one dot product per row.

    The result's error, as a length: v's error through M (at most ‖M‖₂·err_v, the spectral
    norm), M's through v, and each row's dot-product rounding (C·2^-24·|row|·|v|, which over
    the R rows adds up to C·2^-24·‖M‖_F·|v|, the Frobenius norm).

    Args:
        m: the matrix, components column by column (GLSL's order).
        v: the vector (C components).

    Returns:
        The R-vector, measured against ‖M‖·|v|.
    """
    m, v = lift(m), lift(v)
    c = v.components
    r = m.components // c
    columns = m.value.reshape(m.value.shape[:-1] + (c, r))
    out = np.einsum("...cr,...c->...r", columns, np.broadcast_to(v.value, m.value.shape[:-1] + (c,)))
    nm, nv = _norm(m.value), _norm(v.value)
    finite = np.isfinite(columns).all(axis=(-2, -1))
    spectral = np.where(finite, np.linalg.norm(np.where(finite[..., None, None], columns, 0.0), ord=2,
                                               axis=(-2, -1)), np.inf)
    rounding = c * 2.0 ** -24 * (1 + c * 2.0 ** -24) * (nm + m.err) * (nv + v.err) + r * FLUSH
    return Approx(out, spectral * v.err + nv * m.err + m.err * v.err + rounding, m.mag * v.mag,
                  _ops(m, v, op="matvec"))


@_quiet
def transpose(m, n: int) -> Approx:
    """transpose(M) of an n×n matrix (column-major components): exact, a reordering."""
    m = lift(m)
    v = m.value.reshape(m.value.shape[:-1] + (n, n))
    return Approx(np.swapaxes(v, -1, -2).reshape(m.value.shape), m.err, m.mag, _ops(m, op="transpose"))


def _monotone(x: Approx, f, own_ulps: float, op: str, increasing: bool) -> Approx:
    """A monotone scalar function: its value over x's interval, plus its own error in ULP."""
    xv = x.value[..., 0]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        v = f(xv)
        lo, hi = f(xv - x.err), f(xv + x.err)
        if not increasing:
            lo, hi = hi, lo
        spread = np.maximum(hi - v, v - lo)
        top = np.maximum(np.abs(lo), np.abs(hi))
        err = spread + own_ulps * _spacing(top) + FLUSH
    err = np.where(np.isnan(err), np.inf, err)
    return Approx(v[..., None], err, np.abs(v), _ops(x, op=op))


@_quiet
def inversesqrt(x) -> Approx:
    """inversesqrt(x), 2 ULP; undefined (inf) where x may be ≤ 0."""
    x = lift(x)

    def f(t):
        return np.where(t > 0, 1.0 / np.sqrt(np.where(t > 0, t, 1.0)), np.inf)
    return _monotone(x, f, 2.0, "inversesqrt", increasing=False)


@_quiet
def sqrt(x) -> Approx:
    """sqrt(x), inherited from 1.0 / inversesqrt(x): 2 + 2.5 ULP."""
    x = lift(x)

    def f(t):
        return np.sqrt(np.maximum(t, 0.0))
    return _monotone(x, f, 4.5, "sqrt", increasing=True)


@_quiet
def length(x) -> Approx:
    """length(x), inherited from sqrt(dot(x, x))."""
    x = lift(x)
    return sqrt(dot(x, x)).with_ops(x.ops | {"length"})


@_quiet
def normalize(x) -> Approx:
    """normalize(x), inherited from x · inversesqrt(dot(x, x))."""
    x = lift(x)
    out = mul(x, inversesqrt(dot(x, x)))
    return Approx(out.value, out.err, np.ones_like(out.err), x.ops | {"normalize"})


@_quiet
def reflect(i, n) -> Approx:
    """reflect(I, N), inherited from I − 2·dot(N, I)·N."""
    i, n = lift(i), lift(n)
    return add(i, -mul(mul(2.0, dot(n, i)), n)).with_ops(i.ops | n.ops | {"reflect"})


@_quiet
def mix(x, y, a) -> Approx:
    """mix(x, y, a), inherited from x·(1 − a) + y·a."""
    x, y, a = lift(x), lift(y), lift(a)
    return add(mul(x, add(1.0, -a)), mul(y, a)).with_ops(x.ops | y.ops | a.ops | {"mix"})


def _either(keep_a: np.ndarray, keep_b: np.ndarray, a: Approx, b: Approx, op: str) -> Approx:
    """a where keep_a, b where keep_b, and elsewhere the ball that holds both outcomes."""
    av, bv = np.broadcast_arrays(a.value, b.value)
    ea, eb = np.broadcast_arrays(a.err, b.err, keep_a)[:2]
    mid, half = (av + bv) / 2, _norm(av - bv) / 2 + np.maximum(ea, eb)
    v = np.where(keep_a[..., None], av, np.where(keep_b[..., None], bv, mid))
    e = np.where(keep_a, ea, np.where(keep_b, eb, half))
    return Approx(v, e, np.maximum(*np.broadcast_arrays(a.mag, b.mag)), _ops(a, b, op=op))


@dataclass
class Cond:
    """A comparison on paper: where it is certainly true, certainly false (elsewhere: either)."""

    true: np.ndarray
    false: np.ndarray

    @property
    def either(self) -> np.ndarray:
        return ~(self.true | self.false)


@_quiet
def compare(a, op: str, b) -> Cond:
    """a OP b for scalars (`<`, `<=`, `>`, `>=`, `==`, `!=`): exact, so only the operands' errors count."""
    a, b = lift(a), lift(b)
    d = a.value[..., 0] - b.value[..., 0]
    e = np.broadcast_to(a.err + b.err, d.shape)
    if op in ("<", ">="):
        true, false = d + e < 0, d - e >= 0
    elif op in (">", "<="):
        true, false = d - e > 0, d + e <= 0
    elif op in ("==", "!="):
        true, false = (d == 0) & (e == 0), np.abs(d) > e
    else:
        raise ValueError(f"unknown comparison {op!r}")
    if op in (">=", "<=", "!="):
        true, false = false, true
    return Cond(np.asarray(true), np.asarray(false))


@_quiet
def select(cond: Cond, a, b) -> Approx:
    """cond ? a : b (an if/else that assigns): either outcome where the comparison is uncertain."""
    return _either(cond.true, cond.false, lift(a), lift(b), "select")


def _clip(x: Approx, lo, hi, op: str) -> Approx:
    """Clamp x to [lo, hi] (constants or None): 1-Lipschitz, and exact where certainly clipped."""
    v = x.value
    below = above = np.zeros(v.shape[:-1], bool)
    err = np.broadcast_to(x.err, v.shape[:-1])
    if lo is not None:
        lo = lift(lo)
        v = np.maximum(v, lo.value)
        below = np.all(x.value + err[..., None] < lo.value, axis=-1)
    if hi is not None:
        hi = lift(hi)
        v = np.minimum(v, hi.value)
        above = np.all(x.value - err[..., None] > hi.value, axis=-1)
    return Approx(v, np.where(below | above, 0.0, err), x.mag, _ops(x, op=op))


@_quiet
def max_(x, k) -> Approx:
    """max(x, k) for a constant k."""
    return _clip(lift(x), k, None, "max")


@_quiet
def min_(x, k) -> Approx:
    """min(x, k) for a constant k."""
    return _clip(lift(x), None, k, "min")


@_quiet
def clamp(x, lo, hi) -> Approx:
    """clamp(x, lo, hi) for constants lo, hi."""
    return _clip(lift(x), lo, hi, "clamp")


@_quiet
def fract(x) -> Approx:
    """fract(x) = x − floor(x), exact; either side of the jump where x may cross an integer."""
    x = lift(x)
    err = np.broadcast_to(x.err, x.value.shape[:-1])[..., None]
    certain = np.all(np.floor(x.value - err) == np.floor(x.value + err), axis=-1)
    v = x.value - np.floor(x.value)
    c = x.components
    return Approx(v, np.where(certain, x.err, 0.5 * np.sqrt(c) + x.err), np.maximum(x.mag, 1.0),
                  _ops(x, op="fract"))


@_quiet
def pow_(x, y) -> Approx:
    """pow(x, y) of scalars, inherited from exp2(y · log2(x)); undefined (inf) for x < 0."""
    x, y = lift(x), lift(y)
    xv = x.value[..., 0]
    yv = np.broadcast_to(y.value[..., 0], xv.shape)
    ey = np.broadcast_to(y.err, xv.shape)
    lo, hi, ylo, yhi = np.maximum(xv - x.err, 0.0), xv + x.err, yv - ey, yv + ey
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        v = np.power(xv, yv)
        corners = [np.power(p, q) for p in (lo, hi) for q in (ylo, yhi)]
        spread = np.maximum(np.max(corners, axis=0) - v, v - np.min(corners, axis=0))
        # the formula's own error peaks at an end of x's interval, where log2's rule changes
        # (0.5, 2), or at e^(-1/y), where x^y·|log x| peaks
        ymax = np.maximum(np.abs(ylo), np.abs(yhi))
        peak = np.exp(-1.0 / np.where(ymax > 0, ymax, 1.0))
        own = np.max([_pow_own(np.clip(t, lo, hi), ylo, yhi) for t in (lo, hi, peak, 0.5, 2.0)], axis=0)
    err = np.where(hi == 0, 0.0, spread + own) + FLUSH
    err = np.where((xv + x.err < 0) | np.isnan(err), np.inf, err)
    return Approx(v[..., None], err, np.abs(v), _ops(x, y, op="pow"))


def _pow_own(t: np.ndarray, ylo: np.ndarray, yhi: np.ndarray) -> np.ndarray:
    """The error exp2(y·log2(t)) may add at t, absolutely: log2's, the product's, exp2's."""
    positive = t > 0
    ts = np.where(positive, t, 1.0)
    log = np.abs(np.log2(ts))
    ymax = np.maximum(np.abs(ylo), np.abs(yhi))
    dlog = np.where((ts >= 0.5) & (ts <= 2.0), 2.0 ** -21, 3 * ULP * log)
    m = ymax * log
    dm = ymax * dlog + 0.5 * ULP * m            # the error of the exponent y·log2(t)
    k = (3 + 2 * m) * ULP                       # exp2's own, relative
    r = np.maximum(np.power(ts, ylo), np.power(ts, yhi))
    out = np.where(positive, r * ((2.0 ** dm - 1) + k * 2.0 ** dm), 0.0)
    return np.where(np.isnan(out), 0.0, out)


@_quiet
def vec(*parts) -> Approx:
    """A vector constructor: vec3(rgb, 1.0), vec2(a, b) — the parts' errors add as lengths."""
    ps = [lift(p) for p in parts]
    shape = np.broadcast_shapes(*(p.value.shape[:-1] for p in ps))
    v = np.concatenate([np.broadcast_to(p.value, shape + (p.components,)) for p in ps], axis=-1)
    err = np.sqrt(sum(np.broadcast_to(p.err, shape) ** 2 for p in ps))
    mag = np.sqrt(sum(np.broadcast_to(p.mag, shape) ** 2 for p in ps))
    return Approx(v, err, mag, _ops(*ps, op="vec"))


@_quiet
def splat(x, n: int) -> Approx:
    """vecN(x) from a scalar."""
    x = lift(x)
    return Approx(np.repeat(x.value, n, axis=-1), x.err * np.sqrt(n), x.mag * np.sqrt(n), x.ops)


@_quiet
def texture(pixels: np.ndarray, uv) -> Approx:
    """texture(sampler2D, uv) with linear filtering and repeat wrapping, on RGBA8 texels.

    Args:
        pixels: (Ht, Wt, 4) uint8, row 0 the texture's bottom row (t = 0), as GL stores it.
        uv: texture coordinates (H, W, 2).

    Returns:
        The filtered texel (H, W, 4) in [0, 1].
    """
    uv = lift(uv)
    th, tw = pixels.shape[:2]
    texels = pixels.astype(np.float64) / 255.0
    x, y = uv.value[..., 0] * tw - 0.5, uv.value[..., 1] * th - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = x - x0, y - y0
    i0, j0 = x0.astype(np.int64), y0.astype(np.int64)

    def at(di, dj):
        return texels[(j0 + dj) % th, (i0 + di) % tw]
    c00, c10, c01, c11 = at(0, 0), at(1, 0), at(0, 1), at(1, 1)
    wx, wy = fx[..., None], fy[..., None]
    v = (c00 * (1 - wx) + c10 * wx) * (1 - wy) + (c01 * (1 - wx) + c11 * wx) * wy
    near = np.stack([at(di, dj) for di in (-1, 0, 1, 2) for dj in (-1, 0, 1, 2)])
    spread = _norm(near.max(axis=0) - near.min(axis=0))
    blended = (fx != 0) | (fy != 0)
    fine = np.isin(fx, (0.0, 0.5)) & np.isin(fy, (0.0, 0.5))
    filtering = np.where(blended, 1.0 / 255 + np.where(fine, 0.0, SUBTEXEL * spread), 0.0)
    moved = uv.err * (tw + th) * spread
    err = _rounding(v, 1.0) + filtering + moved
    return Approx(v, err, _norm(v), uv.ops | {"texture"})


def texture_size(pixels: np.ndarray) -> Approx:
    """textureSize(sampler, 0) as an exact vec2 (the shader converts it to float)."""
    return lift([float(pixels.shape[1]), float(pixels.shape[0])])


# -- verdicts ---------------------------------------------------------------------------------


@dataclass
class Verdict:
    """How a GPU array compares with a paper value, pixel by pixel.

    Errors and tolerances are given absolutely and in ULPs of the magnitude they are
    measured against (``Approx.mag``); the "worst" pixel is the one that uses the most
    of its budget. Pixels are GL window coordinates (origin bottom-left).
    """

    passed: bool
    compared: int
    failing: list[tuple[int, int]] = field(default_factory=list)
    worst: tuple[int, int] | None = None
    error_abs: float = 0.0
    error_ulp: float = 0.0
    tolerance_abs: float = 0.0
    tolerance_ulp: float = 0.0
    max_error_abs: float = 0.0
    max_error_ulp: float = 0.0
    undefined: int = 0
    reach_mismatch: int = 0

    @property
    def used(self) -> float:
        """The worst pixel's error as a fraction of its tolerance."""
        if self.tolerance_abs > 0:
            return self.error_abs / self.tolerance_abs
        return 0.0 if self.error_abs == 0 else np.inf


def ulp_unit(mag: np.ndarray) -> np.ndarray:
    """The size of one ULP at each magnitude (float32 spacing), never less than the flush step.

    Below 2^-103 one ULP is counted as 2^-126, the most a flushed subnormal may be off:
    an error that small is a flush, not millions of ULPs.
    """
    m = np.maximum(np.abs(np.asarray(mag, np.float64)), FLUSH / ULP)
    return np.spacing(m.astype(np.float32)).astype(np.float64)


def tightest(paper: Approx, budget: np.ndarray, pixels: tuple[np.ndarray, np.ndarray]) -> tuple[float, float]:
    """The smallest budget among `pixels` (ys, xs): (absolute, in ULPs of its magnitude)."""
    ys, xs = pixels
    if not len(xs):
        return 0.0, 0.0
    i = int(np.argmin(budget[ys, xs]))
    y, x = ys[i], xs[i]
    mag = np.broadcast_to(paper.mag, budget.shape)[y, x]
    return float(budget[y, x]), float(budget[y, x] / ulp_unit(max(mag, _norm(paper.expected(budget.shape + (
        paper.components,))[y, x].astype(np.float64)))))


def judge(actual: np.ndarray, captured: np.ndarray, paper: Approx, reached: np.ndarray | None = None,
          where: np.ndarray | None = None) -> Verdict:
    """Compare a GPU array with a paper value.

    Args:
        actual: (H, W, C) the GPU's values (row 0 = GL's bottom row).
        captured: (H, W) where the GPU captured a value.
        paper: the paper value, broadcastable to (H, W, C).
        reached: (H, W) int8: 1 the paper says the step runs there, 0 it does not (the
            fragment was discarded before it), 2 either; None: everywhere.
        where: (H, W) bool, the pixels to compare (None: all).

    Returns:
        The Verdict; a pixel fails when its error exceeds its tolerance, or when the GPU
        captured a value where the paper says the step does not run (or none where it does).
    """
    h, w, c = actual.shape
    where = np.ones((h, w), bool) if where is None else where
    reached = np.ones((h, w), np.int8) if reached is None else np.broadcast_to(reached, (h, w))
    expected = paper.expected((h, w, c)).astype(np.float64)
    tol = paper.tolerance((h, w))
    a = actual.astype(np.float64)
    with np.errstate(invalid="ignore"):
        diff = np.abs(a - expected)
    same = (a == expected) | (np.isnan(a) & np.isnan(expected))
    diff = np.where(same, 0.0, np.where(np.isnan(diff), np.inf, diff))
    err = diff.max(axis=-1)
    unit = ulp_unit(np.maximum(np.broadcast_to(paper.mag, (h, w)), _norm(np.nan_to_num(expected))))
    valued = where & (reached == 1) & captured
    undefined = valued & ~np.isfinite(tol)
    compared = valued & ~undefined
    bad = compared & (err > tol)
    mismatch = where & (((reached == 1) & ~captured) | ((reached == 0) & captured))
    failing = bad | mismatch
    ys, xs = np.nonzero(failing)
    verdict = Verdict(passed=not failing.any(), compared=int(compared.sum()),
                      failing=list(zip(xs.tolist(), ys.tolist())), undefined=int(undefined.sum()),
                      reach_mismatch=int(mismatch.sum()))
    if compared.any():
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(compared, np.where(tol > 0, err / tol, np.where(err > 0, np.inf, 0.0)), -1.0)
        y, x = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
        verdict.worst = (int(x), int(y))
        verdict.error_abs, verdict.tolerance_abs = float(err[y, x]), float(tol[y, x])
        verdict.error_ulp = float(err[y, x] / unit[y, x])
        verdict.tolerance_ulp = float(tol[y, x] / unit[y, x])
        verdict.max_error_abs = float(err[compared].max())
        verdict.max_error_ulp = float((err / unit)[compared].max())
    return verdict
