"""The inspecting commands: inspect, vars, shaders."""

from __future__ import annotations

import json
from pathlib import Path

import click

from .. import guard, resources
from ..decode.encodings import ENCODINGS, parse_range
from ..errors import UsageError
from ..pipeline.inspector import Inspector
from ..pipeline.shader import load
from ..report import data as report
from ..report.files import check_writable
from ..scene.spec import parse_point
from ..scene.file import beside
from ..scene.starter import copy_bundled
from .common import (DEFAULT_SHADER, HIT, console, run_inputs, scene_beside, scene_kwargs, scene_options,
                     shader_argument, timeout_option, vertex_options, watchable)


@shader_argument
@watchable(lambda p: [p["shader"] or DEFAULT_SHADER, p["vert"], p["scene_file"] or beside(p["shader"] or ""),
                      *(t.split("=", 1)[-1] for t in p["texture"])])
@click.command()
@click.argument("variable")
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@click.option("--line", "-l", type=int, help="Capture right after the statement on this line has run.")
@click.option("--hit", "-k", type=HIT, help="Keep the K-th time the capture runs (loops); default the last; "
              "'all': every value it took, in order (from a trace of the pixels).")
@click.option("--function", "function", help="The function VARIABLE lives in, if several declare it.")
@scene_options
@click.option("--at", "at", multiple=True, metavar="X,Y",
              help="Pixels to report (GL window coordinates, origin bottom-left). Only these are drawn.")
@click.option("--image", type=click.Path(dir_okay=False), help="Write a heatmap PNG of the whole frame.")
@click.option("--force", is_flag=True, help="Let --image replace a file that shaderdbg did not write.")
@click.option("--encoding", "-e", default="float32", show_default=True, type=click.Choice(list(ENCODINGS)),
              help="How values leave the shader (docs: reference/output.md); flagged where the promise breaks.")
@click.option("--range", "range_text", metavar="LO:HI", help="With --encoding rgba8: the values mapped onto "
              "0..255 (default 0:1).")
@click.option("--hazards", is_flag=True, help="Also map where calls GLSL leaves undefined fired "
              "(pow, sqrt, log, normalize, /, ...) and NaN/Inf entered a variable.")
@click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
              help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")
@vertex_options("Your vertex shader: the scene becomes a mesh and fragment inputs are interpolated from it; "
                "--set/--vary also take its attributes and uniforms.")
@click.option("--stage", type=click.Choice(["vertex", "fragment"]),
              help="Which shader VARIABLE is in, when both declare it.")
@click.option("--scene", "scene_file", metavar="FILE.toml|NAME", help="A scene file; options given here win over it. "
              "A bundled shader's NAME with --shader my.frag: NAME's scene in my.frag's names, matched as check "
              "--against NAME matches them (VARIABLE may be a step of NAME's paper).")
@click.option("--paper", is_flag=True, help="Set the paper's value (a bundled shader's) beside the GPU's.")
@click.option("--precision", metavar="mediump=fp16", help="Round every mediump (and default-precision) float "
              "operation to half precision, as a phone's 16-bit GPU would; the report says how far it moved.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of tables.")
@timeout_option
def inspect(variable, shader, line, hit, function, sets, vary, vary_y, texture, size, at, image, force,
            encoding, range_text, hazards, renderer, vert, mesh, detail, vertex_lists, stage, scene_file,
            paper, precision, as_json, timeout):
    """Show VARIABLE's value at every pixel, every other input held constant.

    VARIABLE is a variable, a GLSL path (u_lights[1].color, n.xy) or an
    expression ("dot(n, l)", with --line when it uses locals).

    Example:

    \b
        shaderdbg inspect diffuse
        shaderdbg inspect n_dot_l --set v_normal=0,0,1 --at 0,0 --json
        shaderdbg inspect half_vector --vary v_normal=-1,0,1:1,0,1 --image half.png
        shaderdbg inspect diffuse --encoding rgba8 --range -1:1 --hazards --json
        shaderdbg inspect lambert g.frag --vert g.vert --mesh sphere --json
        shaderdbg inspect n_dot_h blinn_phong --paper --size 8x8
        shaderdbg inspect diffuse my.frag --watch
        shaderdbg inspect attenuation point_light --precision mediump=fp16
        shaderdbg inspect half_vector my_blinn.frag --scene blinn_phong
    """
    points = [parse_point(p) for p in at]
    default_note = None
    every = hit == "all"
    if every:
        hit = None
        if vert is not None:
            raise UsageError("--hit all reads a trace of the fragment stage; it does not take --vert yet.")
    scene_file = scene_beside(shader, scene_file)
    if image:
        check_writable(image, force, inputs=run_inputs(shader, vert, scene_file, texture))
    guard.run_guarded(timeout)
    if shader is None and scene_file is None and vert is None:
        shader = DEFAULT_SHADER
        if variable in resources.bundled_shaders():   # `inspect diffuse`: the variable, not the shader diffuse
            default_note = f"the default; the bundled shader {variable} is --shader {variable}"
    with_mesh = vert is not None or scene_file is not None
    if paper:
        from .paper import paper_first
        paper_first(shader, variable)
    if vertex_lists:
        from ..pipeline.vertex import parse_vertex_option  # loaded when the command runs: cold start-up
    given = scene_kwargs(sets, vary, vary_y, texture, size)
    if scene_file is not None and shader is not None and _paper_named(scene_file):
        variable, given = _through_paper(Inspector(renderer), shader, scene_file, variable, given)
        scene_file = None
    insp = Inspector(renderer).inspect(
        shader, variable, line=line, hit=hit, function=function, **given,
        at=None if (image or not points or with_mesh) else points, encoding=encoding,
        range=parse_range(range_text) if range_text else None, hazards=hazards, vert=vert,
        mesh=mesh, detail=detail, vertices=parse_vertex_option(vertex_lists) if vertex_lists else None, stage=stage,
        scene=scene_file, precision=precision)
    if insp.per_vertex:
        _report_vertices(insp, as_json)
        return
    pixels = points or report.default_pixels(insp.size)
    history = None
    if every:
        traced = Inspector(renderer).trace(shader, at=pixels, scene=scene_file,
                                           **scene_kwargs(sets, vary, vary_y, texture, size))
        history = {p: traced.history(variable, *p, line) for p in pixels}
    if image:
        written = report.write_heatmap(insp, image)
        console(stderr=True).print(f"heatmap written to {written}", highlight=False)
    if paper:
        from .paper import print_paper  # only with --paper: check's options and the paper stay unloaded
    if as_json:
        from ..report.hints import inspection_json
        doc = inspection_json(insp, report.to_json(insp, pixels))
        if history is not None:
            for entry in doc["pixels"]:
                entry["history"] = [report.value_json(s.value, s.bits)["value"]
                                    for s in history[(entry["x"], entry["y"])]]
        click.echo(json.dumps({**doc, **({"paper": print_paper(insp, pixels, True)} if paper else {})}))
    else:
        from ..report import tables
        tables.print_inspection(console(), insp, pixels, history, default_note)
        if paper:
            print_paper(insp, pixels, False)


def _paper_named(scene_file: str) -> bool:
    """Whether --scene names a bundled shader (its default scene), not a file."""
    return not Path(scene_file).exists() and scene_file in resources.bundled_shaders()


def _through_paper(inspector, shader: str, against: str, variable: str, given: dict):
    """--scene NAME on a student's shader: NAME's scene in the student's names, a paper step its value."""
    from ..check.correspond import paper_scene  # loaded when the command runs: cold start-up
    from ..scene.spec import SceneSpec
    spec = SceneSpec(given["set"], given["vary"], given["vary_y"], given["textures"], given["size"])
    variable, spec = paper_scene(inspector, load(shader, "fragment"), against, variable, spec)
    return variable, {"set": spec.set, "vary": spec.vary, "vary_y": spec.vary_y, "textures": spec.textures,
                      "size": spec.size}


def _report_vertices(insp, as_json: bool) -> None:
    from ..pipeline.vertex import default_vertices  # loaded when the command runs: cold start-up
    indices = default_vertices(len(insp.states))
    if as_json:
        click.echo(json.dumps(report.vertices_json(insp, None)))
    else:
        from ..report import tables
        tables.print_vertices(console(), insp, indices)


@shader_argument
@click.command(name="vars")
@click.option("--shader", "-s", default=None,
              help=f"Fragment shader: a file, or a bundled shader's name (default {DEFAULT_SHADER}).")
@click.option("--at", "at", metavar="X,Y", help="A debugger's locals view: every variable's value at this pixel.")
@click.option("--line", "-l", type=int, help="With --at: the values right after the last run of this line "
              "(the variables in scope there); default as main returns.")
@scene_options
@click.option("--scene", "scene_file", metavar="FILE.toml", help="With --at: a scene file; options given here "
              "win over it (default: NAME.toml beside a shader file NAME.frag).")
@click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
              help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a table.")
def vars_command(shader, at, line, sets, vary, vary_y, texture, size, scene_file, renderer, as_json):
    """List every inspectable name: inputs, uniforms (with struct fields), locals.

    Shows each name's kind, declared type, the function it lives in and the
    lines where it is assigned. With --at, every variable's value at that pixel
    instead (from a trace of its run).

    Example:

    \b
        shaderdbg vars blinn_phong
        shaderdbg vars blinn_phong --at 32,32 --line 25 --json
    """
    if line is not None and at is None:
        raise UsageError("--line goes with --at (the pixel whose values to show).")
    if at is not None:
        point = parse_point(at)
        scene_file = scene_beside(shader, scene_file)
        traced = Inspector(renderer).trace(shader or (None if scene_file else DEFAULT_SHADER), at=[point],
                                           scene=scene_file, **scene_kwargs(sets, vary, vary_y, texture, size))
        found = traced.locals(*point, line)
        if line is not None and not found:
            raise UsageError(f"line {line} never ran at pixel {point} (nothing to show there).")
        uniforms = report.held_uniforms(traced.scene, traced.uniforms)
        if as_json:
            click.echo(json.dumps({"shader": traced.shader, "pixel": list(point), "line": line,
                                   "variables": [{"name": n, "type": s.gtype.name if s.gtype else None,
                                                  "function": s.site.function, "line": s.line, "step": s.index,
                                                  **report.value_json(s.value, s.bits)}
                                                 for n, s in found.items()],
                                   "uniforms": [{"name": n, "type": e["type"], "how": e["how"], "value": e["value"]}
                                                for n, e in uniforms.items()]}))
        else:
            from ..report import tables  # loaded when the command runs: cold start-up
            from ..report.hints import trace_hint
            tables.locals_table(console(), traced.shader, point, line, found, uniforms)
            hint = trace_hint(traced, *point)
            if hint is not None:
                console().print(hint.text(), style="yellow", highlight=False)
        return
    sh = load(shader or DEFAULT_SHADER)
    if as_json:
        click.echo(json.dumps({"shader": sh.name, "variables": report.vars_rows(sh.info, sh.legacy or sh.dialect),
                               "legacy": sh.legacy.rows() if sh.legacy else [],
                               **({"dialect": {**sh.dialect.to_json(), "inputs": sh.dialect.rows()}}
                                  if sh.dialect else {}),
                               "parse_gaps": [{"line": l, "text": t} for l, t in sh.info.errors]}))
    else:
        from ..report import tables  # loaded when the command runs: cold start-up
        tables.vars_table(console(), sh.info, sh.name, sh.legacy, sh.dialect)


#: the lab's topic of each paper family (``shaderdbg.compare.paper``)
TOPICS = {"lighting": "light sources", "texture": "texturing", "bump": "bump mapping",
          "bump_vertex": "bump mapping", "shading": "shading models"}


@click.command()
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a list.")
def shaders(as_json):
    """List the bundled shaders by the names that --shader takes: each one's topic in the lab
    and what it computes.

    Example:

    \b
        shaderdbg shaders
    """
    from ..compare.paper import PAPERS  # loaded when the command runs: cold start-up
    rows = []
    for name in sorted(resources.bundled_shaders()):
        paper = PAPERS.get(name)
        rows.append({"name": name, "topic": TOPICS.get(paper.family, paper.family) if paper else "",
                     "description": paper.summary if paper else ""})
    if as_json:
        click.echo(json.dumps(rows))
        return
    width = max(len(r["name"]) for r in rows)
    topic_w = max(len(r["topic"]) for r in rows)
    for r in rows:
        click.echo(f"{r['name']:<{width}}  {r['topic']:<{topic_w}}  {r['description']}".rstrip())


@click.command()
@click.argument("name")
@click.argument("dest", required=False)
def new(name, dest):
    """Copy bundled shader NAME, with its scene, vertex stage and textures, to start from.

    The files go into DEST (default: a new folder NAME), laid out as they are
    bundled; the scene beside the copy (DEST/NAME.toml) names its shader and
    is read by every command given the copy without --scene, so the copy is
    driven as the original is. No file is ever replaced.

    Example:

    \b
        shaderdbg new blinn_phong my_blinn
        shaderdbg inspect diffuse my_blinn/blinn_phong.frag
    """
    written = copy_bundled(name, dest or name)
    for path in written:
        click.echo(str(path))
    fragment = written[0]
    scene = next((p for p in written if p.suffix == ".toml"), None)
    vert = next((p for p in written if p.suffix == ".vert"), None)
    beside = scene is not None and scene == fragment.with_suffix(".toml")
    # a scene named otherwise (bump_point.toml beside bump_map.frag) is named on each command line
    with_scene = f" --scene {scene}" if scene is not None and not beside else ""
    from ..compare.paper import PAPERS  # loaded when the command runs: cold start-up
    out = console(stderr=True)
    out.print("start with" + (" (each reads the scene beside the copy)" if beside else "") + ":", highlight=False)
    stages = f"{vert} {fragment}" if vert is not None else f"{fragment}"
    for command in (f"inspect VARIABLE {fragment}{with_scene}", f"trace {fragment}{with_scene} --source",
                    f"vars {fragment}", *([f"check {stages} --against {name}"] if name in PAPERS else []),
                    f"serve {fragment}{with_scene}"):
        out.print(f"  shaderdbg {command}", highlight=False)
