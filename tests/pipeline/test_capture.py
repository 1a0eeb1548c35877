"""End-to-end captures on GL: purpose-made shaders in tests/shaders, every value checked against numpy.

Pixel convention: arrays are (H, W, C) with row 0 the bottom row of the frame
(GL window coordinates), so ``values[y, x]`` is the pixel ``at(x, y)``.

Inputs are chosen so that no result can round either way: every operand is a
small dyadic fraction (a few significant bits), so each float32 product and
sum below is exactly representable and the numpy float32 reference, the
float64 one and the GPU all agree bit for bit. Where a test relies on this,
its comment says which values it relies on.
"""

from __future__ import annotations

import numpy as np
import pytest

from shaderdbg import State
from tests.conftest import SHADERS

F32 = np.float32


# -- helpers ------------------------------------------------------------------------------


def shader(name: str) -> str:
    return str(SHADERS / (name if name.endswith(".frag") else name + ".frag"))


def line_of(name: str, marker: str) -> int:
    """The 1-based line of `name` that carries the comment ``// @marker``."""
    lines = (SHADERS / name).read_text().splitlines()
    found = [i + 1 for i, text in enumerate(lines) if f"// @{marker}" in text]
    assert len(found) == 1, f"marker @{marker} should occur once in {name}, found {len(found)}"
    return found[0]


def ramp(a: float, b: float, n: int) -> np.ndarray:
    """A + (B − A)·(i + 0.5)/n at pixel centres, in float64 then rounded to float32 (the sweep's contract)."""
    return (a + (b - a) * (np.arange(n, dtype=np.float64) + 0.5) / n).astype(F32)


def loop_sum(base: float, step: float, n: int) -> np.float32:
    """`sum` after n runs of the loop body, accumulated in float32 as the shader does."""
    s = F32(base)
    for _ in range(n):
        s = F32(s + F32(step))
    return s


def assert_states(insp, expected) -> None:
    """The (H, W) states equal `expected` (an array of State codes)."""
    __tracebackhide__ = True
    expected = np.asarray(expected, dtype=np.uint8)
    assert insp.states.shape == expected.shape, f"states shape {insp.states.shape} != {expected.shape}"
    if not np.array_equal(insp.states, expected):
        bad = np.argwhere(insp.states != expected)
        shown = ", ".join(f"({x}, {y}): {State(int(insp.states[y, x])).name} (ACTUAL), "
                          f"{State(int(expected[y, x])).name} (EXPECTED)" for y, x in bad[:6])
        pytest.fail(f"states of `{insp.variable}` differ at {len(bad)} / {expected.size} pixels "
                    f"(x, y from the bottom left): {shown}")


def assert_values(insp, expected, where=None) -> None:
    """At pixels `where` (default all) the captured values equal `expected` exactly (shape, dtype, value)."""
    __tracebackhide__ = True
    h, w = insp.states.shape
    expected = np.asarray(expected)
    if expected.ndim == 1:
        expected = np.broadcast_to(expected, (h, w, expected.shape[0]))
    assert insp.values.shape == expected.shape, f"values shape {insp.values.shape} != {expected.shape}"
    assert insp.values.dtype == expected.dtype, f"values dtype {insp.values.dtype} != {expected.dtype}"
    mask = np.ones((h, w), bool) if where is None else np.asarray(where, bool)
    assert mask.any(), "the test selects no pixel to compare"
    np.testing.assert_array_equal(insp.values[mask], expected[mask],
                                  err_msg=f"`{insp.variable}` (pixels selected by the mask)")
    for y, x in np.argwhere(mask):
        assert insp.at(int(x), int(y)).value is not None, f"at({x}, {y}) has no value"


def assert_no_value(insp, where) -> None:
    """At pixels `where` nothing was captured: ``at().value`` is None and float values are NaN, not stale."""
    __tracebackhide__ = True
    mask = np.asarray(where, bool)
    assert mask.any(), "the test selects no pixel to check"
    for y, x in np.argwhere(mask):
        px = insp.at(int(x), int(y))
        assert px.value is None and px.bits is None, f"at({x}, {y}) should have no value, has {px.value}"
    if insp.gtype is not None and insp.gtype.kind == "float":
        assert np.isnan(insp.values[mask]).all(), f"uncaptured pixels hold numbers: {insp.values[mask]}"


# -- loops --------------------------------------------------------------------------------

LOOP = "capture_loop.frag"
# base and step are dyadic (0.5, 0.25): every partial sum is exact in float32
LOOP_SET = {"u_base": 0.5, "u_step": 0.25}
# counts 0, 2, 4, 6 across 4 pixels: -1 + 8·(x + 0.5)/4 = 2x exactly, so no rounding of the int sweep
LOOP_VARY = {"u_count": ("-1", "7")}


def loop_inspect(gl, **kw):
    return gl.inspect(shader(LOOP), "sum", set=LOOP_SET, vary=LOOP_VARY, size=(4, 1), **kw)


def test_loop_sweep_counts_are_the_expected_ones(gl):
    """The int sweep gives the iteration counts 0, 2, 4, 6 that the loop tests rely on."""
    insp = loop_inspect(gl, line=line_of(LOOP, "loop-body"))
    np.testing.assert_array_equal(insp.input("u_count")[..., 0], [[0, 2, 4, 6]])


@pytest.mark.parametrize("hit", [1, 2, 3, None, 7], ids=["hit1", "hit2", "hit3", "last", "beyond"])
def test_loop_body_hit(gl, hit):
    """--line on the loop body keeps the hit-th iteration's value; hits past the count are UNREACHED."""
    insp = loop_inspect(gl, line=line_of(LOOP, "loop-body"), hit=hit)
    count = insp.input("u_count")[..., 0].astype(np.int64)
    n = count if hit is None else np.full_like(count, hit)
    reached = (n <= count) & (count > 0)
    assert_states(insp, np.where(reached, State.OK, State.UNREACHED))
    expected = np.vectorize(lambda k: loop_sum(0.5, 0.25, int(k)), otypes=[F32])(n)[..., None]
    if reached.any():
        assert_values(insp, expected, reached)
        assert insp.gtype.name == "float"
    assert_no_value(insp, ~reached)


@pytest.mark.parametrize("hit", [1, None])
def test_loop_hits_count_iterations(gl, hit):
    """frame.hits is the number of times the loop body ran, whichever hit is kept."""
    insp = loop_inspect(gl, line=line_of(LOOP, "loop-body"), hit=hit)
    np.testing.assert_array_equal(insp.frame.hits, insp.input("u_count")[..., 0].astype(np.uint32))


def test_loop_without_line_keeps_the_last_assignment(gl):
    """Without --line the last assignment the fragment ran wins: the initializer where the loop never ran."""
    insp = loop_inspect(gl)
    count = insp.input("u_count")[..., 0]
    expected = np.array([loop_sum(0.5, 0.25, int(k)) for k in count[0]], F32).reshape(1, 4, 1)
    assert_states(insp, np.full((1, 4), State.OK))
    assert_values(insp, expected)


# -- helper functions ---------------------------------------------------------------------

HELPERS = "capture_helpers.frag"
# a·k = (6, -8, 1): products of dyadic numbers with few bits, exact in float32
HELPERS_A = np.array([1.5, -2.0, 0.25], F32)
HELPERS_K = F32(4.0)
HELPERS_SET = {"u_a": HELPERS_A.tolist(), "u_k": float(HELPERS_K)}


def _scaled():
    return HELPERS_A * HELPERS_K


@pytest.mark.parametrize("variable, function, expected", [
    ("scaled", None, lambda: _scaled()),                                  # a local of the helper
    ("v", None, lambda: HELPERS_A),                                       # an `in` vec3 parameter
    ("k", None, lambda: np.array([HELPERS_K])),                           # an `in` float parameter
    ("result", None, lambda: _scaled() + F32(1)),                         # an `out` parameter
    ("r", None, lambda: _scaled() + F32(1)),                              # written through `out`, after the call
    ("acc", "scale", lambda: np.array([F32(2) + _scaled()[0]])),          # an `inout` parameter
    ("acc", "main", lambda: np.array([(F32(2) + _scaled()[0]) * F32(3)])),
], ids=["local", "in-vec3", "in-float", "out", "through-out", "inout", "main-acc"])
def test_helper_values(gl, variable, function, expected):
    """Locals and in/out/inout parameters of a helper, and a value written through `out`, match numpy."""
    insp = gl.inspect(shader(HELPERS), variable, function=function, set=HELPERS_SET, size=(2, 2))
    want = expected().astype(F32)
    assert insp.gtype.name == ("vec3" if want.shape[0] == 3 else "float")
    assert_states(insp, np.full((2, 2), State.OK))
    assert_values(insp, want)


def test_inout_parameter_at_a_line_is_the_value_passed_in(gl):
    """An `inout` parameter captured at the helper's first line holds the caller's value (2.0), not the result."""
    insp = gl.inspect(shader(HELPERS), "acc", function="scale", line=line_of(HELPERS, "scaled"), set=HELPERS_SET, size=(1, 1))
    assert_values(insp, np.array([2.0], F32))


def test_name_declared_in_two_functions_defaults_to_mains(gl):
    """`acc` lives in main and in scale(): naming it alone is main's, and the plan says where else it
    is declared; function= picks the other."""
    insp = gl.inspect(shader(HELPERS), "acc", set=HELPERS_SET, size=(1, 1))
    assert_values(insp, np.array([(F32(2) + _scaled()[0]) * F32(3)]))
    assert insp.plan.variable.function == "main" and "also declared in scale() line 8" in insp.plan.when
    insp = gl.inspect(shader(HELPERS), "acc", function="scale", set=HELPERS_SET, size=(1, 1))
    assert_values(insp, np.array([F32(2) + _scaled()[0]]))


# -- early return, discard, branches ------------------------------------------------------

# v = (x + 0.5)/8 over 8 pixels: multiples of 1/16, so v·2, v·3, v·4, v + 1 and v + 2 are exact;
# v < 0.5 holds exactly for x < 4
V_SWEEP = {"v": ("0", "1")}


def sweep_v(gl, name, variable, **kw):
    insp = gl.inspect(shader(name), variable, vary=V_SWEEP, size=(8, 1), **kw)
    v = insp.input("v")
    np.testing.assert_array_equal(v[0, :, 0], ramp(0, 1, 8))
    return insp, v


def test_early_return_leaves_later_assignments_unreached(gl):
    """A variable assigned after an early return is UNREACHED where it was taken, right elsewhere."""
    insp, v = sweep_v(gl, "capture_early_return.frag", "after")
    returned = v[..., 0] < 0.5
    assert returned.any() and not returned.all()
    assert_states(insp, np.where(returned, State.UNREACHED, State.OK))
    assert_values(insp, v + F32(1), ~returned)
    assert_no_value(insp, returned)


def test_early_return_keeps_values_before_it(gl):
    """A variable assigned before the early return is captured at every pixel."""
    insp, v = sweep_v(gl, "capture_early_return.frag", "before")
    assert_states(insp, np.full((1, 8), State.OK))
    assert_values(insp, v * F32(2))


# the discard in a float helper (execution goes on, uncaptured) and in a void one (it returns)
DISCARDS = pytest.mark.parametrize("name", ["capture_discard.frag", "capture_discard_void.frag"])


@DISCARDS
def test_discard_in_helper_keeps_the_value_before_it(gl, name):
    """Where a helper discards, a value captured before the discard is kept and the pixel is DISCARDED."""
    insp, v = sweep_v(gl, name, "seen")
    dropped = v[..., 0] < 0.5
    assert_states(insp, np.where(dropped, State.DISCARDED, State.OK))
    assert_values(insp, v * F32(4))          # at discarded and kept pixels alike


@DISCARDS
@pytest.mark.parametrize("variable, expected", [
    ("kept", lambda v: v + F32(2)),          # later in the helper that discards
    ("k", lambda v: v + F32(2)),             # main's copy of the helper's result
    ("after", lambda v: v * F32(3)),         # in main, after the call
])
def test_discard_in_helper_drops_values_after_it(gl, name, variable, expected):
    """A variable assigned only after the discard is DISCARDED with no value there, OK elsewhere."""
    insp, v = sweep_v(gl, name, variable)
    dropped = v[..., 0] < 0.5
    assert_states(insp, np.where(dropped, State.DISCARDED, State.OK))
    assert_no_value(insp, dropped)
    assert_values(insp, expected(v), ~dropped)


BRANCH = "capture_branch.frag"


def test_branch_not_taken_is_unreached(gl):
    """Where the branch is not taken its local is UNREACHED with no value; where taken it is right."""
    # u_t = 0.5, 1.5, 2.5, 3.5: exact, and only x = 0 has u_t <= 1
    insp = gl.inspect(shader(BRANCH), "hidden", vary={"u_t": ("0", "4")}, size=(4, 1))
    t = insp.input("u_t")
    taken = t[..., 0] > 1.0
    assert_states(insp, np.where(taken, State.OK, State.UNREACHED))
    assert_values(insp, t * F32(2), taken)
    assert_no_value(insp, ~taken)


def test_branch_never_taken_reports_no_stale_value(gl):
    """Right after a run that filled the same frame, a branch taken nowhere reports no value at all."""
    full = gl.inspect(shader(BRANCH), "hidden", set={"u_t": 3.0}, size=(2, 2))
    assert_values(full, np.array([6.0], F32))
    insp = gl.inspect(shader(BRANCH), "hidden", set={"u_t": 0.5}, size=(2, 2))
    assert_states(insp, np.full((2, 2), State.UNREACHED))
    assert_no_value(insp, np.ones((2, 2), bool))
    np.testing.assert_array_equal(insp.frame.hits, 0)


# -- struct-array uniforms ----------------------------------------------------------------

LIGHTS = "capture_lights.frag"
# colours and intensities with few bits: c·i and the sum are exact in float32
LIGHT_VALUES = {
    "u_lights[0].color": np.array([1.0, 2.0, 3.0], F32), "u_lights[0].intensity": np.array([0.5], F32),
    "u_lights[1].color": np.array([0.5, 0.25, 2.0], F32), "u_lights[1].intensity": np.array([2.0], F32),
}
LIGHT_SET = {k: ",".join(str(x) for x in v) for k, v in LIGHT_VALUES.items()}


@pytest.mark.parametrize("path", list(LIGHT_VALUES))
def test_struct_array_uniform_fields(gl, path):
    """Each field of each element of `uniform Light u_lights[2]` is set and captured by its path."""
    insp = gl.inspect(shader(LIGHTS), path, set=LIGHT_SET, size=(1, 1))
    assert insp.gtype.name == ("vec3" if LIGHT_VALUES[path].shape[0] == 3 else "float")
    assert_values(insp, LIGHT_VALUES[path])


def test_local_computed_from_struct_array(gl):
    """A local summed from the struct-array uniforms matches numpy."""
    lv = LIGHT_VALUES
    expected = (lv["u_lights[0].color"] * lv["u_lights[0].intensity"]
                + lv["u_lights[1].color"] * lv["u_lights[1].intensity"])
    insp = gl.inspect(shader(LIGHTS), "total", set=LIGHT_SET, size=(1, 1))
    assert_values(insp, expected)


# -- every basic type ---------------------------------------------------------------------

TYPES = "capture_types.frag"
# small integers and dyadic floats: every operation in capture_types.frag is exact
T_IN = {
    "u_f": np.array([1.5], F32), "u_v2": np.array([0.5, -1.0], F32),
    "u_v3": np.array([1.0, -2.0, 0.75], F32), "u_v4": np.array([1.0, 2.5, -3.0, 4.0], F32),
    "u_i": np.array([-7], np.int32), "u_i2": np.array([1, -20], np.int32),
    "u_i3": np.array([3, -4, 100], np.int32), "u_i4": np.array([1, -2, 30000, -4], np.int32),
    "u_u": np.array([70000], np.uint32), "u_u2": np.array([1, 4096], np.uint32),
    "u_u3": np.array([0, 9, 65535], np.uint32), "u_u4": np.array([2, 5, 6, 1000001], np.uint32),
    "u_b": np.array([True]), "u_b2": np.array([True, False]),
    "u_b3": np.array([False, True, True]), "u_b4": np.array([False, True, False, True]),
    "u_m23": np.array([1.0, 2.0, 3.0, -4.0, 5.5, 6.0], F32),   # column-major: two columns of three
}
T_SET = {k: v.tolist() for k, v in T_IN.items()}


def columns(*cols) -> np.ndarray:
    """A matrix given by its columns, flattened in GLSL's column-major order: index = col·rows + row."""
    return np.concatenate([np.asarray(c, F32) for c in cols])


def _type_cases():
    t = T_IN
    v2, v3, v4 = t["u_v2"], t["u_v3"], t["u_v4"]
    return [
        ("float", t["u_f"] * F32(2)),
        ("vec2", v2 + F32(1)),
        ("vec3", -v3),
        ("vec4", v4 * F32(0.5)),
        ("int", t["u_i"] * 3),
        ("ivec2", t["u_i2"] - 1),
        ("ivec3", t["u_i3"] * 2),
        ("ivec4", -t["u_i4"]),
        ("uint", t["u_u"] + np.uint32(5)),
        ("uvec2", t["u_u2"] * np.uint32(2)),
        ("uvec3", t["u_u3"] + np.uint32(1)),
        ("uvec4", t["u_u4"] // np.uint32(2)),
        ("bool", ~t["u_b"]),
        ("bvec2", ~t["u_b2"]),
        ("bvec3", ~t["u_b3"]),
        ("bvec4", ~t["u_b4"]),
        ("mat2", columns(v2, v2 * F32(3))),
        ("mat3", columns(v3, v3 + F32(1), v3 * F32(-2))),
        ("mat4", columns(v4, v4[[1, 2, 3, 0]], v4 * F32(0.5), -v4)),
        ("mat2x3", columns(v3, v3[[2, 0, 1]])),
    ]


TYPE_CASES = _type_cases()


@pytest.mark.parametrize("encoding", ["float32", "bits"])
@pytest.mark.parametrize("type_name, expected", TYPE_CASES, ids=[c[0] for c in TYPE_CASES])
def test_every_basic_type(gl, type_name, expected, encoding):
    """A local of each basic type comes back with the compiler's type name and its exact value."""
    insp = gl.inspect(shader(TYPES), f"t_{type_name}", set=T_SET, size=(2, 1), encoding=encoding)
    assert insp.gtype.name == type_name
    assert insp.gtype.components == expected.shape[0]
    assert_states(insp, np.full((1, 2), State.OK))
    assert_values(insp, expected)


@pytest.mark.parametrize("encoding", ["float32", "bits"])
def test_matrix_components_are_column_major(gl, encoding):
    """values[..., col·rows + row] is m[col][row], both for a held mat2x3 uniform and a built one."""
    held = gl.inspect(shader(TYPES), "t_held", set=T_SET, size=(1, 1), encoding=encoding)
    assert (held.gtype.name, held.gtype.columns, held.gtype.rows) == ("mat2x3", 2, 3)
    m = T_IN["u_m23"].reshape(2, 3)          # m[col][row], as the column-major list was given
    for col in range(2):
        for row in range(3):
            assert held.values[0, 0, col * 3 + row] == m[col][row]
    built = gl.inspect(shader(TYPES), "t_mat3", set=T_SET, size=(1, 1), encoding=encoding)
    v3 = T_IN["u_v3"]
    cols = [v3, v3 + F32(1), v3 * F32(-2)]   # mat3(c0, c1, c2) takes columns
    for col in range(3):
        np.testing.assert_array_equal(built.values[0, 0, col * 3:col * 3 + 3], cols[col])
    assert built.gtype.component_names()[1] == "[0][1]"


# -- paths and expressions ----------------------------------------------------------------

PATHS = "capture_paths.frag"
# dyadic inputs: n·2, c + 0.5, c·2, c·4, rough·4 are exact; a·b = 6 − 1 − 2 = 3 with every
# partial sum exact, so dot() gives 3 in any summation order
P_IN = {
    "u_n": np.array([0.25, -0.5, 1.0], F32),
    "u_c": np.array([1.0, 0.25, -1.5, 2.0], F32),
    "u_mat.albedo": np.array([0.125, 0.5, 0.75], F32),
    "u_mat.rough": np.array([0.375], F32),
    "u_a": np.array([1.5, -2.0, 0.25], F32),
    "u_b": np.array([4.0, 0.5, -8.0], F32),
}
P_SET = {k: v.tolist() for k, v in P_IN.items()}


def _path_cases():
    p = P_IN
    n, c = p["u_n"] * F32(2), p["u_c"] + F32(0.5)
    dot = np.array([np.dot(p["u_a"], p["u_b"])], F32)
    assert dot[0] == 3.0                       # the inputs were chosen for an exact dot
    return [
        ("n.xy", None, "vec2", n[:2]),
        ("c.zyx", None, "vec3", c[[2, 1, 0]]),
        ("c.w", None, "float", c[3:]),
        ("m.rough", None, "float", p["u_mat.rough"] * F32(4)),
        ("m.albedo.zx", None, "vec2", p["u_mat.albedo"][[2, 0]]),
        ("u_mat.albedo", None, "vec3", p["u_mat.albedo"]),
        ("w[2]", None, "float", c[2:3] * F32(4)),
        ("w[1]", None, "float", c[1:2] * F32(2)),
        ("dot(a, b)", "dot", "float", dot),
        ("a * 2.0 + b", "dot", "vec3", p["u_a"] * F32(2) + p["u_b"]),
        ("u_a - u_b", None, "vec3", p["u_a"] - p["u_b"]),
    ]


PATH_CASES = _path_cases()


@pytest.mark.parametrize("expression, marker, type_name, expected", PATH_CASES, ids=[c[0] for c in PATH_CASES])
def test_paths_and_expressions(gl, expression, marker, type_name, expected):
    """Swizzles, a struct field, an array element and expressions (at a line) match numpy float32."""
    line = line_of(PATHS, marker) if marker else None
    insp = gl.inspect(shader(PATHS), expression, line=line, set=P_SET, size=(1, 1))
    assert insp.gtype.name == type_name
    assert_values(insp, expected)


# -- sweeps and held inputs ---------------------------------------------------------------

SWEEP = "capture_sweep.frag"


def test_vary_x_sweeps_pixel_centres(gl):
    """vary v 0→1 gives v(x) = (x + 0.5)/W at every row, as input("v") reports."""
    insp = gl.inspect(shader(SWEEP), "s", vary={"v": ("0", "1")}, size=(8, 2))
    x = np.arange(8)
    expected = np.broadcast_to(((x + 0.5) / 8).astype(F32)[None, :, None], (2, 8, 1))  # multiples of 1/16
    np.testing.assert_array_equal(insp.input("v"), expected)
    assert_values(insp, expected)


def test_vary_y_sweeps_pixel_centres(gl):
    """vary_y q (−1, 2)→(3, 2) gives q(y) = A + (B − A)(y + 0.5)/H per component, as input("q") reports."""
    insp = gl.inspect(shader(SWEEP), "t", vary_y={"q": ("-1,2", "3,2")}, size=(2, 4))
    y = np.arange(4)
    # −1 + 4·(y + 0.5)/4 = y − 0.5: exact; the second component does not move
    qx = (-1 + 4 * (y + 0.5) / 4).astype(F32)
    expected = np.broadcast_to(np.stack([qx, np.full(4, 2, F32)], -1)[:, None, :], (4, 2, 2))
    np.testing.assert_array_equal(insp.input("q"), expected)
    assert_values(insp, expected)


def test_held_input_is_constant(gl):
    """A uniform held with set has that value at every pixel."""
    insp = gl.inspect(shader(SWEEP), "h", set={"u_held": 0.375}, size=(3, 3))
    np.testing.assert_array_equal(insp.input("u_held"), np.full((3, 3, 1), 0.375, F32))
    assert_values(insp, np.array([0.375], F32))


GRID_SPEC = dict(vary={"v": ("0", "1")}, vary_y={"q": ("-1,0", "3,0")}, set={"u_held": 0.375})


def grid_expected(w, h) -> np.ndarray:
    """grid = (v(x), q.x(y), u_held) for GRID_SPEC: v multiples of 1/(2w), q.x = −1 + 4(y + 0.5)/h."""
    v = ramp(0, 1, w)
    qx = ramp(-1, 3, h)
    out = np.empty((h, w, 3), F32)
    out[..., 0] = v[None, :]
    out[..., 1] = qx[:, None]
    out[..., 2] = F32(0.375)
    return out


def test_vary_x_and_y_together(gl):
    """Sweeping one input across x and another across y, with a third held, gives the 2-D grid."""
    insp = gl.inspect(shader(SWEEP), "grid", size=(4, 4), **GRID_SPEC)
    assert_values(insp, grid_expected(4, 4))
    np.testing.assert_array_equal(insp.input("v")[..., 0], grid_expected(4, 4)[..., 0])
    np.testing.assert_array_equal(insp.input("q")[..., 0], grid_expected(4, 4)[..., 1])


def test_at_draws_only_the_given_pixels(gl):
    """With at=[...] only those pixels are drawn and they equal a full-frame run; the rest are NOT_RENDERED."""
    points = [(1, 2), (3, 0), (0, 3)]
    full = gl.inspect(shader(SWEEP), "grid", size=(4, 4), **GRID_SPEC)
    some = gl.inspect(shader(SWEEP), "grid", size=(4, 4), at=points, **GRID_SPEC)
    drawn = np.zeros((4, 4), bool)
    for x, y in points:
        drawn[y, x] = True
    assert_states(some, np.where(drawn, State.OK, State.NOT_RENDERED))
    np.testing.assert_array_equal(some.values[drawn], full.values[drawn])
    assert_values(some, grid_expected(4, 4), drawn)
    assert_no_value(some, ~drawn)
    np.testing.assert_array_equal(some.frame.hits[~drawn], 0)


# -- bit patterns -------------------------------------------------------------------------

BITS = "capture_bits.frag"
PATTERNS = {
    "+0": 0x00000000, "-0": 0x80000000, "+inf": 0x7F800000, "-inf": 0xFF800000,
    "qnan-payload": 0x7FC00123, "neg-qnan-payload": 0xFFC0ABCD, "flt-max": 0x7F7FFFFF,
    "-flt-max": 0xFF7FFFFF, "min-normal": 0x00800000, "one": 0x3F800000,
    "one-below": 0x3F7FFFFF, "one-above": 0x3F800001,
}
SUBNORMALS = {"min-subnormal": 0x00000001, "neg-min-subnormal": 0x80000001, "max-subnormal": 0x007FFFFF}


def bits_inspect(gl, pattern: int, encoding: str):
    insp = gl.inspect(shader(BITS), "f", set={"u_bits": pattern}, size=(1, 1), encoding=encoding)
    assert insp.gtype.name == "float"
    assert_states(insp, [[State.OK]])
    return insp


@pytest.mark.parametrize("pattern", list(PATTERNS.values()) + list(SUBNORMALS.values()),
                         ids=list(PATTERNS) + list(SUBNORMALS))
def test_bits_encoding_is_bit_exact(gl, pattern):
    """encoding="bits" returns the float's 32-bit pattern unchanged: signed zeros, infinities, NaN payloads."""
    insp = bits_inspect(gl, pattern, "bits")
    assert int(insp.frame.bits[0, 0, 0]) == pattern, f"bits {insp.frame.bits[0, 0, 0]:#010x} != {pattern:#010x}"
    assert insp.values.dtype == F32
    assert int(insp.values.view(np.uint32)[0, 0, 0]) == pattern
    assert int(insp.at(0, 0).bits[0]) == pattern


def test_bits_encoding_keeps_vector_components_apart(gl):
    """Four patterns through a uvec4 → vec4 come back in their own components, bit for bit."""
    four = [PATTERNS["qnan-payload"], PATTERNS["-0"], PATTERNS["-inf"], SUBNORMALS["min-subnormal"]]
    insp = gl.inspect(shader(BITS), "f4", set={"u_bits4": four}, size=(1, 1), encoding="bits")
    assert insp.gtype.name == "vec4"
    np.testing.assert_array_equal(insp.frame.bits[0, 0], np.array(four, np.uint32))
    np.testing.assert_array_equal(insp.values.view(np.uint32)[0, 0], np.array(four, np.uint32))


@pytest.mark.parametrize("pattern", list(PATTERNS.values()), ids=list(PATTERNS))
def test_float32_encoding_keeps_special_values(gl, pattern):
    """encoding="float32" keeps ±0, ±Inf, FLT_MAX and 1's neighbours exactly; a NaN stays a NaN."""
    insp = bits_inspect(gl, pattern, "float32")
    want = np.array([pattern], np.uint32).view(F32)[0]
    got = insp.values[0, 0, 0]
    if np.isnan(want):
        assert np.isnan(got)         # the float32 encoding promises a NaN, not its payload
    else:
        assert int(insp.values.view(np.uint32)[0, 0, 0]) == pattern, f"{got!r} != {want!r}"


@pytest.mark.parametrize("pattern", list(SUBNORMALS.values()), ids=list(SUBNORMALS))
def test_float32_encoding_subnormals(gl, pattern):
    """A subnormal through float32 is kept exactly on llvmpipe (measured); elsewhere it may flush to ±0."""
    insp = bits_inspect(gl, pattern, "float32")
    got = int(insp.values.view(np.uint32)[0, 0, 0])
    if "llvmpipe" in insp.renderer:
        # measured on llvmpipe (Mesa, LLVM): uintBitsToFloat → RGBA32F target → readback keeps
        # subnormal patterns; nothing in this path does arithmetic. (Arithmetic does flush there:
        # the subnormal 0x00000001 times 1.0 in the shader comes back as +0.0.)
        assert got == pattern, f"{got:#010x} != {pattern:#010x}"
    else:
        assert got in (pattern, pattern & 0x80000000), f"{got:#010x} is neither {pattern:#010x} nor ±0"


# -- integers through the encodings -------------------------------------------------------

INTEGERS = "capture_integers.frag"


@pytest.mark.parametrize("variable, value, encoding", [
    ("i", 2**24 - 1, "float32"),          # 0xFFFFFF: all 24 significand bits set
    ("i", -(2**24 - 1), "float32"),
    ("i", 12345677, "float32"),           # odd, 24 bits wide
    ("u", 2**24 - 1, "float32"),
    ("u", 8388609, "float32"),            # 2^23 + 1
    ("i", 2**31 - 1, "bits"),             # the full int range needs bits
    ("i", -(2**31), "bits"),
    ("u", 2**32 - 1, "bits"),
    ("u", 2**24 + 1, "bits"),             # not a float32 number: only bits can carry it
], ids=lambda p: str(p))
def test_integers_are_exact(gl, variable, value, encoding):
    """ints and uints come back exact: below 2^24 through float32, over the whole range through bits."""
    uniform = {"i": "u_i", "u": "u_u"}[variable]
    dtype = {"i": np.int32, "u": np.uint32}[variable]
    insp = gl.inspect(shader(INTEGERS), variable, set={uniform: value}, size=(1, 1), encoding=encoding)
    assert insp.gtype.name == {"i": "int", "u": "uint"}[variable]
    assert_values(insp, np.array([value], dtype))


# --- interface blocks ---------------------------------------------------------------

BLOCK_SCENE = {"fs_in.n": "1, 2, 3", "fs_in.k": 2, "w": "5, 6", "mats.m": 1}


def test_block_members_are_held_and_swept_like_inputs(gl):
    """Members of named and anonymous input blocks are held (fs_in.n) or swept (uv) by path."""
    r = gl.inspect(shader("capture_blocks"), "t", set={**BLOCK_SCENE, "tint": "1, 1, 1, 1"},
                   vary={"uv": ("0, 0", "1, 1")}, size=(2, 1))
    uv = ramp(0.0, 1.0, 2)
    # n·k = (2, 4, 6), tint 1: sums of small binary fractions, exact in float32
    expected = np.stack([2 + uv, 4 + uv, np.full(2, 12.0), np.ones(2)], -1).astype(np.float32)
    np.testing.assert_array_equal(r.values[0], expected)


def test_uniform_block_member_can_be_swept(gl):
    """A member of an anonymous uniform block sweeps like a plain uniform."""
    r = gl.inspect(shader("capture_blocks"), "t", set=BLOCK_SCENE, vary={"tint": ("0,0,0,0", "1,1,1,1")},
                   size=(2, 1))
    tint = ramp(0.0, 1.0, 2)[:, None]
    # uv is held at 0, w[1] = 6: t = (2, 4, 6, 1)·tint + (0, 0, 6, 0)
    expected = (np.float32([2, 4, 6, 1]) * tint + np.float32([0, 0, 6, 0])).astype(np.float32)
    np.testing.assert_array_equal(r.values[0], expected)


def test_named_uniform_block_member_is_set_by_path(gl):
    """mats.m of a named uniform block takes --set like a struct uniform (one number: a diagonal)."""
    r = gl.inspect(shader("capture_blocks"), "mats.m", set={"mats.m": 2}, size=(1, 1))
    assert r.gtype.name == "mat3"
    np.testing.assert_array_equal(r.values[0, 0], np.float32([2, 0, 0, 0, 2, 0, 0, 0, 2]))
