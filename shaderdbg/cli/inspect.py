"""The command line: parses options, calls the library, prints; errors become messages and exit codes."""

from __future__ import annotations

import json
import os
import sys

import click

from . import report, resources
from .decode import ENCODINGS
from .encodings import parse_range
from .errors import CompileError, ShaderDbgError, UsageError
from .scene import parse_assignment, parse_point
from .geometry import MESHES
from .session import Inspector, load

DEFAULT_SHADER = "blinn_phong"
EXIT_CODES = {0: "ok", 1: "a check did not hold", 2: "usage: a bad option, name, value or file",
              3: "no GL context could be made", 4: "the shader is at fault (does not compile or link)"}


def _console(stderr: bool = False):
    # rich is imported only for people: --json output never pays for it
    from rich.console import Console
    # messages on stderr never hard-wrap, so that a long path or line stays greppable
    return Console(stderr=stderr, highlight=False, soft_wrap=stderr)


def _fail(err: ShaderDbgError) -> None:
    out = _console(stderr=True)
    out.print(f"[bold red]error:[/] {err.message}", markup=True, highlight=False)
    if isinstance(err, CompileError) and err.line:
        source = _source_of(err.path)
        if source:
            from rich.syntax import Syntax
            out.print(Syntax(source, "glsl", line_numbers=True, highlight_lines={err.line},
                             line_range=(max(1, err.line - 2), err.line + 2)))
    if err.detail:
        out.print(err.detail, markup=False, highlight=False)
    sys.exit(err.exit_code)


def _source_of(path: str) -> str | None:
    try:
        return resources.load_shader(path)[1]
    except ShaderDbgError:
        return None


class _Group(click.Group):
    """Runs a command and turns library errors into one-line messages with their exit codes."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except ShaderDbgError as e:
            _fail(e)


@click.group(cls=_Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="shaderdbg")
def cli():
    """Make GLSL fragment shaders show their numbers.

    Every command takes a shader as a file path or a bundled shader's name
    (see `shaderdbg shaders`). Exit codes: 0 ok, 1 a check did not hold,
    2 usage, 3 no GL context, 4 the shader is at fault.
    """


def _pairs(items: tuple[str, ...], option: str) -> dict[str, str]:
    out = {}
    for item in items:
        name, value = parse_assignment(item, option)
        if name in out:
            raise UsageError(f"{option} {name} is given twice.")
        out[name] = value
    return out


def scene_options(command):
    """The scene options that inspect and hazards share: --set, --vary, --vary-y, --texture, --size."""
    for option in reversed([
        click.option("--set", "sets", multiple=True, metavar="NAME=VALUE",
                     help="Hold an input or uniform: 0.5, 0,0,1, true, a GLSL path (u_lights[1].color=1,0,0)."),
        click.option("--vary", multiple=True, metavar="NAME=A:B", help="Sweep an input or uniform across x."),
        click.option("--vary-y", multiple=True, metavar="NAME=A:B", help="Sweep an input or uniform across y."),
        click.option("--texture", multiple=True, metavar="NAME=FILE", help="Bind an image file to a sampler2D."),
        click.option("--size", default=None, metavar="WxH", help="Frame size (default 64x64)."),
    ]):
        command = option(command)
    return command


def scene_kwargs(sets, vary, vary_y, texture, size) -> dict:
    """The scene options as ``Inspector.inspect`` keywords."""
    return {"set": _pairs(sets, "--set"), "vary": _pairs(vary, "--vary"), "vary_y": _pairs(vary_y, "--vary-y"),
            "textures": _pairs(texture, "--texture"), "size": size}


@cli.command()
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
        report.check_writable(image, force)
    if shader is None and scene_file is None and vert is None:
        shader = DEFAULT_SHADER
    with_mesh = vert is not None or scene_file is not None
    if vertex_lists:
        from .vertexstage import parse_vertex_option
    insp = Inspector(renderer).inspect(
        shader, variable, line=line, hit=hit, function=function, **scene_kwargs(sets, vary, vary_y, texture, size),
        at=None if (image or not points or with_mesh) else points, encoding=encoding,
        range=parse_range(range_text) if range_text else None, hazards=hazards, vert=vert,
        mesh=mesh, detail=detail, vertices=parse_vertex_option(vertex_lists) if vertex_lists else None, stage=stage, scene=scene_file)
    # the vertex-stage modules load only when a run needs them: unloaded, the result is pixels
    stage_module = sys.modules.get("shaderdbg.vertexstage")
    if stage_module is not None and isinstance(insp, stage_module.VertexInspection):
        _report_vertices(insp, as_json)
        return
    pixels = points or report.default_pixels(insp.size)
    if image:
        written = report.write_heatmap(insp, image)
        _console(stderr=True).print(f"heatmap written to {written}", highlight=False)
    from .cli_paper import print_paper
    if as_json:
        click.echo(json.dumps({**report.to_json(insp, pixels),
                               **({"paper": print_paper(insp, pixels, True)} if paper else {})}))
    else:
        from . import tables
        tables.print_inspection(_console(), insp, pixels)
        if paper:
            print_paper(insp, pixels, False)


def _report_vertices(insp, as_json: bool) -> None:
    from .vertexstage import default_vertices
    indices = default_vertices(len(insp.states))
    if as_json:
        click.echo(json.dumps(report.vertices_json(insp, None)))
    else:
        from . import tables
        tables.print_vertices(_console(), insp, indices)


@cli.command(name="vars")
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
        from . import tables
        tables.vars_table(_console(), sh.info, sh.name, sh.legacy)


@cli.command()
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


def main() -> None:
    """The console script. Exits without tearing down the interpreter and the GL context
    (a third of a cold run's time); output is flushed first."""
    try:
        # without standalone mode, click returns a command's ctx.exit(code) as the value
        returned = cli(standalone_mode=False)
        code = returned if isinstance(returned, int) else 0
    except click.exceptions.Exit as e:
        code = e.exit_code
    except click.ClickException as e:
        e.show()
        code = e.exit_code
    except click.Abort:
        click.echo("Aborted!", err=True)
        code = 1
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


# the measuring commands (bench, hazards, stability) live beside; importing them registers them
from . import cli_measure  # noqa: E402,F401
from . import cli_paper  # noqa: E402,F401  (check, tangent)
