"""The command line through click's CliRunner: output, JSON, heatmaps, and a clear error for every bad input."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from tests.conftest import run_cli as run

BAD = """#version 330 core
in vec3 n;
out vec4 c;
void main() {
    float x = dot(n, n);
    c = vec4(y, 1.0);
}
"""

SMALL = """#version 330 core
in vec3 n;
out vec4 c;
void main() {
    float len2 = dot(n, n);
    if (n.x > 0.5) discard;
    c = vec4(len2);
}
"""




def test_inspect_json_matches_the_api(gl):
    """--json at given pixels carries the same values as shaderdbg.inspect, in GL window coordinates."""
    out = json.loads(run("inspect", "n_dot_l", "--at", "0,0", "--at", "63,10", "--json").stdout)
    api = gl.inspect("blinn_phong", "n_dot_l")
    assert out["variable"] == "n_dot_l" and out["type"] == "float" and out["size"] == [64, 64]
    assert [(p["x"], p["y"]) for p in out["pixels"]] == [(0, 0), (63, 10)]
    for p in out["pixels"]:
        assert p["state"] == "ok"
        assert np.float32(p["value"][0]) == api.values[p["y"], p["x"], 0]
    assert out["inputs"]["u_shininess"] == 32.0
    assert out["held"]["v_normal"]["how"] == "vary-x"


def test_inspect_table_shows_states_and_held_inputs(gl, shader_file):
    """The terminal report names the state of each pixel and lists what was held and swept."""
    path = shader_file(SMALL)
    out = run("inspect", "len2", "--shader", path, "--vary", "n=0,0,0:1,0,0", "--at", "0,0",
              "--at", "63,0").stdout
    assert "discarded" in out and "ok" in out
    assert "0.0, 0.0, 0.0 → 1.0, 0.0, 0.0 across x" in out


def test_json_marks_nan_as_string(gl, shader_file):
    """Non-finite values come out as the strings "nan" / "inf", so the JSON stays valid."""
    path = shader_file(SMALL)
    out = json.loads(run("inspect", "n / len2", "--shader", path, "--line", "5", "--at", "0,0", "--json").stdout)
    assert out["pixels"][0]["value"] == ["nan", "nan", "nan"]


def test_image_writes_a_heatmap_and_protects_other_files(gl, tmp_path):
    """--image writes a PNG; it replaces its own PNGs but refuses a file the user owns."""
    target = tmp_path / "d.png"
    run("inspect", "diffuse", "--image", str(target))
    with Image.open(target) as im:
        assert im.size[0] > 256 and im.info.get("Software") == "shaderdbg"
    run("inspect", "specular", "--image", str(target))      # our own file: replaced
    mine = tmp_path / "mine.png"
    Image.new("RGB", (4, 4)).save(mine)
    before = mine.read_bytes()
    result = run("inspect", "diffuse", "--image", str(mine), code=2)
    assert "was not written by shaderdbg" in result.stderr
    assert mine.read_bytes() == before


def test_vars_lists_every_name(gl):
    """vars lists inputs, uniforms and locals with their types and assignment lines."""
    out = json.loads(run("vars", "--json").stdout)
    rows = {r["name"]: r for r in out["variables"]}
    assert rows["v_normal"]["kind"] == "input"
    assert rows["u_shininess"]["type"] == "float"
    assert rows["diffuse"]["function"] == "main" and rows["diffuse"]["assigned"] == [rows["diffuse"]["line"]]


def test_vars_lists_struct_fields(shader_file):
    """A struct-array uniform's fields appear with their paths."""
    path = shader_file("#version 330 core\nstruct L { vec3 color; float k; };\nuniform L u_l[2];\n"
                       "out vec4 c;\nvoid main() { c = vec4(u_l[1].color, 1.0); }\n")
    out = json.loads(run("vars", "--shader", path, "--json").stdout)
    names = [r["name"] for r in out["variables"]]
    assert "u_l[i].color" in names and "u_l[i].k" in names


def test_a_vectors_components_sweep_one_along_each_axis(gl):
    """The suggestion works as given: v_uv.x across x and v_uv.y across y reach the shader exactly."""
    doc = json.loads(run("inspect", "v_uv", "--shader", "texture", "--vary", "v_uv.x=0:1", "--vary-y", "v_uv.y=0:1",
                         "--size", "4x2", "--at", "3,1", "--json").stdout)
    assert doc["pixels"][0]["value"] == [0.875, 0.75]        # (3 + 0.5)/4 and (1 + 0.5)/2, exact in binary


def test_shaders_lists_the_bundled_default():
    """The bundled shader that is the default is listed by name."""
    assert "blinn_phong" in run("shaders").stdout.split()


def test_shaders_says_what_each_computes_and_its_lab_topic():
    """One line a shader: its name, its topic in the lab, its paper's one-line description."""
    from shaderdbg import resources
    rows = json.loads(run("shaders", "--json").stdout)
    assert [r["name"] for r in rows] == sorted(resources.bundled_shaders())
    assert all(r["topic"] and r["description"] for r in rows)
    by = {r["name"]: r for r in rows}
    assert by["spot_light"]["topic"] == "light sources" and by["bump_point"]["topic"] == "bump mapping"
    lines = run("shaders").stdout.splitlines()
    assert len(lines) == len(rows)
    line = next(l for l in lines if l.split()[0] == "grayscale")
    assert "texturing" in line and "0.299, 0.587, 0.114" in line


@pytest.mark.parametrize("args, code, needle", [
    (["inspect", "x", "--shader", "{bad}"], 4, "{bad}:6: fragment shader does not compile: `y' undeclared"),
    (["inspect", "diffus"], 2, "Did you mean diffuse"),
    (["inspect", "diffuse", "--line", "20"], 2, "not in scope at line 20"),
    (["inspect", "diffuse", "--line", "3"], 2, "holds no statement"),
    (["inspect", "diffuse", "--set", "u_shininess=abc"], 2, "'abc' is not a number"),
    (["inspect", "diffuse", "--set", "u_shinines=3"], 2, "Did you mean u_shininess"),
    (["inspect", "diffuse", "--set", "u_shininess"], 2, "expected NAME=VALUE"),
    (["inspect", "diffuse", "--set", "u_light_color=1,2"], 2, "vec3 takes 3 components"),
    (["inspect", "diffuse", "--vary", "v_normal=0,0,1"], 2, "expected A:B"),
    (["inspect", "diffuse", "--size", "0x4"], 2, "bad size"),
    (["inspect", "diffuse", "--size", "big"], 2, "expected WxH"),
    (["inspect", "diffuse", "--at", "1;2"], 2, "expected X,Y"),
    (["inspect", "diffuse", "--at", "64,0"], 2, "outside the 64x64 frame"),
    (["inspect", "diffuse", "--shader", "missing.frag"], 2, "does not exist"),
    (["inspect", "diffuse", "--shader", "blinn_phonk"], 2, "Did you mean blinn_phong"),
    (["inspect", "diffuse", "--texture", "u_tex=x.png"], 2, "unknown sampler"),
    (["inspect", "diffuse", "--hit", "0"], 2, "--hit must be 1 to 4294967295"),
    (["inspect", "diffuse", "--image", "out.txt"], 2, "name the file *.png"),
    (["inspect", "foo(normal)", "--line", "24"], 2, "cannot be captured here"),
    # click's own usage errors speak as ours do
    (["inspect", "diffuse", "--nope"], 2, "No such option '--nope'"),
    (["inspect"], 2, "Missing argument 'VARIABLE'"),
    (["inspect", "diffuse", "--line", "x"], 2, "'x' is not a valid integer"),
    (["vars", "--json", "blinn_phong", "extra"], 2, "unexpected extra argument"),
    # a vector swept both ways: sweep a component each way
    (["inspect", "texel", "--shader", "texture", "--vary", "v_uv=0:1", "--vary-y", "v_uv=0:1"], 2,
     "To sweep its components one along each axis: --vary v_uv.x=A:B --vary-y v_uv.y=A:B."),
])
def test_bad_input_gets_one_clear_line(gl, shader_file, args, code, needle):
    """Every bad input exits with its documented code and a one-line message on stderr, no traceback."""
    bad = shader_file(BAD, "bad.frag")
    args = [a.replace("{bad}", bad) for a in args]
    result = run(*args, code=code)
    err = result.stderr
    assert err.startswith("error: ")
    assert needle.replace("{bad}", bad) in err.splitlines()[0]
    assert "Traceback" not in err and result.stdout == ""


def test_compile_error_shows_the_users_line(gl, shader_file):
    """A compile error quotes the user's own line, not the instrumented source's."""
    bad = shader_file(BAD, "bad.frag")
    err = run("inspect", "x", "--shader", bad, code=4).stderr
    assert "c = vec4(y, 1.0);" in err
    assert "_sdbg" not in err


def _cli(*args, env=None):
    return subprocess.run([sys.executable, "-m", "shaderdbg", *args], capture_output=True, text=True,
                          env={**os.environ, **(env or {})}, timeout=120)


def test_no_context_says_what_to_install():
    """Without a usable EGL driver the CLI exits 3 and names the packages to install."""
    proc = _cli("inspect", "diffuse", env={"__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent.json"})
    assert proc.returncode == 3, proc.stderr
    assert proc.stderr.startswith("error: no headless OpenGL context")
    assert "libegl1" in proc.stderr and "Traceback" not in proc.stderr


def test_softpipe_gives_the_same_exact_values(gl):
    """--renderer softpipe (a second rasterizer, own process) runs and agrees within a few ULP."""
    proc = _cli("inspect", "n_dot_l", "--renderer", "softpipe", "--at", "5,7", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert "softpipe" in out["renderer"]
    # normalize() is not correctly rounded in GLSL, so the two may differ in the last bits
    mine = gl.inspect("blinn_phong", "n_dot_l", at=[(5, 7)])
    assert abs(np.float32(out["pixels"][0]["value"][0]) - mine.at(5, 7).value[0]) <= 4e-7


def test_python_dash_m_runs_the_cli():
    """`python -m shaderdbg` is the same CLI."""
    proc = _cli("shaders")
    assert proc.returncode == 0 and "blinn_phong" in proc.stdout


def test_error_on_the_probes_own_line_is_the_shaders(gl, shader_file):
    """A compile error on the very line the probe sits on is still the user's error (exit 4), not the probe's."""
    path = shader_file("#version 330 core\nin vec3 n;\nout vec4 c;\nvoid main() {\n"
                       "    float x = dot(n, n) + undefined_thing;\n    c = vec4(x);\n}\n")
    err = run("inspect", "x", "--shader", path, code=4).stderr
    assert err.startswith(f"error: {path}:5: fragment shader does not compile: `undefined_thing' undeclared")


def test_the_console_script_speaks_click_errors_as_ours():
    """Through `python -m shaderdbg` (os._exit path): `error:` first, the help hint after, exit 2."""
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-m", "shaderdbg", "inspect", "diffuse", "--nope"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and out.stdout == ""
    first, hint = out.stderr.splitlines()
    assert first.startswith("error: No such option '--nope'") and hint.endswith("shaderdbg inspect -h' for help.")


def test_color_never_drops_every_style_and_always_keeps_them(gl, monkeypatch):
    """--color never: no escape at all, even where the terminal is forced; --color always styles a pipe."""
    monkeypatch.setenv("FORCE_COLOR", "1")
    monkeypatch.setenv("NO_COLOR", "1")        # colours off by convention, bold and dim kept
    styled = run("inspect", "diffuse", "--size", "1x1").stdout
    assert "\x1b[1m" in styled and "\x1b[3" not in styled
    assert "\x1b" not in run("--color", "never", "inspect", "diffuse", "--size", "1x1").stdout
    assert "\x1b" not in run("--color", "never", "inspect", "diffusx", code=2).stderr
    monkeypatch.delenv("FORCE_COLOR")
    monkeypatch.delenv("NO_COLOR")
    assert "\x1b[1;31merror:" in run("--color", "always", "inspect", "diffusx", code=2).stderr


def test_a_cold_report_loads_no_more_than_it_needs():
    """`inspect diffuse` as a user first runs it: the table's statistics do not pull in numpy.ma (np.unique
    does; 25 ms of a cold start), and nothing loads emoji tables or the vertex-stage modules."""
    import subprocess
    import sys
    code = ("import sys; from shaderdbg.cli import cli\n"
            "try: cli(['inspect', 'diffuse', '--size', '2x2'])\n"
            "except SystemExit: pass\n"
            "print(' '.join(sorted(sys.modules)), file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    loaded = set(out.stderr.split())
    assert "shaderdbg.report.tables" in loaded          # it did print the report
    assert {"numpy.ma", "rich._emoji_codes", "shaderdbg.pipeline.vertex"}.isdisjoint(loaded), \
        {"numpy.ma", "rich._emoji_codes", "shaderdbg.pipeline.vertex"} & loaded
