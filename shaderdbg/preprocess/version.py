"""#version 460 on a driver of GLSL 4.50: compiled as 450 where the shader uses nothing 4.60 added."""

from __future__ import annotations

import re

from ..errors import Unsupported

#: what GLSL 4.60 added to the language (ARB_shader_draw_parameters, ARB_shader_group_vote,
#: ARB_shader_atomic_counter_ops became core)
ONLY_460 = frozenset({
    "gl_BaseVertex", "gl_BaseInstance", "gl_DrawID",
    "anyInvocation", "allInvocations", "allInvocationsEqual",
    "atomicCounterAdd", "atomicCounterSubtract", "atomicCounterMin", "atomicCounterMax", "atomicCounterAnd",
    "atomicCounterOr", "atomicCounterXor", "atomicCounterExchange", "atomicCounterCompSwap",
})

#: the #version line's number
_LINE_RE = re.compile(r"^([ \t]*#[ \t]*version[ \t]+)(\d+)", re.M)

#: the newest GLSL every driver shaderdbg runs on has (Mesa llvmpipe: OpenGL 4.5)
TARGET = 450


def lowered(text: str, identifiers: list[str], name: str, lines: list[str]) -> tuple[str, str | None]:
    """A #version 460 shader as #version 450, when it uses nothing of GLSL 4.60.

    Args:
        text: the compiled text (its #version line as written).
        identifiers: the identifiers it compiles (not those of a branch left out, nor comments).
        name: the shader's name, for messages.
        lines: the user's lines, to show one.

    Returns:
        (the text, a note saying what was done, or None when nothing was).

    Raises:
        Unsupported: the shader uses what only GLSL 4.60 has, at the first such line.
    """
    m = _LINE_RE.search(text)
    if m is None or not TARGET < int(m.group(2)) <= 460:
        return text, None
    written = int(m.group(2))
    used = sorted(ONLY_460.intersection(identifiers))
    if used:
        found = re.search(rf"\b({'|'.join(used)})\b", text)
        line = text.count("\n", 0, found.start()) + 1 if found else 1
        raise Unsupported(f"{name}:{line}: '{found.group(1) if found else used[0]}' is GLSL {written // 100}."
                          f"{written % 100:02d}, newer than the 4.50 this OpenGL compiles; shaderdbg cannot run it.",
                          f"  {line} | {lines[line - 1].strip() if line <= len(lines) else ''}")
    text = text[:m.start(2)] + str(TARGET) + text[m.end(2):]
    return text, (f"{name}: #version {written} compiled as #version {TARGET} (OpenGL 4.5 has GLSL 4.50; "
                  f"the shader uses nothing {written // 100}.{written % 100:02d} added).")
