"""Texturing on paper: plain, grayscale (NTSC), sepia, a specular map, fragments discarded by a mask.

Texels are sampled as GL does (linear filtering, repeat), from the RGBA8 pixels the
scene bound; ``compare.texture`` says what a texel may be off by.
"""

from __future__ import annotations

from ..approx import lift
from ..ops import compare, dot, max_, splat, texture, vec
from .lighting import point_directions, spec_power
from .registry import Steps, paper

#: the NTSC luma weights, as the shaders write them (float32 literals)
NTSC = (0.299, 0.587, 0.114)
SEPIA = (1.2, 1.0, 0.8)


@paper("texture")
def plain(s: Steps) -> None:
    """The texel at v_uv."""
    texel = s("texel", texture(s.texture("u_texture"), s["v_uv"]))
    s("frag_color", texel)


def _gray(s: Steps):
    texel = s("texel", texture(s.texture("u_texture"), s["v_uv"]))
    return texel, s("gray", dot(texel.rgb, lift(NTSC)))


@paper("grayscale")
def grayscale(s: Steps) -> None:
    """gray = dot(rgb, (0.299, 0.587, 0.114)) in every channel."""
    texel, gray = _gray(s)
    color = s("color", splat(gray, 3))
    s("frag_color", vec(color, texel.a))


@paper("sepia")
def sepia(s: Steps) -> None:
    """gray · (1.2, 1.0, 0.8): above 1 for bright texels."""
    _, gray = _gray(s)
    tinted = s("sepia", gray * lift(SEPIA))
    s("frag_color", vec(tinted, 1.0))


@paper("specular_map")
def specular_map(s: Steps) -> None:
    """Blinn-Phong with the diffuse colour and the specular coefficient read from textures."""
    normal, light_dir, _, half_vector = point_directions(s, half=True)
    albedo = s("albedo", texture(s.texture("u_diffuse_map"), s["v_uv"]).rgb)
    shine = s("shine", texture(s.texture("u_specular_map"), s["v_uv"]).r)
    n_dot_l = s("n_dot_l", max_(dot(normal, light_dir), 0.0))
    n_dot_h = s("n_dot_h", max_(dot(normal, half_vector), 0.0))
    amb = s("ambient", s["u_ambient"] * albedo)
    lit = s("diffuse", n_dot_l * s["u_light_color"] * albedo)
    power = spec_power(s, n_dot_l, n_dot_h)
    specular = s("specular", power * shine * s["u_light_color"])
    color = s("color", amb + lit + specular)
    s("frag_color", vec(color, 1.0))


@paper("texture_discard")
def texture_discard(s: Steps) -> None:
    """Discarded where the mask's red channel is below u_threshold; the texel elsewhere."""
    coverage = s("coverage", texture(s.texture("u_mask"), s["v_uv"]).r)
    s.discard_if(compare(coverage, "<", s["u_threshold"]))
    texel = s("texel", texture(s.texture("u_texture"), s["v_uv"]))
    s("frag_color", texel)
