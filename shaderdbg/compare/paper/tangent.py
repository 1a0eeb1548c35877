"""Tangent space on paper: the lab's step-by-step face tangent and its per-triangle formula, slip included.

The worked example of the handout: V1 (0, 20, 0) uv (0, 0), V2 (20, 20, 0) uv (1, 0),
V3 (0, 0, 0) uv (0, 1) give T = (1, 0, 0), N = (0, 0, −1), B = (0, 1, 0) and
M_wt = diag(1, 1, −1).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from ...errors import BadValue

_NUMBER = r"\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\s*"
_VERTEX = re.compile(rf"^({_NUMBER}),({_NUMBER}),({_NUMBER}):({_NUMBER}),({_NUMBER})$")


@dataclass(frozen=True)
class Vertex:
    """A triangle corner: position (x, y, z) and texture coordinate (u, v)."""

    position: np.ndarray
    uv: np.ndarray


def parse_vertex(text: str) -> Vertex:
    """'x,y,z:u,v' -> Vertex.

    Raises:
        BadValue: not five numbers in that shape.
    """
    m = _VERTEX.match(str(text))
    if not m:
        raise BadValue(f"bad vertex '{text}': expected x,y,z:u,v, e.g. 0,20,0:0,0.")
    x, y, z, u, v = (float(g) for g in m.groups())
    return Vertex(np.array([x, y, z]), np.array([u, v]))


@dataclass
class FaceTangent:
    """The handout's five steps for one face (float64).

    Attributes:
        e21, e31: edge vectors V2 − V1 and V3 − V1, xyz and uv.
        edge: which edge gave T ("E21", or "E31" where E21.u is 0).
        t_raw, t: T = E.xyz / E.u, then normalised.
        n_raw, n: N = E21 × E31, then normalised.
        b: B = T × N.
        m_wt: the world-to-tangent matrix, rows T, B, N.
        notes: what went wrong, if anything (a triangle without a u direction, a degenerate one).
    """

    e21: tuple[np.ndarray, np.ndarray]
    e31: tuple[np.ndarray, np.ndarray]
    edge: str
    t_raw: np.ndarray
    t: np.ndarray
    n_raw: np.ndarray
    n: np.ndarray
    b: np.ndarray
    m_wt: np.ndarray
    notes: list[str]


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def face_tangent(v1: Vertex, v2: Vertex, v3: Vertex) -> FaceTangent:
    """The lab's step-by-step tangent space of a face.

    Step 1 edges E21 = V2 − V1 and E31 = V3 − V1; step 2 T = E21.xyz / E21.u (E31 when
    E21.u is 0), normalised; step 3 N = E21 × E31, normalised; step 4 B = T × N;
    step 5 M_wt with rows T, B, N. (Step 2 is the handout's shortcut: exact when that
    edge has no v change; ``triangle_tangent`` is the general formula.)

    Returns:
        Every intermediate; non-finite values (and a note) where the face has none.
    """
    notes = []
    e21 = (v2.position - v1.position, v2.uv - v1.uv)
    e31 = (v3.position - v1.position, v3.uv - v1.uv)
    edge, (xyz, uv) = ("E21", e21) if e21[1][0] != 0 else ("E31", e31)
    with np.errstate(divide="ignore", invalid="ignore"):
        if uv[0] == 0:
            notes.append("u does not change along E21 or E31: T is undefined.")
        t_raw = xyz / uv[0]
        t = _unit(t_raw)
        n_raw = np.cross(e21[0], e31[0])
        if not np.any(n_raw):
            notes.append("the edges are parallel (a degenerate triangle): N is undefined.")
        n = _unit(n_raw)
        b = np.cross(t, n)
    return FaceTangent(e21, e31, edge, t_raw, t, n_raw, n, b, np.stack([t, b, n]), notes)


@dataclass
class TriangleTangent:
    """The handout's ``generatTangent`` (float32, as its C code computes).

    Attributes:
        v1, v2: p[2] − p[1] and p[3] − p[1].
        st1, st2: the texture-coordinate edges.
        det: st1.s·st2.t − st2.s·st1.t.
        coef: 1 / det (inf when det is 0).
        tangent: coef · (v1·st2.t − v2·st1.t).
        as_printed: True when st2 repeats s[2], as the handout prints it.
    """

    v1: np.ndarray
    v2: np.ndarray
    st1: np.ndarray
    st2: np.ndarray
    det: np.float32
    coef: np.float32
    tangent: np.ndarray
    as_printed: bool


def triangle_tangent(p1: Vertex, p2: Vertex, p3: Vertex, as_printed: bool = False) -> TriangleTangent:
    """The handout's per-triangle tangent, corrected — or, with `as_printed`, with its slip.

    The handout computes ``st2`` from ``s[2]`` again (a copy-paste of ``st1``), so its
    determinant is 0 and ``coef = 1/0`` is inf; inf · 0 then makes every component NaN.
    The corrected code takes ``st2`` from ``s[3]``.

    Returns:
        Every intermediate, in float32; Inf/NaN as the C code would produce them.
    """
    f = np.float32
    pos = [v.position.astype(f) for v in (p1, p2, p3)]
    tex = [v.uv.astype(f) for v in (p1, p2, p3)]
    v1, v2 = pos[1] - pos[0], pos[2] - pos[0]
    st1 = tex[1] - tex[0]
    st2 = (tex[1] - tex[0]) if as_printed else (tex[2] - tex[0])
    with np.errstate(divide="ignore", invalid="ignore"):
        det = f(st1[0] * st2[1] - st2[0] * st1[1])
        coef = f(1) / det
        tangent = (coef * ((v1 * st2[1]) + (v2 * -st1[1]))).astype(f)
    return TriangleTangent(v1, v2, st1, st2, det, coef, tangent, as_printed)
