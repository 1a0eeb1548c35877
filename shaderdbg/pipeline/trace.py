"""A fragment's whole run in one draw: every statement, branch, call and value, read back as a log.

    trace = Inspector().trace("blinn_phong", at=(3, 4))
    for step in trace.steps(3, 4):
        print(step.line, step.name, step.value)
    trace.value("n_dot_l", 3, 4)                 # its last value there; line=, hit= for another
    trace.locals(3, 4, line=20)                  # every variable in scope after line 20 ran
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from .. import legacy, render
from ..decode.trace import Log, decode_log, typed
from ..errors import BadValue, UsageError
from ..instrument.trace import TracePlan, TraceSite, instrument_trace
from ..scene.spec import Scene, SceneSpec, resolve
from ..types import GlslType, type_by_code
from .request import frame_size, pixel_regions, with_scene_file
from .shader import Shader, _bundled_scene_file, load

#: words per pixel when one pixel (or a few) is traced: the first try (16 KiB), and the most a second
#: draw may take when a run needs more (16 MiB)
PIXEL_CAPACITY, PIXEL_MAX_CAPACITY = 1 << 12, 1 << 22
#: the storage buffer's budget when a whole frame (or a rectangle) is traced
FRAME_BUDGET_WORDS = 1 << 24       # 64 MiB
#: how the log leaves the shader: GL 4.3's storage buffers, or the 8 colour targets over several draws
MECHANISMS = ("storage buffer", "colour targets")
#: the first try's capacity per pixel of a frame; a second draw gives what the longest log needed
FRAME_FIRST_CAPACITY = 64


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
    _steps: dict = field(default_factory=dict, repr=False)

    @property
    def size(self) -> tuple[int, int]:
        return self.scene.size

    def row(self, x: int, y: int) -> int:
        """The log row of a traced pixel."""
        try:
            return self.pixels.index((x, y))
        except ValueError:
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
        """The steps that assigned `name` at (x, y), in order (only those on `line`, when given)."""
        return [s for s in self.steps(x, y) if s.kind in ("assign", "input") and s.name == name
                and (line is None or s.line == line)]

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
                out[s.name] = s
        if line is not None:
            function = next((s.site.function for s in reversed(steps) if s.line == line), None)
            out = {n: s for n, s in out.items() if s.site.function in (None, function) or _global(self.plan, n)}
        return out

    def frame(self, name: str, hit: int | None = None) -> tuple[np.ndarray, np.ndarray, GlslType | None]:
        """`name`'s value at every traced pixel of a whole-frame trace, as an inspection captures it.

        Args:
            name: a variable (or input) the trace records.
            hit: its hit-th assignment at each pixel (1-based); None: the last.

        Returns:
            (values (H, W, C) — NaN where a float was not assigned —, assigned (H, W), type).
        """
        w, h = self.size
        if len(self.pixels) != w * h:
            raise UsageError("frame values need a trace of the whole frame (at=None).")
        ids = [s.id for s in self.plan.sites if s.kind in ("assign", "input") and s.name == name]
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
            return np.zeros((h, w, 0), np.float32), assigned.reshape(h, w), None
        values = typed(self.log.components(rows, pick, gtype.components), gtype)
        if gtype.kind == "float":
            values = np.where(assigned[:, None], values, np.float32(np.nan))
        return values.reshape(h, w, gtype.components), assigned.reshape(h, w), gtype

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


def _is_do(site: TraceSite | None) -> bool:
    return site is not None and site.name == "do"


def _global(plan: TracePlan, name: str) -> bool:
    return any(s.name == name and s.function is None for s in plan.sites)


def trace_shader(inspector, shader, *, at=None, set=None, vary=None, vary_y=None, textures=None, size=None,
                 scene=None, capacity=None, mechanism=None) -> Trace:
    """``Inspector.trace``: the request checked and its scene resolved, then ``run_trace``."""
    given = SceneSpec(dict(set or {}), dict(vary or {}), dict(vary_y or {}), dict(textures or {}))
    vert = None
    if scene is not None:
        shader, vert, _, _, _, size, given = with_scene_file(scene, shader, None, None, None, None, size, given)
    if shader is None:
        raise UsageError("no shader given (name one, or give a scene file that does).")
    if vert is not None:
        raise UsageError("trace runs the fragment stage on a full-screen scene: a scene with a vertex "
                         "stage (vert) is not traced yet; hold the fragment inputs with --set instead.")
    if capacity is not None and capacity < 16:
        raise BadValue(f"--capacity must be 16 words or more (got {capacity}).")
    sh = load(shader, "fragment")
    with legacy.own_names(sh.legacy):
        given.size = frame_size(size, sh)
        spec = given
        if sh.bundled:
            paired = _bundled_scene_file(sh.name)
            default = sh.default_scene
            if paired is not None and paired.vert:
                from . import vertex as vertexstage  # only a run with a vertex stage loads the mesh modules
                default = vertexstage.split_scene(default, sh.info, load(paired.vert, "vertex").info)[0]
            spec = given.merged_over(default)
        spec, _, _ = legacy.prepare(sh.legacy, spec, "gl_FragCoord")
        resolved = resolve(sh.info, spec)
        if isinstance(at, str) and at == "centre":
            at = [(resolved.size[0] // 2, resolved.size[1] // 2)]
        regions = pixel_regions(at, resolved.size) if at is not None else None
        pixels = [(r.x, r.y) for r in regions] if regions is not None else None
        return run_trace(inspector, sh, resolved, pixels, capacity, mechanism)


def run_trace(inspector, sh: Shader, scene: Scene, at, capacity: int | None = None,
              mechanism: str | None = None) -> Trace:
    """Trace a fragment shader's run at some pixels of a full-screen scene.

    Args:
        inspector: the ``Inspector`` whose renderer draws.
        sh: the loaded shader; scene: its resolved scene.
        at: pixels (x, y); None traces the whole frame.
        capacity: words per pixel (header included); default 65536 for pixels, what the
            longest log needs (within 64 MiB) for a frame.
        mechanism: "storage buffer" or "colour targets"; default the storage buffer where GL has one.

    Returns:
        The Trace.
    """
    r = inspector.renderer
    if mechanism not in (None, *MECHANISMS):
        raise UsageError(f"unknown mechanism '{mechanism}' (known: {', '.join(MECHANISMS)}).")
    storage = r.has_storage if mechanism is None else mechanism == MECHANISMS[0]
    if storage and not r.has_storage:
        raise UsageError(f"this GL context ({render.describe(r.ctx)}) has no storage buffers; "
                         f"trace through the colour targets instead.")
    inst, plan = _instrumented(sh, tuple(scene.swept_paths), storage)
    prog = inspector._program(sh, inst)
    uniforms, textures = inspector.feed(prog, sh, inst, scene)
    draw = r.trace if storage else r.trace_windows
    if at is not None:
        pixels = [tuple(p) for p in at]
        regions = [render.Region(x, y, 1, 1) for x, y in pixels]
        limit = PIXEL_MAX_CAPACITY
        first = capacity or PIXEL_CAPACITY
    else:
        w, h = scene.size
        pixels = [(x, y) for y in range(h) for x in range(w)]
        regions = [render.Region(0, 0, w, h)]
        limit = max(16, FRAME_BUDGET_WORDS // (w * h))
        first = capacity or min(FRAME_FIRST_CAPACITY, limit)

    def draw_all(cap: int) -> np.ndarray:
        parts = [draw(prog, scene.size, uniforms, textures, region, cap) for region in regions]
        width = max(p.shape[1] for p in parts)       # the colour targets' logs are as long as needed
        return np.concatenate([np.pad(p, ((0, 0), (0, width - p.shape[1]))) for p in parts])

    cap = first
    rows = draw_all(cap)
    needed = int(rows[:, 1].max(initial=0)) + 3
    if capacity is None and needed > cap:         # a second draw, with room for the longest run
        cap = min(needed, limit)
        rows = draw_all(cap)
    log = decode_log(rows)
    return Trace(sh.name, plan, log, pixels, scene, MECHANISMS[0] if storage else MECHANISMS[1], cap,
                 render.describe(r.ctx), sh.source, inspector.reported(prog, inst, scene))


_INSTRUMENTED: dict = {}


def _instrumented(sh: Shader, sweep: tuple[str, ...], storage: bool):
    """``instrument_trace``, kept for the shader (its parse object) as long as it lives here: a
    warm trace of the same shader and sweep rewrites nothing."""
    key = (id(sh.info), sh.info.source, sweep, storage)
    if key not in _INSTRUMENTED:
        if len(_INSTRUMENTED) >= 64:
            _INSTRUMENTED.pop(next(iter(_INSTRUMENTED)))
        inst, plan = instrument_trace(sh.info, sweep, storage=storage)
        if sh.legacy is not None:       # the user's names and lines, not the translation's
            lines = sh.source.splitlines()
            plan.sites = [dataclasses.replace(s, name=sh.legacy.legacy_path(s.name) if s.name else s.name,
                                              text=lines[s.line - 1].strip() if s.line <= len(lines) else s.text)
                          for s in plan.sites]
        _INSTRUMENTED[key] = (sh.info, inst, plan)      # the parse kept alive: its id stays its own
    return _INSTRUMENTED[key][1:]
