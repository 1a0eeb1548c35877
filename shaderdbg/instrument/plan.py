"""Rewrite a fragment shader so that one probe's value becomes its output: new source + capture plan.

The rewrite keeps every user line where it was: the capture runtime is put
before the user's declarations between ``#line`` directives (source string 1),
the new ``main`` after them (source string 2), and every edit inside the user's
code stays on its line. So a driver message about source string 0 is about the
user's own line.
"""

from __future__ import annotations

import re
import string
from dataclasses import dataclass, field

from . import resources
from .decode import Encoding, GlslType, glsl_type
from .errors import BadValue, NoStatement, NotCapturable, NotInScope, UnknownVariable, UsageError
from .parse import JUMP_TYPES, ShaderInfo, Site, Variable

USER_MAIN = "_sdbg_user_main"
SOURCE_USER, SOURCE_RUNTIME, SOURCE_WRAPPER = 0, 1, 2   # GLSL source-string numbers

_PATH_RE = re.compile(r"^\s*([A-Za-z_]\w*)((?:\s*(?:\.\s*[A-Za-z_]\w*|\[\s*\w+\s*\]))*)\s*$")
_PART_RE = re.compile(r"\.\s*([A-Za-z_]\w*)|\[\s*(\w+)\s*\]")
_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_HELD = {"in", "uniform"}
#: built-ins that the shader writes: captured when main returns
BUILTIN_OUTPUTS = {"gl_Position", "gl_PointSize", "gl_ClipDistance", "gl_FragDepth"}


@dataclass(frozen=True)
class Probe:
    """What to capture, and when.

    Attributes:
        expression: a variable, a GLSL path (``u_lights[1].color``, ``n.xy``) or any expression.
        line: capture right after the statement on this line has run; None: after
            every assignment of the variable (the last one the fragment ran wins).
        hit: keep the hit-th time the site runs (1-based); None keeps the last.
        function: the function the variable lives in, when its name is declared in several.
    """

    expression: str
    line: int | None = None
    hit: int | None = None
    function: str | None = None


@dataclass
class CapturePlan:
    """Where the probe is captured and what the parse knows of its type."""

    probe: Probe
    variable: Variable | None        # the base variable of a path, when known
    declared_type: GlslType | None   # the path's type as declared (the GL compiler's word comes back)
    sites: list[Site]
    when: str                        # in words, for the report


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
    plan: CapturePlan
    held: dict[str, str] = field(default_factory=dict)     # input/uniform path -> uniform holding it
    swept: dict[str, str] = field(default_factory=dict)    # input/uniform path -> texture sweeping it
    renamed: dict[str, str] = field(default_factory=dict)  # user uniform -> its new name
    capture: str = ""                                        # the capture statement placed at each site


def plan_capture(info: ShaderInfo, probe: Probe) -> CapturePlan:
    """Decide where a probe is captured.

    Args:
        info: the parsed shader.
        probe: what to capture.

    Returns:
        The capture plan.

    Raises:
        UnknownVariable, NotInScope, NoStatement, NotCapturable, UsageError: a probe that
            cannot be placed, saying why and what to do instead.
    """
    if probe.hit is not None and probe.hit < 1:
        raise BadValue(f"--hit must be 1 or more (got {probe.hit}).")
    path = _PATH_RE.match(probe.expression)
    if probe.line is not None:
        return _plan_at_line(info, probe, path)
    if path is None:
        return _plan_expression(info, probe)
    var = _choose_variable(info, path.group(1), probe.function)
    gtype = path_type(info, var, path.group(1), path.group(2)) if var else None
    if var is None:  # a built-in: inputs (gl_FragCoord) on entry, outputs (gl_Position) on exit
        if path.group(1) in BUILTIN_OUTPUTS:
            return CapturePlan(probe, None, None, [Site("exit", 0, 0, 0, "main")], "when main returns")
        return CapturePlan(probe, None, None, [_entry_site()], "on entry to main")
    if var.storage in _HELD or var.storage in ("const", "global"):
        sites = [_entry_site()] + var.assignments
        when = "on entry to main" if len(sites) == 1 else "on entry, then after each assignment"
    else:
        sites = list(var.assignments)
        when = "after each assignment (the last one run wins)"
    if not sites:
        raise UsageError(f"'{var.name}' ({var.where}, line {var.line}) is never assigned; "
                         f"choose a --line to capture it at.")
    return CapturePlan(probe, var, gtype, sites, when)


def _entry_site() -> Site:
    return Site("entry", 0, 0, 0, "main")


def _plan_at_line(info: ShaderInfo, probe: Probe, path) -> CapturePlan:
    statements = info.statements_on(probe.line)
    if not statements:
        lines = sorted({s.line for s in info.statements})
        near = sorted(lines, key=lambda n: abs(n - probe.line))[:2]
        text = info.line_text(probe.line).strip()
        shown = f" ('{text}')" if text else ""
        raise NoStatement(f"line {probe.line}{shown} holds no statement to capture after; "
                          f"nearest statements are on lines {', '.join(map(str, sorted(near)))}.")
    name = path.group(1) if path else None
    # several statements may start on one line (a loop and its body): take the outermost
    # one after which the variable is still in scope
    stmt = next((s for s in statements if name is None or name.startswith("gl_")
                 or _visible_at(info, name, s) is not None), statements[0])
    before = stmt.type in JUMP_TYPES
    if before:
        kind = "before" if stmt.in_list else "wrap-before"
        when = f"just before line {probe.line} ({stmt.type.split('_')[0]})"
    else:
        kind, when = ("after" if stmt.in_list else "wrap"), f"after line {probe.line}"
    site = Site(kind, stmt.start, stmt.end, probe.line, stmt.function)
    var, gtype = None, None
    if name is not None:
        var = _visible_at(info, name, stmt)
        if var is None and not name.startswith("gl_"):
            declared = info.named(name)
            if declared:
                where = "; ".join(f"{v.where} line {v.line}" for v in declared)
                raise NotInScope(f"'{name}' is not in scope at line {probe.line} "
                                 f"(in {stmt.function}()); it is declared in {where}.")
            raise UnknownVariable(name, [v.name for v in info.variables])
        if var is not None:
            gtype = path_type(info, var, name, path.group(2))
    return CapturePlan(probe, var, gtype, [site], when)


def _visible_at(info: ShaderInfo, name: str, stmt) -> Variable | None:
    """What `name` means where the capture for `stmt` runs (before a jump, else after)."""
    return info.visible(name, stmt.start) if stmt.type in JUMP_TYPES else info.visible_after(name, stmt)


def _plan_expression(info: ShaderInfo, probe: Probe) -> CapturePlan:
    names = set(re.findall(r"(?<![.\w])([A-Za-z_]\w*)\b(?!\s*\()", probe.expression))
    held = {v.name for v in info.globals if v.storage in _HELD | {"const"}}
    unknown = {n for n in names if n not in held and not n.startswith("gl_")
               and n not in ("true", "false") and glsl_type(n) is None}
    if unknown:
        raise UsageError(f"the expression '{probe.expression}' uses {', '.join(sorted(unknown))}: "
                         f"choose a --line where they hold the values you want.")
    return CapturePlan(probe, None, None, [_entry_site()], "on entry to main")


def _choose_variable(info: ShaderInfo, name: str, function: str | None) -> Variable | None:
    found = info.named(name)
    if function is not None:
        found = [v for v in found if v.function == function]
    if not found:
        if name.startswith("gl_"):
            return None
        raise UnknownVariable(name, [v.name for v in info.variables]
                              + [f"{v.name}.{f[0]}" for v in info.globals for f in info.structs.get(v.type, [])])
    if len(found) > 1:
        where = "; ".join(f"{v.where} line {v.line}" for v in found)
        raise UsageError(f"'{name}' is declared {len(found)} times ({where}); "
                         f"pick one with --line or --function.")
    return found[0]


def path_type(info: ShaderInfo, var: Variable, name: str, rest: str) -> GlslType | None:
    """The type of ``name`` + ``rest`` (``.field``, ``[i]``, swizzles) as declared.

    Returns:
        The capturable type, or None when it cannot be told from the declarations.

    Raises:
        NotCapturable: the path ends on a struct, an array or a sampler.
    """
    type_name, array, shown = var.type, list(var.array), name
    for field_name, index in _PART_RE.findall(rest):
        if index:
            shown += f"[{index}]"
            if array:
                array.pop(0)
                continue
            t = glsl_type(type_name)
            if t is None:
                return None
            if t.is_matrix:
                type_name = f"vec{t.rows}"
            elif t.rows > 1:
                type_name = t.kind
            else:
                raise NotCapturable(f"'{shown}' indexes a scalar of type {t.name}.")
            continue
        shown += f".{field_name}"
        if array:
            raise NotCapturable(f"'{shown[: -len(field_name) - 1]}' is an array of {array[0]} {type_name}; "
                                f"name an element first.")
        if type_name in info.structs:
            fields = {f[0]: f for f in info.structs[type_name]}
            if field_name not in fields:
                raise UnknownVariable(field_name, list(fields), what=f"field of struct {type_name}")
            _, type_name, arr = fields[field_name]
            array = list(arr)
            continue
        t = glsl_type(type_name)
        if t is None or t.is_matrix:
            return None
        if not any(set(field_name) <= set(s[: t.rows]) for s in _SWIZZLE_SETS) or len(field_name) > 4:
            raise NotCapturable(f"'{field_name}' is not a swizzle of {t.name} '{shown[: -len(field_name) - 1]}'.")
        prefix = {"float": "", "int": "i", "uint": "u", "bool": "b"}[t.kind]
        type_name = t.kind if len(field_name) == 1 else f"{prefix}vec{len(field_name)}"
    if array:
        n = array[0]
        last = f"{shown}[{int(n) - 1}]" if n.isdigit() else f"{shown}[{n} - 1]"
        raise NotCapturable(f"'{shown}' is an array of {n or '?'} {type_name}; name an element: "
                            f"{shown}[0] … {last}.")
    if type_name in info.structs:
        fields = ", ".join(f"{shown}.{f[0]}" for f in info.structs[type_name])
        raise NotCapturable(f"'{shown}' is a struct {type_name}; name a field: {fields}.")
    if "sampler" in type_name or "image" in type_name:
        raise NotCapturable(f"'{shown}' is a {type_name}; capture a lookup instead, "
                            f"e.g. \"texture({shown}, uv)\" at a --line.")
    return glsl_type(type_name)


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
    if info.version is None or info.version < 330:
        found = f"#version {info.version}" if info.version else "no #version"
        raise UsageError(f"the shader declares {found}; shaderdbg needs GLSL 3.30 or later "
                         f"(#version 330 core).")
    data = info.source.encode()
    edits: list[tuple[int, int, str]] = []
    main = info.function("main")
    if main is None:
        raise UsageError("the shader has no main() function.")
    edits.append((*main.name_span, USER_MAIN))
    out = Instrumented("", plan)
    vertex = stage == "vertex"
    inputs = _wire_inputs(info, sweep, edits, out, feed=fed_inputs and not vertex, demote=not vertex)
    for start, end, function in info.discards:
        func = info.function(function)
        tail = " return;" if func is not None and func.return_type == "void" else ""
        edits.append((start, end, "{ _sdbg_discard();" + tail + " }"))
    capture = f"if (_sdbg_take()) _sdbg_capture({' '.join(plan.probe.expression.split())});"
    out.capture = capture
    entry, exit_ = [], []
    for site in plan.sites:
        if site.kind == "entry":
            entry.append("    " + capture)
        elif site.kind == "exit":
            exit_.append("    " + capture)
        else:
            edits.extend(site_edits(site, capture, data))
    if extension is not None:
        edits.extend(extension.edits)
    body = _apply(data, edits)
    stage_define = ["#define SDBG_VERTEX"] if vertex else []
    runtime = "\n".join([*stage_define, resources.glsl("capture"), enc.source(),
                         *([extension.runtime] if extension else []), *inputs["declarations"]])
    cut = _line_start(data, info.first_declaration)
    first_line = data[:cut].count(b"\n") + 1
    head, tail = body[:cut].decode(), body[cut:].decode()
    wrapper = string.Template(resources.glsl("main_wrapper")).substitute(
        inputs="\n".join(inputs["statements"]), entry="\n".join(entry), exit="\n".join(exit_),
        finish=extension.finish if extension else "")
    out.source = (f"{head}#line 1 {SOURCE_RUNTIME}\n{runtime}\n#line {first_line} {SOURCE_USER}\n{tail}"
                  f"\n#line 1 {SOURCE_WRAPPER}\n{wrapper}")
    return out


def site_edits(site: Site, statement: str, data: bytes) -> list[tuple[int, int, str]]:
    """The edits that run `statement` at a site ("after", "before", "wrap", "wrap-before",
    "body"), each on the site's own line.

    Args:
        site: where (from the parse or a capture plan); "entry" sites are the wrapper's.
        statement: GLSL statement(s) without newlines.
        data: the user's source as bytes (a "body" site looks at its first byte).

    Returns:
        (start, end, text) edits.
    """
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
        statements.append(f"    {path} = {gtype.name}(texelFetch({tex}, ivec2(gl_FragCoord.xy), 0).{swizzle});")
        out.swept[path] = tex

    for block in info.blocks:
        if (block.storage == "in" and not feed) or (block.storage == "out" and not demote):
            continue
        edits.append((*block.span, _plain_block(block, info, swept_roots)))
    for var in info.globals:
        if var.storage == "in":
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
    return {"declarations": declarations, "statements": statements}


def _root(path: str) -> str:
    return re.split(r"[.\[]", path, maxsplit=1)[0]


def _declare(type_name: str, name: str, array) -> str:
    return f"{type_name} {name}" + "".join(f"[{a}]" for a in array)


def _no_type(path: str):
    raise BadValue(f"cannot tell the type of '{path}' from the shader's declarations.")


def _plain_block(block, info: ShaderInfo, swept_roots) -> str:
    """An interface block as plain declarations, on as many lines as it had.

    ``in B { vec3 n; } b;`` becomes ``struct B { vec3 n; }; B b;``; an anonymous
    block's members become globals; ``uniform`` stays on uniforms (a swept one
    is renamed, with a plain global of the user's name beside it).
    """
    data = info.source.encode()
    newlines = data[block.span[0]:block.span[1]].count(b"\n")
    uniform = block.storage == "uniform"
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


def leaf_paths(info: ShaderInfo, var: Variable, limit: int = 256) -> list[tuple[str, GlslType]]:
    """Every scalar/vector/matrix path inside a variable: struct fields and array elements spelled out.

    Arrays whose size is not a number literal are left out (their size is the compiler's).
    """
    out: list[tuple[str, GlslType]] = []

    def walk(path: str, rest: str) -> None:
        if len(out) >= limit:
            return
        try:
            gtype = path_type(info, var, var.name, rest)
        except NotCapturable:
            dims, type_name = _shape_at(info, var, rest)
            if dims:
                if dims[0].isdigit():
                    for i in range(int(dims[0])):
                        walk(f"{path}[{i}]", f"{rest}[{i}]")
            elif type_name in info.structs:
                for fname, _, _ in info.structs[type_name]:
                    walk(f"{path}.{fname}", f"{rest}.{fname}")
            return
        if gtype is not None:
            out.append((path, gtype))

    walk(var.name, "")
    return out


def _shape_at(info: ShaderInfo, var: Variable, rest: str) -> tuple[list[str], str]:
    """(remaining array dims, type name) at a path made of struct fields and array indices."""
    dims, type_name = list(var.array), var.type
    for field_name, index in _PART_RE.findall(rest):
        if index:
            dims.pop(0)
        else:
            _, type_name, arr = next(f for f in info.structs[type_name] if f[0] == field_name)
            dims = list(arr)
    return dims, type_name


def _strip_qualifier(var: Variable, edits, info: ShaderInfo) -> None:
    """Drop in/out/layout/interpolation qualifiers (keep precision) so the name is a plain global."""
    if var.qualifier_span is None or any(e[0] == var.qualifier_span[0] for e in edits):
        return
    keep = [w for w in re.sub(r"layout\s*\([^)]*\)", " ", var.qualifier).split()
            if w in ("highp", "mediump", "lowp", "const")]
    # a qualifier may span lines; keep its newlines so later user lines stay put
    edits.append((*var.qualifier_span, " ".join(keep) + "\n" * var.qualifier.count("\n")))


def _apply(data: bytes, edits: list[tuple[int, int, str]]) -> bytes:
    """Apply non-overlapping edits; inserts at one offset keep the order they were made in."""
    order = sorted(range(len(edits)), key=lambda i: (edits[i][0], edits[i][1], i))
    out, pos = [], 0
    for i in order:
        start, end, text = edits[i]
        if start < pos:
            raise AssertionError(f"overlapping edits at byte {start}")
        out.append(data[pos:start])
        out.append(text.encode())
        pos = end
    out.append(data[pos:])
    return b"".join(out)


def _line_start(data: bytes, offset: int) -> int:
    return data.rfind(b"\n", 0, offset) + 1
