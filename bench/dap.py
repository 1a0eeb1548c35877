"""`shaderdbg dap`'s latencies against a fresh `shaderdbg trace --at` process, in one run.

    python bench/dap.py [--reps N] [--shader FILE] [--line N]

From the repository root. The adapter runs as an editor runs it (`shaderdbg dap` over stdio), on a
256x256 frame; each figure is the median over the reps:

- step: a `next` (and a `stepBack`) request sent → its stopped event received (aim: ≤ 20 ms);
- step + view: the same, then what an editor asks at every stop (stackTrace, scopes, the Locals);
- continue: to the next hit of a breakpoint (and reverseContinue back);
- launch: initialize + launch answered (the trace drawn), once;
against `shaderdbg trace --shader FILE --at X,Y --size 256x256 --json` in a fresh process.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parents[1]))
from tests.debug.dap_client import DapClient  # noqa: E402  (the tests' client, run from the root)

SIZE = "256x256"
SHADER = Path(__file__).parents[1] / "tests" / "debug" / "helper_loop.frag"


def timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return (time.perf_counter() - t) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=40)
    parser.add_argument("--shader", default=str(SHADER))
    parser.add_argument("--line", type=int, default=10, help="a line that runs several times (a breakpoint)")
    args = parser.parse_args()
    pixel = [128, 128]
    c = DapClient("--no-watch")
    try:
        launch = {"shader": args.shader, "pixel": pixel, "size": SIZE, "stopOnEntry": True}
        t0 = time.perf_counter()
        c.request("initialize", {"adapterID": "shaderdbg"})
        c.request("launch", launch)
        launch_ms = (time.perf_counter() - t0) * 1e3
        c.event("initialized")
        c.request("configurationDone")
        c.event("stopped")

        def view():
            frame = c.top()[0]["id"]
            c.variables(frame)

        steps, backs, viewed, conts, revs = [], [], [], [], []
        for _ in range(args.reps):
            steps.append(timed(lambda: c.stopped("next")))
            viewed.append(timed(lambda: (c.stopped("stepIn"), view())))
            backs.append(timed(lambda: c.stopped("stepBack")))
        c.request("setBreakpoints", {"source": {"path": args.shader}, "breakpoints": [{"line": args.line}]})
        c.stopped("reverseContinue")
        for _ in range(args.reps):
            conts.append(timed(lambda: c.stopped("continue")))
            revs.append(timed(lambda: c.stopped("reverseContinue")))
    finally:
        c.close()
    fresh = [timed(lambda: subprocess.run([sys.executable, "-m", "shaderdbg", "trace", "--shader", args.shader,
                                           "--at", ",".join(map(str, pixel)), "--size", SIZE, "--json"],
                                          check=True, stdout=subprocess.DEVNULL)) for _ in range(3)]
    base = statistics.median(fresh)
    rows = [("next → stopped", steps), ("stepBack → stopped", backs), ("stepIn + stackTrace + Locals", viewed),
            ("continue → breakpoint", conts), ("reverseContinue → breakpoint", revs)]
    print(f"shaderdbg dap on {Path(args.shader).name} at {SIZE}, pixel {pixel}, {args.reps} reps (medians)")
    print(f"  {'fresh trace --at process':32s} {base:8.1f} ms")
    print(f"  {'initialize + launch':32s} {launch_ms:8.1f} ms  ({launch_ms / base:.2f}x)")
    for name, ms in rows:
        m = statistics.median(ms)
        print(f"  {name:32s} {m:8.2f} ms  ({m / base:.4f}x of a fresh trace)")
    worst = statistics.median(steps)
    print(f"step aim ≤ 20 ms: {'held' if worst <= 20 else 'MISSED'} ({worst:.2f} ms)")


if __name__ == "__main__":
    main()
