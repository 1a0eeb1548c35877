"""A mesh is drawn as its triangles, each taking its last (provoking) vertex's flat value; a vertex stage that
reads gl_VertexID still sees the mesh's own vertex numbers (the triangles are drawn unindexed only where
nothing can tell)."""

from __future__ import annotations

import numpy as np

#: the vertex's own number and x, handed on flat (the mesh "plane" at detail 2: 3x3 vertices numbered row by
#: row from the bottom left, vertex k at x = k % 3 - 1)
VERT = """#version 330 core
in vec3 a_position;
flat out float v_id;
flat out float v_x;
void main() {
    v_id = float(gl_VertexID);
    v_x = a_position.x;
    gl_Position = vec4(a_position.xy, 0.0, 1.0);
}
"""
FRAG = """#version 330 core
flat in float v_id;
flat in float v_x;
out vec4 c;
void main() {
    float id = v_id;
    float x = v_x;
    c = vec4(id, x, 0.0, 1.0);
}
"""


def test_flat_values_come_from_each_triangles_last_vertex(gl, shader_file):
    vert, frag = shader_file(VERT, "ids.vert"), shader_file(FRAG, "ids.frag")
    ids = gl.inspect(frag, "id", vert=vert, mesh="plane", detail=2, size="16x12")
    xs = gl.inspect(frag, "x", vert=vert, mesh="plane", detail=2, size="16x12")
    indices = np.asarray([[0, 1, 4], [1, 2, 5], [3, 4, 7], [4, 5, 8], [0, 4, 3], [1, 5, 4], [3, 7, 6], [4, 8, 7]])
    # every pixel holds one of the triangles' provoking vertex numbers: the indexed mesh's, not 2, 5, 8, …
    # (the corners' places in an unindexed copy)
    assert set(ids.values[..., 0].ravel().tolist()) <= {float(t[-1]) for t in indices}
    # and the x each of those vertices has (vertex k sits at x = k % 3 - 1)
    np.testing.assert_array_equal(xs.values[..., 0], ids.values[..., 0] % 3 - 1)
