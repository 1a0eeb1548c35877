"""Legacy vertex stages rendered: the handout's vertex+fragment pairs as typed, one fixed-function state.

Expected values are worked out here in numpy from the mesh (its positions, normals, uvs
and tangents), the fixed-function state (GL 2.1's, or what a test sets) and the texels,
never copied from a run. GL holds its state in float32, so the paper starts from the
float32 state and works in float64; a GPU's float32 arithmetic (normalize, dot) is then
within a few ULP of the operands' magnitude, hence the tolerances below. Interpolation
is `geometry.interpolate` (barycentric, in float64).

Pixel convention: arrays are (H, W, C), row 0 the bottom row (GL window coordinates).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from shaderdbg import State
from shaderdbg.scene.geometry import interpolate, mesh
from shaderdbg.scene.mesh import _fit
from shaderdbg.types import glsl_type
from tests.conftest import SHADERS
from tests.conftest import run_cli as run

F32 = np.float32
LEGACY = SHADERS / "legacy"
BUMP_VERT, BUMP_FRAG = str(LEGACY / "bump_map.vert"), str(LEGACY / "bump_map.frag")
TEX_VERT, TEX_FRAG = str(LEGACY / "texture.vert"), str(LEGACY / "texture.frag")
GOURAUD_VERT = str(SHADERS / "stage" / "gouraud.vert")
UNIT_ATOL = 1e-6        # a unit vector from normalize(): a few float32 ULP at 1
FAR_ATOL = 4e-6         # values up to ~5 (a light 3 units away): a few ULP at 4


def colmajor(m) -> str:
    """A matrix as --set takes it: column-major, comma-separated."""
    return ",".join(repr(float(x)) for x in np.asarray(m, np.float64).T.ravel())


def normalize(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# a model-view with rotation, non-uniform scale and translation: its normal matrix is no rotation
_C, _S = np.cos(0.5), np.sin(0.5)
MV = np.array([[_C, -_S, 0, 0.25], [_S, _C, 0, -0.5], [0, 0, 1, -2], [0, 0, 0, 1]]) \
    @ np.array([[1, 0, 0, 0], [0, 0.8, -0.6, 0], [0, 0.6, 0.8, 0], [0, 0, 0, 1]]) @ np.diag([2.0, 0.5, 1.5, 1])
LIGHT = np.array([1.0, 2.0, 3.0, 1.0])
#: x and y left alone (the quad still covers the frame), z sheared by x: the normal leans
SHEAR = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0.3, 0, 0.5, -0.25], [0, 0, 0, 1]], np.float64)


def bump_vertex_paper(m, mv=np.eye(4), light=np.array([0.0, 0.0, 1.0, 0.0]), p=np.eye(4)) -> dict[str, np.ndarray]:
    """bump_map.vert per vertex, in numpy, from the mesh and the fixed-function state.

    GL holds what is set in float32: gl_NormalMatrix is transpose(inverse(mat3(MV))) and
    gl_ModelViewProjectionMatrix P·MV, each derived in float64 from the float32 MV and P, then rounded.
    """
    mv32, p32 = (a.astype(F32).astype(np.float64) for a in (mv, p))
    normal_matrix = np.linalg.inv(mv32[:3, :3]).T.astype(F32).astype(np.float64)
    mvp = (p32 @ mv32).astype(F32).astype(np.float64)
    vertex = np.concatenate([m.positions, np.ones((m.count, 1))], -1).astype(F32).astype(np.float64)
    n = normalize(m.normals.astype(F32) @ normal_matrix.T)
    t = normalize(m.tangents[:, :3].astype(F32) @ normal_matrix.T)
    b = np.cross(n, t)
    eye = (vertex @ mv32.T)[:, :3]
    tmp = light.astype(F32)[:3] - eye
    light_dir = np.stack([(tmp * t).sum(-1), (tmp * b).sum(-1), (tmp * n).sum(-1)], -1)
    return {"n": n, "t": t, "b": b, "vVertex": eye, "LightDir": light_dir, "gl_Position": vertex @ mvp.T,
            "passcolor": np.ones((m.count, 4)), "gl_TexCoord[0]": _uv4(m)}


def _uv4(m) -> np.ndarray:
    return np.concatenate([m.uvs, np.zeros((m.count, 1)), np.ones((m.count, 1))], -1)


def write_image(tmp_path, rgba: np.ndarray, name: str = "tex.png") -> tuple[str, np.ndarray]:
    """An RGBA8 image (its top row is the texture's top) and its texels as GL sees them: (H, W, 4)
    float32 c/255 with row 0 the bottom row."""
    path = tmp_path / name
    Image.fromarray(rgba.astype(np.uint8)).save(path)
    return str(path), (rgba[::-1].astype(F32) / F32(255))


#: a 4x2 normal map (rows top to bottom); texel (1, 0) of the top row faces away from every light
NORMALS = np.array([[(160, 192, 224, 255), (0, 0, 0, 255), (128, 128, 255, 255), (200, 90, 180, 255)],
                    [(90, 160, 230, 255), (128, 255, 128, 255), (255, 128, 128, 255), (150, 150, 200, 255)]])


def ok(insp) -> None:
    assert np.all(insp.states == State.OK), insp.states


# -- the vertex stage's own variables ----------------------------------------------------

@pytest.mark.parametrize("variable, atol", [("n", UNIT_ATOL), ("t", UNIT_ATOL), ("b", UNIT_ATOL),
                                            ("vVertex", FAR_ATOL), ("LightDir", FAR_ATOL),
                                            ("gl_Position", FAR_ATOL), ("passcolor", 0),
                                            ("gl_TexCoord[0]", 0)])
def test_bump_map_vertex_shader_per_vertex(gl, variable, atol):
    """The handout's bump-mapping vertex shader on a plane, with a set model-view and light: every
    local, output and gl_Position per vertex against numpy."""
    r = gl.inspect(None, variable, vert=BUMP_VERT, mesh="plane", detail=2,
                   set={"gl_ModelViewMatrix": colmajor(MV), "gl_LightSource[0].position": "1,2,3,1"})
    ok(r)
    assert r.variable == variable
    expected = bump_vertex_paper(mesh("plane", 2), MV, LIGHT)[variable]
    np.testing.assert_allclose(r.values, expected, rtol=0, atol=atol)


def test_state_defaults_reach_the_vertex_stage(gl):
    """Unset, the light sits at GL's (0, 0, 1, 0) and every matrix is identity: LightDir = (-x, -y, 1)
    on the quad; the set values of the test above are what moved it."""
    r = gl.inspect(None, "LightDir", vert=BUMP_VERT, mesh="quad")
    m = mesh("quad")
    np.testing.assert_allclose(r.values, bump_vertex_paper(m)["LightDir"], rtol=0, atol=FAR_ATOL)
    np.testing.assert_array_equal(r.values, np.concatenate([-m.positions[:, :2], np.ones((4, 1))], -1))


def test_set_model_view_moves_the_derived_matrices(gl):
    """--set gl_ModelViewMatrix: gl_NormalMatrix and gl_ModelViewProjectionMatrix follow it, in the
    vertex stage, as the inverse transpose and P·MV (the held float32 values, bit for bit)."""
    given = {"gl_ModelViewMatrix": colmajor(MV), "gl_ProjectionMatrix": colmajor(np.diag([1.0, 2.0, -1.0, 1.0]))}
    normal = gl.inspect(None, "gl_NormalMatrix", vert=BUMP_VERT, mesh="triangle", set=given)
    mvp = gl.inspect(None, "gl_ModelViewProjectionMatrix", vert=BUMP_VERT, mesh="triangle", set=given)
    mv32 = MV.astype(F32).astype(np.float64)          # GL holds the set matrix in float32
    expected_normal = np.linalg.inv(mv32[:3, :3]).T.T.ravel().astype(F32)      # column-major
    expected_mvp = (np.diag([1.0, 2.0, -1.0, 1.0]) @ mv32).T.ravel().astype(F32)
    np.testing.assert_array_equal(normal.values, np.tile(expected_normal, (3, 1)))
    np.testing.assert_array_equal(mvp.values, np.tile(expected_mvp, (3, 1)))
    held = normal.stage.legacy.values
    assert held["gl_NormalMatrix"].how == "derived" and held["gl_NormalMatrix"].sources == ("gl_ModelViewMatrix",)
    assert held["gl_ModelViewMatrix"].how == "held"
    assert not normal.stage.mesh.matrices        # the mesh's identity defaults stay out of the legacy state


def test_mesh_attributes_feed_the_builtins(gl):
    """gl_Vertex is the position with w = 1, gl_MultiTexCoord0 the uv as (s, t, 0, 1), gl_Color GL's
    current white unless given, the user's `attribute vec3 tangent` the mesh tangent."""
    m = mesh("plane", 2)
    vertex = gl.inspect(None, "gl_Vertex", vert=BUMP_VERT, mesh="plane", detail=2)
    uv = gl.inspect(None, "gl_MultiTexCoord0", vert=BUMP_VERT, mesh="plane", detail=2)
    np.testing.assert_array_equal(vertex.values, np.concatenate([m.positions, np.ones((9, 1))], -1).astype(F32))
    np.testing.assert_array_equal(uv.values, _uv4(m).astype(F32))
    sources = vertex.stage.mesh.sources
    assert sources == {"sdbg_gl_Vertex": "mesh position", "sdbg_gl_Normal": "mesh normal",
                       "sdbg_attr_gl_Color": "held", "sdbg_gl_MultiTexCoord0": "mesh uv",
                       "tangent": "mesh tangent"}
    assert vertex.stage.legacy.defaulted == {"gl_Color"}
    tinted = gl.inspect(None, "passcolor", vert=BUMP_VERT, mesh="triangle",
                        vertices={"gl_Color": "1,0,0,1;0,1,0,1;0,0,1,0.5"})
    np.testing.assert_array_equal(tinted.values, F32([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0.5]]))
    assert not tinted.stage.legacy.defaulted


def test_fit_gives_a_vec4_w_one():
    """Short mesh data fills a vec4 as GL fills an attribute: (x, y, z) -> (x, y, z, 1), (s, t) -> (s, t, 0, 1)."""
    np.testing.assert_array_equal(_fit(np.array([[0.25, 0.5]]), glsl_type("vec4")), F32([[0.25, 0.5, 0, 1]]))
    np.testing.assert_array_equal(_fit(np.array([[0.25, 0.5]]), glsl_type("vec3")), F32([[0.25, 0.5, 0]]))
    np.testing.assert_array_equal(_fit(np.array([[1, 2, 3.0]]), glsl_type("vec4")), F32([[1, 2, 3, 1]]))


# -- the handout's pairs, per pixel ------------------------------------------------------

def bump_pixel_paper(texels: np.ndarray, size, mv, light):
    """diffuse per pixel: LightDir interpolated from the vertex stage's (numpy), the texel under
    each pixel centre (a 4x2 texture on a 4x2 frame: one texel each)."""
    m = mesh("quad")
    vertex = bump_vertex_paper(m, mv, light)
    light_dir, covered = interpolate(vertex["gl_Position"], m.indices, vertex["LightDir"], size, "smooth")
    bump = (texels[..., :3].astype(np.float64) - 0.5) * 2
    diffuse = np.maximum((normalize(light_dir) * bump).sum(-1), 0)
    return light_dir, diffuse, covered


def test_bump_map_pair_diffuse_per_pixel(gl, tmp_path):
    """The handout's pair as typed, with a normal map: LightDir as the rasterizer delivers it, and
    diffuse = max(dot(normalize(LightDir), BumpNorm), 0) per pixel, against numpy."""
    image, texels = write_image(tmp_path, NORMALS)
    given = {"gl_ModelViewMatrix": colmajor(SHEAR), "gl_LightSource[0].position": "1,2,3,1"}
    insp = gl.inspect(BUMP_FRAG, "diffuse", vert=BUMP_VERT, textures={"BumpTex": image}, size=(4, 2), set=given)
    ok(insp)
    light_dir, diffuse, covered = bump_pixel_paper(texels, (4, 2), SHEAR, LIGHT)
    assert covered.all()
    np.testing.assert_allclose(insp.received["LightDir"], light_dir, rtol=0, atol=FAR_ATOL)
    np.testing.assert_allclose(insp.values[..., 0], diffuse, rtol=0, atol=FAR_ATOL)
    assert insp.values[1, 1, 0] == 0 and (insp.values[..., 0] > 0.1).sum() == 7     # clamped where it faces away
    uv = insp.received["gl_TexCoord[0]"]
    np.testing.assert_allclose(uv[..., :2], np.stack(np.meshgrid((np.arange(4) + 0.5) / 4, (np.arange(2) + 0.5) / 2),
                                                     -1), rtol=0, atol=1e-7)
    np.testing.assert_array_equal(insp.received["passcolor"], np.ones((2, 4, 4), F32))
    assert insp.stage.legacy is not None and insp.legacy.translation.stage == "fragment"


def test_bump_map_pair_light_dir_in_the_fragment_stage(gl, tmp_path):
    """LightDir inspected in the fragment stage is the interpolated vertex output (--stage decides)."""
    image, _ = write_image(tmp_path, NORMALS)
    insp = gl.inspect(BUMP_FRAG, "LightDir", vert=BUMP_VERT, textures={"BumpTex": image}, size=(4, 2),
                      stage="fragment", set={"gl_LightSource[0].position": "1,2,3,1"})
    m = mesh("quad")
    vertex = bump_vertex_paper(m, light=LIGHT)
    expected, _ = interpolate(vertex["gl_Position"], m.indices, vertex["LightDir"], (4, 2), "smooth")
    np.testing.assert_allclose(insp.values, expected, rtol=0, atol=FAR_ATOL)


@pytest.mark.parametrize("matrix", [np.eye(4), np.array([[-1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])],
                         ids=["identity", "mirror-s"])
def test_texture_pair(gl, tmp_path, matrix):
    """texture.vert + texture.frag: gl_TexCoord[0] = gl_TextureMatrix[0] · uv; the colour is the texel
    under it (a set texture matrix that mirrors s mirrors the image)."""
    image, texels = write_image(tmp_path, NORMALS)
    insp = gl.inspect(TEX_FRAG, "color", vert=TEX_VERT, textures={"tex": image}, size=(4, 2),
                      set={"gl_TextureMatrix[0]": colmajor(matrix)})
    ok(insp)
    m = mesh("quad")
    coords = _uv4(m) @ matrix.T
    clip = np.concatenate([m.positions, np.ones((4, 1))], -1)
    expected_uv, _ = interpolate(clip, m.indices, coords, (4, 2), "smooth")
    np.testing.assert_allclose(insp.received["gl_TexCoord[0]"], expected_uv, rtol=0, atol=1e-6)
    columns = np.rint(expected_uv[..., 0] * 4 - 0.5).astype(int)
    expected = texels[np.arange(2)[:, None], columns]
    np.testing.assert_allclose(insp.values, expected, rtol=0, atol=1e-6)


def test_legacy_vertex_with_a_core_fragment(gl, shader_file):
    """bump_map.vert feeding a 3.30 fragment shader that reads its user varyings: they match by name."""
    frag = shader_file("#version 330 core\nin vec4 passcolor;\nin vec3 LightDir;\nout vec4 fragColor;\n"
                       "void main() {\n    vec3 lVec = normalize(LightDir);\n"
                       "    fragColor = vec4(lVec * passcolor.rgb, passcolor.a);\n}\n")
    insp = gl.inspect(frag, "lVec", vert=BUMP_VERT, size=(4, 2), set={"gl_Color": "0.5,0.25,1,0.75",
                                                                       "gl_LightSource[0].position": "1,2,3,1"})
    ok(insp)
    m = mesh("quad")
    vertex = bump_vertex_paper(m, light=LIGHT)
    light_dir, _ = interpolate(vertex["gl_Position"], m.indices, vertex["LightDir"], (4, 2), "smooth")
    np.testing.assert_allclose(insp.values, normalize(light_dir), rtol=0, atol=UNIT_ATOL)
    np.testing.assert_allclose(insp.received["passcolor"], np.broadcast_to([0.5, 0.25, 1, 0.75], (2, 4, 4)),
                               rtol=0, atol=1e-7)
    assert insp.legacy is None and insp.stage.legacy.values["gl_LightSource[0].position"].how == "held"


def test_core_vertex_with_a_legacy_fragment(gl, shader_file):
    """A 3.30 vertex shader feeding a GLSL 1.10 fragment shader's varying; gl_FragColor per pixel."""
    frag = shader_file("varying vec3 v_color;\nvoid main()\n{\n    gl_FragColor = vec4(v_color * 2.0, 1.0);\n}\n")
    insp = gl.inspect(frag, "gl_FragColor", vert=GOURAUD_VERT, mesh="triangle", size=(4, 4),
                      set={"u_light_dir": "0,0.6,0.8"})
    drawn = insp.states == State.OK
    assert drawn.sum() >= 6 and (insp.states[~drawn] == State.NOT_RENDERED).all()
    lambert = np.dot([0, 0, 1], normalize(np.array([0, 0.6, 0.8])))
    np.testing.assert_allclose(insp.values[drawn], np.tile([2 * lambert] * 3 + [1], (drawn.sum(), 1)),
                               rtol=0, atol=UNIT_ATOL)
    assert insp.legacy is not None and insp.stage.legacy is None


def test_front_colours_and_texcoords_are_interpolated(gl, shader_file):
    """gl_FrontColor, gl_FrontSecondaryColor and gl_TexCoord[i] reach the fragment's gl_Color,
    gl_SecondaryColor and gl_TexCoord[i]; a vertex shader writing more texture coordinates than the
    fragment reads still links (both declare the larger array)."""
    vert = shader_file("void main() {\n    gl_FrontColor = gl_Color * 0.5;\n"
                       "    gl_FrontSecondaryColor = vec4(gl_Normal, 1.0);\n"
                       "    gl_TexCoord[0] = gl_MultiTexCoord0;\n    gl_TexCoord[1] = gl_Vertex;\n"
                       "    gl_Position = ftransform();\n}\n", name="two.vert")
    frag = shader_file("void main() {\n    vec4 c = gl_Color + gl_SecondaryColor + gl_TexCoord[0];\n"
                       "    gl_FragColor = c;\n}\n", name="col.frag")
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 0.5]])
    insp = gl.inspect(frag, "c", vert=vert, mesh="triangle", size=(4, 4),
                      vertices={"gl_Color": ";".join(",".join(map(str, c)) for c in colours)})
    m = mesh("triangle")
    clip = np.concatenate([m.positions, np.ones((3, 1))], -1)
    per_vertex = {"gl_Color": colours * 0.5, "gl_SecondaryColor": np.concatenate([m.normals, np.ones((3, 1))], -1),
                  "gl_TexCoord[0]": _uv4(m)}
    drawn = insp.states == State.OK
    assert drawn.sum() >= 6
    total = 0
    for name, values in per_vertex.items():
        expected, _ = interpolate(clip, m.indices, values, (4, 4), "smooth")
        np.testing.assert_allclose(insp.received[name][drawn], expected[drawn], rtol=0, atol=1e-6, err_msg=name)
        total = total + expected
    np.testing.assert_allclose(insp.values[drawn], total[drawn], rtol=0, atol=2e-6)
    assert "in vec4 sdbg_gl_TexCoord[2];" in insp.stage.source.replace("out vec4", "in vec4") \
        and "in vec4 sdbg_gl_TexCoord[2];" in insp.legacy.translation.source


# -- reports -----------------------------------------------------------------------------



def test_cli_vertex_json_names_the_legacy_state():
    """--json of a legacy vertex stage: attributes and state by legacy names, how each got its value."""
    doc = json.loads(run("inspect", "n", "--vert", BUMP_VERT, "--mesh", "triangle", "--set",
                         f"gl_ModelViewMatrix={colmajor(np.diag([2.0, 4.0, 1.0, 1.0]))}", "--json").stdout)
    held = doc["held"]
    assert held["gl_NormalMatrix"]["how"] == "derived" and held["gl_NormalMatrix"]["from"] == ["gl_ModelViewMatrix"]
    assert held["gl_NormalMatrix"]["value"] == [0.5, 0, 0, 0, 0.25, 0, 0, 0, 1]
    assert held["gl_ModelViewMatrix"]["how"] == "held" and held["gl_Color"]["how"] == "default"
    assert held["gl_Vertex"]["how"] == "mesh position" and held["gl_LightSource[0].position"]["how"] == "default"
    assert not any(k.startswith("sdbg") for k in held) and set(doc["vertices"][0]["attributes"]) >= {"gl_Vertex", "tangent"}
    assert doc["variable"] == "n" and doc["vertices"][0]["value"] == [0.0, 0.0, 1.0]
    assert {"ftransform", "gl_NormalMatrix", "attribute"} <= {t["name"] for t in doc["legacy"]["translated"]}


def test_cli_pair_report_shows_the_vertex_stage_state(tmp_path):
    """The fragment report of a pair lists the vertex stage's legacy state and both translations."""
    image, _ = write_image(tmp_path, NORMALS)
    args = ["inspect", "diffuse", "--shader", BUMP_FRAG, "--vert", BUMP_VERT, "--texture", f"BumpTex={image}",
            "--set", "gl_LightSource[0].position=1,2,3,1", "--size", "4x2"]
    doc = json.loads(run(*args, "--at", "0,0", "--json").stdout)
    assert doc["held"]["gl_LightSource[0].position"]["how"] == "held"
    assert doc["held"]["gl_NormalMatrix"]["how"] == "derived"
    assert set(doc["pixels"][0]["received"]) == {"gl_TexCoord[0]", "passcolor", "LightDir"}
    assert doc["vertex_legacy"]["translated"] and doc["legacy"]["translated"]
    table = run(*args, "--at", "0,0").stdout
    assert "bump_map.vert: translated from GLSL 110" in table and "gl_LightSource[0].position" in table
    assert "sdbg" not in table.split("translated from")[0]


def test_cli_vars_lists_a_vertex_shaders_builtins():
    """vars --shader x.vert: the legacy attributes and state by the names to --set, with where each comes from."""
    doc = json.loads(run("vars", "--shader", BUMP_VERT, "--json").stdout)
    rows = {r["name"]: r for r in doc["legacy"]}
    assert rows["gl_Vertex"]["kind"] == "legacy attribute" and rows["gl_Vertex"]["value"].startswith("from the mesh")
    assert rows["gl_Color"]["value"] == "default 1, 1, 1, 1"
    assert rows["gl_NormalMatrix"]["value"] == "derived from gl_ModelViewMatrix"
    assert rows["gl_TexCoord"]["kind"] == "legacy output" and rows["ftransform"]["kind"] == "legacy function"
    assert {r["name"] for r in doc["variables"]} == {"passcolor", "LightDir", "tangent", "n", "t", "b",
                                                    "vVertex", "tmpVec"}


# -- errors ------------------------------------------------------------------------------

def one_line_error(result, *words) -> str:
    err = result.stderr.strip()
    assert err.startswith("error:") and "Traceback" not in err and "sdbg" not in err, err
    for w in words:
        assert w in err, err
    return err


def test_setting_an_interpolated_builtin_is_refused():
    """gl_TexCoord[0] with --vert comes from the vertex stage: a one-line usage error saying so."""
    result = run("inspect", "diffuse", "--shader", BUMP_FRAG, "--vert", BUMP_VERT, "--set", "gl_TexCoord[0]=0,0,0,1",
                 code=2)
    err = one_line_error(result, "'gl_TexCoord[0]' is a fragment input", "interpolated from the vertex stage")
    assert len(err.splitlines()) == 1


@pytest.mark.parametrize("option, words", [
    (["--vary", "gl_ModelViewMatrix=1:2"], ["cannot sweep vertex-stage uniform 'gl_ModelViewMatrix'"]),
    (["--set", "gl_FrontColor=1"], ["'gl_FrontColor' is an output of the vertex shader"]),
    (["--set", "gl_LightSource[0].positon=1"], ["Did you mean gl_LightSource[0].position"]),
], ids=["sweep-uniform", "output", "field"])
def test_bad_state_for_a_vertex_stage_is_a_usage_error(option, words):
    """A vertex uniform swept, an output given, a misspelt field: one line, exit 2, legacy names."""
    result = run("inspect", "LightDir", "--vert", BUMP_VERT, *option, code=2)
    assert len(one_line_error(result, *words).splitlines()) == 1


def test_unknown_legacy_field_in_a_vertex_shader_is_its_fault(shader_file):
    """gl_LightSource[0].difuse in a vertex shader: exit 4 at its line, the close match offered."""
    path = shader_file("void main() {\n    vec4 c = gl_LightSource[0].difuse;\n    gl_Position = ftransform();\n}\n",
                       name="lab.vert")
    result = run("inspect", "c", "--vert", path, code=4)
    first = one_line_error(result, "lab.vert:2", "Did you mean diffuse").splitlines()[0]
    assert "gl_LightSource[0] has no field 'difuse'" in first


def test_a_driver_error_in_a_legacy_vertex_shader_is_at_the_users_line(shader_file):
    """The driver's message about a translated vertex line names texture2D and quotes the user's line."""
    vert = shader_file("varying vec3 v;\nvoid main() {\n    v = gl_Normal;\n    vec4 q = texture2D(v, 1.0);\n"
                       "    gl_Position = ftransform();\n}\n", name="lab.vert")
    frag = shader_file("varying vec3 v;\nvoid main()\n{\n    gl_FragColor = vec4(v, 1.0);\n}\n", name="lab.frag")
    result = run("inspect", "gl_FragColor", "--shader", frag, "--vert", vert, code=4)
    one_line_error(result, "lab.vert:4", "texture2D(vec3, float)", "vec4 q = texture2D(v, 1.0);")


def test_a_builtin_input_no_vertex_stage_writes(shader_file):
    """texture.frag with a core vertex shader, or gl_Color with a legacy one that does not write
    gl_FrontColor: the fragment's line, and what would write it."""
    core = run("inspect", "color", "--shader", TEX_FRAG, "--vert", GOURAUD_VERT, code=2)
    one_line_error(core, "texture.frag:4: fragment input 'gl_TexCoord'", "writes to gl_TexCoord")
    frag = shader_file("void main()\n{\n    gl_FragColor = gl_Color;\n}\n", name="lab.frag")
    legacy = run("inspect", "gl_FragColor", "--shader", frag, "--vert", TEX_VERT, code=2)
    one_line_error(legacy, "lab.frag:3: fragment input 'gl_Color'", "its outputs: gl_TexCoord",
                   "writes to gl_FrontColor")
