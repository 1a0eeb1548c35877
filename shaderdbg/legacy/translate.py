"""GLSL 1.10/1.20 shaders as core 3.30: the translation, its parse, and the user's names back in messages."""

from __future__ import annotations

import contextlib
import dataclasses
import re
from dataclasses import dataclass, field

from ..errors import BadValue, CompileError, ShaderDbgError, UnknownVariable, UsageError
from ..scene.spec import SceneSpec
from ..syntax.model import ShaderInfo
from ..syntax.tree import parse, syntax_tree
from .builtins import (
    _CORE_RE,
    BUILTINS,
    DATA_KINDS,
    PATH_RE,
    PREAMBLE,
    PREFIX,
    UNIFORMS,
    Builtin,
    _format,
    _leaf_paths,
    library,
    struct_fields,
)
from .feed import _feed, _mesh_attribute
from .rewriter import Use, _apply, _Fault, _Translator
from .state import LegacyState, default, fixed_function_state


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
    if info.version in (None, 110, 120):
        for var in info.globals:
            words = re.sub(r"layout\s*\([^)]*\)", " ", var.qualifier).split()
            if var.block is None and ({"in", "out"} & set(words)):
                word = "in" if "in" in words else "out"
                version = f"GLSL {info.version / 100:.2f}" if info.version else "GLSL 1.10 (no #version)"
                message = (f"`{word}' qualifier in declaration of `{var.name}' only valid for function "
                           f"parameters in {version}")
                raise CompileError(stage, f"{name}:{var.line}: error: {message}", name, var.line,
                                   info.line_text(var.line), first=message)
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
    names |= {PREFIX + s: s for s in library().structs}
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
                struct = b.type in library().fields
                out |= {p for p in paths if not struct or u.fields is None or PATH_RE.match(p).group(3) in u.fields}
        return out

    def expression(self, text: str) -> str:
        """A probe (``gl_LightSource[0].diffuse``, ``texture2D(t, uv)``) in the translated names.

        Raises:
            UsageError: the probe names a legacy built-in the shader does not use (so it
                has no translated counterpart), or one it cannot mean.
        """
        if "gl_" not in text and not any(n in text for n in library().helpers):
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
        if b.type in library().fields:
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
                value = "default " + _format(self.default_of(path, state))
            rows.append({"name": path, "kind": f"legacy {u.kind}", "type": leaves[path],
                         "line": lines[0], "lines": lines, "value": value})
        for name, u in self.uses.items():
            if u.kind in ("output", "global", "function", "constant"):
                rows.append({"name": name, "kind": f"legacy {u.kind}", "type": BUILTINS[self.stage][name].type
                             if name in BUILTINS[self.stage] else "", "line": min(u.lines),
                             "lines": sorted(u.lines), "value": u.became})
        settable = ("legacy uniform", "legacy input", "legacy attribute")
        return sorted(rows, key=lambda r: (r["kind"] not in settable, r["line"], r["name"]))

    def default_of(self, path: str, state: dict | None = None):
        """A built-in's value when nothing sets it: GL 2.1's fixed-function default (``state``: the state made
        for the shader's reads, when the caller has it)."""
        if state is None:
            state = fixed_function_state({}, [p for p in self.reads() if PATH_RE.match(p).group(1) in UNIFORMS])
        v = state.get(path)
        return v.value if v is not None else default(path)

    def summary(self) -> list[dict]:
        """What was translated: name, what it became, kind and lines (for reports)."""
        return [{"name": n, "became": u.became, "kind": u.kind, "lines": sorted(u.lines)}
                for n, u in self.uses.items()]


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
    except ShaderDbgError as raised:
        e = raised
        for translation in (t for t in translations if t is not None):
            if isinstance(e, CompileError) and e.stage in BUILTINS and e.stage != translation.stage:
                continue
            if (type(e) is UnknownVariable and isinstance(translation, Translation)   # a dialect's names are the user's
                    and not e.name.startswith(("gl_", PREFIX))):
                e = _settable(e, translation)     # close matches by the names --set takes, not translated ones
            user, core = translation.user_source.splitlines(), translation.source.splitlines()
            for mine, theirs in zip(user, core):
                if mine != theirs and theirs.strip() and theirs.strip() in e.message:
                    e.message = e.message.replace(theirs.strip(), mine.strip())
            e.message, e.detail = translation.shown(e.message), translation.shown(e.detail)
            e.args = (e.message,)
            if isinstance(e, CompileError) and e.line and e.line <= len(user):
                e.source_line = user[e.line - 1]
        if e is raised:
            raise
        raise e from None


def _settable(e: UnknownVariable, translation: Translation) -> UnknownVariable:
    """`e` offering the user's own names and the legacy paths the shader reads (``gl_LightSource[0].position``),
    in place of translated ones (``sdbg_gl_LightSource.position``, which no option takes)."""
    known = [k for k in e.known if not k.startswith(PREFIX)] + sorted(translation.reads())
    return UnknownVariable(e.name, known, e.what)
