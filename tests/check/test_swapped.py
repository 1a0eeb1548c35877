"""Two values exchanged, diagnosed on GL: T and B swapped in a student's M_wt; Blinn-Phong's half vector in a
Phong shader (and the paper's matrix checked on its own, with numpy)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shaderdbg.check.targets import paper_inputs, probe_scenes
from shaderdbg.compare import paper as papers
from tests.conftest import checked_against

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"


def checked(files: list[str], against: str) -> dict:
    return checked_against((str(STUDENTS / f) for f in files), against, code=1)


def test_t_and_b_swapped_in_the_vertex_stage_fail_there_as_two_vectors_swapped(gl):
    out = checked(["bump_swapped_tb.vert", "bump_swapped_tb.frag"], "bump_directional")
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"], failure["stage"]) == ("to_tangent", "TBN", 24,
                                                                                       "vertex")
    assert out["diagnosis"]["kind"] == "swapped"
    assert ("`TBN` is the paper's `to_tangent` with rows 1 and 2 exchanged (the paper's `tangent` and "
            "`bitangent`): two vectors swapped") == out["diagnosis"]["text"]
    steps = [s["step"] for s in out["steps"]]
    assert all(s["verdict"] == "pass" for s in out["steps"][:steps.index("to_tangent")])   # T and B themselves right


def test_the_papers_m_wt_has_rows_t_b_n():
    """What the diagnosis reads: the paper's to_tangent, column by column as GLSL stores it, has the tangent,
    bitangent and normal as its rows."""
    for scene in probe_scenes("bump_directional"):
        steps = papers.paper_of("bump_directional").evaluate(paper_inputs("bump_directional", scene)).vertex
        m = np.asarray(steps.runs("to_tangent")[-1].value.value).reshape(-1, 3, 3)     # [vertex, column, row]
        for row, name in enumerate(("tangent", "bitangent", "normal")):
            assert np.allclose(m[:, :, row], np.asarray(steps.runs(name)[-1].value.value).reshape(-1, 3)), name


def test_the_half_vector_in_a_phong_shader_is_blinn_phongs(gl):
    out = checked(["phong_uses_half_vector.frag"], "phong")
    failure = out["first_failure"]
    assert (failure["step"], failure["student"], failure["line"]) == ("reflect_dir", "h", 22)
    assert out["diagnosis"]["kind"] == "sibling"
    assert out["diagnosis"]["text"] == "`h` is blinn_phong's `half_vector` where phong's `reflect_dir` belongs"
