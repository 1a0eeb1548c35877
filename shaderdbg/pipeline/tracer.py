"""Running a trace: the request checked, the scene resolved (with the user's vertex stage when there
is one), the shader instrumented, drawn and its log read back into a ``Trace``."""

from __future__ import annotations

import dataclasses

import numpy as np

from .. import legacy, render
from ..decode.trace import HEADER, decode_log
from ..errors import BadValue, UsageError
from ..instrument.trace import instrument_trace
from ..render import tracing
from ..scene.spec import Scene, SceneSpec, resolve
from ..syntax.tree import later_keywords_as_names
from .blame import vertex_error
from .request import frame_size, pixel_regions, with_scene_file
from .shader import Shader, _bundled_scene_file, _linked, load, specialized
from .trace import Trace
from .written import check_as_written

#: words per pixel when one pixel (or a few) is traced: the first try (16 KiB), and the most a second
#: draw may take when a run needs more (16 MiB)
PIXEL_CAPACITY, PIXEL_MAX_CAPACITY = 1 << 12, 1 << 22
#: the storage buffer's budget when a whole frame (or a rectangle) is traced
FRAME_BUDGET_WORDS = 1 << 24       # 64 MiB
#: how the log leaves the shader: GL 4.3's storage buffers, or the 8 colour targets over several draws
MECHANISMS = ("storage buffer", "colour targets")
#: names GL_ARB_shader_storage_buffer_object makes keywords
STORAGE_WORDS = {"buffer", "coherent", "restrict", "readonly", "writeonly"}
#: the first try's capacity per pixel of a frame; a second draw gives what the longest log needed
FRAME_FIRST_CAPACITY = 64


def trace_shader(inspector, shader, *, at=None, set=None, vary=None, vary_y=None, textures=None, size=None,
                 scene=None, capacity=None, mechanism=None, vert=None, mesh=None, detail=None, vertices=None,
                 stage=None, vertex=None, expressions=()) -> Trace:
    """``Inspector.trace``: the request checked and its scene resolved, then drawn and read back."""
    given = SceneSpec(dict(set or {}), dict(vary or {}), dict(vary_y or {}), dict(textures or {}))
    if scene is not None:
        shader, vert, mesh, detail, vertices, size, given = with_scene_file(scene, shader, vert, mesh, detail,
                                                                            vertices, size, given)
    if shader is None and vert is None:
        raise UsageError("no shader given (name one, or give a scene file that does).")
    if capacity is not None and capacity < 16:
        raise BadValue(f"--capacity must be 16 words or more (got {capacity}).")
    if mechanism not in (None, *MECHANISMS):
        raise UsageError(f"unknown mechanism '{mechanism}' (known: {', '.join(MECHANISMS)}).")
    if shader is None:                  # a vertex shader alone: its run per vertex
        vsh = load(vert, "vertex", inspector.defines)
        spec = dataclasses.replace(given, size=frame_size(size, vsh))
        return _trace_staged(inspector, None, vsh, spec, mesh or "quad", 16 if detail is None else detail,
                             vertices, "vertex", at, vertex, capacity)
    sh = load(shader, "fragment", inspector.defines)
    with legacy.own_names(sh.legacy, sh.dialect):
        check_as_written(inspector.renderer, sh, "fragment")
        given.size = frame_size(size, sh)
        spec = given.merged_over(sh.default_scene) if sh.bundled else given
        sh, spec, _ = specialized(sh, spec)
        paired = _bundled_scene_file(sh.name) if sh.bundled and vert is None else None
        if paired is not None and paired.vert:         # a bundled pair: its vertex stage and mesh, as inspect
            vert, mesh, detail = paired.vert, mesh or paired.mesh, detail or paired.detail
            vertices = {**paired.vertices, **(vertices or {})}
        if vert is not None:
            return _trace_staged(inspector, sh, load(vert, "vertex", inspector.defines), spec, mesh or "quad",
                                 16 if detail is None else detail, vertices, stage, at, vertex, capacity, mechanism)
        spec, _, _ = legacy.prepare(sh.legacy, spec, "gl_FragCoord")
        resolved = resolve(sh.info, spec)
        return run_trace(inspector, sh, resolved, _pixels(at, resolved.size), capacity, mechanism,
                         expressions=tuple(expressions))


def _pixels(at, size) -> list[tuple[int, int]] | None:
    if isinstance(at, str) and at == "centre":
        at = [(size[0] // 2, size[1] // 2)]
    regions = pixel_regions(at, size) if at is not None else None
    return [(r.x, r.y) for r in regions] if regions is not None else None


def _trace_staged(inspector, sh, vsh: Shader, spec: SceneSpec, mesh: str, detail: int, vertices, stage,
                  at, vertex, capacity, mechanism=None) -> Trace:
    """A trace with the user's vertex stage: one vertex's run (``stage="vertex"``), or the fragments on
    the mesh, each pixel's log the fragment the framebuffer keeps, its interpolated inputs first."""
    from . import vertex as vertexstage  # only a run with a vertex stage loads the mesh modules
    sh, vsh = _linked(sh, vsh)
    if sh is not None:
        sh, spec, _ = specialized(sh, spec)
    vsh, spec, _ = specialized(vsh, spec)
    which = stage or ("fragment" if sh is not None else "vertex")
    if which not in ("vertex", "fragment"):
        raise UsageError(f"unknown stage '{which}' (known: vertex, fragment).")
    fl = sh.legacy if sh else None
    r = inspector.renderer
    if not tracing.has_storage(r) or mechanism == MECHANISMS[1]:
        raise UsageError(f"a trace with a vertex stage needs storage buffers (GL 4.3); "
                         f"{render.describe(r.ctx)} has none.")
    fd = sh.dialect if sh else None
    with legacy.own_names(*((vsh.legacy, vsh.dialect, fl, fd) if which == "vertex" else
                            (fl, fd, vsh.legacy, vsh.dialect))):
        if sh is not None:
            check_as_written(r, sh, "fragment")
        check_as_written(r, vsh, "vertex")
        spec, _, vertices, _, _ = legacy.prepare_stages(fl, vsh.legacy, spec, "gl_Position", which, vertices)
        vstage, f_spec = vertexstage.prepare(vsh, sh.info if sh else None, spec, mesh, detail, vertices,
                                             sh.name if sh else "", fl)
        uniforms = vstage.gl_uniforms()
        if which == "vertex":
            inst, plan = _instrumented(vsh, (), True, "vertex")
            source = vsh.preamble + inst.source
            try:
                prog = r.program(source, None)
            except render.ShaderFailed as e:
                raise vertex_error(vstage, e.failure) from None
            count = vstage.mesh.count
            indices = list(range(count)) if vertex is None else [vertex] if isinstance(vertex, int) else list(vertex)
            for i in indices:
                if not 0 <= i < count:
                    raise UsageError(f"vertex {i} is not in the mesh (vertices 0 to {count - 1}).")
            first, n = min(indices), max(indices) - min(indices) + 1
            rows, cap = _drawn(lambda cap: tracing.trace_vertices(r, prog, uniforms, vstage.mesh.attributes, count,
                                                                  first, n, cap),
                               capacity, PIXEL_CAPACITY, PIXEL_MAX_CAPACITY)
            rows = rows[[i - first for i in indices]]
            return Trace(vsh.name, plan, decode_log(rows), [(i, 0) for i in indices], vstage.uniforms,
                         MECHANISMS[0], cap, render.describe(r.ctx), vsh.source, {}, shader_stage="vertex")
        scene = resolve(sh.info, f_spec)
        for path in [p for p, b in scene.bindings.items() if b.variable.storage == "in"]:
            del scene.bindings[path]    # interpolated from the vertex stage, not held
        return run_trace(inspector, sh, scene, _pixels(at, scene.size), capacity, MECHANISMS[0],
                         vstage=vstage, uniforms=uniforms)


def run_trace(inspector, sh: Shader, scene: Scene, at, capacity: int | None = None,
              mechanism: str | None = None, vstage=None, uniforms: dict | None = None,
              expressions: tuple[tuple[int, int], ...] = ()) -> Trace:
    """Trace a fragment shader's run at some pixels: of a full-screen scene, or of the user's mesh.

    Args:
        inspector: the ``Inspector`` whose renderer draws.
        sh: the loaded shader; scene: its resolved scene.
        at: pixels (x, y); None traces the whole frame.
        capacity: words per pixel (header included); default a first try of 4096 words for pixels and 64
            for a frame, then what the longest run needs (16 MiB a pixel; 64 MiB a frame at most).
        mechanism: "storage buffer" or "colour targets"; default the storage buffer where GL has one.
        vstage: the user's vertex stage (a ``pipeline.vertex.VertexStage``), whose mesh is drawn.
        uniforms: the vertex stage's uniforms, set too.
        expressions: byte ranges of sub-expressions recorded too (``instrument.expressions``).

    Returns:
        The Trace.
    """
    r = inspector.renderer
    # a shader naming a variable `buffer` (GLSL < 4.30) cannot enable storage buffers: colour targets then
    storage = (tracing.has_storage(r) and not STORAGE_WORDS & later_keywords_as_names(sh.info.source)
               if mechanism is None else mechanism == MECHANISMS[0])
    if storage and not tracing.has_storage(r):
        raise UsageError(f"this GL context ({render.describe(r.ctx)}) has no storage buffers; "
                         f"trace through the colour targets instead.")
    inst, plan = _instrumented(sh, tuple(scene.swept_paths), storage, fed=vstage is None, expressions=expressions)
    prog = inspector._program(sh, inst, vstage)
    held, textures = inspector.feed(prog, sh, inst, scene, vstage)
    held.update(uniforms or {})
    mesh = (vstage.mesh.attributes, vstage.mesh.mesh.indices) if vstage is not None else None

    if at is not None:
        pixels = [tuple(p) for p in at]
        regions = [render.Region(x, y, 1, 1) for x, y in pixels]
        first, limit = PIXEL_CAPACITY, PIXEL_MAX_CAPACITY
    else:
        w, h = scene.size
        pixels = [(x, y) for y in range(h) for x in range(w)]
        regions = [render.Region(0, 0, w, h)]
        limit = max(16, FRAME_BUDGET_WORDS // (w * h))
        first = min(FRAME_FIRST_CAPACITY, limit)

    def draw(cap: int) -> np.ndarray:
        if storage:
            parts = [tracing.trace(r, prog, scene.size, held, textures, region, cap, mesh) for region in regions]
        else:
            parts = [tracing.trace_windows(r, prog, scene.size, held, textures, region, cap) for region in regions]
        width = max(p.shape[1] for p in parts)       # the colour targets' logs are as long as needed
        return np.concatenate([np.pad(p, ((0, 0), (0, width - p.shape[1]))) for p in parts])

    rows, cap = _drawn(draw, capacity, first, limit)
    log = decode_log(rows)
    return Trace(sh.name, plan, log, pixels, scene, MECHANISMS[0] if storage else MECHANISMS[1], cap,
                 render.describe(r.ctx), sh.source, inspector.reported(prog, inst, scene))


def _drawn(draw, capacity: int | None, first: int, limit: int) -> tuple[np.ndarray, int]:
    """The log rows of ``draw(capacity)``: at the capacity given, else at `first` and, when a run
    needed more, once more with room for the longest (at most `limit`). Returns (rows, capacity)."""
    cap = capacity or first
    rows = draw(cap)
    needed = int(rows[:, 1].max(initial=0)) + HEADER
    if capacity is None and needed > cap:
        cap = min(needed, limit)
        rows = draw(cap)
    return rows, cap


_INSTRUMENTED: dict = {}


def _shown_name(sh: Shader, site) -> str | None:
    """A site's name in the user's names: a legacy path, or an expression's text as written."""
    if not site.name or sh.legacy is None:
        return site.name
    return sh.legacy.shown(site.name) if site.kind == "expression" else sh.legacy.legacy_path(site.name)


def _instrumented(sh: Shader, sweep: tuple[str, ...], storage: bool, stage: str = "fragment", fed: bool = True,
                  expressions: tuple[tuple[int, int], ...] = ()):
    """``instrument_trace``, kept for the shader (its parse object) as long as it lives here: a
    warm trace of the same shader and sweep rewrites nothing."""
    key = (id(sh.info), sh.info.source, sweep, storage, stage, fed, expressions)
    if key not in _INSTRUMENTED:
        if len(_INSTRUMENTED) >= 64:
            _INSTRUMENTED.pop(next(iter(_INSTRUMENTED)))
        inst, plan = instrument_trace(sh.info, sweep, fed_inputs=fed, storage=storage, stage=stage,
                                      expressions=expressions)
        if sh.legacy is not None or sh.dialect is not None or sh.compiled != sh.source:
            # the user's names and lines, not the translation's nor the preprocessor's
            lines = sh.source.splitlines()
            plan.sites = [dataclasses.replace(s, name=_shown_name(sh, s),
                                              text=lines[s.line - 1].strip() if s.line <= len(lines) else s.text)
                          for s in plan.sites]
        _INSTRUMENTED[key] = (sh.info, inst, plan)      # the parse kept alive: its id stays its own
    return _INSTRUMENTED[key][1:]
