"""Which of a student's names is which paper input and step: as given, by name, or by what each does.

The paper of a bundled shader names its inputs and steps; a student's shader names its own.
Inputs and uniforms (a struct's members, an array's elements each one of them) are matched first:
as given (``--map``), then by name (``names.similarity``, the same type), then by their effect
(``behaviour``: each moved alone in one traced frame, confirmed by the paper worked from the
student's values). A step's value is the one the trace records (``values.candidates``: variables,
struct members, one line's assignment, a helper's values per call, sub-expressions) that agrees with
the paper's within the step's budget in every probe scene, else a variable with the step's name.

    corr = correspond(Inspector(), load("my_diffuse.frag"), "diffuse", probe_scenes("diffuse"))
    corr.student_of("u_light_direction")       # 'lightDir'
"""

from __future__ import annotations

import itertools
from collections import Counter
import re
from dataclasses import dataclass, field

from ..compare import paper as papers
from ..compare.paper.registry import Inputs
from ..errors import CompileError, UnknownVariable, UsageError
from ..instrument.expressions import Expression, subexpressions
from ..instrument.plan import leaf_paths
from ..pipeline.shader import Shader
from ..scene.spec import SceneSpec, resolve
from . import behaviour, legacy_inputs
from .inline import EXPRESSION, expression_at, expressions_of, tier
from .legacy_inputs import Route
from .names import NAME_MATCH, names_say, rename, similarity, swap_text, translate
from .targets import ProbeScene, bundled_stages, paper_outputs
from .values import Frames, agreeing, agrees, candidates, declared, passed_in
from .values import width as _width

#: the most assignments of samplers, whole arrays or a GLSL 1.x shader's fixed-function fields tried (beyond
#: it, the rest is left to --map); other inputs are found by their effect, with no limit
MAX_ASSIGNMENTS = 120


@dataclass
class Match:
    """One paper input or step and the student's name for it.

    Attributes:
        paper: the paper's name; kind: "input" or "step".
        student: the student's name (None: nothing found).
        line: the student's line (its declaration for an input, its last assignment for a step).
        how: "given" (--map), "name", "value" (behaviour), "legacy" (a GLSL 1.x shader's fixed-function
            field for the input), "expression" (a step inside a statement), after a failing check "diagnosis",
            "operands" or "position" (a step no variable agrees with: ``attribute``), or "none".
        score: the names' likeness (``names.similarity``).
        stage: "fragment", or a pair's "vertex" (``pairs``): a step's stage, an input's where the student declares it.
        note: how the paper's value reaches the student's (a legacy field's conversion), if not as it is.
    """

    paper: str
    kind: str
    student: str | None = None
    line: int | None = None
    how: str = "none"
    score: float = 0.0
    stage: str = "fragment"
    note: str | None = None

    def clear(self) -> None:
        """No variable: the step is looked for again."""
        self.student, self.line, self.how, self.score = None, None, "none", 0.0


@dataclass
class Correspondence:
    """The student's names for a paper's inputs and steps, and what was left open.

    Attributes:
        against: whose paper.
        inputs, steps: one Match per paper input and step, in the paper's order.
        ambiguities: sentences, each with the --map that would settle it.
        traces: probe name -> the whole-frame trace of the student's shader under the chosen inputs.
        worked: probe name -> the paper worked from the same inputs.
        routes: paper input -> the fixed-function fields a GLSL 1.x shader reads it from.
        neutral: the fixed-function colours held at 1 (no paper input gives them; they multiply); ``held``
            says so in sentences.
    """

    against: str
    inputs: list[Match]
    steps: list[Match]
    ambiguities: list[str] = field(default_factory=list)
    traces: dict = field(default_factory=dict, repr=False)
    worked: dict = field(default_factory=dict, repr=False)
    # keywords only: a subclass's own fields come after these positionally (``pairs.PairCorrespondence``)
    routes: dict = field(default_factory=dict, kw_only=True)
    neutral: list[str] = field(default_factory=list, kw_only=True)
    _frames: object = field(default=None, init=False, repr=False, compare=False)

    @property
    def frames(self) -> "Frames":
        """The traces' values, each read once for all who ask (the diagnosis, the attribution, the rate)."""
        if self._frames is None or self._frames.traces is not self.traces:
            self._frames = Frames(self.traces)
        return self._frames

    @property
    def held(self) -> list[str]:
        return [f"{p} is held at (1, 1, 1, 1): the paper has no input for it, and it multiplies" for p in self.neutral]

    @property
    def rows(self) -> list[Match]:
        return self.inputs + self.steps

    def student_of(self, paper: str) -> str | None:
        return next((m.student for m in self.rows if m.paper == paper), None)

    def step(self, paper: str, stage: str = "fragment") -> Match | None:
        return next((m for m in self.steps if m.paper == paper and m.stage == stage), None)

    def of_stage(self, stage: str) -> "Correspondence":
        """The correspondence of one stage's steps, with that stage's traces (a fragment shader has one)."""
        return self

    def geometry(self, probe: ProbeScene) -> dict:
        """A probe scene's mesh keywords, in the student's names."""
        return probe.geometry()

    def inlined(self, step: str, stage: str = "fragment") -> bool:
        """Whether a step no variable holds is computed inside an expression: the output agrees with the paper."""
        return bool(self.steps) and self.steps[-1].how in ("value", "given")

    def forget(self) -> None:
        """Drop the traces and the paper, once checked (a report, or a worker's reply, is light)."""
        self.traces, self.worked, self._frames = {}, {}, None

    def spec(self, spec: SceneSpec) -> SceneSpec:
        """A probe scene (written in the paper's names) in the student's names; an input without a
        student counterpart is left out; a GLSL 1.x shader's fixed-function fields get their routed inputs."""
        names = {m.paper: m.student for m in self.inputs if m.student and m.paper not in self.routes}
        return legacy_inputs.apply(spec, translate(spec, names), self.routes, self.neutral)

    def worked_in(self, spec: SceneSpec, given: Inputs) -> papers.Steps:
        """The paper in a scene written in its names (``spec``), from what the student's shader was given
        there in its own (`given`: its samplers' texels, inputs the scene left to the shader)."""
        names = {m.paper: m.student for m in self.inputs if m.student and m.paper not in self.routes}
        return _work(self.against, ProbeScene("asked", "", spec), {"arrays": given.arrays,
                                                                    "textures": given.textures}, names)

    def back(self, spec: SceneSpec) -> SceneSpec:
        """A scene in the student's names in the paper's (the inverse of ``spec``): a GLSL 1.x shader's
        fixed-function fields read back as the paper's inputs."""
        names = {m.student: m.paper for m in self.inputs if m.student and m.paper not in self.routes}
        return legacy_inputs.unapply(spec, translate(spec, names), self.routes)


def interface(sh: Shader) -> dict[str, tuple[str, int, str]]:
    """A shader's inputs and uniforms (samplers too): path -> (type, line, storage), in declaration order; a
    struct, an interface block or an array of a size written as a number is its members and elements, each
    an input of its own (``light.position``, ``fs_in.normal``, ``u[2]``); a GLSL 1.x shader's translated
    built-ins are not its own (``legacy_inputs`` has them)."""
    own = sh.legacy.names if sh.legacy is not None else {}
    out = {}
    for v in sh.info.variables:
        if v.storage not in ("in", "uniform") or v.name in own:
            continue
        if (v.type in sh.info.structs or v.array) and all(d.isdigit() for d in v.array) and "sampler" not in v.type:
            out.update({path: (t.name, v.line, v.storage) for path, t in leaf_paths(sh.info, v)})
        else:
            out[v.name] = (v.full_type, v.line, v.storage)
    return out


def correspond(inspector, student: Shader, against: str, probes: list[ProbeScene],
               given: tuple[tuple[str, str], ...] = ()) -> Correspondence:
    """Match a student's fragment shader to `against`'s paper.

    Args:
        inspector: where to trace.
        student: the student's fragment shader (loaded).
        against: the bundled shader whose paper applies.
        probes: its probe scenes (in the paper's names).
        given: (paper, student) pairs that override (``--map``).

    Returns:
        The Correspondence, with the traces and the paper of the chosen inputs.

    Raises:
        UsageError: a --map naming something the paper or the shader does not have.
    """
    own = interface(bundled_stages(against).fragment)
    theirs = interface(student)
    step_names = list(_work(against, probes[0], {}, None).steps)
    outputs = _outputs(against, student)
    given_inputs, given_steps = _given(given, own, theirs, step_names, student, against)
    inputs = {p: Match(p, "input") for p in own}
    routes: dict[str, Route] = {}
    for p, s in given_inputs.items():
        if isinstance(s, Route):
            routes[p] = s
            inputs[p] = Match(p, "input", s.label, legacy_inputs.line_of(student, s), "given", 0.0, note=s.note)
        else:
            inputs[p] = Match(p, "input", s, theirs[s][1], "given", similarity(p, s))
    _by_name(inputs, own, theirs)
    if student.legacy is not None:
        for p, r in legacy_inputs.by_role([p for p, m in inputs.items() if m.student is None], own,
                                          student).items():
            routes[p] = r
            inputs[p] = Match(p, "input", r.label, legacy_inputs.line_of(student, r), "legacy",
                              similarity(p, r.label), note=r.note)
    free_paper = [p for p, m in inputs.items() if m.student is None]
    taken = {m.student for m in inputs.values() if m.student}
    free_student = [s for s in theirs if s not in taken]
    if student.legacy is not None:
        tries, count = legacy_inputs.assignments(free_paper, own, {s: theirs[s] for s in free_student}, student,
                                                 {x for r in routes.values() for x in r.paths}, MAX_ASSIGNMENTS)
        ambiguities = []
        if count > MAX_ASSIGNMENTS:     # too many to try with the fixed-function fields: own inputs by effect
            tries, ambiguities = _by_effect(inspector, student, against, probes[0], inputs, routes, own, theirs,
                                            free_paper, free_student)
    else:
        tries, ambiguities = _by_effect(inspector, student, against, probes[0], inputs, routes, own, theirs,
                                        free_paper, free_student)
    def tried(assignment: dict):
        routed = {**routes, **{p: r for p, r in assignment.items() if isinstance(r, Route)}}
        traces, worked = _run(inspector, student, against, probes, names_of(assignment, inputs, routes), routed)
        steps = _match_steps(step_names, traces, worked, given_steps, outputs)
        likeness = sum(similarity(p, getattr(s, "label", s)) for p, s in assignment.items())
        return (sum(m.how in ("value", "given") for m in steps), likeness), (steps, traces, worked)
    chosen, (steps, traces, worked), rivals = best_of(tries, tried)
    structs = {s: v.type for s in theirs for v in student.info.named(s.split(".")[0]) if "." in s}
    named = names_say(chosen, {p: t[0] for p, t in own.items()}, structs) if not given_inputs else None
    if named is not None:       # a swap the names contradict: their mapping, judged
        ambiguities.append(swap_text(chosen, named))
        chosen, (steps, traces, worked) = named, tried(named)[1]
    inside = [e for e in given_steps.values() if isinstance(e, Expression)]
    if inside or _homeless(steps, traces, worked, student):
        # steps with no variable of their own: one more draw per probe scene records sub-expressions too
        spans = tuple(e.span for e in subexpressions(student.info)) + tuple(e.span for e in inside)
        try:
            traces, worked = _run(inspector, student, against, probes, names_of(chosen, inputs, routes), {
                **routes, **{p: r for p, r in chosen.items() if isinstance(r, Route)}}, spans)
        except CompileError:
            if inside:      # a sub-expression asked for by name that the trace cannot pass through
                raise
        else:
            steps = _match_steps(step_names, traces, worked, given_steps, outputs)
    for p, s in chosen.items():
        if isinstance(s, Route):
            routes[p] = s
            inputs[p] = Match(p, "input", s.label, legacy_inputs.line_of(student, s), "value",
                              similarity(p, s.label), note=s.note)
        else:
            inputs[p] = Match(p, "input", s, theirs[s][1], "value", similarity(p, s))
    ambiguities += _rival_text({p: getattr(s, "label", s) for p, s in chosen.items()},
                               [{p: getattr(s, "label", s) for p, s in r.items()} for r in rivals])
    return Correspondence(against, list(inputs.values()), steps, ambiguities, traces, worked, routes=routes,
                          neutral=legacy_inputs.neutral(routes, student))


def _by_effect(inspector, student: Shader, against: str, probe: ProbeScene, inputs: dict[str, Match], routes: dict,
               own: dict, theirs: dict, free_paper: list[str], free_student: list[str]) -> tuple[list[dict], list[str]]:
    """The assignments of the unmatched inputs to try: scalars, vectors and matrices by their effect
    (``behaviour``), samplers and whole arrays by type; and the sentences on what stays open."""
    rest_p = [p for p in free_paper if not behaviour.searchable(own[p])]
    rest_s = [s for s in free_student if not behaviour.searchable(theirs[s])]
    rest, ambiguities = _assignments(rest_p, rest_s, own, theirs)
    held = legacy_inputs.neutral(routes, student)
    found = behaviour.assignments(inspector, student, against, probe, own, theirs, names_of({}, inputs, routes),
                                  free_paper, free_student,
                                  lambda mine: legacy_inputs.apply(probe.spec, mine, routes, held))
    return [{**a, **b} for a in found.assignments for b in rest], ambiguities + found.ambiguities


def paper_scene(inspector, student: Shader, against: str, variable: str, given: SceneSpec) -> tuple[str, SceneSpec]:
    """A bundled shader's default scene for a student's fragment shader, through the correspondence
    (``inspect VARIABLE --shader my.frag --scene blinn_phong``).

    Args:
        inspector: where to trace.
        student: the student's fragment shader.
        against: the bundled shader whose scene (and paper) applies.
        variable: the student's variable, or a paper step (then the student's value for it).
        given: what was given on top, in the student's names (it wins); its size None: the scene's.

    Returns:
        (the student's name for `variable`, the scene in the student's names).
    """
    from .targets import probe_scenes
    corr = correspond(inspector, student, against, probe_scenes(against))
    base = bundled_stages(against).fragment.default_scene
    spec = given.merged_over(corr.spec(base))
    spec.size = given.size or base.size
    m = corr.step(variable)
    root = re.split(r"[.\[]", variable)[0]
    named = student.info.named(root) or student.legacy is not None and root.startswith("gl_")
    if not named and m is not None and m.student and tier(m.student, set()) == 0:
        variable = m.student
    return variable, spec


def best_of(tries: list[dict], tried) -> tuple[dict, object, list[dict]]:
    """The assignment that explains most: `tried(assignment)` gives (key, result), key[0] the steps it explains
    and the rest what breaks a tie. Returns (that assignment, its result, the assignments that explain as many
    steps: the ambiguity to report)."""
    best = None
    for assignment in tries:
        key, result = tried(assignment)
        if best is None or key > best[0]:
            rivals = [] if best is None or best[0][0] < key[0] else best[3] + [best[1]]
            best = (key, assignment, result, rivals)
        elif key[0] == best[0][0] and assignment:
            best[3].append(assignment)
    return best[1], best[2], best[3]


def _homeless(steps: list[Match], traces: dict, worked: dict, student: Shader) -> bool:
    """Whether a step found no variable and may live in an expression: a GLSL 1.x shader's (its colours are
    vec4s), or one of a width that more steps lack than variables are left over (a wrong step's variable is its
    home: the diagnosis says how, and no program is compiled to look further; but one spare vec3 is no home for
    three vec3 steps a copy writes as vec4s)."""
    missing = [m for m in steps if m.how == "none"]
    if not missing or student.legacy is not None:
        return bool(missing)
    frames, placed = Frames(traces), {m.student for m in steps if m.student}
    first = next(iter(worked.values()))
    trace = next(iter(traces.values()))
    mains = {s.name for s in trace.plan.sites if s.kind == "assign" and s.function in (None, "main")}
    spare = Counter(_width(frames, n, worked) for n in candidates(trace) if n not in placed and n in mains)
    lacking = Counter(first.runs(m.paper)[-1].value.components for m in missing)
    return any(n > spare[width] for width, n in lacking.items())


def names_of(assignment: dict, inputs: dict[str, Match], routes: dict) -> dict[str, str]:
    """paper -> the student's own input under an assignment (routed inputs left out)."""
    return {**{p: m.student for p, m in inputs.items() if m.student and p not in routes},
            **{p: s for p, s in assignment.items() if not isinstance(s, Route)}}


def _given(given, own, theirs, step_names, student: Shader, against: str):
    """--map pairs split into inputs and steps, each checked against the paper and the shader."""
    inputs, steps = {}, {}
    for paper, name in given:
        if paper in own:
            route = legacy_inputs.given(paper, name, own, student) if student.legacy is not None else None
            if route is not None:
                inputs[paper] = route
                continue
            if name not in theirs:
                raise UnknownVariable(name, list(theirs), f"input or uniform of {student.name} (--map {paper}=…)")
            if theirs[name][0] != own[paper][0]:
                raise UsageError(f"--map {paper}={name}: {name} is a {theirs[name][0]}, the paper's {paper} "
                                 f"a {own[paper][0]}.")
            inputs[paper] = name
        elif paper in step_names and EXPRESSION.match(name):
            steps[paper] = expression_at(student, name, paper)
        elif paper in step_names:
            known = [v.name for v in student.info.variables if v.storage in ("local", "out", "global")]
            if name not in known and not declared(student.info, name):
                raise UnknownVariable(name, known, f"variable of {student.name} (--map {paper}=…)")
            steps[paper] = name
        else:
            raise UsageError(f"--map {paper}=…: {against}'s paper has no input or step '{paper}' "
                             f"(inputs: {', '.join(own)}; steps: {', '.join(step_names)}).")
    return inputs, steps


def _by_name(inputs: dict[str, Match], own, theirs) -> None:
    """Unmatched paper inputs matched to alike names of the same type, best likeness first."""
    taken = {m.student for m in inputs.values() if m.student}
    pairs = sorted(((similarity(p, s), p, s) for p in own for s in theirs
                    if inputs[p].student is None and s not in taken and own[p][0] == theirs[s][0]),
                   key=lambda t: -t[0])
    for score, p, s in pairs:
        if score >= NAME_MATCH and inputs[p].student is None and s not in taken:
            inputs[p] = Match(p, "input", s, theirs[s][1], "name", score)
            taken.add(s)


def _assignments(free_paper, free_student, own, theirs) -> tuple[list[dict], list[str]]:
    """Every assignment of the unmatched paper inputs to unmatched student inputs of the same type and
    storage (an input with no candidate stays unmatched); too many: none tried, and a sentence saying so."""
    groups = []
    for kind in dict.fromkeys((own[p][0], own[p][2]) for p in free_paper):
        ps = [p for p in free_paper if (own[p][0], own[p][2]) == kind]
        ss = [s for s in free_student if (theirs[s][0], theirs[s][2]) == kind]
        k = min(len(ps), len(ss))
        groups.append([dict(zip(chosen_p, perm)) for chosen_p in itertools.combinations(ps, k)
                       for perm in itertools.permutations(ss, k)] or [{}])
    count = 1
    for g in groups:
        count *= len(g)
    if count > MAX_ASSIGNMENTS:
        return [{}], [f"{', '.join(free_paper)} could each be one of {', '.join(free_student)} ({count} ways, "
                      f"more than {MAX_ASSIGNMENTS} are tried): settle it with --map PAPER=STUDENT."]
    return [dict(item for g in combo for item in g.items()) for combo in itertools.product(*groups)], []


def _rival_text(chosen: dict, rivals: list[dict]) -> list[str]:
    out = []
    for rival in rivals[:3]:
        differ = sorted(p for p in chosen if rival.get(p) != chosen[p])
        if not differ:
            continue
        maps = " ".join(f"--map {p}={chosen[p]}" for p in differ)
        alt = ", ".join(f"{p} → {rival.get(p) or 'nothing'}" for p in differ)
        out.append(f"{alt} reproduces the paper as well as the mapping shown: settle it with {maps}.")
    return out


def _work(against: str, probe: ProbeScene, student_inputs: dict, names: dict | None) -> papers.Steps:
    """The paper in a probe scene: the bundled shader's own inputs there, replaced by what the student's
    shader was given under `names` (paper -> student)."""
    base = Inputs.of_scene(resolve(bundled_stages(against).fragment.info, probe.spec))
    if names:
        back = {s: p for p, s in names.items()}
        for path, arr in student_inputs.get("arrays", {}).items():
            renamed = rename(path, back)
            if renamed is not None:
                base.arrays[renamed] = arr
        for sampler, pixels in student_inputs.get("textures", {}).items():
            if sampler in back:
                base.textures[back[sampler]] = pixels
    return papers.paper_of(against).evaluate(base)


def _run(inspector, student: Shader, against: str, probes: list[ProbeScene], names: dict, routes: dict,
         expressions: tuple = ()):
    """The student's whole-frame trace and the paper, per probe scene, with inputs renamed by `names` (and
    routed to a GLSL 1.x shader's fixed-function fields by `routes`)."""
    traces, worked = {}, {}
    for probe in probes:
        spec = legacy_inputs.apply(probe.spec, translate(probe.spec, names), routes,
                                   legacy_inputs.neutral(routes, student))
        trace = inspector.trace(student, set=spec.set, vary=spec.vary, vary_y=spec.vary_y,
                                textures=spec.textures, size=spec.size, expressions=expressions)
        given = Inputs.of_scene(trace.scene, trace.uniforms)
        traces[probe.name] = trace
        worked[probe.name] = _work(against, probe, {"arrays": given.arrays, "textures": given.textures}, names)
    return traces, worked


def _outputs(against: str, student: Shader) -> dict[str, str]:
    """The paper's output step -> the student's output, where each writes one: the output is the output,
    whatever intermediate value equals the paper's (a vec4 kept before a wrong alpha is written)."""
    mine = paper_outputs(against)
    if student.legacy is not None:          # GLSL 1.x: what it writes to gl_FragColor, as the trace names it
        theirs = ["gl_FragColor"] if re.search(r"\bgl_FragColor\b", student.source) else []
    else:
        theirs = [v.name for v in student.info.variables if v.storage == "out"]
    return {mine[0]: theirs[0]} if len(mine) == len(theirs) == 1 else {}


def _match_steps(step_names: list[str], traces: dict, worked: dict, given: dict,
                 outputs: dict | None = None) -> list[Match]:
    """Each paper step's variable: given, else one with its name (judged as it is, right or wrong; an output that
    is a plain copy: what it copies), else the one that agrees (the most alike name first, then the first in
    source order) — but the student's output for the paper's (``_outputs``) where a value before it agrees and it
    does not —, else the student's output for the paper's, else one with a name alike (to be judged and fail)."""
    first = next(iter(traces.values()))
    lines, passed = candidates(first), passed_in(first)     # a helper's parameters are their arguments
    inside = expressions_of(first)
    frames = Frames(traces)
    out = []
    for step in step_names:
        if step in given:
            name = getattr(given[step], "text", given[step])
            out.append(Match(step, "step", name, lines.get(name, getattr(given[step], "line", None)), "given",
                             similarity(step, name)))
            continue
        width = next(iter(worked.values())).runs(step)[-1].value.components
        written = (outputs or {}).get(step)
        output = written in lines and _width(frames, written, worked) == width
        if step in lines and step not in passed and _width(frames, step, worked) == width:  # its own name
            home = frames.home(step, lines, worked) if step == written else step
            out.append(Match(step, "step", home, lines[home], "name", similarity(step, home)))
            continue
        order = {n: i for i, n in enumerate(lines)}
        # variables (the most alike name first), sub-expressions (outermost first), vec4s' rgb; passed parameters last
        ranked = sorted(lines, key=lambda n: (n in passed, n != step, tier(n, inside),
                                              0 if n in inside else -similarity(step, n), order[n]))
        found = agreeing(frames, ranked, step, worked, output=written is not None)
        if found is not None and output and found != written and not agrees(frames, written, step, worked):
            # a value before the output agrees, the output does not (a wrong alpha written last): the output
            out.append(Match(step, "step", written, lines[written], "name", similarity(step, written)))
            continue
        if found is not None:
            how = "expression" if found in inside else "name" if found == step else "value"
            out.append(Match(step, "step", found, lines[found], how, similarity(step, found)))
            continue
        taken = {m.student for m in out}        # another step's variable is not this one too
        if output:      # the paper's output is the copy's, right or wrong (what it copies, if a plain copy)
            home = frames.home(written, lines, worked)
            out.append(Match(step, "step", home, lines[home], "name", similarity(step, home)))
            continue
        alike = next((n for n in ranked if tier(n, inside) == 0 and similarity(step, n) >= 0.9
                      and n not in taken and n not in passed and _width(frames, n, worked) == width), None)
        out.append(Match(step, "step", alike, lines.get(alike), "name" if alike else "none",
                         similarity(step, alike) if alike else 0.0))
    return out

