"""GLSL-like expressions over a step's recorded values (breakpoint conditions, log messages, watches):
read into a small syntax tree and worked out in numpy at the values' own precision — no draw."""

from __future__ import annotations

import ast
import re

import numpy as np

from ..errors import BadValue

#: GLSL's operators that Python spells otherwise (``!`` but not ``!=``)
_SPELLINGS = ((re.compile(r"&&"), " and "), (re.compile(r"\|\|"), " or "), (re.compile(r"!(?!=)"), " not "),
              (re.compile(r"\btrue\b"), "True"), (re.compile(r"\bfalse\b"), "False"),
              (re.compile(r"(\d)[fFuU]\b"), r"\1"))
_SWIZZLE = {c: i for i, c in enumerate("xyzw")} | {c: i for i, c in enumerate("rgba")} | \
           {c: i for i, c in enumerate("stpq")}


def _vec(*args):
    return np.concatenate([np.ravel(np.asarray(a)) for a in args])


def _sized(n, kind=np.float32):
    def make(*args):
        v = _vec(*args).astype(kind)
        return np.repeat(v, n) if v.size == 1 else v[:n] if v.size >= n else _bad_size(n, v.size)
    return make


def _bad_size(n, got):
    raise BadValue(f"a vec{n} needs {n} components (got {got}).")


def _normalize(v):
    v = np.asarray(v)
    return v / np.sqrt(np.sum(v * v))


#: the built-in functions a condition may call
FUNCTIONS = {
    "abs": np.abs, "sign": np.sign, "floor": np.floor, "ceil": np.ceil, "sqrt": np.sqrt,
    "fract": lambda v: v - np.floor(v), "min": np.minimum, "max": np.maximum,
    "clamp": lambda v, lo, hi: np.minimum(np.maximum(v, lo), hi),
    "mix": lambda a, b, t: a * (1 - t) + b * t, "step": lambda e, v: np.where(v < e, 0.0, 1.0).astype(np.float32),
    "length": lambda v: np.sqrt(np.sum(np.asarray(v) * np.asarray(v))),
    "distance": lambda a, b: np.sqrt(np.sum((np.asarray(a) - b) ** 2)),
    "dot": lambda a, b: np.sum(np.asarray(a) * b), "normalize": _normalize,
    "isnan": np.isnan, "isinf": np.isinf, "any": lambda v: bool(np.any(v)), "all": lambda v: bool(np.all(v)),
    "float": np.float32, "int": lambda v: np.int32(np.trunc(v)), "bool": bool,
    "vec2": _sized(2), "vec3": _sized(3), "vec4": _sized(4),
    "ivec2": _sized(2, np.int32), "ivec3": _sized(3, np.int32), "ivec4": _sized(4, np.int32),
}


class Unresolved(Exception):
    """A name the expression reads has no value at this step (not an error of the expression)."""


def parse(text: str) -> ast.expr:
    """Read a GLSL-like expression: arithmetic, comparisons, ``&&``/``||``/``!``, swizzles, indexing,
    fields and the calls in FUNCTIONS.

    Raises:
        BadValue: it does not read as such an expression.
    """
    spelled = text
    for pattern, replacement in _SPELLINGS:
        spelled = pattern.sub(replacement, spelled)
    try:
        tree = ast.parse(spelled.strip(), mode="eval").body
    except SyntaxError:
        raise BadValue(f"cannot read the expression '{text}'.") from None
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS):
            name = node.func.id if isinstance(node.func, ast.Name) else ast.unparse(node.func)
            raise BadValue(f"'{name}' is not a function an expression here may call "
                           f"(known: {', '.join(sorted(FUNCTIONS))}).")
        if not isinstance(node, _ALLOWED):
            raise BadValue(f"'{ast.unparse(node)}' is not part of the expressions a condition takes.")
    return tree


def names(tree: ast.expr) -> set[str]:
    """The variables an expression reads (the roots of its paths)."""
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} - set(FUNCTIONS) - {"True", "False"}


def is_path(tree: ast.expr) -> bool:
    """A name with fields, swizzles and constant indices only: a value the trace holds as it is."""
    while isinstance(tree, (ast.Attribute, ast.Subscript)):
        if isinstance(tree, ast.Subscript) and not isinstance(tree.slice, ast.Constant):
            return False
        tree = tree.value
    return isinstance(tree, ast.Name)


def evaluate(tree: ast.expr, scope: dict):
    """Work an expression out over `scope` (name -> numpy value, or a dict of a struct's fields / an
    array's elements by index).

    Raises:
        Unresolved: a name has no value in `scope`.
        BadValue: the expression does not fit the values (a bad swizzle, index or operand).
    """
    try:
        return _eval(tree, scope)
    except (Unresolved, BadValue):
        raise
    except (TypeError, ValueError, IndexError) as e:
        raise BadValue(f"'{ast.unparse(tree)}' does not work out here: {e}.") from None


def truth(value, text: str) -> bool:
    """A condition's value as a boolean (a bool, or a bvec reduced by any()/all() beforehand)."""
    v = np.asarray(value)
    if v.dtype != bool or v.size != 1:
        kind = "a vector of booleans (use any() or all())" if v.dtype == bool else f"a {v.dtype} value"
        raise BadValue(f"the condition '{text}' is {kind}, not a boolean.")
    return bool(v.reshape(()))


_ALLOWED = (ast.Expression, ast.BoolOp, ast.And, ast.Or, ast.BinOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Mod,
            ast.UnaryOp, ast.USub, ast.UAdd, ast.Not, ast.Compare, ast.Lt, ast.LtE, ast.Gt, ast.GtE, ast.Eq,
            ast.NotEq, ast.Name, ast.Load, ast.Constant, ast.Attribute, ast.Subscript, ast.Call)

_BINARY = {ast.Add: np.add, ast.Sub: np.subtract, ast.Mult: np.multiply, ast.Div: np.divide, ast.Mod: np.mod}
_COMPARE = {ast.Lt: np.less, ast.LtE: np.less_equal, ast.Gt: np.greater, ast.GtE: np.greater_equal,
            ast.Eq: np.equal, ast.NotEq: np.not_equal}


def _eval(node, scope):
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool):
            return np.bool_(node.value)
        if isinstance(node.value, int):
            return np.int32(node.value)
        if isinstance(node.value, float):
            return np.float32(node.value)
        raise BadValue(f"'{node.value!r}' is not a GLSL value.")
    if isinstance(node, ast.Name):
        if node.id not in scope:
            raise Unresolved(node.id)
        return scope[node.id]
    if isinstance(node, ast.Attribute):
        return _member(_eval(node.value, scope), node.attr)
    if isinstance(node, ast.Subscript):
        return _index(_eval(node.value, scope), _eval(node.slice, scope))
    if isinstance(node, ast.UnaryOp):
        v = _eval(node.operand, scope)
        return np.logical_not(v) if isinstance(node.op, ast.Not) else -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, ast.BinOp):
        a, b = _eval(node.left, scope), _eval(node.right, scope)
        with np.errstate(all="ignore"):
            return _BINARY[type(node.op)](*_common(a, b))
    if isinstance(node, ast.BoolOp):
        values = [truth(_eval(v, scope), ast.unparse(v)) for v in node.values]
        return np.bool_(all(values) if isinstance(node.op, ast.And) else any(values))
    if isinstance(node, ast.Compare):
        left, result = _eval(node.left, scope), np.bool_(True)
        for op, right_node in zip(node.ops, node.comparators):
            right = _eval(right_node, scope)
            out = _COMPARE[type(op)](*_common(left, right))
            if isinstance(op, (ast.Eq, ast.NotEq)) and np.ndim(out):     # GLSL's == compares whole vectors
                out = np.all(out) if isinstance(op, ast.Eq) else np.any(out)
            result, left = np.logical_and(result, out), right
        return result
    if isinstance(node, ast.Call):
        args = [_eval(a, scope) for a in node.args]
        with np.errstate(all="ignore"):
            return FUNCTIONS[node.func.id](*args)
    raise BadValue(f"'{ast.unparse(node)}' is not part of the expressions a condition takes.")


def _common(a, b):
    """Operands at one precision: a float32 value keeps a literal from widening it."""
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype == np.float32 or b.dtype == np.float32:
        return a.astype(np.float32), b.astype(np.float32)
    return a, b


def _member(value, name: str):
    if isinstance(value, dict):
        if name not in value:
            raise BadValue(f"no field '{name}' (fields: {', '.join(str(k) for k in value)}).")
        return value[name]
    v = np.asarray(value)
    try:
        picks = [_SWIZZLE[c] for c in name]
    except KeyError:
        raise BadValue(f"'.{name}' is not a swizzle.") from None
    if v.ndim != 1 or max(picks) >= v.size:
        raise BadValue(f"'.{name}' picks components a value of {v.size} does not have.")
    return v[picks[0]] if len(picks) == 1 else v[picks]


def _index(value, index):
    i = int(np.asarray(index))
    if isinstance(value, dict):
        if i not in value:
            raise BadValue(f"no element [{i}] (recorded: {', '.join(str(k) for k in value)}).")
        return value[i]
    v = np.asarray(value)
    if v.ndim == 0 or not 0 <= i < v.shape[0]:
        raise BadValue(f"index [{i}] is outside a value of {v.shape[0] if v.ndim else 1}.")
    return v[i]
