"""The rewrite: the user's main renamed and wrapped, captures put on the user's own lines, inputs fed."""

from __future__ import annotations

import dataclasses
import re
import string
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from .. import resources
from ..errors import BadValue, UnknownVariable, UsageError
from ..syntax.model import ShaderInfo, Site, Variable
from ..syntax.tree import syntax_tree, walk
from ..types import GlslType
from .plan import (
    _HELD,
    _PATH_RE,
    SOURCE_RUNTIME,
    SOURCE_USER,
    SOURCE_WRAPPER,
    USER_MAIN,
    CapturePlan,
    leaf_paths,
    path_type,
)

if TYPE_CHECKING:      # a type only: the encoding is handed in, and decode comes after this stage
    from ..decode.encodings import Encoding


@dataclass
class Extension:
    """More instrumentation laid over a capture (the hazard map, ``shaderdbg.hazards``).

    Attributes:
        edits: (start, end, text) byte edits inside the user's code; like every edit
            here, their text holds no newline, so user lines stay where they were.
        runtime: GLSL placed after the capture runtime and the encoding.
        finish: GLSL statements the wrapper ``main`` runs after writing the capture.
    """

    edits: list[tuple[int, int, str]] = field(default_factory=list)
    runtime: str = ""
    finish: str = ""


@dataclass
class Instrumented:
    """An instrumented fragment shader."""

    source: str
    plan: CapturePlan | None
    held: dict[str, str] = field(default_factory=dict)     # input/uniform path -> uniform holding it
    swept: dict[str, str] = field(default_factory=dict)    # input/uniform path -> texture sweeping it
    renamed: dict[str, str] = field(default_factory=dict)  # user uniform -> its new name
    capture: str = ""                                        # the capture statement placed at each site


def instrument(info: ShaderInfo, plan: CapturePlan, enc: Encoding, sweep: list[str] = (),
               stage: str = "fragment", fed_inputs: bool = True,
               extension: Extension | None = None) -> Instrumented:
    """Build the instrumented shader for a capture plan.

    Args:
        info: the parsed shader (GLSL 3.30 or later).
        plan: from ``plan_capture``.
        enc: the encoding that writes the captured value (a vertex stage: ``bits``,
            read back by transform feedback).
        sweep: input and uniform paths that vary per pixel (read from textures).
        stage: "fragment" or "vertex".
        fed_inputs: hold or sweep the fragment inputs here (no vertex stage of the
            user's); False keeps them as inputs, interpolated from the user's vertex stage.
        extension: more edits, runtime and closing statements (the hazard map).

    Returns:
        The instrumented source, with the names of the uniforms and textures that feed it.
    """
    base = rewrite_base(info, sweep, stage, fed_inputs)
    expression = ' '.join(plan.expression.split())
    capture = f"if (_sdbg_take()) _sdbg_capture({expression});"
    out = base.out
    out.plan, out.capture = plan, capture
    edits = base.edits + base.discard_edits()
    entry, exit_ = [], []
    for site in plan.sites:
        if site.kind == "entry":
            entry.append("    " + capture)
        elif site.kind == "exit":
            exit_.append("    " + capture)
        elif site.kind == "expr":
            edits.extend(site_edits(site, capture, base.data, [f"_sdbg_cap({expression})"]))
        else:
            edits.extend(site_edits(site, capture, base.data))
    if extension is not None:
        edits.extend(extension.edits)
    stage_define = ["#define SDBG_VERTEX"] if stage == "vertex" else []
    runtime = "\n".join([*stage_define, resources.glsl("keep"), resources.glsl("capture"), enc.source(),
                         *([extension.runtime] if extension else []), *base.declarations])
    wrapper = string.Template(resources.glsl("main_wrapper")).substitute(
        inputs="\n".join(base.statements), entry="\n".join(entry), exit="\n".join(exit_),
        finish=extension.finish if extension else "")
    out.source = base.assemble(edits, runtime, wrapper)
    return out


@dataclass
class Base:
    """What every rewrite of a shader shares: ``main`` renamed, inputs wired, outputs demoted.

    Attributes:
        info: the parse; data: its source as bytes.
        edits: the renaming and wiring edits.
        declarations, statements: the feeding uniforms/textures, and the wrapper's statements that
            copy them into the demoted inputs.
        out: the Instrumented being built (held, swept, renamed).
    """

    info: ShaderInfo
    data: bytes
    edits: list[tuple[int, int, str]]
    declarations: list[str]
    statements: list[str]
    out: Instrumented
    stage: str = "fragment"

    def discard_edits(self, before=lambda start, function: "") -> list[tuple[int, int, str]]:
        """Each `discard` made a flag (and a return, in a void function), `before(start, function)`
        run first: the fragment is reported as discarded, and nothing after it is recorded."""
        edits = []
        for start, end, function in self.info.discards:
            func = self.info.function(function)
            tail = " return;" if func is not None and func.return_type == "void" else ""
            edits.append((start, end, "{ " + before(start, function) + "_sdbg_discard();" + tail + " }"))
        return edits

    def assemble(self, edits: list[tuple[int, int, str]], runtime: str, wrapper: str) -> str:
        """The new source: the user's head (``#version``, extensions), the runtime, the edited user code
        on its own lines, then the wrapper ``main`` (each in its ``#line`` source string)."""
        hoisted, edits = self._hoisted(edits)
        body = _apply(self.data, edits)
        cut = _line_start(self.data, self.info.first_declaration)
        first_line = self.data[:cut].count(b"\n") + 1
        head, tail = body[:cut].decode(), body[cut:].decode()
        lines = runtime.split("\n")
        k = next((i for i, line in enumerate(lines) if not line.startswith("#extension")), len(lines))
        user = [f"#line {hoisted[1]} {SOURCE_USER}", hoisted[0], f"#line {k + 1} {SOURCE_RUNTIME}"] if hoisted else []
        # after the runtime's #extension lines: GLSL wants those before any declaration
        runtime = "\n".join([*lines[:k], *user, self._pixel(), *lines[k:]])
        return (f"{head}#line 1 {SOURCE_RUNTIME}\n{runtime}\n#line {first_line} {SOURCE_USER}\n{tail}"
                f"\n#line 1 {SOURCE_WRAPPER}\n{wrapper}")

    def _hoisted(self, edits: list[tuple[int, int, str]]) -> tuple[tuple[str, int] | None, list]:
        """The user's redeclarations of built-ins, moved above the runtime (GLSL wants them before any
        use, and the runtime reads gl_FragCoord), with the user's line of the first (None: there are
        none); their lines stay in the user's code, empty."""
        spans = list(dict.fromkeys(v.decl for v in self.info.redeclared))
        if self.stage == "vertex" or not spans:
            return None, edits
        moved = "\n".join(self.data[a:b].decode() for a, b in spans)
        blanks = [(a, b, "\n" * self.data[a:b].count(b"\n")) for a, b in spans]
        return (moved, self.data[:spans[0][0]].count(b"\n") + 1), edits + blanks

    def _pixel(self) -> str:
        """``glsl/frag_coord.glsl`` (SDBG_PIXEL: the fragment's pixel from the bottom-left), told the
        origin and pixel centre the user's gl_FragCoord declares; nothing in a vertex stage."""
        if self.stage == "vertex":
            return ""
        layout = " ".join(v.qualifier for v in self.info.redeclared if v.name == "gl_FragCoord")
        defines = [f"#define SDBG_{word.upper()}\n" for word in ("origin_upper_left", "pixel_center_integer")
                   if re.search(rf"\b{word}\b", layout)]
        return "".join(defines) + resources.glsl("frag_coord")


def rewrite_base(info: ShaderInfo, sweep: list[str] = (), stage: str = "fragment", fed_inputs: bool = True) -> Base:
    """Start a rewrite: check the version, rename ``main``, wire the inputs (see ``instrument``).

    Raises:
        UsageError: a shader below GLSL 3.30, or one without ``main``.
    """
    if info.version is None or info.version < 330:
        found = f"#version {info.version}" if info.version else "no #version"
        raise UsageError(f"the shader declares {found}; shaderdbg needs GLSL 3.30 or later "
                         f"(#version 330 core).")
    main = info.function("main")
    if main is None:
        raise UsageError("the shader has no main() function.")
    edits: list[tuple[int, int, str]] = [(*main.name_span, USER_MAIN)]
    out = Instrumented("", None)
    vertex = stage == "vertex"
    inputs = _wire_inputs(info, sweep, edits, out, feed=fed_inputs and not vertex, demote=not vertex)
    return Base(info, info.source.encode(), edits, inputs["declarations"], inputs["statements"], out, stage)


def site_edits(site: Site, statement: str, data: bytes,
               values: list[str] | None = None) -> list[tuple[int, int, str]]:
    """The edits that run `statement` at a site ("after", "before", "wrap", "wrap-before",
    "body"), each on the site's own line; at an "expr" site, the int-valued `values` run inside
    the expression, right after the assignment (without them: `statement` at its fallback).

    Args:
        site: where (from the parse or a capture plan); "entry" sites are the wrapper's.
        statement: GLSL statement(s) without newlines.
        data: the user's source as bytes (a "body" site looks at its first byte).
        values: for an "expr" site, the captures as expressions (``_sdbg_cap(y)``), run in order.

    Returns:
        (start, end, text) edits; an "expr" site's are a ``wrap``.
    """
    if site.kind == "expr":
        if values:
            return wrap(site.start, site.end, "_sdbg_keep(" * len(values), "".join(f", {v})" for v in values),
                        inner=True)
        return site_edits(site.fallback, statement, data) if site.fallback is not None else []
    if site.kind == "after":
        return [(site.end, site.end, " " + statement)]
    if site.kind == "before":
        return [(site.start, site.start, statement + " ")]
    if site.kind == "wrap":
        return [(site.start, site.start, "{ "), (site.end, site.end, " " + statement + " }")]
    if site.kind == "wrap-before":
        return [(site.start, site.start, "{ " + statement + " "), (site.end, site.end, " }")]
    if site.kind == "body":
        if data[site.start:site.start + 1] == b"{":
            return [(site.start + 1, site.start + 1, " " + statement)]
        return [(site.start, site.start, "{ " + statement + " "), (site.end, site.end, " }")]
    return []


def _wire_inputs(info: ShaderInfo, sweep, edits, out: Instrumented, feed: bool = True,
                 demote: bool = True) -> dict[str, list[str]]:
    """Turn inputs into globals fed by uniforms (held) or textures (swept); outputs into globals.

    `feed` False leaves the inputs to a vertex stage; `demote` False leaves the outputs
    (a vertex stage's are the next stage's inputs).

    Interface blocks become plain declarations (a struct for a named instance), so
    their members are held, swept and set like any other input or uniform.
    """
    declarations, statements = [], []
    sweep = list(sweep)
    swept_roots = {_root(p) for p in sweep}
    known = {v.name for v in info.globals if v.storage in _HELD}
    for path in sweep:
        if _root(path) not in known:
            raise UnknownVariable(path, sorted(known), what="input or uniform to vary")

    def feed_path(path: str, gtype: GlslType) -> None:
        if path not in sweep:
            held = "_sdbg_in_" + re.sub(r"\W", "_", path)
            declarations.append(f"uniform {gtype.name} {held};")
            statements.append(f"    {path} = {held};")
            out.held[path] = held
            return
        if gtype.is_matrix:
            raise BadValue(f"cannot sweep '{path}' of type {gtype.name}: only scalars and vectors vary.")
        tex = f"_sdbg_tex{len(out.swept)}"
        sampler = {"float": "sampler2D", "int": "isampler2D"}.get(gtype.kind, "usampler2D")
        declarations.append(f"uniform {sampler} {tex};")
        swizzle = "xyzw"[: gtype.rows]
        statements.append(f"    {path} = {gtype.name}(texelFetch({tex}, SDBG_PIXEL, 0).{swizzle});")
        out.swept[path] = tex

    for block in info.blocks:
        if (block.storage == "in" and not feed) or (block.storage == "out" and not demote):
            continue
        edits.append((*block.span, _plain_block(block, info, swept_roots)))
    for var in info.globals:
        if var.storage == "buffer":     # a storage block: each fragment its own copy, held as the scene says
            for path, gtype in leaf_paths(info, var):
                feed_path(path, gtype)
        elif var.storage == "in":
            if not feed:
                continue
            if var.block is None:
                _strip_qualifier(var, edits, info)
            for path, gtype in leaf_paths(info, var):
                feed_path(path, gtype)
        elif var.storage == "out":
            if demote and var.block is None:
                _strip_qualifier(var, edits, info)
        elif var.storage == "uniform" and var.name in swept_roots:
            renamed = f"_sdbg_u_{var.name}"
            if var.block is None:
                edits.append((*var.name_span, renamed))
                edits.append((var.decl[1], var.decl[1], f" {_declare(var.type, var.name, var.array)};"))
            statements.append(f"    {var.name} = {renamed};")
            out.renamed[var.name] = renamed
            for path in (p for p in sweep if _root(p) == var.name):
                m = _PATH_RE.match(path)
                feed_path(path, path_type(info, var, var.name, m.group(2) if m else "") or _no_type(path))
    if feed:
        statements += _global_initialisers(info, edits)
        declarations += _substitutes(info, edits)
    return {"declarations": declarations, "statements": statements}


#: built-ins that refuse the plain globals held inputs become, by the runtime file that replaces them
_SUBSTITUTES = {
    "interpolate_at": {"interpolateAtCentroid": "_sdbg_at_centroid", "interpolateAtSample": "_sdbg_at_sample",
                       "interpolateAtOffset": "_sdbg_at_offset"},
    "atomics": {f"atomic{op}": f"_sdbg_atomic{op}"
                for op in ("Add", "Min", "Max", "And", "Or", "Xor", "Exchange", "CompSwap")},
}


def _substitutes(info: ShaderInfo, edits) -> list[str]:
    """Calls of built-ins that want a shader input or a storage-block member (``interpolateAtSample``,
    ``atomicAdd``) renamed to the runtime's (``glsl/interpolate_at.glsl``, ``glsl/atomics.glsl``):
    a held or swept input, and a held storage block, are plain globals, which the built-ins refuse.
    Returns the runtime files they need."""
    if not any(name in info.source for table in _SUBSTITUTES.values() for name in table):
        return []
    needed = []
    for node in walk(syntax_tree(info.source).root_node):
        callee = node.children[0] if node.type == "function_call" and node.children else None
        if callee is None or callee.type != "identifier":
            continue
        for file, table in _SUBSTITUTES.items():
            if callee.text.decode() in table:
                edits.append((callee.start_byte, callee.end_byte, table[callee.text.decode()]))
                needed.append(file)
    return [resources.glsl(file) for file in dict.fromkeys(needed)]


def _global_initialisers(info: ShaderInfo, edits) -> list[str]:
    """A global's initialiser runs before main, before the wrapper has fed the inputs: one that reads
    an input (``vec3 c = v_color;``, which Mesa accepts) would see zero. Each moves into the wrapper,
    after the feeding and in declaration order; its line keeps its newlines."""
    data = info.source.encode()
    out = []
    for var in info.globals:
        if (var.storage != "global" or var.init_span is None or "const" in var.qualifier.split()
                or any(not a for a in var.array)):
            continue
        start, end = var.init_span
        text = data[start:end].decode()
        edits.append((start, end, "\n" * text.count("\n")))
        out.append(f"    {var.name} = {' '.join(text[1:].split())};")
    return out


def _root(path: str) -> str:
    return re.split(r"[.\[]", path, maxsplit=1)[0]


def _declare(type_name: str, name: str, array) -> str:
    return f"{type_name} {name}" + "".join(f"[{a}]" for a in array)


def _no_type(path: str):
    raise BadValue(f"cannot tell the type of '{path}' from the shader's declarations.")


#: the elements a held storage block's runtime-sized last member has (`Node nodes[];`): no buffer is bound,
#: so the scene holds that many, at zero
UNSIZED_STORAGE = 64


def _plain_block(block, info: ShaderInfo, swept_roots) -> str:
    """An interface block as plain declarations, on as many lines as it had.

    ``in B { vec3 n; } b;`` becomes ``struct B { vec3 n; }; B b;``; an anonymous
    block's members become globals; ``uniform`` stays on uniforms (a swept one
    is renamed, with a plain global of the user's name beside it).
    """
    data = info.source.encode()
    newlines = data[block.span[0]:block.span[1]].count(b"\n")
    uniform = block.storage == "uniform"
    if block.storage == "buffer":   # a held storage block's runtime-sized array: UNSIZED_STORAGE elements, zero
        block = dataclasses.replace(block, fields=[
            (n, t, tuple(d or str(UNSIZED_STORAGE) for d in a), re.sub(r"\[\s*\]", f"[{UNSIZED_STORAGE}]", text))
            for n, t, a, text in block.fields])
    if block.instance is not None:
        fields = " ".join(dict.fromkeys(f[3] for f in block.fields))   # `vec3 a, b;` declares two
        text = f"struct {block.name} {{ {fields} }};"
        if uniform and block.instance in swept_roots:
            text += f" uniform {_declare(block.name, '_sdbg_u_' + block.instance, block.array)};"
            text += f" {_declare(block.name, block.instance, block.array)};"
        else:
            text += f" {'uniform ' if uniform else ''}{_declare(block.name, block.instance, block.array)};"
    else:
        parts = []
        for fname, ftype, farr, _ in block.fields:
            if uniform and fname in swept_roots:
                parts.append(f"uniform {_declare(ftype, '_sdbg_u_' + fname, farr)}; {_declare(ftype, fname, farr)};")
            else:
                parts.append(f"{'uniform ' if uniform else ''}{_declare(ftype, fname, farr)};")
        text = " ".join(parts)
    return text + "\n" * newlines


def _strip_qualifier(var: Variable, edits, info: ShaderInfo) -> None:
    """Drop in/out/layout/interpolation qualifiers (keep precision) so the name is a plain global."""
    if var.qualifier_span is None or any(e[0] == var.qualifier_span[0] for e in edits):
        return
    keep = [w for w in re.sub(r"layout\s*\([^)]*\)", " ", var.qualifier).split()
            if w in ("highp", "mediump", "lowp", "const")]
    # a qualifier may span lines; keep its newlines so later user lines stay put
    edits.append((*var.qualifier_span, " ".join(keep) + "\n" * var.qualifier.count("\n")))


def wrap(start: int, end: int, before: str, after: str, inner: bool = False) -> list[tuple[int, int, str, float]]:
    """Insertions around the bytes start..end that nest with any other wrap: at one offset, a wider
    wrap opens before and closes after a narrower one (of two as wide, the first made is outside, or
    the `inner` one inside: an assignment is recorded before the condition it stands in).

    Returns:
        Two edits, each carrying its rank (``_apply``).
    """
    bias = 0.5 if inner else 0.0
    return [(start, start, before, start - end + bias), (end, end, after, end - start - bias)]


def _apply(data: bytes, edits: list[tuple]) -> bytes:
    """Apply non-overlapping edits; inserts at one offset keep the order they were made in, but for
    wraps (``wrap``): ranked by their width, before (opening) or after (closing) the unranked ones."""
    def key(i: int):
        rank = edits[i][3] if len(edits[i]) > 3 else 0
        return edits[i][0], edits[i][1], rank, -i if rank > 0 else i

    order = sorted(range(len(edits)), key=key)
    out, pos = [], 0
    for i in order:
        start, end, text = edits[i][:3]
        if start < pos:
            raise AssertionError(f"overlapping edits at byte {start}")
        out.append(data[pos:start])
        out.append(text.encode())
        pos = end
    out.append(data[pos:])
    return b"".join(out)


def _line_start(data: bytes, offset: int) -> int:
    return data.rfind(b"\n", 0, offset) + 1
