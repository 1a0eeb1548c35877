"""Bump mapping on paper, the fragment stages: normal map, textured surface, procedural and height-map bumps, a spot light.

Everything is in tangent space, where the unbumped normal is (0, 0, 1); the light
and eye directions arrive as inputs, held, or interpolated from the vertex stages of
``bump_vertex.py``.
"""

from __future__ import annotations

from ..approx import Approx, lift
from ..ops import clamp, compare, dot, fract, inversesqrt, max_, normalize, pow_, select, texture, texture_size, vec
from .registry import Steps, paper


def _mapped_normal(s: Steps) -> Approx:
    """bump_texel, bump_normal = (c − 0.5)·2 and its normalised normal."""
    bump_texel = s("bump_texel", texture(s.texture("u_normal_map"), s["v_uv"]).rgb)
    bump_normal = s("bump_normal", (bump_texel - 0.5) * 2.0)
    return s("normal", normalize(bump_normal))


@paper("bump_map")
def bump_map(s: Steps) -> None:
    """The lab's fragment stage: a normal map, diffuse and a Blinn-Phong highlight in tangent space."""
    normal = _mapped_normal(s)
    light_vec = s("light_vec", normalize(s["v_light_dir"]))
    eye_vec = s("eye_vec", normalize(s["v_eye_dir"]))
    half_vec = s("half_vec", normalize(light_vec + eye_vec))
    diffuse = s("diffuse", max_(dot(light_vec, normal), 0.0))
    n_dot_h = s("n_dot_h", max_(dot(normal, half_vec), 0.0))
    power = s("spec_power", select(compare(diffuse, ">", 0.0), pow_(n_dot_h, s["u_shininess"]), 0.0))
    color = s("color", diffuse * s["v_color"].rgb + power * s["u_specular_color"])
    s("frag_color", vec(color, s["v_color"].a))


@paper("bump_textured")
def bump_textured(s: Steps) -> None:
    """A normal map on a textured surface: ambient + diffuse of the colour map."""
    albedo = s("albedo", texture(s.texture("u_color_map"), s["v_uv"]).rgb)
    normal = _mapped_normal(s)
    light_vec = s("light_vec", normalize(s["v_light_dir"]))
    diffuse = s("diffuse", max_(dot(light_vec, normal), 0.0))
    amb = s("ambient", s["u_ambient"] * albedo)
    lit = s("lit", diffuse * albedo)
    color = s("color", amb + lit)
    s("frag_color", vec(color, 1.0))


def bump_spot(s: Steps) -> None:
    """A normal map lit by a spot light whose direction and axis arrive in tangent space (bump_spot's fragment stage)."""
    normal = _mapped_normal(s)
    light_vec = s("light_vec", normalize(s["v_light_dir"]))
    spot_axis = s("spot_axis", normalize(s["v_spot_dir"]))
    spot_dot = s("spot_dot", dot(-light_vec, spot_axis))
    arc = s["u_spot_arc"]
    factor = s("spot_factor", clamp((spot_dot - arc) / (1.0 - arc), 0.0, 1.0))
    diffuse = s("diffuse", max_(dot(light_vec, normal), 0.0) * factor)
    color = s("color", diffuse * s["u_surface_color"])
    s("frag_color", vec(color, 1.0))


def _diffuse_tail(s: Steps, normal: Approx) -> None:
    light_vec = s("light_vec", normalize(s["v_light_dir"]))
    diffuse = s("diffuse", max_(dot(normal, light_vec), 0.0))
    color = s("color", diffuse * s["u_surface_color"])
    s("frag_color", vec(color, 1.0))


@paper("bump_procedural")
def bump_procedural(s: Steps) -> None:
    """Round bumps on a grid, from the texture coordinate alone."""
    cell = s("cell", s["u_bump_density"] * s["v_uv"])
    offset = s("offset", fract(cell) - lift((0.5, 0.5)))
    dist2 = s("dist2", dot(offset, offset))
    lean = s("lean", inversesqrt(dist2 + 1.0))
    on_bump = compare(dist2, "<", s["u_bump_size"])
    slope = s("slope", select(on_bump, offset, lift((0.0, 0.0))))
    scale = s("scale", select(on_bump, lean, 1.0))
    _diffuse_tail(s, s("normal", vec(slope, 1.0) * scale))


@paper("bump_height")
def bump_height(s: Steps) -> None:
    """Normals from a height map's central differences."""
    heights = s.texture("u_height_map")
    texel_size = s("texel_size", 1.0 / texture_size(heights))
    uv = s["v_uv"]
    left = s("height_left", texture(heights, uv - vec(texel_size.x, 0.0)).r)
    right = s("height_right", texture(heights, uv + vec(texel_size.x, 0.0)).r)
    down = s("height_down", texture(heights, uv - vec(0.0, texel_size.y)).r)
    up = s("height_up", texture(heights, uv + vec(0.0, texel_size.y)).r)
    slope = s("slope", vec(right - left, up - down) * s["u_bump_scale"])
    _diffuse_tail(s, s("normal", normalize(vec(-slope, 1.0))))
