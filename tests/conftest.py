"""Shared fixtures. GL comes from shaderdbg's own pytest plugin (shaderdbg/pytest_plugin.py):
one context and one Inspector for the session, a GL-error check around each test."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest_plugins = ["pytester"]

SHADERS = Path(__file__).parent / "shaders"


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
