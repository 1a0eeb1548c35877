"""Inspections as data: statistics, JSON, value formatting, heatmap PNGs (terminal tables are in report/tables.py)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..decode.encodings import Flag
from ..pipeline.results import Inspection, PixelValue
from ..scene.mesh import NOT_GIVEN
from ..syntax.model import ShaderInfo
from ..types import GlslType, State
from .axes import axis_labels
from .files import format_number, save_png
from .hazards import sites_json


def default_pixels(size: tuple[int, int]) -> list[tuple[int, int]]:
    """A few pixels spread over the frame: the four corners and the centre."""
    w, h = size
    points = [(0, 0), (w - 1, 0), (w // 2, h // 2), (0, h - 1), (w - 1, h - 1)]
    return list(dict.fromkeys(points))


def number(x) -> float | int | bool | str:
    """A JSON-safe number: non-finite floats become "nan", "inf", "-inf"."""
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (np.integer, int)):
        return int(x)
    x = float(x)
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def stats(insp: Inspection) -> dict:
    """Per-component statistics over the pixels where the probe ran (state ok).

    min, max and mean are over the values that kept the encoding's promise: a flagged
    component (clamped, saturated, ...) is counted under ``flags`` instead.

    Returns:
        {"components": [{name, min, max, mean, nan, inf, flags {label: count}}], "flagged" (pixels),
        "ok", "discarded", "unreached", "not_rendered"}.
    """
    st = insp.states
    counts = {s.name.lower(): int(np.count_nonzero(st == s)) for s in State}
    comps = []
    flagged = 0
    if insp.gtype is not None:
        ok = insp.values[st == State.OK]
        codes = _flags(insp)[st == State.OK]
        flagged = int(np.count_nonzero(codes.any(axis=-1)))
        for i, name in enumerate(insp.gtype.component_names()):
            col = ok[:, i].astype(np.float64)
            finite = col[np.isfinite(col) & (codes[:, i] == 0)]
            comps.append({
                "name": name or insp.gtype.name,
                "min": number(finite.min()) if finite.size else None,
                "max": number(finite.max()) if finite.size else None,
                "mean": number(finite.mean()) if finite.size else None,
                "nan": int(np.count_nonzero(np.isnan(col))),
                "inf": int(np.count_nonzero(np.isinf(col))),
                # bincount, not np.unique: unique imports numpy.ma, a quarter of a cold start's report
                "flags": {Flag(f).label: int(n) for f, n in enumerate(np.bincount(codes[:, i].astype(np.intp)))
                          if f and n},
            })
    return {"components": comps, "flagged": flagged, **counts}


def _flags(insp: Inspection) -> np.ndarray:
    f = insp.frame.flags
    return f if f is not None else np.zeros(insp.values.shape, np.uint8)


def flag_labels(codes) -> list[str]:
    """The distinct flags among a pixel's component codes, by name (empty: the promise held)."""
    return sorted({Flag(int(c)).label for c in np.ravel(codes) if c})


def value_json(value, bits) -> dict:
    """A captured value and its bit patterns for JSON (null where nothing was captured)."""
    return {"value": None if value is None else [number(v) for v in value],
            "bits": None if bits is None else [f"0x{int(b):08x}" for b in bits]}


def pixel_json(p: PixelValue) -> dict:
    return {
        "x": p.x, "y": p.y, "state": p.state.label, **value_json(p.value, p.bits),
        "hits": p.hits,
        "flags": [] if p.flags is None else flag_labels(p.flags),
        "component_flags": None if p.flags is None else [[Flag(int(c)).label] if c else [] for c in p.flags],
    }


def to_json(insp: Inspection, pixels: list[tuple[int, int]] | None = None) -> dict:
    """The inspection as a JSON-ready dict (see the README for the keys).

    Args:
        insp: the inspection.
        pixels: which pixels to list; None lists every rendered pixel.
    """
    w, h = insp.size
    if pixels is None:
        pixels = [(x, y) for y in range(h) for x in range(w) if insp.states[y, x] != State.NOT_RENDERED]
    plan = insp.plan
    held = inputs(insp)
    return {
        "shader": insp.shader,
        "variable": insp.variable,
        "type": insp.gtype.name if insp.gtype else None,
        "line": plan.probe.line,
        "hit": plan.probe.hit if plan.probe.hit is not None else "last",
        "when": plan.when,
        "encoding": insp.encoding.name,
        "promise": insp.encoding.promise,
        **insp.encoding.promise_json(),
        "renderer": insp.renderer,
        "size": [w, h],
        "inputs": {name: entry["value"] for name, entry in held.items()},
        "held": held,
        "pixels": [_with_received(pixel_json(insp.at(x, y)), insp) for x, y in pixels],
        "stats": stats(insp),
        **({"hazards": _hazard_json(insp)} if insp.hazards is not None else {}),
        **({"legacy": insp.legacy.to_json()} if insp.legacy is not None else {}),
        **({"dialect": insp.dialect.to_json()} if insp.dialect is not None else {}),
        **({"precision": insp.precision} if insp.precision is not None else {}),
        **({"vertex_legacy": insp.stage.legacy.to_json()} if insp.stage is not None and
           insp.stage.legacy is not None else {}),
    }


def _hazard_json(insp: Inspection) -> list[dict]:
    return sites_json(insp.hazards)


def _with_received(entry: dict, insp: Inspection) -> dict:
    """With a vertex stage: what each fragment input was, as interpolated, at this pixel."""
    if insp.received:
        x, y = entry["x"], entry["y"]
        entry["received"] = {n: None if entry["state"] == State.NOT_RENDERED.label else
                             [number(v) for v in a[y, x]] for n, a in insp.received.items()}
    return entry


def inputs(insp: Inspection) -> dict[str, dict]:
    """Every input, uniform and texture with what it was given, for the report.

    Returns:
        name -> {"type", "how", "value"}; a sweep's value is {"from", "to", "along"}.
        With a vertex stage, its attributes, uniforms and matrices too.
    """
    out = _binding_entries(insp.scene, insp.uniforms)
    if insp.legacy is not None:      # a GLSL 1.x shader: its built-ins by their own names
        out = insp.legacy.entries(out)
    if getattr(insp, "dialect", None) is not None:     # Shadertoy's defaults, specialization constants
        out = insp.dialect.entries(out)
    for name, (desc, pixels) in insp.scene.textures.items():
        out[name] = {"type": "sampler2D", "how": "texture", "storage": "uniform",
                     "value": f"{desc} ({pixels.shape[1]}x{pixels.shape[0]}"
                              f"{', 16-bit' if pixels.dtype == np.uint16 else ''})"}
    for name, kind in insp.scene.samplers.items():
        shadow, integer = "Shadow" in kind, kind.startswith(("isampler", "usampler"))
        value = "1x1 depth 1.0 (default)" if shadow else "1x1 zero (default)" if integer else "1x1 white (default)"
        out[name] = {"type": kind, "how": "texture", "storage": "uniform", "value": value}
    if insp.stage is not None:
        out.update(stage_inputs(insp.stage))
    return out


def _binding_entries(scene, reported: dict | None) -> dict[str, dict]:
    out = {}
    ordered = sorted(scene.bindings.items(), key=lambda kv: (kv[1].variable.line, kv[0]))
    for path, b in ordered:
        entry = {"type": b.gtype.name, "how": b.how, "storage": b.variable.storage}
        gl = reported.get(path) if reported is not None else None
        if b.how == "composed":
            parts = [p for p, x in scene.bindings.items() if x.part_of == path]
            entry["value"] = f"from {', '.join(parts)}"
        elif b.swept:
            a, z = b.ends
            entry["value"] = {"from": [number(v) for v in a], "to": [number(v) for v in z],
                              "along": b.how[-1]}
        elif b.value is not None:
            entry["value"] = _flat(b.value)
        else:
            entry["value"] = _flat(np.atleast_1d(np.array(gl, dtype=np.float64))) if gl is not None else 0
        if reported is not None and b.variable.storage == "uniform" and not b.swept and gl is None:
            # the GL compiler dropped it from the probe's program: nothing the probe sees reads it
            entry["note"] = "does not affect this value"
        out[path] = entry
    return out


def stage_inputs(stage) -> dict[str, dict]:
    """A vertex stage's feed for the report: each attribute's source, its uniforms, its matrices
    (a legacy shader's built-ins by their legacy names, with their state's origins)."""
    out = {}
    mesh = stage.mesh
    for name, data in mesh.attributes.items():
        how = mesh.sources[name]
        value = _flat(data[0]) if how in ("held", NOT_GIVEN) else f"{how} ({len(data)} vertices of the {mesh.mesh.name})"
        out[name] = {"type": _attribute_type(stage, name), "how": how, "storage": "attribute", "value": value}
        if how == NOT_GIVEN:
            out[name]["note"] = ("the mesh has no such attribute: zero at every vertex; give it with --set, "
                                 "--vertex or --vary")
    out.update(_binding_entries(stage.uniforms, None))
    for name, (value, role, how) in mesh.matrices.items():
        note = f"{role} matrix" + (", derived from model-view" if how == "derived" else "")
        out[name] = {"type": _attribute_type(stage, name), "how": how, "storage": "uniform",
                     "value": _flat(value), "note": note}
    return stage.legacy.entries(out) if stage.legacy is not None else out


def _attribute_type(stage, name: str) -> str:
    return next((v.full_type for v in stage.info.globals if v.name == name), "?")


def vertices_json(insp, indices: list[int] | None = None) -> dict:
    """A vertex-stage inspection as a JSON-ready dict: `vertices` instead of `pixels`.

    Args:
        insp: a ``pipeline.vertex.VertexInspection``.
        indices: which vertices to list; None lists all.
    """
    indices = range(len(insp.states)) if indices is None else indices
    rows = []
    for i in indices:
        v = insp.at(i)
        rows.append({"index": i, "state": v["state"].label, **value_json(v["value"], v["bits"]),
                     "hits": v["hits"], "attributes": {n: _flat(a) for n, a in v["attributes"].items()}})
    plan = insp.plan
    fed = stage_inputs(insp.stage)
    return {"shader": insp.shader, "stage": "vertex", "variable": insp.variable,
            "type": insp.gtype.name if insp.gtype else None, "line": plan.probe.line,
            "hit": plan.probe.hit if plan.probe.hit is not None else "last", "when": plan.when,
            "encoding": "bits", "renderer": insp.renderer, "mesh": insp.stage.mesh.mesh.name,
            "count": len(insp.states), "inputs": {n: e["value"] for n, e in fed.items()},
            "held": fed, "vertices": rows,
            **({"legacy": insp.stage.legacy.to_json()} if insp.stage.legacy is not None else {})}


def _flat(value: np.ndarray):
    items = [number(v) for v in np.ravel(value)]
    return items[0] if len(items) == 1 else items


def format_value(value: np.ndarray | None, gtype: GlslType | None, flags=None) -> str:
    """A value as GLSL would write it: ``0.5``, ``(0.5, 1, 0)``, a matrix by columns.

    A component whose encoding broke its promise (``flags``, Flag codes) is shown as
    what broke, e.g. ``clamped-high (> 1.0)``, never as a number that looks right.
    """
    if value is None or gtype is None:
        return "—"
    codes = np.zeros(len(value), np.uint8) if flags is None else flags
    items = [_flagged(v, c, gtype.kind) if c else _short(v, gtype.kind) for v, c in zip(value, codes)]
    if gtype.is_matrix:
        cols = [items[c * gtype.rows:(c + 1) * gtype.rows] for c in range(gtype.columns)]
        return " ".join("[" + ", ".join(c) + "]" for c in cols)
    return items[0] if len(items) == 1 else "(" + ", ".join(items) + ")"


def _flagged(v, code, kind: str) -> str:
    read, flag = _short(v, kind), Flag(int(code))
    bound = {Flag.CLAMPED_LOW: f"< {read}", Flag.CLAMPED_HIGH: f"> {read}", Flag.FLUSHED: "≠ 0",
             Flag.SATURATED: f"{'>' if v > 0 else '<'} {read}", Flag.ROUNDED: f"≈ {read}"}.get(flag)
    return f"{flag.label} ({bound})" if bound else flag.label


def _short(v, kind: str) -> str:
    if kind == "bool":
        return "true" if v else "false"
    if kind in ("int", "uint"):
        return str(int(v))
    return str(np.float32(v))


def describe_input(entry: dict) -> str:
    value = entry["value"]
    if entry["how"].startswith("vary") and isinstance(value, dict):     # a swept attribute is a sentence
        return (f"{_list(value['from'])} → {_list(value['to'])} across {value['along']}")
    text = _list(value) if isinstance(value, (list, bool, int, float)) else str(value)
    if entry["how"] == "default":
        text += " (default)"
    elif entry["how"] == "shader":
        text += " (not set)"
    elif entry["how"] == "derived" and "from" in entry:    # a derived matrix says so in its note
        text += f" (derived from {', '.join(entry['from'])})"
    return text + (f"  ({entry['note']})" if "note" in entry else "")


def _list(items) -> str:
    return ", ".join(format_number(i) for i in items) if isinstance(items, list) else format_number(items)


def write_heatmap(insp: Inspection, path: str | Path) -> Path:
    """A false-colour PNG of every component (NaN, Inf, discarded, unreached marked).

    The PNG carries a "Software: shaderdbg" text chunk, so that a later run may
    replace it (see ``check_writable``).

    Returns:
        The path written.
    """
    gtype = insp.gtype
    if gtype is None:
        values = np.full(insp.states.shape + (1,), np.nan, np.float32)
        names = ["(no value)"]
    else:
        values = insp.values.astype(np.float64)
        names = [n or gtype.name for n in gtype.component_names()]
    title = f"{insp.variable} ({gtype.name if gtype else '?'}) in {insp.shader}"
    flagged = int(np.count_nonzero(_flags(insp)))
    if flagged:
        title += f" — {insp.encoding.name}: {flagged} components flagged (shown as read back)"
    from .heatmap import heatmap  # Pillow only when an image is asked for
    colour = gtype is not None and gtype.kind == "float" and gtype.name in ("vec3", "vec4")
    return save_png(heatmap(values, insp.states, title=title, component_names=names,
                            captured=insp.frame.captured, colour=colour, axes=axis_labels(insp)), path)


def vars_rows(info: ShaderInfo, legacy=None) -> list[dict]:
    """The rows of ``vars_table`` as plain dicts (also the --json output).

    A legacy shader's translated built-ins are left out (``Translation.rows`` lists them).
    """
    rows = []
    ours = legacy.names if legacy is not None else {}
    for v in (v for v in info.globals if v.name not in ours):
        kind = {"in": "input", "out": "output", "uniform": "uniform", "const": "const",
                "global": "global", "buffer": "buffer"}.get(v.storage, v.storage)
        rows.append(_row(v.name, kind, v.full_type, None, v.line, v.assignments))
        for fname, ftype, farr in info.structs.get(v.type, []):
            prefix = f"{v.name}[i]" if v.array else v.name
            rows.append(_row(f"{prefix}.{fname}", f"{kind} field", ftype + "".join(f"[{a}]" for a in farr),
                             None, v.line, []))
    for f in (f for f in info.functions if f.name not in ours):
        for p in f.params:
            rows.append(_row(p.name, f"{p.param_mode} parameter", p.full_type, f.name, p.line, p.assignments))
    for v in info.locals:
        rows.append(_row(v.name, "local", v.full_type, v.function, v.line, v.assignments))
    return rows


def _row(name, kind, type_name, function, line, sites) -> dict:
    assigned = sorted({s.line for s in sites if s.kind != "entry"})
    return {"name": name, "kind": kind, "type": type_name, "function": function,
            "line": line, "assigned": assigned}
