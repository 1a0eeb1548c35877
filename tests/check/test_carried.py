"""Marks carried forward: one slip fails first at its own line and costs only the steps it changes; strict cascades."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from shaderdbg.check.targets import bundled_stages
from shaderdbg.compare import paper as papers
from shaderdbg.compare.approx import exact
from shaderdbg.scene.spec import resolve
from tests.conftest import checked_against
from tests.conftest import run_cli as run

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"


def test_a_paper_step_is_worked_from_the_operands_it_is_handed():
    """``given`` hands later steps another value of a step: each later step is the paper's operation on it, the
    step itself keeps the paper's value."""
    own = bundled_stages("diffuse").fragment
    inputs = papers.Inputs.of_scene(resolve(own.info, own.default_scene))
    chain = papers.evaluate("diffuse", inputs)
    normal = chain.runs("normal")[-1].value
    flipped = exact(-normal.value)

    given = papers.evaluate("diffuse", inputs, lambda stage, name, run, value: flipped if name == "normal" else None)
    np.testing.assert_array_equal(given.runs("normal")[-1].value.value, normal.value)     # its own value stays
    light = chain.runs("light_dir")[-1].value.value
    want = np.maximum(np.sum(-normal.value * light, axis=-1, keepdims=True), 0.0)
    np.testing.assert_allclose(given.runs("n_dot_l")[-1].value.value, want, rtol=1e-12)
    assert not np.allclose(given.runs("n_dot_l")[-1].value.value, chain.runs("n_dot_l")[-1].value.value)


# (a hand-written student, the text of its one slip and what it wrote instead — None: the file holds the slip — the
# paper steps the slip changes)
SLIPS = {
    "no_normalize": ("diffuse_no_normalize.frag", "vec3 N = vNormal;", None, ["normal"]),
    "flipped_light": ("diffuse_flipped.frag", "vec3 L = normalize(lightDir);", None, ["light_dir"]),
    "flipped_view": ("blinn_own_names.frag", "normalize(eyePos - vPos)", "normalize(vPos - eyePos)", ["view_dir"]),
    "no_ambient": ("blinn_own_names.frag", "vec3 total = amb + diff + spec;", "vec3 total = diff + spec;",
                   ["color"]),
    "kd_in_specular": ("blinn_own_names.frag", "sp * lightColor * Ks", "sp * lightColor * Kd", ["specular"]),
    # a struct's member is written on its own line, and its negation is read back (reflect(-g.l, g.n))
    "member_flipped": ("phong_struct_locals.frag", "g.l = normalize(lightPos - fragPos);",
                       "g.l = normalize(fragPos - lightPos);", ["light_dir"]),
    "member_not_normalized": ("phong_struct_locals.frag", "g.l = normalize(lightPos - fragPos);",
                              "g.l = lightPos - fragPos;", ["light_dir"]),
    # the wrong colour in a term whose sub-expression, without it, agrees better than the term
    "kd_in_inlined_specular": ("phong_terse.frag", "* C * K;", "* C * D;", ["specular"]),
    # vec4 terms, an early return: the wrong half vector leaves one vec3 variable for four vec3 steps
    "half_l_minus_v": ("blinn_vec4_early.frag", "normalize(L + d.v)", "normalize(L - d.v)", ["half_vector"]),
    # an operand dropped: the step's variable reads only some of its operands
    "ambient_without_material": ("spot_copied.frag", "vec3 base = ambientLight * albedo;",
                                 "vec3 base = ambientLight;", ["ambient"]),
    "spot_not_applied": ("spot_copied.frag", "spot * lit * lampColor", "lit * lampColor", ["diffuse"]),
    # a step computed only in a ternary's arm; an assignment's whole right-hand side is its variable
    "fixed_exponent_in_an_arm": ("bump_inline.frag", "0.0), shine)", "0.0), 16.0)", ["spec_power"]),
    "wrong_expansion": ("bump_inline.frag", "vec3 bumped = (texel - 0.5) * 2.0;",
                        "vec3 bumped = texel * 2.0 - 0.5;", ["bump_normal"]),
    # the eye for the light in the diffuse term: the same as the paper with the two swapped, but for the names
    "n_dot_v_for_n_dot_l": ("phong_descriptive.frag", "max(dot(unitNormal, towardsLight), 0.0)",
                            "max(dot(unitNormal, towardsEye), 0.0)", ["n_dot_l"]),
    # a slip in the one term a factored sum does not fold in
    "specular_without_light": ("phong_descriptive.frag", "highlight * lightColour * materialSpecular",
                               "highlight * materialSpecular", ["specular"]),
    # the flipped ray is the light direction to the bit: which statements read which tells them apart
    "ray_flipped": ("spot_ray_first.frag", "vec3 ray = normalize(P0 - lamp);", "vec3 ray = normalize(lamp - P0);",
                    ["dir_to_surface"]),
    # a value written through a helper's out parameter is at the helper's line
    "flipped_in_an_out_helper": ("spot_out_helper.frag", "direction = normalize(to - from);",
                                 "direction = normalize(from - to);", ["light_dir"]),
    # a helper's parameter named as the step holds what main passes: main's line is the slip's
    "unclamped_passed_to_a_helper": ("phong_helper_params.frag", "float lambert = max(dot(N, L), 0.0);",
                                     "float lambert = dot(N, L);", ["n_dot_l"]),
    # one letter a name: `e` is the eye's, so N·V is the slip, not the light and the eye swapped
    "n_dot_v_in_letters": ("blinn_letters.frag", "max(dot(N, L), 0.0)", "max(dot(N, V), 0.0)", ["n_dot_l"]),
    # the lamp's position as the direction: N·L reads it, not the ray's difference traced inside another step
    "lamp_position_as_direction": ("spot_inline_normal.frag", "vec3 toLamp = normalize(lamp - P0);",
                                   "vec3 toLamp = normalize(lamp);", ["light_dir"]),
    # a macro, a helper's parameters, two declarations on one line, a sum a term a line: the statement is read
    # whole, the one of the two on the line that assigns the value
    "not_normalized_beside_another": ("blinn_macro_helper.frag", "vec3 n = normalize(normalIn);",
                                      "vec3 n = normalIn;", ["normal"]),
    "kd_in_a_term_of_a_split_sum": ("blinn_macro_helper.frag", "+ power * lampColor * glossColor;",
                                    "+ power * lampColor * baseColor;", ["specular"]),
    # the light's colour left out of a term: the term, not the sum that reads every operand and the other terms
    "light_left_out_of_a_term": ("blinn_macro_helper.frag", "+ power * lampColor * glossColor;",
                                 "+ power * glossColor;", ["specular"]),
    # a value copied first and normalized in place: the slip is in the copy's line, the normalize is right
    "flipped_before_normalized_in_place": ("diffuse_in_place.frag", "vec3 l = -lightDir;", "vec3 l = lightDir;",
                                           ["light_dir"]),
    # the bump normal used as the normal (its normalize left out) where a helper's struct parameter has main's name
    "bump_normal_not_normalized_in_a_helper": ("bump_struct_helpers.frag", "f.n = normalize((texel - 0.5) * 2.0);",
                                               "f.n = (texel - 0.5) * 2.0;", ["normal"]),
    # a flipped light where the copy returns early on its unclamped cosine: past the return the copy's cosine
    # cannot matter, so the output is not charged for it
    "flipped_before_an_early_return": ("guard_blinn_raw_cosine.frag", "normalize(lampPos - fragPos)",
                                       "normalize(fragPos - lampPos)", ["light_dir"]),
    # a cosine set in place under a guard: the step is its value once finished, the slip at the guarded line
    "flipped_in_place": ("guard_diffuse_reassigned.frag", "lambert = 0.0;", "lambert = -lambert;", ["n_dot_l"]),
    # a guard that is there but lets the highlight through where the surface is unlit: the guard's line
    "guard_lets_through": ("guard_phong_block.frag", "if (lit > 0.0) {", "if (lit >= 0.0) {", ["spec_power"]),
    # a ramp over a negative width beside a comparison of the same operands and a constant one: the ramp's line
    "ramp_over_a_negative_width": ("guard_spot_bool.frag", "(one - coneCos), 0.0", "(coneCos - one), 0.0",
                                   ["spot_ramp"]),
    # a colour summed one term at a time (`shade += …`): the value after each line is its own, a term the sum adds
    # is the step, and a term left out of the sum is where the sum starts
    "ambient_alone_summed": ("acc_blinn_summed.frag", "vec3 shade = ambientTerm * baseColour;",
                             "vec3 shade = ambientTerm;", ["ambient"]),
    "diffuse_without_light_summed": ("acc_blinn_summed.frag", "shade += lambert * lampColour * baseColour;",
                                     "shade += lambert * baseColour;", ["diffuse"]),
    "sum_started_from_zero": ("acc_blinn_summed.frag", "vec3 shade = ambientTerm * baseColour;",
                              "vec3 shade = vec3(0.0);", ["color"]),
    "spot_sum_started_from_zero": ("acc_spot_summed.frag", "vec3 total = u_ambient * u_diffuse_color;",
                                   "vec3 total = vec3(0.0);", ["color"]),
    # the output's rgb written on one line, its alpha on the next: the colour's line is the rgb's
    "ambient_left_out_of_rgb": ("acc_phong_channels.frag", "frag_color.rgb = a + d + s;", "frag_color.rgb = d + s;",
                                ["color"]),
}
AGAINST = {"diffuse_no_normalize.frag": "diffuse", "diffuse_flipped.frag": "diffuse",
           "blinn_own_names.frag": "blinn_phong", "phong_struct_locals.frag": "phong", "phong_terse.frag": "phong",
           "blinn_vec4_early.frag": "blinn_phong", "spot_copied.frag": "spot_light", "bump_inline.frag": "bump_map",
           "phong_descriptive.frag": "phong", "spot_out_helper.frag": "spot_light",
           "spot_ray_first.frag": "spot_light", "phong_helper_params.frag": "phong",
           "blinn_letters.frag": "blinn_phong", "spot_inline_normal.frag": "spot_light",
           "blinn_macro_helper.frag": "blinn_phong", "diffuse_in_place.frag": "diffuse",
           "bump_struct_helpers.frag": "bump_map",
           "guard_diffuse_reassigned.frag": "diffuse", "guard_phong_block.frag": "phong",
           "guard_spot_bool.frag": "spot_light", "guard_blinn_raw_cosine.frag": "blinn_phong",
           "acc_blinn_summed.frag": "blinn_phong", "acc_phong_channels.frag": "phong",
           "acc_spot_summed.frag": "spot_light"}


@pytest.fixture(scope="module")
def slips(tmp_path_factory) -> dict[str, tuple[dict, int, list[str]]]:
    """Each slip checked (one check per paper, every copy in it): its entry, the slip's line, the steps changed."""
    folder = tmp_path_factory.mktemp("slips")
    paths, lines = {}, {}
    for name, (file, old, new, _) in SLIPS.items():
        source = (STUDENTS / file).read_text()
        assert source.count(old) == 1, name
        edited = source if new is None else source.replace(old, new)
        path = folder / f"{name}.frag"
        path.write_text(edited)
        paths.setdefault(AGAINST[file], []).append(str(path))
        lines[str(path)] = next(i + 1 for i, text in enumerate(edited.splitlines()) if (new or old) in text)
    found = {}
    for against, files in paths.items():
        out = json.loads(run("check", *files, "--against", against, "--jobs", "1", "--json", code=1).stdout)
        found.update({c["shader"]: c for c in out["shaders"]})
    return {name: (found[str(folder / f"{name}.frag")], lines[str(folder / f"{name}.frag")], SLIPS[name][3])
            for name in SLIPS}


@pytest.mark.parametrize("name", list(SLIPS))
def test_one_slip_fails_first_at_its_line_and_costs_only_its_steps(gl, slips, name):
    out, line, changed = slips[name]
    assert out["marking"] == "carried"
    assert (out["first_failure"]["step"], out["first_failure"]["line"]) == (changed[0], line)
    assert [s["step"] for s in out["steps"] if s["verdict"] == "fail"] == changed
    after = [s for s in out["steps"] if s["verdict"] == "pass" and not s["right"]]
    assert after, "no step after the slip inherits its error"
    for s in after:     # right only given the slip: said, naming the student's variables
        assert s["given"] and all(isinstance(n, str) for n in s["given"])


def test_a_wrong_alpha_set_apart_is_at_its_line_when_the_output_copies_it(gl, tmp_path):
    """``result.a = cosTheta; frag_color = result;``: the output is a plain copy, so the alpha's line is the slip's,
    and only the output's step fails (nothing reads it after)."""
    source = (STUDENTS / "acc_diffuse_alpha_apart.frag").read_text()
    path = tmp_path / "alpha_from_cosine.frag"
    path.write_text(source.replace("result.a = 1.0;", "result.a = cosTheta;"))
    out = checked_against([str(path)], "diffuse", code=1)
    line = next(i + 1 for i, text in enumerate(path.read_text().splitlines()) if "result.a = cosTheta;" in text)
    assert (out["first_failure"]["step"], out["first_failure"]["line"]) == ("frag_color", line)
    assert [s["step"] for s in out["steps"] if s["verdict"] == "fail"] == ["frag_color"]


def test_strict_marking_fails_every_step_after_the_slip(gl):
    """--marking strict judges each value against the paper's own chain: the flipped light fails every step after it."""
    out = checked_against([str(STUDENTS / "diffuse_flipped.frag")], "diffuse", "--marking", "strict", code=1)
    assert out["marking"] == "strict" and (out["first_failure"]["step"], out["first_failure"]["line"]) == (
        "light_dir", 14)
    assert [s["step"] for s in out["steps"] if s["verdict"] == "fail"] == ["light_dir", "n_dot_l", "diffuse",
                                                                         "frag_color"]
    assert all(not s["given"] for s in out["steps"])


def test_a_step_skipped_where_it_cannot_matter_is_judged_where_it_runs(gl, tmp_path):
    """A correct copy that returns early where the surface faces away never computes `diffuse` there: the
    step is judged where the copy computed it, and the output everywhere — so an early return at the wrong
    place still fails, at the output."""
    right = STUDENTS / "diffuse_early_return.frag"
    out = checked_against([str(right)], "diffuse")
    assert out["verdict"] == "pass" and [s["verdict"] for s in out["steps"]] == ["pass"] * 5
    wrong = tmp_path / "diffuse_early_return_wrong.frag"
    wrong.write_text(right.read_text().replace("if (NdotL <= 0.0)", "if (NdotL <= 0.5)"))
    out = checked_against([str(wrong)], "diffuse", code=1)
    assert [s["step"] for s in out["steps"] if s["verdict"] == "fail"] == ["frag_color"]
    assert out["first_failure"]["step"] == "frag_color"


def test_a_value_no_later_line_reads_is_not_judged_there(gl, tmp_path):
    """A correct copy leaves its cosine unclamped and returns early wherever it is not positive: the negative
    values are read by nothing but the guard, so the copy gets full marks; without the guard the sum reads them,
    and the unclamped cosine fails at its own line."""
    right = STUDENTS / "guard_blinn_raw_cosine.frag"
    out = checked_against([str(right)], "blinn_phong")
    assert out["verdict"] == "pass" and {s["verdict"] for s in out["steps"]} == {"pass"}
    wrong = tmp_path / "guard_blinn_unguarded.frag"
    wrong.write_text(right.read_text().replace("if (nDotL <= 0.0) {", "if (false) {"))
    out = checked_against([str(wrong)], "blinn_phong", code=1)
    assert (out["first_failure"]["step"], out["first_failure"]["line"]) == ("n_dot_l", 24)
