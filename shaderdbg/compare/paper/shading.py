"""Shading models on paper: flat, Gouraud and Phong, each with its vertex stage (per vertex) and what it interpolates.

The vertex papers mirror ``shaders/NAME.vert`` line by line; their outputs reach the
fragment papers interpolated as the pair declares them (``pair``): flat from the
provoking vertex, smooth perspective-correct.
"""

from __future__ import annotations

from ..approx import Approx
from ..ops import dot, matvec, max_, normalize, vec
from . import lighting
from .pair import pair
from .registry import Steps


def transformed(v: Steps, world: bool = True) -> tuple[Approx, Approx]:
    """world_position (when `world`), eye_position and clip_position of a vertex; returns (eye, clip)."""
    position = vec(v["a_position"], 1.0)
    if world:
        eye = v("eye_position", matvec(v["u_view"], v("world_position", matvec(v["u_model"], position))))
    else:
        eye = v("eye_position", matvec(v["u_view"], matvec(v["u_model"], position)))
    return eye, v("clip_position", matvec(v["u_projection"], eye))


def eye_normal(v: Steps, name: str = "normal") -> Approx:
    """normalize(u_normal_matrix · a_normal): the unit normal in eye space."""
    return v(name, normalize(matvec(v["u_normal_matrix"], v["a_normal"])))


def passed_colour(s: Steps) -> None:
    """The fragment stage of flat and Gouraud shading: the colour as it arrives."""
    color = s("color", s["v_color"])
    s("frag_color", vec(color, 1.0))


@pair("flat_shading", fragment=passed_colour, modes={"v_color": "flat"})
def flat_shading(v: Steps) -> Approx:
    """Flat shading: ambient + Lambert diffuse per vertex, handed on flat (the provoking vertex's)."""
    _, clip = transformed(v)
    normal = eye_normal(v)
    light_dir = v("light_dir", normalize(-v["u_light_direction"]))
    n_dot_l = v("n_dot_l", max_(dot(normal, light_dir), 0.0))
    ambient = v("ambient", v["u_ambient"] * v["u_diffuse_color"])
    diffuse = v("diffuse", n_dot_l * v["u_light_color"] * v["u_diffuse_color"])
    v("v_color", ambient + diffuse)
    return clip


@pair("gouraud", fragment=passed_colour, modes={"v_color": "smooth"})
def gouraud(v: Steps) -> Approx:
    """Gouraud shading: the Blinn-Phong colour of a point light per vertex, interpolated."""
    eye, clip = transformed(v)
    normal = eye_normal(v)
    light_dir = v("light_dir", normalize(v["u_light_position"] - eye.xyz))
    view_dir = v("view_dir", normalize(-eye.xyz))
    half_vector = v("half_vector", normalize(light_dir + view_dir))
    n_dot_l = v("n_dot_l", max_(dot(normal, light_dir), 0.0))
    n_dot_h = v("n_dot_h", max_(dot(normal, half_vector), 0.0))
    power = lighting.spec_power(v, n_dot_l, n_dot_h)
    ambient = v("ambient", v["u_ambient"] * v["u_diffuse_color"])
    diffuse = v("diffuse", n_dot_l * v["u_light_color"] * v["u_diffuse_color"])
    specular = v("specular", power * v["u_light_color"] * v["u_specular_color"])
    v("v_color", ambient + diffuse + specular)
    return clip


@pair("phong_shading", fragment=lighting.phong, modes={"v_position": "smooth", "v_normal": "smooth"})
def phong_shading(v: Steps) -> Approx:
    """Phong shading: position and normal into eye space per vertex, phong.frag's lighting per fragment."""
    eye, clip = transformed(v)
    v("v_position", eye.xyz)
    v("v_normal", matvec(v["u_normal_matrix"], v["a_normal"]))
    return clip
