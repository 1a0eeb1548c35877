"""The page's debugger on the stepping engine (``debug.Session``): sessions kept in the render worker,
one per pixel and scene, moved by the page's requests; what a stop shows, as JSON-ready dicts."""

from __future__ import annotations

import json
from collections import OrderedDict
from typing import TYPE_CHECKING

from .. import resources
from ..errors import ShaderDbgError, UsageError

if TYPE_CHECKING:
    from ..debug import Session, Stop, Target

#: a page's moves -> the session's methods ("entry", "goto" and "runToLine" are worked out here); the
#: engine itself loads in the worker only (the server checks requests without the GL stack)
MOVES = {"entry": None, "continue": "resume", "reverseContinue": "reverse", "next": "next", "stepIn": "step_in",
         "stepOut": "step_out", "stepBack": "step_back", "goto": None, "runToLine": None}
#: sessions kept (the pixels a page stepped through last), least recently used first
KEPT = 4
_SESSIONS: OrderedDict = OrderedDict()


def request_of(doc: dict) -> dict:
    """The debugger's own fields of a page's request, checked.

    Raises:
        UsageError: a move, position, line, breakpoint, filter or watch of the wrong shape.
    """
    move = doc.get("move") or "entry"
    if move not in MOVES:
        raise UsageError(f"unknown move '{move}' (known: {', '.join(MOVES)}).")
    out = {"move": move, "position": _int_or_none(doc.get("position"), "position"),
           "line": _int_or_none(doc.get("line"), "line")}
    if move == "runToLine" and out["line"] is None:
        raise UsageError("run to line needs the line.")
    bps = doc.get("breakpoints") or []
    if not isinstance(bps, list) or not all(isinstance(b, dict) for b in bps):
        raise UsageError("'breakpoints' is a list of {line, condition}.")
    out["breakpoints"] = [{"line": _int_or_none(b.get("line"), "a breakpoint's line") or 1,
                           "condition": str(b["condition"]) if b.get("condition") else None} for b in bps]
    for key in ("exceptions", "watches"):
        items = doc.get(key) or []
        if not isinstance(items, list) or not all(isinstance(i, str) for i in items):
            raise UsageError(f"'{key}' is a list of strings.")
        out[key] = items
    return out


def debug(inspector, *, shader: str, x: int, y: int, move: str = "entry", position: int | None = None,
          line: int | None = None, breakpoints: list = (), exceptions: list = (), watches: list = (),
          vert: str | None = None, scene: str | None = None, set: dict | None = None, vary: dict | None = None,
          vary_y: dict | None = None, textures: dict | None = None, size: str | None = None) -> dict:
    """One move of the debugger at a pixel.

    Args:
        inspector: the worker's Inspector.
        shader, x, y, vert, scene, set, vary, vary_y, textures, size: the pixel and its scene (as ``trace``).
        move: "entry", "continue", "reverseContinue", "next", "stepIn", "stepOut", "stepBack", "goto"
            (to `position`) or "runToLine" (to `line`'s next run).
        position: the page's cursor (0-based step) the move starts from.
        breakpoints: [{"line", "condition"}]; exceptions: "nan" and/or "discard"; watches: expressions.

    Returns:
        {"position", "reason", "description", "logs", "steps", "stack": [{function, line, iteration}],
        "locals": [{name, type, text}], "watches": [{expression, text, type, source} or {expression,
        error}], "breakpoints": [{line, placed, verified, message, hits}]}.
    """
    from ..debug import Breakpoint, Target
    from ..debug.values import leaf
    target = Target(shader, pixel=(int(x), int(y)), set=dict(set or {}), vary=dict(vary or {}),
                    vary_y=dict(vary_y or {}), textures=dict(textures or {}), size=size, scene=scene, vert=vert)
    s = _session(inspector, target)
    bps = s.set_breakpoints([Breakpoint(b["line"], b.get("condition")) for b in breakpoints])
    s.set_exceptions(exceptions)
    if position is not None:
        s.position = max(-1, min(len(s.steps) - 1, position))
    stop = _moved(s, move, position, line)
    frames = s.stack()
    return {"position": stop.position, "reason": stop.reason, "description": stop.description,
            "logs": list(stop.logs), "steps": len(s.steps),
            "stack": [{"function": f.function, "line": f.line, "iteration": f.iteration} for f in frames],
            "locals": [{"name": n, "type": r.gtype.name, "text": leaf(n, n, r).text} for n, r in s.locals().items()],
            "watches": [_watch(s, w) for w in watches],
            "breakpoints": [{"line": b.line, "placed": b.placed, "verified": b.verified, "message": b.message,
                             "hits": len(b.hits)} for b in bps]}


def _moved(s: Session, move: str, position: int | None, line: int | None) -> Stop:
    from ..debug import Breakpoint, Stop
    if position is None and move in ("continue", "runToLine"):
        s.position = -1                       # not started: run from before the first step
    elif move == "entry" or position is None:
        s.position = s.entry()
        return Stop(s.position, "entry", "the start of the run")
    if move == "goto":
        return s.goto(max(0, position))
    if move == "runToLine":
        kept = s.breakpoints
        s.set_breakpoints([*kept, Breakpoint(line)])
        try:
            return s.resume()
        finally:
            s.set_breakpoints(kept)
    return getattr(s, MOVES[move])()


def _watch(s: Session, expression: str) -> dict:
    try:
        node, source = s.evaluate(expression)
    except ShaderDbgError as e:
        return {"expression": expression, "error": e.message}
    return {"expression": expression, "text": node.text, "type": node.type, "source": source}


def _session(inspector, target: Target) -> Session:
    """The kept session of this pixel and scene, traced again where the shader's text changed."""
    key = json.dumps([target.shader, target.pixel, target.vert, target.scene, target.set, target.vary,
                      target.vary_y, target.textures, target.size], sort_keys=True, default=str)
    s = _SESSIONS.pop(key, None)
    if s is not None and s.trace.source != _text(target.shader):
        s = None
    if s is None:
        from ..debug import Session
        s = Session(target, inspector)
    _SESSIONS[key] = s
    while len(_SESSIONS) > KEPT:
        _SESSIONS.popitem(last=False)
    return s


def _text(shader: str) -> str | None:
    try:
        return resources.load_shader(shader)[1]
    except ShaderDbgError:
        return None


def _int_or_none(value, what: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise UsageError(f"{what} must be a whole number (got {value!r}).")
    return value
