"""Hints where a value is NaN, Inf or zero everywhere while an input it reads was never given."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import resources

#: a value to suggest for --set, by type: any that is not zero (normalize(0) is NaN, 1/0 is Inf)
_EXAMPLES = {"float": "1.0", "vec2": "0.5,0.5", "vec3": "0,0,1", "vec4": "1,1,1,1", "int": "1", "uint": "1",
             "bool": "true", "ivec2": "1,1", "ivec3": "1,1,1", "ivec4": "1,1,1,1"}


@dataclass
class Hint:
    """What went wrong where, and the inputs nothing gave that explain it.

    Attributes:
        kind: "nan", "inf" or "zero" (zero at every pixel).
        what: the value's name (a variable, or a trace's step).
        pixels: how many pixels show it; of: how many were looked at.
        inputs: name -> (type, the value the scene holds it at, as the held table writes it).
        fixes: the options that give them (``--set …``, ``--scene …``).
    """

    kind: str
    what: str
    pixels: int
    of: int
    inputs: dict[str, tuple[str, str]]
    fixes: list[str]

    def text(self) -> str:
        """The hint as one line for people."""
        shown = {"nan": "NaN", "inf": "Inf", "zero": "0"}[self.kind]
        where = "at every pixel" if self.pixels == self.of else f"at {self.pixels} of {self.of} pixels"
        if self.of == 1:
            where = "at this pixel"
        named = list(self.inputs.items())
        held = ", ".join(f"{n} ({t}: held at {v})" for n, (t, v) in named[:3])
        if len(named) > 3:
            held += f" and {len(named) - 3} more ({', '.join(n for n, _ in named[3:])})"
        them = "it" if len(named) == 1 else "them"
        return f"hint: {self.what} is {shown} {where}, and nothing gave {held}. Give {them}: {', or '.join(self.fixes)}."

    def to_json(self) -> dict:
        """The hint for programs: ``{"kind", "variable", "pixels", "of", "inputs": [{"name", "type",
        "held"}], "fixes", "text"}``."""
        return {"kind": self.kind, "variable": self.what, "pixels": self.pixels, "of": self.of,
                "inputs": [{"name": n, "type": t, "held": v} for n, (t, v) in self.inputs.items()],
                "fixes": self.fixes, "text": self.text()}


def ungiven(entries: dict[str, dict]) -> dict[str, dict]:
    """The held-table entries (``report.data.inputs``) that nothing gave and that hold zero (GL's 0, an
    input's 0): those a value may be NaN, Inf or 0 for. A uniform its probe does not read is left out."""
    out = {}
    for name, entry in entries.items():
        if entry.get("how") not in ("default", "shader") or entry.get("initializer") or "note" in entry:
            continue
        value = entry.get("value")
        items = value if isinstance(value, list) else [value]
        if all(isinstance(v, (int, float, bool)) and not v for v in items):
            out[name] = entry
    return out


def read_by(shader: str, variable: str, names: list[str]) -> list[str]:
    """Those of `names` (inputs and uniforms, by GLSL path) that `variable` reads, through the statements
    that assign it and the variables they read in turn (``check.attribute.reads``); all of them where
    none is found so (a name the shader's text does not spell, as a GLSL 1.x built-in's translation).
    """
    from ..check.attribute import reads  # the parse's reads, loaded only when a hint is to be given
    from ..errors import ShaderDbgError
    from ..pipeline.shader import load
    try:
        sh = load(shader)
    except ShaderDbgError:
        return names
    seen: set[str] = set()
    todo = [variable, *_IDENTIFIER.findall(variable)]
    while todo:
        name = todo.pop()
        if name not in seen:
            seen.add(name)
            todo += reads(sh, name) if _IDENTIFIER.fullmatch(name) else []
    kept = [n for n in names if _IDENTIFIER.match(n).group(0) in seen]
    return kept or names


_IDENTIFIER = re.compile(r"[A-Za-z_]\w*")


def hint_for(what: str, values: np.ndarray, entries: dict[str, dict], shader: str,
             variable: str | None = None) -> Hint | None:
    """A hint for values of `what` that are NaN, Inf, or 0 at every pixel, where an input was never given.

    Args:
        what: the value's name, for the message.
        variable: the variable or expression whose inputs to name (default `what`).
        values: the values looked at, (N, C) or (N,) (the pixels where the value was captured).
        entries: the held table's entries (``report.data.inputs``).
        shader: the shader as named (a file whose name is a bundled shader's is offered that scene).

    Returns:
        The hint, or None where the values are fine or every input was given.
    """
    values = np.asarray(values)
    if values.size == 0 or values.dtype.kind not in "fiub":
        return None
    flat = values.reshape(len(values), -1).astype(np.float64)
    missing = ungiven(entries)
    if not missing:
        return None
    nan, inf = np.isnan(flat).any(axis=1), np.isinf(flat).any(axis=1)
    if nan.any():
        kind, count = "nan", int(nan.sum())
    elif inf.any():
        kind, count = "inf", int(inf.sum())
    elif not flat.any():
        kind, count = "zero", len(flat)
    else:
        return None
    from .data import describe_input
    named = read_by(shader, variable or what, list(missing))
    missing = {n: missing[n] for n in named}
    held = {n: (e["type"], describe_input({**e, "how": "held"})) for n, e in missing.items()}
    return Hint(kind, what, count, len(flat), held, fixes(list(missing.items()), shader))


def fixes(missing: list[tuple[str, dict]], shader: str) -> list[str]:
    """The options that give the inputs: --set with a value that is not zero, and a scene file."""
    sets = " ".join(f"--set {n}={_EXAMPLES.get(e['type'], '1')}" for n, e in missing[:3])
    out = [sets, "--scene FILE.toml"]
    stem = Path(str(shader)).stem
    if Path(str(shader)).is_file():
        out[-1] += f" (or {stem}.toml beside the shader)"
        if stem in resources.bundled_shaders():
            out.append(f"--scene {stem} (the bundled {stem}'s own scene)")
    return out


def step_hint(steps, entries: dict[str, dict], shader: str) -> Hint | None:
    """A trace's hint: its first step whose value is NaN or Inf, where an input was never given.

    Args:
        steps: the trace's steps at one pixel (``pipeline.trace.Step``: ``name``, ``line``, ``value``).
        entries: the held table's entries for the trace's scene.
    """
    for s in steps:
        v = getattr(s, "value", None)
        if v is None or np.asarray(v).dtype.kind != "f":
            continue
        if not np.isfinite(np.asarray(v, np.float64)).all():
            name = f"{s.name} (line {s.line})" if getattr(s, "name", None) else f"line {s.line}"
            return hint_for(name, np.asarray(v)[None, ...], entries, shader, s.name or "")
    return None


def inspection_hint(insp) -> Hint | None:
    """An inspection's hint: its variable NaN, Inf or 0 at its captured pixels while an input it reads
    was never given (``hint_for`` over the pixels whose state is ok)."""
    from ..types import State
    from .data import inputs
    if insp.gtype is None or not getattr(insp, "per_pixel", True):
        return None
    ok = insp.states == State.OK
    return hint_for(insp.variable, insp.values[ok], inputs(insp), insp.shader)


def trace_hint(trace, x: int, y: int) -> Hint | None:
    """A traced pixel's hint: its first step whose value is NaN or Inf, where an input was never given."""
    from .data import binding_entries
    entries = {n: e for n, e in binding_entries(trace.scene, trace.uniforms).items() if "sdbg" not in n}
    return step_hint(trace.steps(x, y), entries, trace.shader)


def inspection_json(insp, doc: dict) -> dict:
    """An inspection's JSON (``report.data.to_json``) with its ``hints``: [] or the one hint."""
    hint = inspection_hint(insp)
    return {**doc, "hints": [hint.to_json()] if hint is not None else []}
