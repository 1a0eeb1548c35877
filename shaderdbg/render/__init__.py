"""The only module that talks to moderngl: one headless context, cached programs and targets, draw, readback."""

from __future__ import annotations

import collections
import contextlib
import os
import re
import time
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadValue, NoContext

RENDERERS = ("llvmpipe", "softpipe")
RENDERER_ENV = "SHADERDBG_RENDERER"

_context = None
_context_renderer: str | None = None
def context_made() -> bool:
    """Whether the process's context exists (Mesa reads its environment once, when it is made)."""
    return _context is not None


def context(renderer: str | None = None):
    """The process's one headless OpenGL context, made on first use (EGL, no display).

    This is the only place a GL context is created.

    Args:
        renderer: "llvmpipe" or "softpipe" (Mesa's software rasterizers), or None for
            $SHADERDBG_RENDERER, else whatever EGL gives (the GPU's driver where there is one).

    Raises:
        NoContext: EGL or a driver is missing, or a different renderer was asked for
            after the context was made.
    """
    global _context, _context_renderer
    renderer = renderer or os.environ.get(RENDERER_ENV) or None
    if renderer is not None and renderer not in RENDERERS:
        raise BadValue(f"unknown renderer '{renderer}' (known: {', '.join(RENDERERS)}).")
    if _context is not None:
        if renderer is not None and renderer != _context_renderer:
            raise NoContext(f"this process already renders with {_context_renderer or 'the default driver'}; "
                            f"a second renderer needs a new process.")
        return _context
    if renderer is not None:
        # Mesa reads the driver choice when EGL initialises, so it must be set first
        os.environ["GALLIUM_DRIVER"] = renderer
    try:
        import moderngl  # moderngl only once GL is needed
        ctx = moderngl.create_context(standalone=True, backend="egl", require=330)
    except Exception as e:  # moderngl raises plain Exceptions for missing libraries
        raise NoContext(f"{type(e).__name__}: {e}") from None
    _context, _context_renderer = ctx, renderer or _detect(ctx)
    return ctx


def _detect(ctx) -> str | None:
    name = ctx.info.get("GL_RENDERER", "")
    return next((r for r in RENDERERS if r in name), None)


def describe(ctx) -> str:
    """'llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6'."""
    return f"{ctx.info.get('GL_RENDERER', '?')}, OpenGL {ctx.info.get('GL_VERSION', '?')}"


@dataclass
class DriverLog:
    """A compile or link failure, as the driver said it."""

    stage: str
    log: str

    def lines(self) -> list[tuple[int, int, str]]:
        """(source string, line, message) for each located message (Mesa: ``0:12(5): error: ...``)."""
        found = []
        for m in re.finditer(r"^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$", self.log, re.M):
            found.append((int(m.group(1)), int(m.group(2)), m.group(4)))
        return found


class ShaderFailed(Exception):
    """The driver refused a shader; carries its log for the caller to map to the user's lines."""

    def __init__(self, failure: DriverLog):
        super().__init__(failure.log)
        self.failure = failure


@dataclass(frozen=True)
class Region:
    """A rectangle of pixels in GL window coordinates (origin bottom-left)."""

    x: int
    y: int
    width: int
    height: int


@dataclass
class Clock:
    """Where a Renderer's GL time went, in seconds, while it was given this clock (``Renderer.clock``).

    On llvmpipe a program is compiled to machine code at its first draw, so that draw counts
    as compiling (``jit``), not drawing. Draws end with ``ctx.finish()`` so that the
    rasterizing is charged to the draw, not to the readback.
    """

    link: float = 0.0
    jit: float = 0.0
    draw: float = 0.0
    readback: float = 0.0
    programs: int = 0
    fresh: set = field(default_factory=set, repr=False)     # programs linked, not drawn yet


class Renderer:
    """Draws full-screen passes into float/integer targets and reads them back.

    Programs are cached by source (least recently used ones released past
    ``max_programs``), framebuffers by (size, layout), input textures by shape.
    """

    def __init__(self, ctx, max_programs: int = 64):
        self.ctx = ctx
        self.max_programs = max_programs
        self._programs: collections.OrderedDict = collections.OrderedDict()
        self._framebuffers: dict = {}
        self._textures: dict = {}
        self._vaos: dict = {}
        self._buffers: dict = {}
        self._reads_vertex_id: set[int] = set()      # programs whose vertex stage reads gl_VertexID
        self.compiles = 0
        self.clock: Clock | None = None

    def program(self, vertex: str, fragment: str | None, varyings: tuple[str, ...] = ()):
        """A linked program for these sources (cached). Without a fragment shader, `varyings`
        are captured by transform feedback.

        Raises:
            ShaderFailed: compile or link error, with the driver's log.
        """
        key = (vertex, fragment, varyings)
        prog = self._programs.get(key)
        if prog is not None:
            self._programs.move_to_end(key)
            return prog
        import moderngl  # moderngl only once GL is needed
        start = time.perf_counter()
        try:
            prog = self.ctx.program(vertex_shader=vertex, fragment_shader=fragment, varyings=varyings)
        except moderngl.Error as e:
            raise ShaderFailed(_failure(str(e))) from None
        finally:
            if self.clock is not None:
                self.clock.link += time.perf_counter() - start
        self.compiles += 1
        if self.clock is not None:
            self.clock.programs += 1
            self.clock.fresh.add(id(prog))
        self._programs[key] = prog
        if "gl_VertexID" in vertex:
            self._reads_vertex_id.add(id(prog))
        while len(self._programs) > self.max_programs:
            self._release(self._programs.popitem(last=False)[1])
        return prog

    def forget_programs(self) -> None:
        """Release every cached program, so that the next draw of each compiles and links again
        (``shaderdbg bench`` times inspections with the compile in)."""
        while self._programs:
            self._release(self._programs.popitem()[1])

    def _release(self, prog) -> None:
        self._reads_vertex_id.discard(id(prog))
        vao = self._vaos.pop(id(prog), None)
        if vao is not None:
            vao.release()
        prog.release()

    def framebuffer(self, size: tuple[int, int], layout: tuple[str, ...], depth: bool = False):
        """A framebuffer of RGBA targets of the given dtypes (``"u4"``, ``"f4"``), reused by (size, layout).

        Args:
            depth: with a depth buffer (mesh scenes, where triangles may overlap).
        """
        key = (size, layout, depth)
        fbo = self._framebuffers.get(key)
        if fbo is None:
            attachments = [self.ctx.texture(size, 4, dtype=d) for d in layout]
            depth_buffer = self.ctx.depth_renderbuffer(size) if depth else None
            fbo = self.ctx.framebuffer(color_attachments=attachments, depth_attachment=depth_buffer)
            self._framebuffers[key] = fbo
        return fbo

    def input_texture(self, slot: str, data: np.ndarray):
        """A texture holding `data` (H, W, C) exactly: float32, int32 or uint32 texels, nearest."""
        h, w, c = data.shape
        dtype = {"f": "f4", "i": "i4", "u": "u4"}[data.dtype.kind if data.dtype.kind != "b" else "u"]
        key = (slot, w, h, c, dtype)
        tex = self._textures.get(key)
        if tex is None:
            tex = self.ctx.texture((w, h), c, dtype=dtype)
            tex.filter = (self.ctx.NEAREST, self.ctx.NEAREST)
            self._textures[key] = tex
        tex.write(np.ascontiguousarray(data.astype(_NUMPY[dtype])).tobytes())
        return tex

    def default_texture(self, sampler: str):
        """A 1x1 texture for a sampler of any kind but sampler2D: opaque white (float kinds), zeros
        (integer kinds), depth 1.0 with comparison on (shadow kinds); None for kinds with no
        moderngl texture (1D, buffers): those stay unbound and read GL's incomplete-texture value."""
        key = ("default", sampler)
        if key in self._textures:
            return self._textures[key]
        white = bytes([255] * 4)
        ctx, tex = self.ctx, None
        if sampler in ("sampler2DShadow", "sampler2DArrayShadow", "samplerCubeShadow"):
            if sampler == "sampler2DShadow":
                tex = ctx.depth_texture((1, 1), np.ones(1, np.float32).tobytes())
                tex.compare_func = "<="
        elif sampler.startswith(("isampler", "usampler")):
            if sampler[1:] == "sampler2D":
                tex = ctx.texture((1, 1), 4, np.zeros(4, np.int32).tobytes(), dtype=sampler[0] + "4")
        elif sampler == "sampler3D":
            tex = ctx.texture3d((1, 1, 1), 4, white)
        elif sampler == "samplerCube":
            tex = ctx.texture_cube((1, 1), 4, white * 6)
        elif sampler == "sampler2DArray":
            tex = ctx.texture_array((1, 1, 1), 4, white)
        self._textures[key] = tex
        return tex

    def image_texture(self, key, pixels: np.ndarray):
        """A texture from an RGBA image (H, W, 4), row 0 at the bottom (GL's order), linear filtering:
        RGBA8 from uint8 pixels, RGBA16 from uint16 ones. Raises BadValue past GL_MAX_TEXTURE_SIZE."""
        tex = self._textures.get(("image", key))
        if tex is None:
            (h, w, _), limit = pixels.shape, int(self.ctx.info.get("GL_MAX_TEXTURE_SIZE", 16384))
            if w > limit or h > limit:
                raise BadValue(f"a {w}x{h} texture is larger than the driver holds ({limit}x{limit}).")
            dtype, kind = (np.uint16, "nu2") if pixels.dtype == np.uint16 else (np.uint8, "f1")
            tex = self.ctx.texture((w, h), 4, np.ascontiguousarray(pixels, dtype=dtype).tobytes(), dtype=kind)
            tex.filter = (self.ctx.LINEAR, self.ctx.LINEAR)
            self._textures[("image", key)] = tex
        return tex

    def draw(self, prog, fbo, uniforms: dict, textures: dict, regions: list[Region] | None) -> None:
        """Draw one full-screen triangle into `fbo` (only `regions`, when given).

        Args:
            prog: from ``program``.
            fbo: from ``framebuffer``.
            uniforms: GL name -> value (a number, or a flat tuple for vectors and matrices).
            textures: sampler uniform name -> texture.
            regions: rectangles to rasterize; None draws the whole frame.
        """
        with self._drawing(prog):
            self._draw(prog, fbo, uniforms, textures, regions)

    def _draw(self, prog, fbo, uniforms: dict, textures: dict, regions: list[Region] | None) -> None:
        self._bind(prog, _with_height(uniforms, fbo), textures)
        vao = self._vaos.get(id(prog))
        if vao is None:
            vao = self.ctx.vertex_array(prog, [])
            self._vaos[id(prog)] = vao
        fbo.use()
        self.ctx.disable(self.ctx.BLEND | self.ctx.DEPTH_TEST | self.ctx.CULL_FACE)
        if regions is None:
            self.ctx.scissor = None
            vao.render(mode=self.ctx.TRIANGLES, vertices=3)
        else:
            for r in regions:
                self.ctx.scissor = (r.x, r.y, r.width, r.height)
                vao.render(mode=self.ctx.TRIANGLES, vertices=3)
            self.ctx.scissor = None

    def draw_mesh(self, prog, fbo, uniforms: dict, textures: dict, attributes: dict[str, np.ndarray],
                  indices: np.ndarray) -> None:
        """Clear `fbo` (all zeros: "no fragment") and draw the triangles with depth testing (LEQUAL).

        The triangles are drawn unindexed (each its own three vertices, in order: the same fragments, the
        same provoking vertex) unless the vertex stage reads gl_VertexID: softpipe (Mesa 22.3) gives some
        rows of an indexed draw another triangle's ``flat`` value, differently in each process.

        Args:
            attributes: vertex attribute name -> (N, C) float32/int32/uint32 array; names the
                compiler dropped are skipped.
            indices: (M, 3) triangle indices.
        """
        with self._drawing(prog):
            self._bind(prog, _with_height(uniforms, fbo), textures)
            if id(prog) not in self._reads_vertex_id:
                corners = np.asarray(indices).reshape(-1)
                attributes, indices = {name: data[corners] for name, data in attributes.items()}, None
            vao = self._mesh_vao(prog, attributes, indices)
            fbo.use()
            fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            self.ctx.disable(self.ctx.BLEND | self.ctx.CULL_FACE)
            self.ctx.enable(self.ctx.DEPTH_TEST)
            self.ctx.depth_func = "<="      # LEQUAL, as an application draws a skybox (depth exactly 1.0)
            self.ctx.scissor = None
            try:
                vao.render(mode=self.ctx.TRIANGLES)
            finally:
                self.ctx.disable(self.ctx.DEPTH_TEST)
                vao.release()

    def transform(self, prog, uniforms: dict, attributes: dict[str, np.ndarray], count: int,
                  outputs: int) -> np.ndarray:
        """Run a vertex program once per vertex with transform feedback (no rasterization).

        Args:
            prog: a program made with ``program(vertex, None, varyings)``.
            attributes: as for ``draw_mesh``.
            count: number of vertices.
            outputs: uvec4 varyings captured per vertex.

        Returns:
            (count, outputs * 4) uint32.
        """
        out = self._buffer("feedback", count * outputs * 16)
        with self.vertex_pass(prog, uniforms, attributes) as vao:
            vao.transform(out, mode=self.ctx.POINTS, vertices=count)
        return np.frombuffer(out.read(size=count * outputs * 16), np.uint32).reshape(count, outputs * 4)

    @contextlib.contextmanager
    def vertex_pass(self, prog, uniforms: dict, attributes: dict[str, np.ndarray]):
        """A vertex program's uniforms and mesh bound for a pass that rasterizes nothing; yields the VAO."""
        with self._drawing(prog):
            self._bind(prog, uniforms, {})
            vao = self._mesh_vao(prog, attributes, None)
            # a surfaceless EGL context has no default framebuffer, and Mesa skips draws
            # (transform feedback too) while the bound one is incomplete
            self.framebuffer((1, 1), ("u4",)).use()
            try:
                yield vao
            finally:
                vao.release()

    @contextlib.contextmanager
    def _drawing(self, prog):
        """Charge a draw to the clock, if there is one: its first draw to ``jit``, the rest to ``draw``."""
        if self.clock is None:
            yield
            return
        start = time.perf_counter()
        yield
        self.ctx.finish()
        spent = time.perf_counter() - start
        if id(prog) in self.clock.fresh:
            self.clock.fresh.discard(id(prog))
            self.clock.jit += spent
        else:
            self.clock.draw += spent

    def _bind(self, prog, uniforms: dict, textures: dict) -> None:
        for name, value in uniforms.items():
            member = prog.get(name, None)
            if member is not None:
                member.value = value
        for unit, (name, tex) in enumerate(textures.items()):
            member = prog.get(name, None)
            if member is not None:
                # an array of samplers: every element reads this texture
                length = getattr(member, "array_length", 1)
                member.value = [unit] * length if length > 1 else unit
                tex.use(location=unit)

    def _mesh_vao(self, prog, attributes: dict[str, np.ndarray], indices):
        content = []
        for name, data in attributes.items():
            if prog.get(name, None) is None:
                continue  # declared but unused: the compiler dropped it
            data = np.ascontiguousarray(data)
            kind = {"f": "f", "i": "i", "u": "u"}[data.dtype.kind]
            content.append((self._buffer(f"attr:{name}", data.nbytes, data), f"{data.shape[1]}{kind}", name))
        ibo = None
        if indices is not None:
            ibo = self._buffer("indices", indices.nbytes, np.ascontiguousarray(indices, np.uint32))
        return self.ctx.vertex_array(prog, content, index_buffer=ibo, index_element_size=4)

    def _buffer(self, slot: str, nbytes: int, data: np.ndarray | None = None):
        """A GL buffer for `slot`, reused while its size fits; filled with `data` when given."""
        buf = self._buffers.get(slot)
        if buf is None or buf.size != nbytes:
            if buf is not None:
                buf.release()
            buf = self.ctx.buffer(reserve=max(nbytes, 4))
            self._buffers[slot] = buf
        if data is not None:
            buf.write(data.tobytes())
        return buf

    def read(self, fbo, attachment: int, dtype: str, region: Region | None = None) -> np.ndarray:
        """Read one RGBA target back as an (H, W, 4) array (row 0 at the bottom)."""
        start = time.perf_counter()
        try:
            return self._read(fbo, attachment, dtype, region)
        finally:
            if self.clock is not None:
                self.clock.readback += time.perf_counter() - start

    @staticmethod
    def _read(fbo, attachment: int, dtype: str, region: Region | None) -> np.ndarray:
        w, h = fbo.size
        viewport = (region.x, region.y, region.width, region.height) if region else (0, 0, w, h)
        data = fbo.read(viewport=viewport, components=4, attachment=attachment, dtype=dtype)
        return np.frombuffer(data, dtype=_NUMPY[dtype]).reshape(viewport[3], viewport[2], 4)


def _with_height(uniforms: dict, fbo) -> dict:
    """The uniforms and the target's height, which a shader whose gl_FragCoord counts from the top
    needs to find its pixel (``glsl/frag_coord.glsl``)."""
    return {**uniforms, "_sdbg_frame_height": float(fbo.size[1])}


def gl_value(value: np.ndarray):
    """A held value as moderngl sets it: a number (or bool), or a flat tuple for vectors and matrices."""
    items = [bool(v) if value.dtype == np.bool_ else v.item() for v in value]
    return items[0] if len(items) == 1 else tuple(items)


def set_array_elements(prog, uniforms: dict) -> None:
    """Set the uniform-array elements among `uniforms` (removing them from it).

    moderngl names a uniform array `w`, not `w[0]`: element values are gathered into whole arrays.
    """
    for name in [n for n in uniforms if re.search(r"\[\d+\]$", n) and prog.get(n, None) is None]:
        base, index = re.match(r"^(.*)\[(\d+)\]$", name).groups()
        member = prog.get(base, None)
        value = uniforms.pop(name)
        if member is None or getattr(member, "array_length", 1) <= int(index):
            continue
        if member.array_length == 1:     # moderngl takes (and gives) a one-element array as its element
            member.value = value
            continue
        current = list(member.value) if isinstance(member.value, list) else [member.value]
        current[int(index)] = value
        member.value = current


def uniform_value(prog, name: str):
    """The value GL reports for a uniform (or an array element) after setting; None where optimised out."""
    member = prog.get(name, None)
    if member is None:
        m = re.match(r"^(.*)\[(\d+)\]$", name)
        member = prog.get(m.group(1), None) if m else None
        if member is None:
            return None
        length, index = getattr(member, "array_length", 1), int(m.group(2))
        if index >= length:
            return None     # the compiler kept the array only up to the elements it reads
        # moderngl gives a one-element array as its element
        return member.value if length == 1 else member.value[index]
    return member.value


#: numpy dtype of each moderngl texel dtype ("f1" is 8-bit UNORM, read back as its bytes)
NUMPY_DTYPES = _NUMPY = {"f4": np.float32, "u4": np.uint32, "i4": np.int32,
                         "f2": np.float16, "f1": np.uint8, "u2": np.uint16}


def _failure(message: str) -> DriverLog:
    """Split moderngl's error text into the failing stage and the driver log."""
    lower = message.lower()
    stage = next((n for n in ("vertex", "fragment") if f"{n}_shader" in lower), "link")
    body = re.sub(r"^.*?(vertex|fragment)_shader\s*=+\s*", "", message, flags=re.S | re.I)
    return DriverLog(stage, body.strip())
