"""Inspections for people: rich tables in the terminal."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from rich import box
from rich.console import Console, Group
from rich.table import Table
from rich.text import Text

from ..pipeline.results import Inspection
from ..syntax.model import ShaderInfo
from ..types import State, glsl_type
from . import data as report
from .files import format_number
from .hazards import print_hazards
from .richfit import keep_whole

_STATE_STYLE = {State.OK: "green", State.DISCARDED: "yellow", State.UNREACHED: "red",
                State.NOT_RENDERED: "dim"}


def print_inspection(console: Console, insp: Inspection, pixels: list[tuple[int, int]],
                     history: dict | None = None, shader_note: str | None = None) -> None:
    """The terminal report: which variable of which shader; the chosen pixels, the held inputs,
    per-component statistics, the encoding's promise.

    Args:
        history: pixel -> the trace's steps that assigned the variable there (``--hit all``).
        shader_note: words after the shader's name (that it is the default one).
    """
    gtype = insp.gtype
    type_name = gtype.name if gtype else "unknown (no pixel reached it)"
    console.print(Text.assemble(
        "variable ", (insp.variable, "bold"), f" ({type_name}) of shader ", (insp.shader, "bold"),
        f" ({shader_note})" if shader_note else "",
        f", captured {insp.plan.when}", f", hit {insp.plan.probe.hit}" if insp.plan.probe.hit else ""))

    table = Table(box=box.SIMPLE_HEAD)
    for col in ("x", "y", "state", "value", "hits"):
        table.add_column(col, justify="right" if col in ("x", "y", "hits") else "left")
    if insp.encoding.name in ("bits", "rgba8-packed"):      # the bit-exact encodings show the patterns
        table.add_column("bits")
    for name in insp.received:          # with a vertex stage: what the rasterizer delivered
        table.add_column(f"{name} (received)")
    if history is not None:
        table.add_column("history (every hit, in order)", overflow="fold")
    for x, y in pixels:
        p = insp.at(x, y)
        row = [str(x), str(y), Text(p.state.label, style=_STATE_STYLE[p.state]),
               Text(report.format_value(p.value, gtype, p.flags), style="bold red" if _broke(p) else ""),
               str(p.hits)]
        if insp.encoding.name in ("bits", "rgba8-packed"):
            row.append(" ".join(f"{int(b):08x}" for b in p.bits) if p.bits is not None else "—")
        for values in insp.received.values():
            covered = p.state != State.NOT_RENDERED
            row.append(report.format_value(values[y, x], _float_type(values.shape[-1])) if covered else "—")
        if history is not None:
            row.append(", ".join(report.format_value(s.value, s.gtype) for s in history[(x, y)]) or "—")
        table.add_row(*row)

    s = report.stats(insp)
    st = Table(box=box.SIMPLE_HEAD)
    for col in ("component", "min", "max", "mean", "NaN", "Inf", "flagged"):
        st.add_column(col, justify="left" if col in ("component", "flagged") else "right")
    for c in s["components"]:
        st.add_row(c["name"], *(_stat(c[k]) for k in ("min", "max", "mean")), str(c["nan"]), str(c["inf"]),
                   Text(", ".join(f"{k} {n}" for k, n in c["flags"].items()) or "—",
                        style="bold red" if c["flags"] else ""))
    counts = Text(f"ok {s['ok']}  discarded {s['discarded']}  unreached {s['unreached']}"
                  + (f"  not rendered {s['not_rendered']}" if s["not_rendered"] else "")
                  + (f"  flagged {s['flagged']} (min/max/mean leave them out)" if s["flagged"] else ""))

    held = Table(box=box.SIMPLE_HEAD)
    for col in ("name", "type", "value"):
        held.add_column(col)
    for name, entry in report.inputs(insp).items():
        held.add_row(Text(name), entry["type"], Text(report.describe_input(entry)))
    from .hints import inspection_hint
    hint = inspection_hint(insp)
    if hint is not None:
        counts = Text.assemble(counts, "\n", (hint.text(), "yellow"))
    console.print(Group(
        Text("pixels (GL window coordinates, origin bottom-left)", style="bold"), keep_whole(table, "state"),
        Text("held constant / swept", style="bold"), keep_whole(held, "name"),
        Text(f"statistics over the {s['ok']} ok pixels", style="bold"), keep_whole(st, "component"), counts,
        Text(""), Text(f"{insp.encoding.sentence()} (--encoding {insp.encoding.name})", style="dim")))
    if insp.hazards is not None:
        print_hazards(console, insp.hazards)
    if insp.precision is not None:
        console.print(Text(precision_line(insp.precision), style="bold"))
    if insp.dialect is not None:
        _dialect_table(console, insp.dialect.dialect)
    if insp.legacy is not None:
        _translated(console, insp.legacy.translation, "")
    if insp.stage is not None and insp.stage.legacy is not None:
        _translated(console, insp.stage.legacy.translation, f"{Path(insp.stage.name).name}: ")
    console.print(Text(f"{insp.size[0]}x{insp.size[1]} on {insp.renderer}", style="dim"))


def precision_line(p: dict) -> str:
    """One line: how far --precision mediump=fp16 moved the values from full precision."""
    head = f"{p['mode']}: {p['operations']} operations rounded to half precision; "
    if not p["changed"]:
        return head + f"the value is the same at all {p['compared']} pixels."
    return head + (f"{p['changed']} of {p['compared']} pixels change, by up to {report.format_number(p['max_abs'])}"
                   f" ({report.format_number(p['max_rel'])} relative) against full precision.")


def _dialect_table(console: Console, dialect) -> None:
    """What a GLSL ES, Shadertoy or Vulkan shader's translation to desktop GLSL changed."""
    table = Table(box=box.SIMPLE_HEAD, title=f"{dialect.title}, run as GLSL {dialect.version} core",
                  title_justify="left")
    for col in ("was", "became", "lines"):
        table.add_column(col, overflow="fold")
    for c in dialect.changes:
        table.add_row(c.name, c.became, ", ".join(map(str, c.lines)))
    console.print(table)


def _translated(console: Console, translation, prefix: str) -> None:
    """What a legacy shader's translation made of its built-ins (`prefix` names the shader)."""
    _legacy_table(console, translation.summary(), f"{prefix}translated from {_glsl(translation.version)} "
                  f"to 3.30 core (the state above is by the legacy names)")


def _glsl(version: int | None) -> str:
    return "GLSL ES 1.00" if version == 100 else f"GLSL {version}" if version else "GLSL 110 (no #version)"


def _legacy_table(console: Console, rows: list[dict], title: str, first: str = "legacy") -> None:
    """Legacy built-ins: name, kind, type and value (``vars``) or what it became (a report), lines."""
    listing = "type" in rows[0]
    table = Table(box=box.SIMPLE_HEAD, title=title, title_justify="left")
    for col in (first, "kind", *(("type", "value") if listing else ("became",)), "lines"):
        table.add_column(col, no_wrap=col == first, overflow="fold")
    for row in rows:
        middle = [row["type"], row["value"]] if listing else [row["became"]]
        table.add_row(Text(row["name"]), row["kind"].removeprefix("legacy "), *map(Text, middle), ", ".join(map(str, row["lines"])))
    console.print(keep_whole(table, "legacy"))


def _broke(p) -> bool:
    return p.flags is not None and bool(p.flags.any())


def _float_type(components: int):
    return glsl_type("float" if components == 1 else f"vec{components}")


def print_vertices(console: Console, insp, indices: list[int]) -> None:
    """The terminal report of a vertex-stage inspection: chosen vertices with their attributes."""
    gtype = insp.gtype
    type_name = gtype.name if gtype else "unknown (no vertex reached it)"
    console.print(Text.assemble("variable ", (insp.variable, "bold"), f" ({type_name}) of vertex shader ",
                                (insp.shader, "bold"), f", captured {insp.plan.when}, on the "
                                f"{insp.stage.mesh.mesh.name} ({len(insp.states)} vertices)"))
    table = Table(box=box.SIMPLE_HEAD)
    for col in ("vertex", "state", "value", "hits"):
        table.add_column(col, justify="right" if col in ("vertex", "hits") else "left")
    # the attributes each vertex got, in a table of their own so that both fit a narrow terminal
    fed = Table(box=box.SIMPLE_HEAD, title="attributes per vertex", title_justify="left")
    attributes = [insp.attribute_name(n) for n in insp.stage.mesh.attributes]
    for col in ("vertex", *attributes):
        fed.add_column(col, justify="right" if col == "vertex" else "left")
    for i in indices:
        v = insp.at(i)
        table.add_row(str(i), Text(v["state"].label, style=_STATE_STYLE[v["state"]]),
                      report.format_value(v["value"], gtype), str(v["hits"]))
        fed.add_row(str(i), *(report.format_value(np.atleast_1d(a), _float_type(np.size(a)))
                              for a in v["attributes"].values()))
    held = Table(box=box.SIMPLE_HEAD)
    for col in ("name", "type", "value"):
        held.add_column(col)
    for name, entry in report.stage_inputs(insp.stage).items():
        held.add_row(Text(name), entry["type"], Text(report.describe_input(entry)))
    console.print(Group(keep_whole(table, "vertex", "state"), keep_whole(fed, "vertex"),
                        Text("fed / held constant", style="bold"),
                        keep_whole(held, "name")))
    if insp.stage.legacy is not None:
        _translated(console, insp.stage.legacy.translation, "")
    console.print(Text(f"transform feedback on {insp.renderer}", style="dim"))


def _stat(v) -> str:
    return "—" if v is None else format_number(v)


def vars_table(console: Console, info: ShaderInfo, name: str, legacy=None, dialect=None) -> None:
    """Every inspectable name of a shader: kind, type, function, declaration and assignment lines.

    A legacy shader's built-ins follow in a table of their own, by the names --set takes; a
    dialect's inputs (Shadertoy's) and specialization constants in another.
    """
    table = Table(box=box.SIMPLE_HEAD, title=f"inspectable names in {name}", title_justify="left")
    for col in ("name", "kind", "type", "function", "declared", "assigned on"):
        table.add_column(col)
    for row in report.vars_rows(info, legacy or dialect):
        # a name is text, never markup: rich would read the `[i]` of `u_lights[i].color` as italics
        table.add_row(Text(row["name"]), row["kind"], Text(row["type"]), row["function"] or "",
                      str(row["line"]), ", ".join(map(str, row["assigned"])))
    console.print(keep_whole(table, "name"))
    if legacy is not None and legacy.rows():
        _legacy_table(console, legacy.rows(), f"legacy built-ins ({_glsl(legacy.version)}): "
                      f"set and inspect them by these names")
    if dialect is not None and dialect.rows():
        _legacy_table(console, dialect.rows(), f"{dialect.title}: set these with --set (run as GLSL "
                      f"{dialect.version} core)", "name")
    if info.errors:
        console.print(Text("parse gaps (the GL compiler decides): "
                           + ", ".join(f"line {l}" for l, _ in info.errors), style="yellow"))


def locals_table(console: Console, shader: str, pixel: tuple[int, int], line: int | None, found: dict,
                 uniforms: dict | None = None) -> None:
    """A debugger's locals view: every variable's value at a pixel, where it was last assigned, then the
    uniforms the run read (``report.data.held_uniforms``)."""
    where = f"after line {line} last ran" if line is not None else "as main returns"
    console.print(Text.assemble(("locals", "bold"), f" of {shader} at pixel ({pixel[0]}, {pixel[1]}), {where}"))
    table = Table(box=box.SIMPLE_HEAD)
    for col in ("name", "type", "value", "function", "assigned on line"):
        table.add_column(col, overflow="fold")
    for name, s in found.items():
        table.add_row(name, s.gtype.name if s.gtype else "—", report.format_value(s.value, s.gtype),
                      s.site.function or "(input)", str(s.line))
    for name, entry in (uniforms or {}).items():
        table.add_row(name, entry["type"], report.describe_input(entry), "(uniform)", "—")
    console.print(table)
