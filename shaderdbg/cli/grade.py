"""The command line's grading: every student's shader in a folder checked against a paper, one summary table."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from ..errors import CompileError, ShaderDbgError, UsageError
from .common import console


def map_options(command):
    """--map PAPER=STUDENT (repeatable) and --map-file F.toml: names the correspondence is told."""
    command = click.option("--map-file", metavar="F.toml", type=click.Path(dir_okay=False),
                           help="A TOML table of PAPER = \"STUDENT\" names (--map wins over it).")(command)
    return click.option("--map", "maps", multiple=True, metavar="PAPER=STUDENT",
                        help="The student's name for a paper input or step (overrides what is found).")(command)


def submissions(paths: tuple[str, ...]) -> list[Path]:
    """The fragment shaders to grade: the files given, and every .frag in a folder given (sorted).

    Raises:
        UsageError: a path that does not exist, or nothing to grade.
    """
    out: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            out += sorted(f for f in p.iterdir() if f.suffix == ".frag" and f.is_file())
        elif p.is_file():
            out.append(p)
        else:
            raise UsageError(f"'{p}' is neither a shader file nor a folder.")
    if not out:
        raise UsageError(f"no .frag files to grade in {', '.join(paths)}.")
    return out


@click.command()
@click.argument("paths", nargs=-1, required=True, metavar="FOLDER|PATH...")
@click.option("--against", metavar="NAME", required=True, help="The bundled shader whose paper every submission "
                                                                "should match.")
@map_options
@click.option("--json", "as_json", is_flag=True, help="Print a JSON list of rows on stdout instead of the table.")
@click.option("--junit-xml", type=click.Path(dir_okay=False), metavar="FILE",
              help="Also write JUnit XML: a test suite per submission, a test case per step.")
@click.option("--gradescope", type=click.Path(dir_okay=False), metavar="FILE",
              help="Also write Gradescope's results.json: the score and a test per step.")
def grade(paths, against, maps, map_file, as_json, junit_xml, gradescope):
    """Check every student's fragment shader in a folder against a paper, whatever it names things.

    Each .frag is checked as `check PATH --against NAME` does: its inputs,
    uniforms and steps matched to the paper's by name or by value, each
    step judged in every probe scene. One row per submission: did it
    compile, how many of the paper's steps were found and how many pass,
    the first step that diverges with its line and diagnosis. A shader that
    does not compile costs its row, not the batch. --junit-xml and
    --gradescope also write what CI and Gradescope read. Exit 1 when a
    submission fails.

    Example:

        shaderdbg grade examples/lab --against diffuse

        shaderdbg grade submissions/ --against blinn_phong --json

        shaderdbg grade a.frag b.frag --against diffuse --map u_light_direction=lightDir

        shaderdbg grade submission/ --against diffuse --gradescope results/results.json --junit-xml grade.xml
    """
    from ..check.names import parse_maps  # loaded when the command runs: cold start-up
    from ..check.run import Checker
    from ..check.targets import Target, paper_name
    from ..pipeline.inspector import Inspector
    from ..report import grades, student
    paper_name(against, None)
    given = parse_maps(maps, map_file)
    files = submissions(paths)
    inspector, rows = Inspector(), []
    with click.progressbar(files, label="grading", file=sys.stderr) as bar:
        for f in bar:
            try:
                (checked,) = Checker(inspector).run([Target(str(f), against, map=given)])
                rows.append(student.grade_row(str(f), checked))
            except CompileError as e:
                rows.append(student.grade_row(str(f), None, f"does not compile: {e.message}"))
            except ShaderDbgError as e:
                rows.append(student.grade_row(str(f), None, e.message))
    _write(junit_xml, lambda: grades.junit_xml(rows, against))
    _write(gradescope, lambda: json.dumps(grades.gradescope(rows), indent=1))
    if as_json:
        click.echo(json.dumps(rows))
    else:
        student.print_grades(console(), rows, against)
    if any(r["verdict"] != "pass" for r in rows):
        sys.exit(1)     # the documented code: a check did not hold


def _write(path: str | None, text) -> None:
    """Write a report file (the text made only when asked for).

    Raises:
        UsageError: the file cannot be written.
    """
    if path is None:
        return
    try:
        Path(path).write_text(text())
    except OSError as e:
        raise UsageError(f"cannot write {path}: {e.strerror or e}.") from None
