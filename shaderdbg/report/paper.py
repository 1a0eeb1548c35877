"""The paper for people and programs: check tables, GPU beside paper per pixel, tangent steps; and their JSON."""

from __future__ import annotations

import numpy as np

from ..check.verdicts import ShaderCheck, StepCheck, Timings
from ..compare.approx import Approx
from ..compare.paper.registry import RAN, Step
from ..compare.paper.tangent import FaceTangent, TriangleTangent
from ..compare.verdict import Verdict, judge, ulp_unit
from ..pipeline.results import Inspection
from ..types import State
from . import student
from .data import format_value, number
from .richfit import keep_whole

SHOWN_PIXELS = 8


# -- check ---------------------------------------------------------------------------------------


def _verdict_json(v: Verdict) -> dict:
    return {"passed": v.passed, "compared": v.compared, "undefined": v.undefined,
            "error_ulp": number(v.error_ulp), "error_abs": number(v.error_abs),
            "tolerance_ulp": number(v.tolerance_ulp), "tolerance_abs": number(v.tolerance_abs),
            "used": number(v.used), "max_error_ulp": number(v.max_error_ulp),
            "max_error_abs": number(v.max_error_abs),
            "worst": None if v.worst is None else {"x": v.worst[0], "y": v.worst[1]},
            "failing_count": len(v.failing), "failing": [list(p) for p in v.failing[:64]],
            "reach_mismatch": v.reach_mismatch}


def _step_json(s: StepCheck) -> dict:
    worst = s.worst
    out = {"variable": s.variable, "step": s.variable, "student": s.name if s.line else None, "stage": s.stage,
           "line": s.line, "function": s.within, "type": s.type, "ops": list(s.ops),
           "runs": s.runs, "passed": s.passed, "problem": s.problem}
    summary = _verdict_json(worst.verdict) if worst else {}
    for key in ("error_ulp", "error_abs", "tolerance_ulp", "tolerance_abs", "used"):
        out[key] = summary.get(key)
    out["max_error_ulp"] = number(max((r.verdict.max_error_ulp for r in s.results), default=0.0))
    out["max_error_abs"] = number(max((r.verdict.max_error_abs for r in s.results), default=0.0))
    # the verdict judges each pixel's absolute error against its absolute tolerance: that is the unit that decides
    out["max_error"] = None if worst is None else number(worst.verdict.error_abs)
    out["tolerance"] = None if worst is None else number(worst.verdict.tolerance_abs)
    out["unit"] = "absolute"
    out["worst_at"] = None if worst is None or worst.verdict.worst is None else {
        "probe": worst.probe, "hit": worst.hit, "x": worst.verdict.worst[0], "y": worst.verdict.worst[1]}
    out["worst"] = student.worst_json(s)
    out["verdict"] = "pass" if s.passed else "fail"
    out["probes"] = [{"probe": r.probe, "hit": r.hit, **_verdict_json(r.verdict)} for r in s.results]
    return out | student.carried_json(s)


def _failure_json(c: ShaderCheck) -> dict | None:
    step = c.first_failure
    if step is None:
        return None
    r = step.first_failure
    return {"variable": step.variable, "step": step.variable, "student": step.name if step.line else None,
            "diagnosis": c.diagnosis.text if c.diagnosis else None,
            "stage": step.stage, "source": c.sources.get(step.stage),
            "line": step.line, "function": step.within, "problem": step.problem,
            "probe": r.probe if r else None, "hit": r.hit if r else None,
            "pixels": [list(p) for p in r.verdict.failing[:64]] if r else [],
            "pixel_count": len(r.verdict.failing) if r else 0}


def check_json(checks: list[ShaderCheck], timings: Timings | None = None) -> dict:
    """Every checked shader as JSON (docs/how-to/check.md lists the keys).

    Args:
        checks: from ``Checker.run``.
        timings: added under "timings" when given.

    Returns:
        {"passed", "renderer", "shaders": [{"shader", "against", "sources", "passed", "first_failure",
        "probes", "steps"}], "timings"?}; non-finite numbers as "inf"/"nan". A vertex step's
        pixels are [vertex, 0].
    """
    out = {"passed": all(c.passed for c in checks),
           "renderer": next((c.renderer for c in checks if c.renderer), None),
           "shaders": [{"shader": c.shader, "against": c.against, "sources": c.sources, "passed": c.passed,
                        "first_failure": _failure_json(c),
                        "probes": [{"name": p.name, "note": p.note, "size": list(p.spec.size),
                                    **({"mesh": p.mesh} if p.mesh else {})} for p in c.probes],
                        "steps": [_step_json(s) for s in c.steps], **student.student_json(c)} for c in checks]}
    if timings is not None:
        out["timings"] = timings_json(timings)
    return out


def timings_json(t: Timings) -> dict:
    return {"total_s": t.total, "compile_s": t.compile, "link_s": t.link, "jit_s": t.jit, "draw_s": t.draw,
            "readback_s": t.readback, "paper_s": t.paper, "other_s": t.other, "programs": t.programs,
            "inspections": t.inspections}


def timings_text(t: Timings, shaders: int) -> str:
    return (f"checked {shaders} shaders ({t.programs} programs, {t.inspections} inspections) in {t.total:.2f} s: "
            f"compile {t.compile:.2f} s (link {t.link:.2f} s + first-draw JIT {t.jit:.2f} s), "
            f"draw {t.draw:.2f} s, readback {t.readback:.2f} s, paper {t.paper:.2f} s, "
            f"other (Python) {t.other:.2f} s")


def _ulps(x: float) -> str:
    if not np.isfinite(x):
        return "undefined" if np.isinf(x) else "—"
    return f"{x:.3g}"


def _steps(absolute: float, paper) -> str:
    """An absolute error, and how many float32 steps it is at the paper's value: `2.4e-07 (4 steps)`."""
    if paper is None or not np.isfinite(absolute):
        return _ulps(absolute)
    finite = [abs(float(v)) for v in paper if isinstance(v, (int, float)) and np.isfinite(v)]
    step = float(np.spacing(np.float32(max(finite, default=0.0))))
    return f"{absolute:.2g} ({absolute / step:.3g} steps)"


def _pixels_text(pixels: list[tuple[int, int]], total: int, vertices: bool = False) -> str:
    shown = " ".join(str(x) if vertices else f"({x}, {y})" for x, y in pixels[:SHOWN_PIXELS])
    return shown + (" …" if total > SHOWN_PIXELS else "")


def failure_text(c: ShaderCheck) -> str:
    """One line: the first step that diverges, its line, the probe and the pixels; or that all passed."""
    step = c.first_failure
    if step is None:
        return f"PASS: {c.shader}: every step within its budget in {len(c.probes)} probe scenes."
    where = (f"line {step.line}" + (f", in `{step.within}`" if step.within else "")) if step.line else "no line"
    if step.stage == "vertex":
        where = f"vertex stage, {where} of {c.sources.get('vertex')}"
    named = f"`{step.variable}`" + (f" (`{step.student}`)" if step.student else "")
    diagnosis = student.diagnosis_text(c)
    said = f"\n{diagnosis}" if diagnosis else ""
    if step.problem:
        return f"FAIL: {c.shader}: the first step that diverges is {named} ({where}): {step.problem}{said}"
    r = step.first_failure
    v = r.verdict
    hit = f", run {r.hit}" if r.hit else ""
    what = "reached where the paper says it is not (or the reverse)" if v.reach_mismatch else (
        f"error up to {_ulps(v.max_error_ulp)} ULP ({v.max_error_abs:.3g} absolute)")
    per_vertex = step.stage == "vertex"
    units, frame = ("vertices", "vertex indices") if per_vertex else ("pixels", "GL window coordinates")
    beside = ""
    if r.samples:
        x, y, gpu, paper = r.samples[0]
        beside = f"; at ({x}, {y}) the GPU has {student.vector_text(gpu)}, the paper {student.vector_text(paper)}"
    return (f"FAIL: {c.shader}: the first step that diverges is {named} ({where}), probe "
            f"'{r.probe}'{hit}: {len(v.failing)} of {v.compared + v.reach_mismatch} {units}, {what}; "
            f"at {_pixels_text(v.failing, len(v.failing), per_vertex)} [{frame}]{beside}{said}")


def _named(s: StepCheck) -> str:
    return s.variable + (f" ({s.student})" if s.student else "")


def print_check(console, c: ShaderCheck) -> None:
    """A rich table: per step its line, worst error and tolerance (ULP and absolute), share used, verdict."""
    from rich import box  # only where a person reads the output or an image is asked for
    from rich.table import Table
    from rich.text import Text
    against = "its own paper" if c.against == c.shader else f"the paper of {c.against}"
    title = (f"{c.shader} against {against}: {len(c.steps)} steps × {len(c.probes)} probe scenes "
             f"({', '.join(p.name for p in c.probes)})")
    staged = "vertex" in c.sources
    if staged:
        title += f"; the vertex stage {c.sources['vertex']} per vertex, then {c.sources['fragment']} per pixel"
    student.print_mapping(console, c)
    table = Table(box=box.SIMPLE_HEAD, title=title, title_justify="left", pad_edge=False, collapse_padding=True)
    if staged:
        table.add_column("stage", no_wrap=True)
    table.add_column("variable", no_wrap=True)
    table.add_column("line", justify="right", no_wrap=True)
    table.add_column("error/tolerance", justify="right", no_wrap=True)
    table.add_column("worst in", no_wrap=True, overflow="ellipsis")
    table.add_column("verdict", no_wrap=True)
    for s in c.steps:
        w = s.worst
        first = [s.stage[:4]] if staged else []
        if w is None:
            gone = Text("missing", style="red") if s.problem or not s.passed else Text("in an expression",
                                                                                          style="yellow")
            table.add_row(*first, _named(s), str(s.line or "—"), "—", "—", gone)
            continue
        v = w.verdict
        used = f"{100 * v.used:.0f}%" if v.used < 10 else f"{min(v.used, 999):.0f}×"
        verdict = Text(f"ok {used}", style="green") if s.passed else Text(f"FAIL {used}", style="bold red")
        table.add_row(*first, _named(s), str(s.line or "—"), f"{v.error_abs:.2g}/{v.tolerance_abs:.2g}",
                      w.probe + (f" #{w.hit}" if w.hit else ""), verdict)
    console.print(keep_whole(table, "line", "error/tolerance", "worst in", "verdict"))    # numbers never split
    console.print(Text("error/tolerance: absolute, at the pixel that used most of its budget; verdict: the "
                       "share of the GLSL 4.60 budget used (ULPs in --json)", style="dim"))
    for line in student.carried_lines(c):
        console.print(Text(line, style="yellow"))
    if c.correspondence is not None or not c.passed:
        student.print_values(console, c)
    console.print(Text(failure_text(c), style="green" if c.passed else "bold red"))


# -- inspect --paper --------------------------------------------------------------------------------


def paper_run(runs: list[Step], hit: int | None) -> Step:
    """The run of a step an inspection captured: the `hit`-th, or the last."""
    return runs[(hit or len(runs)) - 1] if 0 < (hit or len(runs)) <= len(runs) else runs[-1]


def side_by_side(insp: Inspection, step: Step, pixels: list[tuple[int, int]]) -> tuple[Verdict, list[dict]]:
    """The GPU's and the paper's value at each pixel, with the error and tolerance in ULP and absolute.

    Returns:
        (the verdict over every rendered pixel, one dict per pixel).
    """
    value: Approx = step.value
    h, w = insp.states.shape
    c = insp.values.shape[-1]
    verdict = judge(insp.values, insp.frame.captured, value, step.reached, insp.states != State.NOT_RENDERED)
    expected = value.expected((h, w, c))
    tol = value.tolerance((h, w))
    unit = ulp_unit(np.maximum(np.broadcast_to(value.mag, (h, w)),
                               np.linalg.norm(np.nan_to_num(expected.astype(np.float64)), axis=-1)))
    rows = []
    for x, y in pixels:
        p = insp.at(x, y)
        reached = RAN if step.reached is None else int(step.reached[y, x])
        err = None if p.value is None else float(np.max(np.abs(p.value.astype(np.float64) - expected[y, x])))
        ok = (x, y) not in verdict.failing
        rows.append({"x": x, "y": y, "state": p.state.label,
                     "gpu": None if p.value is None else [number(v) for v in p.value],
                     "paper": [number(v) for v in expected[y, x]] if reached != 0 else None,
                     "error_ulp": None if err is None else number(err / unit[y, x]),
                     "error_abs": None if err is None else number(err),
                     "tolerance_ulp": number(tol[y, x] / unit[y, x]), "tolerance_abs": number(tol[y, x]),
                     "ok": ok})
    return verdict, rows


def print_side_by_side(console, insp: Inspection, step: Step, pixels: list[tuple[int, int]]) -> None:
    """A rich table of GPU and paper per pixel, and the verdict over the whole frame."""
    from rich import box  # only where a person reads the output or an image is asked for
    from rich.table import Table
    from rich.text import Text
    verdict, rows = side_by_side(insp, step, pixels)
    table = Table(box=box.SIMPLE_HEAD, title=f"`{insp.variable}` in {insp.shader}: GPU beside the paper "
                  f"(ops: {', '.join(sorted(step.ops)) or 'none'})", title_justify="left")
    for col in ("x", "y", "state", "GPU", "paper", "error", "tolerance", "verdict"):
        table.add_column(col, justify="right" if col in ("x", "y", "error", "tolerance") else "left")
    for r in rows:
        gpu = format_value(None if r["gpu"] is None else np.array(r["gpu"], np.float32), insp.gtype)
        paper = "not run" if r["paper"] is None else format_value(np.array(r["paper"], np.float32), insp.gtype)
        table.add_row(str(r["x"]), str(r["y"]), r["state"], gpu, paper,
                      "—" if r["error_abs"] is None else _steps(float(r["error_abs"]), r["paper"]),
                      _steps(float(r["tolerance_abs"]), r["paper"]),
                      Text("ok", style="green") if r["ok"] else Text("FAIL", style="bold red"))
    console.print(keep_whole(table, "verdict"))
    console.print(Text("error, tolerance: absolute, and in float32 steps at the paper's value (its ULP)",
                       style="dim"))
    console.print(Text(whole_frame_text(verdict), style="green" if verdict.passed else "bold red"))


def whole_frame_text(verdict: Verdict) -> str:
    """The verdict over a frame in words: the tolerance is a budget per pixel, so the largest error anywhere may
    exceed the budget of the pixel nearest to failing and still pass."""
    whole = (f"whole frame: {verdict.compared} pixels compared, each against its own budget (the tolerance is "
             f"per pixel: it grows with the operands' magnitude); the pixel that used most of its budget has error "
             f"{verdict.error_abs:.3g} of its {verdict.tolerance_abs:.3g} (absolute; {_ulps(verdict.error_ulp)} of "
             f"{_ulps(verdict.tolerance_ulp)} ULP of the operands' magnitude, the budget's unit)")
    if verdict.max_error_abs > verdict.tolerance_abs:
        whole += f"; the largest error, {verdict.max_error_abs:.3g}, is at a pixel with a larger budget"
    return whole + (": ok" if verdict.passed else f": {len(verdict.failing)} pixels FAIL")


def paper_json(insp: Inspection, step: Step, pixels: list[tuple[int, int]]) -> dict:
    """The ``paper`` part of ``inspect --paper --json``."""
    verdict, rows = side_by_side(insp, step, pixels)
    return {"ops": sorted(step.ops), "verdict": _verdict_json(verdict), "pixels": rows}


# -- tangent --------------------------------------------------------------------------------------


def _vec(v) -> str:
    return "(" + ", ".join(f"{float(x) + 0.0:g}" for x in np.ravel(v)) + ")"


def _list(v) -> list:
    return [number(float(x) + 0.0) for x in np.ravel(v)]


def tangent_json(face: FaceTangent, formula: TriangleTangent, printed: TriangleTangent) -> dict:
    """The tangent steps as JSON.

    Args:
        face: ``tangent.face_tangent``'s steps.
        formula, printed: ``tangent.triangle_tangent`` corrected and as printed.

    Returns:
        {"E21": {"xyz", "uv"}, "E31", "edge", "T_raw", "T", "N_raw", "N", "B", "M_wt" (rows),
        "formula", "as_printed", "notes"}.
    """
    def triangle(t: TriangleTangent) -> dict:
        return {"v1": _list(t.v1), "v2": _list(t.v2), "st1": _list(t.st1), "st2": _list(t.st2),
                "det": number(float(t.det) + 0.0), "coef": number(float(t.coef)), "tangent": _list(t.tangent)}
    return {"E21": {"xyz": _list(face.e21[0]), "uv": _list(face.e21[1])},
            "E31": {"xyz": _list(face.e31[0]), "uv": _list(face.e31[1])},
            "edge": face.edge, "T_raw": _list(face.t_raw), "T": _list(face.t), "N_raw": _list(face.n_raw),
            "N": _list(face.n), "B": _list(face.b), "M_wt": [_list(row) for row in face.m_wt],
            "formula": triangle(formula), "as_printed": triangle(printed), "notes": face.notes}


def tangent_lines(face: FaceTangent, formula: TriangleTangent, printed: TriangleTangent) -> list[str]:
    """The handout's steps for this triangle, one line each, with every number filled in."""
    (e21, uv21), (e31, uv31) = face.e21, face.e31
    xyz, uv = (e21, uv21) if face.edge == "E21" else (e31, uv31)
    rows = [" ".join(f"{float(x) + 0.0:>5g}" for x in row) for row in face.m_wt]
    lines = [
        "Step 1: edge vectors (xyz & uv)",
        f"  E21 = V2 - V1 = {_vec(e21)} & {_vec(uv21)}",
        f"  E31 = V3 - V1 = {_vec(e31)} & {_vec(uv31)}",
        f"Step 2: T = {face.edge}.xyz / {face.edge}.u = {_vec(xyz)} / {float(uv[0]) + 0.0:g} = {_vec(face.t_raw)}",
        f"  T = normalize(T) = {_vec(face.t)}",
        f"Step 3: N = E21 x E31 = {_vec(face.n_raw)}",
        f"  N = normalize(N) = {_vec(face.n)}",
        f"Step 4: B = T x N = {_vec(face.b)}",
        "Step 5: M_wt, rows T, B, N:",
        *[f"  ( {r} )" for r in rows],
        "The handout's per-triangle formula (generatTangent, st2 from s[3]):",
        f"  st1 = {_vec(formula.st1)}, st2 = {_vec(formula.st2)}, "
        f"coef = 1 / (st1.s*st2.t - st2.s*st1.t) = 1 / {float(formula.det) + 0.0:g} = {float(formula.coef):g}",
        f"  tangent = coef * (v1*st2.t - v2*st1.t) = {_vec(formula.tangent)}",
        "As printed in the handout (st2 from s[2] again, a copy of st1):",
        f"  st2 = {_vec(printed.st2)}, det = {float(printed.det) + 0.0:g}, coef = {float(printed.coef):g}, "
        f"tangent = {_vec(printed.tangent)}",
    ]
    return lines + [f"note: {n}" for n in face.notes]
