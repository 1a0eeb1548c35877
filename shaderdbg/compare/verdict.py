"""Verdicts: GPU values judged against the paper's budgets, pixel by pixel, in ULPs and absolute terms."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .approx import FLUSH, ULP, Approx, _norm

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
    err, unit, tol = pixel_errors(actual, paper)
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


def pixel_errors(actual: np.ndarray, paper: Approx) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each pixel's error against the paper, as ``judge`` weighs it.

    Args:
        actual: (H, W, C) the GPU's values.
        paper: the paper value, broadcastable to (H, W, C).

    Returns:
        (H, W) arrays: the absolute error (the largest component's; a NaN where the paper has a number
        is infinite), one ULP of the operands' magnitude (the error in ULPs is err / unit), the tolerance.
    """
    h, w, c = actual.shape
    expected = paper.expected((h, w, c)).astype(np.float64)
    a = actual.astype(np.float64)
    with np.errstate(invalid="ignore"):
        diff = np.abs(a - expected)
    same = (a == expected) | (np.isnan(a) & np.isnan(expected))
    diff = np.where(same, 0.0, np.where(np.isnan(diff), np.inf, diff))
    unit = ulp_unit(np.maximum(np.broadcast_to(paper.mag, (h, w)), _norm(np.nan_to_num(expected))))
    return diff.max(axis=-1), unit, paper.tolerance((h, w))


def ulp_distance(actual: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """How many float32 values lie between actual and expected (0 when equal; inf for NaN vs number).

    Args:
        actual, expected: arrays of the same shape.

    Returns:
        float64 array of ULP distances, exact (computed on the ordered bit patterns).
    """
    a = np.atleast_1d(np.asarray(actual, np.float32))
    e = np.atleast_1d(np.asarray(expected, np.float32))
    ordered = [np.where(x.view(np.int32) < 0, np.int64(-0x80000000) - x.view(np.int32), x.view(np.int32))
               .astype(np.int64) for x in (a, e)]
    dist = np.abs(ordered[0] - ordered[1]).astype(np.float64)
    nan_a, nan_e = np.isnan(a), np.isnan(e)
    dist[nan_a != nan_e] = np.inf
    dist[nan_a & nan_e] = 0
    return dist.reshape(np.broadcast(np.asarray(actual), np.asarray(expected)).shape)
