"""The truth a test compares shaderdbg with: plain moderngl compiling the shader as written, with one
write added that sends a variable's value to the output, and the pixel read back.

    value(source, "w")                                  # w as main returns: float32 × 4 (before main's last `}`)
    value(source, "x", version="450")                   # compiled as #version 450 instead of the one written
    bits(source, [("y", "float"), ("i", "int")])        # their 32-bit patterns, as ints
    bits(source, [("x", "float")], after_line=24)       # x right after line 24 (a block's own x)
    bits(source, [("p", "float")], before="return;")    # p just before each `return;` (inside braces)

Nothing of shaderdbg's parse, instrumentation or preprocessor runs: the driver preprocesses and
compiles the original text. The only edits are textual, made where the driver reads them, and keep
every user line on its number (``--line``, ``__LINE__`` and ``after_line`` mean the user's lines): the
shader's ``out vec4 NAME;`` becomes a plain global on its own line, followed there by the oracle's
RGBA32UI output, a "the write ran" flag and the packing helpers; the write goes at the place asked
(default: before the shader's last closing brace, so its last function must be ``main``, as written
or through a macro). A write the preprocessor left out is an assertion, never a value; one compiled
but not reached (an early return before it) is not caught — GL leaves an output not written undefined,
and the compiler may fold it into the write — so place it where the pixel runs. The value leaves
through a 1×1 target (GL window pixel (0, 0), where ``gl_FragCoord.xy`` is (0.5, 0.5)), drawn on the
process's one context.
"""

from __future__ import annotations

import functools
import re

import numpy as np

from shaderdbg import render

#: the fragment output the user's shader writes (the first one declared)
_OUT_RE = re.compile(r"(?:layout\s*\([^)]*\)\s*)?\bout\s+(?:(?:highp|mediump|lowp)\s+)?vec4\s+(\w+)\s*;")
_VERSION_RE = re.compile(r"#[ \t]*version[^\n]*")

#: a value of any scalar or vector type as the vec4 written out (its components first, zeros after)
_PACK = " ".join(
    f"vec4 _oracle_pack({t} _oracle_v) {{ return vec4({body}); }}"
    for t, body in [("float", "_oracle_v, 0.0, 0.0, 0.0"), ("vec2", "_oracle_v, 0.0, 0.0"),
                    ("vec3", "_oracle_v, 0.0"), ("vec4", "_oracle_v"),
                    ("int", "float(_oracle_v), 0.0, 0.0, 0.0"), ("ivec2", "vec2(_oracle_v), 0.0, 0.0"),
                    ("ivec3", "vec3(_oracle_v), 0.0"), ("ivec4", "vec4(_oracle_v)"),
                    ("uint", "float(_oracle_v), 0.0, 0.0, 0.0"), ("bool", "float(_oracle_v), 0.0, 0.0, 0.0")])
#: how a scalar's 32 bits are taken, by its kind
_BITS = {"float": "floatBitsToUint({})", "int": "uint({})", "uint": "({})", "bool": "uint({})"}

_VERTEX = """#version 330 core
void main() { highp vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
              gl_Position = vec4(p, 0.0, 1.0); }
"""


def value(source: str, expression: str, *, after_line: int | None = None, before: str | None = None,
          version: str | None = None) -> np.ndarray:
    """The value `expression` has where the driver runs `source` as written, as float32.

    Args:
        source: a fragment shader (GLSL 3.30+ or ES 3.00) with one ``out vec4`` output; constants or
            ``gl_FragCoord`` only (no inputs, uniforms left at 0).
        expression: a variable or GLSL expression of any scalar or vector type, in scope where it is written.
        after_line: write it at the end of this line (1-based); None: before main's closing brace.
        before: write it right before each occurrence of this text instead (where the shader has
            the text in branches of an ``#if``, the one the driver compiles is the one that runs).
        version: a ``#version`` to compile with instead of the one written (the truth of a shader
            this driver's GLSL is too old for, where the newer version changes nothing it uses).

    Returns:
        float32 array of 4: the value's components, zeros after (an int or bool as a float).
    """
    write = f"floatBitsToUint(_oracle_pack({expression}))"
    return _draw(source, write, after_line, before, version).view(np.float32)


def bits(source: str, expressions: list[tuple[str, str]], *, after_line: int | None = None,
         before: str | None = None, version: str | None = None) -> list[int]:
    """The 32-bit patterns of scalar expressions where the driver runs `source` as written.

    Args:
        source: as for ``value``.
        expressions: (a GLSL scalar expression — a variable, ``v.y``, ``arr[1]`` —, its kind: "float",
            "int", "uint" or "bool", how its bits are taken); all written at one place, four to a draw.
        after_line, before, version: as for ``value``.

    Returns:
        Each expression's bits, as an int, in order.
    """
    out = []
    for i in range(0, len(expressions), 4):
        words = [_BITS[kind].format(e) for e, kind in expressions[i:i + 4]]
        write = f"uvec4({', '.join(words + ['0u'] * (4 - len(words)))})"
        out += [int(w) for w in _draw(source, write, after_line, before, version)[:len(words)]]
    return out


def _draw(source: str, write: str, after_line: int | None, before: str | None, version: str | None) -> np.ndarray:
    """Render `source` with ``_oracle_out = write`` at the place asked; the pixel's four words."""
    text = source if version is None else _VERSION_RE.sub(f"#version {version}", source, count=1)
    out = _OUT_RE.search(text)
    assert out is not None, "the oracle needs one `out vec4 NAME;` to replace"
    text = (text[:out.start()] + f"vec4 {out.group(1)}; layout(location = 0) out highp uvec4 _oracle_out; "
            f"layout(location = 1) out highp uint _oracle_ran; {_PACK}" + "\n" * out.group(0).count("\n")
            + text[out.end():])
    statement = f" _oracle_out = {write}; _oracle_ran = 1u; "
    if before is not None:
        text = text.replace(before, statement + before)
    elif after_line is not None:
        lines = text.split("\n")
        lines[after_line - 1] += statement
        text = "\n".join(lines)
    else:
        at = text.rindex("}")
        text = text[:at] + statement + text[at:]
    ctx = render.context()
    written = re.match(r"\s*#[ \t]*version[ \t]+(\d+[ \t]*\w*)", text)
    vertex = _VERTEX.replace("330 core", written.group(1) if written else "330 core")
    prog = ctx.program(vertex_shader=vertex, fragment_shader=text)
    vao = ctx.vertex_array(prog, [])
    bound, fbo = ctx.fbo, _target(ctx)
    try:
        fbo.use()
        fbo.color_attachments[1].write(bytes(4))      # no flag left from the last draw
        vao.render(vertices=3)
        word = np.frombuffer(fbo.read(components=4, dtype="u4"), np.uint32).copy()
        ran = np.frombuffer(fbo.read(components=1, dtype="u4", attachment=1), np.uint32)[0]
    finally:
        if bound is not None:      # the framebuffer shaderdbg's renderer had bound, bound again
            bound.use()
        vao.release(), prog.release()
    assert ran == 1, "the oracle's write did not run"
    return word


@functools.cache
def _target(ctx):
    """One 1×1 RGBA32UI + R32UI target for the process (kept: a deleted one must never be the one bound)."""
    return ctx.framebuffer(color_attachments=[ctx.texture((1, 1), 4, dtype="u4"), ctx.texture((1, 1), 1, dtype="u4")])
