"""The GLSL preprocessor run before the parse: what the compiler sees (macros expanded, the branches of
#if that are compiled), on the user's own lines, with a map back to the user's columns.

Line N of the compiled text is always the user's line N: a macro's replacement stands on the line of
the macro's name, a directive's line and the lines of a branch left out are empty, a line no macro
touched is the user's line as written. So every line a later stage reports is the user's own, and
``LineMap.position`` gives the user's column of any place on a line a macro changed.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field

from ..errors import CompileError
from . import cpp, version
from .linemap import LineMap, Segment, lay_out, lexed_lines

__all__ = ["preprocess", "Preprocessed", "LineMap", "Segment", "BOM"]

#: what only the preprocessor can change: a directive other than those handed to the driver, or a
#: predefined macro's name (a shader with neither is compiled as written, without a preprocessing run)
_NEEDS_RUN = re.compile(r"^[ \t]*#[ \t]*(?!(?:version|extension|pragma)\b)|\b(?:__LINE__|__FILE__|__VERSION__|GL_ES"
                        r"|GL_core_profile|GL_compatibility_profile|GL_FRAGMENT_PRECISION_HIGH|HW_PERFORMANCE)\b", re.M)

#: a UTF-8 byte-order mark as Python reads it: before #version it would hide it from the driver
BOM = "\ufeff"


@dataclass
class Preprocessed:
    """A shader preprocessed.

    Attributes:
        text: what is compiled and instrumented (line N is the user's line N).
        user: the user's text, without a byte-order mark.
        map: the user's columns on the lines a macro changed.
        notes: what was done that the user should know (a #version lowered), one line each.
        undecided: the extension macros a conditional asks about that ``extensions`` did not
            decide (its #if is left for the driver: both branches are in ``text``).
    """

    text: str
    user: str
    map: LineMap = field(default_factory=LineMap)
    notes: list[str] = field(default_factory=list)
    undecided: list[str] = field(default_factory=list)

    @property
    def changed(self) -> bool:
        """Whether the compiled text differs from the user's."""
        return self.text != self.user


@functools.lru_cache(maxsize=64)
def preprocess(source: str, name: str = "<shader>", stage: str = "fragment",
               extensions: tuple[tuple[str, bool], ...] = ()) -> Preprocessed:
    """Run the GLSL preprocessor over a shader, keeping the user's lines.

    Object- and function-like macros are expanded, ``#if/#ifdef/#ifndef/#elif/#else/#endif`` (with
    ``defined``) decided, ``#define/#undef/#line`` applied and removed; ``__LINE__``, ``__FILE__``,
    ``__VERSION__``, ``GL_ES`` and the profile's macro have GLSL's values; ``#version``,
    ``#extension`` and ``#pragma`` reach the driver as written; an ``#error`` compiled is a
    CompileError at its line. A leading byte-order mark
    is removed, and ``#version 460`` becomes 450 where the shader uses nothing 4.60 added.

    Args:
        source: the shader's text.
        name: its path or name, for messages.
        stage: "fragment" or "vertex".
        extensions: (extension macro, whether the driver defines it) for those the shader's
            conditionals ask about (``Preprocessed.undecided`` of a first run); one not given is
            left for the driver.

    Returns:
        The Preprocessed shader (the same object for the same arguments: a class's shaders are loaded
        several times in one run; treat it as read-only).

    Raises:
        CompileError: a malformed directive or macro use, an ``#error`` in a branch compiled, or a
            ``#version`` after code or another directive, at the user's line.
        Unsupported: a #version 460 shader that uses GLSL 4.60.
    """
    user = source[len(BOM):] if source.startswith(BOM) else source
    lines, lexed = lexed_lines(user)
    late = cpp.ANY_VERSION_RE.search(user)
    if late is not None and cpp.VERSION_RE.match(user) is None:      # as the driver refuses it
        line = user.count("\n", 0, late.start()) + 1
        message = "#version must come first: only comments and blank lines may stand before it"
        raise CompileError(stage, f"{name}:{line}: error: {message}", name, line, lines[line - 1], first=message)
    if _NEEDS_RUN.search(user) is None:
        identifiers = re.findall(r"\b(?:gl_\w+|\w+Invocations?\w*|atomicCounter\w+)\b", user)
        text, note = version.lowered(user, identifiers, name, lines)
        return Preprocessed(text, user, LineMap(), [note] if note else [])
    macros = {**cpp.predefined(user, stage), **{n: "1" for n, has in extensions if has}}
    run = cpp.run("\n".join(lexed), macros, frozenset(n for n, has in extensions if not has))
    if run.errors:
        line, message = run.errors[0]
        shown = lines[line - 1] if 1 <= line <= len(lines) else None
        log = "\n".join(f"{name}:{n}: error: {m}" for n, m in run.errors)
        first = message if message.startswith("#error") else f"preprocessor error: {message}"
        raise CompileError(stage, log, name, line or None, shown, first=first)
    text, linemap, identifiers = lay_out(run, lines, lexed)
    if not user.endswith("\n") and text.endswith("\n"):
        text = text[:-1]
    text, note = version.lowered(text, identifiers, name, lines)
    return Preprocessed(text, user, linemap, [note] if note else [], sorted({n for _, n in run.undecided}))
