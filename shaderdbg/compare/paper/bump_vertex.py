"""Bump mapping on paper, the vertex stages: T, B, N from the mesh, the light (and eye) moved into tangent space.

Each feeds a fragment paper of ``bump.py`` with its outputs interpolated (``pair``):
a point light the lab's ``bump_map``, a directional one ``bump_textured``, a spot light
``bump_spot``.
"""

from __future__ import annotations

from ..approx import Approx
from ..ops import cross, dot, matvec, normalize, transpose, vec
from . import bump
from .pair import pair
from .registry import Steps
from .shading import eye_normal, transformed


def tangent_frame(v: Steps, names=("normal", "tangent", "bitangent")) -> tuple[Approx, Approx, Approx]:
    """N and T through the normal matrix, normalised, and B = cross(N, T) · the tangent's handedness; returns (T, B, N)."""
    normal = eye_normal(v, names[0])
    tangent = v(names[1], normalize(matvec(v["u_normal_matrix"], v["a_tangent"].xyz)))
    bitangent = v(names[2], cross(normal, tangent) * v["a_tangent"].w)
    return tangent, bitangent, normal


def into_tangent_space(x: Approx, t: Approx, b: Approx, n: Approx) -> Approx:
    """(x·T, x·B, x·N), the lab's LightDir.x, .y, .z."""
    return vec(dot(x, t), dot(x, b), dot(x, n))


SMOOTH = "smooth"


@pair("bump_point", fragment=bump.bump_map,
      modes={"v_uv": SMOOTH, "v_light_dir": SMOOTH, "v_eye_dir": SMOOTH, "v_color": SMOOTH})
def bump_point(v: Steps) -> Approx:
    """The lab's vertex stage: a point light and the eye into tangent space, for bump_map.frag."""
    eye, clip = transformed(v)
    t, b, n = tangent_frame(v)
    to_light = v("to_light", v["u_light_position"] - eye.xyz)
    to_eye = v("to_eye", -eye.xyz)
    v("v_light_dir", into_tangent_space(to_light, t, b, n))
    v("v_eye_dir", into_tangent_space(to_eye, t, b, n))
    v("v_uv", v["a_uv"])
    v("v_color", v["u_color"])
    return clip


@pair("bump_directional", fragment=bump.bump_textured, modes={"v_uv": SMOOTH, "v_light_dir": SMOOTH})
def bump_directional(v: Steps) -> Approx:
    """A directional light into tangent space by the handout's M_wt (rows T, B, N), for bump_textured.frag."""
    _, clip = transformed(v, world=False)
    t, b, n = tangent_frame(v)
    to_tangent = v("to_tangent", transpose(vec(t, b, n), 3))
    to_light = v("to_light", -v["u_light_direction"])
    v("v_light_dir", matvec(to_tangent, to_light))
    v("v_uv", v["a_uv"])
    return clip


@pair("bump_spot", fragment=bump.bump_spot, modes={"v_uv": SMOOTH, "v_light_dir": SMOOTH, "v_spot_dir": SMOOTH})
def bump_spot(v: Steps) -> Approx:
    """A spot light's direction and axis into tangent space, for bump_spot.frag."""
    eye = v("eye_position", matvec(v["u_view"], matvec(v["u_model"], vec(v["a_position"], 1.0))))
    clip = matvec(v["u_projection"], eye)
    t, b, n = tangent_frame(v, ("n", "t", "b"))
    to_light = v("to_light", v["u_light_position"] - eye.xyz)
    v("v_light_dir", into_tangent_space(to_light, t, b, n))
    v("v_spot_dir", into_tangent_space(v["u_spot_direction"], t, b, n))
    v("v_uv", v["a_uv"])
    return clip
