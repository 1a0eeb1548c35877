"""The paper beside the GPU for the page: what ``check --against NAME --json`` says of the shader (the
mapping of names, every step's verdict, the first failure and its diagnosis) and, for the chosen
variable when it is a paper step, its GPU values, the paper's and the error in one probe scene.

It runs in the render worker. The check is kept while the shader file is unchanged (its mtime), so
choosing another variable or probe scene costs one frame, not a check.
"""

from __future__ import annotations

import base64
import os
import re
from pathlib import Path

import numpy as np

from ..check.run import Checker
from ..check.verdicts import Captured, ProbeResult, ShaderCheck, StepCheck
from ..check.inline import QUALIFIED
from ..check.targets import Target, bundled_stages
from ..compare import paper as papers
from ..compare.verdict import judge, pixel_errors
from ..errors import UsageError
from ..report.paper import check_json
from ..scene.file import load_scene
from ..scene.spec import SceneSpec, resolve
from ..types import State
from .pictures import false_colour, finite_range, png_data_url

#: the checks kept: (shader, against, maps, the files' mtimes) -> (Checker, ShaderCheck, its JSON)
_KEPT: dict = {}
#: the latest correspondence of each (shader, against), whatever the files' mtimes
_NAMES: dict = {}


def _mtimes(*paths: str | None) -> tuple:
    return tuple(os.stat(p).st_mtime_ns if p and Path(p).is_file() else None for p in paths)


def checked(inspector, shader: str, against: str, maps: tuple = (), vert: str | None = None):
    """The check of `shader` against `against`'s paper, run again only when a file changed.

    Returns:
        (the Checker that ran it, the ShaderCheck, its entry of ``check --json``'s "shaders").
    """
    key = (shader, against, maps, vert, _mtimes(shader, vert), id(inspector))
    if key not in _KEPT:
        checker = Checker(inspector)
        (result,) = checker.run([Target(shader, against, vert, map=maps)])
        _KEPT.clear()           # one session, one shader: the latest check is the one asked for
        _KEPT[key] = (checker, result, check_json([result])["shaders"][0])
        _NAMES[(shader, against, vert, maps)] = result.correspondence
    return _KEPT[key]


def names(inspector, shader: str, against: str, vert: str | None = None, maps: tuple = ()):
    """A copy's names for the paper's (a ``Correspondence``), from its latest check: a save does not wait
    for a check to start the page's scene and sliders (the paper's view checks it again)."""
    if (shader, against, vert, maps) not in _NAMES:
        checked(inspector, shader, against, maps, vert)
    return _NAMES[(shader, against, vert, maps)]


def step_of(c: ShaderCheck, variable: str | None) -> StepCheck | None:
    """The paper step the page's variable is: by the shader's own name for it, or by the paper's."""
    return next((s for s in c.steps if variable in (s.name, s.variable) and (s.line or s.results)), None)


#: the probe name that stands for the page's own scene (its held and swept inputs)
PAGE = "page"


def against(inspector, *, shader: str, against: str, variable: str | None = None, probe: str | None = None,
            hit: int | None = None, component: int = 0, maps: list | None = None, vert: str | None = None, scene: str | None = None,
            **page) -> dict:
    """The check's view of the shader, and the chosen step beside its paper in one probe scene.

    Args:
        shader, vert: the checked files (or bundled names); against: whose paper.
        variable: the page's variable (the shader's name, or the paper's).
        probe: the probe scene to show (default: where the step first fails, else where it comes closest);
            "page": the page's own scene, `page` (``set``, ``vary``, ``vary_y``, ``textures``, ``size``) with
            `scene`, the paper worked from it (in the paper's names, by the check's mapping).
        hit: the run of a step in a loop, in that probe scene (default: the one its verdict weighs most).
        component: the component shown in false colour.
        maps: [[paper, student], …] as ``--map`` gives them.

    Returns:
        {"against", "check" (the shader's entry of ``check --json``), "step": None or {"variable",
        "student", "probe", "hit", "probes", "verdict", "unit", "size", "components", "component", "range",
        "gpu_image", "paper_image", "error_image", "error_range", "gpu", "paper" (base64 float64),
        "error_ulp", "error_abs", "tolerance_abs" (base64 float64), "compared", "failing" (base64 uint8)},
        "note": why no step is shown}.
    """
    given = tuple(tuple(m) for m in (maps or ()))
    checker, c, doc = checked(inspector, shader, against, given, vert)
    out = {"against": against, "check": doc, "step": None, "note": None}
    step = step_of(c, variable)
    if step is None:
        out["note"] = (f"`{variable}` is not a step of {against}'s paper (nor the shader's name for one): "
                       f"choose one of {', '.join(s.name for s in c.steps)}")
        return out
    if step.stage != "fragment" or not step.results:
        out["note"] = (f"`{step.name}` is judged per vertex: the table has its verdict" if step.stage != "fragment"
                       else f"`{step.name}`: {step.problem or 'no value to show'}")
        return out
    if probe == PAGE and vert is None:
        shown = ProbeResult(PAGE, step.runs if step.runs > 1 else None, None)
        captured, want = on_page(inspector, c, step, shader, against, shown.hit, scene, page)
    else:
        chosen = [r for r in step.results if r.probe == probe]
        shown = next((r for r in chosen if r.hit == hit), None) or (
            max(chosen, key=lambda r: (not r.verdict.passed, r.verdict.used)) if chosen else None) \
            or step.first_failure or step.worst
        captured, want = checker.beside(step, shown.probe, shown.hit)
    out["step"] = beside(step, shown, captured, want, component)
    out["step"]["probes"] = [{"probe": r.probe, "hit": r.hit, "passed": r.verdict.passed} for r in step.results]
    if vert is None:
        out["step"]["probes"].insert(0, {"probe": PAGE, "hit": None, "passed": out["step"]["verdict"]["passed"]
                                         if shown.probe == PAGE else None})
    return out


def on_page(inspector, c: ShaderCheck, step: StepCheck, shader: str, against: str, hit: int | None,
            scene: str | None, page: dict):
    """A step's values in the page's own scene, and the paper's there: for a copy, the page's inputs in the
    paper's names (the check's mapping) over the bundled shader's own scene."""
    name, line = inspected(step)
    insp = inspector.inspect(shader, name, line=line, hit=hit, scene=scene, **page)
    if c.correspondence is None:
        inputs = papers.Inputs.of_inspection(insp)
    else:
        own = bundled_stages(against).fragment
        given = SceneSpec(*(dict(page.get(k) or {}) for k in ("set", "vary", "vary_y", "textures")), insp.size)
        if scene is not None:
            given = given.merged_over(load_scene(scene).spec)
        spec = c.correspondence.back(given).merged_over(own.default_scene)
        spec.size = insp.size
        inputs = papers.Inputs.of_scene(resolve(own.info, spec))
    runs = papers.paper_of(against).evaluate(inputs).runs(step.variable)
    return Captured(insp.values, insp.frame.captured, insp.gtype, insp.renderer, insp), runs[(hit or 1) - 1]


def inspected(step: StepCheck) -> tuple[str, int | None]:
    """What the page inspects for a step, and after which line: the student's variable as it is, one line's
    assignment of it (``result@16``) after that line, a sub-expression after its line.

    Raises:
        UsageError: a helper's value per call (``lambert()#2``), which only a probe scene's trace shows.
    """
    plain = re.fullmatch(r"([A-Za-z_][\w.\[\]]*?)(?:@(\d+))?", step.name)
    if plain is None and QUALIFIED.search(step.name) and not re.search(r"[\s+*/-]", step.name):
        raise UsageError(f"`{step.name}` is a helper's value in one call: choose a probe scene to see it.")
    if plain is None:
        return step.name, step.line                 # a step inside an expression: after its line
    return plain.group(1), int(plain.group(2)) if plain.group(2) else None


def beside(step: StepCheck, shown, captured, want, component: int) -> dict:
    """The GPU's values, the paper's and the error of one step in one probe scene, as the verdict judged them."""
    values = captured.values
    h, w, count = values.shape
    verdict = judge(values, captured.captured, want.value, want.reached)
    err, unit, tol = pixel_errors(values, want.value)
    expected = want.value.expected(values.shape).astype(np.float64)
    reached = np.ones((h, w), bool) if want.reached is None else np.broadcast_to(want.reached == 1, (h, w))
    compared = captured.captured & reached & np.isfinite(tol)
    failing = np.zeros((h, w), np.uint8)
    for x, y in verdict.failing:
        failing[y, x] = 1
    k = min(max(int(component), 0), count - 1)
    ok = np.full((h, w), State.OK, np.uint8)
    gpu_v, paper_v = values[..., k].astype(np.float64), expected[..., k]
    lo, hi = finite_range(np.concatenate([gpu_v[captured.captured], paper_v[reached]]))
    gpu_img, _, _ = false_colour(gpu_v, ok, (lo, hi), captured.captured)
    paper_img, _, _ = false_colour(paper_v, ok, (lo, hi), reached)
    with np.errstate(divide="ignore", invalid="ignore"):
        ulps = np.where(compared, err / unit, np.nan)
    e_lo, e_hi = finite_range(ulps[compared])
    error_img, _, _ = false_colour(ulps, ok, (0.0, e_hi) if e_hi is not None else None, compared)
    names = captured.gtype.component_names() if captured.gtype else [None] * count

    def b64(a: np.ndarray, dtype=np.float64) -> str:
        return base64.b64encode(np.ascontiguousarray(a, dtype).tobytes()).decode()
    return {"variable": step.variable, "student": step.name, "line": step.line, "probe": shown.probe,
            "hit": shown.hit, "unit": "ULP", "size": [w, h],
            "components": [n or (captured.gtype.name if captured.gtype else "?") for n in names], "component": k,
            "verdict": {"passed": verdict.passed, "max_error_ulp": verdict.max_error_ulp,
                        "max_error_abs": verdict.max_error_abs, "error_ulp": verdict.error_ulp,
                        "error_abs": verdict.error_abs, "tolerance_ulp": verdict.tolerance_ulp,
                        "tolerance_abs": verdict.tolerance_abs, "failing": len(verdict.failing),
                        "compared": verdict.compared, "worst": list(verdict.worst) if verdict.worst else None},
            "range": [lo, hi], "error_range": [0.0 if e_hi is not None else None, e_hi],
            "gpu_image": png_data_url(gpu_img), "paper_image": png_data_url(paper_img),
            "error_image": png_data_url(error_img), "gpu": b64(values), "paper": b64(expected),
            "error_abs": b64(err), "error_ulp": b64(np.where(np.isfinite(err), err / unit, err)),
            "tolerance_abs": b64(tol), "captured": b64(captured.captured, np.uint8),
            "compared": b64(compared, np.uint8), "failing": b64(failing, np.uint8)}

