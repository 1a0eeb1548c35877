"""Tests for shaderdbg.scene: option parsing, values, sweeps, resolving a spec against a shader, images."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from shaderdbg.errors import BadValue, NotCapturable, UnknownVariable, UsageError
from shaderdbg.scene import spec as sc
from shaderdbg.scene.spec import SceneSpec, resolve
from shaderdbg.syntax.tree import parse
from shaderdbg.types import glsl_type

SRC = """\
#version 330 core
struct Light { vec3 color; float k; };
uniform Light u_lights[2];
uniform float u_w[3];
uniform float u_k = 2.0;
uniform bool u_on;
uniform mat3 u_m;
uniform sampler2D u_tex;
uniform samplerCube u_cube;
in vec3 v_n;
in vec2 v_uv;
flat in int v_id;
flat in uint v_mask;
out vec4 o;
void main() { o = vec4(v_n, u_k); }
"""


@pytest.fixture(scope="module")
def info():
    return parse(SRC)


# -- option parsing -------------------------------------------------------------------------

@pytest.mark.parametrize("text, size", [("64x32", (64, 32)), (" 8 X 4 ", (8, 4)), ("1x4096", (1, 4096)),
                                        ("4096x4096", (4096, 4096))])
def test_parse_size_good(text, size):
    """WxH in either case of x, with spaces, up to 4096 on a side."""
    assert sc.parse_size(text) == size


@pytest.mark.parametrize("text, why", [("0x5", "1 to 4096"), ("5x0", "1 to 4096"), ("5000x1", "1 to 4096"),
                                       ("4097x1", "1 to 4096"), ("abc", "WxH"), ("3x", "WxH"),
                                       ("-1x5", "WxH"), ("2.5x2", "WxH")])
def test_parse_size_bad(text, why):
    """Zero, too big, or not WxH at all: BadValue saying which."""
    with pytest.raises(BadValue, match=why):
        sc.parse_size(text)


@pytest.mark.parametrize("text, pair", [("a=1", ("a", "1")), (" u_n = 0, 0, 1 ", ("u_n", "0, 0, 1")),
                                        ("u=a=b", ("u", "a=b"))])
def test_parse_assignment_good(text, pair):
    """NAME=VALUE splits at the first '=' and trims both sides."""
    assert sc.parse_assignment(text) == pair


@pytest.mark.parametrize("text", ["a", "=1", "a=", " = ", ""])
def test_parse_assignment_bad(text):
    """No '=' or an empty side is a BadValue naming the option."""
    with pytest.raises(BadValue, match="--vary"):
        sc.parse_assignment(text, option="--vary")


@pytest.mark.parametrize("text, pair", [("0:1", ("0", "1")), ("0,0,1 : 1,0,0", ("0,0,1", "1,0,0")),
                                        ((0.0, 2.0), (0.0, 2.0))])
def test_parse_sweep_good(text, pair):
    """A:B (with vector components) or a ready pair."""
    assert sc.parse_sweep("n", text) == pair


@pytest.mark.parametrize("text", ["0", "0:", ":1"])
def test_parse_sweep_bad(text):
    """A sweep needs both ends."""
    with pytest.raises(BadValue, match="A:B"):
        sc.parse_sweep("n", text)


def test_parse_point():
    """X,Y to ints; anything else is BadValue."""
    assert sc.parse_point(" 3 , 40 ") == (3, 40)
    with pytest.raises(BadValue):
        sc.parse_point("3")


# -- value_of -------------------------------------------------------------------------------

@pytest.mark.parametrize("text, type_, expected", [
    ("0.5", "float", [0.5]),
    ("1", "vec3", [1.0, 1.0, 1.0]),                                  # one number broadcasts
    ("0, 0, 1", "vec3", [0.0, 0.0, 1.0]),
    ("vec3(0, 0, 1)", "vec3", [0.0, 0.0, 1.0]),
    ([0, 0, 1], "vec3", [0.0, 0.0, 1.0]),
    (np.array([1.0, 2.0]), "vec2", [1.0, 2.0]),
    (2, "mat3", [2, 0, 0, 0, 2, 0, 0, 0, 2]),                        # one number: the diagonal
    ("3", "mat2x3", [3, 0, 0, 0, 3, 0]),                             # non-square: diagonal of 2 columns of 3
    ("1,2,3,4", "mat2", [1, 2, 3, 4]),                               # column-major, as given
    ([[1, 2, 3], [4, 5, 6]], "mat2x3", [1, 2, 3, 4, 5, 6]),
    ("-2", "int", [-2]),
    ("7", "ivec2", [7, 7]),
    ("3u", "uint", [3]),
    ("4.0", "uint", [4]),
    ("true", "bool", [True]),
    ("true,false,1", "bvec3", [True, False, True]),
    (False, "bool", [False]),
    ("0", "bool", [False]),
])
def test_value_of(text, type_, expected):
    """Values come back as (C,) arrays of the type's kind."""
    t = glsl_type(type_)
    got = sc.value_of(text, t, "x")
    assert got.dtype == {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": np.bool_}[t.kind]
    assert got.shape == (t.components,)
    assert got.tolist() == expected


@pytest.mark.parametrize("text, type_, why", [
    ("1,2,3", "mat2", r"mat2 takes 4 components \(column-major\), got 3"),
    ("1,2,3,4,5", "mat2x2", "got 5"),
    ("1,2", "vec3", "vec3 takes 3 components, got 2"),
    ("1.5", "int", "not an integer"),
    ("0.25", "ivec2", "not an integer"),
    ("inf", "int", "not an integer"),
    ("-1", "uint", "negative"),
    ("abc", "float", "not a number"),
    ("maybe", "bool", "not true or false"),
    ("0.5", "bool", "not true or false"),
    ("", "float", "got 0"),
])
def test_value_of_errors(text, type_, why):
    """Wrong counts, fractions for ints, negatives for uints and junk are BadValues saying why."""
    with pytest.raises(BadValue, match=why):
        sc.value_of(text, glsl_type(type_), "x")


# -- sweep ----------------------------------------------------------------------------------

def expected_ramp(a, b, n):
    """A + (B - A)(i + 0.5)/N, worked out one pixel at a time in float64."""
    return [[a[c] + (b[c] - a[c]) * (i + 0.5) / n for c in range(len(a))] for i in range(n)]


@pytest.mark.parametrize("a, b", [([0.0], [1.0]), ([0.1, -2.0], [0.7, 3.0])])
def test_sweep_along_x(a, b):
    """Along x, column i holds A + (B-A)(i+0.5)/W and every row is the same."""
    w, h = 5, 3
    got = sc.sweep(np.array(a, np.float32), np.array(b, np.float32), (w, h), along_x=True)
    assert got.shape == (h, w, len(a)) and got.dtype == np.float32
    a64, b64 = np.float32(a).astype(float), np.float32(b).astype(float)
    want = np.array(expected_ramp(a64, b64, w), np.float64).astype(np.float32)
    for row in range(h):
        np.testing.assert_array_equal(got[row], want)


def test_sweep_along_y():
    """Along y, row j (GL's bottom row first) holds A + (B-A)(j+0.5)/H and every column is the same."""
    w, h = 2, 4
    got = sc.sweep(np.array([0.0], np.float32), np.array([8.0], np.float32), (w, h), along_x=False)
    assert got.shape == (h, w, 1)
    np.testing.assert_array_equal(got[:, 0, 0], [1.0, 3.0, 5.0, 7.0])
    np.testing.assert_array_equal(got[:, 1, 0], got[:, 0, 0])


@pytest.mark.parametrize("a, b, dtype, expected", [
    (0, 10, np.int32, [1, 4, 6, 9]),        # 1.25, 3.75, 6.25, 8.75: nearest, not floor (1, 3, 6, 8)
    (-10, 0, np.int32, [-9, -6, -4, -1]),   # -8.75 -> -9: nearest, not truncation (-8)
    (0, 10, np.uint32, [1, 4, 6, 9]),
])
def test_int_sweeps_round_to_nearest(a, b, dtype, expected):
    """Integer sweeps round each pixel-centre value to the nearest integer and keep their dtype."""
    got = sc.sweep(np.array([a], dtype), np.array([b], dtype), (4, 1), along_x=True)
    assert got.dtype == dtype
    assert got[0, :, 0].tolist() == expected


def test_sweep_one_pixel_is_the_midpoint():
    """A single pixel sits at the centre of the range."""
    got = sc.sweep(np.array([2.0], np.float32), np.array([4.0], np.float32), (1, 1), along_x=True)
    assert got.tolist() == [[[3.0]]]


# -- resolve --------------------------------------------------------------------------------

def test_unknown_name_offers_matches(info):
    """A name that is no input or uniform: UnknownVariable with close matches."""
    with pytest.raises(UnknownVariable) as e:
        resolve(info, SceneSpec(set={"v_nn": "1"}))
    assert "v_n" in e.value.matches


def test_unknown_struct_field_in_set(info):
    """A misspelt struct field in a path is UnknownVariable too."""
    with pytest.raises(UnknownVariable):
        resolve(info, SceneSpec(set={"u_lights[0].colr": "1"}))


@pytest.mark.parametrize("spec", [
    SceneSpec(set={"v_n": "1"}, vary={"v_n": "0:1"}),
    SceneSpec(vary={"u_k": "0:1"}, vary_y={"u_k": "0:1"}),
    SceneSpec(set={"u_w": "1,2,3"}, vary={"u_w[1]": "0:1"}),   # the whole array and one element
])
def test_name_given_twice(info, spec):
    """One path given by two options is refused, naming both."""
    with pytest.raises(BadValue, match="given by both"):
        resolve(info, spec)


@pytest.mark.parametrize("table", ["vary", "vary_y"])
def test_sweeping_a_bool_is_refused(info, table):
    """Bools can only be held."""
    with pytest.raises(BadValue, match="bool"):
        resolve(info, SceneSpec(**{table: {"u_on": "0:1"}}))


def test_whole_array_set_expands_to_elements(info):
    """--set of a whole scalar array gives one held binding per element."""
    b = resolve(info, SceneSpec(set={"u_w": "1,2,3"})).bindings
    assert [(p, b[p].value.tolist(), b[p].how) for p in ("u_w[0]", "u_w[1]", "u_w[2]")] == [
        ("u_w[0]", [1.0], "held"), ("u_w[1]", [2.0], "held"), ("u_w[2]", [3.0], "held")]
    assert "u_w" not in b


def test_whole_array_set_wrong_count(info):
    """A whole-array value must fill every element."""
    with pytest.raises(BadValue, match="3 elements"):
        resolve(info, SceneSpec(set={"u_w": "1,2"}))


def test_whole_array_cannot_be_swept(info):
    """Sweeping an array needs an element."""
    with pytest.raises(NotCapturable):
        resolve(info, SceneSpec(vary={"u_w": "0:1"}))


def test_defaults(info):
    """Inputs not given are held at zero ("default"); uniforms keep the shader's value ("shader")."""
    b = resolve(info, SceneSpec()).bindings
    assert {p for p, x in b.items() if x.how == "default"} == {"v_n", "v_uv", "v_id", "v_mask"}
    assert all(x.how == ("default" if x.variable.storage == "in" else "shader") for x in b.values())
    assert {"u_k", "u_on", "u_m"} <= set(b)
    assert not any(p.startswith(("u_tex", "u_cube")) for p in b)
    assert b["v_n"].value.tolist() == [0.0, 0.0, 0.0] and b["v_n"].value.dtype == np.float32
    assert b["v_id"].value.dtype == np.int32 and b["v_mask"].value.dtype == np.uint32
    assert b["u_k"].value is None


def test_given_names_replace_defaults(info):
    """A held input and a field of a struct-array uniform are bound as given."""
    scene = resolve(info, SceneSpec(set={"v_n": "0,0,1", "u_lights[1].color": "1,0,0"}))
    b = scene.bindings
    assert (b["v_n"].how, b["v_n"].value.tolist()) == ("held", [0.0, 0.0, 1.0])
    assert b["u_lights[1].color"].gtype == glsl_type("vec3")
    assert b["u_lights[1].color"].value.tolist() == [1.0, 0.0, 0.0]
    assert "u_lights" not in b


def test_resolve_sweeps_x_and_y(info):
    """--vary sweeps along x, --vary-y along y, at the spec's size, with their ends recorded."""
    scene = resolve(info, SceneSpec(vary={"v_uv": "0,1:1,0"}, vary_y={"v_id": "0:4"}, size=(4, 2)))
    uv, vid = scene.bindings["v_uv"], scene.bindings["v_id"]
    assert (uv.how, vid.how) == ("vary-x", "vary-y")
    assert uv.value.shape == (2, 4, 2) and vid.value.shape == (2, 4, 1)
    np.testing.assert_array_equal(uv.value[1, :, 0], [0.125, 0.375, 0.625, 0.875])
    np.testing.assert_array_equal(uv.value[0, :, 1], [0.875, 0.625, 0.375, 0.125])
    assert vid.value[:, 3, 0].tolist() == [1, 3]
    assert [e.tolist() for e in uv.ends] == [[0.0, 1.0], [1.0, 0.0]]
    assert sorted(scene.swept_paths) == ["v_id", "v_uv"]


def test_per_pixel_broadcasts_held_values(info):
    """per_pixel gives (H, W, C) for held, swept and shader-default bindings alike."""
    scene = resolve(info, SceneSpec(set={"v_n": "0,0,1"}, size=(3, 2)))
    assert scene.per_pixel("v_n").shape == (2, 3, 3)
    assert scene.per_pixel("v_n")[1, 2].tolist() == [0.0, 0.0, 1.0]
    assert scene.per_pixel("u_k").shape == (2, 3, 1)


def test_setting_a_sampler_points_to_texture(info):
    """A sampler is not a value: --set on it says to use --texture."""
    with pytest.raises(BadValue, match="--texture"):
        resolve(info, SceneSpec(set={"u_tex": "1"}))


def test_textures_default_to_white(info):
    """Unbound sampler2Ds read one opaque white texel; other sampler kinds get none."""
    tex = resolve(info, SceneSpec()).textures
    assert set(tex) == {"u_tex"}
    desc, pixels = tex["u_tex"]
    assert "white" in desc
    assert pixels.shape == (1, 1, 4) and pixels.dtype == np.uint8
    assert pixels.ravel().tolist() == [255, 255, 255, 255]


@pytest.mark.parametrize("name", ["v_n", "u_k", "nope"])
def test_texture_on_a_non_sampler(info, tmp_path, name):
    """--texture on something that is no sampler is a usage error."""
    file = write_png(tmp_path)
    with pytest.raises(UsageError):
        resolve(info, SceneSpec(textures={name: file}))


def test_texture_on_a_cube_sampler(info, tmp_path):
    """Only sampler2D takes an image file."""
    with pytest.raises(BadValue, match="samplerCube"):
        resolve(info, SceneSpec(textures={"u_cube": write_png(tmp_path)}))


def test_texture_from_file(info, tmp_path):
    """A given image replaces the white default."""
    file = write_png(tmp_path)
    desc, pixels = resolve(info, SceneSpec(textures={"u_tex": file})).textures["u_tex"]
    assert desc == str(file) and pixels.shape == (2, 2, 4)


# -- images ---------------------------------------------------------------------------------

TOP = [(255, 0, 0, 255), (0, 255, 0, 255)]
BOTTOM = [(0, 0, 255, 255), (255, 255, 255, 128)]


def write_png(tmp_path):
    """A 2x2 RGBA PNG: red, green on the top row; blue, half-transparent white on the bottom."""
    im = Image.new("RGBA", (2, 2))
    im.putdata(TOP + BOTTOM)            # PIL's row 0 is the top of the image
    path = tmp_path / "t.png"
    im.save(path)
    return path


def test_load_image_flips_rows(tmp_path):
    """Row 0 of the loaded pixels is the image's bottom row, as GL stores textures."""
    pixels = sc.load_image(write_png(tmp_path))
    assert pixels.shape == (2, 2, 4) and pixels.dtype == np.uint8
    assert [tuple(p) for p in pixels[0]] == BOTTOM
    assert [tuple(p) for p in pixels[1]] == TOP


def test_load_image_converts_to_rgba(tmp_path):
    """An RGB file comes back with opaque alpha."""
    path = tmp_path / "rgb.png"
    Image.new("RGB", (1, 1), (10, 20, 30)).save(path)
    assert sc.load_image(path).tolist() == [[[10, 20, 30, 255]]]


@pytest.mark.parametrize("content", [None, b"not a png"])
def test_load_image_missing_or_unreadable(tmp_path, content):
    """A missing or corrupt file is BadValue."""
    path = tmp_path / "bad.png"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(BadValue):
        sc.load_image(path)
