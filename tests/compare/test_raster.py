"""The rasterizer on paper (no GL): coverage, the nearest triangle, interpolation as geometry.interpolate does it, budgets."""

from __future__ import annotations

import numpy as np
import pytest

from shaderdbg.compare.approx import Approx, exact
from shaderdbg.compare.paper.raster import EPS, Raster, triangle_budget
from shaderdbg.compare.paper.registry import EITHER, RAN, SKIPPED
from shaderdbg.scene.geometry import interpolate, mesh


def per_vertex(values) -> Approx:
    """Per-vertex values (N, C) as the vertex paper holds them, (1, N, C), exact."""
    return exact(np.asarray(values, np.float64)[None])


def clip_of(positions, w=None) -> np.ndarray:
    """Clip positions (x·w, y·w, z·w, w) for window-space points (x, y, z)."""
    p = np.asarray(positions, np.float64)
    w = np.ones(len(p)) if w is None else np.asarray(w, np.float64)
    return np.concatenate([p * w[:, None], w[:, None]], -1)


@pytest.mark.parametrize("mode", ["smooth", "noperspective", "flat"])
def test_values_are_geometry_interpolates_where_a_triangle_certainly_covers(mode):
    """On a plane of 8 triangles (16×12 frame: no pixel centre on an edge), the raster's values are
    geometry.interpolate's at every pixel, and every pixel is certainly covered."""
    m = mesh("plane", 2)
    w = np.linspace(1.0, 2.0, m.count)                 # perspective: smooth and noperspective differ
    clip = clip_of(m.positions, w)
    colours = np.stack([np.arange(m.count), np.arange(m.count) ** 2], -1).astype(np.float64)
    r = Raster(exact(clip[None]), m.indices, (16, 12))
    got = r.interpolate(per_vertex(colours), mode)
    want, covered = interpolate(clip, m.indices, colours, (16, 12), mode)
    assert covered.all() and (r.reached == RAN).all()
    np.testing.assert_allclose(got.value, want, rtol=1e-12, atol=1e-12)
    if mode == "flat":      # the provoking vertex's value, exactly: flat adds no error
        assert (got.err == 0).all()
    else:
        assert (got.err > 0).all()


def test_pixels_on_an_edge_and_outside():
    """A triangle over the lower-left half of a square frame: centres on its hypotenuse are GL's choice
    (EITHER), those beyond it are not drawn (SKIPPED)."""
    m = mesh("triangle")
    r = Raster(exact(clip_of(m.positions)[None]), m.indices, (8, 8))
    ys, xs = np.mgrid[0:8, 0:8]
    on_edge = xs + ys == 7           # centres (x + 0.5) + (y + 0.5) = 8: the hypotenuse
    np.testing.assert_array_equal(r.reached == EITHER, on_edge)
    np.testing.assert_array_equal(r.reached == RAN, xs + ys < 7)
    np.testing.assert_array_equal(r.reached == SKIPPED, xs + ys > 7)


def test_the_nearest_triangle_wins_as_with_a_depth_test():
    """Two triangles over the same pixels, the nearer drawn first: geometry.interpolate (no depth test)
    gives the later one's value, the raster (GL_LESS) the nearer one's."""
    corners = [[-1, -1, 0], [1, -1, 0], [-1, 1, 0]]
    near = clip_of(np.array(corners) + [0, 0, -0.5])
    far = clip_of(np.array(corners) + [0, 0, 0.5])
    clip = np.concatenate([near, far])
    indices = np.array([[0, 1, 2], [3, 4, 5]])
    values = np.repeat([[1.0], [2.0]], 3, axis=0)      # the near triangle 1, the far one 2
    r = Raster(exact(clip[None]), indices, (8, 8))
    got = r.interpolate(per_vertex(values), "smooth")
    last_wins, _ = interpolate(clip, indices, values, (8, 8), "smooth")
    inside = r.reached == RAN
    assert inside.any() and (got.value[inside] == 1.0).all() and (last_wins[inside] == 2.0).all()


def test_an_overlap_within_the_depth_budget_keeps_both_outcomes():
    """Coplanar overlapping triangles: either may win, so the paper's value is the ball holding both."""
    corners = clip_of([[-1, -1, 0], [1, -1, 0], [-1, 1, 0]])
    clip = np.concatenate([corners, corners])
    values = np.repeat([[1.0], [3.0]], 3, axis=0)
    r = Raster(exact(clip[None]), np.array([[0, 1, 2], [3, 4, 5]]), (8, 8))
    got = r.interpolate(per_vertex(values), "flat")
    inside = r.reached == RAN
    assert (got.value[inside] == 2.0).all() and (got.err[inside] == 1.0).all()


def test_the_budget_grows_for_thin_triangles_and_uncertain_corners():
    """δλ ∝ 1/2A: halving the area doubles the rounding part; a corner's error adds a position part."""
    big = triangle_budget(clip_of([[-1, -1, 0], [1, -1, 0], [-1, 1, 0]]), np.zeros(3), (16, 16))
    thin = triangle_budget(clip_of([[-1, -1, 0], [1, -1, 0], [-1, 0, 0]]), np.zeros(3), (16, 16))
    assert thin.rounding == pytest.approx(2 * big.rounding)
    assert big.position == pytest.approx(6 * 4 * EPS * 16 * np.hypot(16, 16) / 256)   # ε_p: 4 roundings at D
    moved = triangle_budget(clip_of([[-1, -1, 0], [1, -1, 0], [-1, 1, 0]]), np.full(3, 1e-6), (16, 16))
    assert moved.position > big.position and not moved.clipped
    behind = triangle_budget(clip_of([[-1, -1, 0], [1, -1, 0], [-1, 1, 1.5]]), np.zeros(3), (16, 16))
    assert behind.clipped            # beyond the far plane: GL clips it, the paper does not
