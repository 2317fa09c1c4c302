"""``rigkit serve``: the web modeling studio (sketch, pose, cut, merge, export in the browser)."""

from __future__ import annotations

import socket

from rigkit.cli.common import add_parser
from rigkit.core.errors import InputError
from rigkit.web import STATIC_DIR


def register(sub):
    p = add_parser(
        sub,
        "serve",
        "Start the web modeling studio and print its URL (binds to 127.0.0.1 unless --host says otherwise).",
        "rigkit serve --port 8000",
    )
    p.add_argument("--port", type=int, default=8000, help="TCP port (default 8000; 0 picks a free one)")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1: this machine only)")
    p.add_argument("--idle-timeout", type=float, default=1800.0, metavar="S",
                   help="free a browser session after S seconds without a request (default 1800)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: uvicorn and starlette are the optional [web] extra, and load only when the studio starts
    import uvicorn

    from rigkit.web.server import create_app  # deferred, see above

    if not 0 <= args.port <= 65535:
        raise InputError(f"port must be in 0..65535, got {args.port}", "--port")
    if args.idle_timeout <= 0:
        raise InputError("idle timeout must be positive", "--idle-timeout")
    if not (STATIC_DIR / "index.html").is_file():
        print("rigkit serve: warning: front end not built; run `npm install && npm run build` in web/")
    sock = socket.socket(socket.AF_INET6 if ":" in args.host else socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((args.host, args.port))
    except OSError as exc:
        raise InputError(f"cannot listen on {args.host}:{args.port} ({exc.strerror})", "--port") from None
    sock.listen(128)  # connections queue from now on, so the URL printed below works at once
    port = sock.getsockname()[1]
    host = f"[{args.host}]" if ":" in args.host else args.host
    print(f"rigkit studio: http://{host}:{port}/  (Ctrl+C to stop)", flush=True)
    config = uvicorn.Config(create_app(idle_timeout=args.idle_timeout), log_level="warning")
    uvicorn.Server(config).run(sockets=[sock])
    return 0
