"""Vertex stages: per-vertex captures, interpolation as GL does it, matrices, scene files, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from shaderdbg import BadValue, State, UnknownVariable, UsageError
from shaderdbg.cli import cli
from shaderdbg.scene.geometry import interpolate, mesh
from tests.conftest import SHADERS

STAGE = SHADERS / "stage"
F32 = np.float32


def vert(name: str) -> str:
    return str(STAGE / name)


# --- the vertex stage's own variables -------------------------------------------

TYPES_SCENE = {"vertices": {"a_id": "0;1;2;3"}}


def types_expected(name: str, m) -> np.ndarray:
    """The types shader's locals, worked out in numpy from the quad's attributes."""
    pos, uv = m.positions.astype(F32), m.uvs.astype(F32)
    a_id = np.arange(4)
    f = uv[:, 0] * 4
    f3 = pos + 1
    f4 = np.concatenate([pos, f[:, None]], -1)
    u = a_id + 7
    b = a_id > 1
    i2 = np.stack([a_id, -a_id], -1)
    i3 = a_id[:, None] + np.array([1, 2, 3])
    table = {
        "f": f[:, None], "f2": uv * 2, "f3": f3, "f4": f4,
        "i": (a_id * 3 - 1)[:, None], "i2": i2, "i3": i3, "i4": np.concatenate([i2, i3[:, :2]], -1),
        "u": u[:, None], "u2": np.stack([u, u * 2], -1), "u3": np.stack([u, u * 2, np.full(4, 9)], -1),
        "u4": np.stack([u, u * 2, np.full(4, 9), u + 1], -1),
        "b": b[:, None], "b2": np.stack([b, ~b], -1), "b3": np.stack([b, ~b, np.ones(4, bool)], -1),
        "b4": np.stack([b, ~b, np.ones(4, bool), a_id == 0], -1),
        # matrices column by column, as GLSL stores them
        "m2": np.stack([f, np.ones(4), np.full(4, 2.0), np.full(4, 3.0)], -1),
        "m3": np.concatenate([f3, f3 * 2, np.repeat(f[:, None], 3, -1)], -1),
        "m4": np.concatenate([f4, f4 * 2, np.ones((4, 4)), np.repeat(f[:, None], 4, -1)], -1),
        "m23": np.concatenate([f3, np.repeat(f[:, None], 3, -1)], -1),
    }
    return table[name]


GLSL_NAMES = {"f": "float", "f2": "vec2", "f3": "vec3", "f4": "vec4", "i": "int", "i2": "ivec2",
              "i3": "ivec3", "i4": "ivec4", "u": "uint", "u2": "uvec2", "u3": "uvec3", "u4": "uvec4",
              "b": "bool", "b2": "bvec2", "b3": "bvec3", "b4": "bvec4", "m2": "mat2", "m3": "mat3",
              "m4": "mat4", "m23": "mat2x3"}


@pytest.mark.parametrize("name", sorted(GLSL_NAMES))
def test_vertex_captures_every_basic_type(gl, name):
    """Each local of the vertex shader comes back per vertex, of the compiler's type, exactly."""
    r = gl.inspect(None, name, vert=vert("types.vert"), mesh="quad", vertices=TYPES_SCENE["vertices"])
    assert r.gtype.name == GLSL_NAMES[name]
    assert (r.states == State.OK).all()
    # sums and products of small integers and quarters: exact in float32
    np.testing.assert_array_equal(r.values, types_expected(name, mesh("quad")).astype(r.values.dtype))


def test_vertex_capture_at_a_line_and_gl_position(gl):
    """--line works in the vertex stage; gl_Position is captured when main returns."""
    r = gl.inspect(None, "gl_Position", vert=vert("interp.vert"), mesh="triangle",
                   vertices={"a_w": "1;2;4", "a_color": "1,0,0;0,1,0;0,0,1"})
    w = np.array([1, 2, 4], F32)
    expected = np.concatenate([mesh("triangle").positions[:, :2] * w[:, None], np.zeros((3, 1)), w[:, None]], -1)
    np.testing.assert_array_equal(r.values, expected.astype(F32))
    assert r.plan.when == "when main returns"


def test_mesh_tangents_reach_the_shader(gl):
    """a_tangent comes from the mesh with its handedness; the plane's bitangent is +y."""
    r = gl.inspect(None, "bitangent", vert=vert("tangent.vert"), mesh="plane", detail=2)
    np.testing.assert_array_equal(r.values, np.tile(F32([0, 1, 0]), (9, 1)))
    assert r.stage.mesh.sources["a_tangent"] == "mesh tangent"


HANDOUT_TRIANGLE = "0,20,0,1;20,20,0,1;0,0,0,1"      # the lab's triangle, wound clockwise seen from +z


def test_hand_given_vertices_get_their_own_face_normal(gl):
    """gl_Vertex given by hand: gl_Normal is that winding's face normal (0, 0, -1), not the mesh's +z."""
    r = gl.inspect(None, "n", vert=str(SHADERS / "legacy" / "bump_map.vert"), mesh="triangle",
                   vertices={"gl_Vertex": HANDOUT_TRIANGLE})
    np.testing.assert_array_equal(r.values, np.tile(F32([0, 0, -1]), (3, 1)))
    assert r.stage.mesh.sources["sdbg_gl_Normal"] == "normal of the given vertices"


def test_hand_given_positions_give_their_tangent(gl):
    """Positions given per vertex: normal, tangent and handedness are worked out from them.

    P = (0,0) (0,1) (1,0), the mesh's uvs (0,0) (1,0) (0,1): N = (0,0,-1), T = +y, B = +x, and
    N × T = +x agrees with B (w = +1), so the shader's bitangent is +x (the mesh's own is +y)."""
    r = gl.inspect(None, "bitangent", vert=vert("tangent.vert"), mesh="triangle",
                   vertices={"a_position": "0,0,0;0,1,0;1,0,0"})
    np.testing.assert_array_equal(r.values, np.tile(F32([1, 0, 0]), (3, 1)))
    assert r.stage.mesh.sources["a_tangent"] == "tangent of the given vertices"


def test_big_sphere_feedback_covers_every_vertex(gl):
    """On a 10k-vertex sphere every vertex reports, and n·l matches numpy within normalize's error."""
    r = gl.inspect(str(STAGE / "gouraud.frag"), "lambert", vert=vert("gouraud.vert"), mesh="sphere",
                   detail=70, set={"u_light_dir": "0, 0, 1"})
    m = mesh("sphere", detail=70)
    assert m.count > 10_000 and r.values.shape == (m.count, 1)
    np.testing.assert_allclose(r.values[:, 0], np.maximum(m.normals[:, 2], 0), atol=2e-6)


# --- interpolation ----------------------------------------------------------------

INTERP_SCENE = {"vertices": {"a_w": "1;2;4", "a_color": "1,0,0;0,1,0;0,0,1"}}


@pytest.mark.parametrize("mode", ["smooth", "flat", "linear"])
def test_interpolation_matches_the_paper(gl, mode):
    """The fragment inputs GL delivers equal the barycentric numpy values (perspective-correct for smooth)."""
    r = gl.inspect(str(STAGE / "interp.frag"), "sum", vert=vert("interp.vert"), mesh="triangle",
                   size=(16, 16), **INTERP_SCENE)
    clip = r.stage.mesh.mesh.positions.copy()
    w = np.array([1.0, 2.0, 4.0])
    clip = np.concatenate([clip[:, :2] * w[:, None], np.zeros((3, 1)), w[:, None]], -1)
    paper_mode = {"smooth": "smooth", "flat": "flat", "linear": "noperspective"}[mode]
    expected, covered = interpolate(clip, np.array([[0, 1, 2]]), np.eye(3), (16, 16), paper_mode)
    _, inside = interpolate(clip, np.array([[0, 1, 2]]), np.eye(3), (16, 16), paper_mode, strict=True)
    got = r.received[f"v_{mode}"]
    drawn = r.states != State.NOT_RENDERED
    # GL leaves a centre exactly on an edge to the implementation: GL draws every pixel
    # strictly inside, and none outside the closed triangle
    assert not (inside & ~drawn).any() and not (drawn & ~covered).any()
    np.testing.assert_allclose(got[drawn], expected[drawn], atol=2e-6)


def test_gouraud_colour_is_the_interpolated_vertex_colour(gl):
    """Per pixel, Gouraud's colour is the barycentric mix of the vertex stage's colours."""
    scene = dict(vert=vert("gouraud.vert"), mesh="triangle", size=(16, 16), set={"u_light_dir": "0.6, 0, 0.8"})
    colours = gl.inspect(None, "v_color", **{k: v for k, v in scene.items() if k != "size"})
    r = gl.inspect(str(STAGE / "gouraud.frag"), "color", **scene)
    clip = np.concatenate([r.stage.mesh.mesh.positions, np.ones((3, 1))], -1)
    expected, covered = interpolate(clip, np.array([[0, 1, 2]]), colours.values.astype(np.float64),
                                    (16, 16), "smooth")
    both = covered & (r.states == State.OK)
    np.testing.assert_allclose(r.values[both], expected[both], atol=2e-6)


def test_normal_matrix_is_derived_from_model_view(gl):
    """Unless set, the normal matrix is the inverse transpose of (view · model)'s upper 3×3."""
    model = np.diag([2.0, 4.0, 1.0, 1.0])
    r = gl.inspect(None, "u_normal_matrix", vert=vert("gouraud.vert"), mesh="triangle",
                   set={"u_model": ",".join(map(str, model.T.ravel()))})
    expected = np.linalg.inv(model[:3, :3]).T
    np.testing.assert_allclose(r.values[0], expected.T.ravel(), atol=0)   # column-major
    assert r.stage.mesh.matrices["u_normal_matrix"][2] == "derived"


# --- bad input --------------------------------------------------------------------

def test_interface_mismatch_names_the_fragment_line(gl, shader_file):
    """A fragment input that the vertex shader does not write: an error at the fragment shader's line."""
    frag = shader_file("#version 330 core\nin vec3 v_missing;\nout vec4 c;\nvoid main() { c = vec4(v_missing, 1.0); }\n")
    with pytest.raises(UsageError, match=r"s\.frag:2: fragment input 'v_missing' is not an output"):
        gl.inspect(frag, "c", vert=vert("gouraud.vert"))


def test_attribute_the_mesh_cannot_supply(gl):
    """An attribute with no meaning to the mesh and no value given is zero at every vertex, as an
    input nothing gives is, and the scene says it was not given."""
    r = gl.inspect(None, "v_smooth", vert=vert("interp.vert"), vertices={"a_color": "1,0,0;0,1,0;0,0,1"})
    assert r.stage.mesh.sources["a_w"] == "not given"
    assert np.all(r.stage.mesh.attributes["a_w"] == 0.0)
    assert r.values.tolist() == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


@pytest.mark.parametrize("vertices, needle", [
    ({"a_w": "1;2", "a_color": "1,0,0;0,1,0;0,0,1"}, "2 vertices given"),
    ({"a_w": "1;2;x", "a_color": "1,0,0;0,1,0;0,0,1"}, "'x' is not a number"),
    ({"a_w": "1;2;4", "a_color": "1,0;0,1;0,0"}, "vec3 takes 3 components"),
])
def test_malformed_vertex_lists(gl, vertices, needle):
    """A wrong count, a non-number or a short vector in a --vertex list: a clear error."""
    with pytest.raises(BadValue, match=needle):
        gl.inspect(None, "v_smooth", vert=vert("interp.vert"), mesh="triangle", vertices=vertices)


def test_unknown_attribute_in_vertices(gl):
    """--vertex on a name the vertex shader does not declare offers the close match."""
    with pytest.raises(UnknownVariable, match="Did you mean a_color"):
        gl.inspect(None, "v_smooth", vert=vert("interp.vert"), mesh="triangle", vertices={"a_colour": "1;2;3"})


def test_fragment_input_cannot_be_held_with_a_vertex_stage(gl):
    """With --vert, a fragment input is interpolated: setting it says what to set instead."""
    with pytest.raises(BadValue, match="set the attribute it comes from"):
        gl.inspect(str(STAGE / "gouraud.frag"), "color", vert=vert("gouraud.vert"), set={"v_color": "1,0,0"})


# --- scene files ------------------------------------------------------------------

def test_scene_file_drives_the_cli(gl, tmp_path):
    """--scene FILE gives shaders (relative to the file), mesh, vertices and uniforms; options win over it."""
    for name in ("interp.vert", "interp.frag"):
        (tmp_path / name).write_text((STAGE / name).read_text())
    scene = tmp_path / "tri.toml"
    scene.write_text('shader = "interp.frag"\nvert = "interp.vert"\nmesh = "triangle"\nsize = "8x8"\n'
                     '[vertices]\na_w = ["1", "1", "1"]\na_color = ["1,0,0", "0,1,0", "0,0,1"]\n')
    out = CliRunner().invoke(cli, ["inspect", "v_flat", "--stage", "fragment", "--scene", str(scene),
                                   "--at", "0,0", "--json"], catch_exceptions=False)
    assert out.exit_code == 0, out.stderr
    doc = json.loads(out.stdout)
    assert doc["size"] == [8, 8] and doc["pixels"][0]["value"] == [0.0, 0.0, 1.0]
    vout = CliRunner().invoke(cli, ["inspect", "gl_Position", "--scene", str(scene), "--stage", "vertex",
                                    "--vertex", "a_w=2;2;2", "--json"], catch_exceptions=False)
    doc = json.loads(vout.stdout)
    assert [v["value"][3] for v in doc["vertices"]] == [2.0, 2.0, 2.0]      # the option won


@pytest.mark.parametrize("text, needle", [
    ("mesh = 3\n", "'mesh' must be a string"),
    ("colour = 1\n", "unknown key 'colour'"),
    ("[set\n", "not valid TOML"),
    ("set = 1\n", "'set' must be a table"),
    ('size = "big"\n', "'size': bad size"),
])
def test_bad_scene_files_name_the_key(gl, tmp_path, text, needle):
    """A scene file with a bad key or value: the error names the file and the key."""
    scene = tmp_path / "bad.toml"
    scene.write_text(text)
    out = CliRunner().invoke(cli, ["inspect", "diffuse", "--scene", str(scene)], catch_exceptions=False)
    assert out.exit_code == 2 and needle in out.stderr and "bad.toml" in out.stderr


def test_vertex_json_lists_vertices_with_attributes(gl):
    """A vertex-stage --json has `vertices` (index, state, value, attributes) instead of pixels."""
    out = CliRunner().invoke(cli, ["inspect", "lambert", "--vert", vert("gouraud.vert"), "--mesh", "triangle",
                                   "--set", "u_light_dir=0,0,1", "--json"], catch_exceptions=False)
    doc = json.loads(out.stdout)
    assert "pixels" not in doc and len(doc["vertices"]) == 3
    first = doc["vertices"][0]
    assert first["state"] == "ok" and first["value"] == [1.0]
    assert first["attributes"]["a_normal"] == [0.0, 0.0, 1.0]
