"""The assertion helpers and the pytest plugin, used the way a shader author would."""

from __future__ import annotations

import os
import textwrap

import numpy as np
import pytest

from shaderdbg import UsageError
from shaderdbg.testing import assert_finite, assert_state, assert_var, ulp_distance

SHADER = """#version 330 core
in float t;
uniform vec3 u_k;
out vec4 c;
void main() {
    float twice = t * 2.0;
    vec3 scaled = u_k * t;
    float inv = 1.0 / t;
    if (t > 0.5) discard;
    c = vec4(scaled, twice);
}
"""


@pytest.fixture
def path(shader_file):
    return shader_file(SHADER)


def test_scalar_expected_everywhere(gl, path):
    """A scalar expected value holds at every pixel; 0.25·2 = 0.5 exactly."""
    assert_var(path, "twice", 0.5, set={"t": 0.25}, size=(4, 4))


def test_callable_expected_gets_the_inputs_per_pixel(gl, path):
    """A callable receives swept and held inputs as per-pixel arrays, scalars as (H, W)."""
    seen = {}

    def expected(inputs):
        seen.update(inputs)
        return inputs["u_k"] * inputs["t"][..., None]
    assert_var(path, "scaled", expected, set={"u_k": "1, 2, 4"}, vary={"t": ("0", "1")}, size=(8, 2))
    assert seen["t"].shape == (2, 8) and seen["u_k"].shape == (2, 8, 3)


def test_array_expected_and_at_pixels(gl, path):
    """An (H, W) array is compared at the `at` pixels only."""
    t = (np.arange(4) + 0.5) / 4
    want = np.broadcast_to(2 * t, (1, 4))
    assert_var(path, "twice", want, vary={"t": ("0", "1")}, size=(4, 1), at=[(0, 0), (3, 0)])


@pytest.mark.parametrize("at", [(1, 0), [1, 0], "1,0", [(1, 0)], ["1,0", (3, 0)], np.array([1, 0])],
                         ids=["tuple", "list", "text", "one-in-a-list", "mixed", "array"])
def test_at_takes_one_point_or_a_list_everywhere(gl, path, at):
    """One point as people write it, or several: every helper that takes `at` agrees."""
    t = (np.arange(4) + 0.5) / 4           # t = 0.375 at x = 1 and 0.875 at x = 3: one kept, one discarded
    want = np.broadcast_to(2 * t, (1, 4))
    assert_var(path, "twice", want, vary={"t": ("0", "1")}, size=(4, 1), at=at)
    assert_finite(path, "inv", vary={"t": ("0", "1")}, size=(4, 1), at=at)
    assert_state(path, "c", "ok", vary={"t": ("0", "0.25")}, size=(4, 1), at=at)
    with pytest.raises(AssertionError, match="is not unreached"):
        assert_state(path, "c", "unreached", vary={"t": ("0", "0.25")}, size=(4, 1), at=at)


def test_at_that_is_no_point_is_one_clear_error(gl, path):
    with pytest.raises(UsageError, match="bad pixel"):
        assert_state(path, "c", "ok", at=(0.5, 1))
    with pytest.raises(UsageError, match="bad pixel"):
        assert_state(path, "c", "ok", at="0;1")


def test_failure_message_reads_like_numpy_testing(gl, path, tmp_path, monkeypatch):
    """A mismatch names the variable, tolerance, the count, the pixels, the largest error and the heatmaps."""
    import shaderdbg.testing as testing
    monkeypatch.setattr(testing, "FAILURE_DIR", tmp_path / "failures")
    with pytest.raises(AssertionError) as e:
        assert_var(path, "twice", 0.5, vary={"t": ("0", "1")}, size=(4, 1))
    text = str(e.value)
    assert text.startswith(f"Not equal to tolerance (4 ULP or 1e-06 absolute) for `twice` in {path}")
    # t = 0.125, 0.375, 0.625, 0.875: twice is 0.25 … 1.75, never 0.5
    assert "Mismatched pixels: 4 / 4 (100.0%)" in text
    assert " (0, 0): 0.25 (ACTUAL), 0.5 (EXPECTED)" in text
    assert "Max error among mismatches:" in text and "Held inputs: t = 0.0 → 1.0 across x" in text
    (written,) = (tmp_path / "failures").iterdir()
    assert written.name.endswith("-twice.png") and f"Heatmaps written to {written}" in text


def test_a_failure_is_one_figure_with_a_shared_scale_and_the_failing_pixels_marked(gl, path):
    """Actual and expected on one colour scale (equal values, equal colours), the error in ULP with
    the failing pixel framed red; the expected 9 at x = 0 stretches both rows' scale alike."""
    import shaderdbg.testing as testing
    from shaderdbg.report import heatmap as hm
    t = (np.arange(4) + 0.5) / 4
    want = (2 * t).reshape(1, 4, 1).copy()
    want[0, 0] = 9.0
    insp = gl.inspect(path, "twice", vary={"t": ("0", "1")}, size=(4, 1))
    failing = np.array([[True, False, False, False]])
    img = testing.failure_figure(insp, want, testing.Tolerance(ulps=4), failing)
    a = np.asarray(img)
    s = img.info["scale"]

    def block(panel, x):
        left, top = img.info["panels"][panel][:2]
        return a[top:top + s, left + x * s:left + (x + 1) * s]
    for x in (1, 2, 3):       # equal values: equal colours in the actual and the expected row
        np.testing.assert_array_equal(block(0, x), block(1, x))
    assert not np.array_equal(block(0, 0), block(1, 0))
    assert (block(2, 0) == hm.MARK_RGB).all(-1).any() and not (block(2, 1) == hm.MARK_RGB).all(-1).any()
    assert img.info["panels"][0][1] < img.info["panels"][1][1] < img.info["panels"][2][1]   # three rows


def test_tolerance_in_ulps(gl, path):
    """ulps= admits exactly that many float32 steps and no more."""
    one_up = np.nextafter(np.float32(0.5), np.float32(1))
    assert_var(path, "twice", float(one_up), set={"t": 0.25}, size=(1, 1), ulps=1)
    with pytest.raises(AssertionError, match="1 ULP"):
        assert_var(path, "twice", float(one_up), set={"t": 0.25}, size=(1, 1), ulps=0)


def test_shape_is_checked_before_values(gl, path):
    """An expected array of the wrong shape fails on its shape, not on values."""
    with pytest.raises(AssertionError, match=r"has shape \(2,\); give a scalar, 3 numbers"):
        assert_var(path, "scaled", [1, 2], set={"t": 1}, size=(2, 2))


def test_pixels_without_a_value_fail(gl, path):
    """A discarded pixel with nothing captured is a mismatch that says so."""
    with pytest.raises(AssertionError, match=r"\(1, 0\): discarded, no value"):
        assert_var(path, "c", [0, 0, 0, 0], set={"t": 1}, vary={"u_k": ("0,0,0", "0,0,0")}, size=(2, 1),
                   line=10)


def test_assert_finite(gl, path):
    """assert_finite passes on finite values and fails on 1/0 = inf, naming the pixel."""
    assert_finite(path, "inv", set={"t": 2}, size=(2, 2))
    with pytest.raises(AssertionError, match=r"not finite at 4 / 4 pixels\n \(0, 0\): inf"):
        assert_finite(path, "inv", set={"t": 0}, size=(2, 2))


def test_assert_state(gl, path):
    """assert_state checks every pixel's state; t > 0.5 discards."""
    assert_state(path, "c", "discarded", set={"t": 0.75}, size=(2, 1))
    assert_state(path, "c", "ok", set={"t": 0.25}, size=(2, 1))
    with pytest.raises(AssertionError, match=r"not ok at 2 / 4 pixels"):
        assert_state(path, "c", "ok", vary={"t": ("0", "1")}, size=(4, 1))
    with pytest.raises(UsageError):
        assert_state(path, "c", "fine", size=(1, 1))


def test_ulp_distance_is_exact():
    """Neighbouring floats are 1 apart, across zero too; NaN matches NaN only."""
    f = np.float32
    assert ulp_distance(f(1), np.nextafter(f(1), f(2))) == 1
    tiny = np.nextafter(f(0), f(1))
    assert ulp_distance(-tiny, tiny) == 2
    assert ulp_distance(f(-0.0), f(0.0)) == 0
    assert ulp_distance(f("nan"), f("nan")) == 0 and np.isinf(ulp_distance(f("nan"), f(1)))


def test_bundled_shader_through_the_helpers(gl):
    """The bundled Blinn-Phong: facing away from the light, n·l is 0 and diffuse is black."""
    scene = {"v_normal": "0, 0, -1", "v_position": "0, 0, 0"}
    assert_var("blinn_phong", "n_dot_l", 0.0, set=scene, size=(2, 2))
    assert_var("blinn_phong", "diffuse", [0, 0, 0], set=scene, size=(2, 2))
    assert_finite("blinn_phong", "half_vector", size=(8, 8))


USER_TESTS = '''
from shaderdbg.testing import assert_var, assert_state

SHADER = """#version 330 core
in float t;
out vec4 c;
void main() {
    float y = t * 4.0;
    c = vec4(y);
}
"""

def write(tmp_path):
    p = tmp_path / "s.frag"
    p.write_text(SHADER)
    return str(p)

def test_passes(tmp_path, shaderdbg):
    assert_var(write(tmp_path), "y", 1.0, set={"t": 0.25}, size=(2, 2))

def test_fails(tmp_path):
    assert_var(write(tmp_path), "y", 2.0, set={"t": 0.25}, size=(2, 2))

def test_state(tmp_path):
    assert_state(write(tmp_path), "y", "ok", size=(1, 1))
'''


def test_plugin_in_a_users_project(pytester):
    """A user's test file: passing and failing assertions give the right outcomes and the failure text."""
    pytester.makepyfile(test_user=USER_TESTS)
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "--shaderdbg-failures",
                                           str(pytester.path / "maps"))
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines([
        "shaderdbg: *OpenGL*",
        "*Not equal to tolerance (4 ULP or 1e-06 absolute) for `y` in *s.frag",
        "*Mismatched pixels: 4 / 4 (100.0%)*",
        "* (0, 0): 1.0 (ACTUAL), 2.0 (EXPECTED), *ULP*",
        "*Heatmaps written to *maps*",
    ])
    assert "Traceback" not in result.stdout.str()


def test_plugin_skips_without_a_context(pytester, monkeypatch):
    """Where no GL context can be made, shader tests are skipped with the reason."""
    pytester.makepyfile(test_user=USER_TESTS)
    monkeypatch.setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent.json")
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "-rs")
    result.assert_outcomes(skipped=3)
    result.stdout.fnmatch_lines(["shaderdbg: no GL context*", "*SKIPPED*no headless OpenGL context*"])


def test_renderer_option_picks_softpipe(pytester):
    """--shaderdbg-renderer softpipe renders the session's tests on Mesa's softpipe."""
    pytester.makepyfile(test_user=USER_TESTS)
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "--shaderdbg-renderer", "softpipe",
                                           "-k", "passes")
    result.assert_outcomes(passed=1)
    result.stdout.fnmatch_lines(["shaderdbg: softpipe*"])


def test_readme_example_runs(pytester):
    """The pytest page's copy-and-paste test file passes as it is."""
    readme = (os.path.dirname(__file__) + "/../docs/how-to/pytest.md")
    text = open(readme).read()
    block = text.split("<!-- user-test -->", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    pytester.makepyfile(test_readme=textwrap.dedent(block))
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=block.count("def test_"))


STUDENT_TESTS = """
from shaderdbg.testing import assert_paper, assert_var

def test_student_copy():
    assert_paper("student.frag", "gray", against="grayscale")

def test_beside_the_test(tmp_path):
    assert_var("student.frag", "gray", 0.0, set={"v_uv": "0.5,0.5"}, textures={"u_texture": "black.png"},
               size=(1, 1))

def test_missing():
    assert_var("nosuch.frag", "x", 0.0)
"""


def test_helper_paths_resolve_beside_the_calling_test(pytester):
    """`pytest ta/test_student.py` from the folder above: ta/student.frag is found beside the test;
    a missing file fails in one line that says where it looked."""
    from PIL import Image

    from shaderdbg import resources
    ta = pytester.mkdir("ta")
    (ta / "student.frag").write_text(resources.bundled_text("grayscale.frag"))
    Image.new("RGB", (2, 2), (0, 0, 0)).save(ta / "black.png")
    (ta / "test_student.py").write_text(STUDENT_TESTS)
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider", "ta/test_student.py")
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines(["*shaderdbg: file 'nosuch.frag' not found beside *test_student.py* nor in the "
                                 "working directory*"])
    assert "Traceback" not in result.stdout.str() and "ShaderNotFound" not in result.stdout.str()
