"""Tests for shaderdbg.encodings: each encoding's decode and promise, and the flags that mark where it broke.

Pixel convention: arrays are (H, W, C), row 0 the bottom row (GL window coordinates).
Values sent through the GPU are chosen so that no result lies near a rounding tie: an
rgba8 value maps to k + 0.25 or k + 0.75 steps, never k + 0.5, so either rounding rule
gives the same byte, and the expectations are worked out here in numpy.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

from shaderdbg import resources
from shaderdbg.decode.encodings import (
    CHECK_INF,
    CHECK_NAN,
    CHECK_ZERO,
    ENCODINGS,
    FLAG_BITS,
    Flag,
    encoding,
    parse_range,
)
from shaderdbg.decode.frame import CAPTURED_BIT, FLAGGED_BIT, decode_frame, unpack_flags
from shaderdbg.errors import BadValue
from shaderdbg.types import glsl_type
from tests.conftest import SHADERS
from tests.conftest import run_cli as run
from tests.pipeline.test_capture import T_SET, _type_cases

F32 = np.float32
SWEEP = str(SHADERS / "encode_sweep.frag")
BITS_SHADER = str(SHADERS / "capture_bits.frag")


def patterns(*values) -> list[int]:
    return [int(b) for b in np.array(values, F32).view(np.uint32)]


def rgba8_model(v, lo=0.0, hi=1.0) -> np.ndarray:
    """What an 8-bit UNORM target gives back for v mapped from [lo, hi]: clamp, 255 steps; NaN as 0."""
    v = np.asarray(v, F32)
    t = np.clip((v.astype(np.float64) - lo) / (hi - lo), 0.0, 1.0)
    byte = np.where(np.isnan(v), 0, np.rint(np.nan_to_num(t) * 255))
    return (lo + (hi - lo) * byte / 255.0).astype(F32)


def half_toward_zero(v) -> np.ndarray:
    """float32 -> float16 rounded toward zero with finite overflow to ±65504 (llvmpipe's RGBA16F, measured)."""
    v = np.asarray(v, F32)
    with np.errstate(over="ignore"):
        h = v.astype(np.float16)
    away = np.isfinite(v) & (np.abs(h.astype(np.float64)) > np.abs(v.astype(np.float64)))
    return np.where(away, np.nextafter(h, np.float16(0)), h).astype(F32)


# -- the GLSL and Python halves agree ------------------------------------------------

def test_flag_codes_match_flags_glsl():
    """flags.glsl's _SDBG_* constants are the Flag enum's codes and the CHECK_* questions."""
    text = resources.glsl("flags")
    consts = {m[0]: int(m[1]) for m in re.findall(r"const uint _SDBG_(\w+) = (\d+)u;", text)}
    expected = {f.name: f.value for f in Flag if f} | {"CHECK_ZERO": CHECK_ZERO, "CHECK_INF": CHECK_INF,
                                                       "CHECK_NAN": CHECK_NAN}
    assert consts == expected
    assert max(consts.values()) < 2 ** FLAG_BITS


def test_every_encoding_has_its_glsl():
    """Each encoding names GLSL resources that exist; flagged ones write the flags side channel."""
    for enc in ENCODINGS.values():
        source = enc.source()
        assert "void _sdbg_emit()" in source
        assert ("_sdbg_emit_flags();" in source) == enc.flagged, enc.name


def test_unpack_flags_order():
    """Component 4i+j sits in channel i at bits 4j..4j+3, as flags.glsl packs it."""
    codes = np.arange(1, 17, dtype=np.uint32) % 11           # 16 components, codes 1..10, 0
    raw = np.zeros((1, 1, 4), np.uint16)
    for i, c in enumerate(codes):
        raw[0, 0, i // 4] |= np.uint16(c << (4 * (i % 4)))
    assert unpack_flags(raw, 16)[0, 0].tolist() == codes.tolist()
    assert unpack_flags(raw, 3)[0, 0].tolist() == codes[:3].tolist()


def test_questions_are_answered_from_what_came_back():
    """CHECK_* codes become flushed / inf-lost / nan-lost only where the target lost the value."""
    enc = ENCODINGS["half"]
    codes = np.array([[[CHECK_ZERO, CHECK_ZERO, CHECK_INF, CHECK_INF, CHECK_NAN, CHECK_NAN, Flag.SATURATED]]])
    values = np.array([[[0.0, 6e-8, 65504.0, np.inf, 0.0, np.nan, 65504.0]]], F32)
    assert enc.flags(codes, values)[0, 0].tolist() == [Flag.FLUSHED, 0, Flag.INF_LOST, 0, Flag.NAN_LOST, 0,
                                                      Flag.SATURATED]


def test_decode_frame_reads_flags_only_of_captured_pixels():
    """Flags come from the flags target; an uncaptured pixel has none, whatever the texel says."""
    meta = np.zeros((1, 2, 4), np.uint32)
    meta[0, 0, 3] = CAPTURED_BIT | FLAGGED_BIT
    raw = np.zeros((1, 2, 4), np.uint8)
    raw[0, :, 0] = 255
    flag_raw = np.zeros((1, 2, 4), np.uint16)
    flag_raw[0, :, 0] = Flag.CLAMPED_HIGH
    frame = decode_frame(meta, raw, ENCODINGS["rgba8"], glsl_type("float"), flag_raw=flag_raw)
    assert frame.flags[0, :, 0].tolist() == [Flag.CLAMPED_HIGH, 0]
    assert frame.captured.tolist() == [[True, False]]


# -- decode, GPU-free ----------------------------------------------------------------

def test_packed_decode_reassembles_the_bytes():
    """rgba8-packed: R is the lowest byte; every pattern, NaN payloads and -0 included, comes back."""
    pats = np.array([0x7FC00123, 0x80000000, 0x00000001, 0x3F99999A], np.uint32)
    raw = pats.view(np.uint8).reshape(1, 1, 16)               # little-endian: byte 0 is the lowest
    values, bits = ENCODINGS["rgba8-packed"].decode(raw, glsl_type("vec4"))
    assert bits[0, 0].tolist() == pats.tolist()
    assert values[0, 0].view(np.uint32).tolist() == pats.tolist()


def test_rgba8_decode_maps_bytes_onto_the_range():
    """rgba8: byte k reads LO + (HI - LO)·k/255; ints round to the nearest, bools are nonzero."""
    enc = encoding("rgba8", (-1.0, 3.0))
    raw = np.array([[[0, 51, 255, 0]]], np.uint8)
    values, _ = enc.decode(raw, glsl_type("vec3"))
    np.testing.assert_array_equal(values[0, 0], (-1.0 + 4.0 * np.array([0, 51, 255]) / 255).astype(F32))
    ints, _ = enc.decode(np.array([[[64, 0, 0, 0]]], np.uint8), glsl_type("int"))
    assert ints[0, 0, 0] == round(-1 + 4 * 64 / 255)


@pytest.mark.parametrize("text, error", [("1:0", "LO < HI"), ("abc", "expected LO:HI"), ("0", "expected LO:HI"),
                                         ("-inf:1", "finite")])
def test_bad_ranges(text, error):
    """A range must be LO < HI, both finite."""
    with pytest.raises(BadValue, match=error):
        encoding("rgba8", parse_range(text))


def test_range_only_for_rgba8():
    """--range is rgba8's; another encoding with a range is a BadValue."""
    with pytest.raises(BadValue, match="rgba8 only"):
        encoding("half", (0.0, 2.0))
    assert encoding("rgba8", (0.0, 2.0)).step_abs == pytest.approx(2 / 255)


def test_promises_state_step_and_range():
    """Exact encodings promise no step; half a relative one; rgba8 1/255 of its range."""
    assert ENCODINGS["bits"].promise_json() == {"exact": True, "step": None, "range": None}
    assert ENCODINGS["half"].promise_json()["step"] == {"absolute": 2.0 ** -24, "relative": 2.0 ** -10}
    assert encoding("rgba8", (-1.0, 1.0)).promise_json()["range"] == [-1.0, 1.0]
    assert "range [-1, 1]" in encoding("rgba8", (-1.0, 1.0)).describe()


def test_holds_is_the_promise():
    """holds(): rgba8 within half a step inside the range; half within one step; bits bit for bit."""
    rgba8 = ENCODINGS["rgba8"]
    step = 1 / 255
    assert rgba8.holds(F32([0.5, 0.5, 1.2]), F32([0.5 + 0.49 * step, 0.5 + 0.6 * step, 1.0])).tolist() == \
        [True, False, False]
    half = ENCODINGS["half"]
    assert half.holds(F32([1.2, 1.2, 70000]), F32([1.2 - 0.9 * 2 ** -10 * 1.2, 1.2 - 2 * 2 ** -10, 65504])).tolist() \
        == [True, False, False]
    bits = ENCODINGS["bits"]
    assert bits.holds(F32([np.nan]), np.array([0x7FC00001], np.uint32).view(F32)).tolist() == [False]


# -- through the GPU -----------------------------------------------------------------

def test_rgba8_range_onto_bytes(gl):
    """rgba8 --range -1:1: each component comes back at its byte's level, within half a step, unflagged."""
    # (v + 1)/2·255 = 63.75, 165.75, 242.25, 140.25: a quarter step from any tie
    v = F32([-0.5, 0.3, 0.9, 0.1])
    insp = gl.inspect(BITS_SHADER, "f4", set={"u_bits4": patterns(*v)}, size=(1, 1), encoding="rgba8", range=(-1, 1))
    np.testing.assert_array_equal(insp.values[0, 0], rgba8_model(v, -1, 1))
    assert np.all(np.abs(insp.values[0, 0] - v) <= 1 / 255 + 1e-7)
    assert insp.frame.flags[0, 0].tolist() == [0, 0, 0, 0]


def test_rgba8_flags_each_component(gl):
    """rgba8 flags 1.2 clamped-high, -0.5 clamped-low, NaN nan-lost, Inf inf-lost, each in its component."""
    v = F32([1.2, -0.5, np.nan, np.inf])
    insp = gl.inspect(BITS_SHADER, "f4", set={"u_bits4": patterns(*v)}, size=(1, 1), encoding="rgba8")
    np.testing.assert_array_equal(insp.values[0, 0], rgba8_model(v))
    assert [Flag(f) for f in insp.frame.flags[0, 0]] == [Flag.CLAMPED_HIGH, Flag.CLAMPED_LOW, Flag.NAN_LOST,
                                                         Flag.INF_LOST]


def test_half_flags_saturated_and_flushed(gl):
    """half: 70000 saturates (flagged), 1e-30 comes back 0 (flagged flushed), 1.2 and 3e-5 within a step."""
    v = F32([1.2, 70000, 1e-30, 3e-5])
    insp = gl.inspect(BITS_SHADER, "f4", set={"u_bits4": patterns(*v)}, size=(1, 1), encoding="half")
    got = insp.values[0, 0]
    assert [Flag(f) for f in insp.frame.flags[0, 0]] == [Flag.NONE, Flag.SATURATED, Flag.FLUSHED, Flag.NONE]
    assert got[2] == 0 and abs(got[1]) in (65504, np.inf)
    assert ENCODINGS["half"].holds(v[[0, 3]], got[[0, 3]]).all()
    if "llvmpipe" in insp.renderer:
        np.testing.assert_array_equal(got, half_toward_zero(v))   # measured: toward zero, finite overflow to 65504


@pytest.mark.parametrize("value", [2 ** 24, 2 ** 24 + 1, 2 ** 25, -(2 ** 24 + 1), -(2 ** 31), 2 ** 31 - 1, -1, 0])
def test_float32_carries_every_int_exactly(gl, value):
    """float32 carries an int as two exact 16-bit halves: every int comes back as it was, never
    flagged, so ``exact`` holds (it used to flag those beyond 2^24 rounded)."""
    insp = gl.inspect(str(SHADERS / "capture_integers.frag"), "i", set={"u_i": value}, size=(1, 1))
    assert insp.encoding.exact and not insp.frame.flags.any()
    assert int(insp.values[0, 0, 0]) == value


@pytest.mark.parametrize("pattern", [0x00000001, 0x807FFFFF, 0x7F800000, 0x7FC00123])
def test_float32_flags_only_what_the_target_lost(gl, pattern):
    """float32 asks about subnormals, Inf and NaN; it flags one only if the target lost it (llvmpipe: none)."""
    insp = gl.inspect(BITS_SHADER, "f", set={"u_bits": pattern}, size=(1, 1))
    got, flag = insp.values[0, 0, 0], Flag(insp.frame.flags[0, 0, 0])
    want = np.array([pattern], np.uint32).view(F32)[0]
    lost = (got == 0) if want != 0 and np.isfinite(want) else (np.isinf(got) != np.isinf(want)) or \
        (np.isnan(got) != np.isnan(want))
    assert (flag != Flag.NONE) == bool(lost)
    if "llvmpipe" in insp.renderer:
        assert flag == Flag.NONE       # measured: RGBA32F keeps subnormals, Inf and NaN payloads


def test_packed_every_type_bit_exact(gl):
    """rgba8-packed brings back every capturable type exactly, mat4 (4 draws of 4 components) too."""
    for type_name, expected in _type_cases():
        insp = gl.inspect(str(SHADERS / "capture_types.frag"), f"t_{type_name}", set=T_SET, size=(1, 1),
                          encoding="rgba8-packed")
        assert insp.gtype.name == type_name
        np.testing.assert_array_equal(insp.values[0, 0], np.asarray(expected).reshape(-1), err_msg=type_name)


def test_flags_follow_the_sweep(gl):
    """Across a sweep, exactly the pixels below 0 are clamped-low and above 1 clamped-high; --at keeps them."""
    insp = gl.inspect(SWEEP, "v", vary={"t": ("-1", "2")}, size=(8, 2), encoding="rgba8")
    t = insp.input("t")[..., 0]
    want = np.where(t < 0, Flag.CLAMPED_LOW, np.where(t > 1, Flag.CLAMPED_HIGH, 0))
    assert 0 < np.count_nonzero(want) < want.size
    np.testing.assert_array_equal(insp.frame.flags[..., 0], want)
    some = gl.inspect(SWEEP, "v", vary={"t": ("-1", "2")}, size=(8, 2), encoding="rgba8", at=[(0, 0), (7, 1)])
    assert some.at(0, 0).flags.tolist() == [want[0, 0]] and some.at(7, 1).flags.tolist() == [want[1, 7]]




def test_json_pixels_carry_flags(gl):
    """--json: flags per pixel (empty where the promise held), step and range, flag counts in stats."""
    at = [a for x in range(4) for a in ("--at", f"{x},0")]
    out = json.loads(run("inspect", "v", "--shader", SWEEP, "--vary", "t=-1:2", "--size", "4x1",
                         "--encoding", "rgba8", "--json", *at).stdout)
    t = -1 + 3 * (np.arange(4) + 0.5) / 4                      # -0.625, 0.125, 0.875, 1.625
    want = [["clamped-low"] if x < 0 else ["clamped-high"] if x > 1 else [] for x in t]
    assert [p["flags"] for p in out["pixels"]] == want
    assert [p["component_flags"] for p in out["pixels"]] == [[f] for f in want]
    assert out["step"] == {"absolute": 1 / 255, "relative": None} and out["range"] == [0.0, 1.0]
    assert out["stats"]["components"][0]["flags"] == {"clamped-low": 1, "clamped-high": 1}
    assert out["stats"]["flagged"] == 2


def test_table_says_clamped_not_the_number(gl):
    """The terminal shows a clamped value as clamped-high with its bound, never as a bare 1.0."""
    out = run("inspect", "v", "--shader", SWEEP, "--set", "t=1.5", "--size", "1x1", "--encoding", "rgba8").stdout
    row = next(line for line in out.splitlines() if line.split()[:3] == ["0", "0", "ok"])
    assert "clamped-high (> 1.0)" in row
    assert "0 to 1 in 255 steps" in out


@pytest.mark.parametrize("args, needle", [
    (["--encoding", "rgba8", "--range", "2:1"], "need LO < HI"),
    (["--encoding", "rgba8", "--range", "x"], "expected LO:HI"),
    (["--encoding", "half", "--range", "0:2"], "applies to --encoding rgba8 only"),
])
def test_bad_range_is_one_line(gl, args, needle):
    """A bad --range exits 2 with one line, no traceback."""
    err = run("inspect", "v", "--shader", SWEEP, *args, code=2).stderr
    assert err.startswith("error: ") and needle in err.splitlines()[0] and "Traceback" not in err


def test_integers_through_the_lossy_encodings(gl):
    """An ivec3 (6, -8, 200) through rgba8 0:10: 6 within half a step (rounded back to 6), -8 clamped-low,
    200 clamped-high; a uint 70000 through half: saturated."""
    types = str(SHADERS / "capture_types.frag")
    insp = gl.inspect(types, "t_ivec3", set=T_SET, size=(1, 1), encoding="rgba8", range=(0, 10))
    want = np.asarray(dict(_type_cases())["ivec3"])
    assert insp.values[0, 0, 0] == want[0]
    assert [Flag(f) for f in insp.frame.flags[0, 0]] == [Flag.NONE, Flag.CLAMPED_LOW, Flag.CLAMPED_HIGH]
    big = gl.inspect(str(SHADERS / "capture_integers.frag"), "u", set={"u_u": 70000}, size=(1, 1), encoding="half")
    assert Flag(big.frame.flags[0, 0, 0]) == Flag.SATURATED
