"""The hazard map: find the calls GLSL leaves undefined (and the NaN/Inf in variables), instrument them, decode where they fired."""

from __future__ import annotations

import functools
import re
import string
from dataclasses import dataclass

import numpy as np

from .. import resources
from ..errors import ShaderDbgError, UsageError
from ..syntax.model import ShaderInfo
from ..syntax.tree import syntax_tree
from ..types import glsl_type
from .rewrite import Extension, site_edits

#: the built-ins instrumented, with the conditions under which GLSL leaves each undefined
#: (GLSL 4.60 §8) or IEEE makes a NaN or Inf; the order is the wrapper's k, k + 1
CALLS = {
    "pow": ("x < 0", "x = 0 and y <= 0"),
    "sqrt": ("x < 0",),
    "inversesqrt": ("x <= 0",),
    "log": ("x <= 0",),
    "log2": ("x <= 0",),
    "normalize": ("zero length",),
    "asin": ("|x| > 1",),
    "acos": ("|x| > 1",),
    "atan": ("x = 0 and y = 0",),       # atan(y, x) only; atan(y_over_x) is defined everywhere
    "smoothstep": ("edge0 >= edge1",),
    "mod": ("y = 0",),
}
DIVISION = "division by zero"
VARIABLE_KINDS = ("NaN", "Inf")
TARGETS = 2                    # RGBA32UI hazard targets (6 and 7)
MAX_SITES = 128 * TARGETS
FIRST_TARGET = 6
#: the probe `shaderdbg hazards` captures while it maps the hazards (any will do)
PROBE = "gl_FragCoord"

_SKIP = {"array_specifier", "case_label"}     # constant expressions: a call would not compile there


@dataclass(frozen=True)
class HazardSite:
    """One condition at one place in the user's source.

    Attributes:
        index: its bit in the hazard targets.
        line, column: where the call (or the assignment) is, 1-based, in the user's file.
        function: the function it is in.
        call: the built-in ("pow"), "/" or "/=" for a division, or "=" for a variable's check.
        kind: the condition, e.g. "x < 0", "division by zero", "NaN".
        text: the call's (or statement's) source text, shortened.
        variable: for a check, the variable checked.
    """

    index: int
    line: int
    column: int
    function: str
    call: str
    kind: str
    text: str
    variable: str | None = None


@dataclass
class HazardPlan:
    """The sites found in one shader and the instrumentation that watches them."""

    sites: list[HazardSite]
    extension: Extension


@dataclass
class HazardMap:
    """Where each hazard fired.

    Attributes:
        sites: every site watched, fired or not.
        fired: (H, W, N) bool, row 0 GL's bottom row; column i is ``sites[i]``.
        states: (H, W) the probe's State codes (discarded pixels are marked in the PNG).
    """

    sites: list[HazardSite]
    fired: np.ndarray
    states: np.ndarray

    def count(self, site: HazardSite) -> int:
        return int(np.count_nonzero(self.fired[..., site.index]))

    def pixels(self, site: HazardSite) -> list[list[int]]:
        """[[x, y], …] in GL window coordinates, bottom row first."""
        ys, xs = np.nonzero(self.fired[..., site.index])
        return [[int(x), int(y)] for y, x in zip(ys, xs)]

    @property
    def any(self) -> np.ndarray:
        """(H, W) bool: some hazard fired at the pixel."""
        return self.fired.any(axis=-1)


def plan(info: ShaderInfo) -> HazardPlan:
    """Find every hazard site of a shader and build the instrumentation that watches them.

    Args:
        info: the parsed shader.

    Returns:
        The sites and the Extension for ``instrument.instrument``.

    Raises:
        UsageError: more sites than the two hazard targets hold.
    """
    data = info.source.encode()
    sites: list[HazardSite] = []
    edits: list[tuple[int, int, str]] = []
    user_functions = {f.name for f in info.functions}

    def add(line, column, function, call, kinds, text, variable=None) -> int:
        first = len(sites)
        for kind in kinds:
            sites.append(HazardSite(len(sites), line, column, function, call, kind, text, variable))
        return first

    # variable checks first: a wrap's "{ " must open before a call inside the statement is renamed
    for var in info.variables:
        gtype = glsl_type(var.type)
        if (gtype is None or gtype.kind != "float" or var.array or var.storage in ("in", "uniform", "const")
                or "const" in var.qualifier.split()):      # a const local: a constant expression
            continue
        for site in var.assignments:
            if site.kind == "entry":
                continue
            if site.kind == "body":     # a parameter on entry, or a for-loop's variable each time round
                where = var.name_span[0] if var.storage == "param" else site.start
                text = f"{var.name} on entry to {site.function}()" if var.storage == "param" else \
                    f"{var.name} at the top of the loop body"
            else:
                where, text = site.start, _short(data[site.start:site.end])
            k = add(site.line, _column(data, where), site.function or "", "=", VARIABLE_KINDS, text, var.name)
            edits.extend(site_edits(site, f"_sdbg_hz_check({k}u, {var.name});", data))

    root = syntax_tree(info.source).root_node
    for fn in (n for n in root.children if n.type == "function_definition"):
        name = _function_name(fn, data)
        body = next((c for c in fn.children if c.type == "compound_statement"), None)
        if body is not None:
            _walk(body, data, name, user_functions, add, edits)
    if len(sites) > MAX_SITES:
        raise UsageError(f"the shader has {len(sites)} hazard conditions to watch; the hazard map "
                         f"holds {MAX_SITES}.")
    return HazardPlan(sites, Extension(edits, runtime_glsl(), "    _sdbg_hz_emit();"))


def _walk(root, data: bytes, function: str, user_functions, add, edits) -> None:
    """Pre-order, so that an outer call's insertions come before an inner one's at the same byte;
    with a stack, not recursion (a shader may nest deeper than Python's recursion limit)."""
    stack = [root]
    while stack:
        node = stack.pop()
        if node.type in _SKIP or (node.type == "local_declaration" and _is_const(node, data)):
            continue
        _visit(node, data, function, user_functions, add, edits)
        stack.extend(reversed(node.children))


def _visit(node, data: bytes, function: str, user_functions, add, edits) -> None:
    if node.type == "function_call":
        callee = node.child_by_field_name("function")
        args = node.child_by_field_name("arguments")
        name = data[callee.start_byte:callee.end_byte].decode() if callee is not None else ""
        n_args = len([c for c in args.named_children if c.type != "comment"]) if args is not None else 0
        if (callee is not None and callee.type == "identifier" and name in CALLS and name not in user_functions
                and args is not None and (name != "atan" or n_args == 2)):
            k = add(node.start_point[0] + 1, node.start_point[1] + 1, function, name, CALLS[name],
                    _short(data[node.start_byte:node.end_byte]))
            edits.append((callee.start_byte, callee.start_byte, "_sdbg_hz_"))
            edits.append((args.start_byte, args.start_byte, f"{k}u, "))
    elif node.type in ("binary_expression", "assignment_expression"):
        op = node.child_by_field_name("operator")
        right = node.child_by_field_name("right")
        symbol = data[op.start_byte:op.end_byte].decode() if op is not None else ""
        if symbol in ("/", "/=") and right is not None:
            k = add(op.start_point[0] + 1, op.start_point[1] + 1, function, symbol, (DIVISION,),
                    _short(data[node.start_byte:node.end_byte]))
            edits.append((right.start_byte, right.start_byte, f"_sdbg_hz_den({k}u, "))
            edits.append((right.end_byte, right.end_byte, ")"))


def _is_const(node, data: bytes) -> bool:
    head = data[node.start_byte:node.end_byte].decode().split("=", 1)[0]
    return "const" in head.split()


def _function_name(fn, data: bytes) -> str:
    decl = next((c for c in fn.children if c.type == "function_declarator"), None)
    name = decl.child_by_field_name("name") if decl is not None else None
    return data[name.start_byte:name.end_byte].decode() if name is not None else "?"


def _column(data: bytes, offset: int) -> int:
    return offset - (data.rfind(b"\n", 0, offset) + 1) + 1


def _short(text: bytes, limit: int = 60) -> str:
    one = " ".join(text.decode().split())
    return one if len(one) <= limit else one[: limit - 1] + "…"


@functools.cache
def runtime_glsl() -> str:
    """The hazard runtime: ``hazards.glsl`` and its wrappers written out for each type."""
    parts = [resources.glsl("hazards")]
    fill = lambda name, **kw: string.Template(resources.glsl(name)).substitute(**kw)  # noqa: E731
    parts += [fill("hazards_float", T=t) for t in ("float", "vec2", "vec3", "vec4")]
    parts += [fill("hazards_vector", T=t) for t in ("vec2", "vec3", "vec4")]
    for prefix, v4 in (("i", "ivec4"), ("u", "uvec4")):
        scalar = "int" if prefix == "i" else "uint"
        parts += [fill("hazards_integer", T=t, V=v4) for t in (scalar, *(f"{prefix}vec{n}" for n in (2, 3, 4)))]
    for cols in (2, 3, 4):
        for rows in (2, 3, 4):
            parts.append(fill("hazards_matrix", M=f"mat{cols}" if cols == rows else f"mat{cols}x{rows}", C=cols))
    return "\n".join(parts)


def unsupported(err: ShaderDbgError) -> ShaderDbgError:
    """A compile error that the hazard wrappers caused (a call of a type they have no overload
    for, such as a double), said as such; any other error as it is."""
    m = re.search(r"_sdbg_hz_(\w+)\(uint, ([^)]*)\)", str(err))
    if m is None:
        return err
    return UsageError(f"the hazard map cannot watch {m.group(1)}({m.group(2)}): its checks cover float, "
                      f"int and uint types; inspect without --hazards.")


def decode(sites: list[HazardSite], raw: list[np.ndarray], states: np.ndarray) -> HazardMap:
    """The hazard targets' texels to a HazardMap.

    Args:
        sites: from ``plan``.
        raw: the (H, W, 4) uint32 texels of the hazard targets read (the first, or both).
        states: (H, W) the probe's states.

    Returns:
        The HazardMap.
    """
    h, w = states.shape
    fired = np.zeros((h, w, len(sites)), bool)
    for site in sites:
        texels = raw[site.index // 128]
        fired[..., site.index] = (texels[..., (site.index >> 5) & 3] >> np.uint32(site.index & 31)) & 1 != 0
    return HazardMap(sites, fired, states)
