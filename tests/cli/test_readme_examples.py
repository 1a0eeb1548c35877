"""Every command the README shows runs as written from the repository's root, and succeeds."""

from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from shaderdbg.cli import cli

ROOT = Path(__file__).parent.parent.parent
#: shown in the README, not run here: the whole bench takes over a minute (its parts run: --quick, --size);
#: checking every bundled shader is what test_check.py's test_check_everything_json_passes_and_is_consistent does
LONG = {"shaderdbg bench": "the whole bench runs for over a minute",
        "shaderdbg check": "run by test_check.py::test_check_everything_json_passes_and_is_consistent"}


def readme_commands() -> list[str]:
    """The shaderdbg command lines of the README's ```sh blocks, continuation lines joined, in order."""
    commands, block = [], None
    for line in (ROOT / "README.md").read_text().splitlines():
        if line.startswith("```"):
            block = [] if line.strip() == "```sh" and block is None else None
            continue
        if block is None:
            continue
        if commands and commands[-1].endswith("\\"):
            commands[-1] = commands[-1][:-1] + " " + line.strip()
        else:
            commands.append(line.strip())
    return [c for c in commands if c.startswith("shaderdbg ")]


COMMANDS = readme_commands()


@pytest.fixture(scope="module")
def root_copy(tmp_path_factory):
    """The repository's root as the README's reader sees it (its files linked), in a folder the
    examples may write their images, CSVs and copies into; shared, in README order."""
    folder = tmp_path_factory.mktemp("readme")
    for entry in ROOT.iterdir():
        if not entry.name.startswith("."):
            (folder / entry.name).symlink_to(entry)
    return folder


def test_the_readme_shows_many_commands():
    assert len(COMMANDS) > 40 and ["shaderdbg", "inspect", "diffuse"] in [shlex.split(c, comments=True)
                                                                           for c in COMMANDS]


@pytest.mark.parametrize("command", COMMANDS, ids=[f"{i:02d}-{c.split()[1]}" for i, c in enumerate(COMMANDS)])
def test_a_readme_example_runs_as_written(gl, root_copy, monkeypatch, command):
    """Run in README order (the copies that `shaderdbg new` makes are used further down)."""
    args = shlex.split(command, comments=True)
    if " ".join(args) in LONG:
        pytest.skip(LONG[" ".join(args)])
    monkeypatch.chdir(root_copy)
    if "--renderer" in args:       # a second renderer needs a process of its own
        out = subprocess.run([sys.executable, "-m", "shaderdbg", *args[1:]], capture_output=True, text=True,
                             timeout=300)
        code, err = out.returncode, out.stderr
    else:
        result = CliRunner().invoke(cli, args[1:], catch_exceptions=False)
        code, err = result.exit_code, result.stderr
    assert code == 0, f"{command}\n{err}"
