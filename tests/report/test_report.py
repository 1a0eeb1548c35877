"""Reports: statistics, JSON shape, value formatting, heatmaps of real inspections."""

from __future__ import annotations

import json

import numpy as np
from PIL import Image

from shaderdbg import State
from shaderdbg.report import data as report
from shaderdbg.types import glsl_type

BRANCHY = """#version 330 core
in float t;
out vec4 c;
void main() {
    float r = 1.0 / t;
    if (t > 0.75) discard;
    float after = r * 2.0;
    c = vec4(after);
}
"""


def test_stats_count_states_and_non_finite(gl, shader_file):
    """Statistics cover ok pixels only and count NaN, Inf, discarded and unreached pixels."""
    path = shader_file(BRANCHY)
    # t = (x + 0.5)/8 * 2 - 1 over 8 pixels: -0.875 … 0.875, never exactly 0
    r = gl.inspect(path, "after", vary={"t": ("-1", "1")}, size=(8, 1))
    s = report.stats(r)
    assert s["discarded"] == 1 and s["ok"] == 7 and s["unreached"] == 0
    expected = 2.0 / ((np.arange(7) + 0.5) / 8 * 2 - 1)
    assert np.isclose(s["components"][0]["max"], expected.max(), rtol=1e-6)
    z = gl.inspect(path, "r", set={"t": 0}, size=(2, 1))
    assert report.stats(z)["components"][0]["inf"] == 2


def test_json_is_valid_and_complete(gl, shader_file):
    """to_json has the documented keys, valid JSON for Inf, and null values where none was captured."""
    path = shader_file(BRANCHY)
    r = gl.inspect(path, "after", vary={"t": ("0", "1")}, size=(4, 1))
    doc = json.loads(json.dumps(report.to_json(r)))
    for key in ("variable", "type", "line", "hit", "encoding", "size", "inputs", "pixels", "stats"):
        assert key in doc
    last = doc["pixels"][-1]
    assert (last["x"], last["state"], last["value"]) == (3, "discarded", None)
    assert doc["inputs"]["t"] == {"from": [0.0], "to": [1.0], "along": "x"}


def test_format_value_reads_like_glsl():
    """Vectors in parentheses, matrices by columns, bools as words."""
    assert report.format_value(np.float32([0.5, 1, 0]), glsl_type("vec3")) == "(0.5, 1.0, 0.0)"
    m = np.float32([1, 2, 3, 4])  # mat2 columns (1, 2) and (3, 4)
    assert report.format_value(m, glsl_type("mat2")) == "[1.0, 2.0] [3.0, 4.0]"
    assert report.format_value(np.array([True, False]), glsl_type("bvec2")) == "(true, false)"
    assert report.format_value(None, glsl_type("float")) == "—"


def test_heatmap_of_an_inspection_marks_discarded_pixels(gl, shader_file, tmp_path):
    """write_heatmap draws discarded pixels chequered, apart from the ok ones."""
    path = shader_file(BRANCHY)
    r = gl.inspect(path, "r", vary={"t": ("0.5", "1")}, size=(8, 8))
    assert np.count_nonzero(r.states == State.DISCARDED) > 0
    out = report.write_heatmap(r, tmp_path / "h.png")
    with Image.open(out) as im:
        assert im.info["Software"] == "shaderdbg"
        pixels = np.asarray(im.convert("RGB"))
    assert (pixels == (192, 192, 192)).all(-1).any()   # the checker's grey


def test_default_pixels_are_corners_and_centre():
    """The default pixels cover the frame's corners and its centre, once each."""
    assert report.default_pixels((64, 32)) == [(0, 0), (63, 0), (32, 16), (0, 31), (63, 31)]
    assert report.default_pixels((1, 1)) == [(0, 0)]
