"""Shared fixtures: one GL context for the session, a GL error check around each test that uses it."""

from __future__ import annotations

from pathlib import Path

import pytest

import shaderdbg
from shaderdbg import render

SHADERS = Path(__file__).parent / "shaders"


@pytest.fixture(scope="session")
def gl_context():
    """The process's headless context; tests that need GL skip with the reason when there is none."""
    try:
        return render.context()
    except shaderdbg.NoContext as e:
        pytest.skip(f"no headless GL context: {e.message} {e.detail}")


@pytest.fixture(scope="session")
def inspector(gl_context):
    """A session-wide Inspector, so programs compile once across tests."""
    return shaderdbg.default_inspector()


@pytest.fixture
def gl(gl_context, inspector):
    """The inspector, with a check that the test leaves no GL error behind."""
    assert gl_context.error == "GL_NO_ERROR"
    yield inspector
    assert gl_context.error == "GL_NO_ERROR"


@pytest.fixture
def shader_file(tmp_path):
    """Write GLSL text to a file and return its path: shader_file(source, name="s.frag")."""
    def write(source: str, name: str = "s.frag") -> str:
        path = tmp_path / name
        path.write_text(source)
        return str(path)
    return write
