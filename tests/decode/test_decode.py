"""Tests for shaderdbg.decode: type codes shared with capture.glsl, encodings, frame states and masks."""

from __future__ import annotations

import re

import numpy as np
import pytest

from shaderdbg import resources
from shaderdbg.decode.encodings import ENCODINGS, encoding
from shaderdbg.decode.frame import decode_frame
from shaderdbg.errors import BadValue
from shaderdbg.types import GLSL_TYPES, State, glsl_type, type_by_code

F32, BITS = ENCODINGS["float32"], ENCODINGS["bits"]

_OVERLOAD = re.compile(r"void\s+_sdbg_capture\s*\(\s*(\w+)\s+\w+\s*\)\s*\{(.*?)\}\s*$", re.M)
_CODE = re.compile(r"_sdbg_(?:store|column)\s*\(\s*(\d+)u\b")


def glsl_codes() -> dict[str, list[int]]:
    """capture.glsl's `_sdbg_capture(TYPE v)` overloads -> the type codes each body records."""
    text = resources.glsl("capture")
    found: dict[str, list[int]] = {}
    for type_name, body in _OVERLOAD.findall(text):
        assert type_name not in found, f"two overloads for {type_name}"
        found[type_name] = [int(c) for c in _CODE.findall(body)]
    return found


def glsl_kind_ranges() -> dict[int, tuple[int, int]]:
    """capture.glsl's `_sdbg_kind()`: kind number -> (first, last) type code."""
    text = resources.glsl("capture")
    body = re.search(r"uint\s+_sdbg_kind\s*\(\s*\)\s*\{(.*?)\n\}", text, re.S).group(1)
    ranges = re.findall(r"_sdbg_type\s*>=\s*(\d+)u\s*&&\s*_sdbg_type\s*<=\s*(\d+)u\s*\)\s*return\s+(\d+)u", body)
    return {int(k): (int(a), int(b)) for a, b, k in ranges}


# -- types ----------------------------------------------------------------------------------

def test_capture_glsl_has_one_overload_per_type():
    """capture.glsl overloads _sdbg_capture for exactly the types in GLSL_TYPES."""
    assert sorted(glsl_codes()) == sorted(t.name for t in GLSL_TYPES)


@pytest.mark.parametrize("gtype", GLSL_TYPES, ids=lambda t: t.name)
def test_type_code_matches_capture_glsl(gtype):
    """The code the GLSL overload records is GlslType.code, so the two halves can't drift."""
    codes = glsl_codes()[gtype.name]
    assert codes and set(codes) == {gtype.code}


@pytest.mark.parametrize("gtype", GLSL_TYPES, ids=lambda t: t.name)
def test_kind_ranges_match_capture_glsl(gtype):
    """_sdbg_kind() in the GLSL reads each type code as the type's kind (0 float, 1 int, 2 uint, 3 bool)."""
    ranges = glsl_kind_ranges()
    kind = next((k for k, (a, b) in ranges.items() if a <= gtype.code <= b), 0)
    assert kind == ["float", "int", "uint", "bool"].index(gtype.kind)


def test_codes_are_dense_and_round_trip():
    """Codes run 1..N with no gaps; type_by_code inverts them and rejects 0 and N+1."""
    assert [t.code for t in GLSL_TYPES] == list(range(1, len(GLSL_TYPES) + 1))
    assert all(type_by_code(t.code) is t for t in GLSL_TYPES)
    assert type_by_code(0) is None and type_by_code(len(GLSL_TYPES) + 1) is None


@pytest.mark.parametrize("name, kind, columns, rows", [
    ("float", "float", 1, 1), ("vec3", "float", 1, 3), ("ivec2", "int", 1, 2), ("uvec4", "uint", 1, 4),
    ("bvec3", "bool", 1, 3), ("mat2x3", "float", 2, 3), ("mat4", "float", 4, 4), ("mat3x3", "float", 3, 3),
])
def test_glsl_type_shapes(name, kind, columns, rows):
    """Names map to kind and shape; matNxM has N columns of M rows; matNxN is matN."""
    t = glsl_type(name)
    assert (t.kind, t.columns, t.rows, t.components) == (kind, columns, rows, columns * rows)


def test_unknown_type_name():
    """Structs and samplers are no capturable type."""
    assert glsl_type("sampler2D") is None and glsl_type("Light") is None


def test_component_names():
    """Vectors name x..w, matrices [col][row] column-major, scalars nothing."""
    assert glsl_type("vec3").component_names() == ["x", "y", "z"]
    assert glsl_type("mat2x3").component_names() == ["[0][0]", "[0][1]", "[0][2]", "[1][0]", "[1][1]", "[1][2]"]
    assert glsl_type("int").component_names() == [""]


def test_unknown_encoding():
    """An unknown encoding name is BadValue listing the known ones."""
    with pytest.raises(BadValue, match="float32"):
        encoding("rgba9")
    assert encoding("bits") is BITS


# -- Encoding.decode ------------------------------------------------------------------------

def targets(*pixels, dtype):
    """A (1, len, 16) raw array whose first components are the given values per pixel."""
    raw = np.zeros((1, len(pixels), 16), dtype)
    for i, values in enumerate(pixels):
        raw[0, i, : len(values)] = values
    return raw


def test_float32_floats_are_themselves():
    """float32: float values pass through, bits are their IEEE patterns, extra components dropped."""
    raw = targets([1.5, -0.0, np.inf, 7.0], dtype=np.float32)
    values, bits = F32.decode(raw, glsl_type("vec3"))
    assert values.shape == (1, 1, 3) and values.dtype == np.float32
    assert values[0, 0].tolist() == [1.5, 0.0, np.inf]
    assert bits[0, 0].tolist() == [0x3FC00000, 0x80000000, 0x7F800000]


@pytest.mark.parametrize("type_, floats, values, bits", [
    ("ivec2", [65535.0, 65533.0, 256.0, 0.0], [-3, 16777216], [0xFFFFFFFD, 0x01000000]),
    ("uint", [61035.0, 10240.0], [4000000000], [4000000000]),
    ("int", [32767.0, 65535.0], [2147483647], [0x7FFFFFFF]),
    ("bvec3", [1.0, 0.0, 1.0], [True, False, True], [1, 0, 1]),
])
def test_float32_integer_kinds_from_float_targets(type_, floats, values, bits):
    """float32: ints and uints come as two exact floats each, their high and low 16 bits; bools as 0/1.
    They come back in their own dtype, exact over the whole range."""
    t = glsl_type(type_)
    got, got_bits = F32.decode(targets(floats, dtype=np.float32), t)
    assert got.dtype == {"int": np.int32, "uint": np.uint32, "bool": np.bool_}[t.kind]
    assert got[0, 0].tolist() == values
    assert got_bits.dtype == np.uint32 and got_bits[0, 0].tolist() == bits
    assert F32.texels(t) == 1 and F32.texels(glsl_type("ivec4")) == 2 and F32.texels(glsl_type("vec4")) == 1


def test_bits_keeps_nan_payload_and_negative_zero():
    """bits: raw patterns come back untouched; values are the same bits read as float."""
    patterns = [0x7FC00001, 0xFFA00000, 0x80000000, 0x00000001]     # quiet NaN+payload, signalling NaN, -0.0, denormal
    values, bits = BITS.decode(targets(patterns, dtype=np.uint32), glsl_type("vec4"))
    assert bits[0, 0].tolist() == patterns
    assert values.dtype == np.float32
    assert values[0, 0].view(np.uint32).tolist() == patterns
    assert np.isnan(values[0, 0, :2]).all() and np.signbit(values[0, 0, 2])


@pytest.mark.parametrize("type_, patterns, values", [
    ("ivec2", [0xFFFFFFFF, 0x80000000], [-1, -2147483648]),
    ("uvec2", [0xFFFFFFFF, 5], [4294967295, 5]),
    ("bvec2", [1, 0], [True, False]),
    ("mat2", [0x3F800000, 0, 0, 0x40000000], [1.0, 0.0, 0.0, 2.0]),
])
def test_bits_integer_kinds_and_matrices(type_, patterns, values):
    """bits: ints are two's complement, uints as they are, bools nonzero, matrices all their columns."""
    got, bits = BITS.decode(targets(patterns, dtype=np.uint32), glsl_type(type_))
    assert got[0, 0].tolist() == values
    assert bits[0, 0].tolist() == patterns


def test_decode_keeps_pixel_layout():
    """Each pixel decodes on its own: (H, W, C) with pixels in place."""
    raw = np.zeros((2, 3, 16), np.float32)
    raw[..., 0] = np.arange(6).reshape(2, 3)
    values, _ = F32.decode(raw, glsl_type("float"))
    assert values.shape == (2, 3, 1)
    assert values[..., 0].tolist() == [[0, 1, 2], [3, 4, 5]]


# -- decode_frame ---------------------------------------------------------------------------

def meta_of(states, hits=None, captured=None, code=1):
    states = np.asarray(states, np.uint32)
    meta = np.zeros(states.shape + (4,), np.uint32)
    meta[..., 0] = states
    meta[..., 1] = code
    meta[..., 2] = 1 if hits is None else hits
    meta[..., 3] = (states != State.UNREACHED) if captured is None else captured
    return meta


def test_frame_states_hits_and_captured():
    """States, hit counts and the captured mask come straight from the meta target."""
    meta = meta_of([[State.OK, State.DISCARDED, State.UNREACHED]], hits=[[3, 1, 0]])
    raw = targets([0.5], [0.25], [9.0], dtype=np.float32)
    frame = decode_frame(meta, raw, F32, glsl_type("float"))
    assert frame.states.tolist() == [[0, 1, 2]]
    assert frame.hits.tolist() == [[3, 1, 0]]
    assert frame.captured.tolist() == [[True, True, False]]
    assert frame.gtype == glsl_type("float")


def test_uncaptured_float_pixels_are_nan():
    """A float pixel with no capture reads NaN; captured ones keep their value, discarded ones too."""
    meta = meta_of([[State.OK, State.DISCARDED, State.UNREACHED]])
    raw = targets([0.5, 1.0], [0.25, 2.0], [9.0, 9.0], dtype=np.float32)
    frame = decode_frame(meta, raw, F32, glsl_type("vec2"))
    assert frame.values[0, 0].tolist() == [0.5, 1.0]
    assert frame.values[0, 1].tolist() == [0.25, 2.0]
    assert np.isnan(frame.values[0, 2]).all()


def test_uncaptured_int_pixels_are_not_nan():
    """Integer kinds have no NaN: an uncaptured int pixel keeps its decoded (zero) value and dtype."""
    meta = meta_of([[State.OK, State.UNREACHED]])
    frame = decode_frame(meta, targets([0.0, 7.0], [0.0, 0.0], dtype=np.float32), F32, glsl_type("int"))
    assert frame.values.dtype == np.int32
    assert frame.values[0, :, 0].tolist() == [7, 0]


def test_not_rendered_mask():
    """Pixels outside `rendered` are NOT_RENDERED, uncaptured, with no hits and NaN values."""
    meta = meta_of([[State.OK, State.OK], [State.DISCARDED, State.OK]], hits=[[2, 2], [2, 2]])
    raw = np.ones((2, 2, 16), np.float32)
    rendered = np.array([[True, False], [False, True]])
    frame = decode_frame(meta, raw, F32, glsl_type("float"), rendered)
    assert frame.states.tolist() == [[State.OK, State.NOT_RENDERED], [State.NOT_RENDERED, State.OK]]
    assert frame.captured.tolist() == rendered.tolist()
    assert frame.hits.tolist() == [[2, 0], [0, 2]]
    assert frame.values[..., 0][rendered].tolist() == [1.0, 1.0]
    assert np.isnan(frame.values[..., 0][~rendered]).all()


def test_frame_with_bits_encoding():
    """decode_frame passes the raw targets through the given encoding."""
    meta = meta_of([[State.OK]], code=glsl_type("uint").code)
    frame = decode_frame(meta, targets([0xDEADBEEF], dtype=np.uint32), BITS, glsl_type("uint"))
    assert frame.values.dtype == np.uint32 and frame.values[0, 0, 0] == 0xDEADBEEF
    assert frame.bits[0, 0, 0] == 0xDEADBEEF


def test_frame_without_type_is_empty():
    """No type (nothing reached the probe): zero components, states still decoded."""
    frame = decode_frame(meta_of([[State.UNREACHED, State.UNREACHED]], hits=0), None, F32, None)
    assert frame.values.shape == (1, 2, 0) and frame.gtype is None
    assert frame.states.tolist() == [[State.UNREACHED, State.UNREACHED]]


def test_frame_without_raw_targets():
    """A type but no value targets: zeros of the type's shape, NaN where uncaptured floats."""
    frame = decode_frame(meta_of([[State.OK, State.UNREACHED]]), None, F32, glsl_type("vec3"))
    assert frame.values.shape == (1, 2, 3)
    assert frame.values[0, 0].tolist() == [0.0, 0.0, 0.0]
    assert np.isnan(frame.values[0, 1]).all()
    assert frame.bits.dtype == np.uint32


def test_state_labels():
    """State labels are the words a report prints."""
    assert [s.label for s in State] == ["ok", "discarded", "unreached", "not rendered"]
