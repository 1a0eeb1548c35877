"""Meshes, tangents and the paper's barycentric interpolation (no GL)."""

from __future__ import annotations

import numpy as np
import pytest

from shaderdbg import BadValue
from shaderdbg.scene.geometry import MESHES, face_tangents, interpolate, mesh, vertex_tangents


@pytest.mark.parametrize("name", MESHES)
def test_meshes_are_well_formed(name):
    """Every mesh has matching attribute arrays, unit normals, indices in range, no degenerate faces."""
    m = mesh(name, detail=4)
    n = m.count
    assert m.positions.shape == (n, 3) and m.normals.shape == (n, 3) and m.uvs.shape == (n, 2)
    assert m.indices.min() >= 0 and m.indices.max() < n
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=-1), 1.0, atol=1e-12)
    p = m.positions[m.indices]
    area = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=-1)
    assert (area > 1e-9).all()


@pytest.mark.parametrize("name", MESHES)
def test_faces_wind_counter_clockwise_seen_from_outside(name):
    """Each face's geometric normal points the same way as its vertices' normals."""
    m = mesh(name, detail=4)
    p = m.positions[m.indices]
    face_n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert ((face_n * m.normals[m.indices].mean(1)).sum(-1) > 0).all()


def test_sphere_is_round_and_detail_counts():
    """Sphere vertices lie at radius 0.8; (rings + 1) × (segments + 1) grow with the detail, less the
    one copy of each pole that no triangle uses; every vertex is used."""
    m = mesh("sphere", detail=50)
    np.testing.assert_allclose(np.linalg.norm(m.positions, axis=-1), 0.8, atol=1e-12)
    assert m.count == 51 * 101 - 2
    assert np.array_equal(np.unique(m.indices), np.arange(m.count))


def test_handout_worked_example_tangent():
    """The handout's triangle V1 (0,20,0) uv (0,0), V2 (20,20,0) uv (1,0), V3 (0,0,0) uv (0,1):
    T points along +x, B along −y (v grows downward here), and the face normal is −z."""
    p = np.array([[0, 20, 0], [20, 20, 0], [0, 0, 0]], np.float64)
    uv = np.array([[0, 0], [1, 0], [0, 1]], np.float64)
    t, b = face_tangents(p, uv, np.array([[0, 1, 2]]))
    # E1 = (20, 0, 0) with Δuv (1, 0); E2 = (0, −20, 0) with Δuv (0, 1): T = E1/1, B = E2/1
    np.testing.assert_array_equal(t[0], [20, 0, 0])
    np.testing.assert_array_equal(b[0], [0, -20, 0])
    n = np.cross(p[1] - p[0], p[2] - p[0])
    assert n[2] < 0 and n[0] == n[1] == 0


def test_degenerate_uvs_give_inf_or_nan_not_zero():
    """The handout's slip (both uv deltas from one vertex): r = 1/0, shown as Inf/NaN."""
    p = np.array([[0, 20, 0], [20, 20, 0], [0, 0, 0]], np.float64)
    uv = np.array([[0, 0], [1, 0], [1, 0]], np.float64)
    t, _ = face_tangents(p, uv, np.array([[0, 1, 2]]))
    assert not np.isfinite(t).all()


def test_vertex_tangents_on_a_plane_are_plus_x_right_handed():
    """On the plane (u along +x, v along +y, normal +z) every tangent is (1, 0, 0) with w = +1."""
    m = mesh("plane", detail=3)
    np.testing.assert_allclose(m.tangents, np.tile([1, 0, 0, 1], (m.count, 1)), atol=1e-12)


def test_vertex_tangents_flip_handedness_with_mirrored_uvs():
    """Mirroring u flips the tangent and makes w = −1."""
    m = mesh("plane", detail=2)
    uv = m.uvs.copy()
    uv[:, 0] = 1 - uv[:, 0]
    t = vertex_tangents(m.positions, m.normals, uv, m.indices)
    np.testing.assert_allclose(t[:, :3], np.tile([-1, 0, 0], (m.count, 1)), atol=1e-12)
    assert (t[:, 3] == -1).all()


def test_sphere_tangents_are_unit_and_orthogonal_to_normals():
    """Averaged tangents are unit length and perpendicular to the normal (Gram-Schmidt)."""
    m = mesh("sphere", detail=8)
    t = m.tangents
    ok = np.isfinite(t).all(-1)
    assert ok.mean() > 0.9          # the poles' fans have no u direction
    np.testing.assert_allclose(np.linalg.norm(t[ok, :3], axis=-1), 1, atol=1e-9)
    np.testing.assert_allclose((t[ok, :3] * m.normals[ok]).sum(-1), 0, atol=1e-9)


def test_interpolation_modes_on_a_triangle():
    """smooth = perspective-correct, noperspective = screen-linear, flat = the last vertex."""
    clip = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [-1, 1, 0, 2]], np.float64)
    clip[2, :2] *= 2                                  # same screen spot, w = 2
    values = np.eye(3)
    smooth, covered = interpolate(clip, np.array([[0, 1, 2]]), values, (8, 8), "smooth")
    linear, _ = interpolate(clip, np.array([[0, 1, 2]]), values, (8, 8), "noperspective")
    flat, _ = interpolate(clip, np.array([[0, 1, 2]]), values, (8, 8), "flat")
    assert covered[0, 0] and not covered[7, 7]
    np.testing.assert_allclose(linear[covered].sum(-1), 1, atol=1e-12)
    np.testing.assert_allclose(smooth[covered].sum(-1), 1, atol=1e-12)
    # the far vertex (w = 2) weighs less once perspective is corrected
    assert (smooth[covered][:, 2] < linear[covered][:, 2]).all()
    assert (flat[covered] == [0, 0, 1]).all()


def test_unknown_mesh_is_a_clear_error():
    """A mesh name that does not exist lists the ones that do."""
    with pytest.raises(BadValue, match="known: triangle, quad"):
        mesh("teapot")
