"""grade checks each submission in a worker process: one that crashes or hangs the GL driver fails its
own row and the grading goes on (the worker is replaced)."""

from __future__ import annotations

import json
import time
from pathlib import Path

from tests.check.test_correspond import STUDENTS
from tests.conftest import run_cli

#: Mesa segfaults compiling a 20,000-term sum (llvmpipe 22.3)
CRASH = ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float a = "
         + " + ".join(f"u * {i}.0" for i in range(20000)) + ";\n    c = vec4(a);\n}\n")
#: a 50-million-element local array keeps llvmpipe compiling for minutes
HANG = ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float big[50000000];\n"
        "    big[int(u)] = 1.0;\n    float a = big[int(u) + 1];\n    c = vec4(a);\n}\n")


def test_a_crashing_and_a_hanging_submission_fail_their_rows_only(gl, tmp_path):
    folder = tmp_path / "submissions"
    folder.mkdir()
    (folder / "a_crash.frag").write_text(CRASH)
    (folder / "b_hang.frag").write_text(HANG)
    (folder / "c_good.frag").write_text((STUDENTS / "diffuse_own_names.frag").read_text())
    start = time.monotonic()
    rows = json.loads(run_cli("grade", str(folder), "--against", "diffuse", "--timeout", "3", "--json",
                              code=1).stdout)
    assert time.monotonic() - start < 60
    by = {Path(r["submission"]).name: r for r in rows}
    assert by["c_good.frag"]["verdict"] == "pass"           # graded by a new worker, after both were lost
    for name in ("a_crash.frag", "b_hang.frag"):
        row = by[name]
        assert row["verdict"] == "fail" and row["score"] == 0, row
        # a driver that copes with the shader rejects it instead: either way its own row, one line
        assert "crashed or hung" in row["error"] or "does not compile" in row["error"] or "compile" in row["error"]
    assert "longer than 3 s" in by["b_hang.frag"]["error"]
