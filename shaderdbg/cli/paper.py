"""The command line's paper commands: check and tangent , and inspect's --paper."""

from __future__ import annotations

import dataclasses
import json
import os
import sys

import click

from ..errors import UsageError
from .common import console, watchable
from .grade import MARKING, map_options

RENDERER = click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
                        help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")


def _progress_bar():
    """A rich progress bar on stderr, and the callback that drives it."""
    # loaded when the command runs: cold start-up
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    err = console(stderr=True)
    bar = Progress(TextColumn("checking"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                   TextColumn("{task.description}"), console=err, transient=True, disable=not err.is_terminal)
    task = bar.add_task("", total=None)

    def advance(done: int, total: int, what: str) -> None:
        bar.update(task, completed=done, total=total, description=what)
    return bar, advance


@watchable(lambda p: list(p["shaders"]) + ([p["vert"]] if p.get("vert") else []))
@click.command()
@click.argument("shaders", nargs=-1, metavar="[NAME|PATH]...")
@click.option("--against", metavar="NAME",
              help="Check PATH, an edited copy of a bundled shader, against NAME's paper (a .vert PATH: "
                   "a copy of NAME's vertex stage, checked with the fragment PATHs or NAME's own).")
@click.option("--vert", metavar="PATH", help="With --against: the vertex stage of the fragment PATHs (a copy of "
              "NAME's, as a .vert PATH is).")
@RENDERER
@click.option("--timings", is_flag=True,
              help="Say where the time went: compile, draw, readback, paper (stderr; 'timings' in --json).")
@click.option("--fail-fast", is_flag=True, help="Stop checking a shader at its first step that diverges.")
@click.option("--jobs", "-j", type=click.IntRange(min=1), metavar="N",
              help="Worker processes, one GL context each (default: one per CPU, at most one per shader).")
@click.option("--precision", metavar="mediump=fp16", help="Capture every step as a phone's 16-bit GPU computes "
              "mediump: the table says which steps move off the paper, and by how much.")
@map_options
@MARKING
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of tables.")
def check(shaders, against, vert, renderer, timings, fail_fast, jobs, precision, maps, map_file, marking, as_json):
    """Check every named step of bundled shaders against its values on paper.

    Each step is captured on the GPU in the shader's default scene and its
    probe scenes (swept inputs, grazing light, light behind the surface, a
    spot's edge…) and set beside a numpy reference whose tolerance comes
    from the GLSL 4.60 precision rules. Per step: its line, the worst error
    and its tolerance (ULP and absolute), the verdict. A failing shader names
    the first step, in source order, that diverges: its line, the probe and
    the pixels (the vertices, in a vertex stage: a pair's vertex steps are
    checked per vertex first, then its fragment steps per pixel, interpolated
    on paper too). A copy's step is also judged as the paper's operation on
    the copy's own values of its operands: the first failure is the first
    step wrong given what came before it (the mistake's line), and a later
    step right given it says so ("right, given your `L`"); --marking strict
    judges each value against the paper's own chain only. Without NAME, every
    bundled shader, split over one worker
    process per CPU. Exit 1 when a step fails.

    Example:

    \b
        shaderdbg check
        shaderdbg check phong spot_light --timings
        shaderdbg check my_phong.frag --against phong --json
        shaderdbg check my_phong.frag --against phong --fail-fast
        shaderdbg check my_phong.frag --against phong --marking strict
        shaderdbg check lab.frag --against diffuse --map u_light_direction=lightDir
        shaderdbg check my_phong.frag --against phong --watch
        shaderdbg check my_bump.vert --against bump_point
        shaderdbg check my_gouraud.vert my_gouraud.frag --against gouraud
        shaderdbg check my_gouraud.frag --vert my_gouraud.vert --against gouraud
        shaderdbg check point_light --precision mediump=fp16
    """
    from ..check.run import Checker  # loaded when the command runs: cold start-up
    from ..check.steps import bundled_with_papers
    from ..check.verdicts import Timings
    from ..check.targets import targets as targets_of
    from ..pipeline.inspector import Inspector
    from ..report import paper as paperview
    if against is not None and not shaders:
        raise UsageError("--against NAME checks a shader file against NAME's paper: give the file, "
                         "e.g. shaderdbg check my.frag --against phong.")
    if vert is not None and against is None:
        raise UsageError("--vert PATH is the vertex stage of a copy checked against a pair's paper: give "
                         "--against NAME too, e.g. shaderdbg check my.frag --vert my.vert --against gouraud.")
    targets = targets_of(list(shaders or bundled_with_papers()), against, vert)
    if maps or map_file:
        from ..check.names import parse_maps
        given = parse_maps(maps, map_file)
        targets = [dataclasses.replace(t, map=given) for t in targets]
    targets = [dataclasses.replace(t, marking=marking) for t in targets]
    measured = Timings() if timings else None
    jobs = min(jobs or os.cpu_count() or 1, len(targets))
    bar, advance = _progress_bar()
    with bar:
        if jobs > 1:
            from ..check import pool as checkpool
            checks = checkpool.run(targets, jobs, renderer, advance, measured, fail_fast, precision)
        else:
            checks = Checker(Inspector(renderer), advance, measured, fail_fast, precision).run(targets)
    if as_json:
        click.echo(json.dumps(paperview.check_json(checks, measured)))
    else:
        out = console()
        for c in checks:
            paperview.print_check(out, c)
    if measured is not None:
        console(stderr=True).print(paperview.timings_text(measured, len(checks)), highlight=False)
    if not all(c.passed for c in checks):
        sys.exit(1)     # the documented code: a check did not hold


@click.command()
@click.argument("vertices", nargs=3, metavar="V1 V2 V3")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of the steps.")
def tangent(vertices, as_json):
    """Work out a triangle's tangent space step by step, as the lab handout does.

    Each vertex is x,y,z:u,v (its position and texture coordinate). Prints the
    edge vectors E21 and E31, T, N, B and the world-to-tangent matrix M_wt
    (rows T, B, N), then the handout's per-triangle formula — corrected, and
    as printed, where its copy-paste slip makes the determinant 0 (Inf, NaN).
    Put -- before vertices that start with a minus sign.

    Example:

    \b
        shaderdbg tangent 0,20,0:0,0 20,20,0:1,0 0,0,0:0,1
        shaderdbg tangent --json -- -1,0,0:0,0 1,0,0:1,0 0,1,0:0,1
    """
    # loaded when the command runs: cold start-up
    from ..compare.paper.tangent import face_tangent, parse_vertex, triangle_tangent
    from ..report import paper as paperview
    v1, v2, v3 = (parse_vertex(v) for v in vertices)
    face = face_tangent(v1, v2, v3)
    formula, printed = triangle_tangent(v1, v2, v3), triangle_tangent(v1, v2, v3, as_printed=True)
    if as_json:
        click.echo(json.dumps(paperview.tangent_json(face, formula, printed)))
    else:
        for line in paperview.tangent_lines(face, formula, printed):
            click.echo(line)


def paper_first(shader: str | None, variable: str) -> None:
    """inspect --paper refuses before it renders: the shader needs a paper, the variable a step in it.

    Raises:
        UsageError: no paper for `shader`, or `variable` is not one of its named steps.
    """
    if shader is None:          # named by a scene file: print_paper checks once it is known
        return
    from ..check.steps import named_steps  # loaded when the command runs: cold start-up
    from ..compare import paper
    paper.paper_of(shader)
    steps = [s.variable for s in named_steps(shader)]
    if variable not in steps:
        raise UsageError(f"`{variable}` is not a named step of {shader}'s paper (steps: {', '.join(steps)}).")


def print_paper(insp, pixels, as_json: bool) -> dict | None:
    """inspect --paper: the paper's value beside the GPU's (the JSON part, or a table printed).

    Raises:
        UsageError: the shader is not a bundled one with a paper, or the variable is not a paper step.
    """
    from ..compare import paper  # loaded when the command runs: cold start-up
    from ..report import paper as paperview
    steps = paper.evaluate(insp.shader, paper.Inputs.of_inspection(insp))
    if insp.variable not in steps.steps:
        raise UsageError(f"`{insp.variable}` is not a named step of {insp.shader}'s paper "
                         f"(steps: {', '.join(steps.steps)}).")
    step = paperview.paper_run(steps.runs(insp.variable), insp.plan.probe.hit)
    if as_json:
        return paperview.paper_json(insp, step, pixels)
    paperview.print_side_by_side(console(), insp, step, pixels)
    return None
