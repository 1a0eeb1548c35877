"""A fragment's whole run in one draw: every statement, branch, call and value, read back as a log.

    trace = Inspector().trace("blinn_phong", at=(3, 4))
    for step in trace.steps(3, 4):
        print(step.line, step.name, step.value)
    trace.value("n_dot_l", 3, 4)                 # its last value there; line=, hit= for another
    trace.locals(3, 4, line=20)                  # every variable in scope after line 20 ran
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field

import numpy as np

from ..decode.trace import Log, typed
from ..errors import UsageError
from ..instrument.trace import TracePlan, TraceSite
from ..scene.spec import Scene
from ..types import GlslType, glsl_type, type_by_code


@dataclass
class Step:
    """One record of a pixel's run.

    Attributes:
        index: its place in the run (1-based).
        site: where it was recorded (kind, line, function, name, type, text).
        hit: how many times its site had run at this pixel, this one included.
        iteration: the iteration of the innermost loop around it (1-based), None outside loops.
        gtype: the value's type as the GL compiler resolved it (None: no value — a call, a mark).
        value: the value's components (float32, int32, uint32 or bool), None without one.
        bits: the components' 32-bit patterns.
    """

    index: int
    site: TraceSite
    hit: int
    iteration: int | None
    gtype: GlslType | None
    value: np.ndarray | None
    bits: np.ndarray | None

    @property
    def kind(self) -> str:
        return self.site.kind

    @property
    def line(self) -> int:
        return self.site.line

    @property
    def name(self) -> str | None:
        return self.site.name


@dataclass
class Trace:
    """The traced pixels' runs.

    Attributes:
        shader: the shader's name.
        plan: every site, by id.
        log: the decoded log (arrays over pixels and records).
        pixels: the traced pixels (x, y), in the log's row order.
        scene: the inputs and uniforms it ran with.
        mechanism: "storage buffer" or "colour targets" (how the log left the shader).
        capacity: words per pixel the log could hold (header included).
        renderer: the GL renderer and version.
        source: the shader as the user wrote it (its lines are the steps' lines).
        uniforms: the value GL reports for each held uniform (as ``Inspection.uniforms``).
        shader_stage: "fragment" (pixels are (x, y)), or "vertex" (a vertex shader's run: "pixels" are
            (index, 0)).
    """

    shader: str
    plan: TracePlan
    log: Log
    pixels: list[tuple[int, int]]
    scene: Scene
    mechanism: str
    capacity: int
    renderer: str
    source: str = ""
    uniforms: dict = field(default_factory=dict)
    shader_stage: str = "fragment"
    _steps: dict = field(default_factory=dict, repr=False)

    @property
    def size(self) -> tuple[int, int]:
        return self.scene.size

    @functools.cached_property
    def _rows(self) -> dict[tuple[int, int], int]:
        return {p: i for i, p in enumerate(self.pixels)}

    def row(self, x: int, y: int) -> int:
        """The log row of a traced pixel."""
        try:
            return self._rows[(x, y)]
        except KeyError:
            traced = ", ".join(f"{px},{py}" for px, py in self.pixels[:4])
            raise UsageError(f"pixel ({x}, {y}) was not traced (traced: {traced}"
                             f"{', …' if len(self.pixels) > 4 else ''}).") from None

    def steps(self, x: int, y: int) -> list[Step]:
        """Every step the fragment at (x, y) ran, in order (loop entries are not steps of their own)."""
        key = (x, y)
        if key not in self._steps:
            self._steps[key] = self._decode_steps(self.row(x, y))
        return self._steps[key]

    def overflow(self, x: int, y: int) -> int:
        """Records of (x, y)'s run that did not fit the log (the steps are the run's first ones)."""
        return int(self.log.lost[self.row(x, y)])

    def discarded(self, x: int, y: int) -> bool:
        return bool(self.log.discarded[self.row(x, y)])

    def history(self, name: str, x: int, y: int, line: int | None = None) -> list[Step]:
        """The steps that assigned `name` at (x, y), in order (only those on `line`, when given).

        A name declared more than once (a block's `x` shadowing main's) is one variable per
        declaration: ``x@6`` picks the one declared on line 6; a plain ``x`` on a `line` is the one
        assigned there, else main's outermost (``TracePlan.defaults``)."""
        wanted = self._wanted(name, line)
        return [s for s in self.steps(x, y) if s.kind in ("assign", "input") and wanted(s.site)
                and (line is None or s.line == line)]

    def _wanted(self, name: str, line: int | None = None):
        """Which sites record `name` (see ``history``): a test on a site."""
        path = _LABELLED.fullmatch(name)
        if path is None:                        # an expression's text, or a name of no variable
            return lambda site: site.name == name
        root, at, rest = path.groups()
        if at is None and line is None and root in self.plan.defaults:
            name = self.plan.defaults[root] + rest
        elif at is None:
            return lambda site: site.name == name
        return lambda site: site.key == name

    def value(self, name: str, x: int, y: int, line: int | None = None, hit: int | None = None) -> Step | None:
        """The step that gave `name` its value at (x, y): the last one, or the `hit`-th on `line`."""
        found = self.history(name, x, y, line)
        if hit is not None:
            found = [s for s in found if s.hit == hit]
        return found[-1] if found else None

    def locals(self, x: int, y: int, line: int | None = None) -> dict[str, Step]:
        """Every variable's latest value at (x, y): as `main` returns, or right after the last run of
        `line` (only the variables in scope there)."""
        steps = self.steps(x, y)
        if line is not None:
            ran = [s.index for s in steps if s.line == line]
            if not ran:
                return {}
            steps = steps[:ran[-1]]
        out: dict[str, Step] = {}
        for s in steps:
            if s.kind in ("assign", "input"):
                out[s.site.key] = s
        if line is not None:
            here = next(s.site for s in reversed(steps) if s.line == line)
            at = max(here.span[0], here.span[1] - 1)        # after a declaration on the line, its name is in scope
            out = {n: s for n, s in out.items()
                   if (s.site.function in (None, here.function) or _global(self.plan, s.name))
                   and (s.site.scope is None or s.site.function is None or s.site.scope[0] <= at < s.site.scope[1])}
        return out

    def frame(self, name: str, hit: int | None = None) -> tuple[np.ndarray, np.ndarray, GlslType | None]:
        """`name`'s value at every traced pixel of a whole-frame trace (every vertex of a vertex
        trace), as an inspection captures it.

        Args:
            name: a variable (or input, or sub-expression) the trace records (`main`'s where a helper has
                one of that name too; ``f:x`` a helper's, ``f()`` its return value, ``x@LINE`` one line's
                assignment, ``…#K`` the K-th at each pixel: a helper's K-th call); ``v.rgb`` (``v.xyz``): the
                first three components of a recorded vec4 `v`; ``v.st`` (``v.xy``) its first two;
                ``vec4(p, 1.0)``: a recorded vec3 `p` as a point.
            hit: its hit-th assignment at each pixel (1-based); None: the last.

        Returns:
            (values (H, W, C) — NaN where a float was not assigned —, assigned (H, W), type);
            a vertex trace's are (N, C) and (N,).
        """
        point = re.fullmatch(r"vec4\((\w+), 1\.0\)", name)
        if point and not any(s.name == name for s in self.plan.sites):      # a vec3 point's (xyz, 1)
            values, assigned, gtype = self.frame(point.group(1), hit)
            if gtype is not None and gtype.name == "vec3":
                return np.concatenate([values, np.ones(values.shape[:-1] + (1,))], -1), assigned, glsl_type("vec4")
            return values[..., :0], assigned, None
        base, _, swizzle = name.rpartition(".")
        width = {"rgb": 3, "xyz": 3, "st": 2, "xy": 2}.get(swizzle)
        if width and not any(s.name == name for s in self.plan.sites):
            values, assigned, gtype = self.frame(base, hit)
            if gtype is not None and gtype.name == "vec4":
                return values[..., :width], assigned, glsl_type(f"vec{width}")
            return values[..., :0], assigned, None
        w, h = self.size
        shape = (len(self.pixels),) if self.shader_stage == "vertex" else (h, w)
        if self.shader_stage != "vertex" and len(self.pixels) != w * h:
            raise UsageError("frame values need a trace of the whole frame (at=None).")
        ids, hit = self.site_ids(name, hit)
        mask = np.isin(self.log.sites, ids)
        total = mask.sum(axis=1)
        if not mask.shape[1]:
            pick = total
        elif hit is None:
            pick = mask.shape[1] - 1 - np.argmax(mask[:, ::-1], axis=1)
        else:
            pick = np.argmax(mask & (np.cumsum(mask, axis=1) == hit), axis=1)
        assigned = total >= (hit or 1)
        rows = np.arange(len(self.pixels))
        codes = self.log.codes[rows, pick] if mask.shape[1] else total
        gtype = type_by_code(int(codes[assigned][0])) if assigned.any() else None
        if gtype is None:
            return np.zeros((*shape, 0), np.float32), assigned.reshape(shape), None
        values = typed(self.log.components(rows, pick, gtype.components), gtype)
        if gtype.kind == "float":
            values = np.where(assigned[:, None], values, np.float32(np.nan))
        return values.reshape(*shape, gtype.components), assigned.reshape(shape), gtype

    def site_ids(self, name: str, hit: int | None = None) -> tuple[list[int], int | None]:
        """The sites `name` is recorded at, and the hit asked for: a variable's in `main` (or at global
        scope) where it has any, else a helper's; ``f:x`` helper `f`'s `x`, ``f()`` what `f` returns;
        ``x@LINE`` the `x` declared on that line where a name is declared more than once, else x's
        assignment on that line only; ``#K`` the K-th at each pixel (a helper's K-th call)."""
        kinds = ("assign", "input", "expression")
        wanted = self._wanted(name)
        exact = [s for s in self.plan.sites if s.kind in kinds and wanted(s)]
        if exact:
            own = [s for s in exact if s.function in (None, "main")]
            return [s.id for s in own or exact], hit
        m = _QUALIFIED.fullmatch(name)
        if m is None:
            return [], hit
        function, var, returned, line, call = m.group("function", "var", "returned", "line", "call")
        if returned:
            found = [s for s in self.plan.sites if s.kind == "return" and s.function == returned]
        else:
            found = [s for s in self.plan.sites if s.kind in kinds and s.name == var
                     and (s.function == function if function else s.function in (None, "main"))]
        if line is not None:
            found = [s for s in found if s.line == int(line)]
        return [s.id for s in found], int(call) if call else hit

    def _decode_steps(self, row: int) -> list[Step]:
        sites = {s.id: s for s in self.plan.sites}
        hits: dict[int, int] = {}
        iterations: dict[int, int] = {}      # a loop's entry mark -> its iteration
        out = []
        for r in range(int(self.log.counts[row])):
            site = sites.get(int(self.log.sites[row, r]))
            if site is None:
                continue
            hits[site.id] = hits.get(site.id, 0) + 1
            gtype = type_by_code(int(self.log.codes[row, r]))
            bits = self.log.bits(row, r)
            value = typed(bits, gtype) if gtype else None
            if site.kind == "loop":
                iterations[site.id] = 1 if _is_do(site) else 0
                continue
            if site.kind == "branch" and site.id in self.plan.loops.values() and value is not None and value[0]:
                iterations[site.loop] = iterations.get(site.loop, 0) + 1     # the next iteration starts
            iteration = iterations.get(site.loop) if site.loop is not None else None
            out.append(Step(len(out) + 1, site, hits[site.id], iteration or None, gtype, value, bits))
        return out


#: a variable's path, its declaration's line perhaps given: ``x``, ``x@6``, ``s@6.a[1]``
_LABELLED = re.compile(r"([A-Za-z_]\w*)(@\d+)?((?:\.\w+|\[\d+\])*)")
#: a recorded value by where it is: ``lambert:l``, ``lambert()``, ``result@16``, ``lambert()#2``
_QUALIFIED = re.compile(r"(?:(?P<function>\w+):)?(?:(?P<returned>\w+)\(\)|(?P<var>[\w.\[\]]+?))"
                        r"(?:@(?P<line>\d+))?(?:#(?P<call>\d+))?")


def _is_do(site: TraceSite | None) -> bool:
    return site is not None and site.name == "do"


def _global(plan: TracePlan, name: str) -> bool:
    return any(s.name == name and s.function is None for s in plan.sites)
