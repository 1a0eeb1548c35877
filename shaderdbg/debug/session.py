"""A debugging session: a cursor over one pixel's recorded run, with breakpoints, the call stack, the
values per frame, and moves both ways. A stop is an index into the steps; a condition is a lookup over
recorded values; only evaluating what was never recorded, and setting an input or uniform, cost a draw.

A stop at a step shows the line with the values it has just produced (as ``shaderdbg trace`` lists
them, and as ``inspect --line L`` captures right after line L): a line's records in one frame stop once.
"""

from __future__ import annotations

import bisect
import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import BadValue, ShaderDbgError, UsageError
from ..pipeline.inspector import Inspector
from ..pipeline.trace import Step, Trace
from ..syntax.tree import parse as parse_source
from ..types import State
from . import condition as expr
from .breakpoints import EXCEPTIONS, Breakpoint, made_here, non_finite, place, said
from .stack import Activation, Frame, Stack
from .target import Target
from .values import Node, Recorded, as_recorded, leaf, recorded, scope, segments, trees


@dataclass(frozen=True)
class Stop:
    """Where a move ended.

    Attributes:
        position: the step (0-based) the cursor is on.
        reason: "entry", "step", "breakpoint", "exception", "data breakpoint" or "end".
        description: what stopped it, in words.
        breakpoints: the ids of the breakpoints hit.
        logs: what log points said on the way.
    """

    position: int
    reason: str
    description: str = ""
    breakpoints: tuple[int, ...] = ()
    logs: tuple[str, ...] = ()


class Session:
    """A cursor over the recorded run of one pixel (or vertex).

    Args:
        target: what to run.
        inspector: the Inspector that draws (one is made on the target's renderer when None).

    Raises:
        ShaderDbgError: the shader does not load or compile; bad scene values; a pixel that ran nothing.
    """

    def __init__(self, target: Target, inspector: Inspector | None = None):
        self.target = target
        self.inspector = inspector or Inspector(target.renderer)
        self.breakpoints: list[Breakpoint] = []
        self.exceptions: set[str] = set()
        self.watched: set[str] = set()       # data breakpoints: paths whose change stops the run
        self._next_id = 1
        self.load()

    # the run
    def load(self) -> None:
        """Trace the target (again) and put the cursor on entry; breakpoints are placed anew."""
        t = self.target
        where = [(t.vertex, 0)] if t.vertex is not None else [t.pixel] if t.pixel else "centre"
        trace = self.inspector.trace(t.shader, at=where, stage="vertex" if t.vertex is not None else None,
                                     vertex=t.vertex, **t.trace_options())
        x, y = trace.pixels[0]
        steps = trace.steps(x, y)
        if not steps:
            raise UsageError(f"the {self._what(trace, x, y)} ran no statement (is it covered by the mesh?).")
        self.trace, self.pixel, self.steps = trace, (x, y), steps
        self.stack_of = Stack(steps, trace.source)
        self._globals = _global_names(trace.source)
        self._input_names = {s.name for s in steps if s.kind == "input"}
        self._fixed = {**self._uniform_values(), **self._input_values()}
        self._before = _previous_assignments(steps)
        self._captured: dict[tuple, Recorded] = {}
        self._assigned, self._shared = self._assignments()
        self.position = self.entry()
        for bp in self.breakpoints:
            self._place(bp)
        self._index()

    @property
    def what(self) -> str:
        """The run in words: ``pixel (3, 4)`` or ``vertex 2``."""
        return self._what(self.trace, *self.pixel)

    @staticmethod
    def _what(trace: Trace, x: int, y: int) -> str:
        return f"vertex {x}" if trace.shader_stage == "vertex" else f"fragment at pixel ({x}, {y})"

    @property
    def step(self) -> Step:
        return self.steps[self.position]

    def entry(self) -> int:
        """The first stop in main (the inputs before it are its values, not a stop of their own)."""
        for i, s in enumerate(self.steps):
            if s.kind != "input" and self.stack_of.visit_end(i):
                return i
        return len(self.steps) - 1

    def overflow(self) -> int:
        """Records the log had no room for (the run shown is its first part)."""
        return self.trace.overflow(*self.pixel)

    # breakpoints
    def set_breakpoints(self, breakpoints: list[Breakpoint]) -> list[Breakpoint]:
        """Replace the line breakpoints; each comes back with its id, whether it is verified, the line
        it stops on and, where it never stops at this pixel, why."""
        self.breakpoints = []
        for bp in breakpoints:
            bp.id, self._next_id = self._next_id, self._next_id + 1
            self._place(bp)
            self.breakpoints.append(bp)
        self._index()
        return self.breakpoints

    def set_exceptions(self, filters) -> None:
        """Stop where a value with NaN or Inf is produced ("nan") and/or at a discard ("discard")."""
        unknown = set(filters) - set(EXCEPTIONS)
        if unknown:
            raise UsageError(f"unknown exception filter '{sorted(unknown)[0]}' (known: {', '.join(EXCEPTIONS)}).")
        self.exceptions = set(filters)

    def watch(self, paths) -> list[str]:
        """Data breakpoints: stop where a step changes one of these variables (a path: ``n``, ``m.k``)."""
        known = {s.name for s in self.steps if s.kind == "assign"}
        for p in paths:
            if not any(n == p or n.startswith((p + ".", p + "[")) for n in known):
                raise UsageError(f"no step assigns '{p}' at this {self.what} "
                                 f"(assigned: {', '.join(sorted(known)) or 'nothing'}).")
        self.watched = set(paths)
        return sorted(self.watched)

    def _place(self, bp: Breakpoint) -> None:
        place(bp, self)

    def _index(self) -> None:
        """The breakpoints that stop at each step (log points say, and do not stop)."""
        self._hits: dict[int, tuple[int, ...]] = {}
        for bp in self.breakpoints:
            if not bp.log_message:
                for q in bp.hits:
                    self._hits[q] = self._hits.get(q, ()) + (bp.id,)

    # moves
    def step_in(self) -> Stop:
        """To the next line, into a helper's call."""
        return self._to(self._next(lambda q: True), "step")

    def next(self) -> Stop:
        """To the next line in this frame (over calls), or in the caller once this frame returns."""
        here = self.stack_of.active[self.position]
        return self._to(self._next(lambda q: self.stack_of.top(q) == here[-1] or
                                   (here[-1] not in self.stack_of.active[q] and
                                    self.stack_of.depth(q) <= len(here))), "step")

    def step_out(self) -> Stop:
        """To the caller's line once this frame returns (from main: to the end of the run)."""
        top = self.stack_of.top(self.position)
        return self._to(self._next(lambda q: top not in self.stack_of.active[q]), "step")

    def step_back(self) -> Stop:
        """To the previous line, whatever its frame (the run backwards, one line at a time)."""
        back = next((q for q in range(self.position - 1, -1, -1) if self.stack_of.visit_end(q)), None)
        return self._to(self.entry() if back is None else back, "step")

    def resume(self) -> Stop:
        """Run forward to the next breakpoint, exception or data change; else to the run's last step."""
        logs = []
        for q in range(self.position + 1, len(self.steps)):
            if not self.stack_of.visit_end(q):
                continue
            logs.extend(self._logs(q))
            stop = self._stop_at(q)
            if stop is not None:
                self.position = q
                return dataclasses.replace(stop, logs=tuple(logs))
        self.position = len(self.steps) - 1
        return Stop(self.position, "end", f"the {self.what} finished its run", logs=tuple(logs))

    def reverse(self) -> Stop:
        """Run backward to the previous breakpoint, exception or data change; else to entry."""
        for q in range(self.position - 1, -1, -1):
            if self.stack_of.visit_end(q):
                stop = self._stop_at(q)
                if stop is not None:
                    self.position = q
                    return stop
        self.position = self.entry()
        return Stop(self.position, "entry", "the start of the run")

    def goto(self, position: int) -> Stop:
        """Put the cursor on a step (0-based; the end of that step's line)."""
        if not 0 <= position < len(self.steps):
            raise UsageError(f"step {position + 1} is not in the run (steps 1 to {len(self.steps)}).")
        while not self.stack_of.visit_end(position):
            position += 1
        return self._to(position, "goto")

    def _next(self, accept) -> int | None:
        return next((q for q in range(self.position + 1, len(self.steps))
                     if self.stack_of.visit_end(q) and accept(q)), None)

    def _to(self, q: int | None, reason: str) -> Stop:
        if q is None:
            self.position = len(self.steps) - 1
            return Stop(self.position, "end", f"the {self.what} finished its run")
        self.position = q
        return Stop(q, reason)

    def _stop_at(self, q: int) -> Stop | None:
        hit = self._hits.get(q)
        if hit:
            return Stop(q, "breakpoint", f"breakpoint at line {self.steps[q].line}", hit)
        visit = self.steps[self.stack_of.visit_start(q):q + 1]
        if "nan" in self.exceptions:
            bad = next((s for s in visit if non_finite(s) and made_here(self, s)), None)
            if bad is not None:
                return Stop(q, "exception", f"{EXCEPTIONS['nan']}: {said(bad)} at line {bad.line}")
        if "discard" in self.exceptions and any(s.kind == "discard" for s in visit):
            return Stop(q, "exception", f"discard at line {self.steps[q].line}")
        for s in visit:
            changed = next((p for p in self.watched if s.kind == "assign" and _under(s.name, p)
                            and self._changed(s)), None)
            if changed:
                return Stop(q, "data breakpoint", f"{changed} changed: {said(s)} at line {s.line}")
        return None

    def _changed(self, s: Step) -> bool:
        before = self._before.get(s.index - 1)
        return before is None or before.bits is None or s.bits is None or not np.array_equal(before.bits, s.bits)

    def _logs(self, q: int) -> list[str]:
        return [bp.said[q] for bp in self.breakpoints if bp.log_message and q in bp.said]

    # what a stop shows
    def stack(self) -> list[Frame]:
        """The call stack at the cursor, innermost frame first."""
        return self.stack_of.frames(self.position)

    def locals(self, frame: int = 0, position: int | None = None) -> dict[str, Recorded]:
        """A frame's variables (innermost frame 0) with their latest values at the cursor: what it
        assigned, and the globals and outputs written anywhere so far."""
        q = self.position if position is None else position
        acts = self.stack_of.active[q]
        if not 0 <= frame < len(acts):
            raise UsageError(f"frame {frame} is not on the stack (frames 0 to {len(acts) - 1}).")
        return self.values_at(acts[-1 - frame], q)

    def values_at(self, act: Activation, q: int) -> dict[str, Recorded]:
        """The variables of one run of a function (and the globals) as they stand after step `q`."""
        found = []
        for table in (self._assigned.get(act, {}), self._shared):
            for name, indices in table.items():
                k = bisect.bisect_right(indices, q)
                if k:
                    found.append((indices[0], name, self.steps[indices[k - 1]]))
        out: dict[str, Recorded] = {}
        for _, name, s in sorted(found, key=lambda f: f[0]):        # in the order first assigned
            rec = recorded(s.gtype, s.value)
            if rec is not None:
                out[name] = rec
        return out

    @property
    def fixed(self) -> dict[str, Recorded]:
        """The uniforms and inputs by path (what every frame reads)."""
        return self._fixed

    def inputs(self) -> dict[str, Recorded]:
        """The inputs as the run received them (recorded on entry)."""
        return {k: v for k, v in self._fixed.items() if k in self._input_names}

    def uniforms(self) -> dict[str, Recorded]:
        """The uniforms as they were held (at this pixel, for a swept one)."""
        return {k: v for k, v in self._fixed.items() if k not in self._input_names}

    def _assignments(self) -> tuple[dict, dict]:
        """Each activation's assignments, path -> step indices, and the globals' (seen from every frame)."""
        own: dict[Activation, dict[str, list[int]]] = {}
        shared: dict[str, list[int]] = {}
        for i, s in enumerate(self.steps):
            if s.kind == "assign":
                table = shared if segments(s.name)[0] in self._globals else own.setdefault(self.stack_of.top(i), {})
                table.setdefault(s.name, []).append(i)
        return own, shared

    def scopes(self, positions):
        """The scope of frame 0 at each of `positions` (ascending), in one pass over the run.

        Yields:
            (position, what an expression reads there), as ``scope`` gives it.
        """
        wanted = iter(positions)
        at = next(wanted, None)
        own: dict[Activation, dict] = {}
        shared: dict[str, Recorded] = {}
        for i, s in enumerate(self.steps):
            if at is None:
                return
            if s.kind == "assign" and (rec := recorded(s.gtype, s.value)) is not None:
                values = shared if segments(s.name)[0] in self._globals else own.setdefault(self.stack_of.top(i), {})
                values.pop(s.name, None)
                values[s.name] = rec
            while at == i:
                yield i, scope({**self._fixed, **shared, **own.get(self.stack_of.top(i), {})})
                at = next(wanted, None)

    def scope(self, position: int | None = None, frame: int = 0) -> dict:
        """What an expression reads at a stop: the frame's variables over the inputs and uniforms."""
        return scope({**self._fixed, **self.locals(frame, position)})

    def evaluate(self, text: str, frame: int = 0) -> tuple[Node, str]:
        """An expression's value at the cursor.

        A name (with fields, swizzles and indices) is read from the trace; anything else is captured
        once, right after the current line has run this many times (``inspect EXPR --line L --hit K``).

        Returns:
            (its value as a Node, "trace" or "capture": where the value came from).

        Raises:
            ShaderDbgError: a name with no value here, an expression the shader cannot compute.
        """
        tree = expr.parse(text) if text.strip() else None
        if tree is None:
            raise BadValue("nothing to evaluate.")
        if expr.is_path(tree):
            try:
                value = expr.evaluate(tree, self.scope(frame=frame))
            except expr.Unresolved:
                value = None
            if value is not None:
                rec = as_recorded(value)
                if rec is not None:
                    return leaf(text, text, rec), "trace"
                values = {k: v for k, v in {**self._fixed, **self.locals(frame)}.items()
                          if k == text or k.startswith((text + ".", text + "["))}
                node = next((n for n in trees(values) if n.path == text), None) if values else None
                if node is None:
                    node = _find(trees(values), text)
                if node is not None:
                    node.name = text
                    return node, "trace"
        return self.capture(text, frame), "capture"

    def capture(self, text: str, frame: int = 0) -> Node:
        """`text` captured by one draw right after the current line's run (innermost frame only)."""
        if frame != 0:
            raise UsageError("an expression the trace does not hold is captured in the innermost frame only.")
        if self.trace.shader_stage == "vertex":
            raise UsageError(f"'{text}' is not recorded in this vertex's run (a vertex run evaluates "
                             f"recorded names only).")
        s = self.step
        key = (text, s.line, s.hit)
        if key not in self._captured:         # a watch asks again at every stop: one draw per place
            t = self.target
            insp = self.inspector.inspect(t.shader, text, line=s.line, hit=s.hit, at=[self.pixel],
                                          **t.trace_options())
            p = insp.at(*self.pixel)
            if p.value is None or insp.gtype is None:
                raise UsageError(f"'{text}' has no value after line {s.line} (run {s.hit}) at this "
                                 f"{self.what} ({State(p.state).label}).")
            self._captured[key] = Recorded(insp.gtype, p.value)
        return leaf(text, text, self._captured[key])

    def set_value(self, path: str, value) -> Recorded:
        """Hold an input or uniform (or one of its components) at `value` and run the trace again; the
        cursor stays on its step where the new run has it.

        Raises:
            UsageError: not an input or uniform; BadValue: a value that does not fit.
        """
        parts = segments(path)
        fixed = self._fixed
        root = next((k for k in fixed if k == path), None)
        component = None
        if root is None and parts and isinstance(parts[-1], str) and len(parts[-1]) == 1:
            parent = path.rsplit(".", 1)[0]
            if parent in fixed and fixed[parent].gtype.components > 1:
                root, component = parent, "xyzw".find(parts[-1]) if parts[-1] in "xyzw" else "rgba".find(parts[-1])
        if root is None:
            raise UsageError(f"'{path}' is not an input or uniform of the shader; a local's value comes from "
                             f"the run (set: {', '.join(fixed) or 'nothing'}).")
        if component is not None:
            old = fixed[root].value.copy()
            try:
                old[component] = float(value)
            except (TypeError, ValueError, IndexError):
                raise BadValue(f"'{value}' is not a number for {path}.") from None
            value = ",".join(repr(float(v)) for v in old)
        before, position = self.target, self.position
        self.target = self.target.with_set(root, value)
        try:
            self.load()
        except ShaderDbgError:
            self.target = before
            self.load()
            raise
        self.position = self.goto(min(position, len(self.steps) - 1)).position
        return self._fixed[root]

    # the fixed values
    def _input_values(self) -> dict[str, Recorded]:
        out = {}
        for s in self.steps:
            if s.kind == "input" and (rec := recorded(s.gtype, s.value)) is not None:
                out[s.name] = rec
        return out

    def _uniform_values(self) -> dict[str, Recorded]:
        x, y = self.pixel
        out = {}
        for path, b in self.trace.scene.bindings.items():
            if b.variable.storage != "uniform" or b.part_of is not None:
                continue
            if b.swept and self.trace.shader_stage != "vertex":
                value = self.trace.scene.per_pixel(path)[y, x]
            elif b.value is not None:
                value = b.value
            elif path in self.trace.uniforms and self.trace.uniforms[path] is not None:
                value = np.ravel(np.asarray(self.trace.uniforms[path], np.float32))
            else:
                continue
            if np.size(value) == b.gtype.components:
                out[path] = Recorded(b.gtype, np.asarray(value).astype(_dtype(b.gtype)).ravel())
        return out


def _dtype(gtype):
    return {"float": np.float32, "int": np.int32, "uint": np.uint32, "bool": bool}[gtype.kind]


def _previous_assignments(steps: list[Step]) -> dict[int, Step]:
    """Each assignment's (by 0-based index) previous assignment of the same path, where there is one."""
    last: dict[str, Step] = {}
    out = {}
    for i, s in enumerate(steps):
        if s.kind == "assign":
            if s.name in last:
                out[i] = last[s.name]
            last[s.name] = s
    return out


def _global_names(source: str) -> set[str]:
    """Variables declared outside any function (globals and outputs): visible in every frame."""
    try:
        info = parse_source(source)
    except ShaderDbgError:
        return set()
    return {v.name for v in info.variables if v.function is None and v.storage in ("global", "out")}


def _under(name: str | None, path: str) -> bool:
    return name is not None and (name == path or name.startswith((path + ".", path + "[")))


def _find(nodes: list[Node], path: str) -> Node | None:
    for n in nodes:
        if n.path == path:
            return n
        found = _find(n.children, path)
        if found is not None:
            return found
    return None
