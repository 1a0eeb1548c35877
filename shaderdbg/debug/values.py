"""Recorded values as a debugger shows them: trees (vector components, matrix columns, struct fields,
array elements as children) and the scope an expression reads (name -> numpy value or nested dict)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ..report.data import format_value
from ..types import GlslType, glsl_type

_SEGMENT = re.compile(r"\.?(\w+)|\[(\d+)\]")
_COMPONENTS = "xyzw"


@dataclass(frozen=True)
class Recorded:
    """One leaf's value: its type as GL resolved it and its components (column-major for a matrix)."""

    gtype: GlslType
    value: np.ndarray

    def shaped(self) -> np.ndarray:
        """The value as numpy holds it for an expression: a scalar, a vector, or (columns, rows)."""
        v = np.asarray(self.value)
        if self.gtype.is_matrix:
            return v.reshape(self.gtype.columns, self.gtype.rows)
        return v.reshape(()) if self.gtype.components == 1 else v


@dataclass
class Node:
    """A value to show: a leaf's components or a struct's/array's members are its children.

    Attributes:
        name: what it is called under its parent (``n``, ``x``, ``[1]``, ``albedo``).
        path: the GLSL path that reads it (``lights[1].color.x``).
        type: the GLSL type name ("" where only the members' types are known).
        text: the value as GLSL writes it.
        children: its members, in order.
    """

    name: str
    path: str
    type: str
    text: str
    children: list["Node"] = field(default_factory=list)


def segments(path: str) -> list[str | int]:
    """A GLSL path's parts: ``lights[1].color`` -> ["lights", 1, "color"]."""
    return [int(i) if i else n for n, i in _SEGMENT.findall(path)]


def scope(values: dict[str, Recorded]) -> dict:
    """The names an expression reads: each root a numpy value, or a dict of fields/elements."""
    out: dict = {}
    for path, rec in values.items():
        parts = segments(path)
        if not parts:
            continue
        here = out
        for part in parts[:-1]:
            here = here.setdefault(part, {})
            if not isinstance(here, dict):
                break
        else:
            here[parts[-1]] = rec.shaped()
    return out


def trees(values: dict[str, Recorded]) -> list[Node]:
    """The values as trees, one per root name, in the order first recorded."""
    roots: dict = {}
    for path, rec in values.items():
        parts = segments(path)
        here = roots
        for part in parts[:-1]:
            here = here.setdefault(part, {})
            if isinstance(here, Recorded):
                break
        else:
            here[parts[-1]] = rec
    return [_node(k, _join("", k), v) for k, v in roots.items()]


def leaf(name: str, path: str, rec: Recorded) -> Node:
    """A recorded value's node: a vector's components, a matrix's columns (each a vector) as children."""
    g, v = rec.gtype, np.asarray(rec.value)
    children = []
    if g.is_matrix:
        column = glsl_type(f"vec{g.rows}")
        children = [leaf(f"[{c}]", f"{path}[{c}]", Recorded(column, v[c * g.rows:(c + 1) * g.rows]))
                    for c in range(g.columns)]
    elif g.components > 1:
        scalar = glsl_type(g.kind)
        children = [Node(_COMPONENTS[i], f"{path}.{_COMPONENTS[i]}", scalar.name, format_value(v[i:i + 1], scalar))
                    for i in range(g.components)]
    return Node(name, path, g.name, format_value(v, g), children)


def _node(key, path: str, value) -> Node:
    name = f"[{key}]" if isinstance(key, int) else str(key)
    if isinstance(value, Recorded):
        return leaf(name, path, value)
    children = [_node(k, _join(path, k), v) for k, v in value.items()]
    types = {c.type for c in children}
    array = all(isinstance(k, int) for k in value)
    type_name = f"{types.pop()}[]" if array and len(types) == 1 else ""
    inner = ", ".join(c.text if array else f"{c.name}: {c.text}" for c in children[:4])
    text = ("[" if array else "{") + inner + (", …" if len(children) > 4 else "") + ("]" if array else "}")
    return Node(name, path, type_name, text, children)


def _join(path: str, key) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else str(key)


def recorded(gtype: GlslType | None, value) -> Recorded | None:
    """A step's (or a capture's) value as a Recorded, None where it has none."""
    if gtype is None or value is None:
        return None
    return Recorded(gtype, np.asarray(value))


def as_recorded(value) -> Recorded | None:
    """An expression's numpy result as a Recorded (its type from its shape and dtype), None for a
    struct or array (a dict)."""
    if isinstance(value, dict):
        return None
    v = np.asarray(value)
    kind = {"b": "bool", "i": "int", "u": "uint"}.get(v.dtype.kind, "float")
    prefix = {"bool": "b", "int": "i", "uint": "u"}.get(kind, "")
    if v.ndim == 2:
        c, r = v.shape
        gtype = glsl_type(f"mat{c}" if c == r else f"mat{c}x{r}")
    elif v.ndim == 1 and 2 <= v.size <= 4:
        gtype = glsl_type(f"{prefix}vec{v.size}")
    elif v.size == 1:
        gtype = glsl_type(kind)
    else:
        return None
    dtype = {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": bool}[kind]
    return Recorded(gtype, v.astype(dtype).ravel())
