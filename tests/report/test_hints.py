"""A hint where a value is NaN, Inf or 0 at every pixel because an input was never given; one style
for the held values nothing gave."""

from __future__ import annotations

import json

from ..conftest import run_cli

SHADER = """#version 330 core
in vec3 v_normal;
uniform vec3 u_light;
uniform float u_k;
uniform float u_scale = 0.0;
out vec4 c;
void main() {
    vec3 n = normalize(v_normal);
    float d = max(dot(u_light, u_light), 0.0);
    float r = 1.0 / u_k;
    float s = 1.0 / u_scale;
    c = vec4(n * d * r * s, 1.0);
}
"""
SMALL = ("--size", "4x4", "--json")


def hints(shader: str, variable: str, *extra: str) -> list[dict]:
    return json.loads(run_cli("inspect", variable, shader, *SMALL, *extra).stdout)["hints"]


def test_nan_names_the_input_never_given_its_value_and_the_fix(gl, shader_file):
    """normalize(v_normal) with v_normal never given (held at 0) is NaN; the hint says so, and its
    --set, as printed, makes the value finite and the hint go."""
    path = shader_file(SHADER)
    (hint,) = hints(path, "n")
    assert hint["kind"] == "nan" and hint["pixels"] == hint["of"] == 16
    assert hint["inputs"] == [{"name": "v_normal", "type": "vec3", "held": "0.0, 0.0, 0.0"}]
    assert hint["fixes"][0] == "--set v_normal=0,0,1"
    assert "s.toml beside the shader" in hint["fixes"][1]
    fixed = json.loads(run_cli("inspect", "n", path, *SMALL, *hint["fixes"][0].split()).stdout)
    assert fixed["hints"] == [] and fixed["pixels"][0]["value"] == [0.0, 0.0, 1.0]


def test_inf_from_a_uniform_never_given(gl, shader_file):
    (hint,) = hints(shader_file(SHADER), "r")
    assert hint["kind"] == "inf" and [i["name"] for i in hint["inputs"]] == ["u_k"]
    assert hint["fixes"][0] == "--set u_k=1.0"


def test_zero_everywhere_names_only_the_inputs_it_reads_that_nothing_gave(gl, shader_file):
    """d = max(dot(u_light, u_light), 0.0) reads u_light, not v_normal (also never given)."""
    (hint,) = hints(shader_file(SHADER), "d")
    assert hint["kind"] == "zero" and [i["name"] for i in hint["inputs"]] == ["u_light"]
    assert "d is 0 at every pixel, and nothing gave u_light (vec3: held at 0.0, 0.0, 0.0). Give it" in hint["text"]


def test_no_hint_where_the_shader_gives_the_value_itself_or_the_scene_does(gl, shader_file):
    """u_scale = 0.0 is the shader's own initializer: its Inf is the shader's doing, not a missing
    input; a bundled shader in its own scene has none."""
    assert hints(shader_file(SHADER), "s", "--set", "v_normal=1,0,0") == []
    assert json.loads(run_cli("inspect", "half_vector", "--json").stdout)["hints"] == []


def test_the_table_prints_the_hint_and_one_style_for_values_nothing_gave(gl, shader_file):
    out = run_cli("inspect", "n", shader_file(SHADER), "--size", "4x4").stdout
    assert "hint: n is NaN at every pixel, and nothing gave v_normal" in out
    assert "(default)" not in out and "(not set)" not in out
    rows = {line.split()[0]: line for line in out.splitlines() if line.strip().startswith(("v_", "u_"))}
    assert "0.0, 0.0, 0.0 (not given)" in rows["v_normal"]
    assert "0.0, 0.0, 0.0 (not given)" in rows["u_light"]         # not read by this probe: the type's zero
    assert "0.0 (not given: the shader's initializer)" in rows["u_scale"]


def test_a_trace_and_the_locals_say_where_nan_first_appears_and_why(gl, shader_file):
    path = shader_file(SHADER)
    doc = json.loads(run_cli("trace", path, "--at", "1,1", *SMALL).stdout)
    (hint,) = doc["hints"]
    assert hint["variable"] == "n (line 8)" and hint["kind"] == "nan"
    assert [i["name"] for i in hint["inputs"]] == ["v_normal"]
    assert "hint: n (line 8) is NaN at this pixel" in run_cli("trace", path, "--at", "1,1", "--size", "4x4").stdout
    assert "hint: n (line 8) is NaN at this pixel" in run_cli("vars", path, "--at", "1,1", "--size", "4x4").stdout
