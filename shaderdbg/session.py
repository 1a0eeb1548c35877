"""The pipeline end to end: shader + probe + scene -> an Inspection of numpy arrays."""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import render, resources
from .decode import Encoding, Frame, GlslType, State, decode_frame, encoding, type_by_code
from .errors import CompileError, NotCapturable, UsageError
from .instrument import SOURCE_USER, CapturePlan, Instrumented, Probe, instrument, plan_capture
from .parse import ShaderInfo, parse
from .scene import Scene, SceneSpec, parse_point, parse_size, resolve

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

VALUE_TARGETS = 4        # 16 components: enough for a mat4
META_DTYPE = "u4"


@dataclass
class Shader:
    """A fragment shader as loaded: its name, text and parse."""

    name: str
    source: str
    info: ShaderInfo
    bundled: bool

    @property
    def default_scene(self) -> SceneSpec:
        """A bundled shader's own scene (``<name>.toml`` beside it); empty otherwise."""
        if not self.bundled:
            return SceneSpec()
        return _bundled_scene(self.name)


@functools.cache
def _bundled_scene(name: str) -> SceneSpec:
    text = resources.bundled_text(f"{name}.toml")
    if not text:
        return SceneSpec()
    data = tomllib.loads(text)
    size = parse_size(data["size"]) if "size" in data else SceneSpec().size
    return SceneSpec(data.get("set", {}), data.get("vary", {}), data.get("vary_y", {}),
                     data.get("textures", {}), size)


def load(shader: str | Path | Shader) -> Shader:
    """A shader by path or bundled name (see ``resources.load_shader``).

    A file is read again at every call (it may have been edited); a bundled shader once.
    """
    if isinstance(shader, Shader):
        return shader
    name, source, bundled = resources.load_shader(shader)
    return Shader(name, source, parse(source), bundled)


@dataclass
class PixelValue:
    """One pixel of an inspection."""

    x: int
    y: int
    state: State
    value: np.ndarray | None      # (C,) or None where nothing was captured
    bits: np.ndarray | None
    hits: int


@dataclass
class Inspection:
    """The value of one probe at every pixel of one scene.

    Attributes:
        shader: the shader's name (path or bundled name).
        plan: where it was captured.
        gtype: the type the GL compiler resolved (or the declared one when no pixel reached it).
        frame: values (H, W, C), bits, states, hits — row 0 is GL's bottom row.
        scene: every input and uniform with the value it was held at or swept over.
        uniforms: the value GL reports for each uniform after setting (None: optimised out).
        encoding: how the value left the shader.
        renderer: the GL renderer and version.
    """

    shader: str
    plan: CapturePlan
    gtype: GlslType | None
    frame: Frame
    scene: Scene
    uniforms: dict
    encoding: Encoding
    renderer: str

    @property
    def variable(self) -> str:
        return self.plan.probe.expression

    @property
    def values(self) -> np.ndarray:
        return self.frame.values

    @property
    def states(self) -> np.ndarray:
        return self.frame.states

    @property
    def size(self) -> tuple[int, int]:
        return self.scene.size

    def at(self, x: int, y: int) -> PixelValue:
        """The pixel at GL window coordinates (x, y), origin bottom-left."""
        w, h = self.size
        if not (0 <= x < w and 0 <= y < h):
            raise UsageError(f"pixel ({x}, {y}) is outside the {w}x{h} frame.")
        state = State(int(self.frame.states[y, x]))
        has_value = self.gtype is not None and bool(self.frame.captured[y, x])
        return PixelValue(x, y, state, self.frame.values[y, x] if has_value else None,
                          self.frame.bits[y, x] if has_value else None, int(self.frame.hits[y, x]))

    def input(self, path: str) -> np.ndarray:
        """The per-pixel (H, W, C) value an input or uniform was held at or swept over."""
        return self.scene.per_pixel(path)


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
            self._renderer = render.Renderer(render.context(self._renderer_name))
        return self._renderer

    def inspect(self, shader, variable: str, *, line: int | None = None, hit: int | None = None,
                function: str | None = None, set: dict | None = None, vary: dict | None = None,
                vary_y: dict | None = None, textures: dict | None = None, size=None,
                at=None, encoding: str = "float32") -> Inspection:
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
            encoding: "float32" or "bits".

        Returns:
            The Inspection.

        Raises:
            ShaderDbgError: any bad input, a shader that does not compile, no GL context.
        """
        sh = load(shader)
        enc = _encoding(encoding)
        spec = SceneSpec(dict(set or {}), dict(vary or {}), dict(vary_y or {}), dict(textures or {}),
                         _size(size, sh))
        spec = spec.merged_over(sh.default_scene) if sh.bundled else spec
        scene = resolve(sh.info, spec)
        plan = plan_capture(sh.info, Probe(variable, line, hit, function))
        inst = instrument(sh.info, plan, enc, scene.swept_paths)
        regions = _regions(at, scene.size)
        return self._run(sh, inst, enc, scene, regions)

    def _run(self, sh: Shader, inst: Instrumented, enc: Encoding, scene: Scene, regions) -> Inspection:
        r = self.renderer
        prog = self._program(sh, inst)
        uniforms = {"_sdbg_hit": inst.plan.probe.hit or 0}
        textures = {}
        for path, b in scene.bindings.items():
            if b.swept:
                textures[inst.swept[path]] = r.input_texture(inst.swept[path], b.value)
            elif b.value is not None:
                uniforms[_gl_name(inst, path)] = _gl_value(b.value)
        for name, (_, pixels) in scene.textures.items():
            textures[name] = r.image_texture((sh.name, name, pixels.tobytes()), pixels)
        _set_arrays(prog, uniforms)
        fbo = r.framebuffer(scene.size, (META_DTYPE,) + (enc.texture_dtype,) * VALUE_TARGETS)
        r.draw(prog, fbo, uniforms, textures, regions)
        meta, rendered = self._read(fbo, 0, META_DTYPE, regions, scene.size)
        codes = meta[..., 1][(meta[..., 3] != 0) & rendered]
        # one expression has one type: every captured pixel carries the same code
        gtype = type_by_code(int(codes.min())) if codes.size else inst.plan.declared_type
        raw = None
        if codes.size and gtype is not None:
            n = -(-gtype.components // 4)
            raw = np.concatenate([self._read(fbo, 1 + i, enc.texture_dtype, regions, scene.size)[0]
                                  for i in range(n)], axis=-1)
        frame = decode_frame(meta, raw, enc, gtype, None if regions is None else rendered)
        reported = {path: _read_uniform(prog, _gl_name(inst, path)) for path, b in scene.bindings.items()
                    if b.variable.storage == "uniform" and not b.swept}
        return Inspection(sh.name, inst.plan, gtype, frame, scene, reported, enc, render.describe(r.ctx))

    def _read(self, fbo, attachment, dtype, regions, size):
        """Read a target whole, or just the drawn regions; returns (H, W, 4) and the drawn mask."""
        w, h = size
        if regions is None:
            return render.Renderer.read(fbo, attachment, dtype), np.ones((h, w), bool)
        out = np.zeros((h, w, 4), {"u4": np.uint32, "f4": np.float32}[dtype])
        mask = np.zeros((h, w), bool)
        for reg in regions:
            out[reg.y:reg.y + reg.height, reg.x:reg.x + reg.width] = render.Renderer.read(fbo, attachment, dtype, reg)
            mask[reg.y:reg.y + reg.height, reg.x:reg.x + reg.width] = True
        return out, mask

    def _program(self, sh: Shader, inst: Instrumented):
        vertex = resources.glsl("fullscreen_vert")
        try:
            return self.renderer.program(vertex, inst.source)
        except render.ShaderFailed as e:
            raise self._compile_error(sh, inst, e.failure) from None

    def _compile_error(self, sh: Shader, inst: Instrumented, failure: render.DriverLog) -> Exception:
        """Say whose fault a failed compile is: the user's line, or a probe that cannot be captured.

        Warnings are dropped: instrumented inputs look uninitialised to the compiler.
        """
        errors = [(src, line, msg) for src, line, msg in failure.lines() if msg.startswith("error")]
        log = "\n".join(f"{sh.name}:{line}: {msg}" if src == SOURCE_USER else f"<shaderdbg>: {msg}"
                        for src, line, msg in errors) or failure.log
        user = [(line, msg) for src, line, msg in errors if src == SOURCE_USER]
        probe_lines = {s.line for s in inst.plan.sites}
        blames_probe = bool(errors) and all("_sdbg" in msg or (src == SOURCE_USER and line in probe_lines)
                                            for src, line, msg in errors)
        if user and not blames_probe:
            line, msg = user[0]
            return CompileError(failure.stage, log, sh.name, line, sh.info.line_text(line),
                                first=_tidy(msg.removeprefix("error:").strip()))
        if errors:
            msg = errors[0][2].removeprefix("error:").strip()
            return NotCapturable(f"'{inst.plan.probe.expression}' cannot be captured here: {_tidy(msg)}")
        return CompileError(failure.stage, log, sh.name)


def _tidy(msg: str) -> str:
    return re.sub(r"`?_sdbg_capture'?", "capture", msg)


def _encoding(name) -> Encoding:
    return name if isinstance(name, Encoding) else encoding(name)


def _size(size, sh: Shader) -> tuple[int, int]:
    if size is None:
        return sh.default_scene.size
    if isinstance(size, str):
        return parse_size(size)
    w, h = size
    return parse_size(f"{w}x{h}")


def _regions(at, size) -> list[render.Region] | None:
    if at is None:
        return None
    w, h = size
    out = []
    for p in at:
        x, y = parse_point(p) if isinstance(p, str) else (int(p[0]), int(p[1]))
        if not (0 <= x < w and 0 <= y < h):
            raise UsageError(f"pixel ({x}, {y}) is outside the {w}x{h} frame.")
        out.append(render.Region(x, y, 1, 1))
    return out


def _gl_name(inst: Instrumented, path: str) -> str:
    if path in inst.held:
        return inst.held[path]
    root = re.split(r"[.\[]", path, maxsplit=1)[0]
    return inst.renamed.get(root, root) + path[len(root):]


def _gl_value(value: np.ndarray):
    items = [bool(v) if value.dtype == np.bool_ else v.item() for v in value]
    return items[0] if len(items) == 1 else tuple(items)


def _set_arrays(prog, uniforms: dict) -> None:
    """moderngl names a uniform array `w`, not `w[0]`: gather element values into whole arrays."""
    for name in [n for n in uniforms if re.search(r"\[\d+\]$", n) and prog.get(n, None) is None]:
        base, index = re.match(r"^(.*)\[(\d+)\]$", name).groups()
        member = prog.get(base, None)
        value = uniforms.pop(name)
        if member is None or getattr(member, "array_length", 1) <= int(index):
            continue
        current = list(member.value) if isinstance(member.value, list) else [member.value]
        current[int(index)] = value
        member.value = current


def _read_uniform(prog, name: str):
    member = prog.get(name, None)
    if member is None:
        m = re.match(r"^(.*)\[(\d+)\]$", name)
        member = prog.get(m.group(1), None) if m else None
        if member is None:
            return None
        return member.value[int(m.group(2))]
    return member.value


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
