"""The mesh's tangents (geometry.py) against the lab's on paper (paper/tangent.py): what each promises, where they agree.

- geometry.face_tangents gives the uv derivatives: T = ∂P/∂u, B = ∂P/∂v (E = T·Δu + B·Δv
  for both edges), as the handout's per-triangle formula (``generatTangent``, corrected)
  gives T.
- The lab's face tangent takes T along one edge (E21.xyz / E21.u, or E31's): ∂P/∂u only
  where that edge has no v change; N from the winding; B = T × N. That B is a unit vector
  at right angles to T and N, and where the uv mapping is orthogonal it is −sign(det) times
  the uv bitangent: the opposite of it for the usual, counter-clockwise mapping.
- geometry.vertex_tangents averages T per vertex with its handedness w, so that the vertex
  stages' B = cross(N, T)·w runs along ∂P/∂v: the lab's B reversed where both apply.
"""

from __future__ import annotations

import numpy as np
import pytest

from shaderdbg.compare.paper.tangent import Vertex, face_tangent, parse_vertex, triangle_tangent
from shaderdbg.scene.geometry import MESHES, face_tangents, mesh

# hand-worked: (corners as x,y,z:u,v; T = ∂P/∂u; B = ∂P/∂v; whether the lab's edge shortcut is exact)
TRIANGLES = [
    # the handout's: E21 = (20, 0, 0) with Δuv (1, 0), E31 = (0, −20, 0) with Δuv (0, 1)
    (("0,20,0:0,0", "20,20,0:1,0", "0,0,0:0,1"), (20, 0, 0), (0, -20, 0), True),
    # a skewed mapping: E21 = (4, 0, 0) Δuv (1, 0), E31 = (1, 2, 0) Δuv (0.25, 1): B = E31 − 0.25·E21
    (("0,0,0:0,0", "4,0,0:1,0", "1,2,0:0.25,1"), (4, 0, 0), (0, 2, 0), True),
    # E21 = (2, 2, 0) climbs in v too (Δuv (1, 1)): T = E21 − E31 = (2, 0, 0), not along E21
    (("0,0,0:0,0", "2,2,0:1,1", "0,2,0:0,1"), (2, 0, 0), (0, 2, 0), False),
]


def _arrays(corners):
    vs = [parse_vertex(c) for c in corners]
    return vs, np.array([v.position for v in vs]), np.array([v.uv for v in vs])


@pytest.mark.parametrize("corners, t, b, shortcut", TRIANGLES, ids=["handout", "skewed", "climbing"])
def test_hand_worked_triangles(corners, t, b, shortcut):
    """face_tangents gives ∂P/∂u and ∂P/∂v as worked by hand; generatTangent (corrected) the same T;
    the lab's T is that direction exactly when its edge has no v change."""
    vs, p, uv = _arrays(corners)
    got_t, got_b = face_tangents(p, uv, np.array([[0, 1, 2]]))
    np.testing.assert_array_equal(got_t[0], t)
    np.testing.assert_array_equal(got_b[0], b)
    np.testing.assert_array_equal(triangle_tangent(*vs).tangent, np.float32(t))
    lab = face_tangent(*vs)
    unit_t = np.asarray(t, float) / np.linalg.norm(t)
    assert np.allclose(lab.t, unit_t) == shortcut
    if not shortcut:      # the lab's T runs along E21 instead
        np.testing.assert_allclose(lab.t, lab.e21[0] / np.linalg.norm(lab.e21[0]))


@pytest.mark.parametrize("corners, t, b, shortcut", TRIANGLES, ids=["handout", "skewed", "climbing"])
def test_the_labs_bitangent_is_t_cross_n(corners, t, b, shortcut):
    """The lab's B = T × N: unit, at right angles to T and N (M_wt's rows orthonormal); with the
    uv mapping orthogonal it is −sign(det) times the uv bitangent ∂P/∂v."""
    vs, p, uv = _arrays(corners)
    lab = face_tangent(*vs)
    np.testing.assert_allclose(lab.m_wt @ lab.m_wt.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(lab.b, np.cross(lab.t, lab.n), atol=0)
    d1, d2 = uv[1] - uv[0], uv[2] - uv[0]
    det = d1[0] * d2[1] - d2[0] * d1[1]
    if shortcut and np.dot(t, b) == 0:
        np.testing.assert_allclose(lab.b, -np.sign(det) * np.asarray(b, float) / np.linalg.norm(b), atol=1e-12)


@pytest.mark.parametrize("name", MESHES)
def test_on_the_bundled_meshes(name):
    """Every face of every mesh: the uv derivatives rebuild both edges; generatTangent's T is face_tangents'
    (float32 against float64); the lab's N is the face's winding, along the vertex normals; where the lab's
    shortcut applies (some faces of the flat meshes) its T is face_tangents' direction."""
    m = mesh(name, 4)
    t, b = face_tangents(m.positions, m.uvs, m.indices)
    shortcut = 0
    for k, tri in enumerate(m.indices):
        vs = [Vertex(m.positions[i], m.uvs[i]) for i in tri]
        p, uv = m.positions[tri], m.uvs[tri]
        for j in (1, 2):
            d = uv[j] - uv[0]
            np.testing.assert_allclose(t[k] * d[0] + b[k] * d[1], p[j] - p[0], atol=1e-12)
        np.testing.assert_allclose(triangle_tangent(*vs).tangent, t[k], rtol=1e-5, atol=1e-6)
        lab = face_tangent(*vs)
        assert np.dot(lab.n, m.normals[tri].mean(0)) > 0.85
        edge = lab.e21 if lab.edge == "E21" else lab.e31
        if edge[1][1] == 0:
            shortcut += 1
            np.testing.assert_allclose(lab.t, t[k] / np.linalg.norm(t[k]), atol=1e-12)
    assert shortcut > 0 or name == "sphere"      # a sphere's edges all climb in v


@pytest.mark.parametrize("name", MESHES)
def test_vertex_tangents_and_the_vertex_stages_bitangent(name):
    """vertex_tangents at every vertex a triangle uses: unit, at right angles to the normal, w = ±1, and
    cross(N, T)·w (the vertex stages' B) along every adjacent face's ∂P/∂v; on the flat meshes, the lab's
    B = T × N reversed. (The sphere's two pole corners that no triangle uses have no tangent: NaN.)"""
    m = mesh(name, 4)
    used = np.unique(m.indices)
    tv = m.tangents[used]
    normals = m.normals[used]
    np.testing.assert_allclose(np.linalg.norm(tv[:, :3], axis=-1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.sum(tv[:, :3] * normals, axis=-1), 0.0, atol=1e-12)
    assert set(np.unique(tv[:, 3])) <= {-1.0, 1.0}
    stage_b = np.full((m.count, 3), np.nan)
    stage_b[used] = np.cross(normals, tv[:, :3]) * tv[:, 3:]
    _, b = face_tangents(m.positions, m.uvs, m.indices)
    for k, tri in enumerate(m.indices):
        assert (stage_b[tri] @ b[k] > 0).all()
        if name != "sphere":
            lab = face_tangent(*(Vertex(m.positions[i], m.uvs[i]) for i in tri))
            if lab.notes == [] and abs(np.dot(lab.t, m.tangents[tri[0], :3])) > 1 - 1e-12:
                np.testing.assert_allclose(stage_b[tri], np.tile(-lab.b, (3, 1)), atol=1e-12)
