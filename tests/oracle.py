"""The truth a test compares shaderdbg with: plain moderngl compiling the shader as written, with one
variable or expression written to the output at the end of ``main``, and the pixel read back.

Nothing of shaderdbg's parse, instrumentation or preprocessor is used: the driver preprocesses and
compiles the original text. The only edits are textual and made where the driver will read them:
helper functions after the ``#version``/``#extension``/``precision`` lines, and one assignment before the shader's
last closing brace (so the shader's last function must be ``main``, as written or through a macro,
and must not return early).
"""

from __future__ import annotations

import functools
import re

import numpy as np

from shaderdbg import render

#: fragment outputs in a core shader (the first one written is the pixel read back)
_OUT_RE = re.compile(r"^\s*(?:layout\s*\([^)]*\)\s*)?out\s+(?:(?:highp|mediump|lowp)\s+)?vec4\s+(\w+)\s*;", re.M)
_HEAD_RE = re.compile(r"\A(?:[ \t]*(?:#[ \t]*(?:version|extension)[^\n]*|precision[^\n]*)?\n)*")

#: a value of any scalar or vector type as the vec4 written out (its components first, zeros after)
_PACK = "\n".join(
    f"vec4 _oracle_pack({t} v) {{ return vec4({body}); }}"
    for t, body in [("float", "v, 0.0, 0.0, 0.0"), ("vec2", "v, 0.0, 0.0"), ("vec3", "v, 0.0"), ("vec4", "v"),
                    ("int", "float(v), 0.0, 0.0, 0.0"), ("ivec2", "vec2(v), 0.0, 0.0"),
                    ("ivec3", "vec3(v), 0.0"), ("ivec4", "vec4(v)"), ("uint", "float(v), 0.0, 0.0, 0.0"),
                    ("bool", "float(v), 0.0, 0.0, 0.0")])

_VERTEX = """#version 330 core
void main() { highp vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
              gl_Position = vec4(p, 0.0, 1.0); }
"""


def truth(source: str, expression: str, version: str | None = None) -> np.ndarray:
    """The value `expression` has at the end of ``main`` when the driver runs `source` as written.

    Args:
        source: a fragment shader with an ``out vec4`` (its last function ``main``); constants only
            (no inputs, uniforms left at 0).
        expression: a variable or GLSL expression in scope at the end of ``main``.
        version: a ``#version`` to compile with instead of the one written (the truth of a shader
            this driver's GLSL is too old for, where the newer version changes nothing it uses).

    Returns:
        float32 array of 4: the value's components, zeros after (an int or bool as a float).
    """
    text = source
    if version is not None:
        text = re.sub(r"#[ \t]*version[^\n]*", f"#version {version}", text, count=1)
    out = _OUT_RE.search(text)
    assert out is not None, "the oracle needs an 'out vec4' to write"
    head = _HEAD_RE.match(text).end()
    end = text.rindex("}")
    text = (text[:head] + _PACK + "\n" + text[head:end]
            + f"\n{out.group(1)} = _oracle_pack({expression});\n" + text[end:])
    ctx = render.context()
    written = re.match(r"\s*#[ \t]*version[ \t]+(\d+[ \t]*\w*)", text)
    vertex = _VERTEX.replace("330 core", written.group(1) if written else "330 core")
    prog = ctx.program(vertex_shader=vertex, fragment_shader=text)
    vao = ctx.vertex_array(prog, [])
    bound, fbo = ctx.fbo, _target(ctx)
    try:
        fbo.use()
        vao.render(vertices=3)
        return np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).copy()
    finally:
        if bound is not None:      # the framebuffer shaderdbg's renderer had bound, bound again
            bound.use()
        vao.release(), prog.release()


@functools.cache
def _target(ctx):
    """One 1×1 RGBA32F target for the process (kept: a deleted one must never be the one bound)."""
    return ctx.simple_framebuffer((1, 1), components=4, dtype="f4")
