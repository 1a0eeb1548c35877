"""Students' vertex + fragment pairs, spot lights and wrong constants on GL: both stages matched to the paper,
planted bugs at their line and stage, lighting at the wrong rate, fitted weights and exponents."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from shaderdbg.check import fits
from shaderdbg.check.interpolation import per_fragment, per_vertex
from shaderdbg.check.targets import paper_inputs, probe_scenes
from shaderdbg.compare import paper as papers
from shaderdbg.compare.paper.registry import RAN
from tests.conftest import checked_against
from tests.conftest import run_cli as run

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"


def student(name: str) -> str:
    return str(STUDENTS / name)


def checked(paths: list[str], against: str, code: int = 0) -> dict:
    return checked_against(map(student, paths), against, code=code)


def rows(out: dict) -> dict[tuple[str, str, str], tuple[str | None, str]]:
    return {(m["stage"], m["kind"], m["paper"]): (m["student"], m["how"]) for m in out["mapping"]}


def paper_of(against: str, probe: str):
    (scene,) = [p for p in probe_scenes(against) if p.name == probe]
    return papers.paper_of(against).evaluate(paper_inputs(against, scene))


def beside_the_paper(out: dict, against: str) -> None:
    """Every step's GPU value at its worst pixel (or vertex) is the paper's, worked here from the probe scene."""
    for s in out["steps"]:
        for v in s["worst"]:
            worked = paper_of(against, v["probe"])
            if s["stage"] == "vertex":
                assert v["vertex"] == v["x"] and v["y"] == 0
                want = worked.vertex.runs(s["step"])[-1].value.value[0, v["vertex"]]
            else:
                want = worked.runs(s["step"])[-1].value.value[v["y"], v["x"]]
            np.testing.assert_allclose(v["gpu"], want, rtol=1e-5, atol=1e-6)


# -- pairs that pass -----------------------------------------------------------------------------


def test_a_gouraud_pair_with_its_own_names_passes_with_both_stages_mapped(gl):
    """Attributes by what the mesh feeds them, matrices by role, uniforms by name and by value, the varying by the
    vertex output that holds it; the vertex steps per vertex (a helper's where it is called), then the fragment's."""
    out = checked(["gouraud_own_names.vert", "gouraud_own_names.frag"], "gouraud")
    assert out["verdict"] == "pass" and out["first_failure"] is None
    found = rows(out)
    inputs = {k[2]: v for k, v in found.items() if k[1] == "input" and k[0] == "vertex"}
    assert inputs == {
        "a_position": ("inPosition", "role"), "a_normal": ("inNormal", "role"), "u_model": ("model", "role"),
        "u_view": ("view", "role"), "u_projection": ("proj", "role"), "u_normal_matrix": ("normalMat", "role"),
        "u_light_position": ("lightPos", "name"), "u_light_color": ("lightColor", "name"),
        "u_ambient": ("ambientLight", "value"), "u_diffuse_color": ("Kd", "value"),
        "u_specular_color": ("Ks", "value"), "u_shininess": ("shininess", "name")}
    assert len([k for k in found if k[1] == "input"]) == 12        # the vertex stage declares them all
    assert found[("fragment", "varying", "v_color")] == ("shade", "value")
    assert found[("vertex", "step", "normal")] == ("N", "value")
    assert found[("vertex", "step", "n_dot_h")] == ("blinn", "value")
    assert found[("vertex", "step", "spec_power")] == ("sp", "value")
    assert found[("vertex", "step", "v_color")] == ("shade", "value")
    assert found[("fragment", "step", "frag_color")] == ("outColor", "value")
    order = [(s["stage"], s["step"], s["student"], s["line"]) for s in out["steps"]]
    assert [s[0] for s in order] == ["vertex"] * 14 + ["fragment"] * 2
    assert order[:3] == [("vertex", "world_position", "worldPos", 36), ("vertex", "eye_position", "eyePos", 37),
                         ("vertex", "clip_position", None, None)]       # gl_Position = proj * eyePos
    assert order[4] == ("vertex", "light_dir", "L", 22)      # in blinnPhong, called after N (line 38)
    beside_the_paper(out, "gouraud")


def test_a_phong_shading_pair_with_its_own_names_passes(gl, monkeypatch):
    out = checked(["phong_shading_own_names.vert", "phong_shading_own_names.frag"], "phong_shading")
    assert out["verdict"] == "pass"
    found = rows(out)
    assert found[("vertex", "input", "a_normal")] == ("vertexNormal", "role")      # a normal, though named vertex…
    assert found[("vertex", "input", "u_normal_matrix")] == ("uNormalMatrix", "role")
    assert found[("fragment", "input", "u_eye_position")] == ("cameraPos", "name")
    assert found[("fragment", "input", "u_shininess")] == ("specExponent", "value")
    assert found[("fragment", "varying", "v_normal")] == ("fragNormal", "value")
    assert found[("fragment", "varying", "v_position")] == ("fragPos", "value")
    assert found[("vertex", "step", "v_normal")] == ("fragNormal", "value")
    assert found[("fragment", "step", "reflect_dir")] == ("R", "value")
    assert found[("fragment", "step", "r_dot_v")] == ("RdotV", "value")       # in the helper
    beside_the_paper(out, "phong_shading")
    monkeypatch.setenv("COLUMNS", "200")       # the table whole, whatever the terminal
    text = " ".join(run("check", student("phong_shading_own_names.vert"), student("phong_shading_own_names.frag"),
                        "--against", "phong_shading").stdout.split())
    assert "vert u_normal_matrix input uNormalMatrix 10 by role" in text
    assert "frag v_normal varying fragNormal 5 by value" in text and "PASS:" in text


# -- bugs ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("vert, frag, against, step, variable, line, kind, text", [
    ("gouraud_no_normalize.vert", "gouraud_own_names.frag", "gouraud", "normal", "N", 38, "normalize",
     r"`N` is not unit length where the paper's `normal` is: length 2 at \(\d+, 0\) in probe 'squashed' — a missing "
     r"normalize\(\)"),
    ("phong_shading_no_normal_matrix.vert", "phong_shading_own_names.frag", "phong_shading", "v_normal", "fragNormal",
     20, "probes", r"`fragNormal` agrees with the paper's `v_normal` in probes 'default', 'perspective', 'behind', "
                   r"'shininess_64' but not in 'squashed' \(an ellipsoid"),
])
def test_a_vertex_stage_bug_fails_at_its_line_in_the_vertex_stage(gl, vert, frag, against, step, variable, line, kind,
                                                                  text):
    out = checked([vert, frag], against, code=1)
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"], failure["stage"]) == (step, variable, line, "vertex")
    assert failure["source"].endswith(vert) and failure["probe"] == "squashed"
    count = paper_of(against, "squashed").vertex.inputs.size[0]
    assert failure["pixels"] and all(y == 0 and 0 <= v < count for v, y in failure["pixels"])     # vertex indices
    assert re.search(text, failure["diagnosis"]), failure["diagnosis"]
    assert (out["diagnosis"]["kind"], out["diagnosis"]["line"]) == (kind, line)
    steps = [s["step"] for s in out["steps"]]
    assert all(s["verdict"] == "pass" for s in out["steps"][:steps.index(step)])


def test_gouraud_where_phong_shading_is_asked_is_lit_per_vertex(gl):
    out = checked(["gouraud_own_names.vert", "gouraud_own_names.frag"], "phong_shading", code=1)
    d = out["diagnosis"]
    assert (d["kind"], d["step"], d["student"], d["line"]) == ("per_vertex", "frag_color", "outColor", 10)
    assert d["text"].startswith("the lighting is computed per vertex and interpolated: `outColor` agrees with the "
                                "paper's `frag_color` worked at the vertices and interpolated between them")
    assert out["first_failure"]["diagnosis"] == d["text"]
    assert rows(out)[("fragment", "varying", "v_normal")] == (None, "none")     # it hands on no normal


def test_phong_shading_where_gouraud_is_asked_is_lit_per_fragment(gl):
    out = checked(["phong_shading_own_names.vert", "blinn_per_fragment.frag"], "gouraud", code=1)
    d = out["diagnosis"]
    assert (d["kind"], d["student"], d["line"]) == ("per_fragment", "outColor", 25)
    assert d["text"].startswith("the lighting is computed per fragment")


def test_the_other_rate_on_paper():
    """Gouraud's colour worked at the vertices and interpolated is its own paper; Phong shading's worked per
    fragment from interpolated attributes is its own (its vertex stage is affine), at the vertices it is not."""
    for probe in ("default", "squashed"):
        g = paper_of("gouraud", probe)
        again = per_vertex(papers.paper_of("gouraud"), g)["frag_color"].value
        sure = g.reached == RAN
        np.testing.assert_allclose(again.value[sure], g.runs("frag_color")[-1].value.value[sure], atol=1e-9)
        p = paper_of("phong_shading", probe)
        want, sure = p.runs("frag_color")[-1].value.value, p.reached == RAN
        np.testing.assert_allclose(per_fragment(papers.paper_of("phong_shading"), p)["frag_color"].value.value[sure],
                                   want[sure], atol=1e-6)
        apart = per_vertex(papers.paper_of("phong_shading"), p)["frag_color"].value.value[sure]
        assert np.abs(apart - want[sure]).max() > 0.1      # the highlight between the vertices is lost


# -- spot lights and wrong constants -------------------------------------------------------------


def test_a_spot_light_with_a_helper_passes_with_the_right_mapping(gl):
    out = json.loads(run("check", student("spot_own_names.frag"), "--against", "spot_light", "--json").stdout)
    (out,) = out["shaders"]
    assert out["verdict"] == "pass" and out["ambiguities"] == []
    found = {m["paper"]: (m["student"], m["how"]) for m in out["mapping"]}
    assert found["u_spot_arc"] == ("cosCutoff", "value") and found["u_smooth"] == ("softEdge", "value")
    assert found["u_spot_target"] == ("spotTarget", "name") and found["u_diffuse_color"] == ("albedo", "value")
    assert found["spot_dir"] == ("axis", "value") and found["spot_dot"] == ("c", "value")
    assert found["spot_cutoff"] == ("hard", "value") and found["spot_factor"] == ("cone", "value")
    # computed where main passes it, not at the helper's parameter that holds it
    assert found["dir_to_surface"] == ("normalize(posEye - lightPos)", "expression")


def test_fits_find_the_coefficients_and_only_when_they_differ():
    rng = np.random.default_rng(7)
    x = rng.uniform(0, 1, (50, 4))
    x[:, 3] = 1.0
    paper, mine = x @ [0.299, 0.587, 0.114, 0.0], x @ [0.2, 0.7, 0.1, 0.0]

    def close(a, b):
        return bool(np.all(np.abs(a - b) <= 1e-6 + 1e-5 * np.abs(b)))
    name, wa, wp = fits.weighted_sum(mine[:, None], paper[:, None], {"texel": x}, close)
    assert name == "texel"
    np.testing.assert_allclose(wa, [0.2, 0.7, 0.1, 0.0], atol=1e-9)
    np.testing.assert_allclose(wp, [0.299, 0.587, 0.114, 0.0], atol=1e-9)
    assert fits.weighted_sum(paper[:, None], paper[:, None], {"texel": x}, close) is None
    assert fits.weighted_sum(np.sin(9 * mine)[:, None], paper[:, None], {"texel": x}, close) is None
    b = rng.uniform(0.05, 0.95, (40, 1))
    probes = ["a"] * 20 + ["b"] * 20
    shin = np.where(np.array(probes)[:, None] == "a", 16.0, 64.0)
    name, ka, kp = fits.exponent(b ** 32.0, b ** shin, probes, {"n_dot_h": b}, close)
    assert name == "n_dot_h" and ka == pytest.approx({"a": 32.0, "b": 32.0}) and kp == pytest.approx({"a": 16, "b": 64})
    assert fits.exponent(b ** shin, b ** shin, probes, {"n_dot_h": b}, close) is None
    assert fits.by_value({"a": 32.0, "b": 32.0, "c": 8.0}) == "32 in 'a', 'b'; 8 in 'c'"


@pytest.mark.parametrize("args, message", [
    (["--map", "u_light_position=nothing"], r"unknown input or uniform of .*gouraud_own_names\.vert \+ "
                                            r".*gouraud_own_names\.frag .*'nothing'"),
    (["--map", "normal=zzz"], r"unknown variable of .*gouraud_own_names\.vert \(--map normal=…\) 'zzz'")])
def test_a_bad_map_of_a_pair_is_a_one_line_usage_error(gl, args, message):
    result = run("check", student("gouraud_own_names.vert"), student("gouraud_own_names.frag"), "--against",
                 "gouraud", *args, code=2)
    assert result.stderr.startswith("error:") and re.search(message, result.stderr) and "Traceback" not in result.stderr


def test_a_vertex_step_given_by_map_is_judged_there(gl):
    out = json.loads(run("check", student("gouraud_own_names.vert"), student("gouraud_own_names.frag"), "--against",
                         "gouraud", "--map", "normal=N", "--json").stdout)["shaders"][0]
    assert rows(out)[("vertex", "step", "normal")] == ("N", "given") and out["verdict"] == "pass"


def test_vert_names_the_vertex_stage_as_a_vert_path_does(gl):
    out = json.loads(run("check", student("gouraud_own_names.frag"), "--vert", student("gouraud_own_names.vert"),
                         "--against", "gouraud", "--json").stdout)["shaders"][0]
    assert out["verdict"] == "pass" and out["sources"]["vertex"].endswith("gouraud_own_names.vert")
    assert rows(out)[("fragment", "varying", "v_color")] == ("shade", "value")
    result = run("check", student("gouraud_own_names.frag"), "--vert", student("gouraud_own_names.vert"), code=2)
    assert result.stderr.startswith("error: --vert PATH is the vertex stage of a copy checked against a pair's paper")
