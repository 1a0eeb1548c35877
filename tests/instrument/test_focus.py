"""What a trace records: a large shader's costliest helpers left out (and said), or what was asked for."""

from __future__ import annotations

import json

import pytest

from shaderdbg.errors import UnknownVariable
from shaderdbg.instrument.focus import FLOOR_WORDS, Focus, copies
from shaderdbg.instrument.trace import instrument_trace
from shaderdbg.syntax import parse
from tests.conftest import run_cli
from tests.oracle import bits

#: `step3` is inlined 36 times (6 calls in `row`, 6 calls of `row`): its records, counted at every copy, are
#: far over the floor; `main`'s own are few
CALLS = 6
HEAVY = """\
#version 330 core
out vec4 frag;
float step3(float x) {
    float a = x * 2.0;
    float b = a + 1.0;
    vec3 v = vec3(a, b, x);
    return v.x + v.y;
}
float row(float x) {
    return step3(x) + step3(x + 1.0) + step3(x + 2.0) + step3(x + 3.0) + step3(x + 4.0) + step3(x + 5.0);
}
void main() {
    float s = gl_FragCoord.x;
    float total = 0.0;
""" + "".join(f"    total += row(s + {i}.0);\n" for i in range(CALLS)) + """\
    frag = vec4(total);
}
"""


def test_copies_count_every_inlined_call():
    counts = copies(parse(HEAVY))
    assert counts == {"main": 1, "row": CALLS, "step3": 6 * CALLS}


def test_a_heavy_helper_is_left_out_and_main_recorded():
    inst, plan = instrument_trace(parse(HEAVY))
    assert plan.choice.left_out == {"step3": 6 * CALLS}
    assert FLOOR_WORDS <= plan.choice.budget and plan.choice.words <= plan.choice.budget
    assert not any(s.function == "step3" for s in plan.sites)
    assert any(s.function == "main" and s.name == "total" for s in plan.sites)
    everything = instrument_trace(parse(HEAVY), focus=Focus(everything=True))[1]
    assert any(s.function == "step3" for s in everything.sites) and everything.choice is None


def test_a_focus_records_what_it_names():
    _, plan = instrument_trace(parse(HEAVY), focus=Focus(functions=frozenset({"step3"})))
    assert {s.function for s in plan.sites if s.function} == {"step3"}
    assert "main" in plan.choice.left_out and "step3" not in plan.choice.left_out
    _, plan = instrument_trace(parse(HEAVY), focus=Focus(lines=(13, 14)))
    assert {s.line for s in plan.sites if s.function} <= {13, 14}
    with pytest.raises(UnknownVariable, match="steps"):
        instrument_trace(parse(HEAVY), focus=Focus(functions=frozenset({"steps"})))


def test_the_trace_says_what_it_left_out_and_records_it_on_demand(gl, tmp_path):
    """main's values stay right without the helper's records; `--function row` records just that one (not
    step3: its 36 copies' records are what would make the compile slow)."""
    path = tmp_path / "heavy.frag"
    path.write_text(HEAVY)
    result = run_cli("trace", "--shader", str(path), "--at", "0,0", "--size", "1x1", "--json")
    doc = json.loads(result.stdout)
    assert doc["not_recorded"] == ["step3"] and "step3() (36 copies)" in result.stderr
    trace = gl.trace(str(path), at=[(0, 0)], size=(1, 1))
    assert int(trace.value("total", 0, 0).bits[0]) == bits(HEAVY, [("total", "float")])[0]
    asked = json.loads(run_cli("trace", "--shader", str(path), "--at", "0,0", "--size", "1x1", "--json",
                               "--function", "row").stdout)
    assert asked["not_recorded"] == ["main", "step3"]
    assert {s["function"] for s in asked["steps"] if s["kind"] != "input"} == {"row"}
    assert len([s for s in asked["steps"] if s["kind"] == "return"]) == CALLS
