"""The command line's measuring commands: hazards, bench, stability ."""

from __future__ import annotations

import json

import click

from .. import guard
from ..decode.encodings import ENCODINGS
from ..pipeline.inspector import Inspector
from ..report import data as report
from ..report.files import check_outputs, check_writable
from ..scene.spec import parse_point, parse_size
from .common import DEFAULT_SHADER, console, run_inputs, scene_kwargs, scene_options, timeout_option

RENDERER = click.option("--renderer", type=click.Choice(["llvmpipe", "softpipe"]),
                        help="Mesa rasterizer (default: what EGL gives; or $SHADERDBG_RENDERER).")


@click.command()
@click.option("--shader", "-s", default=DEFAULT_SHADER, show_default=True,
              help="Fragment shader: a file, or a bundled shader's name.")
@scene_options
@click.option("--at", "at", multiple=True, metavar="X,Y", help="Only these pixels (GL window coordinates).")
@click.option("--scene", "scene_file", metavar="FILE.toml", help="A scene file; options given here win over it.")
@click.option("--image", type=click.Path(dir_okay=False), help="Write the hazard map as a PNG.")
@click.option("--force", is_flag=True, help="Let --image replace a file that shaderdbg did not write.")
@RENDERER
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of a table.")
@timeout_option
def hazards(shader, sets, vary, vary_y, texture, size, at, scene_file, image, force, renderer, as_json, timeout):
    """Map where the shader's maths is undefined, and where NaN or Inf appear.

    Every call to pow, sqrt, inversesqrt, log, log2, normalize, asin, acos,
    atan(y, x), smoothstep and mod, and every division, is run through a
    check of the arguments for which GLSL leaves the result undefined (pow
    with x < 0, or x = 0 and y <= 0; sqrt of x < 0; inversesqrt, log, log2
    of x <= 0; normalize of a zero vector; division by zero; asin/acos
    outside [-1, 1]; smoothstep with edge0 >= edge1; ...), and every float
    variable is checked for NaN and Inf after each assignment. Each site is
    reported with its line and the pixels where it fired. The scene options
    are those of inspect.

    Example:

        shaderdbg hazards --set v_normal=0,0,0

        shaderdbg hazards --shader my.frag --vary t=-1:1 --image hazards.png --json
    """
    from ..report import hazards as hazard_report  # loaded when the command runs: cold start-up
    if image:
        check_writable(image, force, inputs=run_inputs(shader, None, scene_file, texture))
    points = [parse_point(p) for p in at]
    guard.run_guarded(timeout)
    insp = Inspector(renderer).hazard_map(shader, **scene_kwargs(sets, vary, vary_y, texture, size),
                                          at=points or None, scene=scene_file)
    if image:
        written = hazard_report.write_map(insp, image)
        console(stderr=True).print(f"hazard map written to {written}", highlight=False)
    if as_json:
        click.echo(json.dumps(hazard_report.sites_json(insp.hazards)))
    else:
        hazard_report.print_hazards(console(), insp.hazards)


@click.command()
@click.option("--quick", is_flag=True, help="Sizes 1x1, 64x64, 256x256 and fewer repetitions.")
@click.option("--encoding", "-e", "encodings", multiple=True, type=click.Choice(list(ENCODINGS)),
              help="Only these encodings (repeatable; default all).")
@click.option("--size", "sizes", multiple=True, metavar="WxH", help="Only these sizes (repeatable).")
@click.option("--csv", "csv_path", default="shaderdbg-bench.csv", show_default=True, metavar="FILE",
              help="Every run, one row per encoding × size × variable.")
@click.option("--chart", "chart_path", default="shaderdbg-bench.png", show_default=True, metavar="FILE.png",
              help="The chart: time against error, Pareto fronts marked (needs matplotlib).")
@click.option("--no-chart", is_flag=True, help="Skip the chart.")
@click.option("--force", is_flag=True, help="Let --csv and --chart replace a file that shaderdbg did not write.")
@RENDERER
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON on stdout instead of a table.")
def bench(quick, encodings, sizes, csv_path, chart_path, no_chart, force, renderer, as_json):
    """Time every encoding against its error, at frame sizes 1x1 to 1024x1024.

    Inspects the bundled blinn_phong's diffuse, half_vector and spec_power in
    its default scene with each encoding: time per inspection, warm, with the
    compile out (program cached) and in (cache emptied first, Mesa's disk
    cache off: a real compile, not a cache hit); and the error
    against the exact value (the bits encoding), max and mean, absolute and in
    ULPs. Writes every run as CSV and a PNG chart; prints the summary.

    Example:

        shaderdbg bench --quick

        shaderdbg bench --csv out/bench.csv --chart out/bench.png
    """
    # loaded when the command runs: cold start-up
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from ..measure import bench as bench_mod
    cache = bench_mod.disk_cache_off()     # compile-in times are compiles, not hits in Mesa's disk cache
    check_outputs({"--csv": csv_path, "--chart": None if no_chart else chart_path}, force=force, png=("--chart",))
    chosen = tuple(parse_size(s) for s in sizes) or (bench_mod.QUICK_SIZES if quick else bench_mod.SIZES)
    runs = bench_mod.plan(chosen, encodings=encodings or None)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=console(stderr=True), transient=True) as bar:
        task = bar.add_task("bench", total=len(runs))
        rows = bench_mod.run(chosen, encodings=encodings or None, quick=quick, inspector=Inspector(renderer),
                             progress=lambda what, done: bar.update(task, advance=done, description=what))
    summary = [{**s, "mesa_disk_cache": cache} for s in bench_mod.summary(rows)]
    written = [str(bench_mod.write_csv(rows, csv_path))]
    if not no_chart:
        from ..report.chart import write_chart
        written.append(str(write_chart(summary, chart_path, title="shaderdbg bench: blinn_phong "
                                       + ", ".join(v for v, _ in bench_mod.VARIABLES))))
    console(stderr=True).print("written: " + ", ".join(written), highlight=False)
    if as_json:
        click.echo(json.dumps(summary))
    else:
        from ..report.measure import print_bench
        print_bench(console(), summary)


@click.command()
@RENDERER
@click.option("--json", "as_json", is_flag=True, help="Print JSON on stdout instead of tables.")
def stability(renderer, as_json):
    """Where each method fails: value regimes per encoding, and Blinn-Phong scenes that break its maths.

    First every encoding takes values inside [0, 1], negative, above 1,
    around 65504 and beyond, 1e-30, subnormals, +-0, +-Inf and NaN: what came
    back, and whether it was exact, within the promise, flagged, or SILENT
    (broken without a flag: a bug). Then the bundled blinn_phong runs scenes
    chosen to break it (a zero normal, L = -V, the light at the point, grazing
    light, pow(0, 0), shininess 0, a negative base to pow): the GPU's value
    beside the paper's, and the hazards that fired.

    Example:

        shaderdbg stability

        shaderdbg stability --json
    """
    from ..measure import stability as stab  # loaded when the command runs: cold start-up
    inspector = Inspector(renderer)
    matrix = stab.encoding_matrix(inspector)
    scenes = stab.shading_scenes(inspector)
    if as_json:
        click.echo(json.dumps({
            "encodings": [{"regime": r.regime, "encoding": r.encoding, "expected": report.number(r.expected),
                           "got": report.number(r.got), "bits": f"0x{r.got_bits:08x}", "flags": r.flags,
                           "verdict": r.verdict} for r in matrix],
            "scenes": [{"scene": s.scene.name, "set": s.scene.set, "hazards": s.hazards,
                        "values": [{**v, "gpu": [report.number(x) for x in v["gpu"]],
                                    "paper": [report.number(x) for x in v["paper"]],
                                    "bound": report.number(v["bound"]),
                                    "max_ulp": report.number(v["max_ulp"])} for v in s.values]}
                       for s in scenes]}))
        return
    from ..report.measure import print_matrix, print_scenes
    out = console()
    print_matrix(out, matrix)
    print_scenes(out, scenes)
