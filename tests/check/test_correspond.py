"""Students' shaders on GL: names matched to the paper's (by name, value or --map), planted bugs diagnosed, grade."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from shaderdbg import resources
from shaderdbg.check.correspond import correspond
from shaderdbg.check.names import translate
from shaderdbg.check.names import names_say, parse_maps, similarity, words
from shaderdbg.check.targets import probe_scenes
from shaderdbg.errors import BadValue
from shaderdbg.pipeline.inspector import Inspector
from shaderdbg.pipeline.shader import load
from shaderdbg.scene.spec import SceneSpec
from tests.conftest import checked_against
from tests.conftest import run_cli as run

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"


def student(name: str) -> str:
    return str(STUDENTS / name)


def checked(path: str, against: str, *extra: str, code: int = 0) -> dict:
    return checked_against([path], against, *extra, code=code)


def mapping(out: dict) -> dict[str, tuple[str | None, str]]:
    return {m["paper"]: (m["student"], m["how"]) for m in out["mapping"]}


# -- names, without GL ---------------------------------------------------------------------------


@pytest.mark.parametrize("a, b, score", [
    ("u_light_position", "uLightPosition", 1.0), ("u_light_position", "lightPos", 0.9),
    ("v_normal", "vNormal", 1.0), ("u_light_direction", "u_lightDir", 0.9), ("u_light_diffuse", "Ld", 0.85),
    ("u_eye_position", "eyePos", 0.9), ("frag_color", "outColor", 1.0)])
def test_names_alike_whatever_their_case_underscores_and_prefixes(a, b, score):
    assert similarity(a, b) == score


def test_names_unlike_score_low():
    assert words("uLightPosition") == ["light", "position"]
    assert similarity("u_light_position", "u_light_color") < 0.75
    assert similarity("normal", "N") < 0.75      # one letter is no name: matched by value


PAPER = {"u_light_position": "vec3", "u_light_color": "vec3", "u_eye_position": "vec3", "u_shininess": "float"}


@pytest.mark.parametrize("light, eye, settled", [
    ("e", "l", {"u_light_position": "l", "u_eye_position": "e"}),      # `e` starts only the eye's words
    ("l", "e", None),                                                  # as the names say already
    ("eyePos", "lightPos", {"u_light_position": "lightPos", "u_eye_position": "eyePos"}),
    ("p", "q", None)])                                                 # letters that start no input's own word
def test_names_settle_a_swap_of_the_light_and_the_eye(light, eye, settled):
    chosen = {"u_light_position": light, "u_light_color": "c", "u_eye_position": eye, "u_shininess": "s"}
    named = names_say(chosen, PAPER)
    assert named == (None if settled is None else {**chosen, **settled})


def test_a_letter_that_starts_a_word_of_its_own_input_settles_nothing():
    """`d` starts `direction` (the light direction's alone) but also `diffuse` (the light's diffuse colour's)."""
    paper = {"u_light_direction": "vec3", "u_light_diffuse": "vec3", "u_material_diffuse": "vec3"}
    assert names_say({"u_light_direction": "l", "u_light_diffuse": "d", "u_material_diffuse": "m"}, paper) is None


def test_parse_maps_repeats_and_file(tmp_path):
    f = tmp_path / "m.toml"
    f.write_text('[map]\nu_light_diffuse = "a"\nu_material_diffuse = "b"\n')
    assert parse_maps(["u_light_diffuse=b"], str(f)) == (("u_light_diffuse", "b"), ("u_material_diffuse", "b"))
    with pytest.raises(BadValue, match="give PAPER=STUDENT"):
        parse_maps(["u_light_diffuse"])


def test_a_probe_scene_translated_into_the_students_names():
    spec = SceneSpec({"u_light_diffuse": "1,1,1", "u_gone": 1}, {"v_normal": "0,0,1:1,0,1"},
                     {"u_lights[1].color": "0:1"}, {}, (4, 4))
    moved = translate(spec, {"u_light_diffuse": "Ld", "v_normal": "n", "u_lights": "lamps"})
    assert (moved.set, moved.vary, moved.vary_y) == ({"Ld": "1,1,1"}, {"n": "0,0,1:1,0,1"},
                                                     {"lamps[1].color": "0:1"})


# -- correspondence on GL ------------------------------------------------------------------------


def test_own_names_all_found_and_the_values_beside_the_paper(gl):
    """A correct diffuse with its own names: inputs by name (initials too), steps by value; it passes, and each
    step's GPU value is the paper's at its worst pixel."""
    out = checked(student("diffuse_own_names.frag"), "diffuse")
    assert out["verdict"] == "pass" and out["first_failure"] is None
    assert mapping(out) == {
        "v_normal": ("vNormal", "name"), "u_light_direction": ("lightDir", "name"), "u_light_diffuse": ("Ld", "name"),
        "u_material_diffuse": ("Md", "name"), "normal": ("N", "value"), "light_dir": ("L", "value"),
        "n_dot_l": ("NdotL", "value"), "diffuse": ("result", "value"), "frag_color": ("outColor", "value")}
    assert [(s["step"], s["student"], s["line"]) for s in out["steps"]] == [
        ("normal", "N", 13), ("light_dir", "L", 14), ("n_dot_l", "NdotL", 15), ("diffuse", "result", 16),
        ("frag_color", "outColor", 17)]
    for s in out["steps"]:
        (worst, *_) = s["worst"]
        np.testing.assert_allclose(worst["gpu"], worst["paper"], rtol=1e-6, atol=1e-7)
    normal = next(s for s in out["steps"] if s["step"] == "normal")["worst"][0]
    assert abs(np.linalg.norm(normal["gpu"]) - 1) < 1e-6


def test_one_renamed_uniform_is_mapped_by_name_and_nothing_blames_an_option(gl, tmp_path):
    """The bundled diffuse with u_light_direction renamed: every step found by name and passing; no message
    mentions --vary-y (no option was passed)."""
    path = tmp_path / "renamed.frag"
    path.write_text(resources.bundled_text("diffuse.frag").replace("u_light_direction", "u_lightDir"))
    result = run("check", str(path), "--against", "diffuse")
    assert "--vary-y" not in result.stdout + result.stderr
    assert "PASS:" in result.stdout and re.search(r"u_light_direction +input +u_lightDir +8 +by name", result.stdout)
    out = checked(str(path), "diffuse")
    assert out["verdict"] == "pass"
    assert {p: m for p, m in mapping(out).items() if m[1] != "name"} == {}


def test_a_pair_copy_with_a_renamed_uniform_is_matched_by_name_and_passes(gl, tmp_path):
    """A vertex-stage copy is matched as a fragment shader is: the renamed uniform by name, the rest as it is."""
    path = tmp_path / "g.vert"
    path.write_text(resources.bundled_text("gouraud.vert").replace("u_light_position", "u_lightPos"))
    result = run("check", str(path), "--against", "gouraud", "--json")
    (out,) = json.loads(result.stdout)["shaders"]
    assert out["verdict"] == "pass" and "--set" not in result.stdout
    rows = {(m["stage"], m["paper"]): (m["student"], m["how"]) for m in out["mapping"]}
    assert rows[("vertex", "u_light_position")] == ("u_lightPos", "name")
    assert rows[("vertex", "n_dot_h")] == ("n_dot_h", "name") and rows[("fragment", "color")] == ("color", "name")


def test_a_correct_blinn_phong_with_a_helper_passes_with_the_right_mapping(gl):
    out = checked(student("blinn_own_names.frag"), "blinn_phong")
    assert out["verdict"] == "pass"
    m = mapping(out)
    assert m["u_diffuse_color"] == ("Kd", "value") and m["u_specular_color"] == ("Ks", "value")
    assert m["u_light_position"] == ("lightPos", "name") and m["u_eye_position"] == ("eyePos", "name")
    assert m["normal"] == ("N", "value") and m["half_vector"] == ("H", "value")    # main's, not the helper's n, h
    assert m["spec_power"] == ("sp", "value") and m["frag_color"] == ("FragColor", "value")


@pytest.mark.parametrize("file, against, expected", [
    ("bump_own_names.frag", "bump_map", {"u_normal_map": ("normalMap", "name"), "v_uv": ("texCoord", "value"),
                                         "v_light_dir": ("lightTS", "value"), "v_eye_dir": ("eyeTS", "value"),
                                         "bump_normal": ("bumped", "value"), "spec_power": ("ks", "value")}),
    ("grayscale_own_names.frag", "grayscale", {"u_texture": ("image", "value"), "texel": ("px", "value"),
                                               "gray": ("y", "value"), "frag_color": ("result", "value")}),
])
def test_a_correct_textured_shader_with_its_own_names_passes(gl, file, against, expected):
    """Samplers are matched too (by value: the texture bound under the student's name)."""
    out = checked(student(file), against)
    assert out["verdict"] == "pass"
    assert {p: m for p, m in mapping(out).items() if p in expected} == expected


def test_steps_in_an_expression_are_found_there_and_an_ambiguity_says_which_map_settles_it(gl):
    """a·b is Ld·Md either way round: the mapping says so, with the --map that settles it; the inlined steps are
    found 'in an expression' at their line, and judged there."""
    out = checked(student("diffuse_ab.frag"), "diffuse")
    assert out["verdict"] == "pass"
    (sentence,) = out["ambiguities"]
    assert "--map u_light_diffuse=" in sentence and "--map u_material_diffuse=" in sentence
    assert mapping(out)["light_dir"] == ("normalize(-dir)", "expression")
    assert mapping(out)["diffuse"] == ("lambert * a * b", "expression")
    text = " ".join(run("check", student("diffuse_ab.frag"), "--against", "diffuse").stdout.split())
    assert "ambiguous: u_light_diffuse →" in text and "in an expression" in text


def test_map_overrides_what_is_found(gl, tmp_path):
    given = checked(student("diffuse_ab.frag"), "diffuse", "--map", "u_light_diffuse=a", "--map",
                    "u_material_diffuse=b")
    assert mapping(given)["u_light_diffuse"] == ("a", "given")
    assert mapping(given)["u_material_diffuse"] == ("b", "given")
    assert given["ambiguities"] == [] and given["verdict"] == "pass"
    f = tmp_path / "map.toml"
    f.write_text('n_dot_l = "n"\n')          # a wrong step given by hand is judged, and fails
    wrong = checked(student("diffuse_ab.frag"), "diffuse", "--map-file", str(f), code=1)
    assert mapping(wrong)["n_dot_l"] == ("n", "given")
    assert wrong["first_failure"]["step"] == "n_dot_l" and "components" in wrong["first_failure"]["problem"]


@pytest.mark.parametrize("args, message", [
    (["--map", "u_light_diffuse=nothing"], "unknown input or uniform of .*diffuse_ab.frag .*'nothing'"),
    (["--map", "u_nothing=a"], "diffuse's paper has no input or step 'u_nothing'"),
    (["--map", "n_dot_l=zzz"], "unknown variable of .*diffuse_ab.frag .*'zzz'"),
    (["--map", "u_light_diffuse"], "give PAPER=STUDENT")])
def test_a_bad_map_is_a_one_line_usage_error(gl, args, message):
    result = run("check", student("diffuse_ab.frag"), "--against", "diffuse", *args, code=2)
    assert result.stderr.startswith("error:") and re.search(message, result.stderr)
    assert "Traceback" not in result.stderr


def test_correspond_reuses_one_program_per_assignment(gl):
    """The behaviour search traces each assignment in each probe scene; the chosen one's traces are kept."""
    corr = correspond(Inspector(), load(student("diffuse_ab.frag"), "fragment"), "diffuse", probe_scenes("diffuse"))
    assert sorted(corr.traces) == sorted(p.name for p in probe_scenes("diffuse"))
    assert corr.student_of("u_light_direction") == "dir"


# -- diagnoses -----------------------------------------------------------------------------------


@pytest.mark.parametrize("file, against, step, variable, line, kind, text", [
    ("diffuse_no_normalize.frag", "diffuse", "normal", "N", 13, "normalize",
     r"`N` is not unit length where the paper's `normal` is: length 11 at \(0, 0\) in probe 'long_normals' — a "
     r"missing normalize\(\)"),
    ("diffuse_prefixed_no_normalize.frag", "diffuse", "normal", "n", 10, "normalize",      # found before frag_color
     r"`n` is not unit length where the paper's `normal` is"),
    ("diffuse_flipped.frag", "diffuse", "light_dir", "L", 14, "negated", r"`L` is the negation of the paper's "
                                                                          r"`light_dir`"),
    ("diffuse_unclamped.frag", "diffuse", "n_dot_l", "NdotL", 15, "unclamped",
     r"`NdotL` is not clamped where the paper clamps: -0\.\d+ at \(\d+, \d+\) in probe '\w+' where the paper has 0"),
    ("diffuse_doubled.frag", "diffuse", "diffuse", "result", 16, "factor",
     r"`result` is off by a factor of 2 from the paper's `diffuse`"),
    ("bump_no_expansion.frag", "bump_map", "bump_normal", "bumped", 16, "half_range",    # bumped = c: the texel's
     r"`bumped` is the paper's `bump_normal` at \(c \+ 1\)/2: the expansion c·2 − 1 \(of a texel into "
     r"\[-1, 1\]\) is missing"),
    ("blinn_constant_shininess.frag", "blinn_phong", "spec_power", "sp", 18, "exponent",     # in its helper
     r"`sp` is the paper's `n_dot_h` to a fixed power 32 in every probe scene, where the paper's exponent is 32 in "
     r"'default', .*; 8 in 'shininess_8'; 128 in 'shininess_128' \(a constant where the paper reads a uniform\)"),
    ("blinn_uses_phong.frag", "blinn_phong", "half_vector", "R", 27, "sibling",
     r"`R` is phong's `reflect_dir` where blinn_phong's `half_vector` belongs"),
    ("spot_axis_not_normalized.frag", "spot_light", "spot_dir", "axis", 19, "normalize",
     r"`axis` is not unit length where the paper's `spot_dir` is: length 2\.07 at \(\d+, \d+\) in probe "
     r"'aimed_aside' — a missing normalize\(\)"),
    ("grayscale_equal_weights.frag", "grayscale", "gray", "lum", 12, "weights",       # in its helper
     r"`lum` is a weighted sum of the paper's `texel` with weights \(0\.3333, 0\.3333, 0\.3333, 0\) where the "
     r"paper's are \(0\.299, 0\.587, 0\.114, 0\): a wrong constant"),
    ("blinn_fixed_shininess.frag", "blinn_phong", "spec_power", "highlight", 27, "exponent",
     r"`highlight` is the paper's `n_dot_h` to a fixed power 20 in every probe scene, where the paper's exponent is "
     r"32 in 'default', 'grazing', 'highlight'; 8 in 'shininess_8'; 128 in 'shininess_128'"),
])
def test_a_planted_bug_fails_at_its_line_with_its_diagnosis(gl, file, against, step, variable, line, kind, text):
    out = checked(student(file), against, code=1)
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == (step, variable, line)
    assert re.search(text, failure["diagnosis"]), failure["diagnosis"]
    assert (out["diagnosis"]["kind"], out["diagnosis"]["line"]) == (kind, line)
    steps = [s["step"] for s in out["steps"]]
    assert all(s["verdict"] == "pass" for s in out["steps"][:steps.index(step)])    # the steps before are right
    first = next(s for s in out["steps"] if s["step"] == step)
    assert first["verdict"] == "fail" and first["worst"]
    worst = first["worst"][0]
    assert not np.allclose(worst["gpu"], worst["paper"], rtol=1e-4, atol=0)


def test_the_diagnosis_is_said_in_words(gl):
    text = " ".join(run("check", student("diffuse_no_normalize.frag"), "--against", "diffuse", code=1).stdout.split())
    assert "the first step that diverges is `normal` (`N`) (line 13)" in text
    assert "diagnosis of `normal` (line 13): `N` is not unit length" in text
    assert re.search(r"at \(0, 0\) the GPU has \(-0\.9375, 0, 1\), the paper \(-0\.6839, 0, 0\.7295\)", text)


# -- grade ---------------------------------------------------------------------------------------


def test_grade_a_folder_one_row_per_submission(gl, tmp_path):
    folder = tmp_path / "submissions"
    folder.mkdir()
    for name in ("diffuse_own_names.frag", "diffuse_no_normalize.frag", "diffuse_ab.frag"):
        (folder / name).write_text((STUDENTS / name).read_text())
    (folder / "broken.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(nope); }\n")
    (folder / "notes.txt").write_text("not a shader")
    rows = json.loads(run("grade", str(folder), "--against", "diffuse", "--json", code=1).stdout)
    by = {Path(r["submission"]).name: r for r in rows}
    assert sorted(by) == ["broken.frag", "diffuse_ab.frag", "diffuse_no_normalize.frag", "diffuse_own_names.frag"]
    assert not by["broken.frag"]["compiled"] and "does not compile" in by["broken.frag"]["error"]
    assert (by["broken.frag"]["score"], by["broken.frag"]["verdict"]) == (0, "fail")
    good = by["diffuse_own_names.frag"]
    assert (good["verdict"], good["matched"], good["passed"], good["steps"], good["first_failure"]) == (
        "pass", 5, 5, 5, None)
    bad = by["diffuse_no_normalize.frag"]
    # every step found; marks carried forward: only normal loses its point, the steps after it are right given `N`
    assert bad["verdict"] == "fail" and bad["passed"] == 4 and bad["matched"] == 5
    assert [t["given"] for t in bad["tests"]] == [[], [], ["N"], ["NdotL"], ["result"]]
    assert (bad["first_failure"]["step"], bad["first_failure"]["line"]) == ("normal", 13)
    assert "missing normalize()" in bad["first_failure"]["diagnosis"]
    assert bad["first_failure"]["kind"] == "normalize"
    assert by["diffuse_ab.frag"]["verdict"] == "pass" and by["diffuse_ab.frag"]["matched"] == 5   # 2 inline
    table = " ".join(run("grade", str(folder), "--against", "diffuse", code=1).stdout.split())
    assert "4 submissions against the paper of diffuse" in table and "2 of 4 submissions pass every step." in table


def test_grade_writes_junit_xml_and_gradescope_results(gl, tmp_path):
    """The JUnit XML parses, with a suite per submission and a failure where a step fails; each submission's
    results.json has Gradescope's fields, and its score is its steps passed (the steps after the unclamped
    N·L are right given it)."""
    import xml.etree.ElementTree as ET
    files = [student("diffuse_own_names.frag"), student("diffuse_unclamped.frag")]
    xml, results = tmp_path / "grade.xml", tmp_path / "gradescope"
    rows = json.loads(run("grade", *files, "--against", "diffuse", "--json", "--junit-xml", str(xml),
                          "--gradescope", f"{results}/", code=1).stdout)
    root = ET.parse(xml).getroot()
    assert root.tag == "testsuites" and (root.get("tests"), root.get("failures")) == ("10", "1")
    suites = {Path(s.get("name")).name: s for s in root.findall("testsuite")}
    assert [c.get("name") for c in suites["diffuse_own_names.frag"]] == ["normal", "light_dir", "n_dot_l", "diffuse",
                                                                         "frag_color"]
    assert not suites["diffuse_own_names.frag"].findall("testcase/failure")
    failures = {c.get("name"): c.find("failure") for c in suites["diffuse_unclamped.frag"]}
    assert failures["normal"] is None and "missing max(…, 0.0)" in failures["n_dot_l"].get("message")
    own, unclamped = (json.loads((results / name / "results.json").read_text())
                      for name in ("diffuse_own_names", "diffuse_unclamped"))
    assert (own["score"], unclamped["score"]) == tuple(r["passed"] for r in rows) == (5, 4)
    assert all(set(t) == {"name", "score", "max_score", "status", "output"} for t in own["tests"] + unclamped["tests"])
    assert [t["status"] for t in unclamped["tests"]].count("failed") == 1
    diffuse = next(t for t in unclamped["tests"] if t["name"] == "diffuse")
    assert diffuse["score"] == 1 and "right, given your `NdotL`" in diffuse["output"]
    assert next(t for t in unclamped["tests"] if t["name"] == "n_dot_l")["score"] == 0


def test_grade_passes_when_every_submission_does(gl, tmp_path):
    result = run("grade", student("diffuse_own_names.frag"), student("diffuse_ab.frag"), "--against", "diffuse")
    assert "2 of 2 submissions pass every step." in " ".join(result.stdout.split())


@pytest.mark.parametrize("args, message", [
    (["grade", "nowhere", "--against", "diffuse"], "'nowhere' is neither a shader file nor a folder"),
    (["grade", ".", "--against", "nothing"], "nothing"),
])
def test_grade_usage_errors(gl, args, message):
    result = run(*args, code=2)
    assert result.stderr.startswith("error:") and message in result.stderr
