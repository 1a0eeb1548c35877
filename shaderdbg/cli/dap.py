"""The dap command: a Debug Adapter Protocol server for editors (VS Code, nvim-dap, any DAP client)."""

from __future__ import annotations

import sys

import click

from ..errors import UsageError


@click.command()
@click.option("--port", type=click.IntRange(1, 65535), metavar="PORT",
              help="Listen on 127.0.0.1:PORT for one client instead of speaking over stdin/stdout.")
@click.option("--no-watch", is_flag=True, help="Do not restart the session when the shader's file is saved.")
def dap(port, no_watch):
    """Debug a pixel's run from an editor: a Debug Adapter Protocol server over stdin/stdout (or
    --port). The editor's launch request names the shader, the pixel and the scene; breakpoints,
    steps both ways, the call stack, locals, inputs and uniforms, evaluate and setVariable follow.
    See docs/debugging.md for VS Code's and nvim-dap's configuration.

    Example:

        shaderdbg dap

        shaderdbg dap --port 4711
    """
    from ..debug.adapter import Adapter  # loaded when the command runs: cold start-up
    interval = None if no_watch else 0.3
    if port is None:
        Adapter(sys.stdin.buffer, sys.stdout.buffer, interval).serve()
        return
    import socket
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as server:
        server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            server.bind(("127.0.0.1", port))
        except OSError as e:
            raise UsageError(f"cannot listen on 127.0.0.1:{port}: {e.strerror}.") from None
        server.listen(1)
        click.echo(f"shaderdbg dap: listening on 127.0.0.1:{port}", err=True)
        conn, _ = server.accept()
        with conn, conn.makefile("rb") as reader, conn.makefile("wb") as writer:
            Adapter(reader, writer, interval).serve()
