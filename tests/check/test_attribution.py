"""One attribution per paper step, the same in the mapping, the steps, the failure, --json and grade; the JSON's keys.

Marked strictly (``--marking strict``): every step after the slip is judged against the paper's own chain and
fails, each as the student's variable that computes it.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from shaderdbg.check.attribute import operands, reads
from shaderdbg.check.names import translate
from shaderdbg.check.names import similarity
from shaderdbg.check.targets import bundled_stages, probe_scenes
from shaderdbg.compare import paper as papers
from shaderdbg.pipeline.inspector import Inspector
from shaderdbg.pipeline.shader import load
from shaderdbg.scene.spec import resolve
from tests.conftest import run_cli as run

STUDENTS = Path(__file__).parent.parent / "shaders" / "students"
NO_NORMALIZE = str(STUDENTS / "diffuse_no_normalize.frag")

#: diffuse_no_normalize.frag: N (line 13) is never normalized, so every step after it is off and agrees with nothing
EXPECTED = {"normal": ("N", 13, "diagnosis"), "light_dir": ("L", 14, "value"), "n_dot_l": ("NdotL", 15, "name"),
            "diffuse": ("result", 16, "operands"), "frag_color": ("outColor", 17, "name")}


@pytest.fixture(scope="module")
def doc():
    (out,) = json.loads(run("check", NO_NORMALIZE, "--against", "diffuse", "--marking", "strict", "--json", code=1).stdout)["shaders"]
    return out


def test_compound_names_split_another_way_are_alike():
    assert similarity("n_dot_l", "NdotL") == 0.9       # camelCase reads `Ndot`, `L`: the same letters
    assert similarity("n_dot_l", "NdotH") < 0.75
    assert similarity("diffuse", "result") < 0.5


def test_the_bundled_statement_gives_a_steps_operands_and_the_students_reads():
    own = bundled_stages("diffuse").fragment
    known = {"normal", "light_dir", "n_dot_l", "diffuse", "u_light_diffuse", "u_material_diffuse", "v_normal"}
    assert operands(own, "n_dot_l", known) == {"normal", "light_dir"}
    assert operands(own, "diffuse", known) == {"n_dot_l", "u_light_diffuse", "u_material_diffuse"}
    assert {"NdotL", "Ld", "Md"} <= reads(load(NO_NORMALIZE), "result")


def test_each_step_is_attributed_once_alike_in_mapping_steps_and_failure(gl, doc):
    rows = {m["paper"]: (m["student"], m["line"], m["how"]) for m in doc["mapping"] if m["kind"] == "step"}
    assert rows == EXPECTED
    steps = {s["step"]: (s["student"], s["line"]) for s in doc["steps"]}
    assert steps == {p: (s, line) for p, (s, line, _) in EXPECTED.items()}
    # downstream of N, the steps fail as the student's own variables, judged on their values
    for name in ("n_dot_l", "diffuse"):
        step = next(s for s in doc["steps"] if s["step"] == name)
        assert step["verdict"] == "fail" and step["worst"] and step["max_error"] > step["tolerance"]
    f = doc["first_failure"]
    assert (f["step"], f["student"], f["line"]) == ("normal", "N", 13) and "normalize()" in f["diagnosis"]
    assert (doc["diagnosis"]["student"], doc["diagnosis"]["line"]) == ("N", 13)


def test_the_text_report_and_grade_say_the_same(gl):
    text = " ".join(run("check", NO_NORMALIZE, "--against", "diffuse", "--marking", "strict", code=1).stdout.split())
    for row in ("normal step N 13 by diagnosis", "n_dot_l step NdotL 15 by name",
                "diffuse step result 16 by its operands", "n_dot_l (NdotL) 15", "diffuse (result) 16"):
        assert row in text, row
    assert "the first step that diverges is `normal` (`N`) (line 13)" in text
    assert "— missing" not in text and "not found" not in text      # no step left to nobody
    (row,) = json.loads(run("grade", NO_NORMALIZE, "--against", "diffuse", "--marking", "strict", "--json", code=1).stdout)
    f = row["first_failure"]
    assert (f["step"], f["student"], f["line"]) == ("normal", "N", 13)
    tests = {t["name"]: (t["student"], t["line"]) for t in row["tests"]}
    assert tests == {p: (s, line) for p, (s, line, _) in EXPECTED.items()}


def test_of_two_floats_the_one_that_reads_the_operands_is_n_dot_l(gl):
    """`facing = dot(N, N)` runs right after L, where the paper's n_dot_l stands, so position alone cannot
    tell; `shade = max(dot(N, L), 0.0)` reads N and L, the student's normal and light_dir: it is n_dot_l."""
    (out,) = json.loads(run("check", str(STUDENTS / "diffuse_two_floats.frag"), "--against", "diffuse",
                            "--marking", "strict", "--json", code=1).stdout)["shaders"]
    rows = {m["paper"]: (m["student"], m["line"], m["how"]) for m in out["mapping"] if m["kind"] == "step"}
    assert rows["n_dot_l"] == ("shade", 16, "operands")
    assert rows["diffuse"] == ("result", 17, "operands")
    assert "facing" not in {m["student"] for m in out["mapping"]}


def _typed(value, kind) -> bool:
    return value is None if kind is None else isinstance(value, kind) and not (kind is int and isinstance(value, bool))


def test_the_documented_json_keys_and_the_worst_samples_are_the_gpus_and_the_papers(gl, doc):
    number = (int, float)
    for key, kind in (("shader", str), ("against", str), ("verdict", str), ("mapping", list), ("steps", list),
                      ("first_failure", dict)):
        assert _typed(doc[key], kind), key
    for m in doc["mapping"]:
        assert _typed(m["paper"], str) and _typed(m["how"], str) and (m["student"] is None or _typed(m["student"], str))
    for f, kind in (("step", str), ("line", int), ("student", str), ("diagnosis", str)):
        assert _typed(doc["first_failure"][f], kind), f
    for s in doc["steps"]:
        for key, kind in (("step", str), ("student", str), ("line", int), ("verdict", str), ("max_error", number),
                          ("tolerance", number), ("unit", str), ("worst", list), ("worst_at", dict)):
            assert _typed(s[key], kind), (s["step"], key)
        assert s["unit"] == "absolute" and "values" not in s
        assert (s["max_error"] > s["tolerance"]) == (s["verdict"] == "fail")
        assert s["worst"][0]["probe"] == s["worst_at"]["probe"]
        assert (s["worst"][0]["x"], s["worst"][0]["y"]) == (s["worst_at"]["x"], s["worst_at"]["y"])
    # the samples against an inspection of the student's variable and the paper worked from the probe scene
    names = {m["paper"]: m["student"] for m in doc["mapping"] if m["kind"] == "input"}
    probes = {p.name: p for p in probe_scenes("diffuse")}
    own = bundled_stages("diffuse").fragment
    inspector = Inspector()
    for s in (s for s in doc["steps"] if s["step"] in ("normal", "n_dot_l")):
        probe = probes[s["worst_at"]["probe"]]
        spec = translate(probe.spec, names)
        insp = inspector.inspect(NO_NORMALIZE, s["student"], set=spec.set, vary=spec.vary, vary_y=spec.vary_y,
                                 textures=spec.textures, size=spec.size)
        want = papers.paper_of("diffuse").evaluate(papers.Inputs.of_scene(resolve(own.info, probe.spec)))
        paper = want.runs(s["step"])[-1].value.expected(insp.values.shape)
        for sample in s["worst"]:
            x, y = sample["x"], sample["y"]
            assert sample["gpu"] == insp.values[y, x].tolist()
            np.testing.assert_allclose(sample["paper"], paper[y, x], rtol=1e-12)
        assert not np.allclose(sample["gpu"], sample["paper"], atol=1e-3)      # the step does fail there


def test_the_docs_json_block_names_every_key_and_no_other(doc):
    readme = (Path(__file__).parent.parent.parent / "docs" / "how-to" / "check.md").read_text()
    block = readme.split("one entry per\nchecked shader:\n\n```\n", 1)[1].split("```", 1)[0]
    documented = set(re.findall(r'"(\w+)"', block)) - {"pass", "fail", "absolute"}

    def keys(value) -> set[str]:
        if isinstance(value, dict):
            return set(value) | {k for v in value.values() for k in keys(v)}
        return {k for v in value for k in keys(v)} if isinstance(value, list) else set()
    optional = {"as", "mesh", "vertex"}         # a converted field's, a pair's probe mesh, a vertex step's sample
    assert documented == keys(doc) | optional
