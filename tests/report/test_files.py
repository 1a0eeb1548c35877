"""Report paths: a file that shaderdbg did not write is never replaced without --force, an input of the run
never, and every report format carries the mark by which a later run knows it as its own."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from shaderdbg.errors import UsageError
from shaderdbg.report import files, grades
from tests.conftest import run_cli

#: a row as grade makes one (``rubric_row``), the least the report formats read
ROW = {"submission": "a.frag", "compiled": True, "passed": 1, "steps": 1, "score": 1.0, "max_score": 1.0,
       "first_failure": None, "parts": [{"name": "a", "error": None, "first_failure": None}],
       "tests": [{"name": "diffuse", "passed": True, "error": False, "points": 1, "max_points": 1, "output": ""}]}


@pytest.mark.parametrize("name, text", [
    ("g.csv", lambda: grades.csv_text([ROW])),
    ("g.xml", lambda: grades.junit_xml([ROW], "t")),
    ("r.json", lambda: json.dumps(grades.gradescope([ROW]), indent=1)),
])
def test_each_report_format_is_marked_and_replaced_only_when_ours(tmp_path, name, text):
    path = tmp_path / name
    files.write_text(path, text())
    assert files.written_by_us(path)
    files.check_output(path, "--x")                      # ours: may be replaced
    path.write_text(path.read_text().replace("shaderdbg", "someone").replace("submission,", "student,"))
    assert not files.written_by_us(path)
    with pytest.raises(UsageError, match=r"^--x '.*' exists and was not written by shaderdbg"):
        files.check_output(path, "--x")
    files.check_output(path, "--x", force=True)


def test_bench_csv_header_is_a_mark():
    from shaderdbg.measure.bench import BenchRow
    assert ",".join(BenchRow.__dataclass_fields__).startswith(files.CSV_HEADERS)


def test_an_input_is_refused_even_with_force(tmp_path):
    rubric = tmp_path / "rubric.toml"
    rubric.write_text("x = 1\n")
    os.link(rubric, tmp_path / "hard.toml")
    for given in (rubric, tmp_path / "sub" / ".." / "rubric.toml", tmp_path / "hard.toml"):
        with pytest.raises(UsageError, match="is the rubric, read by this run"):
            files.check_output(given, "--csv", force=True, inputs={"the rubric": rubric})


def test_two_options_naming_one_file_are_refused(tmp_path):
    with pytest.raises(UsageError, match="--junit-xml '.*' is the file --csv writes too"):
        files.check_outputs({"--csv": tmp_path / "o", "--junit-xml": tmp_path / "." / "o"})


def test_odd_files_are_refused_without_blocking(tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)                                           # reading it would wait for a writer
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    (tmp_path / "loop").symlink_to(tmp_path / "loop")
    for odd in ("fifo", "dangling", "loop"):
        with pytest.raises(UsageError, match="not a regular file|was not written"):
            files.check_output(tmp_path / odd, "--csv")
    with pytest.raises(UsageError, match="is a folder"):
        files.check_output(tmp_path, "--csv")
    with pytest.raises(UsageError, match="name the file"):
        files.check_output(tmp_path / "x.jpg", "--image", png=True)


def _class(tmp_path: Path) -> Path:
    folder = tmp_path / "sub"
    folder.mkdir()
    (folder / "a.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n")
    return folder


@pytest.mark.parametrize("option", ["--csv", "--junit-xml", "--gradescope"])
def test_grade_refuses_a_users_file_before_it_grades(tmp_path, option):
    folder = _class(tmp_path)
    notes = tmp_path / "notes.frag"
    notes.write_text("my notes\n")
    result = run_cli("grade", str(folder), "--against", "diffuse", option, str(notes), code=2)
    assert result.stderr.startswith(f"error: {option} ") and "was not written by shaderdbg" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and notes.read_text() == "my notes\n"


def test_grade_never_writes_over_the_map_it_reads(tmp_path):
    folder = _class(tmp_path)
    map_file = tmp_path / "map.toml"
    map_file.write_text('u_light_direction = "u_light_direction"\n')
    before = map_file.read_bytes()
    for extra in ((), ("--force",)):
        result = run_cli("grade", str(folder), "--against", "diffuse", "--gradescope", str(map_file),
                         "--map-file", str(map_file), *extra, code=2)
        assert "is the map file (--map-file), read by this run" in result.stderr
    assert map_file.read_bytes() == before


def test_an_image_never_replaces_the_texture_it_reads(tmp_path):
    from PIL import Image
    texture = tmp_path / "t.png"
    Image.new("RGB", (2, 2)).save(texture)
    before = texture.read_bytes()
    result = run_cli("inspect", "diffuse", "--texture", f"u_tex={texture}", "--image", str(texture), "--force",
                     code=2)
    assert "is --texture u_tex, read by this run" in result.stderr and texture.read_bytes() == before


def test_a_large_results_json_is_still_known_as_ours(tmp_path):
    path = files.write_text(tmp_path / "results.json", json.dumps(grades.gradescope([ROW] * 3000), indent=1))
    assert path.stat().st_size > 1 << 16 and files.written_by_us(path)
