"""The report as a first-time reader meets it: which shader and variable, values as GLSL writes them,
the held inputs in plain words, and the encoding's promise in one sentence."""

from __future__ import annotations

from tests.conftest import run_cli as run

BOOL_SHADER = """#version 330 core
uniform bool u_on;
uniform float u_k;
in float t;
out vec4 c;
void main() {
    float v = u_on ? t / 3.0 : 0.0;
    c = vec4(v, u_k, 0.0, 1.0);
}
"""


def test_the_first_line_names_the_shader_and_the_variable(gl):
    """`inspect diffuse` is the variable diffuse of blinn_phong, and says how to reach the shader diffuse."""
    first = run("inspect", "diffuse", "--size", "1x1").stdout.splitlines()[0]
    assert first.startswith("variable diffuse (vec3) of shader blinn_phong (the default; the bundled shader "
                            "diffuse is --shader diffuse)")
    first = run("inspect", "n_dot_l", "--shader", "phong", "--size", "1x1").stdout.splitlines()[0]
    assert first.startswith("variable n_dot_l (float) of shader phong,")


def test_held_values_read_as_glsl_writes_them(gl, shader_file):
    """true, not True; a float32 by its shortest spelling (0.1, 2.8333333), not its float64 digits."""
    out = run("inspect", "v", "--shader", shader_file(BOOL_SHADER), "--set", "u_on=true", "--set", "u_k=0.1",
              "--set", "t=2.8333333", "--size", "1x1").stdout
    held = {line.split()[0]: line.split()[2] for line in out.splitlines()
            if line.strip().split()[:1] in (["u_on"], ["u_k"], ["t"])}
    assert held == {"u_on": "true", "u_k": "0.1", "t": "2.8333333"}
    assert "0.9444444 " in out and "0.94444441" not in out and "True" not in out


def test_the_encoding_is_one_plain_sentence_after_the_values(gl):
    """No 2^24, no NaN payloads, no 'compiled probe': the promise in words, below the numbers."""
    out = run("inspect", "diffuse", "--size", "1x1").stdout
    for jargon in ("2^24", "NaN payloads", "subnormal", "compiled probe"):
        assert jargon not in out
    assert "(does not affect this value)" in out
    lines = out.splitlines()
    sentence = next(i for i, l in enumerate(lines) if l.startswith("The values are exact"))
    assert sentence > next(i for i, l in enumerate(lines) if l.startswith("held constant"))
    half = run("inspect", "diffuse", "--size", "1x1", "--encoding", "half").stdout
    assert "The values went through 16-bit floats" in half
