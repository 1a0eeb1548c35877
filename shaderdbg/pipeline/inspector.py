"""The pipeline end to end: load, instrument, scene, render, decode — the Inspector."""

from __future__ import annotations

import dataclasses
import re
from typing import TYPE_CHECKING

import numpy as np

from .. import guard, legacy, render, resources
from ..dialects import mediump
from ..instrument import hazards as hazard_map

if TYPE_CHECKING:
    from . import vertex as vertexstage
    from .coverage import Coverage
    from .trace import Trace
from ..decode.encodings import ENCODINGS, Encoding, encoding
from ..decode.frame import CAPTURED_BIT, FLAGGED_BIT, decode_frame
from ..errors import CompileError, NotCapturable, UsageError
from ..instrument.plan import Probe, leaf_paths, plan_capture
from ..instrument.rewrite import Instrumented, instrument
from ..scene.spec import Scene, SceneSpec, resolve
from ..syntax.model import ShaderInfo
from ..types import GlslType, State, type_by_code
from . import precision as precision_run
from .blame import compile_error, vertex_error
from .request import frame_size, pixel_regions, with_scene_file
from .results import Inspection
from .shader import Shader, _bundled_scene_file, _linked, load, specialized, user_columns
from .written import check_as_written, check_names, extension_defined, nothing_rendered, stage_names

VALUE_TARGETS = 4        # 16 components: enough for a mat4
META_DTYPE = "u4"
FLAGS_TARGET, FLAGS_DTYPE = 1 + VALUE_TARGETS, "u2"    # the flags side channel (encodings.Flag codes)
HAZARD_DTYPE = "u4"      # targets 6 and 7 with --hazards (instrument/hazards.py)


class Inspector:
    """Runs inspections on one GL context, caching programs across calls.

    Args:
        renderer: "llvmpipe", "softpipe" or None (see ``render.context``).
    """

    def __init__(self, renderer: str | None = None):
        self._renderer_name = renderer
        self._renderer: render.Renderer | None = None

    @property
    def renderer(self) -> render.Renderer:
        if self._renderer is None:
            guard.phase("making the GL context")
            self._renderer = render.Renderer(render.context(self._renderer_name))
        return self._renderer

    def defines(self, stage: str, version: str, macro: str) -> bool:
        """Whether this inspector's driver defines an extension's macro (``load``'s `driver`)."""
        self.renderer        # the context of this inspector's renderer, made first
        return extension_defined(stage, version, macro)

    def inspect(self, shader, variable: str, *, line: int | None = None, hit: int | None = None,
                function: str | None = None, set: dict | None = None, vary: dict | None = None,
                vary_y: dict | None = None, textures: dict | None = None, size=None,
                at=None, encoding: str = "float32", range=None, hazards: bool = False, vert=None, mesh: str | None = None,
                detail: int | None = None, vertices: dict | None = None, stage: str | None = None,
                scene=None, precision: str | None = None):
        """Capture `variable` at every pixel of a scene.

        Args:
            shader: a path, a bundled shader's name, or a loaded Shader.
            variable: a variable, GLSL path (``u_lights[1].color``, ``n.xy``) or expression.
            line: capture right after the statement on this line; None: after the last
                assignment the fragment ran.
            hit: which time the capture site runs to keep (1-based); None: the last.
            function: the function the variable lives in, when several declare it.
            set: input/uniform path -> value (``"0,0,1"``, ``[0, 0, 1]``, ``0.5``).
            vary: path -> (A, B), swept across x at pixel centres; ``vary_y`` across y.
            textures: sampler -> image file.
            size: (W, H) or "WxH"; default 64x64 (or the bundled shader's scene).
            at: pixels (x, y) to draw; None draws the whole frame. Other pixels are NOT_RENDERED.
            encoding: "float32", "bits", "half", "rgba8" or "rgba8-packed" (see ``encodings``).
            range: (LO, HI) mapped onto 0..255 by ``rgba8`` (default (0, 1)).
            hazards: also map where the calls GLSL leaves undefined fired (``Inspection.hazards``).
            vert: the user's vertex shader (path or bundled name); then the scene is a mesh,
                fragment inputs are interpolated from it, and `set`/`vary` also take its
                attributes and uniforms.
            mesh, detail: the mesh ("triangle", "quad", "plane", "cube", "sphere") and its subdivisions.
            vertices: attribute -> explicit per-vertex values ("v;v;v" or a list).
            stage: "vertex" or "fragment", when the name is declared in both.
            scene: a scene file (TOML, see ``scene.file``); what is given here wins over it.
            precision: "mediump=fp16": round every mediump (and default-precision) float
                operation to half precision, as a 16-bit GPU would (``dialects.mediump``); the
                Inspection's ``precision`` compares the values with the shader's at full precision.

        Returns:
            The Inspection (a VertexInspection for a vertex-stage variable).

        Raises:
            ShaderDbgError: any bad input, a shader that does not compile, no GL context.
        """
        if precision is not None:
            args = {k: v for k, v in locals().items() if k not in ("self", "precision")}
            return precision_run.at_precision(self, mediump.parse_mode(precision), args)
        given = SceneSpec(dict(set or {}), dict(vary or {}), dict(vary_y or {}), dict(textures or {}))
        if scene is not None:
            shader, vert, mesh, detail, vertices, size, given = with_scene_file(
                scene, shader, vert, mesh, detail, vertices, size, given)
        if shader is None and vert is None:
            raise UsageError("no shader given (name one, or give a scene file that does).")
        if shader is None:     # a vertex shader alone: its variables, per vertex
            vsh = load(vert, "vertex", self.defines)
            spec = dataclasses.replace(given, size=frame_size(size, vsh))
            return self._inspect_staged(None, vsh, Probe(variable, line, hit, function), spec,
                                        ENCODINGS["bits"], mesh or "quad", _detail(detail), vertices, "vertex")
        sh = load(shader, "fragment", self.defines)
        with legacy.own_names(sh.legacy, sh.dialect):
            check_as_written(self.renderer, sh, "fragment")
            enc = _encoding(encoding, range)
            given.size = frame_size(size, sh)
            spec = given.merged_over(sh.default_scene) if sh.bundled else given
            sh, spec, chosen = specialized(sh, spec)
            sh = precision_run.emulated(self, sh)
            paired = _bundled_scene_file(sh.name) if sh.bundled and vert is None else None
            if paired is not None and paired.vert and hazards:   # the map runs on the fragment stage alone
                from . import vertex as vertexstage  # only a run with a vertex stage loads the mesh modules
                spec = given.merged_over(vertexstage.split_scene(sh.default_scene, sh.info,
                                                                 load(paired.vert, "vertex", self.defines).info)[0])
            elif paired is not None and paired.vert:               # a bundled pair: its vertex stage and mesh
                vert, mesh = paired.vert, mesh or paired.mesh
                detail = detail if detail is not None else paired.detail
                vertices = {**paired.vertices, **(vertices or {})}
            if vert is not None:
                if hazards:
                    raise UsageError("the hazard map runs without --vert (a full-screen scene).")
                return self._inspect_staged(sh, load(vert, "vertex", self.defines), Probe(variable, line, hit, function), spec,
                                            enc, mesh or "quad", _detail(detail), vertices, stage)
            spec, variable, held = legacy.prepare(sh.legacy, spec, variable)
            probe = Probe(variable, line, hit, function)
            scene = resolve(sh.info, spec)
            plan = plan_capture(sh.info, probe)
            watch = user_columns(hazard_map.plan(sh.info), sh) if hazards else None
            inst = instrument(sh.info, plan, enc, scene.swept_paths, extension=watch.extension if watch else None)
            regions = pixel_regions(at, scene.size)
            insp = legacy.attach(self._run(sh, inst, enc, scene, regions, watch=watch), held)
            insp.dialect = chosen
            return insp

    def trace(self, shader, *, at=None, set: dict | None = None, vary: dict | None = None,
              vary_y: dict | None = None, textures: dict | None = None, size=None, scene=None,
              capacity: int | None = None, mechanism: str | None = None, vert=None, mesh: str | None = None,
              detail: int | None = None, vertices: dict | None = None, stage: str | None = None,
              vertex=None, expressions: tuple = (), focus=None) -> "Trace":
        """Record the whole run of the fragments at some pixels (or of some vertices), in one draw: every
        statement that produced a value, every branch taken, every call, return and discard.

        With a vertex stage (`vert`, or a bundled pair's own), the fragments are drawn on the mesh and
        each pixel's log is the fragment the framebuffer keeps, starting with the inputs it received;
        ``stage="vertex"`` (or no fragment shader) traces the vertex shader's run per vertex instead.

        Args:
            shader: a path, a bundled shader's name, or a loaded Shader (None: `vert` alone).
            at: pixels (x, y) to trace; "centre" the frame's centre pixel; None every pixel of the frame.
            set, vary, vary_y, textures, size, scene, vert, mesh, detail, vertices: as for ``inspect``.
            capacity: words of log per pixel (header included); see ``pipeline.tracer``.
            mechanism: "storage buffer" or "colour targets" (default: the storage buffer where GL has one).
            stage: "vertex" or "fragment", with a vertex stage.
            vertex: with stage "vertex", the vertex index (or indices) to trace; None: every vertex.
            expressions: byte ranges, in the parsed source, of sub-expressions to record as they pass
                (``instrument.expressions.subexpressions``); a fragment shader alone.
            focus: what to record (``instrument.focus.Focus``: functions, lines, or everything); None: all,
                unless its compile would cost many times the shader's own (then the costliest helpers
                are left out, and ``trace.plan.choice`` says which).

        Returns:
            The Trace: steps per pixel (per vertex: at (index, 0)), values by name, line and hit,
            locals at a line.
        """
        from .tracer import trace_shader  # a trace's modules load only when a trace runs: cold start-up
        return trace_shader(self, shader, at=at, set=set, vary=vary, vary_y=vary_y, textures=textures, size=size,
                            scene=scene, capacity=capacity, mechanism=mechanism, vert=vert, mesh=mesh,
                            detail=detail, vertices=vertices, stage=stage, vertex=vertex,
                            expressions=expressions, focus=focus)

    def coverage(self, shader, **scene) -> "Coverage":
        """Which lines ran at which pixels and how often, the sides branches took, loop trip counts and
        steps per pixel — from one trace of the whole frame.

        Args:
            shader: a path, a bundled shader's name, or a loaded Shader.
            **scene: ``set``, ``vary``, ``vary_y``, ``textures``, ``size``, ``scene``, ``capacity`` as for ``trace``.
        """
        from ..instrument.focus import Focus
        from .coverage import coverage  # as for trace
        # every line, whatever the compile costs: a map with helpers left out would show them as never run
        return coverage(self.trace(shader, at=None, focus=scene.pop("focus", None) or Focus(everything=True), **scene))

    def hazard_map(self, shader, **scene) -> Inspection:
        """Map where the calls GLSL leaves undefined fire, and where NaN or Inf enter a variable.

        Args:
            shader: a path, a bundled shader's name, or a loaded Shader.
            **scene: ``set``, ``vary``, ``vary_y``, ``textures``, ``size``, ``at``, ``scene`` as for ``inspect``.

        Returns:
            An Inspection whose ``hazards`` holds the map (its value is ``gl_FragCoord``).
        """
        return self.inspect(shader, hazard_map.PROBE, encoding="bits", hazards=True, **scene)

    def _inspect_staged(self, sh: Shader | None, vsh: Shader, probe: Probe, spec: SceneSpec, enc: Encoding,
                        mesh: str, detail: int, vertices, stage: str | None):
        """An inspection in a scene with the user's vertex stage, of either stage's variable.

        Either shader may be legacy: their one fixed-function state is held in both
        (``legacy.prepare_stages``), and the fragment's built-in inputs are interpolated.
        """
        sh, vsh = _linked(sh, vsh)
        chosen = None
        if sh is not None:
            sh, spec, chosen = specialized(sh, spec)
            sh = precision_run.emulated(self, sh)
        vsh, spec, _ = specialized(vsh, spec)
        vsh = precision_run.emulated(self, vsh)
        which = stage or _stage_of(probe.expression, sh, vsh)
        if which not in ("vertex", "fragment"):
            raise UsageError(f"unknown stage '{which}' (known: vertex, fragment).")
        fl = sh.legacy if sh else None
        fd = sh.dialect if sh else None
        with legacy.own_names(*((vsh.legacy, vsh.dialect, fl, fd) if which == "vertex" else
                                (fl, fd, vsh.legacy, vsh.dialect))):
            if sh is not None:
                check_as_written(self.renderer, sh, "fragment")
            check_as_written(self.renderer, vsh, "vertex")
            spec, expression, vertices, held, vheld = legacy.prepare_stages(fl, vsh.legacy, spec, probe.expression,
                                                                           which, vertices)
            probe = dataclasses.replace(probe, expression=expression)
            from . import vertex as vertexstage  # only a run with a vertex stage loads the mesh modules
            vstage, f_spec = vertexstage.prepare(vsh, sh.info if sh else None, spec, mesh, detail, vertices,
                                                 sh.name if sh else "", fl)
            vstage.legacy = vheld
            if which == "vertex":
                plan = plan_capture(vsh.info, probe)
                inst = instrument(vsh.info, plan, ENCODINGS["bits"], stage="vertex")
                return self._run_vertex(vsh, inst, vstage)
            scene = resolve(sh.info, f_spec)
            for path in [p for p, b in scene.bindings.items() if b.variable.storage == "in"]:
                del scene.bindings[path]    # interpolated from the vertex stage, not held
            plan = plan_capture(sh.info, probe)
            inst = instrument(sh.info, plan, enc, scene.swept_paths, fed_inputs=False)
            insp = self._run(sh, inst, enc, scene, None, vstage)
            if (insp.frame.states == State.NOT_RENDERED).all():
                raise nothing_rendered(self, vsh, vstage)
            insp.stage = vstage
            insp.received = self._received(sh, enc, scene, vstage)
            insp.dialect = chosen
            return legacy.attach(insp, held)

    def _received(self, sh: Shader, enc: Encoding, scene: Scene, vstage) -> dict[str, np.ndarray]:
        """Each fragment input as the rasterizer delivered it, per pixel (one capture per input, an
        array's per element), by the user's names (a legacy shader's ``gl_TexCoord[0]``)."""
        out = {}
        for var in (v for v in sh.info.globals if v.storage == "in"):
            for path in _elements(var, sh.legacy, sh.info):
                plan = plan_capture(sh.info, Probe(path))
                inst = instrument(sh.info, plan, enc, scene.swept_paths, fed_inputs=False)
                name = sh.legacy.legacy_path(path) if sh.legacy else path
                out[name] = self._run(sh, inst, enc, scene, None, vstage).values
        return out

    def _run_vertex(self, vsh: Shader, inst: Instrumented, vstage) -> "vertexstage.VertexInspection":
        """Run an instrumented vertex shader once per mesh vertex; decode the capture per vertex."""
        from . import vertex as vertexstage  # only a run with a vertex stage loads the mesh modules
        r = self.renderer
        guard.phase(f"compiling and linking {vsh.name} instrumented, then running it per vertex")
        try:
            prog = r.program(vsh.preamble + inst.source, None, vertexstage.VARYINGS)
        except render.ShaderFailed as e:
            raise compile_error(vsh, inst, e.failure) from None
        check_names(stage_names(vstage), inst)
        uniforms = {"_sdbg_hit": inst.plan.probe.hit or 0, **vstage.gl_uniforms()}
        render.set_array_elements(prog, uniforms)
        raw = r.transform(prog, uniforms, vstage.mesh.attributes, vstage.mesh.count, len(vertexstage.VARYINGS))
        meta, values = raw[None, :, :4], raw[None, :, 4:]
        codes = meta[..., 1][meta[..., 3] != 0]
        gtype = type_by_code(int(codes.min())) if codes.size else inst.plan.declared_type
        frame = decode_frame(meta, values if codes.size else None, ENCODINGS["bits"], gtype)
        return vertexstage.VertexInspection(vsh.name, inst.plan, gtype, frame.values[0], frame.bits[0],
                                            frame.states[0], frame.hits[0], frame.captured[0], vstage,
                                            render.describe(r.ctx))

    def _run(self, sh: Shader, inst: Instrumented, enc: Encoding, scene: Scene, regions,
             vstage=None, watch: "hazard_map.HazardPlan | None" = None) -> Inspection:
        r = self.renderer
        try:
            prog = self._program(sh, inst, vstage)
        except (CompileError, NotCapturable) as e:
            raise (hazard_map.unsupported(e) if watch is not None else e) from None
        uniforms, textures = self.feed(prog, sh, inst, scene, vstage)
        uniforms["_sdbg_hit"] = inst.plan.probe.hit or 0
        uniforms.update(enc.uniforms())
        layout = _layout(enc, watch is not None)
        guard.phase(f"drawing {sh.name}")
        if vstage is None:
            fbo = r.framebuffer(scene.size, layout)
            r.draw(prog, fbo, uniforms, textures, regions)
            meta, rendered = self._read(fbo, 0, META_DTYPE, regions, scene.size)
        else:
            fbo = r.framebuffer(scene.size, layout, depth=True)
            r.draw_mesh(prog, fbo, uniforms, textures, vstage.mesh.attributes, vstage.mesh.mesh.indices)
            meta, _ = self._read(fbo, 0, META_DTYPE, None, scene.size)
            rendered = meta.any(axis=-1)      # all zeros: no fragment of the mesh here
        codes = meta[..., 1][((meta[..., 3] & CAPTURED_BIT) != 0) & rendered]
        # one expression has one type: every captured pixel carries the same code
        gtype = type_by_code(int(codes.min())) if codes.size else inst.plan.declared_type
        flag_raw = None
        if enc.flagged and (meta[..., 3] & FLAGGED_BIT).any():     # the flags target only where needed
            flag_raw = self._read(fbo, FLAGS_TARGET, FLAGS_DTYPE, regions, scene.size)[0]
        fired = [self._read(fbo, hazard_map.FIRST_TARGET + i, HAZARD_DTYPE, regions, scene.size)[0]
                 for i in range(-(-len(watch.sites) // 128))] if watch else []
        raw = None
        if codes.size and gtype is not None:
            raw = self._values(fbo, enc, gtype, regions, scene.size,
                               lambda group: self._redraw(prog, fbo, {**uniforms, "_sdbg_group": group},
                                                          textures, regions, vstage))
        partial = regions is not None or vstage is not None
        frame = decode_frame(meta, raw, enc, gtype, rendered if partial else None, flag_raw)
        reported = self.reported(prog, inst, scene)
        hazards = hazard_map.decode(watch.sites, fired, frame.states) if watch else None
        return Inspection(sh.name, inst.plan, gtype, frame, scene, reported, enc, render.describe(r.ctx),
                          hazards=hazards)

    def feed(self, prog, sh: Shader, inst: Instrumented, scene: Scene, vstage=None) -> tuple[dict, dict]:
        """The uniforms and textures that hold the scene for an instrumented program.

        Returns:
            (GL uniform name -> value, sampler name -> texture); uniform-array elements are set on
            `prog` already (moderngl sets arrays whole).
        """
        r = self.renderer
        check_names([_gl_name(inst, p) for p in scene.bindings] + list(scene.textures) + list(scene.samplers)
                    + (stage_names(vstage) if vstage is not None else []), inst)
        uniforms, textures = {}, {}
        for path, b in scene.bindings.items():
            if b.part_of is not None:
                continue        # a component, already in the vector it was composed into
            if b.swept:
                textures[inst.swept[path]] = r.input_texture(inst.swept[path], b.value)
            elif b.value is not None:
                uniforms[_gl_name(inst, path)] = render.gl_value(b.value)
        for name, (_, pixels) in scene.textures.items():
            textures[name] = r.image_texture((sh.name, name, pixels.tobytes()), pixels)
        for name, kind in scene.samplers.items():
            if (tex := r.default_texture(kind)) is not None:
                textures[name] = tex
        if vstage is not None:
            uniforms.update(vstage.gl_uniforms())
        render.set_array_elements(prog, uniforms)
        return uniforms, textures

    @staticmethod
    def reported(prog, inst: Instrumented, scene: Scene) -> dict:
        """The value GL reports for each held uniform after setting (None: optimised out)."""
        return {path: render.uniform_value(prog, _gl_name(inst, path)) for path, b in scene.bindings.items()
                if b.variable.storage == "uniform" and not b.swept}

    def _values(self, fbo, enc: Encoding, gtype: GlslType, regions, size, redraw) -> np.ndarray:
        """The value texels, (H, W, 4·T): one value target each, 4 targets per draw; a later
        group of 4 (``rgba8-packed``'s matrices) is drawn again with ``_sdbg_group`` set."""
        parts = []
        for i in range(enc.texels(gtype)):
            group, target = divmod(i, VALUE_TARGETS)
            if group and not target:
                redraw(group)
            parts.append(self._read(fbo, 1 + target, enc.texture_dtype, regions, size)[0])
        return np.concatenate(parts, axis=-1)

    def _redraw(self, prog, fbo, uniforms, textures, regions, vstage) -> None:
        if vstage is None:
            self.renderer.draw(prog, fbo, uniforms, textures, regions)
        else:
            self.renderer.draw_mesh(prog, fbo, uniforms, textures, vstage.mesh.attributes,
                                    vstage.mesh.mesh.indices)

    def _read(self, fbo, attachment, dtype, regions, size):
        """Read a target whole, or just the drawn regions; returns (H, W, 4) and the drawn mask."""
        w, h = size
        if regions is None:
            return self.renderer.read(fbo, attachment, dtype), np.ones((h, w), bool)
        out = np.zeros((h, w, 4), render.NUMPY_DTYPES[dtype])
        mask = np.zeros((h, w), bool)
        for reg in regions:
            out[reg.y:reg.y + reg.height, reg.x:reg.x + reg.width] = self.renderer.read(fbo, attachment, dtype, reg)
            mask[reg.y:reg.y + reg.height, reg.x:reg.x + reg.width] = True
        return out, mask

    def _program(self, sh: Shader, inst: Instrumented, vstage=None):
        vertex = resources.glsl("fullscreen_vert") if vstage is None else vstage.source
        preamble = sh.preamble
        guard.phase(f"compiling and linking {sh.name} instrumented")
        try:
            return self.renderer.program(vertex, preamble + inst.source)
        except render.ShaderFailed as e:
            if vstage is not None and e.failure.stage == "vertex":
                raise vertex_error(vstage, e.failure) from None
            error = compile_error(sh, inst, e.failure)
        if isinstance(error, NotCapturable) and inst.plan is not None:
            # the probe looks at fault; without it, does the user's shader compile?
            try:
                self.renderer.program(vertex, preamble + inst.source.replace(inst.capture, ""))
            except render.ShaderFailed as e:
                error = compile_error(sh, dataclasses.replace(inst, plan=dataclasses.replace(
                    inst.plan, sites=[])), e.failure)
        raise error

def _stage_of(expression: str, sh: Shader, vsh: Shader) -> str:
    """Which stage a probe belongs to: where its base name is declared, a legacy shader's built-ins
    by their legacy names (fragment when unsure)."""
    name = re.match(r"\s*([A-Za-z_]\w*)", expression)
    base = name.group(1) if name else ""
    if base in ("gl_Position", "gl_VertexID", "gl_InstanceID", "gl_PointSize"):
        return "vertex"
    in_f, in_v = _declares(sh, base), _declares(vsh, base)
    if in_f and in_v:
        raise UsageError(f"'{base}' is declared in both the vertex and the fragment shader; "
                         f"pick one with --stage vertex or --stage fragment.")
    return "vertex" if in_v else "fragment"


def _declares(sh: Shader, name: str) -> bool:
    """Whether the shader declares the name (a legacy built-in it uses counts)."""
    return any(v.name == name for v in sh.info.variables) or (
        sh.legacy is not None and name in sh.legacy.uses and sh.legacy.uses[name].kind in legacy.DATA_KINDS)


def _elements(var, translation, info: ShaderInfo) -> list[str]:
    """A fragment input's paths to capture one by one: itself, an interface block's members, or an
    array's elements (a legacy built-in's that the shader reads)."""
    if var.block is not None and var.type in info.structs:
        return [path for path, _ in leaf_paths(info, var)]
    if not var.array:
        return [var.name]
    mine = translation.legacy_path(var.name) if translation is not None else var.name
    use = translation.uses.get(mine) if translation is not None else None
    if use is not None and use.indices:
        return [f"{var.name}[{i}]" for i in sorted(use.indices)]
    size = int(var.array[0]) if var.array[0].isdigit() else 0
    return [f"{var.name}[{i}]" for i in range(size)]


def _detail(detail) -> int:
    """The mesh detail given (0 and negatives are refused, not taken for the default), else 16."""
    return 16 if detail is None else int(detail)


def _encoding(name, range=None) -> Encoding:
    if isinstance(name, Encoding) and range is None:
        return name
    return encoding(name.name if isinstance(name, Encoding) else name, range)


def _layout(enc: Encoding, hazards: bool) -> tuple[str, ...]:
    """The framebuffer: meta, 4 value targets, the flags target, the hazard targets (locations 0-7)."""
    layout = (META_DTYPE,) + (enc.texture_dtype,) * VALUE_TARGETS
    if enc.flagged or hazards:
        layout += (FLAGS_DTYPE,)
    return layout + ((HAZARD_DTYPE,) * hazard_map.TARGETS if hazards else ())


def _gl_name(inst: Instrumented, path: str) -> str:
    """The uniform that holds `path` in the instrumented program (a held input's, or a renamed uniform's)."""
    root = re.split(r"[.\[]", path, maxsplit=1)[0]
    return inst.held.get(path) or inst.renamed.get(root, root) + path[len(root):]


_default: Inspector | None = None


def default_inspector() -> Inspector:
    """The process's shared Inspector (one context, one program cache)."""
    global _default
    if _default is None:
        _default = Inspector()
    return _default


def set_default_inspector(inspector: Inspector) -> None:
    """Make `inspector` the shared one (the pytest plugin does, for --shaderdbg-renderer)."""
    global _default
    _default = inspector


def inspect(shader, variable: str, **kw) -> Inspection:
    """``Inspector.inspect`` on the process's shared inspector."""
    return default_inspector().inspect(shader, variable, **kw)


def variables(shader) -> ShaderInfo:
    """The parse of a shader: every inspectable name with its type, scope and assignments."""
    return load(shader).info
