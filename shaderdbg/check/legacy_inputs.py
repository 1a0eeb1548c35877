"""A GLSL 1.x student's fixed-function state as the paper's inputs: which field is which input, and the conversion.

The handout's shaders read the paper's inputs from OpenGL 2.1's state: a light's colour from
``gl_LightSource[0].diffuse`` (a vec4), its direction from ``gl_LightSource[0].position`` (w = 0,
pointing towards the light), the texture coordinate from ``gl_TexCoord[0]``. A `Route` carries a
paper input to the legacy paths it is set at, by the names ``--set`` takes, with the conversion
fixed-function GL's conventions ask for: a colour or a point (x, y, z) is (x, y, z, 1), a paper's
direction of travel is the position (−x, −y, −z, 0), a texture coordinate (s, t) is (s, t, 0, 1).
The conversion follows GL's convention, not the student's, so a flipped light still fails.

    routes = by_role(["u_light_direction", …], own, student)   # {'u_light_direction': Route(…)}
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from ..errors import UsageError
from ..scene.spec import SceneSpec, parse_sweep
from .names import words

#: conversions: paper value -> legacy value, and how the mapping table shows them
FORMS = {"same": "as it is", "w1": "(xyz, 1)", "neg_w0": "(−xyz, 0)", "st01": "(st, 0, 1)",
         "split": "x, y, z one a field", "degrees": "acos, in degrees", "aim": "minus the light's position"}
#: a point light's attenuation (k_c, k_l, k_q), one fixed-function field a coefficient
ATTENUATION = ("gl_LightSource.constantAttenuation", "gl_LightSource.linearAttenuation",
               "gl_LightSource.quadraticAttenuation")
#: fields a student multiplies by where the paper has no input for them: held at 1, so that the
#: product is the paper's single colour (GL would give a material diffuse of 0.8)
NEUTRAL = ("diffuse",)
#: fields that may stand for one another when matching by behaviour: a colour for a colour…
FAMILIES = ({"gl_LightSource.ambient", "gl_LightSource.diffuse", "gl_LightSource.specular", "gl_LightModel.ambient",
             "gl_FrontMaterial.ambient", "gl_FrontMaterial.diffuse", "gl_FrontMaterial.specular",
             "gl_FrontMaterial.emission"},
            {"gl_LightSource.position"}, {"gl_FrontMaterial.shininess", "gl_LightSource.spotExponent"},
            {"gl_TexCoord"}, {"gl_Color", "gl_SecondaryColor"})
_FIELD = re.compile(r"^(gl_\w+)(?:\[(\d+)\])?(?:\.(\w+))?$")


@dataclass(frozen=True)
class Route:
    """A paper input carried to a legacy shader's fixed-function state.

    Attributes:
        paths: the legacy paths set to its value (a light's colour may be both its diffuse and specular).
        form: the conversion (a key of ``FORMS``).
    """

    paths: tuple[str, ...]
    form: str
    origin: str | None = None       # "aim": the paper input subtracted (the light's position)

    @property
    def label(self) -> str:
        """The student's name for it, as ``--map`` takes it back."""
        return ", ".join(self.paths)

    @property
    def note(self) -> str | None:
        return None if self.form == "same" else FORMS[self.form]

    def values(self, value, origin=None) -> dict:
        """Each legacy path's value for a paper value (``convert``'s; a split vector's components one a path,
        an aimed point minus `origin`)."""
        if self.form == "split":
            items = _items(value)
            return {p: items[i] for i, p in enumerate(self.paths)}
        if self.form == "aim":
            there = _items(origin if origin is not None else (0.0, 0.0, 0.0))
            return {p: ", ".join(repr(a - b) for a, b in zip(_items(value), there)) for p in self.paths}
        if self.form == "degrees":
            return {p: math.degrees(math.acos(max(-1.0, min(1.0, _items(value)[0])))) for p in self.paths}
        return {p: self.convert(value) for p in self.paths}

    def convert(self, value):
        """A probe scene's value (a --set string, a number, a list) in the legacy field's form."""
        items = [float(x) for x in str(value).strip().strip("()").split(",")] if isinstance(value, str) \
            else [float(x) for x in (value if isinstance(value, (list, tuple)) else [value])]
        width = {"w1": 3, "neg_w0": 3, "st01": 2}.get(self.form)
        if width and len(items) == 1:
            items = items * width      # one number fills the vector, as --set does
        if self.form == "w1":
            items = items + [1.0]
        elif self.form == "neg_w0":
            items = [-x for x in items] + [0.0]
        elif self.form == "st01":
            items = items + [0.0, 1.0]
        return ", ".join(repr(x) for x in items) if len(items) > 1 else items[0]

    def invert(self, value):
        """A legacy field's value back in the paper's form (the inverse of ``convert``)."""
        items = [float(x) for x in str(value).strip().strip("()").split(",")] if isinstance(value, str) \
            else [float(x) for x in np.ravel(value)]
        if self.form in ("w1", "neg_w0", "st01"):
            items = items[:2 if self.form == "st01" else 3]
        if self.form == "neg_w0":
            items = [-x for x in items]
        return ", ".join(repr(x) for x in items) if len(items) > 1 else items[0]

    def sweep(self, value) -> tuple:
        a, b = parse_sweep(self.label, value)
        return self.convert(a), self.convert(b)


def _items(value) -> list[float]:
    if isinstance(value, str):
        return [float(x) for x in value.strip().strip("()").split(",")]
    return [float(x) for x in np.ravel(value)]


def fields(student) -> dict[str, str]:
    """The legacy paths a GLSL 1.x shader reads that can stand for a paper input: path -> type (a spot's
    cosine is read through its cut-off angle, which it derives from)."""
    t = student.legacy
    if t is None:
        return {}
    leaves = t.leaves()
    read = sorted(t.reads())
    read += [p.replace("spotCosCutoff", "spotCutoff") for p in read if p.endswith(".spotCosCutoff")]
    return {p: leaves[p] for p in sorted(set(read)) if p in leaves and _FIELD.match(p)
            and not p.endswith(("halfVector", "spotCosCutoff"))}     # derived: they follow their sources


def _role(paper: str, own: dict) -> list[str]:
    """The fixed-function fields a paper input stands for, as (root, field) patterns: the light's,
    the material's, the light model's, the texture coordinates, the colour."""
    w = set(words(paper))
    ptype = own[paper][0]
    if ptype == "vec2" and w & {"uv", "texcoord", "st", "coord"}:
        return ["gl_TexCoord"]
    if own[paper][2] == "in" and ptype == "vec4" and w == {"color"}:
        return ["gl_Color"]
    if "attenuation" in w and ptype == "vec3":
        return list(ATTENUATION)
    if "spot" in w:
        if w & {"target", "direction", "dir"} and ptype == "vec3":
            return ["gl_LightSource.spotDirection"]
        if w & {"arc", "cutoff", "cos", "angle"} and ptype == "float":
            return ["gl_LightSource.spotCutoff"]
        if "exponent" in w:
            return ["gl_LightSource.spotExponent"]
        return []
    if "light" in w:
        if w & {"direction", "position", "dir"} and own[paper][2] == "uniform":
            return ["gl_LightSource.position"]
        for part in ("ambient", "diffuse", "specular"):
            if part in w:
                return [f"gl_LightSource.{part}"]
        if "color" in w:
            separate = any({"light", "specular"} <= set(words(p)) for p in own)
            return ["gl_LightSource.diffuse"] + ([] if separate else ["gl_LightSource.specular"])
        return []
    if "shininess" in w:
        return ["gl_FrontMaterial.shininess"]
    if "emission" in w:
        return ["gl_FrontMaterial.emission"]
    if "ambient" in w and not w & {"material", "color"}:
        return ["gl_LightModel.ambient"]
    for part in ("ambient", "diffuse", "specular"):
        if part in w and (w & {"material", "color"}):
            return [f"gl_FrontMaterial.{part}"]
    return []


def _form(paper: str, ptype: str, path: str, ltype: str) -> str | None:
    """The conversion from a paper input of `ptype` to a legacy field (None: it cannot be that field)."""
    if path.endswith("spotCutoff"):
        return "degrees" if ptype == ltype == "float" else None      # the paper's cosine, GL's angle
    if path.endswith("spotDirection") and ptype == ltype == "vec3":
        return "same" if "direction" in words(paper) or "dir" in words(paper) else "aim"
    if path.endswith("Attenuation") and ptype == "vec3" and ltype == "float":
        return "split"
    if ptype == ltype:
        return "same"
    if ptype == "vec3" and ltype == "vec4":
        if path.endswith(".position") and "direction" in words(paper):
            return "neg_w0"      # the paper's direction of travel; GL's w = 0 position points at the light
        return "w1"
    if ptype == "vec2" and ltype == "vec4" and path.startswith("gl_TexCoord"):
        return "st01"
    return None


def _pattern(path: str) -> str:
    root, _, field = _FIELD.match(path).groups()
    return f"{root}.{field}" if field else root


def by_role(papers: list[str], own: dict, student) -> dict[str, Route]:
    """The paper inputs whose fixed-function field the student reads, each with its route.

    Args:
        papers: the paper inputs still unmatched.
        own: the paper's interface (name -> (type, line, storage)).
        student: the student's shader (legacy).

    Returns:
        paper -> Route, no legacy path used twice.
    """
    read = fields(student)
    out, taken = {}, set()
    for paper in papers:
        wanted = _role(paper, own)
        paths = []
        for pattern in wanted:
            found = sorted(p for p in read if _pattern(p) == pattern and p not in taken)
            if found:
                paths.append(found[0])
        if not paths:
            continue
        forms = {_form(paper, own[paper][0], p, read[p]) for p in paths}
        if len(forms) != 1 or None in forms or (forms == {"split"} and len(paths) != 3):
            continue
        form = forms.pop()
        origin = _origin(own) if form == "aim" else None
        if form == "aim" and origin is None:
            continue
        out[paper] = Route(tuple(paths), form, origin)
        taken |= set(paths)
    return out


def _origin(own: dict) -> str | None:
    """The paper's light position, which an aimed spot's target is taken from."""
    return next((p for p in own if own[p][0] == "vec3" and {"light", "position"} <= set(words(p))), None)


def candidates(paper: str, own: dict, student, taken: set[str]) -> list[Route]:
    """Every field the student reads that could carry `paper`'s value (for matching by behaviour): of the
    family of the field its name asks for (a colour for a colour), with the conversion."""
    read = fields(student)
    roles = set(_role(paper, own))
    family = set().union(*(f for f in FAMILIES if f & roles))
    out = []
    for path, ltype in read.items():
        form = _form(paper, own[paper][0], path, ltype)
        if form is not None and path not in taken and _pattern(path) in family:
            out.append(Route((path,), form))
    return out


def given(paper: str, text: str, own: dict, student) -> Route | None:
    """A ``--map PAPER=gl_…`` (one legacy path, or several comma-separated), its conversion worked out.

    Returns:
        The Route, or None where `text` names no legacy path.

    Raises:
        UsageError: a legacy path the shader does not read, or that cannot hold the paper's type.
    """
    paths = tuple(p.strip() for p in text.split(","))
    if not all(p.startswith("gl_") for p in paths):
        return None
    read = fields(student)
    for p in paths:
        if p not in read:
            raise UsageError(f"--map {paper}={text}: {student.name} does not read {p} "
                             f"(it reads: {', '.join(read) or 'no fixed-function state'}).")
    forms = {_form(paper, own[paper][0], p, read[p]) for p in paths}
    if len(forms) != 1 or None in forms:
        raise UsageError(f"--map {paper}={text}: the paper's {paper} is a {own[paper][0]}, which "
                         f"{', '.join(f'{p} ({read[p]})' for p in paths)} cannot hold.")
    return Route(paths, forms.pop())


def apply(paper_spec: SceneSpec, spec: SceneSpec, routes: dict[str, Route], held: list[str]) -> SceneSpec:
    """`spec` (a probe scene already in the student's own names) with each routed paper input of
    `paper_spec` (the same scene in the paper's names) set at its legacy paths, converted; the multiplying
    fields `held` (``neutral``) at 1."""
    if not routes and not held:
        return spec
    out = SceneSpec(dict(spec.set), dict(spec.vary), dict(spec.vary_y), dict(spec.textures), spec.size)
    for paper, route in routes.items():
        for table, theirs in ((paper_spec.set, out.set), (paper_spec.vary, out.vary),
                              (paper_spec.vary_y, out.vary_y)):
            if paper in table and table is paper_spec.set:
                theirs.update(route.values(table[paper], paper_spec.set.get(route.origin)))
            elif paper in table:
                a, b = parse_sweep(route.label, table[paper])
                start, end = route.values(a), route.values(b)
                theirs.update({path: (start[path], end[path]) for path in route.paths})
    for path in held:
        out.set.setdefault(path, "1, 1, 1, 1")
    return out


def unapply(spec: SceneSpec, out: SceneSpec, routes: dict[str, Route]) -> SceneSpec:
    """`out` (`spec`, a scene in the student's names, renamed for its own inputs) with each routed paper input
    read back from its legacy field in `spec` (the inverse of ``apply``)."""
    for paper, route in routes.items():
        if route.form in ("split", "aim", "degrees"):
            _unapply_worked(spec, out, paper, route, routes)
            continue
        for table, theirs in ((spec.set, out.set), (spec.vary, out.vary), (spec.vary_y, out.vary_y)):
            if route.paths[0] in table:
                value = table[route.paths[0]]
                if table is spec.set:
                    theirs[paper] = route.invert(value)
                else:
                    a, b = parse_sweep(route.label, value)
                    theirs[paper] = (route.invert(a), route.invert(b))
    return out


def _unapply_worked(spec: SceneSpec, out: SceneSpec, paper: str, route: Route, routes: dict) -> None:
    """A split, aimed or angled field's value read back as the paper's (held values only)."""
    if not all(p in spec.set for p in route.paths):
        return
    if route.form == "split":
        out.set[paper] = ", ".join(repr(_items(spec.set[p])[0]) for p in route.paths)
    elif route.form == "degrees":
        out.set[paper] = math.cos(math.radians(_items(spec.set[route.paths[0]])[0]))
    else:
        light = next((r for r in routes.values() if r.paths[0].endswith(".position")), None)
        there = _items(light.invert(spec.set[light.paths[0]])) if light and light.paths[0] in spec.set else [0.0] * 3
        out.set[paper] = ", ".join(repr(a + b) for a, b in zip(_items(spec.set[route.paths[0]]), there))


def neutral(routes: dict[str, Route], student) -> list[str]:
    """The light and material colours the student reads that no paper input is routed to."""
    routed = {p for r in routes.values() for p in r.paths}
    return [p for p in fields(student) if p not in routed and _pattern(p).split(".")[-1] in NEUTRAL
            and _pattern(p).split(".")[0] in ("gl_LightSource", "gl_FrontMaterial")]


def assignments(free_paper: list[str], own: dict, theirs: dict, student, taken: set[str],
                limit: int) -> tuple[list[dict], int]:
    """Every assignment of the unmatched paper inputs to the student's unmatched own inputs of the same
    type and storage, or to the fixed-function fields it reads (each with its conversion); as many
    inputs assigned as can be, nothing used twice.

    Returns:
        (the assignments, paper -> a name or a Route; how many there are: none returned beyond `limit`).
    """
    options = {}
    for p in free_paper:
        mine = [s for s in theirs if (theirs[s][0], theirs[s][2]) == (own[p][0], own[p][2])]
        options[p] = mine + candidates(p, own, student, taken)
    found: list[dict] = []
    best = 0

    def used(choice) -> set:
        return set(choice.paths) if isinstance(choice, Route) else {choice}

    def walk(i: int, chosen: dict, busy: set) -> None:
        nonlocal best
        if len(found) > 50 * limit:
            return
        if i == len(free_paper):
            best = max(best, len(chosen))
            found.append(dict(chosen))
            return
        p = free_paper[i]
        for choice in options[p]:
            if not used(choice) & busy:
                chosen[p] = choice
                walk(i + 1, chosen, busy | used(choice))
                del chosen[p]
        walk(i + 1, chosen, busy)

    walk(0, {}, set())
    full = [a for a in found if len(a) == best]
    if len(full) > limit or len(found) > 50 * limit:
        return [{}], max(len(full), 50 * limit if len(found) > 50 * limit else 0)
    return full or [{}], len(full)


def line_of(student, route: Route) -> int | None:
    """The first line where the student reads any of a route's fields."""
    lines = []
    for path in route.paths:
        root, _, name = _FIELD.match(path).groups()
        use = student.legacy.uses.get(root)
        if use is not None:
            lines += sorted(use.field_lines.get(name, set()) | use.field_lines.get(None, set()) or use.lines)[:1]
    return min(lines) if lines else None
