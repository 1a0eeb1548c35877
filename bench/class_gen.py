"""A class of student submissions made from the bundled shaders by program transformations, each validated by rendering.

    .venv/bin/python bench/class_gen.py                      # into /work/class (refuses a non-empty folder)
    .venv/bin/python bench/class_gen.py --out /tmp/class --correct 60 --bugs 40 --force
    .venv/bin/python bench/class_gen.py --out /work/class2 --seed 77 --kinds all --styles new   # the second class

Independent of shaderdbg's checker: the bundled shaders (shaders/<family>.frag) are read with a few regular
expressions into their inputs, uniforms and steps (`T name = expr;` in main), then rewritten the ways students
write the same thing — renames in several conventions (Hungarian `g_v3LightPos`, single letters in one
declaration list, long descriptive, the textbook `N`, `L`, `NdotL`), helpers extracted (one step or a chain)
and steps inlined, structs of uniforms and of locals (fields written one by one), vec4 arithmetic, statements
reordered, ternaries for max and clamp, an early return where the light is behind, GLSL 1.20 with varyings and
gl_FragColor, macros, the diffuse colour factored out. A one-bug submission plants one mistake from a catalogue
(a missing normalize, a flipped light or view, ambient left out, the diffuse colour in the specular term, the
exponent hard-coded to the default shininess, no N·L guard, alpha 0, L − V for the half vector, …) before the
same transformations. `--kinds new` / `--kinds all` (the new kinds first) and `--styles new` take the second
catalogue and the newer ways of writing from bench/class_styles.py.

Each submission is rendered beside the bundled shader with plain moderngl (a float32 target, the same vertex
data, uniforms set under each one's own names) in the shader's default scene, the generator's own
scenes (OWN_SCENES: grazing light with the eye opposite, broad and tight highlights, a warm light, a translucent
colour, …) and three scenes of perturbed values: a correct one must equal the bundled shader within a few ULP
in all of them, a one-bug one must differ in at least one. Whatever fails its validation is dropped and
counted; a one-bug one must also equal its bug planted in the bundled shader with nothing transformed
(else the transformations changed what the bug does). The checker's probe scenes (<family>.probes.toml)
play no part in that, so the class does not move when they do; the manifest's `shows_in` lists the scenes
where a bug shows, the generator's by name and the checker's probe scenes as `probe:NAME`.

Written: <out>/<family>/<id>.frag and <out>/manifest.json, a list of
{id, family, against, file, correct, bug, bug_line, bug_lines, steps_changed, transforms, naming, inputs,
 shows_in, max_ulp}; `bug_line` is the 1-based line of the submission that holds the mistake (where a step is
inlined, the line it was inlined into; in a helper, the helper's line), `steps_changed` the paper's steps whose
operation the bug alters (named as in the bundled shader, which its paper follows), `inputs` each paper input's
name in the submission (a struct member as `light.position`).
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from class_styles import (EARLY_SAFE, NEW_CATALOGUE, clamp_for_max, literal_names, name_literals, new_styles,
                          rewrite_calls, rsq_for_normalize, terms)

ROOT = Path(__file__).resolve().parent.parent
SHADERS = ROOT / "shaders"
FAMILIES = ["blinn_phong", "phong", "diffuse", "spot_light", "bump_map"]
DEBUG = False
WORD = re.compile(r"\b[A-Za-z_]\w*\b")


# --------------------------------------------------------------------------------------------- the bundled shader

@dataclass
class Step:
    name: str
    type: str
    expr: str
    output: bool = False            # the statement that writes the fragment's output


@dataclass
class Shader:
    family: str
    inputs: list[tuple[str, str]]   # (type, name) of `in` variables
    uniforms: list[tuple[str, str]]
    out: str
    steps: list[Step]

    def type_of(self, name: str) -> str:
        for t, n in self.inputs + self.uniforms:
            if n == name:
                return t
        for s in self.steps:
            if s.name == name:
                return s.type
        raise KeyError(name)


def parse(family: str) -> Shader:
    """The bundled shader's inputs, uniforms and steps, read with regular expressions (not shaderdbg's parser)."""
    text = re.sub(r"//.*", "", (SHADERS / f"{family}.frag").read_text())
    inputs = re.findall(r"^\s*in\s+(\w+)\s+(\w+)\s*;", text, re.M)
    uniforms = re.findall(r"^\s*uniform\s+(\w+)\s+(\w+)\s*;", text, re.M)
    out = re.search(r"^\s*out\s+vec4\s+(\w+)\s*;", text, re.M).group(1)
    body = text[text.index("void main()"):]
    steps = []
    for m in re.finditer(r"^\s*(?:(\w+)\s+)?(\w+)\s*=\s*(.*?);\s*$", body, re.M):
        t, name, expr = m.groups()
        if t is None:
            assert name == out, m.group(0)
            steps.append(Step(name, "vec4", expr, output=True))
        else:
            steps.append(Step(name, t, expr))
    return Shader(family, inputs, uniforms, out, steps)


def idents(expr: str) -> list[str]:
    return WORD.findall(expr)


def subst(expr: str, names: dict[str, str]) -> str:
    """Every identifier of `expr` that `names` holds replaced (a swizzle or field after a dot is left alone)."""
    return re.sub(r"(?<![.\w])([A-Za-z_]\w*)\b", lambda m: names.get(m.group(1), m.group(1)), expr)


# ------------------------------------------------------------------------------------------------ the bug catalogue

@dataclass(frozen=True)
class Bug:
    kind: str
    step: str
    old: str
    new: str
    steps: tuple[str, ...] = ()     # the steps it changes, when more than `step`
    note: str = ""


#: kind | the step it changes | the bundled text | the student's (each applies where the text is found)
CATALOGUE = """
missing_normalize      | normal       | normalize(v_normal)                             | v_normal
light_not_normalized   | light_dir    | normalize(u_light_position - v_position)        | u_light_position - v_position
flipped_light          | light_dir    | normalize(u_light_position - v_position)        | normalize(v_position - u_light_position)
flipped_light          | light_dir    | normalize(-u_light_direction)                   | normalize(u_light_direction)
light_not_normalized   | light_dir    | normalize(-u_light_direction)                   | -u_light_direction
flipped_view           | view_dir     | normalize(u_eye_position - v_position)          | normalize(v_position - u_eye_position)
half_l_minus_v         | half_vector  | normalize(light_dir + view_dir)                 | normalize(light_dir - view_dir)
half_l_minus_v         | half_vec     | normalize(light_vec + eye_vec)                  | normalize(light_vec - eye_vec)
half_not_normalized    | half_vector  | normalize(light_dir + view_dir)                 | light_dir + view_dir
missing_nl_clamp       | n_dot_l      | max(dot(normal, light_dir), 0.0)                | dot(normal, light_dir)
missing_nl_clamp       | diffuse      | max(dot(light_vec, normal), 0.0)                | dot(light_vec, normal)
ambient_left_out       | color        | ambient + diffuse + specular                    | diffuse + specular
ambient_left_out       | color        | ambient + diffuse                               | diffuse
ambient_no_material    | ambient      | u_ambient * u_diffuse_color                     | u_ambient
diffuse_in_specular    | specular     | u_light_color * u_specular_color                | u_light_color * u_diffuse_color
light_colour_missing   | diffuse      | n_dot_l * u_light_color * u_diffuse_color       | n_dot_l * u_diffuse_color
light_colour_missing   | diffuse      | n_dot_l * u_light_diffuse * u_material_diffuse  | n_dot_l * u_material_diffuse
missing_nl_guard       | spec_power   | n_dot_l > 0.0 ? pow(n_dot_h, u_shininess) : 0.0 | pow(n_dot_h, u_shininess)
missing_nl_guard       | spec_power   | n_dot_l > 0.0 ? pow(r_dot_v, u_shininess) : 0.0 | pow(r_dot_v, u_shininess)
missing_nl_guard       | spec_power   | diffuse > 0.0 ? pow(n_dot_h, u_shininess) : 0.0 | pow(n_dot_h, u_shininess)
alpha_zero             | frag_color   | vec4(color, 1.0)                                | vec4(color, 0.0)
alpha_zero             | frag_color   | vec4(diffuse, 1.0)                              | vec4(diffuse, 0.0)
alpha_one              | frag_color   | vec4(color, v_color.a)                          | vec4(color, 1.0)
reflect_sign           | reflect_dir  | reflect(-light_dir, normal)                     | reflect(light_dir, normal)
cutoff_flipped         | spot_cutoff  | spot_dot < u_spot_arc ? 0.0 : 1.0               | spot_dot > u_spot_arc ? 0.0 : 1.0
rolloff_unclamped      | spot_rolloff | clamp(spot_ramp, 0.0, 1.0)                      | spot_ramp
ramp_denominator       | spot_ramp    | (1.0 - u_spot_arc)                              | u_spot_arc
smooth_swapped         | spot_factor  | u_smooth ? spot_rolloff : spot_cutoff           | u_smooth ? spot_cutoff : spot_rolloff
spot_dir_flipped       | spot_dir     | normalize(u_spot_target - u_light_position)     | normalize(u_light_position - u_spot_target)
spot_not_applied       | diffuse      | spot_factor * n_dot_l * u_light_color           | n_dot_l * u_light_color
no_expansion           | bump_normal  | (bump_texel - 0.5) * 2.0                        | bump_texel
wrong_expansion        | bump_normal  | (bump_texel - 0.5) * 2.0                        | bump_texel * 2.0 - 0.5
light_not_normalized   | light_vec    | normalize(v_light_dir)                          | v_light_dir
missing_normalize      | normal       | normalize(bump_normal)                          | bump_normal
diffuse_colour_missing | color        | diffuse * v_color.rgb                           | diffuse * vec3(1.0)
"""


def catalogue(sh: Shader, defaults: dict, kinds: str = "classic") -> list[Bug]:
    """The one-bug mutations that apply to `sh`: each replaces text in one step's expression; `kinds` is
    "classic" (CATALOGUE and the hard-coded exponent), "new" (class_styles.NEW_CATALOGUE) or "all"."""
    shin = defaults.get("u_shininess")
    table = {"classic": CATALOGUE, "new": NEW_CATALOGUE, "all": CATALOGUE + NEW_CATALOGUE}[kinds]
    cands = [Bug(*(cell.strip() for cell in line.split("|"))) for line in table.strip().splitlines() if line.strip()]
    if shin is not None and kinds != "new":
        for s in sh.steps:
            if "pow(" in s.expr and "u_shininess" in s.expr:
                cands.append(Bug("hardcoded_exponent", s.name, "u_shininess", f"{float(shin):.1f}",
                                 note=f"the default shininess {shin:g}"))
    by_name = {s.name: s for s in sh.steps}
    known = set(by_name) | {n for _, n in sh.inputs + sh.uniforms} | BUILTINS
    bugs = [b for b in cands if b.step in by_name and b.old in by_name[b.step].expr
            and set(idents(b.new)) <= known | set(idents(b.old))]
    seen, unique = set(), []
    for b in bugs:
        if (b.kind, b.step) not in seen:
            seen.add((b.kind, b.step))
            unique.append(b)
    return unique


BUILTINS = {"normalize", "max", "min", "abs", "clamp", "dot", "length", "reflect", "pow", "texture", "vec3", "vec4",
            "rgb", "a"}
NEW_KINDS = {line.split("|")[0].strip() for line in NEW_CATALOGUE.strip().splitlines()}


def plant(sh: Shader, bug: Bug) -> Shader:
    steps = [replace(s, expr=s.expr.replace(bug.old, bug.new, 1)) if s.name == bug.step else s for s in sh.steps]
    return replace(sh, steps=steps)


# ------------------------------------------------------------------------------------------------- the renamings

ABBREV = {"position": "Pos", "direction": "Dir", "color": "Col", "diffuse": "Diff", "specular": "Spec",
          "shininess": "Shine", "ambient": "Amb", "normal": "Normal", "light": "Light", "eye": "Eye",
          "material": "Mat", "vector": "Vec", "power": "Pow", "target": "Target", "smooth": "Smooth",
          "map": "Map", "texel": "Texel"}
LONG = {"normal": "unitSurfaceNormal", "light_dir": "directionToLight", "view_dir": "directionToViewer",
        "half_vector": "halfwayDirection", "n_dot_l": "lambertCosine", "n_dot_h": "halfwayCosine",
        "ambient": "ambientContribution", "diffuse": "diffuseContribution", "spec_power": "specularIntensity",
        "specular": "specularContribution", "color": "finalLinearColour", "reflect_dir": "reflectedLightDirection",
        "r_dot_v": "reflectionViewCosine", "spot_dir": "spotlightAxisDirection",
        "dir_to_surface": "directionLightToSurface", "spot_dot": "spotlightAngleCosine",
        "spot_cutoff": "hardCutoffFactor", "spot_ramp": "smoothRampValue", "spot_rolloff": "smoothRolloffFactor",
        "spot_factor": "spotlightFactor", "bump_texel": "normalMapSample", "bump_normal": "expandedBumpNormal",
        "light_vec": "tangentSpaceLightDirection", "eye_vec": "tangentSpaceEyeDirection",
        "half_vec": "tangentSpaceHalfway", "frag_color": "outputFragmentColour"}
CLASSIC = {"normal": "N", "light_dir": "L", "view_dir": "V", "half_vector": "H", "n_dot_l": "NdotL",
           "n_dot_h": "NdotH", "reflect_dir": "R", "r_dot_v": "RdotV", "light_vec": "L", "eye_vec": "E",
           "half_vec": "H", "spec_power": "specFactor", "frag_color": "FragColor", "bump_normal": "bumpN",
           "bump_texel": "texel", "spot_dot": "theta", "spot_factor": "intensity"}
TYPE_PREFIX = {"float": "f", "vec2": "v2", "vec3": "v3", "vec4": "v4", "bool": "b", "int": "i", "sampler2D": "s"}
RESERVED = {"in", "out", "do", "if", "for", "int", "uniform", "struct", "return", "main", "vec2", "vec3", "vec4",
            "float", "bool", "dot", "max", "min", "pow", "mix", "step", "light", "material", "spot", "s", "g",
            "smooth", "flat", "centroid", "sample", "patch", "texture", "half", "fixed", "input", "output",
            "filter", "long", "short", "double", "common", "active", "inline", "static", "this", "union", "enum",
            "class", "asm", "goto", "cast", "using", "public", "extern", "packed", "sizeof", "interface",
            "superp", "partition", "resource", "invariant", "precise", "lowp", "mediump", "highp", "precision"}


def words(name: str) -> list[str]:
    parts = name.split("_")
    if parts[0] in ("u", "v") and len(parts) > 1:
        parts = parts[1:]
    return [p for p in parts if p]


def camel(ws: list[str], upper_first: bool = False) -> str:
    s = "".join(w[:1].upper() + w[1:] for w in ws)
    return s if upper_first else s[:1].lower() + s[1:]


def naming(sh: Shader, style: str, rng: random.Random) -> dict[str, str]:
    """A new name for every input, uniform, local and the output, in one of the conventions students use."""
    kinds = {n: "in" for _, n in sh.inputs} | {n: "uniform" for _, n in sh.uniforms}
    kinds |= {s.name: "local" for s in sh.steps if not s.output} | {sh.out: "out"}
    taken, names = set(RESERVED), {}

    def unique(want: str, fallbacks=()) -> str:
        for cand in (want, *fallbacks):
            if cand not in taken:
                break
        else:
            k = 2
            while f"{want}{k}" in taken:
                k += 1
            cand = f"{want}{k}"
        taken.add(cand)
        return cand

    for name, kind in kinds.items():
        ws = words(name)
        t = sh.type_of(name)
        if style == "hungarian":
            abbr = [ABBREV.get(w, w.capitalize()) for w in ws]
            if kind == "uniform":
                new = "g_" + TYPE_PREFIX[t] + camel(abbr, True)
            elif kind == "in":
                new = TYPE_PREFIX[t] + camel([ABBREV.get(w, w.capitalize()) if w != "normal" else "Normal"
                                              for w in ws], True)
            elif kind == "out":
                new = "v4FragColour"
            else:
                new = "m_" + TYPE_PREFIX[t] + camel(abbr, True)
        elif style == "letters":
            first = [w[0] for w in ws] + [c for w in ws for c in w[1:]]
            cands = [c for c in first] + [c.upper() for c in first]
            if kind == "out":
                cands = ["o", "c", "f"] + cands
            new = unique(cands[0], cands[1:] + [f"{cands[0]}{k}" for k in range(10)])
            names[name] = new
            continue
        elif style == "long":
            if kind == "in":
                new = "interpolated" + camel(ws, True)
            elif kind == "uniform":
                new = camel(ws) + rng.choice(["", "Uniform", "Value"])
            else:
                new = LONG.get(name, camel(ws + ["value"]))
        elif style == "classic":
            if kind == "in":
                new = rng.choice(["v", "frag", "pass"]) + camel(ws, True)
            elif kind == "uniform":
                new = "u" + camel(ws, True) if rng.random() < 0.5 else camel(ws)
            else:
                new = CLASSIC.get(name, camel(ws))
        else:
            new = name
        names[name] = unique(new)
    return names


# ----------------------------------------------------------------------------------------------- the transformations

@dataclass
class Plan:
    """The transformations of one submission."""
    style: str = "keep"
    inline: list[str] = field(default_factory=list)
    helpers: list[list[str]] = field(default_factory=list)   # each a chain of steps, its last one returned
    helper_uniforms_as_params: bool = True
    struct_uniforms: bool = False
    struct_locals: list[str] = field(default_factory=list)
    vec4: bool = False
    reorder: bool = False
    ternary: bool = False
    early_return: bool = False
    glsl120: bool = False
    macros: bool = False
    factored: bool = False
    decl_list: bool = False
    # the newer ways of writing (class_styles.new_styles chooses them)
    accumulate: str = ""            # "+=": color = ambient; color += diffuse; …  "inout": through a helper
    helper_out: bool = False        # the helpers hand their step back through an `out` parameter
    literals: str = ""              # 0.0, 0.5, 1.0, 2.0 named: "define", "const" (global), "const_local"
    vec4_positions: list[str] = field(default_factory=list)   # positions held in a vec4, read as .xyz
    clamp_max: bool = False         # clamp(dot(..), 0.0, 1.0) for max(dot(..), 0.0)
    rsq: bool = False               # x * inversesqrt(dot(x, x)) for normalize(x)
    struct_helper: bool = False     # the struct of locals filled in and returned by a helper

    def names(self) -> list[str]:
        out = [f"names:{self.style}"] if self.style != "keep" else []
        out += [f"inline:{s}" for s in self.inline] + [f"helper:{'+'.join(h)}" for h in self.helpers]
        out += ["struct_locals:" + "+".join(self.struct_locals)] if self.struct_locals else []
        for flag in ("struct_uniforms", "vec4", "reorder", "ternary", "early_return", "glsl120", "macros",
                     "factored", "decl_list", "helper_out", "clamp_max", "rsq", "struct_helper"):
            if getattr(self, flag):
                out.append(flag)
        out += [f"accumulate:{self.accumulate}"] if self.accumulate else []
        out += [f"literals:{self.literals}"] if self.literals else []
        out += ["vec4_positions:" + "+".join(self.vec4_positions)] if self.vec4_positions else []
        return out


FACTORED = {  # family: (the step it rewrites, its new expression, the steps it folds in)
    "blinn_phong": ("color", "u_diffuse_color * (u_ambient + n_dot_l * u_light_color) + specular",
                    ["ambient", "diffuse"]),
    "phong": ("color", "u_diffuse_color * (u_ambient + n_dot_l * u_light_color) + specular", ["ambient", "diffuse"]),
    "spot_light": ("color", "u_diffuse_color * (u_ambient + spot_factor * n_dot_l * u_light_color)",
                   ["ambient", "diffuse"]),
    "diffuse": ("diffuse", "u_material_diffuse * u_light_diffuse * n_dot_l", []),
}
EARLY = {  # family: (the guard's condition, the output it writes, the steps it needs, guarded step, its guard)
    "blinn_phong": ("n_dot_l <= 0.0", "vec4(ambient, 1.0)", ["n_dot_l", "ambient"], "spec_power"),
    "phong": ("n_dot_l <= 0.0", "vec4(ambient, 1.0)", ["n_dot_l", "ambient"], "spec_power"),
    "spot_light": ("n_dot_l <= 0.0", "vec4(ambient, 1.0)", ["n_dot_l", "ambient"], None),
    "diffuse": ("n_dot_l <= 0.0", "vec4(0.0, 0.0, 0.0, 1.0)", ["n_dot_l"], None),
    "bump_map": ("diffuse <= 0.0", "vec4(0.0, 0.0, 0.0, v_color.a)", ["diffuse"], "spec_power"),
}
VEC4 = {  # family: {step: new expression}, the colour terms in vec4 (the first with w = 1, the others w = 0)
    "blinn_phong": {"ambient": "vec4(u_ambient * u_diffuse_color, 1.0)",
                    "diffuse": "vec4(n_dot_l * u_light_color * u_diffuse_color, 0.0)",
                    "specular": "vec4(spec_power * u_light_color * u_specular_color, 0.0)",
                    "color": "ambient + diffuse + specular", "frag_color": "color"},
    "spot_light": {"ambient": "vec4(u_ambient * u_diffuse_color, 1.0)",
                   "diffuse": "spot_factor * n_dot_l * vec4(u_light_color * u_diffuse_color, 0.0)",
                   "color": "ambient + diffuse", "frag_color": "color"},
    "diffuse": {"diffuse": "n_dot_l * vec4(u_light_diffuse * u_material_diffuse, 0.0) + vec4(0.0, 0.0, 0.0, 1.0)",
                "frag_color": "diffuse"},
    "bump_map": {"color": "diffuse * vec4(v_color.rgb, 0.0) + spec_power * vec4(u_specular_color, 0.0)"
                          " + vec4(0.0, 0.0, 0.0, v_color.a)",
                 "frag_color": "color"},
}
VEC4["phong"] = VEC4["blinn_phong"]
UNIFORM_STRUCTS = {"light": "Light", "spot": "Spot", "material": "Material", "diffuse": "Material",
                   "specular": "Material", "shininess": "Material", "eye": "Camera"}
FIELD = {"diffuse": "diffuse", "specular": "specular", "shininess": "shininess"}
LOCAL_FIELDS = {"normal": "n", "light_dir": "l", "view_dir": "v", "half_vector": "h", "reflect_dir": "r",
                "light_vec": "l", "eye_vec": "e", "half_vec": "h", "spot_dir": "axis", "dir_to_surface": "ray",
                "n_dot_l": "lambert", "n_dot_h": "nh", "r_dot_v": "rv", "bump_normal": "bumped",
                "spot_dot": "cosAngle", "spec_power": "highlight"}


def uses(steps: list[Step]) -> dict[str, set[str]]:
    names = {s.name for s in steps}
    return {s.name: {w for w in idents(s.expr) if w in names and w != s.name} for s in steps}


def users(steps: list[Step], name: str) -> list[str]:
    return [s.name for s in steps if name in idents(s.expr) and s.name != name]


def ternary_max(args: list[str]):
    if len(args) == 2 and args[1] == "0.0":
        x = args[0]
        return f"({x} > 0.0 ? {x} : 0.0)"
    return None


def ternary_clamp(args: list[str]):
    if len(args) == 3 and args[1:] == ["0.0", "1.0"]:
        return f"min(max({args[0]}, 0.0), 1.0)"
    return None


@dataclass
class Built:
    text: str
    bug_lines: list[int]
    inputs: dict[str, str]          # paper input -> the name GL knows it by in the submission
    version: str


def build(sh: Shader, plan: Plan, rng: random.Random, bug: Bug | None) -> Built:
    """The submission's GLSL for `plan` (the bug, if any, already planted in `sh`)."""
    steps = [replace(s) for s in sh.steps]
    where: dict[str, str] = {}      # a step folded into another: step -> the step whose line holds it
    by = {s.name: s for s in steps}
    if plan.factored:
        target, expr, folded = FACTORED[sh.family]
        by[target].expr = expr
        for f in folded:
            where[f] = target
        steps = [s for s in steps if s.name not in folded]
    early = None
    if plan.early_return:
        cond, value, needs, guarded = EARLY[sh.family]
        if guarded:
            m = re.match(r".*\?\s*(.*?)\s*:\s*0\.0$", by[guarded].expr)
            by[guarded].expr = m.group(1)
        early = (cond, value, needs)
    if plan.vec4:
        for name, expr in VEC4[sh.family].items():
            if name in by:
                by[name].expr = expr if not (name == "frag_color" and bug and bug.step == "frag_color") else \
                    by[name].expr.replace("(color,", "(color.rgb,").replace("(diffuse,", "(diffuse.rgb,")
                if by[name].type == "vec3":
                    by[name].type = "vec4"
        if early:
            early = (early[0], early[1].replace("vec4(ambient, 1.0)", "ambient"), early[2])
    if plan.ternary:
        for s in steps:
            s.expr = rewrite_calls(rewrite_calls(s.expr, "max", ternary_max), "clamp", ternary_clamp)
    defines = []
    if plan.macros:
        defines.append("#define SATURATE(x) max((x), 0.0)")
        for s in steps:
            s.expr = rewrite_calls(s.expr, "max", lambda a: f"SATURATE({a[0]})" if len(a) == 2 and a[1] == "0.0"
                                   else None)
        alias = next((n for _, n in sh.uniforms if n in ("u_shininess", "u_light_color", "u_spot_arc",
                                                         "u_material_diffuse")), None)
        if alias:
            macro = words(alias)[-1].upper() if plan.style != "letters" else "K_" + words(alias)[-1].upper()
            defines.append((macro, alias))
            for s in steps:
                s.expr = subst(s.expr, {alias: macro})
    for s in steps:
        if plan.clamp_max:
            s.expr = clamp_for_max(s.expr)
        if plan.rsq:
            s.expr = rsq_for_normalize(s.expr)
    for name in plan.inline:
        if name not in [s.name for s in steps]:
            continue
        s = by[name]
        e = s.expr if re.fullmatch(r"[\w.]+(\(.*\))?", s.expr) and s.expr.count("(") <= 1 else f"({s.expr})"
        readers = [u.name for u in steps if u.name != name and name in idents(u.expr)]
        if not readers:
            raise ValueError(f"nothing reads {name}")
        for u in steps:
            if u.name in readers:
                u.expr = subst(u.expr, {name: e})
        where[name] = readers[0]
        steps = [u for u in steps if u.name != name]
    if plan.reorder:
        steps = reordered(steps, rng)
    consts: list[str] = []          # the literals named, in the order of LITERALS
    if plan.literals:
        lit = literal_names(plan.style)
        used: set[str] = set()
        for s in steps:
            s.expr, u = name_literals(s.expr, lit)
            used |= u
        if early:
            cond, u1 = name_literals(early[0], lit)
            value, u2 = name_literals(early[1], lit)
            early, used = (cond, value, early[2]), used | u1 | u2
        consts = [v for v in lit if v in used]
        if plan.literals == "define":
            defines += [f"#define {lit[v]} {v}" for v in consts]

    # the names each identifier is written with
    names = naming(sh, plan.style, rng)
    gl_inputs = {n: names[n] for _, n in sh.inputs + sh.uniforms}
    structs: list[tuple[str, list[tuple[str, str]]]] = []
    uniform_decls = [(t, names[n], n) for t, n in sh.uniforms]
    if plan.struct_uniforms:
        grouped: dict[str, list] = {}
        rest = []
        for t, n in sh.uniforms:
            ws = words(n)
            group = UNIFORM_STRUCTS.get(ws[0]) if t != "sampler2D" else None
            if group is None or len(ws) < (2 if ws[0] in ("light", "spot", "eye") else 1):
                rest.append((t, names[n], n))
                continue
            fname = camel(ws[1:]) if ws[0] in ("light", "spot", "eye", "material") else FIELD.get(ws[0], ws[0])
            if group == "Material" and ws[0] != "material":
                fname = camel(ws[:1])
            grouped.setdefault(group, []).append((t, fname, n))
        for group, members in grouped.items():
            inst = {"hungarian": "g_" + group, "letters": group[0].lower() + "u"}.get(plan.style, group.lower())
            structs.append((group, [(t, f) for t, f, _ in members]))
            rest.append((group, inst, None))
            for t, f, n in members:
                names[n] = f"{inst}.{f}"
                gl_inputs[n] = f"{inst}.{f}"
        uniform_decls = rest
    local_struct = None
    fields = [n for n in plan.struct_locals if n in [s.name for s in steps]]
    if plan.struct_helper:          # the helper runs first: only fields that read inputs and other fields
        dep = uses(steps)
        fields = [n for n in fields if n not in plan.inline]
        kept: list[str] = []
        for s in steps:
            if s.name in fields and dep[s.name] <= set(kept):
                kept.append(s.name)
        fields = kept if len(kept) >= 2 else []
        plan.struct_locals = fields  # the manifest's transforms: the fields the helper fills in
        plan.struct_helper = bool(fields)
    if fields:
        inst = {"hungarian": "m_sVectors", "letters": "q"}.get(plan.style, "geo")
        local_struct = ("Vectors" if plan.style != "long" else "ShadingVectors",
                        [(by[n].type, LOCAL_FIELDS.get(n, camel(words(n)))) for n in fields], inst)
        for n in fields:
            names[n] = f"{inst}.{LOCAL_FIELDS.get(n, camel(words(n)))}"
    out_name = "gl_FragColor" if plan.glsl120 else names[sh.out]
    names[sh.out] = out_name

    # helper functions: a chain of steps whose inner steps nobody else reads
    helper_of: dict[str, int] = {}
    functions = []
    live = [s.name for s in steps]
    for k, chain in enumerate(plan.helpers):
        chain = [c for c in chain if c in live and c not in fields]
        if not chain:
            continue
        inner = set(chain)
        free = []
        for c in chain:
            for w in idents(by[c].expr):
                if w in inner or w in free or w == sh.out:
                    continue
                known = w in by or any(n == w for _, n in sh.inputs + sh.uniforms)
                if not known:
                    continue
                is_uniform = any(n == w for _, n in sh.uniforms)
                if is_uniform and (not plan.helper_uniforms_as_params or sh.type_of(w) == "sampler2D"):
                    continue
                if any(n == w for _, n in sh.inputs) and not plan.helper_uniforms_as_params:
                    continue
                free.append(w)
        pnames, ptaken = {}, set()
        for w in free:
            base = (CLASSIC.get(w) or words(w)[-1][:1]).lower()
            p = base if base not in ptaken and base not in RESERVED else f"{base}{len(ptaken)}"
            while p in ptaken or p in RESERVED:
                p += "_"
            ptaken.add(p)
            pnames[w] = p
        fname = helper_name(chain[-1], plan.style, k)
        inner_names = {c: (names[c] if "." not in names[c] else camel(words(c))) for c in chain[:-1]}
        body = []
        for c in chain[:-1]:
            body.append((f"    {by[c].type} {inner_names[c]} = "
                         f"{subst(by[c].expr, {**names, **inner_names, **pnames})};", c))
        body.append((f"    return {subst(by[chain[-1]].expr, {**names, **inner_names, **pnames})};", chain[-1]))
        params = ", ".join(f"{sh.type_of(w)} {pnames[w]}" for w in free)
        call = f"{fname}({', '.join(subst(w, names) for w in free)})"
        if plan.helper_out:         # void f(in T a, …, out T result) { …; result = …; }
            ret = body[-1][0].replace("    return ", "    result = ", 1)
            body[-1] = (ret, chain[-1])
            params = ", ".join([f"in {sh.type_of(w)} {pnames[w]}" for w in free] + [f"out {by[chain[-1]].type} result"])
            functions.append((f"void {fname}({params}) {{", body))
            call = f"{fname}({', '.join([subst(w, names) for w in free] + ['@OUT@'])})"
        else:
            functions.append((f"{by[chain[-1]].type} {fname}({params}) {{", body))
        for c in chain[:-1]:
            helper_of[c] = k
        helper_of[chain[-1]] = k
        by[chain[-1]] = replace(by[chain[-1]], expr=call)
        by[chain[-1]].helper_call = True  # type: ignore[attr-defined]
        steps = [by[s.name] if s.name == chain[-1] else s for s in steps if s.name not in chain[:-1]]

    # emit
    lines: list[tuple[str, str | None]] = []   # (text, the step whose operation it holds)
    lines.append(("#version 120" if plan.glsl120 else "#version 330 core", None))
    lines += [(d if isinstance(d, str) else f"#define {d[0]} {names[d[1]]}", None) for d in defines]
    lines.append(("", None))
    for group, members in structs:
        lines.append((f"struct {group} {{", None))
        lines += [(f"    {t} {f};", None) for t, f in members]
        lines.append(("};", None))
    if local_struct:
        lines.append((f"struct {local_struct[0]} {{", None))
        lines += [(f"    {t} {f};", None) for t, f in local_struct[1]]
        lines.append(("};", None))
    if structs or local_struct:
        lines.append(("", None))
    qual = "varying" if plan.glsl120 else "in"
    for t, n in sh.inputs:
        lines.append((f"{qual} {t} {names[n]};", None))
    if plan.decl_list:
        by_type: dict[str, list[str]] = {}
        for t, n, _ in uniform_decls:
            by_type.setdefault(t, []).append(n)
        for t, ns in by_type.items():
            lines.append((f"uniform {t} {', '.join(ns)};", None))
    else:
        lines += [(f"uniform {t} {n};", None) for t, n, _ in uniform_decls]
    if not plan.glsl120:
        lines.append((f"out vec4 {out_name};", None))
    if plan.literals == "const" or (plan.literals == "const_local" and (functions or plan.struct_helper)):
        lines += [(f"const float {literal_names(plan.style)[c]} = {c};", None) for c in consts]
    lines.append(("", None))
    for head, body in functions:
        lines.append((head, None))
        lines += body
        lines.append(("}", None))
        lines.append(("", None))
    if plan.accumulate == "inout":
        acc = "addTerm" if plan.style != "hungarian" else "fnAddTerm"
        ctype = next((s.type for s in steps if s.name == "color"), "vec3")
        lines += [(f"void {acc}(inout {ctype} total, in {ctype} term) {{", None), ("    total += term;", None),
                  ("}", None), ("", None)]
    if local_struct and plan.struct_helper:   # Vectors shadingVectors() { Vectors s; s.n = …; return s; }
        sname, fn = local_struct[0], helper_name("vectors", plan.style, 9)
        local = {n: "s." + names[n].split(".", 1)[1] for n in fields}
        lines.append((f"{sname} {fn}() {{", None))
        lines.append((f"    {sname} s;", None))
        lines += [(f"    {local[n]} = {subst(by[n].expr, {**names, **local})};", n) for n in fields]
        lines += [("    return s;", None), ("}", None), ("", None)]
    lines.append(("void main() {", None))
    for c in consts if plan.literals == "const_local" and not functions and not plan.struct_helper else []:
        lines.append((f"    const float {literal_names(plan.style)[c]} = {c};", None))
    done: set[str] = set()
    if local_struct:
        lines.append((f"    {local_struct[0]} {local_struct[2]}" + (f" = {fn}();" if plan.struct_helper else ";"),
                      None))
        done |= set(fields) if plan.struct_helper else set()
    in_main = dict(names)           # positions held in a vec4 and read as .xyz
    for n in plan.vec4_positions:
        held = camel(words(n)) + "4"
        lines.append((f"    vec4 {held} = vec4({names[n]}, 1.0);", None))
        in_main[n] = f"{held}.xyz"
    pending = early
    for s in steps:
        if s.name in fields and plan.struct_helper:
            continue
        call = getattr(s, "helper_call", False)
        expr = s.expr if call else subst(s.expr, in_main)
        parts = terms(expr) if plan.accumulate and s.name == "color" and not call else [expr]
        if call and plan.helper_out:
            target = out_name if s.output else names[s.name]
            if not s.output and s.name not in fields:
                lines.append((f"    {s.type} {target};", None))
            lines.append((f"    {expr.replace('@OUT@', target)};", s.name))
        elif s.output:
            lines.append((f"    {out_name} = {expr};", s.name))
        elif s.name in fields:
            lines.append((f"    {names[s.name]} = {expr};", s.name))
        elif len(parts) > 1:        # vec3 color = ambient; color += diffuse; (or addTerm(color, diffuse);)
            lines.append((f"    {s.type} {names[s.name]} = {parts[0]};", s.name))
            for t in parts[1:]:
                lines.append((f"    {names[s.name]} += {t};" if plan.accumulate == "+=" else
                              f"    {acc}({names[s.name]}, {t});", s.name))
        else:
            lines.append((f"    {s.type} {names[s.name]} = {expr};", s.name))
        done.add(s.name)
        if pending and all(n in done or n not in by or n in where for n in pending[2]):
            cond, value, _ = pending
            lines.append((f"    if ({subst(cond, names)}) {{", None))
            lines.append((f"        {out_name} = {subst(value, names)};", None))
            lines.append(("        return;", None))
            lines.append(("    }", None))
            pending = None
    lines.append(("}", None))
    text = "\n".join(t for t, _ in lines) + "\n"
    if plan.glsl120:
        text = text.replace("texture(", "texture2D(")
    bug_lines = []
    if bug:
        target = bug.step
        while target in where:
            target = where[target]
        bug_lines = [i + 1 for i, (_, tag) in enumerate(lines) if tag == target]
        if not bug_lines:  # every step is written on some line, in main or in a helper
            raise AssertionError(f"no line for {bug.step}")
    return Built(text, bug_lines, gl_inputs, "120" if plan.glsl120 else "330")


def helper_name(step: str, style: str, k: int) -> str:
    base = {"n_dot_l": "lambert", "spec_power": "specularFactor", "specular": "specularTerm",
            "diffuse": "diffuseTerm", "half_vector": "halfway", "half_vec": "halfway", "normal": "unitNormal",
            "light_dir": "toLight", "view_dir": "toEye", "ambient": "ambientTerm", "spot_factor": "spotFactor",
            "color": "shade", "bump_normal": "unpackNormal", "r_dot_v": "phongCosine",
            "reflect_dir": "mirrorLight", "spot_rolloff": "rolloff", "spot_cutoff": "cutoff",
            "n_dot_h": "blinnCosine", "light_vec": "tangentLight"}.get(step, camel(words(step)))
    if style == "hungarian":
        return "fn" + base[:1].upper() + base[1:]
    if style == "long":
        return "compute" + base[:1].upper() + base[1:]
    if style == "letters":
        return base[:3] + str(k)
    return base


def reordered(steps: list[Step], rng: random.Random) -> list[Step]:
    """A random order of the steps that keeps each after the steps it reads (the output last)."""
    dep = uses(steps)
    left = [s for s in steps if not s.output]
    out = [s for s in steps if s.output]
    order: list[Step] = []
    while left:
        ready = [s for s in left if dep[s.name] <= {o.name for o in order}]
        pick = rng.choice(ready)
        order.append(pick)
        left.remove(pick)
    return order + out


# ------------------------------------------------------------------------------------------------ the plans

def random_plan(sh: Shader, rng: random.Random, bug: Bug | None, styles: str = "classic",
                planted: Shader | None = None) -> Plan:
    """A mix of transformations that fits `sh` and leaves the planted bug's text in place (`styles` "new": the
    newer ways of writing of class_styles too; `planted`: `sh` with the bug, whose new reads count as well)."""
    f = sh.family
    names = [s.name for s in sh.steps if not s.output]
    bugged = {bug.step} if bug else set()
    p = Plan(style=rng.choice(["hungarian", "letters", "long", "classic", "keep", "classic"]))
    p.decl_list = p.style == "letters" or rng.random() < 0.15
    p.glsl120 = rng.random() < 0.25
    p.struct_uniforms = rng.random() < 0.3
    p.reorder = rng.random() < 0.4
    p.ternary = rng.random() < 0.25
    p.macros = rng.random() < 0.2
    p.helper_uniforms_as_params = rng.random() < 0.6
    reads = set(idents(bug.new)) if bug else set()   # a bug that reads a step the factoring folds away
    if f in FACTORED and rng.random() < 0.25 and not (bugged | reads) & {FACTORED[f][0], *FACTORED[f][2]}:
        p.factored = True
    early_ok = f in EARLY and not (bug and bug.kind in ("missing_nl_guard", "ambient_left_out", "missing_nl_clamp",
                                                        "alpha_zero", "alpha_one", "ambient_no_material",
                                                        "diffuse_colour_missing"))
    if f in ("spot_light",) and bug and bug.step in ("diffuse", "spot_factor", "spot_cutoff", "spot_rolloff",
                                                     "spot_ramp", "spot_dot", "spot_dir", "dir_to_surface"):
        early_ok = False   # the early-out writes ambient: right only while diffuse is 0 where N·L is 0
    if bug and bug.kind in ("flipped_light", "light_not_normalized", "missing_normalize", "no_expansion",
                            "wrong_expansion") and f != "diffuse":
        early_ok = early_ok and False
    if bug and bug.kind in NEW_KINDS and bug.kind not in EARLY_SAFE:
        early_ok = False
    if early_ok and not p.factored and rng.random() < 0.25:
        p.early_return = True
    vec4_bad = bugged & set(VEC4.get(f, {})) - {"frag_color"}
    if f in VEC4 and not p.factored and not vec4_bad and rng.random() < 0.25:
        p.vec4 = True
    # inline a step or two that are read once and are not the output
    read = (planted or sh).steps    # a bug that reads another step (N·V for N·L) keeps that step a variable
    dep_users = {n: list(dict.fromkeys(users(sh.steps, n) + users(read, n))) for n in names}
    once = [n for n in names if len(dep_users[n]) == 1 and n not in bugged]
    protected = set()
    if p.early_return:
        protected |= set(EARLY[f][2])
    if p.factored:
        protected |= {FACTORED[f][0], *FACTORED[f][2]}
    if p.vec4:
        protected |= set(VEC4[f])
    once = [n for n in once if n not in protected]
    rng.shuffle(once)
    p.inline = once[: rng.choice([0, 0, 1, 2])]
    # helpers: a single step, or a chain whose inner steps are read only inside it
    left = [n for n in names if n not in p.inline and n not in protected]
    if left and rng.random() < 0.45:
        last = rng.choice(left)
        chain = [last]
        for d in sorted(uses(sh.steps)[last] | uses(read)[last]):
            if d in left and set(dep_users[d]) == {last} and rng.random() < 0.7 and d not in bugged:
                chain.insert(0, d)
        p.helpers = [chain]
    in_helpers = {c for h in p.helpers for c in h}
    vecs = [n for n in names if n in LOCAL_FIELDS and n not in p.inline and n not in in_helpers
            and n not in protected]
    if vecs and rng.random() < 0.25:
        p.struct_locals = vecs[: rng.randint(2, max(2, len(vecs)))]
    if p.struct_uniforms and p.style == "letters":
        p.decl_list = True
    if styles == "new":
        new_styles(p, sh, rng, bug, LOCAL_FIELDS)
    return p


# ---------------------------------------------------------------------------------------------------- rendering

def value_of(v):
    if isinstance(v, bool):
        return v
    if isinstance(v, (int, float)):
        return float(v)
    return [float(x) for x in str(v).split(",")]


def ranged(v):
    if isinstance(v, str) and ":" in v:
        a, b = v.split(":")
        return value_of(a), value_of(b)
    return None


#: the generator's own scenes beside each shader's default one (overrides of its entries, as a probe file has
#: them): where each bug of the catalogue shows. Kept here, not read from <family>.probes.toml, so that the class
#: and its validation do not move when the checker's probe scenes do.
OWN_SCENES = {
    "blinn_phong": {
        "terminator": {"set": {"u_light_position": "10, 0, 0.3", "u_eye_position": "-10, 0, 0.3"}},
        "terminator_broad": {"set": {"u_light_position": "10, 0, 0.3", "u_eye_position": "-10, 0, 0.3",
                                     "u_shininess": 1.0}},
        "behind": {"set": {"u_light_position": "0, 0, -4"}},
        "broad": {"set": {"u_shininess": 4.0}},
        "tight": {"set": {"u_shininess": 100.0}},
        "warm": {"set": {"u_light_position": "0, 0, 4", "u_eye_position": "0, 0, 4", "u_light_color": "1, 0.8, 0.6"}},
    },
    "diffuse": {
        "grazing": {"vary_y": {"u_light_direction": "-1, 0, -0.05 : -1, 0, 0.05"}},
        "behind": {"vary_y": {"u_light_direction": "0, 0, 1 : 0.3, 0.3, 1"}},
        "long_normals": {"vary": {"v_normal": "-8, 0, 8 : 8, 0, 8"}},
        "warm": {"set": {"u_light_diffuse": "1, 0.8, 0.6"}},
    },
    "spot_light": {
        "smooth": {"set": {"u_smooth": True}},
        "edge": {"vary": {"v_position": "0.66, 0, 0 : 0.74, 0, 0"}},
        "smooth_edge": {"set": {"u_smooth": True}, "vary": {"v_position": "0.5, 0, 0 : 0.74, 0, 0"}},
        "aside": {"set": {"u_spot_target": "0.5, 0.2, 0", "u_smooth": True}},
        "facing_away": {"vary_y": {"v_normal": "-0.5, 0, -1 : 0.5, 0, -1"}},
        "warm": {"set": {"u_smooth": True, "u_light_color": "1, 0.8, 0.6"}},
    },
    "bump_map": {
        "centre": {"vary": {"v_uv": "0, 0.21875 : 1, 0.21875"}},
        "flat": {"vary": {"v_uv": "0, 0.03125 : 1, 0.03125"}},
        "grazing": {"set": {"v_eye_dir": "-1, 0, 0.05"}, "vary_y": {"v_light_dir": "1, -0.2, 0.05 : 1, 0.2, 0.05"}},
        "grazing_broad": {"set": {"v_eye_dir": "-1, 0, 0.05", "u_shininess": 1.0},
                          "vary_y": {"v_light_dir": "1, -0.2, 0.05 : 1, 0.2, 0.05"}},
        "tight": {"set": {"u_shininess": 64.0}},
        "translucent": {"set": {"v_color": "0.9, 0.7, 0.5, 0.5"}},
        "behind": {"vary_y": {"v_light_dir": "-0.3, 0, -1 : 0.3, 0, -1"}},
    },
}
OWN_SCENES["phong"] = OWN_SCENES["blinn_phong"]


def overridden(default: dict, changes: dict) -> dict:
    """`default` with a probe-style table's entries put in (an input given anew leaves its other key)."""
    sc = {k: dict(v) for k, v in default.items()}
    for key in ("set", "vary", "vary_y"):
        for n, v in changes.get(key, {}).items():
            for other in ("set", "vary", "vary_y"):
                sc[other].pop(n, None)
            sc[key][n] = v
    return sc


def scenes(family: str, rng: random.Random) -> dict[str, dict]:
    """The scenes a submission is validated in: the default scene (<family>.toml), the generator's own
    (OWN_SCENES) and three of perturbed values ("random:k"): {name: {set, vary, vary_y, textures}}."""
    base = tomllib.loads((SHADERS / f"{family}.toml").read_text())
    default = {"set": dict(base.get("set", {})), "vary": dict(base.get("vary", {})),
               "vary_y": dict(base.get("vary_y", {})), "textures": dict(base.get("textures", {}))}
    out = {"default": default}
    for name, changes in OWN_SCENES[family].items():
        out[name] = overridden(default, changes)
    for k in range(3):
        sc = {key: dict(v) for key, v in default.items()}
        for n, v in list(sc["set"].items()):
            if isinstance(v, bool):
                sc["set"][n] = rng.random() < 0.5
            elif "arc" in n:
                sc["set"][n] = float(v) ** rng.uniform(0.6, 1.4)
            elif isinstance(v, (int, float)):
                sc["set"][n] = float(v) * rng.uniform(0.3, 2.5)
            else:
                vals = value_of(v)
                new = [x * rng.uniform(0.5, 1.5) + rng.uniform(-0.2, 0.2) for x in vals]
                if len(vals) == 4:       # an RGBA colour: a visible alpha
                    new[3] = rng.uniform(0.3, 0.9)
                if "color" in n or "ambient" in n or "diffuse" in n or "specular" in n:
                    new = [min(max(x, 0.05), 1.0) for x in new]
                sc["set"][n] = ", ".join(f"{x:.4f}" for x in new)
        out[f"random:{k}"] = sc
    return out


def probe_scenes(family: str) -> dict[str, dict]:
    """The checker's probe scenes (<family>.probes.toml), only to say in which of them a bug shows."""
    base = tomllib.loads((SHADERS / f"{family}.toml").read_text())
    default = {"set": dict(base.get("set", {})), "vary": dict(base.get("vary", {})),
               "vary_y": dict(base.get("vary_y", {})), "textures": dict(base.get("textures", {}))}
    path = SHADERS / f"{family}.probes.toml"
    probes = tomllib.loads(path.read_text()) if path.exists() else {}
    return {f"probe:{name}": overridden(default, p) for name, p in probes.items() if isinstance(p, dict)}


class Renderer:
    """Renders a fragment shader over the quad of a scene into a float32 target, with plain moderngl."""

    def __init__(self, size: int = 24):
        import moderngl
        self.ctx = moderngl.create_context(standalone=True, backend="egl")
        self.size = size
        self.fbo = self.ctx.framebuffer([self.ctx.renderbuffer((size, size), 4, dtype="f4")])
        self.textures: dict[str, object] = {}

    def texture(self, path: str):
        if path not in self.textures:
            from PIL import Image
            img = Image.open(SHADERS / path).convert("RGBA")
            self.textures[path] = self.ctx.texture(img.size, 4, img.tobytes())
        return self.textures[path]

    def render(self, frag: str, version: str, inputs: list[tuple[str, str]], gl: dict[str, str],
               uniform_types: dict[str, str], scene: dict) -> np.ndarray:
        """`frag` in `scene` (named by paper inputs; `gl` maps each to its name in `frag`); RGBA float32 HxWx4."""
        attrs, vs_decl, vs_body, cols = [], [], [], []
        corner_x = np.array([0.0, 1.0, 0.0, 1.0])
        corner_y = np.array([0.0, 0.0, 1.0, 1.0])
        pos = np.array([[-1, -1], [1, -1], [-1, 1], [1, 1]], dtype="f4")
        cols.append(pos)
        a_in, v_out = ("attribute", "varying") if version == "120" else ("in", "out")
        for k, (t, n) in enumerate(inputs):
            width = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}[t]
            data = np.zeros((4, width), dtype="f8")
            for key, corner in (("vary", corner_x), ("vary_y", corner_y)):
                if n in scene[key]:
                    a, b = (np.array(v, dtype="f8") for v in ranged(scene[key][n]))
                    data = a[None, :] + (b - a)[None, :] * corner[:, None]
            if n in scene["set"]:
                data = np.tile(np.array(value_of(scene["set"][n]), dtype="f8"), (4, 1))
            cols.append(data.astype("f4"))
            attrs.append(f"a{k}")
            vs_decl.append(f"{a_in} {t} a{k};\n{v_out} {t} {gl[n]};")
            vs_body.append(f"    {gl[n]} = a{k};")
        head = "#version 120\n" if version == "120" else "#version 330 core\n"
        vs = (head + f"{a_in} vec2 a_pos;\n" + "\n".join(vs_decl) + "\nvoid main() {\n" + "\n".join(vs_body)
              + "\n    gl_Position = vec4(a_pos, 0.0, 1.0);\n}\n")
        prog = self.ctx.program(vertex_shader=vs, fragment_shader=frag)
        buf = self.ctx.buffer(np.hstack(cols).astype("f4").tobytes())
        widths = [2] + [c.shape[1] for c in cols[1:]]
        fmt = " ".join(f"{w}f" if a in prog else f"{4 * w}x" for w, a in zip(widths, ["a_pos"] + attrs))
        present = [a for a in ["a_pos"] + attrs if a in prog]
        vao = self.ctx.vertex_array(prog, [(buf, fmt, *present)])
        unit = 0
        for n, t in uniform_types.items():
            name = gl[n]
            if t == "sampler2D":
                if name in prog:
                    self.texture(scene["textures"][n]).use(unit)
                    prog[name].value = unit
                    unit += 1
        fixed = {n: v for n, v in scene["set"].items() if n in uniform_types}
        along_x = {n: ranged(v) for n, v in scene["vary"].items() if n in uniform_types}
        along_y = {n: ranged(v) for n, v in scene["vary_y"].items() if n in uniform_types}

        def put(n, v):
            if gl[n] not in prog:
                return
            u = prog[gl[n]]
            if isinstance(v, bool):
                u.value = v
            elif isinstance(v, float):
                u.value = v
            else:
                u.value = tuple(v)

        for n, v in fixed.items():
            put(n, value_of(v))
        self.fbo.use()
        self.fbo.clear(0.0, 0.0, 0.0, 0.0)
        s = self.size
        xs = range(s) if along_x else [None]
        ys = range(s) if along_y else [None]
        for i in xs:
            for j in ys:
                for axis, k, table in (("x", i, along_x), ("y", j, along_y)):
                    for n, (a, b) in table.items():
                        t = (k + 0.5) / s
                        v = [x + (y - x) * t for x, y in zip(a, b)] if isinstance(a, list) else a + (b - a) * t
                        put(n, v)
                self.ctx.scissor = (i if i is not None else 0, j if j is not None else 0,
                                    1 if i is not None else s, 1 if j is not None else s)
                vao.render(mode=self.ctx.TRIANGLE_STRIP)
        self.ctx.scissor = None
        data = np.frombuffer(self.fbo.read(components=4, dtype="f4"), dtype="f4").reshape(s, s, 4).copy()
        vao.release()
        buf.release()
        prog.release()
        return data


def differs(a: np.ndarray, b: np.ndarray) -> bool:
    """Clearly apart somewhere: more than 64 ULP and 1e-3 (a NaN where the other has a number counts)."""
    d = ulps(a, b)
    with np.errstate(invalid="ignore"):
        far = np.abs(a.astype(np.float64) - b.astype(np.float64))
    return bool(((d > 64) & ((far > 1e-3) | np.isnan(far))).any())


def ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The distance of each pair of float32 values in units in the last place (NaN = NaN, else NaN is far)."""
    ia = a.view(np.int32).astype(np.int64)
    ib = b.view(np.int32).astype(np.int64)
    ia = np.where(ia < 0, -(ia & 0x7FFFFFFF), ia)
    ib = np.where(ib < 0, -(ib & 0x7FFFFFFF), ib)
    d = np.abs(ia - ib)
    both_nan = np.isnan(a) & np.isnan(b)
    one_nan = np.isnan(a) ^ np.isnan(b)
    return np.where(both_nan, 0, np.where(one_nan, 1 << 40, d))


# ------------------------------------------------------------------------------------------------------- the class

def generate(out: Path, n_correct: int, n_bugs: int, seed: int, ulp_limit: int, log=print,
             kinds: str = "classic", styles: str = "classic") -> list[dict]:
    """Write the class under `out` and return the manifest's entries (`kinds`: the bugs of catalogue();
    "all" plants each new kind once before the classic ones; `styles` "new": class_styles' ways of writing too)."""
    rng = random.Random(seed)
    rend = Renderer()
    fams = {f: parse(f) for f in FAMILIES}
    defaults = {f: tomllib.loads((SHADERS / f"{f}.toml").read_text()).get("set", {}) for f in FAMILIES}
    fam_scenes = {f: scenes(f, random.Random(f"{seed}:{f}")) for f in FAMILIES}
    fam_probes = {f: probe_scenes(f) for f in FAMILIES}
    originals: dict[str, dict[str, np.ndarray]] = {}
    for f, sh in fams.items():
        text = (SHADERS / f"{f}.frag").read_text()
        gl = {n: n for _, n in sh.inputs + sh.uniforms}
        originals[f] = {name: rend.render(text, "330", sh.inputs, gl, dict((n, t) for t, n in sh.uniforms), sc)
                        for name, sc in {**fam_scenes[f], **fam_probes[f]}.items()}
    entries, dropped = [], {"correct": 0, "bug": 0, "bug_invisible": 0, "bug_not_as_planted": 0}
    invisible: dict[str, int] = {}
    counts = {f: 0 for f in FAMILIES}
    plan_of_bugs = [(f, b) for f in FAMILIES for b in catalogue(fams[f], defaults[f], kinds)]
    want = [("correct", None)] * n_correct + [("bug", None)] * n_bugs
    bug_cycle = list(plan_of_bugs)
    rng.shuffle(bug_cycle)
    if kinds == "all":
        bug_cycle.sort(key=lambda fb: fb[1].kind not in NEW_KINDS)
    fam_cycle = 0
    attempts = 0
    for kind, _ in want:
        for _try in range(20):
            attempts += 1
            if kind == "correct":
                f = FAMILIES[fam_cycle % len(FAMILIES)]
                fam_cycle += 1
                bug = None
            else:
                f, bug = bug_cycle[len([e for e in entries if not e["correct"]]) % len(bug_cycle)] \
                    if _try == 0 else rng.choice(plan_of_bugs)
            sh = fams[f] if bug is None else plant(fams[f], bug)
            plan = random_plan(fams[f], rng, bug, styles, planted=sh)
            try:
                built = build(sh, plan, rng, bug)
            except Exception as exc:  # a plan that does not fit: another one
                log(f"  plan skipped ({f}, {plan.names()}): {exc!r}")
                continue
            utypes = {n: t for t, n in sh.uniforms}
            try:
                got = {name: rend.render(built.text, built.version, sh.inputs, built.inputs, utypes, sc)
                       for name, sc in fam_scenes[f].items()}
            except Exception as exc:
                log(f"  does not render ({f}, {plan.names()}): {' '.join(str(exc).split())[:300]}")
                if DEBUG:
                    log(built.text)
                dropped[kind] += 1
                continue
            dist = {name: int(ulps(got[name], originals[f][name]).max()) for name in got}
            if kind == "correct":
                if max(dist.values()) > ulp_limit:
                    log(f"  correct variant differs ({f}, {plan.names()}): {dist}")
                    dropped["correct"] += 1
                    continue
                shows = []
            else:
                shows = [name for name in got if differs(got[name], originals[f][name])]
                if not shows:
                    dropped["bug_invisible"] += 1
                    invisible[f"{f}:{bug.kind}"] = invisible.get(f"{f}:{bug.kind}", 0) + 1
                    continue
                planted = build(sh, Plan(), rng, bug)   # the bug in the bundled shader, nothing transformed
                apart = {name: int(ulps(got[name], rend.render(planted.text, "330", sh.inputs, planted.inputs,
                                                               utypes, sc)).max())
                         for name, sc in fam_scenes[f].items()}
                if max(apart.values()) > ulp_limit:    # the transformations changed what the bug does
                    log(f"  one-bug variant is not its bug ({f}, {bug.kind}, {plan.names()}): {apart}")
                    dropped["bug_not_as_planted"] += 1
                    continue
                for name, sc in fam_probes[f].items():   # where the checker's probe scenes show it
                    mine = rend.render(built.text, built.version, sh.inputs, built.inputs, utypes, sc)
                    if differs(mine, originals[f][name]):
                        shows.append(name)
            counts[f] += 1
            ident = f"{f}-{counts[f]:03d}" + ("" if bug is None else f"-{bug.kind}")
            path = out / f / f"{ident}.frag"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(built.text)
            entries.append({
                "id": ident, "family": f, "against": f, "file": str(path.relative_to(out)), "vert": None,
                "correct": bug is None, "bug": bug.kind if bug else None,
                "bug_note": bug.note if bug else None,
                "bug_line": built.bug_lines[0] if bug else None, "bug_lines": built.bug_lines,
                "steps_changed": list(bug.steps or (bug.step,)) if bug else [],
                "transforms": plan.names(), "naming": plan.style, "inputs": built.inputs,
                "shows_in": shows, "max_ulp": max(dist.values()),
            })
            break
    log(f"written {sum(e['correct'] for e in entries)} correct, {sum(not e['correct'] for e in entries)} one-bug "
        f"in {attempts} attempts; dropped {dropped}" + (f"; invisible bugs {invisible}" if invisible else ""))
    return entries


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("/work/class"))
    ap.add_argument("--correct", type=int, default=70)
    ap.add_argument("--bugs", type=int, default=60)
    ap.add_argument("--seed", type=int, default=20)
    ap.add_argument("--ulp", type=int, default=4, help="the most a correct submission may differ (default 4 ULP)")
    ap.add_argument("--kinds", choices=["classic", "new", "all"], default="classic",
                    help="the bugs planted: CATALOGUE, class_styles.NEW_CATALOGUE, or the new kinds first then all")
    ap.add_argument("--styles", choices=["classic", "new"], default="classic",
                    help="new: class_styles' newer ways of writing beside the first transformations")
    ap.add_argument("--force", action="store_true", help="replace the .frag files and manifest already there")
    args = ap.parse_args()
    if args.out.exists() and any(args.out.iterdir()) and not args.force:
        sys.exit(f"{args.out} is not empty: --force replaces the class there")
    args.out.mkdir(parents=True, exist_ok=True)
    if args.force:
        for old in args.out.glob("*/*.frag"):
            old.unlink()
    entries = generate(args.out, args.correct, args.bugs, args.seed, args.ulp, kinds=args.kinds, styles=args.styles)
    (args.out / "manifest.json").write_text(json.dumps(entries, indent=1) + "\n")
    by = {}
    for e in entries:
        by.setdefault((e["family"], e["correct"]), 0)
        by[(e["family"], e["correct"])] += 1
    for (f, ok), n in sorted(by.items()):
        print(f"  {f:12s} {'correct' if ok else 'one-bug':8s} {n}")
    print(f"manifest: {args.out / 'manifest.json'}")


if __name__ == "__main__":
    main()
