"""GLSL 1.x vertex + fragment pairs on GL: built-in attributes by meaning, GL 2.1's matrices by role, the
fixed-function state of both stages as the paper's inputs, built-in varyings; the handout's bump-mapping pair."""

from __future__ import annotations

from pathlib import Path

import pytest

from shaderdbg.check.legacy_inputs import ATTENUATION, Route, apply, unapply
from shaderdbg.scene.spec import SceneSpec
from tests.check.test_pairs import STUDENTS, beside_the_paper, rows
from tests.conftest import checked_against
from tests.conftest import run_cli as run

LEGACY = Path(__file__).parent.parent / "shaders" / "legacy"


def checked(paths: list[str], against: str, *extra: str, code: int = 0) -> dict:
    return checked_against((p if "/" in p else str(STUDENTS / p) for p in paths), against, *extra, code=code)


ATTENUATION_PATHS = tuple(p.replace("gl_LightSource.", "gl_LightSource[0].") for p in ATTENUATION)


def test_a_glsl1_gouraud_pair_with_its_own_names_passes_with_both_stages_mapped(gl):
    """gl_Vertex/gl_Normal by meaning, model and view as one gl_ModelViewMatrix, the projection inside
    ftransform()'s MVP, the light and material from gl_LightSource[0]/gl_FrontMaterial, the varying by value."""
    out = checked(["legacy_gouraud.vert", "legacy_gouraud.frag"], "gouraud")
    assert out["verdict"] == "pass" and out["first_failure"] is None
    r = rows(out)
    assert r[("vertex", "input", "a_position")] == ("gl_Vertex", "role")
    assert r[("vertex", "input", "a_normal")] == ("gl_Normal", "role")
    assert r[("vertex", "input", "u_model")] == r[("vertex", "input", "u_view")] == ("gl_ModelViewMatrix", "role")
    assert r[("vertex", "input", "u_projection")] == ("gl_ModelViewProjectionMatrix", "role")
    assert r[("vertex", "input", "u_light_position")] == ("gl_LightSource[0].position", "legacy")
    assert r[("vertex", "input", "u_light_color")] == ("gl_LightSource[0].diffuse", "legacy")
    assert r[("vertex", "input", "u_ambient")] == ("gl_LightModel.ambient", "legacy")
    assert r[("vertex", "input", "u_shininess")] == ("gl_FrontMaterial.shininess", "legacy")
    assert r[("fragment", "varying", "v_color")] == ("shade", "value")
    assert r[("vertex", "step", "view_dir")] == ("V", "value")
    assert r[("vertex", "step", "v_color")] == ("shade", "value")
    # GL 2.1 has no world space: the paper's world position is no step of the copy's
    assert r[("vertex", "step", "world_position")] == (None, "none")
    vertex = [s for s in out["steps"] if s["stage"] == "vertex" and s["worst"]]
    assert {s["step"] for s in vertex} >= {"eye_position", "normal", "light_dir", "specular", "v_color"}
    beside_the_paper(out, "gouraud")


def test_a_flipped_view_direction_fails_at_its_line_in_the_vertex_stage(gl):
    out = checked(["legacy_gouraud_flipped.vert", "legacy_gouraud.frag"], "gouraud", code=1)
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["stage"], failure["line"]) == ("view_dir", "V", "vertex", 9)
    assert "negation" in failure["diagnosis"] and "flipped direction" in failure["diagnosis"]


def test_map_gives_a_pair_a_field_its_vertex_stage_reads_and_refuses_one_neither_stage_reads(gl):
    out = checked(["legacy_gouraud.vert", "legacy_gouraud.frag"], "gouraud", "--map",
                  "u_light_position=gl_LightSource[0].position")
    assert out["verdict"] == "pass"
    assert rows(out)[("vertex", "input", "u_light_position")] == ("gl_LightSource[0].position", "given")
    bad = run("check", *(str(STUDENTS / f) for f in ("legacy_gouraud.vert", "legacy_gouraud.frag")), "--against",
              "gouraud", "--map", "u_light_position=gl_LightSource[0].spotDirection", code=2)
    (line,) = bad.stderr.strip().splitlines()
    assert line.startswith("error: ") and "does not read gl_LightSource[0].spotDirection" in line


def test_the_handouts_bump_pair_against_bump_point_agrees_up_to_its_missing_eye_vector(gl):
    """The handout's pair lights a point light in tangent space (bump_point's, component by component): its
    attributes, matrices, light and colour are GL's, its eye position (a vec3), tangent-space light direction and
    expanded normal agree with the paper; it has no eye direction (no specular): it fails first at `to_eye`."""
    out = checked([str(LEGACY / "bump_map.vert"), str(LEGACY / "bump_map.frag")], "bump_point", code=1)
    r = rows(out)
    assert r[("vertex", "input", "a_tangent")] == ("tangent", "role")
    assert r[("vertex", "input", "a_uv")] == ("gl_MultiTexCoord0", "role")
    assert r[("vertex", "input", "u_light_position")] == ("gl_LightSource[0].position", "legacy")
    assert r[("vertex", "input", "u_color")] == ("gl_Color", "legacy")
    assert r[("fragment", "input", "u_normal_map")] == ("BumpTex", "value")
    assert r[("fragment", "varying", "v_uv")] == ("gl_TexCoord[0]", "legacy")
    assert r[("fragment", "varying", "v_light_dir")] == ("LightDir", "value")
    assert r[("fragment", "varying", "v_eye_dir")] == (None, "none")
    verdicts = {(s["stage"], s["step"]): (s["student"], s["verdict"]) for s in out["steps"]}
    for stage, step, name in (("vertex", "tangent", "t"), ("vertex", "bitangent", "b"),
                              ("vertex", "v_light_dir", "LightDir"), ("vertex", "v_uv", "gl_TexCoord[0].st"),
                              ("fragment", "bump_normal", "BumpNorm"), ("fragment", "light_vec", "lVec")):
        assert verdicts[(stage, step)] == (name, "pass")
    # its eye position is a vec3, the paper's a point (w = 1)
    assert verdicts[("vertex", "eye_position")] == ("vec4(vVertex, 1.0)", "pass")
    assert verdicts[("vertex", "v_eye_dir")] == verdicts[("vertex", "to_eye")] == (None, "fail")
    failure = out["first_failure"]
    assert (failure["stage"], failure["step"], failure["student"]) == ("vertex", "to_eye", None)
    # the steps that agree, beside the paper at their worst vertex or pixel (the texel's is within a texel's
    # filtering, its budget: not compared here)
    agreed = dict(out, steps=[s for s in out["steps"] if s["verdict"] == "pass"
                              and (s["stage"] == "vertex" or s["step"] == "light_vec")])
    beside_the_paper(agreed, "bump_point")


# -- a point light's attenuation and a spot light's fields ----------------------------------------


def test_attenuation_and_spot_routes_convert_as_gl_2_1_reads_them():
    """k_c, k_l, k_q one field each; a spot's target is GL's direction from the light; the paper's cosine is
    GL's cut-off angle in degrees (GL derives spotCosCutoff back from it); read back as the paper's."""
    split = Route(ATTENUATION_PATHS, "split")
    assert split.values("1, 0.2, 0.1") == dict(zip(ATTENUATION_PATHS, (1.0, 0.2, 0.1)))
    aim = Route(("gl_LightSource[0].spotDirection",), "aim", "u_light_position")
    assert aim.values("0.5, 0.2, 0", "0, 0, 2") == {"gl_LightSource[0].spotDirection": "0.5, 0.2, -2.0"}
    cut = Route(("gl_LightSource[0].spotCutoff",), "degrees")
    assert cut.values(0.5) == {"gl_LightSource[0].spotCutoff": pytest.approx(60.0)}
    light = Route(("gl_LightSource[0].position",), "w1")
    routes = {"u_light_position": light, "u_attenuation": split, "u_spot_target": aim, "u_spot_arc": cut}
    paper = SceneSpec({"u_light_position": "0, 0, 2", "u_attenuation": "1, 0.2, 0.1", "u_spot_target": "0.5, 0.2, 0",
                       "u_spot_arc": 0.5})
    back = unapply(apply(paper, SceneSpec(), routes, []), SceneSpec(), routes).set
    assert back["u_attenuation"] == "1.0, 0.2, 0.1" and back["u_spot_target"] == "0.5, 0.2, 0.0"
    assert back["u_spot_arc"] == pytest.approx(0.5)


@pytest.mark.parametrize("file, against, expected", [
    ("legacy_point.frag", "point_light", {
        "u_attenuation": (", ".join(ATTENUATION_PATHS), "legacy", "x, y, z one a field"),
        "u_light_position": ("gl_LightSource[0].position", "legacy", "(xyz, 1)"),
        "light_distance": ("d", "value", None), "attenuation": ("att", "value", None)}),
    ("legacy_spot.frag", "spot_light", {
        "u_spot_target": ("gl_LightSource[0].spotDirection", "legacy", "minus the light's position"),
        "u_spot_arc": ("gl_LightSource[0].spotCutoff", "legacy", "acos, in degrees"),
        "u_smooth": ("soft", "value", None), "spot_dot": ("c", "value", None), "spot_rolloff": ("ramp", "value", None),
        "spot_factor": ("f", "value", None)}),
])
def test_glsl_1x_point_and_spot_lights_pass_with_gl_2_1s_fields_mapped(gl, file, against, expected):
    out = checked([file], against)
    assert out["verdict"] == "pass"
    found = {m["paper"]: (m["student"], m["how"], m.get("as")) for m in out["mapping"]}
    assert {p: r for p, r in found.items() if p in expected} == expected
    for s in out["steps"]:
        for v in s["worst"]:
            assert v["gpu"] == pytest.approx(v["paper"], abs=1e-5)


def test_an_attenuation_without_the_squared_distance_fails_at_its_line_in_the_quadratic_probes(gl):
    out = checked(["legacy_point_unsquared.frag"], "point_light", code=1)
    failure = out["first_failure"]
    assert (failure["step"], failure["line"]) == ("falloff", 12)
    assert "agrees with the paper's `falloff` in probes 'constant', 'linear'" in failure["diagnosis"]
    assert "'quadratic' (quadratic attenuation only)" in failure["diagnosis"]
