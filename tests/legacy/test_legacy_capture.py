"""Legacy shaders through real renders: the handout's shaders as typed, every built-in, twins, set state.

Pixel convention: arrays are (H, W, C), row 0 the bottom row (GL window coordinates).
Expected values are worked out here in numpy from the held inputs and OpenGL 2.1's
state. Uniform values reach the shader exactly, so a built-in read as it is comes
back bit for bit; a texel is c/255, which the rasterizer may round 1 ULP away, so
values computed from texels are compared within a few ULP of their magnitude.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

import shaderdbg
from shaderdbg import CompileError, State, legacy, resources
from tests.conftest import SHADERS
from tests.conftest import run_cli as run
from tests.legacy.test_legacy import MV, P, colmajor

F32 = np.float32
LEGACY = SHADERS / "legacy"
TEXEL_ATOL = 1e-6       # a few ULP at 1.0: c/255 rounded either way, then a handful of float32 steps


def shader(name: str) -> str:
    return str(LEGACY / name)


def texels(tmp_path, rgba, name="t.png") -> tuple[str, np.ndarray]:
    """A 1-row RGBA8 image (W texels) and its texels as float32, c/255."""
    pixels = np.array([rgba], np.uint8)
    path = tmp_path / name
    Image.fromarray(pixels).save(path)
    return str(path), pixels[0].astype(F32) / F32(255)


#: a texture coordinate swept over a 2-pixel frame: pixel x samples the centre of texel x of a 2x1 texture
ACROSS = ("0,0.5,0,1", "1,0.5,0,1")


def ok(insp) -> None:
    assert np.all(insp.states == State.OK), insp.states


# -- the handout's shaders, as a student types them ---------------------------------------

NORMAL_MAP = [(160, 192, 224, 255), (0, 0, 0, 255)]     # texel 1 is (-1, -1, -1): it faces away


def bump_inspect(gl, tmp_path, variable, name="bump_map.frag", **kw):
    image, tex = texels(tmp_path, NORMAL_MAP)
    given = {"passcolor": "0.5,0.75,1,0.5", "LightDir": "1,2,2"}
    vary = {"gl_TexCoord[0]" if name == "bump_map.frag" else "texcoord0": ACROSS}
    return gl.inspect(shader(name), variable, set=given, vary=vary, textures={"BumpTex": image},
                      size=(2, 1), **kw), tex


def bump_expected(tex: np.ndarray) -> dict[str, np.ndarray]:
    """The handout's bump mapping, in float32 numpy, from the texels and the held inputs."""
    bump = (tex[:, :3] - F32(0.5)) * F32(2)
    light = np.array([1, 2, 2], F32)
    lvec = light / np.linalg.norm(light.astype(np.float64)).astype(F32)
    diffuse = np.maximum((bump * lvec).sum(axis=1, dtype=F32), F32(0))
    passcolor = np.array([0.5, 0.75, 1, 0.5], F32)
    frag = np.concatenate([diffuse[:, None] * passcolor[:3], np.full((2, 1), passcolor[3], F32)], axis=1)
    return {"texel": tex[:, :3], "BumpNorm": bump, "lVec": np.broadcast_to(lvec, (2, 3)),
            "diffuse": diffuse[:, None], "gl_FragColor": frag}


@pytest.mark.parametrize("variable", ["BumpNorm", "lVec", "diffuse", "gl_FragColor"])
def test_bump_map_fragment_shader(gl, tmp_path, variable):
    """The handout's bump-mapping fragment shader (no #version), inspected variable by variable."""
    insp, tex = bump_inspect(gl, tmp_path, variable)
    ok(insp)
    expected = bump_expected(tex)[variable]
    np.testing.assert_allclose(insp.values[0], expected, rtol=0, atol=TEXEL_ATOL, err_msg=variable)
    if variable == "diffuse":
        assert insp.values[0, 0, 0] > 0.5 and insp.values[0, 1, 0] == 0     # lit, and clamped by max()
    np.testing.assert_array_equal(insp.input("gl_TexCoord[0]")[0, :, 0], [0.25, 0.75])


def test_bump_map_line_numbers_are_the_users(gl, tmp_path):
    """--line 8 is the texel read, --line 10 its expansion: the user's lines, with no #version."""
    lines = (LEGACY / "bump_map.frag").read_text().splitlines()
    assert "texture2D(BumpTex" in lines[7] and "(BumpNorm -0.5) * 2.0" in lines[9]
    read, tex = bump_inspect(gl, tmp_path, "BumpNorm", line=8)
    expanded, _ = bump_inspect(gl, tmp_path, "BumpNorm", line=10)
    np.testing.assert_allclose(read.values[0], tex[:, :3], rtol=0, atol=TEXEL_ATOL)
    np.testing.assert_allclose(expanded.values[0], bump_expected(tex)["BumpNorm"], rtol=0, atol=TEXEL_ATOL)


def test_bump_map_and_its_core_twin_agree(gl, tmp_path):
    """The legacy shader and its hand-written 3.30 twin give the same bits, variable by variable."""
    for variable in ("BumpNorm", "diffuse"):
        old, _ = bump_inspect(gl, tmp_path, variable)
        new, _ = bump_inspect(gl, tmp_path, variable, name="bump_map_core.frag")
        np.testing.assert_array_equal(old.values, new.values, err_msg=variable)
    old, _ = bump_inspect(gl, tmp_path, "gl_FragColor")
    new, _ = bump_inspect(gl, tmp_path, "fragColor", name="bump_map_core.frag")
    np.testing.assert_array_equal(old.values, new.values)


TEXTURE = [(255, 0, 51, 255), (102, 204, 153, 128)]


@pytest.mark.parametrize("name, variable", [("texture.frag", "color"), ("sepia.frag", "gray"),
                                            ("sepia.frag", "sepia")])
def test_texture_shaders(gl, tmp_path, name, variable):
    """The handout's texture shader and its grayscale/sepia task, against numpy from the texels."""
    image, tex = texels(tmp_path, TEXTURE)
    insp = gl.inspect(shader(name), variable, vary={"gl_TexCoord[0]": ACROSS}, textures={"tex": image},
                      size=(2, 1))
    ok(insp)
    gray = (tex[:, :3] * np.array([0.299, 0.587, 0.114], F32)).sum(axis=1, dtype=F32)
    expected = {"color": tex, "gray": gray[:, None],
                "sepia": np.concatenate([gray[:, None] * np.array([1.2, 1.0, 0.8], F32), np.ones((2, 1), F32)], 1)}
    np.testing.assert_allclose(insp.values[0], expected[variable], rtol=0, atol=TEXEL_ATOL)


LIGHTING = {"normal": "0,0,1", "gl_LightSource[0].position": "0,3,4,0", "gl_FrontMaterial.shininess": 8,
            "gl_FrontMaterial.specular": "0.5,0.5,0.5,1"}


def lighting_expected() -> dict[str, np.ndarray]:
    """lighting.frag worked out on paper: GL 2.1 state except what LIGHTING sets."""
    f = np.float64
    pos = np.array([0, 3, 4], f)
    h = pos / np.linalg.norm(pos) + [0, 0, 1]
    h /= np.linalg.norm(h)
    n_dot_l = np.dot([0, 0, 1], pos / 5)
    m_amb, m_diff, m_spec = (np.float32(v).astype(f) for v in ([.2, .2, .2, 1], [.8, .8, .8, 1], [.5, .5, .5, 1]))
    global_ambient = np.float32([.2, .2, .2, 1]).astype(f) * m_amb
    color = [0, 0, 0, 1] + global_ambient + m_amb * [0, 0, 0, 1] + n_dot_l * m_diff + m_spec * h[2] ** 8
    return {"NdotL": np.array([n_dot_l]), "globalAmbient": global_ambient, "color": color,
            "NdotHV": np.array([h[2]])}


@pytest.mark.parametrize("variable", ["NdotL", "globalAmbient", "NdotHV", "color"])
def test_lighting_shader_with_set_state(gl, variable):
    """Per-pixel lighting from the built-in state; the set position and shininess take effect."""
    insp = gl.inspect(shader("lighting.frag"), variable, set=LIGHTING, size=(1, 1))
    ok(insp)
    np.testing.assert_allclose(insp.values[0, 0], lighting_expected()[variable], rtol=1e-6, atol=1e-7)


def test_lighting_and_its_core_twin_agree(gl):
    """The legacy shader against its 3.30 twin fed the same state by hand (numpy): the same bits."""
    old = gl.inspect(shader("lighting.frag"), "color", set=LIGHTING, size=(1, 1))
    s = np.array([0, 0.6, 0.8]) + [0, 0, 1]
    twin = {"normal": "0,0,1", "u_light.position": "0,3,4,0", "u_light.diffuse": "1,1,1,1",
            "u_light.specular": "1,1,1,1", "u_light.ambient": "0,0,0,1",
            "u_light.halfVector": list(np.append(s / np.linalg.norm(s), 1)),
            "u_material.emission": "0,0,0,1", "u_material.ambient": "0.2,0.2,0.2,1",
            "u_material.diffuse": "0.8,0.8,0.8,1", "u_material.specular": "0.5,0.5,0.5,1",
            "u_material.shininess": 8, "u_model_ambient": "0.2,0.2,0.2,1"}
    new = gl.inspect(shader("lighting_core.frag"), "color", set=twin, size=(1, 1))
    np.testing.assert_array_equal(old.values, new.values)
    assert old.values[0, 0, 0] > 0.5


# -- every built-in, through a real render ------------------------------------------------

L1, L0 = "gl_LightSource[1]", "gl_LightSource[0]"
V4, V3, S = (0.25, 0.5, 0.75, 0.125), (0.25, -0.5, 0.75), (0.375,)
FIELD_TYPES = {"spotDirection": "vec3", "spotExponent": "float", "spotCutoff": "float", "spotCosCutoff": "float",
               "constantAttenuation": "float", "linearAttenuation": "float", "quadraticAttenuation": "float",
               "shininess": "float", "density": "float", "start": "float", "end": "float", "scale": "float",
               "gl_FogFragCoord": "float"}
f32 = lambda v: np.float32(v).astype(np.float64)      # GL holds its state in single precision


def half(position) -> list[float]:
    p = np.array(position[:3], np.float64)
    s = p / np.linalg.norm(p) + [0, 0, 1]
    return list(np.append(s / np.linalg.norm(s), 1))


#: path -> (OpenGL 2.1 default, {legacy path: value set}, expected with those set)
UNIFORM_CASES = {
    f"{L1}.ambient": ([0, 0, 0, 1], {f"{L1}.ambient": V4}, V4),
    f"{L1}.diffuse": ([0, 0, 0, 1], {f"{L1}.diffuse": V4}, V4),
    f"{L1}.specular": ([0, 0, 0, 1], {f"{L1}.specular": V4}, V4),
    f"{L0}.diffuse": ([1, 1, 1, 1], {f"{L0}.diffuse": (1, 0.5, 0.5, 1)}, (1, 0.5, 0.5, 1)),
    f"{L0}.specular": ([1, 1, 1, 1], {f"{L0}.specular": V4}, V4),
    f"{L1}.position": ([0, 0, 1, 0], {f"{L1}.position": (0, 3, 4, 1)}, (0, 3, 4, 1)),
    f"{L1}.halfVector": ([0, 0, 1, 1], {f"{L1}.position": (0, 3, 4, 0)}, half((0, 3, 4))),
    f"{L1}.spotDirection": ([0, 0, -1], {f"{L1}.spotDirection": V3}, V3),
    f"{L1}.spotExponent": ([0], {f"{L1}.spotExponent": S}, S),
    f"{L1}.spotCutoff": ([180], {f"{L1}.spotCutoff": (30,)}, (30,)),
    f"{L1}.spotCosCutoff": ([-1], {f"{L1}.spotCutoff": (60,)}, (np.cos(np.radians(60)),)),
    f"{L1}.constantAttenuation": ([1], {f"{L1}.constantAttenuation": S}, S),
    f"{L1}.linearAttenuation": ([0], {f"{L1}.linearAttenuation": S}, S),
    f"{L1}.quadraticAttenuation": ([0], {f"{L1}.quadraticAttenuation": S}, S),
    **{f"{m}.{field}": (default, {f"{m}.{field}": value}, value)
       for m in ("gl_FrontMaterial", "gl_BackMaterial")
       for field, default, value in (("emission", [0, 0, 0, 1], V4), ("ambient", f32([.2, .2, .2, 1]), V4),
                                     ("diffuse", f32([.8, .8, .8, 1]), V4), ("specular", [0, 0, 0, 1], V4),
                                     ("shininess", [0], (64,)))},
    "gl_LightModel.ambient": (f32([.2, .2, .2, 1]), {"gl_LightModel.ambient": V4}, V4),
    "gl_FrontLightModelProduct.sceneColor": (
        [*(f32(.2) * f32(.2),) * 3, 1], {"gl_LightModel.ambient": (0.5, 0.5, 0.5, 1), "gl_FrontMaterial.emission": V4,
                                          "gl_FrontMaterial.diffuse": (0, 0, 0, 0.75)},
        [0.5 * f32(.2) + 0.25, 0.5 * f32(.2) + 0.5, 0.5 * f32(.2) + 0.75, 0.75]),
    "gl_BackLightModelProduct.sceneColor": ([*(f32(.2) * f32(.2),) * 3, 1], {"gl_BackMaterial.ambient": V4},
                                            [0.25 * f32(.2), 0.5 * f32(.2), 0.75 * f32(.2), 1]),
    **{f"gl_{side}LightProduct[{i}].{field}": (
        [*(light * mat,) * 3, 1], {f"gl_LightSource[{i}].{field}": V4, f"gl_{side}Material.{field}": (0.5, 0.5, 0.5, 0.25)},
        [0.125, 0.25, 0.375, 0.25])
       for side in ("Front", "Back") for i, field, light, mat in ((0, "diffuse", 1, f32(.8)), (1, "ambient", 0, f32(.2)),
                                                                 (0, "specular", 1, 0))},
    "gl_Fog.color": ([0, 0, 0, 0], {"gl_Fog.color": V4}, V4),
    "gl_Fog.density": ([1], {"gl_Fog.density": S}, S),
    "gl_Fog.start": ([0], {"gl_Fog.start": S}, S),
    "gl_Fog.end": ([1], {"gl_Fog.end": S}, S),
    "gl_Fog.scale": ([1], {"gl_Fog.start": (0.5,), "gl_Fog.end": (2.5,)}, (0.5,)),
}
I4, I3 = np.eye(4), np.eye(3)
SET_MV = {"gl_ModelViewMatrix": colmajor(MV), "gl_ProjectionMatrix": colmajor(P)}
MATRIX_CASES = {
    "gl_ModelViewMatrix": (I4, SET_MV, MV), "gl_ProjectionMatrix": (I4, SET_MV, P),
    "gl_ModelViewProjectionMatrix": (I4, SET_MV, P @ MV),
    "gl_ModelViewMatrixInverse": (I4, SET_MV, np.linalg.inv(MV)),
    "gl_ModelViewMatrixTranspose": (I4, SET_MV, MV.T),
    "gl_ModelViewMatrixInverseTranspose": (I4, SET_MV, np.linalg.inv(MV).T),
    "gl_ProjectionMatrixInverse": (I4, SET_MV, np.linalg.inv(P)),
    "gl_ProjectionMatrixTranspose": (I4, SET_MV, P.T),
    "gl_ProjectionMatrixInverseTranspose": (I4, SET_MV, np.linalg.inv(P).T),
    "gl_ModelViewProjectionMatrixInverse": (I4, SET_MV, np.linalg.inv(P @ MV)),
    "gl_ModelViewProjectionMatrixTranspose": (I4, SET_MV, (P @ MV).T),
    "gl_ModelViewProjectionMatrixInverseTranspose": (I4, SET_MV, np.linalg.inv(P @ MV).T),
    "gl_NormalMatrix": (I3, SET_MV, np.linalg.inv(MV[:3, :3]).T),
    "gl_TextureMatrix[1]": (I4, {"gl_TextureMatrix[1]": colmajor(MV)}, MV),
    "gl_TextureMatrixInverse[1]": (I4, {"gl_TextureMatrix[1]": colmajor(MV)}, np.linalg.inv(MV)),
    "gl_TextureMatrixTranspose[0]": (I4, {"gl_TextureMatrix[0]": colmajor(MV)}, MV.T),
    "gl_TextureMatrixInverseTranspose[0]": (I4, {"gl_TextureMatrix[0]": colmajor(MV)}, np.linalg.inv(MV).T),
}


def type_of(path: str) -> str:
    if "Matrix" in path:
        return "mat3" if path == "gl_NormalMatrix" else "mat4"
    return FIELD_TYPES.get(path.rsplit(".", 1)[-1], "vec4")


def reader(shader_file, path: str, version: str = "#version 120\n") -> str:
    """A legacy shader that reads one built-in into `v` (on line 4)."""
    return shader_file(f"{version}void main()\n{{\n    {type_of(path)} v = {path};\n    gl_FragColor = vec4(0.0);\n}}\n")


def as_flat(expected) -> np.ndarray:
    e = np.asarray(expected, np.float64)
    return (e.T.ravel() if e.ndim == 2 else e).astype(F32)      # matrices column-major, as GLSL stores them


CASES = {**UNIFORM_CASES, **MATRIX_CASES}


@pytest.mark.parametrize("path", sorted(CASES))
def test_builtin_uniform_default(gl, shader_file, path):
    """Each fixed-function value not set is OpenGL 2.1's, or derived from OpenGL 2.1's."""
    insp = gl.inspect(reader(shader_file, path), "v", size=(1, 1))
    ok(insp)
    np.testing.assert_array_equal(insp.values[0, 0], as_flat(CASES[path][0]))


@pytest.mark.parametrize("path", sorted(CASES))
def test_builtin_uniform_set(gl, shader_file, path):
    """Each fixed-function value takes a --set by its legacy name, or follows the values it derives from."""
    _, given, expected = CASES[path]
    insp = gl.inspect(reader(shader_file, path), "v", set={k: list(np.ravel(v)) for k, v in given.items()},
                      size=(1, 1))
    np.testing.assert_array_equal(insp.values[0, 0], as_flat(expected))
    np.testing.assert_array_equal(gl.inspect(reader(shader_file, path), path, size=(1, 1),
                                             set={k: list(np.ravel(v)) for k, v in given.items()}).values[0, 0],
                                  as_flat(expected))       # the built-in itself as the probe


@pytest.mark.parametrize("version", ["", "#version 110\n", "#version 120\n"], ids=["none", "110", "120"])
def test_every_legacy_version_translates(gl, shader_file, version):
    """No #version, 110 and 120: the same shader, the same value, captured at the same user line."""
    path = shader_file(f"{version}varying vec4 c;\nvoid main()\n{{\n    vec4 v = c * gl_Color;\n"
                       f"    gl_FragColor = v;\n}}\n")
    line = 4 + bool(version)
    insp = gl.inspect(path, "v", line=line, set={"c": "0.5,0.25,1,2", "gl_Color": "0.5,0.5,0.25,0.5"}, size=(1, 1))
    np.testing.assert_array_equal(insp.values[0, 0], F32([0.25, 0.125, 0.25, 1]))
    assert insp.plan.sites[0].line == line


def test_a_set_derived_value_wins(gl, shader_file):
    """gl_NormalMatrix follows gl_ModelViewMatrix unless set itself."""
    path = reader(shader_file, "gl_NormalMatrix")
    own = np.arange(1, 10, dtype=np.float64) / 8
    insp = gl.inspect(path, "v", set={"gl_NormalMatrix": list(own), "gl_ModelViewMatrix": list(colmajor(MV))},
                      size=(1, 1))
    np.testing.assert_array_equal(insp.values[0, 0], own.astype(F32))


VARYINGS = {"gl_Color": ([1, 1, 1, 1], V4), "gl_SecondaryColor": ([0, 0, 0, 1], V4),
            "gl_TexCoord[2]": ([0, 0, 0, 1], V4), "gl_FogFragCoord": ([0], S)}


@pytest.mark.parametrize("path", sorted(VARYINGS))
def test_builtin_inputs_are_held_at_gl_initial_values_or_as_set(gl, shader_file, path):
    """gl_Color, gl_SecondaryColor, gl_TexCoord[i], gl_FogFragCoord: inputs held like any other."""
    default, value = VARYINGS[path]
    file = reader(shader_file, path)
    np.testing.assert_array_equal(gl.inspect(file, "v", size=(1, 1)).values[0, 0], F32(default))
    held = gl.inspect(file, "v", set={path: list(value)}, size=(1, 1))
    np.testing.assert_array_equal(held.values[0, 0], F32(value))
    assert held.scene.bindings[legacy.PREFIX + path].how == "held"


def test_builtin_inputs_can_be_swept(gl, shader_file):
    """--vary gl_Color sweeps it across x like any input, at pixel centres."""
    insp = gl.inspect(reader(shader_file, "gl_Color"), "v", vary={"gl_Color": ("0,0,0,1", "1,0.5,0,1")},
                      size=(4, 1))
    t = (np.arange(4) + 0.5) / 4
    expected = np.stack([t, 0.5 * t, 0 * t, 1 + 0 * t], axis=-1).astype(F32)
    np.testing.assert_array_equal(insp.values[0], expected)
    np.testing.assert_array_equal(insp.input("gl_Color")[0], expected)


@pytest.mark.parametrize("output", ["gl_FragColor", "gl_FragData[1]"])
def test_builtin_outputs(gl, shader_file, output):
    """gl_FragColor and gl_FragData[i] are outputs: captured after each write."""
    path = shader_file(f"#version 120\nvoid main()\n{{\n    {output} = gl_Color * 0.5;\n}}\n")
    insp = gl.inspect(path, output, set={"gl_Color": "0.5,0.25,1,0.75"}, size=(1, 1))
    assert insp.plan.sites[0].line == 4
    np.testing.assert_array_equal(insp.values[0, 0], F32([0.25, 0.125, 0.5, 0.375]))


#: lookup -> (GLSL declaring the sampler, the call): each samples texel 0 of a 2x1 texture where it has one
LOOKUPS = {
    "texture2D": ("uniform sampler2D s;", "texture2D(s, vec2(0.25, 0.5))"),
    "texture2D bias": ("uniform sampler2D s;", "texture2D(s, vec2(0.25, 0.5), 0.0)"),
    "texture2DProj vec3": ("uniform sampler2D s;", "texture2DProj(s, vec3(0.5, 1.0, 2.0))"),
    "texture2DProj vec4": ("uniform sampler2D s;", "texture2DProj(s, vec4(1.0, 2.0, 7.0, 4.0))"),
    "texture2DLod": ("uniform sampler2D s;", "texture2DLod(s, vec2(0.25, 0.5), 0.0)"),
    "texture2DProjLod": ("uniform sampler2D s;", "texture2DProjLod(s, vec3(0.5, 1.0, 2.0), 0.0)"),
    "texture1D": ("uniform sampler1D s;", "texture1D(s, 0.25)"),
    "texture1DProj": ("uniform sampler1D s;", "texture1DProj(s, vec2(0.5, 2.0))"),
    "texture3D": ("uniform sampler3D s;", "texture3D(s, vec3(0.25))"),
    "texture3DProj": ("uniform sampler3D s;", "texture3DProj(s, vec4(vec3(0.5), 2.0))"),
    "textureCube": ("uniform samplerCube s;", "textureCube(s, vec3(1.0, 0.0, 0.0))"),
    "textureCubeLod": ("uniform samplerCube s;", "textureCubeLod(s, vec3(1.0, 0.0, 0.0), 0.0)"),
    "shadow1D": ("uniform sampler1DShadow s;", "shadow1D(s, vec3(0.25, 0.0, 0.5))"),
    "shadow1DProj": ("uniform sampler1DShadow s;", "shadow1DProj(s, vec4(0.5, 0.0, 1.0, 2.0))"),
}
# the 2D shadow lookups need a depth texture, which only a direct render binds: see
# test_lookups_with_real_3d_cube_and_depth_textures


@pytest.mark.parametrize("lookup", sorted(LOOKUPS))
def test_texture_lookups(gl, tmp_path, shader_file, lookup):
    """Every legacy lookup renders: a bound 2D image gives its texel; 3D and cube samplers read their
    1x1 white default; 1D ones (no moderngl texture kind) stay unbound and give what GL gives an
    incomplete texture, (0, 0, 0, 1) (a shadow lookup's 0 as luminance, alpha 1)."""
    declaration, call = LOOKUPS[lookup]
    path = shader_file(f"#version 120\n{declaration}\nvoid main()\n{{\n    vec4 v = {call};\n"
                       f"    gl_FragColor = v;\n}}\n")
    image, tex = texels(tmp_path, TEXTURE)
    given = {"s": image} if "sampler2D s;" in declaration else {}
    insp = gl.inspect(path, "v", textures=given, size=(1, 1))
    ok(insp)
    white = "sampler3D" in declaration or "samplerCube" in declaration
    expected = tex[0] if given else F32([1, 1, 1, 1]) if white else F32([0, 0, 0, 1])
    np.testing.assert_allclose(insp.values[0, 0], expected, rtol=0, atol=TEXEL_ATOL)


def test_every_helper_compiles(shaderdbg_context):
    """glsl/legacy.glsl compiles whole in a fragment shader, and without the bias overloads in a vertex one."""
    structs, _, helpers = legacy.library()
    body = " ".join(list(structs.values()) + [t for overloads in helpers.values() for t, _ in overloads])
    shaderdbg_context.program(vertex_shader=resources.glsl("fullscreen_vert"),
                       fragment_shader=f"#version 330 core\n{body}\nout vec4 o;\nvoid main() {{ o = vec4(0.0); }}\n")
    vertex = " ".join(t for overloads in helpers.values() for t, bias in overloads if not bias)
    shaderdbg_context.program(vertex_shader=f"#version 330 core\n{vertex}\nvoid main() {{ gl_Position = vec4(0.0); }}\n",
                       fragment_shader="#version 330 core\nout vec4 o;\nvoid main() { o = vec4(0.0); }\n")


def draw_translated(ctx, source: str, bind) -> np.ndarray:
    """Render a translated legacy fragment shader (1x1, RGBA32F) with textures bound by `bind`."""
    t = legacy.translate(source)
    prog = ctx.program(vertex_shader=resources.glsl("fullscreen_vert"), fragment_shader=t.preamble + t.source)
    keep = bind(prog)
    fbo = ctx.simple_framebuffer((1, 1), components=4, dtype="f4")
    fbo.use()
    fbo.clear()
    ctx.vertex_array(prog, []).render(vertices=3)
    del keep
    return np.frombuffer(fbo.read(components=4, dtype="f4"), F32)


def test_lookups_with_real_3d_cube_and_depth_textures(shaderdbg_context):
    """texture3D, textureCube and shadow2D translated, on bound textures: the texels, the comparison."""
    import moderngl
    source = ("#version 120\nuniform sampler3D vol;\nuniform samplerCube sky;\nuniform sampler2DShadow depth;\n"
              "void main()\n{\n    gl_FragColor = vec4(texture3D(vol, vec3(0.25, 0.25, 0.75)).r,"
              " textureCube(sky, vec3(1.0, 0.0, 0.0)).g, shadow2D(depth, vec3(0.75, 0.25, 0.5)).r,"
              " shadow2D(depth, vec3(0.25, 0.25, 0.5)).a);\n}\n")
    volume = np.arange(8, dtype=F32).reshape(2, 2, 2) / 8          # [z, y, x]: texel (0, 0, 1) is 4/8
    faces = [np.full((1, 1, 4), (i + 1) / 8, F32) for i in range(6)]    # +X is face 0: 1/8
    depth = np.array([[0.25, 0.75], [0.25, 0.25]], F32)             # x = 1, y = 0 is 0.75

    def bind(prog):
        vol = shaderdbg_context.texture3d((2, 2, 2), 1, volume.tobytes(), dtype="f4")
        sky = shaderdbg_context.texture_cube((1, 1), 4, b"".join(f.tobytes() for f in faces), dtype="f4")
        dep = shaderdbg_context.depth_texture((2, 2), depth.tobytes())
        dep.compare_func = "<="
        for i, (tex, name) in enumerate(((vol, "vol"), (sky, "sky"), (dep, "depth"))):
            tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
            tex.use(i)
            prog[name].value = i
        return vol, sky, dep
    got = draw_translated(shaderdbg_context, source, bind)
    # shadow: the reference 0.5 <= 0.75 passes (1.0), luminance mode gives alpha 1
    np.testing.assert_array_equal(got, F32([volume[1, 0, 0], faces[0][0, 0, 1], 1.0, 1.0]))


# -- the state can be set; Mesa's own feeding of untranslated shaders cannot ----------------


def draw_untranslated(ctx, source: str):
    """Mesa compiles an untranslated #version 120 shader on a core context: its program and 1x1 output."""
    try:
        prog = ctx.program(vertex_shader=resources.glsl("fullscreen_vert"), fragment_shader=source)
    except Exception as e:  # moderngl raises a plain Error; another driver may refuse legacy GLSL
        pytest.skip(f"this driver does not compile #version 120 on a core context: {str(e)[:80]}")
    fbo = ctx.simple_framebuffer((1, 1), components=4, dtype="f4")
    fbo.use()
    fbo.clear()
    ctx.vertex_array(prog, []).render(vertices=3)
    return prog, np.frombuffer(fbo.read(components=4, dtype="f4"), F32)


def test_a_set_value_takes_effect_where_mesa_gives_no_way_to_set_it(gl, shaderdbg_context, shader_file):
    """Untranslated, Mesa feeds gl_LightSource[0] its defaults and exposes nothing to change;
    translated, --set gl_LightSource[0].diffuse changes what the shader reads."""
    source = "#version 120\nvoid main()\n{\n    vec4 v = gl_LightSource[0].diffuse;\n    gl_FragColor = v;\n}\n"
    prog, mesa = draw_untranslated(shaderdbg_context, source)
    assert not [name for name in prog if "LightSource" in name]
    default = gl.inspect(shader_file(source), "v", size=(1, 1)).values[0, 0]
    given = gl.inspect(shader_file(source), "v", set={"gl_LightSource[0].diffuse": "1,0.5,0.5,1"},
                       size=(1, 1)).values[0, 0]
    np.testing.assert_array_equal(default, mesa)
    np.testing.assert_array_equal(given, F32([1, 0.5, 0.5, 1]))
    assert not np.array_equal(given, mesa)


# Mesa's core context leaves halfVector and spotCosCutoff at 0 (it never runs the fixed-function
# update); the translation derives them as GL 2.1 does, so they are not compared with Mesa's
MESA_COMPARABLE = sorted(p for p in UNIFORM_CASES if not p.endswith(("halfVector", "spotCosCutoff", "scale")))


@pytest.mark.parametrize("path", MESA_COMPARABLE)
def test_defaults_match_what_mesa_feeds_an_untranslated_shader(gl, shaderdbg_context, shader_file, path):
    """The translation's defaults, products included, are the bits Mesa gives the untranslated shader."""
    widen = {"vec4": "v", "vec3": "vec4(v, 0.0)", "float": "vec4(v)"}[type_of(path)]
    source = (f"#version 120\nvoid main()\n{{\n    {type_of(path)} v = {path};\n"
              f"    gl_FragColor = {widen};\n}}\n")
    _, mesa = draw_untranslated(shaderdbg_context, source)
    ours = gl.inspect(shader_file(source), "gl_FragColor", size=(1, 1)).values[0, 0]
    np.testing.assert_array_equal(ours, mesa)


# -- errors and line numbers --------------------------------------------------------------


def test_a_compile_error_is_at_the_users_line_in_the_users_names(gl, shader_file):
    """The driver's message about a translated line names texture2D, and quotes the user's line."""
    path = shader_file("uniform sampler2D tex;\nvoid main()\n{\n    float k = 0.5;\n"
                       "    gl_FragColor = texture2D(tex, gl_TexCoord[0].x) * k;\n}\n")
    with pytest.raises(CompileError) as err:
        gl.inspect(path, "k", size=(1, 1))
    assert err.value.line == 5 and err.value.source_line == "    gl_FragColor = texture2D(tex, gl_TexCoord[0].x) * k;"
    assert "texture2D(sampler2D, float)" in err.value.message and "sdbg" not in str(err.value)


def test_an_error_on_the_first_declaration_line_quotes_the_users_text(gl, shader_file):
    """The translation's declarations share the first declaration's line; the error quotes the user's."""
    path = shader_file("varying vec3 n; float k = undefined_name;\nvoid main()\n{\n    gl_FragColor = vec4(n, k);\n}\n")
    with pytest.raises(CompileError) as err:
        gl.inspect(path, "n", size=(1, 1))
    assert err.value.line == 1 and err.value.source_line == "varying vec3 n; float k = undefined_name;"
    assert "sdbg" not in str(err.value)


def test_an_unknown_field_in_the_shader_names_the_close_match(gl, shader_file):
    """gl_LightSource[0].difuse in the source: the shader is at fault, at its line, with 'diffuse' offered."""
    path = shader_file("void main()\n{\n    gl_FragColor = gl_LightSource[0].difuse;\n}\n")
    with pytest.raises(CompileError, match="Did you mean diffuse") as err:
        gl.inspect(path, "gl_FragColor", size=(1, 1))
    assert err.value.line == 3


def test_an_unknown_name_among_the_inputs_lists_legacy_names(gl):
    """A scene typo is matched against the shader's names as the user knows them, not the translated ones."""
    with pytest.raises(shaderdbg.UnknownVariable) as err:
        gl.inspect(shader("bump_map.frag"), "diffuse", set={"LightDr": "0,0,1"}, size=(1, 1))
    assert "LightDir" in err.value.message and "sdbg" not in err.value.message


# -- the command line ---------------------------------------------------------------------




def test_cli_inspect_json_names_the_legacy_state(gl, tmp_path):
    """--json: held built-ins by their legacy names with how they got their value; what was translated."""
    image, tex = texels(tmp_path, NORMAL_MAP)
    out = json.loads(run("inspect", "diffuse", "--shader", shader("bump_map.frag"), "--set", "passcolor=0.5,0.75,1,0.5",
                         "--set", "LightDir=1,2,2", "--set", "gl_TexCoord[0]=0.25,0.5,0,1", "--texture",
                         f"BumpTex={image}", "--size", "1x1", "--json").stdout)
    assert out["variable"] == "diffuse" and out["held"]["gl_TexCoord[0]"]["how"] == "held"
    assert not any(k.startswith("sdbg") for k in out["held"])
    assert {t["name"] for t in out["legacy"]["translated"]} >= {"texture2D", "gl_TexCoord", "gl_FragColor", "varying"}
    assert out["legacy"]["version"] is None
    np.testing.assert_allclose(out["pixels"][0]["value"], bump_expected(tex)["diffuse"][0], atol=TEXEL_ATOL)


def test_cli_inspect_table_shows_defaults_derivations_and_translation(gl):
    """The terminal report says which built-ins were translated and where each state value came from."""
    out = run("inspect", "color", "--shader", shader("lighting.frag"), "--set", "normal=0,0,1",
              "--set", "gl_LightSource[0].position=0,3,4,0", "--at", "0,0", "--size", "1x1").stdout
    assert "translated from GLSL 120 to 3.30 core" in out
    assert "derived from" in out and "gl_LightSource[0].halfVector" in out and "gl_FrontMaterial.shininess" in out
    assert "gl_LightSourceParameters" in out   # what it became, in the translation table
    assert "sdbg" not in out                   # the state, and the translation, by the names GLSL gives them


def test_cli_vars_lists_legacy_builtins_by_the_names_to_set():
    """`vars` lists each legacy value the shader reads, with its default or what it derives from."""
    out = json.loads(run("vars", "--shader", shader("lighting.frag"), "--json").stdout)
    rows = {r["name"]: r for r in out["legacy"]}
    assert rows["gl_LightSource[0].halfVector"]["value"] == "derived from gl_LightSource[0].position"
    assert rows["gl_LightModel.ambient"]["kind"] == "legacy uniform"
    assert not any(r["name"].startswith("sdbg") for r in out["variables"])
    table = run("vars", "--shader", shader("lighting.frag")).stdout
    assert "legacy built-ins (GLSL 120)" in table and "gl_FrontMaterial.shininess" in table


def test_cli_bad_legacy_names_are_clear_errors(shader_file):
    """A misspelt field: in --set a usage error (2), in the shader its fault (4); close matches both times."""
    bad_set = run("inspect", "color", "--shader", shader("lighting.frag"), "--set", "gl_LightSource[0].difuse=1",
                  code=2)
    assert "Did you mean gl_LightSource[0].diffuse" in bad_set.stderr and "Traceback" not in bad_set.stderr
    path = shader_file("void main()\n{\n    gl_FragColor = gl_LightSource[0].difuse;\n}\n", name="lab.frag")
    bad_src = run("inspect", "gl_FragColor", "--shader", path, code=4)
    assert "lab.frag:3" in bad_src.stderr and "Did you mean diffuse" in bad_src.stderr


def test_the_first_declaration_line_holds_no_statement_of_the_users(gl):
    """The translation's helpers share line 1 of bump_map.frag; --line 1 still has no statement to capture."""
    with pytest.raises(shaderdbg.NoStatement) as err:
        gl.inspect(shader("bump_map.frag"), "diffuse", line=1, size=(1, 1))
    assert "uniform sampler2D BumpTex; //The bump-map" in err.value.message and "sdbg" not in err.value.message


def test_an_unknown_set_name_is_offered_the_legacy_paths_set_takes(gl):
    """Not the translated gl_LightSource.position (no index, not settable): gl_LightSource[0].position."""
    shader = str(SHADERS / "legacy" / "lighting.frag")
    out = run("inspect", "color", "--shader", shader, "--set", "u_light_position=1,2,3", code=2)
    assert "Did you mean gl_LightSource[0].position?" in out.stderr and "sdbg_" not in out.stderr
    run("inspect", "color", "--shader", shader, "--set", "gl_LightSource[0].position=1,2,3,0")   # as offered
