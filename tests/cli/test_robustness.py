"""Never a wrong number with exit 0, never a traceback: odd shaders, odd values, odd files.

Every input here is made by the test. Each case is either right (exit 0 with the value the
shader computes) or a one-line ``error:`` with a non-zero exit.
"""

from __future__ import annotations

import json
import struct
import zlib

import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image

from shaderdbg.cli import cli
from shaderdbg.errors import CompileError, UsageError


def cli_run(*args):
    """The CLI in-process; a traceback (any exception but the exit) fails the test."""
    result = CliRunner().invoke(cli, [str(a) for a in args], catch_exceptions=True)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise result.exception
    return result


def one_line_error(result, code: int, needle: str = "") -> str:
    assert result.exit_code == code, (result.exit_code, result.stdout, result.stderr)
    first = result.stderr.splitlines()[0]
    assert first.startswith("error: "), result.stderr
    assert "Traceback" not in result.stderr
    assert needle in first, first
    return first


def value_of(result, pixel: int = 0):
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)["pixels"][pixel]["value"]


# -- the shader as written must compile --------------------------------------------------------

WRITTEN = {
    # a stray token the rewrite would not touch
    "stray": ("in vec3 n;\nout vec4 c;\nvoid main() {\n    float a = n.x;\n    c = vec4(a) foo;\n}\n", 5),
    # an integer input without `flat`: the rewrite turns inputs into globals
    "no_flat": ("in int v_i;\nout vec4 c;\nvoid main() {\n    int a = v_i;\n    c = vec4(a);\n}\n", 1),
    # an interface block without its `;`: the rewrite replaces the block whole
    "block_semicolon": ("in VS { vec3 n; } vs\nout vec4 c;\nvoid main() {\n    float a = vs.n.x;\n"
                        "    c = vec4(a);\n}\n", 2),
}


@pytest.mark.parametrize("case", sorted(WRITTEN))
def test_a_shader_the_driver_rejects_as_written_is_the_drivers_error(gl, shader_file, case):
    """What is inspected is what the driver accepts: the user's shader compiles as written, or the
    error is the driver's, at the user's line (exit 4), even where the rewrite would remove it."""
    body, line = WRITTEN[case]
    path = shader_file("#version 330 core\n" + body)
    first = one_line_error(cli_run("inspect", "a", "--shader", path, "--at", "0,0", "--json"), 4)
    assert first.startswith(f"error: {path}:{line + 1}: fragment shader does not compile:"), first
    with pytest.raises(CompileError) as e:
        gl.inspect(path, "a", size=(1, 1))
    assert e.value.line == line + 1


def test_a_version_line_without_its_hash_is_the_drivers_error(shader_file):
    """`version 330 core` without `#` is a legacy shader with a stray line 1: the driver's error."""
    path = shader_file("version 330 core\nin vec3 n;\nout vec4 c;\nvoid main() {\n    float a = n.x;\n"
                       "    c = vec4(a);\n}\n")
    first = one_line_error(cli_run("inspect", "a", "--shader", path), 4)
    assert f"{path}:1:" in first


def test_a_vertex_shader_is_compiled_as_written_too(gl, shader_file):
    """The vertex stage alone: the driver's error in the vertex shader, at its line."""
    vert = shader_file("#version 330 core\nin vec3 a_position;\nout float v_i;\nvoid main() {\n"
                       "    vec4 p = vec4(a_position, 1.0);\n    v_i = 1.0 bar;\n    gl_Position = p;\n}\n",
                       "v.vert")
    with pytest.raises(CompileError) as e:
        gl.inspect(None, "p", vert=vert)
    assert e.value.stage == "vertex" and e.value.line == 6


# -- integers: exact over the whole range, out of range an error --------------------------------

INTS = """#version 330 core
uniform int u_i;
uniform uint u_u;
uniform ivec4 u_iv;
out vec4 c;
void main() {
    int a = u_i;
    uint b = u_u;
    ivec4 v = u_iv;
    c = vec4(float(a), float(b), float(v.x), 1.0);
}
"""


@pytest.mark.parametrize("name, value", [("a", 2147483647), ("a", -2147483648), ("a", 16777217),
                                         ("b", 4294967295), ("b", 4294967294), ("b", 16777217)])
def test_integers_travel_exactly_over_their_whole_range(shader_file, name, value):
    """int and uint values reach the shader and come back exactly, unflagged, and `exact` says so."""
    path = shader_file(INTS)
    uniform = {"a": "u_i", "b": "u_u"}[name]
    result = cli_run("inspect", name, "--shader", path, "--at", "0,0", "--set", f"{uniform}={value}", "--json")
    doc = json.loads(result.stdout)
    assert doc["exact"] is True
    assert doc["pixels"][0]["value"] == [value] and doc["pixels"][0]["flags"] == []


def test_an_ivec4_spans_two_targets_exactly(gl, shader_file):
    """Four ints are eight halves: the second value target carries z and w."""
    values = [2147483647, -2147483648, 123456789, -7]
    insp = gl.inspect(shader_file(INTS), "v", set={"u_iv": values}, size=(1, 1))
    assert insp.values[0, 0].tolist() == values and not insp.frame.flags.any()


@pytest.mark.parametrize("setting, needle", [
    ("u_i=2147483648", "out of int's range (-2147483648 to 2147483647)"),
    ("u_i=-2147483649", "out of int's range"),
    ("u_u=4294967296", "out of uint's range (0 to 4294967295)"),
    ("u_u=-1", "is negative"),
    ("u_i=1.5", "is not an integer"),
    ("u_i=1e400", "is not an integer"),
])
def test_out_of_range_integers_are_an_error(shader_file, setting, needle):
    one_line_error(cli_run("inspect", "a", "--shader", shader_file(INTS), "--set", setting), 2, needle)


def test_a_float_beyond_float32_is_an_error(shader_file):
    """1e39 would silently become Inf in float32."""
    path = shader_file("#version 330 core\nuniform float u_k;\nout vec4 c;\nvoid main() {\n"
                       "    float a = u_k;\n    c = vec4(a);\n}\n")
    one_line_error(cli_run("inspect", "a", "--shader", path, "--set", "u_k=1e39"), 2, "beyond float32's range")
    result = cli_run("inspect", "a", "--shader", path, "--set", "u_k=3.4e38", "--at", "0,0", "--json")
    assert value_of(result) == [float(np.float32(3.4e38))]


def test_a_huge_hit_is_an_error(shader_file):
    one_line_error(cli_run("inspect", "a", "--shader", shader_file(INTS), "--hit", "99999999999999999999"), 2,
                   "--hit must be 1 to 4294967295")


# -- arrays ---------------------------------------------------------------------------------------

ARRAYS = """#version 330 core
struct L { vec3 color; };
uniform L u_l[2];
uniform float u_arr[3];
out vec4 c;
void main() {
    vec3 col = u_l[0].color + u_l[1].color;
    float s = u_arr[1];
    float t = u_arr[0] + u_arr[2];
    c = vec4(col * s * t, 1.0);
}
"""


@pytest.mark.parametrize("args, expected", [
    ((), [0.0]),                                   # only a non-last element read: used to raise IndexError
    (("--set", "u_arr=1,2,3"), [2.0]),
    (("--set", "u_arr[1]=7"), [7.0]),
    (("--set", "u_arr[2]=7"), [0.0]),
])
def test_uniform_arrays_read_partly(shader_file, args, expected):
    path = shader_file(ARRAYS)
    assert value_of(cli_run("inspect", "s", "--shader", path, "--at", "0,0", "--json", *args)) == expected


@pytest.mark.parametrize("args, needle", [
    (("inspect", "col", "--set", "u_l[2].color=1,0,0"), "'u_l[2]' is out of range: 'u_l' has 2 elements"),
    (("inspect", "col", "--set", "u_arr[3]=1"), "'u_arr[3]' is out of range"),
    (("inspect", "u_l[5].color"), "'u_l[5]' is out of range"),
    (("inspect", "col.w"), "not a swizzle"),
    (("inspect", "col[3]"), "'col[3]' is out of range: 'col' has 3 components"),
])
def test_an_index_out_of_range_is_an_error(shader_file, args, needle):
    one_line_error(cli_run(*args, "--shader", shader_file(ARRAYS)), 2, needle)


# -- names the driver holds but moderngl cannot read back whole -----------------------------------

def long_names_shader(uniform: str, sampler: str, input_: str) -> str:
    return (f"#version 330 core\nin float {input_};\nuniform float {uniform};\nuniform sampler2D {sampler};\n"
            f"out vec4 c;\nvoid main() {{\n    float a = {uniform} + {input_} + texture({sampler}, vec2(0.5)).r;\n"
            f"    c = vec4(a);\n}}\n")


def test_names_up_to_the_limit_work(shader_file):
    """255 characters for a uniform or sampler, 246 for a held input (after `_sdbg_in_`): they work."""
    u, s, i = "u" * 255, "s" * 255, "v" * 246
    path = shader_file(long_names_shader(u, s, i))
    result = cli_run("inspect", "a", "--shader", path, "--at", "0,0", "--json", "--set", f"{u}=0.75",
                     "--set", f"{i}=0.5")
    assert value_of(result) == [2.25]     # 0.75 + 0.5 + white


@pytest.mark.parametrize("which", ["uniform", "sampler", "input"])
def test_a_name_past_the_limit_is_a_clear_error(shader_file, which):
    """One character more: never silently unset (a sampler reading black, a --set captured as 0)."""
    names = {"uniform": "u" * 255, "sampler": "s" * 255, "input": "v" * 246}
    names[which] += "x"
    path = shader_file(long_names_shader(names["uniform"], names["sampler"], names["input"]))
    first = one_line_error(cli_run("inspect", "a", "--shader", path, "--at", "0,0"), 2, "is too long to set")
    assert f"({len(names[which])} characters)" in first
    assert ("at most 246" if which == "input" else "at most 255") in first


# -- textures --------------------------------------------------------------------------------------

TEXTURE = ("#version 330 core\nuniform sampler2D u_tex;\nout vec4 c;\nvoid main() {\n"
           "    vec4 t = texture(u_tex, vec2(0.5));\n    c = t;\n}\n")


def png16(path, pixels: np.ndarray) -> str:
    """A 16-bit colour PNG written by hand (Pillow cannot write one): Sub-filtered rows."""
    h, w, c = pixels.shape
    data = pixels.astype(">u2").view(np.uint8).reshape(h, w * c * 2).astype(np.int32)
    bpp = c * 2
    filtered = data.copy()
    filtered[:, bpp:] = (data[:, bpp:] - data[:, :-bpp]) % 256       # filter 1 (Sub)
    raw = b"".join(b"\x01" + bytes(row.astype(np.uint8)) for row in filtered)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    header = struct.pack(">IIBBBBB", w, h, 16, {3: 2, 4: 6}[c], 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
    return str(path)


def test_a_16_bit_grey_png_keeps_its_16_bits(shader_file, tmp_path):
    """40000/65535 reads 0.6104 (an RGBA16 texture), not 1.0 (clipped to 8 bits)."""
    image = tmp_path / "g16.png"
    Image.fromarray(np.full((4, 4), 40000, np.uint16)).save(image)
    got = value_of(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--texture", f"u_tex={image}",
                           "--at", "0,0", "--json"))
    assert got[:3] == pytest.approx([40000 / 65535] * 3, abs=1e-6) and got[3] == 1.0


@pytest.mark.parametrize("channels", [3, 4])
def test_a_16_bit_colour_png_keeps_its_16_bits(shader_file, tmp_path, channels):
    """Pillow reads a 16-bit colour PNG as 8 bits; shaderdbg reads the low bytes too."""
    rgba = np.array([1000, 40000, 65535, 30001][:channels], np.uint16)
    image = png16(tmp_path / "c16.png", np.broadcast_to(rgba, (3, 5, channels)).copy())
    got = value_of(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--texture", f"u_tex={image}",
                           "--at", "0,0", "--json"))
    expected = list(rgba / 65535) + ([] if channels == 4 else [1.0])
    assert got == pytest.approx(expected, abs=1e-6)


def test_a_texture_wider_than_the_driver_holds_is_refused_with_the_limit(shader_file, tmp_path):
    image = tmp_path / "wide.png"
    Image.new("RGB", (16385, 1)).save(image)
    one_line_error(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--texture", f"u_tex={image}"), 2,
                   "is 16385x1: the driver holds at most 16384x16384")


def test_a_decompression_bomb_is_refused_with_the_limit(shader_file, tmp_path):
    """20000x20000: Pillow's DecompressionBombError, before: now the size, and the limit."""
    image = tmp_path / "bomb.png"
    Image.new("1", (20000, 20000)).save(image)
    one_line_error(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--texture", f"u_tex={image}"), 2,
                   "is 20000x20000")


@pytest.mark.parametrize("content", [b"", b"not a png", b"\x89PNG\r\n\x1a\n\x00\x00"])
def test_a_broken_image_is_an_error(shader_file, tmp_path, content):
    image = tmp_path / "broken.png"
    image.write_bytes(content)
    one_line_error(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--texture", f"u_tex={image}"), 2,
                   "cannot read texture")


def test_a_heatmap_where_none_can_be_written_is_an_error(shader_file):
    one_line_error(cli_run("inspect", "t", "--shader", shader_file(TEXTURE), "--image", "/proc/x.png"), 2,
                   "cannot write")


# -- odd files and sources -------------------------------------------------------------------------

@pytest.mark.parametrize("spec, needle", [("/dev/null", "not a shader file: it is a device"),
                                          ("{tmp}", "not a shader file: it is a folder")])
def test_a_shader_that_is_no_file_says_what_it_is(tmp_path, spec, needle):
    one_line_error(cli_run("inspect", "a", "--shader", spec.format(tmp=tmp_path)), 2, needle)


def test_an_empty_shader_file_says_so(shader_file):
    one_line_error(cli_run("inspect", "a", "--shader", shader_file("")), 2, "is empty")


def test_an_include_is_a_clear_error(gl, shader_file):
    """moderngl would raise KeyError; shaderdbg says includes are not resolved, at the line."""
    path = shader_file('#version 330 core\n#include "common.glsl"\nout vec4 c;\nvoid main() {\n'
                       '    float a = 1.0;\n    c = vec4(a);\n}\n')
    for command in (("inspect", "a"), ("vars",)):
        one_line_error(cli_run(*command, "--shader", path), 2, f"{path}:2: '#include \"common.glsl\"'")
    with pytest.raises(UsageError, match="does not resolve #include"):
        gl.inspect(path, "a", size=(1, 1))


def nested_ifs(depth: int) -> str:
    return ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float a = 0.0;\n"
            + "    if (u < 1.0) {\n" * depth + "    a = 1.0;\n" + "    }\n" * depth + "    c = vec4(a);\n}\n")


def test_deep_nesting_is_walked_without_recursion(gl, shader_file):
    """400 nested ifs (the driver compiles them): vars, inspect and the hazard map, no RecursionError."""
    path = shader_file(nested_ifs(400))
    rows = json.loads(cli_run("vars", "--shader", path, "--json").stdout)["variables"]
    assert {r["name"] for r in rows} >= {"a", "u"}
    assert value_of(cli_run("inspect", "a", "--shader", path, "--at", "0,0", "--json")) == [1.0]
    assert cli_run("inspect", "a", "--shader", path, "--at", "0,0", "--hazards").exit_code == 0
    assert gl.inspect(path, "a", set={"u": 2.0}, size=(1, 1)).values[0, 0, 0] == 0.0


# -- the right error, or none -----------------------------------------------------------------------

CONST_LOCAL = """#version 330 core
in vec3 v_n;
out vec4 c;
float helper(float x) {
    float k = x * 2.0;
    return k;
}
void main() {
    const float k = 8.0;
    float a = v_n.x * k;
    float h = helper(a);
    c = vec4(a + h);
}
"""


def test_a_const_local_is_a_local(gl, shader_file):
    """`const float k = 8.0;` in main: captured after its declaration (was: exit 4, "`k' undeclared")."""
    path = shader_file(CONST_LOCAL)
    assert value_of(cli_run("inspect", "k", "--shader", path, "--at", "0,0", "--json")) == [8.0]
    assert gl.inspect(path, "a", set={"v_n": [0.5, 0, 0]}, size=(1, 1)).values[0, 0, 0] == 4.0


def test_a_name_in_several_functions_defaults_to_mains(shader_file):
    """`k` in main and in helper(): main's, and the report says where else; --function picks the other."""
    path = shader_file(CONST_LOCAL)
    doc = json.loads(cli_run("inspect", "k", "--shader", path, "--at", "0,0", "--set", "v_n=1,0,0",
                             "--json").stdout)
    assert doc["pixels"][0]["value"] == [8.0]
    assert "also declared in helper() line 5 (k@5, --function helper)" in doc["when"]
    assert value_of(cli_run("inspect", "k", "--function", "helper", "--shader", path, "--at", "0,0",
                            "--set", "v_n=1,0,0", "--json")) == [16.0]


def test_an_unknown_function_says_function(shader_file):
    one_line_error(cli_run("inspect", "k", "--function", "nosuch", "--shader", shader_file(CONST_LOCAL)), 2,
                   "unknown function for --function 'nosuch'. Known: helper, main.")


def test_the_unsized_array_message_reads_well(shader_file):
    path = shader_file("#version 330 core\nout vec4 c;\nvoid main() {\n    float offset[] = float[](0.0, 1.0);\n"
                       "    float a = offset[1];\n    c = vec4(a);\n}\n")
    first = one_line_error(cli_run("inspect", "offset", "--shader", path), 2, "sized by its initializer")
    assert "[ - 1]" not in first and "offset[0], offset[1], …" in first


BLOCK_VERT = """#version 330 core
in vec3 a_position;
out VS_OUT {
    vec3 n;
    float k;
} vs_out;
void main() {
    vs_out.n = a_position;
    vs_out.k = 0.5;
    gl_Position = vec4(a_position, 1.0);
}
"""
BLOCK_FRAG = """#version 330 core
in VS_OUT {
    vec3 n;
    float k;
} fs_in;
out vec4 c;
void main() {
    float a = fs_in.n.x + fs_in.k;
    c = vec4(a);
}
"""


def test_interface_blocks_meet_by_block_name(gl, shader_file):
    """`out VS_OUT {…} vs_out;` feeds `in VS_OUT {…} fs_in;` (the driver links it), and the report
    gives each member as received."""
    vert, frag = shader_file(BLOCK_VERT, "b.vert"), shader_file(BLOCK_FRAG, "b.frag")
    insp = gl.inspect(frag, "a", vert=vert, mesh="quad", size=(4, 4))
    x = insp.received["fs_in.n"][..., 0]
    np.testing.assert_allclose(insp.values[..., 0], x + 0.5, rtol=1e-6)
    assert set(insp.received) == {"fs_in.n", "fs_in.k"}
    other = shader_file(BLOCK_FRAG.replace("VS_OUT", "OTHER"), "o.frag")
    with pytest.raises(UsageError, match="fragment input block 'OTHER' is not an output block .*VS_OUT"):
        gl.inspect(other, "a", vert=vert)


def test_a_bundled_name_for_vert_is_its_vertex_stage(gl):
    """`--vert gouraud` loads gouraud.vert (it loaded gouraud.frag as a vertex shader)."""
    insp = gl.inspect(None, "v_color", vert="gouraud", mesh="triangle")
    assert insp.shader == "gouraud.vert" and insp.gtype.name == "vec3"
    one_line_error(cli_run("inspect", "x", "--vert", "blinn_phong"), 2, "has no vertex stage")


@pytest.mark.parametrize("detail", ["0", "-1", "3000"])
def test_a_detail_out_of_range_is_refused_before_work(detail):
    one_line_error(cli_run("inspect", "color", "--shader", "gouraud", "--mesh", "sphere", "--detail", detail), 2,
                   f"mesh detail must be 1 to 512 (got {detail})")


SKY_VERT = """#version 330 core
in vec3 a_position;
out vec3 v_dir;
void main() {
    v_dir = a_position;
    vec4 pos = vec4(a_position.xy + OFFSET, 0.5, 1.0);
    gl_Position = pos.xyww;
}
"""
SKY_FRAG = """#version 330 core
in vec3 v_dir;
out vec4 c;
void main() {
    vec3 d = v_dir + vec3(0.0, 0.0, 1.0);
    c = vec4(d, 1.0);
}
"""


def test_a_skybox_at_depth_one_is_drawn(gl, shader_file):
    """gl_Position = pos.xyww puts the depth at exactly 1.0: drawn with LEQUAL, as an application would."""
    vert = shader_file(SKY_VERT.replace("OFFSET", "0.0"), "sky.vert")
    insp = gl.inspect(shader_file(SKY_FRAG, "sky.frag"), "d", vert=vert, size=(8, 8))
    assert (insp.states == 0).all()


def test_a_mesh_that_misses_the_frame_says_why(shader_file):
    vert = shader_file(SKY_VERT.replace("OFFSET", "5.0"), "away.vert")
    first = one_line_error(cli_run("inspect", "d", "--shader", shader_file(SKY_FRAG, "sky.frag"), "--vert", vert),
                           2, "no fragment of the quad mesh reached the frame: 0 of 4 vertices are inside")
    assert "x 4…6" in first


# -- a driver that crashes or hangs: the console script watches it --------------------------------

def console(*args, timeout=120):
    import subprocess
    import sys
    return subprocess.run([sys.executable, "-m", "shaderdbg", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def test_a_driver_that_crashes_is_a_one_line_error(gl, shader_file):
    """Mesa segfaults compiling a 20,000-term sum: exit 5 and one line naming the driver and the
    phase, not a silent death by SIGSEGV (exit -11). A driver that copes may answer 0 or 4."""
    path = shader_file("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float a = "
                       + " + ".join(f"u * {i}.0" for i in range(20000)) + ";\n    c = vec4(a);\n}\n")
    done = console("inspect", "a", "--shader", path, "--at", "0,0")
    assert done.returncode in (0, 4, 5), (done.returncode, done.stderr[-500:])
    if done.returncode == 5:
        assert done.stderr.splitlines() == [done.stderr.strip()], done.stderr
        assert done.stderr.startswith("error: the GL driver crashed (SIGSEGV) while compiling")
        assert path in done.stderr


def test_a_driver_that_hangs_is_stopped_by_the_timeout(gl, shader_file):
    """A 50-million-element local array keeps llvmpipe busy for minutes: --timeout 2 stops it."""
    path = shader_file("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n"
                       "    float big[50000000];\n    big[int(u)] = 1.0;\n    float a = big[int(u) + 1];\n"
                       "    c = vec4(a);\n}\n")
    import time
    start = time.monotonic()
    done = console("inspect", "a", "--shader", path, "--at", "0,0", "--timeout", "2", timeout=60)
    assert time.monotonic() - start < 30
    assert done.returncode in (0, 4, 5), (done.returncode, done.stderr[-500:])
    if done.returncode == 5:
        assert done.stderr.startswith("error: the GL driver did not finish ") and "within 2 s" in done.stderr
        assert len(done.stderr.strip().splitlines()) == 1


def test_the_guard_passes_output_and_exit_codes_through():
    """Watched, a run is what it was: its JSON on stdout, its error and exit code."""
    done = console("inspect", "diffuse", "--at", "0,0", "--json", "--size", "4x4")
    assert done.returncode == 0 and json.loads(done.stdout)["variable"] == "diffuse"
    done = console("inspect", "nosuch", "--size", "4x4")
    assert done.returncode == 2 and done.stderr.startswith("error: unknown variable 'nosuch'")
    done = console("inspect", "diffuse", "--size", "4x4", "--timeout", "0", "--at", "0,0", "--json")
    assert done.returncode == 0


@pytest.mark.parametrize("args, needle", [
    (("inspect", "diffuse", "--line", "abc"), "error: Invalid value for '--line'"),
    (("inspect",), "error: Missing argument 'VARIABLE'."),
    (("inspect", "diffuse", "--nosuch"), "error: No such option '--nosuch'."),
    (("inspect", "diffuse", "--timeout", "-1"), "error: Invalid value for '--timeout'"),
])
def test_a_bad_option_is_an_error_line_too(args, needle):
    """click's own errors start `error:` like ours (then where to find help), exit 2."""
    result = cli_run(*args)
    assert result.exit_code == 2 and result.stderr.startswith(needle), result.stderr
    assert "Traceback" not in result.stderr


def test_an_include_anywhere_on_a_line_is_a_clear_error(shader_file):
    """moderngl resolves `#include "…"` wherever it stands (a stray one mid-line too): said, not a KeyError."""
    path = shader_file('#version 330 core\nout vec4 c;\nvoid main() {\n    float a = 1.0; #include "x.glsl"\n'
                       '    c = vec4(a);\n}\n')
    one_line_error(cli_run("inspect", "a", "--shader", path), 2, f"{path}:4: '#include \"x.glsl\"'")


def test_a_global_initialised_from_an_input_sees_the_input(gl, shader_file):
    """`vec3 color = v_color;` at global scope (Mesa accepts it) runs after the inputs are fed, as the
    driver runs it before main: the value set, not 0 (the fuzzer's find)."""
    path = shader_file("#version 330 core\nin vec3 v_color;\nout vec4 c;\nvec3 color = v_color * 2.0,\n"
                       "     other = vec3(1.0);\nvoid main() {\n    c = vec4(color + other, 1.0);\n}\n")
    insp = gl.inspect(path, "c", set={"v_color": [0.5, 0.125, 0.25]}, size=(1, 1))
    assert insp.values[0, 0].tolist() == [2.0, 1.25, 1.5, 1.0]
    assert gl.inspect(path, "color", set={"v_color": [0.5, 0.125, 0.25]}, size=(1, 1)).values[0, 0].tolist() \
        == [1.0, 0.25, 0.5]
