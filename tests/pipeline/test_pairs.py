"""Shaders with a vertex stage on GL: planted bugs in either stage named by `check --against`, the CLI's shape, assert_paper per vertex."""

from __future__ import annotations

import json
import re

import pytest
from click.testing import CliRunner

from shaderdbg import resources
from shaderdbg.check.run import bundled_with_papers, named_steps
from shaderdbg.check.targets import bundled_pair, bundled_scene_file
from shaderdbg.cli import cli
from shaderdbg.testing import assert_paper
from tests.check.test_check import _assigned_line
from tests.conftest import run_cli as run

PAIRS = [n for n in bundled_with_papers() if bundled_pair(n)]




def sources(pair: str) -> dict[str, str]:
    """A pair's two bundled files by stage: {"vertex": name.vert, "fragment": its fragment file}."""
    return {"vertex": bundled_scene_file(pair).vert.rsplit("/", 1)[-1],
            "fragment": resources.bundled_shaders()[pair]}


def test_the_shading_models_and_bump_light_types_have_vertex_stages():
    """Flat, Gouraud and Phong shading, and bump mapping under three kinds of light, are bundled as pairs."""
    assert {"flat_shading", "gouraud", "phong_shading", "bump_point", "bump_directional", "bump_spot"} <= set(PAIRS)
    # the bump vertex stages feed the fragment stages that were there before them
    assert sources("bump_point")["fragment"] == "bump_map.frag"
    assert sources("bump_directional")["fragment"] == "bump_textured.frag"
    assert sources("phong_shading")["fragment"] == "phong.frag"


@pytest.mark.parametrize("pair", PAIRS)
def test_a_pair_checks_its_vertex_stage_first(pair):
    """named_steps lists the vertex stage's steps (in its source order) before the fragment stage's."""
    stages = [s.stage for s in named_steps(pair)]
    assert stages[0] == "vertex" and stages[-1] == "fragment"
    assert stages == sorted(stages, key=lambda s: s != "vertex")


# (pair, {bundled file: (its text, what a student wrote instead)}, the (stage, step) that must be named)
BUGS = [
    ("bump_point", {"bump_point.vert": ("normalize(u_normal_matrix * a_tangent.xyz)",
                                        "u_normal_matrix * a_tangent.xyz")}, ("vertex", "tangent")),
    ("gouraud", {"gouraud.vert": ("vec3 normal = normalize(u_normal_matrix * a_normal);",
                                  "vec3 normal = u_normal_matrix * a_normal;")}, ("vertex", "normal")),
    ("bump_point", {"bump_point.vert": ("vec3(dot(to_light, tangent), dot(to_light, bitangent),",
                                        "vec3(dot(to_light, bitangent), dot(to_light, tangent),")},
     ("vertex", "v_light_dir")),
    ("bump_directional", {"bump_directional.vert": ("mat3(tangent, bitangent, normal)",
                                                    "mat3(bitangent, tangent, normal)")}, ("vertex", "to_tangent")),
    ("bump_point", {"bump_point.vert": ("v_light_dir = vec3(dot(to_light, tangent), dot(to_light, bitangent), "
                                        "dot(to_light, normal));", "v_light_dir = to_light;")},
     ("vertex", "v_light_dir")),
    ("phong_shading", {"phong_shading.vert": ("v_normal = u_normal_matrix * a_normal;", "v_normal = a_normal;")},
     ("vertex", "v_normal")),
    ("phong_shading", {"phong.frag": ("normalize(v_normal)", "normalize(v_position)")}, ("fragment", "normal")),
    ("bump_point", {"bump_map.frag": ("normalize(v_eye_dir)", "normalize(v_light_dir)")}, ("fragment", "eye_vec")),
    ("bump_spot", {"bump_spot.frag": ("dot(-light_vec, spot_axis)", "dot(light_vec, spot_axis)")},
     ("fragment", "spot_dot")),
    # flat where smooth belongs: GLSL 3.30 links only when both stages say so
    ("gouraud", {"gouraud.vert": ("out vec3 v_color;", "flat out vec3 v_color;"),
                 "gouraud.frag": ("in vec3 v_color;", "flat in vec3 v_color;")}, ("fragment", "color")),
    ("flat_shading", {"flat_shading.vert": ("flat out vec3 v_color;", "out vec3 v_color;"),
                      "flat_shading.frag": ("flat in vec3 v_color;", "in vec3 v_color;")}, ("fragment", "color")),
]


@pytest.mark.parametrize("pair, edits, named", BUGS, ids=[f"{b[0]}-{b[2][0][0]}-{b[2][1]}" for b in BUGS])
def test_a_planted_bug_in_either_stage_is_named_by_check_against(gl, tmp_path, pair, edits, named):
    """check COPY... --against PAIR exits 1 and names the step the bug is in: its stage, its line in that
    stage's file, the vertices or pixels where it diverges; every step before it passes."""
    texts = {}
    for filename, (old, new) in edits.items():
        source = resources.bundled_text(filename)
        assert source.count(old) == 1, f"the bug's text is not in {filename} once"
        texts[filename] = source.replace(old, new)
        (tmp_path / filename).write_text(texts[filename])
    out = json.loads(run("check", *(str(tmp_path / f) for f in edits), "--against", pair, "--fail-fast", "--json",
                         code=1).stdout)
    (checked,) = out["shaders"]
    failure = checked["first_failure"]
    stage, variable = named
    edited = texts.get(sources(pair)[stage]) or resources.bundled_text(sources(pair)[stage])
    assert (failure["stage"], failure["variable"], failure["line"]) == (stage, variable,
                                                                       _assigned_line(edited, variable))
    assert failure["pixel_count"] > 0 and failure["pixels"]
    assert [s["passed"] for s in checked["steps"]] == [True] * (len(checked["steps"]) - 1) + [False]


def test_unchanged_copies_of_both_stages_pass(gl, tmp_path):
    """Copies of a pair's two files, as bundled, pass against its paper: the check is not failing everything."""
    paths = []
    for filename in sources("gouraud").values():
        (tmp_path / filename).write_text(resources.bundled_text(filename))
        paths.append(str(tmp_path / filename))
    out = json.loads(run("check", *paths, "--against", "gouraud", "--json").stdout)
    (checked,) = out["shaders"]
    assert checked["passed"] and checked["sources"] == {"fragment": paths[1], "vertex": paths[0]}
    assert {s["stage"] for s in checked["steps"]} == {"vertex", "fragment"}


def test_a_vertex_failure_is_said_in_words(gl, tmp_path):
    """Without --json: the stage, the line in the copy, the probe and the vertices where it diverges."""
    path = tmp_path / "g.vert"
    path.write_text(resources.bundled_text("gouraud.vert").replace("normalize(-eye_position.xyz)",
                                                                   "normalize(eye_position.xyz)"))
    out = " ".join(run("check", str(path), "--against", "gouraud", code=1).stdout.split())
    line = _assigned_line(path.read_text(), "view_dir")
    assert re.search(rf"FAIL: .*g\.vert: the first step that diverges is `view_dir` \(vertex stage, line {line} "
                     rf"of .*g\.vert\), probe 'default': \d+ of 43 vertices, error up to .*; at 0 1 2 ", out), out
    assert "[vertex indices]" in out


@pytest.mark.parametrize("args, message", [
    (["check", "a.vert", "b.vert", "c.frag", "--against", "gouraud"], "give one vertex-stage copy"),
    (["check", "a.vert", "--against", "phong"], "phong has no vertex stage"),
])
def test_check_against_with_vertex_copies_usage_errors(args, message):
    result = CliRunner().invoke(cli, args, catch_exceptions=False)
    assert result.exit_code == 2 and message in result.stderr


def test_assert_paper_compares_a_vertex_step_per_vertex(gl, tmp_path):
    """assert_paper on a vertex step: per vertex; a copy with T and B swapped fails, naming the vertices."""
    insp = assert_paper("bump_point", "bitangent", stage="vertex")
    assert insp.values.shape == (9, 3)
    path = tmp_path / "swapped.vert"
    path.write_text(resources.bundled_text("bump_point.vert").replace("cross(normal, tangent)",
                                                                     "cross(tangent, normal)"))
    with pytest.raises(AssertionError) as e:
        assert_paper(str(path), "bitangent", against="bump_point", stage="vertex")
    text = str(e.value)
    assert text.startswith("Not equal to tolerance (the GLSL 4.60 budget of bump_point's paper, per vertex)")
    assert "Mismatched vertices: 9 / 9 (100.0%)" in text and " vertex 0: " in text
    assert_paper(str(path), "tangent", against="bump_point", stage="vertex")     # the step before is right


def test_a_pair_inspects_on_its_mesh_by_name(gl):
    """A bundled pair's scene names its vertex stage: inspecting it by name runs on its mesh."""
    insp = gl.inspect("gouraud", "color")
    assert insp.stage is not None and insp.stage.mesh.mesh.name == bundled_scene_file("gouraud").mesh
    assert set(insp.received) == {"v_color"}
    hazards = gl.hazard_map("gouraud", size=(2, 2))      # the hazard map: the fragment stage alone
    assert hazards.stage is None and hazards.hazards is not None


def test_a_pairs_table_lists_its_vertex_stage_feed(gl):
    """The table of a pair's fragment step lists the mesh attributes and the matrices, the derived one said so."""
    out = run("inspect", "color", "--shader", "gouraud", "--at", "8,8").stdout
    assert re.search(r"a_normal +vec3 +mesh normal \(43 vertices of the sphere\)", out)
    assert "(normal matrix, derived from model-view)" in " ".join(out.split())
