"""The probe scenes expose each class of planted bug, and the reports say in which probe scene a failure shows:
a highlight not guarded by N·L > 0 (grazing light, the eye opposite), a light's colour left out (a warm light),
an exponent fixed to the default shininess (a tight highlight), an alpha fixed to 1 (a translucent colour)."""

from __future__ import annotations

import json
import re

import numpy as np

import pytest

from shaderdbg import resources
from shaderdbg.check.steps import bundled_with_papers
from shaderdbg.check.targets import bundled_stages, probe_scenes
from shaderdbg.compare import paper as papers
from shaderdbg.scene.spec import resolve
from tests.conftest import run_cli

PLANTED = {  # paper: [(name, the bundled line, the student's), the step it changes, the probe that shows it]
    "blinn_phong": [
        ("unguarded", "n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0", "pow(n_dot_h, u_shininess)",
         "spec_power", "grazing"),
        ("white_light", "n_dot_l * u_light_color * u_diffuse_color", "n_dot_l * u_diffuse_color",
         "diffuse", "highlight"),
    ],
    "bump_map": [
        ("fixed_16", "pow(n_dot_h, u_shininess)", "pow(n_dot_h, 16.0)", "spec_power", "centre_row"),
        ("opaque", "vec4(color, v_color.a)", "vec4(color, 1.0)", "frag_color", "flat_row"),
    ],
}


@pytest.mark.parametrize("paper", sorted(PLANTED))
def test_each_planted_bug_fails_in_the_probe_scene_made_for_it(gl, tmp_path, paper):
    """Each of these passed every probe scene before (the default shininess, a white light, an opaque colour)."""
    source = resources.bundled_text(f"{paper}.frag")
    paths = []
    for name, old, new, _, _ in PLANTED[paper]:
        assert old in source
        paths.append(tmp_path / f"{name}.frag")
        paths[-1].write_text(source.replace(old, new))
    out = json.loads(run_cli("check", *map(str, paths), "--against", paper, "--json", code=1).stdout)
    for shader, (name, _, _, step, probe) in zip(out["shaders"], PLANTED[paper]):
        failure = shader["first_failure"]
        assert (failure["step"], failure["probe"]) == (step, probe), name
        failing = {p["probe"] for s in shader["steps"] for p in s["probes"] if not p["passed"]}
        assert failing == {probe}, (name, failing)       # only there: the other scenes cannot tell


def test_a_grade_row_says_in_which_probe_scene_its_first_failure_shows(gl, tmp_path):
    path = tmp_path / "unguarded.frag"
    name, old, new, step, probe = PLANTED["blinn_phong"][0]
    path.write_text(resources.bundled_text("blinn_phong.frag").replace(old, new))
    (row,) = json.loads(run_cli("grade", str(path), "--against", "blinn_phong", "--json", "--jobs", "1",
                                "--csv", str(tmp_path / "grades.csv"), code=1).stdout)
    assert (row["first_failure"]["step"], row["first_failure"]["probe"]) == (step, probe)
    assert row["first_failure"]["probes"] == [probe]
    # the table's and the CSV's "first divergence" are the same words
    assert f"spec_power (line 29, probe '{probe}'): " in (tmp_path / "grades.csv").read_text()


#: held inputs that may be an identity in every probe scene, and why leaving them out is no mistake there
IDENTITY_BY_DESIGN = {("phong_shading", "u_eye_position"): "the eye is the origin of eye space"}


def _numbers(value) -> list[float] | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return [float(value)]
    if isinstance(value, (list, tuple)):
        return [float(v) for v in value]
    try:
        return [float(v) for v in str(value).split(",")]
    except ValueError:
        return None


@pytest.mark.parametrize("paper", bundled_with_papers())
def test_every_held_input_is_no_identity_in_some_probe_scene(paper):
    """A held input that is all 0 or all 1 in every scene (a white specular colour, a light at the origin) makes a
    term that leaves it out, or takes another input for it, agree with the paper everywhere: some probe scene
    gives it a value of its own."""
    scenes = probe_scenes(paper)
    for name in scenes[0].spec.set:
        values = [_numbers(s.spec.set.get(name)) for s in scenes]
        if (paper, name) in IDENTITY_BY_DESIGN or any(v is None for v in values):
            continue
        assert any(len(set(v)) > 1 or v[0] not in (0.0, 1.0) for v in values), f"{paper}: {name} is {values[0]}"


def test_a_specular_term_with_the_diffuse_colour_fails_at_its_own_line(gl, tmp_path):
    """The specular colour is white in the default scene, where the student's ``(…) * c``, inside a specular
    term written with the diffuse colour, is the paper's specular to the bit: without the highlight probe's tint
    that stood in for the specular, and the slip was charged to the sum's line."""
    source = resources.bundled_text("phong.frag")
    old = """    float spec_power = n_dot_l > 0.0 ? pow(r_dot_v, u_shininess) : 0.0;
    vec3 specular = spec_power * u_light_color * u_specular_color;"""
    assert old in source
    path = tmp_path / "diffuse_in_specular.frag"
    path.write_text(source.replace(old, """
    vec3 s = (n_dot_l > 0.0 ? pow(r_dot_v, u_shininess) : 0.0) * u_light_color * u_diffuse_color;""").replace(
        "+ specular", "+ s"))
    shader = json.loads(run_cli("check", str(path), "--against", "phong", "--json", code=1).stdout)["shaders"][0]
    line = source.splitlines().index(old.splitlines()[1]) + 1
    assert (shader["first_failure"]["step"], shader["first_failure"]["line"]) == ("specular", line)


@pytest.mark.parametrize("paper", [p for p in bundled_with_papers() if bundled_stages(p).vertex is None])
def test_every_clamp_of_a_dot_product_bites_in_some_probe_scene(paper):      # a pair's inputs are its vertex stage's
    """A ``max(dot(a, b), 0.0)`` whose dot product is positive in every scene is its dot product there: a clamp
    left out, or written ``min``/``abs``, would not show, and the bare dot product inside the student's wrong
    clamp would stand in for the step. Some probe scene makes each one negative."""
    source = resources.bundled_text(f"{paper}.frag")
    clamps = re.findall(r"(\w+)\s*=\s*max\(dot\((\w+),\s*(\w+)\),\s*0\.0\);", source)
    own = bundled_stages(paper).fragment
    worked = [papers.evaluate(paper, papers.Inputs.of_scene(resolve(own.info, p.spec))) for p in probe_scenes(paper)]
    for step, a, b in clamps:
        signs = [np.sum(w.runs(a)[-1].value.value * w.runs(b)[-1].value.value, axis=-1) for w in worked]
        assert any((s < 0).any() for s in signs), f"{paper}: dot({a}, {b}) of {step} is never below 0"
