"""The scene of a vertex stage: a mesh, exactly the attributes the vertex shader reads, its matrices."""

from __future__ import annotations

import re
from collections.abc import Collection
from dataclasses import dataclass, field

import numpy as np

from ..errors import BadValue, UnknownVariable, UsageError
from ..syntax.model import ShaderInfo, Variable
from ..types import KIND_DTYPES, GlslType, glsl_type
from .geometry import Mesh
from .geometry import mesh as make_mesh
from .spec import SceneSpec, parse_sweep, value_of

#: attribute names a mesh can supply, by what they mean (matched case-insensitively, in this order:
#: `vertexNormal` is a normal, `vertexColor` a colour, `vertexPos` a position)
SEMANTICS = {
    "normal": re.compile(r"norm", re.I),
    "tangent": re.compile(r"tang", re.I),
    "uv": re.compile(r"uv|texcoord|tex_coord|coord|^(a_?|in_?|v_?)?(st|tex|tc)\d?$", re.I),
    "color": re.compile(r"colou?r|^(a_?|in_?|v_?)?col\d?$", re.I),
    "position": re.compile(r"pos|vertex|^(a_|in_|v_)?p$", re.I),
}
#: how an attribute the mesh cannot supply (not a position, normal, uv, tangent or colour) and that
#: nothing gave is fed: zero at every vertex
NOT_GIVEN = "not given"
#: matrix uniforms by role; the normal matrix is derived from model-view unless given
MATRIX_ROLES = {
    "mvp": re.compile(r"mvp|model_?view_?proj", re.I),
    "modelview": re.compile(r"model_?view(?!_?proj)", re.I),
    "normal": re.compile(r"normal_?mat|normalmatrix|^u_?normal$", re.I),
    "model": re.compile(r"model|world", re.I),
    "view": re.compile(r"view|camera", re.I),
    "projection": re.compile(r"proj", re.I),
}


@dataclass
class VertexScene:
    """What the vertex stage is fed.

    Attributes:
        mesh: the geometry (its positions set the sweeps' extent).
        attributes: attribute name -> (N, C) per-vertex values, in the attribute's dtype.
        sources: attribute name -> how it was given ("mesh normal", "held", "vary-x", "vertices").
        matrices: matrix uniform -> (value (C,), role, how: "default", "held", "derived").
    """

    mesh: Mesh
    attributes: dict[str, np.ndarray] = field(default_factory=dict)
    sources: dict[str, str] = field(default_factory=dict)
    matrices: dict[str, tuple[np.ndarray, str, str]] = field(default_factory=dict)

    @property
    def count(self) -> int:
        return self.mesh.count


def attributes_of(vinfo: ShaderInfo) -> list[Variable]:
    """The vertex shader's attributes (its `in` globals)."""
    return [v for v in vinfo.globals if v.storage == "in"]


def semantic_of(name: str) -> str | None:
    """What a mesh attribute name means ("position", "normal", "uv", "tangent"), or None."""
    return next((s for s, pattern in SEMANTICS.items() if pattern.search(name)), None)


def role_of(var: Variable) -> str | None:
    """The role of a matrix uniform (model, view, projection, modelview, mvp, normal), or None."""
    if not var.type.startswith("mat") or var.array:
        return None
    return next((r for r, pattern in MATRIX_ROLES.items() if pattern.search(var.name)), None)


def resolve_vertex(vinfo: ShaderInfo, spec: SceneSpec, mesh_name: str = "quad", detail: int = 16,
                   vertices: dict | None = None, vert_name: str = "vertex shader",
                   state: Collection[str] = ()) -> VertexScene:
    """Feed every attribute the vertex shader declares, and give its matrices their defaults.

    Args:
        vinfo: the parsed vertex shader.
        spec: the scene; its --set/--vary names that are attributes are used here.
        mesh_name, detail: the generated geometry (see ``geometry.mesh``).
        vertices: attribute -> explicit per-vertex values (a list of N values, or "v;v;v").
        vert_name: the shader's name, for messages.
        state: uniforms another source holds (a legacy shader's fixed-function state,
            gl_ModelViewMatrix and what derives from it): never given a matrix role here.

    Returns:
        The VertexScene.

    Raises:
        UsageError: an attribute that is an array (only scalars, vectors and matrices are fed).
        BadValue: a malformed or wrong-length vertex list.
    """
    vertices = dict(vertices or {})
    given = {n for n in vertices}
    attrs = {v.name: v for v in attributes_of(vinfo)}
    for name in given:
        if name not in attrs:
            raise UnknownVariable(name, list(attrs), what=f"attribute of {vert_name} for --vertex")
    m = make_mesh(mesh_name, detail)
    if vertices and mesh_name in ("quad", "triangle"):
        counts = {len(_vertex_list(v, n)) for n, v in vertices.items()}
        if counts == {3}:
            m = make_mesh("triangle")
        m = _given_shape(m, attrs, vertices)
    scene = VertexScene(m)
    for name, var in attrs.items():
        gtype = glsl_type(var.type)
        if gtype is None or var.array:
            raise UsageError(f"attribute '{name}' ({vert_name} line {var.line}) is a {var.full_type}; "
                             f"only scalars, vectors and matrices can be attributes here.")
        scene.attributes[name], scene.sources[name] = _attribute(name, var, gtype, spec, vertices, m, vert_name)
    scene.matrices = _matrices(vinfo, spec, set(state))
    return scene


def _attribute(name, var, gtype: GlslType, spec: SceneSpec, vertices, m: Mesh, vert_name):
    n = m.count
    dtype = KIND_DTYPES[gtype.kind]
    if name in vertices:
        items = _vertex_list(vertices[name], name)
        if len(items) != n:
            raise BadValue(f"--vertex {name}: {len(items)} vertices given, the {m.name} has {n}.")
        return np.stack([value_of(v, gtype, name) for v in items]).astype(dtype), "vertices"
    if name in spec.set:
        return np.tile(value_of(spec.set[name], gtype, name), (n, 1)).astype(dtype), "held"
    for axis, table in ((0, spec.vary), (1, spec.vary_y)):
        if name in table:
            a_raw, b_raw = parse_sweep(name, table[name])
            a, b = value_of(a_raw, gtype, name), value_of(b_raw, gtype, name)
            coord = m.positions[:, axis]
            span = coord.max() - coord.min()
            t = (coord - coord.min()) / span if span else np.zeros(n)
            values = a.astype(np.float64) + (b.astype(np.float64) - a) * t[:, None]
            return values.astype(dtype), f"vary-{'xy'[axis]}"
    semantic = semantic_of(name)
    if semantic is None:    # held at zero, as a fragment input no one gives is: the report says so
        return np.zeros((n, gtype.components), dtype), NOT_GIVEN
    data = m.semantic(semantic)
    derived = m.given and semantic in ("normal", "tangent")
    return _fit(data, gtype), f"{semantic} of the given vertices" if derived else f"mesh {semantic}"


def _given_shape(m: Mesh, attrs: dict, vertices: dict) -> Mesh:
    """The mesh with the positions (and uvs) given by hand: its normals become the faces' normals
    of those positions (averaged per vertex), its tangents follow from them, as GL's user would
    compute them for that winding. Without a position given, the mesh itself."""
    def given(semantic):
        name = next((n for n in vertices if n in attrs and semantic_of(n) == semantic), None)
        if name is None:
            return None
        rows = [value_of(v, glsl_type(attrs[name].type), name) for v in _vertex_list(vertices[name], name)]
        return np.array(rows, np.float64) if len(rows) == m.count else None
    p = given("position")
    if p is None or p.ndim != 2 or p.shape[1] < 2:
        return m
    if p.shape[1] == 4:       # homogeneous: the point is xyz / w (a w of 0 is a direction: kept)
        w = np.where(p[:, 3:] == 0, 1.0, p[:, 3:])
        p = p[:, :3] / w
    positions = np.concatenate([p[:, :3], np.zeros((len(p), 3 - min(3, p.shape[1])))], -1)
    uv = given("uv")
    uvs = m.uvs if uv is None or uv.shape[1] < 2 else uv[:, :2]
    corners = positions[m.indices]
    faces = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals = np.zeros_like(positions)
    for k in range(3):              # area-weighted: the cross product's length is twice the area
        np.add.at(normals, m.indices[:, k], faces)
    with np.errstate(divide="ignore", invalid="ignore"):
        normals = normals / np.linalg.norm(normals, axis=-1, keepdims=True)
    return Mesh(m.name, positions, normals, np.asarray(uvs, np.float64), m.indices, given=True)


def _fit(data: np.ndarray, gtype: GlslType) -> np.ndarray:
    """Mesh data shaped to the attribute as GL fills a short one: missing components 0, a vec4's w 1
    (a position (x, y, z, 1), a uv (s, t, 0, 1))."""
    n, c = data.shape
    want = gtype.components
    if want <= c:
        return data[:, :want].astype(np.float32)
    pad = np.zeros((n, want - c))
    if want == 4:
        pad[:, -1] = 1.0
    return np.concatenate([data, pad], -1).astype(np.float32)


def _vertex_list(value, name: str) -> list:
    if isinstance(value, str):
        items = [v.strip() for v in value.split(";") if v.strip()]
    else:
        items = list(value)
    if not items:
        raise BadValue(f"--vertex {name}: no vertices given; expected e.g. {name}=0,0,0;1,0,0;0,1,0.")
    return items


def _matrices(vinfo: ShaderInfo, spec: SceneSpec, state: set[str]) -> dict[str, tuple[np.ndarray, str, str]]:
    """Matrix uniforms (not in `state`): as set, else identity; the normal matrix from model-view unless set."""
    out = {}
    mats = {}
    for var in vinfo.globals:
        role = role_of(var) if var.storage == "uniform" and var.name not in state else None
        if role is None:
            continue
        gtype = glsl_type(var.type)
        if var.name in spec.set:
            value = value_of(spec.set[var.name], gtype, var.name)
            how = "held"
        else:
            value = value_of(1, gtype, var.name)
            how = "default"
        out[var.name] = (value, role, how)
        mats[role] = value.astype(np.float64).reshape(gtype.columns, gtype.rows).T  # column-major
    for name, (value, role, how) in list(out.items()):
        if role == "normal" and how == "default":
            mv = mats.get("modelview")
            if mv is None:
                mv = mats.get("view", np.eye(4)) @ mats.get("model", np.eye(4))
            normal = np.linalg.inv(mv[:3, :3]).T
            cols = int(np.sqrt(value.size))
            out[name] = (normal[:cols, :cols].T.reshape(-1).astype(np.float32), role, "derived")
    return out
