"""What to capture where: a probe resolved against the parse into a capture plan (site, type, path)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..errors import BadValue, NoStatement, NotCapturable, NotInScope, UnknownVariable, UsageError
from ..syntax.model import JUMP_TYPES, ShaderInfo, Site, Variable
from ..types import GlslType, glsl_type

USER_MAIN = "_sdbg_user_main"
SOURCE_USER, SOURCE_RUNTIME, SOURCE_WRAPPER = 0, 1, 2   # GLSL source-string numbers

_PATH_RE = re.compile(r"^\s*([A-Za-z_]\w*)((?:\s*(?:\.\s*[A-Za-z_]\w*|\[\s*\w+\s*\]))*)\s*$")
_PART_RE = re.compile(r"\.\s*([A-Za-z_]\w*)|\[\s*(\w+)\s*\]")
_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_HELD = {"in", "uniform", "buffer"}   # a storage block is held like an input
MAX_HIT = 2 ** 32 - 1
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
    if probe.hit is not None and not 1 <= probe.hit <= MAX_HIT:
        raise BadValue(f"--hit must be 1 to {MAX_HIT} (got {probe.hit}): the hit count is a uint.")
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
    if probe.function is None:
        when += _elsewhere(info, var)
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
        if info.function(function) is None:
            raise UnknownVariable(function, [f.name for f in info.functions], what="function for --function")
        found = [v for v in found if v.function == function]
    if not found:
        if name.startswith("gl_"):
            return None
        raise UnknownVariable(name, [v.name for v in info.variables]
                              + [f"{v.name}.{f[0]}" for v in info.globals for f in info.structs.get(v.type, [])])
    if len(found) > 1:
        in_main = [v for v in found if v.function == "main"]
        if function is None and len(in_main) == 1:
            return in_main[0]       # main's, by default; the plan says where else it is declared
        where = "; ".join(f"{v.where} line {v.line}" for v in found)
        raise UsageError(f"'{name}' is declared {len(found)} times ({where}); "
                         f"pick one with --line or --function.")
    return found[0]


def _elsewhere(info: ShaderInfo, var: Variable) -> str:
    """Where else the chosen variable's name is declared, for the plan's words ('' if nowhere)."""
    others = [v for v in info.named(var.name) if v is not var]
    if not others:
        return ""
    where = "; ".join(f"{v.where} line {v.line}" + (f" (--function {v.function})" if v.function else "")
                      for v in others)
    return f"; main()'s {var.name}, also declared in {where}"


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
            if array:
                _in_range(shown, index, array[0], "element")
                shown += f"[{index}]"
                array.pop(0)
                continue
            t = glsl_type(type_name)
            if t is None:
                return None
            if t.is_matrix:
                _in_range(shown, index, str(t.columns), "column")
                type_name = f"vec{t.rows}"
            elif t.rows > 1:
                _in_range(shown, index, str(t.rows), "component")
                type_name = t.kind
            else:
                raise NotCapturable(f"'{shown}[{index}]' indexes a scalar of type {t.name}.")
            shown += f"[{index}]"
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
        if not n:
            raise NotCapturable(f"'{shown}' is an array of {type_name} sized by its initializer; "
                                f"name an element: {shown}[0], {shown}[1], ….")
        last = f"{shown}[{int(n) - 1}]" if n.isdigit() else f"{shown}[{n} - 1]"
        raise NotCapturable(f"'{shown}' is an array of {n} {type_name}; name an element: "
                            f"{shown}[0] … {last}.")
    if type_name in info.structs:
        fields = ", ".join(f"{shown}.{f[0]}" for f in info.structs[type_name])
        raise NotCapturable(f"'{shown}' is a struct {type_name}; name a field: {fields}.")
    if "sampler" in type_name or "image" in type_name:
        raise NotCapturable(f"'{shown}' is a {type_name}; capture a lookup instead, "
                            f"e.g. \"texture({shown}, uv)\" at a --line.")
    return glsl_type(type_name)


def _in_range(shown: str, index: str, size: str, what: str) -> None:
    """An index written as a number must be inside a size written as a number.

    Raises:
        BadValue: out of range, with the range.
    """
    if index.isdigit() and size.isdigit() and int(index) >= int(size):
        n = int(size)
        raise BadValue(f"'{shown}[{index}]' is out of range: '{shown}' has {n} {what}{'s' if n != 1 else ''} "
                       f"({shown}[0] … {shown}[{n - 1}]).")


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
