"""Which of a student's inputs is which paper input, by what each does: moved one at a time, confirmed by values.

Names and permutations cannot tell nine ``vec3`` uniforms apart; their effects can. The student's
shader is traced once in a base scene (each input given a distinct value, taken from a paper input
of its type and storage), then once more per input with only that input perturbed: the values that
respond are that input's signature. The paper is worked the same way, without GL. A paper step whose
inputs are known and whose operands respond to inputs the student's value also responds to proposes
the missing inputs; the proposal stands where the paper, worked from the student's own base values,
then equals that value. Each proposal is a paper evaluation, so no permutation is ever enumerated:
nine inputs of one type cost nine traces and a few dozen paper evaluations.

    found = assignments(Inspector(), student, "blinn_phong", probe, own, theirs, fixed, free_paper,
                        free_student, scene_of)
    found.assignments[0]       # {'u_light_position': 'l', 'u_light_color': 'c', …}
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from ..compare import paper as papers
from ..compare.paper.registry import Inputs
from ..errors import CompileError
from ..instrument.expressions import subexpressions
from ..scene.spec import SceneSpec, resolve
from .names import similarity
from .targets import ProbeScene, bundled_stages
from .values import Frames, agrees, candidates

#: the signatures' frame, at most SIZE × SIZE pixels (a probe's ramps kept, at fewer pixels)
SIZE = 8
#: the partial assignments followed at once (each differs in at least one input)
BEAM = 12
#: the most student inputs tried by value for a step's one new input when no signature proposes any
FALLBACK = 16
#: the most sub-expressions watched (beyond them, variables only)
SPANS = 256
#: the most ways one student value may propose for a step's new inputs (3 of one type: 6)
BIJECTIONS = 6
#: the assignments handed on for the full check in every probe scene (the best, and those tied with it)
HANDED_ON = 6


@dataclass
class Found:
    """What behaviour settled.

    Attributes:
        assignments: paper input -> student input, the best first, then those that explain as many steps.
        ambiguities: sentences, each with the --map that would settle it: inputs no probe tells apart.
        signatures: each student value -> the student inputs it responds to (for reports and tests).
    """

    assignments: list[dict]
    ambiguities: list[str] = field(default_factory=list)
    signatures: dict[str, set[str]] = field(default_factory=dict)


def group(entry: tuple) -> tuple[str, str]:
    """An interface entry's (type, storage): what an input may stand for (a struct member is a uniform too)."""
    return entry[0], entry[2]


def searchable(entry: tuple) -> bool:
    """Whether an input is matched by its effect: a scalar, vector or matrix (not a sampler or a whole array)."""
    return "sampler" not in entry[0] and "[" not in entry[0]


def _variant(value: np.ndarray, i: int, reuse: int) -> np.ndarray:
    """The `i`-th student input's copy of a paper value (its `reuse`-th, where there are more student inputs
    than paper ones): distinct for each by a little, unlike along each component, so that values tell them
    apart and no direction is made parallel to another."""
    v = np.asarray(value)
    if v.dtype.kind == "b":
        return v
    if v.dtype.kind in "iu":
        return v + i
    spread = 1.0 + np.arange(v.size).reshape(v.shape)
    return v.astype(np.float64) * (1.0 + 0.1 * reuse) + 0.003 * i * spread


def _nudged(value: np.ndarray | None, components: int, kind: str) -> np.ndarray:
    """A perturbed copy of a value, moved unlike along each component (so a direction turns, a point moves off
    any line it was on); None: a value the shader gave it itself, unknown: a fixed one."""
    if value is None:
        return np.full(components, 0.61)
    v = np.asarray(value)
    if kind == "bool":
        return ~v.astype(bool)
    if kind in ("int", "uint"):
        return v + 1
    spread = 1.0 + 0.5 * np.arange(v.size).reshape(v.shape)
    return v.astype(np.float64) + (0.25 * np.abs(v) + 0.125) * spread


def _listed(v: np.ndarray) -> list:
    return np.asarray(v).ravel().tolist()


def _paper_scene(against: str, probe: ProbeScene):
    return resolve(bundled_stages(against).fragment.info, probe.spec)


def _student_spec(against: str, probe: ProbeScene, sources: dict[str, tuple[str, int]]) -> SceneSpec:
    """Each student input `s` given paper input `p`'s value in `probe` (``sources[s]``: (p, its reuse)), a
    variant per input."""
    pscene = _paper_scene(against, probe)
    out = SceneSpec({}, {}, {}, {s: probe.spec.textures[p] for s, (p, _) in sources.items()
                                 if p in probe.spec.textures}, probe.spec.size)
    for i, (s, (p, reuse)) in enumerate(sources.items()):
        b = pscene.bindings.get(p)
        if b is not None and b.how == "composed":       # swept component by component: as the probe gives it
            for given, table in ((probe.spec.vary, out.vary), (probe.spec.vary_y, out.vary_y),
                                 (probe.spec.set, out.set)):
                table.update({s + k[len(p):]: v for k, v in given.items() if k.startswith(p + ".")})
            continue
        if b is None or b.value is None:
            continue
        if b.how == "held":
            out.set[s] = _listed(_variant(b.value, i, reuse))
        elif b.ends is not None:
            table = out.vary if b.how == "vary-x" else out.vary_y
            table[s] = (_listed(_variant(b.ends[0], i, reuse)), _listed(_variant(b.ends[1], i, reuse)))
        elif b.how == "default":
            out.set[s] = _listed(_variant(b.value, i, reuse))
    return out


def _perturbed(spec: SceneSpec, scene, path: str) -> SceneSpec | None:
    """`spec` with one input's value moved (None: it cannot be, e.g. a vector put together from components)."""
    b = scene.bindings.get(path)
    if b is None or b.how == "composed" or b.part_of is not None:
        return None
    out = SceneSpec(dict(spec.set), dict(spec.vary), dict(spec.vary_y), dict(spec.textures), spec.size)
    kind, n = b.gtype.kind, b.gtype.components
    if b.ends is not None:
        table = out.vary if b.how == "vary-x" else out.vary_y
        table[path] = (_listed(_nudged(b.ends[0], n, kind)), _listed(_nudged(b.ends[1], n, kind)))
    else:
        out.set[path] = _listed(_nudged(b.value, n, kind))
    return out


def _changed(a: np.ndarray, b: np.ndarray) -> bool:
    if a.shape != b.shape:
        return True
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    return not bool(np.all(same))


def student_signatures(inspector, student, spec: SceneSpec, inputs: list[str], names: list[str] | None = None):
    """The student's base trace, and for each of its values the inputs it responds to.

    Args:
        inspector: where to trace.
        student: the student's shader.
        spec: the base scene (its own names, fixed-function fields included).
        inputs: the inputs to perturb, one traced frame each.
        names: the values to watch (None: every value ``candidates`` finds in the base trace, and a vec4's rgb).

    Returns:
        (the base trace, value -> the set of inputs it responds to).
    """
    try:
        spans = tuple(e.span for e in subexpressions(student.info))
    except RecursionError:          # an expression too deep to walk (thousands of terms): its variables only
        spans = ()
    spans = spans if len(spans) <= SPANS else ()

    def traced(sp: SceneSpec):
        return inspector.trace(student, set=sp.set, vary=sp.vary, vary_y=sp.vary_y, textures=sp.textures,
                               size=sp.size, expressions=spans)
    try:            # sub-expressions too: a step computed inline (`a * d + x * c * d`) has a value of its own
        base = traced(spec)
    except CompileError:
        spans = ()
        base = traced(spec)
    watched = list(names if names is not None else candidates(base))
    if names is None:       # a vec4's rgb too: a colour kept in a vec4 (GLSL 1.x style) is a vec3 step
        vec4s = {s.name for s in base.plan.sites if s.kind == "assign" and s.type == "vec4"}
        watched += [f"{n}.rgb" for n in watched if n in vec4s]
    before = {n: base.frame(n)[0] for n in watched}
    scene = base.scene
    deps: dict[str, set[str]] = {n: set() for n in watched}
    for s in inputs:
        moved = _perturbed(spec, scene, s)
        if moved is None:
            continue
        after = traced(moved)
        for n in watched:
            if _changed(before[n], after.frame(n)[0]):
                deps[n].add(s)
    return base, deps


def paper_signatures(against: str, base: Inputs, inputs: list[str]) -> dict[str, set[str]]:
    """For each paper step (all its runs together), the paper inputs it responds to, worked without GL."""
    paper = papers.paper_of(against)
    before = paper.evaluate(base)
    deps: dict[str, set[str]] = {t: set() for t in before.steps}
    for p in inputs:
        if p not in base.arrays:
            continue
        arrays = dict(base.arrays)
        arr = base.arrays[p]
        arrays[p] = arr + 0.25 * np.abs(arr) + 0.125
        after = paper.evaluate(Inputs(arrays, base.textures, base.size, base.approx))
        for t, runs in before.steps.items():
            if any(_changed(r.value.value, q.value.value) for r, q in zip(runs, after.steps[t])):
                deps[t].add(p)
    return deps


_PAPER_SIDE: dict = {}


def _paper_side(against: str, probe: ProbeScene, own: dict) -> tuple[Inputs, dict[str, set[str]], dict[str, int]]:
    """The paper's inputs in the signatures' scene, its steps' signatures and their widths: the same for every
    student (a class is graded against one paper), so worked once per paper and scene in a process."""
    key = (against, probe.name, probe.spec.size)
    if key not in _PAPER_SIDE:
        pbase = Inputs.of_scene(_paper_scene(against, probe))
        widths = {t: runs[-1].value.components for t, runs in papers.paper_of(against).evaluate(pbase).steps.items()}
        _PAPER_SIDE[key] = (pbase, paper_signatures(against, pbase, [p for p in own if searchable(own[p])]), widths)
    return _PAPER_SIDE[key]


def assignments(inspector, student, against: str, probe: ProbeScene, own: dict, theirs: dict,
                fixed: dict[str, str], free_paper: list[str], free_student: list[str], scene_of) -> Found:
    """The student's inputs for the paper's unmatched ones, by their effect.

    Args:
        inspector: where to trace.
        student: the student's fragment shader.
        against: the bundled shader whose paper applies.
        probe: the scene the signatures are taken in (the default one).
        own, theirs: the paper's and the student's inputs, name -> (type, line, storage) (``interface``).
        fixed: paper -> student inputs already matched (given, by name).
        free_paper, free_student: the unmatched ones.
        scene_of: the student's base spec (its own names) -> the spec to trace (a GLSL 1.x shader's
            fixed-function fields set from the probe).

    Returns:
        The Found: candidate assignments of `free_paper` (best first) and what stays open.
    """
    probe = dataclasses.replace(probe, spec=dataclasses.replace(probe.spec, size=tuple(
        min(n, SIZE) for n in probe.spec.size)))
    fp = [p for p in free_paper if searchable(own[p])]
    fs = [s for s in free_student if searchable(theirs[s])]
    if not fp or not fs:
        return Found([{}])
    sources = {s: (p, 0) for p, s in fixed.items() if s in theirs}
    sources.update(_guesses(free_paper, free_student, own, theirs))
    spec = scene_of(_student_spec(against, probe, sources))
    watched_inputs = [s for s in theirs if searchable(theirs[s])]
    base, sdeps = student_signatures(inspector, student, spec, watched_inputs)
    frames = Frames({probe.name: base})
    student_arrays = Inputs.of_scene(base.scene, base.uniforms).arrays
    pbase, pdeps, pwidths = _paper_side(against, probe, own)
    paper = papers.paper_of(against)
    widths = {n: frames.get(n, probe.name, None)[0].shape[-1] for n in sdeps}
    cache: dict = {}

    def worked(f: dict):
        key = frozenset(f.items())
        if key not in cache:
            arrays = dict(pbase.arrays)
            for p, s in f.items():
                if s in student_arrays and p in arrays:
                    arrays[p] = student_arrays[s]
            cache[key] = paper.evaluate(Inputs(arrays, pbase.textures, pbase.size, pbase.approx))
        return cache[key]

    def matches(step: str, f: dict) -> bool:
        """Whether a student value responding to the step's inputs (under `f`), and to no other input
        `f` gives, equals the paper's step worked from the student's values."""
        image = {f[p] for p in pdeps[step] if p in f}
        given = set(f.values())
        alike = [n for n, d in sdeps.items() if widths[n] == pwidths[step] and image <= d and not (d & given) - image]
        if not alike:           # no value responds as the step would: no paper to work
            return False
        steps = worked(f)
        return any(agrees(frames, n, step, {probe.name: steps}) for n in alike)

    groups_of = {**{p: group(own[p]) for p in fp}, **{s: group(theirs[s]) for s in fs}}
    beam: list[tuple[int, dict]] = [(0, dict(fixed))]
    for step in pdeps:                              # the paper's steps, in its order
        need = pdeps[step]
        grown: list[tuple[int, dict]] = []
        for score, f in beam:
            new = [p for p in fp if p in need and p not in f]
            if not new:
                grown.append((score + matches(step, f), f))
                continue
            for option in _options(new, need, f, sdeps, widths, pwidths[step], fs, groups_of):
                g = {**f, **option}
                if matches(step, g):
                    grown.append((score + 1, g))
            grown.append((score, f))     # or none: a wrong step may match another input's value (a bug)
        beam = _best(grown)
    top = beam[0][0]
    tied = sorted((f for score, f in beam if score == top), key=lambda f: -len(f))    # the most settled first
    chosen = [_completed(f, fp, fs, own, theirs) for f in tied]
    handed = []
    for f in chosen:
        a = {p: s for p, s in f.items() if p in free_paper}
        if a not in handed:
            handed.append(a)
    open_ = _untold(chosen[0], fp, fs, own, theirs, tied)
    return Found(handed[:HANDED_ON], open_, sdeps)


def _guesses(free_paper: list[str], free_student: list[str], own: dict, theirs: dict) -> dict[str, tuple[str, int]]:
    """Whose value each unmatched student input takes in the base scene: a paper input of its type and storage,
    the likest name first (samplers too: their textures); with more student inputs than paper ones, the
    paper's are used again (a second copy, a little apart)."""
    out = {}
    for g in dict.fromkeys(group(own[p]) for p in free_paper):
        ps = [p for p in free_paper if group(own[p]) == g]
        ss = [s for s in free_student if group(theirs[s]) == g]
        for reuse in range(0, len(ss), len(ps)):
            left = ss[reuse:reuse + len(ps)]
            pairs = sorted(((-similarity(p, s), i, p, s) for i, s in enumerate(left) for p in ps))
            used_p, used_s = set(), set()
            for _, _, p, s in pairs:
                if p not in used_p and s not in used_s:
                    out[s] = (p, reuse // len(ps))
                    used_p.add(p)
                    used_s.add(s)
    return out


def _options(new, need, f, sdeps, widths, width, fs, groups_of):
    """Ways to give `step`'s new inputs a student input: from the student's values whose signature holds the
    step's known inputs and, beyond them, inputs of the new ones' types (else, for one new input, each unused
    input of its type)."""
    used = set(f.values())
    known = {f[p] for p in need if p in f}
    want = Counter(groups_of[p] for p in new)
    seen, out = [], []
    for n, d in sdeps.items():
        extra = d - known
        if widths[n] != width or not known <= d or extra & used or not extra <= set(fs):
            continue
        if Counter(groups_of[s] for s in extra) != want or extra in seen:
            continue
        seen.append(extra)
        out += _bijections(new, sorted(extra), groups_of)
    if out or len(new) > 1:
        return out
    (p,) = new          # one new input and no signature for it (a clamp held it still): each of its type
    return [{p: s} for s in fs if s not in used and groups_of[s] == groups_of[p]][:FALLBACK]


def _bijections(new: list[str], extra: list[str], groups_of: dict) -> list[dict]:
    """The ways to give `new` the inputs `extra`, type for type; none where more than BIJECTIONS (a value that
    responds to many inputs of one type does not tell them apart: other steps, or the names, do)."""
    count = 1
    for g, k in Counter(groups_of[p] for p in new).items():
        count *= math.factorial(k)
    if count > BIJECTIONS:
        return []
    return [dict(zip(new, perm)) for perm in itertools.permutations(extra)
            if all(groups_of[p] == groups_of[s] for p, s in zip(new, perm))]


def _best(states: list[tuple[int, dict]]) -> list[tuple[int, dict]]:
    """The BEAM best partial assignments, the most steps explained first (ties kept in the order found)."""
    out, seen = [], set()
    for score, f in sorted(states, key=lambda t: -t[0]):
        key = frozenset(f.items())
        if key not in seen:
            seen.add(key)
            out.append((score, f))
    return out[:BEAM]


def _completed(f: dict, fp, fs, own, theirs) -> dict:
    """`f` with each paper input no value settled given a spare student input of its type: the likest name."""
    out, used = dict(f), set(f.values())
    for p in fp:
        if p in out:
            continue
        spare = sorted((s for s in fs if s not in used and group(theirs[s]) == group(own[p])),
                       key=lambda s: -similarity(p, s))
        if spare:
            out[p] = spare[0]
            used.add(spare[0])
    return out


def _untold(chosen: dict, fp, fs, own, theirs, tied: list[dict]) -> list[str]:
    """Sentences for the paper inputs that no value settled, in any of the best assignments, and that had more
    than one student input to be."""
    out = []
    used = set(tied[0].values())
    for p in fp:
        if any(p in f for f in tied) or p not in chosen:
            continue
        spare = [s for s in fs if s not in used and group(theirs[s]) == group(own[p])]
        if len(spare) > 1:
            out.append(f"{p} could be any of {', '.join(spare)}: no probe scene tells them apart, and {chosen[p]} "
                       f"is taken; settle it with --map {p}=STUDENT.")
    return out
