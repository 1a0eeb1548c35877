"""grade checks each submission in a worker process: one that crashes or hangs the GL driver fails its
own row and the grading goes on (the worker is replaced); so does one that is empty, binary, not UTF-8,
over 1 MiB or does not compile, each with its one-line reason."""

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
#: a loop that never ends (a grows to +inf, which is >= 0): the draw never returns
LOOP = ("#version 330 core\nuniform float u;\nout vec4 c;\nvoid main() {\n    float a = 0.0;\n"
        "    while (a >= 0.0) {\n        a += u + 1.0;\n    }\n    c = vec4(a);\n}\n")


def test_a_crashing_and_a_hanging_submission_fail_their_rows_only(gl, tmp_path):
    folder = tmp_path / "submissions"
    folder.mkdir()
    (folder / "a_crash.frag").write_text(CRASH)
    (folder / "b_hang.frag").write_text(HANG)
    good = (STUDENTS / "diffuse_own_names.frag").read_text()
    (folder / "c_good.frag").write_text(good)
    (folder / "d_empty.frag").write_text("\n  \n")
    (folder / "e_binary.frag").write_bytes(bytes(range(256)) * 4)
    (folder / "f_latin1.frag").write_bytes(good.replace("//", "// café", 1).encode("latin-1"))
    (folder / "g_big.frag").write_text(good + "// padding\n" * 1_000_000)         # 11 MB
    (folder / "h_broken.frag").write_text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(nope); }\n")
    (folder / "i_good.frag").write_text(good)
    (folder / "j_loop.frag").write_text(LOOP)
    (folder / "k_good.frag").write_text(good)
    start = time.monotonic()
    # one worker: nothing of ours runs beside a hang, so a good submission's 3 s are its own
    rows = json.loads(run_cli("grade", str(folder), "--against", "diffuse", "--timeout", "3", "--jobs", "1",
                              "--json", code=1).stdout)
    assert time.monotonic() - start < 60
    by = {Path(r["submission"]).name: r for r in rows}
    assert list(by) == sorted(by) and len(rows) == 11
    assert "longer than 3 s" in by["j_loop.frag"]["error"] and by["j_loop.frag"]["score"] == 0
    for name in ("c_good.frag", "i_good.frag", "k_good.frag"):     # graded by new workers, after some were lost
        assert (by[name]["verdict"], by[name]["score"], by[name]["max_score"]) == ("pass", 5, 5)
    reasons = {"d_empty.frag": "d_empty.frag is empty", "e_binary.frag": "e_binary.frag is a binary file",
               "f_latin1.frag": "f_latin1.frag is not UTF-8 text (byte 0xe9 at offset",
               "g_big.frag": "g_big.frag is 10.5 MiB: a submission's file may be 1 MiB at most",
               "h_broken.frag": "does not compile"}
    for name, reason in reasons.items():
        row = by[name]
        assert (row["verdict"], row["score"], row["max_score"], row["compiled"]) == ("fail", 0, 5, False), row
        assert reason in row["error"] and "\n" not in row["error"], row["error"]
    for name in ("a_crash.frag", "b_hang.frag"):
        row = by[name]
        assert row["verdict"] == "fail" and row["score"] == 0, row
        # a driver that copes with the shader rejects it instead: either way its own row, one line
        assert "crashed or hung" in row["error"] or "does not compile" in row["error"] or "compile" in row["error"]
    assert "longer than 3 s" in by["b_hang.frag"]["error"]
