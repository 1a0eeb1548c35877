"""The values a trace records, each a candidate for a paper step: which they are, read once, and whether one agrees with a step.

Every assignment the trace records is a candidate — a local, a struct member written on its own
(``s.n = normalize(vNorm);``), a helper's parameters and locals — and, with a trace of
sub-expressions, each sub-expression and a vec4's rgb.

    frames = Frames({"default": trace})
    agrees(frames, "s.n", "normal", {"default": paper_steps})     # True
"""

from __future__ import annotations

from ..compare.verdict import judge


def candidates(trace) -> dict[str, int]:
    """The variables a trace assigns: name -> the line of its last assignment; `main`'s first (a helper's
    parameters and locals after them), each in source order."""
    lines: dict[str, int] = {}
    helper: set[str] = set()
    inside: dict[str, int] = {}
    for s in trace.plan.sites:
        if s.kind == "assign" and s.name:
            lines[s.name] = max(lines.get(s.name, 0), s.line)
            if s.function not in ("main", None):
                helper.add(s.name)
        elif s.kind == "expression":
            inside.setdefault(s.name, s.line)
    ordered = dict(sorted(lines.items(), key=lambda kv: (kv[0] in helper, kv[1])))
    # with the sub-expressions, last: a vec4 variable's rgb (a GLSL 1.x shader's colours are vec4s)
    colours = {f"{s.name}.rgb": ordered[s.name] for s in trace.plan.sites
               if inside and s.kind == "assign" and s.type == "vec4" and s.name in ordered}
    return ordered | {n: line for n, line in inside.items() if n not in ordered} | {
        n: line for n, line in colours.items() if n not in inside}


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


def width(frames: Frames, name: str, worked: dict) -> int | None:
    """How many components a variable has where it is assigned (None: nowhere)."""
    for probe in worked:
        values, _, gtype = frames.get(name, probe, None)
        if gtype is not None:
            return values.shape[-1]
    return None


