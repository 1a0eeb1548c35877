"""A wrong constant found by fitting it: a student's value as the paper's formula with other coefficients.

Two formulas a lab's shaders write with constants:

- a weighted sum of another step's components (grayscale: ``dot(texel.rgb, vec3(0.299, 0.587,
  0.114))``): the weights are fitted by least squares, the student's values and the paper's
  alike, over every probe pixel;
- a power of another step (a specular exponent: ``pow(n_dot_h, u_shininess)``): the exponent is
  fitted per probe scene as the median of log(value) / log(base).

A fit names the mistake when it reproduces both the student's values and the paper's (loosely,
as ``diagnose.LOOSE``) and the coefficients differ.

    weighted_sum(a, p, {"texel": x}, close)       # ('texel', [0.333, 0.333, 0.333, 0], [0.299, 0.587, 0.114, 0])
"""

from __future__ import annotations

from typing import Callable

import numpy as np

#: how near 0 or 1 a base may come to be fitted (log(base) is too small to divide by)
EDGE = 1e-3


def weighted_sum(a: np.ndarray, p: np.ndarray, steps: dict[str, np.ndarray],
                 close: Callable[[np.ndarray, np.ndarray], bool]) -> tuple[str, np.ndarray, np.ndarray] | None:
    """The step whose components, weighted, give both a student's scalar and the paper's, by other weights.

    Args:
        a, p: (N, 1) the student's values and the paper's, at the same rows.
        steps: other paper steps' values at those rows, (N, C) each (C > 1).
        close: whether two arrays agree loosely.

    Returns:
        (step, the student's weights, the paper's), or None.
    """
    if a.shape[-1] != 1 or len(a) < 4:
        return None
    for name, x in steps.items():
        if x.shape[-1] < 2 or not np.isfinite(x).all() or np.linalg.matrix_rank(x) < x.shape[-1]:
            continue
        wp = np.linalg.lstsq(x, p, rcond=None)[0]
        if not close(x @ wp, p):
            continue
        wa = np.linalg.lstsq(x, a, rcond=None)[0]
        if close(x @ wa, a) and not np.allclose(wa, wp, atol=1e-3):
            return name, wa[:, 0], wp[:, 0]
    return None


def exponent(a: np.ndarray, p: np.ndarray, probes: list[str], steps: dict[str, np.ndarray],
             close: Callable[[np.ndarray, np.ndarray], bool]) -> tuple[str, dict, dict] | None:
    """The step that, raised to a power, gives a student's scalar and the paper's, by other exponents.

    Args:
        a, p: (N, 1) the student's values and the paper's; probes: each row's probe scene.
        steps: other paper steps' scalar values at those rows, (N, 1) each.
        close: whether two arrays agree loosely.

    Returns:
        (step, {probe: the student's exponent}, {probe: the paper's}), or None.
    """
    if a.shape[-1] != 1:
        return None
    where = np.asarray(probes)
    for name, b in steps.items():
        if b.shape[-1] != 1:
            continue
        rows = ((b > EDGE) & (b < 1 - EDGE) & (p > 1e-6) & (a > 1e-30))[:, 0]
        if rows.sum() < 2:
            continue
        mine, theirs = {}, {}
        for probe in dict.fromkeys(where[rows]):
            r = rows & (where == probe)
            logb = np.log(b[r])
            k_a, k_p = float(np.median(np.log(a[r]) / logb)), float(np.median(np.log(p[r]) / logb))
            if not (close(b[r] ** k_a, a[r]) and close(b[r] ** k_p, p[r])):
                break
            mine[probe], theirs[probe] = k_a, k_p
        else:
            if mine and any(abs(mine[q] - theirs[q]) > 1e-3 * abs(theirs[q]) for q in mine):
                return name, mine, theirs
    return None


def by_value(exponents: dict[str, float]) -> str:
    """Probe scenes grouped by exponent: `32 in 'default', 'behind'; 8 in 'shininess_8'`."""
    groups: dict[str, list[str]] = {}
    for probe, k in exponents.items():
        groups.setdefault(f"{k:.4g}", []).append(f"'{probe}'")
    return "; ".join(f"{k} in {', '.join(ps)}" for k, ps in groups.items())
