"""The second catalogue of student bugs and the newer ways of writing correct code, for bench/class_gen.py.

class_gen.py's first class (`--kinds classic`, the default) plants the bugs of its own CATALOGUE and writes
them in its first transformations; `--kinds new` plants the bugs of NEW_CATALOGUE here (one-step mistakes of
another sort: N·V for N·L, the half vector from the light alone, reflect's arguments swapped, pow written as a
product, min for max, the eye's position as the view direction, …) and `--styles new` adds the ways of writing
below to the plans: the colour accumulated (`color += diffuse;`, or through an `inout` helper), a helper that
hands its step back through an `out` parameter, `#define` / `const` names for the literals 0.0, 0.5, 1.0 and
2.0, positions held in a vec4 and read as `.xyz`, `clamp(x, 0.0, 1.0)` for `max(x, 0.0)` on a cosine,
`x * inversesqrt(dot(x, x))` for `normalize(x)`, and the shading vectors filled in by a helper that returns a
whole struct. None of them is taken on trust: the generator keeps only what its rendering validation admits.

Also the GLSL text helpers the transformations share (call_args, rewrite_calls, top-level terms).
"""

from __future__ import annotations

import re

#: kind | the step it changes | the bundled text | the student's (each applies where the text is found)
NEW_CATALOGUE = """
n_dot_v_diffuse        | n_dot_l      | max(dot(normal, light_dir), 0.0)                | max(dot(normal, view_dir), 0.0)
half_from_light        | half_vector  | normalize(light_dir + view_dir)                 | normalize(light_dir)
half_from_light        | half_vec     | normalize(light_vec + eye_vec)                  | normalize(light_vec)
reflect_args_swapped   | reflect_dir  | reflect(-light_dir, normal)                     | reflect(normal, -light_dir)
pow_as_product         | spec_power   | pow(n_dot_h, u_shininess)                       | n_dot_h * u_shininess
pow_as_product         | spec_power   | pow(r_dot_v, u_shininess)                       | r_dot_v * u_shininess
exponent_on_n_dot_l    | spec_power   | pow(n_dot_h, u_shininess)                       | pow(n_dot_l, u_shininess)
exponent_on_n_dot_l    | spec_power   | pow(r_dot_v, u_shininess)                       | pow(n_dot_l, u_shininess)
exponent_on_n_dot_l    | spec_power   | diffuse > 0.0 ? pow(n_dot_h, u_shininess) : 0.0 | diffuse > 0.0 ? pow(diffuse, u_shininess) : 0.0
min_for_max            | n_dot_l      | max(dot(normal, light_dir), 0.0)                | min(dot(normal, light_dir), 0.0)
min_for_max            | diffuse      | max(dot(light_vec, normal), 0.0)                | min(dot(light_vec, normal), 0.0)
min_for_max            | n_dot_h      | max(dot(normal, half_vector), 0.0)              | min(dot(normal, half_vector), 0.0)
abs_for_max            | n_dot_l      | max(dot(normal, light_dir), 0.0)                | abs(dot(normal, light_dir))
clamp_upper_half       | spot_rolloff | clamp(spot_ramp, 0.0, 1.0)                      | clamp(spot_ramp, 0.0, 0.5)
rolloff_not_clamped_1  | spot_rolloff | clamp(spot_ramp, 0.0, 1.0)                      | max(spot_ramp, 0.0)
ramp_swapped           | spot_ramp    | (spot_dot - u_spot_arc)                         | (u_spot_arc - spot_dot)
surface_dir_flipped    | dir_to_surface | normalize(v_position - u_light_position)      | normalize(u_light_position - v_position)
eye_as_view            | view_dir     | normalize(u_eye_position - v_position)          | normalize(u_eye_position)
light_pos_as_dir       | light_dir    | normalize(u_light_position - v_position)        | normalize(u_light_position)
view_flipped_in_half   | half_vector  | normalize(light_dir + view_dir)                 | normalize(light_dir + normalize(v_position - u_eye_position))
eye_not_normalized     | eye_vec      | normalize(v_eye_dir)                            | v_eye_dir
ambient_light_colour   | ambient      | u_ambient * u_diffuse_color                     | u_ambient * u_light_color * u_diffuse_color
specular_diffuse_too   | specular     | spec_power * u_light_color * u_specular_color   | spec_power * u_light_color * u_specular_color * u_diffuse_color
specular_diffuse_too   | color        | spec_power * u_specular_color                   | spec_power * u_specular_color * v_color.rgb
specular_no_light      | specular     | spec_power * u_light_color * u_specular_color   | spec_power * u_specular_color
diffuse_halved         | diffuse      | n_dot_l * u_light_color * u_diffuse_color       | 0.5 * n_dot_l * u_light_color * u_diffuse_color
diffuse_halved         | diffuse      | n_dot_l * u_light_diffuse * u_material_diffuse  | 0.5 * n_dot_l * u_light_diffuse * u_material_diffuse
alpha_from_length      | frag_color   | vec4(diffuse, 1.0)                              | vec4(diffuse, length(diffuse))
alpha_from_length      | frag_color   | vec4(color, 1.0)                                | vec4(color, length(diffuse))
alpha_from_length      | frag_color   | vec4(color, v_color.a)                          | vec4(color, length(color))
texel_normalized_first | bump_texel   | texture(u_normal_map, v_uv).rgb                 | normalize(texture(u_normal_map, v_uv).rgb)
specular_raw_normal    | n_dot_h      | max(dot(normal, half_vector), 0.0)              | max(dot(v_normal, half_vector), 0.0)
specular_raw_normal    | reflect_dir  | reflect(-light_dir, normal)                     | reflect(-light_dir, v_normal)
r_dot_l                | r_dot_v      | max(dot(reflect_dir, view_dir), 0.0)            | max(dot(reflect_dir, light_dir), 0.0)
"""

#: the new kinds whose step an early return (`if (N·L <= 0) { colour = ambient; return; }`) leaves as it is:
#: where N·L <= 0 the bugged shader writes what the early return writes
EARLY_SAFE = {"half_from_light", "reflect_args_swapped", "pow_as_product", "exponent_on_n_dot_l", "eye_as_view",
              "view_flipped_in_half", "eye_not_normalized", "specular_diffuse_too", "specular_no_light",
              "specular_raw_normal", "r_dot_l"}

#: the literals a `#define` or `const` may name, and the names by style
LITERALS = {"0.0": "ZERO", "0.5": "HALF", "1.0": "ONE", "2.0": "TWO"}
LITERAL = re.compile(r"(?<![\w.])(0\.0|0\.5|1\.0|2\.0)(?![\w.])")


def call_args(expr: str, start: int) -> tuple[list[str], int]:
    """The comma-separated arguments of the call whose '(' is at `start`, and the index after its ')'.

    Args:
        expr: a GLSL expression.
        start: the index of the call's '('.

    Returns:
        The arguments, stripped, and the index just after the matching ')'.
    """
    depth, args, cur = 0, [], start + 1
    for i in range(start, len(expr)):
        c = expr[i]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                args.append(expr[cur:i].strip())
                return args, i + 1
        elif c == "," and depth == 1:
            args.append(expr[cur:i].strip())
            cur = i + 1
    raise ValueError(expr)


def rewrite_calls(expr: str, fn: str, make) -> str:
    """Each call `fn(...)` whose arguments `make` accepts replaced by what it returns (innermost first).

    Args:
        expr: a GLSL expression.
        fn: the function's name.
        make: called with a call's arguments; returns the replacement text, or None to keep the call.

    Returns:
        The rewritten expression.
    """
    out, i = "", 0
    pattern = re.compile(rf"(?<![\w.]){fn}\s*\(")
    while True:
        m = pattern.search(expr, i)
        if not m:
            return out + expr[i:]
        args, end = call_args(expr, m.end() - 1)
        args = [rewrite_calls(a, fn, make) for a in args]
        new = make(args)
        out += expr[i:m.start()] + (new if new is not None else f"{fn}({', '.join(args)})")
        i = end


def terms(expr: str) -> list[str]:
    """The terms of a sum at the top level of `expr` (outside brackets and a ternary): `a + b * c` → a, b * c.

    Args:
        expr: a GLSL expression.

    Returns:
        The terms, stripped; one term where the top level is not a sum.
    """
    depth, out, cur = 0, [], 0
    if "?" in re.sub(r"\([^()]*\)", "", expr):
        return [expr]
    for i, c in enumerate(expr):
        if c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif c == "+" and depth == 0:
            out.append(expr[cur:i].strip())
            cur = i + 1
    out.append(expr[cur:].strip())
    return out if all(out) else [expr]


def clamp_for_max(expr: str) -> str:
    """`max(dot(a, b), 0.0)` written `clamp(dot(a, b), 0.0, 1.0)` (the same where the cosine is at most 1)."""
    return rewrite_calls(expr, "max", lambda a: f"clamp({a[0]}, 0.0, 1.0)"
                         if len(a) == 2 and a[1] == "0.0" and a[0].startswith("dot(") else None)


def rsq_for_normalize(expr: str) -> str:
    """`normalize(x)` of a plain name written `x * inversesqrt(dot(x, x))`."""
    return rewrite_calls(expr, "normalize", lambda a: f"{a[0]} * inversesqrt(dot({a[0]}, {a[0]}))"
                         if re.fullmatch(r"[A-Za-z_][\w.]*", a[0]) else None)


def name_literals(expr: str, names: dict[str, str]) -> tuple[str, set[str]]:
    """The literals 0.0, 0.5, 1.0 and 2.0 of `expr` written by their names in `names`, and those it used."""
    used: set[str] = set()

    def put(m):
        used.add(m.group(1))
        return names[m.group(1)]

    return LITERAL.sub(put, expr), used


def literal_names(style: str) -> dict[str, str]:
    """The name of each literal in a naming style (`kOne` for Hungarian and long names, `ONE` otherwise)."""
    if style in ("hungarian", "long"):
        return {v: "k" + n.capitalize() for v, n in LITERALS.items()}
    return dict(LITERALS)


def new_styles(plan, sh, rng, bug, fields: dict[str, str]) -> None:
    """Some of the newer ways of writing chosen into `plan` (most plans get at least one).

    Args:
        plan: the class_gen Plan, its first transformations chosen already.
        sh: the bundled shader (its family and steps).
        rng: the generator's random numbers.
        bug: the planted bug, or None.
        fields: class_gen's LOCAL_FIELDS (the steps a struct of locals may hold).
    """
    bugged = {bug.step} if bug else set()
    names = [s.name for s in sh.steps]
    by = {s.name: s for s in sh.steps}
    chosen = 0
    for _ in range(3):
        pick = rng.choice(["accumulate", "accumulate", "out_helper", "out_helper", "literals", "literals",
                           "vec4_positions", "vec4_positions", "clamp", "rsq", "struct_helper"])
        if pick == "accumulate" and "color" in names and not plan.factored and "color" not in bugged \
                and "color" not in plan.inline and not any("color" in h for h in plan.helpers):
            plan.accumulate = rng.choice(["+=", "+=", "inout"])
        elif pick == "out_helper" and plan.helpers:
            plan.helper_out = True
        elif pick == "out_helper":
            cands = [n for n in names if n not in plan.inline and not by[n].output and n not in plan.struct_locals
                     and not (plan.vec4 and n in ("ambient", "diffuse", "specular", "color"))]
            if cands:
                plan.helpers = [[rng.choice(cands)]]
                plan.helper_out = True
        elif pick == "literals":
            plan.literals = rng.choice(["define", "const", "const_local"])
        elif pick == "vec4_positions":
            pos = [n for t, n in sh.inputs + sh.uniforms if t == "vec3" and "position" in n]
            if pos:
                plan.vec4_positions = pos[: rng.randint(1, len(pos))]
        elif pick == "clamp" and not plan.ternary and not plan.macros:
            plan.clamp_max = True
        elif pick == "rsq":
            plan.rsq = True
        elif pick == "struct_helper":
            in_helpers = {c for h in plan.helpers for c in h}
            vecs = [n for n in names if n in fields and n not in plan.inline and n not in in_helpers
                    and not by[n].output]
            if len(vecs) >= 2:
                plan.struct_locals = vecs[: rng.randint(2, len(vecs))]
                plan.struct_helper = True
        else:
            continue
        chosen += 1
        if chosen >= 1 and rng.random() < 0.5:
            break
