"""Fixtures for the studio's tests: a real server on a free loopback port, the browser driver, the test build."""

from __future__ import annotations

import json
import shutil
import socket
import subprocess
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "web"
PLAYWRIGHT = WEB / "node_modules" / "playwright-core"
ESBUILD = WEB / "node_modules" / "esbuild"
STATIC = ROOT / "src" / "rigkit" / "web" / "static"


class LiveServer:
    """``rigkit.web.server.create_app(**kw)`` served by uvicorn in a thread on 127.0.0.1:<free port>."""

    def __init__(self, **kw):
        import uvicorn

        from rigkit.web.server import create_app

        self.app = create_app(**kw)
        self.store = self.app.store
        self.static_dir = Path(kw.get("static_dir", STATIC))
        sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(("127.0.0.1", 0))
        self.port = sock.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        self.server = uvicorn.Server(uvicorn.Config(self.app, log_level="warning", lifespan="on"))
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [sock]}, daemon=True)
        self.thread.start()
        t = time.monotonic()
        while not self.server.started:
            if time.monotonic() - t > 20 or not self.thread.is_alive():
                raise RuntimeError("studio server did not start")
            time.sleep(0.02)

    def request(self, method, path, *, json_body=None, data=None, sid=None, headers=None):
        """One HTTP request; returns ``(status, headers, body bytes)`` (4xx/5xx too)."""
        h = dict(headers or {})
        if json_body is not None:
            data = json.dumps(json_body).encode()
            h.setdefault("Content-Type", "application/json")
        elif data is not None:
            h.setdefault("Content-Type", "application/octet-stream")  # urllib's default is a form type (refused)
        if sid:
            h["X-Rigkit-Session"] = sid
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                return r.status, r.headers, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.headers, e.read()

    def json(self, method, path, **kw):
        status, headers, body = self.request(method, path, **kw)
        return status, headers.get("X-Rigkit-Session"), json.loads(body) if body else None

    def close(self):
        self.server.should_exit = True
        self.thread.join(timeout=10)


@pytest.fixture
def live_server():
    """A factory: ``live_server(idle_timeout=1.0, ...)`` starts a server, closed after the test."""
    servers = []

    def start(**kw):
        s = LiveServer(**kw)
        servers.append(s)
        return s

    yield start
    for s in servers:
        s.close()


def require_browser():
    """Paths of node, playwright-core and chromium; fails (never skips) with how to install them."""
    node = shutil.which("node")
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    missing = []
    if node is None:
        missing.append("Node.js (`apt-get install nodejs npm`)")
    if chromium is None:
        missing.append("Debian's chromium (`apt-get install chromium`)")
    if not PLAYWRIGHT.is_dir() or not ESBUILD.is_dir():
        missing.append(f"npm packages playwright-core and esbuild (`npm ci` in {WEB})")
    if missing:
        pytest.fail("browser tests need " + ", ".join(missing))
    return node, chromium


def build_test_front_end(node: str, out: Path) -> Path:
    """The front end with the browser tests' hooks (``web/src/testing.js``), built into ``out``.

    The shipped bundle (``src/rigkit/web/static``) has no hooks; the browser
    tests serve this build instead (``create_app(static_dir=out)``).
    """
    proc = subprocess.run([node, str(WEB / "scripts" / "build.mjs"), "--test", str(out)], cwd=WEB,
                          capture_output=True, text=True, timeout=120)
    if proc.returncode != 0 or not (out / "app.js").is_file():
        pytest.fail(f"building the test front end failed: {proc.stderr[-2000:]}")
    return out
