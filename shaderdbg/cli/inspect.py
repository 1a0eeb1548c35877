"""The inspecting commands: inspect, vars, shaders."""

from __future__ import annotations

import json

import click

from .. import resources
from ..decode.encodings import ENCODINGS, parse_range
from ..pipeline.inspector import Inspector
from ..pipeline.shader import load
from ..report import data as report
from ..report.files import check_writable
from ..scene.geometry import MESHES
from ..scene.spec import parse_point
from .common import DEFAULT_SHADER, console, scene_kwargs, scene_options


@click.command()
@click.argument("variable")
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@click.option("--line", "-l", type=int, help="Capture right after the statement on this line has run.")
@click.option("--hit", "-k", type=int, help="Keep the K-th time the capture runs (loops); default the last.")
@click.option("--function", "function", help="The function VARIABLE lives in, if several declare it.")
@scene_options
@click.option("--at", "at", multiple=True, metavar="X,Y",
              help="Pixels to report (GL window coordinates, origin bottom-left). Only these are drawn.")
@click.option("--image", type=click.Path(dir_okay=False), help="Write a heatmap PNG of the whole frame.")
@click.option("--force", is_flag=True, help="Let --image replace a file that shaderdbg did not write.")
@click.option("--encoding", "-e", default="float32", show_default=True, type=click.Choice(list(ENCODINGS)),
              help="How values leave the shader (README: Encodings); flagged where the promise breaks.")
@click.option("--range", "range_text", metavar="LO:HI", help="With --encoding rgba8: the values mapped onto "
              "0..255 (default 0:1).")
@click.option("--hazards", is_flag=True, help="Also map where calls GLSL leaves undefined fired "
              "(pow, sqrt, log, normalize, /, ...) and NaN/Inf entered a variable.")
@click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
              help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")
@click.option("--vert", help="Your vertex shader: the scene becomes a mesh and fragment inputs are "
              "interpolated from it; --set/--vary also take its attributes and uniforms.")
@click.option("--mesh", type=click.Choice(MESHES), help="The mesh with --vert (default quad).")
@click.option("--detail", type=int, help="Subdivisions of the plane and the sphere (default 16).")
@click.option("--vertex", "vertex_lists", multiple=True, metavar="NAME=V1;V2;V3",
              help="Give an attribute per vertex (three vertices make a triangle).")
@click.option("--stage", type=click.Choice(["vertex", "fragment"]),
              help="Which shader VARIABLE is in, when both declare it.")
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file; options given here win over it.")
@click.option("--paper", is_flag=True, help="Set the paper's value (a bundled shader's) beside the GPU's.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of tables.")
def inspect(variable, shader, line, hit, function, sets, vary, vary_y, texture, size, at, image, force,
            encoding, range_text, hazards, renderer, vert, mesh, detail, vertex_lists, stage, scene_file,
            paper, as_json):
    """Show VARIABLE's value at every pixel, every other input held constant.

    VARIABLE is a variable, a GLSL path (u_lights[1].color, n.xy) or an
    expression ("dot(n, l)", with --line when it uses locals).

    Example:

        shaderdbg inspect diffuse

        shaderdbg inspect n_dot_l --set v_normal=0,0,1 --at 0,0 --json

        shaderdbg inspect half_vector --vary v_normal=-1,0,1:1,0,1 --image half.png

        shaderdbg inspect diffuse --encoding rgba8 --range -1:1 --hazards --json

        shaderdbg inspect lambert --shader g.frag --vert g.vert --mesh sphere --json

        shaderdbg inspect n_dot_h --shader blinn_phong --paper --size 8x8
    """
    points = [parse_point(p) for p in at]
    if image:
        check_writable(image, force)
    if shader is None and scene_file is None and vert is None:
        shader = DEFAULT_SHADER
    with_mesh = vert is not None or scene_file is not None
    if vertex_lists:
        from ..pipeline.vertex import parse_vertex_option  # loaded when the command runs: cold start-up
    insp = Inspector(renderer).inspect(
        shader, variable, line=line, hit=hit, function=function, **scene_kwargs(sets, vary, vary_y, texture, size),
        at=None if (image or not points or with_mesh) else points, encoding=encoding,
        range=parse_range(range_text) if range_text else None, hazards=hazards, vert=vert,
        mesh=mesh, detail=detail, vertices=parse_vertex_option(vertex_lists) if vertex_lists else None, stage=stage, scene=scene_file)
    if insp.per_vertex:
        _report_vertices(insp, as_json)
        return
    pixels = points or report.default_pixels(insp.size)
    if image:
        written = report.write_heatmap(insp, image)
        console(stderr=True).print(f"heatmap written to {written}", highlight=False)
    from .paper import print_paper  # loaded when the command runs: cold start-up
    if as_json:
        click.echo(json.dumps({**report.to_json(insp, pixels),
                               **({"paper": print_paper(insp, pixels, True)} if paper else {})}))
    else:
        from ..report import tables
        tables.print_inspection(console(), insp, pixels)
        if paper:
            print_paper(insp, pixels, False)


def _report_vertices(insp, as_json: bool) -> None:
    from ..pipeline.vertex import default_vertices  # loaded when the command runs: cold start-up
    indices = default_vertices(len(insp.states))
    if as_json:
        click.echo(json.dumps(report.vertices_json(insp, None)))
    else:
        from ..report import tables
        tables.print_vertices(console(), insp, indices)


@click.command(name="vars")
@click.option("--shader", "-s", default=DEFAULT_SHADER, show_default=True,
              help="Fragment shader: a file, or a bundled shader's name.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a table.")
def vars_command(shader, as_json):
    """List every inspectable name: inputs, uniforms (with struct fields), locals.

    Shows each name's kind, declared type, the function it lives in and the
    lines where it is assigned.

    Example:

        shaderdbg vars --shader blinn_phong
    """
    sh = load(shader)
    if as_json:
        click.echo(json.dumps({"shader": sh.name, "variables": report.vars_rows(sh.info, sh.legacy),
                               "legacy": sh.legacy.rows() if sh.legacy else [],
                               "parse_gaps": [{"line": l, "text": t} for l, t in sh.info.errors]}))
    else:
        from ..report import tables  # loaded when the command runs: cold start-up
        tables.vars_table(console(), sh.info, sh.name, sh.legacy)


@click.command()
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a list.")
def shaders(as_json):
    """List the bundled shaders, by the names that --shader takes.

    Example:

        shaderdbg shaders
    """
    names = sorted(resources.bundled_shaders())
    if as_json:
        click.echo(json.dumps(names))
    else:
        for name in names:
            click.echo(name)
