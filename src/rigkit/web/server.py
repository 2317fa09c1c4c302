"""The studio's ASGI app: sessions, size limits, the validated JSON API, the built front end.

The routes are :data:`rigkit.web.protocol.ENDPOINTS` (documented in
``docs/web-api.md``); each session's requests go to its
:class:`~rigkit.web.studio.Studio`.

Sessions
--------
A session is named by an unguessable random id, sent back in the
``rigkit_session`` cookie and the ``X-Rigkit-Session`` header; a client may
send either. Only a state change (a ``POST``) creates a session; a read
without a known session answers for an empty model and creates nothing. An
id the server does not know (never issued, or freed after ``idle_timeout``
seconds without a request) is answered with ``X-Rigkit-Session-Expired: 1``;
an operation sent with it is refused (409, the model it was meant for is
gone) and a new session starts: clients can never choose an id. Each
session has its own model and lock. When ``max_sessions`` are held, a session
holding no work (an empty model, nothing to undo) is freed for a new one,
else the one idle longest, a client's own once it holds
``max_sessions_per_client``; a session with work used in the last
``min_idle`` seconds is never freed for another (503 instead).

Security
--------
Request bodies are limited (``max_body`` bytes, ``max_upload`` for imports
and session files; 413 beyond), every field is validated before the library
sees it (400 with ``{"error": message}`` otherwise, model unchanged), nothing
a client sends is ever used as a file path (uploads are parsed from memory,
nothing is written to disk), and the server binds to 127.0.0.1 unless told
otherwise. Other sites are refused (403): a ``Host`` that is not this
machine's name (DNS rebinding), an ``Origin`` other than the page's own, and a
``Sec-Fetch-Site`` other than ``same-origin``/``none`` on the API; a ``POST``
must have a JSON or binary content type (415 otherwise), which a page of
another origin cannot send without a CORS preflight that the server never
grants. Error bodies never carry exception text or server paths
(docs/security.md). The app writes nothing into the installed package: the front end
is served read-only from ``static_dir``.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import math
import secrets
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, PlainTextResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from rigkit.core.errors import InputError
from rigkit.web import STATIC_DIR
from rigkit.web.protocol import (
    COOKIE,
    ENDPOINTS,
    EXPIRED_HEADER,
    EXPIRED_MESSAGE,
    HEADER,
    IDLE_TIMEOUT,
    LOCAL_HOSTS,
    MAX_BODY,
    MAX_SESSIONS,
    MAX_SESSIONS_PER_CLIENT,
    MAX_UPLOAD,
    MIN_IDLE,
    UPLOAD_ROUTES,
)
from rigkit.web.studio import Studio

log = logging.getLogger("rigkit.web")


# ------------------------------------------------------------------ sessions
@dataclass
class Session:
    sid: str
    studio: Studio
    client: str = ""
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

    def __init__(self, factory, idle_timeout: float = IDLE_TIMEOUT, max_sessions: int = MAX_SESSIONS,
                 max_per_client: int | None = None, min_idle: float = MIN_IDLE):
        self.factory = factory
        self.idle_timeout = float(idle_timeout)
        self.max_sessions = int(max_sessions)
        self.max_per_client = int(max_per_client or max_sessions)
        self.min_idle = float(min_idle)
        self._sessions: dict[str, Session] = {}
        self._lock = threading.Lock()
        self.freed = 0
        self.evicted = 0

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

    def lookup(self, sid: str | None) -> Session | None:
        """The session named ``sid`` (its idle clock restarted), or None; never creates one."""
        self.sweep()
        with self._lock:
            s = self._sessions.get(sid) if isinstance(sid, str) else None
            if s is not None:
                s.last_used = time.monotonic()
            return s

    def create(self, client: str = "") -> Session:
        """A new session for ``client`` (its address), freeing the longest-idle one when full.

        The session freed is one holding no work (an empty model with nothing
        to undo) if there is one, else the one idle longest. Raises
        :class:`StoreFull` when every candidate holds work and was used in the
        last ``min_idle`` seconds.
        """
        self.sweep()
        studio = self.factory()  # outside the lock: may import the library
        with self._lock:
            now = time.monotonic()
            own = [v for v in self._sessions.values() if v.client == client]
            pool = own if len(own) >= self.max_per_client else (
                list(self._sessions.values()) if len(self._sessions) >= self.max_sessions else [])
            if pool:
                # a session holding no work (no parts, nothing to undo) goes first, whatever its age; one with work
                # only after min_idle seconds unused
                empty = [v for v in pool if v.studio.empty]
                idle = empty or [v for v in pool if now - v.last_used >= self.min_idle]
                if not idle:
                    raise StoreFull()
                victim = min(idle, key=lambda v: v.last_used)
                del self._sessions[victim.sid]
                self.evicted += 1
                log.info("freed an idle session for a new one (%d held)", len(self._sessions))
            new = Session(secrets.token_urlsafe(24), studio, client=client)
            self._sessions[new.sid] = new
        return new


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
    body = json.dumps({"error": message}).encode()  # ensure_ascii: any text encodes
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode()),
                            (b"connection", b"close")]})
    await send({"type": "http.response.body", "body": body})


# ------------------------------------------------------------- other sites
def host_name(host: str) -> str:
    """The name part of a ``Host`` header (``[::1]:8000`` -> ``::1``, ``LocalHost:80`` -> ``localhost``).

    Examples
    --------
    >>> host_name("[::1]:8000"), host_name("LocalHost:80"), host_name("127.0.0.1")
    ('::1', 'localhost', '127.0.0.1')
    """
    host = host.strip().lower()
    if host.startswith("["):
        return host[1:].split("]", 1)[0]
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


def foreign(scope, allowed_hosts: frozenset) -> tuple[int, str] | None:
    """Why a request comes from another site, as ``(status, message)``, or None when it is the studio's own.

    A ``Host`` not in ``allowed_hosts`` (DNS rebinding: a remote name resolving
    to 127.0.0.1), an ``Origin`` that is not ``http://<Host>``, or (on
    ``/api/``) a ``Sec-Fetch-Site`` other than ``same-origin`` or ``none``
    (another site, or another port of 127.0.0.1, in the same browser) is
    refused with 403; a ``POST`` without a JSON or binary content type (which
    a form or a ``text/plain`` fetch of another page could send without a CORS
    preflight) with 415.
    """
    headers = {}
    for k, v in scope.get("headers") or []:
        headers.setdefault(k.decode("latin-1").lower(), v.decode("latin-1"))
    host = headers.get("host", "")
    if host_name(host) not in allowed_hosts:
        return 403, "this server answers only to its own address (the Host header names another site)"
    origin = headers.get("origin")
    if origin is not None and origin.lower() not in (f"http://{host}".lower(), f"https://{host}".lower()):
        return 403, "cross-origin requests are refused"
    path = scope.get("path", "")
    if path.startswith("/api/") and headers.get("sec-fetch-site", "same-origin") not in ("same-origin", "none"):
        return 403, "requests from other sites are refused"
    if scope.get("method") == "POST":
        ctype = headers.get("content-type", "").split(";", 1)[0].strip().lower()
        if ctype not in POST_TYPES:
            return 415, f"a POST must have Content-Type {' or '.join(sorted(POST_TYPES))}"
    return None


#: content types a POST may have: none of them can be sent by another site's page without a CORS preflight
POST_TYPES = frozenset({"application/json", "application/octet-stream", "model/gltf-binary"})


def flag(request: Request, name: str, default: bool) -> bool:
    """A boolean query parameter (``1``/``true``/``0``/``false``), or ``default`` when absent; 400 otherwise."""
    raw = request.query_params.get(name)
    if raw is None:
        return default
    if raw.lower() in ("1", "true"):
        return True
    if raw.lower() in ("0", "false"):
        return False
    raise InputError(f"{name} must be 1 or 0", name)


def json_answer(content, status_code: int = 200) -> Response:
    """A JSON answer with non-ASCII escaped (lone surrogates from a request cannot break it)."""
    body = json.dumps(content, ensure_ascii=True, allow_nan=False, separators=(",", ":")).encode("ascii")
    return Response(body, status_code=status_code, media_type="application/json")


#: what a bug's 500 answer says (the details go to the server's log, never to the client)
INTERNAL_ERROR = "internal error: the model is unchanged; the server's log has the details"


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
               max_sessions: int = MAX_SESSIONS, max_sessions_per_client: int = MAX_SESSIONS_PER_CLIENT,
               min_idle: float = MIN_IDLE, allowed_hosts=LOCAL_HOSTS, studio_factory=None, warm: bool = True,
               static_dir=None):
    """Build the studio's ASGI application.

    Parameters
    ----------
    idle_timeout : float
        Seconds after which an idle session is freed (default 30 min).
    max_body, max_upload : int
        Request body limits in bytes: ordinary requests / imports and session files.
    max_sessions : int
        Sessions held at once.
    max_sessions_per_client : int
        Sessions one client address holds at once (its own idlest is freed for a new one).
    min_idle : float
        A session used within this many seconds is never freed for another.
    allowed_hosts : iterable of str
        Host names (without port) the server answers to; default this
        machine's loopback names (:data:`rigkit.web.protocol.LOCAL_HOSTS`).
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
    factory = studio_factory or (lambda: Studio(max_session_bytes=max_upload))
    store = SessionStore(factory, idle_timeout, max_sessions, max_sessions_per_client, min_idle)
    static_dir = Path(STATIC_DIR if static_dir is None else static_dir)
    blank = Session("", factory())  # what a read without a session sees; reads never change it

    def reply(session: Session | None, created: bool, expired: bool, response: Response) -> Response:
        if session is not None:
            response.headers[HEADER] = session.sid
        if expired:
            response.headers[EXPIRED_HEADER] = "1"
        response.headers["Cache-Control"] = "no-store"
        if created:
            response.set_cookie(COOKIE, session.sid, httponly=True, samesite="strict", path="/")
        return response

    async def answer(fn, request: Request, session: Session) -> Response:
        try:
            return await fn(request, session)
        except InputError as err:
            return json_answer({"error": str(err)}, status_code=400)
        except RecursionError:
            return json_answer({"error": "the request is nested too deeply"}, status_code=400)
        except MemoryError:
            log.error("out of memory in %s", request.url.path)
            return json_answer({"error": "the request needs more memory than the server has; the model is unchanged"},
                            status_code=413)
        except Exception:  # a bug: the model is unchanged (operations commit last); say so, without details
            log.exception("internal error in %s", request.url.path)
            return json_answer({"error": INTERNAL_ERROR}, status_code=500)

    def endpoint(fn, mutates: bool):
        async def handler(request: Request):
            sid = request.headers.get(HEADER) or request.cookies.get(COOKIE)
            session = store.lookup(sid)
            expired = session is None and bool(sid)
            if session is None and not mutates:  # a read: answer for an empty model, create nothing
                return reply(None, False, expired, await answer(fn, request, blank))
            created = False
            if session is None:
                client = request.client.host if request.client else ""
                try:
                    session = store.create(client)
                except StoreFull:
                    return reply(None, False, expired, json_answer(
                        {"error": "too many sessions in use; try again in a minute"}, status_code=503))
                created = True
                if expired and request.url.path == "/api/op":
                    return reply(session, True, True, json_answer({"error": EXPIRED_MESSAGE}, status_code=409))
            return reply(session, created, expired, await answer(fn, request, session))

        return handler

    async def json_body(request: Request):
        raw = await request.body()
        try:
            return json.loads(raw)
        except RecursionError:
            raise InputError("request body is nested too deeply", "body") from None
        except (ValueError, UnicodeDecodeError) as exc:
            raise InputError(f"request body is not valid JSON ({exc})", "body") from None

    async def model(request: Request, s: Session):
        posed = request.query_params.get("posed") in ("1", "true")

        def work():
            with s.studio.lock:
                return s.studio.state(posed=posed)

        return json_answer(await run_in_threadpool(work))

    async def op(request: Request, s: Session):
        req = await json_body(request)
        return json_answer(await run_in_threadpool(s.studio.apply, req))

    async def status(_request: Request, s: Session):
        st = s.studio
        return json_answer({"busy": st.busy, "rev": st.rev, "sessions": len(store)})

    async def export(request: Request, s: Session):
        posed = flag(request, "posed", False)
        data = await run_in_threadpool(s.studio.glb, posed, flag(request, "animation", True))
        name = "rigkit-model-posed.glb" if posed else "rigkit-model.glb"
        return Response(data, media_type="model/gltf-binary",
                        headers={"Content-Disposition": f'attachment; filename="{name}"'})

    async def export_obj(_request: Request, s: Session):
        text = await run_in_threadpool(s.studio.obj)
        return Response(text, media_type="text/plain; charset=utf-8",
                        headers={"Content-Disposition": 'attachment; filename="rigkit-model-posed.obj"'})

    async def animation(request: Request, s: Session):
        raw = request.query_params.get("fps", "30")
        try:
            fps = float(raw)
        except ValueError:
            fps = math.nan
        if not 1.0 <= fps <= 120.0:  # NaN fails too
            raise InputError("fps must be a number of frames per second in 1..120", "fps")
        return json_answer(await run_in_threadpool(s.studio.animation, fps))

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
        return json_answer(await run_in_threadpool(s.studio.load_session, text))

    async def import_(request: Request, s: Session):
        fmt = request.query_params.get("format")
        if fmt == "glb":
            data = await request.body()
            return json_answer(await run_in_threadpool(s.studio.import_glb, data))
        if fmt == "obj":
            req = await json_body(request)
            if not isinstance(req, dict) or not isinstance(req.get("obj"), str):
                raise InputError('OBJ import needs {"obj": "<OBJ text>", "tgf": "<TGF text>"}', "import")
            tgf = req.get("tgf")
            if tgf is not None and not isinstance(tgf, str):
                raise InputError("tgf must be TGF text", "import")
            return json_answer(await run_in_threadpool(s.studio.import_obj_tgf, req["obj"], tgf))
        raise InputError("format must be 'glb' or 'obj'", "format")

    async def health(_request: Request):
        return json_answer({"ok": True, "sessions": len(store), "static": (static_dir / "index.html").is_file()})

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
                "export_obj": export_obj, "animation": animation,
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
            routes.append(Route(e.route, endpoint(h, e.method == "POST") if e.session else h, methods=[e.method]))
    app = Starlette(routes=routes, lifespan=lifespan)
    app.state.store = store
    return BodyLimitApp(app, store, max_body, max_upload, frozenset(host_name(h) for h in allowed_hosts))


class BodyLimitApp(BodyLimit):
    """The app behind its checks (other sites: :func:`foreign`) and body limit, keeping ``.state.store`` reachable."""

    def __init__(self, app, store, max_body, max_upload, allowed_hosts: frozenset):
        super().__init__(app, max_body, max_upload)
        self.state = app.state
        self.store = store
        self.allowed_hosts = allowed_hosts

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http":
            refused = foreign(scope, self.allowed_hosts)
            if refused is not None:
                return await _send_error(send, *refused)
        return await super().__call__(scope, receive, send)


def warm_up() -> None:
    """Build one small part in a throwaway model (the library's first call initialises its caches)."""
    try:
        t = np.linspace(0, 2 * np.pi, 60, endpoint=False)
        Studio().apply({"op": "add_part", "stroke": np.c_[400 + 120 * np.cos(t), 300 + 50 * np.sin(t)].tolist()})
    except Exception:  # never fatal: the first real request will report the problem
        log.warning("warm-up failed", exc_info=True)
