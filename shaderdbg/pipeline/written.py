"""What must hold before a rewrite is trusted: the shader as written compiles, and every name set reaches GL."""

from __future__ import annotations

import functools
import re

import numpy as np

from .. import guard, rawgl, render
from ..decode.encodings import ENCODINGS
from ..errors import CompileError, ShaderDbgError, UsageError
from ..instrument.plan import Probe, plan_capture
from ..instrument.rewrite import Instrumented, instrument
from .shader import Shader

#: the longest name moderngl reads back from the driver (a 256-byte buffer, with its NUL)
MAX_GL_NAME = 255


@functools.lru_cache(maxsize=64)
def compile_check(stage: str, source: str) -> render.DriverLog | None:
    """One stage compiled alone (no link) on the current context: None, or the driver's log."""
    ok, log = rawgl.compile_alone(stage, source)
    return None if ok else render.DriverLog(stage, log.strip())


@functools.lru_cache(maxsize=256)
def extension_defined(stage: str, version: str, macro: str) -> bool:
    """Whether the current context's driver defines an extension's macro (``GL_ARB_gpu_shader5``) in a
    shader of this stage and ``#version`` line: a probe compiled that fails unless it is defined."""
    probe = f"{version}\n#ifndef {macro}\n#error undefined\n#endif\nvoid main() {{}}\n"
    return rawgl.compile_alone(stage, probe)[0]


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


def nothing_rendered(inspector, vsh: Shader, vstage) -> UsageError:
    """No fragment of the mesh reached the frame: the error, saying where gl_Position put the vertices
    (``inspector`` runs the vertex stage once more to see)."""
    why = "its triangles are degenerate or all clipped"
    try:
        plan = plan_capture(vsh.info, Probe("gl_Position"))
        clip = inspector._run_vertex(vsh, instrument(vsh.info, plan, ENCODINGS["bits"], stage="vertex"), vstage)
        p = np.asarray(clip.values, np.float64).reshape(-1, 4)
        with np.errstate(invalid="ignore", divide="ignore"):
            inside = np.all(np.abs(p[:, :3]) <= p[:, 3:4], axis=1) & (p[:, 3] > 0)
        lo, hi = np.nanmin(p, axis=0), np.nanmax(p, axis=0)
        ranges = ", ".join(f"{c} {a:.4g}…{b:.4g}" for c, a, b in zip("xyzw", lo, hi))
        why = (f"{int(inside.sum())} of {len(p)} vertices are inside the clip volume "
               f"(-w ≤ x, y, z ≤ w); gl_Position spans {ranges}")
    except (ShaderDbgError, ValueError):     # the diagnosis is a courtesy; the error stands without it
        pass
    return UsageError(f"no fragment of the {vstage.mesh.mesh.name} mesh reached the frame: {why}. "
                      f"See gl_Position per vertex: shaderdbg inspect gl_Position --vert {vsh.name}.")
