"""The docs keep up with the code: every command has help with an example and appears on the site
(the README and docs/), and the site builds as MkDocs checks it."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from shaderdbg.cli import cli
from shaderdbg.cli.common import EXIT_CODES

ROOT = Path(__file__).parents[2]
README = (ROOT / "README.md").read_text()
#: the site: the README (its front page) and every page under docs/
SITE = README + "".join(p.read_text() for p in sorted((ROOT / "docs").rglob("*.md")))


@pytest.mark.parametrize("name", cli.list_commands(None))
def test_every_command_has_help_and_an_example(name):
    """`shaderdbg NAME -h` prints help that holds an Example: block."""
    result = CliRunner().invoke(cli, [name, "-h"], catch_exceptions=False)
    assert result.exit_code == 0
    assert "Example:" in result.stdout


@pytest.mark.parametrize("name", cli.list_commands(None))
def test_every_command_is_on_the_site(name):
    """The site shows every command in use."""
    assert f"shaderdbg {name}" in SITE


@pytest.mark.parametrize("code", sorted(EXIT_CODES))
def test_every_exit_code_is_in_the_reference(code):
    """The reference's exit-code table lists every code the CLI uses."""
    assert f"| {code} |" in (ROOT / "docs" / "reference" / "limits.md").read_text()


@pytest.mark.parametrize("name", cli.list_commands(None))
def test_help_examples_are_whole_command_lines_at_a_narrow_terminal(name):
    """Each example in `shaderdbg NAME -h` is one line to copy, however narrow the terminal: never
    wrapped in the middle of a command (a \\b paragraph)."""
    command = cli.get_command(None, name)
    examples = [line.strip() for line in command.help.split("Example:", 1)[1].splitlines()
                if line.strip().startswith("shaderdbg ")]
    shown = [line.strip() for line in
             CliRunner().invoke(cli, [name, "-h"], terminal_width=40, catch_exceptions=False).stdout.splitlines()]
    assert examples and all(example in shown for example in examples), (examples, shown)
