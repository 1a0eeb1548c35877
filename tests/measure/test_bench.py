"""Tests for shaderdbg bench: the Pareto front, the measured errors against the exact bits, the CSV and the chart."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from shaderdbg.errors import UsageError
from shaderdbg.measure import bench
from shaderdbg.report import chart
from tests.conftest import run_cli as run


def row(encoding, warm, max_ulp, size=(4, 4), max_abs=None):
    return bench.BenchRow(encoding, size[0], size[1], "v", warm, warm * 2, max_ulp if max_abs is None else max_abs,
                          0.0, max_ulp, 0.0, 0, 16)


def test_pareto_front_per_size():
    """On a size's front: nothing at that size is both no slower and no less accurate (and better in one)."""
    rows = [row("a", 1.0, 0), row("b", 0.5, 10), row("c", 2.0, 0), row("d", 0.6, 20),     # d: slower and worse than b
            row("c", 0.1, 100, size=(1, 1))]                                               # another size: no rival
    front = {(s["encoding"], s["width"]): s["pareto"] for s in bench.summary(rows)}
    assert front == {("a", 4): True, ("b", 4): True, ("c", 4): False, ("d", 4): False, ("c", 1): True}


def test_summary_aggregates_over_variables():
    """Per encoding and size: mean time, the worst max error, the mean of the mean errors, summed flags."""
    rows = [bench.BenchRow("e", 2, 2, "v1", 1.0, 3.0, 0.5, 0.1, 10, 2, 1, 4),
            bench.BenchRow("e", 2, 2, "v2", 3.0, 5.0, 0.2, 0.3, 40, 4, 2, 4)]
    (s,) = bench.summary(rows)
    assert (s["warm_ms"], s["compile_ms"], s["max_abs"], s["max_ulp"], s["flagged"]) == (2.0, 4.0, 0.5, 40, 3)
    assert s["mean_abs"] == pytest.approx(0.2) and s["mean_ulp"] == pytest.approx(3)


def test_repetitions_shrink_with_the_frame():
    """Small frames are timed more often than large ones; --quick times fewer."""
    small, large = bench.reps_for((1, 1)), bench.reps_for((1024, 1024))
    assert small[0] > large[0] >= 3 and bench.reps_for((1, 1), quick=True)[0] < small[0]


def test_chart_needs_matplotlib(monkeypatch, tmp_path):
    """Without matplotlib the chart is a UsageError naming the extra to install."""
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.figure", None)
    with pytest.raises(UsageError, match=r"shaderdbg\[chart\]"):
        chart.write_chart(bench.summary([row("a", 1.0, 0)]), tmp_path / "c.png")


def test_bench_errors_against_the_exact_bits(shaderdbg_inspector):
    """Exact encodings measure 0 error; rgba8's max error is at most half its step (diffuse is inside 0:1)
    and not 0; half's at most one step of the value; times are positive."""
    rows = bench.run(sizes=((4, 4),), variables=(("diffuse", (0.0, 1.0)),), encodings=("bits", "float32", "rgba8",
                                                                                       "half", "rgba8-packed"),
                     quick=True, inspector=shaderdbg_inspector)
    by = {r.encoding: r for r in rows}
    for name in ("bits", "float32", "rgba8-packed"):
        assert by[name].max_abs == by[name].max_ulp == 0, name
    exact = shaderdbg_inspector.inspect("blinn_phong", "diffuse", size=(4, 4), encoding="bits").values
    assert 0 < by["rgba8"].max_abs <= 0.5 / 255 + 1e-7 and by["rgba8"].flagged == 0
    assert 0 < by["half"].max_abs <= 2.0 ** -10 * float(np.abs(exact).max())
    assert all(r.warm_ms > 0 and r.compile_ms > 0 and r.values == 4 * 4 * 3 for r in rows)




def test_bench_command_writes_csv_and_chart(gl, tmp_path):
    """bench: one CSV row per encoding × size × variable, a marked PNG chart, the summary as JSON;
    it replaces its own chart but not a file of the user's."""
    out_csv, out_png = tmp_path / "b.csv", tmp_path / "b.png"
    args = ["bench", "--size", "2x2", "-e", "bits", "-e", "rgba8", "--csv", str(out_csv), "--chart", str(out_png)]
    summary = json.loads(run(*args, "--quick", "--json").stdout)
    assert sorted(s["encoding"] for s in summary) == ["bits", "rgba8"]
    assert next(s for s in summary if s["encoding"] == "bits")["max_ulp"] == 0
    with out_csv.open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2 * len(bench.VARIABLES) and {r["variable"] for r in rows} == {v for v, _ in bench.VARIABLES}
    with Image.open(out_png) as im:
        assert im.info.get("Software") == "shaderdbg" and im.size[0] > 600
    run(*args, "--quick")                                        # our own chart: replaced
    mine = tmp_path / "mine.png"
    Image.new("RGB", (2, 2)).save(mine)
    err = run("bench", "--size", "1x1", "--chart", str(mine), code=2).stderr
    assert "was not written by shaderdbg" in err.splitlines()[0]


def test_bench_says_whether_mesa_disk_cache_was_on(gl, tmp_path):
    """In this process the context already exists: the compile-in times are labelled with the cache's state."""
    args = ["bench", "--size", "1x1", "-e", "float32", "--csv", str(tmp_path / "b.csv"), "--no-chart"]
    state = bench.disk_cache_off()     # the context exists: the cache stays as it was
    assert {s["mesa_disk_cache"] for s in json.loads(run(*args, "--json").stdout)} == {state}
    table = run(*args).stdout
    assert ("Mesa's disk cache off" if state == "off" else "Mesa's disk cache ON") in table


def test_bench_in_its_own_process_compiles_with_mesa_disk_cache_off(tmp_path):
    """The command line's bench turns Mesa's disk cache off before its context: compiles, not hits."""
    env = {k: v for k, v in os.environ.items() if k != bench.DISK_CACHE_ENV}
    out = subprocess.run([sys.executable, "-m", "shaderdbg", "bench", "--size", "1x1", "-e", "float32",
                          "--csv", str(tmp_path / "b.csv"), "--no-chart", "--json"],
                         capture_output=True, text=True, env=env, timeout=300)
    if out.returncode == 3:
        pytest.skip(out.stderr)
    assert out.returncode == 0, out.stderr
    assert {s["mesa_disk_cache"] for s in json.loads(out.stdout)} == {"off"}
