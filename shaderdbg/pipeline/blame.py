"""Whose fault a failed compile is: the user's own line, or a probe that cannot be captured there."""

from __future__ import annotations

import re

from .. import render
from ..errors import CompileError, NotCapturable
from ..instrument.plan import SOURCE_USER
from ..instrument.rewrite import Instrumented
from .shader import Shader


def compile_error(sh: Shader, inst: Instrumented, failure: render.DriverLog) -> Exception:
    """Say whose fault a failed compile is: the user's line, or a probe that cannot be captured.

    Warnings are dropped: instrumented inputs look uninitialised to the compiler.
    """
    errors = [(src, line, msg) for src, line, msg in failure.lines() if msg.startswith("error")]
    log = "\n".join(f"{sh.name}:{line}: {msg}" if src == SOURCE_USER else f"<shaderdbg>: {msg}"
                    for src, line, msg in errors) or failure.log
    user = [(line, msg) for src, line, msg in errors if src == SOURCE_USER]
    probe_lines = {s.line for s in inst.plan.sites} if inst.plan else set()      # a trace: every line
    blames_probe = bool(errors) and all("_sdbg" in msg or (src == SOURCE_USER and line in probe_lines)
                                        for src, line, msg in errors)
    if user and not blames_probe:
        line, msg = user[0]
        return CompileError(failure.stage, log, sh.name, line, sh.info.line_text(line),
                            first=_tidy(msg.removeprefix("error:").strip()))
    if errors:
        msg = errors[0][2].removeprefix("error:").strip()
        what = f"'{inst.plan.probe.expression}'" if inst.plan else "the trace"
        return NotCapturable(f"{what} cannot be captured here: {_tidy(msg)}")
    return CompileError(failure.stage, log, sh.name)


def vertex_error(vstage, failure: render.DriverLog) -> CompileError:
    """The user's vertex shader failed as written: its own line."""
    errors = [(line, msg) for src, line, msg in failure.lines() if msg.startswith("error")]
    line, msg = errors[0] if errors else (None, failure.log)
    text = vstage.info.line_text(line) if line else None
    log = "\n".join(f"{vstage.name}:{l}: {m}" for l, m in errors) or failure.log
    return CompileError("vertex", log, vstage.name, line, text, first=msg.removeprefix("error:").strip())


def _tidy(msg: str) -> str:
    return re.sub(r"`?_sdbg_capture'?", "capture", msg)
