"""The paper on GL: every bundled step against its paper, planted bugs named by `check --against`, the commands."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from click.testing import CliRunner

from shaderdbg import resources
from shaderdbg.check.run import bundled_with_papers, named_steps
from shaderdbg.check.targets import bundled_pair, probe_scenes
from shaderdbg.cli import cli
from shaderdbg.compare.paper import Inputs, evaluate
from shaderdbg.testing import assert_paper
from tests.conftest import run_cli as run

STEPS = [(s, step.variable, step.runs, step.stage) for s in bundled_with_papers() for step in named_steps(s)]




@pytest.mark.parametrize("shader, variable, runs, stage", STEPS,
                         ids=[f"{s}-{stage[0]}-{v}" for s, v, _, stage in STEPS])
def test_every_bundled_step_matches_its_paper(gl, shader, variable, runs, stage):
    """Each named step of each bundled shader, in its default scene, within its GLSL 4.60 budget (every run);
    a pair's vertex steps per vertex, its fragment steps per pixel (interpolated on paper)."""
    for hit in [None] if runs == 1 else range(1, runs + 1):
        assert_paper(shader, variable, hit=hit, stage=stage)


def test_assert_paper_reports_a_wrong_copy_in_numpy_testing_style(gl, tmp_path, monkeypatch):
    """A copy with a wrong NTSC weight: the message names the budget, the pixels and the error."""
    import shaderdbg.testing as testing
    monkeypatch.setattr(testing, "FAILURE_DIR", tmp_path / "failures")
    path = tmp_path / "gray.frag"
    path.write_text(resources.bundled_text("grayscale.frag").replace("0.587", "0.578"))
    with pytest.raises(AssertionError) as e:
        assert_paper(str(path), "gray", against="grayscale")
    text = str(e.value)
    assert text.startswith("Not equal to tolerance (the GLSL 4.60 budget of grayscale's paper")
    assert "Mismatched pixels: 16 / 16 (100.0%)" in text and "(0, 0):" in text
    assert_paper(str(path), "texel", against="grayscale")      # the step before is still right


def test_assert_paper_knows_where_a_discarded_fragment_stops(gl, tmp_path):
    """texture_discard's texel runs only on the ring; a copy that keeps everything fails there."""
    insp = assert_paper("texture_discard", "texel")
    kept = insp.frame.captured[0]
    assert 0 < kept.sum() < kept.size
    path = tmp_path / "keep.frag"
    path.write_text(resources.bundled_text("texture_discard.frag").replace("coverage < u_threshold", "false"))
    with pytest.raises(AssertionError, match="discarded before it"):
        assert_paper(str(path), "texel", against="texture_discard")


# (shader, text in the shader, what a student wrote instead, the step that must be named)
BUGS = [
    ("ambient", "u_light_ambient * u_material_ambient", "u_light_ambient * u_global_ambient", "light_term"),
    ("diffuse", "vec3 normal = normalize(v_normal);", "vec3 normal = v_normal;", "normal"),
    ("diffuse", "normalize(-u_light_direction)", "normalize(u_light_direction)", "light_dir"),
    ("emission", "vec3 color = u_emission + ambient + diffuse;", "vec3 color = ambient + diffuse;", "color"),
    ("phong", "reflect(-light_dir, normal)", "reflect(light_dir, normal)", "reflect_dir"),
    ("blinn_phong", "max(dot(normal, half_vector), 0.0)", "max(dot(reflect(-light_dir, normal), view_dir), 0.0)",
     "n_dot_h"),
    ("point_light", "u_attenuation.y * light_distance\n", "u_attenuation.y * light_distance * light_distance\n",
     "falloff"),
    ("spot_light", "spot_dot < u_spot_arc ? 0.0 : 1.0", "spot_dot > u_spot_arc ? 0.0 : 1.0", "spot_cutoff"),
    ("spot_light", "clamp(spot_ramp, 0.0, 1.0)", "spot_ramp", "spot_rolloff"),
    ("spot_light", "normalize(v_position - u_light_position)", "normalize(u_light_position - v_position)",
     "dir_to_surface"),
    ("light_review", "total += contribution;", "total = contribution;", "total"),
    ("light_review", "u_lights[i].position.w == 0.0 ? 1.0 : 1.0 / falloff", "1.0 / falloff", "attenuation"),
    ("texture", "texture(u_texture, v_uv)", "texture(u_texture, v_uv.yx)", "texel"),
    ("grayscale", "vec3(0.299, 0.587, 0.114)", "vec3(0.299, 0.578, 0.114)", "gray"),
    ("sepia", "vec3(1.2, 1.0, 0.8)", "vec3(0.8, 1.0, 1.2)", "sepia"),
    ("specular_map", "texture(u_specular_map, v_uv).r", "texture(u_diffuse_map, v_uv).r", "shine"),
    ("specular_map", "pow(n_dot_h, u_shininess)", "pow(max(dot(reflect(-light_dir, normal), view_dir), 0.0), "
     "u_shininess)", "spec_power"),
    ("texture_discard", "coverage < u_threshold", "coverage > u_threshold", "texel"),
    ("bump_map", "(bump_texel - 0.5) * 2.0", "bump_texel", "bump_normal"),
    ("bump_textured", "vec3 light_vec = normalize(v_light_dir);", "vec3 light_vec = v_light_dir;", "light_vec"),
    ("bump_procedural", "fract(cell) - vec2(0.5)", "cell - vec2(0.5)", "offset"),
    ("bump_height", "normalize(vec3(-slope, 1.0))", "normalize(vec3(slope, 1.0))", "normal"),
]


def _assigned_line(source: str, variable: str) -> int:
    """The last line that assigns `variable` (`x = …`, `x += …`)."""
    lines = [i + 1 for i, text in enumerate(source.splitlines())
             if re.search(rf"\b{variable}\s*[-+*/]?=(?!=)", text)]
    assert lines, f"{variable} is never assigned"
    return lines[-1]


@pytest.mark.parametrize("shader, old, new, variable", BUGS, ids=[f"{b[0]}-{b[3]}" for b in BUGS])
def test_a_planted_bug_is_named_by_check_against(gl, tmp_path, shader, old, new, variable):
    """check PATH --against NAME exits 1 and names the step the bug is in, its line and its pixels."""
    source = resources.bundled_text(f"{shader}.frag")
    assert source.count(old) == 1, f"the bug's text is not in {shader}.frag once"
    edited = source.replace(old, new)
    path = tmp_path / f"{shader}.frag"
    path.write_text(edited)
    out = json.loads(run("check", str(path), "--against", shader, "--fail-fast", "--json", code=1).stdout)
    (checked,) = out["shaders"]
    failure = checked["first_failure"]
    assert (failure["variable"], failure["line"]) == (variable, _assigned_line(edited, variable))
    assert failure["pixel_count"] > 0 and failure["pixels"]
    assert [s["passed"] for s in checked["steps"]] == [True] * (len(checked["steps"]) - 1) + [False]


def test_check_of_a_bundled_shader_prints_a_table_and_passes(gl):
    """The table names every step with its line; the last line says it passed."""
    out = run("check", "spot_light").stdout
    for variable, _, _ in named_steps("spot_light"):
        assert re.search(rf"^ ?{variable} +\d+ ", out, re.M), variable
    assert "PASS: spot_light: every step within its budget in 6 probe scenes." in out


def test_check_failure_names_the_first_divergence_in_words(gl, tmp_path):
    """Without --json the failing step, its line, the probe and the pixels are said in one line."""
    path = tmp_path / "d.frag"
    path.write_text(resources.bundled_text("diffuse.frag").replace("normalize(v_normal)", "v_normal"))
    out = run("check", str(path), "--against", "diffuse", code=1).stdout
    assert re.search(r"FAIL: .*d\.frag: the first step that diverges is `normal` \(line 15\), probe 'default': "
                     r"256 of 256 pixels", " ".join(out.split()))


def test_check_everything_json_passes_and_is_consistent(gl):
    """Every bundled shader, every step: passed, with its error within its tolerance and ops listed."""
    out = json.loads(run("check", "--json", "--timings", "--jobs", "2").stdout)
    assert out["passed"] and sorted(s["shader"] for s in out["shaders"]) == bundled_with_papers()
    for shader in out["shaders"]:
        assert [(s["stage"], s["variable"]) for s in shader["steps"]] == [
            (step.stage, step.variable) for step in named_steps(shader["shader"])]
        for step in shader["steps"]:
            assert step["passed"] and step["error_abs"] <= step["tolerance_abs"], (shader["shader"], step)
            assert step["line"] and step["type"] and len(step["probes"]) >= 2 * step["runs"]
    # one traced program per stage and probe scene at most (probes that sweep the same inputs share it):
    # a fragment shader alone has one stage, a pair two (its fragments on the mesh, its vertices)
    stages = {s: 2 if bundled_pair(s) else 1 for s in bundled_with_papers()}
    t = out["timings"]
    assert sum(stages.values()) <= t["programs"] <= sum(n * len(probe_scenes(s)) for s, n in stages.items())
    # each worker's parts are summed: each worker compiles within the wall time, so 2 workers within twice it
    assert t["compile_s"] <= 2 * t["total_s"]


def test_check_in_softpipe_passes_too():
    """The other rasterizer, in its own process (a process has one GL driver); gouraud: a pair, interpolated."""
    names = ["spot_light", "light_review", "texture_discard", "bump_height", "gouraud"]
    proc = subprocess.run([sys.executable, "-m", "shaderdbg", "check", "--renderer", "softpipe", "--json", *names],
                          capture_output=True, text=True, timeout=120)
    if proc.returncode == 3:
        pytest.skip("no softpipe context: " + proc.stderr.strip().splitlines()[0])
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert "softpipe" in out["renderer"] and out["passed"]
    assert [s["shader"] for s in out["shaders"]] == names


@pytest.mark.parametrize("args, message", [
    (["check", "nosuch"], "no paper for 'nosuch'"),
    (["check", "shaders/phong.frag"], "not a bundled shader"),
    (["check", "--against", "phong"], "give the file"),
    (["check", "phong", "--against", "nosuch"], "no paper for 'nosuch'"),
])
def test_check_usage_errors_are_messages_with_exit_2(args, message):
    result = CliRunner().invoke(cli, args, catch_exceptions=False)
    assert result.exit_code == 2 and message in result.stderr and "Traceback" not in result.stderr


def test_check_of_a_copy_that_does_not_compile_exits_4(gl, tmp_path):
    path = tmp_path / "broken.frag"
    path.write_text(resources.bundled_text("ambient.frag").replace("vec3 ambient =", "vec3 ambient = oops +"))
    result = CliRunner().invoke(cli, ["check", str(path), "--against", "ambient"], catch_exceptions=False)
    assert result.exit_code == 4 and "broken.frag:15" in result.stderr


def test_check_of_a_copy_with_a_renamed_step_finds_it_by_value(gl, tmp_path):
    """A renamed step is found by its values (``correspond``): the check passes and the mapping says so."""
    path = tmp_path / "renamed.frag"
    path.write_text(resources.bundled_text("ambient.frag").replace("light_term", "lamp_term"))
    out = json.loads(run("check", str(path), "--against", "ambient", "--json").stdout)
    (checked,) = out["shaders"]
    assert checked["verdict"] == "pass" and checked["first_failure"] is None
    row = next(m for m in checked["mapping"] if m["paper"] == "light_term")
    assert (row["student"], row["how"]) == ("lamp_term", "value")


def test_inspect_paper_sets_the_paper_beside_the_gpu(gl):
    """--paper --json: per pixel the GPU's value, the paper's (the reference evaluated on the same scene), ok."""
    out = json.loads(run("inspect", "n_dot_h", "--shader", "blinn_phong", "--paper", "--size", "8x8",
                         "--at", "0,0", "--at", "7,7", "--json").stdout)
    from shaderdbg.pipeline.inspector import Inspector
    insp = Inspector().inspect("blinn_phong", "n_dot_h", size=(8, 8))
    want = evaluate("blinn_phong", Inputs.of_inspection(insp)).runs("n_dot_h")[-1].value.expected((8, 8, 1))
    assert [(p["x"], p["y"]) for p in out["paper"]["pixels"]] == [(0, 0), (7, 7)]
    for p in out["paper"]["pixels"]:
        assert np.float32(p["paper"][0]) == want[p["y"], p["x"], 0]
        assert p["gpu"] == out["pixels"][[q["x"] for q in out["pixels"]].index(p["x"])]["value"]
        assert p["ok"] and p["error_abs"] <= p["tolerance_abs"]
    assert out["paper"]["ops"] == ["dot", "max"] and out["paper"]["verdict"]["passed"]


def test_inspect_paper_table_and_its_errors(gl, tmp_path):
    text = run("inspect", "gray", "--shader", "grayscale", "--paper").stdout
    assert "GPU beside the paper" in text and "whole frame: 16 pixels compared" in text
    result = CliRunner().invoke(cli, ["inspect", "u_shininess", "--paper"], catch_exceptions=False)
    assert result.exit_code == 2 and "not a named step" in result.stderr


def test_inspect_paper_refuses_before_it_renders(tmp_path):
    """A copy without a paper, or a variable that is no step: one error line and no report before it."""
    copy = tmp_path / "my_blinn.frag"
    copy.write_text(resources.bundled_text("blinn_phong.frag"))
    for args, message in ((["half_vector", "--shader", str(copy)], "no paper for"),
                          (["nope"], "is not a named step of blinn_phong's paper")):
        result = CliRunner().invoke(cli, ["inspect", *args, "--paper"], catch_exceptions=False)
        assert result.exit_code == 2 and message in result.stderr
        assert result.stdout == ""


def test_inspect_paper_says_errors_in_steps_of_the_value_and_absolutely(gl):
    """0.8008547 against 0.80085444 is 4 float32 steps at 0.8 (2.4e-07), not a bare '0.0625 ULP' (that is
    of the operands' magnitude, and the sentence below says so)."""
    out = run("inspect", "spot_rolloff", "--shader", "spot_light", "--set", "v_position=0.3,0,0", "--set",
              "v_normal=0,0,1", "--at", "0,0", "--paper").stdout
    doc = json.loads(run("inspect", "spot_rolloff", "--shader", "spot_light", "--set", "v_position=0.3,0,0",
                         "--set", "v_normal=0,0,1", "--at", "0,0", "--paper", "--json").stdout)["paper"]["pixels"][0]
    steps = doc["error_abs"] / float(np.spacing(np.float32(doc["paper"][0])))
    assert f"{doc['error_abs']:.2g} ({steps:.3g} steps)" in " ".join(out.split())
    assert "ULP of the operands' magnitude" in " ".join(out.split())
    table = run("check", "spot_light").stdout
    assert "error/tolerance" in table and "ULP err/tol" not in table and "absolute" in table


def test_tangent_prints_the_handouts_steps():
    """shaderdbg tangent on the handout's triangle: each step with the handout's numbers."""
    out = run("tangent", "0,20,0:0,0", "20,20,0:1,0", "0,0,0:0,1").stdout
    for line in ("E21 = V2 - V1 = (20, 0, 0) & (1, 0)", "E31 = V3 - V1 = (0, -20, 0) & (0, 1)",
                 "T = normalize(T) = (1, 0, 0)", "N = E21 x E31 = (0, 0, -400)", "N = normalize(N) = (0, 0, -1)",
                 "B = T x N = (0, 1, 0)", "coef = inf, tangent = (nan, nan, nan)"):
        assert line in out, line


def test_tangent_json_has_the_rows_of_m_wt():
    out = json.loads(run("tangent", "--json", "0,20,0:0,0", "20,20,0:1,0", "0,0,0:0,1").stdout)
    assert (out["T"], out["B"], out["N"]) == ([1, 0, 0], [0, 1, 0], [0, 0, -1])
    assert out["M_wt"] == [[1, 0, 0], [0, 1, 0], [0, 0, -1]]
    assert out["as_printed"]["coef"] == "inf" and out["as_printed"]["tangent"] == ["nan"] * 3


def test_tangent_with_a_bad_vertex_is_a_usage_error():
    result = CliRunner().invoke(cli, ["tangent", "0,20,0", "20,20,0:1,0", "0,0,0:0,1"], catch_exceptions=False)
    assert result.exit_code == 2 and "x,y,z:u,v" in result.stderr


def test_check_in_worker_processes_gives_the_same_verdicts(gl):
    """--jobs 2 splits the shaders over two processes; the report is the one a single process gives."""
    names = ["diffuse", "texture_discard", "bump_procedural"]

    def verdicts(jobs):
        out = json.loads(run("check", "--json", "--jobs", jobs, *names).stdout)
        return [(s["shader"], [(t["variable"], t["line"], t["passed"], t["error_abs"]) for t in s["steps"]])
                for s in out["shaders"]]
    assert verdicts("2") == verdicts("1")


def test_an_error_in_a_worker_is_reported_as_in_one_process(gl, tmp_path):
    """A copy that does not compile, checked beside a good one in two workers: exit 4 at its own line."""
    good, broken = tmp_path / "good.frag", tmp_path / "broken.frag"
    source = resources.bundled_text("ambient.frag")
    good.write_text(source)
    broken.write_text(source.replace("vec3 ambient =", "vec3 ambient = oops +"))
    result = CliRunner().invoke(cli, ["check", str(good), str(broken), "--against", "ambient", "--jobs", "2"],
                                catch_exceptions=False)
    assert result.exit_code == 4 and "broken.frag:15" in result.stderr
