"""Drawing a traced program and reading its log back: a storage buffer (GL 4.3), or the colour targets
window by window where there is none (``glsl/trace.glsl``). Functions of a ``Renderer``."""

from __future__ import annotations

import time

import numpy as np

from . import Region


def has_storage(r) -> bool:
    """Whether fragment shaders can write storage buffers here (GL 4.3; llvmpipe yes, softpipe no)."""
    return r.ctx.version_code >= 430


def trace(r, prog, size: tuple[int, int], uniforms: dict, textures: dict, rect: Region,
          capacity: int, mesh: tuple[dict, np.ndarray] | None = None) -> np.ndarray:
    """Draw a traced program over `rect`, its log in a storage buffer (``glsl/trace.glsl``).

    Args:
        size: the frame; rect: the traced pixels (only they are rasterized, but on a mesh).
        capacity: words per pixel, the header's three included.
        mesh: (attributes, indices) to draw with the user's vertex stage and the depth test;
            None: the full-screen triangle.

    Returns:
        (rect pixels, capacity) uint32, row-major from the rect's bottom-left pixel; each row
        is one pixel's header and log (only the kept words are read for a single pixel).
    """
    buf = _trace_buffer(r, rect.width * rect.height, capacity, clear=mesh is not None)
    uniforms = {**uniforms, "_sdbg_rect": (rect.x, rect.y, rect.width, rect.height),
                "_sdbg_capacity": capacity}
    if mesh is None:
        with r._drawing(prog):
            r._draw(prog, r.framebuffer(size, ("f1",)), uniforms, textures, [rect])
    else:
        r.draw_mesh(prog, r.framebuffer(size, ("f1",), depth=True), uniforms, textures, *mesh)
    return _trace_read(r, buf, rect.width * rect.height, capacity)


def trace_vertices(r, prog, uniforms: dict, attributes: dict[str, np.ndarray], count: int,
                   first: int, n: int, capacity: int) -> np.ndarray:
    """Run a traced vertex program once per vertex (no rasterizing): the log of vertices
    ``first .. first + n - 1``, one row each, as ``trace`` gives pixels'."""
    buf = _trace_buffer(r, n, capacity, clear=True)
    with r.vertex_pass(prog, {**uniforms, "_sdbg_rect": (first, 0, n, 1), "_sdbg_capacity": capacity},
                       attributes) as vao:
        r.ctx.enable(r.ctx.RASTERIZER_DISCARD)
        try:
            vao.render(mode=r.ctx.POINTS, vertices=count)
        finally:
            r.ctx.disable(r.ctx.RASTERIZER_DISCARD)
    return _trace_read(r, buf, n, capacity)


def _trace_buffer(r, regions: int, capacity: int, clear: bool):
    buf = r._buffer("trace", regions * capacity * 4)
    if clear:            # a region no invocation writes must read as an empty log
        buf.clear()
    buf.bind_to_storage_buffer(binding=0)
    return buf


def _trace_read(r, buf, regions: int, capacity: int) -> np.ndarray:
    r.ctx.memory_barrier()       # without it the map can return the buffer as it was before
    start = time.perf_counter()
    try:
        if regions == 1:
            kept = int(np.frombuffer(buf.read(size=4), np.uint32)[0])
            words = min(3 + kept, capacity)
            out = np.zeros((1, capacity), np.uint32)
            out[0, :words] = np.frombuffer(buf.read(size=4 * words), np.uint32)
            return out
        return np.frombuffer(buf.read(), np.uint32).reshape(regions, capacity)
    finally:
        if r.clock is not None:
            r.clock.readback += time.perf_counter() - start


def trace_windows(r, prog, size: tuple[int, int], uniforms: dict, textures: dict, rect: Region,
                  capacity: int) -> np.ndarray:
    """As ``trace``, without storage buffers: the log leaves through the 8 colour targets,
    29 words a draw after the 3 header words, as many draws as the longest log needs."""
    fbo = r.framebuffer(size, ("u4",) * 8)
    uniforms = {**uniforms, "_sdbg_capacity": capacity}

    def window(k: int) -> np.ndarray:
        with r._drawing(prog):
            r._draw(prog, fbo, {**uniforms, "_sdbg_window": k}, textures, [rect])
        return np.concatenate([r.read(fbo, t, "u4", rect) for t in range(8)], axis=-1).reshape(-1, 32)

    first = window(0)
    kept = int(first[:, 0].max(initial=0))
    count = max(1, -(-kept // 29))
    out = np.zeros((first.shape[0], 3 + 29 * count), np.uint32)
    out[:, :3], out[:, 3:32] = first[:, :3], first[:, 3:]
    for k in range(1, count):
        out[:, 3 + 29 * k:3 + 29 * (k + 1)] = window(k)[:, 3:]
    return out
