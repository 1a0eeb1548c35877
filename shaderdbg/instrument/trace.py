"""The trace's rewrite: every statement that produces a value, every branch decision, call, return and
discard records itself into the fragment's log (``glsl/trace.glsl``), on the user's own lines."""

from __future__ import annotations

import string
from dataclasses import dataclass, field

from .. import resources
from ..errors import ShaderDbgError, UnknownVariable
from ..syntax.model import ShaderInfo, Site, Variable
from ..syntax.tree import descendants, syntax_tree, walk
from ..types import glsl_type
from .focus import Choice, Focus, choose
from .plan import default_variable, label, leaf_paths, settle
from .rewrite import Instrumented, rewrite_base, site_edits, wrap

#: the kinds of record, as reports name them ("statement": one that produces no value, a void call or a
#: break/continue, marked so that coverage sees it ran; "expression": a sub-expression asked for)
KINDS = ("input", "assign", "branch", "call", "return", "discard", "statement", "loop", "expression")
#: loop statements: their entry is marked, so that iterations can be counted
LOOPS = {"for_statement": "for", "while_statement": "while", "do_statement": "do"}
_BRANCHES = {"if_statement": "if", "switch_statement": "switch", **LOOPS}
#: leaves of a struct or array recorded one by one, at most
MAX_LEAVES = 16


@dataclass(frozen=True)
class TraceSite:
    """One place that records into the log.

    Attributes:
        id: its number in the log's head words.
        kind: "input", "assign", "branch", "call", "return", "discard", "statement" (one without a
            value) or "loop" (a loop's entry, for counting its iterations; not a step of its own).
        line: the user's line.
        function: the function it is in (None: an input, recorded on entry).
        name: the variable or GLSL path (input, assign), the construct for a branch ("if",
            "for", "while", "do", "switch", "?:"), the function for a call or return.
        type: the declared type, where the parse knows it.
        text: the statement's source text (its first line).
        loop: the id of the innermost loop's entry mark around it, if any.
        span: the byte range of the statement or expression it records.
        label: an assignment's or input's variable as reports name it: ``x``, or ``x@6`` (``s@6.a``) where
            the name is declared more than once (``plan.label``); None for other kinds.
        scope: the byte range in which that variable is visible.
    """

    id: int
    kind: str
    line: int
    function: str | None
    name: str | None
    type: str | None
    text: str
    loop: int | None = None
    span: tuple[int, int] = (0, 0)
    label: str | None = None
    scope: tuple[int, int] | None = None

    @property
    def key(self) -> str | None:
        """The variable (path) it records, told from any other of the same name."""
        return self.label or self.name


@dataclass
class TracePlan:
    """Every site of a traced shader, by id; the loop entries; the instrumented source.

    ``focus``: what is recorded; ``defaults``: a name declared more than once -> the label of the declaration it means without a
    line (``plan.default_variable``: main's outermost), when there is one.
    """

    sites: list[TraceSite] = field(default_factory=list)
    loops: dict[int, int] = field(default_factory=dict)     # a loop's entry mark -> its condition's site
    defaults: dict[str, str] = field(default_factory=dict)
    focus: Focus = field(default_factory=Focus)
    choice: Choice | None = None            # what was recorded and what left out (``focus.choose``)

    def add(self, kind: str, line: int, function, name, type_name, text: str, span, loop, label=None,
            scope=None) -> int:
        """A new site's id; 0 (nothing to instrument) where the focus does not record it."""
        if not self.focus.records(function, line):
            return 0
        self.sites.append(TraceSite(len(self.sites) + 1, kind, line, function, name, type_name, text, loop, span,
                                    label, scope))
        return len(self.sites)


def instrument_trace(info: ShaderInfo, sweep: list[str] = (), fed_inputs: bool = True,
                     storage: bool = True, stage: str = "fragment",
                     expressions: tuple[tuple[int, int], ...] = (),
                     focus: Focus | None = None) -> tuple[Instrumented, TracePlan]:
    """Build the traced shader.

    Args:
        info: the parsed shader (GLSL 3.30 or later).
        sweep: input and uniform paths that vary per pixel (read from textures).
        fed_inputs: hold or sweep the fragment inputs here (no vertex stage of the user's); False:
            they are interpolated from the user's vertex stage, on a mesh (the depth test then runs
            before the shader, so that a pixel's log is the fragment the framebuffer keeps).
        storage: write the log to a storage buffer (GL 4.3+); else through the colour targets.
        stage: "fragment", or "vertex" (a region per vertex; storage buffers only).
        expressions: byte ranges of sub-expressions to record as they pass (``expressions.subexpressions``),
            each a site of kind "expression" named by its text.
        focus: what to record (``focus.Focus``); None: everything, unless the records would make the
            compiled program many times the shader's own (``focus.choose``: the costliest helpers are left
            out then, and ``plan.choice`` says which).

    Returns:
        The instrumented shader and its trace plan.
    """
    unknown = sorted(set(focus.functions or ()) - {f.name for f in info.functions}) if focus else []
    if unknown:
        raise UnknownVariable(unknown[0], [f.name for f in info.functions], what="function to record")
    args = (info, sweep, fed_inputs, storage, stage, expressions)
    out, plan = _build(*args, focus if focus is not None and focus.everything else Focus(everything=True))
    if focus is None or not focus.everything:
        choice = choose(info, [(s.kind, s.function, s.line, s.type) for s in plan.sites], focus)
        if choice.left_out or focus is not None:
            out, plan = _build(*args, choice.focus)
        plan.choice = choice
    return out, plan


def _build(info: ShaderInfo, sweep, fed_inputs: bool, storage: bool, stage: str, expressions,
           focus: Focus) -> tuple[Instrumented, TracePlan]:
    """``instrument_trace`` with the focus decided."""
    base = rewrite_base(info, sweep, stage, fed_inputs)
    vertex = stage == "vertex"
    plan = TracePlan(focus=focus)
    tree = syntax_tree(info.source)
    loops: list[tuple[int, int, int]] = []      # (start, end, entry mark) of each loop marked so far

    def loop_of(offset: int) -> int | None:
        inside = [(s, e, mark) for s, e, mark in loops if s <= offset < e]
        return min(inside, key=lambda t: t[1] - t[0])[2] if inside else None

    lines = info.source.splitlines()

    def text_of(start: int, end: int) -> str:
        """The user's line a site stands on (a debugger's view), trimmed."""
        line = _line(base.data, start)
        return lines[line - 1].strip() if line <= len(lines) else ""

    edits = list(base.edits)
    # loop entries first: marks before the loop, so that its counter starts over
    for node in (n for n in walk(tree.root_node) if n.type in LOOPS):     # outer loops first
        start, end = node.start_byte, node.end_byte
        stmt = _statement_at(info, start)
        site = plan.add("loop", _line(base.data, start), stmt.function if stmt else None,
                        LOOPS[node.type], None, text_of(start, end), (start, end), loop_of(start))
        if not site:
            continue
        loops.append((start, end, site))
        edits.extend(site_edits(Site("before" if stmt is None or stmt.in_list else "wrap-before", start, end,
                                     0, None), f"_sdbg_mark({site}u);", base.data))
    # calls: a mark at the top of every helper's body (before its parameters are recorded)
    for func in info.functions:
        if func.name != "main":
            site = plan.add("call", func.line, func.name, func.name, func.return_type,
                            text_of(func.name_span[0], func.body[0]), func.body, None)
            if site:
                edits.extend(site_edits(Site("body", *func.body, func.line, func.name), f"_sdbg_mark({site}u);",
                                    base.data))
    entry = []
    for var in info.variables:
        name = label(info, var)
        labelled = (lambda path: name + path[len(var.name):]) if name != var.name else (lambda path: None)
        if var.storage == "in" and var.function is None:
            for path, gtype in leaf_paths(info, var, MAX_LEAVES):   # held, swept, interpolated, attributes
                site = plan.add("input", var.line, None, path, gtype.name, text_of(*var.decl), var.decl, None,
                                labelled(path), var.scope)
                entry.append(f"    _sdbg_rec({site}u, {path});")
            continue
        if name != var.name and var.name not in plan.defaults:
            chosen = default_variable(info, var.name)
            if chosen is not None:
                plan.defaults[var.name] = label(info, chosen)
        records = [(path, gtype.name) for path, gtype in _leaves(info, var)] if var.assignments else []
        for assigned in (settle(info, a) for a in var.assignments):
            # a parameter is recorded at the top of its function's body: its row shows its declaration
            # ("float x"), not the body's first line (a lone "{")
            text = " ".join(base.data[var.decl[0]:var.decl[1]].decode(errors="replace").split()) \
                if var.storage == "param" and assigned.kind == "body" else text_of(assigned.start, assigned.end)
            ids = [(plan.add("assign", assigned.line, assigned.function, path, type_name,
                             text, (assigned.start, assigned.end),
                             loop_of(assigned.start), labelled(path), var.scope), path) for path, type_name in records]
            ids = [(site, path) for site, path in ids if site]
            if assigned.kind == "expr" and ids:
                edits.extend(site_edits(assigned, "", base.data, [f"_sdbg_recd({site}u, {path})" for site, path in ids]))
                continue
            for site, path in ids:
                edits.extend(site_edits(assigned, f"_sdbg_rec({site}u, {path});", base.data))
    recorded = {(a.start, a.end) for v in info.variables for a in v.assignments if a.kind != "expr"}
    for stmt in info.statements:
        if (stmt.type == "expression_statement" and (stmt.start, stmt.end) not in recorded) or \
                stmt.type in ("break_statement", "continue_statement"):
            jump = stmt.type != "expression_statement"
            kind = ("before" if stmt.in_list else "wrap-before") if jump else ("after" if stmt.in_list else "wrap")
            site = plan.add("statement", stmt.line, stmt.function, stmt.type.split("_")[0] if jump else None,
                            None, text_of(stmt.start, stmt.end), (stmt.start, stmt.end), loop_of(stmt.start))
            if site:
                edits.extend(site_edits(Site(kind, stmt.start, stmt.end, stmt.line, stmt.function),
                                        f"_sdbg_mark({site}u);", base.data))
    edits.extend(_branch_edits(info, tree, plan, {s: mark for s, _, mark in loops}, loop_of, text_of))
    edits.extend(_return_edits(info, tree, base.data, plan, loop_of, text_of))

    def discard_mark(start: int, function: str) -> str:
        site = plan.add("discard", _line(base.data, start), function, None, None, "discard", (start, start),
                        loop_of(start))
        return f"_sdbg_mark({site}u); " if site else ""

    edits.extend(base.discard_edits(discard_mark))
    for start, end in sorted(set(expressions), key=lambda span: (span[0], -span[1])):     # outermost first
        text = " ".join(base.data[start:end].decode().split())
        site = plan.add("expression", _line(base.data, start), _function_at(info, start), text, None,
                        text_of(start, end), (start, end), loop_of(start))
        if site:
            edits.extend(wrap(start, end, f"_sdbg_pass({site}u, ", ")"))
    plan.loops = {mark: cond for _, _, mark in loops if (cond := _condition_of(plan, mark))}
    defines = ["#extension GL_ARB_shader_storage_buffer_object : require", "#define SDBG_TRACE_STORAGE"] \
        if storage or vertex else []
    defines += ["#define SDBG_VERTEX"] if vertex else ["#define SDBG_EARLY_TESTS"] if not fed_inputs else []
    runtime = "\n".join([*defines, resources.glsl("keep"),
                         resources.glsl("trace"), *base.declarations])
    wrapper = string.Template(resources.glsl("trace_wrapper")).substitute(
        inputs="\n".join(base.statements), entry="\n".join(entry))
    out = base.out
    out.source = base.assemble(edits, runtime, wrapper)
    return out, plan


def _leaves(info: ShaderInfo, var: Variable) -> list:
    """What an assignment of `var` records: the variable, or a struct's or array's leaves (a few);
    nothing for a sampler or an unsized array, nor where the parse cannot tell the type's shape."""
    try:
        return leaf_paths(info, var, MAX_LEAVES)
    except (ShaderDbgError, KeyError, StopIteration):   # a type the parse only half knows: a trace without it
        return []


def _branch_edits(info, tree, plan: TracePlan, marks: dict[int, int], loop_of, text_of) -> list:
    """Each condition (if, loops, switch, ?:) passed through ``_sdbg_pass``: the side taken is recorded."""
    edits = []
    for node in walk(tree.root_node):
        kind = _BRANCHES.get(node.type) or ("?:" if node.type == "conditional_expression" else None)
        if kind is None:
            continue
        cond = node.child_by_field_name("condition")
        if cond is None or cond.type in ("local_declaration", "declaration") or _in_constant(node):
            continue
        function = _function_at(info, node.start_byte)
        if function is None:
            continue           # a global initializer: constant, nothing runs there
        # a loop's condition counts its iterations: it belongs to the loop, not to the loop around it
        loop = marks.get(node.start_byte) if kind in LOOPS.values() else None
        site = plan.add("branch", cond.start_point[0] + 1, function, kind, None,
                        text_of(node.start_byte, node.end_byte), (cond.start_byte, cond.end_byte),
                        loop if loop is not None else loop_of(node.start_byte))
        if not site:
            continue
        edits.extend(wrap(cond.start_byte, cond.end_byte, f"_sdbg_pass({site}u, ", ")"))
    return edits


def _return_edits(info, tree, data: bytes, plan: TracePlan, loop_of, text_of) -> list:
    """A returned value passes through ``_sdbg_pass``; a bare `return` (or one of a struct) is marked."""
    edits = []
    nodes = {n.start_byte: n for n in descendants(tree.root_node, "return_statement")}      # one walk, not one each
    for stmt in (s for s in info.statements if s.type == "return_statement"):
        func = info.function(stmt.function)
        node = nodes.get(stmt.start)
        value = next((c for c in node.named_children if c.type != "comment"), None) if node else None
        gtype = glsl_type(func.return_type) if func else None
        site = plan.add("return", stmt.line, stmt.function, stmt.function, func.return_type if func else None,
                        text_of(stmt.start, stmt.end), (stmt.start, stmt.end), loop_of(stmt.start))
        if not site:
            continue
        if value is not None and gtype is not None:
            edits.extend(wrap(value.start_byte, value.end_byte, f"_sdbg_pass({site}u, ", ")"))
        else:
            kind = "before" if stmt.in_list else "wrap-before"
            edits.extend(site_edits(Site(kind, stmt.start, stmt.end, stmt.line, stmt.function),
                                    f"_sdbg_mark({site}u);", data))
    return edits


def _condition_of(plan: TracePlan, mark: int) -> int | None:
    """The condition site of the loop whose entry is `mark`."""
    return next((s.id for s in plan.sites if s.kind == "branch" and s.name in LOOPS.values() and s.loop == mark),
                None)


def _in_constant(node) -> bool:
    """Inside a `const` declaration (a function call would make its initializer non-constant)."""
    n = node.parent
    while n is not None and n.type not in ("function_definition", "translation_unit"):
        if n.type in ("local_declaration", "declaration") and b"const" in n.text.split(b"=", 1)[0].split():
            return True
        n = n.parent
    return False


def _statement_at(info: ShaderInfo, start: int):
    return next((s for s in info.statements if s.start == start), None)


def _function_at(info: ShaderInfo, offset: int) -> str | None:
    return next((f.name for f in info.functions if f.body[0] <= offset < f.body[1]), None)


def _line(data: bytes, offset: int) -> int:
    return data[:offset].count(b"\n") + 1
