"""A student's shader beside the paper: the mapping of names, GPU beside paper values, the diagnosis; grade rows."""

from __future__ import annotations

from ..check.verdicts import ShaderCheck, StepCheck
from .data import number
from .richfit import keep_whole

STAGE = {"vertex": "vert", "fragment": "frag"}
HOW = {"given": "given (--map)", "name": "by name", "role": "by role", "value": "by value", "legacy": "GL state",
       "expression": "in an expression", "diagnosis": "by diagnosis", "operands": "by its operands",
       "position": "by position", "carried": "by value, given its operands", "none": "not found"}


def vector_text(v) -> str:
    v = v if isinstance(v, list) else [v]
    text = ", ".join(f"{c:.4g}" if isinstance(c, float) else str(c) for c in v)
    return text if len(v) == 1 else f"({text})"


def mapping_json(c: ShaderCheck) -> list[dict]:
    corr = c.correspondence
    if corr is None:
        return []
    return [{"paper": m.paper, "kind": m.kind, "stage": m.stage, "student": m.student, "line": m.line,
             "how": m.how, "score": round(m.score, 3), **({"as": m.note} if m.note else {})} for m in corr.rows]


def worst_json(s: StepCheck) -> list[dict]:
    """The GPU value beside the paper's at the worst pixels of the step's worst probe (its worst pixel first)."""
    w = s.worst
    if w is None:
        return []
    vertex = s.stage == "vertex"        # a vertex step's samples are at (vertex index, 0)
    return [{"probe": w.probe, "x": x, "y": y, **({"vertex": x} if vertex else {}), "gpu": [number(g) for g in gpu],
             "paper": [number(p) for p in paper]} for x, y, gpu, paper in w.samples]


def diagnosis_json(c: ShaderCheck) -> dict | None:
    d = c.diagnosis
    if d is None:
        return None
    return {"step": d.step, "student": d.student, "line": d.line, "kind": d.kind, "text": d.text,
            "probe": d.probe, "pixel": list(d.pixel) if d.pixel else None}


def given_text(s: StepCheck) -> str | None:
    """"right, given your `L`": a step right given its operands whose value is off through an earlier error."""
    if not s.given:
        return None
    return "right, given your " + " and ".join(f"`{n}`" for n in s.given)


def carried_json(s: StepCheck) -> dict:
    """A step's marks carried forward: `right` (its value is the paper's own), `given` (the student's names for
    the earlier steps whose error it is right given; empty where its value is right, or it is wrong)."""
    return {"right": s.right, "given": list(s.given)}


def carried_lines(c: ShaderCheck) -> list[str]:
    """The steps right only given an earlier error, one sentence each (none under --marking strict)."""
    return [f"{s.variable}" + (f" (`{s.student}`)" if s.student else "") + f": {given_text(s)} — its value "
            f"follows from that error; it costs nothing" for s in c.steps if s.given]


def student_json(c: ShaderCheck) -> dict:
    """The keys a check of a student's shader adds to its shader entry in ``check --json``."""
    return {"verdict": "pass" if c.passed else "fail", "marking": c.marking, "mapping": mapping_json(c),
            "ambiguities": list(c.correspondence.ambiguities) if c.correspondence else [],
            "held": list(c.correspondence.held) if c.correspondence else [],
            "diagnosis": diagnosis_json(c)}


def print_mapping(console, c: ShaderCheck) -> None:
    """The mapping table: each paper input and step, the student's name for it, its line, how it was found."""
    corr = c.correspondence
    if corr is None:
        return
    from rich import box  # only where a person reads the output
    from rich.table import Table
    from rich.text import Text
    table = Table(box=box.SIMPLE_HEAD, title=f"{c.shader}: its names for the paper of {c.against}",
                  title_justify="left", pad_edge=False, collapse_padding=True)
    staged = any(m.stage == "vertex" for m in corr.rows)     # a pair: each row's stage
    for column in ("stage",) * staged + ("paper", "", "student", "line", "found"):
        table.add_column(column, no_wrap=column != "student", overflow="fold")    # a long field wraps
    for m in corr.rows:
        found = Text(HOW[m.how], style="red" if m.how == "none" else "")
        if m.how == "none" and m.kind == "step" and corr.inlined(m.paper, m.stage):     # the output agrees
            found = Text("in an expression", style="yellow")
        shown = f"{m.student} as {m.note}" if m.student and m.note else m.student or "—"
        table.add_row(*(STAGE[m.stage],) * staged, m.paper, m.kind, shown, str(m.line or "—"), found)
    console.print(keep_whole(table, "paper", "line"))
    for sentence in corr.held:
        console.print(Text(f"held: {sentence}.", style="yellow"))
    for sentence in corr.ambiguities:
        console.print(Text(f"ambiguous: {sentence}", style="yellow"))


def print_values(console, c: ShaderCheck) -> None:
    """Per step, the GPU value beside the paper's at the worst pixel of its worst probe scene."""
    from rich import box  # only where a person reads the output
    from rich.table import Table
    table = Table(box=box.SIMPLE_HEAD, title="at each step's worst pixel (GL window coordinates)",
                  title_justify="left", pad_edge=False, collapse_padding=True)
    table.add_column("step", no_wrap=True)
    table.add_column("probe, pixel", overflow="fold")
    table.add_column("GPU", overflow="fold")
    table.add_column("paper", overflow="fold")
    for s in c.steps:
        w = s.worst
        if w is None or not w.samples:
            continue
        x, y, gpu, paper = w.samples[0]
        where = f"vertex {x}" if s.stage == "vertex" else f"({x}, {y})"
        table.add_row(s.variable, f"{w.probe} {where}", vector_text(gpu), vector_text(paper))
    console.print(keep_whole(table, "step"))


def diagnosis_text(c: ShaderCheck) -> str | None:
    d = c.diagnosis
    if d is None:
        return None
    where = f" (line {d.line})" if d.line else ""
    return f"diagnosis of `{d.step}`{where}: {d.text}."


# -- grade ---------------------------------------------------------------------------------------


def grade_row(submission: str, c: ShaderCheck | None, error: str | None = None) -> dict:
    """One submission's row: compiled?, steps matched and passed (by the check's marking: given their operands,
    or strictly), the first failure and its diagnosis; each test says whom a step is right given (`given`)."""
    if c is None:
        return {"submission": submission, "compiled": False, "matched": 0, "passed": 0, "steps": 0,
                "score": 0, "max_score": 0, "verdict": "fail", "first_failure": None, "error": error,
                "tests": [{"name": "compiles", "student": None, "line": None, "passed": False, "given": [],
                           "output": error}]}
    corr = c.correspondence
    matched = sum(1 for m in corr.steps if m.how != "none") if corr else len(c.steps)    # found in the submission
    passed = sum(s.passed for s in c.steps)
    failed = c.first_failure
    first = None
    if failed is not None:
        first = {"step": failed.variable, "student": failed.student or (failed.variable if failed.line else None),
                 "line": failed.line, "diagnosis": c.diagnosis.text if c.diagnosis else failed.problem,
                 "kind": c.diagnosis.kind if c.diagnosis else None, **shows_in(failed)}
    tests = [{"name": s.variable, "student": s.name if s.line else None, "line": s.line, "passed": s.passed,
              "given": list(s.given), "output": _step_output(c, s)} for s in c.steps]
    return {"submission": submission, "compiled": True, "matched": matched, "passed": passed,
            "steps": len(c.steps), "score": passed, "max_score": len(c.steps),
            "verdict": "pass" if c.passed else "fail", "first_failure": first, "error": error, "tests": tests}


def failing_probes(s: StepCheck) -> list[str]:
    """The probe scenes in which a step fails, in the paper's order (each once, whatever the runs)."""
    return list(dict.fromkeys(r.probe for r in s.results if not r.verdict.passed))


def shows_in(s: StepCheck) -> dict:
    """``probe`` (the first probe scene where the step fails: where its mistake shows) and ``probes`` (all)."""
    probes = failing_probes(s)
    return {"probe": probes[0] if probes else None, "probes": probes}


def probes_text(probes: list[str]) -> str:
    """`shows in probe 'grazing'`, `shows in probes 'default', 'grazing'`: where a failure can be seen."""
    if not probes:
        return ""
    return f"shows in probe{'s' if len(probes) > 1 else ''} " + ", ".join(f"'{p}'" for p in probes)


def _step_output(c: ShaderCheck, s: StepCheck) -> str:
    """What a grader's test output says of one step: where it was found, and why it fails."""
    where = f"`{s.name}` (line {s.line})" if s.line else "in an expression"
    if s.passed and s.given:
        return f"{s.variable}: {where}: {given_text(s)} (its value follows from that error; no points lost)"
    if s.passed:
        return f"{s.variable}: {where}, within its budget in every probe scene"
    if c.diagnosis is not None and c.diagnosis.step == s.variable:
        shown = probes_text(failing_probes(s))
        return f"{s.variable}: {where}: {c.diagnosis.text}" + (f" ({shown})" if shown else "")
    w = s.first_failure
    if s.problem or w is None:
        return f"{s.variable}: {s.problem or 'no value'}"
    beside = ""
    if w.samples:
        x, y, gpu, paper = w.samples[0]
        beside = f"; at ({x}, {y}) the GPU has {vector_text(gpu)}, the paper {vector_text(paper)}"
    return f"{s.variable}: {where}: differs in probe '{w.probe}' at {len(w.verdict.failing)} pixels{beside}"


def print_grades(console, rows: list[dict], title: str) -> None:
    """The summary table: one row per submission (compiled?, steps found, steps passed, the first thing wrong
    with its diagnosis, the score)."""
    from rich import box  # only where a person reads the output
    from rich.table import Table
    from rich.text import Text

    from .grades import failure_text
    table = Table(box=box.SIMPLE_HEAD, title=f"{len(rows)} submissions {title}",
                  title_justify="left", pad_edge=False, collapse_padding=True)
    for column in ("submission", "compiled", "matched", "passed", "score", "first divergence"):
        table.add_column(column, no_wrap=column != "first divergence", overflow="fold")
    for r in rows:
        score = f"{r['score']:g}/{r['max_score']:g}"
        passed = Text(f"{r['passed']}/{r['steps']}", style="green" if r["verdict"] == "pass" else "bold red")
        compiled = Text("yes") if r["compiled"] else Text("no", style="bold red")
        table.add_row(r["submission"], compiled, f"{r['matched']}/{r['steps']}", passed, score,
                      failure_text(r) or "—")
    console.print(keep_whole(table, "compiled", "score"))
    good = sum(r["verdict"] == "pass" for r in rows)
    console.print(Text(f"{good} of {len(rows)} submissions pass every step.",
                       style="green" if good == len(rows) else "bold red"))
