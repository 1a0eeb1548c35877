"""The preprocessor before the parse: what is inspected is what the driver compiles, at the user's lines.

Each value is checked against tests/oracle.py: plain moderngl compiling the shader as written (the
driver's own preprocessor) with the variable written to the output. The values are small integers
in float32, exact whatever the rounding.
"""

from __future__ import annotations

import json

import pytest

from shaderdbg.errors import CompileError, Unsupported
from shaderdbg.preprocess import preprocess
from tests.conftest import run_cli
from tests.oracle import value

OBJECT_MACRO = """#version 330 core
#define v w
out vec4 frag;
void main() {
    float w = 2.0;
    v = v + 10.0;
    frag = vec4(w);
}
"""

FUNCTION_MACRO = """#version 330 core
#define INC(a) a += 1.0
out vec4 frag;
void main() {
    float q = 9.0;
    INC(q);
    frag = vec4(q);
}
"""

MAIN_MACRO = """#version 330 core
#define MAIN main
out vec4 frag;
void MAIN() {
    float x = 7.0;
    frag = vec4(x);
}
"""

MAIN_UNDER_IF = """#version 330 core
out vec4 frag;
#if 0
void main() { float x = 1.0; frag = vec4(x); }
#elif defined(NOT_DEFINED)
void main() { float x = 2.0; frag = vec4(x); }
#else
void main() {
    float x = 3.0;
    frag = vec4(x);
}
#endif
"""

PREDEFINED = """#version 300 es
precision highp float;
out highp vec4 frag;
void main() {
#ifdef GL_ES
    float es = 1.0;
#else
    float es = 2.0;
#endif
    float version = float(__VERSION__);
#line 100
    float line = float(__LINE__);
    frag = vec4(es, version, line, 1.0);
}
"""

#: a comment after a replacement is no part of it: expanded, it would comment out the rest of the line
COMMENTED_MACRO = """#version 330 core
#define SCALE 2.0 // kilometres
#define FAR (1.5 * SCALE) /* and a block comment */
out vec4 frag;
void main() {
    float d = FAR + 1.0; frag = vec4(d);
}
"""

#: (shader, variable, the line its last assignment is on)
CASES = {
    "a macro with a comment after it": (COMMENTED_MACRO, "d", 6),
    "object-like macro": (OBJECT_MACRO, "w", 6),
    "function-like macro": (FUNCTION_MACRO, "q", 6),
    "main through a macro": (MAIN_MACRO, "x", 5),
    "main under #if/#elif/#else": (MAIN_UNDER_IF, "x", 9),
    "GL_ES": (PREDEFINED, "es", 6),
    "__VERSION__": (PREDEFINED, "version", 10),
    "#line and __LINE__": (PREDEFINED, "line", 12),
}


def _json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


@pytest.mark.parametrize("case", list(CASES))
def test_inspect_trace_and_vars_give_the_driver_s_value(gl, shader_file, case):
    source, name, line = CASES[case]
    expected = value(source, name)[0]
    path = shader_file(source)
    inspected = _json("inspect", name, "--shader", path, "--at", "0,0")["pixels"][0]["value"][0]
    steps = _json("trace", "--shader", path, "--at", "0,0")["steps"]
    last = [s for s in steps if s["variable"] == name][-1]
    listed = {v["name"]: v for v in _json("vars", "--shader", path, "--at", "0,0")["variables"]}[name]
    assert (inspected, last["value"][0], listed["value"][0]) == (expected,) * 3
    assert (last["line"], listed["line"]) == (line, line)       # the user's line, not the expansion's
    assert last["text"] == source.splitlines()[line - 1].strip()    # shown as the user wrote it


def test_coverage_rows_are_the_compiled_branch_s_user_lines(gl, shader_file):
    rows = _json("coverage", "--shader", shader_file(MAIN_UNDER_IF), "--size", "2x2")["lines"]
    assert [(r["line"], r["text"], r["runs"]) for r in rows] == [(9, "float x = 3.0;", 4), (10, "frag = vec4(x);", 4)]


def test_line_option_names_the_user_s_line_of_a_macro(gl, shader_file):
    source = OBJECT_MACRO.replace("    frag = vec4(w);", "    w = w * 2.0;\n    frag = vec4(w);")
    after = _json("inspect", "w", "--shader", shader_file(source), "--at", "0,0", "--line", "6")
    assert after["pixels"][0]["value"][0] == value(OBJECT_MACRO, "w")[0] == 12.0


def test_a_byte_order_mark_is_not_the_shader_s(gl, shader_file):
    source = "#version 330 core\nin vec2 uv;\nout vec4 frag;\nvoid main() {\n    float x = 5.0;\n    frag = vec4(x);\n}\n"
    got = _json("inspect", "x", "--shader", shader_file("\ufeff" + source), "--at", "0,0")
    # the driver refuses the mark itself (it hides #version): the truth is the shader without it
    assert got["pixels"][0]["value"][0] == value(source, "x")[0] == 5.0


def test_version_460_runs_as_450_and_says_so_once(gl, shader_file):
    source = "#version 460\nout vec4 frag;\nvoid main() {\n    float x = 4.0;\n    frag = vec4(x);\n}\n"
    result = run_cli("inspect", "x", "--shader", shader_file(source), "--at", "0,0", "--json")
    assert json.loads(result.stdout)["pixels"][0]["value"][0] == value(source, "x", version="450")[0]
    assert result.stderr.count("#version 460 compiled as #version 450") == 1


def test_version_460_that_uses_460_is_refused_at_its_line(shader_file):
    source = "#version 460\nout vec4 frag;\nvoid main() {\n    bool all = allInvocations(true);\n    frag = vec4(1.0);\n}\n"
    result = run_cli("inspect", "all", "--shader", shader_file(source), code=2)
    assert "s.frag:4: 'allInvocations' is GLSL 4.60" in result.stderr


def test_a_compile_error_through_a_macro_is_at_the_user_s_line(gl, shader_file):
    source = FUNCTION_MACRO.replace("#define INC(a) a += 1.0", "#define INC(a) a += missing")
    result = run_cli("inspect", "q", "--shader", shader_file(source), "--at", "0,0", code=4)
    assert "s.frag:6: fragment shader does not compile: `missing' undeclared" in result.stderr
    assert "INC(q);" in result.stderr       # the line as the user wrote it


def test_the_compiled_text_keeps_the_user_s_lines_and_columns():
    source = "#version 330 core\n#define SCALE(x) ((x) * 2.0)\nfloat f(float a) {\n  return SCALE(\n    a);\n}\n"
    pre = preprocess(source)
    assert pre.text.splitlines() == ["#version 330 core", "", "float f(float a) {", "  return ((a) * 2.0)",
                                     ";", "}"]
    line = pre.text.splitlines()[3]
    # the replacement stands at the macro's name; the argument at its own text, a line below
    assert pre.map.position(4, line.index("*") + 1) == (4, 10)
    assert pre.map.position(4, line.index("a") + 1) == (5, 5)
    assert pre.map.position(3, 7) == (3, 7)          # an untouched line is the user's, column for column


def test_a_shader_without_directives_is_compiled_as_written():
    source = "#version 330 core\n#extension GL_ARB_separate_shader_objects : enable\nout vec4 o;  \r\nvoid main() { o = vec4(1); }\n"
    assert preprocess(source).text == source


@pytest.mark.parametrize("extension", ["GL_ARB_gpu_shader5", "GL_ARB_no_such_extension"])
def test_an_extension_s_macro_is_the_driver_s(gl, shader_file, extension):
    source = (f"#version 330 core\nout vec4 frag;\n#ifdef {extension}\nvoid main() {{ float x = 5.0; frag = vec4(x); }}\n"
              "#else\nvoid main() { float x = 6.0; frag = vec4(x); }\n#endif\n")
    got = _json("inspect", "x", "--shader", shader_file(source), "--at", "0,0")["pixels"][0]
    # x where the main the driver compiled writes it (the last `}` may be the main left out)
    assert got["value"][0] == value(source, "x", before="frag = vec4(x);")[0]


def test_an_extension_s_macro_is_left_to_the_driver():
    source = "#version 330 core\n#ifdef GL_ARB_gpu_shader5\nint a;\n#else\nint b;\n#endif\n"
    pre = preprocess(source)
    assert pre.text == source and pre.undecided == ["GL_ARB_gpu_shader5"]


def test_a_malformed_directive_is_a_compile_error_at_its_line():
    with pytest.raises(CompileError) as e:
        preprocess("#version 330 core\nout vec4 o;\n#if 1\nvoid main() {}\n", "s.frag")
    assert e.value.line == 3 and "Unterminated" in e.value.message


def test_version_460_refusal_names_the_feature():
    with pytest.raises(Unsupported, match="gl_DrawID"):
        preprocess("#version 460\nflat out int d;\nvoid main() { d = gl_DrawID; }\n", "s.vert", "vertex")


def test_undef_ifndef_defined_and_line_as_glsl_counts_them():
    source = ("#version 330 core\n#define A 1\n#undef A\n#ifndef A\nint notA;\n#endif\n"
              "#if defined A || !defined B\nint x;\n#endif\n#line 10 3\nint f = __FILE__; int l = __LINE__;\n")
    assert preprocess(source).text.splitlines() == ["#version 330 core", "", "", "", "int notA;", "", "",
                                                    "int x;", "", "", "int f = 3; int l = 10;"]


def test_an_error_directive_compiled_is_its_line_s_compile_error():
    source = "#version 330 core\n#ifndef FAST\n#error define FAST first\n#endif\n#if 0\n#error never\n#endif\n"
    with pytest.raises(CompileError) as e:
        preprocess(source, "s.frag")
    assert (e.value.line, e.value.message) == (3, "s.frag:3: fragment shader does not compile: #error define FAST first")


def test_an_include_is_handed_on_unread_and_one_left_out_is_gone(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "common.glsl").write_text("float leaked;\n")
    source = "#version 330 core\n#include \"common.glsl\"\n#ifdef GRIMOIRE\n#include <common.glsl>\n#endif\n"
    assert preprocess(source).text.splitlines() == ["#version 330 core", "#include \"common.glsl\"", "", "", ""]


@pytest.mark.parametrize("defines, line", [("#define A 1\n#define A 2\n", 3), ("#define GL_MINE 1\n", 2)])
def test_a_define_the_driver_refuses_is_refused_at_its_line(gl, defines, line):
    from shaderdbg import rawgl
    source = "#version 330 core\n" + defines + "out vec4 o;\nvoid main() { o = vec4(1.0); }\n"
    assert not rawgl.compile_alone("fragment", source)[0]       # the driver, on the shader as written
    with pytest.raises(CompileError) as e:
        preprocess(source, "s.frag")
    assert e.value.line == line


def test_a_macro_defined_twice_alike_is_no_error():
    assert preprocess("#version 330 core\n#define A 1\n#define A  1\nint x = A;\n").text.endswith("int x = 1;\n")


def test_a_version_after_a_directive_is_refused_as_the_driver_refuses_it(gl):
    from shaderdbg import rawgl
    source = "#define X 1\n#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n"
    assert not rawgl.compile_alone("fragment", source)[0]
    with pytest.raises(CompileError) as e:
        preprocess(source, "s.frag")
    assert e.value.line == 2 and "#version must come first" in e.value.message
    assert preprocess("// a comment\r\n/* and a block */\n" + source.split("\n", 1)[1]).text.count("#version") == 1


_TAIL = "out highp vec4 o;\nvoid main() { o = vec4(1.0); }\n"
_ES = "#version 300 es\nprecision highp float;\n"
#: directives, well and badly used: each is accepted exactly where the driver accepts it
DIRECTIVES = [
    _ES + "#if FOO\n#endif\n", _ES + "#if defined(FOO)\n#endif\n", "#version 330 core\n#if FOO\n#endif\n",
    "#version 330 core\n#undef GL_core_profile\n", "#version 330 core\n#define __VERSION__ 1\n",
    "#version 330 core\n#define U 1\n#undef U\n#undef NEVER\n", "#version 330 core\n#define A__B 1\n",
    "#version 330 core\n#ifndef GL_core_profile\n#error x\n#endif\n",
    _ES + "#ifndef GL_FRAGMENT_PRECISION_HIGH\n#error x\n#endif\n", _ES + "#if __VERSION__ != 300\n#error x\n#endif\n",
    _ES + "#ifndef GL_ES\n#error x\n#endif\n", "#version 330 core\n#ifdef GL_ES\n#error x\n#endif\n",
    "#version 140\n#ifdef GL_core_profile\n#error x\n#endif\n", "#version 150\n#ifndef GL_core_profile\n#error x\n#endif\n",
    "#version 330 core\n#define CAT(a,b) a##b\nfloat CAT(x,y) = 1.0;\n", "#version 330 core\n#define S(a) #a\n",
    "#version 330 core\n#\n", "#version 330 core\n#foo bar\n", "#version 330 core\n#define F(a, b) a\nfloat x = F(1.0);\n",
    "#version 330 core\n#ifdef X\n", "#version 330 core\n#else\n", "#version 330 core\n#if 1\n#else\n#elif 1\n#endif\n",
    "#version 330 core\n#line x\n", "#version 330 core\n#ifdef GL_ARB_nonexistent\n#error x\n#endif\n",
    "#version 330 core\n#if 1/0\n#endif\n", "#version 330 core\n#define x x\nfloat x = 1.0;\n",
    "#version 330 core\n#define a b\n#define b a\nfloat a = 1.0;\n",
]


def test_directives_are_accepted_where_the_driver_accepts_them(gl):
    from shaderdbg import rawgl
    from shaderdbg.errors import ShaderDbgError
    wrong = []
    for head in DIRECTIVES:
        source = head + _TAIL
        try:
            ours = rawgl.compile_alone("fragment", preprocess(source).text)[0]
        except ShaderDbgError:
            ours = False
        if ours != rawgl.compile_alone("fragment", source)[0]:
            wrong.append(head)
    assert wrong == []


def test_a_shadertoy_shader_has_shadertoy_s_macros():
    source = ("void mainImage(out vec4 c, in vec2 p) {\n#if defined(GL_ES) && HW_PERFORMANCE == 1 && __VERSION__ == 300\n"
              "    c = vec4(1.0);\n#else\n    c = vec4(0.0);\n#endif\n}\n")
    assert preprocess(source).text.splitlines()[2] == "    c = vec4(1.0);"
