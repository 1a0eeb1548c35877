"""The command line's grading: every student's shader in a folder checked against a paper, one summary table."""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import click

from ..errors import UsageError
from .common import console

#: seconds a worker may take to start (interpreter, imports, its GL context) before a submission is timed
STARTUP_S = 60.0


def map_options(command):
    """--map PAPER=STUDENT (repeatable) and --map-file F.toml: names the correspondence is told."""
    command = click.option("--map-file", metavar="F.toml", type=click.Path(dir_okay=False),
                           help="A TOML table of PAPER = \"STUDENT\" names (--map wins over it).")(command)
    return click.option("--map", "maps", multiple=True, metavar="PAPER=STUDENT",
                        help="The student's name for a paper input or step (overrides what is found).")(command)


@click.command()
@click.argument("paths", nargs=-1, required=True, metavar="FOLDER|PATH...")
@click.option("--against", metavar="NAME", help="The bundled shader whose paper every submission should match "
                                                "(a point a step).")
@click.option("--rubric", type=click.Path(dir_okay=False), metavar="rubric.toml",
              help="The papers, each submission's files and the points per step (instead of --against).")
@map_options
@click.option("--jobs", "-j", type=click.IntRange(min=1), metavar="N",
              help="Worker processes, one GL context each [default: one per CPU, at most one per submission].")
@click.option("--json", "as_json", is_flag=True, help="Print a JSON list of rows on stdout instead of the table.")
@click.option("--csv", "csv_file", metavar="FILE|-", help="Also write CSV: a row per submission, a column per "
              "step's points (- : on stdout, instead of the table).")
@click.option("--junit-xml", type=click.Path(dir_okay=False), metavar="FILE",
              help="Also write JUnit XML: a test suite per submission, a test case per step.")
@click.option("--gradescope", type=click.Path(dir_okay=False), metavar="FILE",
              help="Also write Gradescope's results.json: the score and a test per step.")
@click.option("--force", is_flag=True, help="Let --csv, --junit-xml and --gradescope replace a file that shaderdbg "
              "did not write (never an input: the rubric, the map file, a submission).")
@click.option("--timeout", type=click.FloatRange(min=0, min_open=True), metavar="SECONDS",
              help="The most one submission may take [default: the rubric's time_limit, else 60]; one that "
              "crashes or hangs the GL driver fails its own row and the grading goes on.")
def grade(paths, against, rubric, maps, map_file, jobs, as_json, csv_file, junit_xml, gradescope, force, timeout):
    """Check every student's shaders against the paper, whatever they name things, and score them.

    A submission is a .frag given, each .frag in a folder given, or a
    student's folder (a subfolder holding a .frag or .vert: its row is
    named by the folder; with --rubric, a folder with a .frag or .vert
    in it is one student's). Each is checked as `check PATH --against
    NAME` does: its inputs, uniforms and steps matched to the paper's by
    name or by value, each step judged in every probe scene. One row per
    submission: did it compile, how many of the paper's steps were found
    and how many pass, the first step that diverges with its line and
    diagnosis, the score. A submission that does not compile, is empty,
    binary, not UTF-8 or over 1 MiB costs its row, not the batch, and so does one
    that crashes or hangs the GL driver: submissions are checked in
    worker processes (--jobs), each replaced when lost. --csv,
    --junit-xml and --gradescope also write what spreadsheets, CI and
    Gradescope read; an existing file there is replaced only when
    shaderdbg wrote it (or with --force), and never the rubric, the map
    file or a submission. Exit 1 when a submission fails.

    Example:

        shaderdbg grade examples/lab --against diffuse

        shaderdbg grade submissions/ --rubric examples/rubric.toml --jobs 2 --csv grades.csv

        shaderdbg grade a.frag b.frag --against diffuse --map u_light_direction=lightDir

        shaderdbg grade submission/ --rubric rubric.toml --gradescope results/results.json --junit-xml grade.xml
    """
    from ..check import rubric as rubrics  # loaded when the command runs: cold start-up
    from ..check import submissions
    from ..check.names import parse_maps
    from ..report.files import check_outputs
    from ..serve.pool import WorkerPool
    if (against is None) == (rubric is None):
        raise UsageError("give --against NAME or --rubric FILE" if against is None else
                         "--against and --rubric exclude each other: the rubric names its papers.")
    if as_json and csv_file == "-":
        raise UsageError("--json and --csv - both print on stdout: write the CSV to a file.")
    given = parse_maps(maps, map_file)
    plan = rubrics.load_rubric(rubric, given) if rubric else rubrics.against(against, given)
    subs = submissions.find(paths, whole_folder=rubric is not None)
    for entry, why in subs.skipped:      # every entry given is a row or said here
        click.echo(f"not graded: {entry}: {why}", err=True)
    reports = {"--csv": csv_file, "--junit-xml": junit_xml, "--gradescope": gradescope}
    submissions.refuse_reports(reports, subs)
    check_outputs(reports, force=force, inputs={"the rubric (--rubric)": rubric, "the map file (--map-file)": map_file})
    limit = timeout or plan.time_limit or 60.0
    rows: list = [None] * len(subs)
    with WorkerPool(min(jobs or os.cpu_count() or 1, len(subs)), timeout=limit) as pool, \
            click.progressbar(length=len(subs), label="grading", file=sys.stderr) as bar:
        for i, row in pool.run(lambda worker, sub: _grade_one(worker, sub, plan, limit), subs):
            rows[i] = row
            bar.update(1)
    _report(rows, plan, rubric, against, as_json, csv_file, junit_xml, gradescope)
    if any(r["verdict"] != "pass" for r in rows):
        sys.exit(1)     # the documented code: a check did not hold


def _grade_one(worker, sub, plan, limit: float) -> dict:
    """One submission's row: each rubric part's file picked, looked at, and checked on the worker, within the
    submission's time limit."""
    from ..check.submissions import unfit
    from ..report.grades import rubric_row
    from ..report.student import grade_row
    from ..serve.worker import WorkerLost
    try:    # a worker just started (or replaced) makes its GL context first: not the submission's time
        worker.call("ping", {}, timeout=max(limit, STARTUP_S))
    except WorkerLost as e:
        return rubric_row(sub.name, plan, [(None, grade_row(sub.name, None, e.message))] * len(plan.parts))
    deadline, parts = time.monotonic() + limit, []
    for k, part in enumerate(plan.parts):
        file, why = sub.pick(part.file, only_part=len(plan.parts) == 1)
        vert = None
        if why is None and part.vert is not None and (sub.folder or not part.vert_optional):
            vert, missing = sub.pick(part.vert)
            why = None if missing and part.vert_optional else missing
        why = why or unfit(file) or (vert and unfit(vert)) or None
        left = limit if k == 0 else round(deadline - time.monotonic(), 1)
        if why is None and left <= 0:
            why = f"not checked: the submission's {limit:g} s were spent"
        if why is not None:
            parts.append((str(file) if file else None, grade_row(sub.name, None, why)))
            continue
        args = {"submission": str(file), "against": part.against, "maps": part.map, "vert": vert and str(vert)}
        try:
            status, row = worker.call("grade", args, timeout=left)
        except WorkerLost as e:
            status, row = "error", {"error": f"the GL driver crashed or hung on it: {e.message}"}
        parts.append((str(file), row if status == "ok" else grade_row(sub.name, None, row["error"])))
    return rubric_row(sub.name, plan, parts)


def _report(rows, plan, rubric, against, as_json, csv_file, junit_xml, gradescope) -> None:
    """The rows on stdout (the table, JSON or CSV) and in the report files asked for."""
    from ..report import grades, student
    title = (f"against the paper of {against}" if rubric is None else
             f"graded by {Path(rubric).name} ({', '.join(p.against for p in plan.parts)})")
    _write(junit_xml, lambda: grades.junit_xml(rows, f"shaderdbg grade {title}"))
    _write(gradescope, lambda: json.dumps(grades.gradescope(rows), indent=1))
    if csv_file == "-":
        click.echo(grades.csv_text(rows), nl=False)
    else:
        _write(csv_file, lambda: grades.csv_text(rows))
    if as_json:
        click.echo(json.dumps(rows))
    elif csv_file != "-":
        student.print_grades(console(), rows, title)


def _write(path: str | None, text) -> None:
    """Write a report file (the text made only when asked for; the path checked before the grading).

    Raises:
        UsageError: the file cannot be written.
    """
    if path is not None:
        from ..report.files import write_text
        write_text(path, text())
