"""The rasterizer on paper: which triangle each pixel gets, and the fragment inputs interpolated with their budgets.

The paper's vertex outputs (per vertex, with their budgets) become per-pixel fragment
inputs by the paper's barycentric interpolation (``geometry.barycentric`` and
``geometry.weights``, what ``geometry.interpolate`` does), with the triangle each pixel
gets chosen as GL does: the nearest wins (the mesh is drawn with a depth test, GL_LESS).
GL does not bound its interpolation's error; ``triangle_budget`` derives one from float32
arithmetic, and a pixel the paper cannot place for certain is kept out of the comparison
(``EITHER``) or given every outcome it may have (the ball that holds them).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...scene.geometry import barycentric, weights
from ..approx import Approx, _rounding
from .registry import EITHER, RAN, SKIPPED

#: one float32 rounding, relative
EPS = 2.0 ** -24
#: roundings of an edge function in a rasterizer's float32 setup and per-pixel evaluation
EDGE_ROUNDINGS = 16
#: a 24-bit depth buffer's step, in NDC units (depth (z + 1)/2 is stored in [0, 1])
DEPTH_STEP = 2.0 ** -23


@dataclass
class TriangleBudget:
    """How far GL's barycentric weights may be from the paper's, for one triangle.

    Attributes:
        position: the weights' error from the corners' positions (a shift the weights share,
            so it scales the corners' differences: the plane-equation form of interpolation).
        rounding: the weights' error from float32 rounding (it scales the corners' magnitudes).
        ratio: w_max / w_min over the corners (perspective-correct weights amplify by ≤ 2·ratio).
        w_error: the largest relative error of a corner's w.
        depth: the bound on the window-space depth (NDC z) at any of its pixels.
        clipped: the triangle crosses the near or far plane (or w ≤ 0): GL clips it, the
            paper does not, so its pixels are undefined on paper.
    """

    position: float
    rounding: float
    ratio: float
    w_error: float
    depth: float
    clipped: bool

    @property
    def linear(self) -> float:
        """The bound on each window-space weight: the coverage test's margin."""
        return self.position + self.rounding


def triangle_budget(clip: np.ndarray, err: np.ndarray, size: tuple[int, int]) -> TriangleBudget:
    """The error GL's interpolation may add, derived from float32 rounding and the corners' error.

    With window coordinates of magnitude at most D (the frame's size, or the corners' if
    larger), the triangle's doubled window area 2A and its longest edge L:

    - the corners' window positions are off by ε_p: gl_Position's error on paper carried
      through the perspective division and the viewport transform (a component may be off by
      err, so x/w by err·(1 + |ndc|)/w, times max(W, H)/2), plus 4 roundings at D;
    - a barycentric weight is an edge function over 2A, λ = (c − b) × (p − b) / 2A. Moving the
      corners by ε_p moves the edge function by at most 3·ε_p·L at a pixel inside the triangle,
      and 2A by as much again: δλ_position = 6·ε_p·L / 2A, the same shift for every output;
    - its float32 evaluation (the setup's differences and products, the per-pixel plane
      evaluation) rounds about EDGE_ROUNDINGS = 16 times at a magnitude of D²:
      δλ_rounding = 16·2^-24·D² / 2A;
    - perspective-correct weights (λ_i/w_i) / Σ(λ_j/w_j) amplify both by at most 2·w_max/w_min
      and shift by twice the corners' relative 1/w error;
    - the depth is off by the corners' NDC z errors, δλ·Σ|z_i| and a 24-bit depth step.

    Args:
        clip: (3, 4) the corners' gl_Position on paper.
        err: (3,) their error bounds (lengths).
        size: (W, H).

    Returns:
        The TriangleBudget.
    """
    w_size, h_size = size
    w = clip[:, 3]
    clipped = bool(np.any(w <= err) or np.any(np.abs(clip[:, 2]) + err >= w))
    safe_w = np.where(w > 0, w, 1.0)
    ndc = clip[:, :3] / safe_w[:, None]
    win = (ndc[:, :2] + 1) * np.array([w_size, h_size]) / 2
    d = max(float(np.max(np.abs(win))), w_size, h_size)
    e1, e2 = win[1] - win[0], win[2] - win[0]
    two_area = abs(e1[0] * e2[1] - e1[1] * e2[0])
    longest = float(np.max(np.linalg.norm(win - np.roll(win, 1, axis=0), axis=-1)))
    spread = err * (1 + np.max(np.abs(ndc), axis=-1)) / safe_w
    eps_p = float(np.max(spread)) * max(w_size, h_size) / 2 + 4 * EPS * d
    if two_area <= 0:
        return TriangleBudget(np.inf, np.inf, np.inf, np.inf, np.inf, clipped)
    position = 6 * eps_p * longest / two_area
    rounding = EDGE_ROUNDINGS * EPS * d * d / two_area
    ratio = float(np.max(np.abs(w)) / np.min(np.abs(safe_w)))
    depth = float(np.max(spread)) + (position + rounding) * float(np.sum(np.abs(ndc[:, 2]))) + DEPTH_STEP + 4 * EPS
    return TriangleBudget(position, rounding, ratio, float(np.max(err / safe_w)), depth, clipped)


@dataclass
class _Triangle:
    corners: np.ndarray        # (3,) vertex indices
    clip: np.ndarray           # (3, 4)
    lam: np.ndarray            # (H, W, 3) window-space barycentric coordinates
    budget: TriangleBudget


class Raster:
    """A mesh rasterized on paper: where each triangle lands, which one each pixel gets.

    Args:
        clip: gl_Position on paper, an Approx (…, N, 4) over the N vertices.
        indices: (M, 3) the triangles, in the order they are drawn.
        size: (W, H).

    Attributes:
        reached: (H, W) RAN where a triangle certainly covers the pixel, SKIPPED where none
            can, EITHER where the pixel centre lies within the budget of an edge and no
            triangle certainly covers it (GL's top-left rule decides; the paper does not).
        candidates: (M, H, W) the triangles whose value a covered pixel may take: those that
            may cover it and are not certainly behind the nearest one that does.
    """

    def __init__(self, clip: Approx, indices: np.ndarray, size: tuple[int, int]):
        w, h = size
        self.size = size
        pos = clip.value.reshape(-1, 4)
        err = np.broadcast_to(clip.err, clip.value.shape[:-1]).reshape(-1)
        self.triangles: list[_Triangle] = []
        inside, maybe, near, far = [], [], [], []
        for tri in np.asarray(indices):
            corners = pos[tri]
            lam = barycentric(corners, size) if np.all(np.isfinite(corners)) else None
            if lam is None:
                continue          # no area in window space: GL draws nothing
            budget = triangle_budget(corners, err[tri], size)
            low = lam.min(-1)
            depth = lam @ (corners[:, 2] / np.where(corners[:, 3] > 0, corners[:, 3], 1.0))
            self.triangles.append(_Triangle(tri, corners, lam, budget))
            inside.append((low > budget.linear) & (not budget.clipped))
            maybe.append(low >= -budget.linear)
            near.append(depth - budget.depth)
            far.append(depth + budget.depth)
        if not self.triangles:
            self.reached = np.full((h, w), SKIPPED, np.int8)
            self.candidates = np.zeros((0, h, w), bool)
            return
        inside, maybe = np.stack(inside), np.stack(maybe)
        near, far = np.stack(near), np.stack(far)
        front = np.where(inside, far, np.inf).min(0)        # the nearest certain fragment, at its farthest
        self.candidates = maybe & (near <= front)
        certain = inside.any(0)
        self.reached = np.where(certain, RAN, np.where(maybe.any(0), EITHER, SKIPPED)).astype(np.int8)

    def interpolate(self, values: Approx, mode: str = "smooth") -> Approx:
        """A vertex output as the fragment stage receives it, with its budget.

        Args:
            values: per vertex, an Approx (…, N, C) (the paper's vertex output).
            mode: "smooth", "noperspective" or "flat" (the last vertex provokes).

        Returns:
            An Approx (H, W, C): where the pixel may take several triangles' values, the
            ball that holds them; 0 (budget 0) where no triangle covers it.
        """
        w, h = self.size
        v = values.value.reshape(-1, values.components)
        e = np.broadcast_to(values.err, values.value.shape[:-1]).reshape(-1)
        parts = []
        for k, t in enumerate(self.triangles):
            mine = self.candidates[k]
            if not mine.any():
                continue
            corners = v[t.corners]
            if mode == "flat":
                value = np.broadcast_to(corners[2], (h, w, v.shape[1]))
                err = np.full((h, w), e[t.corners[2]])
            else:
                wts = weights(t.lam, t.clip, mode)
                value = wts @ corners
                err = np.abs(wts) @ e[t.corners] + _interpolation_error(t.budget, corners, mode) + _rounding(value, 2.0)
            if t.budget.clipped:
                err = np.full((h, w), np.inf)
            parts.append((mine, value, err))
        lo = np.full((h, w, v.shape[1]), np.inf)
        hi = np.full((h, w, v.shape[1]), -np.inf)
        for mine, value, _ in parts:
            lo = np.where(mine[..., None], np.minimum(lo, value), lo)
            hi = np.where(mine[..., None], np.maximum(hi, value), hi)
        covered = np.isfinite(lo).all(-1)
        with np.errstate(invalid="ignore"):
            centre = np.where(covered[..., None], (lo + hi) / 2, 0.0)
        radius = np.zeros((h, w))
        for mine, value, err in parts:
            reach = np.linalg.norm(value - centre, axis=-1) + err
            radius = np.where(mine, np.maximum(radius, reach), radius)
        return Approx(centre, radius)


def _interpolation_error(b: TriangleBudget, corners: np.ndarray, mode: str) -> float:
    """What interpolating these corner values may add (``triangle_budget``): the weights' shared
    shift times the corners' differences, their rounding times the corners' magnitudes."""
    differences = float(np.sum(np.linalg.norm(corners - corners[2], axis=-1)))
    magnitudes = float(np.sum(np.linalg.norm(corners, axis=-1)))
    if mode == "smooth":
        return ((2 * b.ratio * b.position + 2 * b.w_error) * differences
                + (2 * b.ratio * b.rounding + 4 * EPS) * magnitudes)
    return b.position * differences + b.rounding * magnitudes
