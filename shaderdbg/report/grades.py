"""Grade rows: a submission's parts scored by its rubric, and the rows in the formats graders read: JUnit XML
(CI, GitHub Classroom), Gradescope's results.json, CSV (a column per step's points)."""

from __future__ import annotations

import csv
import io
import xml.etree.ElementTree as ET
from pathlib import Path

from ..check.rubric import Rubric
from .files import JSON_MARK, mark_xml


def rubric_row(submission: str, rubric: Rubric, parts: list[tuple[str | None, dict]]) -> dict:
    """One submission's row from its parts' check rows (``student.grade_row``, one per rubric part, in order).

    Args:
        parts: per part, (the file checked or None, its row).

    Returns:
        ``submission``, ``compiled`` (every part), ``matched``, ``passed``, ``steps``, ``points``, ``score``
        (scaled to the rubric's total), ``max_score``, ``verdict``, ``first_failure`` (with its ``part``),
        ``error`` (the first part's that could not be checked), ``parts`` (each with its ``first_failure``) and
        ``tests``: per step of every part
        ``name``, ``part``, ``step``, ``student``, ``line``, ``passed``, ``error`` (the part did not run),
        ``points``, ``max_points`` and ``output``.
    """
    several = len(rubric.parts) > 1
    scale = rubric.max_score / rubric.max_points if rubric.max_points else 0.0
    tests, part_rows, first, error = [], [], None, None
    for part, (file, row) in zip(rubric.parts, parts):
        found = {t["name"]: t for t in row["tests"]}
        earned = 0
        for step, worth in part.points:
            t = found.get(step) if row["compiled"] else None
            passed = bool(t and t["passed"])
            earned += worth if passed else 0
            tests.append({"name": f"{part.name}: {step}" if several else step, "part": part.name, "step": step,
                          "student": t["student"] if t else None, "line": t["line"] if t else None,
                          "passed": passed, "error": not row["compiled"],
                          "points": _number(worth * scale) if passed else 0, "max_points": _number(worth * scale),
                          "output": (t["output"] if t else None) or f"{step}: {row['error'] or 'not checked'}"})
        if row["error"] and error is None:
            error = f"{part.name}: {row['error']}" if several else row["error"]
        failure = {**row["first_failure"], "part": part.name} if row["first_failure"] else None
        first = first or failure
        part_rows.append({"name": part.name, "against": part.against, "file": file, "compiled": row["compiled"],
                          "passed": row["passed"], "steps": len(part.points), "points": earned,
                          "max_points": part.max_points, "error": row["error"], "first_failure": failure})
    points = sum(p["points"] for p in part_rows)
    return {"submission": submission, "compiled": all(p["compiled"] for p in part_rows),
            "matched": sum(r["matched"] for _, r in parts), "passed": sum(t["passed"] for t in tests),
            "steps": len(tests), "points": _number(points), "score": _number(rubric.score(points)),
            "max_score": _number(rubric.max_score),
            "verdict": "pass" if all(t["passed"] for t in tests) else "fail", "first_failure": first,
            "error": error, "parts": part_rows, "tests": tests}


def _number(x: float) -> float | int:
    """Points to 2 decimals, whole ones as integers (5, not 5.0)."""
    x = round(x, 2)
    return int(x) if x == int(x) else x


def junit_xml(rows: list[dict], title: str) -> str:
    """<testsuites> of one <testsuite> per submission, a <testcase> per step; a <failure> where a step fails,
    an <error> where its part could not be checked (did not compile, crashed, was not submitted).

    Args:
        rows: from ``rubric_row``.
        title: the grading's name (whose paper, or the rubric).

    Returns:
        The XML document.
    """
    def counts(tests: list[dict]) -> dict:
        return {"tests": str(len(tests)), "failures": str(sum(not t["passed"] and not t["error"] for t in tests)),
                "errors": str(sum(t["error"] for t in tests))}

    suites = ET.Element("testsuites", name=title, **counts([t for r in rows for t in r["tests"]]))
    for r in rows:
        suite = ET.SubElement(suites, "testsuite", name=r["submission"], **counts(r["tests"]))
        for t in r["tests"]:
            case = ET.SubElement(suite, "testcase", classname=r["submission"], name=t["name"])
            if not t["passed"]:
                kind = "error" if t["error"] else "failure"
                ET.SubElement(case, kind, message=t["output"] or kind).text = t["output"]
    return mark_xml(ET.tostring(suites, encoding="unicode", xml_declaration=True))


def gradescope(rows: list[dict]) -> dict:
    """Gradescope's results.json: the total `score`, and per step a test with `name`, `score`, `max_score`,
    `status` ("passed"/"failed") and `output` (a step's name is prefixed by its submission when several);
    ``extra_data`` marks the file as shaderdbg's (``files.JSON_MARK``: a later grade may replace it)."""
    several = len(rows) > 1
    tests = [{"name": f"{Path(r['submission']).name}: {t['name']}" if several else t["name"],
              "score": t["points"], "max_score": t["max_points"],
              "status": "passed" if t["passed"] else "failed", "output": t["output"] or ""}
             for r in rows for t in r["tests"]]
    return {"score": sum(r["score"] for r in rows), "tests": tests, JSON_MARK[0]: dict(JSON_MARK[1])}


def csv_text(rows: list[dict]) -> str:
    """A header row, then per submission: its summary and a column per step with the points it earned."""
    steps = list(dict.fromkeys(t["name"] for r in rows for t in r["tests"]))
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["submission", "compiled", "passed", "steps", "score", "max_score", "first_failure", *steps])
    for r in rows:
        earned = {t["name"]: t["points"] for t in r["tests"]}
        w.writerow([r["submission"], "yes" if r["compiled"] else "no", r["passed"], r["steps"], f"{r['score']:g}",
                    f"{r['max_score']:g}", failure_text(r), *(f"{earned[s]:g}" if s in earned else "" for s in steps)])
    return out.getvalue()


def failure_text(row: dict) -> str:
    """What is wrong with a row, in one line: per part in order, why it was not checked, or its first failing
    step and diagnosis (the part named when several)."""
    said = []
    for p in row["parts"]:
        f = p["first_failure"]
        text = p["error"] or (f and f"{f['step']} (line {f['line'] or '—'}): {f['diagnosis'] or 'differs'}")
        if text:
            said.append(f"{p['name']}: {text}" if len(row["parts"]) > 1 else text)
    return "; ".join(said)
