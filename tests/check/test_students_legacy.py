"""GLSL 1.x students against the papers (their fixed-function state as the paper's inputs), and steps that live
inside an expression: found there, judged by their values at their line, and diagnosed there."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from shaderdbg.check.correspond import interface
from shaderdbg.check.legacy_inputs import Route, apply, by_role, neutral
from shaderdbg.check.targets import bundled_stages
from shaderdbg.pipeline.shader import load
from shaderdbg.scene.spec import SceneSpec
from tests.conftest import checked_against
from tests.conftest import run_cli as run

SHADERS = Path(__file__).parent.parent / "shaders"


def path(name: str) -> str:
    return str(SHADERS / name)


def checked(file: str, against: str, *extra: str, code: int = 0) -> dict:
    return checked_against([file], against, *extra, code=code)


def rows(out: dict) -> dict[str, tuple]:
    return {m["paper"]: (m["student"], m["line"], m["how"], m.get("as")) for m in out["mapping"]}


def steps(out: dict) -> dict[str, dict]:
    return {s["step"]: s for s in out["steps"]}


# -- without GL: the routes ----------------------------------------------------------------------


def test_a_route_converts_as_fixed_function_gl_reads_the_value():
    assert Route(("gl_LightSource[0].position",), "neg_w0").convert("-0.5, 0.25, -1") == "0.5, -0.25, 1.0, 0.0"
    assert Route(("gl_LightSource[0].diffuse",), "w1").convert("1") == "1.0, 1.0, 1.0, 1.0"
    assert Route(("gl_TexCoord[0]",), "st01").sweep("0, 0.40625 : 1, 0.40625") == ("0.0, 0.40625, 0.0, 1.0",
                                                                                   "1.0, 0.40625, 0.0, 1.0")
    assert Route(("gl_FrontMaterial.shininess",), "same").convert(32) == 32.0


def test_roles_pick_the_fields_the_student_reads():
    """blinn_phong's one light colour is light 0's diffuse and specular (the paper has no separate light
    specular); its light position a point (w = 1); its scene ambient the light model's."""
    own = interface(bundled_stages("blinn_phong").fragment)
    found = by_role(list(own), own, load(path("students/legacy_blinn.frag"), "fragment"))
    assert found["u_light_color"] == Route(("gl_LightSource[0].diffuse", "gl_LightSource[0].specular"), "w1")
    assert found["u_light_position"] == Route(("gl_LightSource[0].position",), "w1")
    assert found["u_ambient"] == Route(("gl_LightModel.ambient",), "w1")
    assert found["u_shininess"] == Route(("gl_FrontMaterial.shininess",), "same")
    assert "u_eye_position" not in found and "v_normal" not in found


def test_a_diffuse_colour_no_paper_input_feeds_is_held_at_one():
    """diffuse's paper has one light colour and one material colour; routed to the light's alone, the
    material's diffuse that the student multiplies by is held at 1 (GL's 0.8 would scale the product)."""
    sh = load(path("students/legacy_diffuse.frag"), "fragment")
    probe = SceneSpec({"u_light_diffuse": "1, 0.5, 0.25"}, {}, {"u_light_direction": "0, 0, -1 : 0, 1, -1"})
    routes = {"u_light_diffuse": Route(("gl_LightSource[0].diffuse",), "w1"),
              "u_light_direction": Route(("gl_LightSource[0].position",), "neg_w0")}
    out = apply(probe, SceneSpec(), routes, neutral(routes, sh))
    assert out.set == {"gl_LightSource[0].diffuse": "1.0, 0.5, 0.25, 1.0", "gl_FrontMaterial.diffuse": "1, 1, 1, 1"}
    assert out.vary_y == {"gl_LightSource[0].position": ("-0.0, -0.0, 1.0, 0.0", "-0.0, -1.0, 1.0, 0.0")}


# -- GLSL 1.x students on GL -----------------------------------------------------------------------


@pytest.mark.parametrize("file, against, expected", [
    ("students/legacy_diffuse.frag", "diffuse", {
        "u_light_direction": ("gl_LightSource[0].position", 8, "legacy", "(−xyz, 0)"),
        "u_light_diffuse": ("gl_LightSource[0].diffuse", 10, "legacy", "(xyz, 1)"),
        "u_material_diffuse": ("gl_FrontMaterial.diffuse", 10, "legacy", "(xyz, 1)"),
        "v_normal": ("normal", 3, "name", None), "light_dir": ("L", 8, "value", None),
        "n_dot_l": ("lambert", 9, "value", None), "frag_color": ("gl_FragColor", 11, "value", None)}),
    ("students/legacy_blinn.frag", "blinn_phong", {
        "u_light_color": ("gl_LightSource[0].diffuse, gl_LightSource[0].specular", 16, "legacy", "(xyz, 1)"),
        "u_light_position": ("gl_LightSource[0].position", 10, "legacy", "(xyz, 1)"),
        "u_shininess": ("gl_FrontMaterial.shininess", 17, "legacy", None),
        "u_eye_position": ("eyePos", 5, "name", None), "half_vector": ("H", 12, "value", None),
        "spec_power": ("p", 17, "value", None), "color": ("amb + d + s", 19, "expression", None)}),
    ("students/legacy_ambient_colour.frag", "diffuse", {     # no field by its role: found by behaviour
        "u_material_diffuse": ("gl_FrontMaterial.ambient", 9, "value", "(xyz, 1)"),
        "diffuse": ("k * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.ambient.rgb", 9, "expression", None)}),
    ("students/legacy_textured.frag", "texture", {
        "v_uv": ("gl_TexCoord[0]", 6, "legacy", "(st, 0, 1)"), "u_texture": ("colorMap", 2, "value", None),
        "texel": ("texColor", 7, "value", None)}),
    ("students/legacy_grayscale.frag", "grayscale", {
        "u_texture": ("image", 3, "value", None), "gray": ("lum", 8, "value", None),
        "color": ("vec3(lum)", 9, "expression", None)}),
    ("legacy/texture.frag", "texture", {"v_uv": ("gl_TexCoord[0]", 4, "legacy", "(st, 0, 1)"),
                                        "u_texture": ("tex", 1, "name", None)}),
    ("legacy/sepia.frag", "sepia", {"gray": ("gray", 6, "name", None),
                                    "sepia": ("gray * vec3(1.2, 1.0, 0.8)", 7, "expression", None)}),
])
def test_glsl_1x_students_pass_with_their_fixed_function_fields_mapped(gl, file, against, expected):
    out = checked(path(file), against)
    assert {p: r for p, r in rows(out).items() if p in expected} == expected
    assert out["verdict"] == "pass" and out["first_failure"] is None
    for s in out["steps"]:          # every step judged on its values: GPU beside paper at its worst pixels
        assert s["verdict"] == "pass" and s["line"] and s["worst"], s["step"]
        for v in s["worst"]:
            assert v["gpu"] == pytest.approx(v["paper"], abs=1e-5)


def test_a_flipped_legacy_light_fails_at_its_line_as_a_flipped_direction(gl):
    """GL's w = 0 position points towards the light: negating it (taking it for the way the rays travel) is
    the student's bug, not a convention the mapping bends to."""
    out = checked(path("students/legacy_diffuse_flipped.frag"), "diffuse", code=1)
    assert rows(out)["u_light_direction"][:3] == ("gl_LightSource[0].position", 8, "legacy")
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == ("light_dir", "L", 8)
    assert out["diagnosis"]["kind"] == "negated" and "flipped direction" in failure["diagnosis"]
    assert steps(out)["normal"]["verdict"] == "pass"


def test_the_handouts_lighting_is_a_directional_light_where_blinn_phongs_is_a_point(gl):
    """The handout's lighting.frag lights from normalize(position.xyz): right for a directional light, not for
    blinn_phong's point light, so it diverges at light_dir (its normal is right)."""
    out = checked(path("legacy/lighting.frag"), "blinn_phong", code=1)
    assert steps(out)["normal"]["verdict"] == "pass"
    assert (out["first_failure"]["step"], out["first_failure"]["line"]) == ("light_dir", 9)


def test_map_gives_a_fixed_function_field_and_refuses_one_not_read(gl):
    out = checked(path("students/legacy_diffuse.frag"), "diffuse", "--map", "u_light_direction=gl_LightSource[0].position")
    assert rows(out)["u_light_direction"] == ("gl_LightSource[0].position", 8, "given", "(−xyz, 0)")
    assert out["verdict"] == "pass"
    bad = run("check", path("students/legacy_diffuse.frag"), "--against", "diffuse", "--map",
              "u_light_direction=gl_LightSource[1].position", code=2)
    (line,) = bad.stderr.strip().splitlines()
    assert line.startswith("error: --map u_light_direction=gl_LightSource[1].position:") and "does not read" in line


def test_grade_takes_glsl_1x_submissions(gl):
    rows_ = json.loads(run("grade", path("students/legacy_diffuse.frag"), path("students/legacy_diffuse_flipped.frag"),
                           "--against", "diffuse", "--json", code=1).stdout)
    verdicts = {Path(r["submission"]).name: r for r in rows_}
    assert verdicts["legacy_diffuse.frag"]["verdict"] == "pass"
    flipped = verdicts["legacy_diffuse_flipped.frag"]
    assert flipped["verdict"] == "fail" and flipped["first_failure"]["line"] == 8
    assert flipped["first_failure"]["kind"] == "negated"


# -- steps inside an expression --------------------------------------------------------------------


def test_steps_written_inline_are_found_as_expressions_and_judged_there(gl):
    out = checked(path("students/inline_diffuse.frag"), "diffuse")
    found = rows(out)
    assert found["light_dir"] == ("normalize(-lightDir)", 11, "expression", None)
    assert found["n_dot_l"] == ("max(dot(N, normalize(-lightDir)), 0.0)", 11, "expression", None)
    assert found["diffuse"] == ("max(dot(N, normalize(-lightDir)), 0.0) * Ld * Md", 11, "expression", None)
    n_dot_l = steps(out)["n_dot_l"]
    assert n_dot_l["student"] == "max(dot(N, normalize(-lightDir)), 0.0)" and n_dot_l["line"] == 11
    assert n_dot_l["verdict"] == "pass" and n_dot_l["worst"]       # judged on its own values
    assert out["verdict"] == "pass"
    text = " ".join(run("check", path("students/inline_diffuse.frag"), "--against", "diffuse").stdout.split())
    assert "in an expression" in text and "n_dot_l (max(dot(N, normalize(-lightDir)), 0.0))" in text


def test_an_inline_bug_fails_at_its_line_with_a_diagnosis(gl):
    out = checked(path("students/inline_unclamped.frag"), "diffuse", code=1)
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == ("n_dot_l", "dot(N, L)", 12)
    assert out["diagnosis"]["kind"] == "unclamped" and "missing max(…, 0.0)" in failure["diagnosis"]
    n_dot_l = steps(out)["n_dot_l"]
    assert n_dot_l["verdict"] == "fail" and min(v["gpu"][0] for v in n_dot_l["worst"]) < 0   # GPU below 0
    assert all(v["paper"][0] >= 0 for v in n_dot_l["worst"])                                 # the paper clamps


def test_map_names_an_expression_by_line_and_text(gl):
    out = checked(path("students/inline_diffuse.frag"), "diffuse", "--map", "n_dot_l=11:max(dot(N,normalize(-lightDir)),0.0)")
    assert rows(out)["n_dot_l"] == ("max(dot(N, normalize(-lightDir)), 0.0)", 11, "given", None)
    assert steps(out)["n_dot_l"]["verdict"] == "pass"
    bad = run("check", path("students/inline_diffuse.frag"), "--against", "diffuse", "--map", "n_dot_l=11:dot(N, L)",
              code=2)
    (line,) = bad.stderr.strip().splitlines()
    assert "line 11" in line and "has no sub-expression 'dot(N, L)'" in line and "normalize(-lightDir)" in line
    past = run("check", path("students/inline_diffuse.frag"), "--against", "diffuse", "--map", "n_dot_l=99:x", code=2)
    assert past.stderr.strip().endswith("inline_diffuse.frag has lines 1 to 13, not 99.")


def test_the_handouts_bump_pair_against_bump_directional_diverges_where_it_lights_a_point(gl):
    """Matched as a pair: the paper's direction of travel reaches gl_LightSource[0].position as (−xyz, 0); the
    handout's vertex stage subtracts the vertex from it (a point light), so its tangent frame agrees and its
    light vector does not."""
    (out,) = json.loads(run("check", path("legacy/bump_map.vert"), path("legacy/bump_map.frag"), "--against",
                            "bump_directional", "--json", code=1).stdout)["shaders"]
    mapping = {(m["stage"], m["paper"]): (m["student"], m["how"], m.get("as")) for m in out["mapping"]}
    assert mapping[("vertex", "u_light_direction")] == ("gl_LightSource[0].position", "legacy", "(−xyz, 0)")
    assert mapping[("vertex", "u_model")][:2] == ("gl_ModelViewMatrix", "role")
    verdicts = {(s["stage"], s["step"]): s["verdict"] for s in out["steps"]}
    assert verdicts[("vertex", "tangent")] == verdicts[("vertex", "bitangent")] == "pass"
    assert verdicts[("vertex", "to_light")] == "fail"
    # normalized, the point light's vector is right given the student's to_light: it costs nothing more
    v_light_dir = next(s for s in out["steps"] if (s["stage"], s["step"]) == ("vertex", "v_light_dir"))
    assert v_light_dir["verdict"] == "pass" and not v_light_dir["right"] and v_light_dir["given"]
    assert "sdbg_" not in json.dumps(out)
    run("inspect", "gl_Position", "--vert", path("legacy/bump_map.vert"), "--mesh", "triangle",
        "--set", "gl_ModelViewMatrix=1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1")     # the field shown is one --set takes


def test_the_handouts_lighting_sums_vec4_colours_so_its_alpha_is_three(gl):
    """Against ambient, lighting.frag's vec4 ambient terms agree in rgb (a vec4's rgb stands for the paper's
    vec3); its colour adds emission, global and light ambient with their alphas: alpha 3 where the paper's is 1."""
    out = checked(path("legacy/lighting.frag"), "ambient", code=1)
    found = rows(out)
    assert found["global_term"] == ("globalAmbient.rgb", 13, "value", None)
    assert found["light_term"] == ("ambient.rgb", 12, "value", None)
    assert steps(out)["global_term"]["verdict"] == "pass" and steps(out)["light_term"]["verdict"] == "pass"
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == ("frag_color", "color", 17)
    assert out["diagnosis"]["kind"] == "alpha" and "its alpha is 3 where the paper's is 1" in failure["diagnosis"]
