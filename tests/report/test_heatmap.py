"""Tests for shaderdbg.heatmap: layout, orientation, colours, labels and PNG output."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from shaderdbg.report import heatmap as hm
from shaderdbg.types import State

VIRIDIS_LO = (68, 1, 84)
VIRIDIS_HI = (253, 231, 37)
VIRIDIS_MID = (33, 145, 140)
MAGENTA = (255, 0, 255)
WHITE = (255, 255, 255)
BLACK = (0, 0, 0)
MID_GREY = (128, 128, 128)
DISCARD_GREY = (192, 192, 192)


def ramp(h=64, w=64, c=1):
    x = np.arange(w, dtype=np.float64)[None, :, None]
    return np.broadcast_to(x + np.zeros((h, 1, c)), (h, w, c)).copy()


def ok(h=64, w=64):
    return np.zeros((h, w), dtype=np.int64)


def block(img, box, scale, h, gx, gy):
    """Image pixels (s, s, 3) showing GL pixel (gx, gy) of a frame h rows tall."""
    a = np.asarray(img)
    left, top = box[0], box[1]
    row = top + (h - 1 - gy) * scale
    col = left + gx * scale
    return a[row:row + scale, col:col + scale]


def colours(arr):
    return {tuple(int(v) for v in p) for p in arr.reshape(-1, 3)}


def outside_panels(img):
    """Mask of image pixels not inside any panel box."""
    mask = np.ones((img.height, img.width), dtype=bool)
    for l, t, r, b in img.info["panels"]:
        mask[t:b, l:r] = False
    return mask


def solid_squares(img, rgb, mask, k=6):
    """How many k x k squares of exactly rgb lie within mask (text anti-aliasing never forms one)."""
    a = np.asarray(img)
    hit = (np.all(a == np.array(rgb, dtype=np.uint8), axis=-1) & mask).astype(np.int64)
    c = np.pad(hit.cumsum(0).cumsum(1), ((1, 0), (1, 0)))
    sums = c[k:, k:] - c[:-k, k:] - c[k:, :-k] + c[:-k, :-k]
    return int(np.count_nonzero(sums == k * k))


# --- size and layout -------------------------------------------------------------------------

@pytest.mark.parametrize(
    "h, w, scale, expect_s",
    [(64, 64, None, 4), (16, 16, None, 16), (64, 64, 2, 2), (512, 512, None, 1),
     (600, 40, None, 1), (100, 300, None, 1), (64, 100, None, 3)],
)
def test_scale_rules(h, w, scale, expect_s):
    img = hm.heatmap(ramp(h, w), ok(h, w), scale=scale)
    assert img.info["scale"] == expect_s
    (l, t, r, b), = img.info["panels"]
    assert (r - l, b - t) == (w * expect_s, h * expect_s)
    assert img.width > r and img.height > b
    if scale is None and max(h, w) < 512:
        assert r - l >= 256


def test_grid_at_most_four_per_row():
    imgs = {c: hm.heatmap(ramp(32, 32, c), ok(32, 32), component_names=[f"c{k}" for k in range(c)])
            for c in (1, 4, 5, 9)}
    for c, img in imgs.items():
        boxes = img.info["panels"]
        assert len(boxes) == c
        assert len({b[0] for b in boxes}) == min(c, 4)
        assert len({b[1] for b in boxes}) == -(-c // 4)
        # Row-major: the fifth panel starts a new row under the first.
        if c > 4:
            assert boxes[4][0] == boxes[0][0] and boxes[4][1] > boxes[0][1]
    assert imgs[5].width == imgs[4].width and imgs[5].height > imgs[4].height
    assert imgs[4].width > 3 * imgs[1].width
    assert imgs[9].height > imgs[5].height


def test_scalar_2d_values_accepted():
    img = hm.heatmap(ramp(8, 8)[..., 0], ok(8, 8))
    assert len(img.info["panels"]) == 1


# --- orientation -----------------------------------------------------------------------------

def test_gl_origin_is_bottom_left_of_panel():
    h, w = 20, 30
    v = np.zeros((h, w, 1))
    v[0, 0, 0] = 1.0  # GL pixel (0, 0): the frame's bottom-left
    v[h - 1, w - 1, 0] = 0.5
    img = hm.heatmap(v, ok(h, w))
    s = img.info["scale"]
    (l, t, r, b), = img.info["panels"]
    a = np.asarray(img)
    assert colours(a[b - s:b, l:l + s]) == {VIRIDIS_HI}          # bottom-left corner of the panel
    assert colours(a[t:t + s, l:l + s]) == {VIRIDIS_LO}          # top-left is GL (0, h-1)
    assert colours(a[t:t + s, r - s:r]) == {tuple(int(x) for x in hm.colormap(np.array(0.5)))}
    assert colours(block(img, (l, t), s, h, 0, 0)) == {VIRIDIS_HI}


# --- colours ---------------------------------------------------------------------------------

def test_special_pixels_get_fixed_colours():
    h, w = 16, 16
    v = ramp(h, w)
    st = ok(h, w)
    v[1, 1, 0] = np.nan
    v[2, 2, 0] = np.inf
    v[3, 3, 0] = -np.inf
    st[4, 4] = State.UNREACHED
    v[4, 4, 0] = np.nan  # the state wins over whatever value the slot holds
    st[5, 5] = State.NOT_RENDERED
    v[5, 5, 0] = np.inf
    img = hm.heatmap(v, st)
    s = img.info["scale"]
    box = img.info["panels"][0]
    expected = {(1, 1): MAGENTA, (2, 2): WHITE, (3, 3): BLACK, (4, 4): MID_GREY, (5, 5): (42, 48, 60)}
    for (gy, gx), rgb in expected.items():
        assert colours(block(img, box, s, h, gx, gy)) == {rgb}, (gx, gy)
    # An ordinary pixel next to them is a viridis colour, not any special one.
    plain = colours(block(img, box, s, h, 7, 6))
    assert len(plain) == 1 and plain.isdisjoint(expected.values())


def test_special_colours_cannot_be_read_as_viridis():
    curve = hm.colormap(np.linspace(0.0, 1.0, 2001)).astype(np.float64)
    for rgb in (hm.NAN_RGB, hm.POS_INF_RGB, hm.NEG_INF_RGB, hm.UNREACHED_RGB,
                hm.NOT_RENDERED_RGB, hm.DISCARD_GREY):
        assert np.min(np.linalg.norm(curve - np.array(rgb), axis=1)) > 40, rgb
    assert len({hm.NAN_RGB, hm.POS_INF_RGB, hm.NEG_INF_RGB, hm.UNREACHED_RGB,
                hm.NOT_RENDERED_RGB, hm.DISCARD_GREY}) == 6


def test_min_and_max_map_to_colormap_ends():
    h, w = 8, 10
    v = ramp(h, w) * 3.0 - 7.0
    st = ok(h, w)
    st[0, 5] = State.UNREACHED
    v[0, 5, 0] = 1e9        # values behind unreached / not-rendered pixels must not stretch the range
    st[1, 5] = State.NOT_RENDERED
    v[1, 5, 0] = -1e9
    v[2, 5, 0] = np.inf     # nor may non-finite values
    img = hm.heatmap(v, st)
    s = img.info["scale"]
    box = img.info["panels"][0]
    assert colours(block(img, box, s, h, 0, 3)) == {VIRIDIS_LO}
    assert colours(block(img, box, s, h, w - 1, 3)) == {VIRIDIS_HI}
    assert colours(block(img, box, s, h, 4, 3)).isdisjoint({VIRIDIS_LO, VIRIDIS_HI})


def test_colormap_ends_and_monotone_luminance():
    assert tuple(hm.colormap(np.array(0.0))) == VIRIDIS_LO
    assert tuple(hm.colormap(np.array(1.0))) == VIRIDIS_HI
    lum = hm.colormap(np.linspace(0, 1, 50)).astype(float) @ np.array([0.299, 0.587, 0.114])
    assert np.all(np.diff(lum) > 0)


def test_discarded_pixels_are_checkered_over_their_value():
    h, w = 8, 8
    v = ramp(h, w)
    st = ok(h, w)
    st[2, 0] = State.DISCARDED     # holds the minimum, which still counts toward the range
    v[2, 0, 0] = -5.0
    st[3, 3] = State.DISCARDED
    v[3, 3, 0] = np.nan
    img = hm.heatmap(v, st)
    s = img.info["scale"]
    box = img.info["panels"][0]
    assert colours(block(img, box, s, h, 0, 2)) == {VIRIDIS_LO, DISCARD_GREY}
    assert colours(block(img, box, s, h, 3, 3)) == {MAGENTA, DISCARD_GREY}
    # The ok pixel at x=0 is no longer the minimum, so it is not the darkest colour.
    assert colours(block(img, box, s, h, 0, 5)) != {VIRIDIS_LO}


def test_a_pixel_discarded_before_any_capture_is_not_a_nan():
    """Discarded with nothing captured: checker on plain grey, never NaN's magenta (the NaN is a filler)."""
    h, w = 8, 8
    v = ramp(h, w)
    st = ok(h, w)
    st[3, 3] = st[4, 4] = State.DISCARDED
    v[3, 3, 0] = v[4, 4, 0] = np.nan
    captured = np.ones((h, w), dtype=bool)
    captured[3, 3] = False                      # (4, 4) captured a real NaN before it was discarded
    img = hm.heatmap(v, st, captured=captured)
    s, box = img.info["scale"], img.info["panels"][0]
    assert colours(block(img, box, s, h, 3, 3)) == {hm.NO_VALUE_RGB, DISCARD_GREY}
    assert colours(block(img, box, s, h, 4, 4)) == {MAGENTA, DISCARD_GREY}
    outside = outside_panels(img)
    assert solid_squares(img, MAGENTA, outside) > 0       # the legend's NaN swatch: the one real NaN


def test_inspect_image_of_discarded_fragments_shows_no_nan(gl, tmp_path):
    """texture_discard swept over its uv: the discarded corners and hole are drawn without NaN magenta."""
    from click.testing import CliRunner

    from shaderdbg.cli import cli
    path = tmp_path / "d.png"
    result = CliRunner().invoke(cli, ["inspect", "texel", "--shader", "texture_discard", "--vary", "v_uv.x=0:1",
                                      "--vary-y", "v_uv.y=0:1", "--size", "16x16", "--image", str(path)],
                                catch_exceptions=False)
    assert result.exit_code == 0, result.stderr
    assert "discarded" in result.stdout and " NaN " in result.stdout
    img = Image.open(path).convert("RGB")
    assert not np.all(np.asarray(img) == np.array(MAGENTA, np.uint8), axis=-1).any()
    assert solid_squares(img, hm.NO_VALUE_RGB, np.ones((img.height, img.width), bool), k=2) > 0


def test_constant_frame_is_flat_with_flat_bar():
    h, w = 16, 16
    img = hm.heatmap(np.full((h, w, 1), 3.25), ok(h, w))
    l, t, r, b = img.info["panels"][0]
    a = np.asarray(img)
    assert colours(a[t:b, l:r]) == {VIRIDIS_MID}
    bar_x = r + hm.BAR_GAP + hm.BAR_W // 2
    assert tuple(a[t + 1, bar_x]) == tuple(a[b - 2, bar_x]) == VIRIDIS_MID
    # Contrast: a ramp's bar runs from the maximum at the top to the minimum at the bottom.
    img2 = hm.heatmap(ramp(h, w), ok(h, w))
    a2 = np.asarray(img2)
    l, t, r, b = img2.info["panels"][0]
    bar_x = r + hm.BAR_GAP + hm.BAR_W // 2
    assert tuple(a2[t, bar_x]) == VIRIDIS_HI and tuple(a2[b - 1, bar_x]) == VIRIDIS_LO


def test_no_finite_values_panel():
    h, w = 4, 4
    v = np.full((h, w, 1), np.nan)
    img = hm.heatmap(v, ok(h, w))
    l, t, r, b = img.info["panels"][0]
    assert colours(np.asarray(img)[t:b, l:r]) == {MAGENTA}


# --- labels ----------------------------------------------------------------------------------

def test_tick_labels_tell_the_truth():
    assert hm._tick_labels(0.0, 1.0) == ["1", "0.5", "0"]
    assert hm._tick_labels(-2.0, 1234567.0) == [f"{1234567.0:.6g}", f"{617282.5:.6g}", "-2"]
    lo, hi = 1.0, 1.0 + 1e-7
    labels = hm._tick_labels(lo, hi)
    assert len(set(labels)) == 3                   # 6 digits alone would print "1" three times
    assert abs(float(labels[0]) - hi) < 1e-9 and float(labels[2]) == lo
    big = hm._tick_labels(-1e308, 1e308)
    assert float(big[1]) == 0.0 and "inf" not in "".join(big)


def test_extreme_finite_range_still_maps_to_ends():
    v = np.array([[[-1.7e308], [1.7e308]]])
    img = hm.heatmap(v, ok(1, 2))
    s = img.info["scale"]
    box = img.info["panels"][0]
    assert colours(block(img, box, s, 1, 0, 0)) == {VIRIDIS_LO}
    assert colours(block(img, box, s, 1, 1, 0)) == {VIRIDIS_HI}


def test_default_component_names():
    assert hm.default_component_names(1) == ["x"]
    assert hm.default_component_names(3) == ["x", "y", "z"]
    assert hm.default_component_names(4) == ["x", "y", "z", "w"]
    assert hm.default_component_names(9) == [
        "[0][0]", "[0][1]", "[0][2]", "[1][0]", "[1][1]", "[1][2]", "[2][0]", "[2][1]", "[2][2]"]
    names16 = hm.default_component_names(16)
    assert names16[1] == "[0][1]" and names16[4] == "[1][0]" and names16[-1] == "[3][3]"
    assert hm.default_component_names(6) == ["[0][0]", "[0][1]", "[0][2]", "[1][0]", "[1][1]", "[1][2]"]
    assert hm.default_component_names(5) == ["[0]", "[1]", "[2]", "[3]", "[4]"]


def test_mat3_gives_nine_labelled_panels_laid_out_as_a_matrix():
    h, w = 16, 16
    img = hm.heatmap(ramp(h, w, 9), ok(h, w), title="m")
    boxes = img.info["panels"]
    assert len(boxes) == 9
    lefts = sorted({b[0] for b in boxes})
    tops = sorted({b[1] for b in boxes})
    assert len(lefts) == 3 and len(tops) == 3
    # Component k is m[k // 3][k % 3]: column k // 3 of the grid, row k % 3.
    for k, (l, t, _, _) in enumerate(boxes):
        assert (lefts.index(l), tops.index(t)) == (k // 3, k % 3)
    a = np.asarray(img).astype(int)
    strips = []
    for l, t, r, _ in boxes:
        strip = a[t - 20:t - 2, l:l + 60]
        assert np.any(strip.sum(axis=-1) < 200), "label text missing above a panel"
        strips.append(strip)
    # The nine labels are different text, so their pixels differ.
    assert len({s.tobytes() for s in strips}) == 9


def test_legend_lists_only_what_occurs():
    h, w = 16, 16
    plain = hm.heatmap(ramp(h, w), ok(h, w))
    outside = outside_panels(plain)
    for rgb in (MAGENTA, WHITE, MID_GREY, (42, 48, 60)):
        assert solid_squares(plain, rgb, outside) == 0
    v = ramp(h, w)
    st = ok(h, w)
    v[0, 0, 0] = np.nan
    st[1, 1] = State.NOT_RENDERED
    busy = hm.heatmap(v, st)
    outside = outside_panels(busy)
    assert solid_squares(busy, MAGENTA, outside) > 0
    assert solid_squares(busy, (42, 48, 60), outside) > 0
    assert solid_squares(busy, MID_GREY, outside) == 0   # nothing unreached, so no swatch
    assert solid_squares(busy, WHITE, outside) == 0
    assert busy.height > plain.height


# --- errors and output -----------------------------------------------------------------------

def test_bad_inputs_raise():
    with pytest.raises(ValueError):
        hm.heatmap(ramp(4, 4), ok(4, 5))
    with pytest.raises(ValueError):
        hm.heatmap(ramp(4, 4, 3), ok(4, 4), component_names=["a", "b"])
    st = ok(4, 4)
    st[0, 0] = 7
    with pytest.raises(ValueError):
        hm.heatmap(ramp(4, 4), st)
    with pytest.raises(ValueError):
        hm.heatmap(ramp(4, 4), ok(4, 4), scale=0)


def test_save_heatmap_writes_png(tmp_path):
    v = ramp(12, 12, 3)
    v[0, 0, 1] = np.nan
    target = tmp_path / "deep" / "er" / "probe.png"
    out = hm.save_heatmap(target, v, ok(12, 12), title="saved", scale=3)
    assert out == target and target.is_file()
    with Image.open(out) as back:
        assert back.format == "PNG"
        back.load()
        expected = hm.heatmap(v, ok(12, 12), title="saved", scale=3)
        assert back.size == expected.size
        assert np.array_equal(np.asarray(back.convert("RGB")), np.asarray(expected))


def test_a_colour_is_drawn_as_the_colour_itself_striped_where_clamped():
    """vec3 (0.2, 0.4, 0.6) is that colour; (1.5, 0.5, -1) is drawn (1, 0.5, 0), striped, and counted."""
    v = np.zeros((2, 2, 3))
    v[..., :] = (0.2, 0.4, 0.6)
    v[1, 1] = (1.5, 0.5, -1.0)
    img = hm.heatmap(v, ok(2, 2), colour=True)
    s = img.info["scale"]
    assert len(img.info["panels"]) == 4          # x, y, z, then the colour
    box = img.info["panels"][3]
    assert colours(block(img, box, s, 2, 0, 0)) == {(51, 102, 153)}
    clamped = colours(block(img, box, s, 2, 1, 1))
    assert clamped == {(255, 128, 0), hm.STRIPE_LIGHT, hm.STRIPE_DARK}
    assert hm.heatmap(v[..., :2], ok(2, 2), colour=True).info["panels"].__len__() == 2   # a vec2 has none


def test_axes_say_what_was_swept(gl):
    """The swept inputs and their ranges label x and y, a vector by the component that changes."""
    from shaderdbg.report.axes import axis_labels
    insp = gl.inspect("blinn_phong", "diffuse", size=(8, 8))
    assert axis_labels(insp) == ("x: v_normal.x -1.0 to 1.0", "y: v_position.y -1.0 to 1.0")
    held = gl.inspect("blinn_phong", "diffuse", size=(8, 8), set={"v_normal": "0,0,1", "v_position": "0,0,0"})
    assert axis_labels(held) == (None, None)
    plain = hm.heatmap(ramp(8, 8), ok(8, 8))
    labelled = hm.heatmap(ramp(8, 8), ok(8, 8), axes=axis_labels(insp))
    assert labelled.height > plain.height and labelled.width > plain.width


def test_categories_replace_the_colour_bar():
    """Yes/no data: two colours and a legend, no viridis anywhere in the image."""
    v = np.zeros((4, 4))
    v[1:3, 1:3] = 1.0
    cats = {0.0: ("no", (10, 20, 30)), 1.0: ("yes", (200, 100, 0))}
    img = hm.heatmap(v, ok(4, 4), categories=cats)
    s, box = img.info["scale"], img.info["panels"][0]
    assert colours(block(img, box, s, 4, 0, 0)) == {(10, 20, 30)}
    assert colours(block(img, box, s, 4, 1, 1)) == {(200, 100, 0)}
    assert solid_squares(img, VIRIDIS_HI, np.ones((img.height, img.width), bool), k=3) == 0


def test_the_hazard_map_is_categorical(gl, tmp_path):
    """hazards --image: fired / did not fire in their two colours, no colour bar."""
    from shaderdbg.report.hazards import FIRED
    from tests.conftest import run_cli
    path = tmp_path / "h.png"
    run_cli("hazards", "--set", "v_normal=0,0,0", "--vary", "v_position=-1,0,0:1,0,0", "--size", "8x8",
            "--image", str(path))
    img = Image.open(path).convert("RGB")
    everywhere = np.ones((img.height, img.width), bool)
    assert solid_squares(img, FIRED[1.0][1], everywhere) > 0
    assert solid_squares(img, VIRIDIS_HI, everywhere, k=3) == 0 and solid_squares(img, VIRIDIS_LO, everywhere, k=3) == 0
