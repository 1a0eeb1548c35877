"""`shaderdbg serve` from the command line: its URL first, on 127.0.0.1; bad input is a one-line error."""

from __future__ import annotations

import socket
import subprocess
import sys
import threading
import urllib.error
import urllib.request

from ..conftest import run_cli


def test_a_missing_shader_is_a_usage_error(tmp_path):
    result = run_cli("serve", str(tmp_path / "nope.frag"), "--no-open", code=2)
    assert result.stderr.startswith("error: shader ") and "does not exist" in result.stderr
    assert "Traceback" not in result.stderr


def test_a_port_in_use_is_a_usage_error():
    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        result = run_cli("serve", "--no-open", "--port", str(port), code=2)
    assert result.stderr.startswith(f"error: cannot listen on 127.0.0.1:{port}")


def test_the_first_line_is_the_url_and_it_needs_its_token(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", "--no-open"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        first: list[str] = []
        reader = threading.Thread(target=lambda: first.append(proc.stdout.readline()), daemon=True)
        reader.start()
        reader.join(60)
        url = first[0].strip() if first else ""
        assert url.startswith("http://127.0.0.1:") and "/?token=" in url
        with urllib.request.urlopen(url, timeout=30) as page:
            assert page.status == 200 and b"shaderdbg" in page.read()
        try:
            urllib.request.urlopen(url.split("?")[0], timeout=30)
            refused = None
        except urllib.error.HTTPError as e:
            refused = e.code
        assert refused == 403
    finally:
        proc.terminate()
        proc.wait(15)
