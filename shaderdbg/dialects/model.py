"""What a dialect's translation made: the desktop source, its changes, the inputs and constants it provides."""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field

import numpy as np

from ..syntax.tree import parse

#: added to a Shadertoy shader's "undeclared" errors: the usual cause
COMMON = " (in a Shadertoy shader such a name often comes from the Common tab: paste that tab into the file)"


@dataclass
class Change:
    """One thing the translation did: what it was, what it became, on which user lines."""

    name: str
    became: str
    lines: list[int]


@dataclass
class Input:
    """A value the dialect provides that the user may set (Shadertoy's iTime…).

    Attributes:
        name: the GLSL path (``iChannelResolution[0]``).
        type: its GLSL type.
        default: its value when not given, or a function of the scene spec giving it (derived:
            the frame's size, a bound image's), see ``note``.
        note: where the default comes from, in words.
    """

    name: str
    type: str
    default: object
    note: str = ""


@dataclass
class SpecConstant:
    """A Vulkan specialization constant: ``layout(constant_id = N) const T NAME = V;``."""

    name: str
    id: int
    type: str
    default: str
    line: int
    span: tuple[int, int] = (0, 0)    # the initializer's bytes in the shader as written


@dataclass
class Dialect:
    """A shader of another dialect and its desktop translation.

    Attributes:
        name: "es1", "es3", "shadertoy" or "vulkan".
        title: in words (``GLSL ES 3.00``, ``Shadertoy``, ``Vulkan GLSL 450``).
        source: the desktop source; line N is the user's line N.
        user_source: the shader as written.
        stage: "fragment" or "vertex".
        version: the desktop #version it is compiled as.
        preamble: what goes before the compiled source (a ``#version`` for a shader with none).
        changes: what was translated.
        renamed: a name the translation declares -> what the user knows it as.
        inputs: values the dialect provides (Shadertoy's), by path.
        specs: specialization constants by name.
        legacy: the source goes on through the legacy translation (GLSL ES 1.00).
        path: the shader's path or name.
        functions: functions the translation added (their statements are no place of the user's).
        hidden: globals the translation redeclares that are no input of the scene (gl_FragCoord).
    """

    name: str
    title: str
    source: str
    user_source: str
    stage: str
    version: int
    preamble: str = ""
    changes: list[Change] = field(default_factory=list)
    renamed: dict[str, str] = field(default_factory=dict)
    inputs: dict[str, Input] = field(default_factory=dict)
    specs: dict[str, SpecConstant] = field(default_factory=dict)
    legacy: bool = False
    path: str = "<shader>"
    functions: tuple[str, ...] = ()
    hidden: tuple[str, ...] = ()

    @property
    def names(self) -> dict[str, str]:
        """Every global the translation declares -> the user's name for it (``vars`` lists them apart)."""
        return {**self.renamed, **{re.split(r"\[", p)[0]: re.split(r"\[", p)[0] for p in self.inputs}}

    def shown(self, text: str) -> str:
        """Text (a driver message) with the translation's names back to the user's; a Shadertoy
        shader that names what it does not declare is told where such names usually live."""
        for core, mine in self.renamed.items():
            text = re.sub(rf"\b{re.escape(core)}\b", mine, text)
        if self.name == "shadertoy" and COMMON not in text and self._missing(text):
            text = text.split("\n", 1)[0] + COMMON + ("\n" + text.split("\n", 1)[1] if "\n" in text else "")
        return text

    def _missing(self, text: str) -> bool:
        """Whether a driver message names a variable or function the shader declares nowhere."""
        m = re.search(r"`(\w+)' undeclared|no function with name '(\w+)'", text.split("\n", 1)[0])
        if m is None:
            return False
        info = parse(self.user_source)
        return not info.named(m.group(1) or "") and info.function(m.group(2) or "") is None

    def to_json(self) -> dict:
        """{"dialect", "title", "compiled_as", "translated": [{name, became, lines}], "specialization": …}."""
        return {"dialect": self.name, "title": self.title, "compiled_as": f"GLSL {self.version} core",
                "translated": [dataclasses.asdict(c) for c in self.changes],
                **({"specialization": {s.name: {"constant_id": s.id, "type": s.type, "default": s.default}
                                       for s in self.specs.values()}} if self.specs else {})}

    def rows(self) -> list[dict]:
        """What ``vars`` lists beside the shader's own names: the dialect's inputs and constants."""
        rows = [{"name": i.name, "kind": f"{self.name} input", "type": i.type, "line": 0, "lines": [],
                 "value": i.note or f"default {_format(i.default)}"} for i in self.inputs.values()]
        rows += [{"name": s.name, "kind": "specialization constant", "type": s.type, "line": s.line,
                  "lines": [s.line], "value": f"constant_id {s.id}, default {s.default}"}
                 for s in self.specs.values()]
        return rows


@dataclass
class DialectState:
    """What one inspection of a dialect shader was given: the dialect and the values it chose."""

    dialect: Dialect
    defaulted: set[str]                    # inputs held at the dialect's default (not given)
    specialized: dict[str, str]            # specialization constant -> the value given

    def entries(self, entries: dict[str, dict]) -> dict[str, dict]:
        """Report entries with the dialect's defaults marked, and the specialization constants added."""
        out = {}
        for path, entry in entries.items():
            if path in self.dialect.renamed:
                continue
            if path in self.defaulted:
                entry = {**entry, "how": "default", "note": f"{self.dialect.title}'s default"
                         + (f": {self.dialect.inputs[path].note}" if self.dialect.inputs[path].note else "")}
            out[path] = entry
        for s in self.dialect.specs.values():
            given = s.name in self.specialized
            out[s.name] = {"type": s.type, "how": "specialized" if given else "default", "storage": "const",
                           "value": _number(self.specialized.get(s.name, s.default)),
                           "note": f"specialization constant {s.id}"}
        return out

    def to_json(self) -> dict:
        return {**self.dialect.to_json(), "specialized": {k: _number(v) for k, v in self.specialized.items()}}


class Fault(Exception):
    """A construct the translation cannot carry over, at a user line (raised by the dialect modules)."""

    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line, self.message = line, message


def _format(value) -> str:
    return ", ".join(f"{float(x):g}" for x in np.ravel(value))


def _number(text):
    try:
        return int(text)
    except (TypeError, ValueError):
        try:
            return float(text)
        except (TypeError, ValueError):
            return text
