"""``rigkit serve``: the web modeling studio (an ASGI app and the built front end it serves).

:func:`rigkit.web.server.create_app` builds the app (HTTP, sessions, limits);
:mod:`rigkit.web.protocol` is the wire protocol (endpoints, operations, the
state's JSON, request validation; documented in ``docs/web-api.md``);
:mod:`rigkit.web.studio` turns validated requests into calls of the sketch
library's :class:`~rigkit.sketch.model.RiggedModel`. The front end's source is
``web/`` at the repository root; ``npm run build`` there writes the shipped
bundle into ``static/`` beside this file, which the app only reads.
"""

from __future__ import annotations

from pathlib import Path

#: where ``npm run build`` (in ``web/``) writes the front end
STATIC_DIR = Path(__file__).resolve().parent / "static"
