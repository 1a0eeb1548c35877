"""Inspections for people and programs: rich tables, JSON, statistics, heatmap PNGs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from rich import box
from rich.console import Console, Group
from rich.table import Table
from rich.text import Text

from .decode import GlslType, State
from .errors import UsageError
from .heatmap import heatmap
from .parse import ShaderInfo
from .session import Inspection, PixelValue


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

    Returns:
        {"components": [{name, min, max, mean, nan, inf}], "ok", "discarded", "unreached", "not_rendered"}.
    """
    st = insp.states
    counts = {s.name.lower(): int(np.count_nonzero(st == s)) for s in State}
    comps = []
    if insp.gtype is not None:
        ok = insp.values[st == State.OK]
        for i, name in enumerate(insp.gtype.component_names()):
            col = ok[:, i].astype(np.float64)
            finite = col[np.isfinite(col)]
            comps.append({
                "name": name or insp.gtype.name,
                "min": number(finite.min()) if finite.size else None,
                "max": number(finite.max()) if finite.size else None,
                "mean": number(finite.mean()) if finite.size else None,
                "nan": int(np.count_nonzero(np.isnan(col))),
                "inf": int(np.count_nonzero(np.isinf(col))),
            })
    return {"components": comps, **counts}


def pixel_json(p: PixelValue) -> dict:
    return {
        "x": p.x, "y": p.y, "state": p.state.label,
        "value": None if p.value is None else [number(v) for v in p.value],
        "bits": None if p.bits is None else [f"0x{int(b):08x}" for b in p.bits],
        "hits": p.hits,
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
    return {
        "shader": insp.shader,
        "variable": insp.variable,
        "type": insp.gtype.name if insp.gtype else None,
        "line": plan.probe.line,
        "hit": plan.probe.hit if plan.probe.hit is not None else "last",
        "when": plan.when,
        "encoding": insp.encoding.name,
        "promise": insp.encoding.promise,
        "renderer": insp.renderer,
        "size": [w, h],
        "inputs": {name: held["value"] for name, held in inputs(insp).items()},
        "held": inputs(insp),
        "pixels": [pixel_json(insp.at(x, y)) for x, y in pixels],
        "stats": stats(insp),
    }


def inputs(insp: Inspection) -> dict[str, dict]:
    """Every input, uniform and texture with what it was given, for the report.

    Returns:
        name -> {"type", "how", "value"}; a sweep's value is {"from", "to", "along"}.
    """
    out = {}
    ordered = sorted(insp.scene.bindings.items(), key=lambda kv: (kv[1].variable.line, kv[0]))
    for path, b in ordered:
        entry = {"type": b.gtype.name, "how": b.how, "storage": b.variable.storage}
        if b.swept:
            a, z = b.ends
            entry["value"] = {"from": [number(v) for v in a], "to": [number(v) for v in z],
                              "along": b.how[-1]}
        elif b.value is not None:
            entry["value"] = _flat(b.value)
        else:
            gl = insp.uniforms.get(path)
            entry["value"] = _flat(np.atleast_1d(np.array(gl, dtype=np.float64))) if gl is not None else 0
        if b.variable.storage == "uniform" and not b.swept and insp.uniforms.get(path) is None:
            entry["note"] = "not used by the compiled probe"
        out[path] = entry
    for name, (desc, pixels) in insp.scene.textures.items():
        out[name] = {"type": "sampler2D", "how": "texture", "storage": "uniform",
                     "value": f"{desc} ({pixels.shape[1]}x{pixels.shape[0]})"}
    return out


def _flat(value: np.ndarray):
    items = [number(v) for v in np.ravel(value)]
    return items[0] if len(items) == 1 else items


def format_value(value: np.ndarray | None, gtype: GlslType | None) -> str:
    """A value as GLSL would write it: ``0.5``, ``(0.5, 1, 0)``, a matrix by columns."""
    if value is None or gtype is None:
        return "—"
    items = [_short(v, gtype.kind) for v in value]
    if gtype.is_matrix:
        cols = [items[c * gtype.rows:(c + 1) * gtype.rows] for c in range(gtype.columns)]
        return " ".join("[" + ", ".join(c) + "]" for c in cols)
    return items[0] if len(items) == 1 else "(" + ", ".join(items) + ")"


def _short(v, kind: str) -> str:
    if kind == "bool":
        return "true" if v else "false"
    if kind in ("int", "uint"):
        return str(int(v))
    return str(np.float32(v))


def _describe_input(entry: dict) -> str:
    value = entry["value"]
    if entry["how"].startswith("vary"):
        return (f"{_list(value['from'])} → {_list(value['to'])} across {value['along']}")
    text = _list(value) if isinstance(value, list) else str(value)
    if entry["how"] == "default":
        text += " (default)"
    elif entry["how"] == "shader":
        text += " (not set)"
    return text + (f"  ({entry['note']})" if "note" in entry else "")


def _list(items) -> str:
    return ", ".join(_fmt(i) for i in items) if isinstance(items, list) else _fmt(items)


def _fmt(v) -> str:
    """Floats as their shortest float32 spelling (the value GL holds)."""
    return str(np.float32(v)) if isinstance(v, float) else str(v)


_STATE_STYLE = {State.OK: "green", State.DISCARDED: "yellow", State.UNREACHED: "red",
                State.NOT_RENDERED: "dim"}


def print_inspection(console: Console, insp: Inspection, pixels: list[tuple[int, int]]) -> None:
    """The terminal report: chosen pixels, per-component statistics, held inputs."""
    gtype = insp.gtype
    type_name = gtype.name if gtype else "unknown (no pixel reached it)"
    console.print(Text.assemble(
        (insp.variable, "bold"), f"  {type_name}  in {insp.shader}, captured {insp.plan.when}",
        f", hit {insp.plan.probe.hit}" if insp.plan.probe.hit else ""))
    console.print(Text(f"encoding {insp.encoding.name}: {insp.encoding.promise}", style="dim"))

    table = Table(box=box.SIMPLE_HEAD)
    for col in ("x", "y", "state", "value", "hits"):
        table.add_column(col, justify="right" if col in ("x", "y", "hits") else "left")
    if insp.encoding.name == "bits":
        table.add_column("bits")
    for x, y in pixels:
        p = insp.at(x, y)
        row = [str(x), str(y), Text(p.state.label, style=_STATE_STYLE[p.state]),
               format_value(p.value, gtype), str(p.hits)]
        if insp.encoding.name == "bits":
            row.append(" ".join(f"{int(b):08x}" for b in p.bits) if p.bits is not None else "—")
        table.add_row(*row)

    s = stats(insp)
    st = Table(box=box.SIMPLE_HEAD)
    for col in ("component", "min", "max", "mean", "NaN", "Inf"):
        st.add_column(col, justify="left" if col == "component" else "right")
    for c in s["components"]:
        st.add_row(c["name"], *(_stat(c[k]) for k in ("min", "max", "mean")), str(c["nan"]), str(c["inf"]))
    counts = Text(f"ok {s['ok']}  discarded {s['discarded']}  unreached {s['unreached']}"
                  + (f"  not rendered {s['not_rendered']}" if s["not_rendered"] else ""))

    held = Table(box=box.SIMPLE_HEAD)
    for col in ("name", "type", "value"):
        held.add_column(col)
    for name, entry in inputs(insp).items():
        held.add_row(name, entry["type"], Text(_describe_input(entry)))
    console.print(Group(
        Text("pixels (GL window coordinates, origin bottom-left)", style="bold"), table,
        Text(f"statistics over the {s['ok']} ok pixels", style="bold"), st, counts, Text(""),
        Text("held constant / swept", style="bold"), held))
    console.print(Text(f"{insp.size[0]}x{insp.size[1]} on {insp.renderer}", style="dim"))


def _stat(v) -> str:
    return "—" if v is None else (str(np.float32(v)) if isinstance(v, float) else str(v))


PNG_MARK = ("Software", "shaderdbg")


def check_writable(path: str | Path, force: bool = False) -> None:
    """Refuse to replace a file that shaderdbg did not write (unless forced).

    Raises:
        UsageError: the file exists and is not a shaderdbg PNG, or its folder is missing.
    """
    from PIL import Image
    p = Path(path)
    if p.suffix.lower() != ".png":
        raise UsageError(f"--image '{path}': the heatmap is a PNG; name the file *.png.")
    if not p.exists() or force:
        return
    try:
        with Image.open(p) as im:
            ours = im.info.get(PNG_MARK[0]) == PNG_MARK[1]
    except OSError:
        ours = False
    if not ours:
        raise UsageError(f"'{path}' exists and was not written by shaderdbg; "
                         f"choose another name or pass --force to replace it.")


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
    from PIL.PngImagePlugin import PngInfo
    image = heatmap(values, insp.states, title=title, component_names=names)
    meta = PngInfo()
    meta.add_text(*PNG_MARK)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    image.save(path, pnginfo=meta)
    return path


def vars_table(console: Console, info: ShaderInfo, name: str) -> None:
    """Every inspectable name of a shader: kind, type, function, declaration and assignment lines."""
    table = Table(box=box.SIMPLE_HEAD, title=f"inspectable names in {name}", title_justify="left")
    for col in ("name", "kind", "type", "function", "declared", "assigned on"):
        table.add_column(col)
    for row in vars_rows(info):
        table.add_row(row["name"], row["kind"], row["type"], row["function"] or "",
                      str(row["line"]), ", ".join(map(str, row["assigned"])))
    console.print(table)
    if info.errors:
        console.print(Text(f"parse gaps (the GL compiler decides): "
                           + ", ".join(f"line {l}" for l, _ in info.errors), style="yellow"))


def vars_rows(info: ShaderInfo) -> list[dict]:
    """The rows of ``vars_table`` as plain dicts (also the --json output)."""
    rows = []
    for v in info.globals:
        kind = {"in": "input", "out": "output", "uniform": "uniform", "const": "const",
                "global": "global", "buffer": "buffer"}.get(v.storage, v.storage)
        rows.append(_row(v.name, kind, v.full_type, None, v.line, v.assignments))
        for fname, ftype, farr in info.structs.get(v.type, []):
            prefix = f"{v.name}[i]" if v.array else v.name
            rows.append(_row(f"{prefix}.{fname}", f"{kind} field", ftype + "".join(f"[{a}]" for a in farr),
                             None, v.line, []))
    for f in info.functions:
        for p in f.params:
            rows.append(_row(p.name, f"{p.param_mode} parameter", p.full_type, f.name, p.line, p.assignments))
    for v in info.locals:
        rows.append(_row(v.name, "local", v.full_type, v.function, v.line, v.assignments))
    return rows


def _row(name, kind, type_name, function, line, sites) -> dict:
    assigned = sorted({s.line for s in sites if s.kind != "entry"})
    return {"name": name, "kind": kind, "type": type_name, "function": function,
            "line": line, "assigned": assigned}
