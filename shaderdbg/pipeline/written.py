"""What must hold before a rewrite is trusted: the shader as written compiles, and every name set reaches GL."""

from __future__ import annotations

import functools
import re

from .. import guard, rawgl, render
from ..errors import CompileError, UsageError
from ..instrument.rewrite import Instrumented
from .shader import Shader

#: the longest name moderngl reads back from the driver (a 256-byte buffer, with its NUL)
MAX_GL_NAME = 255


@functools.lru_cache(maxsize=64)
def compile_check(stage: str, source: str) -> render.DriverLog | None:
    """One stage compiled alone (no link) on the current context: None, or the driver's log."""
    ok, log = rawgl.compile_alone(stage, source)
    return None if ok else render.DriverLog(stage, log.strip())


def check_as_written(renderer: render.Renderer, sh: Shader, stage: str) -> None:
    """The user's shader as written (a legacy one as translated) must compile: what is inspected is
    what the driver accepts, whatever the rewrite would remove (a stray token, a block without its
    `;`, an integer input without `flat`).

    Args:
        renderer: the context's renderer (made first, so the compile has a context).
        sh: the loaded shader.
        stage: "vertex" or "fragment".

    Raises:
        CompileError: the driver's first error, at the user's line.
    """
    guard.phase(f"compiling {sh.name} ({stage} shader, as written)")
    failure = compile_check(stage, sh.program_source)
    if failure is None:
        return
    errors = [(line, msg) for src, line, msg in failure.lines() if msg.startswith("error")]
    log = "\n".join(f"{sh.name}:{line}: {msg}" for line, msg in errors) or failure.log
    if not errors:
        raise CompileError(stage, log, sh.name)
    line, msg = errors[0]
    line = line if line >= 1 else None
    raise CompileError(stage, log, sh.name, line, sh.info.line_text(line) if line else None,
                       first=msg.removeprefix("error:").strip())


def check_names(names, inst: Instrumented) -> None:
    """Every uniform, sampler and attribute name that is set must reach GL whole: moderngl reads
    names back into 256 bytes, and a longer one would be silently left unset.

    Args:
        names: the GL names (an input's held uniform ``_sdbg_in_NAME``, an element ``a[2]``).
        inst: the instrumented shader (its held inputs are named by the user's names).

    Raises:
        UsageError: naming the name (the user's, for a held input) and the limit.
    """
    held = {gl: path for path, gl in inst.held.items()}
    for name in names:
        reported = re.sub(r"\[\d+\]$", "[0]", name)      # an array is reported as its element 0
        if len(reported) <= MAX_GL_NAME:
            continue
        user = held.get(name, name)
        room = MAX_GL_NAME - (len(reported) - len(user))
        shown = f"'{user[:40]}…' ({len(user)} characters)"
        how = f"; an input is held through the uniform {name[:9]}{user[:8]}…" if user != name else ""
        raise UsageError(f"the name {shown} is too long to set: GL names reach shaderdbg up to "
                         f"{MAX_GL_NAME} characters (moderngl's limit){how}, so this one can have at most "
                         f"{room}; shorten it.")


def stage_names(vstage) -> list[str]:
    """The GL names a vertex stage sets: its uniforms, matrices and attributes."""
    return list(vstage.uniforms.bindings) + list(vstage.mesh.matrices) + list(vstage.mesh.attributes)
