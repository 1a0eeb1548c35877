"""A guard around one command's GL work: the driver may crash or hang on a shader.

Mesa segfaults compiling a 20,000-term sum and takes minutes over a huge local array. The
console script (``cli.main``) lets a command fork before it makes its GL context: the child
does the work and writes its output as usual, the parent waits at most ``--timeout`` seconds.
If the child dies by a signal or runs past the limit, the parent prints one line naming the
driver and what it was doing (the phase the child last announced), and exits 5.
"""

from __future__ import annotations

import os
import select
import signal
import sys
import time

#: seconds a command's GL work may take by default (``--timeout``; 0 turns the guard off)
DEFAULT_TIMEOUT = 30.0
#: the exit code when the driver crashed or hung
EXIT_DRIVER = 5

_allowed = False
_phase_fd: int | None = None


def allow() -> None:
    """Let commands fork (only the console script does: a test runner in-process must not)."""
    global _allowed
    _allowed = True


def phase(text: str) -> None:
    """Say what the GL work is about to do (the parent names it if the driver dies there)."""
    if _phase_fd is not None:
        try:
            os.write(_phase_fd, (text.replace("\n", " ")[:300] + "\n").encode(errors="replace"))
        except OSError:
            pass


def run_guarded(timeout: float | None) -> None:
    """Fork, unless the guard is off: the child returns and does the command's work; the parent
    waits for it and leaves the process with its exit status (never returns).

    Args:
        timeout: seconds; None or 0: no guard (the work runs here, unwatched).
    """
    if not _allowed or not timeout or timeout <= 0 or not hasattr(os, "fork"):
        return
    sys.stdout.flush()
    sys.stderr.flush()
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:
        global _phase_fd
        os.close(read_end)
        _phase_fd = write_end
        return
    os.close(write_end)
    try:
        code = _wait(pid, read_end, timeout)
    except KeyboardInterrupt:
        _kill(pid)
        code = 130
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _wait(pid: int, fd: int, timeout: float) -> int:
    deadline = time.monotonic() + timeout
    last, pending = "starting", b""
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            _kill(pid)
            _say(f"the GL driver did not finish {last} within {timeout:g} s (--timeout): it may hang on "
                 f"this shader (a huge array, a very long expression); simplify it or give a longer --timeout.")
            return EXIT_DRIVER
        ready, _, _ = select.select([fd], [], [], min(left, 1.0))
        if not ready:
            continue
        chunk = os.read(fd, 4096)
        if not chunk:
            break           # the child closed its end: it has exited
        lines = (pending + chunk).split(b"\n")
        pending = lines[-1]
        if len(lines) > 1:
            last = lines[-2].decode(errors="replace")
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        number = os.WTERMSIG(status)
        try:
            name = signal.Signals(number).name
        except ValueError:
            name = f"signal {number}"
        _say(f"the GL driver crashed ({name}) while {last}: the driver, not the shader's GLSL as such, "
             f"failed on it; simplify the shader (a very long expression, a huge array) or try "
             f"--renderer softpipe.")
        return EXIT_DRIVER
    return os.WEXITSTATUS(status) if os.WIFEXITED(status) else EXIT_DRIVER


def _kill(pid: int) -> None:
    try:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    except (OSError, ChildProcessError):
        pass


def _say(message: str) -> None:
    sys.stderr.write(f"error: {message}\n")
