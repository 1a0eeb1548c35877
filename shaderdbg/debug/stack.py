"""The helper call stack at every step of a pixel's run, worked out from the trace's call and return
records, and the "visits" a debugger stops at (a line's records in one frame, run together)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..pipeline.trace import Step


@dataclass(frozen=True)
class Activation:
    """One run of a function: `entry` is the index (0-based) of its call step (0 for main)."""

    function: str
    entry: int


@dataclass(frozen=True)
class Frame:
    """A frame of the stack at a step, innermost first in ``Stack.frames``.

    Attributes:
        function: the function it runs.
        line: the line it stands on (a caller's: the line of the call).
        iteration: the innermost loop's iteration around that line (1-based), None outside loops.
        activation: which run of the function it is.
    """

    function: str
    line: int
    iteration: int | None
    activation: Activation


class Stack:
    """Call stacks over one pixel's steps.

    Args:
        steps: the pixel's steps (``Trace.steps``).
        source: the shader's text (to find a call's line when the run ended inside the helper).
    """

    def __init__(self, steps: list[Step], source: str = ""):
        self.steps = steps
        self._lines = source.splitlines()
        self.active: list[tuple[Activation, ...]] = _activations(steps)
        self._ends: dict[Activation, int] = {}
        for i, acts in enumerate(self.active):
            for a in acts:
                self._ends[a] = i

    def top(self, i: int) -> Activation:
        """The activation step `i` ran in."""
        return self.active[i][-1]

    def depth(self, i: int) -> int:
        return len(self.active[i])

    def frames(self, i: int) -> list[Frame]:
        """The stack at step `i` (0-based), innermost frame first."""
        acts = self.active[i]
        s = self.steps[i]
        out = [Frame(acts[-1].function, s.line, s.iteration, acts[-1])]
        for callee, caller in zip(reversed(acts[1:]), reversed(acts[:-1])):
            line, iteration = self._call_site(callee, caller)
            out.append(Frame(caller.function, line, iteration, caller))
        return out

    def visit_end(self, i: int) -> bool:
        """Whether step `i` is the last of a line's records in its frame (a place a debugger stops)."""
        if i + 1 >= len(self.steps):
            return True
        return self.steps[i + 1].line != self.steps[i].line or self.top(i + 1) != self.top(i)

    def visit_start(self, i: int) -> int:
        """The first step of the visit that step `i` belongs to."""
        while i > 0 and not self.visit_end(i - 1):
            i -= 1
        return i

    def _call_site(self, callee: Activation, caller: Activation) -> tuple[int, int | None]:
        """The caller's line and iteration for a call: of its first step after the callee returned,
        else (the run ended inside the callee) the first line after the call's entry naming it."""
        after = self._ends.get(callee, callee.entry) + 1
        if after < len(self.steps) and self.top(after) == caller:
            s = self.steps[after]
            return s.line, s.iteration
        before = next((j for j in range(callee.entry - 1, -1, -1) if self.top(j) == caller), None)
        line = self.steps[before].line if before is not None else 1
        iteration = self.steps[before].iteration if before is not None else None
        call = re.compile(rf"\b{re.escape(callee.function)}\s*\(")
        for n in range(line, len(self._lines) + 1):
            if call.search(self._lines[n - 1]):
                return n, iteration
        return line, iteration


def _activations(steps: list[Step]) -> list[tuple[Activation, ...]]:
    """The active functions at each step. A call record opens a frame; a return record (or a step of a
    function further down the stack, after a void helper that fell off its end) closes it. GLSL has
    no recursion, so a function is at most once on the stack."""
    stack = [Activation("main", 0)]
    out = []
    close = False
    for i, s in enumerate(steps):
        if close:
            stack.pop()
            close = False
        function = s.site.function or "main"        # inputs are recorded on entry to main
        if s.kind == "call":
            stack.append(Activation(s.name, i))
        else:
            while len(stack) > 1 and stack[-1].function != function and \
                    any(a.function == function for a in stack[:-1]):
                stack.pop()
        out.append(tuple(stack))
        close = s.kind == "return" and len(stack) > 1 and stack[-1].function == function
    return out
