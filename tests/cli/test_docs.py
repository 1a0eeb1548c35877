"""The docs keep up with the code: every command has help with an example and appears in the README."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from shaderdbg.cli import cli
from shaderdbg.cli.common import EXIT_CODES

README = (Path(__file__).parents[2] / "README.md").read_text()


@pytest.mark.parametrize("name", cli.list_commands(None))
def test_every_command_has_help_and_an_example(name):
    """`shaderdbg NAME -h` prints help that holds an Example: block."""
    result = CliRunner().invoke(cli, [name, "-h"], catch_exceptions=False)
    assert result.exit_code == 0
    assert "Example:" in result.stdout


@pytest.mark.parametrize("name", cli.list_commands(None))
def test_every_command_is_in_the_readme(name):
    """The README shows every command in use."""
    assert f"shaderdbg {name}" in README


@pytest.mark.parametrize("code", sorted(EXIT_CODES))
def test_every_exit_code_is_in_the_readme(code):
    """The README's exit-code table lists every code the CLI uses."""
    assert f"| {code} |" in README
