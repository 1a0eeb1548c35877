"""grade accounts for every entry of a class folder: a .frag in any case is a row, one that is no regular file
(a FIFO, a link to /dev/zero, a dangling link, a link loop) a row with its reason — never opened, so never a
wait — and whatever else is there is said to be left out, with why."""

from __future__ import annotations

import json
import os
from pathlib import Path

from shaderdbg.check import submissions
from tests.conftest import run_cli

GOOD = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"


def odd_class(folder: Path, graded: bool = True) -> Path:
    """A class folder holding every kind of entry a folder can hold (`graded`: with two shaders to check)."""
    folder.mkdir()
    os.mkfifo(folder / "fifo.frag")
    (folder / "zero.frag").symlink_to("/dev/zero")
    (folder / "loop.frag").symlink_to(folder / "loop.frag")
    (folder / "dangling.frag").symlink_to(folder / "nowhere.frag")
    (folder / "README.txt").write_text("notes\n")
    (folder / "alone.vert").write_text(GOOD)
    (folder / "empty").mkdir()
    (folder / ".git").mkdir()
    if graded:
        (folder / "UPPER.FRAG").write_text(GOOD)
        (folder / "bob").mkdir()
        (folder / "bob" / "Main.Frag").write_text(GOOD)
    return folder


def test_every_entry_is_a_submission_or_a_reason(tmp_path):
    folder = odd_class(tmp_path / "class")
    found = submissions.find((str(folder),))
    reasons = {Path(s.path).name: submissions.unfit(s.path) if not s.folder else s.pick("*.frag")[1]
               for s in found}
    assert reasons == {
        "UPPER.FRAG": None, "bob": None,
        "fifo.frag": "fifo.frag is a FIFO, not a shader file",
        "zero.frag": "zero.frag is a link to /dev/zero, a device, not a shader file",
        "loop.frag": "loop.frag is a symbolic link loop",
        "dangling.frag": f"dangling.frag is a link to '{folder / 'nowhere.frag'}', which does not exist"}
    assert {Path(p).name: why for p, why in found.skipped} == {
        "README.txt": "not a .frag or .vert", "empty": "no .frag or .vert in it",
        "alone.vert": "a vertex stage alone: put it in a student's folder with its .frag"}
    assert found[[s.name for s in found].index("bob")].pick("*.frag")[0].name == "Main.Frag"


def test_a_rubric_part_finds_its_file_in_any_case_and_a_fifo_is_its_reason(tmp_path):
    student = tmp_path / "ann"
    student.mkdir()
    (student / "DIFFUSE.FRAG").write_text(GOOD)
    os.mkfifo(student / "phong.frag")
    (sub,) = submissions.find((str(student),), whole_folder=True)
    assert sub.pick("diffuse.frag")[0].name == "DIFFUSE.FRAG"
    fifo, why = sub.pick("phong.frag")
    assert why is None and submissions.unfit(fifo) == "phong.frag is a FIFO, not a shader file"


def test_a_big_file_is_refused_before_it_is_read(tmp_path):
    big = tmp_path / "big.frag"
    big.write_bytes(b"a" * (submissions.MAX_BYTES + 1))
    assert "1 MiB at most" in submissions.unfit(big)


def test_grade_rows_the_odd_files_and_says_what_it_left_out(gl, tmp_path):
    folder = odd_class(tmp_path / "class", graded=False)       # only the unreadable rows: no check to run
    result = run_cli("grade", str(folder), "--against", "diffuse", "--json", "--jobs", "1", code=1)
    rows = {Path(r["submission"]).name: r for r in json.loads(result.stdout)}
    assert sorted(rows) == ["dangling.frag", "fifo.frag", "loop.frag", "zero.frag"]
    assert rows["fifo.frag"]["error"] == "fifo.frag is a FIFO, not a shader file"
    assert rows["zero.frag"]["score"] == 0 and "/dev/zero" in rows["zero.frag"]["error"]
    said = [line for line in result.stderr.splitlines() if line.startswith("not graded:")]
    assert len(said) == 3 and any("README.txt: not a .frag or .vert" in line for line in said)
