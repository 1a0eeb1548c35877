"""The render worker: the one GL context, in a process of its own; requests reach it one at a time,
and a worker that dies or hangs is replaced so that the server keeps running."""

from __future__ import annotations

import multiprocessing
import threading
import time

#: seconds a request may take before its worker is taken for hung and replaced
DEFAULT_TIMEOUT = 30.0


class WorkerLost(Exception):
    """The worker died or hung during a request; a new one has been started.

    Attributes:
        message: what happened, in one line, for the page.
        hung: it took longer than the limit (sent again, the request would hang the new worker too).
    """

    def __init__(self, message: str, hung: bool = False):
        super().__init__(message)
        self.message, self.hung = message, hung


def _serve(conn, renderer: str | None) -> None:
    """The worker's loop: (operation, arguments) in, ("ok", result) or ("error", error) out."""
    from . import views  # the GL stack is loaded here, in the worker, never in the server
    inspector = views.new_inspector(renderer)
    while True:
        try:
            op, args = conn.recv()
        except (EOFError, OSError):     # the server went away
            return
        conn.send(views.run(inspector, op, args))


class Worker:
    """A worker process holding the GL context, started on first use and replaced when lost.

    Args:
        renderer: "llvmpipe", "softpipe" or None (see ``render.context``).
        timeout: seconds a request may take (a shader that loops for ever is stopped there).
    """

    def __init__(self, renderer: str | None = None, timeout: float = DEFAULT_TIMEOUT):
        self.renderer, self.timeout = renderer, timeout
        self.restarts = 0
        self._lock = threading.Lock()
        self._process = None
        self._conn = None

    @property
    def pid(self) -> int | None:
        """The worker's process id (None before it starts)."""
        return self._process.pid if self._process is not None else None

    def start(self) -> None:
        """Start the worker process if none is running (it makes its context at once)."""
        with self._lock:
            self._ensure()

    def _ensure(self) -> None:
        if self._process is not None and self._process.is_alive():
            return
        spawn = multiprocessing.get_context("spawn")     # a fresh interpreter: no inherited GL state
        ours, theirs = spawn.Pipe()
        self._process = spawn.Process(target=_serve, args=(theirs, self.renderer), daemon=True,
                                      name="shaderdbg-render")
        self._process.start()
        theirs.close()
        self._conn = ours

    def call(self, op: str, args: dict, timeout: float | None = None) -> tuple[str, dict]:
        """Run one operation on the worker (``views.OPERATIONS``), waiting for its answer.

        Returns:
            ("ok", result) or ("error", {"error", "detail", "kind", "line", ...}).

        Raises:
            WorkerLost: the worker died or took longer than the timeout; it has been replaced.
        """
        limit = self.timeout if timeout is None else timeout
        with self._lock:
            if self._process is not None and not self._process.is_alive():
                code = self._process.exitcode
                self._replace()
                raise WorkerLost(f"the render worker had died since the last request (exit code {code}); "
                                 "a new worker was started.")
            self._ensure()
            started = time.monotonic()
            try:
                self._conn.send((op, args))
                if self._conn.poll(limit):
                    return self._conn.recv()
                what, hung = f"the render worker took longer than {limit:g} s ({op}) and was stopped", True
            except (EOFError, OSError, BrokenPipeError):
                self._process.join(1.0)
                code = self._process.exitcode
                what, hung = (f"the render worker died during {op} (exit code {code}) after "
                              f"{time.monotonic() - started:.1f} s — the shader may have crashed the driver"), False
            self._replace()
            raise WorkerLost(what + "; a new worker was started.", hung=hung)

    def _replace(self) -> None:
        self.close_locked()
        self.restarts += 1
        self._ensure()

    def close_locked(self) -> None:
        if self._conn is not None:
            self._conn.close()
            self._conn = None
        if self._process is not None:
            if self._process.is_alive():
                self._process.kill()
            self._process.join(5.0)
            self._process = None

    def close(self) -> None:
        """Stop the worker process."""
        with self._lock:
            self.close_locked()
