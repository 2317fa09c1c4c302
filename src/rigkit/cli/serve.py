"""``rigkit serve``: the web modeling studio (sketch, pose, cut, merge, export in the browser)."""

from __future__ import annotations

import math
import socket
import sys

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
    p.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                   help="also answer requests whose Host is NAME, e.g. this machine's LAN address with --host 0.0.0.0 "
                        "(repeatable; always: 127.0.0.1, localhost, ::1 and the --host address; other names are "
                        "refused as DNS rebinding, see docs/security.md)")
    p.set_defaults(func=run)


def run(args) -> int:
    # Deferred imports: uvicorn and starlette are the optional [web] extra, and load only when the studio starts
    import uvicorn

    from rigkit.web.protocol import LOCAL_HOSTS  # deferred, see above
    from rigkit.web.server import create_app  # deferred, see above

    if not 0 <= args.port <= 65535:
        raise InputError(f"port must be in 0..65535, got {args.port}", "--port")
    if not (math.isfinite(args.idle_timeout) and args.idle_timeout > 0):
        raise InputError(f"idle timeout must be a positive number of seconds, got {args.idle_timeout}",
                         "--idle-timeout")
    if args.host not in LOCAL_HOSTS:
        print(f"rigkit serve: warning: listening on {args.host}: anyone who can reach it can use the studio "
              "(there is no login; see docs/security.md)", file=sys.stderr, flush=True)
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
    # the names this studio answers to: loopback, the bound address (and this machine's name when bound to all
    # addresses), and --allow-host; any other Host is a DNS rebinding attempt (docs/security.md)
    hosts = [*LOCAL_HOSTS, *args.allow_host, args.host]
    if args.host in ("0.0.0.0", "::"):
        hosts.append(socket.gethostname())
    config = uvicorn.Config(create_app(idle_timeout=args.idle_timeout, allowed_hosts=hosts), log_level="warning")
    uvicorn.Server(config).run(sockets=[sock])
    return 0
