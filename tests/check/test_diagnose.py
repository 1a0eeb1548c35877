"""The first failure's diagnosis speaks of the student's own variable at its line, and says what the slip is.

One hand-written Blinn-Phong (tests/shaders/students/blinn_own_names.frag) with one typical slip each, checked in
one process: the diagnosis names the variable the slip is written in, the operand it got wrong in the student's
names, and the kind of slip — never another variable of the shader.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from tests.conftest import run_cli as run

STUDENT = Path(__file__).parent.parent / "shaders" / "students" / "blinn_own_names.frag"

# slip -> (the student's text, what it wrote instead, the failing step and its variable, the kind, the text's words)
SLIPS = {
    "half_l_minus_v": ("normalize(L + V)", "normalize(L - V)", "half_vector", "H", "negated_operand",
                       r"^`H` is the paper's `half_vector` with `view_dir` \(your `V`\) negated: a flipped sign"),
    "kd_in_specular": ("sp * lightColor * Ks", "sp * lightColor * Kd", "specular", "spec", "wrong_operand",
                       r"^`spec` is the paper's `specular` with `u_diffuse_color` \(your `Kd`\) in place of "
                       r"`u_specular_color` \(your `Ks`\): a wrong input used"),
    "no_ambient": ("amb + diff + spec", "diff + spec", "color", "total", "left_out",
                   r"^`total` is the paper's `color` without `ambient` \(your `amb`\), as if it were 0: a term left "
                   r"out"),
    "no_light_colour": ("NdotL * lightColor * Kd", "NdotL * Kd", "diffuse", "diff", "factor_left_out",
                        r"^`diff` is the paper's `diffuse` without `u_light_color` \(your `lightColor`\), as if it were "
                        r"1: a factor left out"),
    "ambient_lit": ("ambient * Kd", "ambient * lightColor * Kd", "ambient", "amb", "extra_factor",
                    r"^`amb` is the paper's `ambient` with `u_ambient` \(your `ambient`\) multiplied by "
                    r"`u_light_color` \(your `lightColor`\) too: an extra factor"),
    "min_for_max": ("max(dot(N, L), 0.0)", "min(dot(N, L), 0.0)", "n_dot_l", "NdotL", "wrong_side",
                    r"^`NdotL` is clamped on the wrong side: 0 where the paper's `n_dot_l` is above 0, and -0\.\d+ at "
                    r"\(\d+, \d+\) in probe '\w+' where the paper clamps it to 0"),
    "zero_half": ("normalize(L + V)", "normalize(L - L)", "half_vector", "H", "zero",
                  r"^`H` is 0 at every pixel of every probe scene, where the paper's `half_vector` is not"),
    "light_twice_the_position": ("normalize(lightPos - vPos)", "normalize(lightPos - 2.0 * vPos)", "light_dir", "L",
                                 "wrong", r"^`L` is not the paper's `light_dir`: \(.*\) on the GPU beside \(.*\) "
                                          r"on paper at \(\d+, \d+\) in probe '\w+'$"),
}


@pytest.fixture(scope="module")
def diagnosed(tmp_path_factory) -> dict[str, tuple[dict, int]]:
    """Each slip checked against blinn_phong (one process for all): its entry and the slip's line."""
    folder = tmp_path_factory.mktemp("diagnosed")
    source = STUDENT.read_text()
    lines, paths = {}, []
    for name, (old, new, *_) in SLIPS.items():
        assert source.count(old) == 1, name
        edited = source.replace(old, new)
        path = folder / f"{name}.frag"
        path.write_text(edited)
        paths.append(str(path))
        lines[name] = next(i + 1 for i, text in enumerate(edited.splitlines()) if new in text)
    out = json.loads(run("check", *paths, "--against", "blinn_phong", "--jobs", "1", "--json", code=1).stdout)
    found = {Path(c["shader"]).stem: c for c in out["shaders"]}
    return {name: (found[name], lines[name]) for name in SLIPS}


@pytest.mark.parametrize("name", list(SLIPS))
def test_the_diagnosis_names_the_slips_own_variable_and_kind(gl, diagnosed, name):
    out, line = diagnosed[name]
    _, _, step, variable, kind, text = SLIPS[name]
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == (step, variable, line)
    assert (out["diagnosis"]["kind"], out["diagnosis"]["student"], out["diagnosis"]["line"]) == (kind, variable, line)
    assert re.search(text, failure["diagnosis"]), failure["diagnosis"]
    assert "nearest variable" not in failure["diagnosis"] and "swapped?" not in failure["diagnosis"]
