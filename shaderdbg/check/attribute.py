"""Every paper step a student's variable: the one no variable agrees with is the one that computes it.

``correspond`` finds a step's variable by its values (or its name); a step whose value is off
because an earlier step is off agrees with nothing. After the check, each step still without a
variable is attributed, in the paper's order, to:

* the diagnosis' variable, for the first failing step ("diagnosis");
* the variable of the step's width whose assignments read the student's variables of the
  paper step's own operands, where those are known ("operands"): the operands are what the
  bundled shader's statement for the step reads (its paper is written from it, step for
  step, in the same names), e.g. ``n_dot_l = max(dot(normal, light_dir), 0.0)`` reads
  `normal` and `light_dir`, so the student's ``NdotL = max(dot(N, L), 0.0)`` is it when `N`
  and `L` are theirs; of several, the one that reads nothing else, then the most alike name;
* else the one variable of its width, computed from no later step's value, that runs between the
  variables of the paper's steps before and after it ("position"; a value runs where the line
  that writes it runs: ``c`` after ``c = a; c += d;`` at the ``+=``, ``c@7`` at line 7).

The constant that a variable assigned on several lines starts from (``vec3 c = vec3(0.0);`` before
``c += d;``) is no step's value: where a term is left out, the sum that starts there is wrong.

A variable already another step's is never attributed again, and no attribution is "value".
"""

from __future__ import annotations

import re

import numpy as np

from ..pipeline.shader import Shader
from .correspond import Correspondence, Match, _width, agrees, candidates
from .values import VARIABLE as _PATH
from .values import COMMENT, LEFT_SIDE, passed_in, writes
from .names import similarity
from .order import run_order

_IDENTIFIER = re.compile(r"[A-Za-z_]\w*")
#: a helper's value per call, as ``values.candidates`` spells it: ``lambert:l#2``, ``lambert()#2``
_HELPER_VALUE = re.compile(r"(?P<function>\w+):(?P<path>[A-Za-z_][\w.\[\]]*)#\d+|(?P<returns>\w+)\(\)#\d+")


def reads(sh: Shader, name: str) -> set[str]:
    """The identifiers the statements that assign `name` in `sh` read."""
    return _identifiers(_texts(sh, name)) - {name}


def operands(own: Shader, step: str, known: set[str]) -> set[str]:
    """The paper's inputs and steps that the bundled shader's statement for `step` reads."""
    return reads(own, step) & known


def attribute(corr: Correspondence, student: Shader, own: Shader, diagnosis=None,
              stage: str = "fragment") -> list[Match]:
    """Give each step of `stage` without a variable the student's variable that computes it (see above).

    Args:
        corr: the correspondence (its traces still held); its step Matches are updated in place.
        student, own: the student's shader of that stage and the bundled one.
        diagnosis: the check's ``Diagnosis`` (its step and variable), or None.

    Returns:
        The Matches given a variable here, in the paper's order.
    """
    view = corr.of_stage(stage)
    if not view.traces:
        return []
    trace = next(iter(view.traces.values()))
    every = candidates(trace)        # sub-expressions and vec4s' rgb too: a diagnosis may name one
    passed = passed_in(trace)        # a helper's parameter holds its caller's value: no step's home
    lines = {n: line for n, line in every.items() if _IDENTIFIER.fullmatch(n)}
    names = set(lines) | {m.student for m in corr.inputs if m.student}
    names -= {v.name for v in student.info.variables       # a constant is a number, no step's value
              if v.storage == "const" or "const" in v.qualifier.split()}
    frames, worked = view.frames, next(iter(view.worked.values()))
    steps = [m for m in corr.steps if m.stage == stage]
    taken = {m.student for m in corr.rows if m.student}
    rank, order = {}, run_order(trace)
    for (n, _line), i in order.items():
        rank.setdefault(n, i)
    # a variable's value ranks where the line that writes it runs: a sum built up over lines, where its last does
    rank |= {n: order[n.split("@")[0], line] for n, line in every.items() if (n.split("@")[0], line) in order}
    # a constant a variable assigned on several lines starts from (``vec3 c = vec3(0.0);``) is no step's value
    starts = {n for n in every if "@" in n and _PATH.fullmatch(n)
              and not _identifiers(_texts(student, n)) & names - {_root(n)}}
    changed = []

    def give(m: Match, name: str, how: str) -> None:
        m.student, m.line, m.how, m.score = name, every.get(name, m.line), how, similarity(m.paper, name)
        taken.add(name)
        changed.append(m)

    for i, m in enumerate(steps):
        if m.student is not None or corr.inlined(m.paper, stage):
            continue
        width = worked.runs(m.paper)[-1].value.components
        free = [n for n in every if n not in taken and not n.endswith(".rgb") and n not in passed
                and n not in starts and _width(frames, n, view.worked) == width
                and _may_hold(frames, n, m.paper, view.worked)]
        said = diagnosis.student if diagnosis is not None and diagnosis.step == m.paper and diagnosis.student in \
            every and diagnosis.student not in taken and _reads_operands(m.paper, corr, student, own,
                                                                         diagnosis.student) else None
        found = _by_readers(m.paper, corr, student, own, free, stage) or said   # what the next steps read first
        if found is not None:
            give(m, found, "diagnosis" if found == said else "operands")
            continue
        in_place = _in_place_of(m.paper, corr, student, own, width, stage)
        if in_place is not None:     # a reader reads another step's variable in this one's place
            give(m, in_place[0], "operands")
            m.line = in_place[1]
            continue
        found = _by_operands(m.paper, corr, student, own, free, names, stage)
        if found is not None:
            give(m, found, "operands")
            continue
        later = {n.student for n in steps[i + 1:] if n.student} - {None}
        found = _by_position(steps, i, [n for n in free if not any(_reads(_texts(student, n), o) for o in later - {n})],
                             rank)
        if found is not None:
            give(m, found, "position")
    return changed


def _may_hold(frames, name: str, step: str, worked: dict) -> bool:
    """Whether `name` may hold the paper's `step`: a comparison (a bool) holds a yes or a no, so it is the home
    only of a step that is 0 or 1 wherever the paper runs it (a cutoff), never of a ramp or a cosine."""
    gtype = next((g for g in (frames.get(name, p, None)[2] for p in worked) if g is not None), None)
    if gtype is None or gtype.kind != "bool":
        return True
    return all(np.isin(r.value.value, (0.0, 1.0)).all() for steps in worked.values() for r in steps.runs(step))


def _by_operands(step: str, corr: Correspondence, student: Shader, own: Shader, free: list[str],
                 names: set[str], stage: str = "fragment") -> str | None:
    """The free variable (or sub-expression) that computes the paper's step from the student's names for its
    operands (a variable's name among the identifiers its assignments read, a sub-expression's text in theirs):
    the one that reads every operand's and no other step's value besides them; else, since a slip may drop or
    swap an operand (``u_ambient`` alone for ``u_ambient * u_diffuse_color``), the one that reads most of them and
    no other step's value besides them — a later step reads values that are not this step's operands (``c`` after
    ``c = ka; c += nl * kd;`` reads both the ambient's operands, and N·L: it is the sum, ``c@1`` the ambient)."""
    need, theirs = _operand_names(step, corr, student, own)
    if not theirs:
        return None
    want = set(theirs.values())
    texts = {n: _texts(student, n) for n in free}
    count = {n: sum(_reads(texts[n], w) for w in want) for n in free}
    others = {m.student for m in corr.steps if m.student and m.stage == stage and m.paper not in need}
    rest = {n: _without(texts[n], want) for n in free}
    # a value that reads every operand and also another step's (not an operand's) is a later step: a sum
    mixed = {o for o in others if _root(o) not in {_root(w) for w in want}}     # an operand's earlier value aside
    full = [n for n in free if count[n] == len(want) and not any(_reads(rest[n], o) for o in mixed - {n})] \
        if len(theirs) == len(need) else []
    if full:
        # the one that reads no other variable of the student's first, then a variable before a sub-expression,
        # the most alike name, the first
        own = {n: _identifiers(_texts(student, n, calls=False)) for n in full}     # a helper's own names aside
        return min(full, key=lambda n: (len(own[n] & names - want - {n}), not _PATH.fullmatch(n),
                                        -similarity(step, n), full.index(n)))
    inputs = {m.student for m in corr.inputs if m.student}
    copies = _input_copies(student, free, inputs)     # an operand copied as it is computes nothing of the step
    fits = [n for n in free if count[n] and n not in copies and not any(_reads(rest[n], o) for o in others - {n})]
    # the most operands read, then a variable before a sub-expression of its statement (the slip is in the
    # statement: a sub-expression that leaves out the slipped operand agrees better, but the student's next step
    # reads the variable), then the one that reads fewest other variables (an input read instead of an operand is
    # the slip: ``spec * light * kd``, not its ``spec * light``), the most alike name (a variable's), the first (the
    # outermost)
    return min(fits, key=lambda n: (-count[n], not _PATH.fullmatch(n),
                                    len(_identifiers(rest[n]) & names - inputs - {n}),
                                    -similarity(step, n) if _PATH.fullmatch(n) else 0, fits.index(n)), default=None)


def _by_readers(step: str, corr: Correspondence, student: Shader, own: Shader, free: list[str],
                stage: str = "fragment") -> str | None:
    """The one free variable that the student's statements for the step's readers (the paper's steps whose
    operands include it, placed) read besides their other operands' values, and that reads one of the step's own
    operands outside another step's value (else any: it may read them through a copy or a helper's parameter): the
    student's N·L reads `L` where `L` is the light's position normalized — `L` is the light direction, slipped, not
    a like value computed for another step; a sum's partial value that reads the material only inside the diffuse
    term (``c += d * kd;``) is not the ambient term."""
    known = {m.paper for m in corr.rows}
    theirs = _operand_names(step, corr, student, own)[1]
    mine = _mine(corr, student)
    terms = {v for p, v in mine.items() if p not in theirs and not _PATH.fullmatch(v)}
    own_reads = {n: _without(_texts(student, n), terms) for n in free if _PATH.fullmatch(n)}
    fed = [n for n, texts in own_reads.items() if not theirs or any(_reads(texts, w) for w in theirs.values())]
    read = set()
    for m in corr.steps:
        uses = operands(own, m.paper, known)
        if m.stage != stage or not m.student or step not in uses:
            continue
        others = {mine[o] for o in uses - {step} if o in mine}
        texts = [_right_side(t) for t in _texts(student, m.student, calls=False)]     # what it reads
        hits = [n for n in fed if n not in others and _reads(texts, n)] or \
            [n for n in own_reads if n not in others and _reads(texts, n)     # fed through a copy, a parameter
             and _identifiers(own_reads[n]) - {_root(n)}]     # not a sum going on, only adding another's term
        if len(hits) == 1:
            read.add(hits[0])
    return read.pop() if len(read) == 1 else None


def _in_place_of(step: str, corr: Correspondence, student: Shader, own: Shader, width: int,
                 stage: str = "fragment") -> tuple[str, int] | None:
    """Where the step's one reader (placed) reads, besides its other operands' values, exactly one other step's
    variable of the step's width that is none of its operands: the student used that value in the step's place
    (the spot's cosine ``dot(axis, L)`` with the light direction for the ray from the light), so the step is that
    variable, slipped at the reader's line — or, where that is the step's own operand (the bump normal for the
    normal), with the step's operation left out where the operand is written. Returns (variable, line), or None."""
    view = corr.of_stage(stage)
    known = {m.paper for m in corr.rows}
    mine = _mine(corr, student)
    readers = [m for m in corr.steps if m.stage == stage and m.student and step in operands(own, m.paper, known)]
    if len(readers) != 1 or readers[0].line is None:
        return None
    reader = readers[0]
    uses = operands(own, reader.paper, known)
    others = {mine[o] for o in uses - {step} if o in mine}
    texts = _texts(student, reader.student, calls=False)
    placed = {m.student: m for m in corr.steps if m.stage == stage and m.student and m.paper not in uses
              and m is not reader and _PATH.fullmatch(m.student)}
    hits = [n for n in placed if n not in others and _reads(texts, n) and _width(view.frames, n, view.worked) == width]
    if len(hits) != 1:
        return None
    # the step's own operand, read as it is: the step's operation left out, where that value is written
    skipped = placed[hits[0]].paper in operands(own, step, known)
    return hits[0], placed[hits[0]].line if skipped else reader.line


def _input_copies(student: Shader, names, inputs: set[str]) -> set[str]:
    """The variables (and members) whose every assignment copies an input as it is (``light.position = lightPos;``):
    the input under another name."""
    out = set()
    for n in names:
        texts = _texts(student, n, calls=False) if _PATH.fullmatch(n) else []
        values = [_COPY.fullmatch(t) for t in texts]
        if values and all(v is not None and v.group("value") in inputs for v in values):
            out.add(n)
    return out


def _mine(corr: Correspondence, student: Shader) -> dict[str, str]:
    """paper name -> the student's, as the student's checked source spells it (a GLSL 1.x built-in translated)."""
    core = student.legacy.core_path if student.legacy is not None else str
    return {m.paper: core(m.student) for m in corr.rows if m.student}


def _operand_names(step: str, corr: Correspondence, student: Shader, own: Shader) -> tuple[set[str], dict[str, str]]:
    """The paper step's operands (the bundled shader's statement for it reads them), and the student's names for
    those the correspondence knows (paper -> student)."""
    mine = _mine(corr, student)
    need = operands(own, step, {m.paper for m in corr.rows})
    return need, {p: mine[p] for p in need if p in mine}


def _reads_operands(step: str, corr: Correspondence, student: Shader, own: Shader, name: str) -> bool:
    """Whether `name` reads the student's value of one of the step's operands at least, where any is known: a
    diagnosis that names a value computed from none of them (a zero that is "a weighted sum with weights 0")
    names another step's value, not this one's slip."""
    want = set(_operand_names(step, corr, student, own)[1].values())
    return not want or any(_reads(_texts(student, name), w) for w in want)


def _without(texts: list[str], operands: set[str]) -> list[str]:
    """The statements with the operands that are sub-expressions cut out: what they read besides them."""
    cut = [o for o in operands if not _IDENTIFIER.fullmatch(o)]
    if not cut:
        return texts
    pattern = re.compile("|".join(r"\s*".join(map(re.escape, o.split())) for o in sorted(cut, key=len, reverse=True)))
    return [pattern.sub(" ", t) for t in texts]


def _texts(sh: Shader, name: str, calls: bool = True) -> list[str]:
    """What computes `name`: the statements that write a variable or member (``geo.l``; ``result@16``: only that
    line's; a member of a struct a helper returns, ``q.r`` of ``Vectors q = vec9();``, the helper's statements
    that write it, in the caller's names: ``q.r = reflect(q.n, -q.l);``), or its own text (a sub-expression), and
    the bodies of the shader's functions they call (a call reads what its function reads; not with `calls`
    False)."""
    data = sh.info.source.encode()
    m = _PATH.fullmatch(name)
    value = _HELPER_VALUE.fullmatch(name)
    if value is not None and value.group("returns"):        # a helper's return value: its return statements
        f = sh.info.function(value.group("returns"))
        texts = re.findall(r"\breturn\b[^;]*;", data[f.body[0]:f.body[1]].decode(errors="replace")) if f else []
    elif value is not None or m is not None:
        function = value.group("function") if value is not None else None
        path = value.group("path") if value is not None else name.split("@")[0]
        line, root = (None if value is not None else m.group("line")), re.split(r"[.\[]", path)[0]
        kept = ("local", "out", "global") if function is None else ("local", "param")
        texts = [said for var in sh.info.named(root) if var.storage in kept
                 and (function is None or var.function == function)
                 for site in var.assignments if site.kind != "entry" and (line is None or site.line == int(line))
                 for text in [data[site.start:site.end].decode(errors="replace")] if writes(text, path)
                 for said in _as_called(sh, var.function, text)]
        texts = [t for text in texts for t in _returned(sh, text, root, path) or [text]]
    else:
        texts = [name]
    if not calls:
        return texts
    bodies = {f.name: f.body for f in sh.info.functions if f.name != "main"}
    called: set[str] = set()
    todo = list(texts)
    while todo:
        for callee in set(_IDENTIFIER.findall(todo.pop())) & set(bodies) - called:
            called.add(callee)
            start, end = bodies[callee]
            todo.append(data[start:end].decode(errors="replace"))
            texts.append(todo[-1])
    return texts


def _as_called(sh: Shader, function: str | None, statement: str) -> list[str]:
    """A helper's statement, and where the helper is called once, the same with its parameters replaced by the
    call's arguments (``normalize(s.position - s.target)`` of ``coneFactor(spot, p)``: ``spot.position``…): it
    reads what the caller passes."""
    f = sh.info.function(function) if function not in (None, "main") else None
    if f is None or not f.params:
        return [statement]
    source = COMMENT.sub(" ", sh.info.source)
    calls = [c for c in re.finditer(rf"(?<![\w.]){re.escape(f.name)}\s*\(", source)
             if not re.search(r"[\w\]]\s+$", source[:c.start()])]       # not its definition or prototype
    if len(calls) != 1:
        return [statement]
    depth, args, start = 0, [], calls[0].end()
    for i in range(start, len(source)):
        depth += (source[i] == "(") - (source[i] == ")")
        if depth < 0 or source[i] == "," and depth == 0:
            args.append(source[start:i].strip())
            start = i + 1
        if depth < 0:
            break
    if len(args) != len(f.params):
        return [statement]
    names = {p.name: a if _PATH.fullmatch(a) else f"({a})" for p, a in zip(f.params, args)}
    renamed = re.sub(r"(?<![\w.])([A-Za-z_]\w*)(?!\w)", lambda w: names.get(w.group(1), w.group(1)), statement)
    return [statement] if renamed == statement else [statement, renamed]


#: a plain copy: ``[T] target = name;``
_COPY = re.compile(r"\s*(?:[\w\[\]]+\s+)?[A-Za-z_][\w.\[\]]*\s*=\s*(?P<value>[A-Za-z_][\w.\[\]]*)\s*;?\s*")


def _right_side(statement: str) -> str:
    """A statement without its left-hand side (``vec3 c =``, ``s.l +=``): what it reads."""
    m = LEFT_SIDE.match(statement)
    return statement if m is None else statement[m.end():]


def _returned(sh: Shader, statement: str, root: str, path: str) -> list[str]:
    """Where `statement` is ``[T] root = helper();`` and the helper returns one local struct (``return s;``): the
    helper's statements that write `path`'s member of it, the local renamed `root`; else none."""
    m = re.fullmatch(r"\s*(?:\w+\s+)?(?P<root>\w+)\s*=\s*(?P<helper>\w+)\s*\(\s*\)\s*;?\s*", statement)
    f = sh.info.function(m.group("helper")) if m is not None and m.group("root") == root and path != root else None
    if f is None:
        return []
    data = sh.info.source.encode()
    body = data[f.body[0]:f.body[1]].decode(errors="replace")
    returns = re.findall(r"\breturn\s+(\w+)\s*;", body)
    if len(returns) != 1 or len(re.findall(r"\breturn\b", body)) != 1:
        return []
    local, member = returns[0], path[len(root):]
    out = [data[site.start:site.end].decode(errors="replace") for var in sh.info.named(local) if var.function == f.name
           for site in var.assignments if site.kind != "entry"]
    return [re.sub(rf"(?<![\w.]){local}(?=[.\[])", root, t) for t in out if writes(t, local + member)]


def _identifiers(texts: list[str]) -> set[str]:
    return {w for t in texts for w in _IDENTIFIER.findall(t)}


def _reads(texts: list[str], operand: str) -> bool:
    """Whether the statements read `operand`: a name as an identifier, a member (``q.l``, not ``q.lambert``) as
    its path, a sub-expression as its text."""
    if _IDENTIFIER.fullmatch(operand):
        return operand in _identifiers(texts)
    if _PATH.fullmatch(operand):
        path = re.compile(rf"(?<![\w.]){re.escape(operand.split('@')[0])}(?!\w)")
        return any(path.search(t) for t in texts)
    squeeze = "".join(operand.split())
    return any(squeeze in "".join(t.split()) and "".join(t.split()) != squeeze for t in texts)


def _root(name: str) -> str:
    return name.split("@")[0].split(".")[0]


def _by_position(steps: list[Match], i: int, free: list[str], rank: dict) -> str | None:
    """The one free variable that runs after the previous placed step's variable and before the next's (of those
    computed from no later step's value: ``c`` after ``c += d;`` is the sum that the later diffuse term ``d`` is
    part of)."""
    before = [rank[m.student] for m in steps[:i] if m.student in rank]
    after = [rank[m.student] for m in steps[i + 1:] if m.student in rank]
    lo, hi = (max(before) if before else -1), (min(after) if after else 1 << 30)
    between = [n for n in free if n in rank and lo < rank[n] < hi]
    return between[0] if len(between) == 1 else None


def untangle(corr: Correspondence, student: Shader, own: Shader, stage: str = "fragment") -> list[tuple[str, str]]:
    """Swap two steps' variables where the other one also holds the first step's value and the swap makes more of
    the student's statements read the student's values of their steps' operands: a flipped `dir_to_surface` is
    the paper's `light_dir` to the bit, but the student's N·L reads `L`, and the spot's dot product the flipped
    one, so `L` is the light direction and the flipped direction the slip. Returns the swaps (paper step pairs).
    """
    view = corr.of_stage(stage)
    if not view.traces:
        return []
    steps = [m for m in corr.steps if m.stage == stage and m.student is not None]
    known = {m.paper for m in corr.rows}
    needs = {m.paper: operands(own, m.paper, known) for m in steps}
    swaps = []
    for a in steps:
        for b in steps:
            if a is b or a.how not in ("value", "name") or not agrees(view.frames, b.student, a.paper, view.worked):
                continue
            before = _consistency(corr, student, steps, needs)
            a.student, b.student, a.line, b.line = b.student, a.student, b.line, a.line
            if _consistency(corr, student, steps, needs) > before:
                swaps.append((a.paper, b.paper))
                a.how, b.how = "value", "operands"
            else:
                a.student, b.student, a.line, b.line = b.student, a.student, b.line, a.line
    return swaps


def widen(corr: Correspondence, student: Shader, own: Shader, stage: str = "fragment") -> list[str]:
    """Move a step found inside an expression to the variable its statement assigns, where that variable is no
    step's, has the step's width, reads no other step's value besides the expression (``vec3 s = X * kd;``: the
    slip multiplies the step's value by an input) and the move makes more of the student's statements read the
    student's values of their steps' operands: the student's sum reads `s`, not `X`, so `s` is the specular term,
    slipped, and `X` only the part of it the slip left right. Returns the steps moved."""
    view = corr.of_stage(stage)
    if not view.traces:
        return []
    every = candidates(next(iter(view.traces.values())))
    steps = [m for m in corr.steps if m.stage == stage and m.student is not None]
    known = {m.paper for m in corr.rows}
    needs = {m.paper: operands(own, m.paper, known) for m in steps}
    inputs = {m.student for m in corr.inputs if m.student}
    moved = []
    for m in [m for m in steps if m.how == "expression"]:
        placed = {n.student for n in steps} - inputs - {m.student}
        width = _width(view.frames, m.student, view.worked)
        homes = [v for v in every if _PATH.fullmatch(v) and v not in placed and v != m.student
                 and _reads(_texts(student, v, calls=False), m.student)]
        if len(homes) != 1 or _width(view.frames, homes[0], view.worked) != width or \
                _identifiers(_without(_texts(student, homes[0], calls=False), {m.student})) & placed:
            continue
        before, was = _consistency(corr, student, steps, needs), (m.student, m.line, m.how)
        m.student, m.line, m.how = homes[0], every[homes[0]], "operands"
        if _consistency(corr, student, steps, needs) > before:
            moved.append(m.paper)
        else:
            m.student, m.line, m.how = was
    return moved


def _consistency(corr: Correspondence, student: Shader, steps: list[Match], needs: dict[str, set[str]]) -> int:
    """How many of the placed steps' operands their student statements read, under the present correspondence."""
    mine = _mine(corr, student)
    return sum(_reads(_texts(student, m.student), mine[o]) for m in steps for o in needs[m.paper] if o in mine)


def normalized_in_place(corr: Correspondence, stage: str, worked: dict) -> list[str]:
    """A step's variable normalized in place (``l = u_light_direction; l = normalize(l);``, ``l *= inversesqrt(dot(l,
    l));``) that is wrong given its operands (`worked`: probe -> the paper worked from the student's operands) where
    its last line normalizes the value before it exactly: the slip is in the direction, so the step's line is that
    earlier line. Returns the steps moved."""
    view = corr.of_stage(stage)
    if not view.traces:
        return []
    every = candidates(next(iter(view.traces.values())))
    moved = []
    for m in [m for m in corr.steps if m.stage == stage and m.student and _IDENTIFIER.fullmatch(m.student)]:
        earlier = [line for n, line in every.items() if n.startswith(m.student + "@") and line < (m.line or 0)]
        if not earlier or agrees(view.frames, m.student, m.paper, worked):
            continue
        before = f"{m.student}@{max(earlier)}"
        if all(_normalizes(view.frames, m.student, before, probe) for probe in worked):
            m.line = max(earlier)
            moved.append(m.paper)
    return moved


def _normalizes(frames, name: str, before: str, probe: str) -> bool:
    """Whether `name`'s vectors are `before`'s normalized wherever both are assigned (and somewhere they are)."""
    values, assigned, gtype = frames.get(name, probe, None)
    prior, there, ptype = frames.get(before, probe, None)
    if gtype is None or ptype is None or values.shape[-1] < 2 or values.shape != prior.shape:
        return False
    both = assigned & there
    length = np.linalg.norm(prior[both].astype(np.float64), axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = prior[both] / length
    return bool(both.any()) and bool(np.allclose(values[both], unit, rtol=1e-5, atol=1e-6))
