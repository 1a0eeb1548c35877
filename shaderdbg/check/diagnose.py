"""What a student's first diverging step looks like beside the paper: a missing normalize, a flipped sign, a clamp…

A step that fails is set beside its paper value transformed the ways a lab's shaders go wrong:
normalized (the student's is not unit length, or is where the paper's is not), negated, clamped at 0 (or not, or
another way: abs() or min() for max(), a wrong upper bound), at (c + 1)/2 (a texel's expansion forgotten), scaled
by a constant, two rows, columns or components exchanged (T and B swapped in M_wt), the paper's operation with one
operand changed (``slips``: an operand negated, left out, another in its place, an extra factor), or another paper
step altogether (two vectors swapped; Phong's R·V for Blinn-Phong's N·H, through the sibling paper); or right in
some probe scenes only (a constant where the paper reads a uniform that a probe changes). The first transform under
which a student variable agrees with the paper, loosely (1e-3 relative), names the mistake.

A step with the student's own variable at a line is said of that variable, at that line: without a transform,
NaN where the paper is finite, 0 everywhere, or plainly wrong there (its values beside the paper's) — another
variable is named only where it holds exactly this step's value. A step without one (inside an expression) is
set beside the variables in turn; without a transform, the nearest variable and its values beside the paper's.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from ..compare import paper as papers
from . import fits
from .correspond import Frames, candidates
from .inline import expressions_of, tier
from .legacy_pairs import variable_of
from .names import NAME_MATCH, similarity
from .slips import changed_operand, given_operands

#: bundled papers that compute the same scene another way: a student's step may follow the other
SIBLINGS = {"blinn_phong": "phong", "phong": "blinn_phong"}
#: how close a transformed value must come to the paper's to name a mistake (absolute, relative)
LOOSE = (1e-4, 1e-3)


@dataclass
class Diagnosis:
    """The first diverging step and what it looks like.

    Attributes:
        step: the paper step; student, line: the student's variable it was set beside, and its line.
        kind: "alpha" (right in rgb only), "normalize", "normalized", "negated", "unclamped", "clamped",
            "clamp_differs", "wrong_side", "capped", "half_range", "factor", "swapped", "weights", "exponent",
            a changed operand (``slips.KINDS``: "negated_operand", "left_out", "wrong_operand", …, and
            "guard_left_out"), "offset", "complement",
            "other_step", "sibling", "probes" (right in some probe scenes only); of the step's own variable
            "zero", "nonfinite", "elsewhere" (another variable holds the step's value) or "wrong"; else "nearest".
        text: one sentence.
        probe, pixel: where it shows best.
    """

    step: str
    student: str | None
    line: int | None
    kind: str
    text: str
    probe: str | None = None
    pixel: tuple[int, int] | None = None


def worst_samples(values: np.ndarray, want, verdict, n: int = 4) -> list[tuple]:
    """(x, y, GPU value, paper value) at the worst pixel, then at failing ones (n in all)."""
    pixels = ([verdict.worst] if verdict.worst else []) + [p for p in verdict.failing if p != verdict.worst]
    expected = want.expected(values.shape).astype(np.float64)
    return [(x, y, values[y, x].tolist(), expected[y, x].tolist()) for x, y in pixels[:n]]


class _Sample:
    """A variable's values beside a paper value over every probe scene: rows (N, C) and where each is."""

    def __init__(self, frames: Frames, name: str, step: str, worked: dict, other=None):
        a, p, where = [], [], []
        for probe, steps in worked.items():
            values, assigned, gtype = frames.get(name, probe, None)
            want = other(steps) if other is not None else steps.runs(step)[-1]
            if gtype is None or want is None or values.shape[-1] != want.value.components:
                continue
            expected = want.value.expected(values.shape).astype(np.float64)
            ok = assigned & (want.reached == 1 if want.reached is not None else True)
            ok = ok & np.isfinite(expected).all(-1) & np.isfinite(values).all(-1)
            ys, xs = np.nonzero(ok)
            a.append(values[ys, xs].astype(np.float64))
            p.append(expected[ys, xs])
            where += [(probe, int(x), int(y)) for x, y in zip(xs, ys)]
        self.a = np.concatenate(a) if a else np.zeros((0, 1))
        self.p = np.concatenate(p) if p else np.zeros((0, 1))
        self.where = where

    def __bool__(self) -> bool:
        return len(self.where) > 0

    def close(self, x: np.ndarray, y: np.ndarray | None = None) -> bool:
        y = self.p if y is None else y
        return bool(len(x)) and bool(np.all(np.abs(x - y) <= LOOSE[0] + LOOSE[1] * np.abs(y)))

    def at(self, i: int) -> tuple[str, int, int]:
        return self.where[i]


def _fmt(v) -> str:
    v = np.atleast_1d(np.asarray(v, np.float64))
    return f"{v[0]:.4g}" if v.size == 1 else "(" + ", ".join(f"{c:.4g}" for c in v) + ")"


def _explain(s: _Sample, name: str, step: str) -> tuple[str, str, int | None] | None:
    """(kind, text, row) of the first transform of the paper value that the student's values follow."""
    a, p = s.a, s.p
    if s.close(a):
        return None
    if a.shape[-1] == 4 and s.close(a[:, :3], p[:, :3]):
        i = int(np.argmax(np.abs(a[:, 3] - p[:, 3])))
        return ("alpha", f"`{name}` agrees with the paper's `{step}` in rgb, but its alpha is {a[i, 3]:.4g} where "
                f"the paper's is {p[i, 3]:.4g}: adding vec4 colours adds their alphas too", i)
    lengths, plen = np.linalg.norm(a, axis=-1), np.linalg.norm(p, axis=-1)
    if a.shape[-1] > 1 and np.all(np.abs(plen - 1) < 1e-3) and np.all(lengths > 0):
        if s.close(a / lengths[:, None]):
            i = int(np.argmax(np.abs(lengths - 1)))
            return ("normalize", f"`{name}` is not unit length where the paper's `{step}` is: length "
                    f"{lengths[i]:.3g} at ({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}' — a missing "
                    f"normalize()", i)
    if np.any(np.abs(p) > 1e-6) and s.close(-a):
        return ("negated", f"`{name}` is the negation of the paper's `{step}`: a flipped direction (a missing "
                f"minus, or a subtraction's operands swapped)", int(np.argmax(np.abs(p).max(-1))))
    if np.any(a < 0) and s.close(np.maximum(a, 0.0)):
        i = int(np.argmin(a.min(-1)))
        return ("unclamped", f"`{name}` is not clamped where the paper clamps: {_fmt(a[i])} at ({s.at(i)[1]}, "
                f"{s.at(i)[2]}) in probe '{s.at(i)[0]}' where the paper has {_fmt(p[i])} — a missing "
                f"max(…, 0.0)", i)
    outside = (p < 0) | (p > 1)
    if np.any(outside) and (s.close(a, np.clip(p, 0, 1)) or s.close(a, np.maximum(p, 0))):
        i = int(np.argmax(outside.any(-1)))
        return ("clamped", f"`{name}` is clamped where the paper is not: {_fmt(a[i])} at ({s.at(i)[1]}, "
                f"{s.at(i)[2]}) in probe '{s.at(i)[0]}' where the paper has {_fmt(p[i])}", i)
    if s.close(a, (p + 1) / 2):
        return ("half_range", f"`{name}` is the paper's `{step}` at (c + 1)/2: the expansion c·2 − 1 "
                f"(of a texel into [-1, 1]) is missing", 0)
    big = np.abs(p) > 1e-6
    if big.sum() > 1 and len(np.unique(np.round(p[big], 6))) > 1:
        k = float(np.median(a[big] / p[big]))
        if abs(k - 1) > 1e-3 and k != 0 and s.close(a, k * p):
            return ("factor", f"`{name}` is off by a factor of {k:.4g} from the paper's `{step}`", 0)
    return None


def _unlike(s: _Sample, name: str, step: str):
    """A step's own variable beside transforms no other variable is tried with (each would fit too many of them):
    normalized where the paper is not, 1 − the paper's value (a condition inverted)."""
    a, p = s.a, s.p
    plen = np.linalg.norm(p, axis=-1)
    if a.shape[-1] > 1 and np.any(np.abs(plen - 1) > 1e-3) and np.all(plen > 0) and s.close(a, p / plen[:, None]):
        i = int(np.argmax(np.abs(plen - 1)))
        return ("normalized", f"`{name}` is unit length where the paper's `{step}` is not: length {plen[i]:.3g} on "
                f"paper at ({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}' — a normalize() too many", i)
    if np.all((p >= 0) & (p <= 1)) and len(np.unique(np.round(p, 6))) > 1 and s.close(a, 1 - p):
        return ("complement", f"`{name}` is 1 − the paper's `{step}`: a condition or a factor inverted (`<` for `>`, "
                f"or 1 − x for x?)", int(np.argmax(np.abs(a - p).max(-1))))
    return None


def _clamps(s: _Sample, name: str, step: str):
    """A step's own variable clamped another way than the paper's (abs() or min() for max(…, 0.0), capped at a wrong
    upper bound), or the paper's value plus a constant (after the operands changed: a term left out may be one)."""
    a, p = s.a, s.p
    offset = np.median(a - p, axis=0)
    if np.any(np.abs(offset) > LOOSE[0]) and len(np.unique(np.round(p, 6), axis=0)) > 1 and s.close(a, p + offset):
        return ("offset", f"`{name}` is the paper's `{step}` plus {_fmt(offset)}: a wrong constant (an offset)", 0)
    flat_a, flat_p = a.ravel(), p.ravel()
    at0, above = np.abs(flat_p) <= LOOSE[0], flat_p > LOOSE[0]
    if at0.any() and np.all(flat_a > -LOOSE[0]) and s.close(flat_a[above], flat_p[above]) \
            and np.any(flat_a[at0] > LOOSE[0]):
        i = int(np.argmax(np.where(at0.reshape(p.shape), a, 0).max(-1)))
        return ("clamp_differs", f"`{name}` agrees with the paper's `{step}` where that is above 0, but is "
                f"{_fmt(a[i])} at ({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}' where the paper clamps it to "
                f"0 — another clamp (abs() for max(…, 0.0)?)", i)
    if at0.any() and above.any() and np.all(flat_a < LOOSE[0]) and s.close(flat_a[above], 0 * flat_p[above]) \
            and np.any(flat_a[at0] < -LOOSE[0]):
        i = int(np.argmin(a.min(-1)))
        return ("wrong_side", f"`{name}` is clamped on the wrong side: 0 where the paper's `{step}` is above 0, and "
                f"{_fmt(a[i])} at ({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}' where the paper clamps it to "
                f"0 — min(…, 0.0) for max(…, 0.0)?", i)
    top = float(a.max())
    if np.any(p > top + LOOSE[0] + LOOSE[1] * abs(top)) and np.any(a < top - LOOSE[0] - LOOSE[1] * abs(top)) \
            and s.close(a, np.minimum(p, top)):
        i = int(np.argmax(p.max(-1)))
        return ("capped", f"`{name}` is capped at {top:.4g} where the paper's `{step}` is not: {_fmt(a[i])} at "
                f"({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}' where the paper has {_fmt(p[i])} — a clamp's "
                f"upper bound?", i)
    return None


def diagnose(check, corr) -> Diagnosis | None:
    """The first failing step of a ``ShaderCheck`` explained, from the correspondence's traces.

    Args:
        check: the ShaderCheck (its first failure is explained).
        corr: its ``correspond.Correspondence`` (the traces and the worked paper per probe).

    Returns:
        The Diagnosis, or None when every step passed.
    """
    failed = check.first_failure
    if failed is None:
        return None
    corr = corr.of_stage(failed.stage)
    frames = corr.frames
    lines = candidates(next(iter(corr.traces.values())))
    own = failed.name if failed.name in lines else None
    placed = {variable_of(m.student) for m in corr.steps if m.how in ("value", "given", "expression")}  # right there
    order = {n: i for i, n in enumerate(lines)}
    inside = expressions_of(next(iter(corr.traces.values())))      # sub-expressions: after the variables
    ranked = ([own] if own else []) + sorted((n for n in lines if n != own and n not in placed),
                                             key=lambda n: (tier(n, inside), -similarity(failed.variable, n),
                                                            order[n]))
    step = failed.variable
    if own is not None and failed.line is not None:
        found = _own(frames, own, step, corr, check.probes, lines, placed, inside)
        if found is not None:
            return found
    for name in ranked:
        s = _Sample(frames, name, step, corr.worked)
        if not s:
            continue
        found = _explain(s, name, step)
        if found is None:
            found = _swapped(frames, name, step, corr, s)
        if found is None:
            found = _other_step(frames, name, step, corr)
        if found is None:
            found = _fitted(frames, name, step, corr, s)
        if found is None and (name == own or similarity(step, name) >= NAME_MATCH):
            found = _some_probes(frames, name, step, corr, check.probes)
        if found is not None:
            kind, text, i = found
            probe, x, y = s.at(i) if i is not None and i < len(s.where) else (None, None, None)
            return Diagnosis(step, name, lines[name], kind, text, probe, None if x is None else (x, y))
    return _nearest(frames, ranked, lines, step, corr)


def _own(frames: Frames, name: str, step: str, corr, probes, lines: dict, placed: set, inside) -> Diagnosis | None:
    """A step's own variable explained at its line: 0 everywhere, a transform of the paper's value, the paper's
    operation with one operand changed, another clamp, another paper step, a wrong constant, right in some probes
    only; else NaN where the paper is finite; else another variable holding exactly this step's value (two values
    swapped?); else plainly wrong there, beside the paper. None: the variable has no values to set beside the
    paper's (nowhere assigned, or of another width)."""
    s = _Sample(frames, name, step, corr.worked)
    bad = _nonfinite(frames, name, step, corr.worked)
    if not s and bad is None:
        return None
    tries = (lambda: _zero(s, name, step), lambda: _explain(s, name, step), lambda: _unlike(s, name, step),
             lambda: _swapped(frames, name, step, corr, s), lambda: changed_operand(name, step, corr, s),
             lambda: _clamps(s, name, step), lambda: _other_step(frames, name, step, corr),
             lambda: _fitted(frames, name, step, corr, s),
             lambda: _some_probes(frames, name, step, corr, probes, vouching=True))
    for attempt in tries if s else ():
        found = attempt()
        if found is not None:
            kind, text, i = found
            probe, x, y = s.at(i) if i is not None and i < len(s.where) else (None, None, None)
            return Diagnosis(step, name, lines[name], kind, text, probe, None if x is None else (x, y))
    if bad is not None:
        return Diagnosis(step, name, lines[name], "nonfinite", *bad)
    order = {n: i for i, n in enumerate(lines)}
    others = sorted((n for n in lines if n != name and n not in placed),
                    key=lambda n: (tier(n, inside), -similarity(step, n), order[n]))
    holder = next((n for n in others if (o := _Sample(frames, n, step, corr.worked)) and o.close(o.a)), None)
    if holder is not None:
        return Diagnosis(step, name, lines[name], "elsewhere", f"`{name}` is not the paper's `{step}`, but "
                         f"`{holder}` (line {lines[holder]}) is: two values swapped?")
    rel = np.abs(s.a - s.p).max(-1) / (1e-6 + np.abs(s.p).max(-1))
    i = int(np.argmax(rel))
    probe, x, y = s.at(i)
    given = given_operands(step, corr)
    said = f" worked from your {_and(given)}" if given else ""
    return Diagnosis(step, name, lines[name], "wrong", f"`{name}` is not the paper's `{step}`{said}: "
                     f"{_fmt(s.a[i])} on the GPU beside {_fmt(s.p[i])} on paper at ({x}, {y}) in probe '{probe}'",
                     probe, (x, y))


def _zero(s: _Sample, name: str, step: str):
    """A variable 0 wherever it is compared, where the paper's value is not: said plainly (a 0 would follow any
    product or guard with a 0 in it, so no transform is read into it)."""
    if np.any(np.abs(s.a) > LOOSE[0]) or not np.any(np.abs(s.p) > LOOSE[0]):
        return None
    i = int(np.argmax(np.abs(s.p).max(-1)))
    return ("zero", f"`{name}` is 0 at every pixel of every probe scene, where the paper's `{step}` is not: "
            f"{_fmt(s.p[i])} on paper at ({s.at(i)[1]}, {s.at(i)[2]}) in probe '{s.at(i)[0]}'", i)


def _and(names: list[str]) -> str:
    return ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]


def _nonfinite(frames: Frames, name: str, step: str, worked: dict) -> tuple[str, str, tuple[int, int]] | None:
    """(text, probe, pixel) where the student's value is NaN or infinite and the paper's is finite."""
    for probe, steps in worked.items():
        values, assigned, gtype = frames.get(name, probe, None)
        want = steps.runs(step)[-1]
        if gtype is None or values.shape[-1] != want.value.components:
            continue
        expected = want.value.expected(values.shape)
        ran = want.reached == 1 if want.reached is not None else True
        ys, xs = np.nonzero(assigned & ran & np.isfinite(expected).all(-1) & ~np.isfinite(values).all(-1))
        if len(xs):
            x, y = int(xs[0]), int(ys[0])
            what = "NaN" if np.isnan(values[y, x]).any() else "infinite"
            return (f"`{name}` is {what} at ({x}, {y}) in probe '{probe}' where the paper's `{step}` is "
                    f"{_fmt(expected[y, x])}: a normalize of a zero vector, a division by zero, or a pow, sqrt or "
                    f"log of a negative number?", probe, (x, y))
    return None


def _other_step(frames: Frames, name: str, step: str, corr):
    """A student variable that holds another paper step (its own paper's, or the sibling paper's)."""
    first = next(iter(corr.worked.values()))
    placed = {m.paper for m in corr.steps if m.how in ("value", "given", "expression")}
    for other in first.steps:
        if other == step or other in placed:       # that value is where it belongs already
            continue
        s = _Sample(frames, name, step, corr.worked, lambda steps, o=other: steps.runs(o)[-1])
        mine = _Sample(frames, name, step, corr.worked)
        if s and s.close(s.a) and not mine.close(mine.a):
            return ("other_step", f"`{name}` holds the paper's `{other}` where `{step}` belongs (two values "
                    f"swapped?)", None)
    sibling = SIBLINGS.get(corr.against)
    if sibling is not None:
        worked = {probe: papers.paper_of(sibling).evaluate(steps.inputs) for probe, steps in corr.worked.items()}
        for other in next(iter(worked.values())).steps:
            s = _Sample(frames, name, step, worked, lambda steps, o=other: steps.runs(o)[-1])
            if s and s.close(s.a) and other not in first.steps:
                return ("sibling", f"`{name}` is {sibling}'s `{other}` where {corr.against}'s `{step}` belongs",
                        None)
    return None


def _swapped(frames: Frames, name: str, step: str, corr, s: _Sample):
    """The paper's value with two of its parts exchanged: a matrix's rows or columns (T and B in M_wt), a
    vector's components; a matrix's two parts named by the paper steps they equal, where they do."""
    a, p = s.a, s.p
    n = {9: 3, 16: 4}.get(a.shape[-1])
    if n:
        grid, parts = p.reshape(len(p), n, n), (("row", 2), ("column", 1))   # GLSL's order: [:, column, row]
    elif a.shape[-1] > 1:
        grid, parts = p, (("component", 1),)
    else:
        return None
    for part, axis in parts:
        size = grid.shape[axis]
        for i, j in itertools.combinations(range(size), 2):
            order = list(range(size))
            order[i], order[j] = j, i
            moved = np.take(grid, order, axis=axis).reshape(p.shape)
            if np.allclose(moved, p, atol=LOOSE[0]) or not s.close(a, moved):
                continue
            named = _named(frames, name, s, corr, np.moveaxis(np.take(grid, (i, j), axis=axis), axis, 0)) if n else ""
            return ("swapped", f"`{name}` is the paper's `{step}` with {part}s {i + 1} and {j + 1} exchanged{named}: "
                    f"two vectors swapped", None)
    return None


def _named(frames: Frames, name: str, s: _Sample, corr, pair: np.ndarray) -> str:
    """" (the paper's `tangent` and `bitangent`)": the paper steps two exchanged parts (2, N, C) equal."""
    first = next(iter(corr.worked.values()))
    found = [next((f"`{other}`" for other in first.steps if first.runs(other)[-1].value.components == part.shape[-1]
                   and s.close(part, _values_at(frames, name, other, s, corr.worked))), None) for part in pair]
    return f" (the paper's {found[0]} and {found[1]})" if all(found) else ""


def _values_at(frames: Frames, name: str, other: str, s: _Sample, worked: dict) -> np.ndarray:
    """Another paper step's values at a sample's rows, (N, C)."""
    parts = []
    for probe, steps in worked.items():
        rows = [(x, y) for p, x, y in s.where if p == probe]
        if rows:
            want = steps.runs(other)[-1].value
            values = frames.get(name, probe, None)[0]
            xs, ys = np.array(rows).T
            parts.append(want.expected((*values.shape[:-1], want.components))[ys, xs].astype(np.float64))
    return np.concatenate(parts)


def _fitted(frames: Frames, name: str, step: str, corr, s: _Sample):
    """A wrong constant: the student's value as the paper's weighted sum, or power, of another paper step with
    other coefficients (``fits``): a number's only."""
    if s.a.shape[-1] != 1:
        return None
    others = {o: _values_at(frames, name, o, s, corr.worked) for o in next(iter(corr.worked.values())).steps
              if o != step}
    found = fits.weighted_sum(s.a, s.p, others, s.close)
    if found is not None:
        other, mine, paper = (found[0], *(np.where(np.abs(w) < 1e-6, 0.0, w) for w in found[1:]))
        return ("weights", f"`{name}` is a weighted sum of the paper's `{other}` with weights {_fmt(mine)} where the "
                f"paper's are {_fmt(paper)}: a wrong constant", None)
    found = fits.exponent(s.a, s.p, [w[0] for w in s.where], others, s.close)
    if found is not None:
        other, mine, paper = found
        held = len({f"{k:.4g}" for k in mine.values()}) == 1 < len({f"{k:.4g}" for k in paper.values()})
        said = (f"to a fixed power {next(iter(mine.values())):.4g} in every probe scene" if held else
                f"to the power {fits.by_value(mine)}")
        return ("exponent", f"`{name}` is the paper's `{other}` {said}, where the paper's exponent is "
                f"{fits.by_value(paper)}" + (" (a constant where the paper reads a uniform)" if held else ""), None)
    return None


def _some_probes(frames: Frames, name: str, step: str, corr, probes, vouching: bool = False):
    """A variable right in some probe scenes and wrong in others: the probes' notes say what differs
    there (a constant where the paper reads a uniform the probe changes, a case left out). `vouching`: a probe
    where the paper's value is 0 wherever the variable is compared is no probe where it is right (0 = 0·anything)."""
    right = {p: _Sample(frames, name, step, {p: w}) for p, w in corr.worked.items()}
    good = [p for p, s in right.items() if s and s.close(s.a) and (not vouching or np.any(np.abs(s.p) > LOOSE[0]))]
    bad = [p for p, s in right.items() if s and not s.close(s.a)]
    if not good or not bad:
        return None
    notes = {p.name: p.note for p in probes}
    said = "; ".join(f"'{p}'" + (f" ({notes[p]})" if notes.get(p) else "") for p in bad)
    probe_s = "probe" if len(good) == 1 else "probes"
    return ("probes", f"`{name}` agrees with the paper's `{step}` in {probe_s} {', '.join(repr(p) for p in good)} "
            f"but not in {said}", None)


def _nearest(frames: Frames, ranked: list[str], lines: dict, step: str, corr) -> Diagnosis | None:
    """No transform fits: the variable nearest the paper's value (median relative error), values beside."""
    best = None
    for name in ranked:
        s = _Sample(frames, name, step, corr.worked)
        if not s:
            continue
        rel = np.abs(s.a - s.p).max(-1) / (1e-6 + np.abs(s.p).max(-1))
        key = float(np.median(rel))
        if best is None or key < best[0]:
            best = (key, name, s, int(np.argmax(rel)))
    if best is None:
        return Diagnosis(step, None, None, "nearest", f"no variable of the shader has the type of the paper's "
                         f"`{step}`")
    _, name, s, i = best
    probe, x, y = s.at(i)
    return Diagnosis(step, name, lines[name], "nearest",
                     f"the nearest variable is `{name}` (line {lines[name]}): {_fmt(s.a[i])} on the GPU beside "
                     f"{_fmt(s.p[i])} on paper at ({x}, {y}) in probe '{probe}'", probe, (x, y))
