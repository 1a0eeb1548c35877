"""Tests for shaderdbg.instrument: capture plans, generated GLSL text, kept line numbers, errors."""

from __future__ import annotations

import re

import pytest

from shaderdbg.decode.encodings import ENCODINGS
from shaderdbg.errors import BadValue, NoStatement, NotCapturable, NotInScope, UnknownVariable, UsageError
from shaderdbg.instrument.plan import USER_MAIN, Probe, path_type, plan_capture
from shaderdbg.instrument.rewrite import instrument
from shaderdbg.syntax.tree import parse
from shaderdbg.types import glsl_type

F32 = ENCODINGS["float32"]

SRC = """\
#version 330 core
// A lab-style shader for the instrument tests.
precision highp float;
struct Light { vec3 color; float k; };
uniform Light u_lights[2];
uniform Light u_light;
uniform float u_k;
uniform float u_w[4];
uniform sampler2D u_tex;
uniform mat3 u_m;
layout(location = 0) in highp vec3 v_n;
flat in int v_id;
smooth in mediump vec2 v_uv;
in uint v_mask;
layout(location = 0) out vec4 fragColor;
float g_total;
float helper(float a) {
    if (a < 0.0) discard;
    return a * 2.0;
}
void shade(inout vec3 c, float s) {
    c *= s;
    if (s > 4.0) discard;
}
void main() {
    float y = helper(u_k);
    if (y > 1.0) y = 2.0;
    vec3 c = u_lights[1].color;
    shade(c, y);
    for (int i = 0; i < 2; i++) y += float(i);
    if (v_id > 3) discard;
    if (y < 0.0)
        return;
    float never;
    g_total = y;
    fragColor = vec4(c * y + v_n, v_uv.x);
}
"""


def line_of(source: str, snippet: str) -> int:
    """The 1-based number of the one line of `source` containing `snippet`."""
    hits = [i for i, text in enumerate(source.splitlines(), 1) if snippet in text]
    assert len(hits) == 1, f"{snippet!r} is on lines {hits}"
    return hits[0]


def cap(expr: str) -> str:
    return f"if (_sdbg_take()) _sdbg_capture({expr});"


def line_map(source: str) -> dict[tuple[int, int], str]:
    """(source string, line) -> text, following #line directives as GLSL 3.30+ reads them.

    `#line L S` makes the next line line L of source string S.
    """
    out: dict[tuple[int, int], str] = {}
    string, line = 0, 1
    for text in source.split("\n"):
        m = re.match(r"\s*#\s*line\s+(\d+)(?:\s+(\d+))?\s*$", text)
        if m:
            line, string = int(m.group(1)), int(m.group(2)) if m.group(2) else string
            continue
        assert (string, line) not in out, f"line {line} of string {string} appears twice"
        out[(string, line)] = text
        line += 1
    return out


def part(source: str, string: int) -> str:
    """The text of one source string of an instrumented shader (0 user, 1 runtime, 2 wrapper)."""
    m = line_map(source)
    return "\n".join(text for (s, _), text in sorted(m.items()) if s == string)


def build(src=SRC, sweep=(), enc=F32, **probe):
    info = parse(src)
    return instrument(info, plan_capture(info, Probe(**probe)), enc, list(sweep))


def assert_lines_kept(original: str, instrumented: str, changed: dict[str, str]):
    """Every user line sits on its own number in source string 0; lines named in `changed`
    (by a snippet of the original) hold the given text, whitespace-normalised, the rest are identical."""
    m = line_map(instrumented)
    user = {line: text for (s, line), text in m.items() if s == 0}
    lines = original.split("\n")
    assert sorted(user) == list(range(1, len(lines) + 1)), "string 0 lines are not 1..N"
    expected = {line_of(original, k): v for k, v in changed.items()}
    for number, text in enumerate(lines, 1):
        if number in expected:
            assert " ".join(user[number].split()) == " ".join(expected[number].split()), f"line {number}"
        else:
            assert user[number] == text, f"line {number}"


# -- structure and line numbers -------------------------------------------------------------

STRIPPED = {
    "layout(location = 0) in highp vec3 v_n;": "highp vec3 v_n;",
    "flat in int v_id;": "int v_id;",
    "smooth in mediump vec2 v_uv;": "mediump vec2 v_uv;",
    "in uint v_mask;": "uint v_mask;",
    "layout(location = 0) out vec4 fragColor;": "vec4 fragColor;",
    "if (a < 0.0) discard;": "if (a < 0.0) { _sdbg_discard(); }",
    "if (s > 4.0) discard;": "if (s > 4.0) { _sdbg_discard(); return; }",
    "if (v_id > 3) discard;": "if (v_id > 3) { _sdbg_discard(); return; }",
    "void main() {": f"void {USER_MAIN}() {{",
}


def test_every_user_line_keeps_its_number():
    """Under the #line mapping, string 0 line N is the user's line N (edits stay on their line)."""
    out = build(expression="y", function="main")
    assert_lines_kept(SRC, out.source, {
        **STRIPPED,
        "float y = helper(u_k);": "float y = helper(u_k); " + cap("y"),
        "if (y > 1.0) y = 2.0;": "if (y > 1.0) { y = 2.0; " + cap("y") + " }",
        "for (int i = 0;": "for (int i = 0; i < 2; i++) { y += float(i); " + cap("y") + " }",
    })


def test_lines_kept_with_a_swept_uniform():
    """The renamed uniform and its copy share the declaration's line."""
    out = build(expression="u_k", sweep=["u_lights[1].color"])
    assert_lines_kept(SRC, out.source, {
        **STRIPPED,
        "uniform Light u_lights[2];": "uniform Light _sdbg_u_u_lights[2]; Light u_lights[2];",
    })


def test_lines_kept_when_declarations_follow_version_directly():
    """With no header comment the runtime still slots in without moving user lines."""
    src = "#version 330 core\nin float v_a;\nout vec4 o;\nvoid main() {\n    o = vec4(v_a);\n}\n"
    out = build(src, expression="o")
    assert out.source.startswith("#version 330 core\n#line 1 1\n")
    assert_lines_kept(src, out.source, {
        "in float v_a;": "float v_a;", "out vec4 o;": "vec4 o;", "void main() {": f"void {USER_MAIN}() {{",
        "o = vec4(v_a);": "o = vec4(v_a); " + cap("o"),
    })


def test_lines_kept_with_a_multiline_layout_qualifier():
    """A qualifier spanning lines is stripped without pulling the next line up."""
    src = ("#version 330 core\nlayout(location = 0)\nin vec3 v_n;\nout vec4 o;\nvoid main() {\n"
           "    o = vec4(v_n, 1.0);\n}\n")
    out = build(src, expression="o")
    assert_lines_kept(src, out.source, {
        "layout(location = 0)": "", "in vec3 v_n;": "vec3 v_n;", "out vec4 o;": "vec4 o;",
        "void main() {": f"void {USER_MAIN}() {{", "o = vec4(v_n, 1.0);": "o = vec4(v_n, 1.0); " + cap("o"),
    })


def test_user_main_renamed_and_new_main_appended():
    """The user's main becomes _sdbg_user_main; the only main is the wrapper's, which calls it."""
    out = build(expression="u_k")
    user, wrapper = part(out.source, 0), part(out.source, 2)
    assert re.search(r"\bvoid\s+main\s*\(", user) is None
    assert f"void {USER_MAIN}()" in user
    assert len(re.findall(r"\bvoid\s+main\s*\(", out.source)) == 1
    assert re.search(r"\bvoid\s+main\s*\(", wrapper)
    begin, call, end = (wrapper.index(s) for s in ("_sdbg_begin();", f"{USER_MAIN}();", "_sdbg_end();"))
    assert begin < call < end


def test_runtime_is_source_string_1_before_user_code():
    """The capture runtime and encoding sit in string 1, after #version and before user declarations."""
    out = build(expression="u_k", enc=ENCODINGS["bits"])
    runtime = part(out.source, 1)
    assert "void _sdbg_capture(float v)" in runtime
    assert "out uvec4 _sdbg_out0" in runtime          # the bits encoding's half
    assert out.source.index("#version") < out.source.index("#line 1 1") < out.source.index("struct Light")
    assert "_sdbg_capture(float v)" not in part(out.source, 0)


# -- discard --------------------------------------------------------------------------------

def test_discard_becomes_flag_with_return_only_in_void_functions():
    """Each discard calls _sdbg_discard(); `return;` follows in void functions, not in helper()."""
    user = part(build(expression="u_k").source, 0)
    assert "discard" not in re.sub(r"_sdbg_discard", "", user)
    assert user.count("_sdbg_discard();") == 3
    assert "if (a < 0.0) { _sdbg_discard(); }" in user
    assert user.count("{ _sdbg_discard(); return; }") == 2


# -- inputs, outputs, uniforms --------------------------------------------------------------

def test_held_inputs_fed_from_uniforms():
    """Each input not swept is a plain global set from a `_sdbg_in_<name>` uniform of its type."""
    out = build(expression="u_k")
    assert out.held == {n: f"_sdbg_in_{n}" for n in ("v_n", "v_id", "v_uv", "v_mask")}
    assert out.swept == {}
    runtime, wrapper = part(out.source, 1), part(out.source, 2)
    for name, type_ in (("v_n", "vec3"), ("v_id", "int"), ("v_uv", "vec2"), ("v_mask", "uint")):
        assert f"uniform {type_} _sdbg_in_{name};" in runtime
        assert f"{name} = _sdbg_in_{name};" in wrapper
    user = part(out.source, 0)
    assert not re.search(r"\b(in|flat|smooth|layout)\b[^;]*\bv_(n|id|uv|mask)\b", user)


@pytest.mark.parametrize("path, type_, sampler, swizzle", [
    ("v_n", "vec3", "sampler2D", "xyz"),
    ("v_id", "int", "isampler2D", "x"),
    ("v_mask", "uint", "usampler2D", "x"),
    ("v_uv", "vec2", "sampler2D", "xy"),
])
def test_swept_input_reads_texel_fetch(path, type_, sampler, swizzle):
    """A swept input reads its pixel's texel from `_sdbg_tex0` with a sampler of its kind."""
    out = build(expression="u_k", sweep=[path])
    assert out.swept == {path: "_sdbg_tex0"}
    assert path not in out.held and len(out.held) == 3
    assert f"uniform {sampler} _sdbg_tex0;" in part(out.source, 1)
    assert (f"{path} = {type_}(texelFetch(_sdbg_tex0, SDBG_PIXEL, 0).{swizzle});"
            in part(out.source, 2))


def test_two_sweeps_get_two_textures():
    """Several swept paths get distinct textures."""
    out = build(expression="u_k", sweep=["v_n", "v_uv"])
    assert sorted(out.swept.values()) == ["_sdbg_tex0", "_sdbg_tex1"]
    assert set(out.swept) == {"v_n", "v_uv"}


def test_outputs_become_plain_globals_params_keep_modes():
    """The user's `out` global loses its qualifier; the runtime's outputs are the only ones; `inout` params stay."""
    out = build(expression="u_k")
    user = part(out.source, 0)
    assert re.search(r"^\s*vec4 fragColor;$", user, re.M)
    assert "void shade(inout vec3 c, float s)" in user
    outputs = re.findall(r"\bout\s+\w+\s+(\w+)\s*;", out.source)
    assert outputs and all(name.startswith("_sdbg_") for name in outputs)


def test_swept_uniform_renamed_with_copy():
    """A swept uniform is renamed, a plain copy keeps the user's name and is set from it first."""
    out = build(expression="u_k", sweep=["u_k"])
    assert out.renamed == {"u_k": "_sdbg_u_u_k"}
    assert out.swept == {"u_k": "_sdbg_tex0"}
    assert "uniform float _sdbg_u_u_k; float u_k;" in part(out.source, 0)
    wrapper = part(out.source, 2)
    copy = wrapper.index("u_k = _sdbg_u_u_k;")
    assert copy < wrapper.index("u_k = float(texelFetch(_sdbg_tex0")


def test_swept_struct_field_path():
    """Sweeping `u_lights[1].color` renames the array, copies it whole, then overwrites the field."""
    out = build(expression="u_k", sweep=["u_lights[1].color"])
    assert out.renamed == {"u_lights": "_sdbg_u_u_lights"}
    assert out.swept == {"u_lights[1].color": "_sdbg_tex0"}
    wrapper = part(out.source, 2)
    copy = wrapper.index("u_lights = _sdbg_u_u_lights;")
    field = wrapper.index("u_lights[1].color = vec3(texelFetch(_sdbg_tex0, SDBG_PIXEL, 0).xyz);")
    assert copy < field
    assert "u_light =" not in wrapper            # the other Light uniform is untouched
    assert out.held.keys() == {"v_n", "v_id", "v_uv", "v_mask"}


def test_sweep_unknown_path_is_unknown_variable():
    """Sweeping a name that is no input or uniform says so, with close matches."""
    with pytest.raises(UnknownVariable) as e:
        build(expression="u_k", sweep=["v_nn"])
    assert "v_n" in e.value.matches


def test_sweep_matrix_is_refused():
    """Only scalars and vectors can vary per pixel."""
    with pytest.raises(BadValue, match="u_m"):
        build(expression="u_k", sweep=["u_m"])


# -- capture sites --------------------------------------------------------------------------

def user_text(out):
    return part(out.source, 0)


def test_capture_after_statement_in_a_block():
    """A line probe on a plain statement captures right after it, on the same line."""
    src_line = line_of(SRC, "vec3 c = u_lights[1].color;")
    out = build(expression="c", line=src_line)
    assert out.plan.sites[0].kind == "after"
    assert line_map(out.source)[(0, src_line)].strip() == "vec3 c = u_lights[1].color; " + cap("c")


def test_capture_wraps_a_lone_if_body():
    """A lone if-body gets braces so the capture stays inside the branch."""
    n = line_of(SRC, "if (y > 1.0) y = 2.0;")
    out = build(expression="y", line=n)
    # the if statement itself is the outermost statement on the line: captured after it
    assert line_map(out.source)[(0, n)].strip() == "if (y > 1.0) y = 2.0; " + cap("y")
    out = build(expression="y", function="main")
    assert line_map(out.source)[(0, n)].strip() == "if (y > 1.0) { y = 2.0; " + cap("y") + " }"


def test_capture_before_return_on_the_probed_line():
    """On a `return` line the capture runs just before it (nothing runs after a return)."""
    n = line_of(SRC, "return a * 2.0;")
    out = build(expression="a", line=n)
    assert out.plan.sites[0].kind == "before"
    assert "before" in out.plan.when
    assert line_map(out.source)[(0, n)].strip() == cap("a") + " return a * 2.0;"


def test_capture_before_a_lone_return_body():
    """A lone `return;` body of an if is wrapped: capture, then return, inside braces."""
    n = line_of(SRC, "        return;")
    out = build(expression="y", line=n)
    assert out.plan.sites[0].kind == "wrap-before"
    assert line_map(out.source)[(0, n)].strip() == "{ " + cap("y") + " return; }"


def test_capture_parameter_at_function_body_start():
    """A parameter never assigned is captured at the start of its function's body."""
    n = line_of(SRC, "void shade(")
    out = build(expression="s", function="shade")
    assert [s.kind for s in out.plan.sites] == ["body"]
    assert line_map(out.source)[(0, n)].strip() == "void shade(inout vec3 c, float s) { " + cap("s")


def test_inout_parameter_captured_on_entry_and_after_writes():
    """An inout parameter: its incoming value at the body start and after each assignment."""
    out = build(expression="c", function="shade")
    assert sorted(s.kind for s in out.plan.sites) == ["after", "body"]
    assert line_map(out.source)[(0, line_of(SRC, "c *= s;"))].strip() == "c *= s; " + cap("c")


def test_uniform_captured_at_entry_after_inputs_are_set():
    """A uniform is captured in the new main, after the held inputs and before the user's main."""
    out = build(expression="u_lights[1].color")
    assert [s.kind for s in out.plan.sites] == ["entry"]
    assert out.plan.declared_type == glsl_type("vec3")
    wrapper = part(out.source, 2)
    at = wrapper.index(cap("u_lights[1].color"))
    assert wrapper.index("v_mask = _sdbg_in_v_mask;") < at < wrapper.index(f"{USER_MAIN}();")
    assert "_sdbg_capture(" not in user_text(out)


def test_global_captured_at_entry_and_after_assignments():
    """A global: on entry, then after each assignment."""
    out = build(expression="g_total")
    assert [s.kind for s in out.plan.sites] == ["entry", "after"]
    assert cap("g_total") in part(out.source, 2)
    assert line_map(out.source)[(0, line_of(SRC, "g_total = y;"))].strip() == "g_total = y; " + cap("g_total")


def test_capture_expression_is_whitespace_normalised():
    """A multi-space expression reaches the capture call in one line."""
    out = build(expression="u_k  *\n 2.0")
    assert cap("u_k * 2.0") in part(out.source, 2)


@pytest.mark.parametrize("expression, chosen", [
    ("y", "for (int i = 0; i < 2; i++) y += float(i);"),   # y outlives the loop: after the loop
    ("i", "y += float(i);"),                                # i does not: the body, each iteration
])
def test_loop_and_body_on_one_line(expression, chosen):
    """When a loop and its body start on one line, the outermost statement where the name is in scope wins."""
    info = parse(SRC)
    n = line_of(SRC, "for (int i = 0;")
    (site,) = plan_capture(info, Probe(expression, line=n)).sites
    assert SRC.encode()[site.start:site.end].decode() == chosen
    assert site.kind == ("after" if expression == "y" else "wrap")


def test_loop_variable_at_a_braced_loop_line():
    """`i` probed on a `for (...) {` line is captured inside the loop, where it is in scope."""
    src = ("#version 330 core\nout vec4 o;\nvoid main() {\n    float y = 0.0;\n"
           "    for (int i = 0; i < 2; i++) {\n        y += float(i);\n    }\n    o = vec4(y);\n}\n")
    info = parse(src)
    (site,) = plan_capture(info, Probe("i", line=5)).sites
    loop = next(s for s in info.statements_on(5) if s.type == "for_statement")
    body = src.encode()[site.start:site.end].decode()
    assert loop.start < site.start and site.end <= loop.end
    assert body.startswith("{") and "y += float(i);" in body


def test_line_probe_of_a_builtin():
    """gl_ names need no declaration at a line."""
    n = line_of(SRC, "shade(c, y);")
    plan = plan_capture(parse(SRC), Probe("gl_FragCoord", line=n))
    assert plan.variable is None and plan.sites[0].line == n


def test_hit_is_kept_in_the_plan():
    """A valid --hit passes through to the plan's probe."""
    assert plan_capture(parse(SRC), Probe("u_k", hit=2)).probe.hit == 2


# -- errors ---------------------------------------------------------------------------------

def test_unknown_variable_offers_close_matches():
    """A misspelt name raises UnknownVariable listing the names it resembles."""
    with pytest.raises(UnknownVariable) as e:
        plan_capture(parse(SRC), Probe("g_totl"))
    assert "g_total" in e.value.matches
    assert "g_total" in str(e.value)


def test_unknown_variable_at_a_line():
    """A name unknown anywhere, probed at a line, is UnknownVariable too."""
    with pytest.raises(UnknownVariable) as e:
        plan_capture(parse(SRC), Probe("nevr", line=line_of(SRC, "shade(c, y);")))
    assert "never" in e.value.matches


def test_not_in_scope_names_the_declaration():
    """A loop variable probed after its loop: NotInScope, saying where it is declared."""
    n = line_of(SRC, "shade(c, y);")
    with pytest.raises(NotInScope) as e:
        plan_capture(parse(SRC), Probe("i", line=line_of(SRC, "if (v_id > 3)")))
    assert f"main() line {line_of(SRC, 'for (int i')}" in str(e.value)
    with pytest.raises(NotInScope, match=r"helper\(\) line"):
        plan_capture(parse(SRC), Probe("a", line=n))


@pytest.mark.parametrize("snippet", ["struct Light {", "void main() {", "float g_total;"])
def test_no_statement_names_nearest_lines(snippet):
    """A line with no statement raises NoStatement, quoting it and naming the nearest statement lines."""
    info = parse(SRC)
    n = line_of(SRC, snippet)
    lines = sorted({s.line for s in info.statements})
    near = sorted(sorted(lines, key=lambda k: abs(k - n))[:2])
    with pytest.raises(NoStatement) as e:
        plan_capture(info, Probe("y", line=n))
    msg = str(e.value)
    assert snippet in msg
    assert all(str(k) in msg for k in near)


def test_no_statement_at_closing_brace_of_main():
    """main's closing `}` holds no statement."""
    last = len(SRC.splitlines())
    with pytest.raises(NoStatement, match=f"line {last}"):
        plan_capture(parse(SRC), Probe("y", line=last))


@pytest.mark.parametrize("expression, message", [
    ("u_light", ["struct Light", "u_light.color", "u_light.k"]),
    ("u_lights[0]", ["struct Light", "u_lights[0].color", "u_lights[0].k"]),
    ("u_lights", ["array of 2", "u_lights[0]", "u_lights[1]"]),
    ("u_w", ["array of 4", "u_w[0]", "u_w[3]"]),
    ("u_lights.color", ["u_lights", "element"]),
    ("u_tex", ["sampler2D", "texture(u_tex"]),
])
def test_not_capturable(expression, message):
    """Structs list their fields, arrays name their elements, samplers suggest a lookup."""
    with pytest.raises(NotCapturable) as e:
        plan_capture(parse(SRC), Probe(expression))
    assert all(part_ in str(e.value) for part_ in message), str(e.value)


def test_unknown_struct_field():
    """A field that the struct lacks is UnknownVariable over its fields."""
    with pytest.raises(UnknownVariable) as e:
        plan_capture(parse(SRC), Probe("u_light.colr"))
    assert e.value.matches == ["color"]


def test_never_assigned_variable():
    """A local never assigned has no site: a usage error that asks for a --line."""
    with pytest.raises(UsageError, match=r"never assigned.*--line"):
        plan_capture(parse(SRC), Probe("never"))


def test_ambiguous_name_across_functions():
    """`a` declared in two helpers needs --function or --line; declared in main too, it is main's by
    default (the plan names the others); --function settles it."""
    src = ("#version 330\nout vec4 o;\nfloat f() { float a = 1.0; return a; }\n"
           "float g() { float a = 2.0; return a; }\n"
           "void main() {\n    float b = f() + g();\n    o = vec4(b);\n}\n")
    with pytest.raises(UsageError, match=r"declared 2 times.*f\(\) line 3.*g\(\) line 4"):
        plan_capture(parse(src), Probe("a"))
    assert plan_capture(parse(src), Probe("a", function="g")).variable.function == "g"
    src = ("#version 330\nout vec4 o;\nfloat f() { float a = 1.0; return a; }\n"
           "void main() {\n    float a = f();\n    o = vec4(a);\n}\n")
    plan = plan_capture(parse(src), Probe("a"))
    assert plan.variable.function == "main" and [s.line for s in plan.sites] == [5]
    assert "also declared in f() line 3 (--function f)" in plan.when
    plan = plan_capture(parse(src), Probe("a", function="main"))
    assert plan.variable.function == "main" and "also declared" not in plan.when
    with pytest.raises(UsageError, match="unknown function for --function 'nosuch'"):
        plan_capture(parse(src), Probe("a", function="nosuch"))


@pytest.mark.parametrize("hit", [0, -1])
def test_hit_below_one(hit):
    """--hit counts from 1."""
    with pytest.raises(BadValue, match="--hit"):
        plan_capture(parse(SRC), Probe("u_k", hit=hit))


def test_expression_over_locals_needs_a_line():
    """An expression using locals has no single place to run without a --line."""
    with pytest.raises(UsageError, match="--line"):
        plan_capture(parse(SRC), Probe("y * 2.0"))


@pytest.mark.parametrize("header", ["#version 120\n", "#version 300 es\n", ""])
def test_glsl_older_than_330_refused(header):
    """instrument needs GLSL 3.30 or later (no #version is 1.10)."""
    src = header + "out vec4 o;\nvoid main() {\n    o = vec4(1.0);\n}\n"
    info = parse(src)
    plan = plan_capture(info, Probe("o"))
    with pytest.raises(UsageError, match="3.30"):
        instrument(info, plan, F32)


def test_parse_gap_far_from_probe_does_not_stop_instrumenting():
    """A misparsed line elsewhere is recorded; the probe still plans and instruments."""
    src = ("#version 330 core\nout vec4 o;\nvoid main() {\n    vec4 pervertexEXT;\n    pervertexEXT = vec4(0.0);\n"
           "    float y = 1.0;\n    o = vec4(y);\n}\n")
    info = parse(src)
    assert info.errors
    out = instrument(info, plan_capture(info, Probe("y", line=6)), F32)
    assert line_map(out.source)[(0, 6)].strip() == "float y = 1.0; " + cap("y")


# -- path_type ------------------------------------------------------------------------------

@pytest.mark.parametrize("name, rest, expected", [
    ("u_k", "", "float"),
    ("v_n", ".xy", "vec2"),
    ("v_n", ".z", "float"),
    ("v_n", ".rgb", "vec3"),
    ("v_n", "[1]", "float"),
    ("v_id", "", "int"),
    ("u_m", "[2]", "vec3"),
    ("u_lights", "[1].color", "vec3"),
    ("u_lights", "[1].color.xz", "vec2"),
    ("u_light", ".k", "float"),
    ("u_w", "[2]", "float"),
])
def test_path_type(name, rest, expected):
    """Fields, elements, matrix columns and swizzles give the declared type of a path."""
    info = parse(SRC)
    (var,) = info.named(name)
    assert path_type(info, var, name, rest) == glsl_type(expected)


@pytest.mark.parametrize("name, rest", [("v_n", ".xq"), ("v_n", ".w"), ("u_k", "[0]"), ("v_n", ".xyzxy")])
def test_path_type_rejects_bad_swizzles(name, rest):
    """Swizzles outside the vector, mixed sets, over 4 letters, or indexing a scalar are refused."""
    info = parse(SRC)
    (var,) = info.named(name)
    with pytest.raises(NotCapturable):
        path_type(info, var, name, rest)
