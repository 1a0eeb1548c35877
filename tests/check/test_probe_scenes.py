"""The probe scenes expose each class of planted bug, and the reports say in which probe scene a failure shows:
a highlight not guarded by N·L > 0 (grazing light, the eye opposite), a light's colour left out (a warm light),
an exponent fixed to the default shininess (a tight highlight), an alpha fixed to 1 (a translucent colour)."""

from __future__ import annotations

import json

import pytest

from shaderdbg import resources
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
