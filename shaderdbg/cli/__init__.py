"""The command line: parses options, calls the library, prints; errors become messages and exit codes.

One module per command group, each command registered here by name (importing a module registers
nothing); a command's module is imported only when that command runs or is listed (cold start-up).
"""

from __future__ import annotations

import os
import sys

import click

from .. import guard
from .common import COLOR, ErrorsToExitCodes, click_error

#: command name -> (module in shaderdbg.cli, the click command in it)
COMMANDS = {
    "inspect": ("inspect", "inspect"), "vars": ("inspect", "vars_command"), "shaders": ("inspect", "shaders"),
    "new": ("inspect", "new"), "hazards": ("measure", "hazards"), "bench": ("measure", "bench"),
    "stability": ("measure", "stability"), "check": ("paper", "check"), "tangent": ("paper", "tangent"),
    "grade": ("grade", "grade"), "trace": ("trace", "trace"), "coverage": ("trace", "coverage"),
    "where": ("trace", "where"), "serve": ("serve", "serve"), "dap": ("dap", "dap"),
}


@click.group(cls=ErrorsToExitCodes, commands_at=COMMANDS, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="shaderdbg")
@click.option("--color", type=click.Choice(["auto", "always", "never"]), default="auto", show_default=True,
              help="Style the output: at a terminal (auto; NO_COLOR drops the colours), always, or never "
                   "(no colour, bold or dim).")
def cli(color):
    """Make GLSL fragment shaders show their numbers.

    Every command takes a shader as a file path or a bundled shader's name
    (see `shaderdbg shaders`). Exit codes: 0 ok, 1 a check did not hold,
    2 usage, 3 no GL context, 4 the shader is at fault, 5 the GL driver
    crashed or hung on it.

    Example:

        shaderdbg --color never inspect diffuse
    """
    COLOR["mode"] = color


def main() -> None:
    """The console script. Exits without tearing down the interpreter and the GL context
    (a third of a cold run's time); output is flushed first."""
    guard.allow()
    try:
        # without standalone mode, click returns a command's ctx.exit(code) as the value
        returned = cli(standalone_mode=False)
        code = returned if isinstance(returned, int) else 0
    except click.exceptions.Exit as e:
        code = e.exit_code
    except click.ClickException as e:
        click_error(e)
        code = e.exit_code
    except click.Abort:
        click.echo("Aborted!", err=True)
        code = 1
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
