"""What the page asks the render worker for, as JSON-ready dicts: the session, a frame, a pixel's trace.

These run inside the worker process (``worker.py``), on its one Inspector.
"""

from __future__ import annotations

import base64
import contextlib
import functools
import os
import re
import traceback

import numpy as np

from .. import resources as shipped
from ..errors import CompileError, ShaderDbgError
from ..legacy.builtins import PREFIX
from ..pipeline.inspector import Inspector
from ..pipeline.shader import load
from ..report import data as report
from ..report.trace import produced, trace_json
from ..scene.file import load_scene
from ..types import State, glsl_type
from .pictures import actual_colour, colour_bar, false_colour, png_data_url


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


def session(inspector: Inspector, *, shader: str, vert: str | None = None, scene: str | None = None,
            against: str | None = None, maps: tuple = ()) -> dict:
    """The shader's source, its variables (as ``vars``), its inputs and uniforms with their held values (a
    struct's or an array's by each field's ``--set`` path), and each number's slider range.

    A copy checked against a paper (`against`) starts from the paper's default scene in the copy's own
    names (as the check matched them), unless a scene file is given.
    """
    sh = load(shader, "fragment")
    spec = sh.default_scene
    names = _matched(inspector, shader, vert, against, maps)
    if scene is not None:          # the scene file's entries over the bundled shader's own
        given = load_scene(scene)
        spec = given.spec.merged_over(spec)
        if not given.sized:
            spec.size = sh.default_scene.size
    elif names is not None:
        spec = names.spec(_probe_scenes(against)[0].spec).merged_over(spec)
    known = _probed(against or shader, spec, names)
    inputs = []
    for v in sh.info.globals:
        if v.storage not in ("in", "uniform") or v.name in (sh.legacy.names if sh.legacy else {}):
            continue
        kind = "texture" if v.type.startswith(("sampler", "isampler", "usampler")) else \
            {"in": "input", "uniform": "uniform"}[v.storage]
        for path, gtype in _paths(sh.info, v, spec) if kind != "texture" else [(v.name, None)]:
            inputs.append(_input(path, kind, gtype, v.full_type, spec, known.get(path, [])))
    for row in sh.legacy.rows() if sh.legacy else []:    # a GLSL 1.x shader's fixed-function fields it reads
        if row["kind"] in ("legacy uniform", "legacy input") and row["value"].startswith("default "):
            default = np.ravel(sh.legacy.default_of(row["name"])).astype(float).tolist()
            inputs.append(_input(row["name"], row["kind"].split()[1], glsl_type(row["type"]), row["type"], spec,
                                 known.get(row["name"], []) + default))
    return {"shader": sh.name, "source": sh.source, "variables": report.vars_rows(sh.info, sh.legacy),
            "inputs": inputs, "outputs": _outputs(sh), "size": list(spec.size), "vert": vert, "scene": scene,
            "against": against, "colour_bar": png_data_url(colour_bar())}


def _input(path: str, kind: str, gtype, declared: str, spec, known: list) -> dict:
    """One field of the page's inputs: its held value or sweeps, and a slider's range for a number."""
    held = spec.textures.get(path) if kind == "texture" else spec.set.get(path)
    entry = {"name": path, "kind": kind, "type": gtype.name if gtype else declared,
             "value": "" if held is None else _text(held),
             "vary": _range_text(spec.vary.get(path)), "vary_y": _range_text(spec.vary_y.get(path))}
    if gtype is not None and gtype.kind in ("float", "int", "uint") and not gtype.is_matrix:
        entry["slider"] = _slider(gtype, known)
    return entry


def _paths(info, v, spec) -> list:
    """An input's or uniform's ``--set`` paths and types: itself, or each field and element of a struct or
    array (those its declaration spells out, and those the scene names)."""
    if not v.array and v.type not in info.structs:
        return [(v.name, glsl_type(v.type))]
    from ..instrument.plan import leaf_paths, path_type
    found = dict(leaf_paths(info, v))
    for key in [*spec.set, *spec.vary, *spec.vary_y]:
        if key.startswith((v.name + "[", v.name + ".")) and key not in found:
            try:
                found[key] = path_type(info, v, v.name, key[len(v.name):])
            except ShaderDbgError:
                continue
    return list(found.items())


def _matched(inspector: Inspector, shader: str, vert: str | None, against: str | None, maps: tuple = ()):
    """A copy's names for the paper's (``check``'s correspondence), or None: no paper, its own, or no check."""
    if against is None or shader == against:
        return None
    from .against import names  # the check modules load when a page asks for the paper
    with contextlib.suppress(ShaderDbgError):
        return names(inspector, shader, against, vert, tuple(tuple(m) for m in maps))
    return None


@functools.cache
def _probe_scenes(name: str) -> tuple:
    """A bundled shader's probe scenes (its files ship with the package: read once)."""
    from ..check.targets import probe_scenes  # a bundled shader's probe scenes: the ranges it is checked over
    return tuple(probe_scenes(name))


def _probed(name: str, spec, names=None) -> dict[str, list[float]]:
    """Every number each path takes in the scene and, for a bundled shader, in its probe scenes (in a copy's
    own names, by `names`: a ``Correspondence``)."""
    tables = [spec.set, spec.vary, spec.vary_y]
    if name in shipped.bundled_shaders() and shipped.bundled_text(f"{name}.probes.toml"):
        with contextlib.suppress(ShaderDbgError):
            probes = [p.spec if names is None else names.spec(p.spec) for p in _probe_scenes(name)]
            tables += [t for p in probes for t in (p.set, p.vary, p.vary_y)]
    out: dict[str, list[float]] = {}
    for table in tables:
        for key, value in table.items():
            out.setdefault(key.replace(" ", ""), []).extend(float(n) for n in _NUMBER.findall(_text(value)))
    return out


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _slider(gtype, numbers: list[float]) -> dict:
    """A slider's range per component: 0..1 (0..10 for an integer), widened to every value the scenes give."""
    lo, hi = min([0.0, *numbers]), max([1.0 if gtype.kind == "float" else 10.0, *numbers])
    if gtype.kind == "float" and lo < 0 < hi:
        lo, hi = min(lo, -hi), max(hi, -lo)      # a direction or a signed value: symmetric about 0
    return {"min": lo, "max": hi, "step": (hi - lo) / 200 if gtype.kind == "float" else 1,
            "components": gtype.components}


def _outputs(sh) -> list[str]:
    """The shader's outputs by the names it writes: a GLSL 1.x shader's gl_FragColor, not its translation's."""
    outs = [v.name for v in sh.info.globals if v.storage == "out"]
    if sh.legacy is not None:
        outs = [n[len(PREFIX):] if n.startswith(PREFIX + "gl_") else n for n in outs]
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


def grade(inspector: Inspector, submission: str, against: str, maps: dict, vert: str | None = None) -> dict:
    """One submission's row of ``shaderdbg grade`` (its fragment stage, and its vertex stage where given),
    checked here in the worker: a shader that crashes or hangs the driver costs its own row, never the batch."""
    from ..check.run import Checker  # the check modules load only in a grading worker
    from ..check.targets import Target
    from ..report.student import grade_row
    try:
        (checked,) = Checker(inspector).run([Target(submission, against, vert, map=maps)])
        return grade_row(submission, checked)
    except CompileError as e:
        return grade_row(submission, None, f"does not compile: {e.message}")
    except ShaderDbgError as e:
        return grade_row(submission, None, e.message)


def against(inspector: Inspector, **args) -> dict:
    """The check's view of the shader and the chosen step beside its paper (``against.against``)."""
    from .against import against as view  # the check modules load when a page asks for the paper
    return view(inspector, **args)


#: the hazard overlay's colours: one per site that fired, in source order (then round again)
HAZARD_RGB = [(230, 25, 75), (255, 225, 25), (0, 130, 200), (245, 130, 48), (145, 30, 180), (70, 240, 240),
              (240, 50, 230), (60, 180, 75)]


def hazards(inspector: Inspector, *, shader: str, vert: str | None = None, scene: str | None = None,
            set: dict | None = None, vary: dict | None = None, vary_y: dict | None = None,
            textures: dict | None = None, size: str | None = None) -> dict:
    """The hazard map (``shaderdbg hazards``) as categories: each pixel's first site, in source order, that
    fired there, as a see-through overlay (RGBA PNG, top row first) with its legend.

    Returns:
        {"overlay", "legend": [{"category", "line", "kind", "text", "count", "colour"}], "categories"
        (base64 uint8 (H, W), 0: none fired, row 0 = GL's bottom row), "watched", "size"}.
    """
    insp = inspector.hazard_map(shader, set=set, vary=vary, vary_y=vary_y, textures=textures, size=size,
                                scene=scene, vert=vert)
    hmap = insp.hazards
    fired = [s for s in sorted(hmap.sites, key=lambda s: (s.line, s.column, s.index)) if hmap.count(s)]
    h, w = hmap.states.shape
    category = np.zeros((h, w), np.uint8)
    for i in reversed(range(len(fired))):
        category[hmap.fired[..., fired[i].index]] = i + 1
    overlay = np.zeros((h, w, 4), np.uint8)
    legend = []
    for i, site in enumerate(fired):
        rgb = HAZARD_RGB[i % len(HAZARD_RGB)]
        overlay[category == i + 1] = (*rgb, 255)
        legend.append({"category": i + 1, "line": site.line, "kind": site.kind, "count": hmap.count(site),
                       "text": f"{site.variable} = …" if site.variable else site.text,
                       "colour": "#%02x%02x%02x" % rgb})
    return {"overlay": png_data_url(overlay[::-1]), "legend": legend, "watched": len(hmap.sites),
            "categories": base64.b64encode(category.tobytes()).decode(), "size": [w, h]}


def debug(inspector: Inspector, **args) -> dict:
    """One move of the page's debugger at a pixel (``debugger.debug``)."""
    from .debugger import debug as move  # the stepping engine loads when a page first debugs
    return move(inspector, **args)


OPERATIONS = {"session": session, "frame": frame, "trace": trace, "ping": ping, "grade": grade, "against": against,
              "hazards": hazards, "debug": debug}
