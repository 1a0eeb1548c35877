"""The layout's rule: each pipeline stage imports only the stages before it (pyproject's import-linter contract),
no import cycles, modules of a readable size."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
import imports  # noqa: E402  (bench/imports.py: the graph's figures)

grimp = pytest.importorskip("grimp", reason="import-linter is a dev dependency: pip install -e '.[dev]'")


def test_the_layers_contract_holds():
    """lint-imports passes: a backwards import (e.g. compare importing pipeline) fails here and in CI."""
    lint = Path(sys.executable).with_name("lint-imports")
    result = subprocess.run([str(lint), "--config", str(ROOT / "pyproject.toml")],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "1 kept, 0 broken" in result.stdout


def test_the_contract_names_every_stage():
    """Every package and top-level module of shaderdbg stands in a layer (a new stage cannot slip past)."""
    text = (ROOT / "pyproject.toml").read_text()
    layers = text.split("layers = [", 1)[1].split("]", 1)[0]
    named = {part.strip().strip('"') for line in layers.splitlines() for part in line.strip().rstrip(",").split("|")}
    own = {f"shaderdbg.{p.stem if p.is_file() else p.name}" for p in (ROOT / "shaderdbg").iterdir()
           if (p.suffix == ".py" and p.stem not in {"__init__", "__main__"}) or (p / "__init__.py").is_file()}
    assert own - {"shaderdbg.glsl"} <= named, own - named


def test_no_import_cycles():
    graph = grimp.build_graph("shaderdbg", exclude_type_checking_imports=True)
    assert imports.cycles(graph) == []


def test_modules_stay_readable():
    """No module over 500 lines (the layout's aim is ~400; a module that grows past 500 wants splitting)."""
    long = {str(p.relative_to(ROOT)): n for p in (ROOT / "shaderdbg").rglob("*.py")
            if (n := len(p.read_text().splitlines())) > 500}
    assert not long, long
