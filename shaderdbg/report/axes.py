"""What a picture's axes sweep, in words: the swept inputs and their ranges."""

from __future__ import annotations

import numpy as np

from ..pipeline.results import Inspection
from .files import format_number


def axis_labels(insp: Inspection) -> tuple[str | None, str | None]:
    """What x and y sweep, in words for a picture's axes: ``x: v_normal.x -1.0 to 1.0`` (a vector by
    the components that change; several swept inputs joined), or None for an axis that sweeps nothing."""
    out = {"vary-x": [], "vary-y": []}
    legacy = getattr(insp, "legacy", None)
    # a GLSL 1.x shader's built-ins by their own names (gl_TexCoord[0]), never the translation's
    named = legacy.translation.legacy_path if legacy is not None else (lambda path: path)
    for b in insp.scene.bindings.values():
        if b.how not in out or b.ends is None:
            continue
        a, z = (np.atleast_1d(e).astype(np.float64) for e in b.ends)
        changing = [i for i in range(a.size) if a[i] != z[i]] if 1 < a.size <= 4 else []
        if changing:
            out[b.how] += [f"{named(b.path)}.{'xyzw'[i]} {format_number(float(a[i]))} to {format_number(float(z[i]))}"
                           for i in changing]
        else:
            out[b.how].append(f"{named(b.path)} {_numbers(a.tolist())} to {_numbers(z.tolist())}")
    return tuple((f"{axis}: " + "; ".join(out[how])) if out[how] else None
                 for axis, how in (("x", "vary-x"), ("y", "vary-y")))


def _numbers(v) -> str:
    return ", ".join(map(format_number, v)) if isinstance(v, list) else format_number(v)
