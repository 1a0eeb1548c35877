"""A seeded fuzz of the command line (issue 12): mutated bundled shaders and odd option values.

Each run exits 0 with values equal to the shader's own (its output drawn as written with moderngl
alone, bit for bit, where the scene allows), or exits non-zero with one line that starts
``error:``; never a traceback. ``bench/fuzz.py`` runs the same cases longer.
"""

from __future__ import annotations

import pytest

hypothesis = pytest.importorskip("hypothesis")
from click.testing import CliRunner  # noqa: E402
from hypothesis import HealthCheck, event, given, seed, settings  # noqa: E402
from hypothesis import strategies as st

from shaderdbg.cli import cli  # noqa: E402
from shaderdbg.measure import fuzz  # noqa: E402


class HypothesisPicker(fuzz.Picker):
    """Choices drawn from Hypothesis, so that a failing case shrinks."""

    def __init__(self, data):
        self.data = data

    def choice(self, options):
        return self.data.draw(st.sampled_from(list(options)))

    def integer(self, lo, hi):
        return self.data.draw(st.integers(lo, hi))


def run_case(case: fuzz.Case, folder, reference) -> fuzz.Outcome:
    path = folder / "fuzz.frag"
    path.write_text(case.source)
    args = [a.replace("{shader}", str(path)) for a in case.args]
    result = CliRunner().invoke(cli, args, catch_exceptions=True)
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        import traceback
        text = "".join(traceback.format_exception(result.exception))
        return fuzz.Outcome("FAIL", -1, "a traceback", text.strip().splitlines()[-1])
    return fuzz.check(case, result.exit_code, result.stdout, result.stderr, reference)


@pytest.fixture(scope="module")
def reference(shaderdbg_context):
    from shaderdbg import render
    return fuzz.Reference(render.context())


@seed(12)
@settings(max_examples=300, deadline=None, derandomize=False, database=None,
          suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_mutants_and_odd_values_exit_0_right_or_one_error_line(data, tmp_path_factory, reference):
    case = fuzz.make_case(HypothesisPicker(data))
    outcome = run_case(case, tmp_path_factory.mktemp("fuzz", numbered=True), reference)
    event(outcome.verdict)       # pytest --hypothesis-show-statistics: how many were checked against the reference
    assert outcome.verdict != "FAIL", (outcome.why, outcome.first_line, case.mutation, case.origin,
                                       case.args[:12], case.source)
