"""The pytest plugin: a session GL context and inspector, a GL-error check per test, the renderer in the header."""

from __future__ import annotations

from pathlib import Path

import pytest

from . import render, testing
from .errors import NoContext
from .pipeline import inspector as session


def pytest_addoption(parser):
    group = parser.getgroup("shaderdbg")
    group.addoption("--shaderdbg-renderer", choices=render.RENDERERS, default=None,
                    help="Mesa rasterizer for shader tests (default: what EGL gives, or $SHADERDBG_RENDERER).")
    group.addoption("--shaderdbg-failures", default=None, metavar="DIR",
                    help=f"where heatmaps of failed shader assertions go (default {testing.FAILURE_DIR}).")


def pytest_configure(config):
    renderer = config.getoption("--shaderdbg-renderer", None)
    if renderer:
        session.set_default_inspector(session.Inspector(renderer))
    failures = config.getoption("--shaderdbg-failures", None)
    if failures:
        testing.FAILURE_DIR = Path(failures)


def pytest_report_header(config):
    try:
        ctx = session.default_inspector().renderer.ctx
    except NoContext as e:
        return f"shaderdbg: no GL context ({e.message}); shader tests will be skipped"
    return f"shaderdbg: {render.describe(ctx)}"


@pytest.fixture(scope="session")
def shaderdbg_context():
    """The process's headless GL context; skips the test, saying why, where none can be made."""
    try:
        return session.default_inspector().renderer.ctx
    except NoContext as e:
        pytest.skip(f"shaderdbg: {e.message}")


@pytest.fixture(scope="session")
def shaderdbg_inspector(shaderdbg_context):
    """The session's Inspector: compiled programs are cached across every test."""
    return session.default_inspector()


@pytest.fixture
def shaderdbg(shaderdbg_context, shaderdbg_inspector):
    """The session's Inspector, with a check that the test leaves the GL context without an error."""
    assert shaderdbg_context.error == "GL_NO_ERROR", "a GL error was pending before the test"
    yield shaderdbg_inspector
    error = shaderdbg_context.error
    assert error == "GL_NO_ERROR", f"the test left a GL error: {error}"
