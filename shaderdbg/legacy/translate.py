"""GLSL 1.10/1.20 shaders as core 3.30: built-ins rewritten on the parse tree, and the fixed-function state that feeds them."""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import re
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from . import resources
from .decode import glsl_type
from .errors import BadValue, CompileError, ShaderDbgError, UnknownVariable, UsageError, close_matches
from .legacy_state import PATH_RE, StateValue, default, fixed_function_state
from .parse import ShaderInfo, descendants, parse, syntax_tree
from .scene import SceneSpec, value_of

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
#: attributes the mesh supplies (meshscene recognises their translated names), gl_MultiTexCoordN as one;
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
def _library() -> _Library:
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
    return [(f, t) for f, t, _ in _library().fields[struct]]


# -- translation --------------------------------------------------------------------------


@dataclass
class Use:
    """How a shader uses one legacy built-in, keyword or function.

    Attributes:
        name: its legacy name (``gl_LightSource``, ``texture2D``, ``varying``, ``#version``).
        kind: a Builtin kind, or "function", "constant", "qualifier", "version".
        became: what the translation made of it, in words or GLSL.
        lines: the user's lines it is used on.
        indices: the constant indices used (arrays); None once an index is not a constant.
        fields: the struct fields read; None when used whole.
        field_lines: field (None: the whole value) -> the lines reading it.
    """

    name: str
    kind: str
    became: str = ""
    lines: set[int] = field(default_factory=set)
    indices: set[int] | None = field(default_factory=set)
    fields: set[str] | None = field(default_factory=set)
    field_lines: dict[str | None, set[int]] = field(default_factory=dict)

    @property
    def size(self) -> int:
        """The array size to declare: up to the highest constant index, else GL's own."""
        return 0 if self.indices is None else max(self.indices, default=-1) + 1


class _Fault(Exception):
    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line, self.message = line, message


class _Translator:
    """One walk over a legacy shader's tree, collecting edits (none adds a newline) and uses."""

    def __init__(self, source: str, stage: str, sizes: dict[str, int] | None = None):
        self.data = source.encode()
        self.stage, self.table = stage, BUILTINS[stage]
        self.sizes = sizes or {}
        self.edits: list[tuple[int, int, str]] = []
        self.uses: dict[str, Use] = {}

    def text(self, node) -> str:
        return self.data[node.start_byte:node.end_byte].decode()

    def use(self, name: str, kind: str, node, became: str = "") -> Use:
        u = self.uses.setdefault(name, Use(name, kind, became))
        u.lines.add(node.start_point[0] + 1)
        return u

    def walk(self, root) -> None:
        stack = [root]
        while stack:
            node = stack.pop()
            if not self.visit(node):
                stack.extend(reversed(node.children))

    def visit(self, node) -> bool:
        """Edit one node; True when it was replaced whole (its children are done)."""
        t = node.type
        if t == "preproc_version":
            self.use("#version", "version", node, CORE_VERSION)
            self.edits.append((node.start_byte, node.end_byte, CORE_VERSION))
            return True
        if t in ("varying", "attribute") and node.parent is not None and node.parent.type == "storage_qualifier":
            word = "out" if t == "varying" and self.stage == "vertex" else "in"
            self.use(t, "qualifier", node, word)
            self.edits.append((node.start_byte, node.end_byte, word))
            return True
        if t == "function_call":
            return self.call(node)
        if t == "declaration" and node.parent is not None and node.parent.type == "translation_unit":
            return self.redeclaration(node)
        if t == "identifier" and self.text(node).startswith("gl_"):
            self.builtin(node)
        return False

    def call(self, node) -> bool:
        callee = node.child_by_field_name("function")
        name = self.text(callee) if callee is not None else ""
        if name in _library().helpers:
            core = re.search(r"return (?:vec4\(vec3\()?(\w+)\(", _library().helpers[name][0][0]).group(1)
            self.use(name, "function", callee, f"{PREFIX}{name}, a helper calling {core}()")
            self.edits.append((callee.start_byte, callee.end_byte, PREFIX + name))
        elif name == "ftransform" and self.stage == "vertex":
            for part in ("gl_ModelViewProjectionMatrix", "gl_Vertex"):
                self.use(part, self.table[part].kind, node)
            self.use("ftransform", "function", node, "the model-view-projection matrix times gl_Vertex")
            self.edits.append((node.start_byte, node.end_byte,
                               "(sdbg_gl_ModelViewProjectionMatrix * sdbg_gl_Vertex)"))
            return True
        return False

    def redeclaration(self, node) -> bool:
        """GLSL 1.20 lets a shader redeclare a built-in (``varying vec4 gl_TexCoord[2];``): the
        translation declares it instead, at least as large."""
        declarators = [d for d in descendants(node, "declarator") if d.child_by_field_name("name") is not None]
        names = [self.text(d.child_by_field_name("name")) for d in declarators]
        if len(names) != 1 or names[0] not in self.table:
            return False
        u = self.use(names[0], self.table[names[0]].kind, node)
        dims = [c for c in declarators[0].children if c.type == "array_specifier"]
        size = _literal(self.text(dims[0]).strip()[1:-1]) if dims else None
        if size and u.indices is not None:
            u.indices.add(size - 1)
        self.edits.append((node.start_byte, node.end_byte, "\n" * self.text(node).count("\n")))
        return True

    def builtin(self, node) -> None:
        name = self.text(node)
        line = node.start_point[0] + 1
        if name in CONSTANTS:
            self.use(name, "constant", node, str(CONSTANTS[name]))
            self.edits.append((node.start_byte, node.end_byte, str(CONSTANTS[name])))
            return
        b = self.table.get(name)
        if b is None:
            if name in CORE or name.startswith("gl_Max"):
                return
            raise _Fault(line, _unknown_builtin(name, self.stage))
        parent = node.parent
        u = self.use(name, b.kind, node)
        target = node
        if b.size:
            if parent is not None and parent.type == "subscript_expression" and parent.child_by_field_name("argument") == node:
                index = _literal(self.text(parent.child_by_field_name("index")))
                if index is not None and index >= b.size:
                    raise _Fault(line, f"{name}[{index}] is out of range: GL has {b.size} ({name}[0] … "
                                       f"{name}[{b.size - 1}]).")
                if index is None or u.indices is None:
                    u.indices = None
                else:
                    u.indices.add(index)
                target = parent
            else:
                u.indices = None
        if b.type in _library().fields:
            up = target.parent
            if up is not None and up.type == "field_expression" and up.child_by_field_name("argument") == target:
                fname = self.text(up.child_by_field_name("field"))
                known = [f for f, _ in struct_fields(b.type)]
                if fname not in known:
                    shown = self.text(target)
                    near = close_matches(fname, known)
                    hint = f" Did you mean {', '.join(near)}?" if near else f" Its fields: {', '.join(known)}."
                    raise _Fault(line, f"{shown} has no field '{fname}'.{hint}")
                if u.fields is not None:
                    u.fields.add(fname)
                u.field_lines.setdefault(fname, set()).add(line)
            else:
                u.fields = None
                u.field_lines.setdefault(None, set()).add(line)
        self.edits.append((node.start_byte, node.end_byte, b.core or PREFIX + name))

    def declarations(self) -> str:
        """The core declarations of every built-in used, on one line."""
        structs, _, helpers = _library()
        parts, types = [], []
        for name, b in self.table.items():
            u = self.uses.get(name)
            if u is None or b.kind not in DATA_KINDS:
                continue
            if b.type in structs and b.type not in types:
                types.append(b.type)
            qualifier = {"uniform": "uniform ", "input": "in ", "output": "out ", "attribute": "in "}.get(b.kind, "")
            core_type = PREFIX + b.type if b.type in structs else b.type
            dims = f"[{max(u.size or b.size, self.sizes.get(name, 0))}]" if b.size else ""
            u.became = f"{qualifier}{core_type} {b.core or PREFIX + name}{dims}"
            parts.append(u.became + ";")
        functions = [text for name, u in self.uses.items() if u.kind == "function" and name in helpers
                     for text, bias in helpers[name] if self.stage == "fragment" or not bias]
        return " ".join([structs[t] for t in types] + parts + functions)


def _literal(text: str) -> int | None:
    try:
        return int(text.strip().rstrip("uU"), 0)
    except ValueError:
        return None


def _unknown_builtin(name: str, stage: str) -> str:
    if name in UNSUPPORTED:
        return f"'{name}' is a GLSL 1.20 built-in that shaderdbg does not translate."
    other = next((s for s in BUILTINS if s != stage and name in BUILTINS[s]), None)
    if other is not None:
        return f"'{name}' is a {other}-shader built-in; this is a {stage} shader."
    near = close_matches(name, list(BUILTINS[stage]) + sorted(CORE) + list(CONSTANTS))
    hint = f" Did you mean {', '.join(near)}?" if near else ""
    return f"unknown built-in '{name}'.{hint}"


def _apply(data: bytes, edits) -> str:
    out, pos = [], 0
    for start, end, text in sorted(edits, key=lambda e: (e[0], e[1])):
        out += [data[pos:start], text.encode()]
        pos = end
    return b"".join(out + [data[pos:]]).decode()


def translate(source: str, stage: str = "fragment", name: str = "<shader>",
              sizes: dict[str, int] | None = None) -> "Translation | None":
    """Rewrite a GLSL 1.10/1.20 shader (no #version, or one below 330) as core 3.30.

    Every edit is made on the parse tree and adds no newline: comments and identifiers
    that merely contain a built-in's name are untouched, and each user line stays
    on its line. New names start with ``sdbg_``, never ``gl_``.

    Args:
        source: the shader's text.
        stage: "fragment" or "vertex".
        name: the shader's path or name, for messages.
        sizes: built-in array -> the least size to declare it at (``link_sizes``: the
            other stage of the program declares it that large).

    Returns:
        The Translation, or None for a shader that is already 3.30 or later (or ES 3).

    Raises:
        CompileError: a legacy built-in the shader cannot mean (an unknown field, an
            index out of range, an unknown ``gl_`` name), at the user's line.
    """
    info = parse(source)
    if info.version is not None and (info.version >= 330 or info.version_profile == "es"):
        return None
    t = _Translator(source, stage, sizes)
    try:
        t.walk(syntax_tree(source).root_node)
    except _Fault as f:
        text = info.line_text(f.line)
        raise CompileError(stage, f"{name}:{f.line}: error: {f.message}", name, f.line, text,
                           first=f.message) from None
    declarations = t.declarations()
    if declarations and info.first_declaration < len(t.data):
        t.edits.append((info.first_declaration, info.first_declaration, declarations + " "))
    names = {(b.core or PREFIX + n): n for n, b in t.table.items() if n in t.uses}
    names |= {PREFIX + n: n for n, u in t.uses.items() if u.kind == "function"}
    names |= {PREFIX + s: s for s in _library().structs}
    return Translation(_apply(t.data, t.edits), "" if info.version else PREAMBLE, stage, info.version,
                       t.uses, names, source, dict(sizes or {}))


@dataclass
class Translation:
    """A legacy shader in core 3.30, and the way between its names and the translated ones.

    Attributes:
        source: the translated shader; line N is the user's line N.
        preamble: what goes before the compiled source (a ``#version`` for a shader with none).
        stage: "fragment" or "vertex".
        version: the #version the shader declared (None: none, i.e. GLSL 1.10).
        uses: legacy name -> how the shader uses it.
        names: translated name -> legacy name.
        user_source: the shader as written.
        sizes: the least declared size of built-in arrays (see ``translate``).
    """

    source: str
    preamble: str
    stage: str
    version: int | None
    uses: dict[str, Use]
    names: dict[str, str]
    user_source: str
    sizes: dict[str, int] = field(default_factory=dict)

    @property
    def builtins(self) -> dict[str, Builtin]:
        """The built-in variables the shader uses, by legacy name."""
        return {n: b for n, b in BUILTINS[self.stage].items() if n in self.uses}

    def declared_size(self, name: str) -> int:
        """The size a built-in array used by the shader is declared at (0: not an array)."""
        b = BUILTINS[self.stage][name]
        return max(self.uses[name].size or b.size, self.sizes.get(name, 0)) if b.size else 0

    def core_path(self, path: str) -> str:
        """``gl_LightSource[0].diffuse`` -> ``sdbg_gl_LightSource[0].diffuse``; other paths unchanged."""
        root = re.split(r"[.\[]", path, maxsplit=1)[0]
        b = self.builtins.get(root)
        return (b.core or PREFIX + root) + path[len(root):] if b is not None else path

    def legacy_path(self, path: str) -> str:
        """The inverse of ``core_path``."""
        root = re.split(r"[.\[]", path, maxsplit=1)[0]
        return self.names[root] + path[len(root):] if root in self.names else path

    def shown(self, text: str) -> str:
        """Text (a driver message, an error) with every translated name back to its legacy name."""
        return _CORE_RE.sub(lambda m: self.names.get(m.group(0), m.group(0)), text)

    def leaves(self) -> dict[str, str]:
        """Every value the translated shader declares for a legacy uniform or input: path -> type."""
        out = {}
        for name, b in self.builtins.items():
            if b.kind in ("uniform", "input", "attribute"):
                size = self.declared_size(name) if b.size else 0
                out |= _leaf_paths(name, b, range(size) if b.size else [None])
        return out

    def reads(self) -> set[str]:
        """The legacy leaf paths the shader reads (named in its source)."""
        out = set()
        for name, b in self.builtins.items():
            u = self.uses[name]
            if b.kind in ("uniform", "input", "attribute"):
                indices = [None] if not b.size else sorted(u.indices) if u.indices is not None else range(u.size or b.size)
                paths = _leaf_paths(name, b, indices)
                struct = b.type in _library().fields
                out |= {p for p in paths if not struct or u.fields is None or PATH_RE.match(p).group(3) in u.fields}
        return out

    def expression(self, text: str) -> str:
        """A probe (``gl_LightSource[0].diffuse``, ``texture2D(t, uv)``) in the translated names.

        Raises:
            UsageError: the probe names a legacy built-in the shader does not use (so it
                has no translated counterpart), or one it cannot mean.
        """
        if "gl_" not in text and not any(n in text for n in _library().helpers):
            return text
        head = "void main() { "
        wrapper = f"{head}{text}; }}"
        t = _Translator(wrapper, self.stage)
        try:
            t.walk(syntax_tree(wrapper).root_node)
        except _Fault as f:
            raise UsageError(f"'{text}': {f.message}") from None
        for name, u in t.uses.items():
            mine = self.uses.get(name)
            size = mine.size if mine is not None else 0
            if u.kind in DATA_KINDS + ("function",) and (mine is None or (size and (u.size > size or u.indices is None))):
                used = ", ".join(sorted(n for n, m in self.uses.items() if m.kind in DATA_KINDS + ("function",)))
                what = name if mine is None else f"{name} beyond {name}[{size - 1}]"
                raise UsageError(f"'{text}': this shader does not use {what}, so it has no value to capture; "
                                 f"it uses: {used or 'no legacy built-ins'}.")
        return _apply(t.data, t.edits)[len(head):-3]

    def prepare(self, spec: SceneSpec, probe: str) -> tuple[SceneSpec, str, "LegacyState"]:
        """A scene and a probe in legacy names, in the translated ones, with the fixed-function state filled in.

        Every legacy uniform the shader declares is held: at the value given, else
        at the value derived from its sources, else at OpenGL 2.1's default. A
        built-in input (``gl_Color``, ``gl_TexCoord[0]``) is an input like any
        other: held (at GL's initial value unless given) or swept.

        Returns:
            (the scene spec in translated names, the translated probe, the state for reports).

        Raises:
            UnknownVariable: an unknown legacy name or field (close matches offered).
            BadValue: a malformed value, an output given a value, a sweep that a
                derived value would have to follow.
        """
        out, _, states = _feed([self], spec, {}, probe, interpolated=False)
        return out, self.expression(probe), states[self.stage]

    def _check(self, path: str, option: str) -> tuple[Builtin, str]:
        """The built-in and leaf type of a legacy path given to an option."""
        table = BUILTINS[self.stage]
        m = PATH_RE.match(path)
        root = m.group(1) if m else re.split(r"[.\[]", path, maxsplit=1)[0]
        b = table.get(root)
        settable = [n for n, x in table.items() if x.kind in ("uniform", "input", "attribute")]
        if b is None or m is None:
            rest = path[len(root):]
            raise UnknownVariable(path, [n + rest for n in settable], what=f"legacy built-in for {option}")
        if b.kind not in ("uniform", "input", "attribute"):
            raise BadValue(f"'{path}' is an output of the {self.stage} shader; inspect it rather than give it a value.")
        index, fname = m.group(2), m.group(3)
        if b.size and index is None:
            raise BadValue(f"'{path}' is an array of {b.size}; name an element: {root}[0] … {root}[{b.size - 1}].")
        if b.size and int(index) >= b.size:
            raise BadValue(f"'{path}': {root} has {b.size} elements ({root}[0] … {root}[{b.size - 1}]).")
        if not b.size and index is not None:
            raise BadValue(f"'{path}': {root} is not an array.")
        element = f"{root}[{index}]" if b.size else root
        if b.type in _library().fields:
            known = [f"{element}.{f}" for f, _ in struct_fields(b.type)]
            if fname is None or f"{element}.{fname}" not in known:
                raise UnknownVariable(path, known, what=f"field of {element} for {option}")
            return b, dict(struct_fields(b.type))[fname]
        if fname is not None:
            raise BadValue(f"'{path}': {root} is a {b.type}; give the whole value (components are not set one by one).")
        return b, b.type

    def rows(self) -> list[dict]:
        """The legacy built-ins the shader uses, by the names to --set (the ``vars`` listing)."""
        leaves, rows = self.leaves(), []
        state = fixed_function_state({}, [p for p in self.reads() if PATH_RE.match(p).group(1) in UNIFORMS])
        for path in self.reads():
            u = self.uses[PATH_RE.match(path).group(1)]
            lines = sorted(u.field_lines.get(PATH_RE.match(path).group(3), set()) | u.field_lines.get(None, set())
                           or u.lines)
            v = state.get(path)
            if v is not None and v.how == "derived":
                value = "derived from " + ", ".join(v.sources)
            elif u.kind == "attribute" and _mesh_attribute(path):
                value = "from the mesh: " + _mesh_attribute(path)
            else:
                value = "default " + _format(v.value if v is not None else default(path))
            rows.append({"name": path, "kind": f"legacy {u.kind}", "type": leaves[path],
                         "line": lines[0], "lines": lines, "value": value})
        for name, u in self.uses.items():
            if u.kind in ("output", "global", "function", "constant"):
                rows.append({"name": name, "kind": f"legacy {u.kind}", "type": BUILTINS[self.stage][name].type
                             if name in BUILTINS[self.stage] else "", "line": min(u.lines),
                             "lines": sorted(u.lines), "value": u.became})
        settable = ("legacy uniform", "legacy input", "legacy attribute")
        return sorted(rows, key=lambda r: (r["kind"] not in settable, r["line"], r["name"]))

    def summary(self) -> list[dict]:
        """What was translated: name, what it became, kind and lines (for reports)."""
        return [{"name": n, "became": u.became, "kind": u.kind, "lines": sorted(u.lines)}
                for n, u in self.uses.items()]


def _feed(stages: list[Translation], spec: SceneSpec, vertices: dict, probe: str,
          interpolated: bool) -> tuple[SceneSpec, dict, dict[str, "LegacyState"]]:
    """The scene of one program's legacy stages in translated names, with their one fixed-function state.

    Every legacy uniform a stage declares is held: at the value given, else derived,
    else OpenGL 2.1's default, the same value in both stages. A built-in input is held
    (GL's initial value unless given) or swept, unless `interpolated`: then it is left
    to the vertex stage (and a value given for it to ``vertexstage.split_scene``, which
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
        if clash:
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


def written_as(core: str) -> str | None:
    """The legacy vertex-shader output that a translated fragment input is written as
    (``sdbg_gl_Color`` -> gl_FrontColor, ``sdbg_gl_TexCoord`` -> gl_TexCoord), or None."""
    return next((n for n, b in BUILTINS["vertex"].items() if b.kind == "output" and (b.core or PREFIX + n) == core),
                None)


def _is_legacy(path: str) -> bool:
    root = re.split(r"[.\[]", path, maxsplit=1)[0]
    return root.startswith("gl_") and root not in CORE


def _leaf_paths(name: str, b: Builtin, indices) -> dict[str, str]:
    fields = struct_fields(b.type) if b.type in _library().fields else [(None, b.type)]
    return {name + (f"[{i}]" if i is not None else "") + (f".{f}" if f else ""): t
            for i in indices for f, t in fields}


def _format(value) -> str:
    return ", ".join(f"{float(x):g}" for x in np.ravel(value))


def leaf_type(path: str, stage: str = "fragment") -> str:
    """The GLSL type of a legacy leaf path (``gl_LightSource[0].spotCutoff`` -> float)."""
    m = PATH_RE.match(path)
    b = BUILTINS[stage][m.group(1)]
    return dict(struct_fields(b.type))[m.group(3)] if m.group(3) else b.type


# -- reports ------------------------------------------------------------------------------


@dataclass
class LegacyState:
    """What one inspection of a legacy shader translated, and the fixed-function state it was given.

    Attributes:
        translation: the shader's translation.
        probe: the probe as the user wrote it.
        values: legacy path -> state value, for every legacy uniform the shader declares.
        defaulted: built-in inputs held at GL's initial value (not given).
        extra: values given or used as sources that the shader does not read itself.
        reads: the legacy paths the shader reads.
    """

    translation: Translation
    probe: str
    values: dict[str, StateValue]
    defaulted: set[str]
    extra: dict[str, StateValue]
    reads: set[str]

    def entries(self, entries: dict[str, dict]) -> dict[str, dict]:
        """Report entries (``report.inputs``) under their legacy names, with the state's origins.

        Unread fixed-function values at their defaults are left out; the state the
        shader does not read itself but that was given, or that a derived value
        came from, is added.

        Args:
            entries: translated path -> entry, as the report made them.

        Returns:
            name -> entry, legacy built-ins by their legacy paths.
        """
        out = {}
        for path, entry in entries.items():
            kept = self._entry(path, dict(entry))
            if kept is not None:
                out[kept[0]] = kept[1]
        return out | self.unbound()

    def _entry(self, path: str, entry: dict) -> tuple[str, dict] | None:
        legacy = self.translation.legacy_path(path)
        if legacy == path:
            return path, entry
        v = self.values.get(legacy)
        if v is not None and not entry["how"].startswith("vary"):
            entry["how"] = v.how
            if v.sources:
                entry["from"] = list(v.sources)
        elif legacy in self.defaulted:
            entry["how"] = "default"
        if legacy not in self.reads and entry["how"] in ("default", "derived"):
            return None
        return legacy, entry

    def unbound(self) -> dict[str, dict]:
        """Report entries for state the shader does not read itself: given, or a source of a derived value."""
        out = {}
        for path, v in sorted(self.extra.items()):
            feeds = sorted(p for p, w in self.values.items() if path in w.sources)
            out[path] = {"type": leaf_type(path, self.translation.stage), "how": v.how,
                         "storage": "uniform" if PATH_RE.match(path).group(1) in UNIFORMS else "in",
                         "value": [float(x) for x in np.float32(v.value)] if v.value.size > 1
                         else float(np.float32(v.value[0])),
                         "note": f"feeds {', '.join(feeds)}" if feeds else "not read by the shader"}
        return out

    def to_json(self) -> dict:
        """{"version": the shader's #version (null: none), "translated": [{name, became, kind, lines}]}."""
        return {"version": self.translation.version, "translated": self.translation.summary()}


def parsed(source: str, name: str, stage: str = "fragment",
           sizes: dict[str, int] | None = None) -> tuple[ShaderInfo, Translation | None]:
    """The parse the pipeline works on, and the translation of a legacy shader.

    A legacy shader's parse is its translation's, a 3.30 one.

    Args:
        source, name: the shader's text and name.
        stage: "fragment" or "vertex".
        sizes: the least sizes of built-in arrays (``link_sizes``).

    Returns:
        (parse, translation or None).
    """
    translation = translate(source, stage, name, sizes)
    if translation is None:
        return parse(source), None
    info = parse(translation.source)
    # the helpers' statements share the user's first declaration line, but are no place of the user's
    mine = [s for s in info.statements if s.function not in translation.names]
    return dataclasses.replace(info, version=330, version_profile="core", statements=mine), translation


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


@contextlib.contextmanager
def own_names(*translations: Translation | None):
    """Errors raised inside speak the shaders' own names and quote their own lines.

    Args:
        translations: the legacy shaders involved (None: a core one). A compile error of
            one stage is that stage's; elsewhere, where two stages' translated names meet
            (``sdbg_gl_Color`` is the fragment's gl_Color, the vertex shader's
            gl_FrontColor), the first given names it.
    """
    try:
        yield
    except ShaderDbgError as e:
        for translation in (t for t in translations if t is not None):
            if isinstance(e, CompileError) and e.stage in BUILTINS and e.stage != translation.stage:
                continue
            user, core = translation.user_source.splitlines(), translation.source.splitlines()
            for mine, theirs in zip(user, core):
                if mine != theirs and theirs.strip() and theirs.strip() in e.message:
                    e.message = e.message.replace(theirs.strip(), mine.strip())
            e.message, e.detail = translation.shown(e.message), translation.shown(e.detail)
            e.args = (e.message,)
            if isinstance(e, CompileError) and e.line and e.line <= len(user):
                e.source_line = user[e.line - 1]
        raise
