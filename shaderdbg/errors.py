"""The errors shaderdbg raises: each says what went wrong in one line, detail after."""

from __future__ import annotations

import difflib


class ShaderDbgError(Exception):
    """Base of every error a user can cause; the CLI prints it without a traceback.

    Attributes:
        exit_code: the process exit code the CLI uses for this kind of error.
    """

    exit_code = 2

    def __init__(self, message: str, detail: str = ""):
        super().__init__(message)
        self.message = message
        self.detail = detail

    def __str__(self) -> str:
        return f"{self.message}\n{self.detail}" if self.detail else self.message


class UsageError(ShaderDbgError):
    """Bad input from the user: an option, a value, a name, a file."""


class ShaderNotFound(UsageError):
    """The shader argument is neither a file nor a bundled shader's name."""


class BadValue(UsageError):
    """A malformed or ill-typed value for --set, --vary, --size, --at and friends."""


class UnknownVariable(UsageError):
    """A name that the shader does not declare; offers close matches."""

    def __init__(self, name: str, known: list[str], what: str = "variable"):
        self.name, self.known, self.what = name, list(known), what
        self.matches = close_matches(name, known)
        names = sorted(set(known))
        if self.matches:
            hint = f" Did you mean {', '.join(self.matches)}?"
        elif names:
            hint = f" Known: {', '.join(names[:10])}{', …' if len(names) > 10 else ''}."
        else:
            hint = ""
        super().__init__(f"unknown {what} '{name}'.{hint}")


class NotInScope(UsageError):
    """A variable that exists but is not visible at the requested line."""


class NoStatement(UsageError):
    """A --line that holds no statement to capture after."""


class NotCapturable(UsageError):
    """A struct, array or sampler that cannot be captured whole."""


class Unsupported(UsageError):
    """The shader uses what shaderdbg cannot run on OpenGL: a subpass input, a bindless array, a
    Shadertoy buffer pass (a limit of the tool, not the shader's fault: exit 2)."""


class CompileError(ShaderDbgError):
    """The user's shader does not compile or link: points at the user's own file and line.

    Attributes:
        stage: "vertex", "fragment" or "link".
        log: the driver's log, with line numbers already the user's own.
        path: the user's file (or bundled name).
        line: the user's line of the first error, when the log names one.
        source_line: the text of that line.
    """

    exit_code = 4

    def __init__(self, stage: str, log: str, path: str = "<shader>",
                 line: int | None = None, source_line: str | None = None, first: str | None = None):
        self.stage, self.log, self.path = stage, log, path
        self.line, self.source_line = line, source_line
        where = f"{path}:{line}" if line else path
        verb = "does not link" if stage == "link" else f"{stage} shader does not compile"
        super().__init__(f"{where}: {verb}: {first or first_error_line(log)}", log.strip())


class NoContext(ShaderDbgError):
    """No headless OpenGL context could be created."""

    exit_code = 3

    def __init__(self, reason: str):
        super().__init__(
            "no headless OpenGL context could be created (EGL).",
            f"{reason}\nInstall Mesa's EGL and software rasterizer, e.g. on Debian/Ubuntu:\n"
            "  apt-get install libegl1 libgl1-mesa-dri",
        )


class Note(UserWarning):
    """Something shaderdbg did to the user's shader that the user should know (a #version lowered):
    a warning, so that it is said once; the CLI writes it on stderr as ``note: …``."""


def close_matches(name: str, known: list[str], n: int = 3) -> list[str]:
    """Names in `known` that look like `name` (for "did you mean" hints)."""
    return difflib.get_close_matches(name, sorted(set(known)), n=n, cutoff=0.5)


def first_error_line(log: str) -> str:
    """The first line of a driver log that says 'error', else its first line."""
    lines = [line.strip() for line in log.strip().splitlines() if line.strip()]
    for line in lines:
        if "error" in line.lower():
            return line
    return lines[0] if lines else "(no log)"
