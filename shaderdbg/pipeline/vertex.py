"""Inspections with the user's vertex stage: the scene split between the stages, per-vertex captures."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .. import legacy, render
from ..errors import BadValue, UnknownVariable, UsageError
from ..instrument.plan import CapturePlan
from ..scene.mesh import VertexScene, attributes_of, resolve_vertex
from ..scene.spec import Scene, SceneSpec, resolve
from ..syntax.model import ShaderInfo
from ..types import GlslType, State

#: the capture's transform-feedback varyings, in the order they come back
VARYINGS = ("_sdbg_meta", "_sdbg_out0", "_sdbg_out1", "_sdbg_out2", "_sdbg_out3")


@dataclass
class VertexStage:
    """The user's vertex shader with everything it is fed.

    Attributes:
        name: the shader's name (path or bundled name).
        source: what is compiled for fragment inspections: its text, or a legacy shader's
            translation with its preamble.
        info: its parse (a legacy shader's translation's).
        mesh: the mesh, attributes and matrices (``scene.mesh.VertexScene``).
        uniforms: its other uniforms, held (``scene.Scene``), a legacy shader's
            fixed-function state among them.
        legacy: a legacy shader's translation and state, for reports (``legacy.LegacyState``).
    """

    name: str
    source: str
    info: ShaderInfo
    mesh: VertexScene
    uniforms: Scene
    legacy: "legacy.LegacyState | None" = None

    def gl_uniforms(self) -> dict:
        """Its uniforms as GL sets them: the held ones and its matrices (defaults and derived included)."""
        out = {p: render.gl_value(b.value) for p, b in self.uniforms.bindings.items() if b.value is not None}
        out.update({name: render.gl_value(value) for name, (value, _, _) in self.mesh.matrices.items()})
        return out


def _root(path: str) -> str:
    return re.split(r"[.\[]", path, maxsplit=1)[0]


def split_scene(spec: SceneSpec, finfo: ShaderInfo, vinfo: ShaderInfo, flegacy=None,
                vlegacy=None) -> tuple[SceneSpec, SceneSpec, SceneSpec]:
    """Share --set/--vary names out between the stages.

    Names are the compiled ones: a legacy shader's built-ins by their translated names
    (``legacy.prepare_stages``), shown to the user by theirs in messages.

    Args:
        spec: the scene.
        finfo, vinfo: the stages' parses.
        flegacy, vlegacy: the stages' ``legacy.Translation`` (None: a core shader).

    Returns:
        (fragment uniforms, vertex uniforms, vertex attributes) specs; a uniform both
        stages declare goes to both.

    Raises:
        BadValue: a fragment input named (it is interpolated from the vertex stage, a
            legacy gl_TexCoord[i] or gl_Color too), or a vertex uniform swept.
        UnknownVariable: a name neither stage declares.
    """
    fshow, vshow = _shown(flegacy), _shown(vlegacy)
    f_uniforms = {v.name for v in finfo.globals if v.storage == "uniform"}
    f_inputs = {v.name for v in finfo.globals if v.storage == "in"}
    v_uniforms = {v.name for v in vinfo.globals if v.storage == "uniform"}
    attrs = {v.name for v in attributes_of(vinfo)}
    parts = [SceneSpec(size=spec.size, textures=spec.textures) for _ in range(3)]
    for option, attr in (("--set", "set"), ("--vary", "vary"), ("--vary-y", "vary_y")):
        for path, value in getattr(spec, attr).items():
            root = _root(path)
            homes = [i for i, names in enumerate((f_uniforms, v_uniforms, attrs)) if root in names]
            if not homes:
                if root in f_inputs:
                    raise BadValue(f"'{fshow(path)}' is a fragment input: with --vert it is interpolated from the "
                                   f"vertex stage; set the attribute it comes from instead.")
                known = {fshow(n) for n in f_uniforms} | {vshow(n) for n in v_uniforms | attrs}
                raise UnknownVariable(path, sorted(known), what=f"attribute or uniform for {option}")
            if 1 in homes and attr != "set":
                raise BadValue(f"cannot sweep vertex-stage uniform '{vshow(path)}'; sweep an attribute instead.")
            for i in homes:
                getattr(parts[i], attr)[path] = value
    return tuple(parts)


def check_interface(finfo: ShaderInfo, vinfo: ShaderInfo, fname: str, vname: str, flegacy=None,
                    vlegacy=None) -> None:
    """Every fragment input must be a vertex output of the same type.

    A legacy shader's built-in varyings meet by their translated names: the fragment's
    gl_TexCoord[i], gl_Color, gl_SecondaryColor are a legacy vertex shader's gl_TexCoord[i],
    gl_FrontColor, gl_FrontSecondaryColor.

    Args:
        finfo, vinfo: the stages' parses.
        fname, vname: their names, for messages.
        flegacy, vlegacy: the stages' ``legacy.Translation`` (None: a core shader); messages
            then use the user's names and lines.

    Raises:
        UsageError: naming the fragment shader's line.
    """
    fshow, vshow = _shown(flegacy), _shown(vlegacy)
    outputs = {v.name: v for v in vinfo.globals if v.storage == "out" and v.block is None}
    out_blocks = {b.name: b for b in vinfo.blocks if b.storage == "out"}
    for var in finfo.globals:
        if var.storage != "in" or var.name.startswith("gl_"):
            continue
        if var.block is not None:      # blocks meet by block name (GLSL 4.3.9), not by instance name
            if var.block not in out_blocks:
                names = ", ".join(out_blocks) or "none"
                raise UsageError(f"{fname}:{var.line}: fragment input block '{var.block}' is not an output "
                                 f"block of {vname} (its output blocks: {names}).")
            continue
        mine = fshow(var.name)
        line = min(flegacy.uses[mine].lines) if flegacy is not None and mine in flegacy.uses else var.line
        out = outputs.get(var.name)
        if out is None:
            writer = legacy.written_as(var.name) if mine != var.name else None
            hint = f"; it is what a legacy vertex shader writes to {writer}" if writer else ""
            raise UsageError(f"{fname}:{line}: fragment input '{mine}' is not an output of {vname} "
                             f"(its outputs: {', '.join(vshow(o) for o in outputs) or 'none'}){hint}.")
        if out.full_type != var.full_type:
            raise UsageError(f"{fname}:{line}: fragment input '{mine}' is {var.full_type} but "
                             f"{vname}:{out.line} writes {out.full_type}.")


def _shown(translation):
    """A compiled name as the user wrote it (a legacy shader's built-ins by their legacy names)."""
    return translation.legacy_path if translation is not None else (lambda name: name)


def prepare(vert, finfo: ShaderInfo | None, spec: SceneSpec, mesh: str, detail: int,
            vertices: dict | None, fname: str = "", flegacy=None) -> tuple[VertexStage, SceneSpec]:
    """Resolve a vertex stage's scene.

    Args:
        vert: the loaded vertex shader (``session.Shader``; a legacy one's translation is compiled).
        finfo: the fragment shader's parse (None for a vertex-only inspection).
        spec: the whole scene as given, in compiled names (``legacy.prepare_stages``).
        mesh, detail, vertices: the geometry (see ``scene.mesh.resolve_vertex``).
        fname: the fragment shader's name, for messages.
        flegacy: the fragment shader's ``legacy.Translation`` (None: a core shader).

    Returns:
        The VertexStage, and the spec left for the fragment stage.
    """
    empty = ShaderInfo("", 330, "", {}, [], [], [], [], [], [], 0)
    if finfo is not None:
        check_interface(finfo, vert.info, fname, vert.name, flegacy, vert.legacy)
    f_spec, v_spec, a_spec = split_scene(spec, finfo or empty, vert.info, flegacy, vert.legacy)
    # matrices are vertex uniforms that resolve_vertex gives defaults (identity, derived); a
    # legacy shader's fixed-function matrices are held with the rest of its state instead
    fed = SceneSpec({**a_spec.set, **v_spec.set}, a_spec.vary, a_spec.vary_y, size=spec.size)
    state = vert.legacy.names if vert.legacy is not None else ()
    mesh_scene = resolve_vertex(vert.info, fed, mesh, detail, vertices, vert.name, state)
    uniforms = resolve(vert.info, SceneSpec(set={k: v for k, v in v_spec.set.items()
                                                 if k not in mesh_scene.matrices}, size=spec.size))
    for name in mesh_scene.matrices:
        uniforms.bindings.pop(name, None)
    for name in [p for p, b in uniforms.bindings.items() if b.variable.storage == "in"]:
        del uniforms.bindings[name]    # attributes live in the mesh scene
    source = vert.program_source
    return VertexStage(vert.name, source, vert.info, mesh_scene, uniforms), f_spec


@dataclass
class VertexInspection:
    """The value of one vertex-stage probe at every vertex.

    Attributes:
        shader: the vertex shader's name.
        plan: where it was captured.
        gtype: the GL compiler's type (or the declared one when no vertex reached it).
        values: (N, C) per vertex; bits: (N, C) uint32; states: (N,); hits: (N,).
        stage: the mesh, attributes and uniforms it ran on.
    """

    #: the values are per vertex (an Inspection's are per pixel)
    per_vertex: ClassVar[bool] = True

    shader: str
    plan: CapturePlan
    gtype: GlslType | None
    values: np.ndarray
    bits: np.ndarray
    states: np.ndarray
    hits: np.ndarray
    captured: np.ndarray
    stage: VertexStage
    renderer: str

    @property
    def variable(self) -> str:
        return self.stage.legacy.probe if self.stage.legacy is not None else self.plan.probe.expression

    def at(self, index: int) -> dict:
        """One vertex: its state, value, bits, hits and attributes (by the user's names)."""
        if not 0 <= index < len(self.states):
            raise UsageError(f"vertex {index} does not exist (the mesh has {len(self.states)}).")
        has = self.gtype is not None and bool(self.captured[index])
        return {"index": index, "state": State(int(self.states[index])),
                "value": self.values[index] if has else None, "bits": self.bits[index] if has else None,
                "hits": int(self.hits[index]),
                "attributes": {self.attribute_name(n): a[index] for n, a in self.stage.mesh.attributes.items()}}

    def attribute_name(self, name: str) -> str:
        """An attribute as the user wrote it (``sdbg_gl_Vertex`` -> gl_Vertex)."""
        return self.stage.legacy.translation.legacy_path(name) if self.stage.legacy is not None else name


def default_vertices(count: int, limit: int = 8) -> list[int]:
    """Which vertices a report lists by default: all of a small mesh, else spread ones."""
    if count <= limit:
        return list(range(count))
    return sorted({int(round(i * (count - 1) / (limit - 1))) for i in range(limit)})


def parse_vertex_option(items) -> dict[str, str]:
    """--vertex NAME=v;v;v (repeatable) -> {NAME: "v;v;v"}.

    Raises:
        BadValue: no '=' or nothing after it.
    """
    out = {}
    for item in items:
        name, sep, value = str(item).partition("=")
        if not sep or not name.strip() or not value.strip():
            raise BadValue(f"malformed --vertex '{item}': expected NAME=V1;V2;V3, "
                           f"e.g. --vertex a_color=1,0,0;0,1,0;0,0,1.")
        out[name.strip()] = value.strip()
    return out
