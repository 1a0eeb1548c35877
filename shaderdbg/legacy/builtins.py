"""The legacy built-ins (gl_LightSource, gl_FragColor, gl_Vertex, …): their types, kinds and core names."""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .. import resources
from ..syntax.tree import parse, syntax_tree

# The name mapping lives here and only here. `translate` rewrites a legacy shader into an
# ordinary 3.30 one, every user line on its own line: a built-in gl_X becomes a declaration
# named sdbg_gl_X (a uniform, an input or an output; the structs and texture helpers come
# from glsl/legacy.glsl) joined onto the line of the shader's first declaration, so the rest
# of the pipeline sees a 3.30 shader. `Translation.prepare` (one fragment shader) and
# `prepare_stages` (with the user's vertex stage, either or both legacy) turn a scene given in
# legacy names (--set gl_LightSource[0].diffuse=…) into one in the translated names, holding
# every fixed-function value the shaders read at the value given, else derived from its sources
# as fixed-function GL derives it, else at OpenGL 2.1's default (legacy_state.py, numpy); the
# `LegacyState` it returns, and `own_names`, put the legacy names back into reports and messages.

#: a legacy leaf path: root, array index, struct field
PATH_RE = re.compile(r"^(gl_\w+)(?:\[(\d+)\])?(?:\.(\w+))?$")
PREFIX = "sdbg_"
CORE_VERSION = "#version 330 core"
#: put before the compiled source of a shader that had no #version (its line 1 stays line 1)
PREAMBLE = f"{CORE_VERSION}\n#line 1 0\n"
MAX_LIGHTS = MAX_TEXTURE_COORDS = MAX_DRAW_BUFFERS = 8
DATA_KINDS = ("uniform", "input", "output", "attribute", "global")


@dataclass(frozen=True)
class Builtin:
    """A legacy built-in variable.

    Attributes:
        kind: "uniform" (fixed-function state), "input", "output", "attribute" or
            "global" (a vertex-stage value nothing reads in core, e.g. gl_BackColor).
        type: a GLSL type, or a struct of ``glsl/legacy.glsl`` by its legacy name.
        size: GL's array size; 0 when not an array.
        core: the name it becomes (default ``sdbg_`` + its name).
    """

    kind: str
    type: str
    size: int = 0
    core: str = ""


_MATRICES = {"gl_ModelViewMatrix": 0, "gl_ProjectionMatrix": 0, "gl_ModelViewProjectionMatrix": 0,
             "gl_TextureMatrix": MAX_TEXTURE_COORDS}
_MATRIX_FORMS = ("", "Inverse", "Transpose", "InverseTranspose")
UNIFORMS = {
    "gl_LightSource": Builtin("uniform", "gl_LightSourceParameters", MAX_LIGHTS),
    "gl_FrontMaterial": Builtin("uniform", "gl_MaterialParameters"),
    "gl_BackMaterial": Builtin("uniform", "gl_MaterialParameters"),
    "gl_LightModel": Builtin("uniform", "gl_LightModelParameters"),
    "gl_FrontLightModelProduct": Builtin("uniform", "gl_LightModelProducts"),
    "gl_BackLightModelProduct": Builtin("uniform", "gl_LightModelProducts"),
    "gl_FrontLightProduct": Builtin("uniform", "gl_LightProducts", MAX_LIGHTS),
    "gl_BackLightProduct": Builtin("uniform", "gl_LightProducts", MAX_LIGHTS),
    "gl_Fog": Builtin("uniform", "gl_FogParameters"),
    "gl_NormalMatrix": Builtin("uniform", "mat3"),
    **{base + form: Builtin("uniform", "mat4", size) for base, size in _MATRICES.items() for form in _MATRIX_FORMS},
}
BUILTINS = {
    "fragment": {
        **UNIFORMS,
        "gl_Color": Builtin("input", "vec4"),
        "gl_SecondaryColor": Builtin("input", "vec4"),
        "gl_TexCoord": Builtin("input", "vec4", MAX_TEXTURE_COORDS),
        "gl_FogFragCoord": Builtin("input", "float"),
        "gl_FragColor": Builtin("output", "vec4"),
        "gl_FragData": Builtin("output", "vec4", MAX_DRAW_BUFFERS),
    },
    # ready for the vertex stage: the outputs carry the names the fragment stage's inputs get
    "vertex": {
        **UNIFORMS,
        "gl_Vertex": Builtin("attribute", "vec4"),
        "gl_Normal": Builtin("attribute", "vec3"),
        "gl_Color": Builtin("attribute", "vec4", core="sdbg_attr_gl_Color"),
        "gl_SecondaryColor": Builtin("attribute", "vec4", core="sdbg_attr_gl_SecondaryColor"),
        "gl_FogCoord": Builtin("attribute", "float"),
        **{f"gl_MultiTexCoord{i}": Builtin("attribute", "vec4") for i in range(MAX_TEXTURE_COORDS)},
        "gl_FrontColor": Builtin("output", "vec4", core="sdbg_gl_Color"),
        "gl_FrontSecondaryColor": Builtin("output", "vec4", core="sdbg_gl_SecondaryColor"),
        "gl_TexCoord": Builtin("output", "vec4", MAX_TEXTURE_COORDS),
        "gl_FogFragCoord": Builtin("output", "float"),
        "gl_BackColor": Builtin("global", "vec4"),
        "gl_BackSecondaryColor": Builtin("global", "vec4"),
        "gl_ClipVertex": Builtin("global", "vec4"),
    },
}
CONSTANTS = {"gl_MaxLights": MAX_LIGHTS, "gl_MaxTextureCoords": MAX_TEXTURE_COORDS, "gl_MaxClipPlanes": 8}
#: core built-ins a legacy shader may use as they are
CORE = {"gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth", "gl_ClipDistance",
        "gl_PrimitiveID", "gl_SampleID", "gl_SamplePosition", "gl_SampleMask", "gl_SampleMaskIn",
        "gl_Layer", "gl_ViewportIndex", "gl_HelperInvocation", "gl_Position", "gl_PointSize",
        "gl_VertexID", "gl_InstanceID", "gl_DepthRange", "gl_NumSamples"}
UNSUPPORTED = {"gl_ClipPlane", "gl_Point", "gl_TextureEnvColor", "gl_EyePlaneS", "gl_EyePlaneT",
               "gl_EyePlaneR", "gl_EyePlaneQ", "gl_ObjectPlaneS", "gl_ObjectPlaneT", "gl_ObjectPlaneR",
               "gl_ObjectPlaneQ"}
#: attributes the mesh supplies (scene/mesh.py recognises their translated names), gl_MultiTexCoordN as one;
#: the others (gl_Color, gl_SecondaryColor, gl_FogCoord) are GL's current values unless given
MESH_ATTRIBUTES = {"gl_Vertex": "position (w = 1)", "gl_Normal": "normal",
                   "gl_MultiTexCoord": "uv as (s, t, 0, 1)"}

_CORE_RE = re.compile(r"\bsdbg_\w+")


class _Library(NamedTuple):
    """glsl/legacy.glsl, by legacy name: struct declarations, struct fields, helper overloads (text, has bias)."""

    structs: dict[str, str]
    fields: dict[str, list[tuple[str, str, tuple]]]
    helpers: dict[str, list[tuple[str, bool]]]


@functools.cache
def library() -> _Library:
    text = resources.glsl("legacy")
    info = parse(text)
    data = text.encode()
    structs, helpers = {}, {}
    for node in syntax_tree(text).root_node.children:
        body = " ".join(data[node.start_byte:node.end_byte].decode().split())
        if node.type == "declaration" and body.startswith("struct "):
            core = body.split()[1]
            structs[core[len(PREFIX):]] = body
        elif node.type == "function_definition":
            core = body.split("(", 1)[0].split()[-1]
            helpers.setdefault(core[len(PREFIX):], []).append((body, "sdbg_bias" in body))
    fields = {name[len(PREFIX):]: list(f) for name, f in info.structs.items()}
    return _Library(structs, fields, helpers)


def struct_fields(struct: str) -> list[tuple[str, str]]:
    """(field, type) of a legacy struct (``gl_LightSourceParameters``), in the spec's order."""
    return [(f, t) for f, t, _ in library().fields[struct]]


def written_as(core: str) -> str | None:
    """The legacy vertex-shader output that a translated fragment input is written as
    (``sdbg_gl_Color`` -> gl_FrontColor, ``sdbg_gl_TexCoord`` -> gl_TexCoord), or None."""
    return next((n for n, b in BUILTINS["vertex"].items() if b.kind == "output" and (b.core or PREFIX + n) == core),
                None)


def _is_legacy(path: str) -> bool:
    root = re.split(r"[.\[]", path, maxsplit=1)[0]
    return root.startswith("gl_") and root not in CORE


def _leaf_paths(name: str, b: Builtin, indices) -> dict[str, str]:
    fields = struct_fields(b.type) if b.type in library().fields else [(None, b.type)]
    return {name + (f"[{i}]" if i is not None else "") + (f".{f}" if f else ""): t
            for i in indices for f, t in fields}


def _format(value) -> str:
    return ", ".join(f"{float(x):g}" for x in np.ravel(value))


def leaf_type(path: str, stage: str = "fragment") -> str:
    """The GLSL type of a legacy leaf path (``gl_LightSource[0].spotCutoff`` -> float)."""
    m = PATH_RE.match(path)
    b = BUILTINS[stage][m.group(1)]
    return dict(struct_fields(b.type))[m.group(3)] if m.group(3) else b.type
