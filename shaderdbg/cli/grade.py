"""The command line's grading: every student's shader in a folder checked against a paper, one summary table."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from ..errors import UsageError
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
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), default=60.0, show_default=True,
              metavar="SECONDS", help="The most one submission may take; one that crashes or hangs the GL "
              "driver fails its own row and the grading goes on.")
def grade(paths, against, maps, map_file, as_json, junit_xml, gradescope, timeout):
    """Check every student's fragment shader in a folder against a paper, whatever it names things.

    Each .frag is checked as `check PATH --against NAME` does: its inputs,
    uniforms and steps matched to the paper's by name or by value, each
    step judged in every probe scene. One row per submission: did it
    compile, how many of the paper's steps were found and how many pass,
    the first step that diverges with its line and diagnosis. A shader that
    does not compile costs its row, not the batch, and so does one that
    crashes or hangs the GL driver: every submission is checked in a
    worker process, replaced when lost. --junit-xml and
    --gradescope also write what CI and Gradescope read. Exit 1 when a
    submission fails.

    Example:

        shaderdbg grade examples/lab --against diffuse

        shaderdbg grade submissions/ --against blinn_phong --json

        shaderdbg grade a.frag b.frag --against diffuse --map u_light_direction=lightDir

        shaderdbg grade submission/ --against diffuse --gradescope results/results.json --junit-xml grade.xml
    """
    from ..check.names import parse_maps  # loaded when the command runs: cold start-up
    from ..check.targets import paper_name
    from ..report import grades, student
    from ..serve.worker import Worker, WorkerLost
    paper_name(against, None)
    given = parse_maps(maps, map_file)
    files = submissions(paths)
    worker, rows = Worker(timeout=timeout), []
    try:
        with click.progressbar(files, label="grading", file=sys.stderr) as bar:
            for f in bar:
                try:
                    status, row = worker.call("grade", {"submission": str(f), "against": against, "maps": given})
                except WorkerLost as e:
                    status, row = "error", {"error": f"the GL driver crashed or hung on it: {e.message}"}
                rows.append(row if status == "ok" else student.grade_row(str(f), None, row["error"]))
    finally:
        worker.close()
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
