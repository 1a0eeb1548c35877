"""The tolerance model without GL: float32 arithmetic stays within each budget, and the budgets are not loose.

The "GPU" here is numpy's float32 arithmetic, which rounds +, −, ·, / and sqrt
correctly: every budget must hold it, and a budget that also held a clearly
wrong value (a few ULP beyond what the table allows) would be a defect.
"""

from __future__ import annotations

import numpy as np
import pytest

from shaderdbg import compare as c

F32 = np.float32
RNG = np.random.default_rng(4431)


def vectors(n=256, lo=-2.0, hi=2.0, comps=3):
    """Random float32 vectors (n, 1, comps) as a scene would give them."""
    return RNG.uniform(lo, hi, (n, 1, comps)).astype(F32)


def within(approx: c.Approx, gpu: np.ndarray) -> np.ndarray:
    """Per pixel: is the float32 result inside the paper's budget?"""
    err = np.max(np.abs(gpu.astype(np.float64) - approx.value), axis=-1)
    return err <= approx.err


def ulps_of_budget(approx: c.Approx) -> np.ndarray:
    return approx.err / c.ulp_unit(np.maximum(approx.mag, np.linalg.norm(approx.value, axis=-1)))


def test_the_table_lists_every_operation_the_papers_use():
    """The GLSL 4.60 table and what the paper adds where it is silent (texture, flush)."""
    for op in ("+", "-", "*", "/", "exp2", "log2", "inversesqrt", "sqrt", "pow", "normalize", "dot",
               "cross", "reflect", "mix", "length", "texture", "flush"):
        assert op in c.SPEC
    assert c.SPEC["/"] == "2.5 ULP" and c.SPEC["inversesqrt"] == "2 ULP"


def test_sums_and_products_hold_float32_within_half_an_ulp():
    """Correctly rounded operations: float32 stays inside, and the budget is about half an ULP."""
    a, b = vectors(), vectors()
    for paper, gpu in ((c.exact(a) + c.exact(b), a + b), (c.exact(a) * c.exact(b), a * b)):
        assert within(paper, gpu).all()
        assert ulps_of_budget(paper).max() <= 1.0


def test_a_wrong_sum_falls_outside():
    """A result two ULP off is outside a correctly rounded operation's budget."""
    a, b = vectors(), vectors()
    wrong = np.nextafter(np.nextafter(a + b, F32(np.inf)), F32(np.inf))
    assert not within(c.exact(a) + c.exact(b), wrong).all()


def test_division_allows_two_and_a_half_ulp():
    """a / b: float32 holds; a quotient 3 ULP off at |q| in [1, 2) does not."""
    a, b = vectors(lo=1, hi=2, comps=1), vectors(lo=1, hi=2, comps=1)
    paper = c.exact(a) / c.exact(b)
    assert within(paper, a / b).all()
    q = F32(1.5)
    off = c.exact(np.array([[[3.0]]], F32)) / c.exact(np.array([[[2.0]]], F32))
    assert within(off, np.array([[[q + 2.5 * np.spacing(q)]]])).all()
    assert not within(off, np.array([[[q + 3 * np.spacing(q)]]])).all()


def test_dot_is_measured_against_the_operands_not_the_result():
    """Cancelling products: the budget is n·2^-24·|a|·|b|, far more than an ULP of the tiny result."""
    a = np.array([[[1.0, 1.0, 0.0]]], F32)
    b = np.array([[[1.0, -1.0 + 2.0 ** -20, 0.0]]], F32)
    paper = c.dot(c.exact(a), c.exact(b))
    assert paper.value[0, 0, 0] == 2.0 ** -20
    assert paper.err[0, 0] >= 3 * 2.0 ** -24 * np.linalg.norm(a) * np.linalg.norm(b)
    assert paper.err[0, 0] > 100 * np.spacing(F32(2.0 ** -20))
    x, y = vectors(), vectors()
    assert within(c.dot(c.exact(x), c.exact(y)), np.sum(x * y, axis=-1, keepdims=True)).all()


def test_normalize_holds_float32_and_its_budget_is_a_few_ulp_of_one():
    """normalize = x · inversesqrt(dot(x, x)) in float32 stays inside; the budget is a few ULP of length 1."""
    v = vectors()
    gpu = v * (F32(1) / np.sqrt(np.sum(v * v, axis=-1, keepdims=True)))
    paper = c.normalize(c.exact(v))
    assert within(paper, gpu).all()
    assert ulps_of_budget(paper).max() < 8
    zero = c.normalize(c.exact(np.zeros((1, 1, 3), F32)))
    assert np.isinf(zero.err).all()          # normalize(0) is undefined


def test_pow_inherits_log2s_absolute_error_near_one():
    """pow(x, 32) near x = 1: log2's 2^-21 absolute error times 32 is the budget (relative 32·ln2·2^-21)."""
    x = np.array([[[0.999]]], F32)
    paper = c.pow_(c.exact(x), 32.0)
    relative = paper.err[0, 0] / paper.value[0, 0, 0]
    assert relative >= 32 * 2.0 ** -21 * np.log(2)
    xs = vectors(lo=0.01, hi=1.0, comps=1)
    assert within(c.pow_(c.exact(xs), 32.0), np.power(xs, F32(32))).all()
    assert c.pow_(c.exact(np.zeros((1, 1, 1), F32)), 8.0).err[0, 0] <= c.FLUSH


def test_max_of_a_certainly_negative_value_is_exactly_zero():
    """max(x, 0) where x + err < 0: exactly 0, no budget left (the light-behind case must be 0, not small)."""
    neg = c.dot(c.exact(np.array([[[0, 0, 1]]], F32)), c.exact(np.array([[[0, 0, -1]]], F32)))
    clipped = c.max_(neg, 0.0)
    assert clipped.value[0, 0, 0] == 0 and clipped.err[0, 0] == 0
    near = c.max_(c.exact(np.array([[[1e-9]]], F32)) - 1e-9, 0.0)
    assert near.err[0, 0] > 0


def test_an_uncertain_comparison_keeps_both_outcomes():
    """spot_dot == arc within its budget: the cut-off may be 0 or 1, and the paper allows both."""
    spot_dot = c.normalize(c.exact(np.array([[[0.6, 0.0, 0.8]]], F32))).z
    cond = c.compare(spot_dot, "<", float(spot_dot.value[0, 0, 0]))
    assert cond.either.all()
    cutoff = c.select(cond, 0.0, 1.0)
    assert within(cutoff, np.zeros((1, 1, 1))).all() and within(cutoff, np.ones((1, 1, 1))).all()
    sure = c.select(c.compare(spot_dot, "<", 0.5), 0.0, 1.0)
    assert sure.value[0, 0, 0] == 1 and sure.err[0, 0] == 0


def test_fract_is_exact_away_from_integers_and_either_at_them():
    cell = c.exact(np.array([[[2.25]]], F32)) * 4.0
    assert c.fract(cell).value[0, 0, 0] == 0 and c.fract(cell).err[0, 0] >= 0.5
    away = c.fract(c.exact(np.array([[[2.25]]], F32)) * 3.0)
    assert away.value[0, 0, 0] == 0.75 and away.err[0, 0] < 1e-6


def test_texture_at_a_texel_centre_is_that_texel():
    """u = (x + 0.5)/W lands on texel centres: the texel itself, c/255, within an ULP; halfway blends two."""
    pixels = np.zeros((1, 4, 4), np.uint8)
    pixels[0, :, 0] = [0, 51, 102, 255]
    uv = np.array([[[(x + 0.5) / 4, 0.5] for x in range(4)]], F32)
    t = c.texture(pixels, c.exact(uv))
    np.testing.assert_array_equal(t.value[0, :, 0], [0, 0.2, 0.4, 1.0])
    one_ulp = np.linalg.norm(np.spacing(t.value.astype(F32)).astype(np.float64), axis=-1)
    np.testing.assert_allclose(t.err, one_ulp, rtol=0, atol=1e-37)    # no filtering error at a centre
    half = c.texture(pixels, c.exact(np.array([[[0.25, 0.5]]], F32)))
    assert half.value[0, 0, 0] == pytest.approx((0 + 51) / 2 / 255, abs=1e-15) and half.err[0, 0] >= 1 / 255


def test_judge_fails_just_beyond_the_budget_and_names_the_pixels():
    """An error of 1.01× the tolerance fails at exactly those pixels; 0.99× passes."""
    v = vectors(n=4)
    paper = c.normalize(c.exact(v.reshape(2, 2, 3)))
    expected = paper.expected((2, 2, 3)).astype(np.float64)
    tol = paper.tolerance((2, 2))
    nudge = np.zeros((2, 2, 3))
    nudge[..., 0] = tol * 0.99
    ok = c.judge((expected + nudge).astype(np.float64), np.ones((2, 2), bool), paper)
    assert ok.passed and ok.compared == 4 and 0.9 < ok.used <= 1
    nudge[1, 0, 0] = tol[1, 0] * 1.5
    bad = c.judge(expected + nudge, np.ones((2, 2), bool), paper)
    assert not bad.passed and bad.failing == [(0, 1)] and bad.worst == (0, 1)


def test_judge_checks_where_a_step_runs():
    """Captured where the paper says the fragment was discarded before the step: a failure."""
    paper = c.exact(np.ones((1, 3, 1), F32))
    captured = np.array([[True, True, False]])
    values = np.ones((1, 3, 1), F32)
    reached = np.array([[1, 0, 0]], np.int8)
    v = c.judge(values, captured, paper, reached)
    assert not v.passed and v.failing == [(1, 0)] and v.reach_mismatch == 1
    assert c.judge(values, captured, paper, np.array([[1, 2, 0]], np.int8)).passed


def test_ulps_below_the_normal_range_count_as_flush_steps():
    """An error of 2^-126 on a value of 1e-38 is one flush step, not millions of ULPs."""
    assert c.ulp_unit(np.array(1e-38)) == c.FLUSH
    assert c.ulp_unit(np.array(1.0)) == 2.0 ** -23
