"""What the commands share: the console, errors turned into messages and exit codes, the scene options."""

from __future__ import annotations

import functools
import importlib
import sys
from pathlib import Path

import click

from .. import guard, resources
from ..errors import CompileError, Note, ShaderDbgError, UsageError
from ..scene.geometry import MESHES
from ..scene.spec import parse_assignment

DEFAULT_SHADER = "blinn_phong"
EXIT_CODES = {0: "ok", 1: "a check did not hold", 2: "usage: a bad option, name, value or file",
              3: "no GL context could be made", 4: "the shader is at fault (does not compile or link)",
              5: "the GL driver crashed or hung on the shader (--timeout)"}


def timeout_option(command):
    """--timeout: how long the GL work may take, watched from a second process (``guard``)."""
    return click.option("--timeout", type=click.FloatRange(min=0), default=guard.DEFAULT_TIMEOUT,
                        show_default=True, metavar="SECONDS",
                        help="Give the GL driver this long, watched from a second process; a driver "
                             "that crashes or hangs on the shader is then a one-line error (exit 5). "
                             "0: no watch.")(command)


#: --color: "auto" (styles at a terminal, colours unless NO_COLOR), "always", "never" (no styling at all)
COLOR = {"mode": "auto"}


def console(stderr: bool = False):
    # rich is imported only for people: --json output never pays for it
    from rich.console import Console
    styling = {"never": {"color_system": None}, "always": {"force_terminal": True}}.get(COLOR["mode"], {})
    # messages on stderr never hard-wrap, so that a long path or line stays greppable
    # emoji=False: no :code: in our text, and the emoji table is 2 ms of a cold start
    return Console(stderr=stderr, highlight=False, soft_wrap=stderr, emoji=False, **styling)


def fail(err: ShaderDbgError) -> None:
    """Say what went wrong (``show_error``) and exit with the error's code."""
    show_error(err)
    sys.exit(err.exit_code)


def show_error(err: ShaderDbgError) -> None:
    """One line of what went wrong, then the user's own line of a compile error, then the detail."""
    from rich.markup import escape  # a message's brackets (`[[part]]`, `u_l[1]`) are its own, not markup
    out = console(stderr=True)
    out.print(f"[bold red]error:[/] {escape(err.message)}", markup=True, highlight=False)
    if isinstance(err, CompileError) and err.line:
        source = _source_of(err.path)
        if source:
            from rich.syntax import Syntax  # loaded when the command runs: cold start-up
            out.print(Syntax(source, "glsl", line_numbers=True, highlight_lines={err.line},
                             line_range=(max(1, err.line - 2), err.line + 2)))
    if err.detail:
        out.print(err.detail, markup=False, highlight=False)


def _source_of(path: str) -> str | None:
    try:
        return resources.load_shader(path, "vertex" if str(path).endswith(".vert") else None)[1]
    except ShaderDbgError:
        return None


def click_error(e: click.ClickException) -> None:
    """click's own errors (a bad option, a missing argument) in the style of ours: `error:` first."""
    from rich.markup import escape
    out = console(stderr=True)
    out.print(f"[bold red]error:[/] {escape(e.format_message())}", markup=True, highlight=False)
    ctx = getattr(e, "ctx", None)
    if ctx is not None:
        out.print(f"Try '{ctx.command_path} -h' for help.", markup=False, highlight=False)


class ErrorsToExitCodes(click.Group):
    """Runs a command and turns library errors into one-line messages with their exit codes.

    Args:
        commands_at: command name -> (module of shaderdbg.cli, attribute): each imported when needed.
    """

    def __init__(self, *args, commands_at: dict | None = None, **kwargs):
        super().__init__(*args, **kwargs)
        self.commands_at = dict(commands_at or {})

    def list_commands(self, ctx) -> list[str]:
        return sorted({*self.commands, *self.commands_at})

    def get_command(self, ctx, name: str):
        if name not in self.commands and name in self.commands_at:
            module, attr = self.commands_at[name]
            self.add_command(getattr(importlib.import_module(f"shaderdbg.cli.{module}"), attr), name)
        return self.commands.get(name)

    def main(self, *args, standalone_mode: bool = True, **kwargs):
        if not standalone_mode:
            return super().main(*args, standalone_mode=False, **kwargs)
        # click's standalone mode would print its own "Error:"; ours does, then exits as click would
        try:
            returned = super().main(*args, standalone_mode=False, **kwargs)
        except click.ClickException as e:
            click_error(e)
            sys.exit(e.exit_code)
        except click.Abort:
            click.echo("Aborted!", err=True)
            sys.exit(1)
        sys.exit(returned if isinstance(returned, int) else 0)

    def invoke(self, ctx):
        import warnings
        try:
            with warnings.catch_warnings():
                # floating-point warnings (a user's Inf or NaN in numpy) are no message of ours
                warnings.simplefilter("ignore", RuntimeWarning)
                warnings.simplefilter("once", Note)
                shown = warnings.showwarning
                warnings.showwarning = _note(shown)
                try:
                    return super().invoke(ctx)
                finally:
                    warnings.showwarning = shown
        except ShaderDbgError as e:
            fail(e)


def _note(shown):
    """warnings.showwarning writing a shaderdbg Note as one 'note: …' line on stderr."""
    def show(message, category, *args, **kwargs):
        if issubclass(category, Note):
            click.echo(f"note: {message}", err=True)
        else:
            shown(message, category, *args, **kwargs)
    return show


def pairs(items: tuple[str, ...], option: str) -> dict[str, str]:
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


def vertex_options(vert_help: str):
    """The options of a run with the user's vertex stage: --vert (with its help), --mesh, --detail, --vertex."""
    def decorate(command):
        for option in reversed([
            click.option("--vert", help=vert_help),
            click.option("--mesh", type=click.Choice(MESHES), help="The mesh with --vert (default quad)."),
            click.option("--detail", type=int, help="Subdivisions of the plane and the sphere (default 16)."),
            click.option("--vertex", "vertex_lists", multiple=True, metavar="NAME=V1;V2;V3",
                         help="Give an attribute per vertex (three vertices make a triangle)."),
        ]):
            command = option(command)
        return command
    return decorate


def scene_kwargs(sets, vary, vary_y, texture, size) -> dict:
    """The scene options as ``Inspector.inspect`` keywords."""
    return {"set": pairs(sets, "--set"), "vary": pairs(vary, "--vary"), "vary_y": pairs(vary_y, "--vary-y"),
            "textures": pairs(texture, "--texture"), "size": size}


def run_inputs(shader: str | None, vert: str | None, scene_file: str | None, textures: tuple = ()) -> dict:
    """The files a command reads (label -> path), which its report files may never be: the shader and
    vertex stage (files, not bundled names), the scene file and what it names, each --texture's image."""
    found = {"the shader": shader, "the vertex shader (--vert)": vert, "the scene file (--scene)": scene_file}
    if scene_file:
        from ..scene.file import load_scene  # loaded when the command runs: cold start-up
        try:
            sf = load_scene(scene_file)
        except ShaderDbgError:          # the command says what is wrong with it when it reads it
            sf = None
        if sf is not None:
            found.update({"the scene's shader": sf.shader, "the scene's vertex shader": sf.vert})
            found.update({f"the scene's texture {k}": v for k, v in sf.spec.textures.items()})
    for t in textures:
        name, _, path = t.partition("=")
        found[f"--texture {name}"] = path or None
    return {k: v for k, v in found.items() if v and Path(v).exists()}


class HitParam(click.ParamType):
    """--hit: a run number (1 or more), or "all"."""

    name = "K|all"

    def convert(self, value, param, ctx):
        if isinstance(value, int) or value == "all":
            return value
        try:
            return int(value)
        except ValueError:
            self.fail(f"'{value}' is not a run number (1, 2, …) or 'all'.", param, ctx)


HIT = HitParam()


def watchable(files_of):
    """Give a command --watch: run it, then again each time one of its files is saved, until Ctrl-C.

    Args:
        files_of: the command's parameters -> the shader, scene and texture names it reads (paths or
            bundled names; those that are not files are skipped).
    """
    def decorate(command):
        callback = command.callback

        @functools.wraps(callback)
        def run(*args, watch: bool = False, **params):
            if not watch:
                return callback(*args, **params)
            paths = watched_paths(files_of(params))
            if "timeout" in params:       # the guard's child would be stopped at its limit: a watch is not forked
                params["timeout"] = 0
            if not paths:
                raise UsageError("--watch: none of the command's shader or scene files is a file to watch.")
            watch_loop(lambda: callback(*args, **params), paths)

        command.callback = run
        command.params.append(click.Option(
            ["--watch"], is_flag=True, help="Run again each time the shader or scene file is saved (Ctrl-C stops)."))
        return command
    return decorate


def watched_paths(names) -> list[str]:
    """The files among shader, scene and texture names: a path as given, a bundled name as its file."""
    bundled = resources.bundled_shaders()
    out = []
    for name in (n for n in names if n):
        path = Path(name)
        if path.is_file():
            out.append(str(path.resolve()))
        elif name in bundled:
            out.append(str(resources.bundled_folder() / bundled[name]))
    return sorted(set(out))


def watch_loop(run, paths: list[str], stop=None) -> None:
    """Run, then wait for a change to one of `paths` and run again; a run's error is printed, not fatal.

    Args:
        run: the command's work. paths: the files to watch.
        stop: a threading.Event that ends the loop (tests); None: until Ctrl-C.
    """
    try:
        import watchfiles
    except ImportError:
        raise UsageError("--watch needs watchfiles: pip install -e \".[serve]\"") from None
    out = console(stderr=True)
    try:
        while True:
            try:
                run()
            except ShaderDbgError as e:
                show_error(e)
            except SystemExit:            # a check that did not hold: its report stands, the watch goes on
                pass
            out.print(f"watching {', '.join(Path(p).name for p in paths)} (Ctrl-C stops)", style="dim")
            changed = next(iter(watchfiles.watch(*paths, stop_event=stop, debounce=100, rust_timeout=500,
                                                 yield_on_timeout=False)), None)
            if changed is None or (stop is not None and stop.is_set()):
                return
            out.rule(f"{', '.join(sorted({Path(p).name for _, p in changed}))} changed", style="dim")
    except KeyboardInterrupt:
        return
