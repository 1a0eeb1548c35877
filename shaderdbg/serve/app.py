"""The server: the page, its JSON API over the render worker, file access within the session's
folders, uploads, and pushes (file changes, worker restarts) over a websocket.

Every request carries the session's token (``?token=`` or the ``X-ShaderDbg-Token`` header).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import math
import re
import secrets
import shutil
import tempfile
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from urllib.parse import parse_qs

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, HTMLResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.websockets import WebSocket, WebSocketDisconnect

from .. import resources as shipped
from ..errors import UsageError
from ..scene.file import load_scene
from . import validate
from .validate import BODY_LIMIT
from .worker import DEFAULT_TIMEOUT, Worker, WorkerLost

#: the most bytes an uploaded texture may have
UPLOAD_LIMIT = 8 << 20
TOKEN_HEADER = "x-shaderdbg-token"
_STATIC = {"app.js": "text/javascript", "paper.js": "text/javascript", "debugger.js": "text/javascript",
           "style.css": "text/css"}
_UPLOAD_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,80}\.(png|jpg|jpeg)$", re.IGNORECASE)


@dataclass
class Session:
    """What one `serve` was given: the files, the folders it may read, its token.

    Attributes:
        shader: the fragment shader (an absolute path, or a bundled shader's name).
        vert, scene: the vertex shader and scene file (absolute paths), if given.
        token: the secret every request must carry.
        roots: the folders whose files may be read (those of the given files, and the uploads).
        watched: the files whose changes re-render the page.
        uploads: where uploaded textures go.
        against: whose paper the page sets beside the GPU (``--against``; a bundled shader's own), or None.
        maps: (paper, student) names the check is told (``--map``).
    """

    shader: str
    vert: str | None
    scene: str | None
    token: str
    roots: list[Path]
    watched: list[Path]
    uploads: Path
    upload_limit: int = UPLOAD_LIMIT
    scene_textures: list[Path] = field(default_factory=list)
    against: str | None = None
    maps: tuple = ()

    def allowed(self, path: str) -> Path:
        """A file the page may name (a relative path starts at the shader's folder).

        Raises:
            Refused: a path outside the session's folders.
            UsageError: a path with a NUL byte, or too long to be one.
        """
        if len(validate.no_nul(path, "the path")) > validate.MAX_TEXT:
            raise UsageError(f"the path is longer than {validate.MAX_TEXT} characters.")
        p = Path(path)
        if not p.is_absolute():
            p = self.roots[0] / p
        p = p.resolve()
        if not any(p == r or r in p.parents for r in self.roots):
            raise Refused(f"'{path}' is outside the folders this session serves.")
        return p

    def library_args(self) -> dict:
        return {"shader": self.shader, "vert": self.vert, "scene": self.scene}


class Refused(Exception):
    """A request for something the session does not serve."""


def new_session(shader: str | None, vert: str | None = None, scene: str | None = None,
                token: str | None = None, against: str | None = None, maps: tuple = ()) -> Session:
    """Check the given files and make a session over them.

    Args:
        against: the bundled shader whose paper the page sets beside the GPU (default: a bundled
            shader's own, where it has one).
        maps: (paper, student) names for the check (``--map``); they need a paper.

    Raises:
        UsageError: a file that does not exist, a name that is not a bundled shader, an `against`
            without a paper (with the close names).
    """
    files, roots = [], []

    def given(path: str, what: str) -> Path:
        p = Path(path)
        if not p.is_file():
            raise UsageError(f"{what} '{path}' does not exist.")
        p = p.resolve()
        files.append(p)
        roots.append(p.parent)
        return p
    scene_path = given(scene, "scene file") if scene else None
    sf = load_scene(scene_path) if scene_path else None
    shader = shader or (sf.shader if sf else None) or "blinn_phong"
    vert = vert or (sf.vert if sf else None)
    if Path(shader).is_file() or not _bundled_name(shader):
        shader_text = str(given(shader, "shader"))
    else:
        shipped.load_shader(shader)      # a bundled name, or ShaderNotFound
        shader_text = shader
        roots.insert(0, shipped.bundled_folder().resolve())
    vert_text = str(given(vert, "vertex shader")) if vert and not _bundled_name(vert) else vert
    from ..compare.paper import PAPERS, paper_of  # the paper's names only: no GL here
    if against is not None:
        paper_of(against)
    elif shader_text == shader and shader in PAPERS and vert_text is None:
        against = shader
    if maps and against is None:
        raise UsageError("--map names the paper's inputs and steps: give the paper too (--against NAME).")
    textures = [Path(t).resolve() for t in (sf.spec.textures.values() if sf else [])]
    roots += [t.parent for t in textures]
    uploads = Path(tempfile.mkdtemp(prefix="shaderdbg-serve-"))
    ordered = list(dict.fromkeys(roots + [uploads]))
    # the shader's folder first: relative paths from the page start there
    return Session(shader_text, vert_text, str(scene_path) if scene_path else None, token or secrets.token_urlsafe(24),
                   ordered, list(dict.fromkeys(files)), uploads, scene_textures=textures, against=against,
                   maps=tuple(maps))


def _bundled_name(name: str) -> bool:
    return not Path(name).is_file() and name in shipped.bundled_shaders()


class TokenGate:
    """ASGI middleware: a request without the session's token is refused (403; a websocket is closed)."""

    def __init__(self, app, token: str):
        self.app, self.token = app, token

    async def __call__(self, scope, receive, send):
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        given = (query.get("token") or [""])[0]
        for name, value in scope.get("headers", []):
            if name.decode("latin-1").lower() == TOKEN_HEADER:
                given = value.decode("latin-1")
        if secrets.compare_digest(given.encode(), self.token.encode()):
            return await self.app(scope, receive, send)
        if scope["type"] == "websocket":
            await send({"type": "websocket.close", "code": 1008})
            return
        await Response("forbidden: this page needs the token printed by `shaderdbg serve`.\n", 403,
                       media_type="text/plain")(scope, receive, send)


class Hub:
    """The open websockets; a push goes to all of them."""

    def __init__(self):
        self.sockets: set[WebSocket] = set()

    async def push(self, message: dict) -> None:
        for ws in list(self.sockets):
            try:
                await ws.send_text(json.dumps(message))
            except Exception:        # a closed page: forget it
                self.sockets.discard(ws)


def json_safe(value):
    """NaN and infinities as strings (JSON has no literal for them)."""
    if isinstance(value, float) and not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value


def reply(content, status: int = 200) -> Response:
    return Response(json.dumps(json_safe(content), allow_nan=False), status, media_type="application/json",
                    headers={"Cache-Control": "no-store"})     # a saved shader must never show an old answer


def create_app(session: Session, worker: Worker | None = None, *, renderer: str | None = None,
               timeout: float = DEFAULT_TIMEOUT, watch: bool = True):
    """The ASGI application of one session.

    Args:
        session: what is served (``new_session``).
        worker: the render worker (a new one by default, started with the app).
        renderer, timeout: the new worker's renderer and per-request limit.
        watch: push a change of the session's files to the page.

    Returns:
        The application, wrapped in the token gate; ``app.state`` of the inner one holds
        ``worker``, ``hub`` and ``session``.
    """
    worker = worker or Worker(renderer, timeout)
    hub = Hub()

    async def call(op: str, args: dict) -> Response:
        try:
            try:
                status, result = await run_in_threadpool(worker.call, op, args)
            except WorkerLost as e:
                if e.hung:      # sent again, it would hang the new worker as long
                    raise
                # a worker found dead (or dying under the request): once more, to the new one
                await hub.push({"event": "worker", "message": f"{e.message} — the request was sent again to the "
                                                              "new worker"})
                status, result = await run_in_threadpool(worker.call, op, args)
        except WorkerLost as e:
            await hub.push({"event": "worker", "message": e.message})
            return reply({"error": e.message, "kind": "WorkerLost", "detail": "", "line": None}, 503)
        if status == "ok":
            return reply(result)
        return reply(result, 500 if result.get("kind") == "internal" else 400)

    async def body(request: Request) -> dict:
        if validate.content_length(request.headers) > BODY_LIMIT:
            raise Refused(f"request body over {BODY_LIMIT} bytes.")
        raw = bytearray()
        async for chunk in request.stream():       # never more than the limit held
            raw += chunk
            if len(raw) > BODY_LIMIT:
                raise Refused(f"request body over {BODY_LIMIT} bytes.")
        return validate.body(bytes(raw))

    def scene_args(doc: dict) -> dict:
        textures = {k: str(session.allowed(v)) for k, v in validate.names(doc, "textures").items()}
        return {**session.library_args(), "set": validate.names(doc, "set"), "vary": validate.names(doc, "vary"),
                "vary_y": validate.names(doc, "vary_y"), "textures": textures,
                "size": validate.text(doc, "size") or None}

    def guarded(handler):
        async def wrapped(request: Request) -> Response:
            try:
                return await handler(request)
            except Refused as e:
                return reply({"error": str(e), "kind": "Refused", "detail": "", "line": None}, 403)
            except UsageError as e:
                return reply({"error": e.message, "kind": type(e).__name__, "detail": e.detail, "line": None}, 400)
        return wrapped

    async def index(request: Request) -> Response:
        page = resources.files("shaderdbg.serve").joinpath("static/index.html").read_text()
        return HTMLResponse(page.replace("{{TOKEN}}", session.token),
                            headers={"Cache-Control": "no-store", "Referrer-Policy": "no-referrer"})

    async def static(request: Request) -> Response:
        name = request.path_params["name"]
        if name not in _STATIC:
            return Response("not found\n", 404, media_type="text/plain")
        text = resources.files("shaderdbg.serve").joinpath(f"static/{name}").read_text()
        return Response(text, media_type=_STATIC[name], headers={"Cache-Control": "no-store"})

    async def session_info(request: Request) -> Response:
        return await call("session", {**session.library_args(), "against": session.against, "maps": session.maps})

    async def against(request: Request) -> Response:
        doc = await body(request)
        args = {**scene_args(doc), "variable": validate.text(doc, "variable", required=True),
                "hit": validate.integer(doc, "hit", low=1), "probe": validate.text(doc, "probe") or None,
                "component": validate.integer(doc, "component", high=15, default=0)}
        if session.against is None:
            raise UsageError("this session has no paper to set beside the GPU: start it with "
                             "`shaderdbg serve FILE --against NAME`.")
        return await call("against", {**args, "against": session.against, "maps": session.maps})

    async def hazards(request: Request) -> Response:
        return await call("hazards", scene_args(await body(request)))

    async def frame(request: Request) -> Response:
        doc = await body(request)
        if not isinstance(doc.get("variable"), str) or not doc["variable"].strip():
            raise UsageError("no variable given.")
        return await call("frame", {**scene_args(doc), "variable": validate.text(doc, "variable").strip(),
                                    "component": validate.integer(doc, "component", high=15, default=0),
                                    "colour": validate.text(doc, "colour") or None})

    def pixel_of(doc: dict, what: str) -> dict:
        if "x" not in doc or "y" not in doc:
            raise UsageError(f"{what} needs the pixel's integer x and y.")
        return {"x": validate.integer(doc, "x", required=True), "y": validate.integer(doc, "y", required=True)}

    async def trace(request: Request) -> Response:
        doc = await body(request)
        return await call("trace", {**scene_args(doc), **pixel_of(doc, "a trace"),
                                    "line": validate.integer(doc, "line") or None})

    async def debug(request: Request) -> Response:
        from .debugger import request_of  # the debugger's checks load when a page first debugs
        doc = await body(request)
        return await call("debug", {**scene_args(doc), **pixel_of(doc, "the debugger"), **request_of(doc)})

    async def file(request: Request) -> Response:
        p = session.allowed(request.query_params.get("path", ""))
        if not p.is_file():
            return reply({"error": f"no file '{request.query_params.get('path')}'.", "kind": "NotFound"}, 404)
        return FileResponse(p, headers={"Cache-Control": "no-store"})

    async def upload(request: Request) -> Response:
        name = request.query_params.get("name", "")
        if not _UPLOAD_NAME.match(name):
            raise UsageError("an upload needs a plain file name ending in .png or .jpg (?name=…).")
        if validate.content_length(request.headers) > session.upload_limit:
            raise Refused(f"upload over the limit of {session.upload_limit} bytes.")
        data = bytearray()
        async for chunk in request.stream():
            data += chunk
            if len(data) > session.upload_limit:
                raise Refused(f"upload over the limit of {session.upload_limit} bytes.")
        target = session.uploads / name
        target.write_bytes(bytes(data))
        return reply({"path": str(target), "bytes": len(data)})

    async def pushes(ws: WebSocket) -> None:
        await ws.accept()
        hub.sockets.add(ws)
        try:
            while True:
                await ws.receive_text()       # the page sends nothing that matters; this waits for its close
        except WebSocketDisconnect:
            pass
        finally:
            hub.sockets.discard(ws)

    @contextlib.asynccontextmanager
    async def lifespan(app):
        await run_in_threadpool(worker.start)
        stop = asyncio.Event()
        watcher = asyncio.create_task(watch_files(session, hub, stop)) if watch and session.watched else None
        try:
            yield
        finally:
            stop.set()
            if watcher is not None:
                watcher.cancel()
                with contextlib.suppress(asyncio.CancelledError, Exception):
                    await watcher
            await run_in_threadpool(worker.close)
            shutil.rmtree(session.uploads, ignore_errors=True)     # the uploads live as long as the session

    routes = [Route("/", index), Route("/static/{name}", static),
              Route("/api/session", guarded(session_info)), Route("/api/frame", guarded(frame), methods=["POST"]),
              Route("/api/trace", guarded(trace), methods=["POST"]), Route("/api/file", guarded(file)),
              Route("/api/upload", guarded(upload), methods=["POST"]), WebSocketRoute("/ws", pushes),
              Route("/api/against", guarded(against), methods=["POST"]),
              Route("/api/hazards", guarded(hazards), methods=["POST"]),
              Route("/api/debug", guarded(debug), methods=["POST"])]
    inner = Starlette(routes=routes, lifespan=lifespan)
    inner.state.worker, inner.state.hub, inner.state.session = worker, hub, session
    gated = TokenGate(inner, session.token)
    gated.state = inner.state
    return gated


async def watch_files(session: Session, hub: Hub, stop: asyncio.Event) -> None:
    """Push {"event": "changed", "files": [...]} when a watched file is saved."""
    from watchfiles import awatch
    watched = {str(p) for p in session.watched}
    folders = sorted({str(p.parent) for p in session.watched})
    async for changes in awatch(*folders, stop_event=stop, debounce=40, step=20, recursive=False):
        names = sorted({Path(path).name for _, path in changes if str(Path(path).resolve()) in watched})
        if names:
            await hub.push({"event": "changed", "files": names})
