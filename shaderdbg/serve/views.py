"""What the page asks the render worker for, as JSON-ready dicts: the session, a frame, a pixel's trace.

These run inside the worker process (``worker.py``), on its one Inspector.
"""

from __future__ import annotations

import base64
import io
import os
import traceback

import numpy as np

from ..errors import CompileError, ShaderDbgError
from ..pipeline.inspector import Inspector
from ..pipeline.shader import load
from ..report import data as report
from ..report.heatmap import colormap
from ..report.trace import produced, trace_json
from ..scene.file import load_scene
from ..types import State

#: colours of the pixels without a finite value in the false-colour frame
NAN_RGB, POS_INF_RGB, NEG_INF_RGB, NO_VALUE_RGB = (255, 0, 255), (255, 255, 255), (0, 0, 0), (48, 48, 48)


def new_inspector(renderer: str | None) -> Inspector:
    return Inspector(renderer)


def run(inspector: Inspector, op: str, args: dict) -> tuple[str, dict]:
    """One operation: ("ok", result), or ("error", what went wrong) — never an exception."""
    try:
        return "ok", OPERATIONS[op](inspector, **args)
    except ShaderDbgError as e:
        return "error", error_json(e)
    except Exception as e:       # a bug of ours: the page says so, the worker keeps serving
        return "error", {"error": f"internal error: {type(e).__name__}: {e}", "kind": "internal",
                         "detail": traceback.format_exc(), "line": None}


def error_json(e: ShaderDbgError) -> dict:
    """An error for the page: its one line, its detail, and the user's own line for a compile error."""
    return {"error": e.message, "detail": e.detail, "kind": type(e).__name__,
            "line": e.line if isinstance(e, CompileError) else None, "exit_code": e.exit_code}


def session(inspector: Inspector, *, shader: str, vert: str | None = None, scene: str | None = None) -> dict:
    """The shader's source, its variables (as ``vars``), its inputs and uniforms with their held values."""
    sh = load(shader, "fragment")
    spec = sh.default_scene
    if scene is not None:          # the scene file's entries over the bundled shader's own
        given = load_scene(scene)
        spec = given.spec.merged_over(spec)
        if not given.sized:
            spec.size = sh.default_scene.size
    inputs = []
    for v in sh.info.globals:
        if v.storage not in ("in", "uniform") or v.name in (sh.legacy.names if sh.legacy else {}):
            continue
        kind = "texture" if v.type.startswith(("sampler", "isampler", "usampler")) else \
            {"in": "input", "uniform": "uniform"}[v.storage]
        held = spec.textures.get(v.name) if kind == "texture" else spec.set.get(v.name)
        inputs.append({"name": v.name, "kind": kind, "type": v.full_type,
                       "value": "" if held is None else _text(held),
                       "vary": _range_text(spec.vary.get(v.name)), "vary_y": _range_text(spec.vary_y.get(v.name))})
    return {"shader": sh.name, "source": sh.source, "variables": report.vars_rows(sh.info, sh.legacy),
            "inputs": inputs, "outputs": _outputs(sh), "size": list(spec.size), "vert": vert, "scene": scene,
            "colour_bar": png_data_url(colour_bar())}


def _outputs(sh) -> list[str]:
    outs = [v.name for v in sh.info.globals if v.storage == "out"]
    return outs or (["gl_FragColor"] if sh.legacy is not None else [])


def _text(value) -> str:
    if isinstance(value, (list, tuple)):
        return ",".join(_text(v) for v in value)
    return str(value)


def _range_text(pair) -> str:
    return "" if pair is None else (pair if isinstance(pair, str) else f"{_text(pair[0])}:{_text(pair[1])}")


def frame(inspector: Inspector, *, shader: str, variable: str, component: int = 0, vert: str | None = None,
          scene: str | None = None, set: dict | None = None, vary: dict | None = None, vary_y: dict | None = None,
          textures: dict | None = None, size: str | None = None, colour: str | None = None) -> dict:
    """The variable's value at every pixel: a false-colour PNG of one component with its range, the
    frame's actual colour (the output `colour`) as a PNG, and the raw values for hovering.

    Returns:
        {"variable", "type", "components", "component", "size", "range", "heatmap", "colour",
        "values" (base64 float32, (H, W, C), row 0 = GL's bottom row), "states" (base64 uint8), "stats"}.
    """
    scene_args = {"set": set, "vary": vary, "vary_y": vary_y, "textures": textures, "size": size,
                  "vert": vert, "scene": scene}
    insp = inspector.inspect(shader, variable, **scene_args)
    if insp.per_vertex:
        raise ShaderDbgError(f"'{variable}' is a vertex-stage value: the page shows fragment values.")
    gtype = insp.gtype
    values = np.zeros(insp.states.shape + (1,), np.float32) if gtype is None else insp.values.astype(np.float32)
    count = values.shape[2]
    component = min(max(int(component), 0), count - 1)
    states = insp.states.astype(np.uint8)
    picture, lo, hi = false_colour(values[..., component], states)
    result = {"variable": insp.variable, "type": gtype.name if gtype else None,
              "components": [n or (gtype.name if gtype else "?") for n in gtype.component_names()] if gtype else ["?"],
              "component": component, "size": list(insp.size), "range": [lo, hi], "heatmap": png_data_url(picture),
              "colour": None, "colour_variable": None, "shader": insp.shader,
              "values": base64.b64encode(np.ascontiguousarray(values).tobytes()).decode(),
              "states": base64.b64encode(states.tobytes()).decode(),
              "state_labels": {int(s): s.label for s in State}, "stats": report.stats(insp)}
    if colour:
        shown = insp if colour == variable else inspector.inspect(shader, colour, **scene_args)
        if not shown.per_vertex and shown.gtype is not None:
            result["colour"] = png_data_url(actual_colour(shown.values, shown.states))
            result["colour_variable"] = colour
    return result


def false_colour(v: np.ndarray, states: np.ndarray) -> tuple[np.ndarray, float | None, float | None]:
    """One component as a viridis picture (top row first), over its finite range where the probe ran.

    Returns:
        (RGB uint8 (H, W, 3), lo, hi); lo and hi are None when no pixel has a finite value.
    """
    ran = (states == State.OK) | (states == State.DISCARDED)
    finite = ran & np.isfinite(v)
    lo = float(v[finite].min()) if finite.any() else None
    hi = float(v[finite].max()) if finite.any() else None
    t = np.zeros(v.shape) if lo is None or hi == lo else (np.where(finite, v, lo) - lo) / (hi - lo)
    rgb = colormap(np.where(finite, t, 0.5 if lo is not None and hi == lo else t)).copy()
    rgb[ran & np.isnan(v)] = NAN_RGB
    rgb[ran & (v == np.inf)] = POS_INF_RGB
    rgb[ran & (v == -np.inf)] = NEG_INF_RGB
    rgb[~ran] = NO_VALUE_RGB
    return rgb[::-1], lo, hi


def actual_colour(values: np.ndarray, states: np.ndarray) -> np.ndarray:
    """The output as the screen would show it: RGB clamped to [0, 1] (a scalar as grey), top row first."""
    v = np.nan_to_num(values.astype(np.float64), nan=0.0, posinf=1.0, neginf=0.0)
    rgb = np.repeat(v[..., :1], 3, axis=2) if v.shape[2] < 3 else v[..., :3]
    rgb = np.rint(np.clip(rgb, 0.0, 1.0) * 255).astype(np.uint8)
    rgb[states != State.OK] = 0
    return rgb[::-1]


def colour_bar(height: int = 128, width: int = 12) -> np.ndarray:
    """The false-colour scale, the maximum at the top."""
    return np.ascontiguousarray(np.broadcast_to(colormap(np.linspace(1.0, 0.0, height))[:, None, :],
                                                (height, width, 3)))


def png_data_url(rgb: np.ndarray) -> str:
    from PIL import Image
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb), "RGB").save(out, format="PNG")
    return "data:image/png;base64," + base64.b64encode(out.getvalue()).decode()


def trace(inspector: Inspector, *, shader: str, x: int, y: int, line: int | None = None, vert: str | None = None,
          scene: str | None = None, set: dict | None = None, vary: dict | None = None, vary_y: dict | None = None,
          textures: dict | None = None, size: str | None = None) -> dict:
    """A pixel's run: its steps (``trace --json``), what each produced, the locals, each line's values.

    Returns:
        {"trace": trace_json, "produced": [one line per step], "locals": [...], "hints": {line: text},
        "source": the shader's source}.
    """
    traced = inspector.trace(shader, at=[(int(x), int(y))], set=set, vary=vary, vary_y=vary_y,
                             textures=textures, size=size, scene=scene, vert=vert)
    steps = traced.steps(int(x), int(y))
    hints: dict[int, list[str]] = {}
    for s in steps:
        hints.setdefault(s.line, []).append(produced(s))
    found = traced.locals(int(x), int(y), line)
    return {"trace": trace_json(traced, int(x), int(y)), "produced": [produced(s) for s in steps],
            "locals": [{"name": n, "type": s.gtype.name if s.gtype else None, "line": s.line, "step": s.index,
                        "text": report.format_value(s.value, s.gtype) if s.gtype else "",
                        **report.value_json(s.value, s.bits)} for n, s in found.items()],
            "hints": {str(k): "; ".join(v) for k, v in hints.items()}, "source": traced.source}


def ping(inspector: Inspector) -> dict:
    """The worker's process id (a restarted worker has a new one)."""
    return {"pid": os.getpid()}


def grade(inspector: Inspector, submission: str, against: str, maps: dict) -> dict:
    """One submission's row of ``shaderdbg grade``, checked here in the worker: a shader that crashes
    or hangs the driver costs its own row, never the batch."""
    from ..check.run import Checker  # the check modules load only in a grading worker
    from ..check.targets import Target
    from ..report.student import grade_row
    try:
        (checked,) = Checker(inspector).run([Target(submission, against, map=maps)])
        return grade_row(submission, checked)
    except CompileError as e:
        return grade_row(submission, None, f"does not compile: {e.message}")
    except ShaderDbgError as e:
        return grade_row(submission, None, e.message)


OPERATIONS = {"session": session, "frame": frame, "trace": trace, "ping": ping, "grade": grade}
