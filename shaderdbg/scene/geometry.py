"""The least geometry that drives a vertex stage: small meshes, their tangents, and barycentric interpolation."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadValue

MESHES = ("triangle", "quad", "plane", "cube", "sphere")


@dataclass
class Mesh:
    """Indexed triangles with every attribute a lab vertex shader may read.

    Attributes:
        positions: (N, 3) object-space positions.
        normals: (N, 3) unit normals.
        uvs: (N, 2) texture coordinates.
        indices: (M, 3) vertex indices, counter-clockwise seen from outside.
        tangents: (N, 4) per-vertex tangents, handedness in w (computed on demand).
        given: positions (and uvs) given per vertex by the user; the normals are their faces'.
    """

    name: str
    positions: np.ndarray
    normals: np.ndarray
    uvs: np.ndarray
    indices: np.ndarray
    _tangents: np.ndarray | None = field(default=None, repr=False)
    given: bool = False

    @property
    def count(self) -> int:
        return len(self.positions)

    @property
    def tangents(self) -> np.ndarray:
        if self._tangents is None:
            self._tangents = vertex_tangents(self.positions, self.normals, self.uvs, self.indices)
        return self._tangents

    def semantic(self, name: str) -> np.ndarray:
        """The per-vertex array for a semantic: "position", "normal", "uv", "tangent" or "color"
        (opaque white: a generated mesh has no colours, and white leaves a colour product unchanged)."""
        return {"position": lambda: self.positions, "normal": lambda: self.normals,
                "uv": lambda: self.uvs, "tangent": lambda: self.tangents,
                "color": lambda: np.ones((self.count, 4))}[name]()


#: the most subdivisions of the plane and the sphere (checked before any mesh is built)
MAX_DETAIL = 512


@functools.lru_cache(maxsize=16)
def mesh(name: str, detail: int = 16) -> Mesh:
    """A generated mesh by name (cached: its arrays are read-only).

    Args:
        name: "triangle" (one, covering the lower-left half of the frame), "quad" (the whole
            frame), "plane" (a detail×detail grid over the frame), "cube" (side 1, 24
            vertices), "sphere" (radius 0.8, detail rings × 2·detail segments).
        detail: subdivisions for plane and sphere.

    Raises:
        BadValue: an unknown name or a detail outside 1 to ``MAX_DETAIL``.
    """
    if not 1 <= detail <= MAX_DETAIL:
        raise BadValue(f"mesh detail must be 1 to {MAX_DETAIL} (got {detail}); a sphere of detail "
                       f"{MAX_DETAIL} has {(MAX_DETAIL + 1) * (2 * MAX_DETAIL + 1)} vertices.")
    builders = {"triangle": _triangle, "quad": lambda d: _plane(1, "quad"), "plane": _plane,
                "cube": _cube, "sphere": _sphere}
    if name not in builders:
        raise BadValue(f"unknown mesh '{name}' (known: {', '.join(MESHES)}).")
    m = builders[name](detail)
    for array in (m.positions, m.normals, m.uvs, m.indices):
        array.setflags(write=False)
    return m


def _triangle(_detail) -> Mesh:
    positions = np.array([[-1, -1, 0], [1, -1, 0], [-1, 1, 0]], np.float64)
    uvs = np.array([[0, 0], [1, 0], [0, 1]], np.float64)
    normals = np.tile([0.0, 0.0, 1.0], (3, 1))
    return Mesh("triangle", positions, normals, uvs, np.array([[0, 1, 2]]))


def _plane(detail: int, name: str = "plane") -> Mesh:
    n = detail + 1
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    uvs = np.stack([u.ravel(), v.ravel()], -1)
    positions = np.concatenate([uvs * 2 - 1, np.zeros((n * n, 1))], -1)
    normals = np.tile([0.0, 0.0, 1.0], (n * n, 1))
    i = np.arange(detail)
    a = (i[:, None] * n + i[None, :]).ravel()            # lower-left corner of each cell
    tris = np.concatenate([np.stack([a, a + 1, a + n + 1], -1), np.stack([a, a + n + 1, a + n], -1)])
    return Mesh(name, positions, normals, uvs, tris)


def _cube(_detail) -> Mesh:
    positions, normals, uvs, tris = [], [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            nrm = np.zeros(3)
            nrm[axis] = sign
            # two axes spanning the face, ordered so the face winds counter-clockwise outside
            u_axis, v_axis = np.roll(np.eye(3), -1, 0)[axis] * sign, np.roll(np.eye(3), -2, 0)[axis]
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append(0.5 * (nrm + du * u_axis + dv * v_axis))
                normals.append(nrm)
                uvs.append(((du + 1) / 2, (dv + 1) / 2))
            tris += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return Mesh("cube", np.array(positions), np.array(normals), np.array(uvs, np.float64), np.array(tris))


def _sphere(detail: int) -> Mesh:
    rings, segments = detail, 2 * detail
    theta = np.linspace(0, np.pi, rings + 1)           # from the north pole down
    phi = np.linspace(0, 2 * np.pi, segments + 1)       # a seam column repeats for the uvs
    t, p = np.meshgrid(theta, phi, indexing="ij")
    normals = np.stack([np.sin(t) * np.cos(p), np.cos(t), -np.sin(t) * np.sin(p)], -1).reshape(-1, 3)
    uvs = np.stack([p / (2 * np.pi), 1 - t / np.pi], -1).reshape(-1, 2)
    row = segments + 1
    r, s = np.meshgrid(np.arange(rings), np.arange(segments), indexing="ij")
    a = (r * row + s).ravel()
    tris = np.concatenate([np.stack([a, a + row, a + row + 1], -1), np.stack([a, a + row + 1, a + 1], -1)])
    p = normals[tris]
    keep = np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=-1) > 1e-12
    tris = tris[keep]                       # the poles' fans lose a corner...
    used = np.unique(tris)                  # ...and a pole copy no triangle uses goes too
    remap = np.full(len(normals), -1)
    remap[used] = np.arange(len(used))
    return Mesh("sphere", 0.8 * normals[used], normals[used], uvs[used], remap[tris])


def face_tangents(positions: np.ndarray, uvs: np.ndarray, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The per-triangle tangent and bitangent (the lab's method, not normalised).

    For edges E1 = P2 − P1, E2 = P3 − P1 with texture deltas (s1, t1), (s2, t2):
    T = (t2·E1 − t1·E2)·r and B = (s1·E2 − s2·E1)·r with r = 1 / (s1·t2 − s2·t1).
    A triangle whose uvs are degenerate (r infinite) yields Inf/NaN, shown, not hidden.

    Returns:
        (T, B), each (M, 3).
    """
    p = positions[indices]
    w = uvs[indices]
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    d1, d2 = w[:, 1] - w[:, 0], w[:, 2] - w[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        r = 1.0 / (d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1])
        t = (d2[:, 1, None] * e1 - d1[:, 1, None] * e2) * r[:, None]
        b = (d1[:, 0, None] * e2 - d2[:, 0, None] * e1) * r[:, None]
    return t, b


def vertex_tangents(positions, normals, uvs, indices) -> np.ndarray:
    """Per-vertex tangents by averaging the faces' (Lengyel): Gram-Schmidt against the normal,
    handedness in w (+1 when (N × T) points along the bitangent, else −1).

    Returns:
        (N, 4) float64.
    """
    t_face, b_face = face_tangents(positions, uvs, indices)
    finite = np.isfinite(t_face).all(-1) & np.isfinite(b_face).all(-1)
    t_sum = np.zeros_like(positions, dtype=np.float64)
    b_sum = np.zeros_like(positions, dtype=np.float64)
    for k in range(3):
        np.add.at(t_sum, indices[finite, k], t_face[finite])
        np.add.at(b_sum, indices[finite, k], b_face[finite])
    n = normals
    t = t_sum - n * (n * t_sum).sum(-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = t / np.linalg.norm(t, axis=-1, keepdims=True)
    w = np.where((np.cross(n, t) * b_sum).sum(-1) < 0, -1.0, 1.0)
    return np.concatenate([t, w[:, None]], -1)


def barycentric(clip: np.ndarray, size: tuple[int, int]) -> np.ndarray | None:
    """One triangle's barycentric coordinates at every pixel centre, in window space.

    Args:
        clip: (3, 4) the corners' clip-space positions (gl_Position).
        size: (W, H).

    Returns:
        (H, W, 3) float64, signed: all three ≥ 0 inside the triangle (or on its edges), one
        negative outside; None for a triangle of no area in window space.
    """
    w, h = size
    ndc = clip[:, :3] / clip[:, 3:4]
    a, b, c = np.stack([(ndc[:, 0] + 1) * w / 2, (ndc[:, 1] + 1) * h / 2], -1)
    xs, ys = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    if area == 0:
        return None
    l1 = ((c[0] - b[0]) * (ys - b[1]) - (c[1] - b[1]) * (xs - b[0])) / area
    l2 = ((a[0] - c[0]) * (ys - c[1]) - (a[1] - c[1]) * (xs - c[0])) / area
    return np.stack([l1, l2, 1 - l1 - l2], -1)


def weights(lam: np.ndarray, clip: np.ndarray, mode: str = "smooth", provoking: str = "last") -> np.ndarray:
    """How much of each corner's value a pixel receives, as GL's interpolation qualifiers say.

    Args:
        lam: (H, W, 3) window-space barycentric coordinates (``barycentric``).
        clip: (3, 4) the corners' clip-space positions.
        mode: "smooth" (λ/w renormalised: perspective-correct), "noperspective" (λ) or "flat".
        provoking: the corner a flat value comes from: "last" (GL's default) or "first".

    Returns:
        (H, W, 3) weights that sum to 1 (one-hot for flat).
    """
    if mode == "flat":
        out = np.zeros_like(lam)
        out[..., 2 if provoking == "last" else 0] = 1.0
        return out
    if mode == "smooth":
        lam = lam / clip[:, 3]
        lam = lam / lam.sum(-1, keepdims=True)
    return lam


def interpolate(clip: np.ndarray, indices: np.ndarray, values: np.ndarray, size: tuple[int, int],
                mode: str = "smooth", provoking: str = "last", strict: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """What GL's rasterizer hands the fragment stage, worked out on paper.

    Pixel centres are tested against each triangle in window space; the last triangle
    that covers a pixel wins (as with no depth test). A centre exactly on an edge is
    the implementation's choice in GL (one triangle gets it): `strict` leaves such
    pixels out, otherwise they count as inside.

    Args:
        clip: (N, 4) clip-space positions (gl_Position).
        indices: (M, 3) triangles.
        values: (N, C) per-vertex values of one output.
        size: (W, H).
        mode: "smooth" (perspective-correct), "noperspective" (linear in window space) or "flat".
        provoking: which vertex a flat value comes from: "last" (GL's default) or "first".

    Returns:
        (H, W, C) interpolated values (NaN where no triangle covers the pixel) and an (H, W) coverage mask.
    """
    w, h = size
    out = np.full((h, w, values.shape[1]), np.nan)
    covered = np.zeros((h, w), bool)
    for tri in indices:
        lam = barycentric(clip[tri], size)
        if lam is None:
            continue
        l1, l2, l3 = lam[..., 0], lam[..., 1], lam[..., 2]
        inside = (l1 > 0) & (l2 > 0) & (l3 > 0) if strict else (l1 >= 0) & (l2 >= 0) & (l3 >= 0)
        if mode == "flat":
            v = values[tri[-1] if provoking == "last" else tri[0]]
            out[inside] = v
        else:
            lam = weights(lam, clip[tri], mode)
            out[inside] = (lam[inside][:, :, None] * values[tri][None]).sum(1)
        covered |= inside
    return out, covered
