"""The GLSL operations on paper: each adds the error the 4.60 precision table lets it add, and passes its operands' on."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .approx import FLUSH, SUBTEXEL, ULP, Approx, _norm, _ops, _quiet, _rounding, _spacing, add, lift, mul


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
        pixels: (Ht, Wt, 4) uint8 (or uint16: RGBA16), row 0 the texture's bottom row (t = 0), as GL stores it.
        uv: texture coordinates (H, W, 2).

    Returns:
        The filtered texel (H, W, 4) in [0, 1].
    """
    uv = lift(uv)
    th, tw = pixels.shape[:2]
    levels = 65535.0 if pixels.dtype == np.uint16 else 255.0     # a 16-bit image is an RGBA16 texture
    texels = pixels.astype(np.float64) / levels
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
    filtering = np.where(blended, 1.0 / levels + np.where(fine, 0.0, SUBTEXEL * spread), 0.0)
    moved = uv.err * (tw + th) * spread
    err = _rounding(v, 1.0) + filtering + moved
    return Approx(v, err, _norm(v), uv.ops | {"texture"})


def texture_size(pixels: np.ndarray) -> Approx:
    """textureSize(sampler, 0) as an exact vec2 (the shader converts it to float)."""
    return lift([float(pixels.shape[1]), float(pixels.shape[0])])
