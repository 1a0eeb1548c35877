"""The figure of a failed assertion: the actual values, the expected ones and the error, with the
failing pixels framed (``testing`` writes it where a test fails)."""

from __future__ import annotations

import numpy as np

from ..compare.verdict import ulp_distance
from ..pipeline.results import Inspection
from .axes import axis_labels

__all__ = ["failure_figure"]


def failure_figure(insp: Inspection, expected: np.ndarray, tol, failing: np.ndarray):
    """One figure of a failed comparison: a row of actual, one of expected (one colour scale per
    component, shared by both), one of the error in the verdict's unit with the failing pixels framed.

    Args:
        insp: the inspection; expected: (H, W, C); tol: the tolerance it failed (``testing.Tolerance``:
            its ``ulps`` and its text);
        failing: bool (H, W), the pixels that failed.

    Returns:
        A Pillow image (``info["panels"]``: actual's panels, then expected's, then the error's).
    """
    from .heatmap import heatmap  # Pillow only when an assertion fails
    names = [n or insp.gtype.name for n in insp.gtype.component_names()]
    c = len(names)
    actual = insp.values.astype(np.float64)
    expected = np.broadcast_to(expected, actual.shape).astype(np.float64)
    in_ulp = tol.ulps is not None and insp.gtype.kind == "float"
    with np.errstate(invalid="ignore"):
        error = ulp_distance(actual, expected) if in_ulp else np.abs(actual - expected)
    error = np.where(insp.frame.captured[..., None], error, np.nan)
    unit = "ULP" if in_ulp else "absolute"
    shared = []
    for k in range(c):
        both = np.concatenate([actual[..., k][insp.frame.captured], expected[..., k].ravel()])
        both = both[np.isfinite(both)]
        shared.append((float(both.min()), float(both.max())) if both.size else None)
    marked = np.zeros(actual.shape[:2] + (3 * c,), bool)
    marked[..., 2 * c:] = failing[..., None]
    return heatmap(np.concatenate([actual, expected, error], -1), insp.states,
                   title=f"{insp.variable} ({insp.gtype.name}) in {insp.shader}: not equal to tolerance ({tol})",
                   component_names=[f"{row} {n}" for row in ("actual", "expected") for n in names]
                   + [f"error {n} ({unit})" for n in names],
                   limits=shared + shared + [None] * c, columns=c, marked=marked, captured=insp.frame.captured,
                   axes=axis_labels(insp), notes=[f"rows: actual, expected (one colour scale per component, shared), error in {unit} "
                          f"(failing pixels framed red)"])
