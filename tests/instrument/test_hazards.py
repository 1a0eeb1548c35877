"""Tests for the hazard map: the sites found in the parse, the instrumented source, and where each fires on GL.

Pixel convention: (H, W) masks, row 0 the bottom row (GL window coordinates). In
hazard_map.frag t is swept across x and s across y over 8×8 pixel centres (±1/8,
±3/8, …: never exactly 0), so each call's hazardous part of the frame is a known
half-plane or quadrant, worked out here from the swept values.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from shaderdbg import resources
from shaderdbg.decode.encodings import ENCODINGS
from shaderdbg.errors import UsageError
from shaderdbg.instrument import hazards
from shaderdbg.instrument.plan import Probe, plan_capture
from shaderdbg.instrument.rewrite import instrument
from shaderdbg.syntax.tree import parse
from tests.conftest import SHADERS
from tests.conftest import run_cli as run
from tests.instrument.test_instrument import line_map
from tests.pipeline.test_capture import line_of

MAP = "hazard_map.frag"
MAP_PATH = str(SHADERS / MAP)
SWEEPS = {"vary": {"t": ("-1", "1")}, "vary_y": {"s": ("-1", "1")}, "size": (8, 8)}


def sites_at(plan_or_map, line: int, call: str) -> list:
    return [s for s in plan_or_map.sites if s.line == line and s.call == call]


# -- finding the sites (no GL) --------------------------------------------------------

def test_every_hazardous_call_is_found_where_it_is():
    """Each marked call is a site on its own line and column, with its conditions in order."""
    source = (SHADERS / MAP).read_text()
    found = hazards.plan(parse(source))
    lines = source.splitlines()
    for marker, call in [("pow-negative", "pow"), ("sqrt", "sqrt"), ("log2", "log2"), ("normalize", "normalize"),
                         ("smoothstep", "smoothstep"), ("mod", "mod"), ("atan", "atan")]:
        line = line_of(MAP, marker)
        sites = sites_at(found, line, call)
        assert [s.kind for s in sites] == list(hazards.CALLS[call]), marker
        assert sites[0].column == lines[line - 1].index(call + "(") + 1
    assert [s.kind for s in sites_at(found, line_of(MAP, "division"), "/")] == [hazards.DIVISION]


def test_constant_expressions_and_one_argument_atan_are_left_alone():
    """A const initializer, an array size and atan(y_over_x) get no wrapper (they would not compile or cannot fail)."""
    source = ("#version 330 core\nconst float K = 1.0 / 3.0;\nuniform float u;\nout vec4 c;\n"
              "void main() {\n    const float q = sqrt(2.0) / 2.0;\n    float w[4 / 2];\n"
              "    w[0] = atan(u);\n    w[1] = atan(u, q);\n    c = vec4(w[0], w[1], K, q);\n}\n")
    found = hazards.plan(parse(source))
    calls = [(s.line, s.call) for s in found.sites if s.call != "="]
    assert calls == [(9, "atan")]


def test_instrumented_lines_stay_put():
    """With the hazard map on, string 0 line N is still the user's line N: lines without a site are
    untouched, and each site's line carries its wrapper with its number."""
    source = (SHADERS / MAP).read_text()
    info = parse(source)
    watch = hazards.plan(info)
    out = instrument(info, plan_capture(info, Probe(hazards.PROBE)), ENCODINGS["bits"], ["t", "s"],
                     extension=watch.extension)
    user = {line: text for (string, line), text in line_map(out.source).items() if string == 0}
    lines = source.split("\n")
    assert sorted(user) == list(range(1, len(lines) + 1))
    site_lines = {s.line for s in watch.sites}
    for number, text in enumerate(lines, 1):
        if number not in site_lines and "main()" not in text and not text.startswith(("in ", "out ")):
            assert user[number] == text, number
    for s in watch.sites:
        wrapper = "_sdbg_hz_check" if s.call == "=" else "_sdbg_hz_den" if s.call in ("/", "/=") else \
            f"_sdbg_hz_{s.call}"
        # a wrapper with two conditions (pow, a variable's NaN and Inf) carries the first one's number
        first = min(o.index for o in watch.sites if (o.line, o.column, o.call) == (s.line, s.column, s.call))
        assert f"{wrapper}({first}u, " in user[s.line], (s.line, s.call)


def test_too_many_sites_is_a_usage_error():
    """More conditions than the two hazard targets hold: a UsageError that says how many."""
    body = "\n".join(f"    x += pow(x, {i}.0);" for i in range(hazards.MAX_SITES // 2 + 1))
    source = f"#version 330 core\nin float t;\nout vec4 c;\nvoid main() {{\n    float x = t;\n{body}\n    c = vec4(x);\n}}\n"
    with pytest.raises(UsageError, match=f"holds {hazards.MAX_SITES}"):
        hazards.plan(parse(source))


# -- where they fire (GL) -------------------------------------------------------------

@pytest.fixture(scope="module")
def frame(shaderdbg_inspector):
    return shaderdbg_inspector.hazard_map(MAP_PATH, **SWEEPS)


def expected_masks(frame) -> dict[tuple[str, str, str], np.ndarray]:
    """(marker, call, condition) -> where it must fire, from the swept t (across x) and s (across y)."""
    t, s = frame.input("t")[..., 0].astype(np.float64), frame.input("s")[..., 0].astype(np.float64)
    i = np.floor(t * 2.0)
    return {
        ("pow-negative", "pow", "x < 0"): s < 0,
        ("pow-zero", "pow", "x = 0 and y <= 0"): (t <= 0) & (s <= 0),
        ("sqrt", "sqrt", "x < 0"): t - 0.5 < 0,
        ("inversesqrt-log", "inversesqrt", "x <= 0"): t <= 0,
        ("inversesqrt-log", "log", "x <= 0"): t + 0.5 <= 0,
        ("log2", "log2", "x <= 0"): s + 0.5 <= 0,
        ("normalize", "normalize", "zero length"): t <= 0,
        ("division", "/", "division by zero"): s <= 0,
        ("asin-acos", "asin", "|x| > 1"): np.abs(2 * t) > 1,
        ("asin-acos", "acos", "|x| > 1"): np.abs(2 * s) > 1,
        ("atan", "atan", "x = 0 and y = 0"): (t <= 0) & (s <= 0),
        ("smoothstep", "smoothstep", "edge0 >= edge1"): s >= 0,
        ("mod", "mod", "y = 0"): s <= 0,
        ("int-division", "/", "division by zero"): i == 0,
    }


def test_each_hazard_fires_on_its_part_of_the_frame_only(frame):
    """Every call's condition fires exactly where numpy says it holds, and nowhere else."""
    for (marker, call, kind), want in expected_masks(frame).items():
        assert want.any() and not want.all(), (marker, call)     # the scene splits the frame
        site = next(s for s in sites_at(frame.hazards, line_of(MAP, marker), call) if s.kind == kind)
        got = frame.hazards.fired[..., site.index]
        np.testing.assert_array_equal(got, want, err_msg=f"{marker}: {call} {kind}")
        assert frame.hazards.count(site) == int(want.sum())
        assert sorted(map(tuple, frame.hazards.pixels(site))) == sorted((int(x), int(y)) for y, x in np.argwhere(want))


def test_a_constant_expression_in_main_has_no_site(frame):
    """`const float third = 1.0 / 3.0;` in main is a constant expression: no site; every site is on a user line."""
    lines = (SHADERS / MAP).read_text().splitlines()
    assert all(1 <= s.line <= len(lines) for s in frame.hazards.sites)
    third = next(i for i, text in enumerate(lines, 1) if "const float third" in text)
    assert not [s for s in frame.hazards.sites if s.line == third]


def test_nan_checks_fire_where_the_variable_is_nan(shaderdbg_inspector, frame):
    """A variable's NaN check fires exactly where its captured value is NaN (the capture, not a guess)."""
    for name, marker in [("c", "sqrt"), ("e", "log2")]:
        value = shaderdbg_inspector.inspect(MAP_PATH, name, **SWEEPS).values[..., 0]
        assert np.isnan(value).any()
        site = next(s for s in sites_at(frame.hazards, line_of(MAP, marker), "=") if s.kind == "NaN")
        np.testing.assert_array_equal(frame.hazards.fired[..., site.index], np.isnan(value), err_msg=name)


def test_what_runs_after_a_discard_is_not_a_hazard(gl):
    """root() discards x < 0 and runs on: sqrt(x - 0.5) counts only where the fragment was kept (0 <= x < 0.5)."""
    path = str(SHADERS / "hazard_discard.frag")
    insp = gl.hazard_map(path, vary={"t": ("-1", "1")}, size=(8, 1))
    t = insp.input("t")[..., 0]
    site = sites_at(insp.hazards, line_of("hazard_discard.frag", "root"), "sqrt")[0]
    np.testing.assert_array_equal(insp.hazards.fired[..., site.index], (t >= 0) & (t < 0.5))
    assert (t < 0).any()


def test_hazards_only_at_the_pixels_drawn(gl):
    """With --at, only those pixels are drawn and reported."""
    insp = gl.hazard_map(MAP_PATH, at=[(0, 0), (7, 7)], **SWEEPS)
    site = sites_at(insp.hazards, line_of(MAP, "sqrt"), "sqrt")[0]
    assert insp.hazards.pixels(site) == [[0, 0]]          # t < 0.5 at x = 0, not at x = 7


# -- the command line -----------------------------------------------------------------



def test_hazards_json_and_png(gl, tmp_path):
    """hazards --json lists every site with line, call, kind, count and pixels; --image writes our PNG."""
    image = tmp_path / "map.png"
    out = json.loads(run("hazards", "--shader", MAP_PATH, "--vary", "t=-1:1", "--vary-y", "s=-1:1",
                         "--size", "8x8", "--json", "--image", str(image)).stdout)
    assert isinstance(out, list) and {"line", "call", "kind", "count", "pixels"} <= set(out[0])
    sqrt = next(s for s in out if s["call"] == "sqrt")
    assert sqrt["line"] == line_of(MAP, "sqrt") and sqrt["kind"] == "x < 0" and sqrt["function"] == "main"
    assert sqrt["count"] == len(sqrt["pixels"]) == 6 * 8             # t < 0.5: six columns of eight
    assert all(x < 6 for x, y in sqrt["pixels"])
    with Image.open(image) as im:
        assert im.info.get("Software") == "shaderdbg" and im.size[0] > 256


def test_hazards_table_and_bundled_zero_normal(gl):
    """The bundled shader with a zero normal: the table names normalize's line and the zero length."""
    out = run("hazards", "--set", "v_normal=0,0,0", "--size", "2x2").stdout
    assert "normalize(v_normal)" in out and "zero length" in out


def test_inspect_with_hazards(gl):
    """inspect --hazards --json carries the value and the hazard sites together."""
    out = json.loads(run("inspect", "n_dot_l", "--set", "v_normal=0,0,0", "--size", "1x1", "--hazards",
                         "--json").stdout)
    assert out["variable"] == "n_dot_l"
    fired = [(h["call"], h["kind"]) for h in out["hazards"] if h["count"]]
    assert ("normalize", "zero length") in fired


@pytest.mark.parametrize("name", sorted(resources.bundled_shaders()))
def test_every_bundled_shader_compiles_with_the_hazard_map(gl, name):
    """The wrappers have an overload for every call the bundled shaders make (a missing one would not compile)."""
    insp = gl.hazard_map(name, size=(2, 2))
    assert insp.hazards.sites and insp.hazards.fired.shape == (2, 2, len(insp.hazards.sites))


def test_a_call_without_a_wrapper_is_said_plainly(gl, shader_file):
    """sqrt of a double has no hazard wrapper: a one-line usage error that says so, not a compile error."""
    path = shader_file("#version 400 core\nuniform double u_d;\nout vec4 c;\n"
                       "void main() {\n    double r = sqrt(u_d);\n    c = vec4(float(r));\n}\n")
    err = run("hazards", "--shader", path, "--size", "1x1", code=2).stderr
    assert err.splitlines()[0] == ("error: the hazard map cannot watch sqrt(double): its checks cover float, "
                                   "int and uint types; inspect without --hazards.")
