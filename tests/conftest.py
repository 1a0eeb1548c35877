"""Shared fixtures. GL comes from shaderdbg's own pytest plugin (shaderdbg/pytest_plugin.py):
one context and one Inspector for the session, a GL-error check around each test."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from shaderdbg.cli import cli

pytest_plugins = ["pytester"]

SHADERS = Path(__file__).parent / "shaders"

#: every test's rich output is laid out at this width: never the terminal's, whatever the checkout's path
WIDTH = 400


@pytest.fixture(autouse=True)
def fixed_width(monkeypatch):
    """Tables and wrapped lines at one fixed, wide width (a test of narrow output sets its own)."""
    monkeypatch.setenv("COLUMNS", str(WIDTH))
    monkeypatch.delenv("LINES", raising=False)


@pytest.fixture
def gl(shaderdbg):
    """The session's Inspector (programs cached across tests); skips where there is no GL context."""
    return shaderdbg


@pytest.fixture
def shader_file(tmp_path):
    """Write GLSL text to a file and return its path: shader_file(source, name="s.frag")."""
    def write(source: str, name: str = "s.frag") -> str:
        path = tmp_path / name
        path.write_text(source)
        return str(path)
    return write


def run_cli(*args: str, code: int = 0):
    """Run the command line in-process (exceptions not caught) and check its exit code.

    Returns:
        click's Result: ``stdout``, ``stderr``, ``exit_code``.
    """
    result = CliRunner().invoke(cli, list(args), catch_exceptions=False)
    assert result.exit_code == code, (result.stdout, result.stderr)
    return result


def checked_against(paths, against: str, *extra: str, code: int = 0) -> dict:
    """`shaderdbg check PATH… --against NAME --json EXTRA…` (exit `code`): the one checked shader's entry."""
    (out,) = json.loads(run_cli("check", *paths, "--against", against, "--json", *extra, code=code).stdout)["shaders"]
    return out
