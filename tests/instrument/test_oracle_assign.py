"""Assignments wherever they stand, and block scopes, against the truth from plain moderngl.

Each variable's value — ``inspect`` (its last assignment), ``vars --at`` (the trace's locals) and the
trace's last value — must equal, bit for bit, the shader as written with the variable written to its
output (``tests/oracle.py``). Values come from ``gl_FragCoord.x`` (0.5 at the one pixel (0, 0) of a
1×1 frame) so the compiler cannot fold them away; each is exact in float32.
"""

from __future__ import annotations

import json

import pytest

from tests.conftest import run_cli
from tests.oracle import bits

CONSTRUCTS = """\
#version 330 core
out vec4 frag;
struct S { float v; };
float twice(float a) { return a * 2.0; }
void main() {
    float s = gl_FragCoord.x;
    float y = 0.0;
    float w = (y = s * 10.0) + 1.0;
    int i = int(s * 4.0);
    int j = i++;
    float a = 0.0;
    float r = twice(a = s + 1.5);
    float c = s;
    float t = c > 0.25 ? (c = 3.0) : (c = 4.0);
    float d = s;
    float u = d > 0.75 ? (d = 3.0) : (d = 4.0);
    float e = 0.0;
    for (int n = 0; n < 3; n++, e += s * 4.0) {}
    float k = 0.0, m = 0.0;
    k = (m = s * 14.0, m + 1.0);
    float x = s * 6.0;
    {
        float x = 100.0 * s;
        w += x;
    }
    float q = 1.0;
    while ((q *= 2.0) < 20.0 * s) {}
    vec3 v = vec3(0.0);
    float h = (v.y = s * 3.0) + 1.0;
    float arr[3] = float[3](0.0, 0.0, 0.0);
    float g = (arr[1] = s * 5.0) - 1.0;
    S st = S(0.0);
    float f = (st = S(s * 9.0)).v;
    int z = 10;
    z -= (i--) + (j += 2);
    int b = int(s * 2.0);
    int l = b++;
    float p = 0.0;
    frag = vec4(y + w + float(i + j + z + b + l) + a + r + c + t + d + u + e + k + m + x + q + h + g + f + v.y + arr[1]);
    if ((p = s * 8.0) > 1.0) { return; }
    frag = vec4(0.0);
}
"""

#: (name as reported, how the oracle reads it, its kind, where the oracle writes it)
CASES = [
    ("y", "y", "float", {}),                      # inside an initializer: (y = 5.0) + 1.0
    ("i", "i", "int", {}),                        # i++ in an initializer, then i-- in an expression
    ("j", "j", "int", {}),                        # j += 2 inside an expression
    ("b", "b", "int", {}),                        # b++ in an initializer, its last assignment
    ("z", "z", "int", {}),
    ("a@11", "a", "float", {}),                   # an argument: twice(a = 2.0); f's `a` is another
    ("c", "c", "float", {}),                      # a ternary's first arm
    ("d", "d", "float", {}),                      # its other arm
    ("e", "e", "float", {}),                      # a for update, on its last run too
    ("m", "m", "float", {}),                      # the left of a comma expression
    ("x@21", "x", "float", {}),                   # main's outer x, as main returns
    ("x@23", "x", "float", {"after_line": 24}),   # the block's own x
    ("w", "w", "float", {}),
    ("q", "q", "float", {}),                      # a loop condition
    ("v.y", "v.y", "float", {}),                  # a swizzle assigned inside an expression
    ("arr[1]", "arr[1]", "float", {}),            # an element assigned inside an expression
    ("st.v", "st.v", "float", {}),                # a struct assigned inside an expression
    ("p", "p", "float", {"before": "return;"}),   # an if condition, before a return
]


@pytest.fixture(scope="module")
def constructs(tmp_path_factory):
    path = tmp_path_factory.mktemp("oracle") / "constructs.frag"
    path.write_text(CONSTRUCTS)
    return str(path)


@pytest.fixture(scope="module")
def expected(shaderdbg_context):
    """Each case's truth, the cases written at one place drawn together."""
    out = {}
    for where in ({}, {"after_line": 24}, {"before": "return;"}):
        chosen = [c for c in CASES if c[3] == where]
        found = bits(CONSTRUCTS, [(c[1], c[2]) for c in chosen], **where)
        out.update({c[0]: b for c, b in zip(chosen, found)})
    return out


@pytest.fixture(scope="module")
def traced(constructs, shaderdbg_inspector):
    return shaderdbg_inspector.trace(constructs, at=[(0, 0)], size=(1, 1))


@pytest.mark.parametrize("name, expression, kind, where", CASES, ids=[c[0] for c in CASES])
def test_inspect_vars_and_trace_equal_the_shader_as_written(gl, expected, constructs, traced,
                                                            name, expression, kind, where):
    expected = expected[name]
    inspected = gl.inspect(constructs, name, encoding="bits", at=[(0, 0)], size=(1, 1)).at(0, 0)
    assert inspected.bits is not None, (name, inspected.state)
    assert int(inspected.bits[0]) == expected, (name, "inspect", hex(int(inspected.bits[0])), hex(expected))
    root, _, component = name.partition(".")
    index = "xyz".index(component) if component in ("x", "y", "z") else 0
    key = root if index else name
    last = traced.value(key, 0, 0)
    assert last is not None and int(last.bits[index]) == expected, (name, "trace", last)
    local = traced.locals(0, 0)[key]
    assert int(local.bits[index]) == expected, (name, "vars --at", local)


def test_the_for_update_is_seen_on_every_run(traced):
    """e's history: once before the loop, then each of the update's 3 runs (the last ends the loop)."""
    history = traced.history("e", 0, 0)
    assert [s.value[0] for s in history] == [0.0, 2.0, 4.0, 6.0]


def test_a_shadowing_declaration_is_its_own_variable(constructs, expected):
    """vars --at lists both x's, each by its line; a plain `x` means main's outer one; inside the block,
    `--line` resolves it to the block's own."""
    out = json.loads(run_cli("vars", "--shader", constructs, "--at", "0,0", "--size", "1x1", "--json").stdout)
    shown = {v["name"]: v for v in out["variables"]}
    outer, inner = expected["x@21"], expected["x@23"]
    assert {"x@21", "x@23"} <= set(shown) and "x" not in shown
    assert shown["x@21"]["bits"] == [f"0x{outer:08x}"] and shown["x@23"]["bits"] == [f"0x{inner:08x}"]
    plain = json.loads(run_cli("inspect", "x", "--shader", constructs, "--size", "1x1", "--json",
                               "--encoding", "bits").stdout)
    assert plain["pixels"][0]["bits"] == [f"0x{outer:08x}"]
    assert "declared at line 21" in plain["when"] and "x@23" in plain["when"]
    at_line = json.loads(run_cli("inspect", "x", "--line", "24", "--shader", constructs, "--size", "1x1",
                                 "--json", "--encoding", "bits").stdout)
    assert at_line["pixels"][0]["bits"] == [f"0x{inner:08x}"] and "declared at line 23" in at_line["when"]


def test_a_declaration_named_by_a_line_that_declares_none_is_one_error_line(constructs):
    result = run_cli("inspect", "x@22", "--shader", constructs, "--size", "1x1", code=2)
    assert "no 'x' is declared at line 22" in result.stderr and "x@21, x@23" in result.stderr


NESTED = """\
#version 330 core
out vec4 frag;
float half_of(inout float y, float x) { return y = x / 2.0; }
void main() {
    float s = gl_FragCoord.x;
    float y = 0.0;
    float w = (y = s / 4.0) + 1.0;
    bool b = false;
    if (b = s > 0.25) { w += half_of(y, s); }
    float z = 0.0;
    float u = (z = sqrt(s)) * 2.0;
    frag = vec4(y, w, z, u);
}
"""


def test_captures_nest_with_the_hazard_map_and_the_recorded_subexpressions(gl, tmp_path):
    """An assignment's capture inside a division's or a condition's own wrapping (the hazard map's
    `_sdbg_hz_den`, the trace's `_sdbg_pass`) still compiles and sees the value; in the trace, `b` is
    recorded before the branch its assignment decides."""
    from shaderdbg.instrument.expressions import subexpressions
    from shaderdbg.pipeline.shader import load
    path = tmp_path / "nested.frag"
    path.write_text(NESTED)
    expected = dict(zip("yzb", bits(NESTED, [("y", "float"), ("z", "float"), ("b", "bool")])))
    watched = gl.inspect(str(path), "y", encoding="bits", at=[(0, 0)], size=(1, 1), hazards=True).at(0, 0)
    assert int(watched.bits[0]) == expected["y"]
    spans = tuple(e.span for e in subexpressions(load(str(path)).info))
    trace = gl.trace(str(path), at=[(0, 0)], size=(1, 1), expressions=spans)
    for name in "yzb":
        assert int(trace.value(name, 0, 0).bits[0]) == expected[name], name
    order = [s.name for s in trace.steps(0, 0) if s.line == 9][:2]
    assert order == ["b", "if"]
