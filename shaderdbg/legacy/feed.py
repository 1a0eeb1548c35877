"""A scene given in legacy names fed to translated shaders: fixed-function values held, derived or defaulted."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

import numpy as np

from ..errors import BadValue
from ..scene.spec import SceneSpec, value_of
from ..types import glsl_type
from .builtins import BUILTINS, MESH_ATTRIBUTES, PATH_RE, PREFIX, UNIFORMS, _is_legacy
from .state import LegacyState, StateValue, default, fixed_function_state

if TYPE_CHECKING:      # a type only: translate builds on this module
    from .translate import Translation


def _feed(stages: list[Translation], spec: SceneSpec, vertices: dict, probe: str,
          interpolated: bool) -> tuple[SceneSpec, dict, dict[str, "LegacyState"]]:
    """The scene of one program's legacy stages in translated names, with their one fixed-function state.

    Every legacy uniform a stage declares is held: at the value given, else derived,
    else OpenGL 2.1's default, the same value in both stages. A built-in input is held
    (GL's initial value unless given) or swept, unless `interpolated`: then it is left
    to the vertex stage (and a value given for it to ``pipeline.vertex.split_scene``, which
    refuses it). gl_Color, gl_SecondaryColor and gl_FogCoord attributes are GL's current
    values unless given; the mesh supplies the other attributes.

    Args:
        stages: the legacy translations, the vertex stage's first.
        spec: the scene in the user's names.
        vertices: --vertex lists, attribute -> values, by the user's names.
        probe: the probe as the user wrote it (for the reports).
        interpolated: the fragment's inputs come from a vertex stage.

    Returns:
        (spec, vertices) in translated names, and each stage's LegacyState by stage.

    Raises:
        UnknownVariable: an unknown legacy name or field (close matches offered).
        BadValue: a malformed value, an output given a value, a value given to a built-in
            no stage reads (other than by --set), a sweep a derived value would have to follow.
    """
    leaves = {t.stage: t.leaves() for t in stages}
    out, out_vertices = SceneSpec({}, {}, {}, dict(spec.textures), spec.size), {}
    given, swept, unread, fed = {}, set(), {}, set()
    for option, table, target in (("--set", spec.set, out.set), ("--vary", spec.vary, out.vary),
                                  ("--vary-y", spec.vary_y, out.vary_y), ("--vertex", vertices, out_vertices)):
        for raw_path, raw in table.items():
            path = raw_path.replace(" ", "")
            if not _is_legacy(path):
                target[raw_path] = raw
                continue
            t = _owner(stages, path)
            b, leaf_type = t._check(path, option)
            if b.kind == "uniform" and option == "--vertex":
                raise BadValue(f"'{path}' is a uniform: give it with --set; --vertex takes attributes.")
            if b.kind == "uniform" and option == "--set":
                given[path] = value_of(raw, glsl_type(leaf_type), path).astype(np.float64)
                continue
            if b.kind == "input" and interpolated:
                target[t.core_path(path)] = raw
                continue
            readers = [s for s in stages if path in leaves[s.stage]] if b.kind == "uniform" else \
                [t] if path in leaves[t.stage] else []
            if b.kind == "uniform" and any(s.stage == "vertex" for s in readers):
                raise BadValue(f"cannot sweep vertex-stage uniform '{path}'; sweep an attribute instead.")
            if not readers:
                if option != "--set":
                    what = f"sweep '{path}'" if option.startswith("--vary") else f"give '{path}' per vertex"
                    raise BadValue(f"cannot {what}: the shader does not read it.")
                unread[path] = value_of(raw, glsl_type(leaf_type), path)
                continue
            (swept if b.kind == "uniform" else fed).add(path)
            target[readers[0].core_path(path)] = raw
    declared = {p: s for s in reversed(stages) for p in leaves[s.stage]}     # path -> the first stage declaring it
    held = [p for p in dict.fromkeys(p for s in stages for p in leaves[s.stage])
            if PATH_RE.match(p).group(1) in UNIFORMS and p not in swept]
    values = fixed_function_state(given, held)
    for path, v in values.items():
        clash = swept & set(v.sources)
        if clash and any(path in s.reads() for s in stages):    # one no stage reads keeps GL's derivation
            raise BadValue(f"cannot sweep '{min(clash)}': {path}, which the shader reads, is derived from it "
                           f"and a derived value cannot follow a sweep; sweep {path} itself.")
    for path in held:
        out.set[declared[path].core_path(path)] = values[path].value.astype(np.float32)
    defaulted = {s.stage: set() for s in stages}
    for s in stages:
        for path in leaves[s.stage]:
            b = s.builtins[PATH_RE.match(path).group(1)]
            if path in fed or b.kind == "uniform" or (b.kind == "input" and interpolated) \
                    or (b.kind == "attribute" and _mesh_attribute(path)):
                continue
            out.set[s.core_path(path)] = default(path).astype(np.float32)
            defaulted[s.stage].add(path)
    extra = {p: v for p, v in values.items() if p not in declared}
    extra |= {p: StateValue(np.asarray(v, np.float64), "held") for p, v in given.items() if p not in values}
    for p, v in unread.items():
        extra[p] = StateValue(np.asarray(v, np.float64), "held")
    # what no stage reads is reported once, with the first stage's state
    return out, out_vertices, {s.stage: LegacyState(s, probe, values, defaulted[s.stage], extra if i == 0 else {},
                                                    s.reads()) for i, s in enumerate(stages)}


def _owner(stages: list[Translation], path: str) -> Translation:
    """The stage whose built-in a legacy path names: one that takes a value for it (the vertex
    stage's gl_Color attribute before the fragment's gl_Color input), else one that has it."""
    root = re.split(r"[.\[]", path, maxsplit=1)[0]
    having = [t for t in stages if root in BUILTINS[t.stage]]
    settable = [t for t in having if BUILTINS[t.stage][root].kind in ("uniform", "input", "attribute")]
    return (settable or having or stages)[0]


def _mesh_attribute(path: str) -> str | None:
    """What the mesh supplies for a built-in attribute (``gl_MultiTexCoord2`` -> its uv), or None."""
    return MESH_ATTRIBUTES.get(PATH_RE.match(path).group(1).rstrip("0123456789"))


def prepare_stages(fragment: Translation | None, vertex: Translation | None, spec: SceneSpec, probe: str,
                   stage: str, vertices: dict | None = None):
    """``Translation.prepare`` for a program with the user's vertex stage, either stage legacy or both.

    The two stages read one fixed-function state (``--set gl_ModelViewMatrix=…`` reaches
    both, and what derives from it follows it in both). The fragment's built-in inputs
    are interpolated from the vertex stage; the vertex stage's built-in attributes come
    from the mesh (gl_Vertex, gl_Normal, gl_MultiTexCoordN) or GL's current values.

    Args:
        fragment, vertex: the stages' translations (None: a core shader, or no fragment shader).
        spec: the scene in the user's names.
        probe: the probe as the user wrote it.
        stage: the probe's stage, "vertex" or "fragment".
        vertices: --vertex lists by the user's names.

    Returns:
        (spec, probe, vertices) in translated names, and the fragment's and the vertex
        stage's LegacyState (None for a core one).
    """
    stages = [t for t in (vertex, fragment) if t is not None]
    if not stages:
        return spec, probe, dict(vertices or {}), None, None
    spec, vertices, states = _feed(stages, spec, dict(vertices or {}), probe, interpolated=True)
    mine = fragment if stage == "fragment" else vertex
    return (spec, mine.expression(probe) if mine is not None else probe, vertices,
            states.get("fragment"), states.get("vertex"))


def link_sizes(*translations: Translation | None) -> dict[str, int]:
    """The sizes to declare the built-in arrays at that two stages of one program share.

    GLSL links a uniform or an interface variable only when both stages declare it alike,
    and each translation declares ``sdbg_gl_TexCoord``, ``sdbg_gl_LightSource``… as large
    as its own shader reads: both must take the larger (``translate(sizes=…)``).

    Returns:
        built-in -> size, for the arrays declared at different sizes (empty: they link as they are).
    """
    legacy = [t for t in translations if t is not None]
    if len(legacy) < 2:
        return {}
    out = {}
    for name in set.intersection(*(set(t.builtins) for t in legacy)):
        b = [t.builtins[name] for t in legacy]
        if b[0].size and len({x.core or PREFIX + name for x in b}) == 1:
            sizes = {t.declared_size(name) for t in legacy}
            if len(sizes) > 1:
                out[name] = max(sizes)
    return out


def prepare(translation: Translation | None, spec: SceneSpec, probe: str):
    """``Translation.prepare`` for a legacy shader; the spec and probe unchanged (and no state) otherwise.

    With the user's vertex stage, ``prepare_stages`` instead.
    """
    if translation is None:
        return spec, probe, None
    return translation.prepare(spec, probe)


def attach(inspection, state: "LegacyState | None"):
    """The inspection, carrying the legacy state for its reports (a no-op for core shaders)."""
    if state is not None and hasattr(inspection, "legacy"):
        inspection.legacy = state
    return inspection
