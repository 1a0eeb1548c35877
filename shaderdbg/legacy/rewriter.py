"""The tree rewrite of a legacy shader: each built-in it uses replaced by its core name, on the same line."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..errors import close_matches
from ..syntax.tree import descendants
from .builtins import BUILTINS, CONSTANTS, CORE, CORE_VERSION, DATA_KINDS, PREFIX, UNSUPPORTED, library, struct_fields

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
            written = self.text(node).strip()
            if not re.fullmatch(r"#[ \t]*version[ \t]+(100|110|120|130|140|150)([ \t]+\w+)?", written):
                # the driver's word on a version line the translation would replace
                raise _Fault(node.start_point[0] + 1, f"'{written}' is not a #version this shader can have "
                                                      f"(GLSL 1.10 to 1.50: #version 110, 120, …)")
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
        if name in library().helpers:
            core = re.search(r"return (?:vec4\(vec3\()?(\w+)\(", library().helpers[name][0][0]).group(1)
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
        if b.type in library().fields:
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
        structs, _, helpers = library()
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
