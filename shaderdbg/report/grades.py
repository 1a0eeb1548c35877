"""Grade rows in the formats graders read: JUnit XML (CI, GitHub Classroom) and Gradescope's results.json."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path


def junit_xml(rows: list[dict], against: str) -> str:
    """One <testsuite> per submission, one <testcase> per paper step (or "compiles"), a <failure> where it fails.

    Args:
        rows: from ``student.grade_row``.
        against: whose paper.

    Returns:
        The XML document.
    """
    suites = ET.Element("testsuites", name=f"shaderdbg grade --against {against}",
                        tests=str(sum(len(r["tests"]) for r in rows)),
                        failures=str(sum(not t["passed"] for r in rows for t in r["tests"])))
    for r in rows:
        suite = ET.SubElement(suites, "testsuite", name=r["submission"], tests=str(len(r["tests"])),
                              failures=str(sum(not t["passed"] for t in r["tests"])))
        for t in r["tests"]:
            case = ET.SubElement(suite, "testcase", classname=Path(r["submission"]).stem, name=t["name"])
            if not t["passed"]:
                ET.SubElement(case, "failure", message=t["output"] or "failed").text = t["output"]
    return ET.tostring(suites, encoding="unicode", xml_declaration=True)


def gradescope(rows: list[dict]) -> dict:
    """Gradescope's results.json: the total `score`, and per step a test with `name`, `score`, `max_score`,
    `status` ("passed"/"failed") and `output` (a step's name is prefixed by its submission when several)."""
    several = len(rows) > 1
    tests = [{"name": f"{Path(r['submission']).name}: {t['name']}" if several else t["name"],
              "score": 1 if t["passed"] else 0, "max_score": 1 if r["compiled"] else 0,
              "status": "passed" if t["passed"] else "failed", "output": t["output"] or ""}
             for r in rows for t in r["tests"]]
    return {"score": sum(t["score"] for t in tests), "tests": tests}
