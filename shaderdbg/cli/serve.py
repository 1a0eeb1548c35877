"""The serve command: a lab session in the browser (the server lives in ``shaderdbg.serve``)."""

from __future__ import annotations

import socket
import sys
import threading
import webbrowser

import click

from ..errors import UsageError
from .common import DEFAULT_SHADER, scene_beside
from .grade import map_options


@click.command()
@click.argument("shader", required=False)
@click.option("--vert", help="Your vertex shader (the page shows fragment values over its mesh).")
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file: the held inputs to start from.")
@click.option("--against", metavar="NAME",
              help="Set the paper of NAME (a bundled shader) beside the GPU, as `check --against NAME` does: "
                   "the mapping of names, each step's verdict, the first failing step; a bundled shader has "
                   "its own paper without it.")
@click.option("--port", type=click.IntRange(0, 65535), default=0, show_default=True,
              help="The port to listen on; 0 picks a free one.")
@click.option("--host", default="127.0.0.1", show_default=True,
              help="The address to listen on; anything but 127.0.0.1 lets other machines reach the page "
                   "(the token still guards it).")
@click.option("--no-open", is_flag=True, help="Print the URL only; do not open a browser.")
@click.option("--timeout", type=click.FloatRange(min=1), default=30.0, show_default=True,
              help="Seconds a render may take before its worker is stopped and replaced.")
@click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
              help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")
@map_options
def serve(shader, vert, scene_file, against, port, host, no_open, timeout, renderer, maps, map_file):
    """Open a lab session in the browser: the frame of a chosen variable, the variables, a clicked
    pixel's trace and locals, the inputs held or swept, the source with each line's values, and a
    re-render whenever the shader file is saved.

    The first line printed is the page's URL, with the session's token (every request needs it).
    Only the given files' folders are served. Stop it with Ctrl-C.

    Example:

    \b
        shaderdbg serve
        shaderdbg serve my.frag --scene my.toml --no-open
        shaderdbg serve spot_light --port 8765
        shaderdbg serve my_diffuse.frag --against diffuse
        shaderdbg serve lab.frag --against diffuse --map u_light_direction=lightDir
    """
    try:
        import uvicorn

        from ..serve import app as served
    except ImportError as e:
        raise UsageError(f"shaderdbg serve needs its extra ({e.name} is missing): "
                         "pip install 'shaderdbg[serve]'") from None
    given = ()
    if maps or map_file:
        from ..check.names import parse_maps
        given = parse_maps(maps, map_file)
    scene_file = scene_beside(shader, scene_file)
    session = served.new_session(shader or (None if scene_file else DEFAULT_SHADER), vert, scene_file,
                                 against=against, maps=given)
    try:
        sock = socket.create_server((host, port))
    except OSError as e:
        raise UsageError(f"cannot listen on {host}:{port}: {e.strerror or e}") from None
    bound = sock.getsockname()[1]
    shown = f"[{host}]" if ":" in host else host
    url = f"http://{shown}:{bound}/?token={session.token}"
    click.echo(url)
    sys.stdout.flush()
    paper = f" beside the paper of {session.against}" if session.against else ""
    click.echo(f"serving {session.shader}{paper} from {session.roots[0]} — Ctrl-C stops it", err=True)
    app = served.create_app(session, renderer=renderer, timeout=timeout)
    if not no_open:
        threading.Timer(0.5, webbrowser.open, (url,)).start()
    # the websockets package's sans-I/O protocol where this uvicorn has it (its older one warns it is deprecated)
    ws = "websockets-sansio" if "websockets-sansio" in uvicorn.config.WS_PROTOCOLS else "websockets"
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", ws=ws, lifespan="on"))
    server.run(sockets=[sock])
