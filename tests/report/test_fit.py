"""Check and grade tables at 80 columns and narrower: every column printed (wrapped, never dropped or cut), by the
width rich is given (COLUMNS), not the terminal's."""

from __future__ import annotations

import re

import pytest
from click.testing import CliRunner
from rich import box
from rich.console import Console
from rich.table import Table

from shaderdbg.cli import cli
from shaderdbg.report.richfit import keep_whole
from shaderdbg.report.student import print_grades

#: a student's Blinn-Phong whose steps are sub-expressions and struct fields: long cells in the check table
HELPERS = """#version 330 core
struct Light { vec3 position; vec3 color; };
in vec3 v_normal;
in vec3 v_position;
uniform Light light;
uniform vec3 u_eye_position, u_ambient, u_diffuse_color, u_specular_color;
uniform float u_shininess;
out vec4 frag_color;

float lambertianReflectanceTerm(vec3 n, vec3 l) { return max(dot(n, l), 0.0); }

void main() {
    vec3 n = normalize(v_normal);
    vec3 l = normalize(light.position - v_position);
    vec3 v = normalize(u_eye_position - v_position);
    float d = lambertianReflectanceTerm(n, l);
    float s = d > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), u_shininess) : 0.0;
    frag_color = vec4(u_ambient * u_diffuse_color + d * light.color * u_diffuse_color
                      + s * light.color * u_specular_color, 1.0);
}
"""


def squeezed(text: str) -> str:
    """The text with every space and line break taken out: what a wrapped cell still holds."""
    return re.sub(r"[\s│]+", "", text)


def printed(renderable, width: int) -> str:
    console = Console(width=width, record=True, color_system=None)
    console.print(renderable)
    return console.export_text()


def columns(text: str) -> list[str]:
    """Each column's text, top to bottom, from a table drawn with ASCII borders."""
    cells = [line.split("|")[1:-1] for line in text.splitlines() if line.startswith("| ")]
    return ["".join(row[j] for row in cells) for j in range(len(cells[0]))]


def wide_table() -> tuple[Table, list[list[str]]]:
    rows = [["spec_power ((lambertCosine > 0.0 ? pow(halfwayCosine, shininessUniform) : 0.0))", "27",
             "0.99/1.6e-05", "shininess_8", "FAIL 999×"],
            ["n_dot_l (lambertCosine)", "25", "1.2e-07/7.9e-07", "highlight", "ok 15%"]]
    table = Table(box=box.ASCII)
    for header in ("variable", "line", "error/tolerance", "worst in", "verdict"):
        table.add_column(header, no_wrap=True)
    for row in rows:
        table.add_row(*row)
    return table, rows


@pytest.mark.parametrize("width", [200, 80, 60, 40])
def test_every_column_and_every_cell_is_printed_at_any_width(width):
    table, rows = wide_table()
    text = printed(keep_whole(table, "variable", "verdict"), width)
    assert max(map(len, text.splitlines())) <= width and "…" not in text
    shown = [squeezed(c) for c in columns(text)]
    assert len(shown) == 5
    for j, header in enumerate(("variable", "line", "error/tolerance", "worst in", "verdict")):
        # each column's header and cells, their characters in order (wrapped or folded, never cut)
        assert squeezed(header + "".join(row[j] for row in rows)) == shown[j], (header, text)


def test_kept_columns_stay_on_one_line_while_others_can_wrap():
    table, _ = wide_table()
    text = printed(keep_whole(table, "verdict", "line"), 80)
    assert "FAIL 999×" in text and "ok 15%" in text
    assert "shininess_8" in text        # a single word is never broken while a wider column can give room
    natural = printed(keep_whole(wide_table()[0], "verdict"), 200)
    assert len(natural.splitlines()) == len(printed(wide_table()[0], 200).splitlines())   # fits: as it was


@pytest.mark.parametrize("width", [80, 64])
def test_the_grade_table_keeps_its_columns(width):
    first = {"step": "spec_power", "line": 27, "diagnosis": "`sp` is the paper's `n_dot_h` to a fixed power 32",
             "probe": "shininess_8", "student": "sp", "kind": "exponent"}
    rows = [{"submission": "/a/rather/long/folder/of/the/class/students/ann_lastname/blinn_phong.frag",
             "compiled": True, "matched": 12, "passed": 11, "steps": 12, "score": 11, "max_score": 12,
             "verdict": "fail", "first_failure": first, "error": None,
             "parts": [{"name": "blinn_phong", "error": None, "first_failure": first}], "tests": []}]
    console = Console(width=width, record=True, color_system=None)
    print_grades(console, rows, "against the paper of blinn_phong")
    text = console.export_text()
    assert max(map(len, text.splitlines())) <= width and "…" not in text
    lines = text.splitlines()
    rule = next(i for i, line in enumerate(lines) if line.strip().startswith("──"))
    head = squeezed(" ".join(lines[:rule]))
    assert all(h in head for h in ("submission", "compiled", "matched", "passed", "score", "first", "divergence"))
    first = lines[rule + 1]       # the row's first line, below the header's rule
    assert re.search(r"/a/rather\S*\s+yes\s+12/12\s+11/12\s+11/12\s+spec_power", first), text
    assert "'shininess_8'" in text       # where the failure shows


@pytest.mark.parametrize("width", ["80", "60"])
def test_a_check_of_a_helper_heavy_shader_keeps_every_column(gl, tmp_path, monkeypatch, width):
    """COLUMNS decides (the test runner is no terminal): the table's columns and each step's verdict stay."""
    path = tmp_path / "helpers.frag"
    path.write_text(HELPERS)
    monkeypatch.setenv("COLUMNS", width)
    result = CliRunner().invoke(cli, ["check", str(path), "--against", "blinn_phong"], catch_exceptions=False)
    assert result.exit_code in (0, 1), result.stderr
    out = result.stdout
    assert max(map(len, out.splitlines())) <= int(width), out
    table = out.split("error/tolerance: absolute")[0].split("probe scenes")[-1]
    whole = squeezed(table)
    for header in ("variable", "line", "error/tolerance", "worstin", "verdict"):
        assert header in whole, table
    verdicts = re.findall(r"\b(ok|FAIL|missing|in an\s+expression)\b", table)
    assert len(verdicts) == 12, table     # one per step of blinn_phong's paper



def test_a_pass_with_a_large_error_somewhere_says_the_tolerance_is_per_pixel():
    """29.5 ULP at one pixel beside a 10.6 ULP budget at another reads as a failure unless the budget is per pixel."""
    from shaderdbg.compare.verdict import Verdict
    from shaderdbg.report.paper import whole_frame_text
    v = Verdict(passed=True, compared=256, worst=(3, 4), error_abs=2e-7, error_ulp=3.4, tolerance_abs=6.2e-7,
                tolerance_ulp=10.6, max_error_abs=1.7e-6, max_error_ulp=29.5)
    text = whole_frame_text(v)
    assert text.endswith(": ok") and "its own budget (the tolerance is per pixel" in text
    assert "the largest error, 1.7e-06, is at a pixel with a larger budget" in text
    assert "larger budget" not in whole_frame_text(Verdict(passed=True, compared=4, error_abs=1e-7,
                                                           tolerance_abs=5e-7, max_error_abs=1e-7))
