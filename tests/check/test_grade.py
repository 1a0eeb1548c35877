"""grade for a class: students' folders scored by a rubric in worker processes (--jobs), rows in submission
order, CSV, JUnit XML and Gradescope's results.json as their readers parse them, malformed rubrics refused,
reports never written over a submission, and the Gradescope autograder script run end to end."""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from shaderdbg.serve.pool import WorkerPool
from tests.check.test_correspond import STUDENTS
from tests.check.test_grade_isolation import CRASH, LOOP
from tests.conftest import run_cli

ROOT = Path(__file__).parent.parent.parent
RUBRIC = ROOT / "examples" / "rubric.toml"     # diffuse.frag and blinn*.frag, 10 points scaled to 100


def students(folder: Path, handed_in: dict[str, dict[str, str]]) -> Path:
    """Students' folders: {student: {file name: a shader of tests/shaders/students or shaders/}}."""
    for who, files in handed_in.items():
        (folder / who).mkdir(parents=True)
        for name, source in files.items():
            shader = STUDENTS / source if (STUDENTS / source).is_file() else ROOT / "shaders" / source
            shutil.copy(shader, folder / who / name)
    return folder


def test_a_rubric_scores_students_folders_into_csv_junit_and_gradescope(gl, tmp_path):
    """Two workers; a row per student folder in name order; the rubric's points (a step it lists not is worth
    0) scaled to its total; a part not handed in costs its points as an error; each report as its reader
    reads it."""
    folder = students(tmp_path / "class", {
        "ann": {"diffuse.frag": "diffuse_own_names.frag", "blinn_phong.frag": "blinn_own_names.frag"},
        "ben": {"diffuse.frag": "diffuse_flipped.frag", "blinn.frag": "blinn_uses_phong.frag"},
        "cat": {"diffuse.frag": "diffuse_unclamped.frag"},
    })
    out = tmp_path / "out"
    out.mkdir()
    result = run_cli("grade", str(folder), "--rubric", str(RUBRIC), "--jobs", "2", "--json", "--csv",
                     str(out / "grades.csv"), "--junit-xml", str(out / "grade.xml"), "--gradescope",
                     str(out / "gradescope") + "/", code=1)
    rows = json.loads(result.stdout)               # the progress bar is on stderr: stdout is the JSON alone
    assert "grading" in result.stderr
    assert [r["submission"] for r in rows] == ["ann", "ben", "cat"]
    by = {r["submission"]: r for r in rows}
    assert (by["ann"]["verdict"], by["ann"]["score"], by["ann"]["max_score"]) == ("pass", 100, 100)
    for r in rows:      # the score is the listed steps' points passed, of 10, as a percentage
        worth = {t["name"]: t["max_points"] for t in r["tests"]}
        assert worth["diffuse: n_dot_l"] == 10 and worth["diffuse: diffuse"] == 20 and worth["diffuse: frag_color"] == 0
        assert r["score"] == pytest.approx(sum(t["points"] for t in r["tests"]))
    ben = by["ben"]
    assert (ben["first_failure"]["part"], ben["first_failure"]["step"], ben["first_failure"]["kind"]) == (
        "diffuse", "light_dir", "negated")
    assert ben["parts"][1]["file"].endswith("blinn.frag")          # the glob blinn*.frag found it
    assert not next(t for t in ben["tests"] if t["name"] == "blinn_phong: half_vector")["passed"]
    cat = by["cat"]
    assert not cat["compiled"] and cat["error"] == "blinn_phong: not submitted: no file matching 'blinn*.frag' in cat/"
    # normal and light_dir of diffuse, 10 each; n_dot_l unclamped; diffuse (20) right given the student's n_dot_l
    assert cat["score"] == 40
    assert cat["parts"][0]["compiled"] and cat["first_failure"]["step"] == "n_dot_l"

    with open(out / "grades.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [t["submission"] for t in table] == ["ann", "ben", "cat"]
    assert table[2]["score"] == "40" and table[2]["max_score"] == "100" and table[2]["compiled"] == "no"
    assert (table[2]["diffuse: normal"], table[2]["diffuse: n_dot_l"], table[2]["diffuse: diffuse"],
            table[2]["blinn_phong: specular"]) == ("10", "0", "20", "0")
    assert "not clamped" in table[1]["first_failure"] or "negation" in table[1]["first_failure"]

    root = ET.parse(out / "grade.xml").getroot()
    assert root.tag == "testsuites" and [s.tag for s in root] == ["testsuite"] * 3
    for suite, r in zip(root, rows):
        cases = suite.findall("testcase")
        assert suite.get("name") == r["submission"] and int(suite.get("tests")) == len(cases) == 17
        assert int(suite.get("failures")) == len(suite.findall("testcase/failure"))
        assert int(suite.get("errors")) == len(suite.findall("testcase/error"))
        assert len(suite.findall("testcase/failure")) + len(suite.findall("testcase/error")) == 17 - r["passed"]
    assert len(root[2].findall("testcase/error")) == 12          # cat's blinn_phong part: every step an error
    assert int(root.get("tests")) == 51 and int(root.get("failures")) + int(root.get("errors")) == sum(
        17 - r["passed"] for r in rows)
    # one results.json per submission, as Gradescope reads one per student
    assert sorted(p.name for p in (out / "gradescope").iterdir()) == ["ann", "ben", "cat"]
    for r in rows:
        results = json.loads((out / "gradescope" / r["submission"] / "results.json").read_text())
        assert results["score"] == r["score"] and len(results["tests"]) == 17
        assert all(set(t) == {"name", "score", "max_score", "status", "output"} for t in results["tests"])
    results = json.loads((out / "gradescope" / "cat" / "results.json").read_text())
    assert {t["status"] for t in results["tests"]} == {"passed", "failed"}
    step = next(t for t in results["tests"] if t["name"] == "diffuse: diffuse")
    assert (step["score"], step["max_score"], step["status"]) == (20, 20, "passed")
    assert "right, given your `NdotL`" in step["output"]

    # last, as the parser CI's reporters use reads it (the dev extra installs it; without, the rest has run)
    junitparser = pytest.importorskip("junitparser")
    parsed = junitparser.JUnitXml.fromfile(str(out / "grade.xml"))
    written = [(s.name, s.tests, s.failures, s.errors) for s in parsed]
    for s in parsed:
        s.update_statistics()                                           # counted again from the cases
    assert written == [(s.name, s.tests, s.failures, s.errors) for s in parsed]
    kinds = {c.name: type(c.result[0]).__name__ for s in parsed if s.name == "cat" for c in s if c.result}
    assert kinds["diffuse: n_dot_l"] == "Failure" and kinds["blinn_phong: normal"] == "Error"


def test_the_rubric_time_limit_stops_a_submission_and_timeout_overrides_it(gl, tmp_path):
    """One student's folder (a folder with a .frag in it, graded by a rubric): its shader loops for ever; the
    rubric's time_limit stops it, and --timeout, where given, is the limit instead."""
    (tmp_path / "submission").mkdir()
    (tmp_path / "submission" / "diffuse.frag").write_text(LOOP)
    (tmp_path / "rubric.toml").write_text("time_limit = 2\n[[part]]\nagainst = \"diffuse\"\nfile = \"diffuse.frag\"\n")
    for extra, said in (((), "longer than 2 s"), (("--timeout", "1"), "longer than 1 s")):
        (row,) = json.loads(run_cli("grade", str(tmp_path / "submission"), "--rubric", str(tmp_path / "rubric.toml"),
                                    "--json", *extra, code=1).stdout)
        assert row["submission"] == "submission" and row["score"] == 0 and said in row["error"], row["error"]


def test_jobs_give_the_same_rows_in_submission_order(gl, tmp_path):
    """Loose .frag files and students' folders side by side, graded by two workers (JSON) and by one (CSV on
    stdout, alone): the same rows and points, in name order, a worker lost to a driver crash replaced."""
    folder = students(tmp_path / "lab", {"b_student": {"mine.frag": "diffuse_doubled.frag"},
                                         "d_student": {"diffuse.frag": "diffuse_own_names.frag"},
                                         "e_student": {"a.frag": "diffuse_ab.frag", "b.frag": "diffuse_ab.frag"}})
    shutil.copy(STUDENTS / "diffuse_no_normalize.frag", folder / "a_loose.frag")
    shutil.copy(STUDENTS / "diffuse_ab.frag", folder / "c_loose.frag")
    (folder / "f_crash.frag").write_text(CRASH)
    rows = json.loads(run_cli("grade", str(folder), "--against", "diffuse", "--jobs", "2", "--json", code=1).stdout)
    assert [Path(r["submission"]).name for r in rows] == ["a_loose.frag", "b_student", "c_loose.frag", "d_student",
                                                          "e_student", "f_crash.frag"]
    # marks carried forward: a missing normalize costs normal, a doubled diffuse costs diffuse
    assert [r["score"] for r in rows] == [4, 4, 5, 5, 0, 0] and {r["max_score"] for r in rows} == {5}
    assert rows[4]["error"].startswith("2 files match '*.frag' (a.frag, b.frag)")    # which is the one? not guessed
    assert "crashed or hung" in rows[5]["error"] or "compile" in rows[5]["error"]   # a driver may reject it instead
    table = list(csv.reader(run_cli("grade", str(folder), "--against", "diffuse", "--jobs", "1", "--csv", "-",
                                    code=1).stdout.splitlines()))
    assert table[0] == ["submission", "compiled", "passed", "steps", "score", "max_score", "first_failure",
                        "normal", "light_dir", "n_dot_l", "diffuse", "frag_color"]
    assert [line[0] for line in table[1:]] == [r["submission"] for r in rows]
    assert [line[4] for line in table[1:]] == [str(r["score"]) for r in rows]
    assert [line[7:] for line in table[1:]] == [[str(t["points"]) for t in r["tests"]] for r in rows]
    assert table[3][6] == "" and "missing normalize()" in table[1][6]


def test_a_pool_hands_jobs_to_each_of_its_workers(gl):
    with WorkerPool(2) as pool:
        pids = dict(pool.run(lambda worker, _: worker.call("ping", {})[1]["pid"], range(4)))
    assert sorted(pids) == [0, 1, 2, 3] and len(set(pids.values())) == 2 and os.getpid() not in pids.values()


@pytest.mark.parametrize("rubric, message", [
    ("total = 10\nextra = 1\n[[part]]\nagainst = \"diffuse\"\n", "unknown key 'extra'"),
    ("[[part]]\nagainst = \"diffuse\"\nfiles = \"*.frag\"\n", "[[part]] 1: unknown key 'files'"),
    ("[[part]]\nagainst = \"diffuse\"\nsteps = { n_dot_h = 1 }\n", "steps.n_dot_h: diffuse's paper has no step"),
    ("[[part]]\nagainst = \"diffuse\"\nsteps = { normal = -1 }\n", "steps.normal = -1: points must be"),
    ("[[part]]\nagainst = \"nowhere\"\n", "against = \"nowhere\": no paper for 'nowhere'"),
    ("time_limit = 0\n[[part]]\nagainst = \"diffuse\"\n", "time_limit = 0: give a number above 0"),
    ("[[part]\nagainst = \"diffuse\"\n", "is not valid TOML"),
    ("total = 10\n", "give at least one [[part]] table"),
    ("[[part]]\nagainst = \"diffuse\"\nmap = { u_nosuch = \"lightDir\" }\n",
     "map.u_nosuch: diffuse's paper has no input or step 'u_nosuch'"),
])
def test_a_malformed_rubric_is_one_line_naming_the_key(tmp_path, rubric, message):
    (tmp_path / "rubric.toml").write_text(rubric)
    (tmp_path / "s.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    result = run_cli("grade", str(tmp_path / "s.frag"), "--rubric", str(tmp_path / "rubric.toml"), code=2)
    assert result.stderr.startswith("error: rubric.toml") and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, message", [
    (["--against", "diffuse", "--rubric", str(RUBRIC)], "--against and --rubric exclude each other"),
    ([], "give --against NAME or --rubric FILE"),
    (["--against", "diffuse", "--json", "--csv", "-"], "--json and --csv - both print on stdout"),
    (["--against", "diffuse", "--map", "u_nosuch=x"], "--map u_nosuch=…: diffuse's paper has no input or step"),
    (["--rubric", str(RUBRIC), "--map", "u_nosuch=x"], "--map u_nosuch=…: no part's paper (diffuse, blinn_phong)"),
])
def test_against_or_rubric_and_one_stdout(tmp_path, args, message):
    (tmp_path / "s.frag").write_text("void main() {}\n")
    result = run_cli("grade", str(tmp_path / "s.frag"), *args, code=2)
    assert result.stderr.startswith("error:") and message in result.stderr


def test_a_report_over_a_submission_is_refused(tmp_path):
    folder = students(tmp_path / "class", {"ann": {"diffuse.frag": "diffuse_own_names.frag"}})
    before = (folder / "ann" / "diffuse.frag").read_bytes()
    for option, path in (("--csv", folder / "ann" / "diffuse.frag"), ("--gradescope", folder / "ann" / "r.json")):
        result = run_cli("grade", str(folder), "--rubric", str(RUBRIC), option, str(path), code=2)
        assert result.stderr.startswith(f"error: {option} ") and "would write over ann's submission" in result.stderr
    assert (folder / "ann" / "diffuse.frag").read_bytes() == before and not (folder / "ann" / "r.json").exists()


def test_one_gradescope_file_for_several_submissions_is_refused_before_grading(tmp_path):
    """A results.json holds one student's score: several submissions need a folder, and nothing is graded."""
    folder = students(tmp_path / "class", {"ann": {"diffuse.frag": "diffuse_own_names.frag"},
                                           "ben": {"diffuse.frag": "diffuse_flipped.frag"}})
    result = run_cli("grade", str(folder), "--against", "diffuse", "--gradescope", str(tmp_path / "results.json"),
                     code=2)
    assert "is one results.json and 2 submissions are graded: give a folder" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "grading" not in result.stderr
    assert not (tmp_path / "results.json").exists()


def test_the_gradescope_autograder_script_grades_a_submission(gl, tmp_path):
    """examples/autograder/run_autograder as Gradescope runs it, its /autograder pointed at a temporary folder:
    the results.json it leaves is the rubric's score; a submission it cannot grade scores 0 with the reason."""
    command = Path(sys.executable).parent / "shaderdbg"
    if not command.is_file():
        pytest.skip(f"no shaderdbg command beside {sys.executable} (install the package: pip install -e .)")
    root = tmp_path / "autograder"
    (root / "source").mkdir(parents=True)
    shutil.copy(RUBRIC, root / "source" / "rubric.toml")
    students(root, {"submission": {"diffuse.frag": "diffuse_own_names.frag", "blinn_phong.frag": "blinn_phong.frag"}})
    script = ROOT / "examples" / "autograder" / "run_autograder"
    env = {**os.environ, "AUTOGRADER": str(root), "SHADERDBG": str(command)}
    done = subprocess.run(["bash", str(script)], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 100 and len(results["tests"]) == 17
    assert all(t["status"] == "passed" for t in results["tests"])
    for f in (root / "submission").iterdir():
        f.unlink()
    done = subprocess.run(["bash", str(script)], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 0 and results["output"].startswith("error: no .frag files")


def test_a_map_goes_to_the_parts_whose_paper_has_the_name(gl, tmp_path):
    """`--map u_light_diffuse=Ld` names diffuse's input (blinn_phong's paper has none of that name): the diffuse
    part is told it, the blinn_phong part is checked as without it, and ann still scores everything."""
    folder = tmp_path / "class"
    shutil.copytree(ROOT / "examples" / "class" / "ann", folder / "ann")
    (row,) = json.loads(run_cli("grade", str(folder), "--rubric", str(RUBRIC), "--map", "u_light_diffuse=Ld",
                                "--json").stdout)
    assert (row["submission"], row["score"], row["max_score"], row["verdict"]) == ("ann", 100, 100, "pass")
