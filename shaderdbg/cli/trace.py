"""The tracing commands: trace (a pixel's whole run), coverage and where (maps of the frame's runs)."""

from __future__ import annotations

import json

import click

from .. import guard
from ..errors import UsageError
from ..pipeline.inspector import Inspector
from ..scene.spec import parse_point
from .common import DEFAULT_SHADER, console, run_inputs, scene_kwargs, scene_options, timeout_option, vertex_options

_RENDERER = click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
                         help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")
_CAPACITY = click.option("--capacity", type=click.IntRange(min=16), metavar="WORDS",
                         help="Log words per pixel (default 65536 for --at pixels; for a frame, what the "
                              "longest run needs, within 64 MiB). A run that does not fit is reported as overflow.")


@click.command()
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@scene_options
@click.option("--at", "at", multiple=True, metavar="X,Y",
              help="The pixel to trace (GL window coordinates, origin bottom-left); default the frame's centre.")
@click.option("--source", "as_source", is_flag=True,
              help="Show the shader's source with each line's values at the pixel beside it.")
@click.option("--only", metavar="VAR", help="Only the steps that assign VAR.")
@click.option("--from", "first", type=int, metavar="LINE", help="Only steps on this line or after.")
@click.option("--to", "last", type=int, metavar="LINE", help="Only steps on this line or before.")
@_CAPACITY
@_RENDERER
@vertex_options("Your vertex shader: the fragments are drawn on its mesh (each pixel's log is the fragment "
                "the framebuffer keeps, its interpolated inputs first).")
@click.option("--vertex-index", "vertex_index", type=click.IntRange(min=0), metavar="N",
              help="Trace the vertex shader's run for vertex N instead of a pixel's.")
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file; options given here win over it.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a table.")
@timeout_option
def trace(shader, sets, vary, vary_y, texture, size, at, as_source, only, first, last, capacity, renderer,
          vert, mesh, detail, vertex_lists, vertex_index, scene_file, as_json,
          timeout):
    """Show every step a pixel's fragment ran: each statement, loop iteration, branch taken, call,
    return and discard, with the value it produced — recorded on the GL driver in one draw.

    Example:

        shaderdbg trace --at 32,32

        shaderdbg trace --shader spot_light --at 10,20 --source

        shaderdbg trace --shader my.frag --set v_uv=0.25,0.5 --at 0,0 --only acc --json

        shaderdbg trace --vert gouraud.vert --vertex-index 2
    """
    from ..report import trace as report  # loaded when the command runs: cold start-up
    if shader is None and scene_file is None and (vert is None or vertex_index is None):
        shader = DEFAULT_SHADER
    if vertex_index is not None and at:
        raise UsageError("give --at (a pixel) or --vertex-index (a vertex), not both.")
    staged = {"vert": vert, "mesh": mesh, "detail": detail, "stage": "vertex" if vertex_index is not None else None,
              "vertex": vertex_index}
    if vertex_lists:
        from ..pipeline.vertex import parse_vertex_option  # loaded when the command runs: cold start-up
        staged["vertices"] = parse_vertex_option(vertex_lists)
    points = [parse_point(p) for p in at]
    guard.run_guarded(timeout)
    traced = Inspector(renderer).trace(shader, at=points or "centre", **scene_kwargs(sets, vary, vary_y, texture, size),
                                       scene=scene_file, capacity=capacity, **staged)
    points = traced.pixels
    if only is not None and not any(s.name == only for x, y in points for s in traced.steps(x, y)):
        names = sorted({s.name for x, y in points for s in traced.steps(x, y) if s.kind in ("assign", "input")})
        raise UsageError(f"no step assigns '{only}' at {_pixels(points)} (assigned: {', '.join(names)}).")
    chosen = {p: report.select(traced.steps(*p), only, first, last) for p in points}
    if as_json:
        docs = [report.trace_json(traced, x, y, chosen[(x, y)]) for x, y in points]
        click.echo(json.dumps(docs[0] if len(docs) == 1 else {"traces": docs}))
        return
    out = console()
    for x, y in points:
        (report.print_source if as_source else report.print_trace)(out, traced, x, y, chosen[(x, y)])


@click.command()
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@scene_options
@click.option("--image", type=click.Path(dir_okay=False), help="Write the steps executed per pixel as a PNG.")
@click.option("--force", is_flag=True, help="Let --image replace a file that shaderdbg did not write.")
@_CAPACITY
@_RENDERER
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file; options given here win over it.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of tables.")
@timeout_option
def coverage(shader, sets, vary, vary_y, texture, size, image, force, capacity, renderer, scene_file, as_json,
             timeout):
    """Map which lines ran at which pixels and how often, the side each branch took, loop trip
    counts and the steps each pixel executed (a cost map) — from one trace of the whole frame.

    Example:

        shaderdbg coverage --shader texture_discard

        shaderdbg coverage --shader my.frag --vary v_uv.x=0:1 --vary-y v_uv.y=0:1 --image cost.png --json
    """
    from ..report import coverage as report  # loaded when the command runs: cold start-up
    from ..report.files import check_writable
    if image:
        check_writable(image, force, inputs=run_inputs(shader, None, scene_file, texture))
    guard.run_guarded(timeout)
    cov = Inspector(renderer).coverage(shader or (None if scene_file else DEFAULT_SHADER), scene=scene_file,
                                       capacity=capacity, **scene_kwargs(sets, vary, vary_y, texture, size))
    if image:
        written = report.write_count_map(cov.cost, image, f"steps per pixel: {cov.shader}", "steps")
        console(stderr=True).print(f"cost map written to {written}", highlight=False)
    if as_json:
        click.echo(json.dumps(report.coverage_json(cov)))
    else:
        report.print_coverage(console(), cov)


@click.command()
@click.argument("expression")
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@click.option("--line", "-l", type=int, help="Test the condition right after the statement on this line has run.")
@scene_options
@click.option("--image", type=click.Path(dir_okay=False), help="Write where the condition holds as a PNG.")
@click.option("--force", is_flag=True, help="Let --image replace a file that shaderdbg did not write.")
@_RENDERER
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file; options given here win over it.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a summary.")
@timeout_option
def where(expression, shader, line, sets, vary, vary_y, texture, size, image, force, renderer, scene_file, as_json,
          timeout):
    """Show the pixels where a condition holds at a point of the shader (a conditional breakpoint
    over the whole frame): EXPRESSION is any GLSL boolean expression.

    Example:

        shaderdbg where "n_dot_l > 0.5" --line 24

        shaderdbg where "length(n) < 0.99" --shader my.frag --line 20 --image where.png --json
    """
    from ..report import coverage as report  # loaded when the command runs: cold start-up
    from ..report.files import check_writable
    if image:
        check_writable(image, force, inputs=run_inputs(shader, None, scene_file, texture))
    guard.run_guarded(timeout)
    insp = Inspector(renderer).inspect(shader or (None if scene_file else DEFAULT_SHADER), expression, line=line,
                                       scene=scene_file, **scene_kwargs(sets, vary, vary_y, texture, size))
    if insp.gtype is not None and insp.gtype.name != "bool":
        raise UsageError(f"where needs a boolean condition; '{expression}' is a {insp.gtype.name} "
                         f"(compare it: \"{expression} > 0.5\").")
    if image:
        written = report.write_where_map(insp, image, expression)
        console(stderr=True).print(f"map written to {written}", highlight=False)
    if as_json:
        click.echo(json.dumps(report.where_json(expression, line, insp)))
    else:
        report.print_where(console(), expression, line, insp)


def _pixels(points) -> str:
    return ", ".join(f"({x}, {y})" for x, y in points)
