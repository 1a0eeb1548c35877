"""The legacy pre-pass without GL: translated text, the name mapping, the fixed-function state in numpy.

Expected state values are worked out here from OpenGL 2.1's defaults as the issue
lists them and the fixed-function formulas, in float64, never copied from a run.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shaderdbg import BadValue, CompileError, UnknownVariable, UsageError, legacy
from shaderdbg.scene.spec import SceneSpec
from shaderdbg.syntax.tree import parse, syntax_tree
from tests.conftest import SHADERS

LEGACY = SHADERS / "legacy"


def read(name: str) -> str:
    return (LEGACY / name).read_text()


def identifiers(source: str) -> set[str]:
    """Every identifier of the source, by the parse tree."""
    data = source.encode()
    stack, out = [syntax_tree(source).root_node], set()
    while stack:
        n = stack.pop()
        if n.type == "identifier":
            out.add(data[n.start_byte:n.end_byte].decode())
        stack.extend(n.children)
    return out


# -- the translated text ------------------------------------------------------------------


@pytest.mark.parametrize("name", ["bump_map.frag", "texture.frag", "sepia.frag", "lighting.frag",
                                  "bump_map.vert", "texture.vert"])
def test_every_user_line_stays_on_its_line(name):
    """Edits add no newline; a line with nothing legacy on it is left exactly as it was."""
    stage = "vertex" if name.endswith(".vert") else "fragment"
    source = read(name)
    t = legacy.translate(source, stage)
    mine, theirs = source.splitlines(), t.source.splitlines()
    assert len(theirs) == len(mine)
    legacy_words = set(legacy.BUILTINS[stage]) | {"varying", "attribute", "ftransform", "#version"} \
        | set(legacy.library().helpers)
    for n, (a, b) in enumerate(zip(mine, theirs), 1):
        touched = any(w in a for w in legacy_words) or n == 1 + source[:parse(source).first_declaration].count("\n")
        if not touched:
            assert a == b, f"line {n} changed: {a!r} -> {b!r}"


def test_version_line_becomes_core_in_place():
    """#version 120 is replaced on its own line; nothing goes before the source."""
    t = legacy.translate(read("lighting.frag"))
    assert t.source.splitlines()[0] == "#version 330 core" and t.preamble == "" and t.version == 120
    assert parse(t.source).version == 330


def test_no_version_gets_a_preamble_that_keeps_line_one():
    """A shader without #version (GLSL 1.10) compiles after a #version and a #line 1."""
    t = legacy.translate(read("bump_map.frag"))
    assert t.version is None and "#version" not in t.source
    assert t.preamble.splitlines() == ["#version 330 core", "#line 1 0"]


def test_core_shaders_are_not_translated():
    """#version 330 and later, and GLSL ES 3, go through as they are."""
    assert legacy.translate(read("bump_map_core.frag")) is None
    assert legacy.translate("#version 300 es\nvoid main() {}\n") is None
    assert legacy.translate("#version 130\nvoid main() { gl_FragColor = vec4(1.0); }\n") is not None


def test_comments_and_lookalike_identifiers_are_untouched():
    """Only the built-in identifiers change: not comments, strings of them or names containing them."""
    source = ("#version 120\n"
              "// gl_Color and gl_FragColor in a comment, texture2D too\n"
              "/* gl_LightSource[0].diffuse */ varying vec4 my_gl_Color;\n"
              "vec4 texture2Dish(vec4 c) { return c; }\n"
              "void main() { float gl_ColorCount = 1.0; gl_FragColor = texture2Dish(my_gl_Color) * gl_Color; }\n")
    with pytest.raises(CompileError):        # gl_ColorCount: a gl_ name no user may declare
        legacy.translate(source)
    source = source.replace("gl_ColorCount", "colorCount")
    lines = legacy.translate(source).source.splitlines()
    assert lines[1] == "// gl_Color and gl_FragColor in a comment, texture2D too"
    assert lines[2].startswith("/* gl_LightSource[0].diffuse */ ") and lines[2].endswith(" in vec4 my_gl_Color;")
    assert lines[3] == "vec4 texture2Dish(vec4 c) { return c; }"
    assert lines[4] == ("void main() { float colorCount = 1.0; "
                        "sdbg_gl_FragColor = texture2Dish(my_gl_Color) * sdbg_gl_Color; }")


@pytest.mark.parametrize("name", ["bump_map.frag", "lighting.frag", "bump_map.vert", "texture.vert"])
def test_new_names_never_start_with_gl(name):
    """After translation the only gl_ identifiers left are core built-ins (gl_Position)."""
    stage = "vertex" if name.endswith(".vert") else "fragment"
    left = {i for i in identifiers(legacy.translate(read(name), stage).source) if i.startswith("gl_")}
    assert left <= legacy.CORE
    assert any(i.startswith("sdbg_gl_") for i in identifiers(legacy.translate(read(name), stage).source))


def test_fragment_builtins_become_declarations():
    """varying -> in; gl_FragColor/gl_FragData outputs; gl_TexCoord sized by its highest index; uniforms."""
    source = ("varying vec3 n;\nvoid main() {\n"
              "    gl_FragData[1] = gl_TexCoord[0] + gl_TexCoord[2] * gl_LightSource[1].diffuse;\n"
              "    gl_FragColor = gl_Color + gl_SecondaryColor + vec4(gl_FogFragCoord) + gl_Fog.color;\n}\n")
    t = legacy.translate(source)
    first = t.source.splitlines()[0]
    for decl in ("out vec4 sdbg_gl_FragData[2];", "in vec4 sdbg_gl_TexCoord[3];", "in vec4 sdbg_gl_Color;",
                 "in vec4 sdbg_gl_SecondaryColor;", "in float sdbg_gl_FogFragCoord;", "out vec4 sdbg_gl_FragColor;",
                 "uniform sdbg_gl_LightSourceParameters sdbg_gl_LightSource[2];",
                 "uniform sdbg_gl_FogParameters sdbg_gl_Fog;", "struct sdbg_gl_LightSourceParameters {"):
        assert decl in first
    assert first.endswith(" in vec3 n;")
    dynamic = legacy.translate("void main() { int i = 1; gl_FragColor = gl_TexCoord[i]; }\n")
    assert "in vec4 sdbg_gl_TexCoord[8];" in dynamic.source


def test_constants_and_redeclarations():
    """gl_MaxLights becomes its number; a GLSL 1.20 redeclaration of gl_TexCoord sizes the declaration."""
    source = "varying vec4 gl_TexCoord[4];\nvoid main() { gl_FragColor = gl_TexCoord[0] * float(gl_MaxLights); }\n"
    t = legacy.translate(source)
    assert "in vec4 sdbg_gl_TexCoord[4];" in t.source and "float(8)" in t.source
    assert "varying" not in t.source and len(t.source.splitlines()) == 2


def test_texture_functions_become_helpers():
    """Each legacy lookup calls a helper of its own name; bias overloads only in fragment shaders."""
    names = sorted(legacy.library().helpers)
    calls = " ".join(f"{n}(s, p);" for n in names)
    t = legacy.translate(f"void main() {{ {calls} }}\n")
    for n in names:
        assert f"sdbg_{n}(s, p);" in t.source
        assert f"vec4 sdbg_{n}(" in t.source
    assert "sdbg_bias" in t.source
    v = legacy.translate(f"void main() {{ {calls} gl_Position = vec4(0.0); }}\n", "vertex")
    assert "sdbg_bias" not in v.source and "vec4 sdbg_texture2DLod(" in v.source
    assert {"texture1D", "texture2D", "texture2DProj", "texture3D", "textureCube", "shadow2D"} <= set(names)


@pytest.mark.parametrize("source, line, words", [
    ("void main() {\n    gl_FragColor = gl_LightSource[0].difuse;\n}\n", 2, ["difuse", "Did you mean diffuse?"]),
    ("void main() {\n    gl_FragColor = vec4(gl_FrontMaterial.shinyness);\n}\n", 2, ["Did you mean shininess?"]),
    ("void main() {\n\n    gl_FragColr = vec4(1.0);\n}\n", 3, ["gl_FragColr", "Did you mean gl_FragColor"]),
    ("void main() {\n    gl_FragColor = gl_Vertex;\n}\n", 2, ["vertex-shader built-in"]),
    ("void main() {\n    gl_FragColor = gl_ClipPlane[0];\n}\n", 2, ["does not translate"]),
    ("void main() {\n    gl_FragColor = gl_LightSource[8].diffuse;\n}\n", 2, ["out of range", "gl_LightSource[7]"]),
], ids=["field", "material-field", "name", "stage", "unsupported", "index"])
def test_a_legacy_name_the_shader_cannot_mean_is_its_fault(source, line, words):
    """A wrong legacy name is a compile error at the user's line, with close matches."""
    with pytest.raises(CompileError) as err:
        legacy.translate(source, name="lab.frag")
    assert err.value.line == line and err.value.path == "lab.frag"
    assert err.value.source_line == source.splitlines()[line - 1]
    for w in words:
        assert w in err.value.message


def test_vertex_stage_translation_on_text():
    """The handout's vertex shader: attribute -> in, varying -> out, ftransform(), the attributes."""
    t = legacy.translate(read("bump_map.vert"), "vertex")
    text = t.source
    for decl in ("in vec4 sdbg_gl_Vertex;", "in vec3 sdbg_gl_Normal;", "in vec4 sdbg_gl_MultiTexCoord0;",
                 "in vec4 sdbg_attr_gl_Color;", "out vec4 sdbg_gl_TexCoord[1];", "uniform mat3 sdbg_gl_NormalMatrix;",
                 "uniform mat4 sdbg_gl_ModelViewProjectionMatrix;", "uniform mat4 sdbg_gl_ModelViewMatrix;"):
        assert decl in text
    lines = text.splitlines()
    assert lines[0].startswith("struct ") and lines[0].endswith("out vec4 passcolor; //The vertex color passed")
    assert lines[3] == "in vec3 tangent;"
    assert lines[8] == "    passcolor = sdbg_attr_gl_Color;"
    assert lines[10] == "    gl_Position = (sdbg_gl_ModelViewProjectionMatrix * sdbg_gl_Vertex);"
    assert lines[12] == "    gl_TexCoord[0] = gl_MultiTexCoord0;".replace("gl_", "sdbg_gl_")
    assert all(not {"varying", "attribute"} & set(v.qualifier.split()) for v in parse(text).globals)
    assert "//Put the color in a varying variable" in text and "ftransform" not in text
    tm = legacy.translate(read("texture.vert"), "vertex").source
    assert "sdbg_gl_TextureMatrix[0] * sdbg_gl_MultiTexCoord0" in tm and "uniform mat4 sdbg_gl_TextureMatrix[1];" in tm
    front = legacy.translate("void main() { gl_FrontColor = gl_Color; gl_Position = ftransform(); }\n", "vertex")
    assert "out vec4 sdbg_gl_Color;" in front.source and "sdbg_gl_Color = sdbg_attr_gl_Color;" in front.source


# -- the name mapping ---------------------------------------------------------------------


def test_paths_messages_and_probes_map_both_ways():
    """Legacy paths, driver messages and probe expressions cross between the two namings."""
    t = legacy.translate(read("bump_map.frag"))
    assert t.core_path("gl_TexCoord[0]") == "sdbg_gl_TexCoord[0]" and t.core_path("LightDir") == "LightDir"
    assert t.legacy_path("sdbg_gl_TexCoord[0]") == "gl_TexCoord[0]"
    assert t.shown("0:8(25): error: no function sdbg_texture2D(sampler2D, float) for sdbg_gl_TexCoord") == \
        "0:8(25): error: no function texture2D(sampler2D, float) for gl_TexCoord"
    assert t.expression("texture2D(BumpTex, gl_TexCoord[0].xy).x") == "sdbg_texture2D(BumpTex, sdbg_gl_TexCoord[0].xy).x"
    assert t.expression("diffuse") == "diffuse"
    with pytest.raises(UsageError, match="does not use gl_FrontMaterial"):
        t.expression("gl_FrontMaterial.diffuse")
    with pytest.raises(UsageError, match="beyond gl_TexCoord"):
        t.expression("gl_TexCoord[1]")
    with pytest.raises(UsageError, match="Did you mean diffuse"):
        legacy.translate(read("lighting.frag")).expression("gl_LightSource[0].difuse")


def test_rows_name_what_to_set():
    """`vars` rows: each legacy value the shader reads by the name --set takes, its default or sources."""
    rows = {r["name"]: r for r in legacy.translate(read("lighting.frag")).rows()}
    assert rows["gl_LightSource[0].halfVector"]["value"] == "derived from gl_LightSource[0].position"
    assert rows["gl_FrontMaterial.shininess"]["value"] == "default 0"
    assert rows["gl_LightModel.ambient"]["value"] == "default 0.2, 0.2, 0.2, 1"
    assert rows["gl_FragColor"]["kind"] == "legacy output"
    assert rows["gl_FragColor"]["lines"] == [read("lighting.frag").splitlines().index("    gl_FragColor = color;") + 1]
    assert "gl_LightSource[0].spotCutoff" not in rows       # declared, not read
    bump = {r["name"] for r in legacy.translate(read("bump_map.frag")).rows()}
    assert bump == {"gl_TexCoord[0]", "texture2D", "gl_FragColor"}


# -- the fixed-function state --------------------------------------------------------------

#: OpenGL 2.1's initial state, as the issue lists it
GL21 = {
    "gl_LightSource[0].ambient": [0, 0, 0, 1], "gl_LightSource[0].diffuse": [1, 1, 1, 1],
    "gl_LightSource[0].specular": [1, 1, 1, 1], "gl_LightSource[3].diffuse": [0, 0, 0, 1],
    "gl_LightSource[3].specular": [0, 0, 0, 1], "gl_LightSource[0].position": [0, 0, 1, 0],
    "gl_LightSource[0].spotDirection": [0, 0, -1], "gl_LightSource[0].spotExponent": [0],
    "gl_LightSource[0].spotCutoff": [180], "gl_LightSource[0].constantAttenuation": [1],
    "gl_LightSource[0].linearAttenuation": [0], "gl_LightSource[0].quadraticAttenuation": [0],
    "gl_FrontMaterial.ambient": [0.2, 0.2, 0.2, 1], "gl_FrontMaterial.diffuse": [0.8, 0.8, 0.8, 1],
    "gl_FrontMaterial.specular": [0, 0, 0, 1], "gl_FrontMaterial.emission": [0, 0, 0, 1],
    "gl_FrontMaterial.shininess": [0], "gl_BackMaterial.diffuse": [0.8, 0.8, 0.8, 1],
    "gl_LightModel.ambient": [0.2, 0.2, 0.2, 1],
    "gl_ModelViewMatrix": np.eye(4).ravel(), "gl_TextureMatrix[5]": np.eye(4).ravel(),
}
# dyadic entries: every product, inverse and transpose below is exact in float64 and float32
MV = np.array([[0, -2, 0, 1], [2, 0, 0, 2], [0, 0, 4, -3], [0, 0, 0, 1]], np.float64)
P = np.array([[2, 0, 0, 0], [0, 4, 0, 0], [0, 0, -1, -0.5], [0, 0, -1, 0]], np.float64)


def colmajor(m) -> np.ndarray:
    return np.asarray(m, np.float64).T.ravel()


def state(given: dict, *paths):
    return legacy.fixed_function_state({k: np.asarray(v, np.float64) for k, v in given.items()}, paths)


@pytest.mark.parametrize("path", sorted(GL21))
def test_defaults_are_gl21(path):
    """Every value not given is OpenGL 2.1's initial one, as GL holds it: in single precision."""
    v = state({}, path)[path]
    assert v.how == "default"
    np.testing.assert_array_equal(v.value, np.float32(GL21[path]))


def test_spot_cos_cutoff_follows_spot_cutoff():
    """spotCosCutoff = cos(spotCutoff), and −1 for the 180 that means "no spotlight"."""
    assert state({}, "gl_LightSource[2].spotCosCutoff")["gl_LightSource[2].spotCosCutoff"].value[0] == -1
    got = state({"gl_LightSource[2].spotCutoff": [60]}, "gl_LightSource[2].spotCosCutoff")
    v = got["gl_LightSource[2].spotCosCutoff"]
    assert v.how == "derived" and v.sources == ("gl_LightSource[2].spotCutoff",)
    assert v.value[0] == np.cos(np.radians(60.0))


@pytest.mark.parametrize("position", [(0, 0, 1, 0), (3, 0, 4, 0), (0, 2, 0, 1), (0, 0, -1, 0)])
def test_half_vector_follows_position_and_the_eye(position):
    """halfVector = normalize(normalize(position.xyz) + (0, 0, 1)), w 1 (a zero sum stays zero, as in Mesa)."""
    p = np.array(position[:3], np.float64)
    s = p / np.linalg.norm(p) + [0, 0, 1]
    expected = np.append(s / np.linalg.norm(s) if np.linalg.norm(s) else s, 1.0)
    v = state({"gl_LightSource[1].position": position}, "gl_LightSource[1].halfVector")["gl_LightSource[1].halfVector"]
    np.testing.assert_allclose(v.value, expected, rtol=0, atol=1e-15)


def test_products_follow_light_and_material():
    """Light products = light × material per rgb with the material's alpha; sceneColor = Ga·Ma + Me."""
    given = {"gl_LightSource[1].diffuse": [0.5, 0.25, 1, 0.5], "gl_FrontMaterial.diffuse": [0.5, 0.5, 0.25, 0.75],
             "gl_LightModel.ambient": [0.5, 0.5, 0.5, 1], "gl_FrontMaterial.emission": [0.125, 0, 0, 1]}
    got = state(given, "gl_FrontLightProduct[1].diffuse", "gl_FrontLightProduct[1].ambient",
                "gl_FrontLightModelProduct.sceneColor", "gl_BackLightProduct[0].specular")
    np.testing.assert_array_equal(got["gl_FrontLightProduct[1].diffuse"].value, [0.25, 0.125, 0.25, 0.75])
    np.testing.assert_array_equal(got["gl_FrontLightProduct[1].ambient"].value, [0, 0, 0, 1])  # light 1 ambient 0
    ga_ma = 0.5 * np.float64(np.float32(0.2))         # model ambient × the default material ambient
    np.testing.assert_array_equal(got["gl_FrontLightModelProduct.sceneColor"].value,
                                  [ga_ma + 0.125, ga_ma, ga_ma, 0.75])
    np.testing.assert_array_equal(got["gl_BackLightProduct[0].specular"].value, [0, 0, 0, 1])
    assert set(got["gl_FrontLightProduct[1].diffuse"].sources) == {"gl_LightSource[1].diffuse",
                                                                   "gl_FrontMaterial.diffuse"}


def test_matrices_follow_model_view_and_projection():
    """MVP = P·MV, gl_NormalMatrix = transpose(inverse(mat3(MV))), and each matrix's inverse/transpose."""
    given = {"gl_ModelViewMatrix": colmajor(MV), "gl_ProjectionMatrix": colmajor(P)}
    names = ["gl_ModelViewProjectionMatrix", "gl_NormalMatrix", "gl_ModelViewMatrixInverse",
             "gl_ModelViewMatrixTranspose", "gl_ModelViewMatrixInverseTranspose", "gl_ProjectionMatrixInverse",
             "gl_ModelViewProjectionMatrixInverse", "gl_TextureMatrixInverse[2]"]
    got = {k: v.value for k, v in state(given, *names).items()}
    inv = np.linalg.inv
    np.testing.assert_array_equal(got["gl_ModelViewProjectionMatrix"], colmajor(P @ MV))
    np.testing.assert_array_equal(got["gl_NormalMatrix"], colmajor(inv(MV[:3, :3]).T))
    np.testing.assert_array_equal(got["gl_NormalMatrix"], colmajor([[0, -0.5, 0], [0.5, 0, 0], [0, 0, 0.25]]))
    np.testing.assert_array_equal(got["gl_ModelViewMatrixInverse"], colmajor(inv(MV)))
    np.testing.assert_array_equal(got["gl_ModelViewMatrixTranspose"], colmajor(MV.T))
    np.testing.assert_array_equal(got["gl_ModelViewMatrixInverseTranspose"], colmajor(inv(MV).T))
    np.testing.assert_array_equal(got["gl_ProjectionMatrixInverse"], colmajor(inv(P)))
    np.testing.assert_allclose(got["gl_ModelViewProjectionMatrixInverse"], colmajor(inv(P @ MV)), atol=1e-15)
    np.testing.assert_array_equal(got["gl_TextureMatrixInverse[2]"], np.eye(4).ravel())


def test_a_given_derived_value_wins_and_what_derives_from_it_follows():
    """Setting gl_NormalMatrix overrides the one from MV; setting MVP makes its inverse follow it."""
    normal = np.arange(9, dtype=np.float64)
    got = state({"gl_NormalMatrix": normal, "gl_ModelViewProjectionMatrix": colmajor(MV)},
                "gl_NormalMatrix", "gl_ModelViewProjectionMatrixInverse")
    assert got["gl_NormalMatrix"].how == "held"
    np.testing.assert_array_equal(got["gl_NormalMatrix"].value, normal)
    np.testing.assert_array_equal(got["gl_ModelViewProjectionMatrixInverse"].value, colmajor(np.linalg.inv(MV)))
    assert "gl_ProjectionMatrix" not in got


def test_derived_values_that_do_not_exist_say_what_to_set():
    """A singular model-view has no normal matrix; fog with end = start has no scale."""
    with pytest.raises(BadValue, match="singular.*set gl_NormalMatrix yourself"):
        state({"gl_ModelViewMatrix": np.zeros(16)}, "gl_NormalMatrix")
    with pytest.raises(BadValue, match="set gl_Fog.scale yourself"):
        state({"gl_Fog.end": [0]}, "gl_Fog.scale")
    assert state({"gl_Fog.start": [0.5], "gl_Fog.end": [2.5]}, "gl_Fog.scale")["gl_Fog.scale"].value[0] == 0.5


# -- scenes in legacy names ---------------------------------------------------------------


def test_prepare_renames_and_holds_the_state_the_shader_reads():
    """Legacy names become translated ones; every declared value is held; given ones win."""
    t = legacy.translate(read("lighting.frag"))
    spec, probe, st = t.prepare(SceneSpec(set={"normal": "0,0,1", "gl_LightSource[0].position": "0,3,4,0",
                                               "gl_FrontMaterial.shininess": 64}), "gl_LightSource[0].halfVector")
    assert probe == "sdbg_gl_LightSource[0].halfVector" and st.probe == "gl_LightSource[0].halfVector"
    assert spec.set["normal"] == "0,0,1" and spec.set["sdbg_gl_FrontMaterial.shininess"][0] == 64
    s = np.array([0, 0.6, 0.8]) + [0, 0, 1]
    np.testing.assert_array_equal(spec.set["sdbg_gl_LightSource[0].halfVector"],
                                  np.append(s / np.linalg.norm(s), 1).astype(np.float32))
    np.testing.assert_array_equal(spec.set["sdbg_gl_LightModel.ambient"], np.float32([0.2, 0.2, 0.2, 1]))
    assert st.values["gl_LightSource[0].halfVector"].how == "derived"


def test_prepare_holds_builtin_inputs_at_gl_initial_values_unless_given():
    """gl_TexCoord[0] is (0, 0, 0, 1) unless set or swept; a swept one is left to the sweep."""
    t = legacy.translate(read("bump_map.frag"))
    spec, _, st = t.prepare(SceneSpec(), "diffuse")
    np.testing.assert_array_equal(spec.set["sdbg_gl_TexCoord[0]"], [0, 0, 0, 1])
    assert st.defaulted == {"gl_TexCoord[0]"}
    spec, _, st = t.prepare(SceneSpec(vary={"gl_TexCoord[0]": ("0,0,0,1", "1,0,0,1")}), "diffuse")
    assert "sdbg_gl_TexCoord[0]" in spec.vary and "sdbg_gl_TexCoord[0]" not in spec.set and not st.defaulted


@pytest.mark.parametrize("given, error, words", [
    ({"gl_LightSource[0].difuse": "1"}, UnknownVariable, ["Did you mean gl_LightSource[0].diffuse"]),
    ({"gl_LightSourc[0].diffuse": "1"}, UnknownVariable, ["Did you mean gl_LightSource[0].diffuse"]),
    ({"gl_FragColor": "1"}, BadValue, ["output"]),
    ({"gl_LightSource[8].diffuse": "1"}, BadValue, ["gl_LightSource[7]"]),
    ({"gl_LightSource.diffuse": "1"}, BadValue, ["name an element"]),
    ({"gl_FrontMaterial.shininess": "1,2"}, BadValue, ["takes 1 components"]),
], ids=["field", "name", "output", "index", "no-index", "value"])
def test_prepare_says_what_is_wrong_with_a_legacy_name(given, error, words):
    """A bad legacy name or value is a usage error naming the close matches."""
    t = legacy.translate(read("lighting.frag"))
    with pytest.raises(error) as err:
        t.prepare(SceneSpec(set=given), "color")
    for w in words:
        assert w in err.value.message


def test_a_sweep_that_a_derived_value_would_have_to_follow_is_refused():
    """Sweeping position while the shader reads halfVector would leave halfVector behind: refused."""
    t = legacy.translate(read("lighting.frag"))
    with pytest.raises(BadValue, match="sweep gl_LightSource\\[0\\].halfVector itself"):
        t.prepare(SceneSpec(vary={"gl_LightSource[0].position": ("0,0,1,0", "1,0,1,0")}), "color")
    with pytest.raises(BadValue, match="does not read"):
        t.prepare(SceneSpec(vary={"gl_LightSource[3].position": ("0,0,1,0", "1,0,1,0")}), "color")
    spec, _, _ = t.prepare(SceneSpec(vary={"gl_LightSource[0].halfVector": ("0,0,1,1", "1,0,1,1")}), "color")
    assert "sdbg_gl_LightSource[0].halfVector" in spec.vary


def test_prepare_stages_shares_one_state_and_leaves_the_varyings_to_the_vertex_stage():
    """With a legacy vertex stage: one fixed-function state for both stages, gl_TexCoord left to the
    rasterizer, gl_Color GL's current colour unless given, the mesh's attributes left to the mesh."""
    f, v = legacy.translate(read("bump_map.frag")), legacy.translate(read("bump_map.vert"), "vertex")
    mv = np.diag([2.0, 4.0, 1.0, 1.0])
    given = SceneSpec(set={"gl_ModelViewMatrix": ",".join(map(str, mv.T.ravel())), "LightDir": "1,0,0"})
    spec, probe, vertices, fs, vs = legacy.prepare_stages(f, v, given, "gl_TexCoord[0]", "vertex", {})
    assert probe == "sdbg_gl_TexCoord[0]" and vs.probe == "gl_TexCoord[0]" and vertices == {}
    assert not any(k.startswith("sdbg_gl_TexCoord") for k in spec.set) and not fs.defaulted
    np.testing.assert_array_equal(spec.set["sdbg_attr_gl_Color"], [1, 1, 1, 1])
    assert vs.defaulted == {"gl_Color"}
    assert not {"sdbg_gl_Vertex", "sdbg_gl_Normal", "sdbg_gl_MultiTexCoord0"} & set(spec.set)
    np.testing.assert_array_equal(spec.set["sdbg_gl_ModelViewMatrix"], mv.T.ravel().astype(np.float32))
    normal = np.linalg.inv(mv[:3, :3]).T
    np.testing.assert_array_equal(spec.set["sdbg_gl_NormalMatrix"], normal.T.ravel().astype(np.float32))
    assert vs.values["gl_NormalMatrix"].sources == ("gl_ModelViewMatrix",) and spec.set["LightDir"] == "1,0,0"
    spec, _, vertices, _, vs = legacy.prepare_stages(f, v, SceneSpec(vary={"gl_Color": ("0,0,0,1", "1,1,1,1")}),
                                                     "diffuse", "fragment", {"gl_Normal": "0,0,1;0,0,1;0,0,1"})
    assert "sdbg_attr_gl_Color" in spec.vary and "sdbg_attr_gl_Color" not in spec.set and not vs.defaulted
    assert vertices == {"sdbg_gl_Normal": "0,0,1;0,0,1;0,0,1"}
    with pytest.raises(BadValue, match="--vertex takes attributes"):
        legacy.prepare_stages(f, v, SceneSpec(), "n", "vertex", {"gl_ModelViewMatrix": "1;1;1"})


def test_link_sizes_declare_shared_arrays_alike():
    """A vertex shader writing gl_TexCoord[0..1] and a fragment shader reading gl_TexCoord[0]: both at 2."""
    f = legacy.translate(read("bump_map.frag"))
    v = legacy.translate("void main() { gl_TexCoord[0] = gl_MultiTexCoord0; gl_TexCoord[1] = gl_Vertex;\n"
                         "    gl_Position = ftransform(); }\n", "vertex")
    sizes = legacy.link_sizes(f, v)
    assert sizes == {"gl_TexCoord": 2} and legacy.link_sizes(f, None) == {}
    assert "in vec4 sdbg_gl_TexCoord[2];" in legacy.translate(read("bump_map.frag"), sizes=sizes).source
    assert legacy.link_sizes(legacy.translate(read("bump_map.frag"), sizes=sizes), v) == {}


def test_half_vector_formula_matches_the_spotlight_angle_it_implies():
    """The half vector of a light at 90° to the eye bisects them: 45° from each (a check on the formula)."""
    h = state({"gl_LightSource[0].position": [1, 0, 0, 0]}, "gl_LightSource[0].halfVector")
    hv = h["gl_LightSource[0].halfVector"].value[:3]
    assert math.isclose(float(np.dot(hv, [0, 0, 1])), math.cos(math.pi / 4), rel_tol=1e-15)
