"""Stability where methods fail: the value regimes through every encoding, and blinn_phong scenes that break its maths.

The expected value of each (encoding, regime) is worked out here from the encoding's
model (numpy); where llvmpipe's own choice is pinned (RGBA16F rounds toward zero,
RGBA32F keeps subnormals and NaN payloads) the test says it was measured and checks
the renderer.
"""

from __future__ import annotations

import json
import re

import numpy as np
import pytest
from click.testing import CliRunner

from shaderdbg import resources
from shaderdbg.cli import cli
from shaderdbg.measure import stability
from tests.decode.test_encodings import half_toward_zero, rgba8_model

F32 = np.float32
EXPECTED = np.array([p for _, p in stability.REGIMES], np.uint32).view(F32)


@pytest.fixture(scope="module")
def matrix(shaderdbg_inspector):
    return stability.encoding_matrix(shaderdbg_inspector)


def results(matrix, encoding: str):
    rows = [r for r in matrix if r.encoding == encoding]
    assert [r.regime for r in rows] == [name for name, _ in stability.REGIMES]
    return rows, np.array([r.got for r in rows], F32), [r.flags for r in rows]


def test_no_regime_breaks_a_promise_silently(matrix):
    """Every (encoding, regime) is exact, within its promise, or flagged: none is SILENT."""
    silent = [(r.encoding, r.regime, r.got) for r in matrix if r.verdict == "SILENT"]
    assert not silent
    assert {r.verdict for r in matrix} >= {"exact", "within promise", "flagged"}


@pytest.mark.parametrize("name", ["bits", "rgba8-packed"])
def test_bit_exact_encodings_keep_every_pattern(matrix, name):
    """bits and rgba8-packed bring back every regime's pattern: NaN payloads, -0, subnormals."""
    rows, got, flags = results(matrix, name)
    assert [r.got_bits for r in rows] == [p for _, p in stability.REGIMES]
    assert not any(flags)


def test_float32(matrix, shaderdbg_context):
    """float32: finite values and ±Inf exact; a NaN stays a NaN; on llvmpipe (measured) also every
    subnormal and the NaN payload, so nothing is flagged."""
    rows, got, flags = results(matrix, "float32")
    finite = ~np.isnan(EXPECTED)
    subnormal = finite & (EXPECTED != 0) & (np.abs(EXPECTED) < np.finfo(F32).tiny)
    normal = finite & ~subnormal
    np.testing.assert_array_equal(got[normal].view(np.uint32), EXPECTED[normal].view(np.uint32))
    assert np.isnan(got[~finite]).all()
    if "llvmpipe" in shaderdbg_context.info["GL_RENDERER"]:
        assert [r.got_bits for r in rows] == [p for _, p in stability.REGIMES]
        assert not any(flags)
    else:   # a target may flush a subnormal: then it must say so
        assert all((flags[i] == ["flushed"]) == (got[i] == 0) for i in np.flatnonzero(subnormal))


def test_half(matrix, shaderdbg_context):
    """half: beyond ±65504 flagged saturated; a nonzero that comes back 0 flagged flushed; -0, ±Inf, NaN kept;
    on llvmpipe every value rounded toward zero (measured)."""
    rows, got, flags = results(matrix, "half")
    finite = np.isfinite(EXPECTED)
    with np.errstate(invalid="ignore"):
        beyond = finite & (np.abs(EXPECTED) > 65504)
        flushed = finite & (EXPECTED != 0) & (got == 0)
    want = [["saturated"] if b else ["flushed"] if f else [] for b, f in zip(beyond, flushed)]
    assert flags == want
    assert flushed[[i for i, (n, _) in enumerate(stability.REGIMES) if n == "1e-30"]].all()
    assert np.isnan(got[np.isnan(EXPECTED)]).all()
    np.testing.assert_array_equal(got[np.isinf(EXPECTED)], EXPECTED[np.isinf(EXPECTED)])
    if "llvmpipe" in shaderdbg_context.info["GL_RENDERER"]:
        np.testing.assert_array_equal(got[finite], half_toward_zero(EXPECTED[finite]))


def test_rgba8(matrix):
    """rgba8 (0:1): 1.2 and beyond clamped-high, negatives clamped-low, NaN nan-lost, ±Inf inf-lost;
    everything else within half a step, tiny values and -0 coming back 0 unflagged."""
    rows, got, flags = results(matrix, "rgba8")
    np.testing.assert_array_equal(got, rgba8_model(EXPECTED))
    with np.errstate(invalid="ignore"):
        want = [["nan-lost"] if np.isnan(v) else ["inf-lost"] if np.isinf(v) else ["clamped-low"] if v < 0
                else ["clamped-high"] if v > 1 else [] for v in EXPECTED]
    assert flags == want
    assert flags[[n for n, _ in stability.REGIMES].index("1.2 (above 1)")] == ["clamped-high"]


# -- blinn_phong scenes ----------------------------------------------------------------

@pytest.fixture(scope="module")
def scenes(shaderdbg_inspector):
    return {r.scene.name: r for r in stability.shading_scenes(shaderdbg_inspector)}


def bp_line(text: str) -> int:
    """The line of blinn_phong.frag that holds `text`."""
    lines = resources.bundled_text("blinn_phong.frag").splitlines()
    found = [i + 1 for i, line in enumerate(lines) if text in line]
    assert len(found) == 1, found
    return found[0]


def fired(result) -> set[tuple[int, str, str]]:
    return {(h["line"], h["call"], h["kind"]) for h in result.hazards}


def value(result, variable: str) -> dict:
    return next(v for v in result.values if v["variable"] == variable)


@pytest.mark.parametrize("scene, call_text", [
    ("zero normal", "normalize(v_normal)"),
    ("half vector when L = -V", "normalize(light_dir + view_dir)"),
    ("light at the surface point", "normalize(u_light_position - v_position)"),
])
def test_zero_vectors_fire_normalize(scenes, scene, call_text):
    """A zero normal, L = -V and a light at the point each make normalize's argument zero, there only:
    the hazard fires on that line, the GPU's vector is NaN and the paper's too."""
    result = scenes[scene]
    line = bp_line(call_text)
    assert (line, "normalize", "zero length") in fired(result)
    assert {h[0] for h in fired(result) if h[1] == "normalize"} == {line}
    first = result.values[0]
    assert np.isnan(first["gpu"]).all() and np.isnan(first["paper"]).all()


def test_grazing_light_is_zero_and_no_hazard(scenes):
    """N·L = 0 exactly: n_dot_l and diffuse are 0 on the GPU and on paper, and nothing fires."""
    result = scenes["grazing light, N·L = 0"]
    assert not result.hazards
    for name in ("n_dot_l", "diffuse"):
        v = value(result, name)
        assert v["gpu"] == v["paper"] == [0.0] * len(v["gpu"])


@pytest.mark.parametrize("scene, paper_value", [("pow(0, 0): N·H = 0, shininess 0", 1.0),
                                                ("shininess -1 at N·H = 0: pow(0, -1)", np.inf)])
def test_pow_with_zero_base(scenes, scene, paper_value):
    """pow(0, y <= 0) is undefined in GLSL: the hazard fires at pow's line; the paper says 0^0 = 1, 0^-1 = Inf."""
    result = scenes[scene]
    assert (bp_line("pow(n_dot_h, u_shininess)"), "pow", "x = 0 and y <= 0") in fired(result)
    assert value(result, "spec_power")["paper"] == [paper_value]
    if "n_dot_h" in result.scene.variables:       # the base really is 0 on the GPU
        assert value(result, "n_dot_h")["gpu"] == [0.0]


def test_max_guards_pow_from_a_negative_base(scenes):
    """N·H < 0: max(·, 0) holds pow's base at 0, so "x < 0" never fires and GPU and paper agree."""
    result = scenes["negative base to pow: N·H < 0"]
    assert not any(kind == "x < 0" for _, _, kind in fired(result))
    assert value(result, "n_dot_h")["gpu"] == value(result, "n_dot_h")["paper"] == [0.0]
    assert all(v["within"] for v in result.values)


def test_shininess_zero_lights_evenly(scenes):
    """Shininess 0 over the default scene: pow(x, 0) = 1 wherever it runs, as on paper, and within bound."""
    result = scenes["shininess 0 over the default scene"]
    assert all(v["within"] for v in result.values)
    assert value(result, "spec_power")["gpu"] == value(result, "spec_power")["paper"]


def test_stability_command_json(gl):
    """`shaderdbg stability --json`: the regimes per encoding and the scenes, valid JSON."""
    result = CliRunner().invoke(cli, ["stability", "--json"], catch_exceptions=False)
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert len(doc["encodings"]) == len(stability.REGIMES) * 6      # 5 encodings and mediump=fp16
    assert {e["verdict"] for e in doc["encodings"]} <= {"exact", "within promise", "flagged", "as fp16"}
    assert [s["scene"] for s in doc["scenes"]] == [s.name for s in stability.SCENES]
    table = CliRunner().invoke(cli, ["stability"], catch_exceptions=False).stdout
    assert re.search(r"70000 \(beyond half\).*saturated.*inf  as fp16", table)


def test_mediump_column_is_numpys_float16(matrix):
    """A value held in a mediump variable on a 16-bit GPU (--precision mediump=fp16) is numpy's
    float16 of it: 0.33 rounded, 70000 and 3.4e38 +Inf, 1e-30 and the subnormals 0, -0 and NaN kept."""
    rows, got, flags = results(matrix, stability.MEDIUMP)
    with np.errstate(over="ignore"):
        want = EXPECTED.astype(np.float16).astype(F32)
    nan = np.isnan(want)
    assert np.isnan(got[nan]).all()
    np.testing.assert_array_equal(got[~nan].view(np.uint32), want[~nan].view(np.uint32))
    assert {r.verdict for r in rows} == {"exact", "as fp16"} and not any(flags)
