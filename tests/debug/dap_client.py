"""A small Debug Adapter Protocol client for the tests: runs ``shaderdbg dap`` as a subprocess and
speaks DAP to it over its stdin/stdout."""

from __future__ import annotations

import json
import queue
import subprocess
import sys
import threading

TIMEOUT = 30


class DapClient:
    """``shaderdbg dap`` in a subprocess, with requests answered in order and events queued."""

    def __init__(self, *args: str):
        self.proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "dap", *args], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self.seq = 0
        self.responses: dict[int, dict] = {}
        self.events: queue.Queue = queue.Queue()
        self.outputs: list[str] = []           # every output event's text, in order
        self._arrived = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        out = self.proc.stdout
        while True:
            header = out.readline()
            if not header:
                break
            length = int(header.split(b":")[1])
            out.readline()
            message = json.loads(out.read(length))
            if message["type"] == "response":
                with self._arrived:
                    self.responses[message["request_seq"]] = message
                    self._arrived.notify_all()
            else:
                if message.get("event") == "output":
                    self.outputs.append(message["body"]["output"])
                self.events.put(message)

    def request(self, command: str, arguments: dict | None = None, ok: bool = True) -> dict:
        """Send a request and return its response (asserting its success, or its failure with ok=False)."""
        self.seq += 1
        seq = self.seq
        data = json.dumps({"seq": seq, "type": "request", "command": command,
                           "arguments": arguments or {}}).encode()
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(data) + data)
        self.proc.stdin.flush()
        with self._arrived:
            if not self._arrived.wait_for(lambda: seq in self.responses, TIMEOUT):
                raise AssertionError(f"no response to {command} in {TIMEOUT} s; stderr: {self._stderr()}")
            response = self.responses.pop(seq)
        assert response["success"] == ok, (command, response)
        return response

    def event(self, name: str) -> dict:
        """The next event called `name` (the ones before it of other names are dropped)."""
        while True:
            try:
                e = self.events.get(timeout=TIMEOUT)
            except queue.Empty:
                raise AssertionError(f"no '{name}' event in {TIMEOUT} s; stderr: {self._stderr()}") from None
            if e["event"] == name:
                return e

    def stopped(self, command: str, arguments: dict | None = None) -> dict:
        """Send a move and return the body of the stopped event that follows."""
        self.request(command, {"threadId": 1, **(arguments or {})})
        return self.event("stopped")["body"]

    def top(self) -> dict:
        """The stack at the stop, innermost frame first."""
        return self.request("stackTrace", {"threadId": 1})["body"]["stackFrames"]

    def variables(self, frame_id: int, scope: str = "Locals") -> dict[str, dict]:
        """A scope's variables by name (each DAP's variable object)."""
        scopes = self.request("scopes", {"frameId": frame_id})["body"]["scopes"]
        ref = next(s["variablesReference"] for s in scopes if s["name"] == scope)
        return self.children(ref)

    def children(self, ref: int) -> dict[str, dict]:
        return {v["name"]: v for v in self.request("variables", {"variablesReference": ref})["body"]["variables"]}

    def close(self) -> None:
        if self.proc.poll() is None:
            try:
                self.request("disconnect")
            finally:
                try:
                    self.proc.wait(10)
                except subprocess.TimeoutExpired:
                    self.proc.kill()
        self.proc.stdin.close()

    def _stderr(self) -> str:
        if self.proc.poll() is None:
            return "(still running)"
        return self.proc.stderr.read().decode(errors="replace")
