"""A property over generated shaders: assignments inside expressions, ternary arms, comma expressions,
for updates and shadowing blocks, in any order — ``inspect``, the trace's last value and ``vars --at``
equal the shader as written (``tests/oracle.py``), bit for bit.

Every value is a small multiple of ``s = gl_FragCoord.x`` (0.5 at the one pixel): sums and products of
such values are exact in float32, so the driver's two compilations cannot round them apart.
"""

from __future__ import annotations

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from tests.oracle import bits  # noqa: E402

NAMES = ("a", "b", "c")


@st.composite
def values(draw, depth: int = 0):
    """An expression of the variables that may assign one of them on the way."""
    name, other = draw(st.sampled_from(NAMES)), draw(st.sampled_from(NAMES))
    k = draw(st.integers(1, 3))
    leaf = draw(st.sampled_from([f"{other}", f"s * {k}.0", f"({other} + {k}.0)"]))
    if depth >= 2:
        return leaf
    inner = draw(values(depth + 1))
    return draw(st.sampled_from([
        leaf,
        f"({name} = {inner})",
        f"({name} += {k}.0) * 2.0",
        f"{name}++ + {inner}",
        f"(s > 0.25 ? ({name} = {inner}) : ({other} = {k}.0))",
        f"(s > 0.75 ? ({name} = {k}.0) : ({other} -= {inner}))",
        f"({name} = {k}.0, {inner})",
    ]))


@st.composite
def statements(draw):
    name = draw(st.sampled_from(NAMES))
    value = draw(values())
    k = draw(st.integers(1, 3))
    return draw(st.sampled_from([    # a declaration in braces: each run of the strategy may declare it again
        f"{name} = {value};",
        f"{{ float t = {value}; }}",
        f"for (int n = 0; n < {k}; n++, {name} += {value}) {{}}",
        f"{{ float {name} = {value}; {draw(st.sampled_from(NAMES))} += {name}; }}",
        f"if (({name} = {value}) > 100.0) {{ {name} = 0.0; }}",
    ]))


@st.composite
def shaders(draw):
    body = draw(st.lists(statements(), min_size=2, max_size=5))
    lines = ["#version 330 core", "out vec4 frag;", "void main() {", "    float s = gl_FragCoord.x;",
             "    float a = s, b = s * 2.0, c = 1.0;"]
    # the values stay small: nothing overflows, every sum stays exact
    lines += [f"    {stmt}" for stmt in body]
    lines += ["    frag = vec4(a, b, c, 1.0);", "}", ""]
    return "\n".join(lines)


@settings(max_examples=5, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(source=shaders(), name=st.sampled_from(NAMES))
def test_generated_assignments_equal_the_shader_as_written(source, name, tmp_path_factory, shaderdbg_inspector):
    path = tmp_path_factory.mktemp("fuzz", numbered=True) / "gen.frag"
    path.write_text(source)
    traced = shaderdbg_inspector.trace(str(path), at=[(0, 0)], size=(1, 1))
    local = traced.locals(0, 0)
    expect = dict(zip(NAMES, bits(source, [(n, "float") for n in NAMES])))
    for each in NAMES:
        expected = expect[each]
        key = next(k for k in local if k == each or k.startswith(f"{each}@5"))     # main's own, by its line
        assert int(local[key].bits[0]) == expected, (each, "vars --at", source)
        assert int(traced.value(each, 0, 0).bits[0]) == expected, (each, "trace", source)
    inspected = shaderdbg_inspector.inspect(str(path), name, encoding="bits", at=[(0, 0)], size=(1, 1)).at(0, 0)
    assert int(inspected.bits[0]) == expect[name], (name, "inspect", source)
