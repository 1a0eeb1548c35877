"""What mediump would do on a phone: every mediump (and default-precision) float result rounded to half precision."""

from __future__ import annotations

import dataclasses
import re

import numpy as np

from .. import resources
from ..errors import UsageError
from ..syntax.model import ShaderInfo
from ..syntax.tree import parse, syntax_tree
from .tree import Edits, first_code, nodes

# Desktop drivers ignore precision qualifiers. A 16-bit GPU evaluates an operation at the
# highest precision among its operands (GLSL ES 1.00 §4.5.2, 3.00 §4.5.3), a variable without
# a qualifier having the default (`precision X float;`, else mediump), a literal none. So
# the rewrite wraps each arithmetic operation and built-in call whose operands are at most
# mediump (lowp too) in _sdbg_f16(…), which rounds as an fp16 register holds the value, and
# each `x op= y` of a mediump x likewise. It adds no newline; the probe then captures what the
# phone would hold. int results go through identity overloads (ES ints are not emulated).

MODES = {"mediump": "fp16"}
RANK = {"lowp": 1, "mediump": 1, "highp": 2}
ARITHMETIC = {"+", "-", "*", "/"}
FLOATS = re.compile(r"^(?:float|vec\d|mat\d(?:x\d)?)$")
FLOAT_LITERAL = re.compile(r"^(?:\d+\.\d*|\.\d+|\d+(?=[eE]))(?:[eE][+-]?\d+)?[fF]?$")


def parse_mode(text: str | None) -> str | None:
    """``mediump=fp16`` -> "fp16"; None -> None.

    Raises:
        UsageError: any other value.
    """
    if text is None:
        return None
    name, _, value = text.partition("=")
    if MODES.get(name.strip()) != value.strip():
        raise UsageError(f"--precision takes mediump=fp16, not '{text}'.")
    return "fp16"


def default_precision(e: Edits, root) -> str:
    """The float precision a variable without a qualifier has on the phone: the last `precision X
    float;` (one under `#ifdef GL_ES` counts: a phone defines GL_ES), else mediump (a desktop
    shader says nothing, and the question is what mediump would do)."""
    found = "mediump"
    for n in nodes(root):
        if n.type == "declaration" and n.children and n.children[0].type == "precision":
            words = e.text(n).split()
            if len(words) >= 3 and words[2].rstrip(";") == "float":
                found = words[1]
    return found


def emulate(info: ShaderInfo) -> tuple[ShaderInfo, int]:
    """The shader with mediump float operations rounded to fp16 after each one.

    Args:
        info: the parse the pipeline works on (a legacy or dialect shader's translation's).

    Returns:
        (its parse, rewritten; statements, globals and version as in `info`), and how many
        operations were wrapped.
    """
    source = info.source
    e = Edits(source)
    root = syntax_tree(source).root_node
    default = default_precision(e, root)
    count = 0

    def precision(node) -> int:
        """0: no precision (a literal, a non-float), else RANK of the node's value."""
        t = node.type
        if t == "identifier":
            var = info.visible(e.text(node), node.start_byte)
            if var is None or not FLOATS.match(var.type):
                return 0
            word = next((w for w in var.qualifier.split() if w in RANK), default)
            return RANK[word]
        if t == "number_literal":
            return 0
        if t == "function_call":
            callee = node.child_by_field_name("function")
            user = callee is not None and info.function(e.text(callee)) is not None
            if user:
                return RANK[default]
            args = node.child_by_field_name("arguments")
            return max((precision(a) for a in (args.children if args is not None else [])), default=0)
        if t in ("field_expression", "subscript_expression"):
            return precision(node.children[0])
        return max((precision(c) for c in node.children if c.is_named), default=0)

    def mediump_var(node, at: int | None = None) -> bool:
        var = info.visible(e.text(node), node.start_byte if at is None else at) if node.type == "identifier" else None
        return var is not None and not var.array and FLOATS.match(var.type) is not None and \
            RANK[next((w for w in var.qualifier.split() if w in RANK), default)] == 1

    wrapped: set[int] = set()

    def wrap(node) -> None:
        nonlocal count
        e.replace((node.start_byte, node.start_byte), "_sdbg_f16(")
        e.replace((node.end_byte, node.end_byte), ")")
        wrapped.add(node.id)
        count += 1

    bodies = [n for n in nodes(root) if n.type == "function_definition"]
    stores = []     # (value, target): a value stored into a mediump variable is held at fp16
    for body in bodies:
        for n in nodes(body):
            named = n.parent is not None and n.parent.type == "declarator" and n.parent.child_by_field_name("name") \
                is not None and n.parent.child_by_field_name("name").id == n.id
            if n.type == "identifier" and n.parent is not None and not named and mediump_var(n) and info.visible(e.text(n), n.start_byte).storage in ("in", "uniform"):
                wrap(n)     # an input or uniform held at mediump is an fp16 value when read
                continue
            if n.type == "declarator" and n.child_by_field_name("value") is not None:
                stores.append((n.child_by_field_name("value"), n.child_by_field_name("name"), n.end_byte))
            elif n.type == "assignment_expression" and e.text(n.child_by_field_name("operator")) == "=":
                stores.append((n.child_by_field_name("right"), n.child_by_field_name("left"), None))
            rounded = False
            if n.type == "binary_expression":
                op = n.child_by_field_name("operator")
                rounded = op is not None and e.text(op) in ARITHMETIC
            elif n.type == "function_call":
                callee = n.child_by_field_name("function")
                rounded = (callee is not None and callee.type == "identifier"
                           and info.function(e.text(callee)) is None and e.text(callee) in BUILTINS)
            elif n.type == "assignment_expression":
                op = n.child_by_field_name("operator")
                left = n.child_by_field_name("left")
                if op is not None and e.text(op) != "=" and e.text(op)[0] in "+-*/" and left is not None \
                        and left.type == "identifier" and precision(left) == 1:
                    name = e.text(left)
                    e.replace(op, f"= _sdbg_f16({name} {e.text(op)[0]} (")
                    e.replace((n.end_byte, n.end_byte), "))")
                    count += 1
                    right = n.child_by_field_name("right")
                    if right is not None and right.type == "number_literal" and FLOAT_LITERAL.match(e.text(right)):
                        wrap(right)
                continue
            if rounded and precision(n) == 1:
                wrap(n)
                args = n.child_by_field_name("arguments") if n.type == "function_call" else n
                for c in (args.children if args is not None else []):
                    if c.type == "number_literal" and FLOAT_LITERAL.match(e.text(c)):
                        wrap(c)     # a 16-bit ALU holds the constant in a 16-bit register too
    for value, target, at in stores:
        if value is not None and target is not None and value.id not in wrapped and mediump_var(target, at) \
                and precision(value) != 1:
            wrap(value)     # a highp result (or a literal) stored at mediump
    if count:
        runtime = " ".join(l for l in resources.glsl("fp16").splitlines() if l and not l.startswith("//"))
        at = first_code(root, e.data, info.first_declaration)
        e.replace((at, at), runtime + " ")
    out = parse(e.applied())
    functions = {f.name for f in info.functions}
    kept = {s.function for s in info.statements}
    globals_ = {v.name for v in info.globals}
    return dataclasses.replace(out, version=info.version, version_profile=info.version_profile,
                               statements=[s for s in out.statements if s.function in kept],
                               globals=[v for v in out.globals if v.name in globals_],
                               functions=[f for f in out.functions if f.name in functions]), count


#: built-in functions whose result a 16-bit GPU computes at the operands' precision
BUILTINS = {"sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
            "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt", "abs", "sign", "floor", "trunc", "round",
            "roundEven", "ceil", "fract", "mod", "min", "max", "clamp", "mix", "step", "smoothstep", "length",
            "distance", "dot", "cross", "normalize", "faceforward", "reflect", "refract", "radians", "degrees",
            "fma", "matrixCompMult", "outerProduct", "transpose", "determinant", "inverse", "dFdx", "dFdy",
            "fwidth", "texture", "texture2D", "textureLod", "texelFetch", "textureProj"}


def compare(emulated, exact, mode: str, wrapped: int) -> dict:
    """How far the fp16 emulation moved a probe's values (pixels or vertices captured in both).

    Returns:
        {"mode", "operations" (wrapped), "compared", "changed", "max_abs", "max_rel"} (floats; None
        where nothing was compared).
    """
    both = np.asarray(emulated.frame.captured if hasattr(emulated, "frame") else emulated.captured, bool) & \
        np.asarray(exact.frame.captured if hasattr(exact, "frame") else exact.captured, bool)
    a = np.asarray(emulated.values, np.float64)[both]
    b = np.asarray(exact.values, np.float64)[both]
    with np.errstate(invalid="ignore", divide="ignore"):
        diff = np.where(np.isnan(a) & np.isnan(b), 0.0, np.abs(a - b))
        rel = np.where(diff == 0, 0.0, diff / np.abs(b))
    changed = int(np.any(diff != 0, axis=-1).sum()) if diff.size else 0
    finite = diff[np.isfinite(diff)]
    return {"mode": f"mediump={mode}", "operations": wrapped, "compared": int(both.sum()), "changed": changed,
            "max_abs": float(np.max(diff)) if diff.size else None,
            "max_rel": float(np.nanmax(rel)) if rel.size and finite.size else None}
