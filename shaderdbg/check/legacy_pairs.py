"""A GLSL 1.x pair (vertex + fragment) as a bundled pair's student: its built-ins as the paper's inputs.

A GLSL 1.x vertex shader reads the mesh through built-in attributes and its matrices from
OpenGL 2.1's state: the paper's attributes are matched to the built-ins of the same meaning
(``gl_Vertex`` a position as (x, y, z, 1), ``gl_Normal``, ``gl_MultiTexCoord0`` a uv as
(s, t, 0, 1)), its matrices by role (model and view are one ``gl_ModelViewMatrix``, set to
view · model; projection ``gl_ProjectionMatrix``; ``gl_NormalMatrix`` and
``gl_ModelViewProjectionMatrix`` derive from them as GL derives them, unless the paper sets its
own). Uniforms go to the fixed-function fields of either stage (``legacy_inputs``); a paper
varying that GL carries in a built-in (a uv in ``gl_TexCoord[k]``, a colour in ``gl_FrontColor``)
is the built-in's components the vertex stage writes.

    rows = builtins(mine, bundled_stages("bump_point").vertex, stages)   # {'a_position': Match(… 'gl_Vertex' …)}
"""

from __future__ import annotations

import dataclasses
import re
from typing import NamedTuple

import numpy as np

from ..compare import paper as papers
from ..scene.mesh import role_of, semantic_of
from ..scene.spec import SceneSpec
from . import legacy_inputs
from .correspond import Frames, Match, _width, agrees, candidates
from .legacy_inputs import Route
from .names import similarity, words
from .targets import paper_inputs

#: a mesh attribute's meaning -> the built-in attribute, and its conversion (``legacy_inputs.FORMS``)
ATTRIBUTES = {"position": ("gl_Vertex", "w1"), "normal": ("gl_Normal", "same"), "uv": ("gl_MultiTexCoord0", "st01")}
#: a matrix's role -> the built-ins that carry it, the first the student reads being shown
MATRICES = {"model": ("gl_ModelViewMatrix", "gl_ModelViewProjectionMatrix", "gl_NormalMatrix"),
            "view": ("gl_ModelViewMatrix", "gl_ModelViewProjectionMatrix", "gl_NormalMatrix"),
            "modelview": ("gl_ModelViewMatrix", "gl_ModelViewProjectionMatrix", "gl_NormalMatrix"),
            "projection": ("gl_ProjectionMatrix", "gl_ModelViewProjectionMatrix"),
            "mvp": ("gl_ModelViewProjectionMatrix",), "normal": ("gl_NormalMatrix",)}
NOTES = {"model": "gl_ModelViewMatrix = view · model", "view": "gl_ModelViewMatrix = view · model",
         "normal": "derived from gl_ModelViewMatrix unless set"}


class Builtin(NamedTuple):
    """A vertex step GL carries in a built-in varying: the components the student's vertex stage writes."""

    text: str
    line: int | None


def builtins(mine: dict, own_vertex, stages) -> tuple[dict[str, Match], dict[str, str]]:
    """The paper's attributes and matrices the student's GLSL 1.x vertex stage reads as built-ins.

    Returns:
        (paper -> its Match, found by "role"; role -> the paper matrix of that role).
    """
    student = stages.vertex
    if student.legacy is None:
        return {}, {}
    read = legacy_inputs.fields(student)
    out, roles = {}, {}
    for v in own_vertex.info.globals:
        if v.name not in mine:
            continue
        if v.storage == "in" and semantic_of(v.name) in ATTRIBUTES:
            path, form = ATTRIBUTES[semantic_of(v.name)]
            paths, note = ([path] if path in read else []), legacy_inputs.FORMS[form] if form != "same" else None
        elif v.storage == "in":      # the student's own attribute of that meaning (a vec3 tangent for a vec4)
            same = [a for a in student.info.globals if a.storage == "in" and a.name not in student.legacy.names
                    and semantic_of(a.name) == semantic_of(v.name) is not None]
            if len(same) == 1:
                out[v.name] = Match(v.name, "input", same[0].name, same[0].line, "role",
                                    similarity(v.name, same[0].name), stage="vertex")
            continue
        elif v.storage == "uniform" and role_of(v) in MATRICES:
            roles[role_of(v)] = v.name
            paths, note = [p for p in MATRICES[role_of(v)] if p in read], NOTES.get(role_of(v))
        else:
            continue
        if paths:
            line = legacy_inputs.line_of(student, Route((paths[0],), "same"))
            out[v.name] = Match(v.name, "input", paths[0], line, "role", similarity(v.name, paths[0]),
                                stage="vertex", note=note)
    return out, roles


def routes(free: list[str], mine: dict, stages) -> dict[str, Route]:
    """The paper uniforms still unmatched that a GLSL 1.x stage reads from fixed-function state (the vertex
    stage's first): ``legacy_inputs.by_role``, and a colour uniform as the vertex stage's ``gl_Color``."""
    out: dict[str, Route] = {}
    for sh in (stages.vertex, stages.fragment):
        if sh.legacy is None:
            continue
        left = [p for p in free if p not in out and mine[p][2] == "uniform"]
        out.update(legacy_inputs.by_role(left, mine, sh))
        if sh is stages.vertex and "gl_Color" in legacy_inputs.fields(sh):
            colour = [p for p in left if p not in out and mine[p][0] == "vec4" and set(words(p)) == {"color"}]
            if colour:
                out[colour[0]] = Route(("gl_Color",), "same")
    return out


def given(pairs: tuple, mine: dict, stages) -> tuple[dict[str, Route], tuple]:
    """The --map pairs that give a paper input a fixed-function field (``gl_…``) of either GLSL 1.x stage (the
    stage that reads it), as routes; the others as they were.

    Raises:
        UsageError: a field neither stage reads, or that cannot hold the paper's type (``legacy_inputs.given``).
    """
    legacy = [sh for sh in (stages.vertex, stages.fragment) if sh.legacy is not None]
    out, rest = {}, []
    for paper, text in pairs:
        if paper in mine and text.strip().startswith("gl_") and legacy:
            paths = [p.strip() for p in text.split(",")]
            reads = [sh for sh in legacy if all(p in legacy_inputs.fields(sh) for p in paths)]
            out[paper] = legacy_inputs.given(paper, text, mine, (reads or legacy)[0])
        else:
            rest.append((paper, text))
    return out, tuple(rest)


def stage_of(route: Route, stages) -> str:
    """Where a route's field is read: the vertex stage's fields first."""
    return "vertex" if stages.vertex.legacy is not None and route.paths[0] in legacy_inputs.fields(stages.vertex) \
        else "fragment"


def varyings(paper_varyings: list[str], worked: dict, vtraces: dict) -> dict[str, Builtin]:
    """The paper's varyings that GL carries in a built-in the student's GLSL 1.x vertex stage writes: a vec2
    uv as ``gl_TexCoord[k].st`` (the lowest k written), a colour as ``gl_FrontColor`` (``.rgb`` for a vec3)."""
    written = candidates(next(iter(vtraces.values())).trace)
    tex = sorted(n for n in written if re.fullmatch(r"gl_TexCoord\[\d+\]", n))
    first = next(iter(worked.values())).vertex
    out = {}
    for step in paper_varyings:
        if step not in first.steps:
            continue
        width, w = first.runs(step)[-1].value.components, set(words(step))
        if width == 2 and tex and w & {"uv", "texcoord", "st", "coord"}:
            out[step] = Builtin(f"{tex[0]}.st", written[tex[0]])
        elif width in (3, 4) and "color" in w and "gl_FrontColor" in written:
            out[step] = Builtin("gl_FrontColor" + (".rgb" if width == 3 else ""), written["gl_FrontColor"])
    return out


def carried(rows: list[Match], vertex_steps: list[Match], builtin: dict[str, Builtin]) -> list[Match]:
    """The varying rows, each paper varying carried in a built-in shown as that built-in, found "legacy"
    (its vertex step too, unless --map gave it)."""
    steps = {m.paper: m for m in vertex_steps}
    out = []
    for row in rows:
        b = builtin.get(row.paper)
        step = steps.get(row.paper)
        if b is None or step is None or step.student != b.text:
            out.append(row)
            continue
        step.how = "legacy" if step.how == "given" else step.how
        root, _, part = b.text.partition(".")
        out.append(Match(row.paper, "varying", root, b.line, "legacy", similarity(row.paper, root),
                         note=f"its .{part}" if part else None))
    return out


def variable_of(name: str | None) -> str | None:
    """The variable a step's name reads: ``vec4(p, 1.0)``'s `p` (``points``), else the name."""
    point = re.fullmatch(r"vec4\((\w+), 1\.0\)", name or "")
    return point.group(1) if point else name


def points(steps: list[Match], vtraces: dict, worked: dict) -> None:
    """A paper vertex step that is a point (a vec4 whose w is 1 at every vertex) that no variable holds, held
    by a student's vec3 as its xyz (GL 2.1's ``vec3(gl_ModelViewMatrix * gl_Vertex)``): judged as
    ``vec4(p, 1.0)``, found by value."""
    frames = Frames(vtraces)
    lines = candidates(next(iter(vtraces.values())).trace)
    placed = {m.student for m in steps if m.student}
    for m in steps:
        if m.how != "none":
            continue
        runs = [w.runs(m.paper)[-1].value for w in worked.values()]
        if runs[0].components != 4 or not all(np.all(np.asarray(r.value)[..., 3] == 1.0) for r in runs):
            continue
        for n in lines:
            name = f"vec4({n}, 1.0)"
            if n not in placed and _width(frames, n, worked) == 3 and agrees(frames, name, m.paper, worked):
                m.student, m.line, m.how, m.score = name, lines[n], "value", similarity(m.paper, n)
                placed.add(n)
                break


def unseen(against: str, probe, roles: dict[str, str], worked) -> tuple[str, ...]:
    """The paper's vertex steps that a GLSL 1.x vertex stage has no value for: those that change when the
    model matrix is taken into the view (model' = view · model, view' = I), as GL 2.1's one model-view
    matrix has no world space (``world_position``)."""
    if "model" not in roles or "view" not in roles:
        return ()
    fused = scene(probe.spec, SceneSpec({}, {}, {}, {}, probe.spec.size), {}, [], roles).set["gl_ModelViewMatrix"]
    spec = SceneSpec({**probe.spec.set, roles["model"]: fused, roles["view"]: _text(np.eye(4))}, probe.spec.vary,
                     probe.spec.vary_y, probe.spec.textures, probe.spec.size)
    moved = papers.paper_of(against).evaluate(paper_inputs(against, dataclasses.replace(probe, spec=spec))).vertex
    mine = worked.vertex
    return tuple(n for n in mine.steps if not np.allclose(mine.runs(n)[-1].value.value, moved.runs(n)[-1].value.value,
                                                          atol=1e-6, equal_nan=True))


def scene(paper_spec: SceneSpec, spec: SceneSpec, routes: dict[str, Route], held: list[str],
          roles: dict[str, str]) -> SceneSpec:
    """A probe scene for a GLSL 1.x pair: ``legacy_inputs.apply``'s, and the paper's matrices as GL's:
    gl_ModelViewMatrix = view · model (identity where the paper's scene gives none), gl_ProjectionMatrix,
    and a normal matrix or an MVP the paper sets as it is."""
    out = legacy_inputs.apply(paper_spec, spec, routes, held)
    if not roles:
        return out
    out = SceneSpec(dict(out.set), dict(out.vary), dict(out.vary_y), dict(out.textures), out.size)
    given = paper_spec.set

    def matrix(role: str) -> np.ndarray:
        name = roles.get(role)
        if name is None or name not in given:
            return np.eye(4)
        return np.array(_floats(given[name]), dtype=np.float64).reshape(4, 4).T      # column-major

    if "modelview" in roles and roles["modelview"] in given:
        mv = matrix("modelview")
    else:
        mv = matrix("view") @ matrix("model")
    out.set["gl_ModelViewMatrix"] = _text(mv)
    out.set["gl_ProjectionMatrix"] = _text(matrix("projection"))
    for role, path in (("normal", "gl_NormalMatrix"), ("mvp", "gl_ModelViewProjectionMatrix")):
        if roles.get(role) in given:
            out.set[path] = given[roles[role]]
    return out


def _floats(value) -> list[float]:
    if isinstance(value, str):
        return [float(x) for x in value.replace("(", "").replace(")", "").split(",")]
    return [float(x) for x in np.ravel(value)]


def _text(m: np.ndarray) -> str:
    return ", ".join(repr(float(x)) for x in m.T.ravel())
