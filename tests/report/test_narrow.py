"""Reports at 80 columns and from a deep checkout: names, verdicts and headers are never cut."""

from __future__ import annotations

import json
import re
import shutil

from shaderdbg import resources
from tests.conftest import SHADERS, WIDTH
from tests.conftest import run_cli as run


def deep(tmp_path, *names):
    """Copies of tests/shaders/legacy files in a folder far longer than 80 characters."""
    folder = tmp_path.joinpath(*["a_rather_long_folder_name"] * 6)
    folder.mkdir(parents=True)
    for name in names:
        shutil.copy(SHADERS / "legacy" / name, folder / name)
    return folder


def test_reports_are_laid_out_at_the_fixed_test_width(gl, tmp_path):
    """conftest pins rich's width: a report's first line holds a path of 200+ characters whole."""
    folder = deep(tmp_path, "bump_map.frag")
    path = str(folder / "bump_map.frag")
    assert 200 < len(path) < WIDTH - 60
    first = run("inspect", "diffuse", "--shader", path, "--at", "0,0", "--size", "2x2").stdout.splitlines()[0]
    assert path in first


def test_a_pairs_stage_line_is_whole_at_80_columns_from_a_deep_folder(gl, tmp_path, monkeypatch):
    """The vertex stage's translation is titled by the file's name, not its path."""
    monkeypatch.setenv("COLUMNS", "80")
    folder = deep(tmp_path, "bump_map.frag", "bump_map.vert")
    table = run("inspect", "diffuse", "--shader", str(folder / "bump_map.frag"), "--vert",
                str(folder / "bump_map.vert"), "--size", "4x2", "--at", "0,0").stdout
    assert "bump_map.vert: translated from GLSL 110" in table


def test_vars_names_are_whole_at_80_columns(monkeypatch):
    """Every name `vars` lists can be copied from the table as it is printed at 80 columns."""
    names = [r["name"] for r in json.loads(run("vars", "--shader", "light_review", "--json").stdout)["variables"]]
    assert any(len(n) > 16 for n in names)
    monkeypatch.setenv("COLUMNS", "80")
    table = run("vars", "--shader", "light_review").stdout
    assert max(map(len, table.splitlines())) <= 80 and "…" not in table
    listed = {line.split()[0] for line in table.splitlines()[4:] if line.strip()}
    assert set(names) <= listed


def test_a_failing_check_verdict_is_whole_at_80_columns(gl, tmp_path, monkeypatch):
    """A planted bug's FAIL and how much of the budget it used, and no header cut with an ellipsis."""
    path = tmp_path / "gray.frag"
    path.write_text(resources.bundled_text("grayscale.frag").replace("0.587", "0.578"))
    monkeypatch.setenv("COLUMNS", "80")
    out = run("check", str(path), "--against", "grayscale", code=1).stdout
    table = out.split("FAIL:")[0]        # the sentence after the table elides a long pixel list on purpose
    assert re.search(r"FAIL \d+(%|×)", table) and "…" not in table
    assert "ULP" in out and "verdict" in out


def test_vertex_tables_keep_their_headers_at_80_columns(gl, monkeypatch):
    """A legacy vertex stage's five attributes: every header printed whole, none cropped."""
    monkeypatch.setenv("COLUMNS", "80")
    out = run("inspect", "n", "--vert", str(SHADERS / "legacy" / "bump_map.vert"), "--mesh", "triangle").stdout
    assert "…" not in out and max(map(len, out.splitlines())) <= 80
    for header in ("gl_Vertex", "gl_Normal", "gl_Color", "gl_MultiTexCoord0", "tangent"):
        assert header in out
