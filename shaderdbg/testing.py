"""Assertion helpers for shader values in pytest: the value of a variable, its states, its finiteness.

    from shaderdbg.testing import assert_var
    def test_diffuse_is_zero_facing_away():
        assert_var("blinn_phong", "n_dot_l", 0.0, set={"v_normal": "0, 0, -1"})

Pixels are GL window coordinates (origin bottom-left), as everywhere in shaderdbg.
"""

from __future__ import annotations

import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .check.targets import bundled_scene_file
from .compare import paper
from .compare.paper.registry import RAN, SKIPPED
from .compare.verdict import judge, tightest, ulp_distance
from .errors import NoContext, UsageError
from .pipeline.inspector import Inspector, default_inspector
from .pipeline.results import Inspection
from .pipeline.shader import load
from .pipeline.vertex import VertexInspection
from .report.failure import failure_figure
from .report.data import describe_input, format_value, inputs
from .resources import SHADER_SUFFIXES
from .scene.spec import SceneSpec, parse_points
from .types import State

#: where heatmaps of failed assertions go (the pytest plugin's --shaderdbg-failures sets it)
FAILURE_DIR = Path(".shaderdbg/failures")
#: what a float comparison allows when no tolerance is given
DEFAULT_ULPS = 4
DEFAULT_ATOL = 1e-6
SHOWN_PIXELS = 5


@dataclass(frozen=True)
class Tolerance:
    """A pixel passes when any one bound holds (NaN matches NaN, an infinity the same infinity)."""

    ulps: float | None = None
    atol: float | None = None
    rtol: float | None = None

    @classmethod
    def of(cls, ulps, atol, rtol, kind: str) -> "Tolerance":
        if ulps is None and atol is None and rtol is None:
            return cls() if kind != "float" else cls(DEFAULT_ULPS, DEFAULT_ATOL)
        return cls(ulps, atol, rtol)

    def __str__(self) -> str:
        parts = [f"{self.ulps:g} ULP" if self.ulps is not None else None,
                 f"{self.atol:g} absolute" if self.atol is not None else None,
                 f"{self.rtol:g} relative" if self.rtol is not None else None]
        text = " or ".join(p for p in parts if p)
        return text or "exact"


def _inspector(inspector: Inspector | None) -> Inspector:
    return inspector or default_inspector()


def _calling_test() -> Path | None:
    """The file of the first caller outside shaderdbg: the test that called a helper."""
    frame = sys._getframe(1)
    package = Path(__file__).parent
    while frame is not None:
        f = Path(frame.f_code.co_filename)
        if package not in f.parents and f.suffix == ".py":
            return f
        frame = frame.f_back
    return None


def _here(path):
    """A relative file path given to a helper, resolved beside the calling test first, then in the
    working directory; a bundled shader's name and an absolute path pass through.

    Raises (through pytest, one line): the file is in neither place.
    """
    if path is None or not isinstance(path, (str, Path)) or Path(path).is_absolute():
        return path
    text = str(path)
    if "/" not in text and Path(text).suffix not in SHADER_SUFFIXES + (".toml", ".png", ".jpg"):
        return path                                     # a bundled shader's name
    test = _calling_test()
    beside = test.parent / path if test is not None else None
    if beside is not None and beside.is_file():
        return str(beside)
    if Path(path).is_file():
        return path
    import pytest
    where = f"beside {test} ({beside}) nor " if beside is not None else ""
    pytest.fail(f"shaderdbg: file '{path}' not found {where}in the working directory ({Path.cwd() / path}).",
                pytrace=False)


def _run(shader, variable, inspector, **kw) -> Inspection:
    """Inspect, skipping the calling test (with the reason) where no GL context can be made."""
    shader = _here(shader)
    for key in ("vert", "scene"):
        if key in kw:
            kw[key] = _here(kw[key])
    if kw.get("textures"):
        kw["textures"] = {name: _here(file) for name, file in kw["textures"].items()}
    try:
        return _inspector(inspector).inspect(shader, variable, **kw)
    except NoContext as e:
        import pytest
        pytest.skip(f"shaderdbg: {e.message} {e.detail.splitlines()[0] if e.detail else ''}".strip())


def _pixels(insp: Inspection, at) -> tuple[np.ndarray, np.ndarray]:
    """(ys, xs) of the pixels to check: the `at` pixels, or every rendered one."""
    if at is None:
        return np.nonzero(insp.states != State.NOT_RENDERED)
    points = np.array(parse_points(at), int).reshape(-1, 2)
    return points[:, 1], points[:, 0]


def assert_var(shader, variable: str, expected, *, line: int | None = None, hit: int | None = None,
               function: str | None = None, set: dict | None = None, vary: dict | None = None,
               vary_y: dict | None = None, textures: dict | None = None, size=None, at=None,
               ulps: float | None = None, atol: float | None = None, rtol: float | None = None,
               encoding: str = "float32", inspector: Inspector | None = None) -> Inspection:
    """Assert that `variable` has the expected value at every pixel (or the `at` pixels).

    Args:
        shader: a path or a bundled shader's name.
        variable: a variable, GLSL path or expression (see ``shaderdbg.inspect``).
        expected: a scalar or sequence (the same at every pixel); an array (H, W) or
            (H, W, C); or a callable that receives the inputs and uniforms as per-pixel
            arrays ({name: (H, W) for scalars, (H, W, C) for vectors}) and returns one.
        line, hit, function, set, vary, vary_y, textures, size, at, encoding: as for
            ``shaderdbg.inspect``; `at` pixels are GL window coordinates.
        ulps, atol, rtol: a pixel passes when any one given bound holds. None of them:
            4 ULP or 1e-6 absolute for floats, exact for ints and bools.
        inspector: the Inspector to use (default: the shared one, one program cache).

    Returns:
        The Inspection, for further checks.

    Raises:
        AssertionError: with the mismatched pixels, the largest error, the held inputs
            and the paths of heatmaps of actual, expected and error.
    """
    __tracebackhide__ = True
    insp = _run(shader, variable, inspector, line=line, hit=hit, function=function, set=set, vary=vary,
                vary_y=vary_y, textures=textures, size=size, at=at, encoding=encoding)
    if insp.gtype is None:
        raise AssertionError(f"`{variable}` in {insp.shader} was reached at no pixel; "
                             f"states: {_state_counts(insp)}")
    want = _expected_array(expected, insp)
    tol = Tolerance.of(ulps, atol, rtol, insp.gtype.kind)
    compare(insp, want, tol, _pixels(insp, at))
    return insp


def compare(insp: Inspection, expected: np.ndarray, tol: Tolerance, pixels: tuple[np.ndarray, np.ndarray],
            what: str = "") -> None:
    """Compare an inspection with an expected (H, W, C) array at `pixels` (ys, xs); raise with a report.

    The one comparison behind ``assert_var`` (and any helper that brings its own
    expected values, such as a paper reference).

    Raises:
        AssertionError: numpy.testing-style, see ``assert_var``.
    """
    __tracebackhide__ = True
    actual = insp.values
    has_value = insp.frame.captured
    ys, xs = pixels
    c = actual.shape[-1]
    if len(xs) == actual.shape[0] * actual.shape[1]:   # the whole frame, in row order: no gather
        a, e, ok_value = actual.reshape(-1, c), expected.reshape(-1, c), has_value.reshape(-1)
    else:
        a, e, ok_value = actual[ys, xs], expected[ys, xs], has_value[ys, xs]
    a, e = a.astype(np.float64), e.astype(np.float64, copy=False)
    with np.errstate(invalid="ignore"):      # inf - inf: handled as "same special" below
        abs_err = np.abs(a - e)
    passes = a == e                            # also equal infinities
    if tol.atol is not None:
        passes |= abs_err <= tol.atol
    if tol.rtol is not None:
        passes |= abs_err <= tol.rtol * np.abs(e)
    if not passes.all():
        passes |= np.isnan(a) & np.isnan(e)
    # ULP distances are exact but dearer: only where the cheaper bounds did not settle it
    ulp = None
    if tol.ulps is not None and not passes.all():
        ulp = _ulps(a, e, insp.gtype.kind)
        passes |= ulp <= tol.ulps
    pixel_ok = passes.all(axis=-1) & ok_value
    if pixel_ok.all():
        return
    abs_err = np.where(passes & ~np.isfinite(abs_err), 0.0, abs_err)
    ulp = _ulps(a, e, insp.gtype.kind) if ulp is None else ulp
    lines = [f"Not equal to tolerance ({tol}) for `{insp.variable}`{what} in {insp.shader}",
             f"Mismatched pixels: {np.count_nonzero(~pixel_ok)} / {len(xs)} "
             f"({100 * np.count_nonzero(~pixel_ok) / len(xs):.1f}%)  [x, y: GL window coordinates]"]
    bad = np.nonzero(~pixel_ok)[0]
    for i in bad[:SHOWN_PIXELS]:
        x, y = int(xs[i]), int(ys[i])
        if not ok_value[i]:
            lines.append(f" ({x}, {y}): {State(int(insp.states[y, x])).label}, no value (ACTUAL), "
                         f"{format_value(expected[y, x], insp.gtype)} (EXPECTED)")
            continue
        lines.append(f" ({x}, {y}): {format_value(actual[y, x], insp.gtype)} (ACTUAL), "
                     f"{format_value(expected[y, x].astype(actual.dtype), insp.gtype)} (EXPECTED), "
                     f"{_error_text(ulp[i].max(), abs_err[i].max(), insp.gtype.kind)}")
    if len(bad) > SHOWN_PIXELS:
        lines.append(f" ... and {len(bad) - SHOWN_PIXELS} more")
    valued = bad[ok_value[bad]]
    if valued.size:
        lines.append(f"Max error among mismatches: "
                     f"{_error_text(ulp[valued].max(), abs_err[valued].max(), insp.gtype.kind)}")
    lines.append("Held inputs: " + _held_text(insp))
    failing = np.zeros(insp.states.shape, bool)
    failing[ys[bad], xs[bad]] = True
    lines.append(f"Heatmaps written to {_write_failure_maps(insp, expected, tol, failing)}")
    raise AssertionError("\n".join(lines))


def _ulps(a: np.ndarray, e: np.ndarray, kind: str) -> np.ndarray:
    return ulp_distance(a, e) if kind == "float" else np.abs(a - e)


def _error_text(ulp: float, absolute: float, kind: str) -> str:
    if kind != "float":
        return f"{absolute:g} apart"
    return f"{ulp:.0f} ULP ({absolute:.2g} absolute)" if np.isfinite(ulp) else "NaN vs number"


def assert_finite(shader, variable: str, *, inspector: Inspector | None = None, at=None, **kw) -> Inspection:
    """Assert that `variable` is neither NaN nor ±Inf at any pixel where it was captured.

    Args:
        shader, variable, at, **kw: as for ``assert_var`` (scene, line, hit, size, encoding…).

    Returns:
        The Inspection.
    """
    __tracebackhide__ = True
    insp = _run(shader, variable, inspector, at=at, **kw)
    ys, xs = _pixels(insp, at)
    finite = np.isfinite(insp.values[ys, xs].astype(np.float64)).all(axis=-1)
    bad = [(int(x), int(y)) for x, y, f, c in zip(xs, ys, finite, insp.frame.captured[ys, xs]) if c and not f]
    if bad:
        _fail_at(insp, f"is not finite at {len(bad)} / {len(xs)} pixels", bad,
                 lambda x, y: format_value(insp.values[y, x], insp.gtype))
    return insp


def assert_state(shader, variable: str, state: str, *, at=None, inspector: Inspector | None = None,
                 **kw) -> Inspection:
    """Assert the probe's state ("ok", "discarded" or "unreached") at every pixel (or the `at` pixels).

    Returns:
        The Inspection.
    """
    __tracebackhide__ = True
    names = {s.label: s for s in (State.OK, State.DISCARDED, State.UNREACHED)}
    if state not in names:
        raise UsageError(f"unknown state '{state}' (known: {', '.join(names)}).")
    insp = _run(shader, variable, inspector, at=at, **kw)
    ys, xs = _pixels(insp, at)
    wrong = insp.states[ys, xs] != names[state]
    bad = list(zip(xs[wrong].tolist(), ys[wrong].tolist()))
    if bad:
        _fail_at(insp, f"is not {state} at {len(bad)} / {len(xs)} pixels", bad,
                 lambda x, y: State(int(insp.states[y, x])).label)
    return insp


def _fail_at(insp: Inspection, what: str, bad: list[tuple[int, int]], describe) -> None:
    """Raise: the probe, what is wrong, the first bad pixels described, the held inputs."""
    __tracebackhide__ = True
    lines = [f"`{insp.variable}` in {insp.shader} {what}"]
    lines += [f" ({x}, {y}): {describe(x, y)}" for x, y in bad[:SHOWN_PIXELS]]
    lines.append("Held inputs: " + _held_text(insp))
    raise AssertionError("\n".join(lines))


@dataclass(frozen=True, eq=False)
class _PaperTolerance(Tolerance):
    """A per-pixel absolute budget (atol gathered at the compared pixels) with its own description."""

    label: str = ""

    def __str__(self) -> str:
        return self.label


def assert_paper(shader, variable: str, *, against: str | None = None, hit: int | None = None,
                 set: dict | None = None, vary: dict | None = None, vary_y: dict | None = None,
                 textures: dict | None = None, size=None, at=None, stage: str | None = None,
                 inspector: Inspector | None = None):
    """Assert that `variable` has its paper value (``shaderdbg.compare.paper``) within the GLSL 4.60 budget.

    Args:
        shader: a bundled shader's name, or a path to an edited copy of one (with `against`;
            a ``.vert`` path is a copy of a pair's vertex stage, run with its fragment stage).
        variable: a named step of the shader's paper.
        against: the bundled shader whose paper and default scene apply (default: `shader`); a copy of a
            fragment shader is matched to it as ``check --against`` matches it (its own names, struct members,
            helpers): `variable` is the paper's step, the scene is given in the paper's names.
        hit: which run of a step in a loop (default: the last).
        set, vary, vary_y, textures, size: replace entries of the bundled default scene.
        at: only these pixels (GL window coordinates; not with a vertex stage).
        stage: "vertex" or "fragment", for a pair whose stages both name `variable`.
        inspector: the Inspector to use (default: the shared one).

    Returns:
        The Inspection (a ``VertexInspection`` for a vertex step, compared per vertex).

    Raises:
        AssertionError: numpy.testing-style (see ``assert_var``), with each pixel's (or
            vertex's) error against its own budget; or the step ran where the paper says the
            fragment was discarded before it (or where no triangle covers the pixel).
    """
    __tracebackhide__ = True
    shader = _here(shader)
    name = against or str(shader)
    base = load(name).default_scene
    spec = SceneSpec(dict(set or {}), dict(vary or {}), dict(vary_y or {}), dict(textures or {}),
                     base.size if size is None else size).merged_over(base)
    paired, staged = bundled_scene_file(name), {}
    if paired.vert:
        vert = str(shader) if str(shader).endswith(".vert") else paired.vert
        shader = name if vert == str(shader) else shader
        staged = {"vert": vert, "mesh": paired.mesh, "detail": paired.detail, "vertices": paired.vertices,
                  "stage": stage}
    corr = None
    if against is not None and not staged and Path(str(shader)).is_file():
        corr, there, line = _corresponding(shader, variable, against, inspector)
        spec_there = corr.spec(spec)
        insp = _run(shader, there, inspector, hit=hit, line=line, set=spec_there.set, vary=spec_there.vary,
                    vary_y=spec_there.vary_y, textures=spec_there.textures, size=spec.size, at=at)
        steps = corr.worked_in(spec, paper.Inputs.of_inspection(insp))
    else:
        insp = _run(shader, variable, inspector, hit=hit, set=spec.set, vary=spec.vary, vary_y=spec.vary_y,
                    textures=spec.textures, size=spec.size, at=None if staged else at, **staged)
        steps = paper.evaluate(name, paper.Inputs.of_inspection(insp))
    if isinstance(insp, VertexInspection):
        _compare_vertices(insp, steps.vertex.runs(variable), hit, name)
        return insp
    runs = steps.runs(variable)
    step = runs[(hit or len(runs)) - 1]
    ys, xs = _pixels(insp, at)
    reached = np.full(insp.states.shape, RAN, np.int8) if step.reached is None else step.reached
    skipped = (reached[ys, xs] == SKIPPED) & insp.frame.captured[ys, xs]
    if skipped.any():
        bad = list(zip(xs[skipped].tolist(), ys[skipped].tolist()))
        raise AssertionError(f"`{variable}` in {insp.shader} ran at {len(bad)} pixels where the paper of {name} "
                             f"says the fragment was discarded before it: "
                             + ", ".join(f"({x}, {y})" for x, y in bad[:SHOWN_PIXELS]))
    keep = reached[ys, xs] == RAN
    ys, xs = ys[keep], xs[keep]
    budget = step.value.tolerance(insp.states.shape)
    least_abs, least_ulp = tightest(step.value, budget, (ys, xs))
    tol = _PaperTolerance(atol=budget[ys, xs][:, None], label=f"the GLSL 4.60 budget of {name}'s paper, "
                          f"per pixel, the tightest {least_ulp:.3g} ULP or {least_abs:.2g} absolute")
    compare(insp, step.value.expected(insp.values.shape), tol, (ys, xs))
    return insp


#: each copy's correspondence, while the file is unchanged (a test module asks for step after step)
_CORRESPONDENCES: dict = {}


def _corresponding(shader, variable: str, against: str, inspector):
    """The correspondence of a student's fragment shader with `against`'s paper (as ``check`` finds it), and
    the student's variable for the paper step `variable` with the line to capture it at (None: its last).

    Raises (through pytest, one line): the paper has no such step, or the student's value for it is one
    an inspection cannot capture (a helper's return value, a sub-expression: ``shaderdbg check`` judges those).
    """
    __tracebackhide__ = True
    from .check.correspond import correspond
    from .check.targets import probe_scenes
    import pytest
    key = (str(shader), os.stat(shader).st_mtime_ns, against, id(_inspector(inspector)))
    if key not in _CORRESPONDENCES:
        try:
            corr = correspond(_inspector(inspector), load(shader), against, probe_scenes(against))
        except NoContext as e:
            pytest.skip(f"shaderdbg: {e.message}")
        corr.forget()
        _CORRESPONDENCES[key] = corr
    corr = _CORRESPONDENCES[key]
    m = corr.step(variable)
    if m is None:
        pytest.fail(f"shaderdbg: {against}'s paper has no step '{variable}' (steps: "
                    f"{', '.join(s.paper for s in corr.steps)}).", pytrace=False)
    if m.student is None:
        raise AssertionError(f"no value of {shader} is {against}'s `{variable}`"
                             + (" (its output agrees with the paper: the step is inside an expression)"
                                if corr.inlined(variable) else ""))
    plain = re.fullmatch(r"([A-Za-z_][\w.\[\]]*?)(?:@(\d+))?", m.student)
    if plain is None:
        pytest.fail(f"shaderdbg: {against}'s `{variable}` is `{m.student}` in {shader}, which an inspection "
                    f"cannot capture; judge it with `shaderdbg check {shader} --against {against}`.", pytrace=False)
    return corr, plain.group(1), int(plain.group(2)) if plain.group(2) else None


def _compare_vertices(insp, runs, hit: int | None, name: str) -> None:
    """A vertex step against its paper, vertex by vertex; raise in numpy.testing's style."""
    __tracebackhide__ = True
    step = runs[(hit or len(runs)) - 1]
    verdict = judge(insp.values[None], insp.captured[None], step.value)
    if verdict.passed:
        return
    expected = step.value.expected((1,) + insp.values.shape)[0]
    budget = step.value.tolerance((1, len(insp.values)))[0]
    lines = [f"Not equal to tolerance (the GLSL 4.60 budget of {name}'s paper, per vertex) for `{insp.variable}` "
             f"in {insp.shader}",
             f"Mismatched vertices: {len(verdict.failing)} / {len(insp.values)} "
             f"({100 * len(verdict.failing) / len(insp.values):.1f}%)"]
    for i, _ in verdict.failing[:SHOWN_PIXELS]:
        got = "no value" if not insp.captured[i] else format_value(insp.values[i], insp.gtype)
        err = float(np.max(np.abs(insp.values[i].astype(np.float64) - expected[i])))
        lines.append(f" vertex {i}: {got} (ACTUAL), {format_value(expected[i].astype(np.float32), insp.gtype)} "
                     f"(EXPECTED), {err:.3g} absolute against a budget of {budget[i]:.3g}")
    if len(verdict.failing) > SHOWN_PIXELS:
        lines.append(f" ... and {len(verdict.failing) - SHOWN_PIXELS} more")
    lines.append(f"Max error among mismatches: {verdict.max_error_ulp:.3g} ULP ({verdict.max_error_abs:.3g} absolute)")
    raise AssertionError("\n".join(lines))


def inputs_per_pixel(insp: Inspection) -> dict[str, np.ndarray]:
    """Every input and uniform as a per-pixel float64 array: (H, W) for scalars, (H, W, C) else."""
    out = {}
    for path in insp.scene.bindings:
        arr = insp.scene.per_pixel(path)
        b = insp.scene.bindings[path]
        if b.value is None and path in insp.uniforms and insp.uniforms[path] is not None:
            arr = np.broadcast_to(np.atleast_1d(np.asarray(insp.uniforms[path], np.float64)), arr.shape)
        arr = arr.astype(np.float64)
        out[path] = arr[..., 0] if arr.shape[-1] == 1 else arr
    return out


def _expected_array(expected, insp: Inspection) -> np.ndarray:
    """Broadcast what the test gave into (H, W, C), checking its shape first."""
    __tracebackhide__ = True
    h, w = insp.states.shape
    c = insp.gtype.components
    if callable(expected):
        expected = expected(inputs_per_pixel(insp))
    arr = np.asarray(expected, dtype=np.float64)
    if arr.ndim <= 1 and arr.size in (1, c):
        return np.broadcast_to(arr.reshape(-1), (h, w, c))
    if arr.shape == (h, w) and c == 1:
        return arr[..., None]
    if arr.shape == (h, w, c):
        return arr
    raise AssertionError(f"expected value for `{insp.variable}` ({insp.gtype.name}, {c} components) "
                         f"has shape {arr.shape}; give a scalar, {c} numbers, or an array "
                         f"({h}, {w}{', ' + str(c) if c > 1 else ''})")


def _held_text(insp: Inspection) -> str:
    return "; ".join(f"{name} = {describe_input(entry)}" for name, entry in inputs(insp).items()) or "none"


def _state_counts(insp: Inspection) -> str:
    return ", ".join(f"{s.label} {n}" for s in State if (n := int(np.count_nonzero(insp.states == s))))


def _write_failure_maps(insp: Inspection, expected: np.ndarray, tol: "Tolerance", failing: np.ndarray) -> str:
    """The figure of a failed assertion (``failure_figure``) as a PNG; returns the path written."""
    test = os.environ.get("PYTEST_CURRENT_TEST", "shaderdbg").split(" ")[0]
    stem = re.sub(r"[^\w.-]+", "_", f"{test.split('::')[-1]}-{insp.variable}")[:120]
    path = FAILURE_DIR / f"{stem}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    failure_figure(insp, expected, tol, failing).save(path, format="PNG")
    return str(path.resolve())


__all__ = ["assert_var", "assert_finite", "assert_state", "assert_paper", "compare", "inputs_per_pixel",
           "ulp_distance", "Tolerance", "FAILURE_DIR"]
