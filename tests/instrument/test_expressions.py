"""Sub-expressions a trace records as they pass: which are candidates, the GLSL that records them, and on GL
that recording one changes nothing and gives its value."""

from __future__ import annotations

import numpy as np

from shaderdbg.instrument.expressions import subexpressions
from shaderdbg.instrument.trace import instrument_trace
from shaderdbg.pipeline.shader import load
from shaderdbg.syntax.tree import parse

SRC = """\
#version 330 core
struct Light { vec3 color; float k; };
uniform Light u_light;
uniform float u_w[4];
uniform vec3 u_l;
in vec3 v_n;
out vec4 frag;
Light make() { return u_light; }
void main() {
    vec3 n = normalize(v_n);
    vec3 grey = vec3(0.299, 0.587, 0.114);
    float k = make().k + u_w[1];
    vec3 c = u_light.color * max(dot(n, u_l), 0.0);
    float s = length(c) > 0.5 ? pow(dot(n, u_l), 2.0) : 0.0;
    frag = vec4(c.rgb * k + s, 1.0);
}
"""


def test_candidates_are_computed_values_of_basic_types_outermost_first():
    texts = [(e.line, e.text) for e in subexpressions(parse(SRC))]
    assert (10, "normalize(v_n)") in texts
    assert (13, "u_light.color * max(dot(n, u_l), 0.0)") in texts
    assert texts.index((13, "u_light.color * max(dot(n, u_l), 0.0)")) < texts.index((13, "max(dot(n, u_l), 0.0)"))
    assert (15, "c.rgb") in texts and (15, "c.rgb * k + s") in texts
    shown = {t for _, t in texts}
    assert "vec3(0.299, 0.587, 0.114)" not in shown       # a constant: nothing of the student's
    assert not {"make()", "u_light", "u_w[1]", "u_light.color", "make().k"} & shown    # a struct, an element, a field
    # `length(c)` starts where the ?: condition does, inside it: the condition's own record wraps it there
    assert "length(c) > 0.5" in shown and "pow(dot(n, u_l), 2.0)" in shown and "length(c)" not in shown
    assert len(texts) == len(shown)                      # each text once


def test_the_traced_glsl_passes_each_value_through_outermost_first():
    info = parse(SRC)
    e = next(e for e in subexpressions(info) if e.text == "u_light.color * max(dot(n, u_l), 0.0)")
    inner = next(x for x in subexpressions(info) if x.text == "max(dot(n, u_l), 0.0)")
    inst, plan = instrument_trace(info, expressions=(inner.span, e.span))
    outer_id, inner_id = (next(s.id for s in plan.sites if s.kind == "expression" and s.name == t)
                          for t in (e.text, inner.text))
    assert (f"_sdbg_pass({outer_id}u, u_light.color * _sdbg_pass({inner_id}u, max(dot(n, u_l), 0.0)))"
            in inst.source)
    line = next(s.line for s in plan.sites if s.id == outer_id)
    assert line == 13


def test_a_recorded_expression_changes_nothing_and_gives_its_value(gl, shader_file):
    src = """\
#version 330 core
in vec3 v_n;
uniform vec3 u_l;
out vec4 frag;
void main() {
    vec3 n = normalize(v_n);
    frag = vec4(vec3(max(dot(n, u_l), 0.0)), 1.0);
}
"""
    sh = load(shader_file(src), "fragment")
    scene = {"vary": {"v_n": "-1, 0, 1 : 1, 0, 1"}, "set": {"u_l": "0, 0, 1"}, "size": (8, 1)}
    plain = gl.trace(sh, **scene)
    spans = tuple(e.span for e in subexpressions(sh.info))
    traced = gl.trace(sh, **scene, expressions=spans)
    out_plain, _, _ = plain.frame("frag")
    out_traced, _, _ = traced.frame("frag")
    assert np.array_equal(out_plain, out_traced)
    values, assigned, gtype = traced.frame("max(dot(n, u_l), 0.0)")
    assert gtype.name == "float" and assigned.all()
    x = (np.arange(8) + 0.5) / 8 * 2 - 1                 # v_n swept at pixel centres: (x, 0, 1)
    want = np.maximum(1 / np.sqrt(x * x + 1), 0)         # n·(0, 0, 1) with n = normalize(x, 0, 1)
    assert np.allclose(values[0, :, 0], want, atol=1e-6)
