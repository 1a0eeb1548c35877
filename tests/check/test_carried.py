"""Marks carried forward: one slip fails first at its own line and costs only the steps it changes; strict cascades."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from shaderdbg.check.targets import bundled_stages
from shaderdbg.compare import paper as papers
from shaderdbg.compare.approx import exact
from shaderdbg.scene.spec import resolve
from tests.conftest import checked_against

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


def _blinn(tmp_path, old: str, new: str) -> tuple[str, int]:
    """blinn_own_names.frag with one slip: the copy's path and the slip's line."""
    source = (STUDENTS / "blinn_own_names.frag").read_text()
    assert source.count(old) == 1
    edited = source.replace(old, new)
    path = tmp_path / "student.frag"
    path.write_text(edited)
    return str(path), next(i + 1 for i, line in enumerate(edited.splitlines()) if new in line)


# (the student's slip in blinn_own_names.frag: what it wrote, what it wrote instead; the paper steps it changes)
SLIPS = [
    ("vec3 N = normalize(vNormal);", "vec3 N = vNormal;", ["normal"]),                      # missing normalize
    ("normalize(lightPos - vPos)", "normalize(vPos - lightPos)", ["light_dir"]),           # flipped light
    ("normalize(eyePos - vPos)", "normalize(vPos - eyePos)", ["view_dir"]),                # flipped view
    ("vec3 total = amb + diff + spec;", "vec3 total = diff + spec;", ["color"]),            # ambient left out
    ("sp * lightColor * Ks", "sp * lightColor * Kd", ["specular"]),                        # diffuse colour in specular
]


@pytest.mark.parametrize("old, new, changed", SLIPS, ids=["no_normalize", "flipped_light", "flipped_view",
                                                          "no_ambient", "kd_in_specular"])
def test_one_slip_fails_first_at_its_line_and_costs_only_its_steps(gl, tmp_path, old, new, changed):
    path, line = _blinn(tmp_path, old, new)
    out = checked_against([path], "blinn_phong", code=1)
    assert out["marking"] == "carried"
    assert (out["first_failure"]["step"], out["first_failure"]["line"]) == (changed[0], line)
    assert [s["step"] for s in out["steps"] if s["verdict"] == "fail"] == changed
    after = [s for s in out["steps"] if s["verdict"] == "pass" and not s["right"]]
    assert after, "no step after the slip inherits its error"
    for s in after:     # right only given the slip: said, and naming the student's variables
        assert s["given"] and all(isinstance(n, str) for n in s["given"])


def test_strict_marking_fails_every_step_after_the_slip(gl, tmp_path):
    path, line = _blinn(tmp_path, *SLIPS[1][:2])
    out = checked_against([path], "blinn_phong", "--marking", "strict", code=1)
    assert out["marking"] == "strict" and out["first_failure"]["line"] == line
    failed = [s["step"] for s in out["steps"] if s["verdict"] == "fail"]
    assert {"light_dir", "n_dot_l", "half_vector", "diffuse", "color", "frag_color"} <= set(failed)
    assert all(not s["given"] for s in out["steps"])
