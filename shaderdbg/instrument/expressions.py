"""Values that live inside a statement: the sub-expressions a trace can record without changing the result.

`max(dot(N, L), 0.0)` in ``gl_FragColor = vec4(amb + max(dot(N, L), 0.0) * kd, 1.0);`` has no variable
of its own. A trace can pass it through ``_sdbg_pass(site, v)``, which records the value and returns it
unchanged. The candidates are the calls, operators and swizzles of the values statements assign, return or
pass on, in source order (a variable's own value is found as the variable first).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..syntax.model import ShaderInfo
from ..syntax.tree import descendants, syntax_tree
from ..types import glsl_type

#: the most sub-expressions recorded by one trace (each adds a record per pixel)
MAX_EXPRESSIONS = 32
_KINDS = ("function_call", "binary_expression", "unary_expression", "field_expression", "parenthesized_expression")
_SWIZZLE = re.compile(r"^([xyzw]{1,4}|[rgba]{1,4}|[stpq]{1,4})$")


@dataclass(frozen=True)
class Expression:
    """A sub-expression: its byte range in the parsed source, its line, function and text (one line)."""

    start: int
    end: int
    line: int
    function: str
    text: str

    @property
    def span(self) -> tuple[int, int]:
        return self.start, self.end


def subexpressions(info: ShaderInfo, limit: int | None = MAX_EXPRESSIONS) -> list[Expression]:
    """The sub-expressions of the shader's statements a trace can record, outermost first, each text once.

    Left out: names and literals (nothing computed), array elements and struct fields (a struct cannot
    pass through), a call of a function returning a struct, and a node starting where a branch condition
    or a returned value starts without being it (their own records wrap it: the order of the two would
    be ambiguous).

    Args:
        info: the parsed shader (3.30, a legacy shader's translation).
        limit: how many at most (None: all).

    Returns:
        [Expression], in source order.
    """
    tree = syntax_tree(info.source)
    data = info.source.encode()
    basic = {f.name for f in info.functions if glsl_type(f.return_type) is not None}
    starts = {s.start for s in info.statements}
    out, seen, guarded = [], set(), _guarded(tree.root_node)
    for node in _statement_nodes(tree.root_node, starts):
        function = next((s.function for s in info.statements if s.start == node.start_byte), "")
        for root in _values(node):
            for n in _inside(root):
                if n.type not in _KINDS or not _recordable(n, basic, info) or not _reads_something(n):
                    continue
                if n.start_byte in guarded and guarded[n.start_byte] != n.end_byte:
                    continue
                text = " ".join(data[n.start_byte:n.end_byte].decode().split())
                if text in seen:
                    continue
                seen.add(text)
                out.append(Expression(n.start_byte, n.end_byte, n.start_point[0] + 1, function, text))
                if limit is not None and len(out) >= limit:
                    return out
    return out


def _statement_nodes(root, starts: set[int]):
    """The declarations, expression statements and returns the parse counts as the shader's statements."""
    stack = [root]
    while stack:
        n = stack.pop()
        if n.type in ("local_declaration", "expression_statement", "return_statement") and n.start_byte in starts:
            yield n
            continue
        stack.extend(reversed(n.named_children))


def _values(stmt) -> list:
    """The values a statement computes: a declaration's initializers, an assignment's right side, a
    call statement's arguments, a returned value."""
    if stmt.type == "local_declaration":
        return [d.named_children[-1] for d in descendants(stmt, "declarator")
                if len(d.named_children) >= 3 or (d.named_children and d.named_children[-1].type not in
                                                  ("identifier", "type", "array_specifier"))]
    if stmt.type == "return_statement":
        return [c for c in stmt.named_children if c.type != "comment"][:1]
    expr = next((c for c in stmt.named_children if c.type != "comment"), None)
    if expr is None:
        return []
    if expr.type == "assignment_expression":
        return [expr.named_children[-1]]
    if expr.type == "function_call":
        args = expr.child_by_field_name("arguments") or next((c for c in expr.named_children
                                                             if c.type == "argument_list"), None)
        return list(args.named_children) if args else []
    return []


def _inside(root):
    """`root` and the nodes below it, outermost first (a statement's whole value too: a variable assigned
    again later keeps only its last value in a trace)."""
    stack = [root]
    while stack:
        n = stack.pop()
        yield n
        if n.type not in ("assignment_expression", "update_expression"):
            stack.extend(reversed(n.named_children))


def _recordable(n, basic: set[str], info: ShaderInfo) -> bool:
    """Whether a node's value is of a type ``_sdbg_pass`` takes (a scalar, vector or matrix)."""
    if n.type == "field_expression":
        field = n.named_children[-1]
        return bool(_SWIZZLE.match(field.text.decode()))
    if n.type == "function_call":
        callee = n.named_children[0]
        name = callee.text.decode()
        if "[" in name:
            return False                      # an array constructor
        if callee.type == "identifier" and name in {f.name for f in info.functions}:
            return name in basic
        return name not in info.structs       # a built-in or a constructor of a basic type
    return True


def _reads_something(n) -> bool:
    """Whether a node names a variable (else it is a constant: nothing of the student's to find)."""
    if n.type == "identifier" and n.parent is not None and n.parent.type != "function_call":
        return True
    return any(_reads_something(c) for c in n.named_children)


def _guarded(root) -> dict[int, int]:
    """Where branch conditions and returned values start -> where they end (the trace wraps them)."""
    out = {}
    stack = [root]
    while stack:
        n = stack.pop()
        cond = n.child_by_field_name("condition") if n.type in (
            "if_statement", "for_statement", "while_statement", "do_statement", "switch_statement",
            "conditional_expression") else None
        if cond is not None:
            out[cond.start_byte] = cond.end_byte
        if n.type == "return_statement":
            value = next((c for c in n.named_children if c.type != "comment"), None)
            if value is not None:
                out[value.start_byte] = value.end_byte
        stack.extend(n.named_children)
    return out
