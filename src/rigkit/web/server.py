"""The studio's ASGI app: sessions, size limits, the validated JSON API, the built front end.

The routes are :data:`rigkit.web.protocol.ENDPOINTS` (documented in
``docs/web-api.md``); each session's requests go to its
:class:`~rigkit.web.studio.Studio`.

Sessions
--------
A session is named by an unguessable random id, sent back in the
``rigkit_session`` cookie and the ``X-Rigkit-Session`` header; a client may
send either. An id the server does not know (never issued, or freed after
``idle_timeout`` seconds without a request) starts a *new* session with a new
id: clients can never choose an id. Each session has its own model and lock.

Security
--------
Request bodies are limited (``max_body`` bytes, ``max_upload`` for imports
and session files; 413 beyond), every field is validated before the library
sees it (400 with ``{"error": message}`` otherwise, model unchanged), nothing
a client sends is ever used as a file path (uploads are parsed from memory,
nothing is written to disk), and the server binds to 127.0.0.1 unless told
otherwise. The app writes nothing into the installed package: the front end
is served read-only from ``static_dir``.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import secrets
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, PlainTextResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from rigkit.core.errors import InputError
from rigkit.web import STATIC_DIR
from rigkit.web.protocol import (
    COOKIE,
    ENDPOINTS,
    HEADER,
    IDLE_TIMEOUT,
    MAX_BODY,
    MAX_SESSIONS,
    MAX_UPLOAD,
    UPLOAD_ROUTES,
)
from rigkit.web.studio import Studio

log = logging.getLogger("rigkit.web")


# ------------------------------------------------------------------ sessions
@dataclass
class Session:
    sid: str
    studio: Studio
    last_used: float = field(default_factory=time.monotonic)


class SessionStore:
    """Sessions by id, freed after ``idle_timeout`` seconds without a request.

    Parameters
    ----------
    factory : callable
        Makes a :class:`Studio` for a new session.
    idle_timeout : float
        Seconds of inactivity after which a session is freed.
    max_sessions : int
        Sessions held at once.
    """

    def __init__(self, factory, idle_timeout: float = IDLE_TIMEOUT, max_sessions: int = MAX_SESSIONS):
        self.factory = factory
        self.idle_timeout = float(idle_timeout)
        self.max_sessions = int(max_sessions)
        self._sessions: dict[str, Session] = {}
        self._lock = threading.Lock()
        self.freed = 0

    def __len__(self) -> int:
        return len(self._sessions)

    def __contains__(self, sid) -> bool:
        return sid in self._sessions

    def sweep(self, now: float | None = None) -> int:
        """Free idle sessions; returns how many."""
        now = time.monotonic() if now is None else now
        with self._lock:
            dead = [s for s, v in self._sessions.items() if now - v.last_used > self.idle_timeout]
            for s in dead:
                del self._sessions[s]
            self.freed += len(dead)
        return len(dead)

    def get(self, sid: str | None) -> tuple[Session, bool]:
        """The session named ``sid``, or a new one; returns ``(session, created)``."""
        self.sweep()
        with self._lock:
            s = self._sessions.get(sid) if isinstance(sid, str) else None
            if s is not None:
                s.last_used = time.monotonic()
                return s, False
            if len(self._sessions) >= self.max_sessions:
                raise StoreFull()
        studio = self.factory()  # outside the lock: may import the library
        with self._lock:
            new = Session(secrets.token_urlsafe(24), studio)
            self._sessions[new.sid] = new
        return new, True


class StoreFull(Exception):
    pass


# ---------------------------------------------------------------- middleware
class BodyLimit:
    """Pure ASGI middleware: 413 for bodies over the limit (declared or streamed)."""

    def __init__(self, app, max_body: int, max_upload: int):
        self.app, self.max_body, self.max_upload = app, int(max_body), int(max_upload)

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        limit = self.max_upload if scope["path"].startswith(UPLOAD_ROUTES) else self.max_body
        headers = dict(scope.get("headers") or [])
        declared = headers.get(b"content-length")
        if declared is not None:
            try:
                n = int(declared)
            except ValueError:
                return await _send_error(send, 400, "invalid Content-Length")
            if n > limit:
                if n <= DRAIN_FACTOR * limit:
                    await _drain(receive, DRAIN_FACTOR * limit)
                return await _send_error(send, 413, f"request body of {n} bytes exceeds the limit of {limit} bytes")
        # read (at most limit + 1 bytes of) the body up front, then replay it
        chunks, size, more = [], 0, True
        while more:
            msg = await receive()
            if msg["type"] == "http.disconnect":
                return
            body = msg.get("body", b"")
            size += len(body)
            if size > limit:
                if more:
                    await _drain(receive, DRAIN_FACTOR * limit - size)
                return await _send_error(send, 413, f"request body exceeds the limit of {limit} bytes")
            chunks.append(body)
            more = msg.get("more_body", False)
        data = b"".join(chunks)
        done = False

        async def replay():
            nonlocal done
            if not done:
                done = True
                return {"type": "http.request", "body": data, "more_body": False}
            return await receive()

        return await self.app(scope, replay, send)


#: a body over the limit but within this many times it is read and discarded
#: before the 413 goes out, so ordinary clients (which send the whole body
#: before reading the answer) see the 413 instead of a reset connection;
#: anything larger is answered at once
DRAIN_FACTOR = 8


async def _drain(receive, budget: int) -> None:
    """Read and discard at most ``budget`` more bytes of the request body."""
    while budget > 0:
        msg = await receive()
        if msg["type"] == "http.disconnect":
            return
        budget -= len(msg.get("body", b""))
        if not msg.get("more_body", False):
            return


async def _send_error(send, status: int, message: str):
    body = json.dumps({"error": message}).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()),
                            (b"connection", b"close")]})
    await send({"type": "http.response.body", "body": body})


# ---------------------------------------------------------------------- app
class FrontEnd:
    """The built front end's files from ``directory`` (read only), or 404 while it is not built."""

    def __init__(self, directory: Path):
        self.directory = Path(directory)
        self.files = StaticFiles(directory=self.directory, check_dir=False)

    async def __call__(self, scope, receive, send):
        if not self.directory.is_dir():
            return await PlainTextResponse("front end not built", 404)(scope, receive, send)
        return await self.files(scope, receive, send)


def create_app(*, idle_timeout: float = IDLE_TIMEOUT, max_body: int = MAX_BODY, max_upload: int = MAX_UPLOAD,
               max_sessions: int = MAX_SESSIONS, studio_factory=None, warm: bool = True, static_dir=None):
    """Build the studio's ASGI application.

    Parameters
    ----------
    idle_timeout : float
        Seconds after which an idle session is freed (default 30 min).
    max_body, max_upload : int
        Request body limits in bytes: ordinary requests / imports and session files.
    max_sessions : int
        Sessions held at once.
    studio_factory : callable, optional
        Makes a session's :class:`~rigkit.web.studio.Studio` (default ``Studio()``).
    warm : bool
        At start-up, build one small part in a background thread, so that the
        first stroke does not pay for importing and initialising the library.
    static_dir : str or Path, optional
        The built front end (``index.html``, ``app.js``, ``style.css``); default
        :data:`rigkit.web.STATIC_DIR`, where ``npm run build`` in ``web/``
        writes it. Only read: a missing folder means ``GET /`` answers 503.

    Returns
    -------
    app
        An ASGI app; ``app.state.store`` is the :class:`SessionStore`.
    """
    store = SessionStore(studio_factory or Studio, idle_timeout, max_sessions)
    static_dir = Path(STATIC_DIR if static_dir is None else static_dir)

    def session_of(request: Request) -> tuple[Session, bool]:
        sid = request.headers.get(HEADER) or request.cookies.get(COOKIE)
        return store.get(sid)

    def reply(session: Session, created: bool, response: Response) -> Response:
        response.headers[HEADER] = session.sid
        response.headers["Cache-Control"] = "no-store"
        if created:
            response.set_cookie(COOKIE, session.sid, httponly=True, samesite="strict", path="/")
        return response

    def endpoint(fn):
        async def handler(request: Request):
            try:
                session, created = session_of(request)
            except StoreFull:
                return JSONResponse({"error": "too many sessions; try again later"}, status_code=503)
            try:
                resp = await fn(request, session)
            except InputError as err:
                resp = JSONResponse({"error": str(err)}, status_code=400)
            except Exception as err:  # a bug: the model is unchanged (operations commit last); say so
                log.exception("internal error in %s", request.url.path)
                resp = JSONResponse({"error": f"internal error ({type(err).__name__}: {err})"}, status_code=500)
            return reply(session, created, resp)

        return handler

    async def json_body(request: Request):
        raw = await request.body()
        try:
            return json.loads(raw)
        except (ValueError, UnicodeDecodeError) as exc:
            raise InputError(f"request body is not valid JSON ({exc})", "body") from None

    async def model(request: Request, s: Session):
        posed = request.query_params.get("posed") in ("1", "true")

        def work():
            with s.studio.lock:
                return s.studio.state(posed=posed)

        return JSONResponse(await run_in_threadpool(work))

    async def op(request: Request, s: Session):
        req = await json_body(request)
        return JSONResponse(await run_in_threadpool(s.studio.apply, req))

    async def status(_request: Request, s: Session):
        st = s.studio
        return JSONResponse({"busy": st.busy, "rev": st.rev, "sessions": len(store)})

    async def export(_request: Request, s: Session):
        data = await run_in_threadpool(s.studio.glb)
        return Response(data, media_type="model/gltf-binary",
                        headers={"Content-Disposition": 'attachment; filename="rigkit-model.glb"'})

    async def session_get(_request: Request, s: Session):
        text = await run_in_threadpool(s.studio.session_json)
        return Response(text, media_type="application/json",
                        headers={"Content-Disposition": 'attachment; filename="rigkit-session.json"'})

    async def session_post(request: Request, s: Session):
        raw = await request.body()
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise InputError("session file is not UTF-8 text", "session") from None
        return JSONResponse(await run_in_threadpool(s.studio.load_session, text))

    async def import_(request: Request, s: Session):
        fmt = request.query_params.get("format")
        if fmt == "glb":
            data = await request.body()
            return JSONResponse(await run_in_threadpool(s.studio.import_glb, data))
        if fmt == "obj":
            req = await json_body(request)
            if not isinstance(req, dict) or not isinstance(req.get("obj"), str):
                raise InputError('OBJ import needs {"obj": "<OBJ text>", "tgf": "<TGF text>"}', "import")
            tgf = req.get("tgf")
            if tgf is not None and not isinstance(tgf, str):
                raise InputError("tgf must be TGF text", "import")
            return JSONResponse(await run_in_threadpool(s.studio.import_obj_tgf, req["obj"], tgf))
        raise InputError("format must be 'glb' or 'obj'", "format")

    async def health(_request: Request):
        return JSONResponse({"ok": True, "sessions": len(store), "static": (static_dir / "index.html").is_file()})

    async def index(_request: Request):
        page = static_dir / "index.html"
        if not page.is_file():
            return PlainTextResponse("front end not built: run `npm install && npm run build` in web/", 503)
        return FileResponse(page, headers={"Cache-Control": "no-store"})

    async def reaper():
        while True:
            await asyncio.sleep(max(0.05, min(60.0, store.idle_timeout / 4)))
            store.sweep()

    @contextlib.asynccontextmanager
    async def lifespan(_app):
        if warm:
            threading.Thread(target=warm_up, name="rigkit-warm-up", daemon=True).start()
        t = asyncio.get_running_loop().create_task(reaper())
        try:
            yield
        finally:
            t.cancel()

    handlers = {"index": index, "health": health, "model": model, "status": status, "op": op, "export": export,
                "session_get": session_get, "session_post": session_post, "import": import_}
    routes, seen = [], set()
    for e in ENDPOINTS:  # the protocol's table is the one list of routes
        if (e.method, e.route) in seen:
            continue
        seen.add((e.method, e.route))
        if e.name == "static":
            routes.append(Mount("/static", app=FrontEnd(static_dir), name="static"))
        else:
            h = handlers[e.name]
            routes.append(Route(e.route, endpoint(h) if e.session else h, methods=[e.method]))
    app = Starlette(routes=routes, lifespan=lifespan)
    app.state.store = store
    return BodyLimitApp(app, store, max_body, max_upload)


class BodyLimitApp(BodyLimit):
    """The app behind its body limit, keeping ``.state.store`` reachable."""

    def __init__(self, app, store, max_body, max_upload):
        super().__init__(app, max_body, max_upload)
        self.state = app.state
        self.store = store


def warm_up() -> None:
    """Build one small part in a throwaway model (the library's first call initialises its caches)."""
    try:
        t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
        Studio().apply({"op": "add_part", "stroke": np.c_[400 + 120 * np.cos(t), 300 + 50 * np.sin(t)].tolist()})
    except Exception:  # never fatal: the first real request will report the problem
        log.warning("warm-up failed", exc_info=True)
