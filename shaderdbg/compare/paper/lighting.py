"""Lighting on paper: ambient, diffuse, Phong and Blinn-Phong, point and spot lights, emission, the review sum.

Each function mirrors its shader in ``shaders/`` line by line: one ``s(name, …)``
per named step, the same operations in the same order.
"""

from __future__ import annotations

from ..approx import Approx
from ..ops import clamp, compare, dot, length, max_, normalize, pow_, reflect, select, vec
from .registry import Steps, paper


@paper("ambient")
def ambient(s: Steps) -> None:
    """I_a = G_a·M_a + L_a·M_a."""
    global_term = s("global_term", s["u_global_ambient"] * s["u_material_ambient"])
    light_term = s("light_term", s["u_light_ambient"] * s["u_material_ambient"])
    total = s("ambient", global_term + light_term)
    s("frag_color", vec(total, 1.0))


def directional(s: Steps) -> Approx:
    """normal, light_dir and n_dot_l of a directional light (``u_light_direction``); returns n_dot_l."""
    normal = s("normal", normalize(s["v_normal"]))
    light_dir = s("light_dir", normalize(-s["u_light_direction"]))
    return s("n_dot_l", max_(dot(normal, light_dir), 0.0))


@paper("diffuse")
def diffuse(s: Steps) -> None:
    """max(N·L, 0)·L_d·M_d from a directional light."""
    n_dot_l = directional(s)
    lit = s("diffuse", n_dot_l * s["u_light_diffuse"] * s["u_material_diffuse"])
    s("frag_color", vec(lit, 1.0))


@paper("emission")
def emission(s: Steps) -> None:
    """emission + ambient + diffuse from a directional light."""
    n_dot_l = directional(s)
    amb = s("ambient", s["u_ambient"] * s["u_diffuse_color"])
    lit = s("diffuse", n_dot_l * s["u_light_color"] * s["u_diffuse_color"])
    color = s("color", s["u_emission"] + amb + lit)
    s("frag_color", vec(color, 1.0))


def point_directions(s: Steps, half: bool) -> tuple[Approx, Approx, Approx, Approx]:
    """normal, light_dir, view_dir and half_vector (Blinn) or reflect_dir (Phong) for a point light."""
    normal = s("normal", normalize(s["v_normal"]))
    light_dir = s("light_dir", normalize(s["u_light_position"] - s["v_position"]))
    view_dir = s("view_dir", normalize(s["u_eye_position"] - s["v_position"]))
    if half:
        return normal, light_dir, view_dir, s("half_vector", normalize(light_dir + view_dir))
    return normal, light_dir, view_dir, s("reflect_dir", reflect(-light_dir, normal))


def spec_power(s: Steps, n_dot_l: Approx, cosine: Approx) -> Approx:
    """``n_dot_l > 0.0 ? pow(cosine, u_shininess) : 0.0``: no highlight on the unlit side."""
    return s("spec_power", select(compare(n_dot_l, ">", 0.0), pow_(cosine, s["u_shininess"]), 0.0))


def _reflection_model(s: Steps, half: bool) -> None:
    """ambient + diffuse + specular from a point light, with (N·H)^s (half) or (R·V)^s."""
    normal, light_dir, view_dir, other = point_directions(s, half)
    n_dot_l = s("n_dot_l", max_(dot(normal, light_dir), 0.0))
    if half:
        cosine = s("n_dot_h", max_(dot(normal, other), 0.0))
    else:
        cosine = s("r_dot_v", max_(dot(other, view_dir), 0.0))
    amb = s("ambient", s["u_ambient"] * s["u_diffuse_color"])
    lit = s("diffuse", n_dot_l * s["u_light_color"] * s["u_diffuse_color"])
    power = spec_power(s, n_dot_l, cosine)
    specular = s("specular", power * s["u_light_color"] * s["u_specular_color"])
    color = s("color", amb + lit + specular)
    s("frag_color", vec(color, 1.0))


@paper("phong")
def phong(s: Steps) -> None:
    """The Phong reflection model per fragment: specular (R·V)^s."""
    _reflection_model(s, half=False)


@paper("blinn_phong")
def blinn_phong(s: Steps) -> None:
    """Blinn-Phong: specular (N·H)^s with the half vector."""
    _reflection_model(s, half=True)


@paper("point_light")
def point_light(s: Steps) -> None:
    """A point light with distance attenuation 1 / (k_c + k_l·d + k_q·d²)."""
    normal = s("normal", normalize(s["v_normal"]))
    to_light = s("to_light", s["u_light_position"] - s["v_position"])
    d = s("light_distance", length(to_light))
    light_dir = s("light_dir", to_light / d)
    k = s["u_attenuation"]
    falloff = s("falloff", k.x + k.y * d + k.z * d * d)
    attenuation = s("attenuation", 1.0 / falloff)
    n_dot_l = s("n_dot_l", max_(dot(normal, light_dir), 0.0))
    amb = s("ambient", s["u_ambient"] * s["u_diffuse_color"])
    lit = s("diffuse", attenuation * n_dot_l * s["u_light_color"] * s["u_diffuse_color"])
    color = s("color", amb + lit)
    s("frag_color", vec(color, 1.0))


@paper("spot_light")
def spot_light(s: Steps) -> None:
    """A spot light: the hard cut-off at spot_arc and the smooth roll-off."""
    normal = s("normal", normalize(s["v_normal"]))
    light_dir = s("light_dir", normalize(s["u_light_position"] - s["v_position"]))
    n_dot_l = s("n_dot_l", max_(dot(normal, light_dir), 0.0))
    spot_dir = s("spot_dir", normalize(s["u_spot_target"] - s["u_light_position"]))
    to_surface = s("dir_to_surface", normalize(s["v_position"] - s["u_light_position"]))
    spot_dot = s("spot_dot", dot(spot_dir, to_surface))
    arc = s["u_spot_arc"]
    cutoff = s("spot_cutoff", select(compare(spot_dot, "<", arc), 0.0, 1.0))
    ramp = s("spot_ramp", (spot_dot - arc) / (1.0 - arc))
    rolloff = s("spot_rolloff", clamp(ramp, 0.0, 1.0))
    factor = s("spot_factor", select(compare(s["u_smooth"], "!=", 0.0), rolloff, cutoff))
    amb = s("ambient", s["u_ambient"] * s["u_diffuse_color"])
    lit = s("diffuse", factor * n_dot_l * s["u_light_color"] * s["u_diffuse_color"])
    color = s("color", amb + lit)
    s("frag_color", vec(color, 1.0))


@paper("light_review")
def light_review(s: Steps) -> None:
    """emission + global ambient + Σ attenuation·spotlight·(ambient + diffuse + specular), three lights."""
    normal = s("normal", normalize(s["v_normal"]))
    view_dir = s("view_dir", normalize(s["u_eye_position"] - s["v_position"]))
    global_term = s("global_term", s["u_global_ambient"] * s["u_ambient_color"])
    total = s("total", s["u_emission"] + global_term)
    for i in range(3):
        light = f"u_lights[{i}]."
        position = s[light + "position"]
        to_light = s("to_light", position.xyz - s["v_position"] * position.w)
        d = s("light_distance", length(to_light))
        light_dir = s("light_dir", to_light / d)
        k = s("k", s[light + "attenuation"])
        falloff = s("falloff", k.x + k.y * d + k.z * d * d)
        attenuation = s("attenuation", select(compare(position.w, "==", 0.0), 1.0, 1.0 / falloff))
        spot_axis = s("spot_axis", normalize(s[light + "spot_direction"]))
        spot_dot = s("spot_dot", dot(-light_dir, spot_axis))
        arc = s("arc", s[light + "spot_arc"])
        ramp = s("spot_ramp", (spot_dot - arc) / (1.0 - arc))
        spotlight = s("spotlight", select(compare(arc, "<=", -1.0), 1.0, clamp(ramp, 0.0, 1.0)))
        half_vector = s("half_vector", normalize(light_dir + view_dir))
        n_dot_l = s("n_dot_l", max_(dot(normal, light_dir), 0.0))
        n_dot_h = s("n_dot_h", max_(dot(normal, half_vector), 0.0))
        power = spec_power(s, n_dot_l, n_dot_h)
        amb = s("ambient", s[light + "ambient"] * s["u_ambient_color"])
        lit = s("diffuse", n_dot_l * s[light + "diffuse"] * s["u_diffuse_color"])
        specular = s("specular", power * s[light + "specular"] * s["u_specular_color"])
        contribution = s("contribution", attenuation * spotlight * (amb + lit + specular))
        total = s("total", total + contribution)
    s("frag_color", vec(total, 1.0))
