"""Inputs matched by what they do, every recorded value a candidate step, one correspondence in every face.

The students here are correct shaders in the styles that a match by names and permutations failed:
Hungarian prefixes, single letters in one declaration list (nine vec3 uniforms: 60,480 assignments),
uniform structs, a struct local written field by field, GLSL 1.20, helpers whose parameters shadow
`main`'s names.
"""

from __future__ import annotations

import json

import pytest

from shaderdbg.check.correspond import correspond, interface
from shaderdbg.check.names import translate
from shaderdbg.check.targets import probe_scenes
from shaderdbg.check.values import declared
from shaderdbg.pipeline.inspector import Inspector
from shaderdbg.pipeline.shader import load
from shaderdbg.scene.spec import SceneSpec
from shaderdbg.testing import assert_paper
from tests.check.test_correspond import STUDENTS, checked, mapping
from tests.conftest import run_cli as run

BLINN_INPUTS = ("v_normal", "v_position", "u_light_position", "u_light_color", "u_eye_position", "u_ambient",
                "u_diffuse_color", "u_specular_color", "u_shininess")


def student(name: str) -> str:
    return str(STUDENTS / name)


def inputs_of(out: dict) -> dict[str, str]:
    return {p: s for p, (s, _) in mapping(out).items() if p in BLINN_INPUTS}


# -- without GL ----------------------------------------------------------------------------------


def test_a_uniform_struct_is_its_members_each_an_input():
    own = interface(load(student("blinn_uniform_structs.frag")))
    assert own["light.position"][0::2] == ("vec3", "uniform")
    assert own["material.shininess"][0::2] == ("float", "uniform")
    assert "light" not in own and own["fragNormal"][0::2] == ("vec3", "in")


def test_a_scene_renamed_onto_struct_members_and_roots():
    spec = SceneSpec({"u_light_position": "1,2,3", "u_lights[1].color": "1,1,1", "u_gone": 1}, {}, {}, {}, (4, 4))
    moved = translate(spec, {"u_light_position": "light.position", "u_lights": "lamps"})
    assert moved.set == {"light.position": "1,2,3", "lamps[1].color": "1,1,1"}


def test_a_map_may_name_any_value_by_where_it_is():
    """--map STEP=NAME takes the names a check shows: a member, one line's assignment, a helper's value per call."""
    info = load(student("blinn_helpers_accumulated.frag")).info
    assert all(declared(info, n) for n in ("result@17", "lambert()#2", "lambert:l#1", "l"))
    assert not any(declared(info, n) for n in ("nope()#1", "lambert:zz#1", "zz@3"))
    assert declared(load(student("blinn_struct_fields.frag")).info, "s.n")


# -- correct students pass whole -----------------------------------------------------------------


@pytest.mark.parametrize("file, expected", [
    ("blinn_hungarian.frag", dict(zip(BLINN_INPUTS, (
        "v3Normal", "v3Position", "g_v3LightPos", "g_v3LightColor", "g_v3EyePos", "g_v3Ambient", "g_v3Kd", "g_v3Ks",
        "g_fShininess")))),
    ("blinn_uniform_structs.frag", dict(zip(BLINN_INPUTS, (
        "fragNormal", "fragPos", "light.position", "light.color", "viewPos", "material.ambient", "material.diffuse",
        "material.specular", "material.shininess")))),
    ("legacy_blinn_letters.frag", dict(zip(BLINN_INPUTS, ("nrm", "pos", "l", "c", "e", "a", "d", "s", "k")))),
])
def test_a_correct_blinn_phong_in_another_style_passes_every_step(gl, file, expected):
    """No name is alike the paper's and the permutations of the vec3 uniforms are too many to try: each input
    is found by what it does, and every step passes in every probe scene."""
    out = checked(student(file), "blinn_phong")
    assert out["verdict"] == "pass" and out["first_failure"] is None
    assert inputs_of(out) == expected
    assert all(s["verdict"] == "pass" for s in out["steps"])


def test_struct_fields_written_one_by_one_are_steps(gl):
    """`s.n = normalize(vNorm);` is the paper's normal, captured and judged as the member it is."""
    out = checked(student("blinn_struct_fields.frag"), "blinn_phong")
    assert out["verdict"] == "pass"
    m = mapping(out)
    assert [m[p][0] for p in ("normal", "light_dir", "view_dir", "half_vector")] == ["s.n", "s.l", "s.v", "s.h"]


@pytest.mark.parametrize("file, names", [
    ("blinn_nine_vec3.frag", ("n0", "p", "l", "c", "e", "a", "d", "s", "k")),
    ("blinn_block_array.frag", ("fs_in.normal", "fs_in.position", "u[0]", "u[1]", "u[2]", "u[3]", "u[4]", "u[5]",
                                "shininess")),
])
def test_inputs_of_one_type_in_one_declaration_are_each_found(gl, file, names):
    """Nine vec3 uniforms for six paper ones (60,480 ways), the three decoys left over; an interface block's
    members and an array's elements, each an input of its own."""
    c = correspond(Inspector(), load(student(file)), "blinn_phong", probe_scenes("blinn_phong")[:2])
    assert {m.paper: m.student for m in c.inputs} == dict(zip(BLINN_INPUTS, names))
    assert all(m.how in ("value", "name") for m in c.inputs) and not c.ambiguities


def test_a_symmetric_product_is_reported_and_either_choice_scores_the_same(gl):
    """`lambert * sun.diffuse * albedo`: nothing tells L_d from M_d apart; the check says so with the --map that
    settles it, and passes whichever way round."""
    out = checked(student("diffuse_light_struct.frag"), "diffuse")
    assert out["verdict"] == "pass"
    assert any("--map u_light_diffuse=" in a for a in out["ambiguities"])
    swapped = checked(student("diffuse_light_struct.frag"), "diffuse", "--map", "u_light_diffuse=albedo",
                      "--map", "u_material_diffuse=sun.diffuse")
    assert swapped["verdict"] == "pass"
    assert [s["verdict"] for s in swapped["steps"]] == [s["verdict"] for s in out["steps"]]


# -- the same correspondence in every face -------------------------------------------------------


def test_assert_paper_finds_the_students_value_for_the_papers_step(gl):
    insp = assert_paper(student("blinn_hungarian.frag"), "n_dot_h", against="blinn_phong",
                        set={"u_shininess": 8})
    assert insp.variable == "fNdotH"
    with pytest.raises(AssertionError, match="Not equal to tolerance"):
        assert_paper(student("diffuse_flipped.frag"), "n_dot_l", against="diffuse")


def test_inspect_takes_a_bundled_scene_through_the_mapping(gl):
    """`--scene blinn_phong` on a student's shader: the paper's scene in the student's names, a paper step
    its value (the member of a struct local)."""
    out = json.loads(run("inspect", "half_vector", "--shader", student("blinn_struct_fields.frag"), "--scene",
                         "blinn_phong", "--size", "4x4", "--json").stdout)
    assert out["variable"] == "s.h" and out["size"] == [4, 4]
    assert out["inputs"]["uLight"] == [2.0, 2.0, 4.0] and out["inputs"]["vNorm"]["along"] == "x"
