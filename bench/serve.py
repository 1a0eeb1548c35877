"""`shaderdbg serve`'s latencies against the bare command line doing the same work, in one run.

    python bench/serve.py [--reps N]

- save → updated frame: the shader file saved, the server's push received over the websocket, then what
  the page asks for first (the session again, and the 256x256 frame of the chosen variable), against a fresh
  `shaderdbg inspect VAR --size 256x256 --json` process (aim: ≤ 300 ms); then what follows it (the output's
  colour, the pinned pixel's trace: new programs, since the source changed);
- click → trace: one pixel's trace asked of the running server (a new pixel each time, the shader unchanged),
  against a fresh `shaderdbg trace --at X,Y --json` process (aim: ≤ 150 ms);
- save → the paper's view (GPU | paper | error of one step, the check's mapping and verdicts): the shader
  saved, the push received, the view asked for (the check runs again: the file changed), against a fresh
  `shaderdbg check FILE --against blinn_phong --json` process; then another step's view of the unchanged
  file (the check kept: one step's arrays).

The server runs as a user runs it (`shaderdbg serve FILE --scene FILE --no-open --port 0`), on 127.0.0.1.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

from websockets.sync.client import connect

from shaderdbg import resources

SIZE = "256x256"


def post(url: str, path: str, doc: dict) -> dict:
    base, token = url.split("/?token=")
    request = urllib.request.Request(f"{base}/{path}?token={token}", json.dumps(doc).encode(),
                                     {"Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=60) as r:
        return json.loads(r.read())


def get(url: str, path: str) -> dict:
    base, token = url.split("/?token=")
    with urllib.request.urlopen(f"{base}/{path}?token={token}", timeout=60) as r:
        return json.loads(r.read())


def cli_ms(args: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "shaderdbg", *args], check=True, stdout=subprocess.DEVNULL)
    return (time.perf_counter() - t) * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reps", type=int, default=10)
    reps = parser.parse_args().reps
    folder = Path(tempfile.mkdtemp(prefix="bench-serve-"))
    shader, scene = folder / "phong.frag", folder / "phong.toml"
    source = resources.load_shader("blinn_phong")[1]
    shader.write_text(source)
    scene.write_text(resources.bundled_text("blinn_phong.toml").replace('size = "64x64"', f'size = "{SIZE}"'))
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", str(shader), "--scene", str(scene),
                             "--against", "blinn_phong", "--no-open", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        url = proc.stdout.readline().strip()
        ws_url = url.replace("http://", "ws://").replace("/?token=", "/ws?token=")
        frame = {"variable": "diffuse", "size": SIZE}
        colour = {"variable": "frag_color", "colour": "frag_color", "size": SIZE}
        pixel = {"x": 128, "y": 128, "size": SIZE}
        post(url, "api/frame", frame), post(url, "api/trace", pixel)        # warm: context, programs
        post(url, "api/against", {"variable": "diffuse"})
        saves, follows, clicks, cli_frames, cli_traces = [], [], [], [], []
        papers, steps, cli_checks = [], [], []
        with connect(ws_url) as ws:
            for i in range(reps):
                t = time.perf_counter()
                shader.write_text(source + f"\n// save {i}\n")
                while json.loads(ws.recv(timeout=30)).get("event") != "changed":
                    pass
                pushed = time.perf_counter()
                get(url, "api/session")
                post(url, "api/frame", frame)
                saves.append(((time.perf_counter() - t) * 1e3, (pushed - t) * 1e3))
                post(url, "api/frame", colour)
                post(url, "api/trace", pixel)
                follows.append((time.perf_counter() - t) * 1e3)
                for k in range(3):
                    t = time.perf_counter()
                    post(url, "api/trace", {**pixel, "x": 10 + 50 * k + i, "y": 20 + i})
                    clicks.append((time.perf_counter() - t) * 1e3)
                cli_frames.append(cli_ms(["inspect", "diffuse", "--shader", str(shader), "--scene", str(scene),
                                          "--size", SIZE, "--json"]))
                cli_traces.append(cli_ms(["trace", "--shader", str(shader), "--scene", str(scene), "--size", SIZE,
                                          "--at", "128,128", "--json"]))
                t = time.perf_counter()
                shader.write_text(source + f"\n// save {i} again\n")
                while json.loads(ws.recv(timeout=30)).get("event") != "changed":
                    pass
                post(url, "api/against", {"variable": "diffuse"})
                papers.append((time.perf_counter() - t) * 1e3)
                t = time.perf_counter()
                post(url, "api/against", {"variable": ["half_vector", "n_dot_h", "specular"][i % 3]})
                steps.append((time.perf_counter() - t) * 1e3)
                cli_checks.append(cli_ms(["check", str(shader), "--against", "blinn_phong", "--json"]))
        med = statistics.median
        print(f"save → updated frame at {SIZE}: {med(s for s, _ in saves):.0f} ms median "
              f"(of which the push {med(p for _, p in saves):.0f} ms; aim ≤ 300) — "
              f"`shaderdbg inspect` process: {med(cli_frames):.0f} ms")
        print(f"  … with the output's colour and the pinned pixel's trace after it: {med(follows):.0f} ms median")
        print(f"click → trace: {med(clicks):.0f} ms median (aim ≤ 150) — "
              f"`shaderdbg trace --at` process: {med(cli_traces):.0f} ms")
        print(f"save → the paper's view (check again, one step's GPU | paper | error): {med(papers):.0f} ms median — "
              f"`shaderdbg check --against` process: {med(cli_checks):.0f} ms")
        print(f"  … another step of the unchanged file (the check kept): {med(steps):.0f} ms median")
        print(f"({reps} saves, {len(clicks)} clicks, interleaved with the processes)")
    finally:
        proc.terminate()
        proc.wait(15)


if __name__ == "__main__":
    main()
