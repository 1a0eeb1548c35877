"""A student's vertex + fragment pair matched to a bundled pair's paper: both stages' inputs, the varyings, the steps.

The vertex stage's attributes are matched by what the mesh feeds them (``scene.mesh.semantic_of``:
a position, a normal…), its matrices by role (``scene.mesh.role_of``: model, view, projection,
normal), the other uniforms of either stage as a fragment shader's are (``correspond``: given,
by name, then by behaviour over every assignment of the same type). Each probe scene is traced
twice, once per stage: the vertex steps are matched per vertex, the fragment steps per pixel.
A varying is the student's vertex output that holds the paper's (by value), and the fragment
input of its name.

    corr = correspond_pair(Inspector(), stages_of(Target("my.frag", "gouraud", "my.vert")), "gouraud",
                           probe_scenes("gouraud"))
    corr.student_of("u_normal_matrix")      # 'normalMat'
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from ..compare import paper as papers
from ..compare.paper.registry import EITHER, RAN, Steps
from ..pipeline.shader import Shader
from ..render import tracing
from ..scene.mesh import role_of, semantic_of
from . import legacy_inputs, legacy_pairs
from .correspond import (
    Correspondence,
    Match,
    _assignments,
    _by_name,
    _given,
    _match_steps,
    _rival_text,
    best_of,
    interface,
    names_of,
)
from .names import similarity, translate
from .targets import ProbeScene, Stages, Target, bundled_stages, paper_inputs


class PerVertex:
    """A vertex-stage trace seen as a frame one row high: a vertex's values at (index, 0), as the paper's
    vertex steps are (1, N, C)."""

    def __init__(self, trace):
        self.trace, self.plan = trace, trace.plan

    def frame(self, name: str, hit: int | None = None):
        values, assigned, gtype = self.trace.frame(name, hit)
        return values[None], assigned[None], gtype


@dataclass
class PairCorrespondence(Correspondence):
    """A Correspondence of both stages: its steps carry their stage; the vertex stage's traces and paper too.

    Attributes:
        vertex_traces: probe name -> the student's vertex-stage trace (``PerVertex``).
        renamed: paper attribute -> the student's (for a probe's per-vertex lists).
    """

    vertex_traces: dict = field(default_factory=dict, repr=False)
    renamed: dict = field(default_factory=dict)
    covered: bool = False
    varyings: tuple = ()
    positions: tuple = ()
    builtin: dict = field(default_factory=dict)
    matrices: dict = field(default_factory=dict)
    unseen: tuple = ()

    def inlined(self, step: str, stage: str = "fragment") -> bool:
        """A vertex step no variable holds is inside an expression where the vertex stage's outputs agree with
        the paper: gl_Position's value (``positions``) where the fragments fall where the paper's rasterizer puts
        them (``covered``), the others where every varying agrees too; a varying never is (it is read)."""
        if stage != "vertex":
            return super().inlined(step, stage)
        if step in self.unseen:     # a GLSL 1.x stage's one model-view matrix has no world space
            return True
        if step in self.varyings or not self.covered:
            return False
        outputs = [m for m in self.steps if m.stage == "vertex" and m.paper in self.varyings]
        return step in self.positions or all(m.how in ("value", "given") for m in outputs)

    def of_stage(self, stage: str) -> Correspondence:
        if stage != "vertex":
            return self
        steps = [m for m in self.steps if m.stage == "vertex"]
        worked = {p: w.of_stage("vertex") for p, w in self.worked.items()}
        return Correspondence(self.against, self.inputs, steps, self.ambiguities, self.vertex_traces, worked)

    def spec(self, spec):
        """A probe scene in the student's names; a GLSL 1.x stage's built-in matrices worked out from the
        paper's (``legacy_pairs.scene``), its fixed-function fields routed."""
        names = {m.paper: m.student for m in self.inputs if m.student and m.paper not in self.routes
                 and m.paper not in self.builtin}
        return legacy_pairs.scene(spec, translate(spec, names), self.routes, self.neutral, self.matrices)

    def back(self, spec):
        names = {m.student: m.paper for m in self.inputs if m.student and m.paper not in self.routes
                 and m.paper not in self.builtin}
        return legacy_inputs.unapply(spec, translate(spec, names), self.routes)

    def geometry(self, probe: ProbeScene) -> dict:
        geo = probe.geometry()
        return {**geo, "vertices": {self.renamed.get(k, k): v for k, v in geo["vertices"].items()}}

    def forget(self) -> None:
        super().forget()
        self.vertex_traces = {}


def _roles(own: dict, theirs: dict, own_sh: Shader, their_sh: Shader) -> dict[str, str]:
    """Paper attribute and matrix -> the student's of the same meaning (what the mesh feeds it, its role)."""
    def meaning(sh: Shader, names) -> dict[str, tuple]:
        out = {}
        for v in sh.info.globals:
            if v.name not in names:
                continue
            if v.storage == "in":
                out[v.name] = ("attribute", semantic_of(v.name))
            elif role_of(v) is not None:
                out[v.name] = ("matrix", role_of(v))
        return out
    mine, yours = meaning(own_sh, own), meaning(their_sh, theirs)
    out = {}
    for p, what in mine.items():
        same = [s for s, w in yours.items() if w == what and w[1] is not None and theirs[s][0] == own[p][0]]
        if len(same) == 1:
            out[p] = same[0]
    return out


def correspond_pair(inspector, stages: Stages, against: str, probes: list[ProbeScene],
                    given: tuple[tuple[str, str], ...] = ()) -> PairCorrespondence:
    """Match a student's pair (both stages loaded) to the bundled pair `against`'s paper.

    Returns:
        The PairCorrespondence: inputs (attributes, matrices, uniforms of both stages), the varyings,
        the vertex steps (stage "vertex") then the fragment steps, with the chosen inputs' traces.

    Raises:
        UsageError: a --map naming something the paper or the shaders do not have.
    """
    own = bundled_stages(against)
    varyings = [v.name for v in own.fragment.info.globals if v.storage == "in"]
    mine = {**interface(own.vertex), **{k: v for k, v in interface(own.fragment).items() if k not in varyings}}
    theirs_f = {k: v for k, v in interface(stages.fragment).items() if v[2] == "uniform"}
    theirs = {**interface(stages.vertex), **theirs_f}
    worked = {p.name: papers.paper_of(against).evaluate(paper_inputs(against, p)) for p in probes}
    first = next(iter(worked.values()))
    v_steps, f_steps = list(first.vertex.steps), list(first.steps)
    v_given = tuple((p, s) for p, s in given if p in v_steps and p not in mine)
    f_given = tuple((p, s) for p, s in given if (p, s) not in v_given)
    given_routes, f_given = legacy_pairs.given(f_given, mine, stages)
    both = dataclasses.replace(stages.fragment, name=f"{stages.vertex.name} + {stages.fragment.name}")
    given_inputs, given_f = _given(f_given, mine, theirs, f_steps, both, against)
    given_v = _given(v_given, {}, {}, v_steps, stages.vertex, against)[1] if v_given else {}
    inputs = {p: Match(p, "input") for p in mine}
    for p, s in given_inputs.items():
        inputs[p] = Match(p, "input", s, theirs[s][1], "given", similarity(p, s))
    roles = _roles(mine, theirs, own.vertex, stages.vertex)
    for p, s in roles.items():
        if inputs[p].student is None and s not in given_inputs.values():
            inputs[p] = Match(p, "input", s, theirs[s][1], "role", similarity(p, s))
    builtin, matrices = legacy_pairs.builtins(mine, own.vertex, stages)
    inputs.update({p: m for p, m in builtin.items() if inputs[p].student is None})
    _by_name(inputs, mine, theirs)
    free = [p for p, m in inputs.items() if m.student is None and p not in given_routes]
    routes = {**given_routes, **legacy_pairs.routes(free, mine, stages)}
    for p, r in routes.items():
        sh = stages.vertex if legacy_pairs.stage_of(r, stages) == "vertex" else stages.fragment
        inputs[p] = Match(p, "input", r.label, legacy_inputs.line_of(sh, r), "given" if p in given_routes else
                          "legacy", similarity(p, r.label), note=r.note)
    neutral = [f for sh in (stages.vertex, stages.fragment) if sh.legacy is not None
               for f in legacy_inputs.neutral(routes, sh)]
    fixed = set(builtin) | set(routes)
    free_paper = [p for p, m in inputs.items() if m.student is None]
    taken = {m.student for m in inputs.values() if m.student}
    tries, ambiguities = _assignments(free_paper, [s for s in theirs if s not in taken], mine, theirs)
    renamed = {p: s for p, s in roles.items() if mine[p][2] == "in"}
    def tried(assignment: dict):
        names = names_of(assignment, inputs, fixed)
        traces, vtraces = _run(inspector, stages, probes, names, renamed,
                               lambda paper, spec: legacy_pairs.scene(paper, spec, routes, neutral, matrices))
        carried = legacy_pairs.varyings(varyings, worked, vtraces) if stages.vertex.legacy is not None else {}
        vs = _match_steps(v_steps, vtraces, {p: w.vertex for p, w in worked.items()}, {**carried, **given_v})
        fs = _match_steps(f_steps, traces, worked, given_f)
        if stages.vertex.legacy is not None:
            legacy_pairs.points(vs, vtraces, {p: w.vertex for p, w in worked.items()})
        for m in vs:
            m.stage = "vertex"
        key = (sum(m.how in ("value", "given") for m in vs + fs),
               -_output_error(traces, worked, fs[-1].paper, fs[-1].student or _output(stages.fragment)),
               sum(similarity(p, s) for p, s in assignment.items()))
        return key, (vs, fs, traces, vtraces, carried)
    chosen, (vs, fs, traces, vtraces, carried), rivals = best_of(tries, tried)
    for p, s in chosen.items():
        inputs[p] = Match(p, "input", s, theirs[s][1], "value", similarity(p, s))
    in_vertex, theirs_v = interface(own.vertex), {**interface(stages.vertex), **legacy_inputs.fields(stages.vertex)}
    for m in inputs.values():       # where the student's is declared (its line's stage), else the paper's
        m.stage = "vertex" if (m.student in theirs_v if m.student else m.paper in in_vertex) else "fragment"
        if m.paper in routes:
            m.stage = legacy_pairs.stage_of(routes[m.paper], stages)
    rows = list(inputs.values()) + legacy_pairs.carried(_varyings(varyings, vs, stages), vs, carried)
    return PairCorrespondence(against, rows, vs + fs, ambiguities + _rival_text(chosen, rivals), traces, worked,
                              vtraces, renamed, covered(traces, worked), tuple(varyings),
                              positions(against, probes[0]), builtin, matrices,
                              legacy_pairs.unseen(against, probes[0], matrices, first) if builtin else (),
                              routes=routes, neutral=neutral)


def student_pair(target: Target, stages: Stages, renderer) -> bool:
    """Whether a target is a student's pair (a copy of either stage; GLSL 1.x or core), matched here (its traces need
    storage buffers: on softpipe a pair keeps the bundled names)."""
    copied = target.vert is not None or target.shader != target.name
    return copied and stages.vertex is not None and tracing.has_storage(renderer)


def _output(sh: Shader) -> str | None:
    name = next((v.name for v in sh.info.globals if v.storage == "out"), None)
    return sh.legacy.names.get(name, name) if sh.legacy is not None else name


def _output_error(traces: dict, worked: dict, step: str, name: str | None) -> float:
    """How far the student's output is from the paper's, on average over the pixels both cover: what breaks a
    tie between assignments under which as many steps agree (the inputs that the output alone tells apart)."""
    total, count = 0.0, 0
    for probe, trace in traces.items():
        values, assigned, gtype = trace.frame(name, None) if name else (None, None, None)
        want = worked[probe].runs(step)[-1]
        if gtype is None or values.shape[-1] != want.value.components:
            return np.inf
        both = assigned & (want.reached == RAN if want.reached is not None else True)
        diff = np.abs(values[both] - want.value.expected(values.shape)[both])
        total, count = total + float(np.nansum(diff)), count + diff.size
    return total / count if count else np.inf


def _varyings(varyings: list[str], vertex_steps: list[Match], stages: Stages) -> list[Match]:
    """Each paper varying: the student's vertex output that holds its value, when the fragment stage reads
    it (by that name, as GL links them); else a fragment input of a name alike."""
    outs = {v.name for v in stages.vertex.info.globals if v.storage == "out"}
    ins = {v.name: v.line for v in stages.fragment.info.globals if v.storage == "in"}
    found = {m.paper: m for m in vertex_steps if m.how in ("value", "given", "name")}
    out = []
    for p in varyings:
        m = found.get(p)
        if m is not None and m.student in outs and m.student in ins:
            out.append(Match(p, "varying", m.student, ins[m.student], m.how, similarity(p, m.student)))
            continue
        alike = max(ins, key=lambda s: similarity(p, s), default=None)
        if alike is not None and similarity(p, alike) >= 0.9:
            out.append(Match(p, "varying", alike, ins[alike], "name", similarity(p, alike)))
        else:
            out.append(Match(p, "varying"))
    return out


def positions(against: str, probe: ProbeScene) -> tuple[str, ...]:
    """The paper's vertex steps that hold gl_Position (what its vertex paper returns)."""
    vs = Steps(paper_inputs(against, probe).vertex)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        clip = papers.paper_of(against).vertex(vs)
    return tuple(n for n, runs in vs.steps.items() if np.array_equal(runs[-1].value.value, clip.value))


def covered(traces: dict, worked: dict) -> bool:
    """Whether the student's fragments are where the paper's rasterizer puts them, in every probe scene (where
    the paper is sure): gl_Position right, whatever expression computes it."""
    for probe, trace in traces.items():
        w, h = trace.size
        ran = (trace.log.counts > 0).reshape(h, w)
        reached = worked[probe].raster.reached
        sure = reached != EITHER
        if not np.array_equal(ran[sure], reached[sure] == RAN):
            return False
    return True


def _run(inspector, stages: Stages, probes: list[ProbeScene], names: dict, renamed: dict, scene_of):
    """Per probe scene, the student's fragment trace (every pixel) and vertex trace (every vertex), inputs
    renamed by `names` (and a GLSL 1.x stage's built-ins given by `scene_of(paper's spec, renamed spec)`)."""
    traces, vtraces = {}, {}
    # a bundled fragment stage beside a copied vertex stage: the probe scene is given whole, in the copy's names
    # (not over the bundled stage's default scene, in the paper's)
    fragment = dataclasses.replace(stages.fragment, bundled=False)
    for probe in probes:
        spec = scene_of(probe.spec, translate(probe.spec, names))
        vertices = {renamed.get(k, k): v for k, v in probe.vertices.items()}
        scene = dict(set=spec.set, vary=spec.vary, vary_y=spec.vary_y, textures=spec.textures, size=spec.size,
                     vert=stages.vertex, mesh=probe.mesh or "quad", detail=probe.detail, vertices=vertices)
        traces[probe.name] = inspector.trace(fragment, stage="fragment", **scene)
        vtraces[probe.name] = PerVertex(inspector.trace(fragment, stage="vertex", **scene))
    return traces, vtraces
