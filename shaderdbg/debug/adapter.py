"""The Debug Adapter Protocol over a stream (stdio or a socket): DAP's requests turned into the
session's calls and its stops into DAP's events — the protocol lives here, the stepping in ``session``.

Any bad input (a launch argument, a condition, an expression, a value) is an error response with its
message; nothing a client sends ends the server but ``disconnect`` or the stream closing.
"""

from __future__ import annotations

import json
import queue
import threading
import traceback
from pathlib import Path

from ..errors import ShaderDbgError, UsageError
from .breakpoints import EXCEPTIONS, Breakpoint
from .session import Session, Stop
from .target import Target
from .values import Node, trees

THREAD = 1
#: the capabilities ``initialize`` announces
CAPABILITIES = {
    "supportsConfigurationDoneRequest": True, "supportsStepBack": True,
    "supportsConditionalBreakpoints": True, "supportsHitConditionalBreakpoints": True, "supportsLogPoints": True,
    "supportsEvaluateForHovers": True, "supportsSetVariable": True, "supportsDataBreakpoints": True,
    "supportsRestartRequest": True, "supportsTerminateRequest": True,
    "exceptionBreakpointFilters": [{"filter": k, "label": v, "default": False} for k, v in EXCEPTIONS.items()],
}
#: launch arguments -> Target fields
_LAUNCH = {"shader": "shader", "vertex": "vertex", "set": "set", "vary": "vary", "varyY": "vary_y",
           "textures": "textures", "size": "size", "scene": "scene", "vert": "vert", "renderer": "renderer"}

#: what a client puts in every launch configuration, whatever the debugger (VS Code's own attributes)
_CLIENTS_OWN = {"type", "request", "name", "cwd", "noDebug", "preLaunchTask", "postDebugTask", "presentation",
                "internalConsoleOptions", "debugServer", "serverReadyAction", "windows", "osx", "linux",
                "suppressMultipleSessionWarning"}


class Failure(Exception):
    """A request that cannot be answered: its message goes back in the error response."""


def read_message(stream) -> dict | None:
    """One DAP message (``Content-Length`` header, blank line, JSON body); None at the stream's end."""
    length = None
    while True:
        line = stream.readline()
        if not line:
            return None
        line = line.strip()
        if not line:
            if length is not None:
                break
            continue
        name, _, value = line.decode("ascii", "replace").partition(":")
        if name.strip().lower() == "content-length":
            length = int(value.strip())
    body = stream.read(length)
    if len(body) < length:
        return None
    return json.loads(body)


class Adapter:
    """A DAP server for one debugging session at a time.

    Args:
        reader, writer: binary streams (``sys.stdin.buffer``, ``sys.stdout.buffer``, or a socket's files).
        watch_interval: seconds between looks at the shader's file (a saved shader restarts the session);
            None: no watch.
    """

    def __init__(self, reader, writer, watch_interval: float | None = 0.3):
        self.reader, self.writer = reader, writer
        self.session: Session | None = None
        self.pending: list[tuple[str | None, list[Breakpoint]]] = []
        self.exceptions: list[str] = []
        self.stop_on_entry = False
        self.refs: dict[int, tuple[str, list[Node]]] = {}
        self._seq = 0
        self._write = threading.Lock()
        self._inbox: queue.Queue = queue.Queue()     # requests read, and sessions whose files were saved
        self._done = threading.Event()
        self._watch_interval = watch_interval

    # the stream
    def serve(self) -> None:
        """Answer requests until ``disconnect`` or the stream's end. The stream is read on a thread of
        its own; requests and saves are handled here, on the thread that holds the GL context."""
        threading.Thread(target=self._read, daemon=True).start()
        while not self._done.is_set():
            item = self._inbox.get()
            if item is None:
                break
            if isinstance(item, Session):
                self._reload(item)
            elif item.get("type") == "request":
                self.handle(item)
        self._done.set()

    def _read(self) -> None:
        while True:
            try:
                message = read_message(self.reader)
            except (ValueError, json.JSONDecodeError) as e:
                self.output(f"error: unreadable message ({e}).", "stderr")
                continue
            if message is not None and not isinstance(message, dict):
                self.output(f"error: a message is a JSON object (got {type(message).__name__}).", "stderr")
                continue
            self._inbox.put(message)
            if message is None:
                return

    def send(self, message: dict) -> None:
        with self._write:
            self._seq += 1
            data = json.dumps({"seq": self._seq, **message}).encode()
            self.writer.write(b"Content-Length: %d\r\n\r\n" % len(data) + data)
            self.writer.flush()

    def event(self, name: str, body: dict | None = None) -> None:
        self.send({"type": "event", "event": name, **({"body": body} if body is not None else {})})

    def output(self, text: str, category: str = "console") -> None:
        self.event("output", {"category": category, "output": text if text.endswith("\n") else text + "\n"})

    def handle(self, request: dict) -> None:
        """Answer one request (errors of the user's making as error responses)."""
        command = request.get("command", "")
        method = getattr(self, f"on_{command}", None)
        args = request.get("arguments") or {}
        after = []
        try:
            if method is None:
                raise Failure(f"unsupported request '{command}'.")
            if not isinstance(args, dict):
                raise Failure(f"the arguments of '{command}' must be an object (got {type(args).__name__}).")
            body = method(args, after)
        except Failure as e:
            self._respond(request, False, message=str(e))
            return
        except ShaderDbgError as e:
            self._respond(request, False, message=e.message)
            if e.detail:
                self.output(e.detail, "stderr")
            return
        except Exception as e:       # a bug of ours, or input not foreseen: the client is told, the server goes on
            self._respond(request, False, message=f"internal error in '{command}': {type(e).__name__}: {e}")
            self.output(traceback.format_exc(), "stderr")
            return
        self._respond(request, True, body)
        try:
            for then in after:
                then()
        except ShaderDbgError as e:
            self.output(f"error: {e.message}", "stderr")

    def _respond(self, request, success: bool, body=None, message: str | None = None) -> None:
        out = {"type": "response", "request_seq": request.get("seq", 0), "success": success,
               "command": request.get("command", "")}
        if body is not None:
            out["body"] = body
        if message is not None:
            out["message"] = message
            out["body"] = {"error": {"id": 1, "format": message, "showUser": True}}
        self.send(out)

    def _session(self) -> Session:
        if self.session is None:
            raise Failure("no session: send 'launch' first.")
        return self.session

    # set-up
    def on_initialize(self, args, after):
        return CAPABILITIES

    def on_launch(self, args, after):
        self.session = Session(target_of(args))
        self.stop_on_entry = bool(args.get("stopOnEntry", False))
        s = self.session
        for path, bps in self.pending:
            self._breakpoints(path, bps)
        s.set_exceptions(self.exceptions)
        after.append(lambda: self._started(s))
        return None

    def _started(self, s: Session) -> None:
        lost = s.overflow()
        self.output(f"shaderdbg: {s.trace.shader}, {s.what}: {len(s.steps)} steps recorded"
                    + (f" ({lost} records did not fit the log: the run shown is its first part)" if lost else ""))
        self.event("initialized")
        if self._watch_interval:
            threading.Thread(target=self._watch, daemon=True).start()

    def on_configurationDone(self, args, after):
        s = self._session()
        if self.stop_on_entry:
            s.position = s.entry()
            after.append(lambda: self._stopped(Stop(s.position, "entry", "the start of the run")))
        else:
            s.position = -1
            after.append(lambda: self._stopped(s.resume()))
        return None

    def on_setBreakpoints(self, args, after):
        path = (args.get("source") or {}).get("path")
        given = args.get("breakpoints")
        if given is None:
            given = [{"line": n} for n in args.get("lines", [])]
        bps = []
        for b in given:
            if not isinstance(b, dict) or not isinstance(b.get("line"), int):
                raise Failure(f"a breakpoint needs a line number (got {b!r}).")
            bps.append(Breakpoint(b["line"], b.get("condition") or None, b.get("hitCondition") or None,
                                  b.get("logMessage") or None))
        if self.session is None:
            self.pending = [(p, v) for p, v in self.pending if p != path] + [(path, bps)]
            return {"breakpoints": [{"verified": False, "line": b.line, "message": "waiting for launch"}
                                    for b in bps]}
        return {"breakpoints": [self._breakpoint_json(b) for b in self._breakpoints(path, bps)]}

    def _breakpoints(self, path, bps: list[Breakpoint]) -> list[Breakpoint]:
        s = self._session()
        own = s.target.source_path()
        if path and own and _same_file(path, own) is False:
            for b in bps:
                b.verified, b.message = False, f"not the shader being debugged ({own.name})."
            return bps
        return s.set_breakpoints(bps)

    def _breakpoint_json(self, b: Breakpoint) -> dict:
        out = {"id": b.id, "verified": b.verified, "line": b.placed or b.line}
        if b.message:
            out["message"] = b.message
        source = self._source()
        if source:
            out["source"] = source
        return out

    def on_setExceptionBreakpoints(self, args, after):
        filters = list(args.get("filters") or [])
        self.exceptions = filters
        if self.session is not None:
            self.session.set_exceptions(filters)
        elif set(filters) - set(EXCEPTIONS):
            raise Failure(f"unknown exception filter (known: {', '.join(EXCEPTIONS)}).")
        return {"breakpoints": [{"verified": True} for _ in filters]}

    def on_dataBreakpointInfo(self, args, after):
        ref, name = args.get("variablesReference"), args.get("name", "")
        kind, nodes = self.refs.get(ref, ("", [])) if ref else ("locals", [])
        node = next((n for n in nodes if n.name == name), None)
        path = node.path if node else name
        if kind != "locals":
            return {"dataId": None, "description": f"'{name}' is not a local (only a local changes in the run)."}
        return {"dataId": path, "description": f"when {path} changes", "accessTypes": ["write"]}

    def on_setDataBreakpoints(self, args, after):
        ids = [b.get("dataId") for b in args.get("breakpoints", []) if b.get("dataId")]
        watched = self._session().watch(ids)
        return {"breakpoints": [{"verified": p in watched} for p in ids]}

    # where it stands
    def on_threads(self, args, after):
        what = self.session.what if self.session else "fragment"
        return {"threads": [{"id": THREAD, "name": what}]}

    def on_stackTrace(self, args, after):
        s = self._session()
        frames = s.stack()
        start = int(args.get("startFrame") or 0)
        count = int(args.get("levels") or 0) or len(frames)
        source = self._source()
        out = []
        for i, f in enumerate(frames[start:start + count], start):
            name = f.function + (f" (iteration {f.iteration})" if f.iteration else "")
            out.append({"id": i + 1, "name": name, "line": f.line, "column": 1,
                        **({"source": source} if source else {})})
        return {"stackFrames": out, "totalFrames": len(frames)}

    def on_scopes(self, args, after):
        s = self._session()
        frame = self._frame(args)
        scopes = [("Locals", "locals", lambda: s.locals(frame)), ("Inputs", "inputs", s.inputs),
                  ("Uniforms", "uniforms", s.uniforms)]
        out = []
        for title, kind, values in scopes:
            ref = self._ref(kind, trees(values()))
            out.append({"name": title, "variablesReference": ref, "expensive": False,
                        "presentationHint": "locals" if kind == "locals" else "arguments"})
        return {"scopes": out}

    def on_variables(self, args, after):
        ref = args.get("variablesReference")
        if ref not in self.refs:
            raise Failure(f"no variables under reference {ref} (references last until the next stop).")
        kind, nodes = self.refs[ref]
        return {"variables": [self._variable(kind, n) for n in nodes]}

    def _variable(self, kind: str, n: Node) -> dict:
        return {"name": n.name, "value": n.text, "type": n.type, "evaluateName": n.path,
                "variablesReference": self._ref(kind, n.children) if n.children else 0}

    def _ref(self, kind: str, nodes: list[Node]) -> int:
        ref = len(self.refs) + 1
        self.refs[ref] = (kind, nodes)
        return ref

    def _frame(self, args) -> int:
        frame = int(args.get("frameId") or 1) - 1
        depth = len(self._session().stack())
        if not 0 <= frame < depth:
            raise Failure(f"no frame {frame + 1} (frames 1 to {depth}).")
        return frame

    def on_evaluate(self, args, after):
        s = self._session()
        text = args.get("expression", "")
        frame = self._frame(args) if args.get("frameId") else 0
        if args.get("context") == "hover":
            node, where = s.evaluate(text, frame) if _recorded_only(s, text, frame) else (None, None)
            if node is None:
                raise Failure(f"'{text}' is not recorded here.")
        else:
            node, where = s.evaluate(text, frame)
        return {"result": node.text, "type": node.type,
                "variablesReference": self._ref("watch", node.children) if node.children else 0,
                "presentationHint": {"attributes": ["readOnly"]} if where == "trace" else {}}

    def on_setVariable(self, args, after):
        s = self._session()
        ref, name, value = args.get("variablesReference"), args.get("name", ""), args.get("value", "")
        kind, nodes = self.refs.get(ref, ("", []))
        node = next((n for n in nodes if n.name == name), None)
        if kind not in ("inputs", "uniforms") or node is None:
            raise Failure(f"'{name}' cannot be set: only an input or a uniform (or one of its components) "
                          f"can — a local's value comes from the run.")
        s.set_value(node.path, value)
        shown, _ = s.evaluate(node.path)
        after.append(lambda: self._stopped(Stop(s.position, "step", f"{node.path} set to {value}: run again")))
        return {"value": shown.text, "type": shown.type}

    # moves
    def _move(self, move, after):
        s = self._session()
        after.append(lambda: self._stopped(move(s)))

    def on_next(self, args, after):
        self._move(Session.next, after)

    def on_stepIn(self, args, after):
        self._move(Session.step_in, after)

    def on_stepOut(self, args, after):
        self._move(Session.step_out, after)

    def on_stepBack(self, args, after):
        self._move(Session.step_back, after)

    def on_continue(self, args, after):
        self._move(Session.resume, after)
        return {"allThreadsContinued": True}

    def on_reverseContinue(self, args, after):
        self._move(Session.reverse, after)

    def on_pause(self, args, after):
        s = self._session()
        after.append(lambda: self._stopped(Stop(s.position, "pause")))

    def on_restart(self, args, after):
        s = self._session()
        given = args.get("arguments")          # the launch configuration as edited since, if any
        if isinstance(given, dict) and given:
            before = s.target
            s.target = target_of(given)
            try:
                s.load()
            except ShaderDbgError:
                s.target = before
                raise
        else:
            s.load()
        after.append(lambda: self._restarted(s))

    def on_disconnect(self, args, after):
        self._done.set()

    on_terminate = on_disconnect

    def on_source(self, args, after):
        s = self._session()
        return {"content": s.trace.source, "mimeType": "text/x-glsl"}

    def _restarted(self, s: Session) -> None:
        for b in s.breakpoints:
            self.event("breakpoint", {"reason": "changed", "breakpoint": self._breakpoint_json(b)})
        self._stopped(Stop(s.position, "entry", "the start of the run"))

    def _stopped(self, stop: Stop) -> None:
        self.refs.clear()
        for line in stop.logs:
            self.output(line)
        body = {"reason": stop.reason, "threadId": THREAD, "allThreadsStopped": True}
        if stop.description:
            body["description"] = stop.description
        if stop.breakpoints:
            body["hitBreakpointIds"] = list(stop.breakpoints)
        if stop.reason == "exception":
            body["text"] = stop.description
        self.event("stopped", body)

    def _source(self) -> dict | None:
        s = self.session
        path = s.target.source_path() if s else None
        return {"name": path.name, "path": str(path)} if path else None

    # a saved shader restarts the session
    def _watch(self) -> None:
        s = self.session
        stamps = _stamps(s.target.watched_files())
        while not self._done.wait(self._watch_interval):
            if self.session is not s:         # a new launch has its own watch
                return
            now = _stamps(s.target.watched_files())
            if now == stamps:
                continue
            stamps = now
            self._inbox.put(s)

    def _reload(self, s: Session) -> None:
        """The saved shader traced again (on the GL thread); a shader that no longer builds keeps the last run."""
        if self.session is not s:
            return
        try:
            s.load()
        except ShaderDbgError as e:
            self.output(f"error: {e.message} (the last run is kept)", "stderr")
            return
        self.output(f"shaderdbg: saved — {len(s.steps)} steps recorded again at the {s.what}")
        self._restarted(s)


def target_of(args: dict) -> Target:
    """A launch request's arguments as a Target.

    Raises:
        UsageError: an unknown argument or a value of the wrong shape.
    """
    own = set(_LAUNCH) | {"pixel", "stopOnEntry"}
    unknown = sorted(k for k in args if k not in own and k not in _CLIENTS_OWN and not k.startswith("__"))
    if unknown:
        raise UsageError(f"unknown launch argument '{unknown[0]}' (known: {', '.join(sorted(own))}).")
    fields = {field: args[key] for key, field in _LAUNCH.items() if args.get(key) is not None}
    for key in ("set", "vary", "varyY", "textures"):
        if key in args and args[key] is not None and not isinstance(args[key], dict):
            raise UsageError(f"launch argument '{key}' is an object of name -> value (got {args[key]!r}).")
    cwd = args.get("cwd")
    for key in ("shader", "scene", "vert"):
        if key in fields and not isinstance(fields[key], str):
            raise UsageError(f"launch argument '{key}' is a path or a bundled shader's name.")
        if cwd and key in fields and not Path(fields[key]).is_absolute() and (Path(cwd) / fields[key]).exists():
            fields[key] = str(Path(cwd) / fields[key])
    if isinstance(fields.get("size"), list):
        fields["size"] = tuple(fields["size"])
    pixel = args.get("pixel")
    if pixel is not None and not (isinstance(pixel, (list, tuple)) and len(pixel) == 2):
        raise UsageError(f"launch argument 'pixel' is [x, y] (got {pixel!r}).")
    if "vertex" in fields and not isinstance(fields["vertex"], int):
        raise UsageError(f"launch argument 'vertex' is a vertex index (got {fields['vertex']!r}).")
    return Target(pixel=tuple(pixel) if pixel is not None else None, **fields)


def _recorded_only(s: Session, text: str, frame: int) -> bool:
    from . import condition
    try:
        tree = condition.parse(text)
        return condition.is_path(tree) and bool(condition.names(tree) & set(s.scope(frame=frame)))
    except ShaderDbgError:
        return False


def _same_file(a, b: Path) -> bool:
    try:
        return Path(a).resolve() == Path(b).resolve()
    except OSError:
        return False


def _stamps(files) -> tuple:
    out = []
    for f in files:
        try:
            out.append((str(f), f.stat().st_mtime_ns))
        except OSError:
            out.append((str(f), None))
    return tuple(out)
