"""One stepping engine over a recorded trace: a debugging session is a cursor over a pixel's run.

    from shaderdbg.debug import Session, Target
    s = Session(Target("my.frag", pixel=(3, 4), set={"u_gain": "2"}))
    s.set_breakpoints([Breakpoint(7, condition="sq > 1.0")])
    stop = s.resume()                     # to the next breakpoint, NaN, discard or data change
    s.stack(), s.locals(0), s.evaluate("x * 2.0")
    s.step_back()

The Debug Adapter Protocol server (``debug.adapter``) and any other face drive this one module; it
knows no protocol.
"""

from .breakpoints import Breakpoint
from .session import Session, Stop
from .target import Target

__all__ = ["Breakpoint", "Session", "Stop", "Target"]
