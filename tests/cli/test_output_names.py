"""What the commands print names the user's own things: a parameter's trace row, the uniforms among a
pixel's locals, a GLSL 1.x shader's built-ins (never the translation's `sdbg_` names, PNG axes included)."""

from __future__ import annotations

import json
from pathlib import Path

from shaderdbg.report.axes import axis_labels

from ..conftest import run_cli

LAB = Path(__file__).parents[2] / "examples" / "lab"

HELPER = """#version 330 core
in float t;
uniform float u_gain;
out vec4 c;
float twice(float x)
{
    return 2.0 * x * u_gain;
}
void main() {
    float y = twice(t);
    c = vec4(y);
}
"""


def test_a_parameters_trace_row_shows_its_declaration(gl, shader_file):
    """`x` is recorded on entry to twice (line 5, its body's `{` on line 6): its row says `float x`."""
    path = shader_file(HELPER)
    doc = json.loads(run_cli("trace", path, "--set", "t=0.25", "--set", "u_gain=3", "--at", "0,0",
                             "--size", "1x1", "--json").stdout)
    (row,) = [s for s in doc["steps"] if s["variable"] == "x"]
    assert (row["line"], row["function"], row["text"], row["value"]) == (5, "twice", "float x", [0.25])


def test_vars_at_a_pixel_lists_the_uniforms_it_ran_with(gl, shader_file):
    path = shader_file(HELPER)
    args = ("vars", path, "--at", "0,0", "--set", "t=0.25", "--set", "u_gain=3", "--size", "1x1")
    doc = json.loads(run_cli(*args, "--json").stdout)
    assert doc["uniforms"] == [{"name": "u_gain", "type": "float", "how": "held", "value": 3.0}]
    (row,) = [line for line in run_cli(*args).stdout.splitlines() if line.strip().startswith("u_gain")]
    assert row.split()[:4] == ["u_gain", "float", "3.0", "(uniform)"]


def test_no_translation_name_in_a_legacy_shaders_reports(gl):
    """vars, inspect's tables and JSON, and a heatmap's axes speak GLSL 1.x: gl_TexCoord[0], gl_FragColor."""
    shader = str(LAB / "texture.frag")
    for args in (("vars", shader), ("vars", shader, "--json"), ("inspect", "color", shader, "--at", "3,0"),
                 ("inspect", "color", shader, "--at", "3,0", "--json"), ("trace", shader, "--at", "3,0")):
        out = run_cli(*args).stdout
        assert "sdbg" not in out and "gl_TexCoord" in out, args
    insp = gl.inspect(shader, "color", scene=str(LAB / "texture.toml"))
    assert axis_labels(insp) == ("x: gl_TexCoord[0].x 0.0 to 1.0", None)
