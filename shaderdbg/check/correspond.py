"""Which of a student's names is which paper input and step: by name, by behaviour over the probe scenes, or as given.

The paper of a bundled shader names its inputs and steps; a student's shader names its own.
Inputs and uniforms are matched first: as given (``--map``), then by name (``names.similarity``,
the same type), then by behaviour — each assignment of the paper's remaining inputs to the
student's remaining ones of the same type is tried, and the one under which most paper steps
find a student variable with their values wins. A step's variable is the one whose values
agree with the paper's within the step's budget in every probe scene (one whole-frame trace
per probe scene gives every variable's values), else a variable with the step's name.

    corr = correspond(Inspector(), load("my_diffuse.frag"), "diffuse", probe_scenes("diffuse"))
    corr.student_of("u_light_direction")       # 'lightDir'
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from ..compare import paper as papers
from ..compare.paper.registry import Inputs
from ..compare.verdict import judge
from ..errors import UnknownVariable, UsageError
from ..pipeline.shader import Shader
from ..scene.spec import SceneSpec, resolve
from .names import NAME_MATCH, similarity
from .targets import ProbeScene, bundled_stages

#: the most assignments of inputs tried by behaviour (beyond it, the rest is left to --map)
MAX_ASSIGNMENTS = 120


@dataclass
class Match:
    """One paper input or step and the student's name for it.

    Attributes:
        paper: the paper's name; kind: "input" or "step".
        student: the student's name (None: nothing found).
        line: the student's line (its declaration for an input, its last assignment for a step).
        how: "given" (--map), "name", "value" (behaviour), or "none".
        score: the names' likeness (``names.similarity``).
        stage: "fragment", or a pair's "vertex" (``pairs``): a step's stage, an input's where the student declares it.
    """

    paper: str
    kind: str
    student: str | None = None
    line: int | None = None
    how: str = "none"
    score: float = 0.0
    stage: str = "fragment"


@dataclass
class Correspondence:
    """The student's names for a paper's inputs and steps, and what was left open.

    Attributes:
        against: whose paper.
        inputs, steps: one Match per paper input and step, in the paper's order.
        ambiguities: sentences, each with the --map that would settle it.
        traces: probe name -> the whole-frame trace of the student's shader under the chosen inputs.
        worked: probe name -> the paper worked from the same inputs.
    """

    against: str
    inputs: list[Match]
    steps: list[Match]
    ambiguities: list[str] = field(default_factory=list)
    traces: dict = field(default_factory=dict, repr=False)
    worked: dict = field(default_factory=dict, repr=False)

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
        self.traces, self.worked = {}, {}

    def spec(self, spec: SceneSpec) -> SceneSpec:
        """A probe scene (written in the paper's names) in the student's names; an input without a
        student counterpart is left out."""
        return translate(spec, {m.paper: m.student for m in self.inputs if m.student})


def translate(spec: SceneSpec, names: dict[str, str]) -> SceneSpec:
    """`spec` with each name's root (``u_lights[1].color``: ``u_lights``) renamed by `names`; others left out."""
    def moved(table: dict) -> dict:
        out = {}
        for key, value in table.items():
            root = _root(key)
            if root in names:
                out[names[root] + key[len(root):]] = value
        return out
    return SceneSpec(moved(spec.set), moved(spec.vary), moved(spec.vary_y), moved(spec.textures), spec.size)


def _root(path: str) -> str:
    for i, ch in enumerate(path):
        if ch in ".[":
            return path[:i]
    return path


def interface(sh: Shader) -> dict[str, tuple[str, int, str]]:
    """A shader's inputs and uniforms (samplers too): name -> (type, line, storage), in declaration order."""
    return {v.name: (v.full_type, v.line, v.storage) for v in sh.info.variables if v.storage in ("in", "uniform")}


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
    given_inputs, given_steps = _given(given, own, theirs, step_names, student, against)
    inputs = {p: Match(p, "input") for p in own}
    for p, s in given_inputs.items():
        inputs[p] = Match(p, "input", s, theirs[s][1], "given", similarity(p, s))
    _by_name(inputs, own, theirs)
    free_paper = [p for p, m in inputs.items() if m.student is None]
    taken = {m.student for m in inputs.values() if m.student}
    free_student = [s for s in theirs if s not in taken]
    tries, ambiguities = _assignments(free_paper, free_student, own, theirs)
    best = None
    for assignment in tries:
        names = {**{p: m.student for p, m in inputs.items() if m.student}, **assignment}
        traces, worked = _run(inspector, student, against, probes, names)
        steps = _match_steps(step_names, traces, worked, given_steps)
        score = sum(m.how in ("value", "given") for m in steps)
        likeness = sum(similarity(p, s) for p, s in assignment.items())
        key = (score, likeness)
        if best is None or key > best[0]:
            rivals = [] if best is None or best[0][0] < score else best[5] + [best[1]]
            best = (key, assignment, steps, traces, worked, rivals)
        elif key[0] == best[0][0] and assignment:
            best[5].append(assignment)
    (_, chosen, steps, traces, worked, rivals) = best
    for p, s in chosen.items():
        inputs[p] = Match(p, "input", s, theirs[s][1], "value", similarity(p, s))
    ambiguities += _rival_text(chosen, rivals)
    return Correspondence(against, list(inputs.values()), steps, ambiguities, traces, worked)


def _given(given, own, theirs, step_names, student: Shader, against: str):
    """--map pairs split into inputs and steps, each checked against the paper and the shader."""
    inputs, steps = {}, {}
    for paper, name in given:
        if paper in own:
            if name not in theirs:
                raise UnknownVariable(name, list(theirs), f"input or uniform of {student.name} (--map {paper}=…)")
            if theirs[name][0] != own[paper][0]:
                raise UsageError(f"--map {paper}={name}: {name} is a {theirs[name][0]}, the paper's {paper} "
                                 f"a {own[paper][0]}.")
            inputs[paper] = name
        elif paper in step_names:
            known = [v.name for v in student.info.variables if v.storage in ("local", "out", "global")]
            if name not in known:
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
            root = _root(path)
            if root in back:
                base.arrays[back[root] + path[len(root):]] = arr
        for sampler, pixels in student_inputs.get("textures", {}).items():
            if sampler in back:
                base.textures[back[sampler]] = pixels
    return papers.paper_of(against).evaluate(base)


def _run(inspector, student: Shader, against: str, probes: list[ProbeScene], names: dict):
    """The student's whole-frame trace and the paper, per probe scene, with inputs renamed by `names`."""
    traces, worked = {}, {}
    for probe in probes:
        spec = translate(probe.spec, names)
        trace = inspector.trace(student, set=spec.set, vary=spec.vary, vary_y=spec.vary_y,
                                textures=spec.textures, size=spec.size)
        given = Inputs.of_scene(trace.scene, trace.uniforms)
        traces[probe.name] = trace
        worked[probe.name] = _work(against, probe, {"arrays": given.arrays, "textures": given.textures}, names)
    return traces, worked


def candidates(trace) -> dict[str, int]:
    """The variables a trace assigns: name -> the line of its last assignment; `main`'s first (a helper's
    parameters and locals after them), each in source order."""
    lines: dict[str, int] = {}
    helper: set[str] = set()
    for s in trace.plan.sites:
        if s.kind == "assign" and s.name:
            lines[s.name] = max(lines.get(s.name, 0), s.line)
            if s.function not in ("main", None):
                helper.add(s.name)
    return dict(sorted(lines.items(), key=lambda kv: (kv[0] in helper, kv[1])))


class Frames:
    """Each candidate's values per probe scene and run, read from the traces once."""

    def __init__(self, traces: dict):
        self.traces = traces
        self._cache: dict = {}

    def get(self, name: str, probe: str, hit: int | None):
        key = (name, probe, hit)
        if key not in self._cache:
            self._cache[key] = self.traces[probe].frame(name, hit)
        return self._cache[key]


def agrees(frames: Frames, name: str, step: str, worked: dict) -> bool:
    """Whether `name`'s values agree with the paper's `step` within its budget in every probe and run."""
    for probe, steps in worked.items():
        runs = steps.runs(step)
        for k, want in enumerate(runs):
            values, assigned, gtype = frames.get(name, probe, k + 1 if len(runs) > 1 else None)
            if gtype is None or values.shape[-1] != want.value.components:
                return False
            if not judge(values, assigned, want.value, want.reached).passed:
                return False
    return True


def _width(frames: Frames, name: str, worked: dict) -> int | None:
    """How many components a variable has where it is assigned (None: nowhere)."""
    for probe in worked:
        values, _, gtype = frames.get(name, probe, None)
        if gtype is not None:
            return values.shape[-1]
    return None


def _match_steps(step_names: list[str], traces: dict, worked: dict, given: dict) -> list[Match]:
    """Each paper step's variable: given, else one with its name (judged as it is, right or wrong), else
    the one that agrees (the most alike name first, then the first in source order), else one with a
    name alike (to be judged and fail)."""
    first = next(iter(traces.values()))
    lines = candidates(first)
    frames = Frames(traces)
    out = []
    for step in step_names:
        if step in given:
            out.append(Match(step, "step", given[step], lines.get(given[step]), "given",
                             similarity(step, given[step])))
            continue
        width = next(iter(worked.values())).runs(step)[-1].value.components
        if step in lines and _width(frames, step, worked) == width:     # its own name: judged as it is
            out.append(Match(step, "step", step, lines[step], "name", 1.0))
            continue
        order = {n: i for i, n in enumerate(lines)}
        ranked = sorted(lines, key=lambda n: (n != step, -similarity(step, n), order[n]))
        found = next((n for n in ranked if agrees(frames, n, step, worked)), None)
        if found is not None:
            how = "name" if found == step else "value"
            out.append(Match(step, "step", found, lines[found], how, similarity(step, found)))
            continue
        alike = next((n for n in ranked if similarity(step, n) >= 0.9 and _width(frames, n, worked) == width), None)
        out.append(Match(step, "step", alike, lines.get(alike), "name" if alike else "none",
                         similarity(step, alike) if alike else 0.0))
    return out

