"""What a trace records: every function and line, or — where llvmpipe's compile of the traced program
would cost many times the shader's own — the parts asked for, with what was left out said.

The GL compiler inlines every function at every call, so a record in a helper called from twelve
places is twelve stores in the compiled program; llvmpipe's compile time grows with those stores
(each one a per-lane scatter). ``choose`` weighs the records the trace would add against the size of
the program after inlining and, over budget, leaves out the helpers that cost most, heaviest first; ``Focus(functions=…, lines=…)`` records exactly what is named, ``Focus(everything=True)`` all.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..syntax.model import ShaderInfo
from ..syntax.tree import syntax_tree, walk
from ..types import glsl_type

#: How the budget is set, measured on llvmpipe (bench/trace_cost.py): a program's compile takes about
#: a·T for T tokens after inlining, and each stored word of a record adds about k·T (a per-lane scatter,
#: optimised with the whole function around it), k/a about 1/100. So the records may hold about
#: FLOOR_WORDS words (each inlined copy counted) for an extra 2a·T, twice the plain compile, at any T;
#: and any number whose extra k·words·T stays under about a second (SPARE, in words × tokens).
FLOOR_WORDS = 200
SPARE = 1_000_000

@dataclass(frozen=True)
class Focus:
    """What a trace records.

    Attributes:
        functions: record these functions' statements (None: not chosen by function).
        lines: record the statements on these lines, (first, last) inclusive (None: not by line).
        everything: record all, whatever it costs to compile.
    """

    functions: frozenset[str] | None = None
    lines: tuple[int, int] | None = None
    everything: bool = False

    def records(self, function: str | None, line: int) -> bool:
        """Whether a site of `function` on `line` is recorded (inputs, with no function, always are)."""
        if self.everything or function is None or (self.functions is None and self.lines is None):
            return True
        return bool((self.functions and function in self.functions)
                    or (self.lines and self.lines[0] <= line <= self.lines[1]))


@dataclass
class Choice:
    """The focus a trace runs with, and why.

    Attributes:
        focus: what is recorded.
        left_out: each function not recorded -> its copies in the compiled program (calls after inlining).
        words: the record words the traced program holds, counting every inlined copy; ``budget``: the most
            allowed without a focus asked for.
    """

    focus: Focus
    left_out: dict[str, int]
    words: int
    budget: int


def copies(info: ShaderInfo) -> dict[str, int]:
    """How many times each function's body is in the compiled program once every call is inlined
    (main: once; a helper: the sum over its calls of its caller's copies; a helper never called: 1).

    Args:
        info: the parsed shader.

    Returns:
        function name -> copies.
    """
    names = {f.name for f in info.functions}
    calls: dict[str, dict[str, int]] = {f.name: {} for f in info.functions}
    root = syntax_tree(info.source).root_node
    for func in info.functions:
        body = root.descendant_for_byte_range(*func.body)
        for node in walk(body) if body is not None else ():
            callee = node.child_by_field_name("function") if node.type == "function_call" else None
            name = callee.text.decode() if callee is not None else ""
            if name in names:
                calls[func.name][name] = calls[func.name].get(name, 0) + 1
    out: dict[str, int] = {}

    def count(name: str, depth: int = 0) -> int:
        if name not in out:
            callers = [(g, k[name]) for g, k in calls.items() if name in k and g != name]
            if name == "main" or not callers or depth > 64:      # recursion is no GLSL: a guard only
                out[name] = 1
            else:
                out[name] = sum(n * count(g, depth + 1) for g, n in callers)
        return out[name]

    for name in names:
        count(name)
    return out


_TOKEN = re.compile(rb"\w+|[^\s\w]")


def program_tokens(info: ShaderInfo, counts: dict[str, int]) -> int:
    """The size of the compiled program, in tokens: each function's body as often as it is inlined,
    and the rest (declarations, tables) once."""
    data = info.source.encode()
    inside = 0
    total = 0
    for func in info.functions:
        n = len(_TOKEN.findall(data, func.body[0], func.body[1]))
        inside += n
        total += n * counts.get(func.name, 1)
    return total + len(_TOKEN.findall(data)) - inside


def words(kind: str, type_name: str | None) -> int:
    """Log words one record of a site takes: its head, then its value's components."""
    gtype = glsl_type(type_name) if type_name else None
    if gtype is not None:
        return 1 + gtype.components
    return 2 if kind in ("branch", "expression") else 1


def choose(info: ShaderInfo, sites, asked: Focus | None) -> Choice:
    """The focus of a trace: `asked` when given; else everything, unless the records would cost
    more than the budget — then the helpers costing most are left out, heaviest first (main, and a
    function called once, last).

    Args:
        info: the parsed shader.
        sites: (kind, function, line, type name) of every site the full trace would record.
        asked: the focus the caller asked for, or None.

    Returns:
        The Choice.
    """
    counts = copies(info)
    cost: dict[str, int] = {}
    for kind, function, _, type_name in sites:
        if function is not None:
            cost[function] = cost.get(function, 0) + words(kind, type_name) * counts.get(function, 1)
    budget = max(FLOOR_WORDS, SPARE // max(1, program_tokens(info, counts)))
    if asked is not None:
        kept = sum(words(k, t) * counts.get(f, 1) for k, f, line, t in sites if f is not None and asked.records(f, line))
        left = {f: counts.get(f, 1) for f in cost if not any(asked.records(f, line) for _, g, line, _ in sites if g == f)}
        return Choice(asked, left, kept, budget)
    total = sum(cost.values())
    left: dict[str, int] = {}
    for function in sorted(cost, key=lambda f: (f == "main", counts.get(f, 1) == 1, -cost[f])):
        if total <= budget or function == "main":
            break
        total -= cost[function]
        left[function] = counts.get(function, 1)
    focus = Focus(functions=frozenset(f for f in cost if f not in left)) if left else Focus()
    return Choice(focus, left, total, budget)
