"""The truth for a variable's value, from plain moderngl: the user's shader as written, with one line added
that writes the variable's bits to the output (nothing of shaderdbg's rewrite, capture or trace runs).

    bits = truth(ctx, source, "y")                       # y as main returns (written before main's last `}`)
    bits = truth(ctx, source, "x", after_line=22)        # x right after line 22 (a block's own x)
    bits = truth(ctx, source, "p", before="return;")     # p just before a `return` (inside braces)

The shader's ``out vec4 NAME;`` becomes a plain global on the same line, so every user line keeps its
number; the value leaves through an RGBA32UI target of 1×1 pixel (GL window pixel (0, 0), where
``gl_FragCoord.xy`` is (0.5, 0.5)).
"""

from __future__ import annotations

import re

import numpy as np

#: the full-screen triangle of the oracle's own vertex stage
_VERTEX = ("#version 330 core\nvoid main() {\n"
           "    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
           "    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n}\n")
_TARGETS: dict = {}                 # id(ctx) -> the oracle's 1x1 RGBA32UI framebuffer
_BITS = {"float": "floatBitsToUint({})", "int": "uint({})", "uint": "({})", "bool": "uint({})"}


def truth(ctx, source: str, expression: str, kind: str = "float", after_line: int | None = None,
          before: str | None = None) -> int:
    """The 32-bit pattern of a scalar `expression` where the shader as written puts it.

    Args:
        ctx: a moderngl context.
        source: the fragment shader (GLSL 3.30+, one ``out vec4`` output, ``main`` last in the file).
        expression: a GLSL scalar expression (a variable, ``v.y``, ``arr[1]``).
        kind: "float", "int", "uint" or "bool": how its bits are taken.
        after_line: write it at the end of this line (1-based); None: before main's closing brace.
        before: write it right before the first occurrence of this text instead.

    Returns:
        The bits, as an int.
    """
    return truths(ctx, source, [(expression, kind)], after_line, before)[0]


def truths(ctx, source: str, expressions: list[tuple[str, str]], after_line: int | None = None,
           before: str | None = None) -> list[int]:
    """``truth`` of several (expression, kind) at one place, three to a draw."""
    out = []
    for i in range(0, len(expressions), 3):
        out += _draw(ctx, source, expressions[i:i + 3], after_line, before)
    return out


def _draw(ctx, source: str, expressions, after_line, before) -> list[int]:
    words = [_BITS[kind].format(e) for e, kind in expressions] + ["0u"] * (3 - len(expressions))
    write = f" _oracle_out = uvec4({', '.join(words)}, 1u); "
    out = re.search(r"(?:layout\s*\([^)]*\)\s*)?\bout\s+vec4\s+(\w+)\s*;", source)
    assert out is not None, "the oracle needs one `out vec4 NAME;`"
    text = (source[:out.start()] + f"vec4 {out.group(1)}; layout(location = 0) out uvec4 _oracle_out;"
            + "\n" * out.group(0).count("\n") + source[out.end():])
    if before is not None:
        at = text.index(before)
        text = text[:at] + write + text[at:]
    elif after_line is not None:
        lines = text.split("\n")
        lines[after_line - 1] += write
        text = "\n".join(lines)
    else:
        at = text.rindex("}")
        text = text[:at] + write + text[at:]
    prog = ctx.program(vertex_shader=_VERTEX, fragment_shader=text)
    if id(ctx) not in _TARGETS:        # kept: a framebuffer released while bound leaves GL without one
        _TARGETS[id(ctx)] = ctx.framebuffer(color_attachments=[ctx.texture((1, 1), 4, dtype="u4")])
    fbo = _TARGETS[id(ctx)]
    try:
        fbo.use()
        vao = ctx.vertex_array(prog, [])
        vao.render(vertices=3)
        word = np.frombuffer(fbo.read(components=4, dtype="u4"), np.uint32)
        vao.release()
    finally:
        prog.release()
    assert word[3] == 1, "the oracle's write did not run"
    return [int(w) for w in word[:len(expressions)]]
