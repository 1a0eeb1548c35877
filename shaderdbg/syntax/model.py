"""What a parse finds: the variables, blocks, functions and statements of a shader, and where each is assigned."""

from __future__ import annotations

from dataclasses import dataclass, field

#: built-in functions with out parameters, by name -> the argument positions they write
BUILTIN_OUT_ARGS = {
    "modf": (1,), "frexp": (1,), "uaddCarry": (2,), "usubBorrow": (2,),
    "umulExtended": (2, 3), "imulExtended": (2, 3),
}

STATEMENT_TYPES = {
    "expression_statement", "local_declaration", "if_statement", "for_statement",
    "while_statement", "do_statement", "switch_statement", "return_statement",
    "discard_statement", "break_statement", "continue_statement", "compound_statement",
    "demote_statement", "terminate_invocation_statement",
}
#: statements after which nothing runs: a probe on their line captures just before them
JUMP_TYPES = {"return_statement", "discard_statement", "break_statement",
              "continue_statement", "demote_statement", "terminate_invocation_statement"}

STORAGE_WORDS = {"in", "out", "inout", "uniform", "const", "attribute", "varying", "buffer",
                 "shared", "centroid", "sample", "patch"}


@dataclass
class Site:
    """A place in the source where a capture can run.

    kind: "after" (insert after the statement), "before" (insert before it),
    "wrap" (the statement is a lone body of an if/loop: wrap it in braces),
    "body" (at the start of a function or loop body), "entry" (before the
    user's main, for globals).
    """

    kind: str
    start: int          # byte offsets of the statement (or body) the site belongs to
    end: int
    line: int           # the user's line the site stands for
    function: str | None


@dataclass
class Variable:
    """One declared name.

    storage: "in", "out", "uniform", "const", "global", "local" or "param".
    """

    name: str
    type: str
    array: tuple[str, ...]
    storage: str
    function: str | None
    line: int
    scope: tuple[int, int]          # byte range in which the name is visible
    qualifier: str = ""             # the full qualifier text, e.g. "layout(location = 0) out"
    param_mode: str = ""            # "in", "out" or "inout" for parameters
    decl: tuple[int, int] = (0, 0)  # byte range of the whole declaration
    qualifier_span: tuple[int, int] | None = None
    name_span: tuple[int, int] = (0, 0)
    block: str | None = None        # the interface block it belongs to
    init_span: tuple[int, int] | None = None   # `= value` of a declaration with an initializer
    assignments: list[Site] = field(default_factory=list)

    @property
    def full_type(self) -> str:
        return self.type + "".join(f"[{a}]" for a in self.array)

    @property
    def where(self) -> str:
        return f"{self.function}()" if self.function else "global scope"


@dataclass
class Block:
    """An interface block: its members are inputs, outputs or uniforms like any other."""

    name: str
    storage: str
    instance: str | None                # None: the members are globals of their own
    array: tuple[str, ...]
    fields: list[tuple[str, str, tuple[str, ...], str]]   # name, type, dims, plain declaration
    span: tuple[int, int]


@dataclass
class Function:
    name: str
    return_type: str
    params: list[Variable]
    line: int
    body: tuple[int, int]          # byte range of the compound statement
    name_span: tuple[int, int]


@dataclass
class Statement:
    type: str
    start: int
    end: int
    line: int
    end_line: int
    function: str
    in_list: bool                  # a direct child of a block (else a lone if/loop body)


@dataclass
class ShaderInfo:
    """What the parse learned about one shader."""

    source: str
    version: int | None
    version_profile: str
    structs: dict[str, list[tuple[str, str, tuple[str, ...]]]]
    globals: list[Variable]
    functions: list[Function]
    locals: list[Variable]
    statements: list[Statement]
    discards: list[tuple[int, int, str]]          # byte range and function of each discard
    errors: list[tuple[int, str]]                 # (line, text) of each parse gap
    first_declaration: int                        # byte offset where user declarations begin
    blocks: list[Block] = field(default_factory=list)
    redeclared: list[Variable] = field(default_factory=list)   # built-ins redeclared (gl_FragCoord's layout)
    shown: str = ""        # the user's text where the parsed one differs (a preprocessed shader's): its lines are shown

    @property
    def variables(self) -> list[Variable]:
        return self.globals + [p for f in self.functions for p in f.params] + self.locals

    def named(self, name: str) -> list[Variable]:
        """Every declaration of `name` (globals, parameters, locals)."""
        return [v for v in self.variables if v.name == name]

    def function(self, name: str) -> Function | None:
        return next((f for f in self.functions if f.name == name), None)

    def visible(self, name: str, at: int) -> Variable | None:
        """The declaration `name` resolves to at byte offset `at` (innermost scope wins)."""
        best = None
        for v in self.variables:
            if v.name == name and v.scope[0] <= at < v.scope[1]:
                if best is None or v.scope[1] - v.scope[0] < best.scope[1] - best.scope[0]:
                    best = v
        return best

    def visible_after(self, name: str, stmt: "Statement") -> Variable | None:
        """The declaration `name` resolves to where a capture placed after `stmt` runs.

        A lone loop or if body is wrapped in braces, so its capture runs inside the
        parent statement; a name declared inside `stmt` (a for-loop's variable, a
        block's local) is gone after it.
        """
        var = self.visible(name, stmt.end if stmt.in_list else stmt.end - 1)
        if var is not None and stmt.type != "local_declaration" and stmt.start <= var.scope[0] < stmt.end:
            return None
        return var

    def statements_on(self, line: int) -> list[Statement]:
        """Statements that start on `line`, outermost first; else those that end on it."""
        starting = [s for s in self.statements if s.line == line]
        chosen = starting or [s for s in self.statements if s.end_line == line]
        return sorted(chosen, key=lambda s: (s.start, -s.end))

    def line_text(self, line: int) -> str:
        """The user's line `line` as written ("" past the end)."""
        lines = (self.shown or self.source).splitlines()
        return lines[line - 1] if 1 <= line <= len(lines) else ""
