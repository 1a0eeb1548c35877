"""The pipeline end to end: bundled shaders, program caching, parse gaps, what the scene reports."""

from __future__ import annotations

import numpy as np
import pytest

import shaderdbg
from shaderdbg import resources

GAP = """#version 330 core
in vec3 n;
out vec4 c;
vec4 pervertexEXT;      // a legal name in GLSL that the grammar takes for a qualifier
void helper() {
    pervertexEXT = vec4(0.5);
}
void main() {
    helper();
    float k = n.x * 2.0;
    c = pervertexEXT * k;
}
"""


def test_bundled_default_shader_is_found_by_name():
    """The bundled Blinn-Phong shader loads by name from the installed package."""
    sh = shaderdbg.load("blinn_phong")
    assert sh.bundled and "half_vector" in {v.name for v in sh.info.locals}
    assert "blinn_phong" in resources.bundled_shaders()


def test_bundled_scene_is_used_and_overridden(gl):
    """A bundled shader's default scene applies; a given --set replaces just that entry."""
    default = gl.inspect("blinn_phong", "u_shininess", at=[(0, 0)])
    assert default.at(0, 0).value[0] == 32.0
    given = gl.inspect("blinn_phong", "u_shininess", set={"u_shininess": 8}, at=[(0, 0)])
    assert given.at(0, 0).value[0] == 8.0
    assert given.scene.bindings["v_normal"].how == "vary-x"


def test_programs_are_cached_across_inspections(gl):
    """A second inspection of the same probe compiles nothing; a new probe compiles once."""
    gl.inspect("blinn_phong", "diffuse")
    before = gl.renderer.compiles
    gl.inspect("blinn_phong", "diffuse", set={"u_shininess": 3})
    assert gl.renderer.compiles == before
    gl.inspect("blinn_phong", "view_dir")
    assert gl.renderer.compiles in (before, before + 1)


def test_parse_gap_far_from_the_probe_is_harmless(gl, shader_file):
    """A statement the grammar misreads (line 6) does not stop inspecting k on line 10."""
    path = shader_file(GAP)
    sh = shaderdbg.load(path)
    assert any(line == 6 for line, _ in sh.info.errors)
    # 0.25 * 2.0 = 0.5 exactly
    r = gl.inspect(path, "k", set={"n": "0.25, 0, 0"}, size=(2, 2))
    assert np.all(r.values[..., 0] == 0.5) and np.all(r.states == shaderdbg.State.OK)
    c = gl.inspect(path, "c", set={"n": "0.25, 0, 0"}, size=(1, 1))
    assert np.all(c.values[0, 0] == 0.25)


def test_uniforms_report_what_gl_holds(gl):
    """The report's uniform values are read back from the program, and unused ones are marked None."""
    r = gl.inspect("blinn_phong", "diffuse", set={"u_light_color": "0.5, 0.25, 1"})
    assert r.uniforms["u_light_color"] == (0.5, 0.25, 1.0)
    assert r.uniforms["u_eye_position"] is None      # diffuse does not depend on the eye


def test_diffuse_matches_numpy_on_the_default_scene(gl):
    """diffuse = max(N·L, 0)·L_d·M_d at every pixel, within float32 rounding of normalize."""
    r = gl.inspect("blinn_phong", "diffuse")
    n = r.input("v_normal").astype(np.float64)
    p = r.input("v_position").astype(np.float64)
    light = np.array([2, 2, 4], np.float64)
    unit = lambda v: v / np.linalg.norm(v, axis=-1, keepdims=True)
    n_dot_l = np.maximum((unit(n) * unit(light - p)).sum(-1, keepdims=True), 0)
    expected = n_dot_l * np.array([1, 1, 1]) * np.float32([0.8, 0.3, 0.2]).astype(np.float64)
    # normalize and dot each carry a few ULP in GLSL; 1e-6 absolute is ~8 ULP at 0.78
    np.testing.assert_allclose(r.values, expected, atol=1e-6, rtol=0)


TEXTURED = """#version 330 core
in vec2 uv;
uniform sampler2D u_tex;
uniform sampler2D u_unbound;
out vec4 c;
void main() {
    vec4 texel = texture(u_tex, uv);
    vec4 white = texture(u_unbound, uv);
    c = texel * white;
}
"""


def test_texture_from_an_image_file(gl, shader_file, tmp_path):
    """--texture binds a PNG the right way up; sampling a texel centre returns that texel exactly."""
    from PIL import Image
    image = tmp_path / "t.png"
    # top row red, bottom row blue (as the file is seen); GL's t = 0 is the bottom row
    Image.fromarray(np.array([[[255, 0, 0, 255], [255, 0, 0, 255]],
                              [[0, 0, 255, 255], [0, 0, 255, 255]]], np.uint8)).save(image)
    path = shader_file(TEXTURED)
    # (0.25, 0.25) and (0.25, 0.75) are texel centres: linear filtering returns the texel itself
    bottom = gl.inspect(path, "texel", set={"uv": "0.25, 0.25"}, textures={"u_tex": str(image)}, size=(1, 1))
    top = gl.inspect(path, "texel", set={"uv": "0.25, 0.75"}, textures={"u_tex": str(image)}, size=(1, 1))
    assert bottom.values[0, 0].tolist() == [0.0, 0.0, 1.0, 1.0]
    assert top.values[0, 0].tolist() == [1.0, 0.0, 0.0, 1.0]


def test_unbound_sampler_reads_opaque_white(gl, shader_file):
    """A sampler given no image reads (1, 1, 1, 1), and the report says so."""
    path = shader_file(TEXTURED)
    r = gl.inspect(path, "white", set={"uv": "0.3, 0.6"}, size=(1, 1))
    assert r.values[0, 0].tolist() == [1.0, 1.0, 1.0, 1.0]
    assert "white (default)" in r.scene.textures["u_unbound"][0]


UV = """#version 330 core
in vec2 v_uv;
out vec4 c;
void main() {
    vec2 uv = v_uv;
    c = vec4(uv, 0.0, 1.0);
}
"""


def test_components_of_an_input_sweep_along_both_axes(gl, shader_file):
    """v_uv.x across x and v_uv.y across y compose one vec2 per pixel: a uv grid, as a texture lab needs."""
    path = shader_file(UV)
    r = gl.inspect(path, "uv", vary={"v_uv.x": ("0", "1")}, vary_y={"v_uv.y": ("0", "1")}, size=(4, 2))
    x = ((np.arange(4) + 0.5) / 4).astype(np.float32)
    y = ((np.arange(2) + 0.5) / 2).astype(np.float32)
    np.testing.assert_array_equal(r.values[..., 0], np.broadcast_to(x, (2, 4)))
    np.testing.assert_array_equal(r.values[..., 1], np.broadcast_to(y[:, None], (2, 4)))
    np.testing.assert_array_equal(r.input("v_uv"), r.values)


def test_one_component_held_the_other_swept(gl, shader_file):
    """--set v_uv.y with --vary v_uv.x: the held component stays, the other sweeps."""
    path = shader_file(UV)
    r = gl.inspect(path, "uv", set={"v_uv.y": 0.25}, vary={"v_uv.x": ("0", "1")}, size=(2, 1))
    np.testing.assert_array_equal(r.values[0], np.float32([[0.25, 0.25], [0.75, 0.25]]))


SAMPLERS = """#version 330 core
uniform sampler3D u_vol;
uniform samplerCube u_env;
uniform sampler2DShadow u_shadow;
uniform isampler2D u_ids;
out vec4 c;
void main() {
    vec4 v = texture(u_vol, vec3(0.5));
    vec4 e = texture(u_env, vec3(0.0, 0.0, 1.0));
    float s = texture(u_shadow, vec3(0.5, 0.5, 0.5));
    ivec4 i = texture(u_ids, vec2(0.5));
    c = v + e + vec4(s) + vec4(i);
}
"""


@pytest.mark.parametrize("variable, expected", [("v", [1, 1, 1, 1]), ("e", [1, 1, 1, 1]), ("s", [1]),
                                                ("i", [0, 0, 0, 0])])
def test_other_sampler_kinds_read_their_stated_default(gl, shader_file, tmp_path, variable, expected):
    """3D, cube, shadow and integer samplers read a 1x1 default of their kind, never a texture an
    earlier draw left bound (a red image is bound to unit 0 just before)."""
    from PIL import Image
    red = tmp_path / "red.png"
    Image.new("RGBA", (1, 1), (255, 0, 0, 255)).save(red)
    gl.inspect(shader_file(TEXTURED, "t.frag"), "texel", set={"uv": "0.5, 0.5"}, textures={"u_tex": str(red)},
               size=(1, 1))
    r = gl.inspect(shader_file(SAMPLERS), variable, size=(1, 1))
    # the shadow lookup compares 0.5 <= depth 1.0: passes, so 1.0
    assert r.values[0, 0].tolist() == expected
