"""A real LSP session with `sctc lsp` over stdio: JSON-RPC frames in and out of the process,
as an editor sends them."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from sctc.paths import skills_dir


class Client:
    """A minimal LSP client: Content-Length framed JSON-RPC over the server's pipes."""

    def __init__(self) -> None:
        self.p = subprocess.Popen(
            [sys.executable, "-m", "sctc.cli", "lsp"], stdin=subprocess.PIPE, stdout=subprocess.PIPE
        )
        self.n = 0
        self.notes: list[dict] = []
        # a server that stops answering fails the test instead of hanging it
        self.watchdog = threading.Timer(120.0, self.p.kill)
        self.watchdog.start()

    def send(self, msg: dict) -> None:
        body = json.dumps(msg).encode()
        self.p.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.p.stdin.flush()

    def read(self) -> dict:
        head = b""
        while not head.endswith(b"\r\n\r\n"):
            c = self.p.stdout.read(1)
            if not c:
                raise EOFError("the server closed its output")
            head += c
        n = int(
            next(
                h for h in head.decode().split("\r\n") if h.lower().startswith("content-length")
            ).split(":")[1]
        )
        return json.loads(self.p.stdout.read(n))

    def request(self, method: str, params: dict) -> dict:
        self.n += 1
        self.send({"jsonrpc": "2.0", "id": self.n, "method": method, "params": params})
        while True:
            m = self.read()
            if m.get("id") == self.n and "method" not in m:
                assert "error" not in m, m
                return m["result"]
            self.notes.append(m)

    def notify(self, method: str, params: dict) -> None:
        self.send({"jsonrpc": "2.0", "method": method, "params": params})

    def diagnostics(self, uri: str, timeout: float = 60.0) -> list[dict]:
        t0 = time.time()
        while time.time() - t0 < timeout:
            for i, m in enumerate(self.notes):
                if (
                    m.get("method") == "textDocument/publishDiagnostics"
                    and m["params"]["uri"] == uri
                ):
                    self.notes.pop(i)
                    return m["params"]["diagnostics"]
            self.notes.append(self.read())
        raise TimeoutError("no diagnostics")

    def close(self) -> None:
        try:
            self.request("shutdown", None)
            self.notify("exit", None)
            self.p.wait(10)
        finally:
            self.watchdog.cancel()
            if self.p.poll() is None:
                self.p.kill()


@pytest.fixture()
def client():
    c = Client()
    res = c.request("initialize", {"processId": None, "rootUri": None, "capabilities": {}})
    caps = res["capabilities"]
    assert caps["hoverProvider"] and caps["definitionProvider"]
    assert caps["documentSymbolProvider"] and caps["documentFormattingProvider"]
    assert "." in caps["completionProvider"]["triggerCharacters"]
    c.notify("initialized", {})
    yield c
    c.close()


def _open(c: Client, path: Path, text: str) -> str:
    uri = path.resolve().as_uri()
    c.notify(
        "textDocument/didOpen",
        {"textDocument": {"uri": uri, "languageId": "sct", "version": 1, "text": text}},
    )
    return uri


def test_a_live_session(client, tmp_path):
    src = (skills_dir() / "open_drawer.sct").read_text()
    # the skill beside the bundled library, so that its import resolves
    path = skills_dir() / "_lsp_test_drawer.sct"
    lines = src.splitlines()
    try:
        path.write_text(src)
        uri = _open(client, path, src)
        assert client.diagnostics(uri) == []
        # an unsaved edit: an unknown phase, flagged at its line and column with the CLI's code
        bad = src.replace("-> pull when grasped(drawer)", "-> pul when grasped(drawer)")
        client.notify(
            "textDocument/didChange",
            {"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": bad}]},
        )
        (d,) = client.diagnostics(uri)
        row = next(i for i, x in enumerate(bad.splitlines()) if "-> pul when" in x)
        assert d["code"] == "unknown-phase" and d["severity"] == 1
        assert d["range"]["start"]["line"] == row
        # the CLI's span, exactly (sctc lint prints it as file:line:col)
        from sctc.verify import check_file

        (cli,) = check_file(path, overrides={str(path.resolve()): bad}).diagnostics
        assert (cli.code, cli.span.line - 1, cli.span.column - 1) == (
            d["code"],
            d["range"]["start"]["line"],
            d["range"]["start"]["character"],
        )
        client.notify(
            "textDocument/didChange",
            {"textDocument": {"uri": uri, "version": 3}, "contentChanges": [{"text": src}]},
        )
        assert client.diagnostics(uri) == []

        def pos(needle: str, off: int = 1) -> dict:
            i = next(k for k, x in enumerate(lines) if needle in x)
            return {"line": i, "character": lines[i].index(needle) + off}

        doc = {"uri": uri}
        h = client.request("textDocument/hover", {"textDocument": doc, "position": pos("5 cm")})
        assert "0.05 m" in h["contents"]["value"]
        h = client.request(
            "textDocument/hover", {"textDocument": doc, "position": pos("within_cone", 3)}
        )
        assert "half_angle: angle" in h["contents"]["value"]
        loc = client.request(
            "textDocument/definition", {"textDocument": doc, "position": pos("within_cone", 3)}
        )
        assert loc["uri"].endswith("lib/motion.sct")
        i = next(k for k, x in enumerate(lines) if "drawer.grasp" in x)
        at = {"line": i, "character": lines[i].index("drawer.") + len("drawer.")}
        comp = client.request("textDocument/completion", {"textDocument": doc, "position": at})
        labels = {x["label"] for x in comp["items"]}
        assert {"grasp", "handle", "origin"} <= labels
        syms = client.request("textDocument/documentSymbol", {"textDocument": doc})
        assert {"approach", "grasp", "pull", "release"} <= {s["name"] for s in syms}
        messy = src.replace("  phase pull", "  phase    pull")
        client.notify(
            "textDocument/didChange",
            {"textDocument": {"uri": uri, "version": 4}, "contentChanges": [{"text": messy}]},
        )
        client.diagnostics(uri)
        opts = {"tabSize": 2, "insertSpaces": True}
        (edit,) = client.request("textDocument/formatting", {"textDocument": doc, "options": opts})
        assert edit["newText"] == src
    finally:
        path.unlink(missing_ok=True)
