"""The values a trace records, each a candidate for a paper step: which, read once, and whether one agrees.

Every assignment the trace records is a candidate — a local, a struct member written on its own
(``s.n = normalize(vNorm);``), a helper's parameters and locals — and, with a trace of
sub-expressions, each sub-expression and a vec4's rgb.

    frames = Frames({"default": trace})
    agrees(frames, "s.n", "normal", {"default": paper_steps})     # True
"""

from __future__ import annotations

import functools
import re

import numpy as np

from ..compare.verdict import judge


#: the calls of one helper whose values are candidates, each on its own
CALLS = 4
#: a variable, a member or element of one, or one line's assignment of it: ``N``, ``geo.l``, ``result@16`` (not a
#: sub-expression, nor a helper's value: ``lambert()#2``)
VARIABLE = re.compile(r"(?P<root>[A-Za-z_]\w*)(?:\.\w+|\[\d+\])*(?:@(?P<line>\d+))?")


def candidates(trace) -> dict[str, int]:
    """The values a trace records: name -> the line that writes it. `main`'s variables first by name (their last
    assignment; a value copied from a helper's return, ``Vectors q = geometry();``, is written where the helper
    writes it), then each earlier line's own assignment of a variable assigned on several (``result@16``), then a
    helper's parameters, locals and return value per call (``lambert:l#2``, ``lambert()#2``: at the helper's
    lines; a name no `main` variable has is also a candidate as it is); then sub-expressions, then vec4s' rgb."""
    main: dict[str, int] = {}
    whole: dict[str, set[int]] = {}
    helper: dict[tuple[str, str], int] = {}
    inside: dict[str, int] = {}
    texts = statements(trace)
    for s in trace.plan.sites:
        if s.kind == "assign" and s.name and s.function in ("main", None) and not _sibling(s, texts[s.id]):
            main[s.name] = max(main.get(s.name, 0), s.line)
            if _whole(s, texts[s.id]):
                whole.setdefault(s.name, set()).add(s.line)
        elif s.kind == "assign" and s.name and not _sibling(s, texts[s.id]):
            helper[(s.function, s.name)] = max(helper.get((s.function, s.name), 0), s.line)
        elif s.kind == "expression":
            inside.setdefault(s.name, s.line)
    returns = _returns(trace, texts)
    sites: dict[tuple[str, int], object] = {}
    for s in trace.plan.sites:
        if s.kind == "assign":
            sites.setdefault((s.name, s.line), s)
    source = getattr(trace, "trace", trace).source
    written = {n: _written(texts.get(getattr(sites.get((n, line)), "id", None)), n, line, helper, returns, source)
               for n, line in main.items()}
    ordered = dict(sorted(written.items(), key=lambda kv: kv[1]))
    ordered |= {f"{n}@{line}": line for n, ls in whole.items() for line in sorted(ls) if line != main[n]}
    ordered |= {n: line for (f, n), line in sorted(helper.items(), key=lambda kv: kv[1]) if n not in main}
    for f, callers in _calls(trace).items():
        for k, caller in enumerate(callers[:CALLS], 1):
            ordered |= {f"{f}:{n}#{k}": line for (g, n), line in helper.items() if g == f}
            ordered[f"{f}()#{k}"] = returns[f][0][0] if len(returns.get(f, ())) == 1 else caller
    # with the sub-expressions, last: a vec4 variable's rgb (a GLSL 1.x shader's colours are vec4s)
    colours = {f"{s.name}.rgb": _colour_line(trace, texts, s.name, ordered[s.name]) for s in trace.plan.sites
               if inside and s.kind == "assign" and s.type == "vec4" and s.name in ordered}
    same = _read_as_is(trace, inside) | _right_hand_sides(trace, texts)
    return ordered | {n: line for n, line in inside.items() if n not in ordered and n not in same} | {
        n: line for n, line in colours.items() if n not in inside}


def passed_in(trace) -> set[str]:
    """A helper's parameters that hold only what its caller passes (recorded at the helper's first line with no
    value of their own, never assigned in the helper, not ``out``/``inout``), in the spellings of ``candidates``
    (``ndotl``, ``specularFactor:ndotl#1``): a value there is computed where the caller computes the argument, so
    such a parameter is no step's home even where its name is the step's."""
    heads = {s.function: s for s in trace.plan.sites if s.kind == "call"}
    declared_only, assigned = set(), set()
    for s in trace.plan.sites:
        if s.kind != "assign" or not s.name or s.function in (None, "main"):
            continue
        head = heads.get(s.function)
        param = head is not None and s.line == head.line and _ASSIGNMENT.match(s.text) is None and not re.search(
            rf"\b(?:out|inout)\s+(?:\w+\s+)*?{re.escape(s.name)}\b", head.text)
        (declared_only if param else assigned).add((s.function, s.name))
    mains = {s.name for s in trace.plan.sites if s.kind == "assign" and s.function in (None, "main")}
    out = set()
    for f, n in declared_only - assigned:      # as it is only where main has no such name (``candidates``)
        out |= ({n} - mains) | {f"{f}:{n}#{k}" for k in range(1, CALLS + 1)}
    return out


def statements(trace) -> dict[int, str]:
    """Each assignment's and return's whole statement, by site id: the trace's text is the user's line (a
    debugger's view), so a statement split over lines is joined up to its ``;`` and one of several on a line is
    cut out (the one that assigns the site's variable); a parameter keeps its declaration."""
    trace = getattr(trace, "trace", trace)
    lines = (getattr(trace, "source", "") or "").splitlines()
    out = {}
    for s in trace.plan.sites:
        if s.kind in ("assign", "return"):
            whole = s.text.count(";") == 1 and s.text.rstrip().endswith(";") or "=" not in s.text and s.kind == "assign"
            out[s.id] = s.text if whole or not 0 < s.line <= len(lines) else _statement(s, lines)
    return out


def _statement(site, lines: list[str]) -> str:
    """`site`'s statement read from the user's lines from its own on (see ``statements``); its text if none is."""
    root = re.escape(re.split(r"[.\[]", site.name)[0])
    head = re.compile(r"\breturn\b" if site.kind == "return" else
                      r"(?:\b[\w\[\]]+\s+)?(?<![\w.])" + root + r"(?:[.\[][\w.\[\]]*)?\s*[-+*/]?=(?!=)")
    text = ""
    for line in lines[site.line - 1:site.line + 15]:
        text += " " + re.sub(r"//.*", "", line)
        depth, ends = 0, []
        for i, ch in enumerate(text):
            depth += (ch in "([") - (ch in ")]")
            if ch == ";" and depth == 0:
                ends.append(i)
        start = 0
        for end in ends:
            m = head.search(text, start, end)
            if m is not None:
                return " ".join(text[m.start():end + 1].split())
            start = end + 1
    return site.text


def _returns(trace, texts: dict[int, str]) -> dict[str, list[tuple[int, str]]]:
    """helper -> the (line, returned expression) of each of its return statements."""
    out: dict[str, list[tuple[int, str]]] = {}
    for s in trace.plan.sites:
        m = re.match(r"\s*return\s+(?P<value>.*?)\s*;?\s*$", texts[s.id]) if s.kind == "return" else None
        if m is not None and s.function not in (None, "main"):
            out.setdefault(s.function, []).append((s.line, m.group("value")))
    return out


#: an assignment's left-hand side: ``[T] target op=`` (``q.l =``, ``vec3 v =``, ``s.a[1] +=``)
LEFT_SIDE = re.compile(r"\s*(?:[\w\[\]]+\s+)?(?P<target>[A-Za-z_][\w.\[\]]*)\s*(?P<op>[-+*/]?)=(?!=)")
#: an assignment statement: ``[T] target op= value;``
_ASSIGNMENT = re.compile(LEFT_SIDE.pattern + r"\s*(?P<value>.*?)\s*;?\s*$")


def _plain(statement: str) -> re.Match | None:
    """``[T] target = value;`` (not ``+=``…): the statement's parts, or None."""
    m = _ASSIGNMENT.match(statement)
    return m if m is not None and not m.group("op") else None


def _written(text: str | None, name: str, line: int, helper: dict, returns: dict, source: str) -> int:
    """The line that writes `name`'s value after `line` (its assignment's statement `text` there): `line`, or where
    a helper it is copied from writes it — the returned member's last assignment (``return s;`` for ``q.l``:
    ``s.l = …``), else the return's line."""
    m = _plain(text) if text is not None else None
    call = re.fullmatch(r"(?P<helper>\w+)\s*\(.*\)", m.group("value")) if m is not None else None
    if call is None and text is not None:
        return _written_out(source, text, name, line, helper)
    if call is None or len(returns.get(call.group("helper"), ())) != 1 or not writes(text, name):
        return line
    f, (at, value) = call.group("helper"), returns[call.group("helper")][0]
    rest = name[len(m.group("target")):] if name.startswith(m.group("target")) else None
    if rest is not None and VARIABLE.fullmatch(value):
        return helper.get((f, value + rest), at)
    return at


def _written_out(source: str, statement: str, name: str, line: int, helper: dict) -> int:
    """Where ``helper(a, b, name);`` writes `name` through an ``out`` or ``inout`` parameter: the helper's last
    assignment of that parameter; else `line`."""
    call = re.fullmatch(r"\s*(?P<helper>\w+)\s*\((?P<args>.*)\)\s*;?\s*", statement)
    if call is None:
        return line
    head = re.search(rf"\b\w+\s+{call.group('helper')}\s*\((?P<params>[^)]*)\)\s*\{{", source or "")
    args = [a.strip() for a in call.group("args").split(",")]
    params = [p.split() for p in head.group("params").split(",")] if head else []
    for arg, param in zip(args, params):
        if arg == name and len(param) >= 2 and param[0] in ("out", "inout"):
            return helper.get((call.group("helper"), param[-1]), line)
    return line


def _right_hand_sides(trace, texts: dict[int, str]) -> set[str]:
    """The sub-expressions that are all of an assignment's right-hand side (``texture(n, uv).rgb`` in
    ``vec3 b = texture(n, uv).rgb;``): the variable is that value, and the candidate. (Any left-hand side,
    a declaration list's last one too, where ``_ASSIGNMENT`` reads one target.)"""
    out = set()
    for s in trace.plan.sites:
        if s.kind == "assign" and s.name:
            m = re.match(r"[^=]*?[\w\]]\s*=(?!=)(?P<rhs>.*?);?\s*$", texts[s.id])
            if m is not None:
                out.add("".join(m.group("rhs").split()))
    return {s.name for s in trace.plan.sites if s.kind == "expression" and "".join(s.name.split()) in out}


#: a sub-expression that negates a variable or member: ``-L``, ``(-geo.l)``
_NEGATION = re.compile(r"\(?\s*-\s*(?P<var>[A-Za-z_]\w*(?:\.\w+|\[\d+\])*)\s*\)?")
COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)


def _read_as_is(trace, inside: dict[str, int]) -> set[str]:
    """The sub-expressions that negate a variable the shader also reads as it is (``reflect(-L, N)`` beside
    ``dot(N, L)``): no candidates — the variable is the step, flipped or not, and its negation where the copy
    flips it back would stand in for it. A variable read only negated (``dot(N, -d)`` wherever it is used) keeps
    its negation as a candidate."""
    source = COMMENT.sub(" ", getattr(getattr(trace, "trace", trace), "source", "") or "")
    out = set()
    for text in inside:
        m = _NEGATION.fullmatch(text)
        if m is None or not source:
            continue
        var = re.escape(m.group("var"))
        for use in re.finditer(rf"(?<![\w.]){var}(?!\w)(?!\s*[-+*/]?=(?!=))", source):
            before = source[:use.start()].rstrip()
            ahead = before[:-1].rstrip()
            if not (before.endswith("-") and (ahead[-1:] in tuple("(,=?:+-*/<>!&|{;") or ahead.endswith("return"))):
                out.add(text)
                break
    return out


def _whole(site, text: str) -> bool:
    """Whether an assignment (its statement `text`) gives its variable a whole value (``v = …``, ``v += …``), not
    one component or member of it (``v.x = …``): only then is the value after its line a candidate of its own."""
    m = _ASSIGNMENT.match(text)
    return m is not None and m.group("target") == site.name


def writes(statement: str, path: str) -> bool:
    """Whether a statement may change the variable or member `path`: an assignment to it, to a part of it
    (``q.l.x = …``) or to all that holds it (``q = …``), not to a sibling member (``q.r = …`` leaves ``q.l``);
    any other statement (a call with an ``out`` argument, ``i++``) may."""
    m = _ASSIGNMENT.match(statement)
    if m is None:
        return True
    target = m.group("target")
    return target == path or path.startswith((target + ".", target + "[")) or \
        target.startswith((path + ".", path + "["))


def _colour_line(trace, texts: dict[int, str], name: str, line: int) -> int:
    """The line that writes a vec4's rgb: `line` (its last assignment), or where that only writes its alpha
    (``frag_color.a = 1.0;`` after ``frag_color.rgb = diff + spc;``), the last line of `main` before it that
    writes a colour component — an alpha written apart leaves the colour where it was written (`texts`:
    ``statements``)."""
    sites = [s for s in trace.plan.sites if s.kind == "assign" and s.name == name and s.function in ("main", None)]
    if not any(s.line == line and _alpha_only(texts[s.id], name) for s in sites):
        return line
    return max((s.line for s in sites if s.line < line and not _alpha_only(texts[s.id], name)), default=line)


def _alpha_only(statement: str, name: str) -> bool:
    """Whether a statement writes only the alpha of vec4 `name` (``name.a = …``, ``name.w = …``)."""
    m = _ASSIGNMENT.match(statement)
    return m is not None and re.fullmatch(rf"{re.escape(name)}\.(?:a|w|q)", m.group("target")) is not None


def _sibling(site, text: str) -> bool:
    """Whether an assignment site records a struct's member that its statement (`text`) does not write: the trace
    records every member of ``q`` after ``q.r = …``, so ``q.l``'s line is the last that writes ``q.l``."""
    return ("." in site.name or "[" in site.name) and not writes(text, site.name)


def _calls(trace) -> dict[str, list[int]]:
    """helper -> the line of `main` each of its calls returns to, in order, at the trace's longest run."""
    trace = getattr(trace, "trace", trace)      # a pair's per-vertex view holds its trace
    if not any(s.kind == "return" for s in trace.plan.sites):
        return {}
    row = int(trace.log.counts.argmax())
    steps = trace.steps(*trace.pixels[row])
    out: dict[str, list[int]] = {}
    for i, step in enumerate(steps):
        if step.kind == "return" and step.site.function not in (None, "main"):
            after = next((s.line for s in steps[i + 1:] if s.site.function in (None, "main")), step.line)
            out.setdefault(step.site.function, []).append(after)
    return out


#: a value by where it is (``Trace.frame``): ``s.n``, ``result@16``, ``lambert()#2``, ``lambert:l#1``
_WHERE = re.compile(r"(?:(?P<function>\w+):)?(?:(?P<returned>\w+)\(\)|(?P<var>\w+)[\w.\[\]]*?)"
                    r"(?:@\d+)?(?:#\d+)?")


def declared(info, name: str) -> bool:
    """Whether a name in the spellings of ``candidates`` names something the shader declares (a --map's
    step: ``s.n``, ``result@16``, ``lambert()#2``, ``lambert:l#1``)."""
    m = _WHERE.fullmatch(name)
    if m is None:
        return False
    function, returned, var = m.group("function", "returned", "var")
    if returned:
        return info.function(returned) is not None
    return any(v.name == var and (function is None or v.function == function) for v in info.variables)


def recorded(trace, name: str) -> bool:
    """Whether a trace records `name` (a variable, ``s.n``, ``lambert()#2``, ``result@16``…)."""
    return bool(trace.site_ids(name)[0])


class Frames:
    """Each candidate's values per probe scene and run, read from the traces once."""

    def __init__(self, traces: dict):
        self.traces = traces
        self._cache: dict = {}

    @functools.cached_property
    def copies(self) -> dict[str, str]:
        """The traced shader's plain copies (``copies``), read once."""
        return copies(next(iter(self.traces.values())))

    @functools.cached_property
    def terms(self) -> dict[str, str]:
        """The traced shader's accumulations (``terms``), read once."""
        return terms(next(iter(self.traces.values())))

    def home(self, name: str, lines: dict, worked: dict) -> str:
        """What `name` is a plain copy of, as far as copies of its width go (``frag_color = c;``: `c`): the value
        is computed there, so a wrong one is that line's slip, not the copy's."""
        while self.copies.get(name) in lines and width(self, self.copies[name], worked) == width(self, name, worked):
            name = self.copies[name]
        return name

    def get(self, name: str, probe: str, hit: int | None):
        key = (name, probe, hit)
        if key not in self._cache:
            self._cache[key] = self.traces[probe].frame(name, hit)
        return self._cache[key]


def agrees(frames: Frames, name: str, step: str, worked: dict, where_computed: bool = False) -> bool:
    """Whether `name`'s values agree with the paper's `step` within its budget in every probe and run: wherever
    the paper runs the step, or (`where_computed`) only where the copy computed the value, somewhere at least
    (a sub-expression in a ternary's arm, a value an early return skips: a correct copy leaves out what cannot
    matter)."""
    computed = False
    for probe, steps in worked.items():
        runs = steps.runs(step)
        for k, want in enumerate(runs):
            values, assigned, gtype = frames.get(name, probe, k + 1 if len(runs) > 1 else None)
            if gtype is None and where_computed:
                continue
            if gtype is None or values.shape[-1] != want.value.components:
                return False
            computed = computed or bool(assigned.any())
            reached = np.where(assigned, 1 if want.reached is None else want.reached, 0).astype(np.int8) \
                if where_computed else want.reached
            if not judge(values, assigned, want.value, reached).passed:
                return False
    return computed or not where_computed


def agreeing(frames: Frames, ranked: list[str], step: str, worked: dict, output: bool = False) -> str | None:
    """The first of `ranked` that agrees with the paper's `step` wherever the paper runs it, else (not the
    output, which is judged wherever the paper's runs) the first that agrees where it is computed; a plain copy
    (``vec3 bumped = c;``) gives way to what it copies where that agrees too: the value is computed there, and the
    copy may be where a slip left out the next step. So does an accumulation (``col += d;``) to the term it adds
    where that agrees too: what it held before added nothing (``vec3 col = vec3(0.0);``), the step is the term,
    and the accumulation is the sum the term is part of."""
    def agree(n: str, where_computed: bool) -> bool:
        return agrees(frames, n, step, worked, where_computed)

    for where_computed in ((False,) if output else (False, True)):
        found = next((n for n in ranked if agree(n, where_computed)), None)
        if found is not None:
            copied = frames.copies
            while found in copied and copied[found] in ranked and agree(copied[found], where_computed):
                found = copied[found]
            term = frames.terms.get(found)
            return term if term in ranked and agree(term, where_computed) else found
    return None


def terms(trace) -> dict[str, str]:
    """main's accumulations: the value after ``x += e;`` or ``x *= e;`` (``x@31``; ``x`` at its last line) -> the
    term `e` it adds (or multiplies by), as its sub-expression is spelled."""
    texts = statements(trace)
    sites = [s for s in getattr(trace, "trace", trace).plan.sites if s.kind == "assign" and s.name
             and s.function in (None, "main") and not _sibling(s, texts[s.id])]
    last = {s.name: max(t.line for t in sites if t.name == s.name) for s in sites}
    out = {}
    for s in sites:
        m = _ASSIGNMENT.match(texts[s.id])
        if m is not None and m.group("target") == s.name and m.group("op") in ("+", "*"):
            out[s.name if s.line == last[s.name] else f"{s.name}@{s.line}"] = m.group("value")
    return out


def sum_start(trace, name: str, line: int) -> int | None:
    """Where the sum that `name` holds after `line` starts, where it is built up over lines (``vec3 c = vec3(0.0);
    c += d; c += s;``, `line` a ``+=``): the line of the last plain assignment of it before; else None."""
    texts = statements(trace)
    sites = [s for s in getattr(trace, "trace", trace).plan.sites if s.kind == "assign" and s.name == name
             and s.function in (None, "main") and _whole(s, texts[s.id])]
    if not any(s.line == line and _ASSIGNMENT.match(texts[s.id]).group("op") == "+" for s in sites):
        return None
    return max((s.line for s in sites if s.line < line and _plain(texts[s.id]) is not None), default=None)


def copies(trace) -> dict[str, str]:
    """main's plain copies: a variable assigned once, as another variable or member is (``vec3 bumped = c;``) ->
    that one."""
    out, assigned = {}, {}
    texts = statements(trace)
    for s in getattr(trace, "trace", trace).plan.sites:
        if s.kind != "assign" or s.function not in (None, "main") or not s.name or _sibling(s, texts[s.id]):
            continue
        assigned[s.name] = assigned.get(s.name, 0) + 1
        m = _plain(texts[s.id])
        if m is not None and m.group("target") == s.name and VARIABLE.fullmatch(m.group("value")):
            out[s.name] = m.group("value")
    return {n: v for n, v in out.items() if assigned[n] == 1}


def width(frames: Frames, name: str, worked: dict) -> int | None:
    """How many components a variable has where it is assigned (None: nowhere)."""
    for probe in worked:
        values, _, gtype = frames.get(name, probe, None)
        if gtype is not None:
            return values.shape[-1]
    return None


