"""What a check runs a bundled shader's paper on: the target (a copy of either stage), its stages and geometry, the probe scenes.

A bundled shader ``NAME`` has a default scene (``NAME.toml``) and probe scenes
(``NAME.probes.toml``: each a table that replaces some of the default scene's entries —
grazing light, light behind the surface, a spot's edge…). A pair's default scene names
its vertex stage and mesh (``vert``, ``mesh``, ``detail``, ``[vertices]``); a probe may
give another mesh.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass, field
from pathlib import Path

from .. import resources
from ..compare import paper as papers
from ..compare.paper.registry import Inputs, StageInputs, vertex_inputs
from ..errors import BadValue, UsageError
from ..pipeline.shader import Shader, load
from ..pipeline.vertex import prepare as prepare_vertex
from ..scene.file import SceneFile, parse_scene
from ..scene.spec import SceneSpec, parse_size, resolve

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

_PROBE_KEYS = {"note", "size", "set", "vary", "vary_y", "textures", "mesh", "detail", "vertices"}
_MESH_KEYS = {"mesh", "detail", "vertices"}


@dataclass(frozen=True)
class Target:
    """One check: a fragment stage against a bundled shader's paper, with that shader's vertex stage or a copy of it.

    Attributes:
        shader: the fragment stage: a bundled name, or a path to an edited copy.
        against: whose paper (None: `shader`'s own, a bundled name).
        vert: a path to an edited copy of the pair's vertex stage (None: the bundled one).
        map: (paper name, the copy's name) pairs that override the correspondence.
        marking: "carried" (a step is right when it is right given the copy's own values of its operands) or
            "strict" (right only when its value is the paper's: an early slip fails every step after it).
    """

    shader: str
    against: str | None = None
    vert: str | None = None
    map: tuple = ()     # (paper, student) names given by --map (``correspond``)
    marking: str = "carried"

    @property
    def name(self) -> str:
        """The bundled shader whose paper applies."""
        return self.against or self.shader

    @property
    def label(self) -> str:
        """What was checked, for reports: the copies given (or the bundled name)."""
        copies = [p for p in (self.vert, None if self.shader == self.name else self.shader) if p]
        return " + ".join(copies) or self.shader


def targets(paths: list[str], against: str | None, vert: str | None = None) -> list[Target]:
    """The targets of ``check PATH... --against NAME`` (or of bundled names, without `against`).

    A ``.vert`` path (or `vert`, ``--vert``) is a copy of NAME's vertex stage: given with fragment-shader
    paths it is their vertex stage (one at most), given alone it is checked with NAME's fragment stage.

    Raises:
        UsageError: a path without `against`, or several vertex copies beside fragment ones.
    """
    if against is None:
        for p in paths:
            paper_name(p, None)
        return [Target(p) for p in paths]
    verts = [p for p in paths if str(p).endswith(".vert")] + ([vert] if vert is not None else [])
    frags = [p for p in paths if not str(p).endswith(".vert")]
    if verts and not bundled_pair(against):
        raise UsageError(f"{against} has no vertex stage: a .vert copy cannot be checked against it.")
    if not frags:
        return [Target(against, against, v) for v in verts]
    if len(verts) > 1:
        raise UsageError(f"give one vertex-stage copy with the fragment-stage ones (got {', '.join(verts)}): "
                         f"it becomes their vertex stage.")
    return [Target(f, against, verts[0] if verts else None) for f in frags]


def paper_name(source: str, against: str | None) -> str:
    """Whose paper a check of `source` uses: `against`, or the bundled shader `source` itself.

    Raises:
        UsageError: a file without `against`, or a name without a paper.
    """
    if against is None and Path(source).is_file():
        raise UsageError(f"'{source}' is not a bundled shader; check an edited copy with "
                         f"--against NAME (the bundled shader whose paper it should match).")
    name = against or source
    papers.paper_of(name)
    return name


@functools.cache
def bundled_scene_file(name: str) -> SceneFile:
    """A bundled shader's default scene file (its spec, and a pair's vertex stage and geometry)."""
    return parse_scene(resources.bundled_text(f"{name}.toml") or "", f"{name}.toml", resources.bundled_folder())


def bundled_pair(name: str) -> bool:
    """Whether a bundled shader has a vertex stage (its default scene names one)."""
    return bundled_scene_file(name).vert is not None


@dataclass
class Stages:
    """The shaders a target runs: its fragment stage and, for a pair, its vertex stage."""

    fragment: Shader
    vertex: Shader | None = None


def stages_of(target: Target) -> Stages:
    """Load a target's shaders (a copy is read again: it may have been edited).

    Raises:
        UsageError: a path without `against`, or a name without a paper.
    """
    name = paper_name(target.shader, target.against)
    fragment = load(target.shader, "fragment")
    vert = target.vert or bundled_scene_file(name).vert
    return Stages(fragment, load(vert, "vertex") if vert else None)


def bundled_stages(name: str) -> Stages:
    """A bundled shader's own stages: what its paper's inputs resolve against."""
    return stages_of(Target(name))


@functools.cache
def paper_outputs(name: str) -> tuple[str, ...]:
    """The fragment outputs of the bundled shader whose paper is `name`: its output steps."""
    return tuple(v.name for v in bundled_stages(name).fragment.info.variables if v.storage == "out")


@dataclass
class ProbeScene:
    """One scene a shader is checked in: the default scene with some entries replaced.

    Attributes:
        name, note: the probe's name and what it probes.
        spec: the inputs and uniforms (a pair's attributes among them), textures, size.
        mesh, detail, vertices: a pair's geometry (None, None, {} without a vertex stage).
    """

    name: str
    note: str
    spec: SceneSpec
    mesh: str | None = None
    detail: int | None = None
    vertices: dict = field(default_factory=dict)

    def geometry(self) -> dict:
        """The mesh keywords of ``Inspector.inspect``: mesh, detail, vertices."""
        return {"mesh": self.mesh, "detail": self.detail, "vertices": self.vertices}


def probe_scenes(name: str) -> list[ProbeScene]:
    """The default scene and the probe scenes of a bundled shader (``NAME.probes.toml``).

    A top-level ``size`` in the probes file sets the size of every probe (the default
    scene's too) unless a probe gives its own; a pair's probe may give its own ``mesh``,
    ``detail`` and ``vertices`` (a table of per-vertex lists, over the default's).

    Args:
        name: a bundled shader's name.

    Returns:
        The scenes, the default one first ("default"), then the file's in its order.

    Raises:
        BadValue: a malformed probes file.
    """
    base = load(name).default_scene
    scene_file = bundled_scene_file(name)
    origin = f"{name}.probes.toml"
    text = resources.bundled_text(origin) or ""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise BadValue(f"{origin}: not valid TOML: {e}") from None
    size = parse_size(data.pop("size")) if "size" in data else base.size
    detail = scene_file.detail if scene_file.vert else None
    scenes = [ProbeScene("default", f"{name}.toml", dataclasses.replace(base, size=size), scene_file.mesh,
                         detail, dict(scene_file.vertices))]
    folder = resources.bundled_folder()
    keys = _PROBE_KEYS if scene_file.vert else _PROBE_KEYS - _MESH_KEYS
    for probe, table in data.items():
        if not isinstance(table, dict) or set(table) - keys:
            raise BadValue(f"{origin}: [{probe}] must be a table of {', '.join(sorted(keys))}.")
        textures = {k: str(folder / v) for k, v in table.get("textures", {}).items()}
        spec = SceneSpec(dict(table.get("set", {})), dict(table.get("vary", {})),
                         dict(table.get("vary_y", {})), textures,
                         parse_size(table["size"]) if "size" in table else size)
        scenes.append(ProbeScene(probe, table.get("note", ""), spec.merged_over(base),
                                 table.get("mesh", scene_file.mesh), table.get("detail", detail),
                                 {**scene_file.vertices, **table.get("vertices", {})}))
    return scenes


def paper_inputs(name: str, probe: ProbeScene) -> StageInputs:
    """A pair's paper inputs in a probe scene, worked out without GL against its bundled stages,
    as ``Inspector.inspect`` feeds the stages.

    Returns:
        The StageInputs: the vertex stage's inputs per vertex, the mesh's triangles, the fragment inputs.
    """
    own = bundled_stages(name)
    vstage, f_spec = prepare_vertex(own.vertex, own.fragment.info, probe.spec, probe.mesh or "quad",
                                    16 if probe.detail is None else probe.detail, probe.vertices, own.fragment.name)
    scene = resolve(own.fragment.info, f_spec)
    for path in [p for p, b in scene.bindings.items() if b.variable.storage == "in"]:
        del scene.bindings[path]      # interpolated from the vertex stage
    return StageInputs(vertex_inputs(vstage), vstage.mesh.mesh.indices, Inputs.of_scene(scene))
