"""GLSL ES (WebGL 1 and 2), Shadertoy and Vulkan shaders: their translation to desktop GLSL, then real renders.

Pixel convention: arrays are (H, W, C), row 0 the bottom row (GL window coordinates).
Expected values are worked out in numpy from the held and swept inputs; they are chosen
to be exact in float32 (halves, quarters, small integers) unless a comparison says otherwise.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from shaderdbg import CompileError, State, Unsupported, dialects, load
from shaderdbg.check.run import Checker
from shaderdbg.dialects import mediump
from shaderdbg.errors import BadValue
from shaderdbg.report import data as report
from tests.conftest import SHADERS, run_cli

F32 = np.float32
DIALECTS = SHADERS / "dialects"


def shader(name: str) -> str:
    return str(DIALECTS / name)


def source(name: str) -> str:
    return (DIALECTS / name).read_text()


def image(tmp_path, rows, name="t.png") -> tuple[str, np.ndarray]:
    """An RGBA8 image given top row first, and its texels as float32 c/255 with row 0 at the bottom."""
    pixels = np.array(rows, np.uint8)
    path = tmp_path / name
    Image.fromarray(pixels).save(path)
    return str(path), pixels[::-1].astype(F32) / F32(255)


def ok(insp) -> None:
    assert np.all(insp.states == State.OK), insp.states


def same_lines(d: dialects.Dialect) -> None:
    """Every user line is on its own line in the translation (a new line may only follow the last)."""
    mine, theirs = d.user_source.splitlines(), d.source.splitlines()
    assert len(theirs) >= len(mine)
    assert theirs[len(mine):] == [] or d.name == "shadertoy"


# -- translation, no GL -------------------------------------------------------------------


def test_webgl1_goes_on_through_the_legacy_translation():
    d = dialects.translate(source("webgl1.frag"))
    assert (d.name, d.title, d.legacy) == ("es1", "GLSL ES 1.00", True)
    same_lines(d)
    # the ES-only extension directive is gone, its line kept (dFdx is core)
    assert d.source.splitlines()[1] == "" and "#extension" not in d.source
    info, translation, _ = dialects.parsed(source("webgl1.frag"), "webgl1.frag")
    assert translation is not None and info.version == 330
    assert "sdbg_gl_FragColor" in translation.source


def test_es1_extension_names_become_desktop_ones():
    src = ("#version 100\n#extension GL_EXT_shader_texture_lod : require\n#extension GL_EXT_frag_depth : enable\n"
           "precision mediump float; uniform sampler2D t;\n"
           "void main() { gl_FragColor = texture2DLodEXT(t, vec2(0.5), 0.0); gl_FragDepthEXT = 0.5; }\n")
    d = dialects.translate(src)
    assert "texture2DLod(t" in d.source and "gl_FragDepth = 0.5" in d.source and "EXT" not in d.source
    assert len(d.source.splitlines()) == len(src.splitlines())


def test_es3_runs_as_desktop_330_or_420_for_the_packing_functions():
    plain = "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"
    d = dialects.translate(plain)
    assert d.source.splitlines()[0] == "#version 330 core" and d.version == 330
    d = dialects.translate(source("webgl2.frag"))
    assert d.source.splitlines()[0] == "#version 420 core" and d.title == "GLSL ES 3.00"
    assert d.source.splitlines()[1:] == source("webgl2.frag").splitlines()[1:]


def test_gl_es_is_defined_in_every_es_dialect():
    src = ("void mainImage(out vec4 c, in vec2 p) {\n#ifdef GL_ES\n    const float s = 0.5;\n#else\n"
           "    float s = 0.5   // the other branch: never compiled on a phone, nor here\n#endif\n"
           "#if !defined(GL_ES) || GL_ES == 0\n    s = 2.0;\n#endif\n    c = vec4(s);\n}\n")
    lines = dialects.translate(src).source.splitlines()
    assert lines[1] == "#if 1" and lines[6] == "#if !1 || 1 == 0"
    es3 = dialects.translate("#version 300 es\n#ifndef GL_ES\nbroken\n#endif\nout vec4 o;\nvoid main() { o = vec4(1); }\n")
    assert es3.source.splitlines()[1] == "#if 0"


def test_framebuffer_fetch_is_refused_at_its_line():
    src = "#version 300 es\n#extension GL_EXT_shader_framebuffer_fetch : require\nvoid main() {}\n"
    with pytest.raises(Unsupported, match=r"<shader>:2: GL_EXT_shader_framebuffer_fetch reads the framebuffer"):
        dialects.translate(src)


def test_shadertoy_is_a_file_with_main_image_and_no_main():
    d = dialects.translate(source("shadertoy.frag"))
    assert d.name == "shadertoy" and d.preamble.startswith("#version 330 core\n")
    user = source("shadertoy.frag").splitlines()
    translated = d.source.splitlines()
    # only what the shader reads is declared, on the line of its first comment or declaration
    assert translated[0] == ("uniform vec3 iResolution; uniform float iTime; uniform int iFrame; "
                             "uniform vec4 iMouse; uniform sampler2D iChannel0; " + user[0])
    assert "iDate" not in d.source and "iChannel1" not in d.source
    assert translated[1:len(user)] == user[1:]
    assert "mainImage(sdbg_fragColor, gl_FragCoord.xy)" in "\n".join(translated[len(user):])
    assert set(d.inputs) == {"iResolution", "iTime", "iFrame", "iMouse"}
    # a uniform read only in a macro's body is declared too
    macro = dialects.translate("#define T (iTime * 2.0)\nvoid mainImage(out vec4 c, in vec2 p) { c = vec4(T); }\n")
    assert set(macro.inputs) == {"iTime"} and "uniform float iTime;" in macro.source
    # a shader with its own main that reads no Shadertoy uniform undeclared is an ordinary shader
    assert dialects.translate("void mainImage(out vec4 c, in vec2 p) { c = vec4(p, 0, 1); }\n"
                              "out vec4 o; void main() { mainImage(o, gl_FragCoord.xy); }\n") is None
    # one that does (an offline player's copy) is a Shadertoy pass with its own main
    own = dialects.translate(source("shadertoy.frag") + "out vec4 o; void main() { mainImage(o, gl_FragCoord.xy); }\n")
    assert own.name == "shadertoy" and "sdbg_fragColor" not in own.source and "uniform float iTime;" in own.source


def test_shadertoy_passes_other_than_image_are_refused():
    with pytest.raises(Unsupported, match="Sound pass"):
        dialects.translate("vec2 mainSound(int samp, float time) { return vec2(0.0); }\n")
    twice = "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n" * 2
    with pytest.raises(Unsupported, match=r"<shader>:2: a second mainImage.*multi-pass shaders are not supported"):
        dialects.translate(twice)


def test_vulkan_sets_push_constants_and_specialization_constants():
    d = dialects.translate(source("vulkan.frag"))
    assert d.name == "vulkan" and d.version == 450
    lines = d.source.splitlines()
    # the redeclaration goes on the line of the first declaration
    assert lines[2] == "layout(origin_upper_left) in vec4 gl_FragCoord;  const int TAPS = 4;"
    assert lines[4] == "layout(binding = 0, std140) uniform Material { vec4 tint; float scale; } material;"  # Vulkan's packing
    assert lines[5] == "layout(binding = 0) uniform sampler2D albedo;"
    assert lines[6] == " uniform Push {  vec4 color;  float exposure; } pc;"
    assert len(lines) == len(source("vulkan.frag").splitlines())
    assert {n: (s.id, s.type, s.default) for n, s in d.specs.items()} == {"TAPS": (0, "int", "4"),
                                                                         "BIAS": (1, "float", "0.25")}
    again = dialects.translate(source("vulkan.frag"), specialize={"TAPS": "8"})
    assert again.source.splitlines()[2].endswith(" const int TAPS = 8;")


def test_vulkan_vertex_indices_become_gl_ones():
    d = dialects.translate(source("vulkan.vert"), "vertex")
    assert "float(gl_VertexID)" in d.source and "float(gl_InstanceID)" in d.source
    assert "gl_FragCoord" not in d.source


def test_separate_images_and_samplers_become_combined_samplers():
    src = ("#version 450\nlayout(set = 0, binding = 0) uniform texture2D t;\n"
           "layout(set = 0, binding = 1) uniform sampler s;\nlayout(location = 0) out vec4 o;\n"
           "void main() { o = texture(sampler2D(t, s), vec2(0.5)); }\n")
    lines = dialects.translate(src).source.splitlines()
    assert lines[1:] == ["layout(binding = 0) uniform sampler2D t;", "", "layout(location = 0) out vec4 o;",
                         "void main() { o = texture(t, vec2(0.5)); }"]


def test_arrays_of_separate_images_and_a_debug_printf():
    src = ("#version 450\n#extension GL_EXT_debug_printf : enable\n"
           "layout(set = 1, binding = 0) uniform texture2D images[2];\n"
           "layout(set = 2, binding = 0) uniform sampler samplers[2];\nlayout(location = 0) out vec4 o;\n"
           "void main() { debugPrintfEXT(\"%f\", 1.0); o = texture(sampler2D(images[1], samplers[0]), vec2(0.5)); }\n")
    lines = dialects.translate(src).source.splitlines()
    assert lines[1:4] == ["", "layout(binding = 0) uniform sampler2D images[2];", ""]
    assert lines[5] == "void main() { 0; o = texture(images[1], vec2(0.5)); }"


@pytest.mark.parametrize("decl, match", [
    ("layout(input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput color;",
     r"<shader>:2: a subpass input \(input_attachment_index\)"),
    ("layout(set = 0, binding = 0) uniform sampler2D textures[];", r"<shader>:2: 'textures\[\]' is a bindless"),
    ("layout(set = 0, binding = 0) uniform sampler2D t[4]; void f(int i) { texture(t[nonuniformEXT(i)], "
     "vec2(0)); }", "nonuniformEXT indexes a bindless descriptor array"),
])
def test_what_opengl_cannot_express_is_refused(decl, match):
    with pytest.raises(Unsupported, match=match):
        dialects.translate(f"#version 450\n{decl}\nvoid main() {{}}\n")


def test_a_desktop_shader_is_no_dialect():
    assert dialects.translate("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n") is None
    assert dialects.translate("varying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0, 1); }\n") is None


# -- real renders -------------------------------------------------------------------------


def test_webgl1_values(gl, tmp_path):
    tex, texels = image(tmp_path, [[(0, 64, 0, 255), (0, 192, 0, 255)]])
    kw = dict(vary={"v_uv": ("0,0.5", "1,0.5")}, set={"u_gain": "2"}, textures={"u_tex": tex}, size=(2, 1))
    ramp = gl.inspect(shader("webgl1.frag"), "ramp", **kw)
    ok(ramp)
    # pixel centres: v_uv.x = 0.25, 0.75; times 2
    np.testing.assert_array_equal(ramp.values[..., 0], [[0.5, 1.5]])
    texel = gl.inspect(shader("webgl1.frag"), "texel", **kw)
    np.testing.assert_allclose(texel.values[0], texels[0], atol=1e-6)
    slope = gl.inspect(shader("webgl1.frag"), "slope", **kw)
    np.testing.assert_array_equal(slope.values[..., 0], [[1.0, 1.0]])      # d(ramp)/dx = 2 * 1/2
    out = gl.inspect(shader("webgl1.frag"), "gl_FragColor", **kw)
    np.testing.assert_allclose(out.values[0], np.stack([[0.5, 1.5], texels[0, :, 1], [1, 1], [1, 1]], -1),
                               atol=1e-6)


def test_webgl2_values_match_numpy_float16(gl, tmp_path):
    tex, texels = image(tmp_path, [[(51, 0, 0, 255), (204, 0, 0, 255)]])
    insp = gl.inspect(shader("webgl2.frag"), "halved", vary={"v_uv": ("0.1,0.3", "0.7,0.3")},
                      textures={"u_tex": tex}, size=(2, 1))
    ok(insp)
    uv = np.stack([[0.25, 0.55], [0.3, 0.3]], -1).astype(F32)        # 0.1 + 0.6 * (x + 0.5) / 2
    np.testing.assert_array_equal(insp.values[0], uv.astype(np.float16).astype(F32))
    # at texel centres (0.25, 0.75) linear filtering returns the texels themselves
    out = gl.inspect(shader("webgl2.frag"), "fragColor", vary={"v_uv": ("0,0.5", "1,0.5")},
                     textures={"u_tex": tex}, size=(2, 1), line=10)
    np.testing.assert_allclose(out.values[0, :, 2], [F32(0.2), F32(0.8)], atol=1e-6)


def test_webgl2_pair_with_its_vertex_stage(gl, shader_file):
    vert = shader_file("#version 300 es\nin vec3 a_position;\nin vec2 a_uv;\nout vec2 v_uv;\n"
                       "void main() { v_uv = a_uv * 2.0; gl_Position = vec4(a_position, 1.0); }\n", "pair.vert")
    insp = gl.inspect(shader("webgl2.frag"), "halved", vert=vert, mesh="quad", size=(4, 4))
    # the quad's uv at pixel centres is (x + 0.5) / 4, doubled; exact in half precision
    xs = (np.arange(4) + 0.5) / 4 * 2
    np.testing.assert_array_equal(insp.values[0, :, 0], xs.astype(F32))


def test_shadertoy_inputs_and_defaults(gl, tmp_path):
    tex, texels = image(tmp_path, [[(255, 128, 0, 255), (0, 0, 255, 255)],
                                   [(64, 64, 64, 255), (255, 255, 255, 255)]])
    size = (4, 2)
    uv = gl.inspect(shader("shadertoy.frag"), "uv", size=size)
    ok(uv)
    xs, ys = np.meshgrid(np.arange(4) + 0.5, np.arange(2) + 0.5)
    np.testing.assert_array_equal(uv.values, np.stack([xs / 4, ys / 2], -1).astype(F32))
    coord = gl.inspect(shader("shadertoy.frag"), "fragCoord", size=size)
    np.testing.assert_array_equal(coord.values, np.stack([xs, ys], -1))
    held = {n: e for n, e in json_held(uv).items()}
    assert held["iResolution"]["how"] == "default" and held["iResolution"]["value"] == [4.0, 4.0 / 2, 1.0]
    # iTime swept across x: w = 0.5 + 0.5 sin(2 t); the texture's texels times w
    w = gl.inspect(shader("shadertoy.frag"), "w", vary={"iTime": ("0", "2")}, size=size)
    t = 0.5 * (np.arange(4) + 0.5)
    np.testing.assert_allclose(w.values[0, :, 0], 0.5 + 0.5 * np.sin(2 * t), atol=2e-6)
    texel = gl.inspect(shader("shadertoy.frag"), "texel", textures={"iChannel0": tex}, size=(2, 2))
    np.testing.assert_allclose(texel.values, texels[..., :3], atol=1e-6)
    mouse = gl.inspect(shader("shadertoy.frag"), "mouse", set={"iMouse": "2,1,0,0"}, size=size, at=[(0, 0)])
    np.testing.assert_array_equal(mouse.at(0, 0).value, [0.5, 0.5])
    frame = gl.inspect(shader("shadertoy.frag"), "frame", set={"iFrame": "7"}, size=size, at=[(0, 0)])
    np.testing.assert_array_equal(frame.at(0, 0).value, [7.0])
    given = gl.inspect(shader("shadertoy.frag"), "uv", set={"iResolution": "8,8,1"}, size=size, at=[(1, 1)])
    np.testing.assert_array_equal(given.at(1, 1).value, [1.5 / 8, 1.5 / 8])


def json_held(insp) -> dict:
    return report.inputs(insp)


def test_shadertoy_channel_resolution_follows_the_bound_image(gl, tmp_path, shader_file):
    tex, _ = image(tmp_path, [[(0, 0, 0, 255)] * 3] * 2)
    path = shader_file("void mainImage(out vec4 c, in vec2 p) { vec3 r = iChannelResolution[0]; "
                       "c = texture(iChannel0, p / r.xy); }\n", "res.frag")
    insp = gl.inspect(path, "r", textures={"iChannel0": tex}, size=(1, 1))
    np.testing.assert_array_equal(insp.at(0, 0).value, [3, 2, 1])


def test_shadertoy_buffer_as_a_channel_is_refused(gl):
    with pytest.raises(Unsupported, match="Shadertoy buffer pass; multi-pass shaders are not supported"):
        gl.inspect(shader("shadertoy.frag"), "uv", textures={"iChannel0": shader("webgl1.frag")}, size=(1, 1))


def test_shadertoy_with_a_main_only_under_ifdef_gets_its_own(gl, shader_file):
    path = shader_file("void mainImage(out vec4 c, in vec2 p) { vec2 q = p / iResolution.xy; c = vec4(q, 0, 1); }\n"
                       "#ifdef PLAYER\nout vec4 o; void main() { mainImage(o, gl_FragCoord.xy); }\n#endif\n")
    insp = gl.inspect(path, "q", size=(2, 1))
    np.testing.assert_array_equal(insp.values[0], [[0.25, 0.5], [0.75, 0.5]])


def test_shadertoy_uniforms_come_before_code_under_an_ifdef(gl, shader_file):
    src = ("#define SMOOTH\n// noise, two ways\n#ifdef SMOOTH\nfloat n(vec2 p) { return texture(iChannel0, p).r; }\n"
           "#else\nfloat n(vec2 p) { return 0.0; }\n#endif\n"
           "void mainImage(out vec4 c, in vec2 p) { float v = n(p / iResolution.xy); c = vec4(v); }\n")
    d = dialects.translate(src)
    assert d.source.splitlines()[1].startswith("uniform vec3 iResolution; uniform sampler2D iChannel0; // noise")
    insp = gl.inspect(shader_file(src), "v", size=(1, 1))
    assert insp.at(0, 0).value[0] == 1.0          # the unbound channel reads white
    # never before #version or an #extension, even below a comment that precedes them
    vk = dialects.translate("// header\n#version 450\n#extension GL_ARB_separate_shader_objects : enable\n"
                            "// inputs\nlayout(set = 0, binding = 0) uniform sampler2D t;\n"
                            "layout(location = 0) out vec4 o;\nvoid main() { o = gl_FragCoord; }\n")
    assert vk.source.splitlines()[:4] == ["// header", "#version 450", "#extension GL_ARB_separate_shader_objects : "
                                          "enable", "layout(origin_upper_left) in vec4 gl_FragCoord; // inputs"]
def test_vulkan_values_and_respecialization(gl, tmp_path):
    tex, _ = image(tmp_path, [[(255, 255, 255, 255)]])
    given = {"material.scale": "0.5", "material.tint": "0,0,0,1", "pc.color": "1,2,3,4", "pc.exposure": "2"}
    level = gl.inspect(shader("vulkan.frag"), "level", set=given, size=(1, 1))
    assert level.at(0, 0).value[0] == F32((1 + 2 + 3 + 4) * 0.5 + 0.25)
    lit = gl.inspect(shader("vulkan.frag"), "lit", set=given, size=(1, 1))
    np.testing.assert_array_equal(lit.at(0, 0).value, np.array([1, 2, 3, 4], F32) * F32(5.25) * 2)
    # --set TAPS=8 compiles the shader again with 8 taps (an array sized by it), BIAS=1
    wider = gl.inspect(shader("vulkan.frag"), "level", set={**given, "TAPS": "8", "BIAS": "1"}, size=(1, 1))
    assert wider.at(0, 0).value[0] == F32(sum(range(1, 9)) * 0.5 + 1)
    held = json_held(wider)
    assert held["TAPS"] == {"type": "int", "how": "specialized", "storage": "const", "value": 8,
                            "note": "specialization constant 0"}
    assert json_held(level)["TAPS"]["how"] == "default"
    with pytest.raises(BadValue, match="cannot sweep specialization constant 'TAPS'"):
        gl.inspect(shader("vulkan.frag"), "level", vary={"TAPS": ("1", "4")}, size=(1, 1))


def test_vulkan_frag_coord_has_vulkan_origin(gl):
    insp = gl.inspect(shader("vulkan.frag"), "row", size=(1, 4))
    # GL row 0 is the bottom; Vulkan counts from the top
    np.testing.assert_array_equal(insp.values[:, 0, 0], [3.5, 2.5, 1.5, 0.5])


def test_vulkan_vertex_index_per_vertex(gl):
    insp = gl.inspect(None, "index", vert=shader("vulkan.vert"), mesh="triangle")
    np.testing.assert_array_equal(insp.values[:, 0], [0, 1, 2])
    insp = gl.inspect(None, "instance", vert=shader("vulkan.vert"), mesh="triangle")
    np.testing.assert_array_equal(insp.values[:, 0], [0, 0, 0])


def test_an_array_of_images_reads_the_default_texture(gl, shader_file):
    path = shader_file("#version 450\nlayout(set = 0, binding = 0) uniform texture2D images[2];\n"
                       "layout(set = 0, binding = 1) uniform sampler samplers[2];\nlayout(location = 0) out vec4 o;\n"
                       "void main() { vec4 t = texture(sampler2D(images[1], samplers[0]), vec2(0.5)); o = t; }\n")
    insp = gl.inspect(path, "t", size=(1, 1))
    np.testing.assert_array_equal(insp.at(0, 0).value, [1, 1, 1, 1])      # an unbound sampler reads white


def test_line_is_the_users_line_in_every_dialect(gl):
    # webgl1.frag line 9 (after a dropped #extension line): ramp = v_uv.x * u_gain
    ramp = gl.inspect(shader("webgl1.frag"), "ramp * 10.0", line=9, set={"v_uv": "0.25,0", "u_gain": "2"},
                      size=(1, 1))
    assert ramp.at(0, 0).value[0] == 5.0
    # shadertoy.frag line 7, in mainImage: right after uv is assigned
    uv = gl.inspect(shader("shadertoy.frag"), "uv", line=7, size=(2, 2), at=[(1, 0)])
    np.testing.assert_array_equal(uv.at(1, 0).value, [0.75, 0.25])


# -- the command line ---------------------------------------------------------------------


def run(*args, code=0):
    return run_cli(*args, code=code)


def test_cli_reports_the_dialect_and_its_inputs():
    r = run("inspect", "w", "--shader", shader("shadertoy.frag"), "--size", "2x2", "--at", "0,0",
            "--set", "iTime=0.25", "--json")
    doc = json.loads(r.stdout)
    assert doc["dialect"]["dialect"] == "shadertoy" and doc["held"]["iTime"]["value"] == 0.25
    assert doc["held"]["iResolution"]["how"] == "default"
    r = run("vars", "--shader", shader("vulkan.frag"), "--json")
    doc = json.loads(r.stdout)
    assert {row["name"] for row in doc["dialect"]["inputs"]} == {"TAPS", "BIAS"}
    assert "gl_FragCoord" not in {row["name"] for row in doc["variables"]}


def test_cli_errors_are_one_line_at_the_users_line(shader_file):
    bad = shader_file(source("shadertoy.frag").replace("pulse(iTime);", "pulse(iTime) + nope;"), "bad.frag")
    r = run("inspect", "uv", "--shader", bad, code=CompileError.exit_code)
    assert r.stderr.splitlines()[0] == (f"error: {bad}:8: fragment shader does not compile: `nope' undeclared"
                                        f"{dialects.model.COMMON}")
    sub = shader_file("#version 450\nlayout(input_attachment_index = 0, set = 0, binding = 0) uniform "
                      "subpassInput c;\nvoid main() {}\n", "sub.frag")
    r = run("vars", "--shader", sub, code=2)
    assert r.stderr.startswith(f"error: {sub}:2: a subpass input")
    assert "Traceback" not in r.stderr


def test_trace_of_a_shadertoy_shader_speaks_its_lines():
    doc = json.loads(run("trace", "--shader", shader("shadertoy.frag"), "--at", "1,1", "--size", "4x4",
                         "--json").stdout)
    uv = next(s for s in doc["steps"] if s["variable"] == "uv")
    assert (uv["line"], uv["value"]) == (7, [0.375, 0.375])       # fragCoord (1.5, 1.5) / (4, 4)
    call = next(s for s in doc["steps"] if s["kind"] == "call" and s["function"] == "pulse")
    assert call["text"] == source("shadertoy.frag").splitlines()[2].strip()     # not the declarations joined on


# -- --precision mediump=fp16 -------------------------------------------------------------

F16 = np.float16


def f16(v):
    """numpy's float16 of a float32 value (round to nearest even), back as float32."""
    with np.errstate(over="ignore"):
        return np.asarray(v, F32).astype(F16).astype(F32)


def test_mediump_rewrite_follows_the_operands_precision():
    info, wrapped = mediump.emulate(load(shader("mediump.frag")).info)
    lines = info.source.splitlines()
    assert lines[7] == "    float y = _sdbg_f16(_sdbg_f16(_sdbg_f16(x) * _sdbg_f16(x)) + _sdbg_f16(1.0));"
    assert lines[9] == "    highp float exact = h * h + 1.0;"            # highp operands: full precision
    assert lines[11] == "    w = _sdbg_f16(w + ( _sdbg_f16(0.1)));"
    assert lines[13] == "    float mixed = _sdbg_f16(h * _sdbg_f16(x));"  # a highp result stored at mediump
    assert len(lines) == len(source("mediump.frag").splitlines()) and wrapped == 20
    # a shader whose default is highp (and no mediump variable) is left as it is
    plain = load(shader("webgl2.frag")).info
    assert mediump.emulate(plain)[1] == 0


def test_mediump_values_match_numpy_float16(gl):
    xs = (0.1 + 19.9 * (np.arange(8) + 0.5) / 8).astype(F32)       # the sweep at pixel centres
    kw = dict(vary={"x": ("0.1", "20")}, set={"h": "0.3"}, size=(8, 1), precision="mediump=fp16")
    x16 = f16(xs)

    def got(name):
        insp = gl.inspect(shader("mediump.frag"), name, **kw)
        ok(insp)
        return insp.values[0, :, 0], insp.precision

    y, p = got("y")
    np.testing.assert_array_equal(y, f16(f16(x16 * x16) + F32(1)))
    assert p["mode"] == "mediump=fp16" and p["compared"] == 8 and p["changed"] > 0 and p["max_abs"] > 0
    far, _ = got("far")
    expected = f16(f16(x16 * F32(300)) * x16)
    assert np.isinf(expected[-1]) and np.isinf(far[-1])               # 300·x² beyond 65504 is +Inf at fp16
    np.testing.assert_array_equal(far, expected)
    exact, p = got("exact")
    np.testing.assert_array_equal(exact, np.full(8, F32(0.3) * F32(0.3) + F32(1)))
    assert p["changed"] == 0
    w, _ = got("w")
    np.testing.assert_array_equal(w, f16(x16 + f16(0.1)))
    r, _ = got("r")
    np.testing.assert_array_equal(r, f16(np.sqrt(x16)))
    mixed, _ = got("mixed")
    np.testing.assert_array_equal(mixed, f16(F32(0.3) * x16))


def test_mediump_on_the_bundled_shaders_a_tight_highlight_and_a_far_light(gl):
    # Blinn-Phong, shininess 256, the normal swept through the highlight: a desktop shader has no
    # precision statement, so its floats are taken as mediump
    scene = dict(set={"u_shininess": "256", "u_light_position": "0,0,10", "u_eye_position": "0,0,10",
                      "v_position": "0,0,0"}, vary={"v_normal": ("-0.05,0,1", "0.05,0,1")}, size=(16, 1))
    n = gl.inspect("blinn_phong", "n_dot_h", precision="mediump=fp16", **scene)
    ok(n)
    values = n.values[0, :, 0]
    np.testing.assert_array_equal(values, f16(values))       # every value is a half-precision number
    exact = gl.inspect("blinn_phong", "n_dot_h", **scene).values[0, :, 0]
    assert not np.array_equal(exact, f16(exact))
    assert len(set(values.tolist())) < len(set(exact.tolist()))   # near 1 the steps are 2^-11: pixels merge
    spec = gl.inspect("blinn_phong", "spec_power", precision="mediump=fp16", **scene)
    assert spec.precision["changed"] > 0 and spec.precision["max_rel"] > 0.05     # the highlight moves
    # a point light 300 away: d² = 90000 is beyond half precision's 65504, the light goes out
    far = dict(set={"u_light_position": "300,0,0", "v_position": "0,0,0", "v_normal": "1,0,0",
                    "u_attenuation": "1,0,1"}, size=(1, 1))
    full = gl.inspect("point_light", "attenuation", **far)
    assert full.at(0, 0).value[0] == F32(1) / F32(90001)
    half = gl.inspect("point_light", "attenuation", precision="mediump=fp16", **far)
    assert half.at(0, 0).value[0] == 0.0 and half.precision["changed"] == 1


def test_precision_option_on_the_command_line():
    r = run("inspect", "y", "--shader", shader("mediump.frag"), "--set", "x=0.3", "--size", "1x1",
            "--precision", "mediump=fp16")
    assert "mediump=fp16: 20 operations rounded to half precision; 1 of 1 pixels change, by up to" in \
        " ".join(r.stdout.split())
    r = run("inspect", "y", "--shader", shader("mediump.frag"), "--precision", "lowp=fp8", code=2)
    assert r.stderr.startswith("error: --precision takes mediump=fp16")


def test_check_at_mediump_says_which_steps_leave_the_paper(shaderdbg_inspector):
    [full] = Checker(shaderdbg_inspector).run([("ambient", None)])
    [half] = Checker(shaderdbg_inspector, precision="mediump=fp16").run([("ambient", None)])
    assert full.passed and not half.passed
    assert half.first_failure.variable == "global_term"
    # 11 significant bits against 24: errors of thousands of float32 ULP, far beyond GLSL's budget
    worst = {s.variable: max(r.verdict.max_error_ulp for r in s.results) for s in half.steps}
    assert all(w > 1000 for w in worst.values()), worst
